"""The uncertainty variables and transforms of eqs. (6)-(10), numeric and symbolic.

  (6)  world_from_object+D = T_Do T_o R_Do R_o : the object displaced by (dx_o, dy_o, dz_o) in the
       world and turned by dt_o about the world Z axis through its own origin (a stable pose);
  (7), (8) T_Do, R_Do : that translation and that rotation;
  (9)  T_Dg : the gripper's tool frame displaced by (dx_g, dy_g, dz_g) and turned by dt_g about its
       own Z (the approach axis), in the tool frame: world_from_tool+D = world_from_tool T_Dg;
  (10) T_Df : the fixture's frame displaced by (dx_f, dy_f) in its own frame and turned by dt_f
       about its Z: world_from_fixture+D = world_from_fixture T_Df, where
       [dx_f dy_f 0] = R_f^-1 dO_f (a world displacement read in the fixture frame).
The held part's uncertainty relative to the gripper (T_D of eqs. (12) and (15)) and the clamped
part's relative to its own ideal frame (T_Do of eq. (14)) have the form of (9): a displacement
and a turn about the frame's Z axis ("delta" below).

Each transform exists twice: numeric, vectorised over N samples (Monte Carlo tests), and
symbolic, over Forms (iras.uncertainty.forms) for the SUP/INF bounds.

What the data is:
  Points = NDArray     # (N, 3): one point per sample
  FVec = list[Form]    # 3 forms: a point whose coordinates are expressions in the variables
"""

from __future__ import annotations

import numpy as np

from iras.uncertainty.forms import Algebra, Form  # noqa: F401  (FVec holds Forms)

OBJECT = ("dx_o", "dy_o", "dz_o", "dt_o")      # eqs. (6)-(8), world frame
GRIPPER = ("dx_g", "dy_g", "dz_g", "dt_g")     # eq. (9), tool frame
FIXTURE = ("dx_f", "dy_f", "dt_f")             # eq. (10), fixture frame
HELD = ("dx_h", "dy_h", "dz_h", "dt_h")        # T_D of (12), (15): the part in the tool frame
CLAMPED = ("dx_c", "dy_c", "dz_c", "dt_c")     # T_Do of (14): the part in its ideal frame

FVec = list  # of 3 Form


# -- numeric (N samples) ----------------------------------------------------------------------
def rz(t: np.ndarray) -> np.ndarray:
    """Return (N, 3, 3) rotations about Z by the angles t."""
    t = np.asarray(t, dtype=float)
    c, s = np.cos(t), np.sin(t)
    R = np.zeros(t.shape + (3, 3))
    R[..., 0, 0], R[..., 0, 1], R[..., 1, 0], R[..., 1, 1] = c, -s, s, c
    R[..., 2, 2] = 1.0
    return R


def delta(dx, dy, dz, dt) -> np.ndarray:
    """Return the (N, 4, 4) transforms of eq. (9)/(10): Rz(dt) and the translation (dx, dy, dz)."""
    dt = np.asarray(dt, dtype=float)
    T = np.zeros(dt.shape + (4, 4))
    T[..., :3, :3] = rz(dt)
    T[..., 0, 3], T[..., 1, 3], T[..., 2, 3] = dx, dy, dz
    T[..., 3, 3] = 1.0
    return T


def world_from_object_uncertain(world_from_object: np.ndarray, dx, dy, dz, dt) -> np.ndarray:
    """Return eq. (6), T_Do T_o R_Do R_o, for N samples of the object variables."""
    Wo = np.asarray(world_from_object, dtype=float)
    dt = np.asarray(dt, dtype=float)
    T = np.zeros(dt.shape + (4, 4))
    T[..., :3, :3] = rz(dt) @ Wo[:3, :3]
    T[..., :3, 3] = Wo[:3, 3] + np.stack([dx, dy, dz], axis=-1)
    T[..., 3, 3] = 1.0
    return T


def fixture_delta_from_world(world_from_fixture: np.ndarray, dO: np.ndarray) -> np.ndarray:
    """Return [dx_f, dy_f] = R_f^-1 dO_f for world displacements dO (N, 2 or 3)."""
    dO = np.atleast_2d(np.asarray(dO, dtype=float))
    d3 = np.zeros((len(dO), 3))
    d3[:, :dO.shape[1]] = dO
    return (d3 @ np.asarray(world_from_fixture, dtype=float)[:3, :3])[:, :2]


def apply(T: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Return T p for (N, 4, 4) or (4, 4) transforms and a point (3,) or points (N, 3)."""
    p = np.asarray(p, dtype=float)
    return np.einsum("...ij,...j->...i", T[..., :3, :3], p) + T[..., :3, 3]


def inv(T: np.ndarray) -> np.ndarray:
    """Return the inverse of rigid transforms (..., 4, 4)."""
    out = np.zeros_like(T)
    Rt = np.swapaxes(T[..., :3, :3], -1, -2)
    out[..., :3, :3] = Rt
    out[..., :3, 3] = -np.einsum("...ij,...j->...i", Rt, T[..., :3, 3])
    out[..., 3, 3] = 1.0
    return out


# -- symbolic (Forms) -------------------------------------------------------------------------
def fconst(alg: Algebra, p) -> FVec:
    """Return a constant point as forms."""
    return [alg.const(float(x)) for x in p]


def fapply(T: np.ndarray, v: FVec) -> FVec:
    """Return T v for a constant 4x4 transform and a symbolic point."""
    T = np.asarray(T, dtype=float)
    return [sum((v[j] * float(T[i, j]) for j in range(3)), v[0] * 0.0) + float(T[i, 3])
            for i in range(3)]


def frotate(R: np.ndarray, v: FVec) -> FVec:
    """Return R v for a constant 3x3 rotation and a symbolic vector (no translation)."""
    R = np.asarray(R, dtype=float)
    return [sum((v[j] * float(R[i, j]) for j in range(3)), v[0] * 0.0) for i in range(3)]


def fdelta(alg: Algebra, names: tuple[str, ...], v: FVec) -> FVec:
    """Return T_D v for the delta transform (9) over the variables `names` (dx, dy, [dz,] dt)."""
    dx, dy = alg.var(names[0]), alg.var(names[1])
    dz = alg.var(names[2]) if len(names) == 4 else alg.const(0.0)
    t = alg.var(names[-1])
    c, s = alg.cos(t), alg.sin(t)
    return [alg.mul(c, v[0]) - alg.mul(s, v[1]) + dx,
            alg.mul(s, v[0]) + alg.mul(c, v[1]) + dy,
            v[2] + dz]


def fdelta_inv(alg: Algebra, names: tuple[str, ...], v: FVec) -> FVec:
    """Return T_D^-1 v = Rz(-dt) (v - d) for the delta transform over `names`."""
    dx, dy = alg.var(names[0]), alg.var(names[1])
    dz = alg.var(names[2]) if len(names) == 4 else alg.const(0.0)
    t = alg.var(names[-1])
    c, s = alg.cos(t), alg.sin(t)
    a, b = v[0] - dx, v[1] - dy
    return [alg.mul(c, a) + alg.mul(s, b), alg.mul(c, b) - alg.mul(s, a), v[2] - dz]


def fobject(alg: Algebra, world_from_object: np.ndarray, p_object, names=OBJECT) -> FVec:
    """Return eq. (6) applied to a point of the object: p_o + d + Rz(dt) R_o p."""
    Wo = np.asarray(world_from_object, dtype=float)
    q = fconst(alg, Wo[:3, :3] @ np.asarray(p_object, dtype=float))
    turned = fdelta(alg, names, q)     # Rz(dt) R_o p + (dx, dy, dz): R_Do R_o then T_Do
    return [turned[i] + float(Wo[i, 3]) for i in range(3)]    # and T_o
