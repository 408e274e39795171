"""Time-parameterise a joint path for the cell's position control, within the joint speed limits.

The polyline is cut at its corners (turns sharper than CORNER_DEG: a planned path's vertices; a
Cartesian line's dense IK samples have none) and each piece is traversed with one smooth
(quintic) time scaling of its arc length measured in seconds at full speed, so the trajectory
stays on the path (a collision-free path gives a collision-free trajectory), its peak joint
speed is 1.875x the mean, kept within vmax, and it comes to rest at each corner: taken at speed,
a planned path's corners whipped a held peg out of the fingers (seeds 17 and 27 with
--obstacles 3). The total time is the same either way (1.875x the path's length at vmax).

What the data is:
  Trajectory = record of times (n,) and joint vectors (n, 6) at the control ticks
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

PEAK = 1.875       # the quintic's peak speed over its mean
CORNER_DEG = 20.0  # a turn sharper than this is a corner the arm stops at


@dataclass(frozen=True)
class Trajectory:
    """Joint targets at the control ticks (q[0] is the start, at t = 0)."""
    t: np.ndarray
    q: np.ndarray

    def duration(self) -> float:
        return float(self.t[-1]) if len(self.t) else 0.0


def corners(path: np.ndarray, vmax: np.ndarray, deg: float = CORNER_DEG) -> list[int]:
    """Return the indices of the waypoints where the path turns by more than `deg` (joint
    speeds scaled by vmax): a planned path's vertices, not a Cartesian line's IK samples."""
    d = np.diff(np.asarray(path, dtype=float), axis=0) / vmax
    n = np.linalg.norm(d, axis=1)
    keep = np.nonzero(n > 1e-12)[0]
    out = []
    for a, b in itertools.pairwise(keep):
        c = float(np.dot(d[a], d[b]) / (n[a] * n[b]))
        if np.degrees(np.arccos(np.clip(c, -1.0, 1.0))) > deg:
            out.append(int(b))
    return out


def parameterise(path: np.ndarray, vmax: np.ndarray, tick: float) -> Trajectory:
    """Return the path's trajectory at ticks of `tick` s, each joint within vmax (rad/s),
    coming to rest at every corner (a held part is not whipped round it)."""
    path = np.asarray(path, dtype=float).reshape(-1, 6)
    vmax = np.asarray(vmax, dtype=float)
    cuts = [0, *corners(path, vmax), len(path) - 1]
    qs = [path[:1]]
    for a, b in itertools.pairwise(cuts):
        qs.append(_smooth(path[a:b + 1], vmax, tick)[1:])
    q = np.vstack(qs)
    return Trajectory(np.arange(len(q)) * tick, q)


def _smooth(path: np.ndarray, vmax: np.ndarray, tick: float) -> np.ndarray:
    """Return the ticks of one quintic time scaling of a corner-free polyline (start first)."""
    seg = np.abs(np.diff(path, axis=0))
    length = np.concatenate([[0.0], np.cumsum((seg / vmax).max(axis=1))])   # seconds at vmax
    qs = [path[0]]
    if len(path) > 1 and length[-1] > 0:
        ticks = max(2, int(np.ceil(PEAK * length[-1] / tick)))
        for k in range(1, ticks + 1):
            u = k / ticks
            s_ = (10 * u**3 - 15 * u**4 + 6 * u**5) * length[-1]
            i = min(int(np.searchsorted(length, s_, side="right")) - 1, len(path) - 2)
            span = length[i + 1] - length[i]
            f = 0.0 if span == 0 else (s_ - length[i]) / span
            qs.append(path[i] + (path[i + 1] - path[i]) * min(1.0, f))
    return np.array(qs)
