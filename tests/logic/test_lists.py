"""The list library (lib/lists.pl, lib/apply.pl, lib/yall.pl and lists.py) on the real Engine."""

from __future__ import annotations

import pytest

pytest.importorskip("iras.logic.engine")

from iras.logic import Engine, PrologError


@pytest.fixture(scope="module")
def e():
    return Engine()


def all_of(e, goal, var):
    return [s[var] for s in e.query(goal)]


ROWS = [
    ("append(X, [c], [a,b,c])", "X", [["a", "b"]]),
    ("append(X, Y, [1,2])", "X", [[], [1], [1, 2]]),
    ("append([[1],[2,3],[]], L)", "L", [[1, 2, 3]]),
    ("member(X, [a,b,c])", "X", ["a", "b", "c"]),
    ("memberchk(X, [a,b])", "X", ["a"]),
    ("select(b, [a,b,c,b], L)", "L", [["a", "c", "b"], ["a", "b", "c"]]),
    ("selectchk(b, [a,b,c,b], L)", "L", [["a", "c", "b"]]),
    ("select(b, [a,b], x, L)", "L", [["a", "x"]]),
    ("permutation([1,2,3], P)", "P", [[1, 2, 3], [1, 3, 2], [2, 1, 3], [2, 3, 1], [3, 1, 2],
                                      [3, 2, 1]]),
    ("nth0(1, [a,b,c], X)", "X", ["b"]),
    ("nth1(1, [a,b,c], X)", "X", ["a"]),
    ("nth0(I, [a,b,a], a)", "I", [0, 2]),
    ("nth1(I, [a,b,a], a)", "I", [1, 3]),
    ("nth0(1, L, x, [a,b])", "L", [["a", "x", "b"]]),
    ("last([1,2,3], X)", "X", [3]),
    ("reverse([1,2,3], X)", "X", [[3, 2, 1]]),
    ("sum_list([1,2,3], S)", "S", [6]),
    ("sumlist([1,2.5], S)", "S", [3.5]),
    ("max_list([1,7,3], S)", "S", [7]),
    ("min_list([4,2,8], S)", "S", [2]),
    ("max_member(M, [b, 3, f(a)])", "M", [None]),
    ("numlist(1, 5, L)", "L", [[1, 2, 3, 4, 5]]),
    ("list_to_set([a,b,a,c,b], S)", "S", [["a", "b", "c"]]),
    ("delete([a,b,a,c], a, L)", "L", [["b", "c"]]),
    ("subtract([1,2,3,4], [2,4], L)", "L", [[1, 3]]),
    ("intersection([1,2,3], [3,1,5], L)", "L", [[1, 3]]),
    ("union([1,2], [2,3], L)", "L", [[1, 2, 3]]),
    ("exclude([X]>>(X > 2), [1,2,3,4], L)", "L", [[1, 2]]),
    ("include([X]>>(X > 2), [1,2,3,4], L)", "L", [[3, 4]]),
    ("partition([X]>>(X < 3), [1,2,3,4], I, _)", "I", [[1, 2]]),
    ("partition([X]>>(X < 3), [1,2,3,4], _, E)", "E", [[3, 4]]),
    ("flatten([1,[2,[3,4]],[],5], L)", "L", [[1, 2, 3, 4, 5]]),
    ("maplist([X,Y]>>(Y is X*X), [1,2,3], L)", "L", [[1, 4, 9]]),
    ("maplist([X,Y,Z]>>(Z is X+Y), [1,2], [10,20], L)", "L", [[11, 22]]),
    ("maplist(succ, L, [2,3])", "L", [[1, 2]]),
    ("foldl([X,A0,A]>>(A is A0+X), [1,2,3], 0, S)", "S", [6]),
    ("foldl([X,Y,A0,A]>>(A is A0+X*Y), [1,2], [3,4], 0, S)", "S", [11]),
    ("pairs_keys_values(P, [a,b], [1,2]), pairs_values(P, V)", "V", [[1, 2]]),
    ("pairs_keys([a-1,b-2], K)", "K", [["a", "b"]]),
    ("predsort([O,A,B]>>compare(O,A,B), [c,a,b,a], L)", "L", [["a", "b", "c"]]),
    ("msort([b,a,c,a], L)", "L", [["a", "a", "b", "c"]]),
    ("sort(0, @>=, [1,3,2,3], L)", "L", [[3, 3, 2, 1]]),
    ("length(L, 2)", "L", [None]),
    ("between(1, 3, X)", "X", [1, 2, 3]),
    ("succ(X, 4)", "X", [3]),
    ("plus(2, X, 5)", "X", [3]),
    ("atomic_list_concat(L, ',', 'a,b,c')", "L", [["a", "b", "c"]]),
]


@pytest.mark.parametrize("goal,var,expected", ROWS)
def test_library_rows(e, goal, var, expected):
    got = all_of(e, goal, var)
    if expected == [None]:
        assert len(got) == 1
    else:
        assert got == expected


ERRORS = [
    ("msort(a, L)", "type_error(list,a)"),
    ("predsort(compare, [a|_], L)", "instantiation_error"),
    ("predsort(compare, [], 0)", "type_error(list,0)"),
    ("nth0(a, [1], X)", "type_error(integer,a)"),
    ("sum_list([a], S)", "type_error(evaluable,a/0)"),
    ("length(L, a)", "type_error(integer,a)"),
    ("between(1, a, X)", "type_error(integer,a)"),
    ("keysort([a], L)", "type_error(pair,a)"),
    ("atom_length(X, Y)", "instantiation_error"),
    ("succ(X, 0)", None),
]


@pytest.mark.parametrize("goal,formal", ERRORS)
def test_library_errors(e, goal, formal):
    from iras.logic.writer import term_to_text

    if formal is None:
        assert e.once(goal) is None
        return
    with pytest.raises(PrologError) as info:
        e.once(goal)
    assert term_to_text(info.value.term.args[0], quoted=True) == formal


def test_yall_copies_free_variables_per_call(e):
    # without Free/ the lambda body's variables are fresh per call (yall copy semantics)
    sol = e.once("maplist([X]>>(Y = X), [1,2])")
    assert sol is not None
    # with \\X^ and Free/ a variable is shared with the context
    sol = e.once("N = 5, maplist(N/[X,Y]>>(Y is X+N), [1,2], L)")
    assert sol["L"] == [6, 7]
    sol = e.once("F = [X]>>(Z = X), call(F, 1), var(Z)")
    assert sol is not None
    sol = e.once("G = Z/[X]>>(Z = X), call(G, 1)")
    assert sol["Z"] == 1
    sol = e.once("maplist(\\X^(X = a), [A, B])")
    assert sol["A"] == "a" and sol["B"] == "a"
    # \X^Y^Body: parameters passed with ^; every variable not declared Free/ is local
    sol = e.once("maplist(\\X^Y^(Y is X * 2), [1, 2], L)")
    assert sol["L"] == [2, 4]
    sol = e.once("maplist(\\X^(Z = X), [1, 2]), var(Z)")
    assert sol is not None
    sol = e.once("maplist({Z}/(\\X^(Z = X)), [1, 1])")
    assert sol["Z"] == 1


YALL_ROWS = [
    ("call([X,Y]>>(Y is X*X), 5, R)", "R", [25]),
    ("call([Z]>>(call([X,Y]>>(Y is X*X), 5, R), Z is R*R), T)", "T", [625]),
    ("call([]>>plus, 1, 2, R)", "R", [3]),
    ("call([X]>>plus(X), 1, 2, R)", "R", [3]),
    ("maplist([X]>>(X = 1 ; X = 2), [A, B])", "B", [1, 2, 1, 2]),
    ("maplist([A-B, B-A]>>true, [1-a, 2-b], Zs), Zs = [P|_]", "Zs", None),
    ("maplist([X, [X]]>>true, Xs, [[1], [2]])", "Xs", [[1, 2]]),
    ("maplist([A-B]>>([B-A]>>true), [1-a], [Q])", "Q", None),
    ("maplist([N, M]>>(length(L, N), length([_|L], M)), [9, 3], R)", "R", [[10, 4]]),
    ("Xs = [_, _], maplist({X}/[Y]>>dif(X, Y), Xs), X = 1, Xs = [2, 3]", "X", [1]),
    ("findall(X, {X}/member(X, [1, 2]), L)", "L", [[1, 2]]),
    ("call({}/[]>>true)", "_", None),
    ("foldl([A, B, C]>>(A mod 2 =:= 1 -> C is B + A ; C = B), [1, 2, 3, 4, 5], 0, R)", "R", [9]),
    ("include([a(_)]>>true, [b(2), a(1)], R)", "R", None),
]


@pytest.mark.parametrize("goal,var,expected", YALL_ROWS)
def test_yall_rows(e, goal, var, expected):
    sols = list(e.query(goal))
    assert sols, goal
    if expected is not None:
        assert [s[var] for s in sols] == expected


def test_length_enumerates(e):
    got = []
    for s in e.query("length(L, N)"):
        got.append(s["N"])
        if len(got) == 4:
            break
    assert got == [0, 1, 2, 3]


def test_long_lists_are_fine(e):
    sol = e.once("numlist(1, 50000, L), msort(L, M), length(M, N), sum_list(M, S), last(M, X),"
                 " L = [_|T], last(T, Y)")
    assert sol["N"] == 50000 and sol["S"] == 50000 * 50001 // 2 and sol["X"] == 50000
    sol = e.once("numlist(1, 20000, L), append(L, [x], L2), reverse(L2, [H|_])")
    assert sol["H"] == "x"
    sol = e.once("numlist(1, 3000, L), maplist([X,Y]>>(Y is X+1), L, L1), last(L1, Z)")
    assert sol["Z"] == 3001


@pytest.mark.parametrize("goal,indicator", [
    ("arg(a, f(x), _)", "arg/3"), ("length(L, a)", "length/2"),
    ("atom_concat(f(x), a, _)", "atom_concat/3"), ("atom_concat(X, Y, f(x))", "atom_concat/3"),
])
def test_wrapped_builtins_report_the_public_predicate(e, goal, indicator):
    from iras.logic.writer import term_to_text

    with pytest.raises(PrologError) as info:
        e.once(goal)
    ctx = info.value.term.args[1]
    assert ctx.name == "context" and term_to_text(ctx.args[0]) == indicator
