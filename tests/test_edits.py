"""Structural edits of behaviour programs (genem.pipeline.edits), the worked feedback bank, and how
structural feedback flows through a session (issue 4, feedback kinds checked on the trace)."""

import pytest

from genem.bench.feedback import KINDS, feedback_cases, feedback_met
from genem.execution import run_program
from genem.oracle import BEHAVIOURS, oracle_source
from genem.pipeline.edits import EditError, Outline, apply_edits, closest, edit_grammar, learned_uses, parse_edits
from genem.pipeline.feedback_bank import FeedbackIndex, feedback_shots
from genem.pipeline.parsing import AnswerError
from genem.robots import MOBILE, QUADRUPED


def edited(behaviour: str, text: str, robot=MOBILE):
    source = oracle_source(robot.name, behaviour)
    new, refused = apply_edits(source, parse_edits(text).edits, robot, behaviour)
    return source, new, refused


def run(behaviour: str, code: str, robot=MOBILE):
    result = run_program(code, robot.name, BEHAVIOURS[behaviour]["scenario"])
    assert result.ok, result.error
    return result.trace


# --- the language --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("text, op, fields", [
    ('insert set_light(color="green") before say', "insert",
     {"call": 'set_light(color="green")', "where": "before", "action": "say"}),
    ("insert play_sound(sound='beep') at start", "insert", {"where": "start"}),
    ("insert lights_off() after say", "insert", {"where": "after", "action": "say"}),
    ("first say then look_at_person", "move", {"action": "say", "other": "look_at_person"}),
    ("move say before look_at_person", "move", {"action": "say", "other": "look_at_person"}),
    ("swap say and set_light", "swap", {"action": "say", "other": "set_light"}),
    ("repeat tilt_head 3 times", "repeat", {"action": "tilt_head", "times": 3}),
    ("remove light", "remove", {"capability": "light"}),
    ("keep", "keep", {}),
    ("1. remove speech.", "remove", {"capability": "speech"}),
])
def test_edits_parse(text, op, fields):
    edit = parse_edits(text).edits[0]
    assert edit.op == op
    for key, value in fields.items():
        assert getattr(edit, key) == value
    assert parse_edits(edit.text()).edits[0] == edit, "an edit's text parses back to it"


@pytest.mark.parametrize("text", ["", "rewrite everything", "remove", "repeat say twice",
                                  "keep\nkeep\nkeep\nkeep"])
def test_unusable_edit_answers_are_refused(text):
    with pytest.raises(AnswerError):
        parse_edits(text)


# --- applying edits to real programs ----------------------------------------------------------------------------


def test_insert_before_an_action_happens_before_it_and_keeps_comments():
    source, new, refused = edited("excuse", 'insert play_sound(sound="chime") before say')
    assert refused == set()
    calls = [c["skill"] for c in run("excuse", new)]
    assert calls.index("play_sound") == calls.index("say") - 1
    assert "# approach and stop at a polite distance" in new, "formatting and comments are kept"
    assert len(new.splitlines()) == len(source.splitlines()) + 1


def test_insert_skips_early_exit_guards():
    """`if p is None: ...; return` is looked into last: the edit lands where the behaviour really acts."""
    _, new, _ = edited("excuse", 'insert play_sound(sound="beep") before move_forward')
    calls = [c["skill"] for c in run("excuse", new)]
    assert "play_sound" in calls and calls.index("play_sound") < calls.index("move_forward")


def test_insert_at_start_and_end():
    _, new, _ = edited("acknowledge_stop", "insert tilt_head(angle=0.3) at start")
    assert [c["skill"] for c in run("acknowledge_stop", new)][0] == "tilt_head"
    _, new, _ = edited("acknowledge_stop", 'insert play_sound(sound="chime") at end')
    assert [c["skill"] for c in run("acknowledge_stop", new)][-1] == "play_sound"


def test_first_then_reorders_and_is_a_no_op_when_already_so():
    case = feedback_cases()["excuse"]["swap"]
    source, new, _ = edited("excuse", "first say then look_at_person")
    before, after = run("excuse", source), run("excuse", new)
    assert not feedback_met(case, before, before) and feedback_met(case, after, before)
    _, same, _ = edited("excuse", "first look_at_person then say")
    assert same == source


def test_first_then_through_a_helper_function():
    """`acknowledging_nod` is a helper of the approach program: the call site moves."""
    case = feedback_cases()["approach"]["swap"]
    source, new, _ = edited("approach", "first navigate_to_person then acknowledging_nod")
    assert feedback_met(case, run("approach", new), run("approach", source))


def test_swap_exchanges_two_statements():
    source, new, _ = edited("acknowledge_stop", "swap say and set_light")
    calls = [c["skill"] for c in run("acknowledge_stop", new)]
    old = [c["skill"] for c in run("acknowledge_stop", source)]
    assert old.index("set_light") < old.index("say") and calls.index("say") < calls.index("set_light")


@pytest.mark.parametrize("behaviour, text, kind", [
    ("excuse", "repeat say 2 times", "loop"),
    ("approach", "repeat acknowledging_nod 3 times", "loop"),
    ("acknowledge_stop", "repeat greeting_nod 2 times", "loop"),
])
def test_repeat_multiplies_the_action(behaviour, text, kind):
    source, new, _ = edited(behaviour, text)
    assert "for repeat in range(" in new
    assert feedback_met(feedback_cases()[behaviour][kind], run(behaviour, new), run(behaviour, source))


def test_repeat_takes_an_inline_run_of_the_action_as_one_unit():
    code = ('def bob(depth: float = 0.3):\n    """Nod once."""\n    tilt_head(angle=depth)\n'
            '    tilt_head(angle=0.0)\n    say(text="hi")\n')
    new, _ = apply_edits(code, parse_edits("repeat tilt_head 2 times").edits, MOBILE, "bob")
    calls = [c["skill"] for c in run_program(new, "mobile", "empty").trace]
    assert calls == ["tilt_head"] * 4 + ["say"]


@pytest.mark.parametrize("behaviour, capability", [("excuse", "light"), ("approach", "head"),
                                                   ("acknowledge_stop", "speech")])
def test_remove_a_capability_removes_every_call_of_it(behaviour, capability):
    source, new, refused = edited(behaviour, f"remove {capability}")
    assert refused == {s.name for s in MOBILE.skills if s.group == capability}
    assert feedback_met(feedback_cases()[behaviour]["remove"], run(behaviour, new))


def test_remove_on_the_quadruped_keeps_helpers_sound():
    source, new, refused = edited("excuse", "remove sound", robot=QUADRUPED)
    assert refused == {"play_sound"}
    trace = run("excuse", new, robot=QUADRUPED)
    assert "play_sound" not in [c["skill"] for c in trace]


def test_remove_through_a_learned_skill():
    from genem.execution.runner import LearnedCode
    from genem.robots.description import Skill

    skill = LearnedCode(name="beep_twice", source='def beep_twice():\n    """Beep."""\n    play_sound(sound="beep")\n',
                        signature=Skill(name="beep_twice", doc="Beep."))
    uses = learned_uses([skill], MOBILE)
    assert uses == {"beep_twice": {"play_sound"}}
    code = 'def hello():\n    """Hi."""\n    beep_twice()\n    say(text="hi")\n'
    new, refused = apply_edits(code, parse_edits("remove sound").edits, MOBILE, "hello", uses)
    assert "beep_twice" not in new and 'say(text="hi")' in new and refused == {"play_sound"}


@pytest.mark.parametrize("behaviour, text, fragment", [
    ("excuse", "repeat wave_front_leg 2 times", "never performs 'wave_front_leg'"),
    ("excuse", "repeat say 1 times", "repeat takes 2 to"),
    ("approach", "remove perception", "cannot simply be removed"),
    ("approach", "remove wings", "neither a capability"),
    ("acknowledge_stop", "insert say(text='hi') before dance", "never performs 'dance'"),
])
def test_edits_that_do_not_fit_say_why(behaviour, text, fragment):
    with pytest.raises(EditError, match=fragment):
        edited(behaviour, text)


def test_nested_actions_cannot_be_reordered():
    code = ('def b():\n    """x."""\n    while nearest_person() is not None:\n        say(text="a")\n        break\n'
            '    set_light(color="red")\n')
    with pytest.raises(EditError, match="nested"):
        apply_edits(code, parse_edits("swap say and nearest_person").edits, MOBILE, "b")
    new, _ = apply_edits(code, parse_edits("swap say and set_light").edits, MOBILE, "b")
    assert new.index('set_light(color="red")') < new.index("say(")
    assert run_program(new, "mobile", "empty").ok


# --- the grammar ----------------------------------------------------------------------------------------------


def test_edit_grammars_are_accepted_by_llama_cpp_and_name_only_the_programs_actions():
    from genem.llm.local import LocalBackend

    llm = LocalBackend()
    for robot in (MOBILE, QUADRUPED):
        for behaviour in ("excuse", "approach", "acknowledge_stop", "nod"):
            outline = Outline(oracle_source(robot.name, behaviour), robot, behaviour, {})
            for feedback in (None, "Do not speak.", "Nod twice"):
                grammar = edit_grammar(outline, robot, feedback=feedback)
                llm.check_grammar(grammar)
                action = next(line for line in grammar.splitlines() if line.startswith("action ::="))
                names = [w.strip().strip('"') for w in action.split("::=")[1].split(" | ")]
                assert set(names) <= set(outline.actions())


def test_grammar_narrows_to_what_the_feedback_speaks_of():
    outline = Outline(oracle_source("mobile", "acknowledge_stop"), MOBILE, "acknowledge_stop", {})
    grammar = edit_grammar(outline, MOBILE, feedback="Do not speak.")
    cap = next(line for line in grammar.splitlines() if line.startswith("capability ::="))
    assert '"speech"' in cap and '"head"' not in cap
    grammar = edit_grammar(outline, MOBILE, feedback="Nod twice as many times.")
    action = next(line for line in grammar.splitlines() if line.startswith("action ::="))
    assert "greeting_nod" in action and "lights_off" not in action
    assert 'sk-greeting-nod ::= "greeting_nod("' in grammar, "a helper is inserted as a typed call"
    assert '"speed=" expr' in grammar and '"person="' not in grammar, "its None-default person is left out"
    grammar = edit_grammar(outline, MOBILE, refused={"say"}, feedback="say hello again")
    assert "sk-say ::=" not in grammar, "a refused skill cannot be inserted"


def test_closest_keeps_everything_when_nothing_matches():
    assert closest(["a", "b"], ["apple", "banana"], "zebra", 3) == ["a", "b"]
    assert closest(["a", "b", "c"], ["apple pie", "banana", "cherry"], "an apple please", 3) == ["a"]


# --- the worked feedback bank -------------------------------------------------------------------------------


@pytest.mark.parametrize("shot", feedback_shots(), ids=lambda s: f"{s.example}-{s.robot}-{s.edits.split()[0]}")
def test_every_worked_edit_applies_to_its_program_and_runs(shot):
    from genem.pipeline.examples import load_examples

    example = next(e for e in load_examples() if e.name == shot.example)
    robot = MOBILE if shot.robot == "mobile" else QUADRUPED
    code = example.robots[shot.robot].code
    new, _ = apply_edits(code, parse_edits(shot.edits).edits, robot, example.name)
    assert (new == code) == (shot.edits == "keep"), "an edit other than keep changes the program"
    result = run_program(new, shot.robot, example.scenario)
    assert result.ok, result.error


def test_bank_covers_every_kind_and_leaves_the_benchmark_unseen():
    shots = feedback_shots()
    ops = {parse_edits(s.edits).edits[0].op for s in shots}
    assert ops == {"insert", "move", "swap", "repeat", "remove", "keep"}
    assert {s.redo for s in shots} == {"code", "procedure"}
    texts = {c["feedback"].lower() for kinds in feedback_cases().values() for c in kinds.values()}
    assert not texts & {s.feedback.lower() for s in shots}
    assert not {s.example for s in shots} & set(feedback_cases())


def test_closest_worked_feedback_comes_last():
    shots = FeedbackIndex().closest("Please say it twice", 4, "mobile")
    assert len(shots) == 4 and "twice" in shots[-1].feedback


# --- reading success from the trace ---------------------------------------------------------------------------


def test_feedback_met_reads_each_kind_from_the_trace():
    t = lambda *names: [{"skill": n} for n in names]  # noqa: E731
    insert = {"first": ["set_light"], "then": ["say"]}
    assert feedback_met(insert, t("set_light", "say")) and not feedback_met(insert, t("say", "set_light"))
    assert not feedback_met(insert, t("say")), "both must happen"
    loop = {"repeat": "tilt_head", "factor": 2}
    assert feedback_met(loop, t(*["tilt_head"] * 4), t("tilt_head", "tilt_head"))
    assert not feedback_met(loop, t(*["tilt_head"] * 3), t("tilt_head", "tilt_head"))
    assert not feedback_met(loop, t("tilt_head"), []), "a loop repeats at least twice"
    assert feedback_met({"never": ["say"]}, t("tilt_head")) and not feedback_met({"never": ["say"]}, t("say"))
    assert set(KINDS) == set(feedback_cases()["excuse"])


def test_an_inserted_call_takes_the_colour_and_sound_the_feedback_names():
    """"Flash the light purple before you nod": the inserted light can only be purple, and the colour must be
    given (a skill's own default colour would not be what was said)."""
    from genem.llm.local import LocalBackend

    outline = Outline(oracle_source("mobile", "nod"), MOBILE, "nod", {})
    grammar = edit_grammar(outline, MOBILE, feedback="Flash the light purple before you nod.")
    LocalBackend().check_grammar(grammar)
    colours = [line for line in grammar.splitlines() if '"purple"' in line]
    assert colours and all('"red"' not in line for line in colours)
    assert not any('"orange"' in line for line in grammar.splitlines() if "color" in line)
    sounds = edit_grammar(outline, MOBILE, feedback="Play a chime after the nod.")
    assert '"chime"' in sounds and '"beep"' not in sounds
