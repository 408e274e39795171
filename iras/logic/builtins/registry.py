"""The registry of built-in predicates: explicit dicts keyed by (name, arity).

Protocol (fixed; the machine, the built-ins and foreign predicates all follow it):

    @det("atom_length", 2)
    def atom_length(m, atom, length):      # m: the running Machine; args raw (deref them)
        ...
        return m.unify(length, n)          # True succeeds, False fails

    @nondet("between", 3)
    def between(m, lo, hi, x):             # a generator: every `yield` is one solution;
        for i in range(lo, hi + 1):        # before resuming it the machine undoes all
            if m.unify(x, i):              # bindings made since the call
                yield

Errors: raise iras.logic.errors.type_error(...) etc. The machine fills in the context.
`control` marks constructs the machine implements itself (call/N, catch/3, findall/3...): they
are listed here only so that checkers know the name exists.
"""

from __future__ import annotations

from collections.abc import Callable

DET: dict[tuple[str, int], Callable] = {}
NONDET: dict[tuple[str, int], Callable] = {}
CONTROL: set[tuple[str, int]] = set()


def det(name: str, arity: int):
    """Register a deterministic built-in."""

    def deco(fn):
        DET[(name, arity)] = fn
        return fn

    return deco


def nondet(name: str, arity: int):
    """Register a nondeterministic built-in (a generator function)."""

    def deco(fn):
        NONDET[(name, arity)] = fn
        return fn

    return deco


def is_builtin(name: str, arity: int) -> bool:
    key = (name, arity)
    return key in DET or key in NONDET or key in CONTROL


# ---- limits inside long built-ins ----------------------------------------------------------
# The solve loop checks the limits every CHECK_EVERY inferences; a built-in that works long
# on one call (building or walking a huge list, a huge power) charges its work here, so the
# timeout, the inference limit, the stack_limit and Ctrl-C reach inside it too.

ACTIVE: list = [None]  # the machine running a query now (Engine._solve sets it), for long
                       # computations that are not handed `m` (big-integer arithmetic)


def charge(m, steps: int) -> None:
    """Count `steps` units of a built-in's work as inferences; check the limits once the work
    charged since the last check reaches CHECK_EVERY."""
    if m is None or not hasattr(m, "deadline"):
        return
    m.inferences += steps
    work = m.__dict__.get("_work", 0) + steps
    if work < CHECK_EVERY:
        m._work = work
        return
    m._work = 0
    check_limits(m)


def check_limits(m) -> None:
    """Raise what the solve loop would at this point: KeyboardInterrupt after Ctrl-C,
    resource_error(time_limit | inferences) (not catchable), resource_error(memory)."""
    import time

    from iras.logic.errors import PrologError
    from iras.logic.machine import LimitExceeded, _over_after_gc, _resource, memory_used

    if m.interrupted:
        m.interrupted = False
        raise KeyboardInterrupt
    if m.deadline is not None and time.monotonic() > m.deadline:
        raise LimitExceeded(_resource("time_limit"))
    if m.limit_inferences is not None and m.inference_count() >= m.limit_inferences:
        raise LimitExceeded(_resource("inferences"))
    base = m.mem_base
    limit = m.flags.get("stack_limit")
    if base is not None and type(limit) is int and limit > 0 and \
            memory_used(m, base) > limit and _over_after_gc(m, base, limit):
        raise PrologError(_resource("memory"))


CHECK_EVERY = 4096


def mklist_charged(m, items, tail="[]"):
    """Build the Prolog list of `items` (a sequence) ending in `tail`, charging the work."""
    from iras.logic.terms import Struct

    out = tail
    i = len(items)
    paused = _pause_gc()  # cells made from the end cannot form a cycle (text_cells.py)
    try:
        while i > 0:
            j = max(0, i - CHECK_EVERY)
            for x in reversed(items[j:i]):
                out = Struct(".", (x, out))
            try:
                charge(m, i - j)
            except BaseException:
                drop_later(m, out)
                raise
            i = j
    finally:
        _resume_gc(paused)
    return out


def _pause_gc() -> bool:
    import gc

    if gc.isenabled():
        gc.disable()
        return True
    return False


def _resume_gc(paused: bool) -> None:
    if paused:
        import gc

        gc.enable()


def var_list_charged(m, n: int, tail="[]"):
    """Build a list of `n` fresh variables ending in `tail`, charging the work."""
    from iras.logic.terms import Struct, Var

    out = tail
    paused = _pause_gc()
    try:
        while n > 0:
            k = min(n, CHECK_EVERY)
            for _ in range(k):
                out = Struct(".", (Var(), out))
            try:
                charge(m, k)
            except BaseException:
                drop_later(m, out)
                raise
            n -= k
    finally:
        _resume_gc(paused)
    return out


def drop_later(m, term) -> None:
    """Keep a half-built term of a stopped built-in until the next query starts (Engine._solve
    frees it there, before its clock starts): freeing millions of cells takes a tenth of the
    time that built them, and a stopped goal must return on time."""
    if m is not None and hasattr(m, "__dict__"):
        m.__dict__.setdefault("dropped", []).append(term)
        import gc

        # the cells were made with the collector paused: frozen, the first collection after it
        # resumes does not walk millions of young cells inside the stopped call (0.2-0.5 s for
        # numlist(1, 5000000, _)); the next query unfreezes them as it frees them
        gc.freeze()
        m.__dict__["frozen"] = True
