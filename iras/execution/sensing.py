"""The sensing policy of the execution planner (Sec. VIII, item 1).

"Invoke sensing actions for objects as they are needed for the assembly manipulation."
The plan's sensory requests (locate) run with the arm out of the overhead camera's view; the
clamped part is measured in the fixture before anything is mated with it (and again after a
jam: backing a wedged part out can drag it); a cylinder is looked at again with the gripper
camera just before its pickup, since its grasp width cannot show that it moved (Sec. IX).
A mixin of iras.execution.planner.ExecutionPlanner.
"""

from __future__ import annotations

import numpy as np

from iras.execution import steps as S
from iras.execution.actions import ExecAction
from iras.execution.reclamping import reclamp
from iras.execution.result import ExecutionFailed
from iras.geometry.transforms import rotation_error_deg

FIXTURE_SHIFT_MAX = 0.03     # m: a clamped part measured farther along the jaws is a misreading
FIXTURE_ACROSS_MAX = 0.004   # m: ... or across them (the fixed jaw fixes that direction)
FIXTURE_TURN_MAX = 4.0       # degrees: ... or turned about the vertical (the jaws fix that)
VERIFY_POS_TOL = 0.002       # m: a part seen again this close to where it was located is there
VERIFY_ANG_TOL = 3.0         # degrees (its axis)


class Sensing:
    """Sensory requests: locate, measure in place, look again before a pickup."""

    def _measure_jammed_holders(self) -> None:
        """After a jam, once the gripper is empty (the recovery's locate of the set-down part),
        re-clamp the clamped holder and measure it again: backing a wedged peg out can drag
        it, and pressing on it can tip it about the line between the jaws (which vision from
        above hardly sees: realistic seed 44, 1.5 mm along the jaws and 0.9 deg measured, the
        block ending 4.3 deg off its fixtured pose; iras.execution.reclamping)."""
        if self.world.holding is not None:
            return
        for holder in sorted(self._jammed):
            self._jammed.discard(holder)
            fx = self._fixture_of.get(holder)
            if self.world.belief(holder).state == "fixtured" and fx is not None:
                reclamp(self, holder, fx.fixture, "after the jam")
                self._sense_in_fixture(fx, self._fixture_poses[fx.id].world_from_object_fixtured,
                                       after_jam=True)

    def _do_sense(self, a: ExecAction):
        self._measure_jammed_holders()
        self.result.sensing_requests += 1
        # the overhead camera must see the table: take the arm out of its view first
        self._clear_arm()
        out = self._run_step(a, S.Locate(a.part, execution=a.execution))
        if not out.ok:
            return out
        found = out.observations["located"]          # iras.vision.located.Located
        if found.touching:
            # vision could not split the part from another: separate them (the rules'
            # separating action, iras.execution.separating), then go on with the new look
            from iras.execution.separating import separate

            self.result.touching.append(a.part)
            found = separate(self, a, found)
        pose, cls = found.world_from_object, found.stable_class
        touching = ("another part",) if found.touching else ()
        self.world.located(a.part, pose, cls, bool(touching),
                           bound=getattr(found, "position_bound", 0.0))
        if a.pos:
            self.values[a.pos] = np.asarray(pose, dtype=float)
            with self._planning():
                self._apply_known(a.pos)
        p = np.asarray(pose)[:3, 3]
        yaw = np.degrees(np.arctan2(pose[1][0], pose[0][0]))
        self.log(f"[sense] {a.part} is in stable pose class {cls} at "
                 f"({p[0]:.4f}, {p[1]:.4f}) m, yaw {yaw:.1f} deg")
        if touching:
            self.log(f"[sense] {a.part} touches {', '.join(touching)}: its estimate may be off; "
                     "the pickup's gripper width will confirm it")
        return out

    def _look_in_place(self, part: str, expected: np.ndarray, support_z: float,
                       stable_class: str):
        """A sensing action: measure `part` with the gripper camera where it should rest."""
        self.result.sensing_requests += 1
        out = self.monitor.run(S.Locate(part, expected=np.asarray(expected),
                                        support_z=support_z, stable_class=stable_class))
        self._arm_home = False
        return out

    def _verify_in_place(self, a: ExecAction) -> bool:
        """Look again, just before the pickup, at a part whose grasp width cannot tell that it
        moved: a cylinder gives the same width whatever its yaw or where along its axis the
        pads close (a box's width check catches a moved box). The gripper camera looks where
        the part was located; True when the pickup must be planned again (the part moved, or
        was not seen there and is located afresh)."""
        part = a.part
        key = (a.id, a.pos)
        if self.kb.part(part).shape != "cylinder" or key in self._verified \
                or self._unseen.get(part, 0) >= 2:
            return False
        self._verified.add(key)
        belief = self.world.belief(part)
        P = self.values.get(a.pos)
        if P is None or belief.state != "on_table" or not belief.stable_class:
            return False
        out = self._look_in_place(part, P, float(self.kb.table.height), belief.stable_class)
        if not out.ok:
            self._unseen[part] = self._unseen.get(part, 0) + 1
            self.log(f"[sense] {part} not seen again where it was located "
                     f"({out.failure.reason})")
            with self._planning():
                self.result.replans += 1
                self._relocate_before(a, part, "not seen again before the pickup")
            return True
        Q = np.asarray(out.observations["located"].world_from_object, dtype=float)
        dp = float(np.linalg.norm(Q[:2, 3] - np.asarray(P)[:2, 3]))
        dang = rotation_error_deg(self.kb.part(part).symmetry, Q, P)   # the axis line
        if dp <= VERIFY_POS_TOL and dang <= VERIFY_ANG_TOL:
            self.log(f"[sense] {part} is still where it was located ({1000 * dp:.1f} mm, "
                     f"{dang:.1f} deg)")
            return False
        with self._planning():
            self.result.replans += 1
            self.log(f"[sense] {part} moved since it was located: {1000 * dp:.1f} mm, "
                     f"{dang:.1f} deg; its pickup is planned again at the new pose")
            self.values[a.pos] = Q
            self.world.located(part, Q, belief.stable_class, False,
                               bound=getattr(out.observations["located"], "position_bound", 0.0))
            if a.origin != "regrasp":
                self.values.pop(a.grasp, None)
        return True

    def _sense_in_fixture(self, fx: ExecAction, FT: np.ndarray, after_jam: bool = False) -> None:
        """Measure the clamped part before anything is mated with it (a sensing action issued
        because it is needed): the seat and the fixed jaw fix FTm in all but one direction,
        along the jaws, where the release can leave the part millimetres off the plan. After
        a jam it is measured again, re-clamped (_measure_jammed_holders); found out of its
        clamped pose then, the run ends with that reason."""
        from iras.geometry.placements import down_face

        part, fixture = fx.part, fx.fixture
        seat = self.kb.fixture(fixture).faces["seat"]
        W = _fixture_frame(self._fixture_poses[fx.id])
        support_z = float((W @ np.append(np.asarray(seat.normal) * seat.offset, 1.0))[2])
        out = self._look_in_place(part, FT, support_z, down_face(part, FT))
        if not out.ok:
            if after_jam:
                raise ExecutionFailed(f"jam: {part} not measured in {fixture} after the jammed "
                                      f"insertion ({out.failure.reason})")
            self.log(f"[sense] {part} in {fixture}: not measured ({out.failure.reason}); "
                     "mating aims at the planned FTm")
            return
        P = np.asarray(out.observations["located"].world_from_object, dtype=float)
        jaws = W[:3, 1]                       # the fixture's y: along the jaw faces
        along = float((P[:3, 3] - FT[:3, 3]) @ jaws)
        across = P[:3, 3] - FT[:3, 3] - along * jaws
        across[2] = 0.0
        # the turn between the measured and the planned pose (the jaws fix it), modulo the
        # part's symmetry (half turns for the block)
        turn = rotation_error_deg(self.kb.part(part).symmetry, P, FT)
        off = float(np.linalg.norm(across))
        if abs(along) > FIXTURE_SHIFT_MAX or off > FIXTURE_ACROSS_MAX \
                or turn > FIXTURE_TURN_MAX:
            seen = (f"measured {1000 * along:.1f} mm along and "
                    f"{1000 * off:.1f} mm across the jaws from FTm, "
                    f"turned {turn:.1f} deg")
            if after_jam:
                raise ExecutionFailed(f"jam: {part} was dragged out of its clamped pose by the "
                                      f"jammed insertion ({seen})")
            self.log(f"[sense] {part} in {fixture}: {seen}; implausible for a clamped part: "
                     "mating aims at the planned FTm")
            return
        sensed = np.array(FT, dtype=float)
        sensed[:3, 3] += along * jaws         # the jaws and the seat fix the rest
        self.world.fixtured(part, sensed)
        self.values[fx.fpos] = sensed          # FPos is bound to what was measured
        self.log(f"[sense] {part} in {fixture}: {1000 * along:+.1f} mm along the jaws from "
                 f"FTm ({1000 * off:.1f} mm across, turned {turn:.1f} deg); mating uses the "
                 "sensed pose")


def _fixture_frame(fp) -> np.ndarray:
    """The fixture's frame in the world (of a FixturePose)."""
    return np.asarray(fp.world_from_fixture, dtype=float)
