"""Static checking of behaviour programs against an allowlist derived from the robot description.

A behaviour program is Python source in a small subset: top-level function definitions only, one of
them the behaviour itself (named after it, with a docstring and named parameters with defaults).
Code may call the robot's skills, learned skills, its own helper functions and a few pure helpers.
Everything not explicitly allowed is rejected, and every error names the line, the call, the
argument, what was expected and what was given.
"""

from __future__ import annotations

import ast
import difflib
import re
import sys
import threading
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any

from genem.execution.errors import ProgramError, ProgramRejected
from genem.execution.signatures import UNKNOWN, bind
from genem.robots.description import RobotDescription, Skill

MAX_SOURCE_BYTES = 50_000
MAX_STRING_LITERAL = 1_000
MAX_RANGE = 1_000
MAX_POW_EXPONENT = 64
MAX_FORMAT_WIDTH = 200

PURE_HELPERS = {"min", "max", "abs", "round", "range", "len", "int", "float", "str", "bool", "sum"}
MATH_NAMES = {"sin", "cos", "tan", "atan2", "asin", "acos", "atan", "sqrt", "pi", "radians", "degrees", "hypot",
              "floor", "ceil", "copysign", "fabs", "e", "tau", "exp", "log"}
FORBIDDEN_CALLS = {"eval", "exec", "compile", "open", "getattr", "setattr", "delattr", "hasattr", "globals",
                   "locals", "vars", "dir", "type", "object", "input", "breakpoint", "help", "memoryview",
                   "classmethod", "staticmethod", "super", "property", "print", "iter", "next", "id", "format",
                   "__import__", "exit", "quit"}

ANNOTATION_TYPES = frozenset({"int", "float", "str", "bool", "None", "Person", "list", "dict", "tuple"})
_STATEMENTS = (ast.FunctionDef, ast.Expr, ast.Assign, ast.AugAssign, ast.Return, ast.If, ast.For, ast.While,
               ast.Break, ast.Continue, ast.Pass)
_EXPRESSIONS = (ast.BoolOp, ast.BinOp, ast.UnaryOp, ast.Compare, ast.IfExp, ast.Call, ast.Name, ast.Constant,
                ast.List, ast.Tuple, ast.Dict, ast.Subscript, ast.Slice, ast.Attribute, ast.JoinedStr,
                ast.FormattedValue, ast.ListComp, ast.comprehension, ast.keyword, ast.arguments, ast.arg,
                ast.expr_context, ast.boolop, ast.cmpop, ast.unaryop)
_ALLOWED_BINOPS = (ast.Add, ast.Sub, ast.Mult, ast.Div, ast.FloorDiv, ast.Mod, ast.Pow)
_NODE_WORDS = {ast.Import: "import", ast.ImportFrom: "import", ast.Lambda: "lambda", ast.ClassDef: "class",
               ast.Global: "global", ast.Nonlocal: "nonlocal", ast.Try: "try", ast.Raise: "raise", ast.With: "with",
               ast.Delete: "del", ast.Yield: "yield", ast.YieldFrom: "yield", ast.Await: "await",
               ast.AsyncFunctionDef: "async def", ast.NamedExpr: "':=' (walrus)", ast.GeneratorExp: "generator",
               ast.SetComp: "set comprehension", ast.DictComp: "dict comprehension", ast.Starred: "'*' unpacking",
               ast.Assert: "assert", ast.AnnAssign: "annotated assignment", ast.Set: "set literal",
               ast.Match: "match"}


@dataclass
class Program:
    """A program that passed validation, ready for the sandbox."""

    source: str
    tree: ast.Module
    entry: str
    params: dict[str, Any]  # the behaviour function's parameters and their defaults
    docstring: str
    functions: list[str] = field(default_factory=list)


def _err(code: str, node: ast.AST | None, message: str, **kw) -> ProgramError:
    return ProgramError(code=code, message=message, line=getattr(node, "lineno", None), **kw)


_CONST_OPS = {ast.Add: lambda a, b: a + b, ast.Sub: lambda a, b: a - b, ast.Mult: lambda a, b: a * b,
              ast.Div: lambda a, b: a / b, ast.FloorDiv: lambda a, b: a // b, ast.Mod: lambda a, b: a % b}


def _literal(node: ast.AST) -> tuple[bool, Any]:
    """(True, value) for a constant expression such as ``0.3``, ``-1``, ``'red'`` or ``10 ** 6``.

    Arithmetic on numbers is folded (so ``range(10 ** 9)`` is caught statically); a power with a
    large exponent is left unevaluated and reported by its own check.
    """
    if isinstance(node, ast.BinOp) and isinstance(node.op, (*_CONST_OPS, ast.Pow)):
        ok_a, a = _literal(node.left)
        ok_b, b = _literal(node.right)
        numeric = all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in (a, b))
        if not (ok_a and ok_b and numeric):
            return False, None
        if isinstance(node.op, ast.Pow) and abs(b) > MAX_POW_EXPONENT:
            return False, None
        try:
            value = a ** b if isinstance(node.op, ast.Pow) else _CONST_OPS[type(node.op)](a, b)
        except (ArithmeticError, ValueError):
            return False, None
        return (True, value) if not isinstance(value, int) or value.bit_length() < 4096 else (False, None)
    try:
        return True, ast.literal_eval(node)
    except (ValueError, TypeError, SyntaxError, MemoryError, RecursionError):
        return False, None


MAX_NESTING = 1_000  # levels of the syntax tree: a 500-term sum is 500 deep


def nesting(tree: ast.AST) -> tuple[int, int | None]:
    """The depth of ``tree`` and the line of its deepest node, found without recursion."""
    deepest, line = 0, None
    stack = [(tree, 1)]
    while stack:
        node, depth = stack.pop()
        if depth > deepest:
            deepest, line = depth, getattr(node, "lineno", line)
        stack.extend((child, depth + 1) for child in ast.iter_child_nodes(node))
    return deepest, line


_deep_lock = threading.Lock()
_deep_users = 0
_deep_saved = 0


@contextmanager
def deep_enough():
    """Room on the interpreter's stack for checking, instrumenting and compiling a tree up to MAX_NESTING deep
    (a few Python frames per level; Python's default of 1000 frames is too few for a long sum). Process-wide, so
    counted: the limit goes back when the last user is done."""
    global _deep_users, _deep_saved
    with _deep_lock:
        if _deep_users == 0:
            _deep_saved = sys.getrecursionlimit()
            sys.setrecursionlimit(max(_deep_saved, 6 * MAX_NESTING + 2_000))
        _deep_users += 1
    try:
        yield
    finally:
        with _deep_lock:
            _deep_users -= 1
            if _deep_users == 0:
                sys.setrecursionlimit(_deep_saved)


def parse(source: str, filename: str = "<behaviour>") -> ast.Module:
    if len(source.encode("utf-8", "replace")) > MAX_SOURCE_BYTES:
        raise ProgramRejected([ProgramError(code="source-too-large",
                                            message=f"program is larger than {MAX_SOURCE_BYTES} bytes")])
    try:
        tree = ast.parse(source, filename=filename)
    except SyntaxError as e:
        raise ProgramRejected([ProgramError(code="syntax", line=e.lineno,
                                            message=f"syntax error: {e.msg}")]) from None
    except (RecursionError, MemoryError):
        raise ProgramRejected([ProgramError(code="too-deep", message="program is nested too deeply to parse")]) \
            from None
    except ValueError as e:
        raise ProgramRejected([ProgramError(code="syntax", message=f"cannot parse program: {e}")]) from None
    depth, line = nesting(tree)
    if depth > MAX_NESTING:
        raise ProgramRejected([ProgramError(code="too-deep", line=line, message=f"program is nested {depth} levels "
                                            f"deep (at most {MAX_NESTING}); split long expressions into steps")])
    return tree


def validate(source: str, robot: RobotDescription, *, name: str | None = None,
             learned: dict[str, Skill] | None = None) -> Program:
    """Check ``source`` for ``robot``; return a :class:`Program` or raise :class:`ProgramRejected`."""
    tree = parse(source)
    checker = _Checker(robot, learned or {})
    try:
        with deep_enough():
            errors = checker.check_module(tree, name)
    except RecursionError:
        errors = [ProgramError(code="too-deep", message="program is nested too deeply to check")]
    if errors:
        raise ProgramRejected(errors)
    entry = checker.entry
    assert entry is not None
    params = {}
    with deep_enough():
        for a, d in zip(entry.args.args[len(entry.args.args) - len(entry.args.defaults):], entry.args.defaults):
            params[a.arg] = _literal(d)[1]
        for a, d in zip(entry.args.kwonlyargs, entry.args.kw_defaults):
            params[a.arg] = _literal(d)[1]
    return Program(source=source, tree=tree, entry=entry.name, params=params,
                   docstring=ast.get_docstring(entry) or "", functions=list(checker.functions))


class _Checker:
    def __init__(self, robot: RobotDescription, learned: dict[str, Skill]):
        self.robot = robot
        self.skills: dict[str, Skill] = {s.name: s for s in robot.skills}
        self.skills.update(learned)
        self.person_fields = set(robot.person_fields)
        self.functions: dict[str, ast.FunctionDef] = {}
        self.entry: ast.FunctionDef | None = None
        self.errors: list[ProgramError] = []

    # --- module level ---------------------------------------------------------------------------------------

    def check_module(self, tree: ast.Module, name: str | None) -> list[ProgramError]:
        body = list(tree.body)
        if body and isinstance(body[0], ast.Expr) and isinstance(getattr(body[0], "value", None), ast.Constant) \
                and isinstance(body[0].value.value, str):
            body = body[1:]  # module docstring
        for node in body:
            if isinstance(node, ast.FunctionDef):
                if node.name in self.functions:
                    self.errors.append(_err("duplicate-function", node, f"function '{node.name}' is defined twice"))
                self.functions[node.name] = node
            else:
                what = _NODE_WORDS.get(type(node), type(node).__name__)
                self.errors.append(_err("top-level", node, f"only function definitions are allowed at top level, "
                                                           f"found {what}"))
        if not self.functions:
            self.errors.append(ProgramError(code="no-function", message="the program defines no function; expected "
                                            "one function named after the behaviour"))
            return self.errors
        for fname, node in self.functions.items():
            if not self._check_name_text(fname, node):  # the sandbox's own hooks live under such names
                continue
            if fname in self.skills:
                self.errors.append(_err("shadows-skill", node, f"function '{fname}' has the name of a robot skill; "
                                                               "choose another name"))
            elif fname in PURE_HELPERS or fname in FORBIDDEN_CALLS or fname == "math":
                self.errors.append(_err("shadows-builtin", node, f"function '{fname}' has a reserved name"))
        self.entry = self._find_entry(name)
        for node in self.functions.values():
            self._check_function(node, is_entry=node is self.entry)
        return self.errors

    def _find_entry(self, name: str | None) -> ast.FunctionDef | None:
        if name is not None:
            if name not in self.functions:
                self.errors.append(ProgramError(code="no-entry", message=f"no function named '{name}'; the behaviour "
                                                f"function must be named after the behaviour "
                                                f"(found {', '.join(self.functions)})", expected=name,
                                                given=", ".join(self.functions)))
                return None
            return self.functions[name]
        called = {n.func.id for f in self.functions.values() for n in ast.walk(f)
                  if isinstance(n, ast.Call) and isinstance(n.func, ast.Name)}
        roots = [f for n, f in self.functions.items() if n not in called]
        if len(roots) == 1:
            return roots[0]
        if not roots:
            self.errors.append(ProgramError(code="no-entry", message="every function is called by another; cannot "
                                            "tell which one is the behaviour"))
            return None
        return roots[-1]  # several uncalled functions: the last one defined is the behaviour

    def _check_function(self, fn: ast.FunctionDef, is_entry: bool) -> None:
        a = fn.args
        if fn.decorator_list:
            self.errors.append(_err("decorator", fn, f"function '{fn.name}': decorators are not allowed"))
        if a.vararg or a.kwarg:
            self.errors.append(_err("varargs", fn, f"function '{fn.name}': *args and **kwargs are not allowed; "
                                                   "use named parameters"))
        if a.posonlyargs:
            self.errors.append(_err("posonly", fn, f"function '{fn.name}': positional-only parameters are not allowed"))
        if is_entry:
            if not ast.get_docstring(fn):
                self.errors.append(_err("missing-docstring", fn, f"behaviour function '{fn.name}' needs a docstring "
                                                                 "saying what it does"))
            n_without = len(a.args) - len(a.defaults)
            for arg in a.args[:n_without]:
                self.errors.append(_err("missing-default", fn, f"parameter '{arg.arg}' of behaviour function "
                                                               f"'{fn.name}' needs a default value",
                                        argument=arg.arg))
            for arg, d in zip(a.kwonlyargs, a.kw_defaults):
                if d is None:
                    self.errors.append(_err("missing-default", fn, f"parameter '{arg.arg}' needs a default value",
                                            argument=arg.arg))
        for d in [*a.defaults, *[d for d in a.kw_defaults if d is not None]]:
            ok, value = _literal(d)
            if not ok or not isinstance(value, (int, float, str, bool, type(None))):
                self.errors.append(_err("default-not-constant", d, f"function '{fn.name}': parameter defaults must "
                                                                   "be numbers, strings, booleans or None"))
        params = [x.arg for x in [*a.args, *a.kwonlyargs]]
        for p in params:
            self._check_name_text(p, fn)
        # annotations are code too: only the plain type names of the language
        for x in [*a.args, *a.kwonlyargs, *a.posonlyargs]:
            self._check_annotation(x.annotation, fn, f"parameter '{x.arg}'")
        self._check_annotation(fn.returns, fn, "the return value")
        local = set(params) | self._assigned_names(fn)
        for stmt in fn.body:
            self._check_node(stmt, fn, local)

    @staticmethod
    def _assigned_names(fn: ast.FunctionDef) -> set[str]:
        names: set[str] = set()
        for node in ast.walk(fn):
            if isinstance(node, ast.Name) and isinstance(node.ctx, ast.Store):
                names.add(node.id)
        return names

    def _check_annotation(self, node: ast.AST | None, fn: ast.FunctionDef, what: str) -> None:
        if node is None:
            return
        names = [n.id for n in ast.walk(node) if isinstance(n, ast.Name)]
        allowed_shape = all(isinstance(n, (ast.Name, ast.Load, ast.BinOp, ast.BitOr, ast.Constant))
                            for n in ast.walk(node))
        if not allowed_shape or any(n not in ANNOTATION_TYPES for n in names) or any(
                isinstance(n, ast.Constant) and n.value is not None for n in ast.walk(node)):
            self.errors.append(_err("annotation", node, f"function '{fn.name}': the annotation of {what} may only "
                                                        f"name {', '.join(sorted(ANNOTATION_TYPES))} (or None)"))

    # --- nodes ----------------------------------------------------------------------------------------------

    def _check_name_text(self, name: str, node: ast.AST) -> bool:
        if name.startswith("_"):
            self.errors.append(_err("underscore-name", node, f"names starting with '_' are not allowed ('{name}')",
                                    given=name))
            return False
        return True

    def _check_node(self, node: ast.AST, fn: ast.FunctionDef, local: set[str]) -> None:
        if isinstance(node, ast.FunctionDef):
            self.errors.append(_err("nested-function", node, f"function '{node.name}' is defined inside "
                                                             f"'{fn.name}'; define helpers at top level"))
            return
        if not isinstance(node, _STATEMENTS + _EXPRESSIONS) and not isinstance(node, (ast.operator,)):
            what = _NODE_WORDS.get(type(node), type(node).__name__)
            code = "forbidden-import" if isinstance(node, (ast.Import, ast.ImportFrom)) else "forbidden-syntax"
            self.errors.append(_err(code, node, f"{what} is not allowed in behaviour programs"))
            return
        handler = getattr(self, f"_visit_{type(node).__name__}", None)
        if handler is not None and handler(node, fn, local) is False:
            return
        for child in ast.iter_child_nodes(node):
            self._check_node(child, fn, local)

    def _visit_BinOp(self, node: ast.BinOp, fn, local) -> None:
        if not isinstance(node.op, _ALLOWED_BINOPS):
            self.errors.append(_err("forbidden-operator", node, f"operator {type(node.op).__name__} is not allowed"))
        if isinstance(node.op, ast.Pow):
            ok, exp = _literal(node.right)
            if ok and isinstance(exp, (int, float)) and abs(exp) > MAX_POW_EXPONENT:
                self.errors.append(_err("huge-number", node, f"exponent {exp} is too large (at most "
                                                             f"{MAX_POW_EXPONENT})", given=str(exp)))

    def _visit_AugAssign(self, node: ast.AugAssign, fn, local) -> None:
        if not isinstance(node.target, ast.Name):
            self.errors.append(_err("forbidden-syntax", node, "augmented assignment only to a plain variable"))
        if not isinstance(node.op, _ALLOWED_BINOPS):
            self.errors.append(_err("forbidden-operator", node, f"operator {type(node.op).__name__} is not allowed"))

    def _visit_Assign(self, node: ast.Assign, fn, local) -> None:
        for target in node.targets:
            for sub in ast.walk(target):
                if isinstance(sub, ast.Attribute):
                    self.errors.append(_err("attribute-assign", node, "assigning to attributes is not allowed"))

    def _visit_Constant(self, node: ast.Constant, fn, local) -> None:
        v = node.value
        if isinstance(v, (str, bytes)) and len(v) > MAX_STRING_LITERAL:
            self.errors.append(_err("huge-string", node, f"string literal of {len(v)} characters is too long "
                                                         f"(at most {MAX_STRING_LITERAL})", given=str(len(v))))
        if isinstance(v, bytes):
            self.errors.append(_err("forbidden-syntax", node, "bytes literals are not allowed"))
        if isinstance(v, int) and not isinstance(v, bool) and abs(v) > 10**12:
            self.errors.append(_err("huge-number", node, "integer literal is too large", given=str(v)[:30]))

    def _visit_FormattedValue(self, node: ast.FormattedValue, fn, local) -> None:
        if node.format_spec is not None and any(isinstance(n, ast.FormattedValue)
                                                for n in ast.walk(node.format_spec)):
            self.errors.append(_err("forbidden-syntax", node, "format specs computed at run time are not allowed"))
            return
        spec = "".join(str(n.value) for n in ast.walk(node.format_spec) if isinstance(n, ast.Constant)) \
            if node.format_spec is not None else ""
        if any(int(n) > MAX_FORMAT_WIDTH for n in re.findall(r"\d+", spec)):
            self.errors.append(_err("huge-string", node, f"format width or precision in '{spec[:40]}' is too large "
                                                         f"(at most {MAX_FORMAT_WIDTH})"))

    def _visit_While(self, node: ast.While, fn, local) -> None:
        ok, value = _literal(node.test)
        has_break = any(isinstance(n, ast.Break) for n in ast.walk(node))
        if ok and value and not has_break:
            self.errors.append(_err("infinite-loop", node, "'while True' without a break never ends; loop a fixed "
                                                           "number of times with range() or add a condition"))

    def _visit_Name(self, node: ast.Name, fn, local) -> None:
        if not self._check_name_text(node.id, node):
            return
        if isinstance(node.ctx, ast.Store):
            if node.id in self.skills or node.id in PURE_HELPERS or node.id in self.functions or node.id == "math":
                self.errors.append(_err("shadows-skill", node, f"cannot assign to '{node.id}': it names a skill, "
                                                               "a helper or a function"))
            return
        if node.id in local or node.id in self.functions or node.id in self.skills or node.id in PURE_HELPERS \
                or node.id == "math":
            return
        if node.id in FORBIDDEN_CALLS:
            self.errors.append(_err("forbidden-name", node, f"'{node.id}' is not allowed in behaviour programs",
                                    given=node.id))
            return
        self.errors.append(self._undefined(node.id, node))

    def _undefined(self, name: str, node: ast.AST) -> ProgramError:
        known = list(self.skills) + list(self.functions) + sorted(PURE_HELPERS)
        close = difflib.get_close_matches(name, known, n=1)
        hint = f"; did you mean '{close[0]}'?" if close else ""
        return _err("undefined-name", node, f"'{name}' is not defined: not a robot skill, a learned skill, a "
                                            f"function of this program or a helper{hint}", call=name, given=name)

    def _visit_Attribute(self, node: ast.Attribute, fn, local) -> bool | None:
        if node.attr.startswith("_"):
            self.errors.append(_err("dunder-attribute", node, f"attribute '{node.attr}' is not allowed",
                                    given=node.attr))
            return False
        if isinstance(node.value, ast.Name) and node.value.id == "math" and "math" not in local:
            if node.attr not in MATH_NAMES:
                self.errors.append(_err("forbidden-attribute", node, f"math.{node.attr} is not available; allowed: "
                                                                     f"{', '.join(sorted(MATH_NAMES))}",
                                        given=f"math.{node.attr}"))
            return False
        if node.attr not in self.person_fields:
            self.errors.append(_err("forbidden-attribute", node,
                                    f"attribute '.{node.attr}' is not allowed; only Person fields may be read "
                                    f"({', '.join(self.person_fields)})", expected="a Person field",
                                    given=node.attr))
        return None

    def _visit_Call(self, node: ast.Call, fn, local) -> bool | None:
        f = node.func
        if isinstance(f, ast.Attribute):
            if isinstance(f.value, ast.Name) and f.value.id == "math" and f.attr in MATH_NAMES:
                self._check_plain_args(node, f"math.{f.attr}")
                return None
            if f.attr.startswith("_"):
                self.errors.append(_err("dunder-attribute", node, f"attribute '{f.attr}' is not allowed",
                                        given=f.attr))
                return False
            self.errors.append(_err("method-call", node, f"calling '.{f.attr}()' is not allowed; call robot skills, "
                                                         "your own functions and helpers by name",
                                    call=f.attr, given=ast.unparse(f)[:60]))
            return False
        if not isinstance(f, ast.Name):
            self.errors.append(_err("indirect-call", node, "only functions called by name are allowed",
                                    given=ast.unparse(f)[:60]))
            return False
        name = f.id
        if name.startswith("_") or name in FORBIDDEN_CALLS:
            self._check_name_text(name, f) if name.startswith("_") else self.errors.append(
                _err("forbidden-call", node, f"'{name}' is not allowed in behaviour programs", call=name, given=name))
            return False
        if name in local and name not in self.functions:
            self.errors.append(_err("indirect-call", node, f"'{name}' is a variable, not a function", call=name))
            return False
        if name in self.skills:
            self._check_skill_call(node, self.skills[name])
        elif name in self.functions:
            self._check_function_call(node, self.functions[name])
        elif name in PURE_HELPERS:
            self._check_plain_args(node, name)
            if name == "range":
                self._check_range(node)
        else:
            self.errors.append(self._undefined(name, node))
            return False
        for child in [*node.args, *[k.value for k in node.keywords]]:
            self._check_node(child, fn, local)
        return False

    def _check_plain_args(self, node: ast.Call, name: str) -> None:
        if any(isinstance(a, ast.Starred) for a in node.args) or any(k.arg is None for k in node.keywords):
            self.errors.append(_err("varargs", node, f"{name}(): '*' and '**' arguments are not allowed", call=name))

    def _check_range(self, node: ast.Call) -> None:
        values = [_literal(a) for a in node.args]
        if len(node.args) > 3 or node.keywords:
            self.errors.append(_err("argument-count", node, "range() takes 1 to 3 positional arguments", call="range"))
            return
        if values and all(ok and isinstance(v, int) for ok, v in values):
            try:
                n = len(range(*[v for _, v in values]))
            except (ValueError, OverflowError):
                n = MAX_RANGE + 1
            if n > MAX_RANGE:
                self.errors.append(_err("huge-loop", node, f"range() of {n} steps is too long (at most {MAX_RANGE})",
                                        call="range", expected=f"at most {MAX_RANGE} steps", given=str(n)))

    def _check_skill_call(self, node: ast.Call, skill: Skill) -> None:
        self._check_plain_args(node, skill.name)
        if any(isinstance(a, ast.Starred) for a in node.args) or any(k.arg is None for k in node.keywords):
            return
        # Literal arguments are checked now; the others at run time.
        args = tuple(self._static_value(a) for a in node.args)
        kwargs = {k.arg: self._static_value(k.value) for k in node.keywords}
        self.errors.extend(bind(skill, args, kwargs, node.lineno)[1])

    @staticmethod
    def _static_value(node: ast.AST) -> Any:
        ok, value = _literal(node)
        return value if ok else UNKNOWN

    def _check_function_call(self, node: ast.Call, target: ast.FunctionDef) -> None:
        self._check_plain_args(node, target.name)
        a = target.args
        names = [x.arg for x in [*a.args, *a.kwonlyargs]]
        if len(node.args) > len(a.args):
            self.errors.append(_err("argument-count", node, f"{target.name}() takes at most {len(a.args)} positional "
                                                            f"arguments, got {len(node.args)}", call=target.name))
        for k in node.keywords:
            if k.arg is not None and k.arg not in names:
                self.errors.append(_err("argument-unknown", node, f"{target.name}() has no argument '{k.arg}'; "
                                                                  f"it takes: {', '.join(names) or 'no arguments'}",
                                        call=target.name, argument=k.arg))
        required = [x.arg for x in a.args[:len(a.args) - len(a.defaults)]]
        given = {x.arg for x in a.args[:len(node.args)]} | {k.arg for k in node.keywords}
        for r in required:
            if r not in given:
                self.errors.append(_err("argument-missing", node, f"{target.name}() needs argument '{r}'",
                                        call=target.name, argument=r))
