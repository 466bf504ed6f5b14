"""The oracle animator: hand-authored reference programs for the benchmark behaviours.

``behaviours.toml`` lists the behaviours (scenario, one-line instruction, summary, check); the programs
are ``<robot>/<behaviour>.py``, read as text with :mod:`importlib.resources` and run like any
generated behaviour program (they are never imported).
"""

from __future__ import annotations

import tomllib
from importlib import resources
from importlib.resources.abc import Traversable

from genem.robots import ROBOTS, load_robot
from genem.robots.description import RobotDescription

_FIELDS = ("scenario", "instruction", "summary", "check")
# What a behaviour's ``needs`` mean on a robot description.
_NEEDS = {"base": lambda robot: robot.max_linear_speed > 0}


def _load_behaviours() -> dict[str, dict]:
    data = tomllib.loads(resources.files(__name__).joinpath("behaviours.toml").read_text(encoding="utf-8"))
    for name, table in data.items():
        missing = [f for f in _FIELDS if f not in table]
        if missing:
            raise ValueError(f"behaviours.toml: [{name}] lacks {', '.join(missing)}")
        unknown = [n for n in table.get("needs", []) if n not in _NEEDS]
        if unknown:
            raise ValueError(f"behaviours.toml: [{name}] needs unknown {', '.join(unknown)}; known: {', '.join(_NEEDS)}")
    return data


BEHAVIOURS: dict[str, dict] = _load_behaviours()
"""Behaviour name -> its table from ``behaviours.toml`` (``scenario``, ``instruction``, ``summary``, ``check``,
``studies``), in file order."""


def _check_names(robot: str, behaviour: str) -> None:
    if robot not in ROBOTS:
        raise KeyError(f"unknown robot {robot!r}; choose one of: {', '.join(ROBOTS)}")
    if behaviour not in BEHAVIOURS:
        raise KeyError(f"unknown behaviour {behaviour!r}; choose one of: {', '.join(BEHAVIOURS)}")


def performs(robot: str | RobotDescription, behaviour: str) -> bool:
    """Whether the robot can perform the behaviour at all: it has what the behaviour ``needs`` (a base ...)."""
    desc = load_robot(robot) if isinstance(robot, str) else robot
    return all(_NEEDS[n](desc) for n in BEHAVIOURS[behaviour].get("needs", []))


def behaviours_for(robot: str) -> list[str]:
    """The benchmark behaviours the robot performs, in catalogue order."""
    return [b for b in BEHAVIOURS if performs(robot, b)]


def oracle_path(robot: str, behaviour: str) -> Traversable:
    """Where the oracle program of ``behaviour`` for ``robot`` lives (a ``pathlib.Path`` for a normal install)."""
    _check_names(robot, behaviour)
    return resources.files(__name__).joinpath(robot, f"{behaviour}.py")


def oracle_source(robot: str, behaviour: str) -> str:
    """The source of the oracle program of ``behaviour`` for ``robot``; its behaviour function is ``behaviour``."""
    path = oracle_path(robot, behaviour)
    if not path.is_file():
        raise KeyError(f"no oracle program for behaviour {behaviour!r} on robot {robot!r}")
    return path.read_text(encoding="utf-8")


def list_oracles() -> list[tuple[str, str]]:
    """Every ``(robot, behaviour)`` that has an oracle program, robots and behaviours in catalogue order."""
    return [(robot, behaviour) for robot in ROBOTS for behaviour in BEHAVIOURS
            if resources.files(__name__).joinpath(robot, f"{behaviour}.py").is_file()]


__all__ = ["BEHAVIOURS", "behaviours_for", "list_oracles", "oracle_path", "oracle_source", "performs"]
