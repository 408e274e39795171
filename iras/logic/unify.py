"""Stand-alone unification on engine terms, for Python clients of the engine (planners).

The machine has its own fast unifier; this one serves code that manipulates terms outside a
running query: the task planner binds plan variables on a trail and undoes them to a mark when
it backtracks, exactly as the engine does (PAIP's "unify destructively, record on a trail, undo
to a mark"). Everything walks terms with an explicit stack.

Trail = list[Var | Callable]   # a bound Var (reset on undo) or an undo action (called on undo)
"""

from __future__ import annotations

from typing import Callable

from iras.logic.terms import Struct, Term, Var, deref, map_vars

Trail = list


def bind(v: Var, value: Term, trail: Trail) -> None:
    """Bind an unbound variable and record it on the trail."""
    v.ref = value
    trail.append(v)


def undo_to(trail: Trail, mark: int) -> None:
    """Undo every binding and undo action recorded since `mark` (newest first)."""
    while len(trail) > mark:
        x = trail.pop()
        if type(x) is Var:
            x.ref = None
        else:
            x()


def push_undo(trail: Trail, fn: Callable[[], None]) -> None:
    """Record an undo action (restoring some Python-side state) on the trail."""
    trail.append(fn)


def unify(a: Term, b: Term, trail: Trail) -> bool:
    """Unify two terms, binding variables on `trail`. On failure the caller undoes to its mark."""
    stack = [(a, b)]
    while stack:
        x, y = stack.pop()
        x = deref(x)
        y = deref(y)
        if x is y:
            continue
        tx, ty = type(x), type(y)
        if tx is Var:
            if ty is Var and y.serial > x.serial:
                bind(y, x, trail)  # younger points at older: keeps answers readable
            else:
                bind(x, y, trail)
            continue
        if ty is Var:
            bind(y, x, trail)
            continue
        if tx is Struct:
            if ty is not Struct or x.name != y.name or len(x.args) != len(y.args):
                return False
            stack.extend(zip(x.args, y.args))
            continue
        if tx is not ty or x != y:
            return False
    return True


def can_unify(a: Term, b: Term) -> bool:
    """Return whether two terms unify, leaving no bindings behind."""
    trail: Trail = []
    ok = unify(a, b, trail)
    undo_to(trail, 0)
    return ok


def rename(t: Term, mapping: dict[int, Var] | None = None) -> Term:
    """Return a copy of `t` with fresh variables; `mapping` (id(old) -> new) is shared across calls."""
    if mapping is None:
        mapping = {}

    def fresh(x: Var) -> Var:
        nv = mapping.get(id(x))
        if nv is None:
            nv = mapping[id(x)] = Var()
        return nv

    return map_vars(t, fresh)


def variant(a: Term, b: Term) -> bool:
    """Return whether `a` and `b` are equal up to a consistent renaming of variables."""
    ma: dict[int, int] = {}
    mb: dict[int, int] = {}
    stack = [(a, b)]
    while stack:
        x, y = stack.pop()
        x, y = deref(x), deref(y)
        tx, ty = type(x), type(y)
        if tx is Var or ty is Var:
            if tx is not Var or ty is not Var:
                return False
            if ma.setdefault(id(x), id(y)) != id(y) or mb.setdefault(id(y), id(x)) != id(x):
                return False
            continue
        if tx is Struct:
            if ty is not Struct or x.name != y.name or len(x.args) != len(y.args):
                return False
            stack.extend(zip(x.args, y.args))
            continue
        if tx is not ty or x != y:
            return False
    return True
