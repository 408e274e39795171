"""Arithmetic: is/2 and the comparisons, with every ISO evaluable functor (ISO 8.6, 8.7, 9).

`eval_arith(m, t)` is the entry point the machine may call directly; it is iterative (an
expression 1+1+...+1 of any length evaluates without Python recursion) and has a fast path
for small integer + - * on two numbers.
"""

from __future__ import annotations

import math
import random as _random
import time

from iras.logic.bigint import GCD_FAST, divmod_checked, gcd_checked, mul_checked, pow_checked
from iras.logic.builtins.registry import ACTIVE, check_limits, det
from iras.logic.errors import (
    PrologError,
    evaluation_error,
    instantiation_error,
    type_error,
)
from iras.logic.terms import PString, Struct, Var, deref
from iras.logic.terms import Struct as _S

MAX_TAGGED_INTEGER = (1 << 60) - 1
RNG = _random.Random(0)  # seeded: the engine is deterministic unless set_random/1 changes it


def _evaluable(name, arity):
    return type_error("evaluable", _S("/", (name, arity)))


def _int(x):
    if type(x) is not int:
        raise type_error("integer", x)
    return x


def _check_float(r, *inputs):
    """Map inf/nan produced from finite inputs to ISO evaluation errors."""
    if math.isinf(r):
        if not any(type(i) is float and math.isinf(i) for i in inputs):
            raise evaluation_error("float_overflow")
    elif math.isnan(r) and not any(type(i) is float and math.isnan(i) for i in inputs):
        raise evaluation_error("undefined")
    return r


def _to_float(x):
    try:
        return float(x)
    except OverflowError:
        raise evaluation_error("float_overflow") from None


def _add(a, b):
    r = a + b
    return _check_float(r, a, b) if type(r) is float else r


def _sub(a, b):
    r = a - b
    return _check_float(r, a, b) if type(r) is float else r


BIG_OPERAND = 1 << 64  # a product or quotient with an operand this small is quick in C


def _mul(a, b):
    if type(a) is int and type(b) is int and not (
            -BIG_OPERAND < a < BIG_OPERAND or -BIG_OPERAND < b < BIG_OPERAND):
        return mul_int(a, b)
    r = a * b
    return _check_float(r, a, b) if type(r) is float else r


def _div(a, b):
    if type(a) is int and type(b) is int:
        if b == 0:
            raise evaluation_error("zero_divisor")
        if -BIG_OPERAND < b < BIG_OPERAND:
            if a % b == 0:
                return a // b
        else:
            q, r = divmod_checked(a, b, _tick)
            if r == 0:
                return q
        return _check_float(a / b, a, b)
    if b == 0:
        raise evaluation_error("zero_divisor")
    return _check_float(_to_float(a) / _to_float(b), a, b)


def _intdiv(a, b):
    _int(a), _int(b)
    if b == 0:
        raise evaluation_error("zero_divisor")
    if -BIG_OPERAND < b < BIG_OPERAND:
        q = abs(a) // abs(b)
    else:
        q = divmod_checked(abs(a), abs(b), _tick)[0]
    return q if (a >= 0) == (b >= 0) else -q


def _floordiv(a, b):
    _int(a), _int(b)
    if b == 0:
        raise evaluation_error("zero_divisor")
    if -BIG_OPERAND < b < BIG_OPERAND:
        return a // b
    return divmod_checked(a, b, _tick)[0]


def _mod(a, b):
    _int(a), _int(b)
    if b == 0:
        raise evaluation_error("zero_divisor")
    if -BIG_OPERAND < b < BIG_OPERAND:
        return a % b
    return divmod_checked(a, b, _tick)[1]


def _rem(a, b):
    _int(a), _int(b)
    if b == 0:
        raise evaluation_error("zero_divisor")
    if -BIG_OPERAND < b < BIG_OPERAND:
        r = abs(a) % abs(b)
    else:
        r = divmod_checked(abs(a), abs(b), _tick)[1]
    return -r if a < 0 else r


def mul_int(a: int, b: int) -> int:
    """a * b on two integers, both past 64 bits: refused past the size limit, and computed in
    pieces with the limits checked between them when it is big."""
    _check_bits(a.bit_length() + b.bit_length())
    return mul_checked(a, b, _tick)


def _divmod_check(a, b):
    return _int(a), _int(b)


def _min(a, b):
    if b < a:
        return b
    if a < b:
        return a
    return a if type(a) is float else b


def _max(a, b):
    if b > a:
        return b
    if a > b:
        return a
    return a if type(a) is float else b


def _sign(a):
    if type(a) is int:
        return (a > 0) - (a < 0)
    if math.isnan(a):
        return a
    return math.copysign(1.0, a) if a != 0 else 0.0


def _gcd(a, b):
    """gcd/2: of two huge integers in Lehmer rounds the limits reach (bigint.gcd_checked)."""
    _int(a), _int(b)
    if a.bit_length() < GCD_FAST or b.bit_length() < GCD_FAST:
        return math.gcd(a, b)
    return gcd_checked(a, b, _tick)


MAX_INT_BITS = 8 << 30  # bits: with no stack_limit (0), an integer result of 1 GB is refused


def _check_bits(bits: int) -> None:
    """Refuse an integer result larger than the running query's stack_limit (MAX_INT_BITS
    without one) before computing it, as SWI raises resource_error at once for 2**(2**40):
    computing it would take the machine, or run for minutes only to be stopped."""
    m = ACTIVE[0]
    limit = (getattr(m, "flags", None) or {}).get("stack_limit") if m is not None else None
    most = 8 * limit if type(limit) is int and limit > 0 else MAX_INT_BITS
    if bits > most:
        raise PrologError(_S("error", (_S("resource_error", ("memory",)), Var())))


def _int_pow(a: int, b: int) -> int:
    if b > 1 and abs(a) > 1:
        _check_bits(int(b * math.log2(abs(a))))  # the result's bits, less one at most
        return pow_checked(a, b, _tick)  # a huge power: the limits reach inside it
    return a**b


PIECE_INFERENCES = 2048  # a piece of a huge product (~10 ms) counts as the inferences the
                         # engine makes in that time


def _tick() -> None:
    m = ACTIVE[0]
    if m is not None:
        m.inferences += PIECE_INFERENCES
        check_limits(m)


def _pow_star(a, b):
    """`**`: int**int stays an integer for a non-negative exponent (SWI 9), else float."""
    if type(a) is int and type(b) is int:
        if b >= 0:
            return _int_pow(a, b)
        if a in (1, -1):
            return a**b if a == 1 else (1 if b % 2 == 0 else -1)
        if a == 0:
            raise evaluation_error("zero_divisor")
        return _check_float(float(a) ** b, a, b)
    return _fpow(a, b)


def _fpow(a, b):
    a, b = _to_float(a), _to_float(b)
    if a == 0.0 and b < 0:
        raise evaluation_error("zero_divisor")
    if a < 0 and b != math.floor(b):
        raise evaluation_error("undefined")
    try:
        r = a**b
    except OverflowError:
        raise evaluation_error("float_overflow") from None
    except ZeroDivisionError:
        raise evaluation_error("zero_divisor") from None
    if type(r) is complex:
        raise evaluation_error("undefined")
    return _check_float(r, a, b)


def _caret(a, b):
    """`^`: integer power on integers (ISO); a negative exponent only for bases 1 and -1."""
    if type(a) is int and type(b) is int:
        if b < 0:
            if a == 1:
                return 1
            if a == -1:
                return 1 if b % 2 == 0 else -1
            if a == 0:
                raise evaluation_error("zero_divisor")
            raise type_error("float", a)
        return _int_pow(a, b)
    return _fpow(a, b)


def _fn1(f, domain=None):
    def g(a):
        x = _to_float(a)
        if domain is not None and not domain(x):
            raise evaluation_error("undefined")
        try:
            r = f(x)
        except OverflowError:
            raise evaluation_error("float_overflow") from None
        except ValueError:
            raise evaluation_error("undefined") from None
        return _check_float(r, x)

    return g


def _log(a):
    if a <= 0:
        if type(a) is float and math.isnan(a):
            return a
        raise evaluation_error("undefined")
    if type(a) is int:
        return math.log(a)
    return _check_float(math.log(a), a)


def _log2(a, b=None):
    if b is None:
        if a <= 0:
            raise evaluation_error("undefined")
        return math.log2(a)
    # log(Base, X)
    if a <= 0 or b <= 0:
        raise evaluation_error("undefined")
    d = math.log(a)
    if d == 0:
        raise evaluation_error("zero_divisor")
    return math.log(b) / d


def _sqrt(a):
    if a < 0:
        raise evaluation_error("undefined")
    if type(a) is int:
        return math.sqrt(a) if a < (1 << 1000) else _to_float(math.isqrt(a))
    return math.sqrt(a)


def _round_to_int(f):
    def g(a):
        if type(a) is int:
            return a
        if math.isnan(a) or math.isinf(a):
            raise evaluation_error("undefined")
        return f(a)

    return g


def _round_half_away(x):
    return math.floor(x + 0.5) if x >= 0 else -math.floor(-x + 0.5)


def _float_int_part(a):
    if type(a) is int:
        return float(a)
    return float(math.trunc(a)) if not math.isinf(a) else a


def _float_frac_part(a):
    if type(a) is int:
        return 0.0
    return a - math.trunc(a) if not math.isinf(a) else 0.0


def _shr(a, b):
    return _int(a) >> _int(b) if b >= 0 else a << -b


def _shl(a, b):
    _int(a), _int(b)
    if b >= 0 and a:
        _check_bits(a.bit_length() + b)
    return a << b if b >= 0 else a >> -b


def _msb(a):
    if _int(a) <= 0:
        raise type_error("not_less_than_one", a)
    return a.bit_length() - 1


def _lsb(a):
    if _int(a) <= 0:
        raise type_error("not_less_than_one", a)
    return (a & -a).bit_length() - 1


def _random_int(a):
    if _int(a) <= 0:
        raise evaluation_error("undefined")
    return RNG.randrange(a)


def _random_between(lo, hi):
    return RNG.randint(_int(lo), _int(hi))


def _truncate(a):
    return math.trunc(a)


def _cot(a):
    t = math.tan(_to_float(a))
    if t == 0:
        raise evaluation_error("zero_divisor")
    return 1.0 / t


def _acot(a):
    x = _to_float(a)
    return math.atan(1.0 / x) if x != 0 else math.pi / 2


def _atan2(a, b):
    if a == 0 and b == 0:
        raise evaluation_error("undefined")
    return math.atan2(_to_float(a), _to_float(b))


def _cmpflags(a, b):
    return (a > b) - (a < b)


def _copysign(a, b):
    return math.copysign(_to_float(a), _to_float(b))


def _trig_domain(x):
    return -1.0 <= x <= 1.0


BINARY = {
    "+": _add, "-": _sub, "*": _mul, "/": _div, "//": _intdiv, "div": _floordiv,
    "mod": _mod, "rem": _rem, "min": _min, "max": _max, "gcd": _gcd, "**": _pow_star,
    "^": _caret, "atan": _atan2, "atan2": _atan2, "log": _log2, ">>": _shr, "<<": _shl,
    "/\\": lambda a, b: _int(a) & _int(b), "\\/": lambda a, b: _int(a) | _int(b),
    "xor": lambda a, b: _int(a) ^ _int(b), "copysign": _copysign,
    "truncate": None, "cmpflags": _cmpflags, "random": _random_between,
    "random_between": _random_between,
}
del BINARY["truncate"]
BINARY.pop("random")

UNARY = {
    "-": lambda a: -a, "+": lambda a: a, "abs": abs, "sign": _sign,
    "sqrt": _sqrt, "sin": _fn1(math.sin), "cos": _fn1(math.cos), "tan": _fn1(math.tan),
    "asin": _fn1(math.asin, _trig_domain), "acos": _fn1(math.acos, _trig_domain),
    "atan": _fn1(math.atan), "exp": _fn1(math.exp), "log": _log, "log2": _log2,
    "sinh": _fn1(math.sinh), "cosh": _fn1(math.cosh), "tanh": _fn1(math.tanh),
    "asinh": _fn1(math.asinh), "acosh": _fn1(math.acosh), "atanh": _fn1(math.atanh),
    "cot": _cot, "acot": _acot,
    "float": _to_float, "integer": _round_to_int(_round_half_away),
    "float_integer_part": _float_int_part, "float_fractional_part": _float_frac_part,
    "truncate": _round_to_int(_truncate), "round": _round_to_int(_round_half_away),
    "ceiling": _round_to_int(math.ceil), "floor": _round_to_int(math.floor),
    "\\": lambda a: ~_int(a), "msb": _msb, "lsb": _lsb,
    "popcount": lambda a: _int(a).bit_count(), "random": _random_int,
    "random_float": None, "succ": lambda a: _int(a) + 1,
}
UNARY.pop("random_float")

CONSTANTS = {
    "pi": lambda: math.pi, "e": lambda: math.e, "inf": lambda: math.inf,
    "infinite": lambda: math.inf, "nan": lambda: math.nan,
    "epsilon": lambda: 2.220446049250313e-16, "max_tagged_integer": lambda: MAX_TAGGED_INTEGER,
    "min_tagged_integer": lambda: -MAX_TAGGED_INTEGER - 1, "random": lambda: RNG.random(),
    "random_float": lambda: RNG.random(), "cputime": time.process_time,
    "realtime": lambda: int(time.time()), "max_uint": lambda: (1 << 64) - 1,
}

_INT_ONLY_EXCEPTIONS = (ZeroDivisionError, OverflowError, ValueError)


class _Apply:
    __slots__ = ("fn", "n", "name")

    def __init__(self, fn, n, name):
        self.fn, self.n, self.name = fn, n, name


def eval_arith(m, t):
    """Evaluate the arithmetic expression `t`; raise ISO errors (iterative)."""
    t = deref(t)
    tt = type(t)
    if tt is int or tt is float:
        return t
    if tt is Struct:
        args = t.args
        if len(args) == 2:
            a = args[0]
            b = args[1]
            if type(a) is Var:
                a = deref(a)
            if type(b) is Var:
                b = deref(b)
            if type(a) is int and type(b) is int:
                n = t.name
                if n == "+":
                    return a + b
                if n == "-":
                    return a - b
                if n == "*":
                    if -BIG_OPERAND < a < BIG_OPERAND or -BIG_OPERAND < b < BIG_OPERAND:
                        return a * b
                    return mul_int(a, b)
        try:
            return _eval_small(t, 0)
        except Exception:  # noqa: BLE001 - anything unusual: the iterative path decides
            return _eval_iter(t)
    return _eval_leaf(t)


class _Slow(Exception):
    """Raised by the bounded recursive evaluator to hand over to the iterative one."""


_SMALL_DEPTH = 24


def _eval_small(t, d):
    """Recursive evaluation of shallow expressions (depth < _SMALL_DEPTH); raise _Slow else."""
    tt = type(t)
    if tt is Var:
        t = deref(t)
        tt = type(t)
    if tt is int or tt is float:
        return t
    if tt is not Struct or d > _SMALL_DEPTH:
        if tt is str:
            f = CONSTANTS.get(t)
            if f is not None and t not in ("random", "random_float", "cputime", "realtime"):
                return f()
        raise _Slow
    args = t.args
    if len(args) == 2:
        a = _eval_small(args[0], d + 1)
        b = _eval_small(args[1], d + 1)
        n = t.name
        if type(a) is int and type(b) is int:
            if n == "+":
                return a + b
            if n == "-":
                return a - b
            if n == "*":
                if -BIG_OPERAND < a < BIG_OPERAND or -BIG_OPERAND < b < BIG_OPERAND:
                    return a * b
                return mul_int(a, b)
        fn = BINARY.get(n)
        if fn is None:
            raise _Slow
        return fn(a, b)
    if len(args) == 1:
        fn = UNARY.get(t.name)
        if fn is None or t.name == "random":
            raise _Slow
        return fn(_eval_small(args[0], d + 1))
    raise _Slow


def _eval_leaf(x):
    tx = type(x)
    if tx is int or tx is float:
        return x
    if tx is Var:
        raise instantiation_error()
    if tx is str:
        f = CONSTANTS.get(x)
        if f is None:
            if len(x) == 1 and False:
                return ord(x)
            raise _evaluable(x, 0)
        return f()
    if tx is PString and len(x.value) == 1:
        return ord(x.value)
    raise type_error("evaluable", x)


def _eval_iter(t):
    vals: list = []
    work: list = [t]
    pop = work.pop
    push = work.append
    while work:
        x = pop()
        tx = type(x)
        if tx is _Apply:
            n = x.n
            try:
                if n == 1:
                    vals[-1] = x.fn(vals[-1])
                else:
                    b = vals.pop()
                    vals[-1] = x.fn(vals[-1], b)
            except ZeroDivisionError:
                raise evaluation_error("zero_divisor") from None
            except OverflowError:
                if x.name in ("<<", "**", "^", "*"):
                    raise evaluation_error("int_overflow") from None
                raise evaluation_error("float_overflow") from None
            except ValueError:
                raise evaluation_error("undefined") from None
            except TypeError:
                raise _type_culprit(x, vals) from None
            continue
        if tx is Var:
            x = deref(x)
            tx = type(x)
        if tx is int or tx is float:
            vals.append(x)
        elif tx is Struct:
            args = x.args
            na = len(args)
            name = x.name
            if na == 2:
                fn = BINARY.get(name)
                if fn is None:
                    if name == "." and deref(args[1]) == "[]":
                        push(args[0])
                        continue
                    raise _evaluable(name, 2)
                push(_Apply(fn, 2, name))
                push(args[1])
                push(args[0])
            elif na == 1:
                fn = UNARY.get(name)
                if fn is None:
                    raise _evaluable(name, 1)
                push(_Apply(fn, 1, name))
                push(args[0])
            else:
                raise _evaluable(name, na)
        else:
            vals.append(_eval_leaf(x))
    return vals[0]


def _type_culprit(app, vals):
    return type_error("evaluable", _S("/", (app.name, app.n)))


def to_number(m, t):
    """Evaluate and return a number (alias of eval_arith for callers that prefer the name)."""
    return eval_arith(m, t)


@det("is", 2)
def is_(m, result, expr):
    return m.unify(result, eval_arith(m, expr))


@det("=:=", 2)
def ar_eq(m, a, b):
    return eval_arith(m, a) == eval_arith(m, b)


@det("=\\=", 2)
def ar_ne(m, a, b):
    return eval_arith(m, a) != eval_arith(m, b)


@det("<", 2)
def ar_lt(m, a, b):
    return eval_arith(m, a) < eval_arith(m, b)


@det(">", 2)
def ar_gt(m, a, b):
    return eval_arith(m, a) > eval_arith(m, b)


@det("=<", 2)
def ar_le(m, a, b):
    return eval_arith(m, a) <= eval_arith(m, b)


@det(">=", 2)
def ar_ge(m, a, b):
    return eval_arith(m, a) >= eval_arith(m, b)


@det("succ", 2)
def succ(m, a, b):
    x, y = deref(a), deref(b)
    if type(x) is int:
        if x < 0:
            raise type_error("not_less_than_zero", x)
        if type(y) is not Var and type(y) is not int:
            raise type_error("integer", y)
        return m.unify(y, x + 1)
    if type(x) is not Var:
        raise type_error("integer", x)
    if type(y) is Var:
        raise instantiation_error()
    if type(y) is not int:
        raise type_error("integer", y)
    if y < 0:
        raise type_error("not_less_than_zero", y)
    if y == 0:
        return False
    return m.unify(x, y - 1)


@det("plus", 3)
def plus(m, a, b, c):
    x, y, z = deref(a), deref(b), deref(c)
    for v in (x, y, z):
        if type(v) is not Var and type(v) is not int:
            raise type_error("integer", v)
    if type(x) is int and type(y) is int:
        return m.unify(z, x + y)
    if type(x) is int and type(z) is int:
        return m.unify(y, z - x)
    if type(y) is int and type(z) is int:
        return m.unify(x, z - y)
    raise instantiation_error()


@det("set_random", 1)
def set_random(m, opt):
    o = deref(opt)
    if type(o) is Struct and o.name == "seed" and len(o.args) == 1:
        RNG.seed(deref(o.args[0]) if type(deref(o.args[0])) is int else 0)
        return True
    raise type_error("random_option", o)


def indicator(name, arity):
    return _S("/", (name, arity))
