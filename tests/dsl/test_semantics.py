"""Semantic checks: every problem reported, each located, with the right message."""

from __future__ import annotations

import pytest
from dsl_cases import MINI

from iras.dsl import RuleSemanticError, load_rules


def problems(src: str):
    try:
        rs = load_rules(text=src, name="t.rules")
    except RuleSemanticError as e:
        return e.problems
    return list(rs.warnings)


def sub(old: str, new: str) -> str:
    assert old in MINI
    return MINI.replace(old, new, 1)


# (source, severity, line, column, text the message must contain)
ROWS = [
    (sub("[holding(Object, Grasp, Location)], [], [])",
         "[holding(Object, Grasp, Location)], [membr(Grasp, Gs)], [])"),
     "error", 12, 61, "unknown predicate membr/2; did you mean member/2?"),
    (sub("[holding(Object, Grasp, Location)], [], [])",
         "[holding(Object, Grasp, Location)], [], [reachable(Grasp, Location)])"),
     "error", 12, 65, "reachable/2 has the wrong number of arguments (known: reachable/3)"),
    (sub("[holding(Object, Grasp, Location)]", "[holdng(Object, Grasp, Location)]"),
     "error", 12, 25, ("condition holdng/3: no action adds it and it is not a state fact; did "
     "you mean holding/3?")),
    (sub("[holding(Object, Grasp, Location)]", "[holding(Object, Grasp)]"),
     "error", 12, 25, "condition holding/2 has the wrong number of arguments"),
    (sub("    release(Object)", "    release(Object, Other)"),
     "error", 10, 21, "variable Other in the action name is bound by nothing"),
    (sub("    gripper(closed)\n", "    gripper(Mode)\n"),
     "error", 16, 13, "variable Mode in the delete list is bound by nothing"),
    (sub("    gripper(open)\ndelete", "    gripper(Wide)\ndelete"),
     "error", 14, 13, "variable Wide in the add list is bound by nothing"),
    (sub("    goal(G1, ActionId, [holding(Object, Grasp, Location)], [], [])",
         "    goal(G1, ActionId, [holding(Object, Grasp, Location)], [], [])\n    holding(x)"),
     "error", 13, 5, "a precondition must be goal(G, ActionId, Conditions"),
    (sub("[holding(Object, Grasp, Location)], [], [])",
         "[holding(Object, Grasp, Location)], nolist, [])"),
     "error", 12, 5, "must be lists"),
    (sub("        ActionId, G1\n", "        ActionId, g1\n"),
     "error", 5, 19, "an identifier must be a variable, not g1"),
    (sub("    ActionId\naction name", "    the_id\naction name"),
     "error", 8, 5, "action id must be a variable"),
    (sub("add list:\n    gripper(open)", "add list:\n    gripper(shut)"),
     "error", 3, 9, "no entry of the add list unifies with the goal gripper(open)"),
    (sub("        ActionId, G1\n", "        ActionId, G1, Spare\n"),
     "warning", 5, 23, "singleton variable Spare"),
    (sub("goal(G1, ActionId,", "goal(G1, Other,"), "error", 12, 5,
     "the second argument of goal/5 must be the action id ActionId, not Other"),
    (sub("goal(G1, ActionId,", "goal(g1, ActionId,"), "error", 12, 5,
     "a goal id must be a variable, not g1"),
    (sub("        ActionId, G1\n", "        ActionId\n"), "warning", 12, 10,
     "goal id G1 is not among the generated identifiers"),
    (MINI + MINI, "error", 27, 5, "duplicate action 'release' (first defined at t.rules:1)"),
    (MINI.replace("        ActionId, G1\n", "        ActionId, G1\n    compute the width:\n"
         "        W\n        by widht(Object, W)\n") + "Prolog:\nwidth(_, 0.01).\n",
     "error", 8, 12, "unknown predicate widht/2; did you mean width/2?"),
    (sub("        ActionId, G1\n", "        ActionId, G1\n    compute the grasps:\n"
         "        Gs, W\n        by grasps(Object, Gs)\n"),
     "error", 7, 13, "output W of 'compute the grasps' is not an argument of the call"),
    (MINI + "Prolog:\nhelper(X) :- atom_lenght(X, _).\n", "error", 19, 14,
     "in a clause body: unknown predicate atom_lenght/2; did you mean atom_length/2?"),
    (MINI + "Prolog:\ntest(t) :- acton(release, _).\n", "error", 19, 12,
     "in test t: unknown predicate acton/2; did you mean action/2?"),
    (MINI + "Prolog:\nhelper(L) :- X^member(X, L).\n", "error", 19, 16,
     "V^Goal is only the goal of bagof/3, setof/3 or aggregate_all/3"),
]


@pytest.mark.parametrize("src,sev,line,col,msg", ROWS, ids=[str(i) for i in range(len(ROWS))])
def test_problem_is_reported_and_located(src, sev, line, col, msg):
    found = problems(src)
    hits = [p for p in found if msg in p.message]
    assert hits, "\n".join(p.located() for p in found)
    p = hits[0]
    assert (p.severity, p.path, p.line, p.column) == (sev, "t.rules", line, col), p.located()


def test_the_mini_action_is_clean():
    assert problems(MINI) == []


def test_caret_goals_of_bagof_and_setof_are_walked_not_flagged():
    clean = MINI + "Prolog:\nhelper(L, S) :- setof(X, Y^member(X-Y, L), S).\n"
    assert problems(clean) == []
    typo = MINI + "Prolog:\nhelper(L, S) :- bagof(X, Y^Z^membr(X-Y-Z, L), S).\n"
    assert any("unknown predicate membr/2" in p.message for p in problems(typo))


def test_every_problem_not_only_the_first():
    src = sub("[holding(Object, Grasp, Location)], [], [])",
              "[holdng(Object, Grasp, Location)], [membr(Grasp, Gs)], [reachable(Grasp)])")
    src = src.replace("    release(Object)", "    release(Object, Other)")
    with pytest.raises(RuleSemanticError) as ei:
        load_rules(text=src, name="t.rules")
    msgs = [p.message for p in ei.value.problems if p.severity == "error"]
    assert len(msgs) >= 4, msgs
    assert "and 3 more errors" in ei.value.message or len(msgs) > 4
    # sorted by position, each line GNU-style
    pos = [(p.line, p.column) for p in ei.value.problems]
    assert pos == sorted(pos)
    for p in ei.value.problems:
        assert p.located().startswith(f"t.rules:{p.line}:{p.column}: {p.severity}: ")


def test_warnings_do_not_fail_the_load():
    rs = load_rules(text=sub("        ActionId, G1\n", "        ActionId, G1, Spare\n"),
                    name="t.rules")
    assert [w.severity for w in rs.warnings] == ["warning"]


def test_underscore_variables_are_not_singletons():
    assert problems(sub("        ActionId, G1\n", "        ActionId, G1, _Spare\n")) == []


def test_the_shipped_rules_are_clean():
    rs = load_rules()
    assert sorted(a.name for a in rs.actions) == ["assemble", "assemble_onto", "fixture",
                                                 "locate", "pickup", "push", "putdown", "reclamp",
                                                 "unfixture"]
    assert rs.warnings == ()
