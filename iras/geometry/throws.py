"""Regrasp statistics over throws: how many regrasps a part landing in the throw region needs.

Every kb stable class (each face down, symmetric ones counted separately, as throws land) at
every 30 deg yaw, on a grid of spots in the throw region, is planned with plan_regrasp towards
the next action's grasps: the assembly (for a part a mate inserts) or the fixture.
"""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass

import numpy as np

from iras.geometry.assembly import mates
from iras.geometry.constraints import fixture_goal_grasps, mate_goal_grasps
from iras.geometry.kbcache import get_kb
from iras.geometry.placements import _down_rotation
from iras.geometry.regrasp_graph import plan_regrasp
from iras.geometry.transforms import rot3


@dataclass(frozen=True)
class ThrowStats:
    """Counts of regrasps needed (key -1: no plan) overall and per kb stable class."""
    part: str
    goal: str
    total: int
    counts: dict[int, int]
    per_class: dict[str, dict[int, int]]

    def fraction(self, k: int) -> float:
        return self.counts.get(k, 0) / self.total if self.total else 0.0


def throw_poses(part: str, cls: str, grid: int = 3, yaw_step_deg: float = 30.0):
    """Yield world poses of `part` resting in kb class `cls` over the throw region."""
    kb = get_kb()
    prt = kb.part(part)
    face = prt.faces[prt.stable_poses[cls]]
    n = np.array(face.normal)
    if not n.any():                      # a cylinder on its side
        R0, h = rot3("y", math.pi / 2), prt.radius
    else:
        R0, h = _down_rotation(n), face.offset
    rx, ry = kb.table.regions["throw_x"], kb.table.regions["throw_y"]
    xs = np.linspace(rx[0], rx[1], grid)
    ys = np.linspace(ry[0], ry[1], grid)
    for x in xs:
        for y in ys:
            for k in range(round(360 / yaw_step_deg)):
                T = np.eye(4)
                T[:3, :3] = rot3("z", math.radians(k * yaw_step_deg)) @ R0
                T[:3, 3] = (x, y, kb.table.height + h)
                yield T


def throw_statistics(part: str, grid: int = 3, yaw_step_deg: float = 30.0) -> ThrowStats:
    """Return how many regrasps throws of `part` need before the next action."""
    kb = get_kb()
    if any(m.inserted == part for m in mates(kb)):
        goal, what = mate_goal_grasps(part), "assembly (mate-reachable grasps)"
    else:
        goal, what = fixture_goal_grasps(part), "fixture (fixture-reachable grasps)"
    counts: Counter = Counter()
    per: dict[str, Counter] = {}
    for cls in kb.part(part).stable_poses:
        c: Counter = Counter()
        for P in throw_poses(part, cls, grid, yaw_step_deg):
            plan = plan_regrasp(part, P, goal)
            c[plan.n_regrasps if plan.ok else -1] += 1
        per[cls] = c
        counts.update(c)
    return ThrowStats(part, what, sum(counts.values()), dict(counts),
                      {k: dict(v) for k, v in per.items()})


def format_stats(s: ThrowStats) -> str:
    """Return a small text table of the statistics."""
    keys = sorted(s.counts, key=lambda k: (k < 0, k))
    head = " ".join(f"{('none' if k < 0 else str(k)):>6}" for k in keys)
    lines = [f"{s.part} -> {s.goal}: {s.total} throws", f"{'class':<12} {head}"]
    for cls, c in s.per_class.items():
        lines.append(f"{cls:<12} " + " ".join(f"{c.get(k, 0):>6}" for k in keys))
    lines.append(f"{'fraction':<12} " + " ".join(f"{s.fraction(k):>6.2f}" for k in keys))
    return "\n".join(lines)


def main(argv=None) -> int:
    for part in sorted(get_kb().parts):
        print(format_stats(throw_statistics(part)))
        print()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
