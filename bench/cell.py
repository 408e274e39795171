"""Benchmark of the simulated cell: throw/settle, rendering, one full assembly's motions.

Run: /work/venv/bin/python bench/cell.py [--throws N] [--renders N]
Prints a table; the assembly target is well under 60 s of wall time.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time


def _median_ms(fn, n: int) -> float:
    times = []
    for i in range(n):
        t = time.perf_counter()
        fn(i)
        times.append((time.perf_counter() - t) * 1000)
    return statistics.median(times)


def assembly(cell) -> dict:
    """Run a scripted assembly with one regrasp (10 arm moves, 3 grasps, 1 insertion)."""
    from iras.cell import scripted
    from iras.cell.scoring import score
    from iras.cell.truth import true_pose
    from iras.execution import scripted as script
    from iras.execution.monitor import Monitor
    from iras.execution.steps import Putdown
    cell.reset()
    cell.place("block", scripted.flat_pose(cell, "block", "f6", 0.70, -0.25, 0.4))
    cell.place("peg", scripted.flat_pose(cell, "peg", "bottom", 0.80, -0.10, 0.0))
    cell.step(30)
    block, peg = true_pose(cell, "block"), true_pose(cell, "peg")
    reg = cell.kb.table.regions
    regrasp = scripted.flat_pose(cell, "block", "f6", sum(reg["putdown_x"]) / 2,
                                 sum(reg["putdown_y"]) / 2, 0.0)
    steps = [script.pickup(cell, "block", block), Putdown("block", regrasp)]
    steps += script.assembly_steps(cell, regrasp, peg)
    mon = Monitor(cell)
    s0 = cell.steps
    t = time.perf_counter()
    outs = mon.run_all(steps)
    wall = time.perf_counter() - t
    sc = score(cell)
    return {"wall_s": wall, "sim_steps": cell.steps - s0, "steps_ok": sum(o.ok for o in outs),
            "steps": len(steps), "failure": next((o.failure for o in outs if not o.ok), None),
            "success": sc.success, "reasons": sc.reasons}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--throws", type=int, default=30)
    ap.add_argument("--renders", type=int, default=10)
    args = ap.parse_args(argv)
    from iras.cell import Cell, sensors
    cell = Cell()
    rows = []
    t = time.perf_counter()
    steps = []
    for seed in range(args.throws):
        steps.append(cell.throw(seed).steps)
    per = (time.perf_counter() - t) / args.throws * 1000
    rows.append((f"throw + settle (rebuild, median steps {statistics.median(steps):.0f})",
                 f"{per:.1f} ms", "~26 ms settle (NOTES-sim)"))
    spec = sensors.camera_spec(cell, "overhead")
    rows.append((f"overhead render {spec.width}x{spec.height}",
                 f"{_median_ms(lambda i: sensors.overhead_image(cell), args.renders):.1f} ms",
                 "50-75 ms"))
    g = sensors.camera_spec(cell, "gripper")
    rows.append((f"gripper render {g.width}x{g.height}",
                 f"{_median_ms(lambda i: sensors.gripper_image(cell), args.renders):.1f} ms", ""))
    a = assembly(cell)
    rows.append(((f"assembly motions ({a['steps_ok']}/{a['steps']} steps ok, "
                 f"{a['sim_steps']} sim steps)"), f"{a['wall_s']:.2f} s", "well under 60 s"))
    rows.append(("assembly scored", "success" if a["success"] else
                 "FAIL: " + "; ".join(a["reasons"] or [str(a["failure"])]), ""))
    cell.close()
    w = max(len(r[0]) for r in rows)
    print(f"{'measure':<{w}}  {'value':>12}  target")
    for name, val, target in rows:
        print(f"{name:<{w}}  {val:>12}  {target}")
    print(f"(load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cpus)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
