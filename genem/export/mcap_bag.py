"""A behaviour's recorded trajectory as a ROS 2 bag: one MCAP file (cdr messages, ros2msg schemas) and the rosbag2
``metadata.yaml`` beside it, so ``ros2 bag play FOLDER`` and Foxglove open it.

Topics (stamped with simulated time, starting at 0):

- ``/clock`` rosgraph_msgs/msg/Clock, every tick
- ``/joint_states`` sensor_msgs/msg/JointState, every tick: the robot's joint channels (head_pan, head_tilt;
  body_*, leg_*), in the trajectory's order
- ``/tf`` tf2_msgs/msg/TFMessage, every tick: map -> base_link from base_x, base_y, base_yaw
- ``/people`` visualization_msgs/msg/MarkerArray, every tick (when the scenario has people): a cylinder per person
  in map, at its x, y and facing its yaw; ``ns`` "people", ``text`` the person's id
- ``/light`` visualization_msgs/msg/MarkerArray, every tick (when the robot has a light): the light strip, a cube on
  base_link coloured light_r/g/b
- ``/speech``, ``/sound``, ``/people/speech`` std_msgs/msg/String, at each say, sound and person_say event

Needs the ``ros`` extra (``pip install genem[ros]``: mcap, mcap-ros2-support).
"""

from __future__ import annotations

import math
import os
from pathlib import Path

from genem.sim.trajectory import Trajectory

MCAP_NAME = "bag_0.mcap"
METADATA_NAME = "metadata.yaml"
BAG_FILES = (MCAP_NAME, METADATA_NAME)
ROSBAG2_VERSION = 5

SEP = "=" * 80

_DEFS = {
    "builtin_interfaces/Time": "int32 sec\nuint32 nanosec\n",
    "builtin_interfaces/Duration": "int32 sec\nuint32 nanosec\n",
    "std_msgs/Header": "builtin_interfaces/Time stamp\nstring frame_id\n",
    "std_msgs/ColorRGBA": "float32 r\nfloat32 g\nfloat32 b\nfloat32 a\n",
    "geometry_msgs/Vector3": "float64 x\nfloat64 y\nfloat64 z\n",
    "geometry_msgs/Point": "float64 x\nfloat64 y\nfloat64 z\n",
    "geometry_msgs/Quaternion": "float64 x\nfloat64 y\nfloat64 z\nfloat64 w\n",
    "geometry_msgs/Pose": "geometry_msgs/Point position\ngeometry_msgs/Quaternion orientation\n",
    "geometry_msgs/Transform": "geometry_msgs/Vector3 translation\ngeometry_msgs/Quaternion rotation\n",
    "geometry_msgs/TransformStamped": "std_msgs/Header header\nstring child_frame_id\n"
                                      "geometry_msgs/Transform transform\n",
    "sensor_msgs/CompressedImage": "std_msgs/Header header\nstring format\nuint8[] data\n",
    "visualization_msgs/UVCoordinate": "float32 u\nfloat32 v\n",
    "visualization_msgs/MeshFile": "string filename\nuint8[] data\n",
    "visualization_msgs/Marker": (
        "int32 ARROW=0\nint32 CUBE=1\nint32 SPHERE=2\nint32 CYLINDER=3\nint32 LINE_STRIP=4\nint32 LINE_LIST=5\n"
        "int32 CUBE_LIST=6\nint32 SPHERE_LIST=7\nint32 POINTS=8\nint32 TEXT_VIEW_FACING=9\nint32 MESH_RESOURCE=10\n"
        "int32 TRIANGLE_LIST=11\nint32 ADD=0\nint32 MODIFY=0\nint32 DELETE=2\nint32 DELETEALL=3\n"
        "std_msgs/Header header\nstring ns\nint32 id\nint32 type\nint32 action\ngeometry_msgs/Pose pose\n"
        "geometry_msgs/Vector3 scale\nstd_msgs/ColorRGBA color\nbuiltin_interfaces/Duration lifetime\n"
        "bool frame_locked\ngeometry_msgs/Point[] points\nstd_msgs/ColorRGBA[] colors\nstring texture_resource\n"
        "sensor_msgs/CompressedImage texture\nvisualization_msgs/UVCoordinate[] uv_coordinates\nstring text\n"
        "string mesh_resource\nvisualization_msgs/MeshFile mesh_file\nbool mesh_use_embedded_materials\n"),
}
# each message type: its own definition's name and the dependencies its schema text carries
_TOP = {
    "rosgraph_msgs/msg/Clock": ("builtin_interfaces/Time clock\n", ["builtin_interfaces/Time"]),
    "std_msgs/msg/String": ("string data\n", []),
    "sensor_msgs/msg/JointState": ("std_msgs/Header header\nstring[] name\nfloat64[] position\nfloat64[] velocity\n"
                                   "float64[] effort\n", ["std_msgs/Header", "builtin_interfaces/Time"]),
    "tf2_msgs/msg/TFMessage": ("geometry_msgs/TransformStamped[] transforms\n",
                               ["geometry_msgs/TransformStamped", "std_msgs/Header", "builtin_interfaces/Time",
                                "geometry_msgs/Transform", "geometry_msgs/Vector3", "geometry_msgs/Quaternion"]),
    "visualization_msgs/msg/MarkerArray": (
        "visualization_msgs/Marker[] markers\n",
        ["visualization_msgs/Marker", "std_msgs/Header", "builtin_interfaces/Time", "geometry_msgs/Pose",
         "geometry_msgs/Point", "geometry_msgs/Quaternion", "geometry_msgs/Vector3", "std_msgs/ColorRGBA",
         "builtin_interfaces/Duration", "sensor_msgs/CompressedImage", "visualization_msgs/UVCoordinate",
         "visualization_msgs/MeshFile"]),
}


def schema_text(msgtype: str) -> str:
    """The ros2msg schema of ``msgtype`` with its dependencies, as rosbag2 stores it."""
    own, deps = _TOP[msgtype]
    return own + "".join(f"{SEP}\nMSG: {d}\n{_DEFS[d]}" for d in deps)


BASE = ("base_x", "base_y", "base_yaw")
LIGHT = ("light_r", "light_g", "light_b")
MAP_FRAME, BASE_FRAME = "map", "base_link"
PERSON_SCALE = (0.4, 0.4, 1.7)  # a person's cylinder: diameter and height (m)
LIGHT_SCALE = (0.3, 0.05, 0.03)  # the light strip's box on base_link
LIGHT_HEIGHT = 0.5


class ExportError(ValueError):
    """A behaviour that cannot be exported as asked (one line saying why)."""


def joint_names(traj: Trajectory) -> list[str]:
    """The channels that are joints: all but the base pose and the light colour."""
    return [c for c in traj.channel_names if c not in BASE and c not in LIGHT]


def _stamp(ns: int) -> dict:
    return {"sec": ns // 1_000_000_000, "nanosec": ns % 1_000_000_000}


def _ns(t: float) -> int:
    return int(round(float(t) * 1e9))


def _yaw_quat(yaw: float) -> dict:
    return {"x": 0.0, "y": 0.0, "z": math.sin(yaw / 2), "w": math.cos(yaw / 2)}


def _marker(stamp: dict, frame: str, ns: str, mid: int, mtype: int, pose: dict, scale, color, text: str = "") -> dict:
    return {"header": {"stamp": stamp, "frame_id": frame}, "ns": ns, "id": mid, "type": mtype, "action": 0,
            "pose": pose, "scale": dict(zip("xyz", scale)), "color": dict(zip("rgba", color)),
            "lifetime": {"sec": 0, "nanosec": 0}, "frame_locked": False, "points": [], "colors": [],
            "texture_resource": "", "texture": {"header": {"stamp": {"sec": 0, "nanosec": 0}, "frame_id": ""},
                                                "format": "", "data": b""},
            "uv_coordinates": [], "text": text, "mesh_resource": "", "mesh_file": {"filename": "", "data": b""},
            "mesh_use_embedded_materials": False}


EVENT_TOPICS = {"say": ("/speech", "text"), "sound": ("/sound", "sound"), "person_say": ("/people/speech", "text")}


def messages(traj: Trajectory) -> list[tuple[str, str, int, dict]]:
    """(topic, type, log time in ns, message) for the whole trajectory, in time order (ticks before the events
    of the same time)."""
    out: list[tuple[int, int, str, str, dict]] = []
    joints = joint_names(traj)
    has_base = all(c in traj.channels for c in BASE)
    has_light = all(c in traj.channels for c in LIGHT)
    for i, t in enumerate(traj.t):
        ns = _ns(t)
        stamp = _stamp(ns)
        out.append((ns, 0, "/clock", "rosgraph_msgs/msg/Clock", {"clock": stamp}))
        out.append((ns, 0, "/joint_states", "sensor_msgs/msg/JointState", {
            "header": {"stamp": stamp, "frame_id": ""}, "name": joints,
            "position": [float(traj.channels[j][i]) for j in joints], "velocity": [], "effort": []}))
        if has_base:
            x, y, yaw = (float(traj.channels[c][i]) for c in BASE)
            out.append((ns, 0, "/tf", "tf2_msgs/msg/TFMessage", {"transforms": [{
                "header": {"stamp": stamp, "frame_id": MAP_FRAME}, "child_frame_id": BASE_FRAME,
                "transform": {"translation": {"x": x, "y": y, "z": 0.0}, "rotation": _yaw_quat(yaw)}}]}))
        if traj.people:
            markers = []
            for k, (pid, rec) in enumerate(traj.people.items()):
                pose = {"position": {"x": float(rec["x"][i]), "y": float(rec["y"][i]), "z": PERSON_SCALE[2] / 2},
                        "orientation": _yaw_quat(float(rec["yaw"][i]))}
                markers.append(_marker(stamp, MAP_FRAME, "people", k, 3, pose, PERSON_SCALE,
                                       (0.2, 0.4, 0.9, 0.8), text=pid))
            out.append((ns, 0, "/people", "visualization_msgs/msg/MarkerArray", {"markers": markers}))
        if has_light:
            r, g, b = (float(traj.channels[c][i]) for c in LIGHT)
            pose = {"position": {"x": 0.0, "y": 0.0, "z": LIGHT_HEIGHT}, "orientation": _yaw_quat(0.0)}
            out.append((ns, 0, "/light", "visualization_msgs/msg/MarkerArray", {
                "markers": [_marker(stamp, BASE_FRAME, "light", 0, 1, pose, LIGHT_SCALE, (r, g, b, 1.0),
                                    text="light strip")]}))
    for event in traj.events:
        if event.get("kind") in EVENT_TOPICS:
            topic, key = EVENT_TOPICS[event["kind"]]
            out.append((_ns(event["t"]), 1, topic, "std_msgs/msg/String", {"data": str(event.get(key, ""))}))
    out.sort(key=lambda m: (m[0], m[1]))  # stable: ticks keep their topic order
    return [(topic, msgtype, ns, msg) for ns, _, topic, msgtype, msg in out]


def _metadata_yaml(topics: dict[str, str], counts: dict[str, int], start: int, duration: int, total: int) -> str:
    lines = ["rosbag2_bagfile_information:", f"  version: {ROSBAG2_VERSION}", "  storage_identifier: mcap",
             "  duration:", f"    nanoseconds: {duration}", "  starting_time:",
             f"    nanoseconds_since_epoch: {start}", f"  message_count: {total}", "  topics_with_message_count:"]
    for topic, msgtype in topics.items():
        lines += ["    - topic_metadata:", f"        name: {topic}", f"        type: {msgtype}",
                  "        serialization_format: cdr", '        offered_qos_profiles: ""',
                  f"      message_count: {counts[topic]}"]
    lines += ['  compression_format: ""', '  compression_mode: ""', "  relative_file_paths:", f"    - {MCAP_NAME}",
              "  files:", f"    - path: {MCAP_NAME}", "      starting_time:",
              f"        nanoseconds_since_epoch: {start}", "      duration:", f"        nanoseconds: {duration}",
              f"      message_count: {total}"]
    return "\n".join(lines) + "\n"


def _writer():
    try:
        from mcap_ros2.writer import Writer
    except ImportError as err:
        raise ExportError("MCAP export needs the ros extra: pip install 'genem[ros]' (mcap, mcap-ros2-support)") \
            from err
    return Writer


def write_mcap(traj: Trajectory, path: Path) -> dict[str, int]:
    """Write ``traj`` as one MCAP file at ``path``; returns topic -> message count."""
    Writer = _writer()
    msgs = messages(traj)
    counts: dict[str, int] = {}
    with open(path, "wb") as handle:
        writer = Writer(handle)
        schemas = {}
        for topic, msgtype, ns, msg in msgs:
            if msgtype not in schemas:
                schemas[msgtype] = writer.register_msgdef(msgtype, schema_text(msgtype))
            writer.write_message(topic, schemas[msgtype], msg, log_time=ns, publish_time=ns,
                                 sequence=counts.get(topic, 0))
            counts[topic] = counts.get(topic, 0) + 1
        writer.finish()
    return counts


def write_bag(traj: Trajectory, folder: Path) -> dict[str, Path]:
    """Write the rosbag2 folder ``folder`` (made if missing): bag_0.mcap and metadata.yaml. Returns name -> path."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    msgs = messages(traj)
    counts = write_mcap(traj, folder / MCAP_NAME)
    topics: dict[str, str] = {}
    for topic, msgtype, _, _ in msgs:
        topics.setdefault(topic, msgtype)
    times = [ns for _, _, ns, _ in msgs]
    start = min(times) if times else 0
    duration = (max(times) - start) if times else 0
    (folder / METADATA_NAME).write_text(_metadata_yaml(topics, counts, start, duration, len(msgs)), encoding="utf-8")
    return {name: folder / name for name in BAG_FILES}


def load_behaviour_trajectory(folder: Path) -> Trajectory:
    """The trajectory of the behaviour (or run) folder ``folder``; ExportError when it is not one."""
    from genem.execution.artifacts import is_genem_folder

    folder = Path(folder)
    if not folder.is_dir():
        raise ExportError(f"{folder} is not a folder: give a behaviour folder written by genem generate or run")
    if not is_genem_folder(folder) or not (folder / "trajectory.json").is_file():
        what = "has no trajectory.json (the behaviour did not run)" if is_genem_folder(folder) else \
            "is not a behaviour folder (no behaviour.json or .genem.json)"
        raise ExportError(f"{folder} {what}: give a folder written by genem generate or run")
    try:
        traj = Trajectory.load(folder / "trajectory.json")
        check_trajectory(traj)
    except (OSError, ValueError, KeyError, TypeError, AttributeError) as e:
        raise ExportError(f"{folder / 'trajectory.json'} cannot be exported: {e}") from e
    return traj


def check_trajectory(traj: Trajectory) -> None:
    """ValueError naming the first thing in ``traj`` that a bag cannot carry (a file edited by hand)."""
    n = len(traj.t)
    if any(not isinstance(t, (int, float)) or not math.isfinite(t) or t < 0 for t in traj.t) or \
            any(b < a for a, b in zip(traj.t, traj.t[1:])):
        raise ValueError("its times must be finite, non-negative and increasing")
    series = {f"channel {k}": v for k, v in traj.channels.items()}
    for pid, rec in traj.people.items():
        series.update({f"person {pid} {key}": rec.get(key) for key in ("x", "y", "yaw")})
    for name, values in series.items():
        if not isinstance(values, list) or len(values) != n or \
                any(isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) for v in values):
            raise ValueError(f"{name} must be {n} finite numbers, one per time")
    for event in traj.events:
        if not isinstance(event, dict) or not isinstance(event.get("t"), (int, float)) or \
                not math.isfinite(event["t"]) or event["t"] < 0:
            raise ValueError(f"event {str(event)[:60]} has no valid time t")


def export_bag(folder: Path, out: Path | None = None, force: bool = False) -> list[Path]:
    """``genem export FOLDER --format mcap``: the behaviour as a ROS 2 bag. ``out`` None: FOLDER/bag/, recorded in
    FOLDER's manifest; a path ending in .mcap: that one MCAP file alone; another path: a bag folder of its own
    (with its own manifest). Nothing genem did not write is replaced without ``force``. Returns the files."""
    from genem.execution.artifacts import FolderRefused, add_files, user_folder

    folder = Path(folder)
    traj = load_behaviour_trajectory(folder)
    _writer()
    try:
        if out is None:
            if (folder / "bag").is_symlink() or ((folder / "bag").exists() and not (folder / "bag").is_dir()):
                raise ExportError(f"{folder / 'bag'} is not a folder genem wrote: move it away, or give --out")
            with add_files(folder, replace=force) as tmp:
                write_bag(traj, tmp / "bag")
            return [folder / "bag" / n for n in BAG_FILES]
        out = Path(out)
        if out.suffix.lower() == ".mcap":
            if out.is_dir():
                raise ExportError(f"{out} is a folder, not an .mcap file")
            if out.exists() and not force:
                raise ExportError(f"{out} already exists: pass --force to replace it, or choose another --out")
            out.parent.mkdir(parents=True, exist_ok=True)
            part = out.with_name(f".{out.name}.tmp")
            try:
                write_mcap(traj, part)
                os.replace(part, out)
            finally:
                part.unlink(missing_ok=True)
            return [out]
        with user_folder(out, replace=force) as tmp:
            write_bag(traj, tmp)
        return [out / n for n in BAG_FILES]
    except FolderRefused as e:
        raise ExportError(str(e)) from e
