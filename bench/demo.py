"""Benchmark the whole experiment: one demo's wall time and its planning CPU (issue 8 targets).

    python bench/demo.py [--seeds 1-5] [--fault NAME] [--rules DIR] [--fresh] [--markdown]

Runs the demos one after another in this process (the first run also pays one-time start-up:
imports, kb and G* loading, vision calibration; it is reported separately). With --fresh each
demo runs in a new process, as `iras demo` does: every run pays the cold start-up and no
memo of an earlier run helps its planning.
Targets: planning (task-plan lookup + all execution planning) under 200 ms of CPU per run;
one demo under 60 s of wall time on this machine class.
"""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from iras import cliargs
from iras.execution.demo import run_demo


def main(argv: list[str] | None = None) -> int:
    ap = cliargs.Parser(prog="bench/demo.py", description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=cliargs.seeds, default="1-5")
    ap.add_argument("--fault", type=cliargs.fault, default=None)
    ap.add_argument("--rules", type=cliargs.rules_dir, default=None, metavar="DIR")
    ap.add_argument("--markdown", action="store_true")
    ap.add_argument("--fresh", action="store_true", help="each demo in a new process")
    args = ap.parse_args(argv)
    rows = []
    t0 = time.perf_counter()
    for seed in args.seeds:
        r = _fresh(seed, args.fault, args.rules) if args.fresh else run_demo(
            seed, None, quiet=True, fault=args.fault, pictures=False, rules=args.rules)
        rows.append(r)
        print(f"seed {seed:4d}  {'ok  ' if r['success'] else 'FAIL'}  wall {r['wall_seconds']:6.1f} s  "
              f"planning CPU {1000 * r['planning_cpu_seconds']:7.1f} ms  "
              f"regrasps {sum(r['regrasps'].values())}  replans {r['replans']}"
              + ("" if r["success"] else f"  ({r['failure']})"), flush=True)
    warm = rows if args.fresh else (rows[1:] or rows)
    cpu = [1000 * r["planning_cpu_seconds"] for r in warm]
    wall = [r["wall_seconds"] for r in warm]
    table = [
        ("runs", f"{len(rows)}", ""),
        ("successes", f"{sum(r['success'] for r in rows)}", ""),
        ("first run wall s (cold start)", f"{rows[0]['wall_seconds']:.1f}", ""),
        (f"planning CPU ms, {'fresh process' if args.fresh else 'warm'} (median / max)",
         f"{statistics.median(cpu):.1f} / {max(cpu):.1f}", "< 200"),
        (f"demo wall s, {'fresh process' if args.fresh else 'warm'} (median / max)", f"{statistics.median(wall):.1f} / {max(wall):.1f}",
         "< 60"),
        ("total s", f"{time.perf_counter() - t0:.1f}", ""),
    ]
    if args.markdown:
        print("| measure | value | target |\n|---|---|---|")
        for k, v, t in table:
            print(f"| {k} | {v} | {t} |")
    else:
        for k, v, t in table:
            print(f"{k:<40} {v:>16}  {t}")
    return 0


def _fresh(seed: int, fault: str | None, rules: Path | None = None) -> dict:
    """Run one demo as `iras demo` does, in a new process; return its report."""
    import json
    import subprocess
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        cmd = [sys.executable, "-c", "import sys; from iras.cli import main; sys.exit(main())",
               "demo", "--seed", str(seed), "--out", tmp, "--no-pictures"]
        if fault:
            cmd += ["--fault", fault]
        if rules is not None:
            cmd += ["--rules", str(rules)]
        t0 = time.perf_counter()
        subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
        r = json.loads((Path(tmp) / "report.json").read_text())
        r["process_seconds"] = time.perf_counter() - t0
        return r


if __name__ == "__main__":
    sys.exit(main())
