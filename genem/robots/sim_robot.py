"""The simulated body behind a robot description: each skill as a method that drives the simulator.

Methods take exactly the skill's parameters, already checked by the executor. Blocking skills step the
simulator until their motion settles; background skills start an activity and return at once.
"""

from __future__ import annotations

import math

from genem.robots.common import SOUND_DURATION_S
from genem.robots.description import RobotDescription
from genem.sim.simulator import MoveTo, PersonView, Simulator, Track, TurnBy, TurnTo


class SimRobot:
    description: RobotDescription

    def __init__(self, sim: Simulator):
        self.sim = sim

    # --- helpers ----------------------------------------------------------------------------------------------

    # A motion command takes at least one control tick, even if already on target, so that a polling
    # loop of motions always advances simulated time (and meets the time budget, not only the call budget).

    def _wait_joints(self, names: list[str]) -> None:
        self.sim.step()
        self.sim.run_until(lambda: self.sim.joints_settled(names))

    def _wait_base(self) -> None:
        self.sim.step()
        self.sim.run_until(self.sim.base_idle)

    def _live(self, person: PersonView):
        agent = self.sim.person_agent(person.id)
        return (agent.x, agent.y) if agent is not None else (person.x, person.y)

    def _heading_to(self, x: float, y: float) -> float:
        return math.atan2(y - self.sim.base.y, x - self.sim.base.x)

    # --- perception -------------------------------------------------------------------------------------------

    def get_people(self) -> list[PersonView]:
        return self.sim.perceive()

    def nearest_person(self) -> PersonView | None:
        people = self.sim.perceive()
        return people[0] if people else None

    def wait_for_person(self, max_distance: float, timeout: float) -> PersonView | None:
        def near() -> bool:
            people = self.sim.perceive()
            return bool(people) and people[0].distance <= max_distance

        return self.sim.perceive()[0] if self.sim.run_until(near, timeout) else None

    def listen(self, timeout: float) -> str:
        heard_before = len(self.sim.heard)
        if self.sim.run_until(lambda: len(self.sim.heard) > heard_before, timeout):
            return self.sim.heard[heard_before][2]
        return ""

    def wait(self, seconds: float) -> None:
        self.sim.run_for(seconds)

    # --- base -------------------------------------------------------------------------------------------------

    def rotate(self, angle: float, speed: float) -> None:
        self.sim.command_base(TurnBy(angle, speed))
        self._wait_base()

    def face_person(self, person: PersonView, speed: float) -> None:
        self.sim.command_base(TurnTo(self._heading_to(*self._live(person)), speed))
        self._wait_base()

    def face_heading(self, heading: float, speed: float) -> None:
        self.sim.command_base(TurnTo(heading, speed))
        self._wait_base()

    def face_point(self, x: float, y: float, speed: float) -> None:
        if math.hypot(x - self.sim.base.x, y - self.sim.base.y) > 1e-3:
            self.sim.command_base(TurnTo(self._heading_to(x, y), speed))
            self._wait_base()

    def navigate_to(self, x: float, y: float, speed: float) -> None:
        if math.hypot(x - self.sim.base.x, y - self.sim.base.y) > 1e-3:
            self.sim.command_base(TurnTo(self._heading_to(x, y), self.description.max_angular_speed * 0.7),
                                  MoveTo(x, y, speed))
            self._wait_base()

    def navigate_to_person(self, person: PersonView, distance: float, speed: float, timeout: float) -> None:
        self.sim.command_base(Track(person.id, distance, speed, self.description.max_angular_speed * 0.7,
                                    self.sim.t + timeout))
        self._wait_base()

    def _drive(self, forward: float, left: float, speed: float) -> None:
        b = self.sim.base
        c, s = math.cos(b.yaw), math.sin(b.yaw)
        self.sim.command_base(MoveTo(b.x + c * forward - s * left, b.y + s * forward + c * left, speed))
        self._wait_base()

    # --- light and sound --------------------------------------------------------------------------------------

    def _light(self, color: str, pattern: str, brightness: float, duration: float) -> None:
        if pattern == "off":
            self.sim.lights_off()
        else:
            self.sim.set_light(color, pattern, brightness, duration)

    def play_sound(self, sound: str) -> None:
        self.sim.play_sound(sound, SOUND_DURATION_S[sound])
