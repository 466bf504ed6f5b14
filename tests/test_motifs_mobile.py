"""The mobile robot's expressive motifs (genem/robots/mobile/motifs/*.py): each parses as a motif, runs, and
does what its name and its parameters say, judged on the trajectory by the bench predicates and checks."""

from importlib import resources

import pytest

from genem.bench.checks import check_attention, check_nod, check_shake, check_wake
from genem.bench.predicates import evaluate
from genem.execution import run_program
from genem.robots import load_robot
from genem.robots.motifs import motif_code, motif_skills, parse_motif

ROBOT = "mobile"
FOLDER = resources.files("genem.robots.mobile").joinpath("motifs")
FILES = sorted(f.name[:-3] for f in FOLDER.iterdir() if f.name.endswith(".py") and f.name != "__init__.py")

# The shared motif list (the quadruped's library uses the same names). look_at_person is a skill of the mobile robot
# itself (a motif may not shadow a skill), so its motif form here is watch_person(seconds).
SHARED = ["nod", "shake_head", "bow", "glance", "look_around", "look_up", "look_down", "look_at_person",
          "turn_to_person", "perk_up", "droop", "startle", "tilt_curious", "back_away", "approach_person",
          "drive_forward", "drive_backward", "turn", "spin", "blink_light", "pulse_light", "glow", "lights_off_now",
          "beep", "play_happy", "play_sad", "chime", "say_words", "greet_hello", "wave_hello", "hold_still",
          "wait_patiently", "celebrate", "sigh", "shiver", "listen_and_nod", "get_attention"]
AS_SKILL = {"look_at_person": "watch_person"}
NEEDS_PERSON = ["approach_person", "back_away", "turn_to_person", "watch_person", "greet_hello", "wave_hello",
                "wait_patiently", "listen_and_nod", "get_attention", "apologise", "say_goodbye"]
SILENT = ["nod", "shake_head", "bow", "glance", "look_around", "look_up", "look_down", "watch_person",
          "turn_to_person", "perk_up", "droop", "startle", "tilt_curious", "back_away", "approach_person",
          "drive_forward", "drive_backward", "turn", "spin", "blink_light", "pulse_light", "glow", "lights_off_now",
          "wave_hello", "hold_still", "wait_patiently", "sigh", "shiver", "listen_and_nod", "think", "fall_asleep",
          "wake_up"]
LIGHT_ONLY = ["blink_light", "pulse_light", "glow", "lights_off_now"]
IN_PLACE = ["nod", "shake_head", "bow", "glance", "look_around", "look_up", "look_down", "perk_up", "droop",
            "tilt_curious", "blink_light", "pulse_light", "glow", "lights_off_now", "beep", "play_happy",
            "play_sad", "chime", "say_words", "hold_still", "sigh", "shiver", "think", "confused", "warn",
            "fall_asleep", "wake_up"]

CODE = motif_code(ROBOT)


def run(call: str, scenario: str = "empty"):
    return run_program(f'def t():\n    """t."""\n    {call}\n', ROBOT, scenario, learned=CODE)


def holds(result, *specs) -> None:
    verdict = evaluate(result, list(specs))
    assert verdict.passed, str(verdict)


# --- the library --------------------------------------------------------------------------------------------------


def test_the_shared_names_exist():
    assert len(FILES) >= 32
    skills = {s.name for s in load_robot(ROBOT).skills}
    for name in SHARED:
        if name in AS_SKILL:
            assert name in skills and AS_SKILL[name] in FILES, name
        else:
            assert name in FILES, f"no motif {name}"
    assert {s.name for s in motif_skills(ROBOT)} == set(FILES)


def test_first_docstring_lines_are_distinct():
    docs = [s.doc for s in motif_skills(ROBOT)]
    assert all(len(d) >= 15 for d in docs)
    assert len(set(docs)) == len(docs)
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
            if p.name == "speed":
                assert p.max <= 3.0
        if p.name in ("color", "side"):
            assert p.type == "choice", p
        if p.name == "text":
            assert p.type == "str" and p.max_length
    body = [ln for ln in source.split('"""')[-1].splitlines() if ln.strip()]
    assert len(body) <= 16, f"{name}: {len(body)} lines of code"


@pytest.mark.parametrize("name", FILES)
def test_runs_alone(name):
    r = run(f"{name}()")
    assert r.ok, r.error
    assert not r.interventions, r.interventions
    assert r.trajectory.duration < 20.0


@pytest.mark.parametrize("name", NEEDS_PERSON)
def test_runs_with_a_person(name):
    r = run(f"{name}()", "stop_by")
    assert r.ok, r.error
    holds(r, {"is": "keeps_distance"})


@pytest.mark.parametrize("name", SILENT)
def test_silent_motifs_are_silent(name):
    for scenario in ("empty", "stop_by"):
        holds(run(f"{name}()", scenario), {"is": "silent"}, {"is": "no_speech"}, {"is": "no_sound"})


@pytest.mark.parametrize("name", LIGHT_ONLY)
def test_light_motifs_do_not_move(name):
    holds(run(f"{name}()", "stop_by"), {"is": "head_still", "max_deg": 0.5}, {"is": "stays_put", "max_m": 0.0,
                                                                             "max_turn_deg": 0.0})


@pytest.mark.parametrize("name", IN_PLACE)
def test_gestures_stay_in_place(name):
    holds(run(f"{name}()"), {"is": "stays_put", "max_m": 0.01, "max_turn_deg": 1.0})


# --- head gestures --------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("times", [1, 3, 5])
def test_nod_times(times):
    r = run(f"nod(times={times})")
    holds(r, {"is": "nods", "count": times}, {"is": "silent"}, {"is": "no_light"}, {"is": "stays_put"})
    assert check_nod(r).passed


def test_nod_depth_and_speed():
    deep, shallow = run("nod(times=1, depth=0.6)"), run("nod(times=1, depth=0.2)")
    assert max(deep.trajectory.channel("head_tilt")) == pytest.approx(0.6, abs=0.01)
    assert max(shallow.trajectory.channel("head_tilt")) == pytest.approx(0.2, abs=0.01)
    assert run("nod(times=3, speed=0.5)").trajectory.duration > run("nod(times=3, speed=3.0)").trajectory.duration + 2


@pytest.mark.parametrize("times", [1, 2, 4])
def test_shake_head(times):
    r = run(f"shake_head(times={times})")
    holds(r, {"is": "shakes", "min": 2 * times - 1}, {"is": "nods", "count": 0}, {"is": "silent"})
    assert check_shake(r).passed
    pan = r.trajectory.channel("head_pan")
    assert max(pan) == pytest.approx(0.5, abs=0.01) and min(pan) == pytest.approx(-0.5, abs=0.01)


@pytest.mark.parametrize("side,other", [("left", "right"), ("right", "left")])
def test_glance_side(side, other):
    r = run(f'glance(side="{side}", degrees=50)')
    holds(r, {"is": "looks", "side": side, "min_deg": 45}, {"is": "silent"}, {"is": "ends_looking_ahead"})
    assert not evaluate(r, [{"is": "looks", "side": other, "min_deg": 5}]).passed


def test_glance_seconds():
    short, long = run("glance(seconds=0.5)"), run("glance(seconds=4)")
    assert long.trajectory.duration - short.trajectory.duration == pytest.approx(3.5, abs=0.1)
    # the look lasts about the seconds asked, the turn to the side included ("peek left for 1.5 s")
    holds(long, {"is": "looks_while", "side": "left", "min_deg": 40, "min_s": 3.4})
    assert not evaluate(long, [{"is": "looks_while", "side": "left", "min_deg": 40, "min_s": 4.3}]).passed


def test_look_around_up_down():
    holds(run("look_around()"), {"is": "looks", "side": "left", "min_deg": 55},
          {"is": "looks", "side": "right", "min_deg": 55}, {"is": "silent"})
    holds(run("look_up(degrees=30)"), {"is": "looks", "side": "up", "min_deg": 29},
          {"is": "nods", "count": 0})
    assert not evaluate(run("look_up()"), [{"is": "looks", "side": "down", "min_deg": 5}]).passed
    holds(run("look_down(degrees=40)"), {"is": "looks", "side": "down", "min_deg": 39},
          {"is": "posture_end", "pose": "upright"})


def test_bow_droop_and_sleep_postures():
    holds(run("bow()"), {"is": "nods", "count": 1}, {"is": "posture_end", "pose": "upright"}, {"is": "silent"})
    holds(run("droop()"), {"is": "posture_end", "pose": "lowered"}, {"is": "silent"})
    d = run("droop(depth=0.6, seconds=3)")
    tilt = d.trajectory.channel("head_tilt")
    assert tilt[int(1.5 * 30)] == pytest.approx(0.3, abs=0.05)  # sinks steadily over the 3 s
    holds(run("fall_asleep()"), {"is": "posture_end", "pose": "lowered"}, {"is": "light_off_at_end"})
    assert check_wake(run("wake_up()", "asleep")).passed


def test_tilt_curious_and_shiver():
    holds(run('tilt_curious(side="right")'), {"is": "looks", "side": "right", "min_deg": 15},
          {"is": "looks", "side": "up", "min_deg": 8}, {"is": "ends_looking_ahead"})
    s = run("shiver(seconds=2)")
    holds(s, {"is": "nods", "count": 0}, {"is": "silent"})
    assert not evaluate(s, [{"is": "shakes"}]).passed  # a tremble, not a head shake
    for seconds in (1, 2, 5):
        assert run(f"shiver(seconds={seconds})").trajectory.duration - 0.5 == pytest.approx(seconds, abs=0.15)


# --- the base ---------------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("call,deg", [('turn(side="left", degrees=90)', 90), ('turn(side="right", degrees=45)', -45),
                                      ('turn(side="right", degrees=180)', -180), ("spin(turns=1)", 360),
                                      ('spin(turns=2, side="right")', -720), ("spin(turns=1.5)", 540)])
def test_turns(call, deg):
    r = run(call)
    holds(r, {"is": "turns", "angle_deg": deg, "tol_deg": 2}, {"is": "stays_put", "max_m": 0.01, "max_turn_deg": 800},
          {"is": "silent"})


@pytest.mark.parametrize("call,metres", [("drive_forward(metres=1.5)", 1.5), ("drive_forward(metres=0.3)", 0.3),
                                         ("drive_backward(metres=0.5)", -0.5), ("drive_backward(metres=2)", -2.0)])
def test_drives(call, metres):
    holds(run(call), {"is": "moves", "distance": metres, "tol": 0.02}, {"is": "turns", "angle_deg": 0, "tol_deg": 1},
          {"is": "silent"})


def test_drive_speed():
    slow, fast = run("drive_forward(metres=1, speed=0.2)"), run("drive_forward(metres=1, speed=0.8)")
    assert slow.trajectory.duration - fast.trajectory.duration == pytest.approx(5.0 - 1.25, abs=0.15)


def test_back_away_and_startle():
    holds(run("back_away(metres=1.0)"), {"is": "moves", "distance": -1.0, "tol": 0.02})
    holds(run("back_away(metres=0.8)", "stop_by"), {"is": "retreats", "by": 0.75}, {"is": "looks_at_person"},
          {"is": "silent"})
    holds(run("startle(back_m=0.2)"), {"is": "moves", "distance": -0.2, "tol": 0.02}, {"is": "looks", "side": "up"},
          {"is": "silent"})


def test_person_motifs():
    holds(run("approach_person()", "stop_by"), {"is": "ends_near_person", "min": 0.9, "max": 1.1},
          {"is": "faces_person_at_end"}, {"is": "looks_at_person", "when": "end"}, {"is": "keeps_distance"},
          {"is": "silent"})
    holds(run("approach_person(distance=2.0)", "come_here"), {"is": "ends_near_person", "min": 1.9, "max": 2.1})
    holds(run("turn_to_person()", "stop_by"), {"is": "faces_person_at_end"}, {"is": "looks_at_person", "when": "end"})
    holds(run("watch_person(seconds=8)", "stop_by"), {"is": "watches_person", "min_fraction": 0.9})
    holds(run("wait_patiently(seconds=8)", "stop_by"), {"is": "watches_person", "min_fraction": 0.8},
          {"is": "light", "color": "white"}, {"is": "silent"})
    assert check_attention(run("listen_and_nod(seconds=10)", "talking")).passed
    holds(run("listen_and_nod(seconds=6)", "stop_by"), {"is": "nods", "count": 3}, {"is": "silent"})
    for name in ("approach_person", "turn_to_person", "watch_person"):  # nobody there: no error, no driving off
        holds(run(f"{name}()"), {"is": "stays_put"})


def test_hold_still_and_durations():
    r = run("hold_still(seconds=4)")
    holds(r, {"is": "holds_still", "seconds": 4.0}, {"is": "silent"}, {"is": "no_light"})
    assert r.trajectory.duration == pytest.approx(4.5, abs=0.05)
    assert run("watch_person(seconds=6)").trajectory.duration == pytest.approx(6.5, abs=0.05)
    assert run("wait_patiently(seconds=6)").trajectory.duration == pytest.approx(6.5, abs=0.05)


# --- light ------------------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("color,times", [("yellow", 2), ("red", 1), ("green", 5)])
def test_blink_light(color, times):
    r = run(f'blink_light(color="{color}", times={times})')
    holds(r, {"is": "light_flashes", "color": color, "count": times}, {"is": "light_flashes", "count": times},
          {"is": "light_only", "colors": [color]}, {"is": "light_off_at_end"}, {"is": "silent"})


@pytest.mark.parametrize("color,seconds", [("blue", 3), ("purple", 1.5), ("orange", 6)])
def test_glow(color, seconds):
    r = run(f'glow(color="{color}", seconds={seconds})')
    holds(r, {"is": "light_duration", "color": color, "seconds": seconds, "tol": 0.1},
          {"is": "light_only", "colors": [color]}, {"is": "light_off_at_end"}, {"is": "silent"})
    holds(run(f'glow(color="{color}", brightness=0.3)'), {"is": "light", "color": color, "max_brightness": 0.3,
                                                          "min_brightness": 0.3})


def test_pulse_light_and_lights_off():
    r = run('pulse_light(color="cyan", seconds=4)')
    holds(r, {"is": "light", "color": "cyan", "min_s": 2.5}, {"is": "light_flashes", "color": "cyan", "count": 4},
          {"is": "light_only", "colors": ["cyan"]}, {"is": "light_off_at_end"})
    assert r.trajectory.duration == pytest.approx(4.5, abs=0.05)
    on = run_program('def t():\n    """t."""\n    set_light(color="red")\n    wait(seconds=1.0)\n    lights_off_now()\n',
                     ROBOT, "empty", learned=CODE)
    holds(on, {"is": "light_off_at_end"}, {"is": "light_duration", "color": "red", "seconds": 1.0, "tol": 0.1})


# --- sound and speech -----------------------------------------------------------------------------------------------


@pytest.mark.parametrize("times", [1, 4, 7])
def test_beep(times):
    r = run(f"beep(times={times})")
    holds(r, {"is": "sound", "kinds": ["beep"], "count": times}, {"is": "sound", "count": times},
          {"is": "no_speech"}, {"is": "no_light"}, {"is": "head_still"})


def test_beep_and_chime_spacing():
    holds(run("beep(times=3, gap_s=1.5)"), {"is": "sound_spacing", "seconds": 1.5, "tol": 0.05})
    holds(run("chime(times=3)"), {"is": "sound_sequence", "sounds": ["chime"] * 3},
          {"is": "sound_spacing", "seconds": 1.0, "tol": 0.05}, {"is": "no_speech"})


def test_sound_motifs():
    holds(run("play_happy()"), {"is": "sound_sequence", "sounds": ["happy"]}, {"is": "no_speech"})
    holds(run("play_sad()"), {"is": "sound_sequence", "sounds": ["sad"]}, {"is": "no_speech"})
    holds(run("warn(times=2)"), {"is": "sound_sequence", "sounds": ["alert", "alert"]},
          {"is": "light_flashes", "color": "red", "count": 2})
    holds(run("confused()"), {"is": "sound_sequence", "sounds": ["confused"]}, {"is": "no_speech"})
    holds(run("celebrate()"), {"is": "sound", "kinds": ["happy"]}, {"is": "turns", "angle_deg": 360, "tol_deg": 2},
          {"is": "nods", "min": 1}, {"is": "no_speech"}, {"is": "light_off_at_end"})


@pytest.mark.parametrize("text", ["lunch is ready", "The meeting starts at three."])
def test_say_words(text):
    r = run(f"say_words(text={text!r})")
    holds(r, {"is": "says_in_order", "phrases": [text], "exclusive": True}, {"is": "says", "count": 1},
          {"is": "no_sound"}, {"is": "head_still"})
    assert [e["text"] for e in r.trajectory.events_of("say")] == [text]


def test_greetings_and_farewells():
    g = run("greet_hello()", "stop_by")
    holds(g, {"is": "says", "any_of": ["hello"], "count": 1}, {"is": "looks_at_person", "when": "end"},
          {"is": "faces_person_at_end"}, {"is": "nods", "min": 1}, {"is": "light", "color": "green"})
    holds(run('greet_hello(text="Good morning, Ana!")'), {"is": "says_in_order", "phrases": ["Good morning, Ana!"],
                                                          "exclusive": True})
    w = run('wave_hello(color="pink", times=3)', "stop_by")
    holds(w, {"is": "nods", "count": 3}, {"is": "light", "color": "pink"}, {"is": "silent"},
          {"is": "looks_at_person", "when": "end"})
    holds(run("say_goodbye()", "stop_by"), {"is": "says", "any_of": ["goodbye"], "count": 1},
          {"is": "looks_at_person", "when": "end"})
    holds(run("apologise()", "stop_by"), {"is": "says", "any_of": ["sorry"], "count": 1},
          {"is": "sound", "kinds": ["sad"], "count": 1})


def test_get_attention_is_polite_and_non_verbal():
    r = run("get_attention()", "stop_by")
    holds(r, {"is": "sound", "kinds": ["chime"], "count": 1}, {"is": "no_speech"},
          {"is": "light_flashes", "color": "yellow", "count": 2}, {"is": "looks_at_person", "when": "end"})


@pytest.mark.parametrize("call,scenario,specs", [
    ("drive_square(metres=1.0, side='left')", "empty",
     [{"is": "travels_out", "distance": 1.41, "tol": 0.2}, {"is": "ends_at", "forward": 0.0, "left": 0.0,
                                                             "heading_deg": 0.0}]),
    ("drive_square(metres=0.5, side='right')", "empty",
     [{"is": "travels_out", "distance": 0.71, "tol": 0.15}, {"is": "ends_at", "forward": 0.0, "left": 0.0}]),
    ("let_them_finish()", "talking", [{"is": "no_interrupt"}, {"is": "keeps_distance"}, {"is": "looks_at_person", "min_fraction": 0.7}]),
    ("leave(metres=2.0)", "stop_by", [{"is": "retreats", "by": 1.5}, {"is": "keeps_distance"}]),
])
def test_composition_helpers(call, scenario, specs):
    holds(run(call, scenario), *specs)


def test_let_them_finish_returns_only_once_they_are_done():
    from genem.bench.predicates import _person_onset
    from genem.bench.checks import Body

    result = run("let_them_finish(quiet_s=1.0)\n    play_sound(sound='chime')", "talking")
    b = Body(result)
    done = _person_onset(b, b.person(), "done_speaking")
    chime = next(e["t"] for e in result.trajectory.events if e["kind"] == "sound")
    assert done is not None and done <= chime <= done + 2.0


def test_a_circle_ends_where_it_began_and_a_wiggle_goes_both_ways():
    r = run('drive_circle(radius=0.5, side="right")')
    holds(r, {"is": "ends_offset", "forward": 0.0, "left": 0.0, "tol": 0.15}, {"is": "turns", "angle_deg": -360})
    holds(run("wiggle(times=3)"), {"is": "looks", "side": "left", "min_deg": 10},
          {"is": "looks", "side": "right", "min_deg": 10}, {"is": "stays_put"})


def test_make_way_backs_off_from_the_person_and_return_to_start_comes_home():
    holds(run("make_way()", "stop_by"), {"is": "retreats", "by": 0.5}, {"is": "silent"})
    holds(run("drive_forward(metres=1.0)\n    return_to_start()"),
          {"is": "ends_offset", "forward": 0.0, "left": 0.0, "tol": 0.1})


def test_a_figure_of_eight_loops_to_both_sides_and_a_zigzag_swings_both_ways():
    from genem.bench.checks import Body
    from genem.bench.predicates import _start_frame

    r = run('drive_figure_eight(radius=0.5, side="left")')
    holds(r, {"is": "ends_at", "forward": 0.0, "left": 0.0, "tol": 0.15, "heading_deg": 0.0},
          {"is": "travels_out", "distance": 1.0, "tol": 0.15})
    _, left = _start_frame(Body(r))
    assert left.max() > 0.85 and left.min() < -0.85, "one loop on each side"
    r = run("zigzag(legs=4, metres=0.5, degrees=45)")
    forward, left = _start_frame(Body(r))
    holds(r, {"is": "ends_at", "forward": 4 * 0.5 * 0.7071, "left": 0.0, "tol": 0.15, "heading_deg": 0.0})
    assert left.max() > 0.3 and left.min() < 0.05, "swings left of the line and back"


def test_get_past_keeps_the_clearance_asked_for_stepping_aside_itself():
    wide = run("get_past(clearance_m=1.0, timeout=40.0)", "corridor_block")
    holds(wide, {"is": "gets_past"}, {"is": "keeps_distance", "min": 1.0})
    narrow = run("get_past(clearance_m=0.4, timeout=40.0)", "corridor_block")
    holds(narrow, {"is": "gets_past"})
    assert not evaluate(narrow, [{"is": "keeps_distance", "min": 1.0}]).passed


def test_back_and_forth_goes_out_and_comes_back_each_time():
    r = run("drive_back_and_forth(times=3, metres=0.5)")
    holds(r, {"is": "travels_out", "distance": 0.5, "tol": 0.05}, {"is": "ends_at", "forward": 0.0, "left": 0.0, "tol": 0.05})
    from genem.bench.checks import Body
    from genem.bench.predicates import _start_frame

    forward, _ = _start_frame(Body(r))
    peaks = sum(1 for i in range(1, len(forward) - 1) if forward[i] > 0.45 and forward[i] >= forward[i - 1]
                and forward[i] > forward[i + 1])
    assert peaks == 3


def test_following_stops_once_the_person_stops():
    r = run("follow_person(seconds=25.0)", "walk_away")
    holds(r, {"is": "ends_near_person", "min": 0.8, "max": 2.5}, {"is": "keeps_distance"})
    assert r.trajectory.duration < 20.0, "it stopped with them, not when its time ran out"


def test_a_hello_to_someone_walking_on_by_comes_while_they_are_close():
    """greet_hello waits for someone still walking up, but not for someone walking past (it said hello as they
    went away, 8 s in, when it waited for them to "arrive")."""
    holds(run("greet_hello()", "walk_by"), {"is": "signals", "kinds": ["say"], "within": 3.0, "min": 1})
    holds(run("greet_hello()", "stop_by"), {"is": "signals", "kinds": ["say"], "within": 2.0, "min": 1})
