"""gcd of huge integers and reading huge decimal text, in pieces a limit can stop (issue 19.5):
the results equal CPython's math.gcd and int() exactly, and the work calls tick() between
pieces (the timeout itself: tests/logic/test_limits_builtins.py)."""

from __future__ import annotations

import math
import random
import sys

import pytest

from iras.logic.bigint import GCD_FAST, gcd_checked, int_from_text, int_from_text_checked
from iras.logic.engine import Engine
from iras.logic.terms import Struct


class Ticks:
    """Counts the calls of tick()."""

    def __init__(self) -> None:
        self.n = 0

    def __call__(self) -> None:
        self.n += 1


def _pair(kind: str, rng: random.Random) -> tuple[int, int]:
    g = rng.getrandbits(5000) | 1
    big = 200_000
    if kind == "common factor":
        return rng.getrandbits(big) * g, rng.getrandbits(big) * g
    if kind == "coprime-ish":
        return rng.getrandbits(big) | 1 << big, rng.getrandbits(big - 300) | 1 << (big - 300)
    if kind == "lopsided":
        return rng.getrandbits(3 * big) * g, rng.getrandbits(big // 2) * g
    if kind == "negative":
        return -rng.getrandbits(big) * g, rng.getrandbits(big) * g
    if kind == "equal":
        x = rng.getrandbits(big)
        return x, x
    if kind == "divides":
        x = rng.getrandbits(big // 2) | 1 << (big // 2)
        return x * rng.getrandbits(big // 2), -x
    if kind == "zero":
        return rng.getrandbits(big), 0
    if kind == "powers":
        return 3**150000 * 2**70000, 3**140000 * 5**50000
    raise AssertionError(kind)


KINDS = ["common factor", "coprime-ish", "lopsided", "negative", "equal", "divides", "zero",
         "powers"]


@pytest.mark.parametrize("kind", KINDS)
def test_gcd_in_pieces_equals_math_gcd(kind):
    a, b = _pair(kind, random.Random(KINDS.index(kind)))
    ticks = Ticks()
    assert gcd_checked(a, b, ticks) == math.gcd(a, b)
    assert gcd_checked(b, a, Ticks()) == math.gcd(a, b)
    if kind not in ("zero", "equal"):
        assert ticks.n > 0  # the limits are reached between rounds


def test_gcd_ticks_grow_with_the_size():
    rng = random.Random(5)
    a, b = rng.getrandbits(400_000), rng.getrandbits(400_000)
    ticks = Ticks()
    assert gcd_checked(a, b, ticks) == math.gcd(a, b)
    assert ticks.n > 100  # about one round per 2,000 bits of reduction


def test_gcd_in_prolog_equals_math_gcd():
    e = Engine()
    sol = e.once("A is 3**150000 * 2**70000, B is 3**140000 * 5**50000, G is gcd(A, B), "
                 "G =:= 3**140000, H is gcd(-A, 0), H =:= A, K is gcd(12, -18)")
    assert sol is not None and sol["K"] == 6
    assert (3**150000).bit_length() > GCD_FAST  # the rows take the Lehmer path


@pytest.fixture
def no_str_limit():
    old = sys.get_int_max_str_digits()
    sys.set_int_max_str_digits(0)  # int() as the reference
    yield
    sys.set_int_max_str_digits(old)


@pytest.mark.parametrize("digits", [4000, 4001, 10_000, 65_537, 300_000])
@pytest.mark.parametrize("sign", ["", "-", "+"])
def test_reading_digits_in_pieces_equals_int(no_str_limit, digits, sign):
    rng = random.Random(digits)
    text = sign + str(rng.randint(1, 9)) + "".join(rng.choice("0123456789")
                                                    for _ in range(digits - 1))
    ticks = Ticks()
    assert int_from_text_checked(text, ticks) == int(text)
    assert int_from_text(text) == int(text)
    if digits >= 65_536:
        assert ticks.n > 0


BAD = ["12a" * 2000, "1.5" + "0" * 5000, "1e" + "5" * 5000, "--" + "1" * 5000, "+-" + "1" * 5000,
       "", "-"]


@pytest.mark.parametrize("text", BAD)
def test_reading_bad_digits_is_a_value_error(text):
    with pytest.raises(ValueError):
        int_from_text_checked(text, Ticks())


def test_separators_and_layout_as_before(no_str_limit):
    text = "  +" + "_".join(["1234567"] * 1000) + "\n"
    assert int_from_text(text) == int(text)


SIZE_ROWS = [  # (goal, refused under a 10 MB stack_limit): results of 12.5 MB vs 1.25 MB
    ("X is 2**(10**8)", True),
    ("X is 3^(6*10**7)", True),  # 9.5 x 10^7 bits: the estimate is not bit_length's 6 x 10^7
    ("X is 1 << (10**8)", True),
    ("A is 1 << (6*10**7), X is A * A", True),
    ("X is 2**(10**7)", False),
    ("X is 1 << (10**7)", False),
    ("A is 1 << (5*10**6), X is A * A", False),
]


@pytest.mark.parametrize(("goal", "refused"), SIZE_ROWS)
def test_results_past_the_stack_limit_are_refused_before_they_start(goal, refused):
    e = Engine()
    e.once("set_prolog_flag(stack_limit, 10000000)")
    sol = e.once(f"catch(({goal}, Y = ok), error(E, _), Y = E)", timeout=60)
    y = sol["Y"]
    memory = type(y) is Struct and y.name == "resource_error" and y.args == ("memory",)
    assert memory is refused
    assert y == "ok" or refused
