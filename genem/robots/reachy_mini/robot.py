"""Reachy Mini's skills on the simulator: timed head, body and antenna moves (as the SDK's ``goto_target``), no base."""

from __future__ import annotations

import math

from genem.robots.reachy_mini.config import BODY_YAW_MAX, DESCRIPTION, HEAD_TILT_MAX, HEAD_YAW_MAX
from genem.robots.sim_robot import SimRobot
from genem.sim.simulator import PersonView
from genem.sim.world import wrap_angle

HEAD_HEIGHT = 1.0  # m: the head of a Reachy Mini standing on a table
FACE_HEIGHT = 1.6  # m
HEAD_ONLY = 0.6  # rad: a person this far from where the body faces is looked at with the head alone
BODY_LEAD = 0.25  # rad: beyond that the body turns to within this of the person and the head does the rest
HEAD = ("head_roll", "head_pitch", "head_yaw", "head_z")


class ReachyMiniRobot(SimRobot):
    description = DESCRIPTION

    def _goto(self, duration: float, **targets: float) -> None:
        """Move the joints so that they all arrive after ``duration`` (slower where a joint's limit says so)."""
        speeds = {}
        for name, target in targets.items():
            spec = self.description.joint(name)
            delta = abs(target - self.sim.joints[name].position)
            speeds[name] = min(spec.max_velocity, max(delta / duration, 1e-6)) if delta > 0 else spec.max_velocity
        for name, target in targets.items():
            self.sim.command_joints({name: target}, speed=speeds[name])
        self._wait_joints(list(targets))

    def set_head_pose(self, roll: float, pitch: float, yaw: float, z: float, duration: float) -> None:
        self._goto(duration, head_roll=roll, head_pitch=pitch, head_yaw=yaw, head_z=z)

    def tilt_head(self, angle: float, duration: float) -> None:
        self._goto(duration, head_pitch=angle)

    def pan_head(self, angle: float, duration: float) -> None:
        self._goto(duration, head_yaw=angle)

    def roll_head(self, angle: float, duration: float) -> None:
        self._goto(duration, head_roll=angle)

    def _gaze_targets(self, person: PersonView) -> dict[str, float]:
        x, y = self._live(person)
        gaze = wrap_angle(self._heading_to(x, y) - self.sim.base.yaw)
        body = self.sim.joints["body_yaw"].position
        if abs(wrap_angle(gaze - body)) > HEAD_ONLY:
            body = max(-BODY_YAW_MAX, min(BODY_YAW_MAX, gaze - math.copysign(BODY_LEAD, wrap_angle(gaze - body))))
        head = max(-HEAD_YAW_MAX, min(HEAD_YAW_MAX, wrap_angle(gaze - body)))
        dist = max(0.3, math.hypot(x - self.sim.base.x, y - self.sim.base.y))
        pitch = max(-HEAD_TILT_MAX, -math.atan2(FACE_HEIGHT - HEAD_HEIGHT, dist))  # look up at the face
        return {"body_yaw": body, "head_yaw": head, "head_pitch": pitch, "head_roll": 0.0}

    def look_at_person(self, person: PersonView, duration: float) -> None:
        self._goto(duration, **self._gaze_targets(person))

    def look_forward(self, duration: float) -> None:
        self._goto(duration, body_yaw=0.0, **{name: 0.0 for name in HEAD})

    def turn_body(self, angle: float, duration: float) -> None:
        self._goto(duration, body_yaw=angle)

    def set_antennas(self, left: float, right: float, duration: float) -> None:
        self._goto(duration, antenna_left=left, antenna_right=-right)  # outwards is - on the right antenna

    def wiggle_antennas(self, times: int, amplitude: float, mirrored: bool) -> None:
        left0, right0 = (self.sim.joints[n].position for n in ("antenna_left", "antenna_right"))
        side = -1.0 if mirrored else 1.0  # the right antenna's SDK sign for "the same swing as the left one"
        for _ in range(times):
            for swing in (amplitude, -amplitude):
                self.sim.command_joints({"antenna_left": swing, "antenna_right": side * swing})
                self._wait_joints(["antenna_left", "antenna_right"])
        self.sim.command_joints({"antenna_left": left0, "antenna_right": right0})
        self._wait_joints(["antenna_left", "antenna_right"])

    def say(self, text: str, wait: bool) -> None:
        until = self.sim.say(text)
        if wait:
            self.sim.run_until(lambda: self.sim.t >= until - 1e-9)
