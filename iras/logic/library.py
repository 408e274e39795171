"""Library predicates are defaults: a program's own definition replaces the library's.

What the data is:
  LIBRARY_KEYS  # (name, arity) of predicates SWI-Prolog keeps in a library (lists, apply,
                # yall, pairs, sort, ...): Pred.library is set, a program may redefine them
  SYSTEM_KEYS   # predicates written in lib/*.pl that SWI-Prolog has in module system
                # (arg/3, length/2, atom_concat/3, phrase/2,3, expand_term/2): protected

As in SWI-Prolog's user module, the first clause a program adds for a library predicate (by
consult, assert or a dynamic declaration) drops the library's definition; the library's own
callers keep the library version: their calls are renamed to a private copy '$lib:Name'
(so lists:append/2 still calls the library's append/3 after a program defines its own).
"""

from __future__ import annotations

from iras.logic.database import K_USER, Clause
from iras.logic.terms import Struct, deref

_LISTS = ("append/2 append/3 delete/3 flatten/2 intersection/3 last/2 list_to_set/2 max_list/2 "
          "max_member/2 member/2 memberchk/2 min_list/2 min_member/2 nth0/3 nth0/4 nth1/3 "
          "nth1/4 numlist/3 permutation/2 reverse/2 select/3 select/4 selectchk/3 subtract/3 "
          "sum_list/2 sumlist/2 union/3 exclude/3 include/3 partition/4 partition/5 foldl/4 "
          "foldl/5 foldl/6 maplist/2 maplist/3 maplist/4 maplist/5 maplist/6 maplist/7 "
          "pairs_keys/2 pairs_values/2 pairs_keys_values/3 predsort/3 is_assoc/1 "
          "string_to_atom/2")
LIBRARY_KEYS = frozenset(
    [(s.rsplit("/", 1)[0], int(s.rsplit("/", 1)[1])) for s in _LISTS.split()]
    + [(">>", n) for n in range(2, 10)] + [("/", n) for n in range(2, 8)]
    + [("\\", n) for n in range(1, 8)])
SYSTEM_KEYS = frozenset([("arg", 3), ("length", 2), ("atom_concat", 3), ("phrase", 2),
                         ("phrase", 3), ("expand_term", 2), ("expand_goal", 2), ("$append", 3)])

_GOAL_ARGS = {(",", 2): (0, 1), (";", 2): (0, 1), ("->", 2): (0, 1), ("*->", 2): (0, 1),
              ("\\+", 1): (0,), ("once", 1): (0,), ("ignore", 1): (0,), ("call", 1): (0,),
              ("findall", 3): (1,), ("findall", 4): (1,), ("forall", 2): (0, 1),
              ("aggregate_all", 3): (1,), ("catch", 3): (0, 2), ("not", 1): (0,)}


def private_name(name: str) -> str:
    return "$lib:" + name


def mark_library(db) -> None:
    """Flag the library predicates (after the library is loaded) and protect the system ones."""
    for key in LIBRARY_KEYS:
        p = db.lookup(*key)
        if p is not None and (p.clauses or p.builtin):
            p.library = True
    db.lib_owned = [p for p in db.preds.values() if p.kind == K_USER and p.clauses]
    for key in SYSTEM_KEYS:
        p = db.lookup(*key)
        if p is not None and p.clauses:
            p.builtin = True


def renamed_body(body, key):
    """Return `body` with its calls of `key` (through control constructs) renamed private."""
    b = deref(body)
    if type(b) is str:
        return private_name(b) if key == (b, 0) else b
    if type(b) is not Struct:
        return b
    k = (b.name, len(b.args))
    if k == key:
        return Struct(private_name(b.name), b.args)
    slots = _GOAL_ARGS.get(k)
    if slots is None:
        return b
    args = list(b.args)
    for i in slots:
        args[i] = renamed_body(args[i], key)
    return Struct(b.name, tuple(args))


def _calls(body, key) -> bool:
    return renamed_body(body, key) is not deref(body)


def _rename_in(p, key) -> None:
    changed = False
    for i, c in enumerate(p.clauses):
        if _calls(c.body, key):
            nc = Clause(c.head, renamed_body(c.body, key), p, c.born)
            p.clauses[i] = nc
            changed = True
    if changed:
        p.idx = None


def override(m, p) -> None:
    """Drop the library definition of p (a program defines its own); keep a private copy
    for the library predicates that call it."""
    db = m.db
    key = (p.name, p.arity)
    db.lib_saved.setdefault(key, (p.kind, p.fn, p.builtin, list(p.clauses), p in db.lib_owned))
    if p in db.lib_owned:
        db.lib_owned.remove(p)
    callers = [q for q in db.lib_owned if any(_calls(c.body, key) for c in q.clauses)]
    if callers:
        priv = db.get(private_name(p.name), p.arity)
        db.lib_owned.append(priv)
        priv.kind, priv.fn, priv.builtin, priv.defined = p.kind, p.fn, p.builtin, True
        priv.clauses = [Clause(c.head, renamed_body(c.body, key), priv, c.born)
                        for c in p.clauses]
        priv.idx = None
        for q in callers:
            _rename_in(q, key)
    p.library = False
    p.kind = K_USER
    p.fn = None
    p.builtin = False
    p.clauses = []
    p.defined = False
    p.idx = None


def restore(m, p) -> None:
    """Give p its library definition back (a reconsulted file no longer defines it)."""
    saved = m.db.lib_saved.get((p.name, p.arity))
    if saved is None or p.clauses or p.kind != K_USER:
        return
    p.kind, p.fn, p.builtin, clauses, owned = saved
    p.clauses = list(clauses)
    p.defined = p.library = True
    p.idx = None
    if owned and p not in m.db.lib_owned:
        m.db.lib_owned.append(p)
