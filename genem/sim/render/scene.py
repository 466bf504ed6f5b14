"""What every renderer needs from a trajectory: rows resampled at a frame rate, scene extents, colours."""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from PIL import ImageFont

from genem.sim.scenarios import SCENARIOS
from genem.sim.trajectory import Trajectory
from genem.sim.world import Wall

ANGLE_CHANNELS = ("base_yaw",)
GL_HELP = ("Headless clips need EGL (libegl1) or OSMesa (libosmesa6): set MUJOCO_GL=egl or MUJOCO_GL=osmesa "
           "before MuJoCo is first imported.")
PERSON_LINE_S = 2.5  # person_say events carry no duration; captions show their line this long
MIN_SOUND_S = 1.0  # sounds are short; captions keep their label up long enough to read
# Shirt colours, one per person in order; shared by the 3D clip, the top-down PNG and the HTML replay.
PERSON_COLOURS = ((0.85, 0.33, 0.2), (0.2, 0.5, 0.85), (0.3, 0.65, 0.3), (0.6, 0.35, 0.75))


def person_colour(index: int) -> tuple[float, float, float]:
    return PERSON_COLOURS[index % len(PERSON_COLOURS)]


def hex_colour(rgb: tuple[float, float, float]) -> str:
    return "#" + "".join(f"{round(c * 255):02x}" for c in rgb)


@lru_cache(maxsize=8)
def font(size: int) -> ImageFont.FreeTypeFont:
    """DejaVu Sans where installed (it has the ♪ glyph), else Pillow's bundled scalable font."""
    try:
        return ImageFont.truetype("DejaVuSans.ttf", size)
    except OSError:
        return ImageFont.load_default(size)


def walls_of(traj: Trajectory) -> tuple[Wall, ...]:
    """The scenario's walls; none for a trajectory whose scenario is unknown (e.g. made by hand)."""
    scenario = SCENARIOS.get(traj.scenario)
    return tuple(scenario.walls) if scenario else ()


@dataclass
class Frames:
    """Trajectory rows resampled at a frame rate: floats interpolated, flags from the nearest row."""

    t: np.ndarray
    fps: float
    channels: dict[str, np.ndarray]
    people: dict[str, dict[str, np.ndarray]]

    def __len__(self) -> int:
        return len(self.t)


def frame_count(duration: float, fps: float) -> int:
    return int(math.floor(duration * fps + 1e-6)) + 1


def sample(traj: Trajectory, fps: float) -> Frames:
    if not traj.t:
        raise ValueError("cannot render an empty trajectory (it has no rows)")
    src_t = np.asarray(traj.t, dtype=float)
    t = np.arange(frame_count(traj.duration, fps)) / fps
    nearest = np.clip(np.searchsorted(src_t, t - 0.5 / traj.rate_hz), 0, len(src_t) - 1)

    def interp(values: list, angle: bool = False) -> np.ndarray:
        v = np.asarray(values, dtype=float)
        return np.interp(t, src_t, np.unwrap(v) if angle else v)

    channels = {name: interp(v, name in ANGLE_CHANNELS) for name, v in traj.channels.items()}
    people = {}
    for pid, rec in traj.people.items():
        people[pid] = {key: (interp(v, key == "yaw") if key in ("x", "y", "yaw") else np.asarray(v, bool)[nearest])
                       for key, v in rec.items()}
    return Frames(t=t, fps=fps, channels=channels, people=people)


def extents(traj: Trajectory, walls: tuple[Wall, ...] = ()) -> tuple[float, float, float, float]:
    """(xmin, xmax, ymin, ymax) over the robot's path, everyone's path and the given walls."""
    xs = [traj.channel("base_x")] + [np.asarray(p["x"], float) for p in traj.people.values()]
    ys = [traj.channel("base_y")] + [np.asarray(p["y"], float) for p in traj.people.values()]
    for w in walls:
        xs.append(np.array([w.x0, w.x1]))
        ys.append(np.array([w.y0, w.y1]))
    x, y = np.concatenate(xs), np.concatenate(ys)
    return float(x.min()), float(x.max()), float(y.min()), float(y.max())
