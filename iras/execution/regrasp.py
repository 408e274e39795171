"""Regrasp chains for the execution planner (Sec. VIII, item 3).

The grasp-placement graph G* of each part is precomputed in kb/regrasp/ (iras.geometry.
regrasp_graph); per task only P0 (the sensed pose) and Pf (the grasps the next action needs) are
added and a shortest path is searched. Each intermediate vertex is a putdown in the reserved
free region followed by a pickup with another grasp.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Chain:
    """Pick with steps[i][0], put down at steps[i][1] (vertex steps[i][2]); ok=False: reason."""

    ok: bool
    steps: tuple[tuple[str, np.ndarray, str], ...] = ()
    final_grasp: str | None = None
    reason: str = ""


def plan_chain(part: str, world_from_object_start: np.ndarray, goal_grasps: list[str],
               kb=None, start_grasps=None) -> Chain:
    """Return the fewest-putdown chain from the sensed pose to a pose where a goal grasp works."""
    from iras.geometry import regrasp_graph as rg

    plan = rg.plan_regrasp(part, world_from_object_start, goal_grasps,
                           start_grasps=start_grasps)
    if not plan.ok:
        return Chain(False, reason=plan.reason)
    steps = tuple((st.grasp, rg.placement_pose(st.placement, part), st.placement)
                  for st in plan.steps)
    if not steps:
        return Chain(False, reason="the grasp-placement graph found a direct grasp that the "
                                   "arc constraints rejected (inconsistent reachability)")
    return Chain(True, steps, plan.final_grasp)


def putdown_spot(part: str, belief, kb=None, grasp_name: str | None = None) -> np.ndarray:
    """Return a putdown pose in the reserved region usable with the held grasp.

    Used by recovery (set a jammed part down to grasp it afresh): the first placement vertex of
    G* at which the held grasp is usable.
    """
    from iras.geometry import regrasp_graph as rg
    from iras.geometry.grasps import grasp_classes

    G = rg.load_graph(part)
    cls = grasp_classes(part)
    for v in G.vertices:
        if grasp_name is None or cls[grasp_name] in {cls[n] for n in G.usable[v]}:
            return rg.placement_pose(v, part)
    return None
