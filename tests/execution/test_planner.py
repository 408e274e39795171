"""The execution planner (Sec. VIII) against a scripted monitor: no physics, real geometry.

The scripted monitor answers Locate with poses the test chooses (the test is the world) and
runs every other step successfully unless told to fail one; the planner's decisions — arc
constraints, regrasp chains from G*, scheduling, recovery — are what is checked.
"""

from __future__ import annotations

import numpy as np
import pytest

from iras.execution import steps as S
from iras.execution.planner import ExecutionPlanner
from iras.geometry.placements import placement
from iras.geometry.transforms import rot
from iras.planning.api import plan_assembly


@pytest.fixture(scope="module")
def plan():
    return plan_assembly("peg_in_hole")


def resting(part: str, vertex: str, x: float, y: float, yaw_deg: float = 0.0) -> np.ndarray:
    """A pose of `part` resting in stable class `vertex` at (x, y), turned by yaw."""
    T = placement(vertex, part).world_from_object(x, y)
    R = rot("z", np.radians(yaw_deg))
    T[:3, :3] = R[:3, :3] @ T[:3, :3]
    return T


class ScriptedMonitor:
    """Locate returns the scripted poses in turn; other steps succeed unless scripted to fail."""

    def __init__(self, poses: dict[str, list[np.ndarray]], failures: list[tuple[type, str]] = (),
                 in_place: dict[str, tuple | list | None] | None = None):
        self.poses = {k: list(v) for k, v in poses.items()}
        self.failures = list(failures)
        self.steps: list = []
        # part -> world shift of what a Locate with an expected pose finds (None: not seen)
        self.in_place = dict(in_place or {})

    def run(self, step):
        self.steps.append(step)
        for i, (kind, why) in enumerate(self.failures):
            if isinstance(step, kind):
                del self.failures[i]
                return S.Outcome(False, step, S.Failure(why, f"scripted {why}"))
        if isinstance(step, S.Locate) and step.expected is not None:
            # measured where it should be: the world put it a scripted shift off, or hid it
            shift = self.in_place.get(step.part, (0.0, 0.0, 0.0))
            if isinstance(shift, list):          # one answer per look, the last one repeats
                shift = shift.pop(0) if len(shift) > 1 else shift[0]
            if shift is None:
                return S.Outcome(False, step, S.Failure("not_found", "scripted: not seen"))
            pose = np.array(step.expected, dtype=float)
            pose[:3, 3] += shift[:3]
            if len(shift) > 3:                   # (dx, dy, dz, turn about the vertical, deg)
                pose[:3, :3] = rot("z", np.radians(shift[3]))[:3, :3] @ pose[:3, :3]
            return S.Outcome(True, step, None, {"located": S.Located(pose, step.stable_class)})
        if isinstance(step, S.Locate):
            queue = self.poses[step.part]
            pose = queue.pop(0) if len(queue) > 1 else queue[0]
            from iras.geometry.placements import pose_class

            return S.Outcome(True, step, None,
                             {"located": S.Located(pose, pose_class(step.part, pose).name)})
        return S.Outcome(True, step)


def kinds(monitor) -> list[str]:
    """The step kinds run, without moves home and in-place measurements (see
    test_the_clamped_block_is_measured_and_mating_aims_at_it)."""
    return [type(s).__name__.lower() for s in monitor.steps
            if not isinstance(s, S.MoveHome) and getattr(s, "expected", None) is None]


def test_hole_up_block_needs_no_regrasp(plan):
    m = ScriptedMonitor({"block": [resting("block", "block_s6_r000", 0.75, -0.20, 20)],
                         "peg": [resting("peg", "peg_side_r000", 0.70, -0.30, 10)]})
    r = ExecutionPlanner(plan, m).run()
    assert r.ok, r.failure
    assert kinds(m) == ["locate", "pickup", "fixture", "locate", "pickup", "assemble"]
    assert r.regrasps.get("block", 0) == 0
    # the grasp bound for the fixture is one of the task plan's permissible block grasps
    from iras.geometry.grasps import grasp_classes

    cls = grasp_classes("block")
    fixture_classes = {cls[n] for n in plan.variable("grasp_2").values}
    pick = next(s for s in m.steps if isinstance(s, S.Pickup))
    assert pick.part == "block" and cls[pick.grasp_name] in fixture_classes
    # arcs of Fig. 14(c) were recorded for both ends of the block's transfer
    assert any(a.var == "grasp_2" and "pos_2" in a.variables for a in r.arcs)
    assert any(a.var == "grasp_2" and "fpos_0" in a.variables for a in r.arcs)


def test_hole_down_block_is_regrasped_through_the_reserved_region(plan):
    from iras.kb import get_kb

    m = ScriptedMonitor({"block": [resting("block", "block_s5_r000", 0.75, -0.20, 40)],
                         "peg": [resting("peg", "peg_side_r000", 0.70, -0.30, 10)]})
    r = ExecutionPlanner(plan, m).run()
    assert r.ok, r.failure
    assert r.regrasps["block"] >= 1
    ks = kinds(m)
    # pickup, putdown (regrasp) before the pickup that feeds the fixture
    assert ks[:4] == ["locate", "pickup", "putdown", "pickup"]
    assert ks.index("fixture") > ks.index("putdown")
    reg = get_kb().table.regions
    for s in m.steps:
        if isinstance(s, S.Putdown):
            x, y = s.world_from_object[:2, 3]
            assert reg["putdown_x"][0] <= x <= reg["putdown_x"][1]
            assert reg["putdown_y"][0] <= y <= reg["putdown_y"][1]


def test_scheduler_holds_the_part_until_its_next_action(plan):
    m = ScriptedMonitor({"block": [resting("block", "block_s5_r000", 0.75, -0.20, 40)],
                         "peg": [resting("peg", "peg_side_r000", 0.70, -0.30, 10)]})
    ExecutionPlanner(plan, m).run()
    ks = kinds(m)
    for i, k in enumerate(ks[:-1]):
        if k == "pickup":   # a held part is put down, fixtured or assembled next
            assert ks[i + 1] in ("putdown", "fixture", "assemble")


def test_missed_pickup_is_recovered_by_sensing_again(plan):
    block = resting("block", "block_s6_r000", 0.75, -0.20, 20)
    moved = resting("block", "block_s6_r000", 0.72, -0.25, 50)
    m = ScriptedMonitor({"block": [block, moved], "peg": [resting("peg", "peg_side_r000", 0.70, -0.30)]},
                        failures=[(S.Pickup, "missed_grasp")])
    r = ExecutionPlanner(plan, m).run()
    assert r.ok, r.failure
    assert r.replans == 1
    ks = kinds(m)
    assert ks[:4] == ["locate", "pickup", "locate", "pickup"]
    # the retried pickup goes to the re-sensed pose, not the old one
    picks = [s for s in m.steps if isinstance(s, S.Pickup)]
    assert np.allclose(picks[1].world_from_object[:2, 3], moved[:2, 3], atol=1e-9)


@pytest.mark.parametrize("why", ["part_moved", "missed_grasp"])
def test_a_grasp_that_closed_wrong_is_not_tried_again_on_the_same_part(plan, why):
    """The part is sensed where it was (it leans on something vision cannot tell, say): the
    pickup after the failure uses another permissible grasp, not the one that closed wrong;
    twice wrong, a third one (seed 29 retried one grasp six times)."""
    block = resting("block", "block_s6_r000", 0.75, -0.20, 20)
    m = ScriptedMonitor({"block": [block], "peg": [resting("peg", "peg_side_r000", 0.70, -0.30)]},
                        failures=[(S.Pickup, why), (S.Pickup, why)])
    r = ExecutionPlanner(plan, m).run()
    assert r.ok, r.failure
    picks = [s for s in m.steps if isinstance(s, S.Pickup) and s.part == "block"]
    assert len(picks) >= 3
    assert len({p.grasp_name for p in picks[:3]}) == 3, [p.grasp_name for p in picks]


def test_the_arm_leaves_the_camera_view_before_each_locate(plan):
    m = ScriptedMonitor({"block": [resting("block", "block_s6_r000", 0.75, -0.20, 20)],
                         "peg": [resting("peg", "peg_side_r000", 0.70, -0.30)]})
    ExecutionPlanner(plan, m).run()
    for i, s in enumerate(m.steps):
        if isinstance(s, S.Locate) and s.expected is None:   # the overhead camera is used
            assert isinstance(m.steps[i - 1], S.MoveHome)


# a failed assemble -> the steps the recovery runs before the assemble again
AFTER_ASSEMBLE = [
    # a jam: the peg set down, the block re-clamped (rules/reclamp.rules) and measured
    # (not in kinds), the peg located and taken again
    ("jam", ["putdown", "primitives", "locate", "pickup", "assemble"]),
    # noisy seed 29: the two-grasp remedy's second pickup closed wrong and left the peg on the
    # table; the assemble found the hand empty and the run ended
    ("not_holding", ["locate", "pickup", "assemble"]),
]


@pytest.mark.parametrize("why, after", AFTER_ASSEMBLE, ids=[r[0] for r in AFTER_ASSEMBLE])
def test_a_failed_assemble_is_recovered(plan, why, after):
    m = ScriptedMonitor({"block": [resting("block", "block_s6_r000", 0.75, -0.20, 20)],
                         "peg": [resting("peg", "peg_side_r000", 0.70, -0.30)]},
                        failures=[(S.Assemble, why)])
    r = ExecutionPlanner(plan, m).run()
    assert r.ok, r.failure
    ks = kinds(m)
    j = ks.index("assemble")
    assert ks[j + 1:] == after


@pytest.mark.parametrize("step_kind, name", [(S.Fixture, "fixture"), (S.Assemble, "assemble")])
def test_a_changed_grasp_sets_the_part_down_and_grasps_it_afresh(plan, step_kind, name):
    from iras.kb import get_kb

    m = ScriptedMonitor({"block": [resting("block", "block_s6_r000", 0.75, -0.20, 20)],
                         "peg": [resting("peg", "peg_side_r000", 0.70, -0.30)]},
                        failures=[(step_kind, "grasp_changed")])
    ep = ExecutionPlanner(plan, m)
    r = ep.run()
    assert r.ok, r.failure
    whys = {x.why for x in ep.plan.actions.values() if x.origin == "recovery"}
    assert {"set down after a changed grasp", "re-sense after a changed grasp",
            "grasp afresh after a changed grasp"} <= whys
    ks = kinds(m)
    j = ks.index(name)
    assert ks[j + 1:j + 5] == ["putdown", "locate", "pickup", name]
    put = next(s for s in m.steps if isinstance(s, S.Putdown))
    reg = get_kb().table.regions
    x, y = put.world_from_object[:2, 3]
    assert reg["putdown_x"][0] <= x <= reg["putdown_x"][1]
    assert reg["putdown_y"][0] <= y <= reg["putdown_y"][1]
    assert any("a changed grasp" in line for line in r.log)


def test_repeated_failures_end_with_a_reason(plan):
    m = ScriptedMonitor({"block": [resting("block", "block_s6_r000", 0.75, -0.20, 20)],
                         "peg": [resting("peg", "peg_side_r000", 0.70, -0.30)]},
                        failures=[(S.Pickup, "missed_grasp")] * 20)
    r = ExecutionPlanner(plan, m, max_replans=3).run()
    assert not r.ok
    assert "missed_grasp" in r.failure and "gave up" in r.failure


def _fixture_pose(part="block"):
    from iras.geometry.fixture import fixture_pose

    return fixture_pose(None, "block", "clamp")


@pytest.mark.parametrize("shift, aimed", [
    # along the jaws (clamp y): the sensed shift is taken
    ((0.0, 0.006, 0.0), (0.0, 0.006)),
    ((0.0, -0.012, 0.0), (0.0, -0.012)),
    # error rows: across the jaws (the fixed jaw fixes it) or too far: a misreading, FTm kept
    ((0.010, 0.0, 0.0), (0.0, 0.0)),
    ((0.0, 0.05, 0.0), (0.0, 0.0)),
])
def test_the_clamped_block_is_measured_and_mating_aims_at_it(plan, shift, aimed):
    from iras.geometry.fixture import world_from_fixture
    from iras.geometry.reach import mated_pose

    Wc = world_from_fixture()
    world_shift = Wc[:3, :3] @ np.asarray(shift)
    m = ScriptedMonitor({"block": [resting("block", "block_s6_r000", 0.75, -0.20, 20)],
                         "peg": [resting("peg", "peg_side_r000", 0.70, -0.30, 10)]},
                        in_place={"block": world_shift})
    r = ExecutionPlanner(plan, m).run()
    assert r.ok, r.failure
    fix = next(i for i, s in enumerate(m.steps) if isinstance(s, S.Fixture))
    after = [s for s in m.steps[fix + 1:] if not isinstance(s, S.MoveHome)]
    # the measurement comes right after the clamp closes, at FTm, in the class of FTm
    FT = _fixture_pose(part="block").world_from_object_fixtured
    assert isinstance(after[0], S.Locate) and after[0].expected is not None
    assert np.allclose(after[0].expected, FT)
    assert after[0].stable_class == "block_s6"
    assert after[0].support_z == pytest.approx(0.45 + 0.02)
    ins = next(s for s in m.steps if isinstance(s, S.Assemble))
    want = np.array(FT)
    want[:3, 3] += Wc[:3, :3] @ np.array([aimed[0], aimed[1], 0.0])
    # the peg's mated pose is the one of the block where it was measured
    peg_at = mated_pose(want, "peg")
    assert np.linalg.norm(ins.world_from_object[:3, 3] - peg_at[:3, 3]) < 1e-6
    assert r.sensing_requests == 4      # locate x2, the block in the clamp, the peg again


def test_a_failed_clamp_measurement_keeps_the_planned_pose(plan):
    from iras.geometry.reach import mated_pose

    m = ScriptedMonitor({"block": [resting("block", "block_s6_r000", 0.75, -0.20, 20)],
                         "peg": [resting("peg", "peg_side_r000", 0.70, -0.30, 10)]},
                        in_place={"block": None})
    r = ExecutionPlanner(plan, m).run()
    assert r.ok, r.failure
    ins = next(s for s in m.steps if isinstance(s, S.Assemble))
    FT = _fixture_pose(part="block").world_from_object_fixtured
    assert np.linalg.norm(ins.world_from_object[:3, 3] - mated_pose(FT, "peg")[:3, 3]) < 1e-6
    assert any("not measured" in line for line in r.log)


@pytest.mark.parametrize("moved, replanned", [
    ((0.0, 0.0, 0.0), False),
    ((0.0012, 0.0, 0.0), False),     # within VERIFY_POS_TOL: the same pose
    ((0.03, -0.02, 0.0), True),      # nudged: the pickup goes to where it is now
])
def test_a_cylinder_is_looked_at_again_before_its_pickup(plan, moved, replanned):
    peg = resting("peg", "peg_side_r000", 0.70, -0.30, 10)
    m = ScriptedMonitor({"block": [resting("block", "block_s6_r000", 0.75, -0.20, 20)],
                         "peg": [peg]}, in_place={"peg": moved})
    r = ExecutionPlanner(plan, m).run()
    assert r.ok, r.failure
    looks = [s for s in m.steps if isinstance(s, S.Locate) and s.part == "peg"
             and s.expected is not None]
    assert len(looks) == 1 and looks[0].stable_class == "peg_side"
    assert np.allclose(looks[0].expected, peg)
    pick = next(s for s in m.steps if isinstance(s, S.Pickup) and s.part == "peg")
    from iras.geometry.grasps import canonical_pose

    want = peg.copy()
    if replanned:
        want[:3, 3] += moved
    assert np.allclose(pick.world_from_object[:3, 3], canonical_pose("peg", want)[:3, 3])
    assert any("moved since it was located" in line for line in r.log) == replanned
    # the block (a box: its width check tells) is not looked at again before its pickup
    FT = _fixture_pose(part="block").world_from_object_fixtured
    block_looks = [s for s in m.steps if isinstance(s, S.Locate) and s.part == "block"
                   and s.expected is not None]
    assert len(block_looks) == 1 and np.allclose(block_looks[0].expected, FT)   # in the clamp


def test_a_cylinder_never_seen_again_is_located_afresh_a_bounded_number_of_times(plan):
    m = ScriptedMonitor({"block": [resting("block", "block_s6_r000", 0.75, -0.20, 20)],
                         "peg": [resting("peg", "peg_side_r000", 0.70, -0.30, 10)]},
                        in_place={"peg": None})
    r = ExecutionPlanner(plan, m).run()
    assert r.ok, r.failure
    looks = [s for s in m.steps if isinstance(s, S.Locate) and s.part == "peg"]
    # located, looked at again (unseen), located afresh, looked again (unseen), located
    # afresh; then the pickup goes ahead on the last locate
    assert [s.expected is not None for s in looks] == [False, True, False, True, False]


@pytest.mark.parametrize("after_jam, ok", [
    ((0.0, 0.005, 0.0), True),       # dragged along the jaws: the next insertion aims there
    ((0.012, 0.0, 0.0), False),      # error rows: out of its clamped pose, the run ends;
    (None, False),                   # not measurable (tilted in the jaws): the same
])
def test_the_clamped_block_is_measured_again_after_a_jam(plan, after_jam, ok):
    from iras.geometry.fixture import world_from_fixture
    from iras.geometry.reach import mated_pose

    Wc = world_from_fixture()
    m = ScriptedMonitor({"block": [resting("block", "block_s6_r000", 0.75, -0.20, 20)],
                         "peg": [resting("peg", "peg_side_r000", 0.70, -0.30)]},
                        failures=[(S.Assemble, "jam")],
                        in_place={"block": [(0.0, 0.0, 0.0), None if after_jam is None
                                            else tuple(Wc[:3, :3] @ after_jam)]})
    r = ExecutionPlanner(plan, m).run()
    block_looks = [i for i, s in enumerate(m.steps) if isinstance(s, S.Locate)
                   and s.part == "block" and s.expected is not None]
    assert len(block_looks) == 2
    # the second look comes after the jam, with the gripper empty (after the peg's putdown)
    put = max(i for i, s in enumerate(m.steps) if isinstance(s, S.Putdown))
    assert block_looks[1] > put
    assert r.ok == ok, r.failure
    if ok:
        ins = [s for s in m.steps if isinstance(s, S.Assemble)][-1]
        want = np.array(_fixture_pose(part="block").world_from_object_fixtured)
        want[:3, 3] += Wc[:3, :3] @ np.asarray(after_jam)
        assert np.linalg.norm(ins.world_from_object[:3, 3] - mated_pose(want, "peg")[:3, 3]) < 1e-6
    elif after_jam is None:
        assert "not measured in clamp after the jammed insertion" in r.failure
    else:
        assert "dragged out of its clamped pose" in r.failure


@pytest.mark.parametrize("rules, after, ok", [
    # after the jam, with the gripper empty, the rule set's re-clamping action (found by its
    # effect) runs, then the block is measured; square, the insertion goes on
    ("shipped", (0.0, 0.0, 0.0), True),
    ("shipped", (0.0, 0.0, 0.0, 3.0), True),      # turned 3 deg: within FIXTURE_TURN_MAX
    # error row: turned 8 deg even after the re-clamp: out of its clamped pose, the run ends
    ("shipped", (0.0, 0.0, 0.0, 8.0), False),
    # without rules/reclamp.rules nothing re-clamps: measured as it is, the same verdicts
    ("no reclamp", (0.0, 0.0, 0.0), True),
    ("no reclamp", (0.0, 0.0, 0.0, 8.0), False),
])
def test_after_a_jam_the_clamped_part_is_reclamped_then_measured(plan, tmp_path, rules, after,
                                                                   ok):
    import shutil
    from pathlib import Path

    folder = None
    if rules != "shipped":
        folder = tmp_path / "rules"
        shutil.copytree(Path(__file__).resolve().parents[2] / "rules", folder,
                        ignore=shutil.ignore_patterns("examples", "reclamp.rules"))
    m = ScriptedMonitor({"block": [resting("block", "block_s6_r000", 0.75, -0.20, 20)],
                         "peg": [resting("peg", "peg_side_r000", 0.70, -0.30)]},
                        failures=[(S.Assemble, "jam")],
                        in_place={"block": [(0.0, 0.0, 0.0), after]})
    r = ExecutionPlanner(plan, m, rules=folder).run()
    assert r.ok == ok, r.failure
    runs = [s for s in m.steps if isinstance(s, S.Primitives)]
    assert len(r.reclamps) == 1 and r.reclamps[0]["ok"] == (rules == "shipped")
    if rules == "shipped":
        assert [tuple(c.name for c in s.execution) for s in runs] == [("open_jaws", "close_jaws")]
        # after the jam's putdown, before the block's second look
        i = m.steps.index(runs[0])
        put = max(j for j, s in enumerate(m.steps) if isinstance(s, S.Putdown))
        nxt = next(s for s in m.steps[i:] if isinstance(s, (S.Locate, S.Assemble)))
        assert i > put and isinstance(nxt, S.Locate) and nxt.part == "block" \
            and nxt.expected is not None
    else:
        assert runs == [] and r.reclamps[0]["action"] is None
    if not ok:
        assert "dragged out of its clamped pose" in r.failure and "turned 8.0 deg" in r.failure


def test_a_part_not_seen_again_after_two_recoveries_is_picked_by_the_pending_pickup(plan):
    """Harsh seed 43 (off, 0eb1a7a-d767efb): a jam, then the set-down after it finds the grasp
    changed, so a second set-down, locate and pickup go before it; the peg is then not seen
    again before that second pickup. The re-locate must redo that pickup, not the first
    recovery's (which waits behind the set-down): the run ended with the set-down's grasp
    unbound ('transfer(Grasp, Pos): Grasp is not bound')."""
    m = ScriptedMonitor({"block": [resting("block", "block_s6_r000", 0.75, -0.20, 20)],
                         "peg": [resting("peg", "peg_side_r000", 0.70, -0.30, 10)]},
                        failures=[(S.Assemble, "jam"), (S.Putdown, "grasp_changed")],
                        in_place={"peg": [(0.0, 0.0, 0.0), None, (0.0, 0.0, 0.0)]})
    r = ExecutionPlanner(plan, m).run()
    assert r.ok, r.failure
    ks = kinds(m)
    j = ks.index("assemble")
    # set down (the grasp changed), set down again, the block re-clamped, the peg located,
    # (unseen) located afresh, taken, set down where the first set-down meant to, located,
    # taken, assembled
    assert ks[j + 1:] == ["putdown", "putdown", "primitives", "locate", "locate", "pickup",
                          "putdown", "locate", "pickup", "assemble"], ks[j + 1:]
    # every set-down after the jam ran with a grasp the arcs had chosen
    puts = [x for x in r.executed if x.startswith("putdown(")]
    assert len(puts) == 2 and all("=peg_g" in x for x in puts), puts
