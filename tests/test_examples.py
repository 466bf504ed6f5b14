"""The bank of worked few-shot examples loads, its programs run, and its procedures match what they do."""

import ast
import re
import subprocess
import sys
from functools import lru_cache
from importlib import resources

import pytest

from genem.execution import run_program, validate
from genem.oracle import BEHAVIOURS, list_oracles, oracle_source
from genem.pipeline.examples import PARAPHRASES_FILE, Example, load_examples, load_paraphrases
from genem.robots import ROBOTS, load_robot
from genem.sim.scenarios import SCENARIOS

EXAMPLES = load_examples()
BY_NAME = {e.name: e for e in EXAMPLES}
PAIRS = [(e.name, robot) for e in EXAMPLES for robot in e.robots]
NEW = [e for e in EXAMPLES if e.name not in BEHAVIOURS]  # situations beyond the paper's benchmark behaviours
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
    assert {"mobile", "quadruped"} <= set(example.robots) <= set(ROBOTS)  # the paper's robots serve every example
    assert example.scenario in SCENARIOS
    for text in (example.instruction, example.h_cot, example.h_exp):
        assert text.strip() and "\n" not in text.strip()
    for robot, r in example.robots.items():
        assert r.r_cot.strip() and r.r_exp.strip() and r.code.strip(), robot


def test_paper_behaviours_have_examples_with_their_instructions():
    missing = sorted(set(BEHAVIOURS) - set(BY_NAME))
    assert not missing, f"no worked example for paper behaviours {missing}"
    for name, info in BEHAVIOURS.items():
        assert BY_NAME[name].instruction == info["instruction"], name


def _without_docstrings(tree: ast.AST) -> ast.AST:
    for node in ast.walk(tree):
        if isinstance(node, (ast.Module, ast.FunctionDef)) and node.body and isinstance(node.body[0], ast.Expr) \
                and isinstance(node.body[0].value, ast.Constant) and isinstance(node.body[0].value.value, str):
            node.body = node.body[1:] or [ast.Pass()]
    return tree


def _program_dump(source: str) -> str:
    return ast.dump(_without_docstrings(ast.parse(source)))


def _function_bodies(source: str) -> list[str]:
    """Every function's body (docstring removed) as an AST dump: names and parameters aside, what it does."""
    tree = _without_docstrings(ast.parse(source))
    return [ast.dump(ast.Module(body=fn.body, type_ignores=[])) for fn in tree.body if isinstance(fn, ast.FunctionDef)]


ORACLES = {(robot, behaviour): oracle_source(robot, behaviour) for robot, behaviour in list_oracles()}


@pytest.mark.parametrize("name,robot", PAIRS)
def test_example_program_is_not_an_oracle_program(name, robot):
    """The bank holds its own programs: none is the benchmark's reference answer, whole or in its functions."""
    code = BY_NAME[name].robots[robot].code
    dump = _program_dump(code)
    entry_body = _function_bodies(code)[-1]
    for (o_robot, o_name), source in ORACLES.items():
        assert dump != _program_dump(source), f"{name} [{robot}] is the oracle program {o_robot}/{o_name}"
        assert entry_body not in _function_bodies(source), \
            f"{name} [{robot}]: the behaviour function's body is a function of the oracle {o_robot}/{o_name}"


def test_the_bank_does_not_import_the_oracle():
    from genem.pipeline import examples

    assert "genem.oracle" not in resources.files(examples).joinpath("__init__.py").read_text(encoding="utf-8")
    probe = ("import sys; import genem.pipeline.examples as e; e.load_examples(); "
             "print(sorted(m for m in sys.modules if m == 'genem.oracle' or m.startswith('genem.oracle.')))")
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]", out


def test_each_robots_side_lives_in_its_folder_and_is_merged():
    """A robot's side of an example is genem/robots/<robot>/examples/<name>.toml; the shared file holds no robot
    tables, and a robot serves exactly the examples it has a side for."""
    from genem.pipeline.examples import robot_sides

    for f in resources.files("genem.pipeline.examples").iterdir():
        if f.name.endswith(".toml") and f.name != PARAPHRASES_FILE:
            assert "\n[" not in "\n" + f.read_text(encoding="utf-8"), f"{f.name} holds a robot table"
    for robot in ROBOTS:
        sides = robot_sides(robot)
        assert set(sides) == {e.name for e in EXAMPLES if robot in e.robots}
        for name, table in sides.items():
            assert BY_NAME[name].robots[robot].code == table["code"].strip() + "\n"
    assert len(robot_sides("reachy_mini")) >= 20


def test_a_robot_side_inline_and_in_its_folder_is_rejected():
    from genem.pipeline.examples import _parse_example

    side = {"r_cot": "Tilt.", "r_exp": "1. Nod (`tilt_head`).", "code": "def nod():\n    pass\n"}
    data = {"name": "nod", "instruction": "Nod.", "scenario": "empty", "h_cot": "A nod.", "h_exp": "Nod.",
            "mobile": side}
    with pytest.raises(ValueError, match=r"nod\.toml: \[mobile\] is both inline and in genem/robots/mobile"):
        _parse_example("nod", data, {"mobile": side})
    merged = _parse_example("nod", {k: v for k, v in data.items() if k != "mobile"}, {"mobile": side})
    assert set(merged.robots) == {"mobile"} and merged.robots["mobile"].r_cot == "Tilt."


def test_a_robot_table_without_code_is_rejected():
    from genem.pipeline.examples import _parse_example

    data = {"name": "nod", "instruction": "Nod.", "scenario": "empty", "h_cot": "A nod.", "h_exp": "Nod.",
            "mobile": {"r_cot": "Tilt.", "r_exp": "1. Nod (`tilt_head`).", "oracle": "nod"}}
    with pytest.raises(ValueError, match=r"nod\.toml: \[mobile\] lacks code"):
        _parse_example("nod", data)


def test_enough_new_situations_across_all_scenarios():
    assert len(NEW) >= 30
    # "asleep" only starts the robot in its sleeping pose, for waking up (a paper behaviour)
    assert {e.scenario for e in NEW} >= set(SCENARIOS) - {"asleep"}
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


@pytest.mark.parametrize("name,robot", PAIRS)
def test_example_code_follows_the_house_style(name, robot):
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
                                         if "say" not in skill_names(r) or "cannot speak" in BY_NAME[n].instruction.lower()])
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
