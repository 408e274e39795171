"""The task plan a demo runs: planned once per goal, then reused (Sec. VII).

One plan serves every throw of the same assembly. `task_plan(goal)` returns it from this
process's memo, else from the plan cache (iras.planning.cache), else plans it and caches it.
"""

from __future__ import annotations

from pathlib import Path

GOAL = "peg_in_hole"

_PLANS: dict[str, object] = {}
_PLANNED: set[str] = set()        # goals this process had to plan (no cached plan at all)


def _sources_digest(goal: str) -> str:
    """Hash of everything a plan depends on, read as bytes: rules/, kb/ and the goal name."""
    import hashlib

    from iras.kb import default_root, kb_digest

    rules = Path(__file__).resolve().parents[2] / "rules"
    h = hashlib.sha256(f"{goal}\x00{kb_digest(default_root())}".encode())
    for p in sorted(rules.glob("*.rules")):
        h.update(p.name.encode())
        h.update(p.read_bytes())
    return h.hexdigest()[:24]


def task_plan(goal: str = GOAL):
    """Return the task plan for `goal`: from this process's memo, else from the plan cache.

    The planning cache (iras.planning) is keyed by the goal text and the digests of the loaded
    rule set and kb, which needs the engine started to compute. A small index keyed by the raw
    bytes of rules/ and kb/ points at that entry, so a run whose sources are unchanged finds its
    plan without starting the engine; any edit to a rule or kb file misses the index and goes
    through the planner's own cache (and replans if that misses too).
    """
    if goal in _PLANS:
        return _PLANS[goal]
    from iras.planning.cache import PlanCache

    cache = PlanCache()
    index = cache.folder / "index" / f"{_sources_digest(goal)}.key"
    plan = None
    try:
        plan = cache.load(index.read_text(encoding="utf-8").strip())
    except OSError:
        plan = None
    if plan is None:
        from iras.planning.api import plan_assembly
        from iras.planning.cache import plan_key

        plan = plan_assembly(goal, cache=cache)
        if not cache.hits:
            _PLANNED.add(goal)
        key = plan_key(goal_text_of(plan), plan.rules_digest, plan.kb_digest)
        if cache.path(key).exists():
            index.parent.mkdir(parents=True, exist_ok=True)
            index.write_text(key, encoding="utf-8")
    _PLANS[goal] = plan
    return plan


def goal_text_of(plan) -> str:
    """The goal text the planning cache keys the plan by."""
    from iras.planning.pterm import text

    return text(plan.goal_term) if not isinstance(plan.goal_term, str) else plan.goal_term


def planned_here(goal: str) -> bool:
    """Return whether this process had to plan `goal` (no cached plan at all)."""
    return goal in _PLANNED
