"""Image segmentation shared by both cameras: histogram threshold, components, shading, colour.

The threshold is derived from the histogram (the table's peak plus a margin, never below the
Otsu level of the two populations), components are labelled with 8-connectivity. The top face is
separated from the visible side faces by shading: under the kb's light a horizontal face is
brighter than any vertical one by a margin the renderer's ambient/diffuse split fixes.

What the data is:
  Gray = NDArray  # (H, W) uint8
  Mask = NDArray  # (H, W) bool
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import cv2
import numpy as np

# TinyRenderer's default lighting: colour * (ambient + diffuse * max(0, n . l)) (+ a faint specular)
AMBIENT = 0.6
DIFFUSE = 0.35


def gray(image: np.ndarray) -> np.ndarray:
    """Return the grey-level image of an RGB image."""
    return cv2.cvtColor(np.ascontiguousarray(image, dtype=np.uint8), cv2.COLOR_RGB2GRAY)


def background_level(g: np.ndarray, roi: np.ndarray | None = None) -> int:
    """Return the grey level of the histogram's highest peak (the table)."""
    vals = g[roi] if roi is not None else g.ravel()
    hist = np.bincount(vals.ravel(), minlength=256)
    return int(np.argmax(hist))


def foreground(g: np.ndarray, roi: np.ndarray | None = None, margin: int = 20) -> tuple[np.ndarray, int]:
    """Return (mask of pixels brighter than the histogram-derived threshold, the threshold)."""
    bg = background_level(g, roi)
    t = bg + margin
    mask = g > t
    if roi is not None:
        mask &= roi
    return mask, t


@dataclass(frozen=True)
class Component:
    label: int
    area: int
    bbox: tuple[int, int, int, int]     # x, y, w, h
    centroid: tuple[float, float]        # col, row
    mask: np.ndarray                     # full-image bool mask
    touches_border: bool


def components(mask: np.ndarray, min_area: int = 10) -> list[Component]:
    """Label the 8-connected components of a mask; return those of at least min_area pixels."""
    n, lab, stats, cents = cv2.connectedComponentsWithStats(mask.astype(np.uint8), connectivity=8)
    h, w = mask.shape
    out = []
    for i in range(1, n):
        x, y, bw, bh, a = (int(v) for v in stats[i])
        if a < min_area:
            continue
        border = x == 0 or y == 0 or x + bw >= w or y + bh >= h
        out.append(Component(i, a, (x, y, bw, bh), (float(cents[i][0]), float(cents[i][1])),
                             lab == i, border))
    return out


def light_dir(kb: Any) -> np.ndarray:
    """Return the kb's unit light direction (towards the light)."""
    v = np.asarray(kb.light.get("direction", [0.3, 0.2, 1.0]), dtype=float)
    return v / np.linalg.norm(v)


def part_gray(kb: Any, part: str) -> float:
    """Return the grey level (0..255) of a part's kb colour under full light."""
    r, g, b = kb.part(part).color[:3]
    return 255.0 * (0.299 * r + 0.587 * g + 0.114 * b)


def top_threshold(kb: Any, part: str) -> float:
    """Return the grey level between a part's top-face shade and its brightest side shade."""
    ld = light_dir(kb)
    top = AMBIENT + DIFFUSE * max(0.0, ld[2])
    side = AMBIENT + DIFFUSE * float(np.hypot(ld[0], ld[1]))
    return part_gray(kb, part) * (top + side) / 2


def chroma(rgb: np.ndarray) -> np.ndarray:
    """Return the chromaticity (r, g, b) / (r + g + b) of colours (..., 3), shading-free."""
    c = np.asarray(rgb, dtype=float)
    return c / np.maximum(c.sum(axis=-1, keepdims=True), 1e-6)


NEUTRAL = (1.0, 1.0, 1.0)   # table, clamp, robot and highlights are near grey


def colour_labels(image: np.ndarray, mask: np.ndarray, kb: Any,
                  prefer: str | None = None) -> tuple[np.ndarray, list[str]]:
    """Label masked pixels with the index of the part whose kb colour is nearest in chroma.

    Pixels nearer neutral grey than any part colour get -1 (not a part's colour); so do the
    pixels outside the mask. Parts of one colour tie: the pixels get the first one's index, or
    `prefer`'s when it is one of them (the part a view is looking for).
    """
    names = sorted(kb.parts)
    order = list(range(len(names)))
    if prefer in names:
        order.remove(names.index(prefer))
        order.insert(0, names.index(prefer))
    ref = chroma(np.array([kb.part(names[i]).color[:3] for i in order] + [NEUTRAL]))
    c = chroma(image[mask])
    d = np.linalg.norm(c[:, None, :] - ref[None, :, :], axis=2)
    k = np.argmin(d, axis=1)
    back = np.array(order + [-1])
    lab = np.full(mask.shape, -1, dtype=np.int16)
    lab[mask] = back[k]
    return lab, names


def part_foreground(image: np.ndarray, kb: Any, roi: np.ndarray | None = None,
                    prefer: str | None = None) -> tuple[np.ndarray, np.ndarray, list[str]]:
    """Return (bright pixels in some part's colour, their colour labels, the part names).

    Grey things (the clamp, the robot, the table's putdown mark) drop out here, so a part lying
    against them still forms a region of its own.
    """
    fg, _ = foreground(gray(image), roi)
    lab, names = colour_labels(image, fg, kb, prefer)
    return fg & (lab >= 0), lab, names


def colour_mix(labels: np.ndarray, region: np.ndarray, names: list[str]) -> dict[str, float]:
    """Return the fraction of a region's part-coloured pixels that has each part's colour."""
    v = labels[region]
    v = v[v >= 0].astype(int)
    if len(v) == 0:
        return {}
    counts = np.bincount(v, minlength=len(names))
    return {n: float(counts[i] / len(v)) for i, n in enumerate(names) if counts[i]}


def fill_outer(mask: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
    """Return (the mask's largest outer contour filled, that contour (N, 2)) or (empty, None)."""
    cs, _ = cv2.findContours(mask.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    if not cs:
        return np.zeros_like(mask, dtype=bool), None
    c = max(cs, key=cv2.contourArea)
    filled = np.zeros(mask.shape, np.uint8)
    cv2.drawContours(filled, [c], -1, 1, thickness=-1)
    return filled.astype(bool), c[:, 0, :].astype(float)
