"""``genem bench SUITE``: run a suite, write report.json / report.md / PNG plots in --out, print the summary."""

from __future__ import annotations

import os
import shlex
import sys
from pathlib import Path

from rich.console import Console
from rich.table import Table

from genem.bench.perf import PERF, machine
from genem.bench.report import SUMMARY_HEAD, summary_rows, write_markdown, write_plots
from genem.bench.runner import BenchError, Report, run_jobs
from genem.bench.suites import GENERATING, JOBS, SUITES, Engines, Options


def parse_list(text: str, allowed: tuple[str, ...], what: str) -> tuple[str, ...]:
    items = tuple(x.strip() for x in text.split(",") if x.strip())
    bad = [x for x in items if x not in allowed]
    if bad or not items:
        raise BenchError(f"unknown {what} {', '.join(bad) or repr(text)}; choose from {', '.join(allowed)}")
    return items


def bench(options: Options, out: Path, *, concurrency: int = 1, resume: bool = False,
          console: Console | None = None) -> Report:
    """Run ``options.suite`` into ``out``; raises BenchError on bad options."""
    from genem.llm import BACKENDS
    from genem.robots import ROBOTS

    console = console or Console()
    if options.suite not in SUITES:
        raise BenchError(f"unknown suite {options.suite!r}; choose one of: {', '.join(SUITES)}")
    if options.backend not in BACKENDS or options.backend == "replay":
        raise BenchError(f"--backend must be one of: {', '.join(b for b in BACKENDS if b != 'replay')}")
    if options.strategy not in (None, "both", "adapt", "compose", "write"):
        raise BenchError(f"--strategy must be both, adapt, compose or write, not {options.strategy!r}")
    if options.samples < 1 or concurrency < 1:
        raise BenchError("--samples and --concurrency must be at least 1")
    for robot in options.robots:
        if robot not in ROBOTS:
            raise BenchError(f"unknown robot {robot!r}; choose one of: {', '.join(ROBOTS)}")
    if options.backend == "local" and concurrency > 1:
        console.print("[yellow]note:[/] the local model answers one request at a time: --concurrency 1")
        concurrency = 1
    if out.exists() and not out.is_dir():
        raise BenchError(f"--out {out} is a file, not a folder")
    report = Report(out, resume)
    report.options = {"command": "genem bench " + " ".join(shlex.quote(a) for a in sys.argv[2:]) if
                      len(sys.argv) > 1 and sys.argv[1] == "bench" else f"genem bench {options.suite}",
                      "machine": machine(), "backend": options.backend, "model": options.model,
                      "suite": options.suite, "samples": options.samples, "in_bank": options.in_bank,
                      "threads": os.environ.get("GENEM_THREADS")}
    if options.suite in GENERATING:
        jobs = JOBS[options.suite](options, Engines(options))
        run_jobs(jobs, report, concurrency=concurrency, console=console, label=options.suite)
    else:
        kwargs = {"backend": options.backend, "model": options.model} if options.suite == "speed" else {}
        report.set_figures(options.suite, PERF[options.suite](console.print, **kwargs))
    report.save()
    write_markdown(out, report.samples, report.figures, report.options)
    if report.samples:
        write_plots(out, report.samples)
        show_summary(report, options.suite, console)
    console.print(f"wrote {out / 'report.json'}, {out / 'report.md'}" + (" and plots" if report.samples else ""))
    return report


def show_summary(report: Report, suite: str, console: Console) -> None:
    table = Table(*SUMMARY_HEAD, title=f"{suite} (null = the pipeline's structure alone)")
    for row in summary_rows(report.samples, suite):
        table.add_row(*row)
    if table.row_count:
        console.print(table)
