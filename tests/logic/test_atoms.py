"""Atoms, strings and characters through the real Engine (double_quotes=codes by default)."""

from __future__ import annotations

import pytest

pytest.importorskip("iras.logic.engine")

from iras.logic import Engine, PrologError


@pytest.fixture(scope="module")
def e():
    return Engine()


ROWS = [
    ("atom_codes(A, \"abc\")", "A", ["abc"]),
    ("atom_chars(X, [a, b])", "X", ["ab"]),
    ("atom_chars(123, L)", "L", [["1", "2", "3"]]),
    ("char_code(C, 0'z)", "C", ["z"]),
    ("atom_length('héllo', N)", "N", [5]),
    ("atom_concat(X, Y, ab)", "X", ["", "a", "ab"]),
    ("atom_concat(abc, X, abcdef)", "X", ["def"]),
    ("sub_atom(hello, B, 2, 0, S)", "S", ["lo"]),
    ("sub_atom(abab, B, _, _, ab)", "B", [0, 2]),
    ("number_codes(N, \" 42\")", "N", [42]),
    ("number_chars(N, ['0', x, f, f])", "N", [255]),
    ("atom_number('3.5e2', N)", "N", [350.0]),
    ("atom_number(A, 12)", "A", ["12"]),
    ("A = x, atom_string(A, S), string(S)", "A", ["x"]),
    ("upcase_atom('mIx 1', U)", "U", ["MIX 1"]),
    ("downcase_atom('MiX', U)", "U", ["mix"]),
    ("atomic_list_concat([a, 1, 2.5, 's'], X)", "X", ["a12.5s"]),
    ("atomic_list_concat([a, b, c], '-', X)", "X", ["a-b-c"]),
    ("atomic_list_concat(L, '-', 'a-b')", "L", [["a", "b"]]),
    ("term_to_atom(f(X, 'A b'), T)", "T", None),
    ("string_concat(S1, S2, ab), atom_string(A, S1)", "A", ["", "a", "ab"]),
    ("split_string('a b  c', ' ', '', P), length(P, N)", "N", [4]),
    ("string_chars(S, [h, i]), string_length(S, N)", "N", [2]),
    ("string_codes(S, [104]), string_to_atom(S, A)", "A", ["h"]),
    ("sub_string(hello, 1, 3, _, S), atom_string(A, S)", "A", ["ell"]),
    ("number_string(N, '  7')", "N", [7]),
    ("char_type(a, alpha)", "_", [None]),
    ("char_type(X, to_lower(a))", "X", ["A", "a"]),
    ("char_type(X, digit(5))", "X", ["5"]),
    ("code_type(0'9, digit(W))", "W", [9]),
    ("atom_to_term('foo(X, Y, X)', T, B), length(B, N)", "N", [2]),
]


@pytest.mark.parametrize("goal,var,expected", ROWS)
def test_rows(e, goal, var, expected):
    sols = list(e.query(goal))
    assert sols, goal
    if expected is None:
        return
    if expected == [None]:
        assert len(sols) == 1
        return
    assert [s[var] for s in sols] == expected


ERRORS = [
    ("atom_length(X, N)", "instantiation_error"),
    ("atom_length(f(x), N)", "type_error(atom,f(x))"),
    ("atom_length(abc, -1)", "domain_error(not_less_than_zero,-1)"),
    ("atom_codes(X, [0'a|_])", "instantiation_error"),
    ("atom_chars(X, [a|b])", "type_error(list,[a|b])"),
    ("char_code(X, 0x110000)", "representation_error(character_code)"),
    ("number_codes(X, \"3x\")", "syntax_error(illegal_number)"),
    ("number_chars(X, [a|_])", "instantiation_error"),
    ("atom_concat(X, b, Y)", "instantiation_error"),
    ("sub_atom(X, B, L, A, S)", "instantiation_error"),
    ("sub_atom(abc, B, L, A, f(x))", "type_error(atom,f(x))"),
    ("atomic_list_concat([a|_], X)", "instantiation_error"),
    ("atomic_list_concat(L, '', abc)", "domain_error(non_empty_atom,'')"),
    ("atom_number(X, Y)", "instantiation_error"),
]


@pytest.mark.parametrize("goal,formal", ERRORS)
def test_errors(e, goal, formal):
    from iras.logic.writer import term_to_text

    with pytest.raises(PrologError) as info:
        e.once(goal)
    assert term_to_text(info.value.term.args[0], quoted=True) == formal


def test_unicode_atoms(e):
    assert e.once("atom_length('κόσμε', N)")["N"] == 5
    assert e.once("atom_codes(A, [0x1F600])")["A"] == "\U0001F600"
    assert e.once("sub_atom('αβγ', 1, 1, _, S)")["S"] == "β"
