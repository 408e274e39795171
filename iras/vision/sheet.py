"""A PNG sheet of one part's derived data (`iras kb show PART`): each stable class's silhouette
from above (top outline, holes, fiducial mark), its margin and tipping angle, and where the cell's
drops ended, drawn from a kb/derived/<part>.json record.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import cv2
import numpy as np

CELL = 260                  # px per class tile
PAD = 24


def _tile(cls: str, sil: dict[str, Any], cand: dict[str, Any] | None, color) -> np.ndarray:
    img = np.full((CELL, CELL, 3), 255, np.uint8)
    ext = 0.0
    pts = np.array(sil["outline"], float).reshape(-1, 2)
    if len(pts):
        ext = float(np.abs(pts).max())
    ext = max(ext, sil["radius"], sil["length"] / 2, 0.01)
    scale = (CELL / 2 - PAD) / ext

    def px(xy):
        return (round(CELL / 2 + xy[0] * scale), round(CELL / 2 - xy[1] * scale))

    fill = tuple(int(255 * c) for c in color[:3])
    if sil["shape"] == "rect":
        poly = np.array([px(p) for p in pts], np.int32)
        cv2.fillPoly(img, [poly], fill)
        cv2.polylines(img, [poly], True, (40, 40, 40), 1)
    elif sil["shape"] == "disc":
        cv2.circle(img, px((0, 0)), int(sil["radius"] * scale), fill, -1)
        cv2.circle(img, px((0, 0)), int(sil["radius"] * scale), (40, 40, 40), 1)
    else:       # a cylinder lying: axis along x at yaw 0
        a, b = px((-sil["length"] / 2, sil["radius"])), px((sil["length"] / 2, -sil["radius"]))
        cv2.rectangle(img, a, b, fill, -1)
        cv2.rectangle(img, a, b, (40, 40, 40), 1)
    for x, y, r in sil["holes"]:
        cv2.circle(img, px((x, y)), max(1, int(r * scale)), (30, 30, 30), -1)
    if sil["mark"] is not None:
        cv2.fillPoly(img, [np.array([px(p) for p in sil["mark"]], np.int32)], (10, 10, 10))
    cv2.putText(img, cls, (6, 16), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (0, 0, 0), 1, cv2.LINE_AA)
    if cand is not None:
        text = f"margin {1000 * cand['margin']:.1f} mm  tip {cand['tip_deg']:.0f} deg"
        cv2.putText(img, text, (6, CELL - 8), cv2.FONT_HERSHEY_SIMPLEX, 0.38, (0, 0, 0), 1,
                    cv2.LINE_AA)
    return img


def render_sheet(record: dict[str, Any], color, path: Path) -> Path:
    """Draw every class of a derived record side by side (4 a row) and write the PNG."""
    sils = record.get("silhouettes", {})
    cands = {c["face"]: c for c in record.get("candidates", [])}
    poses = record.get("stable_poses", {})
    tiles = [_tile(c, s, cands.get(poses.get(c, "")), color) for c, s in sorted(sils.items())]
    if not tiles:
        tiles = [np.full((CELL, CELL, 3), 255, np.uint8)]
    cols = min(4, len(tiles))
    rows = -(-len(tiles) // cols)
    sheet = np.full((rows * CELL + 30, cols * CELL, 3), 235, np.uint8)
    for k, t in enumerate(tiles):
        r, c = divmod(k, cols)
        sheet[30 + r * CELL:30 + (r + 1) * CELL, c * CELL:(c + 1) * CELL] = t
        cv2.rectangle(sheet, (c * CELL, 30 + r * CELL), ((c + 1) * CELL - 1,
                      30 + (r + 1) * CELL - 1), (180, 180, 180), 1)
    g = record.get("grasps", {})
    title = (f"{record['part']}: {len(poses)} classes, {len(record.get('placements', []))} "
             f"placements, {g.get('n', 0)} grasps, G* {record.get('graph', {}).get('arcs', 0)} arcs")
    cv2.putText(sheet, title, (8, 20), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (0, 0, 0), 1, cv2.LINE_AA)
    path.parent.mkdir(parents=True, exist_ok=True)
    if not cv2.imwrite(str(path), sheet[:, :, ::-1].copy()):
        raise OSError(f"cannot write {path}")
    return path
