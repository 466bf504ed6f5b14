"""The paper's Tables 3 and 4 with the embedded default.

Table 3 (composability): Acknowledge Walk, Approach and Confusion on the quadruped, with the learned skills
nod, eye contact, blink lights, look around and shake head (genem/bench/learned_skills/) in a fresh library;
N samples each; how often each learned skill is called (read from the trace).

Table 4 (feedback): Excuse, Approach and Acknowledge Stop on the mobile robot, each with the four kinds of
feedback in genem/bench/feedback_cases.toml; N samples each; success is read from the trace.
Paper anchor: 54/60.

    .venv/bin/python scripts/bench_tables.py [--samples 5] [--tables 3,4]
"""

from __future__ import annotations

import argparse
import os
import tempfile
from importlib import resources
from pathlib import Path

from genem.api import GenEM
from genem.bench.feedback import KINDS, feedback_cases, feedback_met
from genem.pipeline.behaviour import Behaviour
from genem.oracle import BEHAVIOURS
from genem.skills import SkillLibrary

LEARNED = ["nod_head", "eye_contact", "blink_lights", "look_around", "shake_head"]
TABLE3 = {"acknowledge_walk": (BEHAVIOURS["acknowledge_walk"]["instruction"], "walk_by"),
          "approach": (BEHAVIOURS["approach"]["instruction"], "come_here"),
          "confusion": ("Express that you are confused.", "empty")}


def table3(samples: int) -> None:
    with tempfile.TemporaryDirectory() as home:
        lib = SkillLibrary(home)
        for name in LEARNED:
            source = resources.files("genem.bench").joinpath("learned_skills", f"{name}.py").read_text()
            lib.save(name, source, "quadruped")
        engine = GenEM("quadruped", library=lib)
        print(f"Table 3 (quadruped, {samples} samples): calls of each learned skill")
        print(f"{'behaviour':18} " + " ".join(f"{n:>13}" for n in LEARNED) + "   ok")
        for name, (instruction, scenario) in TABLE3.items():
            used = {n: 0 for n in LEARNED}
            ok = 0
            for seed in range(samples):
                b = engine.generate(instruction, scenario=scenario, seed=seed)
                ok += b.ok
                called = {c["skill"] for c in (b.result.trace if b.result else []) if c.get("learned")}
                for n in called:
                    used[n] += 1
            print(f"{name:18} " + " ".join(f"{used[n]:>13}" for n in LEARNED) + f"   {ok}/{samples}", flush=True)


def table4(samples: int, verbose: bool = False) -> None:
    cases = feedback_cases()
    with tempfile.TemporaryDirectory() as home:
        engine = GenEM("mobile", library=SkillLibrary(home))
        print(f"Table 4 (mobile, {samples} samples): feedback applied, read from the trace")
        print(f"{'behaviour':18} {'insert':>8} {'swap':>8} {'loop':>8} {'remove':>8}   "
              "(passed/samples; [k] = in k of them the behaviour already met it before the feedback)")
        total = n = 0
        redo = {"procedure": 0, "code": 0}
        for behaviour, kinds in cases.items():
            info = BEHAVIOURS[behaviour]
            passed = {k: 0 for k in KINDS}
            already = {k: 0 for k in KINDS}
            for seed in range(samples):
                first = engine.generate(info["instruction"], scenario=info["scenario"], seed=seed)
                if not first.ok:
                    continue
                for kind in KINDS:
                    case = kinds[kind]
                    b = Behaviour(first.record.model_copy(deep=True), first.result)
                    already[kind] += feedback_met(case, first.result.trace, first.result.trace)
                    after = engine.feedback(b, case["feedback"], seed=seed)
                    rnd = after.record.rounds[-1]
                    ok = bool(after.ok and after.result is not None and after.result.ok
                              and feedback_met(case, after.result.trace, first.result.trace))
                    passed[kind] += ok
                    if rnd.plan:
                        redo[rnd.plan["redo"]] += 1
                    if verbose:
                        print(f"  {behaviour}/{kind}/{seed}: {'PASS' if ok else 'fail'} redo={(rnd.plan or {}).get('redo')}"
                              f" edits={rnd.edits} error={rnd.error}", flush=True)
            row = [f"{passed[k]}/{samples}[{already[k]}]" for k in KINDS]
            total += sum(passed.values())
            n += samples * len(KINDS)
            print(f"{behaviour:18} " + " ".join(f"{x:>8}" for x in row), flush=True)
        print(f"TOTAL {total}/{n} (paper, GPT-4: 54/60); feedback agent's redo: {redo}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=5)
    ap.add_argument("--tables", default="3,4")
    ap.add_argument("--verbose", action="store_true", help="one line per Table 4 case: redo, edits, error")
    args = ap.parse_args()
    print(f"machine: {os.cpu_count()} cores")
    if "3" in args.tables.split(","):
        table3(args.samples)
    if "4" in args.tables.split(","):
        table4(args.samples, args.verbose)


if __name__ == "__main__":
    main()
