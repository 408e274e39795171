"""Unknown things on the table, from the overhead camera: reported as obstacles, never as parts.

A bright region of the workspace that is in no part's colour (grey things: the clamp and the
robot are outside the search region or out of view with the arm at home) and does not border a
part-coloured region is an obstacle. One image cannot tell its height,
so the obstacle is first assumed to stand no taller than MAX_HEIGHT: its shape is the box around
everything its outline's lines of sight cover between the table top and that height (the visual
hull, so the real object is inside it). Views from the gripper camera then measure it: `refine`
fits an upright prism (footprint and height) to all the outlines. Obstacles the kb already lists
are not reported again.

What the data is:
  SeenObstacle = record: a name, a Box shape (iras.geometry.collision) and its outline's area
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import cv2
import numpy as np

from iras.geometry.collision import Box
from iras.vision import segment as seg
from iras.vision.overhead import calibration_key, off_fixtures

MAX_HEIGHT = 0.40        # m: what an unknown blob is assumed to stand at most
MIN_AREA_MM2 = 150.0     # smaller grey specks are noise
KNOWN_GAP = 0.03         # m: a blob within this of a kb obstacle is that obstacle
HEIGHT_MARGIN = 0.004    # m added to the fitted height (the fit's error: 0-2 mm in 10 tries)
GROW = 0.003             # m added around the fitted footprint (it came out 1-3 mm small)
FIT_STEP = 0.005         # m between the heights first tried by the prism fit
MIN_SLICE_PX = 20        # mm^2: a smaller overlap of the views is no footprint
NEAR = 0.08              # m: grey pieces of the second view this close to the obstacle are it
FIXTURE_GAP = 0.015      # m around each fixture's base plate left out of the search
# the gripper camera's looks at an obstacle: (height above the table, offset beside it), high
# first (a post up to MAX_HEIGHT - 0.07 tall stays whole in view), lower where that is out of
# reach; each in four directions (the fingers hide the image's bottom edge, which way that lies
# depends on the wrist the IK chose)
SURVEY_LOOKS = ((0.60, 0.06), (0.45, 0.08), (0.35, 0.08))


@dataclass(frozen=True)
class SeenObstacle:
    """An obstacle vision found: the box it stands in, its outline's area on the table, its
    overhead outline (pixels) and centre (world x, y), whether a second view narrowed it."""
    name: str
    shape: Box
    area_mm2: float
    contour: np.ndarray | None = None
    centre: tuple[float, float] = (0.0, 0.0)
    refined: bool = False


_ROI: dict[tuple, np.ndarray] = {}


def table_roi(cal: Any, kb: Any, step: int = 4) -> np.ndarray:
    """Return the overhead pixels whose table point is on the table and off every fixture
    (mapped on every `step`-th pixel, one step in from the edge, filled in; cached per
    calibration)."""
    key = (calibration_key(cal), getattr(kb, "digest", ""), step)
    if key not in _ROI:
        _ROI.clear()
        _ROI[key] = _table_roi(cal, kb, step)
    return _ROI[key]


def _table_roi(cal: Any, kb: Any, step: int) -> np.ndarray:
    w, h = cal.size
    cols, rows = np.meshgrid(np.arange(0, w, step, dtype=float), np.arange(0, h, step, dtype=float))
    P = cal.to_plane_z(np.c_[cols.ravel(), rows.ravel()], kb.table.height)
    t = kb.table
    x, y = P[:, 0], P[:, 1]
    ok = (x >= t.x_range[0]) & (x <= t.x_range[1]) & (y >= t.y_range[0]) & (y <= t.y_range[1])
    ok &= off_fixtures(kb, x, y, FIXTURE_GAP)
    coarse = ok.reshape(cols.shape).astype(np.uint8)
    # one mapped step in from the edge: the fill-in reaches up to a step past the table's edge
    # onto the floor, whose blurred edge (a lens moves it into view) reads as grey obstacles
    coarse = cv2.erode(coarse, np.ones((3, 3), np.uint8))
    return cv2.resize(coarse, (w, h), interpolation=cv2.INTER_NEAREST).astype(bool)


def grey_regions(image: np.ndarray, kb: Any, roi: np.ndarray | None) -> list[np.ndarray]:
    """Return the outlines (pixels) of the bright regions in no part's colour (chromaticity
    does not change with shading: a part's shaded side keeps its colour; 15 seeded throws gave
    no grey region at all without obstacles)."""
    fg, _ = seg.foreground(seg.gray(image), roi)
    lab, _ = seg.colour_labels(image, fg, kb)
    grey = fg & (lab < 0)
    grey = cv2.morphologyEx(grey.astype(np.uint8), cv2.MORPH_OPEN,
                            np.ones((3, 3), np.uint8)).astype(bool)
    out = []
    for comp in seg.components(grey, min_area=12):
        _, contour = seg.fill_outer(comp.mask)
        if contour is not None and len(contour) >= 3:
            out.append(contour)
    return out


def find_obstacles(image: np.ndarray, cal: Any, kb: Any, roi: np.ndarray) -> list[SeenObstacle]:
    """Return the obstacles of an overhead image (arm out of view), largest first, each as its
    visual hull up to MAX_HEIGHT (refine() narrows it with a second view)."""
    z0 = kb.table.height
    out = []
    for contour in grey_regions(image, kb, roi):
        low = cal.to_plane_z(contour, z0)[:, :2]
        area = abs(cv2.contourArea((low * 1000).astype(np.float32)))
        if area < MIN_AREA_MM2:
            continue
        high = cal.to_plane_z(contour, z0 + MAX_HEIGHT)[:, :2]
        shape = _box(np.vstack([low, high]), z0, MAX_HEIGHT, 0.0)
        if any(np.hypot(shape.T[0, 3] - o.x, shape.T[1, 3] - o.y) < KNOWN_GAP + max(shape.half[:2])
               for o in getattr(kb, "obstacles", ())):
            continue
        out.append((area, shape, contour, low))
    out.sort(key=lambda x: -x[0])
    return [SeenObstacle(f"seen_obstacle_{k + 1}", Box(f"seen_obstacle_{k + 1}", b.T, b.half), a,
                         c, tuple(low.mean(axis=0)))
            for k, (a, b, c, low) in enumerate(out)]


def survey_spots(centre, nadir) -> list[tuple[float, float, float]]:
    """Return the (x, y, camera height above the table) of the gripper camera's looks at an
    obstacle centred at `centre`, in order: beyond it (seen from the overhead camera's nadir),
    either side, then from the nadir's side."""
    c, n = np.asarray(centre, dtype=float), np.asarray(nadir, dtype=float)
    u = (c - n) / max(float(np.linalg.norm(c - n)), 1e-9)
    v = np.array([-u[1], u[0]])
    return [(float(x), float(y), h) for h, d in SURVEY_LOOKS
            for x, y in (c + d * u, c + d * v, c - d * v, c - d * u)]


def outline_in_view(ob: SeenObstacle, image: np.ndarray, cal: Any,
                    world_from_camera: np.ndarray, kb: Any,
                    self_mask: np.ndarray | None = None) -> np.ndarray | None:
    """Return the obstacle's outline (pixels, convex) in a gripper image, or None when it is not
    seen whole (cut by the image border or hidden in part by the fingers)."""
    roi = None if self_mask is None else ~self_mask
    z0 = kb.table.height
    # every grey piece near the obstacle (a shaded side can split it)
    near = [r for r in grey_regions(image, kb, roi)
            if np.linalg.norm(cal.to_plane_z(r, z0, world_from_camera)[:, :2].mean(axis=0)
                              - np.asarray(ob.centre)) < NEAR]
    if not near:
        return None
    h, w = image.shape[:2]
    pts = np.vstack(near)
    if pts[:, 0].min() <= 1 or pts[:, 1].min() <= 1 or pts[:, 0].max() >= w - 2 \
            or pts[:, 1].max() >= h - 2:
        return None
    if self_mask is not None:
        hidden = cv2.dilate(self_mask.astype(np.uint8), np.ones((5, 5), np.uint8)).astype(bool)
        ij = np.round(pts).astype(int)
        if hidden[ij[:, 1].clip(0, h - 1), ij[:, 0].clip(0, w - 1)].any():
            return None
    return cv2.convexHull(pts.astype(np.float32))[:, 0, :].astype(float)


def refine(ob: SeenObstacle, over_cal: Any, views: list, kb: Any) -> SeenObstacle:
    """Return the obstacle measured as an upright prism from its overhead outline and the other
    views' outlines ((outline, calibration, world_from_camera) each); with no other view it
    stays as it was (one view cannot tell a height).

    The visual hull of views that all look down ends in a cap above the real top (the lines of
    sight past the top's far edge of one view cross those of another well above it: 30-70 mm
    too tall), so the height is fitted instead: for each candidate height H the footprint is
    where every outline, cast onto the table and onto the plane at H, overlaps (each side of an
    upright prism is exact in one of the two planes for a view on either side); the prism of
    that footprint and height, seen from each camera's centre, casts a silhouette on the table,
    and H is the height whose silhouettes best match the outlines (mean overlap ratio)."""
    if not views:
        return ob
    z0 = kb.table.height
    looks = [(ob.contour, over_cal, None), *views]
    fit = _fit_prism(looks, z0)
    if fit is None:
        return ob
    H, feet = fit
    shape = _box(feet, z0, H + HEIGHT_MARGIN, GROW)
    return SeenObstacle(ob.name, Box(ob.name, shape.T, shape.half), ob.area_mm2, ob.contour,
                        ob.centre, True)


def camera_centre(cal: Any, world_from_camera: np.ndarray | None = None) -> np.ndarray:
    """Return the world point nearest every line of sight of a calibration (least squares)."""
    w, h = cal.size
    uv = np.array([[u, v] for u in np.linspace(0, w - 1, 5) for v in np.linspace(0, h - 1, 5)])
    P1, P2 = cal.line_of_sight(uv)
    if world_from_camera is not None:
        R, t = world_from_camera[:3, :3], world_from_camera[:3, 3]
        P1, P2 = P1 @ R.T + t, P2 @ R.T + t
    d = (P2 - P1) / np.linalg.norm(P2 - P1, axis=1)[:, None]
    M = np.eye(3)[None] - d[:, :, None] * d[:, None, :]
    return np.linalg.solve(M.sum(axis=0), np.einsum("nij,nj->i", M, P1))


def _fit_prism(looks: list, z0: float, res: float = 0.001):
    """Return (height above the table, footprint points) of the upright prism that best
    explains the outlines, or None (coarse steps, then mm steps around the best)."""
    low = [cal.to_plane_z(c, z0, w)[:, :2] for c, cal, w in looks]
    centres = [camera_centre(cal, w) for _, cal, w in looks]
    lo = np.min([p.min(axis=0) for p in low], axis=0) - 0.02
    hi = np.max([p.max(axis=0) for p in low], axis=0) + 0.02
    size = np.ceil((hi - lo) / res).astype(int) + 1
    if size.prod() > 4_000_000:
        return None
    low_masks = [_fill([p], lo, size, res) for p in low]

    def score(H: float):
        acc = np.logical_and.reduce(low_masks + [
            _fill([cal.to_plane_z(c, z0 + H, w)[:, :2]], lo, size, res) for c, cal, w in looks])
        ys, xs = np.nonzero(acc)
        if len(xs) < MIN_SLICE_PX:
            return -1.0, None
        feet = np.c_[xs, ys] * res + lo
        hull = cv2.convexHull(feet.astype(np.float32))[:, 0, :].astype(float)
        ratios = []
        for C, seen in zip(centres, low_masks):
            cast = C[:2] + (hull - C[:2]) * ((C[2] - z0) / (C[2] - z0 - H))
            pred = _fill([cv2.convexHull(np.vstack([hull, cast]).astype(np.float32))[:, 0, :]],
                         lo, size, res)
            ratios.append((pred & seen).sum() / max((pred | seen).sum(), 1))
        return float(np.mean(ratios)), feet

    coarse = np.arange(FIT_STEP, MAX_HEIGHT + 1e-9, FIT_STEP)
    best = coarse[int(np.argmax([score(H)[0] for H in coarse]))]
    fine = [(score(H), H) for H in np.arange(best - FIT_STEP, best + FIT_STEP + 1e-9, res)
            if H > 0]
    (_, feet), H = max(fine, key=lambda f: f[0][0])
    return None if feet is None else (float(H), feet)


def _fill(polys: list[np.ndarray], lo: np.ndarray, size: np.ndarray, res: float) -> np.ndarray:
    m = np.zeros((size[1], size[0]), np.uint8)
    cv2.fillPoly(m, [np.round((p - lo) / res).astype(np.int32).reshape(-1, 1, 2) for p in polys], 1)
    return m.astype(bool)


def _box(pts: np.ndarray, z0: float, height: float, grow: float) -> Box:
    (cx, cy), (w, h), ang = cv2.minAreaRect(pts.astype(np.float32))
    a = np.radians(ang)
    T = np.eye(4)
    T[:2, :2] = [[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]]
    T[:3, 3] = [cx, cy, z0 + height / 2]
    return Box("", T, (w / 2 + grow, h / 2 + grow, height / 2))
