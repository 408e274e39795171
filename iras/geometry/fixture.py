"""Object pose in a fixture from two contact face pairs (Sec. V, eqs. (1)-(5), Fig. 7-8).

What the data is:
  Vec  = NDArray  # unit 3-vector in the fixture frame
  eta  = fixture face normals, xi = object face normals, both in the fixture frame
  R    = NDArray  # 3x3 with -eta_i = R xi_i (i = 1, 2)

R = R2 R1. R1 = rot(y, beta) R1hat: R1hat rotates xi1 about x (or z) so its y component equals
-eta1's; rot(y, beta) then matches the rest. R2 = R2hat^-1 rot(z, psi) R2hat with R2hat taking
eta1 to +z. Every angle except psi is a root of F(theta) = a cos(theta) + b sin(theta) + c found by
Brent's method (scipy.optimize.brentq) on the two halves of [0, 2 pi) split at the extrema of F;
psi is an inverse tangent (step 3 of the paper's four).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import brentq

from iras.errors import IrasError, KbError
from iras.geometry.assembly import fixturing, fixturings
from iras.geometry.kbcache import get_kb
from iras.geometry.transforms import inv, pose, rot3, trans

_EPS = 1e-12
_PARALLEL = 1e-9
_CONSISTENT = 1e-7


class FixtureSolveError(IrasError):
    """The fixture pose cannot be solved; `reason` is one of the REASONS keys."""

    REASONS = ("parallel", "inconsistent", "degenerate", "no_root", "unknown_face")

    def __init__(self, reason: str, message: str):
        super().__init__(f"fixture pose: {message}")
        self.reason = reason


@dataclass(frozen=True)
class TrigRoots:
    """Roots of a cos t + b sin t + c = 0 in [0, 2 pi): `tangent` marks a double root."""
    roots: tuple[float, ...]
    tangent: bool
    closed_form: tuple[float, ...]      # phi +- acos(-c / rho), for checking Brent


def solve_trig(a: float, b: float, c: float) -> TrigRoots:
    """Return the roots of F(t) = a cos t + b sin t + c in [0, 2 pi) by Brent's method."""
    rho = math.hypot(a, b)
    if rho < _EPS:
        raise FixtureSolveError("degenerate", f"a = b = 0: the rotation cannot change this "
                                              f"component (a={a:.3g}, b={b:.3g})")
    phi = math.atan2(b, a)
    ratio = -c / rho
    two_pi = 2 * math.pi
    if abs(ratio) > 1 + 1e-9:
        raise FixtureSolveError("no_root", f"no bracketing root: |c| = {abs(c):.6g} > "
                                           f"rho = {rho:.6g}")
    if abs(ratio) >= 1 - 1e-12:
        # tangent: F touches zero at an extremum; no sign change to bracket
        t = (phi + (0.0 if ratio > 0 else math.pi)) % two_pi
        return TrigRoots((t,), True, (t,))

    def F(t: float) -> float:
        return a * math.cos(t) + b * math.sin(t) + c

    roots = []
    for lo in (phi, phi + math.pi):   # F is monotonic on each half between the extrema
        hi = lo + math.pi
        roots.append(brentq(F, lo, hi, xtol=1e-15, rtol=4 * np.finfo(float).eps) % two_pi)
    cf = tuple(sorted(((phi + s * math.acos(ratio)) % two_pi) for s in (1.0, -1.0)))
    return TrigRoots(tuple(sorted(roots)), False, cf)


@dataclass(frozen=True)
class FixtureSolution:
    """The rotation R (-eta_i = R xi_i) and how it was found."""
    R: np.ndarray
    step1_axis: str                       # 'x', 'z' or 'zx' (z to clear x, then x)
    step1_candidates: tuple[float, ...]
    step1_index: int
    beta_candidates: tuple[float, ...]    # rot(y, beta) roots; the one matching all of -eta1
    beta_index: int
    psi: float
    tangent: bool = False                 # a step met a double (tangent) root
    notes: tuple[str, ...] = field(default_factory=tuple)


# cyclic relabellings (rotations): _CYCLIC[j] @ v has v[j] as its y component
_CYCLIC = {1: np.eye(3),
           0: np.array([[0.0, 0, 1], [1, 0, 0], [0, 1, 0]]),
           2: np.array([[0.0, 1, 0], [0, 0, 1], [1, 0, 0]])}


def _unit(v, name: str) -> np.ndarray:
    v = np.asarray(v, dtype=float)
    n = np.linalg.norm(v)
    if v.shape != (3,) or n < _EPS:
        raise FixtureSolveError("degenerate", f"{name} is not a non-zero 3-vector")
    return v / n


def _angle_deg(u: np.ndarray, v: np.ndarray) -> float:
    return math.degrees(math.acos(max(-1.0, min(1.0, float(u @ v)))))


def _step1(xi1: np.ndarray, target_y: float) -> tuple[np.ndarray, str, TrigRoots, list[str]]:
    """Rotate xi1 about x (else z) so its y component becomes target_y (R1hat)."""
    notes: list[str] = []
    # about x: (Rx xi)_y = xi_y cos t - xi_z sin t; about z: (Rz xi)_y = xi_y cos t + xi_x sin t
    options = (("x", xi1[1], -xi1[2]), ("z", xi1[1], xi1[0]))
    for ax, a, b in options:
        if math.hypot(a, b) < _EPS:
            notes.append(f"axis {ax} degenerate (a = b = 0)")
            continue
        try:
            r = solve_trig(a, b, -target_y)
        except FixtureSolveError as e:
            notes.append(f"axis {ax}: {e.reason}")
            continue
        return rot3(ax, r.roots[0]), ax, r, notes
    # neither single axis can reach the y component: first rotate about z to clear x (F = 0
    # root), which makes the x rotation's rho = 1 (an extension of the paper's step 1)
    rz = solve_trig(xi1[0], -xi1[1], 0.0)
    Rz = rot3("z", rz.roots[0])
    v = Rz @ xi1
    r = solve_trig(v[1], -v[2], -target_y)
    notes.append("z then x (neither axis alone can match the y component)")
    return rot3("x", r.roots[0]) @ Rz, "zx", r, notes


def _to_z(eta1: np.ndarray) -> np.ndarray:
    """Return R2hat: the rotation about z then x taking eta1 to +z (each angle by Brent)."""
    Rz = np.eye(3)
    if math.hypot(eta1[0], eta1[1]) > _EPS:
        # (Rz eta)_x = eta_x cos t - eta_y sin t = 0
        rz = solve_trig(eta1[0], -eta1[1], 0.0)
        Rz = rot3("z", rz.roots[0])
    u = Rz @ eta1
    if abs(u[1]) < _EPS and u[2] > 0:
        return Rz
    # (Rx u)_y = u_y cos t - u_z sin t = 0; of the two roots take the one giving z = +1
    rx = solve_trig(u[1], -u[2], 0.0)
    for t in rx.roots:
        R = rot3("x", t) @ Rz
        if (R @ eta1)[2] > 0:
            return R
    raise FixtureSolveError("degenerate", "cannot align eta1 with z")  # pragma: no cover


def solve_rotation_detail(eta1, eta2, xi1, xi2) -> FixtureSolution:
    """Return the FixtureSolution with R such that -eta_i = R xi_i (Sec. V)."""
    eta1, eta2 = _unit(eta1, "eta1"), _unit(eta2, "eta2")
    xi1, xi2 = _unit(xi1, "xi1"), _unit(xi2, "xi2")
    if np.linalg.norm(np.cross(eta1, eta2)) < _PARALLEL:
        raise FixtureSolveError("parallel", "fixture face normals are parallel (coplanar or "
                                            "opposite contact faces fix no rotation about them)")
    if np.linalg.norm(np.cross(xi1, xi2)) < _PARALLEL:
        raise FixtureSolveError("parallel", "object face normals are parallel")
    if abs(float(xi1 @ xi2) - float(eta1 @ eta2)) > _CONSISTENT:
        raise FixtureSolveError(
            "inconsistent", f"inconsistent contacts: the object faces are "
            f"{_angle_deg(xi1, xi2):.3f} deg apart but the fixture faces "
            f"{_angle_deg(eta1, eta2):.3f} deg (no bracketing root)")
    # Step 1 matches the y component first, which is ill-conditioned when -eta1 is nearly along
    # y (a tangent root carries no first-order information). Relabel the axes cyclically so the
    # smallest component of -eta1 plays y's role (the identity whenever |eta1_y| is already the
    # smallest, e.g. the seat's eta1 = z); R1 = P^T R1' P.
    j = int(np.argmin(np.abs(eta1) - np.array([0.0, 1e-12, 0.0])))
    P = _CYCLIC[j]
    target = P @ -eta1
    xi1p = P @ xi1
    R1hat, ax, r1, notes = _step1(xi1p, target[1])
    if j != 1:
        notes.append(f"axes relabelled: fixture {'xyz'[j]} plays the role of y")
    v = R1hat @ xi1p
    # rot(y, beta) matches "another of the remaining components": (Ry v)_x = v_x cos b + v_z sin b
    # or (Ry v)_z = v_z cos b - v_x sin b; use the better-conditioned one (|c| / rho smallest:
    # farthest from a tangent root), then take the root that matches the other component too
    if math.hypot(v[0], v[2]) < _EPS:
        betas, bi, tangent = (0.0,), 0, r1.tangent     # v is along y: already equal to target
    else:
        eq_x = (v[0], v[2], -target[0])
        eq_z = (v[2], -v[0], -target[2])
        eq = min((eq_x, eq_z), key=lambda e: abs(e[2]) / math.hypot(e[0], e[1]))
        rb = solve_trig(*eq)
        betas = rb.roots
        errs = [np.linalg.norm(rot3("y", b) @ v - target) for b in betas]
        bi = int(np.argmin(errs))
        tangent = r1.tangent or rb.tangent
    R1 = P.T @ rot3("y", betas[bi]) @ R1hat @ P
    # R2: rotate about eta1 so that R1 xi2 meets -eta2 (eqs. (4)-(5))
    R2hat = _to_z(eta1)
    w = R2hat @ (R1 @ xi2)
    e = R2hat @ (-eta2)
    psi = math.atan2(e[1], e[0]) - math.atan2(w[1], w[0])
    R2 = R2hat.T @ rot3("z", psi) @ R2hat
    R = R2 @ R1
    return FixtureSolution(R, ax, r1.roots, 0, tuple(betas), bi, psi, tangent, tuple(notes))


def solve_rotation(eta1, eta2, xi1, xi2) -> np.ndarray:
    """Return the 3x3 R with -eta_i = R xi_i (fixture frame), or raise FixtureSolveError."""
    return solve_rotation_detail(eta1, eta2, xi1, xi2).R


# ------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class FixturePose:
    """Where the object goes in the fixture: placed (before clamping) and fixtured (after)."""
    part: str
    fixture: str
    contact_face_pairs: tuple[tuple[str, str], ...]
    fixture_from_object_placed: np.ndarray
    fixture_from_object_fixtured: np.ndarray
    world_from_object_placed: np.ndarray       # PTm (the paper's Pos)
    world_from_object_fixtured: np.ndarray     # FTm (the paper's FPos)
    world_from_fixture: np.ndarray
    jaw_opening: float                         # the object's extent between the jaws
    solution: FixtureSolution


def default_fixture(kb) -> str:
    """The fixture meant when none is named: the kb's only fixture, else the one every
    fixturing entry names, else the kb's fixturing entry's (an error when that is not one)."""
    if len(kb.fixtures) == 1:
        return next(iter(kb.fixtures))
    named = {f.fixture for f in fixturings(kb)}
    return named.pop() if len(named) == 1 else fixturing(kb).fixture


def world_from_fixture(kb=None, fixture: str | None = None) -> np.ndarray:
    """Return a fixture's frame in the world (on the table top at its kb pose); with no name,
    the fixture of the kb's fixturing entry."""
    kb = kb or get_kb()
    name = fixture if fixture is not None else default_fixture(kb)
    x, y, yaw = kb.fixture(name).pose
    return trans(x, y, kb.table.height) @ pose(rot3("z", yaw), (0, 0, 0))


def fixture_pose(kb=None, part: str | None = None, fixture: str | None = None,
                 contact_face_pairs=None, world_from_object_now=None) -> FixturePose:
    """Return the FixturePose of `part` in `fixture` for (fixture face, object face) pairs.

    With no part or fixture, the kb's fixturing entry (of the mate's holder) names them. Each
    planar pair fixes the offset along its normal (eta_i . t = e_i + d_i); the third
    translational DOF, along the line where the two fixture planes meet, is set to the jaws'
    centre line (the fixture frame's origin plane). PTm is moved placement_gap off the fixed
    jaw. `world_from_object_now` (the object's sensed pose, R0) is optional: the paper
    expresses the object normals in the fixture frame through it; the result does not depend
    on it.
    """
    kb = kb or get_kb()
    if fixture is not None and fixture not in kb.fixtures:
        raise FixtureSolveError("unknown_face", f"unknown fixture '{fixture}'")
    try:
        rec = fixturing(kb, part, fixture)
    except KbError as exc:
        raise FixtureSolveError("unknown_face", str(exc)) from None
    part, fixture = rec.part, rec.fixture
    fx = kb.fixture(fixture)
    pairs = tuple(tuple(p) for p in (contact_face_pairs or rec.contact_face_pairs))
    if len(pairs) != 2:
        raise FixtureSolveError("degenerate", f"need exactly two contact face pairs, got {len(pairs)}")
    prt = kb.part(part)
    w_from_f = world_from_fixture(kb, fixture)
    R0 = np.eye(3) if world_from_object_now is None else np.asarray(world_from_object_now)[:3, :3]
    f_R_o0 = w_from_f[:3, :3].T @ R0                      # T_f^-1 R_0 (Sec. V)
    etas, xis, offs = [], [], []
    for cf, of in pairs:
        if cf not in fx.faces:
            raise FixtureSolveError("unknown_face", f"unknown fixture face '{cf}'")
        if of not in prt.faces or prt.faces[of].normal == (0.0, 0.0, 0.0):
            raise FixtureSolveError("unknown_face", f"'{of}' is not a planar face of {part}")
        F, O = fx.faces[cf], prt.faces[of]
        etas.append(np.array(F.normal))
        xis.append(f_R_o0 @ np.array(O.normal))
        offs.append(F.offset + O.offset)
    sol = solve_rotation_detail(etas[0], etas[1], xis[0], xis[1])
    R = sol.R @ f_R_o0                                    # fixture_from_object rotation
    u = np.cross(etas[0], etas[1])
    u /= np.linalg.norm(u)
    A = np.vstack([etas[0], etas[1], u])
    t = np.linalg.solve(A, np.array([offs[0], offs[1], 0.0]))
    fixtured = pose(R, t)
    # the fixed jaw is the pair whose fixture face is vertical (the other is the seat, facing
    # up); PTm backs off along it
    gap = rec.placement_gap
    jaw_eta = etas[1] if abs(etas[1][2]) < abs(etas[0][2]) else etas[0]
    placed = pose(R, t + gap * jaw_eta)
    # the object's extent between the jaws (along the jaw normal)
    ext = np.abs(R.T @ jaw_eta) @ np.array(prt.extents) * 2
    return FixturePose(part, fixture, pairs, placed, fixtured, w_from_f @ placed,
                       w_from_f @ fixtured, w_from_f, float(ext), sol)


def object_from_fixture_approach(kb=None, fp: FixturePose | None = None) -> np.ndarray:
    """Return the fixture's approach point (its kb `approach`) in the placed object's frame."""
    kb = kb or get_kb()
    fp = fp or fixture_pose(kb)
    p = np.append(np.array(kb.fixture(fp.fixture).approach), 1.0)
    return (inv(fp.fixture_from_object_placed) @ p)[:3]
