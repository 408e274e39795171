"""Regrasp chains for the execution planner (Sec. VIII, item 3).

"If the object found cannot be reached with the grasp needed for the satisfaction of a
subsequent goal, generate a regrasping manipulation sequence. This would cause augmentation of
both constraint networks." (the mixin Regrasping inserts the chain into the prior_to network and
the constraint network; its pickups and putdowns are the rule set's actions, with their
Templates' constraints, iras.execution.templates).

The grasp-placement graph G* of each part is precomputed in kb/regrasp/ (iras.geometry.
regrasp_graph); per task only P0 (the sensed pose) and Pf (the grasps the next action needs) are
added and a shortest path is searched. Each intermediate vertex is a putdown in the reserved
free region followed by a pickup with another grasp.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from iras.execution import templates as T
from iras.execution.actions import ExecAction, calls_of
from iras.execution.result import ExecutionFailed
from iras.planning.pterm import text

MAX_CHAINS = 3       # regrasp chains per part before the execution planner gives up


@dataclass(frozen=True)
class Chain:
    """Pick with steps[i][0], put down at steps[i][1] (vertex steps[i][2]); ok=False: reason."""

    ok: bool
    steps: tuple[tuple[str, np.ndarray, str], ...] = ()
    final_grasp: str | None = None
    reason: str = ""


def plan_chain(part: str, world_from_object_start: np.ndarray, goal_grasps: list[str],
               kb=None, start_grasps=None, sensed=None) -> Chain:
    """Return the fewest-putdown chain from the sensed pose to a pose where a goal grasp works;
    each putdown clear of `sensed` (parts by name, obstacle shapes; iras.execution.putdown)."""
    from iras.execution.putdown import clear_spot
    from iras.geometry import regrasp_graph as rg
    from iras.geometry.placements import placement

    plan = rg.plan_regrasp(part, world_from_object_start, goal_grasps,
                           start_grasps=start_grasps)
    if not plan.ok:
        return Chain(False, reason=plan.reason)
    others, obstacles = sensed or ({}, ())
    steps = []
    for k, st in enumerate(plan.steps):
        nxt = plan.steps[k + 1].grasp if k + 1 < len(plan.steps) else plan.final_pick
        spot = clear_spot(part, st.placement, others, obstacles, (st.put_grasp, nxt or ""), kb)
        if not spot.ok:
            return Chain(False, reason=spot.reason)
        steps.append((st.grasp, placement(st.placement, part).world_from_object(*spot.xy),
                      st.placement))
    steps = tuple(steps)
    if not steps:
        return Chain(False, reason="the grasp-placement graph found a direct grasp that the "
                                   "arc constraints rejected (inconsistent reachability)")
    return Chain(True, steps, plan.final_grasp)


def putdown_spot(part: str, belief, kb=None, grasp_name: str | None = None,
                 sensed=None) -> np.ndarray:
    """Return a putdown pose in the reserved region usable with the held grasp.

    Used by recovery (set a jammed part down to grasp it afresh): the first placement vertex of
    G* at which the held grasp is usable, at the spot nearest the region's centre clear of
    `sensed` (parts by name, obstacle shapes) where a grasp of the held one's class reaches it.
    """
    from iras.execution.putdown import clear_spot
    from iras.geometry import regrasp_graph as rg
    from iras.geometry.grasps import grasp_classes
    from iras.geometry.placements import placement

    G = rg.load_graph(part)
    cls = grasp_classes(part)
    others, obstacles = sensed or ({}, ())
    for v in G.vertices:
        same = [n for n in G.usable[v] if grasp_name is None or cls[n] == cls[grasp_name]]
        if not same:
            continue
        for n in same:
            spot = clear_spot(part, v, others, obstacles, (n,), kb)
            if spot.ok:
                return placement(v, part).world_from_object(*spot.xy)
    return None


class Regrasping:
    """Insert a regrasp chain (and the actions the execution planner adds) into the networks."""

    def _insert_regrasp(self, a: ExecAction, P0: np.ndarray, goal_grasps: list[str],
                        later: str, start_grasps=None) -> None:
        """Item 3: a shortest path in the grasp-placement graph, inserted before `a`; its
        pickups and putdowns are the rule set's actions (iras.execution.templates)."""
        from iras.execution.regrasp import plan_chain

        if not goal_grasps:
            raise ExecutionFailed(f"no grasp of {a.part} satisfies {later}: the goal vertex Pf "
                                  "has no arcs")
        self._chains[a.part] = self._chains.get(a.part, 0) + 1
        if self._chains[a.part] > MAX_CHAINS:
            raise ExecutionFailed(f"regrasp of {a.part}: gave up after {MAX_CHAINS} regrasp "
                                  "chains that did not lead to a feasible grasp")
        chain = plan_chain(a.part, P0, goal_grasps, self.kb, start_grasps,
                           self._putdown_sensed(a.part))
        if not chain.ok:
            raise ExecutionFailed(f"regrasp of {a.part}: {chain.reason}")
        self.result.regrasps[a.part] = self.result.regrasps.get(a.part, 0) + len(chain.steps)
        self.log(f"[plan] no permissible grasp takes {a.part} from {a.pos} to {later}: "
                 f"regrasp with {len(chain.steps)} placement(s) in the reserved region")
        prev_pos = a.pos
        prev_id = None
        first = None
        for k, (gname, pose, cls) in enumerate(chain.steps):  # cls: the placement vertex
            gv, pv = self._new_var("grasp"), self._new_var("pos")
            self.values[gv] = gname
            self.values[pv] = pose
            pick = self._added(T.picking(a.part, gv, prev_pos), a.part, "regrasp",
                               f"regrasp {k + 1} of {len(chain.steps)}", grasp=gv, pos=prev_pos)
            put = self._added(T.placing(a.part, gv, pv), a.part, "regrasp",
                              f"into the reserved region as {cls}", grasp=gv, pos=pv)
            if prev_id:
                self.net.add_edge(prev_id, pick.id)
            self.net.add_edge(pick.id, put.id)
            first = first or pick.id
            prev_id = put.id
            prev_pos = pv
            self.log(f"[plan]   {pick.describe(self.values)} then {put.kind} as {cls} "
                     f"({gv} = {gname}, {pv} in the reserved region)")
        # the chain replaces the link pos -> grasp of Fig. 14(b): `a` now starts from the last
        # putdown; its grasp stays a variable with its label set
        for pred in self.net.predecessors(a.id):
            if pred != prev_id and first:
                self.net.add_edge(pred, first)
        self.net.add_edge(prev_id, a.id)  # type: ignore[arg-type]
        self._move_pose(a, prev_pos)

    def _putdown_sensed(self, part: str):
        """Return what a putdown must stay clear of: the other parts the world believes on the
        table, the kb's obstacles and those vision reported (the arm planner's sensed view)."""
        from iras.execution.putdown import sensed_shapes

        planner = getattr(getattr(self.monitor, "cell", None), "planner", None)
        seen = tuple(planner.sensed().obstacles) if planner is not None else ()
        others, obstacles = sensed_shapes(self.world, self.kb, seen)
        others.pop(part, None)
        return others, obstacles

    def _added(self, want: T.Want, part: str, origin: str, why: str, **fields) -> ExecAction:
        """Post an action the execution planner adds: the rule set's action that establishes
        `want`, with its Template's constraints over the given planning variables."""
        try:
            inst = T.instantiate(self.engine, want.adds, want.requires, source=origin)
        except T.NoTemplate as exc:
            raise ExecutionFailed(f"{origin} for {part}: {exc}") from exc
        x = ExecAction(self._new_id(inst.name), inst.name, part, origin=origin, why=why,
                       term=text(inst.term), execution=calls_of(inst.execution),
                       does=self._handler(inst.name) or "", **fields)
        self.plan.actions[x.id] = x
        self.net.add_action(x.id)
        self.cons[x.id] = list(inst.constraints)
        for var, labels in inst.labels.items():
            self.plan.labels.setdefault(var, list(labels))
        return x
