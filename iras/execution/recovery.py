"""The recovery policy: replanning after a monitored failure (Sec. VIII item 3, Sec. IX).

"If this action cannot be executed successfully, perhaps because the part was located too close
to other parts, the assembly execution planner is informed of the failure so that it can issue a
new sensory request to locate the part and replan the regrasping steps." A table (RECOVERY)
maps the failure's kind (and the failed action's handler) to a plan edit: sense again and redo
the pickup, pick up again after a drop (or when the part an action needs is not in the hand),
set the part down and grasp it afresh (jam, changed grasp), exclude a grasp whose motion
failed, or look again; the rest of the plan is kept.
The actions it adds are the rule set's (iras.execution.templates via _added).
A mixin of iras.execution.planner.ExecutionPlanner.
"""

from __future__ import annotations

from iras.execution import steps as S
from iras.execution import templates as T
from iras.execution.actions import ExecAction
from iras.execution.result import ExecutionFailed

# failure kind(s) -> the failed action's role -> the plan edit; the first matching row wins,
# no row: the run ends with the failure's reason
RECOVERY = (
    (("missed_grasp", "part_moved", "dropped"), "grasps", "_relocate"),
    (("dropped",), "any", "_pick_again"),
    # the action needs the part in the hand and it is not there (a remedy's own steps left it
    # on the table: noisy seed 29's second grasp closed wrong): sense it, pick it up again
    (("not_holding",), "any", "_pick_again"),
    (("jam",), "mates", "_after_jam"),
    (("grasp_changed",), "releases", "_after_changed_grasp"),
    (("unreachable", "collision"), "grasps", "_exclude_grasp"),
    (("not_found",), "senses", "_look_again"),
)


class Recovery:
    """Plan edits after a monitored failure."""

    def _recover(self, a: ExecAction, outcome) -> None:
        f = outcome.failure
        self.result.replans += 1
        if self.result.replans > self.max_replans:
            raise ExecutionFailed(f"{f.kind}: {f.reason} (gave up after {self.max_replans} "
                                  "replans)")
        with self._planning():
            self.log(f"[recover] {a.describe(self.values)} failed: {f.kind}; replanning")
            for kinds, role, edit in RECOVERY:
                if f.kind in kinds and self._plays(a, role):
                    getattr(self, edit)(a, f.kind)
                    return
            raise ExecutionFailed(f"{f.kind}: {f.reason}")

    def _plays(self, a: ExecAction, role: str) -> bool:
        """What the failed action does, from its Template's add and delete lists (the engine's
        adds/2, deletes/2): grasps (adds holding), releases (deletes holding), senses (adds
        located), mates (releases into a holder)."""
        if role == "any":
            return True
        if role == "mates":
            return a.holder is not None and self._plays(a, "releases")
        lists = self._effects(a.kind)
        return {"grasps": "holding" in lists[0], "releases": "holding" in lists[1],
                "senses": "located" in lists[0]}[role]

    # -- the plan edits (RECOVERY) --------------------------------------------------------------
    def _relocate(self, a: ExecAction, why: str) -> None:
        self._relocate_before(a, a.part, why)

    def _pick_again(self, a: ExecAction, why: str) -> None:
        self._pick_again_before(a, why)

    def _after_jam(self, a: ExecAction, why: str) -> None:
        self._regrip_before(a, "a jam")
        self._jammed.add(a.holder)      # measure the holder again before mating

    def _after_changed_grasp(self, a: ExecAction, why: str) -> None:
        # still held, but not as planned: its pose in the hand is unknown
        self._regrip_before(a, "a changed grasp")

    def _exclude_grasp(self, a: ExecAction, why: str) -> None:
        g = self.values.pop(a.grasp, None)
        if g:
            self._excluded.setdefault((a.id, a.pos), set()).add(g)

    def _look_again(self, a: ExecAction, why: str) -> None:
        self.monitor.run(S.MoveHome())

    def _drop_pending_chain(self, part: str) -> None:
        for aid in list(self.net.actions):
            x = self.plan.actions[aid]
            if x.part == part and x.origin == "regrasp":
                self.net.remove(aid)

    def _task_pickup(self, part: str) -> ExecAction | None:
        for aid in self.net.actions:
            x = self.plan.actions[aid]
            if x.part == part and x.origin != "regrasp" and self._plays(x, "grasps"):
                return x
        return None

    def _relocate_before(self, a: ExecAction, part: str, why: str) -> None:
        """The part is not where it was believed: sense it again, then redo the pickup."""
        self.world.lost(part, why)
        self._drop_pending_chain(part)
        # redo `a` itself (the pickup it was to be), unless it was a planned regrasp's (dropped
        # with its chain: then the task's pickup); a pickup a recovery added is the one the
        # actions after it wait for (noisy seed 43: the first recovery's pickup was redone and
        # the second's set-down ran with its grasp unbound)
        own = a.part == part and a.origin != "regrasp" and self._plays(a, "grasps")
        target = a if own else (self._task_pickup(part) or a)
        if target is not a and a.id in self.net.actions:
            self.net.remove(a.id)
        pv = self._new_var("pos")
        loc = self._added(T.sensing(part, pv), part, "recovery", f"re-sense after {why}",
                          pos=pv)
        self.net.add_edge(loc.id, target.id)
        # a grasp that closed on the wrong width (or on nothing) is not tried again on the
        # part's new pose: what made it fail (a part leaning on another, a pose vision cannot
        # tell) may still be there; the other permissible grasps are (a planned regrasp keeps
        # its grasp)
        tried = set(self._excluded.get((target.id, target.pos), set()))
        failed = self.values.get(a.grasp)
        if isinstance(failed, str) and target.origin != "regrasp" and a.part == part:
            tried.add(failed)
        self._move_pose(target, pv)
        if tried:
            self._excluded[(target.id, pv)] = tried
        if not isinstance(self.values.get(target.grasp), str) or target.origin != "regrasp":
            self.values.pop(target.grasp, None)
        self.log(f"[recover] {loc.describe(self.values)} again, then "
                 f"{target.describe(self.values)}")

    def _pick_again_before(self, a: ExecAction, why: str) -> None:
        """The held part fell during a transfer: sense it and pick it up again before `a`."""
        part = a.part
        self.world.lost(part, why)
        pv, gv = self._new_var("pos"), a.grasp or self._new_var("grasp")
        loc = self._added(T.sensing(part, pv), part, "recovery", f"re-sense after {why}",
                          pos=pv)
        pick = self._added(T.picking(part, gv, pv), part, "recovery", "pick up again",
                           grasp=gv, pos=pv)
        self.values.pop(gv, None)
        self.net.add_edge(loc.id, pick.id)
        self.net.add_edge(pick.id, a.id)
        self.log(f"[recover] {loc.describe(self.values)}, then {pick.describe(self.values)} before "
                 f"{a.kind}")

    def _regrip_before(self, a: ExecAction, why: str = "a jam") -> None:
        """A jam or a changed grasp: put the part down in the reserved region, sense it, and
        grasp it afresh before `a`."""
        from iras.execution.regrasp import putdown_spot

        part = a.part
        pose = putdown_spot(part, self.world.belief(part), self.kb, self.values.get(a.grasp),
                            self._putdown_sensed(part))
        if pose is None:
            raise ExecutionFailed(f"after {why}: no placement in the reserved region accepts "
                                  f"{part} held with {self.values.get(a.grasp)}")
        pv_put, pv_loc = self._new_var("pos"), self._new_var("pos")
        gv = self._new_var("grasp")
        self.values[pv_put] = pose
        self.plan.labels[gv] = self.plan.labels.get(a.grasp, [])
        put = self._added(T.placing(part, a.grasp, pv_put), part, "recovery",
                          f"set down after {why}", grasp=a.grasp, pos=pv_put)
        loc = self._added(T.sensing(part, pv_loc), part, "recovery", f"re-sense after {why}",
                          pos=pv_loc)
        pick = self._added(T.picking(part, gv, pv_loc), part, "recovery",
                           f"grasp afresh after {why}", grasp=gv, pos=pv_loc)
        self._move_grasp(a, gv)
        self.net.add_edge(put.id, loc.id)
        self.net.add_edge(loc.id, pick.id)
        self.net.add_edge(pick.id, a.id)
        self.log(f"[recover] {why}: {put.describe(self.values)} in the reserved region, "
                 f"{loc.describe(self.values)}, {pick.describe(self.values)}")
