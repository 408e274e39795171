"""Ground truth of the simulated world, for scoring and tests ONLY.

Perception, planning and the execution monitor must never call this module: it reads true part
poses, depth and segmentation straight from the simulator.
"""

from __future__ import annotations

import numpy as np
import pybullet as pb

from iras.geometry.transforms import from_quat


def true_pose(cell, part: str) -> np.ndarray:
    """Return the simulator's world_from_object of a part."""
    p, q = pb.getBasePositionAndOrientation(cell.parts[part], physicsClientId=cell.cid)
    return from_quat(q, p)


def true_poses(cell) -> dict[str, np.ndarray]:
    """Return every part's true pose."""
    return {name: true_pose(cell, name) for name in sorted(cell.parts)}


def part_velocity(cell, part: str) -> tuple[np.ndarray, np.ndarray]:
    """Return the true (linear, angular) velocity of a part."""
    v, w = pb.getBaseVelocity(cell.parts[part], physicsClientId=cell.cid)
    return np.array(v), np.array(w)


def depth_and_segmentation(cell, camera: str) -> tuple[np.ndarray, np.ndarray, dict[int, str]]:
    """Return (metric depth HxW, segmentation body ids HxW, body id -> name) for a camera."""
    from iras.cell import sensors
    spec = sensors.camera_spec(cell, camera)
    T = spec.world_from_camera if camera != "gripper" else sensors._actual_gripper_camera(cell)
    w, h, _, depth, seg = sensors.render(cell, spec, T)
    z = np.asarray(depth, dtype=float).reshape(h, w)
    n, f = spec.near, spec.far
    metric = f * n / (f - (f - n) * z)
    seg = np.asarray(seg, dtype=np.int64).reshape(h, w) & ((1 << 24) - 1)
    names = {b: name for name, b in cell.parts.items()}
    names[cell.world.table] = "table"
    for name, body in cell.world.fixtures.items():
        names[body] = name
    if cell.world.robot is not None:
        names[cell.world.robot.body] = "robot"
    return metric, seg, names


def contacts(cell, part: str, other: str) -> int:
    """Return the number of contact points between a part and a named body or part."""
    w = cell.world
    bodies = {"table": w.table, "floor": w.floor, **w.fixtures, **w.parts}
    if w.robot is not None:
        bodies["robot"] = w.robot.body
    return len(pb.getContactPoints(cell.parts[part], bodies[other], physicsClientId=cell.cid))
