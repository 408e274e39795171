"""The occurs_check flag: `false` (the default, no check), `true` (fail) or `error` (raise).

With `false` the machine runs its compiled clauses and its own fast unifier, untouched. Setting
the flag to `true` or `error` installs `unify_occurs` as the machine's `unify` and makes the
machine run every clause through the generic path (a copy of the clause whose head is unified
with `m.unify`), so head unification is checked too, as in SWI-Prolog. Setting it back to
`false` removes both: the compiled clauses come back, at no cost to the default.

What the data is:
  mode = str   # the flag's value: "false", "true" or "error"
"""

from __future__ import annotations

from types import MethodType

from iras.logic.builtins.termops import occurs_in
from iras.logic.database import K_USER
from iras.logic.errors import PrologError
from iras.logic.terms import WALK_CHECK, Blob, Struct, Var, deref

MODES = ("false", "true", "error")


def occurs_error(v: Var, t) -> PrologError:
    """Return SWI's error for binding `v` to a term `t` that contains it."""
    return PrologError(Struct("error", (Struct("occurs_check", (v, t)), Var())))


def unify_occurs(m, a, b) -> bool:
    """Unify `a` with `b` through `m`, refusing to bind a variable to a term containing it:
    fail when the flag is `true`, raise occurs_check(V, T) when it is `error`."""
    raising = m.flags.get("occurs_check") == "error"
    stack = [(a, b)]
    budget = WALK_CHECK
    pairs: set | None = None  # past WALK_CHECK pairs: each pair once (terms made before the flag)
    while stack:
        x, y = stack.pop()
        x = deref(x)
        y = deref(y)
        if x is y:
            continue
        tx, ty = type(x), type(y)
        if tx is Var or ty is Var:
            if tx is Var and ty is Var:
                # as Machine.unify: the younger is bound to the older, plain to attributed
                if y.attrs is None and (x.attrs is not None or y.serial > x.serial):
                    x, y = y, x
            elif ty is Var:
                x, y = y, x
            if type(y) is Struct and occurs_in(x, y):
                if raising:
                    raise occurs_error(x, y)
                return False
            m.bind(x, y)
            continue
        if tx is Struct:
            if ty is not Struct or x.name != y.name or len(x.args) != len(y.args):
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
            stack.extend(zip(reversed(x.args), reversed(y.args)))  # left to right, as SWI
            continue
        if (tx is not ty or x != y) and not (tx is Blob and ty is Blob and x.obj is y.obj):
            return False
    return True


def set_occurs_check(m, mode: str) -> None:
    """Make machine `m` honour the occurs_check flag's new value `mode`."""
    on = mode != "false"
    if on:
        m.unify = MethodType(unify_occurs, m)
    else:
        m.__dict__.pop("unify", None)  # the class's fast unifier again
    if on == m.occurs_check:
        return
    m.occurs_check = on
    for p in list(m.db.preds.values()):
        if p.dynamic:
            if on:
                for c in p.clauses:
                    c.fn = None  # the generic path; it is not compiled while the flag is on
        elif p.kind == K_USER:
            p.idx = None  # prepared again: generic clauses when on, compiled ones when off
