"""The session's repair loop, fallbacks and error records, with a scripted stand-in for the model.

(The pipeline end to end with the real model's answers is in test_pipeline_replay.py.)"""

import json

import pytest

from genem.llm.base import LLMError, LLMRequest, LLMResponse
from genem.pipeline.session import Session

GOOD = 'def nod(depth: float = 0.3):\n    """Nod."""\n    tilt_head(angle=depth)\n    tilt_head(angle=0.0)\n'
BAD = 'def nod(depth: float = 0.3):\n    """Nod."""\n    tilt_head(angle=2.0)\n    tilt_head(angle=0.0)\n'


class Scripted:
    """Answers each agent from a list, in order; remembers every request."""

    name = "scripted"
    model = "scripted"

    def __init__(self, answers: dict[str, list[str]]):
        self.answers = {k: list(v) for k, v in answers.items()}
        self.requests: list[LLMRequest] = []

    def complete(self, request: LLMRequest) -> LLMResponse:
        self.requests.append(request)
        queue = self.answers.get(request.agent)
        if not queue:
            raise LLMError(f"no scripted answer for {request.agent}")
        return LLMResponse(text=queue.pop(0), backend=self.name, model=self.model, completion_tokens=5,
                           seconds=0.01)


HUMAN = "Reasoning: a nod says yes.\nHuman expression: Nod.\n"
PROC = "Reasoning: tilt the head.\nProcedure:\n1. Nod (`tilt_head`, `tilt_head`).\n"


def test_repair_loop_fixes_a_rejected_program():
    llm = Scripted({"instruction": [HUMAN], "procedure": [PROC], "codegen": [BAD, GOOD]})
    b = Session("mobile", llm, strategy="write").generate("Nod your head.", scenario="empty")
    assert b.ok, b.error
    cand = b.record.last.candidates[0]
    assert [bool(a.errors) for a in cand.attempts] == [True, False]
    assert cand.attempts[0].errors[0].code == "argument-range"
    repair_request = [r for r in llm.requests if r.agent == "codegen"][1]
    assert "argument 'angle' expects float in [-0.6, 0.8]" in repair_request.messages[-1].content
    assert b.code == GOOD
    assert b.record.last.candidates[0].critique.missing == []


def test_unparseable_answers_are_retried_then_recorded_and_the_code_stage_goes_on():
    llm = Scripted({"instruction": ["", "still nothing"]})
    b = Session("mobile", llm).generate("Nod your head.")
    stage = b.record.last.stages["instruction"]
    assert [a.raw for a in stage.attempts] == ["", "still nothing"]
    assert "Human expression" in stage.error
    assert b.record.last.h is None and b.record.last.r is None and "procedure" not in b.record.last.stages
    # with no usable answer anywhere, the structure alone gives a program: the composed nod, values defaulted
    assert b.ok and "nod(" in b.code
    assert b.record.last.candidates[b.record.last.chosen].attempts[-1].stage.agent == "fallback"


def test_answer_with_no_code_is_an_error_after_repairs():
    llm = Scripted({"instruction": [HUMAN], "procedure": [PROC], "codegen": ["I can't write code."] * 8})
    b = Session("mobile", llm, strategy="write", max_repairs=1).generate("Nod your head.", scenario="empty")
    assert not b.ok
    assert b.code is None
    data = json.loads(b.to_json())
    assert data["rounds"][0]["candidates"][0]["attempts"][0]["stage"]["error"].startswith("the answer contains no")


def test_adapt_falls_back_to_the_examples_defaults():
    # the model keeps proposing a value the robot cannot perform; the example's own defaults are used
    llm = Scripted({"instruction": [HUMAN], "procedure": [PROC],
                    "codegen": ['{"times": 2, "depth": 5.0, "down_speed": 2.2, "up_speed": 1.4}'] * 8})
    b = Session("mobile", llm, strategy="adapt", max_repairs=1).generate("Nod your head.", scenario="empty")
    assert b.ok
    attempts = b.record.last.candidates[0].attempts
    assert attempts[-1].stage.agent == "fallback"
    assert "depth: float = 0.35" in b.code


@pytest.mark.parametrize("text,why", [("", "empty"), ("x" * 100_000, "100000 characters")])
def test_bad_instruction_is_recorded(text, why):
    b = Session("mobile", Scripted({})).generate(text)
    assert not b.ok and b.record.last.error_kind == "input" and why in b.error


def test_end_to_end_makes_one_call():
    llm = Scripted({"end_to_end": [GOOD]})
    b = Session("mobile", llm, mode="end-to-end", strategy="write").generate("Nod your head.", scenario="empty")
    assert b.ok and [r.agent for r in llm.requests] == ["end_to_end"]
    assert b.record.last.h is None and b.record.last.r is None


def test_samples_keep_the_critics_best():
    wait_only = 'def nod(t: float = 1.0):\n    """Idle."""\n    wait(seconds=t)\n'
    llm = Scripted({"instruction": [HUMAN], "procedure": [PROC], "codegen": [wait_only, GOOD]})
    b = Session("mobile", llm, strategy="write", samples=2).generate("Nod your head.", scenario="empty")
    scores = [c.critique.score for c in b.record.last.candidates]
    assert scores[1] > scores[0] and b.record.last.chosen == 1 and b.code == GOOD


def test_stages_are_reported_as_they_begin_and_end():
    llm = Scripted({"instruction": [HUMAN], "procedure": [PROC], "codegen": [GOOD]})
    began, ended = [], []
    b = Session("mobile", llm, strategy="write").generate("Nod your head.", scenario="empty",
                                                          on_stage=lambda s, r: ended.append(s),
                                                          on_start=began.append)
    assert b.ran, b.error
    assert began == ["instruction", "procedure", "code"]
    assert ended == ["grounding", "instruction", "procedure", "code"]


def test_a_motif_that_uses_a_ruled_out_capability_in_passing_is_composed_without_it():
    """"Wake up with your lights off": the wake-up motif brightens the light as the head rises; with the light
    ruled out it is defined in the program without its light calls (as `remove` feedback would), and the run
    raises the head and never lights the strip. A motif that is nothing but the ruled-out capability is not
    offered."""
    from genem.llm.null import NullBackend

    s = Session("mobile", NullBackend(), strategy="compose")
    b = s.generate("Wake up slowly, keeping your lights off.", scenario="empty")
    assert b.ok, b.error
    assert "def wake_up(" in b.code and "set_light" not in b.code, b.code
    called = [c["skill"] for c in b.result.trace]
    assert called.count("tilt_head") >= 5 and "pan_head" in called  # the head rises, then a look around
    assert not {"set_light", "lights_off"} & set(called)
    stripped = s._stripped_motifs(frozenset({"set_light", "lights_off"}))
    assert "wake_up" in stripped and "blink_light" not in stripped and "glow" not in stripped
    assert s._stripped_motifs(frozenset()) == {}
