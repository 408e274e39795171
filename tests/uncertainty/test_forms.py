"""Forms and their enclosures: sin, cos and products hold every value over a dense grid; the
LP bound is exact for linear forms; bad sets are refused with a reason."""

from __future__ import annotations

import math

import numpy as np
import pytest

from iras.uncertainty.forms import cos_range, sin_range
from iras.uncertainty.sets import EmptySet, UncertainSet

# (lo, hi) of t: the enclosures must hold sin and cos over the whole interval
RANGES = [(-0.05, 0.05), (0.5, 1.0), (-1.2, -0.3), (2.0, 4.0), (-3.5, 3.5), (0.0, 0.0)]


@pytest.mark.parametrize("lo, hi", RANGES)
def test_trig_forms_enclose(lo, hi):
    s = UncertainSet.box({"t": (lo, hi), "u": (-0.01, 0.02)})
    alg = s.algebra()
    t = alg.var("t") + alg.var("u")
    grid = np.linspace(lo, hi, 2001)[:, None] + np.linspace(-0.01, 0.02, 31)[None, :]
    for f, fn in ((alg.sin(t), np.sin), (alg.cos(t), np.cos)):
        b = s.bound(f)
        v = fn(grid)
        assert b.lo <= v.min() and v.max() <= b.hi, (lo, hi, b, v.min(), v.max())


@pytest.mark.parametrize("lo, hi", RANGES)
def test_exact_ranges(lo, hi):
    t = np.linspace(lo, hi, 20001)
    for (a, b), v in ((cos_range(lo, hi), np.cos(t)), (sin_range(lo, hi), np.sin(t))):
        assert a <= v.min() + 1e-12 and v.max() <= b + 1e-12
        assert abs(a - v.min()) < 1e-6 and abs(b - v.max()) < 1e-6


def test_product_encloses():
    s = UncertainSet.box({"x": (-1.0, 2.0), "y": (0.5, 3.0)})
    alg = s.algebra()
    f = alg.mul(alg.var("x") * 2 + 1.0, alg.var("y") - alg.var("x"))
    X, Y = np.meshgrid(np.linspace(-1, 2, 301), np.linspace(0.5, 3, 301))
    v = (2 * X + 1) * (Y - X)
    b = s.bound(f)
    assert b.lo <= v.min() and v.max() <= b.hi


def test_lp_is_exact_with_constraints():
    s = UncertainSet.box({"x": (-1.0, 1.0), "y": (-1.0, 1.0)}).with_constraint({"x": 1, "y": 1},
                                                                               0.5)
    alg = s.algebra()
    b = s.bound(alg.var("x") + alg.var("y") * 2)
    assert b.method == "lp"
    assert b.hi == pytest.approx(1.5) and b.lo == pytest.approx(-3.0)


# error rows: sets that cannot be, with what the message says
BAD = [
    (lambda: UncertainSet.box({"x": (1.0, -1.0)}), EmptySet, "lower bound above upper bound for x"),
    (lambda: UncertainSet.box({"x": (0.0, 1.0)}).with_constraint({"x": -1}, -2).bound(
        UncertainSet.box({"x": (0.0, 1.0)}).algebra().var("x")), EmptySet, "admit no point"),
    (lambda: UncertainSet.box({"x": (0.0, 1.0)}).join(UncertainSet.box({"x": (0.0, 1.0)})),
     ValueError, "variables in both sets: x"),
]


@pytest.mark.parametrize("make, error, message", BAD)
def test_bad_sets(make, error, message):
    with pytest.raises(error, match=message):
        make()


def test_sample_stays_inside_and_reaches_corners():
    s = UncertainSet.box({"x": (-1.0, 1.0), "y": (0.0, math.pi)})
    X = s.sample(1000, np.random.default_rng(3))
    assert s.contains(X).all()
    assert (X[:, 0] == 1.0).any() and (X[:, 1] == 0.0).any()


def test_vertex_bound_agrees_with_linprog():
    """The closed form over two-variable groups gives linprog's optimum (three groups, one
    free variable, random objectives)."""
    from scipy.optimize import linprog

    rng = np.random.default_rng(5)
    s = UncertainSet.box({v: (-1.0, 1.0) for v in "abcdefg"})
    for a, c in (("a", "b"), ("c", "d"), ("e", "f")):
        s = s.with_constraint({a: 1, c: 1}, 0.7).with_constraint({a: 1, c: -1}, 0.4)
        s = s.with_constraint({a: -1, c: -1}, 1.2)
    assert s._pieces is not None
    for _ in range(50):
        c = rng.normal(size=7)
        r = linprog(c, A_ub=s.A, b_ub=s.b, bounds=list(zip(s.lo, s.hi)), method="highs")
        assert s._lp(c) == pytest.approx(r.fun, abs=1e-9)
        assert s._lp_many(np.array([c]))[0] == pytest.approx(r.fun, abs=1e-9)
