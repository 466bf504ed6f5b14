"""Running a validated program: instrumentation, a closed namespace, budgets and skill proxies.

Only a :class:`~genem.execution.validator.Program` (already checked) gets here. Before it is compiled,
its tree is instrumented: every function entry counts recursion depth, every loop iteration counts a
step, and ``**``, ``*`` and ``+`` go through guards that refuse huge numbers, strings and lists. The
code runs with empty builtins; the only names it can reach are the skill proxies and pure helpers.
"""

from __future__ import annotations

import ast
import math
import re
import sys
import time
from contextlib import contextmanager
from dataclasses import dataclass, field
from types import SimpleNamespace
from typing import Any, Callable

from genem.execution.errors import ProgramError, RunStopped
from genem.execution.signatures import bind, describe
from genem.execution.validator import (MATH_NAMES, MAX_FORMAT_WIDTH, MAX_POW_EXPONENT, MAX_RANGE, Program,
                                      deep_enough)
from genem.robots.description import Skill
from genem.sim.simulator import PersonView

FILENAME = "<behaviour>"
MAX_SEQUENCE = 10_000
MAX_COMPARED = 100_000  # items looked at when comparing or hashing one nested value
MAX_ERROR_TEXT = 300
MAX_INT_BITS = 4_096


@dataclass
class Limits:
    """Budgets of one run. Simulated time is enforced by the simulator; the rest here."""

    sim_time_s: float = 60.0
    steps: int = 100_000  # loop iterations plus function calls
    recursion: int = 30
    skill_calls: int = 2_000
    wall_time_s: float = 20.0  # a last resort for pure-Python busy loops


@dataclass
class Counters:
    steps: int = 0
    depth: int = 0
    skill_calls: int = 0
    started: float = field(default_factory=time.monotonic)
    expired: bool = False  # the wall-clock alarm went off (see wall_clock)


def _caller_line() -> int | None:
    frame = sys._getframe(2)
    while frame is not None:
        if frame.f_code.co_filename == FILENAME:
            return frame.f_lineno
        frame = frame.f_back
    return None


def _stop(code: str, message: str, **kw) -> RunStopped:
    return RunStopped(ProgramError(code=code, message=message, line=_caller_line(), **kw))


_GUARDED_OPS = {ast.Pow: "**", ast.Mult: "*", ast.Add: "+", ast.Mod: "%"}
# one '%' conversion: mapping key, flags, width, precision, length modifier, type
_PERCENT_SPEC = re.compile(r"%(?:\([^)]*\))?[-+ #0]*(\*|\d+)?(?:\.(\*|\d*))?[hlL]?(.)", re.S)
MAX_ROUND_DIGITS = 100


def _size_over(value: Any, limit: int, text: bool = True) -> bool:
    """Whether ``value`` is more than ``limit`` units of work for C: the characters of its str/repr (``text``), or
    the items a comparison or hash looks at. The items of nested lists, tuples and dicts are counted as many times
    as they are shared, without building anything (a list of a list of a list repeated a thousand times each is a
    billion items to print or compare, but only three lists in memory); the walk stops as soon as it is over."""
    stack, total = [value], 0
    while stack:
        item = stack.pop()
        if isinstance(item, str):
            total += len(item) + 2 if text else 1 + len(item) // 16
        elif isinstance(item, (list, tuple)):
            total += 2 + len(item) if text else 1
            if total <= limit:
                stack.extend(item)
        elif isinstance(item, dict):
            total += 2 + 2 * len(item) if text else 1
            if total <= limit:
                stack.extend(item.keys())
                stack.extend(item.values())
        elif isinstance(item, int) and not isinstance(item, bool):
            total += item.bit_length() // 3 + 1 if text else 1
        else:
            total += 8 if text else 1
        if total > limit:
            return True
    return False


def _located(stmts: list[ast.stmt], where: ast.AST) -> list[ast.stmt]:
    """Inserted hook statements carry the line of the node they guard (a budget error names the loop's line)."""
    for stmt in stmts:
        for node in ast.walk(stmt):
            if hasattr(node, "lineno"):
                node.lineno = node.end_lineno = where.lineno
                node.col_offset = node.end_col_offset = where.col_offset
    return stmts


class _Instrument(ast.NodeTransformer):
    """Insert budget hooks. Runs after validation, so the hooks' underscore names cannot clash."""

    def visit_FunctionDef(self, node: ast.FunctionDef) -> ast.AST:
        self.generic_visit(node)
        enter = _located(ast.parse(f"_g_enter({node.name!r})").body, node)
        exit_ = _located(ast.parse("_g_exit()").body, node)
        body = node.body
        doc = []
        if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
            doc, body = body[:1], body[1:]
        node.body = doc + enter + [ast.Try(body=body or [ast.Pass()], handlers=[], orelse=[], finalbody=exit_)]
        return node

    def _loop(self, node):
        self.generic_visit(node)
        node.body = _located(ast.parse("_g_tick()").body, node) + node.body
        return node

    visit_For = _loop
    visit_While = _loop

    def visit_BinOp(self, node: ast.BinOp) -> ast.AST:
        self.generic_visit(node)
        op = _GUARDED_OPS.get(type(node.op))
        if op is None:
            return node
        return ast.Call(func=ast.Name("_g_binop", ast.Load()), args=[ast.Constant(op), node.left, node.right],
                        keywords=[])

    def visit_AugAssign(self, node: ast.AugAssign) -> ast.AST:
        self.generic_visit(node)
        op = _GUARDED_OPS.get(type(node.op))
        if op is None or not isinstance(node.target, ast.Name):
            return node
        value = ast.Call(func=ast.Name("_g_binop", ast.Load()),
                         args=[ast.Constant(op), ast.Name(node.target.id, ast.Load()), node.value], keywords=[])
        return ast.Assign(targets=[ast.Name(node.target.id, ast.Store())], value=value)

    def visit_comprehension(self, node: ast.comprehension) -> ast.AST:
        self.generic_visit(node)
        # every iteration of every 'for' of a comprehension is a step, whether its filters keep the item or not
        node.ifs = [ast.Call(ast.Name("_g_step", ast.Load()), [], []), *node.ifs]
        return node

    def visit_FormattedValue(self, node: ast.FormattedValue) -> ast.AST:
        # what an f-string prints is checked for size before it is printed (the format spec is constant text)
        node.value = ast.Call(ast.Name("_g_show", ast.Load()), [self.visit(node.value)], [])
        return node

    @staticmethod
    def _sized(node: ast.expr) -> ast.expr:
        if isinstance(node, ast.Constant):
            return node
        return ast.Call(ast.Name("_g_sized", ast.Load()), [node], [])

    def visit_Compare(self, node: ast.Compare) -> ast.AST:
        # comparing (and hashing) nested lists and tuples is work in C: their size is checked first
        self.generic_visit(node)
        node.left = self._sized(node.left)
        node.comparators = [self._sized(c) for c in node.comparators]
        return node

    def visit_Subscript(self, node: ast.Subscript) -> ast.AST:
        self.generic_visit(node)
        if not isinstance(node.slice, ast.Slice):
            node.slice = self._sized(node.slice)
        return node

    def visit_Dict(self, node: ast.Dict) -> ast.AST:
        self.generic_visit(node)
        node.keys = [None if k is None else self._sized(k) for k in node.keys]
        return node

    def visit_JoinedStr(self, node: ast.JoinedStr) -> ast.AST:
        self.generic_visit(node)
        return ast.Call(ast.Name("_g_text", ast.Load()), [node], [])


class Sandbox:
    """Executes one program against a robot, turning every skill call into a checked, traced call."""

    def __init__(self, program: Program, skills: dict[str, Skill], call_skill: Callable[[Skill, dict, int | None], Any],
                 limits: Limits, counters: Counters | None = None, filename: str = FILENAME):
        self.program = program
        self.skills = skills
        self.call_skill = call_skill
        self.limits = limits
        self.counters = counters or Counters()  # shared with the learned skills' sandboxes: one budget per run
        self.filename = filename

    # --- guards -------------------------------------------------------------------------------------------

    def _tick(self) -> None:
        c = self.counters
        c.steps += 1
        if c.expired:
            raise _stop("budget-wall-time", f"program computed for more than {self.limits.wall_time_s:g} s of real "
                                            "time without finishing")
        if c.steps > self.limits.steps:
            raise _stop("budget-steps", f"step budget of {self.limits.steps} loop iterations and calls exceeded")
        if c.steps % 1000 == 0 and time.monotonic() - c.started > self.limits.wall_time_s:
            raise _stop("budget-wall-time", f"program computed for more than {self.limits.wall_time_s:g} s of real "
                                            "time without finishing")

    def _step(self) -> bool:
        self._tick()
        return True

    def _enter(self, name: str) -> None:
        self._tick()
        self.counters.depth += 1
        if self.counters.depth > self.limits.recursion:
            raise _stop("budget-recursion", f"calls nested more than {self.limits.recursion} deep (in '{name}'); "
                                            "avoid deep recursion", call=name)

    def _exit(self) -> None:
        self.counters.depth -= 1

    @staticmethod
    def _binop(op: str, a: Any, b: Any) -> Any:
        if op == "**":
            if isinstance(b, (int, float)) and isinstance(a, (int, float)) and abs(a) > 1 and (
                    abs(b) > MAX_POW_EXPONENT or (isinstance(a, int) and a.bit_length() * abs(b) > MAX_INT_BITS)):
                raise _stop("huge-number", f"{describe(a)} ** {describe(b)} is too large")
            return a ** b
        if op == "*":
            if isinstance(a, int) and isinstance(b, int) and a.bit_length() + b.bit_length() > MAX_INT_BITS:
                raise _stop("huge-number", "multiplication makes a number too large")
            for seq, n in ((a, b), (b, a)):
                if isinstance(seq, (str, list, tuple)) and isinstance(n, int) and len(seq) * n > MAX_SEQUENCE:
                    raise _stop("huge-string", f"repeating a {type(seq).__name__} of {len(seq)} items {n} times "
                                               f"makes more than {MAX_SEQUENCE}")
            return a * b
        if op == "%":
            if isinstance(a, str):
                Sandbox._check_percent(a, b)
                return Sandbox._text(a % b)
            return a % b
        if isinstance(a, (str, list, tuple)) and isinstance(b, (str, list, tuple)) and len(a) + len(b) > MAX_SEQUENCE:
            raise _stop("huge-string", f"joining makes a {type(a).__name__} longer than {MAX_SEQUENCE}")
        return a + b

    @staticmethod
    def _check_percent(fmt: str, args: Any) -> None:
        for width, precision, _ in _PERCENT_SPEC.findall(fmt):
            if "*" in (width, precision):
                raise _stop("huge-string", "a '*' width or precision in a '%' format string is not allowed; write "
                                           "the number in the format")
            if any(n and int(n) > MAX_FORMAT_WIDTH for n in (width, precision)):
                raise _stop("huge-string", f"format width or precision in a '%' format string is too large (at "
                                           f"most {MAX_FORMAT_WIDTH})")
        Sandbox._show(args)

    @staticmethod
    def _show(value: Any) -> Any:
        """``value``, if its text is not too long to print (checked before it is printed)."""
        if isinstance(value, (list, tuple, dict)) and _size_over(value, MAX_SEQUENCE):
            raise _stop("huge-string", f"printing this {type(value).__name__} makes text longer than "
                                       f"{MAX_SEQUENCE} characters")
        return value

    @staticmethod
    def _sized(value: Any) -> Any:
        """``value``, if comparing or hashing it is not a huge amount of work (nested, shared lists and tuples)."""
        if isinstance(value, (list, tuple, dict)) and _size_over(value, MAX_COMPARED, text=False):
            raise _stop("huge-loop", f"comparing or looking up this {type(value).__name__} means looking at more "
                                     f"than {MAX_COMPARED} items")
        return value

    @staticmethod
    def _min(*args: Any, **kwargs: Any) -> Any:
        Sandbox._sized(args)
        return min(*args, **kwargs)

    @staticmethod
    def _max(*args: Any, **kwargs: Any) -> Any:
        Sandbox._sized(args)
        return max(*args, **kwargs)

    @staticmethod
    def _text(value: Any) -> Any:
        if isinstance(value, str) and len(value) > MAX_SEQUENCE:
            raise _stop("huge-string", f"text of {len(value)} characters is longer than {MAX_SEQUENCE}")
        return value

    @staticmethod
    def _str(*args: Any) -> str:
        if len(args) > 1:
            raise _stop("argument-count", "str() takes one value", call="str")
        return Sandbox._text(str(Sandbox._show(args[0]))) if args else ""

    @staticmethod
    def _sum(values: Any, start: Any = 0) -> Any:
        if isinstance(start, bool) or not isinstance(start, (int, float)):
            raise _stop("argument-type", f"sum() adds numbers; its start must be a number, not {describe(start)}",
                        call="sum")
        return sum(values, start)

    @staticmethod
    def _round(number: Any, ndigits: Any = None) -> Any:
        if ndigits is not None and not (isinstance(ndigits, int) and -MAX_ROUND_DIGITS <= ndigits <= MAX_ROUND_DIGITS):
            raise _stop("argument-range", f"round(): digits must be a whole number from {-MAX_ROUND_DIGITS} to "
                                          f"{MAX_ROUND_DIGITS}, not {describe(ndigits)}", call="round")
        return round(number) if ndigits is None else round(number, ndigits)

    @staticmethod
    def _range(*args: Any) -> range:
        for a in args:
            if isinstance(a, bool) or not isinstance(a, int):
                raise _stop("argument-type", f"range() needs whole numbers, got {describe(a)}", call="range")
        r = range(*args)
        if len(r) > MAX_RANGE:
            raise _stop("huge-loop", f"range() of {len(r)} steps is too long (at most {MAX_RANGE})", call="range")
        return r

    def _proxy(self, skill: Skill) -> Callable[..., Any]:
        def call(*args: Any, **kwargs: Any) -> Any:
            line = _caller_line()
            bound, errors = bind(skill, args, kwargs, line)
            if errors:
                raise RunStopped(errors[0])
            self.counters.skill_calls += 1
            if self.counters.skill_calls > self.limits.skill_calls:
                raise RunStopped(ProgramError(code="budget-calls", line=line, call=skill.name,
                                              message=f"more than {self.limits.skill_calls} skill calls"))
            return self.call_skill(skill, bound, line)

        call.__name__ = skill.name
        return call

    # --- running ------------------------------------------------------------------------------------------

    def namespace(self) -> dict[str, Any]:
        safe_math = SimpleNamespace(**{n: getattr(math, n) for n in MATH_NAMES})
        ns: dict[str, Any] = {
            "__builtins__": {},
            "math": safe_math, "min": self._min, "max": self._max, "abs": abs, "round": self._round, "len": len, "int": int,
            "float": float, "str": self._str, "bool": bool, "sum": self._sum, "range": self._range,
            "_g_tick": self._tick, "_g_step": self._step, "_g_enter": self._enter, "_g_exit": self._exit,
            "_g_binop": self._binop, "_g_show": self._show, "_g_text": self._text, "_g_sized": self._sized,
        }
        for name, skill in self.skills.items():
            ns[name] = self._proxy(skill)
        return ns

    def compile(self):
        with deep_enough():  # a long sum is a deep tree: room for visiting and compiling it
            return self._compile()

    def _compile(self):
        tree = _Instrument().visit(ast.parse(self.program.source, filename=self.filename))
        for node in ast.walk(tree):  # annotations document; they never run (the validator allowed only type names)
            if isinstance(node, ast.arg):
                node.annotation = None
            elif isinstance(node, ast.FunctionDef):
                node.returns = None
        ast.fix_missing_locations(tree)
        # dont_inherit: no __future__ flag of this module changes how the program compiles
        return compile(tree, self.filename, "exec", flags=0, dont_inherit=True)

    def define(self) -> Callable[..., Any]:
        """Define the program's functions in a closed namespace; return the behaviour function."""
        ns = self.namespace()
        exec(self.compile(), ns)  # noqa: S102 - validated, instrumented, empty builtins
        return ns[self.program.entry]

    def run(self, params: dict[str, Any]) -> Any:
        """Define the program's functions and call the behaviour function with ``params``."""
        return self.define()(**params)


def _is_guarded_code(filename: str) -> bool:
    """Code the wall-clock alarm may interrupt: the program's own, a learned skill's, the guards in this module
    (never the simulator in the middle of a step)."""
    return filename == FILENAME or filename.startswith("<skill:") or filename == __file__


@contextmanager
def wall_clock(seconds: float, counters: Counters):
    """Stop the program after ``seconds`` of real time even where the step counter does not tick (a comprehension
    filter, a long expression): a SIGALRM interrupts it with a budget error naming the line it was at. Only in the
    main thread of a process of its own (the isolated child); elsewhere nothing. Work stuck inside one C call is
    not interrupted by a signal: the parent's hard deadline (isolation.py) ends that."""
    import signal
    import threading

    if threading.current_thread() is not threading.main_thread() or not hasattr(signal, "setitimer"):
        yield
        return

    def alarm(signum, frame):
        counters.expired = True
        if frame is not None and _is_guarded_code(frame.f_code.co_filename):
            line = None
            while frame is not None:
                if frame.f_code.co_filename == FILENAME:
                    line = frame.f_lineno
                    break
                frame = frame.f_back
            raise RunStopped(ProgramError(code="budget-wall-time", line=line,
                                          message=f"program computed for more than {seconds:g} s of real time "
                                                  "without finishing"))
        signal.setitimer(signal.ITIMER_REAL, 0.05)  # inside the simulator: at its next step or the next alarm

    previous = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, max(0.001, seconds - (time.monotonic() - counters.started)))
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def runtime_error(exc: BaseException) -> ProgramError:
    """Turn an exception raised by program code into a structured error with its line."""
    line = None
    tb = exc.__traceback__
    while tb is not None:
        if tb.tb_frame.f_code.co_filename == FILENAME:
            line = tb.tb_lineno
        tb = tb.tb_next
    if isinstance(exc, RecursionError):
        return ProgramError(code="budget-recursion", line=line, message="recursion too deep")
    if isinstance(exc, MemoryError):
        return ProgramError(code="budget-memory", line=line, message="program ran out of memory")
    if isinstance(exc, AttributeError) and isinstance(getattr(exc, "obj", None), type(None)):
        return ProgramError(code="none-value", line=line,
                            message="used a Person field on None: check that a person was found (`if person:`)")
    text = " ".join(str(exc).split())  # one line, and short (a KeyError repeats its whole key)
    if len(text) > MAX_ERROR_TEXT:
        text = text[:MAX_ERROR_TEXT - 3] + "..."
    return ProgramError(code="runtime-error", line=line, message=f"{type(exc).__name__}: {text}")


__all__ = ["Limits", "Sandbox", "runtime_error", "wall_clock", "PersonView"]
