"""Trajectories: robot channels and people at a fixed rate, events, JSON/CSV files and DTW comparison."""

from __future__ import annotations

import csv
import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Sequence

import numpy as np

PERSON_KEYS = ("x", "y", "yaw", "walking", "waving", "speaking")


@dataclass
class Trajectory:
    rate_hz: int
    channel_names: list[str]
    people_ids: list[str] = field(default_factory=list)
    robot: str = ""
    scenario: str = ""
    t: list[float] = field(default_factory=list)
    channels: dict[str, list[float]] = field(default_factory=dict)
    people: dict[str, dict[str, list]] = field(default_factory=dict)
    events: list[dict] = field(default_factory=list)

    def __post_init__(self) -> None:
        for name in self.channel_names:
            self.channels.setdefault(name, [])
        for pid in self.people_ids:
            self.people.setdefault(pid, {k: [] for k in PERSON_KEYS})

    def append(self, t: float, values: Sequence[float], people: dict[str, tuple]) -> None:
        self.t.append(round(t, 4))
        for name, v in zip(self.channel_names, values):
            self.channels[name].append(round(float(v), 5))
        for pid, row in people.items():
            rec = self.people[pid]
            for key, v in zip(PERSON_KEYS, row):
                rec[key].append(round(float(v), 4) if key in ("x", "y", "yaw") else bool(v))

    # --- access -------------------------------------------------------------------------------------------

    @property
    def duration(self) -> float:
        return self.t[-1] if self.t else 0.0

    def channel(self, name: str) -> np.ndarray:
        try:
            return np.asarray(self.channels[name], dtype=float)
        except KeyError:
            raise KeyError(f"trajectory has no channel {name!r}; it has {', '.join(self.channels)}") from None

    def index_at(self, t: float) -> int:
        return max(0, min(len(self.t) - 1, int(round(t * self.rate_hz))))

    def events_of(self, kind: str) -> list[dict]:
        return [e for e in self.events if e["kind"] == kind]

    def distance_to_person(self, pid: str) -> np.ndarray:
        p = self.people[pid]
        return np.hypot(np.asarray(p["x"]) - self.channel("base_x"), np.asarray(p["y"]) - self.channel("base_y"))

    # --- files --------------------------------------------------------------------------------------------

    def to_dict(self) -> dict:
        return {"rate_hz": self.rate_hz, "robot": self.robot, "scenario": self.scenario, "t": self.t,
                "channels": self.channels, "events": self.events, "people": self.people}

    def save(self, path: str | Path) -> None:
        Path(path).write_text(json.dumps(self.to_dict(), separators=(",", ":")), encoding="utf-8")

    @classmethod
    def from_dict(cls, d: dict) -> "Trajectory":
        traj = cls(rate_hz=int(d["rate_hz"]), channel_names=list(d["channels"]), people_ids=list(d.get("people", {})),
                   robot=d.get("robot", ""), scenario=d.get("scenario", ""))
        traj.t = list(d["t"])
        traj.channels = {k: list(v) for k, v in d["channels"].items()}
        traj.people = {k: {kk: list(vv) for kk, vv in v.items()} for k, v in d.get("people", {}).items()}
        traj.events = list(d.get("events", []))
        return traj

    @classmethod
    def load(cls, path: str | Path) -> "Trajectory":
        return cls.from_dict(json.loads(Path(path).read_text(encoding="utf-8")))

    def save_csv(self, path: str | Path) -> None:
        """One row per tick: time, robot channels, then each person's x, y, yaw and flags."""
        header = ["t", *self.channel_names]
        for pid in self.people:
            header += [f"{pid}_{k}" for k in PERSON_KEYS]
        with open(path, "w", newline="", encoding="utf-8") as f:
            w = csv.writer(f)
            w.writerow(header)
            for i, t in enumerate(self.t):
                row: list = [t, *[self.channels[c][i] for c in self.channel_names]]
                for pid, rec in self.people.items():
                    row += [int(v) if isinstance(v, bool) else v for v in (rec[k][i] for k in PERSON_KEYS)]
                w.writerow(row)


def dtw(a: Trajectory, b: Trajectory, channels: Iterable[str] | None = None, *, window: int | None = None) -> float:
    """Dynamic-time-warping distance between two trajectories over the named channels.

    Multi-channel series are compared with dtaidistance's N-dimensional DTW (Euclidean per sample).
    With no ``channels``, all channels the two trajectories share are used.
    """
    from dtaidistance import dtw_ndim

    names = list(channels) if channels is not None else [c for c in a.channel_names if c in b.channels]
    if not names:
        raise ValueError("no channels to compare")
    sa = np.stack([a.channel(n) for n in names], axis=1).astype(np.double)
    sb = np.stack([b.channel(n) for n in names], axis=1).astype(np.double)
    kwargs = {"window": window} if window else {}
    d = float(dtw_ndim.distance(sa, sb, use_c=True, **kwargs))
    return d if math.isfinite(d) else float("inf")


def channel_ranges(robot) -> dict[str, float]:
    """The span of each channel a DTW comparison divides by, so that radians, metres and light levels weigh
    alike: a joint's range from the robot description, 1 for light levels, 2 pi for the heading; the base
    position has no limits and is divided by 1 m."""
    spans = {j.name: float(j.max - j.min) or 1.0 for j in robot.joints}
    spans.update({"light_r": 1.0, "light_g": 1.0, "light_b": 1.0, "base_yaw": 2 * math.pi,
                  "base_x": 1.0, "base_y": 1.0})
    return spans


def dtw_normalised(a: Trajectory, b: Trajectory, robot, *, downsample: int = 3) -> float:
    """The paper's metric, DTW distance between two runs of one robot, over every robot channel divided by its
    span (:func:`channel_ranges`), at ``rate_hz / downsample`` samples per second. dtaidistance's distance is
    the square root of the summed squared Euclidean costs along the warping path; it is divided by the square
    root of the longer series' length, a root-mean-square cost per sample, so that runs of any length compare.
    Lower is closer; 0 is the same motion."""
    from dtaidistance import dtw_ndim

    spans = channel_ranges(robot)
    names = [c for c in a.channel_names if c in b.channels and c in spans]
    if not names:
        raise ValueError("no channels to compare")
    sa = np.stack([a.channel(n) / spans[n] for n in names], axis=1)[::downsample].astype(np.double)
    sb = np.stack([b.channel(n) / spans[n] for n in names], axis=1)[::downsample].astype(np.double)
    d = float(dtw_ndim.distance(sa, sb, use_c=True))
    return d / math.sqrt(max(len(sa), len(sb))) if math.isfinite(d) else float("inf")
