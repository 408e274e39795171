"""The remedies of Sec. VIII step 5: a failed uncertainty check reduces the uncertainty first.

"If the uncertainty level is too large so that success cannot be guaranteed for an action
chosen for execution, invoke the appropriate strategies to reduce the uncertainty." With
`--uncertainty on` (iras.execution.uncertain.Tracker.act), before the action runs:

  which variable dominates: each set of variables (object, gripper, held, clamped, fixture) in
      the failed bound is shrunk to a point in turn; the one whose removal narrows the bound most
      dominates it (DOMINANT);
  grasp (11), the object's set dominating: `look_closer` - the gripper camera looks again from
      CLOSE_HEIGHT above the part (lower than its preset height); the new set is the old one
      moved to the new estimate intersected with the look's (set membership: the truth is in
      both), and the step aims at the new estimate;
  mate (14)/(15): `fine_motion` - the Template's `insert` becomes `search_insert`: the spiral
      search on the hole's rim under force control first (iras.execution.insertion.
      spiral_search), the guarded insertion and its retries as its last try; the check is
      then taken against what the search captures: the clearance plus SEARCH_CAPTURE.
The check is evaluated again after the remedy; a record per remedy (the check, the dominant
set, the bound before, the remedy, the bound after, the verdict) goes into the run report
(ExecResult.remedies). No action or part is named here: conditions come from the Template's
effects (iras.execution.uncertain.WHAT_HAPPENS), primitives by name.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from iras.uncertainty import propagate as P
from iras.uncertainty import variables as V
from iras.uncertainty.predicates import check as bound_check
from iras.uncertainty.sets import UncertainSet

MECHANICS = P.Mechanics()
CLOSE_HEIGHT = 0.20        # m above the table: the gripper camera's closer look
GROUPS = {"object": V.OBJECT, "gripper": V.GRIPPER, "held": V.HELD, "clamped": V.CLAMPED,
          "fixture": V.FIXTURE}
NAN2 = (math.nan, math.nan)


@dataclass(frozen=True)
class RemedyRecord:
    """One remedy of the run report: the check it answers, the bounds before and after."""

    action: str
    condition: str
    dominant: str                         # the set of variables that dominates the bound
    before: tuple[float, float]
    tolerance: tuple[float, float]
    remedy: str                           # look_closer | fine_motion | none
    after: tuple[float, float] = NAN2
    after_tolerance: tuple[float, float] = NAN2
    verdict: str = "not applied"          # pass | fail | not applied
    reason: str = ""

    def text(self) -> str:
        mm = lambda p: f"[{1000 * p[0]:.3f}, {1000 * p[1]:.3f}] mm"
        head = (f"{self.action}: {self.condition} failed ({mm(self.before)} against "
                f"{mm(self.tolerance)}, {self.dominant} dominates) -> {self.remedy}")
        if self.verdict == "not applied":
            return f"{head}: not applied ({self.reason})"
        return (f"{head}: {mm(self.after)} against {mm(self.after_tolerance)}: {self.verdict}"
                + (f" ({self.reason})" if self.reason else ""))

    def as_json(self) -> dict:
        return {"action": self.action, "condition": self.condition, "dominant": self.dominant,
                "before": list(self.before), "tolerance": list(self.tolerance),
                "remedy": self.remedy, "after": list(self.after),
                "after_tolerance": list(self.after_tolerance), "verdict": self.verdict,
                "reason": self.reason}


def dominant(condition: str, inputs, s: UncertainSet) -> str:
    """The set of variables whose removal narrows the condition's bound the most."""
    base = bound_check(condition, inputs, s).bound
    best, gain = "none", 0.0
    for name, group in GROUPS.items():
        if not set(group) & set(s.names):
            continue
        zero = dataclasses.replace(s, lo=np.where(np.isin(s.names, group), 0.0, s.lo),
                                   hi=np.where(np.isin(s.names, group), 0.0, s.hi))
        try:
            b = bound_check(condition, inputs, zero).bound
        except ValueError:
            continue
        g = (base.hi - base.lo) - (b.hi - b.lo) + max(0.0, base.hi - b.hi)
        if g > gain:
            best, gain = name, g
    return best


def fused_object(old: UncertainSet, shift: np.ndarray, look: UncertainSet) -> UncertainSet:
    """The OBJECT set about a new estimate: the old set (about the old estimate) moved by
    -shift (the new estimate minus the old: dx, dy, dz, dt) intersected with the look's set;
    the look's alone when they do not meet (the belief was wrong)."""
    idx = [old.names.index(v) for v in V.OBJECT]
    lo, hi = old.lo.copy(), old.hi.copy()
    lo[idx] = np.maximum(lo[idx] - shift, look.lo)
    hi[idx] = np.minimum(hi[idx] - shift, look.hi)
    if np.any(lo > hi):
        return look
    d = np.zeros(len(old.names))
    d[idx] = shift
    b = old.b - old.A @ d if len(old.A) else old.b
    return UncertainSet(old.names, lo, hi, old.A, b)


def look_closer(tracker, a, step, rec):
    """Remedy for (11) dominated by the object's set: measure the part again with the gripper
    camera from CLOSE_HEIGHT; return (new step or None, why not)."""
    from iras.execution import steps as S
    from iras.execution.steps import Value

    ep = tracker.ep
    part = step.part
    ps = tracker.parts.get(part)
    belief = ep.world.belief(part)
    W = np.asarray(step.world_from_object, dtype=float)
    if ps is None or not belief.stable_class:
        return None, f"no stable class or set known for {part}"
    mon = ep.monitor
    preset = float(ep.kb.cameras["gripper"].params.get("view_height", 0.25))
    mon.camera_height = CLOSE_HEIGHT
    try:
        ep.result.sensing_requests += 1
        out = mon.run(S.Locate(part, expected=W, support_z=float(ep.kb.table.height),
                               stable_class=belief.stable_class))
    finally:
        mon.camera_height = None
    ep._arm_home = False
    if not out.ok:
        return None, f"the closer look did not find {part} ({out.failure.reason})"
    Q = np.asarray(out.observations["located"].world_from_object, dtype=float)
    scale = CLOSE_HEIGHT / preset
    # the half-widths vision reports for the closer look; where it reports none, the last
    # look's scaled by the height (an image error in metres scales with the distance)
    last = tracker.sensing.get(part, tracker.SENSING)
    found = out.observations["located"]
    sens = P.sensing_of(found, P.Sensing(last.position * scale, last.angle * scale))
    if getattr(found, "stable_class", ""):        # resting on the table: its height is known
        sens = dataclasses.replace(sens, height=MECHANICS.settling)
    look = P.sensed(sens)
    tracker.sensing[part] = P.sensing_of(found, last)
    dyaw = math.atan2(Q[1, 0], Q[0, 0]) - math.atan2(W[1, 0], W[0, 0])
    dyaw = (dyaw + math.pi) % (2 * math.pi) - math.pi
    shift = np.r_[Q[:3, 3] - W[:3, 3], dyaw]
    tracker.parts[part] = type(ps)("table", fused_object(ps.set, shift, look), Q)
    if getattr(step, "bindings", None) is not None and hasattr(a, "pos") and a.pos:
        ep.values[a.pos] = Q
    ep.world.located(part, Q, belief.stable_class, False,
                     bound=getattr(found, "position_bound", 0.0))
    ep.log(f"[remedy] {part} looked at from {1000 * CLOSE_HEIGHT:.0f} mm: "
           f"{1000 * float(np.linalg.norm(shift[:2])):.2f} mm, {math.degrees(dyaw):.2f} deg from "
           "the estimate")
    # the Template's pose variables bound to the old estimate aim at the new one
    binds = {k: Value("pose", Q) if v.kind == "pose" and np.allclose(
        np.asarray(v.value, dtype=float), W) else v for k, v in (step.bindings or {}).items()}
    return dataclasses.replace(step, world_from_object=Q, bindings=binds), ""


def with_search(step, straight_first: bool = False):
    """The step with its Template's `insert` replaced by `search_insert` (None: it has none);
    `straight_first`: the search tries one straight insertion before its spiral."""
    from iras.execution.steps import Call, Primitives

    calls = tuple(step.execution or type(step).DEFAULT)
    if not any(c.name == "insert" for c in calls):
        return None
    new = tuple(Call("search_insert", c.args) if c.name == "insert" else c for c in calls)
    if isinstance(step, Primitives):
        return dataclasses.replace(step, execution=new,
                                   values={**step.values, "straight_first": straight_first})
    return dataclasses.replace(step, execution=new, straight_first=straight_first)


def fine_motion(tracker, a, step, rec):
    """Remedy for (14)/(15): the Template's `insert` replaced by `search_insert`. Where the
    bound's least aim error is within the tolerance (the guarded insertion may well reach the
    hole: realistic's bounds are [0, 1.1] mm) it goes straight first and spirals if that jams;
    where even the least error is beyond it (noisy's [2.6, 4.3] mm) the spiral comes first: a
    straight try there wedged the peg 16 mm in and disturbed the grasp (bench/insertion.py)."""
    new = with_search(step, straight_first=rec.lo <= rec.tolerance[1])
    if new is None:
        return None, "the Template's execution has no insert primitive to search with"
    return new, ""


def aim_at_centre(tracker, a, step, rec):
    """Remedy for a mate check dominated by the holder's set: aim at the centre of what is known
    of the holder (its set is the measurement's met with the clamping's, and the fixed jaw
    knows more across the jaws than the camera), a translation of the holder's pose; the set is
    read about the new aim (c' = c - mid). Return (step, why not)."""
    from iras.execution.steps import Value

    ep = tracker.ep
    ps = tracker.parts.get(step.holder)
    if ps is None or ps.where != "clamped" or ps.pose is None:
        return None, f"no clamped set known for {step.holder}"
    s = ps.set
    idx = [s.names.index(v) for v in ("dx_c", "dy_c", "dz_c")]
    mid = np.zeros(len(s.names))
    mid[idx[:2]] = (s.lo[idx[:2]] + s.hi[idx[:2]]) / 2     # across and along the jaws, not depth
    if float(np.linalg.norm(mid)) < AIM_MIN:
        return None, (f"the holder's set is centred on the aim ({1000 * np.linalg.norm(mid):.3f}"
                      " mm off)")
    Wb = np.asarray(ps.pose, dtype=float)
    D = np.eye(4)
    D[:3, 3] = mid[idx]
    Wn = Wb @ D
    W = np.asarray(step.world_from_object, dtype=float)
    Wm = Wn @ V.inv(Wb) @ W
    b = s.b - s.A @ mid if len(s.A) else s.b
    tracker.parts[step.holder] = type(ps)("clamped", UncertainSet(s.names, s.lo - mid, s.hi - mid,
                                                                  s.A, b), Wn)
    ep.world._set(step.holder, pose=Wn)

    def moved(v):
        if v.kind == "pose" and np.allclose(np.asarray(v.value, dtype=float), Wb):
            return Value("pose", Wn)
        if v.kind == "pose" and np.allclose(np.asarray(v.value, dtype=float), W):
            return Value("pose", Wm)
        return v
    for k, v in list(ep.values.items()):
        if isinstance(v, np.ndarray) and v.shape == (4, 4) and np.allclose(v, Wb):
            ep.values[k] = Wn
    ep.log(f"[remedy] {step.holder}: aim moved {1000 * float(np.linalg.norm(mid)):.2f} mm to "
           "the centre of its set")
    return dataclasses.replace(step, world_from_object=Wm,
                               bindings={k: moved(v) for k, v in (step.bindings or {}).items()}
                               ), ""


def second_grasp(g1):
    """The grasp of the same part with the same approach and contact as g1 and its closing axis
    turned the most (at least TURNED) about the approach, or None."""
    from iras.geometry.grasps import grasps

    y1 = g1.object_from_tool[:3, 1]
    rows = [(abs(float(g.object_from_tool[:3, 1] @ y1)), g.name, g) for g in grasps(g1.part)
            if float(g.approach @ g1.approach) > 0.999
            and float(np.linalg.norm(g.contact - g1.contact)) < 1e-4]
    best = min(rows, default=None, key=lambda r: r[:2])
    return best[2] if best is not None and best[0] < math.cos(TURNED) else None


def two_grasps(tracker, a, step, rec):
    """Remedy for a check dominated by the held part's set (Sec. VIII step 5, "two distinct
    grasps to localise a held part"): set the part down where it was taken, close on it with
    the grasp turned about the approach (second_grasp: its pads centre the part along the first
    grasp's free axis), set it down again and take it with the first grasp, whose pads centre it
    along the other; the sets are propagated through the four steps. Return (step, why not)."""
    from iras.execution import steps as S
    from iras.geometry.grasps import grasp

    ep, part = tracker.ep, step.part
    held = tracker.parts.get(part)
    if held is None or held.where != "held" or held.pose is None or held.grasp is None:
        return None, f"where {part} was taken, or its grasp, is not known"
    g1 = grasp(held.grasp)
    g2 = second_grasp(g1)
    if g2 is None:
        return None, f"{part} has no grasp turned about {g1.name}'s approach"
    W = np.asarray(held.pose, dtype=float)
    seq = (S.Putdown(part, W), S.Pickup(part, g2.name, g2.object_from_tool, W, width=g2.width),
           S.Putdown(part, W), S.Pickup(part, g1.name, g1.object_from_tool, W, width=g1.width))
    for k, st in enumerate(seq):
        out = ep.monitor.run(st)
        ep._arm_home = False
        if not out.ok:
            tracker.parts.pop(part, None)
            raise ValueError(f"{type(st).__name__.lower()} {k + 1} of 4 failed "
                             f"({out.failure.kind}: {out.failure.reason})")
        with ep._planning():
            (tracker.after_grasp if isinstance(st, S.Pickup) else tracker.after_release)(st)
    ep.log(f"[remedy] {part} set down and taken with {g2.name}, then {g1.name} again")
    return step, ""


# condition -> (the dominant sets a remedy answers, its name, its function): after each, the
# first one not yet tried that answers the set dominating the bound then, until the re-check
# passes or none is left
REMEDIES = {"grasp": ((("object",), "look_closer", look_closer),),
            "mate": ((("clamped",), "aim_at_centre", aim_at_centre),
                     (("held",), "two_grasps", two_grasps),
                     (tuple(GROUPS), "fine_motion", fine_motion))}
AIM_MIN = 2e-5                  # m: a set centred closer than this to the aim is not re-aimed
TURNED = math.radians(60.0)     # the second grasp's closing axis at least this far from the first


def remedy(tracker, a, step, rec):
    """Answer one failed check: return (the step to run, its RemedyRecords)."""
    out = []
    failed = getattr(tracker, "failed_remedies", set())
    tried = {name for name, part in failed if part == step.part}
    rows = REMEDIES.get(rec.condition, ())
    while True:
        if out and out[-1].verdict == "not applied" and out[-1].reason.startswith("failed:"):
            break                          # a remedy's own step failed: the state is unknown
        inputs, s = tracker.INPUTS[rec.condition](tracker, step)
        dom = dominant(rec.condition, inputs, s)
        row = next((r for r in rows if r[1] not in tried and dom in r[0]), None)
        if row is None:
            break
        _, name, fn = row
        tried.add(name)
        base = {"action": rec.action, "condition": rec.condition, "dominant": dom,
                "before": (rec.lo, rec.hi), "tolerance": rec.tolerance}
        try:
            new, why = fn(tracker, a, step, rec)
        except ValueError as exc:
            new, why = None, f"failed: {exc}"
            failed.add((name, step.part))      # its steps failed: not again for this part
        if new is None:
            out.append(RemedyRecord(remedy=name, reason=why, **base))
            continue
        step = new
        again = tracker.before(a, new)
        r2 = again[0] if again else None
        if r2 is None or r2.verdict == "not evaluated":
            out.append(RemedyRecord(remedy=name, verdict="fail", reason="re-check not evaluated"
                                    + (f": {r2.reason}" if r2 else ""), **base))
            continue
        # the re-check's tolerance includes what the new step's primitive captures (a search)
        out.append(RemedyRecord(remedy=name, after=(r2.lo, r2.hi), after_tolerance=r2.tolerance,
                                verdict=r2.verdict, **base))
        if r2.verdict == "pass":
            break
        rec = r2
    if not out:
        inputs, s = tracker.INPUTS[rec.condition](tracker, step)
        dom = dominant(rec.condition, inputs, s)
        out.append(RemedyRecord(rec.action, rec.condition, dom, (rec.lo, rec.hi), rec.tolerance,
                                "none", reason=f"no remedy for {rec.condition} dominated by "
                                f"the {dom} set"))
    return step, out
