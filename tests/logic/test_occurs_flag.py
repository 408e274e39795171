"""The occurs_check flag (issue 19.3): false (no check), true (fail), error (raise), as SWI-Prolog.

Every row was checked against SWI-Prolog 9.0.4 (swipl, set_prolog_flag(occurs_check, F)).
"""

import pytest

from iras.logic import Engine, PrologError

PROGRAM = """
p(X, f(X)).
q(X, X).
r([H|T], [H|T]).
s(X, Y) :- X = f(Y).
:- dynamic d/2.
d(X, g(X)).
"""

YES, NO = True, False
OC = "occurs_check"
# (goal, result with false, with true, with error); a string is the formal of the error raised
ROWS = [
    ("X = f(X)", YES, NO, OC),
    ("p(Y, Y)", YES, NO, OC),                      # head unification
    ("q(Z, f(Z))", YES, NO, OC),
    ("A = f(B), B = A", YES, NO, OC),
    ("A = A", YES, YES, YES),
    ("f(A, B) = f(B, g(A))", YES, NO, OC),
    ("X = [a|T], T = X", YES, NO, OC),
    ("X = f(Y), Y = g(X)", YES, NO, OC),
    ("s(A, A)", YES, NO, OC),                      # in a clause body
    ("d(A, A)", YES, NO, OC),                      # a dynamic predicate's head
    ("r(L, [a|L])", YES, NO, OC),
    ("X = f(_)", YES, YES, YES),
    ("X = f(Y, Y)", YES, YES, YES),
    ("unify_with_occurs_check(X, f(X))", NO, NO, NO),
    ("copy_term([X], [f(X)])", YES, YES, YES),
    ("findall(X, member(X, [a]), [X|_])", YES, YES, YES),
    ("X \\= f(X)", NO, YES, OC),
    ("\\+ X = f(X)", NO, YES, OC),
    ("unifiable(X, f(X), _)", YES, NO, OC),
    ("X =.. [f, X]", YES, NO, OC),
    ("length(L, 2), L = [a|L]", NO, NO, NO),
    ("catch(X = f(X), error(occurs_check(V, T), _), (T = f(W), W == V))", YES, NO, YES),
]


def _result(flag: str, goal: str):
    e = Engine()
    e.consult_text(PROGRAM)
    e.once(f"set_prolog_flag(occurs_check, {flag})")
    try:
        return e.solve_once(e.parse_goal(goal)[0], max_inferences=100_000)  # no conversion
    except PrologError as err:
        formal = err.term.args[0]
        return getattr(formal, "name", formal)


@pytest.mark.parametrize("goal,off,on,error", ROWS, ids=[r[0] for r in ROWS])
def test_occurs_check_flag(goal, off, on, error):
    assert (_result("false", goal), _result("true", goal), _result("error", goal)) == \
        (off, on, error)


def test_error_names_the_variable_and_the_term():
    e = Engine()
    e.once("set_prolog_flag(occurs_check, error)")
    sol = e.once("catch(f(A, B) = f(B, g(A)), error(E, C), true), "
                 "E = occurs_check(V, T), T = g(W), W == V, C = context((=)/2, _)")
    assert sol is not None


def test_flag_back_to_false_makes_cycles_again_and_clauses_compiled():
    e = Engine()
    e.consult_text(PROGRAM)
    assert e.once("set_prolog_flag(occurs_check, true), \\+ p(Y, Y)") is not None
    assert e.m.occurs_check
    assert e.once("set_prolog_flag(occurs_check, false), p(_Y, _Y), cyclic_term(_Y)") == {}
    assert not e.m.occurs_check and "unify" not in e.m.__dict__
    assert e.once("current_prolog_flag(occurs_check, F)") == {"F": "false"}


def test_clauses_loaded_while_the_flag_is_on_are_checked():
    e = Engine()
    e.once("set_prolog_flag(occurs_check, true)")
    e.consult_text("later(X, h(X)).")
    assert e.once("later(Y, Y)") is None
    assert e.once("later(a, Y), Y == h(a)") is not None


def test_bad_flag_value_is_a_domain_error():
    e = Engine()
    with pytest.raises(PrologError, match="domain_error"):
        e.once("set_prolog_flag(occurs_check, maybe)")


def test_recursion_runs_with_the_flag_on():
    e = Engine()
    e.once("set_prolog_flag(occurs_check, error)")
    sol = e.once("numlist(1, 300, L), append(L, [x], M), length(M, N), "
                 "msort(M, S), last(S, Z)")
    assert sol["N"] == 301 and sol["Z"] == "x"
