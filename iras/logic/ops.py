"""The operator table of the reader and writer: ISO defaults plus SWI-Prolog 9's common extras.

What the data is:
  OpDef   = (priority, type)     # e.g. (700, 'xfx'); priority 1..1200
  prefix  = dict[str, OpDef]     # fy, fx
  infix   = dict[str, OpDef]     # xfx, xfy, yfx
  postfix = dict[str, OpDef]     # xf, yf

`OpTable()` holds the defaults; `.copy()` gives an independent table; `.add(p, type, name)`
is op/3 with all the ISO checks (it raises PrologError with the ISO error term).
"""

from __future__ import annotations

from collections.abc import Iterator

from iras.logic.errors import (
    domain_error,
    instantiation_error,
    permission_error,
    type_error,
)
from iras.logic.terms import Struct, Var, deref, iter_list

PREFIX_TYPES = ("fy", "fx")
INFIX_TYPES = ("xfx", "xfy", "yfx")
POSTFIX_TYPES = ("xf", "yf")
ALL_TYPES = PREFIX_TYPES + INFIX_TYPES + POSTFIX_TYPES

# SWI-Prolog 9 current_op/3 (without module-local and dict operators such as '.' and '$').
DEFAULT_OPS: tuple[tuple[int, str, str], ...] = (
    (1200, "xfx", ":-"), (1200, "xfx", "-->"), (1200, "xfx", "=>"),
    (1200, "fx", ":-"), (1200, "fx", "?-"),
    (1100, "xfy", ";"), (1105, "xfy", "|"),
    (1150, "fx", "dynamic"), (1150, "fx", "discontiguous"), (1150, "fx", "initialization"),
    (1150, "fx", "meta_predicate"), (1150, "fx", "module_transparent"),
    (1150, "fx", "multifile"), (1150, "fx", "public"), (1150, "fx", "thread_local"),
    (1150, "fx", "table"),
    (1050, "xfy", "->"), (1050, "xfy", "*->"),
    (1000, "xfy", ","),
    (900, "fy", "\\+"),
    (700, "xfx", "="), (700, "xfx", "\\="), (700, "xfx", "=="), (700, "xfx", "\\=="),
    (700, "xfx", "@<"), (700, "xfx", "@>"), (700, "xfx", "@=<"), (700, "xfx", "@>="),
    (700, "xfx", "=.."), (700, "xfx", "is"), (700, "xfx", "=:="), (700, "xfx", "=\\="),
    (700, "xfx", "<"), (700, "xfx", ">"), (700, "xfx", "=<"), (700, "xfx", ">="),
    (700, "xfx", ">:<"), (700, "xfx", ":<"), (700, "xfx", "as"),
    (700, "xfx", "=@="), (700, "xfx", "\\=@="),
    (600, "xfy", ":"),
    (500, "yfx", "+"), (500, "yfx", "-"), (500, "yfx", "/\\"), (500, "yfx", "\\/"),
    (500, "yfx", "xor"),
    (500, "fx", "?"),
    (400, "yfx", "*"), (400, "yfx", "/"), (400, "yfx", "//"), (400, "yfx", "rdiv"),
    (400, "yfx", "<<"), (400, "yfx", ">>"), (400, "yfx", "mod"), (400, "yfx", "rem"),
    (400, "yfx", "div"),
    (200, "xfx", "**"), (200, "xfy", "^"),
    (200, "fy", "-"), (200, "fy", "+"), (200, "fy", "\\"),
    (1, "fx", "$"),
)


class OpTable:
    """Operators by kind; mutable (op/3), copy() for an independent table."""

    def __init__(self, defaults: bool = True) -> None:
        self.prefix: dict[str, tuple[int, str]] = {}
        self.infix: dict[str, tuple[int, str]] = {}
        self.postfix: dict[str, tuple[int, str]] = {}
        if defaults:
            for p, t, n in DEFAULT_OPS:
                self._table(t)[n] = (p, t)

    def copy(self) -> OpTable:
        out = OpTable(defaults=False)
        out.prefix, out.infix, out.postfix = dict(self.prefix), dict(self.infix), dict(self.postfix)
        return out

    def _table(self, type_: str) -> dict[str, tuple[int, str]]:
        if type_ in PREFIX_TYPES:
            return self.prefix
        if type_ in INFIX_TYPES:
            return self.infix
        return self.postfix

    def is_op(self, name: str) -> bool:
        return name in self.prefix or name in self.infix or name in self.postfix

    def max_priority(self, name: str) -> int:
        """Return the highest priority of any operator called `name` (0 when none)."""
        return max((d[name][0] for d in (self.prefix, self.infix, self.postfix) if name in d),
                   default=0)

    def set(self, priority: int, type_: str, name: str) -> None:
        """Define (priority > 0) or remove (priority 0) one operator, without checks."""
        table = self._table(type_)
        if priority == 0:
            table.pop(name, None)
        else:
            table[name] = (priority, type_)

    def add(self, priority, type_, names) -> None:
        """op/3: check every argument as ISO 8.14.3.3 says, then define the operators."""
        priority, type_, names = deref(priority), deref(type_), deref(names)
        if type(priority) is Var or type(type_) is Var or type(names) is Var:
            raise instantiation_error()
        if type(priority) is not int:
            raise type_error("integer", priority)
        if not 0 <= priority <= 1200:
            raise domain_error("operator_priority", priority)
        if type(type_) is not str:
            raise type_error("atom", type_)
        if type_ not in ALL_TYPES:
            raise domain_error("operator_specifier", type_)
        if type(names) is str and names != "[]":
            atoms = [names]
        elif type(names) is Struct and names.name == "." and len(names.args) == 2 or names == "[]":
            atoms = []
            for x in iter_list(names):
                x = deref(x)
                if type(x) is Var:
                    raise instantiation_error()
                if type(x) is not str:
                    raise type_error("atom", x)
                atoms.append(x)
            tail = names
            while type(tail) is Struct and tail.name == "." and len(tail.args) == 2:
                tail = deref(tail.args[1])
            if type(tail) is Var:
                raise instantiation_error()
            if tail != "[]":
                raise type_error("list", names)
        else:
            raise type_error("list", names)
        for name in atoms:
            self._check(priority, type_, name)
        for name in atoms:
            self.set(priority, type_, name)

    def _check(self, priority: int, type_: str, name: str) -> None:
        if name == ",":
            raise permission_error("modify", "operator", ",")
        if name in ("[]", "{}"):
            raise permission_error("create", "operator", name)
        if name == "|" and (type_ not in INFIX_TYPES or 0 < priority < 1001):
            raise permission_error("create", "operator", name)
        # ISO: an atom may not be both an infix and a postfix operator.
        if priority > 0 and type_ in INFIX_TYPES and name in self.postfix:
            raise permission_error("create", "operator", name)
        if priority > 0 and type_ in POSTFIX_TYPES and name in self.infix:
            raise permission_error("create", "operator", name)

    def entries(self) -> Iterator[tuple[int, str, str]]:
        """Yield (priority, type, name) for every operator, in a stable order."""
        for table in (self.prefix, self.infix, self.postfix):
            for name, (p, t) in table.items():
                yield p, t, name
