"""Applying the constraints to located parts, and arc consistency (Sec. VIII, item 2).

"Apply reachability and other such criteria to the objects located by the sensors. Invocation
of the reachability criteria will generate arc constraints, as shown already in Fig. 14(c)."
Each action's constraints are the plan's terms (attached to the action whose goal posted them)
or its Template's (an added action); they follow the action when its pose or grasp variable is
replaced. A pickup's grasp is chosen among the labels every pending constraint on its variable
admits (iras.execution.constraints.consistent), by the rules' cost rule (constraint_cost/2);
none: a regrasp chain (iras.execution.regrasp). The evaluation itself is the engine's.
A mixin of iras.execution.planner.ExecutionPlanner.
"""

from __future__ import annotations

import numpy as np

from iras.execution import constraints as C
from iras.execution.actions import ExecAction
from iras.execution.constraints import Arc, Constraint, consistent
from iras.execution.result import ExecutionFailed
from iras.planning.plan import TaskPlan


class Arcs:
    """The constraint network of the execution planner: evaluation and grasp choice."""

    def _apply_known(self, var: str) -> None:
        """`var` became known (a located pose): evaluate the constraints that now have one
        unknown variable with a label set that no action uses as its grasp (those are chosen at
        their pickup), e.g. in_pose_class(pos_2, class_1); one label left binds it."""
        grasps = {x.grasp for x in self.plan.actions.values() if x.grasp}
        for cs in self.cons.values():
            for c in cs:
                free = _free(self.evaluator, c, self.values) if var in c.variables else []
                if len(free) != 1 or free[0] in grasps or not self.plan.labels.get(free[0]):
                    continue
                labels = self.plan.labels[free[0]]
                ok = self.evaluator.admitted(c, self.values, free[0], labels)
                self.result.arcs.append(Arc(free[0], c.text, c.source, tuple(ok), len(labels),
                                            c.variables, tuple(labels)))
                self.log(f"[plan] arc {c.text} [{c.source}]: {len(ok)} of {len(labels)} labels "
                         f"of {free[0]}" + ("" if ok else ": the sensed pose contradicts it"))
                if len(ok) == 1:
                    self.values[free[0]] = ok[0]

    def _constraints_on(self, var: str) -> list[Constraint]:
        """The pending constraints (of actions not yet executed) that mention `var`."""
        out: list[Constraint] = []
        for aid in self.net.actions:
            out += [c for c in self.cons.get(aid, ()) if var in c.variables]
        return out

    def _grasp_domain(self, part: str, var: str) -> tuple[dict[str, str], list[str]]:
        """The grasp classes of `part` and the label set of `var` (every grasp if it has none)."""
        from iras.geometry.grasps import grasp_classes

        cls = grasp_classes(part)
        return cls, list(self.plan.labels.get(var) or cls)

    def _choose_grasp(self, a: ExecAction) -> str | None:
        """Bind a's grasp through the arc constraints, or insert a regrasp chain (None).

        The constraints on a's grasp variable are the plan's (and the added actions') terms,
        evaluated through the engine over its label set (iras.execution.constraints); those on
        the pose a starts from admit names, the later ones classes (Sec. VIII, item 2).
        """
        if a.pos not in self.values:
            raise ExecutionFailed(f"pickup of {a.part}: its pose {a.pos} was never sensed")
        preset = self.values.get(a.grasp)
        excluded = self._excluded.get((a.id, a.pos), set())
        cls, labels = self._grasp_domain(a.part, a.grasp)
        if isinstance(preset, str):          # a regrasp step: its grasp was planned
            domain = [preset]
            universe = [n for n in cls if cls[n] == cls[preset]]
        else:
            label_cls = {cls[n] for n in labels}
            domain = [n for n in cls if cls[n] in label_cls]
            universe = labels
        domain = [n for n in domain if n not in excluded]
        cons = self._constraints_on(a.grasp)
        perm = consistent(self.evaluator, cons, a.grasp, {a.pos}, self.values, domain, cls,
                          universe)
        self.result.arcs.extend(perm.arcs)
        for arc in perm.arcs:
            self.log(f"[plan] arc {arc.constraint} [{arc.source}]: {len(arc.allowed)} of "
                     f"{arc.tried} labels of {a.grasp}")
        self.log(f"[plan] {a.grasp}: {len(perm.names)} permissible of {len(domain)}")
        if perm.names:
            choice = self._prefer(list(perm.names), cons, a.grasp, a.pos)
            self.log(f"[plan] {a.grasp} = {choice}")
            return choice
        if isinstance(preset, str):
            raise ExecutionFailed(f"regrasp step {a.id}: planned grasp {preset} is no longer "
                                  f"feasible for {a.part} at {a.pos}")
        local = [c for c in cons if a.pos in c.variables]
        others = [n for n in cls if n not in excluded and n not in domain]
        start = list(perm.here)
        if others:
            more = consistent(self.evaluator, local, a.grasp, {a.pos}, self.values, others, cls,
                              others)
            start += list(more.here)
        later = ", ".join(c.text for c in perm.later) or "the next action"
        self._insert_regrasp(a, self.values[a.pos], list(perm.there), later,
                             [_grasp(n) for n in start])
        return None

    def _prefer(self, ok: list[str], cons: list[Constraint], var: str, pos: str) -> str:
        """The cost rule: the smallest summed constraint_cost/2 (rules/cell.rules) of the
        constraints on the action's own pose; ties (and no cost rule) by name."""
        local = [c for c in cons if pos in c.variables]
        if not local or not self._has_cost_rule:
            return min(ok)
        return min(ok, key=lambda n: (sum(self._cost_of(c, var, n) for c in local), n))

    def _cost_of(self, c: Constraint, var: str, name: str) -> float:
        """constraint_cost(Term, Cost) of one constraint with `var` bound to `name`; 0 if none."""
        from iras.logic.terms import Struct, Var

        goal, label = self.evaluator.to_goal(c.term, self.values, var)
        out = Var()
        q = Struct(",", (Struct("=", (label, name)), Struct("constraint_cost", (goal, out))))
        for sol in self.engine.query_terms(q, {"C": out}, max_inferences=10**5):
            v = sol["C"]
            return float(v) if isinstance(v, (int, float)) else 0.0
        return 0.0

    def _as_held(self, part: str, W_goal: np.ndarray, consumer: ExecAction) -> np.ndarray:
        """Return the target pose (a symmetric equivalent of W_goal) for the grasp held now.

        The held grasp g_h was named in the pickup pose's frame; at the target the same physical
        grasp may carry another name g_t (its class). The kinematic checks placed the tool at
        canonical(W_goal) @ g_t; the monitor commands W @ g_h for the pose W it is given, so
        W = canonical(W_goal) @ g_t @ inv(g_h), which must be W_goal turned by a symmetry of
        the part (else g_t is not the held grasp but its mirror under the gripper's half turn).
        """
        from iras.geometry.grasps import grasp, grasp_classes, grasps
        from iras.geometry.placements import symmetry_rotations

        held = self.world.belief(part).grasp
        if held is None:
            return W_goal
        gh = grasp(held)
        cls = grasp_classes(part)
        same = [g.name for g in grasps(part) if cls[g.name] == cls[held]]
        feasible = self._admitted_at(consumer, same)
        Wc = _canonical(part, W_goal)
        syms = symmetry_rotations(part)
        cyl = self.kb.part(part).symmetry == "cylinder"
        order = ([held] if held in feasible else []) + [n for n in feasible if n != held]
        # first the tool pose the kinematic check validated; then its half turn about the
        # approach axis (the same physical grasp with the fingers swapped: joint 6 +- pi)
        for F in (np.eye(4), np.diag([-1.0, -1.0, 1.0, 1.0])):
            for name in order:
                W = Wc @ grasp(name).object_from_tool @ F @ np.linalg.inv(gh.object_from_tool)
                S = np.linalg.inv(np.asarray(W_goal, dtype=float)) @ W
                if np.linalg.norm(S[:3, 3]) > 1e-6:
                    continue
                if cyl:  # any turn about the axis, and the half turn about x
                    if abs(abs(S[2, 2]) - 1.0) < 1e-6:
                        return W
                elif any(np.allclose(S[:3, :3], R, atol=1e-6) for R in syms):
                    return W
        self.log(f"[plan] no feasible target grasp for {part} held with {held}: "
                 "commanding the target pose as planned")
        return W_goal

    def _admitted_at(self, b: ExecAction, names: list[str]) -> list[str]:
        """The names of b's grasp admitted by every ready constraint b itself posted (the
        target-frame names with which b's motion is feasible)."""
        ok = list(names)
        for c in self.cons.get(b.id, ()):
            if b.grasp in c.variables and self.evaluator.ready(c, self.values, b.grasp):
                before, ok = ok, self.evaluator.admitted(c, self.values, b.grasp, ok)
                self.result.arcs.append(Arc(b.grasp, c.text, c.source, tuple(ok), len(before),
                                            c.variables, tuple(before)))
        return ok

    def _move_pose(self, a: ExecAction, new_pos: str) -> None:
        """`a` now starts from another pose variable: its own constraints follow it."""
        old, a.pos = a.pos, new_pos
        if old and old != new_pos:
            self.cons[a.id] = [C.rename(c, {old: new_pos}) for c in self.cons.get(a.id, ())]

    def _move_grasp(self, a: ExecAction, new_grasp: str) -> None:
        """`a` now uses another grasp variable (grasped afresh): its constraints follow it."""
        old, a.grasp = a.grasp, new_grasp
        if old and old != new_grasp:
            self.cons[a.id] = [C.rename(c, {old: new_grasp}) for c in self.cons.get(a.id, ())]


def _free(ev, c: Constraint, values: dict) -> list[str]:
    return [v for v in c.variables if ev.known(v, values) is None]


def constraints_by_action(plan: TaskPlan) -> dict[str, list[Constraint]]:
    """The plan's arc constraints by the action that posted them: a goal id's consumer (the
    rationale links), or the source itself when it is an action id."""
    consumer = {lk.goal_id: lk.consumer for lk in plan.rationale}
    ids = {a.id for a in plan.actions}
    out: dict[str, list[Constraint]] = {}
    for c in C.plan_constraints(plan):
        aid = c.source if c.source in ids else consumer.get(c.source)
        if aid is not None:
            out.setdefault(aid, []).append(c)
    return out


def _grasp(name: str):
    from iras.geometry.grasps import grasp

    return grasp(name)


def _canonical(part: str, P: np.ndarray) -> np.ndarray:
    from iras.geometry.grasps import canonical_pose

    return canonical_pose(part, np.asarray(P, dtype=float))
