"""`python -m bench` / `iras bench`: time the benchmark programs and print a table."""

from __future__ import annotations

import argparse
import sys

from bench.runner import (
    ORDER,
    format_summary,
    format_table,
    run_iras,
    run_swi,
    summary_of,
    swipl_path,
)


def fastest(runs):
    """The run with the fewest seconds (a failed run only when all failed)."""
    runs = list(runs)
    good = [r for r in runs if r.seconds is not None and r.error is None]
    return min(good, key=lambda r: r.seconds) if good else runs[0]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="iras bench", description=__doc__)
    ap.add_argument("--quick", action="store_true", help="small problem sizes (seconds, not minutes)")
    ap.add_argument("--only", metavar="NAME", action="append",
                    help=f"run only this program (repeatable): {', '.join(ORDER)}")
    ap.add_argument("--markdown", action="store_true", help="print a markdown table")
    ap.add_argument("--no-swi", action="store_true", help="do not run SWI-Prolog even if present")
    ap.add_argument("--repeat", type=int, default=1, metavar="K",
                    help="run each program K times on each system and keep the fastest")
    args = ap.parse_args(argv)
    names = args.only or ORDER
    unknown = [n for n in names if n not in ORDER]
    if unknown:
        print(f"iras bench: unknown program(s): {', '.join(unknown)}", file=sys.stderr)
        return 2
    use_swi = not args.no_swi and swipl_path() is not None
    results = []
    for name in names:
        r = fastest(run_iras(name, quick=args.quick) for _ in range(max(1, args.repeat)))
        s = (fastest(run_swi(name, quick=args.quick) for _ in range(max(1, args.repeat)))
             if use_swi else None)
        results.append((r, s))
        print(f"  {name}: done", file=sys.stderr, flush=True)
    print(format_table(results, markdown=args.markdown))
    summary = format_summary(summary_of(results))
    if summary:
        print()
        print(summary)
    from iras.logic.core import describe

    print(describe())  # which build of the engine ran: compiled (Cython) or pure Python
    if not use_swi:
        print("(SWI-Prolog not found on PATH: no comparison)", file=sys.stderr)
    return 0 if all(r.error is None for r, _ in results) else 1


if __name__ == "__main__":
    sys.exit(main())
