"""Each skill's effect shows in the trajectory, with the timing its limits imply."""

import math

import numpy as np
import pytest

from genem.robots import MOBILE, QUADRUPED

DT = 1 / 30


def call(result, skill, n=0):
    return result.called(skill)[n]


def test_tilt_takes_the_time_its_speed_implies(run):
    r = run("tilt_head(angle=0.6, speed=1.5)\ntilt_head(angle=0.0, speed=3.0)")
    assert r.ok, r.error
    down, up = r.called("tilt_head")
    assert down["t_end"] - down["t_start"] == pytest.approx(0.4, abs=DT)
    assert up["t_end"] - up["t_start"] == pytest.approx(0.2, abs=DT)
    tilt = r.trajectory.channel("head_tilt")
    assert tilt.max() == pytest.approx(0.6)
    # never faster than commanded
    assert np.abs(np.diff(tilt)[: r.trajectory.index_at(0.4)]).max() <= 1.5 * DT + 1e-4


def test_pan_and_look_forward(run):
    r = run("pan_head(angle=1.0)\nlook_forward()")
    assert r.ok
    pan = r.trajectory.channel("head_pan")
    assert pan.max() == pytest.approx(1.0)
    assert pan[-1] == pytest.approx(0.0)


def test_move_forward_and_rotate(run):
    r = run("move_forward(distance=1.0, speed=0.5)\nrotate(angle=1.5707963, speed=1.0)\nmove_forward(distance=-0.5)")
    assert r.ok
    mv = r.called("move_forward")[0]
    assert mv["t_end"] - mv["t_start"] == pytest.approx(2.0, abs=DT)
    traj = r.trajectory
    assert traj.channel("base_x")[-1] == pytest.approx(1.0, abs=1e-3)
    assert traj.channel("base_y")[-1] == pytest.approx(-0.5, abs=1e-3)  # backed up after turning left
    assert traj.channel("base_yaw")[-1] == pytest.approx(math.pi / 2, abs=1e-3)
    assert np.abs(np.diff(traj.channel("base_x"))).max() <= 0.5 * DT + 1e-4


def test_full_turn_is_a_full_turn(run):
    r = run("rotate(angle=6.2831853, speed=1.5)")
    c = r.called("rotate")[0]
    assert c["t_end"] - c["t_start"] == pytest.approx(2 * math.pi / 1.5, abs=2 * DT)


def test_navigate_to_point(run):
    r = run("navigate_to(x=0.0, y=2.0, speed=0.8)")
    assert r.ok
    assert r.trajectory.channel("base_y")[-1] == pytest.approx(2.0, abs=1e-3)
    assert r.trajectory.channel("base_yaw")[-1] == pytest.approx(math.pi / 2, abs=1e-3)


def test_navigate_to_person_stops_at_distance_facing_them(run):
    r = run("p = nearest_person()\nnavigate_to_person(person=p, distance=1.0)", scenario="come_here")
    assert r.ok
    d = r.trajectory.distance_to_person("p1")
    assert d[-1] == pytest.approx(1.0, abs=0.1)
    last = r.trajectory.index_at(r.trajectory.duration)
    bx, by = r.trajectory.channel("base_x")[last], r.trajectory.channel("base_y")[last]
    heading = math.atan2(1.0 - by, 3.0 - bx)
    assert abs(r.trajectory.channel("base_yaw")[last] - heading) < 0.1


def test_light_runs_in_background_while_head_moves(run):
    r = run("set_light(color='green', pattern='blink', duration=2.0)\ntilt_head(angle=0.5, speed=0.5)\n"
            "tilt_head(angle=0.0, speed=0.5)")
    assert r.ok
    light = r.called("set_light")[0]
    assert light["t_end"] == light["t_start"]  # returned at once
    g = r.trajectory.channel("light_g")
    t = np.asarray(r.trajectory.t)
    moving = t < 2.0
    assert set(np.round(g[moving], 3)) == {0.0, 1.0}  # blinking while the head nods
    assert r.trajectory.channel("light_r").max() == 0.0
    assert g[t > 2.1].max() == 0.0  # off after its duration
    assert r.trajectory.channel("head_tilt").max() == pytest.approx(0.5)


@pytest.mark.parametrize("pattern", ["solid", "pulse", "wave"])
def test_light_patterns(run, pattern):
    r = run(f"set_light(color='red', pattern='{pattern}', brightness=0.8)\nwait(seconds=2.0)")
    red = r.trajectory.channel("light_r")[1:]
    assert red.max() == pytest.approx(0.8, abs=0.05)
    if pattern == "solid":
        assert red.min() == pytest.approx(0.8)
    else:
        assert red.max() - red.min() > 0.2


def test_lights_off(run):
    r = run("set_light(color='blue')\nwait(seconds=0.5)\nlights_off()\nwait(seconds=0.5)")
    b = r.trajectory.channel("light_b")
    assert b[r.trajectory.index_at(0.3)] > 0
    assert b[-1] == 0


def test_say_blocks_for_its_duration_and_is_an_event(run):
    r = run("say(text='Excuse me, may I pass?')\nsay(text='Thanks', wait=False)\ntilt_head(angle=0.3)")
    assert r.ok
    first = r.called("say")[0]
    assert first["t_end"] - first["t_start"] == pytest.approx(5 / 2.5, abs=DT)
    second = r.called("say")[1]
    assert second["t_end"] == second["t_start"]
    texts = [e["text"] for e in r.trajectory.events_of("say")]
    assert texts == ["Excuse me, may I pass?", "Thanks"]


def test_sounds_are_events(run):
    r = run("play_sound(sound='happy')\nplay_sound(sound='confused')")
    assert [e["sound"] for e in r.trajectory.events_of("sound")] == ["happy", "confused"]
    assert r.trajectory.duration >= 1.0  # the run plays the last sound out


def test_perception_fields(run):
    r = run("p = wait_for_person(max_distance=2.0, timeout=10.0)\nface_person(person=p)\nheard = listen(timeout=5)",
            scenario="stop_by")
    assert r.ok
    found = r.called("wait_for_person")[0]["result"]
    assert found["person"] == "p1" and found["distance"] <= 2.0


def test_listen_returns_what_was_said(run):
    r = run("text = listen(timeout=5.0)\nif text == 'Come here.':\n    tilt_head(angle=0.3)", scenario="come_here")
    assert r.called("listen")[0]["result"] == "Come here."
    assert r.called("tilt_head"), "the program saw the heard text"


def test_person_snapshot_fields(run):
    src = ("p = nearest_person()\nok = p.walking and p.distance > 2 and p.last_said == '' and not p.waving\n"
           "if ok:\n    tilt_head(angle=0.2)\n")
    r = run(src, scenario="walk_by")
    assert r.ok and r.called("tilt_head")


def test_person_stops_and_faces_the_robot(run):
    src = ("wait(seconds=6.0)\np = nearest_person()\nif p.facing_robot and not p.walking and abs(p.bearing) < 0.3:\n"
           "    tilt_head(angle=0.2)\n")
    r = run(src, scenario="stop_by")
    assert r.ok and r.called("tilt_head")


def test_waving_is_perceived(run):
    r = run("p = wait_for_person(max_distance=3.0)\nwait(seconds=2.0)\np = nearest_person()\n"
            "if p.waving:\n    tilt_head(angle=0.2)", scenario="wave")
    assert r.ok and r.called("tilt_head")


def test_wait_for_person_times_out_with_none(run):
    r = run("p = wait_for_person(max_distance=1.0, timeout=2.0)\nif p is None:\n    play_sound(sound='sad')")
    assert r.called("wait_for_person")[0]["t_end"] == pytest.approx(2.0, abs=DT)
    assert r.called("play_sound")


# --- quadruped -----------------------------------------------------------------------------------------------


def test_quadruped_sit_lie_stand(run):
    r = run("sit()\nlie_down()\nstand(speed_scale=1.0)", robot="quadruped")
    assert r.ok
    h = r.trajectory.channel("body_height")
    assert h.min() == pytest.approx(0.15)
    assert h[-1] == pytest.approx(0.5)
    stand = r.called("stand")[0]
    assert stand["t_end"] - stand["t_start"] == pytest.approx(0.35 / 0.3, abs=DT)


def test_quadruped_body_pose(run):
    r = run("set_body_pose(pitch=0.3, roll=-0.2, yaw=0.4, height=-0.1, speed_scale=1.0)", robot="quadruped")
    traj = r.trajectory
    assert traj.channel("body_pitch")[-1] == pytest.approx(0.3)
    assert traj.channel("body_roll")[-1] == pytest.approx(-0.2)
    assert traj.channel("body_yaw")[-1] == pytest.approx(0.4)
    assert traj.channel("body_height")[-1] == pytest.approx(0.4)


def test_quadruped_wave_leg_and_walk(run):
    r = run("wave_front_leg(leg='left', times=3)\nwalk(distance=1.0, speed=1.0)\ntranslate(left=0.5)",
            robot="quadruped")
    lift = r.trajectory.channel("leg_fl_lift")
    peaks = np.sum((lift[1:-1] >= lift[:-2]) & (lift[1:-1] > lift[2:]) & (lift[1:-1] > 0.25))
    assert peaks == 3  # three waves: up, dip, up, dip, up, then down
    assert r.trajectory.channel("leg_fr_lift").max() == 0
    assert r.trajectory.channel("base_x")[-1] == pytest.approx(1.0, abs=1e-3)
    assert r.trajectory.channel("base_y")[-1] == pytest.approx(0.5, abs=1e-3)


def test_quadruped_stands_up_before_walking(run):
    r = run("sit()\nwalk(distance=0.5)", robot="quadruped")
    walk = r.called("walk")[0]
    i = r.trajectory.index_at(walk["t_end"])
    assert r.trajectory.channel("body_height")[i] == pytest.approx(0.5)


def test_quadruped_leds_and_has_no_speech(run):
    r = run("set_leds(color='purple', pattern='pulse', duration=1.0)\nwait(seconds=1.5)", robot="quadruped")
    assert r.trajectory.channel("light_b").max() > 0.5
    assert QUADRUPED.skill("say") is None


@pytest.mark.parametrize("desc", [MOBILE, QUADRUPED])
def test_every_skill_is_implemented_with_its_parameters(desc):
    import inspect

    from genem.robots import robot_class

    cls = robot_class(desc.name)
    for skill in desc.skills:
        method = getattr(cls, skill.name)
        params = list(inspect.signature(method).parameters)[1:]
        assert params == [p.name for p in skill.params], skill.name


@pytest.mark.parametrize("desc", [MOBILE, QUADRUPED])
def test_channels_in_trajectory(desc, run):
    r = run("wait(seconds=0.2)", robot=desc.name)
    needed = {"base_x", "base_y", "base_yaw", "light_r", "light_g", "light_b"} | {j.name for j in desc.joints}
    assert needed <= set(r.trajectory.channels)
