"""Writing a run's files (trajectory, trace, errors, clips) into a folder that stays the user's.

Everything is built in a temporary sibling folder first. A new folder is then renamed into place whole; into an
existing one each file is moved in on its own (each move atomic) and a manifest, ``.genem.json``, lists what genem
wrote there with each file's SHA-256. Genem only ever replaces or removes files its manifest lists: notes, clips
or anything else a user put in the folder stay. A non-empty folder is written into only when asked (``replace``:
`--force`, or a later round of the behaviour that lives there), the current working folder and its parents
never, and a failed or interrupted write changes nothing.
"""

from __future__ import annotations

import json
import os
import shutil
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator

from genem.execution.errors import ProgramError
from genem.execution.runner import RunResult

RENDER_FORMATS = ("mp4", "gif", "html", "png", "mcap")  # mcap: a ROS 2 bag folder, bag/


def parse_formats(text: str | None) -> set[str]:
    """``"mp4,html"`` -> {"mp4", "html"}; raises ValueError naming an unknown format."""
    if not text:
        return set()
    formats = {f.strip().lower() for f in text.split(",") if f.strip()}
    unknown = sorted(formats - set(RENDER_FORMATS))
    if unknown:
        raise ValueError(f"unknown render format {', '.join(unknown)}; choose from {', '.join(RENDER_FORMATS)}")
    if "mcap" in formats:
        import importlib.util

        if importlib.util.find_spec("mcap_ros2") is None:
            raise ValueError("render format mcap needs the ros extra: pip install 'genem[ros]' "
                             "(mcap, mcap-ros2-support)")
    return formats


def foreign_subfolder(out: Path, formats: set[str] | None) -> Path | None:
    """The bag/ folder in ``out`` that the mcap format would write into but genem did not write, else None."""
    out = Path(out)
    if not formats or "mcap" not in formats or not (out / "bag").exists():
        return None
    bag = out / "bag"
    if bag.is_dir() and not any(bag.iterdir()):
        return None
    return None if any(n.startswith("bag/") for n in manifest(out)) else bag


MANIFEST = ".genem.json"
# what genem writes into a behaviour or run folder (a folder written before the manifest existed is read by these)
KNOWN_FILES = ("behaviour.json", "program.py", "trajectory.json", "trajectory.csv", "trace.json", "errors.json",
               "clip.mp4", "clip.gif", "replay.html", "paths.png")  # (a bag/ is genem's only if a manifest says so)


class FolderRefused(ValueError):
    """A folder genem will not write into as asked (it says why and what to do instead)."""


def refuse_target(out: Path) -> None:
    """The current working folder (or one above it) is never an output folder; a file is not a folder."""
    out = Path(out)
    here = Path.cwd().resolve()
    target = out.resolve()
    if target == here or target in here.parents:
        raise FolderRefused(f"{out} is the current folder{' or above it' if target != here else ''}: "
                            "give --out a folder of its own, e.g. --out out/wave")
    if out.exists() and not out.is_dir():
        raise FolderRefused(f"output path {out} exists and is not a folder")


def manifest(out: Path) -> dict[str, str]:
    """The files genem wrote in ``out`` (name -> SHA-256); {} if it keeps no manifest (or cannot be read)."""
    try:
        data = json.loads((Path(out) / MANIFEST).read_text(encoding="utf-8"))
        return {str(k): str(v) for k, v in data.get("files", {}).items()}
    except (OSError, ValueError, AttributeError):
        return {}


def file_hash(path: Path) -> str:
    import hashlib

    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def is_genem_folder(out: Path) -> bool:
    return (Path(out) / MANIFEST).is_file() or (Path(out) / "behaviour.json").is_file()


def occupied(out: Path) -> bool:
    out = Path(out)
    return out.is_dir() and any(out.iterdir())


@contextmanager
def user_folder(out: Path, replace: bool = False) -> Iterator[Path]:
    """Yield a temporary folder; on success its files go into ``out`` (see the module docstring). ``replace``:
    write into a folder that already has files, replacing only those genem wrote; without it such a folder is
    refused before anything is built."""
    out = Path(out)
    refuse_target(out)
    if occupied(out) and not replace:
        raise FolderRefused(f"{out} already has files in it: pass --force to replace what genem wrote there "
                            "(other files are kept), or choose another --out")
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.", suffix=".tmp", dir=out.parent))
    umask = os.umask(0)
    os.umask(umask)
    tmp.chmod(0o777 & ~umask)  # mkdtemp makes it private; the result is an ordinary folder
    try:
        yield tmp
        # files in sub-folders (the bag/ of a ROS 2 bag) are listed by their relative path, "bag/bag_0.mcap"
        written = {p.relative_to(tmp).as_posix(): file_hash(p) for p in sorted(tmp.rglob("*"))
                   if p.is_file() and p.name != MANIFEST}
        _write_json(tmp / MANIFEST, {"files": written})
        if not out.exists():
            os.replace(tmp, out)
            return
        before = manifest(out) or {n: "" for n in KNOWN_FILES if (out / n).is_file() and is_genem_folder(out)}
        for sub in sorted({n.split("/")[0] for n in written if "/" in n}):  # a sub-folder genem did not make
            mine = any(n.startswith(sub + "/") for n in before)
            if (out / sub).exists() and not mine and (not (out / sub).is_dir() or any((out / sub).iterdir())):
                raise FolderRefused(f"{out / sub} was not written by genem: move it away (genem writes its own "
                                    f"{sub}/ there) or choose another --out")
        for name in written:
            if "/" in name:
                (out / name).parent.mkdir(parents=True, exist_ok=True)
            os.replace(tmp / name, out / name)
        for name in set(before) - set(written):  # genem's own files this write no longer makes
            stale = out / name
            if stale.is_file() and not stale.is_symlink():
                stale.unlink()
                if "/" in name and stale.parent != out and not any(stale.parent.iterdir()):
                    stale.parent.rmdir()
        os.replace(tmp / MANIFEST, out / MANIFEST)
        shutil.rmtree(tmp, ignore_errors=True)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


@contextmanager
def add_files(out: Path, replace: bool = False) -> Iterator[Path]:
    """Yield a temporary folder; on success its files (sub-folders too) are added to the existing genem folder
    ``out`` and to its manifest, leaving every other file as it is. A file there that genem's manifest does not
    list is never replaced unless ``replace`` (`--force`); then it is refused before anything moves."""
    out = Path(out)
    refuse_target(out)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.", suffix=".tmp", dir=out))
    try:
        yield tmp
        files = {p.relative_to(tmp).as_posix(): p for p in sorted(tmp.rglob("*")) if p.is_file()}
        before = manifest(out) or {n: file_hash(out / n) for n in KNOWN_FILES if (out / n).is_file()}
        foreign = [n for n in files if (out / n).exists() and n not in before]
        if foreign and not replace:
            raise FolderRefused(f"{out / foreign[0]} was not written by genem: pass --force to replace it, "
                                "or choose another --out")
        for name, path in files.items():
            digest = file_hash(path)
            (out / name).parent.mkdir(parents=True, exist_ok=True)
            os.replace(path, out / name)
            before[name] = digest
        _write_json(tmp / MANIFEST, {"files": before})
        os.replace(tmp / MANIFEST, out / MANIFEST)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


@contextmanager
def folder_lock(out: Path) -> Iterator[None]:
    """Hold an exclusive lock on an output folder across read-modify-write (two `genem feedback` at once on the
    same folder run one after the other instead of one losing the other's round). The lock file sits beside
    the folder, since the folder itself is replaced whole."""
    import fcntl

    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    with open(out.parent / f".{out.name}.lock", "w") as handle:
        fcntl.flock(handle, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)


def _write_json(path: Path, data: object) -> None:
    path.write_text(json.dumps(data, indent=1, ensure_ascii=False), encoding="utf-8")


def write_run(result: RunResult, out: Path, formats: set[str] | None = None, *, width: int = 320,
              height: int = 240, fps: int = 30, extra: dict[str, str] | None = None,
              replace: bool = False) -> dict[str, Path]:
    """Write trajectory.json, trajectory.csv, trace.json, program.py, the requested clips and any ``extra``
    text files (name -> content) into ``out`` (``replace``: see :func:`user_folder`)."""
    with user_folder(out, replace) as tmp:
        for name, text in (extra or {}).items():
            (tmp / name).write_text(text, encoding="utf-8")
        result.trajectory.save(tmp / "trajectory.json")
        result.trajectory.save_csv(tmp / "trajectory.csv")
        _write_json(tmp / "trace.json", result.trace_dict())
        (tmp / "program.py").write_text(result.program.source, encoding="utf-8")
        if result.error is not None:
            _write_json(tmp / "errors.json", {"stage": "run", "errors": [result.error.model_dump()]})
        if formats:
            from genem.sim.render import render  # imported late: MuJoCo is only needed for clips

            render(result.trajectory, tmp, formats, width=width, height=height, fps=fps)
    return _listing(out)


def _listing(out: Path) -> dict[str, Path]:
    """The files genem wrote in ``out``."""
    return {name: Path(out) / name for name in sorted(manifest(out))}


def write_rejection(errors: list[ProgramError], out: Path, source: str | None = None,
                    replace: bool = False) -> Path:
    """Write errors.json (and the rejected program) for a program the validator refused."""
    with user_folder(out, replace) as tmp:
        _write_json(tmp / "errors.json", {"stage": "validate", "errors": [e.model_dump() for e in errors]})
        if source is not None:
            (tmp / "program.py").write_text(source, encoding="utf-8")
    return Path(out) / "errors.json"
