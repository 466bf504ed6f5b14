"""GenEM Studio: a FastAPI server over the Python API (genem.api, genem.pipeline.behaviour, genem.skills) and a
browser UI served from the package (genem/studio/static, three.js vendored at a fixed version).

Safe by default: it binds 127.0.0.1 and then answers only requests whose Host is a loopback name (a web page
elsewhere cannot reach it through DNS rebinding) and refuses cross-origin writes; any other host needs a token
(given, or generated and printed), checked on every request. Request bodies are validated (pydantic) and
limited in size; programs run in the same checked, isolated sandbox as the CLI's.
"""

from __future__ import annotations

import asyncio
import hmac
import ipaddress
import json
import os
import re
import secrets
import tempfile
import time
from importlib import resources
from pathlib import Path
from typing import Annotated, Any, Literal, Optional, Union

from fastapi import FastAPI, HTTPException, Query, Request
from fastapi.responses import FileResponse, JSONResponse, Response
from fastapi.staticfiles import StaticFiles
from pydantic import AfterValidator, BaseModel, ConfigDict, Field, StrictBool, StrictFloat, StrictInt, StringConstraints

from genem.studio.jobs import Job, JobQueue, StudioLLM
from genem.studio.workspace import ID_PATTERN, Busy, NotFound, Workspace

MAX_BODY_BYTES = 1 << 20  # a JSON request body (a program is at most 200 KB)
MAX_IMPORT_BYTES = 4 << 20  # a skill zip to import (the library checks 1 MB per file inside)
MAX_INSTRUCTION_CHARS = 2000
MAX_PROGRAM_CHARS = 200_000
TOKEN_COOKIE = "genem_studio_token"
LOOPBACK_NAMES = ("127.0.0.1", "localhost", "::1", "[::1]")
STATIC = Path(str(resources.files("genem.studio").joinpath("static")))

Name = Annotated[str, StringConstraints(pattern=r"^[A-Za-z_][A-Za-z0-9_]{0,63}$")]
FileName = Annotated[str, StringConstraints(pattern=r"^[A-Za-z0-9][A-Za-z0-9._-]{0,120}\.json$")]
ScenarioName = Annotated[str, StringConstraints(pattern=r"^[A-Za-z0-9_-]{1,64}$")]
Number = Union[StrictBool, Annotated[StrictInt, Field(ge=-10**9, le=10**9)],
               Annotated[StrictFloat, Field(allow_inf_nan=False, ge=-1e9, le=1e9)],
               Annotated[str, StringConstraints(max_length=200)]]
Backend = Literal["local", "openai", "replay", "null"]


def _known_robot(name: str) -> str:
    """A robot of genem.robots.ROBOTS (imported here, not at start-up, as the other heavy modules are)."""
    from genem.robots import ROBOTS

    if name not in ROBOTS:
        raise ValueError(f"unknown robot {name!r}; choose one of: {', '.join(ROBOTS)}")
    return name


RobotName = Annotated[str, StringConstraints(max_length=40), AfterValidator(_known_robot)]


class Body(BaseModel):
    model_config = ConfigDict(extra="forbid")


class GenerateBody(Body):
    instruction: str = Field(min_length=1, max_length=MAX_INSTRUCTION_CHARS)
    robot: RobotName = "mobile"
    scenario: Optional[ScenarioName] = None
    backend: Optional[Backend] = None
    model: Optional[Annotated[str, StringConstraints(max_length=200)]] = None  # a server's model name (openai)
    mode: Literal["modular", "end-to-end"] = "modular"
    strategy: Optional[Literal["both", "adapt", "compose", "write"]] = None
    samples: int = Field(1, ge=1, le=5)
    seed: int = Field(0, ge=0, le=2**31 - 1)
    replay: Optional[FileName] = None  # a transcript in the server's --replay-dir


class FeedbackBody(Body):
    text: str = Field(min_length=1, max_length=MAX_INSTRUCTION_CHARS)
    backend: Optional[Backend] = None
    model: Optional[Annotated[str, StringConstraints(max_length=200)]] = None
    replay: Optional[FileName] = None
    seed: Optional[int] = Field(None, ge=0, le=2**31 - 1)


class TuneBody(Body):
    params: dict[Name, Number] = Field(min_length=1, max_length=64)
    commit: bool = True  # False: a preview (run and shown, not kept)


class EditBody(Body):
    code: str = Field(min_length=1, max_length=MAX_PROGRAM_CHARS)
    note: Optional[Annotated[str, StringConstraints(max_length=200)]] = None


class SkillBody(Body):
    name: Name


class RenameBody(Body):
    new: Name


# --- the guard: hosts, token, origins, sizes --------------------------------------------------------------


def is_loopback(host: str) -> bool:
    if host in LOOPBACK_NAMES:
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


def _host_name(header: str) -> str:
    header = header.strip().lower()
    if header.startswith("["):
        return header[:header.find("]") + 1] if "]" in header else header
    return header.rsplit(":", 1)[0] if header.count(":") == 1 else header


class Guard:
    """ASGI middleware in front of everything (the API, the page, the static files)."""

    def __init__(self, app, token: str | None, loopback_only: bool):
        self.app = app
        self.token = token
        self.loopback_only = loopback_only

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        headers = {k.decode("latin-1").lower(): v.decode("latin-1") for k, v in scope.get("headers", [])}
        host = headers.get("host", "")
        if self.loopback_only and not is_loopback(_host_name(host)):
            return await _refuse(send, 421, f"this studio answers requests for 127.0.0.1 or localhost only, not "
                                            f"{host[:80]!r} (start it with --host and --token to serve others)")
        set_cookie = None
        if self.token is not None:
            cookie = _cookie_name(scope)
            given = _token_of(scope, headers, cookie)
            if given is None or not hmac.compare_digest(given.encode(), self.token.encode()):
                return await _refuse(send, 401, "a token is needed: open the address the studio printed "
                                                "(…/?token=…), or send Authorization: Bearer TOKEN")
            if _query(scope).get("token"):
                set_cookie = (f"{cookie}={self.token}; Path=/; HttpOnly; SameSite=Strict").encode()
        method = scope.get("method", "GET")
        if method not in ("GET", "HEAD", "OPTIONS"):
            origin = headers.get("origin")
            if origin and origin != "null":
                netloc = origin.split("://", 1)[-1]
                if netloc.lower() != host.lower():
                    return await _refuse(send, 403, f"cross-origin request from {origin[:80]!r} refused")
            elif origin == "null":
                return await _refuse(send, 403, "cross-origin request refused")
        limit = MAX_IMPORT_BYTES if scope.get("path") == "/api/skills/import" else MAX_BODY_BYTES
        length = headers.get("content-length")
        if length is not None:
            try:
                if int(length) > limit:
                    return await _refuse(send, 413, f"the request body is {length} bytes; at most {limit}")
            except ValueError:
                return await _refuse(send, 400, "bad Content-Length")
        seen = 0
        too_large = False  # a body sent without its length grew past the limit: its answer is a 413, whatever
        refused = False    # the app makes of the cut body

        async def limited_receive():
            nonlocal seen, too_large
            message = await receive()
            if message["type"] == "http.request":
                seen += len(message.get("body", b""))
                if seen > limit:
                    too_large = True
                    raise _TooLarge()
            return message

        async def guarded_send(message):
            nonlocal refused
            if too_large:
                if not refused:
                    refused = True
                    await _refuse(send, 413, f"the request body is larger than {limit} bytes")
                return
            if set_cookie and message["type"] == "http.response.start":
                message = dict(message, headers=[*message.get("headers", []), (b"set-cookie", set_cookie)])
            await send(message)

        try:
            await self.app(scope, limited_receive, guarded_send)
        except _TooLarge:
            if not refused:
                await _refuse(send, 413, f"the request body is larger than {limit} bytes")


class _TooLarge(Exception):
    pass


def _query(scope) -> dict[str, str]:
    from urllib.parse import parse_qs

    q = parse_qs(scope.get("query_string", b"").decode("latin-1"))
    return {k: v[0] for k, v in q.items() if v}


def _cookie_name(scope) -> str:
    """One cookie per port: two studios on one host keep their own tokens."""
    server = scope.get("server") or (None, None)
    return f"{TOKEN_COOKIE}_{server[1]}" if server[1] else TOKEN_COOKIE


def _token_of(scope, headers: dict[str, str], cookie_name: str = TOKEN_COOKIE) -> str | None:
    auth = headers.get("authorization", "")
    if auth.lower().startswith("bearer "):
        return auth[7:].strip()
    if headers.get("x-genem-token"):
        return headers["x-genem-token"].strip()
    cookie = headers.get("cookie", "")
    for part in cookie.split(";"):
        key, _, value = part.strip().partition("=")
        if key == cookie_name:
            return value
    return _query(scope).get("token")


async def _refuse(send, status: int, message: str) -> None:
    body = json.dumps({"detail": message}).encode()
    await send({"type": "http.response.start", "status": status,
                "headers": [(b"content-type", b"application/json"), (b"content-length", str(len(body)).encode())]})
    await send({"type": "http.response.body", "body": body})


# --- the studio -----------------------------------------------------------------------------------------


class Studio:
    """The state behind the API: the workspace, the library, the job queue and the engines."""

    def __init__(self, workspace: Path, library: Path | None = None, replay_dir: Path | None = None):
        self.workspace = Workspace(workspace)
        self.library_path = Path(library) if library is not None else None
        self.replay_dir = Path(replay_dir).resolve() if replay_dir is not None else None
        self.jobs = JobQueue()
        self._backends: dict[tuple, StudioLLM] = {}
        self._engines: dict[tuple, Any] = {}
        self.library_changes = 0

    # --- the library ---------------------------------------------------------------------------------------

    def library(self, required: bool = False):
        """The learned-skill library; None (or, ``required``, SkillError) if it cannot be opened."""
        from genem.skills import SkillError, SkillLibrary

        try:
            return SkillLibrary(self.library_path)
        except (SkillError, OSError) as e:
            if required:
                raise SkillError(str(e)) from None
            return None

    def library_state(self) -> tuple:
        lib = self.library()
        if lib is None:
            return (self.library_changes, None)
        stamps = []
        for suffix in ("", "-wal"):
            try:
                st = Path(str(lib.path) + suffix).stat()
                stamps.append((st.st_mtime_ns, st.st_size))
            except OSError:
                stamps.append(None)
        return (self.library_changes, tuple(stamps))

    # --- engines (used on the job thread only) --------------------------------------------------------------

    def replay_path(self, name: str | None) -> Path:
        if self.replay_dir is None:
            raise ValueError("the replay backend needs the studio started with --replay-dir DIR")
        if not name:
            raise ValueError("the replay backend needs a transcript: give replay, a file in the replay folder")
        path = (self.replay_dir / name).resolve()
        if path.parent != self.replay_dir or not path.is_file():
            raise ValueError(f"no transcript {name!r} in the replay folder")
        return path

    def backend(self, backend: str, model: str | None, base_url: str | None, replay: str | None) -> StudioLLM:
        from genem.llm import make_backend

        if backend == "replay":  # a transcript is played once: a fresh backend for every job
            return StudioLLM(make_backend("replay", replay=self.replay_path(replay)))
        key = (backend, model, base_url)
        if key not in self._backends:
            self._backends[key] = StudioLLM(make_backend(backend, model=model, base_url=base_url))
        return self._backends[key]

    def engine(self, robot: str, backend: str, model: str | None, base_url: str | None, mode: str,
               strategy: str | None, samples: int = 1, replay: str | None = None):
        from genem.api import GenEM, default_strategy

        llm = self.backend(backend, model, base_url, replay)
        strategy = strategy or default_strategy(backend)
        key = (robot, backend, model, base_url, mode, strategy, samples, self.library_state())
        if backend == "replay":
            return GenEM(robot, backend=llm, mode=mode, strategy=strategy, samples=samples,
                         library=self.library_path or True)
        if key not in self._engines:
            self._engines = {k: v for k, v in self._engines.items() if k[:7] != key[:7]}
            self._engines[key] = GenEM(robot, backend=llm, mode=mode, strategy=strategy, samples=samples,
                                       library=self.library_path or True)
        return self._engines[key]

    # --- jobs ------------------------------------------------------------------------------------------------

    def generate(self, body: GenerateBody) -> Job:
        from genem.config import load_config

        cfg = load_config().settings
        backend = body.backend or cfg.backend
        if backend == "replay":
            self.replay_path(body.replay)  # refused now, not in the queue
        model = body.model if backend == "openai" and body.model else cfg.model_for(backend)
        base_url = cfg.base_url if backend == "openai" else None
        strategy = body.strategy or cfg.strategy
        bid = self.workspace.reserve(body.instruction)

        def work(job: Job) -> dict:
            try:
                engine = self.engine(body.robot, backend, model, base_url, body.mode, strategy, body.samples,
                                     body.replay)
                engine.llm.job = job
                try:
                    behaviour = engine.generate(body.instruction, body.scenario, on_stage=_on_stage(job),
                                                seed=body.seed, on_start=_on_start(job))
                finally:
                    engine.llm.job = None
                job.check_cancel()
                if behaviour.record.last.error_kind == "input":  # refused instruction: nothing is written
                    raise ValueError(behaviour.error)
                with self.workspace.lock(bid, wait=None):
                    self.workspace.save(bid, behaviour)
            except BaseException:
                self.workspace.release(bid)
                raise
            return {"behaviour": bid, "ok": behaviour.ok, "ran": behaviour.ran, "missing": behaviour.missing,
                    "error": behaviour.error, "seconds": behaviour.record.last.seconds,
                    "backend": engine.llm.name, "model": engine.llm.model}

        return self.jobs.submit("generate", bid, body.instruction, work,
                                discard=lambda: self.workspace.release(bid))

    def feedback(self, bid: str, body: FeedbackBody) -> Job:
        from genem.api import default_strategy

        rec, _ = self.workspace.load(bid, self.library())
        rec = rec.record
        backend = body.backend or rec.backend
        from genem.llm import BACKENDS

        if backend not in BACKENDS:
            raise ValueError(f"the behaviour was made with the backend {rec.backend[:60]!r}: choose a backend")
        if backend == "replay":
            self.replay_path(body.replay)
        same = body.backend is None or body.backend == rec.backend
        model = body.model if backend == "openai" and body.model else None
        if model is None and same and rec.model:
            model = rec.model if backend != "local" or Path(rec.model).is_file() else None
        if model is None and backend in ("local", "openai"):
            from genem.config import load_config

            model = load_config().settings.model_for(backend)
        from genem.config import load_config

        base_url = (rec.base_url if same else None) or (load_config().settings.base_url if backend == "openai"
                                                         else None)
        strategy = rec.strategy if same and rec.strategy else default_strategy(backend)

        def work(job: Job) -> dict:
            with self.workspace.lock(bid, wait=None):
                behaviour, _ = self.workspace.load(bid, self.library(), absorb_edits=True)
                before = behaviour.code
                engine = self.engine(rec.robot, backend, model, base_url, rec.mode, strategy, 1, body.replay)
                engine.llm.job = job
                job.emit("stage_start", stage="feedback", agent="feedback agent",
                         label="reading the feedback, revising")
                try:
                    seed = behaviour.record.seed if body.seed is None else body.seed
                    revised = engine.feedback(behaviour, body.text, seed=seed)
                    job.check_cancel()
                except BaseException:
                    self.workspace.forget(bid)  # the round in memory may be half made: read the folder again
                    raise
                finally:
                    engine.llm.job = None
                if revised.failed is not None:
                    raise ValueError(revised.failed.error)
                self.workspace.save(bid, revised)
            rnd = revised.record.last
            unchanged = rnd.ok and (rnd.code or "").strip() == (before or "").strip()
            from genem.studio.views import round_view

            return {"behaviour": bid, "ok": revised.ok, "ran": revised.ran, "missing": revised.missing,
                    "error": revised.error, "round": round_view(rnd), "changed": not unchanged}

        return self.jobs.submit("feedback", bid, body.text, work)


def _on_start(job: Job):
    from genem.studio.views import STAGE_AGENTS, STAGE_LABELS

    def start(stage: str) -> None:
        job.check_cancel()
        job.emit("stage_start", stage=stage, agent=STAGE_AGENTS.get(stage, stage),
                 label=STAGE_LABELS.get(stage, stage))
    return start


def _on_stage(job: Job):
    from genem.studio.views import stage_output

    def end(stage: str, rnd) -> None:
        job.emit("stage", **stage_output(stage, rnd))
        job.check_cancel()
    return end


# --- the app ----------------------------------------------------------------------------------------------


def create_app(workspace: str | Path, library: str | Path | None = None, *, token: str | None = None,
               loopback_only: bool = True, replay_dir: str | Path | None = None):
    """The studio as an ASGI app. ``loopback_only``: answer only requests addressed to a loopback name (the
    default, for a server bound to 127.0.0.1); ``token``: required on every request (header, cookie or
    ?token=)."""
    from genem.execution import ParameterRejected, ProgramRejected
    from genem.pipeline.behaviour import BehaviourError
    from genem.skills import SkillError

    from contextlib import asynccontextmanager

    studio = Studio(Path(workspace), Path(library) if library else None, Path(replay_dir) if replay_dir else None)

    @asynccontextmanager
    async def lifespan(app):
        yield
        studio.jobs.close()

    app = FastAPI(title="GenEM Studio", docs_url=None, redoc_url=None, openapi_url=None, lifespan=lifespan)
    app.state.studio = studio

    @app.exception_handler(NotFound)
    async def _not_found(request, exc):
        return JSONResponse({"detail": str(exc.args[0]) if exc.args else "not found"}, status_code=404)

    @app.exception_handler(Busy)
    async def _busy(request, exc):
        return JSONResponse({"detail": str(exc)}, status_code=409)

    def fail(status: int, message: str, **extra):
        raise HTTPException(status_code=status, detail={"message": message, **extra} if extra else message)

    def check_id(bid: str) -> str:
        if not re.match(ID_PATTERN, bid):
            raise NotFound(f"{bid[:40]!r} is not a behaviour id")
        return bid

    def view(bid: str, behaviour=None, hand_edit=None, with_run: bool = True) -> dict:
        from genem.studio.views import behaviour_view, run_view

        ws = studio.workspace
        if behaviour is None:
            try:
                behaviour, hand_edit = ws.load(bid, studio.library())
            except BehaviourError as e:
                fail(422, str(e).splitlines()[0])
        out = {"behaviour": behaviour_view(bid, behaviour, ws.folder(bid), hand_edit, ws.busy(bid))}
        if with_run:
            out["run"] = run_view(behaviour.result, behaviour.code)
        return out

    def answer(data: dict) -> JSONResponse:
        """Encoded as it is: FastAPI's encoder would walk every number of the poses (tens of ms)."""
        return JSONResponse(data)

    # --- the page ---------------------------------------------------------------------------------------

    @app.get("/", include_in_schema=False)
    def index():
        return FileResponse(STATIC / "index.html", headers={"Cache-Control": "no-cache"})

    app.mount("/static", StaticFiles(directory=STATIC), name="static")

    # --- what there is ----------------------------------------------------------------------------------

    @app.get("/api/info")
    def info():
        from importlib.metadata import PackageNotFoundError, version

        from genem.config import load_config
        from genem.oracle import BEHAVIOURS
        from genem.robots import ROBOTS
        from genem.sim.scenarios import SCENARIOS

        try:
            ver = version("genem")
        except PackageNotFoundError:  # pragma: no cover
            ver = "?"
        cfg = load_config().settings
        replays = sorted(p.name for p in studio.replay_dir.glob("*.json")) if studio.replay_dir else []
        lib = studio.library()
        return {"version": ver, "workspace": str(studio.workspace.root),
                "library": str(lib.home) if lib else None,
                "robots": [{"name": k, "summary": c.description.summary,
                            "skills": [s.name for s in c.description.skills]} for k, c in ROBOTS.items()],
                "scenarios": [{"name": s.name, "summary": s.summary, "people": len(s.people),
                               "walls": len(s.walls)} for s in SCENARIOS.values()],
                "backends": [{"name": "local", "note": "the embedded SmolLM2 model (in process)"},
                             {"name": "openai", "note": f"an OpenAI-compatible server "
                                                        f"({cfg.base_url or 'GENEM_BASE_URL / OPENAI_BASE_URL'})"},
                             {"name": "null", "note": "no model: the benchmarks' baseline (composes from the "
                                                      "instruction's clauses)"}]
                            + ([{"name": "replay", "note": "recorded transcripts", "transcripts": replays}]
                               if studio.replay_dir else []),
                "default_backend": cfg.backend,
                "oracles": [{"name": n, "scenario": i["scenario"], "instruction": i["instruction"]}
                            for n, i in BEHAVIOURS.items()],
                "limits": {"instruction": MAX_INSTRUCTION_CHARS, "program": MAX_PROGRAM_CHARS,
                           "body": MAX_BODY_BYTES}}

    @app.get("/api/robots/{name}")
    def robot(name: str):
        from genem.robots import ROBOTS, load_robot

        if name not in ROBOTS:
            fail(404, f"unknown robot {name[:40]!r}")
        d = load_robot(name)
        return {"name": name, "summary": d.summary, "api": d.api_listing(),
                "joints": [{"name": j.name, "unit": j.unit, "min": j.min, "max": j.max, "doc": j.doc}
                           for j in d.joints]}

    @app.get("/api/scenarios/{name}")
    def scenario(name: str):
        from dataclasses import asdict

        from genem.sim.scenarios import SCENARIOS

        if name not in SCENARIOS:
            fail(404, f"unknown scenario {name[:40]!r}")
        return asdict(SCENARIOS[name])

    # --- behaviours -------------------------------------------------------------------------------------

    @app.get("/api/behaviours")
    def behaviours():
        return {"workspace": str(studio.workspace.root), "behaviours": studio.workspace.list()}

    @app.get("/api/behaviours/{bid}")
    def behaviour(bid: str, run: bool = True):
        return answer(view(check_id(bid), with_run=run))

    @app.post("/api/behaviours/{bid}/tune")
    def tune(bid: str, body: TuneBody):
        from genem.studio.views import preview, run_view

        check_id(bid)
        ws = studio.workspace
        if not body.commit:
            started = time.perf_counter()
            behaviour, _ = ws.load(bid, studio.library())
            try:
                code, result = preview(behaviour, body.params)
            except ParameterRejected as e:
                fail(422, "; ".join(err.message for err in e.errors))
            except BehaviourError as e:
                fail(409, str(e))
            simulated = time.perf_counter() - started
            run = run_view(result, code)
            return JSONResponse({"preview": True, "run": run, "simulate_seconds": round(simulated, 4),
                                 "seconds": round(time.perf_counter() - started, 4)})
        with ws.lock(bid):
            try:
                behaviour, _ = ws.load(bid, studio.library(), absorb_edits=True)
                behaviour.tune(body.params)
            except ParameterRejected as e:
                fail(422, "; ".join(err.message for err in e.errors))
            except ProgramRejected as e:
                fail(422, f"program.py was edited by hand and does not pass the checks: {e}")
            except BehaviourError as e:
                fail(409, str(e))
            ws.save(bid, behaviour)
            return answer(view(bid, behaviour))

    @app.post("/api/behaviours/{bid}/undo")
    def undo(bid: str):
        check_id(bid)
        ws = studio.workspace
        with ws.lock(bid):
            try:
                behaviour, _ = ws.load(bid, studio.library(), absorb_edits=True)
                taken = behaviour.undo()
            except ProgramRejected as e:
                fail(422, f"program.py was edited by hand and does not pass the checks: {e}")
            except BehaviourError as e:
                fail(409, str(e))
            ws.save(bid, behaviour)
            return answer(dict(view(bid, behaviour), undid={"index": taken.index, "kind": taken.kind,
                                                            "text": taken.text}))

    @app.post("/api/behaviours/{bid}/edit")
    def edit(bid: str, body: EditBody):
        check_id(bid)
        ws = studio.workspace
        with ws.lock(bid):
            try:
                behaviour, _ = ws.load(bid, studio.library(), absorb_edits=True)
                behaviour.edit(body.code, note=body.note or "program edited in the studio")
            except ProgramRejected as e:
                fail(422, "the program does not pass the checks; nothing was changed",
                     errors=[{"line": x.line, "code": x.code, "message": x.message} for x in e.errors])
            except BehaviourError as e:
                fail(409, str(e))
            ws.save(bid, behaviour)
            return answer(view(bid, behaviour))

    @app.post("/api/behaviours/{bid}/feedback")
    def feedback(bid: str, body: FeedbackBody):
        check_id(bid)
        try:
            job = studio.feedback(bid, body)
        except (ValueError, BehaviourError) as e:
            fail(422, str(e).splitlines()[0])
        return {"job": job.id, "behaviour": bid, "position": studio.jobs.position(job)}

    @app.post("/api/behaviours/{bid}/skill")
    def save_skill(bid: str, body: SkillBody):
        check_id(bid)
        ws = studio.workspace
        from genem.pipeline.behaviour import current_round

        with ws.lock(bid):
            try:
                behaviour, _ = ws.load(bid, studio.library(), absorb_edits=True)
            except ProgramRejected as e:
                fail(422, f"program.py was edited by hand and does not pass the checks: {e}")
            rec = behaviour.record
            current = current_round(rec)
            if current is None:
                fail(409, "the behaviour has no working program to save")
            try:
                skill = studio.library(required=True).save(
                    body.name, current.code, rec.robot, instruction=rec.instruction,
                    feedback=[r.text for r in rec.rounds if r.kind == "feedback" and r.ok])
            except SkillError as e:
                fail(422, str(e))
        studio.library_changes += 1
        return {"skill": skill.model_dump()}

    # --- generating: the queue ---------------------------------------------------------------------------

    @app.post("/api/generate")
    def generate(body: GenerateBody):
        from genem.sim.scenarios import SCENARIOS

        if body.scenario is not None and body.scenario not in SCENARIOS:
            fail(422, f"unknown scenario {body.scenario!r}; choose one of: {', '.join(SCENARIOS)}")
        if not body.instruction.strip():
            fail(422, "the instruction is empty")
        try:
            job = studio.generate(body)
        except ValueError as e:
            fail(422, str(e))
        return {"job": job.id, "behaviour": job.behaviour, "position": studio.jobs.position(job)}

    @app.get("/api/jobs")
    def jobs():
        return {"queue": studio.jobs.queue()}

    def job_of(job_id: str) -> Job:
        job = studio.jobs.jobs.get(job_id)
        if job is None:
            fail(404, f"no job {job_id[:40]!r}")
        return job

    @app.get("/api/jobs/{job_id}")
    def job(job_id: str):
        j = job_of(job_id)
        return dict(j.snapshot(), position=studio.jobs.position(j))

    @app.post("/api/jobs/{job_id}/cancel")
    def cancel(job_id: str):
        return {"state": studio.jobs.cancel(job_of(job_id))}

    @app.get("/api/jobs/{job_id}/events")
    async def events(job_id: str, request: Request, after: int = Query(-1, ge=-1)):
        """The job's events as server-sent events (each a JSON object with its type; ids are sequence numbers,
        so a reconnecting EventSource resumes after Last-Event-ID). The stream ends after the job's last."""
        from sse_starlette.sse import EventSourceResponse

        j = job_of(job_id)
        last = request.headers.get("last-event-id")
        start = (int(last) + 1) if last and last.isdigit() else after + 1

        async def stream():
            seq = start
            while True:
                batch = j.events_after(seq)
                for e in batch:
                    yield {"id": str(e["seq"]), "data": json.dumps(e, ensure_ascii=False)}
                seq += len(batch)
                if j.finished and seq >= len(j.events):
                    return
                if await request.is_disconnected():
                    return
                await asyncio.sleep(0.05)

        return EventSourceResponse(stream(), ping=10, headers={"Cache-Control": "no-cache"})

    # --- comparing: an oracle, another behaviour ------------------------------------------------------------

    @app.get("/api/behaviours/{bid}/compare")
    def compare(bid: str, oracle: Optional[str] = Query(None, pattern=r"^[a-z_]{1,40}$"),
                other: Optional[str] = Query(None, pattern=ID_PATTERN)):
        """Beside this behaviour: the hand-authored ``oracle`` behaviour run in its scenario, or the ``other``
        behaviour of the workspace (the same robot) as it runs; with their DTW over the motion channels."""
        from genem.execution import run_program
        from genem.oracle import BEHAVIOURS, oracle_source
        from genem.sim.trajectory import dtw
        from genem.studio.views import run_view

        check_id(bid)
        if (oracle is None) == (other is None):
            fail(422, "give oracle=NAME or other=BEHAVIOUR")
        behaviour, _ = studio.workspace.load(bid, studio.library())
        if behaviour.result is None:
            fail(409, "the behaviour has no working program to compare")
        rec = behaviour.record
        if oracle is not None:
            if oracle not in BEHAVIOURS:
                fail(404, f"unknown oracle behaviour {oracle!r}")
            result = run_program(oracle_source(rec.robot, oracle), rec.robot, rec.scenario or "empty", name=oracle)
            title = f"oracle {oracle} in {rec.scenario or 'empty'}"
        else:
            try:
                second, _ = studio.workspace.load(other, studio.library())
            except BehaviourError as e:
                fail(422, str(e).splitlines()[0])
            if second.record.robot != rec.robot:
                fail(422, f"{other} is for the {second.record.robot} robot, this one for the {rec.robot}")
            if second.result is None:
                fail(409, f"{other} has no working program to compare")
            result = second.result
            title = f"{other}: {second.record.instruction[:80]}"
        channels = [c for c in result.trajectory.channel_names
                    if not c.startswith("light_") and c in behaviour.result.trajectory.channels]
        distance = dtw(behaviour.result.trajectory, result.trajectory, channels)
        return JSONResponse({"oracle": oracle, "other": other, "title": title,
                             "dtw": distance if distance != float("inf") else None,
                             "channels": channels, "run": run_view(result)})

    # --- the library -------------------------------------------------------------------------------------

    def lib():
        try:
            return studio.library(required=True)
        except SkillError as e:
            fail(500, str(e))

    @app.get("/api/skills")
    def skills(robot: Optional[str] = Query(None, max_length=20)):
        library = lib()
        return {"library": str(library.home),
                "skills": [dict(s.model_dump(exclude={"source"}), versions=library.versions(s.name))
                           for s in library.list(robot)]}

    @app.get("/api/skills/{name}")
    def skill(name: str, version: Optional[int] = Query(None, ge=1)):
        library = lib()
        try:
            s = library.get(name, version)
        except SkillError as e:
            fail(404, str(e))
        return dict(s.model_dump(), versions=library.versions(name))

    @app.delete("/api/skills/{name}")
    def remove_skill(name: str):
        try:
            n = lib().remove(name)
        except SkillError as e:
            fail(409, str(e))
        studio.library_changes += 1
        return {"removed": name, "versions": n}

    @app.post("/api/skills/{name}/rename")
    def rename_skill(name: str, body: RenameBody):
        try:
            lib().rename(name, body.new)
        except SkillError as e:
            fail(409, str(e))
        studio.library_changes += 1
        return {"renamed": name, "to": body.new}

    @app.get("/api/skills-export")
    def export_skills():
        with tempfile.TemporaryDirectory() as tmp:
            path = lib().export(Path(tmp) / "skills.zip")
            data = path.read_bytes()
        return Response(data, media_type="application/zip",
                        headers={"Content-Disposition": 'attachment; filename="genem-skills.zip"'})

    @app.post("/api/skills/import")
    async def import_skills(request: Request):
        data = await request.body()
        if not data:
            fail(422, "send the zip that `genem skills export` (or the studio) wrote as the request body")
        fd, tmp = tempfile.mkstemp(suffix=".zip")
        try:
            with os.fdopen(fd, "wb") as f:
                f.write(data)
            try:
                saved = await asyncio.to_thread(lambda: lib().import_(Path(tmp)))
            except SkillError as e:
                fail(422, str(e))
        finally:
            os.unlink(tmp)
        studio.library_changes += 1
        return {"imported": [{"name": s.name, "version": s.version} for s in saved]}

    guarded = Guard(app, token, loopback_only)
    guarded.studio = studio
    return guarded


def new_token() -> str:
    return secrets.token_urlsafe(24)


def make_server(app, host: str = "127.0.0.1", port: int = 8765, log_level: str = "warning"):
    """A uvicorn server for ``app`` (``server.run()`` blocks; tests run it in a thread)."""
    import uvicorn

    config = uvicorn.Config(app, host=host, port=port, log_level=log_level, access_log=False,
                            timeout_graceful_shutdown=2)
    return uvicorn.Server(config)
