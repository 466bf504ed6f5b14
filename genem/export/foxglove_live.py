"""A live view in Foxglove: a behaviour's run served over the Foxglove WebSocket protocol (foxglove-sdk) on
127.0.0.1, paced to wall-clock time, so a person opens Foxglove, connects to ``ws://127.0.0.1:PORT`` and watches.

The simulator runs faster than real time, in a sandboxed child process that hands back the whole trajectory; the
server is bound before the run (a port in use fails before any work), and the run's frames are then published at
the pace they were simulated (``speed`` times real time), after the first viewer subscribes.

Everything is derived from the trajectory and the MuJoCo scene of its robot (genem.sim.render.bodies): no robot is
named here. Channels (message times are simulated time from the start, in nanoseconds):

- ``/tf`` foxglove.FrameTransforms, every frame: ``world`` -> each body of the MuJoCo scene (the robot's bodies,
  each person's), by the body's name, with its world pose from MuJoCo's forward kinematics
- ``/scene`` foxglove.SceneUpdate: one entity per body, ``id`` ``body/NAME``, in that body's frame (frame-locked),
  with its geoms as cubes, spheres (and ellipsoids), cylinders (a capsule is a cylinder and two spheres), and
  ``walls`` in ``world``; sent when playback starts, to each new subscriber and every few seconds. The light geoms
  are entities of their own, ``light/NAME``, sent every frame in the colour the clip shows them
- ``/captions`` foxglove.SceneUpdate: a billboard text above the speaker (``caption/robot/N``,
  ``caption/PERSON/N``, in the speaker's root frame) while a line or a sound lasts, deleted at its end
- ``/speech`` foxglove.Log: each say, person_say and sound event (``name`` robot or the person's id)
- ``/state`` json: every robot channel of the trajectory's row (base pose, joints, light colour) and ``t``
- ``/people`` json: each person's x, y, yaw, walking, waving, speaking
- ``/events`` json: every trajectory event as it is recorded

The server advertises the ``time`` capability and broadcasts the simulated time with each frame.
Needs the ``live`` extra (``pip install 'genem[live]'``: foxglove-sdk).
"""

from __future__ import annotations

import json
import math
import threading
import time
from dataclasses import dataclass
from typing import Any, Callable

from genem.sim.trajectory import Trajectory

HOST = "127.0.0.1"  # only this: the live view is for the person at this machine
DEFAULT_PORT = 8766  # 8765 is `genem studio`'s default port (and Foxglove's own)
DEFAULT_WAIT_S = 120.0
MAX_WAIT_S = 3600.0
MAX_SPEED = 100.0
SETTLE_S = 0.5  # a viewer is done subscribing once this long has passed without a new subscription
SETTLE_MAX_S = 5.0  # ... or this long after its first one
REFRESH_S = 2.0  # the static scene is sent again this often (a viewer that cleared its scene gets it back)
# messages queued per viewer before the server drops the oldest (the SDK's default is small: a viewer busy for
# a moment, e.g. on a loaded machine while it subscribes, lost frames at the start of a run)
BACKLOG = 16384
HOLD_REFRESH_S = 1.0  # while the final frame is held, it is sent again this often
# after the last frame, the server stays up this long before it may be closed: the SDK sends from a queue per
# viewer and drops what is still queued when it stops (a loaded machine lost the final frame of a run)
DRAIN_S = 1.5
PERSON_LINE_S = 2.5
MIN_SOUND_S = 1.0
CAPTION_ABOVE_M = 0.35
TOPICS = ("/tf", "/scene", "/captions", "/speech", "/state", "/people", "/events")
SPEECH_KINDS = ("say", "person_say", "sound")
ROBOT_CAPTION_RGBA = (1.0, 1.0, 1.0, 1.0)
WORLD_FRAME = "world"


class LiveError(ValueError):
    """The live view cannot be served as asked (one line saying why)."""


def _sdk():
    try:
        import foxglove
        from foxglove import channels, messages
    except ImportError as err:
        raise LiveError("the live view needs the live extra: pip install 'genem[live]' (foxglove-sdk)") from err
    return foxglove, channels, messages


def check_options(port: int, wait_s: float, speed: float) -> None:
    """LiveError for a port, wait or speed the live view cannot use."""
    if not 0 <= port <= 65535:
        raise LiveError(f"--live-port must be a port from 1 to 65535 (0: any free one), not {port}")
    if not (math.isfinite(wait_s) and 0 <= wait_s <= MAX_WAIT_S):
        raise LiveError(f"--live-wait must be seconds from 0 to {MAX_WAIT_S:g} (0: play at once), not {wait_s}")
    if not (math.isfinite(speed) and 0 < speed <= MAX_SPEED):
        raise LiveError(f"--live-speed must be a factor of real time in (0, {MAX_SPEED:g}], not {speed}")


def _ns(t: float) -> int:
    return int(round(float(t) * 1e9))


@dataclass
class Caption:
    start: float
    end: float
    speaker: str  # "robot" or a person's id
    text: str


def captions(traj: Trajectory) -> list[Caption]:
    """The lines and sounds to show, each for as long as it lasts (a person's line and a short sound: long enough
    to read)."""
    out = []
    for e in traj.events:
        t = float(e["t"])
        if e["kind"] == "say":
            out.append(Caption(t, t + float(e.get("duration", 1.0)), "robot", str(e.get("text", ""))))
        elif e["kind"] == "person_say":
            out.append(Caption(t, t + PERSON_LINE_S, str(e.get("person", "")), str(e.get("text", ""))))
        elif e["kind"] == "sound":
            out.append(Caption(t, t + max(MIN_SOUND_S, float(e.get("duration", 0.0))), "robot",
                               f"♪ {e.get('sound', '')}"))
    return out


@dataclass
class PlayStats:
    """What a playback sent, and how closely it kept to its schedule."""

    frames: int = 0
    messages: int = 0
    wall_s: float = 0.0
    late_ms_max: float = 0.0  # the most a frame went out after its time
    late_ms_median: float = 0.0
    subscribers: int = 0


@dataclass
class _Scene:
    """The trajectory's MuJoCo scene, in the shapes the Foxglove messages need."""

    names: dict[int, str]  # body id -> frame name
    moving: list[int]
    geoms: list[dict]
    pos: Any  # frames x moving x 3
    quat: Any  # frames x moving x 4 (w, x, y, z)
    light: Any  # frames x 3
    t: list[float]
    roots: dict[str, str]  # speaker ("robot", person id) -> the frame its caption follows
    tops: dict[str, float]  # speaker -> caption height above its root frame


def _scene(traj: Trajectory) -> _Scene:
    import numpy as np

    from genem.sim.render import bodies

    try:
        geometry = bodies.geometry(traj)
        fr = bodies.frames(traj, traj.rate_hz)
    except ValueError as e:  # a robot without a scene model, an empty trajectory
        raise LiveError(f"the live view cannot show this run: {e}") from e
    names: dict[int, str] = {}
    for b in geometry["bodies"]:
        names[b["id"]] = WORLD_FRAME if b["id"] == 0 else (b["name"] or f"body{b['id']}")
    parent = {b["id"]: b["parent"] for b in geometry["bodies"]}
    n = len(fr["t"])
    moving = list(fr["bodies"])
    pos = np.asarray(fr["pos"], float).reshape(n, len(moving), 3)
    quat = np.asarray(fr["quat"], float).reshape(n, len(moving), 4)
    person_body = dict(zip(geometry["people"], traj.people))  # MuJoCo's person{i} -> the trajectory's id
    root_of: dict[int, int] = {}
    for b in moving:
        r = b
        while parent.get(r, 0) != 0:
            r = parent[r]
        root_of[b] = r
    speaker_of = {r: person_body.get(names[r], "robot") for r in sorted(set(root_of.values()))}
    roots: dict[str, str] = {}
    for r, speaker in speaker_of.items():
        roots.setdefault(speaker, names[r])
    # a caption's height: the top of the speaker's geoms in the first frame, above the frame it follows
    index = {b: k for k, b in enumerate(moving)}
    frame_z = {names[b]: pos[0, index[b], 2] for b in moving}
    tops: dict[str, float] = {}
    for g in geometry["geoms"]:
        b = g["body"]
        if b not in root_of:
            continue
        speaker = speaker_of[root_of[b]]
        z = pos[0, index[b], 2] - frame_z[roots[speaker]] + g["pos"][2] + max(g["size"])
        tops[speaker] = max(tops.get(speaker, 0.0), float(z))
    return _Scene(names=names, moving=moving, geoms=geometry["geoms"], pos=pos, quat=quat,
                  light=np.asarray(fr["light"], float), t=list(fr["t"]), roots=roots, tops=tops)


class _Listener:
    """The server's callbacks (called on its threads): who is subscribed to what."""

    def __init__(self) -> None:
        self.changed = threading.Condition()
        self.new_subscription = threading.Event()
        self.subscriptions: set[tuple[int, int]] = set()

    def on_subscribe(self, client: Any, channel: Any) -> None:  # foxglove.websocket Client, ChannelView
        with self.changed:
            self.subscriptions.add((client.id, channel.id))
            self.changed.notify_all()
        self.new_subscription.set()

    def on_unsubscribe(self, client: Any, channel: Any) -> None:
        with self.changed:
            self.subscriptions.discard((client.id, channel.id))

    def clients(self) -> int:
        with self.changed:
            return len({c for c, _ in self.subscriptions})

    def wait_for_subscription(self, timeout_s: float) -> bool:
        with self.changed:
            return self.changed.wait_for(lambda: bool(self.subscriptions), timeout_s)


class LiveServer:
    """A Foxglove WebSocket server on 127.0.0.1 that plays trajectories (see the module's docstring).

    Bind it before the work (``LiveServer(port)`` raises LiveError when the SDK is missing or the port is taken),
    :meth:`play` a trajectory, :meth:`close` it."""

    def __init__(self, port: int = DEFAULT_PORT, *, name: str = "genem") -> None:
        foxglove, _, _ = _sdk()
        self._fg = foxglove
        self._context = foxglove.Context()
        self._listener = _Listener()
        try:
            self._server = foxglove.start_server(
                name=name, host=HOST, port=port, capabilities=[foxglove.Capability.Time],
                server_listener=self._listener, context=self._context, message_backlog_size=BACKLOG)
        except RuntimeError as e:
            why = str(e)
            if "in use" in why.lower():
                raise LiveError(f"port {port} on {HOST} is in use (is another genem --live or a Foxglove bridge "
                                "running?): choose another with --live-port (0: any free port)") from e
            raise LiveError(f"the live view could not listen on {HOST}:{port}: {why}") from e
        self.port = int(self._server.port)
        self._closed = False
        self.holding = False  # playback is over and the final frame is up (Ctrl-C then is the normal end)
        # Every channel exists before anyone can know the address: a client that subscribes to a channel
        # advertised while it connects can be told "Unknown channel ID" (seen with foxglove-sdk 0.30).
        self._channels = self._open_channels()

    @property
    def url(self) -> str:
        return f"ws://{HOST}:{self.port}"

    def app_url(self) -> str | None:
        """Foxglove's web app, opened on this server (the page is Foxglove's; it connects to this machine)."""
        return self._server.app_url()

    def close(self) -> None:
        if not self._closed:
            self._closed = True
            for ch in self._channels.values():
                ch.close()
            self._server.stop()

    # --- channels ---------------------------------------------------------------------------------------------

    def _open_channels(self) -> dict[str, Any]:
        from foxglove import channels as ch

        fg = self._fg
        number = {"type": "number"}
        state_schema = {"title": "genem.RobotState", "type": "object", "properties": {"t": number},
                        "additionalProperties": number}  # the robot's channels: base pose, joints, light
        person = {"type": "object", "properties": {"x": number, "y": number, "yaw": number,
                                                   "walking": {"type": "boolean"}, "waving": {"type": "boolean"},
                                                   "speaking": {"type": "boolean"}}}
        people_schema = {"title": "genem.People", "type": "object",
                         "properties": {"t": number, "people": {"type": "object", "additionalProperties": person}}}
        events_schema = {"title": "genem.Event", "type": "object",
                         "properties": {"t": number, "kind": {"type": "string"}}}
        ctx = self._context
        return {
            "/tf": ch.FrameTransformsChannel("/tf", context=ctx),
            "/scene": ch.SceneUpdateChannel("/scene", context=ctx),
            "/captions": ch.SceneUpdateChannel("/captions", context=ctx),
            "/speech": ch.LogChannel("/speech", context=ctx),
            "/state": fg.Channel("/state", schema=state_schema, context=ctx),
            "/people": fg.Channel("/people", schema=people_schema, context=ctx),
            "/events": fg.Channel("/events", schema=events_schema, context=ctx),
        }

    def channel_id(self, topic: str) -> int:
        return self._channels[topic].id()

    # --- playing ----------------------------------------------------------------------------------------------

    def wait_for_viewer(self, timeout_s: float) -> bool:
        """True once a viewer is subscribed to a channel; one that just came gets SETTLE_S for its other panels."""
        if self._listener.clients():
            return True
        if not self._listener.wait_for_subscription(timeout_s):
            return False
        # the viewer subscribes its channels one by one (slower on a loaded machine): start once no new
        # subscription has come for SETTLE_S, so that no channel misses the first frames
        deadline = time.monotonic() + SETTLE_MAX_S
        while time.monotonic() < deadline:
            self._listener.new_subscription.clear()
            if not self._listener.new_subscription.wait(SETTLE_S):
                break
        return True

    def play(self, traj: Trajectory, *, wait_s: float = DEFAULT_WAIT_S, speed: float = 1.0, hold: bool = False,
             say: Callable[[str], None] = lambda s: None) -> PlayStats | None:
        """Publish ``traj`` frame by frame at ``speed`` times real time, once a viewer has subscribed (None when
        none did within ``wait_s``; 0: play at once); with ``hold``, then keep the final frame up until
        KeyboardInterrupt. ``say`` reports progress in one line each."""
        if not traj.t:
            raise LiveError("the run has no frames to show")
        scene = _scene(traj)
        if wait_s > 0 and not self._listener.clients():
            say(f"live view: waiting up to {wait_s:g} s for a viewer at {self.url} "
                "(Foxglove: Open connection > Foxglove WebSocket)")
            if not self.wait_for_viewer(wait_s):
                say(f"live view: no viewer subscribed to {self.url} within {wait_s:g} s (--live-wait); not played")
                return None
        pub = _Publisher(self, traj, scene)
        stats = pub.run(speed)
        stats.subscribers = self._listener.clients()
        say(f"live view: played {traj.duration:.1f} s of simulated time in {stats.wall_s:.1f} s "
            f"({stats.frames} frames, {stats.messages} messages, latest frame {stats.late_ms_max:.0f} ms late)")
        if not hold:
            time.sleep(DRAIN_S)
        else:
            self.holding = True
            say(f"live view: showing the final frame at {self.url}; Ctrl-C to stop")
            pub.hold()
        return stats


class _Publisher:
    """One playback of a trajectory: builds the messages of each frame and sends them on time."""

    def __init__(self, server: LiveServer, traj: Trajectory, scene: _Scene) -> None:
        from foxglove import messages as m

        self.m = m
        self.server = server
        self.traj = traj
        self.scene = scene
        self.ch = server._channels
        self.listener = server._listener
        self.stats = PlayStats()
        self.caps = captions(traj)
        self.person_rgba = {}
        from genem.sim.render.scene import person_colour

        for i, pid in enumerate(traj.people):
            self.person_rgba[pid] = (*person_colour(i), 1.0)
        self.static = self._static_entities()

    # --- message parts ----------------------------------------------------------------------------------------

    def _stamp(self, ns: int):
        return self.m.Timestamp(ns // 1_000_000_000, ns % 1_000_000_000)

    def _pose(self, pos, quat_wxyz):
        m = self.m
        w, x, y, z = (float(v) for v in quat_wxyz)
        return m.Pose(position=m.Vector3(x=float(pos[0]), y=float(pos[1]), z=float(pos[2])),
                      orientation=m.Quaternion(x=x, y=y, z=z, w=w))

    def _primitives(self, geoms: list[dict], rgba_of: Callable[[dict], tuple]) -> dict[str, list]:
        """A body's geoms as Foxglove primitives (MuJoCo sizes are half sizes and radii)."""
        m = self.m
        out: dict[str, list] = {"cubes": [], "spheres": [], "cylinders": []}
        for g in geoms:
            color = m.Color(**dict(zip("rgba", (float(c) for c in rgba_of(g)))))
            pose = self._pose(g["pos"], g["quat"])
            s = g["size"]
            if g["type"] == "box":
                out["cubes"].append(m.CubePrimitive(pose=pose, size=m.Vector3(x=2 * s[0], y=2 * s[1], z=2 * s[2]),
                                                    color=color))
            elif g["type"] == "sphere":
                d = 2 * s[0]
                out["spheres"].append(m.SpherePrimitive(pose=pose, size=m.Vector3(x=d, y=d, z=d), color=color))
            elif g["type"] == "ellipsoid":
                out["spheres"].append(m.SpherePrimitive(pose=pose, size=m.Vector3(x=2 * s[0], y=2 * s[1],
                                                                                  z=2 * s[2]), color=color))
            elif g["type"] in ("cylinder", "capsule"):
                d, length = 2 * s[0], 2 * s[1]
                out["cylinders"].append(m.CylinderPrimitive(pose=pose, size=m.Vector3(x=d, y=d, z=length),
                                                            bottom_scale=1.0, top_scale=1.0, color=color))
                if g["type"] == "capsule":  # the two caps, at the ends of its axis (the geom's z)
                    for sign in (1.0, -1.0):
                        end = _along_z(g["pos"], g["quat"], sign * s[1])
                        out["spheres"].append(m.SpherePrimitive(pose=self._pose(end, g["quat"]),
                                                                size=m.Vector3(x=d, y=d, z=d), color=color))
        return out

    def _static_entities(self) -> list[tuple[str, str, dict]]:
        """(entity id, frame, primitives) for every body's geoms but the lights."""
        by_body: dict[int, list[dict]] = {}
        for g in self.scene.geoms:
            if not g["light"]:
                by_body.setdefault(g["body"], []).append(g)
        out = []
        for b, geoms in sorted(by_body.items()):
            frame = self.scene.names[b]
            out.append(("walls" if b == 0 else f"body/{frame}", frame, self._primitives(geoms, lambda g: g["rgba"])))
        return out

    def _entity(self, ns: int, eid: str, frame: str, prims: dict, **kw):
        return self.m.SceneEntity(timestamp=self._stamp(ns), frame_id=frame, id=eid, frame_locked=True, **prims, **kw)

    # --- sending ----------------------------------------------------------------------------------------------

    def _log(self, topic: str, msg, ns: int) -> None:
        self.ch[topic].log(msg, log_time=ns)
        self.stats.messages += 1

    def send_static(self, ns: int) -> None:
        self._log("/scene", self.m.SceneUpdate(entities=[self._entity(ns, eid, frame, prims)
                                                         for eid, frame, prims in self.static]), ns)

    def send_frame(self, i: int) -> None:
        m, sc, traj = self.m, self.scene, self.traj
        t = sc.t[i]
        ns = _ns(t)
        stamp = self._stamp(ns)
        transforms = [m.FrameTransform(timestamp=stamp, parent_frame_id=WORLD_FRAME, child_frame_id=sc.names[b],
                                       translation=m.Vector3(x=float(sc.pos[i, k, 0]), y=float(sc.pos[i, k, 1]),
                                                             z=float(sc.pos[i, k, 2])),
                                       rotation=m.Quaternion(x=float(sc.quat[i, k, 1]), y=float(sc.quat[i, k, 2]),
                                                             z=float(sc.quat[i, k, 3]), w=float(sc.quat[i, k, 0])))
                      for k, b in enumerate(sc.moving)]
        self._log("/tf", m.FrameTransforms(transforms=transforms), ns)
        rgb = tuple(float(c) for c in sc.light[i])
        lights = [g for g in sc.geoms if g["light"]]
        if lights:
            entities = [self._entity(ns, f"light/{g['name'] or sc.names[g['body']]}", sc.names[g["body"]],
                                     self._primitives([g], lambda _g: (*rgb, 1.0))) for g in lights]
            self._log("/scene", m.SceneUpdate(entities=entities), ns)
        row = traj.index_at(t)
        state = {"t": t, **{c: float(traj.channels[c][row]) for c in traj.channel_names}}
        self._log("/state", state, ns)
        if traj.people:
            people = {pid: {k: (float(v[row]) if k in ("x", "y", "yaw") else bool(v[row])) for k, v in rec.items()}
                      for pid, rec in traj.people.items()}
            self._log("/people", {"t": t, "people": people}, ns)
        self.server._server.broadcast_time(ns)

    def send_event(self, event: dict) -> None:
        m = self.m
        ns = _ns(event["t"])
        self._log("/events", {k: v for k, v in event.items() if _jsonable(v)}, ns)
        kind = event.get("kind")
        if kind in SPEECH_KINDS:
            speaker = str(event.get("person", "robot")) if kind == "person_say" else "robot"
            text = str(event.get("text", "")) if kind != "sound" else f"♪ {event.get('sound', '')}"
            self._log("/speech", m.Log(timestamp=self._stamp(ns), level=m.LogLevel.Info, message=text,
                                       name=speaker), ns)

    def send_caption(self, k: int, cap: Caption, start: bool) -> None:
        """Show caption number ``k`` (``start``) or take it down; each has an id of its own, so a sound's end does
        not take down a line said meanwhile."""
        m = self.m
        eid = f"caption/{cap.speaker}/{k}"
        frame = self.scene.roots.get(cap.speaker, WORLD_FRAME)
        ns = _ns(cap.start if start else cap.end)
        if not start:
            self._log("/captions", m.SceneUpdate(deletions=[m.SceneEntityDeletion(
                timestamp=self._stamp(ns), type=m.SceneEntityDeletionType.MatchingId, id=eid)]), ns)
            return
        rgba = self.person_rgba.get(cap.speaker, ROBOT_CAPTION_RGBA)
        z = self.scene.tops.get(cap.speaker, 1.0) + CAPTION_ABOVE_M
        label = cap.text if cap.speaker == "robot" or cap.text.startswith("♪") else f"{cap.speaker}: {cap.text}"
        text = m.TextPrimitive(pose=m.Pose(position=m.Vector3(x=0.0, y=0.0, z=z),
                                           orientation=m.Quaternion(x=0.0, y=0.0, z=0.0, w=1.0)),
                               billboard=True, font_size=18.0, scale_invariant=True,
                               color=m.Color(**dict(zip("rgba", rgba))), text=label)
        self._log("/captions", m.SceneUpdate(entities=[self._entity(
            ns, eid, frame, {"texts": [text]}, lifetime=m.Duration.from_secs(max(0.0, cap.end - cap.start)))]), ns)

    def _timeline(self) -> list[tuple[float, int, Callable[[], None]]]:
        """Everything to send, by simulated time; at one time the frame first, then the captions that end, the
        events, the captions that begin."""
        items: list[tuple[float, int, int, Callable[[], None]]] = []
        for i, t in enumerate(self.scene.t):
            items.append((t, 0, i, lambda i=i: self._frame(i)))
        for j, cap in enumerate(self.caps):
            end = min(cap.end, self.scene.t[-1])
            items.append((end, 1, j, lambda j=j, c=cap: self.send_caption(j, c, False)))
            items.append((cap.start, 3, j, lambda j=j, c=cap: self.send_caption(j, c, True)))
        for j, e in enumerate(sorted(self.traj.events, key=lambda e: float(e["t"]))):
            items.append((float(e["t"]), 2, j, lambda e=e: self.send_event(e)))
        items.sort(key=lambda x: x[:3])
        return [(t, k, fn) for t, k, _, fn in items]

    def _frame(self, i: int) -> None:
        if self.listener.new_subscription.is_set():  # a viewer came: give it the scene
            self.listener.new_subscription.clear()
            self.send_static(_ns(self.scene.t[i]))
        self.send_frame(i)
        self.stats.frames += 1

    def run(self, speed: float) -> PlayStats:
        self.listener.new_subscription.clear()
        self.send_static(0)
        late: list[float] = []
        start = time.monotonic()
        last_static = start
        for t, kind, fn in self._timeline():
            due = start + t / speed
            now = time.monotonic()
            if due > now:
                time.sleep(due - now)
            if kind == 0:
                late.append(max(0.0, time.monotonic() - due) * 1000)
                if time.monotonic() - last_static > REFRESH_S:
                    self.send_static(_ns(t))
                    last_static = time.monotonic()
            fn()
        self.stats.wall_s = time.monotonic() - start
        if late:
            late.sort()
            self.stats.late_ms_max = late[-1]
            self.stats.late_ms_median = late[len(late) // 2]
        return self.stats

    def hold(self) -> None:
        """Send the final frame again and again until KeyboardInterrupt."""
        last = len(self.scene.t) - 1
        while True:
            self.listener.new_subscription.wait(HOLD_REFRESH_S)
            self.listener.new_subscription.clear()
            self.send_static(_ns(self.scene.t[last]))
            self.send_frame(last)


def _along_z(pos, quat_wxyz, d: float) -> list[float]:
    """``pos`` moved ``d`` along the z axis of the rotation ``quat_wxyz``."""
    w, x, y, z = quat_wxyz
    axis = (2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y))
    return [float(p + d * a) for p, a in zip(pos, axis)]


def _jsonable(v: Any) -> bool:
    try:
        json.dumps(v)
        return True
    except (TypeError, ValueError):
        return False


__all__ = ["DEFAULT_PORT", "HOST", "LiveError", "LiveServer", "PlayStats", "captions", "check_options"]
