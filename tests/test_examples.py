"""The bank of worked few-shot examples loads, its programs run, and its procedures match what they do."""

import ast
import re
from functools import lru_cache
from importlib import resources

import pytest

from genem.execution import run_program, validate
from genem.oracle import BEHAVIOURS, oracle_source
from genem.pipeline.examples import PARAPHRASES_FILE, Example, load_examples, load_paraphrases
from genem.robots import ROBOTS, load_robot
from genem.sim.scenarios import SCENARIOS

EXAMPLES = load_examples()
BY_NAME = {e.name: e for e in EXAMPLES}
PAIRS = [(e.name, robot) for e in EXAMPLES for robot in e.robots]
NEW = [e for e in EXAMPLES if not e.is_oracle]
MAX_SIM_S = 30.0
STEP = re.compile(r"^\s*(\d+)\.\s+(.*)$")
BACKTICKED = re.compile(r"`([^`]+)`")


@lru_cache(maxsize=None)
def example_run(name: str, robot: str):
    example = BY_NAME[name]
    return run_program(example.robots[robot].code, robot=robot, scenario=example.scenario, name=example.name)


def steps(r_exp: str) -> list[str]:
    """The numbered steps of a procedure; continuation lines belong to the step above."""
    out: list[str] = []
    for line in r_exp.splitlines():
        m = STEP.match(line)
        if m:
            assert int(m.group(1)) == len(out) + 1, f"step numbers out of order at {line!r}"
            out.append(m.group(2))
        elif line.strip():
            assert out, f"text before the first step: {line!r}"
            out[-1] += " " + line.strip()
    return out


def is_subsequence(wanted: list[str], called: list[str]) -> bool:
    it = iter(called)
    return all(any(c == w for c in it) for w in wanted)


def skill_names(robot: str) -> set[str]:
    return {s.name for s in load_robot(robot).skills}


# --- the bank ------------------------------------------------------------------------------------------------


def test_examples_load_with_unique_names_matching_their_files():
    assert EXAMPLES and all(isinstance(e, Example) for e in EXAMPLES)
    names = [e.name for e in EXAMPLES]
    assert len(names) == len(set(names))
    stems = sorted(f.name[:-5] for f in resources.files("genem.pipeline.examples").iterdir()
                   if f.name.endswith(".toml") and f.name != PARAPHRASES_FILE)
    assert sorted(names) == stems
    assert load_examples() == EXAMPLES  # cached and stable


@pytest.mark.parametrize("example", EXAMPLES, ids=lambda e: e.name)
def test_example_is_complete(example: Example):
    assert set(example.robots) == set(ROBOTS)
    assert example.scenario in SCENARIOS
    for text in (example.instruction, example.h_cot, example.h_exp):
        assert text.strip() and "\n" not in text.strip()
    for robot, r in example.robots.items():
        assert r.r_cot.strip() and r.r_exp.strip() and r.code.strip(), robot


def test_paper_behaviours_use_their_oracles():
    oracles = {e.name: e for e in EXAMPLES if e.is_oracle}
    assert set(oracles) == set(BEHAVIOURS)
    for name, example in oracles.items():
        assert example.instruction == BEHAVIOURS[name]["instruction"], name
        assert example.scenario == BEHAVIOURS[name]["scenario"], name
        for robot, r in example.robots.items():
            assert r.oracle == name
            assert r.code.strip() == oracle_source(robot, name).strip()


def test_enough_new_situations_across_all_scenarios():
    assert len(NEW) >= 30
    assert {e.scenario for e in NEW} == set(SCENARIOS)
    instructions = [e.instruction for e in EXAMPLES]
    assert len(instructions) == len(set(instructions))


# --- the programs ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("name,robot", PAIRS)
def test_example_program_runs_on_its_scenario(name, robot):
    example = BY_NAME[name]
    validate(example.robots[robot].code, load_robot(robot), name=name)
    result = example_run(name, robot)
    assert result.ok, result.error
    assert result.trajectory.duration <= MAX_SIM_S, result.trajectory.duration


@pytest.mark.parametrize("name,robot", [(e.name, r) for e in NEW for r in e.robots])
def test_new_example_code_follows_the_house_style(name, robot):
    """One documented behaviour function with 2-5 tuned parameters, keyword arguments, at most one helper."""
    code = BY_NAME[name].robots[robot].code
    prog = validate(code, load_robot(robot), name=name)
    assert len(prog.docstring) > 20
    assert 2 <= len(prog.params) <= 5, prog.params
    assert all(v is not None for v in prog.params.values())
    tree = ast.parse(code)
    functions = [n for n in tree.body if isinstance(n, ast.FunctionDef)]
    assert len(functions) <= 2 and functions[-1].name == name
    skills = skill_names(robot)
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in skills:
            assert not node.args, f"line {node.lineno}: {node.func.id}() with positional arguments"
    entry = functions[-1]
    body_lines = entry.end_lineno - entry.body[0].end_lineno  # statements after the docstring
    assert 4 <= body_lines <= 25, body_lines
    if robot == "quadruped":
        assert "say(" not in code


# --- the procedures ------------------------------------------------------------------------------------------


@pytest.mark.parametrize("name,robot", PAIRS)
def test_procedure_names_skills_in_the_order_the_code_calls_them(name, robot):
    r = BY_NAME[name].robots[robot]
    skills = skill_names(robot)
    wanted: list[str] = []
    parsed = steps(r.r_exp)
    assert len(parsed) >= 2
    for i, step in enumerate(parsed, 1):
        named = BACKTICKED.findall(step)
        assert named, f"step {i} names no skill: {step!r}"
        unknown = [s for s in named if s not in skills]
        assert not unknown, f"step {i} names {unknown}, not skills of the {robot} robot"
        wanted.extend(named)
    called = [c["skill"] for c in example_run(name, robot).trace]
    assert is_subsequence(wanted, called), f"procedure order {wanted} is not in the trace {called}"


@pytest.mark.parametrize("name,robot", [(n, r) for n, r in PAIRS
                                         if r == "quadruped" or "cannot speak" in BY_NAME[n].instruction.lower()])
def test_no_speech_where_the_robot_cannot_speak(name, robot):
    assert not example_run(name, robot).called("say")


# --- the paraphrases -----------------------------------------------------------------------------------------


def test_every_example_has_three_paraphrases():
    cases = load_paraphrases()
    assert all(isinstance(t, str) and isinstance(e, str) for t, e in cases)
    unknown = sorted({e for _, e in cases} - set(BY_NAME))
    assert not unknown, f"paraphrases expect unknown examples: {unknown}"
    counts = {name: 0 for name in BY_NAME}
    for _, expected in cases:
        counts[expected] += 1
    assert all(n == 3 for n in counts.values()), {k: v for k, v in counts.items() if v != 3}
    texts = [t.lower() for t, _ in cases]
    assert len(texts) == len(set(texts))
    instructions = {e.instruction.lower() for e in EXAMPLES}
    assert not instructions & set(texts), "a paraphrase repeats an instruction word for word"
