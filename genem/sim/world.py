"""The world: a floor, optional walls, and people who follow scripts.

People are scripted agents, not planners: each runs its list of actions in order (walk to a point,
stand, turn to the robot, wave, say a line, wait until a time or until the robot signals to them).
Everything is deterministic: the same scenario always produces the same people trajectories,
except where a script waits for the robot, which is the point of those scenarios.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Literal

WALK_SPEED = 1.0  # m/s
WORDS_PER_SECOND = 2.5


def speech_duration(text: str) -> float:
    """How long saying ``text`` takes, in seconds (used for robot and people alike)."""
    return max(0.6, len(text.split()) / WORDS_PER_SECOND)


@dataclass(frozen=True)
class Walk:
    x: float
    y: float
    speed: float = WALK_SPEED
    kind: Literal["walk"] = "walk"


@dataclass(frozen=True)
class Stand:
    seconds: float
    kind: Literal["stand"] = "stand"


@dataclass(frozen=True)
class FaceRobot:
    kind: Literal["face_robot"] = "face_robot"


@dataclass(frozen=True)
class Turn:
    yaw: float
    kind: Literal["turn"] = "turn"


@dataclass(frozen=True)
class Wave:
    seconds: float = 2.0
    kind: Literal["wave"] = "wave"


@dataclass(frozen=True)
class Say:
    text: str
    kind: Literal["say"] = "say"


@dataclass(frozen=True)
class Until:
    """Hold still until an absolute simulated time."""

    t: float
    kind: Literal["until"] = "until"


@dataclass(frozen=True)
class AwaitSignal:
    """Hold still until the robot signals (speech, sound or a light) while within ``within`` metres."""

    within: float = 3.0
    timeout: float = 30.0
    kind: Literal["await_signal"] = "await_signal"


Action = Walk | Stand | FaceRobot | Turn | Wave | Say | Until | AwaitSignal


@dataclass
class PersonSpec:
    id: str
    x: float
    y: float
    yaw: float
    script: list[Action] = field(default_factory=list)


@dataclass(frozen=True)
class Wall:
    x0: float
    y0: float
    x1: float
    y1: float

    def distance_to(self, x: float, y: float) -> float:
        dx, dy = self.x1 - self.x0, self.y1 - self.y0
        length2 = dx * dx + dy * dy
        u = 0.0 if length2 == 0 else max(0.0, min(1.0, ((x - self.x0) * dx + (y - self.y0) * dy) / length2))
        return math.hypot(x - (self.x0 + u * dx), y - (self.y0 + u * dy))


@dataclass
class Scenario:
    name: str
    summary: str
    people: list[PersonSpec] = field(default_factory=list)
    walls: list[Wall] = field(default_factory=list)
    # the named start pose of the robot (a key of RobotDescription.poses, e.g. "asleep"); None: joints at rest.
    # The light always starts off.
    robot_pose: str | None = None


def wrap_angle(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


class PersonAgent:
    """Runs one person's script, one simulation tick at a time."""

    TURN_RATE = 3.0  # rad/s

    def __init__(self, spec: PersonSpec):
        self.id = spec.id
        self.x, self.y, self.yaw = spec.x, spec.y, spec.yaw
        self.script = list(spec.script)
        self.index = 0
        self.action_started: float | None = None
        self.walking = bool(self.script) and isinstance(self.script[0], Walk)  # as perceived before the first tick
        self.waving = False
        self.speaking_until = -1.0
        self.last_said = ""
        self.utterances: list[tuple[float, str]] = []

    def speaking(self, t: float) -> bool:
        return t < self.speaking_until

    def _turn_towards(self, yaw: float, dt: float) -> bool:
        err = wrap_angle(yaw - self.yaw)
        step = self.TURN_RATE * dt
        if abs(err) <= step:
            self.yaw = yaw
            return True
        self.yaw = wrap_angle(self.yaw + math.copysign(step, err))
        return False

    def step(self, t: float, dt: float, robot_xy: tuple[float, float], robot_signalled: float | None) -> list[dict]:
        """Advance by ``dt``; returns events (a line said) that happened in this tick."""
        events: list[dict] = []
        self.walking = False
        self.waving = False
        while self.index < len(self.script):
            action = self.script[self.index]
            if self.action_started is None:
                self.action_started = t
            done = self._run(action, t, dt, robot_xy, robot_signalled, events)
            if not done:
                return events
            self.index += 1
            self.action_started = None
            if action.kind == "walk" and not self.walking:
                continue  # a walk that needed no step takes no time
            if action.kind in ("walk", "stand", "wave", "until", "await_signal"):
                return events  # time-consuming actions end the tick
        return events

    def _run(self, a: Action, t: float, dt: float, robot_xy, robot_signalled, events) -> bool:
        started = self.action_started if self.action_started is not None else t
        if isinstance(a, Walk):
            dx, dy = a.x - self.x, a.y - self.y
            dist = math.hypot(dx, dy)
            step = a.speed * dt
            if dist <= step + 1e-6:  # arrive this tick (float drift must not leave a sliver for the next)
                if dist > 1e-9:
                    self.yaw = math.atan2(dy, dx)
                    self.walking = True
                self.x, self.y = a.x, a.y
                return True
            self.yaw = math.atan2(dy, dx)
            self.walking = True
            self.x += dx / dist * step
            self.y += dy / dist * step
            return False
        if isinstance(a, Stand):
            return t - started >= a.seconds
        if isinstance(a, FaceRobot):
            return self._turn_towards(math.atan2(robot_xy[1] - self.y, robot_xy[0] - self.x), dt)
        if isinstance(a, Turn):
            return self._turn_towards(a.yaw, dt)
        if isinstance(a, Wave):
            self.waving = t - started < a.seconds
            return not self.waving
        if isinstance(a, Say):
            self.last_said = a.text
            self.speaking_until = t + speech_duration(a.text)
            self.utterances.append((t, a.text))
            events.append({"t": round(t, 4), "kind": "person_say", "person": self.id, "text": a.text})
            return True
        if isinstance(a, Until):
            return t >= a.t
        if isinstance(a, AwaitSignal):
            near = math.hypot(robot_xy[0] - self.x, robot_xy[1] - self.y) <= a.within
            signalled = robot_signalled is not None and robot_signalled >= started and near
            return signalled or t - started >= a.timeout
        raise TypeError(f"unknown action {a!r}")
