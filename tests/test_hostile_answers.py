"""Unusable model answers after a rejected program: the record keeps the rejected attempt and its reasons (they are
what the repair was about), in generate and in feedback, and the round's error says them."""

from __future__ import annotations

import pytest

from genem.llm.base import LLMError, LLMRequest, LLMResponse
from genem.pipeline.session import Session


@pytest.fixture(autouse=True)
def _lexical_retrieval(monkeypatch):
    monkeypatch.setenv("GENEM_RETRIEVAL", "bm25")  # (the semantic index takes its time to build; not the point here)

BAD = 'def nod(depth: float = 0.3):\n    """Nod."""\n    tilt_head(angle=2.0)\n    tilt_head(angle=0.0)\n'
GOOD = 'def nod(depth: float = 0.3):\n    """Nod."""\n    tilt_head(angle=depth)\n    tilt_head(angle=0.0)\n'
HUMAN = "Reasoning: a nod says yes.\nHuman expression: Nod.\n"
PROC = "Reasoning: tilt the head.\nProcedure:\n1. Nod (`tilt_head`, `tilt_head`).\n"


class Scripted:
    name = model = "scripted"

    def __init__(self, answers: dict[str, list[str]]):
        self.answers = {k: list(v) for k, v in answers.items()}

    def complete(self, request: LLMRequest) -> LLMResponse:
        queue = self.answers.get(request.agent)
        if not queue:
            raise LLMError(f"no scripted answer for {request.agent}")
        return LLMResponse(text=queue.pop(0), backend=self.name, model=self.model)


def test_a_rejected_attempt_is_kept_when_the_repair_answer_is_unusable():
    llm = Scripted({"instruction": [HUMAN], "procedure": [PROC], "codegen": [BAD, "", "no code here"]})
    b = Session("mobile", llm, strategy="write").generate("Nod your head.", scenario="empty")
    rnd = b.record.last
    assert not rnd.ok
    attempts = rnd.candidates[0].attempts
    assert [a.code is not None for a in attempts] == [True, False]
    assert attempts[0].code == BAD and attempts[0].errors[0].code == "argument-range"
    assert attempts[1].stage.error  # and why the repair answer could not be used
    assert "argument 'angle'" in rnd.error  # the reasons the program was rejected


def test_feedback_keeps_the_rejected_attempt_too():
    first = Scripted({"instruction": [HUMAN], "procedure": [PROC], "codegen": [GOOD]})
    session = Session("mobile", first, strategy="write")
    b = session.generate("Nod your head.", scenario="empty")
    assert b.ran, b.error
    session.llm = Scripted({"feedback": ["Reasoning: deeper.\nChange: nod deeper.\nRedo: code\n"],
                            "codegen": [BAD, "", "no code here"]})
    after = session.feedback(b, "Nod deeper")
    rnd = after.record.rounds[-1]
    assert rnd.kind == "feedback" and not rnd.ok
    assert rnd.candidates and rnd.candidates[0].attempts[0].errors[0].code == "argument-range"
