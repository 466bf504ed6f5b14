"""The quadruped's skills on the simulator."""

from __future__ import annotations

from genem.robots.quadruped.config import DESCRIPTION, LIE_HEIGHT, SIT_HEIGHT, STAND_HEIGHT
from genem.robots.sim_robot import SimRobot

BODY = ["body_height", "body_pitch", "body_roll", "body_yaw"]
WAVE_HIGH, WAVE_LOW = 0.3, 0.15


class QuadrupedRobot(SimRobot):
    description = DESCRIPTION

    def _leg_joint(self, leg: str) -> str:
        return "leg_fl_lift" if leg == "left" else "leg_fr_lift"

    def _pose(self, speed_scale: float, height: float, pitch: float = 0.0, roll: float = 0.0,
              yaw: float = 0.0) -> None:
        self.sim.command_joints({"body_height": height, "body_pitch": pitch, "body_roll": roll, "body_yaw": yaw,
                                 "leg_fl_lift": 0.0, "leg_fr_lift": 0.0}, speed_scale=speed_scale)
        self._wait_joints(list(self.sim.joints))

    def _ensure_standing(self) -> None:
        """Legs must be down and the body up before walking (as on Spot)."""
        if self.sim.joints["body_height"].position < STAND_HEIGHT - 0.1 or any(
                self.sim.joints[j].position > 0 for j in ("leg_fl_lift", "leg_fr_lift")):
            self._pose(0.8, STAND_HEIGHT)

    def set_body_pose(self, height: float, pitch: float, roll: float, yaw: float, speed_scale: float) -> None:
        self._pose(speed_scale, STAND_HEIGHT + height, pitch, roll, yaw)

    def stand(self, speed_scale: float) -> None:
        self._pose(speed_scale, STAND_HEIGHT)

    def sit(self, speed_scale: float) -> None:
        self._pose(speed_scale, SIT_HEIGHT, pitch=-0.25)

    def lie_down(self, speed_scale: float) -> None:
        self._pose(speed_scale, LIE_HEIGHT)

    def walk(self, distance: float, speed: float) -> None:
        self._ensure_standing()
        self._drive(distance, 0.0, speed)

    def translate(self, forward: float, left: float, speed: float) -> None:
        self._ensure_standing()
        self._drive(forward, left, speed)

    def rotate(self, angle: float, speed: float) -> None:
        self._ensure_standing()
        super().rotate(angle, speed)

    def face_heading(self, heading: float, speed: float) -> None:
        self._ensure_standing()
        super().face_heading(heading, speed)

    def face_point(self, x: float, y: float, speed: float) -> None:
        self._ensure_standing()
        super().face_point(x, y, speed)

    def navigate_to(self, x: float, y: float, speed: float) -> None:
        self._ensure_standing()
        super().navigate_to(x, y, speed)

    def navigate_to_person(self, person, distance: float, speed: float, timeout: float) -> None:
        self._ensure_standing()
        super().navigate_to_person(person, distance, speed, timeout)

    def raise_front_leg(self, leg: str, height: float) -> None:
        joint = self._leg_joint(leg)
        self.sim.command_joints({joint: height})
        self._wait_joints([joint])

    def lower_front_leg(self, leg: str) -> None:
        joint = self._leg_joint(leg)
        self.sim.command_joints({joint: 0.0})
        self._wait_joints([joint])

    def wave_front_leg(self, leg: str, times: int) -> None:
        joint = self._leg_joint(leg)
        for target in [WAVE_HIGH] + [WAVE_LOW, WAVE_HIGH] * (times - 1) + [0.0]:  # `times` lifts in all
            self.sim.command_joints({joint: target})
            self._wait_joints([joint])

    def set_leds(self, color: str, pattern: str, brightness: float, duration: float) -> None:
        self._light(color, pattern, brightness, duration)

    def leds_off(self) -> None:
        self.sim.lights_off()
