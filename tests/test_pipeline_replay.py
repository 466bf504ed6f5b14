"""The pipeline end to end on the replay backend, with transcripts recorded from the real embedded model
(`genem generate ... --record tests/fixtures/NAME.json`), and one live run of the embedded model."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from genem import GenEM
from genem.bench.checks import run_check

FIXTURES = Path(__file__).parent / "fixtures"


@pytest.fixture(autouse=True)
def lexical_retrieval(monkeypatch):
    """The transcripts were recorded with BM25 example retrieval: a prompt names the examples retrieved, so the
    replay must retrieve the same ones (GENEM_RETRIEVAL=bm25 also reaches the CLI processes started here)."""
    monkeypatch.setenv("GENEM_RETRIEVAL", "bm25")


def replay(name: str, robot: str, **kw) -> GenEM:
    return GenEM(robot, backend="replay", replay=FIXTURES / f"{name}.json", **kw)


def recorded_instruction(name: str) -> str:
    calls = json.loads((FIXTURES / f"{name}.json").read_text())["calls"]
    return calls[0]["request"]["messages"][-1]["content"].split("Instruction: ", 1)[-1].split("\n")[0]


def test_modular_nod_on_mobile_replays_exactly():
    engine = replay("mobile_nod_modular", "mobile")
    b = engine.generate("Nod your head.")
    assert b.ran, b.error
    assert engine.llm.loose == 0, "every request matched its recorded prompt"
    rnd = b.record.last
    assert set(rnd.stages) >= {"instruction", "procedure", "codegen"}
    assert rnd.h["h_exp"] and rnd.r["skills"]
    assert rnd.candidates[rnd.chosen].example == "nod"
    assert b.record.scenario == "empty"
    assert run_check("nod", b.result).passed


def test_modular_come_here_on_quadruped():
    engine = replay("quadruped_come_here_modular", "quadruped")
    b = engine.generate('Respond to a person saying, "Come here. You cannot speak."')
    assert b.ran, b.error
    assert engine.llm.loose == 0
    assert b.record.scenario == "come_here"
    assert run_check("approach", b.result).passed
    assert "say(" not in b.code


def test_end_to_end_makes_a_single_call():
    engine = replay("mobile_shake_end_to_end", "mobile", mode="end-to-end")
    b = engine.generate("Shake your head.")
    assert b.ran, b.error
    assert list(b.record.last.stages) == ["end_to_end"]
    assert b.record.last.candidates[0].example == "shake"  # retrieved by the instruction alone
    # (whether the small model's parameter choice still passes the shake check is the quality benchmark's job)


def test_write_strategy_record_replays():
    engine = replay("mobile_nod_write", "mobile", strategy="write", max_repairs=1)
    b = engine.generate("Nod your head.")
    rnd = b.record.last
    attempts = rnd.candidates[0].attempts
    assert attempts, "the code agent answered"
    assert engine.llm.loose == 0
    # whatever the small model wrote, each attempt was validated and errors were fed back
    for a in attempts[:-1]:
        assert a.errors
    assert b.ran == (not attempts[-1].errors)


def test_behaviour_json_holds_enough_to_replay(tmp_path):
    b = replay("mobile_nod_modular", "mobile").generate("Nod your head.")
    files = b.save(tmp_path / "out")
    data = json.loads(files["behaviour.json"].read_text())
    rnd = data["rounds"][0]
    for agent in ("instruction", "procedure", "codegen"):
        stage = rnd["stages"][agent]
        assert stage["messages"] and stage["attempts"][0]["raw"]
    assert data["backend"] == "replay" and data["robot"] == "mobile"
    assert (tmp_path / "out" / "trajectory.json").exists() and (tmp_path / "out" / "trace.json").exists()


def test_cli_generate_on_replay(tmp_path):
    out = tmp_path / "out"
    r = subprocess.run([sys.executable, "-m", "genem.cli", "generate", "Nod your head.", "--backend", "replay",
                        "--replay", str(FIXTURES / "mobile_nod_modular.json"), "--out", str(out), "--json"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    summary = json.loads(r.stdout)
    assert summary["ran"] and summary["scenario"] == "empty" and "def nod" in summary["code"]
    # the model's procedure named speech the adapted nod does not use: the run is not called ok, and says why
    assert summary["ok"] == (not summary["missing"])


@pytest.mark.parametrize("args,fragment", [
    (["", "--backend", "replay", "--replay", "X"], "empty"),
    (["Nod.", "--backend", "telepathy"], "unknown backend 'telepathy'"),
    (["Nod.", "--model", "/nonexistent/model.gguf"], "model file not found"),
    (["Nod.", "--backend", "replay", "--replay", "/nonexistent.json"], "transcript not found"),
    (["Nod.", "--robot", "hexapod"], "unknown robot"),
])
def test_cli_generate_bad_input(args, fragment, tmp_path):
    if args[0] == "" and args[-1] == "X":
        args[-1] = str(FIXTURES / "mobile_nod_modular.json")
    out = tmp_path / "out"
    r = subprocess.run([sys.executable, "-m", "genem.cli", "generate", *args, "--out", str(out)],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2
    assert fragment in r.stderr
    assert not out.exists(), "bad input writes nothing"
    # nor does it touch a behaviour already there (a typo once replaced one with a failed record)
    kept = tmp_path / "kept"
    kept.mkdir()
    (kept / "behaviour.json").write_text("{}")
    (kept / "notes.txt").write_text("mine")
    r = subprocess.run([sys.executable, "-m", "genem.cli", "generate", *args, "--out", str(kept), "--force"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and fragment in r.stderr
    assert sorted(p.name for p in kept.iterdir()) == ["behaviour.json", "notes.txt"]
    assert (kept / "behaviour.json").read_text() == "{}"


def test_cli_generate_huge_instruction(tmp_path):
    big = tmp_path / "big.txt"
    out = tmp_path / "out"
    r = subprocess.run([sys.executable, "-m", "genem.cli", "generate", "x" * 100_000, "--backend", "replay",
                        "--replay", str(FIXTURES / "mobile_nod_modular.json"), "--out", str(out)],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "characters long" in r.stderr
    assert not out.exists() and not big.exists()


def test_cli_generate_unreachable_server(tmp_path):
    out = tmp_path / "out"
    r = subprocess.run([sys.executable, "-m", "genem.cli", "generate", "Nod your head.", "--backend", "openai",
                        "--base-url", "http://127.0.0.1:9/v1", "--model", "m", "--api-key", "k", "--out", str(out)],
                       capture_output=True, text=True, timeout=180)
    assert r.returncode != 0
    assert "127.0.0.1:9" in r.stderr
    record = json.loads((out / "behaviour.json").read_text())
    assert "127.0.0.1:9" in record["rounds"][0]["error"]


def test_live_embedded_model_end_to_end(monkeypatch):
    """The real embedded model, in process, on one instruction (about 20 s on 2 cores), with the default
    (semantic) retrieval."""
    monkeypatch.delenv("GENEM_RETRIEVAL")
    b = GenEM("mobile").generate("Nod your head.")
    assert b.ran, b.error
    assert b.record.model.startswith("SmolLM2-135M")
    assert run_check("nod", b.result).passed


@pytest.mark.parametrize("fixture,text", [("mobile_nod_feedback_slower", "Nod more slowly."),
                                          ("mobile_nod_feedback_green", "Blink the light green before you nod.")])
def test_feedback_round_replays_from_the_real_model(fixture, text, tmp_path):
    """Recorded with `genem feedback DIR TEXT --record ...` on the behaviour of mobile_nod_modular."""
    b = replay("mobile_nod_modular", "mobile").generate("Nod your head.")
    folder = tmp_path / "nod"
    b.save(folder)
    if fixture.endswith("green"):  # recorded as the second round, after the slower one
        first = replay("mobile_nod_feedback_slower", "mobile").feedback(b, "Nod more slowly.")
        assert first.ran
        b = first
    engine = replay(fixture, "mobile")
    after = engine.feedback(b, text)
    assert engine.llm.loose == 0, "the feedback prompts are the recorded ones"
    rnd = after.record.last
    assert rnd.kind == "feedback" and rnd.text == text
    assert rnd.plan["redo"] in ("procedure", "code") and rnd.plan["f_hat"]
    assert "feedback" in rnd.stages and rnd.ok == after.ran
    after.save(folder)
    assert json.loads((folder / "behaviour.json").read_text())["rounds"][-1]["kind"] == "feedback"


def test_green_feedback_recorded_from_the_real_model_inserts_the_light_before_the_nod(tmp_path):
    """The second fixture's round: the model classified it as structural and inserted a green light."""
    b = replay("mobile_nod_modular", "mobile").generate("Nod your head.")
    b = replay("mobile_nod_feedback_slower", "mobile").feedback(b, "Nod more slowly.")
    assert b.record.last.plan["redo"] == "code" and not b.record.last.edits
    after = replay("mobile_nod_feedback_green", "mobile").feedback(b, "Blink the light green before you nod.")
    rnd = after.record.last
    # the edit inserts a light: the skill, or (as recorded) the blink_light motif, which lights the strip
    assert rnd.plan["redo"] == "procedure" and rnd.edits and rnd.edits[0].startswith(("insert set_light(",
                                                                                     "insert blink_light("))
    calls = [c["skill"] for c in after.result.trace]
    assert calls.index("set_light") < calls.index("tilt_head")


@pytest.mark.parametrize("kind", ["insert", "swap", "loop", "remove"])
def test_structural_feedback_kinds_replay_from_the_real_model(kind):
    """Table 4's Excuse row, recorded from the embedded model: each kind is classified as a change of the
    procedure, carried out as an edit, and its success read from the trace."""
    from genem.bench.feedback import feedback_cases, feedback_met
    from genem.oracle import BEHAVIOURS

    info = BEHAVIOURS["excuse"]
    engine = replay("mobile_excuse_modular", "mobile")
    b = engine.generate(info["instruction"], scenario=info["scenario"])
    assert b.ran and engine.llm.loose == 0
    case = feedback_cases()["excuse"][kind]
    engine = replay(f"mobile_excuse_feedback_{kind}", "mobile")
    after = engine.feedback(b, case["feedback"])
    assert engine.llm.loose == 0, "the feedback prompts are the recorded ones"
    rnd = after.record.last
    assert after.ran and rnd.plan["redo"] == "procedure" and len(rnd.edits) == 1
    assert feedback_met(case, after.result.trace, b.result.trace)
    expected = {"swap": "first say then look_at_person", "loop": "repeat say 2 times", "remove": "remove light"}
    if kind in expected:
        assert rnd.edits == [expected[kind]]
        assert not feedback_met(case, b.result.trace, b.result.trace), "the feedback changed the behaviour"
    if kind == "remove":
        assert rnd.refused == ["lights_off", "set_light"]
