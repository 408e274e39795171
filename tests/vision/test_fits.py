"""Pure fits of the recognition step: quadrilateral sides, circles, rigid 2-D matches, marks."""

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from iras.vision.features import polygon_corners, triangle_handedness
from iras.vision.recognize import _rigid2d, fit_circle, fit_quad


def _rect_contour(cx, cy, a, b, th, step=0.5):
    """Return a dense, pixel-rounded closed contour of a rotated rectangle."""
    corners = np.array([[-a, -b], [a, -b], [a, b], [-a, b]])
    R = np.array([[math.cos(th), -math.sin(th)], [math.sin(th), math.cos(th)]])
    corners = corners @ R.T + (cx, cy)
    pts = []
    for k in range(4):
        p, q = corners[k], corners[(k + 1) % 4]
        n = int(np.linalg.norm(q - p) / step)
        pts += [p + (q - p) * t / n for t in range(n)]
    return np.round(np.array(pts)), corners


@given(st.floats(-math.pi, math.pi), st.floats(60, 100), st.floats(40, 59))
@settings(max_examples=30, deadline=None)
def test_fit_quad_recovers_rectangle_corners(th, a, b):
    # a corner joins edges longer than half the root of the area: true for aspect ratios up to
    # about 3 (the parts' faces are at most 2:1)
    contour, corners = _rect_contour(320, 240, a, b, th)
    approx = polygon_corners(contour, 4 * a * b)
    assert len(approx) == 4
    quad = fit_quad(contour, approx)
    assert quad is not None
    d = min(np.abs(np.roll(quad, k, axis=0) - corners).max() for k in range(4))
    assert d < 0.8                     # pixel rounding of the contour


def test_a_circle_has_no_corners_and_fits():
    t = np.linspace(0, 2 * math.pi, 400, endpoint=False)
    P = np.c_[100 + 30 * np.cos(t), 80 + 30 * np.sin(t)]
    assert len(polygon_corners(np.round(P), math.pi * 900)) == 0
    c, r, res = fit_circle(P)
    assert np.allclose(c, (100, 80)) and math.isclose(r, 30) and res < 1e-9


@given(st.floats(-math.pi, math.pi), st.floats(-1, 1), st.floats(-1, 1))
@settings(max_examples=30, deadline=None)
def test_rigid2d_inverts_a_motion(th, tx, ty):
    A = np.array([[0.0, 0.0], [0.04, 0.0], [0.04, 0.03], [0.0, 0.03]])
    R = np.array([[math.cos(th), -math.sin(th)], [math.sin(th), math.cos(th)]])
    B = A @ R.T + (tx, ty)
    R2, t2 = _rigid2d(A, B)
    assert np.allclose(R2, R, atol=1e-9) and np.allclose(t2, (tx, ty), atol=1e-9)


def test_triangle_handedness_flips_in_a_mirror():
    tri = np.array([[0.0, 0.0], [-5.5, 0.0], [0.0, 4.0]])
    mirror = tri * (1, -1)
    assert triangle_handedness(tri) == -triangle_handedness(mirror)
    # the order of the vertices does not matter
    assert triangle_handedness(tri[[2, 0, 1]]) == triangle_handedness(tri)


class _MmCal:
    """A stand-in calibration: one pixel is one millimetre on every plane."""

    def to_plane_z(self, uv, z):
        uv = np.asarray(uv, dtype=float).reshape(-1, 2)
        return np.c_[uv * 0.001, np.full(len(uv), z)]


def test_concavity_of_one_part_and_of_two():
    from iras.vision.overhead import CONCAVITY_MM, concavity_mm
    rect, _ = _rect_contour(200, 200, 40, 30, 0.3)
    assert concavity_mm(rect, _MmCal(), 0.45) < 2.0
    ell = np.array([[0, 0], [80, 0], [80, 60], [100, 60], [100, 80], [0, 80]], dtype=float)
    assert concavity_mm(ell, _MmCal(), 0.45) > CONCAVITY_MM
