"""Carrying out an action whose parameters are bound: the primitive steps for the monitor.

The execution planner's last stage (Sec. VIII, after item 4: the selected action is executed):
each action of the rule set is expanded into a monitor step (iras.execution.steps) that binds
the action's Template variables, by their names in the rules, to values (`S.Value`: a grasp, a
pose, a part, ...); which variable is the grasp, the pose, the part is what the variable IS
(its kind and the fluent it fills, iras.execution.actions.roles), never its name. The step
runs the motion primitives the Template's `execution:` section names, each with the values of
the variables it names (iras.execution.primitives). A handler of the planner's HANDLERS table
(chosen by the Template's effects) computes the values that need the cell's geometry (the
grasp through the arc constraints, a target pose for the held grasp, a mated pose); an
action with other effects binds its variables from the values the plan's variables have
(_do_primitives). Nothing here decides feasibility: the grasp comes
from the arc constraints (iras.execution.arcs), the target pose as the held grasp names it
from _as_held. The world description is updated after each action (Sec. VIII, item 5).
A mixin of iras.execution.planner.ExecutionPlanner.
"""

from __future__ import annotations

import numpy as np

from iras.execution import steps as S
from iras.execution.actions import ExecAction
from iras.execution.result import REPLANNED, ExecutionFailed

APPROACH = 0.08   # m: the approach distance of a step with no handler (a part's retreat)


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

    def _bindings(self, a: ExecAction, turn: bool = False, **values) -> dict[str, S.Value]:
        """The values of a's Template variables: each of `values` (an ExecAction field, or a
        kind) under the name of the variable that plays it, then every other variable of a
        known kind whose planning variable has a value (`turn`: a pose of the held part turned
        to the held grasp's frame)."""
        from iras.execution.actions import ROLE_KINDS

        kinds, roles = self._variable_kinds(a.kind)
        out: dict[str, S.Value] = {}
        for key, value in values.items():
            if value is None:
                continue
            var = roles.get(key) if key in ROLE_KINDS else next(
                (n for n, k in kinds.items() if k == key), None)
            if var is not None:
                out[var] = S.Value(ROLE_KINDS.get(key, key), value)
        for var, kind in kinds.items():
            if var in out:
                continue
            v = self._value_of(a, var, kind, turn)
            if v is not None:
                out[var] = S.Value(kind, v)
        return out

    def _value_of(self, a: ExecAction, var: str, kind: str, turn: bool = False):
        """The value of a Template variable from the plan: a constant part or fixture, a pose
        the plan's variable has, the grasp held (or the one the variable names)."""
        name = a.variables.get(var)
        if name is None:
            return None
        val = self.values.get(name)
        if kind in ("part", "fixture"):
            return name if val is None and name.isidentifier() else None
        if kind == "pose":
            if not isinstance(val, np.ndarray):
                return None
            P = np.asarray(val, dtype=float)
            # a pose for the held part: its symmetric equivalent the held grasp names
            return self._as_held(a.part, P, a) if turn and self.world.holding == a.part else P
        if kind == "grasp":
            part = a.part
            held = self.world.belief(part).grasp if self.world.holding == part else None
            g = held or (val if isinstance(val, str) else None)
            return _grasp_value(part, g) if g else None
        return None

    def _held_grasp(self, part: str):
        g = self.world.belief(part).grasp
        return _grasp_value(part, g) if g else None

    def _do_primitives(self, a: ExecAction):
        """An action no HANDLERS row computes values for: its section runs with its variables
        bound from the plan's values (a located pose, a fixture pose, the grasp held); it must
        leave the gripper holding what it held (the world description cannot tell where a part
        went otherwise)."""
        if not a.execution:
            raise ExecutionFailed(f"{a.describe(self.values)}: its Template has no execution: "
                                  "section and no handler computes its motions")
        held = self.world.holding
        step = S.Primitives(a.part, {"approach": APPROACH}, execution=a.execution,
                            bindings=self._bindings(a, turn=True))
        out = self._run_step(a, step)
        now = self.monitor.held.part if getattr(self.monitor, "held", None) else None
        if out.ok and now != held:
            raise ExecutionFailed(f"{a.describe(self.values)}: its primitives left the gripper "
                                  f"holding {now or 'nothing'} (it held {held or 'nothing'}); "
                                  "an action without a handler must not change what is held")
        return out

    def _do_grasp(self, a: ExecAction):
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
        W = _canonical(a.part, P)
        step = S.Pickup(a.part, grasp_name, g.object_from_tool, W, width=g.width,
                        execution=a.execution,
                        bindings=self._bindings(a, part=a.part, pos=W,
                                                grasp=_grasp_value(a.part, grasp_name)))
        out = self._run_step(a, step)
        if out.ok:
            self.world.picked(a.part, grasp_name)
        return out

    def _do_place(self, a: ExecAction):
        P = self._as_held(a.part, self.values[a.pos], a)
        self._transit_high(a)
        out = self._run_step(a, S.Putdown(a.part, P, execution=a.execution, bindings=self._bindings(
            a, part=a.part, pos=P, grasp=self._held_grasp(a.part))))
        if out.ok:
            from iras.geometry.placements import pose_class

            self.world.put_down(a.part, P, pose_class(a.part, P).name)
        return out

    def _do_fix(self, a: ExecAction):
        from iras.geometry.reach import fixture_approach_point

        fp = self._fixture_poses[a.id]
        PT, FT = self.values[a.pos], self.values[a.fpos]
        PT = self._as_held(a.part, PT, a)
        FT = self._as_held(a.part, FT, a)
        self._transit_high(a)
        step = S.Fixture(a.part, PT, FT, fixture_approach_point(self.kb, fp),
                         jaw_opening=getattr(fp, "jaw_opening", None), execution=a.execution,
                         bindings=self._bindings(a, part=a.part, pos=PT, fpos=FT,
                                                 grasp=self._held_grasp(a.part),
                                                 fixture=a.fixture))
        out = self._run_step(a, step)
        if out.ok:
            self.world.fixtured(a.part, FT)
            self.values[a.fpos] = np.asarray(FT, dtype=float)   # where it is now held
            self.log(f"[exec] {a.part} clamped in {a.fixture} (jaw opening "
                     f"{1000 * out.observations.get('jaw_opening', float('nan')):.1f} mm)")
            self._fixture_of[a.part] = a
            self._sense_in_fixture(a, FT)
        return out

    def _do_unfix(self, a: ExecAction):
        out = self._run_step(a, S.Unfixture(a.part, execution=a.execution, bindings=self._bindings(
            a, part=a.part, fixture=a.fixture)))
        if out.ok:
            self.world.unfixtured(a.part)
        return out

    def _do_mate(self, a: ExecAction):
        from iras.geometry.reach import mated_pose

        self._measure_jammed_holders()
        holder = self.world.belief(a.holder)
        if holder.pose is None:
            raise ExecutionFailed(f"{a.describe(self.values)}: the pose of {a.holder} is not "
                                  "known")
        mate = self._mate(a.part)
        Wb = holder.pose
        if holder.state == "assembled" and a.fpos in self.values:
            Wb = np.asarray(self.values[a.fpos], dtype=float)   # its foot's measure x its mates
        v = Wb[:3, :3] @ np.asarray(mate["mate_vector"], dtype=float)
        mated = self._as_held(a.part, mated_pose(Wb, a.part), a)
        self._transit_high(a)
        v = v / np.linalg.norm(v)
        step = S.Assemble(a.part, a.holder, mated, v,
                          float(mate.get("approach_distance", 0.05)), execution=a.execution,
                          bindings=self._bindings(a, part=a.part, holder=a.holder, fpos=Wb,
                                                  grasp=self._held_grasp(a.part), vector=v,
                                                  transform=np.linalg.inv(Wb) @ mated))
        out = self._run_step(a, step)
        if out.ok:
            self.world.assembled(a.part, a.holder, step.world_from_object)
        return out

    def _mate(self, inserted: str) -> dict:
        for m in self.kb.mates.values():
            if m.get("inserted") == inserted:
                return m
        raise ExecutionFailed(f"no mate record for {inserted} in kb/parts.toml")


def _grasp_value(part: str, name: str) -> S.GraspValue:
    from iras.geometry.grasps import grasp

    g = grasp(name)
    return S.GraspValue(part, name, g.object_from_tool, g.width)


def _canonical(part: str, P: np.ndarray) -> np.ndarray:
    from iras.geometry.grasps import canonical_pose

    return canonical_pose(part, np.asarray(P, dtype=float))
