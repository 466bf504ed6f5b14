"""Robust parsing of the agents' answers. Each parser raises AnswerError saying what was missing."""

from __future__ import annotations

import json
import re

from pydantic import BaseModel


PLAUSIBLE_SCALE = 3.0  # an adapted number may move this many times its default (plus 1) away from it


class AnswerError(ValueError):
    """The model's answer could not be used; the message says why (and is shown to the model on retry)."""


class HumanExpression(BaseModel):
    h_cot: str
    h_exp: str


class RobotProcedure(BaseModel):
    r_cot: str
    r_exp: str
    skills: list[str]  # skill names in backticks, in order


_LABEL = r"(?im)^\s*\**{label}\**\s*:\s*"


def _section(text: str, label: str, until: list[str]) -> str | None:
    m = re.search(_LABEL.format(label=label), text)
    if not m:
        return None
    rest = text[m.end():]
    ends = [mm.start() for lab in until if (mm := re.search(_LABEL.format(label=lab), rest))]
    return rest[: min(ends)].strip() if ends else rest.strip()


def parse_human(text: str) -> HumanExpression:
    if not text.strip():
        raise AnswerError("the answer was empty")
    cot = _section(text, "Reasoning", ["Human expression"])
    exp = _section(text, "Human expression", [])
    if not exp:
        raise AnswerError("the answer has no 'Human expression:' line")
    return HumanExpression(h_cot=cot or "", h_exp=exp.splitlines()[0].strip() if exp else "")


def procedure_skills(r_exp: str) -> list[str]:
    return re.findall(r"`([a-z_][a-z0-9_]*)`", r_exp)


def parse_procedure(text: str, skill_names: list[str]) -> RobotProcedure:
    if not text.strip():
        raise AnswerError("the answer was empty")
    cot = _section(text, "Reasoning", ["Procedure"]) or ""
    body = _section(text, "Procedure", [])
    if body is None:
        raise AnswerError("the answer has no 'Procedure:' section")
    steps = [ln.strip() for ln in body.splitlines() if re.match(r"^\s*\d+[.)]", ln)]
    if not steps:
        raise AnswerError("the procedure has no numbered steps")
    r_exp = "\n".join(steps)
    skills = procedure_skills(r_exp)
    unknown = [s for s in skills if s not in skill_names]
    if unknown:
        raise AnswerError(f"the procedure names skills the robot does not have: {', '.join(unknown)}")
    return RobotProcedure(r_cot=cot, r_exp=r_exp, skills=skills)


def extract_code(text: str) -> str:
    """The program in an answer: a fenced block if there is one, else from the first ``def``."""
    fenced = re.findall(r"```(?:python|py)?\s*\n(.*?)```", text, re.S)
    if fenced:
        code = max(fenced, key=len)
    else:
        start = re.search(r"(?m)^def ", text)
        if not start:
            raise AnswerError("the answer contains no program (no 'def')")
        code = text[start.start():]
        code = code.split("```")[0]
    code = code.strip("\n")
    if "def " not in code:
        raise AnswerError("the answer contains no program (no 'def')")
    return code + "\n"


def parse_params(text: str, defaults: dict) -> dict:
    """A JSON object of parameter values; unknown keys are an error, missing keys keep their defaults."""
    m = re.search(r"\{.*\}", text, re.S)
    if not m:
        raise AnswerError("the JSON object is truncated (no closing brace)" if "{" in text
                          else "the answer contains no JSON object")
    try:
        values = json.loads(m.group(0))
    except json.JSONDecodeError as e:
        raise AnswerError(f"the JSON is malformed: {e.msg}") from None
    if not isinstance(values, dict):
        raise AnswerError("the answer is not a JSON object")
    unknown = [k for k in values if k not in defaults]
    if unknown:
        raise AnswerError(f"unknown parameters: {', '.join(unknown)}; the program has: {', '.join(defaults)}")
    for key, value in values.items():
        default = defaults[key]
        numeric = isinstance(default, (int, float)) and not isinstance(default, bool)
        if numeric and (isinstance(value, bool) or not isinstance(value, (int, float))):
            raise AnswerError(f"{key} must be a number like its default {default!r}")
        if numeric and abs(value - default) > PLAUSIBLE_SCALE * abs(default) + 1.0:
            raise AnswerError(f"{key}={value!r} is far from its default {default!r}; keep values near the defaults "
                              "unless the instruction asks for more or less")
    return {**defaults, **values}
