"""Coarse location of every part from the overhead camera (Sec. IX, Fig. 16(a)).

Histogram-derived threshold over the table's workspace (the clamp's footprint left out),
component labelling, centroid of each blob, inverse perspective through the two-plane
calibration at the height of the part's middle. A blob is named by its colour; it is flagged
`touching` when it holds two parts' colours, or when its footprint (area, length, width on the
table, fill of its bounding rectangle) fits none of that part's trained stable-class footprints.

What the data is:
  Footprint = (area mm^2, length mm, width mm, fill)   of a blob's outline on the table plane
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import cv2
import numpy as np

from iras.vision import segment as seg
from iras.vision.models import class_models

MIX_TOUCH = 0.06          # a second part's colour above this fraction of a blob: touching
FIXTURE_MARGIN = 0.015    # m around each fixture's base plate left out of the search
FOOT_TOL = (0.25, 10.0, 8.0, 0.12)   # area fraction, length mm, width mm, fill
FOOT_FLOOR = (20.0, 0.5, 0.5, 0.01)  # the least std a distance divides by, same order
QUANTITIES = ("area", "length", "width", "fill")
CONCAVITY_MM = 12.0       # every part's outline from above is convex: a deeper dent is two parts


@dataclass(frozen=True)
class Blob:
    part: str | None                 # by colour
    centroid_px: tuple[float, float]
    position: tuple[float, float]    # world x, y of the centroid at the part's mid height
    footprint: tuple[float, float, float, float]
    mix: dict[str, float]
    touching: bool
    reason: str
    classes: tuple[str, ...] = ()    # stable classes whose trained footprint it fits
    contour: np.ndarray | None = field(default=None, repr=False)


_ROI: dict[tuple, np.ndarray] = {}


def calibration_key(cal: Any) -> tuple:
    """What a mask computed through a calibration depends on: the camera spec, the plane maps
    and the lens model (cache keys of the masks here and in iras.vision.obstacles)."""
    lens = getattr(cal, "lens", None)
    return (cal.spec_digest, b"".join(np.asarray(m.coef).tobytes() for m in cal.maps),
            None if lens is None else tuple(np.round(lens.dist, 9)))


def off_fixtures(kb: Any, x: np.ndarray, y: np.ndarray, margin: float) -> np.ndarray:
    """Return which table points (x, y) lie off every fixture's base grown by `margin`."""
    ok = np.ones(np.shape(x), dtype=bool)
    for fx in kb.fixtures.values():
        cx, cy, yaw = fx.pose
        bx, by, _ = fx.base_size
        c, s = math.cos(yaw), math.sin(yaw)
        u = (x - cx) * c + (y - cy) * s
        v = -(x - cx) * s + (y - cy) * c
        ok &= ~((np.abs(u) <= bx / 2 + margin) & (np.abs(v) <= by / 2 + margin))
    return ok


def roi_mask(cal: Any, kb: Any) -> np.ndarray:
    """Return the pixels whose table point lies in the workspace and off every fixture (a
    function of the calibration and the kb: kept for the last pair; read-only)."""
    key = (calibration_key(cal), getattr(kb, "digest", ""))
    if key not in _ROI:
        _ROI.clear()
        mask = _roi_mask(cal, kb)
        mask.setflags(write=False)
        _ROI[key] = mask
    return _ROI[key]


def _roi_mask(cal: Any, kb: Any) -> np.ndarray:
    w, h = cal.size
    cols, rows = np.meshgrid(np.arange(w, dtype=float), np.arange(h, dtype=float))
    P = cal.to_plane_z(np.c_[cols.ravel(), rows.ravel()], kb.table.height)
    reg = kb.table.regions
    x, y = P[:, 0], P[:, 1]
    ok = ((x >= reg["workspace_x"][0]) & (x <= reg["workspace_x"][1])
          & (y >= reg["workspace_y"][0]) & (y <= reg["workspace_y"][1]))
    ok &= off_fixtures(kb, x, y, FIXTURE_MARGIN)
    return ok.reshape(h, w)


def mid_height(kb: Any, part: str) -> float:
    """Return the middle of a part's resting heights (mean over its stable classes)."""
    tops = [m.top_z for m in class_models(kb).values() if m.part == part]
    return 0.5 * float(np.mean(tops)) if tops else 0.0


def footprint(contour_px: np.ndarray, cal: Any, z: float) -> tuple[float, float, float, float]:
    """Return (area mm^2, length mm, width mm, fill) of a blob outline mapped to height z."""
    W = cal.to_plane_z(contour_px.reshape(-1, 2), z)[:, :2] * 1000.0
    area = abs(cv2.contourArea(W.astype(np.float32)))
    (_, _), (a, b), _ = cv2.minAreaRect(W.astype(np.float32))
    L, Wd = max(a, b), min(a, b)
    return float(area), float(L), float(Wd), float(area / max(L * Wd, 1e-9))


def concavity_mm(contour_px: np.ndarray, cal: Any, z: float) -> float:
    """Return the depth (mm, on the plane z) of the outline's deepest dent from its convex hull."""
    # OpenCV wants integer points: tenths of a millimetre
    W = np.round(cal.to_plane_z(contour_px.reshape(-1, 2), z)[:, :2] * 1e4).astype(np.int32)
    W = W.reshape(-1, 1, 2)
    if len(W) < 4:
        return 0.0
    hull = cv2.convexHull(W, returnPoints=False)
    if hull is None or len(hull) < 3:
        return 0.0
    try:
        d = cv2.convexityDefects(W, np.sort(hull, axis=0))
    except cv2.error:            # a self-intersecting outline after rounding: no verdict
        return 0.0
    return 0.0 if d is None or d.size == 0 else float(d.reshape(-1, 4)[:, 3].max()) / 2560.0


def expected(ref: dict, at: tuple[float, float] | None = None) -> dict[str, tuple[float, float]]:
    """Return a trained footprint's {quantity: (value, std)} at a place of the table: where
    the training measured how it varies over the table ("slope", calibrate.level_footprints),
    the value at that place (held within the places trained); otherwise the one value."""
    if at is None or "slope" not in ref:
        return {k: (ref[k][0], ref[k][1]) for k in QUANTITIES}
    (x0, x1), (y0, y1) = ref["span"]
    dx = min(max(at[0], x0), x1) - ref["at"][0]
    dy = min(max(at[1], y0), y1) - ref["at"][1]
    return {k: (ref[k][0] + ref["slope"][k][0] * dx + ref["slope"][k][1] * dy, ref[k][1])
            for k in QUANTITIES}


def fits(fp: tuple[float, float, float, float], ref: dict, at: tuple[float, float] | None = None
         ) -> bool:
    """Return True when a footprint is within tolerance of a trained class footprint (at the
    blob's place, where the training says how it varies)."""
    e = expected(ref, at)
    return all(abs(x - e[k][0]) <= max(4 * e[k][1], tol * (e[k][0] if k == "area" else 1.0))
               for x, k, tol in zip(fp, QUANTITIES, FOOT_TOL))


def distance(fp: tuple[float, float, float, float], ref: dict,
             at: tuple[float, float] | None = None) -> float:
    """Return a footprint's normalised squared distance from a trained class footprint."""
    e = expected(ref, at)
    return sum(((x - e[k][0]) / max(e[k][1], floor)) ** 2
               for x, k, floor in zip(fp, QUANTITIES, FOOT_FLOOR))


def colour_group(kb: Any, part: str) -> tuple[str, ...]:
    """Return the parts whose kb colour is `part`'s (itself included), in name order: colour
    cannot tell them apart, their measured footprints (and sizes) must."""
    c = tuple(kb.part(part).color[:3])
    return tuple(n for n in sorted(kb.parts) if tuple(kb.part(n).color[:3]) == c)


def _footprint_cost(contour, centroid, cal: Any, kb: Any, name: str, models, footprints) -> float:
    """Return how far the blob's outline (mapped to `name`'s mid height) is from the nearest
    trained footprint of `name` it fits, by normalised distance (inf: it fits none)."""
    z = kb.table.height + mid_height(kb, name)
    fp = footprint(contour, cal, z)
    at = tuple(cal.to_plane_z(np.array([centroid]), z)[0, :2])
    return min((distance(fp, ref, at) for c, ref in sorted(footprints.items())
                if models[c].part == name and fits(fp, ref, at)), default=math.inf)


def _by_footprint(contour, centroid, cal: Any, kb: Any, group: tuple[str, ...], models,
                  footprints) -> str | None:
    """Return the part of a colour group whose trained footprint the blob's outline fits best,
    by normalised distance (None: it fits none)."""
    cost = {n: _footprint_cost(contour, centroid, cal, kb, n, models, footprints) for n in group}
    best = min(group, key=lambda n: cost[n])
    return best if cost[best] < math.inf else None


def find_blobs(image: np.ndarray, cal: Any, kb: Any, footprints: dict[str, dict] | None = None,
               roi: np.ndarray | None = None, min_area: int = 12) -> list[Blob]:
    """Return every part-sized blob of an overhead image with its coarse world location."""
    roi = roi_mask(cal, kb) if roi is None else roi
    fg, lab, names = seg.part_foreground(image, kb, roi)
    fg = cv2.morphologyEx(fg.astype(np.uint8), cv2.MORPH_OPEN, np.ones((2, 2), np.uint8)).astype(bool)
    models = class_models(kb)
    out = []
    for comp in seg.components(fg, min_area=min_area):
        mix = seg.colour_mix(lab, comp.mask, names)
        if not mix:
            continue
        part = max(mix, key=lambda n: mix[n])
        _, contour = seg.fill_outer(comp.mask)
        group = colour_group(kb, part)
        if len(group) > 1 and footprints:
            # parts of one colour: the one whose trained footprint the outline fits best
            found = _by_footprint(contour, comp.centroid, cal, kb, group, models, footprints)
            if found is not None and found != part:
                mix = {(found if n == part else n): f for n, f in mix.items()}
                part = found
        z = kb.table.height + mid_height(kb, part)
        pos = cal.to_plane_z(np.array([comp.centroid]), z)[0, :2]
        fp = footprint(contour, cal, z)
        reasons = []
        others = {n: f for n, f in mix.items() if n not in group and n != part and f >= MIX_TOUCH}
        if others:
            reasons.append("holds the colours of " + " and ".join([part, *sorted(others)]))
        dent = concavity_mm(contour, cal, z)
        if dent > CONCAVITY_MM:
            reasons.append(f"its outline has a {dent:.0f} mm dent no single part has")
        ok_cls: tuple[str, ...] = ()
        if footprints:
            ok_cls = tuple(c for c, ref in sorted(footprints.items())
                           if models[c].part == part and fits(fp, ref, tuple(pos)))
            if not ok_cls:
                reasons.append(f"its outline ({fp[0]:.0f} mm^2, {fp[1]:.0f} x {fp[2]:.0f} mm, fill "
                               f"{fp[3]:.2f}) fits no single {part}")
        out.append(Blob(part, comp.centroid, (float(pos[0]), float(pos[1])), fp, mix,
                        bool(reasons), "; ".join(reasons), ok_cls, contour))
    return out


def locate_part(blobs: list[Blob], part: str) -> tuple[Blob | None, str]:
    """Return the blob of a part (the largest of its colour) and a note on any ambiguity."""
    mine = [b for b in blobs if b.part == part or b.mix.get(part, 0.0) >= MIX_TOUCH]
    if not mine:
        return None, f"no {part}-coloured region in the overhead image"
    mine.sort(key=lambda b: -b.footprint[0] * b.mix.get(part, 0.0))
    note = "" if len(mine) == 1 else f"{len(mine)} {part}-coloured regions; took the largest"
    return mine[0], note
