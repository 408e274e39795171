"""The separating push (iras.geometry.push) and its foreign predicate push_plan/7."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from iras.errors import KbError
from iras.geometry import push as P
from iras.geometry.transforms import from_xyz_rpy_deg
from iras.kb import get_kb

TOP = 0.45
BLOCK_Z = TOP + 0.020       # block_s5/s6: resting on its 80 x 60 face, 40 mm tall
PEG_Z = TOP + 0.00975       # lying on its side


def block(x, y, yaw=0.0):
    return from_xyz_rpy_deg([x, y, BLOCK_Z, 0.0, 0.0, yaw])


def peg(x, y, yaw=0.0):
    return from_xyz_rpy_deg([x, y, PEG_Z, 0.0, 90.0, yaw])    # axis horizontal


def test_outline_of_a_block_is_its_footprint():
    o = P.outline(get_kb().part("block"), block(0.7, -0.2))
    assert len(o) == 4
    assert np.allclose(np.ptp(o, axis=0), [0.08, 0.06], atol=1e-9)
    side = P.outline(get_kb().part("peg"), peg(0.7, -0.2))
    assert np.allclose(np.ptp(side, axis=0), [0.06, 0.0195], atol=2e-4)


@pytest.mark.parametrize("a,b,expect", [
    (block(0.70, -0.2), peg(0.70 + 0.04 + 0.00975, -0.2, 90.0), 0.0),         # touching
    (block(0.70, -0.2), peg(0.70 + 0.04 + 0.00975 + 0.005, -0.2, 90.0), 0.005),
    (block(0.70, -0.2), peg(0.70, -0.2, 90.0), 0.0),                           # overlapping
    (block(0.70, -0.2), peg(0.90, -0.2, 90.0), 0.2 - 0.04 - 0.00975),
])
def test_gap_between_outlines(a, b, expect):
    kb = get_kb()
    assert P.located_gap(kb, "block", a, "peg", b) == pytest.approx(expect, abs=2.5e-4)


@pytest.mark.parametrize("a,b,ok,why", [
    # touching along x: pushed straight away (-x), from behind its far side
    (block(0.70, -0.2), peg(0.74975, -0.2, 90.0), True, ""),
    # a block near the workspace's -y edge, the peg on its +y side: pushed off the edge is
    # refused, so the push bends along the edge or is refused
    (block(0.70, -0.53), peg(0.70, -0.53 + 0.03 + 0.00975), None, ""),
    # next to the clamp (pose 0.90, 0.25): never pushed onto it
    (block(0.90, 0.10), peg(0.90, 0.02), None, ""),
    # error rows
    (block(0.70, -0.2), block(0.70, -0.2), False, "same centre"),
])
def test_choose_push_table(a, b, ok, why):
    kb = get_kb()
    other = "block" if why == "same centre" else "peg"
    push = P.choose_push(kb, "block", a, other, b)
    if ok is not None:
        assert push.ok is ok, push.reason
    assert why in push.reason
    if push.ok:
        d = np.array(push.direction)
        assert np.linalg.norm(d) == pytest.approx(1.0)
        moved = P.outline(kb.part("block"), a) + (push.distance - P.FINGER_CLEAR) * d
        assert P.gap(moved, P.outline(kb.part(other), b)) >= P.TARGET_GAP - 1e-6
        assert not P._blocked(kb, moved, np.array(push.start))
        for _, fx in P.obstacles(kb):
            assert P.gap(moved, fx) >= P.FIXTURE_MARGIN
    else:
        assert push.reason


def test_touching_parts_are_pushed_aside_not_straight_apart():
    """The peg touches the block's +x face: straight away (-x) would need the fingers between
    them; the push goes off at an angle, from a start clear of the peg, and still moves away."""
    kb = get_kb()
    a, b = block(0.70, -0.2), peg(0.74975, -0.2, 90.0)
    push = P.choose_push(kb, "block", a, "peg", b)
    assert push.ok, push.reason
    d = np.array(push.direction)
    assert d @ [-1.0, 0.0] > 0.2                     # away from the peg
    assert abs(d[1]) > 0.3                           # ... but not straight
    finger = P._rect(*push.start, np.arctan2(d[1], d[0]), P.FINGERS, P.FINGERS)
    assert P.gap(finger, P.outline(kb.part("peg"), b)) >= P.FINGER_MARGIN
    assert push.gap_before == 0.0 and push.gap_after >= P.TARGET_GAP


def test_far_apart_parts_are_pushed_straight_away():
    # 40 mm between them: room for the fingers (a 20 mm square) behind the block
    push = P.choose_push(get_kb(), "block", block(0.70, -0.2), "peg", peg(0.79, -0.2, 90.0))
    assert push.direction == pytest.approx((-1.0, 0.0), abs=1e-9)
    # the fingers start behind the block's +x face (x = 0.74) by FINGER_CLEAR
    assert push.start == pytest.approx((0.74 + P.FINGER_CLEAR, -0.2), abs=1e-9)
    assert push.gap_after >= P.TARGET_GAP


@pytest.mark.parametrize("args,exc", [
    (("block", np.eye(3), "peg", peg(0.7, -0.2)), ValueError),
    (("block", np.full((4, 4), np.nan), "peg", peg(0.7, -0.2)), ValueError),
    (("nope", block(0.7, -0.2), "peg", peg(0.7, -0.2)), KbError),
])
def test_choose_push_errors(args, exc):
    with pytest.raises(exc):
        P.choose_push(get_kb(), *args)


@settings(max_examples=40, deadline=None)
@given(x=st.floats(0.60, 0.85), y=st.floats(-0.35, -0.05), yaw=st.floats(-180, 180),
       ang=st.floats(0, 360), extra=st.floats(0.0, 0.006), pyaw=st.floats(-180, 180))
def test_the_chosen_direction_increases_the_gap(x, y, yaw, ang, extra, pyaw):
    """Property: wherever the peg touches (or nearly touches) the block, a chosen push moves
    the block's located outline away: the gap grows along the push, to TARGET_GAP."""
    kb = get_kb()
    a = block(x, y, yaw)
    oa = P.outline(kb.part("block"), a)
    d0 = np.array([np.cos(np.radians(ang)), np.sin(np.radians(ang))])
    # put the peg just outside the block's outline in direction d0
    r = float(np.max((oa - [x, y]) @ d0)) + 0.00975 + extra
    b = peg(x + r * d0[0], y + r * d0[1], pyaw)
    push = P.choose_push(kb, "block", a, "peg", b)
    if not push.ok:
        assert "no push" in push.reason
        return
    ob = P.outline(kb.part("peg"), b)
    d = np.array(push.direction)
    g0 = P.gap(oa, ob)
    gaps = [P.gap(oa + t * d, ob) for t in (0.01, 0.02, push.distance - P.FINGER_CLEAR)]
    assert gaps[-1] > g0
    assert gaps[-1] >= P.TARGET_GAP - 1e-6
    assert all(g2 >= g1 - 1e-9 for g1, g2 in zip([g0, *gaps], gaps, strict=False))


@pytest.fixture(scope="module")
def engine():
    from iras.geometry.predicates import register_geometry
    from iras.logic.engine import Engine

    e = Engine()
    register_geometry(e)
    return e


def test_push_plan_predicate(engine):
    s = engine.once("pose_from_list([0.70, -0.2, 0.47, 0, 0, 0], A), "
                    "pose_from_list([0.74975, -0.2, 0.45975, 0, 90, 90], B), "
                    "push_plan(block, A, peg, B, Start, Dir, Dist)")
    assert s is not None
    want = P.choose_push(get_kb(), "block", block(0.70, -0.2), "peg", peg(0.74975, -0.2, 90.0))
    assert s["Dir"] == pytest.approx(list(want.direction), abs=1e-9)
    assert s["Start"] == pytest.approx(list(want.start), abs=1e-9)
    assert P.TARGET_GAP < s["Dist"] <= P.MAX_TRAVEL + P.FINGER_CLEAR
    # no push (the same centre): the predicate fails, no exception
    assert engine.once("pose_from_list([0.70, -0.2, 0.47, 0, 0, 0], A), "
                       "push_plan(block, A, block, A, _, _, _)") is None
