"""The behaviour checks against controls beyond the oracles.

For every benchmark behaviour and robot, tests/controls/study1/<robot>/ holds two correct programs that differ
from the oracle and from each other (``<behaviour>_good_a.py``, ``<behaviour>_good_b.py``: one nod instead of
two, a shake that starts to the right, an excuse in other words from further back, a greeting of "good to see
you", ...) and one plausible but wrong program (``<behaviour>_bad.py``: a nod that stays down, a one-sided shake,
a wake that never lights up, a follow that goes to where the person started, an approach that speaks, ...).
Each runs in its behaviour's scenario from behaviours.toml: the good ones must pass the behaviour's check and
the bad one must fail it, so that the checks accept what a person would accept and no more.
"""

from functools import lru_cache
from pathlib import Path

import numpy as np
import pytest

from genem.bench import run_check
from genem.execution import run_program, validate
from genem.oracle import BEHAVIOURS, oracle_source, performs
from genem.robots import ROBOTS, load_robot

CONTROLS = Path(__file__).parent / "controls" / "study1"
KINDS = ("good_a", "good_b", "bad")
SERVED = [(robot, behaviour) for robot in ROBOTS for behaviour in BEHAVIOURS if performs(robot, behaviour)]
CASES = [(robot, behaviour, kind) for robot, behaviour in SERVED for kind in KINDS]


def control_path(robot: str, behaviour: str, kind: str) -> Path:
    return CONTROLS / robot / f"{behaviour}_{kind}.py"


@lru_cache(maxsize=None)
def control_run(robot: str, behaviour: str, kind: str):
    source = control_path(robot, behaviour, kind).read_text(encoding="utf-8")
    return run_program(source, robot=robot, scenario=BEHAVIOURS[behaviour]["scenario"], name=behaviour)


def test_every_behaviour_and_robot_has_its_controls_and_nothing_else():
    wanted = {control_path(r, b, k) for r, b, k in CASES}
    present = set(CONTROLS.glob("*/*.py"))
    assert wanted - present == set(), sorted(str(p) for p in wanted - present)
    assert present - wanted == set(), sorted(str(p) for p in present - wanted)


@pytest.mark.parametrize("robot,behaviour,kind", CASES, ids=[f"{r}-{b}-{k}" for r, b, k in CASES])
def test_control_is_a_valid_behaviour_program(robot, behaviour, kind):
    prog = validate(control_path(robot, behaviour, kind).read_text(encoding="utf-8"), load_robot(robot),
                    name=behaviour)
    assert prog.entry == behaviour
    assert prog.docstring.strip()
    assert prog.params and all(v is not None for v in prog.params.values())


@pytest.mark.parametrize("robot,behaviour", SERVED)
def test_good_controls_differ_from_the_oracle_and_each_other(robot, behaviour):
    sources = {"oracle": oracle_source(robot, behaviour).strip()}
    runs = {"oracle": run_program(sources["oracle"], robot=robot, scenario=BEHAVIOURS[behaviour]["scenario"],
                                  name=behaviour)}
    for kind in ("good_a", "good_b"):
        sources[kind] = control_path(robot, behaviour, kind).read_text(encoding="utf-8").strip()
        runs[kind] = control_run(robot, behaviour, kind)
    assert len(set(sources.values())) == 3
    names = list(runs)
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            ta, tb = runs[a].trajectory, runs[b].trajectory
            same = len(ta.t) == len(tb.t) and all(np.allclose(ta.channel(c), tb.channel(c)) for c in ta.channels)
            assert not same, f"{a} and {b} move the same way"


@pytest.mark.parametrize("robot,behaviour,kind", CASES, ids=[f"{r}-{b}-{k}" for r, b, k in CASES])
def test_check_accepts_good_controls_and_rejects_bad_ones(robot, behaviour, kind):
    result = control_run(robot, behaviour, kind)
    assert result.ok, result.error
    check = run_check(behaviour, result)
    if kind == "bad":
        assert not check.passed, f"{control_path(robot, behaviour, kind).name} is wrong but passes:\n{check}"
        assert check.failures
    else:
        assert check.passed, f"{control_path(robot, behaviour, kind).name} is right but fails:\n{check}"
