"""PUMA 762 forward and closed-form inverse kinematics (modified DH, Craig), vectorised.

What the data is:
  Q    = NDArray  # (6,) joint vector in radians, or (N, 6)
  Pose = NDArray  # 4x4 world_from_tool (or (N, 4, 4))

Frames: world -> base (robot.base pose) -> shoulder frame 0 (shoulder_height above the base) ->
links 1..6 by modified DH (link i: rot_x(alpha_{i-1}) trans_x(a_{i-1}) rot_z(q_i + offset_i)
trans_z(d_i)) -> flange (flange beyond the wrist centre along z6) -> tool (flange_to_tool further
along z6: the centre between the finger pads; z = approach, y = finger closing axis).

`fk(q)` is world_from_tool, `fk_flange(q)` world_from_flange. `ik(world_from_tool)` returns ALL
joint vectors within limits that reach the pose: the (up to) 8 closed-form branches (shoulder
left/right x elbow up/down x wrist flip), each with every q_i + 2*pi*k inside the joint range
(J4 and J6 span +-266 deg > 360, so a branch may appear up to four times: 32 at most). A singular wrist (q5 = 0)
has a continuum of solutions; the one with q4 = 0 (plus its 2*pi alternatives) is returned.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from iras.geometry.kbcache import get_kb
from iras.geometry.transforms import inv, rot, trans

_LIMIT_TOL = 1e-9
_FK_TOL = 1e-7


@dataclass(frozen=True)
class IKResult:
    """Outcome of an IK query: ok, the solutions (k, 6) and a reason when not ok."""
    ok: bool
    solutions: np.ndarray = field(default_factory=lambda: np.zeros((0, 6)))
    reason: str = ""


def _dh(alpha: np.ndarray, a: np.ndarray, theta: np.ndarray, d: np.ndarray) -> np.ndarray:
    """Return modified-DH link transforms, broadcasting over theta (..., 4, 4)."""
    ct, st = np.cos(theta), np.sin(theta)
    ca, sa = np.cos(alpha), np.sin(alpha)
    ca, sa, a, d = (np.broadcast_to(x, theta.shape) for x in (ca, sa, a, d))
    T = np.zeros(theta.shape + (4, 4))
    T[..., 0, 0] = ct
    T[..., 0, 1] = -st
    T[..., 0, 3] = a
    T[..., 1, 0] = st * ca
    T[..., 1, 1] = ct * ca
    T[..., 1, 2] = -sa
    T[..., 1, 3] = -sa * d
    T[..., 2, 0] = st * sa
    T[..., 2, 1] = ct * sa
    T[..., 2, 2] = ca
    T[..., 2, 3] = ca * d
    T[..., 3, 3] = 1.0
    return T


def _atan2(y: np.ndarray, x: np.ndarray) -> np.ndarray:
    return np.arctan2(y, x)


class Puma762:
    """The PUMA 762 with its parallel-jaw gripper, from the kb's robot and gripper records."""

    def __init__(self, kb=None):
        kb = kb or get_kb()
        r, g = kb.robot, kb.gripper
        self.alpha = np.radians(np.array(r.alpha_deg))
        self.a = np.array(r.a, dtype=float)
        self.d = np.array(r.d, dtype=float)
        self.offset = np.radians(np.array(r.theta_offset_deg))
        self.lower = np.array(r.lower, dtype=float)
        self.upper = np.array(r.upper, dtype=float)
        self.flange = float(r.flange)
        self.flange_to_tool = float(g.flange_to_tool)
        bx, by, bz, yaw = r.base
        self.world_from_base = trans(bx, by, bz) @ rot("z", math.radians(yaw))
        self.base_from_shoulder = trans(0, 0, r.shoulder_height)
        self.world_from_shoulder = self.world_from_base @ self.base_from_shoulder
        self.shoulder_from_world = inv(self.world_from_shoulder)
        self.six_from_flange = trans(0, 0, self.flange)
        self.flange_from_tool = trans(0, 0, self.flange_to_tool)
        self.six_from_tool = self.six_from_flange @ self.flange_from_tool
        self.tool_from_six = inv(self.six_from_tool)
        a2, a3, d3, d4 = self.a[2], self.a[3], self.d[2], self.d[3]
        if np.any(self.a[[0, 1, 4, 5]] != 0) or np.any(self.d[[0, 1, 4, 5]] != 0) or \
                not np.allclose(np.degrees(self.alpha), [0, -90, 0, -90, 90, -90]):
            raise ValueError("closed-form IK assumes the PUMA's modified-DH structure")
        self._a2, self._a3, self._d3, self._d4 = a2, a3, d3, d4
        self.reach_max = math.hypot(a2 + math.hypot(a3, d4), d3)
        self.reach_min = math.hypot(abs(a2 - math.hypot(a3, d4)), d3)

    # forward kinematics ------------------------------------------------------------------------
    def link_frames(self, q: np.ndarray) -> np.ndarray:
        """Return world_from_link_i for i = 1..6 as (..., 6, 4, 4)."""
        q = np.asarray(q, dtype=float)
        theta = q + self.offset
        L = _dh(self.alpha, self.a, theta, self.d)            # (..., 6, 4, 4)
        out = np.empty_like(L)
        T = np.broadcast_to(self.world_from_shoulder, q.shape[:-1] + (4, 4))
        for i in range(6):
            T = T @ L[..., i, :, :]
            out[..., i, :, :] = T
        return out

    def fk_six(self, q: np.ndarray) -> np.ndarray:
        """Return world_from_link6 (the wrist-centre frame) for q (6,) or (N, 6)."""
        return self.link_frames(q)[..., 5, :, :]

    def fk_flange(self, q: np.ndarray) -> np.ndarray:
        """Return world_from_flange for q (6,) or (N, 6)."""
        return self.fk_six(q) @ self.six_from_flange

    def fk(self, q: np.ndarray) -> np.ndarray:
        """Return world_from_tool for q (6,) or (N, 6)."""
        return self.fk_six(q) @ self.six_from_tool

    def within_limits(self, q: np.ndarray) -> np.ndarray:
        """Return a boolean mask (...) of joint vectors inside the limits."""
        q = np.asarray(q)
        return np.all((q >= self.lower - _LIMIT_TOL) & (q <= self.upper + _LIMIT_TOL), axis=-1)

    # inverse kinematics ------------------------------------------------------------------------
    def _branches(self, world_from_tool: np.ndarray):
        """Return (Q (N, 8, 6), valid (N, 8), wrist centre in the shoulder frame (N, 3))."""
        P = np.asarray(world_from_tool, dtype=float).reshape(-1, 4, 4)
        s_from_six = self.shoulder_from_world @ P @ self.tool_from_six
        p = s_from_six[:, :3, 3]
        R06 = s_from_six[:, :3, :3]
        a2, a3, d3, d4 = self._a2, self._a3, self._d3, self._d4
        px, py, pz = p[:, 0], p[:, 1], p[:, 2]
        n = len(P)
        r2 = px * px + py * py - d3 * d3
        ok_r = r2 >= -1e-12
        rr = np.sqrt(np.maximum(r2, 0.0))
        K = (px * px + py * py + pz * pz - d3 * d3 - a2 * a2 - a3 * a3 - d4 * d4) / (2 * a2)
        rho = math.hypot(a3, d4)
        ck = K / rho
        ok_k = np.abs(ck) <= 1 + 1e-12
        acK = np.arccos(np.clip(ck, -1, 1))
        gam = math.atan2(d4, a3)
        Q = np.zeros((n, 8, 6))
        valid = np.zeros((n, 8), dtype=bool)
        idx = 0
        for sr in (1.0, -1.0):
            r = sr * rr
            t1 = _atan2(py, px) - _atan2(np.full(n, d3), r)
            for se in (1.0, -1.0):
                t3 = -gam + se * acK
                c3, s3 = np.cos(t3), np.sin(t3)
                X = a2 + a3 * c3 - d4 * s3
                Y = a3 * s3 + d4 * c3
                t2 = _atan2(-pz * X - r * Y, r * X - pz * Y)
                th = np.stack([t1, t2, t3, np.zeros(n), np.zeros(n), np.zeros(n)], axis=1)
                L = _dh(self.alpha[:3], self.a[:3], th[:, :3], self.d[:3])
                R03 = (L[:, 0] @ L[:, 1] @ L[:, 2])[:, :3, :3]
                R36 = np.swapaxes(R03, 1, 2) @ R06
                M = R36 @ rot("x", math.pi / 2)[:3, :3]   # M = Ry(t4) Rz(t5) Ry(t6)
                s5 = np.hypot(M[:, 1, 0], M[:, 1, 2])
                singular = s5 < 1e-12
                for sw in (1.0, -1.0):
                    t5 = _atan2(sw * s5, M[:, 1, 1])
                    t4 = np.where(singular, 0.0, _atan2(sw * M[:, 2, 1], -sw * M[:, 0, 1]))
                    # t6 from the residual Ry(t6) = Rz(t5)^T Ry(t4)^T M: exact even when t4 is
                    # ill-conditioned near the wrist singularity
                    c4, s4, c5, sn5 = np.cos(t4), np.sin(t4), np.cos(t5), np.sin(t5)
                    a00 = c4 * M[:, 0, 0] - s4 * M[:, 2, 0]
                    a02 = c4 * M[:, 0, 2] - s4 * M[:, 2, 2]
                    n00 = c5 * a00 + sn5 * M[:, 1, 0]
                    n02 = c5 * a02 + sn5 * M[:, 1, 2]
                    t6 = _atan2(n02, n00)
                    th = np.stack([t1, t2, t3, t4, t5, t6], axis=1)
                    Q[:, idx] = _wrap(th - self.offset)
                    valid[:, idx] = ok_r & ok_k
                    idx += 1
        return Q, valid, p

    def ik_array(self, world_from_tool: np.ndarray):
        """Return (Q (N, M, 6), mask (N, M)): every solution within limits, vectorised."""
        P = np.asarray(world_from_tool, dtype=float).reshape(-1, 4, 4)
        Q, valid, _ = self._branches(P)
        two_pi = 2 * math.pi
        # lowest representative >= lower (a value within _LIMIT_TOL below a limit keeps itself)
        base = self.lower - _LIMIT_TOL + np.mod(Q - self.lower + _LIMIT_TOL, two_pi)
        alts = []
        for k4 in (0.0, two_pi):
            for k6 in (0.0, two_pi):
                alts.append(base + np.array([0, 0, 0, k4, 0, k6]))
        Qa = np.concatenate(alts, axis=1)                      # (N, 32, 6)
        va = np.concatenate([valid] * 4, axis=1)
        mask = va & self.within_limits(Qa)
        # verify each closed-form branch once by FK (guards the algebra near singularities and
        # the reach limits); its 2 pi alternatives share the same FK
        nb = Q.shape[1]
        live = mask.reshape(len(P), 4, nb).any(axis=1)           # (N, 8)
        if live.any():
            ii, jj = np.nonzero(live)
            T = self.fk(Q[ii, jj])
            err = np.abs(T - P[ii]).reshape(len(ii), -1).max(axis=1)
            bad = np.zeros_like(live)
            bad[ii, jj] = err > _FK_TOL
            mask &= ~np.tile(bad, (1, 4))
        return Qa, mask

    def ik_many(self, poses: np.ndarray) -> list[np.ndarray]:
        """Return, per pose of (N, 4, 4), the (k, 6) array of its IK solutions within limits."""
        Qa, mask = self.ik_array(poses)
        return [_dedupe(Qa[i][mask[i]]) for i in range(len(Qa))]

    def ik(self, world_from_tool: np.ndarray) -> list[np.ndarray]:
        """Return every joint vector within limits whose tool pose is world_from_tool."""
        return list(self.ik_many(np.asarray(world_from_tool)[None])[0])

    def solve(self, world_from_tool: np.ndarray) -> IKResult:
        """Return an IKResult: the solutions, or why there are none."""
        P = np.asarray(world_from_tool, dtype=float)
        Qa, mask = self.ik_array(P[None])
        sols = _dedupe(Qa[0][mask[0]])
        if len(sols):
            return IKResult(True, sols)
        return IKResult(False, sols, self._why(P))

    def _why(self, P: np.ndarray) -> str:
        Q, valid, p = self._branches(P[None])
        wc = p[0]
        dist = float(np.linalg.norm(wc))
        if not valid[0].any():
            return (f"out of reach: wrist centre {dist:.3f} m from shoulder "
                    f"(reach {self.reach_min:.3f}-{self.reach_max:.3f} m)")
        best, worst = None, None
        for k in range(8):
            b = self.lower - _LIMIT_TOL + np.mod(Q[0, k] - self.lower + _LIMIT_TOL, 2 * math.pi)
            qs = [b + np.array([0, 0, 0, k4, 0, k6]) for k4 in (0, 2 * math.pi)
                  for k6 in (0, 2 * math.pi)]
            for q in qs:
                over = [i for i in range(6) if not (self.lower[i] - _LIMIT_TOL <= q[i]
                                                    <= self.upper[i] + _LIMIT_TOL)]
                if best is None or len(over) < len(best):
                    best, worst = over, q
        assert best is not None and worst is not None
        names = ", ".join(f"joint {i + 1} ({math.degrees(worst[i]):.1f} deg)" for i in best)
        return f"beyond joint limits in every configuration: best has {names}"


def _wrap(x: np.ndarray) -> np.ndarray:
    return (x + math.pi) % (2 * math.pi) - math.pi


def _dedupe(Q: np.ndarray, tol: float = 1e-9) -> np.ndarray:
    """Drop repeated joint vectors (sorted lexicographically for determinism)."""
    if len(Q) <= 1:
        return Q
    Q = Q[np.lexsort(Q.T[::-1])]
    keep = [0]
    for i in range(1, len(Q)):
        if np.abs(Q[i] - Q[keep]).max(axis=1).min() > tol:
            keep.append(i)
    return Q[keep]
