"""Benchmark of the foundations: headless simulation speed of every oracle, and clip rendering time.

Targets (issue 2): simulation at least 200x real time; a 10 s clip at 320x240, 30 fps in at most 3 s.
Run: .venv/bin/python scripts/bench_foundations.py [--repeats N] [--no-render]
"""

from __future__ import annotations

import argparse
import os
import statistics
import tempfile
import time
from pathlib import Path

from genem.execution import run_program
from genem.oracle import BEHAVIOURS, oracle_source
from genem.sim.trajectory import Trajectory


def bench_simulation(repeats: int) -> None:
    print(f"{'robot':10} {'behaviour':18} {'sim s':>7} {'wall ms':>8} {'x real time':>12}")
    factors = []
    for robot in ("mobile", "quadruped"):
        for name, info in BEHAVIOURS.items():
            source = oracle_source(robot, name)
            walls = []
            for _ in range(repeats):
                start = time.perf_counter()
                result = run_program(source, robot, info["scenario"], name=name)
                walls.append(time.perf_counter() - start)
            wall = statistics.median(walls)
            factor = result.trajectory.duration / wall
            factors.append(factor)
            print(f"{robot:10} {name:18} {result.trajectory.duration:7.1f} {wall * 1000:8.1f} {factor:12.0f}")
    print(f"simulation: min {min(factors):.0f}x, median {statistics.median(factors):.0f}x real time "
          f"(target >= 200x)")


def first_seconds(traj: Trajectory, seconds: float) -> Trajectory:
    """The first ``seconds`` of a trajectory."""
    n = int(round(seconds * traj.rate_hz)) + 1
    if len(traj.t) < n:
        raise SystemExit(f"the run lasts {traj.duration:.1f} s, shorter than {seconds} s")
    data = traj.to_dict()
    data["t"] = data["t"][:n]
    data["channels"] = {k: v[:n] for k, v in data["channels"].items()}
    data["people"] = {pid: {k: v[:n] for k, v in rec.items()} for pid, rec in data["people"].items()}
    return Trajectory.from_dict(data)


def bench_render(repeats: int) -> None:
    from genem.sim.render import render

    behaviour = "teach"  # a person, speech captions, lights and motion: the busiest clip
    for robot in ("mobile", "quadruped"):
        result = run_program(oracle_source(robot, behaviour), robot, BEHAVIOURS[behaviour]["scenario"],
                             name=behaviour)
        traj = first_seconds(result.trajectory, 10.0)
        times = []
        with tempfile.TemporaryDirectory() as tmp:
            for _ in range(repeats):
                start = time.perf_counter()
                render(traj, Path(tmp), {"mp4"}, width=320, height=240, fps=30)
                times.append(time.perf_counter() - start)
        print(f"render {robot:10} 10 s clip, 320x240 @ 30 fps (mp4): best {min(times):.2f} s, "
              f"median {statistics.median(times):.2f} s (target <= 3 s)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--no-render", action="store_true")
    args = parser.parse_args()
    print(f"machine: {os.cpu_count()} cores")
    bench_simulation(args.repeats)
    if not args.no_render:
        bench_render(min(args.repeats, 3))


if __name__ == "__main__":
    main()
