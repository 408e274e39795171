"""setup_call_catcher_cleanup/4, setup_call_cleanup/3 and call_cleanup/2 (SWI semantics).

Each row gives a goal, the variable read over all its solutions, and the Catcher values the
cleanup logged (in order); the expected rows were checked against SWI-Prolog 9.
"""

from __future__ import annotations

import sys

import pytest

PROGRAM = """
:- dynamic seen/1.
log(X) :- assertz(seen(X)).
scc(G, C) :- setup_call_catcher_cleanup(true, G, C, log(C)).
in_clause(X) :- scc(member(X, [a, b, c]), _), X == b, !.
no_cut(X) :- scc(member(X, [a, b, c]), _), X == b.
loop :- loop.
% N nested cleanup records, each around a goal with a choicepoint left
nest(0) :- !.
nest(N) :- N1 is N - 1, setup_call_cleanup(true, (nest(N1) ; true), log(x)).
% N nested deterministic calls, each exiting at once
dnest(0) :- !.
dnest(N) :- N1 is N - 1, setup_call_cleanup(true, dnest(N1), true).
"""

S = "setup_call_catcher_cleanup"

CASES = [
    # deterministic exit
    (f"{S}(true, true, C, log(C))", "C", ["exit"], ["exit"]),
    (f"{S}(true, X = done, C, Y = done)", "Y", ["done"], []),
    (f"{S}(true, X = done, C, Y = done)", "C", ["exit"], []),
    # the last solution of member/2 is deterministic (first-argument indexing, as SWI)
    ("scc(member(X, [a, b]), C), var(C)", "X", ["a"], ["exit"]),
    ("findall(X, scc(member(X, [a, b, c]), _), L)", "L", ["[a,b,c]"], ["exit"]),
    ("scc((X = 1 ; X = 2), _)", "X", ["1", "2"], ["exit"]),
    # records that are already dead (an exited catch/3, a soft-cut's else) do not count
    ("scc(catch(true, _, true), C)", "C", ["exit"], ["exit"]),
    ("scc(catch(member(X, [1, 2]), _, true), C), C == exit", "X", ["2"], ["exit"]),
    ("findall(X, scc((member(X, [1, 2]) *-> true ; true), _), L)", "L", ["[1,2]"], ["exit"]),
    # failure
    ("scc(fail, _)", "X", [], ["fail"]),
    ("scc(member(X, []), _)", "X", [], ["fail"]),
    ("scc((member(X, [a, b]), X == c), _)", "X", [], ["fail"]),
    # cut: by a clause's cut, an if-then-else condition, negation, once/1
    ("scc(member(X, [a, b]), C), !", "C", ["!"], ["!"]),
    ("in_clause(X)", "X", ["b"], ["!"]),
    ("no_cut(X)", "X", ["b"], ["exit"]),
    ("(scc(member(X, [a, b, c]), _), X == b -> R = y ; R = n)", "R", ["y"], ["!"]),
    ("\\+ scc(member(_, [a, b]), _)", "X", [], ["!"]),
    ("once(scc(member(X, [a, b]), _))", "X", ["a"], ["!"]),
    (f"{S}(S = done, member(A, [a, b]), C, Cl = done), var(Cl), var(C), !", "Cl", ["done"],
     []),
    (f"{S}(S = done, member(A, [a, b]), C, Cl = done), var(Cl), var(C), !", "C", ["!"], []),
    # exceptions: inside Goal, and after Goal exited with choicepoints
    ("catch(scc(throw(egg), _), E, true)", "E", ["egg"], ["exception(egg)"]),
    ("catch((scc(member(_, [a, b]), _), throw(x)), E, true)", "E", ["x"],
     ["external_exception(x)"]),
    ("catch((scc(member(_, [1, 2]), _), scc(member(_, [1, 2]), _), throw(x)), E, true)", "E",
     ["x"], ["external_exception(x)", "external_exception(x)"]),
    ("catch((scc(member(_, [1, 2]), _), scc(throw(x), _)), E, true)", "E",
     ["x"], ["exception(x)", "external_exception(x)"]),
    ("catch(scc(scc(throw(e), _), _), E, true)", "E", ["e"],
     ["exception(e)", "exception(e)"]),
    ("catch(scc(atom_length(_, _), _), error(E, _), true)", "E", ["instantiation_error"],
     ["exception(error(instantiation_error,context(atom_length/2,_)))"]),
    # Catcher does not unify: no cleanup
    (f"{S}(true, true, fail, log(ran))", "X", ["_"], []),
    (f"{S}(true, fail, exit, log(ran))", "X", [], []),
    (f"{S}(true, true, exit, log(ran))", "X", ["_"], ["ran"]),
    # Cleanup runs as once/1; its failure is ignored
    ("setup_call_cleanup(true, true, (Y = 1 ; Y = 2))", "Y", ["1"], []),
    (f"{S}(true, true, C, fail)", "C", ["exit"], []),
    ("setup_call_cleanup(true, member(X, [1, 2]), member(Y, [a, b])), nonvar(Y)", "X",
     ["2"], []),
    # Setup runs once, first; its bindings stay
    ("setup_call_cleanup((S = 1 ; S = 2), G = 2, C = 3), L = [S, G, C]", "L", ["[1,2,3]"], []),
    (f"{S}(fail, log(goal), _, log(cleanup))", "X", [], []),
    (f"catch({S}(throw(s), log(goal), _, log(cleanup)), E, true)", "E", ["s"], []),
    # call_cleanup/2
    ("call_cleanup(member(X, [1, 2]), log(done))", "X", ["1", "2"], ["done"]),
    ("call_cleanup(member(X, [1, 2]), log(done)), !", "X", ["1"], ["done"]),
]

# errors: Cleanup's own errors propagate, unless an exception is already unwinding
ERRORS = [
    (f"{S}(true, true, _, throw(egg))", "egg", []),
    (f"{S}(true, fail, _, throw(egg))", "egg", []),
    (f"{S}(true, member(_, [a, b]), _, throw(egg)), !", "egg", []),
    (f"{S}(true, throw(a), _, throw(b))", "a", []),
    (f"{S}(true, throw(a), C, (log(C), throw(b)))", "a", ["exception(a)"]),
    (f"{S}(true, _, _, true)", "instantiation_error", []),
    (f"{S}(true, true, _, _)", "instantiation_error", []),
    (f"{S}(_, true, _, true)", "instantiation_error", []),
    (f"{S}(true, 1, _, true)", "type_error(callable,1)", []),
    (f"{S}(true, true, _, 1)", "type_error(callable,1)", []),
    (f"{S}(log(setup), (fail ; 1), _, true)", "type_error(callable,(fail;1))", []),
    ("setup_call_cleanup(1, true, true)", "type_error(callable,1)", []),
    ("call_cleanup(true, 1)", "type_error(callable,1)", []),
    ("call_cleanup(_, true)", "instantiation_error", []),
]


@pytest.fixture
def e(engine):
    engine.consult_text(PROGRAM)
    return engine


def _log(e) -> list[str]:
    from iras.logic.writer import term_to_text

    return [term_to_text(s["X"], quoted=True) for s in e.query_terms("retract(seen(X))")]


def _texts(e, goal, var):
    from iras.logic.writer import term_to_text

    vals = []
    for sol in e.query_terms(goal):
        v = sol.get(var)
        t = "_" if v is None else term_to_text(v, quoted=True)
        vals.append("_" if t.startswith("_G") else t)
    return vals


def _norm(xs):
    import re

    return [re.sub(r"_G?\d+", "_", x) for x in xs]


@pytest.mark.parametrize("goal,var,expected,log", CASES)
def test_cleanup(e, goal, var, expected, log):
    assert _texts(e, goal, var) == expected
    assert _norm(_log(e)) == log
    assert e.m.ncleanup == 0


@pytest.mark.parametrize("goal,formal,log", ERRORS)
def test_cleanup_errors(e, error_of, goal, formal, log):
    assert error_of(e, goal) == formal
    assert _norm(_log(e)) == log
    assert e.m.ncleanup == 0


def test_closing_a_query_counts_as_a_cut(e):
    """A query closed after a solution (Engine.once) runs the cleanup with `!`, while the
    query's bindings are still in place."""
    assert e.once("scc(member(X, [a, b]), C)")["X"] == "a"
    assert _log(e) == ["!"]
    gen = e.query("setup_call_catcher_cleanup(true, member(X, [1, 2]), C, log(X-C))")
    assert next(gen)["X"] == 1
    gen.close()
    assert _log(e) == ["1-!"]
    assert e.m.ncleanup == 0


def test_a_limit_runs_the_cleanup(e):
    from iras.logic import PrologError

    with pytest.raises(PrologError):
        e.once("scc(loop, _)", max_inferences=2000)
    assert _norm(_log(e)) == ["exception(error(resource_error(inferences),_))"]
    assert e.m.ncleanup == 0
    assert e.once("X = 1") == {"X": 1}  # the engine stays usable


def test_many_records_cut_at_once_and_deep_nesting(e):
    """Thousands of cleanup records, cut by one cut or exited one by one, with a small
    Python recursion limit: nothing recurses per record."""
    old = sys.getrecursionlimit()
    sys.setrecursionlimit(200)
    try:
        assert e.once("nest(3000), !, aggregate_all(count, seen(x), N)") == {"N": 3000}
        assert e.m.ncleanup == 0
        e.once("retractall(seen(_))")
        assert e.once("findall(x, nest(300), L), length(L, N), aggregate_all(count, seen(x), "
                      "K)") == {"L": ["x"] * 301, "N": 301, "K": 300}
        assert e.once("dnest(5000)") == {}
        assert e.m.ncleanup == 0
    finally:
        sys.setrecursionlimit(old)


def test_cut_without_cleanup_records_is_unchanged(e):
    """The cut fast path: with no live record, cuts do not look for any."""
    assert e.m.ncleanup == 0
    assert e.once("in_clause(X), retractall(seen(_)), member(Y, [1, 2]), !") == {"X": "b",
                                                                                 "Y": 1}
