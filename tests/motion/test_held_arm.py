"""The held part is checked against the arm's own links (not the hand holding it): a planned
transfer of seed 27 (--obstacles 3) swung the peg into the base column and knocked it out of the
fingers. Rows: the peg beside the column at several offsets, with and without the margin; a wrist
turn that sweeps the peg through the column is planned around (checked with fcl on the URDF's
shapes, independently of the scene)."""

import fcl
import numpy as np
import pytest

from iras.geometry.collision import part_shape
from iras.geometry.kbcache import get_kb
from iras.geometry.transforms import trans
from iras.motion import plan as P
from iras.motion import scene as S
from iras.motion.timing import parameterise
from tests.motion.test_plan import KIN, Q0, ROBOT, _down, _ik

AT = _ik(_down(0.32, 0.0, 0.8), Q0)       # the tool 0.32 m from the base column's axis


def _scene(held, margins=None):
    return S.build(ROBOT, get_kb(), held=held, cell=False, margins=margins)


@pytest.mark.parametrize("tool_x, margin, hits", [
    (-0.20, 0.01, ["base_link"]),     # the peg 0.1 m from the column's axis: in it (r 0.12)
    (-0.17, 0.01, ["base_link"]),     # 0.2 mm clear of it: within the margin
    (-0.17, 0.0, []),                 # and without the margin: clear
    (-0.10, 0.01, []),                # 10 cm clear
    (0.0, 0.01, []),                  # in the hand only (palm, fingers: allowed)
])
def test_the_held_part_is_checked_against_the_arm(tool_x, margin, hits):
    q = _ik(_down(0.30, 0.0, 0.8), Q0)
    held = S.HeldPart("peg", np.linalg.inv(trans(tool_x, 0, 0)))
    got = _scene(held, S.Margins(robot=margin)).hits(q, first=False)
    assert sorted(h.b for h in got) == hits
    assert all(h.a == "peg" for h in got)


def _peg_touches_arm(q, held) -> list[str]:
    """Independent check: the bare peg at its grasp against every non-hand URDF shape."""
    frames = ROBOT.frames(q)
    T = frames["tool"] @ np.linalg.inv(held.object_from_tool)
    s = part_shape("peg", T)
    peg = fcl.CollisionObject(fcl.Cylinder(s.r, 2 * s.hl), fcl.Transform(T[:3, :3], T[:3, 3]))
    out = []
    for sh in ROBOT.shapes:
        if sh.link in S.HAND:
            continue
        W = frames[sh.link] @ sh.link_from_shape
        geom = fcl.Box(*sh.dims) if sh.kind == "box" else fcl.Cylinder(sh.dims[0], sh.dims[1])
        obj = fcl.CollisionObject(geom, fcl.Transform(W[:3, :3], W[:3, 3]))
        if fcl.collide(obj, peg, fcl.CollisionRequest(), fcl.CollisionResult()):
            out.append(sh.link)
    return out


def test_a_wrist_turn_through_the_column_is_planned_around():
    held = S.HeldPart("peg", np.linalg.inv(trans(0, 0.2, 0)))    # 0.2 m out of the hand
    goal = AT.copy()
    goal[5] += np.pi                                             # the peg sweeps past the base
    straight = P.samples(np.vstack([AT, goal]), 0.002)
    assert any(_peg_touches_arm(q, held) for q in straight)
    mp = P.plan_motion(_scene(held), AT, goal, KIN.lower, KIN.upper, seed=5)
    assert mp.ok and mp.kind == "planned", mp.reason
    assert "peg/base_link" in mp.reason
    traj = parameterise(mp.path, np.array(get_kb().robot.max_velocity) * 0.5, 1 / 120)
    bad = [k for k, q in enumerate(P.samples(traj.q, 0.002)) if _peg_touches_arm(q, held)]
    assert not bad
