"""The ``generalize`` suite's cases: instructions no worked example or prompt was written for, each with the
trajectory predicates (genem.bench.predicates) that any correct program passes.

Cases live in ``genem/bench/generalize/*.toml`` as ``[[case]]`` tables::

    [[case]]
    name = "flash_yellow_twice"            # also the behaviour function name of its control programs
    instruction = "Flash your lights yellow twice."
    scenario = "empty"
    robots = ["mobile", "quadruped"]
    split = "dev"                          # dev: may be looked at while improving the pipeline; test: report only
    kind = "command"                       # command (explicit numbers, colours, words...) or social
    expect = [{is = "light_flashes", color = "yellow", count = 2}, {is = "stays_put"}]
    expect_quadruped = [...]               # optional, added for that robot only

Each case has, in tests/controls/generalize/<name>/, two different correct programs per robot
(``<robot>_good_a.py``, ``<robot>_good_b.py``) and one wrong one (``<robot>_bad.py``): the tests run them.
"""

from __future__ import annotations

import tomllib
from functools import cache
from importlib import resources

from pydantic import BaseModel, ConfigDict

from genem.bench.predicates import check_spec
from genem.robots import ROBOTS
from genem.sim.scenarios import SCENARIOS

SPLITS = ("dev", "test")
KINDS = ("command", "social")


class Case(BaseModel):
    model_config = ConfigDict(frozen=True)

    name: str
    instruction: str
    scenario: str
    robots: tuple[str, ...]
    split: str
    kind: str
    expect: tuple[dict, ...]
    per_robot: dict[str, tuple[dict, ...]] = {}

    def specs(self, robot: str) -> list[dict]:
        """What a run of this case on ``robot`` must show."""
        return [*self.expect, *self.per_robot.get(robot, ())]


def _parse(source: str, table: dict) -> Case:
    name = table.get("name", "?")
    where = f"{source}: case {name!r}"
    for key in ("name", "instruction", "scenario", "robots", "split", "kind", "expect"):
        if key not in table:
            raise ValueError(f"{where} lacks {key!r}")
    if not str(name).isidentifier():
        raise ValueError(f"{where}: the name must be a Python identifier")
    if table["scenario"] not in SCENARIOS:
        raise ValueError(f"{where}: unknown scenario {table['scenario']!r}")
    bad = [r for r in table["robots"] if r not in ROBOTS]
    if bad or not table["robots"]:
        raise ValueError(f"{where}: robots must be some of {', '.join(ROBOTS)}, not {table['robots']}")
    if table["split"] not in SPLITS or table["kind"] not in KINDS:
        raise ValueError(f"{where}: split must be one of {SPLITS} and kind one of {KINDS}")
    per_robot = {r: tuple(table.get(f"expect_{r}", [])) for r in ROBOTS if f"expect_{r}" in table}
    unknown = sorted(set(table) - {"name", "instruction", "scenario", "robots", "split", "kind", "expect", "note"}
                     - {f"expect_{r}" for r in ROBOTS})
    if unknown:
        raise ValueError(f"{where}: unknown keys {', '.join(unknown)}")
    for spec in [*table["expect"], *[s for v in per_robot.values() for s in v]]:
        try:
            check_spec(spec)
        except ValueError as e:
            raise ValueError(f"{where}: {e}") from None
    return Case(name=name, instruction=table["instruction"].strip(), scenario=table["scenario"],
                robots=tuple(table["robots"]), split=table["split"], kind=table["kind"],
                expect=tuple(table["expect"]), per_robot=per_robot)


@cache
def _cases() -> tuple[Case, ...]:
    folder = resources.files("genem.bench").joinpath("generalize")
    cases: list[Case] = []
    for f in sorted((f for f in folder.iterdir() if f.name.endswith(".toml")), key=lambda f: f.name):
        for table in tomllib.loads(f.read_text(encoding="utf-8")).get("case", []):
            cases.append(_parse(f.name, table))
    names = [c.name for c in cases]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise ValueError(f"generalize cases with the same name: {', '.join(dup)}")
    return tuple(cases)


def generalize_cases(split: str | None = None, robot: str | None = None) -> list[Case]:
    """The generalize cases, in file order; only ``split`` (dev/test) and ``robot`` ones if given."""
    return [c for c in _cases() if (split is None or c.split == split) and (robot is None or robot in c.robots)]


__all__ = ["Case", "KINDS", "SPLITS", "generalize_cases"]
