"""The bridge: geometry and kinematics as foreign predicates of the logic engine (Fig. 5-6).

Poses travel as Blobs wrapping 4x4 numpy arrays (world_from_object); a predicate taking a pose
also accepts a 6-number list [x, y, z, roll_deg, pitch_deg, yaw_deg] or a 4x4 nested list.
Grasps, placements and stable classes travel as atoms (block_g3, block_s6_r030, block_s5).

  grasps(+Part, -Grasps)                       the grasp names of a part
  grasp_transform(+Grasp, -ObjectFromTool)     a grasp's 4x4 (blob)
  fixture_pose(+Part, +Fixture, ?Pairs, -PTm, -FTm)   Sec. V; Pairs unbound: the kb's pairs
  fixture_grasps(+Part, +Fixture, -Grasps)     fingers clear of seat and jaws (PTm and FTm)
  fixture_goal_grasps(+Part, -Grasps)          ... and fixture-reachable from the approach point
  mate_grasps(+Part, +Mate, -Grasps)           gripper clear of the holder at the mated pose
  mate_goal_grasps(+Part, -Grasps)             ... and mate-reachable
  stable_class(+Part, ?Class)                  nondeterministic over the kb stable classes
  pose_class(+Part, +Pose, -Class)             the class whose face points down (10 deg)
  in_pose_class(+Pose, +Class)                 same, symmetry-aware (block_s1 ~ block_s2)
  same_pose(+P1, +P2)                          0.5 mm and 0.5 deg
  reachable(+Grasp, +Pos, +Approach)           Approach: a distance in metres, `default`
                                               (8 cm back along the tool z) or `clamp` (carry
                                               the held part from the clamp's approach point)
  reach_reason(+Grasp, +Pos, +Approach, -Reason)   '' when reachable, else why not (atom)
  mate_reachable(+Grasp, +FixPos, +MateTm, +Approach)  MateTm: block_from_peg blob or the
                                               mate's name (peg_in_hole); Approach: distance or
                                               `default` (the kb's approach_distance)
  reachable_grasps(+Part, +Pos, +Approach, -Grasps)   every reachable grasp there, vectorised
                                               (the arc constraint from reachability, Sec. VIII)
  reach_joints(+Grasp, +Pos, +Approach, -QGrasp, -QApproach)   joint lists (fails if unreachable)
  grasp_tool_pose(+Grasp, +Pos, -WorldFromTool)    the tool pose for a grasp (symmetry resolved:
                                               use this, not Pos @ grasp_transform, for a peg)
  placement_pose(+Part, +Placement, -Pose)     a G* vertex at the putdown spot
  pose_from_list(+List6, -Pose)                [x, y, z, roll_deg, pitch_deg, yaw_deg] -> blob
  pose_position(+Pose, -XYZ)                   the translation as a list of floats
  regrasp_plan(+Part, +Pos, +GoalGrasps, -Plan)   plan(Steps, FinalGrasp), Steps a list of
                                               step(PickGrasp, Placement, PutGrasp); fails
                                               when there is no plan
"""

from __future__ import annotations

import numpy as np

from iras.geometry import constraints as cons
from iras.geometry.fixture import fixture_pose
from iras.geometry.grasps import grasp, grasps, world_from_tool
from iras.geometry.kbcache import get_kb
from iras.geometry.placements import pose_class
from iras.geometry.reach import (
    clamp_approach_point,
    fixture_reachable,
    mate_reachable,
    reachable,
    reachable_many,
)
from iras.geometry.regrasp_graph import placement_pose, plan_regrasp
from iras.geometry.transforms import from_xyz_rpy_deg


def _pose(v) -> np.ndarray:
    """Return a 4x4 float array from a blob's array, a 6-list or a nested 4x4 list."""
    if isinstance(v, np.ndarray):
        a = v.astype(float)
    elif isinstance(v, list) and len(v) == 6 and all(isinstance(x, (int, float)) for x in v):
        a = from_xyz_rpy_deg([float(x) for x in v])
    else:
        try:
            a = np.asarray(v, dtype=float)
        except (TypeError, ValueError):
            a = np.zeros(0)
    if a.shape != (4, 4):
        raise TypeError(f"expected a pose (4x4 blob or [x,y,z,roll,pitch,yaw]), got {v!r}")
    return a


def _unbound(v) -> bool:
    return type(v).__name__ == "Var"


def _names(xs) -> list[str]:
    return [str(x) for x in xs]


def _part_of_class(cls: str) -> str:
    for name, p in get_kb().parts.items():
        if cls in p.stable_poses:
            return name
    raise ValueError(f"unknown stable class '{cls}'")


def _reach(g: str, pos, approach):
    gr = grasp(g)
    P = _pose(pos)
    if approach == "clamp":
        fp = fixture_pose(part=gr.part)
        if np.allclose(P, fp.world_from_object_placed, atol=1e-9):
            return fixture_reachable(gr, fp)
        return reachable(gr, P, clamp_approach_point(), held=True)
    if _unbound(approach) or approach == "default":
        return reachable(gr, P)
    return reachable(gr, P, float(approach))


def _reachable_grasps(part, pos, approach):
    P = _pose(pos)
    if approach == "clamp" or (isinstance(approach, str) and approach != "default"):
        return [g.name for g in grasps(str(part)) if _reach(g.name, P, approach).ok]
    a = None if (_unbound(approach) or approach == "default") else float(approach)
    gs = grasps(str(part))
    return [g.name for g, r in zip(gs, reachable_many(gs, P, a, reasons=False)) if r.ok]


def _mate(g: str, fixpos, matetm, approach):
    gr = grasp(g)
    b_from_p = None
    if isinstance(matetm, (np.ndarray, list)):
        b_from_p = _pose(matetm)
    elif isinstance(matetm, str) and matetm not in get_kb().mates:
        raise ValueError(f"unknown mate '{matetm}'")
    d = None if (_unbound(approach) or approach == "default") else float(approach)
    return mate_reachable(gr, _pose(fixpos), b_from_p, None, d)


def _fixture_pose_raw(m, part, fixture, pairs, ptm, ftm):
    from iras.logic.foreign import python_from_term, term_from_python
    from iras.logic.terms import Blob
    prt, fx, pr = (python_from_term(x) for x in (part, fixture, pairs))
    fp = fixture_pose(None, str(prt), str(fx), None if _unbound(pr) else pr)
    pairs_term = term_from_python([list(p) for p in fp.contact_face_pairs])
    return (m.unify(pairs, pairs_term) and m.unify(ptm, Blob(fp.world_from_object_placed))
            and m.unify(ftm, Blob(fp.world_from_object_fixtured)))


def _reach_joints_raw(m, g, pos, approach, qg, qa):
    from iras.logic.foreign import python_from_term, term_from_python
    r = _reach(*(python_from_term(x) for x in (g, pos, approach)))
    if not r.ok:
        return False
    return (m.unify(qg, term_from_python([float(x) for x in r.q_grasp]))
            and m.unify(qa, term_from_python([float(x) for x in r.q_approach])))


def _regrasp(part, pos, goal):
    from iras.logic.terms import Struct
    plan = plan_regrasp(str(part), _pose(pos), _names(goal))
    if not plan.ok:
        return False
    steps = [Struct("step", (s.grasp, s.placement, s.put_grasp)) for s in plan.steps]
    from iras.logic.foreign import term_from_python
    return Struct("plan", (term_from_python(steps), plan.final_grasp))


def _stable_class(part, cls):
    for c in get_kb().part(str(part)).stable_poses:
        if _unbound(cls) or cls == c:
            yield c


def _out(fn):
    """Wrap fn(inputs...) so the engine's last (output) argument is dropped before the call."""
    def call(*args):
        return fn(*args[:-1])
    return call


def _stable_class_nd(part, cls):
    return _stable_class(part, cls)


PREDICATES = {
    ("grasps", 2): (_out(lambda p: [g.name for g in grasps(str(p))]), False),
    ("grasp_transform", 2): (_out(lambda g: grasp(str(g)).object_from_tool.copy()), False),
    ("fixture_grasps", 3): (_out(lambda p, f: list(cons.fixture_grasps(str(p), str(f)))), False),
    ("fixture_goal_grasps", 2): (_out(lambda p: list(cons.fixture_goal_grasps(str(p)))), False),
    ("mate_grasps", 3): (_out(lambda p, mt: list(cons.mate_grasps(str(p), str(mt)))), False),
    ("mate_goal_grasps", 2): (_out(lambda p: list(cons.mate_goal_grasps(str(p)))), False),
    ("stable_class", 2): (_stable_class_nd, True),
    ("pose_class", 3): (_out(lambda p, P: pose_class(str(p), _pose(P)).name), False),
    ("in_pose_class", 2): (lambda P, c: cons.in_pose_class(_part_of_class(c), _pose(P), c),
                           False),
    ("same_pose", 2): (lambda a, b: cons.same_pose(_pose(a), _pose(b)), False),
    ("reachable", 3): (lambda g, P, a: _reach(g, P, a).ok, False),
    ("reachable_grasps", 4): (_out(_reachable_grasps), False),
    ("reach_reason", 4): (_out(lambda g, P, a: _reach(g, P, a).reason), False),
    ("mate_reachable", 4): (lambda g, P, mt, a: _mate(g, P, mt, a).ok, False),
    ("grasp_tool_pose", 3): (_out(lambda g, P: world_from_tool(grasp(str(g)), _pose(P))), False),
    ("placement_pose", 3): (_out(lambda p, v: placement_pose(str(v), str(p))), False),
    ("pose_from_list", 2): (_out(lambda v: _pose(v)), False),
    ("pose_position", 2): (_out(lambda P: [float(x) for x in _pose(P)[:3, 3]]), False),
    ("regrasp_plan", 4): (_out(_regrasp), False),
}


def register_geometry(engine) -> None:
    """Register the geometry predicates (PREDICATES, fixture_pose/5, reach_joints/5)."""
    for (name, arity), (fn, nondet) in PREDICATES.items():
        engine.register(name, arity, fn, nondet=nondet)
    engine.register("fixture_pose", 5, _fixture_pose_raw, raw=True)
    engine.register("reach_joints", 5, _reach_joints_raw, raw=True)
