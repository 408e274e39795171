"""Each propagation against Monte Carlo samples through the same transforms: every sampled
outcome lies inside the propagated set."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from iras.geometry.transforms import from_xyz_rpy_deg
from iras.uncertainty import propagate as P
from iras.uncertainty import variables as V
from iras.uncertainty.sets import UncertainSet

N = 20_000
SETTINGS = settings(max_examples=10, deadline=None, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow])
yaw = st.floats(-180.0, 180.0)
seeds = st.integers(0, 2**31 - 1)
M = P.Mechanics()


def _box(names, half_m, half_rad) -> UncertainSet:
    return UncertainSet.box({v: ((-half_rad, half_rad) if v.startswith("dt") else (-half_m, half_m))
                             for v in names})


def _angle_z(R: np.ndarray) -> np.ndarray:
    """The turn about Z of (N, 3, 3) rotations that are turns about Z."""
    return np.arctan2(R[:, 1, 0], R[:, 0, 0])


def _cols(X, names, which):
    return [X[:, names.index(v)] for v in which]


def _inside(s: UncertainSet, points: dict[str, np.ndarray]) -> None:
    X = np.stack([points[v] for v in s.names], axis=1)
    ok = s.contains(X, tol=1e-12)
    assert ok.all(), f"{(~ok).sum()} of {len(ok)} samples outside: {X[~ok][0]} vs {s.describe()}"


def _grip(oyaw, gyaw):
    Wo = from_xyz_rpy_deg([0.6, -0.1, 0.02, 0.0, 0.0, oyaw])
    oft = from_xyz_rpy_deg([0.005, 0.0, 0.012, 180.0, 0.0, gyaw])    # top-down: tool z down
    return Wo, oft


@pytest.mark.parametrize("pos, ang", [(0.0003, 0.002), (0.002, 0.02)])
def test_sensed_in_reads_the_world_box_in_the_part_frame(pos, ang):
    Wo = from_xyz_rpy_deg([0.9, 0.25, 0.04, 0.0, 0.0, 37.0])
    s = P.sensed_in(P.Sensing(pos, ang), Wo)
    src = P.sensed(P.Sensing(pos, ang))
    X = src.sample(N, np.random.default_rng(1))
    dx, dy, dz, dt = _cols(X, src.names, V.OBJECT)
    d = np.stack([dx, dy, dz], axis=1) @ Wo[:3, :3]
    _inside(s, {"dx_c": d[:, 0], "dy_c": d[:, 1], "dz_c": d[:, 2], "dt_c": dt})


@SETTINGS
@given(yaw, yaw, st.floats(0.0002, 0.003), st.floats(0.001, 0.04), seeds)
def test_grasped_from_the_table(oyaw, gyaw, pos, ang, seed):
    Wo, oft = _grip(oyaw, gyaw)
    src = _box(V.OBJECT + V.GRIPPER, pos, ang)
    held = P.grasped(src, P.table_point(Wo, oft[:3, 3]), Wo @ oft, M)
    X = src.sample(N, np.random.default_rng(seed))
    W = V.world_from_object_uncertain(Wo, *_cols(X, src.names, V.OBJECT))
    T = (Wo @ oft) @ V.delta(*_cols(X, src.names, V.GRIPPER))
    pg = V.apply(V.inv(T), V.apply(W, oft[:3, 3]))
    _inside(held, {"dx_h": pg[:, 0], "dy_h": 0 * pg[:, 1], "dz_h": pg[:, 2], "dt_h": 0 * pg[:, 0]})


@SETTINGS
@given(yaw, yaw, st.floats(0.0002, 0.003), st.floats(0.001, 0.04), seeds)
def test_grasped_from_the_jaws(oyaw, gyaw, pos, ang, seed):
    Wo, oft = _grip(oyaw, gyaw)
    src = _box(V.CLAMPED + V.GRIPPER, pos, ang)
    held = P.grasped(src, P.clamped_point(Wo, oft[:3, 3]), Wo @ oft, M)
    X = src.sample(N, np.random.default_rng(seed))
    W = Wo @ V.delta(*_cols(X, src.names, V.CLAMPED))
    T = (Wo @ oft) @ V.delta(*_cols(X, src.names, V.GRIPPER))
    pg = V.apply(V.inv(T), V.apply(W, oft[:3, 3]))
    _inside(held, {"dx_h": pg[:, 0], "dy_h": 0 * pg[:, 1], "dz_h": pg[:, 2], "dt_h": 0 * pg[:, 0]})


@SETTINGS
@given(yaw, yaw, st.floats(0.0002, 0.003), st.floats(0.001, 0.04), seeds)
def test_released(oyaw, gyaw, pos, ang, seed):
    Wo, oft = _grip(oyaw, gyaw)
    Wt = Wo @ oft
    src = _box(V.HELD + V.GRIPPER, pos, ang)
    out = P.released(src, Wt, V.inv(oft), M)
    X = src.sample(N, np.random.default_rng(seed))
    W = Wt @ V.delta(*_cols(X, src.names, V.GRIPPER)) @ V.delta(*_cols(X, src.names, V.HELD)) \
        @ V.inv(oft)
    d = W[:, :3, 3] - Wo[:3, 3]
    turn = _angle_z(W[:, :3, :3] @ Wo[:3, :3].T)
    _inside(out, {"dx_o": d[:, 0], "dy_o": d[:, 1], "dz_o": 0 * d[:, 2], "dt_o": turn})


@SETTINGS
@given(yaw, st.floats(0.0002, 0.003), st.floats(0.001, 0.04), seeds)
def test_released_from_a_level_tool(gyaw, pos, ang, seed):
    """A side grasp: the tool's Z is level; the position goes through the same transforms, the
    turn about the world Z is what the table leaves (within the squaring residual)."""
    Wo = from_xyz_rpy_deg([0.6, -0.1, 0.02, 0.0, 0.0, 15.0])
    oft = from_xyz_rpy_deg([0.0, 0.01, 0.0, -90.0, 0.0, gyaw])
    Wt = Wo @ oft
    assert abs(Wt[2, 2]) < 1e-9
    src = _box(V.HELD + V.GRIPPER, pos, ang)
    out = P.released(src, Wt, V.inv(oft), M)
    X = src.sample(N, np.random.default_rng(seed))
    W = Wt @ V.delta(*_cols(X, src.names, V.GRIPPER)) @ V.delta(*_cols(X, src.names, V.HELD)) \
        @ V.inv(oft)
    d = W[:, :3, 3] - Wo[:3, 3]
    _inside(out, {"dx_o": d[:, 0], "dy_o": d[:, 1], "dz_o": 0 * d[:, 2], "dt_o": 0 * d[:, 2]})


def test_released_refuses_a_tilted_tool():
    Wt = from_xyz_rpy_deg([0.6, 0.0, 0.1, 45.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="not vertical"):
        P.released(_box(V.HELD + V.GRIPPER, 0.001, 0.01), Wt, np.eye(4), M)


@SETTINGS
@given(yaw, yaw, st.floats(0.0002, 0.003), st.floats(0.001, 0.04), seeds)
def test_clamped(fyaw, gyaw, pos, ang, seed):
    Wf = from_xyz_rpy_deg([0.9, 0.25, 0.0, 0.0, 0.0, fyaw])
    F_o = from_xyz_rpy_deg([-0.01, 0.0, 0.04, 0.0, 0.0, 90.0])
    Wo = Wf @ F_o
    oft = from_xyz_rpy_deg([0.0, 0.0, 0.015, 180.0, 0.0, gyaw])
    axis, along = 0, 1
    src = _box(V.HELD + V.GRIPPER + V.FIXTURE, pos, ang)
    out = P.clamped(src, Wf, Wo, oft, axis, M)
    rng = np.random.default_rng(seed)
    X = src.sample(N, rng)
    g, h, f = (_cols(X, src.names, k) for k in (V.GRIPPER, V.HELD, V.FIXTURE))
    Df = V.delta(f[0], f[1], 0 * f[2], f[2])
    # the part's origin in the actual fixture frame before the jaws close
    T = V.inv(Df) @ F_o @ oft @ V.delta(*g) @ V.delta(*h) @ V.inv(oft)
    q = T[:, :3, 3]
    # the jaws and the seat: along the jaws as it was, the rest to the residuals
    r = rng.uniform(-1, 1, size=(N, 3))
    p = np.tile(F_o[:3, 3], (N, 1))
    p[:, along] = q[:, along]
    p[:, axis] += r[:, 0] * M.jaw
    p[:, 2] += r[:, 1] * M.seating
    R = V.rz(r[:, 2] * M.squaring) @ F_o[:3, :3]
    A = np.zeros((N, 4, 4))
    A[:, :3, :3], A[:, :3, 3], A[:, 3, 3] = R, p, 1.0
    D = V.inv(Wo) @ Wf @ Df @ A            # the part's actual pose in its ideal frame
    _inside(out, {"dx_c": D[:, 0, 3], "dy_c": D[:, 1, 3], "dz_c": D[:, 2, 3],
                  "dt_c": _angle_z(D[:, :3, :3])})


@SETTINGS
@given(st.floats(0.0002, 0.003), st.floats(0.001, 0.04), st.floats(0.0, 0.0005), seeds)
def test_mated(pos, ang, play, seed):
    hp = from_xyz_rpy_deg([0.0, 0.0, 0.022, 0.0, 0.0, 0.0])
    src = _box(V.CLAMPED, pos, ang)
    out = P.mated(src, hp, np.array([0.0, 0.0, -1.0]), play)
    rng = np.random.default_rng(seed)
    X = src.sample(N, rng)
    # anywhere in the disc of radius `play` across the hole's axis
    r = play * np.sqrt(rng.uniform(0, 1, N))
    a = rng.uniform(0, 2 * np.pi, N)
    shift = V.delta(r * np.cos(a), r * np.sin(a), 0 * r, 0 * r)
    D = V.inv(hp) @ V.delta(*_cols(X, src.names, V.CLAMPED)) @ shift @ hp
    _inside(out, {"dx_c": D[:, 0, 3], "dy_c": D[:, 1, 3], "dz_c": D[:, 2, 3],
                  "dt_c": _angle_z(D[:, :3, :3])})


@SETTINGS
@given(yaw, st.booleans(), st.floats(0.0002, 0.003), st.floats(0.001, 0.04), seeds)
def test_freed(oyaw, upside_down, pos, ang, seed):
    Wo = from_xyz_rpy_deg([0.9, 0.25, 0.04, 180.0 if upside_down else 0.0, 0.0, oyaw])
    src = _box(V.CLAMPED, pos, ang)
    out = P.freed(src, Wo)
    X = src.sample(N, np.random.default_rng(seed))
    W = Wo @ V.delta(*_cols(X, src.names, V.CLAMPED))
    d = W[:, :3, 3] - Wo[:3, 3]
    _inside(out, {"dx_o": d[:, 0], "dy_o": d[:, 1], "dz_o": d[:, 2],
                  "dt_o": _angle_z(W[:, :3, :3] @ Wo[:3, :3].T)})


def test_sensed_box():
    s = P.sensed(P.Sensing(0.001, math.radians(1), height=0.0005))
    assert s.names == V.OBJECT
    assert list(s.hi) == [0.001, 0.001, 0.0005, math.radians(1)]


@pytest.mark.parametrize("shift, turn, look_half", [
    ((0.0004, -0.0002, 0.0), 0.3, 0.0015),     # the look wide: the clamped set decides
    ((0.0015, 0.0008, 0.0), -0.5, 0.0008),     # the look narrow and off the old set's centre
])
def test_fused_clamped_holds_every_truth_in_both_sets(shift, turn, look_half):
    """A clamped part measured in place: every displacement that lies in the old set (about the
    old pose) and in the look's (about the measured pose) lies in the fused set, which is no
    larger than either."""
    old_pose = from_xyz_rpy_deg([0.8, 0.1, 0.03, 0.0, 0.0, 20.0])
    new_pose = old_pose @ from_xyz_rpy_deg([*shift, 0.0, 0.0, turn])
    old = UncertainSet.box({"dx_c": (-0.0025, 0.0025), "dy_c": (-1e-4, 1e-4),
                            "dz_c": (-1e-4, 1e-4), "dt_c": (-0.004, 0.004)})
    look = P.sensed_in(P.Sensing(look_half, math.radians(1.0), height=1e-4), new_pose)
    fused = P.fused_clamped(old, old_pose, new_pose, look)
    X = old.sample(N, np.random.default_rng(4))
    dx, dy, dz, dt = _cols(X, old.names, V.CLAMPED)
    actual = old_pose @ V.delta(dx, dy, dz, dt)                       # (N, 4, 4)
    rel = V.inv(new_pose) @ actual
    pts = {"dx_c": rel[:, 0, 3], "dy_c": rel[:, 1, 3], "dz_c": rel[:, 2, 3],
           "dt_c": _angle_z(rel[:, :3, :3])}
    in_look = look.contains(np.stack([pts[v] for v in look.names], axis=1), tol=1e-12)
    assert in_look.sum() > 100
    _inside(fused, {v: p[in_look] for v, p in pts.items()})
    assert np.all(fused.hi - fused.lo <= look.hi - look.lo + 1e-12)
    assert fused.hi[1] - fused.lo[1] < look.hi[1] - look.lo[1] - 1e-4   # across the jaws: the old


def test_fused_clamped_is_the_look_when_the_sets_do_not_meet():
    pose = from_xyz_rpy_deg([0.8, 0.1, 0.03, 0.0, 0.0, 0.0])
    far = pose @ from_xyz_rpy_deg([0.01, 0.0, 0.0, 0.0, 0.0, 0.0])
    old = _box(V.CLAMPED, 1e-4, 1e-3)
    look = P.sensed_in(P.Sensing(0.001, 0.01), far)
    assert P.fused_clamped(old, pose, far, look) is look
