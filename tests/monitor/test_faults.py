"""The monitor detects every injected fault: a moved part, a slipping or knocked grasp, jams.

Each test fails if the corresponding sensor check is removed from the monitor (the step would
then report success, or a different failure).
"""

from __future__ import annotations

import pytest

from iras.cell import scripted
from iras.cell.scoring import inserted
from iras.execution import faults, monitor
from iras.execution import scripted as script
from iras.execution.monitor import Monitor
from iras.execution.steps import Locate, Putdown

from .conftest import TruthLocator, clamped_block_and_held_peg, place

pytestmark = pytest.mark.slow


def _located_pickup(cell, part, fault):
    cell.reset()
    pose = place(cell, part, "f6" if part == "block" else "side", 0.70, -0.25, 0.3)
    mon = Monitor(cell, TruthLocator(cell))
    faults.FaultInjector([fault]).install(cell)
    try:
        loc = mon.run(Locate(part))
        assert loc.ok
        sensed = loc.observations["located"].pose
        assert abs(sensed[:3, 3] - pose[:3, 3]).max() < 1e-6
        return mon, mon.run(script.pickup(cell, part, sensed))
    finally:
        cell.hooks.clear()


@pytest.mark.parametrize("part", ["block", "peg"])
def test_part_pushed_away_after_locate_is_a_missed_grasp(cell, part):
    mon, out = _located_pickup(cell, part, faults.Nudge(part, dx=0.10, dy=0.0, dyaw_deg=30))
    assert not out.ok
    assert out.failure.kind == "missed_grasp", out.failure
    assert out.observations["width_closed"] < 0.002
    assert mon.held is None


def test_part_pushed_into_the_fingers_path_is_refused_or_detected(cell):
    _mon, out = _located_pickup(cell, "block", faults.Nudge("block", dx=0.0, dy=0.03,
                                                          dyaw_deg=10))
    assert not out.ok
    assert out.failure.kind in ("collision", "part_moved", "missed_grasp"), out.failure


def test_untouched_pickup_succeeds(cell):
    _mon, out = _located_pickup(cell, "block", faults.Nudge("nothing"))
    assert out.ok, out.failure
    assert abs(out.observations["width_lifted"] - 0.060) < 0.002


@pytest.mark.parametrize("fault", [faults.Slip("block"),
                                   faults.Knock("block")],
                         ids=["slip", "knock"])
def test_grasp_lost_in_transfer_is_detected(cell, fault):
    mon, out = _located_pickup(cell, "block", fault)
    # the lift check may already catch a knock; otherwise the transfer check must
    if out.ok:
        goal = scripted.flat_pose(cell, "block", "f6", 0.65, 0.15)
        out = mon.run(Putdown("block", goal))
    assert not out.ok
    from iras.cell import motion

    if motion._touching_part(cell) == "block":
        # the knock left the block caught between the pads at another width (truth says it
        # is still held): the monitor must say so, not "dropped"
        assert out.failure.kind == "grasp_changed", out.failure
        assert mon.held is not None
    else:
        assert out.failure.kind == "dropped", out.failure
        assert "dropped" in out.failure.reason
        assert mon.held is None


def test_a_slip_is_one_pickup_not_a_broken_gripper(cell):
    import pybullet as pb

    from iras.cell import motion

    _located_pickup(cell, "block", faults.Slip("block"))
    # the part slid out and stays out (the recovered grip does not pull it back) ...
    assert motion._touching_part(cell) is None and cell.grip is None
    # ... and the pads have their own friction again for the next pickup
    r = cell.robot
    for f in r.fingers:
        assert pb.getDynamicsInfo(r.body, f, physicsClientId=cell.cid)[1] == pytest.approx(
            cell.kb.gripper.finger_friction)


@pytest.mark.parametrize("angle", [25.0, -30.0])
def test_a_part_turned_in_the_fingers_is_a_changed_grasp_still_held(cell, angle):
    mon, out = _located_pickup(cell, "block", faults.Twist("block", angle))
    assert out.ok, out.failure
    goal = scripted.flat_pose(cell, "block", "f6", 0.65, 0.15)
    out = mon.run(Putdown("block", goal))
    assert not out.ok
    assert out.failure.kind == "grasp_changed", out.failure
    assert abs(out.failure.data["width"] - out.failure.data["held_width"]) > monitor.WIDTH_TOL
    # still in the hand: the monitor keeps holding it (a putdown elsewhere can follow)
    assert mon.held is not None and mon.held.part == "block"
    from iras.cell import motion

    assert motion.held_part(cell) == "block"


def _sensed_by_force(out):
    """The jam was read on the wrist F/T sensor (not only from a lack of progress)."""
    assert "force" in out.failure.reason or " N)" in out.failure.reason, out.failure.reason
    assert out.observations["peak_axial"] > monitor.AXIAL_SOFT


def test_obstacle_in_the_hole_is_a_jam(cell):
    mon, step = clamped_block_and_held_peg(cell)
    faults.FaultInjector([faults.HoleObstacle("block", 0.02)]).install(cell)
    try:
        out = mon.run(step)
    finally:
        cell.hooks.clear()
    assert not out.ok
    assert out.failure.kind == "jam", out.failure
    _sensed_by_force(out)
    assert out.observations["depth_reached"] < step.approach_distance - 0.005


def test_hole_offset_lands_on_the_rim_and_jams(cell):
    mon, step = clamped_block_and_held_peg(cell)
    out = mon.run(faults.offset_target(step, 0.0015))
    assert not out.ok
    assert out.failure.kind == "jam", out.failure
    _sensed_by_force(out)
    ok, *_ = inserted(cell)
    assert not ok


def test_aligned_insertion_succeeds_and_scores(cell):
    mon, step = clamped_block_and_held_peg(cell)
    out = mon.run(step)
    assert out.ok, out.failure
    ok, _off, _depth_err, why = inserted(cell)
    assert ok, why
