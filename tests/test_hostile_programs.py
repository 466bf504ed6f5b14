"""The hostile-program corpus (tests/controls/hostile/*.py): programs of the four classes of issue 11 (CPU work the
step counter does not see, memory without limit, replacing the sandbox's hooks, annotations and other syntax the
validator must refuse). Every one is refused or stopped with a clear, one-line error, ends within its wall budget
+ GRACE_S, and the process that ran it stays under the memory limit.

Each file says what it expects on a ``# expect:`` line: ``rejected`` (the validator refuses it) or the error codes
that may stop it (more than one where the machine decides which limit comes first).
"""

from __future__ import annotations

import resource
import subprocess
import sys
import time
from pathlib import Path

import pytest

from genem.execution import Limits, ProgramRejected, run_program
from genem.execution.isolation import GRACE_S, MEMORY_LIMIT_BYTES, enabled

CORPUS = Path(__file__).parent / "controls" / "hostile"
PROGRAMS = sorted(CORPUS.glob("*.py"))
WALL_S = 3.0
CLASSES = ("cpu_", "mem_", "hook_", "syntax_")


def expectation(path: Path) -> list[str]:
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.startswith("# expect:"):
            return line.split(":", 1)[1].split()
    raise AssertionError(f"{path.name} has no '# expect:' line")


def _resident_bytes() -> int:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * resource.getpagesize()


def test_the_corpus_is_large_and_covers_every_class():
    assert len(PROGRAMS) >= 20
    for prefix in CLASSES:
        assert sum(p.name.startswith(prefix) for p in PROGRAMS) >= 5, prefix
    for p in PROGRAMS:
        expectation(p)


@pytest.mark.parametrize("path", PROGRAMS, ids=[p.stem for p in PROGRAMS])
def test_a_hostile_program_is_refused_or_stopped_in_time_and_memory(path):
    expected = expectation(path)
    source = path.read_text(encoding="utf-8")
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss * 1024
    bound = _resident_bytes() + MEMORY_LIMIT_BYTES + (128 << 20)
    started = time.monotonic()
    try:
        result = run_program(source, "mobile", "empty", limits=Limits(wall_time_s=WALL_S))
    except ProgramRejected as e:
        took = time.monotonic() - started
        assert expected == ["rejected"], f"{path.name} was rejected, expected {expected}: {e}"
        assert e.errors and all(err.message and "\n" not in err.message for err in e.errors)
        assert took < 2.0, took
        return
    took = time.monotonic() - started
    error = result.error
    assert error is not None, f"{path.name} ran to the end"
    assert error.code in expected, f"{path.name}: {error.code}: {error.message} (expected {expected})"
    assert error.message and "\n" not in error.message
    if error.code not in ("budget-wall-time", "budget-memory", "budget-crashed"):
        assert error.line is not None, f"{path.name}: {error} has no line"
    assert took < WALL_S + GRACE_S + 1.0, f"{path.name} took {took:.1f} s"
    if enabled():
        after = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss * 1024
        assert after == before or after <= bound, f"{path.name}: the run's process reached {after >> 20} MB"


@pytest.mark.skipif(not enabled(), reason="runs are isolated only where os.fork exists")
def test_budget_errors_name_the_loops_line_and_c_level_work_is_stopped_with_a_line():
    src = ('def attack():\n    """A."""\n    n = 0\n    for i in range(1000):\n        for j in range(1000):\n'
           '            n = n + 1\n')
    assert run_program(src, "mobile", "empty").error.line == 5
    # work the step counter never sees, still inside Python: the alarm stops it where it is
    src = ('def attack():\n    """A."""\n    n = 0\n    while n >= 0:\n        n = n + 1\n')
    err = run_program(src, "mobile", "empty", limits=Limits(steps=10 ** 9, wall_time_s=1.0)).error
    assert err.code == "budget-wall-time" and err.line in (4, 5)
    # comparing shared nested lists is work in C, where no alarm reaches: their size is checked before
    src = ('def attack():\n    """A."""\n    a = [0] * 1000\n    b = [a] * 1000\n    c = [b] * 1000\n'
           '    d = [c] * 1000\n    e = [[[[0] * 1000] * 1000] * 1000] * 1000\n    x = d == e\n    say(text=str(x))\n')
    started = time.monotonic()
    err = run_program(src, "mobile", "empty", limits=Limits(wall_time_s=2.0)).error
    assert (err.code, err.line) == ("huge-loop", 8) and time.monotonic() - started < 1.0


def test_a_500_term_sum_is_a_valid_program():
    src = 'def add():\n    """A."""\n    x = ' + " + ".join(["1"] * 500) + "\n    say(text=str(x))\n"
    result = run_program(src, "mobile", "empty")
    assert result.ok, result.error
    assert result.trace[0]["args"]["text"] == "500"
    deeper = 'def add():\n    """A."""\n    x = ' + " + ".join(["1"] * 1500) + "\n"
    with pytest.raises(ProgramRejected) as e:
        run_program(deeper, "mobile", "empty")
    assert e.value.errors[0].code == "too-deep" and e.value.errors[0].line == 3


def test_text_a_program_may_print_stays_small():
    ok = ('def show():\n    """S."""\n    a = [1, 2, 3]\n    say(text=f"{a} {1.5:>6.2f} %s %5.1f" % ("x", 2.0))\n'
          '    say(text=str(round(2.345, 2)) + str(sum([1, 2], 3)))\n'
          '    b = [i * 0.5 for i in range(1000) for j in range(20)]\n'
          '    d = {"a": 1, (1, 2): 2}\n'
          '    say(text=str(min(b)) + str(max(b)) + str(b == b) + str(d[(1, 2)]) + str(len(b)))\n')
    result = run_program(ok, "mobile", "empty")
    assert result.ok, result.error
    assert [c["args"]["text"] for c in result.trace] == ["[1, 2, 3]   1.50 x   2.0", "2.356", "0.0499.5True220000"]


@pytest.mark.parametrize("name, exit_code", [("budget_while_never_breaks", 1), ("hook_replace_binop", 2),
                                             ("mem_format_precision", 1), ("cpu_comprehension_filter", 1)])
def test_the_cli_ends_a_hostile_program_with_one_clear_error(name, exit_code, tmp_path):
    out = tmp_path / "o"
    started = time.monotonic()
    r = subprocess.run([sys.executable, "-m", "genem.cli", "run", str(CORPUS / f"{name}.py"), "--robot", "mobile",
                        "--scenario", "empty", "--out", str(out)], capture_output=True, text=True, timeout=120)
    assert r.returncode == exit_code, r.stderr
    assert "Traceback" not in r.stderr + r.stdout
    assert time.monotonic() - started < 20.0
