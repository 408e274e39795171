"""The shipped actions' compute steps run in a session (geometry + kb facts + helper clauses)
for the Sec. VII task, giving the label sets the planner needs (grasp_1, grasp_2, fpos_0/1)."""

from __future__ import annotations

import pytest

from iras.dsl import load_rules, session
from iras.logic.terms import Struct, Var, list_to_python
from iras.logic.unify import rename

pytest.importorskip("iras.geometry.predicates")

# action -> its goal (or action name) bound for the Sec. VII peg-in-hole task
BINDINGS = {
    "fixture": "fixtured(block, clamp, [seat-f6, fixed_jaw-f1], _, _)",
    "unfixture": "available(clamp, yes)",
    "pickup": "holding(block, _, _)",
    "putdown": "on_table(peg, _)",
    "locate": "located(peg, _)",
}


@pytest.fixture(scope="module")
def eng():
    e = session()
    assert e.geometry_loaded
    return e


@pytest.fixture(scope="module")
def rs():
    return load_rules()


def run_computes(eng, action, pattern_text: str, extra=()):
    """Bind the action's goal to the pattern, run its compute steps; return the outputs."""
    mapping: dict = {}
    goal = rename(action.satisfies, mapping)
    steps = [rename(c.goal, mapping) for c in action.computations]
    outs = {n: rename(v, mapping) for n, v in action.varnames.items()}
    pattern, _ = eng.parse_goal(pattern_text)
    conj = Struct("=", (goal, pattern))
    for g in list(extra) + steps:
        conj = Struct(",", (conj, rename(g, mapping) if g in extra else g))
    names = {n: v for n, v in outs.items() if type(v) is Var}
    sols = list(eng.query_terms(conj, names))
    assert sols, f"the compute steps of {action.name} fail for {pattern_text}"
    return sols[0]


@pytest.mark.parametrize("name", sorted(BINDINGS))
def test_compute_steps_run(eng, rs, name):
    out = run_computes(eng, rs.action(name), BINDINGS[name])
    for c in rs.action(name).computations:
        for o in c.outputs:
            var = next(n for n, v in rs.action(name).varnames.items() if v is o)
            assert type(out[var]) is not Var, (name, c.label, var)


def test_fixture_label_sets(eng, rs):
    out = run_computes(eng, rs.action("fixture"), BINDINGS["fixture"])
    grasp_2 = list_to_python(out["OkGrasps"])
    assert grasp_2 and all(str(g).startswith("block_g") for g in grasp_2)
    assert out["Wo"] == pytest.approx(0.08)
    assert out["ApproachPt"] == "clamp"


def test_assemble_label_set(eng, rs):
    a = rs.action("assemble")
    goal_text = eng.once("goal(peg_in_hole, G)")
    assert goal_text is not None
    sols = list(eng.query_terms("goal(peg_in_hole, G)", None))
    assert sols
    mapping: dict = {}
    goal = rename(a.satisfies, mapping)
    steps = [rename(c.goal, mapping) for c in a.computations]
    g, vn = eng.parse_goal("goal(peg_in_hole, G)")
    conj = Struct(",", (g, Struct("=", (vn["G"], goal))))
    for s in steps:
        conj = Struct(",", (conj, s))
    ok = rename(a.varnames["OkGrasps"], mapping)
    sol = list(eng.query_terms(conj, {"OkGrasps": ok, "Mate": rename(a.varnames["Mate"],
                                                                      mapping)}))
    assert sol, "assemble's compute steps fail for the Sec. VII goal"
    assert sol[0]["Mate"] == "peg_in_hole"
    grasp_1 = list_to_python(sol[0]["OkGrasps"])
    assert grasp_1 and all(str(x).startswith("peg_g") for x in grasp_1)


def test_declared_foreign_predicates_are_registered(eng):
    from iras.dsl.semantics import engine_predicates
    from iras.dsl.vocabulary import FOREIGN

    missing = set(FOREIGN) - engine_predicates(eng)
    assert not missing, missing
