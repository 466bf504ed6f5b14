"""The safety layer: limits that hold whatever a behaviour program asks for.

It sits between the robot backend and the simulator (the simulator calls it as its ``Guard``):
joint targets are clamped to their ranges, speeds to their limits, and a base step that would bring
the robot closer than ``min_person_distance`` to a person (or into a wall) is refused. Every
intervention is recorded with its time, so the trace shows where the layer stepped in.
"""

from __future__ import annotations

import math

from genem.robots.description import RobotDescription
from genem.sim.world import Wall

DEFAULT_MIN_PERSON_DISTANCE = 0.5  # m, centre to centre


class SafetyLayer:
    def __init__(self, robot: RobotDescription, min_person_distance: float = DEFAULT_MIN_PERSON_DISTANCE):
        self.robot = robot
        self.min_person_distance = min_person_distance
        self.interventions: list[dict] = []

    def _record(self, t: float, kind: str, **details) -> None:
        last = self.interventions[-1] if self.interventions else None
        if last is not None and last["kind"] == kind and all(last.get(k) == v for k, v in details.items()
                                                             if k not in ("requested", "applied", "distance")) \
                and t - last["t_last"] < 0.5:
            last["t_last"] = round(t, 4)  # the same intervention continuing: one entry, not one per tick
            last["ticks"] += 1
            return
        self.interventions.append({"t": round(t, 4), "t_last": round(t, 4), "ticks": 1, "kind": kind, **details})

    def clamp_joint_target(self, joint: str, value: float, t: float) -> float:
        spec = self.robot.joint(joint)
        if not math.isfinite(value):
            self._record(t, "joint_limit", joint=joint, requested=str(value), applied=spec.rest)
            return spec.rest
        clamped = min(spec.max, max(spec.min, value))
        if clamped != value:
            self._record(t, "joint_limit", joint=joint, requested=round(value, 4), applied=clamped)
        return clamped

    def clamp_speed(self, what: str, value: float, limit: float, t: float) -> float:
        if not math.isfinite(value) or value <= 0:
            self._record(t, "velocity_limit", what=what, requested=str(value), applied=limit * 0.5)
            return limit * 0.5
        if value > limit:
            self._record(t, "velocity_limit", what=what, requested=round(value, 4), applied=limit)
            return limit
        return value

    def allow_base_step(self, x: float, y: float, new_x: float, new_y: float,
                        people: list[tuple[str, float, float]], walls: list[Wall], t: float) -> bool:
        for pid, px, py in people:
            d_new = math.hypot(new_x - px, new_y - py)
            if d_new < self.min_person_distance and d_new < math.hypot(x - px, y - py):
                self._record(t, "person_distance", person=pid, distance=round(d_new, 3),
                             limit=self.min_person_distance)
                return False
        for i, wall in enumerate(walls):
            d_new = wall.distance_to(new_x, new_y)
            if d_new < self.robot.radius and d_new < wall.distance_to(x, y):
                self._record(t, "wall", wall=i, distance=round(d_new, 3))
                return False
        return True
