"""Every registered primitive's sensor check fails, with its typed failure, when the cell
misbehaves (issue 13): a scripted cell per row, the primitive run through the monitor."""

from __future__ import annotations

import numpy as np
import pytest

from iras.cell import motion, scripted, sensors
from iras.execution import faults
from iras.execution import scripted as script
from iras.execution.monitor import Monitor
from iras.execution.primitives import PRIMITIVES
from iras.execution.steps import Call, Primitives, Putdown, Value, calls

from .conftest import TruthLocator, clamped_block_and_held_peg, place

pytestmark = pytest.mark.slow


def _picked(cell, fault=None):
    """Reset, rest the block on f6 and pick it up (with `fault` installed); (monitor, pick,
    outcome)."""
    cell.reset()
    pose = place(cell, "block", "f6", 0.70, -0.25, 0.3)
    mon = Monitor(cell, TruthLocator(cell))
    pick = script.pickup(cell, "block", pose)
    if fault is not None:
        faults.FaultInjector([fault]).install(cell)
    try:
        return mon, pick, mon.run(pick)
    finally:
        cell.hooks.clear()


def _goal(cell, dz=0.0):
    reg = cell.kb.table.regions
    W = scripted.flat_pose(cell, "block", "f6", np.mean(reg["putdown_x"]),
                           np.mean(reg["putdown_y"]), 0.0)
    W[2, 3] += dz
    return W


def _place_slots(W, approach=0.08):
    above = np.array(W)
    above[2, 3] += 0.08
    return {"world_from_object": W, "approach_pose": above, "approach": approach,
            "may_touch": ("table",)}


def open_gripper_while_holding(cell):
    mon, _pick, out = _picked(cell)
    assert out.ok
    return mon.run(Primitives("block", {"width": 0.05}, execution=calls("open_gripper")))


def move_above_out_of_reach(cell):
    cell.reset()
    far = np.eye(4)
    far[:3, 3] = [4.0, 0.0, 0.5]
    slots = {"world_from_object": far, "object_from_tool": np.eye(4), "approach": 0.08}
    return Monitor(cell).run(Primitives("block", slots, execution=calls("move_above")))


def descend_out_of_reach(cell):
    cell.reset()
    far = np.eye(4)
    far[:3, 3] = [4.0, 0.0, 0.5]
    slots = {"world_from_object": far, "object_from_tool": np.eye(4), "approach": 0.08}
    return Monitor(cell).run(Primitives("block", slots, execution=calls("descend")))


def close_gripper_on_a_moved_part(cell):
    cell.reset()
    pose = place(cell, "block", "f6", 0.70, -0.25, 0.3)
    pick = script.pickup(cell, "block", pose)
    place(cell, "block", "f6", 0.95, 0.30, 0.0)          # moved after it was sensed
    return Monitor(cell).run(pick)


class _Vanish:
    """The part leaves the fingers outright once lifted (taken out of the cell's reach)."""

    part = "block"

    def __init__(self, event: str = "lifted"):
        self.event = event

    def fire(self, cell, step) -> bool:
        if cell.grip is not None:
            cell.grip.release(cell)
        cell.place(self.part, scripted.flat_pose(cell, self.part, "f6", 1.05, 0.45))
        cell.step(120)
        return True


def lift_losing_the_part(cell):
    return _picked(cell, _Vanish())[2]


@pytest.mark.parametrize("event", ["lifted", "transferred"])
def test_fingers_that_read_empty_open_where_they_are(cell, event):
    """A 'dropped' lets go at once (issue 15, noisy seeds 12, 36, 37: a peg pulled 19 mm
    along the pads by a jam hung on their tips with the opening at 0 mm, was carried off by
    the recovery's moves and fell off the table; let go, it falls where the next look finds
    it)."""
    mon, _pick, out = _picked(cell, _Vanish(event) if event == "lifted" else None)
    if event == "transferred":
        assert out.ok, out.failure
        faults.FaultInjector([_Vanish(event)]).install(cell)
        out = mon.run(Putdown("block", _goal(cell)))
        cell.hooks.clear()
    assert not out.ok and out.failure.kind == "dropped", out.failure
    opening = sensors.gripper_width(cell)
    assert opening > 0.02, f"the fingers stayed closed ({opening * 1000:.1f} mm) after {event}"
    assert mon.held is None


def transfer_with_a_turned_grasp(cell):
    mon, _pick, out = _picked(cell, faults.Twist("block", 25.0))
    assert out.ok, out.failure
    return mon.run(Putdown("block", _goal(cell)))


def transfer_mated_with_a_turned_grasp(cell):
    mon, pick, out = _picked(cell, faults.Twist("block", 25.0))
    assert out.ok, out.failure
    W = _goal(cell)
    holder = np.eye(4)
    holder[:3, 3] = W[:3, 3] - [0.0, 0.0, 0.03]      # a holder pose below the target
    step = Primitives("block", _place_slots(W),
                      execution=(Call("transfer_mated", ("G", "H", "M")),),
                      bindings={"G": Value("grasp", pick.own()["grasp"].value),
                                "H": Value("pose", holder),
                                "M": Value("transform", np.linalg.inv(holder) @ W)})
    return mon.run(step)


def lower_into_the_table(cell):
    mon, _pick, out = _picked(cell)
    assert out.ok, out.failure
    W = _goal(cell, dz=-0.05)
    slots = _place_slots(W)
    slots["approach_pose"][2, 3] += 0.05
    return mon.run(Primitives("block", slots, execution=calls("transfer lower")))


def release_with_nothing_held(cell):
    cell.reset()
    return Monitor(cell).run(Primitives("block", {}, execution=calls("release")))


def retreat_out_of_reach(cell):
    mon, _pick, out = _picked(cell)
    assert out.ok, out.failure
    slots = _place_slots(_goal(cell), approach=3.0)
    return mon.run(Primitives("block", slots,
                              execution=calls("transfer lower release retreat")))


def jaws_closing_on_nothing(cell):
    cell.reset()
    name = next(iter(cell.kb.fixtures))
    motion.fixture_jaws(cell, name, close=False)
    return Monitor(cell).run(Primitives("block", {"fixture": name}, execution=calls("close_jaws")))


def insert_into_a_blocked_hole(cell):
    mon, step = clamped_block_and_held_peg(cell)
    faults.FaultInjector([faults.HoleObstacle("block", 0.02)]).install(cell)
    try:
        return mon.run(step)
    finally:
        cell.hooks.clear()


def search_insert_into_a_blocked_hole(cell):
    import dataclasses

    mon, step = clamped_block_and_held_peg(cell)
    step = dataclasses.replace(step, execution=calls("transfer search_insert release retreat"))
    faults.FaultInjector([faults.HoleObstacle("block", 0.02)]).install(cell)
    try:
        return mon.run(step)
    finally:
        cell.hooks.clear()


class _Blind:
    def start(self, part):
        raise RuntimeError(f"{part} is not in view")

    measure = start


def look_with_a_blind_camera(cell):
    cell.reset()
    return Monitor(cell, _Blind()).run(Primitives("block", {}, execution=calls("look")))


def look_with_no_locator(cell):
    cell.reset()
    return Monitor(cell).run(Primitives("block", {}, execution=calls("look")))


def push_into_the_clamp(cell):
    cell.throw(1)
    values = {"Start": Value("point", (0.90, 0.08)), "Dir": Value("vector", (0.0, 1.0)),
              "Dist": Value("distance", 0.12)}
    return Monitor(cell).run(Primitives("block", {}, bindings=values,
                                        execution=(Call("push", ("Start", "Dir", "Dist")),)))


# primitive, the misbehaving cell, the failure kind it must report, the primitive that reports
CASES = [
    ("open_gripper", open_gripper_while_holding, "holding"),
    ("move_above", move_above_out_of_reach, "unreachable"),
    ("descend", descend_out_of_reach, "unreachable"),
    ("close_gripper", close_gripper_on_a_moved_part, "missed_grasp"),
    ("lift", lift_losing_the_part, "dropped"),
    ("transfer", transfer_with_a_turned_grasp, "grasp_changed"),
    ("transfer_mated", transfer_mated_with_a_turned_grasp, "grasp_changed"),
    ("lower", lower_into_the_table, "collision"),
    ("release", release_with_nothing_held, "not_holding"),
    ("retreat", retreat_out_of_reach, "unreachable"),
    ("close_jaws", jaws_closing_on_nothing, "fixture_failed"),
    ("insert", insert_into_a_blocked_hole, "jam"),
    ("search_insert", search_insert_into_a_blocked_hole, "jam"),
    ("look", look_with_a_blind_camera, "not_found"),
    ("look", look_with_no_locator, "no_locator"),
    ("push", push_into_the_clamp, "collision"),
]
# primitives whose check cannot fail in a scripted cell, and why
NO_CASE = {"open_jaws": "it only opens the jaws; nothing is expected of them",
           "home": "home is a free joint-space move above everything the cell holds"}


@pytest.mark.parametrize("name, misbehave, kind", CASES, ids=[c[1].__name__ for c in CASES])
def test_the_primitive_reports_its_failure(cell, name, misbehave, kind):
    out = misbehave(cell)
    assert not out.ok, f"{name}: the misbehaving cell went unnoticed"
    assert out.failure.kind == kind, out.failure
    assert kind in PRIMITIVES[name].failures


def test_the_failing_primitive_is_the_one_named(cell):
    mon, _pick, out = _picked(cell)
    assert out.ok
    mon.primitives.clear()
    out = mon.run(Primitives("block", {}, execution=(Call("release"), Call("release"))))
    assert not out.ok and out.failure.kind == "not_holding"
    assert mon.primitives == ["release", "release"]       # the second one failed


def test_every_primitive_has_a_case():
    covered = {c[0] for c in CASES} | set(NO_CASE)
    assert covered == set(PRIMITIVES)
    assert all(not PRIMITIVES[n].failures or n == "home" for n in NO_CASE)


def test_docs_list_every_primitive():
    from pathlib import Path

    doc = (Path(__file__).resolve().parents[2] / "docs/rules.md").read_text(encoding="utf-8")
    table = doc[doc.index("### The primitives and their checks"):]
    assert all(f"| `{name}` |" in table for name in PRIMITIVES)
