"""Benchmark of the vision module over seeded throws (standalone: `python bench/vision.py`).

For each seed the parts are thrown, then located as in a sensory request (overhead camera, then
the gripper camera above the part, moved by the execution monitor). Estimates are compared with
the simulator's true poses (iras.cell.truth; for this benchmark only). Prints a table and its
markdown version.

  python bench/vision.py [--n 200] [--start 0] [--jobs 2] [--eyes monitor|teleport] [--json FILE]

--eyes monitor (default) moves the camera with the execution monitor (collision-checked motion
under position control); teleport sets the arm's joints directly (the same camera poses, no
dynamics; about half the time on a busy machine).
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from multiprocessing import Pool
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

FLAT_TOL_DEG = 5.0      # as iras.cell.scoring: within this of a stable pose's contact normal


def run_seeds(job: tuple[list[int], str, str | None]) -> list[dict]:
    """Throw and locate every part for each seed; return one row per part.

    A seed whose throw or locate raises gives one error row (the run goes on); each seed's
    rows are appended to the `log` file as they come (JSON lines), so a stopped run keeps them.
    """
    from iras.cell import Cell
    from iras.cell.scoring import stable_class_detail
    from iras.cell.truth import contacts, true_pose
    from iras.execution.monitor import Monitor
    from iras.kb import get_kb
    from iras.vision.cli import locate_scene
    from iras.vision.locator import VisionLocator
    from iras.vision.rig import CellEyes

    seeds, eyes_kind, log = job
    kb = get_kb()
    locator = VisionLocator(kb)
    rows = []
    with Cell(kb) as cell:
        # the monitor moves the camera with collision-checked motions (it serves the Eyes calls)
        eyes = CellEyes(cell) if eyes_kind == "teleport" else Monitor(cell)
        for seed in seeds:
            try:
                cell.throw(seed)
                names = sorted(cell.parts)
                touching = {n: any(contacts(cell, n, o) > 0 for o in names if o != n)
                            for n in names}
                tilt = {n: stable_class_detail(kb, n, true_pose(cell, n))[1] for n in names}
                t0 = time.perf_counter()
                got = locate_scene(cell, locator, eyes=eyes)
                dt = (time.perf_counter() - t0) / max(len(got), 1)
            except Exception as exc:  # noqa: BLE001  (a benchmark row, not a crash)
                got, touching, tilt, dt = ([{"part": "*", "error": f"{type(exc).__name__}: {exc}"}],
                                           {}, {}, 0.0)
            for r in got:
                r.update({"seed": seed, "true_touching": touching.get(r["part"], False),
                          "true_tilt_deg": round(float(tilt.get(r["part"], 0.0)), 3),
                          "seconds": dt})
                rows.append(r)
            if log:
                with open(log, "a", encoding="utf-8") as fh:
                    for r in got:
                        fh.write(json.dumps(r, default=str) + "\n")
    return rows


def summarise(rows: list[dict]) -> dict:
    """Return the benchmark's figures."""
    errors = [r for r in rows if "error" in r]
    rows = [r for r in rows if "error" not in r]
    # resting on a rim or edge (more than the scoring module's 5 deg off a stable pose)
    unstable = [r for r in rows if not r["true_touching"] and r["true_tilt_deg"] > FLAT_TOL_DEG]
    clean = [r for r in rows if not r["true_touching"] and r["true_tilt_deg"] <= FLAT_TOL_DEG]
    found = [r for r in clean if r.get("found")]
    correct = [r for r in found if r["estimated_class"] == r["true_class"]]
    # the answers vision vouches for: not flagged touching (overlapping images are flagged)
    good = [r for r in correct if not r.get("touching")]
    flagged = [r for r in clean if r.get("touching")]
    pe = [r["position_error_mm"] for r in good]
    re = [r["rotation_error_deg"] for r in good]
    tt = [r for r in rows if r["true_touching"]]
    return {
        "throws": len({r["seed"] for r in rows} | {r["seed"] for r in errors}), "parts": len(rows),
        "non_touching": len(clean), "found": len(found), "class_correct": len(correct),
        "class_accuracy": len(correct) / max(len(clean), 1),
        "pos_median_mm": statistics.median(pe) if pe else float("nan"),
        "pos_max_mm": max(pe) if pe else float("nan"),
        "rot_median_deg": statistics.median(re) if re else float("nan"),
        "rot_max_deg": max(re) if re else float("nan"),
        "touching_true": len(tt), "touching_detected": sum(1 for r in tt if r.get("touching")),
        "false_touching": len(flagged),
        "flagged_pos_max_mm": max((r.get("position_error_mm", float("nan")) for r in flagged),
                                  default=float("nan")),
        "flagged_conf_max": max((r.get("confidence", 0.0) for r in flagged), default=0.0),
        "vouched": len(good),
        "seconds_per_locate": statistics.mean(r["seconds"] for r in rows) if rows else 0.0,
        "wrong": [(r["seed"], r["part"], r["true_class"], r["estimated_class"]) for r in clean
                  if r not in correct],
        "errors": [(r["seed"], r["error"]) for r in errors],
        "unstable": len(unstable),
        "unstable_flagged": sum(1 for r in unstable if r.get("touching") or not r.get("found")
                                or r.get("confidence", 0.0) < 0.5),
    }


def table(s: dict) -> tuple[str, str]:
    """Return the plain and the markdown table."""
    lines = [
        ("seeded throws", f"{s['throws']}"),
        ("parts located", (f"{s['parts']} ({s['non_touching']} not touching another part, "
                          f"in a stable pose)")),
        ("stable pose class correct (those)",
         f"{s['class_correct']}/{s['non_touching']} ({100 * s['class_accuracy']:.1f} %)"),
        ("position error median / max (not flagged touching)",
         f"{s['pos_median_mm']:.3f} / {s['pos_max_mm']:.3f} mm over {s['vouched']} parts"),
        ("rotation error median / max (mod symmetry)",
         f"{s['rot_median_deg']:.3f} / {s['rot_max_deg']:.3f} deg"),
        ("touching parts (truth) reported touching", f"{s['touching_detected']}/{s['touching_true']}"),
        ("not in contact but reported touching (overlapping images)",
         (f"{s['false_touching']} (confidence <= {s['flagged_conf_max']:.2f}, "
         f"worst position error {s['flagged_pos_max_mm']:.1f} mm)")),
        ("parts resting off a stable pose (tilt > 5 deg) flagged (confidence < 0.5)",
         f"{s['unstable_flagged']}/{s['unstable']}"),
        ("time per locate (overhead + gripper view)", f"{s['seconds_per_locate']:.2f} s"),
    ]
    w = max(len(a) for a, _ in lines)
    plain = "\n".join(f"{a:<{w}}  {b}" for a, b in lines)
    md = "| measure | value |\n|---|---|\n" + "\n".join(f"| {a} | {b} |" for a, b in lines)
    return plain, md


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="bench/vision.py")
    ap.add_argument("--n", type=int, default=200)
    ap.add_argument("--start", type=int, default=0)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--eyes", choices=("monitor", "teleport"), default="monitor")
    ap.add_argument("--json", metavar="FILE", help="write every row as JSON")
    ap.add_argument("--log", metavar="FILE", help="append each seed's rows as JSON lines")
    ap.add_argument("--summarise", metavar="LOG", help="only summarise an earlier --log file")
    args = ap.parse_args(argv)
    if args.summarise:
        rows = [json.loads(line) for line in Path(args.summarise).read_text().splitlines() if line]
        plain, md = table(summarise(rows))
        print(plain + "\n\n" + md)
        return 0
    seeds = list(range(args.start, args.start + args.n))
    chunks = [(seeds[i::args.jobs], args.eyes, args.log) for i in range(args.jobs)]
    t0 = time.perf_counter()
    if args.jobs > 1:
        with Pool(args.jobs) as pool:
            parts = pool.map(run_seeds, chunks)
    else:
        parts = [run_seeds(chunks[0])]
    rows = sorted((r for p in parts for r in p), key=lambda r: (r["seed"], r["part"]))
    s = summarise(rows)
    plain, md = table(s)
    print(f"vision benchmark: seeds {seeds[0]}..{seeds[-1]}, camera moves: {args.eyes} "
          f"({time.perf_counter() - t0:.0f} s wall)")
    print(plain)
    if s["wrong"]:
        print("misclassified or not found (seed, part, true, estimated):", s["wrong"])
    if s["errors"]:
        print("seeds that raised:", s["errors"])
    print()
    print(md)
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=1, default=str) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
