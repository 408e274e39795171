"""Calibration patterns and known part poses for vision TRAINING and tests (not for perception).

The vision module never reads the simulator; these helpers only change what the cameras will see:
they add visual-only bodies (a grid of bright discs) to a cell's PyBullet client and teleport parts
to given poses so that training can render every stable pose class.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pybullet as p
from scipy.spatial.transform import Rotation

Pose = np.ndarray  # 4x4 world_from_x


def add_dot_grid(client: int, world_from_plane: Pose, points: np.ndarray, radius: float,
                 color: Sequence[float] = (0.97, 0.97, 0.97, 1.0), sides: int = 32) -> list[int]:
    """Add flat visual-only discs at the plane points (N, 2) as one mesh body; return [its id].

    One mesh body (discs as polygon fans, both windings) is two orders of magnitude faster to
    create than a body per dot, and PyBullet's batch creation yields bodies it cannot remove.
    """
    T = np.asarray(world_from_plane, dtype=float)
    a = 2 * np.pi * np.arange(sides) / sides
    ring = np.c_[np.cos(a), np.sin(a)] * radius
    verts, idx = [], []
    for cx, cy in np.asarray(points, dtype=float):
        base = len(verts)
        verts.append((cx, cy, 0.0))
        verts.extend((cx + x, cy + y, 0.0) for x, y in ring)
        for j in range(sides):
            i1, i2 = base + 1 + j, base + 1 + (j + 1) % sides
            idx += [base, i1, i2, base, i2, i1]
    normals = [(0.0, 0.0, 1.0)] * len(verts)
    q = Rotation.from_matrix(T[:3, :3]).as_quat().tolist()
    vs = p.createVisualShape(p.GEOM_MESH, vertices=verts, indices=idx, normals=normals,
                             rgbaColor=list(color), physicsClientId=client)
    body = p.createMultiBody(baseMass=0, baseVisualShapeIndex=vs, baseCollisionShapeIndex=-1,
                             basePosition=T[:3, 3].tolist(), baseOrientation=q,
                             physicsClientId=client)
    return [body]


def remove_bodies(client: int, ids: Sequence[int]) -> None:
    """Remove bodies added by add_dot_grid."""
    for b in ids:
        p.removeBody(int(b), physicsClientId=client)


def set_body_pose(client: int, body: int, world_from_object: Pose) -> None:
    """Teleport a body to a pose and stop it (training and tests only)."""
    T = np.asarray(world_from_object, dtype=float)
    q = Rotation.from_matrix(T[:3, :3]).as_quat().tolist()
    p.resetBasePositionAndOrientation(body, T[:3, 3].tolist(), q, physicsClientId=client)
    p.resetBaseVelocity(body, [0, 0, 0], [0, 0, 0], physicsClientId=client)
