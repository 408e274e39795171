"""The standard order of terms: compare/3, ==, \\==, @<, @>, @=<, @>= (iterative)."""

from __future__ import annotations

from iras.logic.builtins.registry import det
from iras.logic.errors import domain_error, type_error
from iras.logic.terms import WALK_CHECK, Blob, PString, Struct, Var, deref

# Var < Number < Atom < String < Compound (SWI); blobs sort with atoms, after them
_RANK = {Var: 0, int: 1, float: 1, str: 3, Blob: 4, PString: 5, Struct: 6}


def compare_terms(a, b) -> int:
    """Return -1, 0 or 1 as `a` is before, equal to or after `b` in the standard order.

    Past WALK_CHECK pairs of compound nodes, a pair met again is taken as equal (it is
    being compared already, or was found equal): cyclic terms compare in finite time, as
    in SWI-Prolog, and == between them is bisimilarity. For finite terms this changes nothing:
    a pair met again was compared in full before (its subterms were pushed above it)."""
    stack = [(a, b)]
    pop = stack.pop
    budget = WALK_CHECK
    pairs: set | None = None
    while stack:
        x, y = pop()
        x = deref(x)
        y = deref(y)
        if x is y:
            continue
        tx = type(x)
        ty = type(y)
        if tx is ty:
            if tx is Struct:
                xa, ya = x.args, y.args
                if xa is ya and x.name == y.name:
                    continue
                nx, ny = len(xa), len(ya)
                if nx != ny:
                    return -1 if nx < ny else 1
                if x.name != y.name:
                    return -1 if x.name < y.name else 1
                if pairs is None:
                    budget -= 1
                    if budget < 0:
                        pairs = set()
                else:
                    key = (id(x), id(y))
                    if key in pairs:
                        continue
                    pairs.add(key)
                for i in range(nx - 1, -1, -1):
                    stack.append((xa[i], ya[i]))
                continue
            if tx is Var:
                return -1 if x.serial < y.serial else 1
            if tx is PString:
                xv, yv = x.value, y.value
            elif tx is Blob:
                xv, yv = id(x.obj), id(y.obj)
                if xv == yv:
                    continue
            else:
                xv, yv = x, y
            if xv < yv:
                return -1
            if xv > yv:
                return 1
            continue
        rx = _RANK[tx]
        ry = _RANK[ty]
        if rx != ry:
            return -1 if rx < ry else 1
        # int versus float: by value, then Float < Int when equal
        if x < y:
            return -1
        if x > y:
            return 1
        return -1 if tx is float else 1
    return 0


def sort_key(t):
    """A key object usable with sorted() that follows the standard order."""
    return _Key(t)


class _Key:
    __slots__ = ("t",)

    def __init__(self, t):
        self.t = t

    def __lt__(self, other):
        return compare_terms(self.t, other.t) < 0

    def __eq__(self, other):
        return compare_terms(self.t, other.t) == 0


@det("==", 2)
def eq(m, a, b):
    return compare_terms(a, b) == 0


@det("\\==", 2)
def neq(m, a, b):
    return compare_terms(a, b) != 0


@det("@<", 2)
def lt(m, a, b):
    return compare_terms(a, b) < 0


@det("@>", 2)
def gt(m, a, b):
    return compare_terms(a, b) > 0


@det("@=<", 2)
def le(m, a, b):
    return compare_terms(a, b) <= 0


@det("@>=", 2)
def ge(m, a, b):
    return compare_terms(a, b) >= 0


_ORDER_ATOM = {-1: "<", 0: "=", 1: ">"}


@det("compare", 3)
def compare(m, order, a, b):
    o = deref(order)
    if type(o) is not Var:
        if type(o) is not str:
            raise type_error("atom", o)
        if o not in ("<", "=", ">"):
            raise domain_error("order", o)
    return m.unify(order, _ORDER_ATOM[compare_terms(a, b)])


def variant(a, b) -> bool:
    """True when `a` and `b` are equal up to a consistent renaming of variables."""
    m1: dict[int, Var] = {}
    m2: dict[int, Var] = {}
    stack = [(a, b)]
    budget = WALK_CHECK
    pairs: set | None = None  # past WALK_CHECK pairs: each pair once (cyclic terms end)
    while stack:
        x, y = stack.pop()
        x, y = deref(x), deref(y)
        tx, ty = type(x), type(y)
        if tx is Var and ty is Var:
            px, py = m1.get(id(x)), m2.get(id(y))
            if px is None and py is None:
                m1[id(x)], m2[id(y)] = y, x
            elif px is not y or py is not x:
                return False
            continue
        if tx is not ty:
            return False
        if tx is Struct:
            if x.name != y.name or len(x.args) != len(y.args):
                return False
            if pairs is None:
                budget -= 1
                if budget < 0:
                    pairs = set()
            else:
                key = (id(x), id(y))
                if key in pairs:
                    continue
                pairs.add(key)
            stack.extend(zip(x.args, y.args))
        elif compare_terms(x, y) != 0:
            return False
    return True


@det("=@=", 2)
def variant_bi(m, a, b):
    return variant(a, b)


@det("\\=@=", 2)
def not_variant_bi(m, a, b):
    return not variant(a, b)
