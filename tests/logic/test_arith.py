"""is/2 and the comparisons through the real Engine: value rows, ISO error rows, properties."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

pytest.importorskip("iras.logic.engine")

from iras.logic import Engine, PrologError


@pytest.fixture(scope="module")
def e():
    return Engine()


def value(e, expr):
    return e.once(f"X is {expr}")["X"]


VALUES = [
    ("7/2", 3.5), ("4/2", 2), ("-7//2", -3), ("7 mod -2", -1), ("-7 rem 2", -1),
    ("2**3", 8), ("2**(-1)", 0.5), ("2^100", 2**100), ("2.0^2", 4.0), ("1^(-5)", 1),
    ("max(1, 2.5)", 2.5), ("min(3, 2)", 2), ("abs(-4)", 4), ("sign(-2.0)", -1.0),
    ("gcd(12, 18)", 6), ("msb(1024)", 10), ("5 xor 3", 6), ("\\ 0", -1), ("1 << 3", 8),
    ("-16 >> 2", -4), ("12 /\\ 10", 8), ("12 \\/ 10", 14), ("sqrt(2.25)", 1.5),
    ("truncate(3.7)", 3), ("round(2.5)", 3), ("round(-2.5)", -3), ("ceiling(2.1)", 3),
    ("floor(-2.1)", -3), ("integer(2.4)", 2), ("float(7)", 7.0),
    ("float_integer_part(3.7)", 3.0), ("float_fractional_part(-1.5)", -0.5),
    ("atan2(1.0, 0.0)", math.pi / 2), ("atan(1.0, 0.0)", math.pi / 2), ("exp(1)", math.e),
    ("log(e)", 1.0), ("log(2, 1024)", 10.0), ("log2(1024)", 10.0), ("cot(1.0)", 1 / math.tan(1)),
    ("sin(0)", 0.0), ("cos(0)", 1.0), ("tan(0)", 0.0), ("asin(1)", math.pi / 2),
    ("acos(1)", 0.0), ("pi", math.pi), ("e", math.e), ("epsilon", 2.220446049250313e-16),
    ("max_tagged_integer", (1 << 60) - 1), ("inf", math.inf), ("3 + 11.0", 14.0),
    ("123456789012345678901234567890 * 2", 246913578024691357802469135780),
    ("cmpflags(2, 1)", 1), ("- (3 - 11)", 8), ("\"a\" + 0", 97),
]


@pytest.mark.parametrize("expr,expected", VALUES)
def test_values(e, expr, expected):
    got = value(e, expr)
    assert type(got) is type(expected)
    assert got == pytest.approx(expected)


def test_nan_and_random(e):
    assert math.isnan(value(e, "nan"))
    r = value(e, "random(10)")
    assert type(r) is int and 0 <= r < 10
    f = value(e, "random_float")
    assert 0.0 <= f < 1.0


ERRORS = [
    ("X is foo+1", "type_error(evaluable,foo/0)"),
    ("X is foo(1,2,3)", "type_error(evaluable,foo/3)"),
    ("X is N + 1", "instantiation_error"),
    ("X is 1/0", "evaluation_error(zero_divisor)"),
    ("X is 1.0/0", "evaluation_error(zero_divisor)"),
    ("X is 1//0", "evaluation_error(zero_divisor)"),
    ("X is 1 mod 0", "evaluation_error(zero_divisor)"),
    ("X is 0**(-1)", "evaluation_error(zero_divisor)"),
    ("X is sqrt(-1)", "evaluation_error(undefined)"),
    ("X is log(0)", "evaluation_error(undefined)"),
    ("X is log(-1.0)", "evaluation_error(undefined)"),
    ("X is acos(2)", "evaluation_error(undefined)"),
    ("X is 7.5 mod 2", "type_error(integer,7.5)"),
    ("X is 7 // 2.0", "type_error(integer,2.0)"),
    ("X is 1.5 >> 1", "type_error(integer,1.5)"),
    ("X is \\ 2.0", "type_error(integer,2.0)"),
    ("X is msb(2.0)", "type_error(integer,2.0)"),
    ("X is 2 ^ (-1)", "type_error(float,2)"),
    ("X is 1.0e308 * 10", "evaluation_error(float_overflow)"),
    ("X is exp(1000)", "evaluation_error(float_overflow)"),
    ("X is 10.0 ** 400", "evaluation_error(float_overflow)"),
    ("X is integer(inf)", "evaluation_error(undefined)"),
    ("X is a", "type_error(evaluable,a/0)"),
    ("X is [1,2]", "type_error(evaluable,'.'/2)"),
    ("1 =:= a", "type_error(evaluable,a/0)"),
    ("X < 1", "instantiation_error"),
    ("succ(X, Y)", "instantiation_error"),
    ("succ(a, Y)", "type_error(integer,a)"),
    ("succ(X, -1)", "type_error(not_less_than_zero,-1)"),
    ("plus(X, Y, 3)", "instantiation_error"),
]


@pytest.mark.parametrize("goal,formal", ERRORS)
def test_errors(e, goal, formal):
    from iras.logic.writer import term_to_text

    with pytest.raises(PrologError) as info:
        e.once(goal)
    t = info.value.term
    assert t.name == "error"
    assert term_to_text(t.args[0], quoted=True) == formal


COMPARISONS = [
    ("1 =:= 1.0", True), ("1 =\\= 1.0", False), ("0.333 =:= 1/3", False), ("1 < 2", True),
    ("2 =< 2.0", True), ("3 > 2+2", False), ("3*2 >= 7-1", True), ("2**0.5 < 1.5", True),
]


@pytest.mark.parametrize("goal,expected", COMPARISONS)
def test_comparisons(e, goal, expected):
    assert (e.once(goal) is not None) is expected


def test_long_expression_is_iterative(e):
    expr = "+".join(["1"] * 100_000)
    assert value(e, expr) == 100_000


@settings(max_examples=60, deadline=None)
@given(st.integers(-10**20, 10**20), st.integers(-10**20, 10**20))
def test_integer_ops_match_python(a, b):
    e = ENGINE
    sol = e.once(f"X is ({a}) + ({b}), Y is ({a}) * ({b}), Z is ({a}) - ({b})")
    assert (sol["X"], sol["Y"], sol["Z"]) == (a + b, a * b, a - b)
    if b != 0:
        sol = e.once(f"Q is ({a}) // ({b}), R is ({a}) rem ({b}), M is ({a}) mod ({b})")
        q = abs(a) // abs(b) * (1 if (a >= 0) == (b >= 0) else -1)
        assert sol["Q"] == q and sol["R"] == a - b * q and sol["M"] == a % b
        # ISO: X =:= (X // Y) * Y + X rem Y
        assert e.once(f"({a}) =:= (({a}) // ({b})) * ({b}) + ({a}) rem ({b})") is not None


ENGINE = Engine()
