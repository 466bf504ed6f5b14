"""Agent 4, feedback propagation: (l_in, r_exp, c, f_i) -> (f_cot, f_hat, redo), where redo says whether the
procedure and the code are regenerated, or the code alone (the paper's classification)."""

from __future__ import annotations

import re
from typing import Literal

from pydantic import BaseModel

from genem.llm.base import LLM, Message
from genem.pipeline.agent import StageRecord, ask
from genem.pipeline.examples import load_examples
from genem.pipeline.feedback_bank import default_index
from genem.pipeline.parsing import AnswerError
from genem.pipeline.prompts import fill, prompt

GRAMMAR = r'''root ::= "Reasoning: " line "\nChange: " line "\nRedo: " ("procedure" | "code")
line ::= [^\n]+
'''


class FeedbackPlan(BaseModel):
    f_cot: str
    f_hat: str
    redo: Literal["procedure", "code"]


def parse_feedback(text: str) -> FeedbackPlan:
    if not text.strip():
        raise AnswerError("the answer was empty")
    fields = {}
    for label in ("Reasoning", "Change", "Redo"):
        m = re.search(rf"(?im)^\s*\**{label}\**\s*:\s*(.+)$", text)
        fields[label] = m.group(1).strip() if m else None
    if not fields["Change"]:
        raise AnswerError("the answer has no 'Change:' line")
    redo = (fields["Redo"] or "").lower()
    if "procedure" in redo:
        target = "procedure"
    elif "code" in redo:
        target = "code"
    else:
        raise AnswerError("'Redo:' must say procedure or code")
    return FeedbackPlan(f_cot=fields["Reasoning"] or "", f_hat=fields["Change"], redo=target)


SHOTS = 4  # worked feedback shown, the closest to the person's


def messages(instruction: str, r_exp: str, feedback: str, robot: str | None = None,
             exclude: tuple[str, ...] = ()) -> list[Message]:
    """The worked feedback closest to this one (genem.pipeline.feedback_bank), then this feedback. The
    program is not shown: whether the structure or only the manner changes is said by the procedure, and a
    small model is only distracted by code."""
    bank = {e.name: e for e in load_examples()}
    convo = [Message(role="system", content=prompt("feedback"))]
    for shot in default_index().closest(feedback, SHOTS, robot, exclude):
        example = bank[shot.example]
        convo.append(Message(role="user", content=fill("feedback_question", instruction=example.instruction,
                                                       procedure=example.robots[shot.robot].r_exp,
                                                       feedback=shot.feedback)))
        convo.append(Message(role="assistant", content=f"Reasoning: {shot.reasoning}\nChange: {shot.change}"
                                                       f"\nRedo: {shot.redo}"))
    convo.append(Message(role="user", content=fill("feedback_question", instruction=instruction,
                                                   procedure=r_exp or "(none)", feedback=feedback)))
    return convo


def run(llm: LLM, instruction: str, r_exp: str, feedback: str, *, robot: str | None = None,
        constrained: bool = True, seed: int = 0, exclude: tuple[str, ...] = ()) -> tuple[FeedbackPlan, StageRecord]:
    return ask(llm, "feedback", messages(instruction, r_exp, feedback, robot, exclude), parse_feedback,
               grammar=GRAMMAR if constrained else None, max_tokens=160, seed=seed)
