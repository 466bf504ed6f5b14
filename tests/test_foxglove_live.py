"""The live view in Foxglove (`genem run/generate --live`): the real command serves a run over the Foxglove
WebSocket protocol; an independent client (the `websockets` package, speaking the protocol from its spec) connects,
subscribes to every channel, decodes the messages (protobuf with the advertised descriptors, JSON) and compares
them with the run's trajectory.json."""

from __future__ import annotations

import asyncio
import base64
import json
import math
import os
import re
import socket
import struct
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import pytest
from typer.testing import CliRunner

from genem.cli import app
from genem.sim.trajectory import Trajectory

pytest.importorskip("foxglove")
websockets = pytest.importorskip("websockets")
from google.protobuf import descriptor_pb2, descriptor_pool, json_format, message_factory  # noqa: E402
from google.protobuf.duration_pb2 import Duration  # noqa: E402
from google.protobuf.timestamp_pb2 import Timestamp  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
SUBPROTOCOL = "foxglove.sdk.v1"  # the Foxglove WebSocket protocol, as the SDK names it (framing of ws-protocol v1)
SPEED = 10.0  # the teach oracle's 15.7 s play in about 1.6 s
TOPICS = {"/tf": "foxglove.FrameTransforms", "/scene": "foxglove.SceneUpdate", "/captions": "foxglove.SceneUpdate",
          "/speech": "foxglove.Log", "/state": "genem.RobotState", "/people": "genem.People",
          "/events": "genem.Event"}
runner = CliRunner()


@dataclass
class Session:
    """What one client saw of one `--live` command, and the run it served."""

    server_info: dict
    channels: dict[str, dict]  # topic -> advertised channel
    first_advertised: set[str] = field(default_factory=set)  # the topics of the first advertise message
    messages: dict[str, list[tuple[float, int, object]]] = field(default_factory=dict)  # topic -> (recv, ns, msg)
    times: list[int] = field(default_factory=list)  # the server's time broadcasts
    stderr: str = ""
    returncode: int | None = None
    port: int = 0
    listening: list[str] = field(default_factory=list)
    traj: Trajectory | None = None


def _decoder(channel: dict):
    """A function bytes -> dict for an advertised channel: protobuf through its own FileDescriptorSet, or JSON."""
    if channel["encoding"] == "json":
        return lambda data: json.loads(data)
    assert channel["encoding"] == "protobuf" and channel["schemaEncoding"] == "protobuf"
    pool = descriptor_pool.DescriptorPool()
    fds = descriptor_pb2.FileDescriptorSet.FromString(base64.b64decode(channel["schema"]))
    for f in fds.file:
        pool.Add(f)
    cls = message_factory.GetMessageClass(pool.FindMessageTypeByName(channel["schemaName"]))
    return lambda data: json_format.MessageToDict(cls.FromString(data), preserving_proto_field_name=True,
                                                  always_print_fields_with_no_presence=True)


def _listening_addresses(port: int) -> list[str]:
    """The local addresses with a TCP socket listening on ``port`` (Linux /proc)."""
    out = []
    for name in ("/proc/net/tcp", "/proc/net/tcp6"):
        try:
            lines = Path(name).read_text().splitlines()[1:]
        except OSError:
            continue
        for line in lines:
            local, state = line.split()[1], line.split()[3]
            addr, p = local.split(":")
            if int(p, 16) == port and state == "0A":  # LISTEN
                out.append(socket.inet_ntoa(struct.pack("<I", int(addr, 16))) if len(addr) == 8 else addr)
    return out


async def _watch(args: list[str], out: Path, deadline_s: float = 90.0) -> Session:
    """Start ``genem ARGS --live --live-port 0 --live-exit``, connect when it prints its address, subscribe to every
    channel once all are advertised, and record everything until the server closes the connection."""
    env = {**os.environ, "PYTHONPATH": f"{ROOT}{os.pathsep}{os.environ.get('PYTHONPATH', '')}"}
    proc = await asyncio.create_subprocess_exec(
        sys.executable, "-m", "genem.cli", *args, "--out", str(out), "--live", "--live-port", "0", "--live-exit",
        "--live-speed", str(SPEED), "--live-wait", "60", env=env, cwd=str(out.parent),
        stdout=asyncio.subprocess.DEVNULL, stderr=asyncio.subprocess.PIPE)
    stderr: list[str] = []

    async def address() -> int:
        while True:
            line = (await proc.stderr.readline()).decode()
            if not line:
                raise AssertionError("the command ended without printing its address:\n" + "".join(stderr))
            stderr.append(line)
            if m := re.search(r"ws://127\.0\.0\.1:(\d+)", line):
                return int(m.group(1))

    async def rest() -> None:
        while line := await proc.stderr.readline():
            stderr.append(line.decode())

    try:
        port = await asyncio.wait_for(address(), deadline_s)
        reader = asyncio.create_task(rest())
        listening = _listening_addresses(port)
        async with asyncio.timeout(deadline_s), websockets.connect(
                f"ws://127.0.0.1:{port}", subprotocols=[SUBPROTOCOL], max_size=None) as ws:
            assert ws.subprotocol == SUBPROTOCOL
            info = json.loads(await ws.recv())
            session = Session(server_info=info, channels={}, port=port, listening=listening)
            subs: dict[int, str] = {}
            decoders = {}
            async for raw in ws:  # ends when the server closes the connection (--live-exit)
                if isinstance(raw, str):
                    msg = json.loads(raw)
                    if msg["op"] == "advertise":
                        if not session.channels:
                            session.first_advertised = {ch["topic"] for ch in msg["channels"]}
                        for ch in msg["channels"]:
                            session.channels[ch["topic"]] = ch
                        if set(TOPICS) <= set(session.channels) and not subs:
                            subs = {k: topic for k, topic in enumerate(TOPICS)}
                            decoders = {k: _decoder(session.channels[t]) for k, t in subs.items()}
                            await ws.send(json.dumps({"op": "subscribe", "subscriptions": [
                                {"id": k, "channelId": session.channels[t]["id"]} for k, t in subs.items()]}))
                    continue
                op = raw[0]
                if op == 0x01:  # messageData: subscription id, log time, payload
                    sub, ns = struct.unpack_from("<IQ", raw, 1)
                    session.messages.setdefault(subs[sub], []).append((time.monotonic(), ns, decoders[sub](raw[13:])))
                elif op == 0x02:  # time
                    session.times.append(struct.unpack_from("<Q", raw, 1)[0])
        session.returncode = await asyncio.wait_for(proc.wait(), deadline_s)
        await asyncio.wait_for(reader, deadline_s)
    finally:
        if proc.returncode is None:
            proc.kill()
            await proc.wait()
    session.stderr = "".join(stderr)
    session.traj = Trajectory.load(out / "trajectory.json")
    return session


@pytest.fixture(scope="module")
def teach(tmp_path_factory) -> Session:
    """`genem run --oracle teach --robot mobile --live`: people, both sides speaking, the light, head and base."""
    out = tmp_path_factory.mktemp("live") / "teach"
    return asyncio.run(_watch(["run", "--oracle", "teach", "--robot", "mobile"], out))


def _ns(t: float) -> int:
    return int(round(t * 1e9))


def _stamp_ns(text: str) -> int:
    """A decoded google.protobuf.Timestamp (its JSON form, RFC 3339) in nanoseconds."""
    ts = Timestamp()
    ts.FromJsonString(text)
    return ts.ToNanoseconds()


def _duration_ns(text: str) -> int:
    d = Duration()
    d.FromJsonString(text)
    return d.ToNanoseconds()


def _yaw(q: dict) -> float:
    return math.atan2(2 * (q["w"] * q["z"] + q["x"] * q["y"]), 1 - 2 * (q["y"] ** 2 + q["z"] ** 2))


def _angle_diff(a: float, b: float) -> float:
    return abs((a - b + math.pi) % (2 * math.pi) - math.pi)


def test_server_info_channels_and_schemas(teach):
    assert teach.returncode == 0, teach.stderr
    assert teach.server_info["op"] == "serverInfo" and teach.server_info["name"] == "genem"
    assert "time" in teach.server_info["capabilities"]
    assert teach.listening and set(teach.listening) == {"127.0.0.1"}, teach.listening
    assert {t: ch["schemaName"] for t, ch in teach.channels.items() if t in TOPICS} == TOPICS
    # the client connected while the run was being simulated: every channel was already there to subscribe to
    assert teach.first_advertised == set(TOPICS)
    for topic in ("/tf", "/scene", "/captions", "/speech"):
        assert teach.channels[topic]["encoding"] == "protobuf"
    state = teach.channels["/state"]
    assert state["encoding"] == "json" and state["schemaEncoding"] == "jsonschema"
    schema = json.loads(state["schema"])
    assert schema["type"] == "object" and schema["additionalProperties"] == {"type": "number"}
    assert all(set(msg) == {"t", *teach.traj.channel_names} for _, _, msg in teach.messages["/state"])
    assert set(teach.messages) == set(TOPICS), set(teach.messages)


def test_state_is_every_trajectory_row_in_time_order(teach):
    traj = teach.traj
    rows = teach.messages["/state"]
    assert len(rows) == len(traj.t)
    for i, (_, ns, msg) in enumerate(rows):
        assert ns == _ns(traj.t[i]) and msg["t"] == pytest.approx(traj.t[i])
        assert {c: msg[c] for c in traj.channel_names} == pytest.approx({c: traj.channels[c][i]
                                                                          for c in traj.channel_names}, abs=1e-9)
    people = teach.messages["/people"]
    assert len(people) == len(traj.t)
    for i, (_, _, msg) in enumerate(people):
        for pid, rec in traj.people.items():
            assert msg["people"][pid] == pytest.approx({k: rec[k][i] for k in rec}, abs=1e-9)
    assert teach.times == sorted(teach.times) and teach.times[-1] == _ns(traj.duration)


def test_played_at_the_pace_it_was_simulated(teach):
    rows = teach.messages["/state"]
    wall = rows[-1][0] - rows[0][0]
    assert wall >= 0.95 * teach.traj.duration / SPEED, wall  # not all at once
    assert wall <= teach.traj.duration / SPEED + 2.0, wall
    for topic, msgs in teach.messages.items():
        stamps = [ns for _, ns, _ in msgs]
        assert stamps == sorted(stamps), topic
    # halfway through the run, about half the wall time has passed
    mid = len(rows) // 2
    assert abs((rows[mid][0] - rows[0][0]) - teach.traj.t[mid] / SPEED) < 0.5


def test_transforms_put_the_robot_and_people_where_the_trajectory_has_them(teach):
    traj = teach.traj
    tfs = teach.messages["/tf"]
    assert len(tfs) == len(traj.t)
    x, y, yaw = (traj.channel(c) for c in ("base_x", "base_y", "base_yaw"))
    pan = traj.channel("head_pan")
    (pid, person), = traj.people.items()
    for i, (_, ns, msg) in enumerate(tfs):
        frames = {tf["child_frame_id"]: tf for tf in msg["transforms"]}
        assert {tf["parent_frame_id"] for tf in msg["transforms"]} == {"world"}
        assert all(_stamp_ns(tf["timestamp"]) == ns for tf in msg["transforms"])
        robot = frames["robot"]
        assert robot["translation"]["x"] == pytest.approx(x[i], abs=1e-3)
        assert robot["translation"]["y"] == pytest.approx(y[i], abs=1e-3)
        assert _angle_diff(_yaw(robot["rotation"]), yaw[i]) < 2e-3
        # the head's pan joint turns the neck about the robot's vertical axis
        assert _angle_diff(_yaw(frames["neck"]["rotation"]) - _yaw(robot["rotation"]), pan[i]) < 2e-3
        body = frames["person0"]
        assert body["translation"]["x"] == pytest.approx(person["x"][i], abs=1e-3)
        assert body["translation"]["y"] == pytest.approx(person["y"][i], abs=1e-3)


def test_scene_has_every_body_in_its_frame_and_the_light_in_its_colour(teach):
    traj = teach.traj
    frames = {tf["child_frame_id"] for tf in teach.messages["/tf"][0][2]["transforms"]}
    static = next(msg for _, _, msg in teach.messages["/scene"] if any(e["id"].startswith("body/")
                                                                        for e in msg["entities"]))
    entities = {e["id"]: e for e in static["entities"]}
    assert {"body/robot", "body/neck", "body/head", "body/person0"} <= set(entities)
    for e in entities.values():
        assert e["frame_id"] in frames and e["frame_locked"]
        assert e["cubes"] or e["spheres"] or e["cylinders"]
    base = entities["body/robot"]["cylinders"]
    assert any(c["size"]["x"] == pytest.approx(0.6) and c["size"]["z"] == pytest.approx(0.24) for c in base)
    lights = [(ns, msg["entities"][0]) for _, ns, msg in teach.messages["/scene"]
              if msg["entities"] and msg["entities"][0]["id"].startswith("light/")]
    assert len(lights) == len(traj.t)
    rgb = [traj.channel(c) for c in ("light_r", "light_g", "light_b")]
    lit = off = 0
    for i, (ns, e) in enumerate(lights):
        assert ns == _ns(traj.t[i]) and e["frame_id"] == "head"
        colour = e["cubes"][0]["color"]
        want = [float(c[i]) for c in rgb]
        if max(want) >= 0.999:  # full brightness: exactly the light's colour
            lit += 1
            assert [colour[k] for k in "rgb"] == pytest.approx(want, abs=1e-3)
        elif max(want) == 0:  # off: the strip's grey
            off += 1
            assert colour["r"] == colour["g"] == colour["b"] == pytest.approx(0.25, abs=1e-3)
    assert lit and off  # the teach oracle shows green after being off


def _rot(q: dict):
    import numpy as np

    x, y, z, w = q["x"], q["y"], q["z"], q["w"]
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def test_a_viewer_composing_frames_and_primitives_puts_the_eyes_where_the_head_looks(teach):
    """What Foxglove draws: the head frame's transform applied to the eye spheres' poses. By mobile.xml the head's
    origin is 1.17 m above the base, pan turns about z and tilt about y, and the eyes are 0.12 m in front, 0.06 m to
    each side and 0.02 m down."""
    import numpy as np

    traj = teach.traj
    static = next(msg for _, _, msg in teach.messages["/scene"] if any(e["id"] == "body/head" for e in msg["entities"]))
    head = next(e for e in static["entities"] if e["id"] == "body/head")
    eyes = [sp for sp in head["spheres"] if sp["size"]["x"] == pytest.approx(0.056)]
    assert len(eyes) == 2
    for i in range(0, len(traj.t), 25):
        tf = {t["child_frame_id"]: t for t in teach.messages["/tf"][i][2]["transforms"]}["head"]
        yaw, pan, tilt = (traj.channels[c][i] for c in ("base_yaw", "head_pan", "head_tilt"))
        rz = lambda a: np.array([[math.cos(a), -math.sin(a), 0], [math.sin(a), math.cos(a), 0], [0, 0, 1]])  # noqa
        ry = np.array([[math.cos(tilt), 0, math.sin(tilt)], [0, 1, 0], [-math.sin(tilt), 0, math.cos(tilt)]])
        want_r = rz(yaw + pan) @ ry
        origin = np.array([traj.channels["base_x"][i], traj.channels["base_y"][i], 1.17])
        for eye in eyes:
            local = np.array([eye["pose"]["position"][k] for k in "xyz"])
            got = _rot(tf["rotation"]) @ local + np.array([tf["translation"][k] for k in "xyz"])
            assert got == pytest.approx(want_r @ local + origin, abs=2e-3)
        assert sorted(round(e["pose"]["position"]["y"], 3) for e in eyes) == [-0.06, 0.06]


def test_speech_log_and_captions_follow_the_events(teach):
    traj = teach.traj
    spoken = [(_ns(e["t"]), "robot" if e["kind"] != "person_say" else e["person"],
               e["text"] if e["kind"] != "sound" else f"♪ {e['sound']}")
              for e in sorted(traj.events, key=lambda e: e["t"]) if e["kind"] in ("say", "person_say", "sound")]
    assert any(who == "robot" for _, who, _ in spoken) and any(who != "robot" for _, who, _ in spoken)
    logs = [(ns, msg["name"], msg["message"]) for _, ns, msg in teach.messages["/speech"]]
    assert logs == spoken
    assert all(msg["level"] == "INFO" for _, _, msg in teach.messages["/speech"])
    shown = [(ns, msg["entities"][0]) for _, ns, msg in teach.messages["/captions"] if msg["entities"]]
    gone = [(ns, msg["deletions"][0]["id"]) for _, ns, msg in teach.messages["/captions"] if msg["deletions"]]
    assert [(ns, e["texts"][0]["text"].split(": ", 1)[-1]) for ns, e in shown] == [(ns, t) for ns, _, t in spoken]
    for ns, e in shown:
        assert e["texts"][0]["billboard"]
        assert e["frame_id"] == ("robot" if e["id"].startswith("caption/robot/") else "person0")
        assert any(g_id == e["id"] and g_ns > ns for g_ns, g_id in gone)  # each caption is taken down later
    say = next(e for e in traj.events if e["kind"] == "say")
    ends = [g_ns for g_ns, g_id in gone if g_id.startswith("caption/robot/")]
    assert _ns(say["t"] + say["duration"]) in ends
    events = [msg for _, _, msg in teach.messages["/events"]]
    assert events == sorted(traj.events, key=lambda e: e["t"])


def test_generate_live_serves_the_generated_behaviour(tmp_path):
    """The same for `genem generate --live`, with the other robot (its bodies come from its own MJCF)."""
    session = asyncio.run(_watch(["generate", "A person walks up: bark happily, wag your tail and look at them",
                                  "--robot", "quadruped", "--backend", "null"], tmp_path / "gen"))
    assert session.returncode == 0, session.stderr
    traj = session.traj
    assert traj.robot == "quadruped" and len(session.messages["/state"]) == len(traj.t)
    frames = {tf["child_frame_id"] for tf in session.messages["/tf"][0][2]["transforms"]}
    static = next(msg for _, _, msg in session.messages["/scene"] if any(e["id"].startswith("body/")
                                                                          for e in msg["entities"]))
    assert {e["frame_id"] for e in static["entities"]} <= frames and len(static["entities"]) >= 5
    barks = [e for e in traj.events if e["kind"] == "sound"]
    assert barks and f"♪ {barks[0]['sound']}" in [m["message"] for _, _, m in session.messages["/speech"]]


# --- bad input: one line, exit 2, nothing written -------------------------------------------------------------


def _run_live(tmp_path: Path, *extra: str):
    out = tmp_path / "out"
    result = runner.invoke(app, ["run", "--oracle", "nod", "--robot", "mobile", "--out", str(out), *extra])
    return result, out


@pytest.mark.parametrize("extra, words", [
    (["--live", "--live-speed", "0"], "--live-speed"),
    (["--live", "--live-speed", "nan"], "--live-speed"),
    (["--live", "--live-port", "70000"], "--live-port"),
    (["--live", "--live-wait", "-1"], "--live-wait"),
    (["--live-port", "9000"], "need --live"),
    (["--live-exit"], "need --live"),
])
def test_bad_live_options_are_refused_before_any_work(tmp_path, extra, words):
    result, out = _run_live(tmp_path, *extra)
    assert result.exit_code == 2, result.output
    assert words in result.output and not out.exists()


def test_a_port_in_use_is_one_clear_line(tmp_path):
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        port = s.getsockname()[1]
        result, out = _run_live(tmp_path, "--live", "--live-port", str(port))
    assert result.exit_code == 2, result.output
    assert f"port {port} on 127.0.0.1 is in use" in result.output and "--live-port" in result.output
    assert len(result.output.strip().splitlines()) == 1 and not out.exists()


def test_without_the_sdk_it_names_the_extra(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "foxglove", None)  # `import foxglove` now raises ImportError
    result, out = _run_live(tmp_path, "--live")
    assert result.exit_code == 2, result.output
    assert "pip install 'genem[live]'" in result.output and not out.exists()


def test_no_viewer_within_the_wait_says_so_and_keeps_the_run(tmp_path):
    result, out = _run_live(tmp_path, "--live", "--live-port", "0", "--live-wait", "0.2")
    assert result.exit_code == 0, result.output
    assert "no viewer subscribed" in result.output and "--live-wait" in result.output
    assert (out / "trajectory.json").is_file()


# --- Ctrl-C ---------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("extra, when, code, says", [
    ([], "waiting up to", 130, "interrupted"),  # no viewer yet: the run did not play
    (["--live-wait", "0", "--live-speed", "20"], "showing the final frame", 0, "live view: stopped"),  # the end
])
def test_ctrl_c(tmp_path, extra, when, code, says):
    """Ctrl-C while it waits for a viewer is an interruption (130); once the final frame is up, the normal end."""
    import signal

    env = {**os.environ, "PYTHONPATH": f"{ROOT}{os.pathsep}{os.environ.get('PYTHONPATH', '')}"}
    proc = subprocess.Popen(
        [sys.executable, "-m", "genem.cli", "run", "--oracle", "nod", "--robot", "mobile", "--out",
         str(tmp_path / "out"), "--live", "--live-port", "0", *extra], cwd=str(tmp_path), env=env,
        stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))  # a background shell may ignore SIGINT
    try:
        seen = []
        for line in proc.stderr:  # the line that says it has reached that point, then Ctrl-C
            seen.append(line)
            if when in line:
                proc.send_signal(signal.SIGINT)
                break
        rest = proc.communicate(timeout=30)[1]
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == code, "".join(seen) + rest
    assert says in rest and (tmp_path / "out" / "trajectory.json").is_file()
