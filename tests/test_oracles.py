"""The oracle animator's programs run, show their behaviour, and the checks tell behaviours apart."""

import ast
import textwrap
from functools import lru_cache

import numpy as np
import pytest

from genem.bench import CHECKS, CheckResult, run_check
from genem.bench.checks import down_up_cycles, swings, zigzag
from genem.execution import run_program, validate
from genem.oracle import BEHAVIOURS, behaviours_for, list_oracles, oracle_path, oracle_source, performs
from genem.robots import ROBOTS, load_robot
from genem.sim.scenarios import SCENARIOS

ROBOT_NAMES = list(ROBOTS)
NAMES = list(BEHAVIOURS)
PAIRS = [(r, b) for r in ROBOT_NAMES for b in NAMES if performs(r, b)]  # what each robot can perform
TARGET_DURATION_S = 25.0  # the animator's brief: keep each behaviour short
# A teaching session is approaching plus paying attention (the paper's footnote), so the teach oracle also
# shows attentive listening when it is run in the talking scenario.
ALLOWED_OVERLAP = {("teach", "attention")}


def program(body: str, name: str = "wrong") -> str:
    head = f'def {name}():\n    """A deliberately wrong or empty behaviour."""\n'
    return head + textwrap.indent(textwrap.dedent(body), "    ")


@lru_cache(maxsize=None)
def oracle_run(robot: str, oracle: str, scenario: str):
    return run_program(oracle_source(robot, oracle), robot=robot, scenario=scenario, name=oracle)


def own_run(robot: str, behaviour: str):
    return oracle_run(robot, behaviour, BEHAVIOURS[behaviour]["scenario"])


# --- the catalogue ------------------------------------------------------------------------------------------


def test_catalogue_matches_checks_and_scenarios():
    assert set(BEHAVIOURS) == set(CHECKS)
    assert len(BEHAVIOURS) == 12
    for name, spec in BEHAVIOURS.items():
        assert spec["scenario"] in SCENARIOS, name
        assert spec["check"] == CHECKS[name].__name__, name
        assert spec["instruction"].strip() and spec["summary"].strip(), name


def test_every_robot_has_an_oracle_for_each_behaviour_it_performs_and_no_other():
    assert list_oracles() == PAIRS
    assert behaviours_for("mobile") == behaviours_for("quadruped") == NAMES
    assert set(NAMES) - set(behaviours_for("reachy_mini")) == {"excuse", "follow", "approach"}  # they need a base
    for robot, behaviour in PAIRS:
        assert oracle_path(robot, behaviour).is_file()


def test_unknown_names_are_clear_key_errors():
    with pytest.raises(KeyError, match="unknown behaviour 'dance'.*nod.*teach"):
        oracle_source("mobile", "dance")
    with pytest.raises(KeyError, match="unknown robot 'drone'.*mobile.*quadruped"):
        oracle_source("drone", "nod")
    with pytest.raises(KeyError, match="no check for behaviour 'dance'"):
        run_check("dance", own_run("mobile", "nod"))


# --- the oracle programs ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("robot,behaviour", PAIRS)
def test_oracle_is_a_documented_parametrised_program(robot, behaviour):
    source = oracle_source(robot, behaviour)
    prog = validate(source, load_robot(robot), name=behaviour)
    assert prog.entry == behaviour
    assert len(prog.docstring) > 20
    assert len(prog.params) >= 3, "an animator exposes the timings and amplitudes worth tuning"
    assert all(v is not None for v in prog.params.values()), prog.params
    for fn in ast.parse(source).body:
        if isinstance(fn, ast.FunctionDef):
            assert ast.get_docstring(fn), f"helper {fn.name} has no docstring"


@pytest.mark.parametrize("robot,behaviour", PAIRS)
def test_oracle_runs_and_passes_its_check(robot, behaviour):
    r = own_run(robot, behaviour)
    assert r.ok, r.error
    assert r.trajectory.duration <= 60.0
    c = run_check(behaviour, r)
    assert isinstance(c, CheckResult)
    assert c.passed, str(c)
    assert len(c.details) >= 4 and all(d.startswith(("PASS", "note")) for d in c.details)


@pytest.mark.parametrize("robot,behaviour", PAIRS)
def test_oracle_is_short(robot, behaviour):
    assert own_run(robot, behaviour).trajectory.duration <= TARGET_DURATION_S


@pytest.mark.parametrize("robot,behaviour", PAIRS)
def test_oracle_with_other_parameters_still_runs(robot, behaviour):
    """Parameters are real knobs: scaling every numeric default by 0.8 still gives a valid run."""
    prog = validate(oracle_source(robot, behaviour), load_robot(robot), name=behaviour)
    params = {k: v * 0.8 for k, v in prog.params.items()
              if isinstance(v, float) and not k.endswith(("timeout", "time", "_for"))}
    r = run_program(oracle_source(robot, behaviour), robot=robot, scenario=BEHAVIOURS[behaviour]["scenario"],
                    name=behaviour, params=params)
    assert r.ok, r.error


def test_quadruped_oracles_never_speak_and_silent_behaviours_stay_silent():
    for behaviour in NAMES:
        assert not own_run("quadruped", behaviour).trajectory.events_of("say"), behaviour
    for behaviour in ("nod", "shake", "acknowledge_walk", "approach", "attention"):
        assert not own_run("mobile", behaviour).trajectory.events_of("say"), behaviour


def test_oracles_keep_their_distance_without_the_safety_layer():
    for robot, behaviour in PAIRS:
        r = own_run(robot, behaviour)
        assert not [i for i in r.interventions if i["kind"] in ("person_distance", "wall")], (robot, behaviour)


# --- what the trajectories look like ------------------------------------------------------------------------------


def test_mobile_nod_is_two_head_dips():
    tilt = own_run("mobile", "nod").trajectory.channel("head_tilt")
    cycles = down_up_cycles(tilt, 0.15)
    assert len(cycles) == 2
    assert tilt.max() == pytest.approx(0.3, abs=0.01)
    assert tilt[-1] == pytest.approx(0.0, abs=1e-6)


def test_quadruped_wake_goes_lying_sitting_standing_with_the_leds_coming_up():
    traj = own_run("quadruped", "wake").trajectory
    h = traj.channel("body_height")
    light = np.maximum(traj.channel("light_r"), traj.channel("light_g"))
    i_lie = int(np.argmin(h))
    assert h[i_lie] == pytest.approx(0.15, abs=0.01)
    i_sit = i_lie + int(np.argmax(np.abs(h[i_lie:] - 0.3) < 0.005))
    assert h[-1] == pytest.approx(0.5, abs=0.01)
    assert light[i_lie] < 0.05 and light[i_sit] > 0.9  # the LEDs come up while it rises to sitting
    assert traj.channel("body_pitch").max() >= 0.25  # the stretch


def test_excuse_waits_for_the_person_before_passing():
    for robot in (r for r in ROBOT_NAMES if performs(r, "excuse")):
        traj = own_run(robot, "excuse").trajectory
        py = np.asarray(traj.people["p1"]["y"])
        stepped = int(np.argmax(np.abs(py) > 0.5))
        x = traj.channel("base_x")
        assert x[:stepped].max() < 2.0  # held back at a polite distance until the way cleared
        assert x[-1] > 4.5


def test_follow_stays_behind_on_both_robots():
    for robot in (r for r in ROBOT_NAMES if performs(r, "follow")):
        traj = own_run(robot, "follow").trajectory
        d = traj.distance_to_person("p1")
        walking = np.asarray(traj.people["p1"]["walking"])
        assert 1.0 <= np.median(d[walking]) <= 1.6


# --- the checks reject wrong behaviour ---------------------------------------------------------------------------


@pytest.mark.parametrize("robot,behaviour", PAIRS)
@pytest.mark.parametrize("body", ["pass\n", "wait(seconds=20.0)\n"], ids=["empty", "idle"])
def test_doing_nothing_fails_every_check(robot, behaviour, body):
    r = run_program(program(body, "idle"), robot=robot, scenario=BEHAVIOURS[behaviour]["scenario"], name="idle")
    assert r.ok
    c = run_check(behaviour, r)
    assert not c.passed, str(c)
    assert c.failures


@pytest.mark.parametrize("robot,behaviour", PAIRS)
def test_other_oracles_fail_this_check(robot, behaviour):
    """Every other behaviour, performed in this behaviour's scenario, fails this behaviour's check."""
    scenario = BEHAVIOURS[behaviour]["scenario"]
    passing = [o for o in behaviours_for(robot) if o != behaviour and (o, behaviour) not in ALLOWED_OVERLAP
               and run_check(behaviour, oracle_run(robot, o, scenario)).passed]
    assert not passing, f"{passing} pass the {behaviour} check"


@pytest.mark.parametrize("robot", ROBOT_NAMES)
def test_named_confusions(robot):
    assert not run_check("follow", oracle_run(robot, "nod", "walk_away")).passed
    assert not run_check("approach", oracle_run(robot, "nod", "come_here")).passed
    assert not run_check("nod", oracle_run(robot, "shake", "empty")).passed
    assert not run_check("shake", oracle_run(robot, "nod", "empty")).passed
    assert not run_check("unrecoverable", oracle_run(robot, "recoverable", "empty")).passed
    assert not run_check("recoverable", oracle_run(robot, "unrecoverable", "empty")).passed


WRONG = [
    ("mobile", "approach", "p = nearest_person()\nnavigate_to(x=p.x, y=p.y)\n", "polite distance"),
    ("quadruped", "approach", "listen(timeout=5.0)\np = nearest_person()\nset_leds(color='blue', pattern='blink')\n"
                              "navigate_to(x=p.x, y=p.y)\n", "polite distance"),
    ("mobile", "attention", "p = nearest_person()\nlook_at_person(p)\nwait(seconds=10.0)\n", "nods"),
    ("quadruped", "attention", "rotate(angle=1.0)\nfor i in range(4):\n    set_body_pose(pitch=0.25)\n"
                               "    set_body_pose(pitch=0.0)\n    wait(seconds=2.0)\n", "looks at the speaker"),
    ("mobile", "excuse", "say(text='Excuse me')\nnavigate_to(x=6.0, y=0.0)\n", "comfortable gap"),
    ("quadruped", "excuse", "walk(distance=1.8)\nplay_sound(sound='beep')\nwait(seconds=3.0)\nwalk(distance=3.0)\n",
     "comfortable gap"),
    ("mobile", "unrecoverable", "set_light(color='red')\ntilt_head(angle=0.7, speed=0.3)\nwait(seconds=2.0)\n"
                                "set_light(color='green')\nlook_forward()\n", "the red stays"),
    ("mobile", "nod", "tilt_head(angle=0.3)\nwait(seconds=1.0)\n", "down-up cycle"),  # down, and stays down
    ("quadruped", "nod", "for i in range(2):\n    set_body_pose(pitch=0.1)\n    set_body_pose(pitch=0.0)\n",
     "down-up cycle"),
    ("mobile", "wake", "tilt_head(angle=0.7)\nwait(seconds=1.0)\nset_light(color='white')\nlook_forward()\n"
                       "pan_head(angle=0.8)\npan_head(angle=-0.8)\nlook_forward()\n", "light comes up gradually"),
    ("mobile", "follow", "wait(seconds=1.0)\nnavigate_to(x=5.5, y=3.0, speed=0.8)\n", "ends near"),
    ("quadruped", "follow", "wait(seconds=1.0)\np = nearest_person()\n"
                            "navigate_to_person(p, distance=0.5, speed=1.0, timeout=20.0)\n", "following distance"),
    ("mobile", "acknowledge_walk", "p = wait_for_person(max_distance=3.0)\nlook_at_person(p)\nsay(text='Hello!')\n"
                                   "tilt_head(angle=0.3)\nlook_forward()\n", "no speech"),
    ("mobile", "acknowledge_stop", "p = wait_for_person(max_distance=2.0, timeout=10.0)\nsay(text='Hello!')\n",
     "nods"),
    ("mobile", "teach", "for i in range(3):\n    s = listen(timeout=8.0)\n    say(text='OK')\n", "talk over"),
    ("quadruped", "recoverable", "set_leds(color='red')\nplay_sound(sound='sad')\nrotate(angle=0.6)\n"
                                 "set_leds(color='green')\n", "recovers to the start pose"),
    ("mobile", "shake", "pan_head(angle=0.5)\npan_head(angle=0.0)\n", "swing"),
    ("reachy_mini", "nod", "tilt_head(angle=0.3)\nwait(seconds=1.0)\n", "down-up cycle"),
    ("reachy_mini", "nod", "for i in range(2):\n    turn_body(angle=0.3)\n    tilt_head(angle=0.3)\n"
                           "    tilt_head(angle=0.0)\n    turn_body(angle=0.0)\n", "gaze stays ahead"),
    ("reachy_mini", "shake", "for i in range(2):\n    roll_head(angle=0.4)\n    roll_head(angle=-0.4)\n"
                             "roll_head(angle=0.0)\n", "swing"),  # rolling the head is a tilt, not a shake
    ("reachy_mini", "acknowledge_stop", "p = wait_for_person(max_distance=2.0, timeout=10.0)\n"
                                        "look_at_person(person=p)\nsay(text='Hello!')\n", "nods"),
    ("reachy_mini", "attention", "p = nearest_person()\nlook_at_person(person=p)\nwait(seconds=10.0)\n", "nods"),
    ("reachy_mini", "unrecoverable", "play_sound(sound='sad')\ntilt_head(angle=0.6, duration=2.0)\n"
                                     "play_sound(sound='happy')\nwait(seconds=2.0)\n", "no sign of recovery"),
    ("reachy_mini", "wake", "set_head_pose(duration=0.2)\nturn_body(angle=0.6)\nturn_body(angle=-0.6)\n"
                            "look_forward()\n", "rises gradually"),
]


@pytest.mark.parametrize("robot,behaviour,body,reason", WRONG, ids=[f"{r}-{b}" for r, b, _, _ in WRONG])
def test_plausible_wrong_programs_fail_for_the_right_reason(robot, behaviour, body, reason):
    r = run_program(program(body), robot=robot, scenario=BEHAVIOURS[behaviour]["scenario"], name="wrong")
    c = run_check(behaviour, r)
    assert not c.passed, str(c)
    assert any(reason in f for f in c.failures), str(c)


FAKED_SLEEP = {  # the old oracles' pre-roll: go to sleep first, then wake up, in a scenario where the robot is awake
    "mobile": "lights_off()\ntilt_head(angle=0.7)\nwait(seconds=1.0)\nfor i in range(8):\n"
              "    set_light(color='white', brightness=(i + 1) / 8)\n"
              "    tilt_head(angle=0.7 * (7 - i) / 8, speed=0.25)\n"
              "pan_head(angle=0.8)\npan_head(angle=-0.8)\nlook_forward()\nset_light(color='white')\n",
    "quadruped": "leds_off()\nlie_down()\nwait(seconds=1.0)\nfor i in range(6):\n"
                 "    set_leds(color='white', brightness=(i + 1) / 6)\n"
                 "    set_body_pose(height=-0.35 + 0.35 * (i + 1) / 6, speed_scale=0.15)\n"
                 "set_body_pose(yaw=0.45)\nset_body_pose(yaw=-0.45)\nstand()\nset_leds(color='white')\n",
    "reachy_mini": "set_antennas(left=3.0, right=3.0)\nset_head_pose(pitch=0.6, z=-0.04)\nwait(seconds=1.0)\n"
                   "for i in range(6):\n    set_head_pose(pitch=0.6 * (5 - i) / 6, z=-0.04 * (5 - i) / 6, duration=0.5)\n"
                   "set_antennas()\nturn_body(angle=0.6)\nturn_body(angle=-0.6)\nlook_forward()\n",
}


@pytest.mark.parametrize("robot", ROBOT_NAMES)
def test_wake_needs_a_robot_that_starts_asleep(robot):
    """Faking sleep first is not waking up: the check wants the scenario's sleeping start, from the first sample."""
    faked = run_program(program(FAKED_SLEEP[robot], "wake"), robot=robot, scenario="empty", name="wake")
    c = run_check("wake", faked)
    assert not c.passed and any("starts asleep" in f for f in c.failures), str(c)
    assert not run_check("wake", oracle_run(robot, "wake", "empty")).passed
    # the same program from a real sleep (it lies down / hangs its head where it already is) wakes up properly
    real = run_program(program(FAKED_SLEEP[robot], "wake"), robot=robot, scenario="asleep", name="wake")
    assert run_check("wake", real).passed, str(run_check("wake", real))


def test_a_run_that_stopped_with_an_error_fails():
    r = run_program(program("tilt_head(angle=0.3)\ntilt_head(angle=0.0)\ntilt_head(angle=0.3)\n"
                            "tilt_head(angle=0.0)\nx = 1 / 0\n"), scenario="empty", name="wrong")
    assert not r.ok
    c = run_check("nod", r)
    assert not c.passed and c.failures[0].startswith("FAIL: program stopped with an error")


def test_a_check_needs_its_person():
    c = run_check("follow", own_run("mobile", "nod"))
    assert not c.passed and any("has a person" in f for f in c.failures)


# --- the detection helpers -----------------------------------------------------------------------------------


def test_down_up_cycles_use_hysteresis():
    t = np.linspace(0, 4 * np.pi, 400)
    nods = 0.15 + 0.15 * np.sin(t - np.pi / 2)  # two cycles 0 -> 0.3 -> 0
    assert len(down_up_cycles(nods, 0.15)) == 2
    assert len(down_up_cycles(nods, 0.35)) == 0
    jitter = 0.05 * np.sin(10 * t)  # wiggles smaller than the threshold are ignored
    assert len(down_up_cycles(jitter, 0.15)) == 0
    assert len(down_up_cycles(nods + jitter * 0.2, 0.15)) == 2
    assert len(down_up_cycles(-nods, 0.15)) == 1  # up-down-up: only the complete down-up in the middle counts
    assert zigzag([], 0.1) == [] and down_up_cycles([0.0], 0.1) == []


def test_swings_count_side_to_side_between_extremes():
    x = np.concatenate([np.linspace(0, 0.5, 10), np.linspace(0.5, -0.5, 20), np.linspace(-0.5, 0.4, 20),
                        np.linspace(0.4, -0.4, 20), np.linspace(-0.4, 0.0, 10)])
    assert [round(s[2], 2) for s in swings(x, 0.3)] == [1.0, 0.9, 0.8]
    assert swings(np.linspace(0, 0.5, 10), 0.3) == []  # turning to one side is not a swing
