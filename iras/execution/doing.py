"""Carrying out an action whose parameters are bound: the primitive steps for the monitor.

The execution planner's last stage (Sec. VIII, after item 4: the selected action is executed):
each action of the rule set is expanded into a monitor step (iras.execution.steps) with the
values its planning variables have (the step's slots), chosen through the planner's HANDLERS
table by the Template's effects; the step runs the motion primitives the Template's
`execution:` section names (iras.execution.primitives). Nothing here decides feasibility: the grasp comes
from the arc constraints (iras.execution.arcs), the target pose as the held grasp names it
from _as_held. The world description is updated after each action (Sec. VIII, item 5).
A mixin of iras.execution.planner.ExecutionPlanner.
"""

from __future__ import annotations

import numpy as np

from iras.execution import steps as S
from iras.execution.actions import ExecAction
from iras.execution.result import REPLANNED, ExecutionFailed


class Doing:
    """The per-action expansion into monitor steps."""

    def _transit_high(self, a: ExecAction) -> None:
        """Carry a held part through the home configuration before its transfer: the joint-space
        move from a table-level lift to the target's approach point can sweep the part or the
        wrist through the clamp or the table; home is high above both."""
        if self.world.holding is None:
            return
        out = self.monitor.run(S.MoveHome())
        if not out.ok:
            self.log(f"[exec] {a.part}: no transit through home ({out.failure.reason}); "
                     "moving directly")

    def _clear_arm(self) -> None:
        """With nothing held, move the arm home (out of the overhead view, clear of the table),
        unless it is there already: transit between two table-level poses goes through it."""
        if self.world.holding is not None or self._arm_home:
            return
        home = self.monitor.run(S.MoveHome())
        if home.ok:
            self._arm_home = True
        else:
            self.log(f"[exec] could not move the arm home: {home.failure.reason}")

    def _do_pickup(self, a: ExecAction):
        if self._verify_in_place(a):
            return REPLANNED  # it moved since it was located: the pickup is planned again
        with self._planning():
            grasp_name = self._choose_grasp(a)
        if grasp_name is None:
            return REPLANNED  # a regrasp chain was inserted before this action
        from iras.geometry.grasps import grasp

        g = grasp(grasp_name)
        P = self.values[a.pos]
        self.values[a.grasp] = grasp_name
        self._clear_arm()
        step = S.Pickup(a.part, grasp_name, g.object_from_tool, _canonical(a.part, P),
                        width=g.width, execution=a.execution)
        out = self._run_step(a, step)
        if out.ok:
            self.world.picked(a.part, grasp_name)
        return out

    def _do_putdown(self, a: ExecAction):
        P = self._as_held(a.part, self.values[a.pos], a)
        self._transit_high(a)
        out = self._run_step(a, S.Putdown(a.part, P, execution=a.execution))
        if out.ok:
            from iras.geometry.placements import pose_class

            self.world.put_down(a.part, P, pose_class(a.part, P).name)
        return out

    def _do_fixture(self, a: ExecAction):
        from iras.geometry.reach import fixture_approach_point

        fp = self._fixture_poses[a.id]
        PT, FT = self.values[a.pos], self.values[a.fpos]
        PT = self._as_held(a.part, PT, a)
        FT = self._as_held(a.part, FT, a)
        self._transit_high(a)
        step = S.Fixture(a.part, PT, FT, fixture_approach_point(self.kb, fp),
                         jaw_opening=getattr(fp, "jaw_opening", None), execution=a.execution)
        out = self._run_step(a, step)
        if out.ok:
            self.world.fixtured(a.part, FT)
            self.values[a.fpos] = np.asarray(FT, dtype=float)   # where it is now held
            self.log(f"[exec] {a.part} clamped in {a.fixture} (jaw opening "
                     f"{1000 * out.observations.get('jaw_opening', float('nan')):.1f} mm)")
            self._fixture_of[a.part] = a
            self._sense_in_fixture(a, FT)
        return out

    def _do_unfixture(self, a: ExecAction):
        out = self._run_step(a, S.Unfixture(a.part, execution=a.execution))
        if out.ok:
            self.world.unfixtured(a.part)
        return out

    def _do_assemble(self, a: ExecAction):
        from iras.geometry.reach import mated_pose

        self._measure_jammed_holders()
        holder = self.world.belief(a.holder)
        if holder.pose is None:
            raise ExecutionFailed(f"assemble: the pose of {a.holder} is not known")
        mate = self._mate(a.part)
        Wb = holder.pose
        v = Wb[:3, :3] @ np.asarray(mate["mate_vector"], dtype=float)
        mated = self._as_held(a.part, mated_pose(Wb, a.part), a)
        self._transit_high(a)
        step = S.Assemble(a.part, a.holder, mated, v / np.linalg.norm(v),
                          float(mate.get("approach_distance", 0.05)), execution=a.execution)
        out = self._run_step(a, step)
        if out.ok:
            self.world.assembled(a.part, a.holder, step.world_from_object)
        return out

    def _mate(self, inserted: str) -> dict:
        for m in self.kb.mates.values():
            if m.get("inserted") == inserted:
                return m
        raise ExecutionFailed(f"no mate record for {inserted} in kb/parts.toml")


def _canonical(part: str, P: np.ndarray) -> np.ndarray:
    from iras.geometry.grasps import canonical_pose

    return canonical_pose(part, np.asarray(P, dtype=float))
