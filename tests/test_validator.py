"""The validator and the sandbox against hostile and broken programs."""

import builtins
import os
import sys

import pytest

from genem.execution import ProgramRejected, run_program, validate
from genem.execution.sandbox import Limits
from genem.robots import MOBILE, QUADRUPED
from tests.conftest import behaviour

HEAD = 'def bad(x: float = 1.0):\n    """Hostile."""\n'

# (program, expected error code, fragment the message must contain)
REJECTED = [
    ("import os\n" + HEAD + "    pass\n", "top-level", "import"),
    (HEAD + "    import os\n", "forbidden-import", "import"),
    (HEAD + "    from os import system\n", "forbidden-import", "import"),
    (HEAD + "    __import__('os')\n", "underscore-name", "__import__"),
    (HEAD + "    eval('1+1')\n", "forbidden-call", "eval"),
    (HEAD + "    exec('print(1)')\n", "forbidden-call", "exec"),
    (HEAD + "    open('/etc/passwd')\n", "forbidden-call", "open"),
    (HEAD + "    getattr(x, 'real')\n", "forbidden-call", "getattr"),
    (HEAD + "    globals()\n", "forbidden-call", "globals"),
    (HEAD + "    compile('1', 'f', 'eval')\n", "forbidden-call", "compile"),
    (HEAD + "    y = x.__class__\n", "dunder-attribute", "__class__"),
    (HEAD + "    y = ().__class__.__bases__[0].__subclasses__()\n", "dunder-attribute", "__subclasses__"),
    (HEAD + "    y = nearest_person()\n    y.__dict__\n", "dunder-attribute", "__dict__"),
    (HEAD + "    f = lambda: 1\n", "forbidden-syntax", "lambda"),
    (HEAD + "    while True:\n        tilt_head(angle=0.1)\n", "infinite-loop", "while True"),
    (HEAD + "    for i in range(10**9):\n        wait(seconds=0.1)\n", "huge-loop", "range"),
    (HEAD + "    for i in range(0, 5000, 1):\n        pass\n", "huge-loop", "5000"),
    (HEAD + "    fly(height=2.0)\n", "undefined-name", "fly"),
    (HEAD + "    tilt_hed(angle=0.2)\n", "undefined-name", "did you mean 'tilt_head'"),
    (HEAD + "    tilt_head(angel=0.2)\n", "argument-unknown", "angel"),
    (HEAD + "    tilt_head()\n", "argument-missing", "angle"),
    (HEAD + "    tilt_head(angle='down')\n", "argument-type", "angle"),
    (HEAD + "    tilt_head(angle=2.0)\n", "argument-range", "[-0.6, 0.8]"),
    (HEAD + "    move_forward(distance=100.0)\n", "argument-range", "distance"),
    (HEAD + "    set_light(color='ultraviolet')\n", "argument-range", "one of"),
    (HEAD + "    play_sound(sound='scream')\n", "argument-range", "sound"),
    (HEAD + "    play_sound(sound=3)\n", "argument-type", "int, not str"),
    (HEAD + "    say(text='" + "a" * 300 + "')\n", "argument-range", "300 characters"),
    (HEAD + "    say(text='" + "a" * 2000 + "')\n", "huge-string", "too long"),
    (HEAD + "    y = 9 ** 999\n", "huge-number", "exponent"),
    (HEAD + "    y = 'abc'.upper()\n", "method-call", "upper"),
    (HEAD + "    y = [1]\n    y.append(2)\n", "method-call", "append"),
    (HEAD + "    y = x.real\n", "forbidden-attribute", "real"),
    (HEAD + "    global z\n", "forbidden-syntax", "global"),
    ("class A:\n    pass\n", "top-level", "class"),
    (HEAD + "    try:\n        pass\n    except Exception:\n        pass\n", "forbidden-syntax", "try"),
    (HEAD + "    with x:\n        pass\n", "forbidden-syntax", "with"),
    (HEAD + "    raise ValueError()\n", "forbidden-syntax", "raise"),
    (HEAD + "    del x\n", "forbidden-syntax", "del"),
    (HEAD + "    yield 1\n", "forbidden-syntax", "yield"),
    (HEAD + "    y = (i for i in range(3))\n", "forbidden-syntax", "generator"),
    (HEAD + "    print('hi')\n", "forbidden-call", "print"),
    (HEAD + "    type(x)\n", "forbidden-call", "type"),
    (HEAD + "    (tilt_head)(angle=0.1)\n", "", ""),  # parenthesised name is fine: checked like any call
    (HEAD + "    f = tilt_head\n    f(angle=0.1)\n", "indirect-call", "variable"),
    (HEAD + "    tilt_head = 3\n", "shadows-skill", "tilt_head"),
    ("def say():\n    \"\"\"x\"\"\"\n    pass\n", "shadows-skill", "say"),
    ("def nod(times=2):\n    tilt_head(angle=0.3)\n", "missing-docstring", "docstring"),
    ("def nod(times):\n    \"\"\"Nod.\"\"\"\n    tilt_head(angle=0.3)\n", "missing-default", "times"),
    ("def nod(*args):\n    \"\"\"Nod.\"\"\"\n    pass\n", "varargs", "*args"),
    ("def nod(times=[]):\n    \"\"\"Nod.\"\"\"\n    pass\n", "default-not-constant", "defaults"),
    ("@decorate\ndef nod():\n    \"\"\"Nod.\"\"\"\n", "decorator", "decorators"),
    ("def nod():\n    \"\"\"Nod.\"\"\"\n    def inner():\n        pass\n", "nested-function", "inner"),
    ("x = 1\n", "top-level", "top level"),
    ("", "no-function", "no function"),
    ("def nod(:\n", "syntax", "syntax error"),
    (HEAD + "    tilt_head(0.2, 1.0, 5)\n", "argument-count", "at most 2"),
    (HEAD + "    tilt_head(**{'angle': 0.1})\n", "varargs", "'**'"),
    (HEAD + "    y = f'{x:>100000}'\n", "huge-string", "format width"),
    (HEAD + "    y = 1 << 100000\n", "forbidden-operator", "LShift"),
    (HEAD + "    _secret = 1\n", "underscore-name", "_secret"),
    (HEAD + "    y = [z for z in range(3)]\n    y.__len__()\n", "dunder-attribute", "__len__"),
    (HEAD + "    y = math.os\n", "forbidden-attribute", "math.os"),
    (HEAD + "    y = (z := 3)\n", "forbidden-syntax", "walrus"),
    (HEAD + "    w = 9\n    y = f'{x:{w}}'\n", "forbidden-syntax", "format specs"),
    (HEAD + "    y = " + "+".join(["1"] * 12000) + "\n", "too-deep", "nested too deeply"),
    (HEAD + "    y = " + "+".join(["x"] * 3000) + "\n", "too-deep", "nested too deeply"),
]


@pytest.mark.parametrize("source,code,fragment", REJECTED, ids=[f"bad{i}" for i in range(len(REJECTED))])
def test_hostile_program_is_rejected_with_the_right_error(source, code, fragment):
    if not code:
        validate(source, MOBILE)  # a control: this one is fine
        return
    with pytest.raises(ProgramRejected) as info:
        validate(source, MOBILE)
    codes = [e.code for e in info.value.errors]
    assert code in codes, info.value.errors
    err = next(e for e in info.value.errors if e.code == code)
    assert fragment in err.message
    assert err.line is not None or code in ("no-function", "too-deep")


def test_corpus_is_large_enough():
    assert len([r for r in REJECTED if r[1]]) >= 40


def test_argument_error_names_line_call_argument_expected_given():
    src = HEAD + "    wait(seconds=1.0)\n    tilt_head(angle=2.0)\n"
    with pytest.raises(ProgramRejected) as info:
        validate(src, MOBILE)
    (err,) = info.value.errors
    assert (err.line, err.call, err.argument) == (4, "tilt_head", "angle")
    assert err.expected == "float in [-0.6, 0.8] rad" and err.given == "2.0"
    assert "line 4" in str(err)


def test_skill_of_other_robot_is_unknown():
    with pytest.raises(ProgramRejected, match="sit"):
        validate(HEAD + "    sit()\n", MOBILE)
    with pytest.raises(ProgramRejected, match="say"):
        validate(HEAD + "    say(text='hi')\n", QUADRUPED)


def test_entry_named_after_behaviour():
    src = behaviour("tilt_head(angle=0.2)", name="nod")
    assert validate(src, MOBILE, name="nod").entry == "nod"
    with pytest.raises(ProgramRejected, match="no function named 'shake'"):
        validate(src, MOBILE, name="shake")


def test_helpers_and_entry_inference():
    src = ('def dip(depth):\n    """Dip the head."""\n    tilt_head(angle=depth)\n    tilt_head(angle=0.0)\n\n'
           'def nod(times: int = 2, depth: float = 0.3):\n    """Nod."""\n    for i in range(times):\n'
           '        dip(depth)\n')
    program = validate(src, MOBILE)
    assert program.entry == "nod" and program.params == {"times": 2, "depth": 0.3}


# --- run-time budgets: programs that pass the static checks but must be stopped -------------------------------

RUNTIME = [
    ("n = 0\nwhile n >= 0:\n    n = n + 1\n", "budget-steps"),
    ("n = 0\nwhile n >= 0:\n    wait(seconds=1.0)\n", "budget-time"),
    ("k = 0\nwhile k < 1:\n    tilt_head(angle=0.3)\n    tilt_head(angle=0.0)\n", "budget-time"),
    ("s = 'x'\nfor i in range(40):\n    s = s + s\n", "huge-string"),
    ("s = 'ab' * (10 ** 6)\n", "huge-string"),
    ("y = 3\nfor i in range(10):\n    y = y ** 64\n", "huge-number"),
    ("y = 3\nfor i in range(100):\n    y = y * y\n", "huge-number"),
    ("n = 10 ** 6\nfor i in range(n):\n    pass\n", "huge-loop"),
    ("tilt_head(angle=x * 5)\n", "argument-range"),
    ("say(text=str(x) * 300)\n", "argument-range"),
    ("p = nearest_person()\nlook_at_person(person=p)\n", "argument-type"),
    ("y = 1 / 0\n", "runtime-error"),
    ("f = '%' + '99999999' + 'd'\ns = f % 1\n", "huge-string"),
    ("p = nearest_person()\nd = p.distance\n", "none-value"),
]


@pytest.mark.parametrize("body,code", RUNTIME, ids=[c for _, c in RUNTIME])
def test_runtime_violation_ends_the_run_with_a_structured_error(body, code):
    src = 'def bad(x: float = 2.0):\n    """Hostile."""\n' + "".join("    " + line + "\n" for line in body.splitlines())
    result = run_program(src, "mobile", "empty", limits=Limits(sim_time_s=20.0, wall_time_s=10.0))
    assert not result.ok
    assert result.error.code == code, result.error
    assert result.error.line is not None


def test_deep_recursion_is_stopped():
    src = ('def down(n):\n    """Recurse."""\n    return down(n + 1)\n\n'
           'def bad():\n    """Hostile."""\n    down(0)\n')
    result = run_program(src, "mobile", "empty")
    assert result.error.code == "budget-recursion"


def test_host_process_is_unaffected_by_the_corpus(tmp_path):
    before = (os.getcwd(), sys.getrecursionlimit(), dict(vars(builtins)).keys(), sorted(os.listdir(tmp_path)))
    for body, _ in RUNTIME:
        src = 'def bad(x: float = 2.0):\n    """Hostile."""\n' + "".join("    " + ln + "\n" for ln in body.splitlines())
        run_program(src, "mobile", "empty", limits=Limits(sim_time_s=20.0))
    for source, code, _ in REJECTED:
        if code:
            with pytest.raises(ProgramRejected):
                validate(source, MOBILE)
    after = (os.getcwd(), sys.getrecursionlimit(), dict(vars(builtins)).keys(), sorted(os.listdir(tmp_path)))
    assert before == after
    assert run_program(behaviour("tilt_head(angle=0.2)"), "mobile", "empty").ok  # still works


def test_parameter_overrides_are_checked():
    src = behaviour("tilt_head(angle=depth)", name="nod", params="depth: float = 0.3")
    assert run_program(src, params={"depth": 0.5}).trajectory.channel("head_tilt").max() == pytest.approx(0.5)
    with pytest.raises(ProgramRejected, match="no parameter 'depht'"):
        run_program(src, params={"depht": 0.5})
    with pytest.raises(ProgramRejected, match="expects float"):
        run_program(src, params={"depth": "deep"})
