"""What an arm motion must stay clear of: the cell as known from the kb and as sensed.

The scene holds the table, the fixtures (jaws at their openings), the kb's fixed obstacles,
obstacles vision reported, and every sensed part at its located pose, each grown by a margin
(the pose's uncertainty plus the position servo's lag). The robot's links come from the URDF
(iras.motion.robot); a held part rides with the tool at its planned grasp and is checked against
the obstacles and against the arm's own links (all but the hand that holds it: HAND), grown by
Margins.robot: a planned transfer of seed 27 (--obstacles 3) swung the held peg into the base
column and the shoulder, which knocked it out of the fingers. Self-collision of the arm is not
checked (the cell's ghost check does not either; the joint limits keep the PUMA's links apart).

What the data is:
  Obstacle = a named Box or Cyl (iras.geometry.collision) in the world
  Hit      = record naming the robot link (or held part) and the obstacle it overlaps
"""

from __future__ import annotations

from dataclasses import dataclass, field

import fcl
import numpy as np

from iras.geometry.collision import Box, Cyl, Shape, fixture_shapes, part_shape
from iras.geometry.kbcache import get_kb
from iras.geometry.transforms import trans
from iras.motion.robot import RobotModel

_REQ = fcl.CollisionRequest()
HELD_TOUCH = 0.001         # m: the held part may sink this far into the table (a contact)
HAND = ("link6", "palm", "finger_left", "finger_right")   # links the held part may touch


VISION_ALLOWANCE = 0.003    # m of a located part's position bound that Margins.part covers


@dataclass(frozen=True)
class Margins:
    """How far (m) each kind of obstacle is grown."""
    table: float = 0.005
    fixture: float = 0.005
    part: float = 0.008        # sensed parts: vision's error (up to VISION_ALLOWANCE) plus the
                               # servo's lag; a part located less surely grows by the excess
    obstacle: float = 0.015
    robot: float = 0.01        # the held part against the arm's own links (not the hand)


@dataclass(frozen=True)
class Hit:
    """A robot link (or the held part) overlapping an obstacle."""
    a: str
    b: str


@dataclass(frozen=True)
class HeldPart:
    """The part the gripper holds, at its planned grasp (object_from_tool)."""
    part: str
    object_from_tool: np.ndarray


def grown(s: Shape, m: float) -> Shape:
    """Return the shape grown by m on every side."""
    if isinstance(s, Cyl):
        return Cyl(s.name, s.T, s.r + m, s.hl + m)
    return Box(s.name, s.T, tuple(h + m for h in s.half))


def _obj(s: Shape) -> fcl.CollisionObject:
    return fcl.CollisionObject(s.geom(0.0), fcl.Transform(s.T[:3, :3], s.T[:3, 3]))


def _radius(s: Shape) -> float:
    return float(np.hypot(s.r, s.hl)) if isinstance(s, Cyl) else float(np.linalg.norm(s.half))


@dataclass
class Scene:
    """The obstacles of one motion, and the robot model checked against them."""
    robot: RobotModel
    obstacles: list[Shape] = field(default_factory=list)
    opening: float = 0.0
    held: HeldPart | None = None
    held_shape: Shape | None = None
    held_margin: float = 0.0
    _objs: list = field(default_factory=list, repr=False)
    _centres: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)), repr=False)
    _radii: np.ndarray = field(default_factory=lambda: np.zeros(0), repr=False)

    def add(self, s: Shape) -> Scene:
        self.obstacles.append(s)
        self._objs.append(_obj(s))
        self._centres = np.vstack([self._centres, s.T[:3, 3]])
        self._radii = np.append(self._radii, _radius(s))
        return self

    def names(self) -> list[str]:
        return [s.name for s in self.obstacles]

    def hits(self, q: np.ndarray, first: bool = True) -> list[Hit]:
        """Return the overlaps at joint vector q (only the first one when `first`)."""
        return self.first_hits(np.asarray(q, dtype=float)[None], first)[1]

    def first_hits(self, Q: np.ndarray, first: bool = True) -> tuple[int, list[Hit]]:
        """Return (index, overlaps) of the first of N joint vectors in collision, or (-1, [])."""
        rb = self.robot
        W, tool = rb.shape_poses_many(Q, self.opening)          # (N, S, 4, 4), (N, 4, 4)
        centres = W[:, :, :3, 3]
        radii = np.broadcast_to(rb.shape_radius, centres.shape[:2])
        Th = None
        if self.held is not None and self.held_shape is not None:
            Th = tool @ self._tool_from_held
            centres = np.concatenate([centres, Th[:, None, :3, 3]], axis=1)
            radii = np.concatenate([radii, np.full((len(Q), 1), self._held_radius)], axis=1)
        r = radii[..., None]
        near = np.all((centres[:, :, None] - r[..., None] <= self._hi[None, None])
                      & (self._lo[None, None] <= centres[:, :, None] + r[..., None]), axis=-1)
        near &= self._allowed[None]
        arm = np.zeros((len(Q), 0), dtype=bool)        # the held part near an arm link
        if Th is not None:
            gap = np.linalg.norm(W[:, :, :3, 3] - Th[:, None, :3, 3], axis=-1)
            arm = (gap <= rb.shape_radius[None] + self._held_radius + self.held_margin)
            arm &= self._arm_links[None]
        busy = near.any(axis=(1, 2)) | arm.any(axis=1)
        for n in np.nonzero(busy)[0]:
            out: list[Hit] = []
            if arm.shape[1] and arm[n].any():
                T = Th[n]
                self._held_grown.setTransform(fcl.Transform(T[:3, :3], T[:3, 3]))
                for i in np.nonzero(arm[n])[0]:
                    mo, T = self._movers[i], W[n, i]
                    mo.setTransform(fcl.Transform(T[:3, :3], T[:3, 3]))
                    if fcl.collide(self._held_grown, mo, _REQ, fcl.CollisionResult()) > 0:
                        out.append(Hit(self.held.part, rb.shapes[i].link))
                        if first:
                            return int(n), out
            for i, k in zip(*np.nonzero(near[n])):
                if i < W.shape[1]:
                    mo, name, T = self._movers[i], rb.shapes[i].link, W[n, i]
                else:
                    mo, name, T = self._held_obj, self.held.part, Th[n]
                mo.setTransform(fcl.Transform(T[:3, :3], T[:3, 3]))
                if fcl.collide(mo, self._objs[k], _REQ, fcl.CollisionResult()) > 0:
                    out.append(Hit(name, self.obstacles[k].name))
                    if first:
                        return int(n), out
            if out:
                return int(n), out
        return -1, []

    def prepare(self) -> Scene:
        """Precompute the bounds and the moving fcl objects (after the last `add`)."""
        ab = [s.aabb() for s in self.obstacles]
        self._lo = np.array([a[0] for a in ab]).reshape(-1, 3)
        self._hi = np.array([a[1] for a in ab]).reshape(-1, 3)
        rb = self.robot
        self._movers = [fcl.CollisionObject(sh.geom, fcl.Transform()) for sh in rb.shapes]
        names = [sh.link for sh in rb.shapes]
        if self.held is not None and self.held_shape is not None:
            self._held_obj = fcl.CollisionObject(self.held_shape.geom(0.0), fcl.Transform())
            self._held_grown = fcl.CollisionObject(grown(self.held_shape, self.held_margin)
                                                   .geom(0.0), fcl.Transform())
            self._held_radius = _radius(self.held_shape)
            self._tool_from_held = np.linalg.inv(self.held.object_from_tool)
            names.append(self.held.part)
        held = self.held.part if self.held is not None else None
        self._arm_links = np.array([sh.link not in HAND for sh in rb.shapes], dtype=bool)
        self._allowed = np.array([[not (n == "base_link" and o.name == "table") and n != o.name
                                   and not (n == held and o.name == "table")
                                   for o in self.obstacles] for n in names],
                                 dtype=bool).reshape(len(names), len(self.obstacles))
        return self

    def valid(self, q: np.ndarray) -> bool:
        return not self.hits(q)


def obstacle_shape(ob) -> Shape:
    """Return the shape of a kb obstacle record (a box or a post standing on the table)."""
    t = get_kb().table
    if ob.shape == "post":
        return Cyl(ob.name, trans(ob.x, ob.y, t.height + ob.height / 2), ob.radius,
                   ob.height / 2)
    c, s = np.cos(np.radians(ob.yaw_deg)), np.sin(np.radians(ob.yaw_deg))
    T = trans(ob.x, ob.y, t.height + ob.height / 2)
    T[:2, :2] = [[c, -s], [s, c]]
    return Box(ob.name, T, (ob.size[0] / 2, ob.size[1] / 2, ob.height / 2))


def build(robot: RobotModel, kb=None, parts: dict[str, np.ndarray] | None = None,
          obstacles=(), sensed_obstacles: tuple[Shape, ...] = (),
          jaw_openings: dict[str, float] | None = None, opening: float = 0.0,
          held: HeldPart | None = None, margins: Margins | None = None,
          cell: bool = True, part_bounds: dict[str, float] | None = None) -> Scene:
    """Return the scene: table, fixtures (unless not `cell`), kb obstacles, sensed obstacles
    and parts (each grown by margins.part, and by what its located position bound in
    `part_bounds` exceeds VISION_ALLOWANCE), the held part."""
    from iras.geometry.fixture import world_from_fixture
    kb = kb or get_kb()
    margins = margins or Margins()
    t = kb.table
    sc = Scene(robot, opening=opening, held=held, held_margin=margins.robot)
    cx, cy = (t.x_range[0] + t.x_range[1]) / 2, (t.y_range[0] + t.y_range[1]) / 2
    if cell:
        sc.add(grown(Box("table", trans(cx, cy, t.height - t.thickness / 2),
                         ((t.x_range[1] - t.x_range[0]) / 2, (t.y_range[1] - t.y_range[0]) / 2,
                          t.thickness / 2)), margins.table))
    for name in sorted(kb.fixtures) if cell else ():
        for s in fixture_shapes(name, world_from_fixture(kb, name),
                                (jaw_openings or {}).get(name)):
            sc.add(grown(s, margins.fixture))
    for ob in obstacles:
        sc.add(grown(obstacle_shape(ob), margins.obstacle))
    for s in sensed_obstacles:
        sc.add(grown(s, margins.obstacle))
    for name, pose in sorted((parts or {}).items()):
        if held is not None and name == held.part:
            continue
        b = (part_bounds or {}).get(name, 0.0)
        extra = b - VISION_ALLOWANCE if np.isfinite(b) and b > VISION_ALLOWANCE else 0.0
        sc.add(grown(part_shape(name, pose), margins.part + extra))
    if held is not None:
        sc.held_shape = part_shape(held.part, np.eye(4))
    if held is not None and cell:
        # the held part may rest on the table (a side grasp's lift slides along it): it is
        # checked against the table top itself, shrunk by HELD_TOUCH, not the grown table
        sc.add(Box(f"table_under_{held.part}", trans(cx, cy, t.height - HELD_TOUCH - 0.5),
                   ((t.x_range[1] - t.x_range[0]) / 2, (t.y_range[1] - t.y_range[0]) / 2, 0.5)))
    return sc.prepare()
