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

  pddl          iras (plan --pddl) vs pyperplan (GBFS + hFF, installed in its own venv, never
                a dependency: python3 -m venv /tmp/h6/pp && /tmp/h6/pp/bin/pip install
                pyperplan; PYPERPLAN=path/to/pyperplan) on bench/pddl/ (written by
                bench/pddl/generate.py): blocksworld 4-10 blocks, gripper 2-10 balls, chain
                assembly 2-10 parts; seconds and plan length side by side

    python bench/planning.py [--section rules|unreachable|pddl|all] [--markdown]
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


PYPERPLAN = os.environ.get("PYPERPLAN", "/tmp/h6/pp/bin/pyperplan")


def _pyperplan(domain: Path, problem: Path, time_limit: float) -> dict:
    """Run pyperplan (GBFS + hFF) in its own environment on a copy of the problem (it writes
    the plan beside it): wall seconds of the process, its search seconds, the plan length."""
    import re
    import shutil
    import subprocess
    import tempfile

    if not Path(PYPERPLAN).exists():
        return {"error": f"pyperplan not at {PYPERPLAN} (set PYPERPLAN)"}
    with tempfile.TemporaryDirectory() as tmp:
        prob = Path(tmp) / problem.name
        shutil.copy(problem, prob)
        t = time.perf_counter()
        try:
            r = subprocess.run([PYPERPLAN, "-s", "gbf", "-H", "hff", str(domain), str(prob)],
                               capture_output=True, text=True, timeout=time_limit, check=False)
        except subprocess.TimeoutExpired:
            return {"error": f"time limit {time_limit:g} s"}
        wall = time.perf_counter() - t
        soln = Path(str(prob) + ".soln")
        if r.returncode != 0:
            last = (r.stderr.strip().splitlines() or ["?"])[-1]
            return {"seconds": wall, "error": f"failed: {last[:60]}"}
        if not soln.exists():
            return {"seconds": wall, "error": "no solution"}
        steps = [ln for ln in soln.read_text().splitlines() if ln.startswith("(")]
        m = re.search(r"Search time: ([0-9.]+)", r.stderr + r.stdout)
        return {"seconds": wall, "search_seconds": float(m.group(1)) if m else None,
                "length": len(steps)}


def _iras_pddl(domain: Path, problem: Path, time_limit: float) -> dict:
    from iras.pddl.api import import_pddl, plan_pddl, simulate, steps_of
    from iras.planning.errors import PlanningError
    from iras.planning.planner import Limits

    t = time.perf_counter()
    try:
        plan, names = plan_pddl(domain, problem, Limits(max_seconds=time_limit))
    except PlanningError as exc:
        return {"seconds": time.perf_counter() - t, "error": exc.reason or str(exc)}
    wall = time.perf_counter() - t
    imp = import_pddl(domain, problem)
    bad = simulate(imp.domain, imp.problem, steps_of(plan, names))
    return {"seconds": wall, "length": len(plan.actions), "valid": bad is None,
            "invalid": bad}


def pddl(time_limit: float, families: list[str]) -> dict:
    """iras (plan --pddl, in process) vs pyperplan (GBFS + hFF, a process each) on the files
    of bench/pddl/: seconds and plan length side by side; every iras plan is simulated."""
    root = Path(__file__).resolve().parent / "pddl"
    out: dict = {}
    for fam in families:
        rows = []
        dom = root / fam / "domain.pddl"
        for prob in sorted((root / fam).glob("p*.pddl")):
            n = int(prob.stem[1:])
            rows.append({"n": n, "iras": _iras_pddl(dom, prob, time_limit),
                         "pyperplan": _pyperplan(dom, prob, time_limit)})
            print(f"  pddl {fam} {n}: done", file=sys.stderr, flush=True)
        out[fam] = rows
    return out


def _cell(r: dict) -> str:
    if "length" not in r:
        return f"{'--':>8}  {r.get('error', '?'):<22}"
    extra = "" if r.get("valid", True) else "  INVALID"
    return f"{r['seconds']:8.2f}  {r['length']:>6}{extra:<16}"


def pddl_table(res: dict) -> str:
    out = ["  PDDL: iras (plan --pddl) vs pyperplan (GBFS + hFF); seconds and plan length",
           "  family        n   iras s  length                 pyperplan s  length"]
    for fam, rows in res.items():
        for r in rows:
            out.append(f"  {fam:<12} {r['n']:>2}  {_cell(r['iras'])}  {_cell(r['pyperplan'])}")
    return "\n".join(out)


def pddl_markdown(res: dict) -> str:
    out = ["| domain | n | iras s | iras length | pyperplan s | pyperplan length |",
           "|---|---|---|---|---|---|"]
    for fam, rows in res.items():
        for r in rows:
            i, p = r["iras"], r["pyperplan"]
            fi = (f"{i['seconds']:.2f}", str(i["length"])) if "length" in i else (
                i.get("error", "?"), "-")
            fp = (f"{p['seconds']:.2f}", str(p["length"])) if "length" in p else (
                p.get("error", "?"), "-")
            out.append(f"| {fam} | {r['n']} | {fi[0]} | {fi[1]} | {fp[0]} | {fp[1]} |")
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
    ap.add_argument("--section", choices=("rules", "unreachable", "pddl", "all"),
                    default="all")
    ap.add_argument("--families", default="blocksworld,gripper,chain",
                    help="PDDL families of bench/pddl/ (section pddl)")
    ap.add_argument("--pddl-time-limit", type=float, default=60.0)
    ap.add_argument("--markdown", action="store_true", help="the PDDL table as markdown too")
    args = ap.parse_args(argv)
    sizes = [int(x) for x in args.sizes.split(",")]
    res: dict = {}
    if args.section in ("rules", "all"):
        res = run(args.repeat, sizes, args.time_limit)
        print(table(res))
    if args.section in ("unreachable", "all"):
        res["unreachable"] = unreachable(args.repeat, sizes)
        print(unreachable_table(res["unreachable"]))
    if args.section in ("pddl", "all"):
        res["pddl"] = pddl(args.pddl_time_limit, args.families.split(","))
        print(pddl_table(res["pddl"]))
        if args.markdown:
            print(pddl_markdown(res["pddl"]))
    if args.json:
        Path(args.json).write_text(json.dumps(res, indent=2), encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
