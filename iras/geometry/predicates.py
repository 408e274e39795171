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
                                               (8 cm back along the tool z) or a kb fixture's
                                               name (carry the held part from that fixture's
                                               approach point); batch form over Grasp
  reach_reason(+Grasp, +Pos, +Approach, -Reason)   '' when reachable, else why not (atom)
  reach_cost(+Grasp, +Pos, +Approach, -Cost)   the wrist's joint excursion there (fails if
                                               unreachable): the execution planner's cost rule
  mate_reachable(+Grasp, +FixPos, +MateTm, +Approach)  MateTm: block_from_peg blob or the
                                               mate's name (peg_in_hole); Approach: distance or
                                               `default` (the kb's approach_distance);
                                               batch form over Grasp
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
  push_plan(+Part, +Pos, +Other, +OtherPos, -Start, -Dir, -Dist)   the separating push
                                               (iras.geometry.push): Start [x, y], Dir [dx, dy]
                                               (unit), Dist metres; fails when none is clear
"""

from __future__ import annotations

import numpy as np

from iras.errors import KbError
from iras.geometry import constraints as cons
from iras.geometry.assembly import mate_of
from iras.geometry.fixture import fixture_pose
from iras.geometry.grasps import grasp, grasps, world_from_tool
from iras.geometry.kbcache import get_kb
from iras.geometry.placements import pose_class
from iras.geometry.reach import (
    fixture_approach_point,
    fixture_reachable,
    fixture_reachable_many,
    mate_reachable,
    mate_reachable_many,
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


def _fixture_named(approach):
    """The kb fixture an approach atom names, or None (a distance, `default`, unbound)."""
    if isinstance(approach, str) and approach in get_kb().fixtures:
        return approach
    return None


def _reach(g: str, pos, approach):
    gr = grasp(g)
    P = _pose(pos)
    fx = _fixture_named(approach)
    if fx is not None:
        fp = fixture_pose(None, gr.part, fx)
        if np.allclose(P, fp.world_from_object_placed, atol=1e-9):
            return fixture_reachable(gr, fp)
        return reachable(gr, P, fixture_approach_point(fp=fp), held=True)
    if _unbound(approach) or approach == "default":
        return reachable(gr, P)
    return reachable(gr, P, float(approach))


# Memo of the batch forms: (predicate, grasp, pose bytes, other arguments) -> bool. Fixture and
# mating targets are fixed by kb geometry (Sec. V), so in one process these checks repeat
# exactly; a sensed pose gives new keys. Bounded: cleared past MEMO_MAX entries.
_MEMO: dict[tuple, bool] = {}
MEMO_MAX = 20_000


def _memo_key(args) -> tuple:
    out = []
    for a in args:
        if isinstance(a, np.ndarray):
            out.append(("pose", np.asarray(a, dtype=float).tobytes()))
        elif isinstance(a, list):
            out.append(("list", repr(a)))
        elif _unbound(a):
            out.append(("var",))
        else:
            out.append(a)
    return tuple(out)


def _memoised(name: str, labels, args, compute) -> list[bool]:
    """Look every label up in _MEMO; compute(missing_grasps) -> bools for the misses, at once."""
    key = _memo_key(args)
    names = [str(x) for x in labels]
    todo = [n for n in dict.fromkeys(names) if (name, n, key) not in _MEMO]
    if todo:
        oks = compute([grasp(n) for n in todo])
        if len(_MEMO) > MEMO_MAX:
            _MEMO.clear()
            _JOINTS.clear()
        for n, ok in zip(todo, oks):
            _MEMO[(name, n, key)] = bool(ok)
    return [_MEMO[(name, n, key)] for n in names]


def _reachable_batch(labels, pos, approach) -> list[bool]:
    """reachable/3 for every grasp in `labels` (one part) at one pose, vectorised."""
    P = _pose(pos)

    def compute(gs):
        fx = _fixture_named(approach)
        if fx is not None:
            fp = fixture_pose(None, gs[0].part, fx)
            if np.allclose(P, fp.world_from_object_placed, atol=1e-9):
                return fixture_reachable_many(gs, fp)
            return [_reach(g.name, P, approach).ok for g in gs]
        d = None if (_unbound(approach) or approach == "default") else float(approach)
        rs = reachable_many(gs, P, d, reasons=False)
        key = _memo_key((P, approach))
        for g, r in zip(gs, rs):
            if r.ok:
                _JOINTS[(g.name, key)] = r.q_grasp
        return [r.ok for r in rs]

    return _memoised("reachable", labels, (P, approach), compute)


_JOINTS: dict[tuple, np.ndarray] = {}   # (grasp, memo key) -> q_grasp of a reachable pickup


def _reach_cost(g, pos, approach):
    """The joint excursion of the wrist (sum |q4..q6|, rad) at the grasp: the cost rule's
    measure (rules/cell.rules constraint_cost/2); fails when unreachable."""
    P = _pose(pos)
    q = _JOINTS.get((str(g), _memo_key((P, approach))))
    if q is None:
        r = _reach(str(g), P, approach)
        if not r.ok or r.q_grasp is None:
            return False
        q = r.q_grasp
    return float(np.abs(np.asarray(q)[3:]).sum())


def _mate_batch(labels, fixpos, matetm, approach) -> list[bool]:
    """mate_reachable/4 for every grasp in `labels`: vectorised when the mate transform and
    the approach are the kb mate record's (mate_reachable_many), else one check per grasp."""
    P = _pose(fixpos)

    def compute(gs):
        try:
            rec = mate_of(get_kb(), gs[0].part)
        except KbError:               # not an inserted part: the scalar check says why
            return [_mate(g.name, P, matetm, approach).ok for g in gs]
        own_tm = isinstance(matetm, str) or np.allclose(_pose(matetm), rec.holder_from_inserted,
                                                        atol=1e-12)
        own_d = (_unbound(approach) or approach == "default"
                 or float(approach) == float(rec.approach_distance))
        if own_tm and own_d:
            return mate_reachable_many(gs, P)
        return [_mate(g.name, P, matetm, approach).ok for g in gs]

    return _memoised("mate_reachable", labels, (P, matetm, approach), compute)


def _reachable_grasps(part, pos, approach):
    P = _pose(pos)
    if _fixture_named(approach) or (isinstance(approach, str) and approach != "default"):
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
    ("reach_cost", 4): (_out(_reach_cost), False),
    ("mate_reachable", 4): (lambda g, P, mt, a: _mate(g, P, mt, a).ok, False),
    ("grasp_tool_pose", 3): (_out(lambda g, P: world_from_tool(grasp(str(g)), _pose(P))), False),
    ("placement_pose", 3): (_out(lambda p, v: placement_pose(str(v), str(p))), False),
    ("pose_from_list", 2): (_out(lambda v: _pose(v)), False),
    ("pose_position", 2): (_out(lambda P: [float(x) for x in _pose(P)[:3, 3]]), False),
    ("regrasp_plan", 4): (_out(_regrasp), False),
}


# batch forms over the grasp (argument 0): Engine.filter_labels evaluates an arc constraint over
# a grasp variable's label set in one vectorised call
BATCH = {
    ("reachable", 3): _reachable_batch,
    ("mate_reachable", 4): _mate_batch,
}


def register_geometry(engine) -> None:
    """Register the geometry predicates (PREDICATES, fixture_pose/5, reach_joints/5)."""
    for (name, arity), (fn, nondet) in PREDICATES.items():
        many = BATCH.get((name, arity))
        engine.register(name, arity, fn, nondet=nondet, batch=many,
                        batch_arg=0 if many else None)
    engine.register("fixture_pose", 5, _fixture_pose_raw, raw=True)
    engine.register("reach_joints", 5, _reach_joints_raw, raw=True)
    engine.register("push_plan", 7, _push_plan_raw, raw=True)


def _push_plan_raw(m, part, pos, other, other_pos, start, direction, dist):
    """push_plan/7: the push that moves Part away from Other (iras.geometry.push)."""
    from iras.geometry.push import choose_push
    from iras.logic.foreign import python_from_term, term_from_python

    a, p, b, q = (python_from_term(x) for x in (part, pos, other, other_pos))
    push = choose_push(get_kb(), str(a), _pose(p), str(b), _pose(q))
    if not push.ok:
        return False
    return (m.unify(start, term_from_python(list(push.start)))
            and m.unify(direction, term_from_python(list(push.direction)))
            and m.unify(dist, term_from_python(push.distance)))
