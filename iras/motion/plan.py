"""Joint-space motion planning with OMPL around a Scene (iras.motion.scene).

A straight joint path stays the fast path: `plan_motion` first checks it at a fine resolution and
plans only when it is not collision-free. The planner samples within the joint limits:
RRT-Connect (the default) is ours, drawing every random number from a numpy Generator seeded per
motion and shortened by our own seeded shortcutting, so a planned motion is a function of
(scene, start, goal, seed) alone, whatever ran before in the process (OMPL's RNG takes a seed
only before its first random number in a process: batch workers and a single demo planned
different paths for one seed). Its budget is a count of configuration checks (deterministic);
the time limit is a safety net that says when it was hit. PRM is OMPL's (with OMPL's path
simplifier): time-bounded and seeded only once per process, so not reproducible run to run;
so is `ompl_rrtconnect`, OMPL's own RRT-Connect, kept to compare against ours.
Every result is checked again by our own sampling. A start or goal in collision is refused with
the bodies it overlaps; a search that runs out of budget or time says so.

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
TIME_LIMIT = 10.0          # s: planning time per motion (a safety net: the budget comes first)
MAX_CHECKS = 120_000       # configurations RRT-Connect may check per motion (about 5 s)
SHORTCUT_CHECKS = 40_000   # and its shortcutting after
SHORTCUTS = 100            # shortcut tries (each checks one segment)
RANGE_FRACTION = 0.2       # RRT-Connect's step: this fraction of the joint box's diagonal (OMPL's)
PLANNERS = ("rrtconnect", "prm", "ompl_rrtconnect")   # ours (seeded); OMPL's PRM, RRT-Connect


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


def first_hit(scene: Scene, path: np.ndarray, step: float = CHECK_STEP,
              ends: bool = True) -> tuple[int, list[Hit]]:
    """Return (index, hits) of the first colliding sample along the path, or (-1, []);
    without its first and last configurations unless `ends`."""
    Q = samples(path, step)
    skip = 0 if ends else 1
    Q = Q[skip:len(Q) - skip]
    for k0 in range(0, len(Q), CHUNK):
        k, h = scene.first_hits(Q[k0:k0 + CHUNK])
        if k >= 0:
            return skip + k0 + k, h
    return -1, []


def _names(hits) -> str:
    return ", ".join(sorted({f"{h.a}/{h.b}" for h in hits}))


def plan_motion(scene: Scene, q_start, q_goal, lower, upper, seed: int = 0,
                planner: str = "rrtconnect", time_limit: float = TIME_LIMIT,
                gate: Scene | None = None, max_checks: int = MAX_CHECKS) -> MotionPlan:
    """Return a collision-free joint path from q_start to q_goal: straight when it is free.

    `gate` (default: the scene) is what the start, the goal and the straight path are checked
    against; a planned path is checked against the whole scene. RRT-Connect stops after
    `max_checks` configuration checks (or, as a safety net, `time_limit` s)."""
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
    if planner == "rrtconnect":
        path, hit = _rrt(scene, q0, q1, lower, upper, seed, time_limit, max_checks)
    else:
        path, hit = _ompl(scene, q0, q1, np.asarray(lower), np.asarray(upper), seed,
                          planner, time_limit)
    seconds = time.perf_counter() - t0
    hit_limit = hit == "time"
    if path is None:
        why = {"time": f"no collision-free path found within the {time_limit:g} s planning limit",
               "checks": f"no collision-free path found within {max_checks} configuration checks"
               }.get(hit, "the planner found no collision-free path")
        return MotionPlan(False, kind="timeout", reason=why, seconds=seconds, hit_limit=hit_limit)
    # ours is the check that counts (OMPL's PRM checks at its own resolution): the shortcut
    # path, else the planner's own; its two ends are the gate's (the arm is at rest there: a
    # goal within the full margin but clear of the gate's was refused as "the planned path
    # collides at" its last sample, seed 2 of --obstacles 3)
    for cand in path:
        k, h = first_hit(scene, cand, ends=False)
        if k < 0:
            return MotionPlan(True, cand, "planned", seconds=time.perf_counter() - t0,
                              reason=f"the straight path hits {_names(blocked)}",
                              length=path_length(cand), hit_limit=hit_limit)
    return MotionPlan(False, kind="timeout", hits=tuple(h), seconds=time.perf_counter() - t0,
                      reason=f"the planned path collides at sample {k}: {_names(h)}")


def _rrt(scene: Scene, q0, q1, lower, upper, seed, time_limit, max_checks):
    """Run our RRT-Connect and shortcutting, seeded; return ((shortcut, raw) or None, limit hit)."""
    rng = np.random.default_rng(int(seed))
    search = _Budget(max_checks, time_limit)
    raw = rrt_connect(scene, q0, q1, lower, upper, rng, search)
    if raw is None:
        return None, search.hit
    polish = _Budget(SHORTCUT_CHECKS, max(0.0, time_limit - (time.perf_counter() - search.t0)))
    out = shortcut(scene, raw, rng, polish)
    return (out, raw), ("time" if "time" in (search.hit, polish.hit) else "")


def _ompl(scene: Scene, q0, q1, lower, upper, seed, planner, time_limit):
    """Run OMPL; return ((simplified path, raw path) or None, "time" when its limit was hit)."""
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
    ss.setPlanner(og.RRTConnect(si) if planner == "ompl_rrtconnect" else og.PRM(si))
    t0 = time.perf_counter()
    ss.solve(float(time_limit))
    hit_limit = "time" if time.perf_counter() - t0 >= time_limit * 0.98 else ""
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


def _segment_free(scene: Scene, a: np.ndarray, b: np.ndarray, budget: _Budget) -> bool:
    """Whether the straight joint segment a-b is clear at CHECK_STEP (the checks are counted)."""
    Q = samples(np.vstack([a, b]))[1:]
    for k0 in range(0, len(Q), CHUNK):
        if budget.spent():
            return False
        budget.checks += len(Q[k0:k0 + CHUNK])
        if scene.first_hits(Q[k0:k0 + CHUNK])[0] >= 0:
            return False
    return True


@dataclass
class _Budget:
    """What a search may spend: configuration checks (the deterministic budget) and a time
    limit as a safety net only (when it is hit the result depends on the machine's speed)."""
    max_checks: int
    time_limit: float
    t0: float = field(default_factory=time.perf_counter)
    checks: int = 0
    hit: str = ""            # "" | "checks" | "time"

    def spent(self) -> bool:
        if self.checks >= self.max_checks:
            self.hit = "checks"
        elif time.perf_counter() - self.t0 >= self.time_limit:
            self.hit = "time"
        return bool(self.hit)


class _Tree:
    """One RRT-Connect tree: its configurations and each one's parent index."""

    def __init__(self, root: np.ndarray):
        self.q = np.zeros((256, 6))
        self.q[0] = root
        self.parent = [-1]

    def __len__(self) -> int:
        return len(self.parent)

    def nearest(self, q: np.ndarray) -> int:
        return int(np.argmin(((self.q[:len(self)] - q) ** 2).sum(axis=1)))

    def add(self, q: np.ndarray, parent: int) -> int:
        n = len(self)
        if n == len(self.q):
            self.q = np.vstack([self.q, np.zeros_like(self.q)])
        self.q[n] = q
        self.parent.append(parent)
        return n

    def branch(self, i: int) -> list[np.ndarray]:
        """Return the configurations from node i back to the root."""
        out = []
        while i >= 0:
            out.append(self.q[i].copy())
            i = self.parent[i]
        return out


def _steer(a: np.ndarray, b: np.ndarray, reach: float) -> np.ndarray:
    d = float(np.linalg.norm(b - a))
    return b.copy() if d <= reach else a + (b - a) * (reach / d)


def rrt_connect(scene: Scene, q0, q1, lower, upper, rng: np.random.Generator,
                budget: _Budget) -> np.ndarray | None:
    """Return a collision-free joint path from q0 to q1 found by RRT-Connect, or None when the
    budget is spent: samples come from `rng` only, so the path is a function of the scene, the
    ends and the generator's seed (as OMPL's RRTConnect: range a fifth of the space's extent,
    one extend of the tree in turn, then a greedy connect of the other tree)."""
    lower, upper = np.asarray(lower, dtype=float), np.asarray(upper, dtype=float)
    reach = RANGE_FRACTION * float(np.linalg.norm(upper - lower))
    trees = [_Tree(np.asarray(q0, dtype=float)), _Tree(np.asarray(q1, dtype=float))]
    grow = 0
    while not budget.spent():
        a, b = trees[grow], trees[1 - grow]
        target = rng.uniform(lower, upper)
        ia = a.nearest(target)
        q_new = _steer(a.q[ia], target, reach)
        if _segment_free(scene, a.q[ia], q_new, budget):
            ia = a.add(q_new, ia)
            ib = b.nearest(q_new)
            while not budget.spent():
                q = _steer(b.q[ib], q_new, reach)
                if not _segment_free(scene, b.q[ib], q, budget):
                    break
                ib = b.add(q, ib)
                if np.array_equal(q, q_new):
                    from_a, from_b = a.branch(ia), b.branch(ib)[1:]
                    path = from_a[::-1] + from_b
                    if grow == 1:
                        path = path[::-1]
                    return np.array(path)
        grow = 1 - grow
    return None


def shortcut(scene: Scene, path: np.ndarray, rng: np.random.Generator, budget: _Budget,
             tries: int = SHORTCUTS) -> np.ndarray:
    """Return the path shortened by `tries` seeded partial shortcuts (two random points on it
    joined straight when that is clear at CHECK_STEP), then its redundant vertices removed."""
    p = np.asarray(path, dtype=float).copy()
    for _ in range(tries):
        if len(p) < 3 or budget.spent():
            break
        seg = np.linalg.norm(np.diff(p, axis=0), axis=1)
        s = np.concatenate([[0.0], np.cumsum(seg)])
        t1, t2 = np.sort(rng.uniform(0.0, s[-1], 2))
        i = min(int(np.searchsorted(s, t1, side="right")) - 1, len(p) - 2)
        j = min(int(np.searchsorted(s, t2, side="right")) - 1, len(p) - 2)
        if i == j:
            continue
        a = p[i] + (p[i + 1] - p[i]) * ((t1 - s[i]) / seg[i] if seg[i] > 0 else 0.0)
        b = p[j] + (p[j + 1] - p[j]) * ((t2 - s[j]) / seg[j] if seg[j] > 0 else 0.0)
        if _segment_free(scene, a, b, budget):
            p = np.vstack([p[:i + 1], a, b, p[j + 1:]])
    return _reduce(scene, p, budget)


def _reduce(scene: Scene, p: np.ndarray, budget: _Budget) -> np.ndarray:
    """Drop every vertex whose neighbours see each other (greedy from the start, in order)."""
    out, i = [p[0]], 0
    while i < len(p) - 1:
        j = len(p) - 1
        while j > i + 1 and (budget.spent() or not _segment_free(scene, p[i], p[j], budget)):
            j -= 1
        out.append(p[j])
        i = j
    return np.array(out)
