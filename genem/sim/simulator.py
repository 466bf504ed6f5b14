"""A deterministic kinematic simulator stepped at a fixed rate.

Design (what we chose, and why):

* **Kinematic, not dynamic.** Expressive behaviour is about timing and pose, not contact forces, so
  every degree of freedom is a position that moves towards its target at no more than its velocity
  limit. A motion therefore takes exactly the time its limits imply, and runs are repeatable bit for bit.
* **Fixed rate** (30 Hz by default). Each tick moves the people along their scripts, the joints and
  the base towards their goals, updates the light and records one trajectory sample.
* **Blocking and background activities.** Head, body, leg and base motions are goals the robot
  backend waits on (it steps the simulator until they settle); lights, sounds and non-waiting
  speech are activities with their own clocks that keep playing while later calls run, so a light
  can blink while the head nods.
* **Safety is injected.** The simulator asks a :class:`Guard` (the execution layer's safety layer)
  to clamp every joint target and speed and to approve every base step; it never decides policy itself.
* **Simulated time only.** Nothing sleeps; a time limit raises :class:`SimTimeExceeded`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable, Protocol

from genem.robots.common import COLORS
from genem.robots.description import RobotDescription
from genem.sim.trajectory import Trajectory
from genem.sim.world import PersonAgent, Scenario, Wall, speech_duration, wrap_angle

FACING_TOLERANCE = math.radians(40)


class SimTimeExceeded(Exception):
    """The simulated-time budget of a run was used up."""

    def __init__(self, limit: float):
        super().__init__(f"simulated time budget of {limit:g} s exceeded")
        self.limit = limit


class Guard(Protocol):
    """What the simulator needs from the safety layer."""

    def clamp_joint_target(self, joint: str, value: float, t: float) -> float: ...

    def clamp_speed(self, what: str, value: float, limit: float, t: float) -> float: ...

    def allow_base_step(self, x: float, y: float, new_x: float, new_y: float,
                        people: list[tuple[str, float, float]], walls: list[Wall], t: float) -> bool: ...


@dataclass(frozen=True)
class PersonView:
    """A read-only snapshot of a perceived person, as behaviour programs see it."""

    id: str
    x: float
    y: float
    distance: float
    bearing: float
    facing_robot: bool
    walking: bool
    waving: bool
    speaking: bool
    last_said: str


@dataclass
class JointState:
    position: float
    target: float
    velocity: float  # current speed cap, unit/s

    def step(self, dt: float) -> None:
        err = self.target - self.position
        max_step = self.velocity * dt
        self.position = self.target if abs(err) <= max_step else self.position + math.copysign(max_step, err)

    @property
    def settled(self) -> bool:
        return abs(self.target - self.position) < 1e-9


@dataclass
class LightState:
    """A light activity: colour and pattern with its own clock."""

    rgb: tuple[float, float, float] = (0.0, 0.0, 0.0)
    pattern: str = "off"
    brightness: float = 0.0
    start: float = 0.0
    duration: float = 0.0  # 0: until changed

    def active(self, t: float) -> bool:
        return self.pattern != "off" and (self.duration <= 0 or t - self.start < self.duration)

    def output(self, t: float) -> tuple[float, float, float]:
        if not self.active(t):
            return (0.0, 0.0, 0.0)
        phase = t - self.start
        if self.pattern == "blink":
            level = 1.0 if (phase % 0.5) < 0.25 else 0.0
        elif self.pattern == "pulse":
            level = 0.5 - 0.5 * math.cos(2 * math.pi * phase)
        elif self.pattern == "wave":
            level = 0.6 + 0.4 * math.sin(2 * math.pi * 1.5 * phase)
        else:
            level = 1.0
        k = self.brightness * level
        return (self.rgb[0] * k, self.rgb[1] * k, self.rgb[2] * k)


# --- base goals -------------------------------------------------------------------------------------------------


@dataclass
class TurnTo:
    yaw: float
    speed: float


@dataclass
class TurnBy:
    """Turn by a relative angle (which may exceed half a turn, unlike :class:`TurnTo`)."""

    remaining: float
    speed: float


@dataclass
class MoveTo:
    """Move to a point without turning (driving straight, backing up, or a legged robot strafing)."""

    x: float
    y: float
    speed: float


@dataclass
class Track:
    """Approach a person to a distance and face them, following if they move, until settled or timeout."""

    person: str
    distance: float
    speed: float
    turn_speed: float
    deadline: float


@dataclass
class BaseState:
    x: float = 0.0
    y: float = 0.0
    yaw: float = 0.0
    goals: list = field(default_factory=list)
    blocked: bool = False  # the last step was refused by the guard


class Simulator:
    def __init__(self, robot: RobotDescription, scenario: Scenario, guard: Guard, *, rate_hz: int = 30,
                 time_limit: float = 60.0):
        self.robot = robot
        self.scenario = scenario
        self.guard = guard
        self.rate_hz = rate_hz
        self.dt = 1.0 / rate_hz
        self.time_limit = time_limit
        self.tick = 0
        self.base = BaseState()
        start = robot.start_positions(scenario.robot_pose)  # the scenario's start pose, or every joint at rest
        self.joints = {j.name: JointState(start[j.name], start[j.name], j.max_velocity) for j in robot.joints}
        self.light = LightState()
        self.people = [PersonAgent(p) for p in scenario.people]
        # people inside the safety distance by their own motion (not noted again until they are out of it), and the
        # one the robot is backing off from (None: not backing off)
        self._too_close: set[str] = {p.id for p in self.people if self._distance(p) < self._limit()}
        self._backing_off: str | None = None
        self.speaking_until = -1.0
        self.sound_until = -1.0
        self.last_signal: float | None = None  # time the robot last spoke, sounded or lit up
        self.heard: list[tuple[float, str, str]] = []  # (t, person, text)
        self.trajectory = Trajectory(rate_hz=rate_hz, channel_names=self._channel_names(),
                                     people_ids=[p.id for p in self.people], robot=robot.name,
                                     scenario=scenario.name)
        self._record()

    # --- time -------------------------------------------------------------------------------------------------

    @property
    def t(self) -> float:
        return self.tick * self.dt

    def step(self) -> None:
        if self.t + self.dt > self.time_limit + 1e-9:
            raise SimTimeExceeded(self.time_limit)
        t = self.t
        robot_xy = (self.base.x, self.base.y)
        for person in self.people:
            for event in person.step(t, self.dt, robot_xy, self.last_signal):
                self.trajectory.events.append(event)
                self.heard.append((event["t"], event["person"], event["text"]))
        self._watch_people()
        for joint in self.joints.values():
            joint.step(self.dt)
        if self._backing_off is not None:
            self._step_back_off()
        else:
            self._step_base()
        self.tick += 1
        self._record()

    def run_until(self, done: Callable[[], bool], timeout: float | None = None) -> bool:
        """Step until ``done()`` holds (True) or ``timeout`` seconds of simulated time pass (False)."""
        end = None if timeout is None else self.t + timeout - 1e-9
        while not done():
            if end is not None and self.t >= end:
                return False
            self.step()
        return True

    def run_for(self, seconds: float) -> None:
        end = self.tick + round(seconds * self.rate_hz)
        while self.tick < end:
            self.step()

    # --- joints -----------------------------------------------------------------------------------------------

    def command_joints(self, targets: dict[str, float], speed: float | None = None,
                       speed_scale: float | None = None) -> None:
        """Set joint targets; ``speed`` (unit/s) or ``speed_scale`` (fraction of each joint's limit)."""
        for name, value in targets.items():
            spec = self.robot.joint(name)
            state = self.joints[name]
            state.target = self.guard.clamp_joint_target(name, value, self.t)
            wanted = spec.max_velocity * speed_scale if speed_scale is not None else (speed or spec.max_velocity)
            state.velocity = self.guard.clamp_speed(name, wanted, spec.max_velocity, self.t)

    def joints_settled(self, names: list[str] | None = None) -> bool:
        return all(self.joints[n].settled for n in (names or self.joints))

    # --- base -------------------------------------------------------------------------------------------------

    def command_base(self, *goals: TurnTo | TurnBy | MoveTo | Track) -> None:
        for g in goals:
            if isinstance(g, (TurnTo, TurnBy)):
                g.speed = self.guard.clamp_speed("base_turn", g.speed, self.robot.max_angular_speed, self.t)
            else:
                g.speed = self.guard.clamp_speed("base_drive", g.speed, self.robot.max_linear_speed, self.t)
            if isinstance(g, Track):
                g.turn_speed = self.guard.clamp_speed("base_turn", g.turn_speed, self.robot.max_angular_speed,
                                                      self.t)
        self.base.goals = list(goals)

    def base_idle(self) -> bool:
        return not self.base.goals and self._backing_off is None

    # --- a person who comes too close ---------------------------------------------------------------------------

    def _limit(self) -> float:
        limit = getattr(self.guard, "min_person_distance", None)
        return limit if isinstance(limit, (int, float)) else 0.0

    def _distance(self, person: PersonAgent) -> float:
        return math.hypot(person.x - self.base.x, person.y - self.base.y)

    def _back_off_axis(self, person: PersonAgent) -> float:
        """How much backing off along the robot's own heading (forwards or backwards, as every base can drive)
        moves it away from ``person``: the cosine of the angle between the heading and the way away from them."""
        d = self._distance(person)
        if d < 1e-9:
            return -1.0  # on top of the robot: straight back
        away_x, away_y = (self.base.x - person.x) / d, (self.base.y - person.y) / d
        return away_x * math.cos(self.base.yaw) + away_y * math.sin(self.base.yaw)

    def _watch_people(self) -> None:
        """Called after the people moved and before the robot does: a person now inside the safety distance
        closed the gap themselves (the guard never lets the robot's own step do it). The trajectory notes it
        (``person_closed_gap``), and the guard reacts: the base stops and, where it can, backs off."""
        react = getattr(self.guard, "person_closed_gap", None)
        limit = self._limit()
        if react is None or limit <= 0:
            return
        for person in self.people:
            d = self._distance(person)
            if d >= limit + 0.05:
                self._too_close.discard(person.id)
                continue
            if d >= limit or person.id in self._too_close:
                continue
            self._too_close.add(person.id)
            can = self.robot.max_linear_speed > 0 and abs(self._back_off_axis(person)) >= 0.3
            reaction = react(person.id, d, self.t, can)
            self.trajectory.events.append({"t": round(self.t, 4), "kind": "person_closed_gap", "person": person.id,
                                           "distance": round(d, 3), "limit": limit, "reaction": reaction,
                                           "robot_moving": bool(self.base.goals)})
            self.base.goals = []  # stop
            if "back off" in reaction:
                self._backing_off = person.id

    def _step_back_off(self) -> None:
        margin = getattr(self.guard, "back_off_margin", 0.1)
        person = self.person_agent(self._backing_off or "")
        b = self.base
        if person is None:
            self._backing_off = None
            return
        d = self._distance(person)
        axis = self._back_off_axis(person)
        if d >= self._limit() + margin or abs(axis) < 0.3:
            self._end_back_off(person, d, "clear" if d >= self._limit() + margin else "at its side")
            return
        speed = self.guard.clamp_speed("base_drive", self.robot.max_linear_speed * 0.5,
                                       self.robot.max_linear_speed, self.t)
        step = math.copysign(speed * self.dt, axis)
        if not self._try_move(b.x + math.cos(b.yaw) * step, b.y + math.sin(b.yaw) * step):
            self._end_back_off(person, d, "blocked")

    def _end_back_off(self, person: PersonAgent, distance: float, why: str) -> None:
        self.trajectory.events.append({"t": round(self.t, 4), "kind": "backed_off", "person": person.id,
                                       "distance": round(distance, 3), "ended": why})
        self._backing_off = None

    def _people_xy(self) -> list[tuple[str, float, float]]:
        return [(p.id, p.x, p.y) for p in self.people]

    def _try_move(self, nx: float, ny: float) -> bool:
        ok = self.guard.allow_base_step(self.base.x, self.base.y, nx, ny, self._people_xy(),
                                        self.scenario.walls, self.t)
        if ok:
            self.base.x, self.base.y = nx, ny
        self.base.blocked = not ok
        return ok

    def _turn(self, yaw: float, speed: float) -> bool:
        err = wrap_angle(yaw - self.base.yaw)
        step = speed * self.dt
        if abs(err) <= step:
            self.base.yaw = wrap_angle(yaw)
            return True
        self.base.yaw = wrap_angle(self.base.yaw + math.copysign(step, err))
        return False

    def _step_base(self) -> None:
        b = self.base
        if not b.goals:
            return
        goal = b.goals[0]
        done = False
        if isinstance(goal, TurnTo):
            done = self._turn(goal.yaw, goal.speed)
        elif isinstance(goal, TurnBy):
            step = min(abs(goal.remaining), goal.speed * self.dt)
            b.yaw = wrap_angle(b.yaw + math.copysign(step, goal.remaining))
            goal.remaining -= math.copysign(step, goal.remaining)
            done = abs(goal.remaining) < 1e-9
        elif isinstance(goal, MoveTo):
            dx, dy = goal.x - b.x, goal.y - b.y
            dist = math.hypot(dx, dy)
            step = goal.speed * self.dt
            if dist <= step:
                done = self._try_move(goal.x, goal.y)
            else:
                self._try_move(b.x + dx / dist * step, b.y + dy / dist * step)
            if b.blocked:
                done = True  # a refused step ends the motion: the robot stays where it is safe
        elif isinstance(goal, Track):
            done = self._step_track(goal)
        if done:
            b.goals.pop(0)

    def _step_track(self, g: Track) -> bool:
        b = self.base
        person = next((p for p in self.people if p.id == g.person), None)
        if person is None or self.t >= g.deadline:
            return True
        dx, dy = person.x - b.x, person.y - b.y
        dist = math.hypot(dx, dy)
        heading = math.atan2(dy, dx)
        facing = self._turn(heading, g.turn_speed)
        gap = dist - g.distance
        if gap > 0.05 and abs(wrap_angle(heading - b.yaw)) < math.radians(60):
            step = min(g.speed * self.dt, gap)
            self._try_move(b.x + math.cos(b.yaw) * step, b.y + math.sin(b.yaw) * step)
            if b.blocked:
                return facing
            return False
        settled = facing and gap <= 0.05 and not person.walking
        return settled

    # --- light, sound, speech ----------------------------------------------------------------------------------

    def set_light(self, color: str, pattern: str, brightness: float, duration: float) -> None:
        self.light = LightState(COLORS[color], pattern, brightness, self.t, duration)
        if pattern != "off" and brightness > 0:
            self.last_signal = self.t
        self.trajectory.events.append({"t": round(self.t, 4), "kind": "light", "color": color, "pattern": pattern,
                                       "brightness": brightness, "duration": duration})

    def lights_off(self) -> None:
        self.light = LightState()
        self.trajectory.events.append({"t": round(self.t, 4), "kind": "light", "color": "none", "pattern": "off",
                                       "brightness": 0.0, "duration": 0.0})

    def say(self, text: str) -> float:
        duration = speech_duration(text)
        start = max(self.t, self.speaking_until)  # utterances queue rather than overlap
        self.speaking_until = start + duration
        self.last_signal = self.t
        self.trajectory.events.append({"t": round(start, 4), "kind": "say", "text": text,
                                       "duration": round(duration, 4)})
        return self.speaking_until

    def play_sound(self, sound: str, duration: float) -> None:
        self.sound_until = self.t + duration
        self.last_signal = self.t
        self.trajectory.events.append({"t": round(self.t, 4), "kind": "sound", "sound": sound,
                                       "duration": duration})

    def background_busy(self) -> bool:
        """Whether a timed light, speech or a sound is still playing."""
        timed_light = self.light.duration > 0 and self.light.active(self.t)
        return timed_light or self.t < self.speaking_until or self.t < self.sound_until

    # --- perception -------------------------------------------------------------------------------------------

    def perceive(self) -> list[PersonView]:
        b = self.base
        views = []
        for p in self.people:
            dx, dy = p.x - b.x, p.y - b.y
            to_robot = math.atan2(-dy, -dx)
            views.append(PersonView(
                id=p.id, x=round(p.x, 4), y=round(p.y, 4), distance=round(math.hypot(dx, dy), 4),
                bearing=round(wrap_angle(math.atan2(dy, dx) - b.yaw), 4),
                facing_robot=abs(wrap_angle(p.yaw - to_robot)) < FACING_TOLERANCE,
                walking=p.walking, waving=p.waving, speaking=p.speaking(self.t), last_said=p.last_said))
        return sorted(views, key=lambda v: v.distance)

    def person_agent(self, person_id: str) -> PersonAgent | None:
        return next((p for p in self.people if p.id == person_id), None)

    # --- recording --------------------------------------------------------------------------------------------

    def _channel_names(self) -> list[str]:
        return ["base_x", "base_y", "base_yaw", *[j.name for j in self.robot.joints], "light_r", "light_g",
                "light_b"]

    def _record(self) -> None:
        r, g, b = self.light.output(self.t)
        values = [self.base.x, self.base.y, self.base.yaw, *[self.joints[j.name].position for j in self.robot.joints],
                  r, g, b]
        people = {p.id: (p.x, p.y, p.yaw, p.walking, p.waving, p.speaking(self.t)) for p in self.people}
        self.trajectory.append(self.t, values, people)
