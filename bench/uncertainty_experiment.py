"""Issue 15 item 5: success against sensing noise, with and without the uncertainty remedies.

`python bench/uncertainty_experiment.py --out DIR [--levels ideal,realistic,moderate,noisy]
[--seeds 1-20] [--workers 2] [--read]` runs (or, with --read, only reads) one
`iras batch --sensing LEVEL --uncertainty on|off --no-pictures --out DIR/LEVEL-MODE` per level
and mode, then prints the table (success with / without, wall and planning CPU per run, the
remedies) and the predicted-against-observed failure table over the same runs, and writes
DIR/uncertainty_experiment.svg (success rate against noise level, on and off; wall seconds per
run). A batch folder with complete reports is resumed, not rerun (iras batch's own resume).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
MODES = ("off", "on")


def run_cell(out: Path, level: str, mode: str, seeds: str, workers: int) -> None:
    """Run one batch (resumed when its folder has complete reports)."""
    argv = [sys.executable, "-m", "iras.cli", "batch", "--sensing", level, "--uncertainty", mode,
            "--seeds", seeds, "--workers", str(workers), "--no-pictures",
            "--out", str(out / f"{level}-{mode}")]
    print("$ " + " ".join(argv[2:]), flush=True)
    subprocess.run(argv, cwd=ROOT, check=False, stdout=subprocess.DEVNULL)


def read_cell(out: Path, level: str, mode: str) -> dict | None:
    """The summary of one batch, or None when it has not run."""
    p = out / f"{level}-{mode}" / "summary.json"
    if not p.exists():
        return None
    return json.loads(p.read_text(encoding="utf-8"))["summary"]


def table(out: Path, levels: list[str]) -> list[str]:
    """The experiment's table rows (markdown)."""
    rows = [("| sensing | success off | success on | wall s/run off / on | planning CPU ms "
            "off / on | remedies (on) |"), "|---|---|---|---|---|---|"]
    for lv in levels:
        s = {m: read_cell(out, lv, m) for m in MODES}
        if not all(s.values()):
            rows.append(f"| {lv} | not run | | | | |")
            continue
        rem = ", ".join(f"{k} {v}" for k, v in s["on"].get("remedies", {}).items()) or "none"
        rows.append(
            f"| {lv} | {s['off']['successes']}/{s['off']['runs']} | "
            f"{s['on']['successes']}/{s['on']['runs']} | "
            f"{s['off']['wall_seconds']['mean']:.1f} / {s['on']['wall_seconds']['mean']:.1f} | "
            f"{1000 * s['off']['planning_cpu_seconds']['mean']:.0f} / "
            f"{1000 * s['on']['planning_cpu_seconds']['mean']:.0f} | {rem} |")
    rows += ["", ("| sensing, mode | check failed & run failed | check failed & run ok | "
             "checks passed & run failed | checks passed & run ok |"), "|---|---|---|---|---|"]
    for lv in levels:
        for m in MODES:
            s = read_cell(out, lv, m)
            if s is None or "predicted_vs_observed" not in s:
                continue
            key = "predicted_vs_observed" if m == "off" else "predicted_vs_observed_after_remedies"
            t = s[key]
            rows.append(f"| {lv}, {m}{' (after remedies)' if m == 'on' else ''} | "
                        f"{t['fail_failed']} | {t['fail_ok']} | {t['pass_failed']} | "
                        f"{t['pass_ok']} |")
    return rows


def svg(out: Path, levels: list[str]) -> str:
    """A two-panel SVG: success rate and wall seconds per run against the level, on and off."""
    w, h, pad = 300, 220, 45
    colours = {"off": "#c0392b", "on": "#2471a3"}
    parts = [(f'<svg xmlns="http://www.w3.org/2000/svg" width="{2 * w + 20}" height="{h + 40}" '
             'font-family="sans-serif" font-size="11">')]
    panels = (("success rate", lambda s: s["success_rate"], lambda v: f"{100 * v:.0f}%", 1.0),
              ("wall s per run", lambda s: s["wall_seconds"]["mean"], lambda v: f"{v:.0f}",
               None))
    for k, (title, get, fmt, top) in enumerate(panels):
        x0 = k * (w + 20)
        vals = {m: [get(s) if (s := read_cell(out, lv, m)) else None for lv in levels]
                for m in MODES}
        hi = top or max([v for m in MODES for v in vals[m] if v is not None] or [1.0]) * 1.15
        parts.append(f'<text x="{x0 + w / 2}" y="14" text-anchor="middle">{title}</text>')
        parts.append(f'<rect x="{x0 + pad}" y="20" width="{w - pad - 10}" height="{h - pad}" '
                     'fill="none" stroke="#444"/>')

        def px(i, v, x0=x0, hi=hi):
            x = x0 + pad + (i + 0.5) * (w - pad - 10) / max(len(levels), 1)
            return x, 20 + (h - pad) * (1 - v / hi)
        for j in range(5):
            v = hi * j / 4
            _, y = px(0, v)
            parts.append(f'<text x="{x0 + pad - 4}" y="{y + 4:.1f}" text-anchor="end">'
                         f'{fmt(v)}</text>')
        for i, lv in enumerate(levels):
            x, _ = px(i, 0)
            parts.append(f'<text x="{x:.1f}" y="{h - pad + 34}" text-anchor="middle">{lv}</text>')
        for m in MODES:
            pts = [px(i, v) for i, v in enumerate(vals[m]) if v is not None]
            if pts:
                path = " ".join(f"{x:.1f},{y:.1f}" for x, y in pts)
                parts.append(f'<polyline points="{path}" fill="none" stroke="{colours[m]}" '
                             'stroke-width="2"/>')
                parts += [f'<circle cx="{x:.1f}" cy="{y:.1f}" r="3" fill="{colours[m]}"/>'
                          for x, y in pts]
        for j, m in enumerate(MODES):
            parts.append(f'<text x="{x0 + pad + 8}" y="{36 + 14 * j}" fill="{colours[m]}">'
                         f'uncertainty {m}</text>')
    parts.append("</svg>")
    return "\n".join(parts)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, required=True, help="folder for the batches and the SVG")
    ap.add_argument("--levels", default="ideal,realistic,moderate,noisy")
    ap.add_argument("--seeds", default="1-20")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--read", action="store_true", help="only read the batches already run")
    a = ap.parse_args()
    levels = [x for x in a.levels.split(",") if x]
    if not a.read:
        for lv in levels:
            for m in MODES:
                run_cell(a.out, lv, m, a.seeds, a.workers)
    print("\n".join(table(a.out, levels)))
    a.out.mkdir(parents=True, exist_ok=True)
    (a.out / "uncertainty_experiment.svg").write_text(svg(a.out, levels), encoding="utf-8")
    print(f"plot: {a.out / 'uncertainty_experiment.svg'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
