"""Big atoms (issue 19.7): 10^6-character round trips through atom_codes/atom_chars/atom_length/
atom_concat/sub_atom give the same atom back; the fast conversion keeps every error of the
checked one. Speed: `python -m bench.engine_atoms` (no timing here)."""

from __future__ import annotations

import pytest

from iras.logic import Engine, PrologError
from iras.logic.terms import Struct, Var, list_to_python

N = 1_000_000


@pytest.fixture(scope="module")
def engine():
    return Engine()


def _run(e, goal_text: str, big: str, *names: str) -> dict:
    goal, varnames = e.parse_goal(goal_text)
    bound = Struct(",", (Struct("=", (varnames["A"], big)), goal))
    (sol,) = list(e.query_terms(bound, {n: varnames[n] for n in names}, timeout=300))
    return sol


def test_round_trip_of_a_million_characters(engine):
    big = "".join(chr(0x61 + i % 26) for i in range(N - 2)) + "\u00e9\U0001f600"
    sol = _run(engine, "atom_codes(A, L), atom_codes(B, L), atom_chars(A, C), atom_chars(D, C), "
                       "atom_length(A, N), atom_concat(A, A, AA), atom_length(AA, NN), "
                       "atom_concat(X, '\U0001f600', A), atom_length(X, NX), "
                       "sub_atom(A, 500000, 3, _, S), sub_atom(A, _, 2, 0, T), "
                       "L = [F|_], last(C, Z)",
               big, "B", "D", "N", "NN", "NX", "S", "T", "F", "Z")
    assert sol["B"] == big and sol["D"] == big
    assert (sol["N"], sol["NN"], sol["NX"]) == (N, 2 * N, N - 1)
    assert sol["S"] == big[500000:500003] and sol["T"] == "\u00e9\U0001f600"
    assert sol["F"] == 0x61 and sol["Z"] == "\U0001f600"


ROWS = [
    ("atom_codes(A, [0'a, 0'b])", "ab"),
    ("X = 0'c, atom_codes(A, [0'a, X])", "ac"),
    ("atom_codes(A, [])", "''"),
    ("atom_chars(A, [a, b])", "ab"),
    ("atom_chars(A, [])", "''"),
    ("X = b, atom_chars(A, [a, X])", "ab"),
    ("atom_codes(A, [0x10FFFF])", "\U0010ffff"),
    ("atom_codes(A, [a])", "type_error(integer,a)"),
    ("atom_codes(A, [-1])", "representation_error(character_code)"),
    ("atom_codes(A, [1114112])", "representation_error(character_code)"),
    ("atom_codes(A, [0'a, _])", "instantiation_error"),
    ("atom_chars(A, [a, bc])", "type_error(character,bc)"),
    ("atom_chars(A, [0'a])", "type_error(character,97)"),
    ("atom_chars(A, ['[]'])", "type_error(character,[])"),
    ("atom_chars(A, [''])", "type_error(character,'')"),
]


@pytest.mark.parametrize("goal,expected", ROWS)
def test_list_to_atom_rows(engine, goal, expected):
    try:
        sol = engine.once(goal)
        got = sol["A"] if sol["A"] != "" else "''"
    except PrologError as e:
        got = _formal(e)
    assert got == expected


def _formal(e: PrologError) -> str:
    from iras.logic.writer import term_to_text

    return term_to_text(e.term.args[0], quoted=True)


def test_a_var_is_not_a_code(engine):
    v = Var()
    with pytest.raises(PrologError, match="instantiation_error"):
        engine.solve_once(Struct("atom_codes", (Var(), Struct(".", (v, "[]")))))


SUB_ROWS = [  # sub_atom/5 with the sub-atom known: every occurrence, overlapping ones too
    ("findall(B-A, sub_atom(abcabca, B, _, A, a), L)", "[0-6,3-3,6-0]"),
    ("findall(B, sub_atom(aaaa, B, _, _, aa), L)", "[0,1,2]"),
    ("findall(B, sub_atom(aaaa, B, _, _, ''), L)", "[0,1,2,3,4]"),
    ("findall(B, sub_atom(abcab, B, _, 0, ab), L)", "[3]"),
    ("findall(B, sub_atom(abcab, B, _, 1, ab), L)", "[]"),
    ("findall(B, sub_atom(ab, B, _, 5, ab), L)", "[]"),
    ("findall(B, sub_atom(aaaa, 3, _, _, aa), L)", "[]"),
    ("findall(N, sub_atom(abab, 2, N, 0, ab), L)", "[2]"),
    ("findall(B, sub_atom(abc, B, 2, _, ab), L)", "[0]"),
    ("findall(B, sub_atom(abc, B, 3, _, ab), L)", "[]"),
]


@pytest.mark.parametrize("goal,expected", SUB_ROWS)
def test_sub_atom_with_a_known_sub_atom(engine, goal, expected):
    sol = engine.once(f"{goal}, format(atom(T), 'L=~w', [L])")  # 'L=[]' stays an atom
    assert sol["T"] == "L=" + expected


def test_sub_atom_finds_the_occurrences_of_a_million_characters(engine):
    big = "ab" * (N // 2) + "zq"
    sol = _run(engine, "findall(B, sub_atom(A, B, _, _, zq), L), "
                       "aggregate_all(count, sub_atom(A, _, _, _, ba), C)", big, "L", "C")
    assert list_to_python(sol["L"]) == [N] and sol["C"] == N // 2 - 1


@pytest.mark.parametrize("limit, fits", [(120_000_000, True), (100_000_000, False)])
def test_code_lists_count_what_a_cell_takes(limit, fits):
    """A list cell takes 112 bytes (machine.CELL_OBJECT_BYTES x 2): 10^6 codes fit in 120 MB
    (at the 128 bytes counted before they did not) and not in 100 MB."""
    e = Engine()
    goal = (f"set_prolog_flag(stack_limit, {limit}), "
            "catch((atom_codes(A, L), atom_codes(B, L), B == A, R = ok), "
            "error(resource_error(E), _), R = E)")
    assert _run(e, goal, "a" * N, "R")["R"] == ("ok" if fits else "memory")
