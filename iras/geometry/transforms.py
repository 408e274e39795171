"""Rigid transforms in SE(3) as 4x4 numpy arrays, named `a_from_b`.

What the data is:
  Pose = NDArray  # 4x4 homogeneous transform a_from_b: maps points in frame b to frame a
  Rot  = NDArray  # 3x3 rotation matrix
  Vec  = NDArray  # 3-vector

Chains read right to left with adjacent names cancelling:
world_from_tool = world_from_base @ base_from_tool.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from scipy.spatial.transform import Rotation

Pose = np.ndarray
Rot = np.ndarray
Vec = np.ndarray

_AXES = {"x": np.array([1.0, 0.0, 0.0]), "y": np.array([0.0, 1.0, 0.0]),
         "z": np.array([0.0, 0.0, 1.0])}


def rot3(axis: str | Sequence[float], angle: float) -> Rot:
    """Return the 3x3 rotation by `angle` (radians) about 'x', 'y', 'z' or a vector."""
    c, s = math.cos(angle), math.sin(angle)
    if isinstance(axis, str):
        if axis == "x":
            return np.array([[1.0, 0, 0], [0, c, -s], [0, s, c]])
        if axis == "y":
            return np.array([[c, 0, s], [0, 1.0, 0], [-s, 0, c]])
        if axis == "z":
            return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])
        raise ValueError(f"unknown axis {axis!r} (expected 'x', 'y', 'z' or a vector)")
    k = np.asarray(axis, dtype=float)
    n = np.linalg.norm(k)
    if n == 0.0:
        raise ValueError("rotation axis must be non-zero")
    k = k / n
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + s * kx + (1 - c) * (kx @ kx)  # Rodrigues


def rot(axis: str | Sequence[float], angle: float) -> Pose:
    """Return the 4x4 pure rotation by `angle` about 'x', 'y', 'z' or a vector."""
    T = np.eye(4)
    T[:3, :3] = rot3(axis, angle)
    return T


def trans(x: float, y: float = 0.0, z: float = 0.0) -> Pose:
    """Return the 4x4 pure translation; trans(v) also accepts one 3-vector."""
    T = np.eye(4)
    if np.ndim(x) == 1:
        T[:3, 3] = np.asarray(x, dtype=float)
    else:
        T[:3, 3] = (x, y, z)
    return T


def pose(R: Rot, p: Sequence[float]) -> Pose:
    """Return the 4x4 transform with rotation R and translation p."""
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = p
    return T


def inv(T: Pose) -> Pose:
    """Return the inverse of a rigid transform (closed form: R^T, -R^T p); works on (...,4,4)."""
    T = np.asarray(T, dtype=float)
    out = np.zeros_like(T)
    Rt = np.swapaxes(T[..., :3, :3], -1, -2)
    out[..., :3, :3] = Rt
    out[..., :3, 3] = -np.einsum("...ij,...j->...i", Rt, T[..., :3, 3])
    out[..., 3, 3] = 1.0
    return out


def compose(*Ts: Pose) -> Pose:
    """Return the product T1 @ T2 @ ... (left to right)."""
    out = np.eye(4)
    for T in Ts:
        out = out @ T
    return out


def from_quat(q: Sequence[float], p: Sequence[float] = (0.0, 0.0, 0.0)) -> Pose:
    """Return the pose with quaternion q = [x, y, z, w] and position p."""
    return pose(Rotation.from_quat(np.asarray(q, dtype=float)).as_matrix(), p)


def to_quat(T: Pose) -> np.ndarray:
    """Return the quaternion [x, y, z, w] of a pose's rotation (w >= 0)."""
    q = Rotation.from_matrix(np.asarray(T)[:3, :3]).as_quat()
    return -q if q[3] < 0 else q


def from_rpy(roll: float, pitch: float, yaw: float,
             p: Sequence[float] = (0.0, 0.0, 0.0)) -> Pose:
    """Return the pose with fixed-axis roll-pitch-yaw (x, then y, then z; radians) at p."""
    return pose(Rotation.from_euler("xyz", [roll, pitch, yaw]).as_matrix(), p)


def to_rpy(T: Pose) -> np.ndarray:
    """Return fixed-axis [roll, pitch, yaw] of a pose's rotation (radians)."""
    return Rotation.from_matrix(np.asarray(T)[:3, :3]).as_euler("xyz")


def from_xyz_rpy_deg(v: Sequence[float]) -> Pose:
    """Return the pose of a kb 6-vector [x, y, z, roll_deg, pitch_deg, yaw_deg]."""
    return from_rpy(*np.radians(v[3:6]), p=v[:3])


def rotation_angle(R1: Rot, R2: Rot) -> float:
    """Return the angle (radians, in [0, pi]) of the rotation taking R1 to R2."""
    R = np.asarray(R1)[:3, :3].T @ np.asarray(R2)[:3, :3]
    c = (np.trace(R) - 1.0) / 2.0
    return float(math.acos(min(1.0, max(-1.0, c))))


def _finite_symmetry(symmetry: str) -> list[Rot]:
    """Return the finite part of a kb `symmetry` group as rotations in the part frame."""
    if symmetry == "c2z":
        return [np.eye(3), rot3("z", math.pi)]
    if symmetry in ("none", ""):
        return [np.eye(3)]
    raise ValueError(f"no finite rotation list for symmetry '{symmetry}'")


def rotation_error_deg(symmetry: str, R_est: Rot, R_true: Rot) -> float:
    """Return the rotation between two orientations of a part modulo its kb `symmetry`,
    degrees (for a cylinder: the angle between the axis lines)."""
    R_est, R_true = np.asarray(R_est)[:3, :3], np.asarray(R_true)[:3, :3]
    if symmetry == "cylinder":
        # any turn about the axis and a half turn across it: only the axis line matters
        c = abs(float(R_est[:, 2] @ R_true[:, 2]))
        return math.degrees(math.acos(min(1.0, c)))
    return math.degrees(min(rotation_angle(R_true, R_est @ S)
                            for S in _finite_symmetry(symmetry)))


def distance(T1: Pose, T2: Pose) -> tuple[float, float]:
    """Return (position distance in metres, rotation angle in radians) between two poses."""
    return (float(np.linalg.norm(np.asarray(T1)[:3, 3] - np.asarray(T2)[:3, 3])),
            rotation_angle(T1, T2))


def is_rigid(T: Pose, tol: float = 1e-9) -> bool:
    """Return True when T is a proper rigid transform (orthonormal, det +1, last row 0 0 0 1)."""
    T = np.asarray(T, dtype=float)
    if T.shape != (4, 4):
        return False
    R = T[:3, :3]
    return (np.allclose(R.T @ R, np.eye(3), atol=tol) and abs(np.linalg.det(R) - 1) < tol
            and np.allclose(T[3], [0, 0, 0, 1], atol=tol))


def axis(name: str) -> Vec:
    """Return the unit vector of 'x', 'y' or 'z'."""
    return _AXES[name].copy()
