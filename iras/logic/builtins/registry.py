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

from typing import Callable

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
