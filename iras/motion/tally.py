"""The arm's motions over many runs: how many were straight, planned or refused, and why.

Reads the `motion` records of run reports (iras.motion.arm.ArmPlanner.summary, as written to
report.json) and sums them for `iras batch` and bench/motion.py. A refusal is a motion the arm
planner would not make (its start or goal within a margin of something sensed, or no path
within the planning limit); the execution planner then tries another IK solution, grasp or
plan, so most refusals are not failures: a run ended by one counts under `refusals_ending_runs`.

What the data is:
  Report = dict   # one run's report.json
"""

from __future__ import annotations

import re
import statistics
from collections import Counter
from typing import Any

REFUSAL_TEXT = ("configuration is in collision", "planning limit", "found no collision-free",
                "the planned path collides")


def refusal_reason(m: dict[str, Any], placed: frozenset[str] = frozenset()) -> str:
    """Return the class of a refused motion: what was in collision with what kind of thing."""
    text = str(m.get("reason", ""))
    if "planning limit" in text or "found no collision-free" in text:
        return "no path within the planning limit"
    if "the planned path collides" in text:
        return "planned path failed our check"
    where = "start" if "start configuration" in text else "goal" if "goal" in text else "other"
    kinds = sorted({_kind(b.split("/")[-1], placed) for b in re.findall(r"\w+/\w+", text)})
    return f"{where} within the margin of " + (" and ".join(kinds) or "something")


def _fixtures() -> tuple[str, ...]:
    """The kb's fixture names (the scene names their shapes after them)."""
    from iras.geometry.kbcache import get_kb

    return tuple(get_kb().fixtures)


def _kind(name: str, placed: frozenset[str]) -> str:
    if name.startswith("seen_obstacle"):
        return "a seen obstacle"
    if name.startswith(("table", *_fixtures())):
        return "the cell"
    if name in placed:
        return "an obstacle"
    return "a part"


def motion_summary(reports: list[dict[str, Any]]) -> dict[str, Any]:
    """Return the motion figures of a batch: counts by kind, planning time of the planned
    motions (median, max, s), their path lengths (rad) and the refusals by reason."""
    motions = [m for r in reports for m in (r.get("motion") or {}).get("motions", [])]
    planned = [m for m in motions if m.get("kind") == "planned"]
    t = [float(m["planning_seconds"]) for m in planned]
    lengths = [float(m["length_rad"]) for m in planned]
    refused = Counter(refusal_reason(m, frozenset((r.get("obstacles") or {}).get("placed") or ()))
                      for r in reports for m in (r.get("motion") or {}).get("motions", [])
                      if m.get("kind") == "refused")
    ending = sum(1 for r in reports if not r.get("success")
                 and any(s in str(r.get("failure") or "") for s in REFUSAL_TEXT))
    return {"motions": {
        "total": len(motions),
        "straight": sum(m.get("kind") == "straight" for m in motions),
        "planned": len(planned),
        "refused": sum(refused.values()),
        "runs_with_planned": sum(1 for r in reports if (r.get("motion") or {}).get("planned")),
        "planning_seconds": {"median": statistics.median(t) if t else 0.0,
                             "max": max(t, default=0.0)},
        "planned_length_rad": {"median": statistics.median(lengths) if lengths else 0.0,
                               "max": max(lengths, default=0.0)},
        "refused_by_reason": dict(refused.most_common()),
        "refusals_ending_runs": ending,
        "obstacle_contacts": sum(len((r.get("obstacles") or {}).get("contacts") or [])
                                 for r in reports),
    }}


def summary_rows(s: dict[str, Any]) -> list[tuple[str, str]]:
    """Return the (label, value) rows of a motion_summary for the batch's table."""
    m = s.get("motions")
    if not m or not m.get("total"):
        return []
    rows = [("arm motions (straight/planned/refused)",
             f"{m['total']} ({m['straight']}/{m['planned']}/{m['refused']})"),
            ("runs with planned motions", str(m["runs_with_planned"]))]
    if m["planned"]:
        rows.append(("planning s per planned motion (median/max)",
                     f"{m['planning_seconds']['median']:.3f} / {m['planning_seconds']['max']:.3f}"))
        rows.append(("planned path rad (median/max)",
                     f"{m['planned_length_rad']['median']:.2f} / {m['planned_length_rad']['max']:.2f}"))
    for why, n in m["refused_by_reason"].items():
        rows.append((f"refused: {why}", str(n)))
    if m["refused"]:
        rows.append(("runs ended by a refused motion", str(m["refusals_ending_runs"])))
    rows.append(("arm-obstacle contacts (truth)", str(m["obstacle_contacts"])))
    return rows
