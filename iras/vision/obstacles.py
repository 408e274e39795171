"""Unknown things on the table, from the overhead camera: reported as obstacles, never as parts.

A bright region of the workspace that is in no part's colour (grey things: the clamp and the
robot are outside the search region or out of view with the arm at home) and does not border a
part-coloured region is an obstacle. One image cannot tell its height,
so the obstacle is assumed to stand no taller than MAX_HEIGHT: its shape is the box around
everything its outline's lines of sight cover between the table top and that height (the visual
hull, so the real object is inside it). Obstacles the kb already lists are not reported again.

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

MAX_HEIGHT = 0.20        # m: what an unknown blob is assumed to stand at most
MIN_AREA_MM2 = 150.0     # smaller grey specks are noise
KNOWN_GAP = 0.03         # m: a blob within this of a kb obstacle is that obstacle
HEIGHT_MARGIN = 0.015    # m added to the visual hull's height
GROW = 0.006             # m added around the visual hull's footprint
SLICE = 0.005            # m between the visual hull's slices
MIN_SLICE_PX = 20        # mm^2: a smaller overlap of the two views is no slice of the obstacle
NEAR = 0.08              # m: grey pieces of the second view this close to the obstacle are it
FIXTURE_GAP = 0.015      # m around each fixture's base plate left out of the search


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
    (mapped on every `step`-th pixel and filled in: ~7 mm at the table's edge; cached)."""
    key = (cal.spec_digest, getattr(kb, "digest", ""), step)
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
    for fx in kb.fixtures.values():
        cx, cy, yaw = fx.pose
        bx, by, _ = fx.base_size
        c, s = np.cos(yaw), np.sin(yaw)
        u = (x - cx) * c + (y - cy) * s
        v = -(x - cx) * s + (y - cy) * c
        ok &= ~((np.abs(u) <= bx / 2 + FIXTURE_GAP) & (np.abs(v) <= by / 2 + FIXTURE_GAP))
    coarse = ok.reshape(cols.shape).astype(np.uint8)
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
    """Return the obstacle narrowed to the visual hull of its overhead outline and the other
    views' outlines ((outline, calibration, world_from_camera) each): the slices, every SLICE up
    from the table, where every view's lines of sight meet; the obstacle stands in the box
    around them. With no other view the obstacle stays as it was."""
    if not views:
        return ob
    z0 = kb.table.height
    feet, top = [], None
    for z in np.arange(z0, z0 + MAX_HEIGHT + 1e-9, SLICE):
        polys = [over_cal.to_plane_z(ob.contour, z)[:, :2]]
        polys += [cal.to_plane_z(o, z, wfc)[:, :2] for o, cal, wfc in views]
        pts = _intersection(polys)
        if pts is None or len(pts) < MIN_SLICE_PX:
            if z > z0 + SLICE:
                break
            continue
        feet.append(pts)
        top = z
    if top is None:
        return ob
    shape = _box(np.vstack(feet), z0, top - z0 + HEIGHT_MARGIN, GROW)
    return SeenObstacle(ob.name, Box(ob.name, shape.T, shape.half), ob.area_mm2, ob.contour,
                        ob.centre, True)


def _intersection(polys: list[np.ndarray], res: float = 0.001) -> np.ndarray | None:
    """Return the points (m) where outlines on the table plane all overlap (a 1 mm grid)."""
    lo = np.min([p.min(axis=0) for p in polys], axis=0) - 2 * res
    hi = np.max([p.max(axis=0) for p in polys], axis=0) + 2 * res
    size = np.ceil((hi - lo) / res).astype(int) + 1
    if size.prod() > 4_000_000:          # outlines a metre and more apart: no overlap to find
        return None
    acc = None
    for p in polys:
        m = np.zeros((size[1], size[0]), np.uint8)
        cv2.fillPoly(m, [np.round((p - lo) / res).astype(np.int32).reshape(-1, 1, 2)], 1)
        acc = m if acc is None else acc & m
    ys, xs = np.nonzero(acc)
    if len(xs) < 3:
        return None
    return np.c_[xs, ys] * res + lo


def _box(pts: np.ndarray, z0: float, height: float, grow: float) -> Box:
    (cx, cy), (w, h), ang = cv2.minAreaRect(pts.astype(np.float32))
    a = np.radians(ang)
    T = np.eye(4)
    T[:2, :2] = [[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]]
    T[:3, 3] = [cx, cy, z0 + height / 2]
    return Box("", T, (w / 2 + grow, h / 2 + grow, height / 2))
