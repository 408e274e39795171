"""How the actions change the uncertainty of the world description (Sec. VI, last paragraph).

The paper withholds its formulas ("their veracity has yet to be established"); docs/uncertainty.md
gives the reasoning for these. Each propagation maps the sets it starts from through the same
transforms as the success conditions and returns a sound hull of the image (iras.uncertainty.sets
.hull: SUP/INF of each new variable, and of the diagonals as linear constraints). What the
mechanics remove (a parallel jaw centres the part between its pads; a flat pad or jaw squares the
part to itself; the table and the seat fix the height) is replaced by a small residual interval
(Mechanics). The functions are named by what happens, never by an action's name:

  sensed     a part is measured where it lies (a part on the table: OBJECT, world frame)
  sensed_in  a part is measured where it is clamped (CLAMPED, its own ideal frame)
  fused_clamped  that measurement met with the set the clamping left (set membership)
  grasped    the fingers close on a part (from the table or from the clamp): HELD, tool frame
  released   a held part is set down on the table: OBJECT again
  clamped    the clamp closes on a held part: CLAMPED
  freed      the clamp opens and leaves the part where it was: OBJECT again, read in the world
  mated      a held peg goes into the clamped holder's hole: CLAMPED of the peg (its own frame)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from iras.uncertainty import variables as V
from iras.uncertainty.conditions import across
from iras.uncertainty.sets import UncertainSet, hull

ALIGNED = 0.999    # |cos| between two Z axes above which a turn about one is a turn about the other


@dataclass(frozen=True)
class Sensing:
    """The half-widths a measurement leaves: position (m) and the turn about Z (rad)."""

    position: float
    angle: float
    height: float | None = None       # None: the same as position


@dataclass(frozen=True)
class Mechanics:
    """The residuals the mechanics leave where they remove an uncertainty (m, rad)."""

    centring: float = 0.0001          # the pads' centring of the part along the closing axis
    squaring: float = math.radians(0.2)   # a pad or jaw squaring the part to itself
    settling: float = 0.0002          # a released part's height on the table
    seating: float = 0.0001           # a clamped part's height on the seat
    jaw: float = 0.0001               # a clamped part against the fixed jaw


def sensing_of(located, default: Sensing) -> Sensing:
    """Return the half-widths a located record reports (iras.vision.located.Located:
    position_bound m, angle_bound rad), or `default` where it reports none (inf or absent)."""
    pos = float(getattr(located, "position_bound", math.inf))
    ang = float(getattr(located, "angle_bound", math.inf))
    return Sensing(pos if math.isfinite(pos) else default.position,
                   ang if math.isfinite(ang) else default.angle, default.height)


def _box(names: tuple[str, ...], half: tuple[float, ...]) -> UncertainSet:
    return UncertainSet.box({v: (-h, h) for v, h in zip(names, half)})


def sensed(s: Sensing) -> UncertainSet:
    """Return the OBJECT set a measurement of a part on the table leaves."""
    h = s.position if s.height is None else s.height
    return _box(V.OBJECT, (s.position, s.position, h, s.angle))


def sensed_in(s: Sensing, world_from_object: np.ndarray) -> UncertainSet:
    """Return the CLAMPED set a measurement of a clamped part leaves: the world box read in
    the part's frame (eq. (10)'s R_f^-1 dO, for the part)."""
    src = sensed(s)
    alg = src.algebra()
    d = V.frotate(np.asarray(world_from_object)[:3, :3].T,
                  [alg.var("dx_o"), alg.var("dy_o"), alg.var("dz_o")])
    forms = dict(zip(V.CLAMPED[:3], d))
    forms["dt_c"] = alg.var("dt_o") * _z_sign(world_from_object[:3, 2], "the part")
    return hull(src, forms, (("dx_c", "dy_c"),))


def fused_clamped(old: UncertainSet, old_pose: np.ndarray, new_pose: np.ndarray,
                  look: UncertainSet) -> UncertainSet:
    """Return the CLAMPED set about `new_pose` (a measurement of the clamped part) that holds the
    truth when it lies in both `old` (about `old_pose`, what the clamping left) and `look` (the
    measurement's, about `new_pose`): old read about the new pose (old_pose T_D = new_pose T_D',
    so T_D' = (old_pose^-1 new_pose)^-1 T_D, linear in the displacement), intersected with look.
    The look alone when the two do not meet, or when the poses differ by more than a turn about
    their Z (the displacement would not keep eq. (9)'s form)."""
    S = V.inv(np.asarray(old_pose, dtype=float)) @ np.asarray(new_pose, dtype=float)
    if abs(float(S[2, 2])) < ALIGNED:
        return look
    alg = old.algebra()
    c = [alg.var(v) for v in V.CLAMPED[:3]]
    d = V.frotate(S[:3, :3].T, [c[i] - float(S[i, 3]) for i in range(3)])
    forms = dict(zip(V.CLAMPED[:3], d))
    forms["dt_c"] = alg.var("dt_c") - math.atan2(S[1, 0], S[0, 0])
    moved = hull(old, forms, (("dx_c", "dy_c"),))
    idx = [look.names.index(v) for v in moved.names]
    lo, hi = np.maximum(moved.lo, look.lo[idx]), np.minimum(moved.hi, look.hi[idx])
    if np.any(lo > hi):
        return look
    A = np.vstack([moved.A, look.A[:, idx]]) if len(look.A) else moved.A
    out = UncertainSet(moved.names, lo, hi, A, np.r_[moved.b, look.b])
    return out if _feasible(out) else look


def _feasible(s: UncertainSet) -> bool:
    """True when the box and the constraints of s have a common point (one LP)."""
    if not len(s.A):
        return True
    from scipy.optimize import linprog

    res = linprog(np.zeros(len(s.names)), A_ub=s.A, b_ub=s.b + 1e-12,
                  bounds=list(zip(s.lo, s.hi)), method="highs")
    return bool(res.status == 0)


def _z_sign(z: np.ndarray, what: str) -> float:
    c = float(np.asarray(z, dtype=float)[2])
    if abs(c) < ALIGNED:
        raise ValueError(f"{what}'s Z axis is not vertical (cos {c:.3f}): a turn about the world Z "
                         "is not a turn about its Z, eq. (9)'s form")
    return 1.0 if c > 0 else -1.0


def grasped(src: UncertainSet, world_point, world_from_tool: np.ndarray,
            m: Mechanics = Mechanics()) -> UncertainSet:
    """Return the HELD set after the fingers close on a part.

    `src` holds the part's variables and GRIPPER; `world_point(alg)` gives the grasp point's
    actual world position as forms (eq. (6) for a part on the table). The point in the actual
    tool frame is P_g of eq. (11); the pads remove its closing-axis (y) offset and the turn about
    the tool Z, to m.centring and m.squaring; its x and z (along the pads) are kept.
    """
    alg = src.algebra()
    pg = V.fdelta_inv(alg, V.GRIPPER, V.fapply(V.inv(world_from_tool), world_point(alg)))
    placed = hull(src, {"dx_h": pg[0], "dz_h": pg[2]}, (("dx_h", "dz_h"),))
    return _with(placed, {"dy_h": (-m.centring, m.centring), "dt_h": (-m.squaring, m.squaring)},
                 V.HELD)


def table_point(world_from_object: np.ndarray, p_object: np.ndarray):
    """The world point of a part on the table (eq. (6)) as forms: for grasped()."""
    return lambda alg: V.fobject(alg, world_from_object, p_object)


def clamped_point(world_from_object: np.ndarray, p_object: np.ndarray):
    """The world point of a clamped part (its ideal pose, then T_Dc) as forms: for grasped()."""
    return lambda alg: V.fapply(world_from_object, V.fdelta(alg, V.CLAMPED, V.fconst(alg, p_object)))


def released(src: UncertainSet, world_from_tool: np.ndarray, tool_from_object: np.ndarray,
             m: Mechanics = Mechanics()) -> UncertainSet:
    """Return the OBJECT set of a part set down on the table from the hand (src: HELD, GRIPPER).

    Its origin is world_from_tool T_Dg T_D tool_from_object 0; the table takes its height (to
    m.settling); its turn about the world Z is the tool's and the hand's turns about the tool Z
    when the tool's Z is vertical; when it is level those turns are tilts the table undoes (to
    m.squaring); a tool between the two is refused (ValueError)."""
    alg = src.algebra()
    o = V.fconst(alg, np.asarray(tool_from_object)[:3, 3])
    p = V.fapply(world_from_tool, V.fdelta(alg, V.GRIPPER, V.fdelta(alg, V.HELD, o)))
    ideal = (np.asarray(world_from_tool) @ tool_from_object)[:3, 3]
    forms = {"dx_o": p[0] - float(ideal[0]), "dy_o": p[1] - float(ideal[1])}
    extra = {"dz_o": (-m.settling, m.settling)}
    z = float(np.asarray(world_from_tool)[2, 2])
    if abs(z) <= 1 - ALIGNED:
        # the tool's Z is level: its turns tilt the part, which the table sets back square
        extra["dt_o"] = (-m.squaring, m.squaring)
    else:
        forms["dt_o"] = (alg.var("dt_g") + alg.var("dt_h")) * _z_sign(
            np.asarray(world_from_tool)[:3, 2], "the tool")
    out = hull(src, forms, (("dx_o", "dy_o"),))
    return _with(out, extra, V.OBJECT)


def clamped(src: UncertainSet, world_from_fixture: np.ndarray, world_from_object: np.ndarray,
            object_from_tool: np.ndarray, axis: int, m: Mechanics = Mechanics()) -> UncertainSet:
    """Return the CLAMPED set of a part the clamp closes on (src: HELD, GRIPPER, FIXTURE).

    The part's origin in the actual fixture frame is T_Df^-1 fixture_from_object object_from_tool
    T_Dg T_D tool_from_object 0 (as in eq. (13)); the jaws take its offset along `axis` (the fixed
    jaw, to m.jaw) and its turn (to m.squaring), the seat its height (m.seating); the offset
    along the jaws is kept. Read back in the part's ideal frame, through the fixture's own
    uncertainty (T_Df), that is the T_Do of eq. (14)."""
    alg = src.algebra()
    Wf, Wo = np.asarray(world_from_fixture), np.asarray(world_from_object)
    F_o = V.inv(Wf) @ Wo
    o = V.fconst(alg, V.inv(np.asarray(object_from_tool))[:3, 3])
    q = V.fdelta_inv(alg, V.FIXTURE, V.fapply(F_o @ object_from_tool,
                                               V.fdelta(alg, V.GRIPPER, V.fdelta(alg, V.HELD, o))))
    along = 1 - axis
    slide = hull(src, {"s_along": q[along] - float(F_o[along, 3])})
    stage = slide.join(_box(("s_jaw", "s_seat", "s_turn"), (m.jaw, m.seating, m.squaring)))
    stage = stage.join(UncertainSet(V.FIXTURE, *_project(src, V.FIXTURE)))
    alg = stage.algebra()
    off = [alg.const(0.0)] * 3
    off[along], off[axis], off[2] = alg.var("s_along"), alg.var("s_jaw"), alg.var("s_seat")
    actual = V.fdelta(alg, V.FIXTURE, [off[i] + float(F_o[i, 3]) for i in range(3)])
    d = V.frotate(F_o[:3, :3].T, [actual[i] - float(F_o[i, 3]) for i in range(3)])
    k = _z_sign(Wo[:3, 2], "the clamped part") * _z_sign(Wf[:3, 2], "the fixture")
    forms = dict(zip(V.CLAMPED[:3], d))
    forms["dt_c"] = (alg.var("dt_f") + alg.var("s_turn")) * k
    return hull(stage, forms, (("dx_c", "dy_c"),))


def freed(src: UncertainSet, world_from_object: np.ndarray) -> UncertainSet:
    """Return the OBJECT set of a part the jaws let go of where it lies (src: its CLAMPED): the
    displacement in its frame read in the world, its turn about its Z a turn about the world Z
    (its Z must be vertical)."""
    alg = src.algebra()
    Wo = np.asarray(world_from_object, dtype=float)
    d = V.frotate(Wo[:3, :3], [alg.var("dx_c"), alg.var("dy_c"), alg.var("dz_c")])
    forms = dict(zip(V.OBJECT[:3], d))
    forms["dt_o"] = alg.var("dt_c") * _z_sign(Wo[:3, 2], "the freed part")
    return hull(src, forms, (("dx_o", "dy_o"),))


def mated(src: UncertainSet, holder_from_inserted: np.ndarray, hole_axis: np.ndarray,
          play: float) -> UncertainSet:
    """Return the CLAMPED set of a part inserted in the holder's hole (src: the holder's CLAMPED).

    The inserted part sits in the actual hole, anywhere across its axis within the radial play
    R_h - R_p (a square of half-width `play` across the axis holds that disc); its pose in the
    holder is T_Do shift holder_from_inserted, read back in its own ideal frame. Its turn about
    its axis is the holder's."""
    e1, e2 = across(hole_axis)
    stage = src.join(UncertainSet.box({"px": (-play, play), "py": (-play, play)}))
    alg = stage.algebra()
    hp = np.asarray(holder_from_inserted)
    px, py = alg.var("px"), alg.var("py")
    at = [px * float(e1[i]) + py * float(e2[i]) + float(hp[i, 3]) for i in range(3)]
    o = V.fdelta(alg, V.CLAMPED, at)
    d = V.frotate(hp[:3, :3].T, [o[i] - float(hp[i, 3]) for i in range(3)])
    forms = dict(zip(V.CLAMPED[:3], d))
    forms["dt_c"] = alg.var("dt_c") * _z_sign(hp[:3, 2], "the inserted part in the holder")
    return hull(stage, forms, (("dx_c", "dy_c"),))


def _project(s: UncertainSet, names: tuple[str, ...]) -> tuple[np.ndarray, np.ndarray]:
    idx = [s.names.index(v) for v in names]
    return s.lo[idx], s.hi[idx]


def _with(s: UncertainSet, extra: dict[str, tuple[float, float]], order: tuple[str, ...]
          ) -> UncertainSet:
    """Return s joined with the boxes `extra`, variables reordered as `order`."""
    full = s.join(UncertainSet.box(extra))
    idx = [full.names.index(v) for v in order]
    A = full.A[:, idx] if len(full.A) else np.zeros((0, len(order)))
    return UncertainSet(order, full.lo[idx], full.hi[idx], A, full.b)
