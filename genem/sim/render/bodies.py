"""A trajectory's 3D scene as bodies, geoms and per-frame body poses, taken from the MuJoCo scene itself
(genem/sim/models, the robot description's MJCF): the geoms of every body, and per frame the pose of every body and
the colour of the light geoms. The studio's 3D view and the live Foxglove view (genem.export.foxglove_live) draw it.

The poses come from the same code that poses the rendered clips (genem.sim.render.mjcf: the trajectory's
channels put into joint positions and mocap poses, the quadruped's legs by its two-link IK), then MuJoCo's
forward kinematics; the viewers only place the bodies. So the views and the clip cannot disagree.
"""

from __future__ import annotations

from functools import lru_cache

import mujoco
import numpy as np

from genem.sim.render.mjcf import scene_model
from genem.sim.render.scene import sample, walls_of
from genem.sim.trajectory import Trajectory

GEOM_TYPES = {int(mujoco.mjtGeom.mjGEOM_PLANE): "plane", int(mujoco.mjtGeom.mjGEOM_SPHERE): "sphere",
              int(mujoco.mjtGeom.mjGEOM_CAPSULE): "capsule", int(mujoco.mjtGeom.mjGEOM_ELLIPSOID): "ellipsoid",
              int(mujoco.mjtGeom.mjGEOM_CYLINDER): "cylinder", int(mujoco.mjtGeom.mjGEOM_BOX): "box"}
DEFAULT_RGBA = (0.5, 0.5, 0.5, 1.0)  # what MuJoCo gives a geom that names no colour (its material's is used)
FPS = 30


def _r(values, digits: int = 4) -> list:
    return [round(float(v), digits) for v in values]


@lru_cache(maxsize=32)
def _geometry(robot: str, n_people: int, walls: tuple) -> dict:
    sm = scene_model(robot, n_people, walls)
    m = sm.model
    bodies = [{"id": b, "name": m.body(b).name, "parent": int(m.body_parentid[b])} for b in range(m.nbody)]
    geoms = []
    for g in range(m.ngeom):
        kind = GEOM_TYPES.get(int(m.geom_type[g]))
        name = m.geom(g).name or ""
        if kind is None or kind == "plane":  # the floor: the view draws its own 1 m grid
            continue
        rgba = tuple(float(x) for x in m.geom_rgba[g])
        mat = int(m.geom_matid[g])
        emission = 0.0
        if mat >= 0:
            emission = float(m.mat_emission[mat])
            if np.allclose(rgba, DEFAULT_RGBA):
                rgba = tuple(float(x) for x in m.mat_rgba[mat])
        geoms.append({"body": int(m.geom_bodyid[g]), "name": name, "type": kind, "size": _r(m.geom_size[g]),
                      "pos": _r(m.geom_pos[g]), "quat": _r(m.geom_quat[g], 5), "rgba": _r(rgba, 3),
                      "emission": round(emission, 3), "light": name.startswith("light")})
    return {"robot": robot, "bodies": bodies, "geoms": geoms,
            "people": [f"person{i}" for i in range(n_people)]}


def geometry(traj: Trajectory) -> dict:
    """The scene's bodies and geoms (in their bodies' frames, MuJoCo's z-up metres) for this trajectory's robot,
    people and walls. Geom types: box (half sizes), sphere, capsule and cylinder (radius, half length along z)."""
    return _geometry(traj.robot, len(traj.people), walls_of(traj))


def frames(traj: Trajectory, fps: int = FPS) -> dict:
    """Per frame: each moving body's world position and quaternion (w, x, y, z) and the light geoms' colour.
    ``bodies`` names which bodies the rows hold, in order (the world and fixed bodies are left out)."""
    sm = scene_model(traj.robot, len(traj.people), walls_of(traj))
    m = sm.model
    fr = sample(traj, fps)
    poses = sm.poses(fr)
    data = mujoco.MjData(m)
    moving = list(range(1, m.nbody))
    pos = np.empty((len(fr), len(moving), 3))
    quat = np.empty((len(fr), len(moving), 4))
    for i in range(len(fr)):
        data.qpos[:] = poses.qpos[i]
        if m.nmocap:
            data.mocap_pos[:] = poses.mocap_pos[i]
            data.mocap_quat[:] = poses.mocap_quat[i]
        mujoco.mj_kinematics(m, data)
        pos[i] = data.xpos[moving]
        quat[i] = data.xquat[moving]
    return {"fps": fps, "t": _r(fr.t, 4), "bodies": moving,
            # flat rows, one per frame: x, y, z for each body, then w, x, y, z for each body
            "pos": np.round(pos.reshape(len(fr), -1), 4).tolist(),
            "quat": np.round(quat.reshape(len(fr), -1), 4).tolist(),
            "light": np.round(poses.light_rgba[:, :3], 3).tolist()}
