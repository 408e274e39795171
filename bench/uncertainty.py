"""Benchmark of the uncertainty checks and propagations (Sec. VI): CPU milliseconds per call.

    python bench/uncertainty.py [--quick]

The sets are those the execution planner uses (iras.execution.uncertain: SENSING, GRIPPER_HALF,
FIXTURE_HALF), the poses like a run's: a part on the table, a top-down grasp, the clamp.
"""

from __future__ import annotations

import math
import sys
import time

import numpy as np

from iras.execution import uncertain as U
from iras.geometry.transforms import from_xyz_rpy_deg
from iras.uncertainty import conditions as C
from iras.uncertainty import propagate as P
from iras.uncertainty import variables as V
from iras.uncertainty.sets import UncertainSet


def _cpu_ms(fn, min_time: float) -> float:
    fn()
    calls, c0 = 0, time.process_time()
    while time.process_time() - c0 < min_time:
        fn()
        calls += 1
    return 1000 * (time.process_time() - c0) / calls


def _box(names, half):
    return UncertainSet.box({v: (-h, h) for v, h in zip(names, half)})


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    t_min = 0.2 if "--quick" in argv else 1.0
    Wo = from_xyz_rpy_deg([0.62, 0.05, 0.02, 0.0, 0.0, 25.0])
    oft = from_xyz_rpy_deg([0.0, 0.0, 0.012, 180.0, 0.0, 30.0])
    Wt = Wo @ oft
    Wf = from_xyz_rpy_deg([0.9, 0.25, 0.0, 0.0, 0.0, 90.0])
    FT = Wf @ from_xyz_rpy_deg([0.01, 0.0, 0.04, 0.0, 0.0, 0.0])
    g, f = _box(V.GRIPPER, U.GRIPPER_HALF), _box(V.FIXTURE, U.FIXTURE_HALF)
    table = P.sensed(U.SENSING)
    held = P.grasped(table.join(g), P.table_point(Wo, oft[:3, 3]), Wt, U.MECHANICS)
    clamped = P.clamped(held.join(g).join(f), Wf, FT, oft, 0, U.MECHANICS)
    hp = from_xyz_rpy_deg([0.0, 0.0, 0.022, 0.0, 0.0, 0.0])
    gx = C.GraspInputs(Wt, Wo, oft[:3, 3], 0.07, 0.06)
    jx = C.JawInputs(V.inv(Wf) @ FT, oft, np.zeros(3), 0, 0.12, 0.08, -0.01)
    mx = C.MateInputs(hp, oft, hp[:3, 3], np.zeros(3), np.array([0.0, 0.0, -1.0]), 0.01, 0.00975)
    rows = [
        ("check (11) grasp", lambda: C.grasp_check(table.join(g), gx)),
        ("check (13) jaws", lambda: C.jaws_check(held.join(g).join(f), jx)),
        ("check (14)/(15) mate, 32 directions", lambda: C.mate_check(clamped.join(g).join(held), mx)),
        ("propagate: grasped", lambda: P.grasped(table.join(g), P.table_point(Wo, oft[:3, 3]), Wt,
                                                 U.MECHANICS)),
        ("propagate: released", lambda: P.released(held.join(g), Wt, V.inv(oft), U.MECHANICS)),
        ("propagate: clamped", lambda: P.clamped(held.join(g).join(f), Wf, FT, oft, 0,
                                                 U.MECHANICS)),
        ("propagate: mated", lambda: P.mated(clamped, hp, np.array([0.0, 0.0, -1.0]), 0.00025)),
        ("propagate: sensed_in", lambda: P.sensed_in(U.SENSING, FT)),
    ]
    print(f"{'operation':40s} {'CPU ms/call':>12s}")
    for name, fn in rows:
        print(f"{name:40s} {_cpu_ms(fn, t_min):12.2f}")
    print(f"(sensing half-widths {1000 * U.SENSING.position:.2f} mm, "
          f"{math.degrees(U.SENSING.angle):.2f} deg)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
