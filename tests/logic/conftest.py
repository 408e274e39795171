"""Shared fixtures of the logic tests: a fresh engine and small query helpers."""

from __future__ import annotations

import pytest


@pytest.fixture
def engine():
    from iras.logic import Engine

    return Engine()


def texts(e, goal: str, var: str) -> list[str]:
    """Return the values of `var` over all solutions of `goal`, written with writeq."""
    from iras.logic.engine import resolve_fresh  # noqa: F401  (engine must import)
    from iras.logic.writer import term_to_text

    return [term_to_text(sol[var], quoted=True) for sol in e.query_terms(goal)]


def error_of(e, goal: str) -> str | None:
    """Return the formal part of the error `goal` throws (writeq text), or None."""
    from iras.logic import PrologError
    from iras.logic.terms import Struct, deref
    from iras.logic.writer import term_to_text

    try:
        e.once(goal)
    except PrologError as ex:
        t = deref(ex.term)
        if type(t) is Struct and t.name == "error":
            return term_to_text(t.args[0], quoted=True)
        return term_to_text(t, quoted=True)
    return None


@pytest.fixture(name="texts")
def texts_fixture():
    return texts


@pytest.fixture(name="error_of")
def error_of_fixture():
    return error_of
