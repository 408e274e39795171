"""`iras batch`: run many seeded demos in parallel processes and summarise them.

The work goes through a Pool-like object with `imap_unordered`, so a user who outgrows one
machine can hand it to Ray (`--ray auto|local|ADDRESS`, the optional `ray` extra) without code
changes: `ray.util.multiprocessing.Pool` has the same interface as `multiprocessing.Pool`.

Resumable (iras.execution.resume): with `--out DIR`, a seed whose report there is complete and
was made with the same code, rules, kb and settings is not run again (`--force` reruns it), and
summary.json is rewritten atomically after every seed, so an interrupted batch leaves a summary
of the seeds done so far and names the pending ones. A folder of another experiment (other
settings) is refused.
"""

from __future__ import annotations

import argparse
import multiprocessing
import statistics
import sys
import time
from collections import Counter
from pathlib import Path
from typing import Any

from iras import cliargs
from iras.errors import IrasError
from iras.execution import resume

SUMMARY_FORMAT = "iras-batch/1"
NEAR_MM = 5.0        # a throw whose parts rest this close (the simulator's truth) is "touching"


def parse_seeds(spec: str) -> list[int]:
    """Parse '1-100', '5', or '1-10,20,30-32' into a sorted list of seeds (see cliargs.seeds)."""
    try:
        return cliargs.seeds(spec)
    except argparse.ArgumentTypeError as exc:
        raise IrasError(f"bad seeds '{spec}': {exc}") from None


def _run_one(job: tuple[int, str | None, dict]) -> dict[str, Any]:
    seed, out, options = job
    from iras.execution.demo import run_demo

    t0 = time.perf_counter()
    try:
        report = run_demo(seed, out_dir=Path(out) / f"seed_{seed:04d}" if out else None,
                          quiet=True, **options)
    except Exception as exc:  # noqa: BLE001 - a crashed run is a failure, never a lost batch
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
        **touching_summary(reports),
        **_motion_summary(reports),
        **uncertainty_summary(reports),
    }


def _motion_summary(reports: list[dict[str, Any]]) -> dict[str, Any]:
    from iras.motion.tally import motion_summary  # straight/planned/refused, planning times

    return motion_summary(reports)


def touching_summary(reports: list[dict[str, Any]]) -> dict[str, Any]:
    """Return the touching parts' figures: runs where vision saw touching parts, runs that
    needed a separation, the pushes, their success and the gaps vision measured after them."""
    seps = [s for r in reports for s in (r.get("separations") or [])]
    gaps = [float(s["gap_mm"]) for s in seps if s.get("gap_mm") is not None]
    thrown = [(r.get("throw") or {}).get("gap_mm") for r in reports]
    return {
        "near_throws": sum(g is not None and g <= NEAR_MM for g in thrown),
        "touching_runs": sum(bool(r.get("touching")) for r in reports),
        "separation_runs": sum(bool(r.get("separations")) for r in reports),
        "separations": len(seps),
        "separations_apart": sum(bool(s.get("apart")) for s in seps),
        "separation_gap_mm": {"min": min(gaps, default=0.0),
                              "mean": statistics.fmean(gaps) if gaps else 0.0},
    }


def run_checks(r: dict[str, Any]) -> dict[str, Any]:
    """One run's checks: the verdicts by condition, the remedies' verdicts, whether a check
    predicted a failure (failed, and no remedy of it passed) and whether the run failed."""
    checks = r.get("uncertainty") or []
    rems = r.get("remedies") or []
    verdicts: dict[str, list[str]] = {}
    for c in checks:
        verdicts.setdefault(c.get("condition") or "?", []).append(c.get("verdict"))
    cleared = Counter((m.get("action"), m.get("condition")) for m in rems
                      if m.get("verdict") == "pass")
    unremedied = 0
    for c in checks:
        if c.get("verdict") != "fail":
            continue
        key = (c.get("action"), c.get("condition"))
        if cleared[key]:
            cleared[key] -= 1
        else:
            unremedied += 1
    return {"seed": r.get("seed"), "verdicts": verdicts,
            "remedies": [f"{m.get('remedy')}:{m.get('verdict')}" for m in rems],
            "check_failed": any(c.get("verdict") == "fail" for c in checks),
            "predicted_failure": unremedied > 0, "failed": not r.get("success")}


def uncertainty_summary(reports: list[dict[str, Any]]) -> dict[str, Any]:
    """Return the checks' figures: per run (run_checks), and predicted against observed
    failure over the batch (a check failed / passed x the run failed / succeeded), both for
    the checks as evaluated and after the remedies."""
    runs = [run_checks(r) for r in reports if r.get("uncertainty") is not None]

    def table(key: str) -> dict[str, int]:
        return {f"{'fail' if p else 'pass'}_{'failed' if f else 'ok'}":
                sum(x[key] == p and x["failed"] == f for x in runs)
                for p in (True, False) for f in (True, False)}

    rems = Counter(m for x in runs for m in x["remedies"])
    return {"uncertainty_runs": runs, "predicted_vs_observed": table("check_failed"),
            "predicted_vs_observed_after_remedies": table("predicted_failure"),
            "remedies": dict(sorted(rems.items()))}


def _cause(failure: Any) -> str:
    if not failure:
        return "unknown"
    text = str(failure)
    return text.split(":", 1)[0].strip() or "unknown"


def format_summary(s: dict[str, Any]) -> str:
    rows = [
        ("runs", f"{s['runs']}" + (f" ({s['reused']} reused from --out)" if s.get("reused")
                                   else "")),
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
    if s.get("touching_runs") or s.get("separations"):
        rows += [(f"throws within {NEAR_MM:.0f} mm (truth)", f"{s['near_throws']}"),
                 ("runs with touching parts", f"{s['touching_runs']}"),
                 ("runs with separations", f"{s['separation_runs']}"),
                 ("separations (apart after)",
                  f"{s['separations']} ({s['separations_apart']})"),
                 ("gap after a push mm (min/mean)",
                  f"{s['separation_gap_mm']['min']:.1f} / {s['separation_gap_mm']['mean']:.1f}")]
    if s.get("uncertainty_runs"):
        for key, what in (("predicted_vs_observed", "checks"),
                          ("predicted_vs_observed_after_remedies", "after remedies")):
            t = s[key]
            rows.append((f"{what}: fail & run failed / fail & ok",
                         f"{t['fail_failed']} / {t['fail_ok']}"))
            rows.append((f"{what}: pass & run failed / pass & ok",
                         f"{t['pass_failed']} / {t['pass_ok']}"))
        for name, count in s["remedies"].items():
            rows.append((f"remedies: {name}", str(count)))
    from iras.motion.tally import summary_rows

    rows += summary_rows(s)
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


def ray_available() -> bool:
    """Return whether the optional `ray` extra is installed."""
    import importlib.util

    return importlib.util.find_spec("ray") is not None


def ray_address_problem(address: str, timeout: float = 3.0) -> str | None:
    """Return why `--ray ADDRESS` cannot work (None: auto, local, or a port that answers).

    ray.init on an address where nothing listens waits for minutes; a TCP probe says at once."""
    import socket

    if address in ("auto", "local"):
        return None
    hostport = address.removeprefix("ray://")
    host, sep, port = hostport.rpartition(":")
    if not sep or not host or not port.isdigit() or not 0 < int(port) < 65536:
        return f"expected auto, local, HOST:PORT or ray://HOST:PORT, got {address!r}"
    try:
        with socket.create_connection((host, int(port)), timeout=timeout):
            return None
    except OSError as exc:
        return f"no Ray cluster answers at {hostport} ({exc.strerror or type(exc).__name__})"


def _ray_pool(workers: int, address: str):
    """Return a Ray Pool of `workers` processes and whether this call started Ray.

    'local' starts a local Ray instance with `workers` CPUs; 'auto' joins the running cluster
    of this machine (`ray start --head`), else starts a local one; any other ADDRESS joins that
    cluster (ray.init(address=ADDRESS))."""
    try:
        import ray
        from ray.util.multiprocessing import Pool as RayPool
    except ImportError:
        raise IrasError("--ray needs the optional extra: pip install 'iras[ray]'") from None
    import logging

    def start_local() -> None:
        ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False,
                 logging_level=logging.WARNING)

    started = False
    if not ray.is_initialized():
        if address == "local":
            start_local()
        elif address == "auto":
            try:
                ray.init(address="auto", log_to_driver=False, logging_level=logging.WARNING)
            except ConnectionError:        # no cluster running here: start a local one
                start_local()
        else:
            try:
                ray.init(address=address, log_to_driver=False, logging_level=logging.WARNING)
            except ConnectionError as exc:
                raise IrasError(f"--ray {address}: cannot join that Ray cluster ({exc})") from None
        started = True
    return RayPool(processes=workers), started


def _pool(workers: int, ray_address: str | None):
    """Return (pool, whether Ray was started for it)."""
    if ray_address:
        return _ray_pool(workers, ray_address)
    ctx = multiprocessing.get_context("spawn")  # pybullet clients do not survive fork well
    return ctx.Pool(processes=workers), False


def run_settings(out: Path | None, options: dict) -> dict[str, Any]:
    """Return the settings record of a batch's runs (as each report's provenance holds it)."""
    from iras.kb.faults import demo_goal

    return resume.settings(options.get("goal") or demo_goal(), options.get("rules"),
                           options.get("fault"), bool(options.get("pictures", True))
                           and out is not None, obstacles=options.get("obstacles") or 0,
                           touching=bool(options.get("touching")),
                           uncertainty=options.get("uncertainty", "on"),
                           planner=options.get("planner", "rrtconnect"),
                           sensing=options.get("sensing"))


def run_batch(seeds: list[int], workers: int = 2, out: Path | None = None,
              ray_address: str | None = None, options: dict | None = None,
              progress: bool = True, force: bool = False) -> tuple[list[dict], dict]:
    """Run a demo per seed in parallel (reusing complete reports in `out`, unless `force`);
    return the reports (by seed) and the summary, which is written to out/summary.json
    atomically after every seed."""
    options = dict(options or {})
    if options.get("fault"):
        from iras.kb.faults import resolve_fault

        resolve_fault(options["fault"])        # a bad fault: one error now, not a crash per seed
    current = resume.provenance(run_settings(out, options))
    if out is not None and not force:
        why = resume.foreign_settings(out, current["settings"])
        if why:
            raise IrasError(f"{why}; use --force to rerun into it, or another folder")
    done: dict[int, dict] = {}
    if out is not None and not force:
        for s in seeds:
            rep = resume.complete_report(out / f"seed_{s:04d}" / "report.json", s, current)
            if rep is not None:
                done[s] = rep
    reused = sorted(done)
    pending = [s for s in seeds if s not in done]
    jobs = [(s, str(out) if out else None, options) for s in pending]
    workers = max(1, min(workers, len(jobs)))          # never more processes than runs
    header = {"format": SUMMARY_FORMAT, "provenance": current, "seeds": list(seeds),
              "reused": reused, "workers": workers, "ray": ray_address}
    t0 = time.perf_counter()

    def record(rep: dict | None) -> None:
        if rep is not None:
            done[rep["seed"]] = rep
        if out is not None:
            _write_summary(out, header, seeds, done)
        if progress and rep is not None:
            new = len(done) - len(reused)
            _progress(new, len(jobs), sum(bool(r.get("success")) for r in done.values()), t0)

    record(None)
    if jobs and workers <= 1 and not ray_address:
        for job in jobs:
            record(_run_one(job))
    elif jobs:
        import contextlib

        pool, started = _pool(workers, ray_address)
        try:
            with contextlib.closing(pool):
                for rep in pool.imap_unordered(_run_one, jobs):
                    record(rep)
        finally:
            pool.terminate()
            if started:
                import ray

                ray.shutdown()
    reports = [done[s] for s in seeds]
    summary = summarise(reports)
    summary["reused"] = len(reused)
    return reports, summary


def _write_summary(out: Path, header: dict, seeds: list[int], done: dict[int, dict]) -> None:
    """Write out/summary.json (atomically): the runs done so far and the pending seeds."""
    reports = [done[s] for s in seeds if s in done]
    pending = [s for s in seeds if s not in done]
    batch = {**header, "complete": not pending, "pending": pending}
    resume.write_json_atomic(out / "summary.json",
                             {"batch": batch, "summary": summarise(reports), "runs": reports})


def main(argv: list[str]) -> int:
    from iras.execution.demo import obstacle_count

    ap = cliargs.Parser(prog="iras batch", description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=cliargs.seeds, default="1-10",
                    help=f"seed range, e.g. 1-100 or 1-5,9 (at most {cliargs.MAX_SEEDS} seeds)")
    ap.add_argument("--workers", type=cliargs.workers, default=min(2, cliargs.cores()),
                    help="parallel runs, 1..the CPUs here (never more than the seeds to run)")
    ap.add_argument("--out", type=Path, default=None,
                    help="folder for per-seed reports and summary.json (resumed if it has them)")
    ap.add_argument("--force", action="store_true",
                    help="rerun every seed, even one with a complete report in --out")
    ap.add_argument("--ray", dest="ray_address", default=None, metavar="ADDRESS",
                    help="run the seeds on Ray: auto (join this machine's cluster or start one), "
                         "local (start one), or a cluster address")
    ap.add_argument("--fault", type=cliargs.fault, default=None,
                    help="inject a fault in every run (see iras demo)")
    cliargs.touching_option(ap)
    cliargs.run_options(ap)
    cliargs.sensing_option(ap)
    cliargs.uncertainty_option(ap)
    cliargs.planner_option(ap)
    ap.add_argument("--no-pictures", action="store_true", help="skip snapshots and GIFs")
    ap.add_argument("--obstacles", type=obstacle_count, default=0, metavar="N",
                    help="place N seeded random obstacles on the table in every run")
    cliargs.use_kb_first(ap, argv)
    args = ap.parse_args(argv)
    if args.ray_address is not None:
        if not ray_available():
            cliargs.refuse(ap, "--ray", "needs the optional extra: pip install 'iras[ray]'")
        why = ray_address_problem(args.ray_address)
        if why:
            cliargs.refuse(ap, "--ray", why)
    options = {"fault": args.fault, "pictures": not args.no_pictures and args.out is not None,
               "rules": args.rules, "goal": args.goal, "kb": args.kb}
    if args.touching:
        options["touching"] = True
    if args.obstacles:
        options["obstacles"] = args.obstacles
    if args.sensing is not None:
        options["sensing"] = args.sensing
    options["uncertainty"] = args.uncertainty
    if args.planner != "rrtconnect":
        options["planner"] = args.planner
    if args.out is not None:
        cliargs.out_folder(ap, "--out", args.out)
        if not args.force:
            why = resume.foreign_settings(args.out, run_settings(args.out, options))
            if why:
                cliargs.refuse(ap, "--out", f"{why}; --force reruns into it")
    reports, summary = run_batch(args.seeds, args.workers, args.out, args.ray_address, options,
                                 force=args.force)
    print(format_summary(summary))
    for r in reports:
        if not r.get("success"):
            print(f"  seed {r['seed']}: {r.get('failure')}")
    if args.out:
        print(f"summary written to {args.out / 'summary.json'}")
    return 0 if summary["successes"] == summary["runs"] else 1
