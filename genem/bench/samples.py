"""One benchmark sample: generate a behaviour, say where its program came from, run its check and its DTW.

A sample's record says honestly what the model did: ``generated`` only when the program that ran is the
model's own answer (after repairs, if any), ``fallback`` when the pipeline installed a known-safe answer
without the model (copy-and-adapt: the example's defaults). ``executed`` and ``check`` are reported for both.
"""

from __future__ import annotations

import time
from functools import cache

from pydantic import BaseModel

from genem.bench.checks import CheckResult
from genem.execution import run_program
from genem.pipeline.behaviour import Behaviour
from genem.robots import load_robot
from genem.sim.trajectory import Trajectory, dtw_normalised


class Sample(BaseModel):
    """One row of report.json."""

    suite: str
    robot: str
    mode: str
    case: str  # the behaviour (study1, tables) or the case (generalize)
    sample: int
    seed: int
    backend: str
    model: str
    in_bank: bool = False  # the behaviour's own worked example was left in retrieval (labelled exception)
    split: str | None = None  # generalize: dev or test
    kind: str | None = None  # generalize: command or social; table4: the feedback kind
    phrasing: str | None = None  # table4: "bank" (the cases' own phrasing) or "new" (no worked feedback for it)
    generated: bool = False
    fallback: bool = False
    valid: bool = False
    executed: bool = False
    check: bool = False
    dtw: float | None = None
    seconds: float = 0.0
    example: str | None = None  # the worked example adapted, if any
    error: str | None = None
    check_details: list[str] = []
    extra: dict = {}

    def key(self) -> tuple:
        return (self.suite, self.robot, self.mode, self.case, self.sample, self.backend, self.in_bank,
                self.phrasing, self.kind if self.suite == "table4" else None)


def provenance(behaviour: Behaviour) -> dict:
    """generated / fallback / valid / example / error of the behaviour's last round."""
    rnd = behaviour.record.last
    chosen = rnd.candidates[rnd.chosen] if rnd.chosen is not None and rnd.candidates else None
    out = {"generated": False, "fallback": False, "valid": False, "example": None,
           "error": rnd.error}
    if chosen is None:
        return out
    out["example"] = chosen.example
    with_code = [a for a in chosen.attempts if a.code is not None]
    out["valid"] = any(not a.errors or a.errors[0].code.startswith("budget")
                       or a.errors[0].code in ("runtime-error", "none-value") for a in with_code)
    if chosen.ok and chosen.attempts:
        final = chosen.attempts[-1]
        out["fallback"] = final.stage.agent == "fallback"
        out["generated"] = not out["fallback"]
    return out


@cache
def oracle_trajectory(robot: str, behaviour: str, scenario: str) -> Trajectory:
    """The oracle animator's trajectory of ``behaviour``: the reference DTW is measured against (never an input)."""
    from genem.oracle import oracle_source

    return run_program(oracle_source(robot, behaviour), robot, scenario, name=behaviour).trajectory


def oracle_dtw(robot: str, behaviour: str, scenario: str, trajectory: Trajectory) -> float:
    return dtw_normalised(trajectory, oracle_trajectory(robot, behaviour, scenario), load_robot(robot))


def finish(sample: Sample, behaviour: Behaviour, check: CheckResult | None, started: float) -> Sample:
    """Fill a sample from a generated behaviour and its check."""
    prov = provenance(behaviour)
    sample.generated, sample.fallback, sample.valid = prov["generated"], prov["fallback"], prov["valid"]
    sample.example, sample.error = prov["example"], prov["error"]
    sample.executed = bool(behaviour.ran and behaviour.result is not None and behaviour.result.ok)
    if check is not None:
        sample.check = check.passed
        sample.check_details = check.details
    sample.seconds = round(time.perf_counter() - started, 2)
    return sample
