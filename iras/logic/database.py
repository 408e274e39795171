"""The predicate database: Pred records, their clauses and the first-argument index.

What the data is:
  Key    = tuple[str, int]          # (name, arity) of a predicate
  Pred                              # one predicate: kind, clauses, index, flags
  Clause                            # one clause: head, body, compiled function, generations

A static predicate is compiled lazily on its first call (iras.logic.compile); the index maps
the first argument's principal functor to the tuple of clause functions that can match, so a
call with a bound first argument that selects one clause pushes no choicepoint.

Dynamic predicates obey the ISO logical update view with generations: every change bumps
`Database.generation`; a call sees the clauses born before it and not erased before it.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator

from iras.logic.terms import Struct, Var, deref

# Pred.kind: how the machine runs a goal of this predicate
K_USER, K_DET, K_NONDET, K_CTRL, K_DONE, K_CUT, K_DYN = range(7)

INFINITY = float("inf")


class Clause:
    """One clause: head and body terms (private copies), its compiled function, generations."""

    __slots__ = ("body", "born", "erased", "fn", "head", "key", "pred")

    def __init__(self, head, body, pred: Pred, born: int = 0):
        self.head = head
        self.body = body
        self.fn: Callable | None = None
        self.born = born
        self.erased = INFINITY
        self.key = first_arg_key(head)
        self.pred = pred


class Pred:
    """A predicate: how to run it (kind/fn), its clauses and index."""

    __slots__ = (
        "allcl",
        "arity",
        "builtin",
        "clauses",
        "defined",
        "discontiguous",
        "dynamic",
        "fn",
        "foreign",
        "idx",
        "indicator",
        "kind",
        "library",
        "multifile",
        "name",
        "nerased",
        "sidx",
        "varcl",
    )

    def __init__(self, name: str, arity: int):
        self.name = name
        self.arity = arity
        self.kind = K_USER
        self.fn: Callable | None = None
        self.clauses: list[Clause] = []
        self.dynamic = False
        self.defined = False
        self.idx: dict | None = None
        self.sidx: dict = {}  # compound first arguments by name alone, where a name has one arity
        self.allcl: tuple = ()
        self.varcl: tuple = ()
        self.discontiguous = False
        self.builtin = False
        self.foreign = False
        self.nerased = 0
        self.multifile = False
        self.library = False  # a library default a program may redefine (iras.logic.library)
        self.indicator = Struct("/", (name, arity))

    def __repr__(self) -> str:
        return f"<pred {self.name}/{self.arity}>"

    def live_clauses(self, gen: float = INFINITY) -> list[Clause]:
        """Return the clauses alive at generation `gen`."""
        return [c for c in self.clauses if c.born <= gen < c.erased]

    def invalidate(self) -> None:
        """Forget the compiled index (rebuilt on the next call)."""
        self.idx = None


def first_arg_key(head):
    """Return the index key of a clause head's first argument, or None for a variable."""
    if type(head) is not Struct:
        return None
    return term_key(deref(head.args[0]))


def term_key(a):
    """Return the index key of a dereferenced term (None for a variable)."""
    ta = type(a)
    if ta is Var:
        return None
    if ta is Struct:
        return (a.name, len(a.args))
    if ta is float:
        return ("$float", a)
    return a


def build_index(clauses: list, fns: list) -> tuple[dict, tuple, tuple]:
    """Return (index, all, var-first) where index maps keys to clause tuples in order."""
    idx: dict = {}
    varcl: list = []
    for c, f in zip(clauses, fns):
        k = c.key
        if k is None:
            varcl.append(f)
            for lst in idx.values():
                lst.append(f)
        else:
            lst = idx.get(k)
            if lst is None:
                lst = idx[k] = list(varcl)
            lst.append(f)
    return ({k: tuple(v) for k, v in idx.items()}, tuple(fns), tuple(varcl))


def name_index(idx: dict) -> dict:
    """The index's compound keys by functor name, for the names with one arity among them
    (the solve loop looks up a.name, no (name, arity) tuple; a clause of another arity found
    so fails its own head test)."""
    names: dict = {}
    for k in idx:
        if type(k) is tuple and type(k[1]) is int:  # (name, arity); ('$float', x) has a float
            names.setdefault(k[0], []).append(k)
    return {n: idx[ks[0]] for n, ks in names.items() if len(ks) == 1}


class Database:
    """All predicates of one engine, keyed by (name, arity)."""

    def __init__(self):
        self.preds: dict[tuple[str, int], Pred] = {}
        self.generation = 0
        self.lib_owned: list[Pred] = []  # the predicates lib/*.pl defines (library.py)
        self.lib_saved: dict = {}  # key -> the library definition a program replaced

    def get(self, name: str, arity: int) -> Pred:
        """Return the Pred for name/arity, creating an undefined placeholder if needed."""
        key = (name, arity)
        p = self.preds.get(key)
        if p is None:
            p = self.preds[key] = Pred(name, arity)
        return p

    def lookup(self, name: str, arity: int) -> Pred | None:
        return self.preds.get((name, arity))

    def user_predicates(self) -> Iterator[Pred]:
        """Yield the defined, non-built-in predicates."""
        for p in list(self.preds.values()):
            if (p.defined or p.dynamic) and not p.builtin:
                yield p

    def all_predicates(self) -> list[Pred]:
        return list(self.preds.values())
