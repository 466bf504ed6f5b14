"""The learned-skill library: behaviours saved as skills that later behaviours can call.

Storage is one SQLite database in WAL mode (``library.db`` in ``GENEM_HOME``, ``--library`` or the user data
folder): every save is one transaction, so two processes can save at once and a save killed midway leaves
everything saved before it intact. Saving a name again adds a version; the newest version is the skill.
"""

from __future__ import annotations

import ast
import json
import keyword
import os
import sqlite3
import zipfile
from contextlib import closing, contextmanager
from datetime import datetime, timezone
from pathlib import Path
from typing import Iterator

from pydantic import BaseModel

from genem.execution import ProgramRejected, validate
from genem.execution.runner import LearnedCode
from genem.execution.validator import FORBIDDEN_CALLS, PURE_HELPERS
from genem.robots import ROBOTS, load_robot
from genem.robots.description import Param, Skill

DB_NAME = "library.db"
_SCHEMA = """
CREATE TABLE IF NOT EXISTS skills (
    name TEXT NOT NULL, version INTEGER NOT NULL, robots TEXT NOT NULL, source TEXT NOT NULL, doc TEXT NOT NULL,
    params TEXT NOT NULL, calls TEXT NOT NULL, instruction TEXT NOT NULL, feedback TEXT NOT NULL, created TEXT NOT NULL,
    PRIMARY KEY (name, version))
"""


class SkillError(ValueError):
    """A skill operation that cannot be done as asked; the message says why."""


class LearnedSkill(BaseModel):
    name: str
    version: int
    robots: list[str]
    source: str
    doc: str
    params: dict  # name -> default
    calls: list[str]  # learned skills it calls
    instruction: str = ""
    feedback: list[str] = []
    created: str = ""

    def as_skill(self) -> Skill:
        """The typed signature the validator, the grammar and the prompts use for this skill."""
        params = []
        for pname, default in self.params.items():
            kind = ("bool" if isinstance(default, bool) else "int" if isinstance(default, int)
                    else "float" if isinstance(default, float) else "str")
            params.append(Param(name=pname, type=kind, default=default, doc=f"default {default!r}",
                                max_length=200 if kind == "str" else None))
        return Skill(name=self.name, doc=f"(learned) {self.doc}", params=params, group="learned")


def default_home() -> Path:
    if os.environ.get("GENEM_HOME"):
        return Path(os.environ["GENEM_HOME"]).expanduser()
    import platformdirs

    return Path(platformdirs.user_data_dir("genem", appauthor=False))


def check_name(name: str) -> None:
    if not isinstance(name, str) or len(name) > 64:
        raise SkillError(f"skill name {str(name)[:40]!r}... is longer than 64 characters")
    if not name.isidentifier() or keyword.iskeyword(name) or name.startswith("_"):
        raise SkillError(f"skill name {name!r} is not a valid identifier (letters, digits and _, not a keyword)")
    for robot in ROBOTS:
        if load_robot(robot).skill(name) is not None:
            raise SkillError(f"skill name {name!r} clashes with a built-in skill of the {robot} robot")
    if name in PURE_HELPERS or name in FORBIDDEN_CALLS or name == "math":
        raise SkillError(f"skill name {name!r} is reserved")


def rename_entry(source: str, old: str, new: str) -> str:
    """``source`` with the behaviour function ``old`` (its definition and its own recursive calls) renamed."""
    if old == new:
        return source
    tree = ast.parse(source)
    spots = [(n.lineno, n.col_offset + 4) for n in tree.body if isinstance(n, ast.FunctionDef) and n.name == old]
    spots += [(n.lineno, n.col_offset) for n in ast.walk(tree) if isinstance(n, ast.Name) and n.id == old]
    lines = source.splitlines(keepends=True)
    for lineno, col in sorted(spots, reverse=True):
        line = lines[lineno - 1]
        lines[lineno - 1] = line[:col] + new + line[col + len(old):]
    return "".join(lines)


class SkillLibrary:
    def __init__(self, home: str | Path | None = None):
        self.home = Path(home) if home is not None else default_home()
        self.home.mkdir(parents=True, exist_ok=True)
        self.path = self.home / DB_NAME
        try:
            with self._connect() as db:
                db.execute(_SCHEMA)
        except sqlite3.DatabaseError as e:  # a corrupt or foreign file: say so, touch nothing
            raise SkillError(f"the skill library {self.path} is not a readable GenEM library ({e}); move it away "
                             "to start a new one") from None

    @contextmanager
    def _connect(self) -> Iterator[sqlite3.Connection]:
        with closing(sqlite3.connect(self.path, timeout=60, isolation_level=None)) as db:
            db.execute("PRAGMA journal_mode=WAL")
            db.execute("PRAGMA synchronous=FULL")
            yield db

    @contextmanager
    def _write(self) -> Iterator[sqlite3.Connection]:
        with self._connect() as db:
            db.execute("BEGIN IMMEDIATE")
            try:
                yield db
                db.execute("COMMIT")
            except BaseException:
                db.execute("ROLLBACK")
                raise

    # --- reading ------------------------------------------------------------------------------------------

    @staticmethod
    def _row(row) -> LearnedSkill:
        name, version, robots, source, doc, params, calls, instruction, feedback, created = row
        return LearnedSkill(name=name, version=version, robots=json.loads(robots), source=source, doc=doc,
                            params=json.loads(params), calls=json.loads(calls), instruction=instruction,
                            feedback=json.loads(feedback), created=created)

    def list(self, robot: str | None = None) -> list[LearnedSkill]:
        """The newest version of every skill (for ``robot`` only, if given), by name."""
        with self._connect() as db:
            rows = db.execute("SELECT s.* FROM skills s JOIN (SELECT name, MAX(version) v FROM skills GROUP BY name)"
                              " m ON s.name = m.name AND s.version = m.v ORDER BY s.name").fetchall()
        skills = [self._row(r) for r in rows]
        return [s for s in skills if robot is None or robot in s.robots]

    def get(self, name: str, version: int | None = None) -> LearnedSkill:
        with self._connect() as db:
            if version is None:
                row = db.execute("SELECT * FROM skills WHERE name = ? ORDER BY version DESC LIMIT 1", (name,)).fetchone()
            else:
                row = db.execute("SELECT * FROM skills WHERE name = ? AND version = ?", (name, version)).fetchone()
        if row is None:
            raise SkillError(f"no skill named {name!r}" + (f" with version {version}" if version else ""))
        return self._row(row)

    def versions(self, name: str) -> list[int]:
        with self._connect() as db:
            return [v for (v,) in db.execute("SELECT version FROM skills WHERE name = ? ORDER BY version", (name,))]

    def signatures(self, robot: str, exclude: str | None = None) -> dict[str, Skill]:
        """What a skill's program may call beyond the robot's own skills: the built-in motifs and the other
        learned skills (a learned skill of a motif's name wins)."""
        from genem.robots.motifs import motif_skills

        motifs = {m.name: m for m in motif_skills(robot) if m.name != exclude}
        return {**motifs, **{s.name: s.as_skill() for s in self.list(robot) if s.name != exclude}}

    def executable(self, robot: str) -> list[LearnedCode]:
        """The robot's learned skills for the executor, each after the skills it calls."""
        skills = {s.name: s for s in self.list(robot)}
        order: list[str] = []

        def visit(name: str) -> None:
            if name in order or name not in skills:
                return
            for dep in skills[name].calls:
                visit(dep)
            order.append(name)

        for name in skills:
            visit(name)
        return [LearnedCode(name=n, source=skills[n].source, signature=skills[n].as_skill()) for n in order]

    # --- writing ------------------------------------------------------------------------------------------

    def save(self, name: str, source: str, robot: str, *, entry: str | None = None, instruction: str = "",
             feedback: list[str] | None = None) -> LearnedSkill:
        """Save ``source`` (a behaviour program for ``robot``) as skill ``name``; a new version if it exists."""
        check_name(name)
        program = self._check(source, robot, entry, exclude=name)
        source = rename_entry(source, program.entry, name)
        program = self._check(source, robot, name, exclude=name)
        calls = sorted({n.func.id for n in ast.walk(program.tree) if isinstance(n, ast.Call)
                        and isinstance(n.func, ast.Name) and n.func.id in self._callable(source, robot, name)})
        self._check_cycle(name, calls)
        robots = [r for r in ROBOTS if r == robot or self._fits(source, r, name)]
        skill = LearnedSkill(name=name, version=0, robots=robots, source=source, doc=program.docstring,
                             params=program.params, calls=calls, instruction=instruction, feedback=feedback or [],
                             created=datetime.now(timezone.utc).isoformat(timespec="seconds"))
        with self._write() as db:
            (latest,) = db.execute("SELECT COALESCE(MAX(version), 0) FROM skills WHERE name = ?", (name,)).fetchone()
            skill.version = latest + 1
            db.execute("INSERT INTO skills VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                       (skill.name, skill.version, json.dumps(skill.robots), skill.source, skill.doc,
                        json.dumps(skill.params), json.dumps(skill.calls), skill.instruction,
                        json.dumps(skill.feedback), skill.created))
        return skill

    def _callable(self, source: str, robot: str, exclude: str) -> dict[str, Skill]:
        """signatures() less the functions ``source`` defines itself (its own function of that name wins)."""
        from genem.execution.runner import defined_functions

        own = defined_functions(source)
        return {k: v for k, v in self.signatures(robot, exclude=exclude).items() if k not in own}

    def _check(self, source: str, robot: str, entry: str | None, exclude: str):
        try:
            return validate(source, load_robot(robot), name=entry, learned=self._callable(source, robot, exclude))
        except ProgramRejected as e:
            raise SkillError(f"the skill's program does not pass validation: {e}") from None

    def _fits(self, source: str, robot: str, name: str) -> bool:
        try:
            validate(source, load_robot(robot), name=name, learned=self._callable(source, robot, name))
            return True
        except ProgramRejected:
            return False

    def _check_cycle(self, name: str, calls: list[str]) -> None:
        graph = {s.name: s.calls for s in self.list()}
        graph[name] = calls
        stack, seen = [(c, [name, c]) for c in calls], set()
        while stack:
            node, path = stack.pop()
            if node == name:
                raise SkillError(f"skill {name!r} would call itself through {' -> '.join(path)}")
            if node in seen:
                continue
            seen.add(node)
            stack.extend((c, [*path, c]) for c in graph.get(node, []))

    def remove(self, name: str) -> int:
        users = [s.name for s in self.list() if name in s.calls]
        if users:
            raise SkillError(f"skill {name!r} is called by {', '.join(users)}; remove those first")
        with self._write() as db:
            n = db.execute("DELETE FROM skills WHERE name = ?", (name,)).rowcount
        if not n:
            raise SkillError(f"no skill named {name!r}")
        return n

    def rename(self, old: str, new: str) -> None:
        check_name(new)
        self.get(old)  # raises if there is no such skill
        if self.versions(new):
            raise SkillError(f"a skill named {new!r} already exists")
        users = [s.name for s in self.list() if old in s.calls]
        if users:
            raise SkillError(f"skill {old!r} is called by {', '.join(users)}; cannot rename it")
        with self._write() as db:
            for version in self.versions(old):
                source = db.execute("SELECT source FROM skills WHERE name = ? AND version = ?",
                                    (old, version)).fetchone()[0]
                db.execute("UPDATE skills SET name = ?, source = ? WHERE name = ? AND version = ?",
                           (new, rename_entry(source, old, new), old, version))

    # --- exchange -----------------------------------------------------------------------------------------

    def export(self, target: str | Path, names: list[str] | None = None) -> Path:
        """Write the skills (newest versions) as ``<name>.py`` plus ``skills.json``: a folder, or a .zip."""
        skills = [s for s in self.list() if names is None or s.name in names]
        meta = [s.model_dump(exclude={"source"}) for s in skills]
        target = Path(target)
        if target.suffix == ".zip":
            with zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as z:
                for s in skills:
                    z.writestr(f"{s.name}.py", s.source)
                z.writestr("skills.json", json.dumps(meta, indent=1))
        else:
            target.mkdir(parents=True, exist_ok=True)
            for s in skills:
                (target / f"{s.name}.py").write_text(s.source, encoding="utf-8")
            (target / "skills.json").write_text(json.dumps(meta, indent=1), encoding="utf-8")
        return target

    def import_(self, source: str | Path) -> list[LearnedSkill]:
        """Import exported skills (dependencies first). Every skill is validated before anything is saved."""
        source = Path(source)
        files: dict[str, str] = {}

        def text(data: bytes, what: str) -> str:
            try:
                return data.decode("utf-8")
            except UnicodeDecodeError as e:
                raise SkillError(f"{source}: {what} is not UTF-8 text (byte {e.start})") from None

        try:
            if source.suffix == ".zip":
                with zipfile.ZipFile(source) as z:
                    sizes = {i.filename: i.file_size for i in z.infolist()}

                    def read(name: str) -> bytes:
                        if name not in sizes:
                            raise KeyError(name)
                        if sizes[name] > MAX_EXPORT_FILE:  # the declared size, checked before anything is inflated
                            raise SkillError(f"{source}: {name} is {sizes[name]} bytes (at most {MAX_EXPORT_FILE})")
                        data = z.open(name).read(MAX_EXPORT_FILE + 1)
                        if len(data) > MAX_EXPORT_FILE:
                            raise SkillError(f"{source}: {name} is larger than {MAX_EXPORT_FILE} bytes")
                        return data

                    meta = _check_meta(json.loads(text(read("skills.json"), "skills.json")), source)
                    for m in meta:
                        files[m["name"]] = text(read(f"{m['name']}.py"), f"{m['name']}.py")
            else:
                def read_file(path: Path) -> bytes:
                    if path.is_symlink() or not path.is_file():
                        raise SkillError(f"{source}: {path.name} is not a plain file (links are not followed)")
                    if path.stat().st_size > MAX_EXPORT_FILE:
                        raise SkillError(f"{source}: {path.name} is larger than {MAX_EXPORT_FILE} bytes")
                    with open(path, "rb") as f:
                        return f.read(MAX_EXPORT_FILE + 1)

                meta = _check_meta(json.loads(text(read_file(source / "skills.json"), "skills.json")), source)
                for m in meta:
                    files[m["name"]] = text(read_file(source / f"{m['name']}.py"), f"{m['name']}.py")
        except (OSError, KeyError, ValueError, zipfile.BadZipFile) as e:
            raise SkillError(f"{source} is not a GenEM skill export: {e}") from None
        by_name = {m["name"]: m for m in meta}
        order: list[str] = []

        def visit(n: str, trail: tuple = ()) -> None:
            if n in order or n not in by_name:
                return
            if n in trail:
                raise SkillError(f"the export has a cycle: {' -> '.join([*trail, n])}")
            if len(trail) >= MAX_CALL_DEPTH:
                raise SkillError(f"{source}: skills call each other more than {MAX_CALL_DEPTH} deep")
            for dep in by_name[n].get("calls", []):
                visit(dep, (*trail, n))
            order.append(n)

        for n in by_name:
            visit(n)
        for n in order:  # check everything first: nothing is saved from a bad export
            check_name(n)
            robot = by_name[n]["robots"][0]
            known = {**self._callable(files[n], robot, n),
                     **{d: _signature(by_name[d], files[d]) for d in order[:order.index(n)]}}
            try:
                validate(files[n], load_robot(robot), name=n, learned=known)
            except ProgramRejected as e:
                raise SkillError(f"skill {n!r} in {source} does not pass validation: {e}") from None
        return [self.save(n, files[n], by_name[n]["robots"][0], entry=n, instruction=by_name[n].get("instruction", ""),
                          feedback=by_name[n].get("feedback", [])) for n in order]


def _signature(meta: dict, source: str) -> Skill:
    return LearnedSkill(name=meta["name"], version=meta.get("version", 1), robots=meta["robots"], source=source,
                        doc=meta.get("doc", ""), params=meta.get("params", {}), calls=meta.get("calls", [])).as_skill()


MAX_EXPORT_FILE = 1 << 20  # bytes, per file of an export
MAX_EXPORT_SKILLS = 500
MAX_CALL_DEPTH = 50


def _check_meta(meta, source) -> list[dict]:
    """skills.json of an export: a list of {name, robots, calls?, instruction?, feedback?}; a clear error else."""
    if not isinstance(meta, list) or len(meta) > MAX_EXPORT_SKILLS:
        raise SkillError(f"{source}: skills.json must be a list of at most {MAX_EXPORT_SKILLS} skills")
    for i, m in enumerate(meta):
        where = f"{source}: skills.json entry {i + 1}"
        if not isinstance(m, dict) or not isinstance(m.get("name"), str):
            raise SkillError(f"{where} must be an object with a name")
        check_name(m["name"])
        robots = m.get("robots")
        if not isinstance(robots, list) or not robots or any(r not in ROBOTS for r in robots):
            raise SkillError(f"{where} ({m['name']}): robots must list some of {', '.join(ROBOTS)}")
        calls = m.get("calls", [])
        if not isinstance(calls, list) or any(not isinstance(c, str) for c in calls):
            raise SkillError(f"{where} ({m['name']}): calls must be a list of skill names")
        for key in ("instruction",):
            if not isinstance(m.get(key, ""), str):
                raise SkillError(f"{where} ({m['name']}): {key} must be text")
        if not isinstance(m.get("feedback", []), list):
            raise SkillError(f"{where} ({m['name']}): feedback must be a list")
    return meta


def callable_code(robot: str, library: "SkillLibrary | None") -> list[LearnedCode]:
    """Everything a behaviour program for ``robot`` may call beyond the robot's own skills: the built-in motifs,
    then the library's learned skills (a learned skill of a motif's name overrides the motif). Every place that
    runs a behaviour (generate, load, tune, feedback, edit, run) runs it with this, so a behaviour works
    wherever it was made."""
    from genem.robots.motifs import motif_code

    learned = library.executable(robot) if library is not None else []
    own = {c.name for c in learned}
    return [c for c in motif_code(robot) if c.name not in own] + learned
