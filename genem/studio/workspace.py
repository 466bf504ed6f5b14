"""The studio's behaviour folders: one ordinary folder per behaviour under the workspace (the same folders
`genem generate --out` writes, so the CLI opens them: `genem tune WORKSPACE/ID --set ...`), named by an id the
studio reserves when a job is asked for, so two browser tabs never write into one folder.

Every change to a folder holds the studio's lock for that id and the CLI's lock beside the folder
(genem.execution.artifacts.folder_lock), so a `genem feedback` on the same folder at the same moment runs
after it, not over it. Loaded behaviours are kept in memory and read again when the folder's files change.
"""

from __future__ import annotations

import re
import secrets
import threading
import time
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator

from genem.execution.artifacts import file_hash, folder_lock, manifest
from genem.pipeline.behaviour import Behaviour, BehaviourError, current_round

ID_PATTERN = r"^[A-Za-z0-9][A-Za-z0-9._-]{0,99}$"
_ID = re.compile(ID_PATTERN)
LOCK_WAIT_S = 3.0  # a request waits this long for a behaviour another job is changing, then says it is busy


class Busy(RuntimeError):
    """The behaviour is being changed by another request or job."""


class NotFound(KeyError):
    pass


def slug(text: str, words: int = 5) -> str:
    parts = re.findall(r"[a-z0-9]+", text.lower())[:words]
    return "-".join(parts)[:40].strip("-") or "behaviour"


def _signature(folder: Path) -> tuple:
    out = []
    for name in ("behaviour.json", "program.py"):
        try:
            st = (folder / name).stat()
            out.append((st.st_mtime_ns, st.st_size))
        except OSError:
            out.append(None)
    return tuple(out)


class Workspace:
    def __init__(self, root: Path):
        self.root = Path(root).expanduser()
        self.root.mkdir(parents=True, exist_ok=True)
        self._real = self.root.resolve()
        self._cache: dict[str, tuple[tuple, Behaviour, dict | None]] = {}
        self._summaries: dict[str, tuple[tuple, dict]] = {}
        self._locks: dict[str, threading.Lock] = {}
        self._guard = threading.Lock()

    # --- ids and folders ---------------------------------------------------------------------------------

    def folder(self, bid: str) -> Path:
        if not isinstance(bid, str) or not _ID.match(bid) or bid in (".", ".."):
            raise NotFound(f"{str(bid)[:40]!r} is not a behaviour id")
        path = self.root / bid
        if path.is_symlink() or path.resolve().parent != self._real:
            raise NotFound(f"{bid!r} is not a folder of the workspace")
        return path

    def reserve(self, instruction: str) -> str:
        """A new id and its (empty) folder: made atomically, so two requests never get the same one."""
        base = slug(instruction)
        for _ in range(50):
            bid = f"{base}-{secrets.token_hex(3)}"
            try:
                (self.root / bid).mkdir()
                return bid
            except FileExistsError:
                continue
        raise RuntimeError("could not reserve a behaviour folder")

    def release(self, bid: str) -> None:
        """Remove a reserved folder nothing was written into."""
        try:
            (self.root / bid).rmdir()
        except OSError:
            pass
        self._cache.pop(bid, None)

    def exists(self, bid: str) -> bool:
        return (self.folder(bid) / "behaviour.json").is_file()

    # --- locking -----------------------------------------------------------------------------------------

    @contextmanager
    def lock(self, bid: str, wait: float = LOCK_WAIT_S) -> Iterator[None]:
        """The studio's lock on ``bid`` (Busy if another request holds it past ``wait`` seconds; None: wait as
        long as it takes), then the CLI's lock beside the folder."""
        folder = self.folder(bid)
        with self._guard:
            lock = self._locks.setdefault(bid, threading.Lock())
        if not lock.acquire(timeout=-1 if wait is None else wait):
            raise Busy(f"behaviour {bid} is being changed by another request or job; try again when it is done")
        try:
            with folder_lock(folder):
                yield
        finally:
            lock.release()

    def busy(self, bid: str) -> bool:
        lock = self._locks.get(bid)
        return bool(lock and lock.locked())

    # --- reading -----------------------------------------------------------------------------------------

    def list(self) -> list[dict]:
        """Every behaviour folder in the workspace, newest first."""
        out = []
        for path in self.root.iterdir():
            if path.name.startswith(".") or not path.is_dir() or path.is_symlink() or not _ID.match(path.name):
                continue
            if not (path / "behaviour.json").is_file():
                continue
            sig = _signature(path)
            cached = self._summaries.get(path.name)
            if cached is None or cached[0] != sig:
                try:
                    rec = Behaviour.load_record(path / "behaviour.json")
                    summary = {"id": path.name, "instruction": rec.instruction, "robot": rec.robot,
                               "scenario": rec.scenario, "backend": rec.backend, "created": rec.created,
                               "rounds": len(rec.rounds), "ok": bool(rec.rounds and rec.last.ok
                                                                     and not rec.last.missing),
                               "ran": current_round(rec) is not None, "error": None}
                except (OSError, ValueError) as e:
                    summary = {"id": path.name, "instruction": "", "robot": None, "scenario": None,
                               "rounds": 0, "ok": False, "ran": False, "error": str(e).splitlines()[0][:300]}
                cached = (sig, summary)
                self._summaries[path.name] = cached
            out.append(dict(cached[1], modified=(path / "behaviour.json").stat().st_mtime))
        return sorted(out, key=lambda s: s["modified"], reverse=True)

    def load(self, bid: str, library=None, absorb_edits: bool = False) -> tuple[Behaviour, dict | None]:
        """The behaviour in folder ``bid`` (kept in memory while its files do not change) and, if its program.py
        was edited by hand since genem wrote it, {code, note}. With ``absorb_edits`` (call it holding the lock)
        such an edit becomes an "edit" round first (validated, run, diffed: ProgramRejected or BehaviourError
        if it does not pass), as the CLI's tune, feedback and undo do."""
        folder = self.folder(bid)
        if not (folder / "behaviour.json").is_file():
            raise NotFound(f"no behaviour {bid!r} in the workspace")
        sig = _signature(folder)
        cached = self._cache.get(bid)
        if cached is not None and cached[0] == sig:
            behaviour, edited = cached[1], cached[2]
        else:
            behaviour = Behaviour.load(folder, library=library)
            edited = self._hand_edit(folder, behaviour)
            self._cache[bid] = (sig, behaviour, edited)
        if absorb_edits and edited is not None:
            behaviour.edit(edited["code"])
            self.save(bid, behaviour)
            edited = None
        return behaviour, edited

    @staticmethod
    def _hand_edit(folder: Path, behaviour: Behaviour) -> dict | None:
        current = current_round(behaviour.record)
        program = folder / "program.py"
        if current is None or not program.is_file():
            return None
        written = manifest(folder).get("program.py")
        try:
            text = program.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError):
            return None
        edited = file_hash(program) != written if written else text.strip() != (current.code or "").strip()
        return {"code": text, "note": "program.py was edited by hand: it becomes an edit round at the next "
                                      "change"} if edited else None

    def save(self, bid: str, behaviour: Behaviour, render: set[str] | None = None) -> None:
        """Write the behaviour into its folder (only the files genem wrote there are replaced)."""
        folder = self.folder(bid)
        behaviour.save(folder, render, replace=True)
        self._cache[bid] = (_signature(folder), behaviour, None)

    def forget(self, bid: str) -> None:
        """Drop the copy in memory (after a change that did not finish): the next read loads the folder."""
        self._cache.pop(bid, None)

    def touch(self, bid: str) -> None:
        self._summaries.pop(bid, None)


def now() -> float:
    return time.time()


__all__ = ["Busy", "NotFound", "Workspace", "BehaviourError", "ID_PATTERN"]
