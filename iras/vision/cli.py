"""`iras vision`: calibrate the cameras, train the exemplars, locate thrown parts.

  iras vision calibrate                       two-plane calibration of both cameras
  iras vision train [--seed N] [--per-class K]  exemplars of every stable pose class
  iras vision locate --seed N [--json] [--out DIR]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any

from iras import cliargs


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="iras vision", description="the 2-D vision module")
    sub = ap.add_subparsers(dest="cmd", required=True)
    sub.add_parser("calibrate", help="calibrate both cameras from rendered dot patterns")
    t = sub.add_parser("train", help="render every stable pose class; store the exemplars")
    t.add_argument("--seed", type=cliargs.seed, default=0)
    t.add_argument("--per-class", type=cliargs.positive_int, default=6, dest="per_class")
    lo = sub.add_parser("locate", help="throw the parts and locate them")
    lo.add_argument("--seed", type=cliargs.seed, required=True)
    lo.add_argument("--json", action="store_true", help="one JSON object per part")
    lo.add_argument("--out", metavar="DIR", help="write annotated images here")
    return ap


def locate_scene(cell: Any, locator: Any, out_dir: Path | None = None,
                 eyes: Any = None) -> list[dict]:
    """Locate every part of a thrown scene; compare with the truth (for this report only)."""
    from iras.cell import scoring
    from iras.cell.truth import true_pose
    from iras.geometry.transforms import to_quat
    from iras.vision import annotate
    from iras.vision.located import VisionError
    from iras.vision.metrics import position_error_mm, rotation_error_deg
    from iras.vision.rig import serve

    eyes = _eyes(cell) if eyes is None else eyes
    rows = []
    for part in sorted(cell.parts):
        home(cell, eyes)
        T_true = true_pose(cell, part)
        true_cls = scoring.stable_class(cell.kb, part, T_true)
        row: dict[str, Any] = {"part": part, "true_class": true_cls}
        try:
            found = serve(locator.start(part), eyes)
        except VisionError as exc:
            row.update({"estimated_class": None, "found": False, "reason": str(exc),
                        "touching": None})
            rows.append(row)
            continue
        T = found.world_from_object
        sym = cell.kb.part(part).symmetry
        row.update({
            "estimated_class": found.stable_class or None,
            "estimated_position": [round(float(v), 6) for v in T[:3, 3]],
            "estimated_quaternion": [round(float(v), 6) for v in to_quat(T)],
            "position_error_mm": round(position_error_mm(T, T_true), 4),
            "rotation_error_deg": round(rotation_error_deg(sym, T[:3, :3], T_true[:3, :3]), 4),
            "touching": bool(found.touching), "confidence": found.confidence,
            "reason": found.reason, "found": True,
        })
        rows.append(row)
        if out_dir is not None:
            tr = locator.trace
            out_dir.mkdir(parents=True, exist_ok=True)
            if tr.overhead is not None:
                annotate.write(out_dir / f"{part}-overhead.png",
                               annotate.overhead_picture(tr.overhead, tr.blobs))
            if tr.gripper is not None:
                annotate.write(out_dir / f"{part}-gripper.png",
                               annotate.gripper_picture(tr.gripper, tr.observation, tr.recognition))
    home(cell, eyes)
    return rows


def _eyes(cell: Any) -> Any:
    """Return the rig adapter (teleported camera moves); pass other eyes to move otherwise."""
    from iras.vision.rig import CellEyes
    return CellEyes(cell)


def home(cell: Any, eyes: Any) -> None:
    """Take the arm out of the overhead camera's way."""
    from iras.vision.rig import CellEyes
    CellEyes(cell).go_home()


def main(argv: list[str] | None = None) -> int:
    """Run `iras vision`; return the exit status."""
    ap = _parser()
    try:
        args = ap.parse_args(argv)
        if getattr(args, "out", None):
            cliargs.out_folder(ap, "--out", Path(args.out))
    except SystemExit as exc:
        return int(exc.code or 0)
    from iras.cell import Cell
    from iras.errors import IrasError
    from iras.kb import get_kb
    from iras.vision import calibrate, calibration, train

    kb = get_kb()
    try:
        with Cell(kb) as cell:
            if args.cmd == "calibrate":
                t0 = time.perf_counter()
                cals, rep = calibrate.calibrate_cell(cell)
                path = calibration.save(cals)
                for cam, r in rep.items():
                    planes = ", ".join(f"{k}: {v['dots']} dots, rms {v['rms_mm']:.3f} mm"
                                       for k, v in r.items())
                    print(f"{cam}: {planes}")
                print(f"wrote {path} ({time.perf_counter() - t0:.1f} s)")
                return 0
            if args.cmd == "train":
                t0 = time.perf_counter()
                cals = calibration.load(kb)
                ex, counts = train.train(cell, cals, args.seed, args.per_class)
                path = train.save(ex, kb, args.seed, args.per_class, counts)
                for c in sorted(ex.means):
                    print(f"{c:<9} {counts.get(c, 0):3d} instances  fit {ex.fit_mm.get(c, 0):.2f} mm")
                print(f"wrote {path} ({time.perf_counter() - t0:.1f} s)")
                return 0
            from iras.cell.throw import ThrowError
            from iras.vision.locator import VisionLocator
            locator = VisionLocator(kb)
            try:
                cell.throw(args.seed)
            except ThrowError as exc:
                print(f"iras vision: {exc}", file=sys.stderr)
                return 1
            rows = locate_scene(cell, locator, Path(args.out) if args.out else None)
    except IrasError as exc:
        print(f"iras vision: {exc}", file=sys.stderr)
        return 2
    if args.json:
        keys = ("part", "estimated_class", "estimated_position", "estimated_quaternion",
                "true_class", "position_error_mm", "rotation_error_deg", "touching")
        for r in rows:
            print(json.dumps({k: r.get(k) for k in keys}))
    else:
        print(f"seed {args.seed}:")
        for r in rows:
            if not r["found"]:
                print(f"  {r['part']:<6} NOT FOUND: {r['reason']}  (true {r['true_class']})")
                continue
            x, y, z = r["estimated_position"]
            flag = "  TOUCHING" if r["touching"] else ""
            print(f"  {r['part']:<6} {r['estimated_class'] or '?':<9} (true {r['true_class']:<9}) at "
                  f"({x:.4f}, {y:.4f}, {z:.4f}) m  error {r['position_error_mm']:.3f} mm, "
                  f"{r['rotation_error_deg']:.3f} deg  conf {r['confidence']:.2f}{flag}")
            if r["reason"]:
                print(f"         {r['reason']}")
    return 0
