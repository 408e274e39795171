"""`--obstacles N` puts a blocker in the arm's way: seeded, in the corridor between the putdown
region and the clamp, clear of the task's regions by its gaps, and standing on the straight
joint path of a regrasp's transfer (above the putdown region to above the clamp), so that motion
must be planned. A seeded run with it plans around it and touches nothing (slow)."""

import numpy as np
import pytest

from iras.kb import load_kb

SEEDS = range(1, 31)


def _down(x, y, z):
    T = np.eye(4)
    T[:3, :3] = [[1, 0, 0], [0, -1, 0], [0, 0, -1]]
    T[:3, 3] = [x, y, z]
    return T


def _gap(ob, xr, yr):
    r = ob.radius if ob.shape == "post" else float(np.hypot(*ob.size)) / 2
    dx = max(xr[0] - ob.x, 0.0, ob.x - xr[1])
    dy = max(yr[0] - ob.y, 0.0, ob.y - yr[1])
    return float(np.hypot(dx, dy)) - r


def test_the_blocker_is_seeded_in_the_corridor_clear_of_the_regions():
    from iras.cell import obstacles as O
    kb = load_kb()
    reg = kb.table.regions
    assert O.random_obstacles(kb, 4, 3) == O.random_obstacles(kb, 4, 3)
    assert O.random_obstacles(kb, 0, 0) == ()
    spots = set()
    for seed in SEEDS:
        obs = O.random_obstacles(kb, seed, 3)
        b = obs[0]
        assert len(obs) == 3 and b.name == "obstacle_1"
        assert O.BLOCKER_X[0] <= b.x <= O.BLOCKER_X[1] and O.BLOCKER_Y[0] <= b.y <= O.BLOCKER_Y[1]
        assert O.BLOCKER_HEIGHTS[0] <= b.height <= O.BLOCKER_HEIGHTS[1]
        assert _gap(b, reg["throw_x"], reg["throw_y"]) > O.BLOCKER_GAP_THROW
        assert _gap(b, reg["putdown_x"], reg["putdown_y"]) > O.BLOCKER_GAP_PUTDOWN
        cx, cy, _ = kb.fixtures["clamp"].pose
        # the clamp is turned 90 deg: its base plate's x side lies along the world's y
        bx, by = kb.fixtures["clamp"].base_size[1] / 2, kb.fixtures["clamp"].base_size[0] / 2
        assert _gap(b, (cx - bx, cx + bx), (cy - by, cy + by)) > O.BLOCKER_GAP_FIXTURE
        spots.add((round(b.x, 5), round(b.y, 5)))
    assert len(spots) == len(SEEDS)                 # drawn, not one fixed spot


def test_the_blocker_stands_on_the_straight_path_of_a_regrasp_transfer():
    """Above the putdown region's centre to above the clamp (a regrasp's transfer, 0.1 m up):
    its ends clear the blocker, the straight joint path between them does not, for every seed."""
    from iras.cell.obstacles import random_obstacles
    from iras.geometry.kinematics import Puma762
    from iras.motion import plan as P
    from iras.motion import scene as S
    from iras.motion.robot import RobotModel
    kb = load_kb()
    kin, robot = Puma762(), RobotModel()
    reg = kb.table.regions
    z = kb.table.height + 0.10
    home = min(kin.ik(_down(0.45, 0.0, 1.0)), key=lambda q: float(np.abs(q).sum()))
    qa = min(kin.ik(_down(np.mean(reg["putdown_x"]), np.mean(reg["putdown_y"]), z)),
             key=lambda s: float(np.abs(s - home).sum()))
    cx, cy, _ = kb.fixtures["clamp"].pose
    qb = min(kin.ik(_down(cx, cy, z)), key=lambda s: float(np.abs(s - qa).sum()))
    blocked = 0
    for seed in SEEDS:
        ob = random_obstacles(kb, seed, 3)[0]
        sc = S.build(robot, sensed_obstacles=(S.obstacle_shape(ob),), cell=False,
                     margins=S.Margins(obstacle=0.0))
        assert not sc.hits(qa) and not sc.hits(qb), seed
        blocked += P.first_hit(sc, np.vstack([qa, qb]))[0] >= 0
    assert blocked == len(SEEDS)


@pytest.mark.slow
def test_a_seeded_run_with_obstacles_plans_around_the_blocker_and_touches_nothing():
    from iras.execution.demo import run_demo

    report = run_demo(1, None, quiet=True, pictures=False, obstacles=3)
    assert report["success"], report["failure"]
    motion = report["motion"]
    planned = [m for m in motion["motions"] if m["kind"] == "planned"]
    assert planned and all(m["planning_seconds"] > 0 and m["length_rad"] > 0 for m in planned)
    # the straight path hit what vision reported at the blocker's place
    blocker = random_blocker_name(report)
    assert any(blocker in m["reason"] for m in planned), [m["reason"] for m in planned]
    assert report["obstacles"]["contacts"] == []


def random_blocker_name(report) -> str:
    """The name vision gave the obstacle nearest the blocker (truth: the test reads it)."""
    from iras.cell.obstacles import random_obstacles
    b = random_obstacles(load_kb(), report["seed"], 3)[0]
    boxes = report["obstacles"]["seen_boxes"]
    k = int(np.argmin([np.hypot(s["centre"][0] - b.x, s["centre"][1] - b.y) for s in boxes]))
    return report["obstacles"]["seen"][k]
