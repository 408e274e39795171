"""Insertion success against the mated-pose error: block clamped exactly, peg held, hole offset.

`python bench/insertion.py [--errors 0,0.1,...] [--jobs N] [--search]` prints error (mm) ->
success per direction (+x, -x, +y, -y) scored by iras.cell.scoring.inserted (ground truth), with
the Template's guarded insertion and its retries, or with --search the fine-motion search that
the mate check's remedy puts in its place (search_insert).
"""

from __future__ import annotations

import argparse
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


def _run(case):
    e, d, search = case
    from iras.cell import Cell
    from iras.cell.scoring import inserted
    from iras.execution import faults
    from iras.execution.remedies import with_search
    from tests.monitor.conftest import clamped_block_and_held_peg

    cell = Cell()   # a fresh cell per case: a reused one carries state between cases
    mon, step = clamped_block_and_held_peg(cell)
    if search:
        step = with_search(step)
    t = time.perf_counter()
    out = mon.run(faults.offset_target(step, e / 1000, d) if e else step)
    ok, off, _de, why = inserted(cell)
    kind = "ok" if out.ok else out.failure.kind
    cell.close()
    kind += f" [{why}] off={off * 1000:.2f}mm peak_a={out.observations.get('peak_axial', 0):.1f}"
    return e, d, out.ok and ok, kind, out.observations.get("attempts"), time.perf_counter() - t


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--errors", default="0,0.1,0.2,0.3,0.4,0.5")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--only", nargs="*", help="cases as e:(dx, dy, dz)")
    ap.add_argument("--search", action="store_true",
                    help="the fine-motion search (search_insert) in place of insert")
    a = ap.parse_args()
    dirs = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0)]
    cases = [(float(e), d, a.search) for e in a.errors.split(",")
             for d in (dirs[:1] if float(e) == 0 else dirs)]
    if a.only:
        cases = [c for c in cases if f"{c[0]}:{c[1]}" in a.only]
    with ProcessPoolExecutor(a.jobs) as ex:
        res = list(ex.map(_run, cases))
    by = {}
    for e, d, ok, kind, att, dt in res:
        by.setdefault(e, []).append((ok, kind, att, dt))
        print(f"e={e:.2f} mm dir={d}: {'OK ' if ok else 'FAIL'} {kind} attempts={att} {dt:.1f}s")
    total = sum(r[2] for r in res)
    print("error_mm  success")
    for e, rows in by.items():
        print(f"{e:8.2f}  {sum(r[0] for r in rows)}/{len(rows)}")
    print(f"total {total}/{len(res)}")


if __name__ == "__main__":
    main()
