"""`python -m bench.engine_atoms`: atom <-> list conversions on one big atom (issue 19.7).

Each size runs in a fresh child process: the engine gets an atom of N characters (made in
Python), and one goal converts it round trip with atom_codes/2 and atom_chars/2, measures
atom_length/2, atom_concat/3 and sub_atom/5 on it, timing each step with statistics(cputime)
inside the goal. The table gives the CPU seconds per step and the child's peak RSS; with
`swipl` on PATH the same goal runs in SWI-Prolog beside it (`--no-swi` to skip). The goal
holds two lists of N cells at once, so it runs with the stack_limit lifted; a second child
runs the atom_codes round trip alone under the default stack_limit (1 GB) and says whether
it fits: a cell here is two Python objects, 112 bytes of RSS (counted so by the limit:
machine.CELL_OBJECT_BYTES), against 24 in SWI-Prolog, so 8,800,000 codes fit and 10^7 do not.
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys

STEPS = ["atom_codes(+A,-L)", "atom_codes(-A,+L)", "atom_chars(+A,-C)", "atom_chars(-A,+C)",
         "atom_length", "atom_concat(A,A,_)", "atom_concat(-X,z,+A)", "sub_atom(A,_,10,0,_)"]

GOAL = """
    statistics(cputime, T0), atom_codes(A, L), statistics(cputime, T1),
    atom_codes(A1, L), statistics(cputime, T2), atom_chars(A, C), statistics(cputime, T3),
    atom_chars(A2, C), statistics(cputime, T4), atom_length(A, N), statistics(cputime, T5),
    atom_concat(A, A, AA), statistics(cputime, T6), atom_concat(X, z, A), statistics(cputime, T7),
    sub_atom(A, _, 10, 0, S), statistics(cputime, T8),
    A1 == A, A2 == A, atom_length(AA, NN), NN =:= 2 * N, atom_length(X, NX), NX =:= N - 1,
    atom_length(S, 10),
    Ts = [T0, T1, T2, T3, T4, T5, T6, T7, T8]
"""

ROUND_TRIP = """
    statistics(cputime, T0), atom_codes(A, L), atom_codes(A1, L), statistics(cputime, T1),
    A1 == A, Ts = [T0, T1]
"""

CHILD = r"""
import json, resource, sys
from iras.logic import Engine, PrologError
from iras.logic.terms import Struct, Var
n = int(sys.argv[1])
e = Engine()
if sys.argv[3] == "lift":
    e.once("set_prolog_flag(stack_limit, 0)")  # two lists of 10^7 cells take ~2.1 GB here
text = "a" * (n - 1) + "z"
goal, names = e.parse_goal("A = '$big', " + sys.argv[2].strip() + ".")
sol = error = None
try:
    for s in e.query_terms(Struct(",", (Struct("=", (names["A"], text)), goal.args[1])),
                           {"Ts": names["Ts"]}):
        sol = s
        break
except PrologError as x:
    error = str(x)
from iras.logic.terms import list_to_python
ts = list_to_python(sol["Ts"]) if sol else []
print(json.dumps({"steps": [b - a for a, b in zip(ts, ts[1:])], "error": error,
                  "rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024}))
"""


def run_iras(n: int, goal: str = GOAL, limit: str = "lift") -> dict:
    """Run goal on an atom of n characters in a fresh process (the stack_limit lifted, or
    "default"); steps (s), the error it raised (or None) and peak RSS."""
    out = subprocess.run([sys.executable, "-c", CHILD, str(n), goal, limit], check=True,
                         capture_output=True, text=True)
    return json.loads(out.stdout)


def run_swi(n: int) -> dict | None:
    """The same goal in SWI-Prolog, or None without swipl."""
    if shutil.which("swipl") is None:
        return None
    prog = (f"length(L0, {n - 1}), maplist(=(0'a), L0), append(L0, [0'z], L00), "
            f"atom_codes(A, L00), {GOAL.strip()}, "
            "findall(D, (nth1(I, Ts, T), I > 1, I0 is I - 1, nth1(I0, Ts, P), D is T - P), Ds), "
            "format('~w~n', [Ds])")
    out = subprocess.run(["swipl", "--stack-limit=8g", "-g", prog, "-t", "halt"], check=True,
                         capture_output=True, text=True)
    steps = json.loads(out.stdout.strip().splitlines()[-1])
    return {"steps": steps}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m bench.engine_atoms", description=__doc__)
    ap.add_argument("--sizes", default="1000000,10000000",
                    help="atom lengths, comma-separated (default 10^6 and 10^7)")
    ap.add_argument("--no-swi", action="store_true", help="do not run SWI-Prolog")
    args = ap.parse_args(argv)
    print("| N | step | iras s | SWI s |")
    print("|---|---|---|---|")
    for n in (int(x) for x in args.sizes.split(",")):
        got = run_iras(n)
        swi = None if args.no_swi else run_swi(n)
        for i, step in enumerate(STEPS):
            s = f"{swi['steps'][i]:.3f}" if swi else "-"
            print(f"| {n:,} | {step} | {got['steps'][i]:.3f} | {s} |")
        total = sum(got["steps"])
        s_total = f"{sum(swi['steps']):.3f}" if swi else "-"
        print(f"| {n:,} | all (iras peak RSS {got['rss_mb']:.0f} MB) | {total:.3f} | {s_total} |")
        alone = run_iras(n, ROUND_TRIP, "default")
        what = (f"{alone['steps'][0]:.3f}" if alone["error"] is None else
                "refused: memory" if "resource_error(memory)" in alone["error"] else
                alone["error"][:60])
        print(f"| {n:,} | atom_codes round trip alone, default stack_limit (peak RSS "
              f"{alone['rss_mb']:.0f} MB) | {what} | - |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
