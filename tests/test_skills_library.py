"""The learned-skill library: save/list/show/rm/rename, versions, export/import, composition, durability."""

import multiprocessing
import os
import signal
import sqlite3
import subprocess
import sys

import pytest

from genem.execution import run_program
from genem.skills import SkillError, SkillLibrary

NOD = 'def nod(depth: float = 0.3, times: int = 2):\n    """Nod."""\n    for i in range(times):\n' \
      '        tilt_head(angle=depth)\n        tilt_head(angle=0.0)\n'
BLINK = 'def blink(color: str = "green"):\n    """Blink the light."""\n    set_light(color=color, pattern="blink",' \
        ' duration=1.0)\n'
GREET = 'def greet(depth: float = 0.2):\n    """Blink, then nod."""\n    blink_lights(color="blue")\n' \
        '    nod_head(depth=depth, times=1)\n'
WAVE = 'def hello():\n    """Wave."""\n    wave_front_leg(leg="right", times=2)\n'


@pytest.fixture
def lib(tmp_path):
    return SkillLibrary(tmp_path / "home")


def test_save_list_show_versions(lib):
    s = lib.save("nod_head", NOD, "mobile", instruction="Nod your head.")
    assert (s.name, s.version, s.params) == ("nod_head", 1, {"depth": 0.3, "times": 2})
    assert "def nod_head(" in s.source and "mobile" in s.robots and "quadruped" not in s.robots  # any robot with tilt_head
    again = lib.save("nod_head", NOD.replace("0.3", "0.4"), "mobile")
    assert again.version == 2 and lib.versions("nod_head") == [1, 2]
    assert lib.get("nod_head").params["depth"] == 0.4 and lib.get("nod_head", 1).params["depth"] == 0.3
    assert [x.name for x in lib.list()] == ["nod_head"]


def test_shared_skills_offered_to_both_robots(lib):
    shared = 'def look_around(angle: float = 0.8):\n    """Turn left and right."""\n    rotate(angle=angle)\n' \
             '    rotate(angle=-angle)\n'
    assert lib.save("look_around", shared, "mobile").robots == ["mobile", "quadruped"]
    assert lib.save("hello", WAVE, "quadruped").robots == ["quadruped"]
    assert [x.name for x in lib.list("mobile")] == ["look_around"]


@pytest.mark.parametrize("name,why", [("9lives", "not a valid identifier"), ("class", "not a valid identifier"),
                                      ("tilt_head", "clashes with a built-in skill"), ("sit", "built-in skill"),
                                      ("range", "reserved")])
def test_bad_names(lib, name, why):
    with pytest.raises(SkillError, match=why):
        lib.save(name, NOD, "mobile")
    assert lib.list() == []


def test_invalid_program_is_refused(lib):
    with pytest.raises(SkillError, match="does not pass validation"):
        lib.save("bad", "import os\n", "mobile")


def test_rm_and_rename(lib):
    lib.save("nod_head", NOD, "mobile")
    lib.rename("nod_head", "bob")
    assert "def bob(" in lib.get("bob").source and lib.versions("nod_head") == []
    with pytest.raises(SkillError, match="no skill named 'nod_head'"):
        lib.remove("nod_head")
    assert lib.remove("bob") == 1 and lib.list() == []


def test_composition_runs_learned_skills_and_traces_them(lib):
    lib.save("nod_head", NOD, "mobile")
    lib.save("blink_lights", BLINK, "mobile")
    greet = lib.save("greet", GREET, "mobile")
    assert greet.calls == ["blink_lights", "nod_head"]
    r = run_program(GREET, "mobile", "empty", learned=lib.executable("mobile"))
    assert r.ok, r.error
    learned_calls = [c["skill"] for c in r.trace if c.get("learned")]
    assert learned_calls == ["blink_lights", "nod_head"]
    assert r.trajectory.channel("light_b").max() > 0.5 and r.trajectory.channel("head_tilt").max() == pytest.approx(0.2)
    with pytest.raises(Exception, match="nod_head\\(\\) has no argument 'speed'"):
        run_program(GREET.replace("times=1", "speed=1"), "mobile", "empty", learned=lib.executable("mobile"))


def test_cycles_are_rejected(lib):
    lib.save("a_skill", 'def a_skill():\n    """A."""\n    tilt_head(angle=0.1)\n', "mobile")
    lib.save("b_skill", 'def b_skill():\n    """B."""\n    a_skill()\n', "mobile")
    with pytest.raises(SkillError, match="would call itself through a_skill -> b_skill -> a_skill"):
        lib.save("a_skill", 'def a_skill():\n    """A again."""\n    b_skill()\n', "mobile")
    with pytest.raises(SkillError, match="called by b_skill"):
        lib.remove("a_skill")


@pytest.mark.parametrize("suffix", ["", ".zip"])
def test_export_import_round_trip(lib, tmp_path, suffix):
    lib.save("nod_head", NOD, "mobile", instruction="Nod.")
    lib.save("blink_lights", BLINK, "mobile")
    lib.save("greet", GREET, "mobile")
    target = lib.export(tmp_path / f"export{suffix}")
    other = SkillLibrary(tmp_path / "other")
    imported = other.import_(target)
    assert sorted(s.name for s in imported) == ["blink_lights", "greet", "nod_head"]
    assert other.get("greet").source == lib.get("greet").source
    assert other.get("nod_head").instruction == "Nod."


def test_import_of_invalid_skill_saves_nothing(lib, tmp_path):
    lib.save("nod_head", NOD, "mobile")
    target = lib.export(tmp_path / "export")
    (target / "nod_head.py").write_text("import os\n")
    other = SkillLibrary(tmp_path / "other")
    with pytest.raises(SkillError, match="does not pass validation"):
        other.import_(target)
    assert other.list() == []


def _save_many(home: str, prefix: str) -> None:
    lib = SkillLibrary(home)
    for i in range(50):
        lib.save(f"{prefix}_{i}", NOD, "mobile")


def test_two_processes_saving_at_once_keep_everything(tmp_path):
    home = str(tmp_path / "home")
    SkillLibrary(home)
    ctx = multiprocessing.get_context("spawn")
    procs = [ctx.Process(target=_save_many, args=(home, p)) for p in ("left", "right")]
    for p in procs:
        p.start()
    for p in procs:
        p.join(120)
        assert p.exitcode == 0
    names = {s.name for s in SkillLibrary(home).list()}
    assert len(names) == 100
    assert all(SkillLibrary(home).get(n).params == {"depth": 0.3, "times": 2} for n in list(names)[:5])


def test_a_save_killed_midway_loses_nothing(tmp_path):
    home = tmp_path / "home"
    lib = SkillLibrary(home)
    lib.save("nod_head", NOD, "mobile")
    script = (
        "import os, signal, sqlite3\n"
        f"db = sqlite3.connect({str(home / 'library.db')!r}, isolation_level=None)\n"
        "db.execute('BEGIN IMMEDIATE')\n"
        "db.execute(\"INSERT INTO skills VALUES ('half', 1, '[]', 'x', '', '{}', '[]', '', '[]', '')\")\n"
        "os.kill(os.getpid(), signal.SIGKILL)\n")
    r = subprocess.run([sys.executable, "-c", script])
    assert r.returncode == -signal.SIGKILL
    after = SkillLibrary(home)
    assert [s.name for s in after.list()] == ["nod_head"]
    assert after.save("blink_lights", BLINK, "mobile").version == 1


def test_cli_skills(tmp_path):
    from tests.test_feedback_rounds import adapted_nod

    _, b, _ = adapted_nod()
    folder = tmp_path / "nod"
    b.save(folder)
    home = str(tmp_path / "lib")

    def cli(*args):
        return subprocess.run([sys.executable, "-m", "genem.cli", "skills", *args, "--library", home],
                              capture_output=True, text=True, timeout=120)

    assert cli("save", str(folder), "--name", "nod_head").returncode == 0
    listed = cli("list")
    assert listed.returncode == 0 and "nod_head" in listed.stdout
    shown = cli("show", "nod_head")
    assert "def nod_head(" in shown.stdout and "instruction: Nod your head." in shown.stdout
    bad = cli("save", str(folder), "--name", "say")
    assert bad.returncode == 2 and "clashes with a built-in skill" in bad.stderr
    assert cli("rename", "nod_head", "bob").returncode == 0
    assert cli("export", str(tmp_path / "x.zip")).returncode == 0
    assert cli("rm", "bob").returncode == 0
    assert cli("rm", "bob").returncode == 2
    assert cli("import", str(tmp_path / "x.zip")).returncode == 0
    assert "bob" in cli("list").stdout


def test_pipeline_offers_and_calls_learned_skills(lib):
    from genem.pipeline.session import Session
    from tests.test_pipeline_session import HUMAN, Scripted

    lib.save("nod_head", NOD, "mobile", instruction="Nod your head.")
    proc = "Reasoning: reuse the nod.\nProcedure:\n1. Blink (`set_light`).\n2. Nod (`nod_head`).\n"
    code = ('def greet(depth: float = 0.25):\n    """Blink, then the learned nod."""\n'
            '    set_light(color="green", pattern="blink", duration=1.0)\n    nod_head(depth=depth, times=1)\n')
    llm = Scripted({"instruction": [HUMAN], "procedure": [proc], "codegen": [code]})
    b = Session("mobile", llm, strategy="write", library=lib).generate("Greet with a nod.", scenario="empty")
    assert b.ok, b.error
    assert b.record.last.r["skills"] == ["set_light", "nod_head"]
    assert [c["skill"] for c in b.result.trace if c.get("learned")] == ["nod_head"]
    procedure_prompt = [r for r in llm.requests if r.agent == "procedure"][0].messages[0].content
    assert "Learned skills" in procedure_prompt and "nod_head: Nod." in procedure_prompt
    code_prompt = [r for r in llm.requests if r.agent == "codegen"][0].messages[0].content
    assert "def nod_head(depth: float = 0.3, times: int = 2)" in code_prompt
    assert "nod_head" in [r for r in llm.requests if r.agent == "codegen"][0].grammar


def test_only_the_most_relevant_learned_skills_are_offered(lib):
    from genem.pipeline.session import LearnedIndex

    for i, doc in enumerate(["Spin around happily.", "Blink the light red.", "Nod yes slowly.", "Back away.",
                             "Look left and right.", "Beep twice.", "Sit still."]):
        lib.save(f"skill_{i}", f'def s(t: float = 1.0):\n    """{doc}"""\n    wait(seconds=t)\n', "mobile")
    offered = LearnedIndex(lib.list("mobile")).rank("please nod slowly to say yes", 3)
    assert len(offered) == 3 and "skill_2" in [s.name for s in offered]


def test_adapt_strategy_assembles_a_program_that_calls_the_learned_skills(lib):
    """Copy-and-adapt cannot call a learned skill; the procedure names one, so a program is also assembled
    from the steps, and the critic keeps it because its run follows the procedure."""
    from genem.pipeline.session import Session
    from tests.test_pipeline_session import HUMAN, Scripted

    lib.save("nod_head", NOD, "mobile", instruction="Nod your head.")
    lib.save("blink_lights", BLINK, "mobile", instruction="Blink the light.")
    proc = ("Reasoning: reuse the nod.\nProcedure:\n1. Find the person and look at them (`wait_for_person`, "
            "`look_at_person`).\n2. Blink and nod (`blink_lights`, `nod_head`).\n")
    llm = Scripted({"instruction": [HUMAN], "procedure": [proc], "codegen": ["{}", '{"look_at_person_speed": 2.0}'],
                    "feedback": ["Reasoning: r\nChange: faster\nRedo: code\n"]})
    session = Session("mobile", llm, strategy="adapt", library=lib)
    b = session.generate("Greet the person with a nod.", scenario="stop_by")
    assert b.ok, b.error
    rnd = b.record.last
    assert len(rnd.candidates) == 2 and rnd.candidates[1].assembled and rnd.chosen == 1
    assert rnd.candidates[1].critique.score > rnd.candidates[0].critique.score
    assert [c["skill"] for c in b.result.trace if c.get("learned")] == ["blink_lights", "nod_head"]
    assert "look_at_person(p, speed=look_at_person_speed)" in b.code and '"""Greet the person with a nod."""' in b.code
    # feedback on an assembled program adapts its own parameters
    b2 = b.feedback("Look at them faster")
    assert b2.ok, b2.error
    # faster, as asked: the model answered the value in use (2.0), so the stated pace scales it (x1.5, within the
    # head's 3 rad/s)
    assert "look_at_person_speed: float = 3.0" in b2.code


def test_assembled_start_values_come_from_the_example_bank():
    from genem.pipeline.assemble import steps, typical_value
    from genem.robots import MOBILE

    tilt = MOBILE.skill("tilt_head")
    assert 0.0 < typical_value(MOBILE, tilt, tilt.param("angle")) < 0.5, "a nod-sized tilt, not the range's middle"
    light = MOBILE.skill("set_light")
    assert typical_value(MOBILE, light, light.param("color")) in light.param("color").choices
    assert steps("1. Look at them (`look_at_person`).\n2. Nod twice (`tilt_head`, `tilt_head`).") == [
        ("Look at them", ["look_at_person"]), ("Nod twice", ["tilt_head", "tilt_head"])]
    back = typical_value(MOBILE, tilt, tilt.param("angle"), back=True)
    assert back == 0.0, "the second of a pair of tilts comes back to level"
