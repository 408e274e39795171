"""Sensed parts are grown by their located uncertainty: the margin covers a position bound up
to VISION_ALLOWANCE; a part vision located less surely grows by the excess (issue 18: "every
part at its sensed pose, the located pose grown by its uncertainty")."""

from __future__ import annotations

import numpy as np
import pytest

from iras.geometry.transforms import trans
from iras.motion import scene as S
from iras.motion.arm import sensed_from_world
from tests.motion.test_plan import ROBOT


def _extent(sc, name):
    s = next(o for o in sc.obstacles if o.name == name)
    return np.asarray(s.half) if hasattr(s, "half") else np.array([s.r, s.hl])


@pytest.mark.parametrize("bound, extra", [(0.0, 0.0), (0.002, 0.0), (S.VISION_ALLOWANCE, 0.0),
                                          (0.010, 0.010 - S.VISION_ALLOWANCE),
                                          (float("nan"), 0.0)])
def test_a_part_grows_by_what_its_bound_exceeds(bound, extra):
    pose = trans(0.7, 0.0, 0.77)
    bounds = {"block": bound}
    plain = S.build(ROBOT, parts={"block": pose}, cell=False)
    sc = S.build(ROBOT, parts={"block": pose}, cell=False, part_bounds=bounds)
    assert np.allclose(_extent(sc, "block") - _extent(plain, "block"), extra)


def test_the_world_hands_each_located_bound_to_the_planner():
    from iras.execution.world import World

    w = World.initial(["block", "peg"])
    w.located("block", trans(0.7, 0.0, 0.77), None, False, bound=0.012)
    w.located("peg", trans(0.6, 0.1, 0.77), None, False, bound=float("inf"))  # no bound given
    s = sensed_from_world(w)
    assert s.bounds == {"block": 0.012, "peg": 0.0}
    w.put_down("block", trans(0.7, 0.0, 0.77), None)                      # placed: planned pose
    assert sensed_from_world(w).bounds["block"] == 0.0
