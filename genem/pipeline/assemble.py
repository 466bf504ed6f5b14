"""The procedure-to-code assembler: a program built from the procedure's steps, for composing learned skills.

Copy-and-adapt keeps a worked example's structure, so its code never calls a skill the example did not: a
learned skill the procedure agent chose (``nod_head``, ``eye_contact``...) would never run. When the procedure
names learned skills, the session also assembles a program from the procedure itself: one block per step, the
skills it names called in order, every argument a named parameter of the behaviour function. The start values
of the parameters are the values the example bank's programs use most for that skill argument (its median, for
numbers), and the model then chooses them for this instruction, as in copy-and-adapt. The critic then picks
between the adapted and the assembled candidate by how well each run follows the procedure.
"""

from __future__ import annotations

import ast
import re
import statistics
from collections import Counter
from functools import cache

from genem.pipeline.examples import load_examples
from genem.pipeline.parsing import RobotProcedure
from genem.pipeline.retrieval import tokenize
from genem.robots.description import Param, RobotDescription, Skill

PERSON = "p"
_FINDS_PEOPLE = ("wait_for_person", "nearest_person")


def steps(r_exp: str) -> list[tuple[str, list[str]]]:
    """(step text without its skill list, the skills it names in order) for each numbered step."""
    out = []
    for line in r_exp.splitlines():
        m = re.match(r"^\s*\d+[.)]\s*(.*)$", line)
        if not m:
            continue
        text = m.group(1)
        names = re.findall(r"`([a-z_][a-z0-9_]*)`", text)
        words = re.sub(r"\s*\((?:`[^`]*`(?:,\s*)?)+\)\.?", "", text).replace("`", "").strip()
        out.append((words.rstrip("."), names))
    return out


@cache
def _bank_values(robot: str, exclude: frozenset[str] = frozenset()) -> dict[tuple[str, str], list]:
    """Every literal value the example bank's programs (but the ``exclude``d ones) pass to (skill, argument) on
    this robot."""
    values: dict[tuple[str, str], list] = {}
    for example in load_examples():
        if robot not in example.robots or example.name in exclude:
            continue
        for node in ast.walk(ast.parse(example.robots[robot].code)):
            if isinstance(node, ast.Call) and isinstance(node.func, ast.Name):
                for kw in node.keywords:
                    if isinstance(kw.value, ast.Constant) and kw.arg:
                        values.setdefault((node.func.id, kw.arg), []).append(kw.value.value)
    return values


def typical_value(robot: RobotDescription, skill: Skill, param: Param, back: bool = False,
                  exclude: frozenset[str] = frozenset()):
    """The value the example bank uses most for this argument; else the parameter's default or a safe middle.

    For numbers: the median of the values that are not 0 (a motion away from rest), or with ``back`` the most
    common value (mostly the rest, 0): a step that names a motion skill twice goes out and comes back."""
    seen = [v for v in _bank_values(robot.name, exclude).get((skill.name, param.name), []) if v is not None]
    if param.type in ("float", "int"):
        numbers = [v for v in seen if isinstance(v, (int, float)) and not isinstance(v, bool)]
        away = [v for v in numbers if v != 0]
        if numbers and back:
            value = Counter(numbers).most_common(1)[0][0]
        elif away or numbers:
            value = statistics.median(away or numbers)
        elif param.default is not None:
            value = param.default
        else:  # no example uses it: rest (0) if the range allows, else the middle of the range
            lo = param.min if param.min is not None else 0.0
            hi = param.max if param.max is not None else max(lo, 0.0) + 1.0
            value = 0.0 if lo <= 0.0 <= hi else (lo + hi) / 2
        return int(round(value)) if param.type == "int" else round(float(value), 3)
    if param.type == "bool":
        bools = [v for v in seen if isinstance(v, bool)]
        return Counter(bools).most_common(1)[0][0] if bools else bool(param.default)
    strings = [v for v in seen if isinstance(v, str) and (param.choices is None or v in param.choices)]
    if strings:
        return Counter(strings).most_common(1)[0][0]
    if param.default is not None:
        return param.default
    return (param.choices or ["..."])[0]


def behaviour_name(instruction: str, robot: RobotDescription, taken: set[str]) -> str:
    """A function name from the instruction's first content words (``acknowledge_person_walking``)."""
    words = [w for w in tokenize(instruction) if w != "not" and w.isalpha()][:3] or ["behaviour"]
    name = "_".join(words)
    while robot.skill(name) is not None or name in taken:
        name += "_behaviour"
    return name


def assemble(instruction: str, procedure: RobotProcedure, robot: RobotDescription,
             learned: list[Skill], exclude: tuple[str, ...] = (),
             expose: frozenset[str] = frozenset()) -> tuple[str, str, dict, dict[str, list[str]]]:
    """(source, entry name, parameter defaults, choices of parameters that feed fixed-choice arguments); start
    values come from the example bank but the ``exclude``d examples (leave-one-out benchmarks)."""
    skills = {s.name: s for s in robot.skills} | {s.name: s for s in learned}
    name = behaviour_name(instruction, robot, set(skills) | {e.name for e in load_examples()})
    params: dict[str, object] = {}
    choices: dict[str, list[str]] = {}
    types: dict[str, str] = {}
    body: list[str] = []
    has_person = False
    for i, (text, names) in enumerate(steps(procedure.r_exp), start=1):
        body.append(f"    # {i}. {text}" if text else f"    # step {i}")
        for k, skill_name in enumerate(names):
            skill = skills.get(skill_name)
            if skill is None:
                continue
            needs_person = any(p.type == "person" and p.required for p in skill.params)
            if needs_person and not has_person:
                body += [f"    {PERSON} = wait_for_person(timeout=10.0)", f"    if {PERSON} is None:",
                         "        return"]
                has_person = True
            args = []
            for p in skill.params:
                if p.type == "person":
                    if p.required:
                        args.append(f"{p.name}={PERSON}" if p.name != "person" else PERSON)
                    continue
                if not p.required and skill_name not in robot.skill_names and skill_name not in expose:
                    continue  # a learned skill keeps its own learned defaults (a motif's are exposed)
                if not p.required and skill_name not in expose and \
                        p.name not in ("speed", "color", "pattern", "text", "sound", "seconds"):
                    continue  # optional details stay at the skill's default
                key = f"{skill_name}_{p.name}"
                n = 2
                while key in params:
                    key = f"{skill_name}_{p.name}_{n}"
                    n += 1
                back = names[:k].count(skill_name) % 2 == 1  # the second of a pair comes back
                params[key] = typical_value(robot, skill, p, back=back, exclude=frozenset(exclude))
                types[key] = {"float": "float", "int": "int", "bool": "bool"}.get(p.type, "str")
                if p.choices:
                    choices[key] = list(p.choices)
                args.append(f"{p.name}={key}")
            call = f"{skill_name}({', '.join(args)})"
            if skill_name in _FINDS_PEOPLE:
                body += [f"    {PERSON} = {call}", f"    if {PERSON} is None:", "        return"]
                has_person = True
            else:
                body.append(f"    {call}")
    signature = ", ".join(f"{k}: {types[k]} = {v!r}" for k, v in params.items())
    doc = re.sub(r'["\\]', "'", instruction.strip().splitlines()[0])[:150] if instruction.strip() else name
    source = "\n".join([f"def {name}({signature}):", f'    """{doc}"""', *body, ""])
    return source, name, params, choices
