"""Plan reuse: a second instance of the same assembly does not replan; edits invalidate."""

import shutil
from pathlib import Path

import pytest

from iras.planning import api
from iras.planning.cache import PlanCache, plan_key

ROOT = Path(__file__).resolve().parents[2]


def _forbid_planning(monkeypatch):
    def boom(*a, **k):
        raise AssertionError("the planner was called")

    monkeypatch.setattr(api, "plan_problem", boom)


def test_second_instance_reuses_the_plan(ctx, tmp_path, monkeypatch):
    cache = PlanCache(tmp_path)
    first = api.plan_assembly("peg_in_hole", cache=cache)
    assert cache.misses == 1 and list(tmp_path.glob("*.json"))
    _forbid_planning(monkeypatch)
    second = api.plan_assembly("peg_in_hole", cache=cache)
    assert second == first and cache.hits == 1


def test_kb_change_invalidates(ctx, tmp_path, monkeypatch):
    cache = PlanCache(tmp_path)
    api.plan_assembly("peg_in_hole", cache=cache)
    calls = []
    real = api.plan_problem
    monkeypatch.setattr(api, "plan_problem", lambda *a, **k: calls.append(1) or real(*a, **k))
    monkeypatch.setattr(api, "current_kb_digest", lambda: "edited-kb")
    api.plan_assembly("peg_in_hole", cache=cache)
    assert calls == [1]


def test_kb_file_edit_changes_the_key(tmp_path):
    from iras.kb.loader import kb_digest

    kb = tmp_path / "kb"
    shutil.copytree(ROOT / "kb", kb, ignore=shutil.ignore_patterns("regrasp", "vision"))
    k1 = plan_key("g", "rules", kb_digest(kb))
    with open(kb / "parts.toml", "a", encoding="utf-8") as f:
        f.write("\n# edited\n")
    k2 = plan_key("g", "rules", kb_digest(kb))
    assert k1 != k2
    cache = PlanCache(tmp_path / "plans")
    assert cache.load(k2) is None


@pytest.mark.slow
def test_rule_file_edit_invalidates(ctx, tmp_path, monkeypatch):
    rules = tmp_path / "rules"
    shutil.copytree(ROOT / "rules", rules, ignore=shutil.ignore_patterns("examples"))
    cache = PlanCache(tmp_path / "plans")
    a = api.plan_assembly("peg_in_hole", rules_dir=rules, cache=cache)
    with open(rules / "pickup.rules", "a", encoding="utf-8") as f:
        f.write("\n% an edit\n")
    calls = []
    real = api.plan_problem
    monkeypatch.setattr(api, "plan_problem", lambda *a, **k: calls.append(1) or real(*a, **k))
    b = api.plan_assembly("peg_in_hole", rules_dir=rules, cache=cache)
    assert calls == [1] and a.rules_digest != b.rules_digest
    assert len(list((tmp_path / "plans").glob("*.json"))) == 2
