"""CPU seconds per demo run: `python bench/demo_cpu.py 1,2,3` runs each seed with run_demo in this
process after one warm-up run (imports, caches, calibrations) and prints process time and wall
time per run. CPU time is robust to other jobs on the machine, so two versions can be compared
side by side (PYTHONPATH at each version's tree, both started together)."""

from __future__ import annotations

import json
import sys
import time


def main(argv: list[str] | None = None) -> int:
    from iras.execution.demo import run_demo

    argv = sys.argv[1:] if argv is None else argv
    seeds = [int(x) for x in (argv[0] if argv else "1,2,3").split(",")]
    run_demo(seeds[0], None, quiet=True, pictures=False)           # warm-up
    out = []
    for s in seeds:
        t0, w0 = time.process_time(), time.perf_counter()
        r = run_demo(s, None, quiet=True, pictures=False)
        out.append({"seed": s, "cpu": round(time.process_time() - t0, 3),
                    "wall": round(time.perf_counter() - w0, 3), "ok": bool(r["success"]),
                    "primitives": len(r.get("primitives") or [])})
        print(json.dumps(out[-1]), flush=True)
    n = len(out)
    print(f"mean cpu {sum(o['cpu'] for o in out) / n:.3f} s, mean wall "
          f"{sum(o['wall'] for o in out) / n:.3f} s, {sum(o['ok'] for o in out)}/{n} ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
