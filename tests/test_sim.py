"""Simulator, scenarios, trajectories (JSON, CSV), DTW and the safety layer."""

import csv
import json
import math

import numpy as np
import pytest

from genem.execution import run_program
from genem.sim import SCENARIOS, Trajectory, dtw
from tests.conftest import behaviour

REQUIRED_SCENARIOS = {"empty", "walk_by", "stop_by", "wave", "corridor_block", "come_here", "walk_away", "talking",
                      "teach"}


def test_all_scenarios_exist_and_people_move_as_scripted():
    assert REQUIRED_SCENARIOS <= set(SCENARIOS)
    r = run_program(behaviour("wait(seconds=8.0)"), "mobile", "walk_by")
    p = r.trajectory.people["p1"]
    assert p["y"][0] == pytest.approx(4.0) and p["y"][-1] < -3.5  # walked across
    assert all(p["walking"][1:r.trajectory.index_at(7.0)])


def test_people_say_their_lines_at_their_times():
    r = run_program(behaviour("wait(seconds=10.0)"), "mobile", "talking")
    lines = r.trajectory.events_of("person_say")
    assert [round(e["t"], 1) for e in lines] == [0.5, 4.0, 8.0]


def test_person_waits_for_the_robot_signal_in_the_corridor():
    quiet = run_program(behaviour("wait(seconds=10.0)"), "mobile", "corridor_block")
    assert quiet.trajectory.people["p1"]["y"][-1] == pytest.approx(0.0)  # still blocking
    asked = run_program(behaviour("move_forward(distance=1.5)\nsay(text='Excuse me')\nwait(seconds=4.0)"), "mobile",
                        "corridor_block")
    assert asked.trajectory.people["p1"]["y"][-1] == pytest.approx(0.75, abs=0.01)


def test_runs_are_deterministic():
    src = behaviour("p = wait_for_person()\nlook_at_person(person=p)\nnavigate_to_person(person=p)")
    a = run_program(src, "mobile", "stop_by").trajectory.to_dict()
    b = run_program(src, "mobile", "stop_by").trajectory.to_dict()
    assert a == b


def test_trajectory_json_schema_and_round_trip(tmp_path):
    r = run_program(behaviour("say(text='Hi')\nplay_sound(sound='beep')\nmove_forward(distance=0.3)"), "mobile",
                    "stop_by")
    path = tmp_path / "trajectory.json"
    r.trajectory.save(path)
    data = json.loads(path.read_text())
    assert {"rate_hz", "t", "channels", "events", "people"} <= set(data)
    assert data["rate_hz"] == 30
    assert all(len(v) == len(data["t"]) for v in data["channels"].values())
    assert [e["kind"] for e in data["events"]][:2] == ["say", "sound"]
    assert data["events"][0]["text"] == "Hi"
    assert np.allclose(np.diff(data["t"]), 1 / 30, atol=1e-3)
    back = Trajectory.load(path)
    assert back.to_dict() == r.trajectory.to_dict()


def test_csv_export(tmp_path):
    r = run_program(behaviour("move_forward(distance=0.3)"), "mobile", "walk_by")
    path = tmp_path / "t.csv"
    r.trajectory.save_csv(path)
    rows = list(csv.reader(path.open()))
    assert rows[0][:4] == ["t", "base_x", "base_y", "base_yaw"]
    assert "p1_x" in rows[0]
    assert len(rows) == len(r.trajectory.t) + 1
    assert float(rows[-1][1]) == pytest.approx(0.3)


def test_dtw_is_zero_for_same_and_grows_with_difference():
    nod = behaviour("tilt_head(angle=0.4)\ntilt_head(angle=0.0)\ntilt_head(angle=0.4)\ntilt_head(angle=0.0)")
    slow_nod = behaviour("tilt_head(angle=0.4, speed=0.8)\ntilt_head(angle=0.0, speed=0.8)\n"
                         "tilt_head(angle=0.4, speed=0.8)\ntilt_head(angle=0.0, speed=0.8)")
    shake = behaviour("pan_head(angle=0.5)\npan_head(angle=-0.5)\npan_head(angle=0.0)")
    a = run_program(nod).trajectory
    b = run_program(slow_nod).trajectory
    c = run_program(shake).trajectory
    channels = ["head_pan", "head_tilt"]
    assert dtw(a, a, channels=channels) == 0.0
    assert dtw(a, b, channels=channels) < dtw(a, c, channels=channels)
    with pytest.raises(KeyError, match="no channel"):
        dtw(a, b, channels=["body_pitch"])


# --- safety layer --------------------------------------------------------------------------------------------


def test_base_never_closer_than_min_distance_and_intervention_recorded():
    r = run_program(behaviour("move_forward(distance=5.0, speed=0.8)"), "mobile", "corridor_block")
    assert r.ok
    d = r.trajectory.distance_to_person("p1")
    assert d.min() >= 0.5 - 1e-6
    kinds = [x["kind"] for x in r.interventions]
    assert "person_distance" in kinds
    assert r.called("move_forward")[0]["interventions"], "the intervention is attributed to the call"


def test_min_distance_is_configurable():
    r = run_program(behaviour("move_forward(distance=5.0, speed=0.8)"), "mobile", "corridor_block",
                    min_person_distance=1.2)
    assert r.trajectory.distance_to_person("p1").min() >= 1.2 - 1e-6


def test_navigate_to_person_with_distance_below_minimum_is_still_safe():
    r = run_program(behaviour("p = nearest_person()\nnavigate_to_person(person=p, distance=0.5, timeout=8.0)"),
                    "mobile", "come_here", min_person_distance=0.8)
    assert r.trajectory.distance_to_person("p1").min() >= 0.8 - 1e-6


def test_walls_stop_the_base():
    r = run_program(behaviour("rotate(angle=1.5707963)\nmove_forward(distance=3.0)"), "mobile", "corridor_block")
    assert r.trajectory.channel("base_y").max() <= 1.0 - 0.3 + 1e-6
    assert any(x["kind"] == "wall" for x in r.interventions)


def test_joint_targets_clamped_when_code_asks_too_much():
    # Computed values get past static checks; the runtime check refuses them; the safety layer clamps the rest
    from genem.execution.safety import SafetyLayer
    from genem.robots import MOBILE

    layer = SafetyLayer(MOBILE)
    assert layer.clamp_joint_target("head_tilt", 5.0, 1.0) == 0.8
    assert layer.clamp_speed("head_tilt", 50.0, 3.0, 1.0) == 3.0
    assert layer.clamp_joint_target("head_pan", float("nan"), 1.0) == 0.0
    assert [x["kind"] for x in layer.interventions] == ["joint_limit", "velocity_limit", "joint_limit"]


def test_look_at_person_behind_clamps_pan_and_records_it():
    src = behaviour("rotate(angle=3.14159)\np = nearest_person()\nlook_at_person(person=p)")
    r = run_program(src, "mobile", "come_here")
    pan = r.trajectory.channel("head_pan")
    # after the half turn the person is at bearing 0.32 - pi = -2.82 rad, beyond the -2.6 rad pan limit
    assert pan.min() == pytest.approx(-2.6)
    clamp = [x for x in r.interventions if x["kind"] == "joint_limit"]
    assert clamp and clamp[0]["joint"] == "head_pan" and clamp[0]["requested"] == pytest.approx(-2.82, abs=0.01)


def test_simulated_time_budget():
    from genem.execution.sandbox import Limits

    r = run_program(behaviour("wait(seconds=10.0)\nwait(seconds=10.0)"), limits=Limits(sim_time_s=15.0))
    assert r.error.code == "budget-time" and r.error.line == 4
    assert r.trajectory.duration == pytest.approx(15.0, abs=1 / 30)
    assert math.isclose(r.called("wait")[1]["t_start"], 10.0, abs_tol=1e-6)


# --- start poses -----------------------------------------------------------------------------------------------


@pytest.mark.parametrize("robot,joint,value", [("mobile", "head_tilt", 0.7), ("quadruped", "body_height", 0.15)])
def test_asleep_scenario_starts_the_robot_in_its_sleeping_pose_with_the_light_off(robot, joint, value):
    from genem.robots import load_robot

    desc = load_robot(robot)
    assert SCENARIOS["asleep"].robot_pose == "asleep" and not SCENARIOS["asleep"].people
    assert desc.poses["asleep"][joint] == pytest.approx(value)
    traj = run_program(behaviour("wait(seconds=1.0)"), robot, "asleep").trajectory
    assert traj.channel(joint)[0] == pytest.approx(value) and traj.channel(joint)[-1] == pytest.approx(value)
    for name, v in desc.start_positions("asleep").items():
        assert traj.channel(name)[0] == pytest.approx(v), name
    assert max(traj.channel(c).max() for c in ("light_r", "light_g", "light_b")) == 0.0
    awake = run_program(behaviour("wait(seconds=1.0)"), robot, "empty").trajectory
    for j in desc.joints:  # without a pose every joint starts at its rest
        assert awake.channel(j.name)[0] == pytest.approx(j.rest), j.name


def test_a_sleeping_robot_moves_from_its_start_pose():
    r = run_program(behaviour("tilt_head(angle=0.0, speed=0.7)"), "mobile", "asleep")
    tilt = r.trajectory.channel("head_tilt")
    assert tilt[0] == pytest.approx(0.7) and tilt[-1] == pytest.approx(0.0)
    assert r.called("tilt_head")[0]["t_end"] == pytest.approx(1.0 + 1 / 30, abs=0.05)  # 0.7 rad at 0.7 rad/s
    q = run_program(behaviour("walk(distance=0.5)"), "quadruped", "asleep").trajectory  # stands up before walking
    assert q.channel("body_height")[0] == pytest.approx(0.15) and q.channel("body_height")[-1] == pytest.approx(0.5)
    assert q.channel("base_x")[-1] == pytest.approx(0.5)


def test_start_poses_are_checked_against_the_joints():
    from genem.robots import MOBILE, RobotDescription

    assert MOBILE.start_positions() == {j.name: j.rest for j in MOBILE.joints}
    with pytest.raises(KeyError, match="no start pose 'dancing'.*asleep"):
        MOBILE.start_positions("dancing")
    data = MOBILE.model_dump()
    with pytest.raises(ValueError, match="outside"):
        RobotDescription(**{**data, "poses": {"asleep": {"head_tilt": 2.0}}})
    with pytest.raises(ValueError, match="not a joint"):
        RobotDescription(**{**data, "poses": {"asleep": {"body_height": 0.2}}})


def _walk_in(tmp_path, to: tuple[float, float], start=(3.0, 0.0), walls: str = "") -> str:
    path = tmp_path / "walk_in.toml"
    path.write_text(f'name = "walk_in"\nsummary = "A person walks up to the robot and into its space."\n{walls}\n'
                    f'[[person]]\nid = "p1"\nat = [{start[0]}, {start[1]}]\nyaw = 3.14159\n'
                    f'script = [{{walk = [{to[0]}, {to[1]}]}}, {{stand = 20.0}}]\n')
    return str(path)


def test_a_person_who_walks_into_a_standing_robot_is_noted_and_the_robot_backs_off(tmp_path):
    r = run_program(behaviour("wait(seconds=6.0)"), "mobile", _walk_in(tmp_path, (0.2, 0.0)))
    assert r.ok, r.error
    closed = r.trajectory.events_of("person_closed_gap")
    assert len(closed) == 1 and closed[0]["person"] == "p1" and closed[0]["reaction"] == "stop, back off"
    assert closed[0]["distance"] < 0.5 and not closed[0]["robot_moving"]
    kinds = [x["kind"] for x in r.interventions]
    assert "person_approached" in kinds and "person_distance" not in kinds  # the person came, not the robot
    assert r.called("wait")[0]["interventions"][0]["kind"] == "person_approached"  # on the call it happened in
    backed = r.trajectory.events_of("backed_off")
    assert backed and backed[0]["ended"] == "clear"
    assert r.trajectory.channel("base_x")[-1] < -0.3  # it backed away (it faces the person: backwards)
    assert r.trajectory.distance_to_person("p1")[-1] >= 0.5 + 0.1 - 1e-6


def test_a_person_at_the_robots_side_makes_it_stop_without_backing_off(tmp_path):
    r = run_program(behaviour("wait(seconds=6.0)"), "mobile", _walk_in(tmp_path, (0.0, 0.25), start=(0.0, 3.0)))
    closed = r.trajectory.events_of("person_closed_gap")
    assert len(closed) == 1 and closed[0]["reaction"] == "stop"
    assert max(abs(x) for x in r.trajectory.channel("base_x")) < 1e-9


def test_backing_off_stops_at_a_wall(tmp_path):
    wall = '[[wall]]\nfrom = [-0.45, -2.0]\nto = [-0.45, 2.0]\n'
    r = run_program(behaviour("wait(seconds=6.0)"), "mobile", _walk_in(tmp_path, (0.1, 0.0), walls=wall))
    assert r.trajectory.events_of("person_closed_gap")[0]["reaction"] == "stop, back off"
    assert r.trajectory.events_of("backed_off")[0]["ended"] == "blocked"
    assert r.trajectory.channel("base_x").min() >= -0.45 + 0.3 - 1e-6  # never into the wall (radius 0.3)
    assert any(x["kind"] == "wall" for x in r.interventions)


def test_a_robot_driving_at_a_person_is_not_the_person_closing_the_gap():
    r = run_program(behaviour("move_forward(distance=5.0, speed=0.8)"), "mobile", "corridor_block")
    assert not r.trajectory.events_of("person_closed_gap")
    assert [x["kind"] for x in r.interventions] == ["person_distance"]


def test_a_moving_robot_stops_when_a_person_walks_into_it(tmp_path):
    r = run_program(behaviour("navigate_to(x=0.0, y=4.0, speed=0.3)"), "mobile",
                    _walk_in(tmp_path, (0.0, 0.0), start=(0.0, 2.5)))
    closed = r.trajectory.events_of("person_closed_gap")
    assert closed and closed[0]["robot_moving"]
    assert r.trajectory.channel("base_y")[-1] < 4.0  # the motion was stopped, not finished


def test_the_quadruped_backs_off_too(tmp_path):
    r = run_program(behaviour("wait(seconds=6.0)"), "quadruped", _walk_in(tmp_path, (0.2, 0.0)))
    assert r.trajectory.events_of("person_closed_gap")[0]["reaction"] == "stop, back off"
    assert r.trajectory.distance_to_person("p1")[-1] >= 0.6 - 1e-6


def test_the_critic_does_not_blame_the_robot_for_a_person_walking_into_it(tmp_path):
    from genem.pipeline.critic import critique

    r = run_program(behaviour("wait(seconds=6.0)"), "mobile", _walk_in(tmp_path, (0.2, 0.0)))
    assert not any("safety stop" in m for m in critique(r, []).unmet)
    r = run_program(behaviour("move_forward(distance=3.0, speed=0.5)"), "mobile", _walk_in(tmp_path, (2.0, 0.0)))
    assert any("safety stop" in m for m in critique(r, []).unmet)  # the robot drove at them


@pytest.mark.parametrize("robot, drive", [("mobile", "move_forward(distance=1.0)"), ("quadruped", "walk(distance=1.0)")])
def test_the_base_turns_to_a_world_heading_and_to_face_a_point(robot, drive):
    """face_heading turns back to the start heading after any turning; face_point faces a spot (here, the start)."""
    r = run_program(behaviour(f"rotate(angle=1.2)\nface_heading(heading=0.0)"), robot, "empty")
    assert r.ok and abs(r.trajectory.channel("base_yaw")[-1]) < 0.05
    r = run_program(behaviour(f"rotate(angle=-1.5707963)\n{drive}\nface_point(x=0.0, y=0.0)"), robot, "empty")
    assert r.ok and abs(r.trajectory.channel("base_yaw")[-1] - math.pi / 2) < 0.05
    assert abs(r.trajectory.channel("base_y")[-1] + 1.0) < 0.05
