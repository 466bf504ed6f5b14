"""Looks held while something else happens (genem/pipeline/held_looks.py): the plan holds the look, does the step,
then undoes the look; the composed program keeps the gaze there the whole time the step runs."""

from __future__ import annotations

import pytest

from genem.bench.predicates import evaluate
from genem.execution import run_program
from genem.pipeline.compose import Composer
from genem.pipeline.edits import learned_uses
from genem.pipeline.grounding import Grounding
from genem.pipeline.held_looks import gaze_ways, holds_of
from genem.robots import load_robot
from genem.robots.motifs import motif_code, motif_skills


def _composer(robot: str) -> tuple[Composer, set[str]]:
    desc = load_robot(robot)
    composer = Composer(desc, motif_skills(robot), learned_uses(motif_code(robot), desc))
    return composer, {m.name for m in composer.all_motifs}


def _names(robot: str, text: str) -> list[str]:
    composer, allowed = _composer(robot)
    return [m.name for _, m, _ in composer.plan(text, allowed)]


def _run(robot: str, text: str, specs: list[dict]) -> None:
    composer, allowed = _composer(robot)
    source, *_ = composer.compose(text, allowed, "b")
    result = run_program(source, robot, "empty", name="b", learned=motif_code(robot))
    verdict = evaluate(result, specs)
    assert verdict.passed, f"{verdict}\n{source}"


def test_hold_motifs_name_their_undo():
    for robot, undo in (("mobile", "look_forward"), ("quadruped", "stop_looking_aside")):
        holds = holds_of(motif_skills(robot))
        assert holds["keep_looking_aside"] == undo
        assert {"keep_looking_down", "keep_looking_up"} <= set(holds)


def test_where_a_look_goes():
    assert gaze_ways("stare at your feet", Grounding()) == ["down"]
    assert gaze_ways("gaze at the sky", Grounding()) == ["up"]
    assert gaze_ways("look up and right", Grounding(directions=["up", "right"])) == ["up", "right"]
    assert gaze_ways("look at them", Grounding()) == []


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_a_look_said_with_while_is_held_around_the_step(robot):
    hold, undo = "keep_looking_aside", holds_of(motif_skills(robot))["keep_looking_aside"]
    assert _names(robot, "Beep three times while looking to your right.") == [hold, "beep", undo]
    assert _names(robot, "While gazing left, blink red twice.") == [hold, "blink_light", undo]
    # the instruction's own "then face the front again" is what the undo already does
    assert _names(robot, "Shake your head while looking right, then look straight ahead again.")[-1] == undo
    assert _names(robot, "Shake your head while looking right, then look straight ahead again.").count(undo) == 1


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_the_look_before_is_held_for_a_step_said_while_looking_there(robot):
    names = _names(robot, "Turn your gaze to the left, and chime once while you're looking that way.")
    assert names[0] == "keep_looking_aside" and "chime" in names and names.index("chime") < len(names) - 1


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_keep_your_eyes_somewhere_while_you_do_something(robot):
    names = _names(robot, "Keep your eyes on the ground while you play the sad sound.")
    assert names[0] == "keep_looking_down" and names[1] == "play_sad"


def test_a_quadruped_that_walks_while_looking_aside_twists_rather_than_turns():
    names = _names("quadruped", "Walk forward half a metre with your head turned to the right.")
    assert names[0] == "keep_twisted_aside" and "drive_forward" in names


def test_the_hold_motifs_are_never_picked_by_their_words_alone():
    for robot in ("mobile", "quadruped"):
        assert "keep_looking_aside" not in _names(robot, "Keep looking to the left for three seconds.")
        assert "stop_looking_aside" not in _names(robot, "Stop looking to the side.")


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_the_gaze_stays_there_for_the_whole_step(robot):
    _run(robot, "Play the happy sound while looking to your left.",
         [{"is": "gaze_while", "marker": "sound:happy", "side": "left", "min_deg": 15}])
    _run(robot, "Keep your eyes on the floor while you blink yellow three times.",
         [{"is": "gaze_while", "marker": "light:yellow", "side": "down", "min_deg": 5}])


def test_looking_two_ways_at_once_is_held_as_one_look():
    _run("mobile", "Look up and to your right at the same time for three seconds, then look ahead again.",
         [{"is": "looks_combined", "sides": ["up", "right"], "seconds": 3.0, "tol": 0.8}])
