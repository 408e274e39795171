"""Type-checking built-ins: var/1, atom/1, is_list/1, ground/1 and friends (ISO 8.3)."""

from __future__ import annotations

from iras.logic.builtins.registry import det
from iras.logic.terms import WALK_CHECK, Blob, PString, Struct, Var, deref

DOT = "."


@det("var", 1)
def var(m, x):
    return type(deref(x)) is Var


@det("nonvar", 1)
def nonvar(m, x):
    return type(deref(x)) is not Var


@det("atom", 1)
def atom(m, x):
    return type(deref(x)) is str


@det("number", 1)
def number(m, x):
    t = type(deref(x))
    return t is int or t is float


@det("integer", 1)
def integer(m, x):
    return type(deref(x)) is int


@det("float", 1)
def float_(m, x):
    return type(deref(x)) is float


@det("atomic", 1)
def atomic(m, x):
    t = type(deref(x))
    return t is not Var and t is not Struct


@det("compound", 1)
def compound(m, x):
    return type(deref(x)) is Struct


@det("callable", 1)
def callable_(m, x):
    t = type(deref(x))
    return t is str or t is Struct


@det("is_list", 1)
def is_list(m, x):
    return list_length(x) is not None


@det("string", 1)
def string(m, x):
    return type(deref(x)) is PString


@det("text", 1)
def text(m, x):
    t = type(deref(x))
    return t is str or t is PString


@det("blob", 2)
def blob(m, x, kind):
    t = deref(x)
    if type(t) is Blob:
        return m.unify(kind, "python")
    if type(t) is str:
        return m.unify(kind, "text")
    return False


@det("is_blob", 1)
def is_blob(m, x):
    return type(deref(x)) is Blob


@det("ground", 1)
def ground(m, x):
    return is_ground(x)


@det("is_dict", 1)
def is_dict(m, x):
    return False


@det("is_assoc", 1)
def is_assoc(m, x):
    t = deref(x)
    return t == "t" or (type(t) is Struct and t.name == "t" and len(t.args) == 5)


@det("acyclic_term", 1)
def acyclic_term(m, x):
    from iras.logic.cyclic import is_acyclic

    return is_acyclic(x)


@det("cyclic_term", 1)
def cyclic_term(m, x):
    from iras.logic.cyclic import is_acyclic

    return not is_acyclic(x)


def is_ground(x) -> bool:
    """True when `x` contains no unbound variable (iterative)."""
    stack = [x]
    pop, push = stack.pop, stack.extend
    budget = WALK_CHECK
    done: set[int] | None = None  # past WALK_CHECK nodes: expand each node once (cycles)
    while stack:
        t = deref(pop())
        tt = type(t)
        if tt is Var:
            return False
        if tt is Struct:
            if done is None:
                budget -= 1
                if budget < 0:
                    done = set()
            elif id(t) in done:
                continue
            else:
                done.add(id(t))
            push(t.args)
    return True


def list_length(x) -> int | None:
    """Length of a proper list, or None when `x` is partial or not a list."""
    n = 0
    t = deref(x)
    seen = t
    power = 1
    steps = 0
    while type(t) is Struct and t.name == DOT and len(t.args) == 2:
        n += 1
        t = deref(t.args[1])
        if t is seen:  # cyclic (Brent)
            return None
        steps += 1
        if steps == power:
            seen, power, steps = t, power * 2, 0
    return n if t == "[]" and type(t) is str else None


def list_skeleton(x):
    """Walk a list: return (items, tail) with tail dereferenced ('[]', a Var, or junk; for a
    cyclic list, a cell of its cycle: Brent's check ends the walk)."""
    items = []
    t = deref(x)
    seen = t
    power = 1
    steps = 0
    while type(t) is Struct and t.name == DOT and len(t.args) == 2:
        items.append(t.args[0])
        t = deref(t.args[1])
        if t is seen:
            return items, t
        steps += 1
        if steps == power:
            seen, power, steps = t, power * 2, 0
    return items, t
