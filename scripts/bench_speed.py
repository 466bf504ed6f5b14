"""Speed benchmark of the pipeline on the local backend: per stage latency and tokens/s, cold and warm,
constrained (grammar) and unconstrained, and a full `generate` and a code-only round.

Targets (issue 3): a full generate at most 20 s warm on 2 cores; a code-only round at most 8 s.
Run alone (other CPU load slows llama.cpp's spinning threads down badly):

    .venv/bin/python scripts/bench_speed.py [--model PATH] [--instruction TEXT]
"""

from __future__ import annotations

import argparse
import os
import time

from genem.api import GenEM
from genem.llm.local import LocalBackend


def stage_rows(behaviour) -> list[tuple[str, float, int, int]]:
    rnd = behaviour.record.last
    rows = []
    for name in ("instruction", "procedure", "codegen", "end_to_end"):
        stage = rnd.stages.get(name)
        if stage is not None:
            prompt = stage.attempts[0].prompt_tokens if stage.attempts else 0
            rows.append((name, stage.seconds, prompt, stage.completion_tokens))
    return rows


def show(label: str, behaviour, total: float) -> None:
    print(f"{label}: total {total:.2f} s, ok={behaviour.ok}")
    for name, seconds, prompt, completion in stage_rows(behaviour):
        rate = completion / seconds if seconds else 0.0
        print(f"    {name:12} {seconds:6.2f} s   prompt {prompt:5d} tok   completion {completion:4d} tok   "
              f"{rate:5.1f} tok/s (incl. prompt)")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", default=None)
    ap.add_argument("--instruction", default="A person walking by waves at you. You cannot speak.")
    args = ap.parse_args()
    print(f"machine: {os.cpu_count()} cores")
    start = time.perf_counter()
    llm = LocalBackend(args.model)
    print(f"model load: {time.perf_counter() - start:.2f} s ({llm.model})")
    for constrained in (True, False):
        engine = GenEM("mobile", backend=llm, constrained=constrained)
        label = "constrained" if constrained else "unconstrained"
        for run in ("cold", "warm"):
            t = time.perf_counter()
            b = engine.generate(args.instruction)
            show(f"{label:13} {run} generate", b, time.perf_counter() - t)
    # a code-only round: a feedback round whose change only needs new code (feedback agent + code agent)
    engine = GenEM("mobile", backend=llm)
    b = engine.generate(args.instruction)
    for run in ("first", "again"):
        t = time.perf_counter()
        after = engine.feedback(b, "Do it a little more slowly.")
        total = time.perf_counter() - t
        rnd = after.record.last
        stages = {k: round(v.seconds, 2) for k, v in rnd.stages.items()}
        redo = rnd.plan["redo"] if rnd.plan else "?"
        print(f"feedback round ({run}): total {total:.2f} s, redo={redo}, stages {stages}, ok={after.ok}")


if __name__ == "__main__":
    main()
