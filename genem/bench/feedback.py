"""Table 4's feedback cases (feedback_cases.toml) and how their success is read from the call trace."""

from __future__ import annotations

import math
import tomllib
from functools import cache
from importlib import resources

KINDS = ("insert", "swap", "loop", "remove")


@cache
def feedback_cases() -> dict[str, dict[str, dict]]:
    """behaviour -> kind -> case (its feedback text and what the trace must show)."""
    text = resources.files("genem.bench").joinpath("feedback_cases.toml").read_text(encoding="utf-8")
    return tomllib.loads(text)


def _skills(trace: list[dict]) -> list[str]:
    return [c["skill"] for c in trace]


def feedback_met(case: dict, trace: list[dict], before: list[dict] | None = None) -> bool:
    """Whether the run's ``trace`` shows what the feedback asked for; ``before`` is the trace of the run the
    feedback was given on (a loop must repeat the action more often than that run did)."""
    called = _skills(trace)
    if "never" in case:
        return not any(s in called for s in case["never"])
    if "repeat" in case:
        had = _skills(before or []).count(case["repeat"])
        return called.count(case["repeat"]) >= max(2, math.ceil(case["factor"] * max(1, had)))
    firsts = [i for i, s in enumerate(called) if s in case["first"]]
    thens = [i for i, s in enumerate(called) if s in case["then"]]
    return bool(firsts and thens) and firsts[0] < thens[0]
