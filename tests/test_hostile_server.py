"""A misbehaving OpenAI-compatible server on 127.0.0.1 (a thread of this process): one that drips a byte at a time,
answers 200 with garbage, with invalid UTF-8 or with JSON that is no completion, answers hugely, rate-limits and
then fails forever, or never answers. Each ends in one clear line naming the server (or a cut answer) within the
configured deadline; ``genem generate`` exits non-zero and leaves either nothing or a whole record
(behaviour.json with the error, and its manifest), never half a folder.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

import pytest

pytest.importorskip("openai")

from genem.llm.base import LLMError, LLMRequest, Message, begin_stage, end_stage  # noqa: E402
from genem.llm.openai_backend import MAX_ANSWER_CHARS, OpenAIBackend  # noqa: E402

DEADLINE_S = 1.5


def completion(text: str) -> bytes:
    return json.dumps({"id": "c", "object": "chat.completion", "created": 0, "model": "m",
                       "choices": [{"index": 0, "finish_reason": "stop",
                                    "message": {"role": "assistant", "content": text}}]}).encode()


class Hostile:
    """A server whose chat-completions endpoint misbehaves as ``mode`` says; /v1/models is well-behaved."""

    def __init__(self, mode: str):
        self.mode = mode
        self.stop = threading.Event()
        self.posts = 0
        server = self

        class Handler(BaseHTTPRequestHandler):
            protocol_version = "HTTP/1.1"

            def log_message(self, *a):
                pass

            def send(self, status: int, body: bytes, ctype: str = "application/json", length: int | None = None):
                self.send_response(status)
                self.send_header("content-type", ctype)
                self.send_header("content-length", str(len(body) if length is None else length))
                self.end_headers()
                self.wfile.write(body)
                self.wfile.flush()

            def do_GET(self):
                self.send(200, json.dumps({"object": "list", "data": [{"id": "m", "object": "model"}]}).encode())

            def do_POST(self):
                self.rfile.read(int(self.headers.get("content-length", 0)))
                server.posts += 1
                mode = server.mode
                if mode == "drip":  # every read is within the read timeout; the answer never ends
                    self.send(200, b"", length=100_000)
                    while not server.stop.wait(0.3):
                        try:
                            self.wfile.write(b" ")
                            self.wfile.flush()
                        except OSError:
                            return
                elif mode == "hang":
                    server.stop.wait(60)
                elif mode == "garbage":
                    self.send(200, b"<html><body>hello</body></html>", ctype="application/json")
                elif mode == "html":
                    self.send(200, b"<html><body>hello</body></html>", ctype="text/html")
                elif mode == "not_a_completion":
                    self.send(200, b'{"hello": ["world"]}')
                elif mode == "json_list":
                    self.send(200, b"[1, 2, 3]")
                elif mode == "invalid_utf8":
                    self.send(200, b'{"choices": [{"message": {"content": "\xff\xfe\xfa"}}]}')
                elif mode == "huge":
                    self.send(200, completion("x" * 2_000_000))
                elif mode == "429_then_500":
                    if server.posts == 1:
                        self.send(429, b'{"error": {"message": "slow down"}}')
                    else:
                        self.send(500, b'{"error": {"message": "internal trouble"}}')
                elif mode == "retry_after_forever":
                    self.send_response(429)
                    self.send_header("retry-after", "30")
                    self.send_header("content-type", "application/json")
                    body = b'{"error": {"message": "come back later"}}'
                    self.send_header("content-length", str(len(body)))
                    self.end_headers()
                    self.wfile.write(body)
                else:
                    raise AssertionError(mode)

        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.httpd.daemon_threads = True
        self.url = f"http://127.0.0.1:{self.httpd.server_address[1]}/v1"
        threading.Thread(target=self.httpd.serve_forever, daemon=True).start()

    def close(self):
        self.stop.set()
        self.httpd.shutdown()
        self.httpd.server_close()


@pytest.fixture
def hostile():
    made = []

    def make(mode: str) -> Hostile:
        made.append(Hostile(mode))
        return made[-1]

    yield make
    for h in made:
        h.close()


def ask() -> LLMRequest:
    return LLMRequest(agent="instruction", messages=[Message(role="user", content="hi")], max_tokens=12)


FAILING = {  # mode -> what the one line says
    "drip": "took longer than 1.5 s",
    "hang": "took longer than 1.5 s",
    "garbage": "not an OpenAI-compatible response",
    "html": "not an OpenAI-compatible response",
    "not_a_completion": "server at",
    "json_list": "server at",
    "invalid_utf8": "not an OpenAI-compatible response",
    "429_then_500": "500",
    "retry_after_forever": "429",
}


@pytest.mark.parametrize("mode", sorted(FAILING))
def test_the_backend_ends_a_misbehaving_server_with_one_line_in_time(hostile, mode):
    server = hostile(mode)
    backend = OpenAIBackend(model="m", base_url=server.url, timeout=5.0, deadline=DEADLINE_S, max_retries=3)
    started = time.monotonic()
    with pytest.raises(LLMError) as e:
        backend.complete(ask())
    took = time.monotonic() - started
    message = str(e.value)
    assert FAILING[mode] in message and server.url in message and "\n" not in message, message
    assert took < DEADLINE_S + 1.0, took


def test_429_then_500_names_the_status_and_the_attempts(hostile):
    server = hostile("429_then_500")
    backend = OpenAIBackend(model="m", base_url=server.url, deadline=30.0, max_retries=2)
    with pytest.raises(LLMError, match=r"server returned 500 .*after 3 attempts: internal trouble"):
        backend.complete(ask())
    assert server.posts == 3


def test_a_long_retry_after_is_not_waited_past_the_deadline(hostile):
    server = hostile("retry_after_forever")
    backend = OpenAIBackend(model="m", base_url=server.url, deadline=DEADLINE_S, max_retries=5)
    started = time.monotonic()
    with pytest.raises(LLMError, match=r"gave no answer in 1 attempt .* another would pass the 1.5 s request "
                                       r"deadline; the last answer: server at .* is rate limiting \(429\)"):
        backend.complete(ask())
    assert time.monotonic() - started < 1.0 and server.posts == 1


def test_a_huge_answer_is_cut(hostile):
    server = hostile("huge")
    response = OpenAIBackend(model="m", base_url=server.url, deadline=10.0, max_retries=0).complete(ask())
    assert len(response.text) == MAX_ANSWER_CHARS and response.finish_reason == "length"


def test_the_stage_deadline_cuts_a_request_and_stops_the_next(hostile):
    """GENEM_STAGE_DEADLINE: what is left of the stage bounds a request even when the request's own deadline is
    longer, and no request starts once the stage's time is up."""
    from genem.llm.base import check_stage

    server = hostile("hang")
    backend = OpenAIBackend(model="m", base_url=server.url, deadline=60.0, max_retries=0)
    begin_stage("code", 1.0)
    try:
        started = time.monotonic()
        with pytest.raises(LLMError, match=r"the code stage ran out of its 1 s \(GENEM_STAGE_DEADLINE\)"):
            backend.complete(ask())
        assert time.monotonic() - started < 2.0
        with pytest.raises(LLMError, match=r"the code stage took longer than 1 s"):
            check_stage()
    finally:
        end_stage()
    check_stage()  # outside a stage: no deadline


def _generate(url: str, out: Path, tmp_path: Path, **env) -> subprocess.CompletedProcess:
    environment = {**os.environ, "GENEM_REQUEST_DEADLINE": str(DEADLINE_S), "GENEM_CONFIG": str(tmp_path / "none"),
                   "GENEM_HOME": str(tmp_path / "home"), **env}
    for var in ("OPENAI_BASE_URL", "OPENAI_API_KEY", "GENEM_MODEL", "GENEM_REMOTE_MODEL", "GENEM_BASE_URL"):
        environment.pop(var, None)
    return subprocess.run([sys.executable, "-m", "genem.cli", "generate", "Nod your head", "--backend", "openai",
                           "--base-url", url, "--model", "m", "--out", str(out)],
                          capture_output=True, text=True, timeout=120, env=environment)


def _whole_record_or_nothing(out: Path, printed: str) -> None:
    if not out.exists():
        return
    assert sorted(p.name for p in out.iterdir()) == [".genem.json", "behaviour.json"]
    record = json.loads((out / "behaviour.json").read_text(encoding="utf-8"))
    last = record["rounds"][-1]
    assert last["error"] and last["error"] in printed
    assert json.loads((out / ".genem.json").read_text(encoding="utf-8"))


@pytest.mark.parametrize("mode", ["drip", "garbage", "invalid_utf8", "huge", "429_then_500", "hang"])
def test_generate_against_a_misbehaving_server_fails_in_one_line_in_time(hostile, mode, tmp_path):
    server = hostile(mode)
    out = tmp_path / "out"
    started = time.monotonic()
    r = _generate(server.url, out, tmp_path)
    took = time.monotonic() - started
    assert r.returncode != 0, r.stdout + r.stderr
    assert "Traceback" not in r.stderr + r.stdout
    errors = [line for line in r.stderr.splitlines() if line.startswith("error:")]
    assert len(errors) == 1, r.stderr
    if mode != "huge":  # a huge answer is cut and used: what fails is the program made of it
        assert server.url in errors[0], errors[0]
    _whole_record_or_nothing(out, r.stderr.replace("\n", " "))
    assert took < 45.0, took  # the interpreter's start and imports, then at most a few deadlines


def test_generate_keeps_to_the_stage_deadline(hostile, tmp_path):
    server = hostile("hang")
    out = tmp_path / "out"
    r = _generate(server.url, out, tmp_path, GENEM_REQUEST_DEADLINE="60", GENEM_STAGE_DEADLINE="1")
    assert r.returncode == 1
    assert "the instruction stage ran out of its 1 s (GENEM_STAGE_DEADLINE)" in r.stderr.replace("\n", " ")
    _whole_record_or_nothing(out, r.stderr.replace("\n", " "))


def test_a_bad_stage_deadline_is_one_clear_error(tmp_path):
    r = _generate("http://127.0.0.1:9/v1", tmp_path / "out", tmp_path, GENEM_STAGE_DEADLINE="nan")
    assert r.returncode == 2 and "stage_deadline" in r.stderr and not (tmp_path / "out").exists()


def test_the_stage_deadline_holds_for_every_backend(monkeypatch):
    """Between requests the stage's clock is checked whatever the backend: a slow model that keeps answering
    unusably is not asked again once the stage's time is up, and the round ends saying so."""
    from genem.llm.base import LLMResponse
    from genem.pipeline.session import Session

    class Slow:
        name, model = "slow", "slow-1"
        requests = 0

        def complete(self, request):
            Slow.requests += 1
            time.sleep(0.6)
            return LLMResponse(text="nonsense", backend=self.name, model=self.model)

    monkeypatch.setenv("GENEM_STAGE_DEADLINE", "0.5")
    monkeypatch.setenv("GENEM_RETRIEVAL", "bm25")  # (the semantic index would take its time to build)
    behaviour = Session("mobile", Slow(), strategy="write").generate("Nod your head")
    assert Slow.requests == 1
    assert "the instruction stage took longer than 0.5 s (GENEM_STAGE_DEADLINE)" in behaviour.error
    from genem.llm.base import stage_time_left

    assert stage_time_left() is None  # the clock ends with the generation


def test_config_show_has_the_stage_deadline(tmp_path):
    env = {**os.environ, "GENEM_CONFIG": str(tmp_path / "none"), "GENEM_STAGE_DEADLINE": "42"}
    r = subprocess.run([sys.executable, "-m", "genem.cli", "config", "show", "--json"], capture_output=True,
                       text=True, timeout=60, env=env)
    shown = json.loads(r.stdout)
    assert shown["settings"]["stage_deadline"] == 42 and shown["sources"]["stage_deadline"] == "GENEM_STAGE_DEADLINE"
