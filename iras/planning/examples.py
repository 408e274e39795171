"""The example problem families of rules/examples/ at any size (bench and tests).

  chain_problem(n)           part 1 fixtured, part i+1 mated into part i (3n steps: n locates,
                             n pickups, 1 fixture, n-1 assembles)
  shared_fixture_problem(n)  n insertions into n holders sharing one fixture (7n-1 steps: the
                             fixture must be freed by an unfixture before the next holder)

The parts and the fixture are symbols of these toy problems (not kb names).
  sussman()          the Sussman anomaly in blocks world
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

from iras.dsl.model import RuleSet
from iras.logic.terms import Struct, mklist
from iras.planning.planner import Problem

EXAMPLES = Path(__file__).resolve().parents[2] / "rules" / "examples"


@cache
def example_rules(name: str) -> RuleSet:
    """Load rules/examples/<name>/ (one domain per subfolder)."""
    from iras.dsl.loader import load_rules

    return load_rules(str(EXAMPLES / name), check=False)


def S(name: str, *args) -> Struct:
    return Struct(name, tuple(args))


FIXTURE = "jig"


def chain_problem(n: int) -> Problem:
    parts = [f"p{i}" for i in range(1, n + 1)]
    init = tuple(S("on_table", p) for p in parts) + ("handempty", S("available", FIXTURE))
    goals = (S("fixtured", parts[0], FIXTURE),) + tuple(
        S("mated", parts[i + 1], parts[i]) for i in range(n - 1))
    return Problem(f"chain{n}", goals, init, mklist(goals))


def shared_fixture_problem(n: int) -> Problem:
    init: tuple = ("handempty", S("available", FIXTURE))
    goals: tuple = ()
    for k in range(1, n + 1):
        init += (S("on_table", f"pin{k}"), S("on_table", f"base{k}"))
        goals += (S("inserted", f"pin{k}", f"base{k}", FIXTURE),)
    return Problem(f"shared{n}", goals, init, mklist(goals))
