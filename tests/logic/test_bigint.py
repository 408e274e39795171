"""Big integers everywhere and atoms with lone surrogates (issue 19 item 4).

The engine must not depend on sys.set_int_max_str_digits: every test runs with CPython's
default limit (4,300 digits) set explicitly.
"""

from __future__ import annotations

import io
import sys

import pytest

from iras.logic.bigint import int_from_text, text_from_int
from iras.logic.engine import Engine
from iras.logic.textout import write_text

DIGITS = 5001  # 10**5000


@pytest.fixture(autouse=True)
def default_limit():
    old = sys.get_int_max_str_digits()
    sys.set_int_max_str_digits(4300)
    yield
    sys.set_int_max_str_digits(old)


@pytest.fixture
def engine():
    out = io.StringIO()
    return Engine(output=out), out


# (goal after X is 10**5000, what it prints)
ROWS = [
    ("write(X)", "1" + "0" * 5000),
    ("writeq(-(X))", "-(1" + "0" * 5000 + ")"),
    ("Y is -X, print(Y)", "-1" + "0" * 5000),
    ("write_canonical(X)", "1" + "0" * 5000),
    ("format('~d', [X])", "1" + "0" * 5000),
    ("format('~a', [X])", "1" + "0" * 5000),
    ("format('~D', [X])", "100" + ",000" * 1666),
    ("number_codes(X, C), length(C, N), write(N)", str(DIGITS)),
    ("number_chars(X, C), number_chars(Y, C), Y == X, write(ok)", "ok"),
    ("atom_number(A, X), atom_length(A, N), write(N)", str(DIGITS)),
    ("Y is -X, number_codes(Y, C), atom_codes(A, C), atom_number(A, Z), Z == Y, write(ok)", "ok"),
    ("term_to_atom(X, A), term_to_atom(Y, A), Y == X, write(ok)", "ok"),
    ("number_string(X, S), string_length(S, N), write(N)", str(DIGITS)),
    ("atomic_list_concat([X, a], A), atom_length(A, N), write(N)", str(DIGITS + 1)),
    ("format(atom(A), '~w', [X]), atom_length(A, N), write(N)", str(DIGITS)),
    ("Y is X * X, number_codes(Y, C), length(C, N), write(N)", "10001"),
]


@pytest.mark.parametrize(("goal", "expected"), ROWS)
def test_big_integers_convert(engine, goal, expected):
    e, out = engine
    assert e.once(f"X is 10**5000, ({goal})") is not None
    assert out.getvalue() == expected


def test_a_big_literal_reads(engine):
    e, out = engine
    e.once("X = " + "7" * 6000 + ", Y is X mod 10, write(Y)")
    assert out.getvalue() == "7"


def test_text_conversions_round_trip():
    for n in (0, -1, 10**4299, -(10**4300) - 1, 3**20000, -(7**30000)):
        s = text_from_int(n)
        assert int_from_text(s) == n
    assert int_from_text("1_000") == 1000
    for bad in ("1" * 5000 + ".5", "x" * 5000, "1" * 4500 + "e3"):
        with pytest.raises(ValueError):
            int_from_text(bad)


def _utf8_stream():
    raw = io.BytesIO()
    return io.TextIOWrapper(raw, encoding="utf-8", errors="strict"), raw


def test_lone_surrogates_write_as_swi(monkeypatch):
    stream, raw = _utf8_stream()
    monkeypatch.setattr(sys, "stdout", stream)
    e = Engine()
    e.once("atom_codes(A, [0'a, 0xD800, 0'b]), write(A), nl, writeq(A), nl, print(A), nl")
    stream.flush()
    # SWI-Prolog 9.0.4: the UTF-8 bytes of the code for write, an escape for writeq
    assert raw.getvalue() == b"a\xed\xa0\x80b\n'a\\xd800\\b'\n'a\\xd800\\b'\n"


def test_writeq_of_a_surrogate_reads_back():
    e = Engine()
    assert e.once("atom_codes(A, [0xDFFF, 0'x]), format(atom(S), '~q', [A]), "
                  "term_to_atom(T, S), T == A") is not None


def test_write_text_without_a_byte_buffer():
    class Ascii(io.StringIO):
        encoding = "ascii"

        def write(self, s):
            s.encode("ascii")
            return super().write(s)

    out = Ascii()
    write_text(out, "a\ud800é")
    assert out.getvalue() == "a\\ud800\\xe9"


# ---- huge products, quotients and texts in pieces (the limits reach inside them) ------------

def _ticks():
    seen = []
    return seen, lambda: seen.append(1)


# (bits of a, bits of b): quotients past DIV_WORK go through Burnikel-Ziegler
DIV_ROWS = [(10**5, 3 * 10**4), (10**6, 4 * 10**5), (300_000, 100_000), (10**6, 100),
            (400_000, 70_000), (300_000, 299_000), (64, 64), (500_000, 500_001)]


@pytest.mark.parametrize(("na", "nb"), DIV_ROWS)
def test_divmod_checked_is_divmod(na, nb):
    import random

    from iras.logic.bigint import divmod_checked

    rnd = random.Random(na * 7 + nb)
    a, b = rnd.getrandbits(na) | (1 << (na - 1)), rnd.getrandbits(nb) | (1 << (nb - 1)) | 1
    seen, tick = _ticks()
    for sa in (1, -1):
        for sb in (1, -1):
            assert divmod_checked(sa * a, sb * b, tick) == divmod(sa * a, sb * b)
    if na >= 10**6 and nb >= 10**5:
        assert seen, "a big division ticked no piece"


def test_divmod_checked_by_zero():
    from iras.logic.bigint import divmod_checked

    with pytest.raises(ZeroDivisionError):
        divmod_checked(1 << 100000, 0, lambda: None)


@pytest.mark.parametrize("bits", [300_000, 600_001])
def test_text_of_huge_integer_in_pieces(bits):
    from iras.logic.bigint import text_from_int_checked

    n = (1 << bits) // 3
    seen, tick = _ticks()
    text = text_from_int_checked(-n, tick)
    sys.set_int_max_str_digits(0)
    assert text == "-" + str(n)
    assert seen, "the conversion ticked no piece"


# goals on integers past 64 bits that take the pieced paths (each against Python's answer)
BIG_ARITH = [
    ("Z is X // Y", lambda x, y: abs(x) // abs(y) * (1 if (x >= 0) == (y >= 0) else -1)),
    ("Z is X div Y", lambda x, y: x // y),
    ("Z is X mod Y", lambda x, y: x % y),
    ("Z is X rem Y", lambda x, y: (abs(x) % abs(y)) * (-1 if x < 0 else 1)),
    ("Z is X * Y", lambda x, y: x * y),
    ("Z is X * Y * 3", lambda x, y: x * y * 3),
]


@pytest.mark.parametrize(("goal", "fn"), BIG_ARITH)
@pytest.mark.parametrize(("sx", "sy"), [(1, 1), (-1, 1), (1, -1), (-1, -1)])
def test_big_arithmetic_exact(engine, goal, fn, sx, sy):
    e, _ = engine
    e.consult_text(f"big_op(X, Y, Z) :- {goal}.")  # compiled: the clause's own fast path
    x = sx * ((1 << 300_000) // 7)
    y = sy * ((1 << 100_000) // 11 + 1)
    from iras.logic.terms import Struct, Var

    z = Var()
    sols = list(e.solve(Struct("big_op", (x, y, z))))
    assert len(sols) == 1
    assert sols[0].args[2] == fn(x, y)
    sol = e.once(f"X = {x >> 299_000}, Y = {y >> 99_000}, {goal}")  # is/2 called
    assert sol["Z"] == fn(x >> 299_000, y >> 99_000)
