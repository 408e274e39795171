"""Term construction and inspection: functor/3, arg/3, =../2, copy_term/2, unification (ISO 8.2, 8.5)."""

from __future__ import annotations

from iras.logic.builtins.registry import det, nondet
from iras.logic.builtins.typecheck import list_skeleton
from iras.logic.cyclic import is_acyclic
from iras.logic.errors import (
    PrologError,
    domain_error,
    instantiation_error,
    representation_error,
    type_error,
)
from iras.logic.terms import NIL, WALK_CHECK, Struct, Var, deref, map_vars, mklist, term_vars

DEFAULT_MAX_ARITY = 1_000_000  # the max_arity flag (ISO: an integer); functor/3, =../2, abolish/1 check it


def max_arity(m) -> int:
    flags = getattr(m, "flags", None) or {}
    v = flags.get("max_arity")
    return v if type(v) is int else DEFAULT_MAX_ARITY


# ---- unification -------------------------------------------------------------------------

@det("=", 2)
def unify(m, a, b):
    return m.unify(a, b)


@det("\\=", 2)
def not_unify(m, a, b):
    return not unifiable_probe(m, a, b)


def flag_occurs(m) -> bool | str:
    """The occurs_check flag as simple_unify takes it: False, True or "error"."""
    mode = (getattr(m, "flags", None) or {}).get("occurs_check", "false")
    return False if mode == "false" else (mode if mode == "error" else True)


def unifiable_probe(m, a, b) -> bool:
    """True when `a` and `b` unify (as the occurs_check flag says); no bindings are left."""
    bindings = simple_unify(a, b, occurs_check=flag_occurs(m))
    return bindings is not None


def simple_unify(a, b, occurs_check: bool | str):
    """Unify on a scratch copy of the bindings: return [(Var, value)] or None (no side effects).

    Variables are bound temporarily and restored before returning; attributed variables are
    treated as plain variables (the caller binds through the machine to wake them). With
    occurs_check True a variable is never bound to a term containing it (the result is None);
    with "error" that raises occurs_check(V, T), as the flag's value `error` says.
    """
    bound: list[Var] = []
    out: list = []
    stack = [(a, b)]
    ok = True
    budget = WALK_CHECK
    pairs: set | None = None  # past WALK_CHECK pairs: each pair of nodes once (cyclic terms)
    try:
        while stack:
            x, y = stack.pop()
            x = deref(x)
            y = deref(y)
            if x is y:
                continue
            if type(x) is Struct and type(y) is Struct:
                if pairs is None:
                    budget -= 1
                    if budget < 0:
                        pairs = set()
                else:
                    key = (id(x), id(y))
                    if key in pairs:
                        continue
                    pairs.add(key)
            tx, ty = type(x), type(y)
            if tx is Var:
                if ty is Var and y.serial > x.serial:
                    x, y = y, x
                if occurs_check and ty is Struct and occurs_in(x, y):
                    if occurs_check == "error":
                        raise _occurs_error(x, y)
                    ok = False
                    break
                x.ref = y
                bound.append(x)
                out.append((x, y))
                continue
            if ty is Var:
                if occurs_check and tx is Struct and occurs_in(y, x):
                    if occurs_check == "error":
                        raise _occurs_error(y, x)
                    ok = False
                    break
                y.ref = x
                bound.append(y)
                out.append((y, x))
                continue
            if tx is not ty:
                ok = False
                break
            if tx is Struct:
                if x.name != y.name or len(x.args) != len(y.args):
                    ok = False
                    break
                stack.extend(zip(x.args, y.args))
            elif x != y:
                ok = False
                break
    finally:
        for v in bound:
            v.ref = None
    return out if ok else None


def _occurs_error(v: Var, t) -> PrologError:
    from iras.logic.control import copy_term

    # copied now: the scratch bindings are undone before the ball is thrown
    return PrologError(copy_term(Struct("error", (Struct("occurs_check", (v, t)), Var()))))


def occurs_in(v: Var, t) -> bool:
    """True when the unbound variable `v` occurs in `t` (past WALK_CHECK nodes, each node is
    expanded once: a cyclic `t` ends)."""
    stack = [t]
    budget = WALK_CHECK
    done: set[int] | None = None
    while stack:
        x = deref(stack.pop())
        if x is v:
            return True
        if type(x) is Struct:
            if done is None:
                budget -= 1
                if budget < 0:
                    done = set()
            elif id(x) in done:
                continue
            else:
                done.add(id(x))
            stack.extend(x.args)
    return False


@det("unify_with_occurs_check", 2)
def unify_with_occurs_check(m, a, b):
    bindings = simple_unify(a, b, occurs_check=True)
    if bindings is None:
        return False
    for v, val in bindings:
        if not m.unify(v, val):
            return False
    return True


@det("unifiable", 3)
def unifiable(m, a, b, unifier):
    bindings = simple_unify(a, b, occurs_check=flag_occurs(m))
    if bindings is None:
        return False
    return m.unify(unifier, mklist(Struct("=", (v, val)) for v, val in reversed(bindings)))


@det("?=", 2)
def can_compare(m, a, b):
    from iras.logic.builtins.order import compare_terms

    if compare_terms(a, b) == 0:
        return True
    return simple_unify(a, b, occurs_check=flag_occurs(m)) is None


# ---- functor/3, arg/3, =.. ---------------------------------------------------------------

def _bind_fast(m, v, x) -> bool:
    """Unify a raw argument with an atomic x: bind a plain unbound variable at once."""
    try:
        vb = m.vb
    except AttributeError:  # a test's stand-in machine
        return m.unify(v, x)
    w: Var  # typed (termops.pxd): compiled, the fields are read from the C struct
    while type(v) is Var:
        w = v
        r = w.ref
        if r is None:
            if w.attrs is None:
                w.ref = x
                if w.serial < vb:
                    m.trail.append(w)
                return True
            break
        v = r
    return m.unify(v, x)


@det("functor", 3)
def functor(m, t, name, arity):
    s: Struct
    t = deref(t)
    if type(t) is Struct:  # the common case first (boyer: 76,000 calls)
        s = t
        return _bind_fast(m, name, s.name) and _bind_fast(m, arity, len(s.args))
    if type(t) is Var:
        n = deref(name)
        a = deref(arity)
        if type(n) is Var or type(a) is Var:
            raise instantiation_error()
        if type(a) is not int:
            raise type_error("integer", a)
        if a < 0:
            raise domain_error("not_less_than_zero", a)
        if a == 0:
            if type(n) is Struct:
                raise type_error("atomic", n)
            return m.unify(t, n)
        if type(n) is Struct:
            raise type_error("atomic", n)
        if type(n) is not str:
            raise type_error("atom", n)
        if a > 1000 and a > max_arity(m):  # the flag is read-only, at least 1,000,000
            raise representation_error("max_arity")
        s = Struct(n, tuple([Var() for _ in range(a)]))
        if t.attrs is None and hasattr(m, "vb"):  # a plain variable: bind it at once
            t.ref = s
            if t.serial < m.vb:
                m.trail.append(t)
            return True
        return m.unify(t, s)
    return m.unify(name, t) and m.unify(arity, 0)


def public_context(name: str, arity: int):
    """Decorate a '$'-helper so its errors carry context(Name/Arity, _) of the public predicate."""
    import functools
    import inspect

    def fix(e: PrologError) -> PrologError:
        t = e.term
        if type(t) is Struct and t.name == "error" and len(t.args) == 2 and type(
                deref(t.args[1])) is Var:
            e.term = Struct("error", (t.args[0], Struct("context", (
                Struct("/", (name, arity)), Var()))))
        return e

    def deco(fn):
        if inspect.isgeneratorfunction(fn):
            @functools.wraps(fn)
            def gen(*args):
                try:
                    yield from fn(*args)
                except PrologError as e:
                    raise fix(e) from None
            return gen

        @functools.wraps(fn)
        def det_fn(*args):
            try:
                return fn(*args)
            except PrologError as e:
                raise fix(e) from None
        return det_fn

    return deco


# arg/3, length/2 and atom_concat/3 are defined in lib/builtins.pl: a deterministic mode goes
# to a @det built-in (no choicepoint is left behind), the enumerating mode to a @nondet one.

@det("$arg", 3)
@public_context("arg", 3)
def arg_det(m, n, t, a):
    """arg/3 with N bound (or wrong): deterministic."""
    n = deref(n)
    t = deref(t)
    if type(n) is Var or type(t) is Var:
        raise instantiation_error()
    if type(t) is not Struct:
        raise type_error("compound", t)
    if type(n) is not int:
        raise type_error("integer", n)
    if n < 0:
        raise domain_error("not_less_than_zero", n)
    return 1 <= n <= len(t.args) and m.unify(a, t.args[n - 1])


@nondet("$arg_enum", 3)
@public_context("arg", 3)
def arg(m, n, t, a):
    """arg/3 with N unbound: enumerate the arguments (as SWI does)."""
    n = deref(n)
    t = deref(t)
    if type(t) is Var:
        raise instantiation_error()
    if type(t) is not Struct:
        raise type_error("compound", t)
    if type(n) is not Var:
        if arg_det(m, n, t, a):
            yield
        return
    args = t.args
    for i in range(len(args)):
        if try_unify(m, Struct("-", (n, a)), Struct("-", (i + 1, args[i]))):
            yield


def try_unify(m, x, y) -> bool:
    """Unify through the machine only when a side-effect-free probe says it will succeed.

    Nondeterministic built-ins use it so that a failed attempt leaves no partial bindings
    behind (the machine undoes bindings only between yielded solutions).
    """
    if simple_unify(x, y, occurs_check=flag_occurs(m)) is None:
        return False
    return m.unify(x, y)


@det("=..", 2)
def univ(m, t, lst):
    t = deref(t)
    if type(t) is Struct:
        return m.unify(lst, Struct(".", (t.name, mklist(t.args))))
    if type(t) is not Var:
        items, tail = list_skeleton(lst)
        if type(tail) is not Var and tail != NIL:
            raise type_error("list", deref(lst))
        return m.unify(lst, Struct(".", (t, NIL)))
    items, tail = list_skeleton(lst)
    if type(tail) is Var:
        raise instantiation_error()
    if tail != NIL or type(tail) is not str:
        raise type_error("list", deref(lst))
    if not items:
        raise domain_error("non_empty_list", NIL)
    head = deref(items[0])
    if type(head) is Var:
        raise instantiation_error()
    if len(items) == 1:
        if type(head) is Struct:
            raise type_error("atomic", head)
        return m.unify(t, head)
    if type(head) is Struct:
        raise type_error("atomic", head)
    if type(head) is not str:
        raise type_error("atom", head)
    if len(items) - 1 > max_arity(m):
        raise representation_error("max_arity")
    return m.unify(t, Struct(head, tuple(items[1:])))


# ---- copying and variables ---------------------------------------------------------------

def copy_term(t, attrs: bool = True, mapping: dict | None = None):
    """Return a copy of `t` with fresh variables (iterative); attributes copied when `attrs`."""
    t = deref(t)
    if type(t) is not Struct and type(t) is not Var:
        return t
    mapping = {} if mapping is None else mapping
    pending: list[tuple[Var, Var]] = []
    try:
        result = _copy(t, mapping, pending, attrs, 0)
    except (RecursionError, _CyclicList):  # near a lowered recursion limit, or a cyclic list:
        # the iterative copier only (map_vars keeps the cycles of a cyclic term)
        mapping.clear()
        pending.clear()
        result = _rebuild(t, mapping, pending, attrs)
    while pending:  # attribute values may mention further variables
        old, new = pending.pop()
        new.attrs = {k: _rebuild(v, mapping, pending, attrs) for k, v in old.attrs.items()}
    return result


def _fresh(v: Var, mapping: dict, pending: list, attrs: bool) -> Var:
    nv = mapping.get(id(v))
    if nv is None:
        nv = Var()
        mapping[id(v)] = nv
        if attrs and v.attrs:
            pending.append((v, nv))
    return nv


class _CyclicList(Exception):
    """The fast copier met a cyclic list spine: copy_term starts over with map_vars."""


_FAST_DEPTH = 40  # bounded recursion for speed; deeper subterms go to the iterative copier


def _copy(t, mapping, pending, attrs, depth):
    """Copy with recursion bounded by _FAST_DEPTH; list spines are walked in a loop."""
    t = deref(t)
    tt = type(t)
    if tt is Var:
        nv = mapping.get(id(t))
        return nv if nv is not None else _fresh(t, mapping, pending, attrs)
    if tt is not Struct:
        return t
    if depth > _FAST_DEPTH:
        return _rebuild(t, mapping, pending, attrs)
    d = depth + 1
    args = t.args
    if t.name == "." and len(args) == 2:
        heads = []
        while True:
            heads.append(_copy(args[0], mapping, pending, attrs, d))
            if len(heads) == WALK_CHECK and not is_acyclic(t):
                raise _CyclicList
            nxt = deref(args[1])
            if type(nxt) is Struct and nxt.name == "." and len(nxt.args) == 2:
                args = nxt.args
                continue
            out = _copy(nxt, mapping, pending, attrs, d)
            break
        for h in reversed(heads):
            out = Struct(".", (h, out))
        return out
    return Struct(t.name, tuple([_copy(a, mapping, pending, attrs, d) for a in args]))


def _rebuild(t, mapping, pending, attrs):
    return map_vars(t, lambda x: _fresh(x, mapping, pending, attrs))


@det("copy_term", 2)
def copy_term_2(m, t, c):
    return m.unify(c, copy_term(t))


@det("copy_term_nat", 2)
def copy_term_nat(m, t, c):
    return m.unify(c, copy_term(t, attrs=False))


def term_variables(t) -> list[Var]:
    """The distinct unbound variables of `t`, depth-first, left to right (cycle-safe)."""
    return term_vars(t)


@det("term_variables", 2)
def term_variables_2(m, t, vs):
    return m.unify(vs, mklist(term_variables(t)))


@det("term_variables", 3)
def term_variables_3(m, t, vs, tail):
    return m.unify(vs, mklist(term_variables(t), tail))


@det("numbervars", 3)
def numbervars(m, t, start, end):
    n = deref(start)
    if type(n) is Var:
        raise instantiation_error()
    if type(n) is not int:
        raise type_error("integer", n)
    for v in term_variables(t):
        if not m.unify(v, Struct("$VAR", (n,))):
            return False
        n += 1
    return m.unify(end, n)


@det("setarg", 3)
def setarg(m, n, t, value):
    n, t = _check_setarg(n, t)
    if not 1 <= n <= len(t.args):
        return False
    old = t.args
    t.args = old[: n - 1] + (deref(value),) + old[n:]
    m.trail_undo(lambda: setattr(t, "args", old))
    return True


@det("nb_setarg", 3)
def nb_setarg(m, n, t, value):
    n, t = _check_setarg(n, t)
    if not 1 <= n <= len(t.args):
        return False
    t.args = t.args[: n - 1] + (copy_term(value),) + t.args[n:]
    return True


def _check_setarg(n, t):
    n, t = deref(n), deref(t)
    if type(n) is Var or type(t) is Var:
        raise instantiation_error()
    if type(n) is not int:
        raise type_error("integer", n)
    if type(t) is not Struct:
        raise type_error("compound", t)
    return n, t
