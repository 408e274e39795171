"""The arm's motion planner as the cell's actuators use it: one call per joint-space motion.

`ArmPlanner.route` builds the scene of the motion from what the system has sensed (the
execution planner's world description: located parts, reported obstacles) and what the kb says
(table, fixtures, fixed obstacles), with the fixture jaws and the finger opening read from their
encoders and the held part at its planned grasp, then returns the straight path when it is free,
or a planned one. Every motion is recorded (straight or planned, planning time, path length).

What the data is:
  Sensed       = record: parts (name -> world_from_object) and obstacle shapes
  MotionRecord = record of one motion, for the report and the log
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from iras.geometry.kbcache import get_kb
from iras.motion import plan as P
from iras.motion.robot import RobotModel
from iras.motion.scene import HeldPart, Margins, build


@dataclass(frozen=True)
class Sensed:
    """What the system knows of the table from sensing: part poses and obstacle shapes."""
    parts: dict[str, np.ndarray] = field(default_factory=dict)
    obstacles: tuple = ()
    bounds: dict[str, float] = field(default_factory=dict)   # m: each part's located half-width


@dataclass(frozen=True)
class MotionRecord:
    """One joint-space motion: how it went."""
    kind: str            # "straight" | "planned" | "refused"
    seconds: float
    length: float
    waypoints: int
    reason: str = ""
    hit_limit: bool = False
    tool_path: np.ndarray | None = field(default=None, repr=False, compare=False)  # (N, 3) m

    def as_dict(self) -> dict:
        return {"kind": self.kind, "planning_seconds": round(self.seconds, 4),
                "length_rad": round(self.length, 4), "waypoints": self.waypoints,
                "reason": self.reason, "hit_limit": self.hit_limit}


def sensed_from_world(world, obstacles: Callable[[], tuple] | None = None) -> Sensed:
    """Return the Sensed of an execution World: every part whose pose it believes."""
    parts = {name: np.asarray(b.pose) for name, b in world.parts.items()
             if b.pose is not None and b.state in ("on_table", "fixtured", "assembled")}
    bounds = {name: float(getattr(world.parts[name], "bound", 0.0)) for name in parts}
    return Sensed(parts, tuple(obstacles()) if obstacles else (), bounds)


TOOL_STEP = 0.05          # rad between the tool positions a motion record keeps (pictures)
GATE = Margins(table=0.0, fixture=0.0, part=0.005, obstacle=0.005, robot=0.0)


def leaving(gate, q0, q1, refused: P.MotionPlan) -> P.MotionPlan:
    """Return the straight path when the arm, already within a margin of something sensed at
    q0 (a straight line motion brought it there), moves straight away and is clear after;
    else the refusal."""
    Q = P.samples(np.vstack([q0, q1]))
    start = {(h.a, h.b) for h in refused.hits}
    for k, q in enumerate(Q):
        hits = gate.hits(q, first=False)
        if not hits:
            break
        if not {(h.a, h.b) for h in hits} <= start:
            return refused
    else:
        return refused
    if P.first_hit(gate, Q[k:])[0] >= 0:
        return refused
    path = np.vstack([q0, q1])
    return P.MotionPlan(True, path, "straight", reason=f"leaving: {refused.reason}",
                        length=P.path_length(path))


class ArmPlanner:
    """Plan the arm's joint-space motions around the sensed world (seeded, time-limited)."""

    def __init__(self, kb=None, sensed: Callable[[], Sensed] | None = None, seed: int = 0,
                 planner: str = "rrtconnect", time_limit: float = P.TIME_LIMIT,
                 margins: Margins | None = None, log: Callable[[str], None] | None = None):
        if planner not in P.PLANNERS:
            raise ValueError(f"unknown planner {planner!r} (known: {', '.join(P.PLANNERS)})")
        self.kb = kb or get_kb()
        self.robot = RobotModel(kb=self.kb)
        self.sensed = sensed or Sensed
        self.seed = int(seed)
        self.planner = planner
        self.time_limit = time_limit
        self.margins = margins or Margins()
        self.log = log
        self.records: list[MotionRecord] = []
        self.route_seconds = 0.0        # all of route(): scenes, straight checks and planning
        lo, hi = np.array(self.kb.robot.lower), np.array(self.kb.robot.upper)
        self.lower, self.upper = lo, hi

    def scene(self, opening: float, jaws: dict[str, float] | None, held=None,
              cell: bool = True, margins: Margins | None = None):
        """Return the scene of one motion (held: a collide.Held-like part + object_from_tool);
        without the table and the fixtures unless `cell`."""
        s = self.sensed()
        hp = None if held is None else HeldPart(held.part, np.asarray(held.object_from_tool))
        return build(self.robot, self.kb, parts=s.parts, obstacles=self.kb.obstacles,
                     sensed_obstacles=s.obstacles, jaw_openings=jaws, opening=opening,
                     held=hp, margins=margins or self.margins, cell=cell,
                     part_bounds=getattr(s, "bounds", None))

    def route(self, q0, q1, opening: float, jaws: dict[str, float] | None = None,
              held=None) -> P.MotionPlan:
        """Return the motion from q0 to q1: straight when free, else planned (or refused)."""
        t0 = time.perf_counter()
        sc = self.scene(opening, jaws, held)
        # the table and the fixtures at the start, the goal and along the straight path are the
        # cell's own check (collide.check_path, as without a planner): ours gates on the sensed
        # with GATE margins: the arm is at rest at the start and the goal and slow near them
        # (the servo lags 10-26 mm only at speed); planned paths keep the full margins
        gate = self.scene(opening, jaws, held, cell=False, margins=GATE)
        mp = P.plan_motion(sc, q0, q1, self.lower, self.upper,
                           seed=self.seed * 1009 + len(self.records), planner=self.planner,
                           time_limit=self.time_limit, gate=gate)
        if not mp.ok and mp.kind == "start":
            mp = leaving(gate, q0, q1, mp)
        rec = MotionRecord(mp.kind if mp.ok else "refused", mp.seconds, mp.length,
                           len(mp.path), mp.reason, mp.hit_limit,
                           self.tool_path(mp.path) if mp.ok else None)
        self.records.append(rec)
        self.route_seconds += time.perf_counter() - t0
        if self.log and rec.kind != "straight":
            self.log(f"[motion] {mp.summary()}")
        return mp

    def tool_path(self, path: np.ndarray, step: float = TOOL_STEP) -> np.ndarray:
        """Return the tool's world positions along a joint path (N, 3), every `step` rad."""
        Q = P.samples(np.asarray(path, dtype=float), step)
        return self.robot.shape_poses_many(Q)[1][:, :3, 3]

    def summary(self) -> dict:
        """Return the per-motion records and their totals, for the run's report."""
        planned = [r for r in self.records if r.kind == "planned"]
        t = [r.seconds for r in planned]
        return {"planner": self.planner, "straight": sum(r.kind == "straight" for r in self.records),
                "planned": len(planned), "refused": sum(r.kind == "refused" for r in self.records),
                "planning_seconds_median": float(np.median(t)) if t else 0.0,
                "planning_seconds_max": max(t) if t else 0.0,
                "route_seconds": round(self.route_seconds, 4),
                "motions": [r.as_dict() for r in self.records]}
