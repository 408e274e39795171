"""Collision checks of the gripper, a held part and the arm's forearm/wrist against the cell.

What the data is:
  Shape    = a Box (half extents) or Cyl (radius, half length) at a world pose (4x4)
  Scene    = the static obstacles: the table top (a half-space over its rectangle), each fixture's
             seat plate and jaws, and any parts resting in the cell

Narrow phase is python-fcl; a numpy AABB test rejects far pairs first and the table is handled
analytically (lowest corner above the top), so a typical check costs a few fcl calls. Contacts
closer than `tol` (0.5 mm, the moving shapes are shrunk by it) are not collisions: a part set
down on the table or the seat touches it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import fcl
import numpy as np

from iras.geometry.grasps import gripper_geometry
from iras.geometry.kbcache import get_kb
from iras.geometry.transforms import trans

TOL = 0.0005


@dataclass(frozen=True)
class Box:
    """A box with half extents `half` at world pose `T` (centre and axes)."""
    name: str
    T: np.ndarray
    half: tuple[float, float, float]

    def aabb(self) -> tuple[np.ndarray, np.ndarray]:
        r = np.abs(self.T[:3, :3]) @ np.asarray(self.half)
        c = self.T[:3, 3]
        return c - r, c + r

    def corners_min_z(self) -> float:
        return float(self.T[2, 3] - np.abs(self.T[2, :3]) @ np.asarray(self.half))

    def geom(self, shrink: float = 0.0):
        return fcl.Box(*[max(2 * (h - shrink), 1e-6) for h in self.half])


@dataclass(frozen=True)
class Cyl:
    """A cylinder of radius r and half length hl along its z at world pose T."""
    name: str
    T: np.ndarray
    r: float
    hl: float

    def aabb(self) -> tuple[np.ndarray, np.ndarray]:
        z = self.T[:3, 2]
        ext = np.abs(z) * self.hl + self.r * np.sqrt(np.maximum(0.0, 1 - z * z))
        c = self.T[:3, 3]
        return c - ext, c + ext

    def corners_min_z(self) -> float:
        lo, _ = self.aabb()
        return float(lo[2])

    def geom(self, shrink: float = 0.0):
        return fcl.Cylinder(max(self.r - shrink, 1e-6), max(2 * (self.hl - shrink), 1e-6))


Shape = Box | Cyl


def _fcl_obj(s: Shape, shrink: float) -> fcl.CollisionObject:
    return fcl.CollisionObject(s.geom(shrink), fcl.Transform(s.T[:3, :3], s.T[:3, 3]))


_REQ = fcl.CollisionRequest()


def shapes_collide(a: Shape, b: Shape, shrink: float = TOL) -> bool:
    """Return True when two shapes overlap (a shrunk by `shrink`)."""
    alo, ahi = a.aabb()
    blo, bhi = b.aabb()
    if np.any(alo > bhi + 1e-9) or np.any(blo > ahi + 1e-9):
        return False
    res = fcl.CollisionResult()
    return fcl.collide(_fcl_obj(a, shrink), _fcl_obj(b, 0.0), _REQ, res) > 0


@dataclass
class Scene:
    """Static obstacles of the cell for one query (parts resting where they are)."""
    table_z: float
    table_x: tuple[float, float]
    table_y: tuple[float, float]
    obstacles: list[Shape] = field(default_factory=list)
    _aabbs: list[tuple[np.ndarray, np.ndarray]] = field(default_factory=list, repr=False)
    _objs: list[fcl.CollisionObject] = field(default_factory=list, repr=False)

    def add(self, s: Shape) -> Scene:
        self.obstacles.append(s)
        self._aabbs.append(s.aabb())
        self._objs.append(_fcl_obj(s, 0.0))
        return self

    def without(self, prefix: str) -> Scene:
        """Return a copy without the obstacles whose names start with `prefix`."""
        out = Scene(self.table_z, self.table_x, self.table_y)
        for s in self.obstacles:
            if not s.name.startswith(prefix):
                out.add(s)
        return out

    def hit(self, moving: list[Shape], tol: float = TOL, table: bool = True) -> str | None:
        """Return 'moving_name/obstacle_name' for the first collision, or None."""
        for m in moving:
            lo, hi = m.aabb()
            if table and m.corners_min_z() < self.table_z - tol and \
                    hi[0] > self.table_x[0] and lo[0] < self.table_x[1] and \
                    hi[1] > self.table_y[0] and lo[1] < self.table_y[1]:
                return f"{m.name}/table"
            mo = None
            for s, (blo, bhi), obj in zip(self.obstacles, self._aabbs, self._objs):
                if np.any(lo > bhi + tol) or np.any(blo > hi + tol):
                    continue
                if mo is None:
                    mo = _fcl_obj(m, tol)
                res = fcl.CollisionResult()
                if fcl.collide(mo, obj, _REQ, res) > 0:
                    return f"{m.name}/{s.name}"
        return None


def part_shape(part: str, world_from_object: np.ndarray, name: str | None = None) -> Shape:
    """Return the collision shape of a part (a box by its extents, or a cylinder)."""
    p = get_kb().part(part)
    nm = name or part
    if p.solid == "cylinder":
        return Cyl(nm, np.asarray(world_from_object, dtype=float), p.radius, p.length / 2)
    return Box(nm, np.asarray(world_from_object, dtype=float), p.extents)


def fixture_shapes(fixture: str, world_from_fixture: np.ndarray,
                   opening: float | None = None) -> list[Shape]:
    """Return a fixture's seat plate and jaws (moving jaw at `opening`, default fully open)."""
    c = get_kb().fixture(fixture)
    bx, by, bz = c.base_size
    jx, jy, jz = c.jaw_size
    seat = c.faces["seat"].offset
    opening = c.max_opening if opening is None else opening
    W = np.asarray(world_from_fixture)
    mv = c.fixed_jaw_x - opening
    return [Box(f"{fixture}_seat", W @ trans(0, 0, seat - bz / 2), (bx / 2, by / 2, bz / 2)),
            Box(f"{fixture}_fixed_jaw", W @ trans(c.fixed_jaw_x + jx / 2, 0, seat + jz / 2),
                (jx / 2, jy / 2, jz / 2)),
            Box(f"{fixture}_moving_jaw", W @ trans(mv - jx / 2, 0, seat + jz / 2),
                (jx / 2, jy / 2, jz / 2))]


def base_scene(kb=None, jaw_openings: dict[str, float] | None = None,
               with_fixtures: bool = True) -> Scene:
    """Return the scene with the table and (optionally) every fixture, each open or at its
    `jaw_openings` entry."""
    from iras.geometry.fixture import world_from_fixture
    kb = kb or get_kb()
    t = kb.table
    sc = Scene(t.height, t.x_range, t.y_range)
    if with_fixtures:
        for name in sorted(kb.fixtures):
            for s in fixture_shapes(name, world_from_fixture(kb, name),
                                    (jaw_openings or {}).get(name)):
                sc.add(s)
    return sc


def approach_opening(width: float) -> float:
    """Return the finger opening used while approaching a part of this width."""
    return min(gripper_geometry().max_opening, width + 0.010)


def gripper_shapes(world_from_tool: np.ndarray, opening: float, sweep: float = 0.0) -> list[Box]:
    """Return palm and finger boxes at world_from_tool, each extended `sweep` metres back along
    -z: the exact swept volume of a straight approach along the tool z."""
    gg = gripper_geometry()
    T = np.asarray(world_from_tool, dtype=float)
    px, py, pz = gg.palm
    fx, fy, _ = gg.finger
    pz0, pz1 = -gg.palm_behind - pz - sweep, -gg.palm_behind
    fz0, fz1 = -gg.palm_behind - sweep, gg.tip_ahead
    out = [Box("palm", T @ trans(0, 0, (pz0 + pz1) / 2), (px / 2, py / 2, (pz1 - pz0) / 2))]
    for nm, s in (("finger_left", 1.0), ("finger_right", -1.0)):
        out.append(Box(nm, T @ trans(0, s * (opening / 2 + fy / 2), (fz0 + fz1) / 2),
                       (fx / 2, fy / 2, (fz1 - fz0) / 2)))
    return out


def capsule_min_z(p0: np.ndarray, p1: np.ndarray, radius: float) -> np.ndarray:
    """Return the lowest z of capsules between points p0 and p1 (..., 3)."""
    return np.minimum(p0[..., 2], p1[..., 2]) - radius


def gripper_boxes_local(opening: np.ndarray, sweep: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Return (centres (N, 3, 3), halves (N, 3, 3)) of palm, left and right finger in the tool
    frame for N openings and sweeps (the vectorised gripper_shapes)."""
    gg = gripper_geometry()
    opening = np.asarray(opening, dtype=float)
    sweep = np.asarray(sweep, dtype=float)
    n = len(opening)
    px, py, pz = gg.palm
    fx, fy, _ = gg.finger
    C = np.zeros((n, 3, 3))
    H = np.zeros((n, 3, 3))
    pz0, pz1 = -gg.palm_behind - pz - sweep, -gg.palm_behind
    fz0, fz1 = -gg.palm_behind - sweep, gg.tip_ahead
    C[:, 0, 2] = (pz0 + pz1) / 2
    H[:, 0] = np.stack([np.full(n, px / 2), np.full(n, py / 2), (pz1 - pz0) / 2], axis=1)
    for k, s in ((1, 1.0), (2, -1.0)):
        C[:, k, 1] = s * (opening / 2 + fy / 2)
        C[:, k, 2] = (fz0 + fz1) / 2
        H[:, k] = np.stack([np.full(n, fx / 2), np.full(n, fy / 2), (fz1 - fz0) / 2], axis=1)
    return C, H


_GRIPPER_NAMES = ("palm", "finger_left", "finger_right")


def boxes_hit_many(scene: Scene, T: np.ndarray, C: np.ndarray, H: np.ndarray,
                   names=_GRIPPER_NAMES, tol: float = TOL) -> list[str | None]:
    """Return, for N poses T (N, 4, 4), the first collision of boxes with tool-frame centres C
    (N, B, 3) and halves H (N, B, 3) against the scene ('box/obstacle'), or None. The table is
    tested analytically and obstacles by AABB before python-fcl."""
    R = T[:, None, :3, :3]                                       # (N, 1, 3, 3)
    centre = np.einsum("nbij,nbj->nbi", np.broadcast_to(R, C.shape[:2] + (3, 3)), C) \
        + T[:, None, :3, 3]
    ext = np.einsum("nbij,nbj->nbi", np.abs(np.broadcast_to(R, C.shape[:2] + (3, 3))), H)
    lo, hi = centre - ext, centre + ext
    out: list[str | None] = [None] * len(T)
    below = (lo[..., 2] < scene.table_z - tol) & (hi[..., 0] > scene.table_x[0]) & \
        (lo[..., 0] < scene.table_x[1]) & (hi[..., 1] > scene.table_y[0]) & \
        (lo[..., 1] < scene.table_y[1])
    for n, b in zip(*np.nonzero(below)):
        if out[n] is None:
            out[n] = f"{names[b]}/table"
    if scene.obstacles:
        olo = np.array([a[0] for a in scene._aabbs])            # (M, 3)
        ohi = np.array([a[1] for a in scene._aabbs])
        near = np.all((lo[:, :, None, :] <= ohi[None, None] + tol) &
                      (olo[None, None] <= hi[:, :, None, :] + tol), axis=-1)   # (N, B, M)
        for n, b, m in zip(*np.nonzero(near)):
            if out[n] is not None:
                continue
            Tb = T[n].copy()
            Tb[:3, 3] = centre[n, b]
            box = Box(names[b], Tb, tuple(H[n, b]))
            res = fcl.CollisionResult()
            if fcl.collide(_fcl_obj(box, tol), scene._objs[m], _REQ, res) > 0:
                out[n] = f"{names[b]}/{scene.obstacles[m].name}"
    return out
