"""Self-checking plan cache entries: an edited, damaged or other planner's entry means replan
(with a logged reason); an unwritable cache folder means planned, not cached."""

import errno
import json
import logging
import shutil
import tempfile

import pytest

from iras.kb.faults import demo_goal
from iras import plancli as cli
from iras.planning import api, reuse
from iras.planning import cache as cache_mod
from iras.planning.cache import PlanCache, plan_key
from iras.planning.code_digest import PACKAGES, code_digest, package_root
from iras.planning.plan import TaskPlan


def _counting_planner(monkeypatch):
    calls = []
    real = api.plan_problem
    monkeypatch.setattr(api, "plan_problem", lambda *a, **k: calls.append(1) or real(*a, **k))
    return calls


def _only_entry(folder):
    (path,) = folder.glob("*.json")
    return path


def test_a_cached_plan_edited_into_another_valid_plan_is_replanned(ctx, tmp_path, monkeypatch,
                                                                    caplog):
    cache = PlanCache(tmp_path)
    first = api.plan_assembly("peg_in_hole", cache=cache)
    path = _only_entry(tmp_path)
    entry = json.loads(path.read_text())
    plan = entry["plan"]
    fixture_ids = [a["id"] for a in plan["actions"] if a["name"] == "fixture"]
    assert len(fixture_ids) == 1
    plan["actions"] = [a for a in plan["actions"] if a["id"] not in fixture_ids]
    plan["prior_to"] = [p for p in plan["prior_to"] if not set(p) & set(fixture_ids)]
    edited = TaskPlan.from_dict(plan)            # still a well-formed plan: only the digest tells
    assert len(edited.actions) == len(first.actions) - 1
    path.write_text(json.dumps(entry))
    calls = _counting_planner(monkeypatch)
    with caplog.at_level(logging.WARNING, logger="iras.planning.cache"):
        again = api.plan_assembly("peg_in_hole", cache=cache)
    assert calls == [1] and again.actions == first.actions
    assert "content digest mismatch" in caplog.text and str(path) in caplog.text
    assert cache.lookup(path.stem).plan == again  # the replanned entry replaced the edited one


@pytest.mark.parametrize(
    "damage,reason",
    [
        (lambda t: t[: len(t) // 2], "not a JSON entry"),
        (lambda t: "", "not a JSON entry"),
        (lambda t: "\xff\xfe garbage", "not a JSON entry"),
        (lambda t: "[" * 100000, "not a JSON entry"),
        (lambda t: "[1, 2, 3]", "not a iras-plan-cache/2 entry"),
        (lambda t: json.dumps({**json.loads(t), "plan": []}), "wrong shape"),
        (lambda t: json.dumps({**json.loads(t), "key": "other"}), "entry is for key"),
        (lambda t: json.dumps({**json.loads(t), "inputs": {**json.loads(t)["inputs"],
                                                           "code_digest": "old"}}),
         "other planner code"),
        (lambda t: json.dumps({**json.loads(t), "inputs": {**json.loads(t)["inputs"],
                                                           "kb_digest": "x"}}),
         "inputs do not give its key"),
    ],
)
def test_damaged_entries_are_misses_with_a_reason(peg_plan, tmp_path, damage, reason):
    cache = PlanCache(tmp_path)
    key = plan_key(reuse.goal_text_of(peg_plan), peg_plan.rules_digest, peg_plan.kb_digest)
    assert cache.store(key, peg_plan) and cache.load(key) == peg_plan
    cache.path(key).write_bytes(damage(cache.path(key).read_text()).encode("utf-8",
                                                                          "surrogateescape"))
    assert cache.load(key) is None
    assert reason in cache.last_reason


def test_an_entry_decoding_wrongly_is_a_miss(peg_plan, tmp_path):
    cache = PlanCache(tmp_path)
    entry = json.loads(cache_mod.encode_entry("k", peg_plan))
    entry["plan"]["actions"] = [{"id": "a1"}]                  # digest kept in step with it
    entry["content_digest"] = cache_mod.content_digest(entry["plan"])
    cache.path("k").write_text(json.dumps(entry))
    assert cache.load("k") is None and "does not decode" in cache.last_reason


def test_a_planner_code_change_changes_the_key_and_refuses_old_entries(peg_plan, tmp_path,
                                                                      monkeypatch):
    root = tmp_path / "iras"
    for pkg in PACKAGES:
        shutil.copytree(package_root() / pkg, root / pkg,
                        ignore=shutil.ignore_patterns("__pycache__"))
    before = code_digest(root)
    with open(root / "planning" / "planner.py", "a", encoding="utf-8") as f:
        f.write("\n# a planner edit\n")
    after = code_digest(root)
    assert before != after
    assert plan_key("g", "r", "k", before) != plan_key("g", "r", "k", after)
    # the default key follows the running planner's digest, and an entry stored by another
    # planner is refused even under its own key
    cache = PlanCache(tmp_path / "plans")
    cache.store("k", peg_plan)
    monkeypatch.setattr(cache_mod, "planner_code_digest", lambda: after)
    assert plan_key("g", "r", "k") == plan_key("g", "r", "k", after)
    assert cache.load("k") is None and "other planner code" in cache.last_reason


def _unwritable(kind, tmp_path, monkeypatch):
    """Return an IRAS_CACHE value whose plans folder cannot be written."""
    if kind == "under_a_file":
        (tmp_path / "file").write_text("x")
        return tmp_path / "file"
    # read-only: root ignores permission bits, so refuse the write the way the OS would
    real = tempfile.mkstemp

    def refuse(*a, dir=None, **k):
        if str(dir).startswith(str(tmp_path)):
            raise PermissionError(errno.EACCES, "Permission denied", str(dir))
        return real(*a, dir=dir, **k)

    monkeypatch.setattr(tempfile, "mkstemp", refuse)
    (tmp_path / "ro" / "plans").mkdir(parents=True)
    return tmp_path / "ro"


@pytest.mark.parametrize("kind", ["under_a_file", "read_only"])
def test_task_plan_with_an_unwritable_cache_plans_without_caching(ctx, tmp_path, monkeypatch,
                                                                  caplog, kind):
    monkeypatch.setenv("IRAS_CACHE", str(_unwritable(kind, tmp_path, monkeypatch)))
    monkeypatch.setattr(reuse, "_PLANS", {})
    monkeypatch.setattr(reuse, "_PLANNED", set())
    monkeypatch.setattr(reuse, "_UNCACHED", set())
    with caplog.at_level(logging.WARNING):
        plan = reuse.task_plan()
    assert plan.actions and reuse.planned_here(demo_goal()) and not reuse.cached(demo_goal())
    assert "planned, not cached" in caplog.text and "cannot read" not in caplog.text
    assert not list(tmp_path.rglob("*.json")) and not list(tmp_path.rglob("*.tmp"))


@pytest.mark.parametrize("kind", ["under_a_file", "read_only"])
def test_iras_plan_with_an_unwritable_cache_does_not_abort(ctx, tmp_path, monkeypatch, capsys,
                                                           kind):
    monkeypatch.setenv("IRAS_CACHE", str(_unwritable(kind, tmp_path, monkeypatch)))
    assert cli.main(["peg_in_hole"]) == 0
    assert "Task plan for peg_in_hole" in capsys.readouterr().out


def test_the_index_is_validated_and_rewritten(ctx, tmp_path, monkeypatch, caplog):
    monkeypatch.setenv("IRAS_CACHE", str(tmp_path))
    monkeypatch.setattr(reuse, "_PLANS", {})
    monkeypatch.setattr(reuse, "_UNCACHED", set())
    first = reuse.task_plan()
    assert reuse.cached(demo_goal())
    (index,) = (tmp_path / "plans" / "index").glob("*.json")
    key = reuse.read_index(index)
    assert key is not None and (tmp_path / "plans" / f"{key}.json").is_file()
    index.write_text('{"format": "iras-plan-index/1", "sources": "x", "key": 7}')
    monkeypatch.setattr(reuse, "_PLANS", {})
    with caplog.at_level(logging.WARNING, logger="iras.planning.reuse"):
        again = reuse.task_plan()
    assert again.actions == first.actions and "not a valid" in caplog.text and str(index) in caplog.text
    assert reuse.read_index(index) == key
