"""List built-ins written in Python for speed: length/2, between/3, sorting, and list utilities."""

from __future__ import annotations

from functools import cmp_to_key

from iras.logic.builtins.order import compare_terms
from iras.logic.builtins.registry import det, mklist_charged, nondet, var_list_charged
from iras.logic.builtins.termops import public_context, try_unify
from iras.logic.builtins.typecheck import list_skeleton
from iras.logic.cyclic import is_acyclic
from iras.logic.errors import domain_error, instantiation_error, type_error
from iras.logic.machine import reserve
from iras.logic.terms import NIL, Struct, Var, deref, mklist

_CMP = cmp_to_key(compare_terms)
INF_ATOMS = ("inf", "infinite")


def proper_list(t, culprit=None) -> list:
    """The elements of a proper list; instantiation_error if partial, type_error(list) if not a list."""
    items, tail = list_skeleton(t)
    if type(tail) is Var:
        raise instantiation_error()
    if tail != NIL or type(tail) is not str:
        raise type_error("list", deref(t) if culprit is None else culprit)
    return items


def _check_out_list(t):
    """The output of a sort must be a list or a partial list."""
    _, tail = list_skeleton(t)
    if type(tail) is not Var and (tail != NIL or type(tail) is not str):
        raise type_error("list", deref(t))


# ---- length/2 and between/3 ---------------------------------------------------------------

@det("$length_mode_det", 2)
def length_mode_det(m, lst, n):
    """True unless length/2 must enumerate (a partial list and an unbound length)."""
    _, tail = list_skeleton(lst)
    return type(tail) is not Var or type(deref(n)) is not Var


@det("$length", 2)
@public_context("length", 2)
def length_det(m, lst, n):
    for _ in length(m, lst, n):
        return True
    return False


@nondet("$length_enum", 2)
@public_context("length", 2)
def length(m, lst, n):
    items, tail = list_skeleton(lst)
    nn = deref(n)
    if type(nn) is not Var and type(nn) is not int:
        raise type_error("integer", nn)
    k = len(items)
    if type(tail) is not Var:
        if tail != NIL or type(tail) is not str:
            raise type_error("list", deref(lst))
        if m.unify(nn, k):
            yield
        return
    if type(nn) is int:
        if nn >= k:
            reserve(m, 2 * (nn - k))  # a cell and a variable per element
            if m.unify(tail, var_list_charged(m, nn - k)):
                yield
        return
    i = k
    while True:
        # each answer is a new list: its building is charged, so the limits reach
        # length(L, N), fail (one inference per answer would not: the lists grow)
        if try_unify(m, Struct("-", (tail, nn)), Struct("-", (var_list_charged(m, i - k), i))):
            yield
        i += 1


def _int_arg(x, allow_inf=False):
    x = deref(x)
    if type(x) is Var:
        raise instantiation_error()
    if allow_inf and x in INF_ATOMS and type(x) is str:
        return None
    if type(x) is not int:
        raise type_error("integer", x)
    return x


@nondet("between", 3)
def between(m, lo, hi, x):
    low = _int_arg(lo)
    high = _int_arg(hi, allow_inf=True)
    v = deref(x)
    if type(v) is not Var:
        if type(v) is not int:
            raise type_error("integer", v)
        if low <= v and (high is None or v <= high):
            yield
        return
    i = low
    while high is None or i <= high:
        if m.unify(v, i):
            yield
        i += 1


@nondet("repeat", 0)
def repeat(m):
    while True:
        yield


@nondet("repeat", 1)
def repeat_n(m, n):
    from iras.logic.builtins.arith import eval_arith

    count = eval_arith(m, n)
    i = 0
    while i < count:
        yield
        i += 1


@det("numlist", 3)
def numlist(m, lo, hi, out):
    low, high = _int_arg(lo), _int_arg(hi)
    if low > high:
        return False
    reserve(m, 2 * (high - low + 1))  # a cell and an integer per element
    return m.unify(out, mklist_charged(m, range(low, high + 1)))


# ---- sorting -------------------------------------------------------------------------------

def _num_key(x):
    return (x, 0 if type(x) is float else 1)


def _fast_key(items):
    """A plain Python key when every item is an atom, or every item is a number (no NaN)."""
    if not items:
        return None
    t0 = type(items[0])
    if t0 is str:
        return (lambda x: x) if all(type(x) is str for x in items) else None
    if t0 is int or t0 is float:
        for x in items:
            tx = type(x)
            if not (tx is int or (tx is float and x == x)):  # noqa: PLR0124 (x == x: not NaN)
                return None
        return _num_key
    return None


def sort_terms(items: list, dedupe: bool, reverse: bool = False, key=None) -> list:
    """Stable sort by the standard order (optionally on a key function); drop == duplicates."""
    if key is None:
        items = [deref(x) for x in items]
        s = sorted(items, key=_fast_key(items) or _CMP, reverse=reverse)
        keys = s
    else:
        pairs = [(key(x), x) for x in items]
        pairs.sort(key=lambda p: _CMP(p[0]), reverse=reverse)
        s = [p[1] for p in pairs]
        keys = [p[0] for p in pairs]
    if not dedupe or not s:
        return s
    out = [s[0]]
    last = keys[0]
    for k, x in zip(keys[1:], s[1:]):
        if compare_terms(k, last) != 0:
            out.append(x)
            last = k
    return out


@det("msort", 2)
def msort(m, lst, out):
    items = proper_list(lst)
    _check_out_list(out)
    return m.unify(out, mklist(sort_terms(items, dedupe=False)))


@det("sort", 2)
def sort2(m, lst, out):
    items = proper_list(lst)
    _check_out_list(out)
    return m.unify(out, mklist(sort_terms(items, dedupe=True)))


@det("sort", 4)
def sort4(m, key, order, lst, out):
    k = deref(key)
    o = deref(order)
    if type(k) is Var or type(o) is Var:
        raise instantiation_error()
    if type(k) is not int:
        raise type_error("integer", k)
    if k < 0:
        raise domain_error("not_less_than_zero", k)
    if o not in ("@<", "@>", "@=<", "@>=") or type(o) is not str:
        raise domain_error("order", o)
    items = proper_list(lst)
    _check_out_list(out)
    keyf = None
    if k > 0:
        def keyf(x, k=k):
            t = deref(x)
            if type(t) is Var:
                raise instantiation_error()
            if type(t) is not Struct:
                raise type_error("compound", t)
            if len(t.args) < k:
                raise type_error("compound", t)
            return t.args[k - 1]
    res = sort_terms(items, dedupe=o in ("@<", "@>"), reverse=o in ("@>", "@>="), key=keyf)
    return m.unify(out, mklist(res))


@det("keysort", 2)
def keysort(m, lst, out):
    items = proper_list(lst)
    _check_out_list(out)
    for x in list_skeleton(out)[0]:
        x = deref(x)
        if type(x) is not Var and not (type(x) is Struct and x.name == "-" and len(x.args) == 2):
            raise type_error("pair", x)
    pairs = []
    for x in items:
        t = deref(x)
        if type(t) is Var:
            raise instantiation_error()
        if not (type(t) is Struct and t.name == "-" and len(t.args) == 2):
            raise type_error("pair", t)
        pairs.append(t)
    pairs.sort(key=lambda p: _CMP(p.args[0]))
    return m.unify(out, mklist(pairs))


# ---- utilities (deterministic, fast) ---------------------------------------------------------

@det("reverse", 2)
def reverse(m, lst, out):
    items = proper_list(lst)
    items.reverse()
    return m.unify(out, mklist(items))


def _numbers(lst):
    from iras.logic.builtins.arith import eval_arith

    return [eval_arith(None, x) for x in proper_list(lst)]


@det("sum_list", 2)
def sum_list(m, lst, s):
    total = 0
    for x in _numbers(lst):
        total = total + x
    return m.unify(s, total)


@det("sumlist", 2)
def sumlist(m, lst, s):
    return sum_list(m, lst, s)


@det("max_list", 2)
def max_list(m, lst, s):
    xs = _numbers(lst)
    if not xs:
        return False
    best = xs[0]
    for x in xs[1:]:
        best = max(best, x)
    return m.unify(s, best)


@det("min_list", 2)
def min_list(m, lst, s):
    xs = _numbers(lst)
    if not xs:
        return False
    best = xs[0]
    for x in xs[1:]:
        best = min(best, x)
    return m.unify(s, best)


@det("max_member", 2)
def max_member(m, mx, lst):
    xs = proper_list(lst)
    if not xs:
        return False
    best = xs[0]
    for x in xs[1:]:
        if compare_terms(x, best) > 0:
            best = x
    return m.unify(mx, best)


@det("min_member", 2)
def min_member(m, mn, lst):
    xs = proper_list(lst)
    if not xs:
        return False
    best = xs[0]
    for x in xs[1:]:
        if compare_terms(x, best) < 0:
            best = x
    return m.unify(mn, best)


@det("list_to_set", 2)
def list_to_set(m, lst, out):
    items = proper_list(lst)
    res: list = []
    seen_atomic: set = set()
    for x in items:
        t = deref(x)
        tt = type(t)
        if tt is str or tt is int:
            k = (tt, t)
            if k in seen_atomic:
                continue
            seen_atomic.add(k)
            res.append(t)
        elif any(compare_terms(t, r) == 0 for r in res):
            continue
        else:
            res.append(t)
    return m.unify(out, mklist(res))


@det("memberchk", 2)
def memberchk(m, x, lst):
    t = deref(lst)
    seen, power, steps = t, 1, 0  # Brent: a cyclic list is type_error(list), as in SWI
    while True:
        if type(t) is Var:
            return m.unify(t, Struct(".", (x, Var())))
        if not (type(t) is Struct and t.name == "." and len(t.args) == 2):
            return False
        if try_unify(m, x, t.args[0]):
            return True
        t = deref(t.args[1])
        if t is seen:
            raise type_error("list", deref(lst))
        steps += 1
        if steps == power:
            seen, power, steps = t, power * 2, 0


@det("last", 2)
def last(m, lst, x):
    items, tail = list_skeleton(lst)
    if type(tail) is Var:
        raise instantiation_error()
    if not items or tail != NIL:
        return False
    return m.unify(x, items[-1])


@det("flatten", 2)
def flatten(m, lst, out):
    if not is_acyclic(lst):  # SWI runs out of stack; a type error says why at once
        raise type_error("list", deref(lst))
    res = []
    stack = [lst]
    while stack:
        t = deref(stack.pop())
        if t == NIL and type(t) is str:
            continue
        if type(t) is Struct and t.name == "." and len(t.args) == 2:
            stack.append(t.args[1])
            stack.append(t.args[0])
        else:
            res.append(t)
    return m.unify(out, mklist(res))


def _pairs(lst):
    out = []
    for x in proper_list(lst):
        t = deref(x)
        if not (type(t) is Struct and t.name == "-" and len(t.args) == 2):
            raise type_error("pair", t)
        out.append(t)
    return out


@det("pairs_keys_values", 3)
def pairs_keys_values(m, pairs, keys, values):
    p = deref(pairs)
    _items, tail = list_skeleton(p)
    if tail == NIL:
        ps = _pairs(p)
        return m.unify(keys, mklist(x.args[0] for x in ps)) and m.unify(
            values, mklist(x.args[1] for x in ps))
    ks, vs = proper_list(keys), proper_list(values)
    if len(ks) != len(vs):
        return False
    return m.unify(pairs, mklist(Struct("-", (k, v)) for k, v in zip(ks, vs)))


@det("pairs_keys", 2)
def pairs_keys(m, pairs, keys):
    return m.unify(keys, mklist(x.args[0] for x in _pairs(pairs)))


@det("pairs_values", 2)
def pairs_values(m, pairs, values):
    return m.unify(values, mklist(x.args[1] for x in _pairs(pairs)))


@det("is_proper_list", 1)
def is_proper_list(m, x):
    _items, tail = list_skeleton(x)
    return tail == NIL and type(tail) is str
