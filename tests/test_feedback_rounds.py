"""Feedback rounds, undo and tune (issue 4, part 1), with a scripted stand-in for the model."""

import json
import subprocess
import sys

import pytest

from genem.pipeline.behaviour import Behaviour, BehaviourError
from genem.pipeline.session import MAX_FEEDBACK_ROUNDS, Session
from tests.test_pipeline_session import GOOD, HUMAN, PROC, Scripted

NOD_PARAMS = '{"times": 2, "depth": 0.35, "down_speed": 2.2, "up_speed": 1.4}'
THREE = '{"times": 3, "depth": 0.35, "down_speed": 2.2, "up_speed": 1.4}'
PLAN_CODE = "Reasoning: they want more nods.\nChange: Nod three times.\nRedo: code\n"
PLAN_PROC = "Reasoning: they want light first.\nChange: Blink green before nodding.\nRedo: procedure\n"
PROC2 = ("Reasoning: light then nod.\nProcedure:\n1. Blink green (`set_light`).\n"
         "2. Nod (`tilt_head`, `tilt_head`).\n")
GREEN = ('def nod(depth: float = 0.3):\n    """Blink green, then nod."""\n    set_light(color="green", pattern="blink",'
         ' duration=2.0)\n    tilt_head(angle=depth)\n    tilt_head(angle=0.0)\n')


def adapted_nod(extra_codegen=()):
    llm = Scripted({"instruction": [HUMAN], "procedure": [PROC], "codegen": [NOD_PARAMS, *extra_codegen],
                    "feedback": [PLAN_CODE] * 12})
    session = Session("mobile", llm, strategy="adapt")
    return session, session.generate("Nod your head.", scenario="empty"), llm


def test_code_only_round_changes_parameters_and_records_a_diff():
    session, b, llm = adapted_nod([THREE])
    assert b.ok
    b2 = b.feedback("Nod three times")
    assert b2.ok, b2.error
    rnd = b2.record.last
    assert rnd.kind == "feedback" and rnd.plan["redo"] == "code"
    assert "procedure" not in rnd.stages, "code-only feedback does not redo the procedure"
    assert "times: int = 3" in rnd.diff
    assert "times: int = 3" in b2.code
    feedback_request = [r for r in llm.requests if r.agent == "feedback"][0]
    assert "Feedback: Nod three times" in feedback_request.messages[-1].content
    adapt_request = [r for r in llm.requests if r.agent == "codegen"][-1]
    assert "A person asked for this change: Nod three times." in adapt_request.messages[-1].content
    assert len(b2.result.called("tilt_head")) >= 6


def test_procedure_round_reruns_procedure_and_code():
    llm = Scripted({"instruction": [HUMAN], "procedure": [PROC, PROC2], "codegen": [GOOD, GREEN],
                    "feedback": [PLAN_PROC]})
    session = Session("mobile", llm, strategy="write")
    b = session.generate("Nod your head.", scenario="empty")
    b2 = session.feedback(b, "Blink green before you nod")
    assert b2.ok, b2.error
    rnd = b2.record.last
    assert set(rnd.stages) >= {"feedback", "procedure", "codegen"}
    assert rnd.r["skills"][0] == "set_light"
    calls = [c["skill"] for c in b2.result.trace]
    assert calls.index("set_light") < calls.index("tilt_head")
    proc_request = [r for r in llm.requests if r.agent == "procedure"][-1]
    assert "Change to make: Blink green before nodding." in proc_request.messages[-1].content


def test_eleventh_round_is_refused_and_nothing_is_lost():
    session, b, _ = adapted_nod([NOD_PARAMS] * 12)
    for _ in range(MAX_FEEDBACK_ROUNDS):
        b = b.feedback("Nod three times")
        assert b.ok, b.error
    rounds = len(b.record.rounds)
    refused = b.feedback("Once more")
    assert not refused.ok and "at most 10 feedback rounds" in refused.error
    assert len(refused.record.rounds) == rounds


def test_undo_and_tune_and_folder_round_trip(tmp_path):
    session, b, _ = adapted_nod([THREE])
    b = b.feedback("Nod three times")
    folder = tmp_path / "nod"
    b.save(folder)
    loaded = Behaviour.load(folder)
    assert "times: int = 3" in loaded.result.program.source
    taken = loaded.undo()
    assert taken.kind == "feedback" and len(loaded.record.undone) == 1
    assert "times: int = 2" in loaded.result.program.source
    rnd = loaded.tune({"depth": 0.5})
    assert rnd.kind == "tune" and rnd.ok and "depth: float = 0.5" in rnd.code
    assert loaded.result.trajectory.channel("head_tilt").max() == pytest.approx(0.5)
    loaded.save(folder)
    again = Behaviour.load(folder)
    assert [r.kind for r in again.record.rounds] == ["generate", "tune"]
    with pytest.raises(Exception, match="no parameter 'nod_depth'"):
        again.tune({"nod_depth": 0.5})


def test_undo_with_nothing_to_undo():
    _, b, _ = adapted_nod()
    with pytest.raises(BehaviourError, match="nothing to undo"):
        b.undo()


def run_cli(*args):
    return subprocess.run([sys.executable, "-m", "genem.cli", *args], capture_output=True, text=True, timeout=120)


def test_cli_tune_and_bad_folders(tmp_path):
    _, b, _ = adapted_nod()
    folder = tmp_path / "nod"
    b.save(folder)
    r = run_cli("tune", str(folder), "--set", "times=3")
    assert r.returncode == 0, r.stderr
    record = json.loads((folder / "behaviour.json").read_text())
    assert record["rounds"][-1]["kind"] == "tune" and "times: int = 3" in (folder / "program.py").read_text()
    r = run_cli("tune", str(folder), "--set", "speed=3")
    assert r.returncode == 2 and "no parameter 'speed'" in r.stderr
    assert json.loads((folder / "behaviour.json").read_text()) == record, "nothing changed or lost"
    assert run_cli("feedback", str(folder), "--undo").returncode == 0
    assert "times: int = 2" in (folder / "program.py").read_text()
    missing = run_cli("feedback", str(tmp_path / "nowhere"), "nod more")
    assert missing.returncode == 2 and "no behaviour.json" in missing.stderr
    corrupt = tmp_path / "corrupt"
    corrupt.mkdir()
    (corrupt / "behaviour.json").write_text("{not json")
    bad = run_cli("feedback", str(corrupt), "nod more")
    assert bad.returncode == 2 and "not a readable behaviour record" in bad.stderr
    assert (corrupt / "behaviour.json").read_text() == "{not json"


def test_two_tunes_at_once_keep_both_rounds(tmp_path):
    _, b, _ = adapted_nod()
    folder = tmp_path / "nod"
    b.save(folder)
    procs = [subprocess.Popen([sys.executable, "-m", "genem.cli", "tune", str(folder), "--set", f"times={n}"],
                              stdout=subprocess.DEVNULL, stderr=subprocess.PIPE) for n in (3, 4)]
    assert all(p.wait(120) == 0 for p in procs)
    kinds = [r["kind"] for r in json.loads((folder / "behaviour.json").read_text())["rounds"]]
    assert kinds == ["generate", "tune", "tune"]


# --- structural feedback on a copied-and-adapted program: edits -----------------------------------------------

INSERT_GREEN = 'insert set_light(color="green", pattern="blink") before tilt_head'


def adapted_nod_structural(codegen_answers, plans=None):
    llm = Scripted({"instruction": [HUMAN], "procedure": [PROC] + [PROC2] * 6,
                    "codegen": [NOD_PARAMS, *codegen_answers], "feedback": plans or [PLAN_PROC] * 6})
    session = Session("mobile", llm, strategy="adapt")
    return session, session.generate("Nod your head.", scenario="empty"), llm


def test_structural_feedback_edits_the_adapted_program():
    session, b, llm = adapted_nod_structural([INSERT_GREEN])
    b2 = b.feedback("Blink green before you nod")
    assert b2.ok, b2.error
    rnd = b2.record.last
    assert rnd.plan["redo"] == "procedure" and set(rnd.stages) >= {"feedback", "procedure", "codegen"}
    assert rnd.edits == [INSERT_GREEN]
    added = [line for line in rnd.diff.splitlines() if line.startswith("+") and not line.startswith("+++")]
    assert len(added) == 1 and "set_light(" in added[0]
    assert "times: int = 2" in b2.code, "the rest of the program is kept"
    calls = [c["skill"] for c in b2.result.trace]
    assert calls.index("set_light") < calls.index("tilt_head")
    edit_request = [r for r in llm.requests if r.agent == "codegen"][-1]
    assert "Actions, in order: tilt_head" in edit_request.messages[-1].content
    assert "action ::=" in edit_request.grammar and "\"tilt_head\"" in edit_request.grammar


def test_keep_means_only_the_manner_changes_so_values_are_chosen_again():
    session, b, llm = adapted_nod_structural(["keep", THREE])
    b2 = b.feedback("Nod three times")
    assert b2.ran, b2.error
    # the revised procedure lights the strip first; a values-only round does not, and the critic says so
    assert not b2.ok and b2.missing == ["the procedure's set_light did not run"]
    assert b2.record.last.edits == ["keep"]
    assert "times: int = 3" in b2.code
    assert len(b2.result.called("tilt_head")) >= 6


def test_an_edit_that_does_not_fit_goes_back_to_the_model():
    session, b, llm = adapted_nod_structural(["repeat dance 2 times", "repeat tilt_head 2 times"])
    b2 = b.feedback("Nod twice as often")
    assert b2.ran, b2.error
    attempts = b2.record.last.candidates[0].attempts
    assert attempts[0].errors[0].code == "edit" and "never performs 'dance'" in attempts[0].errors[0].message
    repair = [r for r in llm.requests if r.agent == "codegen"][-1]
    assert "never performs 'dance'" in repair.messages[-1].content
    assert b2.record.last.edits == ["repeat tilt_head 2 times"]


def test_a_removed_capability_stays_removed_in_later_rounds_until_undone():
    session, b, llm = adapted_nod_structural([INSERT_GREEN, "remove light", 'insert set_light(color="red") at start',
                                              "repeat tilt_head 2 times"])
    b = b.feedback("Blink green before you nod")
    b = b.feedback("Do not use your lights")
    assert b.ok and b.record.last.refused == ["lights_off", "set_light"]
    assert not b.result.called("set_light")
    b = b.feedback("Start with a red light")  # the model tries to bring the light back: refused, then repaired
    rnd = b.record.last
    assert rnd.ok, rnd.error
    assert rnd.candidates[0].attempts[0].errors[0].code == "refused"
    assert rnd.refused == ["lights_off", "set_light"] and not b.result.called("set_light")
    b.undo()
    b.undo()
    from genem.pipeline.behaviour import current_round
    assert current_round(b.record).refused == []


def test_feedback_after_tune_still_adapts_the_same_example():
    session, b, llm = adapted_nod(['{"times": 3}'])
    b.tune({"down_speed": 1.0})
    b2 = b.feedback("Nod three times")
    assert b2.ok, b2.error
    assert b2.record.last.candidates[0].example == "nod"
    assert "down_speed: float = 1.0" in b2.code and "times: int = 3" in b2.code


def test_failed_feedback_rounds_do_not_use_up_the_limit():
    from genem.llm.base import LLMError

    class Down:
        name, model = "scripted", "down"

        def complete(self, request):
            raise LLMError("server at http://127.0.0.1:9 rejected the API key (401)")

    session, b, llm = adapted_nod()
    broken = Session("mobile", Down(), strategy="adapt")
    for _ in range(MAX_FEEDBACK_ROUNDS + 2):
        b = broken.feedback(b, "Nod three times")
        assert not b.ran
    good = session.feedback(b, "Nod three times")
    assert "at most" not in (good.error or "")


def test_a_round_whose_feedback_agent_gives_nothing_usable_still_carries_out_the_stated_values():
    """With no model answer at all (the null backend), the feedback as written is the change: its stated colour
    and count are bound into the program's parameters."""
    from genem.llm.null import NullBackend

    s = Session("mobile", NullBackend(), strategy="both")
    b = s.generate("Blink red twice, then nod.", scenario="empty")
    assert b.ok and "'red'" in b.code
    b2 = s.feedback(b, "Use blue instead, and blink three times.")
    assert b2.ok, b2.error
    assert "blink_light_color: str = 'blue'" in b2.code and "blink_light_times: int = 3" in b2.code
    blinks = [c for c in b2.result.trace if c["skill"] == "set_light" and c["args"].get("color") == "blue"]
    assert len(blinks) == 3
    assert b2.record.last.plan["redo"] == "code"


@pytest.mark.parametrize("text, slower", [("Do it more slowly, please.", True), ("Go a bit faster.", False)])
def test_feedback_that_says_how_fast_moves_the_speeds_whatever_the_model_answers(text, slower):
    """A model that answers the values in use (as the small one did for "Nod more slowly") still gets a slower
    (or faster) run: the pace the feedback states scales the speed parameters, and the nods take longer."""
    session, b, _ = adapted_nod(extra_codegen=[NOD_PARAMS] * 4)
    before = {k: v for k, v in b.result.program.params.items() if "speed" in k}
    assert before
    after = session.feedback(b, text)
    assert after.ok, after.error
    speeds = {k: v for k, v in after.result.program.params.items() if "speed" in k}
    for key, value in before.items():
        assert (speeds[key] < value) if slower else (speeds[key] > value), (key, value, speeds[key])

    def nodding(beh):
        tilts = [c for c in beh.result.trace if c["skill"] == "tilt_head"]
        return tilts[-1]["t_end"] - tilts[0]["t_start"]

    assert (nodding(after) > nodding(b)) if slower else (nodding(after) < nodding(b))


def test_a_speed_the_model_itself_moves_the_way_the_feedback_says_is_kept():
    slower = '{"times": 2, "depth": 0.35, "down_speed": 1.8, "up_speed": 1.2}'
    session, b, _ = adapted_nod(extra_codegen=[slower])
    after = session.feedback(b, "Nod more slowly.")
    assert after.ok, after.error
    params = after.result.program.params
    assert params["down_speed"] == 1.8 and params["up_speed"] == 1.2
