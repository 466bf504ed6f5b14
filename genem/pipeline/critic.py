"""Self-check (as Voyager's critic): score a candidate's run against the procedure it was meant to carry out."""

from __future__ import annotations

from pydantic import BaseModel

from genem.execution.runner import RunResult


class Critique(BaseModel):
    score: float  # 0..1, higher is better
    ran: bool
    matched: list[str]
    missing: list[str]
    note: str


def critique(result: RunResult | None, procedure_skills: list[str]) -> Critique:
    """Did the skills the procedure names run, in that order? (An ordered-subsequence match on the trace.)"""
    if result is None or not result.ok:
        why = result.error.message if result is not None and result.error else "did not run"
        return Critique(score=0.0, ran=False, matched=[], missing=procedure_skills, note=why)
    called = [c["skill"] for c in result.trace]
    matched, missing, i = [], [], 0
    for skill in procedure_skills:
        j = next((k for k in range(i, len(called)) if called[k] == skill), None)
        if j is None:
            missing.append(skill)
        else:
            matched.append(skill)
            i = j + 1
    coverage = len(matched) / len(procedure_skills) if procedure_skills else 1.0
    # a run that did something beats one that only waited
    acted = any(c["skill"] not in ("wait", "get_people", "nearest_person", "listen", "wait_for_person") for c in
                result.trace)
    score = 0.5 + 0.45 * coverage + (0.05 if acted else 0.0)
    note = "all procedure steps ran in order" if not missing else f"not run in order: {', '.join(missing)}"
    return Critique(score=round(score, 4), ran=True, matched=matched, missing=missing, note=note)
