"""Time parameterisation: a planned path comes to rest at its corners (a held part is not whipped
round them), stays on the path within the joint speed limits, and takes as long as before;
a straight motion or a Cartesian line's dense IK samples have no corner and one smooth profile."""

import numpy as np
import pytest

from iras.motion.timing import PEAK, corners, parameterise

VMAX = np.full(6, 1.5)
TICK = 1 / 120


def _speeds(traj):
    return np.abs(np.diff(traj.q, axis=0)).max(axis=1) / TICK


def test_a_planned_path_stops_at_its_corner_and_keeps_its_duration():
    path = np.zeros((3, 6))
    path[1, 0] = 1.0
    path[2, :2] = [1.0, 1.0]                  # a right angle at waypoint 1
    assert corners(path, VMAX) == [1]
    traj = parameterise(path, VMAX, TICK)
    v = _speeds(traj)
    k = int(np.argmin(np.abs(traj.q - path[1]).sum(axis=1)))   # the tick at the corner
    assert np.allclose(traj.q[k], path[1])
    assert v[k - 1:k + 1].max() < 0.05 * v.max()                 # at rest there
    assert v.max() <= VMAX.max() * 1.001
    assert traj.duration() == pytest.approx(PEAK * 2 / 1.5, abs=3 * TICK)
    assert np.allclose(traj.q[-1], path[-1])


@pytest.mark.parametrize("path", [
    np.vstack([np.zeros(6), np.full(6, 0.5)]),                                 # straight
    np.array([[np.sin(t), np.cos(t), t, 0, 0, 0] for t in np.linspace(0, 0.5, 60)]),  # a line's IK
])
def test_no_corner_one_smooth_profile(path):
    assert corners(path, VMAX) == []
    v = _speeds(parameterise(path, VMAX, TICK))
    mid = len(v) // 2
    assert v[mid] > 0.9 * v.max() and v[0] < 0.05 * v.max()      # one rise, one fall
