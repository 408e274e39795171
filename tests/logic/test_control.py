"""Control constructs and the database: cut opacity, if-then-else, catch/throw, findall,
bagof/setof, aggregate_all, assert/retract with the logical update view, flags, globals."""

from __future__ import annotations

import sys

import pytest

PROGRAM = """
t(1). t(2). t(3).
cut_in_body(X) :- t(X), !.
cut_in_call(X) :- call((t(X), !)) ; X = end.
cut_in_ite(X) :- ( t(X), ! -> true ; true ).
cut_through_or(X) :- ( t(X), ! ; X = other ).
cut_in_not(X) :- t(X), \\+ (t(_), !, fail).
cut_in_findall(L) :- findall(X, (t(X), !), L).
age(peter, 7). age(ann, 11). age(pat, 8). age(tom, 5). age(mike, 11).
class(a, x). class(b, y). class(c, x).
nested(0, []) :- !.
nested(N, [L|T]) :- findall(N, true, L), N1 is N-1, nested(N1, T).
catch_deep(0) :- !, throw(bottom).
catch_deep(N) :- N1 is N-1, catch(catch_deep(N1), nope, true).
:- dynamic counter/1.
counter(0).
"""

CASES = [
    ("cut_in_body(X)", "X", ["1"]),
    ("cut_in_call(X)", "X", ["1", "end"]),
    ("cut_in_ite(X)", "X", ["1"]),
    ("cut_through_or(X)", "X", ["1"]),
    ("cut_in_not(X)", "X", ["1", "2", "3"]),
    ("cut_in_findall(L)", "L", ["[1]"]),
    ("(t(X), X > 1 -> Y = X ; Y = none)", "Y", ["2"]),
    ("(t(X), X > 5 -> Y = X ; Y = none)", "Y", ["none"]),
    ("(t(X) -> true)", "X", ["1"]),
    ("(t(X) *-> true ; X = none)", "X", ["1", "2", "3"]),
    ("(fail *-> X = yes ; X = none)", "X", ["none"]),
    ("(t(X) *-> Y = X ; Y = none), Y > 1", "Y", ["2", "3"]),
    ("\\+ t(4), X = ok", "X", ["ok"]),
    ("not(t(1)) ; X = alt", "X", ["alt"]),
    ("once(t(X))", "X", ["1"]),
    ("ignore(t(9)), X = ok", "X", ["ok"]),
    ("forall(t(X), X > 0), Y = yes", "Y", ["yes"]),
    ("forall(t(X), X > 1) -> Y = yes ; Y = no", "Y", ["no"]),
    ("G = t(X), call(G), X >= 2", "X", ["2", "3"]),
    ("call(t, X)", "X", ["1", "2", "3"]),
    ("call(age(ann), A)", "A", ["11"]),
    ("call(',', t(X), X > 2)", "X", ["3"]),
    ("findall(X, t(X), L)", "L", ["[1,2,3]"]),
    ("findall(X, fail, L)", "L", ["[]"]),
    ("findall(X-Y, (t(X), t(Y), X < Y), L)", "L", ["[1-2,1-3,2-3]"]),
    ("findall(X, t(X), L, [end])", "L", ["[1,2,3,end]"]),
    # ISO order: the witness groups come in the order of their first solution
    ("bagof(N, age(N, A), L)", "L", ["[peter]", "[ann,mike]", "[pat]", "[tom]"]),
    ("bagof(N, A^age(N, A), L)", "L", ["[peter,ann,pat,tom,mike]"]),
    ("setof(N, A^age(N, A), L)", "L", ["[ann,mike,pat,peter,tom]"]),
    ("setof(A-N, age(N, A), L)", "L", ["[5-tom,7-peter,8-pat,11-ann,11-mike]"]),
    ("setof(K, C^class(K, C), L)", "L", ["[a,b,c]"]),
    ("setof(K, class(K, C), L)", "C", ["x", "y"]),
    ("bagof(X, fail, L)", "L", []),
    ("aggregate_all(count, t(_), N)", "N", ["3"]),
    ("aggregate_all(sum(X), t(X), N)", "N", ["6"]),
    ("aggregate_all(max(X), t(X), N)", "N", ["3"]),
    ("aggregate_all(min(X), t(X), N)", "N", ["1"]),
    ("aggregate_all(max(A, N), age(N, A), M)", "M", ["max(11,ann)"]),
    ("aggregate_all(bag(X), (t(X) ; t(X)), L)", "L", ["[1,2,3,1,2,3]"]),
    ("aggregate_all(set(X), (t(X) ; t(X)), L)", "L", ["[1,2,3]"]),
    ("aggregate_all(max(X), fail, N)", "N", []),
    ("aggregate_all(count, fail, N)", "N", ["0"]),
    ("catch(throw(my), E, true)", "E", ["my"]),
    ("catch(throw(f(X)), f(Y), true), Y = 1", "Y", ["1"]),
    ("catch(t(X), _, true)", "X", ["1", "2", "3"]),
    ("catch((t(X), X > 1, throw(found(X))), found(Y), true)", "Y", ["2"]),
    ("catch(catch(throw(inner), outer, true), E, true)", "E", ["inner"]),
    ("catch(catch_deep(300), E, true)", "E", ["bottom"]),
    ("catch(atom_length(X, Y), error(E, _), true)", "E", ["instantiation_error"]),
    # a catch that has exited does not catch errors of later goals
    ("catch((catch(t(X), _, Y = inner), X >= 3, throw(late)), late, Y = outer)", "Y",
     ["outer"]),
    ("X = 1, (X == 1 -> Y = a ; Y = b)", "Y", ["a"]),
    ("nested(3, L)", "L", ["[[3],[2],[1]]"]),
    ("assertz(fact(1)), assertz(fact(2)), asserta(fact(0)), findall(X, fact(X), L)", "L",
     ["[0,1,2]"]),
    ("retract(counter(C)), C1 is C+1, assertz(counter(C1)), counter(X)", "X", ["1"]),
    ("assertz(r(1)), assertz(r(2)), retract(r(X))", "X", ["1", "2"]),
    ("assertz((dbl(X, Y) :- Y is X*2)), dbl(4, R)", "R", ["8"]),
    ("assertz(q(1)), clause(q(X), B)", "B", ["true"]),
    ("assertz((w(X) :- t(X), X > 1)), clause(w(A), B), B = (t(Z), Z > 1), Z == A, R = y",
     "R", ["y"]),
    ("assertz(z(1)), retractall(z(_)), findall(X, z(X), L)", "L", ["[]"]),
    ("assertz(ab(1)), abolish(ab/1), catch(ab(_), error(E, _), true)", "E",
     ["existence_error(procedure,ab/1)"]),
    ("current_predicate(age/N)", "N", ["2"]),
    ("predicate_property(counter(_), dynamic), X = yes", "X", ["yes"]),
    ("predicate_property(t(_), number_of_clauses(N))", "N", ["3"]),
    ("predicate_property(atom_length(_, _), built_in), X = yes", "X", ["yes"]),
    ("current_prolog_flag(bounded, X)", "X", ["false"]),
    ("current_prolog_flag(max_integer, X)", "X", ["none"]),
    ("set_prolog_flag(unknown, fail), (nothing_here -> X = t ; X = f)", "X", ["f"]),
    ("nb_setval(k, f(a)), nb_getval(k, V)", "V", ["f(a)"]),
    ("(b_setval(v, 1), fail ; true), catch(b_getval(v, X), _, X = unset)", "X", ["unset"]),
    ("b_setval(v, 2), b_getval(v, X)", "X", ["2"]),
    ("X = f(_), copy_term(X, Y), Y = f(V), var(V), X \\== Y, R = y", "R", ["y"]),
    # ISO flags: max_arity is an integer
    ("current_prolog_flag(max_arity, X)", "X", ["1000000"]),
    ("set_prolog_flag(unknown, warning), current_prolog_flag(unknown, X)", "X", ["warning"]),
    # findall/bagof/setof accept a list or a partial list as the result
    ("findall(X, t(X), [A|T])", "T", ["[2,3]"]),
    ("bagof(X, t(X), [_, B|_])", "B", ["2"]),
    # ^/2 is not a predicate: outside bagof/setof it is an unknown procedure (ISO, SWI)
    ("set_prolog_flag(unknown, fail), bagof(X, (Y^(X = 1 ; Y = 1) ; X = 3), S)", "S", ["[3]"]),
    ("set_prolog_flag(unknown, fail), setof(X, (Y^(X = 1 ; Y = 1) ; X = 3), S)", "S", ["[3]"]),
    ("setof(X, Y^member(X-Y, [2-a, 1-b, 2-c]), S)", "S", ["[1,2]"]),
    # catch/3 catches the body check of its own goal (as SWI)
    ("catch((fail, 1), error(E, _), true)", "E", ["type_error(callable,(fail,1))"]),
    # predicate_property/2 of a built-in; current_functor/2 (SWI)
    ("predicate_property(atom_codes(_, _), P)", "P", ["built_in", "static"]),
    ("current_functor(atom_length, 2), X = y", "X", ["y"]),
    ("current_functor(t, N)", "N", ["1"]),
    ("current_functor(cut_in_body, N)", "N", ["1"]),
    ("current_functor(foo, 0), X = y", "X", ["y"]),
    ("(current_functor(no_such_name_here, _) -> X = y ; X = n)", "X", ["n"]),
    ("(current_functor(t, 7) -> X = y ; X = n)", "X", ["n"]),
    ("current_prolog_flag(max_arity, A), B is A + 1, (current_functor(_, B) -> X = y ; X = n)",
     "X", ["n"]),
]

ERRORS = [
    ("throw(oops)", "oops"),
    ("throw(_)", "instantiation_error"),
    ("findall(X, 3, L)", "type_error(callable,3)"),
    ("findall(X, G, L)", "instantiation_error"),
    ("catch(throw(a), b, true)", "a"),
    ("assertz(t(9))", "permission_error(modify,static_procedure,t/1)"),
    ("assertz(atom_length(a, 1))", "permission_error(modify,static_procedure,atom_length/2)"),
    ("retract(t(1))", "permission_error(modify,static_procedure,t/1)"),
    ("assertz(foo :- 4)", "type_error(callable,4)"),
    ("assertz(_)", "instantiation_error"),
    ("abolish(foo/a)", "type_error(integer,a)"),
    ("set_prolog_flag(bounded, true)", "permission_error(modify,flag,bounded)"),
    ("set_prolog_flag(no_such_flag, 1)", "domain_error(prolog_flag,no_such_flag)"),
    ("nb_getval(no_such_key, _)", "existence_error(variable,no_such_key)"),
    ("aggregate_all(foo, true, _)", "domain_error(aggregate_spec,foo)"),
    ("call(t, 1, 2)", "existence_error(procedure,t/2)"),
    # max_arity
    ("current_prolog_flag(max_arity, A), X is A + 1, functor(_, foo, X)",
     "representation_error(max_arity)"),
    ("current_prolog_flag(max_arity, A), X is A + 1, abolish(foo/X)",
     "representation_error(max_arity)"),
    ("set_prolog_flag(max_arity, 5)", "permission_error(modify,flag,max_arity)"),
    # the result of findall/3,4, bagof/3, setof/3 must be a list or a partial list
    ("findall(X, true, a)", "type_error(list,a)"),
    ("findall(X, true, foo(a, b))", "type_error(list,foo(a,b))"),
    ("findall(X, true, [a|b])", "type_error(list,[a|b])"),
    ("findall(X, true, a, [])", "type_error(list,a)"),
    ("bagof(X, t(X), a/3)", "type_error(list,a/3)"),
    ("setof(X, t(X), [a|b])", "type_error(list,[a|b])"),
    ("findall(X, 3, a)", "type_error(callable,3)"),
    # a body is checked for callability as a whole before it runs (ISO 7.6.2)
    ("call((1 ; true))", "type_error(callable,(1;true))"),
    ("call((fail, 1))", "type_error(callable,(fail,1))"),
    ("call((fail -> 1 ; true))", "type_error(callable,(fail->1;true))"),
    ("call((fail *-> true ; (true, 2)))", "type_error(callable,(fail*->true;true,2))"),
    ("once((fail ; 1))", "type_error(callable,(fail;1))"),
    ("ignore((fail ; 1))", "type_error(callable,(fail;1))"),
    ("\\+ (fail, 1)", "type_error(callable,(fail,1))"),
    ("forall(t(_), (fail ; 1))", "type_error(callable,(fail;1))"),
    ("findall(X, (fail ; 1), _)", "type_error(callable,(fail;1))"),
    ("aggregate_all(count, (fail, 1), _)", "type_error(callable,(fail,1))"),
    ("setof(X, X^(true ; 4), _)", "type_error(callable,(true;4))"),
    ("bagof(X, Y^(true, 4), _)", "type_error(callable,(true,4))"),
    ("X^true", "existence_error(procedure,(^)/2)"),
    ("predicate_property(30, _)", "type_error(predicate_indicator,30)"),
    ("current_prolog_flag(no_such_flag, _)", "domain_error(prolog_flag,no_such_flag)"),
    ("current_prolog_flag(5, _)", "type_error(atom,5)"),
    ("current_functor(1, _)", "type_error(atom,1)"),
    ("current_functor(a, a)", "type_error(integer,a)"),
]


@pytest.fixture
def e(engine):
    engine.consult_text(PROGRAM)
    return engine


@pytest.mark.parametrize("goal,var,expected", CASES)
def test_control(e, texts, goal, var, expected):
    assert texts(e, goal, var) == expected


@pytest.mark.parametrize("goal,formal", ERRORS)
def test_control_errors(e, error_of, goal, formal):
    assert error_of(e, goal) == formal


def test_unknown_warning_warns_and_fails(e, capsys):
    assert e.once("set_prolog_flag(unknown, warning), (no_such_pred(1) -> X = y ; X = n)") == {
        "X": "n"}
    assert "unknown procedure no_such_pred/1" in capsys.readouterr().err
    assert e.once("set_prolog_flag(unknown, fail), (no_such_pred(1) -> X = y ; X = n)") == {
        "X": "n"}
    assert capsys.readouterr().err == ""


def test_findall_cyclic_result_ends(e):
    """The list check of findall's result ends on a cyclic list (which then does not unify)."""
    assert e.once("_L = [a, b|_L], (findall(X, t(X), _L) -> R = y ; R = n)")["R"] == "n"


def test_logical_update_view(e, texts):
    """A running call sees the clauses as they were when it started."""
    e.consult_text(":- dynamic item/1.\nitem(1). item(2).")
    # every solution asserts another item; the running iteration must not see them
    assert texts(e, "item(X), Y is X + 10, assertz(item(Y))", "X") == ["1", "2"]
    assert texts(e, "findall(X, item(X), L)", "L") == ["[1,2,11,12]"]
    # retracting during iteration: clauses retracted later are still seen by the iteration
    assert texts(e, "item(X), retractall(item(_))", "X") == ["1", "2", "11", "12"]
    assert texts(e, "findall(X, item(X), L)", "L") == ["[]"]


def test_dynamic_index_and_retract_many(e, texts):
    e.consult_text(":- dynamic kv/2.")
    for i in range(300):
        e.assertz(_struct("kv", f"k{i}", i))
    assert texts(e, "kv(k123, V)", "V") == ["123"]
    assert texts(e, "aggregate_all(count, retract(kv(_, _)), N)", "N") == ["300"]
    assert texts(e, "aggregate_all(count, kv(_, _), N)", "N") == ["0"]


def _struct(name, *args):
    from iras.logic.terms import Struct

    return Struct(name, args)


def test_dynamic_directive_forms(engine):
    engine.consult_text(":- dynamic foo/1, bar/2.\n:- dynamic([baz/0]).")
    assert engine.once("foo(_)") is None
    assert engine.once("bar(_, _)") is None
    assert engine.once("baz") is None
    assert engine.once("assertz(foo(1)), foo(X)") == {"X": 1}


def test_findall_nested_ten_thousand_levels(e):
    old = sys.getrecursionlimit()
    sys.setrecursionlimit(200)
    try:
        e.consult_text("fnest(0, D) :- !, D = bottom.\n"
                       "fnest(N, D) :- N1 is N-1, findall(D0, fnest(N1, D0), [D]).")
        assert e.once("fnest(10000, D)")["D"] == "bottom"
        sol = e.once("catch(catch_deep(3000), E, true)")
        assert sol["E"] == "bottom"
    finally:
        sys.setrecursionlimit(old)


def test_negation_and_ite_nest_deeply(e):
    old = sys.getrecursionlimit()
    sys.setrecursionlimit(200)
    try:
        e.consult_text("nn(0) :- !.\nnn(N) :- N1 is N-1, \\+ \\+ nn(N1).\n"
                       "ii(0) :- !.\nii(N) :- N1 is N-1, ( ii(N1) -> true ; fail ).")
        assert e.once("nn(5000)") == {}
        assert e.once("ii(5000)") == {}
    finally:
        sys.setrecursionlimit(old)


def test_halt_raises_python_exception(e):
    from iras.logic import PrologHalt

    with pytest.raises(PrologHalt) as info:
        e.once("halt(3)")
    assert info.value.code == 3
    with pytest.raises(PrologHalt):
        e.once("catch(halt, _, true)")  # halt is not a Prolog error
    assert e.once("t(1)") == {}
