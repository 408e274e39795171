"""Time-parameterise a joint path for the cell's position control, within the joint speed limits.

The whole polyline is traversed with one smooth (quintic) time scaling of its arc length measured
in seconds at full speed, so the trajectory stays on the path (a collision-free path gives a
collision-free trajectory) and its peak joint speed is 1.875x the mean, kept within vmax.

What the data is:
  Trajectory = record of times (n,) and joint vectors (n, 6) at the control ticks
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

PEAK = 1.875       # the quintic's peak speed over its mean


@dataclass(frozen=True)
class Trajectory:
    """Joint targets at the control ticks (q[0] is the start, at t = 0)."""
    t: np.ndarray
    q: np.ndarray

    def duration(self) -> float:
        return float(self.t[-1]) if len(self.t) else 0.0


def parameterise(path: np.ndarray, vmax: np.ndarray, tick: float) -> Trajectory:
    """Return the path's trajectory at ticks of `tick` s, each joint within vmax (rad/s)."""
    path = np.asarray(path, dtype=float).reshape(-1, 6)
    vmax = np.asarray(vmax, dtype=float)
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
    q = np.array(qs)
    return Trajectory(np.arange(len(q)) * tick, q)
