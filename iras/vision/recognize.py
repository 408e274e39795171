"""Stable pose class and pose of a part from one gripper image (Sec. IX, Fig. 16(c)).

Classification: the minimum (normalised) least-squares distance between the measured features
and each class's exemplar (the average over a training session). Pose, per class shape:
  rect  (block)  the top-face outline's four sides fitted by least squares and intersected; the
                 corners, mapped through the calibration at the top face's height, are matched to
                 the model outline; the mark picks which corner is which (no 180 deg ambiguity).
  disc  (peg up/down)  a circle fitted to the top face's outline at its height; the yaw (a
                 symmetry) from the mark.
  side  (peg lying)  the two limb lines at the axis height give the axis and the yaw (modulo the
                 half turn), the two ends at the top height give the position along it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import cv2
import numpy as np

from iras.vision.features import Observation
from iras.vision.models import ClassModel, world_from_object


@dataclass(frozen=True)
class Exemplars:
    """The average feature vector of each class and the features' normalisation scales."""
    means: dict[str, np.ndarray]
    scales: np.ndarray
    spread: dict[str, float]         # largest normalised distance of a training sample to its class
    fit_mm: dict[str, float] = field(default_factory=dict)   # mean outline fit residual in training
    footprints: dict[str, dict] = field(default_factory=dict)  # overhead {quantity: [mean, std]}

    def classify(self, v: np.ndarray, classes: list[str] | None = None) -> list[tuple[float, str]]:
        """Return (distance, class) pairs sorted by the normalised squared distance."""
        names = classes if classes is not None else sorted(self.means)
        out = [(float(np.sum(((v - self.means[c]) / self.scales) ** 2)), c)
               for c in names if c in self.means]
        return sorted(out)


@dataclass(frozen=True)
class Recognition:
    ok: bool
    reason: str = ""
    stable_class: str = ""
    world_from_object: np.ndarray | None = None
    yaw: float = 0.0
    distance: float = math.inf             # to the chosen exemplar
    margin: float = 0.0                    # next-best distance minus the chosen one
    fit_mm: float = math.inf               # outline fit residual, mm
    extra: dict[str, Any] = field(default_factory=dict)   # geometry for annotations


def _line_intersect(l1: np.ndarray, l2: np.ndarray) -> np.ndarray:
    """Intersect two lines given as (vx, vy, x0, y0)."""
    d1, p1 = l1[:2], l1[2:]
    d2, p2 = l2[:2], l2[2:]
    A = np.array([d1, -d2]).T
    s = np.linalg.solve(A, p2 - p1)
    return p1 + s[0] * d1


def fit_quad(contour: np.ndarray, corners: np.ndarray, trim: float = 4.0) -> np.ndarray | None:
    """Refine a quadrilateral: fit a line to each side's contour points, intersect neighbours."""
    if len(corners) != 4:
        return None
    lines = []
    for k in range(4):
        a, b = corners[k], corners[(k + 1) % 4]
        d = b - a
        L = np.linalg.norm(d)
        if L < 3 * trim:
            return None
        u = d / L
        n = np.array([-u[1], u[0]])
        rel = contour - a
        t, off = rel @ u, rel @ n
        sel = (t > trim) & (t < L - trim) & (np.abs(off) < 3.0)
        if sel.sum() < 5:
            return None
        vx, vy, x0, y0 = cv2.fitLine(contour[sel].astype(np.float32), cv2.DIST_L2, 0, 0.01, 0.01).ravel()
        lines.append(np.array([vx, vy, x0, y0], dtype=float))
    try:
        return np.array([_line_intersect(lines[k - 1], lines[k]) for k in range(4)])
    except np.linalg.LinAlgError:
        return None


def _ccw(P: np.ndarray) -> np.ndarray:
    c = P.mean(axis=0)
    return P[np.argsort(np.arctan2(P[:, 1] - c[1], P[:, 0] - c[0]))]


def _rigid2d(A: np.ndarray, B: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Return (R, t) minimising |R A + t - B| (Kabsch in the plane, no reflection)."""
    ca, cb = A.mean(axis=0), B.mean(axis=0)
    H = (A - ca).T @ (B - cb)
    ang = math.atan2(H[0, 1] - H[1, 0], H[0, 0] + H[1, 1])
    R = np.array([[math.cos(ang), -math.sin(ang)], [math.sin(ang), math.cos(ang)]])
    return R, cb - R @ ca


def _to_world(cal: Any, pts: np.ndarray, z: float, wfc: np.ndarray) -> np.ndarray:
    return cal.to_plane_z(np.asarray(pts, float).reshape(-1, 2), z, wfc)[:, :2]


def pose_rect(obs: Observation, m: ClassModel, cal: Any, wfc: np.ndarray, table_z: float) -> Recognition:
    """Pose of a block from its top-face rectangle and mark."""
    quad = fit_quad(obs.top_outline, obs.corners_px) if obs.corners_px is not None else None
    if quad is None:
        # a notch or a missing corner (another part, the view's edge): start from the
        # outline's minimum-area rectangle; the side fits ignore points off its sides
        box = cv2.boxPoints(cv2.minAreaRect(obs.top_outline.astype(np.float32)))
        quad = fit_quad(obs.top_outline, box.astype(float))
    if quad is None:
        return Recognition(False, f"top face of {m.name} is not a clean quadrilateral")
    ztop = table_z + m.top_z
    W = _ccw(_to_world(cal, quad, ztop, wfc))
    O = m.outline
    mark_w = (_to_world(cal, obs.mark_centroid, ztop, wfc)[0]
              if obs.mark_centroid is not None else None)
    mark_m = m.mark.mean(axis=0) if m.mark is not None else None
    best = None
    for k in range(4):
        Wk = np.roll(W, -k, axis=0)
        R, t = _rigid2d(O, Wk)
        res = float(np.sqrt(np.mean(np.sum((O @ R.T + t - Wk) ** 2, axis=1))))
        cost = res
        if mark_w is not None and mark_m is not None:
            cost += float(np.linalg.norm(R @ mark_m + t - mark_w))
        if best is None or cost < best[0]:
            best = (cost, res, R, t)
    _, res, R, t = best
    yaw = math.atan2(R[1, 0], R[0, 0])
    T = world_from_object(m, float(t[0]), float(t[1]), yaw, table_z)
    return Recognition(True, "", m.name, T, yaw, fit_mm=res * 1000,
                       extra={"quad": quad, "centre_w": t})


def fit_circle(P: np.ndarray) -> tuple[np.ndarray, float, float]:
    """Return (centre, radius, rms residual) of the least-squares (Kasa) circle through points."""
    A = np.c_[2 * P, np.ones(len(P))]
    b = np.sum(P ** 2, axis=1)
    sol, *_ = np.linalg.lstsq(A, b, rcond=None)
    c = sol[:2]
    r = math.sqrt(max(sol[2] + c @ c, 0.0))
    res = float(np.sqrt(np.mean((np.linalg.norm(P - c, axis=1) - r) ** 2)))
    return c, r, res


def pose_disc(obs: Observation, m: ClassModel, cal: Any, wfc: np.ndarray, table_z: float) -> Recognition:
    """Pose of a standing peg from its top disc (and the yaw, a symmetry, from the mark)."""
    ztop = table_z + m.top_z
    P = _to_world(cal, obs.top_outline, ztop, wfc)
    c, r, res = fit_circle(P)
    yaw = 0.0
    if obs.mark_centroid is not None and m.mark is not None:
        mw = _to_world(cal, obs.mark_centroid, ztop, wfc)[0] - c
        mm = m.mark.mean(axis=0)
        yaw = math.atan2(mw[1], mw[0]) - math.atan2(mm[1], mm[0])
    T = world_from_object(m, float(c[0]), float(c[1]), yaw, table_z)
    return Recognition(True, "", m.name, T, yaw, fit_mm=res * 1000,
                       extra={"circle_w": (c, r), "radius_mm": r * 1000})


def pose_side(obs: Observation, m: ClassModel, cal: Any, wfc: np.ndarray, table_z: float) -> Recognition:
    """Pose of a peg lying on its side from its silhouette's limbs and ends."""
    r, L = m.radius, m.length
    Pa = _to_world(cal, obs.outline, table_z + r, wfc)          # limbs graze at the axis height
    c0 = Pa.mean(axis=0)
    _, _, Vt = np.linalg.svd(Pa - c0, full_matrices=False)
    d = Vt[0]
    n = np.array([-d[1], d[0]])
    t, off = (Pa - c0) @ d, (Pa - c0) @ n
    mid = np.abs(t) < 0.3 * L
    sides = []
    for sgn in (1, -1):
        sel = mid & (np.sign(off) == sgn)
        if sel.sum() < 10:
            return Recognition(False, "the lying cylinder's sides are not visible")
        Q = Pa[sel]
        q0 = Q.mean(axis=0)
        _, _, V = np.linalg.svd(Q - q0, full_matrices=False)
        dd = V[0] if V[0] @ d > 0 else -V[0]
        sides.append((q0, dd))
    d = sides[0][1] + sides[1][1]
    d /= np.linalg.norm(d)
    n = np.array([-d[1], d[0]])
    centre_lat = 0.5 * (sides[0][0] + sides[1][0])
    width = abs((sides[0][0] - sides[1][0]) @ n)
    # the ends: the silhouette's extreme points along the axis are the top rims (height 2r)
    Pt = _to_world(cal, obs.outline, table_z + 2 * r, wfc)
    ta = (Pt - centre_lat) @ d
    la = (Pt - centre_lat) @ n
    near_axis = np.abs(la) < 0.5 * r
    if near_axis.sum() < 4:
        return Recognition(False, "the lying cylinder's ends are not visible")
    lo, hi = float(ta[near_axis].min()), float(ta[near_axis].max())
    c = centre_lat + 0.5 * (lo + hi) * d
    alpha = math.atan2(d[1], d[0])
    yaw = alpha + math.pi / 2          # R_class maps the axis to -y
    T = world_from_object(m, float(c[0]), float(c[1]), yaw, table_z)
    fit = abs(width - 2 * r) + abs((hi - lo) - L)
    return Recognition(True, "", m.name, T, yaw, fit_mm=fit * 1000,
                       extra={"axis_w": (c, d), "length_mm": (hi - lo) * 1000,
                              "width_mm": width * 1000})


POSE = {"rect": pose_rect, "disc": pose_disc, "side": pose_side}
FIT_SLACK_MM = 1.5          # an outline fitting worse than in training by this is not that class


def measured_radius(rec: Recognition) -> float | None:
    """Return the cylinder radius a disc or side pose measured (m; None for other shapes)."""
    if "radius_mm" in rec.extra:
        return rec.extra["radius_mm"] / 1000.0
    if "width_mm" in rec.extra:
        return rec.extra["width_mm"] / 2000.0
    return None


def size_mismatch(rec: Recognition, m: ClassModel, models: dict[str, ClassModel]) -> str:
    """Return why the measured diameter says another part ('' when it is the part's own): the
    cylinders of the kb seen the same way (disc or side) whose radius is nearer the measured
    one than the part's own. Parts of one colour are told apart by this."""
    r = measured_radius(rec)
    if r is None:
        return ""
    own = abs(r - m.radius)
    for o in sorted(models.values(), key=lambda x: x.name):
        if o.part != m.part and o.shape == m.shape and abs(r - o.radius) < own:
            return (f"measured diameter {2000 * r:.1f} mm is the {o.part}'s "
                    f"({2000 * o.radius:.1f} mm), not the {m.part}'s ({2000 * m.radius:.1f} mm)")
    return ""


def recognise(obs: Observation, models: dict[str, ClassModel], ex: Exemplars, cal: Any,
              wfc: np.ndarray, table_z: float, part: str | None = None) -> Recognition:
    """Classify an observation by the nearest exemplar, then compute that class's pose."""
    if not obs.ok:
        return Recognition(False, obs.reason)
    want = part or obs.part
    classes = [c for c, m in models.items() if m.part == want]
    ranked = ex.classify(obs.vector(), classes)
    if not ranked:
        return Recognition(False, f"no exemplars for part '{want}' (run 'iras vision train')")
    dist, cls = ranked[0]
    margin = ranked[1][0] - dist if len(ranked) > 1 else math.inf
    m = models[cls]
    rec = POSE[m.shape](obs, m, cal, wfc, table_z)
    out = Recognition(rec.ok, rec.reason, cls, rec.world_from_object, rec.yaw, dist, margin,
                      rec.fit_mm, rec.extra)
    wrong = size_mismatch(rec, m, models) if rec.ok else ""
    if wrong:
        return Recognition(False, f"{cls}: {wrong}", cls, rec.world_from_object, rec.yaw, dist,
                           margin, rec.fit_mm, {**rec.extra, "other_part": True})
    if rec.ok and rec.fit_mm > ex.fit_mm.get(cls, 0.0) + FIT_SLACK_MM:
        # the nearest exemplar's outline does not fit: try the others in order (verification)
        for d2, c2 in ranked[1:]:
            r2 = POSE[models[c2].shape](obs, models[c2], cal, wfc, table_z)
            if r2.ok and r2.fit_mm <= ex.fit_mm.get(c2, 0.0) + FIT_SLACK_MM:
                return Recognition(True, f"nearest exemplar {cls} did not fit; {c2} does", c2,
                                   r2.world_from_object, r2.yaw, d2, d2 - dist, r2.fit_mm,
                                   {**r2.extra, "refit": True})
        return Recognition(False, f"{cls}: outline fit {rec.fit_mm:.1f} mm (trained "
                           f"{ex.fit_mm.get(cls, 0.0):.1f} mm): not one whole part",
                           cls, rec.world_from_object, rec.yaw, dist, margin, rec.fit_mm,
                           {**rec.extra, "misfit": True})
    return out
