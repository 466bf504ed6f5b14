"""GenEM Studio's API (issue 12) with FastAPI's test client, on the null and replay backends."""

from __future__ import annotations

import json
import threading
import time
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from genem.pipeline.behaviour import Behaviour
from genem.studio import create_app
from genem.studio.server import is_loopback

FIXTURES = Path(__file__).parent / "fixtures"
NOD_GREEN = "Nod your head, then blink green"


@pytest.fixture(autouse=True)
def lexical_retrieval(monkeypatch):
    """The transcripts were recorded with BM25 example retrieval (see test_pipeline_replay)."""
    monkeypatch.setenv("GENEM_RETRIEVAL", "bm25")


@pytest.fixture
def studio(tmp_path):
    app = create_app(tmp_path / "ws", tmp_path / "lib", replay_dir=FIXTURES)
    with TestClient(app, base_url="http://127.0.0.1:8765") as client:
        client.studio = app.studio
        client.root = tmp_path
        yield client


def events_of(client, job: str) -> list[dict]:
    out = []
    with client.stream("GET", f"/api/jobs/{job}/events") as stream:
        assert stream.headers["content-type"].startswith("text/event-stream")
        for line in stream.iter_lines():
            if line.startswith("data:"):
                out.append(json.loads(line[5:]))
    return out


def generate(client, instruction=NOD_GREEN, **kw) -> tuple[str, list[dict]]:
    body = {"instruction": instruction, "backend": "null", **kw}
    r = client.post("/api/generate", json=body)
    assert r.status_code == 200, r.text
    job = r.json()
    return job["behaviour"], events_of(client, job["job"])


def test_info_lists_robots_scenarios_backends_and_oracles(studio):
    info = studio.get("/api/info").json()
    assert {r["name"] for r in info["robots"]} == {"mobile", "quadruped", "reachy_mini"}
    walk_by = next(s for s in info["scenarios"] if s["name"] == "walk_by")
    assert walk_by["summary"] and walk_by["people"] == 1
    replay = next(b for b in info["backends"] if b["name"] == "replay")
    assert "mobile_nod_modular.json" in replay["transcripts"]
    assert any(o["name"] == "nod" for o in info["oracles"])
    assert studio.get("/").headers["content-type"].startswith("text/html")
    assert "three.js authors" in studio.get("/static/vendor/three/LICENSE").text


def test_generate_streams_the_stages_and_writes_an_ordinary_folder(studio):
    bid, events = generate(studio)
    kinds = [e["type"] for e in events]
    assert kinds[0] == "queued" and kinds[1] == "started" and kinds[-1] == "done"
    stages = [e for e in events if e["type"] == "stage"]
    assert [e["stage"] for e in stages][0] == "grounding" and stages[-1]["stage"] == "code"
    assert stages[-1]["agent"] == "code agent and critic" and "def " in stages[-1]["code"]
    assert all(isinstance(e["t"], float) for e in events)
    assert [e["seq"] for e in events] == list(range(len(events)))
    starts = [e["stage"] for e in events if e["type"] == "stage_start"]
    assert "code" in starts
    assert events[-1]["behaviour"] == bid and events[-1]["ran"]
    folder = studio.root / "ws" / bid
    assert (folder / "behaviour.json").is_file() and (folder / "program.py").is_file()
    b = Behaviour.load(folder)  # the CLI's way of opening a folder
    assert b.ran and b.record.instruction == NOD_GREEN
    listed = studio.get("/api/behaviours").json()["behaviours"]
    assert [x["id"] for x in listed] == [bid]
    view = studio.get(f"/api/behaviours/{bid}").json()
    assert view["behaviour"]["entry"] and view["behaviour"]["rounds"][0]["kind"] == "generate"
    run = view["run"]
    assert run["frames"]["t"][-1] == pytest.approx(run["duration"], abs=0.05)
    assert len(run["frames"]["pos"]) == len(run["frames"]["t"]) == len(run["frames"]["light"])
    assert {g["type"] for g in run["geometry"]["geoms"]} >= {"box", "cylinder", "sphere"}
    assert any(g["light"] for g in run["geometry"]["geoms"])
    assert any(e["kind"] == "light" and e["color"] == "green" for e in run["trajectory"]["events"])
    assert all("line" in c for c in run["calls"])


def test_replay_streams_each_agent_and_its_answer(studio):
    r = studio.post("/api/generate", json={"instruction": "Nod your head.", "backend": "replay",
                                           "replay": "mobile_nod_modular.json"})
    assert r.status_code == 200, r.text
    events = events_of(studio, r.json()["job"])
    done = [e["stage"] for e in events if e["type"] == "stage"]
    assert done[:3] == ["grounding", "instruction", "procedure"] and done[-1] == "code"
    instruction = next(e for e in events if e["type"] == "stage" and e["stage"] == "instruction")
    assert instruction["text"] and instruction["seconds"] > 0 and instruction["tokens"] > 0
    answers = [e for e in events if e["type"] == "answer"]
    assert [a["agent"] for a in answers][:2] == ["instruction", "procedure"] and all(a["text"] for a in answers)
    assert events[-1]["type"] == "done" and events[-1]["ran"]
    # a late reader gets every event again; one that resumes gets the rest
    assert [e["seq"] for e in events_of(studio, r.json()["job"])] == [e["seq"] for e in events]
    with studio.stream("GET", f"/api/jobs/{r.json()['job']}/events", headers={"Last-Event-ID": "3"}) as s:
        rest = [json.loads(x[5:]) for x in s.iter_lines() if x.startswith("data:")]
    assert rest[0]["seq"] == 4


def test_replay_needs_a_transcript_of_the_replay_folder(studio):
    for body in ({"replay": "../test_cli.py"}, {"replay": "nope.json"}, {}):
        r = studio.post("/api/generate", json={"instruction": "Nod.", "backend": "replay", **body})
        assert r.status_code == 422, r.text
    assert not list((studio.root / "ws").iterdir()), "a refused request reserves no folder"


def test_tune_preview_runs_without_keeping_a_round_and_commit_keeps_one(studio):
    bid, _ = generate(studio)
    view = studio.get(f"/api/behaviours/{bid}").json()
    params = {p["name"]: p for p in view["behaviour"]["params"]}
    assert params["nod_times"]["type"] == "int" and params["nod_times"]["ranged"]
    assert (params["nod_times"]["min"], params["nod_times"]["max"]) == (1, 10)
    assert params["blink_light_color"]["type"] == "choice" and "blue" in params["blink_light_color"]["choices"]
    before = view["run"]["duration"]
    r = studio.post(f"/api/behaviours/{bid}/tune", json={"params": {"nod_times": 6}, "commit": False})
    assert r.status_code == 200, r.text
    assert r.json()["preview"] and r.json()["run"]["duration"] > before + 1
    assert r.json()["seconds"] > 0
    assert len(studio.get(f"/api/behaviours/{bid}?run=false").json()["behaviour"]["rounds"]) == 1
    r = studio.post(f"/api/behaviours/{bid}/tune", json={"params": {"nod_times": 6, "blink_light_color": "blue"}})
    assert r.status_code == 200, r.text
    b = r.json()["behaviour"]
    assert [x["kind"] for x in b["rounds"]] == ["generate", "tune"]
    assert "nod_times: int = 6" in b["rounds"][-1]["diff"]
    assert any(e.get("color") == "blue" for e in r.json()["run"]["trajectory"]["events"])
    assert "nod_times: int = 6" in (studio.root / "ws" / bid / "program.py").read_text()


def test_tune_refuses_what_tune_refuses_and_changes_nothing(studio):
    bid, _ = generate(studio)
    program = (studio.root / "ws" / bid / "program.py").read_text()
    r = studio.post(f"/api/behaviours/{bid}/tune", json={"params": {"no_such": 1}})
    assert r.status_code == 422 and "no parameter 'no_such'" in r.json()["detail"]
    r = studio.post(f"/api/behaviours/{bid}/tune", json={"params": {"nod_times": "three"}})
    assert r.status_code == 422
    r = studio.post(f"/api/behaviours/{bid}/tune", json={"params": {"nod_times": 50}})
    assert r.status_code == 409 and "above the range" in r.json()["detail"]
    r = studio.post(f"/api/behaviours/{bid}/tune", json={"params": {"nod_times": 50}, "commit": False})
    assert r.status_code == 200 and not r.json()["run"]["ok"] and "above the range" in r.json()["run"]["error"]
    for bad in ({"params": {}}, {"params": {"nod_times": 2}, "extra": 1}, {"params": {"a" * 80: 1}},
                {"params": {"nod_times": 1e300}}):
        assert studio.post(f"/api/behaviours/{bid}/tune", json=bad).status_code == 422, bad
    assert (studio.root / "ws" / bid / "program.py").read_text() == program
    assert len(Behaviour.load(studio.root / "ws" / bid).record.rounds) == 1


def test_feedback_round_streams_and_undo_takes_it_back(studio):
    r = studio.post("/api/generate", json={"instruction": "Nod your head.", "backend": "replay",
                                           "replay": "mobile_nod_modular.json"})
    bid = r.json()["behaviour"]
    events_of(studio, r.json()["job"])
    r = studio.post(f"/api/behaviours/{bid}/feedback",
                    json={"text": "Nod more slowly.", "replay": "mobile_nod_feedback_slower.json"})
    assert r.status_code == 200, r.text
    events = events_of(studio, r.json()["job"])
    assert [a["agent"] for a in events if a["type"] == "answer"][0] == "feedback"
    done = events[-1]
    assert done["type"] == "done" and done["round"]["kind"] == "feedback" and done["round"]["plan"]["redo"]
    view = studio.get(f"/api/behaviours/{bid}").json()["behaviour"]
    assert [x["kind"] for x in view["rounds"]] == ["generate", "feedback"] and view["can_undo"]
    r = studio.post(f"/api/behaviours/{bid}/undo")
    assert r.status_code == 200 and r.json()["undid"]["kind"] == "feedback"
    assert [x["kind"] for x in r.json()["behaviour"]["rounds"]] == ["generate"]
    assert r.json()["behaviour"]["undone"][0]["text"] == "Nod more slowly."
    assert studio.post(f"/api/behaviours/{bid}/undo").status_code == 409  # only the first round is left
    rec = Behaviour.load_record(studio.root / "ws" / bid / "behaviour.json")
    assert len(rec.rounds) == 1 and len(rec.undone) == 1


def test_hand_edit_is_validated_and_run(studio):
    bid, _ = generate(studio)
    code = studio.get(f"/api/behaviours/{bid}?run=false").json()["behaviour"]["code"]
    bad = code + "\n    open('/etc/passwd')\n"
    r = studio.post(f"/api/behaviours/{bid}/edit", json={"code": bad})
    assert r.status_code == 422
    errors = r.json()["detail"]["errors"]
    assert errors and all(e["message"] for e in errors) and any(e["line"] for e in errors)
    good = code.replace("nod_times: int = 2", "nod_times: int = 4")
    r = studio.post(f"/api/behaviours/{bid}/edit", json={"code": good})
    assert r.status_code == 200, r.text
    assert r.json()["behaviour"]["rounds"][-1]["kind"] == "edit"
    assert (studio.root / "ws" / bid / "program.py").read_text() == good


def test_a_program_edited_by_hand_in_the_folder_becomes_a_round_first(studio):
    bid, _ = generate(studio)
    program = studio.root / "ws" / bid / "program.py"
    program.write_text(program.read_text().replace("nod_times: int = 2", "nod_times: int = 3"))
    view = studio.get(f"/api/behaviours/{bid}?run=false").json()["behaviour"]
    assert view["hand_edit"] and "edited by hand" in view["hand_edit"]["note"]
    r = studio.post(f"/api/behaviours/{bid}/tune", json={"params": {"nod_speed": 1.5}})
    assert r.status_code == 200, r.text
    kinds = [x["kind"] for x in r.json()["behaviour"]["rounds"]]
    assert kinds == ["generate", "edit", "tune"]
    assert "nod_times: int = 3" in program.read_text() and "nod_speed: float = 1.5" in program.read_text()


def test_save_as_skill_and_the_library(studio):
    bid, _ = generate(studio)
    r = studio.post(f"/api/behaviours/{bid}/skill", json={"name": "nod_and_glow"})
    assert r.status_code == 200, r.text
    assert r.json()["skill"]["version"] == 1
    assert studio.post(f"/api/behaviours/{bid}/skill", json={"name": "nod_and_glow"}).json()["skill"]["version"] == 2
    assert studio.post(f"/api/behaviours/{bid}/skill", json={"name": "not a name"}).status_code == 422
    assert studio.post(f"/api/behaviours/{bid}/skill", json={"name": "tilt_head"}).status_code == 422  # a built-in
    skills = studio.get("/api/skills").json()["skills"]
    assert [(s["name"], s["versions"]) for s in skills] == [("nod_and_glow", [1, 2])]
    shown = studio.get("/api/skills/nod_and_glow?version=1").json()
    assert "def nod_and_glow(" in shown["source"] and shown["instruction"] == NOD_GREEN
    exported = studio.get("/api/skills-export")
    assert exported.headers["content-type"] == "application/zip" and exported.content[:2] == b"PK"
    assert studio.post("/api/skills/nod_and_glow/rename", json={"new": "glow_nod"}).status_code == 200
    assert studio.delete("/api/skills/glow_nod").json()["versions"] == 2
    assert studio.get("/api/skills").json()["skills"] == []
    r = studio.post("/api/skills/import", content=exported.content, headers={"Content-Type": "application/zip"})
    assert r.status_code == 200 and r.json()["imported"][0]["name"] == "nod_and_glow"
    assert studio.post("/api/skills/import", content=b"not a zip",
                       headers={"Content-Type": "application/zip"}).status_code == 422


def test_two_clients_get_separate_folders_and_jobs_run_one_at_a_time(studio):
    jobs = [studio.post("/api/generate", json={"instruction": NOD_GREEN, "backend": "null"}).json()
            for _ in range(3)]
    assert len({j["behaviour"] for j in jobs}) == 3
    positions = [j["position"] for j in jobs]
    assert positions[0] == 1 and all(p >= 1 for p in positions)  # (the queue's order: the cancel test below)
    for j in jobs:
        assert events_of(studio, j["job"])[-1]["type"] == "done"
    snaps = sorted((studio.get(f"/api/jobs/{j['job']}").json() for j in jobs), key=lambda s: s["started"])
    for a, b in zip(snaps, snaps[1:]):
        assert a["ended"] <= b["started"], "one model job at a time"
    assert len(studio.get("/api/behaviours").json()["behaviours"]) == 3


class SlowBackend:
    """A stand-in model that takes its time, so that a job can be cancelled while it runs."""

    name, model = "null", "slow"

    def __init__(self):
        from genem.llm import make_backend

        self.inner = make_backend("null")
        self.calls = 0
        self.release = threading.Event()

    def complete(self, request):
        self.calls += 1
        self.release.wait(5)
        return self.inner.complete(request)


def test_cancel_a_queued_job_and_a_running_one(studio):
    from genem.studio.jobs import StudioLLM

    slow = SlowBackend()
    studio.studio.backend = lambda *a, **k: StudioLLM(slow)
    first = studio.post("/api/generate", json={"instruction": NOD_GREEN, "backend": "null"}).json()
    second = studio.post("/api/generate", json={"instruction": NOD_GREEN, "backend": "null"}).json()
    assert second["position"] == 2
    assert studio.post(f"/api/jobs/{second['job']}/cancel").json()["state"] == "cancelled"
    deadline = time.time() + 20
    while slow.calls == 0 and time.time() < deadline:
        time.sleep(0.05)
    assert studio.post(f"/api/jobs/{first['job']}/cancel").json()["state"] == "cancelling"
    slow.release.set()
    events = events_of(studio, first["job"])
    assert events[-1]["type"] == "cancelled"
    assert events_of(studio, second["job"])[-1]["type"] == "cancelled"
    assert not (studio.root / "ws" / first["behaviour"]).exists(), "a cancelled generation leaves no folder"
    assert not (studio.root / "ws" / second["behaviour"]).exists()


def test_compare_with_an_oracle(studio):
    bid, _ = generate(studio, "Nod your head.")
    r = studio.get(f"/api/behaviours/{bid}/compare?oracle=nod")
    assert r.status_code == 200, r.text
    assert r.json()["dtw"] is not None and r.json()["run"]["frames"]["t"]
    assert studio.get(f"/api/behaviours/{bid}/compare?oracle=../x").status_code == 422
    assert studio.get(f"/api/behaviours/{bid}/compare").status_code == 422
    other, _ = generate(studio)
    r = studio.get(f"/api/behaviours/{bid}/compare?other={other}")
    assert r.status_code == 200 and r.json()["dtw"] is not None and other in r.json()["title"]
    assert studio.get(f"/api/behaviours/{bid}/compare?other={bid}").json()["dtw"] == pytest.approx(0.0)
    quad, _ = generate(studio, "Nod your head.", robot="quadruped")
    assert studio.get(f"/api/behaviours/{bid}/compare?other={quad}").status_code == 422


# --- safe by default ---------------------------------------------------------------------------------------


def test_only_loopback_hosts_are_answered_by_default(studio):
    assert studio.get("/api/info").status_code == 200
    r = studio.get("/api/info", headers={"Host": "evil.example:8765"})
    assert r.status_code == 421
    assert is_loopback("127.0.0.1") and is_loopback("::1") and is_loopback("localhost")
    assert not is_loopback("0.0.0.0") and not is_loopback("192.168.1.4")


def test_cross_origin_writes_are_refused(studio):
    r = studio.post("/api/generate", json={"instruction": "Nod.", "backend": "null"},
                    headers={"Origin": "http://evil.example"})
    assert r.status_code == 403
    assert not list((studio.root / "ws").iterdir())


def test_bodies_are_validated_and_size_limited(studio):
    huge = {"instruction": "x" * (2 << 20), "backend": "null"}
    assert studio.post("/api/generate", json=huge).status_code == 413

    def chunks():  # no Content-Length: counted as it arrives
        yield b'{"instruction": "'
        for _ in range(40):
            yield b"x" * 65536
        yield b'"}'

    r = studio.post("/api/generate", content=chunks(), headers={"Content-Type": "application/json"})
    assert r.status_code == 413 and "larger than" in r.json()["detail"]
    assert studio.post("/api/generate", json={"instruction": "x" * 2001}).status_code == 422
    assert studio.post("/api/generate", json={"instruction": "Nod.", "robot": "r2d2"}).status_code == 422
    assert studio.post("/api/generate", json={"instruction": "Nod.", "scenario": "../../etc"}).status_code == 422
    assert studio.post("/api/generate", json={"instruction": "Nod.", "bogus": 1}).status_code == 422
    assert studio.post("/api/generate", content=b"{not json", headers={"Content-Type": "application/json"}
                       ).status_code == 422
    for bid in ("..", ".hidden", "a/b", "x" * 200):
        assert studio.get(f"/api/behaviours/{bid}").status_code == 404, bid


def test_a_token_is_checked_on_every_request(tmp_path):
    app = create_app(tmp_path / "ws", tmp_path / "lib", token="s3cret", loopback_only=False)
    with TestClient(app, base_url="http://studio.lan:8765") as client:
        for path in ("/", "/api/info", "/static/app.js", "/api/behaviours"):
            assert client.get(path).status_code == 401, path
        assert client.get("/api/info", headers={"Authorization": "Bearer wrong"}).status_code == 401
        assert client.get("/api/info", headers={"Authorization": "Bearer s3cret"}).status_code == 200
        r = client.get("/?token=s3cret")
        assert r.status_code == 200 and "genem_studio_token_8765=s3cret" in r.headers["set-cookie"]
        assert "HttpOnly" in r.headers["set-cookie"]
        assert client.get("/api/info").status_code == 200  # the cookie now carries it


def test_the_studio_command_generates_a_token_for_other_hosts(tmp_path, monkeypatch):
    from typer.testing import CliRunner

    import genem.studio.server as server
    from genem.cli import app

    started = []

    class FakeServer:
        def __init__(self, app_, host, port):
            started.append((app_, host, port))

        def run(self):
            pass

    monkeypatch.setattr(server, "make_server", FakeServer)
    result = CliRunner().invoke(app, ["studio", "--host", "0.0.0.0", "--port", "9999", "--workspace",
                                      str(tmp_path / "ws")])
    assert result.exit_code == 0, result.output
    assert "?token=" in result.output and "every request needs the token" in result.output
    guarded, host, port = started[0]
    assert (host, port) == ("0.0.0.0", 9999) and guarded.token and not guarded.loopback_only
    result = CliRunner().invoke(app, ["studio", "--workspace", str(tmp_path / "ws2")])
    assert result.exit_code == 0 and "http://127.0.0.1:8765/" in result.output and "token" not in result.output
    assert started[1][0].token is None and started[1][0].loopback_only


def test_the_quadruped_scene_has_its_legs_and_the_people(studio):
    bid, events = generate(studio, "When a person walks by, wave at them with a front leg", robot="quadruped",
                           scenario="walk_by")
    assert events[-1]["type"] == "done", events[-1]
    run = studio.get(f"/api/behaviours/{bid}").json()["run"]
    names = {b["name"] for b in run["geometry"]["bodies"]}
    assert {"robot", "thigh_fl", "shin_hr", "person0"} <= names
    assert run["geometry"]["people"] == ["person0"] and len(run["trajectory"]["people"]) == 1
    moving = run["frames"]["bodies"]
    assert len(run["frames"]["pos"][0]) == 3 * len(moving) and len(run["frames"]["quat"][0]) == 4 * len(moving)
    person = moving.index(next(b["id"] for b in run["geometry"]["bodies"] if b["name"] == "person0"))
    first, last = run["frames"]["pos"][0], run["frames"]["pos"][-1]
    assert abs(last[3 * person + 1] - first[3 * person + 1]) > 1.0, "the person walks by, across the robot's view"


def test_two_clients_tuning_one_behaviour_at_once_keep_both_rounds(studio):
    bid, _ = generate(studio)
    results = []

    def tune(name, value):
        results.append(studio.post(f"/api/behaviours/{bid}/tune", json={"params": {name: value}}).status_code)

    threads = [threading.Thread(target=tune, args=a) for a in (("nod_times", 3), ("blink_light_times", 4))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results == [200, 200]
    rec = Behaviour.load_record(studio.root / "ws" / bid / "behaviour.json")
    assert [r.kind for r in rec.rounds] == ["generate", "tune", "tune"]
    code = (studio.root / "ws" / bid / "program.py").read_text()
    assert "nod_times: int = 3" in code and "blink_light_times: int = 4" in code


def test_an_opened_behaviour_shows_what_its_agents_said(studio):
    r = studio.post("/api/generate", json={"instruction": "Nod your head.", "backend": "replay",
                                           "replay": "mobile_nod_modular.json"})
    events_of(studio, r.json()["job"])
    stages = studio.get(f"/api/behaviours/{r.json()['behaviour']}?run=false").json()["behaviour"]["stages"]
    assert [s["stage"] for s in stages] == ["grounding", "instruction", "procedure", "code"]
    assert stages[1]["text"] and stages[3]["code"]
