"""Errors of an estimated pose against a true one, modulo the part's symmetry (kb `symmetry`).

For scoring only (the CLI report, the benchmark and tests); the true pose comes from the cell's
scoring/truth module, never from the vision pipeline.
"""

from __future__ import annotations

import math

import numpy as np

from iras.geometry.transforms import rot3


def symmetry_rotations(symmetry: str) -> list[np.ndarray]:
    """Return the finite part of a symmetry group as rotations in the part frame."""
    if symmetry == "c2z":
        return [np.eye(3), rot3("z", math.pi)]
    if symmetry in ("none", ""):
        return [np.eye(3)]
    raise ValueError(f"no finite rotation list for symmetry '{symmetry}'")


def rotation_error_deg(symmetry: str, R_est: np.ndarray, R_true: np.ndarray) -> float:
    """Return the rotation between two orientations of a part modulo its symmetry, degrees."""
    R_est, R_true = np.asarray(R_est)[:3, :3], np.asarray(R_true)[:3, :3]
    if symmetry == "cylinder":
        # any turn about the axis and a half turn across it: only the axis line matters
        c = abs(float(R_est[:, 2] @ R_true[:, 2]))
        return math.degrees(math.acos(min(1.0, c)))
    best = math.pi
    for S in symmetry_rotations(symmetry):
        R = R_true.T @ R_est @ S
        c = (np.trace(R) - 1.0) / 2.0
        best = min(best, math.acos(min(1.0, max(-1.0, c))))
    return math.degrees(best)


def position_error_mm(T_est: np.ndarray, T_true: np.ndarray) -> float:
    """Return the distance between the two poses' origins, millimetres."""
    return float(np.linalg.norm(np.asarray(T_est)[:3, 3] - np.asarray(T_true)[:3, 3]) * 1000.0)
