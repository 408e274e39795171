"""Terms of the logic engine.

What the data is:
  Atom     = str            # an atom is an interned Python str: 'foo', '[]', '{}', '.'
  int      = int            # unbounded integers (never bool)
  float    = float
  Var                       # a logic variable; .ref is None while unbound
  Struct                    # a compound term name(args...): .name is a str, .args a tuple
  PString                   # a string object (double_quotes=string, SWI-style text)
  Blob                      # an opaque Python object (a 4x4 pose, a grasp record); equal by identity
  Term     = str | int | float | Var | Struct | PString | Blob

Lists are '.'(H, T) cells ending in the atom '[]' (ISO). Curly terms are '{}'(X).

Binding is destructive with a trail (PAIP's compiled Prolog): one module owns binding, and
that is the machine; here are only the data types and helpers that walk terms with an explicit
stack (no Python recursion proportional to term depth).
"""

from __future__ import annotations

import itertools
import sys
from collections.abc import Iterator
from typing import Any

_var_serial = itertools.count()
_next_serial = _var_serial.__next__  # bound once: Var() is the engine's commonest allocation
WALK_CHECK = 1 << 16  # compound nodes a walk visits before it looks for cycles (cyclic.py)


class Var:
    """A logic variable. Unbound while .ref is None; bound variables point at their value.

    `attrs` holds attributed-variable attributes (module -> value) or None.
    `serial` gives the standard order of variables (by age) deterministically.
    """

    __slots__ = ("attrs", "ref", "serial")

    def __init__(self) -> None:
        self.ref: Any = None
        self.attrs: dict | None = None
        # next(...), not the bound __next__: a method-wrapper call counts against the recursion
        # limit, and copy_term must still make variables with a few frames left (its fallback)
        self.serial = next(_var_serial)

    def __repr__(self) -> str:
        t = deref(self)
        if t is self:
            return f"_G{self.serial}"
        return f"Var->{t!r}"


class Struct:
    """A compound term: functor name (str) and argument tuple (at least one argument)."""

    __slots__ = ("args", "name")

    def __init__(self, name: str, args: tuple) -> None:
        self.name = name
        self.args = args

    @property
    def arity(self) -> int:
        return len(self.args)

    @property
    def key(self) -> tuple[str, int]:
        return (self.name, len(self.args))

    def __repr__(self) -> str:
        return struct_repr(self)


class PString:
    """A string term (SWI-style text, double_quotes=string). Compared by value."""

    __slots__ = ("value",)

    def __init__(self, value: str) -> None:
        self.value = value

    def __eq__(self, other: object) -> bool:
        return isinstance(other, PString) and other.value == self.value

    def __hash__(self) -> int:
        return hash(("PString", self.value))

    def __repr__(self) -> str:
        return f"PString({self.value!r})"


class Blob:
    """An opaque Python object as a term; two blobs are equal only if they wrap the same object."""

    __slots__ = ("obj",)

    def __init__(self, obj: Any) -> None:
        self.obj = obj

    def __repr__(self) -> str:
        return f"<blob {type(self.obj).__name__} 0x{id(self.obj):x}>"


Term = Any  # str | int | float | Var | Struct | PString | Blob


def struct_repr(t: Struct, limit: int = 2000) -> str:
    """repr of a compound term, iteratively; cut off with '...' after `limit` characters."""
    out: list[str] = []
    size = 0
    stack: list = [t]
    while stack:
        x = stack.pop()
        if type(x) is tuple:  # a literal piece of text
            s = x[0]
        else:
            if type(x) is Var and x.ref is not None:
                x = deref(x)
            if type(x) is Struct:
                stack.append((")",))
                items: list = []
                for i, a in enumerate(x.args):
                    if i:
                        items.append((", ",))
                    items.append(a)
                if len(x.args) == 1:
                    items.append((",",))
                stack.append((")",))
                stack.extend(reversed(items))
                s = f"Struct({x.name!r}, ("
            else:
                s = repr(x)
        out.append(s)
        size += len(s)
        if size > limit:
            out.append("...")
            break
    return "".join(out)

NIL = "[]"
DOT = "."


def deref(t):
    """Follow variable bindings to the term a variable stands for."""
    while type(t) is Var:
        v = t  # a C Var compiled (terms.pxd): the field is read from the struct
        r = v.ref
        if r is None:
            return t
        t = r
    return t


def mklist(items, tail: Term = NIL) -> Term:
    """Build a Prolog list from a Python iterable (no recursion)."""
    items = list(items)
    out = tail
    for x in reversed(items):
        out = Struct(DOT, (x, out))
    return out


def iter_list(t: Term) -> Iterator[Term]:
    """Yield the elements of a proper or partial list; stop at the tail."""
    t = deref(t)
    seen = t
    power = 1
    steps = 0
    while type(t) is Struct and t.name == DOT and len(t.args) == 2:
        yield t.args[0]
        t = deref(t.args[1])
        if t is seen:  # a cyclic list (Brent's check): every element has been yielded
            return
        steps += 1
        if steps == power:
            seen, power, steps = t, power * 2, 0


def list_to_python(t: Term) -> list | None:
    """Return the elements of a proper list, or None when `t` is not a proper list (a
    partial list, junk at the end, or a cyclic list: Brent's check ends the walk)."""
    out = []
    t = deref(t)
    seen = t
    power = 1
    steps = 0
    while type(t) is Struct and t.name == DOT and len(t.args) == 2:
        out.append(t.args[0])
        t = deref(t.args[1])
        if t is seen:
            return None
        steps += 1
        if steps == power:
            seen, power, steps = t, power * 2, 0
    return out if t == NIL and type(t) is str else None


def is_callable(t: Term) -> bool:
    t = deref(t)
    return type(t) is str or type(t) is Struct


def is_atom(t: Term) -> bool:
    return type(t) is str


def is_number(t: Term) -> bool:
    return (type(t) is int) or (type(t) is float)


def term_vars(t: Term) -> list[Var]:
    """Return the distinct unbound variables of `t`, depth-first left to right (iterative).

    Past WALK_CHECK compound nodes the walk skips the ones it has expanded already, so a
    cyclic term (or a heavily shared one) is walked once per node."""
    seen: set[int] = set()
    out: list[Var] = []
    stack = [t]
    budget = WALK_CHECK
    done: set[int] | None = None
    while stack:
        x = deref(stack.pop())
        tx = type(x)
        if tx is Var:
            if id(x) not in seen:
                seen.add(id(x))
                out.append(x)
        elif tx is Struct:
            if done is None:
                budget -= 1
                if budget < 0:
                    done = set()
            elif id(x) in done:
                continue
            else:
                done.add(id(x))
            stack.extend(reversed(x.args))
    return out


def map_vars(t: Term, var_fn) -> Term:
    """Return a copy of `t` with bindings resolved and each unbound variable replaced by
    var_fn(variable) (iterative, post-order). The one term-rebuilding walk of the engine.

    A term past WALK_CHECK compound nodes is checked once: a cyclic one is copied by
    cyclic.copy_cyclic (cycles kept), so var_fn must give the same result for the same
    variable (every caller's does: identity, or a memo of fresh variables)."""
    t = deref(t)
    tt = type(t)
    if tt is Var:
        return var_fn(t)
    if tt is not Struct:
        return t
    out: list[Term] = []
    work: list[tuple[int, Term]] = [(0, t)]
    budget = WALK_CHECK
    while work:
        state, x = work.pop()
        if state == 0:
            x = deref(x)
            tx = type(x)
            if tx is Struct:
                budget -= 1
                if budget == 0:
                    from iras.logic.cyclic import copy_cyclic, is_acyclic
                    if not is_acyclic(t):
                        return copy_cyclic(t, var_fn)
                work.append((1, x))
                for a in reversed(x.args):
                    work.append((0, a))
            elif tx is Var:
                out.append(var_fn(x))
            else:
                out.append(x)
        else:
            n = len(x.args)
            args = tuple(out[-n:])
            del out[-n:]
            out.append(Struct(x.name, args))
    return out[0]


def _same(v: Var) -> Var:
    return v


def resolve(t: Term) -> Term:
    """Return a copy of `t` with every bound variable replaced by its value (iterative).

    Unbound variables are kept (shared, not renamed). Useful to snapshot a solution.
    """
    return map_vars(t, _same)


# Python recursion is never used on terms; this guard is for tests that lower the limit.
RECURSION_LIMIT_AT_IMPORT = sys.getrecursionlimit()
