"""Validate a behaviour program, run it on a simulated robot in a scenario, and collect what happened."""

from __future__ import annotations

import ast
from dataclasses import dataclass, field
from typing import Any

from genem.execution import isolation
from genem.execution.errors import ParameterRejected, ProgramError, ProgramRejected, RunStopped
from genem.execution.safety import DEFAULT_MIN_PERSON_DISTANCE, SafetyLayer
from genem.execution.sandbox import Counters, Limits, Sandbox, runtime_error, wall_clock
from genem.execution.signatures import describe
from genem.execution.validator import Program, parse, validate
from genem.robots import robot_class
from genem.robots.description import Skill
from genem.sim.scenarios import get_scenario
from genem.sim.simulator import PersonView, SimTimeExceeded, Simulator
from genem.sim.trajectory import Trajectory

@dataclass(frozen=True)
class LearnedCode:
    """A learned skill as the executor needs it: its name, its validated source and its typed signature."""

    name: str
    source: str
    signature: Skill


SETTLE_S = 5.0  # how long background activities may play on after the program returns
TAIL_S = 0.5


@dataclass
class RunResult:
    robot: str
    scenario: str
    program: Program
    params: dict[str, Any]
    trajectory: Trajectory
    trace: list[dict] = field(default_factory=list)
    interventions: list[dict] = field(default_factory=list)
    error: ProgramError | None = None

    @property
    def ok(self) -> bool:
        return self.error is None

    def called(self, skill: str) -> list[dict]:
        return [c for c in self.trace if c["skill"] == skill]

    def trace_dict(self) -> dict:
        return {"robot": self.robot, "scenario": self.scenario, "behaviour": self.program.entry,
                "params": self.params, "ok": self.ok, "error": self.error.model_dump() if self.error else None,
                "duration_s": self.trajectory.duration, "calls": self.trace, "interventions": self.interventions}


def _jsonable(value: Any) -> Any:
    if isinstance(value, PersonView):
        return {"person": value.id, "distance": value.distance}
    if isinstance(value, (list, tuple)):
        return [_jsonable(v) for v in value]
    if isinstance(value, dict):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if value is None or isinstance(value, (bool, int, float, str)):
        return value
    return describe(value)


def defined_functions(source: str) -> set[str]:
    try:
        tree = parse(source)
    except ProgramRejected:
        return set()  # validate() reports it
    return {n.name for n in tree.body if isinstance(n, ast.FunctionDef)}


def check_params(program: Program, params: dict[str, Any] | None) -> dict[str, Any]:
    """The behaviour function's defaults with ``params`` applied; each override must match its default's type."""
    merged = dict(program.params)
    errors = []
    for key, value in (params or {}).items():
        if key not in program.params:
            errors.append(ProgramError(code="unknown-parameter", call=program.entry, argument=key,
                                       message=f"behaviour '{program.entry}' has no parameter '{key}'; it has: "
                                               f"{', '.join(program.params) or 'none'}",
                                       expected=", ".join(program.params), given=key))
            continue
        default = program.params[key]
        numeric = (int, float)
        ok = (default is None or (isinstance(default, bool) and isinstance(value, bool))
              or (not isinstance(default, bool) and isinstance(default, numeric) and isinstance(value, numeric)
                  and not isinstance(value, bool))
              or (isinstance(default, str) and isinstance(value, str)))
        if not ok:
            errors.append(ProgramError(code="parameter-type", call=program.entry, argument=key,
                                       message=f"parameter '{key}' expects {type(default).__name__}, got "
                                               f"{describe(value)}",
                                       expected=type(default).__name__, given=describe(value)))
        merged[key] = value
    if errors:
        raise ParameterRejected(errors)
    return merged


MIN_PERSON_DISTANCE = 0.3  # the safety layer's distance to people cannot be set below this (or switched off)


def _check_guards(limits: Limits, min_person_distance: float) -> None:
    """NaN or zero would switch a guard off (NaN compares false with everything): refuse them."""
    import math

    for name, value in (("sim_time_s", limits.sim_time_s), ("wall_time_s", limits.wall_time_s)):
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
            raise ValueError(f"Limits.{name} must be a positive, finite number of seconds, not {value!r}")
    for name in ("steps", "recursion", "skill_calls"):
        value = getattr(limits, name)
        if not (isinstance(value, int) and value > 0):
            raise ValueError(f"Limits.{name} must be a positive whole number, not {value!r}")
    if not (isinstance(min_person_distance, (int, float)) and math.isfinite(min_person_distance)
            and min_person_distance >= MIN_PERSON_DISTANCE):
        raise ValueError(f"min_person_distance must be at least {MIN_PERSON_DISTANCE} m, not {min_person_distance!r}")


def run_program(source: str, robot: str = "mobile", scenario: str = "empty", *, name: str | None = None,
                params: dict[str, Any] | None = None, limits: Limits | None = None,
                min_person_distance: float = DEFAULT_MIN_PERSON_DISTANCE, learned: list[LearnedCode] | None = None,
                rate_hz: int = 30) -> RunResult:
    """Validate and run ``source``. Raises :class:`ProgramRejected` if it does not pass the checks;
    a problem while running ends the run and is returned in ``RunResult.error``.

    ``learned`` skills (dependencies first) may be called by the program and by each other; each runs in its
    own closed namespace, under the same budgets, and its calls appear in the trace."""
    limits = limits or Limits()
    _check_guards(limits, min_person_distance)
    body_cls = robot_class(robot)
    world = get_scenario(scenario)
    description = body_cls.description
    own = defined_functions(source)  # a program's own function shadows a learned skill of the same name
    learned = [lc for lc in learned or [] if lc.name not in own]
    signatures = {lc.name: lc.signature for lc in learned}
    program = validate(source, description, name=name, learned=signatures)
    merged = check_params(program, params)
    safety = SafetyLayer(description, min_person_distance)
    sim = Simulator(description, world, safety, rate_hz=rate_hz, time_limit=limits.sim_time_s)
    body = body_cls(sim)
    trace: list[dict] = []
    skills = {s.name: s for s in description.skills}
    impls: dict[str, Any] = {}

    def call_skill(skill: Skill, bound: dict, line: int | None) -> Any:
        entry = {"i": len(trace), "skill": skill.name, "line": line, "args": _jsonable(bound),
                 "t_start": round(sim.t, 4)}
        if skill.name in impls:
            entry["learned"] = True
        trace.append(entry)
        before = len(safety.interventions)
        try:
            result = impls[skill.name](**bound) if skill.name in impls else getattr(body, skill.name)(**bound)
        finally:
            entry["t_end"] = round(sim.t, 4)
            entry["interventions"] = [dict(x) for x in safety.interventions[before:]]
        entry["result"] = _jsonable(result)
        return result

    result = RunResult(robot=robot, scenario=scenario, program=program, params=merged, trajectory=sim.trajectory,
                       trace=trace, interventions=safety.interventions)

    if not isolation.enabled():
        _execute(result, program, description, learned, skills, signatures, call_skill, impls, limits, merged, sim)
        return result

    def work() -> tuple:
        with wall_clock(limits.wall_time_s, counters):
            _execute(result, program, description, learned, skills, signatures, call_skill, impls, limits, merged,
                     sim, counters)
        # what the run made, not the program (its tree, however deep, stays on this side)
        return result.trajectory, result.trace, result.interventions, result.error

    counters = Counters()
    try:
        result.trajectory, result.trace, result.interventions, result.error = isolation.run_isolated(
            work, limits.wall_time_s)
    except isolation.IsolatedFailure as e:  # nothing came back: the run as it stood before it started
        result.error = ProgramError(code=f"budget-{e.kind}", message=str(e))
    return result


def _execute(result: RunResult, program, description, learned, skills, signatures, call_skill, impls, limits,
             merged, sim, counters: Counters | None = None) -> None:
    """Run the validated program to the end of its simulated time (in the child process when isolated)."""
    sandbox = Sandbox(program, {**skills, **signatures}, call_skill, limits, counters)
    try:
        known: dict[str, Skill] = {}
        for lc in learned:  # dependencies first; each sees the robot's skills and the learned skills before it
            inner = validate(lc.source, description, name=lc.name, learned=known)
            impls[lc.name] = Sandbox(inner, {**skills, **known}, call_skill, limits, counters=sandbox.counters,
                                     filename=f"<skill:{lc.name}>").define()
            known[lc.name] = lc.signature
        sandbox.run(merged)
    except SimTimeExceeded as e:
        result.error = ProgramError(code="budget-time", message=str(e), line=runtime_error(e).line)
    except RunStopped as e:
        result.error = e.error
    except Exception as e:  # noqa: BLE001 - any failure of untrusted code ends the run, never the host
        result.error = runtime_error(e)
    if result.error is None:
        try:
            sim.run_until(lambda: not sim.background_busy(), timeout=SETTLE_S)
            sim.run_for(TAIL_S)
        except SimTimeExceeded:
            pass
