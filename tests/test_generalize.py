"""The generalize suite: its cases are well formed and new, and its predicates pass and fail as written on
control programs (two different correct programs and one wrong one per case and robot)."""

from __future__ import annotations

import re
import tomllib
from importlib import resources
from pathlib import Path

import pytest

from genem.bench.cases import generalize_cases
from genem.bench.predicates import evaluate
from genem.execution import run_program
from genem.pipeline.examples import load_examples, load_paraphrases

CONTROLS = Path(__file__).parent / "controls" / "generalize"
CASES = generalize_cases()
RUNS = [(c, robot, kind) for c in CASES for robot in c.robots for kind in ("good_a", "good_b", "bad")]


def _norm(text: str) -> str:
    return " ".join(re.findall(r"[a-z0-9']+", text.lower()))


ALL_DEV_PARTS = ("e_", "f_", "g_", "h_", "i_", "j_", "k_", "l_", "m_", "n_", "o_", "p_", "q_",
                 "r_", "s_", "t_", "u_", "v_", "w_", "x_", "y_")  # parts E-Y: later, all dev


def test_a_held_out_test_half_of_at_least_forty_cases():
    """Parts A-D alternate dev and test; parts E (``e_*``), F (``f_*``), G (``g_*``), H (``h_*``), I (``i_*``), J
    (``j_*``), K (``k_*``), L (``l_*``), M (``m_*``), N (``n_*``), O (``o_*``), P (``p_*``), Q (``q_*``), R
    (``r_*``), S (``s_*``), T, U, V, W, X (``x_*``) and Y (``y_*``) are all dev, written
    later to improve the pipeline on, so the test halves of A-D stay the held-out measure."""
    assert len(CASES) >= 40
    dev, test = generalize_cases("dev"), generalize_cases("test")
    assert len(test) >= 40
    alternating = [c for c in CASES if not c.name.startswith(ALL_DEV_PARTS)]
    assert abs(sum(c.split == "dev" for c in alternating) - sum(c.split == "test" for c in alternating)) <= 2
    for prefix in ALL_DEV_PARTS:
        part = [c for c in CASES if c.name.startswith(prefix)]
        assert part and all(c.split == "dev" for c in part), prefix
    for robot in ("mobile", "quadruped"):
        assert len(generalize_cases(robot=robot)) >= 20
    assert {c.kind for c in dev} == {c.kind for c in test} == {"command", "social"}


def test_instructions_appear_in_no_worked_example_and_no_prompt():
    """A case is new: its instruction is no example's instruction or paraphrase, and no prompt or worked
    feedback contains it."""
    known = [_norm(e.instruction) for e in load_examples()] + [_norm(t) for t, _ in load_paraphrases()]
    prompts = resources.files("genem.pipeline").joinpath("prompts")
    texts = [_norm(f.read_text(encoding="utf-8")) for f in prompts.iterdir() if f.name.endswith((".txt", ".toml"))]
    examples = resources.files("genem.pipeline").joinpath("examples")
    texts += [_norm(f.read_text(encoding="utf-8")) for f in examples.iterdir() if f.name.endswith(".toml")]
    for case in CASES:
        mine = _norm(case.instruction)
        assert mine not in known, case.name
        assert not any(mine in t for t in texts), case.name


@pytest.mark.parametrize("case,robot,kind", RUNS, ids=[f"{c.name}-{r}-{k}" for c, r, k in RUNS])
def test_controls(case, robot, kind):
    path = CONTROLS / case.name / f"{robot}_{kind}.py"
    assert path.is_file(), f"missing control {path}"
    result = run_program(path.read_text(encoding="utf-8"), robot=robot, scenario=case.scenario, name=case.name)
    verdict = evaluate(result, case.specs(robot), case.name)
    if kind == "bad":
        assert not verdict.passed, f"the wrong program passes:\n{verdict}"
    else:
        assert verdict.passed, str(verdict)


def test_every_control_belongs_to_a_case():
    names = {c.name: c for c in CASES}
    for folder in CONTROLS.iterdir() if CONTROLS.is_dir() else []:
        if folder.is_dir():
            assert folder.name in names, f"controls for an unknown case: {folder.name}"
