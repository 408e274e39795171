"""A planned motion is a function of (scene, start, goal, seed) alone: the same in a fresh
process and in one that planned other motions with other seeds before (OMPL's RNG, seeded once
per process, gave batch workers and a single demo different paths for one seed); the search's
budget is a count of configuration checks, so a hit budget is the same everywhere too."""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

from iras.motion import plan as P

HERE = Path(__file__).resolve().parent
CODE = """
import json, sys
sys.path.insert(0, {here!r})
from test_plan import KIN, Q0, Q1, _scene
from iras.motion import plan as P
mp = P.plan_motion(_scene(), Q0, Q1, KIN.lower, KIN.upper, seed=17)
print(json.dumps(mp.path.tolist()))
"""


def _plan(seed):
    sys.path.insert(0, str(HERE))
    from test_plan import KIN, Q0, Q1, _scene
    return P.plan_motion(_scene(), Q0, Q1, KIN.lower, KIN.upper, seed=seed)


def test_a_fresh_process_and_a_used_one_plan_the_same_path():
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(HERE.parents[1]),
                                                       os.environ.get("PYTHONPATH", "")]))
    out = subprocess.run([sys.executable, "-c", CODE.format(here=str(HERE))], env=env,
                         capture_output=True, text=True, timeout=120, check=True)
    fresh = np.array(json.loads(out.stdout.strip().splitlines()[-1]))
    for other in (3, 99, 1234):                       # other plans before, in this process
        assert _plan(other).ok
    here = _plan(17)
    assert here.ok and here.kind == "planned"
    assert np.array_equal(fresh, here.path)
    assert not np.array_equal(_plan(18).path, here.path)      # the seed does matter


def test_the_check_budget_stops_the_search_and_says_so():
    sys.path.insert(0, str(HERE))
    from test_plan import KIN, Q0, Q1, _scene
    mp = P.plan_motion(_scene(), Q0, Q1, KIN.lower, KIN.upper, seed=17, max_checks=50)
    assert not mp.ok and mp.kind == "timeout" and not mp.hit_limit
    assert mp.reason == "no collision-free path found within 50 configuration checks"
