"""Grounding (what an instruction states outright), its binding into parameters, and composition from clauses."""

from __future__ import annotations

import ast
import math
import re

import pytest

from genem.pipeline.compose import Composer, clauses
from genem.pipeline.edits import learned_uses
from genem.pipeline.grounding import bind, ground
from genem.robots import load_robot
from genem.robots.common import SOUNDS
from genem.robots.motifs import motif_code, motif_skills

MOBILE = load_robot("mobile")


def _composer(robot: str, **kw) -> tuple[Composer, set[str]]:
    """The robot's composer over all its motifs, and the names of every motif (nothing ruled out)."""
    desc = load_robot(robot)
    composer = Composer(desc, motif_skills(robot), learned_uses(motif_code(robot), desc), **kw)
    return composer, {m.name for m in composer.all_motifs}


@pytest.mark.parametrize("text, field, value", [
    ("Nod three times.", "counts", [("nod", 3)]),
    ("Flash your lights yellow twice.", "counts", [("blink", 2)]),
    ("Beep five times, one second apart.", "gaps_s", [1.0]),
    ("Beep five times, one second apart.", "durations_s", []),
    ("Sound three chimes roughly two seconds apart.", "gaps_s", [2.0]),
    ("Nod twice with a one-second pause between each.", "gaps_s", [1.0]),
    ("Roll forward one metre twenty.", "distances_m", [1.2]),
    ("Drive 2 metres 50, then wait 30 seconds.", "distances_m", [2.5]),
    ("Drive forward one and a half metres", "distances_m", [1.5]),
    ("Drive 60 centimetres forward", "distances_m", [0.6]),
    ("Turn right a quarter turn", "angles_deg", [90.0]),
    ("Spin all the way around", "angles_deg", [360.0]),
    ("Turn left ninety degrees", "directions", ["left"]),
    ("Glow blue for three seconds", "colours", ["blue"]),
    ("Say 'lunch is ready'", "speech", ["lunch is ready"]),
    ("Tell them the meeting starts at noon.", "speech", ["The meeting starts at noon."]),
    ("Play a beep, then a chime, then one more beep.", "sounds", ["beep", "chime", "beep"]),
    ("Drive a one-metre square", "distances_m", [1.0]),
    ("Light up purple", "directions", []),
    ("The person walks off, offended by something you said. Apologise to them.", "speech", ["I am sorry."]),
])
def test_reads_what_is_stated(text, field, value):
    assert getattr(ground(text, MOBILE), field) == value


@pytest.mark.parametrize("text, prohibited", [
    ("Acknowledge a person walking by. You cannot speak.", ["speech"]),
    ("Greet them without moving your head", ["head"]),
    ("Wave at them but stay silent", ["sound", "speech"]),
    ("No lights, please. Say hello.", ["light"]),
    ("Play the alert sound three times while standing completely still.", ["base", "head"]),
    ('Respond to a person saying, "Come here. You cannot speak."', ["speech"]),
    ("Do not distract them, and keep out of their way.", ["light", "sound", "speech"]),
    ("Tidy the room without disturbing anyone.", ["light", "sound", "speech"]),
    ("Wait for them to move aside instead of asking them.", ["speech"]),
    ("Instead of speaking, nod.", ["speech"]),
    ("You made a mistake that you cannot recover from.", []),
])
def test_reads_prohibitions(text, prohibited):
    assert ground(text, MOBILE).prohibited == prohibited


def test_a_persons_words_are_not_the_robots():
    assert ground('Respond to a person saying, "Come here."', MOBILE).speech == []
    assert ground("Once they stop, nod", MOBILE).counts == []


def test_prohibited_groups_refuse_their_skills():
    refused = ground("You cannot speak.", MOBILE).refused(MOBILE)
    assert refused == {"say"}


def test_binding_puts_stated_values_into_the_parameters_they_feed():
    code = ('def b(c: str = "red", n: int = 1, words: str = "hi", d: float = 0.2):\n    """b."""\n'
            '    for i in range(n):\n        set_light(color=c)\n    say(text=words)\n    move_forward(distance=d)\n')
    g = ground("Blink green three times, say 'on my way' and drive backwards two metres", MOBILE)
    fixed, _, notes = bind(g, ast.parse(code), {"c": "red", "n": 1, "words": "hi", "d": 0.2},
                           {"c": ["red", "green"]}, SOUNDS)
    assert fixed == {"c": "green", "n": 3, "words": "on my way", "d": -2.0}
    assert len(notes) == 4


def test_clauses_keep_quotes_whole_and_mark_descriptions():
    parts = clauses("A person waves at you. Say 'hello, then goodbye', then nod twice.")
    assert parts == [("A person waves at you", False), ("Say 'hello, then goodbye'", True), ("nod twice", True)]


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_composer_picks_motifs_whose_parameters_take_the_stated_values(robot):
    composer, allowed = _composer(robot)
    plan = composer.plan("Drive 60 centimetres forward, then turn 45 degrees to your left.", allowed)
    assert [m.name for _, m, _ in plan] == ["drive_forward", "turn"]
    source, defaults, _, pinned, lines = composer.compose("Blink yellow twice.", allowed, "blink_twice")
    assert pinned == {"blink_light_color": "yellow", "blink_light_times": 2} and "`blink_light`" in lines[0]


def test_composed_program_runs_and_shows_the_stated_values():
    from genem.bench.predicates import evaluate
    from genem.execution import run_program

    composer, allowed = _composer("mobile")
    source, *_ = composer.compose("Blink purple four times, then turn right 90 degrees.", allowed, "b")
    result = run_program(source, "mobile", "empty", name="b", learned=motif_code("mobile"))
    verdict = evaluate(result, [{"is": "light_flashes", "color": "purple", "count": 4},
                                {"is": "turns", "angle_deg": -90}])
    assert verdict.passed, verdict


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_a_colour_during_a_step_lights_up_before_it_without_waiting(robot):
    composer, allowed = _composer(robot)
    plan = composer.plan("Nod twice while glowing green, and turn the light off when you are done.", allowed)
    light = next(s.name for s in composer.robot.skills if s.group == "light" and not s.blocking and
                 any(p.name == "color" for p in s.params))
    assert [m.name for _, m, _ in plan][:2] == [light, "nod"]
    assert plan[0][2].colours == ["green"] and "off" in plan[-1][1].name
    # a "while" clause with no colour qualifies the step: it adds no step of its own
    plan = composer.plan("Play the alert sound three times while standing completely still.", allowed)
    assert len(plan) == 1 and "base" in plan[0][2].prohibited


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_particles_name_the_motif(robot):
    composer, allowed = _composer(robot)
    names = [m.name for _, m, _ in composer.plan("Look down at the floor, then up at the ceiling.", allowed)]
    assert names == ["look_down", "look_up"]
    names = [m.name for _, m, _ in composer.plan("Light up purple for five seconds, then switch your light off.",
                                                 allowed)]
    assert names[0] == "glow" and "off" in names[1]


def test_the_critic_looks_for_a_commands_own_actions():
    from genem.execution import run_program
    from genem.pipeline.critic import critique

    nods = run_program('def n():\n    """N."""\n    tilt_head(angle=0.3)\n    tilt_head(angle=0.0)\n', "mobile",
                       "empty", name="n")
    composed = run_program('def n():\n    """N."""\n    nod(times=2)\n', "mobile", "empty", name="n",
                           learned=motif_code("mobile"))
    plain, followed = critique(nods, [], None, ["nod"]), critique(composed, [], None, ["nod"])
    assert followed.score > plain.score and "0/1 of the instruction's actions" in plain.note


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_when_someone_is_talking_the_composed_program_lets_them_finish(robot):
    from genem.execution import run_program
    from genem.pipeline.critic import norm_breaches

    composer, allowed = _composer(robot)
    text = "The person in front of you is chatting away. Say goodbye and leave."
    names = [m.name for _, m, _ in composer.plan(text, allowed)]
    assert names == ["say_goodbye" if robot == "mobile" else "bow", "leave"]  # the quadruped cannot speak
    source, *_ = composer.compose(text, allowed, "bye")
    assert "let_them_finish()" in source
    result = run_program(source, robot, "talking", name="bye", learned=motif_code(robot))
    assert result.ok and norm_breaches(result) == []
    if robot != "mobile":
        return
    rude = run_program('def b():\n    """B."""\n    say(text="Goodbye, I have to go now.")\n', robot, "talking",
                       name="b")
    assert norm_breaches(rude) and "spoke over" in norm_breaches(rude)[0]


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_manner_words_qualify_the_step_and_do_not_pick_the_motif(robot):
    composer, allowed = _composer(robot)
    assert [m.name for _, m, _ in composer.plan("Nod slowly, then beep.", allowed)] == ["nod", "beep"]
    plan = composer.plan("Wave at the person, politely, without a sound.", allowed)
    assert len(plan) == 1 and "sound" in plan[0][2].prohibited


@pytest.mark.parametrize("text, said", [
    ("Tell the person the meeting moved to 3 pm.", "The meeting moved to 3 pm."),
    ("Tell them their taxi has arrived, then wave.", "Your taxi has arrived."),
    ("Ask them to follow you.", "Could you please follow me?"),
    ("Let the visitor know that lunch is ready", "Lunch is ready."),
    ("Remind him to take his umbrella", "Please remember to take your umbrella."),
    ("Tell her that you can help", "I can help."),
    ("Ask them whether they are okay.", "Are you okay?"),  # an indirect question, asked directly
    ("Ask them, in a friendly way, whether they need directions.", "Do you need directions?"),
    ("Ask her politely if she can move aside.", "Can you move aside?"),
])
def test_reported_speech_is_said_from_the_listeners_point_of_view(text, said):
    assert ground(text, MOBILE).speech == [said]


@pytest.mark.parametrize("text", ["Tell a joke.", "Ask them a question.", "Ask them something."])
def test_no_words_are_made_up_where_none_are_reported(text):
    assert ground(text, MOBILE).speech == []


def test_asking_for_help_has_the_everyday_words_as_offering_it_does():
    # (as "offer to help" is "Can I help you?": the act names its words, nothing is made up)
    assert ground("Ask her for a hand.", MOBILE).speech == ["Could you help me, please?"]
    assert ground("Offer to help.", MOBILE).speech == ["Can I help you?"]


@pytest.mark.parametrize("text, mobile, quadruped", [
    ("Show a sad face without moving your base.", ["base"], ["base"]),
    ("Keep your head still and flash orange twice.", ["head"], ["body"]),
    ("Turn left without moving your head.", ["head"], ["body"]),
    ("Say hello, but do not move.", ["base"], ["base"]),
    ("Stay where you are and blink red.", ["travel"], ["travel"]),  # going anywhere; turning on the spot is staying
    ("Stay where you are and turn to face them.", [], []),
])
def test_the_part_a_prohibition_names_is_the_one_ruled_out(text, mobile, quadruped):
    assert ground(text, MOBILE).prohibited == mobile
    assert ground(text, load_robot("quadruped")).prohibited == quadruped


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_headings_constraints_and_pauses_are_not_steps(robot):
    composer, allowed = _composer(robot)

    def names(text):
        return [m.name for _, m, _ in composer.plan(text, allowed)]

    assert names("Make some noise: two beeps, then a chime.") == ["beep", "chime"]
    assert names("Stay where you are and glance to your left.") == ["glance"]
    assert names("Keep your head still and flash orange twice.") == ["blink_light"]
    assert names("Drive forward one metre, stop, and beep once.") == ["drive_forward", "hold_still", "beep"]


def test_a_repeated_motif_repeats_for_a_stated_time():
    composer, allowed = _composer("mobile")
    _source, _defaults, _choices, pinned, _lines = composer.compose("Blink red for four seconds.", allowed, "b")
    assert pinned["blink_light_times"] == 8  # 0.25 s on + 0.25 s off


def test_a_motif_is_found_by_meaning_where_no_word_is_shared():
    from genem.llm import embeddings

    if not embeddings.available():
        pytest.skip("the embedding model is not installed")
    composer, allowed = _composer("mobile", semantic=True)
    assert [m.name for _, m, _ in composer.plan("Act surprised.", allowed)] == ["startle"]
    lexical, _ = _composer("mobile", semantic=False)
    assert [m.name for _, m, _ in lexical.plan("Act surprised.", allowed)] != ["startle"]


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_an_obligation_is_an_order_and_a_leaving_person_is_waited_for(robot):
    composer, allowed = _composer(robot)
    plan = composer.plan("A man blocks the door. You need to get past him.", allowed)
    assert [m.name for _, m, _ in plan] == ["get_past"]
    plan = composer.plan("Your guest walks off. Say goodbye as she leaves.", allowed)
    assert [m.name for _, m, _ in plan][:2] == ["wait_until_leaving", "say_goodbye" if robot == "mobile" else
                                                 plan[1][1].name]


@pytest.mark.parametrize("text, said", [
    ("Wait until they are done, then say excuse me.", ["Excuse me!"]),
    ("Say that you are ready and nod.", ["I am ready."]),
    ("Remind the last person to switch off the lights.", ["Please remember to switch off the lights."]),
    ("Say something nice.", []),
    ("A person says hi. Wave back.", []),
])
def test_unquoted_words_after_say_are_said(text, said):
    assert ground(text, MOBILE).speech == said


def test_and_before_an_everyday_verb_starts_a_step():
    composer, allowed = _composer("mobile")
    names = [m.name for _, m, _ in composer.plan("Welcome a guest at the door and lead them one metre forward.",
                                                 allowed)]
    assert names[-1] == "drive_forward" and len(names) == 2


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_a_situation_alone_gets_the_response_its_norm_calls_for(robot):
    composer, allowed = _composer(robot)
    assert [m.name for _, m, _ in composer.plan("A man walking past waves at you.", allowed)][0] == "wave_hello"
    thanks = composer.plan("Someone thanks you for holding the door.", allowed)
    assert thanks[0][1].name == "nod"
    if robot == "mobile":
        assert thanks[1][2].speech == ["You're welcome!"]
    # an order comes first: the norm is only for an instruction that asks for nothing outright
    assert [m.name for _, m, _ in composer.plan("A man walking past waves at you. Nod twice.", allowed)] == ["nod"]


@pytest.mark.parametrize("text, field, value", [
    ("Rotate 30 degrees clockwise.", "directions", ["right"]),
    ("Turn anti-clockwise a quarter turn.", "directions", ["left"]),
    ("Walk forward another metre.", "distances_m", [1.0]),
    ("Give two short beeps.", "counts", [("beep", 2)]),
])
def test_reads_more_ways_of_stating_values(text, field, value):
    assert getattr(ground(text, MOBILE), field) == value


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_an_and_before_a_counted_action_starts_a_step_and_head_phrases_name_gaze(robot):
    composer, allowed = _composer(robot)
    names = [m.name for _, m, _ in composer.plan("Give two short beeps and one long blink of green.", allowed)]
    assert names == ["beep", "blink_light"]
    assert "shake_head" not in [m.name for _, m, _ in composer.plan("Lower your head.", allowed)]


def test_a_count_with_values_of_its_own_is_a_step_and_bare_quoted_words_are_said():
    composer, allowed = _composer("mobile")
    plan = composer.plan("Blink twice in red, then three times in green.", allowed)
    assert [(m.name, g.colours, g.counts) for _, m, g in plan] == [
        ("blink_light", ["red"], [("blink", 2)]), ("blink_light", ["green"], [("blink", 3)])]
    plan = composer.plan('Repeat after me: "robots are friends".', allowed)
    assert plan[-1][2].speech == ["robots are friends"]


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_at_the_same_time_and_while_run_steps_together(robot):
    composer, allowed = _composer(robot)
    plan = composer.plan("I'd like you to nod twice and, at the same time, play the happy sound.", allowed)
    assert [m.name for _, m, _ in plan] == ["play_sound", "nod"]  # the sound starts first and does not wait
    if robot == "mobile":
        source = composer.compose('Say "over here" while you turn around.', allowed, "t")[0]
        assert "wait=False" in source and source.index("say(") < source.index("turn(")


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_respond_means_what_the_situation_calls_for(robot):
    composer, allowed = _composer(robot)
    plan = composer.plan("Someone across the room waves at you. Respond.", allowed)
    assert plan and plan[0][1].name == "wave_hello"
    plan = composer.plan("Once you have turned left, beep.", allowed)
    assert [m.name for _, m, _ in plan] == ["turn", "beep"]


def test_making_a_sound_after_a_negation_is_silence():
    assert ground("Respond without lighting up or making a sound.", MOBILE).prohibited == ["light", "sound", "speech"]
    assert ground("No beeps, please.", MOBILE).prohibited == ["sound"]


def test_reported_words_are_not_what_the_robot_does():
    assert ground("Tell them to leave the package by the door.", MOBILE).speech == [
        "Please leave the package by the door."]
    composer, allowed = _composer("quadruped")
    plan = composer.plan("A courier stops in front of you. Tell them to leave the package by the door.", allowed)
    assert "leave" not in [m.name for _, m, _ in plan]


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_waits_likenesses_and_gaze_phrases(robot):
    composer, allowed = _composer(robot)

    def names(text):
        return [m.name for _, m, _ in composer.plan(text, allowed)]

    assert names("Beep, wait two seconds, and beep again.") == ["beep", "hold_still", "beep"]
    assert len(names("Glow red, then green, like a traffic light.")) == 2
    assert names("Glow yellow for 2 seconds while beeping.")[0] == "play_sound"  # the sound starts with the glow


@pytest.mark.parametrize("text, said", [
    ("A man walks off and leaves his scarf behind. No, he left his scarf on the bench. Let him know.",
     ["Excuse me, you left your scarf!"]),
    ("Someone dropped their ticket. Tell them before they go.", ["Excuse me, you dropped your ticket!"]),
    ("Let them know before they leave.", []),
])
def test_what_to_let_someone_know_can_come_from_the_situation(text, said):
    assert ground(text, MOBILE).speech == said


def test_a_later_part_with_its_own_subject_is_not_a_step_and_let_them_know_says_the_situation():
    composer, allowed = _composer("mobile")
    plan = composer.plan("A woman walks off and left her bag behind. Let her know before she gets too far away.",
                         allowed)
    assert len(plan) == 1 and plan[0][2].speech == ["Excuse me, you left your bag!"]


@pytest.mark.parametrize("text, pace", [("Nod slowly.", "slow"), ("A quick glance to the left.", "fast"),
                                        ("Gently lie down.", "slow"), ("The person is fast asleep. Wake up.", ""),
                                        ("Nod twice.", "")])
def test_pace_is_read(text, pace):
    assert ground(text, MOBILE).pace == pace


@pytest.mark.parametrize("text, pattern", [("Let your light pulse purple.", "pulse"), ("Flash red.", "blink"),
                                           ("Glow a steady blue.", "solid"), ("Turn left.", "")])
def test_light_pattern_is_read(text, pattern):
    assert ground(text, MOBILE).light_pattern == pattern


def test_dim_light_and_a_couple_of_seconds_are_read():
    g = ground("Glow a dim white for a couple of seconds, then nod a few times.", MOBILE)
    assert g.brightness == [0.3] and g.durations_s == [2.0] and g.counts == [("nod", 3)]
    assert ground("A couple of people walk in.", MOBILE).empty()


def _program(robot: str, text: str) -> str:
    composer, allowed = _composer(robot)
    source, *_ = composer.compose(text, allowed, "b")
    return source


def test_slowly_and_quickly_move_speeds_and_repeat_times_within_range():
    slow, plain, fast = (_program("mobile", t) for t in ("Nod slowly three times.", "Nod three times.",
                                                          "Nod quickly three times."))
    speed = [float(re.search(r"nod_speed: float = ([\d.]+)", p).group(1)) for p in (slow, plain, fast)]
    assert speed[0] < speed[1] < speed[2] <= 3.0
    blink = _program("mobile", "Blink red slowly for four seconds.")
    on = float(re.search(r"blink_light_on_s: float = ([\d.]+)", blink).group(1))
    times = int(re.search(r"blink_light_times: int = (\d+)", blink).group(1))
    assert on > 0.25 and abs(times * 2 * on - 4.0) <= 0.6  # slower blinks, still about four seconds in all


def test_a_pulsing_light_is_pulsed_and_a_stated_side_picks_the_leg():
    assert "set_light_pattern: str = 'pulse'" in _program("mobile", "Spin around once while your light pulses purple.")
    assert "_leg: str = 'left'" in _program("quadruped", "Raise your left front paw and hold it for two seconds.")


def test_headings_and_colons():
    composer, allowed = _composer("quadruped")
    names = [m.name for _, m, _ in composer.plan("Show that you are excited: wiggle your body and flash green.",
                                                  allowed)]
    assert names == ["wiggle", "blink_light"]
    composer, allowed = _composer("mobile")
    plan = composer.plan("Say this: 'hello there'.", allowed)
    assert len(plan) == 1 and plan[0][2].speech == ["hello there"]
    plan = composer.plan("You need to get past, but you are in no hurry: wait for them to move aside.", allowed)
    assert plan[0][1].name == "get_past"  # a long clause before a colon is a step, not a heading


def test_an_instruction_naming_nobody_gets_no_motif_for_a_person():
    composer, allowed = _composer("mobile")
    plan = composer.plan("Go forward two metres, then turn 90 degrees to your left, and finally go another 50 cm.",
                         allowed)
    assert "person" not in plan[-1][1].name and plan[-1][1].name in ("drive_forward", "move_forward")
    assert composer.plan("Walk up to the person.", allowed)[0][1].name == "approach_person"


def test_order_words_repeats_and_the_same_amount():
    composer, allowed = _composer("mobile")

    def plan(text):
        return composer.plan(text, allowed)

    lights = plan("First turn your light green, second make it yellow, and last make it red, about a second each.")
    assert [g.colours for _, _, g in lights] == [["green"], ["yellow"], ["red"]]
    assert all(g.durations_s == [1.0] and not g.counts for _, _, g in lights)  # "first" is an order, not a count
    triangle = plan("Go forward a metre, turn left 120 degrees, and do that three times in all.")
    assert [m.name for _, m, _ in triangle] == ["drive_forward", "turn"] * 3
    back = plan("Turn 90 degrees to the right, then turn back to the left by the same amount.")
    assert back[-1][2].angles_deg == [90.0]


def test_a_colour_with_a_motion_lights_up_and_colours_in_a_row_each_show():
    source = _program("mobile", "Turn 90 degrees to the right with your light red, then turn left in green.")
    assert source.index("set_light(") < source.index("turn(") and source.count("set_light(") == 2
    source = _program("mobile", "Turn your light green, then make it yellow, then make it red.")
    # each held before the next, and the last one before the behaviour ends
    assert source.count("set_light(") == 3 and source.count("wait(seconds=") == 3
    composer, allowed = _composer("mobile")
    assert [m.name for _, m, _ in composer.plan("Glow green, then yellow, then red.", allowed)] == ["glow"] * 3


def test_a_little_and_briefly():
    assert "drive_backward_metres: float = 0.2" in _program("mobile", "Go forward two metres, then back up a little.")
    assert "blink_light_times: int = 1" in _program("mobile", "Briefly flash orange.")


def test_reported_words_keep_when_after_a_comma():
    assert ground("Tell everyone that the lab is closing early today, at four o'clock.", MOBILE).speech == [
        "The lab is closing early today, at four o'clock."]
    assert ground("Tell them the taxi is here, and wave.", MOBILE).speech == ["The taxi is here."]


def test_prohibitions_scoped_to_a_pause_and_negated_clauses():
    assert ground("Say 'wait', then stay completely still and quiet for five seconds, then say 'ready'.",
                  MOBILE).prohibited == []
    assert ground("Stay quiet and nod.", MOBILE).prohibited == ["sound", "speech"]
    composer, allowed = _composer("mobile")
    names = [m.name for _, m, _ in composer.plan("Nod to them, and don't follow them when they go.", allowed)]
    assert "follow_person" not in names and "wait_until_leaving" not in names


def test_an_answer_waits_for_what_it_answers():
    source = _program("mobile", "Someone across the room waves at you. Wave back, but stay where you are.")
    assert source.index("wait_for_wave()") < source.index("wave_hello(")
    composer, allowed = _composer("mobile")
    assert composer.plan("Wave back.", allowed)[0][1].name == "wave_hello"  # a waiting motif needs words of waiting
    assert ground("Wave back.", MOBILE).directions == []  # in return, not backwards
    passing = composer.plan("Someone walks across in front of you. Let them cross first, then go two metres.", allowed)
    assert [m.name for _, m, _ in passing] == ["let_them_pass", "drive_forward"]


def test_a_person_who_cannot_hear_gets_a_signal_they_can_see():
    composer, allowed = _composer("quadruped")
    plan = composer.plan("They are hard of hearing and stand in the way. Get past them.", allowed)
    assert plan[0][1].name == "blink_light" and plan[-1][1].name == "get_past"
    assert ground("Call out 'See you tomorrow!'", MOBILE).speech == ["See you tomorrow!"]


def test_a_light_step_of_its_own_keeps_other_steps_off_the_light_and_a_call_waits_for_leaving():
    composer, allowed = _composer("mobile")
    plan = composer.plan("First get up, then glow a dim white for a couple of seconds.", allowed)
    assert plan[0][1].name != "wake_up" and plan[1][1].name == "glow"  # wake_up would light up first
    source = _program("mobile", "Your colleague walks off. Call out 'See you tomorrow!', but stay where you are.")
    assert source.index("wait_until_leaving()") < source.index("say_words(")


def test_a_time_clause_on_their_words_waits_for_them():
    composer, allowed = _composer("quadruped")
    plan = composer.plan("Keep still and watch them while they explain, and only when they ask whether you got it, "
                         "nod yes.", allowed)
    names = [m.name for _, m, _ in plan]
    assert names.index("wait_for_question") < names.index("nod")
    composer, allowed = _composer("mobile")
    assert [m.name for _, m, _ in composer.plan("When they ask, repeat it back.", allowed)] == ["repeat_back"]
    assert "wait_for_question" not in [m.name for _, m, _ in composer.plan(
        "Wait for them to move aside instead of asking them.", allowed)]


def test_the_light_in_a_colour_and_a_sideways_step():
    composer, allowed = _composer("quadruped")
    assert [m.name for _, m, _ in composer.plan("Turn your light green, then make it yellow.", allowed)] == [
        "set_leds", "set_leds"]
    source = _program("quadruped", "Step half a metre sideways to your left.")
    assert "translate_left: float = 0.5" in source and "translate_forward: float = 0.0" in source
    right = _program("quadruped", "Step half a metre to the right.")
    assert "translate_left: float = -0.5" in right or (
        "sidestep_side: str = 'right'" in right and "sidestep_metres: float = 0.5" in right), right
    sideways = _program("quadruped", "Shuffle sideways 30 cm to your left, then stop.")
    assert ("sidestep_side: str = 'left'" in sideways and "sidestep_metres: float = 0.3" in sideways) or (
        "translate_left: float = 0.3" in sideways), sideways
    assert "sidestep_side: str = 'right'" in _program("quadruped", "Sidestep 20 cm to your right.")


def test_constraints_inside_a_clause_and_the_parts_kept_still():
    from genem.pipeline.compose import query
    from genem.robots import load_robot

    mobile = load_robot("mobile")
    assert "sound" not in query("Drive forward without a sound, with your lights kept off").split()
    assert ground("Track them with just your head.", mobile).prohibited == ["base"]
    assert ground("Look left, keeping your base where it is.", mobile).prohibited == ["base"]
    assert ground("Nod with your head.", mobile).prohibited == []
    composer, allowed = _composer("mobile")
    plan = composer.plan("Give her ten seconds to decide, then make your way past.", allowed)
    assert [m.name for _, m, _ in plan] == ["hold_still", "get_past"]
    assert plan[0][2].durations_s == [10.0]
    plan = composer.plan("Tell them the exit is downstairs, next to the cafe.", allowed)
    assert len(plan) == 1 and plan[0][2].speech == ["The exit is downstairs, next to the cafe."]
    plan = composer.plan("Chime once to ask them to move aside.", allowed)
    assert [m.name for _, m, _ in plan] == ["chime"] and not plan[0][2].speech
    plan = composer.plan("Beep twice, then glow blue, still, with the sound off.", allowed)
    assert len(plan) == 2, plan


def test_the_same_step_again_and_turning_with_the_light_alongside():
    composer, allowed = _composer("mobile")
    plan = composer.plan("Turn left 45 degrees, beep, then do that same turn three more times.", allowed)
    turns = [g for _, m, g in plan if m.name == "turn"]
    assert len(turns) == 4 and all(g.angles_deg == [45.0] and g.directions == ["left"] for g in turns)
    plan = composer.plan("Glance right for 1.5 seconds, then left for the same time.", allowed)
    assert [g.durations_s for _, m, g in plan if m.name == "glance"] == [[1.5], [1.5]]
    plan = composer.plan("While you spin round, glow pink.", allowed)
    assert [m.name for _, m, _ in plan][:1] in (["set_light"], ["glow"]) and len(plan) == 2
    plan = composer.plan("Look up, then to the left, and come back to the middle.", allowed)
    assert plan[-1][1].name in ("look_forward", "look_ahead")
    plan = composer.plan("Ring three chimes four seconds apart.", allowed)
    assert plan[0][1].name == "chime" and plan[0][2].gaps_s == [4.0]


def test_looking_moves_the_gaze_and_the_light_clauses_change_the_light():
    composer, allowed = _composer("mobile")

    def names(text, c=composer, a=allowed):
        return [m.name for _, m, _ in c.plan(text, a)]

    assert names("Look up, then down, then left, then right.") == ["look_up", "look_down", "glance", "glance"]
    assert names("Droop your head and dim your light.") == ["droop", "set_light"]
    assert names("Switch your light on.") == ["glow"] and names("Turn off your lights.") == ["lights_off"]
    assert names("Turn around, then drive back to where you were.") == ["turn", "return_to_start"]
    assert names("Show the person the way to the exit on your left.") == ["point_to"]


def test_a_drive_for_a_time_goes_speed_times_time():
    source = _program("mobile", "Move forward slowly for three seconds.")
    dist = float(re.search(r"move_forward_distance: float = ([\d.]+)", source).group(1))
    speed = float(re.search(r"move_forward_speed: float = ([\d.]+)", source).group(1))
    assert speed < 0.5 and abs(dist - 3 * speed) < 0.01


@pytest.mark.parametrize("text, said", [
    ("Your battery is low. Let the person know.", ["My battery is low."]),
    ("A visitor looks lost. Go over and offer to help.", ["Can I help you?"]),
    ("A man walks off and leaves his scarf behind. Let him know.", ["Excuse me, you left your scarf!"]),
])
def test_what_to_tell_from_the_sentence_before_and_everyday_offers(text, said):
    assert ground(text, MOBILE).speech == said


def test_going_over_is_approaching():
    composer, allowed = _composer("mobile")
    names = [m.name for _, m, _ in composer.plan("A visitor looks lost. Go over and offer to help.", allowed)]
    assert names[0] == "approach_person" and len(names) == 2


@pytest.mark.parametrize("text, said", [
    ("Go to them, then ask how you can help.", "How can I help?"),
    ("Ask them what they need.", "What do you need?"),
    ("Ask her where she is going.", "Where are you going?"),
    ("Ask the visitor what their name is.", "What is your name?"),
    ("Ask them politely what they would like to drink.", "What would you like to drink?"),
    ("Ask what time it is.", "What time is it?"),
])
def test_reported_wh_questions_are_asked_directly(text, said):
    assert ground(text, MOBILE).speech == [said]


def test_staying_where_you_are_rules_out_going_not_turning_on_the_spot():
    from genem.robots import load_robot

    quad = load_robot("quadruped")
    g = ground("Wave back, but stay where you are.", quad)
    assert g.prohibited == ["travel"]
    assert {"walk", "translate", "navigate_to"} <= g.refused(quad) and not {"rotate", "face_person"} & g.refused(quad)
    assert ground("Stay where you are and do not move.", MOBILE).prohibited == ["base"]


def test_alternating_colours_all_at_once_and_as_you_drive():
    composer, allowed = _composer("mobile")
    plan = composer.plan("Flash red and blue alternately four times.", allowed)
    assert [g.colours for _, _, g in plan] == [["red"], ["blue"], ["red"], ["blue"]]
    assert ground("Nod, beep, and blink green, all at once.", MOBILE).counts == []  # "at once" is no count
    names = [m.name for _, m, _ in composer.plan("Beep twice as you drive forward one metre.", allowed)]
    assert "get_past" not in names and "drive_forward" in names and "beep" in names
    assert composer.plan("Thank them as you go past.", allowed)[0][1].name == "get_past"


def test_phrasal_ups_a_quiet_wait_and_a_reminder():
    composer, allowed = _composer("mobile")
    assert composer.plan("Someone walks in looking sad. Cheer them up.", allowed)[0][1].name == "comfort"
    assert ground("Cheer them up.", MOBILE).directions == [] and ground("Look up.", MOBILE).directions == ["up"]
    g = ground("The person is on the phone. Wait quietly until they hang up, then remind them about the meeting.",
               MOBILE)
    assert g.prohibited == [] and g.speech == ["Just a reminder about the meeting."]
    plan = composer.plan("The person is on the phone. Wait quietly until they hang up, then remind them.", allowed)
    assert plan[0][1].name == "let_them_finish"


def test_steps_are_a_distance_and_staying_calm_is_a_rule():
    assert ground("Walk forward three steps.", MOBILE).distances_m == [0.9]
    composer, allowed = _composer("quadruped")
    assert [m.name for _, m, _ in composer.plan("Lie down and stay calm.", allowed)] == ["lie_down"]


def test_nodding_along_and_answering_their_question():
    composer, allowed = _composer("mobile")
    plan = composer.plan("Someone is explaining something. Nod along, and answer when they ask you a question.", allowed)
    assert [m.name for _, m, _ in plan] == ["listen_and_nod", "wait_for_question", "nod"]


def test_a_bare_word_after_then_takes_the_verb_before():
    composer, allowed = _composer("mobile")
    plan = composer.plan("Act surprised, then happy.", allowed)
    assert [c for c, _, _ in plan] == ["Act surprised", "Act happy"]


@pytest.mark.parametrize("text, field, value", [
    ("Turn 45° to the right.", "angles_deg", [45.0]),
    ("Blink 3x in red.", "counts", [("blink", 3)]),
    ("Back up twenty centimetres.", "directions", ["backward"]),
])
def test_signs_and_shorthands(text, field, value):
    assert getattr(ground(text, MOBILE), field) == value


def test_driving_until_a_distance_from_someone_is_going_up_to_them():
    source = _program("mobile", "Drive forward until you are one metre from the person.")
    assert "approach_person_distance: float = 1.0" in source and "drive_forward" not in source


@pytest.mark.parametrize("text, names", [
    ("Before you turn around, beep twice.", ["beep", "turn"]),
    ("After nodding, glow blue.", ["nod", "glow"]),
    # (lit until it is turned off: the robot's own light, not a glow that goes out after its own seconds)
    ("Glow red. After three seconds, turn it off.", ["set_light", "hold_still", "lights_off"]),
    ("After they leave, turn off your lights.", ["wait_until_leaving", "lights_off"]),
])
def test_opening_time_clauses_put_the_steps_in_order(text, names):
    composer, allowed = _composer("mobile")
    assert [m.name for _, m, _ in composer.plan(text, allowed)] == names


def test_quadruped_body_words():
    composer, allowed = _composer("quadruped")

    def names(text):
        return [m.name for _, m, _ in composer.plan(text, allowed)]

    assert names("Lower your body and crawl forward half a metre.") == ["crouch", "drive_forward"]
    assert names("Raise your right paw and wave it twice.") == ["raise_front_leg", "wave_front_leg"]


@pytest.mark.parametrize("text, field, value", [
    ("Chime half a dozen times.", "counts", [("chime", 6)]),
    ("Blink a dozen times.", "counts", [("blink", 12)]),
    ("Give a pair of nods.", "counts", [("nod", 2)]),
    ("Back up a metre and a half.", "distances_m", [1.5]),
    ("Pause for three seconds and a half.", "durations_s", [3.5]),
    ("Drive on, but never come within 80 cm of anyone.", "clearance_m", [0.8]),
    ("Drive on, but never come within 80 cm of anyone.", "distances_m", []),
    ("Go round them with plenty of room.", "clearance_m", [1.0]),
    ("Keep at least two metres away from the child and wave.", "clearance_m", [2.0]),
])
def test_dozens_halves_after_the_unit_and_a_distance_to_keep(text, field, value):
    assert getattr(ground(text, MOBILE), field) == value


def _names(robot: str, text: str) -> list[str]:
    composer, allowed = _composer(robot)
    return [m.name for _, m, _ in composer.plan(text, allowed)]


@pytest.mark.parametrize("text, names", [
    ("Nod and play a chime, then do that again.", ["nod", "chime", "nod", "chime"]),
    ("Spin around, then do it again twice.", ["spin", "spin", "spin"]),
    ("Glance left. Once more.", ["glance", "glance"]),
    ("Chime before you set off, then drive forward half a metre.", ["chime", "drive_forward"]),
    ("Turn left and stay silent the entire time.", ["turn"]),
    ("Wave hello and use no lights.", ["wave_hello"]),
])
def test_again_setting_off_and_rules_that_are_no_steps(text, names):
    assert _names("mobile", text) == names


def test_a_light_with_a_motion_comes_on_before_it_and_stays_on():
    composer, allowed = _composer("mobile")
    plan = composer.plan("Back up 40 centimetres with your lights flashing yellow.", allowed)
    assert [m.name for _, m, _ in plan] == ["set_light", "drive_backward"]
    assert plan[0][2].colours == ["yellow"] and plan[0][2].light_pattern == "blink"
    assert plan[1][2].distances_m == [0.4]


def test_a_gesture_that_says_it_is_the_step_and_has_no_words():
    g = ground("Let them know with a wave that you are leaving.", MOBILE)
    assert g.speech == []
    assert _names("mobile", "Let them know with a wave that you are leaving.")[-1] == "wave_hello"
    assert ground("Let them know that you are leaving.", MOBILE).speech == ["I am leaving."]


@pytest.mark.parametrize("text, prohibited", [
    ("Someone greets you. Nod, but don't leave your spot.", ["travel"]),
    ("Look around without driving off.", ["travel"]),
    ("Look around without moving.", ["base"]),
    ("Don't speak until the person has finished, then say thanks.", []),
    ("Do not speak. Wave.", ["speech"]),
])
def test_leaving_is_travel_and_a_silence_until_something_is_a_pause(text, prohibited):
    assert ground(text, MOBILE).prohibited == prohibited


def test_unquoted_words_leave_out_how_often_and_the_next_order():
    assert ground("Say good night twice.", MOBILE).speech == ["Good night!"]
    assert ground("Before you say see you later, nod.", MOBILE).speech == ["See you later!"]
    assert ground("Excuse yourself and go.", MOBILE).speech == ["Excuse me, I have to go."]


def test_a_reply_as_they_arrive_a_held_pose_and_heading_off():
    assert _names("mobile", "A child runs over to you. As they arrive, perk up.")[-1] == "perk_up"
    assert _names("quadruped", "Sit for four seconds, then stand.") == ["sit", "hold_still", "stand"]
    assert _names("quadruped", "Say goodbye and head off.")[-1] == "leave"


def test_the_critic_says_when_stated_words_cannot_be_said():
    from genem.execution import run_program
    from genem.pipeline.critic import value_checks

    g = ground("Tell them the shop is closed.", MOBILE)
    quiet = run_program('def t():\n    """t."""\n    wait(seconds=0.5)\n', "quadruped", "empty")
    assert value_checks(quiet, g) == [("the words 'The shop is closed.' (this robot cannot speak)", False)]
    mute = run_program('def t():\n    """t."""\n    wait(seconds=0.5)\n', "mobile", "empty")
    assert value_checks(mute, g) == [("the words 'The shop is closed.'", False)]


def test_turning_back_undoes_the_last_turn_and_a_gesture_to_say_something_has_no_words():
    composer, allowed = _composer("mobile")
    plan = composer.plan("Turn right 60 degrees, beep, then turn back.", allowed)
    assert [m.name for _, m, _ in plan] == ["turn", "beep", "turn"]
    assert plan[2][2].directions == ["left"] and plan[2][2].angles_deg == [60.0]
    assert ground("Nod to say yes.", MOBILE).speech == [] and ground("Please say yes.", MOBILE).speech == ["Yes!"]
    assert _names("mobile", "Nod to say yes.") == ["nod"]


def test_eye_contact_going_up_to_someone_and_a_stated_brightness_over_dim():
    assert _names("mobile", "Make eye contact with the visitor.") == ["watch_person"]
    assert _names("mobile", "Drive forward until you are next to the person.") == ["approach_person"]
    assert ground("Dim the light to 20% brightness.", MOBILE).brightness == [0.2]
    assert _names("quadruped", "Walk back and forth four times.") == ["drive_back_and_forth"]


@pytest.mark.parametrize("robot, text, names", [
    ("mobile", "A boy waves at you. Wave back.", ["wave_hello"]),
    ("mobile", "Someone rushes past. Just carry on as you were.", ["hold_still"]),
    ("mobile", "Someone strolls past. Ignore them: no lights, no sounds.", ["hold_still"]),
    ("mobile", "Beep, and once they've walked past, glow green.", ["beep", "let_them_pass", "glow"]),
    ("mobile", "When the visitor reaches you, bow.", ["await_person", "bow"]),
    ("mobile", "Someone beckons from the door. Before you set off, chime, then go over and stop in front of them.",
     ["chime", "approach_person"]),
    ("quadruped", "Lie down, stay lying down for five seconds, then stand back up.", ["lie_down", "hold_still", "stand"]),
    ("mobile", "Look up at the ceiling, then look left, and end up facing forward.", ["look_up", "glance", "look_forward"]),
    ("mobile", "Have a look around: first to your right, then to your left.", ["look_around", "glance", "glance"]),
])
def test_situations_that_wait_rest_or_carry_on(robot, text, names):
    assert _names(robot, text) == names


def test_each_with_every_the_whole_way_back_and_a_circle_across():
    composer, allowed = _composer("mobile")
    plan = composer.plan("Beep three times and glow blue with each beep.", allowed)
    assert [m.name for _, m, _ in plan].count("beep") == 3 and [m.name for _, m, _ in plan].count("lights_off_now") == 3
    plan = composer.plan("Drive forward 0.8 metres, then back up the whole way.", allowed)
    assert [(m.name, g.distances_m) for _, m, g in plan] == [("drive_forward", [0.8]), ("drive_backward", [0.8])]
    plan = composer.plan("Drive in a circle two metres across.", allowed)
    assert plan[0][1].name == "drive_circle" and plan[0][2].distances_m == [1.0]
    assert ground("Glow a faint, dim green.", MOBILE).brightness == [0.2]
    assert ground("Glance over your right shoulder.", MOBILE).angles_deg == [90.0]


def test_a_stillness_while_they_talk_is_no_rule_for_after():
    g = ground("While they are talking, stay completely still; once they have finished, nod.", MOBILE)
    assert g.prohibited == []
    assert _names("mobile", "While they are talking, stay completely still; once they have finished, nod.")[-2:] == [
        "let_them_finish", "nod"]


def test_an_answer_with_its_words_is_no_bare_response_to_the_situation():
    """"Answer yes" says what to answer: the question is waited for and answered, not replaced by the reaction
    the situation calls for (a listening nod); a bare "respond" still takes the reaction."""
    composer, allowed = _composer("mobile")
    plan = composer.plan("A colleague is about to teach you how the printer works. Listen quietly, and when they ask if "
                         "it is clear, reply yes.", allowed)
    names = [m.name for _, m, _ in plan]
    assert "wait_for_question" in names and names[-1] == "nod", names
    assert [m.name for _, m, _ in composer.plan("Someone waves at you. Respond.", allowed)] != []


def test_waking_from_standby_and_hearing_someone_out():
    from genem.pipeline.compose import query

    composer, allowed = _composer("mobile")
    assert composer.pick("Come out of standby mode", allowed).name == "wake_up"
    assert composer.pick("Hear her out", allowed).name == "let_them_finish"
    assert "saying" not in query("Listen without saying a word").split()


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_the_means_named_for_a_message_are_its_steps(robot):
    """"Welcome the guest with a bow and a happy sound": the bow and the sound, in that order; what the means
    convey ("that you agree") is no step of its own, and a noun means takes no verb from the clause before it."""
    assert _names(robot, "Welcome the guest with a bow and a happy sound.") == ["bow", "play_happy"]
    names = _names(robot, "Stay where you are and tell them, by nodding and flashing blue, that you agree.")
    assert names[0] == "nod" and len(names) == 2 and "light" in names[1], names
    composer, allowed = _composer(robot)
    plan = composer.plan("Answer with three beeps and a red light.", allowed)
    assert [m.name for _, m, _ in plan][0] == "beep" and plan[0][2].counts == [("beep", 3)]
    assert plan[1][2].colours == ["red"]


def test_a_soft_light_is_dim_and_a_gentle_nod_is_no_light_level():
    assert ground("Show a gentle green glow.", MOBILE).brightness == [0.4]
    assert ground("Switch on a soft blue light.", MOBILE).brightness == [0.4]
    assert ground("Nod gently, then glow green.", MOBILE).brightness == []
    assert ground("Glow a soft, faint pink.", MOBILE).brightness == [0.2]


@pytest.mark.parametrize("text", ["Watch them without moving from your place.", "Don't move from where you are.",
                                  "Never budge off the spot, and nod."])
def test_not_moving_from_a_place_rules_out_travel_not_turning(text):
    assert ground(text, load_robot("quadruped")).prohibited == ["travel"]
    assert ground("Don't move your head.", MOBILE).prohibited == ["head"]


def test_keeping_the_lights_off_is_a_rule_not_a_step():
    composer, allowed = _composer("mobile")
    g = ground("Keep your lights switched off, and nod twice.", MOBILE)
    assert "light" in g.prohibited
    allowed = {a for a in allowed if not composer._uses_group(composer._motif(a), "light")}
    assert [m.name for _, m, _ in composer.plan("Keep your lights switched off, and nod twice.", allowed)] == ["nod"]


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_averting_the_gaze_and_watching_until_they_have_gone(robot):
    composer, allowed = _composer(robot)
    assert composer.pick("Avert your gaze to the right", allowed).name == "look_away"
    assert composer.pick("look away from her", allowed).name == "look_away"
    plan = composer.plan("Flash twice, then follow her with your eyes, without a sound, until she has gone.", allowed)
    assert len(plan) == 2 and plan[1][2].durations_s == [10.0] and composer._moves_gaze(plan[1][1])
    assert composer.plan("Follow her with your eyes for two seconds.", allowed)[0][2].durations_s == [2.0]


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_a_signal_to_someone_walking_off_waits_until_they_set_off(robot):
    composer, allowed = _composer(robot)
    source = composer.compose("Your friend heads off home. Blink your light blue twice.", allowed, "bye")[0]
    body = [line.strip() for line in source.splitlines() if line.startswith("    ") and not line.strip().startswith("#")]
    assert body[1].startswith("wait_until_leaving(") and body[2].startswith("blink_light("), body


def test_three_quarters_of_a_turn_and_bidding_farewell():
    assert ground("Spin three quarters of a turn to the right.", MOBILE).angles_deg == [270.0]
    assert ground("Make a three-quarter turn.", MOBILE).angles_deg == [270.0]
    assert ground("Bid the visitors farewell.", MOBILE).speech == ["Farewell!"]


@pytest.mark.parametrize("text, rule", [("Nod, but refrain from beeping.", "sound"), ("Avoid any lights.", "light"),
                                        ("Walk a metre forward, avoiding any noise.", "sound")])
def test_avoiding_and_refraining_are_prohibitions_not_steps(text, rule):
    assert rule in ground(text, MOBILE).prohibited
    assert all(m not in ("beep", "blink_light", "glow") for m in _names("mobile", text))


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_a_glow_beside_a_step_with_a_light_of_its_own_colours_that_light(robot):
    composer, allowed = _composer(robot)
    plan = composer.plan("Wake up slowly, glowing a faint blue.", allowed)
    assert [m.name for _, m, _ in plan] == ["wake_up"]
    assert plan[0][2].colours == ["blue"] and plan[0][2].brightness == [0.2]


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_amounts_after_then_and_repeats_over_a_colon(robot):
    composer, allowed = _composer(robot)
    plan = composer.plan("Turn 30 degrees right, then 60 degrees to your left.", allowed)
    assert [(m.name, gs.angles_deg, gs.directions) for _, m, gs in plan] == [
        ("turn", [30.0], ["right"]), ("turn", [60.0], ["left"])]
    assert _names(robot, "Twice over: chime and then a single nod.") == ["chime", "nod", "chime", "nod"]
    plan = composer.plan("Walk a metre forward, turn right, then walk another metre.", allowed)
    assert plan[0][1].name == plan[2][1].name and plan[2][2].distances_m == [1.0]


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_alternating_colours_so_many_of_each(robot):
    composer, allowed = _composer(robot)
    plan = composer.plan("Alternate your light between red and green, showing each colour two times.", allowed)
    assert [gs.colours for _, _, gs in plan] == [["red"], ["green"], ["red"], ["green"]]
    assert all("times" in {p.name for p in m.params} for _, m, _ in plan)


def test_at_the_same_time_as_you_say_is_while():
    parts = clauses("At the same time as you say 'welcome', glow blue.")
    assert parts == [("glow blue", True), ("while you say 'welcome'", True)]


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_stillness_until_they_finish_is_a_wait_without_moving(robot):
    composer, allowed = _composer(robot)
    plan = composer.plan("Someone beside you is on the phone. Keep completely still until they have hung up, then nod.",
                         allowed)
    assert [m.name for _, m, _ in plan] == ["let_them_finish", "nod"] and plan[0][2].still
    source = composer.compose("Someone beside you is on the phone. Keep completely still until they have hung up, "
                              "then nod.", allowed, "phone")[0]
    assert "still=True" in source.replace(" ", "") or "still:bool=True" in source.replace(" ", ""), source
    assert "await_person(" not in source and "turn_to_person(" not in source


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
@pytest.mark.parametrize("text", ["Someone waves at you. Ignore them.", "A person waves at you. Don't respond to it."])
def test_an_instruction_not_to_react_holds_still_without_facing_anyone(robot, text):
    composer, allowed = _composer(robot)
    source = composer.compose(text, allowed, "no_reply")[0]
    body = [line.strip() for line in source.splitlines() if line.startswith("    ") and not line.strip().startswith("#")]
    assert [line.split("(")[0] for line in body[1:]] == ["hold_still"], body


def test_something_they_can_hear_is_a_sound_or_words():
    composer, allowed = _composer("quadruped")
    m = composer.pick("Get his attention with something he can hear", allowed)
    assert composer._uses_group(m, "sound") or composer._uses_group(m, "speech")


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_facing_forward_again_turns_the_base_back_and_facing_the_start_faces_it(robot):
    """After facing someone, "go back to facing forward" turns the base back to the start heading (a look to the
    side is undone the same way); "face back towards where you started" faces the start spot."""
    composer, allowed = _composer(robot)
    plan = composer.plan("Turn to the person and nod, then go back to facing forward.", allowed)
    assert plan[-1][1].name == "face_start_heading"
    assert composer.plan("Look ahead again.", allowed)[-1][1].name != "face_start_heading"
    plan = composer.plan("Drive forward a metre, then turn so that you face back towards where you started.", allowed)
    assert plan[-1][1].name == "face_start_point"


def test_seconds_as_s_and_two_tellings_and_a_telling_ruled_out():
    assert ground("Hold it for 2 s, then 0.5s more.", MOBILE).durations_s == [2.0, 0.5]
    assert ground("Play some 1990s music.", MOBILE).durations_s == []
    assert ground("Ask the visitors to wait here, and tell them the guide is coming.", MOBILE).speech == [
        "Could you please wait here?", "The guide is coming."]
    g = ground("Walk up to them, but don't ask them to leave.", MOBILE)
    assert g.speech == [] and g.prohibited == ["speech"]
    assert ground("Wait there: no lights, sounds or words.", MOBILE).prohibited == ["light", "sound", "speech"]
    assert ground("Don't beep, glow green and nod.", MOBILE).prohibited == ["sound"]
    assert ground("Back up without turning your base.", MOBILE).prohibited == []
    assert ground("Keep quiet and dark.", MOBILE).prohibited == ["light", "sound", "speech"]


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
@pytest.mark.parametrize("text, names", [
    ("Bob your head three times.", ["nod"]),
    ("Peek to the right.", ["glance"]),
    ("Blink blue once and finish with a beep.", ["blink_light", "beep"]),
    ("Nod, and after you've done that, chime.", ["nod", "chime"]),
    ("Turn left, and only then beep.", ["turn", "beep"]),
    ("Nod, then keep quiet and dark, and stay exactly where you are.", ["nod"]),
    ("Glance left so they know you noticed.", ["glance"]),
    ("Signal that you agree with a nod and a chime.", ["nod", "chime"]),
])
def test_more_clause_readings(robot, text, names):
    assert _names(robot, text) == names


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_stop_short_a_kept_colour_and_a_light_only_while(robot):
    composer, allowed = _composer(robot)
    plan = composer.plan("Go over to them and stop about two metres short.", allowed)
    assert [m.name for _, m, _ in plan] == ["approach_person"] and plan[0][2].distances_m == [2.0]
    plan = composer.plan("Glow purple, then make it blink.", allowed)
    assert plan[-1][2].colours == ["purple"]
    names = [m.name for _, m, _ in composer.plan("Spin round with your light glowing red, only while you spin.", allowed)]
    assert names[-1] == "lights_off_now" and "spin" in names


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_someone_waving_without_a_you_is_answered_once_they_wave(robot):
    composer, allowed = _composer(robot)
    source = composer.compose("A guard across the hall waves to check on you. Nod.", allowed, "guard")[0]
    assert "wait_for_wave()" in source
    source = composer.compose("Someone waves at a friend behind you. Nod.", allowed, "friend")[0]
    assert "wait_for_wave()" not in source


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_looking_where_someone_points_turns_the_way_the_situation_says(robot):
    composer, allowed = _composer(robot)
    plan = composer.plan("A visitor points at a poster behind you, over your left shoulder. Turn and look at what "
                         "she is pointing at.", allowed)
    assert [(m.name, gs.directions, gs.angles_deg) for _, m, gs in plan] == [("turn", ["left"], [135.0])]
    plan = composer.plan("Someone points at the door to your right. Look where they are pointing.", allowed)
    assert [(m.name, gs.directions, gs.angles_deg) for _, m, gs in plan] == [("turn", ["right"], [90.0])]


def test_terse_and_chatty_orders():
    """"Left 90, then right 180" (a bare number after a side is an angle); "Hey, could you ...": no greeting;
    "just one full turn" qualifies the spin before it; "red light, 4 seconds, then off"; "scoot over" sidesteps;
    "everything except moving your head" rules the head out; a dash ends a prohibition's reach."""
    assert ground("Left 90, then right 180.", MOBILE).angles_deg == [90.0, 180.0]
    assert ground("Go left 2 metres.", MOBILE).angles_deg == []
    assert _names("mobile", "Hey, could you do a spin to the right, just one full turn?") == ["spin"]
    composer, allowed = _composer("mobile")
    plan = composer.plan("Hey, could you do a spin to the right, just one full turn?", allowed)
    assert plan[0][2].angles_deg == [360.0]
    assert _names("mobile", "Green light, 3 seconds, then off.")[-1] == "lights_off_now"
    assert _names("quadruped", "Scoot over half a metre to your right.") == ["sidestep"]
    assert _names("mobile", "Scoot over half a metre to your right.") == ["sidestep"]
    assert ground("Dance with everything except moving your head.", MOBILE).prohibited == ["head"]
    g = ground("No worries \u2014 say hello anyway.", MOBILE)
    assert g.prohibited == [] and g.speech == ["Hello!"]
    assert ground("They left without saying goodbye. Wave to them.", MOBILE).prohibited == []
    assert ground("Tell them it was fun (a happy sound will do if you can't talk).", MOBILE).prohibited == []


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_a_coloured_light_is_steady_unless_it_is_said_to_flash(robot):
    composer, allowed = _composer(robot)
    for text in ("Red light, 4 seconds.", "Show a red light."):
        m = composer.plan(text, allowed)[0][1]
        assert not re.search(r"blink|pulse|flash", m.name), (text, m.name)
    assert composer.plan("Flash red twice.", allowed)[0][1].name == "blink_light"


# --- spots, shares of the way, conditions on someone near, no chasing ----------------------------------------------

@pytest.mark.parametrize("text,spot", [
    ("Roll to a point two metres ahead and half a metre to the left.", [2.0, 0.5]),
    ("Go 40 cm to your right and 1.5 m forward.", [1.5, -0.4]),
    ("Move one metre behind you and one metre to the right.", [-1.0, -1.0]),
    ("Drive forward two metres and turn left 90 degrees.", []),
    ("Go forward 1 m, then back 1 m.", []),
])
def test_a_spot_given_by_two_legs_is_read_as_ahead_and_left(text, spot):
    g = ground(text)
    assert g.spot_m == spot
    if spot:
        assert g.distances_m == []  # the legs are not distances of steps of their own


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_going_to_a_spot_ends_there(robot):
    from genem.bench.predicates import evaluate
    from genem.execution import run_program

    composer, allowed = _composer(robot)
    source, *_ = composer.compose("Roll to a point two metres ahead and half a metre to the left.", allowed, "b")
    assert "go_to_spot(" in source
    result = run_program(source, robot, "empty", name="b", learned=motif_code(robot))
    verdict = evaluate(result, [{"is": "ends_at", "forward": 2.0, "left": 0.5, "tol": 0.15}])
    assert verdict.passed, verdict
    # a single step sideways is still a sidestep, and the way to somewhere is no spot
    names = [m.name for _, m, _ in composer.plan("Step half a metre to the right.", allowed)]
    assert names != ["go_to_spot"]


@pytest.mark.parametrize("text,share", [("Come about halfway over to me.", [0.5]),
                                        ("Walk a third of the way towards the visitor.", [0.33]),
                                        ("Head most of the way to her, then stop.", [0.75]),
                                        ("Turn halfway round.", [])])
def test_a_share_of_the_way_is_read(text, share):
    assert ground(text).part_way == share


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_going_part_of_the_way_stops_short_of_the_person(robot):
    from genem.bench.predicates import evaluate
    from genem.execution import run_program

    composer, allowed = _composer(robot)
    source, *_ = composer.compose("The visitor asks you over. Go a third of the way towards the visitor.", allowed, "b")
    assert "go_part_way(" in source
    result = run_program(source, robot, "come_here", name="b", learned=motif_code(robot))
    # come_here: they stand 3.2 m away; a third of the way leaves about 2.1 m
    verdict = evaluate(result, [{"is": "ends_near_person", "min": 1.8, "max": 2.5}])
    assert verdict.passed, verdict
    assert ground("Turn halfway round.").angles_deg == [180.0]


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_steps_that_wait_for_someone_to_come_near_run_only_if_someone_does(robot):
    from genem.execution import run_program
    from genem.pipeline.critic import critique

    composer, allowed = _composer(robot)
    text = "Keep dark, and only if somebody comes close, flash green three times. Otherwise just stay as you are."
    plan = composer.plan(text, allowed)
    assert [m.name for _, m, _ in plan] == ["blink_light"] and plan[0][2].only_if_near_m == 2.0
    source, *_ = composer.compose(text, allowed, "b")
    assert "wait_for_person(max_distance=near_m" in source and "await_person()" not in source
    nobody = run_program(source, robot, "empty", name="b", learned=motif_code(robot))
    assert not any(c["skill"] == "blink_light" for c in nobody.trace)
    someone = run_program(source, robot, "stop_by", name="b", learned=motif_code(robot))
    assert any(c["skill"] == "blink_light" for c in someone.trace)
    # nobody came: the run did what was asked, and the critic says so only for a program with that condition
    met, plain = critique(nobody, [], ground(text), ["blink_light"], conditional=True), critique(
        nobody, [], ground(text), ["blink_light"])
    assert met.score > plain.score and not met.unmet and plain.unmet
    within = composer.plan("If anyone gets within half a metre of you, beep.", allowed)
    assert within[0][2].only_if_near_m == 0.5


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_dont_chase_them_goes_to_where_they_are_and_no_further(robot):
    composer, allowed = _composer(robot)
    chasing = [m.name for _, m, _ in composer.plan("Go up to the man and say hi.", allowed)]
    assert "go_to_person" not in chasing
    plan = [m.name for _, m, _ in composer.plan("Go up to the man, but do not follow him if he leaves.", allowed)]
    assert "go_to_person" in plan and not {"approach_person", "follow_person"} & set(plan)


@pytest.mark.parametrize("text,meant", [
    ("Beep twice, no, sorry, make that four times, then nod.", "Beep four times, then nod."),
    ("Glow orange. Actually, forget that: purple instead of orange, but still for two seconds.", "Glow purple."),
    ("Spin left, scratch that, make it 3 times.", None),
    ("Turn right 30 degrees, or rather 60 degrees.", "Turn right 60 degrees."),
    ('Say "two, no, three" and nod once.', 'Say "two, no, three" and nod once.'),
    ("Nod once, wait 2 seconds, then nod again.", "Nod once, wait 2 seconds, then nod again."),
])
def test_an_instruction_that_corrects_itself_means_the_correction(text, meant):
    from genem.pipeline.grounding import corrected

    if meant is not None:
        assert corrected(text) == meant
    composer, allowed = _composer("mobile")
    if text.startswith("Beep twice"):
        plan = composer.plan(text, allowed)
        assert plan[0][2].counts == [("beep", 4)]
    if text.startswith("Glow orange"):
        assert ground(text).colours == ["purple"]


@pytest.mark.parametrize("text,counts", [("Give the guard a quick nod.", [("nod", 1)]),
                                         ("Answer with one slow, reassuring bow.", [("bow", 1)]),
                                         ("Give a small nod now and then while she talks.", []),
                                         ("Nod three times.", [("nod", 3)])])
def test_one_gesture_named_with_an_article_is_one(text, counts):
    assert ground(text).counts == counts


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_a_count_beyond_a_motifs_range_repeats_the_step(robot):
    from genem.execution import run_program

    composer, allowed = _composer(robot)
    source, *_ = composer.compose("Chime fifteen times.", allowed, "b")
    result = run_program(source, robot, "empty", name="b", learned=motif_code(robot))
    assert sum(c["skill"] == "play_sound" for c in result.trace) == 15


def test_a_stated_time_per_nod_sets_its_speed():
    from genem.bench.predicates import evaluate
    from genem.execution import run_program

    composer, allowed = _composer("mobile")
    source, *_ = composer.compose("Do three nods, each lasting about two seconds.", allowed, "b")
    result = run_program(source, "mobile", "empty", name="b", learned=motif_code("mobile"))
    verdict = evaluate(result, [{"is": "nods", "count": 3}, {"is": "lasts", "min_s": 4.0, "max_s": 9.0}])
    assert verdict.passed, verdict


def test_an_order_after_so_in_a_sentence_that_describes_is_a_step():
    assert clauses("It is raining, so wave at the bus driver.")[-1] == ("wave at the bus driver", True)
    assert clauses("It is late, so the lights are low.")[-1][1] is False


@pytest.mark.parametrize("text", ["Beep, and stay right where you are.", "Nod, but don't leave your spot.",
                                  "Stay behind the desk and wave."])
def test_ways_of_saying_stay_where_you_are_rule_out_travel(text):
    assert "travel" in ground(text).prohibited


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_afterwards_back_up_is_reversing_and_straight_away_is_no_direction(robot):
    composer, allowed = _composer(robot)
    plan = composer.plan("Look up for two seconds, afterwards back up 30 cm.", allowed)
    assert plan[-1][1].name == "drive_backward" and plan[-1][2].distances_m == [0.3]
    assert ground("Beep straight away.").directions == []
    call = composer.plan("The postman walks off. Call after him.", allowed)
    assert call and not composer._travels(call[-1][1])


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_a_response_to_someone_named_by_their_role_waits_for_them(robot):
    composer, allowed = _composer(robot)
    source, *_ = composer.compose("The nurse walks up and stops in front of you. Nod.", allowed, "b")
    assert "await_person()" in source.split("nod(")[0]


def test_a_setting_or_a_possessive_subject_opens_a_description():
    assert clauses("In the library, a reader walks up to you. Nod.")[0][1] is False
    assert clauses("Dad's taxi is here. Beep twice.") == [("Dad's taxi is here", False), ("Beep twice", True)]
    assert clauses("At the same time, flash blue.")[0] == ("At the same time", True)


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_a_glow_with_a_step_lights_alongside_and_the_one_colour_reaches_unnamed_flashes(robot):
    composer, allowed = _composer(robot)
    plan = composer.plan("Look up for two seconds with a soft blue glow.", allowed)
    assert [m.name for _, m, _ in plan][-1] == "look_up" and plan[0][2].colours == ["blue"]
    flashes = composer.plan("Something in purple: three quick flashes, then go dark.", allowed)
    assert flashes[0][1].name == "blink_light" and flashes[0][2].colours == ["purple"]
    assert flashes[-1][1].name == "lights_off_now"


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_come_closer_but_stop_short_approaches_to_that_distance(robot):
    composer, allowed = _composer(robot)
    plan = composer.plan("Come closer, but stop a metre and a half short of them.", allowed)
    assert plan[0][1].name == "approach_person" and plan[0][2].distances_m == [1.5]


@pytest.mark.parametrize("text,kinds", [
    ("After you turn, play a chime.", ["insert"]),
    ("Could you add a beep at the end?", ["insert"]),
    ("Look at them first and only then wave.", ["order"]),
    ("Do it the other way round.", ["order"]),
    ("Wave three times.", ["repeat"]),
    ("No sounds, please.", ["remove"]),
    ("Make it friendlier.", ["insert", "order", "repeat", "remove"]),
])
def test_the_kind_of_edit_feedback_asks_for_narrows_the_edit_grammar(text, kinds):
    from genem.pipeline.edits import EDIT_KINDS, edit_kinds

    assert edit_kinds(text) == kinds
    assert list(EDIT_KINDS) == ["insert", "order", "repeat", "remove"]


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_a_step_between_or_after_each_repeat_is_interleaved(robot):
    """"with a chirp in between each glance": the chirp goes between the repeats, none after the last; "each time
    you stop" / "after each one": one after every repeat; "one after another" is how they follow, no step."""
    composer, allowed = _composer(robot)
    between = [m.name for _, m, _ in composer.plan("Glance left four times, back to back, with a beep in between each "
                                                  "glance.", allowed)]
    assert between == ["glance", "beep"] * 3 + ["glance"], between
    after = [m.name for _, m, _ in composer.plan("Back up a little, twice over, and chime every time you stop.", allowed)]
    assert after == ["drive_backward", "chime"] * 2, after
    ones = composer.plan("Blink green three times, beeping after each one.", allowed)
    assert [m.name for _, m, _ in ones] == ["blink_light", "beep"] * 3
    assert all(g.counts == [("", 1)] for _, _, g in ones)
    plain = [m.name for _, m, _ in composer.plan("Alternate your light between red and white twice.", allowed)]
    assert "beep" not in plain and len(plain) >= 1


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_a_condition_on_the_scene_branches_the_program(robot):
    """"If no one is near you, glow blue; if someone is, chime instead": one branch or the other runs, by what the
    robot perceives; a prohibition in one branch ("stay where you are") holds there only; "either way" is after."""
    from genem.pipeline.clauses import branch_labels, clauses

    text = "If no one is near you, drive forward 40 cm; if someone is, stay where you are and chime instead. Either way, glow blue."
    assert ground(text, load_robot(robot)).prohibited == []
    assert branch_labels(clauses(text)) == ["!there", "!there", "there", "there", "", ""]
    composer, allowed = _composer(robot)
    plan = composer.plan(text, allowed)
    assert [(m.name, g.when) for _, m, g in plan] == [("drive_forward", "!there"), ("chime", "there"), ("glow", "")]
    source = composer.compose(text, allowed, "b", plan)[0]
    assert "someone_there = sees_person(" in source and "    if not someone_there:" in source and "    else:" in source
    from genem.execution import run_program

    for scenario, moved in (("empty", True), ("talking", False)):
        result = run_program(source, robot, scenario, learned=motif_code(robot))
        called = [c["skill"] for c in result.trace]
        assert result.ok and ("drive_forward" in called) == moved and ("chime" in called) != moved, (scenario, called)
    waved = composer.plan("If anybody waves to you, bow; otherwise stay as you are.", allowed)
    assert [(m.name, g.when) for _, m, g in waved] == [("bow", "waves"), ("hold_still", "!waves")]
    assert "someone_waves = sees_wave(" in composer.compose("If anybody waves to you, bow.", allowed, "b")[0]
    assert all(g.when == "" for _, _, g in composer.plan("If you can, nod twice.", allowed))


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_equal_steps_mirrors_things_of_the_situation_and_after_each_as_its_own_part(robot):
    composer, allowed = _composer(robot)
    split = composer.plan("Drive forward 90 cm in three equal steps, with a beep after each step.", allowed)
    assert [m.name for _, m, _ in split] == ["drive_forward", "beep"] * 3
    assert all(g.distances_m == [0.3] for _, m, g in split if m.name == "drive_forward")
    mirrored = composer.plan("Turn 45 degrees to the left, then do the same again the other way.", allowed)
    assert [(m.name, g.directions) for _, m, g in mirrored] == [("turn", ["left"]), ("turn", ["right"])]
    window = composer.plan("The window is to your left. Back up 20 cm and finish facing the window.", allowed)
    assert (window[-1][1].name, window[-1][2].directions, window[-1][2].angles_deg) == ("turn", ["left"], [90.0])
    after = composer.plan("Shake your head twice and, after each shake, play a chime.", allowed)
    assert [m.name for _, m, _ in after] == ["shake_head", "chime"] * 2
    manner = composer.plan("Drive back 40 cm, still facing the same way.", allowed)
    assert [m.name for _, m, _ in manner] == ["drive_backward"]


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_a_wait_said_after_its_step_adjectives_before_a_comma_and_answering_with_a_means(robot):
    composer, allowed = _composer(robot)
    names = [m.name for _, m, _ in composer.plan("Your guest is on his way out. Two quick bows as he goes.", allowed)]
    assert names == ["wait_until_leaving", "bow", "bow"], names  # (two bows: the motif has no count of its own)
    slow = composer.plan("Give one long, gentle nod, then chime.", allowed)
    assert [m.name for _, m, _ in slow] == ["nod", "chime"]
    assert [c for c, _ in clauses("Give one long, gentle nod, then chime.")][0] == "Give one long, gentle nod"
    answered = composer.plan("Someone waves at you. Return the wave as soon as you notice it with one nod.", allowed)
    assert [(m.name, g.counts) for _, m, g in answered] == [("nod", [("nod", 1)])]
    back = composer.plan("A friend walks up to you. Turn your back on them for three seconds.", allowed)
    assert back[-1][1].name == "turn_away_from_person" and back[-1][2].durations_s == [3.0]


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_quoted_lists_with_a_step_after_each_word_and_a_wait_after_a_prohibition(robot):
    composer, allowed = _composer(robot)
    if robot == "mobile":  # (a robot without a voice has no words to read out)
        plan = composer.plan('Read out "north", "south", "east", with a chime after each word.', allowed)
        names = [m.name for _, m, _ in plan]
        assert names[1::2] == ["chime"] * 3 and len(names) == 6, names
        assert [g.speech for _, m, g in plan[::2]] == [["north"], ["south"], ["east"]]
    waited = [m.name for _, m, _ in composer.plan('A man is dictating. Don\'t talk over him; once he has finished, confirm '
                                                  'with the word "Done".', allowed)]
    assert waited[0] == "let_them_finish" and len(waited) == 2, waited
    head = composer.pick("move your head", allowed)
    assert composer._moves_gaze(head) and not composer._uses_group(head, "base"), head.name


def test_a_side_for_a_signed_head_angle_and_the_head_comes_back_to_the_front():
    composer, allowed = _composer("mobile")
    text = "Keep your head turned to the right as you roll back half a metre, then face the front again."
    plan = composer.plan(text, allowed)
    assert [m.name for _, m, _ in plan][1:] == ["drive_backward", "look_forward"]
    assert not composer._uses_group(plan[0][1], "base") and plan[0][2].directions == ["right"]
    from genem.pipeline.grounding import Grounding

    pan = [("head to the right", composer._motif("pan_head"), Grounding(directions=["right"]))]
    assert composer.compose("head to the right", allowed, "b", pan)[1]["pan_head_angle"] < -0.5
    tilt = [("head down", composer._motif("tilt_head"), Grounding(directions=["down"]))]
    assert composer.compose("head down", allowed, "b", tilt)[1]["tilt_head_angle"] > 0.2  # (+ is down)


def test_a_designers_shorthand_is_written_out():
    from genem.pipeline.grounding import corrected

    assert corrected("R turn 45, wait 2s, L turn 45") == "right turn 45 degrees, wait 2s, left turn 45 degrees"
    assert corrected("beep -> nod -> blink green @ 30% brightness") == \
        "beep, then nod, then blink green at 30% brightness"
    assert corrected("Glance twice (L, R), then stop.") == "Glance twice, then stop."
    assert corrected("say 'turn L -> exit' -> nod") == "say 'turn L -> exit', then nod"  # quoted words as written
    assert ground("a 250 ms flash", MOBILE).durations_s == [0.25]
    assert ground("nod", MOBILE).counts == [("nod", 1)] and ground("nod twice", MOBILE).counts == [("nod", 2)]
    assert ground("Spin round as fast as you can.", MOBILE).pace == "top"
    assert "base" in ground("Three nods, base still.", MOBILE).prohibited


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_timings_poses_paces_mirrors_and_alternating_sides(robot):
    composer, allowed = _composer(robot)
    flashes = composer.plan("4 green flashes, 300 ms on, 700 ms off.", allowed)
    assert len(flashes) == 1 and flashes[0][2].durations_s == [0.3] and flashes[0][2].gaps_s == [0.7]
    defaults = composer.compose("4 green flashes, 300 ms on, 700 ms off.", allowed, "b", flashes)[1]
    assert defaults["blink_light_on_s"] == 0.3 and defaults["blink_light_off_s"] == 0.7 and defaults["blink_light_times"] == 4
    held = composer.plan("Look left, then right; hold each pose for 3 s.", allowed)
    assert [g.durations_s for _, _, g in held] == [[3.0], [3.0]]
    paced = composer.plan("Drive half a metre slowly, then speed up for another metre.", allowed)
    assert [(m.name, g.pace, g.distances_m) for _, m, g in paced] == [
        ("drive_forward", "slow", [0.5]), ("drive_forward", "fast", [1.0])]
    top = composer.plan("Turn left 90 degrees, as fast as you can.", allowed)
    assert len(top) == 1 and top[0][2].pace == "top"
    speed = composer.compose("Turn left 90 degrees, as fast as you can.", allowed, "b", top)[1]["turn_speed"]
    assert speed == next(p.max for p in composer._motif("turn").params if p.name == "speed")
    mirrored = composer.plan("Turn 20 degrees right, drive forward 30 cm. Then mirror it.", allowed)
    assert [g.directions[0] for _, m, g in mirrored if m.name == "turn"] == ["right", "left"]
    assert [m.name for _, m, _ in mirrored] == ["turn", "drive_forward"] * 2
    sides = composer.plan("Alternate right and left glances three times.", allowed)
    assert [(m.name, g.directions) for _, m, g in sides] == [("glance", ["right"]), ("glance", ["left"]),
                                                             ("glance", ["right"])]
    far = composer.plan("Roll forward - no more than 60 cm - then chime.", allowed)
    assert [(m.name, g.distances_m) for _, m, g in far] == [("drive_forward", [0.6]), ("chime", [])]


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_an_answer_given_after_its_verb_is_a_gesture(robot):
    composer, allowed = _composer(robot)
    no = composer.plan("A trainer explains the new rota. When she asks if it all makes sense, reply using only your "
                       "body: it doesn't, not yet.", allowed)
    assert [m.name for _, m, _ in no][-1] == "shake_head", [m.name for _, m, _ in no]
    yes = composer.plan("A guest explains the way to the car park. When he asks whether you got it, answer with your "
                        "body only: you did.", allowed)
    assert [m.name for _, m, _ in yes][-1] == "nod", [m.name for _, m, _ in yes]


def test_the_quadrupeds_nod_takes_the_time_said_for_each_nod_and_for_a_single_one():
    composer, allowed = _composer("quadruped")
    for text, period in (("Three slow nods, each lasting about 2.5 seconds.", 2.5),
                         ("One deep nod that lasts a good two seconds.", 2.0)):
        plan = composer.plan(text, allowed)
        assert plan[0][1].name == "nod"
        assert composer.compose(text, allowed, "b", plan)[1]["nod_period_s"] == period, text
    from genem.execution import run_program

    source = composer.compose("One deep nod that lasts a good two seconds.", allowed, "b")[0]
    result = run_program(source, "quadruped", "empty", learned=motif_code("quadruped"))
    nod = next(c for c in result.trace if c["skill"] == "nod")
    assert 1.8 <= nod["t_end"] - nod["t_start"] <= 2.4


def test_an_aside_for_a_body_without_a_voice_is_the_telling_or_what_stands_in_for_it():
    from genem.pipeline.grounding import for_voice

    text = "A guest rings the bell. Tell them you're on your way (if you can't talk, two chimes and a green glow will do)."
    assert "chime" not in for_voice(text, True) and "on your way" in for_voice(text, True)
    silent = for_voice(text, False)
    assert "Tell them" not in silent and "two chimes and a green glow" in silent and "will do" not in silent
    own = for_voice("Nod. Say that dinner is served. If you cannot speak, flash white twice instead.", False)
    assert own.startswith("Nod.") and "dinner" not in own and "flash white twice" in own
    for robot in ("mobile", "quadruped"):
        composer, allowed = _composer(robot)
        names = [m.name for _, m, _ in composer.plan(text, allowed)]
        assert ("say" in names) == (robot == "mobile"), names
        assert ("chime" in names) == (robot == "quadruped"), names
    assert ground(text, load_robot("mobile")).prohibited == []  # the aside rules nothing out
    assert ground(text, load_robot("mobile")).colours == []  # nor is its green the mobile robot's


def test_words_told_state_no_values_and_right_away_is_no_side():
    g = ground("Let him know straight away that the lift will be here in two minutes, then turn left.")
    assert g.speech == ["The lift will be here in two minutes."]
    assert g.durations_s == [] and g.directions == ["left"]
    assert ground("Beep right away, then spin.").directions == []
    assert ground("It's all right, turn right.").directions == ["right"]


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_a_bare_wait_among_steps_is_stillness(robot):
    composer, allowed = _composer(robot)
    plan = composer.plan("Spin left 45 degrees; pause 3 secs; spin right 45 degrees.", allowed)
    assert [m.name for _, m, _ in plan] == ["turn", "hold_still", "turn"] or \
        [m.name for _, m, _ in plan][1] == "hold_still", [m.name for _, m, _ in plan]
    assert composer.plan("Wait patiently for 4 seconds.", allowed)[0][1].name == "wait_patiently"


def test_calling_after_someone_about_what_they_left_says_what_it_is():
    composer, allowed = _composer("mobile")
    plan = composer.plan("A visitor is heading for the exit and has forgotten their scarf on the chair. Shout after "
                         "them at once.", allowed)
    assert [(m.name, g.speech) for _, m, g in plan if m.name == "say"] == [("say", ["Excuse me, you forgot your scarf!"])]


def test_us_units_shares_of_a_turn_and_of_brightness_and_several():
    g = ground("Scoot back two feet, then forward 18 inches, then an eighth of a turn left.")
    assert g.distances_m == [0.6096, 0.4572] and g.angles_deg == [45.0]
    assert ground("Roll ahead a yard.").distances_m == [0.9144]
    assert ground("Raise a foot and wave it.").distances_m == []  # a paw, not a length
    assert ground("Glow white at a fifth of full brightness.").brightness == [0.2]
    assert ground("Beep several times.").counts == [("beep", 4)]
    assert ground("Keep the pose for at least 4 seconds.").durations_s == [5.0]  # past the least


def test_a_part_said_to_be_out_of_order_is_not_used():
    assert set(ground("A guest says hello. Your speaker is broken.").prohibited) == {"speech", "sound"}
    assert ground("Someone waves. The lights are not working today.").prohibited == ["light"]
    assert ground("The light is off; switch it on in blue.").prohibited == []  # dark is not broken


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_a_step_measured_against_an_earlier_one(robot):
    composer, allowed = _composer(robot)
    far = composer.plan("Drive forward 40 cm, pause, then keep going for three times that distance.", allowed)
    assert [g.distances_m for _, m, g in far if g.distances_m] == [[0.4], [1.2]]
    long = composer.plan("Glow purple for 6 seconds, go dark for 2 seconds, then glow purple again, half as long this time.",
                         allowed)
    assert [(m.name, g.durations_s) for _, m, g in long] == [
        ("glow", [6.0]), ("lights_off_now", []), ("hold_still", [2.0]), ("glow", [3.0])]
    brighter = composer.plan("Show cyan at a quarter brightness for 3 seconds, then make it brighter for another three.",
                             allowed)
    assert [g.brightness[0] for _, _, g in brighter][1] > 1.5 * brighter[0][2].brightness[0]
    assert brighter[1][2].durations_s == [3.0]


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_alternating_colours_make_up_the_total_said(robot):
    composer, allowed = _composer(robot)
    plan = composer.plan("Seven blinks altogether, alternating green and yellow.", allowed)
    assert [g.colours for _, _, g in plan] == [["green"], ["yellow"]] * 3 + [["green"]]


def test_a_numbered_list_is_steps_and_a_polite_aside_of_manner_is_the_manner():
    from genem.pipeline.grounding import corrected

    text = "1) Nod twice.\n2) Turn left (gently, please)\n3) Beep"
    assert corrected(text) == "Nod twice. Turn left gently. Beep."
    composer, allowed = _composer("mobile")
    assert [m.name for _, m, _ in composer.plan(text, allowed)] == ["nod", "turn", "beep"]


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_social_pieces_of_this_round(robot):
    composer, allowed = _composer(robot)
    # someone leaving now is answered as they set off
    source = composer.compose("The courier who dropped off a parcel is now walking away. Wave goodbye.", allowed, "b")[0]
    assert "wait_until_leaving()" in source
    # someone who calls the robot over waits where they are: no waiting for them to come near
    source = composer.compose("A man across the hall calls you over. Nod to him first.", allowed, "b")[0]
    assert "await_person()" not in source and "wait_for_person" not in source
    # a state told without a voice is shown
    voiceless = {a for a in allowed if not any(p.name == "text" for p in composer._motif(a).params)} - {"say"}
    assert composer.plan("Tell them you are confused.", voiceless)[0][1].name in ("confused", "act_confused")
    # declining, sympathy
    assert composer.plan("Turn the offer down.", allowed)[0][1].name == "shake_head"
    assert composer.plan("Offer them some sympathy.", allowed)[0][1].name == "comfort"
    # a pose held for each of several poses
    plan = composer.plan("Look up, then look down (one second in each pose).", allowed)
    assert all(g.durations_s == [1.0] for _, m, g in plan if m.name != "hold_still")


def test_with_the_words_after_the_words_and_a_gesture_that_takes_a_time_in_all():
    composer, allowed = _composer("mobile")
    both = composer.compose("Say 'Right away!' and shake your head at the same time as you say it.", allowed, "b")[0]
    assert "say(text=say_text, wait=False)" in both and "shake_head(" in both
    after = composer.plan("Say 'All done', and only once you have finished saying it, nod.", allowed)
    assert [m.name for _, m, _ in after] in (["say", "nod"], ["say_words", "nod"])
    from genem.execution import run_program

    source = composer.compose("Give one deep bow that lasts about four seconds.", allowed, "b")[0]
    bow = next(c for c in run_program(source, "mobile", "empty", learned=motif_code("mobile")).trace
               if c["skill"] == "bow")
    assert 3.6 <= bow["t_end"] - bow["t_start"] <= 4.4


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_a_level_head_is_a_rule_and_beeps_that_ask_say_no_words(robot):
    composer, allowed = _composer(robot)
    plan = composer.plan("Drive back 50 cm and turn left, head stays perfectly still throughout.", allowed)
    assert [m.name for _, m, _ in plan] == ["drive_backward", "turn"]
    assert ground("Keep your head level and spin.").prohibited == ["head"]
    beeps = composer.plan("Give three beeps to ask them to step aside.", allowed)
    assert [(m.name, g.speech) for _, m, g in beeps] == [("beep", [])]
    assert composer.plan("Show some impatience.", allowed)[0][1].name == "impatient"


def test_words_in_single_quotes_keep_their_apostrophes_and_acts_name_their_words():
    assert ground("Say 'We're closed, it's late' and nod.").speech == ["We're closed, it's late"]
    assert ground("Count to four for the class.").speech == ["One, two, three, four!"]
    assert ground("Give her a compliment on her red scarf as she leaves.").speech == ["I love your red scarf!"]
    assert ground("Say hello with nothing but a nod.").speech == []
    assert ground("Ask them to move with a single chime.").speech == []
    assert ground("Nod, then beep, then nod one last time.").counts[-1] == ("nod", 1)


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_steps_taking_turns_set_off_halfway_and_after_each(robot):
    composer, allowed = _composer(robot)
    turns = composer.plan("Alternate a chime and a nod, two of each, starting with the nod.", allowed)
    assert [m.name for _, m, _ in turns] == ["nod", "chime", "nod", "chime"]
    off = composer.plan("Roll back 80 cm: chime as you set off and beep when you stop.", allowed)
    assert [m.name for _, m, _ in off][1:] == ["drive_backward", "beep"] and off[0][2].sounds == ["chime"]
    half = composer.plan("Turn right until you're facing the other way, chiming when you're halfway round.", allowed)
    assert [(m.name, g.angles_deg) for _, m, g in half] == [("turn", [90.0]), ("chime", []), ("turn", [90.0])]
    each = composer.plan("Spin three times to the right, chiming once at the end of each spin.", allowed)
    assert [m.name for _, m, _ in each] == ["spin", "chime"] * 3
    out = composer.plan("Glow red while you nod three times, and let the light go out with the last nod.", allowed)
    assert [m.name for _, m, _ in out][-1] == "lights_off_now"
    assert composer.plan("Play three beeps.", allowed)[0][1].name == "beep"


def test_a_pause_while_they_move_is_no_rule_and_waiting_till_they_are_round_the_corner_watches_them_go():
    assert ground("Keep still while they step aside, then drive past them.").prohibited == []
    composer, allowed = _composer("mobile")
    plan = composer.plan("The courier heads off down the street. Wait until he's turned the corner, then beep.", allowed)
    assert plan[0][1].name == "watch_person" and plan[0][2].durations_s == [10.0]
    paw, allowed_q = _composer("quadruped")
    legs = paw.plan("Raise your right front paw, hold it up for 3 seconds, then put it down.", allowed_q)
    assert [(m.name, g.durations_s, g.directions) for _, m, g in legs] == [
        ("raise_front_leg", [], ["right"]), ("hold_still", [3.0], []), ("lower_front_leg", [], ["right"])]


def test_speeds_spelling_listeners_and_parts_kept_still():
    g = ground("Drive back two metres at no more than 15 cm per second.")
    assert g.speeds_mps == [0.15] and g.distances_m == [2.0] and g.durations_s == []
    assert ground("Spell 'hi' for them.").speech == ["H", "I"]
    assert ground("Let me know that the door is open.").speech == ["The door is open."]
    assert set(ground("Keep your head and your base completely still.").prohibited) == {"head", "base"}
    assert ground("Make two turns of 45 degrees to the right.").angles_deg == [45.0]


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_elided_units_changes_lists_of_colours_and_going_on_by(robot):
    composer, allowed = _composer(robot)
    plan = composer.plan("Glow green for three seconds, then red for five, with one chime right when the colour changes.",
                         allowed)
    assert [(m.name, g.durations_s) for _, m, g in plan][1:] == [("chime", []), (plan[2][1].name, [5.0])]
    assert plan[1][2].sounds == ["chime"]
    hues = composer.plan("Show three colours in turn (green, yellow and white).", allowed)
    assert [g.colours for _, _, g in hues] == [["green"], ["yellow"], ["white"]]
    slow = composer.compose("Drive forward 80 cm, no faster than 10 centimetres a second.", allowed, "b")[1]
    assert slow["drive_forward_speed"] == 0.1
    past = composer.plan("Someone is in your way in the hall. Greet them, and only after that ask them to move; then go "
                         "on by.", allowed)
    assert [m.name for _, m, _ in past][-1] == "get_past"
    assert "only" not in [c.lower() for c, _, _ in past]


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_a_light_shown_while_someone_does_something_stays_on_until_they_are_done(robot):
    composer, allowed = _composer(robot)
    crossing = composer.plan("A cyclist rides across in front of you. Show an orange light while they're passing.", allowed)
    assert [m.name for _, m, _ in crossing][-1] == "let_them_pass" and crossing[0][2].colours == ["orange"]
    source = composer.compose("A cyclist rides across in front of you. Show an orange light while they're passing.",
                              allowed, "b")[0]
    assert "await_person()" not in source  # lit at once, not once they are nearest
    talking = composer.plan("A guest is telling you a story. Keep a blue light on the whole time they're talking.", allowed)
    assert [m.name for _, m, _ in talking][-1] == "let_them_finish"


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_a_turn_with_a_time_turns_that_long(robot):
    composer, allowed = _composer(robot)
    source, defaults, *_ = composer.compose("Spin to your left for two seconds.", allowed, "b")
    speed = next(v for k, v in defaults.items() if k.endswith("_speed"))
    amount = next(v for k, v in defaults.items() if k.endswith(("_degrees", "_turns")))
    turned = amount if any(k.endswith("_degrees") for k in defaults) else amount * 360
    assert abs(turned - math.degrees(speed * 2.0)) < 2 or amount in (1, 1.0)  # (whole turns round to one)
    plan = composer.plan("Make a quarter turn to the right, so that it takes about five seconds.", allowed)
    assert len(plan) == 1 and plan[0][2].durations_s == [5.0]
    slow = composer.compose("Make a quarter turn to the right, so that it takes about five seconds.", allowed, "b")[1]
    assert abs(slow["turn_speed"] - math.radians(90) / 5) < 0.01
    assert "hold_still" not in [m.name for _, m, _ in composer.plan("Turn right for four seconds.", allowed)]


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_repeats_moments_and_ways_back(robot):
    composer, allowed = _composer(robot)
    names = [m.name for _, m, _ in composer.plan("Twice over, blink green and chime at the same time.", allowed)]
    assert len(names) == 4 and names[0] != names[1] and names[:2] == names[2:]
    glances = composer.plan("Look to your right and back again, twice.", allowed)
    assert len(glances) == 2 and all(g.directions == ["right"] for _, _, g in glances)
    stop = composer.plan("Roll forward half a metre, then stop and beep.", allowed)
    assert [m.name for _, m, _ in stop][1] == "hold_still" and stop[1][2].durations_s == [0.5]


def test_words_to_finish_with_are_said_and_a_colour_does_not_make_them_a_farewell():
    composer, allowed = _composer("mobile")
    plan = composer.plan("Nod once and finish with 'All done!'", allowed)
    assert plan[-1][2].speech == ["All done!"]
    lit = composer.plan("Say 'Ready' with your light blue.", allowed)
    assert "say_goodbye" not in [m.name for _, m, _ in lit]
    assert ground("Shine gently for the baby.", MOBILE).brightness == [0.4]


def test_stretching_up_is_a_rise_and_back_to_normal_is_what_it_does_itself():
    composer, allowed = _composer("quadruped")
    plan = composer.plan("Stretch up high for two seconds, then go back to your normal height.", allowed)
    assert [m.name for _, m, _ in plan] == ["stand_tall"]


@pytest.mark.parametrize("text, said", [
    ("Warn them that the floor is slippery.", "The floor is slippery."),
    ("Ask whether she'd like a glass of water.", "Would you like a glass of water?"),
    ("Check that he is the plumber.", "Are you the plumber?"),
    ("Find out if they're feeling better.", "Are you feeling better?"),
    ("Make sure that they have their keys.", "Do you have your keys?"),
    ("Suggest they sit in the shade.", "Maybe you could sit in the shade."),
    ("Suggest a cup of tea.", "How about a cup of tea?"),
    ("Ask him for his badge.", "Could I have your badge, please?"),
    ("Wish her luck.", "Good luck!"),
    ("Wish them a pleasant evening.", "Have a pleasant evening!"),
    ("Agree to it and stay where you are.", "Yes, of course!"),
    ("Remind her not to forget her scarf.", "Please remember not to forget your scarf."),
    ("Introduce yourself to the new visitor.", "Hello, I'm a robot. Nice to meet you!"),
])
def test_speech_acts_reported_without_quotes_become_the_words_said(text, said):
    assert ground(text, MOBILE).speech == [said]


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_a_state_shown_a_means_after_a_colon_and_a_light_kept_on(robot):
    composer, allowed = _composer(robot)
    shown = composer.plan("A child shows you a magic trick. Show them you're amazed.", allowed)
    assert [m.name for _, m, _ in shown] == ["celebrate"]
    means = composer.plan("A neighbour waves from the garden. Answer the polite way: with a nod, not a wave.", allowed)
    assert [m.name for _, m, _ in means] == ["nod"]
    lit = composer.plan("Keep a light on while you drive forward one metre.", allowed)
    assert lit[0][2].colours == ["white"] and "lights_off_now" not in [m.name for _, m, _ in lit]
    assert ground("When she asks whether you are ready, nod.", MOBILE).speech == []


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_sounds_counts_holds_and_distances_said_in_short(robot):
    composer, allowed = _composer(robot)
    assert ground("Sound the alert twice.", MOBILE).sounds == ["alert"]
    assert ground("Count aloud from one to four.", MOBILE).speech == ["One, two, three, four!"]
    levels = composer.plan("Glow green dimly, then brighter, about two seconds at each level.", allowed)
    assert [g.durations_s for _, _, g in levels] == [[2.0], [2.0]]
    back = composer.plan("Sidestep 30 centimetres to the right, chime, then sidestep back to where you started.",
                         allowed)
    assert [(m.name, g.directions, g.distances_m) for _, m, g in back][::2] == [
        ("sidestep", ["right"], [0.3]), ("sidestep", ["left"], [0.3])]
    legs = composer.plan("Roll forward 40 centimetres, then another 20 with your light blue.", allowed)
    assert [g.distances_m for _, m, g in legs if "drive" in m.name] == [[0.4], [0.2]]


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_steps_listed_to_start_together_and_lights_kept_on_for_someone(robot):
    from genem.execution import run_program

    composer, allowed = _composer(robot)
    source = composer.compose("Do these together: play the happy sound, glow blue and drive forward 40 centimetres.",
                              allowed, "b")[0]
    calls = run_program(source, robot, "empty", name="b", learned=motif_code(robot)).trace
    starts = [c["t_start"] for c in calls if c["skill"] in ("play_sound", "set_light", "set_leds", "move_forward", "walk")]
    assert len(starts) >= 3 and max(starts) - min(starts) < 0.2
    gone = composer.plan("Your guest walks away down the drive. Keep a light shining until they've gone round the corner, "
                         "then turn it off.", allowed)
    assert [m.name for _, m, _ in gone][1] == "watch_person" and "off" in [m.name for _, m, _ in gone][2]
    assert ground("Keep the green light on while they talk; when they stop, switch the light off.",
                  MOBILE).prohibited == []


def test_silence_while_they_finish_is_no_rule_for_what_comes_after():
    later = ground("A visitor is telling you about their trip. Let them finish in silence, then thank them.", MOBILE)
    assert "speech" not in later.prohibited and later.speech == ["Thank you!"]
    assert "speech" in ground("Let them finish without a word.", MOBILE).prohibited


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_showing_that_you_understand_is_a_nod(robot):
    composer, allowed = _composer(robot)
    assert [m.name for _, m, _ in composer.plan("Show her that you understand.", allowed)] == ["nod"]


def _passes(robot: str, text: str, scenario: str, specs: list[dict]) -> None:
    """Compose ``text`` on ``robot`` with every motif allowed, run it in ``scenario`` and check ``specs``."""
    from genem.bench.predicates import evaluate
    from genem.execution import run_program
    composer, allowed = _composer(robot)
    source, *_ = composer.compose(text, allowed, "b")
    result = run_program(source, robot, scenario, name="b", learned=motif_code(robot))
    verdict = evaluate(result, specs)
    assert verdict.passed, f"{verdict}\n{source}"


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_a_flash_said_once_and_one_for_each_member_of_a_known_set(robot):
    assert ground("then flash your light green", MOBILE).counts == [("blink", 1)]
    assert ground("Flash green twice", MOBILE).counts == [("blink", 2)]
    assert ground("Chime once for every day of the week.", MOBILE).counts == [("chime", 7)]
    assert ground("Nod once for each season.", MOBILE).counts == [("nod", 4)]
    _passes(robot, "Flash green, then chime.", "empty",
            [{"is": "light_flashes", "color": "green", "count": 1}, {"is": "sound", "count": 1}])
    _passes(robot, "Beep once for each day of the week.", "empty", [{"is": "sound", "kinds": ["beep"], "count": 7}])


def test_a_flash_for_every_number_counted_out_loud():
    _passes("mobile", "Count out loud to three with a red flash for every number.", "empty",
            [{"is": "says_in_order", "phrases": ["one", "two", "three"]},
             {"is": "light_flashes", "color": "red", "count": 3}, {"is": "light_only", "colors": ["red"]}])


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_a_light_as_long_as_a_sound_and_a_light_fading_out(robot):
    _passes(robot, "Play the happy sound and keep your light blue for as long as it lasts.", "empty",
            [{"is": "end_gap", "first": "sound:happy", "then": "light:blue", "min_s": -0.3, "max_s": 0.3}])
    assert ground("dim your light slowly until it goes out", MOBILE).brightness == []  # a fade, not a dim level
    assert ground("dim your lights", MOBILE).brightness == [0.3]
    _passes(robot, "Slowly fade your purple light out.", "empty",
            [{"is": "brightness_change", "color": "purple", "direction": "down", "ratio": 3.0, "first_min": 0.8,
              "window_s": 0.3}])
    if robot == "mobile":
        _passes(robot, "Say 'Good night, everyone' as your white light slowly dims until it goes out.", "empty",
                [{"is": "says", "text": "good night", "count": 1},
                 {"is": "brightness_change", "color": "white", "direction": "down", "ratio": 3.0, "first_min": 0.8,
                  "window_s": 0.3},
                 {"is": "overlaps", "first": "say", "then": "light:white", "min_s": 1.0}])


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_a_look_away_is_held_while_they_pass_or_talk_and_a_light_is_the_means(robot):
    assert _names(robot, "A visitor crosses the hall in front of you. Look away while they go by.") == ["keep_eyes_off"]
    hold = _names(robot, "Someone next to you is on the phone. Look away to your right until they've finished.")
    assert hold[:2] == ["keep_looking_aside", "let_them_finish"] and len(hold) == 3  # a side said: held there
    _passes(robot, "A visitor crosses the hall in front of you. Look away while they go by.", "walk_by",
            [{"is": "gaze_off_person", "when": "near", "max_fraction": 0.35}])
    _passes(robot, "Someone next to you is on the phone. Keep your eyes off them: look away to your right until "
                   "they've finished.", "talking",
            [{"is": "gaze_off_person", "when": "telling", "max_fraction": 0.2}])
    _passes(robot, "A deaf visitor is telling you a story. Show him you're listening with your light while he talks.",
            "talking", [{"is": "light_on_while", "when": "telling", "min_fraction": 0.5}, {"is": "no_sound"}])


def test_speech_acts_of_this_round_and_words_made_fuller_by_the_scene():
    def said(text):
        return ground(text, MOBILE).speech
    assert said("Congratulate them on the new job.") == ["Congratulations!"]
    assert said("Call her back.") == ["Please come back!"] and "backward" not in ground("Call her back.", MOBILE).directions
    assert said("Ask him what's the matter.") == ["What's the matter?"]
    assert said("Wave and say goodbye to them in Italian.") == ["Arrivederci!"]
    assert said("Thank her in German.") == ["Danke!"]
    assert said("Tell him you'll come, but not until the meeting ends.") == ["I'll come, but not until the meeting ends."]
    assert said("Professor Ode is reading. Ask him by name to let you past.") == [
        "Professor Ode, could you please let me past?"]
    assert said("A man waves, thinking you're a waiter. Tell him you're not one.") == ["I'm not a waiter."]
    assert "travel" in ground("Wave to her from where you are.", MOBILE).prohibited
    # the clause alone lacks the scene: the step says the words the whole instruction gives
    composer, allowed = _composer("mobile")
    steps = composer.plan("A man waves, thinking you're a waiter. Tell him you're not one.", allowed)
    assert [gs.speech for _, m, gs in steps if gs.speech] == [["I'm not a waiter."]]


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_colours_ruled_out_lights_kept_until_switched_off_and_a_laugh(robot):
    g = ground("Blink four times in any colour but green or blue.", MOBILE)
    assert g.colours == [] and g.not_colours == ["green", "blue"]
    _passes(robot, "Blink three times in any colour except yellow.", "empty",
            [{"is": "never", "marker": "light:yellow"}, {"is": "light_flashes", "count": 3}])
    _passes(robot, "Glow pink, wait three seconds, then beep and switch the light off.", "empty",
            [{"is": "light_duration", "color": "pink", "seconds": 3.3, "tol": 0.6}, {"is": "sound", "count": 1}])
    assert _names(robot, "The joke was funny. Laugh.") == ["laugh"]
    _passes(robot, "Laugh.", "empty", [{"is": "sound", "kinds": ["happy"], "count": 1}])


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_signals_along_a_move_sounds_under_a_step_looks_held_and_colours_in_turn(robot):
    _passes(robot, "Turn a full circle to your right, beeping three times while you turn.", "empty",
            [{"is": "sound", "kinds": ["beep"], "count": 3},
             {"is": "signals_within_span", "marker": "turn", "kinds": ["sound"], "min": 3, "slack_s": 0.3}])
    _passes(robot, "Nod twice while the chime plays.", "empty",
            [{"is": "overlaps", "first": "nod", "then": "sound:chime", "min_s": 0.3}])
    _passes(robot, "Look up and play the happy sound.", "empty",
            [{"is": "gaze_while", "marker": "sound:happy", "side": "up", "min_deg": 12, "min_fraction": 0.6}])
    _passes(robot, "Chime three times, with your light blue on the first chime, pink on the second and "
                   "white on the third.", "empty",
            [{"is": "x_colours_during", "marker": "sound:chime", "colors": ["blue", "pink", "white"]}])
    _passes(robot, "A nurse is telling you some sad news. Keep your head down while she speaks, then lift it again.",
            "talking", [{"is": "pose_while", "pose": "lowered", "when": "telling", "min_fraction": 0.85}])
    if robot == "mobile":
        _passes(robot, "Drive forward 1.5 metres, saying 'Excuse me' twice on the way.", "empty",
                [{"is": "t_phrase_count", "text": "excuse me", "count": 2},
                 {"is": "signals_within_span", "marker": "move", "kinds": ["say"], "min": 2, "slack_s": 0.3}])


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_a_signal_each_time_a_look_reaches_a_side_is_made_there(robot):
    _passes(robot, "Look to your left and then to your right, chiming once each time you reach a side.", "empty",
            [{"is": "x_sides_at", "marker": "sound", "sides": ["left", "right"], "min_deg": 15},
             {"is": "sound", "kinds": ["chime"], "count": 2}, {"is": "turns", "angle_deg": 0, "tol_deg": 10}])
