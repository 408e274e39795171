"""reachable / mate_reachable with collisions, the stored G*, regrasp plans, throw statistics."""

import json
import math

import numpy as np
import pytest

from iras.geometry import collision as col
from iras.geometry import regrasp_graph as rg
from iras.geometry import transforms as tf
from iras.geometry.constraints import fixture_goal_grasps, mate_goal_grasps
from iras.geometry.fixture import fixture_pose
from iras.geometry.grasps import grasp, grasp_classes, grasps, world_from_tool
from iras.geometry.reach import fixture_reachable, mate_reachable, reachable, reachable_many, robot
from iras.geometry.throws import throw_poses, throw_statistics

THROW_F6 = tf.trans(0.75, -0.2, 0.47) @ tf.rot("z", math.radians(30))    # hole up


def test_reachable_top_grasp_and_record():
    r = reachable(grasp("block_g1"), THROW_F6)
    assert r.ok, r.reason
    R = robot()
    assert np.allclose(R.fk(r.q_grasp), r.world_from_tool, atol=1e-9)
    assert np.allclose(R.fk(r.q_approach), r.world_from_tool_approach, atol=1e-9)
    # the approach point is 8 cm back along the tool z
    d = r.world_from_tool[:3, 3] - r.world_from_tool_approach[:3, 3]
    assert np.allclose(d, 0.08 * r.world_from_tool[:3, 2])
    assert np.abs(r.q_grasp - r.q_approach).max() < 1.0


@pytest.mark.parametrize("pose,g,reason", [
    (THROW_F6 @ tf.rot("x", math.pi), "block_g1", "collision: "),       # f5 down: via table
    (tf.trans(2.5, 0, 0.47), "block_g1", "out of reach"),
    (tf.trans(0.75, -0.2, 0.47), "block_g20", "collision: palm/table"),   # side, too low
])
def test_unreachable_reasons(pose, g, reason):
    r = reachable(grasp(g), pose)
    assert not r.ok and reason in r.reason and r.q_grasp is None


def test_other_parts_block_the_approach():
    P = THROW_F6
    g = grasp("block_g1")
    T = world_from_tool(g, P)
    # a peg standing right where a finger comes down
    finger = T @ tf.trans(0, 0.035 + 0.005, -0.02)
    peg = tf.trans(finger[0, 3], finger[1, 3], 0.45 + 0.03)
    from iras.geometry.reach import pickup_scene
    scene = pickup_scene("block", P, others=[("peg", peg)])
    r = reachable(g, P, scene=scene)
    assert not r.ok and "other_peg" in r.reason


def test_reachable_many_matches_single():
    gs = grasps("block")
    many = reachable_many(gs, THROW_F6)
    for g, m in list(zip(gs, many))[::5]:
        one = reachable(g, THROW_F6)
        assert one.ok == m.ok
        if one.ok:
            assert np.allclose(one.q_grasp, m.q_grasp)


@pytest.mark.parametrize("shift", [(0.0, 0.0), (0.0, 0.012), (0.02, -0.03), (0.4, 0.0)])
def test_vectorised_fixture_and_mate_checks_match_the_single_ones(shift):
    from iras.geometry.reach import fixture_reachable_many, mate_reachable_many

    fp = fixture_pose(part="block")
    gb, gp = grasps("block"), grasps("peg")
    assert fixture_reachable_many(gb, fp) == [fixture_reachable(g, fp).ok for g in gb]
    Wb = fp.world_from_object_fixtured.copy()
    Wb[:2, 3] += shift                       # 0.4 m off: most grasps fail (an error row)
    many = mate_reachable_many(gp, Wb)
    assert many == [mate_reachable(g, Wb).ok for g in gp]
    assert any(many) == (shift[0] < 0.1)
    assert fixture_reachable_many([], fp) == [] and mate_reachable_many([], Wb) == []


def test_gripper_sweep_is_the_union_of_samples():
    T = tf.trans(0.7, 0.0, 0.5) @ tf.rot("x", math.pi)
    swept = col.gripper_shapes(T, 0.05, sweep=0.08)
    for s in np.linspace(0, 0.08, 5):
        for a, b in zip(col.gripper_shapes(T @ tf.trans(0, 0, -s), 0.05), swept):
            lo, hi = a.aabb()
            slo, shi = b.aabb()
            assert np.all(lo >= slo - 1e-12) and np.all(hi <= shi + 1e-12)


def test_fixture_and_mate_reachability():
    fp = fixture_pose(part="block")
    goal = fixture_goal_grasps("block")
    assert goal
    r = fixture_reachable(grasp(goal[0]), fp)
    assert r.ok, r.reason
    # grasping the block from the f5 side but with the f6 face up cannot be fixtured
    assert not fixture_reachable(grasp("block_g11"), fp).ok or "block_g11" in goal
    mg = mate_goal_grasps("peg")
    assert mg
    m = mate_reachable(grasp(mg[0]), fp.world_from_object_fixtured)
    assert m.ok, m.reason
    bad = mate_reachable(grasp("peg_g33"), fp.world_from_object_fixtured)   # end_bottom
    assert not bad.ok and "collision" in bad.reason


def test_stored_graph_is_current_and_consistent():
    for part in ("block", "peg"):
        assert not rg.is_stale(part), f"kb/regrasp/{part}.json is stale: run " \
                                      f"python -m iras.geometry.regrasp_graph"
        data = json.loads(rg.graph_path(part).read_text())
        assert data["digest"] == rg.geometry_digest()
        G = rg.load_graph(part)
        cls = grasp_classes(part)
        for a, b, shared in G.arcs:
            assert set(shared) <= {cls[n] for n in G.usable[a]} & {cls[n] for n in G.usable[b]}
    # spot-check one vertex against a fresh computation
    G = rg.load_graph("block")
    v = "block_s1_r090"
    P = rg.placement_pose(v, "block")
    assert tuple(g.name for g in rg.usable_grasps("block", P)) == G.usable[v]


def test_stale_graph_is_detected(tmp_path, monkeypatch):
    p = tmp_path / "block.json"
    p.write_text(json.dumps({"digest": "0000", "part": "block"}))
    monkeypatch.setattr(rg, "graph_path", lambda part: p)
    assert rg.is_stale("block")


def test_regrasp_plans():
    goal = fixture_goal_grasps("block")
    # hole up: fixture directly
    plan = rg.plan_regrasp("block", THROW_F6, goal)
    assert plan.ok and plan.n_regrasps == 0 and plan.final_grasp in goal
    # hole down: the fixture grasps approach from the hole side; at least one regrasp
    hole_down = tf.trans(0.75, -0.2, 0.47) @ tf.rot("x", math.pi)
    plan = rg.plan_regrasp("block", hole_down, goal)
    assert plan.ok and plan.n_regrasps >= 1, plan.reason
    G = rg.load_graph("block")
    cls = grasp_classes("block")
    first = plan.steps[0]
    assert first.grasp in [g.name for g in rg.usable_grasps("block", hole_down)]
    assert first.put_grasp in G.usable[first.placement]
    assert cls[first.grasp] == cls[first.put_grasp]
    assert cls[plan.final_pick] == cls[plan.final_grasp]
    assert plan.final_pick in G.usable[plan.steps[-1].placement]
    # deterministic
    assert rg.plan_regrasp("block", hole_down, goal) == plan
    # no goal -> reason
    bad = rg.plan_regrasp("block", hole_down, [])
    assert not bad.ok and "no goal grasp" in bad.reason


def test_throw_statistics_small():
    s = throw_statistics("block", grid=2, yaw_step_deg=90)
    assert s.total == 6 * 4 * 4
    assert s.counts.get(-1, 0) <= 0.05 * s.total       # ~all solvable
    assert 1 - s.fraction(0) - s.fraction(-1) >= 0.25  # at least a quarter regrasp
    assert s.per_class["block_s6"].get(0, 0) == 16       # hole up: fixture directly
    assert s.per_class["block_s5"].get(0, 0) == 0        # hole down: never directly


def test_throw_poses_rest_on_the_table():
    for P in throw_poses("peg", "peg_side", grid=2, yaw_step_deg=90):
        assert abs(P[2, 3] - (0.45 + 0.00975)) < 1e-12
