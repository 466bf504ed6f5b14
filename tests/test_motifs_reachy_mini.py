"""Reachy Mini's expressive motifs (genem/robots/reachy_mini/motifs/*.py): each parses as a motif, runs within the
robot's limits, and does what its name and its parameters say, judged on the trajectory by the bench predicates
and checks (which read Reachy Mini's nod channel, head_pitch, and its gaze, body_yaw + head_yaw)."""

from importlib import resources

import numpy as np
import pytest

from genem.bench.checks import check_attention, check_nod, check_shake, check_wake
from genem.bench.predicates import evaluate
from genem.execution import run_program
from genem.robots import load_robot
from genem.robots.motifs import motif_code, motif_skills, parse_motif

ROBOT = "reachy_mini"
FOLDER = resources.files("genem.robots.reachy_mini").joinpath("motifs")
FILES = sorted(f.name[:-3] for f in FOLDER.iterdir() if f.name.endswith(".py") and f.name != "__init__.py")
DESC = load_robot(ROBOT)

# The names shared with the mobile robot's and the quadruped's libraries wherever the body can do the thing (the
# composer picks motifs by name and summary); none of the driving or light motifs, as Reachy Mini has neither.
SHARED = ["nod", "shake_head", "bow", "glance", "look_around", "look_up", "look_down", "turn_to_person", "perk_up",
          "droop", "startle", "tilt_curious", "turn", "beep", "play_happy", "play_sad", "chime", "say_words",
          "greet_hello", "wave_hello", "hold_still", "wait_patiently", "celebrate", "sigh", "shiver",
          "listen_and_nod", "get_attention", "watch_person", "apologise", "think", "shy", "confused",
          "fall_asleep", "wake_up", "say_goodbye", "comfort", "warn", "await_person", "let_them_finish",
          "wait_until_leaving"]
NEEDS_PERSON = ["turn_to_person", "watch_person", "greet_hello", "wave_hello", "wait_patiently", "listen_and_nod",
                "get_attention", "apologise", "say_goodbye", "comfort", "await_person"]
SILENT = ["nod", "shake_head", "bow", "glance", "look_around", "look_up", "look_down", "watch_person",
          "turn_to_person", "perk_up", "droop", "startle", "tilt_curious", "wave_hello", "hold_still",
          "wait_patiently", "sigh", "shiver", "listen_and_nod", "think", "shy", "fall_asleep", "wake_up", "dance",
          "turn"]

CODE = motif_code(ROBOT)


def run(call: str, scenario: str = "empty"):
    return run_program(f'def t():\n    """t."""\n    {call}\n', ROBOT, scenario, learned=CODE)


def holds(result, *specs) -> None:
    verdict = evaluate(result, list(specs))
    assert verdict.passed, str(verdict)


def channel(result, name: str) -> np.ndarray:
    return np.asarray(result.trajectory.channel(name))


# --- the library --------------------------------------------------------------------------------------------------


def test_the_shared_names_exist_and_use_only_this_body():
    assert len(FILES) >= 30
    for name in SHARED:
        assert name in FILES, f"no motif {name}"
    assert {s.name for s in motif_skills(ROBOT)} == set(FILES)
    skills = {s.name for s in DESC.skills}
    assert not set(FILES) & skills  # a motif may not shadow a skill
    mobile = set(f.name[:-3] for f in resources.files("genem.robots.mobile").joinpath("motifs").iterdir())
    assert {"nod", "shake_head", "bow", "celebrate"} <= mobile & set(FILES)


def test_first_docstring_lines_are_distinct():
    docs = [s.doc for s in motif_skills(ROBOT)]
    assert all(len(d) >= 15 for d in docs)
    heads = [d.split(":")[0].lower() for d in docs]
    assert len(set(heads)) == len(heads), heads


@pytest.mark.parametrize("name", FILES)
def test_parses(name):
    source = FOLDER.joinpath(f"{name}.py").read_text(encoding="utf-8")
    skill, code = parse_motif(source, ROBOT, name)
    assert skill.name == name == code.name and skill.group == "motif"
    for p in skill.params:
        assert p.default is not None
        if p.type in ("int", "float"):
            assert p.min is not None and p.max is not None and p.min <= p.default <= p.max, p
    body = [ln for ln in source.split('"""')[-1].splitlines() if ln.strip()]
    assert len(body) <= 16, f"{name}: {len(body)} lines of code"


@pytest.mark.parametrize("name", FILES)
def test_runs_within_the_limits_and_never_drives(name):
    for scenario in ("empty", "stop_by"):
        r = run(f"{name}()", scenario)
        assert r.ok, r.error
        assert not r.interventions, r.interventions
        assert r.trajectory.duration < 20.0
        for j in DESC.joints:
            x = channel(r, j.name)
            assert j.min - 1e-9 <= x.min() and x.max() <= j.max + 1e-9, (j.name, x.min(), x.max())
            speed = np.abs(np.diff(x)) * r.trajectory.rate_hz
            assert speed.max(initial=0.0) <= j.max_velocity + 0.005, (j.name, speed.max())  # samples are rounded
        for base in ("base_x", "base_y", "base_yaw"):
            assert np.all(channel(r, base) == 0.0)
        assert not r.trajectory.events_of("light")


@pytest.mark.parametrize("name", NEEDS_PERSON)
def test_runs_with_a_person(name):
    r = run(f"{name}()", "stop_by")
    assert r.ok, r.error
    holds(r, {"is": "keeps_distance"})


@pytest.mark.parametrize("name", SILENT)
def test_silent_motifs_are_silent(name):
    for scenario in ("empty", "stop_by"):
        holds(run(f"{name}()", scenario), {"is": "silent"}, {"is": "no_speech"}, {"is": "no_sound"})


# --- head, body and antennas ------------------------------------------------------------------------------------


@pytest.mark.parametrize("times", [1, 3, 5])
def test_nod_times(times):
    r = run(f"nod(times={times})")
    holds(r, {"is": "nods", "count": times}, {"is": "silent"}, {"is": "stays_put"})
    assert check_nod(r).passed


def test_nod_depth_and_beat():
    deep, shallow = run("nod(times=1, depth=0.6)"), run("nod(times=1, depth=0.2)")
    assert channel(deep, "head_pitch").max() == pytest.approx(0.6, abs=0.01)
    assert channel(shallow, "head_pitch").max() == pytest.approx(0.2, abs=0.01)
    assert run("nod(times=3, beat_s=1.0)").trajectory.duration > run("nod(times=3, beat_s=0.2)").trajectory.duration + 3


def test_nod_keeps_the_gaze_on_a_person():
    r = run("look_at_person(person=nearest_person())\n    nod()", "stop_by")
    yaw = channel(r, "body_yaw") + channel(r, "head_yaw")
    i = r.trajectory.index_at(1.0)
    assert np.ptp(yaw[i:]) < 1e-6  # tilt_head moves the pitch alone


@pytest.mark.parametrize("times", [1, 2, 4])
def test_shake_head(times):
    r = run(f"shake_head(times={times})")
    holds(r, {"is": "shakes", "min": 2 * times - 1}, {"is": "nods", "count": 0}, {"is": "silent"})
    assert check_shake(r).passed
    yaw = channel(r, "head_yaw")
    assert yaw.max() == pytest.approx(0.5, abs=0.01) and yaw.min() == pytest.approx(-0.5, abs=0.01)


@pytest.mark.parametrize("side,other", [("left", "right"), ("right", "left")])
def test_glance_side(side, other):
    r = run(f'glance(side="{side}", degrees=50)')
    holds(r, {"is": "looks", "side": side, "min_deg": 45}, {"is": "silent"}, {"is": "ends_looking_ahead"})
    assert not evaluate(r, [{"is": "looks", "side": other, "min_deg": 5}]).passed


def test_look_around_turns_body_and_head():
    r = run("look_around(degrees=160)")
    holds(r, {"is": "looks", "side": "left", "min_deg": 150}, {"is": "looks", "side": "right", "min_deg": 150},
          {"is": "ends_looking_ahead"})
    assert channel(r, "body_yaw").max() == pytest.approx(np.radians(160) - 1.1, abs=1e-3)
    assert channel(r, "head_yaw").max() == pytest.approx(1.1, abs=1e-3)
    holds(run("look_up(degrees=30)"), {"is": "looks", "side": "up", "min_deg": 29}, {"is": "nods", "count": 0})
    holds(run("look_down(degrees=35)"), {"is": "looks", "side": "down", "min_deg": 34},
          {"is": "posture_end", "pose": "upright"})


def test_postures():
    holds(run("bow()"), {"is": "nods", "count": 1}, {"is": "posture_end", "pose": "upright"}, {"is": "silent"})
    assert channel(run("bow()"), "head_z").min() == pytest.approx(-0.02, abs=1e-6)
    d = run("droop()")
    holds(d, {"is": "posture_end", "pose": "lowered"}, {"is": "silent"})
    assert channel(d, "antenna_left")[-1] == pytest.approx(1.2) and channel(d, "antenna_right")[-1] == pytest.approx(-1.2)
    asleep = run("fall_asleep()")
    holds(asleep, {"is": "posture_end", "pose": "lowered"})
    end = {j.name: channel(asleep, j.name)[-1] for j in DESC.joints}
    assert end["antenna_left"] == pytest.approx(3.0) and end["head_z"] == pytest.approx(-0.04)
    woke = run("wake_up()", "asleep")
    assert channel(woke, "head_pitch")[0] == pytest.approx(DESC.poses["asleep"]["head_pitch"])
    assert check_wake(woke).passed, str(check_wake(woke))


def test_antenna_motifs_move_the_antennas_the_way_they_say():
    p = run("perk_up()")
    assert channel(p, "antenna_left").min() == pytest.approx(-0.2) and channel(p, "antenna_right").max() == pytest.approx(0.2)
    holds(p, {"is": "looks", "side": "up", "min_deg": 10})
    s = run("startle()")
    i = s.trajectory.index_at(0.4)
    assert channel(s, "antenna_left")[i] == pytest.approx(0.9) and channel(s, "head_pitch")[i] < -0.2
    w = run("wave_hello(times=3)", "stop_by")
    right = channel(w, "antenna_right")  # the right antenna waves out (SDK sign: - is out)
    assert right.min() == pytest.approx(-1.0) and np.ptp(channel(w, "antenna_left")) == 0.0
    holds(w, {"is": "nods", "count": 1}, {"is": "looks_at_person", "when": "end"}, {"is": "silent"})


def test_wiggle_mirrored_and_not():
    together = run("wiggle_antennas(times=2, amplitude=0.5, mirrored=True)")
    same_way = run("wiggle_antennas(times=2, amplitude=0.5, mirrored=False)")
    l, r = channel(together, "antenna_left"), channel(together, "antenna_right")
    assert np.allclose(l, -r) and l.max() == pytest.approx(0.5)
    assert np.allclose(channel(same_way, "antenna_left"), channel(same_way, "antenna_right"))
    assert l[-1] == 0.0


def test_tilt_curious_rolls_the_head():
    r = run('tilt_curious(side="right")')
    assert channel(r, "head_roll").max() == pytest.approx(0.35)  # + rolls to its right shoulder
    holds(r, {"is": "looks", "side": "right", "min_deg": 15}, {"is": "ends_looking_ahead"})


@pytest.mark.parametrize("call,deg", [('turn(side="left", degrees=90)', 90), ('turn(side="right", degrees=45)', -45),
                                      ('turn(side="right", degrees=160)', -160)])
def test_turn_swivels_the_body(call, deg):
    r = run(call)
    assert channel(r, "body_yaw")[-1] == pytest.approx(np.radians(deg), abs=1e-4)
    assert np.all(channel(r, "base_yaw") == 0.0)


# --- people -------------------------------------------------------------------------------------------------------


def test_person_motifs():
    holds(run("turn_to_person()", "stop_by"), {"is": "faces_person_at_end"}, {"is": "looks_at_person", "when": "end"})
    holds(run("watch_person(seconds=8)", "stop_by"), {"is": "watches_person", "min_fraction": 0.9})
    holds(run("wait_patiently(seconds=8)", "stop_by"), {"is": "watches_person", "min_fraction": 0.8})
    assert check_attention(run("listen_and_nod(seconds=10)", "talking")).passed
    holds(run("listen_and_nod(seconds=6)", "stop_by"), {"is": "nods", "count": 3}, {"is": "silent"})
    holds(run("let_them_finish()", "talking"), {"is": "no_interrupt"}, {"is": "looks_at_person", "min_fraction": 0.7})


def test_greetings_and_farewells():
    g = run("greet_hello()", "stop_by")
    holds(g, {"is": "says", "any_of": ["hello"], "count": 1}, {"is": "looks_at_person", "when": "end"},
          {"is": "nods", "min": 1})
    holds(run("say_goodbye()", "stop_by"), {"is": "says", "any_of": ["goodbye"], "count": 1},
          {"is": "looks_at_person", "when": "end"})
    holds(run("apologise()", "stop_by"), {"is": "says", "any_of": ["sorry"], "count": 1},
          {"is": "sound", "kinds": ["sad"], "count": 1})
    holds(run("get_attention()", "stop_by"), {"is": "sound", "kinds": ["chime"], "count": 1}, {"is": "no_speech"},
          {"is": "looks_at_person", "when": "end"})


def test_sound_motifs():
    holds(run("play_happy()"), {"is": "sound_sequence", "sounds": ["happy"]}, {"is": "no_speech"})
    holds(run("play_sad()"), {"is": "sound_sequence", "sounds": ["sad"]}, {"is": "no_speech"})
    holds(run("warn(times=2)"), {"is": "sound_sequence", "sounds": ["alert", "alert"]})
    holds(run("confused()"), {"is": "sound_sequence", "sounds": ["confused"]}, {"is": "no_speech"})
    holds(run("celebrate()"), {"is": "sound", "kinds": ["happy"]}, {"is": "nods", "min": 1}, {"is": "no_speech"})
    holds(run("beep(times=3)"), {"is": "sound_sequence", "sounds": ["beep", "beep", "beep"]})


def test_hold_still():
    r = run("hold_still(seconds=4)")
    holds(r, {"is": "holds_still", "seconds": 4.0}, {"is": "silent"})
