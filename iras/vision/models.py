"""What each stable pose class looks like from straight above, derived from the kb (Sec. IX).

For a class (the face resting on the table) the part's orientation is fixed up to the yaw about
the table normal: world_from_object = trans(x, y, table + rest_z) @ rotz(yaw) @ R_class. The model
gives the top face's outline and fiducial at yaw 0, the top face's height, and the mark's
handedness, which tells apart opposite faces with identical outlines.

What the data is:
  Outline = NDArray  # (k, 2) top-face corners, counter-clockwise, metres, yaw 0, about the origin
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from iras.geometry.transforms import rot3


@dataclass(frozen=True)
class ClassModel:
    part: str
    name: str                   # stable class, e.g. "block_s3"
    contact: str                # face on the table
    top: str | None             # face looking at the camera (None: a curved side is up)
    R: np.ndarray               # 3x3 world_from_object rotation at yaw 0
    rest_z: float               # part origin above the table top
    top_z: float                # highest point of the part above the table top
    outline: np.ndarray         # (k, 2) top face corners (empty for a disc or a curved side)
    radius: float               # disc radius (peg up/down) or cylinder radius (peg side)
    length: float               # cylinder length (peg side), else 0
    mark: np.ndarray | None     # (3, 2) fiducial triangle on the top face at yaw 0
    handed: int                 # +1 / -1: side of the long axis the mark's corner is on; 0 none
    hole: bool                  # the top face shows a hole
    hole_discs: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))  # (k, 3): x, y, radius of each on top, yaw 0

    @property
    def shape(self) -> str:
        if self.outline.size:
            return "rect"
        return "side" if self.length else "disc"


def rest_rotation(normal: tuple[float, float, float]) -> np.ndarray:
    """Return the smallest rotation taking a contact normal (part frame) to straight down."""
    n = np.asarray(normal, dtype=float)
    down = np.array([0.0, 0.0, -1.0])
    axis = np.cross(n, down)
    s, c = np.linalg.norm(axis), float(n @ down)
    if s < 1e-12:
        return np.eye(3) if c > 0 else rot3("x", math.pi)
    return rot3(axis / s, math.atan2(s, c))


def _ccw(pts: np.ndarray) -> np.ndarray:
    c = pts.mean(axis=0)
    a = np.arctan2(pts[:, 1] - c[1], pts[:, 0] - c[0])
    return pts[np.argsort(a)]


def handedness(outline: np.ndarray, mark: np.ndarray) -> int:
    """Return +1 when the mark's nearest corner lies counter-clockwise of the long axis, else -1."""
    c = outline.mean(axis=0)
    m = mark.mean(axis=0) - c
    corner = outline[np.argmin(np.linalg.norm(outline - c - m, axis=1))] - c
    edges = np.roll(outline, -1, axis=0) - outline
    long_ = edges[np.argmax(np.linalg.norm(edges, axis=1))]
    e1 = long_ / np.linalg.norm(long_)
    if e1 @ corner < 0:
        e1 = -e1
    return 1 if e1[0] * corner[1] - e1[1] * corner[0] > 0 else -1


def mark_handedness(mark: np.ndarray) -> int:
    """Return the turn of a right-triangle mark: long leg to short leg from the right angle."""
    a, b = mark[1] - mark[0], mark[2] - mark[0]
    if np.linalg.norm(a) < np.linalg.norm(b):
        a, b = b, a
    return 1 if a[0] * b[1] - a[1] * b[0] > 0 else -1


def _class_model(kb: Any, part_name: str, cls: str) -> ClassModel:
    part = kb.part(part_name)
    contact = part.stable_poses[cls]
    n = np.array(part.faces[contact].normal)
    if not n.any():                      # the curved side of a cylinder: axis horizontal
        R = rot3("x", math.pi / 2)
        return ClassModel(part_name, cls, contact, None, R, part.radius, 2 * part.radius,
                          np.zeros((0, 2)), part.radius, part.length, None, 0, False)
    R = rest_rotation(tuple(n))
    rest_z = part.faces[contact].offset
    top = next(f for f, face in part.faces.items() if np.allclose(face.normal, -n))
    top_z = rest_z + part.faces[top].offset
    mark = None
    for mk in part.fiducials:
        if mk.face == top:
            mark = (np.array(mk.vertices) @ R.T)[:, :2]
    if part.solid == "cylinder":
        handed = mark_handedness(mark) if mark is not None else 0
        return ClassModel(part_name, cls, contact, top, R, rest_z, top_z, np.zeros((0, 2)),
                          part.radius, 0.0, mark, handed, False)
    ex = np.array(part.extents)
    corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * ex
    tn, to = np.array(part.faces[top].normal), part.faces[top].offset
    on_top = corners[np.abs(corners @ tn - to) < 1e-9]
    outline = _ccw((on_top @ R.T)[:, :2])
    handed = handedness(outline, mark) if mark is not None else 0
    discs = _top_holes(part, top, R)
    return ClassModel(part_name, cls, contact, top, R, rest_z, top_z, outline,
                      0.0, 0.0, mark, handed, bool(len(discs)), discs)


def _top_holes(part: Any, top: str, R: np.ndarray) -> np.ndarray:
    """Return the holes opening on face `top` as (x, y, radius) rows at yaw 0 (through holes
    open on the -z face too)."""
    rows = []
    tn = np.array(part.faces[top].normal)
    for h in part.holes:
        if h.face == top or (h.through and np.allclose(tn, (0, 0, -1))):
            xy = (R @ np.array([h.x, h.y, 0.0]))[:2]
            rows.append((float(xy[0]), float(xy[1]), h.radius))
    return np.array(rows, dtype=float).reshape(-1, 3)


_CACHE: dict[int, tuple[Any, dict[str, ClassModel]]] = {}


def class_models(kb: Any) -> dict[str, ClassModel]:
    """Return every stable class's model, keyed by class name."""
    hit = _CACHE.get(id(kb))
    if hit is not None and hit[0] is kb:
        return hit[1]
    out = {}
    for pname in sorted(kb.parts):
        for cls in sorted(kb.part(pname).stable_poses):
            out[cls] = _class_model(kb, pname, cls)
    _CACHE[id(kb)] = (kb, out)
    return out


def world_from_object(model: ClassModel, x: float, y: float, yaw: float,
                      table_z: float) -> np.ndarray:
    """Return the part pose of a class instance at (x, y) with a yaw about the table normal."""
    T = np.eye(4)
    T[:3, :3] = rot3("z", yaw) @ model.R
    T[:3, 3] = (x, y, table_z + model.rest_z)
    return T
