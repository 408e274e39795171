"""A program's own definitions of library predicates replace the library's (issue 19 item 2).

Expected verdicts checked once against SWI-Prolog 9.0.4 (swipl is not needed to run these).
"""

from __future__ import annotations

import pytest

from iras.logic.engine import Engine
from iras.logic.errors import PrologError

PROGRAM = r"""append([], L, L).
append([H|T], L, [H|R]) :- append(T, L, R).
select(X, [X|T], T).
select(X, [H|T], [H|R]) :- select(X, T, R).
reverse(L, R) :- rev(L, [], R).
rev([], A, A).
rev([H|T], A, R) :- rev(T, [H|A], R).
last(_, mine).
queens(N, Qs) :- numlist(1, N, Ns), perm(Ns, Qs), safe(Qs).
perm([], []).
perm(L, [H|T]) :- select(H, L, R), perm(R, T).
safe([]).
safe([Q|Qs]) :- no_attack(Q, Qs, 1), safe(Qs).
no_attack(_, [], _).
no_attack(Q, [Q1|Qs], D) :- Q =\= Q1 + D, Q =\= Q1 - D, D1 is D + 1, no_attack(Q, Qs, D1).
"""

# (goal, SWI-Prolog's verdict: True = succeeds, else the error's formal term)
ROWS = [
    ("findall(X-Y, append(X, Y, [1,2]), L), length(L, 3)", True),  # merged: 14 solutions
    ("findall(Q, queens(6, Q), Qs), length(Qs, 4)", True),  # own select/3
    ("reverse([1,2,3], R), R == [3,2,1]", True),  # own reverse/2 replaces the built-in
    ("last([1,2], Z), Z == mine", True),
    ("append([[1],[2,3]], W), W == [1,2,3]", True),  # the library's append/2 still works
    ("sum_list([1,2], S), S == 3", True),
    ("msort([b,a], M), M == [a,b]", True),
    ("assertz(member(x, y)), member(x, y)", True),  # assert makes a program's own member/2
    ("assertz(length(a, b))", "permission_error(modify,static_procedure,length/2)"),
    ("assertz(atom_length(a, b))", "permission_error(modify,static_procedure,atom_length/2)"),
    ("assertz(arg(a, b, c))", "permission_error(modify,static_procedure,arg/3)"),
    ("assertz(phrase(a, b))", "permission_error(modify,static_procedure,phrase/2)"),
    ("assertz(call(a))", "permission_error(modify,static_procedure,call/1)"),
]


@pytest.fixture(scope="module")
def engine():
    e = Engine()
    e.consult_text(PROGRAM)
    return e


@pytest.mark.parametrize(("goal", "expected"), ROWS)
def test_own_definitions(engine, goal, expected):
    if expected is True:
        assert engine.once(goal, max_inferences=10**6) is not None
        return
    with pytest.raises(PrologError) as err:
        engine.once(goal, max_inferences=10**6)
    assert str(expected) in str(err.value).replace(" ", "")


def test_without_own_definitions_the_library_answers():
    e = Engine()
    assert len(list(e.query("append(X, Y, [1,2])", max_inferences=10**5))) == 3
    assert e.once("reverse([1,2], R)") == {"R": [2, 1]}


def test_library_callers_keep_the_library_version():
    e = Engine()
    e.consult_text("append(_, _, weird).\nmemberchk(_, _) :- fail.\n")
    assert [s["L"] for s in e.query("append(X, Y, L)", max_inferences=10**5)] == ["weird"]
    assert e.once("append([[1],[2]], L)") == {"L": [1, 2]}  # lists:append/2
    assert e.once("subtract([1,2,3], [2], R)") == {"R": [1, 3]}  # calls memberchk/2
    assert e.once("memberchk(1, [1])") is None


@pytest.mark.parametrize("clause", ["length(a, b).", "arg(1, 2, 3).", "phrase(a, b).",
                                    "atom_length(a, 1).", "call(x)."])
def test_system_predicates_stay_protected(clause, capsys):
    e = Engine()
    e.consult_text(clause, "own.pl")
    assert "permission_error(modify,static_procedure," in capsys.readouterr().err.replace(" ", "")


def test_dynamic_declaration_replaces_the_library():
    e = Engine()
    e.consult_text(":- dynamic(member/2).\nmember(a, b).\n")
    assert e.once("member(a, b)") == {}
    assert e.once("member(1, [1])") is None


def test_reconsult_keeps_the_programs_definition():
    e = Engine()
    e.consult_text("member(z, z).\n", "p.pl")
    e.consult_text("member(z, y).\n", "p.pl")
    assert e.once("member(z, y)") == {}
    assert e.once("member(z, z)") is None


def test_reconsult_without_the_definition_gives_the_library_back():
    e = Engine()
    e.consult_text("append(_, _, mine).\nreverse(_, mine).\n", "p.pl")
    assert e.once("append(_, _, Z)") == {"Z": "mine"}
    e.consult_text("other.\n", "p.pl")
    assert len(list(e.query("append(X, Y, [1,2])", max_inferences=10**5))) == 3
    assert e.once("reverse([1,2], R)") == {"R": [2, 1]}
    e.consult_text("append(_, _, again).\n", "p.pl")
    assert [s["Z"] for s in e.query("append(_, _, Z)", max_inferences=10**5)] == ["again"]
