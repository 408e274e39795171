"""Codesignation, non-codesignation and label sets over planning variables, on one trail.

Codesignation is the engine's own binding: two planning variables codesignate when they are
unified (the Var chain is the union-find; `deref` finds the class representative; two distinct
constants never codesignate). Each class may carry a label set (the permissible
instantiations, Sec. IV) and non-codesignation pairs. Every change is recorded on the trail of
iras.logic.unify (bindings, plus undo actions for the Python-side state), so the search undoes
to a mark when it backtracks.

What the data is:
  Key    = hashable form of a ground term (atoms/numbers themselves, compounds nested tuples)
  Label  = dict[Key, Term]      # ordered permissible values; replaced, never mutated
"""

from __future__ import annotations

from typing import Any

from iras.logic.terms import Struct, Term, Var, deref
from iras.logic.unify import Trail, push_undo, undo_to, unify

Label = dict


def key(t: Term) -> Any:
    """Return a hashable key for a ground term (variables by identity)."""
    t = deref(t)
    if type(t) is Struct:
        return (t.name,) + tuple(key(a) for a in t.args)
    if type(t) is Var:
        return ("$var", id(t))
    return t


def is_ground(t: Term) -> bool:
    stack = [t]
    while stack:
        x = deref(stack.pop())
        if type(x) is Var:
            return False
        if type(x) is Struct:
            stack.extend(x.args)
    return True


def identical(a: Term, b: Term) -> bool:
    """Return whether two terms are the same now (same constants, same variable classes)."""
    stack = [(a, b)]
    while stack:
        x, y = stack.pop()
        x, y = deref(x), deref(y)
        if x is y:
            continue
        tx, ty = type(x), type(y)
        if tx is Var or ty is Var:
            return False
        if tx is Struct:
            if ty is not Struct or x.name != y.name or len(x.args) != len(y.args):
                return False
            stack.extend(zip(x.args, y.args))
        elif tx is not ty or x != y:
            return False
    return True


def may_unify(a: Term, b: Term) -> bool:
    """A quick necessary test for unification: same functor, no clashing constant arguments."""
    a, b = deref(a), deref(b)
    if type(a) is Struct:
        if type(b) is not Struct or a.name != b.name or len(a.args) != len(b.args):
            return type(b) is Var
        for x, y in zip(a.args, b.args):
            x, y = deref(x), deref(y)
            if type(x) is str and type(y) is str and x != y:
                return False
        return True
    return True


class Store:
    """The variable network of a partial plan: bindings, label sets, non-codesignations."""

    def __init__(self, trail: Trail | None = None) -> None:
        self.trail: Trail = trail if trail is not None else []
        self.labels: dict[int, Label] = {}           # id(representative Var) -> label
        self.label_vars: dict[int, Var] = {}
        self.noncodes: tuple[tuple[Term, Term, str], ...] = ()

    # -- trail ----------------------------------------------------------------------------
    def mark(self) -> int:
        return len(self.trail)

    def undo(self, mark: int) -> None:
        undo_to(self.trail, mark)

    def _set_label(self, v: Var, lab: Label) -> None:
        k = id(v)
        old = self.labels.get(k)
        self.labels[k] = lab
        self.label_vars[k] = v

        def restore() -> None:
            if old is None:
                self.labels.pop(k, None)
            else:
                self.labels[k] = old

        push_undo(self.trail, restore)

    # -- queries --------------------------------------------------------------------------
    def label(self, t: Term) -> Label | None:
        """Return the label set of a variable's class (None: unconstrained)."""
        t = deref(t)
        if type(t) is not Var:
            return {key(t): t}
        return self.labels.get(id(t))

    # -- constraints ----------------------------------------------------------------------
    def restrict(self, v: Term, values) -> bool:
        """Intersect the label set of `v` with `values` (ground terms); False when it empties."""
        v = deref(v)
        new = {}
        for x in values:
            new.setdefault(key(x), deref(x))
        if type(v) is not Var:
            return key(v) in new
        old = self.labels.get(id(v))
        if old is not None:
            new = {k: x for k, x in old.items() if k in new}
            if len(new) == len(old):
                return True
        if not new:
            return False
        self._set_label(v, new)
        return True

    def unify(self, a: Term, b: Term) -> bool:
        """Codesignate `a` and `b`, respecting label sets and non-codesignations."""
        m = len(self.trail)
        if not unify(a, b, self.trail):
            undo_to(self.trail, m)
            return False
        bound = [x for x in self.trail[m:] if type(x) is Var]
        for x in bound:
            lab = self.labels.get(id(x))
            if lab is None:
                continue
            target = deref(x)
            if type(target) is Var:
                if not self.restrict(target, lab.values()):
                    undo_to(self.trail, m)
                    return False
            elif is_ground(target) and key(target) not in lab:
                undo_to(self.trail, m)
                return False
        if bound and not self.noncodes_ok():
            undo_to(self.trail, m)
            return False
        return True

    def can_unify(self, a: Term, b: Term) -> bool:
        if not may_unify(a, b):
            return False
        m = len(self.trail)
        ok = self.unify(a, b)
        undo_to(self.trail, m)
        return ok

    def noncodes_ok(self) -> bool:
        for a, b, _ in self.noncodes:
            if identical(a, b):
                return False
            la, lb = self.label(a), self.label(b)
            if la is not None and lb is not None and len(la) == 1 and la.keys() == lb.keys():
                return False
        return True

    def separate(self, a: Term, b: Term, reason: str = "") -> bool:
        """Post a non-codesignation constraint a != b; False when they already codesignate."""
        if identical(a, b):
            return False
        old = self.noncodes
        self.noncodes = old + ((a, b, reason),)

        def restore() -> None:
            self.noncodes = old

        push_undo(self.trail, restore)
        # a constant kept out of a label set is the label-set form of the same constraint
        da, db = deref(a), deref(b)
        if type(da) is Var and type(db) is not Var and is_ground(db):
            lab = self.labels.get(id(da))
            if lab is not None:
                return self.restrict(da, [x for k, x in lab.items() if k != key(db)])
        if type(db) is Var and type(da) is not Var and is_ground(da):
            lab = self.labels.get(id(db))
            if lab is not None:
                return self.restrict(db, [x for k, x in lab.items() if k != key(da)])
        return self.noncodes_ok()


def mgu_pairs(a: Term, b: Term) -> list[tuple[Var, Term]] | None:
    """Return the bindings unifying `a` and `b` would make (None: they do not unify)."""
    trail: Trail = []
    if not unify(a, b, trail):
        undo_to(trail, 0)
        return None
    pairs = [(x, x.ref) for x in trail if type(x) is Var]
    undo_to(trail, 0)
    return pairs
