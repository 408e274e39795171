"""The success conditions (11), (13), (14)/(15): their SUP/INF bounds are sound (no Monte Carlo
sample of 10^5 through the same transforms falls outside) and, for the linear cases (no angle
uncertainty), tight (within 5 % of the sampled extreme)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from iras.geometry.transforms import from_xyz_rpy_deg
from iras.uncertainty import conditions as C
from iras.uncertainty import variables as V
from iras.uncertainty.sets import UncertainSet

N = 100_000
SETTINGS = settings(max_examples=15, deadline=None, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow])

yaw = st.floats(-180.0, 180.0)
mm = st.floats(0.05, 3.0)             # half-widths, mm
deg = st.floats(0.0, 3.0)             # half-widths, degrees
seeds = st.integers(0, 2**31 - 1)


def _box(names, halves_mm, halves_deg, angles=True) -> UncertainSet:
    """A box over `names`: the d* variables from halves_mm, the dt_* from halves_deg."""
    b, i, j = {}, 0, 0
    for v in names:
        if v.startswith("dt"):
            h = math.radians(halves_deg[j % len(halves_deg)]) if angles else 0.0
            j += 1
        else:
            h = halves_mm[i % len(halves_mm)] / 1000
            i += 1
        b[v] = (-h, h)
    return UncertainSet.box(b)


def _assert_sound(check: C.Check, y: np.ndarray) -> None:
    lo, hi = check.bound.lo, check.bound.hi
    assert y.min() >= lo, (y.min(), lo)
    assert y.max() <= hi, (y.max(), hi)


def _assert_tight(check: C.Check, y: np.ndarray) -> None:
    span = max(y.max() - y.min(), 1e-12)
    assert check.bound.hi - y.max() <= 0.05 * span + 1e-9, (check.bound.hi, y.max())
    assert y.min() - check.bound.lo <= 0.05 * span + 1e-9, (check.bound.lo, y.min())


def _grasp_inputs(oyaw, gyaw, roll) -> C.GraspInputs:
    Wo = from_xyz_rpy_deg([0.6, -0.1, 0.02, 0.0, 0.0, oyaw])
    oft = from_xyz_rpy_deg([0.004, -0.002, 0.01, 180.0 + roll, 0.0, gyaw])
    return C.GraspInputs(Wo @ oft, Wo, oft[:3, 3], 0.08, 0.06)


@SETTINGS
@given(yaw, yaw, st.floats(-30, 30), st.lists(mm, min_size=6, max_size=6),
       st.lists(deg, min_size=2, max_size=2), st.booleans(), seeds)
def test_grasp_bound_sound_and_tight(oyaw, gyaw, roll, hm, hd, angles, seed):
    x = _grasp_inputs(oyaw, gyaw, roll)
    s = _box(V.OBJECT + V.GRIPPER, hm, hd, angles)
    check = C.grasp_check(s, x)
    y = C.grasp_samples(s.sample(N, np.random.default_rng(seed)), s.names, x)
    _assert_sound(check, y)
    if not angles:
        assert check.bound.method == "lp"
        _assert_tight(check, y)


@SETTINGS
@given(yaw, st.lists(mm, min_size=6, max_size=6), st.floats(0.1, 2.0), seeds)
def test_grasp_bound_with_linear_constraints(gyaw, hm, cut_mm, seed):
    """A set with constraints dx_o + dy_o <= c and dx_o - dx_g >= -c: the LP is exact."""
    x = _grasp_inputs(20.0, gyaw, 0.0)
    s = _box(V.OBJECT + V.GRIPPER, hm, [0.0], angles=False)
    c = cut_mm / 1000
    s = s.with_constraint({"dx_o": 1.0, "dy_o": 1.0}, c).with_constraint({"dx_o": -1.0,
                                                                          "dx_g": 1.0}, c)
    check = C.grasp_check(s, x)
    y = C.grasp_samples(s.sample(N, np.random.default_rng(seed)), s.names, x)
    _assert_sound(check, y)
    _assert_tight(check, y)


def _jaws_inputs(fyaw, gyaw) -> C.JawInputs:
    F_o = from_xyz_rpy_deg([-0.01, 0.002, 0.04, 0.0, 0.0, fyaw])
    oft = from_xyz_rpy_deg([0.0, 0.0, 0.015, 180.0, 0.0, gyaw])
    return C.JawInputs(F_o, oft, np.array([0.003, 0.0, -0.005]), 0, 0.12, 0.08, centre=-0.01)


@SETTINGS
@given(yaw, yaw, st.lists(mm, min_size=10, max_size=10), st.lists(deg, min_size=3, max_size=3),
       st.booleans(), seeds)
def test_jaws_bound_sound_and_tight(fyaw, gyaw, hm, hd, angles, seed):
    x = _jaws_inputs(fyaw, gyaw)
    s = _box(V.GRIPPER + V.HELD + V.FIXTURE, hm, hd, angles)
    check = C.jaws_check(s, x)
    y = C.jaws_samples(s.sample(N, np.random.default_rng(seed)), s.names, x)
    _assert_sound(check, y)
    if not angles:
        _assert_tight(check, y)


def _mate_inputs(gyaw) -> C.MateInputs:
    hp = from_xyz_rpy_deg([0.0, 0.0, 0.022, 0.0, 0.0, 0.0])
    pt = from_xyz_rpy_deg([0.0, 0.0, 0.01, 0.0, 90.0, gyaw])
    return C.MateInputs(hp, pt, np.array([0.0, 0.0, 0.02]), np.array([0.0, 0.0, -0.002]),
                        np.array([0.0, 0.0, -1.0]), 0.01, 0.00975)


@SETTINGS
@given(yaw, st.lists(mm, min_size=9, max_size=9), st.lists(deg, min_size=3, max_size=3),
       st.booleans(), seeds)
def test_mate_bound_sound(gyaw, hm, hd, angles, seed):
    x = _mate_inputs(gyaw)
    s = _box(V.CLAMPED + V.GRIPPER + V.HELD, hm, hd, angles)
    check = C.mate_check(s, x)
    y = C.mate_samples(s.sample(N, np.random.default_rng(seed)), s.names, x)
    _assert_sound(check, y)
    if not angles:
        # the norm is not linear: its SUP is within the K-gon's 1/cos(pi/K) of the true one
        assert check.bound.hi <= y.max() * 1.05 + 1e-9


# a table with error rows: (set half-widths mm, deg) -> verdict of (11) with eps = 10 mm
VERDICTS = [
    ((1.0, 0.5), "pass"),
    ((4.0, 1.0), "pass"),
    ((6.0, 0.0), "fail"),      # 6 + 6 mm of object and gripper offset > 10 mm
    ((2.0, 20.0), "fail"),     # the turn swings the grasp point out
]


@pytest.mark.parametrize("half, verdict", VERDICTS)
def test_grasp_verdicts(half, verdict):
    tool = from_xyz_rpy_deg([0.03, 0.0, 0.0, 0.0, 0.0, 0.0])   # 30 mm from the turn's axis
    x = C.GraspInputs(tool, np.eye(4), tool[:3, 3], 0.08, 0.06)
    s = _box(V.OBJECT + V.GRIPPER, [half[0]], [half[1]])
    assert C.grasp_check(s, x).verdict == verdict


def test_check_text_names_bound_and_tolerance():
    x = C.GraspInputs(np.eye(4), np.eye(4), np.zeros(3), 0.08, 0.06)
    t = C.grasp_check(_box(V.OBJECT + V.GRIPPER, [1.0], [0.0]), x).text()
    assert t.startswith("grasp (11): y(P_g) in [-2.0000, 2.0000] mm") and t.endswith("pass")
