"""Remembered preferences: feedback a person gives again and again becomes a short note in later prompts.

Every feedback round is logged per user. When a new piece of feedback is close to earlier feedback from the
same user (same words, by Jaccard overlap of their content words) and the theme has now come up
``REPEATS`` times, it becomes a preference note (the shortest wording). Notes live in the same SQLite
database as the skill library, so they share its durability.
"""

from __future__ import annotations

import getpass
import json
from datetime import datetime, timezone

from pydantic import BaseModel

from genem.pipeline.retrieval import tokenize
from genem.skills.library import SkillError, SkillLibrary

REPEATS = 2
SIMILAR = 0.5
_SCHEMA = [
    "CREATE TABLE IF NOT EXISTS feedback_log (id INTEGER PRIMARY KEY, user TEXT NOT NULL, text TEXT NOT NULL, "
    "robot TEXT NOT NULL, created TEXT NOT NULL)",
    "CREATE TABLE IF NOT EXISTS preferences (id INTEGER PRIMARY KEY, user TEXT NOT NULL, note TEXT NOT NULL, "
    "count INTEGER NOT NULL, sources TEXT NOT NULL, created TEXT NOT NULL, UNIQUE (user, note))",
]


class Preference(BaseModel):
    id: int
    user: str
    note: str
    count: int
    sources: list[str]
    created: str


def default_user() -> str:
    try:
        return getpass.getuser()
    except (KeyError, OSError):
        return "default"


def _similar(a: str, b: str) -> bool:
    x, y = set(tokenize(a)), set(tokenize(b))
    return bool(x and y) and len(x & y) / len(x | y) >= SIMILAR


class Preferences:
    def __init__(self, library: SkillLibrary, user: str | None = None):
        self.library = library
        self.user = user or default_user()
        with library._write() as db:
            for statement in _SCHEMA:
                db.execute(statement)

    def record(self, text: str, robot: str) -> Preference | None:
        """Log one piece of feedback; return the preference it created or strengthened, if any."""
        now = datetime.now(timezone.utc).isoformat(timespec="seconds")
        with self.library._write() as db:
            earlier = [t for (t,) in db.execute("SELECT text FROM feedback_log WHERE user = ?", (self.user,))]
            db.execute("INSERT INTO feedback_log (user, text, robot, created) VALUES (?, ?, ?, ?)",
                       (self.user, text, robot, now))
            alike = [t for t in earlier if _similar(t, text)] + [text]
            for pid, note, count, sources in db.execute(
                    "SELECT id, note, count, sources FROM preferences WHERE user = ?", (self.user,)).fetchall():
                if _similar(note, text):
                    db.execute("UPDATE preferences SET count = ?, sources = ? WHERE id = ?",
                               (count + 1, json.dumps([*json.loads(sources), text]), pid))
                    return self._get(db, pid)
            if len(alike) < REPEATS:
                return None
            note = min(alike, key=len).strip().rstrip(".")
            cur = db.execute("INSERT INTO preferences (user, note, count, sources, created) VALUES (?, ?, ?, ?, ?)",
                             (self.user, note, len(alike), json.dumps(alike), now))
            return self._get(db, cur.lastrowid)

    def _get(self, db, pid: int) -> Preference:
        row = db.execute("SELECT id, user, note, count, sources, created FROM preferences WHERE id = ?",
                         (pid,)).fetchone()
        return Preference(id=row[0], user=row[1], note=row[2], count=row[3], sources=json.loads(row[4]),
                          created=row[5])

    def list(self) -> list[Preference]:
        with self.library._connect() as db:
            ids = [i for (i,) in db.execute("SELECT id FROM preferences WHERE user = ? ORDER BY id", (self.user,))]
            return [self._get(db, i) for i in ids]

    def remove(self, pid: int) -> None:
        with self.library._write() as db:
            if not db.execute("DELETE FROM preferences WHERE id = ? AND user = ?", (pid, self.user)).rowcount:
                raise SkillError(f"no preference {pid} for user {self.user!r}")

    def clear(self) -> int:
        with self.library._write() as db:
            db.execute("DELETE FROM feedback_log WHERE user = ?", (self.user,))
            return db.execute("DELETE FROM preferences WHERE user = ?", (self.user,)).rowcount

    def prompt_text(self) -> str:
        """What later prompts are told ('' when there is nothing to tell)."""
        notes = self.list()
        if not notes:
            return ""
        return "The person you work with has asked for these before; follow them:\n" + "".join(
            f"- {p.note}\n" for p in notes)
