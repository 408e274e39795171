"""`iras cell`: look at the simulated cell. `iras cell throw --seed N [--touching] [--json]
[--png FILE]`."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from iras import cliargs


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="iras cell", description="the simulated work cell")
    sub = ap.add_subparsers(dest="cmd", required=True)
    t = sub.add_parser("throw", help="throw the parts and print their settled poses")
    t.add_argument("--seed", type=cliargs.seed, required=True)
    t.add_argument("--json", action="store_true", help="print a JSON list")
    t.add_argument("--png", metavar="FILE", help="write the overhead image")
    cliargs.touching_option(t)
    cliargs.sensing_option(t)
    return ap


def main(argv: list[str] | None = None) -> int:
    """Run `iras cell`; return the exit status."""
    ap = _parser()
    try:
        args = ap.parse_args(argv)
        if args.png:
            cliargs.out_file(ap, "--png", Path(args.png))
    except SystemExit as exc:
        return int(exc.code or 0)
    from iras.cell import Cell, noise
    from iras.cell.scoring import scene_report
    from iras.cell.throw import ThrowError
    from iras.kb import sensing
    with Cell() as cell:
        noise.install(cell, sensing.level(args.sensing), args.seed)   # the --png image's errors
        try:
            res = cell.throw(args.seed, touching=args.touching)
        except ThrowError as exc:
            print(f"iras cell: {exc}", file=sys.stderr)
            return 1
        report = scene_report(cell)
        if args.png:
            from iras.cell.pictures import write_png
            from iras.cell.sensors import overhead_image
            write_png(args.png, overhead_image(cell))
    if args.json:
        print(json.dumps([{k: r[k] for k in ("part", "position", "quaternion", "stable_class")}
                          for r in report]))
    else:
        print(f"seed {args.seed}: settled after {res.steps} steps ({res.attempts} throw(s)"
              + (", dropped near one point (--touching))" if args.touching else ")")
              + f"; the parts {1000 * res.gap:.1f} mm apart")
        for r in report:
            x, y, z = r["position"]
            qx, qy, qz, qw = r["quaternion"]
            print(f"  {r['part']:<6} {r['stable_class']:<9} at ({x:.4f}, {y:.4f}, {z:.4f}) m"
                  f"  quat ({qx:.4f}, {qy:.4f}, {qz:.4f}, {qw:.4f})  tilt {r['tilt_deg']:.2f} deg")
    return 0
