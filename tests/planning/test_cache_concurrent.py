"""Several processes storing and loading the same and different plan keys: no failure, no
half-written entry, no temporary file left behind."""

import json
import multiprocessing as mp
from dataclasses import replace

import pytest

from iras.planning.cache import PlanCache

WORKERS = 4
ROUNDS = 60


def _variant(plan_json: str, name: str):
    from iras.planning.plan import TaskPlan

    return replace(TaskPlan.from_json(plan_json), goal=name)


def _worker(args):
    """Store then load a shared key, a pair key, an own key and a key two contents fight for."""
    folder, plan_json, w, code = args
    from iras.planning import cache as cache_mod

    cache_mod.planner_code_digest = lambda: code   # one planner for all (others edit the tree)
    cache = PlanCache(folder)
    plans = {n: _variant(plan_json, n) for n in ("shared", f"pair{w // 2}", f"own{w}",
                                                  "mixed0", "mixed1")}
    failures = []
    for r in range(ROUNDS):
        jobs = [("k_shared", "shared"), (f"k_pair{w // 2}", f"pair{w // 2}"),
                (f"k_own{w}", f"own{w}"), ("k_mixed", f"mixed{(w + r) % 2}")]
        for key, name in jobs:
            try:
                if not cache.store(key, plans[name]):
                    failures.append(f"round {r} {key}: store refused: {cache.last_reason}")
                got = cache.load(key)
            except Exception as exc:  # noqa: BLE001 - any escape is a failure to count
                failures.append(f"round {r} {key}: {type(exc).__name__}: {exc}")
                continue
            allowed = [plans["mixed0"], plans["mixed1"]] if key == "k_mixed" else [plans[name]]
            if got is None:
                failures.append(f"round {r} {key}: load missed ({cache.last_reason})")
            elif got not in allowed:
                failures.append(f"round {r} {key}: loaded another plan ({got.goal})")
    return failures


@pytest.fixture(scope="module")
def tower_plan():
    """A plan of the blocks world example (no geometry needed)."""
    from iras.planning.api import plan_example
    from iras.planning.examples import example_rules

    return plan_example(example_rules("blocks"), "tower3")


def test_concurrent_writers_never_fail_nor_publish_half_entries(tower_plan, tmp_path):
    from iras.planning.cache import planner_code_digest

    folder = tmp_path / "plans"
    plan_json = tower_plan.to_json()
    code = planner_code_digest()
    with mp.get_context("spawn").Pool(WORKERS) as pool:
        results = pool.map(_worker, [(str(folder), plan_json, w, code) for w in range(WORKERS)])
    failures = [f for r in results for f in r]
    assert failures == []
    cache = PlanCache(folder)
    names = sorted(p.name for p in folder.iterdir())
    expected = ["k_mixed", "k_own0", "k_own1", "k_own2", "k_own3", "k_pair0", "k_pair1",
                "k_shared"]
    assert names == [f"{k}.json" for k in expected]          # no temporary file left
    for key in expected:
        found = cache.lookup(key)
        assert found.plan is not None, (key, found.reason)   # every entry whole and valid
        assert json.loads((folder / f"{key}.json").read_text())["key"] == key
