"""portray_clause/1 layout: a clause as SWI-Prolog lists it, variables named A, B, ... and _.

    foo(A, B) :-
        bar(A),
        (   baz(B)
        ->  true
        ;   qux
        ),
        \\+ z.

Conjunctions and disjunction chains are walked with loops; only control nesting (an
if-then-else inside an if-then-else) recurses, which is shallow in real programs.
"""

from __future__ import annotations

from iras.logic.ops import OpTable
from iras.logic.terms import WALK_CHECK, Struct, Term, Var, deref
from iras.logic.writer import _SYMBOL_CHARS, term_to_text, var_name_letters

_INDENT = "    "


def _clause_var_names(term: Term) -> dict:
    """Name variables A, B, ... in order of appearance; variables seen once are _."""
    counts: dict[int, int] = {}
    order: list[Var] = []
    stack = [term]
    budget = WALK_CHECK
    done: set[int] | None = None  # past WALK_CHECK nodes, each node once (a cyclic term)
    while stack:
        x = deref(stack.pop())
        if type(x) is Var:
            if id(x) not in counts:
                counts[id(x)] = 0
                order.append(x)
            counts[id(x)] += 1
        elif type(x) is Struct:
            if done is None:
                budget -= 1
                if budget < 0:
                    done = set()
            elif id(x) in done:
                continue
            else:
                done.add(id(x))
            stack.extend(reversed(x.args))
    names: dict = {}
    k = 0
    for v in order:
        if counts[id(v)] == 1:
            names[v] = "_"
        else:
            names[v] = var_name_letters(k)
            k += 1
    return names


class _Layout:
    def __init__(self, ops: OpTable, names: dict) -> None:
        self.ops, self.names = ops, names

    def text(self, t: Term, priority: int) -> str:
        return term_to_text(t, quoted=True, ops=self.ops, var_names=self.names,
                            priority=priority, spacing=True)

    def body(self, t: Term, ind: str, priority: int = 999) -> str:
        """Lay out a goal whose first line starts at indentation `ind` (not included)."""
        goals = []
        t = deref(t)
        while type(t) is Struct and t.name == "," and len(t.args) == 2:
            goals.append(t.args[0])
            t = deref(t.args[1])
        goals.append(t)
        if len(goals) > 1:
            priority = 999
        return (",\n" + ind).join(self.goal(g, ind, priority) for g in goals)

    def goal(self, t: Term, ind: str, priority: int = 999) -> str:
        t = deref(t)
        if not (type(t) is Struct and len(t.args) == 2 and t.name in (";", "->", "*->")):
            return self.text(t, priority)
        alts = []
        while type(t) is Struct and t.name == ";" and len(t.args) == 2:
            alts.append(t.args[0])
            t = deref(t.args[1])
        alts.append(t)
        inner = ind + _INDENT
        parts: list[str] = []
        for k, alt in enumerate(alts):
            lead = "(   " if k == 0 else ";   "
            alt = deref(alt)
            if type(alt) is Struct and alt.name in ("->", "*->") and len(alt.args) == 2:
                arrow = "->  " if alt.name == "->" else "*-> "
                parts.append(lead + self.body(alt.args[0], inner))
                parts.append(arrow + self.body(alt.args[1], inner))
            else:
                parts.append(lead + self.body(alt, inner))
        return ("\n" + ind).join(parts) + "\n" + ind + ")"


def portray_clause_text(term: Term, ops: OpTable | None = None) -> str:
    """Return the text portray_clause/1 prints for `term`, ending in '.' and a newline."""
    ops = ops if ops is not None else OpTable()
    layout = _Layout(ops, _clause_var_names(term))
    t = deref(term)
    if type(t) is Struct and t.name == ":-" and len(t.args) == 2:
        head, body = t.args
        if deref(body) == "true":
            out = layout.text(head, 1199)
        else:
            out = layout.text(head, 1199) + " :-\n" + _INDENT + layout.body(body, _INDENT)
    elif type(t) is Struct and t.name == ":-" and len(t.args) == 1:
        out = ":- " + layout.body(t.args[0], _INDENT, 1199)
    else:
        out = layout.text(t, 1200)
    if out and out[-1] in _SYMBOL_CHARS:
        out += " "
    return out + ".\n"
