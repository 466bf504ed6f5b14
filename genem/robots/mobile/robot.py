"""The mobile robot's skills on the simulator."""

from __future__ import annotations

import math

from genem.robots.mobile.config import DESCRIPTION
from genem.robots.sim_robot import SimRobot
from genem.sim.simulator import PersonView
from genem.sim.world import wrap_angle

HEAD_HEIGHT = 1.2  # m
FACE_HEIGHT = 1.6  # m


class MobileRobot(SimRobot):
    description = DESCRIPTION

    def _head(self, speed: float, **targets: float) -> None:
        self.sim.command_joints(targets, speed=speed)
        self._wait_joints(list(targets))

    def pan_head(self, angle: float, speed: float) -> None:
        self._head(speed, head_pan=angle)

    def tilt_head(self, angle: float, speed: float) -> None:
        self._head(speed, head_tilt=angle)

    def look_at_person(self, person: PersonView, speed: float) -> None:
        x, y = self._live(person)
        pan = wrap_angle(self._heading_to(x, y) - self.sim.base.yaw)
        dist = max(0.3, math.hypot(x - self.sim.base.x, y - self.sim.base.y))
        tilt = -math.atan2(FACE_HEIGHT - HEAD_HEIGHT, dist)  # look up at the face
        self._head(speed, head_pan=pan, head_tilt=tilt)

    def look_forward(self, speed: float) -> None:
        self._head(speed, head_pan=0.0, head_tilt=0.0)

    def move_forward(self, distance: float, speed: float) -> None:
        self._drive(distance, 0.0, speed)

    def set_light(self, color: str, pattern: str, brightness: float, duration: float) -> None:
        self._light(color, pattern, brightness, duration)

    def lights_off(self) -> None:
        self.sim.lights_off()

    def say(self, text: str, wait: bool) -> None:
        until = self.sim.say(text)
        if wait:
            self.sim.run_until(lambda: self.sim.t >= until - 1e-9)
