"""Clause bodies compiled to frames (compile.py): if-then-else, disjunction, negation, arithmetic
after a call, arg/3 and X = T aliasing give the answers the interpreted constructs give."""

from __future__ import annotations

import pytest

from iras.logic import Engine

PROGRAM = r"""
q(1). q(2). q(3).
ite(X, R) :- q(X), ( X > 1 -> R = big ; R = small ).
ite_cut_then(R) :- q(X), ( X > 1 -> !, R = X ; fail ).
ite_cut_else(R) :- q(X), ( X > 5 -> R = X ; !, R = none(X) ).
ite_no_else(X) :- q(X), ( X =:= 2 -> true ).
nested(X, R) :- q(X), ( X =:= 1 -> R = one ; X =:= 2 -> R = two ; R = many ).
cond_first(R) :- ( q(X) -> R = X ; R = none ).
cond_cut_local(R) :- ( q(X), ! -> R = X ; R = none ).
or(X) :- ( q(X) ; X = 9 ).
or_cut(X) :- ( q(X), X > 1, ! ; X = 9 ).
neg(X) :- q(X), \+ X = 2.
neg_bind(R) :- \+ \+ (R = bound), var(R).
arith(X, Y) :- q(X), Y is X * 10 - 1.
arith_cmp(X) :- q(X), X >= 2, X < 3.
arith_err(Y) :- q(_), Y is foo + 1.
arith_big(Y) :- q(1), Y is 2 ** 70 + 1.
argx(N, A) :- q(_), arg(N, f(a, b, c), A).
arg_var(L) :- findall(N-A, (q(1), arg(N, g(x, y), A)), L).
alias(X, Y) :- Z = f(X), Y = Z.
alias_cyclic(R) :- Y = f(Y), Y = f(Z), ( Z == Y -> R = cyclic ; R = not_cyclic ).
head_repeat(X, X).
in_findall(L) :- findall(X-R, ite(X, R), L).
star(X, Y) :- nonvar(Y), Y = star(X), !, q(X).
unify_cut(X, Y) :- X = Y, !.
unify_cut(_, _).
wake_before_cut(R) :- freeze(V, fail), ( unify_cut(V, 1) -> R = second_clause ; R = none ).
wake_runs(R) :- freeze(V, R = woke), unify_cut(V, 1).
catch_in_cond(R) :- catch(( q(X), X > 1, throw(found(X)) -> R = no ; R = no ), found(Y), R = Y).
"""

ROWS = [
    # (goal, expected value of R as text, or an error functor name)
    ("findall(X-R, ite(X, R), L), R0 = L", "[1-small,2-big,3-big]"),
    ("findall(R, ite_cut_then(R), R0)", "[2]"),
    ("findall(R, ite_cut_else(R), R0)", "[none(1)]"),
    ("findall(X, ite_no_else(X), R0)", "[2]"),
    ("findall(X-R, nested(X, R), R0)", "[1-one,2-two,3-many]"),
    ("findall(R, cond_first(R), R0)", "[1]"),
    ("findall(R, cond_cut_local(R), R0)", "[1]"),
    ("findall(X, or(X), R0)", "[1,2,3,9]"),
    ("findall(X, or_cut(X), R0)", "[2]"),
    ("findall(X, neg(X), R0)", "[1,3]"),
    ("findall(R, neg_bind(R), L), length(L, R0)", "1"),
    ("findall(X-Y, arith(X, Y), R0)", "[1-9,2-19,3-29]"),
    ("findall(X, arith_cmp(X), R0)", "[2]"),
    # (SWI-Prolog writes the context as system:(is)/2: iras has no modules there)
    ("catch(arith_err(_), error(E, context(C, _)), true), R0 = E-C",
     "type_error(evaluable,foo/0)-(is)/2"),
    ("arith_big(R0)", "1180591620717411303425"),
    ("findall(A, argx(2, A), R0)", "[b,b,b]"),
    ("findall(A, argx(0, A), R0)", "[]"),
    ("catch(argx(-1, _), error(E, _), true), R0 = E", "domain_error(not_less_than_zero,-1)"),
    ("catch(argx(x, _), error(E, _), true), R0 = E", "type_error(integer,x)"),
    ("arg_var(R0)", "[1-x,2-y]"),
    ("alias(1, R0)", "f(1)"),
    ("alias_cyclic(R0)", "cyclic"),
    ("findall(X, head_repeat(f(X), f(1)), R0)", "[1]"),
    ("in_findall(R0)", "[1-small,2-big,3-big]"),
    ("catch_in_cond(R0)", "2"),
    ("star(R0, star(3))", "3"),
    ("( star(_, foo) -> R0 = yes ; R0 = no )", "no"),
    ("wake_before_cut(R0)", "second_clause"),
    ("wake_runs(R0)", "woke"),
]


@pytest.fixture(scope="module")
def engine(tmp_path_factory):
    path = tmp_path_factory.mktemp("compiled") / "p.pl"
    path.write_text(PROGRAM)
    e = Engine()
    e.consult(str(path))
    return e


@pytest.mark.parametrize(("goal", "want"), ROWS, ids=[r[0] for r in ROWS])
def test_compiled_body(engine, goal, want):
    sol = engine.once(f"{goal}, format(atom(T), '~q', [R0])")
    assert sol is not None, goal
    assert str(sol["T"]) == want
