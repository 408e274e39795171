"""Stable placements on the table (Sec. VIII, IX): stable classes x quantised yaw.

What the data is:
  StableClass.table_from_object = NDArray  # 3x3 rotation that puts the class's face down
  Placement                                 # one vertex of G*: a class and a yaw about world z

A class is stable when the centre of mass projects inside the support polygon with a margin (the
block's hole is inside the convex hull of its f5 contact, so f5 counts; the peg's curved side
gives a contact segment). Symmetric classes are merged: the block's half turn about z maps f1 to
f2 and f3 to f4 (and turns f5/f6 placements by 180 deg); the cylinder's top and bottom are alike
and a lying cylinder's axis has no direction.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from iras.errors import IrasError
from iras.geometry.kbcache import get_kb
from iras.geometry.transforms import rot3, rotation_angle

POSE_CLASS_TOL_DEG = 10.0   # a face "points down" when within this angle of -z
STABILITY_MARGIN = 0.005    # metres between the COM's projection and the support boundary
DEFAULT_YAW_STEP_DEG = 30.0


class PlacementError(IrasError):
    """No stable class fits a pose, or an unknown class was named."""


@dataclass(frozen=True)
class StableClass:
    """A stable resting class: the face on the table and the rotation putting it there."""
    name: str
    part: str
    face: str
    table_from_object: np.ndarray     # 3x3
    height: float                     # the part frame's origin above the table top
    margin: float                     # COM projection to the support boundary, metres
    yaw_period_deg: float             # 360, 180 (C2 about the vertical) or 0 (free)
    merged: tuple[str, ...]           # the kb classes this one stands for


@dataclass(frozen=True)
class Placement:
    """A vertex of the grasp-placement graph: stable class x yaw about the table normal."""
    name: str
    stable: StableClass
    yaw: float                        # radians

    def rotation(self) -> np.ndarray:
        """Return the 3x3 world_from_object rotation."""
        return rot3("z", self.yaw) @ self.stable.table_from_object

    def world_from_object(self, x: float, y: float, table_height: float | None = None):
        """Return the placement's pose with its origin above (x, y) on the table."""
        h = get_kb().table.height if table_height is None else table_height
        T = np.eye(4)
        T[:3, :3] = self.rotation()
        T[:3, 3] = (x, y, h + self.stable.height)
        return T


def _down_rotation(n: np.ndarray) -> np.ndarray:
    """Return a canonical rotation taking the unit part-frame normal n to world -z."""
    table = {(0, 0, -1): np.eye(3), (0, 0, 1): rot3("x", math.pi),
             (1, 0, 0): rot3("y", math.pi / 2), (-1, 0, 0): rot3("y", -math.pi / 2),
             (0, 1, 0): rot3("x", -math.pi / 2), (0, -1, 0): rot3("x", math.pi / 2)}
    key = tuple(round(v) for v in n)
    if key in table and np.allclose(n, key):
        return table[key]
    axis = np.cross(n, [0, 0, -1.0])
    ang = math.acos(max(-1.0, min(1.0, -n[2])))
    return rot3(axis, ang)


def holed_box_com(part) -> np.ndarray:
    """Return the centre of mass of a box with its holes (uniform density), part frame."""
    sx, sy, sz = part.size
    v = sx * sy * sz
    m = np.zeros(3)
    for h in part.holes:
        vh = math.pi * h.radius ** 2 * h.depth
        v -= vh
        m -= vh * np.array([h.x, h.y, sz / 2 - h.depth / 2])
    return m / v


@lru_cache(maxsize=8)
def _classes(digest: str, part_name: str) -> tuple[StableClass, ...]:
    part = get_kb().part(part_name)
    ext = np.array(part.extents)
    out: list[StableClass] = []
    if part.solid == "box":
        com = holed_box_com(part)
        c2z = part.symmetry == "c2z"
        groups: dict[frozenset, list[str]] = {}
        for cls, face in part.stable_poses.items():
            n = tuple(abs(v) for v in part.faces[face].normal)
            # C2 about z: +-x faces alike, +-y faces alike; +-z faces differ (the hole)
            key = frozenset([face]) if n[2] or not c2z else frozenset(["x" if n[0] else "y"])
            groups.setdefault(key, []).append(cls)
        for key, members in groups.items():
            cls = members[0]
            face = part.stable_poses[cls]
            n = np.array(part.faces[face].normal)
            R = _down_rotation(n)
            # support rectangle = the face; margin from the COM's projection to its edges
            lat = [i for i in range(3) if abs(n[i]) < 0.5]
            margin = min(ext[i] - abs(com[i]) for i in lat)
            height = part.faces[face].offset
            period = 180.0 if abs(n[2]) > 0.5 and c2z else 360.0
            out.append(StableClass(cls, part_name, face, R, height, float(margin), period,
                                   tuple(members)))
    elif part.solid == "cylinder":
        for cls, face in part.stable_poses.items():
            n = np.array(part.faces[face].normal)
            if not n.any():            # the curved side: lying, axis horizontal
                R = rot3("y", math.pi / 2)
                out.append(StableClass(cls, part_name, face, R, part.radius,
                                       part.length / 2, 180.0, (cls,)))
        ends = [c for c, f in part.stable_poses.items() if part.faces[f].normal != (0, 0, 0)]
        ends.sort(key=lambda c: part.faces[part.stable_poses[c]].normal[2])  # bottom first
        if ends:
            cls = ends[0]
            face = part.stable_poses[cls]
            R = _down_rotation(np.array(part.faces[face].normal))
            out.append(StableClass(cls, part_name, face, R, part.faces[face].offset,
                                   part.radius, 0.0, tuple(ends)))
    kept = [c for c in out if c.margin >= STABILITY_MARGIN]
    return tuple(kept)


def stable_classes(part: str) -> tuple[StableClass, ...]:
    """Return the stable classes of `part` after merging symmetric ones."""
    return _classes(get_kb().digest, part)


def yaw_step_deg(part: str) -> float:
    """Return the placement yaw quantisation of `part` (kb grasping.placement_yaw_step_deg)."""
    return float(get_kb().part(part).grasping.get("placement_yaw_step_deg",
                                                  DEFAULT_YAW_STEP_DEG))


def placements(part: str) -> tuple[Placement, ...]:
    """Return every placement vertex: each merged class at each quantised yaw."""
    step = yaw_step_deg(part)
    out = []
    for sc in stable_classes(part):
        period = sc.yaw_period_deg
        n = 1 if period == 0 else round(period / step)
        for k in range(n):
            yaw = math.radians(k * step)
            out.append(Placement(f"{sc.name}_r{round(k * step):03d}", sc, yaw))
    return tuple(out)


def placement(name: str, part: str | None = None) -> Placement:
    """Return the placement vertex called `name`."""
    parts = [part] if part else list(get_kb().parts)
    for p in parts:
        for v in placements(p):
            if v.name == name:
                return v
    raise PlacementError(f"unknown placement '{name}'")


def down_face(part: str, world_from_object: np.ndarray, tol_deg: float = POSE_CLASS_TOL_DEG):
    """Return the kb stable class whose face points down (within tol_deg), or None."""
    prt = get_kb().part(part)
    R = np.asarray(world_from_object)[:3, :3]
    best, best_ang = None, tol_deg
    for cls, face in prt.stable_poses.items():
        n = np.array(prt.faces[face].normal)
        if not n.any():
            # curved side down: the axis (z) horizontal
            ang = abs(math.degrees(math.asin(max(-1.0, min(1.0, (R @ [0, 0, 1.0])[2])))))
        else:
            ang = math.degrees(math.acos(max(-1.0, min(1.0, -(R @ n)[2]))))
        if ang <= best_ang:
            best, best_ang = cls, ang
    return best


def pose_class(part: str, world_from_object: np.ndarray) -> StableClass:
    """Return the merged stable class of a pose (the face down within 10 deg), or raise."""
    cls = down_face(part, world_from_object)
    if cls is None:
        raise PlacementError(f"{part}: no face within {POSE_CLASS_TOL_DEG:g} deg of facing down")
    for sc in stable_classes(part):
        if cls in sc.merged:
            return sc
    raise PlacementError(f"{part}: class {cls} is not stable")


def in_pose_class(part: str, world_from_object: np.ndarray, cls: str) -> bool:
    """Return True when the pose rests in stable class `cls` (or a class merged with it by
    symmetry): its face points down within POSE_CLASS_TOL_DEG (10 deg)."""
    try:
        sc = pose_class(part, world_from_object)
    except PlacementError:
        return False
    return cls == sc.name or cls in sc.merged


def nearest_placement(part: str, world_from_object: np.ndarray) -> tuple[Placement, float]:
    """Return the placement vertex closest in rotation to a pose, and the angle (radians)."""
    R = np.asarray(world_from_object)[:3, :3]
    best, best_ang = None, math.inf
    for v in placements(part):
        for S in symmetry_rotations(part):
            ang = rotation_angle(v.rotation(), R @ S)
            if ang < best_ang:
                best, best_ang = v, ang
    assert best is not None
    return best, best_ang


def symmetry_rotations(part: str) -> tuple[np.ndarray, ...]:
    """Return rotations S (object frame) with the part looking the same at P and P @ S."""
    sym = get_kb().part(part).symmetry
    if sym == "c2z":
        return (np.eye(3), rot3("z", math.pi))
    if sym == "cylinder":
        out = []
        for flip in (np.eye(3), rot3("x", math.pi)):
            for k in range(24):
                out.append(flip @ rot3("z", math.radians(15 * k)))
        return tuple(out)
    return (np.eye(3),)
