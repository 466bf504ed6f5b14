"""Embodiments: one folder per robot with its description (config.py) and its simulated body (robot.py)."""

from __future__ import annotations

from genem.robots.description import BodySignals, Joint, Param, RobotDescription, Skill
from genem.robots.mobile.config import DESCRIPTION as MOBILE
from genem.robots.mobile.robot import MobileRobot
from genem.robots.quadruped.config import DESCRIPTION as QUADRUPED
from genem.robots.quadruped.robot import QuadrupedRobot
from genem.robots.reachy_mini.config import DESCRIPTION as REACHY_MINI
from genem.robots.reachy_mini.robot import ReachyMiniRobot
from genem.robots.sim_robot import SimRobot

ROBOTS: dict[str, type[SimRobot]] = {"mobile": MobileRobot, "quadruped": QuadrupedRobot,
                                     "reachy_mini": ReachyMiniRobot}


def load_robot(name: str) -> RobotDescription:
    """The description of a robot by name (a key of :data:`ROBOTS`)."""
    return robot_class(name).description


def robot_class(name: str) -> type[SimRobot]:
    try:
        return ROBOTS[name]
    except KeyError:
        raise KeyError(f"unknown robot {name!r}; choose one of: {', '.join(ROBOTS)}") from None


__all__ = ["ROBOTS", "MOBILE", "QUADRUPED", "REACHY_MINI", "BodySignals", "Joint", "Param", "RobotDescription", "Skill", "load_robot",
           "robot_class", "SimRobot"]
