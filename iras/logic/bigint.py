"""Integer <-> decimal text of any size, whatever sys.get_int_max_str_digits() says.

CPython (3.11+) refuses str(n) and int(s) past 4,300 digits by default; the limit is a
process-wide setting the host may set or reset at any time, so the engine does not depend on
it: small integers go through str/int, big ones through decimal.Decimal, whose conversions
are exact and unlimited (10**100000: 0.2 s each way).
"""

from __future__ import annotations

import decimal
import math

_BITS = 13_000  # below this, str(n) has at most 3,914 digits: inside the default limit
_DIGITS = 4_000

_CONTEXT = decimal.Context(prec=decimal.MAX_PREC, Emax=decimal.MAX_EMAX,
                           Emin=decimal.MIN_EMIN)


def text_from_int(n: int) -> str:
    """Return the decimal text of n (with '-' when negative)."""
    if n.bit_length() < _BITS:
        return str(n)
    if n.bit_length() < TEXT_FAST:
        return str(decimal.Decimal(n))
    from iras.logic.builtins.arith import _tick  # the running query's limits reach inside

    return text_from_int_checked(n, _tick)


def int_from_text(s: str) -> int:
    """Return the integer of a decimal digit string (optional sign, '_' separators as int())."""
    if len(s) < _DIGITS:
        return int(s)
    from iras.logic.builtins.arith import _tick  # the running query's limits reach inside

    return int_from_text_checked(s, _tick)


def int_from_text_checked(s: str, tick) -> int:
    """int_from_text, divide and conquer on the digits (CPython 3.12's _pylong algorithm) with
    tick() between pieces: Decimal -> int is quadratic in one C call (10^6 digits: 38 s)."""
    t = s.strip().replace("_", "")
    neg = t[:1] == "-"
    if t[:1] in "+-":
        t = t[1:]
    if not t.isdecimal():
        raise ValueError(f"not a decimal integer: {s[:20]}...")
    if len(t) < _DIGITS:
        n = int(t)
    else:
        n = _int_of_digits(t, tick)
    return -n if neg else n


_PIECE_DIGITS = 2048     # int() converts this many digits at once (inside the 4,300 limit)
_TICK_DIGITS = 1 << 15   # pieces at least this long tick once they are combined


def _int_of_digits(t: str, tick) -> int:
    mem: dict = {}

    def w5pow(w: int) -> int:  # 5**w (10**w is 5**w << w), memoized along the halvings
        r = mem.get(w)
        if r is None:
            if w <= _PIECE_DIGITS:
                r = 5**w
            elif w - 1 in mem:
                r = mem[w - 1] * 5
            else:
                h = w >> 1
                r = _mul_ticked(w5pow(h), w5pow(w - h), tick)
            mem[w] = r
        return r

    def inner(a: int, b: int) -> int:
        if b - a <= _PIECE_DIGITS:
            return int(t[a:b])
        mid = (a + b + 1) >> 1
        r = inner(mid, b) + (_mul_ticked(inner(a, mid), w5pow(b - mid), tick) << (b - mid))
        if b - a >= _TICK_DIGITS:
            tick()
        return r

    return inner(0, len(t))


def _mul_ticked(a: int, b: int, tick) -> int:
    if a.bit_length() < 2 * CUT or b.bit_length() < 2 * CUT:
        return a * b
    return _kmul(a, b, tick)


# ---- gcd that a limit can stop ---------------------------------------------------------------
# math.gcd is Lehmer's algorithm in C, quadratic in one call (2 x 10^6 bits: 2 s; 10^7 bits:
# minutes). gcd_checked runs Lehmer's reduction in Python rounds: Euclid on the top LEHMER_BITS
# of a and b gives cofactors (u, v) of half that size, and the pair of consecutive rows
# applied to the full a and b keeps their gcd (the matrix is unimodular whatever the
# truncation did) while both shrink by about LEHMER_BITS / 2 bits; tick() after each round.

GCD_FAST = 1 << 16   # bits: below, one math.gcd call is quick (~10 ms)
LEHMER_BITS = 4096


def gcd_checked(a: int, b: int, tick) -> int:
    """Return gcd(a, b) (non-negative), calling tick() between rounds when both are huge."""
    a, b = abs(a), abs(b)
    if a < b:
        a, b = b, a
    while b.bit_length() >= GCD_FAST:
        n = a.bit_length()
        if b.bit_length() < n - LEHMER_BITS // 2:  # lopsided: one division step
            a, b = b, divmod_checked(a, b, tick)[1]
            tick()
            continue
        x, y = _lehmer_round(a, b, n - LEHMER_BITS)
        if max(x, y) >= a:  # no progress from the top bits (cannot happen in practice)
            x, y = b, divmod_checked(a, b, tick)[1]
        a, b = (x, y) if x >= y else (y, x)
        tick()
    return math.gcd(a, b)


def _lehmer_round(a: int, b: int, shift: int) -> tuple[int, int]:
    """|u0 a + v0 b|, |u1 a + v1 b| for consecutive Euclid cofactor rows of the top bits."""
    r0, r1 = a >> shift, b >> shift
    u0, v0, u1, v1 = 1, 0, 0, 1
    half = 1 << (LEHMER_BITS // 2)
    while r1 >= half:
        q, r = divmod(r0, r1)
        r0, r1 = r1, r
        u0, v0, u1, v1 = u1, v1, u0 - q * u1, v0 - q * v1
    return abs(u0 * a + v0 * b), abs(u1 * a + v1 * b)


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


# ---- quotients and decimal text that a limit can stop ----------------------------------------
# CPython 3.11 divides and converts to decimal in quadratic time, in one C call: 7**(10**6)
# written out took 13 s, a 2.8-million-bit by 1.6-million-bit division 2.7 s, and neither
# saw a time limit. These are CPython 3.12's _pylong algorithms (Burnikel-Ziegler division,
# divide-and-conquer conversion through decimal), with tick() called between pieces.

DIV_LIMIT = 4000       # bits of quotient below which one C divmod is quick
DIV_WORK = 1 << 22     # quotient bits x divisor bits below which one C divmod is quick
TICK_BITS = 1 << 20    # the division's work between two ticks (bits of divisor per digit)


def divmod_checked(a: int, b: int, tick) -> tuple[int, int]:
    """Return divmod(a, b) (floor, as Python), calling tick() between pieces when it is big."""
    if b == 0:
        raise ZeroDivisionError("integer division by zero")
    nb = b.bit_length()
    if nb <= 64 or (a.bit_length() - nb) * nb <= DIV_WORK * 64:
        return divmod(a, b)
    if b < 0:
        q, r = divmod_checked(-a, -b, tick)
        return q, -r
    if a < 0:
        q, r = divmod_checked(~a, b, tick)
        return ~q, b + ~r
    return _divmod_pos(a, b, _Ticker(tick))


class _Ticker:
    """Calls tick() once per TICK_BITS of division work."""

    __slots__ = ("left", "tick")

    def __init__(self, tick) -> None:
        self.tick = tick
        self.left = TICK_BITS

    def work(self, bits: int) -> None:
        self.left -= bits
        if self.left <= 0:
            self.left = TICK_BITS
            self.tick()


def _mul(a: int, b: int, tk: _Ticker) -> int:
    if a.bit_length() < 2 * CUT or b.bit_length() < 2 * CUT:
        tk.work(min(a.bit_length(), b.bit_length()))
        return a * b
    return _kmul(a, b, tk.tick)


def _div2n1n(a: int, b: int, n: int, tk: _Ticker) -> tuple[int, int]:
    """Divide a (a < 2**n * b) by b of exactly n bits (recursive, Burnikel-Ziegler)."""
    if a.bit_length() - n <= DIV_LIMIT:
        tk.work(n)
        return divmod(a, b)
    pad = n & 1
    if pad:
        a <<= 1
        b <<= 1
        n += 1
    half = n >> 1
    mask = (1 << half) - 1
    b1, b2 = b >> half, b & mask
    q1, r = _div3n2n(a >> n, (a >> half) & mask, b, b1, b2, half, tk)
    q2, r = _div3n2n(r, a & mask, b, b1, b2, half, tk)
    if pad:
        r >>= 1
    return q1 << half | q2, r


def _div3n2n(a12: int, a3: int, b: int, b1: int, b2: int, n: int, tk: _Ticker):
    if a12 >> n == b1:
        q, r = (1 << n) - 1, a12 - (b1 << n) + b1
    else:
        q, r = _div2n1n(a12, b1, n, tk)
    r = (r << n | a3) - _mul(q, b2, tk)
    while r < 0:
        q -= 1
        r += b
    return q, r


def _divmod_pos(a: int, b: int, tk: _Ticker) -> tuple[int, int]:
    """Schoolbook division in base 2**n (n = bits of b), each digit by _div2n1n."""
    n = b.bit_length()
    digits = []  # a's base-2**n digits, most significant first
    top = a.bit_length()
    shift = ((top + n - 1) // n - 1) * n
    while shift >= 0:
        digits.append((a >> shift) & ((1 << n) - 1))
        shift -= n
        tk.work(n >> 6)
    r = 0
    q = 0
    for d in digits:
        qd, r = _div2n1n((r << n) + d, b, n, tk)
        q = (q << n) | qd
    return q, r


def _decimal_of(n: int, tick) -> decimal.Decimal:
    """Return Decimal(n) for n >= 0, divide and conquer on the bits (ticks between pieces)."""
    d2 = decimal.Decimal(2)
    mem: dict = {}

    def w2pow(w: int):
        r = mem.get(w)
        if r is None:
            if w <= 128:
                r = d2**w
            elif w - 1 in mem:
                r = mem[w - 1] + mem[w - 1]
            else:
                h = w >> 1
                r = w2pow(h) * w2pow(w - h)
            mem[w] = r
        return r

    def inner(x: int, w: int):
        if w <= _BITS:
            return decimal.Decimal(x)
        h = w >> 1
        hi = x >> h
        lo = x - (hi << h)
        r = inner(lo, h) + inner(hi, w - h) * w2pow(h)
        if w >= CUT:
            tick()
        return r

    with decimal.localcontext(_CONTEXT) as ctx:
        ctx.traps[decimal.Inexact] = True
        return inner(n, n.bit_length())


TEXT_FAST = 1 << 18  # bits: below, Decimal(n) converts at once (280,000 bits: 0.13 s)


def text_from_int_checked(n: int, tick) -> str:
    """Return the decimal text of n, calling tick() between pieces when n is huge."""
    if n.bit_length() < TEXT_FAST:
        return str(n) if n.bit_length() < _BITS else str(decimal.Decimal(n))
    s = str(_decimal_of(abs(n), tick))
    return "-" + s if n < 0 else s
