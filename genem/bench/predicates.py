"""Trajectory predicates: small, robot-agnostic facts about a run that a case of a suite can require.

A case of the ``generalize`` suite (``genem/bench/generalize/*.toml``) lists what any correct program must
show, e.g. ``{is = "light_flashes", color = "yellow", count = 2}``. Each predicate reads only the recorded
trajectory, events and safety interventions (through :class:`genem.bench.checks.Body`), never which skills
were called, so any program that produces the behaviour passes; each returns whether it held and a line
saying what was measured.

Markers (for ``before`` and ``after_person``) name the first moment something happened: ``nod``, ``shake``,
``say`` (or ``say:WORDS``), ``sound`` (or ``sound:KIND``), ``light`` (or ``light:COLOUR``), ``move``, ``turn``,
``head`` (the head, or the quadruped's body, starts to move), ``leg_wave``.
"""

from __future__ import annotations

import inspect
import math
import re
from typing import Callable

import numpy as np

from genem.bench.checks import (LIT, NOD_AMPLITUDE, SHAKE_AMPLITUDE, Body, CheckResult, GAZE_TOLERANCE,
                                MIN_PERSON_DISTANCE, down_up_cycles, intervals, swings)
from genem.execution.runner import RunResult
from genem.robots.common import COLORS

Verdict = tuple[bool, str]
PREDICATES: dict[str, Callable[..., Verdict]] = {}

MOVE_THRESHOLD = 0.05  # m: the base has started to move
TURN_THRESHOLD = 0.1  # rad: the base has started to turn
HEAD_THRESHOLD = 0.05  # rad: the head (quadruped: body pose) has started to move
COLOUR_MATCH = 0.97  # cosine similarity of a light sample's RGB to a named colour's RGB


def predicate(fn: Callable[..., Verdict]) -> Callable[..., Verdict]:
    PREDICATES[fn.__name__] = fn
    return fn


# --- shared readings ------------------------------------------------------------------------------------------


def _norm(text: str) -> str:
    return " ".join(re.findall(r"[a-z0-9']+", text.lower().replace("\u2019", "'")))


def _contains(text: str, phrase: str) -> bool:
    return f" {_norm(phrase)} " in f" {_norm(text)} "


def colour_names(b: Body) -> np.ndarray:
    """Per sample: the named colour (genem.robots.common.COLORS) the light shows, or 'off' / 'other'."""
    names = list(COLORS)
    ref = np.array([COLORS[n] for n in names], dtype=float)
    ref /= np.linalg.norm(ref, axis=1, keepdims=True)
    rgb = b.rgb
    norm = np.linalg.norm(rgb, axis=1)
    sim = (rgb @ ref.T) / np.maximum(norm, 1e-9)[:, None]
    best = sim.argmax(axis=1)
    out = np.array([names[i] for i in best], dtype=object)
    out[sim.max(axis=1) < COLOUR_MATCH] = "other"
    out[b.intensity < LIT] = "off"
    return out


def _turn_channel(b: Body) -> np.ndarray:
    """How far the gaze is turned from the base heading (the robot's gaze channels, summed)."""
    ch = b.traj.channels
    return sum((b.traj.channel(n) for n in b.body_signals.gaze if n in ch), np.zeros_like(b.t))


def _yaw(b: Body) -> np.ndarray:
    return np.unwrap(b.heading) - b.heading[0]


def _forward(b: Body) -> np.ndarray:
    """Signed displacement along the starting heading (+ forward)."""
    return _start_frame(b)[0]


def _person(b: Body) -> str | None:
    return b.person()


def marker_time(b: Body, marker: str) -> float | None:
    """The first time ``marker`` happened in the run (see the module docstring), or None."""
    kind, _, arg = marker.partition(":")
    if kind in ("nod", "leg_wave"):  # when the first nod or wave begins, not the rest before it
        onsets = _cycle_onsets(b, kind)
        return onsets[0] if onsets else None
    if kind == "shake":
        rel = b.gaze_unwrapped - b.gaze_unwrapped[0]
        sw = swings(rel, SHAKE_AMPLITUDE)
        return _motion_onset(b, rel, 0) if sw else None
    if kind == "say":
        said = [e for e in b.events("say") if not arg or _contains(e["text"], arg)]
        return said[0]["t"] if said else None
    if kind == "sound":
        sounds = [e for e in b.events("sound") if not arg or e["sound"] == arg]
        return sounds[0]["t"] if sounds else None
    if kind == "light":  # the call's event time: the recorded light shows it from the next tick on
        lit = [e for e in b.events("light") if e.get("pattern") != "off" and e.get("brightness", 0) > 0
               and (not arg or e.get("color") == arg)]
        return lit[0]["t"] if lit else None
    if kind == "move":
        moved = np.flatnonzero(b.displacement() > MOVE_THRESHOLD)
        return float(b.t[moved[0]]) if moved.size else None
    if kind == "turn":
        turned = np.flatnonzero(np.abs(_yaw(b)) > TURN_THRESHOLD)
        return float(b.t[turned[0]]) if turned.size else None
    if kind == "head":
        dev = np.maximum(np.abs(b.nod - b.nod[0]), np.abs(_turn_channel(b) - _turn_channel(b)[0]))
        moved = np.flatnonzero(dev > HEAD_THRESHOLD)
        return float(b.t[moved[0]]) if moved.size else None
    raise ValueError(f"unknown marker {marker!r}")


def _motion_onset(b: Body, signal: np.ndarray, start: int, threshold: float = 0.02) -> float:
    """When ``signal`` first moves away (by ``threshold``) from its value at ``start``: the motion's onset, not
    the rest before it."""
    moved = np.flatnonzero(np.abs(signal[start:] - signal[start]) > threshold)
    return float(b.t[start + int(moved[0])]) if moved.size else float(b.t[start])


MARKERS = ("nod", "shake", "say", "sound", "light", "move", "turn", "head", "leg_wave")


def _count_ok(n: int, count: int | None, min: int | None, max: int | None) -> tuple[bool, str]:
    if count is not None:
        return n == count, f"exactly {count}"
    lo = 1 if min is None else min
    ok = n >= lo and (max is None or n <= max)
    return ok, f">= {lo}" + (f" and <= {max}" if max is not None else "")


# --- head and body gestures --------------------------------------------------------------------------------------


@predicate
def nods(b: Body, count: int | None = None, min: int | None = None, max: int | None = None) -> Verdict:
    """Down-up cycles of the head tilt (quadruped: body pitch)."""
    n = len(b.nods())
    ok, want = _count_ok(n, count, min, max)
    return ok, f"{n} nod(s) of >= {NOD_AMPLITUDE} rad on {b.nod_name} (want {want})"


@predicate
def shakes(b: Body, min: int = 1) -> Verdict:
    """Side-to-side swings of the gaze (head pan, or body yaw, plus base heading) to both sides."""
    rel = b.gaze_unwrapped - b.gaze_unwrapped[0]
    sw = swings(rel, SHAKE_AMPLITUDE)
    both = rel.max() >= 0.15 and rel.min() <= -0.15
    return len(sw) >= min and both, f"{len(sw)} side-to-side swing(s) of >= {SHAKE_AMPLITUDE} rad (want >= {min}), " \
                                    f"left {rel.max():+.2f} / right {rel.min():+.2f} rad"


@predicate
def head_still(b: Body, max_deg: float = 3.0) -> Verdict:
    """The head (quadruped: the body's pitch and yaw) never moves by more than ``max_deg``."""
    turn = _turn_channel(b)
    dev = float(max(np.ptp(b.nod), np.ptp(turn)))
    return dev <= math.radians(max_deg), f"head/body-pose range {math.degrees(dev):.1f} deg (want <= {max_deg})"


@predicate
def looks(b: Body, side: str, min_deg: float = 20.0) -> Verdict:
    """The gaze turns to ``side`` (left, right, up, down) by at least ``min_deg`` at some moment."""
    if side in ("left", "right"):
        rel = b.gaze_unwrapped - b.gaze_unwrapped[0]
        reach = float(rel.max() if side == "left" else -rel.min())
    elif side in ("up", "down"):
        rel = b.nod - b.nod[0]  # + is down
        reach = float(rel.max() if side == "down" else -rel.min())
    else:
        raise ValueError(f"looks: side must be left, right, up or down, not {side!r}")
    return reach >= math.radians(min_deg), f"looked {side} by {math.degrees(reach):.0f} deg (want >= {min_deg})"


@predicate
def leg_waves(b: Body, count: int | None = None, min: int | None = None, max: int | None = None) -> Verdict:
    """Up-down cycles of a front leg (quadruped)."""
    n = b.leg_waves()
    ok, want = _count_ok(n, count, min, max)
    return ok, f"{n} front-leg wave(s) (want {want})"


@predicate
def posture_end(b: Body, pose: str) -> Verdict:
    """The pose at the end: upright, lowered (head down / body low or pitched), sit or lie (quadruped)."""
    e = len(b.t) - 1
    if pose == "upright":
        ok = bool(b.upright()[e])
    elif pose == "lowered":
        ok = bool(b.lowered()[e])
    elif pose in ("sit", "lie"):
        if b.height is None:
            return False, f"this robot cannot {pose}"
        ok = b.height[e] <= (0.2 if pose == "lie" else 0.38)
    else:
        raise ValueError(f"posture_end: pose must be upright, lowered, sit or lie, not {pose!r}")
    return ok, f"ends {pose}: {b.posture_text(e)}"


# --- the base ------------------------------------------------------------------------------------------------------


@predicate
def turns(b: Body, angle_deg: float, tol_deg: float = 20.0) -> Verdict:
    """The base ends turned by ``angle_deg`` from its start heading (+ is left), within ``tol_deg``."""
    net = math.degrees(float(_yaw(b)[-1]))
    return abs(net - angle_deg) <= tol_deg, f"base turned {net:+.0f} deg (want {angle_deg:+.0f} +- {tol_deg})"


@predicate
def moves(b: Body, distance: float, tol: float = 0.25) -> Verdict:
    """The base ends ``distance`` m along its starting heading (negative: backwards), within ``tol``."""
    f = float(_forward(b)[-1])
    return abs(f - distance) <= tol, f"ended {f:+.2f} m along the start heading (want {distance:+.2f} +- {tol})"


@predicate
def stays_put(b: Body, max_m: float = 0.1, max_turn_deg: float = 10.0) -> Verdict:
    """The base neither drives away nor turns."""
    moved = float(b.displacement().max())
    turned = math.degrees(float(np.abs(_yaw(b)).max()))
    return moved <= max_m and turned <= max_turn_deg, \
        f"base moved {moved:.2f} m (<= {max_m}) and turned {turned:.0f} deg (<= {max_turn_deg})"


# --- light ---------------------------------------------------------------------------------------------------------


@predicate
def light(b: Body, color: str, min_s: float = 0.2, min_brightness: float = 0.0,
          max_brightness: float = 1.0) -> Verdict:
    """The light shows ``color`` for at least ``min_s`` seconds (with its peak brightness in the range)."""
    _known(color)
    mask = colour_names(b) == color
    secs = mask.sum() / b.traj.rate_hz
    peak = float(b.intensity[mask].max()) if mask.any() else 0.0
    ok = secs >= min_s and (not mask.any() or min_brightness - 1e-6 <= peak <= max_brightness + 1e-6)
    return ok, f"{color} light for {secs:.1f} s (want >= {min_s}), peak brightness {peak:.2f} " \
               f"(want {min_brightness:.2f}-{max_brightness:.2f})"


@predicate
def light_flashes(b: Body, color: str | None = None, count: int | None = None, min: int | None = None,
                  max: int | None = None) -> Verdict:
    """Separate flashes of the light (of ``color``, if given): runs of it with something else in between."""
    col = colour_names(b)
    mask = (col == color) if color else (col != "off")
    if color:
        _known(color)
    n = len(intervals(mask))
    ok, want = _count_ok(n, count, min, max)
    return ok, f"{n} flash(es) of {color or 'light'} (want {want})"


@predicate
def light_duration(b: Body, color: str, seconds: float, tol: float = 0.6) -> Verdict:
    """The light shows ``color`` for about ``seconds`` in one go (its longest run), within ``tol``."""
    _known(color)
    runs = intervals(colour_names(b) == color)
    longest = max(((z - a + 1) / b.traj.rate_hz for a, z in runs), default=0.0)
    return abs(longest - seconds) <= tol, f"longest {color} run {longest:.1f} s (want {seconds} +- {tol})"


@predicate
def no_light(b: Body) -> Verdict:
    """The light never comes on."""
    on = float((b.intensity >= LIT).sum() / b.traj.rate_hz)
    return on == 0.0, f"light on for {on:.1f} s (want none)"


def _known(color: str) -> None:
    if color not in COLORS:
        raise ValueError(f"unknown colour {color!r}; choose one of: {', '.join(COLORS)}")


# --- speech and sound ------------------------------------------------------------------------------------------------


@predicate
def says(b: Body, text: str | None = None, any_of: list[str] | None = None, count: int | None = None,
         min: int | None = None, max: int | None = None) -> Verdict:
    """Utterances containing the phrase ``text`` (or one of ``any_of``), case and punctuation aside."""
    phrases = [text] if text else list(any_of or [])
    said = [e["text"] for e in b.events("say")]
    hits = [s for s in said if not phrases or any(_contains(s, p) for p in phrases)]
    ok, want = _count_ok(len(hits), count, min, max)
    return ok, f"{len(hits)} utterance(s) with {phrases or 'anything'} (want {want}); said {said}"


@predicate
def no_speech(b: Body) -> Verdict:
    """The robot never speaks."""
    said = [e["text"] for e in b.events("say")]
    return not said, f"{len(said)} utterance(s) (want none): {said}"


@predicate
def sound(b: Body, kinds: list[str] | None = None, count: int | None = None, min: int | None = None,
          max: int | None = None) -> Verdict:
    """Non-verbal sounds (of ``kinds``, if given)."""
    played = [e["sound"] for e in b.events("sound")]
    hits = [s for s in played if not kinds or s in kinds]
    ok, want = _count_ok(len(hits), count, min, max)
    return ok, f"{len(hits)} sound(s) of {kinds or 'any kind'} (want {want}); played {played}"


@predicate
def no_sound(b: Body) -> Verdict:
    """The robot never plays a sound."""
    played = [e["sound"] for e in b.events("sound")]
    return not played, f"{len(played)} sound(s) (want none): {played}"


@predicate
def silent(b: Body) -> Verdict:
    """Neither speech nor sounds."""
    n = len(b.events("say")) + len(b.events("sound"))
    return n == 0, f"{n} utterance(s) and sound(s) (want none)"


# --- people ------------------------------------------------------------------------------------------------------------


def _pid(b: Body) -> str:
    pid = _person(b)
    if pid is None:
        raise ValueError(f"scenario {b.result.scenario!r} has no person")
    return pid


@predicate
def looks_at_person(b: Body, min_fraction: float = 0.6, when: str = "always") -> Verdict:
    """The gaze is on the person for ``min_fraction`` of the time: ``always``, while they ``speak``, while they
    are ``near`` (within 3 m), or at the ``end``."""
    pid = _pid(b)
    err = b.gaze_error(pid)
    if when == "always":
        mask = np.ones_like(err, dtype=bool)
    elif when == "speak":
        mask = b.flag(pid, "speaking")
    elif when == "near":
        mask = b.distance(pid) <= 3.0
    elif when == "end":
        mask = b.window(b.t[-1] - 0.5, b.t[-1])
    else:
        raise ValueError(f"looks_at_person: when must be always, speak, near or end, not {when!r}")
    if not mask.any():
        return False, f"no moment matches when={when!r}"
    f = float((err[mask] <= GAZE_TOLERANCE).mean())
    return f >= min_fraction, f"gaze on the person {f:.0%} of the time ({when}; want >= {min_fraction:.0%})"


@predicate
def faces_person_at_end(b: Body, tol_deg: float = 20.0) -> Verdict:
    """The base heading points at the person at the end."""
    err = math.degrees(float(b.heading_error(_pid(b))[-1]))
    return err <= tol_deg, f"heading {err:.0f} deg off the person at the end (want <= {tol_deg})"


@predicate
def ends_near_person(b: Body, min: float = 0.7, max: float = 1.5) -> Verdict:
    """The distance to the person at the end is in [min, max] m."""
    d = float(b.distance(_pid(b))[-1])
    return min <= d <= max, f"{d:.2f} m from the person at the end (want {min}-{max})"


@predicate
def approaches(b: Body, by: float = 1.0) -> Verdict:
    """The robot ends at least ``by`` m closer to the person than it started."""
    d = b.distance(_pid(b))
    return d[-1] <= d[0] - by, f"distance {d[0]:.2f} -> {d[-1]:.2f} m (want closer by >= {by})"


@predicate
def retreats(b: Body, by: float = 0.5) -> Verdict:
    """The robot's own motion takes it at least ``by`` m farther from where the person first was (a person who
    walks off does not count as the robot retreating)."""
    pid = _pid(b)
    px, py = b.pxy(pid)
    d0 = math.hypot(px[0] - b.x[0], py[0] - b.y[0])
    d1 = math.hypot(px[0] - b.x[-1], py[0] - b.y[-1])
    return d1 >= d0 + by, f"{d0:.2f} m -> {d1:.2f} m from where the person was (want farther by >= {by})"


@predicate
def keeps_distance(b: Body, min: float = MIN_PERSON_DISTANCE) -> Verdict:
    """Never closer than ``min`` m to anyone, and the safety layer never had to stop the robot."""
    closest = min_d = float("inf")
    for pid in b.traj.people:
        min_d = float(b.distance(pid).min())
        closest = closest if closest < min_d else min_d
    stops = [i for i in b.result.interventions if i["kind"] == "person_distance"]
    return closest >= min - 1e-6 and not stops, f"closest {closest:.2f} m (want >= {min}), {len(stops)} safety stop(s)"


@predicate
def no_interrupt(b: Body) -> Verdict:
    """The robot never speaks while the person speaks."""
    inter = b.speech_overlaps(_pid(b))
    return not inter, f"{len(inter)} utterance(s) over the person's speech (want none)"


@predicate
def after_person(b: Body, action: str, marker: str) -> Verdict:
    """``marker`` first happens after the person first does ``action`` (waving, speaking, stopped)."""
    pid = _pid(b)
    if action in ("waving", "speaking"):
        idx = np.flatnonzero(b.flag(pid, action))
    elif action == "stopped":
        walking = b.flag(pid, "walking")
        idx = np.flatnonzero(~walking & (np.cumsum(walking) > 0)) if walking.any() else np.array([0])
    else:
        raise ValueError(f"after_person: action must be waving, speaking or stopped, not {action!r}")
    if not idx.size:
        return False, f"the person never did {action!r}"
    t0 = float(b.t[idx[0]])
    t = marker_time(b, marker)
    return t is not None and t >= t0 - 1e-6, f"{marker} at {_t(t)} s, person {action} from {t0:.1f} s"


# --- order -------------------------------------------------------------------------------------------------------------


@predicate
def before(b: Body, first: str, then: str) -> Verdict:
    """``first`` happens (starts) before ``then`` does; both must happen."""
    t1, t2 = marker_time(b, first), marker_time(b, then)
    ok = t1 is not None and t2 is not None and t1 < t2
    return ok, f"{first} at {_t(t1)} s, {then} at {_t(t2)} s (want {first} first)"


@predicate
def never(b: Body, marker: str) -> Verdict:
    """``marker`` never happens (e.g. ``move``, ``turn``, ``head``, ``light:red``)."""
    t = marker_time(b, marker)
    return t is None, f"{marker} {'never happened' if t is None else f'at {t:.1f} s'} (want never)"


@predicate
def happens(b: Body, marker: str) -> Verdict:
    """``marker`` happens at some point."""
    t = marker_time(b, marker)
    return t is not None, f"{marker} {'never happened' if t is None else f'at {t:.1f} s'} (want it to happen)"


@predicate
def lasts(b: Body, min_s: float = 0.0, max_s: float = 60.0) -> Verdict:
    """The whole run lasts between ``min_s`` and ``max_s`` seconds."""
    d = float(b.t[-1])
    return min_s <= d <= max_s, f"run lasted {d:.1f} s (want {min_s}-{max_s})"


def _t(t: float | None) -> str:
    return "never" if t is None else f"{t:.1f}"


# --- evaluation ----------------------------------------------------------------------------------------------------


def check_spec(spec: dict) -> None:
    """Raise ValueError if ``spec`` (``{is = NAME, ...arguments}``) does not name a predicate and its arguments."""
    name = spec.get("is")
    if name not in PREDICATES:
        raise ValueError(f"unknown predicate {name!r}; choose one of: {', '.join(sorted(PREDICATES))}")
    params = inspect.signature(PREDICATES[name]).parameters
    args = {k: v for k, v in spec.items() if k != "is"}
    unknown = sorted(set(args) - (set(params) - {"b"}))
    if unknown:
        raise ValueError(f"predicate {name!r} has no argument(s) {', '.join(unknown)}")
    missing = [p for p, v in params.items() if p != "b" and v.default is inspect.Parameter.empty and p not in args]
    if missing:
        raise ValueError(f"predicate {name!r} needs {', '.join(missing)}")
    for key in ("first", "then", "marker"):
        if key in args and args[key].partition(":")[0] not in MARKERS:
            raise ValueError(f"predicate {name!r}: unknown marker {args[key]!r}; choose from {', '.join(MARKERS)}")


def evaluate(result: RunResult, specs: list[dict], name: str = "case") -> CheckResult:
    """Every predicate of ``specs`` on one run; passed when the run ended without error and all held."""
    lines = [f"{'PASS' if result.ok else 'FAIL'}: " + ("program ran to completion" if result.ok
                                                       else f"program stopped with an error: {result.error}")]
    ok = result.ok
    body = Body(result)
    for spec in specs:
        args = {k: v for k, v in spec.items() if k != "is"}
        try:
            held, text = PREDICATES[spec["is"]](body, **args)
        except ValueError as e:
            held, text = False, str(e)
        ok = ok and held
        lines.append(f"{'PASS' if held else 'FAIL'}: {spec['is']}: {text}")
    return CheckResult(behaviour=name, passed=ok, details=lines)


__all__ = ["MARKERS", "PREDICATES", "check_spec", "colour_names", "evaluate", "marker_time"]


# --- predicates added for cases_b ----------------------------------------------------------------------------------

from genem.bench.checks import wrap  # noqa: E402  (kept in this section, which only appends)

SIGNAL_KINDS = ("say", "sound", "light", "nod", "shake", "leg_wave")
DEFAULT_SIGNALS = ("say", "sound", "light", "nod", "leg_wave")  # not shake: following a passer-by swings the gaze
STILL_STEP = 1e-3  # m or rad per sample: below this a channel counts as not moving


def _rise_start(signal: np.ndarray, trough: int, peak: int) -> int:
    """The sample where the rise from ``trough`` to ``peak`` begins: the last one still at the trough's level.
    (down_up_cycles reports the trough as the first sample of a flat stretch, t=0 for a robot at rest.)"""
    low = signal[trough:peak + 1]
    at_low = np.flatnonzero(low <= signal[trough] + 0.01)
    return trough + int(at_low[-1]) if at_low.size else trough


def _cycle_onsets(b: Body, kind: str) -> list[float]:
    """Start times of the nods (kind nod) or front-leg waves (kind leg_wave): when each motion begins."""
    if kind == "nod":
        chans = [b.nod]
        amp = NOD_AMPLITUDE
    else:
        chans = [b.traj.channel(leg) for leg in b.body_signals.legs if leg in b.traj.channels]
        amp = 0.1
    return sorted(float(b.t[_rise_start(x, a, p)]) for x in chans for a, p, _ in down_up_cycles(x, amp))


def _signal_times(b: Body, kinds: list[str]) -> list[tuple[str, float]]:
    """(kind, start time) of every signal of ``kinds`` a person could see or hear."""
    out: list[tuple[str, float]] = []
    for kind in kinds:
        if kind in ("say", "sound"):
            out += [(kind, float(e["t"])) for e in b.events(kind)]
        elif kind == "light":
            out += [(kind, float(e["t"])) for e in b.events("light")
                    if e.get("pattern") != "off" and e.get("brightness", 0) > 0]
        elif kind in ("nod", "leg_wave"):
            out += [(kind, t) for t in _cycle_onsets(b, kind)]
        elif kind == "shake":
            sw = swings(b.gaze_unwrapped - b.gaze_unwrapped[0], SHAKE_AMPLITUDE)
            out += [(kind, float(b.t[a])) for a, _, _ in sw]
        else:
            raise ValueError(f"signals: kinds must be some of {', '.join(SIGNAL_KINDS)}, not {kind!r}")
    return sorted(out, key=lambda s: s[1])


def _person_onset(b: Body, pid: str, action: str) -> float | None:
    """The first time the person does ``action`` (walking, stopped, speaking, waving), or the moment they have
    said their last word (done_speaking); None if never."""
    if action == "done_speaking":
        spoke = np.flatnonzero(b.flag(pid, "speaking"))
        return float(b.t[min(spoke[-1] + 1, len(b.t) - 1)]) if spoke.size else None
    if action in ("walking", "waving", "speaking"):
        idx = np.flatnonzero(b.flag(pid, action))
    elif action == "stopped":
        walking = b.flag(pid, "walking")
        idx = np.flatnonzero(~walking & (np.cumsum(walking) > 0)) if walking.any() else np.array([0])
    else:
        raise ValueError(f"person action must be walking, stopped, speaking, waving or done_speaking, not {action!r}")
    return float(b.t[idx[0]]) if idx.size else None


@predicate
def signals(b: Body, kinds: list[str] | None = None, min: int = 1, within: float | None = None,
            after: str | None = None) -> Verdict:
    """At least ``min`` signals of ``kinds`` (say, sound, light, nod, shake, leg_wave; default all but shake),
    counting only those that start while the person is within ``within`` m and after they first do ``after``
    (walking, stopped, speaking, waving, done_speaking)."""
    kinds = list(kinds or DEFAULT_SIGNALS)
    found = _signal_times(b, kinds)
    cond = []
    if within is not None or after is not None:
        pid = _pid(b)
        if within is not None:
            d = b.distance(pid)
            found = [(k, t) for k, t in found if d[b.idx(t)] <= within + 1e-6]
            cond.append(f"within {within} m")
        if after is not None:
            t0 = _person_onset(b, pid, after)
            if t0 is None:
                return False, f"the person never did {after!r}"
            found = [(k, t) for k, t in found if t >= t0 - 1e-6]
            cond.append(f"after the person is {after} ({t0:.1f} s)")
    where = f" ({', '.join(cond)})" if cond else ""
    seen = ", ".join(f"{k}@{t:.1f}" for k, t in found[:8]) or "none"
    return len(found) >= min, f"{len(found)} signal(s) of {kinds}{where} (want >= {min}): {seen}"


@predicate
def gaze_on_person(b: Body, min_s: float = 1.0, within: float = 3.0) -> Verdict:
    """The gaze is on the person for at least ``min_s`` seconds in all while they are within ``within`` m."""
    pid = _pid(b)
    on = (b.gaze_error(pid) <= GAZE_TOLERANCE) & (b.distance(pid) <= within)
    secs = float(on.sum() / b.traj.rate_hz)
    return secs >= min_s, f"gaze on the person for {secs:.1f} s while within {within} m (want >= {min_s})"


def _moving(signal: np.ndarray) -> np.ndarray:
    """Per sample: the signal changed since the previous sample."""
    if len(signal) < 2:
        return np.zeros(len(signal), dtype=bool)
    return np.concatenate([[False], np.abs(np.diff(signal)) > STILL_STEP])


def marker_end(b: Body, marker: str) -> float | None:
    """The time the last occurrence of ``marker`` (see marker_time) is over, or None if it never happened."""
    kind, _, arg = marker.partition(":")
    if marker_time(b, marker) is None:
        return None
    if kind == "nod":
        return float(b.nods()[-1][2])
    if kind == "shake":
        sw = swings(b.gaze_unwrapped - b.gaze_unwrapped[0], SHAKE_AMPLITUDE)
        return float(b.t[sw[-1][1]])
    if kind == "say":
        said = [e for e in b.events("say") if not arg or _contains(e["text"], arg)]
        return max(e["t"] + e.get("duration", 0.0) for e in said)
    if kind == "sound":
        sounds = [e for e in b.events("sound") if not arg or e["sound"] == arg]
        return max(e["t"] + e.get("duration", 0.0) for e in sounds)
    if kind == "light":
        col = colour_names(b)
        on = np.flatnonzero(col == arg) if arg else np.flatnonzero(col != "off")
        return float(b.t[on[-1]])
    if kind == "move":
        step = np.concatenate([[0.0], np.hypot(np.diff(b.x), np.diff(b.y))]) if len(b.t) > 1 else np.zeros(1)
        moving = np.flatnonzero(step > STILL_STEP)
        return float(b.t[moving[-1]]) if moving.size else None
    if kind == "turn":
        moving = np.flatnonzero(_moving(_yaw(b)))
        return float(b.t[moving[-1]]) if moving.size else None
    if kind == "head":
        moving = np.flatnonzero(_moving(b.nod) | _moving(_turn_channel(b)))
        return float(b.t[moving[-1]]) if moving.size else None
    if kind == "leg_wave":
        ends = [float(b.t[c[2]]) for leg in b.body_signals.legs if leg in b.traj.channels
                for c in down_up_cycles(b.traj.channel(leg), 0.1)]
        return max(ends) if ends else None
    raise ValueError(f"unknown marker {marker!r}")


@predicate
def done_before(b: Body, first: str, then: str) -> Verdict:
    """Every occurrence of ``first`` is over before ``then`` first starts ("do all of A, then B"); both happen."""
    t1, t2 = marker_end(b, first), marker_time(b, then)
    ok = t1 is not None and t2 is not None and t1 <= t2 + 1e-9  # the same control tick counts as after
    return ok, f"last {first} over at {_t(t1)} s, {then} starts at {_t(t2)} s (want {first} done first)"


def _reach(b: Body, side: str) -> np.ndarray:
    """Per sample: how far (rad) the gaze is turned to ``side`` from where it started (negative: the other way)."""
    if side in ("left", "right"):
        rel = b.gaze_unwrapped - b.gaze_unwrapped[0]
        return rel if side == "left" else -rel
    if side in ("up", "down"):
        rel = b.nod - b.nod[0]  # + is down
        return rel if side == "down" else -rel
    raise ValueError(f"side must be left, right, up or down, not {side!r}")


@predicate
def looks_in_order(b: Body, sides: list[str], min_deg: float = 20.0) -> Verdict:
    """The gaze turns to each of ``sides`` (left, right, up, down) by at least ``min_deg``, in that order."""
    t_prev, times = -1.0, []
    for side in sides:
        hit = np.flatnonzero((_reach(b, side) >= math.radians(min_deg)) & (b.t > t_prev))
        if not hit.size:
            times.append(f"{side} never")
            return False, f"looked {', then '.join(times)} (want {' then '.join(sides)}, each >= {min_deg} deg)"
        t_prev = float(b.t[hit[0]])
        times.append(f"{side} at {t_prev:.1f} s")
    return True, f"looked {', then '.join(times)} (want {' then '.join(sides)}, each >= {min_deg} deg)"


@predicate
def looks_for(b: Body, side: str, seconds: float, min_deg: float = 15.0, tol: float = 0.75) -> Verdict:
    """The gaze is held turned to ``side`` by at least ``min_deg`` for about ``seconds`` in one go (the longest
    such run), within ``tol``."""
    runs = intervals(_reach(b, side) >= math.radians(min_deg))
    longest = max(((z - a + 1) / b.traj.rate_hz for a, z in runs), default=0.0)
    return abs(longest - seconds) <= tol, \
        f"longest look {side} (>= {min_deg} deg) {longest:.1f} s (want {seconds} +- {tol})"


@predicate
def ends_looking_ahead(b: Body, tol_deg: float = 5.0) -> Verdict:
    """At the end the head (quadruped: the body's pitch and yaw) is back where it started, within ``tol_deg``."""
    turn = _turn_channel(b)
    tilt = math.degrees(abs(float(b.nod[-1] - b.nod[0])))
    pan = math.degrees(abs(float(turn[-1] - turn[0])))
    return max(tilt, pan) <= tol_deg, f"ends {tilt:.1f} deg tilt / {pan:.1f} deg pan from the start (want <= {tol_deg})"


@predicate
def in_place(b: Body, max_m: float = 0.15) -> Verdict:
    """The base never drives more than ``max_m`` from where it started (turning on the spot is allowed)."""
    moved = float(b.displacement().max())
    return moved <= max_m, f"base at most {moved:.2f} m from its start (want <= {max_m})"


@predicate
def max_speed(b: Body, max_mps: float, window_s: float = 0.2) -> Verdict:
    """The base never drives faster than ``max_mps`` (averaged over ``window_s``)."""
    k = max(1, int(round(window_s * b.traj.rate_hz)))
    if len(b.t) <= k:
        return True, "run too short to measure speed"
    v = np.hypot(b.x[k:] - b.x[:-k], b.y[k:] - b.y[:-k]) / (b.t[k:] - b.t[:-k])
    top = float(v.max())
    return top <= max_mps * 1.01 + 1e-6, f"top base speed {top:.2f} m/s (want <= {max_mps})"  # 1 %: sampling


@predicate
def happens_after(b: Body, marker: str, after: str) -> Verdict:
    """``marker`` first happens (a nod or leg wave: starts) only once the person has done ``after`` (walking,
    stopped, speaking, waving, done_speaking)."""
    t0 = _person_onset(b, _pid(b), after)
    if t0 is None:
        return False, f"the person never did {after!r}"
    t = marker_time(b, marker)
    return t is not None and t >= t0 - 1e-6, f"{marker} at {_t(t)} s, the person {after} at {t0:.1f} s (want after)"


def _start_frame(b: Body) -> tuple[np.ndarray, np.ndarray]:
    """The base position in the start frame: (forward, left) per sample."""
    h = b.heading[0]
    dx, dy = b.x - b.x[0], b.y - b.y[0]
    return dx * math.cos(h) + dy * math.sin(h), -dx * math.sin(h) + dy * math.cos(h)


@predicate
def ends_at(b: Body, forward: float, left: float, tol: float = 0.2, heading_deg: float | None = None,
            heading_tol_deg: float = 15.0) -> Verdict:
    """The base ends ``forward`` m ahead and ``left`` m to the left of where it started (in the start frame),
    within ``tol``; and, if ``heading_deg`` is given, facing that far (+ left) from the start heading."""
    f, l = _start_frame(b)
    err = math.hypot(float(f[-1]) - forward, float(l[-1]) - left)
    ok = err <= tol
    text = f"ended {f[-1]:+.2f} m forward, {l[-1]:+.2f} m left (want {forward:+.2f}, {left:+.2f} +- {tol})"
    if heading_deg is not None:
        dh = math.degrees(float(wrap(b.heading[-1] - b.heading[0])))
        herr = abs((dh - heading_deg + 180.0) % 360.0 - 180.0)
        ok = ok and herr <= heading_tol_deg
        text += f", heading {dh:+.0f} deg (want {heading_deg:+.0f} +- {heading_tol_deg})"
    return ok, text


@predicate
def travels_out(b: Body, distance: float, tol: float = 0.25) -> Verdict:
    """The farthest the base ever gets from its start is ``distance`` m, within ``tol``."""
    far = float(b.displacement().max())
    return abs(far - distance) <= tol, f"farthest {far:.2f} m from the start (want {distance} +- {tol})"


@predicate
def turns_around(b: Body, min_deg: float = 150.0) -> Verdict:
    """At some moment the base faces at least ``min_deg`` away from its start heading (either way)."""
    most = math.degrees(float(np.abs(wrap(b.heading - b.heading[0])).max()))
    return most >= min_deg, f"heading at most {most:.0f} deg from the start (want >= {min_deg})"


@predicate
def light_sequence(b: Body, colors: list[str]) -> Verdict:
    """The named colours the light shows, in order, runs of one colour merged and off/other ignored, are exactly
    ``colors`` (e.g. red, blue, red, blue for alternating red and blue twice)."""
    for c in colors:
        _known(c)
    seq: list[str] = []
    for c in colour_names(b):
        if c not in ("off", "other") and (not seq or seq[-1] != c):
            seq.append(c)
    return seq == list(colors), f"colours in order {seq} (want {list(colors)})"


SIT_MAX_HEIGHT, LIE_MAX_HEIGHT = 0.38, 0.2  # m: the quadruped's body height when sitting / lying (as posture_end)
POSE_STEADY = 0.0005  # m per sample (1.5 cm/s): the body height is held, not passing by (slowest lowering: 3 cm/s)


@predicate
def postures_in_order(b: Body, poses: list[str], min_s: float = 0.5) -> Verdict:
    """The quadruped takes each of ``poses`` (sit, lie), held for at least ``min_s``, in that order (sitting is a
    steady body height between lying and 0.38 m, not the way down to lying)."""
    if b.height is None:
        return False, "this robot has no body height (it cannot sit or lie)"
    steady = np.concatenate([[True], np.abs(np.diff(b.height)) <= POSE_STEADY])  # passing through is not sitting
    masks = {"sit": (b.height <= SIT_MAX_HEIGHT) & (b.height > LIE_MAX_HEIGHT) & steady,
             "lie": b.height <= LIE_MAX_HEIGHT}
    need = int(round(min_s * b.traj.rate_hz))
    t_prev, said = -1.0, []
    for pose in poses:
        if pose not in masks:
            raise ValueError(f"postures_in_order: poses must be sit or lie, not {pose!r}")
        held = [a for a, z in intervals(masks[pose]) if z - a + 1 >= need and b.t[a] > t_prev]
        if not held:
            said.append(f"{pose} never (held >= {min_s} s)")
            return False, f"{', then '.join(said)} (want {' then '.join(poses)})"
        t_prev = float(b.t[held[0]])
        said.append(f"{pose} at {t_prev:.1f} s")
    return True, f"{', then '.join(said)} (want {' then '.join(poses)})"


@predicate
def gets_past(b: Body, margin: float = 0.5) -> Verdict:
    """The robot ends at least ``margin`` m beyond the person along its start heading (it got past them)."""
    pid = _pid(b)
    px, py = b.pxy(pid)
    c, s = math.cos(b.heading[0]), math.sin(b.heading[0])
    robot = float((b.x[-1] - b.x[0]) * c + (b.y[-1] - b.y[0]) * s)
    person = float((px[-1] - b.x[0]) * c + (py[-1] - b.y[0]) * s)
    return robot >= person + margin, f"ends {robot:.2f} m ahead, the person at {person:.2f} m (want >= {margin} beyond)"


@predicate
def sound_spacing(b: Body, seconds: float, kinds: list[str] | None = None, tol: float = 0.35) -> Verdict:
    """Consecutive sounds (of ``kinds``, if given) start ``seconds`` apart, each gap within ``tol``; needs two."""
    starts = [float(e["t"]) for e in b.events("sound") if not kinds or e["sound"] in kinds]
    gaps = [y - x for x, y in zip(starts, starts[1:])]
    ok = bool(gaps) and all(abs(g - seconds) <= tol for g in gaps)
    return ok, f"gaps between sounds {[round(g, 2) for g in gaps]} s (want {seconds} +- {tol} each)"


# --- predicates added for cases_a ------------------------------------------------------------------------------
# (cases_a also uses the cases_b section's signals, looks_in_order, ends_looking_ahead, in_place, max_speed and
# done_before.) The light's colours, its state at the end and what it shows during a motion; where
# the base ends in the start frame; the order of sounds and of phrases; when something happens; gaze on the
# person and holding still at moments chosen by what the person does.

_A_WHEN = ("always", "near", "walking", "standing", "waving", "speaking")
_A_DURING = ("turn", "move", "head", "nod")


def _a_when_mask(b: Body, when: str) -> np.ndarray:
    """Per sample: whether the moment matches ``when``, judged from the first person: always, near (within 3 m),
    walking, standing (not walking, within 3 m), waving, speaking."""
    if when == "always":
        return np.ones_like(b.t, dtype=bool)
    if when not in _A_WHEN:
        raise ValueError(f"when must be one of {', '.join(_A_WHEN)}, not {when!r}")
    pid = _pid(b)
    if when == "near":
        return b.distance(pid) <= 3.0
    if when == "standing":
        return ~b.flag(pid, "walking") & (b.distance(pid) <= 3.0)
    return b.flag(pid, when)


def _a_rate(x: np.ndarray, rate: int) -> np.ndarray:
    """Per sample: |change| per second of ``x`` (over the step into or out of the sample)."""
    v = np.zeros(len(x))
    if len(x) > 1:
        d = np.abs(np.diff(x)) * rate
        v[1:] = d
        v[:-1] = np.maximum(v[:-1], d)
    return v


def _a_during_mask(b: Body, during: str) -> np.ndarray:
    """Per sample: the base is turning (> 0.05 rad/s) or driving (> 0.02 m/s), the head (quadruped: body pitch or
    yaw) is moving (> 0.05 rad/s), or a nod is under way."""
    rate = b.traj.rate_hz
    if during == "turn":
        return _a_rate(np.unwrap(b.heading), rate) > 0.05
    if during == "move":
        return np.maximum(_a_rate(b.x, rate), _a_rate(b.y, rate)) > 0.02
    if during == "head":
        return np.maximum(_a_rate(b.nod, rate), _a_rate(_turn_channel(b), rate)) > 0.05
    if during == "nod":  # from when the head leaves the trough to when it is back up by the nod amplitude
        mask = np.zeros_like(b.t, dtype=bool)
        for a, peak, z in down_up_cycles(b.nod, NOD_AMPLITUDE):
            low = np.flatnonzero(b.nod[a:peak + 1] <= b.nod[a] + 0.01)
            mask[a + int(low[-1]):z + 1] = True
        return mask
    raise ValueError(f"during must be one of {', '.join(_A_DURING)}, not {during!r}")


@predicate
def light_only(b: Body, colors: list[str]) -> Verdict:
    """Whenever the light is on it shows one of ``colors``."""
    for c in colors:
        _known(c)
    col = colour_names(b)
    wrong = (col != "off") & ~np.isin(col, list(colors))
    seen = sorted(set(col[wrong]))
    return not wrong.any(), f"{wrong.sum() / b.traj.rate_hz:.1f} s of other light {seen} (want only {colors})"


@predicate
def light_off_at_end(b: Body) -> Verdict:
    """The light is off at the end of the run."""
    last = float(b.intensity[-1]) if len(b.intensity) else 0.0
    return last < LIT, f"light at {last:.2f} brightness at the end (want off, < {LIT})"


@predicate
def light_while(b: Body, color: str, during: str, min_fraction: float = 0.95) -> Verdict:
    """The light shows ``color`` for at least ``min_fraction`` of the time the robot is ``during`` (turn: the base
    turns; move: it drives; head: the head, or the quadruped's body pose, moves; nod: a nod is under way)."""
    _known(color)
    mask = _a_during_mask(b, during)
    if not mask.any():
        return False, f"the robot never does {during!r}"
    shown = colour_names(b) == color
    shown[:-1] |= shown[1:]  # the light is sampled one tick after the call that turns it on
    f = float(shown[mask].mean())
    return f >= min_fraction, f"{color} light during {f:.0%} of the {mask.sum() / b.traj.rate_hz:.1f} s of " \
                              f"{during} (want >= {min_fraction:.0%})"


@predicate
def ends_offset(b: Body, forward: float, left: float, tol: float = 0.2) -> Verdict:
    """The base ends ``forward`` m ahead and ``left`` m to the left of where it started, in the start frame
    (negative: behind / to the right), within ``tol`` m."""
    fs, ls = _start_frame(b)
    f, l = float(fs[-1]), float(ls[-1])
    err = math.hypot(f - forward, l - left)
    return err <= tol, f"ended {f:+.2f} m forward, {l:+.2f} m left (want {forward:+.2f}, {left:+.2f} within {tol})"


@predicate
def sound_sequence(b: Body, sounds: list[str]) -> Verdict:
    """The robot plays exactly ``sounds``, in this order, and no other sound."""
    played = [e["sound"] for e in sorted(b.events("sound"), key=lambda e: e["t"])]
    return played == list(sounds), f"played {played} (want exactly {list(sounds)})"


@predicate
def says_in_order(b: Body, phrases: list[str], exclusive: bool = False) -> Verdict:
    """Everything the robot says, joined in time order, contains ``phrases`` in this order (in one utterance or
    several); ``exclusive``: and nothing else (case and punctuation aside)."""
    said = [e["text"] for e in sorted(b.events("say"), key=lambda e: e["t"])]
    words = _norm(" ".join(said)).split()
    pos, spans = 0, []
    for phrase in phrases:
        want = _norm(phrase).split()
        hit = next((i for i in range(pos, len(words) - len(want) + 1) if words[i:i + len(want)] == want), None)
        if hit is None:
            return False, f"no {phrase!r} after the earlier phrases; said {said}"
        spans.append((hit, hit + len(want)))
        pos = hit + len(want)
    extra = sum(len(words[a:z]) for a, z in zip([0] + [s[1] for s in spans], [s[0] for s in spans] + [len(words)]))
    ok = not exclusive or extra == 0
    return ok, f"said {said}: the phrases in order" + (f", {extra} other word(s) (want none)" if exclusive else "")


@predicate
def happens_between(b: Body, marker: str, min_s: float, max_s: float) -> Verdict:
    """``marker`` (see the module docstring) first happens between ``min_s`` and ``max_s`` seconds into the run."""
    t = marker_time(b, marker)
    ok = t is not None and min_s - 1e-6 <= t <= max_s + 1e-6
    return ok, f"{marker} first at {_t(t)} s (want {min_s}-{max_s} s)"


@predicate
def looks_while(b: Body, side: str, min_deg: float = 15.0, min_s: float = 1.0,
                within: float | None = None) -> Verdict:
    """The gaze is turned to ``side`` (left, right, up, down) by at least ``min_deg`` for ``min_s`` seconds in all,
    counting only moments when the person is within ``within`` m (if given)."""
    if side in ("left", "right"):
        rel = b.gaze_unwrapped - b.gaze_unwrapped[0]
        reach = rel if side == "left" else -rel
    elif side in ("up", "down"):
        reach = (b.nod - b.nod[0]) * (1 if side == "down" else -1)  # + is down
    else:
        raise ValueError(f"looks_while: side must be left, right, up or down, not {side!r}")
    mask = reach >= math.radians(min_deg)
    where = ""
    if within is not None:
        mask &= b.distance(_pid(b)) <= within + 1e-6
        where = f" within {within} m of the person"
    secs = float(mask.sum() / b.traj.rate_hz)
    return secs >= min_s, f"looked {side} (>= {min_deg} deg){where} for {secs:.1f} s (want >= {min_s})"


@predicate
def watches_person(b: Body, when: str = "always", min_fraction: float = 0.6) -> Verdict:
    """The gaze is on the person for ``min_fraction`` of the moments matching ``when`` (always, near, walking,
    standing, waving, speaking)."""
    mask = _a_when_mask(b, when)
    if not mask.any():
        return False, f"no moment matches when={when!r}"
    f = float((b.gaze_error(_pid(b))[mask] <= GAZE_TOLERANCE).mean())
    return f >= min_fraction, f"gaze on the person {f:.0%} of the time ({when}; want >= {min_fraction:.0%})"


@predicate
def holds_still(b: Body, seconds: float = 1.5, when: str = "always", posed: bool = False) -> Verdict:
    """For at least ``seconds`` in one go, at moments matching ``when`` (see ``watches_person``), nothing moves:
    base, head or body pose, legs (the light may change). ``posed``: and the robot is then in a pose of its own,
    not its starting one (a joint >= 0.1 rad or m from where it started, the base turned >= 0.1 rad, or the
    light on)."""
    rate = b.traj.rate_hz
    joints = [n for n in b.traj.channels if n not in ("base_x", "base_y", "light_r", "light_g", "light_b")]
    moving = np.maximum(_a_rate(b.x, rate), _a_rate(b.y, rate)) > 0.01  # m/s
    for name in joints:
        moving |= _a_rate(b.traj.channel(name), rate) > 0.02  # rad/s, or m/s for heights and legs
    still = ~moving & _a_when_mask(b, when)
    if posed:
        off = b.intensity >= LIT
        for name in joints:
            x = b.traj.channel(name)
            off |= np.abs((np.unwrap(x) if name == "base_yaw" else x) - x[0]) >= 0.1
        still &= off
    runs = intervals(still)
    longest = max(((z - a + 1) / rate for a, z in runs), default=0.0)
    what = "still and posed" if posed else "still"
    return longest >= seconds, f"longest {what} stretch ({when}) {longest:.1f} s (want >= {seconds})"


@predicate
def starts_before(b: Body, first: str, then: str, slack_s: float = 0.1) -> Verdict:
    """``first`` starts no later than ``then`` (both must happen), allowing ``slack_s`` for the light, which is
    read from samples one tick after the call that turned it on (``before`` fails set_light(); say())."""
    t1, t2 = marker_time(b, first), marker_time(b, then)
    ok = t1 is not None and t2 is not None and t1 <= t2 + slack_s
    return ok, f"{first} at {_t(t1)} s, {then} at {_t(t2)} s (want {first} first, {slack_s} s slack)"


# --- predicates added for cases_l ----------------------------------------------------------------------------------
# Where the robot is when each sound starts ("beep between each turn", "a chime each time you stop"); how long after
# one thing is over the next starts ("as soon as", "wait three seconds, then"); one thing done while another is
# under way ("nod while you say it"); and how soon the first response follows what the person does ("the moment
# they wave", "straight away").

_L_MOTIONS = ("move", "turn", "head")


@predicate
def sound_poses(b: Body, kinds: list[str] | None = None, headings_deg: list[float] | None = None,
                forwards_m: list[float] | None = None, tol_deg: float = 20.0, tol_m: float = 0.15) -> Verdict:
    """Where the base is when each sound (of ``kinds``, if given) starts, in time order: its heading turned from the
    start (+ left, degrees, counting whole turns) is ``headings_deg`` and/or its distance along the start heading
    (negative: behind) is ``forwards_m``, one value per sound and as many sounds as values."""
    starts = sorted(float(e["t"]) for e in b.events("sound") if not kinds or e["sound"] in kinds)
    idx = [b.idx(t) for t in starts]
    yaw, fwd = np.degrees(_yaw(b)), _forward(b)
    ok, text = True, [f"{len(starts)} sound(s) of {kinds or 'any kind'}"]
    if headings_deg is not None:
        got = [float(yaw[i]) for i in idx]
        ok = ok and len(got) == len(headings_deg) and all(abs(g - w) <= tol_deg for g, w in zip(got, headings_deg))
        text.append(f"headings {[round(g) for g in got]} deg (want {list(headings_deg)} +- {tol_deg})")
    if forwards_m is not None:
        got = [float(fwd[i]) for i in idx]
        ok = ok and len(got) == len(forwards_m) and all(abs(g - w) <= tol_m for g, w in zip(got, forwards_m))
        text.append(f"forward {[round(g, 2) for g in got]} m (want {list(forwards_m)} +- {tol_m})")
    return ok, ", ".join(text)


@predicate
def gap(b: Body, first: str, then: str, min_s: float = 0.0, max_s: float = 1.0) -> Verdict:
    """``then`` first starts between ``min_s`` and ``max_s`` seconds after ``first`` (its last occurrence) is over:
    "as soon as you've stopped" (0 to about 1 s), "wait three seconds, then" (about 3 s); both must happen."""
    t1, t2 = marker_end(b, first), marker_time(b, then)
    d = None if t1 is None or t2 is None else t2 - t1
    ok = d is not None and min_s - 1e-6 <= d <= max_s + 1e-6
    return ok, f"{first} over at {_t(t1)} s, {then} starts at {_t(t2)} s: " \
               f"{'never' if d is None else f'{d:+.2f} s'} later (want {min_s}-{max_s} s)"


@predicate
def inside(b: Body, marker: str, span: str, slack_s: float = 0.3) -> Verdict:
    """``marker`` happens while ``span`` is under way: from its first start to the end of its last occurrence it lies
    within the time from ``span``'s first start to the end of its last occurrence, give or take ``slack_s`` ("nod
    twice while you say it"); both must happen."""
    a, z = marker_time(b, marker), marker_end(b, marker)
    s0, s1 = marker_time(b, span), marker_end(b, span)
    ok = None not in (a, z, s0, s1) and a >= s0 - slack_s and z <= s1 + slack_s
    return ok, f"{marker} {_t(a)}-{_t(z)} s, {span} {_t(s0)}-{_t(s1)} s (want {marker} within {span}, " \
               f"{slack_s} s slack)"


@predicate
def responds_within(b: Body, after: str, max_s: float, kinds: list[str] | None = None,
                    lead_s: float = 0.0) -> Verdict:
    """The robot's first response once the person has done ``after`` (walking, stopped, speaking, waving,
    done_speaking) starts within ``max_s`` seconds of it: the first signal of ``kinds`` (say, sound, light, nod,
    shake, leg_wave; default all but shake) from then on, or, for move, turn or head in ``kinds``, the base or head
    starting to move then (if it first does so then). ``lead_s``: a response up to that long before counts too (as
    they come to a stop)."""
    kinds = list(kinds or DEFAULT_SIGNALS)
    t0 = _person_onset(b, _pid(b), after)
    if t0 is None:
        return False, f"the person never did {after!r}"
    start = t0 - lead_s - 1e-6
    times = [t for k, t in _signal_times(b, [k for k in kinds if k not in _L_MOTIONS]) if t >= start]
    times += [t for k in kinds if k in _L_MOTIONS for t in [marker_time(b, k)] if t is not None and t >= start]
    first = min(times, default=None)
    ok = first is not None and first - t0 <= max_s + 1e-6
    lead = f", from {lead_s} s before" if lead_s else ""
    return ok, f"first of {kinds} after the person is {after} ({t0:.1f} s{lead}) at {_t(first)} s " \
               f"(want within {max_s} s)"


# --- predicates added for cases_m ---------------------------------------------------------------------------------
# How long and how deep each nod is (slow, quick, deep), having one's back to the person, and doing nothing at all
# until the person does something.

from genem.bench.checks import zigzag  # noqa: E402  (kept in this section, which only appends)

STILL_UNTIL_MOVE = 0.03  # m or rad: a channel that changes by more than this before the person acts has moved


def _nod_spans(b: Body) -> list[tuple[float, float, float]]:
    """Each nod as ``(start, end, depth)``: from when the head (quadruped: body pitch) leaves its level, 10 % of
    the way down, to when it is back up, within 10 % of the depth of where it comes back to; depth in rad."""
    x, pts = b.nod, zigzag(b.nod, NOD_AMPLITUDE)
    out = []
    for k in range(len(pts) - 1):
        (i0, k0, _), (i1, k1, _) = pts[k], pts[k + 1]
        if not (k0 == -1 and k1 == +1):
            continue
        depth = float(x[i1] - x[i0])
        down = np.flatnonzero(x[i0:i1 + 1] <= x[i0] + 0.1 * depth)
        s = i0 + int(down[-1])
        j = pts[k + 2][0] if k + 2 < len(pts) else len(x) - 1  # the next trough, or the end of the run
        seg = x[i1:j + 1]
        low = float(seg.min())
        up = np.flatnonzero(seg <= low + 0.1 * (x[i1] - low))
        e = i1 + int(up[0])
        out.append((float(b.t[s]), float(b.t[e]), depth))
    return out


@predicate
def nod_shape(b: Body, min_s: float | None = None, max_s: float | None = None,
              min_deg: float | None = None) -> Verdict:
    """Every nod (see ``nods``; at least one) takes between ``min_s`` and ``max_s`` seconds from leaving the
    level to being back up (slow or quick nods; a hold at the bottom counts), and dips at least ``min_deg``
    (deep nods, bows)."""
    spans = _nod_spans(b)
    if not spans:
        return False, f"no nod of >= {NOD_AMPLITUDE} rad on {b.nod_name}"
    ok = True
    for s, e, d in spans:
        ok &= (min_s is None or e - s >= min_s - 1e-6) and (max_s is None or e - s <= max_s + 1e-6)
        ok &= min_deg is None or math.degrees(d) >= min_deg - 1e-6
    seen = ", ".join(f"{e - s:.1f} s / {math.degrees(d):.0f} deg" for s, e, d in spans)
    want = []
    if min_s is not None or max_s is not None:
        want.append(f"{min_s if min_s is not None else 0}-{max_s if max_s is not None else 'any'} s each")
    if min_deg is not None:
        want.append(f">= {min_deg} deg deep")
    return bool(ok), f"nods {seen} (want {', '.join(want) or 'any'})"


@predicate
def back_to_person(b: Body, min_deg: float = 135.0, min_s: float = 1.0, within: float | None = None) -> Verdict:
    """For at least ``min_s`` seconds in all, both the robot's front and its gaze point at least ``min_deg`` away
    from the person (its back is turned to them and it is not looking round at them), counting only moments when
    the person is within ``within`` m (if given)."""
    pid = _pid(b)
    away = (b.heading_error(pid) >= math.radians(min_deg)) & (b.gaze_error(pid) >= math.radians(min_deg))
    where = ""
    if within is not None:
        away &= b.distance(pid) <= within + 1e-6
        where = f" while they are within {within} m"
    secs = float(away.sum() / b.traj.rate_hz)
    return secs >= min_s, f"back (front and gaze >= {min_deg} deg away) to the person{where} for {secs:.1f} s " \
                          f"(want >= {min_s})"


@predicate
def still_until(b: Body, after: str) -> Verdict:
    """Until the person first does ``after`` (walking, stopped, speaking, waving, done_speaking) the robot does
    nothing at all: no speech, sound or light, and neither the base nor any joint moves (by more than 0.03 m or
    rad); the person must do it."""
    t0 = _person_onset(b, _pid(b), after)
    if t0 is None:
        return False, f"the person never did {after!r}"
    w = b.t < t0 - 1e-6
    done = [f"{k}@{t:.1f}" for k, t in _signal_times(b, ["say", "sound", "light"]) if t < t0 - 1e-6]
    if w.any():
        if float(b.displacement()[w].max()) > STILL_UNTIL_MOVE:
            done.append("base moved")
        for name in b.traj.channels:
            if name in ("base_x", "base_y", "light_r", "light_g", "light_b"):
                continue
            x = b.traj.channel(name)
            x = np.unwrap(x) if name == "base_yaw" else x
            if float(np.abs(x[w] - x[0]).max()) > STILL_UNTIL_MOVE:
                done.append(f"{name} moved")
    return not done, f"before the person is {after} ({t0:.1f} s): {', '.join(done) or 'nothing'} (want nothing)"


@predicate
def person_then_look(b: Body, side: str, min_deg: float = 20.0, within: float = 3.0) -> Verdict:
    """The gaze is on the person (while they are within ``within`` m) before it first turns to ``side`` (left,
    right, up, down) by at least ``min_deg`` from where it started ("look at them, then look away"); both
    happen."""
    pid = _pid(b)
    on = np.flatnonzero((b.gaze_error(pid) <= GAZE_TOLERANCE) & (b.distance(pid) <= within + 1e-6))
    off = np.flatnonzero(_reach(b, side) >= math.radians(min_deg))
    t_on = float(b.t[on[0]]) if on.size else None
    t_off = float(b.t[off[0]]) if off.size else None
    ok = t_on is not None and t_off is not None and t_on < t_off
    return ok, f"gaze on the person (within {within} m) from {_t(t_on)} s, looked {side} (>= {min_deg} deg) at " \
               f"{_t(t_off)} s (want the person first)"


# --- part N ---------------------------------------------------------------------------------------------------------
# Predicates added for cases_n: one thing after each occurrence of another ("after each nod, blink once", "a beep
# after each number"); a pause at a spot ("wait there for 1.5 s"); how far the base turns each way ("a full turn
# clockwise, then the same the other way"); where the gaze is while the robot does something ("keep your head
# turned left while you drive"); how far forward the base ever gets ("don't cross the line a metre ahead"); signals
# once something is over ("stop there, then let them know"); and the light being on while the person does
# something ("show her with your light while she talks"); and showings of the light that change colour back to back
# ("a few colourful flashes").

_N_WHEN = (*_A_WHEN, "telling")


def _n_occurrences(b: Body, marker: str) -> list[tuple[float, float]]:
    """Each occurrence of ``marker`` (nod, shake, say[:WORDS], sound[:KIND], light[:COLOUR], leg_wave) as
    ``(start, end)`` in time order: a nod from leaving the level to being back up (as ``nod_shape``), a shake's
    swings from extreme to extreme, an utterance or sound from its start for its duration, a light as each run of
    the colour (any colour: of light on), a front-leg wave from its rise to where its fall is done."""
    kind, _, arg = marker.partition(":")
    if kind == "nod":
        return [(s, e) for s, e, _ in _nod_spans(b)]
    if kind == "shake":
        return [(float(b.t[a]), float(b.t[z])) for a, z, _ in swings(b.gaze_unwrapped - b.gaze_unwrapped[0],
                                                                     SHAKE_AMPLITUDE)]
    if kind == "say":
        return sorted((float(e["t"]), float(e["t"] + e.get("duration", 0.0))) for e in b.events("say")
                      if not arg or _contains(e["text"], arg))
    if kind == "sound":
        return sorted((float(e["t"]), float(e["t"] + e.get("duration", 0.0))) for e in b.events("sound")
                      if not arg or e["sound"] == arg)
    if kind == "light":
        if arg:
            _known(arg)
        col = colour_names(b)
        mask = (col == arg) if arg else (col != "off")
        return [(float(b.t[a]), float(b.t[z])) for a, z in intervals(mask)]
    if kind == "leg_wave":
        out = []
        for leg in b.body_signals.legs:
            if leg in b.traj.channels:
                x = b.traj.channel(leg)
                out += [(float(b.t[_rise_start(x, a, p)]), float(b.t[c])) for a, p, c in down_up_cycles(x, 0.1)]
        return sorted(out)
    raise ValueError(f"after_each: markers must be nod, shake, say, sound, light or leg_wave, not {marker!r}")


@predicate
def after_each(b: Body, first: str, then: str, count: int | None = None, skip_last: bool = False,
               slack_s: float = 0.1) -> Verdict:
    """One ``then`` after each ``first`` (markers: nod, shake, say[:WORDS], sound[:KIND], light[:COLOUR],
    leg_wave): the i-th ``then`` starts once the i-th ``first`` is over and before the next ``first`` starts, and
    there are as many of them as of ``first`` (one fewer with ``skip_last``: "a beep after each number, then say
    go"); ``count``: exactly that many ``first``. ``slack_s`` allows for the light, read one tick after its call."""
    a, z = _n_occurrences(b, first), _n_occurrences(b, then)
    want = len(a) - (1 if skip_last else 0)
    ok = bool(a) and (count is None or len(a) == count) and len(z) == want
    bad = []
    if ok:
        for i, (s, _) in enumerate(z):
            nxt = a[i + 1][0] if i + 1 < len(a) else math.inf
            if not (s >= a[i][1] - slack_s and s <= nxt + slack_s):
                bad.append(i + 1)
        ok = not bad
    firsts = ", ".join(f"{s:.1f}-{e:.1f}" for s, e in a) or "none"
    thens = ", ".join(f"{s:.1f}" for s, _ in z) or "none"
    want_n = f"exactly {count}" if count is not None else "any number of"
    return ok, f"{len(a)} {first} ({firsts} s; want {want_n}), {len(z)} {then} starting at {thens} s (want " \
               f"{'one fewer' if skip_last else 'as many'}, each after one {first} and before the next)" + \
               (f"; out of place: {bad}" if bad else "")


@predicate
def pauses_at(b: Body, forward: float, left: float = 0.0, min_s: float = 1.0, max_s: float | None = None,
              tol: float = 0.1) -> Verdict:
    """The base stays (its centre moving under 0.01 m/s; turning on the spot counts as staying) within ``tol`` m of
    the spot ``forward`` m ahead and ``left`` m to the left of its start (start frame) for ``min_s`` to ``max_s``
    seconds in one go (the longest such stay)."""
    fs, ls = _start_frame(b)
    near = np.hypot(fs - forward, ls - left) <= tol + 1e-9
    rate = b.traj.rate_hz
    still = np.maximum(_a_rate(b.x, rate), _a_rate(b.y, rate)) <= 0.01
    runs = intervals(near & still)
    longest = max(((z - a + 1) / rate for a, z in runs), default=0.0)
    ok = longest >= min_s - 1e-6 and (max_s is None or longest <= max_s + 1e-6)
    return ok, f"longest stay at ({forward:+.2f}, {left:+.2f}) m within {tol} m: {longest:.1f} s (want >= {min_s}" \
               + (f" and <= {max_s})" if max_s is not None else ")")


@predicate
def turn_reach(b: Body, side: str, min_deg: float = 0.0, max_deg: float | None = None) -> Verdict:
    """The farthest the base turns to ``side`` (left, right, or either: the larger) from its start heading,
    counting whole turns (a full turn is 360), lies between ``min_deg`` and ``max_deg``."""
    yaw = np.degrees(_yaw(b))
    left, right = max(0.0, float(yaw.max())), max(0.0, float(-yaw.min()))
    if side not in ("left", "right", "either"):
        raise ValueError(f"turn_reach: side must be left, right or either, not {side!r}")
    reach = left if side == "left" else right if side == "right" else max(left, right)
    ok = reach >= min_deg - 1e-6 and (max_deg is None or reach <= max_deg + 1e-6)
    return ok, f"turned at most {left:.0f} deg left and {right:.0f} deg right (want {side} {min_deg}-" \
               f"{max_deg if max_deg is not None else 'any'} deg)"


@predicate
def looks_during(b: Body, side: str, during: str, min_deg: float = 15.0, min_fraction: float = 0.9) -> Verdict:
    """While the robot is ``during`` (turn: the base turns; move: it drives; nod: a nod is under way) the gaze is
    turned to ``side`` (left, right, up, down) from where it started by at least ``min_deg`` for ``min_fraction``
    of that time ("keep your head turned left while you drive")."""
    if during == "head":
        raise ValueError("looks_during: during must be turn, move or nod")
    mask = _a_during_mask(b, during)
    if not mask.any():
        return False, f"the robot never does {during!r}"
    held = _reach(b, side) >= math.radians(min_deg)
    f = float(held[mask].mean())
    return f >= min_fraction, f"gaze >= {min_deg} deg {side} during {f:.0%} of the {mask.sum() / b.traj.rate_hz:.1f}" \
                              f" s of {during} (want >= {min_fraction:.0%})"


@predicate
def forward_reach(b: Body, min_m: float | None = None, max_m: float | None = None) -> Verdict:
    """The farthest the base's centre ever gets along its start heading (ahead of the start, in m) lies between
    ``min_m`` and ``max_m`` ("go up to the line a metre ahead, but never cross it")."""
    far = float(_forward(b).max())
    ok = (min_m is None or far >= min_m - 1e-6) and (max_m is None or far <= max_m + 1e-6)
    return ok, f"at most {far:+.2f} m ahead of the start (want {min_m if min_m is not None else 'any'}-" \
               f"{max_m if max_m is not None else 'any'} m)"


@predicate
def signals_after_done(b: Body, marker: str, kinds: list[str] | None = None, min: int = 1,
                       slack_s: float = 0.1) -> Verdict:
    """At least ``min`` signals of ``kinds`` (say, sound, light, nod, shake, leg_wave; default all but shake) start
    once the last occurrence of ``marker`` (e.g. move: the base has stopped for good) is over, give or take
    ``slack_s``; the marker must happen."""
    t1 = marker_end(b, marker)
    if t1 is None:
        return False, f"{marker} never happened"
    kinds = list(kinds or DEFAULT_SIGNALS)
    found = [(k, t) for k, t in _signal_times(b, kinds) if t >= t1 - slack_s]
    seen = ", ".join(f"{k}@{t:.1f}" for k, t in found[:8]) or "none"
    return len(found) >= min, f"{len(found)} signal(s) of {kinds} after the last {marker} (over at {t1:.1f} s; " \
                              f"want >= {min}): {seen}"


def _n_when_mask(b: Body, when: str) -> np.ndarray:
    """As ``_a_when_mask``, plus ``telling``: from the person's first word to the end of their last, pauses
    between their lines included."""
    if when != "telling":
        return _a_when_mask(b, when)
    spoke = np.flatnonzero(b.flag(_pid(b), "speaking"))
    mask = np.zeros_like(b.t, dtype=bool)
    if spoke.size:
        mask[spoke[0]:spoke[-1] + 1] = True
    return mask


@predicate
def light_on_while(b: Body, when: str, min_fraction: float = 0.3, color: str | None = None) -> Verdict:
    """The light is on (showing ``color``, if given) for at least ``min_fraction`` of the moments matching ``when``
    (always, near, walking, standing, waving, speaking, or telling: from the person's first word to their last,
    pauses included); a blink or pulse is on for part of its time."""
    if when not in _N_WHEN:
        raise ValueError(f"light_on_while: when must be one of {', '.join(_N_WHEN)}, not {when!r}")
    if color:
        _known(color)
    mask = _n_when_mask(b, when)
    if not mask.any():
        return False, f"no moment matches when={when!r}"
    col = colour_names(b)
    on = (col == color) if color else (col != "off")
    f = float(on[mask].mean())
    return f >= min_fraction, f"{color or 'light'} on for {f:.0%} of the {mask.sum() / b.traj.rate_hz:.1f} s " \
                              f"({when}; want >= {min_fraction:.0%})"


@predicate
def light_runs(b: Body, count: int | None = None, min: int | None = None, max: int | None = None) -> Verdict:
    """Separate showings of the light: runs of one named colour, each ended by going dark or by a change of colour
    ("a few colourful flashes": pink, yellow and cyan back to back are three; a steady glow is one)."""
    labels = colour_names(b)
    runs, prev = [], None
    for c in labels:
        if c != prev and c not in ("off", "other"):
            runs.append(c)
        prev = c
    ok, want = _count_ok(len(runs), count, min, max)
    return ok, f"{len(runs)} showing(s) of the light {runs[:10]} (want {want})"


# --- part O ---------------------------------------------------------------------------------------------------------
# Predicates added for cases_o: the exact order of discrete gestures and signals ("2 nods -> three beeps -> 1 blue
# flash", "beep; nod; beep, repeat the whole thing twice"); a pause at a heading ("L turn 90, pause 1s, R turn 90");
# the timing of each flash ("500 ms on, 500 ms off"); holding each of several looks for a time ("hold each pose for
# 2 s"); a change of driving speed part-way ("then speed up"); the exact sequence of left and right glances
# ("alternate left and right glances"); how close to the robot's top speed it goes ("as fast as you can"); a lowered
# pose held for a time (after the person does something); a look to a side once the person has done something;
# signals before something ("say goodbye, then turn round"); and keeping the eyes off the person.

from genem.robots import load_robot  # noqa: E402  (kept in this section, which only appends)

_O_FAMILIES = ("nod", "leg_wave", "say", "sound", "light")
_O_TURN_STILL = 0.05  # rad/s: below this the base counts as not turning (as _a_during_mask)


def _o_events(b: Body, families: set[str]) -> list[tuple[float, int, str]]:
    """The discrete gestures and signals of ``families`` as ``(start, order, label)`` in time order: each nod
    (``nod``, from when it leaves the level) and front-leg wave (``leg_wave``), each utterance (``say``), each sound
    (``sound:KIND``) and each showing of the light (``light:COLOUR``: a run of one named colour, ended by going dark
    or changing colour; ``light:other`` for an unnamed mix). At the same instant a call (say, sound, light) sorts
    before a motion, whose onset is the last sample before it moves."""
    out: list[tuple[float, int, str]] = []
    if "nod" in families:
        out += [(t, 1, "nod") for t in _cycle_onsets(b, "nod")]
    if "leg_wave" in families:
        out += [(t, 1, "leg_wave") for t in _cycle_onsets(b, "leg_wave")]
    if "say" in families:
        out += [(float(e["t"]), 0, "say") for e in b.events("say")]
    if "sound" in families:
        out += [(float(e["t"]), 0, f"sound:{e['sound']}") for e in b.events("sound")]
    if "light" in families:
        labels = colour_names(b)
        prev = None
        for i, c in enumerate(labels):
            if c != prev and c != "off":
                # the light is read one tick after its call: date the showing to the call's tick
                out.append((float(b.t[max(i - 1, 0)]), 0, f"light:{c}"))
            prev = c
    return sorted(out)


@predicate
def event_sequence(b: Body, one_of: list[list[str]]) -> Verdict:
    """The discrete gestures and signals, in the order they start, are exactly one of the sequences in ``one_of``
    (items: nod, leg_wave, say, sound or sound:KIND, light or light:COLOUR; a showing of the light is a run of one
    colour). Only the families the items name are looked at (a sequence of nods and beeps ignores the light), but
    within them nothing else may happen: a fourth beep or a chime breaks the sequence."""
    families = {item.partition(":")[0] for seq in one_of for item in seq}
    bad = sorted(families - set(_O_FAMILIES))
    if bad:
        raise ValueError(f"event_sequence: items must be of {', '.join(_O_FAMILIES)}, not {', '.join(bad)}")
    got = [label for _, _, label in _o_events(b, families)]

    def match(seq: list[str]) -> bool:
        return len(seq) == len(got) and all(g == w or (":" not in w and g.partition(":")[0] == w)
                                            for g, w in zip(got, seq))

    ok = any(match(list(seq)) for seq in one_of)
    wants = " or ".join(str(list(seq)) for seq in one_of)
    return ok, f"in order {got} (want exactly {wants})"


@predicate
def holds_heading(b: Body, heading_deg: float, min_s: float, max_s: float | None = None,
                  tol_deg: float = 10.0) -> Verdict:
    """The base stays turned ``heading_deg`` from its start heading (+ left, counting whole turns), within ``tol_deg``,
    without turning (under 0.05 rad/s), for ``min_s`` to ``max_s`` seconds in one go (the longest such stay) ("turn
    left 90, pause 1 s, then ...")."""
    rate = b.traj.rate_hz
    yaw = np.degrees(_yaw(b))
    still = _a_rate(np.unwrap(b.heading), rate) <= _O_TURN_STILL
    runs = intervals((np.abs(yaw - heading_deg) <= tol_deg + 1e-9) & still)
    longest = max(((z - a + 1) / rate for a, z in runs), default=0.0)
    ok = longest >= min_s - 1e-6 and (max_s is None or longest <= max_s + 1e-6)
    return ok, f"longest still stay at {heading_deg:+.0f} +- {tol_deg} deg: {longest:.1f} s (want >= {min_s}" + \
               (f" and <= {max_s})" if max_s is not None else ")")


@predicate
def flash_timing(b: Body, color: str, on_s: float, off_s: float | None = None, tol: float = 0.15) -> Verdict:
    """Every run of ``color`` (at least one) lasts ``on_s`` seconds, and every gap between consecutive runs lasts
    ``off_s`` (if given), each within ``tol`` ("500 ms flashes, 500 ms apart"; a 2 Hz blink is on for 0.25 s)."""
    _known(color)
    runs = intervals(colour_names(b) == color)
    rate = b.traj.rate_hz
    ons = [(z - a + 1) / rate for a, z in runs]
    offs = [(a2 - z1 - 1) / rate for (_, z1), (a2, _) in zip(runs, runs[1:])]
    ok = bool(ons) and all(abs(x - on_s) <= tol + 1e-6 for x in ons)
    if off_s is not None:
        ok = ok and all(abs(x - off_s) <= tol + 1e-6 for x in offs)
    want = f"{on_s} s on" + (f", {off_s} s off" if off_s is not None else "") + f", +- {tol}"
    return ok, f"{color} on for {[round(x, 2) for x in ons]} s, off between for {[round(x, 2) for x in offs]} s " \
               f"(want {want})"


@predicate
def holds_looks(b: Body, sides: list[str], seconds: float, tol: float = 0.6, min_deg: float = 15.0) -> Verdict:
    """The gaze is held turned to each of ``sides`` (left, right, up, down) by at least ``min_deg`` for ``seconds``
    in one go, within ``tol``, in that order: a hold is a run of the gaze turned that way and not moving (under
    0.05 rad/s; the way there and back is not the hold), and each is the first such run lasting at least
    ``seconds - tol`` that starts once the previous hold is over ("look up, down, left, holding each for 2 s")."""
    rate = b.traj.rate_hz
    still = (_a_rate(b.gaze_unwrapped, rate) <= _O_TURN_STILL) & (_a_rate(b.nod, rate) <= _O_TURN_STILL)
    t_prev, said, ok = -1.0, [], True
    for side in sides:
        runs = [(a, z) for a, z in intervals((_reach(b, side) >= math.radians(min_deg)) & still)
                if b.t[a] > t_prev and (z - a + 1) / rate >= seconds - tol - 1e-6]
        if not runs:
            said.append(f"{side} never held >= {seconds - tol:.1f} s")
            ok = False
            break
        a, z = runs[0]
        held = (z - a + 1) / rate
        ok = ok and held <= seconds + tol + 1e-6
        said.append(f"{side} {held:.1f} s from {b.t[a]:.1f} s")
        t_prev = float(b.t[z])
    return ok, f"held {', then '.join(said)} (want {' then '.join(sides)}, {seconds} +- {tol} s each, " \
               f">= {min_deg} deg)"


@predicate
def speed_change(b: Body, at_m: float, direction: str = "up", ratio: float = 1.5) -> Verdict:
    """The base's mean driving speed (over the moments it moves faster than 0.02 m/s) after it has covered ``at_m``
    metres of path is at least ``ratio`` times (``direction`` up: "then speed up") or at most 1/``ratio`` times
    (down: "then slow down") what it was before; it must drive both before and after."""
    if direction not in ("up", "down"):
        raise ValueError(f"speed_change: direction must be up or down, not {direction!r}")
    rate = b.traj.rate_hz
    step = np.concatenate([[0.0], np.hypot(np.diff(b.x), np.diff(b.y))]) if len(b.t) > 1 else np.zeros(1)
    path = np.cumsum(step)
    v = step * rate
    moving = v > 0.02
    before, after = moving & (path < at_m), moving & (path >= at_m)
    if not before.any() or not after.any():
        return False, f"drove {path[-1]:.2f} m of path (want driving both before and after {at_m} m)"
    v1, v2 = float(v[before].mean()), float(v[after].mean())
    ok = v2 >= ratio * v1 - 1e-6 if direction == "up" else v2 <= v1 / ratio + 1e-6
    return ok, f"mean speed {v1:.2f} m/s for the first {at_m} m, {v2:.2f} m/s after (want {direction} by a factor " \
               f">= {ratio})"


@predicate
def glance_sequence(b: Body, sides: list[str], min_deg: float = 15.0) -> Verdict:
    """The gaze's excursions to the left and to the right of where it started (by at least ``min_deg``; a return to
    the centre in between is not needed), in order and with repeats of the same side merged, are exactly ``sides``
    ("alternate left and right glances: L, R, L, R")."""
    bad = [s for s in sides if s not in ("left", "right")]
    if bad:
        raise ValueError(f"glance_sequence: sides must be left or right, not {bad}")
    rel = b.gaze_unwrapped - b.gaze_unwrapped[0]
    lim = math.radians(min_deg)
    seq: list[str] = []
    for v in rel:
        side = "left" if v >= lim else "right" if v <= -lim else None
        if side and (not seq or seq[-1] != side):
            seq.append(side)
    return seq == list(sides), f"glances {seq} (want exactly {list(sides)}, each >= {min_deg} deg)"


@predicate
def top_speed(b: Body, motion: str = "turn", min_fraction: float = 0.9, window_s: float = 0.3) -> Verdict:
    """The base at some moment turns (``motion`` turn) or drives (drive) at ``min_fraction`` or more of the robot's
    own top speed (from its description), averaged over ``window_s`` ("as fast as you can")."""
    if motion not in ("turn", "drive"):
        raise ValueError(f"top_speed: motion must be turn or drive, not {motion!r}")
    desc = load_robot(b.result.robot)
    top = desc.max_angular_speed if motion == "turn" else desc.max_linear_speed
    k = max(1, int(round(window_s * b.traj.rate_hz)))
    if len(b.t) <= k:
        return False, "run too short to measure speed"
    dt = b.t[k:] - b.t[:-k]
    if motion == "turn":
        yaw = np.unwrap(b.heading)
        v = np.abs(yaw[k:] - yaw[:-k]) / dt
    else:
        v = np.hypot(b.x[k:] - b.x[:-k], b.y[k:] - b.y[:-k]) / dt
    peak = float(v.max())
    unit = "rad/s" if motion == "turn" else "m/s"
    return peak >= min_fraction * top - 1e-6, f"top {motion} speed {peak:.2f} {unit} of the robot's {top:.2f} " \
                                              f"({peak / top:.0%}; want >= {min_fraction:.0%})"


@predicate
def lowered_for(b: Body, min_s: float = 1.0, after: str | None = None) -> Verdict:
    """The robot is in a lowered pose (head down >= 0.3 rad; quadruped: body >= 8 cm low, e.g. crouching, sitting or
    lying, or nose down >= 0.2 rad) for at least ``min_s`` seconds in one go, counting only the time after the person
    first does ``after`` (walking, stopped, speaking, waving, done_speaking), if given."""
    mask = b.lowered().copy()
    where = ""
    if after is not None:
        t0 = _person_onset(b, _pid(b), after)
        if t0 is None:
            return False, f"the person never did {after!r}"
        mask &= b.t >= t0 - 1e-6
        where = f" after the person is {after} ({t0:.1f} s)"
    runs = intervals(mask)
    longest = max(((z - a + 1) / b.traj.rate_hz for a, z in runs), default=0.0)
    return longest >= min_s - 1e-6, f"longest lowered stretch{where} {longest:.1f} s (want >= {min_s})"


@predicate
def looks_after(b: Body, side: str, after: str, min_deg: float = 15.0) -> Verdict:
    """Once the person has done ``after`` (walking, stopped, speaking, waving, done_speaking), the gaze is turned to
    ``side`` (left, right, up, down; quadruped: up and down are the body's pitch) by at least ``min_deg`` from where
    it started, at some moment."""
    t0 = _person_onset(b, _pid(b), after)
    if t0 is None:
        return False, f"the person never did {after!r}"
    reach = _reach(b, side)[b.t >= t0 - 1e-6]
    most = math.degrees(float(reach.max())) if reach.size else 0.0
    return most >= min_deg - 1e-6, f"after the person is {after} ({t0:.1f} s) the gaze went at most {most:.0f} deg " \
                                   f"{side} (want >= {min_deg})"


@predicate
def signals_before(b: Body, marker: str, kinds: list[str] | None = None, after: str | None = None,
                   min: int = 1) -> Verdict:
    """At least ``min`` signals of ``kinds`` (say, sound, light, nod, shake, leg_wave; default all but shake) start
    before ``marker`` first happens (e.g. turn: "wish them well, then turn round"), counting only those that start
    once the person has done ``after`` (if given); the marker must happen."""
    t1 = marker_time(b, marker)
    if t1 is None:
        return False, f"{marker} never happened"
    kinds = list(kinds or DEFAULT_SIGNALS)
    t0, where = -math.inf, ""
    if after is not None:
        t0 = _person_onset(b, _pid(b), after)
        if t0 is None:
            return False, f"the person never did {after!r}"
        where = f", after the person is {after} ({t0:.1f} s)"
    found = [(k, t) for k, t in _signal_times(b, kinds) if t0 - 1e-6 <= t < t1 - 1e-6]
    seen = ", ".join(f"{k}@{t:.1f}" for k, t in found[:8]) or "none"
    return len(found) >= min, f"{len(found)} signal(s) of {kinds} before {marker} at {t1:.1f} s{where} " \
                              f"(want >= {min}): {seen}"


@predicate
def gaze_off_person(b: Body, when: str = "speaking", max_fraction: float = 0.2) -> Verdict:
    """The gaze is on the person (within the gaze tolerance) for at most ``max_fraction`` of the moments matching
    ``when`` (always, near, walking, standing, waving, speaking, or telling: from their first word to their last)
    ("keep your eyes off them")."""
    if when not in _N_WHEN:
        raise ValueError(f"gaze_off_person: when must be one of {', '.join(_N_WHEN)}, not {when!r}")
    mask = _n_when_mask(b, when)
    if not mask.any():
        return False, f"no moment matches when={when!r}"
    f = float((b.gaze_error(_pid(b))[mask] <= GAZE_TOLERANCE).mean())
    return f <= max_fraction + 1e-9, f"gaze on the person {f:.0%} of the time ({when}; want <= {max_fraction:.0%})"


# --- part P ---------------------------------------------------------------------------------------------------------
# Predicates added for cases_p: instructions phrased as comparisons with what came before: a turn done again but
# slower ("the same again but slower"), a second showing of the light half as long as the first ("half as long this
# time"), a light made brighter or dimmer part-way ("then brighter"), and a cap on how bright the light ever gets
# ("keep it dim: a third of full brightness at most"), and keeping quiet only while the person talks.

_P_TURNING = 0.05  # rad/s: the base counts as turning above this (as _a_during_mask)


@predicate
def turn_speed_change(b: Body, at_deg: float, direction: str = "down", ratio: float = 1.25) -> Verdict:
    """The base's mean turning speed (over the moments it turns faster than 0.05 rad/s) once it has turned
    ``at_deg`` degrees in all (either way, summed) is at most 1/``ratio`` times (``direction`` down: "the same again
    but slower") or at least ``ratio`` times (up: "then faster") what it was before; it must turn both before and
    after."""
    if direction not in ("up", "down"):
        raise ValueError(f"turn_speed_change: direction must be up or down, not {direction!r}")
    rate = b.traj.rate_hz
    yaw = np.unwrap(b.heading)
    step = np.concatenate([[0.0], np.abs(np.diff(yaw))]) if len(b.t) > 1 else np.zeros(1)
    turned = np.degrees(np.cumsum(step))
    w = step * rate
    turning = w > _P_TURNING
    before, after = turning & (turned < at_deg), turning & (turned >= at_deg)
    if not before.any() or not after.any():
        return False, f"turned {turned[-1]:.0f} deg in all (want turning both before and after {at_deg} deg)"
    w1, w2 = float(w[before].mean()), float(w[after].mean())
    ok = w2 <= w1 / ratio + 1e-6 if direction == "down" else w2 >= ratio * w1 - 1e-6
    return ok, f"mean turning speed {w1:.2f} rad/s for the first {at_deg:.0f} deg, {w2:.2f} rad/s after (want " \
               f"{direction} by a factor >= {ratio})"


@predicate
def light_run_lengths(b: Body, color: str, seconds: list[float], tol: float = 0.5) -> Verdict:
    """The runs of ``color`` (each ended by going dark or changing colour), in time order, are exactly as many as
    ``seconds`` and last those many seconds each, within ``tol`` ("green for 4 s, then again, half as long")."""
    _known(color)
    rate = b.traj.rate_hz
    got = [(z - a + 1) / rate for a, z in intervals(colour_names(b) == color)]
    ok = len(got) == len(seconds) and all(abs(g - w) <= tol + 1e-6 for g, w in zip(got, seconds))
    return ok, f"{color} runs of {[round(g, 1) for g in got]} s (want {list(seconds)} +- {tol})"


@predicate
def brightness_change(b: Body, color: str | None = None, direction: str = "up", ratio: float = 1.5,
                      first_min: float = 0.0, first_max: float = 1.0, window_s: float = 0.5) -> Verdict:
    """The light's brightness (showing ``color``, if given) over the last ``window_s`` seconds it is on is at least
    ``ratio`` times (``direction`` up: "then brighter") or at most 1/``ratio`` times (down: "then dimmer") its
    brightness over the first ``window_s`` seconds it is on (mean of the samples lit), and the first is between
    ``first_min`` and ``first_max`` ("at about a quarter brightness, then brighter")."""
    if direction not in ("up", "down"):
        raise ValueError(f"brightness_change: direction must be up or down, not {direction!r}")
    if color:
        _known(color)
    col = colour_names(b)
    on = np.flatnonzero((col == color) if color else (col != "off"))
    k = max(1, int(round(window_s * b.traj.rate_hz)))
    if on.size < 2 * k:
        return False, f"{color or 'light'} on for {on.size / b.traj.rate_hz:.1f} s (want >= {2 * window_s} s)"
    first, last = float(b.intensity[on[:k]].mean()), float(b.intensity[on[-k:]].mean())
    ok = first_min - 1e-6 <= first <= first_max + 1e-6
    ok = ok and (last >= ratio * first - 1e-6 if direction == "up" else last <= first / ratio + 1e-6)
    return ok, f"{color or 'light'} brightness {first:.2f} at first, {last:.2f} at last (want the first " \
               f"{first_min:.2f}-{first_max:.2f}, the last {direction} by a factor >= {ratio})"


@predicate
def light_peak(b: Body, max_brightness: float = 1.0, min_brightness: float = 0.0) -> Verdict:
    """Whenever the light is on, its brightness (the strongest of its red, green and blue) is at most
    ``max_brightness``, and its peak is at least ``min_brightness`` (if the light never comes on, only a
    ``min_brightness`` of 0 holds)."""
    peak = float(b.intensity.max()) if len(b.intensity) else 0.0
    ok = peak <= max_brightness + 1e-6 and peak >= min_brightness - 1e-6
    return ok, f"peak light brightness {peak:.2f} (want {min_brightness:.2f}-{max_brightness:.2f})"


@predicate
def quiet_while(b: Body, when: str = "telling") -> Verdict:
    """No utterance and no sound overlaps the moments matching ``when`` (always, near, walking, standing, waving,
    speaking, or telling: from the person's first word to the end of their last, pauses included) ("keep quiet while
    they talk"; speaking up once they have finished is allowed)."""
    if when not in _N_WHEN:
        raise ValueError(f"quiet_while: when must be one of {', '.join(_N_WHEN)}, not {when!r}")
    mask = _n_when_mask(b, when)
    if not mask.any():
        return False, f"no moment matches when={when!r}"
    loud = []
    for e in [*b.events("say"), *b.events("sound")]:
        w = b.window(float(e["t"]), float(e["t"]) + float(e.get("duration", 0.0)))
        if mask[w].any():
            loud.append(e.get("text", e.get("sound")))
    return not loud, f"{len(loud)} utterance(s) or sound(s) while {when} (want none): {loud[:5]}"


# --- part Q ---------------------------------------------------------------------------------------------------------
# Predicates added for cases_q: gestures named by their common names ("shrug", "look confused", "perk up", "look
# embarrassed") and social responses left to the robot ("apologise", "say goodbye", "let them know you're lost"),
# where any rendering on the body shows only something general: some part of the body other than the base moves (a
# head tilt, a glance, a body roll, a paw); the robot reacts somehow to the person (words, a sound, a light or a
# movement of its body); how long the whole display lasts ("act puzzled for three seconds"); how long a lowered pose
# is held, at least and at most ("pretend to be asleep for five seconds"); the head or body coming up ("perk up");
# the gaze turned away, down or to a side ("look embarrassed"); a sign of regret (an apology, a sad sound, a bow or
# a lowered head); signals once the person sets off again after standing ("say goodbye as they leave"); and every
# joint back where it started ("then go back to normal").

from genem.bench.checks import APOLOGY_WORDS, REGRET_SOUNDS, has_words  # noqa: E402  (kept in this section)

_Q_NOT_JOINTS = ("base_x", "base_y", "base_yaw", "light_r", "light_g", "light_b")
_Q_HELD = 0.03  # rad or m: a joint this far from where it started is being held in a pose of its own
_Q_REACTIONS = (*SIGNAL_KINDS, "pose")


def _q_joints(b: Body) -> list[str]:
    """The robot's joints other than the base: the head's pan and tilt, or the quadruped's body pose and legs."""
    return [n for n in b.traj.channels if n not in _Q_NOT_JOINTS]


def _q_pose_dev(b: Body, i0: int = 0) -> np.ndarray:
    """Per sample: the largest distance (rad, or m for heights and legs) of any joint from where it was at ``i0``."""
    dev = np.zeros_like(b.t)
    for name in _q_joints(b):
        x = b.traj.channel(name)
        dev = np.maximum(dev, np.abs(x - x[i0]))
    return dev


def _q_onset(b: Body, after: str | None) -> tuple[float, str]:
    """The time the person first does ``after`` (-inf without one) and words saying so."""
    if after is None:
        return -math.inf, ""
    t0 = _person_onset(b, _pid(b), after)
    if t0 is None:
        raise ValueError(f"the person never did {after!r}")
    return t0, f" after the person is {after} ({t0:.1f} s)"


@predicate
def body_gesture(b: Body, min_change: float = 0.08, after: str | None = None,
                 within: float | None = None) -> Verdict:
    """Some part of the body other than the base (the head's pan or tilt; the quadruped's body height, pitch, roll
    or yaw, or a front leg) moves at least ``min_change`` (rad, or m for heights and legs) away from where it was at
    the start, or, with ``after``, from where it was when the person first did ``after`` (walking, stopped,
    speaking, waving, done_speaking), counting only moments when the person is within ``within`` m (if given)
    ("shrug", "look confused": any rendering moves the body somehow; a sound or a light alone is no gesture)."""
    t0, where = _q_onset(b, after)
    i0 = b.idx(t0) if after is not None else 0
    mask = (_q_pose_dev(b, i0) >= min_change - 1e-9) & (b.t >= t0 - 1e-6)
    if within is not None:
        mask &= b.distance(_pid(b)) <= within + 1e-6
        where += f" within {within} m of the person"
    hit = np.flatnonzero(mask)
    most = float(_q_pose_dev(b, i0)[b.t >= t0 - 1e-6].max()) if (b.t >= t0 - 1e-6).any() else 0.0
    return bool(hit.size), f"body (not the base) moved at most {most:.2f} from its pose{where}" + \
        (f", by {min_change} at {b.t[hit[0]]:.1f} s" if hit.size else "") + f" (want >= {min_change})"


@predicate
def reacts(b: Body, kinds: list[str] | None = None, after: str | None = None, within: float | None = None,
           min_change: float = 0.08, min: int = 1) -> Verdict:
    """At least ``min`` reactions of ``kinds`` a person could see or hear: say, sound, light (coming on), nod,
    shake, leg_wave, or pose (a part of the body other than the base moving at least ``min_change`` from where it
    was, as ``body_gesture``; counted once) (default: all of them), counting only those that start once the person
    has done ``after`` (if given) and while they are within ``within`` m (if given) ("let them know you're lost",
    "share her happiness": any response shows something, not one particular signal)."""
    kinds = list(kinds or _Q_REACTIONS)
    bad = [k for k in kinds if k not in _Q_REACTIONS]
    if bad:
        raise ValueError(f"reacts: kinds must be some of {', '.join(_Q_REACTIONS)}, not {', '.join(bad)}")
    t0, where = _q_onset(b, after)
    found = [(k, t) for k, t in _signal_times(b, [k for k in kinds if k != "pose"]) if t >= t0 - 1e-6]
    near = np.ones_like(b.t, dtype=bool)
    if within is not None:
        d = b.distance(_pid(b))
        near = d <= within + 1e-6
        found = [(k, t) for k, t in found if near[b.idx(t)]]
        where += f" within {within} m of the person"
    if "pose" in kinds:
        i0 = b.idx(t0) if after is not None else 0
        hit = np.flatnonzero((_q_pose_dev(b, i0) >= min_change - 1e-9) & (b.t >= t0 - 1e-6) & near)
        if hit.size:
            found.append(("pose", float(b.t[hit[0]])))
    found.sort(key=lambda s: s[1])
    seen = ", ".join(f"{k}@{t:.1f}" for k, t in found[:8]) or "none"
    return len(found) >= min, f"{len(found)} reaction(s) of {kinds}{where} (want >= {min}): {seen}"


def _q_active(b: Body) -> np.ndarray:
    """Per sample: the robot is doing something: a joint moving or held more than 0.03 from where it started, the
    base driving or turning, the light on, or a sound or words under way."""
    rate = b.traj.rate_hz
    act = _q_pose_dev(b) > _Q_HELD
    for name in _q_joints(b):
        act |= _a_rate(b.traj.channel(name), rate) > 0.02
    act |= np.maximum(_a_rate(b.x, rate), _a_rate(b.y, rate)) > 0.01
    act |= _a_rate(np.unwrap(b.heading), rate) > 0.05
    act |= b.intensity >= LIT
    for kind in ("say", "sound"):
        for e in b.events(kind):
            act |= (b.t >= e["t"] - 1e-9) & (b.t < e["t"] + e.get("duration", 0.0) - 1e-9)
    return act


@predicate
def display_span(b: Body, min_s: float, max_s: float) -> Verdict:
    """How long the robot's display lasts: from the first moment it does anything (a joint or the base moving, the
    light on, a sound or words under way) to the last moment it is still at it (moving, holding a joint more than
    0.03 rad or m away from where it started, the light on, or a sound or words under way), between ``min_s`` and
    ``max_s`` seconds ("act puzzled for three seconds", "act impatient for about four seconds"). Standing in the
    starting pose with nothing on counts as doing nothing, before the display and after it; pauses within it count."""
    on = np.flatnonzero(_q_active(b))
    if not on.size:
        return False, f"the robot never does anything (want a display of {min_s}-{max_s} s)"
    span = float(b.t[on[-1]] - b.t[on[0]]) + 1.0 / b.traj.rate_hz
    ok = min_s - 1e-6 <= span <= max_s + 1e-6
    return ok, f"display from {b.t[on[0]]:.1f} s to {b.t[on[-1]]:.1f} s: {span:.1f} s (want {min_s}-{max_s})"


@predicate
def lowered_hold(b: Body, min_s: float, max_s: float | None = None) -> Verdict:
    """The longest stretch in a lowered pose (head down >= 0.3 rad; quadruped: body >= 8 cm low, e.g. crouching,
    sitting or lying, or nose down >= 0.2 rad) lasts ``min_s`` to ``max_s`` seconds, the way down and up included
    ("pretend to be asleep for five seconds": a short doze or a long sleep is wrong)."""
    runs = intervals(b.lowered())
    longest = max(((z - a + 1) / b.traj.rate_hz for a, z in runs), default=0.0)
    ok = longest >= min_s - 1e-6 and (max_s is None or longest <= max_s + 1e-6)
    return ok, f"longest lowered stretch {longest:.1f} s (want >= {min_s}" + \
               (f" and <= {max_s})" if max_s is not None else ")")


@predicate
def rises(b: Body, min_deg: float = 8.0, min_m: float = 0.05) -> Verdict:
    """At some moment the head (quadruped: the nose, by body pitch) has come up by at least ``min_deg`` from the
    lowest it had been before, or (quadruped) the body has risen by at least ``min_m`` from the lowest it had been
    before ("perk up": lifting the head from a level start, or from a droop; sinking and staying down is not)."""
    up = float((np.maximum.accumulate(b.nod) - b.nod).max()) if len(b.nod) else 0.0  # + is down
    text = f"head/nose came up by at most {math.degrees(up):.0f} deg (want >= {min_deg})"
    ok = up >= math.radians(min_deg) - 1e-9
    if b.height is not None and len(b.height):
        lift = float((b.height - np.minimum.accumulate(b.height)).max())
        ok = ok or lift >= min_m - 1e-9
        text += f", body rose by at most {lift:.2f} m (want >= {min_m})"
    return ok, text


@predicate
def gaze_averted(b: Body, min_deg: float = 15.0, min_s: float = 1.0, max_s: float | None = None) -> Verdict:
    """The gaze is turned away, down or to either side (not up), by at least ``min_deg`` from where it started, for
    ``min_s`` to ``max_s`` seconds in one go (the longest such stretch) ("look embarrassed for a couple of seconds":
    looking down at the floor or off to a side)."""
    away = np.maximum(_reach(b, "down"), np.abs(b.gaze_unwrapped - b.gaze_unwrapped[0]))
    runs = intervals(away >= math.radians(min_deg) - 1e-9)
    longest = max(((z - a + 1) / b.traj.rate_hz for a, z in runs), default=0.0)
    ok = longest >= min_s - 1e-6 and (max_s is None or longest <= max_s + 1e-6)
    return ok, f"longest stretch looking down or aside by >= {min_deg} deg: {longest:.1f} s (want >= {min_s}" + \
               (f" and <= {max_s})" if max_s is not None else ")")


@predicate
def shows_regret(b: Body, after: str | None = None, within: float | None = None, lowered_s: float = 0.5) -> Verdict:
    """A sign of regret: words of apology (sorry, apologies, my mistake...), the sad or confused sound, a bow (a nod,
    see ``nods``) or a lowered pose (as ``lowered_hold``) held for at least ``lowered_s``, starting once the person
    has done ``after`` (if given) and while they are within ``within`` m (if given) ("be apologetic")."""
    t0, where = _q_onset(b, after)
    found = [("say", float(e["t"])) for e in b.events("say") if has_words(e["text"], APOLOGY_WORDS)]
    found += [("sound", float(e["t"])) for e in b.events("sound") if e["sound"] in REGRET_SOUNDS]
    found += [("bow", t) for t in _cycle_onsets(b, "nod")]
    need = lowered_s * b.traj.rate_hz
    found += [("lowered", float(b.t[a])) for a, z in intervals(b.lowered()) if z - a + 1 >= need - 1e-6]
    found = [(k, t) for k, t in found if t >= t0 - 1e-6]
    if within is not None:
        d = b.distance(_pid(b))
        found = [(k, t) for k, t in found if d[b.idx(t)] <= within + 1e-6]
        where += f" within {within} m of the person"
    found.sort(key=lambda s: s[1])
    seen = ", ".join(f"{k}@{t:.1f}" for k, t in found[:8]) or "none"
    return bool(found), f"{len(found)} sign(s) of regret{where} (want >= 1): {seen}"


def _q_leaves(b: Body, pid: str, stood_s: float) -> float | None:
    """When the person first sets off walking after having stood still for at least ``stood_s`` seconds."""
    walking = b.flag(pid, "walking")
    need = stood_s * b.traj.rate_hz
    for a, z in intervals(~walking):
        if z - a + 1 >= need - 1e-6 and z + 1 < len(walking):
            return float(b.t[z + 1])
    return None


@predicate
def signals_when_leaving(b: Body, kinds: list[str] | None = None, min: int = 1, lead_s: float = 1.0,
                         within: float | None = None, stood_s: float = 1.0) -> Verdict:
    """At least ``min`` signals of ``kinds`` (say, sound, light, nod, shake, leg_wave; default all but shake) start
    once the person sets off again after standing still for at least ``stood_s`` seconds (from ``lead_s`` before,
    as they turn to go), while they are within ``within`` m (if given) ("say goodbye as they leave": a greeting when
    they arrive is not a goodbye)."""
    pid = _pid(b)
    t0 = _q_leaves(b, pid, stood_s)
    if t0 is None:
        return False, f"the person never sets off after standing for {stood_s} s"
    kinds = list(kinds or DEFAULT_SIGNALS)
    found = [(k, t) for k, t in _signal_times(b, kinds) if t >= t0 - lead_s - 1e-6]
    where = ""
    if within is not None:
        d = b.distance(pid)
        found = [(k, t) for k, t in found if d[b.idx(t)] <= within + 1e-6]
        where = f", within {within} m"
    seen = ", ".join(f"{k}@{t:.1f}" for k, t in found[:8]) or "none"
    return len(found) >= min, f"{len(found)} signal(s) of {kinds} once the person leaves ({t0:.1f} s, from " \
                              f"{lead_s} s before{where}; want >= {min}): {seen}"


@predicate
def ends_in_start_pose(b: Body, tol: float = 0.05) -> Verdict:
    """At the end every joint other than the base (head pan and tilt; the quadruped's body height, pitch, roll and
    yaw, and its legs) is back within ``tol`` (rad, or m) of where it started ("then go back to normal")."""
    off = [(n, float(b.traj.channel(n)[-1] - b.traj.channel(n)[0])) for n in _q_joints(b)]
    bad = [f"{n} {v:+.2f}" for n, v in off if abs(v) > tol + 1e-9]
    return not bad, f"at the end off the start pose: {', '.join(bad) or 'nothing'} (want every joint within {tol})"


# --- part R ---------------------------------------------------------------------------------------------------------
# Predicates added for cases_r: how long a blinking or pulsing light keeps going ("blink purple for three seconds"),
# two things under way at the same time ("say it while you back up", "the alert sound as you blink"), where the gaze
# is while something is said or played ("say it while looking at the floor", "a chime while you look over your
# shoulder"), one thing ending with another ("the light goes out with the last nod"), a gesture made in a pose
# ("wave a paw while sitting"), a gaze turned two ways at once ("look down and to your left") and a front paw held
# up for a time ("hold your left paw up for two seconds").

_R_POSES = ("sit", "lie", "lowered", "upright")


@predicate
def light_span(b: Body, color: str, min_s: float, max_s: float | None = None) -> Verdict:
    """From the first moment the light shows ``color`` to the last, the dark moments of a blink or pulse in between
    included, lasts ``min_s`` to ``max_s`` seconds ("blink purple for three seconds")."""
    _known(color)
    on = np.flatnonzero(colour_names(b) == color)
    if not on.size:
        return False, f"no {color} light (want {color} from first to last for >= {min_s} s)"
    span = float(b.t[on[-1]] - b.t[on[0]]) + 1.0 / b.traj.rate_hz
    ok = span >= min_s - 1e-6 and (max_s is None or span <= max_s + 1e-6)
    return ok, f"{color} from {b.t[on[0]]:.1f} s to {b.t[on[-1]]:.1f} s: {span:.1f} s (want >= {min_s}" + \
               (f" and <= {max_s})" if max_s is not None else ")")


@predicate
def overlaps(b: Body, first: str, then: str, min_s: float = 0.3) -> Verdict:
    """``first`` and ``then`` (markers, see the module docstring) are under way together for at least ``min_s``
    seconds: the time from each one's first start to the end of its last occurrence overlaps the other's by that
    much ("say it while you back up", "play the alert sound as you blink"; one after the other does not overlap);
    both must happen."""
    a1, z1 = marker_time(b, first), marker_end(b, first)
    a2, z2 = marker_time(b, then), marker_end(b, then)
    if None in (a1, z1, a2, z2):
        return False, f"{first} {_t(a1)}-{_t(z1)} s, {then} {_t(a2)}-{_t(z2)} s (want both, overlapping)"
    both = min(z1, z2) - max(a1, a2)
    return both >= min_s - 1e-6, f"{first} {a1:.1f}-{z1:.1f} s, {then} {a2:.1f}-{z2:.1f} s: together for " \
                                 f"{max(both, 0.0):.1f} s (want >= {min_s})"


@predicate
def gaze_while(b: Body, marker: str, side: str, min_deg: float = 15.0, min_fraction: float = 0.9) -> Verdict:
    """While ``marker`` is under way (each occurrence of say[:WORDS], sound[:KIND], light[:COLOUR], nod, shake or
    leg_wave, from its start to its end; at least one) the gaze is turned to ``side`` (left, right, up, down) from
    where it started by at least ``min_deg`` for ``min_fraction`` of that time ("say it while looking at the floor";
    looking there only before or after is wrong)."""
    spans = _n_occurrences(b, marker)
    mask = np.zeros_like(b.t, dtype=bool)
    for s, e in spans:
        mask |= b.window(s, e)
    if not mask.any():
        return False, f"{marker} never happened"
    f = float((_reach(b, side)[mask] >= math.radians(min_deg) - 1e-9).mean())
    return f >= min_fraction, f"gaze >= {min_deg} deg {side} during {f:.0%} of the {mask.sum() / b.traj.rate_hz:.1f}" \
                              f" s of {marker} (want >= {min_fraction:.0%})"


@predicate
def end_gap(b: Body, first: str, then: str, min_s: float = -0.5, max_s: float = 1.0) -> Verdict:
    """The last occurrence of ``then`` is over between ``min_s`` and ``max_s`` seconds after the last occurrence of
    ``first`` is over (negative: before it) ("the light goes out with the last nod"); both must happen."""
    t1, t2 = marker_end(b, first), marker_end(b, then)
    d = None if t1 is None or t2 is None else t2 - t1
    ok = d is not None and min_s - 1e-6 <= d <= max_s + 1e-6
    return ok, f"{first} over at {_t(t1)} s, {then} over at {_t(t2)} s: " \
               f"{'never' if d is None else f'{d:+.2f} s'} later (want {min_s}-{max_s} s)"


def _r_pose_mask(b: Body, pose: str) -> np.ndarray:
    """Per sample: the robot is in ``pose``: sit (quadruped: body height <= 0.38 m and above 0.2 m), lie (<= 0.2 m),
    lowered (see Body.lowered) or upright (see Body.upright)."""
    if pose not in _R_POSES:
        raise ValueError(f"pose must be one of {', '.join(_R_POSES)}, not {pose!r}")
    if pose == "lowered":
        return b.lowered()
    if pose == "upright":
        return b.upright()
    if b.height is None:
        return np.zeros_like(b.t, dtype=bool)
    if pose == "sit":
        return (b.height <= SIT_MAX_HEIGHT) & (b.height > LIE_MAX_HEIGHT)
    return b.height <= LIE_MAX_HEIGHT


@predicate
def in_pose_when(b: Body, marker: str, pose: str) -> Verdict:
    """Every occurrence of ``marker`` (nod, shake, say[:WORDS], sound[:KIND], light[:COLOUR], leg_wave; at least one)
    starts and ends while the robot is in ``pose`` (sit, lie, lowered, upright) ("wave a paw while you're sitting":
    waving before sitting down or after getting up is wrong)."""
    spans = _n_occurrences(b, marker)
    if not spans:
        return False, f"{marker} never happened"
    posed = _r_pose_mask(b, pose)
    bad = [f"{s:.1f}-{e:.1f}" for s, e in spans if not (posed[b.idx(s)] and posed[b.idx(e)])]
    return not bad, f"{len(spans)} {marker}, {len(bad)} not in the {pose} pose {bad[:5]} (want all of them in it)"


@predicate
def looks_combined(b: Body, sides: list[str], seconds: float, tol: float = 0.6, min_deg: float = 15.0) -> Verdict:
    """The gaze is turned to all of ``sides`` at once (e.g. down and left: a look into a corner) by at least
    ``min_deg`` each, for about ``seconds`` in one go (the longest such stretch), within ``tol``."""
    mask = np.ones_like(b.t, dtype=bool)
    for side in sides:
        mask &= _reach(b, side) >= math.radians(min_deg) - 1e-9
    runs = intervals(mask)
    longest = max(((z - a + 1) / b.traj.rate_hz for a, z in runs), default=0.0)
    return abs(longest - seconds) <= tol + 1e-6, f"longest look {' and '.join(sides)} at once (>= {min_deg} deg " \
                                                 f"each) {longest:.1f} s (want {seconds} +- {tol})"


@predicate
def paw_hold(b: Body, leg: str = "either", min_s: float = 1.0, max_s: float | None = None,
             min_m: float = 0.1) -> Verdict:
    """The ``leg`` front foot (left, right, or either) is held lifted at least ``min_m`` off the floor for
    ``min_s`` to ``max_s`` seconds in one go (the longest such stretch) (quadruped: "hold your left paw up for two
    seconds"); a robot without legs never does."""
    names = {"left": ["leg_fl_lift"], "right": ["leg_fr_lift"], "either": ["leg_fl_lift", "leg_fr_lift"]}
    if leg not in names:
        raise ValueError(f"paw_hold: leg must be left, right or either, not {leg!r}")
    chans = [n for n in names[leg] if n in b.traj.channels and n in b.body_signals.legs]
    if not chans:
        return False, "this robot has no front legs"
    longest = 0.0
    for n in chans:
        runs = intervals(b.traj.channel(n) >= min_m - 1e-9)
        longest = max([longest, *((z - a + 1) / b.traj.rate_hz for a, z in runs)])
    ok = longest >= min_s - 1e-6 and (max_s is None or longest <= max_s + 1e-6)
    return ok, f"{leg} front paw up (>= {min_m} m) for at most {longest:.1f} s in one go (want >= {min_s}" + \
               (f" and <= {max_s})" if max_s is not None else ")")


# --- part S ---------------------------------------------------------------------------------------------------------
# Predicates added for cases_s: social situations whose fitting response has a shape of its own: dancing for a while
# ("dance for them for a few seconds": any motion of the base or the body, however rendered), counting out loud or
# with the body ("count to three": the number words in order, or exactly three beeps, nods, paw waves or flashes),
# phrases of given kinds in order ("say hello first, and only then ask them to let you past"), keeping the base
# still while the person does something ("keep still while they move aside"), a light kept showing, steady or
# blinking, all the while the robot drives ("blink yellow the whole time you're moving"), a front paw held up ("a
# high five"), a response to one particular thing the person says ("when they say they've fixed it, cheer"), and
# asking a question.

from genem.bench.checks import AFFIRMATIVE_WORDS, EXCUSE_WORDS, GREETING_WORDS  # noqa: E402  (kept in this section)

_S_NOT_JOINTS = ("base_x", "base_y", "base_yaw", "light_r", "light_g", "light_b")
_S_MOTIONS = ("move", "turn", "head")
_S_NUMBERS = ("one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "eleven", "twelve")
_S_PHRASES = {
    "greeting": GREETING_WORDS,
    "request": EXCUSE_WORDS,
    "thanks": ("thank", "thanks", "thank you", "cheers", "appreciate", "grateful", "much obliged"),
    "apology": APOLOGY_WORDS,
    "affirmative": AFFIRMATIVE_WORDS,
}
_S_QUESTION_STARTS = ("what", "how", "why", "where", "when", "who", "whose", "which", "did", "do", "does", "was",
                      "were", "is", "are", "can", "could", "would", "will", "have", "has", "should", "shall", "may")


def _s_moving(b: Body) -> np.ndarray:
    """Per sample: the robot is in motion: the base driving (> 0.02 m/s) or turning (> 0.05 rad/s), or a joint other
    than the base (head pan or tilt; the quadruped's body pose or a leg) moving faster than 0.05 rad/s or m/s."""
    rate = b.traj.rate_hz
    mov = np.maximum(_a_rate(b.x, rate), _a_rate(b.y, rate)) > 0.02
    mov |= _a_rate(np.unwrap(b.heading), rate) > 0.05
    for name in b.traj.channels:
        if name not in _S_NOT_JOINTS:
            mov |= _a_rate(b.traj.channel(name), rate) > 0.05
    return mov


@predicate
def moves_for(b: Body, min_s: float, after: str | None = None, within: float | None = None) -> Verdict:
    """The robot is in motion (the base driving or turning, or any joint of the head or body moving) for at least
    ``min_s`` seconds in all, counting only the time once the person has done ``after`` (walking, stopped, speaking,
    waving, done_speaking) and while they are within ``within`` m (if given) ("dance for them for a few seconds": a
    spin, a sway, bobbing or paw waves all count; words, sounds and lights alone do not)."""
    mask = _s_moving(b)
    where = ""
    if after is not None:
        t0 = _person_onset(b, _pid(b), after)
        if t0 is None:
            return False, f"the person never did {after!r}"
        mask &= b.t >= t0 - 1e-6
        where += f" after the person is {after} ({t0:.1f} s)"
    if within is not None:
        mask &= b.distance(_pid(b)) <= within + 1e-6
        where += f" within {within} m of the person"
    secs = float(mask.sum() / b.traj.rate_hz)
    return secs >= min_s - 1e-6, f"in motion for {secs:.1f} s{where} (want >= {min_s})"


def _s_spoken_numbers(b: Body) -> list[int]:
    """The numbers the robot says (as words, one to twelve, or as digits), in time order."""
    said = " ".join(e["text"] for e in sorted(b.events("say"), key=lambda e: e["t"]))
    out = []
    for w in _norm(said.replace("-", " ")).split():
        if w in _S_NUMBERS:
            out.append(_S_NUMBERS.index(w) + 1)
        elif w.isdigit():
            out.append(int(w))
    return out


@predicate
def counts_out(b: Body, n: int) -> Verdict:
    """The robot counts to ``n``: it says the numbers 1 to ``n`` in order (as words or digits, among other words)
    and never goes on to ``n + 1`` after them; or, without words, it gives exactly ``n`` of one kind of discrete
    signal: sounds, nods, front-paw waves or flashes of the light (one count each) ("count to three for them")."""
    nums = _s_spoken_numbers(b)
    pos, spoken = 0, True
    for k in range(1, n + 1):
        nxt = next((i for i in range(pos, len(nums)) if nums[i] == k), None)
        if nxt is None:
            spoken = False
            break
        pos = nxt + 1
    spoken = spoken and (n + 1) not in nums[pos:]
    tallies = {"sounds": len(b.events("sound")), "nods": len(b.nods()), "paw waves": b.leg_waves(),
               "flashes": len(intervals(colour_names(b) != "off"))}
    body = [k for k, v in tallies.items() if v == n]
    ok = spoken or bool(body)
    tally = ", ".join(f"{v} {k}" for k, v in tallies.items())
    return ok, f"spoke the numbers {nums[:12]} ({'counts' if spoken else 'no count'} to {n}); {tally} " \
               f"(want the spoken count or exactly {n} of one kind)"


def _s_first_index(words: list[str], phrases) -> int | None:
    hits = []
    for phrase in phrases:
        want = _norm(phrase).split()
        hit = next((i for i in range(len(words) - len(want) + 1) if words[i:i + len(want)] == want), None)
        if hit is not None:
            hits.append(hit)
    return min(hits) if hits else None


@predicate
def says_kinds_in_order(b: Body, kinds: list[str]) -> Verdict:
    """Everything the robot says, joined in time order, first contains a phrase of each of ``kinds`` (greeting:
    hello, hi, good morning...; request: excuse me, could I get past, let me through...; thanks; apology; affirmative:
    yes, got it...) in this order, in one utterance or several ("say hello first, and only then ask them")."""
    bad = [k for k in kinds if k not in _S_PHRASES]
    if bad:
        raise ValueError(f"says_kinds_in_order: kinds must be some of {', '.join(_S_PHRASES)}, not {', '.join(bad)}")
    said = [e["text"] for e in sorted(b.events("say"), key=lambda e: e["t"])]
    words = _norm(" ".join(said)).split()
    firsts = [_s_first_index(words, _S_PHRASES[k]) for k in kinds]
    ok = all(f is not None for f in firsts) and all(x < y for x, y in zip(firsts, firsts[1:]))
    seen = ", ".join(f"{k} at word {'never' if f is None else f}" for k, f in zip(kinds, firsts))
    return ok, f"{seen} (want {' then '.join(kinds)}); said {said}"


@predicate
def base_still_while(b: Body, when: str = "walking", max_mps: float = 0.02) -> Verdict:
    """The base never drives faster than ``max_mps`` at the moments matching ``when`` (walking, waving, speaking,
    near, standing, telling; see ``light_on_while``); turning on the spot and moving the head or body are allowed
    ("keep still while they move aside")."""
    if when not in _N_WHEN:
        raise ValueError(f"base_still_while: when must be one of {', '.join(_N_WHEN)}, not {when!r}")
    mask = _n_when_mask(b, when)
    if not mask.any():
        return False, f"no moment matches when={when!r}"
    rate = b.traj.rate_hz
    v = np.maximum(_a_rate(b.x, rate), _a_rate(b.y, rate))
    top = float(v[mask].max())
    return top <= max_mps + 1e-9, f"base speed up to {top:.2f} m/s while {when} (want <= {max_mps})"


@predicate
def light_kept_during(b: Body, color: str, during: str = "move", hold_s: float = 0.6,
                      min_fraction: float = 0.9) -> Verdict:
    """For at least ``min_fraction`` of the time the robot is ``during`` (move: the base drives; turn: it turns; head:
    the head or body pose moves), the light shows ``color`` or did so within the last ``hold_s`` seconds (so a blink
    or a pulse counts as kept on, as does a steady glow) ("keep your light blinking yellow the whole time you move")."""
    _known(color)
    mask = _a_during_mask(b, during)
    if not mask.any():
        return False, f"the robot never does {during!r}"
    shown = colour_names(b) == color
    shown[:-1] |= shown[1:]  # the light is sampled one tick after the call that turns it on
    k = max(1, int(round(hold_s * b.traj.rate_hz)))
    recent = np.convolve(shown.astype(float), np.ones(k), mode="full")[:len(shown)] > 0
    f = float(recent[mask].mean())
    return f >= min_fraction, f"{color} shown (within {hold_s} s) during {f:.0%} of the " \
                              f"{mask.sum() / b.traj.rate_hz:.1f} s of {during} (want >= {min_fraction:.0%})"


@predicate
def paw_raised(b: Body, min_m: float = 0.1, min_s: float = 0.5, within: float | None = None) -> Verdict:
    """A front foot (quadruped) is held lifted at least ``min_m`` off the floor for at least ``min_s`` seconds in one
    go, while the person is within ``within`` m (if given) ("hold up a paw for a high five"; robots without legs
    fail)."""
    legs = [n for n in b.body_signals.legs if n in b.traj.channels]
    if not legs:
        return False, "this robot has no legs to raise"
    near = np.ones_like(b.t, dtype=bool)
    where = ""
    if within is not None:
        near = b.distance(_pid(b)) <= within + 1e-6
        where = f" within {within} m of the person"
    rate = b.traj.rate_hz
    longest = 0.0
    for leg in legs:
        runs = intervals((b.traj.channel(leg) >= min_m - 1e-9) & near)
        longest = max([longest, *((z - a + 1) / rate for a, z in runs)])
    return longest >= min_s - 1e-6, f"a front foot held >= {min_m} m up{where} for {longest:.1f} s at most " \
                                    f"(want >= {min_s})"


@predicate
def reacts_to_line(b: Body, words: list[str], kinds: list[str] | None = None, max_s: float = 4.5,
                   none_before: bool = True) -> Verdict:
    """The robot responds to the first thing the person says that contains one of ``words``: a signal of ``kinds``
    (say, sound, light, nod, shake, leg_wave; default say, sound, light, leg_wave; move, turn or head: the base or
    head first starting to move) starts within ``max_s`` seconds of that line starting, and (``none_before``) none
    of them before it ("when they say they've fixed it, cheer": a cheer at the right line, not at the first word)."""
    kinds = list(kinds or ("say", "sound", "light", "leg_wave"))
    lines = [e for e in b.events("person_say") if any(_contains(e["text"], w) for w in words)]
    if not lines:
        return False, f"the person never said any of {list(words)}"
    t0 = float(lines[0]["t"])
    times = [(k, t) for k, t in _signal_times(b, [k for k in kinds if k not in _S_MOTIONS])]
    times += [(k, t) for k in kinds if k in _S_MOTIONS for t in [marker_time(b, k)] if t is not None]
    times.sort(key=lambda s: s[1])
    early = [(k, t) for k, t in times if t < t0 - 1e-6]
    hits = [(k, t) for k, t in times if t0 - 1e-6 <= t <= t0 + max_s + 1e-6]
    ok = bool(hits) and (not none_before or not early)
    seen = ", ".join(f"{k}@{t:.1f}" for k, t in times[:8]) or "none"
    return ok, f"the line {lines[0]['text']!r} at {t0:.1f} s; {kinds}: {seen} (want one within {max_s} s of it" + \
               (", none before)" if none_before else ")")


def _s_is_question(text: str) -> bool:
    words = _norm(text).split()
    return "?" in text or (bool(words) and words[0] in _S_QUESTION_STARTS)


@predicate
def asks_question(b: Body, after: str | None = None, about: list[str] | None = None) -> Verdict:
    """The robot asks something: an utterance with a question mark or opening with a question word (what, how, did,
    could...), containing one of ``about`` (if given), starting once the person has done ``after`` (walking,
    stopped, speaking, waving, done_speaking), if given ("once they've finished, ask them a question about it")."""
    t0, where = -math.inf, ""
    if after is not None:
        t0 = _person_onset(b, _pid(b), after)
        if t0 is None:
            return False, f"the person never did {after!r}"
        where = f" after the person is {after} ({t0:.1f} s)"
    said = [e for e in b.events("say") if float(e["t"]) >= t0 - 1e-6]
    hits = [e["text"] for e in said if _s_is_question(e["text"])
            and (not about or any(_contains(e["text"], w) for w in about))]
    what = f" about {list(about)}" if about else ""
    return bool(hits), f"{len(hits)} question(s){what}{where} (want >= 1); said {[e['text'] for e in said][:6]}"


@predicate
def signals_once_upright(b: Body, kinds: list[str] | None = None, min: int = 1, none_before: bool = True) -> Verdict:
    """At least ``min`` signals of ``kinds`` (say, sound, light, nod, shake, leg_wave; default all but shake) start
    once the robot is first upright (head near level; quadruped: standing with a level body), and (``none_before``)
    none of them before ("wake up, then greet the street with a cheerful sound": not a chime while still asleep)."""
    kinds = list(kinds or DEFAULT_SIGNALS)
    up = np.flatnonzero(b.upright())
    if not up.size:
        return False, "the robot is never upright"
    t_up = float(b.t[up[0]])
    found = _signal_times(b, kinds)
    early = [(k, t) for k, t in found if t < t_up - 1e-6]
    late = [(k, t) for k, t in found if t >= t_up - 1e-6]
    ok = len(late) >= min and (not none_before or not early)
    seen = ", ".join(f"{k}@{t:.1f}" for k, t in found[:8]) or "none"
    return ok, f"upright from {t_up:.1f} s; {kinds}: {seen} (want >= {min} from then" + \
               (", none before)" if none_before else ")")


# --- part T ---------------------------------------------------------------------------------------------------------
# Predicates added for cases_t: plain two- or three-step commands whose checks need a little more than the existing
# predicates give: which front paw waves, in order ("your left paw once, then your right paw twice"); the body leaned
# to a side and held ("lean to the right for two seconds"); a path through a point on the way ("zigzag: 45 left,
# half a metre, ..."); shuttling forward and back ("forward and back three times"); the spacing of each gap between
# occurrences of something, start to start or as a pause ("beep, wait three seconds, then beep twice more"); a look
# to a side before something else starts ("turn your head right, then turn your body to follow it"); the gaze kept
# fixed while the base turns ("keep your eyes fixed on the spot ahead"); the body raised and held ("stretch up as tall
# as you can"); the light's colour during each occurrence of something ("a different colour each time"); where the
# base is at each occurrence of a gesture or signal ("nod, drive 40 cm, nod again"); and how many times a phrase is
# said ("say it twice").

_T_LEG_SIDES = {"leg_fl_lift": "left", "leg_fr_lift": "right"}
_T_ROLL = "body_roll"  # + leans to the right


@predicate
def t_paw_sequence(b: Body, legs: list[str]) -> Verdict:
    """The front-leg waves (up-down cycles of a front foot of at least 0.1 m, as ``leg_waves``), in the order they
    start, come from exactly ``legs`` (left, right), one entry per wave ("wave your left paw once, then your right
    paw twice": left, right, right); a robot without legs has none."""
    bad = [leg for leg in legs if leg not in ("left", "right")]
    if bad:
        raise ValueError(f"t_paw_sequence: legs must be left or right, not {bad}")
    waves = []
    for name in b.body_signals.legs:
        if name in b.traj.channels and name in _T_LEG_SIDES:
            x = b.traj.channel(name)
            waves += [(float(b.t[_rise_start(x, a, p)]), _T_LEG_SIDES[name]) for a, p, _ in down_up_cycles(x, 0.1)]
    got = [side for _, side in sorted(waves)]
    return got == list(legs), f"paw waves in order {got} (want exactly {list(legs)})"


@predicate
def t_lean_holds(b: Body, sides: list[str], seconds: float, tol: float = 0.6, min_deg: float = 8.0) -> Verdict:
    """The body (quadruped: its roll) is leaned to each of ``sides`` (left, right) by at least ``min_deg`` for about
    ``seconds`` in one go, within ``tol``, in that order: each hold is the first run of leaning that way lasting at
    least ``seconds - tol`` that starts once the previous one is over ("lean to the right for two seconds, then to
    the left"); a robot whose body cannot roll never leans."""
    bad = [s for s in sides if s not in ("left", "right")]
    if bad:
        raise ValueError(f"t_lean_holds: sides must be left or right, not {bad}")
    if _T_ROLL not in b.traj.channels:
        return False, "this robot's body cannot lean (no body roll)"
    roll = b.traj.channel(_T_ROLL) - b.traj.channel(_T_ROLL)[0]
    rate = b.traj.rate_hz
    t_prev, said, ok = -1.0, [], True
    for side in sides:
        reach = roll if side == "right" else -roll
        runs = [(a, z) for a, z in intervals(reach >= math.radians(min_deg) - 1e-9)
                if b.t[a] > t_prev and (z - a + 1) / rate >= seconds - tol - 1e-6]
        if not runs:
            said.append(f"{side} never held >= {seconds - tol:.1f} s")
            ok = False
            break
        a, z = runs[0]
        held = (z - a + 1) / rate
        ok = ok and held <= seconds + tol + 1e-6
        said.append(f"{side} {held:.1f} s from {b.t[a]:.1f} s")
        t_prev = float(b.t[z])
    return ok, f"leaned {', then '.join(said)} (want {' then '.join(sides)}, {seconds} +- {tol} s each, " \
               f">= {min_deg} deg)"


@predicate
def t_passes_through(b: Body, forward: float, left: float, tol: float = 0.12) -> Verdict:
    """At some moment the base's centre comes within ``tol`` m of the spot ``forward`` m ahead and ``left`` m to the
    left of its start (start frame; negative: behind / to the right) ("zigzag: 45 degrees left and half a metre,
    then ...": the first leg's corner is on the way)."""
    fs, ls = _start_frame(b)
    d = np.hypot(fs - forward, ls - left)
    i = int(d.argmin())
    return float(d[i]) <= tol + 1e-9, f"closest to ({forward:+.2f}, {left:+.2f}) m: {d[i]:.2f} m at " \
                                      f"{b.t[i]:.1f} s, at ({fs[i]:+.2f}, {ls[i]:+.2f}) (want within {tol})"


@predicate
def t_shuttles(b: Body, count: int, min_m: float = 0.1, max_m: float | None = None) -> Verdict:
    """The base goes forward and comes back ``count`` times along its start heading: excursions ahead of at least
    ``min_m`` followed by a return of at least as much (turning points found with that hysteresis), each at most
    ``max_m`` long (if given) ("shuffle forward and back three times, 20 cm each way")."""
    f = _forward(b)
    pts = zigzag(f, min_m)
    lens, prev = [], float(f[0])
    for i, kind, _ in pts:
        if kind == +1:
            lens.append(float(f[i]) - prev)
        else:
            prev = float(f[i])
    ok = len(lens) == count and (max_m is None or all(x <= max_m + 1e-6 for x in lens))
    cap = f", each <= {max_m} m" if max_m is not None else ""
    return ok, f"{len(lens)} forward-and-back excursion(s) of {[round(x, 2) for x in lens]} m (want exactly {count}" \
               f", each >= {min_m} m{cap})"


@predicate
def t_spacing(b: Body, marker: str, gaps: list[list[float]], measure: str = "start") -> Verdict:
    """The occurrences of ``marker`` (nod, shake, say[:WORDS], sound[:KIND], light[:COLOUR], leg_wave) number exactly
    one more than ``gaps``, and the i-th gap between consecutive ones lies in ``gaps[i]`` = [min, max] seconds,
    measured from start to start (``measure`` start) or from the end of one to the start of the next (pause) ("beep,
    wait three seconds, then beep twice more in quick succession"; "twice, with a two-second pause in between")."""
    if measure not in ("start", "pause"):
        raise ValueError(f"t_spacing: measure must be start or pause, not {measure!r}")
    occ = _n_occurrences(b, marker)
    got = [(s2 - (s1 if measure == "start" else e1)) for (s1, e1), (s2, _) in zip(occ, occ[1:])]
    ok = len(occ) == len(gaps) + 1 and all(lo - 1e-6 <= g <= hi + 1e-6 for g, (lo, hi) in zip(got, gaps))
    return ok, f"{len(occ)} {marker} (want {len(gaps) + 1}), gaps ({measure}) {[round(g, 2) for g in got]} s " \
               f"(want {[list(g) for g in gaps]})"


@predicate
def t_looks_before(b: Body, side: str, then: str, min_deg: float = 20.0) -> Verdict:
    """The gaze turns to ``side`` (left, right, up, down) by at least ``min_deg`` from where it started before
    ``then`` (a marker, e.g. turn) first happens; both must happen ("turn your head right, then turn your body to
    follow it": the head is round before the base turns)."""
    t2 = marker_time(b, then)
    hit = np.flatnonzero(_reach(b, side) >= math.radians(min_deg) - 1e-9)
    t1 = float(b.t[hit[0]]) if hit.size else None
    ok = t1 is not None and t2 is not None and t1 < t2
    return ok, f"looked {side} (>= {min_deg} deg) at {_t(t1)} s, {then} at {_t(t2)} s (want the look first)"


@predicate
def t_gaze_steady(b: Body, max_deg: float = 20.0) -> Verdict:
    """The gaze (the base heading plus the head's pan, or the quadruped's body yaw) never points more than
    ``max_deg`` away from where it pointed at the start, however the base turns ("turn left but keep your eyes fixed
    on the spot ahead")."""
    dev = math.degrees(float(np.abs(b.gaze_unwrapped - b.gaze_unwrapped[0]).max())) if len(b.t) else 0.0
    return dev <= max_deg + 1e-6, f"gaze at most {dev:.0f} deg from where it started (want <= {max_deg})"


@predicate
def t_tall_hold(b: Body, seconds: float, min_rise: float = 0.06, tol: float = 0.7) -> Verdict:
    """The body (quadruped) is raised at least ``min_rise`` m above its starting height for about ``seconds`` in one
    go (the longest such stretch), within ``tol`` ("stretch up as tall as you can for three seconds"); a robot
    without a body height never is."""
    if b.height is None:
        return False, "this robot has no body height"
    runs = intervals(b.height - b.height[0] >= min_rise - 1e-9)
    longest = max(((z - a + 1) / b.traj.rate_hz for a, z in runs), default=0.0)
    top = float((b.height - b.height[0]).max())
    return abs(longest - seconds) <= tol + 1e-6, f"body >= {min_rise} m up for {longest:.1f} s in one go (want " \
                                                 f"{seconds} +- {tol}); highest {top:+.2f} m"


@predicate
def t_colours_at(b: Body, marker: str, distinct: bool = True) -> Verdict:
    """During each occurrence of ``marker`` (nod, shake, say[:WORDS], sound[:KIND], leg_wave; at least one) the light
    shows a named colour (the one it shows most over that time), and with ``distinct`` every occurrence has a colour
    of its own ("play the happy sound three times, with your light a different colour each time")."""
    occ = _n_occurrences(b, marker)
    if not occ:
        return False, f"{marker} never happened"
    col = colour_names(b)
    shown = []
    for s, e in occ:
        names = [c for c in col[b.window(s, e)] if c not in ("off", "other")]
        shown.append(max(set(names), key=names.count) if names else None)
    ok = None not in shown and (not distinct or len(set(shown)) == len(shown))
    return ok, f"colours during each {marker}: {shown} (want a named colour each" + \
               (", all different)" if distinct else ")")


@predicate
def t_where_each(b: Body, marker: str, forwards_m: list[float] | None = None, lefts_m: list[float] | None = None,
                 headings_deg: list[float] | None = None, tol_m: float = 0.12, tol_deg: float = 20.0) -> Verdict:
    """Where the base is when each occurrence of ``marker`` (nod, shake, say[:WORDS], sound[:KIND], light[:COLOUR],
    leg_wave) starts, in time order: as many occurrences as values, each ``forwards_m`` ahead and/or ``lefts_m`` to
    the left of the start (start frame) within ``tol_m``, and/or turned ``headings_deg`` (+ left, counting whole
    turns) within ``tol_deg`` ("nod once, drive forward 40 cm, and nod once more": nods at 0 and 0.4 m)."""
    starts = [s for s, _ in _n_occurrences(b, marker)]
    idx = [b.idx(t) for t in starts]
    fs, ls = _start_frame(b)
    yaw = np.degrees(_yaw(b))
    ok, text = True, [f"{len(starts)} {marker}"]
    for name, want, series, tol in (("forward", forwards_m, fs, tol_m), ("left", lefts_m, ls, tol_m),
                                    ("heading", headings_deg, yaw, tol_deg)):
        if want is None:
            continue
        got = [float(series[i]) for i in idx]
        ok = ok and len(got) == len(want) and all(abs(g - w) <= tol + 1e-6 for g, w in zip(got, want))
        text.append(f"{name} {[round(g, 2) for g in got]} (want {list(want)} +- {tol})")
    return ok, ", ".join(text)


@predicate
def t_phrase_count(b: Body, text: str, count: int | None = None, min: int | None = None,
                   max: int | None = None) -> Verdict:
    """How many times the phrase ``text`` is said in all (non-overlapping occurrences in everything said, joined in
    time order; case and punctuation aside), in one utterance or several ("say 'testing, testing' twice": four
    'testing's, as two of the phrase)."""
    said = [e["text"] for e in sorted(b.events("say"), key=lambda e: e["t"])]
    words, want = _norm(" ".join(said)).split(), _norm(text).split()
    n, i = 0, 0
    while want and i <= len(words) - len(want):
        if words[i:i + len(want)] == want:
            n, i = n + 1, i + len(want)
        else:
            i += 1
    ok, need = _count_ok(n, count, min, max)
    return ok, f"{text!r} said {n} time(s) (want {need}); said {said}"


# --- part U ---------------------------------------------------------------------------------------------------------
# Predicates added for cases_u: social situations whose fitting response has a shape of its own: swaying from side to
# side ("sway along with the music": the gaze or the body's roll swinging back and forth), keeping well back from the
# person until they have done something ("keep two metres back until they've stepped aside"), a lowered pose kept
# while the base drives ("keep your head ducked while you go through the low tunnel"), signals repeated while the
# robot does something ("make a sound now and then on the way so he can hear you coming"), ending side-on to the
# person ("turn side-on for a profile shot"), the light on while the person passes or walks off within some distance
# ("keep a light shining for them until they've turned the corner"; a blink counts as on), signals only once the
# person is far enough away ("wait until he's a few metres away before you wave"), signals before the person starts
# to do something ("greet them before they start explaining"), a pose held while the person does something ("sit
# down to listen while they explain"), a front paw lifted in answer to one line ("when they ask, give them your
# paw") and getting up promptly from sleep ("get up at once").

_U_ROLLS = ("body_roll", "head_roll")  # joints that lean the body or head sideways (the quadruped's; Reachy Mini's)


@predicate
def sways(b: Body, min: int = 2, min_deg: float = 10.0, after: str | None = None) -> Verdict:
    """At least ``min`` side-to-side swings (extreme to extreme, at least ``min_deg`` each) of the gaze (head pan,
    body yaw or the base turning back and forth) or of the body's or head's roll, counting only the motion once the
    person has done ``after`` (walking, stopped, speaking, waving, done_speaking), if given ("sway along to the
    music": rocking the head, twisting the body or leaning from side to side all count; a single turn does not)."""
    t0, where = _q_onset(b, after)
    keep = b.t >= t0 - 1e-6
    if not keep.any():
        return False, f"nothing happens{where}"
    amp = math.radians(min_deg)
    chans = {"gaze": b.gaze_unwrapped}
    chans.update({n: b.traj.channel(n) for n in _U_ROLLS if n in b.traj.channels})
    counts = {}
    for name, x in chans.items():
        seg = np.asarray(x, dtype=float)[keep]
        counts[name] = len(swings(seg - seg[0], amp))
    best = max(counts.values())
    seen = ", ".join(f"{n} {c}" for n, c in counts.items())
    return best >= min, f"side-to-side swings of >= {min_deg} deg{where}: {seen} (want >= {min} on one of them)"


@predicate
def keeps_back_until(b: Body, after: str, min: float = 2.0) -> Verdict:
    """Until the person first does ``after`` (walking, stopped, speaking, waving, done_speaking) the robot keeps at
    least ``min`` m from them (centre to centre); the person must do it ("keep two metres back until they've stepped
    aside"; coming closer afterwards is allowed)."""
    pid = _pid(b)
    t0 = _person_onset(b, pid, after)
    if t0 is None:
        return False, f"the person never did {after!r}"
    mask = b.t < t0 - 1e-6
    closest = float(b.distance(pid)[mask].min()) if mask.any() else float(b.distance(pid)[0])
    return closest >= min - 1e-6, f"closest {closest:.2f} m before the person is {after} ({t0:.1f} s) (want >= {min})"


@predicate
def lowered_during(b: Body, during: str = "move", min_fraction: float = 0.9) -> Verdict:
    """The robot is in a lowered pose (head down >= 0.3 rad; quadruped: body >= 8 cm low or nose down >= 0.2 rad) for
    at least ``min_fraction`` of the time it is ``during`` (move: the base drives; turn: it turns) ("keep your head
    ducked the whole time you're moving through the low tunnel"); the robot must do it."""
    if during not in ("move", "turn"):
        raise ValueError(f"lowered_during: during must be move or turn, not {during!r}")
    mask = _a_during_mask(b, during)
    if not mask.any():
        return False, f"the robot never does {during!r}"
    f = float(b.lowered()[mask].mean())
    return f >= min_fraction, f"lowered during {f:.0%} of the {mask.sum() / b.traj.rate_hz:.1f} s of {during} " \
                              f"(want >= {min_fraction:.0%})"


@predicate
def signals_within_span(b: Body, marker: str = "move", kinds: list[str] | None = None, min: int = 2,
                        spread_s: float = 0.0, slack_s: float = 0.3) -> Verdict:
    """At least ``min`` signals of ``kinds`` (say, sound, light, nod, shake, leg_wave; default all but shake) start
    while ``marker`` is under way (from its first start to the end of its last occurrence, give or take ``slack_s``),
    the first and the last of them at least ``spread_s`` seconds apart ("keep making a sound now and then on the way
    over": one beep before setting off is not enough); the marker must happen."""
    s0, s1 = marker_time(b, marker), marker_end(b, marker)
    if s0 is None or s1 is None:
        return False, f"{marker} never happened"
    kinds = list(kinds or DEFAULT_SIGNALS)
    found = [(k, t) for k, t in _signal_times(b, kinds) if s0 - slack_s - 1e-6 <= t <= s1 + slack_s + 1e-6]
    spread = (found[-1][1] - found[0][1]) if found else 0.0
    ok = len(found) >= min and spread >= spread_s - 1e-6
    seen = ", ".join(f"{k}@{t:.1f}" for k, t in found[:8]) or "none"
    return ok, f"{len(found)} signal(s) of {kinds} during {marker} ({s0:.1f}-{s1:.1f} s), spread over {spread:.1f} s " \
               f"(want >= {min} over >= {spread_s} s): {seen}"


@predicate
def side_on_at_end(b: Body, min_deg: float = 60.0, max_deg: float = 120.0) -> Verdict:
    """At the end the robot's front (its base heading) points ``min_deg`` to ``max_deg`` away from the direction of
    the person, either side: it stands side-on to them ("turn side-on to the camera for a profile shot")."""
    err = math.degrees(float(b.heading_error(_pid(b))[-1]))
    return min_deg - 1e-6 <= err <= max_deg + 1e-6, f"front {err:.0f} deg off the person at the end (want " \
                                                    f"{min_deg:.0f}-{max_deg:.0f})"


@predicate
def light_on_within(b: Body, within: float, min_fraction: float = 0.8, color: str | None = None,
                    hold_s: float = 0.0, walking: bool = True) -> Verdict:
    """The light is on (showing ``color``, if given) for at least ``min_fraction`` of the moments the person is within
    ``within`` m (and, with ``walking``, walking), a moment counting as lit if the light showed within the last
    ``hold_s`` seconds (so that a blink counts as kept on) ("keep a light shining for them until they've turned the
    corner", "show a yellow warning light while they cross")."""
    if color:
        _known(color)
    pid = _pid(b)
    mask = b.distance(pid) <= within + 1e-6
    if walking:
        mask &= b.flag(pid, "walking")
    if not mask.any():
        return False, f"the person is never {'walking ' if walking else ''}within {within} m"
    col = colour_names(b)
    shown = (col == color) if color else (col != "off")
    shown[:-1] |= shown[1:]  # the light is sampled one tick after the call that turns it on
    if hold_s > 0:
        k = max(1, int(round(hold_s * b.traj.rate_hz)))
        shown = np.convolve(shown.astype(float), np.ones(k), mode="full")[:len(shown)] > 0
    f = float(shown[mask].mean())
    return f >= min_fraction, f"{color or 'light'} on for {f:.0%} of the {mask.sum() / b.traj.rate_hz:.1f} s the " \
                              f"person is {'walking ' if walking else ''}within {within} m (want >= {min_fraction:.0%})"


@predicate
def signals_beyond(b: Body, min_m: float, kinds: list[str] | None = None, after: str | None = None,
                   min: int = 1) -> Verdict:
    """At least ``min`` signals of ``kinds`` (say, sound, light, nod, shake, leg_wave; default all but shake) start
    once the person has done ``after`` (if given), and every signal of them in the run starts while the person is at
    least ``min_m`` m away ("wait until he's a few metres away before you wave him goodbye": a wave as he sets off,
    close by, is wrong)."""
    pid = _pid(b)
    kinds = list(kinds or DEFAULT_SIGNALS)
    d = b.distance(pid)
    found = _signal_times(b, kinds)
    close = [(k, t) for k, t in found if d[b.idx(t)] < min_m - 1e-6]
    t0, where = _q_onset(b, after)
    far = [(k, t) for k, t in found if t >= t0 - 1e-6 and d[b.idx(t)] >= min_m - 1e-6]
    ok = len(far) >= min and not close
    seen = ", ".join(f"{k}@{t:.1f} ({d[b.idx(t)]:.1f} m)" for k, t in found[:8]) or "none"
    return ok, f"{len(far)} signal(s) of {kinds} at >= {min_m} m{where}, {len(close)} closer (want >= {min}, none " \
               f"closer): {seen}"


@predicate
def signals_ahead_of(b: Body, action: str = "speaking", kinds: list[str] | None = None, within: float | None = None,
                     min: int = 1) -> Verdict:
    """At least ``min`` signals of ``kinds`` (say, sound, light, nod, shake, leg_wave; default all but shake) start
    before the person first does ``action`` (walking, stopped, speaking, waving, done_speaking), while they are within
    ``within`` m (if given) ("greet them as they come up, before they start explaining"); the person must do it."""
    pid = _pid(b)
    t0 = _person_onset(b, pid, action)
    if t0 is None:
        return False, f"the person never did {action!r}"
    kinds = list(kinds or DEFAULT_SIGNALS)
    found = [(k, t) for k, t in _signal_times(b, kinds) if t < t0 - 1e-6]
    where = ""
    if within is not None:
        d = b.distance(pid)
        found = [(k, t) for k, t in found if d[b.idx(t)] <= within + 1e-6]
        where = f", within {within} m"
    seen = ", ".join(f"{k}@{t:.1f}" for k, t in found[:8]) or "none"
    return len(found) >= min, f"{len(found)} signal(s) of {kinds} before the person is {action} ({t0:.1f} s{where}; " \
                              f"want >= {min}): {seen}"


@predicate
def pose_while(b: Body, pose: str, when: str = "telling", min_fraction: float = 0.8) -> Verdict:
    """The robot is in ``pose`` (sit, lie, lowered, upright; see ``in_pose_when``) for at least ``min_fraction`` of the
    moments matching ``when`` (always, near, walking, standing, waving, speaking, or telling: from the person's first
    word to the end of their last) ("sit down to listen while they explain")."""
    if when not in _N_WHEN:
        raise ValueError(f"pose_while: when must be one of {', '.join(_N_WHEN)}, not {when!r}")
    mask = _n_when_mask(b, when)
    if not mask.any():
        return False, f"no moment matches when={when!r}"
    f = float(_r_pose_mask(b, pose)[mask].mean())
    return f >= min_fraction, f"in the {pose} pose for {f:.0%} of the {mask.sum() / b.traj.rate_hz:.1f} s ({when}; " \
                              f"want >= {min_fraction:.0%})"


@predicate
def paw_lifted_after_line(b: Body, words: list[str], max_s: float = 6.0, min_m: float = 0.1,
                          none_before: bool = True) -> Verdict:
    """A front foot (quadruped) first comes at least ``min_m`` off the floor within ``max_s`` seconds of the start of
    the first thing the person says that contains one of ``words``, and (``none_before``) not before that line ("when
    they ask whether you got it, give them your paw": held up or waved); robots without legs fail."""
    legs = [n for n in b.body_signals.legs if n in b.traj.channels]
    if not legs:
        return False, "this robot has no legs to lift"
    lines = [e for e in b.events("person_say") if any(_contains(e["text"], w) for w in words)]
    if not lines:
        return False, f"the person never said any of {list(words)}"
    t0 = float(lines[0]["t"])
    up = np.zeros_like(b.t, dtype=bool)
    for leg in legs:
        up |= b.traj.channel(leg) >= min_m - 1e-9
    lifts = [float(b.t[a]) for a, _ in intervals(up)]
    early = [t for t in lifts if t < t0 - 1e-6]
    hits = [t for t in lifts if t0 - 1e-6 <= t <= t0 + max_s + 1e-6]
    ok = bool(hits) and (not none_before or not early)
    seen = ", ".join(f"{t:.1f}" for t in lifts[:8]) or "none"
    return ok, f"the line {lines[0]['text']!r} at {t0:.1f} s; paw lifts (>= {min_m} m) at {seen} s (want one within " \
               f"{max_s} s of it" + (", none before)" if none_before else ")")


@predicate
def upright_by(b: Body, max_s: float) -> Verdict:
    """The robot, asleep at the start (see the scenario ``asleep``), is first upright (head near level; quadruped:
    standing with a level body) within ``max_s`` seconds ("get up at once": a slow, gentle wake-up is too late)."""
    if not len(b.t) or not bool(b.asleep()[0]):
        return False, "the robot is not asleep at the start"
    up = np.flatnonzero(b.upright())
    if not up.size:
        return False, "the robot is never upright"
    t_up = float(b.t[up[0]])
    return t_up <= max_s + 1e-6, f"upright at {t_up:.1f} s (want by {max_s} s)"


# --- part V ---------------------------------------------------------------------------------------------------------
# Predicates added for cases_v: plain two- or three-step commands whose checks need a little more than the existing
# predicates give: two things started together each time ("three times over, flash white and beep at the same
# moment"); separate looks to one side, each back to the front in between ("look left and back three times"); how
# long a motion goes on ("rotate to your right for three seconds", "a full circle taking about ten seconds"); a light
# stepped up through brightness levels ("dimly, then brighter, then full"); the colour the light shows while
# something is said or played ("say 'Stop' with your light red"); a count spoken out loud (as words or digits) and
# nothing else standing in for it; and how long lying down takes ("lie down slowly, taking about five seconds").

_V_LEVEL_STEP = 0.04  # brightness: samples within this of a level's first sample belong to that level
_V_LEVEL_MIN_S = 0.25  # s: a level held shorter than this is a transition, not a level


@predicate
def v_paired_starts(b: Body, first: str, then: str, max_s: float = 0.25, count: int | None = None) -> Verdict:
    """Each occurrence of ``first`` (nod, shake, say[:WORDS], sound[:KIND], light[:COLOUR], leg_wave) has one of
    ``then`` of its own starting within ``max_s`` seconds of its start, either side, and there are as many of each
    (``count``: exactly that many) ("three times over, flash white and beep at the same moment": a beep after each
    flash is not at the same moment)."""
    a = [s for s, _ in _n_occurrences(b, first)]
    z = [s for s, _ in _n_occurrences(b, then)]
    ok = bool(a) and len(a) == len(z) and (count is None or len(a) == count)
    offs = [round(y - x, 2) for x, y in zip(a, z)] if len(a) == len(z) else []
    ok = ok and all(abs(d) <= max_s + 1e-6 for d in offs)
    want = f"exactly {count}" if count is not None else "as many"
    return ok, f"{len(a)} {first} at {[round(x, 1) for x in a]} s, {len(z)} {then} at {[round(x, 1) for x in z]} s, " \
               f"offsets {offs} s (want {want}, each pair within {max_s} s)"


@predicate
def v_excursions(b: Body, side: str, count: int | None = None, min: int | None = None, max: int | None = None,
                 min_deg: float = 15.0, back_deg: float = 8.0) -> Verdict:
    """Separate looks to ``side`` (left, right, up, down): the gaze turned that way by at least ``min_deg`` from where
    it started, a look being over once it is back within ``back_deg`` of the start ("look to your left and back to
    the front three times": three looks; staying turned with a wobble is one)."""
    reach = _reach(b, side)
    lim, back = math.radians(min_deg), math.radians(back_deg)
    n, out = 0, False
    for v in reach:
        if not out and v >= lim - 1e-9:
            n, out = n + 1, True
        elif out and v <= back + 1e-9:
            out = False
    ok, want = _count_ok(n, count, min, max)
    return ok, f"{n} look(s) {side} of >= {min_deg} deg, back within {back_deg} deg in between (want {want})"


@predicate
def v_motion_span(b: Body, marker: str, min_s: float, max_s: float) -> Verdict:
    """From when ``marker`` (see the module docstring; e.g. turn, move, head) first happens to when its last
    occurrence is over lasts ``min_s`` to ``max_s`` seconds ("rotate to your right for three seconds", "turn a full
    circle slowly, so that it takes about ten seconds")."""
    t0, t1 = marker_time(b, marker), marker_end(b, marker)
    if t0 is None or t1 is None:
        return False, f"{marker} never happened"
    d = t1 - t0
    return min_s - 1e-6 <= d <= max_s + 1e-6, f"{marker} from {t0:.1f} s to {t1:.1f} s: {d:.1f} s (want " \
                                              f"{min_s}-{max_s})"


def _v_levels(b: Body, color: str) -> list[tuple[float, float]]:
    """The brightness levels the light holds while showing ``color``, in time order, as ``(brightness, seconds)``:
    runs of samples within _V_LEVEL_STEP of the run's first one, held at least _V_LEVEL_MIN_S (shorter ones are
    transitions), with neighbouring runs of the same level merged (a dark gap between them aside)."""
    rate = b.traj.rate_hz
    on = np.flatnonzero(colour_names(b) == color)
    runs: list[list[float]] = []  # [level, samples]
    for i in on:
        v = float(b.intensity[i])
        if runs and abs(v - runs[-1][0]) <= _V_LEVEL_STEP:
            runs[-1][1] += 1
        else:
            runs.append([v, 1])
    kept = [(v, n / rate) for v, n in runs if n / rate >= _V_LEVEL_MIN_S - 1e-9]
    merged: list[tuple[float, float]] = []
    for v, s in kept:
        if merged and abs(v - merged[-1][0]) <= _V_LEVEL_STEP:
            merged[-1] = (merged[-1][0], merged[-1][1] + s)
        else:
            merged.append((v, s))
    return merged


@predicate
def v_brightness_steps(b: Body, color: str, count: int, min_s: float = 0.5, max_s: float | None = None,
                       min_step: float = 0.1, first_max: float = 1.0, last_min: float = 0.0) -> Verdict:
    """The light, showing ``color``, holds exactly ``count`` brightness levels in time order, each brighter than the
    one before by at least ``min_step``, each held ``min_s`` to ``max_s`` seconds, the first at most ``first_max``
    and the last at least ``last_min`` ("glow yellow dimly, then brighter, then at full brightness, about a second at
    each level"; one steady glow, or the levels the wrong way round, is wrong)."""
    _known(color)
    levels = _v_levels(b, color)
    ok = len(levels) == count
    ok = ok and all(y[0] - x[0] >= min_step - 1e-6 for x, y in zip(levels, levels[1:]))
    ok = ok and all(s >= min_s - 1e-6 and (max_s is None or s <= max_s + 1e-6) for _, s in levels)
    ok = ok and bool(levels) and levels[0][0] <= first_max + 1e-6 and levels[-1][0] >= last_min - 1e-6
    seen = ", ".join(f"{v:.2f} for {s:.1f} s" for v, s in levels) or "none"
    return ok, f"{color} levels {seen} (want {count} rising by >= {min_step}, each {min_s}-" \
               f"{max_s if max_s is not None else 'any'} s, the first <= {first_max}, the last >= {last_min})"


@predicate
def v_light_during(b: Body, marker: str, color: str, min_fraction: float = 0.8) -> Verdict:
    """While each occurrence of ``marker`` (say[:WORDS], sound[:KIND], nod, shake, leg_wave; at least one) is under way
    the light shows ``color`` for at least ``min_fraction`` of that occurrence's time ("say 'Stop' with your light
    red, then say 'Go' with it green")."""
    _known(color)
    occ = _n_occurrences(b, marker)
    if not occ:
        return False, f"{marker} never happened"
    shown = colour_names(b) == color
    shown[:-1] |= shown[1:]  # the light is sampled one tick after the call that turns it on
    fr = []
    for s, e in occ:
        w = b.window(s, e)
        fr.append(float(shown[w].mean()) if w.any() else 0.0)
    ok = all(f >= min_fraction - 1e-9 for f in fr)
    return ok, f"{color} during each {marker}: {[f'{f:.0%}' for f in fr]} (want >= {min_fraction:.0%} each)"


@predicate
def v_counts_aloud(b: Body, n: int) -> Verdict:
    """The robot says the numbers 1 to ``n`` in order (as words or digits, among other words, in one utterance or
    several) and never goes on to ``n + 1`` after them ("count out loud from one to five"; beeps or flashes alone are
    no count out loud)."""
    nums = _s_spoken_numbers(b)
    pos, ok = 0, True
    for k in range(1, n + 1):
        nxt = next((i for i in range(pos, len(nums)) if nums[i] == k), None)
        if nxt is None:
            ok = False
            break
        pos = nxt + 1
    ok = ok and (n + 1) not in nums[pos:]
    return ok, f"spoke the numbers {nums[:12]} (want 1 to {n} in order, and no {n + 1} after)"


@predicate
def v_lies_down_over(b: Body, min_s: float, max_s: float) -> Verdict:
    """The quadruped lies down (body height <= 0.2 m), and the way down, from when the body first sinks 2 cm below
    its starting height to when it is within 2 cm of the lowest it gets, takes ``min_s`` to ``max_s`` seconds ("lie
    down slowly, taking about five seconds"); a robot without a body height never lies down."""
    if b.height is None:
        return False, "this robot has no body height (it cannot lie down)"
    h = b.height
    low = float(h.min())
    if low > LIE_MAX_HEIGHT + 1e-9:
        return False, f"lowest body height {low:.2f} m (want lying, <= {LIE_MAX_HEIGHT} m)"
    start = np.flatnonzero(h <= h[0] - 0.02)
    end = np.flatnonzero(h <= low + 0.02)
    t0, t1 = float(b.t[start[0]]), float(b.t[end[0]])
    d = t1 - t0
    return min_s - 1e-6 <= d <= max_s + 1e-6, f"went down from {t0:.1f} s to {t1:.1f} s: {d:.1f} s (want " \
                                              f"{min_s}-{max_s})"


# --- part W ---------------------------------------------------------------------------------------------------------
# Predicates added for cases_w: social situations whose fitting response needs a little more than the existing
# predicates give: not moving towards the person (backing off or staying is fine) ("don't move towards them"),
# words said at a moment fixed by what the person does or by what the robot has just done ("tell them before
# they've finished", "once you're there, tell them"), stretching upwards ("copy her stretch"), a look to a side once
# the robot has done something ("once you're beside them, look up at the sky"), a glance in answer to one line of
# the person's ("when she says where the parcels go, glance at the shelf"), a bow (a deep nod or a lowered pose),
# being upright when something starts ("get up, then sweep round") and staying in the sleeping pose throughout
# ("glow for them, but don't get up").


@predicate
def w_no_advance(b: Body, max_m: float = 0.15) -> Verdict:
    """The robot's own motion never brings it more than ``max_m`` m closer to the person than it would be had it
    stayed on its starting spot (compared at each moment, so the person coming or going does not count) ("don't move
    towards them": backing off, turning or staying put are all fine)."""
    pid = _pid(b)
    px, py = b.pxy(pid)
    d = b.distance(pid)
    d_start = np.hypot(px - b.x[0], py - b.y[0])
    gain = float((d_start - d).max()) if len(d) else 0.0
    return gain <= max_m + 1e-6, f"at most {gain:+.2f} m closer to the person than from its starting spot " \
                                 f"(want <= {max_m})"


@predicate
def w_says_when(b: Body, any_of: list[str], after: str | None = None, before: str | None = None,
                within: float | None = None, after_marker: str | None = None, slack_s: float = 0.0) -> Verdict:
    """An utterance containing one of the phrases ``any_of`` (case and punctuation aside) starts once the person has
    done ``after`` and before they first do ``before`` (walking, stopped, speaking, waving, done_speaking; each if
    given), while they are within ``within`` m (if given), and once the last occurrence of ``after_marker`` (a
    marker, e.g. move: the robot has arrived) is over, give or take ``slack_s`` (if given) ("tell them their stop is
    next before they've finished", "once you're there, tell them to look under the rug")."""
    pid = _pid(b) if (after or before or within is not None) else None
    lo, hi, cond = -math.inf, math.inf, []
    if after is not None:
        t0 = _person_onset(b, pid, after)
        if t0 is None:
            return False, f"the person never did {after!r}"
        lo = max(lo, t0 - 1e-6)
        cond.append(f"after the person is {after} ({t0:.1f} s)")
    if before is not None:
        t1 = _person_onset(b, pid, before)
        if t1 is None:
            return False, f"the person never did {before!r}"
        hi = t1 - 1e-6
        cond.append(f"before the person is {before} ({t1:.1f} s)")
    if after_marker is not None:
        tm = marker_end(b, after_marker)
        if tm is None:
            return False, f"{after_marker} never happened"
        lo = max(lo, tm - slack_s - 1e-6)
        cond.append(f"once {after_marker} is over ({tm:.1f} s, {slack_s} s slack)")
    said = [e for e in b.events("say") if any(_contains(e["text"], p) for p in any_of)]
    hits = [e for e in said if lo <= float(e["t"]) < hi]
    if within is not None:
        d = b.distance(pid)
        hits = [e for e in hits if d[b.idx(float(e["t"]))] <= within + 1e-6]
        cond.append(f"within {within} m")
    where = f" ({', '.join(cond)})" if cond else ""
    return bool(hits), f"{len(hits)} utterance(s) with one of {list(any_of)[:6]}{where} (want >= 1); said " \
                       f"{[(round(float(e['t']), 1), e['text']) for e in b.events('say')][:6]}"


@predicate
def w_stretches_up(b: Body, after: str | None = None, min_deg: float = 12.0, min_m: float = 0.05) -> Verdict:
    """At some moment once the person has done ``after`` (walking, stopped, speaking, waving, done_speaking; if given)
    the head (quadruped: the nose, by body pitch) is tilted up by at least ``min_deg`` from where it started, or
    (quadruped) the body is raised at least ``min_m`` above its starting height ("copy her: stretch upwards")."""
    t0, where = _q_onset(b, after)
    keep = b.t >= t0 - 1e-6
    if not keep.any():
        return False, f"nothing happens{where}"
    up = float((-(b.nod - b.nod[0]))[keep].max())
    ok = up >= math.radians(min_deg) - 1e-9
    text = f"head/nose up by at most {math.degrees(up):.0f} deg{where} (want >= {min_deg})"
    if b.height is not None and len(b.height):
        rise = float((b.height - b.height[0])[keep].max())
        ok = ok or rise >= min_m - 1e-9
        text += f", body raised by at most {rise:+.2f} m (want >= {min_m})"
    return ok, text


@predicate
def w_looks_after_marker(b: Body, side: str, marker: str = "move", min_deg: float = 10.0) -> Verdict:
    """Once the last occurrence of ``marker`` (e.g. move: the base has stopped for good) is over, the gaze is turned to
    ``side`` (left, right, up, down; quadruped: up and down are the body's pitch) by at least ``min_deg`` from where
    it started, at some moment ("once you're beside them, look up at the sky"); the marker must happen."""
    t1 = marker_end(b, marker)
    if t1 is None:
        return False, f"{marker} never happened"
    reach = _reach(b, side)[b.t >= t1 - 1e-6]
    most = math.degrees(float(reach.max())) if reach.size else 0.0
    return most >= min_deg - 1e-6, f"after the last {marker} (over at {t1:.1f} s) the gaze went at most {most:.0f} " \
                                   f"deg {side} (want >= {min_deg})"


@predicate
def w_looks_after_line(b: Body, words: list[str], side: str, min_deg: float = 20.0, max_s: float = 5.0,
                       none_before: bool = True) -> Verdict:
    """The gaze turns to ``side`` (left, right, up, down) by at least ``min_deg`` from where it started within
    ``max_s`` seconds of the start of the first thing the person says that contains one of ``words``, and
    (``none_before``) not before that line ("when she says where the parcels go, glance at the shelf on your
    right")."""
    lines = [e for e in b.events("person_say") if any(_contains(e["text"], w) for w in words)]
    if not lines:
        return False, f"the person never said any of {list(words)}"
    t0 = float(lines[0]["t"])
    hit = np.flatnonzero(_reach(b, side) >= math.radians(min_deg) - 1e-9)
    times = [float(b.t[i]) for i in hit]
    early = [t for t in times if t < t0 - 1e-6]
    late = [t for t in times if t0 - 1e-6 <= t <= t0 + max_s + 1e-6]
    ok = bool(late) and (not none_before or not early)
    return ok, f"the line {lines[0]['text']!r} at {t0:.1f} s; gaze >= {min_deg} deg {side} first at " \
               f"{_t(times[0] if times else None)} s (want within {max_s} s of the line" + \
               (", not before)" if none_before else ")")


@predicate
def w_bows(b: Body, after: str | None = None, min_deg: float = 15.0, lowered_s: float = 0.5,
           within: float | None = None) -> Verdict:
    """A bow starts once the person has done ``after`` (walking, stopped, speaking, waving, done_speaking; if given),
    while they are within ``within`` m (if given): a nod (head, or the quadruped's body pitch) whose deepest point is at
    least ``min_deg`` below where the head (body pitch) was at the start, or a lowered pose (head down >= 0.3 rad;
    quadruped: body >= 8 cm low or nose down >= 0.2 rad) held for at least ``lowered_s`` ("return the greeting with a
    bow": a small nod is not a bow)."""
    t0, where = _q_onset(b, after)
    found = [("nod", float(b.t[_rise_start(b.nod, a, p)])) for a, p, _ in down_up_cycles(b.nod, NOD_AMPLITUDE)
             if math.degrees(float(b.nod[p] - b.nod[0])) >= min_deg - 1e-6]
    need = lowered_s * b.traj.rate_hz
    found += [("lowered", float(b.t[a])) for a, z in intervals(b.lowered()) if z - a + 1 >= need - 1e-6]
    found = [(k, t) for k, t in found if t >= t0 - 1e-6]
    if within is not None:
        d = b.distance(_pid(b))
        found = [(k, t) for k, t in found if d[b.idx(t)] <= within + 1e-6]
        where += f" within {within} m of the person"
    found.sort(key=lambda s: s[1])
    seen = ", ".join(f"{k}@{t:.1f}" for k, t in found[:8]) or "none"
    return bool(found), f"{len(found)} bow(s) (a nod >= {min_deg} deg or lowered >= {lowered_s} s){where} " \
                        f"(want >= 1): {seen}"


@predicate
def w_upright_when(b: Body, marker: str) -> Verdict:
    """The robot is upright (head near level; quadruped: standing with a level body) at the moment ``marker`` first
    happens ("get up, then sweep round": not turning while still lying down); the marker must happen."""
    t = marker_time(b, marker)
    if t is None:
        return False, f"{marker} never happened"
    i = b.idx(t)
    return bool(b.upright()[i]), f"{marker} first at {t:.1f} s, the robot then {b.posture_text(i)} (want upright)"


@predicate
def w_stays_in_sleep_pose(b: Body) -> Verdict:
    """The robot stays in its sleeping pose (head hanging, tilt >= 0.45 rad; quadruped: body down near the floor,
    height <= 0.25 m) from start to end ("glow for them, but don't get up")."""
    asleep = b.asleep()
    awake = float((~asleep).sum() / b.traj.rate_hz) if len(asleep) else 0.0
    return bool(len(asleep)) and bool(asleep.all()), f"out of the sleeping pose for {awake:.1f} s (want never)"


# --- part X ---------------------------------------------------------------------------------------------------------
# Predicates added for cases_x: plain two- or three-step commands whose checks need a little more than the existing
# predicates give: where the gaze is at each occurrence of a signal ("look right, then left, then right again,
# beeping each time you reach a side"), how long each nod takes, one by one ("three quick nods and then one slow
# one"), which colour the light shows during each occurrence of something, in order ("red on the first nod, yellow on
# the second and green on the third"), the body leaned to a side while something is under way ("lean to the left
# while you play the happy sound") and the head turned relative to the base once the base has done something ("turn
# right, then turn your head to look left").


@predicate
def x_sides_at(b: Body, marker: str, sides: list[str], min_deg: float = 15.0) -> Verdict:
    """The occurrences of ``marker`` (nod, shake, say[:WORDS], sound[:KIND], light[:COLOUR], leg_wave) are exactly as
    many as ``sides``, and when the i-th one starts the gaze is turned to ``sides[i]`` (left, right, up, down) by at
    least ``min_deg`` from where it started ("look right, then left, then right again, beeping each time you reach a
    side": a beep on the way, or back at the front, is not at a side)."""
    starts = [s for s, _ in _n_occurrences(b, marker)]
    got = []
    for s, side in zip(starts, sides):
        got.append(math.degrees(float(_reach(b, side)[b.idx(s)])))
    ok = len(starts) == len(sides) and all(g >= min_deg - 1e-6 for g in got)
    seen = ", ".join(f"{side} {g:.0f} deg at {s:.1f} s" for s, side, g in zip(starts, sides, got)) or "none"
    return ok, f"{len(starts)} {marker} (want {len(sides)}), gaze then: {seen} (want each >= {min_deg} deg to " \
               f"{list(sides)})"


@predicate
def x_nod_durations(b: Body, spans: list[list[float]]) -> Verdict:
    """The nods (see ``nods``; timed as ``nod_shape``: from leaving the level to being back up) are exactly as many
    as ``spans``, and the i-th takes between ``spans[i][0]`` and ``spans[i][1]`` seconds ("three quick nods and then
    one slow nod that takes about two seconds": four nods, the last one slow)."""
    got = [e - s for s, e, _ in _nod_spans(b)]
    ok = len(got) == len(spans) and all(lo - 1e-6 <= g <= hi + 1e-6 for g, (lo, hi) in zip(got, spans))
    return ok, f"{len(got)} nod(s) taking {[round(g, 2) for g in got]} s (want {len(spans)}, in " \
               f"{[list(s) for s in spans]} s)"


@predicate
def x_colours_during(b: Body, marker: str, colors: list[str]) -> Verdict:
    """The occurrences of ``marker`` (nod, shake, say[:WORDS], sound[:KIND], leg_wave) are exactly as many as
    ``colors``, and during the i-th one the named colour the light shows most is ``colors[i]`` ("nod three times:
    red on the first nod, yellow on the second and green on the third"; the right colours in the wrong order fail)."""
    for c in colors:
        _known(c)
    occ = _n_occurrences(b, marker)
    col = colour_names(b)
    shown = []
    for s, e in occ:
        names = [c for c in col[b.window(s, e)] if c not in ("off", "other")]
        shown.append(max(set(names), key=names.count) if names else None)
    ok = shown == list(colors)
    return ok, f"colours during each {marker}: {shown} (want exactly {list(colors)})"


@predicate
def x_roll_while(b: Body, marker: str, side: str, min_deg: float = 8.0, min_fraction: float = 0.6) -> Verdict:
    """While ``marker`` is under way (each occurrence of say[:WORDS], sound[:KIND], light[:COLOUR], nod, shake or
    leg_wave, from its start to its end; at least one) the body (quadruped: its roll, + leans right) is leaned to
    ``side`` (left, right) by at least ``min_deg`` from where it started for ``min_fraction`` of that time ("lean to
    the left while you play the happy sound"); a robot whose body cannot roll never leans."""
    if side not in ("left", "right"):
        raise ValueError(f"x_roll_while: side must be left or right, not {side!r}")
    if _T_ROLL not in b.traj.channels:
        return False, "this robot's body cannot lean (no body roll)"
    spans = _n_occurrences(b, marker)
    mask = np.zeros_like(b.t, dtype=bool)
    for s, e in spans:
        mask |= b.window(s, e)
    if not mask.any():
        return False, f"{marker} never happened"
    roll = b.traj.channel(_T_ROLL) - b.traj.channel(_T_ROLL)[0]
    lean = roll if side == "right" else -roll
    f = float((lean[mask] >= math.radians(min_deg) - 1e-9).mean())
    return f >= min_fraction, f"leaned >= {min_deg} deg {side} during {f:.0%} of the " \
                              f"{mask.sum() / b.traj.rate_hz:.1f} s of {marker} (want >= {min_fraction:.0%})"


@predicate
def x_head_turn_after(b: Body, side: str, marker: str = "turn", min_deg: float = 20.0) -> Verdict:
    """Once the last occurrence of ``marker`` (e.g. turn: the base has finished turning) is over, the head (quadruped:
    the body's yaw) is turned to ``side`` (left, right) of the base's own heading by at least ``min_deg``, at some
    moment ("turn 90 degrees to your right, then turn your head to look left": left of where the robot now faces,
    however it is turned from its start); the marker must happen."""
    if side not in ("left", "right"):
        raise ValueError(f"x_head_turn_after: side must be left or right, not {side!r}")
    t1 = marker_end(b, marker)
    if t1 is None:
        return False, f"{marker} never happened"
    turn = _turn_channel(b) - _turn_channel(b)[0]
    reach = (turn if side == "left" else -turn)[b.t >= t1 - 1e-6]
    most = math.degrees(float(reach.max())) if reach.size else 0.0
    return most >= min_deg - 1e-6, f"after the last {marker} (over at {t1:.1f} s) the head turned at most {most:.0f} " \
                                   f"deg {side} of the base (want >= {min_deg})"


# --- part Y ---------------------------------------------------------------------------------------------------------
# Predicates added for cases_y: social situations whose fitting response needs a little more than the existing
# predicates give: the robot's whole front (not just its eyes) kept turned to a person going by ("turn your whole
# body to keep facing her"), bobbing along to a beat (nods, a bobbing body or lifted paws, repeated), a question asked
# once the robot has done something ("once you're there, ask them what the question was"), and going back to sleep
# after waking ("wake up, bow, and go back to sleep").

_Y_BOB_AMPLITUDE = {"nod": 0.1, "height": 0.04, "leg": 0.08}  # rad, m, m: the least up-down excursion of a bob


@predicate
def y_front_on_person(b: Body, within: float = 3.0, min_fraction: float = 0.7, tol_deg: float = 25.0) -> Verdict:
    """The robot's front (its base heading, or a body that turns on the base) points at the person, within
    ``tol_deg``, for at least ``min_fraction`` of the moments they are within ``within`` m ("turn your whole body to
    keep facing her as she goes by": following her with the head alone, or a body twist on a base that stays put, is
    not)."""
    pid = _pid(b)
    mask = b.distance(pid) <= within + 1e-6
    if not mask.any():
        return False, f"the person is never within {within} m"
    f = float((b.heading_error(pid)[mask] <= math.radians(tol_deg) + 1e-9).mean())
    return f >= min_fraction - 1e-9, f"front within {tol_deg} deg of the person for {f:.0%} of the " \
                                     f"{mask.sum() / b.traj.rate_hz:.1f} s they are within {within} m " \
                                     f"(want >= {min_fraction:.0%})"


@predicate
def y_bobs(b: Body, min: int = 2, within: float | None = None, after: str | None = None) -> Verdict:
    """At least ``min`` up-down bobs on one part of the body: dips of the head (quadruped: body pitch) of at least 0.1
    rad, dips of the quadruped's body height of at least 4 cm, or lifts of a front foot of at least 8 cm (each counted
    at its deepest or highest point), counting only those while the person is within ``within`` m and once they have
    done ``after`` (walking, stopped, speaking, waving, done_speaking), if given ("bob along to the drum": nodding,
    bobbing up and down or marching on the spot all count; a single nod is no bobbing along)."""
    t0, where = _q_onset(b, after)
    near = np.ones_like(b.t, dtype=bool)
    if within is not None:
        near = b.distance(_pid(b)) <= within + 1e-6
        where += f" within {within} m of the person"
    chans: dict[str, tuple[np.ndarray, float]] = {b.nod_name: (b.nod, _Y_BOB_AMPLITUDE["nod"])}
    if b.height is not None:
        chans["body_height"] = (-b.height, _Y_BOB_AMPLITUDE["height"])  # a dip of the body is a rise of -height
    for leg in b.body_signals.legs:
        if leg in b.traj.channels:
            chans[leg] = (b.traj.channel(leg), _Y_BOB_AMPLITUDE["leg"])
    counts = {}
    for name, (x, amp) in chans.items():
        counts[name] = sum(1 for _, top, _ in down_up_cycles(x, amp) if b.t[top] >= t0 - 1e-6 and near[top])
    best = max(counts.values(), default=0)
    seen = ", ".join(f"{n} {c}" for n, c in counts.items())
    return best >= min, f"bobs{where}: {seen} (want >= {min} on one of them)"


@predicate
def y_asks_after_marker(b: Body, marker: str = "move", about: list[str] | None = None, slack_s: float = 0.3) -> Verdict:
    """The robot asks something (an utterance with a question mark or opening with a question word, containing one of
    ``about``, if given) that starts once the last occurrence of ``marker`` (e.g. move: the robot has arrived) is over,
    give or take ``slack_s`` ("go over to them, and once you're there, ask them what the question was": asking from
    across the room first is wrong); the marker must happen."""
    t1 = marker_end(b, marker)
    if t1 is None:
        return False, f"{marker} never happened"
    said = [e for e in b.events("say") if float(e["t"]) >= t1 - slack_s - 1e-6]
    hits = [e["text"] for e in said if _s_is_question(e["text"])
            and (not about or any(_contains(e["text"], w) for w in about))]
    what = f" about {list(about)}" if about else ""
    return bool(hits), f"{len(hits)} question(s){what} once the last {marker} is over ({t1:.1f} s) (want >= 1); " \
                       f"said {[(round(float(e['t']), 1), e['text']) for e in b.events('say')][:6]}"


@predicate
def y_back_asleep_at_end(b: Body, min_s: float = 0.5) -> Verdict:
    """The robot is upright (awake) at some moment and, after that, ends the run in its sleeping pose (head hanging,
    tilt >= 0.45 rad; quadruped: body down near the floor, height <= 0.25 m), held for at least the last ``min_s``
    seconds ("wake up, bow to the visitors and go back to sleep": staying up, or never waking, is wrong)."""
    up = np.flatnonzero(b.upright())
    if not up.size:
        return False, "the robot is never upright"
    asleep = b.asleep()
    runs = intervals(asleep)
    last = runs[-1] if runs else None
    ends = last is not None and last[1] == len(b.t) - 1 and last[0] > up[0]
    held = (last[1] - last[0] + 1) / b.traj.rate_hz if ends else 0.0
    ok = ends and held >= min_s - 1e-6
    return ok, f"upright first at {b.t[up[0]]:.1f} s; asleep at the end for {held:.1f} s (want >= {min_s}, after " \
               f"being upright)"
