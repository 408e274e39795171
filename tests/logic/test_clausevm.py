"""Clauses run as compiled clausevm trees give the answers of compile.py's generated Python."""

from __future__ import annotations

import pytest

from iras.logic import Engine, compile_tree, compiled

PROGRAM = r"""
h(a, 1, 2.5, "s", [x|T], T).
h(f(X, g(X, Y)), Y, Y, Z, Z, k).
h([A, B|C], p(C, B, A), q(_, _), r(D, D), s, t).
deep(f(g(h(i(j(X))))), X).
col(a, red). col(b, blue). col(c, red). col(d, 1). col(e, "red").
num(x, 1). num(y, 1.0). num(z, 2). num(w, one).
big(f(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24,
      25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46,
      47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66)).
bigvar(f(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23,
         24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45,
         46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, X), X).
ar(X, Y) :- Y is X * 2 + 1 - 3.
ar(X, Y) :- X > 1, Y is -X.
big_mul(X, Y) :- Y is X * X * X.
cmp(X, R) :- X =:= 2, !, R = two.
cmp(X, R) :- X =\= 2, X >= 0, X =< 9, R = small.
cmp(_, other).
ty(X, R) :- atom(X), !, R = atom.
ty(X, R) :- var(X), !, R = var.
ty(X, R) :- integer(X), !, R = integer.
ty(X, R) :- float(X), !, R = float.
ty(X, R) :- compound(X), !, R = compound.
ty(_, other).
eqs(X, Y, R) :- X == Y, !, R = same.
eqs(X, Y, R) :- X @< Y, !, R = less.
eqs(_, _, greater).
al(X, R) :- Y = f(X, Z), Z = 3, R = Y.
ctl(X, R) :- ( X > 1 -> R = big ; X < 0 -> R = neg ; R = small ).
ctl2(X, R) :- ( \+ X = a, R = not_a ; R = any ).
calls(G, R) :- G, R = yes.
calls(_, no).
woke(R) :- freeze(V, R = woke), h(V, _, _, _, _, _).
woke2(R) :- freeze(V, R = woke2), unif(V, 1).
unif(X, X) :- !.
err(Y) :- Y is foo + 1.
ages(Is) :- order(f(A, _, B), g(_, A, C), Is), C = B.
order(X, Y, Is) :- term_variables(X-Y, Vs), msort(Vs, S),
    findall(I, (member(V, S), nth1(I, Vs, W), W == V), Is).
chain(A, B, C) :- A = B, B = C.
k(1).
s(f(1)).
hop(X, R) :- ( k(X) -> R = k ; s(X) -> R = s ; unif(X, 3) -> R = three ; ty(X, R) ).
"""

GOALS = [
    "findall(A-B-C-D-E-F, h(A, B, C, D, E, F), R0)",
    "findall(B-F, h([1, 2, 3], B, _, _, _, F), R0)",
    "findall(F, h(f(1, g(1, 2)), 2, 2, z, z, F), R0)",
    "findall(F, h(f(1, g(2, 2)), 2, 2, z, z, F), R0)",
    "findall(X, deep(f(g(h(i(j(7))))), X), R0)",
    "findall(X, col(X, red), R0)",
    "findall(X, num(X, 1), R0)",
    "findall(X, num(X, 1.0), R0)",
    "numlist(1, 66, L), T =.. [f|L], findall(x, big(T), R0)",
    "bigvar(T, x), arg(65, T, R0)",
    "findall(Y, ar(5, Y), R0)",
    "findall(Y, ar(2.5, Y), R0)",
    "big_mul(100000000000000000000, R0)",
    "findall(X-R, (member(X, [2, 5, 12, -1, 2.0]), cmp(X, R)), R0)",
    "findall(R, (member(X, [a, _, 1, 1.5, f(x), \"s\"]), ty(X, R)), R0)",
    "findall(R, (member(X-Y, [a-a, a-b, b-a, 1-a]), eqs(X, Y, R)), R0)",
    "al(1, R0)",
    "findall(R, (member(X, [2, -3, 0]), ctl(X, R)), R0)",
    "findall(R, (member(X, [a, b]), ctl2(X, R)), R0)",
    "findall(R, calls(true, R), L1), findall(R, calls(fail, R), L2), R0 = L1-L2",
    # bindings two links long (B and C bound to A, A to the value) reach each dereference
    CHAINS := "chain(A, B, C), C = 2, hop(A, R1), hop(B, R2), hop(C, R3), R0 = [R1, R2, R3]",
    "chain(A, B, C), C = f(2), hop(A, R1), hop(B, R2), hop(C, R3), R0 = [R1, R2, R3]",
    "chain(A, B, C), C = 1.5, hop(A, R1), hop(B, R2), hop(C, R3), R0 = [R1, R2, R3]",
    "woke(R0)",
    "woke2(R0)",
    "catch(err(_), error(E, context(C, _)), true), R0 = E-C",
    "length(L, 3), h(_, _, _, _, L, _), R0 = L",
    "ages(R0)",  # the age order of the variables a clause makes (singletons too)
]


def run_all(enabled: bool, monkeypatch) -> list[str]:
    monkeypatch.setattr(compile_tree, "ENABLED", enabled and compile_tree.ENABLED)
    e = Engine()
    e.consult_text(PROGRAM)
    out = []
    for g in GOALS:
        sol = e.once(f"{g}, copy_term(R0, Qc), numbervars(Qc, 0, _), format(atom(Qt), '~q', [Qc])")
        out.append("fails" if sol is None else str(sol["Qt"]))
    return out


def test_trees_and_generated_functions_agree(monkeypatch):
    trees = run_all(True, monkeypatch)
    functions = run_all(False, monkeypatch)
    for goal, a, b in zip(GOALS, trees, functions):
        assert a == b, goal
    assert "fails" not in trees and trees[0].startswith("[a-1-2.5-[115]-[x|A]-A,")
    assert trees[5:8] == ["[a,c]", "[x]", "[y]"]
    assert trees[-5:-2] == ["woke", "woke2", "type_error(evaluable,foo/0)-(is)/2"]
    i = GOALS.index(CHAINS)
    assert trees[i:i + 3] == ["[integer,integer,integer]", "[compound,compound,compound]",
                              "[float,float,float]"]


@pytest.mark.skipif(not compiled(), reason="clause trees only in the compiled core")
@pytest.mark.parametrize(("pred", "tree"), [
    (("h", 6), [True, True, True]), (("ar", 2), [True, True]), (("ctl", 2), [True]),
    (("big", 1), [True]),  # a ground subterm past the bounds: unified in one call
    (("bigvar", 2), [False]),  # non-ground past the bounds: the generated function copies it
])
def test_which_clauses_become_trees(pred, tree):
    from iras.logic.clausevm import Code

    e = Engine()
    e.consult_text(PROGRAM)
    e.once(f"catch({pred[0]}({', '.join('_' * pred[1])}), _, true) ; true")
    p = e.m.db.get(*pred)
    assert [type(c.fn) is Code for c in p.clauses] == tree
