"""Benchmark of the geometry layer: prints a table of operations per second against targets.

    python bench/geometry.py [--quick]
"""

from __future__ import annotations

import math
import sys
import time

import numpy as np
from scipy.spatial.transform import Rotation

from iras.geometry.fixture import fixture_pose, solve_rotation
from iras.geometry.grasps import grasps
from iras.geometry.placements import placements
from iras.geometry.reach import reachable, reachable_many, robot


def _rate(fn, n: int, min_time: float = 0.5) -> tuple[float, float]:
    """Return (operations per CPU-second, per wall-second); fn performs n operations a call."""
    fn()
    calls, c0, w0 = 0, time.process_time(), time.perf_counter()
    while True:
        fn()
        calls += 1
        dt = time.process_time() - c0
        if dt >= min_time:
            return calls * n / dt, calls * n / (time.perf_counter() - w0)


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    t_min = 0.2 if "--quick" in argv else 1.0
    rng = np.random.default_rng(0)
    rows = []

    # Sec. V fixture solver on random consistent contact pairs
    cases = []
    for i in range(200):
        R = Rotation.random(random_state=i).as_matrix()
        xi = Rotation.random(random_state=1000 + i).as_matrix()[:, :2].T
        cases.append((-(R @ xi[0]), -(R @ xi[1]), xi[0], xi[1]))
    rows.append(("fixture rotation solves (Brent)", _rate(
        lambda: [solve_rotation(*c) for c in cases], len(cases), t_min), None))
    rows.append(("fixture_pose (PTm, FTm)", _rate(lambda: fixture_pose(), 1, t_min), None))

    r = robot()
    Q = rng.uniform(r.lower, r.upper, (10000, 6))
    T = r.fk(Q)
    rows.append(("FK vectorised (poses)", _rate(lambda: r.fk(Q), len(Q), t_min), None))
    rows.append(("IK scalar (r.ik per pose)", _rate(lambda: [r.ik(t) for t in T[:50]], 50, t_min),
                 None))
    rows.append(("IK vectorised (ik_array)", _rate(lambda: r.ik_array(T), len(T), t_min), 20000))

    gs = grasps("block")
    poses = [v.world_from_object(0.7 + 0.05 * math.sin(k), -0.2 + 0.05 * math.cos(k))
             for k, v in enumerate(placements("block"))]
    n = len(gs) * len(poses)
    rows.append(("reachable, batched, short reasons",
                 _rate(lambda: [reachable_many(gs, P, reasons=False) for P in poses], n, t_min),
                 2000))
    rows.append(("reachable, batched, full reasons",
                 _rate(lambda: [reachable_many(gs, P) for P in poses], n, t_min), None))
    rows.append(("reachable, one call per check",
                 _rate(lambda: [reachable(g, poses[0]) for g in gs], len(gs), t_min), None))

    print("per CPU-s: operations per CPU-second of this process (what a target is checked on, so"
          "\na loaded machine does not fail it); per wall-s: the same over elapsed time")
    print(f"{'operation':<36} {'per CPU-s':>11} {'per wall-s':>11} {'target':>8}  met")
    for name, (rate, wall), target in rows:
        met = "" if target is None else ("yes" if rate >= target else "NO")
        tgt = "" if target is None else f"{target:,}"
        print(f"{name:<36} {rate:>11,.0f} {wall:>11,.0f} {tgt:>8}  {met}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
