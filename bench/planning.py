"""Planning-time benchmark of the task planner (standalone: python bench/planning.py).

Reports, each the median of --repeat runs (no plan cache):
  start-up      engine + geometry predicates + rule files, once per process (separately)
  warm-up       the first peg-in-hole plan (lazy geometry: grasp sets, the fixture solve)
  peg_in_hole   the Sec. VII plan (target: under 50 ms)
  chain n       the n-part chain assembly, n = 2, 4, 6, 8, 10 (target: n = 10 under 0.5 s)
  clamp n       n peg-in-hole insertions sharing one clamp, n = 2, 4, 6, 8, 10
with the growth rate (the slope of log time against log n) of each family, and
  unreachable   goals no action can establish (chain n with part n+1 absent): the time to the
                relaxed-reachability answer (target < 1 s), and that analysis's share of a
                solvable plan (chain 10, clamp 10, peg_in_hole)

    python bench/planning.py [--section rules|unreachable|all]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


def _median_time(fn, repeat: int) -> tuple[float, object]:
    times, out = [], None
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times), out


def _slope(ns: list[int], ts: list[float]) -> float | None:
    pts = [(math.log(n), math.log(t)) for n, t in zip(ns, ts) if t and t > 0]
    if len(pts) < 2:
        return None
    mx = sum(x for x, _ in pts) / len(pts)
    my = sum(y for _, y in pts) / len(pts)
    den = sum((x - mx) ** 2 for x, _ in pts)
    return sum((x - mx) * (y - my) for x, y in pts) / den if den else None


def run(repeat: int, sizes: list[int], time_limit: float) -> dict:
    from iras.planning.api import context, plan_assembly, plan_problem
    from iras.planning.errors import PlanningError
    from iras.planning.examples import chain_problem, example_rules, shared_fixture_problem
    from iras.planning.planner import Limits

    res: dict = {"load_average": os.getloadavg()[0], "cpus": os.cpu_count()}
    t = time.perf_counter()
    context()
    res["startup_seconds"] = time.perf_counter() - t
    t = time.perf_counter()
    plan_assembly("peg_in_hole", cache=False)
    res["warmup_seconds"] = time.perf_counter() - t
    wall, plan = _median_time(lambda: plan_assembly("peg_in_hole", cache=False), repeat)
    res["peg_in_hole"] = {"wall_seconds": wall, "planning_seconds": plan.planning_seconds,
                          "actions": len(plan.actions), "nodes": plan.stats.get("nodes")}
    rules = example_rules("assembly")
    limits = Limits(max_seconds=time_limit)
    for fam, make in (("chain", chain_problem), ("clamp", shared_fixture_problem)):
        rows = []
        for n in sizes:
            try:
                wall, plan = _median_time(lambda m=make, k=n: plan_problem(rules, m(k), None, limits),
                                          repeat)
                rows.append({"n": n, "seconds": wall, "actions": len(plan.actions),
                             "nodes": plan.stats.get("nodes")})
            except PlanningError as exc:
                rows.append({"n": n, "seconds": None, "error": str(exc)})
        ok = [r for r in rows if r["seconds"]]
        res[fam] = {"rows": rows, "growth_exponent": _slope([r["n"] for r in ok],
                                                            [r["seconds"] for r in ok])}
    return res


def unreachable(repeat: int, sizes: list[int]) -> dict:
    """Time the answer for chain goals naming an absent part, and the relaxed analysis alone."""
    from iras.logic.terms import Struct, mklist
    from iras.planning.api import plan_problem
    from iras.planning.errors import PlanningError
    from iras.planning.examples import chain_problem, example_rules, shared_fixture_problem
    from iras.planning.planner import Problem
    from iras.planning.relaxed import reachability

    rules = example_rules("assembly")
    rows = []
    for n in sizes:
        base = chain_problem(n)
        goal = Struct("mated", (f"p{n + 1}", "p1"))
        prob = Problem(f"absent{n}", base.goals + (goal,), base.init, mklist([goal]))

        def answer(p=prob) -> str:
            try:
                plan_problem(rules, p)
            except PlanningError as exc:
                return exc.reason or str(exc)
            return "planned?!"

        wall, why = _median_time(answer, repeat)
        rows.append({"n": n, "seconds": wall, "answer": why})
    share = []
    for name, prob in (("chain 10", chain_problem(10)), ("clamp 10", shared_fixture_problem(10))):
        t, r = _median_time(lambda p=prob: reachability(rules, p), repeat)
        share.append({"problem": name, "relaxed_seconds": t, "facts": r.facts})
    return {"rows": rows, "solvable": share}


def unreachable_table(res: dict) -> str:
    out = ["  unreachable goal mated(p<n+1>, p1) with chain n (part n+1 absent; target < 1 s):",
           "          n   seconds  answer"]
    for r in res["rows"]:
        out.append(f"        {r['n']:>3}  {r['seconds']:8.3f}  {r['answer']}")
    for r in res["solvable"]:
        out.append(f"  relaxed reachability alone, {r['problem']}: "
                   f"{r['relaxed_seconds'] * 1000:.1f} ms ({r['facts']} facts)")
    return "\n".join(out)


def table(res: dict) -> str:
    out = [(f"task planner benchmark (load average {res['load_average']:.1f} on "
           f"{res['cpus']} CPUs)"),
           f"  start-up (engine, geometry, rules): {res['startup_seconds']:.2f} s",
           f"  first plan (geometry warm-up):      {res['warmup_seconds'] * 1000:.0f} ms",
           (f"  peg_in_hole: {res['peg_in_hole']['planning_seconds'] * 1000:.1f} ms planning, "
           f"{res['peg_in_hole']['wall_seconds'] * 1000:.1f} ms wall "
           f"({res['peg_in_hole']['actions']} actions, {res['peg_in_hole']['nodes']} nodes; "
           f"target < 50 ms)")]
    for fam in ("chain", "clamp"):
        out.append(f"  {fam}:   n  actions  nodes   seconds")
        for r in res[fam]["rows"]:
            if r["seconds"] is None:
                out.append(f"        {r['n']:>3}  -- {r['error']}")
            else:
                out.append(f"        {r['n']:>3}  {r['actions']:>7}  {r['nodes']:>5}  "
                           f"{r['seconds']:8.3f}")
        g = res[fam]["growth_exponent"]
        out.append(f"        growth: time ~ n^{g:.2f}" if g is not None else "        growth: n/a")
    return "\n".join(out)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--sizes", default="2,4,6,8,10")
    ap.add_argument("--time-limit", type=float, default=20.0)
    ap.add_argument("--json", metavar="FILE")
    ap.add_argument("--section", choices=("rules", "unreachable", "all"), default="all")
    args = ap.parse_args(argv)
    sizes = [int(x) for x in args.sizes.split(",")]
    res: dict = {}
    if args.section in ("rules", "all"):
        res = run(args.repeat, sizes, args.time_limit)
        print(table(res))
    if args.section in ("unreachable", "all"):
        res["unreachable"] = unreachable(args.repeat, sizes)
        print(unreachable_table(res["unreachable"]))
    if args.json:
        Path(args.json).write_text(json.dumps(res, indent=2), encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
