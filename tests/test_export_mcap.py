"""ROS 2 bag (MCAP) export: `genem export DIR --format mcap` and `--render mcap`, read back with rosbags (an
independent reader) and compared channel by channel with trajectory.json."""

import json
import math
from pathlib import Path

import pytest
from typer.testing import CliRunner

from genem.cli import app
from genem.execution.artifacts import file_hash, manifest

pytest.importorskip("mcap_ros2")
from rosbags.highlevel import AnyReader  # noqa: E402
from rosbags.typesys import Stores, get_typestore  # noqa: E402

runner = CliRunner()

CASES = {  # robot -> instruction: speech, a sound, the light and a moving person between them
    "mobile": "Beep and say hello to the person, lights green",
    "quadruped": "A person walks up: bark happily, wag your tail and look at them",
}


@pytest.fixture(scope="module", params=sorted(CASES))
def folder(request, tmp_path_factory):
    """A behaviour folder made by the null backend for each robot."""
    from genem.api import GenEM

    robot = request.param
    behaviour = GenEM(robot, backend="null", library=None).generate(CASES[robot])
    assert behaviour.ran, behaviour.error
    out = tmp_path_factory.mktemp(f"behaviour_{robot}") / "b"
    behaviour.save(out)
    return out


def read_bag(path: Path) -> tuple[dict, dict[str, list[tuple[int, object]]]]:
    """metadata (duration, start, topics -> (type, count)) and topic -> [(log time ns, message)] via rosbags."""
    with AnyReader([path], default_typestore=get_typestore(Stores.ROS2_HUMBLE)) as reader:
        meta = {"duration": reader.duration, "start": reader.start_time,
                "topics": {c.topic: (c.msgtype, c.msgcount) for c in reader.connections}}
        msgs: dict[str, list] = {}
        for conn, ts, raw in reader.messages():
            msgs.setdefault(conn.topic, []).append((ts, reader.deserialize(raw, conn.msgtype)))
    return meta, msgs


def ns(t: float) -> int:
    return int(round(t * 1e9))


def stamp_ns(stamp) -> int:
    return stamp.sec * 1_000_000_000 + stamp.nanosec


def yaw_of(q) -> float:
    return math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))


def check_bag(bag: Path, traj: dict) -> None:
    """Every topic of the bag against trajectory.json."""
    meta, msgs = read_bag(bag)
    times = [ns(t) for t in traj["t"]]
    ch = traj["channels"]
    joints = [c for c in ch if not c.startswith(("base_", "light_"))]
    assert joints, "a robot with joints"
    # clock: one per tick, at the tick's time
    assert [(ts, stamp_ns(m.clock)) for ts, m in msgs["/clock"]] == [(t, t) for t in times]
    # joint states: names and positions at each time
    assert len(msgs["/joint_states"]) == len(times)
    for i, (ts, m) in enumerate(msgs["/joint_states"]):
        assert ts == times[i] == stamp_ns(m.header.stamp)
        assert list(m.name) == joints
        assert list(m.position) == pytest.approx([ch[j][i] for j in joints], abs=1e-12)
    # base pose: map -> base_link
    assert len(msgs["/tf"]) == len(times)
    for i, (ts, m) in enumerate(msgs["/tf"]):
        (tf,) = m.transforms
        assert ts == times[i] and tf.header.frame_id == "map" and tf.child_frame_id == "base_link"
        assert (tf.transform.translation.x, tf.transform.translation.y) == pytest.approx(
            (ch["base_x"][i], ch["base_y"][i]), abs=1e-12)
        assert math.remainder(yaw_of(tf.transform.rotation) - ch["base_yaw"][i], math.tau) == pytest.approx(0, abs=1e-9)
    # people: a marker per person, at its position and facing its yaw
    if traj["people"]:
        assert len(msgs["/people"]) == len(times)
        for i, (ts, m) in enumerate(msgs["/people"]):
            assert ts == times[i]
            assert [mk.text for mk in m.markers] == list(traj["people"])
            for mk, rec in zip(m.markers, traj["people"].values()):
                assert mk.header.frame_id == "map"
                assert (mk.pose.position.x, mk.pose.position.y) == pytest.approx((rec["x"][i], rec["y"][i]), abs=1e-12)
                assert math.remainder(yaw_of(mk.pose.orientation) - rec["yaw"][i], math.tau) == pytest.approx(0, abs=1e-9)
    else:
        assert "/people" not in msgs
    # the light strip's colour (float32 in the message)
    assert len(msgs["/light"]) == len(times)
    for i, (ts, m) in enumerate(msgs["/light"]):
        (mk,) = m.markers
        assert ts == times[i] and mk.header.frame_id == "base_link"
        assert (mk.color.r, mk.color.g, mk.color.b) == pytest.approx(
            (ch["light_r"][i], ch["light_g"][i], ch["light_b"][i]), abs=1e-6)
    # speech and sounds: a string at each event's time
    for topic, kind, key in (("/speech", "say", "text"), ("/sound", "sound", "sound"),
                             ("/people/speech", "person_say", "text")):
        events = [(ns(e["t"]), e[key]) for e in traj["events"] if e["kind"] == kind]
        assert [(ts, m.data) for ts, m in msgs.get(topic, [])] == events, topic
    # the metadata agrees with the messages
    assert meta["start"] == 0 and meta["duration"] == max(ts for v in msgs.values() for ts, _ in v) + 1
    assert {t: c for t, (_, c) in meta["topics"].items()} == {t: len(v) for t, v in msgs.items()}
    assert meta["topics"]["/joint_states"][0] == "sensor_msgs/msg/JointState"


def test_export_writes_a_bag_that_matches_the_trajectory(folder):
    r = runner.invoke(app, ["export", str(folder), "--format", "mcap"])
    assert r.exit_code == 0, r.output
    bag = folder / "bag"
    assert sorted(p.name for p in bag.iterdir()) == ["bag_0.mcap", "metadata.yaml"]
    traj = json.loads((folder / "trajectory.json").read_text())
    check_bag(bag, traj)
    if traj["robot"] == "quadruped":
        assert any(e["kind"] == "sound" for e in traj["events"]) and traj["people"]
    else:
        assert {"say", "sound"} <= {e["kind"] for e in traj["events"]} and max(traj["channels"]["light_g"]) > 0
    # recorded in the folder's manifest beside the behaviour's own files, which are untouched
    files = manifest(folder)
    assert {"behaviour.json", "trajectory.json", "bag/bag_0.mcap", "bag/metadata.yaml"} <= set(files)
    assert files["bag/bag_0.mcap"] == file_hash(bag / "bag_0.mcap")
    # metadata.yaml is what rosbag2 reads
    meta = (bag / "metadata.yaml").read_text()
    assert "storage_identifier: mcap" in meta and "version: 5" in meta and "relative_file_paths" in meta
    # again: genem's own bag is replaced without --force
    assert runner.invoke(app, ["export", str(folder)]).exit_code == 0


def test_mcap_file_uses_ros2_encodings(folder, tmp_path):
    from mcap.reader import make_reader

    target = tmp_path / "one.mcap"
    assert runner.invoke(app, ["export", str(folder), "--out", str(target)]).exit_code == 0
    with open(target, "rb") as handle:
        reader = make_reader(handle)
        header = reader.get_header()
        summary = reader.get_summary()
    assert header.profile == "ros2"
    assert {s.encoding for s in summary.schemas.values()} == {"ros2msg"}
    assert {c.message_encoding for c in summary.channels.values()} == {"cdr"}
    # an existing file is refused without --force
    r = runner.invoke(app, ["export", str(folder), "--out", str(target)])
    assert r.exit_code == 2 and "already exists" in r.output


def test_render_mcap_on_run_is_in_the_manifest(tmp_path):
    out = tmp_path / "run"
    r = runner.invoke(app, ["run", "--oracle", "attention", "--robot", "mobile", "--render", "mcap", "--out", str(out)])
    assert r.exit_code == 0, r.output
    files = manifest(out)
    assert files["bag/bag_0.mcap"] == file_hash(out / "bag" / "bag_0.mcap")
    assert files["bag/metadata.yaml"] == file_hash(out / "bag" / "metadata.yaml")
    check_bag(out / "bag", json.loads((out / "trajectory.json").read_text()))
    # a later write without mcap removes genem's bag (it would be stale) and keeps the user's files
    (out / "notes.txt").write_text("mine")
    assert runner.invoke(app, ["run", "--oracle", "nod", "--out", str(out), "--force"]).exit_code == 0
    assert not (out / "bag").exists() and (out / "notes.txt").read_text() == "mine"


def test_a_bag_genem_did_not_write_is_never_replaced(folder, tmp_path):
    import shutil

    mine = tmp_path / "behaviour"
    shutil.copytree(folder, mine)
    if (mine / "bag").exists():
        shutil.rmtree(mine / "bag")
    data = json.loads((mine / ".genem.json").read_text())
    data["files"] = {k: v for k, v in data["files"].items() if not k.startswith("bag/")}
    (mine / ".genem.json").write_text(json.dumps(data))
    (mine / "bag").mkdir()
    (mine / "bag" / "bag_0.mcap").write_bytes(b"the user's own recording")
    r = runner.invoke(app, ["export", str(mine)])
    assert r.exit_code == 2 and "not written by genem" in r.output
    assert (mine / "bag" / "bag_0.mcap").read_bytes() == b"the user's own recording"
    r = runner.invoke(app, ["run", str(mine), "--render", "mcap", "--out", str(mine), "--force"])
    assert r.exit_code == 2 and "not written by genem" in r.output
    assert (mine / "bag" / "bag_0.mcap").read_bytes() == b"the user's own recording"
    # with --force export replaces it, and the bag is genem's from then on
    assert runner.invoke(app, ["export", str(mine), "--force"]).exit_code == 0
    check_bag(mine / "bag", json.loads((mine / "trajectory.json").read_text()))
    assert "bag/bag_0.mcap" in manifest(mine)


def test_a_folder_that_is_not_a_behaviour(tmp_path):
    for target in (tmp_path / "missing", tmp_path):
        r = runner.invoke(app, ["export", str(target), "--format", "mcap"])
        assert r.exit_code == 2 and "error:" in r.output and len(r.output.strip().splitlines()) == 1, r.output
    (tmp_path / "f.txt").write_text("x")
    r = runner.invoke(app, ["export", str(tmp_path / "f.txt")])
    assert r.exit_code == 2 and "not a folder" in r.output
    r = runner.invoke(app, ["export", str(tmp_path), "--format", "zip"])
    assert r.exit_code == 2 and "unknown export format" in r.output
    assert list(tmp_path.iterdir()) == [tmp_path / "f.txt"]


@pytest.mark.parametrize("edit", [
    lambda d: d["channels"]["head_pan" if "head_pan" in d["channels"] else "body_yaw"].pop(),
    lambda d: d["t"].__setitem__(1, -1.0),
    lambda d: d["events"].append({"kind": "say", "text": "no time"}),
    lambda d: d.pop("channels"),
])
def test_a_trajectory_edited_into_nonsense_is_refused_in_one_line(folder, tmp_path, edit):
    import shutil

    bad = tmp_path / "bad"
    shutil.copytree(folder, bad)
    data = json.loads((bad / "trajectory.json").read_text())
    edit(data)
    (bad / "trajectory.json").write_text(json.dumps(data))
    before = sorted(p.relative_to(bad).as_posix() for p in bad.rglob("*"))
    r = runner.invoke(app, ["export", str(bad)])
    assert r.exit_code == 2 and "cannot be exported" in r.output and len(r.output.strip().splitlines()) == 1, r.output
    assert sorted(p.relative_to(bad).as_posix() for p in bad.rglob("*")) == before
