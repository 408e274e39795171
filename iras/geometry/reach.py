"""Kinematic constraints (Sec. IV, Fig. 6): reachable and mate_reachable, with collisions.

What the data is:
  ReachResult  # ok, the joint vectors at the grasp and at the approach point, a reason
  approach     # a distance (metres back along the tool z: a pickup or putdown), or a world
               # point (where the object's origin is at the approach point: a fixture's)

A grasp is reachable when the arm reaches both the grasp pose and the approach pose within joint
limits in ONE arm configuration (the straight approach must not switch branches), the gripper
(open for a pickup, closed on a held part otherwise) and any held part sweep the straight segment
without touching the table, the fixtures or other parts, and the forearm and wrist (capsules)
stay clear of the table and the fixtures at both ends.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from iras.errors import IrasError
from iras.geometry import collision as col
from iras.geometry.assembly import chain_foot, companions, fixturing, mate, mate_of
from iras.geometry.fixture import FixturePose, default_fixture, fixture_pose, world_from_fixture
from iras.geometry.grasps import Grasp, grasps, world_from_tool
from iras.geometry.kbcache import get_kb
from iras.geometry.kinematics import Puma762
from iras.geometry.transforms import trans

DEFAULT_APPROACH = 0.08      # metres back along the tool z
SAME_BRANCH = 1.0            # radians: the largest joint change allowed along an approach
_SAMPLES = 6                 # samples of a held part's straight motion


@dataclass(frozen=True)
class ReachResult:
    """Whether a grasp can be executed here; joint vectors and the reason when not."""
    ok: bool
    q_grasp: np.ndarray | None = None
    q_approach: np.ndarray | None = None
    reason: str = ""
    world_from_tool: np.ndarray | None = None
    world_from_tool_approach: np.ndarray | None = None


@lru_cache(maxsize=4)
def _robot(digest: str) -> Puma762:
    return Puma762(get_kb())


def robot() -> Puma762:
    """Return the (cached) PUMA 762 model of the current kb."""
    return _robot(get_kb().digest)


def pickup_scene(part: str, world_from_object: np.ndarray, others=(),
                 jaw_openings: dict[str, float] | None = None) -> col.Scene:
    """Return the scene for picking `part` up where it rests: table, fixtures, other parts and
    the part itself (the open fingers must not touch it on the way in)."""
    sc = col.base_scene(jaw_openings=jaw_openings)
    sc.add(col.part_shape(part, world_from_object))
    for name, P in others:
        sc.add(col.part_shape(name, P, name=f"other_{name}"))
    return sc


def _pick_pair(sg: np.ndarray, sa: np.ndarray):
    """Return (q_grasp, q_approach) in one branch (closest pair), or None."""
    if not len(sg) or not len(sa):
        return None
    d = np.abs(sg[:, None, :] - sa[None, :, :]).max(axis=2)
    i, j = np.unravel_index(int(np.argmin(d)), d.shape)
    if d[i, j] > SAME_BRANCH:
        return None
    return sg[i], sa[j]


def _approach_pose(T: np.ndarray, P: np.ndarray, approach) -> tuple[np.ndarray, bool]:
    """Return (world_from_tool at the approach point, motion is along the tool z)."""
    if approach is None:
        approach = DEFAULT_APPROACH
    if np.ndim(approach) == 0:
        return T @ trans(0, 0, -float(approach)), True
    delta = np.asarray(approach, dtype=float) - P[:3, 3]
    Ta = trans(delta) @ T
    dz = T[:3, 2]
    along = np.linalg.norm(np.cross(delta, dz)) < 1e-9 and delta @ dz <= 0
    return Ta, bool(along)


def _sweep_hit(scene: col.Scene, T: np.ndarray, Ta: np.ndarray, along: bool, opening: float,
               held: tuple[str, np.ndarray] | None) -> str | None:
    if along and held is None:
        dist = float(np.linalg.norm(Ta[:3, 3] - T[:3, 3]))
        return scene.hit(col.gripper_shapes(T, opening, sweep=dist))
    hit_scene = scene.without(held[0]) if held else scene
    for k in range(_SAMPLES + 1):
        s = k / _SAMPLES
        Ts = T.copy()
        Ts[:3, 3] = (1 - s) * T[:3, 3] + s * Ta[:3, 3]
        moving: list[col.Shape] = list(col.gripper_shapes(Ts, opening))
        if held:
            Ps = Ts @ np.linalg.inv(T) @ held[1]
            moving.append(col.part_shape(held[0], Ps, name=f"held_{held[0]}"))
        h = hit_scene.hit(moving)
        if h:
            return h
    return None


def reachable(g: Grasp, world_from_object: np.ndarray, approach=None,
              scene: col.Scene | None = None, held: bool = False) -> ReachResult:
    """Return a ReachResult for grasp g of the part at world_from_object (Fig. 6(a)(b)).

    held=False: a pickup (or putdown) of a resting part, approached along -tool z (open
    fingers). held=True: the gripper carries the part to world_from_object along the straight
    segment from the approach point (the fixture operation).
    """
    P = np.asarray(world_from_object, dtype=float)
    if not held:
        return reachable_many([g], P, approach, scene)[0]
    T = world_from_tool(g, P)
    Ta, along = _approach_pose(T, P, approach)
    if scene is None:
        scene = pickup_scene(g.part, P) if not held else col.base_scene()
    opening = g.width if held else col.approach_opening(g.width)
    h = _sweep_hit(scene, T, Ta, along, opening, (g.part, P) if held else None)
    if h:
        return ReachResult(False, reason=f"collision: {h}", world_from_tool=T,
                           world_from_tool_approach=Ta)
    return _arm_check(T, Ta, scene)


def _arm_check(T: np.ndarray, Ta: np.ndarray, scene: col.Scene,
               sols: tuple[np.ndarray, np.ndarray] | None = None) -> ReachResult:
    r = robot()
    if sols is None:
        rg, ra = r.solve(T), r.solve(Ta)
        if not rg.ok:
            return ReachResult(False, reason=f"grasp pose: {rg.reason}", world_from_tool=T)
        if not ra.ok:
            return ReachResult(False, reason=f"approach pose: {ra.reason}", world_from_tool=T)
        sols = (rg.solutions, ra.solutions)
    pair = _pick_pair(*sols)
    if pair is None:
        return ReachResult(False, reason="grasp and approach poses need different arm "
                                         "configurations", world_from_tool=T)
    qg, qa = pair
    ah = arm_hits(np.array([qg, qa]), scene)
    for h, tag in zip(ah, ("grasp", "approach")):
        if h:
            return ReachResult(False, reason=f"arm collision at {tag}: {h}", world_from_tool=T)
    return ReachResult(True, qg, qa, "", T, Ta)


def _capsule_shapes(Q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, list[str]]:
    """Return endpoints A, B (K, 2, 3) and radii (2,) of forearm and wrist capsules at Q (K, 6)."""
    r = robot()
    links = get_kb().robot.links
    F = r.link_frames(Q)
    elbow, wrist = F[:, 2, :3, 3], F[:, 3, :3, 3]
    flange = (F[:, 5] @ r.six_from_flange)[:, :3, 3]
    A = np.stack([elbow, wrist], axis=1)
    B = np.stack([wrist, flange], axis=1)
    rad = np.array([float(links.get("forearm_radius", 0.055)),
                    float(links.get("wrist_radius", 0.045))])
    return A, B, rad, ["forearm", "wrist"]


def arm_hits(Q: np.ndarray, scene: col.Scene, tol: float = col.TOL) -> list[str | None]:
    """Return, per joint vector of Q (K, 6), the first forearm/wrist collision or None."""
    Q = np.asarray(Q, dtype=float).reshape(-1, 6)
    A, B, rad, names = _capsule_shapes(Q)
    lo = np.minimum(A, B) - rad[None, :, None]
    hi = np.maximum(A, B) + rad[None, :, None]
    out: list[str | None] = [None] * len(Q)
    below = (lo[..., 2] < scene.table_z - tol) & (hi[..., 0] > scene.table_x[0]) & \
        (lo[..., 0] < scene.table_x[1]) & (hi[..., 1] > scene.table_y[0]) & \
        (lo[..., 1] < scene.table_y[1])
    for k, c in zip(*np.nonzero(below)):
        if out[k] is None:
            out[k] = f"{names[c]}/table"
    if scene.obstacles:
        olo = np.array([x[0] for x in scene._aabbs])
        ohi = np.array([x[1] for x in scene._aabbs])
        near = np.all((lo[:, :, None, :] <= ohi[None, None] + tol) &
                      (olo[None, None] <= hi[:, :, None, :] + tol), axis=-1)
        for k, c, m in zip(*np.nonzero(near)):
            if out[k] is not None:
                continue
            shape = _segment_cyl(names[c], A[k, c], B[k, c], rad[c])
            if scene.obstacles[m].name.startswith("held_"):
                continue
            one = col.Scene(scene.table_z, scene.table_x, scene.table_y)
            one.add(scene.obstacles[m])
            h = one.hit([shape], tol, table=False)
            if h:
                out[k] = h
    return out


def _segment_cyl(name: str, a: np.ndarray, b: np.ndarray, rad: float) -> col.Cyl:
    v = b - a
    L = float(np.linalg.norm(v))
    z = v / L if L > 0 else np.array([0, 0, 1.0])
    x = np.cross(z, [1.0, 0, 0])
    if np.linalg.norm(x) < 1e-6:
        x = np.cross(z, [0, 1.0, 0])
    x /= np.linalg.norm(x)
    T = np.eye(4)
    T[:3, :3] = np.column_stack([x, np.cross(z, x), z])
    T[:3, 3] = (a + b) / 2
    return col.Cyl(name, T, rad, L / 2)


def reachable_many(gs, world_from_object: np.ndarray, approach=None,
                   scene: col.Scene | None = None, reasons: bool = True) -> list[ReachResult]:
    """Return reachable() of many grasps of one resting part (a pickup or putdown), vectorised:
    gripper sweeps by numpy AABBs and the table half-space before python-fcl, IK by ik_array,
    forearm/wrist capsules likewise. reasons=False gives short failure reasons (faster)."""
    P = np.asarray(world_from_object, dtype=float)
    gs = list(gs)
    if not gs:
        return []
    if scene is None:
        scene = pickup_scene(gs[0].part, P)
    Pc = world_from_tool(gs[0], P) @ np.linalg.inv(gs[0].object_from_tool)  # canonical pose
    T = Pc[None] @ np.array([g.object_from_tool for g in gs])
    n = len(gs)
    out: list[ReachResult | None] = [None] * n
    if approach is None or np.ndim(approach) == 0:
        d = DEFAULT_APPROACH if approach is None else float(approach)
        Ta = T @ trans(0, 0, -d)
        sweep = np.full(n, d)
        sampled = np.zeros(n, dtype=bool)
    else:
        Ta = np.array([_approach_pose(Ti, P, approach)[0] for Ti in T])
        sampled = np.array([not _approach_pose(Ti, P, approach)[1] for Ti in T])
        sweep = np.where(sampled, 0.0, np.linalg.norm(Ta[:, :3, 3] - T[:, :3, 3], axis=1))
    opening = np.array([col.approach_opening(g.width) for g in gs])
    C, H = col.gripper_boxes_local(opening, sweep)
    hits = col.boxes_hit_many(scene, T, C, H)
    for i in np.nonzero(sampled)[0]:
        if hits[i] is None:
            hits[i] = _sweep_hit(scene, T[i], Ta[i], False, opening[i], None)
    live = [i for i in range(n) if hits[i] is None]
    for i in range(n):
        if hits[i] is not None:
            out[i] = ReachResult(False, reason=f"collision: {hits[i]}", world_from_tool=T[i],
                                 world_from_tool_approach=Ta[i])
    if not live:
        return out  # type: ignore[return-value]
    r = robot()
    Q, mask = r.ik_array(np.concatenate([T[live], Ta[live]]))
    m = len(live)
    pairs: dict[int, tuple[np.ndarray, np.ndarray]] = {}
    for k, i in enumerate(live):
        sg, sa = Q[k][mask[k]], Q[m + k][mask[m + k]]
        if not len(sg) or not len(sa):
            which, Tw = ("grasp", T[i]) if not len(sg) else ("approach", Ta[i])
            why = r.solve(Tw).reason if reasons else "no IK solution within limits"
            out[i] = ReachResult(False, reason=f"{which} pose: {why}", world_from_tool=T[i])
            continue
        pair = _pick_pair(sg, sa)
        if pair is None:
            out[i] = ReachResult(False, reason="grasp and approach poses need different arm "
                                               "configurations", world_from_tool=T[i])
            continue
        pairs[i] = pair
    if pairs:
        idx = list(pairs)
        Qs = np.array([pairs[i][0] for i in idx] + [pairs[i][1] for i in idx])
        ah = arm_hits(Qs, scene)
        for k, i in enumerate(idx):
            h = ah[k] or ah[len(idx) + k]
            if h:
                tag = "grasp" if ah[k] else "approach"
                out[i] = ReachResult(False, reason=f"arm collision at {tag}: {h}",
                                     world_from_tool=T[i])
            else:
                out[i] = ReachResult(True, pairs[i][0], pairs[i][1], "", T[i], Ta[i])
    return out  # type: ignore[return-value]


# ---------------------------------------------------------------------------------------------
def fixture_scene(fp: FixturePose | None = None) -> col.Scene:
    """Return the scene for placing into a fixture: table and the fixtures fully open."""
    return col.base_scene()


def fixture_approach_point(kb=None, fp: FixturePose | None = None) -> np.ndarray:
    """Return the world point where the object's origin is at the fixture's approach point."""
    kb = kb or get_kb()
    name = fp.fixture if fp is not None else default_fixture(kb)
    return (world_from_fixture(kb, name) @ np.append(np.array(kb.fixture(name).approach),
                                                     1.0))[:3]


def fixture_reachable(g: Grasp, fp: FixturePose | None = None) -> ReachResult:
    """Return whether the held part can be carried from the fixture's approach point to PTm."""
    fp = fp or fixture_pose()
    return reachable(g, fp.world_from_object_placed, fixture_approach_point(fp=fp),
                     scene=fixture_scene(fp), held=True)


def _holder_jaws(kb, holder: str) -> dict[str, float]:
    """Return {fixture: jaw opening} of the fixture that holds `holder` (none: {})."""
    try:
        fx = fixturing(kb, holder)
    except IrasError:
        return {}
    return {fx.fixture: fixture_pose(kb, holder, fx.fixture).jaw_opening}


def _chain(kb, holder: str):
    """The chain of mates under a holder (None: it is not on one; fixtured or loose)."""
    try:
        return chain_foot(kb, holder)
    except IrasError:
        return None


def _mate_setup(part: str, world_from_fixtured_holder: np.ndarray, holder_from_inserted=None,
                mate_vector=None, approach_distance: float | None = None):
    """Return (inserted pose mated, world mate vector, approach distance, holder, scene)."""
    kb = get_kb()
    m = mate_of(kb, part)
    Wh = np.asarray(world_from_fixtured_holder, dtype=float)
    h_from_i = m.holder_from_inserted if holder_from_inserted is None \
        else np.asarray(holder_from_inserted, dtype=float)
    v = m.mate_vector if mate_vector is None else np.asarray(mate_vector, dtype=float)
    v = Wh[:3, :3] @ (v / np.linalg.norm(v))
    d = m.approach_distance if approach_distance is None else float(approach_distance)
    Pp = Wh @ h_from_i
    chain = _chain(kb, m.holder)
    foot = m.holder if chain is None else chain.foot
    scene = col.base_scene(jaw_openings=_holder_jaws(kb, foot))
    scene.add(col.part_shape(m.holder, Wh))
    if chain is not None:                     # a mated holder: the parts it stands on
        Wf = Wh @ np.linalg.inv(chain.foot_from_part)
        for under in chain.below:
            scene.add(col.part_shape(under, Wf @ chain_foot(kb, under).foot_from_part))
    for other, h_from_o in companions(kb, m):     # parts mated into the holder before it
        scene.add(col.part_shape(other, Wh @ h_from_o))
    return Pp, v, d, m.holder, scene


def _mate_sweep_hit(g: Grasp, T: np.ndarray, Pp: np.ndarray, v: np.ndarray, d: float,
                    holder: str, scene: col.Scene) -> str | None:
    free = scene.without(holder)
    for k in range(_SAMPLES + 1):
        s = k / _SAMPLES
        Ts = trans(-v * d * s) @ T
        h = scene.hit(col.gripper_shapes(Ts, g.width))
        if h:
            return h
        h = free.hit([col.part_shape(g.part, trans(-v * d * s) @ Pp, name=f"held_{g.part}")])
        if h:
            return h
    return None


def mate_reachable(g: Grasp, world_from_fixtured_holder: np.ndarray,
                   holder_from_inserted: np.ndarray | None = None, mate_vector=None,
                   approach_distance: float | None = None) -> ReachResult:
    """Return whether the held part can be moved along the mate vector into the fixtured
    holder (Fig. 6(c)): the arm reaches the mated pose and the pose approach_distance back along
    the mate vector in one configuration, and gripper and part clear the cell (the part
    entering the holder is the mating itself and is not a collision)."""
    Pp, v, d, holder, scene = _mate_setup(g.part, world_from_fixtured_holder,
                                          holder_from_inserted, mate_vector, approach_distance)
    T = world_from_tool(g, Pp)
    Ta = trans(-v * d) @ T
    h = _mate_sweep_hit(g, T, Pp, v, d, holder, scene)
    if h:
        return ReachResult(False, reason=f"collision: {h}", world_from_tool=T)
    return _arm_check(T, Ta, scene)


def _feasible_many(T: np.ndarray, Ta: np.ndarray, sweep, scene: col.Scene) -> list[bool]:
    """Shared tail of the *_reachable_many checks: IK of every grasp and approach pose in one
    vectorised call, then the (costlier) sweeps only where the arm reaches both in one branch,
    then the forearm/wrist capsules of all survivors at once."""
    n = len(T)
    if not n:
        return []
    Q, mask = robot().ik_array(np.concatenate([T, Ta]))
    pairs: dict[int, tuple[np.ndarray, np.ndarray]] = {}
    for i in range(n):
        pair = _pick_pair(Q[i][mask[i]], Q[n + i][mask[n + i]])
        if pair is not None and sweep(i) is None:
            pairs[i] = pair
    ok = [False] * n
    if pairs:
        idx = list(pairs)
        ah = arm_hits(np.array([pairs[i][0] for i in idx] + [pairs[i][1] for i in idx]), scene)
        for k, i in enumerate(idx):
            ok[i] = not (ah[k] or ah[len(idx) + k])
    return ok


def fixture_reachable_many(gs, fp: FixturePose | None = None) -> list[bool]:
    """fixture_reachable(g, fp).ok for many grasps (IK vectorised, sweeps where it reaches)."""
    fp = fp or fixture_pose()
    gs = list(gs)
    P = np.asarray(fp.world_from_object_placed, dtype=float)
    approach = fixture_approach_point(fp=fp)
    scene = fixture_scene(fp)
    T = np.array([world_from_tool(g, P) for g in gs]).reshape(-1, 4, 4)
    app = [_approach_pose(Ti, P, approach) for Ti in T]
    Ta = np.array([a[0] for a in app]).reshape(-1, 4, 4)
    return _feasible_many(T, Ta, lambda i: _sweep_hit(scene, T[i], Ta[i], app[i][1],
                                                      gs[i].width, (gs[i].part, P)), scene)


def mate_reachable_many(gs, world_from_fixtured_holder: np.ndarray) -> list[bool]:
    """mate_reachable(g, Wh).ok for many grasps of the inserted part (IK vectorised)."""
    gs = list(gs)
    if not gs:
        return []
    Pp, v, d, holder, scene = _mate_setup(gs[0].part, world_from_fixtured_holder)
    T = np.array([world_from_tool(g, Pp) for g in gs])
    Ta = trans(-v * d)[None] @ T
    return _feasible_many(T, Ta, lambda i: _mate_sweep_hit(gs[i], T[i], Pp, v, d, holder,
                                                           scene), scene)


def mated_pose(world_from_holder: np.ndarray, inserted: str | None = None) -> np.ndarray:
    """Return the inserted part's world pose when mated with its holder at world_from_holder
    (with no name: the part the kb's mate inserts)."""
    kb = get_kb()
    m = mate_of(kb, inserted) if inserted is not None else mate(kb)
    return np.asarray(world_from_holder) @ m.holder_from_inserted


def mate_approach_angle() -> float:
    """Return the mate vector's angle from world down at the fixtured pose, radians."""
    m = mate(get_kb())
    fp = fixture_pose(part=m.holder)
    v = fp.world_from_object_fixtured[:3, :3] @ m.mate_vector
    return math.acos(max(-1.0, min(1.0, -v[2] / np.linalg.norm(v))))


def all_reachable(part: str, world_from_object: np.ndarray) -> list[Grasp]:
    """Return the grasps of `part` reachable where it rests."""
    gs = grasps(part)
    return [g for g, r in zip(gs, reachable_many(gs, world_from_object)) if r.ok]


def grasp_clear(g: Grasp, world_from_object: np.ndarray, scene: col.Scene | None = None) -> str | None:
    """Return None when grasp g's fingers and palm (open, with the straight approach) clear the
    table and the scene for the part resting at world_from_object; else 'box/obstacle'. The
    arm is not considered (see reachable)."""
    P = np.asarray(world_from_object, dtype=float)
    scene = scene or pickup_scene(g.part, P)
    T = world_from_tool(g, P)
    return scene.hit(col.gripper_shapes(T, col.approach_opening(g.width), DEFAULT_APPROACH))
