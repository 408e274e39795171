"""Print terms for messages, with an action's own variable names."""

from __future__ import annotations

from iras.logic.terms import Struct, Term, deref


def show(t: Term, varnames: dict | None = None) -> str:
    """Return `t` as writeq prints it, naming variables as in the source when known."""
    try:
        from iras.logic.writer import term_to_text

        return term_to_text(t, quoted=True, var_names=varnames or None)
    except Exception:  # the writer is not there (or failed): a plain rendering
        t = deref(t)
        if type(t) is Struct:
            return f"{t.name}({', '.join(show(a, varnames) for a in t.args)})"
        return str(t)


def key_of(t: Term) -> tuple[str, int] | None:
    """Return (name, arity) of a callable term, None otherwise."""
    t = deref(t)
    if type(t) is Struct:
        return (t.name, len(t.args))
    if type(t) is str:
        return (t, 0)
    return None
