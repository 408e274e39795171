"""The chain's lid (kb/parts.toml [parts.lid]): its grasp-placement graph G* joins all four of its
stable classes, so a lid that lands hole-up or on a side reaches a grasp that puts it hole-down
onto the peg (goal chain3) by putdowns. With grasps entering from above only (the default
grasping table), each class was a component of its own."""

from __future__ import annotations

import numpy as np
import pytest

from iras.derive.build import components
from iras.geometry.assembly import chain_foot, mate
from iras.geometry.fixture import fixture_pose
from iras.geometry.grasps import grasps
from iras.geometry.kbcache import get_kb
from iras.geometry.placements import placements
from iras.geometry.reach import mate_reachable_many
from iras.geometry.regrasp_graph import load_graph, placement_pose, plan_regrasp


def _class(vertex: str) -> str:
    return vertex.rsplit("_r", 1)[0]


@pytest.fixture(scope="module")
def goal():
    """The lid's grasps that put it onto the peg standing in the fixtured block."""
    kb = get_kb()
    m = mate(kb, "lid_on_peg")
    c = chain_foot(kb, m.holder)
    Wh = fixture_pose(part=c.foot).world_from_object_fixtured @ c.foot_from_part
    gs = grasps("lid")
    return [g.name for g, ok in zip(gs, mate_reachable_many(gs, Wh)) if ok]


def test_the_lids_gstar_is_one_component_over_every_stable_class():
    g = load_graph("lid")
    comps = components(list(g.usable), [(a, b) for a, b, _ in g.arcs])
    assert len(comps) == 1, [sorted({_class(v) for v in c}) for c in comps]
    classes = {_class(v.name) for v in placements("lid")}
    assert len(classes) == 4
    assert all(any(g.usable[v] for v in g.usable if _class(v) == c) for c in classes)


@pytest.mark.parametrize("cls, putdowns", [
    ("lid_s5", 0),          # hole-down: picked and put on as it lies
    ("lid_s6", 1),          # hole-up: turned over through a side
    ("lid_s1", None),       # on a side: either
    ("lid_s3", None),
])
def test_a_lid_in_each_class_reaches_a_grasp_that_puts_it_on_the_peg(goal, cls, putdowns):
    assert goal
    v = next(p for p in placements("lid") if _class(p.name) == cls)
    P = np.array(placement_pose(v.name, "lid"))
    P[:3, 3] += [0.05, -0.04, 0.0]                   # away from the putdown spot
    r = plan_regrasp("lid", P, goal)
    assert r.ok, r.reason
    if putdowns is not None:
        assert r.n_regrasps == putdowns
    assert r.n_regrasps <= 2
