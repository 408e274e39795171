"""Text <-> code or char lists of any length, in linear time and under the query's limits.

A 10 MB atom makes 10^7 list cells. Built one by one with the cyclic garbage collector
running, most of the time goes to collections that walk the cells made so far (an
atom_codes/2 of 10^7 codes: 12 s, 3 s of it building); built from the end, new cells only
point at older ones and cannot form a cycle, so the collector is paused while they are made.
Both directions work in pieces of CHECK_EVERY cells and charge each piece (registry.charge),
so the timeout, the inference limit, the stack_limit and Ctrl-C reach inside.
"""

from __future__ import annotations

import gc

from iras.logic.builtins.registry import CHECK_EVERY, charge, drop_later
from iras.logic.terms import DOT, NIL, Struct, Var, deref

CELL_BLOCKS = 2  # a list cell is two Python objects: the Struct and its argument tuple


def cells_from_text(m, s: str, codes: bool, tail=NIL):
    """Return the list of the codes (codes=True) or one-character atoms of s ending in tail."""
    from iras.logic.machine import CELL_OBJECT_BYTES, credit_cells, reserve

    # refused at once when the list cannot fit the limit; counted at what a cell takes
    reserve(m, CELL_BLOCKS * len(s), CELL_OBJECT_BYTES)
    out = tail
    i = len(s)
    paused = gc.isenabled()
    if paused:
        gc.disable()
    try:
        while i > 0:
            j = max(0, i - CHECK_EVERY)
            piece = s[j:i][::-1]
            if codes:
                for c in map(ord, piece):
                    out = Struct(DOT, (c, out))
            else:
                for c in piece:
                    out = Struct(DOT, (c, out))
            credit_cells(m, i - j)
            charge(m, i - j)
            i = j
    except BaseException:
        drop_later(m, out)
        raise
    finally:
        if paused:
            gc.enable()
    return out


def cells_skeleton(m, lst) -> tuple[list, object]:
    """Walk a list as typecheck.list_skeleton does, charging every CHECK_EVERY cells:
    return (items, tail), tail dereferenced ('[]', a Var, junk, or a cell of a cycle).

    Brent's cycle check moves its mark at piece boundaries (after 1, 2, 4, ... pieces), so
    the inner loop only compares each cell with the mark."""
    items: list = []
    add = items.append
    t = deref(lst)
    seen = t
    pieces = 0
    power = 1
    piece = range(CHECK_EVERY)
    while True:
        for _ in piece:
            if type(t) is not Struct or t.name != DOT or len(t.args) != 2:
                charge(m, len(items) % CHECK_EVERY)
                return items, t
            h, t = t.args
            add(h)
            if type(t) is Var:
                t = deref(t)
            if t is seen:
                return items, t
        charge(m, CHECK_EVERY)
        pieces += 1
        if pieces == power:
            seen, power, pieces = t, power * 2, 0
