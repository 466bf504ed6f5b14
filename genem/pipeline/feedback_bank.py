"""Worked feedback (prompts/feedback_examples.toml), and retrieval of the ones closest to a person's feedback.

Both the feedback agent (is this a change of structure or of manner?) and the code agent's edit form (which
edit?) are shown the worked feedback most like the person's, the closest last. Measured with the embedded
135M model, fixed few-shot examples did not work: it copied the last example's answer whatever the feedback
said. Retrieval gives it the nearest worked answer to copy from, as the pipeline does for its programs.
"""

from __future__ import annotations

from typing import Iterable

import tomllib
from functools import cache
from importlib import resources

from pydantic import BaseModel, ConfigDict
from genem.pipeline.retrieval import TextIndex

FILE = "feedback_examples.toml"


class FeedbackShot(BaseModel):
    model_config = ConfigDict(frozen=True)

    example: str  # the example bank's program the feedback is given on
    robot: str
    feedback: str
    reasoning: str
    change: str
    edits: str  # in the edit language of genem.pipeline.edits; "keep" when only the manner changes

    @property
    def redo(self) -> str:
        return "code" if self.edits.strip() == "keep" else "procedure"


@cache
def feedback_shots() -> tuple[FeedbackShot, ...]:
    text = resources.files("genem.pipeline").joinpath("prompts", FILE).read_text(encoding="utf-8")
    return tuple(FeedbackShot(**row) for row in tomllib.loads(text)["example"])


class FeedbackIndex:
    """BM25 over the worked feedback texts; a robot's own shots are preferred on ties."""

    def __init__(self, shots: tuple[FeedbackShot, ...] | None = None):
        self.shots = list(shots if shots is not None else feedback_shots())
        self.index = TextIndex(s.feedback for s in self.shots)

    def closest(self, feedback: str, k: int, robot: str | None = None,
                exclude: Iterable[str] = ()) -> list[FeedbackShot]:
        """The ``k`` closest shots, least close first (so the closest is next to the question); shots worked on
        an ``exclude``d example are left out (leave-one-out benchmarks)."""
        scores = self.index.scores(feedback)
        skip = set(exclude)
        keep = [i for i in range(len(self.shots)) if self.shots[i].example not in skip]
        order = sorted(keep, key=lambda i: (-scores[i], self.shots[i].robot != robot, i))[:k]
        return [self.shots[i] for i in reversed(order)]


@cache
def default_index() -> FeedbackIndex:
    return FeedbackIndex()
