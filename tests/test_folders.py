"""A behaviour folder is the user's: later rounds keep every file genem did not write, re-render the clips the
folder has, take in a hand-edited program.py as a round, and never keep a failed tune; behaviours that call motifs
or learned skills work in every command."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest


def genem(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "genem.cli", *args], capture_output=True, text=True, cwd=cwd,
                          timeout=180)


@pytest.fixture
def made(tmp_path) -> Path:
    """A composed behaviour (it calls the nod motif), made by the null backend, with a png and a user's note."""
    out = tmp_path / "nod"
    r = genem("generate", "Nod twice while glowing green.", "--backend", "null", "--out", str(out), "--render", "png")
    assert r.returncode == 0, r.stderr
    assert "nod(" in (out / "program.py").read_text()
    (out / "notes.txt").write_text("keep me")
    return out


def rounds(folder: Path) -> list[tuple[str, str]]:
    return [(r["kind"], r["text"]) for r in json.loads((folder / "behaviour.json").read_text())["rounds"]]


def test_tune_and_undo_keep_the_users_files_and_rerender_the_folders_clips(made):
    png = (made / "paths.png").stat().st_mtime_ns
    r = genem("tune", str(made), "--set", "nod_times=3")
    assert r.returncode == 0, r.stderr
    assert (made / "notes.txt").read_text() == "keep me"
    assert (made / "paths.png").stat().st_mtime_ns != png, "the png the folder had is rendered again"
    assert "nod_times: int = 3" in (made / "program.py").read_text()
    r = genem("feedback", str(made), "--undo")
    assert r.returncode == 0, r.stderr
    assert (made / "notes.txt").read_text() == "keep me" and (made / "paths.png").exists()
    assert "nod_times: int = 2" in (made / "program.py").read_text()


def test_a_hand_edit_becomes_a_round_instead_of_being_overwritten(made):
    program = made / "program.py"
    program.write_text(program.read_text().replace("nod_times: int = 2", "nod_times: int = 5"))
    r = genem("tune", str(made), "--set", "nod_depth=0.4")
    assert r.returncode == 0, r.stderr
    assert "edited by hand" in r.stdout
    assert [k for k, _ in rounds(made)] == ["generate", "edit", "tune"]
    text = program.read_text()
    assert "nod_times: int = 5" in text and "nod_depth: float = 0.4" in text
    trace = json.loads((made / "trace.json").read_text())
    assert sum(c["skill"] == "tilt_head" for c in trace["calls"]) >= 10  # five nods, down and up


def test_a_broken_hand_edit_is_reported_and_nothing_changes(made):
    program = made / "program.py"
    program.write_text(program.read_text() + "\n    launch_rocket()\n")
    before = {p.name: p.read_bytes() for p in made.iterdir()}
    r = genem("tune", str(made), "--set", "nod_depth=0.4")
    assert r.returncode == 2 and "edited by hand" in r.stderr and "launch_rocket" in r.stderr
    assert {p.name: p.read_bytes() for p in made.iterdir()} == before


def test_a_tune_that_breaks_the_run_is_not_kept(made, tmp_path):
    record = (made / "behaviour.json").read_text()
    # a 30-second nod pause makes the program outlast the simulated-time budget
    r = genem("tune", str(made), "--set", "nod_times=10", "--set", "nod_speed=0.1")
    if r.returncode == 0:
        pytest.skip("this tune still runs within the budget")
    assert r.returncode == 1 and "nothing was changed" in r.stderr
    assert (made / "behaviour.json").read_text() == record


def test_motif_behaviours_run_load_and_save_as_skills(made, tmp_path):
    r = genem("run", str(made / "program.py"), "--out", str(tmp_path / "again"))
    assert r.returncode == 0, r.stderr
    lib = tmp_path / "lib"
    r = genem("skills", "save", str(made), "--name", "green_nodder", "--library", str(lib))
    assert r.returncode == 0, r.stderr
    # a program calling that learned skill runs with --library, and a behaviour made with it can be tuned
    caller = tmp_path / "caller.py"
    caller.write_text('def greet(times: int = 1):\n    """Greet."""\n    for i in range(times):\n'
                      '        green_nodder()\n')
    assert genem("run", str(caller), "--out", str(tmp_path / "c0")).returncode == 2  # without the library
    r = genem("run", str(caller), "--out", str(tmp_path / "c1"), "--library", str(lib))
    assert r.returncode == 0, r.stderr


def test_feedback_uses_the_backend_that_made_the_behaviour(made, tmp_path):
    record = json.loads((made / "behaviour.json").read_text())
    assert record["backend"] == "null"
    r = genem("feedback", str(made), "Nod three times.")
    assert "SmolLM" not in r.stdout + r.stderr  # the null backend answered, not the embedded model
    assert json.loads((made / "behaviour.json").read_text())["backend"] == "null"
    replayed = json.loads((made / "behaviour.json").read_text())
    replayed["backend"] = "replay"
    (made / "behaviour.json").write_text(json.dumps(replayed))
    r = genem("feedback", str(made), "Nod three times.")
    assert r.returncode == 2 and "--replay" in r.stderr


def test_ok_is_earned_what_the_critic_misses_is_said_and_strict_exits_1(tmp_path):
    out = tmp_path / "q"
    # the quadruped cannot speak: the stated words cannot be in its run
    r = genem("generate", "Say 'hello' and beep twice.", "--robot", "quadruped", "--backend", "null", "--out",
              str(out), "--json")
    assert r.returncode == 0, r.stderr
    summary = json.loads(r.stdout)
    assert summary["ran"] and not summary["ok"] and any("hello" in m for m in summary["missing"])
    assert "critic did not find" in r.stderr
    r = genem("generate", "Say 'hello' and beep twice.", "--robot", "quadruped", "--backend", "null", "--out",
              str(tmp_path / "q2"), "--strict")
    assert r.returncode == 1 and "not done" in r.stderr
    r = genem("generate", "Beep twice.", "--backend", "null", "--out", str(tmp_path / "b"), "--strict")
    assert r.returncode == 0, r.stderr


def test_a_run_that_only_waits_is_not_ok():
    from genem.execution import run_program
    from genem.pipeline.critic import critique

    idle = run_program('def idle():\n    """I."""\n    for i in range(100):\n        p = nearest_person()\n'
                       '        wait(seconds=0.1)\n', "quadruped", "stop_by", name="idle")
    c = critique(idle, ["set_body_pose", "set_leds", "wait"])
    assert idle.ok and c.shortfalls() == ["the procedure's set_body_pose did not run",
                                          "the procedure's set_leds did not run",
                                          "nothing expressive ran (only waiting and looking for people)"]


def test_run_a_folder_reuses_its_robot_and_scenario(tmp_path):
    folder = tmp_path / "shake"
    assert genem("generate", "Shake your head twice.", "--robot", "quadruped", "--backend", "null",
                 "--scenario", "stop_by", "--out", str(folder)).returncode == 0
    r = genem("run", str(folder), "--out", str(tmp_path / "again"), "--json")
    assert r.returncode == 0, r.stderr
    summary = json.loads(r.stdout)
    assert summary["robot"] == "quadruped" and summary["scenario"] == "stop_by"
    empty = tmp_path / "empty"
    empty.mkdir()
    r = genem("run", str(empty), "--out", str(tmp_path / "x"))
    assert r.returncode == 2 and "behaviour.json" in r.stderr


@pytest.mark.parametrize("args", [["robots"], ["scenarios"], ["oracles"], ["skills", "list"], ["prefs", "list"],
                                  ["robots", "quadruped"], ["config", "show"]])
def test_every_listing_speaks_json(args):
    r = genem(*args, "--json")
    assert r.returncode == 0, r.stderr
    json.loads(r.stdout)


def test_a_corrupt_library_is_one_warning_and_generate_goes_on(tmp_path, monkeypatch):
    home = tmp_path / "home"
    home.mkdir()
    (home / "library.db").write_text("garbage, not a database")
    env = {**__import__("os").environ, "GENEM_HOME": str(home)}
    r = subprocess.run([sys.executable, "-m", "genem.cli", "generate", "Nod twice.", "--backend", "null", "--out",
                        str(tmp_path / "b")], capture_output=True, text=True, timeout=120, env=env)
    assert r.returncode == 0 and "not a readable GenEM library" in r.stderr and "Traceback" not in r.stderr
    r = subprocess.run([sys.executable, "-m", "genem.cli", "tune", str(tmp_path / "b"), "--set", "nod_times=3"],
                       capture_output=True, text=True, timeout=120, env=env)
    assert r.returncode == 0, r.stderr
    r = subprocess.run([sys.executable, "-m", "genem.cli", "skills", "list"], capture_output=True, text=True,
                       timeout=60, env=env)
    assert r.returncode == 2 and "move it away" in r.stderr
    assert (home / "library.db").read_text() == "garbage, not a database"
