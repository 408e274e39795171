"""`iras batch`: run many seeded demos in parallel processes and summarise them.

The work goes through a Pool-like object with `imap_unordered`, so a user who outgrows one
machine can hand it to Ray (`--ray ADDRESS`, the optional `ray` extra) without code changes:
`ray.util.multiprocessing.Pool` has the same interface as `multiprocessing.Pool`.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import statistics
import sys
import time
from collections import Counter
from pathlib import Path
from typing import Any

from iras.errors import IrasError


def parse_seeds(spec: str) -> list[int]:
    """Parse '1-100', '5', or '1-10,20,30-32' into a sorted list of seeds."""
    seeds: set[int] = set()
    for part in spec.split(","):
        part = part.strip()
        if not part:
            continue
        try:
            if "-" in part[1:]:
                a, b = part.split("-", 1) if not part.startswith("-") else (part, part)
                lo, hi = int(a), int(b)
                if hi < lo:
                    raise ValueError
                seeds.update(range(lo, hi + 1))
            else:
                seeds.add(int(part))
        except ValueError:
            raise IrasError(f"bad seed range '{part}' (expected A-B, N, or a comma list)") from None
    if not seeds:
        raise IrasError("no seeds given")
    return sorted(seeds)


def _run_one(job: tuple[int, str | None, dict]) -> dict[str, Any]:
    seed, out, options = job
    from iras.execution.demo import run_demo

    t0 = time.perf_counter()
    try:
        report = run_demo(seed, out_dir=Path(out) / f"seed_{seed:04d}" if out else None,
                          quiet=True, **options)
    except Exception as exc:  # a crashed run is a failure with a reason, never a lost batch
        report = {"seed": seed, "success": False, "failure": f"crash: {type(exc).__name__}: {exc}",
                  "regrasps": {}, "replans": 0, "planning_seconds": 0.0,
                  "execution_seconds": 0.0, "wall_seconds": time.perf_counter() - t0}
    return report


def summarise(reports: list[dict[str, Any]]) -> dict[str, Any]:
    """Return the summary: success rate, regrasp rate, times, failures by cause."""
    n = len(reports)
    ok = [r for r in reports if r.get("success")]
    regrasped = [r for r in reports if sum((r.get("regrasps") or {}).values()) > 0]
    causes = Counter(_cause(r.get("failure")) for r in reports if not r.get("success"))

    def stats(key: str) -> dict[str, float]:
        vals = [float(r.get(key) or 0.0) for r in reports]
        return {"mean": statistics.fmean(vals) if vals else 0.0, "max": max(vals, default=0.0)}

    return {
        "runs": n,
        "successes": len(ok),
        "success_rate": len(ok) / n if n else 0.0,
        "regrasp_runs": len(regrasped),
        "regrasp_rate": len(regrasped) / n if n else 0.0,
        "replans": sum(int(r.get("replans") or 0) for r in reports),
        "planning_seconds": stats("planning_seconds"),
        "planning_cpu_seconds": stats("planning_cpu_seconds"),
        "execution_seconds": stats("execution_seconds"),
        "wall_seconds": stats("wall_seconds"),
        "failures": dict(sorted(causes.items())),
        "failed_seeds": sorted(r["seed"] for r in reports if not r.get("success")),
    }


def _cause(failure: Any) -> str:
    if not failure:
        return "unknown"
    text = str(failure)
    return text.split(":", 1)[0].strip() or "unknown"


def format_summary(s: dict[str, Any]) -> str:
    rows = [
        ("runs", f"{s['runs']}"),
        ("success rate", f"{s['successes']}/{s['runs']} ({100 * s['success_rate']:.1f} %)"),
        ("runs with regrasps", f"{s['regrasp_runs']} ({100 * s['regrasp_rate']:.1f} %)"),
        ("replans", f"{s['replans']}"),
        ("planning s (mean/max)",
         f"{s['planning_seconds']['mean']:.3f} / {s['planning_seconds']['max']:.3f}"),
        ("planning CPU s (mean/max)",
         f"{s['planning_cpu_seconds']['mean']:.3f} / {s['planning_cpu_seconds']['max']:.3f}"),
        ("execution s (mean/max)",
         f"{s['execution_seconds']['mean']:.2f} / {s['execution_seconds']['max']:.2f}"),
        ("wall s (mean/max)", f"{s['wall_seconds']['mean']:.2f} / {s['wall_seconds']['max']:.2f}"),
    ]
    for cause, count in s["failures"].items():
        rows.append((f"failures: {cause}", str(count)))
    width = max(len(k) for k, _ in rows)
    return "\n".join(f"{k:<{width}}  {v}" for k, v in rows)


def _progress(done: int, total: int, ok: int, t0: float) -> None:
    if not sys.stderr.isatty():
        return
    bar = "#" * int(30 * done / total)
    rate = done / max(time.perf_counter() - t0, 1e-9)
    sys.stderr.write(f"\r[{bar:<30}] {done}/{total}  ok {ok}  {rate:.2f} runs/s")
    sys.stderr.flush()
    if done == total:
        sys.stderr.write("\n")


def _pool(workers: int, ray_address: str | None):
    if ray_address:
        try:
            import ray
            from ray.util.multiprocessing import Pool as RayPool
        except ImportError:
            raise IrasError("--ray needs the optional extra: pip install 'iras[ray]'") from None
        ray.init(address=ray_address)
        return RayPool()
    ctx = multiprocessing.get_context("spawn")  # pybullet clients do not survive fork well
    return ctx.Pool(processes=workers)


def run_batch(seeds: list[int], workers: int = 2, out: Path | None = None,
              ray_address: str | None = None, options: dict | None = None,
              progress: bool = True) -> tuple[list[dict], dict]:
    """Run a demo per seed in parallel; return the reports (by seed) and the summary."""
    jobs = [(s, str(out) if out else None, dict(options or {})) for s in seeds]
    reports: list[dict] = []
    t0 = time.perf_counter()
    if workers <= 1 and not ray_address:
        for job in jobs:
            reports.append(_run_one(job))
            if progress:
                _progress(len(reports), len(jobs), sum(r["success"] for r in reports), t0)
    else:
        with _pool(workers, ray_address) as pool:
            for rep in pool.imap_unordered(_run_one, jobs):
                reports.append(rep)
                if progress:
                    _progress(len(reports), len(jobs), sum(r["success"] for r in reports), t0)
    reports.sort(key=lambda r: r["seed"])
    return reports, summarise(reports)


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(prog="iras batch", description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="1-10", help="seed range, e.g. 1-100 or 1-5,9")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", type=Path, default=None, help="folder for per-seed reports")
    ap.add_argument("--ray", dest="ray_address", default=None, metavar="ADDRESS")
    ap.add_argument("--fault", default=None, help="inject a fault in every run (see iras demo)")
    ap.add_argument("--no-pictures", action="store_true", help="skip snapshots and GIFs")
    args = ap.parse_args(argv)
    seeds = parse_seeds(args.seeds)
    options = {"fault": args.fault, "pictures": not args.no_pictures and args.out is not None}
    reports, summary = run_batch(seeds, args.workers, args.out, args.ray_address, options)
    print(format_summary(summary))
    for r in reports:
        if not r.get("success"):
            print(f"  seed {r['seed']}: {r.get('failure')}")
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "summary.json").write_text(json.dumps(
            {"summary": summary, "runs": reports}, indent=2, default=str))
        print(f"summary written to {args.out / 'summary.json'}")
    return 0 if summary["successes"] == summary["runs"] else 1
