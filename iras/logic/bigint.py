"""Integer <-> decimal text of any size, whatever sys.get_int_max_str_digits() says.

CPython (3.11+) refuses str(n) and int(s) past 4,300 digits by default; the limit is a
process-wide setting the host may set or reset at any time, so the engine does not depend on
it: small integers go through str/int, big ones through decimal.Decimal, whose conversions
are exact and unlimited (10**100000: 0.2 s each way).
"""

from __future__ import annotations

import decimal

_BITS = 13_000  # below this, str(n) has at most 3,914 digits: inside the default limit
_DIGITS = 4_000

_CONTEXT = decimal.Context(prec=decimal.MAX_PREC, Emax=decimal.MAX_EMAX,
                           Emin=decimal.MIN_EMIN)


def text_from_int(n: int) -> str:
    """Return the decimal text of n (with '-' when negative)."""
    if n.bit_length() < _BITS:
        return str(n)
    return str(decimal.Decimal(n))


def int_from_text(s: str) -> int:
    """Return the integer of a decimal digit string (optional sign, '_' separators as int())."""
    if len(s) < _DIGITS:
        return int(s)
    try:
        d = _CONTEXT.create_decimal(s.strip().replace("_", ""))
    except decimal.InvalidOperation:
        raise ValueError(f"not a decimal integer: {s[:20]}...") from None
    if not d.is_finite() or d.as_tuple().exponent != 0:
        raise ValueError(f"not a decimal integer: {s[:20]}...")
    return int(d)


# ---- products and powers that a limit can stop -----------------------------------------------
# CPython multiplies in C and cannot be interrupted: 7**(10**7) takes seconds in one call. These
# split the work (Karatsuba above CUT bits, as CPython does below it) and call tick() after
# each piece, so the engine's time limit fires within one piece of its deadline.

CUT = 1 << 17          # bits: one C multiplication of two such numbers takes about 10 ms
BIG_RESULT = 1 << 20   # bits: smaller powers are computed by Python's pow at once


def mul_checked(a: int, b: int, tick) -> int:
    """Return a * b, calling tick() between pieces of at most CUT x CUT bits."""
    r = _kmul(abs(a), abs(b), tick)
    return -r if (a < 0) != (b < 0) else r


def _kmul(a: int, b: int, tick) -> int:
    na, nb = a.bit_length(), b.bit_length()
    if na < nb:
        a, b, na, nb = b, a, nb, na
    if na < 2 * CUT or nb < 64:  # small, or linear in C (a few limbs of b)
        r = a * b
        tick()
        return r
    n = na >> 1
    a1, a0 = a >> n, a & ((1 << n) - 1)
    if a is b:  # a square: squares all the way down (CPython squares faster than it multiplies)
        z2 = _kmul(a1, a1, tick)
        z0 = _kmul(a0, a0, tick)
        s = a1 + a0
        return (z2 << (2 * n)) + ((_kmul(s, s, tick) - z2 - z0) << n) + z0
    if nb <= n:  # lopsided: b fits in the low half
        return (_kmul(a1, b, tick) << n) + _kmul(a0, b, tick)
    b1, b0 = b >> n, b & ((1 << n) - 1)
    z2 = _kmul(a1, b1, tick)
    z0 = _kmul(a0, b0, tick)
    z1 = _kmul(a1 + a0, b1 + b0, tick) - z2 - z0
    return (z2 << (2 * n)) + (z1 << n) + z0


def pow_checked(base: int, exp: int, tick) -> int:
    """Return base ** exp (exp >= 0), calling tick() between pieces when the result is big."""
    if exp * max(1, abs(base).bit_length()) < BIG_RESULT:
        return base**exp
    result = 1
    for bit in bin(exp)[2:]:
        result = mul_checked(result, result, tick)
        if bit == "1":
            result = mul_checked(result, base, tick)
    return result
