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
from dataclasses import dataclass, field
from types import SimpleNamespace
from typing import Any, Callable

from genem.execution.errors import ProgramError, RunStopped
from genem.execution.signatures import bind, describe
from genem.execution.validator import MATH_NAMES, MAX_FORMAT_WIDTH, MAX_POW_EXPONENT, MAX_RANGE, Program
from genem.robots.description import Skill
from genem.sim.simulator import PersonView

FILENAME = "<behaviour>"
MAX_SEQUENCE = 10_000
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
_FORMAT_WIDTH = re.compile(r"%[-+ #0]*(\d+)")


class _Instrument(ast.NodeTransformer):
    """Insert budget hooks. Runs after validation, so the hooks' underscore names cannot clash."""

    def visit_FunctionDef(self, node: ast.FunctionDef) -> ast.AST:
        self.generic_visit(node)
        enter = ast.parse(f"_g_enter({node.name!r})").body
        exit_ = ast.parse("_g_exit()").body
        body = node.body
        doc = []
        if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
            doc, body = body[:1], body[1:]
        node.body = doc + enter + [ast.Try(body=body or [ast.Pass()], handlers=[], orelse=[], finalbody=exit_)]
        return node

    def _loop(self, node):
        self.generic_visit(node)
        node.body = ast.parse("_g_tick()").body + node.body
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

    def visit_ListComp(self, node: ast.ListComp) -> ast.AST:
        self.generic_visit(node)
        # count each produced element as a step
        node.elt = ast.Tuple([ast.Call(ast.Name("_g_tick", ast.Load()), [], []), node.elt], ast.Load())
        node.elt = ast.Subscript(node.elt, ast.Constant(1), ast.Load())
        return node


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
        if c.steps > self.limits.steps:
            raise _stop("budget-steps", f"step budget of {self.limits.steps} loop iterations and calls exceeded")
        if c.steps % 1000 == 0 and time.monotonic() - c.started > self.limits.wall_time_s:
            raise _stop("budget-wall-time", f"program computed for more than {self.limits.wall_time_s:g} s of real "
                                            "time without finishing")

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
            if isinstance(a, str) and any(int(w) > MAX_FORMAT_WIDTH for w in _FORMAT_WIDTH.findall(a)):
                raise _stop("huge-string", "format width in a '%' format string is too large")
            return a % b
        if isinstance(a, (str, list, tuple)) and isinstance(b, (str, list, tuple)) and len(a) + len(b) > MAX_SEQUENCE:
            raise _stop("huge-string", f"joining makes a {type(a).__name__} longer than {MAX_SEQUENCE}")
        return a + b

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
            "math": safe_math, "min": min, "max": max, "abs": abs, "round": round, "len": len, "int": int,
            "float": float, "str": str, "bool": bool, "sum": sum, "range": self._range,
            "_g_tick": self._tick, "_g_enter": self._enter, "_g_exit": self._exit, "_g_binop": self._binop,
        }
        for name, skill in self.skills.items():
            ns[name] = self._proxy(skill)
        return ns

    def compile(self):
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
    return ProgramError(code="runtime-error", line=line, message=f"{type(exc).__name__}: {exc}")


__all__ = ["Limits", "Sandbox", "runtime_error", "PersonView"]
