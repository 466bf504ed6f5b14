"""What the studio's API answers about a behaviour, built from the record and the last run; and the preview a
slider asks for: the program with new parameter values, checked and run exactly as `Behaviour.tune` does,
without keeping a round."""

from __future__ import annotations

from genem.execution.runner import RunResult
from genem.pipeline.behaviour import Behaviour, BehaviourError, Round, current_round
from genem.sim.render import bodies as scene
from genem.studio.params import parameter_specs

MAX_TRACE_CALLS = 3000  # calls sent to the browser (the trace file keeps them all)
STAGE_AGENTS = {"grounding": "grounding (rules, no model)", "instruction": "instruction agent",
                "procedure": "procedure agent", "code": "code agent and critic", "feedback": "feedback agent"}
STAGE_LABELS = {"grounding": "what the instruction states", "instruction": "how a person would express it",
                "procedure": "what the robot will do", "code": "the program"}


def _stage_timing(rnd: Round, agent: str) -> dict:
    record = rnd.stages.get(agent)
    if record is None or not record.attempts:
        return {"seconds": 0.0, "tokens": 0, "attempts": 0}
    return {"seconds": round(record.seconds, 3), "tokens": record.completion_tokens,
            "attempts": len(record.attempts)}


def stage_output(stage: str, rnd: Round) -> dict:
    """A stage's output as the CLI prints it (genem.cli._show_stage), for the stage stream."""
    out: dict = {"stage": stage, "agent": STAGE_AGENTS.get(stage, stage), "label": STAGE_LABELS.get(stage, stage)}
    if stage == "grounding" and rnd.grounding is not None:
        from genem.pipeline.grounding import Grounding

        out["text"] = Grounding(**rnd.grounding).summary()
        out["refused"] = list(rnd.refused)
    elif stage == "instruction" and rnd.h:
        out.update(reasoning=rnd.h.get("h_cot", ""), text=rnd.h.get("h_exp", ""), **_stage_timing(rnd, "instruction"))
    elif stage == "procedure" and rnd.r:
        out.update(reasoning=rnd.r.get("r_cot", ""), text=rnd.r.get("r_exp", ""), skills=rnd.r.get("skills", []),
                   **_stage_timing(rnd, "procedure"))
    elif stage == "code":
        chosen = rnd.candidates[rnd.chosen] if rnd.chosen is not None and rnd.candidates else None
        how = ("assembled from the procedure" if chosen and chosen.assembled
               else "composed from the instruction's clauses" if chosen and chosen.composed
               else f"adapted from example '{chosen.example}'" if chosen and chosen.example else "")
        agent = "end_to_end" if "end_to_end" in rnd.stages else "codegen"
        out.update(code=rnd.code, how=how, ok=rnd.ok, missing=list(rnd.missing),
                   candidates=len(rnd.candidates), **_stage_timing(rnd, agent))
    return out


def round_view(rnd: Round) -> dict:
    return {"index": rnd.index, "kind": rnd.kind, "text": rnd.text, "ok": rnd.ok, "error": rnd.error,
            "error_kind": rnd.error_kind, "seconds": rnd.seconds, "diff": rnd.diff, "missing": list(rnd.missing),
            "plan": rnd.plan, "edits": list(rnd.edits), "refused": list(rnd.refused), "preference": rnd.preference,
            "code": rnd.code,
            "stages": {name: {"seconds": round(rec.seconds, 3), "tokens": rec.completion_tokens,
                              "attempts": len(rec.attempts), "error": rec.error}
                       for name, rec in rnd.stages.items()}}


def callable_signatures(behaviour: Behaviour, code: str) -> dict:
    return {c.name: c.signature for c in behaviour.callable(code)}


def controls(behaviour: Behaviour) -> tuple[str | None, list[dict]]:
    """The behaviour function's name and one control per parameter (genem.studio.params)."""
    from genem.execution import validate
    from genem.robots import load_robot

    current = current_round(behaviour.record)
    if current is None or not current.code:
        return None, []
    robot = load_robot(behaviour.record.robot)
    learned = callable_signatures(behaviour, current.code)
    try:
        program = validate(current.code, robot, learned=learned)
    except Exception:  # noqa: BLE001 - a program that no longer validates (a skill it calls removed) has no controls
        return None, []
    return program.entry, parameter_specs(current.code, program.params, robot, learned)


def behaviour_view(bid: str, behaviour: Behaviour, folder, hand_edit: dict | None = None,
                   busy: bool = False) -> dict:
    rec = behaviour.record
    entry, params = controls(behaviour)
    current = current_round(rec)
    return {"id": bid, "folder": str(folder), "instruction": rec.instruction, "robot": rec.robot,
            "scenario": rec.scenario, "backend": rec.backend, "model": rec.model, "mode": rec.mode,
            "strategy": rec.strategy, "seed": rec.seed, "created": rec.created, "record_id": rec.id,
            "ok": behaviour.ok, "ran": behaviour.ran, "missing": behaviour.missing, "error": behaviour.error,
            "code": current.code if current else rec.last.code, "current_round": current.index if current else None,
            "entry": entry, "params": params, "rounds": [round_view(r) for r in rec.rounds],
            "undone": [{"index": r.index, "kind": r.kind, "text": r.text} for r in rec.undone],
            "feedback_rounds": sum(r.kind == "feedback" and r.ok for r in rec.rounds),
            "can_undo": len(rec.rounds) >= 2, "hand_edit": hand_edit, "busy": busy,
            "render": list(rec.render), "stages": recorded_stages(rec.last)}


def recorded_stages(rnd: Round) -> list[dict]:
    """The stage outputs a round recorded, as the stage stream showed them (for a behaviour opened later)."""
    out = []
    if rnd.grounding is not None:
        out.append(stage_output("grounding", rnd))
    if rnd.kind == "feedback" and rnd.plan:
        out.append({"stage": "feedback", "agent": STAGE_AGENTS["feedback"], "label": "the change asked for",
                    "reasoning": rnd.plan.get("f_cot", ""), "text": rnd.plan.get("f_hat", ""),
                    **_stage_timing(rnd, "feedback")})
    if rnd.h:
        out.append(stage_output("instruction", rnd))
    if rnd.r:
        out.append(stage_output("procedure", rnd))
    if rnd.code or rnd.candidates:
        out.append(stage_output("code", rnd))
    return out


def run_view(result: RunResult | None, code: str | None = None) -> dict:
    """What the 3D view, the captions, the timeline and the plots draw: the trajectory, the trace (calls with
    their lines and times), the MuJoCo scene's geometry and the per-frame body poses."""
    if result is None:
        return {"trajectory": None}
    traj = result.trajectory
    if not traj.t:  # stopped before the first tick: nothing to draw
        return {"trajectory": None, "ok": result.ok, "error": str(result.error) if result.error else None}
    calls = result.trace[:MAX_TRACE_CALLS]
    return {"ok": result.ok, "error": str(result.error) if result.error else None,
            "error_line": result.error.line if result.error else None,
            "behaviour": result.program.entry, "params": result.params, "duration": traj.duration,
            "trajectory": traj.to_dict(), "calls": calls, "calls_total": len(result.trace),
            "interventions": result.interventions, "code": code if code is not None else result.program.source,
            "geometry": scene.geometry(traj), "frames": scene.frames(traj)}


def preview(behaviour: Behaviour, params: dict) -> tuple[str, RunResult]:
    """The current program with ``params`` as its defaults, checked and run as Behaviour.tune does, without
    keeping a round. ParameterRejected for a wrong name or type; a run that stops is returned as it is (its
    error says where), and a commit of the same values would be refused."""
    from genem.execution import run_program, validate
    from genem.execution.runner import check_params
    from genem.pipeline.codegen import apply_parameters
    from genem.robots import load_robot

    current = current_round(behaviour.record)
    if current is None:
        raise BehaviourError("the behaviour has no working program")
    learned = behaviour.callable(current.code)
    program = validate(current.code, load_robot(behaviour.record.robot),
                       learned={c.name: c.signature for c in learned})
    check_params(program, params)
    code = apply_parameters(current.code, program.entry, params)
    return code, run_program(code, behaviour.record.robot, behaviour.record.scenario or "empty", learned=learned)
