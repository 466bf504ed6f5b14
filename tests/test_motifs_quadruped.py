"""The quadruped's built-in motifs (genem/robots/quadruped/motifs/): each parses (a valid program whose ranges
read), runs, keeps its ranges honest (it runs at both ends of every range) and does what its name and
parameters say, judged by the trajectory predicates (genem/bench/predicates.py) on the recorded run."""

from __future__ import annotations

import ast
from importlib import resources

import pytest

from genem.bench.predicates import evaluate
from genem.execution import run_program
from genem.robots.motifs import motif_code, parse_motif

ROBOT = "quadruped"
FOLDER = resources.files("genem.robots.quadruped").joinpath("motifs")
FILES = sorted(f.name[:-3] for f in FOLDER.iterdir() if f.name.endswith(".py") and f.name != "__init__.py")
CODE = motif_code(ROBOT)
BY_NAME = {c.name: c for c in CODE}

# The shared list of motif names (the mobile robot's library uses the same names); the quadruped cannot speak,
# so it has no say_words.
SHARED = """nod shake_head bow glance look_around look_up look_down look_at_person turn_to_person perk_up droop
startle tilt_curious back_away approach_person drive_forward drive_backward turn spin blink_light pulse_light glow
lights_off_now beep play_happy play_sad chime greet_hello wave_hello hold_still wait_patiently celebrate sigh
shiver listen_and_nod get_attention""".split()
OWN = ["sit_down", "stand_up", "rest", "offer_paw", "act_confused", "warn"]

NEEDS_PERSON = ["look_at_person", "turn_to_person", "back_away", "approach_person", "greet_hello", "wave_hello",
                "listen_and_nod", "get_attention", "offer_paw"]
SOUNDING = ["beep", "play_happy", "play_sad", "chime", "greet_hello", "celebrate", "get_attention",
            "act_confused", "warn", "laugh"]
LIGHT_ONLY = ["blink_light", "pulse_light", "glow", "lights_off_now"]


def run(call: str, scenario: str = "empty"):
    src = f'def t():\n    """t."""\n    {call}\n'
    return run_program(src, robot=ROBOT, scenario=scenario, learned=CODE)


def verdict(call: str, specs: list[dict], scenario: str = "empty"):
    return evaluate(run(call, scenario), specs, call)


def source(name: str) -> str:
    return FOLDER.joinpath(f"{name}.py").read_text(encoding="utf-8")


# --- the library -------------------------------------------------------------------------------------------------


def test_library_has_the_shared_names_and_at_least_32():
    assert len(FILES) >= 32
    missing = [n for n in SHARED + OWN if n not in FILES]
    assert not missing, f"missing motifs: {missing}"
    assert sorted(BY_NAME) == FILES


@pytest.mark.parametrize("name", FILES)
def test_parses_with_a_plain_first_line_and_ranges(name):
    text = source(name)
    skill, code = parse_motif(text, ROBOT, name)
    assert skill.name == name and code.name == name
    tree = ast.parse(text)
    assert [n.name for n in tree.body if isinstance(n, ast.FunctionDef)] == [name]  # one top-level function
    assert len(tree.body[0].body) - 1 <= 15, "a motif stays short"
    first = skill.doc
    assert ":" in first and len(first) <= 120, first
    for p in skill.params:
        assert p.default is not None
        if p.type in ("int", "float"):
            assert p.min is not None and p.max is not None and p.min <= p.default <= p.max


def test_first_lines_are_distinct():
    docs = [BY_NAME[n].signature.doc for n in FILES]
    assert len(set(docs)) == len(docs)
    heads = [d.split(":")[0].lower() for d in docs]
    assert len(set(heads)) == len(heads), heads


@pytest.mark.parametrize("name", FILES)
def test_runs_with_defaults(name):
    result = run(f"{name}()")
    assert result.ok, result.error
    if name in NEEDS_PERSON:
        result = run(f"{name}()", "stop_by")
        assert result.ok, result.error


def _extreme_call(name: str, end: str) -> str:
    args = []
    for p in BY_NAME[name].signature.params:
        if p.type in ("int", "float"):
            v = p.min if end == "lo" else p.max
            args.append(f"{p.name}={int(v) if p.type == 'int' else float(v)!r}")
    return f"{name}({', '.join(args)})"


@pytest.mark.parametrize("name", FILES)
@pytest.mark.parametrize("end", ["lo", "hi"])
def test_ranges_are_honest(name, end):
    """Every numeric parameter at the bottom (and at the top) of its declared range runs without error."""
    if not any(p.type in ("int", "float") for p in BY_NAME[name].signature.params):
        pytest.skip("no numeric parameters")
    call = _extreme_call(name, end)
    scenario = "stop_by" if name in NEEDS_PERSON else "empty"
    result = run(call, scenario)
    assert result.ok, f"{call}: {result.error}"
    assert not [i for i in result.interventions if i["kind"] != "person_distance"], (call, result.interventions)


# --- what they do ------------------------------------------------------------------------------------------------

BEHAVIOUR = [
    # head and body gestures
    ("nod(times=3)", [{"is": "nods", "count": 3}, {"is": "stays_put"}]),
    ("nod(times=1)", [{"is": "nods", "count": 1}]),
    ("nod(times=5, depth=0.2, speed=1.0)", [{"is": "nods", "count": 5}]),
    ("nod(times=2, depth=0.15, speed=0.2)", [{"is": "nods", "count": 2}]),
    ("nod(times=10, depth=0.4, speed=1.0)", [{"is": "nods", "count": 10}]),
    ("shake_head(times=2)", [{"is": "shakes", "min": 3}, {"is": "nods", "count": 0}, {"is": "stays_put"},
                             {"is": "ends_looking_ahead"}]),
    ("shake_head(times=1)", [{"is": "shakes", "min": 1}]),
    ("glance(side='right')", [{"is": "looks", "side": "right", "min_deg": 25}, {"is": "turns", "angle_deg": 0}]),
    ("look_to_side(side='left', degrees=70, seconds=2.0)",
     [{"is": "looks", "side": "left", "min_deg": 65}, {"is": "looks_for", "side": "left", "seconds": 2.0,
                                                       "min_deg": 60}, {"is": "turns", "angle_deg": 0}]),
    ("look_around()", [{"is": "looks", "side": "left", "min_deg": 40}, {"is": "looks", "side": "right", "min_deg": 40},
                       {"is": "turns", "angle_deg": 0, "tol_deg": 3}, {"is": "in_place"}]),
    ("look_up(degrees=20)", [{"is": "looks", "side": "up", "min_deg": 19}, {"is": "ends_looking_ahead"}]),
    ("look_down(degrees=20, seconds=2.0)", [{"is": "looks", "side": "down", "min_deg": 19},
                                            {"is": "looks_for", "side": "down", "seconds": 2.0, "min_deg": 18}]),
    ("bow()", [{"is": "nods", "count": 1}, {"is": "posture_end", "pose": "upright"}]),
    ("droop()", [{"is": "posture_end", "pose": "lowered"}]),  # it stays down, as on the mobile robot
    ("droop(keep_pose=False)", [{"is": "posture_end", "pose": "upright"}]),
    ("perk_up()", [{"is": "looks", "side": "up", "min_deg": 5}, {"is": "posture_end", "pose": "upright"}]),
    ("tilt_curious(side='left')", [{"is": "stays_put"}, {"is": "nods", "count": 0}]),
    ("startle()", [{"is": "moves", "distance": -0.15, "tol": 0.05}]),
    ("sit_down()", [{"is": "posture_end", "pose": "sit"}]),
    ("rest(get_up=False)", [{"is": "posture_end", "pose": "lie"}]),
    ("rest(seconds=2.0)", [{"is": "postures_in_order", "poses": ["lie"], "min_s": 2.0},
                           {"is": "posture_end", "pose": "upright"}]),
    ("wave_hello(times=2)", [{"is": "leg_waves", "count": 2}]),
    ("wave_hello(times=4, leg='left')", [{"is": "leg_waves", "count": 4}]),
    ("offer_paw()", [{"is": "leg_waves", "count": 1}]),
    ("shiver(seconds=2.0)", [{"is": "stays_put"}, {"is": "lasts", "min_s": 2.0, "max_s": 3.5}]),
    # the base
    ("turn(side='left', degrees=90)", [{"is": "turns", "angle_deg": 90, "tol_deg": 2}, {"is": "in_place"}]),
    ("turn(side='right', degrees=45)", [{"is": "turns", "angle_deg": -45, "tol_deg": 2}]),
    ("turn(side='right', degrees=180)", [{"is": "turns", "angle_deg": -180, "tol_deg": 2}]),
    ("spin(turns=1)", [{"is": "turns", "angle_deg": 360, "tol_deg": 3}, {"is": "turns_around"}, {"is": "in_place"}]),
    ("spin(turns=2, side='right')", [{"is": "turns", "angle_deg": -720, "tol_deg": 5}]),
    ("drive_forward(metres=1.5)", [{"is": "moves", "distance": 1.5, "tol": 0.05}]),
    ("drive_forward(metres=0.8, speed=0.4)", [{"is": "moves", "distance": 0.8, "tol": 0.05},
                                              {"is": "max_speed", "max_mps": 0.4}]),
    ("drive_backward(metres=0.5)", [{"is": "moves", "distance": -0.5, "tol": 0.05}, {"is": "turns", "angle_deg": 0}]),
    # lights
    ("blink_light(color='yellow', times=2)", [{"is": "light_flashes", "color": "yellow", "count": 2},
                                              {"is": "light_only", "colors": ["yellow"]}]),
    ("blink_light(color='red', times=5, on_s=0.3)", [{"is": "light_flashes", "color": "red", "count": 5}]),
    ("glow(color='blue', seconds=3)", [{"is": "light_duration", "color": "blue", "seconds": 3.0, "tol": 0.2},
                                       {"is": "light_flashes", "color": "blue", "count": 1}]),
    ("glow(color='purple', seconds=1.0, brightness=0.4)",
     [{"is": "light", "color": "purple", "min_s": 0.9, "max_brightness": 0.41}]),
    ("pulse_light(color='cyan', seconds=4)", [{"is": "light_only", "colors": ["cyan"]},
                                              {"is": "light", "color": "cyan", "min_s": 2.0},
                                              {"is": "lasts", "min_s": 4.0, "max_s": 4.6},
                                              {"is": "light_off_at_end"}]),
    # sounds
    ("beep(times=4)", [{"is": "sound", "kinds": ["beep"], "count": 4}, {"is": "sound", "count": 4}]),
    ("beep(times=3, gap_s=1.0)", [{"is": "sound", "kinds": ["beep"], "count": 3},
                                  {"is": "sound_spacing", "seconds": 1.0, "tol": 0.05}]),
    ("chime(times=3)", [{"is": "sound", "kinds": ["chime"], "count": 3}]),
    ("play_happy()", [{"is": "sound_sequence", "sounds": ["happy"]}, {"is": "stays_put"}]),
    ("play_sad()", [{"is": "sound_sequence", "sounds": ["sad"]}, {"is": "stays_put"}]),
    ("warn(times=3)", [{"is": "sound", "kinds": ["alert"], "count": 3},
                       {"is": "light_flashes", "color": "red", "count": 3}]),
    ("celebrate(hops=3)", [{"is": "sound", "kinds": ["happy"], "count": 1}, {"is": "light", "color": "green"},
                           {"is": "leg_waves", "count": 1}]),
    # waiting
    ("hold_still(seconds=4)", [{"is": "holds_still", "seconds": 4.0}, {"is": "lasts", "min_s": 4.0, "max_s": 4.6},
                               {"is": "no_light"}]),
    ("wait_patiently(seconds=6)", [{"is": "lasts", "min_s": 5.5, "max_s": 7.0}, {"is": "stays_put"},
                                   {"is": "posture_end", "pose": "upright"}]),
]


@pytest.mark.parametrize("call,specs", BEHAVIOUR, ids=[c for c, _ in BEHAVIOUR])
def test_does_what_it_says(call, specs):
    v = verdict(call, specs)
    assert v.passed, str(v)


PEOPLE = [
    ("look_at_person(seconds=4)", "stop_by", [{"is": "gaze_on_person", "min_s": 3.0},
                                              {"is": "lasts", "min_s": 4.0, "max_s": 7.0}]),
    ("look_at_person(seconds=3)", "talking", [{"is": "looks_at_person", "min_fraction": 0.9}]),
    ("turn_to_person()", "come_here", [{"is": "faces_person_at_end", "tol_deg": 5}]),
    ("approach_person(distance=1.0)", "stop_by", [{"is": "ends_near_person", "min": 0.85, "max": 1.15},
                                                  {"is": "faces_person_at_end"}, {"is": "keeps_distance"},
                                                  {"is": "approaches", "by": 1.0}]),
    ("approach_person(distance=2.0)", "come_here", [{"is": "ends_near_person", "min": 1.85, "max": 2.15}]),
    ("back_away(metres=1.0)", "talking", [{"is": "retreats", "by": 0.95}, {"is": "faces_person_at_end"}]),
    ("wave_hello(times=3)", "talking", [{"is": "leg_waves", "count": 3}, {"is": "faces_person_at_end"}]),
    ("greet_hello()", "talking", [{"is": "leg_waves", "min": 1}, {"is": "faces_person_at_end"},
                                  {"is": "no_speech"}, {"is": "signals", "kinds": ["sound", "light"], "min": 2}]),
    ("listen_and_nod(seconds=9)", "talking", [{"is": "nods", "count": 3}, {"is": "looks_at_person",
                                                                           "min_fraction": 0.8},
                                              {"is": "lasts", "min_s": 9.0, "max_s": 10.0}]),
    ("get_attention()", "come_here", [{"is": "faces_person_at_end"}, {"is": "sound", "count": 1},
                                      {"is": "light", "color": "yellow"}, {"is": "no_speech"}]),
    ("offer_paw(seconds=3)", "talking", [{"is": "leg_waves", "count": 1}, {"is": "faces_person_at_end"}]),
]


@pytest.mark.parametrize("call,scenario,specs", PEOPLE, ids=[c for c, _, _ in PEOPLE])
def test_with_a_person(call, scenario, specs):
    v = verdict(call, specs, scenario)
    assert v.passed, str(v)


@pytest.mark.parametrize("name", [n for n in NEEDS_PERSON if n != "back_away"])
def test_without_a_person_it_still_ends_well(name):
    """With nobody around a person motif does not walk off or end facing somewhere else."""
    v = verdict(f"{name}()", [{"is": "in_place"}, {"is": "turns", "angle_deg": 0, "tol_deg": 1}])
    assert v.passed, str(v)


def test_back_away_without_a_person_backs_straight_off():
    v = verdict("back_away(metres=0.7)", [{"is": "moves", "distance": -0.7, "tol": 0.05},
                                          {"is": "turns", "angle_deg": 0, "tol_deg": 1}])
    assert v.passed, str(v)


@pytest.mark.parametrize("name", [n for n in FILES if n not in SOUNDING])
def test_silent_motifs_are_silent(name):
    for scenario in (["empty", "stop_by"] if name in NEEDS_PERSON else ["empty"]):
        v = verdict(f"{name}()", [{"is": "silent"}], scenario)
        assert v.passed, str(v)


@pytest.mark.parametrize("name", LIGHT_ONLY)
def test_light_motifs_do_not_move(name):
    v = verdict(f"{name}()", [{"is": "stays_put", "max_m": 0.0, "max_turn_deg": 0.0},
                              {"is": "head_still", "max_deg": 0.0}, {"is": "never", "marker": "leg_wave"},
                              {"is": "silent"}])
    assert v.passed, str(v)


@pytest.mark.parametrize("name", SOUNDING)
def test_sounding_motifs_sound(name):
    assert verdict(f"{name}()", [{"is": "sound", "min": 1}]).passed


def test_lights_off_now_turns_the_light_off():
    src = ('def t():\n    """t."""\n    set_leds(color="green")\n    wait(seconds=1.0)\n    lights_off_now()\n'
           '    wait(seconds=1.0)\n')
    v = evaluate(run_program(src, robot=ROBOT, learned=CODE), [{"is": "light_off_at_end"},
                                                              {"is": "light_duration", "color": "green",
                                                               "seconds": 1.0, "tol": 0.1}])
    assert v.passed, str(v)


@pytest.mark.parametrize("side,sign", [("left", -1.0), ("right", 1.0)])
def test_tilt_curious_leans_to_its_side(side, sign):
    """body_roll: + leans to the right."""
    roll = run(f"tilt_curious(side={side!r}, degrees=20)").trajectory.channel("body_roll")
    extreme = roll.min() if sign < 0 else roll.max()
    assert abs(extreme) >= 0.34 and extreme * sign > 0 and abs(roll[-1]) < 1e-3


def test_the_checks_can_fail():
    """The predicates used above tell the counts apart (a wrong number of nods, waves or flashes fails)."""
    assert not verdict("nod(times=2)", [{"is": "nods", "count": 3}]).passed
    assert not verdict("wave_hello(times=3)", [{"is": "leg_waves", "count": 2}]).passed
    assert not verdict("blink_light(color='yellow', times=3)", [{"is": "light_flashes", "color": "yellow",
                                                                 "count": 2}]).passed
    assert not verdict("blink_light(color='green', times=2)", [{"is": "light_flashes", "color": "yellow",
                                                                "count": 2}]).passed
    assert not verdict("turn(side='right', degrees=90)", [{"is": "turns", "angle_deg": 90}]).passed
    assert not verdict("glance(side='left')", [{"is": "looks", "side": "right"}]).passed
    assert not verdict("beep(times=3)", [{"is": "silent"}]).passed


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
    v = verdict(call, specs, scenario)
    assert v.passed, str(v)


def test_let_them_finish_returns_only_once_they_are_done():
    from genem.bench.predicates import _person_onset
    from genem.bench.checks import Body

    result = run("let_them_finish(quiet_s=1.0)\n    play_sound(sound='chime')", "talking")
    b = Body(result)
    done = _person_onset(b, b.person(), "done_speaking")
    chime = next(e["t"] for e in result.trajectory.events if e["kind"] == "sound")
    assert done is not None and done <= chime <= done + 2.0


def test_a_walked_circle_ends_where_it_began_and_stretch_and_wiggle_return_to_standing():
    v = verdict('drive_circle(radius=0.6, side="left")', [{"is": "ends_offset", "forward": 0.0, "left": 0.0, "tol": 0.15}])
    assert v.passed, str(v)
    for call in ("stretch()", "wiggle()"):
        v = verdict(call, [{"is": "posture_end", "pose": "upright"}, {"is": "stays_put"}])
        assert v.passed, str(v)


def test_make_way_steps_aside_from_the_person():
    v = verdict("make_way()", [{"is": "keeps_distance"}, {"is": "silent"}, {"is": "never", "marker": "turn"}], "stop_by")
    assert v.passed, str(v)


def test_a_walked_figure_of_eight_loops_to_both_sides_and_a_zigzag_ends_facing_ahead():
    from genem.bench.checks import Body
    from genem.bench.predicates import _start_frame

    r = run('drive_figure_eight(radius=0.6, side="right")')
    v = evaluate(r, [{"is": "ends_at", "forward": 0.0, "left": 0.0, "tol": 0.2, "heading_deg": 0.0},
                     {"is": "travels_out", "distance": 1.2, "tol": 0.2}])
    assert v.passed, str(v)
    _, left = _start_frame(Body(r))
    assert left.min() < -1.0 and left.max() > 1.0, "one loop on each side, the right one first"
    assert int(left.argmin()) < int(left.argmax())
    v = verdict("zigzag(legs=3, metres=0.6, degrees=30)",
                [{"is": "ends_at", "forward": 3 * 0.6 * 0.866, "left": 0.3, "tol": 0.2, "heading_deg": 0.0}])
    assert v.passed, str(v)


def test_get_past_keeps_the_clearance_asked_for_stepping_aside_itself():
    v = verdict("get_past(clearance_m=1.0, timeout=40.0)", [{"is": "gets_past"}, {"is": "keeps_distance", "min": 1.0}],
                "corridor_block")
    assert v.passed, str(v)
