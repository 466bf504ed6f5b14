"""Agent 3, code generation: (l_in, h_exp, r_exp, skills, examples) -> parametrized code c.

Two strategies, because correctness must not rest on model size:

* ``write``: the model writes the whole program under a grammar derived from the robot description,
  with the closest worked examples as few-shot turns (for capable models, local or remote).
* ``adapt``: copy-and-adapt. The closest example's program is copied and the model chooses the values
  of its parameters, as a JSON object under a grammar with exactly those keys (and, where a parameter
  feeds a skill argument with fixed choices, only those choices). A 135M model cannot write sound
  programs, but it can do this; the program's structure then comes from a careful example.

When the procedure names learned skills, a program is also assembled from its steps (``assemble_task``, see
genem.pipeline.assemble), so that the learned skills are called. Feedback that changes the structure of an
adapted program (add, reorder, repeat or drop actions) is asked for as a typed edit of the current program
(``edit_task``, the language in genem.pipeline.edits).
"""

from __future__ import annotations

import ast
import json
import math
from dataclasses import dataclass
from typing import Any, Callable

from genem.execution.validator import validate
from genem.llm.base import Message
from genem.pipeline.examples import Example, load_examples
from genem.pipeline.assemble import assemble
from genem.pipeline.edits import EditPlan, Outline, apply_edits, edit_grammar, learned_uses, parse_edits
from genem.pipeline.feedback_bank import default_index
from genem.pipeline.grammars import code_grammar
from genem.pipeline.grounding import Grounding, bind, feeds
from genem.pipeline.parsing import HumanExpression, RobotProcedure, extract_code, parse_params
from genem.pipeline.prompts import fill, prompt
from genem.robots import load_robot
from genem.robots.common import SOUNDS
from genem.robots.description import RobotDescription, Skill

STRATEGIES = ("both", "adapt", "compose", "write")


@dataclass
class CodeTask:
    """One code-generation request: the session asks it, checks the code and, on errors, asks again."""

    agent: str
    messages: list[Message]
    grammar: str | None
    parse: Callable[[str], Any]
    to_code: Callable[[Any], str]
    max_tokens: int
    example: str | None = None  # the worked example adapted, if any
    fallbacks: Callable[[Any], list[Any]] | None = None  # known-safer answers to try when repairs fail


def _question(instruction: str, h_exp: str | None, r_exp: str | None) -> str:
    parts = [f"Instruction: {instruction}"]
    if h_exp:
        parts.append(f"Human expression: {h_exp}")
    if r_exp:
        parts.append(f"Procedure:\n{r_exp}")
    return "\n".join(parts)


# --- write ------------------------------------------------------------------------------------------------------


def write_messages(instruction: str, human: HumanExpression | None, procedure: RobotProcedure | None,
                   robot: RobotDescription, examples: list[Example], system: str = "codegen",
                   api: str | None = None, revise: tuple[str, str] | None = None) -> list[Message]:
    convo = [Message(role="system", content=fill(system, api=api or robot.api_listing()))]
    for e in reversed(examples):
        r = e.robots[robot.name]
        convo.append(Message(role="user", content=_question(e.instruction, human and e.h_exp,
                                                            procedure and r.r_exp)))
        convo.append(Message(role="assistant", content=r.code))
    question = _question(instruction, human and human.h_exp, procedure and procedure.r_exp)
    if revise is not None:  # a feedback round: (the current program, the change to make)
        question += f"\nCurrent program:\n```python\n{revise[0].strip()}\n```\nChange to make: {revise[1]}"
    convo.append(Message(role="user", content=question))
    return convo


def write_task(messages: list[Message], robot: RobotDescription, *, learned: list[Skill] | None = None,
               constrained: bool = True, agent: str = "codegen") -> CodeTask:
    return CodeTask(agent=agent, messages=messages, grammar=code_grammar(robot, learned) if constrained else None,
                    parse=extract_code, to_code=lambda code: code, max_tokens=900)


# --- adapt ------------------------------------------------------------------------------------------------------


def example_parameters(code: str, robot: RobotDescription, name: str,
                       learned: dict[str, Skill] | None = None) -> tuple[dict, dict[str, list[str]]]:
    """The behaviour function's defaults, and for each parameter passed straight to a skill argument with
    fixed choices, those choices."""
    program = validate(code, robot, name=name, learned=learned)
    skills = {s.name: s for s in robot.skills}
    choices: dict[str, list[str]] = {}
    for node in ast.walk(program.tree):
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in skills:
            for kw in node.keywords:
                param = skills[node.func.id].param(kw.arg or "")
                if param and param.choices and isinstance(kw.value, ast.Name) and kw.value.id in program.params:
                    choices[kw.value.id] = list(param.choices)
    return program.params, choices


# a number the instruction does not state is chosen from its start value scaled by one of these (within the range
# the parameter inherits): a choice on the behaviour's own scale. (The small model, free to write any number, wrote
# speeds like -124.678 that the range check then threw away; a choice of five keeps sign, unit and magnitude.)
VALUE_SCALES = (0.5, 0.75, 1.0, 1.5, 2.0)


def value_options(default, bounds: tuple[float, float] | None = None) -> list:
    """The values a free number may take: ``default`` scaled by VALUE_SCALES, inside ``bounds``, in increasing
    order; a count of at least one stays at least one (and a small count may be any from half to double it).
    Not a number: []."""
    if isinstance(default, bool) or not isinstance(default, (int, float)):
        return []
    lo, hi = bounds if bounds is not None else (-math.inf, math.inf)
    if isinstance(default, int):
        if 1 <= default <= 4:  # a small count: every count from half to double
            return [v for v in range(max(1, default // 2), 2 * default + 1) if lo <= v <= hi] or [default]
        # rounded half away from zero; a count stays at least one
        scaled = (int(math.copysign(math.floor(abs(default * f) + 0.5), default)) for f in VALUE_SCALES)
        return sorted({int(min(max(max(v, 1) if default >= 1 else v, lo), hi)) for v in scaled})
    return sorted({float(round(min(max(default * f, lo), hi), 3)) for f in VALUE_SCALES})


FEEDBACK_PACE = {"slow": 0.5, "fast": 1.5}  # the scale (one of VALUE_SCALES) a feedback round's pace gives a speed


def revise_pace(values: dict, pace: str, ranges: dict[str, tuple[float, float]]) -> dict:
    """The speed parameters of ``values`` (names with "speed") scaled for feedback saying ``pace`` ("slow",
    "fast"), within their inherited ranges; {} for no pace."""
    factor = FEEDBACK_PACE.get(pace)
    if factor is None:
        return {}
    out = {}
    for key, value in values.items():
        if "speed" in key and isinstance(value, float):
            lo, hi = ranges.get(key, (-math.inf, math.inf))
            out[key] = float(round(min(max(value * factor, lo), hi), 3))
    return out


def params_grammar(defaults: dict, choices: dict[str, list[str]], pinned: dict | None = None,
                   ranges: dict[str, tuple[float, float]] | None = None) -> str:
    """A JSON object with these keys, in order, each with a value of its default's type. A ``pinned`` key (a value
    the instruction states) is left out: its value is set whatever the answer, and each forced token would still
    cost a decoding step; so is a number with a single option. A number is one of its ``value_options`` (the
    default scaled, within its inherited ``ranges``)."""
    pairs = []
    pinned = pinned or {}
    ranges = ranges or {}
    for key, default in defaults.items():
        if key in pinned:
            continue
        if key in choices:
            value = "(" + " | ".join('"\\"' + c + '\\""' for c in choices[key]) + ")"
        elif isinstance(default, bool):
            value = '("true" | "false")'
        elif options := value_options(default, ranges.get(key)):
            if len(options) == 1:
                continue
            value = "(" + " | ".join(f'"{json.dumps(o)}"' for o in options) + ")"
        elif isinstance(default, str):
            value = "str"
        else:
            value = '("null" | num | str)'
        pairs.append(f'"\\"{key}\\": " {value}')
    body = ' ", " '.join(pairs) if pairs else '""'
    return "\n".join([f'root ::= "{{" {body} "}}"', r'num ::= "-"? [0-9]{1,3} ("." [0-9]{1,3})?',
                      r'str ::= "\"" [^"\\\n]* "\""', ""])


def apply_parameters(code: str, name: str, values: dict) -> str:
    """``code`` with the behaviour function's defaults replaced by ``values`` (formatting and comments kept)."""
    tree = ast.parse(code)
    fn = next(n for n in tree.body if isinstance(n, ast.FunctionDef) and n.name == name)
    args = fn.args.args[len(fn.args.args) - len(fn.args.defaults):] + fn.args.kwonlyargs
    defaults = list(fn.args.defaults) + list(fn.args.kw_defaults)
    lines = code.splitlines(keepends=True)
    offsets = [0]
    for line in lines:
        offsets.append(offsets[-1] + len(line.encode("utf-8")))
    data = code.encode("utf-8")
    edits = []
    for arg, node in zip(args, defaults):
        if node is None or arg.arg not in values:
            continue
        start = offsets[node.lineno - 1] + node.col_offset
        end = offsets[node.end_lineno - 1] + node.end_col_offset
        edits.append((start, end, repr(values[arg.arg]).encode("utf-8")))
    for start, end, text in sorted(edits, reverse=True):
        data = data[:start] + text + data[end:]
    return data.decode("utf-8")


def signature(code: str, name: str) -> str:
    """The behaviour function's ``def`` line and docstring: all the adapt prompt needs to show."""
    tree = ast.parse(code)
    fn = next(n for n in tree.body if isinstance(n, ast.FunctionDef) and n.name == name)
    head = code.splitlines()[fn.lineno - 1: fn.body[0].lineno - 1]
    return "\n".join([*head, f'    """{ast.get_docstring(fn) or ""}"""'])


def adapt_messages(instruction: str, procedure: RobotProcedure | None, example: Example, robot: RobotDescription,
                   defaults: dict, revise: tuple[dict, str] | None = None) -> list[Message]:
    r = example.robots[robot.name]
    question = fill("adapt_question", instruction=instruction, procedure=procedure.r_exp if procedure else "(none)")
    if revise is not None:  # a feedback round: (the current values, the change to make)
        question = fill("adapt_revise", values=json.dumps(revise[0]), change=revise[1]) + question
    return _values_messages(example.instruction, r.r_exp, signature(r.code, example.name), defaults, question)


def _values_messages(shown_instruction: str, shown_procedure: str, shown_code: str, defaults: dict,
                     question: str) -> list[Message]:
    """The choose-the-values conversation: a program's signature and its defaults as the worked answer, then
    the question."""
    shown = fill("adapt_example", example_instruction=shown_instruction, procedure=shown_procedure,
                 example_code=shown_code, defaults=json.dumps(defaults))
    return [Message(role="system", content=prompt("adapt")), Message(role="user", content=shown),
            Message(role="assistant", content=json.dumps(defaults)), Message(role="user", content=question)]


def inherited_ranges(code: str, params: dict, robot: RobotDescription | None,
                     callable_skills: dict[str, Skill] | None = None) -> dict[str, tuple[float, float]]:
    """The range each numeric parameter must keep: a parameter passed as is to a skill's (or a motif's, or a
    learned skill's) argument inherits that argument's range (negated if passed negated); several uses
    intersect. (The model chooses values; a value that only fails when the skill is called would otherwise
    pass every check before the run.)"""
    if robot is None:
        return {}
    signatures = {s.name: s for s in robot.skills} | dict(callable_skills or {})
    out: dict[str, tuple[float, float]] = {}
    for name, uses in feeds(ast.parse(code), params).items():
        lo, hi = -math.inf, math.inf
        for callee, arg in uses:
            negated = arg.startswith("-")
            spec = signatures.get(callee)
            param = next((p for p in spec.params if p.name == arg.lstrip("-")), None) if spec else None
            if param is None or (param.min is None and param.max is None):
                continue
            a = param.min if param.min is not None else -math.inf
            b = param.max if param.max is not None else math.inf
            a, b = (-b, -a) if negated else (a, b)
            lo, hi = max(lo, a), min(hi, b)
        if (lo, hi) != (-math.inf, math.inf):
            out[name] = (lo, hi)
    return out


def _values_task(code: str, name: str, defaults: dict, choices: dict[str, list[str]], messages: list[Message], *,
                 constrained: bool, agent: str, fallbacks: Callable[[Any], list[Any]],
                 pinned: dict | None = None, robot: RobotDescription | None = None,
                 callable_skills: dict[str, Skill] | None = None, pace: str = "") -> CodeTask:
    """A task whose answer is the values of ``name``'s parameters in ``code`` (adapted or assembled programs);
    ``pinned`` values (stated in the instruction) win over whatever is answered. A chosen number outside the
    range its parameter inherits from the skill argument it feeds (``inherited_ranges``) is replaced by the
    parameter's start value (or, if that is outside too, the nearest end of the range). ``pace`` ("slow",
    "fast"; feedback saying how fast): the speeds the answer leaves unchanged, or moves the other way, are scaled
    (``revise_pace``)."""
    pinned = pinned or {}
    ranges = inherited_ranges(code, defaults, robot, callable_skills)
    # feedback that says how fast ("nod more slowly"): a speed the answer does not move that way is scaled (the
    # small model answered the values in use, and the round changed nothing)
    paced = revise_pace(defaults, pace, ranges)

    def in_range(key: str, value):
        if key not in ranges or isinstance(value, bool) or not isinstance(value, (int, float)):
            return value
        lo, hi = ranges[key]
        if lo <= value <= hi:
            return value
        start = defaults.get(key)
        if isinstance(start, (int, float)) and not isinstance(start, bool) and lo <= start <= hi:
            return start
        return type(value)(min(max(value, lo), hi))

    def to_code(values: dict) -> str:
        values = {k: in_range(k, v) for k, v in values.items()}
        for key, value in paced.items():
            answered = values.get(key, defaults[key])
            if not (answered < defaults[key] if pace == "slow" else answered > defaults[key]):
                values[key] = value
        values = {**values, **pinned}
        typed = {k: (float(v) if isinstance(defaults.get(k), float) and isinstance(v, int) else v)
                 for k, v in values.items()}
        return apply_parameters(code, name, typed)

    return CodeTask(agent=agent, messages=messages,
                    grammar=params_grammar(defaults, choices, pinned, ranges) if constrained else None,
                    parse=lambda text: parse_params(text, defaults), to_code=to_code, max_tokens=200,
                    example=name, fallbacks=fallbacks)


def _bind(code: str, defaults: dict, choices: dict[str, list[str]], grounding: Grounding | None
          ) -> tuple[dict, dict, dict]:
    """(defaults with the stated values in, choices narrowed to the stated colours, the pinned values)."""
    if grounding is None or grounding.empty():
        return defaults, choices, {}
    pinned, narrowed, _notes = bind(grounding, ast.parse(code), defaults, choices, SOUNDS)
    return {**defaults, **pinned}, {**choices, **narrowed}, pinned


def adapt_task(instruction: str, procedure: RobotProcedure | None, example: Example, robot: RobotDescription, *,
               constrained: bool = True, agent: str = "codegen", revise: tuple[dict, str] | None = None,
               code: str | None = None, learned: dict[str, Skill] | None = None,
               grounding: Grounding | None = None) -> CodeTask:
    """``revise`` = (current values, change): a feedback round starts from the values in use, and they are
    also what the plausibility check and the fallbacks compare with. ``code``: the program to set values in,
    when it is no longer the example's own (a feedback round after structural edits); ``learned``: the
    signatures of the learned skills it may call."""
    code = code or example.robots[robot.name].code
    defaults, choices = example_parameters(code, robot, example.name, learned)
    if revise is not None:
        defaults = {**defaults, **{k: v for k, v in revise[0].items() if k in defaults}}
    defaults, choices, pinned = _bind(code, defaults, choices, grounding)

    def fallbacks(values: dict | None) -> list[dict]:
        """Undo the model's changes one at a time, then all of them: the example's own defaults work."""
        if values is None:  # no usable answer at all
            return [dict(defaults)]
        changed = [k for k in defaults if values.get(k) != defaults[k]]
        return [{**values, k: defaults[k]} for k in changed] + ([dict(defaults)] if len(changed) > 1 else [])

    return _values_task(code, example.name, defaults, choices,
                        adapt_messages(instruction, procedure, example, robot, defaults, revise),
                        constrained=constrained, agent=agent, fallbacks=fallbacks, pinned=pinned, robot=robot,
                        callable_skills=learned,
                        pace=grounding.pace if revise is not None and grounding is not None else "")


# --- edit -------------------------------------------------------------------------------------------------------


EDIT_SHOTS = 4  # worked feedback shown, the closest to the person's


def edit_messages(instruction: str, feedback: str, change: str, outline: Outline,
                  exclude: tuple[str, ...] = ()) -> list[Message]:
    """The worked edits closest to this feedback (genem.pipeline.feedback_bank), each with the actions of its
    own program, then this program's actions and the feedback."""
    bank = {e.name: e for e in load_examples()}
    convo = [Message(role="system", content=prompt("edit"))]
    for shot in default_index().closest(feedback, EDIT_SHOTS, outline.robot.name, exclude):
        example = bank[shot.example]
        shown = Outline(example.robots[shot.robot].code, load_robot(shot.robot), example.name, {})
        convo.append(Message(role="user", content=fill(
            "edit_question", instruction=example.instruction, actions=", ".join(shown.actions()),
            capabilities=", ".join(shown.capabilities()), feedback=shot.feedback, change=shot.change)))
        convo.append(Message(role="assistant", content=shot.edits))
    convo.append(Message(role="user", content=fill(
        "edit_question", instruction=instruction, actions=", ".join(outline.actions()),
        capabilities=", ".join(outline.capabilities()), feedback=feedback, change=change)))
    return convo


def edit_task(instruction: str, feedback: str, change: str, code: str, entry: str, robot: RobotDescription, *,
              learned: list | None = None, refused: set[str] | frozenset[str] = frozenset(),
              constrained: bool = True, agent: str = "codegen", exclude: tuple[str, ...] = ()) -> CodeTask:
    """Feedback that changes the structure of a copied-and-adapted program, as edits (see genem.pipeline.edits).

    ``learned`` are the ``LearnedCode`` skills the program may call; ``refused`` skills may not be inserted."""
    uses = learned_uses(learned or [], robot)
    outline = Outline(code, robot, entry, uses)
    signatures = [lc.signature for lc in learned or []]

    def to_code(plan: EditPlan) -> str:
        return apply_edits(code, plan.edits, robot, entry, uses)[0]

    return CodeTask(agent=agent, messages=edit_messages(instruction, feedback, change, outline, exclude),
                    grammar=edit_grammar(outline, robot, signatures, refused, feedback) if constrained else None,
                    parse=parse_edits, to_code=to_code, max_tokens=120, example=entry)


# --- assemble ---------------------------------------------------------------------------------------------------


def assemble_task(instruction: str, procedure: RobotProcedure, robot: RobotDescription, learned: list[Skill], *,
                  constrained: bool = True, agent: str = "codegen", exclude: tuple[str, ...] = (),
                  grounding: Grounding | None = None, expose: frozenset[str] = frozenset()) -> CodeTask:
    """A program assembled from the procedure's steps (genem.pipeline.assemble), its values chosen by the model
    as in copy-and-adapt; ``example`` is the assembled function's name."""
    code, name, defaults, choices = assemble(instruction, procedure, robot, learned, exclude, expose)
    defaults, choices, pinned = _bind(code, defaults, choices, grounding)
    question = fill("adapt_question", instruction=instruction, procedure=procedure.r_exp)
    messages = _values_messages(instruction, procedure.r_exp, signature(code, name), defaults, question)
    return _values_task(code, name, defaults, choices, messages, constrained=constrained, agent=agent,
                        fallbacks=lambda values: [dict(defaults)], pinned=pinned, robot=robot,
                        callable_skills={s.name: s for s in learned})


# --- compose ----------------------------------------------------------------------------------------------------


def compose_task(instruction: str, procedure: RobotProcedure | None, name: str, code: str, defaults: dict,
                 choices: dict[str, list[str]], pinned: dict, plan: list[str], *, constrained: bool = True,
                 agent: str = "codegen", robot: RobotDescription | None = None,
                 callable_skills: dict[str, Skill] | None = None) -> CodeTask:
    """A program composed from the instruction's clauses (genem.pipeline.compose); the values it does not
    state are chosen by the model as in copy-and-adapt."""
    shown_plan = "\n".join(plan)
    question = fill("adapt_question", instruction=instruction,
                    procedure=procedure.r_exp if procedure else shown_plan)
    messages = _values_messages(instruction, shown_plan, signature(code, name), defaults, question)
    return _values_task(code, name, defaults, choices, messages, constrained=constrained, agent=agent,
                        fallbacks=lambda values: [dict(defaults)], pinned=pinned, robot=robot,
                        callable_skills=callable_skills)
