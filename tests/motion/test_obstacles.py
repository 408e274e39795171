"""Obstacles: kb [[obstacles]] rows (checked, errors located), seeded random ones that keep the
task's regions clear, the cell's contact log, vision's obstacle reports, and a joint motion of the
cell through a kb post that the arm planner routes around."""

import shutil

import numpy as np
import pytest

from iras.errors import KbError
from iras.kb import load_kb

ROWS = """
[[obstacles]]
name = "post_a"
shape = "post"
position = [0.80, 0.00]
radius = 0.03
height = 0.30

[[obstacles]]
name = "crate"
shape = "box"
position = [1.10, 0.40]
size = [0.06, 0.04]
yaw_deg = 30.0
height = 0.12
"""


@pytest.fixture
def kb_copy(tmp_path):
    dst = tmp_path / "kb"
    shutil.copytree(load_kb().root, dst, ignore=shutil.ignore_patterns("regrasp", "vision"))
    return dst


def _with_rows(dst, rows=ROWS):
    p = dst / "cell.toml"
    p.write_text(p.read_text() + rows)
    return dst


def test_kb_obstacle_rows_are_read(kb_copy):
    kb = load_kb(_with_rows(kb_copy))
    assert [(o.name, o.shape) for o in kb.obstacles] == [("post_a", "post"), ("crate", "box")]
    post, crate = kb.obstacles
    assert (post.x, post.y, post.radius, post.height) == (0.80, 0.0, 0.03, 0.30)
    assert crate.size == (0.06, 0.04) and crate.yaw_deg == 30.0
    assert load_kb().obstacles == ()


@pytest.mark.parametrize("old,new,msg", [
    ('radius = 0.03\n', "", "a post obstacle needs 'radius'"),
    ('shape = "post"', 'shape = "cone"', "expected one of box, post"),
    ("position = [0.80, 0.00]", "position = [3.0, 0.0]", "is not on the table"),
    ('name = "crate"', 'name = "post_a"', "named twice"),
    ("height = 0.30", "height = -0.3", "positive"),
    ("size = [0.06, 0.04]", "size = [0.06]", "list of 2"),
])
def test_bad_obstacle_rows_are_refused_where_they_are(kb_copy, old, new, msg):
    assert old in ROWS
    _with_rows(kb_copy, ROWS.replace(old, new, 1))
    with pytest.raises(KbError) as info:
        load_kb(kb_copy)
    err = info.value
    assert msg in err.message and err.message.startswith("obstacles[")
    assert str(err).startswith(f"{kb_copy / 'cell.toml'}:{err.line}:")


def test_random_obstacles_keep_the_task_regions_clear_and_are_seeded():
    from iras.cell.obstacles import CLEAR, random_obstacles
    kb = load_kb()
    reg = kb.table.regions
    a = random_obstacles(kb, 5, 3)
    assert a == random_obstacles(kb, 5, 3) and a != random_obstacles(kb, 6, 3)
    for seed in range(30):
        for ob in random_obstacles(kb, seed, 3)[1:]:     # the first is the blocker (its test)
            r = ob.radius if ob.shape == "post" else float(np.hypot(*ob.size)) / 2
            for xr, yr in ((reg["throw_x"], reg["throw_y"]), (reg["putdown_x"], reg["putdown_y"])):
                dx = max(xr[0] - ob.x, 0.0, ob.x - xr[1])
                dy = max(yr[0] - ob.y, 0.0, ob.y - yr[1])
                assert np.hypot(dx, dy) > r + CLEAR - 1e-9
    with pytest.raises(ValueError, match="0..8"):
        random_obstacles(kb, 1, 9)


def test_the_contact_log_records_the_arm_touching_an_obstacle():
    from iras.cell import Cell, motion, scoring
    from iras.kb.obstacles import Obstacle
    with Cell() as cell:
        home = motion.arm_q(cell)
        tool = cell.kin.fk(home)
        # a post right under the tool, reaching above it
        x, y = tool[0, 3], tool[1, 3]
        cell.set_obstacles((Obstacle("stake", "post", float(x), float(y), 0.8, radius=0.02),))
        cell.step(10)
        hits = scoring.obstacle_contacts(cell)
        assert hits and {h["obstacle"] for h in hits} == {"stake"}
        assert all(h["body"] for h in hits)
    with Cell() as cell:           # nothing touched: nothing logged
        cell.set_obstacles((Obstacle("far", "post", 1.2, 0.6, 0.1, radius=0.02),))
        cell.step(10)
        assert scoring.obstacle_contacts(cell) == []


def test_vision_reports_grey_things_as_obstacles_and_parts_as_parts():
    from iras.cell import Cell, obstacles, sensors
    from iras.motion.scene import obstacle_shape
    from iras.vision.locator import VisionLocator
    from iras.vision.obstacles import find_obstacles, table_roi
    kb = load_kb()
    loc = VisionLocator(kb)
    over = loc.cals["overhead"]
    with Cell(kb) as cell:
        cell.throw(3)
        assert find_obstacles(sensors.overhead_image(cell), over, kb, table_roi(over, kb)) == []
        placed = obstacles.random_obstacles(kb, 3, 3)
        cell.set_obstacles(placed)
        cell.throw(3)
        found = find_obstacles(sensors.overhead_image(cell), over, kb, table_roi(over, kb))
    assert len(found) == 3
    for ob in placed:           # each is inside the box vision reports (the one-view hull)
        s = obstacle_shape(ob)
        best = min(found, key=lambda f: np.linalg.norm(f.shape.T[:2, 3] - s.T[:2, 3]))
        L = np.linalg.inv(best.shape.T) @ np.append(s.T[:3, 3], 1.0)
        assert np.all(np.abs(L[:3]) <= np.array(best.shape.half))
        assert best.shape.T[2, 3] + best.shape.half[2] >= kb.table.height + ob.height


def collide_free(cell, a, b) -> bool:
    """Independent of the planner: pybullet's closest points along the straight joint move."""
    import pybullet as pb

    from iras.cell import motion
    q0 = motion.arm_q(cell)
    q1 = min(cell.kin.ik(b), key=lambda s: float(np.abs(s - q0).sum()))
    ghost = cell.world.robot
    ok = True
    for u in np.linspace(0, 1, 200):
        for j, v in zip(ghost.arm, q0 + u * (q1 - q0)):
            pb.resetJointState(ghost.body, j, float(v), physicsClientId=cell.cid)
        for ob in cell.world_obstacles.values():
            if pb.getClosestPoints(ghost.body, ob, 0.0, physicsClientId=cell.cid):
                ok = False
    for j, v in zip(ghost.arm, q0):
        pb.resetJointState(ghost.body, j, float(v), physicsClientId=cell.cid)
    return ok


def test_a_cell_motion_through_a_kb_post_is_planned_around_it(kb_copy):
    from iras.cell import Cell, motion, scoring
    from iras.kb import use_root
    from iras.motion.arm import ArmPlanner
    # a post 0.6 m tall between two tool poses 0.5 m above the table
    kb = load_kb(_with_rows(kb_copy, ROWS.replace("height = 0.30", "height = 0.60", 1)
                            .replace("position = [0.80, 0.00]", "position = [0.87, 0.00]")))
    use_root(kb_copy)
    try:
        with Cell(kb) as cell:
            down = np.eye(4)
            down[:3, :3] = [[1, 0, 0], [0, -1, 0], [0, 0, -1]]
            a, b = down.copy(), down.copy()
            a[:3, 3] = [0.8, -0.35, 0.95]
            b[:3, 3] = [0.8, 0.35, 0.95]
            assert motion.move_to(cell, a).ok
            assert not collide_free(cell, a, b)           # the straight joint move would hit it
            cell.planner = ArmPlanner(kb, seed=2)
            res = motion.move_to(cell, b)
            assert res.ok, res.reason
            kinds = [r.kind for r in cell.planner.records]
            assert kinds[-1] == "planned", kinds
            assert scoring.obstacle_contacts(cell) == []
            assert np.abs(cell.kin.fk(motion.arm_q(cell))[:3, 3] - b[:3, 3]).max() < 0.005
    finally:
        use_root(None)
