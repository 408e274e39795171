"""Attributed variables (SWI-style) and the constraints built on them: freeze, dif, in_set.

What the data is:
  Var.attrs = dict[str, Term] | None    # module -> attribute value; replaced, never mutated,
                                        # and every change is trailed (undone on backtracking)

When unification binds an attributed variable the machine runs, before the next goal, the
hook of each module: a Python hook in m.attr_hooks (freeze, dif, in_set) or the Prolog
predicate Module:attr_unify_hook(AttValue, Other).

  freeze(X, G)     run G when X is bound (at once if it is bound already)
  frozen(X, G)     G is the conjunction of goals frozen on X ('true' if none)
  dif(X, Y)        X and Y never become equal; suspends until decided
  in_set(X, Set)   X is one of the ground terms in Set; posting again intersects, an empty
                   set fails, binding X checks membership, two in_set variables unified
                   intersect their sets
  get_set(X, S)    S is X's current set (sorted); [X] when X is bound
"""

from __future__ import annotations

from iras.logic.builtins.registry import det
from iras.logic.database import K_CTRL
from iras.logic.errors import instantiation_error, type_error
from iras.logic.terms import Struct, Var, deref, list_to_python, mklist

# -- attribute access (trailed) --------------------------------------------------------------


def set_attr(m, v: Var, mod: str, value) -> None:
    """Set (value not None) or delete attribute `mod` of unbound `v`, trailed."""
    old = v.attrs
    new = dict(old) if old else {}
    if value is None:
        new.pop(mod, None)
    else:
        new[mod] = value
    v.attrs = new or None

    def undo():
        v.attrs = old

    m.trail.append(undo)


def get_attr_value(v, mod: str):
    v = deref(v)
    if type(v) is not Var or not v.attrs:
        return None
    return v.attrs.get(mod)


def _module(mod):
    mod = deref(mod)
    if type(mod) is Var:
        raise instantiation_error()
    if type(mod) is not str:
        raise type_error("atom", mod)
    return mod


@det("put_attr", 3)
def put_attr(m, v, mod, value):
    v = deref(v)
    if type(v) is not Var:
        from iras.logic.errors import err
        raise err(Struct("uninstantiation_error", (v,)))
    set_attr(m, v, _module(mod), value)
    return True


@det("get_attr", 3)
def get_attr(m, v, mod, value):
    x = get_attr_value(v, _module(mod))
    return x is not None and m.unify(value, x)


@det("del_attr", 2)
def del_attr(m, v, mod):
    v = deref(v)
    mod = _module(mod)
    if type(v) is Var and v.attrs and mod in v.attrs:
        set_attr(m, v, mod, None)
    return True


@det("attvar", 1)
def attvar(m, v):
    v = deref(v)
    return type(v) is Var and bool(v.attrs)


# -- freeze ------------------------------------------------------------------------------------


def c_freeze(m, args, nxt):
    from iras.logic.control import goal_frames
    x, goal, _cb = args
    x = deref(x)
    if type(x) is not Var:
        return goal_frames(m, goal, nxt, len(m.cps))
    old = get_attr_value(x, "freeze")
    set_attr(m, x, "freeze", goal if old is None else Struct(",", (old, goal)))
    return nxt


def hook_freeze(m, goal, other):
    other = deref(other)
    if type(other) is Var:
        old = get_attr_value(other, "freeze")
        set_attr(m, other, "freeze", goal if old is None else Struct(",", (goal, old)))
        return True
    return goal


@det("frozen", 2)
def frozen(m, x, goal):
    g = get_attr_value(x, "freeze")
    return m.unify(goal, "true" if g is None else g)


# -- dif ---------------------------------------------------------------------------------------


def dif_post(m, x, y) -> bool:
    """Post dif(x, y): succeed if they cannot unify, fail if identical, else suspend."""
    mark = len(m.trail)
    saved_vb = m.vb
    nwake = len(m.wake)
    m.vb = float("inf")  # trail every binding of the trial unification
    try:
        ok = m.unify(x, y)
        watch = []
        if ok:
            for e in m.trail[mark:]:
                if type(e) is Var:
                    watch.append(e)
                    r = deref(e.ref)
                    if type(r) is Var:
                        watch.append(r)
    finally:
        m.undo_to(mark)
        m.vb = saved_vb
        del m.wake[nwake:]
    if not ok:
        return True
    if not watch:
        return False
    pair = Struct("-", (x, y))
    seen = set()
    for v in watch:
        if id(v) in seen:
            continue
        seen.add(id(v))
        old = get_attr_value(v, "dif")
        set_attr(m, v, "dif", Struct(".", (pair, "[]" if old is None else old)))
    return True


@det("dif", 2)
def dif(m, x, y):
    return dif_post(m, x, y)


def hook_dif(m, pairs, other):
    for p in list_to_python(pairs) or []:
        if not dif_post(m, p.args[0], p.args[1]):
            return False
    return True


# -- in_set ------------------------------------------------------------------------------------


def _key(t):
    """A hashable canonical key of a ground term (iterative prefix encoding)."""
    t = deref(t)
    tt = type(t)
    if tt is str or tt is int:
        return (tt.__name__, t)
    out = []
    stack = [t]
    while stack:
        x = deref(stack.pop())
        tx = type(x)
        if tx is Struct:
            out.append(("f", x.name, len(x.args)))
            stack.extend(reversed(x.args))
        elif tx is Var:
            raise instantiation_error()
        elif tx.__name__ == "Blob":
            out.append(("b", id(x.obj)))
        else:
            out.append((tx.__name__, getattr(x, "value", x)))
    return tuple(out)


def _set_items(s) -> list:
    items = list_to_python(s)
    if items is None:
        s = deref(s)
        if type(s) is Var:
            raise instantiation_error()
        raise type_error("list", s)
    return items


def _normalise(items: list) -> list:
    from iras.logic.control import sort_unique
    return sort_unique(items)


def _intersect(a: list, b: list) -> list:
    keys = {_key(x) for x in b}
    return [x for x in a if _key(x) in keys]


def in_set_post(m, x, items: list) -> bool:
    x = deref(x)
    if type(x) is not Var:
        k = _key(x)
        return any(_key(e) == k for e in items)
    old = get_attr_value(x, "in_set")
    new = _normalise(items) if old is None else _intersect(list_to_python(old), items)
    if not new:
        return False
    set_attr(m, x, "in_set", mklist(new))
    return True


@det("in_set", 2)
def in_set(m, x, s):
    return in_set_post(m, x, _set_items(s))


def hook_in_set(m, s, other):
    return in_set_post(m, other, list_to_python(s))


@det("get_set", 2)
def get_set(m, x, s):
    x = deref(x)
    if type(x) is not Var:
        return m.unify(s, mklist([x]))
    v = get_attr_value(x, "in_set")
    return v is not None and m.unify(s, v)


HOOKS = {"freeze": hook_freeze, "dif": hook_dif, "in_set": hook_in_set}


def install(m) -> None:
    """Register the Python attribute hooks and freeze/2 (a control construct) on m."""
    m.attr_hooks.update(HOOKS)
    p = m.db.get("freeze", 2)
    p.kind, p.fn, p.builtin, p.defined = K_CTRL, c_freeze, True, True
    m.ctrl_keys.add(("freeze", 2))
