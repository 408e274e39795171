"""`iras batch --ray auto` for real (issue 17 item 6): two seeds through a local Ray cluster
started with the requested workers, and the reports equal the in-process runs.

Needs the optional `ray` extra (pip install 'iras[ray]'); about 10 s of Ray start-up plus four
short demos (seeds 3 and 6 need no regrasp).
"""

from __future__ import annotations

import json

import pytest

from iras.cli import main
from iras.execution import demo

ray = pytest.importorskip("ray", reason="the optional ray extra is not installed "
                                        "(pip install 'iras[ray]')")

pytestmark = pytest.mark.slow

SEEDS = (3, 6)


def test_two_seeds_through_ray_give_the_in_process_reports(tmp_path, monkeypatch):
    import ray.util.multiprocessing as ray_mp

    inits, pools = [], []
    real_init, real_pool = ray.init, ray_mp.Pool

    def init(*a, **kw):
        inits.append(kw)
        return real_init(*a, **kw)

    class Pool(real_pool):
        def __init__(self, processes=None, *a, **kw):
            pools.append(processes)
            super().__init__(processes, *a, **kw)
    monkeypatch.setattr(ray, "init", init)
    monkeypatch.setattr(ray_mp, "Pool", Pool)
    assert not ray.is_initialized()
    out = tmp_path / "ray"
    rc = main(["batch", "--seeds", ",".join(map(str, SEEDS)), "--workers", "2", "--no-pictures",
               "--ray", "auto", "--out", str(out)])
    assert rc in (0, 1)
    assert not ray.is_initialized()                   # the batch shut down what it started
    # 'auto' with no cluster running here: a local one with the requested CPUs, 2 pool workers
    assert inits[-1].get("num_cpus") == 2 and pools == [2]
    summary = json.loads((out / "summary.json").read_text())
    assert summary["batch"]["ray"] == "auto" and summary["batch"]["complete"]
    by_ray = {r["seed"]: r for r in summary["runs"]}
    assert sorted(by_ray) == list(SEEDS)
    for seed in SEEDS:
        here = demo.run_demo(seed, None, quiet=True, pictures=False)
        there = by_ray[seed]
        assert there.get("actions"), there.get("failure")       # a real run, not a crash record
        assert there["actions"] == here["actions"]
        assert there["success"] == here["success"] and there["score"] == here["score"]
        assert there["regrasps"] == here["regrasps"] and there["replans"] == here["replans"]
        assert there["provenance"]["code"] == here["provenance"]["code"]
