"""The geometry predicates through a real logic Engine (skipped until the engine exists)."""

import numpy as np
import pytest

engine_mod = pytest.importorskip("iras.logic.engine")

from iras.geometry.predicates import register_geometry


@pytest.fixture(scope="module")
def e():
    eng = engine_mod.Engine()
    register_geometry(eng)
    return eng


def test_fixture_pose_predicate(e):
    s = e.once("fixture_pose(block, clamp, Pairs, PTm, FTm)")
    assert s["Pairs"] == [["seat", "f6"], ["fixed_jaw", "f1"]]
    assert isinstance(s["PTm"], np.ndarray) and s["PTm"].shape == (4, 4)
    assert np.allclose(s["FTm"][:3, 3] - s["PTm"][:3, 3], s["FTm"][:3, :3] @ [0.004, 0, 0])
    assert e.once("fixture_pose(block, clamp, _, P, F), same_pose(P, F)") is None
    assert e.once("fixture_pose(block, clamp, _, P, _), same_pose(P, P)") is not None


@pytest.mark.parametrize("goal,expect", [
    ("grasps(block, Gs), length(Gs, N), N > 20", True),
    ("fixture_grasps(block, clamp, [G|_]), G == block_g1", True),
    ("stable_class(block, block_s5)", True),
    ("stable_class(block, nope)", False),
    ("placement_pose(block, block_s6_r030, P), in_pose_class(P, block_s6)", True),
    ("placement_pose(block, block_s6_r030, P), in_pose_class(P, block_s5)", False),
    ("placement_pose(block, block_s6_r030, P), pose_class(block, P, block_s6)", True),
    (("placement_pose(block, block_s6_r030, P), fixture_goal_grasps(block, [G|_]), "
     "reachable(G, P, default)"), True),
    (("fixture_pose(block, clamp, _, PTm, _), fixture_goal_grasps(block, [G|_]), "
     "reachable(G, PTm, clamp)"), True),
    (("fixture_pose(block, clamp, _, _, F), mate_goal_grasps(peg, [G|_]), "
     "mate_reachable(G, F, peg_in_hole, default)"), True),
    ("fixture_pose(block, clamp, _, _, F), mate_reachable(peg_g33, F, peg_in_hole, 0.05)", False),
    ("pose_from_list([0.75, -0.2, 0.47, 0, 0, 30], P), reachable(block_g1, P, 0.08)", True),
    (("pose_from_list([0.75, -0.2, 0.47, 0, 0, 30], P), reach_reason(block_g20, P, default, R), "
     "sub_atom(R, 0, _, _, 'collision')"), True),
])
def test_predicate_table(e, goal, expect):
    assert (e.once(goal) is not None) is expect


def test_reach_joints_and_tool_pose(e):
    s = e.once("pose_from_list([0.75, -0.2, 0.47, 0, 0, 30], P), reach_joints(block_g1, P, default,"
               " Q, QA), grasp_tool_pose(block_g1, P, T)")
    assert s is not None and len(s["Q"]) == 6 and len(s["QA"]) == 6
    from iras.geometry.reach import robot
    assert np.allclose(robot().fk(np.array(s["Q"])), s["T"], atol=1e-9)
    assert e.once("pose_from_list([0.75, -0.2, 0.47, 0, 0, 30], P), "
                  "reach_joints(block_g20, P, default, _, _)") is None


def test_reachable_grasps(e):
    s = e.once("pose_from_list([0.75, -0.2, 0.47, 0, 0, 30], P), reachable_grasps(block, P, "
               "default, Gs), fixture_pose(block, clamp, _, PTm, _), "
               "reachable_grasps(block, PTm, clamp, Fs)")
    assert "block_g1" in s["Gs"] and "block_g20" not in s["Gs"]
    for g in s["Gs"][:3]:
        assert e.once(f"pose_from_list([0.75, -0.2, 0.47, 0, 0, 30], P), reachable({g}, P, 0.08)")
    assert s["Fs"] and set(s["Fs"]) >= {"block_g1"}


def test_stable_class_enumerates(e):
    assert [s["C"] for s in e.query("stable_class(peg, C)")] == ["peg_side", "peg_up",
                                                                  "peg_down"]


def test_regrasp_plan_predicate(e):
    s = e.once("pose_from_list([0.75, -0.2, 0.47, 180, 0, 0], P), fixture_goal_grasps(block, Gs),"
               " regrasp_plan(block, P, Gs, plan(Steps, Final)), length(Steps, N)")
    assert s is not None and s["N"] >= 1 and s["Final"].startswith("block_g")


@pytest.mark.parametrize("goal,err", [
    ("reachable(nosuch_g1, [0,0,0,0,0,0], default)", "unknown grasp"),
    ("reachable(block_g1, foo, default)", "expected a pose"),
    ("in_pose_class([0,0,0,0,0,0], nosuch_class)", "unknown stable class"),
])
def test_errors_become_prolog_errors(e, goal, err):
    s = e.once(f"catch({goal}, error(foreign_error(_, M), _), true)")
    assert s is not None and err in str(s["M"])
