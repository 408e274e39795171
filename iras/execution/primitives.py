"""The motion primitives an action's Template names in its `execution:` section (Sec. IX).

Each primitive commands the cell through its actuator interface (iras.cell.motion), then reads
its sensors (the gripper opening, the wrist force/torque sensor, a camera look) and reports a
typed Failure when they do not read what the step expects. The monitor runs any sequence of
registered primitives over one step. A primitive takes the values of the action variables its
call names (`move_above(Grasp, Pos)`: the step's bindings of the Template variables Grasp and
Pos, whatever the rule calls them), each of the kind PARAMS declares for that argument
(iras.dsl.argkinds: part, grasp, pose, fixture, vector, transform, point, distance); a call
without arguments
takes the step's own value of each kind. An unbound variable or a value of another kind is a
`bad_argument` failure (and `iras check` reports it before). The step's slots carry what is
not an action variable: the approach distance and pose, the surfaces a placement may touch.

What the data is:
  Slots = dict[str, Any]   # a step's planned values by slot name (see Step.slots())
  Args = tuple             # the values of one call's arguments, in the primitive's order
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from iras.cell import collide, motion, sensors
from iras.cell.collide import Held
from iras.dsl.vocabulary import PRIMITIVES as PRIMITIVE_KINDS
from iras.execution import insertion as I
from iras.execution.insertion import INSERT_SPEED, RETRIES, RETRY_RADIUS, RETRY_RINGS, insert
from iras.execution.pushing import push_line
from iras.execution.steps import Failure, GraspValue, Outcome, Value
from iras.geometry.assembly import fixturing

MISS_WIDTH = 0.002        # m: an opening below this after closing means nothing is held
WIDTH_TOL = 0.004         # m: held width against the expected part width
OPEN_MARGIN = 0.010       # m: the fingers open this much wider than the part
RELEASE_CLEARANCE = 0.0015  # m: put parts down this far above the target
JAW_TOL = 0.003           # m: a fixture's jaw opening against the expected part extent
HELD_SPEED = 0.5          # fraction of the joint velocity limits while holding a part (full
                          # speed let a friction grasp turn the block ~3 deg in a transfer)


@dataclass
class Run:
    """One step being run: its slots, the values of its action variables, the current call's
    argument values, what the primitives observed, the tool's target pose."""

    step: Any
    slots: dict
    obs: dict = field(default_factory=dict)
    tool_target: np.ndarray | None = None      # the tool pose the part is placed/mated at
    bindings: dict = field(default_factory=dict)   # Template variable -> Value
    own: dict = field(default_factory=dict)        # kind -> the step's own Value
    args: tuple = ()                               # this call's argument values
    tool_at: np.ndarray | None = None              # the grasp's tool pose (descend)


@dataclass(frozen=True)
class Primitive:
    """A registered motion primitive: what it commands, checks and reports."""

    name: str
    arity: int                        # the Template arguments it takes (action variables)
    commands: str                     # what it commands (iras.cell.motion)
    checks: str                       # what its sensors must then read
    failures: tuple[str, ...]         # the Failure kinds it reports
    run: Callable[[Any, Run], Outcome | None] = field(repr=False, compare=False)


def _offset(T: np.ndarray, v) -> np.ndarray:
    """Return T translated by the world vector v."""
    out = np.array(T, dtype=float)
    out[:3, 3] += np.asarray(v, dtype=float)
    return out


def _back(T: np.ndarray, d: float) -> np.ndarray:
    """Return T moved d back along its own z (the tool's approach direction)."""
    return _offset(T, -d * np.asarray(T)[:3, 2])


def fail(run: Run, kind: str, reason: str, **data: Any) -> Outcome:
    """Return a failed Outcome of the run's step."""
    return Outcome(False, run.step, Failure(kind, reason, data), dict(data))


def motion_failure(run: Run, res, what: str) -> Outcome:
    """Return the Outcome of a motion the cell refused or stopped (collision, unreachable)."""
    kind = res.kind if res.kind in ("collision", "unreachable") else "unreachable"
    return fail(run, kind, f"{what}: {res.reason}",
                collisions=[(c.a, c.b, c.depth) for c in res.collisions])


def _arg(run: Run, i: int):
    """The value of the current call's argument i (None: the call has no such argument)."""
    return run.args[i] if i < len(run.args) else None


def _grasp_arg(run: Run, i: int) -> GraspValue:
    g = _arg(run, i)
    if isinstance(g, GraspValue):
        return g
    s = run.slots     # a step given slots outright (tests, scripted steps)
    return GraspValue(s.get("part", ""), str(s.get("grasp", "")), s["object_from_tool"],
                      s.get("width"))


def _pose_arg(run: Run, i: int) -> np.ndarray:
    P = _arg(run, i)
    return np.asarray(run.slots["world_from_object"] if P is None else P, dtype=float)


def _opening(mon, width: float | None) -> float:
    g = mon.cell.kb.gripper
    return g.max_opening if width is None else min(g.max_opening, width + 2 * OPEN_MARGIN)


# -- grasping -------------------------------------------------------------------------------
def _open_gripper(mon, run: Run):
    if mon.held is not None:
        return fail(run, "holding", f"already holding {mon.held.part}")
    g = _arg(run, 0)
    width = g.width if isinstance(g, GraspValue) else run.slots.get("width")
    motion.gripper(mon.cell, _opening(mon, width))
    return None


def _grasp_pose(run: Run) -> np.ndarray:
    """The tool pose of the call's grasp (argument 0) on the part at its pose (argument 1)."""
    run.tool_at = _pose_arg(run, 1) @ np.asarray(_grasp_arg(run, 0).object_from_tool)
    return run.tool_at


def _move_above(mon, run: Run):
    res = motion.move_to(mon.cell, _back(_grasp_pose(run), run.slots["approach"]))
    return None if res.ok else motion_failure(run, res, "approach")


def _descend(mon, run: Run):
    res = motion.move_line(mon.cell, _grasp_pose(run))
    return None if res.ok else motion_failure(run, res, "descent to the grasp")


def _at_grasp(run: Run) -> np.ndarray:
    """The tool pose the fingers close at: where descend went, else the step's grasp pose."""
    if run.tool_at is not None:
        return run.tool_at
    return _pose_arg(run, 1) @ np.asarray(_grasp_arg(run, 0).object_from_tool)


def _close_gripper(mon, run: Run):
    cell, s = mon.cell, run.slots
    g = _grasp_arg(run, 0)
    width = motion.gripper(cell, cell.kb.gripper.min_opening)
    cell.event("grasped", run.step)
    run.obs["width_closed"] = width
    expected = g.width
    bad = None
    if width < MISS_WIDTH:
        bad = ("missed_grasp", f"gripper closed to {width * 1000:.1f} mm: nothing grasped")
    elif expected is not None and abs(width - expected) > WIDTH_TOL:
        bad = ("part_moved", (f"grasped width {width * 1000:.1f} mm, expected "
                              f"{expected * 1000:.1f} mm: the part is not where it was sensed"))
    if bad:
        motion.gripper(cell, _opening(mon, expected))
        motion.move_line(cell, _back(_at_grasp(run), s["approach"]))
        return fail(run, *bad, **run.obs)
    # the gripper width confirmed the planned grasp: from here on the motion checks carry
    # the part there (what the system believes it holds, not the fingers' contacts)
    mon.held = Held(g.part or s["part"], np.asarray(g.object_from_tool, dtype=float), width)
    return None


def _lift(mon, run: Run):
    cell = mon.cell
    g = _grasp_arg(run, 0)
    res = motion.move_line(cell, _back(_at_grasp(run), run.slots["approach"]),
                           speed=HELD_SPEED, held=mon.held)
    cell.event("lifted", run.step)
    width = sensors.gripper_width(cell)
    run.obs["width_lifted"] = width
    if width < MISS_WIDTH:
        _let_go(mon)
        return fail(run, "dropped", f"{g.part or run.slots['part']} dropped while lifting",
                    **run.obs)
    return None if res.ok else motion_failure(run, res, "lift")


def _let_go(mon) -> None:
    """The fingers read empty: open them here, to the held width. A part slid out past the
    pads can still hang on their tips (a peg's end wedged between them); let go now, it falls
    where the recovery's overhead look will find it, not wherever the arm goes next."""
    width = mon.held.width if mon.held is not None else None
    mon.held = None
    motion.gripper(mon.cell, _opening(mon, width))


def check_held(mon, run: Run, where: str) -> Outcome | None:
    """Return a failure if the fingers say the part is gone ('dropped') or is no longer
    held as planned ('grasp_changed': the opening moved off the held width, so the part
    turned or slid between the pads and its pose in the hand is unknown; still held)."""
    w = sensors.gripper_width(mon.cell)
    part = mon.held.part if mon.held else run.slots.get("part")
    if mon.held is not None and abs(w - mon.held.width) > WIDTH_TOL:
        # squeeze again and read the opening once the fingers stop: closing fingers pass
        # every width on their way to empty
        w = motion.gripper(mon.cell, mon.cell.kb.gripper.min_opening)
    if w < MISS_WIDTH:
        _let_go(mon)
        return fail(run, "dropped", f"{part} dropped {where} (gripper opening "
                    f"{w * 1000:.1f} mm)", width=w)
    if mon.held is not None and abs(w - mon.held.width) > WIDTH_TOL:
        was = mon.held.width
        # still held, at the width now measured (the planned grasp is all we know of it)
        mon.held = Held(mon.held.part, mon.held.object_from_tool, w)
        return fail(run, "grasp_changed",
                    f"{part} turned or slid in the fingers {where} (gripper opening "
                    f"{w * 1000:.1f} mm, held at {was * 1000:.1f} mm)", width=w, held_width=was)
    return None


# -- placing --------------------------------------------------------------------------------
def _transfer(mon, run: Run, target: np.ndarray | None = None):
    cell, s = mon.cell, run.slots
    g = _arg(run, 0)
    part = g.part if isinstance(g, GraspValue) else s["part"]
    if mon.held is None or mon.held.part != part:
        return fail(run, "not_holding", f"not holding {part}")
    oft = mon.held.object_from_tool
    W = _pose_arg(run, 1) if target is None else target
    run.tool_target = W @ oft
    above = s.get("approach_pose")
    if above is None:         # straight above the target by the approach distance
        above = _offset(W, [0.0, 0.0, float(s.get("approach", 0.08))])
    res = motion.move_to(cell, np.asarray(above) @ oft, speed=HELD_SPEED, held=mon.held)
    cell.event("transferred", run.step)
    return check_held(mon, run, "during the transfer") or (
        None if res.ok else motion_failure(run, res, "transfer"))


def _transfer_mated(mon, run: Run):
    """The held part to above its mated pose: MateTm (argument 2) from the holder's FPos."""
    W = _pose_arg(run, 1) @ np.asarray(_arg(run, 2), dtype=float)
    return _transfer(mon, run, W)


def _lower(mon, run: Run):
    P = _arg(run, 0)
    if P is not None and mon.held is not None:
        run.tool_target = np.asarray(P, dtype=float) @ mon.held.object_from_tool
    if run.tool_target is None:
        return fail(run, "not_holding", "lower: no transfer before it")
    may_touch = tuple(_fixture_name(mon, run) if n == "$fixture" else n
                      for n in run.slots.get("may_touch", ()))
    res = motion.move_line(mon.cell, _offset(run.tool_target, [0, 0, RELEASE_CLEARANCE]),
                           held_may_touch=may_touch,
                           speed=HELD_SPEED, held=mon.held)
    if not res.ok:
        return motion_failure(run, res, "lowering")
    return check_held(mon, run, "while lowering")


def _release(mon, run: Run):
    if mon.held is None:
        return fail(run, "not_holding", f"release: not holding {run.slots.get('part')}")
    motion.gripper(mon.cell, _opening(mon, mon.held.width))
    mon.held = None
    return None


def _retreat(mon, run: Run):
    if run.tool_target is None:
        return None
    res = motion.move_line(mon.cell, _back(run.tool_target, run.slots["approach"]))
    if res.ok or not run.slots.get("retreat_checked", True):
        return None
    return motion_failure(run, res, "retreat")


# -- fixtures -------------------------------------------------------------------------------
def _fixture_name(mon, run: Run, name: str | None = None) -> str:
    """The fixture named (a call's argument), else the step's, else the kb's for its part."""
    s = run.slots
    return name or s.get("fixture") or fixturing(mon.cell.kb, s["part"]).fixture


def _close_jaws(mon, run: Run):
    cell, name = mon.cell, _fixture_name(mon, run, _arg(run, 0))
    opening = motion.fixture_jaws(cell, name, close=True)
    run.obs["jaw_opening"] = opening
    expected = run.slots.get("jaw_opening")
    if opening < cell.kb.fixture(name).min_opening + MISS_WIDTH:
        return fail(run, "fixture_failed", f"the {name} closed on nothing", **run.obs)
    if expected is not None and abs(opening - expected) > JAW_TOL:
        return fail(run, "fixture_failed", f"{name} opening {opening * 1000:.1f} mm, expected "
                    f"{expected * 1000:.1f} mm", **run.obs)
    return None


def _open_jaws(mon, run: Run):
    run.obs["jaw_opening"] = motion.fixture_jaws(mon.cell, _fixture_name(mon, run, _arg(run, 0)),
                                                  close=False)


# -- mating ---------------------------------------------------------------------------------
@dataclass(frozen=True)
class InsertionLine:
    """Where an insertion runs: the holder, the unit mate vector, the depth to go, the start."""

    holder: str
    m: np.ndarray
    d: float
    start: np.ndarray


def _line_of(run: Run) -> InsertionLine:
    """The step's insertion line: the holder and mate vector its call names (else the step's),
    the approach distance, and the start that far back from the mated tool pose."""
    s = run.slots
    holder = _arg(run, 0) or s["holder"]
    m = np.asarray(s["mate_vector"] if _arg(run, 1) is None else _arg(run, 1), dtype=float)
    m = m / np.linalg.norm(m)
    d = float(s["approach"])
    return InsertionLine(holder, m, d, _offset(run.tool_target, -d * m))


def _insertion_line(mon, run: Run):
    """Return the step's InsertionLine once its straight line is reachable and collision-free
    (the held part may touch the holder), else the Outcome of the failure."""
    cell, s = mon.cell, run.slots
    if mon.held is None or run.tool_target is None:
        return fail(run, "not_holding", f"not holding {s['part']}")
    line = _line_of(run)
    motion.settle(cell, cell.arm_target)
    cell.event("before_insert", run.step)
    path, why = motion.line_path(cell, run.tool_target)
    if path is None:
        return fail(run, "unreachable", f"insertion line: {why}")
    hits = collide.check_path(cell, np.vstack([motion.arm_q(cell), path]),
                              held_may_touch=(line.holder,), held=mon.held)
    if hits:
        names = ", ".join(sorted({f"{h.a}/{h.b}" for h in hits}))
        return fail(run, "collision", f"insertion line would collide: {names}",
                    collisions=[(h.a, h.b, h.depth) for h in hits])
    return line


def _insert(mon, run: Run):
    line = _insertion_line(mon, run)
    if isinstance(line, Outcome):
        return line
    cell, s = mon.cell, run.slots
    m, d, start = line.m, line.d, line.start
    # recovery from a mating error (Sec. IX, [15]): back out and retry from the approach
    # point shifted sideways by up to RETRY_RADIUS; an error beyond that stays a jam
    side = np.cross(m, [1.0, 0.0, 0.0] if abs(m[0]) < 0.9 else [0.0, 1.0, 0.0])
    side /= np.linalg.norm(side)
    other = np.cross(m, side)
    offsets = [np.zeros(3)] + [
        RETRY_RADIUS * ring * (np.cos(a) * side + np.sin(a) * other)
        for ring in range(1, RETRY_RINGS + 1)
        for a in np.arange(RETRIES) * (2 * np.pi / max(RETRIES, 1))]
    tries = []
    for k, off in enumerate(offsets):
        if k and not motion.move_line(cell, _offset(start, off), check=False,
                                      speed=INSERT_SPEED).ok:
            break
        ins = insert(cell, _offset(start, off), m, d)
        tries.append(ins)
        if ins.ok:
            break
    run.obs.update({"peak_axial": max(t.peak_axial for t in tries),
                    "peak_lateral": max(t.peak_lateral for t in tries),
                    "depth_reached": max(t.depth for t in tries), "depth_goal": d,
                    "attempts": len(tries), "correction": ins.correction})
    if not ins.ok:
        motion.move_line(cell, start, check=False, speed=INSERT_SPEED)
        return fail(run, "jam", f"insertion of {s['part']}: {ins.reason} "
                    f"({len(tries)} attempt(s))", **run.obs)
    return None


# the fine-motion search (Sec. VIII step 5, iras.execution.remedies puts it in place of insert)
def _peaks(run: Run, motion_result) -> None:
    """The step's peak axial and lateral forces, with a search's or an insertion's."""
    for key in ("peak_axial", "peak_lateral"):
        run.obs[key] = max(run.obs[key], getattr(motion_result, key))


def _search_insert(mon, run: Run):
    """The insertion with a fine-motion search, the remedy of a failed mate check (the aim may
    be off by more than the guarded insertion's retries absorb): the spiral on the hole's rim
    from the approach point first, under force control, and the guarded insertion from where the
    peg drops; each drop it cannot finish resumes the spiral past it, unless the rim is met
    more than GRASP_SLIP from where the first search met it (the jam moved the part in the
    grasp: a failure, and the recovery takes it again). A spiral that finds no hole, before any
    drop, leaves the Template's guarded insertion with its retries as the last try. With the
    slot straight_first (the mate check's bound allows an aim within the insertion's reach), one
    straight guarded insertion comes first, and the search only if it jams."""
    line = _insertion_line(mon, run)
    if isinstance(line, Outcome):
        return line
    cell, s = mon.cell, run.slots
    holder, m, d, start = line.holder, line.m, line.d, line.start
    straight = 0
    if s.get("straight_first"):              # the bound allows an aim the insertion reaches
        first = _straight(mon, run, line)
        if first is None:
            return None
        run.obs["straight"], straight = first.failure.reason, 1
    run.obs.update({"depth_goal": d, "peak_axial": run.obs.get("peak_axial", 0.0),
                    "peak_lateral": run.obs.get("peak_lateral", 0.0)})
    arc, drops, ins, rim = 0.0, 0, None, math.nan
    while (ins is None or not ins.ok) and drops < I.SEARCH_DROPS:
        motion.move_line(cell, start, check=False, speed=INSERT_SPEED)
        found = I.spiral_search(cell, start, m, d, arc0=arc, max_radius=I.SEARCH_MAX_RADIUS,
                                max_ticks=I.SEARCH_MAX_TICKS)
        drops += 1
        run.obs.update({"search": found.reason, "search_radius_mm": 1000 * found.radius,
                        "searches": drops})
        _peaks(run, found)
        rim = found.contact_depth if math.isnan(rim) else rim
        moved = found.contact_depth - rim
        if abs(moved) > I.GRASP_SLIP:
            motion.move_line(cell, start, check=False, speed=INSERT_SPEED)
            return fail(run, "jam", f"search for the hole of {holder}: the rim met "
                        f"{1000 * moved:+.1f} mm from the first search's contact, the part "
                        f"moved in the grasp ({drops} search(es); {ins.reason})", **run.obs)
        if not found.ok:
            break
        depth = float((cell.kin.fk(motion.arm_q(cell))[:3, 3] - start[:3, 3]) @ m)
        ins = insert(cell, _offset(start, found.offset + depth * m), m, d - depth)
        arc = found.arc + 2 * I.SEARCH_PITCH          # past this drop, if it was not the hole
        run.obs.update({"depth_reached": depth + ins.depth, "correction": ins.correction})
        _peaks(run, ins)
    if ins is not None and ins.ok:
        run.obs["attempts"] = straight + drops
        return None
    motion.move_line(cell, start, check=False, speed=INSERT_SPEED)
    if ins is not None:                       # a drop jammed: the grasp may have moved
        return fail(run, "jam", f"insertion of {s['part']} with the search: {ins.reason} "
                    f"({drops} search(es), limit {I.SEARCH_DROPS})", **run.obs)
    searched = run.obs["search"]
    last = _insert(mon, run)                 # the guarded insertion and its retries
    run.obs["attempts"] = straight + drops + int(run.obs.get("attempts", 0))
    if last is None:
        return None
    return fail(run, "jam", f"search for the hole of {holder} ({drops} search(es), limit "
                f"{I.SEARCH_DROPS}; {searched}), then {last.failure.reason}", **run.obs)


def _straight(mon, run: Run, line: InsertionLine):
    """One guarded insertion straight at the aim along the checked line, no retries: None when
    it went in, else the jam (the search follows)."""
    cell, s = mon.cell, run.slots
    m, d, start = line.m, line.d, line.start
    ins = insert(cell, start, m, d)
    run.obs.update({"attempts": 1, "peak_axial": ins.peak_axial,
                    "peak_lateral": ins.peak_lateral, "depth_reached": ins.depth,
                    "depth_goal": d, "correction": ins.correction})
    return None if ins.ok else fail(run, "jam", f"insertion of {s['part']}: {ins.reason}")


# -- sensing and the arm --------------------------------------------------------------------
def _look(mon, run: Run):
    s = run.slots
    part = _arg(run, 0) or s["part"]
    if mon.locator is None:
        return fail(run, "no_locator", "no locator was given to the monitor")
    try:
        if s.get("expected") is not None:
            request = mon.locator.measure(part, s["expected"], s.get("support_z"),
                                          s.get("stable_class"))
        else:
            request = mon.locator.start(part)
        found = mon.serve(request)
    except Exception as exc:  # noqa: BLE001 -- a vision failure is a sensing outcome
        return fail(run, "not_found", f"locating {part}: {exc}")
    mon.cell.event("located", run.step)
    run.obs["located"] = found
    return None


def _home(mon, run: Run):
    res = motion.move_path(mon.cell, motion.home_q(mon.cell)[None], held=mon.held, plan=True)
    return None if res.ok else motion_failure(run, res, "home")


def _push(mon, run: Run):
    start, direction, distance = run.args
    if mon.held is not None:
        return fail(run, "holding", f"push: holding {mon.held.part}")
    if start is None or direction is None or distance is None:
        return fail(run, "bad_argument", "push: needs a start point, a direction and a distance")
    res = push_line(mon.cell, start, direction, float(distance))
    run.obs.update({"push_travelled": res.travelled, "push_peak_force": res.peak_force})
    return None if res.ok else fail(run, res.kind, f"push: {res.reason}", **run.obs)


def _p(name, arity, commands, checks, failures, fn) -> tuple[str, Primitive]:
    return name, Primitive(name, arity, commands, checks, tuple(failures), fn)


# the registry: an explicit table, in the order docs/rules.md lists it
PRIMITIVES: dict[str, Primitive] = dict([
    _p("open_gripper", 1, "the fingers open to the grasp's width plus a margin",
       "nothing is held already", ("holding",), _open_gripper),
    _p("move_above", 2, "the tool to the grasp's approach point, back along its z",
       "the motion is reachable and collision-free", ("unreachable", "collision"), _move_above),
    _p("descend", 2, "a straight line down to the grasp",
       "the motion is reachable and collision-free", ("unreachable", "collision"), _descend),
    _p("close_gripper", 1, "the fingers close",
       "the opening is above 2 mm and within 4 mm of the grasp's width",
       ("missed_grasp", "part_moved"), _close_gripper),
    _p("lift", 1, "a straight line back to the approach point, holding the part",
       "the opening is still above 2 mm", ("dropped", "unreachable", "collision"), _lift),
    _p("transfer", 2, "the held part to above its target (the approach pose)",
       "the opening is still the held width (within 4 mm)",
       ("not_holding", "dropped", "grasp_changed", "unreachable", "collision"), _transfer),
    _p("transfer_mated", 3, "the held part to above its mated pose: the mate transform "
       "from the holder's pose, back along the mate vector",
       "the opening is still the held width (within 4 mm)",
       ("not_holding", "dropped", "grasp_changed", "unreachable", "collision"),
       _transfer_mated),
    _p("lower", 1, "a straight line down to the target, touching only its support",
       "the opening is still the held width", ("dropped", "grasp_changed", "collision"),
       _lower),
    _p("release", 0, "the fingers open; the part is no longer held", "a part was held",
       ("not_holding",), _release),
    _p("retreat", 0, "the tool backs off along its z by the approach distance",
       "the motion is reachable and collision-free", ("unreachable", "collision"), _retreat),
    _p("close_jaws", 1, "the fixture's jaws close",
       "the jaw opening is the part's extent (within 3 mm), not empty", ("fixture_failed",),
       _close_jaws),
    _p("open_jaws", 1, "the fixture's jaws open", "nothing", (), _open_jaws),
    _p("insert", 2, "a guarded, laterally compliant straight insertion along the mate vector "
       "(retries on rings of 0.2 mm)",
       "wrist force: axial under 25 N, lateral under 30 N, no stall, depth reached",
       ("jam", "collision", "unreachable"), _insert),
    _p("search_insert", 2, "a spiral search on the hole's rim under force control, then the "
       "guarded insertion (the fine-motion remedy of a failed mate check)",
       "wrist force: the rim felt, the part drops in within 4 mm radius; then as insert",
       ("jam", "collision", "unreachable", "not_holding"), _search_insert),
    _p("look", 1, "the cameras (overhead, and the gripper camera moved above the part)",
       "vision locates the part", ("not_found", "no_locator"), _look),
    _p("home", 0, "the arm to its home configuration", "the motion is collision-free",
       ("unreachable", "collision"), _home),
    _p("push", 3, "the closed gripper down beside a part, then a horizontal line at a low "
       "height (fingertips 4 mm above the table) along the push, then up",
       "nothing is held; the wrist force stays under 25 N (a camera look follows)",
       ("holding", "collision", "unreachable"), _push),
])


# the kind of each argument a primitive takes: the rule language's vocabulary declares them
# (iras.dsl.vocabulary.PRIMITIVES, so that `iras check` knows them without this module);
# run_sequence holds each call to it
PARAMS: dict[str, tuple[str, ...]] = PRIMITIVE_KINDS
assert set(PRIMITIVES) == set(PARAMS) and all(
    PRIMITIVES[n].arity == len(PARAMS[n]) for n in PARAMS), "primitives vs vocabulary"


def bind_args(call, params: tuple[str, ...] | None, bindings: dict[str, Value],
              own: dict[str, Value]) -> tuple[tuple, str | None]:
    """The values of a call's arguments: each named variable's binding, of the kind the
    primitive takes it as; a call without arguments takes the step's own value of each kind.
    Return (values, None) or ((), why not)."""
    if not call.args or not bindings:
        # a step built without the planner's bindings (scripted steps, tests): its own values
        return tuple(own[k].value if k in own else None for k in params or ()), None
    out = []
    for i, name in enumerate(call.args):
        v = bindings.get(name)
        if v is None:
            return (), (f"{call.text}: {name} is not bound by the action (bound: "
                        f"{', '.join(sorted(bindings)) or 'nothing'})")
        want = params[i] if params is not None and i < len(params) else None
        if want is not None and v.kind != want:
            return (), (f"{call.text}: argument {i + 1} of {call.name} is a {want}, but {name} "
                        f"is a {v.kind}")
        out.append(v.value)
    return tuple(out), None


def run_sequence(mon, step, calls, slots: dict, bindings: dict | None = None,
                 own: dict | None = None) -> Outcome:
    """Run the primitives `calls` over the step's slots, each with the values of the action
    variables it names (`bindings`) or the step's own values by kind; stop at the first
    failure."""
    run = Run(step, slots, bindings=dict(bindings or {}), own=dict(own or {}))
    for call in calls:
        prim = PRIMITIVES.get(call.name)
        if prim is None:
            return fail(run, "unknown_primitive", f"no primitive '{call.name}' is registered "
                        f"(known: {', '.join(PRIMITIVES)})")
        run.args, why = bind_args(call, PARAMS.get(call.name), run.bindings, run.own)
        if why is not None:
            return fail(run, "bad_argument", why)
        trace = getattr(mon, "primitives", None)
        if trace is not None:
            trace.append(call.text)
        out = prim.run(mon, run)
        if out is not None:
            return out
    return Outcome(True, step, None, run.obs)
