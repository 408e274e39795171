"""Sec. V fixture solver: -eta_i = R xi_i, agreement with scipy's two-vector alignment and the
closed form, clear errors for degenerate contacts, and the block's pose in the clamp."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from iras.geometry.fixture import (
    FixtureSolveError,
    fixture_pose,
    solve_rotation,
    solve_rotation_detail,
    solve_trig,
)

unit = st.tuples(st.floats(-1, 1), st.floats(-1, 1), st.floats(-1, 1)).filter(
    lambda v: 0.2 < np.linalg.norm(v) <= 1.0).map(lambda v: np.array(v) / np.linalg.norm(v))
quat = st.tuples(*[st.floats(-1, 1)] * 4).filter(lambda q: np.linalg.norm(q) > 0.2)


@settings(derandomize=True, max_examples=300, deadline=None)
@given(quat, unit, unit)
def test_solver_opposes_normals_and_matches_align_vectors(q, xi1, xi2):
    if np.linalg.norm(np.cross(xi1, xi2)) < 0.05:
        return  # parallel object normals are an error row below
    R_true = Rotation.from_quat(q).as_matrix()
    eta1, eta2 = -(R_true @ xi1), -(R_true @ xi2)
    R = solve_rotation(eta1, eta2, xi1, xi2)
    assert np.abs(R @ xi1 + eta1).max() < 1e-9
    assert np.abs(R @ xi2 + eta2).max() < 1e-9
    assert abs(np.linalg.det(R) - 1) < 1e-9
    ref, _ = Rotation.align_vectors(np.array([-eta1, -eta2]), np.array([xi1, xi2]),
                                    weights=[1e6, 1.0])
    assert np.abs(ref.as_matrix() - R).max() < 1e-7


@settings(derandomize=True, max_examples=300, deadline=None)
@given(st.floats(-5, 5), st.floats(-5, 5), st.floats(-5, 5))
def test_brent_roots_match_closed_form(a, b, c):
    rho = math.hypot(a, b)
    if rho < 1e-9 or abs(abs(c) - rho) < 1e-6:
        return
    if abs(c) > rho:
        with pytest.raises(FixtureSolveError) as ei:
            solve_trig(a, b, c)
        assert ei.value.reason == "no_root"
        return
    r = solve_trig(a, b, c)
    assert len(r.roots) == 2 and not r.tangent
    for t in r.roots:
        assert abs(a * math.cos(t) + b * math.sin(t) + c) < 1e-9 * max(1.0, rho)
        # each Brent root is one of the closed-form roots phi +- acos(-c / rho) (mod 2 pi)
        d = min(abs((t - t_cf + math.pi) % (2 * math.pi) - math.pi) for t_cf in r.closed_form)
        assert d < 1e-8


def test_tangent_double_root_is_returned():
    r = solve_trig(1.0, 0.0, -1.0)   # cos t = 1: double root at 0
    assert r.tangent and r.roots == (0.0,)
    r = solve_trig(0.0, 2.0, 2.0)    # sin t = -1: double root at 3 pi / 2
    assert r.tangent and abs(r.roots[0] - 1.5 * math.pi) < 1e-12


def test_solution_reports_roots():
    sol = solve_rotation_detail([0, 0, 1], [-1, 0, 0], [0, 0, -1], [1, 0, 0])
    assert len(sol.step1_candidates) == 2 and sol.step1_index == 0
    assert len(sol.beta_candidates) in (1, 2) and 0 <= sol.beta_index < len(sol.beta_candidates)
    assert np.allclose(sol.R, np.eye(3))


def test_xi_along_x_falls_back_to_z_axis():
    # xi1 along x: a rotation about x cannot change its y component (a = b = 0)
    sol = solve_rotation_detail([0, 0, 1], [1, 0, 0], [1, 0, 0], [0, 1, 0])
    assert sol.step1_axis == "z"
    assert any("axis x degenerate" in n for n in sol.notes)
    assert np.allclose(sol.R @ [1, 0, 0], [0, 0, -1])
    assert np.allclose(sol.R @ [0, 1, 0], [-1, 0, 0])


@pytest.mark.parametrize("eta1,eta2,xi1,xi2,reason", [
    ([0, 0, 1], [0, 0, -1], [0, 0, -1], [1, 0, 0], "parallel"),          # fixture faces parallel
    ([0, 0, 1], [0, 0, 1], [0, 0, -1], [0, 0, -1], "parallel"),            # coplanar pairs
    ([0, 0, 1], [-1, 0, 0], [0, 0, -1], [0, 0, 1], "parallel"),            # object faces opposite
    ([0, 0, 1], [-1, 0, 0], [0, 0, -1], [0.6, 0, -0.8], "inconsistent"),   # 90 vs 143 degrees
    ([0, 0, 0], [-1, 0, 0], [0, 0, -1], [1, 0, 0], "degenerate"),          # zero normal
])
def test_degenerate_contacts_raise_clear_errors(eta1, eta2, xi1, xi2, reason):
    with pytest.raises(FixtureSolveError) as ei:
        solve_rotation(eta1, eta2, xi1, xi2)
    assert ei.value.reason == reason
    assert str(ei.value).startswith("fixture pose:")


def test_block_in_clamp():
    fp = fixture_pose(part="block")
    T = fp.fixture_from_object_fixtured
    # f6 (-z) on the seat (z = 0.02), f1 (+x) against the fixed jaw (x = 0.05), hole up
    assert np.allclose(T[:3, :3] @ [0, 0, -1], [0, 0, -1])
    assert np.allclose(T[:3, :3] @ [1, 0, 0], [1, 0, 0])
    assert np.allclose(T[:3, 3], [0.05 - 0.04, 0.0, 0.02 + 0.02])
    gap = fp.fixture_from_object_fixtured[:3, 3] - fp.fixture_from_object_placed[:3, 3]
    assert np.allclose(gap, [0.004, 0, 0])
    assert np.allclose(fp.world_from_object_fixtured,
                       fp.world_from_fixture @ fp.fixture_from_object_fixtured)
    assert abs(fp.jaw_opening - 0.080) < 1e-12
    # any sensed orientation R0 of the object gives the same destination
    R0 = Rotation.from_euler("xyz", [0.3, -1.1, 2.0]).as_matrix()
    T0 = np.eye(4)
    T0[:3, :3] = R0
    fp2 = fixture_pose(part="block", world_from_object_now=T0)
    assert np.allclose(fp2.world_from_object_fixtured, fp.world_from_object_fixtured)


def test_unknown_face_pair():
    with pytest.raises(FixtureSolveError) as ei:
        fixture_pose(contact_face_pairs=[["seat", "f6"], ["fixed_jaw", "side"]], part="block")
    assert ei.value.reason == "unknown_face"
