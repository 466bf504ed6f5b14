"""Parsing of malformed, truncated and empty model answers."""

import pytest

from genem.pipeline.parsing import (AnswerError, extract_code, parse_human, parse_params, parse_procedure,
                                    procedure_skills)
from genem.robots import MOBILE

SKILLS = MOBILE.skill_names


def test_human_expression_parsed():
    h = parse_human("Reasoning: People wave to greet.\nHuman expression: Wave back and smile.\n")
    assert h.h_cot == "People wave to greet." and h.h_exp == "Wave back and smile."


@pytest.mark.parametrize("text", ["", "   ", "Reasoning: only reasoning, the answer was cut", "Wave back."])
def test_human_expression_missing(text):
    with pytest.raises(AnswerError):
        parse_human(text)


def test_human_expression_tolerates_markdown_labels_and_trailing_text():
    h = parse_human("**Reasoning**: greet\n**Human expression**: nod twice\nExtra chatter")
    assert h.h_exp == "nod twice"


def test_procedure_parsed_in_order():
    text = ("Reasoning: use the head.\nProcedure:\n1. Look at them (`look_at_person`).\n"
            "2. Nod (`tilt_head`, `tilt_head`).\n3. Glow (`set_light`).")
    r = parse_procedure(text, SKILLS)
    assert r.skills == ["look_at_person", "tilt_head", "tilt_head", "set_light"]
    assert r.r_exp.count("\n") == 2


def test_procedure_truncated_mid_step_keeps_complete_steps():
    text = "Reasoning: x\nProcedure:\n1. Look (`look_at_person`).\n2. Nod (`tilt_h"
    r = parse_procedure(text, SKILLS)
    assert r.skills == ["look_at_person"]


@pytest.mark.parametrize("text,why", [
    ("", "empty"),
    ("Reasoning: x", "no 'Procedure:'"),
    ("Reasoning: x\nProcedure:\nlook at them", "no numbered steps"),
    ("Reasoning: x\nProcedure:\n1. Fly (`fly_away`).", "fly_away"),
])
def test_procedure_errors(text, why):
    with pytest.raises(AnswerError, match=why):
        parse_procedure(text, SKILLS)


def test_procedure_skills_helper():
    assert procedure_skills("1. a (`x`), `y_z`") == ["x", "y_z"]


def test_code_from_fence_or_bare():
    fenced = "Here it is:\n```python\ndef nod():\n    \"\"\"N.\"\"\"\n    tilt_head(angle=0.3)\n```\nEnjoy"
    assert extract_code(fenced).startswith("def nod():") and "Enjoy" not in extract_code(fenced)
    bare = "Sure.\ndef nod():\n    \"\"\"N.\"\"\"\n    tilt_head(angle=0.3)\n"
    assert extract_code(bare).startswith("def nod():")


@pytest.mark.parametrize("text", ["", "I cannot do that.", "```python\nprint(1)\n```"])
def test_answer_with_no_code(text):
    with pytest.raises(AnswerError, match="no program"):
        extract_code(text)


def test_params_parsed_typed_and_bounded():
    defaults = {"times": 2, "depth": 0.3, "color": "green"}
    assert parse_params('{"times": 3}', defaults) == {"times": 3, "depth": 0.3, "color": "green"}
    assert parse_params('Answer: {"times": 3, "depth": 0.4, "color": "red"} done', defaults)["color"] == "red"
    with pytest.raises(AnswerError, match="no JSON"):
        parse_params("times three", defaults)
    with pytest.raises(AnswerError, match="truncated"):
        parse_params('{"times": 3,', defaults)
    with pytest.raises(AnswerError, match="malformed"):
        parse_params('{"times": 3,}', defaults)
    with pytest.raises(AnswerError, match="unknown parameters: speed"):
        parse_params('{"speed": 3}', defaults)
    with pytest.raises(AnswerError, match="far from its default"):
        parse_params('{"depth": 5.7}', defaults)
    with pytest.raises(AnswerError, match="must be a number"):
        parse_params('{"times": "many"}', defaults)


def test_grammars_derive_from_the_robot_description():
    from genem.pipeline.grammars import code_grammar, procedure_grammar
    from genem.robots import QUADRUPED

    proc = procedure_grammar(QUADRUPED.skill_names)
    assert '"wave_front_leg"' in proc and '"say"' not in proc
    code = code_grammar(MOBILE)
    assert 'sk-tilt-head ::= "tilt_head(" sk-tilt-head-s0 ")"' in code
    assert '"set_light"' not in code_grammar(QUADRUPED) and '"set_leds(" ' in code_grammar(QUADRUPED)
    assert code_grammar(MOBILE) == code, "deterministic (transcript keys depend on it)"


def test_every_grammar_is_accepted_by_llama_cpp():
    from genem.llm.local import LocalBackend
    from genem.pipeline.codegen import example_parameters, params_grammar
    from genem.pipeline.examples import load_examples
    from genem.pipeline.grammars import code_grammar, instruction_grammar, procedure_grammar
    from genem.robots import QUADRUPED

    llm = LocalBackend()
    for robot in (MOBILE, QUADRUPED):
        for text in (instruction_grammar(), procedure_grammar(robot.skill_names), code_grammar(robot)):
            llm.check_grammar(text)
        for example in load_examples():
            defaults, choices = example_parameters(example.robots[robot.name].code, robot, example.name)
            llm.check_grammar(params_grammar(defaults, choices))
    from genem.llm.base import LLMError
    with pytest.raises(LLMError, match="malformed grammar"):
        llm.check_grammar('root ::= "a" | (')


def test_the_embedded_model_answers_within_the_grammars_bounds():
    """The reasoning agents' free text is bounded (the small model otherwise writes to its token cap: each token
    costs time), and chosen values are short numbers with no key for a value the instruction pins."""
    import json
    import re

    from genem.llm.base import LLMRequest, Message
    from genem.llm.local import LocalBackend
    from genem.pipeline import grammars
    from genem.pipeline.codegen import params_grammar

    llm = LocalBackend()
    ramble = [Message(role="system", content="Write at length. Never stop."),
              Message(role="user", content="Describe, in as many numbered steps as you can, how to greet a person.")]

    def answer(grammar: str, max_tokens: int = 400) -> str:
        out = llm.complete(LLMRequest(agent="test", messages=ramble, grammar=grammar, max_tokens=max_tokens))
        assert out.finish_reason == "stop", "the grammar, not the token cap, ended the answer"
        return out.text

    text = answer(grammars.procedure_grammar(["nod", "set_light", "say"]))
    reasoning, procedure = text.split("\nProcedure:\n")
    assert len(reasoning) <= len("Reasoning: ") + grammars.REASONING_CHARS
    steps = [line for line in procedure.splitlines() if line]
    assert 1 <= len(steps) <= grammars.MAX_STEPS
    for step in steps:
        words = re.match(r"[1-9]\. ([^(]*) \(", step).group(1)
        assert len(words) <= grammars.STEP_CHARS
        assert 1 <= step.count("`") // 2 <= grammars.MAX_SKILLS_PER_STEP
    reason, expression = answer(grammars.instruction_grammar()).split("\nHuman expression: ")
    assert len(reason) <= len("Reasoning: ") + grammars.REASONING_CHARS and len(expression) <= grammars.EXPRESSION_CHARS

    values = json.loads(answer(params_grammar({"times": 2, "speed": 1.5, "color": "red"}, {}, {"color": "blue"})))
    assert set(values) == {"times", "speed"}, "a pinned value is not asked for"
    assert values["speed"] in (0.75, 1.125, 1.5, 2.25, 3.0), "a free number is its start value scaled"
    assert values["times"] in (1, 2, 3, 4)


def test_a_free_number_is_its_start_value_scaled_within_its_range():
    from genem.pipeline.codegen import params_grammar, value_options

    assert value_options(0.4) == [0.2, 0.3, 0.4, 0.6, 0.8]
    assert value_options(0.4, (0.25, 0.5)) == [0.25, 0.3, 0.4, 0.5], "clamped into the inherited range"
    assert value_options(-0.6) == [-1.2, -0.9, -0.6, -0.45, -0.3], "the sign (a direction) is kept"
    assert value_options(1) == [1, 2] and value_options(3) == [1, 2, 3, 4, 5, 6] and value_options(8) == [4, 6, 8, 12, 16], "a count stays at least one"
    assert value_options(True) == [] and value_options("red") == []
    grammar = params_grammar({"pause": 0.0, "speed": 0.4, "side": "left"}, {"side": ["left", "right"]},
                             ranges={"speed": (0.1, 0.5)})
    assert '"\\"pause\\": "' not in grammar, "a number with one option is not asked for"
    assert '("0.2" | "0.3" | "0.4" | "0.5")' in grammar


def test_feedback_plan_parsed():
    from genem.pipeline.feedback import parse_feedback

    plan = parse_feedback("Reasoning: they want a nod first.\nChange: Nod before moving.\nRedo: procedure\n")
    assert plan.redo == "procedure" and plan.f_hat == "Nod before moving."
    assert parse_feedback("Change: slower\nRedo: Code.").redo == "code"
    with pytest.raises(AnswerError, match="Change"):
        parse_feedback("Reasoning: hmm")
    with pytest.raises(AnswerError, match="procedure or code"):
        parse_feedback("Change: slower\nRedo: everything")
    with pytest.raises(AnswerError, match="empty"):
        parse_feedback("")


def test_feedback_grammar_is_accepted_by_llama_cpp():
    from genem.llm.local import LocalBackend
    from genem.pipeline.feedback import GRAMMAR

    LocalBackend().check_grammar(GRAMMAR)


def test_retrieval_finds_each_paper_behaviour_and_keeps_negation():
    from genem.oracle import BEHAVIOURS
    from genem.pipeline.examples import load_examples
    from genem.pipeline.retrieval import ExampleIndex, tokenize

    index = ExampleIndex(load_examples())
    for name, info in BEHAVIOURS.items():
        assert index.rank(info["instruction"], 1)[0].name == name
    assert "not" in tokenize("You cannot recover") and "not" not in tokenize("You can recover")
    assert index.rank("Do something", 2, exclude=["nod"])[0].name != "nod"
    weighted = index.rank([("Nod your head.", 1.0), ("corridor blocked excuse", 0.1)], 1)
    assert weighted[0].name == "nod"
