"""Scenarios are data: the built-in ones are TOML files; a user's own file is validated, with errors naming the
line, and runs like a built-in one."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from genem.execution import run_program
from genem.sim.scenarios import SCENARIOS, ScenarioError, parse_scenario

ROOM = """name = "room"
summary = "A visitor walks up, says hi and waits."

[[wall]]
from = [-1.0, 2.0]
to = [6.0, 2.0]

[[person]]
id = "v"
at = [3.0, 1.0]
script = [
    {walk = [1.5, 0.2], speed = 0.8},
    {face_robot = true},
    {say = "Hi robot!"},
    {stand = 3.0},
]
"""


def genem(*args: str):
    return subprocess.run([sys.executable, "-m", "genem.cli", *args], capture_output=True, text=True, timeout=120)


def test_the_built_in_scenarios_are_files_in_the_package():
    assert {"empty", "asleep", "walk_by", "stop_by", "wave", "corridor_block", "come_here", "walk_away", "talking",
            "teach"} <= set(SCENARIOS)
    talking = SCENARIOS["talking"]
    assert [type(a).__name__ for a in talking.people[0].script][:2] == ["Until", "Say"]
    assert len(SCENARIOS["corridor_block"].walls) == 2 and SCENARIOS["asleep"].robot_pose == "asleep"


def test_a_users_scenario_runs(tmp_path):
    path = tmp_path / "room.toml"
    path.write_text(ROOM)
    s = parse_scenario(ROOM, "room.toml")
    assert s.people[0].id == "v" and s.walls and s.people[0].yaw == pytest.approx(-2.8198, abs=1e-3)  # faces (0,0)
    result = run_program('def hi():\n    """Hi."""\n    p = wait_for_person(max_distance=2.0, timeout=10.0)\n'
                         '    say(text="Hello!")\n', "mobile", str(path), name="hi")
    assert result.ok and any(e["kind"] == "person_say" for e in result.trajectory.events)
    r = genem("generate", "Say hello to the visitor.", "--scenario", str(path), "--backend", "null", "--out",
              str(tmp_path / "b"), "--json")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["scenario"] == str(path)
    assert genem("run", str(tmp_path / "b"), "--out", str(tmp_path / "c")).returncode == 0


@pytest.mark.parametrize("change, fragment", [
    (('{face_robot = true},', '{dance = 3},'), ":8: person 1: step 2 must name one action"),
    (('at = [3.0, 1.0]', 'at = [3.0]'), ":8: person 1: at must be [x, y]"),
    (('speed = 0.8', 'speed = 80.0'), "speed must be within"),
    (('from = [-1.0, 2.0]', 'from = [-1.0, 2.0, 3.0]'), ":4: wall 1"),
    (('summary', 'sumary'), "unknown key 'sumary'"),
    (('name = "room"', 'name = '), "line 1"),
    (('at = [3.0, 1.0]', 'at = [3.0, nan]'), "must be a number"),
])
def test_a_bad_scenario_file_names_the_line_and_what_is_wrong(tmp_path, change, fragment):
    text = ROOM.replace(*change)
    with pytest.raises(ScenarioError, match=fragment.replace("[", r"\[").replace("]", r"\]")):
        parse_scenario(text, "room.toml")
    path = tmp_path / "bad.toml"
    path.write_text(text)
    out = tmp_path / "never"
    r = genem("run", "--oracle", "nod", "--scenario", str(path), "--out", str(out))
    assert r.returncode == 2 and "bad.toml" in r.stderr and not out.exists()


def test_scenarios_show_prints_the_toml_to_start_from():
    r = genem("scenarios", "show", "corridor_block")
    assert r.returncode == 0 and "[[wall]]" in r.stdout and "await_signal" in r.stdout
    r = genem("scenarios", "show", "nowhere")
    assert r.returncode == 2 and "unknown scenario" in r.stderr
