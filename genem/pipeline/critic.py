"""Self-check (as Voyager's critic): score a candidate's run against the procedure it was meant to carry out."""

from __future__ import annotations

from pydantic import BaseModel

from genem.execution.runner import RunResult


# skills that find people or pass time: a procedure naming them is not left undone when a program finds its
# person another way
NOT_EXPRESSIVE = frozenset({"wait", "get_people", "nearest_person", "listen", "wait_for_person"})


class Critique(BaseModel):
    score: float  # 0..1, higher is better
    ran: bool
    matched: list[str]
    missing: list[str]  # procedure skills that did not run in order
    note: str
    missing_actions: list[str] = []  # the instruction's own actions (its clauses' motifs) that did not run
    absent: list[str] = []  # procedure skills that never ran at all (in any order)
    unmet: list[str] = []  # stated values not in the calls, prohibited capabilities used, norms broken

    def shortfalls(self, refused: set[str] | frozenset[str] | list[str] = ()) -> list[str]:
        """What the critic looked for and did not find, in words: the procedure's skills, the values the
        instruction states and the capabilities it rules out, the norms, and any expressive action at all (empty:
        the run did what was asked, as far as the critic can tell). The motifs the clauses read as only rank
        candidates: a fitting program may express a clause another way."""
        if not self.ran:
            return [f"the program did not run: {self.note}"]
        skip = NOT_EXPRESSIVE | set(refused)  # (a skill the instruction or feedback ruled out is rightly absent)
        return [f"the procedure's {s} did not run" for s in self.absent if s not in skip] + self.unmet


def value_checks(result: RunResult, grounding) -> list[tuple[str, bool]]:
    """Each value the instruction states (genem.pipeline.grounding), and whether it shows in the run's calls:
    words said, colours lit, sounds played, counts, distances, angles and durations passed to a skill or motif;
    and each capability it rules out, and whether the run kept off it."""
    import math
    import re

    calls = result.trace
    args = [c.get("args", {}) for c in calls]

    def norm(t) -> str:
        return " ".join(re.findall(r"[a-z0-9']+", str(t).lower()))

    said = [norm(a.get("text", "")) for c, a in zip(calls, args) if c["skill"] == "say"]
    lit = {a.get("color") for c, a in zip(calls, args) if "color" in a}
    played = [a.get("sound") for c, a in zip(calls, args) if c["skill"] == "play_sound"]
    # the numbers passed to skills and motifs, and the behaviour's own parameter values (a loop's count)
    values = [*(v for a in args for v in a.values()), *{**result.program.params, **(result.params or {})}.values()]
    numbers = [v for v in values if isinstance(v, (int, float)) and not isinstance(v, bool)]
    from genem.robots import load_robot

    skills = {sk.name: sk for sk in load_robot(result.robot).skills}
    # stated words a robot without a voice cannot say: still reported (the person asked for them), and said why
    mute = "" if any(sk.group == "speech" for sk in skills.values()) else " (this robot cannot speak)"
    out = [(f"the words {s!r}{mute}", any(norm(s) in t for t in said)) for s in grounding.speech]
    out += [(f"the colour {c}", c in lit) for c in grounding.colours]
    out += [(f"the {s} sound", s in played) for s in dict.fromkeys(grounding.sounds)]
    names = [c["skill"] for c in calls]
    for action, n in grounding.counts:
        out.append((f"{action or 'something'} {n} time(s)", n in numbers or any(names.count(k) == n
                                                                                 for k in set(names))))
    out += [(f"{d:g} m", any(abs(abs(v) - d) <= 0.05 for v in numbers)) for d in grounding.distances_m]
    out += [(f"{a:g} degrees", any(abs(abs(v) - a) <= 1.0 or abs(abs(v) - math.radians(a)) <= 0.02
                                   for v in numbers)) for a in grounding.angles_deg]
    # a duration is passed as a value, or is how long a call went on ("blink red for four seconds": 5 blinks)
    spans = [c["t_end"] - c["t_start"] for c in calls if "t_end" in c]
    out += [(f"{t:g} s", any(abs(v - t) <= 0.05 for v in numbers)
             or any(abs(d - t) <= max(0.3, 0.15 * t) for d in spans)) for t in grounding.durations_s]
    if grounding.prohibited:
        from genem.pipeline.grounding import TRAVEL, turns_in_place

        group = {n: sk.group for n, sk in skills.items()}
        for g in grounding.prohibited:
            used = sorted({n for n in names if group.get(n) == g or (
                g == TRAVEL and group.get(n) == "base" and not turns_in_place(skills[n]))})
            out.append((f"no {g} (used {', '.join(used)})" if used else f"no {g}", not used))
    return out


def honoured(result: RunResult, grounding) -> tuple[int, int]:
    """(kept, stated): how many of the instruction's stated values and prohibitions the run honours."""
    checks = value_checks(result, grounding)
    return sum(ok for _, ok in checks), len(checks)


def norm_breaches(result: RunResult) -> list[str]:
    """Social norms the simulated run broke, read from its trajectory: talking over a person who is speaking,
    and coming so close that the safety layer had to step in."""
    traj = result.trajectory
    out = []
    for e in traj.events:
        if e.get("kind") != "say":
            continue
        t0, t1 = e["t"] + 1e-3, e["t"] + e.get("duration", 0.0) - 1e-3
        for pid, rec in traj.people.items():
            speaking = rec.get("speaking", [])
            if any(s and t0 <= t <= t1 for t, s in zip(traj.t, speaking)):
                out.append(f"spoke over {pid} at {e['t']:.1f} s")
                break
    stops = [i for i in result.interventions if i.get("kind") != "person_approached"]  # the person's doing
    if stops:
        out.append(f"{len(stops)} safety stop(s)")
    return out


def _in_order(wanted: list[str], called: list[str]) -> tuple[list[str], list[str]]:
    """(matched, missing): an ordered-subsequence match of ``wanted`` on the calls."""
    matched, missing, i = [], [], 0
    for skill in wanted:
        j = next((k for k in range(i, len(called)) if called[k] == skill), None)
        if j is None:
            missing.append(skill)
        else:
            matched.append(skill)
            i = j + 1
    return matched, missing


def _condition_unmet(result: RunResult) -> bool:
    """The run ended waiting for someone who never came (its last call a ``wait_for_person`` that found nobody)."""
    return bool(result.trace) and result.trace[-1]["skill"] == "wait_for_person" and result.trace[-1].get("result") is None


def critique(result: RunResult | None, procedure_skills: list[str], grounding=None,
             clause_skills: list[str] | None = None, conditional: bool = False, branched: bool = False) -> Critique:
    """Did the skills the procedure names run, in that order? (An ordered-subsequence match on the trace.) Did
    the actions the instruction's own clauses name (``clause_skills``: the motif each imperative clause reads as,
    genem.pipeline.compose) run, in that order? And do the run's calls carry what the instruction states (its
    grounding)? Each part present weighs the same; a run that did something beats one that only waited.
    ``conditional``: the program ends if nobody comes near; ``branched``: it does one thing or another by what the
    scene shows ("if nobody is in front of you, roll forward; if somebody is, beep"), so what the branch not taken
    names is rightly not in the run."""
    if result is None or not result.ok:
        why = result.error.message if result is not None and result.error else "did not run"
        return Critique(score=0.0, ran=False, matched=[], missing=procedure_skills, note=why)
    called = [c["skill"] for c in result.trace]
    unmet_condition = (conditional and _condition_unmet(result)) or branched
    if unmet_condition:  # what comes after the condition was rightly not done
        procedure_skills = [k for k in procedure_skills if k in called]
        clause_skills = [k for k in (clause_skills or []) if k in called]
    matched, missing = _in_order(procedure_skills, called)
    parts = []
    if procedure_skills or not clause_skills:
        parts.append(len(matched) / len(procedure_skills) if procedure_skills else 1.0)
    clause_note, not_done = "", []
    if clause_skills:
        done, not_done = _in_order(clause_skills, called)
        parts.append(len(done) / len(clause_skills))
        clause_note = f"; {len(done)}/{len(clause_skills)} of the instruction's actions" + (
            f" (not: {', '.join(not_done)})" if not_done else "")
    checks = value_checks(result, grounding) if grounding is not None else []
    if unmet_condition:  # the stated values belong to what was rightly not done; the prohibitions still hold
        checks = [(label, ok) for label, ok in checks if label.startswith("no ")]
    kept, stated = sum(ok for _, ok in checks), len(checks)
    if stated:
        parts.append(kept / stated)
    acted = unmet_condition or any(c["skill"] not in NOT_EXPRESSIVE for c in result.trace)
    breaches = norm_breaches(result)
    score = 0.5 + 0.45 * sum(parts) / len(parts) + (0.05 if acted else 0.0) - 0.1 * min(len(breaches), 3)
    note = "all procedure steps ran in order" if not missing else f"not run in order: {', '.join(missing)}"
    note += clause_note + (f"; broke a norm: {', '.join(breaches)}" if breaches else "")
    if stated:
        note += f"; {kept}/{stated} stated values in the calls"
    unmet = [f"not in the run: {label}" for label, ok in checks if not ok and not label.startswith("no ")]
    unmet += [f"ruled out but used: {label[3:]}" for label, ok in checks if not ok and label.startswith("no ")]
    unmet += [f"broke a norm: {b}" for b in breaches]
    if not acted:
        unmet.append("nothing expressive ran (only waiting and looking for people)")
    absent = list(dict.fromkeys(k for k in procedure_skills if k not in called))
    return Critique(score=round(score, 4), ran=True, matched=matched, missing=missing, note=note,
                    missing_actions=not_done, unmet=unmet, absent=absent)
