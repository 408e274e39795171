"""Putdown spots in the reserved region clear of what is sensed (regrasp and recovery).

G* (iras.geometry.regrasp_graph) is built with every placement at the centre of the reserved
putdown region. A part or an obstacle the system has sensed may lie there. `clear_spot` moves
the placement's origin to the nearest point of a grid over the region (centre first, then by
distance, ties by x then y: deterministic) where the part, at the placement's pose, stays clear
of every sensed part and obstacle grown by a margin, and where the grasps the putdown and the
next pickup use are still reachable (iras.geometry.reach). Only sensed poses and the kb are read.

What the data is:
  Spot = record: ok, the chosen (x, y), whether it moved off the centre, reason when not ok
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from iras.geometry.collision import Box, Cyl, Shape, part_shape, shapes_collide

GRID = 0.01            # m between candidate origins
PART_CLEAR = 0.02      # m each sensed part is grown by: vision's error plus the fingers' room
OBSTACLE_CLEAR = 0.03  # m each obstacle is grown by (vision's boxes are loose, the wrist wide)
REACH_TRIES = 12       # clear candidates tried for reachability before giving up


@dataclass(frozen=True)
class Spot:
    """A putdown origin in the reserved region; ok=False carries the reason."""
    ok: bool
    xy: tuple[float, float] | None = None
    moved: bool = False
    reason: str = ""


def _grown(s: Shape, m: float) -> Shape:
    if isinstance(s, Cyl):
        return Cyl(s.name, s.T, s.r + m, s.hl + m)
    return Box(s.name, s.T, tuple(h + m for h in s.half))


def candidates(region_x, region_y, step: float = GRID) -> list[tuple[float, float]]:
    """Return the grid points of the region, the centre first, then nearest the centre."""
    cx, cy = sum(region_x) / 2, sum(region_y) / 2
    nx = int((region_x[1] - region_x[0]) / (2 * step) + 1e-9)
    ny = int((region_y[1] - region_y[0]) / (2 * step) + 1e-9)
    pts = [(cx + i * step, cy + j * step) for i in range(-nx, nx + 1) for j in range(-ny, ny + 1)]
    return sorted(pts, key=lambda p: (round(np.hypot(p[0] - cx, p[1] - cy), 9), p[0], p[1]))


def blockers(part: str, pose: np.ndarray, others: dict[str, np.ndarray],
             obstacles: Sequence[Shape]) -> list[str]:
    """Return the names of the sensed parts and obstacles the part at `pose` would touch."""
    me = part_shape(part, pose)
    out = [n for n, T in sorted(others.items())
           if n != part and shapes_collide(me, _grown(part_shape(n, T), PART_CLEAR), shrink=0.0)]
    out += [o.name for o in obstacles if shapes_collide(me, _grown(o, OBSTACLE_CLEAR), shrink=0.0)]
    return out


def clear_spot(part: str, vertex: str, others: dict[str, np.ndarray] | None = None,
               obstacles: Sequence[Shape] = (), grasp_names: Iterable[str] = (),
               kb=None) -> Spot:
    """Return the putdown origin for placement `vertex` of `part` clear of the sensed."""
    from iras.geometry.grasps import grasps
    from iras.geometry.kbcache import get_kb
    from iras.geometry.placements import placement
    from iras.geometry.reach import reachable_many

    kb = kb or get_kb()
    reg = kb.table.regions
    v = placement(vertex, part)
    by_name = {g.name: g for g in grasps(part)}
    need = [by_name[n] for n in dict.fromkeys(grasp_names) if n in by_name]
    pts = candidates(reg["putdown_x"], reg["putdown_y"])
    centre, tried, first_blockers = pts[0], 0, None
    for x, y in pts:
        T = v.world_from_object(x, y)
        hit = blockers(part, T, others or {}, obstacles)
        if hit:
            first_blockers = first_blockers or hit
            continue
        if need and not all(r.ok for r in reachable_many(need, T, reasons=False)):
            tried += 1
            if tried >= REACH_TRIES:
                break
            continue
        return Spot(True, (float(x), float(y)), (x, y) != centre)
    what = f"blocked by {', '.join(first_blockers)}" if first_blockers else "no spot was blocked"
    return Spot(False, reason=f"no putdown spot for {part} as {vertex} in the reserved region: "
                              f"{what}; {tried} clear spot(s) left its grasps unreachable"
                              + (f" (gave up after {REACH_TRIES})" if tried >= REACH_TRIES else ""))


def sensed_shapes(world, kb, extra: Sequence[Shape] = ()) -> tuple[dict, list[Shape]]:
    """Return the parts an execution World believes on the table and the obstacle shapes
    (the kb's fixed obstacles and those vision reported, `extra`)."""
    from iras.motion.scene import obstacle_shape

    parts = {n: np.asarray(b.pose) for n, b in world.parts.items()
             if b.pose is not None and b.state in ("on_table", "fixtured", "assembled")}
    return parts, [obstacle_shape(o) for o in kb.obstacles] + list(extra)
