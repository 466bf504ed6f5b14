"""The oracle animator: hand-authored reference programs for the benchmark behaviours.

``behaviours.toml`` lists the behaviours (scenario, one-line instruction, summary, check); the programs
are ``<robot>/<behaviour>.py``, read as text with :mod:`importlib.resources` and run like any
generated behaviour program (they are never imported).
"""

from __future__ import annotations

import tomllib
from importlib import resources
from importlib.resources.abc import Traversable

from genem.robots import ROBOTS

_FIELDS = ("scenario", "instruction", "summary", "check")


def _load_behaviours() -> dict[str, dict]:
    data = tomllib.loads(resources.files(__name__).joinpath("behaviours.toml").read_text(encoding="utf-8"))
    for name, table in data.items():
        missing = [f for f in _FIELDS if f not in table]
        if missing:
            raise ValueError(f"behaviours.toml: [{name}] lacks {', '.join(missing)}")
    return data


BEHAVIOURS: dict[str, dict] = _load_behaviours()
"""Behaviour name -> its table from ``behaviours.toml`` (``scenario``, ``instruction``, ``summary``, ``check``,
``studies``), in file order."""


def _check_names(robot: str, behaviour: str) -> None:
    if robot not in ROBOTS:
        raise KeyError(f"unknown robot {robot!r}; choose one of: {', '.join(ROBOTS)}")
    if behaviour not in BEHAVIOURS:
        raise KeyError(f"unknown behaviour {behaviour!r}; choose one of: {', '.join(BEHAVIOURS)}")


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


__all__ = ["BEHAVIOURS", "list_oracles", "oracle_path", "oracle_source"]
