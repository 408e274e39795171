"""Foreign predicates: Python functions and generators registered as Prolog predicates.

Convention (Engine.register(name, arity, fn, nondet=False, raw=False)):
  - fn receives the arguments converted to Python: int, float, str for atoms, list for
    proper lists (elements converted the same way), the wrapped object of a Blob, the Var
    object when unbound, the term object otherwise (Struct, PString, partial lists);
  - a deterministic fn returns True (succeed), False or None (fail), or any other value,
    which is converted back and unified with the LAST argument: list/tuple -> Prolog list,
    str -> atom, int/float -> number, a term as itself, any other object -> Blob;
  - a nondeterministic fn (nondet=True) is a generator yielding such results, one per
    solution (True: succeed as is; False/None: skip);
  - raw=True: fn(m, *args) gets the machine and the raw terms, exactly like a built-in
    (iras.logic.builtins.registry): det returns a bool, nondet is a generator.
  - batch=fn_many, batch_arg=i (optional, det only): the same predicate over a whole label set
    for argument i: fn_many(labels, *others) gets the list of labels (Python values) and the
    other arguments converted as above, in order without argument i, and returns one bool per
    label. Engine.filter_labels(goal, var, labels) uses it when the goal calls this predicate
    with `var` in argument i (see batch_form); the scalar fn stays the predicate's meaning.
A Python exception inside fn becomes the catchable Prolog error
error(foreign_error(Name/Arity, 'ExcType: message'), context(Name/Arity, _)); a PrologError
raised by fn is thrown as its term.
"""

from __future__ import annotations

from collections.abc import Callable

from iras.logic.cyclic import ensure_acyclic
from iras.logic.database import K_DET, K_NONDET
from iras.logic.terms import Blob, PString, Struct, Var, deref, list_to_python
from iras.logic.unify import rename

NIL = "[]"


def python_from_term(t, mapping: dict | None = None):
    """Convert a term to a Python value (see the module docstring); iterative."""
    if mapping is None:
        mapping = {}
    t = deref(t)
    tt = type(t)
    if tt is str:
        return [] if t == NIL else t
    if tt is int or tt is float:
        return t
    if tt is Blob:
        return t.obj
    if tt is Var:
        return rename(t, mapping)
    if tt is not Struct:
        return t
    ensure_acyclic(t)  # CyclicTermError: the conversion of X = f(X) would never end
    elems = list_to_python(t) if t.name == "." and len(t.args) == 2 else None
    if elems is None:
        return rename(t, mapping)
    root: list = []
    stack = [(elems, root)]
    while stack:
        elems, out = stack.pop()
        for e in elems:
            e = deref(e)
            te = type(e)
            if te is str:
                out.append([] if e == NIL else e)
            elif te is int or te is float:
                out.append(e)
            elif te is Blob:
                out.append(e.obj)
            elif te is Struct and e.name == "." and len(e.args) == 2:
                sub_elems = list_to_python(e)
                if sub_elems is None:
                    out.append(rename(e, mapping))
                else:
                    sub: list = []
                    out.append(sub)
                    stack.append((sub_elems, sub))
            elif te is Var or te is Struct:
                out.append(rename(e, mapping))
            else:
                out.append(e)
    return root


def term_from_python(v):
    """Convert a Python value to a term (see the module docstring); iterative over lists."""
    tv = type(v)
    if tv is bool:
        return "true" if v else "false"
    if tv is int or tv is float or tv is str:
        return v
    if tv is Var or tv is Struct or tv is PString or tv is Blob:
        return v
    if tv is list or tv is tuple:
        items = [term_from_python(x) for x in v]
        out = NIL
        for x in reversed(items):
            out = Struct(".", (x, out))
        return out
    return Blob(v)


def _wrap_det(name: str, arity: int, fn: Callable):
    def det(m, *args):
        r = fn(*[python_from_term(a) for a in args])
        if r is True:
            return True
        if r is False or r is None:
            return False
        if arity == 0:
            return True
        return m.unify(args[-1], term_from_python(r))
    det.__name__ = f"foreign_{name}_{arity}"
    return det


def _wrap_nondet(name: str, arity: int, fn: Callable):
    def nondet(m, *args):
        for r in fn(*[python_from_term(a) for a in args]):
            if r is True or (arity == 0 and r is not False and r is not None):
                yield
            elif r is False or r is None:
                continue
            elif m.unify(args[-1], term_from_python(r)):
                yield
    nondet.__name__ = f"foreign_{name}_{arity}"
    return nondet


def register(m, name: str, arity: int, fn: Callable, nondet: bool = False,
             raw: bool = False, batch: Callable | None = None,
             batch_arg: int | None = None) -> None:
    """Make fn the predicate name/arity in machine m's database (replacing a previous one)."""
    if batch is not None and (nondet or batch_arg is None or not 0 <= batch_arg < arity):
        raise ValueError(f"{name}/{arity}: a batch form needs a deterministic predicate and "
                         f"batch_arg in 0..{arity - 1}")
    p = m.db.get(name, arity)
    if raw:
        body = fn
    elif nondet:
        body = _wrap_nondet(name, arity, fn)
    else:
        body = _wrap_det(name, arity, fn)
    p.kind = K_NONDET if nondet else K_DET
    p.fn = body
    p.foreign = True
    p.defined = True
    p.clauses = []
    p.idx = None
    forms = _batch_forms(m)
    forms.pop((name, arity), None)
    if batch is not None:
        forms[(name, arity)] = (body, batch, batch_arg)


def _batch_forms(m) -> dict:
    forms = getattr(m, "foreign_batch", None)
    if forms is None:
        forms = m.foreign_batch = {}
    return forms


def batch_form(m, name: str, arity: int) -> tuple[Callable, int] | None:
    """Return (fn_many, batch_arg) of name/arity, or None: none was registered, or the
    predicate was redefined since (clauses consulted over it, another register)."""
    entry = _batch_forms(m).get((name, arity))
    if entry is None:
        return None
    body, fn_many, i = entry
    p = m.db.lookup(name, arity)
    if p is None or p.fn is not body or not p.foreign:
        return None
    return fn_many, i
