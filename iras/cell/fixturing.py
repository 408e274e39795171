"""The block's placed (PTm) and fixtured (FTm) poses in the clamp, for scoring and scripts.

Prefers iras.geometry.fixture (the Sec. V solver); falls back to a direct solution for the kb's
two contact face pairs (rotation by two-vector alignment, position from the two face planes,
centred on the jaws along their common line) when that module is unavailable or fails.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from iras.cell.bodies import world_from_clamp


@dataclass(frozen=True)
class ClampPoses:
    world_from_clamp: np.ndarray
    world_from_object_placed: np.ndarray     # PTm
    world_from_object_fixtured: np.ndarray   # FTm
    jaw_opening: float                       # the part's extent between the jaws


def clamp_poses(kb, part: str = "block") -> ClampPoses:
    """Return PTm, FTm and the expected jaw opening for fixturing `part` in the clamp."""
    try:
        from iras.geometry.fixture import fixture_pose
        fp = fixture_pose(kb, part, "clamp")
        return ClampPoses(fp.world_from_clamp, fp.world_from_object_placed,
                          fp.world_from_object_fixtured, float(fp.jaw_opening))
    except Exception:  # noqa: BLE001 -- the geometry solver is optional here; solve directly
        return _direct(kb, part)


def _direct(kb, part: str) -> ClampPoses:
    fx = next(f for f in kb.fixturing.values() if f["part"] == part)
    p = kb.part(part)
    pairs = fx["contact_face_pairs"]
    etas = [np.array(kb.clamp.faces[c].normal) for c, _ in pairs]
    xis = [np.array(p.faces[o].normal) for _, o in pairs]
    R, _ = Rotation.align_vectors(np.array([-e for e in etas]), np.array(xis))
    Rm = R.as_matrix()
    d_c = [kb.clamp.faces[c].offset for c, _ in pairs]
    d_o = [p.faces[o].offset for _, o in pairs]
    line = np.cross(etas[0], etas[1])
    line /= np.linalg.norm(line)
    gap = float(fx.get("placement_gap", 0.0))

    def solve(gaps) -> np.ndarray:
        A = np.vstack([etas[0], etas[1], line])
        b = np.array([d_c[0] + d_o[0] + gaps[0], d_c[1] + d_o[1] + gaps[1], 0.0])
        T = np.eye(4)
        T[:3, :3] = Rm
        T[:3, 3] = np.linalg.solve(A, b)
        return T

    W = world_from_clamp(kb)
    jaw_axis = np.array([1.0, 0.0, 0.0])
    extent = float(sum(abs((Rm @ np.diag(p.extents))[0, :])) * 2) if p.size else 2 * p.radius
    del jaw_axis
    return ClampPoses(W, W @ solve([0.0, gap]), W @ solve([0.0, 0.0]), extent)
