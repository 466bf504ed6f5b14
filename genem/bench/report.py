"""report.md (the tables as the paper prints them, ours beside the null baseline) and PNG plots, from the
samples of report.json."""

from __future__ import annotations

import statistics
from collections import defaultdict
from pathlib import Path
from typing import Iterable

from genem.bench.samples import Sample

# The paper's figures (GenEM, HRI '24, GPT-4, real robot): theirs, shown only beside like-for-like runs.
PAPER_EXECUTIONS = {("mobile", "modular"): 44, ("mobile", "end-to-end"): 34, ("quadruped", "modular"): 39}
PAPER_TABLE4 = 54  # of 60
STUDY1_TEN = ("nod", "shake", "wake", "excuse", "recoverable", "unrecoverable", "acknowledge_walk", "follow",
              "approach", "attention")


def _frac(k: int, n: int) -> str:
    return f"{k}/{n}" if n else "-"


def _pct(k: int, n: int) -> str:
    return f"{k}/{n} ({100 * k / n:.0f}%)" if n else "-"


def _dtw(samples: list[Sample]) -> str:
    vals = [s.dtw for s in samples if s.dtw is not None]
    return f"{statistics.mean(vals):.3f}" if vals else "-"


def _group(samples: Iterable[Sample], *keys: str) -> dict[tuple, list[Sample]]:
    out: dict[tuple, list[Sample]] = defaultdict(list)
    for s in samples:
        out[tuple(getattr(s, k) for k in keys)].append(s)
    return dict(out)


def _counts(samples: list[Sample]) -> dict[str, int]:
    return {"n": len(samples), "generated": sum(s.generated for s in samples),
            "fallback": sum(s.fallback for s in samples), "executed": sum(s.executed for s in samples),
            "check": sum(s.check for s in samples),
            "check_generated": sum(s.check and s.generated for s in samples)}


def _backends(samples: list[Sample]) -> list[str]:
    names = sorted({s.backend for s in samples}, key=lambda b: (b == "null", b))
    return names


def summary_rows(samples: list[Sample], suite: str) -> list[tuple[str, ...]]:
    """(group, backend, generated, fallback, executed, check, check of generated, mean DTW) per robot x mode
    (x split for generalize): the lines printed on the terminal and at the top of each report section."""
    rows = []
    keys = ("robot", "mode", "split") if suite == "generalize" else ("robot", "mode")
    mine = [s for s in samples if s.suite == suite]
    groups = _group(mine, *keys, "backend")
    for key in sorted(groups, key=lambda k: (k[:-1], k[-1] == "null", k[-1])):
        group = groups[key]
        c = _counts(group)
        rows.append((" ".join(str(k) for k in key[:-1]), key[-1], _frac(c["generated"], c["n"]),
                     _frac(c["fallback"], c["n"]), _frac(c["executed"], c["n"]), _pct(c["check"], c["n"]),
                     _frac(c["check_generated"], c["n"]), _dtw(group)))
    return rows


SUMMARY_HEAD = ("group", "backend", "generated", "fallback", "executed", "check", "check+generated", "DTW")


def _table(head: Iterable[str], rows: Iterable[Iterable]) -> list[str]:
    head = list(head)
    lines = ["| " + " | ".join(head) + " |", "|" + "|".join("---" for _ in head) + "|"]
    lines += ["| " + " | ".join(str(x) for x in row) + " |" for row in rows]
    return lines


def _study1(samples: list[Sample]) -> list[str]:
    out = ["## Study 1: the paper's behaviours", "",
           "Check: the behaviour's trajectory check (genem/bench/checks.py). DTW: distance to the oracle animator's "
           "trajectory, channels divided by their span (lower is closer). Leave-one-out unless marked in-bank.", ""]
    out += _table(SUMMARY_HEAD, summary_rows(samples, "study1")) + [""]
    mine = [s for s in samples if s.suite == "study1"]
    for (robot, mode), group in sorted(_group(mine, "robot", "mode").items()):
        backends = _backends(group)
        head = ["behaviour"] + [f"{b}: {x}" for b in backends for x in ("executed", "check", "DTW")]
        rows = []
        for name in dict.fromkeys(s.case for s in group):
            row = [name]
            for b in backends:
                cell = [s for s in group if s.case == name and s.backend == b]
                c = _counts(cell)
                row += [_frac(c["executed"], c["n"]), _frac(c["check"], c["n"]), _dtw(cell)]
            rows.append(row)
        ten_here = [n for n in STUDY1_TEN if any(s.case == n for s in group)]
        ten_label = "Study 1 (10)" if len(ten_here) == len(STUDY1_TEN) else \
            f"Study 1 ({len(ten_here)} of 10)"
        for label, names in ((ten_label, STUDY1_TEN), ("all", None)):
            row = [f"**{label}**"]
            for b in backends:
                cell = [s for s in group if s.backend == b and (names is None or s.case in names)]
                c = _counts(cell)
                row += [_frac(c["executed"], c["n"]), _frac(c["check"], c["n"]), _dtw(cell)]
            rows.append(row)
        bank = " (in-bank)" if any(s.in_bank for s in group) else " (leave-one-out)"
        out += [f"### {robot}, {mode}{bank}", ""] + _table(head, rows) + [""]
        ten = [s for s in group if s.case in STUDY1_TEN and s.backend not in ("null",)]
        paper = PAPER_EXECUTIONS.get((robot, mode))
        if paper is not None and len(ten) == 50 * len({s.backend for s in ten}) and ten:
            out += [f"Paper (theirs, GPT-4 on the real robot): {paper}/50 executions for this robot and mode.", ""]
        elif paper is not None:
            out += ["(The paper's figure is for 10 behaviours x 5 samples; this run is not like for like, so it is "
                    "not shown.)", ""]
    return out


def _generalize(samples: list[Sample]) -> list[str]:
    out = ["## Generalize: instructions no worked example was written for", "",
           "Check: every trajectory predicate of the case (genem/bench/generalize/). dev: looked at while "
           "improving the pipeline; test: only run to report.", ""]
    out += _table(SUMMARY_HEAD, summary_rows(samples, "generalize")) + [""]
    mine = [s for s in samples if s.suite == "generalize"]
    for (robot, mode), group in sorted(_group(mine, "robot", "mode").items()):
        backends = _backends(group)
        head = ["case", "split", "kind"] + [f"{b}: check" for b in backends] + ["first failure (ours)"]
        rows = []
        for name in dict.fromkeys(s.case for s in group):
            cells = [s for s in group if s.case == name]
            row = [name, cells[0].split, cells[0].kind]
            for b in backends:
                c = _counts([s for s in cells if s.backend == b])
                row.append(_frac(c["check"], c["n"]))
            ours = [s for s in cells if s.backend == backends[0] and not s.check]
            fail = next((d for s in ours for d in s.check_details if d.startswith("FAIL")), None) if ours else None
            if ours and fail is None:
                fail = (ours[0].error or "did not run")[:80]
            row.append((fail or "").replace("|", "/")[:100])
            rows.append(row)
        out += [f"### {robot}, {mode}", ""] + _table(head, rows) + [""]
    return out


def _table3(samples: list[Sample]) -> list[str]:
    mine = [s for s in samples if s.suite == "table3"]
    out = ["## Table 3: composability (quadruped; runs in which each learned skill was called)", ""]
    learned = ("nod_head", "eye_contact", "blink_lights", "look_around", "shake_head")
    for backend in _backends(mine):
        rows = []
        for name in dict.fromkeys(s.case for s in mine):
            cell = [s for s in mine if s.case == name and s.backend == backend]
            used = [sum(n in s.extra.get("learned_called", []) for s in cell) for n in learned]
            c = _counts(cell)
            rows.append([name, *used, _frac(c["executed"], c["n"]), _frac(c["check"], c["n"])])
        out += [f"### {backend}", ""] + _table(["behaviour", *learned, "executed", "check"], rows) + [""]
    return out


def _table4(samples: list[Sample]) -> list[str]:
    from genem.bench.feedback import KINDS

    mine = [s for s in samples if s.suite == "table4"]
    out = ["## Table 4: feedback (mobile; passed/samples, [k]: the behaviour already met it before the feedback)",
           ""]
    for backend in _backends(mine):
        for phrasing in ("bank", "new"):
            cell_all = [s for s in mine if s.backend == backend and s.phrasing == phrasing]
            if not cell_all:
                continue
            rows = []
            for name in dict.fromkeys(s.case for s in cell_all):
                row = [name]
                for kind in KINDS:
                    cell = [s for s in cell_all if s.case == name and s.kind == kind]
                    already = sum(bool(s.extra.get("already")) for s in cell)
                    row.append(f"{sum(s.check for s in cell)}/{len(cell)} [{already}]")
                rows.append(row)
            total = sum(s.check for s in cell_all)
            label = "the cases' phrasing" if phrasing == "bank" else "new phrasing (no worked feedback for it)"
            out += [f"### {backend}, {label}", ""] + _table(["behaviour", *KINDS], rows)
            out += ["", f"Total {total}/{len(cell_all)}." + (
                f" Paper (theirs, GPT-4): {PAPER_TABLE4}/60." if len(cell_all) == 60 and phrasing == "bank"
                else ""), ""]
    return out


def _figures(figures: dict) -> list[str]:
    out = []
    for name, fig in figures.items():
        out += [f"## {name}", ""]
        for line in fig.get("lines", []):
            out.append(f"    {line}")
        out.append("")
    return out


def write_markdown(out: Path, samples: list[Sample], figures: dict, options: dict) -> Path:
    lines = ["# genem bench report", "", f"Command: `{options.get('command', 'genem bench')}`", "",
             f"Machine: {options.get('machine', '?')}; backend {options.get('backend')}, model "
             f"{options.get('model') or 'default'}; the null backend (never answers usefully) shows what the "
             "pipeline's structure gives alone.", "",
             "Columns: generated = the program that ran is the model's own answer; fallback = the pipeline "
             "installed a known-safe answer without the model; executed and check count both.", ""]
    suites = {s.suite for s in samples}
    if "study1" in suites:
        lines += _study1(samples)
    if "generalize" in suites:
        lines += _generalize(samples)
    if "table3" in suites:
        lines += _table3(samples)
    if "table4" in suites:
        lines += _table4(samples)
    lines += _figures(figures)
    path = out / "report.md"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def write_plots(out: Path, samples: list[Sample]) -> list[Path]:
    """Per robot and mode: check pass rate (and DTW, study1) per behaviour or case, ours vs null."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    paths = []
    for suite in ("study1", "generalize"):
        mine = [s for s in samples if s.suite == suite]
        for (robot, mode), group in sorted(_group(mine, "robot", "mode").items()):
            names = list(dict.fromkeys(s.case for s in group))
            backends = _backends(group)
            panels = 2 if suite == "study1" else 1
            fig, axes = plt.subplots(panels, 1, figsize=(max(6.0, 0.35 * len(names) + 2), 3.2 * panels),
                                     squeeze=False)
            width = 0.8 / max(1, len(backends))
            for j, backend in enumerate(backends):
                xs = [i + j * width for i in range(len(names))]
                rate, dtw = [], []
                for name in names:
                    cell = [s for s in group if s.case == name and s.backend == backend]
                    rate.append(sum(s.check for s in cell) / len(cell) if cell else 0.0)
                    vals = [s.dtw for s in cell if s.dtw is not None]
                    dtw.append(statistics.mean(vals) if vals else 0.0)
                axes[0][0].bar(xs, rate, width, label=backend)
                if panels == 2:
                    axes[1][0].bar(xs, dtw, width, label=backend)
            axes[0][0].set_ylabel("check pass rate")
            axes[0][0].set_ylim(0, 1.05)
            axes[0][0].set_title(f"{suite}: {robot}, {mode}")
            axes[0][0].legend(fontsize=7)
            if panels == 2:
                axes[1][0].set_ylabel("DTW to oracle (lower is closer)")
            for row in axes:
                ax = row[0]
                ax.set_xticks([i + 0.4 - width / 2 for i in range(len(names))])
                ax.set_xticklabels(names, rotation=60, ha="right", fontsize=7)
            fig.tight_layout()
            path = out / f"{suite}_{robot}_{mode}.png"
            fig.savefig(path, dpi=90)
            plt.close(fig)
            paths.append(path)
    return paths
