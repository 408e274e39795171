"""Symbolic expressions in the uncertainty variables, and their SUP/INF bounds (Sec. VIII).

The paper's checks are of the forms C < E and E < C, E a symbolic expression in the uncertainty
variables; "it is only necessary to find the lower and upper bounds on the expression, subject to
a set of constraints" (a SUP/INF procedure, Bledsoe and Shostak). Here an expression is kept as a
Form: a linear part over the variables plus an interval remainder that soundly encloses the rest
(affine arithmetic). The linear part is bounded exactly by two linear programs over the set's
intervals and linear constraints (scipy.optimize.linprog); the remainder is added as an interval.
So the bounds are exact when the expression is linear (no angle uncertainty) and sound always.

Trigonometric terms: sin t = t + (sin t - t), cos t = 1 + (cos t - 1); the parenthesised parts
are enclosed over t's interval (both are monotone or even on the small ranges used, and the
enclosure is computed exactly for any interval). A product of two Forms (Algebra.mul, over the
variables' box) keeps the linear parts about the midpoints of their ranges and encloses the cross
term (F - cF)(G - cG) as an interval.

What the data is:
  Interval = tuple[float, float]   # lo <= hi, closed
  Form.coef = NDArray              # one coefficient per variable of the UncertainSet, in order
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

Interval = tuple[float, float]

# outward rounding of every computed bound, so float error cannot make a bound unsound
_PAD = 1e-12


def imul(a: Interval, b: Interval) -> Interval:
    """Return the interval product."""
    p = (a[0] * b[0], a[0] * b[1], a[1] * b[0], a[1] * b[1])
    return (min(p), max(p))


def iadd(a: Interval, b: Interval) -> Interval:
    """Return the interval sum."""
    return (a[0] + b[0], a[1] + b[1])


def _contains_point(lo: float, hi: float, period: float, phase: float) -> bool:
    """True when some phase + k*period lies in [lo, hi]."""
    k = math.ceil((lo - phase) / period)
    return phase + k * period <= hi


def cos_range(lo: float, hi: float) -> Interval:
    """Return the exact range of cos over [lo, hi]."""
    vals = [math.cos(lo), math.cos(hi)]
    top = 1.0 if _contains_point(lo, hi, 2 * math.pi, 0.0) else max(vals)
    bot = -1.0 if _contains_point(lo, hi, 2 * math.pi, math.pi) else min(vals)
    return (bot, top)


def sin_range(lo: float, hi: float) -> Interval:
    """Return the exact range of sin over [lo, hi]."""
    return cos_range(lo - math.pi / 2, hi - math.pi / 2)


@dataclass(frozen=True)
class Form:
    """A linear form over the variables plus an interval remainder: coef.x + const + [rem]."""

    coef: np.ndarray
    const: float = 0.0
    rem: Interval = (0.0, 0.0)

    # -- building -----------------------------------------------------------------------------
    @staticmethod
    def constant(n: int, c: float) -> Form:
        return Form(np.zeros(n), float(c))

    @staticmethod
    def variable(n: int, i: int) -> Form:
        c = np.zeros(n)
        c[i] = 1.0
        return Form(c)

    @property
    def n(self) -> int:
        return len(self.coef)

    def __add__(self, o: Form | float) -> Form:
        if not isinstance(o, Form):
            return Form(self.coef, self.const + float(o), self.rem)
        return Form(self.coef + o.coef, self.const + o.const, iadd(self.rem, o.rem))

    __radd__ = __add__

    def __neg__(self) -> Form:
        return Form(-self.coef, -self.const, (-self.rem[1], -self.rem[0]))

    def __sub__(self, o: Form | float) -> Form:
        return self + (-o)

    def __rsub__(self, o: float) -> Form:
        return (-self) + o

    def scale(self, k: float) -> Form:
        """Return k times the form."""
        k = float(k)
        r = (k * self.rem[0], k * self.rem[1])
        return Form(k * self.coef, k * self.const, (min(r), max(r)))

    def __mul__(self, k: float) -> Form:
        return self.scale(k)

    __rmul__ = __mul__

    # -- bounding -----------------------------------------------------------------------------
    def box_range(self, lo: np.ndarray, hi: np.ndarray) -> Interval:
        """Return a sound enclosure over the box lo <= x <= hi (no LP: for intermediate terms)."""
        mid, half = (lo + hi) / 2, (hi - lo) / 2
        c = float(self.coef @ mid) + self.const
        w = float(np.abs(self.coef) @ half)
        return (c - w + self.rem[0] - _PAD, c + w + self.rem[1] + _PAD)


class Algebra:
    """Forms over one box of variables: their products and trigonometric functions."""

    def __init__(self, names: tuple[str, ...], lo: np.ndarray, hi: np.ndarray):
        self.names, self.lo, self.hi = names, np.asarray(lo, float), np.asarray(hi, float)

    def var(self, name: str) -> Form:
        return Form.variable(len(self.names), self.names.index(name))

    def const(self, c: float) -> Form:
        return Form.constant(len(self.names), c)

    def range(self, f: Form) -> Interval:
        return f.box_range(self.lo, self.hi)

    def mul(self, f: Form, g: Form) -> Form:
        """Return an enclosure of f*g: cG*f + cF*g - cF*cG + [(f-cF)(g-cG)]."""
        rf, rg = self.range(f), self.range(g)
        cf, cg = (rf[0] + rf[1]) / 2, (rg[0] + rg[1]) / 2
        cross = imul((rf[0] - cf, rf[1] - cf), (rg[0] - cg, rg[1] - cg))
        out = f.scale(cg) + g.scale(cf) - cf * cg
        return Form(out.coef, out.const, iadd(out.rem, cross))

    def sin(self, t: Form) -> Form:
        """Return an enclosure of sin(t) as t + [sin(t) - t]."""
        a, b = self.range(t)
        # sin(t) - t is non-increasing everywhere (its derivative cos t - 1 <= 0)
        r = (math.sin(b) - b - _PAD, math.sin(a) - a + _PAD)
        return Form(t.coef, t.const, iadd(t.rem, r))

    def cos(self, t: Form) -> Form:
        """Return an enclosure of cos(t) as 1 + [cos(t) - 1]."""
        a, b = self.range(t)
        c = cos_range(a, b)
        return Form(np.zeros(t.n), 1.0, (c[0] - 1.0 - _PAD, c[1] - 1.0 + _PAD))


@dataclass(frozen=True)
class Bound:
    """The lower and upper bound of an expression over an uncertain set, and how found."""

    lo: float
    hi: float
    method: str          # "lp" (exact: linear, no remainder) | "lp+interval"

    @property
    def width(self) -> float:
        return self.hi - self.lo
