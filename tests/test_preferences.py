"""Preferences remembered from repeated feedback, and told to later prompts."""

import subprocess
import sys

from genem.pipeline.session import Session
from genem.skills import SkillLibrary
from genem.skills.preferences import Preferences
from tests.test_feedback_rounds import NOD_PARAMS, PLAN_CODE
from tests.test_pipeline_session import HUMAN, PROC, Scripted


def test_repeated_feedback_becomes_a_note(tmp_path):
    prefs = Preferences(SkillLibrary(tmp_path), user="ana")
    assert prefs.record("Use green to acknowledge me.", "mobile") is None
    assert prefs.record("Move more slowly please", "mobile") is None
    note = prefs.record("Please use green to acknowledge", "mobile")
    assert note is not None and note.count == 2 and note.note == "Use green to acknowledge me"
    again = prefs.record("use green to acknowledge", "quadruped")
    assert again.id == note.id and again.count == 3
    assert [p.note for p in prefs.list()] == ["Use green to acknowledge me"]
    assert Preferences(SkillLibrary(tmp_path), user="bo").list() == [], "notes are per user"
    assert "- Use green to acknowledge me" in prefs.prompt_text()


def test_notes_reach_later_prompts_and_feedback_rounds_feed_them(tmp_path):
    lib = SkillLibrary(tmp_path)
    prefs = Preferences(lib, user="ana")
    for _ in range(2):
        prefs.record("Nod three times", "mobile")
    llm = Scripted({"instruction": [HUMAN], "procedure": [PROC], "codegen": [NOD_PARAMS, NOD_PARAMS],
                    "feedback": [PLAN_CODE]})
    session = Session("mobile", llm, strategy="adapt", library=lib, preferences=prefs)
    b = session.generate("Nod your head.", scenario="empty")
    for r in llm.requests:
        assert "- Nod three times" in r.messages[0].content, r.agent
    b = b.feedback("Nod three times")
    assert b.record.last.preference == "Nod three times"
    assert prefs.list()[0].count == 3


def test_prefs_cli(tmp_path):
    lib = SkillLibrary(tmp_path)
    prefs = Preferences(lib, user="ana")
    prefs.record("Move more slowly", "mobile")
    prefs.record("move more slowly!", "mobile")

    def cli(*args):
        return subprocess.run([sys.executable, "-m", "genem.cli", "prefs", *args, "--library", str(tmp_path),
                               "--user", "ana"], capture_output=True, text=True, timeout=60)

    listed = cli("list")
    assert listed.returncode == 0 and "Move more slowly" in listed.stdout
    pid = prefs.list()[0].id
    assert cli("rm", str(pid)).returncode == 0 and prefs.list() == []
    assert cli("rm", str(pid)).returncode == 2
    prefs.record("x y z", "mobile")
    assert cli("clear").returncode == 0
