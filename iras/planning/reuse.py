"""The task plan a demo runs: planned once per goal, then reused (Sec. VII).

One plan serves every throw of the same assembly. `task_plan(goal)` returns it from this
process's memo, else from the plan cache (iras.planning.cache), else plans it and caches it.
"""

from __future__ import annotations

import json
import logging
import re
from pathlib import Path

INDEX_FORMAT = "iras-plan-index/1"

log = logging.getLogger("iras.planning.reuse")

_PLANS: dict[str, object] = {}
_PLANNED: set[str] = set()        # goals this process had to plan (no cached plan at all)
_UNCACHED: set[str] = set()       # goals planned here whose plan could not be cached


def _sources_digest(goal: str, rules: Path | None = None) -> str:
    """Hash of everything a plan depends on, read as bytes: rules/, kb/, the planner's code and
    the goal name."""
    import hashlib

    from iras.kb import default_root, kb_digest
    from iras.planning.code_digest import planner_code_digest

    rules = Path(rules) if rules is not None else Path(__file__).resolve().parents[2] / "rules"
    h = hashlib.sha256(f"{goal}\x00{kb_digest(default_root())}\x00{planner_code_digest()}".encode())
    for p in sorted(rules.glob("*.rules")):
        h.update(p.name.encode())
        h.update(p.read_bytes())
    return h.hexdigest()[:24]


_KEY = re.compile(r"[0-9a-f]{24}")


def read_index(path: Path) -> str | None:
    """Return the plan key an index file holds, or None (missing, damaged: a logged miss)."""
    try:
        raw = path.read_bytes()
    except (FileNotFoundError, NotADirectoryError):
        return None
    except OSError as exc:
        log.warning("plan index: %s: cannot read (%s)", path, exc.strerror or exc)
        return None
    try:
        entry = json.loads(raw.decode("utf-8"))
    except (UnicodeDecodeError, ValueError, RecursionError):
        entry = None
    ok = isinstance(entry, dict) and entry.get("format") == INDEX_FORMAT and \
        isinstance(entry.get("key"), str) and _KEY.fullmatch(entry["key"]) is not None and \
        entry.get("sources") == path.stem
    if not ok:
        log.warning("plan index: %s: not a valid %s entry; ignored", path, INDEX_FORMAT)
        return None
    return entry["key"]


def write_index(path: Path, key: str) -> bool:
    """Point the index file at `key` (atomic); False, with a warning, when it cannot be written."""
    from iras.planning.cache import write_atomic

    text = json.dumps({"format": INDEX_FORMAT, "sources": path.stem, "key": key}) + "\n"
    try:
        write_atomic(path, text)
    except OSError as exc:
        log.warning("plan index: %s: cannot write (%s): not indexed", path, exc.strerror or exc)
        return False
    return True


def task_plan(goal: str | None = None, rules: Path | None = None):
    """Return the task plan for `goal` (planned with the rule folder `rules`, default rules/):
    from this process's memo, else from the plan cache.

    The planning cache (iras.planning) is keyed by the goal text and the digests of the loaded
    rule set, kb and planner code, which needs the engine started to compute. A small index
    keyed by the raw bytes of rules/, kb/ and the planner's code points at that entry, so a run
    whose sources are unchanged finds its plan without starting the engine; any edit misses the
    index and goes through the planner's own cache (and replans if that misses too). A cache
    folder that cannot be written means planned, not cached (a warning), never an abort.
    `goal` None: the kb's demo goal (cell.toml [demo] goal).
    """
    if goal is None:
        from iras.kb.faults import demo_goal

        goal = demo_goal()
    memo = goal if rules is None else f"{goal}\x00{Path(rules).resolve()}"
    if memo in _PLANS:
        return _PLANS[memo]
    from iras.planning.cache import PlanCache

    cache = PlanCache()
    index = cache.folder / "index" / f"{_sources_digest(goal, rules)}.json"
    key = read_index(index)
    plan = cache.load(key) if key is not None else None
    if plan is None:
        from iras.planning.api import plan_assembly
        from iras.planning.cache import plan_key

        cache = PlanCache(cache.folder)
        plan = plan_assembly(goal, rules_dir=rules, cache=cache)
        if not cache.hits:
            _PLANNED.add(goal)
        key = plan_key(goal_text_of(plan), plan.rules_digest, plan.kb_digest)
        if cache.lookup(key).plan is not None:
            write_index(index, key)
        else:
            _UNCACHED.add(goal)
    _PLANS[memo] = plan
    return plan


def goal_text_of(plan) -> str:
    """The goal text the planning cache keys the plan by."""
    from iras.planning.pterm import text

    return text(plan.goal_term) if not isinstance(plan.goal_term, str) else plan.goal_term


def planned_here(goal: str) -> bool:
    """Return whether this process had to plan `goal` (no cached plan at all)."""
    return goal in _PLANNED


def cached(goal: str) -> bool:
    """Return whether the plan of `goal` is in the plan cache (False: planned, not cached)."""
    return goal not in _UNCACHED
