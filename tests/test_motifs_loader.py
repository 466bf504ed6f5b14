"""The motif format: ranges read from the docstring, bad motifs refused with a clear message."""

import pytest

from genem.robots.motifs import MotifError, motif_skills, parse_motif

GOOD = '''def flash(color: str = "red", times: int = 2, on_s: float = 0.25):
    """Flash: a quick signal.

    color: colour
    times: 1..10
    on_s: 0.1..2.0 s
    """
    for i in range(times):
        set_light(color=color)
        wait(seconds=on_s)
        lights_off()
'''


def test_ranges_and_choices_come_from_the_docstring():
    skill, code = parse_motif(GOOD, "mobile", "flash")
    params = {p.name: p for p in skill.params}
    assert params["color"].choices and "red" in params["color"].choices
    assert (params["times"].min, params["times"].max) == (1, 10)
    assert params["on_s"].unit == "s" and skill.doc == "Flash: a quick signal." and code.name == "flash"


@pytest.mark.parametrize("source, message", [
    (GOOD.replace("    times: 1..10\n", ""), "no range line"),
    (GOOD.replace("times: int = 2", "times: int = 20"), "outside"),
    (GOOD.replace("on_s: 0.1..2.0 s", "on_s: fast"), "cannot read the range"),
])
def test_bad_motifs_are_refused(source, message):
    with pytest.raises(MotifError, match=message):
        parse_motif(source, "mobile", "flash")


@pytest.mark.parametrize("robot", ["mobile", "quadruped"])
def test_every_robot_has_at_least_thirty_motifs(robot):
    assert len(motif_skills(robot)) >= 30
