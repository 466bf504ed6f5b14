"""Structural edits of a behaviour program: how feedback that changes the structure reaches the code.

With copy-and-adapt the program's structure comes from a worked example, so feedback such as "blink before
you speak", "nod three times" or "do not speak" cannot be met by new parameter values, and a small model
cannot rewrite a whole program soundly. It can name an edit in a small typed language, decoded under a
grammar built from the program (the actions it performs) and the robot description (typed skill calls):

    insert <call> before <action> | after <action> | at start | at end
    first <action> then <action>         swap <action> and <action>
    repeat <action> <n> times            remove <capability>
    keep                                 (the structure stays as it is)

An <action> is a skill, learned skill or helper function the program calls; an edit applies to the statement
of the behaviour function that first performs it, looking into early-exit guards (``if p is None: ...;
return``) last. A <capability> is a skill group of the robot description (``light``, ``speech``...) or one
skill. Edits rewrite the source line by line, so formatting and comments are kept; the result is validated
and dry-run like any other program, and a failed edit's error goes back to the model.
"""

from __future__ import annotations

import ast
import re
from dataclasses import dataclass
from typing import Literal

from pydantic import BaseModel

from genem.pipeline.grammars import call_rules, lit
from genem.pipeline.parsing import AnswerError
from genem.pipeline.retrieval import TextIndex
from genem.robots.description import RobotDescription, Skill

MAX_EDITS = 3
MAX_REPEAT = 10
INDENT = "    "


class EditError(ValueError):
    """An edit that cannot be applied to this program (the message says why, for the repair loop)."""


class Edit(BaseModel):
    op: Literal["insert", "move", "swap", "repeat", "remove", "keep"]
    call: str | None = None  # insert: the new call
    where: Literal["before", "after", "start", "end"] | None = None  # insert
    action: str | None = None  # insert/move/swap/repeat: the action it applies to
    other: str | None = None  # move: the action to go before; swap: the other action
    times: int | None = None  # repeat
    capability: str | None = None  # remove

    def text(self) -> str:
        if self.op == "insert":
            place = f"at {self.where}" if self.where in ("start", "end") else f"{self.where} {self.action}"
            return f"insert {self.call} {place}"
        if self.op == "move":
            return f"first {self.action} then {self.other}"
        if self.op == "swap":
            return f"swap {self.action} and {self.other}"
        if self.op == "repeat":
            return f"repeat {self.action} {self.times} times"
        if self.op == "remove":
            return f"remove {self.capability}"
        return "keep"


class EditPlan(BaseModel):
    """The edit agent's parsed answer."""

    edits: list[Edit]

    def refused(self, robot: RobotDescription) -> set[str]:
        """The skills its ``remove`` edits rule out for good (a capability group or one skill)."""
        return {s.name for e in self.edits if e.op == "remove" for s in robot.skills
                if e.capability in (s.group, s.name)}


_PATTERNS = [
    ("insert", re.compile(r"^insert (?P<call>.+\)) (?:(?P<where>before|after) (?P<action>\w+)|at (?P<edge>start|end))$")),
    ("move", re.compile(r"^(?:first (?P<action>\w+),? then (?P<other>\w+)|move (?P<action2>\w+) before (?P<other2>\w+))$")),
    ("swap", re.compile(r"^swap (?P<action>\w+) and (?P<other>\w+)$")),
    ("repeat", re.compile(r"^repeat (?P<action>\w+) (?P<times>\d+) times?$")),
    ("remove", re.compile(r"^remove (?P<capability>\w+)$")),
    ("keep", re.compile(r"^keep$")),
]


def parse_edits(text: str) -> EditPlan:
    """One edit per line (blank lines and a leading ``-`` or number are tolerated)."""
    edits = []
    for raw in text.strip().splitlines():
        line = re.sub(r"^\s*(?:[-*]|\d+[.)])\s*", "", raw).strip().rstrip(".").strip("`")
        if not line:
            continue
        for op, pattern in _PATTERNS:
            m = pattern.match(line)
            if m:
                g = m.groupdict()
                if op == "insert":
                    edits.append(Edit(op=op, call=g["call"], where=g["where"] or g["edge"], action=g["action"]))
                elif op == "move":
                    edits.append(Edit(op=op, action=g["action"] or g["action2"], other=g["other"] or g["other2"]))
                elif op == "repeat":
                    edits.append(Edit(op=op, action=g["action"], times=int(g["times"])))
                else:
                    edits.append(Edit(op=op, **{k: v for k, v in g.items() if v is not None}))
                break
        else:
            raise AnswerError(f"'{line}' is not an edit; write insert, move, swap, repeat, remove or keep")
    if not edits:
        raise AnswerError("the answer has no edit")
    if len(edits) > MAX_EDITS:
        raise AnswerError(f"at most {MAX_EDITS} edits at once")
    return EditPlan(edits=edits)


# --- reading a program --------------------------------------------------------------------------------------


def _blocks(stmt: ast.stmt) -> list[list[ast.stmt]]:
    return [b for b in (getattr(stmt, "body", None), getattr(stmt, "orelse", None)) if b]


def _direct_calls(node: ast.AST) -> list[str]:
    return [n.func.id for n in ast.walk(node) if isinstance(n, ast.Call) and isinstance(n.func, ast.Name)]


def _is_guard(stmt: ast.stmt) -> bool:
    """``if ...: ...; return`` with no else: an early exit, taken only when something is missing."""
    return isinstance(stmt, ast.If) and not stmt.orelse and isinstance(stmt.body[-1], ast.Return)


@dataclass
class Outline:
    """What a program does, as the edits see it: its functions, and which skills each statement performs."""

    source: str
    robot: RobotDescription
    entry_name: str
    learned_uses: dict[str, set[str]]  # learned skill -> the robot skills it uses (transitively)

    def __post_init__(self) -> None:
        self.tree = ast.parse(self.source)
        self.functions = {n.name: n for n in self.tree.body if isinstance(n, ast.FunctionDef)}
        if self.entry_name not in self.functions:
            raise EditError(f"the program has no function '{self.entry_name}'")
        self.entry = self.functions[self.entry_name]
        self._uses: dict[str, set[str]] = {}
        self.parents: dict[int, list[ast.stmt]] = {}
        for fn in self.functions.values():
            self._index(fn.body)

    def _index(self, stmts: list[ast.stmt]) -> None:
        for s in stmts:
            self.parents[id(s)] = stmts
            for b in _blocks(s):
                self._index(b)

    def uses(self, name: str, seen: frozenset[str] = frozenset()) -> set[str]:
        """Every action ``name`` performs: itself, and for a helper or learned skill what it calls."""
        if name in self._uses:
            return self._uses[name]
        out = {name}
        if name in self.learned_uses:
            out |= self.learned_uses[name]
        elif name in self.functions and name not in seen:
            for callee in _direct_calls(self.functions[name]):
                out |= self.uses(callee, seen | {name})
        self._uses[name] = out
        return out

    def involves(self, stmt: ast.AST) -> set[str]:
        out: set[str] = set()
        for callee in _direct_calls(stmt):
            out |= self.uses(callee)
        return out

    def actions(self) -> list[str]:
        """The skills, learned skills and helpers the behaviour performs, in the order it first reaches them."""
        order: list[str] = []

        def visit(fn: ast.FunctionDef, stack: tuple[str, ...]) -> None:
            for node in _calls_in_order(fn.body):
                name = node.func.id
                if name in self.functions and name not in stack:
                    if name not in order:
                        order.append(name)
                    visit(self.functions[name], stack + (name,))
                elif self._is_action(name) and name not in order:
                    order.append(name)
                    order.extend(s for s in sorted(self.learned_uses.get(name, ())) if s not in order)

        visit(self.entry, (self.entry_name,))
        return order

    def _is_action(self, name: str) -> bool:
        return self.robot.skill(name) is not None or name in self.learned_uses

    def capabilities(self) -> list[str]:
        """The skill groups the program uses, then the skills themselves: what ``remove`` can name."""
        skills = [a for a in self.actions() if self.robot.skill(a) is not None]
        groups = []
        for s in skills:
            g = self.robot.skill(s).group
            if g not in groups:
                groups.append(g)
        return groups + skills

    def locate(self, action: str) -> ast.stmt:
        """The innermost statement of the behaviour function that first performs ``action``."""
        deferred: list[ast.stmt] = []

        def find(stmts: list[ast.stmt], look_in_guards: bool) -> ast.stmt | None:
            for s in stmts:
                if action not in self.involves(s):
                    continue
                if _is_guard(s) and not look_in_guards:
                    deferred.append(s)
                    continue
                for b in _blocks(s):
                    hit = find(b, look_in_guards)
                    if hit is not None:
                        return hit
                return s
            return None

        hit = find(self.entry.body, False)
        for guard in deferred:
            hit = hit or find([guard], True)
        if hit is None:
            raise EditError(f"the behaviour never performs '{action}'; actions it performs: "
                            f"{', '.join(self.actions()) or '(none)'}")
        return hit

    def body_statements(self) -> list[ast.stmt]:
        """The behaviour function's statements after its docstring."""
        body = self.entry.body
        if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant) \
                and isinstance(body[0].value.value, str):
            return body[1:]
        return body


def _calls_in_order(stmts: list[ast.stmt]) -> list[ast.Call]:
    calls = [n for s in stmts for n in ast.walk(s) if isinstance(n, ast.Call) and isinstance(n.func, ast.Name)]
    return sorted(calls, key=lambda n: (n.lineno, n.col_offset))


# --- changing a program -------------------------------------------------------------------------------------


def _span(stmt: ast.stmt) -> tuple[int, int]:
    return stmt.lineno - 1, stmt.end_lineno  # type: ignore[return-value]


def _reindent(lines: list[str], old: int, new: int) -> list[str]:
    out = []
    for line in lines:
        if not line.strip():
            out.append(line)
            continue
        lead = len(line) - len(line.lstrip(" "))
        out.append(" " * max(0, lead - old + new) + line.lstrip(" "))
    return out


def _contains(outer: ast.stmt, inner: ast.stmt) -> bool:
    return outer is not inner and outer.lineno <= inner.lineno and inner.end_lineno <= outer.end_lineno


class _Editor:
    def __init__(self, source: str, robot: RobotDescription, entry: str, learned_uses: dict[str, set[str]]):
        self.robot, self.entry, self.learned_uses = robot, entry, learned_uses
        self.source = source if source.endswith("\n") else source + "\n"
        self.refused: set[str] = set()

    def outline(self) -> Outline:
        return Outline(self.source, self.robot, self.entry, self.learned_uses)

    def apply(self, edit: Edit) -> None:
        o = self.outline()
        lines = self.source.splitlines(keepends=True)
        if edit.op == "keep":
            return
        if edit.op == "insert":
            lines = self._insert(o, lines, edit)
        elif edit.op == "move":
            lines = self._move(o, lines, edit)
        elif edit.op == "swap":
            lines = self._swap(o, lines, edit)
        elif edit.op == "repeat":
            lines = self._repeat(o, lines, edit)
        elif edit.op == "remove":
            lines = self._remove(o, lines, edit)
        self.source = "".join(lines)
        try:
            ast.parse(self.source)
        except SyntaxError as e:  # pragma: no cover - the edits keep blocks whole; a guard for the unexpected
            raise EditError(f"'{edit.text()}' would break the program (line {e.lineno}: {e.msg})") from None

    def _insert(self, o: Outline, lines: list[str], edit: Edit) -> list[str]:
        try:
            call = ast.parse(edit.call or "", mode="eval").body
        except SyntaxError:
            raise EditError(f"'{edit.call}' is not a call") from None
        if not (isinstance(call, ast.Call) and isinstance(call.func, ast.Name)):
            raise EditError(f"'{edit.call}' is not a call of a skill or function")
        body = o.body_statements()
        if edit.where in ("before", "after"):
            at = o.locate(edit.action or "")
            col = at.col_offset
            pos = at.lineno - 1 if edit.where == "before" else at.end_lineno
        elif edit.where == "start" or not body:
            col = (body[0] if body else o.entry.body[0]).col_offset
            pos = body[0].lineno - 1 if body else o.entry.body[-1].end_lineno
        else:
            last = body[-1]
            col = last.col_offset
            pos = last.lineno - 1 if isinstance(last, ast.Return) else last.end_lineno
        return lines[:pos] + [" " * col + (edit.call or "") + "\n"] + lines[pos:]

    def _pair(self, o: Outline, edit: Edit) -> tuple[ast.stmt, ast.stmt]:
        a, b = o.locate(edit.action or ""), o.locate(edit.other or "")
        if a is b:
            raise EditError(f"'{edit.action}' and '{edit.other}' are done by the same statement "
                            f"(line {a.lineno}); they cannot be reordered")
        if _contains(a, b) or _contains(b, a):
            outer = a if _contains(a, b) else b
            raise EditError(f"'{edit.action}' and '{edit.other}' are nested in one another (line {outer.lineno}); "
                            "they cannot be reordered")
        return a, b

    def _move(self, o: Outline, lines: list[str], edit: Edit) -> list[str]:
        a, b = self._pair(o, edit)
        if a.lineno < b.lineno:
            return lines  # already first
        (a0, a1), (b0, _) = _span(a), _span(b)
        moved = _reindent(lines[a0:a1], a.col_offset, b.col_offset)
        rest = lines[:a0] + ([" " * a.col_offset + "pass\n"] if len(o.parents[id(a)]) == 1 else []) + lines[a1:]
        return rest[:b0] + moved + rest[b0:]

    def _swap(self, o: Outline, lines: list[str], edit: Edit) -> list[str]:
        a, b = self._pair(o, edit)
        first, second = (a, b) if a.lineno < b.lineno else (b, a)
        (f0, f1), (s0, s1) = _span(first), _span(second)
        f_lines = _reindent(lines[f0:f1], first.col_offset, second.col_offset)
        s_lines = _reindent(lines[s0:s1], second.col_offset, first.col_offset)
        return lines[:f0] + s_lines + lines[f1:s0] + f_lines + lines[s1:]

    def _repeat(self, o: Outline, lines: list[str], edit: Edit) -> list[str]:
        times = edit.times or 0
        if not 2 <= times <= MAX_REPEAT:
            raise EditError(f"repeat takes 2 to {MAX_REPEAT} times, not {times}")
        first = o.locate(edit.action or "")
        siblings = o.parents[id(first)]
        i = siblings.index(first)
        last = first
        # a run of statements that each perform the action is one unit: an inline nod is down, then up
        while i + 1 < len(siblings) and edit.action in set(_direct_calls(siblings[i + 1])) \
                and not _blocks(siblings[i + 1]):
            i += 1
            last = siblings[i]
        start, end = first.lineno - 1, last.end_lineno
        used = {n.id for n in ast.walk(o.tree) if isinstance(n, ast.Name)}
        var = next(f"repeat_{k}" if k else "repeat" for k in range(100) if (f"repeat_{k}" if k else "repeat") not in used)
        col = first.col_offset
        head = " " * col + f"for {var} in range({times}):\n"
        return lines[:start] + [head] + _reindent(lines[start:end], col, col + len(INDENT)) + lines[end:]

    def _remove(self, o: Outline, lines: list[str], edit: Edit) -> list[str]:
        name = edit.capability or ""
        group = [s.name for s in self.robot.skills if s.group == name]
        if group:
            skills = set(group)
        elif self.robot.skill(name) is not None:
            skills = {name}
        else:
            groups = sorted({s.group for s in self.robot.skills})
            raise EditError(f"'{name}' is neither a capability ({', '.join(groups)}) nor a skill of the robot")
        self.refused |= skills
        doomed = skills | {n for n in self.learned_uses if self.learned_uses[n] & skills}
        drop: list[ast.stmt] = []
        for fn in o.functions.values():
            for node in ast.walk(fn):
                if isinstance(node, ast.Expr) and isinstance(node.value, ast.Call) \
                        and isinstance(node.value.func, ast.Name) and node.value.func.id in doomed:
                    drop.append(node)
        dropped = {id(s) for s in drop}
        out = list(lines)
        for s in sorted(drop, key=lambda s: s.lineno, reverse=True):
            s0, s1 = _span(s)
            siblings = o.parents[id(s)]
            keep_block = all(id(x) in dropped for x in siblings) and s is siblings[0]
            out[s0:s1] = [" " * s.col_offset + "pass\n"] if keep_block else []
        left = [n for fn in ast.parse("".join(out)).body for n in ast.walk(fn)
                if isinstance(n, ast.Call) and isinstance(n.func, ast.Name) and n.func.id in doomed]
        if left:
            raise EditError(f"'{left[0].func.id}' is used on line {left[0].lineno} in a way that cannot simply be "
                            f"removed (its result is used)")
        return out


def apply_edits(source: str, edits: list[Edit], robot: RobotDescription, entry: str,
                learned_uses: dict[str, set[str]] | None = None) -> tuple[str, set[str]]:
    """The edited program, and the skills a ``remove`` refused (later rounds must not call them again)."""
    editor = _Editor(source, robot, entry, learned_uses or {})
    for edit in edits:
        editor.apply(edit)
    return editor.source, editor.refused


def learned_uses(learned: list, robot: RobotDescription) -> dict[str, set[str]]:
    """For each learned skill (``LearnedCode``: name + source), the robot skills it uses, through other learned
    skills too."""
    direct = {lc.name: set(_direct_calls(ast.parse(lc.source))) for lc in learned}
    out: dict[str, set[str]] = {}

    def close(name: str, seen: frozenset[str]) -> set[str]:
        if name in out:
            return out[name]
        found = set()
        for callee in direct.get(name, ()):
            if robot.skill(callee) is not None:
                found.add(callee)
            elif callee in direct and callee not in seen:
                found |= {callee} | close(callee, seen | {name})
        out[name] = found
        return found

    for lc in learned:
        close(lc.name, frozenset())
    return out


# --- the grammar --------------------------------------------------------------------------------------------


_LITERAL_TYPES = {bool: "bool", int: "int", float: "float", str: "str"}


def helper_skill(fn: ast.FunctionDef) -> Skill:
    """A program's helper function as a typed skill, so an inserted call to it is typed like a skill call:
    parameters with a literal default are optional and typed by it; one without a default is a required
    person (or a number, if annotated so); one defaulting to None is left out (its default is used)."""
    from genem.robots.description import Param

    args = fn.args.args
    defaults = [None] * (len(args) - len(fn.args.defaults)) + list(fn.args.defaults)
    params = []
    for a, d in zip(args, defaults):
        annotation = a.annotation.id if isinstance(a.annotation, ast.Name) else None
        if d is None:
            kind = annotation if annotation in ("float", "int", "str", "bool") else "person"
            params.append(Param(name=a.arg, type=kind, doc="", required=True))
        elif isinstance(d, ast.Constant) and type(d.value) in _LITERAL_TYPES:
            params.append(Param(name=a.arg, type=_LITERAL_TYPES[type(d.value)], doc="", default=d.value))
    return Skill(name=fn.name, doc=ast.get_docstring(fn) or "", params=params)


def _words(name: str) -> str:
    return name.replace("_", " ")


def closest(names: list[str], texts: list[str], feedback: str, at_most: int) -> list[str]:
    """The names whose texts the feedback speaks of (BM25, at least half the best score), at most ``at_most``;
    all of them when it speaks of none. The grammar then offers only these: the model still chooses, but
    among the actions the person named."""
    if not names:
        return []
    scores = TextIndex(texts).scores(feedback, ignore={"not"})  # a negation says which edit, not which action
    best = max(scores)
    if best <= 0:
        return list(names)
    order = sorted(range(len(names)), key=lambda i: (-scores[i], i))
    return [names[i] for i in order if scores[i] >= best / 2][:at_most]


# what kind of change a person's words ask for, read before the model chooses the edit (a 135M model confuses
# "before you say it, blink" with removing the light): each kind's alternatives in the edit grammar
_ORDER = re.compile(r"\bfirst\b[^.]*\b(?:then|before|after)\b|\bswap\b|\bswitch\s+(?:the\s+)?order\b|"
                    r"\b(?:the\s+)?other\s+way\s+(?:a)?round\b|\breverse\s+the\s+order\b|\bin\s+the\s+opposite\s+order\b",
                    re.IGNORECASE)
_INSERT = re.compile(r"\b(?:before|after|afterwards|beforehand|at\s+the\s+(?:start|end|beginning)|add|also|as\s+well|"
                     r"then\s+(?:also|add))\b", re.IGNORECASE)
_REPEAT = re.compile(r"\b(?:twice|thrice|(?:\d+|two|three|four|five|six|seven|eight|nine)\s+times|again|repeat|more\s+times)\b",
                     re.IGNORECASE)
# where an inserted action goes, said beside it: "before you say excuse me", "after the nod", "at the end"
_ANCHOR = re.compile(r"\b(?:before|after|once|when|as\s+soon\s+as)\s+(?:you(?:'ve|\s+have)?\s+|the\s+|your\s+)?[^,.;!?]*|"
                     r"\bat\s+the\s+(?:start|end|beginning)\b", re.IGNORECASE)
EDIT_KINDS = {"insert": r'"insert " newcall " " where', "order": r'"first " action " then " action | "swap " action " and " action',
              "repeat": r'"repeat " action " " count " times"', "remove": r'"remove " capability'}


def edit_kinds(feedback: str | None) -> list[str]:
    """The kinds of edit the feedback's words call for ("Do not use your light": remove; "say it twice": repeat;
    "first say it, then look": order; "before you speak, blink yellow": insert); all kinds when they say none."""
    if not feedback:
        return list(EDIT_KINDS)
    from genem.pipeline.clauses import unquoted
    from genem.pipeline.grounding import ground

    text = unquoted(feedback)
    if ground(text).prohibited:
        return ["remove"]
    if _ORDER.search(text):
        return ["order"]
    if _INSERT.search(text):
        return ["insert"]
    if _REPEAT.search(text):
        return ["repeat"]
    return list(EDIT_KINDS)


def _as_said(skill: Skill, feedback: str, robot: RobotDescription) -> Skill:
    """The skill with its colour and sound choices narrowed to those the feedback names ("blink the light green
    before you nod": green only), as stated values bind a new behaviour's grammar."""
    from genem.pipeline.grounding import ground

    said = ground(feedback, robot)
    params = []
    for p in skill.params:
        for stated in (said.colours, said.sounds):
            if p.choices and stated and set(stated) & set(p.choices):
                p = p.model_copy(update={"choices": [c for c in p.choices if c in stated], "required": True,
                                         "default": p.default if p.default in stated else None})  # (said, so given)
        params.append(p)
    return skill.model_copy(update={"params": params})


def edit_grammar(outline: Outline, robot: RobotDescription, learned: list[Skill] | None = None,
                 refused: set[str] | frozenset[str] = frozenset(), feedback: str | None = None) -> str:
    """Edits that name only this program's actions and the robot's capabilities, with typed inserted calls.
    With ``feedback``, the actions, capabilities and insertable skills are narrowed to those it speaks of."""
    actions = outline.actions()
    if not actions:
        raise EditError("the behaviour performs no actions to edit")
    kinds = edit_kinds(feedback)
    caps = outline.capabilities() or sorted({s.group for s in robot.skills})
    skills = [s for s in list(robot.skills) + list(learned or []) if s.name not in refused]
    helpers = [n for n in outline.functions if n != outline.entry_name]
    if feedback is not None:
        docs = {s.name: s.doc for s in skills} | {
            n: ast.get_docstring(outline.functions[n]) or "" for n in helpers}
        # a group by its everyday words only: every skill's doc says "head" or "person", so docs blur groups
        group_text = {g: f"{g} {robot.group_words.get(g, '')}" for g in {s.group for s in robot.skills}}
        actions = closest(actions, [f"{_words(a)} {docs.get(a, '')}" for a in actions], feedback, 4)
        groups = [c for c in caps if c in group_text]
        named = closest(groups, [group_text[g] for g in groups], feedback, 2)
        # a person names a capability in words ("do not speak"): the groups it speaks of, else single skills
        caps = named if groups and named != groups else closest(
            caps, [group_text.get(c) or f"{_words(c)} {docs.get(c, '')}" for c in caps], feedback, 3)
        callable_ = [s.name for s in skills] + helpers
        # what to insert is what the feedback asks for beside where it goes ("before you say excuse me, blink
        # your lights yellow": the blinking)
        beside = _ANCHOR.sub(" ", feedback) if kinds == ["insert"] else ""
        # (an insertion said beside its place is one thing: the skill that reads as it, alone)
        one = bool(beside.strip(" ,.?!"))
        wanted = closest(callable_, [f"{_words(n)} {docs.get(n, '')}" for n in callable_], beside if one else feedback,
                         1 if one else 3)
        skills = [s for s in skills if s.name in wanted]
        helpers = [h for h in helpers if h in wanted]
        if not skills:  # the grammar needs a skillcall rule; offer the closest robot skill
            skills = [s for s in robot.skills if s.name not in refused][:1]
        skills = [_as_said(s, feedback, robot) for s in skills]

    def alts(names: list[str]) -> str:
        return " | ".join(lit(n) for n in sorted(names, key=lambda n: (-len(n), n)))

    skills = skills + [helper_skill(outline.functions[h]) for h in helpers]  # helpers are called typed too
    rules = [
        r'root ::= edit',  # one edit per round: a small model adds a second, made-up one when it may
        "edit ::= " + " | ".join((['"keep"'] if kinds == list(EDIT_KINDS) else []) + [EDIT_KINDS[k] for k in kinds]),
        r'where ::= "before " action | "after " action | "at start" | "at end"',
        r'count ::= [2-9]',
        f"action ::= {alts(actions)}",
        f"capability ::= {alts(caps)}",
        "newcall ::= skillcall",
    ]
    return "\n".join([*rules, *call_rules(skills, list(robot.person_fields), literal_only=True), ""])


__all__ = ["Edit", "EditPlan", "EditError", "Outline", "apply_edits", "edit_grammar", "learned_uses", "parse_edits"]
