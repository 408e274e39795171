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
