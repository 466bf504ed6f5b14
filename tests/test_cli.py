"""The `genem` command line: outputs, exit codes and bad input."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import behaviour


def genem(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "genem.cli", *args], capture_output=True, text=True, cwd=cwd,
                          timeout=120)


@pytest.fixture
def program(tmp_path):
    path = tmp_path / "nod.py"
    path.write_text(behaviour("for i in range(times):\n    tilt_head(angle=depth)\n    tilt_head(angle=0.0)\n",
                              name="nod", params="times: int = 2, depth: float = 0.3"))
    return path


def test_robots_and_scenarios_listing():
    r = genem("robots")
    assert r.returncode == 0 and "mobile" in r.stdout and "quadruped" in r.stdout
    api = genem("robots", "mobile")
    assert api.returncode == 0 and "def tilt_head(" in api.stdout and "class Person" in api.stdout
    quad = genem("robots", "quadruped")
    assert "def wave_front_leg(" in quad.stdout and "def say(" not in quad.stdout
    s = genem("scenarios")
    assert s.returncode == 0 and "corridor_block" in s.stdout


def test_run_program_writes_outputs(program, tmp_path):
    out = tmp_path / "out"
    r = genem("run", str(program), "--robot", "mobile", "--scenario", "walk_by", "--out", str(out),
              "--set", "depth=0.5", "--json")
    assert r.returncode == 0, r.stderr
    summary = json.loads(r.stdout)
    assert summary["ok"] and summary["behaviour"] == "nod"
    trace = json.loads((out / "trace.json").read_text())
    assert trace["params"] == {"times": 2, "depth": 0.5}
    assert [c["skill"] for c in trace["calls"]] == ["tilt_head"] * 4
    traj = json.loads((out / "trajectory.json").read_text())
    assert max(traj["channels"]["head_tilt"]) == pytest.approx(0.5)
    assert (out / "trajectory.csv").exists()
    assert not list(tmp_path.glob(".out.*")), "no temporary folders left behind"


def test_rejected_program_exit_2_with_errors_json(tmp_path):
    bad = tmp_path / "bad.py"
    bad.write_text(behaviour("import os\ntilt_head(angle=3.0)"))
    out = tmp_path / "out"
    r = genem("run", str(bad), "--out", str(out))
    assert r.returncode == 2
    assert "line 3" in r.stderr and "import" in r.stderr
    errors = json.loads((out / "errors.json").read_text())["errors"]
    assert {e["code"] for e in errors} == {"forbidden-import", "argument-range"}
    assert not (out / "trajectory.json").exists()


def test_runtime_failure_exit_1_keeps_outputs(tmp_path):
    prog = tmp_path / "loop.py"
    prog.write_text(behaviour("n = 0\nwhile n >= 0:\n    wait(seconds=5.0)"))
    out = tmp_path / "out"
    r = genem("run", str(prog), "--out", str(out), "--time-limit", "12")
    assert r.returncode == 1
    assert json.loads((out / "errors.json").read_text())["errors"][0]["code"] == "budget-time"
    assert json.loads((out / "trace.json").read_text())["ok"] is False


@pytest.mark.parametrize("args,fragment", [
    (["run", "MISSING.py"], "not found"),
    (["run", "{prog}", "--robot", "hexapod"], "unknown robot 'hexapod'"),
    (["run", "{prog}", "--scenario", "moon"], "unknown scenario 'moon'"),
    (["run", "--oracle", "dance"], "unknown oracle behaviour 'dance'"),
    (["run", "{prog}", "--render", "avi"], "unknown render format avi"),
    (["run", "{prog}", "--set", "depth"], "NAME=VALUE"),
    (["run", "{prog}", "--set", "depht=1"], "no parameter 'depht'"),
    (["run", "{latin1}"], "not UTF-8"),
    (["run", "{syntax}"], "syntax error"),
    (["run"], "either a PROGRAM"),
    (["robots", "hexapod"], "unknown robot"),
])
def test_bad_input_one_clear_line_exit_2_no_output(args, fragment, tmp_path, program):
    latin1 = tmp_path / "latin1.py"
    latin1.write_bytes("def f():\n    say(text='caf\xe9')\n".encode("latin-1"))
    syntax = tmp_path / "syntax.py"
    syntax.write_text("def f(:\n")
    out = tmp_path / "never"
    args = [a.format(prog=program, latin1=latin1, syntax=syntax) for a in args]
    r = genem(*args, "--out", str(out)) if args[0] == "run" else genem(*args)
    assert r.returncode == 2
    assert fragment in r.stderr
    if fragment != "syntax error":  # a rejected program gets errors.json, nothing else
        assert not out.exists()
    else:
        assert sorted(p.name for p in out.iterdir()) == [".genem.json", "errors.json", "program.py"]


def test_a_folder_with_files_is_refused_and_force_replaces_only_genems_files(program, tmp_path):
    out = tmp_path / "out"
    assert genem("run", str(program), "--out", str(out), "--render", "png").returncode == 0
    (out / "notes.txt").write_text("mine")
    again = genem("run", str(program), "--out", str(out))
    assert again.returncode == 2 and "--force" in again.stderr
    assert (out / "paths.png").exists() and (out / "notes.txt").read_text() == "mine"
    assert genem("run", str(program), "--out", str(out), "--force").returncode == 0
    names = sorted(p.name for p in out.iterdir())
    assert "notes.txt" in names and "paths.png" not in names, "genem's own stale clip goes, the user's file stays"
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "keep.py").write_text("x = 1\n")
    assert genem("run", str(program), "--out", str(mine)).returncode == 2
    assert genem("run", str(program), "--out", str(mine), "--force").returncode == 0
    assert (mine / "keep.py").read_text() == "x = 1\n"


def test_the_current_folder_is_never_a_target(program, tmp_path):
    work = tmp_path / "work"
    work.mkdir()
    (work / "my.py").write_text(program.read_text())
    for target in (".", str(work), ".."):
        r = genem("run", "my.py", "--out", target, "--force", cwd=work)
        assert r.returncode == 2 and "current folder" in r.stderr, (target, r.stderr)
    assert sorted(p.name for p in work.iterdir()) == ["my.py"]


def test_text_from_programs_and_users_is_printed_as_text_not_markup(tmp_path):
    prog = tmp_path / "mk.py"
    prog.write_text('def attack():\n    """A [/INST] [bold red]x[/]."""\n'
                    '    say(text="[/INST] \\x1b[31mred\\x1b[0m [/]")\n')
    r = genem("run", str(prog), "--out", str(tmp_path / "o"))
    assert r.returncode == 0, r.stderr
    assert "\x1b" not in r.stdout and "MarkupError" not in r.stderr
    r = genem("run", "--oracle", "nod", "--out", str(tmp_path / "o2"), "--set", "[/]=1")
    assert r.returncode == 2 and "[/]=1" in r.stderr and "Traceback" not in r.stderr
    from genem.cli import _t

    assert _t("[/INST]\x1b[2J") == "\\[/INST][2J"


def test_a_bom_is_read_a_huge_file_is_not_and_a_file_cannot_be_a_parent(tmp_path):
    bom = tmp_path / "bom.py"
    bom.write_bytes(b"\xef\xbb\xbf" + b'def nod():\n    """N."""\n    tilt_head(angle=0.3)\n')
    assert genem("run", str(bom), "--out", str(tmp_path / "o")).returncode == 0
    r = genem("run", str(bom), "--out", str(bom / "x"))
    assert r.returncode == 2 and "is a file, not a folder" in r.stderr
    big = tmp_path / "big.py"
    with open(big, "wb") as f:
        f.truncate(1 << 30)  # a sparse 1 GB file: refused from its size, never read
    r = genem("run", str(big), "--out", str(tmp_path / "o2"))
    assert r.returncode == 2 and "at most" in r.stderr and not (tmp_path / "o2").exists()
