"""Fuzz the plan cache and its index: truncated, garbage and reshaped entries are misses with a
reason naming nothing but the entry; whatever loads is exactly the plan that was stored."""

import json
import random

import pytest

from iras.planning import reuse
from iras.planning.cache import PlanCache, plan_key


@pytest.fixture(scope="module")
def tower_plan():
    """A plan of the blocks world example (no geometry needed)."""
    from iras.planning.api import plan_example
    from iras.planning.examples import example_rules

    return plan_example(example_rules("blocks"), "tower3")


def _reshape(rng, d):
    """Replace one random node of a JSON value by a value of another shape."""
    node, path = d, []
    while isinstance(node, (dict, list)) and node and rng.random() < 0.8:
        k = rng.choice(list(node)) if isinstance(node, dict) else rng.randrange(len(node))
        path.append((node, k))
        node = node[k]
    if path:
        parent, k = path[-1]
        parent[k] = rng.choice([None, 0, -1.5, "x", [], {}, [[1]], {"a": None}, True])
    return d


def test_fuzzed_cache_entries_are_the_stored_plan_or_a_miss(tower_plan, tmp_path):
    cache = PlanCache(tmp_path)
    key = plan_key(reuse.goal_text_of(tower_plan), tower_plan.rules_digest,
                   tower_plan.kb_digest)
    assert cache.store(key, tower_plan)
    raw = cache.path(key).read_bytes()
    rng = random.Random(11)
    misses = 0
    for _ in range(300):
        op = rng.choice(["cut", "flip", "insert", "reshape"])
        if op == "reshape":
            data = json.dumps(_reshape(rng, json.loads(raw))).encode()
        else:
            b = bytearray(raw)
            at = rng.randrange(len(b))
            if op == "cut":
                b = b[:at]
            elif op == "flip":
                b[at] = rng.randrange(256)
            else:
                b[at:at] = rng.choice([b"0", b"]", b"{", b'"', b",", b"\xff", b"[" * 3000])
            data = bytes(b)
        cache.path(key).write_bytes(data)
        got = cache.load(key)                      # never raises
        if got is None:
            misses += 1
            assert cache.last_reason
        else:
            assert got == tower_plan
    assert misses > 200


def test_fuzzed_index_files_point_at_a_key_or_nothing(tmp_path):
    path = tmp_path / "index" / "abc.json"
    assert reuse.write_index(path, "0123456789abcdef01234567")
    raw = path.read_bytes()
    rng = random.Random(2)
    for _ in range(200):
        b = bytearray(raw)
        at = rng.randrange(len(b))
        b[at] = rng.randrange(256)
        path.write_bytes(bytes(b))
        key = reuse.read_index(path)
        assert key is None or key == "0123456789abcdef01234567" or \
            (len(key) == 24 and all(c in "0123456789abcdef" for c in key))
