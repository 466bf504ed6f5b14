"""Play a checked behaviour on a real Reachy Mini (or its daemon's simulation) through the ``reachy-mini`` SDK.

Why a separate player: the simulator's trajectory is the one thing that passed the safety layer, so the robot is
sent exactly that, sample by sample at the simulator's rate (``set_target``), rather than a re-interpretation of
the program's skill calls. On the way out every sample is checked again against the robot description (joint
ranges clamped, a step faster than a joint's ``max_velocity`` slowed down to it), so a trajectory file edited by
hand or made for another description cannot drive the robot past its limits. Ctrl-C (SIGINT) or SIGTERM sends
the robot to its rest pose at a safe speed. Speech and sounds are printed as captions: the SDK's audio needs the
daemon's media pipeline, which a headless daemon (``--no-media``) does not have.

Channel conventions (those of ``genem.robots.reachy_mini.config``): ``head_z`` m offset from rest; ``head_roll``,
``head_pitch`` (+ looks down), ``head_yaw`` (+ left, relative to the body) and ``body_yaw`` (+ left) in rad;
``antenna_left`` / ``antenna_right`` in rad. The SDK takes the head pose in the world frame, so the head's
yaw there is ``body_yaw + head_yaw``; its antennas are ordered ``[right, left]``.

The SDK is imported only when a robot is contacted: without the ``reachy`` extra the rest of genem works and
this module says how to install it.
"""

from __future__ import annotations

import math
import signal
import sys
import time
from dataclasses import dataclass, field
from typing import Any, Callable, Iterator

import numpy as np

from genem.robots.description import RobotDescription
from genem.sim.trajectory import Trajectory

TARGET_NAME = "reachy-mini"
ROBOT_NAME = "reachy_mini"
DEFAULT_HOST = "localhost"
DEFAULT_PORT = 8000
CONNECT_TIMEOUT_S = 5.0
JOINTS = ("head_z", "head_roll", "head_pitch", "head_yaw", "body_yaw", "antenna_left", "antenna_right")
INSTALL_HINT = "pip install 'genem[reachy]'"
# slack on a joint's max_velocity before a step counts as too fast: the trajectory's samples are rounded to
# 5 decimals, so a step exactly at the limit may read a hair above it
VELOCITY_SLACK = 1.02
MIN_MOVE_S = 0.5  # the shortest move to the first sample and back to rest
_ABS_VELOCITY_SLACK = 1e-3  # unit per second, the rounding of the samples again


class TargetError(Exception):
    """A one-line reason why the behaviour was not (fully) played on the robot."""


class RobotUnreachable(TargetError):
    """No Reachy Mini daemon answered at the given address."""


class SdkMissing(TargetError):
    """The ``reachy-mini`` package is not installed."""


@dataclass(frozen=True)
class TargetSpec:
    """Where the robot is: ``reachy-mini``, ``reachy-mini:HOST`` or ``reachy-mini:HOST:PORT``."""

    host: str = DEFAULT_HOST
    port: int = DEFAULT_PORT

    def __str__(self) -> str:
        host = f"[{self.host}]" if ":" in self.host else self.host
        return f"{host}:{self.port}"


def parse_target(text: str) -> TargetSpec:
    """Read a ``--target`` value; a ValueError says what is accepted."""
    usage = f"--target must be {TARGET_NAME}, {TARGET_NAME}:HOST or {TARGET_NAME}:HOST:PORT, not {text[:60]!r}"
    name, sep, rest = text.strip().partition(":")
    if name != TARGET_NAME:
        raise ValueError(usage)
    if not sep:
        return TargetSpec()
    host, port_text = rest, ""
    if rest.startswith("["):  # [IPv6]:PORT
        host, close, tail = rest[1:].partition("]")
        if not close or (tail and not tail.startswith(":")):
            raise ValueError(usage)
        port_text = tail[1:]
    elif rest.count(":") == 1:
        host, port_text = rest.split(":")
    if not host or any(c.isspace() for c in host) or len(host) > 253:
        raise ValueError(usage)
    port = DEFAULT_PORT
    if port_text:
        if not port_text.isdigit() or not 0 < int(port_text) < 65536:
            raise ValueError(f"{usage} (PORT is a number from 1 to 65535)")
        port = int(port_text)
    return TargetSpec(host, port)


# interventions that react to the scenario's people, not to what the program asked: a person walking up to the
# robot in the simulator says nothing about whether the program is safe to send
WORLD_INTERVENTIONS = frozenset({"person_approached"})


def dry_run_problems(result: Any) -> list[str]:
    """Why a simulated run may not go to the robot: an error, or any step where the safety layer had to step in.

    A run whose program asked for something the safety layer clamped or refused did not pass it: the robot is
    sent nothing, and the user sees what the layer did (the trace has the details)."""
    problems = []
    if getattr(result, "error", None) is not None:
        problems.append(f"the program stopped with an error in the simulator: {result.error}")
    kinds: dict[str, int] = {}
    for x in getattr(result, "interventions", []) or []:
        if x.get("kind") in WORLD_INTERVENTIONS:
            continue
        kinds[x.get("kind", "?")] = kinds.get(x.get("kind", "?"), 0) + 1
    if kinds:
        problems.append("the safety layer stepped in during the dry run (" +
                        ", ".join(f"{k} x{n}" for k, n in sorted(kinds.items())) + ")")
    return problems


# --- the outgoing stream --------------------------------------------------------------------------------------


@dataclass
class Enforcement:
    """One outgoing limit that had to act: a sample outside a joint's range, or a step too fast for it."""

    t: float
    joint: str
    kind: str  # "joint_limit" or "velocity_limit"
    requested: float
    applied: float

    def __str__(self) -> str:
        return f"t={self.t:.2f}s {self.kind} {self.joint}: {self.requested:.4g} -> {self.applied:.4g}"


@dataclass
class Plan:
    """What will be sent: one row of joint values (in ``JOINTS`` order) per trajectory sample."""

    t: np.ndarray  # (N,) seconds from the start
    values: np.ndarray  # (N, len(JOINTS))
    enforcements: list[Enforcement] = field(default_factory=list)
    captions: list[tuple[float, str]] = field(default_factory=list)

    def frame(self, i: int) -> dict[str, float]:
        return {name: float(v) for name, v in zip(JOINTS, self.values[i])}


def caption_of(event: dict) -> str | None:
    """The caption for a speech or sound event (None for other events)."""
    if event.get("kind") == "say":
        return f'says: "{event.get("text", "")}"'
    if event.get("kind") == "sound":
        return f"plays sound: {event.get('sound', '?')}"
    return None


def check_description(desc: RobotDescription) -> None:
    """The description must have every channel the player sends, with sane limits."""
    names = {j.name for j in desc.joints}
    missing = [j for j in JOINTS if j not in names]
    if missing:
        raise TargetError(f"robot {desc.name!r} has no joint(s) {', '.join(missing)}: the {TARGET_NAME} target "
                          f"plays {ROBOT_NAME} behaviours only")
    for name in JOINTS:
        j = desc.joint(name)
        if not (j.min <= j.max and j.max_velocity > 0 and math.isfinite(j.max_velocity)):
            raise TargetError(f"joint {name} of {desc.name!r} has no usable limits")


def plan(traj: Trajectory, desc: RobotDescription) -> Plan:
    """Enforce the description's limits on the trajectory, again, as it leaves for the robot.

    Each sample is clamped to its joint's range; a step from the previous *sent* value faster than the joint's
    max_velocity is cut to that speed (the robot lags behind and catches up as the trajectory allows). Every
    such change is recorded. A non-finite sample is held at the previous value."""
    check_description(desc)
    missing = [n for n in JOINTS if n not in traj.channels]
    if missing:
        raise TargetError(f"the trajectory has no channel(s) {', '.join(missing)}: was it made for {ROBOT_NAME}?")
    n = len(traj.t)
    if n == 0:
        raise TargetError("the trajectory is empty: nothing to play")
    t = np.asarray(traj.t, dtype=float)
    if not np.all(np.isfinite(t)) or np.any(np.diff(t) <= 0):
        raise TargetError("the trajectory's times are not increasing")
    raw = np.stack([traj.channel(name) for name in JOINTS], axis=1)
    out = np.empty_like(raw)
    enforcements: list[Enforcement] = []
    joints = [desc.joint(name) for name in JOINTS]
    for i in range(n):
        for k, j in enumerate(joints):
            want = raw[i, k]
            prev = out[i - 1, k] if i else None
            if not math.isfinite(want):
                applied = j.rest if prev is None else prev
                enforcements.append(Enforcement(float(t[i]), j.name, "joint_limit", float("nan"), applied))
                want = applied
            v = min(j.max, max(j.min, want))
            if v != want:
                enforcements.append(Enforcement(float(t[i]), j.name, "joint_limit", float(want), v))
            if prev is not None:
                step = j.max_velocity * (t[i] - t[i - 1])
                allowed = step * VELOCITY_SLACK + _ABS_VELOCITY_SLACK * (t[i] - t[i - 1])
                if abs(v - prev) > allowed:
                    limited = prev + math.copysign(step, v - prev)
                    enforcements.append(Enforcement(float(t[i]), j.name, "velocity_limit", float(v), limited))
                    v = limited
            out[i, k] = v
    captions = [(float(e["t"]), c) for e in traj.events if (c := caption_of(e)) is not None]
    return Plan(t=t, values=out, enforcements=enforcements, captions=sorted(captions))


def move_duration(desc: RobotDescription, start: dict[str, float], goal: dict[str, float]) -> float:
    """How long a move from ``start`` to ``goal`` takes with no joint faster than its max_velocity.

    The SDK's goto_target interpolates with a minimum-jerk profile, whose peak speed is 1.875 times the mean:
    the duration is stretched by that much so the peak, not the mean, stays within the limit."""
    longest = 0.0
    for name in JOINTS:
        j = desc.joint(name)
        if name in start and name in goal:
            longest = max(longest, abs(goal[name] - start[name]) / j.max_velocity)
    return max(MIN_MOVE_S, 1.875 * longest)


def rest_pose(desc: RobotDescription) -> dict[str, float]:
    """The safe pose the robot goes to on Ctrl-C and after an error: every joint at its rest."""
    return {name: min(desc.joint(name).max, max(desc.joint(name).min, desc.joint(name).rest)) for name in JOINTS}


# --- the SDK --------------------------------------------------------------------------------------------------


def _sdk() -> Any:
    try:
        import reachy_mini  # noqa: F401
        from reachy_mini import ReachyMini
        from reachy_mini.utils import create_head_pose
    except ImportError as e:
        raise SdkMissing(f"the {TARGET_NAME} target needs the Reachy Mini SDK ({e.name or 'reachy_mini'} is not "
                         f"installed): {INSTALL_HINT}") from None
    return ReachyMini, create_head_pose


def sdk_command(frame: dict[str, float]) -> tuple[np.ndarray, list[float], float]:
    """Our channels as the SDK's set_target/goto_target arguments: (head pose 4x4, [right, left], body_yaw)."""
    _, create_head_pose = _sdk()
    head = create_head_pose(z=frame["head_z"], roll=frame["head_roll"], pitch=frame["head_pitch"],
                            yaw=frame["body_yaw"] + frame["head_yaw"], degrees=False)
    return head, [frame["antenna_right"], frame["antenna_left"]], float(frame["body_yaw"])


def frame_from_state(state: dict) -> dict[str, float]:
    """Our channels from the daemon's ``GET /api/state/full`` (head_pose x/y/z/roll/pitch/yaw, body_yaw,
    antennas_position [right, left]): how tests and users read back what the robot did."""
    pose, antennas = state["head_pose"], state["antennas_position"]
    body = float(state["body_yaw"])
    yaw = math.remainder(float(pose["yaw"]) - body, math.tau)
    return {"head_z": float(pose["z"]), "head_roll": float(pose["roll"]), "head_pitch": float(pose["pitch"]),
            "head_yaw": yaw, "body_yaw": body, "antenna_left": float(antennas[1]),
            "antenna_right": float(antennas[0])}


def _present_frame(mini: Any) -> dict[str, float] | None:
    """Where the robot is now, from the SDK's last published state (None if it has not published one)."""
    from reachy_mini.utils.rotation import Rotation

    try:
        head = np.asarray(mini.get_current_head_pose(), dtype=float)
        head_joints, antennas = mini.get_current_joint_positions()
    except Exception:  # noqa: BLE001 - no state yet: the first move then takes its slowest safe time
        return None
    roll, pitch, yaw = Rotation.from_matrix(head[:3, :3]).as_euler("xyz")
    body = float(head_joints[0])  # the first head joint is the body's yaw
    return {"head_z": float(head[2, 3]), "head_roll": float(roll), "head_pitch": float(pitch),
            "head_yaw": math.remainder(float(yaw) - body, math.tau), "body_yaw": body,
            "antenna_left": float(antennas[1]), "antenna_right": float(antennas[0])}


def connect(spec: TargetSpec, timeout: float = CONNECT_TIMEOUT_S) -> Any:
    """Open the SDK's connection to the daemon at ``spec``; RobotUnreachable (one line) when none answers."""
    ReachyMini, _ = _sdk()
    import logging

    logging.getLogger("reachy_mini").setLevel(logging.ERROR)  # its INFO lines would bury the captions
    try:
        # network mode: exactly this host (no mDNS discovery, no fallback to another daemon); no media: the
        # player needs none, and a daemon without media (headless, --no-media) has none to give
        return ReachyMini(host=spec.host, port=spec.port, connection_mode="network", timeout=timeout,
                          automatic_body_yaw=False, media_backend="no_media", log_level="ERROR")
    except (ConnectionError, TimeoutError, OSError) as e:
        raise RobotUnreachable(f"no Reachy Mini answered at {spec} within {timeout:g} s (is reachy-mini-daemon "
                               f"running there?): {type(e).__name__}: {str(e).splitlines()[0] if str(e) else ''}"
                               .rstrip(": ")) from None


# --- playing --------------------------------------------------------------------------------------------------


@dataclass
class PlayReport:
    """What reached the robot."""

    sent: int  # samples sent with set_target
    planned: int
    sim_duration_s: float
    wall_s: float  # from the first sample to the last (the move to the first sample not included)
    interrupted: bool = False
    rested: bool = False
    enforcements: list[Enforcement] = field(default_factory=list)
    max_lateness_s: float = 0.0  # how late the worst sample was sent against the simulator's clock

    def to_dict(self) -> dict:
        return {"sent": self.sent, "planned": self.planned, "sim_duration_s": round(self.sim_duration_s, 4),
                "wall_s": round(self.wall_s, 4), "interrupted": self.interrupted, "rested": self.rested,
                "enforcements": [str(e) for e in self.enforcements],
                "max_lateness_s": round(self.max_lateness_s, 4)}


class _Interrupt:
    """SIGINT and SIGTERM raise KeyboardInterrupt while playing, even where the shell started us with SIGINT
    ignored (a background job): Ctrl-C must always mean 'go to rest'."""

    def __enter__(self) -> "_Interrupt":
        self._old = {}
        for sig in (signal.SIGINT, signal.SIGTERM):
            try:
                self._old[sig] = signal.signal(sig, self._raise)
            except ValueError:  # not the main thread: leave signals alone
                pass
        return self

    @staticmethod
    def _raise(signum: int, frame: Any) -> None:
        raise KeyboardInterrupt(signal.Signals(signum).name)

    def __exit__(self, *exc: Any) -> None:
        for sig, old in self._old.items():
            signal.signal(sig, old)


def _move_from(mini: Any, desc: RobotDescription, goal: dict[str, float],
               present: dict[str, float] | None = None) -> float:
    """The duration of a safe move to ``goal`` from where the robot is; where that is not known, as long as the
    longest move any joint could have to make (from one end of its range to the other)."""
    present = present or _present_frame(mini)
    if present is None:
        return move_duration(desc, {n: desc.joint(n).min for n in JOINTS}, {n: desc.joint(n).max for n in JOINTS})
    return move_duration(desc, present, goal)


def go_to_rest(mini: Any, desc: RobotDescription, present: dict[str, float] | None = None) -> float:
    """Move to the rest pose within every joint's speed limit; returns the move's duration."""
    rest = rest_pose(desc)
    duration = _move_from(mini, desc, rest, present)
    head, antennas, body_yaw = sdk_command(rest)
    mini.goto_target(head=head, antennas=antennas, body_yaw=body_yaw, duration=duration)
    return duration


def play(mini: Any, traj: Trajectory, desc: RobotDescription, *,
         caption: Callable[[float, str], None] | None = None, clock: Callable[[], float] = time.monotonic,
         on_sample: Callable[[int, float], None] | None = None) -> PlayReport:
    """Send the trajectory to a connected robot at the simulator's timing and leave it at rest.

    First a goto_target to the first sample (within the speed limits, from wherever the robot is), then one
    set_target per sample at its time; captions are printed when their time comes. On KeyboardInterrupt (Ctrl-C,
    SIGINT, SIGTERM) or an error the robot is sent to its rest pose and the exception goes on; at the end of the
    behaviour it also goes to rest."""
    p = plan(traj, desc)
    caption = caption or (lambda t, text: print(f"[{t:6.2f}s] {text}", flush=True))
    report = PlayReport(sent=0, planned=len(p.t), sim_duration_s=float(p.t[-1] - p.t[0]), wall_s=0.0,
                        enforcements=p.enforcements)
    captions: Iterator[tuple[float, str]] = iter(p.captions)
    next_caption = next(captions, None)
    with _Interrupt():
        try:
            first = p.frame(0)
            head, antennas, body_yaw = sdk_command(first)
            mini.goto_target(head=head, antennas=antennas, body_yaw=body_yaw, duration=_move_from(mini, desc, first))
            start = clock()
            t0 = float(p.t[0])
            for i in range(len(p.t)):
                due = start + (float(p.t[i]) - t0)
                delay = due - clock()
                if delay > 0:
                    time.sleep(delay)
                report.max_lateness_s = max(report.max_lateness_s, clock() - due)
                while next_caption is not None and next_caption[0] <= p.t[i] + 1e-9:
                    caption(*next_caption)
                    next_caption = next(captions, None)
                head, antennas, body_yaw = sdk_command(p.frame(i))
                mini.set_target(head=head, antennas=antennas, body_yaw=body_yaw)
                report.sent += 1
                if on_sample is not None:
                    on_sample(i, clock() - start)
            report.wall_s = clock() - start
            while next_caption is not None:  # speech queued past the last sample
                caption(*next_caption)
                next_caption = next(captions, None)
        except BaseException:
            report.interrupted = True
            report.wall_s = clock() - start if "start" in locals() else 0.0
            _rest_quietly(mini, desc, report)
            raise
    go_to_rest(mini, desc, p.frame(len(p.t) - 1))
    report.rested = True
    return report


def _rest_quietly(mini: Any, desc: RobotDescription, report: PlayReport) -> None:
    """Go to rest after an interruption; a second Ctrl-C during that move is ignored, an SDK error reported
    but not raised over the first one."""
    old = signal.getsignal(signal.SIGINT)
    try:
        signal.signal(signal.SIGINT, signal.SIG_IGN)
    except ValueError:
        old = None
    try:
        go_to_rest(mini, desc)
        report.rested = True
    except Exception as e:  # noqa: BLE001 - the robot may be gone: say so, keep the original exception
        print(f"warning: could not send the robot to rest: {type(e).__name__}: {e}", file=sys.stderr, flush=True)
    finally:
        if old is not None:
            signal.signal(signal.SIGINT, old)


def _lost_connection() -> tuple[type[BaseException], ...]:
    """What the SDK raises when the daemon goes away: its own ConnectionError/TimeoutError, or the websockets
    library's ConnectionClosed, which it lets through from a send."""
    kinds: list[type[BaseException]] = [ConnectionError, TimeoutError, OSError]
    try:
        from websockets.exceptions import ConnectionClosed

        kinds.append(ConnectionClosed)
    except ImportError:
        pass
    return tuple(kinds)


def play_on_target(traj: Trajectory, desc: RobotDescription, spec: TargetSpec, *,
                   timeout: float = CONNECT_TIMEOUT_S, **kwargs: Any) -> PlayReport:
    """Connect, play and disconnect (the SDK's context manager gives the daemon its media back)."""
    plan(traj, desc)  # refuse a bad trajectory before anything is contacted
    try:
        mini = connect(spec, timeout)
    except KeyboardInterrupt:
        raise TargetError("interrupted while connecting: nothing was sent to the robot") from None
    with mini:
        try:
            return play(mini, traj, desc, **kwargs)
        except _lost_connection() as e:  # play has tried to send it to rest already
            raise TargetError(f"lost the robot at {spec} while playing: {type(e).__name__}: {e}") from None
