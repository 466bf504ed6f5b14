"""Jobs that ask a model (generate, feedback) run one at a time, in the order asked, on one worker thread: the
embedded model is one process-wide llama.cpp context and a laptop's cores. Each job keeps every event it
emits (queued with its position, each stage as it starts and ends, each model call and its answer, the
result), so a browser that connects late, or reconnects, gets them all; cancel stops a job before its next
model call or stage."""

from __future__ import annotations

import itertools
import secrets
import threading
import time
import traceback
from collections import deque
from typing import Callable

MAX_KEPT_JOBS = 200  # finished jobs kept for late readers; the oldest are dropped first
MAX_ANSWER_CHARS = 6000  # of a model's answer, in an event


class Cancelled(Exception):
    """Raised inside a job's work when its cancel was asked for: the job ends and nothing is saved."""


class Job:
    def __init__(self, kind: str, behaviour: str, describe: str):
        self.id = secrets.token_hex(8)
        self.kind = kind
        self.behaviour = behaviour
        self.describe = describe
        self.state = "queued"  # queued, running, done, failed, cancelled
        self.created = time.time()
        self.started: float | None = None
        self.ended: float | None = None
        self.cancel_requested = False
        self.result: dict | None = None
        self.error: str | None = None
        self.discard: Callable[[], None] | None = None  # undoes what asking for it did, if it never runs
        self.events: list[dict] = []
        self._cond = threading.Condition()
        self._clock = time.perf_counter()

    @property
    def finished(self) -> bool:
        return self.state in ("done", "failed", "cancelled")

    def emit(self, type_: str, **data) -> None:
        with self._cond:
            event = {"seq": len(self.events), "type": type_, "job": self.id,
                     "t": round(time.perf_counter() - self._clock, 3), **data}
            self.events.append(event)
            self._cond.notify_all()

    def events_after(self, seq: int, timeout: float = 0.0) -> list[dict]:
        """The events from number ``seq`` on, waiting up to ``timeout`` seconds for one if there are none."""
        with self._cond:
            if len(self.events) <= seq and not self.finished and timeout > 0:
                self._cond.wait(timeout)
            return self.events[seq:]

    def check_cancel(self) -> None:
        if self.cancel_requested:
            raise Cancelled()

    def snapshot(self) -> dict:
        return {"id": self.id, "kind": self.kind, "behaviour": self.behaviour, "describe": self.describe,
                "state": self.state, "created": self.created, "started": self.started, "ended": self.ended,
                "cancel_requested": self.cancel_requested, "result": self.result, "error": self.error,
                "events": len(self.events)}


class JobQueue:
    """A FIFO of model jobs and the one thread that runs them."""

    def __init__(self):
        self.jobs: dict[str, Job] = {}
        self._pending: deque[tuple[Job, Callable[[Job], dict]]] = deque()
        self._running: Job | None = None
        self._lock = threading.Lock()
        self._wake = threading.Condition(self._lock)
        self._closed = False
        self._order = itertools.count()
        self._thread = threading.Thread(target=self._work, name="genem-studio-jobs", daemon=True)
        self._thread.start()

    # --- asking ---------------------------------------------------------------------------------------------

    def submit(self, kind: str, behaviour: str, describe: str, work: Callable[[Job], dict],
               discard: Callable[[], None] | None = None) -> Job:
        job = Job(kind, behaviour, describe)
        job.discard = discard
        with self._lock:
            if self._closed:
                raise RuntimeError("the studio is shutting down")
            self.jobs[job.id] = job
            self._pending.append((job, work))
            position = len(self._pending) + (1 if self._running else 0)
            job.emit("queued", position=position, ahead=position - 1)
            self._forget_old()
            self._wake.notify_all()
        return job

    def position(self, job: Job) -> int:
        """1 for the running job, 2 for the next and so on; 0 for a finished one."""
        with self._lock:
            if job is self._running:
                return 1
            for i, (j, _) in enumerate(self._pending):
                if j is job:
                    return i + 1 + (1 if self._running else 0)
        return 0

    def cancel(self, job: Job) -> str:
        with self._lock:
            for entry in list(self._pending):
                if entry[0] is job:
                    self._pending.remove(entry)
                    job.state, job.ended = "cancelled", time.time()
                    job.emit("cancelled", message="cancelled before it started")
                    self._announce_positions()
                    if job.discard is not None:
                        job.discard()
                    return job.state
            if job.finished:
                return job.state
            job.cancel_requested = True
        job.emit("cancelling", message="cancel asked: the job stops before its next model call or stage")
        return "cancelling"

    def queue(self) -> list[dict]:
        with self._lock:
            running = [self._running] if self._running else []
            return [dict(j.snapshot(), position=i + 1)
                    for i, j in enumerate(running + [j for j, _ in self._pending])]

    def close(self) -> None:
        with self._lock:
            self._closed = True
            for job, _ in self._pending:
                job.state = "cancelled"
                job.emit("cancelled", message="the studio stopped")
                if job.discard is not None:
                    job.discard()
            self._pending.clear()
            if self._running:
                self._running.cancel_requested = True
            self._wake.notify_all()

    # --- the worker -----------------------------------------------------------------------------------------

    def _announce_positions(self) -> None:  # (under the lock)
        for i, (job, _) in enumerate(self._pending):
            job.emit("queued", position=i + 1 + (1 if self._running else 0), ahead=i + (1 if self._running else 0))

    def _forget_old(self) -> None:  # (under the lock)
        done = [j for j in self.jobs.values() if j.finished]
        for job in done[:max(0, len(self.jobs) - MAX_KEPT_JOBS)]:
            del self.jobs[job.id]

    def _work(self) -> None:
        while True:
            with self._lock:
                while not self._pending and not self._closed:
                    self._wake.wait()
                if self._closed:
                    return
                job, work = self._pending.popleft()
                self._running = job
                job.state, job.started = "running", time.time()
                self._announce_positions()
            job.emit("started", position=1)
            try:
                job.check_cancel()
                job.result = work(job)
                job.state = "done"
                job.emit("done", **(job.result or {}))
            except Cancelled:
                job.state = "cancelled"
                job.emit("cancelled", message="cancelled: nothing was saved")
            except Exception as e:  # noqa: BLE001 - one job's failure is reported, the worker goes on
                job.state, job.error = "failed", f"{type(e).__name__}: {e}" if not str(e) else str(e)
                job.emit("failed", error=job.error, detail=traceback.format_exc(limit=3)[-2000:])
            finally:
                job.ended = time.time()
                with self._lock:
                    self._running = None
                    self._announce_positions()


class StudioLLM:
    """A backend as the pipeline sees it, that also reports each model call of the job running now (which agent
    asks, and its answer with time and tokens as soon as it arrives) and stops a cancelled job before the next
    call. Everything else (name, model, grammar checks, the replay's counters) is the backend's own."""

    def __init__(self, inner):
        self.inner = inner
        self.name = inner.name
        self.model = inner.model
        self.job: Job | None = None

    def __getattr__(self, name):  # only for what this class does not define
        return getattr(self.inner, name)

    def complete(self, request):
        job = self.job
        if job is not None:
            job.check_cancel()
            job.emit("call", agent=request.agent)
        started = time.perf_counter()
        response = self.inner.complete(request)
        if job is not None:
            job.emit("answer", agent=request.agent, seconds=round(time.perf_counter() - started, 3),
                     tokens=response.completion_tokens, text=response.text[:MAX_ANSWER_CHARS])
        return response
