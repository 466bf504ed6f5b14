"""Rendering recorded trajectories: a MuJoCo clip (MP4/GIF), a top-down PNG and a self-contained HTML replay."""

from __future__ import annotations

import ctypes.util
import os
from pathlib import Path

from genem.sim.render.html import write_html
from genem.sim.render.scene import GL_HELP
from genem.sim.render.topdown import write_topdown
from genem.sim.trajectory import Trajectory


def _choose_gl_backend() -> None:
    """Pick a headless OpenGL backend for MuJoCo, which reads MUJOCO_GL once, when first imported; the
    clip modules import it only after this has run.

    An explicit MUJOCO_GL wins; otherwise EGL where libEGL exists (GPU or Mesa llvmpipe), else OSMesa.
    """
    if os.environ.get("MUJOCO_GL"):
        return
    if ctypes.util.find_library("EGL"):
        os.environ["MUJOCO_GL"] = "egl"
    elif ctypes.util.find_library("OSMesa"):
        os.environ["MUJOCO_GL"] = "osmesa"


_choose_gl_backend()

FILES = {"mp4": "clip.mp4", "gif": "clip.gif", "html": "replay.html", "png": "paths.png", "mcap": "bag/bag_0.mcap"}


def render(traj: Trajectory, out_dir: Path, formats: set[str], *, width: int = 320, height: int = 240,
           fps: int = 30) -> dict[str, Path]:
    """Write the requested formats of ``traj`` into ``out_dir``; returns format -> file written."""
    unknown = sorted(set(formats) - set(FILES))
    if unknown:
        raise ValueError(f"unknown render format(s) {', '.join(unknown)}; valid formats: {', '.join(FILES)}")
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = {f: out_dir / FILES[f] for f in FILES if f in formats}
    if "mp4" in paths or "gif" in paths:
        try:  # MuJoCo and OpenGL load only for clips, so maps and replays work without a GL stack
            from genem.sim.render.video import write_clips
        except Exception as err:  # a missing GL library surfaces as AttributeError, OSError, ImportError...
            raise RuntimeError(f"MuJoCo could not load its OpenGL backend "
                               f"(MUJOCO_GL={os.environ.get('MUJOCO_GL')!r}): {err!r}. {GL_HELP}") from err
        write_clips(traj, paths.get("mp4"), paths.get("gif"), width=width, height=height, fps=fps)
    if "png" in paths:
        write_topdown(traj, paths["png"])
    if "html" in paths:
        write_html(traj, paths["html"])
    if "mcap" in paths:  # a ROS 2 bag folder: bag/bag_0.mcap and bag/metadata.yaml (genem.export.mcap_bag)
        from genem.export.mcap_bag import write_bag

        write_bag(traj, paths["mcap"].parent)
    return paths


__all__ = ["FILES", "render"]
