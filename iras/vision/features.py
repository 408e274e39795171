"""The paper's features of a part seen by the gripper camera (Sec. IX), plus the mark's cues.

Segmentation: threshold, components (the part is the component nearest the optical axis, not
touching the border), then the top face by shading. Features: the silhouette's perimeter and area
(pixels), the number of corners of the top-face outline (straight runs of the chain code fitted by
least squares and intersected; a corner joins two long runs), the number of holes near the
centre, and the fiducial mark: which side of the long axis its corner lies on (handedness) and
its area relative to the top face.

What the data is:
  Contour = NDArray  # (N, 2) float pixel coordinates (col, row), closed
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import cv2
import numpy as np

from iras.vision import segment as seg

FEATURES = ("area", "perimeter", "corners", "holes", "handed", "mark_pct")


@dataclass(frozen=True)
class Observation:
    """What one gripper image shows of the part at the centre of the view."""
    ok: bool
    reason: str = ""
    part: str = ""                       # by colour
    purity: float = 0.0                  # fraction of the silhouette in that part's colour
    silhouette: np.ndarray | None = None  # bool mask
    outline: np.ndarray | None = None    # silhouette contour
    top: np.ndarray | None = None        # filled top-face mask
    top_outline: np.ndarray | None = None
    mark: np.ndarray | None = None       # mark contour (pixels)
    mark_centroid: np.ndarray | None = None
    mark_triangle: np.ndarray | None = None  # (3, 2) pixels
    corners_px: np.ndarray | None = None     # polygon of the top outline (pixels)
    hole_centroids: tuple = ()
    values: dict[str, float] = field(default_factory=dict)

    def vector(self) -> np.ndarray:
        return np.array([self.values[k] for k in FEATURES], dtype=float)


def polygon_corners(contour: np.ndarray, area: float) -> np.ndarray:
    """Return the corners of a closed contour: vertices joining two long straight runs."""
    c = contour.reshape(-1, 1, 2).astype(np.float32)
    peri = cv2.arcLength(c, True)
    poly = cv2.approxPolyDP(c, 0.01 * peri, True)[:, 0, :]
    if len(poly) < 3:
        return np.zeros((0, 2))
    edges = np.linalg.norm(np.roll(poly, -1, axis=0) - poly, axis=1)
    long_ = edges > 0.5 * np.sqrt(max(area, 1.0))
    keep = long_ & np.roll(long_, 1)      # the edges after and before each vertex are long
    return poly[keep].astype(float)


def _choose(comps: list[seg.Component], shape: tuple[int, int], min_area: int) -> seg.Component | None:
    h, w = shape
    cands = [c for c in comps if not c.touches_border and c.area >= min_area]
    if not cands:
        return None
    centre = np.array([w / 2, h / 2])
    # the camera is above the part: prefer the component nearest the optical axis
    return min(cands, key=lambda c: float(np.linalg.norm(np.array(c.centroid) - centre))
               - 0.01 * np.sqrt(c.area))


def _to_world(cal: Any, pts: np.ndarray, z: float, world_from_camera: np.ndarray) -> np.ndarray:
    return cal.to_plane_z(np.asarray(pts, float).reshape(-1, 2), z, world_from_camera)[:, :2]


def _cross(a: np.ndarray, b: np.ndarray) -> float:
    return float(a[0] * b[1] - a[1] * b[0])


def observe(image: np.ndarray, kb: Any, cal: Any, world_from_camera: np.ndarray,
            self_mask: np.ndarray | None = None, part: str | None = None,
            min_area: int = 300) -> Observation:
    """Segment the part at the centre of a gripper image and measure its features."""
    g = seg.gray(image)
    roi = None if self_mask is None else ~self_mask
    fg, lab, names = seg.part_foreground(image, kb, roi, prefer=part)
    comp = _choose(seg.components(fg, min_area=50), g.shape, min_area)
    if comp is None:
        return Observation(False, "no part-sized region near the centre of the gripper image")
    sil = comp.mask
    mix = seg.colour_mix(lab, sil, names)
    if not mix:
        return Observation(False, "the region near the centre has no part's colour")
    main = max(mix, key=lambda n: mix[n]) if part is None else part
    purity = mix.get(main, 0.0)
    if purity < 0.999:
        # another part's colour joins the region: keep the largest piece of this part's own
        own = [c for c in seg.components(sil & (lab == names.index(main)), min_area=50)]
        if not own:
            return Observation(False, f"no {main}-coloured region near the centre", main, purity)
        sil = max(own, key=lambda c: c.area).mask
        comp = seg.Component(comp.label, int(sil.sum()), comp.bbox, comp.centroid, sil,
                             comp.touches_border)
    _, outline = seg.fill_outer(sil)
    assert outline is not None
    peri = float(cv2.arcLength(outline.reshape(-1, 1, 2).astype(np.float32), True))
    # the top face by shading, then its holes (the mark, the blind hole) filled
    top_raw = sil & (g >= seg.top_threshold(kb, main)) & (lab == names.index(main))
    top, top_outline = seg.fill_outer(top_raw)
    if top_outline is None or top.sum() < 0.1 * comp.area:
        return Observation(False, "no top face found in the part's region", main, purity, sil, outline)
    top_area = float(top.sum())
    corners = polygon_corners(top_outline, top_area)
    # dark marks inside the top face
    dark = top & (g < 0.45 * seg.top_threshold(kb, main))
    marks = [c for c in seg.components(dark, min_area=6)]
    mark = max(marks, key=lambda c: c.area) if marks else None
    mark_c = mark_tri = mark_cont = None
    handed, mark_pct = 0.0, 0.0
    mid_z = kb.table.height + 0.04
    if mark is not None:
        _, mark_cont = seg.fill_outer(mark.mask)
        mark_c = np.array(mark.centroid)
        mark_pct = 100.0 * mark.area / top_area
        _, tri = cv2.minEnclosingTriangle(mark_cont.reshape(-1, 1, 2).astype(np.float32))
        mark_tri = tri.reshape(-1, 2).astype(float) if tri is not None else None
        if kb.part(main).solid != "cylinder" and len(corners) >= 3:
            # which side of the long axis the mark's corner is on, in world axes (no mirror)
            W = _to_world(cal, np.vstack([corners, mark_c]), mid_z, world_from_camera)
            cw, mw = W[:-1], W[-1]
            cc = cw.mean(axis=0)
            k = int(np.argmin(np.linalg.norm(cw - mw, axis=1)))
            corner = cw[k] - cc
            e_prev, e_next = cw[k - 1] - cw[k], cw[(k + 1) % len(cw)] - cw[k]
            long_ = e_prev if np.linalg.norm(e_prev) > np.linalg.norm(e_next) else e_next
            e1 = long_ / np.linalg.norm(long_)
            if e1 @ corner < 0:
                e1 = -e1
            handed = 1.0 if _cross(e1, corner) > 0 else -1.0
        elif kb.part(main).solid == "cylinder" and mark_tri is not None:
            handed = float(triangle_handedness(_to_world(cal, mark_tri, mid_z, world_from_camera)))
    # holes: non-top regions inside the top face near its centre, other than the mark
    inner = top & ~top_raw
    if mark is not None:
        inner &= ~cv2.dilate(mark.mask.astype(np.uint8), np.ones((5, 5), np.uint8)).astype(bool)
    tc = np.array(np.nonzero(top)[::-1], dtype=float).mean(axis=1)
    holes = [c for c in seg.components(inner, min_area=max(8, int(0.002 * top_area)))
             if np.linalg.norm(np.array(c.centroid) - tc) < 0.3 * np.sqrt(top_area)]
    values = {"area": float(comp.area), "perimeter": peri, "corners": float(len(corners)),
              "holes": float(len(holes)), "handed": handed, "mark_pct": mark_pct}
    return Observation(True, "", main, purity, sil, outline, top, top_outline, mark_cont, mark_c,
                       mark_tri, corners, tuple(h.centroid for h in holes), values)


def triangle_handedness(tri: np.ndarray) -> int:
    """Return the turn from the long leg to the short leg at a triangle's right-angle vertex."""
    best, k = 9.0, 0
    for i in range(3):
        a, b = tri[(i + 1) % 3] - tri[i], tri[(i + 2) % 3] - tri[i]
        cosang = abs(a @ b) / max(np.linalg.norm(a) * np.linalg.norm(b), 1e-12)
        if cosang < best:
            best, k = cosang, i
    a, b = tri[(k + 1) % 3] - tri[k], tri[(k + 2) % 3] - tri[k]
    if np.linalg.norm(a) < np.linalg.norm(b):
        a, b = b, a
    return 1 if _cross(a, b) > 0 else -1
