"""Joint-space motion planning with OMPL around a Scene (iras.motion.scene).

A straight joint path stays the fast path: `plan_motion` first checks it at a fine resolution and
plans only when it is not collision-free. The planner (RRT-Connect by default, or PRM) samples
within the joint limits; OMPL's path simplifier shortens the result, which is then checked again
by our own sampling. A start or goal in collision is refused with the bodies it overlaps; a search
that runs out of time says so. OMPL's random numbers are seeded from the run's seed.

What the data is:
  Path = NDArray   # (k, 6) joint waypoints, the first the start and the last the goal
"""

from __future__ import annotations

import itertools
import time
from dataclasses import dataclass, field

import numpy as np

from iras.motion.scene import Hit, Scene

CHECK_STEP = 0.01          # rad: the largest joint move between two checked configurations
OMPL_STEP = 0.02           # rad: the same, for OMPL's own segment checks while it searches
CHUNK = 64                 # configurations checked per vectorised batch
TIME_LIMIT = 5.0           # s: planning time per motion
SHORTCUTS = 100            # shortcut tries of each simplifier step (each checks one segment)
PLANNERS = ("rrtconnect", "prm")


@dataclass(frozen=True)
class MotionPlan:
    """How a motion goes: straight or planned; failures carry a reason (and colliding bodies)."""
    ok: bool
    path: np.ndarray = field(default_factory=lambda: np.zeros((0, 6)))
    kind: str = ""             # "straight" | "planned" | on failure: "start" | "goal" | "timeout"
    reason: str = ""
    hits: tuple[Hit, ...] = ()
    seconds: float = 0.0       # planning time (0 for a straight path)
    length: float = 0.0        # joint-space path length, rad
    hit_limit: bool = False    # the planning time limit was reached

    def summary(self) -> str:
        if not self.ok:
            return f"no motion ({self.kind}): {self.reason}"
        extra = f" in {self.seconds * 1000:.0f} ms" if self.kind == "planned" else ""
        return f"{self.kind}, {len(self.path)} waypoints, {self.length:.2f} rad{extra}"


def path_length(path: np.ndarray) -> float:
    """Return the summed Euclidean joint-space length of a path (rad)."""
    p = np.asarray(path, dtype=float)
    return float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum()) if len(p) > 1 else 0.0


def samples(path: np.ndarray, step: float = CHECK_STEP) -> np.ndarray:
    """Return the path with configurations inserted so no joint moves more than `step`."""
    path = np.asarray(path, dtype=float)
    out = [path[:1]]
    for a, b in itertools.pairwise(path):
        n = max(1, int(np.ceil(np.abs(b - a).max() / step)))
        out.append(a + (b - a) * (np.arange(1, n + 1)[:, None] / n))
    return np.vstack(out)


def first_hit(scene: Scene, path: np.ndarray, step: float = CHECK_STEP) -> tuple[int, list[Hit]]:
    """Return (index, hits) of the first colliding sample along the path, or (-1, [])."""
    Q = samples(path, step)
    for k0 in range(0, len(Q), CHUNK):
        k, h = scene.first_hits(Q[k0:k0 + CHUNK])
        if k >= 0:
            return k0 + k, h
    return -1, []


def _names(hits) -> str:
    return ", ".join(sorted({f"{h.a}/{h.b}" for h in hits}))


def plan_motion(scene: Scene, q_start, q_goal, lower, upper, seed: int = 0,
                planner: str = "rrtconnect", time_limit: float = TIME_LIMIT,
                gate: Scene | None = None) -> MotionPlan:
    """Return a collision-free joint path from q_start to q_goal: straight when it is free.

    `gate` (default: the scene) is what the start, the goal and the straight path are checked
    against; a planned path is checked against the whole scene."""
    q0, q1 = np.asarray(q_start, dtype=float), np.asarray(q_goal, dtype=float)
    gate = scene if gate is None else gate
    for kind, q in (("start", q0), ("goal", q1)):
        h = gate.hits(q, first=False)
        if h:
            return MotionPlan(False, kind=kind, hits=tuple(h),
                              reason=f"the {kind} configuration is in collision: {_names(h)}")
    straight = np.vstack([q0, q1])
    k_stop, blocked = first_hit(gate, straight)
    if k_stop < 0:
        return MotionPlan(True, straight, "straight", length=path_length(straight))
    if planner not in PLANNERS:
        raise ValueError(f"unknown planner {planner!r} (known: {', '.join(PLANNERS)})")
    t0 = time.perf_counter()
    path, hit_limit = _ompl(scene, q0, q1, np.asarray(lower), np.asarray(upper), seed,
                            planner, time_limit)
    seconds = time.perf_counter() - t0
    if path is None:
        why = (f"no collision-free path found within the {time_limit:g} s planning limit"
               if hit_limit else "the planner found no collision-free path")
        return MotionPlan(False, kind="timeout", reason=why, seconds=seconds, hit_limit=hit_limit)
    # OMPL checks segments at its own resolution; ours is the one that counts: the shortcut
    # path, else the planner's own
    for cand in path:
        k, h = first_hit(scene, cand)
        if k < 0:
            return MotionPlan(True, cand, "planned", seconds=time.perf_counter() - t0,
                              reason=f"the straight path hits {_names(blocked)}",
                              length=path_length(cand), hit_limit=hit_limit)
    return MotionPlan(False, kind="timeout", hits=tuple(h), seconds=time.perf_counter() - t0,
                      reason=f"the planned path collides at sample {k}: {_names(h)}")


def _ompl(scene: Scene, q0, q1, lower, upper, seed, planner, time_limit):
    """Run OMPL; return ((shortcut path, raw path) or None, whether the time limit was hit)."""
    from ompl import base as ob
    from ompl import geometric as og
    from ompl import util as ou

    ou.setLogLevel(ou.LOG_NONE)
    ou.RNG.setSeed(int(seed) % (2**31 - 1) or 1)
    space = ob.RealVectorStateSpace(6)
    bounds = ob.RealVectorBounds(6)
    for i in range(6):
        bounds.setLow(i, float(lower[i]))
        bounds.setHigh(i, float(upper[i]))
    space.setBounds(bounds)
    ss = og.SimpleSetup(space)
    buf = np.zeros(6)

    def valid(state) -> bool:
        for i in range(6):
            buf[i] = state[i]
        return scene.valid(buf)

    ss.setStateValidityChecker(valid)
    si = ss.getSpaceInformation()
    # OMPL's resolution is a fraction of the space's extent: about OMPL_STEP rad per segment
    si.setStateValidityCheckingResolution(OMPL_STEP / space.getMaximumExtent())
    start, goal = space.allocState(), space.allocState()
    for i in range(6):
        start[i], goal[i] = float(q0[i]), float(q1[i])
    ss.setStartAndGoalStates(start, goal)
    ss.setPlanner(og.RRTConnect(si) if planner == "rrtconnect" else og.PRM(si))
    t0 = time.perf_counter()
    ss.solve(float(time_limit))
    hit_limit = time.perf_counter() - t0 >= time_limit * 0.98
    if not ss.haveExactSolutionPath():
        return None, hit_limit
    path = ss.getSolutionPath()
    raw = _states(path)
    # OMPL's simplify() makes full passes whatever its time limit (seconds here, B-spline
    # smoothing included): its shortcut steps instead, a bounded number of tries each
    ps = og.PathSimplifier(si)
    ps.reduceVertices(path, SHORTCUTS, SHORTCUTS)
    ps.partialShortcutPath(path, SHORTCUTS, SHORTCUTS)
    ps.reduceVertices(path, SHORTCUTS, SHORTCUTS)
    out = _states(path)
    for p in (out, raw):
        p[0], p[-1] = q0, q1
    return (out, raw), hit_limit


def _states(path) -> np.ndarray:
    return np.array([[path.getState(k)[i] for i in range(6)] for k in range(path.getStateCount())])
