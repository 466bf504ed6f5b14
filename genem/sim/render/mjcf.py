"""The MuJoCo scene of a trajectory, and the per-frame poses that drive it kinematically.

The models are data files in ``genem/sim/models``: ``scene.xml`` (floor, lights, placeholders),
``<robot>.xml`` (one robot fragment per robot in :data:`genem.robots.ROBOTS`) and ``person.xml``. Nothing is
simulated: each frame sets joint positions and mocap poses, runs ``mj_forward`` and colours the light geoms.
The mobile robot and the quadruped are posed by code below (the quadruped's legs by IK); any other robot's
fragment names its joints as the trajectory's channels, and each channel is copied into its joint.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from string import Template

import mujoco
import numpy as np

from genem.robots import ROBOTS as _ROBOT_CLASSES, load_robot
from genem.sim.render.scene import Frames, person_colour
from genem.sim.world import Wall

MODELS_DIR = Path(__file__).resolve().parents[1] / "models"
ROBOTS = tuple(name for name in _ROBOT_CLASSES if (MODELS_DIR / f"{name}.xml").is_file())  # robots with a model
LEGS = ("fl", "fr", "hl", "hr")
WALL_HEIGHT = 0.8
WALL_THICKNESS = 0.08
LIGHT_OFF_GREY = 0.25  # what an unlit light strip looks like; a lit one blends from this to its colour
LIFT_FORWARD = 0.6  # a raised front foot also moves forward by this fraction of its lift, as Spot's does
STEP_HZ = 1.8  # people's leg swing while walking
WAVE_HZ = 2.5


@lru_cache(maxsize=None)
def _read(name: str) -> str:
    return (MODELS_DIR / f"{name}.xml").read_text(encoding="utf-8")


def _wall_xml(w: Wall) -> str:
    length = math.hypot(w.x1 - w.x0, w.y1 - w.y0)
    yaw = math.atan2(w.y1 - w.y0, w.x1 - w.x0)
    return (f'    <geom type="box" material="wall" pos="{(w.x0 + w.x1) / 2:g} {(w.y0 + w.y1) / 2:g} '
            f'{WALL_HEIGHT / 2:g}" size="{length / 2 + WALL_THICKNESS / 2:g} {WALL_THICKNESS / 2:g} '
            f'{WALL_HEIGHT / 2:g}" euler="0 0 {yaw:g}"/>')


def scene_xml(robot: str, n_people: int, walls: tuple[Wall, ...] = ()) -> str:
    if robot not in ROBOTS:
        raise ValueError(f"no model for robot {robot!r}; models exist for: {', '.join(ROBOTS)}")
    person = Template(_read("person"))
    people = [person.substitute(id=f"person{i}", shirt="{:g} {:g} {:g} 1".format(*person_colour(i)))
              for i in range(n_people)]
    return Template(_read("scene")).substitute(name=robot, robot=_read(robot), people="\n".join(people),
                                               walls="\n".join(_wall_xml(w) for w in walls))


# --- rotations (vectorised over frames) --------------------------------------------------------------


def _quat_z(yaw: np.ndarray) -> np.ndarray:
    zero = np.zeros_like(yaw)
    return np.stack([np.cos(yaw / 2), zero, zero, np.sin(yaw / 2)], axis=-1)


def _rotation(yaw: np.ndarray, pitch: np.ndarray, roll: np.ndarray) -> np.ndarray:
    """Rz(yaw) @ Ry(pitch) @ Rx(roll), shape (n, 3, 3)."""
    cy, sy, cp, sp, cr, sr = np.cos(yaw), np.sin(yaw), np.cos(pitch), np.sin(pitch), np.cos(roll), np.sin(roll)
    return np.stack([
        np.stack([cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr], -1),
        np.stack([sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr], -1),
        np.stack([-sp, cp * sr, cp * cr], -1)], axis=-2)


def _quat_from_matrix(r: np.ndarray) -> np.ndarray:
    out = np.empty((len(r), 4))
    for i, m in enumerate(r):
        mujoco.mju_mat2Quat(out[i], m.reshape(9))
    return out


def _quat_z_to(v: np.ndarray) -> np.ndarray:
    """Quaternions turning +z onto the unit vectors ``v`` (n, 3), up to sign: capsules are symmetric, and
    flipping downward vectors up keeps the half-angle formula away from its singularity at -z."""
    v = np.where(v[:, 2:3] < 0, -v, v)
    q = np.stack([1 + v[:, 2], -v[:, 1], v[:, 0], np.zeros(len(v))], axis=-1)
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def _two_link(hip: np.ndarray, foot: np.ndarray, bend: np.ndarray, l1: float, l2: float):
    """Knee and (reachable) foot positions of a two-segment leg; the knee bulges towards ``bend``."""
    d_vec = foot - hip
    dist = np.linalg.norm(d_vec, axis=1, keepdims=True)
    u = d_vec / np.maximum(dist, 1e-9)
    d = np.clip(dist, abs(l1 - l2) + 1e-3, l1 + l2 - 1e-3)
    a = (l1 * l1 - l2 * l2 + d * d) / (2 * d)
    h = np.sqrt(np.maximum(l1 * l1 - a * a, 0.0))
    w = bend - np.sum(bend * u, axis=1, keepdims=True) * u
    w /= np.maximum(np.linalg.norm(w, axis=1, keepdims=True), 1e-9)
    return hip + a * u + h * w, hip + d * u


def _ramp(flags: np.ndarray, fps: float, seconds: float = 0.3) -> np.ndarray:
    """0/1 flags smoothed into 0..1 ramps, so arms and legs ease in and out instead of snapping."""
    k = max(1, round(seconds * fps))
    return np.convolve(flags.astype(float), np.ones(k) / k, mode="same")


# --- the model and its poses ---------------------------------------------------------------------------


@dataclass
class Poses:
    """Per-frame qpos, mocap poses and light colours; ``apply`` puts frame ``i`` into the model."""

    qpos: np.ndarray
    mocap_pos: np.ndarray
    mocap_quat: np.ndarray
    light_rgba: np.ndarray
    light_geoms: np.ndarray

    def apply(self, model: mujoco.MjModel, data: mujoco.MjData, i: int) -> None:
        data.qpos[:] = self.qpos[i]
        if model.nmocap:
            data.mocap_pos[:] = self.mocap_pos[i]
            data.mocap_quat[:] = self.mocap_quat[i]
        model.geom_rgba[self.light_geoms] = self.light_rgba[i]
        mujoco.mj_forward(model, data)


class SceneModel:
    """One compiled model for a (robot, number of people, walls) and the addresses needed to pose it."""

    def __init__(self, robot: str, n_people: int, walls: tuple[Wall, ...] = ()):
        self.robot = robot
        self.model = mujoco.MjModel.from_xml_string(scene_xml(robot, n_people, walls))
        m = self.model
        self.n_people = n_people
        self.light_geoms = np.array([g for g in range(m.ngeom) if (m.geom(g).name or "").startswith("light")],
                                    dtype=int)

    def _qadr(self, joint: str) -> int:
        return int(self.model.jnt_qposadr[self.model.joint(joint).id])

    def poses(self, frames: Frames) -> Poses:
        m, n = self.model, len(frames)
        c = frames.channels
        qpos = np.tile(m.qpos0, (n, 1))
        mocap_pos = np.zeros((n, m.nmocap, 3))
        mocap_quat = np.tile([1.0, 0, 0, 0], (n, m.nmocap, 1))
        root = self._qadr("robot_root")
        qpos[:, root] = c["base_x"]
        qpos[:, root + 1] = c["base_y"]
        if self.robot == "mobile":
            qpos[:, root + 3:root + 7] = _quat_z(c["base_yaw"])
            qpos[:, self._qadr("head_pan")] = c["head_pan"]
            qpos[:, self._qadr("head_tilt")] = c["head_tilt"]
        elif self.robot != "quadruped":  # a model whose joints are named as the channels
            qpos[:, root + 3:root + 7] = _quat_z(c["base_yaw"])
            for name in load_robot(self.robot).joints:
                qpos[:, self._qadr(name.name)] = c[name.name]
        else:
            rot = _rotation(c["base_yaw"] + c["body_yaw"], c["body_pitch"], c["body_roll"])
            qpos[:, root + 2] = c["body_height"]
            qpos[:, root + 3:root + 7] = _quat_from_matrix(rot)
            self._pose_legs(frames, qpos[:, root:root + 3], rot, mocap_pos, mocap_quat)
        for i, p in zip(range(self.n_people), frames.people.values()):
            prefix = f"person{i}"
            proot = self._qadr(f"{prefix}_root")
            qpos[:, proot] = p["x"]
            qpos[:, proot + 1] = p["y"]
            qpos[:, proot + 3:proot + 7] = _quat_z(p["yaw"])
            swing = 0.45 * np.sin(2 * np.pi * STEP_HZ * frames.t) * _ramp(p["walking"], frames.fps)
            qpos[:, self._qadr(f"{prefix}_leg_l")] = swing
            qpos[:, self._qadr(f"{prefix}_leg_r")] = -swing
            wave = 2.6 + 0.35 * np.sin(2 * np.pi * WAVE_HZ * frames.t)
            qpos[:, self._qadr(f"{prefix}_arm_r")] = -wave * _ramp(p["waving"], frames.fps)
        rgb = np.stack([c["light_r"], c["light_g"], c["light_b"]], axis=1).clip(0, 1)
        shown = rgb + LIGHT_OFF_GREY * (1 - rgb.max(axis=1, keepdims=True))
        rgba = np.concatenate([shown, np.ones((n, 1))], axis=1)
        return Poses(qpos, mocap_pos, mocap_quat, rgba, self.light_geoms)

    def _pose_legs(self, frames: Frames, body_pos: np.ndarray, rot: np.ndarray,
                   mocap_pos: np.ndarray, mocap_quat: np.ndarray) -> None:
        m, c = self.model, frames.channels
        yaw = c["base_yaw"]
        forward = np.stack([np.cos(yaw), np.sin(yaw), np.zeros_like(yaw)], axis=1)
        left = np.stack([-np.sin(yaw), np.cos(yaw), np.zeros_like(yaw)], axis=1)
        base = np.stack([c["base_x"], c["base_y"], np.zeros_like(yaw)], axis=1)
        for leg in LEGS:
            offset = m.site(f"hip_{leg}").pos
            hip = body_pos + rot @ offset
            # Feet stay under the hips of an unposed body: body height, pitch, roll and yaw bend the legs.
            foot = base + offset[0] * forward + offset[1] * left
            if leg[0] == "f":
                lift = c[f"leg_{leg}_lift"][:, None]
                foot = foot + LIFT_FORWARD * lift * forward + lift * np.array([0.0, 0.0, 1.0])
            segments = [m.body(f"thigh_{leg}"), m.body(f"shin_{leg}")]
            l1, l2 = (2 * m.geom_size[b.geomadr[0], 1] for b in segments)
            # Spot's knees point backwards on all four legs.
            knee, foot = _two_link(hip, foot, -forward, l1, l2)
            for body, (a, b) in zip(segments, [(hip, knee), (knee, foot)]):
                mocap = m.body_mocapid[body.id]
                mocap_pos[:, mocap] = (a + b) / 2
                mocap_quat[:, mocap] = _quat_z_to((b - a) / np.linalg.norm(b - a, axis=1, keepdims=True))


@lru_cache(maxsize=16)
def _compiled(robot: str, n_people: int, walls: tuple[Wall, ...]) -> SceneModel:
    return SceneModel(robot, n_people, walls)


def scene_model(robot: str, n_people: int, walls: tuple[Wall, ...] = ()) -> SceneModel:
    """The (cached) model for this robot, number of people and walls.

    Cached models are shared, so callers must set every light colour per frame (``Poses.apply`` does).
    """
    return _compiled(robot, n_people, tuple(walls))
