"""Stable resting faces of a part from its convex hull and centre of mass (Sec. IX).

A part resting on a table touches it with a face of its convex hull. That face is a stable
class when the centre of mass projects inside it, at least STABILITY_MARGIN from its edges, and
the part must be tipped by at least TIP_MIN_DEG about the nearest edge before the COM passes
over it (a tall thin part standing on a small face is not a class: a nudge topples it).
The hull is computed from points of the solid (a box's corners; a cylinder's end circles, whose
side facets are one curved face: it rests on a line and rolls, so only its axial margin counts).

What the data is:
  Candidate = one hull face: the kb face it is, its margin (m) and tipping angle (deg), stable
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.spatial import ConvexHull

from iras.geometry.placements import STABILITY_MARGIN, holed_box_com

TIP_MIN_DEG = 10.0          # the least tipping angle of a stable class
CYLINDER_FACETS = 48        # points per end circle of a cylinder's hull


@dataclass(frozen=True)
class Candidate:
    face: str                   # the kb face it is ("" when the hull face is not one)
    normal: tuple[float, float, float]
    margin: float               # COM projection to the nearest edge of the face, m (< 0: out)
    com_height: float           # the COM above the table when resting on it, m
    tip_deg: float              # the tipping angle about the nearest edge
    stable: bool
    reason: str                 # why not ("" when stable)


def centre_of_mass(part) -> np.ndarray:
    """Return the part's centre of mass in its frame (uniform density; holes removed)."""
    if part.solid == "box":
        return holed_box_com(part)
    return np.zeros(3)


def hull_points(part) -> np.ndarray:
    """Return points of the solid whose convex hull is the part's."""
    if part.solid == "cylinder":
        a = np.linspace(0.0, 2 * math.pi, CYLINDER_FACETS, endpoint=False)
        ring = np.column_stack([part.radius * np.cos(a), part.radius * np.sin(a)])
        h = part.length / 2
        return np.vstack([np.column_stack([ring, np.full(len(a), z)]) for z in (-h, h)])
    e = np.array(part.extents)
    return np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * e


def _hull_faces(pts: np.ndarray) -> list[tuple[np.ndarray, float, np.ndarray]]:
    """Return the hull's planar faces: (unit outward normal, offset, the face's vertices)."""
    hull = ConvexHull(pts)
    faces: dict[tuple, list] = {}
    for eq, simplex in zip(hull.equations, hull.simplices):
        n, off = eq[:3], -eq[3]
        key = tuple(np.round(n, 6)) + (round(off, 7),)
        faces.setdefault(key, [n, off, set()])[2].update(int(i) for i in simplex)
    return [(np.asarray(n), float(off), pts[sorted(ix)]) for n, off, ix in faces.values()]


def _polygon_margin(verts2: np.ndarray, c: np.ndarray) -> float:
    """Return the signed distance of c to the boundary of the convex polygon of verts2."""
    h = ConvexHull(verts2)
    # equations: n . x + d <= 0 inside
    return float(np.min(-(h.equations[:, :2] @ c + h.equations[:, 2])))


def _kb_face(part, n: np.ndarray, off: float) -> str:
    for name, f in part.faces.items():
        if np.allclose(f.normal, n, atol=1e-6) and abs(f.offset - off) < 1e-6:
            return name
    return ""


def candidates(part, com: np.ndarray | None = None) -> list[Candidate]:
    """Return every face of the part's convex hull with its margin, tipping angle and verdict."""
    com = centre_of_mass(part) if com is None else np.asarray(com, dtype=float)
    out: list[Candidate] = []
    side: list[tuple[np.ndarray, float]] = []
    for n, off, verts in _hull_faces(hull_points(part)):
        if part.solid == "cylinder" and abs(n[2]) < 1e-6:
            side.append((n, off))                      # a facet of the curved side
            continue
        u = np.cross(n, [1.0, 0, 0] if abs(n[0]) < 0.9 else [0, 1.0, 0])
        u /= np.linalg.norm(u)
        v = np.cross(n, u)
        P = np.column_stack([verts @ u, verts @ v])
        margin = _polygon_margin(P, np.array([com @ u, com @ v]))
        out.append(_verdict(_kb_face(part, n, off), n, margin, off - float(com @ n)))
    if side:    # the curved side: it rolls across its axis; the axial margin decides
        margin = part.length / 2 - abs(float(com[2]))
        name = next((k for k, f in part.faces.items() if not any(f.normal)), "")
        out.append(_verdict(name, np.zeros(3), margin, part.radius))
    return sorted(out, key=lambda c: (c.face == "", c.face))


def _verdict(face: str, n: np.ndarray, margin: float, height: float) -> Candidate:
    tip = math.degrees(math.atan2(margin, height))
    why = ""
    if not face:
        why = "not a face of the kb"
    elif margin < STABILITY_MARGIN:
        why = (f"the COM projects {margin * 1000:.1f} mm from the edge "
               f"(< {STABILITY_MARGIN * 1000:.0f} mm)")
    elif tip < TIP_MIN_DEG:
        why = f"tips over at {tip:.1f} deg (< {TIP_MIN_DEG:.0f} deg)"
    return Candidate(face, tuple(float(x) for x in n), float(margin), float(height),
                     float(tip), not why, why)


def stable_faces(part) -> list[str]:
    """Return the kb faces the part rests stably on, in face order."""
    return [c.face for c in candidates(part) if c.stable]
