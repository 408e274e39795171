"""Errors of an estimated pose against a true one, modulo the part's symmetry (kb `symmetry`).

For scoring only (the CLI report, the benchmark and tests); the true pose comes from the cell's
scoring/truth module, never from the vision pipeline.
"""

from __future__ import annotations

import numpy as np

from iras.geometry.transforms import rotation_error_deg  # noqa: F401 (re-exported)


def position_error_mm(T_est: np.ndarray, T_true: np.ndarray) -> float:
    """Return the distance between the two poses' origins, millimetres."""
    return float(np.linalg.norm(np.asarray(T_est)[:3, 3] - np.asarray(T_true)[:3, 3]) * 1000.0)
