"""Arm motion planning (iras.motion): a straight path through a post is replaced by a planned
one, collision-free along its whole time-parameterised trajectory (checked here with fcl on the
URDF's shapes, not by the planner's own checker); start or goal in collision is refused by name."""

import fcl
import numpy as np
import pytest

from iras.geometry.collision import Cyl
from iras.geometry.kbcache import get_kb
from iras.geometry.kinematics import Puma762
from iras.geometry.transforms import trans
from iras.motion import plan as P
from iras.motion import scene as S
from iras.motion.robot import RobotModel
from iras.motion.timing import parameterise

KIN = Puma762()
ROBOT = RobotModel()
POST = Cyl("post", trans(0.8, 0.0, 0.45 + 0.15), 0.03, 0.15)


def _down(x, y, z):
    T = np.eye(4)
    T[:3, :3] = [[1, 0, 0], [0, -1, 0], [0, 0, -1]]
    T[:3, 3] = [x, y, z]
    return T


def _ik(T, near=None):
    near = np.zeros(6) if near is None else near
    return min(KIN.ik(T), key=lambda s: float(np.abs(s - near).sum()))


Q0 = _ik(_down(0.8, -0.35, 0.55))
Q1 = _ik(_down(0.8, 0.35, 0.55), Q0)


def _scene(*extra):
    return S.build(ROBOT, sensed_obstacles=(POST, *extra))


def _touches_post(q, clearance=0.0) -> list[str]:
    """Independent check: every URDF collision shape at RobotModel.frames vs the bare post."""
    post = fcl.CollisionObject(fcl.Cylinder(POST.r + clearance, 2 * (POST.hl + clearance)),
                               fcl.Transform(POST.T[:3, :3], POST.T[:3, 3]))
    frames = ROBOT.frames(q)
    out = []
    for sh in ROBOT.shapes:
        T = frames[sh.link] @ sh.link_from_shape
        geom = fcl.Box(*sh.dims) if sh.kind == "box" else fcl.Cylinder(sh.dims[0], sh.dims[1])
        obj = fcl.CollisionObject(geom, fcl.Transform(T[:3, :3], T[:3, 3]))
        if fcl.collide(obj, post, fcl.CollisionRequest(), fcl.CollisionResult()):
            out.append(sh.link)
    return out


def _fine(traj_q, step=0.002):
    return P.samples(traj_q, step)


def test_the_urdf_model_agrees_with_the_kinematics():
    rng = np.random.default_rng(4)
    for q in rng.uniform(KIN.lower, KIN.upper, (20, 6)):
        assert np.abs(ROBOT.frames(q)["tool"] - KIN.fk(q)).max() < 1e-7
        W, _ = ROBOT.shape_poses_many(q[None])
        assert np.abs(W[0] - ROBOT.shape_poses(q)[0]).max() < 1e-12


def test_a_free_straight_path_stays_straight():
    mp = P.plan_motion(S.build(ROBOT), Q0, Q1, KIN.lower, KIN.upper)
    assert mp.ok and mp.kind == "straight" and len(mp.path) == 2 and mp.seconds == 0.0


@pytest.mark.parametrize("planner", P.PLANNERS)
def test_a_straight_path_through_a_post_is_replaced_by_a_collision_free_one(planner):
    straight = _fine(np.vstack([Q0, Q1]))
    assert any(_touches_post(q) for q in straight)          # the straight path hits the post
    mp = P.plan_motion(_scene(), Q0, Q1, KIN.lower, KIN.upper, seed=3, planner=planner)
    assert mp.ok and mp.kind == "planned", mp.reason
    assert np.allclose(mp.path[0], Q0) and np.allclose(mp.path[-1], Q1)
    vmax = np.array(get_kb().robot.max_velocity)
    traj = parameterise(mp.path, vmax, 1 / 120)
    assert np.abs(np.diff(traj.q, axis=0)).max(axis=0).max() <= (vmax / 120).max() + 1e-9
    assert np.all(np.abs(np.diff(traj.q, axis=0)) <= vmax / 120 + 1e-9)
    dense = _fine(traj.q)
    bad = [k for k, q in enumerate(dense) if _touches_post(q)]
    assert not bad, f"trajectory sample {bad[0]} of {len(dense)} touches the post"
    assert np.all((dense >= KIN.lower - 1e-9) & (dense <= KIN.upper + 1e-9))
    assert mp.length > P.path_length(np.vstack([Q0, Q1]))


def test_planning_is_deterministic_for_a_seed():
    a = P.plan_motion(_scene(), Q0, Q1, KIN.lower, KIN.upper, seed=11)
    b = P.plan_motion(_scene(), Q0, Q1, KIN.lower, KIN.upper, seed=11)
    assert a.ok and np.array_equal(a.path, b.path)


@pytest.mark.parametrize("which,goal_xyz,names", [
    ("goal", (0.8, 0.0, 0.62), ("post",)),
    ("goal", (0.8, 0.35, 0.44), ("table",)),
])
def test_a_goal_in_collision_is_refused_naming_the_bodies(which, goal_xyz, names):
    bad = _ik(_down(*goal_xyz), Q0)
    mp = P.plan_motion(_scene(), Q0, bad, KIN.lower, KIN.upper)
    assert not mp.ok and mp.kind == which
    for n in names:
        assert n in mp.reason
    assert f"the {which} configuration is in collision" in mp.reason
    assert {h.b for h in mp.hits} >= set(names) and all(h.a for h in mp.hits)


def test_a_start_in_collision_is_refused_naming_the_bodies():
    bad = _ik(_down(0.8, 0.0, 0.62), Q0)
    mp = P.plan_motion(_scene(), bad, Q1, KIN.lower, KIN.upper)
    assert not mp.ok and mp.kind == "start" and "post" in mp.reason and "palm/post" in mp.reason


def test_the_planning_time_limit_says_it_was_hit():
    # the time limit is only a safety net (the check budget comes first): a zero limit is spent
    # before the first check, whatever the machine's speed (5 ms sometimes found a path)
    for planner in P.PLANNERS:
        mp = P.plan_motion(_scene(), Q0, Q1, KIN.lower, KIN.upper, time_limit=0.0,
                           planner=planner)
        assert not mp.ok and mp.kind == "timeout" and mp.hit_limit, planner
        assert "no collision-free path found within the 0 s planning limit" in mp.reason


def test_an_unknown_planner_is_refused():
    with pytest.raises(ValueError, match="unknown planner 'astar'"):
        P.plan_motion(_scene(), Q0, Q1, KIN.lower, KIN.upper, planner="astar")


def test_the_held_part_rides_with_the_tool_and_is_checked():
    kb = get_kb()
    # a block held 0.3 m below the tool: it sweeps through the post the arm itself clears
    oft = np.linalg.inv(trans(0, 0, 0.3))
    held = S.HeldPart("block", oft)
    high0, high1 = _ik(_down(0.8, -0.35, 0.95)), None
    high1 = _ik(_down(0.8, 0.35, 0.95), high0)
    free = S.build(ROBOT, kb, sensed_obstacles=(POST,))
    assert P.first_hit(free, np.vstack([high0, high1]))[0] < 0
    loaded = S.build(ROBOT, kb, sensed_obstacles=(POST,), held=held)
    k, hits = P.first_hit(loaded, np.vstack([high0, high1]))
    assert k >= 0 and hits[0] == S.Hit("block", "post")


def test_a_start_within_a_margin_may_only_move_straight_away():
    from iras.motion.arm import leaving
    bad = _ik(_down(0.8, 0.0, 0.62), Q0)
    up = _ik(_down(0.8, 0.0, 0.95), bad)
    sc = _scene()
    refused = P.plan_motion(sc, bad, up, KIN.lower, KIN.upper)
    assert refused.kind == "start"
    away = leaving(sc, bad, up, refused)
    assert away.ok and away.kind == "straight" and "leaving" in away.reason
    # away from the post, but then through another one: still refused
    lid = Cyl("lid", trans(0.8, 0.0, 0.95), 0.05, 0.02)
    sc2 = _scene(lid)
    refused2 = P.plan_motion(sc2, bad, _ik(_down(0.8, 0.0, 1.1), bad), KIN.lower, KIN.upper)
    assert refused2.kind == "start"
    assert leaving(sc2, bad, _ik(_down(0.8, 0.0, 1.1), bad), refused2) is refused2


def test_a_goal_within_the_full_margin_but_clear_of_the_gate_is_planned_to():
    # the fingers 10 mm above the post: clear of the gate's 5 mm, inside the scene's 15 mm
    from iras.motion.arm import GATE
    gate = S.build(ROBOT, sensed_obstacles=(POST,), cell=False, margins=GATE)
    goal = _ik(_down(0.8, 0.0, 0.78), Q0)
    assert not gate.hits(goal) and _scene().hits(goal)
    mp = P.plan_motion(_scene(), Q0, goal, KIN.lower, KIN.upper, seed=3, gate=gate)
    assert mp.ok and mp.kind == "planned", mp.reason
    inside = [k for k, q in enumerate(P.samples(mp.path)) if _scene().hits(q)]
    assert inside == [len(P.samples(mp.path)) - 1]           # the goal only
    assert not any(_touches_post(q) for q in _fine(mp.path))
