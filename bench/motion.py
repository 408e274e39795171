"""Benchmark of the arm motion planner (iras.motion): planning time per planned motion.

Run: python bench/motion.py [--seeds N] [--reports DIR ...]
Part 1 plans the same motion (a straight joint move through a post, the tests' scene) with each
planner for N seeds: planning time median and max, path length, and the straight-path check's
time. Part 2 reads the per-seed report.json files of batch folders (`iras batch --out DIR`,
e.g. `--obstacles 3`) and prints, per folder and planner, the planned motions of real runs:
count, planning time per planned motion (median, max), path length (median, max); then the
straight and refused motions (refusals by reason), the arm-obstacle contacts of the cell's log
and the share of wall time spent in the arm planner. `--seeds 0` skips part 1.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from pathlib import Path


def synthetic(seeds: int) -> list[str]:
    import numpy as np

    from iras.geometry.collision import Cyl
    from iras.geometry.kinematics import Puma762
    from iras.geometry.transforms import trans
    from iras.motion import plan as P
    from iras.motion import scene as S
    from iras.motion.robot import RobotModel

    kin, robot = Puma762(), RobotModel()

    def down(x, y, z):
        T = np.eye(4)
        T[:3, :3] = [[1, 0, 0], [0, -1, 0], [0, 0, -1]]
        T[:3, 3] = [x, y, z]
        return T

    q0 = min(kin.ik(down(0.8, -0.35, 0.55)), key=lambda s: float(np.abs(s).sum()))
    q1 = min(kin.ik(down(0.8, 0.35, 0.55)), key=lambda s: float(np.abs(s - q0).sum()))
    sc = S.build(robot, sensed_obstacles=(Cyl("post", trans(0.8, 0.0, 0.6), 0.03, 0.15),))
    free = S.build(robot)
    t = time.perf_counter()
    for _ in range(20):
        P.first_hit(free, np.vstack([q0, q1]))
    check_ms = (time.perf_counter() - t) / 20 * 1000
    n = len(P.samples(np.vstack([q0, q1])))
    out = [f"straight-path check ({n} samples at {P.CHECK_STEP} rad): {check_ms:.1f} ms"]
    out.append(f"{'planner':<12}{'ok':>5}{'median ms':>11}{'max ms':>9}{'length rad':>12}")
    for planner in P.PLANNERS if seeds > 0 else ():
        times, lengths, ok = [], [], 0
        for seed in range(seeds):
            mp = P.plan_motion(sc, q0, q1, kin.lower, kin.upper, seed=seed, planner=planner)
            ok += mp.ok
            times.append(mp.seconds * 1000)
            lengths.append(mp.length)
        out.append(f"{planner:<12}{ok:>3}/{seeds:<2}{statistics.median(times):>10.0f}"
                   f"{max(times):>9.0f}{statistics.median(lengths):>12.2f}")
    return out


def from_reports(folder: Path) -> list[str]:
    """Per planner: planned motions, planning time per planned motion (median, max), their path
    length; the straight and refused motions (by reason) and the arm planner's share of wall."""
    from iras.motion.tally import motion_summary, summary_rows

    reps = [json.loads(p.read_text()) for p in sorted(folder.glob("seed_*/report.json"))]
    out = [f"{folder}: {len(reps)} runs"]
    out.append(f"  {'planner':<12}{'planned':>8}{'median ms':>11}{'max ms':>9}"
               f"{'path rad median':>17}{'max':>7}")
    for planner in sorted({(r.get("motion") or {}).get("planner", "?") for r in reps}):
        mine = [r for r in reps if (r.get("motion") or {}).get("planner", "?") == planner]
        m = motion_summary(mine)["motions"]
        t, L = m["planning_seconds"], m["planned_length_rad"]
        out.append(f"  {planner:<12}{m['planned']:>8}{1000 * t['median']:>11.0f}"
                   f"{1000 * t['max']:>9.0f}{L['median']:>17.2f}{L['max']:>7.2f}")
    out += [f"  {k}: {v}" for k, v in summary_rows(motion_summary(reps))]
    route = sum((r.get("motion") or {}).get("route_seconds", 0.0) for r in reps)
    wall = sum(r.get("wall_seconds", 0.0) for r in reps)
    out.append(f"  arm planner {route:.1f} s of {wall:.0f} s wall "
               f"({100 * route / max(wall, 1e-9):.1f} %)")
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--reports", type=Path, nargs="*", default=[])
    args = ap.parse_args()
    for line in synthetic(args.seeds):
        print(line)
    for folder in args.reports:
        for line in from_reports(folder):
            print(line)


if __name__ == "__main__":
    main()
