"""Attributed variables, freeze/dif/in_set, and foreign undo actions on the trail."""

from __future__ import annotations

import pytest

CASES = [
    ("put_attr(X, m, 1), get_attr(X, m, V)", "V", ["1"]),
    ("put_attr(X, m, 1), put_attr(X, m, 2), get_attr(X, m, V)", "V", ["2"]),
    ("put_attr(X, m, 1), del_attr(X, m), (get_attr(X, m, _) -> R = has ; R = none)", "R",
     ["none"]),
    ("(put_attr(X, m, 1), fail ; true), (get_attr(X, m, _) -> R = has ; R = none)", "R",
     ["none"]),
    ("put_attr(X, m, 1), (put_attr(X, m, 2), fail ; get_attr(X, m, V))", "V", ["1"]),
    ("freeze(X, Y = done), X = 1", "Y", ["done"]),
    ("freeze(X, Y = done), (var(Y) -> R = waiting ; R = ran)", "R", ["waiting"]),
    ("freeze(X, fail), (X = 1 -> R = bound ; R = refused)", "R", ["refused"]),
    ("freeze(X, A = 1), freeze(X, B = 2), X = go, R = A-B", "R", ["1-2"]),
    ("freeze(X, R = x), freeze(Y, S = y), X = Y, var(R), Y = 1, T = R-S", "T", ["x-y"]),
    ("freeze(X, true), frozen(X, G)", "G", ["true"]),
    ("frozen(_, G)", "G", ["true"]),
    ("freeze(1, R = now)", "R", ["now"]),
    ("dif(X, a), X = b, R = ok", "R", ["ok"]),
    ("dif(X, a), X = a", "X", []),
    ("dif(a, a)", "x", []),
    ("dif(a, b), R = ok", "R", ["ok"]),
    ("dif(f(X, a), f(b, Y)), X = b, Y = c, R = ok", "R", ["ok"]),
    ("dif(f(X, a), f(b, Y)), X = b, Y = a", "x", []),
    ("dif(f(X, a), f(b, Y)), Y = a, X = b", "x", []),
    ("dif(f(X, a), f(b, Y)), X = c, Y = a, R = ok", "R", ["ok"]),
    ("dif(X, Y), X = Y", "x", []),
    ("dif(X, Y), X = 1, Y = 2, R = ok", "R", ["ok"]),
    ("dif(X, Y), X = Z, Y = Z", "x", []),
    ("dif(X, a), member(X, [a, b, a, c])", "X", ["b", "c"]),
    ("in_set(X, [c, a, b]), get_set(X, S)", "S", ["[a,b,c]"]),
    ("in_set(X, [a, b, c]), in_set(X, [b, c, d]), get_set(X, S)", "S", ["[b,c]"]),
    ("in_set(X, [a, b]), in_set(X, [c])", "x", []),
    ("in_set(X, [a, b]), X = b, R = ok", "R", ["ok"]),
    ("in_set(X, [a, b]), X = c", "x", []),
    ("in_set(X, [a, b]), member(X, [c, b, a])", "X", ["b", "a"]),
    ("in_set(X, [a, b]), in_set(Y, [b, c]), X = Y, get_set(X, S)", "S", ["[b]"]),
    ("in_set(X, [a]), in_set(Y, [b]), X = Y", "x", []),
    ("in_set(X, [a, b, c]), (in_set(X, [a]), fail ; get_set(X, S))", "S", ["[a,b,c]"]),
    ("in_set(X, [f(1), g(2)]), X = f(1), R = ok", "R", ["ok"]),
    ("in_set(a, [a, b]), R = ok", "R", ["ok"]),
    ("get_set(a, S)", "S", ["[a]"]),
]

ERRORS = [
    ("put_attr(a, m, 1)", "uninstantiation_error(a)"),
    ("put_attr(_, 3, 1)", "type_error(atom,3)"),
    ("in_set(_, _)", "instantiation_error"),
    ("in_set(_, foo)", "type_error(list,foo)"),
]


@pytest.mark.parametrize("goal,var,expected", CASES)
def test_attvar(engine, texts, goal, var, expected):
    assert texts(engine, goal, var) == expected


@pytest.mark.parametrize("goal,formal", ERRORS)
def test_attvar_errors(engine, error_of, goal, formal):
    assert error_of(engine, goal) == formal


def test_prolog_attr_unify_hook(engine, texts):
    """Module:attr_unify_hook(Value, Other) runs after the binding, before the next goal."""
    engine.consult_text("""
        :- dynamic seen/1.
        even:attr_unify_hook(_, Y) :- integer(Y), Y mod 2 =:= 0, assertz(seen(Y)).
        order(R) :- put_attr(X, even, t), X = 4, (seen(4) -> R = hook_first ; R = late).
    """)
    assert texts(engine, "put_attr(X, even, t), X = 4, R = ok", "R") == ["ok"]
    assert texts(engine, "put_attr(X, even, t), X = 3", "X") == []
    assert texts(engine, "order(R)", "R") == ["hook_first"]
    # a hook attached to a head binding runs before the clause body
    engine.consult_text("bindme(4) :- seen(4).")
    assert texts(engine, "retractall(seen(_)), put_attr(X, even, t), bindme(X), R = ok",
                 "R") == ["ok"]


def test_foreign_undo_actions_restore_a_python_store(engine):
    """m.trail_undo(fn) runs fn when the engine backtracks past the point it was pushed."""
    store: list[str] = []

    def push(m, item):
        from iras.logic.terms import deref

        store.append(deref(item))
        m.trail_undo(store.pop)
        return True

    def snapshot(m, out):
        from iras.logic.foreign import term_from_python

        return m.unify(out, term_from_python(list(store)))

    engine.register("push", 1, push, raw=True)
    engine.register("snapshot", 1, snapshot, raw=True)
    sols = list(engine.query("member(X, [a, b]), push(X), member(Y, [1, 2]), push(Y), "
                             "snapshot(S)"))
    assert [s["S"] for s in sols] == [["a", 1], ["a", 2], ["b", 1], ["b", 2]]
    assert store == []  # the query is over: every push was undone
    assert engine.once("(push(x), fail ; true), snapshot(S)")["S"] == []
    # catch/3 undoes too
    assert engine.once("catch((push(y), throw(e)), e, true), snapshot(S)")["S"] == []
    # a cut does not run undo actions: they stay until backtracking
    assert engine.once("once((push(z) ; true)), snapshot(S)")["S"] == ["z"]
    assert store == []


def test_constraint_state_restored_on_backtracking(engine):
    sols = list(engine.query("in_set(X, [a, b, c]), member(Y, [[a], [b, c]]), in_set(X, Y), "
                             "get_set(X, S)"))
    assert [s["S"] for s in sols] == [["a"], ["b", "c"]]
