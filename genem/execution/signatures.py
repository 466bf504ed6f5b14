"""Binding and checking a skill call's arguments against its typed signature.

The same checks run twice: statically on literal arguments (validator) and at run time on every
actual value (sandbox), so a value computed by the program cannot slip past a range.
"""

from __future__ import annotations

from typing import Any

from genem.execution.errors import ProgramError
from genem.robots.description import Param, Skill
from genem.sim.simulator import PersonView

DEFAULT_MAX_STR = 200
TOO_LONG = "characters, too long"
RANGE_PROBLEMS = ("below the range", "above the range", "not one of the choices")


def describe(value: Any) -> str:
    """A short rendering of a given value for error messages."""
    if isinstance(value, PersonView):
        return f"Person {value.id}"
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def check_value(param: Param, value: Any) -> str | None:
    """None if ``value`` fits ``param``; otherwise what was wrong, in words."""
    t = param.type
    if t == "person":
        return None if isinstance(value, PersonView) else "not a Person"
    if t == "bool":
        return None if isinstance(value, bool) else f"{type(value).__name__}, not bool"
    if t in ("float", "int"):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            return f"{type(value).__name__}, not a number"
        if t == "int" and not (isinstance(value, int) or float(value).is_integer()):
            return "not a whole number"
        if value != value:  # NaN
            return "not a number (NaN)"
        if value in (float("inf"), float("-inf")):
            return "not finite"
        if param.min is not None and value < param.min - 1e-9:
            return "below the range"
        if param.max is not None and value > param.max + 1e-9:
            return "above the range"
        return None
    if t == "choice":
        if not isinstance(value, str):
            return f"{type(value).__name__}, not str"
        return None if value in (param.choices or []) else "not one of the choices"
    if t == "str":
        if not isinstance(value, str):
            return f"{type(value).__name__}, not str"
        limit = param.max_length or DEFAULT_MAX_STR
        return None if len(value) <= limit else f"{len(value)} {TOO_LONG}"
    return f"unsupported parameter type {t}"


def argument_error(skill: Skill, param: Param, value: Any, problem: str, line: int | None) -> ProgramError:
    return ProgramError(
        code="argument-range" if problem in RANGE_PROBLEMS or problem.endswith(TOO_LONG) else "argument-type",
        message=f"{skill.name}(): argument '{param.name}' expects {param.expected()}, got {describe(value)} ({problem})",
        line=line, call=skill.name, argument=param.name, expected=param.expected(), given=describe(value))


UNKNOWN = object()  # an argument whose value is only known at run time (static checks skip it)


def bind(skill: Skill, args: tuple, kwargs: dict, line: int | None) -> tuple[dict[str, Any], list[ProgramError]]:
    """Bind positional and keyword arguments to the skill's parameters, fill defaults and check values.

    Values that are :data:`UNKNOWN` are bound but not checked.
    """
    errors: list[ProgramError] = []
    names = [p.name for p in skill.params]
    bound: dict[str, Any] = {}
    if len(args) > len(names):
        errors.append(ProgramError(code="argument-count", line=line, call=skill.name,
                                   message=f"{skill.name}() takes at most {len(names)} arguments, got {len(args)}",
                                   expected=f"at most {len(names)} arguments", given=str(len(args))))
    for name, value in zip(names, args):
        bound[name] = value
    for name, value in kwargs.items():
        if name not in names:
            errors.append(unknown_argument(skill, name, line))
        elif name in bound:
            errors.append(ProgramError(code="argument-duplicate", line=line, call=skill.name, argument=name,
                                       message=f"{skill.name}(): argument '{name}' given twice"))
        else:
            bound[name] = value
    for p in skill.params:
        if p.name not in bound:
            if p.required:
                errors.append(missing_argument(skill, p, line))
            else:
                bound[p.name] = p.default
        elif bound[p.name] is not UNKNOWN:
            problem = check_value(p, bound[p.name])
            if problem:
                errors.append(argument_error(skill, p, bound[p.name], problem, line))
    return bound, errors


def unknown_argument(skill: Skill, name: str, line: int | None) -> ProgramError:
    expected = ", ".join(p.name for p in skill.params) or "no arguments"
    return ProgramError(code="argument-unknown", line=line, call=skill.name, argument=name,
                        message=f"{skill.name}() has no argument '{name}'; it takes: {expected}",
                        expected=expected, given=name)


def missing_argument(skill: Skill, p: Param, line: int | None) -> ProgramError:
    return ProgramError(code="argument-missing", line=line, call=skill.name, argument=p.name,
                        message=f"{skill.name}() needs argument '{p.name}' ({p.expected()})",
                        expected=p.expected(), given="nothing")
