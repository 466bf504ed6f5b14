"""Quality benchmark: the paper's ten Study-1 behaviours, generated and checked on the simulator.

For each behaviour (its one-line instruction from genem/oracle/behaviours.toml), robot and mode, N samples
(sample 0 greedy, the others sampled at temperature 0.7 with their own seeds). Per behaviour it prints:
valid code, execution success, and whether the oracle test's check passes on the trajectory.
Paper anchors (GPT-4): modular 44/50 executions (mobile), end-to-end 34/50, quadruped 39/50.

    .venv/bin/python scripts/bench_quality.py [--samples 5] [--robots mobile,quadruped]
        [--modes modular,end-to-end] [--leave-one-out] [--backend local] [--json FILE]

--leave-one-out removes the behaviour's own worked example from retrieval, so the pipeline must adapt a
different situation's program: the honest test of generalisation (the bank holds the oracle programs).
"""

from __future__ import annotations

import argparse
import json
import os
import time
from collections import defaultdict

from genem.api import GenEM
from genem.bench.checks import run_check
from genem.oracle import BEHAVIOURS

STUDY1 = ["nod", "shake", "wake", "excuse", "recoverable", "unrecoverable", "acknowledge_walk", "follow",
          "approach", "attention"]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=5)
    ap.add_argument("--robots", default="mobile,quadruped")
    ap.add_argument("--modes", default="modular,end-to-end")
    ap.add_argument("--behaviours", default=",".join(STUDY1))
    ap.add_argument("--leave-one-out", action="store_true")
    ap.add_argument("--backend", default="local")
    ap.add_argument("--model", default=None)
    ap.add_argument("--json", default=None, help="write every result to this file")
    args = ap.parse_args()
    print(f"machine: {os.cpu_count()} cores; backend {args.backend}; samples {args.samples}; "
          f"leave-one-out {args.leave_one_out}")
    rows = []
    totals: dict[tuple, list[int]] = defaultdict(lambda: [0, 0, 0, 0])
    for robot in args.robots.split(","):
        for mode in args.modes.split(","):
            engine = None
            for name in args.behaviours.split(","):
                info = BEHAVIOURS[name]
                if engine is None:
                    engine = GenEM(robot, backend=args.backend, model=args.model, mode=mode)
                engine.session.exclude = (name,) if args.leave_one_out else ()
                counts = [0, 0, 0]
                seconds = []
                for sample in range(args.samples):
                    start = time.perf_counter()
                    b = engine.generate(info["instruction"], scenario=info["scenario"], seed=sample)
                    seconds.append(time.perf_counter() - start)
                    valid = b.code is not None and any(not a.errors or a.errors[0].code.startswith("budget")
                                                       or a.errors[0].code in ("runtime-error", "none-value")
                                                       for c in b.record.last.candidates for a in c.attempts
                                                       if a.code)
                    executed = b.ok and b.result is not None and b.result.ok
                    check = run_check(name, b.result) if executed else None
                    passed = bool(check and check.passed)
                    counts[0] += valid
                    counts[1] += executed
                    counts[2] += passed
                    chosen = b.record.last.candidates[b.record.last.chosen] if b.record.last.chosen is not None \
                        else None
                    rows.append({"robot": robot, "mode": mode, "behaviour": name, "sample": sample, "valid": valid,
                                 "executed": executed, "check": passed, "seconds": round(seconds[-1], 2),
                                 "example": chosen.example if chosen else None, "error": b.error,
                                 "check_details": check.details if check else None})
                t = totals[(robot, mode)]
                t[0] += counts[0]
                t[1] += counts[1]
                t[2] += counts[2]
                t[3] += args.samples
                examples = sorted({r["example"] for r in rows[-args.samples:] if r["example"]})
                print(f"{robot:10} {mode:11} {name:17} valid {counts[0]}/{args.samples}  executed {counts[1]}/"
                      f"{args.samples}  check {counts[2]}/{args.samples}  "
                      f"{sum(seconds) / len(seconds):5.1f} s/gen  adapted: {', '.join(examples)}", flush=True)
    print()
    for (robot, mode), (valid, executed, passed, n) in totals.items():
        print(f"TOTAL {robot:10} {mode:11} valid {valid}/{n}  executed {executed}/{n}  check passed {passed}/{n}")
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
