"""Reachy Mini as the third embodiment: its description (skills, limits from the SDK), what is derived from it
(API listing, capability text, grammars, validator), its simulated body (timed head, body and antenna moves; a
base that never moves, with the safety layer), its render (MJCF, clip, map, studio scene) and the command line."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import imageio.v2 as imageio
import numpy as np
import pytest

from genem.execution import ProgramRejected, run_program, validate
from genem.pipeline.grammars import code_grammar, procedure_grammar
from genem.robots import ROBOTS, load_robot
from genem.sim.render import render
from tests.conftest import behaviour

ROBOT = "reachy_mini"
DESC = load_robot(ROBOT)
TAIL = 0.5 + 1 / 30  # the runner records half a second after the program ends, and a move takes one tick more
CHANNELS = ["head_z", "head_roll", "head_pitch", "head_yaw", "body_yaw", "antenna_left", "antenna_right"]


def run(body: str, scenario: str = "empty"):
    result = run_program(behaviour(body), ROBOT, scenario)
    assert result.ok, result.error
    return result


def ch(result, name: str) -> np.ndarray:
    return np.asarray(result.trajectory.channel(name))


# --- the description and what is derived from it -----------------------------------------------------------------


def test_registered_with_the_contracted_joints_and_the_sdk_limits():
    assert ROBOT in ROBOTS
    assert [j.name for j in DESC.joints] == CHANNELS
    j = {x.name: x for x in DESC.joints}
    for name in ("head_roll", "head_pitch"):
        assert (j[name].min, j[name].max) == (-math.radians(40), math.radians(40))
    assert j["head_yaw"].max == pytest.approx(math.radians(65))  # the head-to-body yaw limit
    assert j["body_yaw"].max == pytest.approx(math.radians(160))
    assert j["antenna_left"].max == 3.05 and j["antenna_right"].min == -3.05
    assert j["head_z"].unit == "m" and j["head_z"].min < -0.04 < 0.02 < j["head_z"].max
    assert DESC.max_linear_speed == 0.0 and DESC.max_angular_speed == 0.0
    asleep = DESC.start_positions("asleep")
    assert asleep["head_pitch"] > 0.45 and asleep["antenna_left"] == 3.05 and asleep["antenna_right"] == -3.05
    assert DESC.signals.nod == "head_pitch" and DESC.signals.gaze == ["body_yaw", "head_yaw"]


def test_skills_have_no_base_and_no_light_but_speech_sound_and_perception():
    groups = {s.group for s in DESC.skills}
    assert "base" not in groups and "light" not in groups
    names = set(DESC.skill_names)
    assert {"say", "play_sound", "get_people", "nearest_person", "wait_for_person", "listen", "wait"} <= names
    assert {"set_head_pose", "tilt_head", "pan_head", "roll_head", "look_at_person", "look_forward", "turn_body",
            "set_antennas", "wiggle_antennas"} <= names
    assert not names & {"rotate", "face_person", "navigate_to", "move_forward", "set_light", "lights_off"}
    for s in DESC.skills:
        for p in s.params:
            if p.type in ("int", "float"):
                assert p.min is not None and p.max is not None and p.min <= (p.default if not p.required else p.min)


def test_prompt_texts_and_grammars_are_derived_from_the_description():
    api = DESC.api_listing()
    assert "def set_head_pose(roll: float = 0.0, pitch: float = 0.0, yaw: float = 0.0, z: float = 0.0" in api
    assert "class Person" in api and "def set_light(" not in api and "def rotate(" not in api
    text = DESC.capability_text()
    assert "cannot drive" in text and "- wiggle_antennas:" in text
    grammar = code_grammar(DESC)
    assert '"set_head_pose("' in grammar and '"wiggle_antennas("' in grammar and '"set_light("' not in grammar
    assert '"mirrored="' in grammar
    proc = procedure_grammar(DESC.skill_names)
    assert '"turn_body"' in proc and '"navigate_to"' not in proc


def test_validator_knows_this_robot_only():
    validate(behaviour("set_head_pose(pitch=0.3, duration=0.5)\nwiggle_antennas(times=2)\n"), DESC)
    for call in ("rotate(angle=1.0)", "set_light(color='red')", "move_forward(distance=1.0)", "sit()"):
        with pytest.raises(ProgramRejected):
            validate(behaviour(call + "\n"), DESC)
    with pytest.raises(ProgramRejected, match="duration"):
        validate(behaviour("tilt_head(angle=0.3, speed=1.0)\n"), DESC)  # this body takes durations
    with pytest.raises(ProgramRejected, match="above the range"):
        validate(behaviour("tilt_head(angle=1.2)\n"), DESC)  # beyond +-40 deg
    r = run_program(behaviour("a = 0.6\nturn_body(angle=a * 5)\n"), ROBOT, "empty")  # beyond +-160 deg, at run time
    assert not r.ok and r.error.code == "argument-range" and r.error.argument == "angle"


# --- the simulated body -------------------------------------------------------------------------------------------


def test_moves_take_their_duration_and_arrive_together():
    r = run("set_head_pose(roll=0.2, pitch=0.3, yaw=-0.5, z=0.01, duration=1.0)\n")
    assert r.trajectory.duration == pytest.approx(1.0 + TAIL, abs=0.04)
    i = r.trajectory.index_at(0.5)
    for name, target in (("head_roll", 0.2), ("head_pitch", 0.3), ("head_yaw", -0.5), ("head_z", 0.01)):
        assert ch(r, name)[-1] == pytest.approx(target, abs=1e-4)
        assert ch(r, name)[i] == pytest.approx(target / 2, abs=0.02 * abs(target) + 1e-3)  # all halfway at 0.5 s
    fast = run("turn_body(angle=2.0, duration=0.1)\n")  # the body's 2 rad/s limit wins, quietly
    assert fast.trajectory.duration == pytest.approx(1.0 + TAIL, abs=0.04) and not fast.interventions


def test_single_axis_skills_keep_the_rest_of_the_pose():
    r = run("set_head_pose(yaw=0.6, roll=0.2)\ntilt_head(angle=0.3)\npan_head(angle=-0.4)\nroll_head(angle=-0.1)\n")
    assert ch(r, "head_pitch")[-1] == pytest.approx(0.3) and ch(r, "head_yaw")[-1] == pytest.approx(-0.4)
    assert ch(r, "head_roll")[-1] == pytest.approx(-0.1)
    r = run("set_head_pose(pitch=0.2)\nturn_body(angle=1.0)\n")
    assert ch(r, "head_pitch")[-1] == pytest.approx(0.2) and ch(r, "head_yaw")[-1] == 0.0  # the head rides along


def test_antenna_skills_are_outwards_positive_channels_are_the_sdks_angles():
    r = run("set_antennas(left=0.5, right=0.5)\n")
    assert ch(r, "antenna_left")[-1] == pytest.approx(0.5) and ch(r, "antenna_right")[-1] == pytest.approx(-0.5)
    r = run("set_antennas(left=-0.3, right=1.0)\n")
    assert ch(r, "antenna_left")[-1] == pytest.approx(-0.3) and ch(r, "antenna_right")[-1] == pytest.approx(-1.0)


@pytest.mark.parametrize("x,y", [(1.5, 0.3), (0.2, 1.5), (-1.0, -1.0), (-1.5, 0.1)])
def test_look_at_person_turns_head_and_body_within_their_limits(tmp_path, x, y):
    scenario = tmp_path / "spot.toml"
    scenario.write_text(f'name = "spot"\nsummary = "Someone stands still."\n[[person]]\nid = "p1"\nat = [{x}, {y}]\n'
                        'facing = "robot"\n', encoding="utf-8")
    result = run_program(behaviour("look_at_person(person=nearest_person(), duration=1.0)\n"), ROBOT, str(scenario))
    assert result.ok, result.error
    gaze = ch(result, "body_yaw")[-1] + ch(result, "head_yaw")[-1]
    bearing = math.atan2(y, x)
    if abs(bearing) <= math.radians(160 + 65):
        assert abs((gaze - bearing + math.pi) % (2 * math.pi) - math.pi) < 0.01
    assert abs(ch(result, "head_yaw")).max() <= math.radians(65) + 1e-6
    assert ch(result, "head_pitch")[-1] < 0  # looks up at a standing person's face
    if abs(bearing) < 0.6:
        assert np.all(ch(result, "body_yaw") == 0.0)  # a person ahead is looked at with the head alone


def test_the_base_never_moves_and_a_person_walking_into_it_is_noted(tmp_path):
    scenario = tmp_path / "close.toml"
    scenario.write_text('name = "close"\nsummary = "Someone walks right up."\n[[person]]\nid = "p1"\nat = [2.0, 0.0]\n'
                        'facing = "robot"\nscript = [{walk = [0.3, 0.0], speed = 0.8}, {stand = 1.0}]\n',
                        encoding="utf-8")
    result = run_program(behaviour("for i in range(20):\n    look_at_person(person=nearest_person(), duration=0.2)\n"),
                         ROBOT, str(scenario))
    assert result.ok, result.error
    for base in ("base_x", "base_y", "base_yaw"):
        assert np.all(ch(result, base) == 0.0)
    closed = result.trajectory.events_of("person_closed_gap")
    assert closed and "back off" not in closed[0]["reaction"]  # it cannot back off, and does not try
    assert not result.trajectory.events_of("backed_off")


# --- rendering, the studio scene and the command line --------------------------------------------------------------


@pytest.fixture(scope="module")
def clip(tmp_path_factory):
    result = run_program(behaviour("say(text='Hi!', wait=False)\nset_head_pose(pitch=0.4, yaw=0.5, duration=0.6)\n"
                                   "set_antennas(left=1.0, right=1.0)\nturn_body(angle=1.0)\n"), ROBOT, "stop_by")
    assert result.ok, result.error
    out = tmp_path_factory.mktemp("reachy_render")
    return result, render(result.trajectory, out, {"mp4", "png", "html"}, fps=30)


def test_renders_mp4_png_and_html(clip):
    result, paths = clip
    assert set(paths) == {"mp4", "png", "html"} and all(p.stat().st_size > 1000 for p in paths.values())
    frames = imageio.mimread(paths["mp4"], memtest=False)
    assert len(frames) == pytest.approx(result.trajectory.duration * 30, abs=2)
    first, last = frames[0].astype(int), frames[-1].astype(int)
    assert np.abs(first - last).sum(axis=2).astype(bool).sum() > 30  # the head and antennas moved on screen
    assert "reachy_mini" in paths["html"].read_text(encoding="utf-8")


def test_the_model_is_posed_from_the_channels(clip):
    import mujoco

    from genem.sim.render.mjcf import ROBOTS as MODELLED, scene_model
    from genem.sim.render.scene import sample
    from genem.sim.render.bodies import frames, geometry

    assert ROBOT in MODELLED
    result, _ = clip
    sm = scene_model(ROBOT, 1)
    poses = sm.poses(sample(result.trajectory, 30))
    data = mujoco.MjData(sm.model)
    poses.apply(sm.model, data, len(poses.qpos) - 1)
    head = data.xmat[sm.model.body("head").id].reshape(3, 3)
    forward = head[:, 0]  # the face's direction in the world
    assert forward[2] < -0.3  # pitched down
    assert math.atan2(forward[1], forward[0]) == pytest.approx(1.5, abs=0.05)  # body 1.0 + head 0.5 to the left
    tip = data.xpos[sm.model.body("antenna_left_link").id]
    root = data.xpos[sm.model.body("head").id]
    assert data.xpos[sm.model.body("antenna_left_link").id][2] > 0.75  # on the table
    assert np.linalg.norm(tip - root) < 0.1
    geo = geometry(result.trajectory)
    assert {"head", "torso", "antenna_left_link", "antenna_right_link"} <= {b["name"] for b in geo["bodies"]}
    assert not any(g["light"] for g in geo["geoms"])
    f = frames(result.trajectory, fps=10)
    assert len(f["pos"]) == len(f["t"]) and f["pos"][0] != f["pos"][-1]


def test_studio_accepts_the_robot():
    from pydantic import ValidationError

    from genem.studio.server import GenerateBody

    assert GenerateBody(instruction="Nod.", robot="reachy_mini").robot == ROBOT
    with pytest.raises(ValidationError):
        GenerateBody(instruction="Nod.", robot="r2d2")


def test_genem_run_and_robots_on_the_command_line(tmp_path):
    program = tmp_path / "hello.py"
    program.write_text(behaviour("tilt_head(angle=depth)\ntilt_head(angle=0.0)\nwiggle_antennas(times=2)\n"
                                 "say(text='Hello!')\n", name="hello", params="depth: float = 0.3"), encoding="utf-8")
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "genem.cli", "run", str(program), "--robot", ROBOT, "--scenario", "stop_by",
           "--out", str(out), "--set", "depth=0.4", "--render", "png", "--json"]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["ok"]
    traj = json.loads((out / "trajectory.json").read_text())
    assert traj["robot"] == ROBOT and max(traj["channels"]["head_pitch"]) == pytest.approx(0.4)
    assert (out / "paths.png").stat().st_size > 1000
    api = subprocess.run([sys.executable, "-m", "genem.cli", "robots", ROBOT], capture_output=True, text=True,
                         timeout=120)
    assert api.returncode == 0 and "def set_antennas(" in api.stdout and "def set_light(" not in api.stdout


# --- its worked examples and the benchmark --------------------------------------------------------------------


def test_its_worked_examples_of_the_benchmark_behaviours_pass_their_checks():
    from genem.bench import run_check
    from genem.oracle import behaviours_for
    from genem.pipeline.examples import load_examples

    bank = {e.name: e for e in load_examples() if ROBOT in e.robots}
    served = behaviours_for(ROBOT)
    assert served and set(served) <= set(bank)
    for name in served:
        result = run_program(bank[name].robots[ROBOT].code, ROBOT, bank[name].scenario, name=name)
        check = run_check(name, result)
        assert check.passed, str(check)
