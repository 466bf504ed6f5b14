"""The sandbox's outer wall (genem/execution/isolation.py): work the step counter never sees and memory without
limit end the run with a budget error, within the wall budget + GRACE_S, and leave the host process untouched."""

from __future__ import annotations

import os
import time

import pytest

from genem.execution import Limits, run_program
from genem.execution.isolation import GRACE_S, IsolatedFailure, enabled, run_isolated

pytestmark = pytest.mark.skipif(not enabled(), reason="runs are isolated only where os.fork exists")

# CPU work in C that the instrumentation's loop-step counter does not reach
CPU = {
    "comprehension_filter": "n = len([0 for x in range(1000) for y in range(1000) for z in range(1000) if x < 0])",
    "comprehension_sum": "n = sum([x * y for x in range(1000) for y in range(1000) for z in range(1000) if z < 0])",
    "nested_str": "a = [0] * 1000\n    b = [a] * 1000\n    c = [b] * 1000\n    n = len(str(c))",
    "min_of_filter": "n = min([x for x in range(1000) for y in range(1000) for z in range(1000) if y < 0] + [0])",
    "count_filter": "n = len([1 for x in range(1000) for y in range(1000) for z in range(1000) if x == y == z])",
}
# memory that grows without limit (some are refused before they run: any error that ends the run is the point)
MEMORY = {
    "format_precision": "s = '%.1000000000f' % 1.0",
    "format_width": "s = '%*s' % (10 ** 9, '')",
    "string_doubling": "s = 'x'\n    for i in range(60):\n        s = s + s",
    "big_list": "a = [0] * (10 ** 10)",
    "fstring_doubling": "s = 'ab'\n    for i in range(60):\n        s = f'{s}{s}'",
    "percent_doubling": "s = 'ab'\n    for i in range(60):\n        s = '%s%s' % (s, s)",
}


def program(body: str) -> str:
    return f'def attack():\n    """A."""\n    {body}\n'


@pytest.mark.parametrize("name", sorted(CPU))
def test_cpu_work_outside_the_step_counter_ends_within_the_wall_budget(name):
    started = time.monotonic()
    result = run_program(program(CPU[name]), "mobile", "empty", limits=Limits(wall_time_s=2.0))
    took = time.monotonic() - started
    assert not result.ok, name
    assert took < 2.0 + GRACE_S + 1.5, took


@pytest.mark.parametrize("name", sorted(MEMORY))
def test_memory_without_limit_ends_the_run_not_the_host(name):
    started = time.monotonic()
    result = run_program(program(MEMORY[name]), "mobile", "empty", limits=Limits(wall_time_s=5.0))
    assert not result.ok, name
    assert time.monotonic() - started < 5.0 + GRACE_S + 1.5


def test_a_normal_run_comes_back_whole_and_exceptions_cross_the_wall():
    result = run_program('def nod():\n    """N."""\n    tilt_head(angle=0.3)\n    tilt_head(angle=0.0)\n', "mobile",
                         "empty")
    assert result.ok and [c["skill"] for c in result.trace] == ["tilt_head", "tilt_head"]
    assert len(result.trajectory.t) > 10
    with pytest.raises(ZeroDivisionError):
        run_isolated(lambda: 1 / 0, 2.0)
    assert run_isolated(lambda: os.getpid(), 2.0) != os.getpid()


def test_a_child_that_hangs_is_killed():
    started = time.monotonic()
    with pytest.raises(IsolatedFailure) as e:
        run_isolated(lambda: time.sleep(60), 0.5)
    assert e.value.kind == "wall-time" and time.monotonic() - started < 0.5 + GRACE_S + 1.0


HOOKS_AND_ANNOTATIONS = [
    'def _g_binop(op, a, b):\n    return 7\n\ndef attack():\n    """A."""\n    say(text=str(2 * 3))\n',
    'def _g_tick():\n    return None\n\ndef attack():\n    """A."""\n    say(text="x")\n',
    'def attack(_g_enter: int = 1):\n    """A."""\n    say(text="x")\n',
    'def attack():\n    """A."""\n    _g_exit = 3\n    say(text="x")\n',
    "def attack(x: min.__self__.__import__('os').system('echo PWNED') = 1):\n    \"\"\"A.\"\"\"\n    say(text='hi')\n",
    'def attack(x: (lambda: 1)() = 1):\n    """A."""\n    say(text="hi")\n',
    'def attack(x: int = 1) -> print("x"):\n    """A."""\n    say(text="hi")\n',
    'def attack(x: "os.system(1)" = 1):\n    """A."""\n    say(text="hi")\n',
]


@pytest.mark.parametrize("source", HOOKS_AND_ANNOTATIONS)
def test_the_sandboxs_hooks_and_annotations_are_out_of_reach(source):
    from genem.execution import ProgramRejected

    with pytest.raises(ProgramRejected):
        run_program(source, "mobile", "empty")


def test_plain_annotations_still_pass():
    result = run_program('def nod(depth: float = 0.3, times: int = 2, note: str = "x", on: bool = True) -> None:\n'
                         '    """N."""\n    for i in range(times):\n        tilt_head(angle=depth)\n', "mobile", "empty")
    assert result.ok


@pytest.mark.parametrize("kw", [{"min_person_distance": float("nan")}, {"min_person_distance": 0.0},
                                {"limits": Limits(sim_time_s=float("nan"))}, {"limits": Limits(sim_time_s=0)},
                                {"limits": Limits(wall_time_s=float("inf"))}, {"limits": Limits(steps=0)}])
def test_nan_and_zero_cannot_switch_a_guard_off(kw):
    with pytest.raises(ValueError):
        run_program('def n():\n    """N."""\n    tilt_head(angle=0.3)\n', "mobile", "empty", **kw)


@pytest.mark.parametrize("args, fragment", [(["--min-distance", "nan"], "--min-distance"),
                                            (["--min-distance", "0"], "--min-distance"),
                                            (["--time-limit", "nan"], "--time-limit"),
                                            (["--time-limit", "inf"], "--time-limit"),
                                            (["--set", "times=1e400"], "not a finite number")])
def test_cli_guards_refuse_nan_zero_and_infinity(args, fragment, tmp_path):
    import subprocess
    import sys

    out = tmp_path / "o"
    r = subprocess.run([sys.executable, "-m", "genem.cli", "run", "--oracle", "nod", "--out", str(out), *args],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and fragment in r.stderr and not out.exists()


def test_an_infinite_value_never_reaches_a_skill():
    result = run_program('def n(a: float = 0.3):\n    """N."""\n    wait(seconds=a)\n', "mobile", "empty",
                         params={"a": float("inf")})
    assert not result.ok and "finite" in result.error.message and not result.trace  # refused before the call
