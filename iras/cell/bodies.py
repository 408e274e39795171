"""Build the static and movable bodies of the cell (table, fixtures, parts) from kb records.

Every size comes from the kb; nothing here is a hand copy. All calls pass the Cell's own
physicsClientId. What the data is:
  Body = int             # a pybullet body unique id
  Vec3 = tuple[float, float, float]
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np
import pybullet as pb

from iras.kb.loader import Fixture, Kb, Part
from iras.kb.solids import HOLE_WALL, RING_PIECES

# Bullet combines the two bodies' values; every body gets these so that throws settle
# (NOTES-sim: a cylinder on its side otherwise gains energy and rolls away).
ROLLING_FRICTION = 1e-3
SPINNING_FRICTION = 1e-3
PART_MARGIN: float | None = None  # 1e-4 (NOTES-sim, for meshes) made primitive peg/hole jam more
HOLE_PIECES = RING_PIECES  # boxes around a round hole (NOTES-sim: 16 cost ~75 us a step)
COMPOUND_MAX = 16         # pybullet keeps only the first 16 children of a shape array (measured:
                          # the block's 21 had its ring open from 247.5 to 337.5 deg)
CHUNK_MASS = 1e-4         # kg: an extra link of boxes (welded; the base carries the part's mass)
MARK_PROUD = 2e-4         # fiducial marks are drawn 0.2 mm proud of their face
FRICTION_ANCHOR = 1
CYLINDER_SEGMENTS = 1
MARK_RGBA = (0.05, 0.05, 0.05, 1.0)


@dataclass(frozen=True)
class Box:
    half: tuple[float, float, float]
    centre: tuple[float, float, float]
    quat: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0)


def settle_dynamics(body: int, cid: int, link: int = -1, friction: float | None = None) -> None:
    """Give a body (link) the rolling/spinning friction that lets throws settle.

    Friction anchors too: without them a friction grasp creeps ~1 mm in a transfer and a
    clamped block slides along the jaws, more than the peg/hole clearance.
    """
    kw = {} if friction is None else {"lateralFriction": friction}
    pb.changeDynamics(body, link, rollingFriction=ROLLING_FRICTION,
                      spinningFriction=SPINNING_FRICTION, frictionAnchor=FRICTION_ANCHOR,
                      physicsClientId=cid, **kw)


def holed_box_boxes(part: Part, pieces: int = HOLE_PIECES, covering: bool = True) -> list[Box]:
    """Return boxes (part frame) whose union is a box with its round holes (blind or through).

    Whole-height boxes outside a square around each hole (columns along x split in y where
    squares are, or rows: whichever leaves no thinner piece of a side face), under a blind hole
    a box filling its square up to the hole bottom, and around each hole a ring of `pieces`
    boxes whose inner faces are tangent to the hole circle (so a peg sees at least the kb
    clearance). For collision (`covering=False`) the ring stays inside the square and nothing
    overlaps: overlapping children gave a pad pressing the face contacts with the buried faces
    of the boxes below it (wrong normals, 5 mm penetration). The voids left inside are
    unreachable. For the visual (`covering=True`) the ring boxes are widened and deepened so
    that the top face shows no voids (each ring box lies outside the half-plane it bounds, so it
    never intrudes into the hole). A box without holes is one box.
    """
    sx, sy, sz = part.size  # type: ignore[misc]
    hx, hy, hz = sx / 2, sy / 2, sz / 2
    if not part.holes:
        return [Box((hx, hy, hz), (0.0, 0.0, 0.0))]
    squares = [(h.x, h.y, h.radius + HOLE_WALL) for h in part.holes]
    # the side faces are whole-height boxes: a pad across a horizontal seam (a slab under the
    # holed layer) sank 5 mm into a 30 mm part, the contacts' normals along the seam
    cols = _layer_boxes(hx, hy, -hz, hz, squares)
    rows = [Box((b.half[1], b.half[0], b.half[2]), (b.centre[1], b.centre[0], b.centre[2]))
            for b in _layer_boxes(hy, hx, -hz, hz, [(y, x, s) for x, y, s in squares])]
    # the narrowest piece of a side face decides: a grasp pad across a seam next to a thin
    # piece sank 6 mm into the part (a hole 4 mm from the f1 wall of a 70 mm slab, columns)
    boxes = rows if _face_piece(rows, hx, hy) > _face_piece(cols, hx, hy) + 1e-9 else cols
    rings = []
    for h, (_, _, s) in zip(part.holes, squares):
        z0 = hz - h.depth
        if z0 > -hz + 1e-9:             # blind: its square filled below it
            boxes.append(Box((s, s, (z0 + hz) / 2), (h.x, h.y, (z0 - hz) / 2)))
        rings += _ring(part, h, s, z0, hz, pieces, covering)
    return boxes + rings                # the outer boxes first (make_part keeps them on the base)


def _face_piece(boxes: list[Box], hx: float, hy: float) -> float:
    """Return the narrowest extent, along a side face, of the boxes that make up that face."""
    out = math.inf
    for b in boxes:
        (cx, cy, _), (ax, ay, _) = b.centre, b.half
        if abs(abs(cx) + ax - hx) < 1e-9:
            out = min(out, 2 * ay)
        if abs(abs(cy) + ay - hy) < 1e-9:
            out = min(out, 2 * ax)
    return out


def _layer_boxes(hx: float, hy: float, z0: float, z1: float,
                 squares: list[tuple[float, float, float]]) -> list[Box]:
    """Return disjoint boxes filling [-hx, hx] x [-hy, hy] x [z0, z1] outside the squares
    (x, y, half side): columns between the squares' x edges, split where a square is, equal
    neighbouring columns merged; columns spanning the whole y first (x descending), then the
    rest (y descending)."""
    xs = sorted({-hx, hx} | {c + d for c, _, s in squares for d in (-s, s)})
    cols: list[list] = []          # [x_lo, x_hi, free y runs]
    for xa, xb in itertools.pairwise(xs):
        cuts = sorted((y - s, y + s) for x, y, s in squares if x - s < xb - 1e-12
                      and x + s > xa + 1e-12)
        runs, y = [], -hy
        for lo, hi in cuts:
            if lo > y + 1e-12:
                runs.append((y, lo))
            y = max(y, hi)
        if y < hy - 1e-12:
            runs.append((y, hy))
        if cols and cols[-1][2] == runs:
            cols[-1][1] = xb
        else:
            cols.append([xa, xb, runs])
    zc, zh = (z0 + z1) / 2, (z1 - z0) / 2
    full, split = [], []
    for xa, xb, runs in cols:
        for ya, yb in runs:
            b = Box(((xb - xa) / 2, (yb - ya) / 2, zh), ((xa + xb) / 2, (ya + yb) / 2, zc))
            (full if (ya, yb) == (-hy, hy) else split).append(b)
    full.sort(key=lambda b: -b.centre[0])
    split.sort(key=lambda b: (-b.centre[1], -b.centre[0]))
    return full + split


def _ring(part: Part, h, s: float, z0: float, z1: float, pieces: int,
          covering: bool) -> list[Box]:
    """Return the ring of boxes around hole `h` from its bottom z0 to the top face z1."""
    r = h.radius
    if covering:
        corner = s * math.sqrt(2)
        outer = corner / math.cos(math.pi / pieces) + 0.0005   # ring outer radius
        half_len = corner * math.sin(math.pi / pieces) + 0.0005
    else:   # adjacent ring boxes overlap out to the square (no cracks behind the vertices)
        outer = s
        half_len = s * math.tan(math.pi / pieces)
    reach = math.hypot(outer, half_len)
    hx, hy = part.size[0] / 2, part.size[1] / 2  # type: ignore[index]
    if abs(h.x) + reach >= hx or abs(h.y) + reach >= hy:
        raise ValueError(f"hole {h.name} (radius {r}) too large for {part.name} {part.size}")
    t = outer - r
    zc, zh = (z0 + z1) / 2, (z1 - z0) / 2
    out = []
    for k in range(pieces):
        th = 2 * math.pi * k / pieces
        rc = r + t / 2
        q = pb.getQuaternionFromEuler((0.0, 0.0, th))
        out.append(Box((t / 2, half_len, zh), (h.x + rc * math.cos(th), h.y + rc * math.sin(th),
                                               zc), tuple(q)))
    return out


def _mark_mesh(part: Part) -> tuple[list[list[float]], list[int]]:
    """Return vertices and two-sided indices of every fiducial triangle, lifted off its face."""
    verts: list[list[float]] = []
    idx: list[int] = []
    for mk in part.fiducials:
        n = np.array(part.faces[mk.face].normal)
        if not n.any():
            continue
        base = len(verts)
        for v in mk.vertices:
            verts.append(list(np.array(v) + MARK_PROUD * n))
        idx += [base, base + 1, base + 2, base, base + 2, base + 1]
    return verts, idx


def make_part(kb: Kb, name: str, cid: int, position=(0.0, 0.0, 1.0),
              quat=(0.0, 0.0, 0.0, 1.0)) -> int:
    """Create part `name` as a dynamic body with its fiducial marks (a visual-only link)."""
    part = kb.part(name)
    rgba = list(part.color)
    chunks: list[tuple[int, int]] = []       # (collision, visual) shapes of extra links
    if part.solid == "box":
        cb, vb = holed_box_boxes(part, covering=False), holed_box_boxes(part, covering=True)
        outer = sum(1 for b in cb if b.quat == (0.0, 0.0, 0.0, 1.0))
        if min(outer, len(cb)) > COMPOUND_MAX:
            raise ValueError(f"{part.name}: {outer} outer boxes, more than one pybullet shape "
                             f"holds ({COMPOUND_MAX}): fewer or more regular holes")
        pairs = [(_box_array(cb[k:k + COMPOUND_MAX], cid, False),
                  _box_array(vb[k:k + COMPOUND_MAX], cid, True))
                 for k in range(0, len(cb), COMPOUND_MAX)]
        (col, vis), chunks = pairs[0], pairs[1:]
    elif part.solid == "cylinder":
        # stacked segments: a flat pad touches each convex child at one point, so the grasp
        # gets contacts spread along the axis (a single cylinder pivoted ~2 deg in transfers)
        n = CYLINDER_SEGMENTS
        seg = part.length / n
        col = pb.createCollisionShapeArray(
            [pb.GEOM_CYLINDER] * n, radii=[part.radius] * n, lengths=[seg] * n,
            collisionFramePositions=[[0, 0, -part.length / 2 + seg * (k + 0.5)] for k in range(n)],
            physicsClientId=cid)
        vis = pb.createVisualShape(pb.GEOM_CYLINDER, radius=part.radius, length=part.length,
                                   rgbaColor=rgba, physicsClientId=cid)
    else:
        raise ValueError(f"unknown part shape {part.shape!r}")
    verts, idx = _mark_mesh(part)
    links: list[tuple[float, int, int]] = []    # (mass, collision, visual); the mark is link 0
    if verts:
        mark = pb.createVisualShape(pb.GEOM_MESH, vertices=verts, indices=idx,
                                    rgbaColor=list(MARK_RGBA), physicsClientId=cid)
        links.append((1e-4, -1, mark))
    links += [(CHUNK_MASS, c, v) for c, v in chunks]
    n = len(links)
    link_kw = {}
    if links:
        link_kw = {"linkMasses": [m for m, _, _ in links],
                   "linkCollisionShapeIndices": [c for _, c, _ in links],
                   "linkVisualShapeIndices": [v for _, _, v in links],
                   "linkPositions": [[0, 0, 0]] * n, "linkOrientations": [[0, 0, 0, 1]] * n,
                   "linkInertialFramePositions": [[0, 0, 0]] * n,
                   "linkInertialFrameOrientations": [[0, 0, 0, 1]] * n,
                   "linkParentIndices": [0] * n, "linkJointTypes": [pb.JOINT_FIXED] * n,
                   "linkJointAxis": [[0, 0, 1]] * n}
    body = pb.createMultiBody(part.mass, col, vis, list(position), list(quat),
                              physicsClientId=cid, **link_kw)
    solid = [-1] + [k for k, (_, c, _) in enumerate(links) if c != -1]
    for link in solid:
        pb.changeVisualShape(body, link, rgbaColor=rgba, physicsClientId=cid)
        settle_dynamics(body, cid, link=link, friction=part.friction)
        if PART_MARGIN is not None:
            pb.changeDynamics(body, link, collisionMargin=PART_MARGIN, physicsClientId=cid)
    return body


def _box_array(boxes: list[Box], cid: int, visual: bool) -> int:
    """Return one pybullet collision (or visual) shape of at most COMPOUND_MAX boxes."""
    kw = {"halfExtents": [list(b.half) for b in boxes]}
    if visual:
        return pb.createVisualShapeArray(
            [pb.GEOM_BOX] * len(boxes), visualFramePositions=[list(b.centre) for b in boxes],
            visualFrameOrientations=[list(b.quat) for b in boxes], physicsClientId=cid, **kw)
    return pb.createCollisionShapeArray(
        [pb.GEOM_BOX] * len(boxes), collisionFramePositions=[list(b.centre) for b in boxes],
        collisionFrameOrientations=[list(b.quat) for b in boxes], physicsClientId=cid, **kw)


def make_floor(cid: int) -> int:
    """Create the floor plane at z = 0."""
    col = pb.createCollisionShape(pb.GEOM_PLANE, physicsClientId=cid)
    body = pb.createMultiBody(0.0, col, -1, [0, 0, 0], physicsClientId=cid)
    settle_dynamics(body, cid)
    return body


def make_table(kb: Kb, cid: int) -> int:
    """Create the table top (static) and mark the reserved putdown region (visual only)."""
    t = kb.table
    half = [(t.x_range[1] - t.x_range[0]) / 2, (t.y_range[1] - t.y_range[0]) / 2, t.thickness / 2]
    centre = [(t.x_range[0] + t.x_range[1]) / 2, (t.y_range[0] + t.y_range[1]) / 2,
              t.height - t.thickness / 2]
    col = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=half, physicsClientId=cid)
    vis = pb.createVisualShape(pb.GEOM_BOX, halfExtents=half, rgbaColor=list(t.color),
                               physicsClientId=cid)
    body = pb.createMultiBody(0.0, col, vis, centre, physicsClientId=cid)
    settle_dynamics(body, cid, friction=t.friction)
    px, py = t.regions["putdown_x"], t.regions["putdown_y"]
    shade = [min(1.0, c + 0.06) for c in t.color[:3]] + [1.0]
    mark = pb.createVisualShape(pb.GEOM_BOX, halfExtents=[(px[1] - px[0]) / 2,
                                                          (py[1] - py[0]) / 2, 1e-4],
                                rgbaColor=shade, physicsClientId=cid)
    pb.createMultiBody(0.0, -1, mark, [(px[0] + px[1]) / 2, (py[0] + py[1]) / 2,
                                       t.height + 1e-4], physicsClientId=cid)
    return body


def world_from_fixture(kb: Kb, fixture: str) -> np.ndarray:
    """Return a fixture's frame in the world: on the table top at its kb pose."""
    x, y, yaw = kb.fixture(fixture).pose
    c, s = math.cos(yaw), math.sin(yaw)
    m = np.eye(4)
    m[:3, :3] = [[c, -s, 0], [s, c, 0], [0, 0, 1]]
    m[:3, 3] = [x, y, kb.table.height]
    return m


def jaw_travel(fixture: Fixture, opening: float) -> float:
    """Return the moving-jaw joint position (travel from fully open) for an opening."""
    return fixture.max_opening - opening


def make_fixture(kb: Kb, name: str, cid: int) -> int:
    """Create a fixture: base plate + fixed jaw (static base) and a prismatic moving jaw.

    Joint 0 moves the moving jaw along the fixture's +x towards the fixed jaw; its position is
    the travel from fully open, so the opening is max_opening - q.
    """
    c = kb.fixture(name)
    bx, by, bz = c.base_size
    jx, jy, jz = c.jaw_size
    seat = c.faces["seat"].offset
    boxes = [Box((bx / 2, by / 2, bz / 2), (0.0, 0.0, seat - bz / 2)),
             Box((jx / 2, jy / 2, jz / 2), (c.fixed_jaw_x + jx / 2, 0.0, seat + jz / 2))]
    kw = {"halfExtents": [list(b.half) for b in boxes]}
    pos = [list(b.centre) for b in boxes]
    col = pb.createCollisionShapeArray([pb.GEOM_BOX] * 2, **kw, collisionFramePositions=pos,
                                       physicsClientId=cid)
    vis = pb.createVisualShapeArray([pb.GEOM_BOX] * 2, **kw, visualFramePositions=pos,
                                    physicsClientId=cid)
    jaw_col = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=[jx / 2, jy / 2, jz / 2],
                                      physicsClientId=cid)
    jaw_vis = pb.createVisualShape(pb.GEOM_BOX, halfExtents=[jx / 2, jy / 2, jz / 2],
                                   rgbaColor=list(c.color), physicsClientId=cid)
    open_face = c.fixed_jaw_x - c.max_opening
    m = world_from_fixture(kb, name)
    quat = pb.getQuaternionFromEuler((0.0, 0.0, c.pose[2]))
    body = pb.createMultiBody(
        0.0, col, vis, list(m[:3, 3]), quat,
        linkMasses=[1.0], linkCollisionShapeIndices=[jaw_col], linkVisualShapeIndices=[jaw_vis],
        linkPositions=[[open_face - jx / 2, 0.0, seat + jz / 2]], linkOrientations=[[0, 0, 0, 1]],
        linkInertialFramePositions=[[0, 0, 0]], linkInertialFrameOrientations=[[0, 0, 0, 1]],
        linkParentIndices=[0], linkJointTypes=[pb.JOINT_PRISMATIC], linkJointAxis=[[1, 0, 0]],
        physicsClientId=cid)
    pb.changeVisualShape(body, -1, rgbaColor=list(c.color), physicsClientId=cid)
    settle_dynamics(body, cid)
    settle_dynamics(body, cid, link=0)
    pb.changeDynamics(body, 0, jointLowerLimit=0.0,
                      jointUpperLimit=c.max_opening - c.min_opening, physicsClientId=cid)
    return body


def part_urdf(part: Part) -> str:
    """Return a URDF of the part as the cell builds it: its collision boxes (or cylinder
    segments), the covering visual boxes, its mass and colour (for other simulators and
    `iras kb show`; the cell itself builds the same shapes directly)."""
    rgba = " ".join(f"{c:g}" for c in part.color)

    def geom(tag: str, b: Box) -> str:
        rpy = pb.getEulerFromQuaternion(list(b.quat))
        size = " ".join(f"{2 * h:.6g}" for h in b.half)
        return (f'<{tag}><origin xyz="{" ".join(f"{c:.6g}" for c in b.centre)}" '
                f'rpy="{" ".join(f"{a:.6g}" for a in rpy)}"/>'
                f'<geometry><box size="{size}"/></geometry>'
                + (f'<material name="c"><color rgba="{rgba}"/></material>' if tag == "visual"
                   else "") + f"</{tag}>")

    if part.solid == "box":
        shapes = [geom("collision", b) for b in holed_box_boxes(part, covering=False)]
        shapes += [geom("visual", b) for b in holed_box_boxes(part, covering=True)]
    else:
        n, seg = CYLINDER_SEGMENTS, part.length / CYLINDER_SEGMENTS
        shapes = [f'<collision><origin xyz="0 0 {-part.length / 2 + seg * (k + 0.5):.6g}"/>'
                  f'<geometry><cylinder radius="{part.radius:.6g}" length="{seg:.6g}"/>'
                  f"</geometry></collision>" for k in range(n)]
        shapes.append(f'<visual><geometry><cylinder radius="{part.radius:.6g}" '
                      f'length="{part.length:.6g}"/></geometry><material name="c"><color '
                      f'rgba="{rgba}"/></material></visual>')
    ex, ey, ez = (2 * e for e in part.extents)
    m = part.mass
    inertia = (f'<inertia ixx="{m * (ey ** 2 + ez ** 2) / 12:.6g}" ixy="0" ixz="0" '
               f'iyy="{m * (ex ** 2 + ez ** 2) / 12:.6g}" iyz="0" '
               f'izz="{m * (ex ** 2 + ey ** 2) / 12:.6g}"/>')
    return (f'<?xml version="1.0"?>\n<robot name="{part.name}"><link name="{part.name}">'
            f'<inertial><mass value="{m:.6g}"/>{inertia}</inertial>\n'
            + "\n".join(shapes) + "\n</link></robot>\n")
