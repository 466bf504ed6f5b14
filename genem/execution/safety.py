"""The safety layer: limits that hold whatever a behaviour program asks for.

It sits between the robot backend and the simulator (the simulator calls it as its ``Guard``):
joint targets are clamped to their ranges, speeds to their limits, and a base step that would bring
the robot closer than ``min_person_distance`` to a person (or into a wall) is refused. A person who
walks closer than that to the robot themselves makes the base stop and, where it can, back off.
Every intervention is recorded with its time, so the trace shows where the layer stepped in.
"""

from __future__ import annotations

import math

from genem.robots.description import RobotDescription
from genem.sim.world import Wall

DEFAULT_MIN_PERSON_DISTANCE = 0.5  # m, centre to centre
BACK_OFF_MARGIN = 0.1  # m: a robot that backs off from a person who came too close stops this far beyond the limit


class SafetyLayer:
    def __init__(self, robot: RobotDescription, min_person_distance: float = DEFAULT_MIN_PERSON_DISTANCE):
        self.robot = robot
        self.min_person_distance = min_person_distance
        self.back_off_margin = BACK_OFF_MARGIN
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

    def person_closed_gap(self, person: str, distance: float, t: float, can_back_off: bool) -> str:
        """A person came closer than ``min_person_distance`` to the robot by their own motion (the robot's own
        steps never do: allow_base_step refuses them). The reaction: the base stops, and backs off to the limit +
        BACK_OFF_MARGIN if it can (``can_back_off``: the person is ahead or behind, not at its side); recorded as a
        ``person_approached`` intervention, apart from ``person_distance`` (the robot driving at a person)."""
        reaction = "stop, back off" if can_back_off else "stop"
        self._record(t, "person_approached", person=person, distance=round(distance, 3),
                     limit=self.min_person_distance, reaction=reaction)
        return reaction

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
