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

The parts, one module each: the scheduler (item 4, iras.execution.scheduler), the sensing
policy (item 1, iras.execution.sensing), the constraint evaluation and arc consistency (item 2,
iras.execution.constraints and .arcs), regrasp insertion through G* (item 3,
iras.execution.regrasp), the recovery policy (iras.execution.recovery), the actions' expansion
into monitor steps (iras.execution.doing) and the actions it adds from the rules' Templates
(iras.execution.templates). This module holds the loop that ties them together.
"""

from __future__ import annotations

import contextlib
import itertools
import time
from collections.abc import Callable
from typing import Any

import numpy as np

# the geometry the planning uses, loaded with the planner (code loading is not planning time)
import iras.geometry.fixture
import iras.geometry.grasps
import iras.geometry.placements
import iras.geometry.reach
import iras.geometry.regrasp_graph  # noqa: F401
from iras.execution import constraints as C
from iras.execution.actions import ExecAction, ExecPlan, from_task_plan
from iras.execution.arcs import Arcs, constraints_by_action
from iras.execution.constraints import Arc, Constraint
from iras.execution.doing import Doing
from iras.execution.recovery import Recovery
from iras.execution.regrasp import MAX_CHAINS, Regrasping
from iras.execution.result import REPLANNED, ExecResult, ExecutionFailed
from iras.execution.scheduler import PriorToNetwork
from iras.execution.sensing import Sensing
from iras.execution.world import World
from iras.kb import get_kb
from iras.planning.plan import TaskPlan

__all__ = ["MAX_CHAINS", "REPLANNED", "Arc", "ExecResult", "ExecutionFailed",
           "ExecutionPlanner"]

# how an action's step values (grasp, poses, approach, mate vector) are computed, by what its
# Template adds and deletes (the engine's adds/2, deletes/2; the first row whose conditions it
# has), not by its name; the motions are the primitives its Template's execution: section
# names (iras.execution.primitives). Feasibility is decided by the constraints
# (iras.execution.arcs), not here.
HANDLERS = (
    (("located",), (), "_do_sense"),
    (("holding",), ("fixtured",), "_do_unfix"),
    (("holding",), (), "_do_grasp"),
    (("fixtured",), (), "_do_fix"),
    (("assembled",), (), "_do_mate"),
    (("on_table",), ("holding",), "_do_place"),
)
OTHER = "_do_primitives"   # any other action: its section over the plan's values


class ExecutionPlanner(Sensing, Arcs, Regrasping, Recovery, Doing):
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
        self._effects_cache: dict[str, tuple[set[str], set[str]]] = {}  # action -> add/del
        self._kinds_cache: dict[str, tuple[dict[str, str], dict[str, str]]] = {}
        self.plan: ExecPlan = from_task_plan(task_plan, known=self._handler,
                                             roles_of=self._roles)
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
        self.cons: dict[str, list[Constraint]] = constraints_by_action(task_plan)
        self.evaluator = C.Evaluator(engine, C.transforms(task_plan), C.fixed_values(task_plan))
        self._bind_fixture_poses()
        self._bind_mated_holders()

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

    def _bind_mated_holders(self) -> None:
        """A holder that is itself mated (the cap's peg in the fixtured block): its pose is its
        chain's foot's measured pose (the foot's FPos) times the mates' transforms; bound to
        the pose its mating aims at (its mate_reachable/4's second argument)."""
        from iras.geometry.assembly import chain_foot
        from iras.planning.pterm import PStruct, PVar

        fixed = {f.part for f in self._fixturings()}
        feet = {a.part: a.fpos for a in self.plan.actions.values()
                if a.does == "_do_fix" and a.fpos}
        for a in self.plan.actions.values():
            if a.does != "_do_mate" or a.holder is None or a.holder in fixed:
                continue
            if a.fpos is None:
                aims = [c.term.args[1] for c in self.cons.get(a.id, ())
                        if isinstance(c.term, PStruct) and c.term.name == "mate_reachable"
                        and len(c.term.args) == 4 and isinstance(c.term.args[1], PVar)]
                a.fpos = aims[0].name if aims else None
            chain = chain_foot(self.kb, a.holder)
            foot = feet.get(chain.foot)
            if a.fpos and foot in self.values:
                self.values[a.fpos] = np.asarray(self.values[foot]) @ chain.foot_from_part

    def _fixturings(self):
        from iras.geometry.assembly import fixturings

        return fixturings(self.kb)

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
                self._bind_mated_holders()     # after the foot was measured in its fixture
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
        except (ExecutionFailed, C.ConstraintError) as exc:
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
        with self._planning():
            self._check_bound(a)
        return getattr(self, self._handler(a.kind))(a)

    def _check_bound(self, a: ExecAction) -> None:
        """Before `a` runs, its constraints on known poses and classes only (no grasp: a grasp
        is named in the frame of the pose it was chosen at, see iras.execution.arcs) must hold,
        e.g. a rule's `clear_of_edges(Pos)` on a regrasp putdown's pose."""
        grasps = {x.grasp for x in self.plan.actions.values() if x.grasp}
        for c in self.cons.get(a.id, ()):
            if (c.variables and not grasps & set(c.variables)
                    and all(self.evaluator.known(v, self.values) is not None
                            for v in c.variables)):
                goal, _ = self.evaluator.to_goal(c.term, self.values, "")
                try:
                    ok = self.engine.solve_once(goal, max_inferences=10**6)
                except Exception as exc:
                    raise C.ConstraintError(f"constraint {c.text} (from {c.source}): "
                                            f"{type(exc).__name__}: {exc}") from exc
                self.result.arcs.append(Arc("", c.text, c.source, ("true",) if ok else (), 1,
                                            c.variables, ("true",)))
                if not ok:
                    raise ExecutionFailed(f"{a.describe(self.values)}: its constraint "
                                          f"{c.text} (from {c.source}) does not hold")

    def _handler(self, kind: str) -> str | None:
        """The HANDLERS row an action matches by its Template's effects; an action of the
        rule set that matches none runs its section over the plan's values (OTHER); None: the
        rule set has no such action."""
        adds, dels = self._effects(kind)
        for add, dele, method in HANDLERS:
            if set(add) <= adds and set(dele) <= dels:
                return method
        return OTHER if adds or dels else None

    def _variable_kinds(self, kind: str) -> tuple[dict[str, str], dict[str, str]]:
        """(variable -> kind, ExecAction field -> variable) of the rule set's action `kind`,
        from what its variables are (iras.dsl.argkinds), cached per action."""
        if kind not in self._kinds_cache:
            from iras.dsl.argkinds import predicate_kinds, variable_kinds
            from iras.execution.actions import roles

            rs = getattr(self.engine, "ruleset", None)
            act = next((x for x in (rs.actions if rs else ()) if x.name == kind), None)
            if act is None:
                self._kinds_cache[kind] = ({}, {})
            else:
                if not hasattr(self, "_pred_kinds"):
                    self._pred_kinds = predicate_kinds(rs)
                k = variable_kinds(act, table=self._pred_kinds)
                self._kinds_cache[kind] = (k, roles(act, k))
        return self._kinds_cache[kind]

    def _roles(self, kind: str) -> dict[str, str]:
        return self._variable_kinds(kind)[1]

    def _effects(self, kind: str) -> tuple[set[str], set[str]]:
        """The functors an action's Template adds and deletes (cached per action)."""
        cache = self._effects_cache
        if kind not in cache:
            from iras.logic.terms import Struct, Var, deref

            out = []
            for pred in ("adds", "deletes"):
                t = Var()
                names = set()
                for sol in self.engine.query_terms(Struct(pred, (kind, t)), {"T": t}):
                    x = deref(sol["T"])
                    names.add(x.name if isinstance(x, Struct) else str(x))
                out.append(names)
            cache[kind] = (out[0], out[1])
        return cache[kind]

    def _run_step(self, a: ExecAction, step) -> Any:
        self._arm_home = False
        from iras.execution.uncertain import run_checked  # Sec. VI checks around the step
        out = run_checked(self, a, step)
        status = "ok" if out.ok else f"FAILED ({out.failure.kind}: {out.failure.reason})"
        self.log(f"[exec] {a.describe(self.values)}: {status}")
        return out














    # -- recovery (item 6) --------------------------------------------------------------------
