"""Running a suite's samples: the null baseline beside every backend, resume, concurrency, a progress bar,
and report.json rewritten after every sample (atomically), so an interrupted run loses nothing.
"""

from __future__ import annotations

import json
import os
import tempfile
import threading
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

from genem.bench.samples import Sample

REPORT_VERSION = 1


class BenchError(ValueError):
    """Bad options or a report folder that cannot be used."""


@dataclass
class Job:
    """One sample to run: its identity (a Sample with the key fields set) and how to run it."""

    proto: Sample
    run: Callable[[], Sample | list[Sample]]
    keys: list[tuple] = field(default_factory=list)  # the keys of the samples it yields (default: proto's)

    def all_keys(self) -> list[tuple]:
        return self.keys or [self.proto.key()]


class Report:
    """report.json in the output folder: every sample, plus the suites' figures (speed, retrieval, ...)."""

    def __init__(self, out: Path, resume: bool):
        self.out = out
        self.path = out / "report.json"
        self.samples: list[Sample] = []
        self.figures: dict[str, dict] = {}
        self.options: dict = {}
        self.lock = threading.Lock()
        if self.path.exists():
            if not resume:
                raise BenchError(f"{self.path} exists: pass --resume to continue it, or choose another --out")
            try:
                data = json.loads(self.path.read_text(encoding="utf-8"))
                self.samples = [Sample(**s) for s in data.get("samples", [])]
                self.figures = dict(data.get("figures", {}))
            except (json.JSONDecodeError, TypeError, ValueError) as e:
                raise BenchError(f"{self.path} is not a GenEM bench report: {e}") from None
        self.done = {s.key() for s in self.samples}

    def add(self, sample: Sample) -> None:
        with self.lock:
            self.samples = [s for s in self.samples if s.key() != sample.key()] + [sample]
            self.done.add(sample.key())
            self.save()

    def set_figures(self, name: str, figures: dict) -> None:
        with self.lock:
            self.figures[name] = figures
            self.save()

    def save(self) -> None:
        self.out.mkdir(parents=True, exist_ok=True)
        data = {"version": REPORT_VERSION, "options": self.options, "figures": self.figures,
                "samples": [s.model_dump() for s in self.samples]}
        fd, tmp = tempfile.mkstemp(dir=self.out, prefix=".report.json.")
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as f:
                json.dump(data, f, indent=1, ensure_ascii=False)
            os.replace(tmp, self.path)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise


def run_jobs(jobs: list[Job], report: Report, *, concurrency: int = 1, console: Console | None = None,
             label: str = "bench") -> None:
    """Run every job whose samples are not in the report yet; ``concurrency`` > 1 runs them in threads (for a
    remote server: each thread builds its own engines, see :class:`Engines`)."""
    todo = [j for j in jobs if not all(k in report.done for k in j.all_keys())]
    console = console or Console(stderr=True)
    skipped = len(jobs) - len(todo)
    if skipped:
        console.print(f"resuming: {skipped} of {len(jobs)} samples already in {report.path}")
    columns = (TextColumn("[bold]{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
               TextColumn("ETA"), TimeRemainingColumn(), TextColumn("{task.fields[last]}"))
    with Progress(*columns, console=console, transient=False) as progress:
        task = progress.add_task(label, total=len(todo), last="")

        def record(result: Sample | list[Sample]) -> None:
            for s in result if isinstance(result, list) else [result]:
                report.add(s)
                mark = "pass" if s.check else ("ran" if s.executed else "fail")
                progress.update(task, last=f"{s.backend} {s.robot} {s.mode} {s.case}: {mark}")
            progress.advance(task)

        if concurrency <= 1:
            for job in todo:
                record(job.run())
        else:
            with ThreadPoolExecutor(max_workers=concurrency) as pool:
                for future in as_completed([pool.submit(job.run) for job in todo]):
                    record(future.result())
