"""Writing a run's files: trajectory, trace, errors and clips, all-or-nothing.

Everything goes into a temporary sibling folder first and is renamed into place at the end, so an
interrupted or failed write never leaves a half-written output folder behind.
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

RENDER_FORMATS = ("mp4", "gif", "html", "png")


def parse_formats(text: str | None) -> set[str]:
    """``"mp4,html"`` -> {"mp4", "html"}; raises ValueError naming an unknown format."""
    if not text:
        return set()
    formats = {f.strip().lower() for f in text.split(",") if f.strip()}
    unknown = sorted(formats - set(RENDER_FORMATS))
    if unknown:
        raise ValueError(f"unknown render format {', '.join(unknown)}; choose from {', '.join(RENDER_FORMATS)}")
    return formats


@contextmanager
def atomic_dir(out: Path) -> Iterator[Path]:
    """Yield a temporary folder that replaces ``out`` only if the block finishes without error."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise FileExistsError(f"output path {out} exists and is not a folder")
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.", suffix=".tmp", dir=out.parent))
    umask = os.umask(0)
    os.umask(umask)
    tmp.chmod(0o777 & ~umask)  # mkdtemp makes it private; the result is an ordinary folder
    try:
        yield tmp
        if out.exists():
            old = out.with_name(f".{out.name}.old-{os.getpid()}")
            os.replace(out, old)
            os.replace(tmp, out)
            shutil.rmtree(old, ignore_errors=True)
        else:
            os.replace(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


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
              height: int = 240, fps: int = 30, extra: dict[str, str] | None = None) -> dict[str, Path]:
    """Write trajectory.json, trajectory.csv, trace.json, program.py, the requested clips and any ``extra``
    text files (name -> content) into ``out``."""
    with atomic_dir(out) as tmp:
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
    return {p.name: p for p in sorted(Path(out).iterdir())}


def write_rejection(errors: list[ProgramError], out: Path, source: str | None = None) -> Path:
    """Write errors.json (and the rejected program) for a program the validator refused."""
    with atomic_dir(out) as tmp:
        _write_json(tmp / "errors.json", {"stage": "validate", "errors": [e.model_dump() for e in errors]})
        if source is not None:
            (tmp / "program.py").write_text(source, encoding="utf-8")
    return Path(out) / "errors.json"
