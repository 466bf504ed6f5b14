"""The Reachy Mini target: the player's limits (no robot needed), and playback against the real Reachy Mini daemon
(``reachy-mini-daemon --mockup-sim``) when the ``reachy`` extra is installed.

The daemon announces itself over mDNS and may send telemetry, so it only ever runs inside a network namespace of
its own with loopback alone up (``unshare -n``), telemetry off, and the client runs in the same namespace: this
file runs itself there (``python tests/test_reachy_target.py --ns OUT.json``) and the tests read what it wrote.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from genem.robots.description import Joint, RobotDescription
from genem.robots.reachy_mini import target as T
from genem.sim.trajectory import Trajectory
from tests.conftest import behaviour

ROOT = Path(__file__).resolve().parent.parent
RATE = 30


def fixture_description() -> RobotDescription:
    """Reachy Mini's joints with the SDK's limits (docs 'Safety Limits': head pitch/roll +-40 deg, head yaw at
    most 65 deg from the body, body yaw +-160 deg; antennas +-3.05 rad, the SDK's folded sleep angle; head height
    down to the SDK's sleep pose, -0.044 m). Stands in for genem.robots.reachy_mini.config until that is merged."""
    tilt, yaw = math.radians(40), math.radians(65)
    joints = [Joint(name="head_z", unit="m", min=-0.044, max=0.03, max_velocity=0.1),
              Joint(name="head_roll", unit="rad", min=-tilt, max=tilt, max_velocity=3.0),
              Joint(name="head_pitch", unit="rad", min=-tilt, max=tilt, max_velocity=3.0),
              Joint(name="head_yaw", unit="rad", min=-yaw, max=yaw, max_velocity=3.0),
              Joint(name="body_yaw", unit="rad", min=-math.radians(160), max=math.radians(160), max_velocity=2.0),
              Joint(name="antenna_left", unit="rad", min=-3.05, max=3.05, max_velocity=6.0),
              Joint(name="antenna_right", unit="rad", min=-3.05, max=3.05, max_velocity=6.0)]
    return RobotDescription(name="reachy_mini", title="Reachy Mini (test fixture)", summary="", joints=joints,
                            max_linear_speed=0.0, max_angular_speed=2.0, radius=0.1, skills=[], person_fields={})


def make_trajectory(seconds: float, *, bad: bool = False) -> Trajectory:
    """A smooth expressive motion within the limits (nod, shake, body turn, antenna wiggle, a little height), with
    one utterance; ``bad``: also a head pitch beyond its range and an antenna jump far faster than it may move."""
    traj = Trajectory(rate_hz=RATE, channel_names=list(T.JOINTS), robot="reachy_mini", scenario="test")
    for i in range(int(seconds * RATE) + 1):
        t = i / RATE
        ramp = min(1.0, t / 0.5)  # start at rest, as a simulated run does
        v = {"head_z": 0.01 * ramp * math.sin(1.5 * t), "head_roll": 0.15 * ramp * math.sin(2.0 * t),
             "head_pitch": 0.3 * ramp * math.sin(3.0 * t), "head_yaw": 0.5 * ramp * math.sin(1.2 * t),
             "body_yaw": 0.6 * ramp * math.sin(0.8 * t), "antenna_left": 0.8 * ramp * math.sin(4.0 * t),
             "antenna_right": -0.8 * ramp * math.sin(4.0 * t)}
        if bad and 1.0 <= t < 1.5:
            v["head_pitch"] = 1.2  # beyond 40 deg
        if bad and t >= 2.0:
            v["antenna_left"] = 2.5  # a jump of ~2.5 rad in one 1/30 s tick: 75 rad/s against 6
        traj.append(t, [v[n] for n in T.JOINTS], {})
    traj.events.append({"t": 0.5, "kind": "say", "text": "Hello there", "duration": 1.0})
    traj.events.append({"t": 1.0, "kind": "sound", "sound": "chime", "duration": 0.5})
    return traj


# --- without a robot -----------------------------------------------------------------------------------------


@pytest.mark.parametrize("text,host,port", [("reachy-mini", "localhost", 8000),
                                             ("reachy-mini:10.0.0.7", "10.0.0.7", 8000),
                                             ("reachy-mini:robot.local:8123", "robot.local", 8123),
                                             ("reachy-mini:[::1]:9000", "::1", 9000)])
def test_parse_target(text, host, port):
    assert T.parse_target(text) == T.TargetSpec(host, port)


@pytest.mark.parametrize("text", ["pepper", "reachy-mini:", "reachy-mini:h:0", "reachy-mini:h:x",
                                  "reachy-mini:h:70000", "reachy-mini:a b", "reachy-mini:[::1"])
def test_parse_target_refuses(text):
    with pytest.raises(ValueError, match="--target must be reachy-mini"):
        T.parse_target(text)


def test_plan_passes_a_good_trajectory_unchanged():
    desc, traj = fixture_description(), make_trajectory(3.0)
    p = T.plan(traj, desc)
    assert p.enforcements == []
    assert np.array_equal(p.values, np.stack([traj.channel(n) for n in T.JOINTS], axis=1))
    assert p.captions == [(0.5, 'says: "Hello there"'), (1.0, "plays sound: chime")]


def test_plan_clamps_and_rate_limits_a_bad_trajectory():
    desc, traj = fixture_description(), make_trajectory(3.0, bad=True)
    p = T.plan(traj, desc)
    kinds = {(e.kind, e.joint) for e in p.enforcements}
    assert ("joint_limit", "head_pitch") in kinds and ("velocity_limit", "antenna_left") in kinds
    dt = np.diff(p.t)
    for k, name in enumerate(T.JOINTS):
        j = desc.joint(name)
        assert p.values[:, k].min() >= j.min and p.values[:, k].max() <= j.max, name
        speed = np.abs(np.diff(p.values[:, k])) / dt
        assert speed.max() <= j.max_velocity * T.VELOCITY_SLACK + 1e-3, name
    # the antenna gets there in the end, at its top speed: 2.5 rad at 6 rad/s is about 0.4 s
    k = T.JOINTS.index("antenna_left")
    assert p.values[traj.index_at(2.5), k] == pytest.approx(2.5)
    assert p.values[traj.index_at(2.1), k] < 2.0


def test_plan_refuses_a_trajectory_of_another_robot():
    traj = Trajectory(rate_hz=RATE, channel_names=["base_x", "head_tilt"])
    traj.append(0.0, [0.0, 0.0], {})
    with pytest.raises(T.TargetError, match="no channel"):
        T.plan(traj, fixture_description())
    mobile = fixture_description().model_copy(update={"name": "mobile", "joints": fixture_description().joints[:3]})
    with pytest.raises(T.TargetError, match="reachy_mini behaviours only"):
        T.plan(make_trajectory(1.0), mobile)


def test_dry_run_problems():
    class R:  # the fields of genem.execution.runner.RunResult the check reads
        error = None
        interventions: list = []
    assert T.dry_run_problems(R()) == []
    R.interventions = [{"kind": "person_approached"}]  # the scenario's person walked up: not the program's doing
    assert T.dry_run_problems(R()) == []
    R.interventions = [{"kind": "joint_limit"}, {"kind": "joint_limit"}, {"kind": "velocity_limit"}]
    assert T.dry_run_problems(R()) == ["the safety layer stepped in during the dry run (joint_limit x2, "
                                       "velocity_limit x1)"]


def test_move_duration_keeps_the_minimum_jerk_peak_within_the_limit():
    desc = fixture_description()
    rest = T.rest_pose(desc)
    far = dict(rest, body_yaw=2.0)  # 2 rad at 2 rad/s: 1 s at the mean speed, 1.875 s at the peak
    assert T.move_duration(desc, rest, far) == pytest.approx(1.875)
    assert T.move_duration(desc, rest, rest) == T.MIN_MOVE_S


# --- the command line, before anything runs --------------------------------------------------------------------


def _genem(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "genem.cli", *args], capture_output=True, text=True, timeout=120,
                          cwd=ROOT)


@pytest.fixture
def nod(tmp_path):
    path = tmp_path / "nod.py"
    path.write_text("def nod():\n    tilt_head(angle=0.3)\n")
    return path


@pytest.mark.parametrize("value,message", [
    ("pepper", "--target must be reachy-mini, reachy-mini:HOST or reachy-mini:HOST:PORT, not 'pepper'"),
    ("reachy-mini:host:99999", "PORT is a number from 1 to 65535"),
    ("reachy-mini", "--target reachy-mini plays reachy_mini behaviours, not 'mobile': give --robot reachy_mini")])
def test_cli_refuses_a_bad_target_and_writes_nothing(nod, tmp_path, value, message):
    out = tmp_path / "out"
    r = _genem("run", str(nod), "--robot", "mobile", "--out", str(out), "--target", value)
    assert r.returncode == 2, r.stderr
    assert message in " ".join(r.stderr.split()) and r.stderr.count("\n") == 1, r.stderr
    assert not out.exists()


def test_cli_says_how_to_install_the_sdk(monkeypatch, capsys):
    import importlib.util

    import typer

    from genem import cli

    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec", lambda name, *a: None if name == "reachy_mini" else real(name, *a))
    with pytest.raises(typer.Exit) as e:
        cli._check_target("reachy-mini:127.0.0.1", "reachy_mini", 5.0)
    assert e.value.exit_code == 2
    assert "pip install 'genem[reachy]'" in " ".join(capsys.readouterr().err.split())


def test_cli_sends_nothing_when_the_dry_run_did_not_pass(monkeypatch, capsys):
    """A run the safety layer stepped in on is refused before any connection is tried."""
    import typer

    from genem import cli

    def no_connection(*a, **k):
        raise AssertionError("the robot was contacted")

    monkeypatch.setattr(T, "play_on_target", no_connection)
    monkeypatch.setattr(T, "connect", no_connection)

    class Result:  # the fields of a RunResult that _play reads
        error = None
        robot = "reachy_mini"
        interventions = [{"kind": "joint_limit", "t": 0.4}]
        trajectory = make_trajectory(1.0)

    with pytest.raises(typer.Exit) as e:
        cli._play(Result(), T.TargetSpec(), 1.0, False)
    assert e.value.exit_code == 1
    err = " ".join(capsys.readouterr().err.split())
    assert "not sent to the robot: the safety layer stepped in during the dry run (joint_limit x1)" in err


# --- against the real daemon -----------------------------------------------------------------------------------


def _sdk_missing() -> str | None:
    try:
        import reachy_mini  # noqa: F401
    except ImportError:
        return "the reachy-mini SDK is not installed (pip install 'genem[reachy]' or scripts/install.sh --reachy)"
    if not _daemon_exe():
        return "reachy-mini-daemon is not on PATH nor beside this Python"
    return None


def _daemon_exe() -> str | None:
    beside = Path(sys.executable).with_name("reachy-mini-daemon")
    return str(beside) if beside.exists() else shutil.which("reachy-mini-daemon")


def _can_unshare() -> str | None:
    if not shutil.which("unshare") or not shutil.which("ip"):
        return "unshare or ip (iproute2) is missing: the daemon runs only in a network namespace of its own"
    r = subprocess.run(["unshare", "-n", "true"], capture_output=True, text=True)
    if r.returncode != 0:
        return f"cannot make a network namespace (unshare -n: {r.stderr.strip()[:120]}); the daemon runs only in one"
    return None


def test_no_robot_answers_is_one_clear_line():
    """Nothing listens on the port: a RobotUnreachable naming the address, within the short timeout."""
    if reason := _sdk_missing():
        pytest.skip(reason)
    with socket.socket() as s:  # a free port on loopback with nothing behind it
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    start = time.monotonic()
    with pytest.raises(T.RobotUnreachable) as e:
        T.connect(T.TargetSpec("127.0.0.1", port), timeout=1.0)
    assert time.monotonic() - start < 10
    assert f"no Reachy Mini answered at 127.0.0.1:{port}" in str(e.value) and "\n" not in str(e.value)


@pytest.fixture(scope="module")
def daemon_run(tmp_path_factory):
    """Everything that needs the daemon, run once in a namespace of its own: start time, a good play with the
    state read back, a bad trajectory, and SIGINT in mid-play."""
    if reason := _sdk_missing() or _can_unshare():
        pytest.skip(reason)
    out = tmp_path_factory.mktemp("reachy") / "ns.json"
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]))
    r = subprocess.run(["unshare", "-n", sys.executable, __file__, "--ns", str(out)], capture_output=True,
                       text=True, timeout=400, env=env, cwd=ROOT)
    assert out.exists(), f"namespace run wrote nothing (rc {r.returncode}):\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}"
    data = json.loads(out.read_text())
    assert "error" not in data, f"{data['error']}\n{r.stderr[-3000:]}"
    print(json.dumps({k: v for k, v in data.items() if k != "log"}, indent=1))
    return data


def test_daemon_starts(daemon_run):
    assert daemon_run["daemon_start_s"] < 120
    assert daemon_run["status"]["mockup_sim_enabled"] is True


def test_playback_follows_the_trajectory(daemon_run):
    good = daemon_run["good"]
    assert good["report"]["sent"] == good["report"]["planned"] == 3 * RATE + 1
    assert good["report"]["enforcements"] == []
    # every state read in playback equals a command sent in the 100 ms before it (the mockup applies targets at
    # its next 50 Hz tick; the IK-FK round trip of the head pose costs up to ~4e-3 at these poses)
    assert good["max_error_windowed"] < 6e-3, good
    assert good["polls"] > 50
    # against the trajectory at one constant lag: within what a 50 Hz tick's staleness allows at these speeds
    assert good["best_lag_ms"] <= 100 and good["max_error_at_best_lag"] < 0.1, good
    # at the simulator's timing: 3 s of samples take 3 s
    assert abs(good["report"]["wall_s"] - good["report"]["sim_duration_s"]) < 0.25
    assert good["report"]["rested"] is True
    assert max(abs(v) for v in good["final"].values()) < 5e-3, good["final"]  # at rest, within the IK-FK round trip
    assert 'says: "Hello there"' in good["captions"][0] and "plays sound: chime" in good["captions"][1]


def test_bad_trajectory_is_limited_on_the_way_out(daemon_run):
    bad = daemon_run["bad"]
    limit = math.radians(40)
    assert bad["max_head_pitch"] <= limit + 2e-3, bad
    assert bad["max_head_pitch"] > 0.4  # it went up towards the limit (the daemon's IK may stop it short)
    # the antenna's 1.7 rad jump is slowed to its 6 rad/s limit: 80% of it takes >= 0.22 s (unlimited it would
    # be over within a tick or two, 20-40 ms, however the polls jitter)
    assert bad["antenna_left_move"] > 1.0 and bad["antenna_left_ramp_s"] >= 0.15, bad
    assert any("velocity_limit antenna_left" in e for e in bad["report"]["enforcements"])


def test_sigint_sends_the_robot_to_rest(daemon_run):
    s = daemon_run["sigint"]
    assert s["moving_before"] > 0.05, s  # it was mid-play, away from rest
    assert s["returncode"] == 130, s
    assert "interrupted" in s["stdout"], s
    assert max(abs(v) for v in s["final"].values()) < 5e-3, s["final"]  # at rest, within the IK-FK round trip


def test_losing_the_robot_mid_play_is_one_line(daemon_run):
    lost = daemon_run["lost"]
    assert lost["returncode"] == 2 and "lost the robot at 127.0.0.1:8000 while playing" in lost["stdout"], lost
    assert "Traceback" not in lost["stderr"], lost
    assert lost["exit_after_s"] < 15, lost


@pytest.mark.skipif("reachy_mini" not in __import__("genem.robots", fromlist=["ROBOTS"]).ROBOTS,
                    reason="needs the reachy_mini robot (genem/robots/reachy_mini config and robot.py, issue 13 "
                           "part 3), which is merged separately: this test runs by itself once it is in genem.robots.ROBOTS")
def test_cli_run_on_the_daemon(tmp_path):
    """`genem run --robot reachy_mini --target reachy-mini:127.0.0.1:PORT` end to end, in the namespace."""
    if reason := _sdk_missing() or _can_unshare():
        pytest.skip(reason)
    program = tmp_path / "greet.py"
    program.write_text(behaviour("say('Hello')\ntilt_head(angle=0.3)\ntilt_head(angle=0.0)\npan_head(angle=0.5)\n"
                                 "turn_body(angle=-0.6)\nwiggle_antennas(times=2)\nlook_forward()\n",
                                 name="greet"))
    out = tmp_path / "ns.json"
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]))
    r = subprocess.run(["unshare", "-n", sys.executable, __file__, "--ns-cli", str(out), str(program),
                        str(tmp_path / "run")], capture_output=True, text=True, timeout=400, env=env, cwd=ROOT)
    assert out.exists(), f"namespace run wrote nothing (rc {r.returncode}):\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}"
    data = json.loads(out.read_text())
    print(json.dumps({k: v for k, v in data.items() if k not in ("stdout", "stderr")}, indent=1))
    assert data["returncode"] == 0, data
    assert 'says: "Hello"' in data["stdout"] and "robot at rest" in data["stdout"], data
    assert (tmp_path / "run" / "trajectory.json").is_file()
    # the robot did the behaviour: its read-back state matches the trajectory at one time offset
    assert data["fit"]["polls"] > 50 and data["fit"]["band_error_60ms"] < 6e-3, data["fit"]
    assert max(abs(v) for v in data["final"].values()) < 5e-3, data["final"]
    assert data["sigint"]["returncode"] == 130 and "sent to its rest pose" in data["sigint"]["stderr"], data["sigint"]
    assert data["sigint"]["moving_before"] > 0.05 and max(abs(v) for v in data["sigint"]["final"].values()) < 5e-3
    assert data["no_daemon"]["returncode"] == 2, data["no_daemon"]
    assert "no Reachy Mini answered at 127.0.0.1:8001" in " ".join(data["no_daemon"]["stderr"].split())


# --- the namespace side ------------------------------------------------------------------------------------------


def _get(port: int, path: str) -> dict:
    import urllib.request

    with urllib.request.urlopen(f"http://127.0.0.1:{port}{path}", timeout=2) as f:
        return json.loads(f.read())


def _start_daemon(port: int, log: Path) -> tuple[subprocess.Popen, float, dict]:
    subprocess.run(["ip", "link", "set", "lo", "up"], check=True)
    env = dict(os.environ, DO_NOT_TRACK="1", REACHY_MINI_TELEMETRY="0", HF_HUB_DISABLE_TELEMETRY="1")
    start = time.monotonic()
    proc = subprocess.Popen([_daemon_exe(), "--mockup-sim", "--headless", "--no-media", "--no-preload-datasets",
                             "--fastapi-host", "127.0.0.1", "--fastapi-port", str(port)],
                            stdout=log.open("w"), stderr=subprocess.STDOUT, env=env)
    while True:
        try:
            status = _get(port, "/api/daemon/status")
            if status.get("state") == "running":
                return proc, time.monotonic() - start, status
        except OSError:
            pass
        if proc.poll() is not None or time.monotonic() - start > 150:
            raise RuntimeError(f"daemon did not start (rc {proc.poll()}): {log.read_text()[-2000:]}")
        time.sleep(0.2)


class _Poller(threading.Thread):
    """Reads the robot's state back over HTTP while a behaviour plays."""

    def __init__(self, port: int):
        super().__init__(daemon=True)
        self.port, self.samples, self.stop = port, [], threading.Event()

    def run(self) -> None:
        while not self.stop.is_set():
            state = _get(self.port, "/api/state/full")
            self.samples.append((time.monotonic(), T.frame_from_state(state)))
            time.sleep(0.01)


def _vec(frame: dict) -> np.ndarray:
    return np.array([frame[n] for n in T.JOINTS])


def _good(port: int, desc: RobotDescription) -> dict:
    traj = make_trajectory(3.0)
    sent: list[tuple[float, np.ndarray]] = []
    captions: list[str] = []
    plan = T.plan(traj, desc)
    poller = _Poller(port)
    t_start = [0.0]

    def on_sample(i: int, elapsed: float) -> None:
        if i == 0:
            t_start[0] = time.monotonic() - elapsed
        sent.append((time.monotonic(), plan.values[i]))

    mini = T.connect(T.TargetSpec("127.0.0.1", port), timeout=5)
    with mini:
        poller.start()
        report = T.play(mini, traj, desc, caption=lambda t, c: captions.append(f"{t:.2f} {c}"), on_sample=on_sample)
        poller.stop.set()
        poller.join()
    final = T.frame_from_state(_get(port, "/api/state/full"))
    times = np.array([w for w, _ in sent])
    values = np.stack([vals for _, vals in sent])
    # (1) each channel read back equals its value in one of the commands sent in the 100 ms before the read (the
    # mockup applies antennas at its next 50 Hz tick and the head a tick later, after IK; 20 ms of slack for the
    # read's own timing)
    windowed, n = 0.0, 0
    during = [(w, _vec(f)) for w, f in poller.samples if times[0] + 0.1 <= w <= times[-1]]
    for w, v in during:
        recent = values[(times >= w - 0.1) & (times <= w + 0.02)]
        if len(recent):
            windowed = max(windowed, float(np.abs(recent - v).min(axis=0).max()))
            n += 1
    # (2) the read-back state against the trajectory itself, shifted by the one constant lag that fits best
    fits = {}
    for lag_ms in range(0, 160, 10):
        err = 0.0
        for w, v in during:
            tau = w - t_start[0] - lag_ms / 1000
            want = np.array([np.interp(tau, plan.t, plan.values[:, k]) for k in range(len(T.JOINTS))])
            err = max(err, float(np.abs(want - v).max()))
        fits[lag_ms] = err
    best = min(fits, key=fits.get)
    per_channel = {}
    for k, name in enumerate(T.JOINTS):
        per_channel[name] = max(abs(float(np.interp(w - t_start[0] - best / 1000, plan.t, plan.values[:, k])) - v[k])
                                for w, v in during)
    return {"report": report.to_dict(), "max_error_windowed": windowed, "polls": n, "best_lag_ms": best,
            "max_error_at_best_lag": fits[best], "max_error_at_zero_lag": fits[0],
            "max_error_per_channel_at_best_lag": per_channel, "final": final, "captions": captions}


def _bad(port: int, desc: RobotDescription) -> dict:
    traj = make_trajectory(3.0, bad=True)
    poller = _Poller(port)
    with T.connect(T.TargetSpec("127.0.0.1", port), timeout=5) as mini:
        poller.start()
        report = T.play(mini, traj, desc, caption=lambda t, c: None)
        poller.stop.set()
        poller.join()
    k = T.JOINTS.index("antenna_left")
    w = np.array([s[0] for s in poller.samples])
    a = np.array([_vec(s[1])[k] for s in poller.samples])
    # how long the antenna's big move took, from 10% to 90% of its largest excursion: the poll times jitter by a
    # tick or two under load, so a time over the whole move says more than a speed over a short span
    moved = np.abs(a - a[0])
    big = float(moved.max())
    t10 = float(w[np.argmax(moved > 0.1 * big)])
    t90 = float(w[np.argmax(moved > 0.9 * big)])
    return {"report": report.to_dict(), "max_head_pitch": max(s[1]["head_pitch"] for s in poller.samples),
            "antenna_left_move": big, "antenna_left_ramp_s": t90 - t10}


_SIGINT_CHILD = """
import sys, json
from genem.sim.trajectory import Trajectory
from genem.robots.description import RobotDescription
from genem.robots.reachy_mini import target as T
traj = Trajectory.from_dict(json.loads(sys.argv[1])); desc = RobotDescription.model_validate_json(sys.argv[2])
try:
    T.play_on_target(traj, desc, T.TargetSpec("127.0.0.1", int(sys.argv[3])), caption=lambda t, c: None,
                     on_sample=lambda i, e: print("sample", i, flush=True) if i == 15 else None)
except KeyboardInterrupt:
    print("interrupted: sent to rest", flush=True)
    sys.exit(130)
except T.TargetError as e:
    print(e, flush=True)
    sys.exit(2)
"""


def _sigint(port: int, desc: RobotDescription) -> dict:
    traj = make_trajectory(10.0)
    child = subprocess.Popen([sys.executable, "-c", _SIGINT_CHILD, json.dumps(traj.to_dict()),
                              desc.model_dump_json(), str(port)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True)
    assert child.stdout is not None
    line = child.stdout.readline()  # the 16th sample is out: half a second into the behaviour
    deadline = time.monotonic() + 20.0  # until it is clearly away from rest (slower to start on a loaded machine)
    while True:
        before = T.frame_from_state(_get(port, "/api/state/full"))
        if np.abs(_vec(before)).max() > 0.1 or time.monotonic() > deadline:
            break
        time.sleep(0.05)
    child.send_signal(signal.SIGINT)
    stdout, stderr = child.communicate(timeout=30)
    final = T.frame_from_state(_get(port, "/api/state/full"))
    return {"returncode": child.returncode, "stdout": line + stdout, "stderr": stderr[-2000:],
            "moving_before": float(np.abs(_vec(before)).max()), "final": final}


def _lost(port: int, desc: RobotDescription, daemon: subprocess.Popen) -> dict:
    """The daemon dies in mid-play: the player stops with one line instead of hanging or a traceback."""
    child = subprocess.Popen([sys.executable, "-c", _SIGINT_CHILD, json.dumps(make_trajectory(10.0).to_dict()),
                              desc.model_dump_json(), str(port)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True)
    assert child.stdout is not None
    child.stdout.readline()
    daemon.kill()
    start = time.monotonic()
    stdout, stderr = child.communicate(timeout=60)
    return {"returncode": child.returncode, "stdout": stdout[-2000:], "stderr": stderr[-2000:],
            "exit_after_s": time.monotonic() - start}


def _ns_main(out: Path) -> None:
    """Inside ``unshare -n``: start the daemon, run every check against it, write the results."""
    port, log = 8000, out.with_suffix(".daemon.log")
    data: dict = {}
    proc = None
    try:
        proc, data["daemon_start_s"], data["status"] = _start_daemon(port, log)
        desc = fixture_description()
        data["good"] = _good(port, desc)
        data["bad"] = _bad(port, desc)
        data["sigint"] = _sigint(port, desc)
        data["lost"] = _lost(port, desc, proc)  # last: it kills the daemon
    except Exception as e:  # noqa: BLE001 - reported to the test, which fails with it
        import traceback

        data["error"] = traceback.format_exc()
    finally:
        if proc is not None and proc.poll() is None:
            proc.send_signal(signal.SIGINT)
            try:
                proc.wait(timeout=15)
            except subprocess.TimeoutExpired:
                proc.kill()
        out.write_text(json.dumps(data, default=str))


def _fit(polls: list[tuple[float, dict]], traj: Trajectory) -> dict:
    """The time offset at which the read-back states best match the trajectory, and the error there."""
    t = np.asarray(traj.t)
    want = np.stack([traj.channel(n) for n in T.JOINTS], axis=1)
    w0 = polls[0][0]
    best = {"max_error": float("inf"), "offset_s": None, "polls": 0}
    for offset in np.arange(0.0, polls[-1][0] - w0, 0.01):
        inside = [(w - w0 - offset, _vec(f)) for w, f in polls if 0 <= w - w0 - offset <= t[-1]]
        if len(inside) < 0.8 * t[-1] / 0.02:  # most of the behaviour's polls (about one per 15 ms) must be in
            continue
        err = max(float(np.abs(np.array([np.interp(tau, t, want[:, k]) for k in range(len(T.JOINTS))]) - v).max())
                  for tau, v in inside)
        if err < best["max_error"]:
            best = {"max_error": err, "offset_s": round(float(offset), 3), "polls": len(inside), "inside": inside}
    inside = best.pop("inside", [])
    best["per_channel"] = {name: max((abs(float(np.interp(tau, t, want[:, k])) - v[k]) for tau, v in inside),
                                     default=None) for k, name in enumerate(T.JOINTS)}
    best["max_speed"] = {name: float(np.abs(np.diff(want[:, k])).max() * traj.rate_hz)
                         for k, name in enumerate(T.JOINTS)}
    # how far each read lies outside the values the trajectory took within 60 ms of its fitted time: the error
    # left once the timing of a 50 Hz mockup tick and of the HTTP read (tens of ms) is allowed for
    band = 0.0
    for tau, v in inside:
        near = (t >= tau - 0.06) & (t <= tau + 0.06)
        edge = np.array([[np.interp(x, t, want[:, k]) for k in range(len(T.JOINTS))] for x in (tau - 0.06, tau + 0.06)])
        window = np.vstack([want[near], edge])
        band = max(band, float(np.maximum(window.min(axis=0) - v, v - window.max(axis=0)).max()))
    best["band_error_60ms"] = band
    return best


def _ns_cli(out: Path, program: str, run_dir: str) -> None:
    """Inside ``unshare -n``: the CLI end to end with the state read back, and the CLI with no daemon."""
    port = 8000
    proc, _, _ = _start_daemon(port, out.with_suffix(".daemon.log"))
    data: dict = {}
    try:
        cmd = [sys.executable, "-m", "genem.cli", "run", program, "--robot", "reachy_mini", "--out", run_dir,
               "--target", f"reachy-mini:127.0.0.1:{port}"]
        poller = _Poller(port)
        poller.start()
        start = time.monotonic()
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
        data["cli_wall_s"] = time.monotonic() - start
        poller.stop.set()
        poller.join()
        data.update(returncode=r.returncode, stdout=r.stdout, stderr=r.stderr)
        data["final"] = T.frame_from_state(_get(port, "/api/state/full"))
        traj_file = Path(run_dir) / "trajectory.json"
        if traj_file.is_file():
            traj = Trajectory.load(traj_file)
            data["sim_duration_s"] = traj.duration
            data["fit"] = _fit(poller.samples, traj)
        # Ctrl-C in mid-play: a long nodding behaviour, SIGINT two seconds into it
        long_program = Path(program).with_name("long_nod.py")
        long_program.write_text(behaviour("for i in range(20):\n    tilt_head(angle=0.4)\n    tilt_head(angle=-0.2)\n",
                                          name="long_nod"))
        child = subprocess.Popen([*cmd[:4], str(long_program), *cmd[5:], "--force"], stdout=subprocess.PIPE,
                                 stderr=subprocess.PIPE, text=True)
        assert child.stdout is not None
        for line in child.stdout:
            if "connecting to Reachy Mini" in line:
                break
        deadline = time.monotonic() + 30.0  # until it is nodding, away from rest (slower to start on a loaded machine)
        while True:
            before = T.frame_from_state(_get(port, "/api/state/full"))
            if np.abs(_vec(before)).max() > 0.1 or time.monotonic() > deadline:
                break
            time.sleep(0.05)
        child.send_signal(signal.SIGINT)
        stdout, stderr = child.communicate(timeout=60)
        data["sigint"] = {"returncode": child.returncode, "stdout": stdout[-2000:], "stderr": stderr[-2000:],
                          "moving_before": float(np.abs(_vec(before)).max()),
                          "final": T.frame_from_state(_get(port, "/api/state/full"))}
        r = subprocess.run(cmd[:-1] + [f"reachy-mini:127.0.0.1:{port + 1}", "--force", "--connect-timeout", "1"],
                           capture_output=True, text=True, timeout=120)
        data["no_daemon"] = {"returncode": r.returncode, "stdout": r.stdout, "stderr": r.stderr}
    except Exception:  # noqa: BLE001 - reported to the test, which fails with it
        import traceback

        data["error"] = traceback.format_exc()
    finally:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            proc.kill()
        out.write_text(json.dumps(data, default=str))


if __name__ == "__main__":
    if sys.argv[1] == "--ns":
        _ns_main(Path(sys.argv[2]))
    elif sys.argv[1] == "--ns-cli":
        _ns_cli(Path(sys.argv[2]), sys.argv[3], sys.argv[4])
