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
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

# the geometry the planning uses, loaded with the planner (code loading is not planning time)
import iras.execution.regrasp
import iras.geometry.fixture
import iras.geometry.grasps
import iras.geometry.placements
import iras.geometry.reach
import iras.geometry.regrasp_graph  # noqa: F401
from iras.execution import constraints as C
from iras.execution import steps as S
from iras.execution import templates as T
from iras.execution.actions import ExecAction, ExecPlan, from_task_plan
from iras.execution.constraints import Arc, Constraint, consistent
from iras.execution.scheduler import PriorToNetwork
from iras.execution.world import World
from iras.geometry.transforms import rotation_error_deg
from iras.kb import get_kb
from iras.planning.plan import TaskPlan
from iras.planning.pterm import text

FIXTURE_SHIFT_MAX = 0.03     # m: a clamped part measured farther along the jaws is a misreading
FIXTURE_ACROSS_MAX = 0.004   # m: ... or across them (the fixed jaw fixes that direction)
FIXTURE_TURN_MAX = 4.0       # degrees: ... or turned about the vertical (the jaws fix that)
VERIFY_POS_TOL = 0.002       # m: a part seen again this close to where it was located is there
VERIFY_ANG_TOL = 3.0         # degrees (its axis)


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


# how each action of the rule set is carried out (issue 13 will name motion primitives in the
# Template); feasibility is not decided here but by the constraints (iras.execution.constraints)
HANDLERS = {"locate": "_do_locate", "pickup": "_do_pickup", "putdown": "_do_putdown",
            "fixture": "_do_fixture", "unfixture": "_do_unfixture", "assemble": "_do_assemble"}

MAX_CHAINS = 3       # regrasp chains per part before the execution planner gives up
REPLANNED = object()  # an action's handler changed the plan instead of running: schedule again


class ExecutionFailed(Exception):
    """The execution planner gave up; the message says why."""


class ExecutionPlanner:
    """Particularise a TaskPlan to the cell and run it through the execution monitor."""

    def __init__(self, task_plan: TaskPlan, monitor, kb=None, log: Callable[[str], None] | None = None,
                 max_replans: int = 6, max_actions: int = 60, rules=None, engine=None):
        self.kb = kb or get_kb()
        # the engine session the constraints are evaluated in: one per process and rules
        # folder (iras.planning.api.context), unless one is given
        if engine is None:
            from iras.planning.api import context

            engine = context(rules).engine
        self.engine = engine
        self._has_cost_rule = engine.solve_once(engine.parse_goal(
            "current_predicate(constraint_cost/2)")[0])
        self.task_plan = task_plan
        self.plan: ExecPlan = from_task_plan(task_plan, known=HANDLERS)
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
        self._fixture_of: dict[str, ExecAction] = {}  # part -> the action that clamped it
        self._fixture_poses: dict[str, Any] = {}      # fixture action id -> its FixturePose
        self.cons: dict[str, list[Constraint]] = _constraints_by_action(task_plan)
        self.evaluator = C.Evaluator(engine, C.transforms(task_plan), C.fixed_values(task_plan))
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
        from iras.geometry.assembly import fixturings
        from iras.geometry.fixture import fixture_pose

        fixturing = {(f.part, f.fixture) for f in fixturings(self.kb)}
        for a in self.plan.actions.values():
            # an action on a part in a fixture the kb has a fixturing entry for
            if (a.part, a.fixture) in fixturing and a.fpos is not None:
                fp = fixture_pose(self.kb, a.part, a.fixture)
                self._fixture_poses[a.id] = fp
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
        return getattr(self, HANDLERS[a.kind])(a)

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
            fx = self._fixture_of.get(holder)
            if self.world.belief(holder).state == "fixtured" and fx is not None:
                self._sense_in_fixture(fx, self._fixture_poses[fx.id].world_from_object_fixtured,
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
            pose = found.world_from_object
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
        from iras.geometry.reach import fixture_approach_point

        fp = self._fixture_poses[a.id]
        PT, FT = self.values[a.pos], self.values[a.fpos]
        PT = self._as_held(a.part, PT, a)
        FT = self._as_held(a.part, FT, a)
        self._transit_high(a)
        step = S.Fixture(a.part, PT, FT, fixture_approach_point(self.kb, fp),
                         jaw_opening=getattr(fp, "jaw_opening", None))
        out = self._run_step(a, step)
        if out.ok:
            self.world.fixtured(a.part, FT)
            self.values[a.fpos] = np.asarray(FT, dtype=float)   # where it is now held
            self.log(f"[exec] {a.part} clamped in {a.fixture} (jaw opening "
                     f"{1000 * out.observations.get('jaw_opening', float('nan')):.1f} mm)")
            self._fixture_of[a.part] = a
            self._sense_in_fixture(a, FT)
        return out

    def _sense_in_fixture(self, fx: ExecAction, FT: np.ndarray, after_jam: bool = False) -> None:
        """Measure the clamped part before anything is mated with it (a sensing action issued
        because it is needed): the seat and the fixed jaw fix FTm in all but one direction,
        along the jaws, where the release can leave the part millimetres off the plan. After
        a jam it is measured again (backing a wedged peg out can drag it); found out of its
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
        P = np.asarray(out.observations["located"].pose, dtype=float)
        jaws = W[:3, 1]                       # the fixture's y: along the jaw faces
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
        self.values[fx.fpos] = sensed          # FPos is bound to what was measured
        self.log(f"[sense] {part} in {fixture}: {1000 * along:+.1f} mm along the jaws from "
                 f"FTm ({1000 * np.linalg.norm(across):.1f} mm across); mating uses the "
                 "sensed pose")

    def _do_unfixture(self, a: ExecAction):
        out = self._run_step(a, S.Unfixture(a.part))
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
        try:
            perm = consistent(self.evaluator, cons, a.grasp, {a.pos}, self.values, domain, cls,
                              universe)
        except Exception as exc:   # a constraint the engine cannot evaluate: say which
            raise ExecutionFailed(f"pickup of {a.part}: evaluating the constraints on "
                                  f"{a.grasp}: {exc}") from exc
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
        chain = plan_chain(a.part, P0, goal_grasps, self.kb, start_grasps)
        if not chain.ok:
            raise ExecutionFailed(f"regrasp of {a.part}: {chain.reason}")
        self.result.regrasps[a.part] = self.result.regrasps.get(a.part, 0) + len(chain.steps)
        self.log(f"[plan] no permissible grasp takes {a.part} from {a.pos} to {later}: "
                 f"regrasp with {len(chain.steps)} putdown(s) in the reserved region")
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

    def _added(self, want: T.Want, part: str, origin: str, why: str, **fields) -> ExecAction:
        """Post an action the execution planner adds: the rule set's action that establishes
        `want`, with its Template's constraints over the given planning variables."""
        try:
            inst = T.instantiate(self.engine, want.adds, want.requires, source=origin)
        except T.NoTemplate as exc:
            raise ExecutionFailed(f"{origin} for {part}: {exc}") from exc
        x = ExecAction(self._new_id(inst.name), inst.name, part, origin=origin, why=why,
                       term=text(inst.term), **fields)
        self.plan.actions[x.id] = x
        self.net.add_action(x.id)
        self.cons[x.id] = list(inst.constraints)
        for var, labels in inst.labels.items():
            self.plan.labels.setdefault(var, list(labels))
        return x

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
        loc = self._added(T.sensing(part, pv), part, "recovery", f"re-sense after {why}",
                          pos=pv)
        self.net.add_edge(loc.id, target.id)
        self._move_pose(target, pv)
        if not isinstance(self.values.get(target.grasp), str) or target.origin != "regrasp":
            self.values.pop(target.grasp, None)
        self.log(f"[recover] locate({part}) again, then {target.describe(self.values)}")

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
        self.log(f"[recover] locate({part}), then {pick.describe(self.values)} before "
                 f"{a.kind}")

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
        self.log(f"[recover] {why}: putdown({part}) in the reserved region, locate, pickup "
                 "again")


def _fixture_frame(fp) -> np.ndarray:
    """The fixture's frame in the world (of a FixturePose)."""
    return np.asarray(fp.world_from_fixture, dtype=float)


def _constraints_by_action(plan: TaskPlan) -> dict[str, list[Constraint]]:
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
