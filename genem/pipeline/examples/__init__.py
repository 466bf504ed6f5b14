"""The bank of worked examples: retrieved few-shot examples for the pipeline's prompts.

Each ``<name>.toml`` in this package is one social situation worked through the whole GenEM chain: the
instruction ``l_in`` and the scenario it is performed in and the human expressive motion ``h = [h_cot, h_exp]``,
shared by every robot. A robot's side of it lives in the robot's folder, ``genem/robots/<robot>/examples/
<name>.toml``: the robot expressive motion ``r = [r_cot, r_exp]`` and the parametrised behaviour program ``code``
(its function is named after the example). A robot serves the examples it has a file for (``Example.robots``),
so adding a robot means adding its folder's files, not editing the shared ones; a robot's file with no shared
example is an error. Every robot's side carries its own program: the bank never reads the benchmark's
reference (oracle) programs, and which examples to leave out of an evaluation is the evaluation's business,
not the loader's. (A shared file may still hold a ``[robot]`` table inline, as the bank once did; a robot may not
have both.)

``paraphrases.toml`` holds labelled rewordings of every example's instruction (``[[case]]`` tables with
``text`` and ``expected``), used to measure how well a retriever finds the right example.

The files are read with :mod:`importlib.resources`, so they ship inside a wheel.
"""

from __future__ import annotations

import tomllib
from functools import cache
from importlib import resources

from pydantic import BaseModel, ConfigDict

from genem.robots import ROBOTS

PARAPHRASES_FILE = "paraphrases.toml"
_TOP_FIELDS = ("name", "instruction", "scenario", "h_cot", "h_exp")
_ROBOT_FIELDS = ("r_cot", "r_exp", "code")


class RobotExample(BaseModel):
    """One robot's half of an example: its reasoning, its numbered procedure and its program."""

    model_config = ConfigDict(frozen=True)

    r_cot: str
    r_exp: str
    code: str


class Example(BaseModel):
    """A worked example: instruction, scenario, human expressive motion and one entry per robot."""

    model_config = ConfigDict(frozen=True)

    name: str
    instruction: str
    scenario: str
    h_cot: str
    h_exp: str
    robots: dict[str, RobotExample]


def _parse_robot(source: str, robot: str, table: dict) -> RobotExample:
    missing = [f for f in _ROBOT_FIELDS if not isinstance(table.get(f), str) or not table[f].strip()]
    if missing:
        raise ValueError(f"{source}: [{robot}] lacks {', '.join(missing)} (each robot table carries its own "
                         "r_cot, r_exp and program 'code')")
    unknown = sorted(set(table) - set(_ROBOT_FIELDS))
    if unknown:
        raise ValueError(f"{source}: [{robot}] has unknown keys {', '.join(unknown)}")
    return RobotExample(r_cot=table["r_cot"].strip(), r_exp=table["r_exp"].strip(), code=table["code"].strip() + "\n")


def robot_sides(robot: str) -> dict[str, dict]:
    """A robot's sides of the examples, from ``genem/robots/<robot>/examples/<name>.toml``: name -> table."""
    folder = resources.files(f"genem.robots.{robot}").joinpath("examples")
    if not folder.is_dir():
        return {}
    return {f.name[: -len(".toml")]: tomllib.loads(f.read_text(encoding="utf-8"))
            for f in sorted(folder.iterdir(), key=lambda f: f.name) if f.name.endswith(".toml")}


def _parse_example(stem: str, data: dict, sides: dict[str, dict] | None = None) -> Example:
    """One example from its shared table ``data`` and the robots' sides of it (robot -> table)."""
    source = f"{stem}.toml"
    missing = [f for f in _TOP_FIELDS if not str(data.get(f, "")).strip()]
    if missing:
        raise ValueError(f"{source}: lacks {', '.join(missing)}")
    if data["name"] != stem:
        raise ValueError(f"{source}: name {data['name']!r} differs from the file name")
    robot_tables = {k: v for k, v in data.items() if isinstance(v, dict)}
    for robot, table in (sides or {}).items():
        if robot in robot_tables:
            raise ValueError(f"{source}: [{robot}] is both inline and in genem/robots/{robot}/examples/{source}")
        robot_tables[robot] = table
    unknown = sorted(set(robot_tables) - set(ROBOTS))
    if unknown:
        raise ValueError(f"{source}: unknown robots {', '.join(unknown)}; choose from {', '.join(ROBOTS)}")
    if not robot_tables:
        raise ValueError(f"{source}: no robot tables")
    robots = {robot: _parse_robot(source, robot, robot_tables[robot]) for robot in ROBOTS if robot in robot_tables}
    return Example(name=stem, instruction=data["instruction"].strip(), scenario=data["scenario"].strip(),
                   h_cot=data["h_cot"].strip(), h_exp=data["h_exp"].strip(), robots=robots)


@cache
def _examples() -> tuple[Example, ...]:
    files = sorted((f for f in resources.files(__name__).iterdir()
                    if f.name.endswith(".toml") and f.name != PARAPHRASES_FILE), key=lambda f: f.name)
    stems = [f.name[: -len(".toml")] for f in files]
    sides = {robot: robot_sides(robot) for robot in ROBOTS}
    for robot, by_name in sides.items():
        orphans = sorted(set(by_name) - set(stems))
        if orphans:
            raise ValueError(f"genem/robots/{robot}/examples: {', '.join(o + '.toml' for o in orphans)} "
                             f"side(s) of no example in genem/pipeline/examples")
    return tuple(_parse_example(stem, tomllib.loads(f.read_text(encoding="utf-8")),
                                {robot: by_name[stem] for robot, by_name in sides.items() if stem in by_name})
                 for stem, f in zip(stems, files))


def load_examples() -> list[Example]:
    """Every worked example, sorted by name (read once, then cached)."""
    return list(_examples())


@cache
def _paraphrases() -> tuple[tuple[str, str], ...]:
    text = resources.files(__name__).joinpath(PARAPHRASES_FILE).read_text(encoding="utf-8")
    cases = tomllib.loads(text).get("case", [])
    for i, case in enumerate(cases):
        if not str(case.get("text", "")).strip() or not str(case.get("expected", "")).strip():
            raise ValueError(f"{PARAPHRASES_FILE}: case {i + 1} needs 'text' and 'expected'")
    return tuple((case["text"].strip(), case["expected"].strip()) for case in cases)


def load_paraphrases() -> list[tuple[str, str]]:
    """The labelled paraphrases as ``(text, expected example name)`` pairs, in file order (cached)."""
    return list(_paraphrases())


__all__ = ["Example", "RobotExample", "load_examples", "load_paraphrases", "robot_sides"]
