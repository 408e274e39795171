"""The success conditions of Sec. VI, bounded by SUP/INF: (11) grasp, (13) clamp, (14)/(15) mate.

Each condition is a symbolic expression in the uncertainty variables and a tolerance; a check
bounds the expression over the current uncertain set and passes when the whole bound lies inside
the tolerance (success is then assured for every value the variables can take). Each also has a
numeric twin over N samples of the same variables, through the same transforms, for the tests.

  (11) P_g = (world_from_tool T_Dg)^-1 (world_from_object+D) P_o;  -eps < y(P_g) < eps,
       eps = (w_g - w_o)/2 (gripper opening, contact width); y = the tool's closing axis.
  (13) P_f = T_Df^-1 fixture_from_object object_from_tool T_Dg T_D tool_from_object P_o;
       -eps < axis(P_f) - c < eps, eps = (w_f - w_o)/2 (clamp opening, extent between the
       jaws), c the open jaws' midpoint (the paper's clamp closes symmetrically: c = 0; ours
       pushes the part against a fixed jaw, so the open span is off the frame's origin).
       The paper's (12) has T_D alone; the gripper's own placing error T_Dg is added here (the
       clamp closes where the arm put the part, not where the part sits in the hand).
  (14) |C_h - C_p| < R_h - R_p (+ the capture of the insertion primitive: its retries' or its
       search's reach; 0 gives the paper's), C_h = T_Do C~_h (the clamped holder's uncertainty);
  (15) C_p = holder_from_inserted inserted_from_tool T_Dg T_D tool_from_peg C~_p.
       The distance is taken across the hole's axis (the offset along it is the insertion's
       depth, not a miss); its SUP is bounded over K directions u_k: |v| <= max_k SUP(u_k.v) /
       cos(pi/K) (the K-gon circumscribes the circle), its INF by max(0, max_k INF(u_k.v)).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from iras.uncertainty import variables as V
from iras.uncertainty.forms import Bound
from iras.uncertainty.sets import UncertainSet

DIRECTIONS = 32     # K for the norm's bound: at most 1/cos(pi/32) - 1 = 0.5 % above the SUP


@dataclass(frozen=True)
class Check:
    """One evaluated success condition: its bound, the tolerance, and the verdict."""

    condition: str            # "grasp (11)" | "jaws (13)" | "mate (14)/(15)"
    expression: str
    bound: Bound
    tolerance: tuple[float, float]    # the bound must lie strictly inside (lo, hi)
    variables: tuple[str, ...]

    @property
    def ok(self) -> bool:
        return self.tolerance[0] < self.bound.lo and self.bound.hi < self.tolerance[1]

    @property
    def verdict(self) -> str:
        return "pass" if self.ok else "fail"

    @property
    def margin(self) -> float:
        """How far the bound is inside the tolerance (negative: outside), metres."""
        return min(self.bound.lo - self.tolerance[0], self.tolerance[1] - self.bound.hi)

    def text(self) -> str:
        b, t = self.bound, self.tolerance
        return (f"{self.condition}: {self.expression} in [{1000 * b.lo:.4f}, {1000 * b.hi:.4f}] mm,"
                f" tolerance ({1000 * t[0]:.4f}, {1000 * t[1]:.4f}) mm: {self.verdict}")


@dataclass(frozen=True)
class GraspInputs:
    """What (11) needs: the ideal poses, the grasp point and the two widths."""

    world_from_tool: np.ndarray
    world_from_object: np.ndarray
    p_object: np.ndarray          # the grasp point (tool centre) in the object frame
    gripper_opening: float        # w_g
    contact_width: float          # w_o


@dataclass(frozen=True)
class JawInputs:
    """What (13) needs: the ideal clamped pose, the grasp, the fixture point and the widths."""

    fixture_from_object: np.ndarray
    object_from_tool: np.ndarray
    p_object: np.ndarray          # the fixture point (midway between the jaw contacts)
    axis: int                     # the clamp's closing axis in the fixture frame (0, 1)
    open_span: float          # w_f
    contact_width: float          # w_o
    centre: float = 0.0           # the open jaws' midpoint along the axis, fixture frame


@dataclass(frozen=True)
class MateInputs:
    """What (14)/(15) need: the mated pose, the grasp of the peg, the centres and radii."""

    holder_from_inserted: np.ndarray   # T_h^p: the goal's mate transform
    inserted_from_tool: np.ndarray     # T_p^g: the grasp
    hole_centre: np.ndarray       # C~_h, holder frame
    inserted_centre: np.ndarray        # C~_p, peg frame
    hole_axis: np.ndarray         # the hole's axis in the holder frame
    hole_radius: float
    inserted_radius: float
    capture: float = 0.0          # what the insertion itself absorbs beyond the clearance


# -- (11) -------------------------------------------------------------------------------------
def grasp_expression(alg, x: GraspInputs):
    w = V.fobject(alg, x.world_from_object, x.p_object)
    return V.fdelta_inv(alg, V.GRIPPER, V.fapply(V.inv(x.world_from_tool), w))[1]


def grasp_samples(X: np.ndarray, names: tuple[str, ...], x: GraspInputs) -> np.ndarray:
    o, g = _cols(X, names, V.OBJECT), _cols(X, names, V.GRIPPER)
    W = V.world_from_object_uncertain(x.world_from_object, *o)
    T = np.asarray(x.world_from_tool) @ V.delta(*g)
    return V.apply(V.inv(T), V.apply(W, x.p_object))[:, 1]


def grasp_check(s: UncertainSet, x: GraspInputs) -> Check:
    """Return eq. (11) bounded over s (variables OBJECT and GRIPPER)."""
    eps = (x.gripper_opening - x.contact_width) / 2
    return Check("grasp (11)", "y(P_g)", s.bound(grasp_expression(s.algebra(), x)),
                 (-eps, eps), s.names)


# -- (13) -------------------------------------------------------------------------------------
def jaws_expression(alg, x: JawInputs):
    v = V.fapply(V.inv(x.object_from_tool), V.fconst(alg, x.p_object))
    v = V.fdelta(alg, V.GRIPPER, V.fdelta(alg, V.HELD, v))
    v = V.fapply(np.asarray(x.fixture_from_object) @ x.object_from_tool, v)
    return V.fdelta_inv(alg, V.FIXTURE, v)[x.axis] - x.centre


def jaws_samples(X: np.ndarray, names: tuple[str, ...], x: JawInputs) -> np.ndarray:
    g, h, f = (_cols(X, names, k) for k in (V.GRIPPER, V.HELD, V.FIXTURE))
    T = (V.inv(V.delta(f[0], f[1], 0.0 * f[2], f[2])) @ np.asarray(x.fixture_from_object)
         @ x.object_from_tool @ V.delta(*g) @ V.delta(*h) @ V.inv(np.asarray(x.object_from_tool)))
    return V.apply(T, x.p_object)[:, x.axis] - x.centre


def jaws_check(s: UncertainSet, x: JawInputs) -> Check:
    """Return eq. (13) bounded over s (variables GRIPPER, HELD and FIXTURE)."""
    eps = (x.open_span - x.contact_width) / 2
    return Check("jaws (13)", f"{'xyz'[x.axis]}(P_f) - c",
                 s.bound(jaws_expression(s.algebra(), x)), (-eps, eps), s.names)


# -- (14)/(15) --------------------------------------------------------------------------------
def across(axis: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Return two unit vectors spanning the plane across `axis`."""
    a = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    e1 = np.cross(a, [1.0, 0.0, 0.0] if abs(a[0]) < 0.9 else [0.0, 1.0, 0.0])
    e1 /= np.linalg.norm(e1)
    return e1, np.cross(a, e1)


def mate_offset(alg, x: MateInputs):
    """Return C_p - C_h as forms (holder frame)."""
    ch = V.fdelta(alg, V.CLAMPED, V.fconst(alg, x.hole_centre))
    v = V.fapply(V.inv(x.inserted_from_tool), V.fconst(alg, x.inserted_centre))
    v = V.fdelta(alg, V.GRIPPER, V.fdelta(alg, V.HELD, v))
    cp = V.fapply(np.asarray(x.holder_from_inserted) @ x.inserted_from_tool, v)
    return [cp[i] - ch[i] for i in range(3)]


def mate_samples(X: np.ndarray, names: tuple[str, ...], x: MateInputs) -> np.ndarray:
    c, g, h = (_cols(X, names, k) for k in (V.CLAMPED, V.GRIPPER, V.HELD))
    ch = V.apply(V.delta(*c), x.hole_centre)
    T = (np.asarray(x.holder_from_inserted) @ x.inserted_from_tool @ V.delta(*g) @ V.delta(*h)
         @ V.inv(np.asarray(x.inserted_from_tool)))
    d = V.apply(T, x.inserted_centre) - ch
    e1, e2 = across(x.hole_axis)
    return np.hypot(d @ e1, d @ e2)


def mate_check(s: UncertainSet, x: MateInputs, k: int = DIRECTIONS) -> Check:
    """Return eqs. (14)/(15) bounded over s (variables CLAMPED, GRIPPER and HELD)."""
    alg = s.algebra()
    d = mate_offset(alg, x)
    e1, e2 = across(x.hole_axis)
    us = [math.cos(2 * math.pi * i / k) * e1 + math.sin(2 * math.pi * i / k) * e2
          for i in range(k)]
    bs = s.bounds([d[0] * float(u[0]) + d[1] * float(u[1]) + d[2] * float(u[2]) for u in us])
    his, los = [b.hi for b in bs], [b.lo for b in bs]
    hi = max(max(his), 0.0) / math.cos(math.pi / k)
    bound = Bound(max(0.0, max(los)), hi, f"lp+interval, {k} directions")
    # R_h - R_p, plus what the insertion primitive covers itself (its retries or its search):
    # a distance is >= 0 > -tol, so the tolerance is one-sided
    tol = x.hole_radius - x.inserted_radius + x.capture
    return Check("mate (14)/(15)", "|C_h - C_p| across the axis", bound, (-tol, tol), s.names)


def _cols(X: np.ndarray, names: tuple[str, ...], which: tuple[str, ...]) -> list[np.ndarray]:
    return [X[:, names.index(v)] for v in which]
