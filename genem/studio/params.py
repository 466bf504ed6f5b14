"""The controls for a behaviour's parameters: each parameter of the behaviour function with its type, its
current value and the range it may take, read from the robot description the way `genem tune` and the code
agent check it (a parameter passed to a skill's argument inherits that argument's range, or its choices)."""

from __future__ import annotations

import ast
import math

from genem.pipeline.codegen import inherited_ranges
from genem.pipeline.grounding import feeds
from genem.robots.description import RobotDescription, Skill


def _nice_step(span: float) -> float:
    raw = span / 200
    if raw <= 0:
        return 0.01
    exp = math.floor(math.log10(raw))
    for m in (1, 2, 5, 10):
        if m * 10 ** exp >= raw:
            return float(f"{m * 10 ** exp:.6g}")
    return raw


def parameter_specs(code: str, params: dict, robot: RobotDescription,
                    callable_skills: dict[str, Skill] | None = None) -> list[dict]:
    """One control per parameter: {name, type (int, float, bool, choice, str, other), value, and for numbers
    min, max, step, ranged (True when the range comes from the robot description, False when it is only a
    span around the value), for choices the choices; unit and doc of the argument it feeds, feeds: where}."""
    signatures = {s.name: s for s in robot.skills} | dict(callable_skills or {})
    try:
        uses = feeds(ast.parse(code), params)
    except SyntaxError:
        uses = {p: [] for p in params}
    ranges = inherited_ranges(code, params, robot, callable_skills)
    specs = []
    for name, value in params.items():
        fed = []
        for callee, arg in uses.get(name, []):
            spec = signatures.get(callee)
            p = next((x for x in spec.params if x.name == arg.lstrip("-")), None) if spec else None
            if p is not None:
                fed.append((f"{callee}({arg.lstrip('-')}=)", p))
        unit = next((p.unit for _, p in fed if p.unit), None)
        doc = next((p.doc for _, p in fed if p.doc), "")
        item = {"name": name, "value": value, "feeds": [w for w, _ in fed], "unit": unit, "doc": doc}
        if isinstance(value, bool):
            item["type"] = "bool"
        elif isinstance(value, (int, float)):
            item["type"] = "int" if isinstance(value, int) else "float"
            lo, hi = ranges.get(name, (-math.inf, math.inf))
            item["ranged"] = math.isfinite(lo) and math.isfinite(hi)
            span = max(abs(value) * 2, 1.0 if item["type"] == "float" else 4)
            if not math.isfinite(lo):
                lo = 0 if value >= 0 and (not math.isfinite(hi) or hi > 0) else min(value, hi) - span
            if not math.isfinite(hi):
                hi = max(value, lo) + span
            if item["type"] == "int":
                lo, hi = math.ceil(lo), math.floor(hi)
            item.update(min=lo, max=hi, step=1 if item["type"] == "int" else _nice_step(hi - lo))
        elif isinstance(value, str):
            choices = None
            for _, p in fed:
                if p.type == "choice" and p.choices:
                    choices = [c for c in (choices or p.choices) if c in p.choices]
            if choices:
                item.update(type="choice", choices=choices)
            else:
                item.update(type="str", max_length=min([p.max_length or 200 for _, p in fed] or [200]))
        else:
            item["type"] = "other"
        specs.append(item)
    return specs
