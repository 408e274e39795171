"""The assembly execution planner (Sec. VIII), interleaved with execution.

It takes the task plan (a family of plans, independent of where the parts landed) and:
  1. issues sensing actions for parts as they are needed (the plan's locate actions, and new
     ones when a monitored failure says a part is not where it was believed); the clamped
     part is measured before anything is mated with it (and again after a jam), and a
     cylinder is looked at again just before its pickup (its grasp width cannot show that it
     moved);
  2. applies reachable / mate_reachable to the located parts, turning them into arc
     constraints on the plan's variable network (Fig. 14(c));
  3. when no permissible grasp lets a part go from where it lies to where it is needed, plans a
     regrasp chain as a shortest path in the part's grasp-placement graph (G* from kb/, with
     P0 and Pf added per task) and inserts the putdown/pickup actions and new planning
     variables into both networks, putdowns only into the reserved free region;
  4. schedules: among actions with no unexecuted prior_to predecessor, the one preceding the
     most others (iras.execution.scheduler); executed actions leave the network;
  5. updates the world description after each action (iras.execution.world);
  6. on a monitored failure (missed pickup, part moved, drop, changed grasp, jam) re-locates
     and replans the affected steps without discarding the rest of the plan.
Steps it adds never clobber planned steps: regrasp putdowns go only to the reserved region,
leave the gripper open, and are ordered before the action that needed them.

It never reads the simulator: poses come from the locator (vision) and from kb geometry.
"""

from __future__ import annotations

import contextlib
import itertools
import time
from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np

# the geometry the planning uses, loaded with the planner (code loading is not planning time)
import iras.execution.regrasp  # noqa: F401
import iras.geometry.fixture  # noqa: F401
import iras.geometry.grasps  # noqa: F401
import iras.geometry.placements  # noqa: F401
import iras.geometry.reach  # noqa: F401
import iras.geometry.regrasp_graph  # noqa: F401
from iras.execution import steps as S
from iras.execution.actions import ExecAction, ExecPlan, from_task_plan
from iras.execution.scheduler import PriorToNetwork
from iras.execution.world import World
from iras.geometry.transforms import rotation_error_deg
from iras.kb import get_kb
from iras.planning.plan import TaskPlan

FIXTURE_SHIFT_MAX = 0.03     # m: a clamped part measured farther along the jaws is a misreading
FIXTURE_ACROSS_MAX = 0.004   # m: ... or across them (the fixed jaw fixes that direction)
FIXTURE_TURN_MAX = 4.0       # degrees: ... or turned about the vertical (the jaws fix that)
VERIFY_POS_TOL = 0.002       # m: a part seen again this close to where it was located is there
VERIFY_ANG_TOL = 3.0         # degrees (its axis)


@dataclass(frozen=True)
class Arc:
    """An arc constraint of Fig. 14(c): the permissible (grasp, pose) pairs of two variables."""

    grasp_var: str
    pose_var: str
    allowed: tuple[str, ...]
    why: str


@dataclass
class ExecResult:
    """What happened: executed actions, counts, times and, on failure, the reason."""

    ok: bool
    executed: list[str] = field(default_factory=list)
    sensing_requests: int = 0
    regrasps: dict[str, int] = field(default_factory=dict)
    replans: int = 0
    planning_cpu_seconds: float = 0.0
    planning_seconds: float = 0.0
    execution_seconds: float = 0.0
    failure: str | None = None
    arcs: list[Arc] = field(default_factory=list)
    log: list[str] = field(default_factory=list)
    touching: list[str] = field(default_factory=list)


MAX_CHAINS = 3       # regrasp chains per part before the execution planner gives up
REPLANNED = object()  # an action's handler changed the plan instead of running: schedule again


class ExecutionFailed(Exception):
    """The execution planner gave up; the message says why."""


class ExecutionPlanner:
    """Particularise a TaskPlan to the cell and run it through the execution monitor."""

    def __init__(self, task_plan: TaskPlan, monitor, kb=None, log: Callable[[str], None] | None = None,
                 max_replans: int = 6, max_actions: int = 60):
        self.kb = kb or get_kb()
        self.task_plan = task_plan
        self.plan: ExecPlan = from_task_plan(task_plan)
        self.monitor = monitor
        self._log_fn = log
        self.max_replans = max_replans
        self.max_actions = max_actions
        self.net = PriorToNetwork()
        for aid in self.plan.actions:
            self.net.add_action(aid)
        for b, a in self.plan.prior_to:
            self.net.add_edge(b, a)
        self.values: dict[str, Any] = {}
        parts = sorted({a.part for a in self.plan.actions.values()})
        self.world = World.initial(parts)
        self.result = ExecResult(ok=False)
        self._ids = itertools.count(1)
        self._vars = itertools.count(self._first_free_index())
        # (action id, pose variable) -> grasps whose motions failed there
        self._arm_home = False
        self._excluded: dict[tuple[str, str | None], set[str]] = {}
        self._chains: dict[str, int] = {}             # part -> regrasp chains inserted
        self._verified: set[tuple[str, str | None]] = set()   # pickups looked at again
        self._unseen: dict[str, int] = {}    # part -> looks again that did not find it
        self._jammed: set[str] = set()       # holders to measure again after a jam
        self._fixture_of: dict[str, str] = {}  # part -> the fixture it was clamped in
        self._bind_fixture_poses()

    # -- bookkeeping --------------------------------------------------------------------------
    def log(self, line: str) -> None:
        self.result.log.append(line)
        if self._log_fn:
            self._log_fn(line)

    def _first_free_index(self) -> int:
        n = 0
        for v in self.task_plan.variables:
            tail = v.name.rsplit("_", 1)[-1]
            if tail.isdigit():
                n = max(n, int(tail))
        return n + 1

    def _new_var(self, stem: str) -> str:
        return f"{stem}_{next(self._vars)}"

    def _new_id(self, kind: str) -> str:
        return f"x{next(self._ids)}_{kind}"

    def _bind_fixture_poses(self) -> None:
        """fpos_0 / fpos_1 are fixed by the kb geometry (Sec. V): PTm and FTm."""
        from iras.geometry.fixture import fixture_pose

        for a in self.plan.actions.values():
            if a.kind == "fixture":
                fp = fixture_pose(self.kb, a.part, a.fixture)
                self._fixture_pose = fp
                if a.pos:
                    self.values[a.pos] = fp.world_from_object_placed
                if a.fpos:
                    self.values[a.fpos] = fp.world_from_object_fixtured

    # -- the loop -----------------------------------------------------------------------------
    def run(self) -> ExecResult:
        """Execute the plan to the end or until recovery gives up."""
        t_start = time.perf_counter()
        try:
            while True:
                aid = self._schedule()
                if aid is None:
                    break
                if len(self.result.executed) >= self.max_actions:
                    raise ExecutionFailed(f"action limit: more than {self.max_actions} actions "
                                          "executed without reaching the goal")
                act = self.plan.actions[aid]
                outcome = self._do(act)
                if outcome is REPLANNED:
                    continue
                if outcome.ok:
                    self.net.remove(aid)
                    self.result.executed.append(self._executed_text(act))
                    continue
                self._recover(act, outcome)
            if self.net.actions:
                raise ExecutionFailed(f"no action can run: {len(self.net.actions)} left")
            self.result.ok = True
        except ExecutionFailed as exc:
            self.result.failure = str(exc)
            self.log(f"[fail] {exc}")
        wall = time.perf_counter() - t_start
        self.result.execution_seconds = max(wall - self.result.planning_seconds, 0.0)
        return self.result

    def _schedule(self) -> str | None:
        """The Sec. VIII rule; while a part is held, only actions on that part are eligible
        (the camera and the arm are busy: a locate in between would move the held part)."""
        held = self.world.holding
        if held is None:
            return self.net.next_action()
        return self.net.next_action(lambda a: self.plan.actions[a].part == held)

    def _executed_text(self, a: ExecAction) -> str:
        return a.describe(self.values)

    # -- planning time ------------------------------------------------------------------------
    @contextlib.contextmanager
    def _planning(self):
        """Count the enclosed work as execution planning (CPU and wall time)."""
        c0, w0 = time.process_time(), time.perf_counter()
        try:
            yield
        finally:
            self.result.planning_cpu_seconds += time.process_time() - c0
            self.result.planning_seconds += time.perf_counter() - w0

    # -- doing actions ------------------------------------------------------------------------
    def _do(self, a: ExecAction):
        handler = getattr(self, f"_do_{a.kind}")
        return handler(a)

    def _run_step(self, a: ExecAction, step) -> Any:
        self._arm_home = False
        out = self.monitor.run(step)
        status = "ok" if out.ok else f"FAILED ({out.failure.kind}: {out.failure.reason})"
        self.log(f"[exec] {a.describe(self.values)}: {status}")
        return out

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

    def _measure_jammed_holders(self) -> None:
        """After a jam, measure the clamped holder again once the gripper is empty (the
        recovery's locate of the set-down part): backing a wedged peg out can drag it."""
        if self.world.holding is not None:
            return
        for holder in sorted(self._jammed):
            self._jammed.discard(holder)
            if self.world.belief(holder).state == "fixtured":
                self._sense_in_fixture(holder, self._fixture_of.get(holder, "clamp"),
                                       self._fixture_pose.world_from_object_fixtured,
                                       after_jam=True)

    def _do_locate(self, a: ExecAction):
        self._measure_jammed_holders()
        self.result.sensing_requests += 1
        # the overhead camera must see the table: take the arm out of its view first
        self._clear_arm()
        out = self._run_step(a, S.Locate(a.part))
        if not out.ok:
            return out
        found = out.observations["located"]
        pose = getattr(found, "pose", None)
        if pose is None:
            pose = getattr(found, "world_from_object")
        cls = getattr(found, "stable_class", None)
        touching = getattr(found, "touching", ())
        if isinstance(touching, bool):
            touching = ("another part",) if touching else ()
        self.world.located(a.part, pose, cls, bool(touching))
        if a.pos:
            self.values[a.pos] = np.asarray(pose, dtype=float)
        p = np.asarray(pose)[:3, 3]
        yaw = np.degrees(np.arctan2(pose[1][0], pose[0][0]))
        self.log(f"[sense] {a.part} is in stable pose class {cls} at "
                 f"({p[0]:.4f}, {p[1]:.4f}) m, yaw {yaw:.1f} deg")
        if touching:
            self.result.touching.append(a.part)
            self.log(f"[sense] {a.part} touches {', '.join(touching)}: its estimate may be off; "
                     "the pickup's gripper width will confirm it")
        return out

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
                        width=g.width)
        out = self._run_step(a, step)
        if out.ok:
            self.world.picked(a.part, grasp_name)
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
        Q = np.asarray(out.observations["located"].pose, dtype=float)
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
            self.world.located(part, Q, belief.stable_class, False)
            if a.origin != "regrasp":
                self.values.pop(a.grasp, None)
        return True

    def _do_putdown(self, a: ExecAction):
        P = self._as_held(a.part, self.values[a.pos], a)
        self._transit_high(a)
        out = self._run_step(a, S.Putdown(a.part, P))
        if out.ok:
            from iras.geometry.placements import pose_class

            self.world.put_down(a.part, P, pose_class(a.part, P).name)
        return out

    def _do_fixture(self, a: ExecAction):
        from iras.geometry.reach import clamp_approach_point

        fp = self._fixture_pose
        PT, FT = self.values[a.pos], self.values[a.fpos]
        PT = self._as_held(a.part, PT, a)
        FT = self._as_held(a.part, FT, a)
        self._transit_high(a)
        step = S.Fixture(a.part, PT, FT, clamp_approach_point(self.kb, fp),
                         jaw_opening=getattr(fp, "jaw_opening", None))
        out = self._run_step(a, step)
        if out.ok:
            self.world.fixtured(a.part, FT)
            self.log(f"[exec] {a.part} clamped in {a.fixture} (jaw opening "
                     f"{1000 * out.observations.get('clamp_opening', float('nan')):.1f} mm)")
            self._fixture_of[a.part] = a.fixture
            self._sense_in_fixture(a.part, a.fixture, FT)
        return out

    def _sense_in_fixture(self, part: str, fixture: str, FT: np.ndarray,
                          after_jam: bool = False) -> None:
        """Measure the clamped part before anything is mated with it (a sensing action issued
        because it is needed): the seat and the fixed jaw fix FTm in all but one direction,
        along the jaws, where the release can leave the part millimetres off the plan. After
        a jam it is measured again (backing a wedged peg out can drag it); found out of its
        clamped pose then, the run ends with that reason."""
        from iras.geometry.fixture import world_from_clamp
        from iras.geometry.placements import down_face

        seat = self.kb.clamp.faces["seat"]
        W = world_from_clamp(self.kb)
        support_z = float((W @ np.append(np.asarray(seat.normal) * seat.offset, 1.0))[2])
        out = self._look_in_place(part, FT, support_z, down_face(part, FT))
        if not out.ok:
            if after_jam:
                raise ExecutionFailed(f"jam: {part} not measured in {fixture} after the jammed "
                                      f"insertion ({out.failure.reason})")
            self.log(f"[sense] {part} in {fixture}: not measured ({out.failure.reason}); "
                     "mating aims at the planned FTm")
            return
        P = np.asarray(out.observations["located"].pose, dtype=float)
        jaws = W[:3, 1]                       # the clamp's y: along the jaw faces
        along = float((P[:3, 3] - FT[:3, 3]) @ jaws)
        across = P[:3, 3] - FT[:3, 3] - along * jaws
        across[2] = 0.0
        # the turn between the measured and the planned pose (the jaws fix it), modulo the
        # part's symmetry (half turns for the block)
        turn = rotation_error_deg(self.kb.part(part).symmetry, P, FT)
        if abs(along) > FIXTURE_SHIFT_MAX or np.linalg.norm(across) > FIXTURE_ACROSS_MAX \
                or turn > FIXTURE_TURN_MAX:
            seen = (f"measured {1000 * along:.1f} mm along and "
                    f"{1000 * np.linalg.norm(across):.1f} mm across the jaws from FTm, "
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
        self.log(f"[sense] {part} in {fixture}: {1000 * along:+.1f} mm along the jaws from "
                 f"FTm ({1000 * np.linalg.norm(across):.1f} mm across); mating uses the "
                 "sensed pose")

    def _do_unfixture(self, a: ExecAction):
        out = self._run_step(a, S.Unfixture(a.part))
        if out.ok:
            self.world.unfixtured(a.part)
        return out

    def _do_assemble(self, a: ExecAction):
        from iras.geometry.reach import mated_peg_pose

        self._measure_jammed_holders()
        holder = self.world.belief(a.holder)
        if holder.pose is None:
            raise ExecutionFailed(f"assemble: the pose of {a.holder} is not known")
        mate = self._mate(a.part)
        Wb = holder.pose
        v = Wb[:3, :3] @ np.asarray(mate["mate_vector"], dtype=float)
        mated = self._as_held(a.part, mated_peg_pose(Wb), a)
        self._transit_high(a)
        step = S.Assemble(a.part, a.holder, mated, v / np.linalg.norm(v),
                          float(mate.get("approach_distance", 0.05)))
        out = self._run_step(a, step)
        if out.ok:
            self.world.assembled(a.part, a.holder, step.world_from_object)
        return out

    def _mate(self, inserted: str) -> dict:
        for m in self.kb.mates.values():
            if m.get("inserted") == inserted:
                return m
        raise ExecutionFailed(f"no mate record for {inserted} in kb/parts.toml")

    # -- kinematic constraints and regrasping (items 2 and 3) ---------------------------------
    def _consumer(self, a: ExecAction) -> ExecAction | None:
        """The pending action that needs the part held with a's grasp (fixture, assemble...)."""
        for b in self.plan.actions.values():
            if b.id != a.id and b.grasp == a.grasp and b.id in self.net.actions \
                    and b.kind in ("fixture", "assemble", "putdown"):
                return b
        return None

    def _feasible_at(self, consumer: ExecAction | None, names: list[str]) -> tuple[list[str], str]:
        """The grasps (goal-frame names) with which the consumer's motion is feasible."""
        if consumer is None:
            return list(names), "no later action constrains the grasp"
        if consumer.kind == "fixture":
            P = self._fixture_pose.world_from_object_placed
            return (_feasible_names("fixture", names, P, self._fixture_pose),
                    f"reachable(Grasp, {consumer.pos}, clamp approach point)")
        if consumer.kind == "assemble":
            Wb = self._holder_pose(consumer)
            return (_feasible_names("mate", names, Wb),
                    f"mate_reachable(Grasp, {consumer.holder} pose, MateTm, MateVector)")
        if consumer.kind == "putdown":
            P = self.values.get(consumer.pos)
            if P is None:
                return list(names), "putdown pose not yet chosen"
            return (_feasible_names("place", names, P),
                    f"reachable(Grasp, {consumer.pos}, approach)")
        return list(names), ""

    def _holder_pose(self, consumer: ExecAction) -> np.ndarray:
        holder = self.world.belief(consumer.holder)
        if holder.pose is not None:
            return holder.pose
        return self._fixture_pose.world_from_object_fixtured

    def _choose_grasp(self, a: ExecAction) -> str | None:
        """Bind a's grasp through the arc constraints, or insert a regrasp chain (None).

        Grasps are named in the frame of the pose they are used at; for a symmetric part the
        same physical grasp has several names (iras.geometry.grasps.grasp_classes), so the
        arcs grasp/pos (where it lies) and grasp/target (where it is needed) meet by class.
        """
        from iras.geometry import reach
        from iras.geometry.grasps import grasp_classes, grasps

        if a.pos not in self.values:
            raise ExecutionFailed(f"pickup of {a.part}: its pose {a.pos} was never sensed")
        preset = self.values.get(a.grasp)
        P = _canonical(a.part, self.values[a.pos])
        excluded = self._excluded.get((a.id, a.pos), set())
        cls = grasp_classes(a.part)
        by_name = {g.name: g for g in grasps(a.part)}
        labels = self.plan.labels.get(a.grasp) or list(by_name)
        label_cls = {cls[n] for n in labels}
        if isinstance(preset, str):          # a regrasp step: its grasp was planned
            cand = [preset]
        else:
            cand = [n for n in by_name if cls[n] in label_cls]
        cand = [n for n in cand if n not in excluded]
        here_res = reach.reachable_many([by_name[n] for n in cand], P)
        here = [n for n, r in zip(cand, here_res) if r.ok]
        consumer = self._consumer(a)
        there, why = self._feasible_at(consumer, labels if not isinstance(preset, str)
                                       else [n for n in by_name if cls[n] == cls[preset]])
        there_cls = {cls[n] for n in there}
        ok = [n for n in here if cls[n] in there_cls]
        self.result.arcs.append(Arc(a.grasp, a.pos, tuple(here), "reachable where it lies"))
        if consumer is not None:
            self.result.arcs.append(Arc(a.grasp, consumer.pos or consumer.fpos or "?",
                                        tuple(there), why))
        self.log(f"[plan] arc {a.grasp}/{a.pos}: {len(here)} of {len(cand)} permissible grasps "
                 f"reachable where {a.part} lies; arc {a.grasp}/"
                 f"{consumer.kind if consumer else '-'}: {len(there)} feasible; "
                 f"common: {len(ok)}")
        if ok:
            choice = self._prefer(ok, here_res, cand)
            self.log(f"[plan] {a.grasp} = {choice}")
            return choice
        if isinstance(preset, str):
            raise ExecutionFailed(f"regrasp step {a.id}: planned grasp {preset} is no longer "
                                  f"feasible for {a.part} at {a.pos}")
        others = [n for n in by_name if n not in excluded and n not in cand]
        start = here + [n for n, r in zip(others, reach.reachable_many(
            [by_name[n] for n in others], P)) if r.ok]
        self._insert_regrasp(a, P, there, consumer, [by_name[n] for n in start])
        return None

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
        feasible, _ = self._feasible_at(consumer, same)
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

    @staticmethod
    def _prefer(ok: list[str], results, labels: list[str]) -> str:
        """Among feasible grasps, prefer the one with the smallest joint excursion; ties by name."""
        by = dict(zip(labels, results))

        def cost(n: str) -> tuple[float, str]:
            r = by.get(n)
            if r is None or r.q_grasp is None:
                return (1e9, n)
            return (float(np.abs(r.q_grasp[3:]).sum()), n)

        return min(ok, key=cost)

    def _insert_regrasp(self, a: ExecAction, P0: np.ndarray, goal_grasps: list[str],
                        consumer: ExecAction | None, start_grasps=None) -> None:
        """Item 3: a shortest path in the grasp-placement graph, inserted before `a`."""
        from iras.execution.regrasp import plan_chain

        if not goal_grasps:
            raise ExecutionFailed(
                f"no grasp of {a.part} makes {consumer.kind if consumer else 'the next action'} "
                "feasible: the goal vertex Pf has no arcs")
        self._chains[a.part] = self._chains.get(a.part, 0) + 1
        if self._chains[a.part] > MAX_CHAINS:
            raise ExecutionFailed(f"regrasp of {a.part}: gave up after {MAX_CHAINS} regrasp "
                                  "chains that did not lead to a feasible grasp")
        chain = plan_chain(a.part, P0, goal_grasps, self.kb, start_grasps)
        if not chain.ok:
            raise ExecutionFailed(f"regrasp of {a.part}: {chain.reason}")
        self.result.regrasps[a.part] = self.result.regrasps.get(a.part, 0) + len(chain.steps)
        self.log(f"[plan] no permissible grasp takes {a.part} from {a.pos} to "
                 f"{consumer.kind if consumer else 'its goal'}: regrasp with "
                 f"{len(chain.steps)} putdown(s) in the reserved region")
        prev_pos = a.pos
        prev_id = None
        first = None
        for k, (gname, pose, cls) in enumerate(chain.steps):  # cls: the placement vertex
            gv, pv = self._new_var("grasp"), self._new_var("pos")
            self.values[gv] = gname
            self.values[pv] = pose
            pick = ExecAction(self._new_id("pickup"), "pickup", a.part, grasp=gv, pos=prev_pos,
                              origin="regrasp", why=f"regrasp {k + 1} of {len(chain.steps)}")
            put = ExecAction(self._new_id("putdown"), "putdown", a.part, grasp=gv, pos=pv,
                             origin="regrasp", why=f"into the reserved region as {cls}")
            for x in (pick, put):
                self.plan.actions[x.id] = x
                self.net.add_action(x.id)
            if prev_id:
                self.net.add_edge(prev_id, pick.id)
            self.net.add_edge(pick.id, put.id)
            first = first or pick.id
            prev_id = put.id
            prev_pos = pv
            self.log(f"[plan]   {pick.describe(self.values)} then putdown as {cls} "
                     f"({gv} = {gname}, {pv} in the reserved region)")
        # the chain replaces the link pos -> grasp of Fig. 14(b): `a` now starts from the last
        # putdown; its grasp stays a variable with its label set
        for pred in self.net.predecessors(a.id):
            if pred != prev_id and first:
                self.net.add_edge(pred, first)
        self.net.add_edge(prev_id, a.id)  # type: ignore[arg-type]
        a.pos = prev_pos

    # -- recovery (item 6) --------------------------------------------------------------------
    def _recover(self, a: ExecAction, outcome) -> None:
        f = outcome.failure
        self.result.replans += 1
        if self.result.replans > self.max_replans:
            raise ExecutionFailed(f"{f.kind}: {f.reason} (gave up after {self.max_replans} "
                                  "replans)")
        with self._planning():
            self.log(f"[recover] {a.describe(self.values)} failed: {f.kind}; replanning")
            if f.kind in ("missed_grasp", "part_moved", "dropped") and a.kind == "pickup":
                self._relocate_before(a, a.part, f.kind)
            elif f.kind == "dropped":
                self._pick_again_before(a, f.kind)
            elif f.kind == "jam" and a.kind == "assemble":
                self._regrip_before(a, "a jam")
                self._jammed.add(a.holder)      # measure the holder again before mating
            elif f.kind == "grasp_changed" and a.kind in ("putdown", "fixture", "assemble"):
                # still held, but not as planned: its pose in the hand is unknown
                self._regrip_before(a, "a changed grasp")
            elif f.kind in ("unreachable", "collision") and a.kind == "pickup":
                g = self.values.pop(a.grasp, None)
                if g:
                    self._excluded.setdefault((a.id, a.pos), set()).add(g)
            elif f.kind == "not_found" and a.kind == "locate":
                self.monitor.run(S.MoveHome())
            else:
                raise ExecutionFailed(f"{f.kind}: {f.reason}")

    def _drop_pending_chain(self, part: str) -> None:
        for aid in list(self.net.actions):
            x = self.plan.actions[aid]
            if x.part == part and x.origin == "regrasp":
                self.net.remove(aid)

    def _task_pickup(self, part: str) -> ExecAction | None:
        for aid in self.net.actions:
            x = self.plan.actions[aid]
            if x.kind == "pickup" and x.part == part and x.origin != "regrasp":
                return x
        return None

    def _relocate_before(self, a: ExecAction, part: str, why: str) -> None:
        """The part is not where it was believed: sense it again, then redo the pickup."""
        self.world.lost(part, why)
        self._drop_pending_chain(part)
        target = self._task_pickup(part) or a
        if target is not a and a.id in self.net.actions:
            self.net.remove(a.id)
        pv = self._new_var("pos")
        loc = ExecAction(self._new_id("locate"), "locate", part, pos=pv, origin="recovery",
                         why=f"re-sense after {why}")
        self.plan.actions[loc.id] = loc
        self.net.add_action(loc.id)
        self.net.add_edge(loc.id, target.id)
        target.pos = pv
        if not isinstance(self.values.get(target.grasp), str) or target.origin != "regrasp":
            self.values.pop(target.grasp, None)
        self.log(f"[recover] locate({part}) again, then {target.describe(self.values)}")

    def _pick_again_before(self, a: ExecAction, why: str) -> None:
        """The held part fell during a transfer: sense it and pick it up again before `a`."""
        part = a.part
        self.world.lost(part, why)
        pv, gv = self._new_var("pos"), a.grasp or self._new_var("grasp")
        loc = ExecAction(self._new_id("locate"), "locate", part, pos=pv, origin="recovery",
                         why=f"re-sense after {why}")
        pick = ExecAction(self._new_id("pickup"), "pickup", part, grasp=gv, pos=pv,
                          origin="recovery", why="pick up again")
        self.values.pop(gv, None)
        for x in (loc, pick):
            self.plan.actions[x.id] = x
            self.net.add_action(x.id)
        self.net.add_edge(loc.id, pick.id)
        self.net.add_edge(pick.id, a.id)
        self.log(f"[recover] locate({part}), then pickup({part}, {gv}, {pv}) before {a.kind}")

    def _regrip_before(self, a: ExecAction, why: str = "a jam") -> None:
        """A jam or a changed grasp: put the part down in the reserved region, sense it, and
        grasp it afresh before `a`."""
        from iras.execution.regrasp import putdown_spot

        part = a.part
        pose = putdown_spot(part, self.world.belief(part), self.kb, self.values.get(a.grasp))
        if pose is None:
            raise ExecutionFailed(f"after {why}: no placement in the reserved region accepts "
                                  f"{part} held with {self.values.get(a.grasp)}")
        pv_put, pv_loc = self._new_var("pos"), self._new_var("pos")
        gv = self._new_var("grasp")
        self.values[pv_put] = pose
        put = ExecAction(self._new_id("putdown"), "putdown", part, grasp=a.grasp, pos=pv_put,
                         origin="recovery", why=f"set down after {why}")
        loc = ExecAction(self._new_id("locate"), "locate", part, pos=pv_loc, origin="recovery",
                         why=f"re-sense after {why}")
        pick = ExecAction(self._new_id("pickup"), "pickup", part, grasp=gv, pos=pv_loc,
                          origin="recovery", why=f"grasp afresh after {why}")
        self.plan.labels[gv] = self.plan.labels.get(a.grasp, [])
        a.grasp = gv
        for x in (put, loc, pick):
            self.plan.actions[x.id] = x
            self.net.add_action(x.id)
        self.net.add_edge(put.id, loc.id)
        self.net.add_edge(loc.id, pick.id)
        self.net.add_edge(pick.id, a.id)
        self.log(f"[recover] {why}: putdown({part}) in the reserved region, locate, pickup "
                 "again")


_FEASIBLE: dict[tuple[str, str, bytes], bool] = {}


def _feasible_names(kind: str, names: list[str], pose: np.ndarray, fixture_pose=None) -> list[str]:
    """The names whose grasps pass the kinematic check of `kind` (fixture, mate, place) at
    `pose`, memoised: the fixture and mating targets are fixed by kb geometry (Sec. V), so in
    one process these checks repeat exactly (key: grasp and the pose's bytes). The misses are
    checked in one vectorised call (reach.*_reachable_many)."""
    from iras.geometry import reach
    from iras.geometry.grasps import grasp

    P = np.asarray(pose, dtype=float)
    at = P.tobytes()
    todo = [n for n in dict.fromkeys(names) if (kind, n, at) not in _FEASIBLE]
    if todo:
        gs = [grasp(n) for n in todo]
        if kind == "fixture":
            oks = reach.fixture_reachable_many(gs, fixture_pose)
        elif kind == "mate":
            oks = reach.mate_reachable_many(gs, P)
        else:
            oks = [r.ok for r in reach.reachable_many(gs, P, reasons=False)]
        if len(_FEASIBLE) > 20_000:
            _FEASIBLE.clear()
        for n, ok in zip(todo, oks):
            _FEASIBLE[(kind, n, at)] = bool(ok)
    return [n for n in names if _FEASIBLE[(kind, n, at)]]


def _canonical(part: str, P: np.ndarray) -> np.ndarray:
    from iras.geometry.grasps import canonical_pose

    return canonical_pose(part, np.asarray(P, dtype=float))
