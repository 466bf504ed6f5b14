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
import tomllib
from importlib import resources
from pathlib import Path

from genem.api import GenEM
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


def _passes(case: dict, trace: list[dict]) -> bool:
    called = [c["skill"] for c in trace]
    if "never" in case:
        return not any(s in called for s in case["never"])
    if "repeat" in case:
        return called.count(case["repeat"]) >= case["at_least"]
    firsts = [i for i, s in enumerate(called) if s in case["first"]]
    thens = [i for i, s in enumerate(called) if s in case["then"]]
    return bool(firsts and thens) and firsts[0] < thens[0]


def table4(samples: int) -> None:
    cases = tomllib.loads(resources.files("genem.bench").joinpath("feedback_cases.toml").read_text())
    with tempfile.TemporaryDirectory() as home:
        engine = GenEM("mobile", library=SkillLibrary(home))
        print(f"Table 4 (mobile, {samples} samples): feedback applied, read from the trace")
        print(f"{'behaviour':18} {'insert':>8} {'swap':>8} {'loop':>8} {'remove':>8}   "
              "(passed/samples; [k] = in k of them the behaviour already met it before the feedback)")
        total = n = 0
        for behaviour, kinds in cases.items():
            info = BEHAVIOURS[behaviour]
            row = []
            for kind in ("insert", "swap", "loop", "remove"):
                passed = already = 0
                for seed in range(samples):
                    b = engine.generate(info["instruction"], scenario=info["scenario"], seed=seed)
                    if not b.ok:
                        continue
                    already += _passes(kinds[kind], b.result.trace)
                    after = engine.feedback(b, kinds[kind]["feedback"], seed=seed)
                    passed += bool(after.ok and after.result is not None and after.result.ok
                                   and _passes(kinds[kind], after.result.trace))
                row.append(f"{passed}/{samples}[{already}]")
                total += passed
                n += samples
            print(f"{behaviour:18} " + " ".join(f"{x:>8}" for x in row), flush=True)
        print(f"TOTAL {total}/{n} (paper, GPT-4: 54/60)")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=5)
    ap.add_argument("--tables", default="3,4")
    args = ap.parse_args()
    print(f"machine: {os.cpu_count()} cores")
    if "3" in args.tables.split(","):
        table3(args.samples)
    if "4" in args.tables.split(","):
        table4(args.samples)


if __name__ == "__main__":
    main()
