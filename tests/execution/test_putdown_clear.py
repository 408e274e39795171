"""Putdown spots move off the region's centre when a sensed part or obstacle lies there."""

from __future__ import annotations

import math

import numpy as np
import pytest

from iras.execution.putdown import blockers, candidates, clear_spot
from iras.execution.regrasp import plan_chain, putdown_spot
from iras.geometry import regrasp_graph as rg
from iras.geometry import transforms as tf
from iras.geometry.collision import part_shape, shapes_collide
from iras.geometry.constraints import fixture_goal_grasps
from iras.geometry.grasps import grasps
from iras.geometry.kbcache import get_kb
from iras.geometry.placements import placement
from iras.geometry.reach import reachable_many
from iras.kb.obstacles import Obstacle
from iras.motion.scene import obstacle_shape


def _vertex(part):
    G = rg.load_graph(part)
    v = next(v for v in G.vertices if G.usable[v])
    return v, G.usable[v][0]


def _post(x, y, r=0.02):
    return obstacle_shape(Obstacle("post", "post", x, y, 0.12, radius=r))


CX, CY = rg.putdown_spot()

CASES = [  # (part, other parts at the centre, obstacles, expect moved)
    ("block", {}, [], False),
    ("peg", {}, [], False),
    ("block", {"peg": "centre"}, [], True),
    ("peg", {"block": "centre"}, [], True),
    ("block", {}, [_post(CX + 0.01, CY + 0.01)], True),
    ("peg", {}, [_post(CX - 0.02, CY)], True),
    ("block", {}, [_post(CX + 0.3, CY)], False),     # an obstacle elsewhere changes nothing
]


@pytest.mark.parametrize("part,others,obstacles,moved", CASES)
def test_spot_is_clear_and_reachable(part, others, obstacles, moved):
    v, g = _vertex(part)
    centre = rg.placement_pose(v, part)
    sensed = {n: centre for n in others}
    spot = clear_spot(part, v, sensed, obstacles, (g,))
    assert spot.ok, spot.reason
    assert spot.moved == moved
    T = placement(v, part).world_from_object(*spot.xy)
    me = part_shape(part, T)
    # plain fcl check, ungrown: the part at the spot touches nothing sensed
    for n, P in sensed.items():
        assert not shapes_collide(me, part_shape(n, P), shrink=0.0)
    for o in obstacles:
        assert not shapes_collide(me, o, shrink=0.0)
    reg = get_kb().table.regions
    assert reg["putdown_x"][0] <= spot.xy[0] <= reg["putdown_x"][1]
    assert reg["putdown_y"][0] <= spot.xy[1] <= reg["putdown_y"][1]
    g_obj = next(x for x in grasps(part) if x.name == g)
    assert reachable_many([g_obj], T, reasons=False)[0].ok
    # deterministic
    assert clear_spot(part, v, sensed, obstacles, (g,)) == spot


def test_blocked_everywhere_says_why():
    v, g = _vertex("block")
    reg = get_kb().table.regions
    big = obstacle_shape(Obstacle("slab", "box", CX, CY, 0.05,
                                  size=(reg["putdown_x"][1] - reg["putdown_x"][0] + 0.2,
                                        reg["putdown_y"][1] - reg["putdown_y"][0] + 0.2)))
    spot = clear_spot("block", v, {}, [big], (g,))
    assert not spot.ok
    assert "blocked by slab" in spot.reason


def test_candidates_centre_first_and_in_order():
    pts = candidates((0.55, 0.75), (0.05, 0.25))
    assert pts[0] == pytest.approx((0.65, 0.15))
    d = [round(float(np.hypot(x - 0.65, y - 0.15)), 9) for x, y in pts]
    assert d == sorted(d)
    assert len(pts) == 21 * 21


def test_blockers_names_the_part_on_the_spot():
    v, _ = _vertex("block")
    T = rg.placement_pose(v, "block")
    assert blockers("block", T, {"peg": T}, []) == ["peg"]
    assert blockers("block", T, {"block": T}, []) == []      # itself is no blocker


def test_recovery_putdown_moves_off_a_sensed_part():
    v, g = _vertex("block")
    centre = rg.placement_pose(v, "block")
    free = putdown_spot("block", None, None, g)
    assert np.allclose(free, centre)
    moved = putdown_spot("block", None, None, g, ({"peg": centre}, []))
    assert moved is not None and not np.allclose(moved[:2, 3], centre[:2, 3])
    assert not shapes_collide(part_shape("block", moved), part_shape("peg", centre), shrink=0.0)


def test_regrasp_chain_putdowns_clear_of_a_sensed_part():
    # the block with its hole down needs at least one putdown to be fixtured (G*)
    goal = fixture_goal_grasps("block")
    hole_down = tf.trans(0.75, -0.2, 0.47) @ tf.rot("x", math.pi)
    chain = plan_chain("block", hole_down, goal)
    assert chain.ok and chain.steps, chain.reason
    centre = chain.steps[0][1]
    assert np.allclose(centre[:2, 3], (CX, CY))
    moved = plan_chain("block", hole_down, goal, sensed=({"peg": centre}, []))
    assert moved.ok, moved.reason
    for _, T, _ in moved.steps:
        assert not np.allclose(T[:2, 3], centre[:2, 3])
        assert not shapes_collide(part_shape("block", T), part_shape("peg", centre), shrink=0.0)
    # a post on the centre moves it as well
    post = plan_chain("block", hole_down, goal, sensed=({}, [_post(CX, CY)]))
    assert post.ok and not np.allclose(post.steps[0][1][:2, 3], (CX, CY))
