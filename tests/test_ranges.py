"""A value the model chooses is range-checked from where the program uses it, before the program runs."""

from __future__ import annotations

from genem.llm.base import Message
from genem.pipeline.codegen import _values_task, inherited_ranges
from genem.robots import load_robot

CODE = ('def greet(nod_pitch: float = 0.2, arrive: float = 1.2, back: float = 0.3, times: int = 2):\n'
        '    """Greet."""\n'
        '    p = nearest_person()\n'
        '    if p is None:\n'
        '        return\n'
        '    navigate_to_person(person=p, distance=arrive)\n'
        '    for i in range(times):\n'
        '        set_body_pose(pitch=nod_pitch)\n'
        '        set_body_pose(pitch=0.0)\n'
        '    walk(distance=-back)\n')
DEFAULTS = {"nod_pitch": 0.2, "arrive": 1.2, "back": 0.3, "times": 2}


def test_a_parameter_inherits_the_range_of_the_argument_it_feeds():
    ranges = inherited_ranges(CODE, DEFAULTS, load_robot("quadruped"))
    assert ranges["nod_pitch"] == (-0.4, 0.4)
    assert ranges["arrive"] == (0.5, 5.0)
    assert ranges["back"] == (-5.0, 5.0)  # walk(distance=-back): the negated range
    assert "times" not in ranges  # a loop count feeds no skill argument


def test_out_of_range_choices_go_back_to_their_start_values():
    task = _values_task(CODE, "greet", DEFAULTS, {}, [Message(role="user", content="x")], constrained=False,
                        agent="codegen", fallbacks=lambda v: [DEFAULTS], robot=load_robot("quadruped"))
    code = task.to_code({"nod_pitch": 1.35, "arrive": -1.35, "back": 0.5, "times": 3})
    assert "nod_pitch: float = 0.2" in code and "arrive: float = 1.2" in code  # the model's values were refused
    assert "back: float = 0.5" in code and "times: int = 3" in code  # in range: kept
