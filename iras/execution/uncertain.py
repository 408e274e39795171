"""Uncertainty checks around each action the execution planner runs (Sec. VI, Sec. VIII step 5).

"Apply the uncertainty reasoning process described in Section VI to update the uncertainty in
the world description. If the uncertainty level is too large so that success cannot be
guaranteed for an action chosen for execution, invoke the appropriate strategies."

Around every step the planner hands the monitor (iras.execution.planner._run_step):
  before: when the action's Template has an uncertainty-check term (the engine's
          uncertainty_check/3 facts), the success condition for what the action does (by its
          Template's effects: WHAT_HAPPENS) is bounded through the engine, uncertainty_bound/4
          (iras.uncertainty.predicates), over the current sets; a record per check goes into the
          run report (ExecResult.uncertainty) and the log;
  after:  on success, the sets are propagated (iras.uncertainty.propagate).
A failed check is reported; with `--uncertainty on` (Tracker.act) its remedy runs first
(iras.execution.remedies: a closer look, the fine-motion search) and the check is evaluated
again; ACT_ON_FAILED_CHECK (off) would end the run instead. An input this module cannot compute (a tilted
tool, a part it has no set for) gives a record "not evaluated" with the reason, never an error.

The initial sets: the cameras today (perfect renders, two-plane calibration) locate parts with a
median position error of 0.029 mm, max 0.183 mm, rotation 0.025 / 0.246 deg (README, the
vision accuracy table); SENSING bounds the maxima. The gripper's and the
fixture's are the arm's repeatability and the clamp's placing on the table.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

from iras.execution.result import ExecutionFailed
from iras.uncertainty import propagate as P
from iras.uncertainty import variables as V
from iras.uncertainty.conditions import GraspInputs, JawInputs, MateInputs
from iras.uncertainty.sets import UncertainSet

SENSING = P.Sensing(position=0.0002, angle=math.radians(0.25))
GRIPPER_HALF = (0.0001, 0.0001, 0.0001, math.radians(0.05))    # dx_g, dy_g, dz_g, dt_g
FIXTURE_HALF = (0.0002, 0.0002, math.radians(0.1))             # dx_f, dy_f, dt_f
MECHANICS = P.Mechanics()
# a look vision reports no bound for (no pose fit: a blob's centre, no stable class): where the
# part is, is known to about its size (20 mm, 90 deg), so no check over it can pass
COARSE = P.Sensing(position=0.02, angle=math.radians(90.0))
ACT_ON_FAILED_CHECK = False      # True: a failed check ends the run with its reason

# what an action does, by what its Template adds and deletes (the first row it has)
WHAT_HAPPENS = (
    (("located",), (), "sensed"),
    (("holding",), ("fixtured",), "freed"),
    (("holding",), (), "grasped"),
    (("fixtured",), (), "clamped"),
    (("assembled",), (), "mated"),
    (("on_table",), ("holding",), "released"),
)
CONDITION = {"grasped": "grasp", "clamped": "jaws", "mated": "mate"}


@dataclass(frozen=True)
class UncertaintyRecord:
    """One uncertainty check of the run report: the bound, the tolerance and the verdict."""

    action: str
    template: str                 # the Template's uncertainty-check term, as text
    condition: str                # grasp | jaws | mate
    lo: float = float("nan")
    hi: float = float("nan")
    tolerance: tuple[float, float] = (float("nan"), float("nan"))
    verdict: str = "not evaluated"    # pass | fail | not evaluated
    reason: str = ""

    def text(self) -> str:
        head = f"{self.action}: {self.template} -> {self.condition}"
        if self.verdict == "not evaluated":
            return f"{head}: not evaluated ({self.reason})"
        return (f"{head}: bound [{1000 * self.lo:.4f}, {1000 * self.hi:.4f}] mm, tolerance "
                f"({1000 * self.tolerance[0]:.4f}, {1000 * self.tolerance[1]:.4f}) mm: "
                f"{self.verdict}")

    def as_json(self) -> dict:
        return {"action": self.action, "template": self.template, "condition": self.condition,
                "lo": self.lo, "hi": self.hi, "tolerance": list(self.tolerance),
                "verdict": self.verdict, "reason": self.reason}


@dataclass
class PartSet:
    """What is known of one part: where it is, its uncertain set, the pose it is believed at."""

    where: str                        # "table" (OBJECT) | "held" (HELD) | "clamped" (CLAMPED)
    set: UncertainSet
    pose: np.ndarray | None = None    # world_from_object (table, clamped; held: where taken)
    object_from_tool: np.ndarray | None = None    # held: the grasp as the tool holds it
    grasp: str | None = None          # held: the grasp's name


class NotEvaluated(Exception):
    """An input of a check or a propagation is missing; the message says which."""


@dataclass
class Tracker:
    """The uncertain sets of the parts, the gripper and the fixture during one run."""

    SENSING = SENSING                             # a look's half-widths where vision gives none

    ep: object                                    # the ExecutionPlanner
    parts: dict[str, PartSet] = field(default_factory=dict)
    gripper: UncertainSet = field(default_factory=lambda: _box(V.GRIPPER, GRIPPER_HALF))
    fixture: UncertainSet = field(default_factory=lambda: _box(V.FIXTURE, FIXTURE_HALF))
    _templates: dict[str, list[str]] = field(default_factory=dict)
    act: bool = False         # --uncertainty on: a failed check calls its remedy first
    sensing: dict[str, P.Sensing] = field(default_factory=dict)   # part -> its last look's
    # (remedy, part) whose own steps failed once this run: not tried again for that part (a
    # two-grasp remedy whose second grasp closes on the wrong width does so every time:
    # realistic seed 29, six replans spent on it)
    failed_remedies: set = field(default_factory=set)

    def what(self, kind: str) -> str | None:
        """What an action of this kind does (WHAT_HAPPENS, by its Template's effects)."""
        adds, dels = self.ep._effects(kind)
        for add, dele, name in WHAT_HAPPENS:
            if set(add) <= adds and set(dele) <= dels:
                return name
        return None

    def templates(self, kind: str) -> list[str]:
        """The uncertainty-check terms of an action's Template (the engine's uncertainty_check/3
        facts), as written in the rule file where it can be read, else as the engine holds them."""
        if kind not in self._templates:
            from iras.logic.terms import Struct, Var
            from iras.logic.writer import writeq_text

            k, a = Var(), Var()
            sols = list(self.ep.engine.query_terms(Struct("uncertainty_check", (kind, k, a)),
                                                   {"K": k, "A": a}))
            spans = [u.span for act in getattr(getattr(self.ep.engine, "ruleset", None),
                                                "actions", ()) if act.name == kind
                     for u in act.uncertainty_checks]
            texts = [_source(sp) for sp in spans] if len(spans) == len(sols) else []
            self._templates[kind] = [t or f"uncertainty-check({writeq_text(s['K'])}, "
                                     f"{writeq_text(s['A'])})"
                                     for t, s in zip(texts or [""] * len(sols), sols)]
        return self._templates[kind]

    # -- before -------------------------------------------------------------------------------
    def before(self, a, step) -> list[UncertaintyRecord]:
        what = self.what(a.kind)
        cond = CONDITION.get(what or "")
        terms = self.templates(a.kind)
        if cond is None or not terms:
            return []
        desc = a.describe(self.ep.values)
        try:
            inputs, s = INPUTS[cond](self, step)
            c = self._bound(cond, inputs, s)
        except (NotEvaluated, ValueError) as exc:
            return [UncertaintyRecord(desc, terms[0], cond, reason=str(exc))]
        return [UncertaintyRecord(desc, terms[0], cond, c[0], c[1], (c[2], c[3]), c[4])]

    def _bound(self, cond: str, inputs, s: UncertainSet) -> tuple:
        from iras.logic.terms import Blob, Struct, Var, deref

        out = Var()
        goal = Struct("uncertainty_bound", (cond, Blob(inputs), Blob(s), out))
        sols = list(self.ep.engine.query_terms(goal, {"C": out}, max_inferences=10**4))
        if not sols:
            raise NotEvaluated("uncertainty_bound/4 failed")
        t = deref(sols[0]["C"])
        return tuple(deref(x) for x in t.args)

    def _part(self, part: str, where: str) -> PartSet:
        ps = self.parts.get(part)
        if ps is None or ps.where != where:
            raise NotEvaluated(f"no {where} uncertainty known for {part}")
        return ps

    def _inputs_grasp(self, step):
        from iras.execution.primitives import OPEN_MARGIN
        from iras.geometry.grasps import grasp, world_from_tool

        W = np.asarray(step.world_from_object, dtype=float)
        Wt = world_from_tool(grasp(step.grasp_name), W)
        width = float(step.width if step.width is not None else grasp(step.grasp_name).width)
        opening = min(self.ep.kb.gripper.max_opening, width + 2 * OPEN_MARGIN)
        ps = self._part(step.part, "table")
        x = GraspInputs(Wt, W, (V.inv(W) @ Wt)[:3, 3], opening, width)
        return x, ps.set.join(self.gripper)

    def _jaws(self, fixture: str | None):
        from iras.geometry.fixture import world_from_fixture

        name = fixture or next(iter(self.ep.kb.fixturing.values()))["fixture"]
        faces = self.ep.kb.fixture(name).faces
        Wf = world_from_fixture(self.ep.kb, name)
        fixed, moving = faces.get("fixed_jaw"), faces.get("moving_jaw")
        if fixed is None or moving is None:
            raise NotEvaluated(f"{name} has no fixed_jaw and moving_jaw faces in the kb")
        n = np.asarray(fixed.normal, dtype=float)
        axis = int(np.argmax(np.abs(n)))
        # each face's plane n.p = offset crosses the axis at offset / n[axis]
        a = fixed.offset / n[axis]
        b = moving.offset / float(np.asarray(moving.normal)[axis])
        return Wf, axis, a, n[axis], abs(a - b), (a + b) / 2

    def _inputs_jaws(self, step):
        ps = self._part(step.part, "held")
        Wf, axis, face, sign, span, centre = self._jaws(step.fixture)
        w = float(step.jaw_opening) if step.jaw_opening is not None else None
        if w is None:
            raise NotEvaluated("the part's extent between the jaws is not known")
        F_ft = V.inv(Wf) @ np.asarray(step.world_from_object_fixtured, dtype=float)
        mid = F_ft[:3, 3].copy()
        mid[axis] = face + sign * w / 2          # midway between the fixed jaw and the far side
        p_o = (V.inv(F_ft) @ np.append(mid, 1.0))[:3]
        F_o = V.inv(Wf) @ np.asarray(step.world_from_object_placed, dtype=float)
        x = JawInputs(F_o, ps.object_from_tool, p_o, axis, span, w, centre)
        return x, ps.set.join(self.gripper).join(self.fixture)

    def _inputs_mate(self, step):
        held = self._part(step.part, "held")
        holder = self._part(step.holder, "clamped")
        kb = self.ep.kb
        Wb = self.ep.world.belief(step.holder).pose       # where the planner aims the mating
        if Wb is None:
            raise NotEvaluated(f"the pose of {step.holder} is not known")
        if holder.pose is None or not np.allclose(Wb, holder.pose, atol=1e-9):
            # measured in place since it was clamped: the truth lies in the measurement's set
            # (the same camera as its last look on the table: that look's half-widths) and in
            # the set the clamping left, both read about the measured pose (set membership)
            sens = self.sensing.get(step.holder, SENSING)
            look = P.sensed_in(dataclasses.replace(sens, height=MECHANICS.seating), Wb)
            fused = look if holder.pose is None else P.fused_clamped(holder.set, holder.pose,
                                                                     Wb, look)
            holder = PartSet("clamped", fused, np.asarray(Wb, float))
            self.parts[step.holder] = holder
        hp = V.inv(Wb) @ np.asarray(step.world_from_object, dtype=float)
        axis = Wb[:3, :3].T @ np.asarray(step.mate_vector, dtype=float)
        rh, rp = mate_radii(kb, step.holder, step.part, hp)
        if not (rh > 0 and rp > 0):
            # other kinds of mating: "we assume that the uncertainty tolerance is zero" (Sec. VI)
            rh, rp = 0.0, 0.0
        x = MateInputs(hp, held.object_from_tool, hp[:3, 3], np.zeros(3), axis, rh, rp,
                       insertion_capture(step))
        return x, holder.set.join(self.gripper).join(held.set)

    # -- after --------------------------------------------------------------------------------
    def after(self, a, step, out) -> None:
        """Propagate the sets through what the action did (it succeeded)."""
        what = self.what(a.kind)
        part = getattr(step, "part", None)
        try:
            if what == "sensed":
                loc = out.observations.get("located")
                pose = getattr(loc, "world_from_object", None)
                self.sensing[part] = look_sensing(loc)
                self.parts[part] = PartSet("table", P.sensed(self.sensing[part]),
                                           None if pose is None else np.asarray(pose, float))
            elif what == "grasped":
                self._after_grasp(step)
            elif what == "freed":
                self._after_freed(part)
            elif what == "released":
                self.after_release(step)
            elif what == "clamped":
                held = self._part(part, "held")
                Wf, axis, *_ = self._jaws(step.fixture)
                FT = np.asarray(step.world_from_object_fixtured, dtype=float)
                s = P.clamped(held.set.join(self.gripper).join(self.fixture), Wf, FT,
                              held.object_from_tool, axis, MECHANICS)
                self.parts[part] = PartSet("clamped", s, FT)
            elif what == "mated":
                holder = self._part(step.holder, "clamped")
                x, _ = self._inputs_mate(step)
                s = P.mated(holder.set, x.holder_from_inserted, x.hole_axis,
                            x.hole_radius - x.inserted_radius)
                self.parts[part] = PartSet("clamped", s, np.asarray(step.world_from_object))
        except (NotEvaluated, ValueError) as exc:
            self.parts.pop(part, None)       # unknown from here on: its checks say so
            self.ep.log(f"[uncertainty] {part}: not propagated ({exc})")

    def after_release(self, step) -> None:
        """The held part set down on the table at step.world_from_object: OBJECT again."""
        held = self._part(step.part, "held")
        W = np.asarray(step.world_from_object, dtype=float)
        Wt = W @ held.object_from_tool
        s = P.released(held.set.join(self.gripper), Wt, V.inv(held.object_from_tool), MECHANICS)
        self.parts[step.part] = PartSet("table", s, W)

    def _after_grasp(self, step) -> None:
        from iras.geometry.grasps import grasp, world_from_tool

        ps = self._part(step.part, "table")
        W = np.asarray(step.world_from_object, dtype=float)
        Wt = world_from_tool(grasp(step.grasp_name), W)
        p_o = (V.inv(W) @ Wt)[:3, 3]
        s = P.grasped(ps.set.join(self.gripper), P.table_point(W, p_o), Wt, MECHANICS)
        self.parts[step.part] = PartSet("held", s, W, V.inv(W) @ Wt, step.grasp_name)

    after_grasp = _after_grasp                    # for the remedies' own pickups

    def _after_freed(self, part: str) -> None:
        """The jaws open and the part stays on the seat where it was clamped (the world
        description says so too: on the table at its clamped pose)."""
        ps = self._part(part, "clamped")
        if ps.pose is None:
            raise NotEvaluated(f"the clamped pose of {part} is not known")
        self.parts[part] = PartSet("table", P.freed(ps.set, ps.pose), ps.pose)


# the inputs of each condition, from the step about to run
INPUTS = {"grasp": Tracker._inputs_grasp, "jaws": Tracker._inputs_jaws,
          "mate": Tracker._inputs_mate}
Tracker.INPUTS = INPUTS                           # what each condition is evaluated over


def look_sensing(located) -> P.Sensing:
    """The half-widths a look leaves: vision's bounds (SENSING for a record without any); COARSE
    when vision located the part without a bound or a stable class (no pose fit); a part
    resting in a stable class on the table has its height from the table (MECHANICS.settling),
    not from the camera."""
    pos = float(getattr(located, "position_bound", math.nan))
    cls = getattr(located, "stable_class", None)
    if (math.isinf(pos) or cls == "") and located is not None:
        return COARSE
    sens = P.sensing_of(located, SENSING)
    return dataclasses.replace(sens, height=MECHANICS.settling) if cls else sens


def mate_radii(kb, holder: str, inserted: str, holder_from_inserted: np.ndarray
               ) -> tuple[float, float]:
    """Return (R_h, R_p) of the mate joining `inserted` to `holder`: the hole the kb's mate entry
    names (`hole`), else the holder's hole whose axis the mated origin lies nearest; a bore in
    the inserted part (the holder has no hole: a cap onto a peg) against the holder's radius."""
    H, part = kb.part(holder), kb.part(inserted)
    holes = tuple(getattr(H, "holes", ()) or ())
    if not holes and not H.hole_radius and getattr(part, "holes", ()):
        return float(part.holes[0].radius), float(H.radius)
    named = next((m.get("hole") for m in kb.mates.values()
                  if m.get("holder") == holder and m.get("inserted") == inserted), None)
    if named is not None:
        return float(H.hole(named).radius), float(part.radius)
    p = np.asarray(holder_from_inserted, dtype=float)[:3, 3]
    best = min(holes, key=lambda h: float(np.hypot(p[0] - h.x, p[1] - h.y)), default=None)
    return float(best.radius if best is not None else H.hole_radius), float(part.radius)


def insertion_capture(step) -> float:
    """What the step's insertion primitive absorbs beyond the clearance (m): the spiral
    search's reach for `search_insert`, the retries' ring for `insert`, else 0."""
    from iras.execution import insertion as I

    names = {c.name for c in (getattr(step, "execution", None) or type(step).DEFAULT)}
    if "search_insert" in names:
        return I.SEARCH_CAPTURE
    return I.INSERT_CAPTURE if "insert" in names else 0.0


def _source(span) -> str:
    """The rule-file text at a span (one line, whitespace squeezed), '' when unreadable."""
    from pathlib import Path

    try:
        line = Path(span.path).read_text(encoding="utf-8").splitlines()[span.line - 1]
    except (OSError, IndexError, AttributeError):
        return ""
    return f"{Path(span.path).name}:{span.line}: " + " ".join(line.split())


def _box(names: tuple[str, ...], half: tuple[float, ...]) -> UncertainSet:
    return UncertainSet.box({v: (-h, h) for v, h in zip(names, half)})


def tracker_of(ep) -> Tracker:
    """The planner's tracker, made on first use (the planner keeps it as ep._uncertainty)."""
    t = ep.__dict__.get("_uncertainty")
    if t is None:
        t = ep.__dict__["_uncertainty"] = Tracker(ep)
    return t


def run_checked(ep, a, step):
    """Run `step` through the monitor with the action's uncertainty checks before it and the
    propagation after it; the records go into ep.result.uncertainty."""
    t = tracker_of(ep)
    with ep._planning():
        try:
            records = t.before(a, step)
        except Exception as exc:  # noqa: BLE001  (a check must never change the run: report it)
            records = [UncertaintyRecord(a.describe(ep.values), "", "",
                                         reason=f"{type(exc).__name__}: {exc}")]
    report = getattr(ep.result, "uncertainty", None)
    for r in records:
        if report is not None:
            report.append(r)
        ep.log(f"[uncertainty] {r.text()}")
    if t.act:
        step = _remedied(ep, t, a, step, records)
    if ACT_ON_FAILED_CHECK and any(r.verdict == "fail" for r in records):
        bad = next(r for r in records if r.verdict == "fail")
        raise ExecutionFailed(f"uncertainty check failed: {bad.text()}")
    out = ep.monitor.run(step)
    if out.ok:
        with ep._planning():
            try:
                t.after(a, step, out)
            except Exception as exc:  # noqa: BLE001  (unknown from here on, as after() does)
                t.parts.pop(getattr(step, "part", None), None)
                ep.log(f"[uncertainty] not propagated ({type(exc).__name__}: {exc})")
    return out


def _remedied(ep, t: Tracker, a, step, records: list[UncertaintyRecord]):
    """--uncertainty on: each failed check's remedy (iras.execution.remedies) before the step;
    return the step to run (the remedy may change its aim or its primitives)."""
    from iras.execution.remedies import remedy

    for r in records:
        if r.verdict != "fail":
            continue
        try:
            step, rems = remedy(t, a, step, r)
        except (NotEvaluated, ValueError) as exc:
            ep.log(f"[remedy] {r.action}: {r.condition}: not applied ({exc})")
            continue
        report = getattr(ep.result, "remedies", None)
        for rem in rems:
            if report is not None:
                report.append(rem)
            ep.log(f"[remedy] {rem.text()}")
    return step
