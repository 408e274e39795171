"""Cyclic (rational) terms: detection, copying and factorizing, all with explicit stacks.

`X = f(X)` binds X to a Struct whose argument is X itself: unification without the occurs
check creates such terms, as in SWI-Prolog. The engine's walks stay the plain fast loops for
ordinary terms; a walk that has gone past WALK_CHECK compound nodes asks `is_acyclic` once,
and only a cyclic term takes the slower, memoized path of this module.

What the data is:
  color      = dict[int, int]            # id(Struct) -> GRAY (on the DFS path) or BLACK (done)
  Factored   = (template, [(Var, Term)])  # an acyclic template and the equations S = Def that
                                          # give back the cyclic term (SWI's '$factorize_term')
"""

from __future__ import annotations

from collections.abc import Callable

from iras.logic.errors import PrologError
from iras.logic.terms import DOT, NIL, WALK_CHECK, Struct, Term, Var, deref

__all__ = ["WALK_CHECK", "CyclicTermError", "at_form", "copy_cyclic", "cycle_targets",
           "cyclic_list_cell", "ensure_acyclic", "factorize", "is_acyclic"]
GRAY, BLACK = 1, 2


class CyclicTermError(PrologError):
    """A cyclic term was to become a Python value (which would never end); `.term` is
    error(representation_error(cyclic_term), context(Where, _))."""

    def __init__(self, where: str):
        term = Struct("error", (Struct("representation_error", ("cyclic_term",)),
                                Struct("context", (where, Var()))))
        super().__init__(term, f"{where}: a cyclic term has no Python value "
                               "(use Engine.query_terms for the term itself)")

    def __str__(self) -> str:
        return self.message


def ensure_acyclic(t: Term, where: str = "python_from_term") -> None:
    """Raise CyclicTermError when `t` is cyclic; a plain walk for terms of fewer than
    WALK_CHECK compound nodes, the memoized check past them."""
    stack = [t]
    budget = WALK_CHECK
    while stack:
        x = deref(stack.pop())
        if type(x) is Struct:
            budget -= 1
            if budget < 0:
                if not is_acyclic(t):
                    raise CyclicTermError(where)
                return
            stack.extend(x.args)


def is_acyclic(t: Term) -> bool:
    """Return whether `t` is a finite tree (no compound term contains itself)."""
    return not _back_edge_targets(t, stop_at_first=True)


def cycle_targets(t: Term) -> dict[int, Struct]:
    """Return the compound nodes a depth-first walk of `t` reaches again while inside them
    (id -> node, in discovery order): replacing them by variables leaves a finite term."""
    return _back_edge_targets(t, stop_at_first=False)


def _back_edge_targets(t: Term, stop_at_first: bool) -> dict[int, Struct]:
    t = deref(t)
    found: dict[int, Struct] = {}
    if type(t) is not Struct:
        return found
    color = {id(t): GRAY}
    nodes = [t]
    index = [0]
    while nodes:
        s = nodes[-1]
        i = index[-1]
        args = s.args
        if i == len(args):
            color[id(s)] = BLACK
            nodes.pop()
            index.pop()
            continue
        index[-1] = i + 1
        a = deref(args[i])
        if type(a) is Struct:
            c = color.get(id(a))
            if c is None:
                color[id(a)] = GRAY
                nodes.append(a)
                index.append(0)
            elif c == GRAY:
                found[id(a)] = a
                if stop_at_first:
                    return found
    return found


def copy_cyclic(t: Term, var_fn: Callable[[Var], Term]) -> Term:
    """Return a copy of `t` (bindings resolved, each unbound variable replaced by var_fn(v))
    that keeps the sharing and the cycles of `t`: each compound node is copied once."""
    t = deref(t)
    if type(t) is Var:
        return var_fn(t)
    if type(t) is not Struct:
        return t
    memo: dict[int, Struct] = {}
    root = memo[id(t)] = Struct(t.name, ())
    todo = [(t, root)]
    while todo:
        src, dst = todo.pop()
        out = []
        for a in src.args:
            a = deref(a)
            ta = type(a)
            if ta is Struct:
                c = memo.get(id(a))
                if c is None:
                    c = memo[id(a)] = Struct(a.name, ())
                    todo.append((a, c))
                out.append(c)
            elif ta is Var:
                out.append(var_fn(a))
            else:
                out.append(a)
        dst.args = tuple(out)  # a shell made before its arguments: cycles can point at it
    return root


def factorize(t: Term, names: dict[int, Var] | None = None) -> tuple[Term, list]:
    """Return (template, [(S, Def), ...]): `t` with each cycle target replaced by a variable S,
    and the acyclic definition of each S (S = Def gives `t` back by unification).

    `names` may give the variable (id(target) -> Var) to use for some targets, e.g. the
    toplevel's query variable whose value the target is.
    """
    targets = cycle_targets(t)
    svar: dict[int, Var] = {}
    for k in targets:
        svar[k] = names[k] if names and k in names else Var()
    memo: dict[int, Term] = {}

    def rebuild(root: Term, is_def: bool) -> Term:
        root = deref(root)
        if type(root) is not Struct:
            return root
        if id(root) in svar and not is_def:
            return svar[id(root)]
        out: list[Term] = []
        work: list[tuple[int, Term]] = [(1, root)] + [(0, a) for a in reversed(root.args)]
        while work:
            state, x = work.pop()
            if state == 1:
                n = len(x.args)
                args = tuple(out[-n:])
                del out[-n:]
                s = Struct(x.name, args)
                if x is not root:
                    memo[id(x)] = s
                out.append(s)
                continue
            x = deref(x)
            if type(x) is not Struct:
                out.append(x)
            elif id(x) in svar:
                out.append(svar[id(x)])
            elif id(x) in memo:
                out.append(memo[id(x)])
            else:
                work.append((1, x))
                work.extend((0, a) for a in reversed(x.args))
        return out[0]

    template = rebuild(t, False)
    return template, [(svar[k], rebuild(s, True)) for k, s in targets.items()]


def at_form(t: Term) -> tuple[Term, dict]:
    """Return SWI's finite notation of a cyclic term, @(Template, [_S1=Def1, ...]), and the
    names of its variables (Var -> '_S1', ...)."""
    template, subs = factorize(t)
    names = {v: f"_S{i}" for i, (v, _) in enumerate(subs, 1)}
    eqs = NIL
    for v, d in reversed(subs):
        eqs = Struct(DOT, (Struct("=", (v, d)), eqs))
    return Struct("@", (template, eqs)), names


def cyclic_list_cell(t: Term):
    """Return a cell of the cycle when the list `t` ends in a cycle (Brent), else None."""
    t = deref(t)
    seen = t
    power = 1
    steps = 0
    while type(t) is Struct and t.name == DOT and len(t.args) == 2:
        t = deref(t.args[1])
        if t is seen:
            return t
        steps += 1
        if steps == power:
            seen, power, steps = t, power * 2, 0
    return None


def factorize_answers(values: list[tuple[str, Term]]) -> tuple[list[tuple[str, Term]], dict]:
    """Return the toplevel's finite answer for bindings with cycles, SWI-style: `X = f(X)`.

    `values` are (name, value) pairs; the result is (name, term) lines (a cycle through a
    query variable's own value is written with its name; other cycles get extra `_S1 = ...`
    lines) and the variable names to write them with (Var -> name)."""
    roots = [deref(v) for _, v in values]
    named: dict[int, Var] = {}
    names: dict[Var, str] = {}
    for (n, _), r in zip(values, roots):
        if type(r) is Struct and id(r) not in named:
            v = named[id(r)] = Var()
            names[v] = n
    template, subs = factorize(Struct("$answers", tuple(roots)), named)
    defs = {id(v): d for v, d in subs}
    lines = []
    for (n, _), t in zip(values, template.args):
        if type(t) is Var and names.get(t) == n and id(t) in defs:
            t = defs.pop(id(t))
        lines.append((n, t))
    k = 0
    for v, d in subs:
        if id(v) in defs and v not in names:
            k += 1
            names[v] = f"_S{k}"
            lines.append((names[v], d))
    return lines, names
