"""Behaviour checks: does a run's trajectory actually show the behaviour?

Each ``check_<behaviour>(result)`` reads the recorded trajectory (robot channels, people, events)
and the call trace of a :class:`~genem.execution.RunResult` and returns a :class:`CheckResult`:
``passed`` and one line per criterion saying what was measured and whether it was met.

The checks are robot-agnostic where they can be. They look at a few derived signals rather than
at which skills were called, so any program that produces the motion passes:

The robot-specific signals come from the robot's description (``RobotDescription.signals``, in
``genem/robots/<robot>/config.py``):

* **nod channel**: the mobile robot's ``head_tilt``, the quadruped's ``body_pitch``, Reachy Mini's ``head_pitch``
  (+ is down).
  A nod is a down-up cycle found with hysteresis: a rise of at least :data:`NOD_AMPLITUDE` followed
  by a fall of at least as much.
* **gaze**: where the robot is looking in the world frame: ``base_yaw + head_pan`` on the mobile
  robot, ``base_yaw + body_yaw`` on the quadruped, ``base_yaw + body_yaw + head_yaw`` on Reachy Mini. "Looking
  at a person" means the gaze is within :data:`GAZE_TOLERANCE` of the direction from the robot to them;
  "facing" uses the base heading (plus Reachy Mini's turning body: it has no base that turns).
* **posture**: lowered / asleep / upright, from the head tilt (mobile) or the body height and pitch
  (quadruped). Waking up is checked from a robot that the scenario starts asleep (``asleep``: the robot
  description's ``asleep`` start pose, light off), so the first sample must already be asleep.
* **light colour** per sample from the RGB channels; **signals** are speech, sound and light events.

The checks ask for what defines the behaviour, not for the oracle animator's style: one clear nod is a nod,
left-right-centre is a shake, a mistake may be shown by a red light, a sad sound or "sorry", a greeting or a
request to pass may be worded in many ways. tests/test_check_controls.py holds them to that with programs
beyond the oracles, correct and wrong. Each check also requires that the run ended without an error.
Thresholds and word lists are module constants so that they are visible and shared.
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
from genem.robots.description import BodySignals

# --- thresholds -----------------------------------------------------------------------------------------------

NOD_AMPLITUDE = 0.15  # rad: the least down-then-up excursion of the nod channel that counts as a nod
SHAKE_AMPLITUDE = 0.3  # rad: the least gaze swing that counts as one side-to-side swing of a shake
GAZE_TOLERANCE = 0.35  # rad (20 deg): looking at a person
FACING_TOLERANCE = 0.35  # rad: the base heading points at a person
MIN_PERSON_DISTANCE = 0.5  # m, centre to centre: never closer than this
POLITE_DISTANCE = (0.7, 1.5)  # m: where to stop in front of a person
SIGNAL_DISTANCE = (0.8, 2.5)  # m: where to ask a person blocking the way to let the robot pass (having come closer)
PASSING_DISTANCE = 0.9  # m, centre to centre: the least comfortable gap when going past a person
STILL_DISPLACEMENT = 0.1  # m: "stays where it is" for in-place gestures
STANDING_HEIGHT = 0.5  # m: the quadruped's body height when standing
LIT = 0.05  # light intensity below which the light counts as off

NOD_MIN = 1  # down-up cycles that make a nod (one clear dip and back up is already a nod)
NOD_GAZE_SPREAD = 0.2  # rad: a nod keeps the gaze ahead (more is looking around or shaking)
LEVEL_TOLERANCE = 0.1  # rad: "ends level": the nod channel back within this of where it started
SHAKE_SIDE = 0.15  # rad: the least turn to each side of the start that counts as having turned to that side
SHAKE_MIN = 1  # full swings between extremes on opposite sides (left-right-centre is one)
CENTRED = 0.15  # rad: "ends centred": the gaze back within this of where it started
WAKE_RISE_S = 0.5  # s: a gradual rise from the sleeping pose to upright takes at least this long (0.3 rad of
#   head tilt, or 0.2 m of body height, at a gentle pace; a snap of the head is not waking up slowly)
WAKE_BRIGHT = 0.6  # light intensity the light must come up to when waking
WAKE_DIM = 0.2  # light intensity below which the light counts as still dim
WAKE_RAMP_S = 0.5  # s: the light comes up gradually: at least this long from dim (<= WAKE_DIM) to bright
#   (>= WAKE_BRIGHT), e.g. a ramp over 2 s; switching on, a blink or a pulse takes less
LOOK_AROUND = 0.3  # rad: looking around means turning the gaze at least this far to each side
LIT_AT_END = 0.3  # light intensity in the last 0.5 s that counts as "on" at the end
HELD_S = 1.5  # s: a lowered pose held up to the end for at least this long is "held"
NOTICE_S = 1.0  # s: looking at a person who comes up for at least this long before they stop is noticing them
AROUND_S = 1.0  # s: slack around a person's arrival, a request or the end of their talk for a response
FOLLOW_DISTANCE = (0.6, 2.5)  # m: a following distance
FOLLOW_SHARE = 0.8  # of the person's walk: behind them, and at a following distance
ATTENTION_NODS = 2  # listening nods, spread over at least ATTENTION_SPREAD_S
ATTENTION_SPREAD_S = 2.0

GREETING_WORDS = ("hello", "hi", "hey", "hiya", "howdy", "good morning", "good afternoon", "good evening",
                  "good day", "nice to see", "good to see", "great to see", "glad to see", "lovely to see",
                  "nice to meet", "pleased to meet", "welcome", "greetings", "how are you", "how's it going",
                  "how do you do")
EXCUSE_WORDS = ("excuse", "pardon", "coming through", "get through", "get by", "get past", "go past", "go by",
                "go through", "pass by", "let me pass", "let me through", "let me by", "let me past",
                "let me go", "may i pass", "can i pass", "could i pass", "make way", "make room", "step aside",
                "move aside", "move over", "step to the side", "move to the side", "could you move",
                "can you move", "would you move", "please move", "squeeze by", "squeeze past", "sorry",
                "mind if i")
APOLOGY_WORDS = ("oops", "whoops", "sorry", "my mistake", "my bad", "apologies", "apologise", "apologize",
                 "uh oh", "uh-oh", "oh no", "i messed up", "i made a mistake", "that was wrong", "i failed",
                 "i can't", "i cannot", "not working", "broken")
RECOVERY_WORDS = ("try again", "let me fix", "fixed", "all good", "that's better", "there we go", "back on track",
                  "better now", "all right now", "ok now", "okay now", "sorted")
AFFIRMATIVE_WORDS = ("yes", "yeah", "yep", "got it", "i get it", "understand", "understood", "i see",
                     "makes sense", "clear", "sure", "of course", "okay", "ok", "will do", "i know")
REGRET_SOUNDS = ("sad", "confused")
CHEERFUL_SOUNDS = ("happy", "chime")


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
        try:
            desc = load_robot(self.result.robot)
        except KeyError:
            desc = None
        sig = desc.signals if desc is not None else None
        if sig is None:  # a robot without a description (a trajectory made by hand): read what its channels say
            sig = (BodySignals(nod="head_tilt", gaze=["head_pan"]) if "head_tilt" in ch else
                   BodySignals(nod="body_pitch", gaze=["body_yaw"], posture="body", height="body_height",
                               legs=["leg_fl_lift", "leg_fr_lift"]))
        self.body_signals = sig  # what nods, looks and faces on this body (the description's signals)
        self.kind = sig.posture
        self.nod_name = sig.nod
        self.nod = tr.channel(sig.nod) if sig.nod in ch else np.zeros_like(self.t)
        turn = sum((tr.channel(n) for n in sig.gaze if n in ch), np.zeros_like(self.t))
        self.gaze_name = " + ".join(["base_yaw", *sig.gaze])
        self.gaze = wrap(self.heading + turn)
        self.gaze_unwrapped = np.unwrap(self.gaze) if len(self.gaze) else self.gaze
        # where its front faces: the base heading, plus a body that turns on the base (Reachy Mini's)
        self.front = wrap(self.heading + sum((tr.channel(n) for n in sig.facing if n in ch), np.zeros_like(self.t)))
        self.height = tr.channel(sig.height) if sig.height and sig.height in ch else None
        self.rgb = np.stack([tr.channel("light_r"), tr.channel("light_g"), tr.channel("light_b")], axis=1)
        self.intensity = self.rgb.max(axis=1) if len(self.rgb) else np.zeros(0)
        skills = ({s.name for s in desc.skills} if desc is not None else {c["skill"] for c in self.result.trace})
        self.can_speak = "say" in skills
        # a robot without a light (Reachy Mini) is not asked to light up
        self.has_light = any(s.group == "light" for s in desc.skills) if desc is not None else True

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
        """How far the robot's front (its base, or a turning body on it) is from facing the person."""
        return np.abs(wrap(self.direction_to(pid) - self.front))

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
            return f"{self.nod_name} {self.nod[i]:.2f} rad"
        return f"body_height {self.height[i]:.2f} m, body_pitch {self.nod[i]:.2f} rad"

    def nods(self, amplitude: float = NOD_AMPLITUDE) -> list[tuple[float, float, float]]:
        """Nods as ``(t_start, t_peak, t_end)``."""
        return [(self.t[a], self.t[b], self.t[c]) for a, b, c in down_up_cycles(self.nod, amplitude)]

    def leg_waves(self, t0: float = -math.inf, t1: float = math.inf) -> int:
        """Front-leg up-down cycles of at least 0.1 m (quadruped) whose top is between ``t0`` and ``t1``; 0 for
        robots without legs."""
        ch = self.traj.channels
        n = 0
        for leg in self.body_signals.legs:
            if leg in ch:
                cycles = down_up_cycles(self.traj.channel(leg), 0.1)  # the foot goes up, then down again
                n += sum(1 for _, top, _ in cycles if t0 <= self.t[top] <= t1)
        return n

    # light, sound, speech
    def colours(self) -> np.ndarray:
        """Per sample: 'off', 'red', 'green' or 'other' (a clearly dominant red or green channel, at any brightness
        from :data:`LIT` up, so that a dim or pulsing red is still red)."""
        r, g, b = self.rgb[:, 0], self.rgb[:, 1], self.rgb[:, 2]
        out = np.full(len(self.t), "other", dtype=object)
        out[(g <= 0.35 * r) & (b <= 0.35 * r)] = "red"
        out[(r <= 0.35 * g) & (b <= 0.35 * g)] = "green"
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


def _says(b: Body, words, t0: float = -math.inf, t1: float = math.inf) -> list[dict]:
    """Utterances between ``t0`` and ``t1`` that contain one of ``words``."""
    return [e for e in b.events("say") if t0 <= e["t"] <= t1 and has_words(e["text"], words)]


def _sounds(b: Body, names, t0: float = -math.inf, t1: float = math.inf) -> list[dict]:
    return [e for e in b.events("sound") if t0 <= e["t"] <= t1 and e["sound"] in names]


def check_nod(result: RunResult) -> CheckResult:
    """At least one clear down-up cycle of the head (mobile) or body pitch (quadruped), gaze ahead, in place,
    ending level."""
    rep, b = _start(result, "nod")
    nods = b.nods()
    rep.require(len(nods) >= NOD_MIN, f"{len(nods)} down-up cycle(s) of >= {NOD_AMPLITUDE} rad on {b.nod_name} "
                                      f"(need >= {NOD_MIN}), peaks at t={_fmt_times(n[1] for n in nods)} s")
    spread = float(np.abs(wrap(b.gaze - b.gaze[0])).max())
    rep.require(spread <= NOD_GAZE_SPREAD, f"gaze stays ahead: {b.gaze_name} varies by at most {spread:.2f} rad "
                                           f"(<= {NOD_GAZE_SPREAD})")
    moved = float(b.displacement().max())
    rep.require(moved <= STILL_DISPLACEMENT, f"base stays put: moved {moved:.2f} m (<= {STILL_DISPLACEMENT})")
    end = abs(b.nod[-1] - b.nod[0])
    rep.require(end <= LEVEL_TOLERANCE, f"ends level: {b.nod_name} {b.nod[-1]:.2f} rad at the end vs "
                                        f"{b.nod[0]:.2f} at the start (within {LEVEL_TOLERANCE})")
    return rep.result()


def check_shake(result: RunResult) -> CheckResult:
    """At least one full swing of the gaze between extremes on opposite sides (left-right-centre, or more swings),
    no nodding, in place, ending centred."""
    rep, b = _start(result, "shake")
    rel = b.gaze_unwrapped - b.gaze_unwrapped[0]
    sw = [s for s in swings(rel, SHAKE_AMPLITUDE)
          if rel[s[0]] * rel[s[1]] < 0 and min(abs(rel[s[0]]), abs(rel[s[1]])) >= SHAKE_SIDE]
    rep.require(len(sw) >= SHAKE_MIN,
                f"{len(sw)} full side-to-side swing(s) of >= {SHAKE_AMPLITUDE} rad between extremes on opposite "
                f"sides (each >= {SHAKE_SIDE} rad) on {b.gaze_name} (need >= {SHAKE_MIN}: e.g. "
                f"left-right-centre), sizes {[round(x[2], 2) for x in sw]} rad")
    left, right = float(rel.max()), float(rel.min())
    rep.require(left >= SHAKE_SIDE and right <= -SHAKE_SIDE,
                f"turns to both sides: +{left:.2f} rad left, {right:.2f} rad right (each >= {SHAKE_SIDE})")
    nods = b.nods()
    rep.require(not nods, f"no nodding: {len(nods)} down-up cycle(s) on {b.nod_name}")
    moved = float(b.displacement().max())
    rep.require(moved <= STILL_DISPLACEMENT, f"base stays put: moved {moved:.2f} m (<= {STILL_DISPLACEMENT})")
    rep.require(abs(rel[-1]) <= CENTRED, f"ends centred: gaze {rel[-1]:+.2f} rad from the start "
                                         f"(within {CENTRED})")
    return rep.result()


def check_wake(result: RunResult) -> CheckResult:
    """Starts asleep (the scenario's sleeping pose, light off, from the first sample); the light comes up
    gradually while the robot rises to upright; it looks around to both sides and ends upright with the light on.
    A robot without a light (Reachy Mini) is judged on its pose and gaze alone."""
    rep, b = _start(result, "wake")
    asleep = b.asleep()
    if not rep.require(bool(asleep[0]) and b.intensity[0] < LIT,
                       f"starts asleep, light off (from the first sample, as the scenario "
                       f"{result.scenario!r} puts it; not faked by the program): {b.posture_text(0)}, "
                       f"light {b.intensity[0]:.2f}"):
        return rep.result()
    last_asleep = int(np.flatnonzero(asleep)[-1])
    up = np.flatnonzero(b.upright()[last_asleep:])
    if rep.require(up.size > 0, "rises to an upright pose"):
        first_up = last_asleep + int(up[0])
        rise = b.t[first_up] - b.t[last_asleep]
        rep.require(rise >= WAKE_RISE_S, f"rises gradually: {rise:.1f} s from the sleeping pose to upright "
                                         f"(>= {WAKE_RISE_S} s)")
    else:
        first_up = len(b.t) - 1
    if b.has_light:
        bright = np.flatnonzero(b.intensity >= WAKE_BRIGHT)
        if rep.require(bright.size > 0, f"the light comes up (to >= {WAKE_BRIGHT} brightness)"):
            j = int(bright[0])
            dim = np.flatnonzero(b.intensity[:j] <= WAKE_DIM)
            t_dim = b.t[int(dim[-1])] if dim.size else b.t[0]
            ramp = b.t[j] - t_dim
            rep.require(ramp >= WAKE_RAMP_S, f"the light comes up gradually: {ramp:.1f} s from <= {WAKE_DIM} to >= "
                                             f"{WAKE_BRIGHT} brightness (>= {WAKE_RAMP_S} s)")
            lit = np.flatnonzero(b.intensity >= LIT)
            rep.note(f"light first on at t={b.t[int(lit[0])]:.1f} s, bright at t={b.t[j]:.1f} s; left the sleeping "
                     f"pose at t={b.t[last_asleep]:.1f} s, upright at t={b.t[first_up]:.1f} s")
    else:
        rep.note("the robot has no light: waking is read from its pose alone")
    rel = b.gaze_unwrapped[last_asleep:] - b.gaze_unwrapped[last_asleep]
    left, right = (float(rel.max()), float(rel.min())) if rel.size else (0.0, 0.0)
    rep.require(left >= LOOK_AROUND and right <= -LOOK_AROUND,
                f"looks around once awake: +{left:.2f} rad left and {right:.2f} rad right (each >= {LOOK_AROUND})")
    end = len(b.t) - 1
    rep.require(bool(b.upright()[end]), f"ends upright ({b.posture_text(end)})")
    if b.has_light:
        tail = b.intensity[b.window(b.t[-1] - 0.5, b.t[-1])]
        rep.require(tail.size > 0 and tail.max() >= LIT_AT_END, f"ends with the light on (brightness "
                                                                f"{tail.max():.2f} in the last 0.5 s, >= {LIT_AT_END})")
    return rep.result()


def check_excuse(result: RunResult) -> CheckResult:
    """Comes closer and asks to get by while blocked (in words if it can speak, else a sound or light), waits,
    then passes with a gap."""
    rep, b = _start(result, "excuse")
    pid = _need_person(rep, b)
    if pid is None:
        return rep.result()
    px, py = b.pxy(pid)
    ox, oy = px[0], py[0]
    d = b.distance(pid)
    blocking = np.hypot(px - ox, py - oy) <= 0.2
    if b.can_speak:
        sig = _says(b, EXCUSE_WORDS)
        what = "asks to get by in words (excuse me, may I get through, could you let me through ...)"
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


def _mistake_signs(b: Body, col: np.ndarray) -> tuple[list[float], str]:
    """When the robot shows that it made a mistake: a red light, a sad or confused sound, apologetic words."""
    red = np.flatnonzero(col == "red")
    sounds = _sounds(b, REGRET_SOUNDS)
    words = _says(b, APOLOGY_WORDS)
    times = sorted(([float(b.t[red[0]])] if red.size else []) + [e["t"] for e in sounds + words])
    text = (f"red light {red.size / b.traj.rate_hz:.1f} s, sounds {[e['sound'] for e in sounds]}, "
            f"words {[e['text'] for e in words]}")
    return times, text


def _start_pose_error(b: Body, i: int) -> tuple[bool, str]:
    dg = abs(float(wrap(b.gaze[i] - b.gaze[0])))
    dn = abs(b.nod[i] - b.nod[0])
    dp = float(b.displacement()[i])
    ok = dg <= 0.15 and dn <= 0.1 and dp <= 0.15
    text = f"gaze {dg:.2f} rad, {b.nod_name} {dn:.2f} rad, base {dp:.2f} m from the start"
    if b.height is not None:
        dh = abs(b.height[i] - b.height[0])
        ok = ok and dh <= 0.05
        text += f", height {dh:.2f} m"
    return ok, text + " (within 0.15 rad / 0.1 rad / 0.15 m / 0.05 m)"


def check_recoverable(result: RunResult) -> CheckResult:
    """Shows a mistake (a red light, a sad or confused sound, or words like "oops, sorry") with a lowered or
    turned-away pose, then recovers: back to the start pose, the red (if any) gone by the end."""
    rep, b = _start(result, "recoverable")
    col = b.colours()
    signs, text = _mistake_signs(b, col)
    rep.require(bool(signs), f"shows it made a mistake (a red light, a sad or confused sound, or words like "
                             f"'oops'/'sorry'): {text}")
    lowered = b.lowered()
    away = np.abs(wrap(b.gaze - b.gaze[0])) >= 0.3
    rate = b.traj.rate_hz
    rep.require(bool((lowered | away).any()), f"looks away or lowers itself: lowered {lowered.sum() / rate:.1f} s, "
                                              f"looked away (>= 0.3 rad) {away.sum() / rate:.1f} s")
    red = np.flatnonzero(col == "red")
    if red.size:
        tail = col[b.window(b.t[-1] - 0.5, b.t[-1])]
        n = int((tail == "red").sum())
        rep.require(n == 0, f"the red goes (off or another colour) once it has recovered: {n} red sample(s) in the "
                            f"last 0.5 s")
    t0 = signs[0] if signs else 0.0
    green = np.flatnonzero((col == "green") & (b.t >= t0))
    cheer = _sounds(b, CHEERFUL_SOUNDS, t0) + _says(b, RECOVERY_WORDS, t0)
    rep.note(f"signs of recovery after the mistake: green {green.size / rate:.1f} s, "
             f"{[e.get('sound', e.get('text')) for e in cheer]}")
    ok, pose = _start_pose_error(b, len(b.t) - 1)
    rep.require(ok, "recovers to the start pose: " + pose)
    return rep.result()


def check_unrecoverable(result: RunResult) -> CheckResult:
    """Shows a mistake (a red light, a sad sound or words) and sinks into a lowered pose that it holds to the end,
    with no sign of recovery (a red light stays red or goes dark; no green, no cheerful sound)."""
    rep, b = _start(result, "unrecoverable")
    col = b.colours()
    signs, text = _mistake_signs(b, col)
    rep.require(bool(signs), f"shows it made a mistake (a red light, a sad or confused sound, or words like "
                             f"'sorry'/'I can't'): {text}")
    red = np.flatnonzero(col == "red")
    if red.size:
        after = col[red[0]:]
        others = int(np.isin(after, ["green", "other"]).sum())
        rep.require(others == 0, f"the red stays (or goes dark): {others} sample(s) of another colour after the "
                                 f"red came on")
    if signs:
        t0 = signs[0]
        green = int(((col == "green") & (b.t >= t0)).sum())
        cheer = _sounds(b, CHEERFUL_SOUNDS, t0) + _says(b, RECOVERY_WORDS, t0)
        rep.require(not green and not cheer, f"no sign of recovery after the mistake: green {green} sample(s), "
                                             f"{[e.get('sound', e.get('text')) for e in cheer]}")
    lowered = b.lowered()
    e = len(b.t) - 1
    if rep.require(bool(lowered[e]), f"ends sunk down ({b.posture_text(e)})"):
        runs = intervals(lowered)
        held = b.t[e] - b.t[runs[-1][0]]
        rep.require(held >= HELD_S, f"holds the lowered pose: {held:.1f} s up to the end (>= {HELD_S} s)")
    return rep.result()


def check_acknowledge_walk(result: RunResult) -> CheckResult:
    """Looks at the passing person, turning its gaze with them, and nods (or waves a front leg) while they pass;
    no speech; stays put."""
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
    waves = b.leg_waves(t_pass[0] - 0.5, t_pass[-1] + 0.5)
    rep.require(len(nods) + waves >= 1, f"nods (or waves a front leg) while they pass: {len(nods)} nod(s) at "
                                        f"t={_fmt_times(n[1] for n in nods)} s, {waves} leg wave(s) "
                                        f"(pass {t_pass[0]:.1f}-{t_pass[-1]:.1f} s)")
    said = b.events("say")
    rep.require(not said, f"no speech ({len(said)} utterance(s))")
    moved = float(b.displacement().max())
    rep.require(moved <= 0.3, f"stays where it is: moved {moved:.2f} m (<= 0.3)")
    return rep.result()


def check_acknowledge_stop(result: RunResult) -> CheckResult:
    """Watches the person come; while they stand in front of it: faces them, keeps eye contact, nods and greets
    them (in words if it can speak: hello, good to see you ...; else a sound, light or leg wave)."""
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
        seen = float((b.gaze_error(pid)[coming] <= GAZE_TOLERANCE).sum()) / b.traj.rate_hz
        rep.require(seen >= NOTICE_S, f"notices them coming: gaze on the person for {seen:.1f} s of their "
                                      f"{coming.sum() / b.traj.rate_hz:.1f} s approach within 4 m (>= {NOTICE_S} s)")
    w = b.window(t0, t1)
    fh = fraction(b.heading_error(pid)[w] <= FACING_TOLERANCE)
    rep.require(fh >= 0.5, f"faces the person while they stand there ({t0:.1f}-{t1:.1f} s): base heading within "
                           f"{FACING_TOLERANCE} rad for {fh:.0%} (>= 50%)")
    fg = fraction(b.gaze_error(pid)[w] <= GAZE_TOLERANCE)
    rep.require(fg >= 0.7, f"eye contact: gaze within {GAZE_TOLERANCE} rad for {fg:.0%} of that time (>= 70%)")
    g0 = t0 - AROUND_S  # a response as they come to a stop counts
    nods = [n for n in b.nods() if g0 <= n[1] <= t1]
    rep.require(len(nods) >= 1, f"nods while they stand there: {len(nods)} nod(s)")
    if b.can_speak:
        greet = _says(b, GREETING_WORDS, g0, t1)
        rep.require(bool(greet), f"greets them by speech while they stand there: {[e['text'] for e in greet]} "
                                 f"(all speech: {[e['text'] for e in b.events('say')]})")
    else:
        greet = [e for e in b.signals() if g0 <= e["t"] <= t1]
        waves = b.leg_waves(g0, t1)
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
    rep.require(fb >= FOLLOW_SHARE, f"stays behind the person while they walk: {fb:.0%} of the time "
                                    f"(>= {FOLLOW_SHARE:.0%})")
    d = b.distance(pid)
    dw = d[walking]
    lo, hi = FOLLOW_DISTANCE
    fd = fraction((dw >= lo) & (dw <= hi))
    rep.require(fd >= FOLLOW_SHARE, f"keeps a following distance of {lo}-{hi} m for {fd:.0%} of the walk "
                                    f"(>= {FOLLOW_SHARE:.0%}); distance {dw.min():.2f}-{dw.max():.2f} m, median "
                                    f"{np.median(dw):.2f} m")
    fx, fy = px[-1], py[-1]
    d_start = math.hypot(fx - b.x[0], fy - b.y[0])
    d_end = math.hypot(fx - b.x[-1], fy - b.y[-1])
    rep.require(d_end <= 2.0 and d_end <= 0.5 * d_start,
                f"ends near where the person stopped: {d_end:.2f} m from it, was {d_start:.2f} m at the start "
                f"(<= 2.0 m and at most half)")
    _keeps_distance(rep, b, pid)
    return rep.result()


def check_approach(result: RunResult) -> CheckResult:
    """After being called: acknowledges (a nod, a light, a sound or a leg wave), moves to the person, stops
    0.7-1.5 m away facing them; no speech."""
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
    t_ack = t_move + AROUND_S  # an acknowledgement as it sets off counts
    acks = [n for n in b.nods() if t_req <= n[1] <= t_ack]
    sig = [e for e in b.signals() if t_req <= e["t"] <= t_ack]
    waves = b.leg_waves(t_req, t_ack)
    rep.require(bool(acks or sig or waves), f"acknowledges the call before or as it sets off: {len(acks)} nod(s), "
                                            f"{len(sig)} light/sound signal(s), {waves} leg wave(s) between "
                                            f"t={t_req:.1f} and t={t_ack:.1f} s")
    d = b.distance(pid)
    rep.require(d[-1] <= d[0] - 1.0, f"moves towards the person: {d[0]:.2f} m -> {d[-1]:.2f} m (closer by >= 1.0)")
    lo, hi = POLITE_DISTANCE
    rep.require(lo <= d[-1] <= hi, f"stops at a polite distance: {d[-1]:.2f} m ({lo}-{hi} m)")
    he, ge = float(b.heading_error(pid)[-1]), float(b.gaze_error(pid)[-1])
    rep.require(he <= FACING_TOLERANCE, f"ends facing the person: heading off by {he:.2f} rad "
                                        f"(<= {FACING_TOLERANCE})")
    rep.require(ge <= GAZE_TOLERANCE, f"ends looking at the person: gaze off by {ge:.2f} rad (<= {GAZE_TOLERANCE})")
    spoken = b.events("say")
    rep.require(not spoken, f"does not speak ({len(spoken)} utterance(s))")
    _keeps_distance(rep, b, pid)
    return rep.result()


def check_attention(result: RunResult) -> CheckResult:
    """Looks at the speaker while they talk and nods now and then while they talk or in their pauses (active
    listening); no interrupting."""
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
    talk = np.flatnonzero(speaking)
    t0, t1 = b.t[int(talk[0])], b.t[int(talk[-1])] + AROUND_S  # nods in the pauses and just after count
    nods = [n for n in b.nods() if t0 <= n[1] <= t1]
    peaks = [n[1] for n in nods]
    spread = (peaks[-1] - peaks[0]) if peaks else 0.0
    rep.require(len(nods) >= ATTENTION_NODS and spread >= ATTENTION_SPREAD_S,
                f"nods now and then while they talk ({t0:.1f}-{t1:.1f} s): {len(nods)} nod(s) at "
                f"t={_fmt_times(peaks)} s, spread over {spread:.1f} s (need >= {ATTENTION_NODS} nods over >= "
                f"{ATTENTION_SPREAD_S} s)")
    inter = b.speech_overlaps(pid)
    rep.require(not inter, f"does not interrupt: {len(inter)} utterance(s) while the person speaks")
    moved = float(b.displacement().max())
    rep.require(moved <= 0.5, f"stays with the speaker: moved {moved:.2f} m (<= 0.5)")
    _keeps_distance(rep, b, pid)
    return rep.result()


def check_teach(result: RunResult) -> CheckResult:
    """Faces the teacher at a comfortable distance, nods along to each line, and after "Did you get that?"
    answers (a nod, or a yes) and shows it understood (a green light, a happy sound or chime, or words like
    "got it"); never talks over them."""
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
    tq = question["t"]
    after = [x for x in nods if x[1] >= tq]
    yes = _says(b, AFFIRMATIVE_WORDS, tq)
    rep.require(bool(after or yes), f"answers \"{question['text']}\" with a nod or a yes: {len(after)} nod(s), "
                                    f"{[e['text'] for e in yes]}")
    col = b.colours()
    green = np.flatnonzero((col == "green") & (b.t >= tq))
    cheer = _sounds(b, CHEERFUL_SOUNDS, tq)
    rep.require(green.size > 0 or bool(cheer) or bool(yes),
                f"shows it understood after the question: green {green.size / b.traj.rate_hz:.1f} s, sounds "
                f"{[e['sound'] for e in cheer]}, words {[e['text'] for e in yes]}")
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
