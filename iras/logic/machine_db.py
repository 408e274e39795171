"""Database, flag, global-variable and system built-ins owned by the machine.

assert/asserta/assertz/retract/retractall/abolish/clause, dynamic/discontiguous,
current_predicate/1, predicate_property/2, current_functor/2, current_prolog_flag/2, set_prolog_flag/2,
nb_setval/b_setval/nb_getval/b_getval, halt/0,1, statistics/2, consult/1.
Modifying a static or built-in predicate raises permission_error(modify, static_procedure, PI).
"""

from __future__ import annotations

import time

from iras.logic.builtins.registry import det, nondet
from iras.logic.database import INFINITY, K_DYN, K_USER, Clause
from iras.logic.errors import (
    domain_error,
    existence_error,
    instantiation_error,
    permission_error,
    representation_error,
    type_error,
)
from iras.logic.machine import PrologHalt, rebuild_dyn_index
from iras.logic.terms import Struct, Var, deref, list_to_python, mklist

# -- helpers ---------------------------------------------------------------------------------


def _clause_parts(m, term):
    from iras.logic.control import copy_term
    from iras.logic.cyclic import is_acyclic
    from iras.logic.engine import split_clause

    term = copy_term(term)
    if not is_acyclic(term):  # a clause is a finite tree (SWI: cannot represent cyclic_term)
        raise representation_error("cyclic_term")
    head, body = split_clause(term)
    _check_body(body)
    return head, body


def _check_body(body) -> None:
    stack = [body]
    while stack:
        g = deref(stack.pop())
        if type(g) is Struct and g.name in (",", ";", "->", "*->") and len(g.args) == 2:
            stack.extend(g.args)
        elif type(g) in (int, float):
            raise type_error("callable", body)


def _pred_of_head(m, head):
    from iras.logic.engine import pred_for_head
    return pred_for_head(m.db, head)


def _modifiable(m, p, create: bool = True):
    """Return p as a dynamic predicate, or raise permission_error for static ones."""
    from iras.logic.engine import make_dynamic

    if p.kind == K_DYN:
        return p
    if p.library and create:  # a program's own (dynamic) definition replaces the library's
        from iras.logic.library import override
        override(m, p)
    if p.builtin or p.foreign or p.clauses:
        raise permission_error("modify", "static_procedure", p.indicator)
    if create:
        make_dynamic(m, p)
    return p


def _assert(m, term, front: bool) -> bool:
    from iras.logic.engine import add_dynamic, strip_module_head

    head, body = _clause_parts(m, term)
    p = _modifiable(m, _pred_of_head(m, head))
    add_dynamic(m, p, strip_module_head(head), body, front)
    return True


@det("assert", 1)
def assert_(m, term):
    return _assert(m, term, False)


@det("assertz", 1)
def assertz(m, term):
    return _assert(m, term, False)


@det("asserta", 1)
def asserta(m, term):
    return _assert(m, term, True)


def _split_pattern(term):
    term = deref(term)
    if type(term) is Struct and term.name == ":-" and len(term.args) == 2:
        head, body = deref(term.args[0]), term.args[1]
    else:
        head, body = term, "true"
    if type(head) is Var:
        raise instantiation_error()
    if type(head) not in (Struct, str):
        raise type_error("callable", head)
    return head, body


def _live(m, p, gen):
    return [c for c in p.clauses if c.born <= gen < c.erased]


def _erase(m, p, c) -> None:
    db = m.db
    db.generation += 1
    c.erased = db.generation
    p.nerased += 1
    if p.nerased > 32 and p.nerased * 2 > len(p.clauses):
        rebuild_dyn_index(p)


def _clause_terms(c):
    from iras.logic.control import copy_term
    t = copy_term(Struct(":-", (c.head, c.body)))
    return t.args


@nondet("retract", 1)
def retract(m, term):
    head, body = _split_pattern(term)
    p = _pred_of_head(m, head)
    from iras.logic.engine import strip_module_head
    head = strip_module_head(head)
    if p.kind != K_DYN:
        if p.builtin or p.foreign or p.clauses:
            raise permission_error("modify", "static_procedure", p.indicator)
        return
    gen = m.db.generation
    for c in _live(m, p, gen):
        if c.erased != INFINITY:
            continue
        mark = len(m.trail)
        h, b = _clause_terms(c)
        if m.unify(head, h) and m.unify(body, b):
            _erase(m, p, c)
            yield
        m.undo_to(mark)


@det("retractall", 1)
def retractall(m, head):
    head = deref(head)
    if type(head) is Var:
        raise instantiation_error()
    if type(head) not in (Struct, str):
        raise type_error("callable", head)
    p = _modifiable(m, _pred_of_head(m, head))
    from iras.logic.engine import strip_module_head
    head = strip_module_head(head)
    gen = m.db.generation
    for c in _live(m, p, gen):
        mark = len(m.trail)
        h, _ = _clause_terms(c)
        if m.unify(head, h):
            _erase(m, p, c)
        m.undo_to(mark)
    return True


def _indicator(pi):
    pi = deref(pi)
    if type(pi) is Var:
        raise instantiation_error()
    if not (type(pi) is Struct and pi.name == "/" and len(pi.args) == 2):
        raise type_error("predicate_indicator", pi)
    name, arity = deref(pi.args[0]), deref(pi.args[1])
    if type(name) is Var or type(arity) is Var:
        raise instantiation_error()
    if type(name) is not str:
        raise type_error("atom", name)
    if type(arity) is not int:
        raise type_error("integer", arity)
    if arity < 0:
        raise domain_error("not_less_than_zero", arity)
    return name, arity


@det("abolish", 1)
def abolish(m, pi):
    from iras.logic.builtins.termops import max_arity

    name, arity = _indicator(pi)
    if arity > max_arity(m):
        raise representation_error("max_arity")
    p = m.db.lookup(name, arity)
    if p is None:
        return True
    if p.kind != K_DYN:
        if p.builtin or p.foreign or p.clauses:
            raise permission_error("modify", "static_procedure", p.indicator)
        return True
    m.db.generation += 1
    for c in p.clauses:
        if c.erased == INFINITY:
            c.erased = m.db.generation
    p.clauses = []
    p.idx = None
    p.kind = K_USER
    p.dynamic = False
    p.defined = False
    return True


@nondet("clause", 2)
def clause(m, head, body):
    head = deref(head)
    if type(head) is Var:
        raise instantiation_error()
    if type(head) not in (Struct, str):
        raise type_error("callable", head)
    b = deref(body)
    if type(b) in (int, float):
        raise type_error("callable", b)
    p = _pred_of_head(m, head)
    from iras.logic.engine import strip_module_head
    head = strip_module_head(head)
    if p.builtin or p.foreign:
        raise permission_error("access", "private_procedure", p.indicator)
    gen = m.db.generation
    for c in _live(m, p, gen) if p.kind == K_DYN else list(p.clauses):
        mark = len(m.trail)
        h, bd = _clause_terms(c)
        if m.unify(head, h) and m.unify(body, bd):
            yield
        m.undo_to(mark)


def _declare(m, spec, what: str) -> bool:
    stack = [spec]
    while stack:
        s = deref(stack.pop())
        if type(s) is Var:
            raise instantiation_error()
        if type(s) is Struct and s.name in (",", "/") and len(s.args) == 2 and s.name == ",":
            stack.append(s.args[1])
            stack.append(s.args[0])
            continue
        items = list_to_python(s)
        if items is not None and s != "[]":
            stack.extend(reversed(items))
            continue
        if s == "[]":
            continue
        if type(s) is Struct and s.name == ":" and len(s.args) == 2:
            mod, pi = deref(s.args[0]), s.args[1]
            name, arity = _indicator(pi)
            if mod not in ("user", "lists"):
                name = f"{mod}:{name}"
        else:
            name, arity = _indicator(s)
        p = m.db.get(name, arity)
        if what == "dynamic":
            if p.kind != K_DYN:
                if p.library:
                    from iras.logic.library import override
                    override(m, p)
                if p.builtin or p.foreign:
                    raise permission_error("modify", "static_procedure", p.indicator)
                from iras.logic.engine import make_dynamic
                make_dynamic(m, p)
        elif what == "discontiguous":
            p.discontiguous = True
        elif what == "multifile":
            p.multifile = True
    return True


@det("dynamic", 1)
def dynamic(m, spec):
    return _declare(m, spec, "dynamic")


@det("discontiguous", 1)
def discontiguous(m, spec):
    return _declare(m, spec, "discontiguous")


@det("multifile", 1)
def multifile(m, spec):
    return _declare(m, spec, "multifile")


@nondet("current_predicate", 1)
def current_predicate(m, pi):
    pi = deref(pi)
    if type(pi) is Struct and pi.name == ":" and len(pi.args) == 2:
        pi = deref(pi.args[1])
    if not (type(pi) is Var or (type(pi) is Struct and pi.name == "/" and len(pi.args) == 2)):
        raise type_error("predicate_indicator", pi)
    if type(pi) is Struct:
        name, arity = deref(pi.args[0]), deref(pi.args[1])
        if type(name) is not Var and type(name) is not str:
            raise type_error("predicate_indicator", pi)
        if type(name) is str and type(arity) is int:
            p = m.db.lookup(name, arity)
            if p is not None and _visible(p):
                yield
            return
    for p in list(m.db.preds.values()):
        if _visible(p):
            mark = len(m.trail)
            if m.unify(pi, Struct("/", (p.name, p.arity))):
                yield
            m.undo_to(mark)


def _visible(p) -> bool:
    if p.builtin:
        return False
    if p.kind == K_DYN:
        return True
    return bool(p.clauses) or p.foreign


def _properties(m, p) -> list:
    props = []
    if not p.builtin and (p.foreign or p.clauses or p.kind == K_DYN or p.defined):
        props.append("defined")  # built-ins list built_in and static only (the INRIA case)
    if p.kind == K_DYN:
        props.append("dynamic")
        n = len(_live(m, p, m.db.generation))
    else:
        n = len(p.clauses)
        if not p.builtin and not p.foreign:
            props.append("static")
    if p.builtin:
        props.append("built_in")
        props.append("static")
    if p.foreign:
        props.append("foreign")
    if p.discontiguous:
        props.append("discontiguous")
    if not p.builtin:
        props.append(Struct("number_of_clauses", (n,)))
    return props


@nondet("predicate_property", 2)
def predicate_property(m, head, prop):
    head = deref(head)
    if type(head) is Struct and head.name == ":" and len(head.args) == 2:
        head = deref(head.args[1])
    if type(head) is Var:
        preds = [p for p in list(m.db.preds.values())
                 if p.builtin or p.foreign or p.clauses or p.kind == K_DYN]
    else:
        if type(head) not in (Struct, str):
            # the INRIA extra/database case expects this formal term (SWI simply fails)
            raise type_error("predicate_indicator", head)
        name = head.name if type(head) is Struct else head
        n = len(head.args) if type(head) is Struct else 0
        p = m.db.lookup(name, n)
        preds = [p] if p is not None and (p.builtin or p.foreign or p.clauses
                                          or p.kind == K_DYN or p.defined) else []
    for p in preds:
        h = p.name if p.arity == 0 else Struct(p.name, tuple(Var() for _ in range(p.arity)))
        for pr in _properties(m, p):
            mark = len(m.trail)
            if m.unify(head, h) and m.unify(prop, pr):
                yield
            m.undo_to(mark)


@nondet("current_functor", 2)
def current_functor(m, name, arity):
    """current_functor(?Name, ?Arity) (SWI): Name/Arity is a functor the engine knows, that is
    the name and arity of a predicate in the database (defined, built-in, dynamic or called);
    a bound atom with arity 0 is known."""
    n, a = deref(name), deref(arity)
    if type(n) is not Var and type(n) is not str:
        raise type_error("atom", n)
    if type(a) is not Var and type(a) is not int:
        raise type_error("integer", a)
    if type(n) is str and type(a) is int:
        if a == 0 or m.db.lookup(n, a) is not None:
            yield
        return
    keys = sorted(k for k in list(m.db.preds) if not k[0].startswith("$")
                  and (type(n) is Var or k[0] == n) and (type(a) is Var or k[1] == a))
    for k in keys:
        mark = len(m.trail)
        if m.unify(name, k[0]) and m.unify(arity, k[1]):
            yield
        m.undo_to(mark)


# -- flags -------------------------------------------------------------------------------------

READ_ONLY_FLAGS = {"bounded", "max_integer", "min_integer", "max_arity",
                   "integer_rounding_function"}
FLAG_VALUES = {"double_quotes": {"codes", "chars", "atom", "string"},
               "unknown": {"error", "fail", "warning"}, "occurs_check": {"false", "true", "error"},
               "debug": {"true", "false"}, "last_call_optimisation": {"true", "false"}}


@nondet("current_prolog_flag", 2)
def current_prolog_flag(m, flag, value):
    f = deref(flag)
    if type(f) is not Var and type(f) is not str:
        raise type_error("atom", f)
    if type(f) is str and f not in m.flags:
        raise domain_error("prolog_flag", f)  # ISO 8.17.2.3 c
    for k, v in list(m.flags.items()):
        mark = len(m.trail)
        if m.unify(flag, k) and m.unify(value, v):
            yield
        m.undo_to(mark)


@det("set_prolog_flag", 2)
def set_prolog_flag(m, flag, value):
    f, v = deref(flag), deref(value)
    if type(f) is Var or type(v) is Var:
        raise instantiation_error()
    if type(f) is not str:
        raise type_error("atom", f)
    if f not in m.flags:
        raise domain_error("prolog_flag", f)
    if f in READ_ONLY_FLAGS:
        raise permission_error("modify", "flag", f)
    allowed = FLAG_VALUES.get(f)
    if allowed is not None and v not in allowed:
        raise domain_error("flag_value", Struct("+", (f, v)))
    if f == "stack_limit":  # bytes; 0 lifts the limit (the check is in Machine._refill)
        if type(v) is not int:
            raise type_error("integer", v)
        if v < 0:
            raise domain_error("flag_value", Struct("+", (f, v)))
    m.flags[f] = v
    if f == "occurs_check":  # unification and clause heads honour it (occurs.py)
        from iras.logic.occurs import set_occurs_check
        set_occurs_check(m, v)
    return True


# -- global variables ------------------------------------------------------------------------


def _key(k):
    k = deref(k)
    if type(k) is Var:
        raise instantiation_error()
    if type(k) is not str:
        raise type_error("atom", k)
    return k


@det("nb_setval", 2)
def nb_setval(m, key, value):
    from iras.logic.control import copy_term
    m.globals[_key(key)] = copy_term(value)
    return True


@det("b_setval", 2)
def b_setval(m, key, value):
    k = _key(key)
    had = k in m.globals
    old = m.globals.get(k)
    m.globals[k] = value

    def undo():
        if had:
            m.globals[k] = old
        else:
            m.globals.pop(k, None)

    m.trail_undo(undo)
    return True


@det("nb_getval", 2)
def nb_getval(m, key, value):
    k = _key(key)
    if k not in m.globals:
        raise existence_error("variable", k)
    return m.unify(value, m.globals[k])


@det("b_getval", 2)
def b_getval(m, key, value):
    return nb_getval(m, key, value)


# -- system ------------------------------------------------------------------------------------


@det("halt", 0)
def halt0(m):
    raise PrologHalt(0)


@det("halt", 1)
def halt1(m, code):
    c = deref(code)
    if type(c) is Var:
        raise instantiation_error()
    if type(c) is not int:
        raise type_error("integer", c)
    raise PrologHalt(c)


_T0 = time.monotonic()


@det("statistics", 2)
def statistics(m, key, value):
    k = deref(key)
    if k == "inferences":
        return m.unify(value, m.inference_count())
    if k in ("runtime", "cputime", "process_cputime"):
        ms = int(time.process_time() * 1000)
        if k == "cputime":
            return m.unify(value, time.process_time())
        return m.unify(value, mklist([ms, 0]))
    if k in ("walltime", "real_time"):
        ms = int((time.monotonic() - _T0) * 1000)
        return m.unify(value, mklist([ms, 0]))
    raise domain_error("statistics_key", k)


@det("consult", 1)
def consult(m, path):
    p = deref(path)
    items = list_to_python(p)
    paths = items if items is not None else [p]
    for x in paths:
        x = deref(x)
        if type(x) is Var:
            raise instantiation_error()
        name = x if type(x) is str else getattr(x, "value", None)
        if name is None:
            raise type_error("atom", x)
        import os
        if not os.path.exists(name) and os.path.exists(name + ".pl"):
            name = name + ".pl"
        if not os.path.exists(name):
            raise existence_error("source_sink", x)
        m.engine.consult(name)
    return True


@det("ensure_loaded", 1)
def ensure_loaded(m, path):
    return True


@det("garbage_collect", 0)
def garbage_collect(m):
    return True


@det("$clause_count", 2)
def clause_count(m, pi, n):
    name, arity = _indicator(pi)
    p = m.db.lookup(name, arity)
    if p is None:
        return m.unify(n, 0)
    return m.unify(n, len(_live(m, p, m.db.generation)) if p.kind == K_DYN else len(p.clauses))


__all__ = ["Clause"]
