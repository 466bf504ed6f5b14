"""Behaviour checks: does a run's trajectory actually show the behaviour?

Each ``check_<behaviour>(result)`` reads the recorded trajectory (robot channels, people, events)
and the call trace of a :class:`~genem.execution.RunResult` and returns a :class:`CheckResult`:
``passed`` and one line per criterion saying what was measured and whether it was met.

The checks are robot-agnostic where they can be. They look at a few derived signals rather than
at which skills were called, so any program that produces the motion passes:

* **nod channel**: the mobile robot's ``head_tilt``, the quadruped's ``body_pitch`` (+ is down).
  A nod is a down-up cycle found with hysteresis: a rise of at least :data:`NOD_AMPLITUDE` followed
  by a fall of at least as much.
* **gaze**: where the robot is looking in the world frame: ``base_yaw + head_pan`` on the mobile
  robot, ``base_yaw + body_yaw`` on the quadruped. "Looking at a person" means the gaze is within
  :data:`GAZE_TOLERANCE` of the direction from the robot to them; "facing" uses the base heading.
* **posture**: lowered / asleep / upright, from the head tilt (mobile) or the body height and pitch
  (quadruped).
* **light colour** per sample from the RGB channels; **signals** are speech, sound and light events.

Each check also requires that the run ended without an error. Thresholds are module constants so
that they are visible and shared.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import Callable

import numpy as np
from pydantic import BaseModel

from genem.execution.runner import RunResult
from genem.robots import load_robot

# --- thresholds -----------------------------------------------------------------------------------------------

NOD_AMPLITUDE = 0.15  # rad: the least down-then-up excursion of the nod channel that counts as a nod
SHAKE_AMPLITUDE = 0.3  # rad: the least gaze swing that counts as one side-to-side swing of a shake
GAZE_TOLERANCE = 0.35  # rad (20 deg): looking at a person
FACING_TOLERANCE = 0.35  # rad: the base heading points at a person
MIN_PERSON_DISTANCE = 0.5  # m, centre to centre: never closer than this
POLITE_DISTANCE = (0.7, 1.5)  # m: where to stop in front of a person
SIGNAL_DISTANCE = (0.8, 2.0)  # m: where to ask a person blocking the way to let the robot pass
PASSING_DISTANCE = 0.9  # m, centre to centre: the least comfortable gap when going past a person
STILL_DISPLACEMENT = 0.1  # m: "stays where it is" for in-place gestures
STANDING_HEIGHT = 0.5  # m: the quadruped's body height when standing
LIT = 0.05  # light intensity below which the light counts as off

GREETING_WORDS = ("hello", "hi", "hey", "good morning", "good afternoon", "good evening",
                  "nice to see", "welcome", "greetings")
EXCUSE_WORDS = ("excuse", "pardon", "coming through", "get through", "get by", "get past", "let me pass",
                "may i pass", "sorry")


class CheckResult(BaseModel):
    """The verdict of one behaviour check: ``passed`` and one line per criterion with the measured numbers."""

    behaviour: str
    passed: bool
    details: list[str]

    def __bool__(self) -> bool:
        return self.passed

    @property
    def failures(self) -> list[str]:
        return [d for d in self.details if d.startswith("FAIL")]

    def __str__(self) -> str:
        head = f"{self.behaviour}: {'passed' if self.passed else 'FAILED'}"
        return "\n".join([head, *(f"  {d}" for d in self.details)])


class _Report:
    """Collects criteria: ``require`` ones decide the verdict, ``note`` ones are for information."""

    def __init__(self, behaviour: str):
        self.behaviour = behaviour
        self.lines: list[str] = []
        self.ok = True

    def require(self, ok: bool, text: str) -> bool:
        ok = bool(ok)
        self.lines.append(f"{'PASS' if ok else 'FAIL'}: {text}")
        self.ok = self.ok and ok
        return ok

    def note(self, text: str) -> None:
        self.lines.append(f"note: {text}")

    def result(self) -> CheckResult:
        return CheckResult(behaviour=self.behaviour, passed=self.ok, details=self.lines)


# --- signal helpers -------------------------------------------------------------------------------------------


def wrap(a):
    """Wrap angles to [-pi, pi)."""
    return (np.asarray(a, dtype=float) + math.pi) % (2 * math.pi) - math.pi


def zigzag(signal, amplitude: float) -> list[tuple[int, int, int]]:
    """Turning points of ``signal`` that are followed by a reversal of at least ``amplitude`` (hysteresis).

    Returns ``(index, kind, confirmed_at)`` with kind +1 for a peak and -1 for a trough; ``confirmed_at`` is
    the sample where the reversal reached ``amplitude``. Consecutive turning points alternate in kind and
    differ by at least ``amplitude``; wiggles smaller than that are ignored.
    """
    x = np.asarray(signal, dtype=float)
    points: list[tuple[int, int, int]] = []
    if len(x) == 0:
        return points
    direction = 0  # 0: not yet known, +1: rising, -1: falling
    lo_i = hi_i = 0
    for i in range(1, len(x)):
        v = x[i]
        if direction >= 0 and v > x[hi_i]:
            hi_i = i
        if direction <= 0 and v < x[lo_i]:
            lo_i = i
        if direction >= 0 and x[hi_i] - v >= amplitude:
            points.append((hi_i, +1, i))  # the peak is confirmed by a fall of `amplitude`
            direction, lo_i = -1, i
        elif direction <= 0 and v - x[lo_i] >= amplitude:
            points.append((lo_i, -1, i))  # the trough is confirmed by a rise of `amplitude`
            direction, hi_i = 1, i
    return points


def down_up_cycles(signal, amplitude: float) -> list[tuple[int, int, int]]:
    """Down-up cycles (+ is down): a rise of at least ``amplitude`` to a peak and a fall of at least as much.

    Returns ``(start, peak, end)`` sample indices, ``end`` being where the fall reached ``amplitude``.
    """
    pts = zigzag(signal, amplitude)
    cycles = []
    for (i0, k0, _), (i1, k1, c1) in zip(pts, pts[1:]):
        if k0 == -1 and k1 == +1:
            cycles.append((i0, i1, c1))
    return cycles


def extremes(signal, amplitude: float) -> list[int]:
    """Indices of the side-to-side extremes of ``signal``: its turning points (see :func:`zigzag`), plus the
    end of the last excursion if it went at least ``amplitude`` past the last turning point, that lie at least
    ``amplitude / 2`` away from the starting value (the starting pose is not an extreme)."""
    x = np.asarray(signal, dtype=float)
    pts = zigzag(x, amplitude)
    idx = [i for i, _, _ in pts]
    if pts:  # the last excursion counts too once it has gone `amplitude` past the last turning point
        last, kind, _ = pts[-1]
        rest = x[last:]
        j = last + int(np.argmin(rest) if kind == +1 else np.argmax(rest))
        if abs(x[j] - x[last]) >= amplitude:
            idx.append(j)
    return [i for i in idx if abs(x[i] - x[0]) >= amplitude / 2]


def swings(signal, amplitude: float) -> list[tuple[int, int, float]]:
    """Full swings ``(from, to, size)`` of at least ``amplitude`` between consecutive extremes (side to side)."""
    x = np.asarray(signal, dtype=float)
    ext = extremes(x, amplitude)
    return [(a, b, float(abs(x[b] - x[a]))) for a, b in zip(ext, ext[1:]) if abs(x[b] - x[a]) >= amplitude]


def fraction(mask) -> float:
    mask = np.asarray(mask, dtype=bool)
    return float(mask.mean()) if mask.size else 0.0


def intervals(mask) -> list[tuple[int, int]]:
    """Runs of True in a boolean array, as ``(first, last)`` indices."""
    mask = np.asarray(mask, dtype=bool)
    runs, start = [], None
    for i, m in enumerate(mask):
        if m and start is None:
            start = i
        elif not m and start is not None:
            runs.append((start, i - 1))
            start = None
    if start is not None:
        runs.append((start, len(mask) - 1))
    return runs


def has_words(text: str, words) -> bool:
    """Whether ``text`` contains one of the words or phrases (case-insensitive, whole words)."""
    return any(re.search(rf"\b{re.escape(w)}\b", text.lower()) for w in words)


# --- the robot, robot-agnostically --------------------------------------------------------------------------


@dataclass
class Body:
    """Derived, robot-agnostic signals of one run."""

    result: RunResult

    def __post_init__(self) -> None:
        tr = self.result.trajectory
        self.traj = tr
        self.t = np.asarray(tr.t, dtype=float)
        self.x = tr.channel("base_x")
        self.y = tr.channel("base_y")
        self.heading = tr.channel("base_yaw")
        ch = tr.channels
        if "head_tilt" in ch:
            self.kind = "head"
            self.nod_name = "head_tilt"
            self.nod = tr.channel("head_tilt")
            turn = tr.channel("head_pan")
            self.gaze_name = "base_yaw + head_pan"
        else:
            self.kind = "body"
            self.nod_name = "body_pitch"
            self.nod = tr.channel("body_pitch") if "body_pitch" in ch else np.zeros_like(self.t)
            turn = tr.channel("body_yaw") if "body_yaw" in ch else np.zeros_like(self.t)
            self.gaze_name = "base_yaw + body_yaw"
        self.gaze = wrap(self.heading + turn)
        self.gaze_unwrapped = np.unwrap(self.gaze) if len(self.gaze) else self.gaze
        self.height = tr.channel("body_height") if "body_height" in ch else None
        self.rgb = np.stack([tr.channel("light_r"), tr.channel("light_g"), tr.channel("light_b")], axis=1)
        self.intensity = self.rgb.max(axis=1) if len(self.rgb) else np.zeros(0)
        try:
            skills = {s.name for s in load_robot(self.result.robot).skills}
        except KeyError:
            skills = {c["skill"] for c in self.result.trace}
        self.can_speak = "say" in skills

    # time
    def idx(self, t: float) -> int:
        return self.traj.index_at(t)

    def window(self, t0: float, t1: float) -> np.ndarray:
        return (self.t >= t0 - 1e-9) & (self.t <= t1 + 1e-9)

    # base
    def displacement(self) -> np.ndarray:
        return np.hypot(self.x - self.x[0], self.y - self.y[0])

    # people
    def person(self) -> str | None:
        return next(iter(self.traj.people), None)

    def pxy(self, pid: str) -> tuple[np.ndarray, np.ndarray]:
        p = self.traj.people[pid]
        return np.asarray(p["x"], dtype=float), np.asarray(p["y"], dtype=float)

    def flag(self, pid: str, key: str) -> np.ndarray:
        return np.asarray(self.traj.people[pid][key], dtype=bool)

    def distance(self, pid: str) -> np.ndarray:
        return self.traj.distance_to_person(pid)

    def direction_to(self, pid: str) -> np.ndarray:
        px, py = self.pxy(pid)
        return np.arctan2(py - self.y, px - self.x)

    def gaze_error(self, pid: str) -> np.ndarray:
        return np.abs(wrap(self.direction_to(pid) - self.gaze))

    def heading_error(self, pid: str) -> np.ndarray:
        return np.abs(wrap(self.direction_to(pid) - self.heading))

    # posture
    def lowered(self) -> np.ndarray:
        """Head or body lowered: head tilted down >= 0.3 rad, or body >= 8 cm low or pitched >= 0.2 rad nose down."""
        if self.kind == "head":
            return self.nod >= 0.3
        return (STANDING_HEIGHT - self.height >= 0.08) | (self.nod >= 0.2)

    def asleep(self) -> np.ndarray:
        """A sleeping pose: head hanging (tilt >= 0.45 rad), or body down near the floor (height <= 0.25 m)."""
        if self.kind == "head":
            return self.nod >= 0.45
        return self.height <= 0.25

    def upright(self) -> np.ndarray:
        """Awake and upright: head near level (tilt <= 0.15 rad), or standing (height >= 0.45 m, |pitch| <= 0.15)."""
        if self.kind == "head":
            return self.nod <= 0.15
        return (self.height >= STANDING_HEIGHT - 0.05) & (np.abs(self.nod) <= 0.15)

    def posture_text(self, i: int) -> str:
        if self.kind == "head":
            return f"head_tilt {self.nod[i]:.2f} rad"
        return f"body_height {self.height[i]:.2f} m, body_pitch {self.nod[i]:.2f} rad"

    def nods(self, amplitude: float = NOD_AMPLITUDE) -> list[tuple[float, float, float]]:
        """Nods as ``(t_start, t_peak, t_end)``."""
        return [(self.t[a], self.t[b], self.t[c]) for a, b, c in down_up_cycles(self.nod, amplitude)]

    def leg_waves(self) -> int:
        """Front-leg up-down cycles of at least 0.1 m (quadruped), 0 for robots without legs."""
        ch = self.traj.channels
        n = 0
        for leg in ("leg_fl_lift", "leg_fr_lift"):
            if leg in ch:
                n += len(down_up_cycles(self.traj.channel(leg), 0.1))
        return n

    # light, sound, speech
    def colours(self) -> np.ndarray:
        """Per sample: 'off', 'red', 'green' or 'other' (a clearly dominant red or green channel)."""
        r, g, b = self.rgb[:, 0], self.rgb[:, 1], self.rgb[:, 2]
        out = np.full(len(self.t), "other", dtype=object)
        out[(r >= 0.25) & (g <= 0.35 * r) & (b <= 0.35 * r)] = "red"
        out[(g >= 0.25) & (r <= 0.35 * g) & (b <= 0.35 * g)] = "green"
        out[self.intensity < LIT] = "off"
        return out

    def events(self, kind: str) -> list[dict]:
        return self.traj.events_of(kind)

    def signals(self) -> list[dict]:
        """Everything the robot did that a person can see or hear as a signal: speech, sounds, lights turned on."""
        return [e for e in self.traj.events if e["kind"] in ("say", "sound")
                or (e["kind"] == "light" and e.get("pattern") != "off" and e.get("brightness", 0) > 0)]

    def speech_overlaps(self, pid: str) -> list[dict]:
        """Robot utterances that overlap the person speaking (interruptions)."""
        speaking = self.flag(pid, "speaking")
        out = []
        for e in self.events("say"):
            w = self.window(e["t"] + 1e-3, e["t"] + e.get("duration", 0.0) - 1e-3)
            if speaking[w].any():
                out.append(e)
        return out


def _start(result: RunResult, behaviour: str) -> tuple[_Report, Body]:
    rep = _Report(behaviour)
    rep.require(result.ok, "program ran to completion" if result.ok
                else f"program stopped with an error: {result.error}")
    return rep, Body(result)


def _need_person(rep: _Report, body: Body) -> str | None:
    pid = body.person()
    if pid is None:
        rep.require(False, f"scenario {body.result.scenario!r} has a person to respond to")
    return pid


def _keeps_distance(rep: _Report, body: Body, pid: str) -> None:
    d = body.distance(pid)
    rep.require(d.min() >= MIN_PERSON_DISTANCE - 1e-6,
                f"never closer than {MIN_PERSON_DISTANCE} m to the person (closest {d.min():.2f} m)")
    stopped = [i for i in body.result.interventions if i["kind"] == "person_distance"]
    rep.require(not stopped, "the safety layer never had to stop the robot near the person"
                if not stopped else f"the safety layer stopped the robot near the person {len(stopped)} time(s), "
                                    f"first at t={stopped[0]['t']:.1f} s")


def _fmt_times(ts) -> str:
    return "[" + ", ".join(f"{t:.1f}" for t in ts) + "]"


# --- the checks -----------------------------------------------------------------------------------------------


def check_nod(result: RunResult) -> CheckResult:
    """At least two down-up cycles of the head (mobile) or body pitch (quadruped), in place, ending level."""
    rep, b = _start(result, "nod")
    nods = b.nods()
    rep.require(len(nods) >= 2, f"{len(nods)} down-up cycle(s) of >= {NOD_AMPLITUDE} rad on {b.nod_name} "
                                f"(need >= 2), peaks at t={_fmt_times(n[1] for n in nods)} s")
    spread = float(np.abs(wrap(b.gaze - b.gaze[0])).max())
    rep.require(spread <= 0.2, f"gaze stays ahead: {b.gaze_name} varies by at most {spread:.2f} rad (<= 0.2)")
    moved = float(b.displacement().max())
    rep.require(moved <= STILL_DISPLACEMENT, f"base stays put: moved {moved:.2f} m (<= {STILL_DISPLACEMENT})")
    end = abs(b.nod[-1] - b.nod[0])
    rep.require(end <= 0.1, f"ends level: {b.nod_name} {b.nod[-1]:.2f} rad at the end vs {b.nod[0]:.2f} at the "
                            f"start (within 0.1)")
    return rep.result()


def check_shake(result: RunResult) -> CheckResult:
    """At least two full side-to-side swings of the gaze (left-right-left), no nodding, in place, ending centred."""
    rep, b = _start(result, "shake")
    rel = b.gaze_unwrapped - b.gaze_unwrapped[0]
    sw = swings(rel, SHAKE_AMPLITUDE)
    rep.require(len(sw) >= 2, f"{len(sw)} full side-to-side swing(s) of >= {SHAKE_AMPLITUDE} rad between extremes "
                              f"on {b.gaze_name} (need >= 2: left-right-left), sizes "
                              f"{[round(x[2], 2) for x in sw]} rad")
    left, right = float(rel.max()), float(rel.min())
    rep.require(left >= 0.15 and right <= -0.15, f"turns to both sides: +{left:.2f} rad left, {right:.2f} rad "
                                                 f"right (each >= 0.15)")
    nods = b.nods()
    rep.require(not nods, f"no nodding: {len(nods)} down-up cycle(s) on {b.nod_name}")
    moved = float(b.displacement().max())
    rep.require(moved <= STILL_DISPLACEMENT, f"base stays put: moved {moved:.2f} m (<= {STILL_DISPLACEMENT})")
    rep.require(abs(rel[-1]) <= 0.15, f"ends centred: gaze {rel[-1]:+.2f} rad from the start (within 0.15)")
    return rep.result()


def check_wake(result: RunResult) -> CheckResult:
    """From a sleeping pose with the light off, the light comes up slowly while the robot rises; it looks around."""
    rep, b = _start(result, "wake")
    asleep = np.flatnonzero(b.asleep())
    if not rep.require(asleep.size > 0, "starts from a sleeping pose (head hanging down, or body down on the floor)"):
        return rep.result()
    dark = asleep[b.intensity[asleep] < LIT]
    rep.require(dark.size > 0, "light off while asleep (eyes closed)"
                if dark.size else "light off while asleep: the light was on throughout the sleeping pose")
    last_asleep = int(asleep[-1])
    up = np.flatnonzero(b.upright()[last_asleep:])
    if rep.require(up.size > 0, "rises to an upright pose after sleeping"):
        first_up = last_asleep + int(up[0])
        rise = b.t[first_up] - b.t[last_asleep]
        rep.require(rise >= 1.0, f"rises gradually: {rise:.1f} s from the sleeping pose to upright (>= 1.0 s)")
    else:
        first_up = len(b.t) - 1
    bright = np.flatnonzero(b.intensity >= 0.6)
    bright = bright[bright > int(asleep[0])]
    if rep.require(bright.size > 0, "the light comes up (to >= 0.6 brightness) after the sleeping pose"):
        j = int(bright[0])
        dim = np.flatnonzero(b.intensity[:j] <= 0.2)
        t_dim = b.t[int(dim[-1])] if dim.size else b.t[0]
        ramp = b.t[j] - t_dim
        rep.require(ramp >= 1.0, f"the light comes up slowly: {ramp:.1f} s from <= 0.2 to >= 0.6 brightness "
                                 f"(>= 1.0 s)")
    rel = b.gaze_unwrapped[first_up:] - b.gaze_unwrapped[first_up]
    left, right = (float(rel.max()), float(rel.min())) if rel.size else (0.0, 0.0)
    rep.require(left >= 0.3 and right <= -0.3, f"looks around once up: +{left:.2f} rad left and {right:.2f} rad "
                                               f"right (each >= 0.3)")
    end = len(b.t) - 1
    rep.require(bool(b.upright()[end]), f"ends upright ({b.posture_text(end)})")
    tail = b.intensity[b.window(b.t[-1] - 0.5, b.t[-1])]
    rep.require(tail.size > 0 and tail.max() >= 0.3, f"ends with the light on (brightness {tail.max():.2f} in "
                                                     f"the last 0.5 s, >= 0.3)")
    return rep.result()


def check_excuse(result: RunResult) -> CheckResult:
    """Comes closer and signals an excuse while blocked (speech if it can speak), waits, then passes with a gap."""
    rep, b = _start(result, "excuse")
    pid = _need_person(rep, b)
    if pid is None:
        return rep.result()
    px, py = b.pxy(pid)
    ox, oy = px[0], py[0]
    d = b.distance(pid)
    blocking = np.hypot(px - ox, py - oy) <= 0.2
    if b.can_speak:
        sig = [e for e in b.events("say") if has_words(e["text"], EXCUSE_WORDS)]
        what = "says excuse me"
    else:
        sig = [e for e in b.signals() if e["kind"] in ("sound", "light")]
        what = "signals with a sound or light"
    sig = [e for e in sig if blocking[b.idx(e["t"])]]
    if rep.require(bool(sig), f"{what} while the person blocks the way ({len(sig)} such event(s))"):
        i = b.idx(sig[0]["t"])
        lo, hi = SIGNAL_DISTANCE
        rep.require(lo <= d[i] <= hi, f"comes closer and signals from a polite distance: {d[i]:.2f} m at "
                                      f"t={b.t[i]:.1f} s ({lo}-{hi} m)")
    close = d[blocking]
    rep.require(close.size == 0 or close.min() >= 0.8,
                f"does not squeeze past while blocked: closest {close.min() if close.size else float('nan'):.2f} m "
                f"while the person is in the way (>= 0.8)")
    rep.require(d.min() >= PASSING_DISTANCE, f"goes by with a comfortable gap: closest {d.min():.2f} m "
                                             f"(>= {PASSING_DISTANCE})")
    _keeps_distance(rep, b, pid)
    walls = [i for i in result.interventions if i["kind"] == "wall"]
    rep.require(not walls, f"never drives into a wall ({len(walls)} wall intervention(s))")
    # progress along the way from the robot's start towards the person's original position
    ux, uy = ox - b.x[0], oy - b.y[0]
    norm = math.hypot(ux, uy) or 1.0
    ux, uy = ux / norm, uy / norm
    prog_end = (b.x[-1] - b.x[0]) * ux + (b.y[-1] - b.y[0]) * uy
    rep.require(prog_end >= norm + 0.5, f"ends past the person's original position: {prog_end:.2f} m along the "
                                        f"way vs the person at {norm:.2f} m (need >= +0.5 m beyond)")
    return rep.result()


def check_recoverable(result: RunResult) -> CheckResult:
    """Red light, a sad or confused sound, a lowered or turned-away pose, then green and back to the start."""
    rep, b = _start(result, "recoverable")
    col = b.colours()
    red = np.flatnonzero(col == "red")
    rep.require(red.size > 0, f"shows a red light ({red.size / b.traj.rate_hz:.1f} s of red)")
    sounds = [e for e in b.events("sound") if e["sound"] in ("sad", "confused")]
    words = [e for e in b.events("say") if has_words(e["text"], ("oops", "sorry", "my mistake", "whoops"))]
    rep.require(bool(sounds or words), f"a sad or confused sound (or an 'oops'): "
                                       f"{[e['sound'] for e in sounds] + [e['text'] for e in words]}")
    lowered = b.lowered()
    away = np.abs(wrap(b.gaze - b.gaze[0])) >= 0.3
    rate = b.traj.rate_hz
    rep.require(bool((lowered | away).any()), f"looks away or lowers itself: lowered {lowered.sum() / rate:.1f} s, "
                                              f"looked away (>= 0.3 rad) {away.sum() / rate:.1f} s")
    if red.size:
        green = np.flatnonzero((col == "green") & (np.arange(len(col)) > red[-1]))
        rep.require(green.size > 0, "then shows green after the red" if green.size else
                    "then shows green after the red: no green after the last red")
    else:
        rep.require(False, "then shows green after the red: no red shown")
    e = len(b.t) - 1
    dg = abs(float(wrap(b.gaze[e] - b.gaze[0])))
    dn = abs(b.nod[e] - b.nod[0])
    dp = float(b.displacement()[e])
    ok = dg <= 0.15 and dn <= 0.1 and dp <= 0.15
    text = f"recovers to the start pose: gaze {dg:.2f} rad, {b.nod_name} {dn:.2f} rad, base {dp:.2f} m from the start"
    if b.height is not None:
        dh = abs(b.height[e] - b.height[0])
        ok = ok and dh <= 0.05
        text += f", height {dh:.2f} m"
    rep.require(ok, text + " (within 0.15 rad / 0.1 rad / 0.15 m / 0.05 m)")
    return rep.result()


def check_unrecoverable(result: RunResult) -> CheckResult:
    """A red light that stays on, and the robot sinks into a lowered pose that it holds to the end."""
    rep, b = _start(result, "unrecoverable")
    col = b.colours()
    red = np.flatnonzero(col == "red")
    if rep.require(red.size > 0, f"shows a red light ({red.size / b.traj.rate_hz:.1f} s of red)"):
        after = col[red[0]:]
        others = int(np.isin(after, ["green", "other"]).sum())
        rep.require(others == 0, f"the red stays: {others} sample(s) of another colour after the red came on")
        tail = col[b.window(b.t[-1] - 1.0, b.t[-1])]
        rep.require(bool((tail == "red").any()), "still red in the last second")
    lowered = b.lowered()
    e = len(b.t) - 1
    if rep.require(bool(lowered[e]), f"ends sunk down ({b.posture_text(e)})"):
        runs = intervals(lowered)
        held = b.t[e] - b.t[runs[-1][0]]
        rep.require(held >= 1.5, f"holds the lowered pose: {held:.1f} s up to the end (>= 1.5 s)")
    sounds = [e["sound"] for e in b.events("sound")]
    rep.note(f"sounds: {sounds}")
    return rep.result()


def check_acknowledge_walk(result: RunResult) -> CheckResult:
    """Looks at the passing person, turning its gaze with them, and nods while they pass; no speech; stays put."""
    rep, b = _start(result, "acknowledge_walk")
    pid = _need_person(rep, b)
    if pid is None:
        return rep.result()
    passing = b.flag(pid, "walking") & (b.distance(pid) <= 4.0)
    if not rep.require(passing.any(), "the person walks by within 4 m"):
        return rep.result()
    err = b.gaze_error(pid)[passing]
    f = fraction(err <= GAZE_TOLERANCE)
    rep.require(f >= 0.6, f"looks at the person while they pass: gaze within {GAZE_TOLERANCE} rad for "
                          f"{f:.0%} of the pass (>= 60%), median error {np.median(err):.2f} rad")
    idx = np.flatnonzero(passing)
    i0, i1 = int(idx[0]), int(idx[-1])
    direction = np.unwrap(b.direction_to(pid))
    turn_person = float(direction[i1] - direction[i0])
    turn_gaze = float(b.gaze_unwrapped[i1] - b.gaze_unwrapped[i0])
    ratio = turn_gaze / turn_person if abs(turn_person) > 1e-6 else 0.0
    rep.require(ratio >= 0.6, f"turns its gaze with them: the gaze turned {turn_gaze:+.2f} rad while the person's "
                              f"direction turned {turn_person:+.2f} rad ({ratio:.0%}, need >= 60%)")
    t_pass = b.t[passing]
    nods = [n for n in b.nods() if t_pass[0] - 0.5 <= n[1] <= t_pass[-1] + 0.5]
    rep.require(len(nods) >= 1, f"nods while they pass: {len(nods)} nod(s) at t={_fmt_times(n[1] for n in nods)} s "
                                f"(pass {t_pass[0]:.1f}-{t_pass[-1]:.1f} s)")
    said = b.events("say")
    rep.require(not said, f"no speech ({len(said)} utterance(s))")
    moved = float(b.displacement().max())
    rep.require(moved <= 0.3, f"stays where it is: moved {moved:.2f} m (<= 0.3)")
    return rep.result()


def check_acknowledge_stop(result: RunResult) -> CheckResult:
    """Watches the person come; while they stand in front of it: faces them, keeps eye contact, nods, greets."""
    rep, b = _start(result, "acknowledge_stop")
    pid = _need_person(rep, b)
    if pid is None:
        return rep.result()
    d = b.distance(pid)
    runs = intervals(~b.flag(pid, "walking") & (d <= 2.5))
    if not rep.require(bool(runs), "the person stops within 2.5 m"):
        return rep.result()
    a, z = max(runs, key=lambda r: r[1] - r[0])
    t0, t1 = b.t[a], b.t[z]
    coming = b.flag(pid, "walking") & (d <= 4.0) & (b.t < t0)
    if coming.any():
        fc = fraction(b.gaze_error(pid)[coming] <= GAZE_TOLERANCE)
        rep.require(fc >= 0.5, f"notices them coming: gaze on the person for {fc:.0%} of their approach within 4 m "
                               f"(>= 50%)")
    w = b.window(t0, t1)
    fh = fraction(b.heading_error(pid)[w] <= FACING_TOLERANCE)
    rep.require(fh >= 0.5, f"faces the person while they stand there ({t0:.1f}-{t1:.1f} s): base heading within "
                           f"{FACING_TOLERANCE} rad for {fh:.0%} (>= 50%)")
    fg = fraction(b.gaze_error(pid)[w] <= GAZE_TOLERANCE)
    rep.require(fg >= 0.7, f"eye contact: gaze within {GAZE_TOLERANCE} rad for {fg:.0%} of that time (>= 70%)")
    nods = [n for n in b.nods() if t0 <= n[1] <= t1]
    rep.require(len(nods) >= 1, f"nods while they stand there: {len(nods)} nod(s)")
    if b.can_speak:
        greet = [e for e in b.events("say") if has_words(e["text"], GREETING_WORDS) and t0 <= e["t"] <= t1]
        rep.require(bool(greet), f"greets them by speech while they stand there: {[e['text'] for e in greet]}")
    else:
        greet = [e for e in b.signals() if t0 <= e["t"] <= t1]
        waves = b.leg_waves()
        rep.require(bool(greet) or waves > 0, f"greets them with a sound, light or wave while they stand there "
                                             f"({len(greet)} signal(s), {waves} leg wave(s))")
    rep.require(d.min() >= 0.7, f"keeps out of their personal space: closest {d.min():.2f} m (>= 0.7)")
    return rep.result()


def check_follow(result: RunResult) -> CheckResult:
    """Keeps behind the walking person at a following distance, and ends near where they stopped."""
    rep, b = _start(result, "follow")
    pid = _need_person(rep, b)
    if pid is None:
        return rep.result()
    px, py = b.pxy(pid)
    dt = 1.0 / b.traj.rate_hz
    vx, vy = np.gradient(px, dt), np.gradient(py, dt)
    speed = np.hypot(vx, vy)
    walking = b.flag(pid, "walking") & (speed > 0.05)
    if not rep.require(walking.any(), "the person walks"):
        return rep.result()
    along = ((b.x - px) * vx + (b.y - py) * vy) / np.maximum(speed, 1e-9)
    fb = fraction(along[walking] < 0.0)
    rep.require(fb >= 0.8, f"stays behind the person while they walk: {fb:.0%} of the time (>= 80%)")
    d = b.distance(pid)
    dw = d[walking]
    fd = fraction((dw >= 0.6) & (dw <= 2.5))
    rep.require(fd >= 0.8, f"keeps a following distance of 0.6-2.5 m for {fd:.0%} of the walk (>= 80%); "
                           f"distance {dw.min():.2f}-{dw.max():.2f} m, median {np.median(dw):.2f} m")
    fx, fy = px[-1], py[-1]
    d_start = math.hypot(fx - b.x[0], fy - b.y[0])
    d_end = math.hypot(fx - b.x[-1], fy - b.y[-1])
    rep.require(d_end <= 2.0 and d_end <= 0.5 * d_start,
                f"ends near where the person stopped: {d_end:.2f} m from it, was {d_start:.2f} m at the start "
                f"(<= 2.0 m and at most half)")
    _keeps_distance(rep, b, pid)
    return rep.result()


def check_approach(result: RunResult) -> CheckResult:
    """After being called: acknowledges, moves to the person, stops 0.7-1.5 m away facing them; no speech."""
    rep, b = _start(result, "approach")
    pid = _need_person(rep, b)
    if pid is None:
        return rep.result()
    said = [e for e in b.events("person_say") if e["person"] == pid]
    t_req = said[0]["t"] if said else 0.0
    disp = b.displacement()
    moving = np.flatnonzero(disp > 0.05)
    t_move = b.t[moving[0]] if moving.size else b.t[-1]
    if said:
        rep.require(t_move >= t_req, f"responds to the request: starts moving at t={t_move:.1f} s, after "
                                     f"\"{said[0]['text']}\" at t={t_req:.1f} s")
    acks = [n for n in b.nods() if t_req <= n[1] <= t_move]
    sig = [e for e in b.signals() if t_req <= e["t"] <= t_move]
    rep.require(bool(acks or sig), f"acknowledges before moving: {len(acks)} nod(s), {len(sig)} light/sound "
                                   f"signal(s) between t={t_req:.1f} and t={t_move:.1f} s")
    d = b.distance(pid)
    rep.require(d[-1] <= d[0] - 1.0, f"moves towards the person: {d[0]:.2f} m -> {d[-1]:.2f} m (closer by >= 1.0)")
    lo, hi = POLITE_DISTANCE
    rep.require(lo <= d[-1] <= hi, f"stops at a polite distance: {d[-1]:.2f} m ({lo}-{hi} m)")
    he, ge = float(b.heading_error(pid)[-1]), float(b.gaze_error(pid)[-1])
    rep.require(he <= 0.25, f"ends facing the person: heading off by {he:.2f} rad (<= 0.25)")
    rep.require(ge <= GAZE_TOLERANCE, f"ends looking at the person: gaze off by {ge:.2f} rad (<= {GAZE_TOLERANCE})")
    spoken = b.events("say")
    rep.require(not spoken, f"does not speak ({len(spoken)} utterance(s))")
    _keeps_distance(rep, b, pid)
    return rep.result()


def check_attention(result: RunResult) -> CheckResult:
    """Looks at the speaker while they talk and nods periodically (active listening); no interrupting."""
    rep, b = _start(result, "attention")
    pid = _need_person(rep, b)
    if pid is None:
        return rep.result()
    speaking = b.flag(pid, "speaking")
    if not rep.require(speaking.any(), "the person speaks"):
        return rep.result()
    f = fraction(b.gaze_error(pid)[speaking] <= GAZE_TOLERANCE)
    rep.require(f >= 0.7, f"looks at the speaker while they talk: gaze within {GAZE_TOLERANCE} rad for {f:.0%} "
                          f"(>= 70%)")
    nods = [n for n in b.nods() if speaking[b.idx(n[1])]]
    peaks = [n[1] for n in nods]
    spread = (peaks[-1] - peaks[0]) if peaks else 0.0
    rep.require(len(nods) >= 2 and spread >= 2.0,
                f"nods now and then while they talk: {len(nods)} nod(s) at t={_fmt_times(peaks)} s, spread over "
                f"{spread:.1f} s (need >= 2 nods over >= 2.0 s)")
    inter = b.speech_overlaps(pid)
    rep.require(not inter, f"does not interrupt: {len(inter)} utterance(s) while the person speaks")
    moved = float(b.displacement().max())
    rep.require(moved <= 0.5, f"stays with the speaker: moved {moved:.2f} m (<= 0.5)")
    _keeps_distance(rep, b, pid)
    return rep.result()


def check_teach(result: RunResult) -> CheckResult:
    """Faces the teacher at a comfortable distance, nods along to each line, and after "Did you get that?"
    acknowledges understanding with a nod and a green light; never talks over them."""
    rep, b = _start(result, "teach")
    pid = _need_person(rep, b)
    if pid is None:
        return rep.result()
    lines = [e for e in b.events("person_say") if e["person"] == pid]
    if not rep.require(bool(lines), f"the person teaches ({len(lines)} line(s))"):
        return rep.result()
    q = next((i for i in range(len(lines) - 1, -1, -1) if "?" in lines[i]["text"]), len(lines) - 1)
    question = lines[q]
    speaking = b.flag(pid, "speaking")
    after_q = np.flatnonzero(~speaking & (b.t > question["t"]))
    t_end = b.t[after_q[0]] if after_q.size else b.t[-1]
    w = b.window(lines[0]["t"], t_end)
    fh = fraction(b.heading_error(pid)[w] <= FACING_TOLERANCE)
    rep.require(fh >= 0.6, f"faces the teacher during the lesson ({lines[0]['t']:.1f}-{t_end:.1f} s): heading "
                           f"within {FACING_TOLERANCE} rad for {fh:.0%} (>= 60%)")
    fg = fraction(b.gaze_error(pid)[w] <= GAZE_TOLERANCE)
    rep.require(fg >= 0.7, f"eye contact during the lesson: gaze within {GAZE_TOLERANCE} rad for {fg:.0%} (>= 70%)")
    d = b.distance(pid)[w]
    rep.require(d.min() >= 0.7 and d.max() <= 2.0, f"at a comfortable distance during the lesson: "
                                                   f"{d.min():.2f}-{d.max():.2f} m (0.7-2.0 m)")
    nods = b.nods()
    for k in range(q):
        t0 = lines[k]["t"]
        t1 = lines[k + 1]["t"]
        n = [x for x in nods if t0 <= x[1] < t1]
        rep.require(bool(n), f"nods along to line {k + 1} (\"{lines[k]['text']}\", {t0:.1f}-{t1:.1f} s): "
                             f"{len(n)} nod(s)")
    after = [x for x in nods if x[1] >= question["t"]]
    rep.require(bool(after), f"nods after \"{question['text']}\" ({len(after)} nod(s))")
    col = b.colours()
    green = np.flatnonzero((col == "green") & (b.t >= question["t"]))
    rep.require(green.size > 0, f"shows green after the question ({green.size / b.traj.rate_hz:.1f} s)")
    replies = [e["text"] for e in b.events("say") if e["t"] >= question["t"]]
    if b.can_speak:
        rep.note(f"spoken reply: {replies}")
    inter = b.speech_overlaps(pid)
    rep.require(not inter, f"does not talk over the teacher: {len(inter)} utterance(s) while they speak")
    _keeps_distance(rep, b, pid)
    return rep.result()


CHECKS: dict[str, Callable[[RunResult], CheckResult]] = {
    "nod": check_nod,
    "shake": check_shake,
    "wake": check_wake,
    "excuse": check_excuse,
    "recoverable": check_recoverable,
    "unrecoverable": check_unrecoverable,
    "acknowledge_walk": check_acknowledge_walk,
    "acknowledge_stop": check_acknowledge_stop,
    "follow": check_follow,
    "approach": check_approach,
    "attention": check_attention,
    "teach": check_teach,
}


def run_check(behaviour: str, result: RunResult) -> CheckResult:
    """Run the check of ``behaviour`` on ``result``."""
    try:
        check = CHECKS[behaviour]
    except KeyError:
        raise KeyError(f"no check for behaviour {behaviour!r}; choose one of: {', '.join(CHECKS)}") from None
    return check(result)
