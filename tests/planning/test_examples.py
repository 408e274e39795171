"""Classic problems from rules/examples/: Sussman, the n-part chain, the shared clamp; errors."""

import pytest

from iras.logic.terms import Struct
from iras.planning.api import plan_example, plan_problem
from iras.planning.errors import PlanningError
from iras.planning.examples import chain_problem, example_rules, shared_fixture_problem
from iras.planning.planner import Limits, Problem
from iras.planning.pterm import text
from iras.planning.validate import validate


def _ids(plan, name, *args):
    return [a.id for a in plan.actions if a.name == name
            and [text(x) for x in a.term.args[:len(args)]] == list(args)]


def test_sussman_is_solved_nonlinearly():
    plan = plan_example(example_rules("blocks"), "sussman")
    assert sorted(a.text for a in plan.actions) == sorted(
        ["unstack(c, a)", "putdown(c)", "pickup(b)", "stack(b, c)", "pickup(a)", "stack(a, b)"])
    v = validate(plan)
    assert v.ok, v.reason
    # the interleaving a linear planner cannot produce: work on on(a, b) (clear a) comes
    # before, and its final step after, the whole of on(b, c)
    (unstack,), (stack_bc,), (stack_ab,) = (_ids(plan, "unstack", "c", "a"),
                                            _ids(plan, "stack", "b", "c"),
                                            _ids(plan, "stack", "a", "b"))
    assert plan.precedes(unstack, stack_bc) and plan.precedes(stack_bc, stack_ab)


def test_tower_from_sussman_start():
    plan = plan_example(example_rules("blocks"), "tower3")
    assert validate(plan).ok


@pytest.mark.parametrize("n", [2, 3, 4, 6])
def test_chain_assembly(n):
    plan = plan_problem(example_rules("assembly"), chain_problem(n))
    names = [a.name for a in plan.actions]
    assert names.count("locate") == n and names.count("pickup") == n
    assert names.count("fixture") == 1 and names.count("assemble") == n - 1
    v = validate(plan, max_states=400_000)
    assert v.ok, v.reason
    # every part is located before it is picked up (the sensory requests)
    for i in range(1, n + 1):
        (loc,), (pick,) = _ids(plan, "locate", f"p{i}"), _ids(plan, "pickup", f"p{i}")
        assert plan.precedes(loc, pick)


@pytest.mark.parametrize("n", [2, 3, 4])
def test_shared_clamp_forces_unfixture_and_order(n):
    plan = plan_problem(example_rules("assembly"), shared_fixture_problem(n))
    names = [a.name for a in plan.actions]
    assert names.count("fixture") == n and names.count("unfixture") == n - 1
    v = validate(plan)
    assert v.ok, v.reason
    # the clamp holds one block at a time: fixture steps are totally ordered, each later one
    # after an unfixture of an earlier block
    fx = [a for a in plan.actions if a.name == "fixture"]
    for a in fx:
        for b in fx:
            if a is not b:
                assert plan.precedes(a.id, b.id) or plan.precedes(b.id, a.id)
    reasons = " ".join(o.reason for o in plan.orderings)
    assert "causal link" in reasons


def test_validator_rejects_a_broken_plan():
    from dataclasses import replace

    plan = plan_example(example_rules("blocks"), "sussman")
    # drop the ordering constraints: some linearisation then fails
    broken = replace(plan, prior_to=())
    v = validate(broken)
    assert not v.ok and "does not hold" in v.reason


ERRORS = [
    ("unknown goal", "nosuch", "unknown goal 'nosuch'"),
    ("no achiever", Struct("flying", ("a",)), "no action achieves flying/1"),
]


@pytest.mark.parametrize("what,goal,message", ERRORS, ids=[e[0] for e in ERRORS])
def test_bad_example_goals(what, goal, message):
    with pytest.raises(PlanningError) as e:
        plan_example(example_rules("blocks"), goal)
    assert message in str(e.value)


def test_unsatisfiable_goal_is_reported_not_endless():
    # on(a, a) cannot hold: the search space is finite only thanks to the limits
    rules = example_rules("blocks")
    from iras.planning.problem import example_problem

    pr = example_problem(rules, Struct("on", ("a", "a")))
    with pytest.raises(PlanningError) as e:
        plan_problem(rules, Problem(pr.name, pr.goals, pr.init, pr.goal_term), None,
                     Limits(max_nodes=3000, max_steps=12))
    assert "limit" in str(e.value) or "cannot achieve" in str(e.value)
