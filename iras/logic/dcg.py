"""DCG translation (SWI-Prolog's dcg_translate_rule/2, the ISO DCG draft) and term expansion.

What the data is:
  Rule   = '-->'(Head, Body) | '-->'((Head, Pushback), Body)
  Clause = ':-'(Head + (S0, S), Goal)   # S0/S: the list before and after the rule

The translation is SWI-Prolog 9's, clause for clause (checked against swipl, the expected
forms are in tests/logic/test_dcg.py): `[a]` becomes `S0 = [a|S]`, `{G}` becomes `(G, S = S0)`,
`!` becomes `(!, S = S0)`, `\\+ B` becomes `(\\+ B', S = S0)`, `call(G, A..)` becomes
`call(G, A.., S0, S)`, a variable body becomes `phrase(V, S0, S)`, a string is its codes.

consult expands every clause with `expanded_terms`: the user's term_expansion/2 first (its
result is loaded as is: a clause or a list of clauses), else the DCG translation; then the
user's goal_expansion/2 over the bodies of the resulting clauses (so the hook sees the
translated clauses).
"""

from __future__ import annotations

from iras.logic.builtins.registry import det
from iras.logic.errors import instantiation_error, type_error
from iras.logic.terms import (
    NIL,
    PString,
    Struct,
    Var,
    deref,
    list_to_python,
    mklist,
    term_vars,
)
from iras.logic.unify import rename

_CONTROL = {(",", 2), (";", 2), ("|", 2), ("->", 2), ("*->", 2), ("\\+", 1)}


def _bind(a, b) -> None:
    """Make two of the translation's own variables one (a is fresh or b is)."""
    a, b = deref(a), deref(b)
    if a is b:
        return
    if type(a) is Var:
        a.ref = b
    elif type(b) is Var:
        b.ref = a
    else:  # both bound: cannot happen for the translation's own variables
        raise AssertionError("dcg: two bound list variables")


def _codes_of(t):
    t = deref(t)
    if type(t) is PString:
        return [ord(c) for c in t.value]
    return None


def _terminals(lst, s, sr):
    """Return the goal for a terminal list `lst` between s and sr (SWI: S = [..|SR])."""
    codes = _codes_of(lst)
    items = codes if codes is not None else list_to_python(lst)
    if items is None:  # a partial list: its tail is only known at run time
        return Struct("$append", (lst, sr, s))
    if not items:
        return Struct("=", (s, sr))
    return Struct("=", (s, mklist(items, sr)))


def extend_goal(g, s, sr):
    """Return the nonterminal `g` with the two list arguments s, sr appended."""
    g = deref(g)
    if type(g) is Var:
        raise instantiation_error()
    if type(g) is Struct and g.name == ":" and len(g.args) == 2:
        return Struct(":", (g.args[0], extend_goal(g.args[1], s, sr)))
    if type(g) is str:
        return Struct(g, (s, sr))
    if type(g) is Struct:
        return Struct(g.name, g.args + (s, sr))
    raise type_error("callable", g)


def body_goal(b, s, sr):
    """Return the goal that parses the DCG body `b` from list s to list sr."""
    b = deref(b)
    tb = type(b)
    if tb is Var:
        return Struct("phrase", (b, s, sr))
    if tb is PString or (tb is Struct and b.name == "." and len(b.args) == 2) or (
            tb is str and b == NIL):
        return _terminals(b, s, sr)
    if tb is str:
        if b == "{}":
            _bind(sr, s)
            return "true"
        if b == "!":
            return Struct(",", ("!", Struct("=", (sr, s))))
        return Struct(b, (s, sr))
    if tb is not Struct:
        raise type_error("callable", b)
    key = (b.name, len(b.args))
    if key == (":", 2):
        return Struct(":", (b.args[0], body_goal(b.args[1], s, sr)))
    if key == ("{}", 1):
        return Struct(",", (b.args[0], Struct("=", (sr, s))))
    if key in _CONTROL:
        x, y = b.args[0], b.args[-1]
        if key == (",", 2):
            mid = Var()
            return Struct(",", (body_goal(x, s, mid), body_goal(y, mid, sr)))
        if key in ((";", 2), ("|", 2)):
            return Struct(";", (body_goal(x, s, sr), body_goal(y, s, sr)))
        if key == ("\\+", 1):
            return Struct(",", (Struct("\\+", (body_goal(x, s, Var()),)),
                                Struct("=", (sr, s))))
        mid = Var()
        return Struct(b.name, (body_goal(x, s, mid), body_goal(y, mid, sr)))
    if b.name == "call":
        return Struct("call", b.args + (s, sr))
    return Struct(b.name, b.args + (s, sr))


def clause_from_rule(rule):
    """Return the clause of a DCG rule `Head --> Body` (SWI-Prolog's translation)."""
    rule = deref(rule)
    if not (type(rule) is Struct and rule.name == "-->" and len(rule.args) == 2):
        raise type_error("dcg_rule", rule)
    head, body = deref(rule.args[0]), rule.args[1]
    s0, s = Var(), Var()
    if type(head) is Struct and head.name == "," and len(head.args) == 2:
        mid = Var()  # the pushback is translated as a body from S (SWI: not only lists)
        h = extend_goal(head.args[0], s0, s)
        b0 = body_goal(body, s0, mid)
        return Struct(":-", (h, Struct(",", (b0, body_goal(head.args[1], s, mid)))))
    h = extend_goal(head, s0, s)
    return Struct(":-", (h, body_goal(body, s0, s)))


@det("dcg_translate_rule", 2)
def dcg_translate_rule(m, rule, clause):
    return m.unify(clause, clause_from_rule(rule))


@det("$dcg_body", 4)
def dcg_body(m, body, s0, s, goal):
    """'$dcg_body'(+Body, ?S0, ?S, -Goal): the goal phrase/3 calls."""
    b = deref(body)
    if type(b) is Var:
        raise instantiation_error()
    if type(b) not in (str, Struct, PString):
        raise type_error("callable", b)
    return m.unify(goal, body_goal(b, s0, s))


@det("$dcg_list_or_partial", 1)
def dcg_list_or_partial(m, lst):
    """Raise type_error(list, L) unless L is a variable, [] or [_|_] (phrase/2,3 as SWI:
    only the first cell is checked, `[a|foo]` simply does not parse)."""
    t = deref(lst)
    if type(t) is Var or (type(t) is str and t == NIL) or (
            type(t) is Struct and t.name == "." and len(t.args) == 2):
        return True
    raise type_error("list", lst)


# -- expansion at consult ----------------------------------------------------------------------


def _hook_defined(engine, name: str) -> bool:
    p = engine.m.db.lookup(name, 2)
    return p is not None and bool(p.clauses or p.dynamic)


def _user_expansion(engine, name: str, term):
    """Return the hook's result for term, or None when the hook fails (or is undefined)."""
    if not _hook_defined(engine, name):
        return None
    out = Var()
    keep = {id(v): v for v in term_vars(term)}  # the term's own variables stay shared
    run = engine._solve(Struct(name, (term, out)))
    try:
        for _ in run:
            return deref(rename(out, keep))
        return None
    finally:
        run.close()


def _expand_goals(engine, body):
    """Apply goal_expansion/2 through the control constructs of a body (to a fixpoint, 100
    rounds at most per goal)."""
    b = deref(body)
    if type(b) is Var:
        return b
    if type(b) is Struct and (b.name, len(b.args)) in _CONTROL | {("findall", 3)}:
        if b.name == "findall":
            return Struct("findall", (b.args[0], _expand_goals(engine, b.args[1]), b.args[2]))
        return Struct(b.name, tuple(_expand_goals(engine, a) for a in b.args))
    for _ in range(100):
        x = _user_expansion(engine, "goal_expansion", b)
        if x is None:
            return b
        b = deref(x)
    return b


def expanded_terms(engine, term) -> list:
    """Return the clauses/directives consult loads for one read term (see the module doc)."""
    term = deref(term)
    x = _user_expansion(engine, "term_expansion", term)
    if x is not None:
        items = list_to_python(x)
        out = items if items is not None else [x]
    elif type(term) is Struct and term.name == "-->" and len(term.args) == 2:
        out = [clause_from_rule(term)]
    else:
        out = [term]
    if not _hook_defined(engine, "goal_expansion"):
        return out
    res = []
    for t in out:
        t = deref(t)
        if type(t) is Struct and t.name == ":-" and len(t.args) == 2:
            t = Struct(":-", (t.args[0], _expand_goals(engine, t.args[1])))
        res.append(t)
    return res
