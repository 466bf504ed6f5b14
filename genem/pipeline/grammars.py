"""GBNF grammars for the agents' answers, derived from the robot description.

* The instruction agent answers ``Reasoning: ...`` / ``Human expression: ...``.
* The procedure agent answers ``Reasoning: ...`` / ``Procedure:`` and numbered steps, each naming the
  skills it uses in backticks; the grammar only admits the robot's real skill names there.
* The code agent writes Python in the behaviour subset: top-level ``def`` only, statements nested up to
  four levels, and for every skill a call rule with its own parameter names, in order, typed values
  (choices only from the allowed words). Calls to other names (helpers, ``min``, ``math.sin``) take
  plain expressions; the validator checks what the grammar cannot.
"""

from __future__ import annotations

from genem.robots.description import Param, RobotDescription, Skill

MAX_DEPTH = 4
# Bounds on the free text of the two reasoning agents. Each generated token costs about 36 ms under a grammar on two
# cores (SmolLM2-135M), and the small model writes until a cap stops it: measured here, the procedure answer filled
# its 180-token cap on every instruction tried. The bounds keep the answers as long as the worked examples' median
# (reasoning 158 characters, a step 62, a human expression 79) and stop after four steps.
REASONING_CHARS = 160
EXPRESSION_CHARS = 120
STEP_CHARS = 64
MAX_STEPS = 4
MAX_SKILLS_PER_STEP = 3


def instruction_grammar() -> str:
    return "\n".join([
        r'root ::= "Reasoning: " reasoning "\nHuman expression: " expression',
        f"reasoning ::= [^\\n]{{1,{REASONING_CHARS}}}",
        f"expression ::= [^\\n]{{1,{EXPRESSION_CHARS}}}",
        "",
    ])


def lit(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def procedure_grammar(skill_names: list[str]) -> str:
    names = " | ".join(lit(n) for n in sorted(skill_names, key=len, reverse=True))
    return "\n".join([
        f'root ::= "Reasoning: " line "\\nProcedure:\\n" step{{1,{MAX_STEPS}}}',
        f"line ::= [^\\n]{{1,{REASONING_CHARS}}}",
        f'step ::= [1-{MAX_STEPS}] ". " words " (" skill (", " skill){{0,{MAX_SKILLS_PER_STEP - 1}}} ")." "\\n"',
        f"words ::= [^\\n(`.]{{1,{STEP_CHARS}}}",
        f'skill ::= "`" skillname "`"',
        f"skillname ::= {names}",
        "",
    ])


def _value_rule(p: Param) -> str:
    if p.type == "choice":
        words = " | ".join(lit(c) for c in p.choices or [])
        return f'("\\"" ({words}) "\\"" | "\'" ({words}) "\'" | name)'
    if p.type == "str":
        return "(string | fstring | name)"
    if p.type == "bool":
        return '("True" | "False" | name)'
    if p.type == "person":
        return "name"
    return "expr"


def _skill_rules(skill: Skill) -> list[str]:
    """``tilt_head(angle=..., speed=...)``: parameters in declared order, required ones present, the first
    one optionally positional, commas only between arguments that are there.

    ``-s<i>`` matches the arguments from parameter i on with no leading comma, ``-r<i>`` with one.
    """
    base = _rule_name(skill)
    n = len(skill.params)
    if n == 0:
        return [f'{base} ::= "{skill.name}()"']
    rules = [f'{base} ::= "{skill.name}(" {base}-s0 ")"', f'{base}-s{n} ::= ""', f'{base}-r{n} ::= ""']
    for i, p in enumerate(skill.params):
        value = _value_rule(p)
        arg = f'("{p.name}=")? {value}' if i == 0 else f'"{p.name}=" {value}'
        start = [f"{arg} {base}-r{i + 1}"] + ([] if p.required else [f"{base}-s{i + 1}"])
        rest = [f'", " {arg} {base}-r{i + 1}'] + ([] if p.required else [f"{base}-r{i + 1}"])
        rules.append(f"{base}-s{i} ::= " + " | ".join(start))
        rules.append(f"{base}-r{i} ::= " + " | ".join(rest))
    return rules


def _rule_name(skill: Skill) -> str:
    return "sk-" + skill.name.replace("_", "-")


_EXPRESSIONS = r'''
expr ::= orexpr (" if " orexpr " else " orexpr)?
orexpr ::= andexpr (" or " andexpr)*
andexpr ::= notexpr (" and " notexpr)*
notexpr ::= "not " notexpr | cmp
cmp ::= arith (cmpop arith)*
cmpop ::= " < " | " > " | " <= " | " >= " | " == " | " != " | " is not " | " is " | " in " | " not in "
arith ::= term ((" + " | " - ") term)*
term ::= factor ((" * " | " / " | " // " | " % ") factor)*
factor ::= "-" factor | power
power ::= atom (" ** " factor)?
atom ::= number | string | fstring | "True" | "False" | "None" | call | name "." field | name "[" expr "]" | name | "(" expr ")" | "[" (expr (", " expr)*)? "]"
call ::= skillcall | "math." mathname "(" args? ")" | "math." mathname | name "(" args? ")"
args ::= arg (", " arg)*
arg ::= (name "=")? expr
name ::= [a-zA-Z] [a-zA-Z0-9_]*
number ::= [0-9]+ ("." [0-9]+)?
string ::= "\"" [^"\\\n]* "\"" | "'" [^'\\\n]* "'"
fstring ::= "f\"" ([^"{}\\\n] | "{" expr "}")* "\""
comment ::= "  # " [^\n]*
'''


def _statements() -> str:
    lines = []
    for depth in range(1, MAX_DEPTH + 1):
        ind = '"' + "    " * depth + '"'
        nxt = depth + 1
        simple = f"stmt{depth} ::= {ind} simple comment? \"\\n\" | {ind} \"#\" [^\\n]* \"\\n\""
        if depth < MAX_DEPTH:
            simple += (f' | {ind} "if " expr ":\\n" block{nxt} ({ind} "elif " expr ":\\n" block{nxt})*'
                       f' ({ind} "else:\\n" block{nxt})?'
                       f' | {ind} "for " name (", " name)? " in " expr ":\\n" block{nxt}'
                       f' | {ind} "while " expr ":\\n" block{nxt}')
        lines.append(simple)
        lines.append(f"block{depth} ::= stmt{depth}+")
    lines.append('simple ::= "return" (" " expr)? | "pass" | "break" | "continue" | '
                 'target " = " expr | name (" += " | " -= " | " *= " | " /= ") expr | call')
    lines.append('target ::= name ("[" expr "]")? | name (", " name)+')
    return "\n".join(lines)


_LITERALS = r'''
expr ::= "-"? number
name ::= [a-zA-Z] [a-zA-Z0-9_]*
number ::= [0-9]+ ("." [0-9]+)?
string ::= "\"" [^"\\\n]* "\"" | "'" [^'\\\n]* "'"
fstring ::= string
'''


def call_rules(skills: tuple[Skill, ...] | list[Skill], person_fields: tuple[str, ...] | list[str],
               literal_only: bool = False) -> list[str]:
    """The rules behind ``skillcall`` (one typed rule per skill) and ``expr``: shared by the code grammar and
    the edit grammar (an inserted call is typed as a call in a written program). ``literal_only``: numbers are
    literals, strings plain strings (an inserted call has no program around it to compute them from)."""
    from genem.execution.validator import MATH_NAMES

    skill_rules = [rule for s in skills for rule in _skill_rules(s)]
    names = " | ".join(_rule_name(s) for s in skills)
    if literal_only:
        return [f"skillcall ::= {names}", *skill_rules, _LITERALS.strip()]
    field = " | ".join(lit(f) for f in person_fields)
    math_names = " | ".join(lit(n) for n in sorted(MATH_NAMES, key=lambda n: (-len(n), n)))  # stable order
    return [f"skillcall ::= {names}", *skill_rules, _EXPRESSIONS.strip(), f"field ::= {field}",
            f"mathname ::= {math_names}"]


def _code_grammar(skills: tuple[Skill, ...], person_fields: tuple[str, ...]) -> str:
    head = [
        r'root ::= func ("\n" "\n"? func)?  ("\n" "\n"? func)?',
        r'func ::= "def " name "(" params? "):\n" doc block1',
        r'params ::= param (", " param)*',
        r'param ::= name (": " ("float" | "int" | "str" | "bool"))? (" = " ("-"? number | string | "True" | "False" | "None"))?',
        r'doc ::= "    \"\"\"" [^"\n]+ "\"\"\"\n"',
    ]
    rules = call_rules(skills, person_fields)
    return "\n".join([*head, rules[0], *rules[1:-3], _statements(), *rules[-3:], ""])


def code_grammar(robot: RobotDescription, learned: list[Skill] | None = None) -> str:
    key = (robot.name, tuple(s.model_dump_json() for s in learned or []))
    if key not in _CACHE:
        _CACHE[key] = _code_grammar(tuple(robot.skills) + tuple(learned or []), tuple(robot.person_fields))
    return _CACHE[key]


_CACHE: dict[tuple, str] = {}
