"""Plan reuse (Sec. VII: one plan serves every instance of the same assembly).

Plans are stored as JSON under $IRAS_CACHE/plans or <project>/.iras-cache/plans, keyed by the
goal text, the rule set digest and the kb digest: editing a rule or a kb file changes the key,
so a stale plan is never found.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

from iras.planning.plan import TaskPlan


def default_dir() -> Path:
    env = os.environ.get("IRAS_CACHE")
    if env:
        return Path(env) / "plans"
    return Path(__file__).resolve().parents[2] / ".iras-cache" / "plans"


def plan_key(goal_text: str, rules_digest: str, kb_digest: str) -> str:
    h = hashlib.sha256(f"{goal_text}\x00{rules_digest}\x00{kb_digest}".encode())
    return h.hexdigest()[:24]


class PlanCache:
    """A folder of plans by key; load returns None on a miss or an unreadable entry."""

    def __init__(self, folder: str | Path | None = None) -> None:
        self.folder = Path(folder) if folder is not None else default_dir()
        self.hits = 0
        self.misses = 0

    def path(self, key: str) -> Path:
        return self.folder / f"{key}.json"

    def load(self, key: str) -> TaskPlan | None:
        p = self.path(key)
        try:
            plan = TaskPlan.from_json(p.read_text(encoding="utf-8"))
        except (OSError, ValueError, KeyError, TypeError):
            self.misses += 1
            return None
        self.hits += 1
        return plan

    def store(self, key: str, plan: TaskPlan) -> None:
        self.folder.mkdir(parents=True, exist_ok=True)
        tmp = self.path(key).with_suffix(".tmp")
        tmp.write_text(plan.to_json(), encoding="utf-8")
        os.replace(tmp, self.path(key))
