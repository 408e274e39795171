"""Relaxed reachability (delete lists ignored) answers unsolvable goals before the search."""

import pytest

from iras.dsl.loader import load_rules
from iras.logic.terms import Struct, mklist
from iras.planning.api import plan_problem
from iras.planning.errors import PlanningError
from iras.planning.examples import chain_problem, example_rules, shared_fixture_problem
from iras.planning.planner import Problem
from iras.planning.problem import example_problem
from iras.planning.relaxed import reachability


def S(name, *args):
    return Struct(name, tuple(args))


def problem(goals, init):
    return Problem("t", tuple(goals), tuple(init), mklist(list(goals)))


MOVE = """
Rule:
    to satisfy the goal:
        at(X)
    generate unique identifiers for:
        Id, G
Template:
action id:
    Id
action name:
    move(Y, X)
preconditions:
    goal(G, Id, [at(Y), road(Y, X)], [X \\== Y], [])
add list:
    at(X)
delete list:
    at(Y)
"""


@pytest.fixture(scope="module")
def move_rules(tmp_path_factory):
    p = tmp_path_factory.mktemp("relaxed") / "move.rules"
    p.write_text(MOVE, encoding="utf-8")
    return load_rules(str(p), check=False)


CHAIN5 = problem([S("mated", "p5", "p1")], chain_problem(4).init)
ASSEMBLY_ROWS = [
    # problem, unreachable condition (None: reachable), needed by
    (chain_problem(4), None, None),
    (shared_fixture_problem(2), None, None),
    (CHAIN5, "on_table(p5)", "locate(p5)"),
    (problem([S("fixtured", "p1", "vice")], chain_problem(2).init), "available(vice)",
     "fixture(p1, vice)"),
    (problem([S("inserted", "p1", "p2", "jig")], [S("available", "jig")]), "on_table(p2)",
     "locate(p2)"),
]


@pytest.mark.parametrize("prob, cond, needed_by", ASSEMBLY_ROWS)
def test_assembly_reachability(prob, cond, needed_by):
    r = reachability(example_rules("assembly"), prob)
    assert r.complete
    if cond is None:
        assert r.ok and r.unreachable is None
    else:
        assert not r.ok
        assert (r.unreachable.condition, r.unreachable.needed_by) == (cond, needed_by)
        assert cond in r.message and needed_by in r.message


def test_blocks_goals_are_reachable():
    rules = example_rules("blocks")
    for g in ("sussman", "tower3"):
        assert reachability(rules, example_problem(rules, g)).ok


MOVE_ROWS = [
    ([S("at", "c")], [S("at", "a"), S("road", "a", "b"), S("road", "b", "c")], None),
    ([S("at", "d")], [S("at", "a"), S("road", "a", "b"), S("road", "c", "d")], "road(_, c)"),
    # the static constraint X \== Y: a loop road does not move the robot anywhere new
    ([S("at", "b")], [S("at", "a"), S("road", "a", "a"), S("road", "b", "b")], "at(b)"),
    ([S("at", "b")], [S("at", "a")], "road(_, b)"),
]


@pytest.mark.parametrize("goals, init, cond", MOVE_ROWS)
def test_move_reachability(move_rules, goals, init, cond):
    r = reachability(move_rules, problem(goals, init))
    assert r.ok == (cond is None), r.message
    if cond is not None:
        assert r.unreachable.condition == cond


def test_a_limit_leaves_the_answer_to_the_search(move_rules):
    init = [S("at", "n0")] + [S("road", f"n{i}", f"n{i + 1}") for i in range(30)]
    r = reachability(move_rules, problem([S("at", "n99")], init), max_facts=10)
    assert r.ok and not r.complete and "10 facts" in r.reason


def test_planner_answers_unreachable_before_searching():
    with pytest.raises(PlanningError) as e:
        plan_problem(example_rules("assembly"), CHAIN5)
    assert e.value.reason == "unreachable"
    assert "on_table(p5)" in str(e.value) and "locate(p5)" in str(e.value)
