"""Expressive motifs: each robot's built-in library of small parametrised behaviours (nod, shake, bow, glance,
blink, ...), shipped as behaviour programs in ``genem/robots/<robot>/motifs/<name>.py``.

A motif is written in the same checked subset as any behaviour program: one top-level function named after the
file, a docstring whose first line says what it expresses, and typed parameters with defaults. Each parameter's
range is declared in the docstring, one line per parameter::

    def blink_light(color: str = "yellow", times: int = 2, on_s: float = 0.25):
        \"\"\"Blink the light a number of times: a quick, attention-getting flash.

        color: colour
        times: 1..10
        on_s: 0.1..2.0 s
        \"\"\"

(``colour``: one of the robot's colour names; ``sound``: one of its sounds; ``side``: left or right; ``lo..hi``:
a numeric range, with an optional unit; ``text``: words to say.) Motifs are offered to the agents and called by
programs exactly as learned skills are (each runs in its own sandbox); a learned skill of the same name, saved by
the user, overrides the built-in one.
"""

from __future__ import annotations

import re
from functools import cache
from importlib import resources

from genem.execution.runner import LearnedCode
from genem.execution.validator import validate
from genem.robots import load_robot
from genem.robots.common import COLORS, SOUNDS
from genem.robots.description import Param, Skill

_RANGE = re.compile(r"^\s*(\w+):\s*(.+?)\s*$")
_NUM = re.compile(r"^(-?\d+(?:\.\d+)?)\s*\.\.\s*(-?\d+(?:\.\d+)?)\s*(\S+)?$")


class MotifError(ValueError):
    pass


def _param(name: str, default, spec: str | None, where: str) -> Param:
    kind = ("bool" if isinstance(default, bool) else "int" if isinstance(default, int)
            else "float" if isinstance(default, float) else "str")
    if spec is None:
        if kind in ("int", "float"):
            raise MotifError(f"{where}: parameter {name!r} has no range line in the docstring")
        return Param(name=name, type=kind, default=default, doc=f"default {default!r}",
                     max_length=200 if kind == "str" else None)
    if spec in ("colour", "color"):
        return Param(name=name, type="choice", choices=list(COLORS), default=default, doc="Colour.")
    if spec == "sound":
        return Param(name=name, type="choice", choices=list(SOUNDS), default=default, doc="Sound.")
    if spec == "side":
        return Param(name=name, type="choice", choices=["left", "right"], default=default, doc="Side.")
    if spec == "text":
        return Param(name=name, type="str", default=default, doc="Words to say.", max_length=200)
    m = _NUM.match(spec)
    if m is None or kind not in ("int", "float"):
        raise MotifError(f"{where}: cannot read the range {spec!r} of parameter {name!r}")
    lo, hi = float(m.group(1)), float(m.group(2))
    if not lo <= default <= hi:
        raise MotifError(f"{where}: the default {default!r} of {name!r} is outside {lo}..{hi}")
    return Param(name=name, type=kind, min=lo, max=hi, unit=m.group(3), default=default, doc=f"{lo:g}..{hi:g}")


def parse_motif(source: str, robot: str, name: str) -> tuple[Skill, LearnedCode]:
    """Validate a motif program and read its typed, ranged signature."""
    where = f"motif {robot}/{name}"
    program = validate(source, load_robot(robot), name=name)
    lines = program.docstring.strip().splitlines()
    if not lines or not lines[0].strip():
        raise MotifError(f"{where}: the docstring's first line must say what the motif expresses")
    ranges = {}
    for line in lines[1:]:
        m = _RANGE.match(line)
        if m and m.group(1) in program.params:
            ranges[m.group(1)] = m.group(2)
    params = [_param(p, d, ranges.get(p), where) for p, d in program.params.items()]
    skill = Skill(name=name, doc=lines[0].strip(), params=params, group="motif")
    return skill, LearnedCode(name=name, source=source, signature=skill)


@cache
def _motifs(robot: str) -> tuple[tuple[Skill, LearnedCode], ...]:
    folder = resources.files(f"genem.robots.{robot}").joinpath("motifs")
    if not folder.is_dir():
        return ()
    out = []
    for f in sorted((f for f in folder.iterdir() if f.name.endswith(".py") and f.name != "__init__.py"),
                    key=lambda f: f.name):
        out.append(parse_motif(f.read_text(encoding="utf-8"), robot, f.name[:-3]))
    return tuple(out)


def motif_skills(robot: str) -> list[Skill]:
    """The robot's motifs as typed skills (what the agents, grammar and validator see)."""
    return [s for s, _ in _motifs(robot)]


def motif_code(robot: str) -> list[LearnedCode]:
    """The robot's motifs as the executor runs them."""
    return [c for _, c in _motifs(robot)]


__all__ = ["MotifError", "motif_code", "motif_skills", "parse_motif"]
