"""Vision accuracy per sensing level (issue 15): errors against the truth and the coverage of the
uncertainty vision reports (standalone: `python bench/vision_accuracy.py`).

For each level of kb/sensing.toml and each seed, the parts are thrown with that level's sensor
errors installed (iras.cell.noise, drawn from the seed) and located as a sensory request does
(overhead camera, then the gripper camera above the part; teleported camera moves). The
estimate is compared with the simulator's true pose (iras.cell.truth: this benchmark only).
A part is covered when its true x and y both lie within the reported position bound and its
rotation error within the reported angle bound. Parts vision flags as touching or could not
fit are counted apart (their bounds are infinite or not vouched for); vision's confidence
(from the exemplar distance) is reported, not used: nothing downstream gates on it. As in
bench/vision.py, the figures are over parts resting in a stable pose (within 5 deg of one, the
scoring module's tolerance) and touching no other part (the simulator's truth); the coverage is
also given over every vouched part, those included.

  python bench/vision_accuracy.py [--seeds 1-50] [--levels ideal,realistic,moderate,noisy]
                                  [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

FLAT_TOL_DEG = 5.0      # as iras.cell.scoring: within this of a stable pose's contact normal


def level_rows(level_name: str, seeds: list[int]) -> list[dict]:
    """Throw and locate every part for each seed at one level; one row per part."""
    from iras.cell import Cell, noise
    from iras.cell.scoring import stable_class_detail
    from iras.cell.truth import contacts, true_pose
    from iras.geometry.transforms import rotation_error_deg
    from iras.kb import get_kb, sensing
    from iras.vision.calibrate import level_calibration
    from iras.vision.located import VisionError
    from iras.vision.locator import VisionLocator
    from iras.vision.rig import CellEyes, serve

    kb = get_kb()
    lv = sensing.level(level_name)
    locator = (VisionLocator(kb) if lv.ideal else
               VisionLocator(kb, level_calibration(kb, lv), sensors=lv))
    rows = []
    with Cell(kb) as cell:
        eyes = CellEyes(cell)
        for seed in seeds:
            noise.install(cell, lv, seed)
            try:
                cell.throw(seed)
            except Exception as exc:  # noqa: BLE001  (a benchmark row, not a crash)
                rows.append({"level": level_name, "seed": seed, "error": str(exc)})
                continue
            names = sorted(cell.parts)
            for part in names:
                eyes.go_home()
                T_true = true_pose(cell, part)
                touching = any(contacts(cell, part, o) > 0 for o in names if o != part)
                tilt = float(stable_class_detail(kb, part, T_true)[1])
                row = {"level": level_name, "seed": seed, "part": part,
                       "clean": bool(not touching and tilt <= FLAT_TOL_DEG),
                       "true_tilt_deg": round(tilt, 3), "true_touching": touching}
                try:
                    found = serve(locator.start(part), eyes)
                except VisionError as exc:
                    row.update({"found": False, "reason": str(exc)})
                    rows.append(row)
                    continue
                d = (found.world_from_object[:3, 3] - T_true[:3, 3]) * 1000.0
                rot = rotation_error_deg(kb.part(part).symmetry, found.world_from_object, T_true)
                b_mm, a_deg = found.position_bound * 1000.0, math.degrees(found.angle_bound)
                row.update({
                    "found": True, "touching": bool(found.touching),
                    "vouched": bool(not found.touching and math.isfinite(found.position_bound)),
                    "pos_mm": float(math.sqrt(float(d @ d))),
                    "dx_mm": float(d[0]), "dy_mm": float(d[1]), "rot_deg": float(rot),
                    "bound_mm": b_mm, "sigma_mm": found.position_sigma * 1000.0,
                    "angle_bound_deg": a_deg,
                    "covered": bool(abs(d[0]) <= b_mm and abs(d[1]) <= b_mm and rot <= a_deg)})
                rows.append(row)
    return rows


def summarise(rows: list[dict]) -> dict:
    """Return one level's figures over the vouched parts resting clean (stable, apart)."""
    every = [r for r in rows if r.get("vouched")]
    good = [r for r in every if r.get("clean")]
    pe = [r["pos_mm"] for r in good]
    re = [r["rot_deg"] for r in good]
    return {
        "parts": sum(1 for r in rows if "part" in r),
        "clean": sum(1 for r in rows if r.get("clean")), "vouched": len(good),
        "not_found": sum(1 for r in rows if r.get("found") is False),
        "flagged": sum(1 for r in rows if r.get("found") and not r.get("vouched")),
        "pos_median_mm": statistics.median(pe) if pe else math.nan,
        "pos_max_mm": max(pe) if pe else math.nan,
        "rot_median_deg": statistics.median(re) if re else math.nan,
        "rot_max_deg": max(re) if re else math.nan,
        "bound_median_mm": statistics.median(r["bound_mm"] for r in good) if good else math.nan,
        "angle_bound_median_deg": (statistics.median(r["angle_bound_deg"] for r in good)
                                   if good else math.nan),
        "covered": sum(r["covered"] for r in good),
        "coverage": sum(r["covered"] for r in good) / max(len(good), 1),
        "covered_all": sum(r["covered"] for r in every), "vouched_all": len(every),
        "uncovered": [(r["seed"], r["part"], r.get("clean"), round(r["dx_mm"], 3), round(r["dy_mm"], 3),
                       round(r["rot_deg"], 3), round(r["bound_mm"], 3),
                       round(r["angle_bound_deg"], 3)) for r in every if not r["covered"]],
    }


def markdown(summary: dict[str, dict]) -> str:
    """Return the table (one row per level)."""
    out = [("| level | parts: clean (vouched) | position median / max mm | rotation median / max "
            "deg | reported bound median mm / deg | covered | covered, every vouched part |"),
           "|---|---|---|---|---|---|---|"]
    for name, s in summary.items():
        out.append(f"| {name} | {s['parts']}: {s['clean']} ({s['vouched']}) | {s['pos_median_mm']:.3f} / "
                   f"{s['pos_max_mm']:.3f} | {s['rot_median_deg']:.3f} / {s['rot_max_deg']:.3f} | "
                   f"{s['bound_median_mm']:.3f} / {s['angle_bound_median_deg']:.3f} | "
                   f"{s['covered']}/{s['vouched']} ({100 * s['coverage']:.1f} %) | "
                   f"{s['covered_all']}/{s['vouched_all']} |")
    return "\n".join(out)


def main(argv: list[str] | None = None) -> int:
    from iras import cliargs
    from iras.kb import sensing

    ap = argparse.ArgumentParser(prog="bench/vision_accuracy.py", description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=cliargs.seeds, default="1-50")
    ap.add_argument("--levels", default=",".join(sensing.names()))
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args(argv)
    levels = [x for x in args.levels.split(",") if x]
    for name in levels:
        if name not in sensing.names():
            ap.error(f"unknown sensing level '{name}' (known: {', '.join(sensing.names())})")
    summary, all_rows = {}, []
    for name in levels:
        t0 = time.perf_counter()
        rows = level_rows(name, args.seeds)
        all_rows += rows
        summary[name] = summarise(rows)
        summary[name]["seconds"] = round(time.perf_counter() - t0, 1)
        print(f"{name}: {json.dumps({k: v for k, v in summary[name].items()}, default=str)}",
              flush=True)
    print(markdown(summary))
    if args.json:
        args.json.write_text(json.dumps({"summary": summary, "rows": all_rows}, indent=1,
                                        default=str) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
