"""Errors of the logic engine, in the ISO vocabulary.

Built-ins raise `PrologError(type_error('integer', X))` and friends; the machine turns an
uncaught one into a Python `PrologError` for the embedding program, whose `.term` is the thrown
term and whose message is that term as writeq prints it.
"""

from __future__ import annotations

from iras.errors import IrasError
from iras.logic.terms import Struct, Term, Var


class PrologError(IrasError):
    """A thrown Prolog term (usually error(Formal, Context))."""

    def __init__(self, term: Term, message: str | None = None):
        self.term = term
        super().__init__(message if message is not None else _describe(term))

    def __str__(self) -> str:
        try:
            from iras.logic.writer import term_to_text  # late: the writer is optional here

            return term_to_text(self.term, quoted=True)
        except Exception:
            return self.message


class PrologSyntaxError(PrologError):
    """A syntax error while reading Prolog text; located like every iras file error."""

    def __init__(self, message: str, path: str | None = None, line: int | None = None,
                 column: int | None = None, source_line: str | None = None):
        term = Struct("error", (Struct("syntax_error", (message,)), Var()))
        PrologError.__init__(self, term, message)
        self.path, self.line, self.column, self.source_line = path, line, column, source_line

    def __str__(self) -> str:
        return self.located()


def _describe(term: Term) -> str:
    """Return a bounded text of the term (never recursing on its depth)."""
    try:
        from iras.logic.writer import term_to_text  # late: the writer is optional here

        return term_to_text(term, quoted=True, max_depth=12)
    except Exception:
        from iras.logic.terms import Struct as _S, deref

        t = deref(term)
        if type(t) is _S:
            return f"{t.name}/{len(t.args)}(...)"
        return repr(t)


def err(formal: Term, context: Term | None = None) -> PrologError:
    """Return PrologError(error(Formal, Context)); an unbound context when none is given."""
    return PrologError(Struct("error", (formal, Var() if context is None else context)))


def instantiation_error() -> PrologError:
    return err("instantiation_error")


def uninstantiation_error(culprit: Term) -> PrologError:
    return err(Struct("uninstantiation_error", (culprit,)))


def type_error(kind: str, culprit: Term) -> PrologError:
    return err(Struct("type_error", (kind, culprit)))


def domain_error(domain: str, culprit: Term) -> PrologError:
    return err(Struct("domain_error", (domain, culprit)))


def existence_error(kind: str, culprit: Term) -> PrologError:
    return err(Struct("existence_error", (kind, culprit)))


def permission_error(action: str, kind: str, culprit: Term) -> PrologError:
    return err(Struct("permission_error", (action, kind, culprit)))


def representation_error(what: str) -> PrologError:
    return err(Struct("representation_error", (what,)))


def evaluation_error(what: str) -> PrologError:
    return err(Struct("evaluation_error", (what,)))


def resource_error(what: Term) -> PrologError:
    return err(Struct("resource_error", (what,)))


def indicator(name: str, arity: int) -> Struct:
    """Return the predicate indicator Name/Arity."""
    return Struct("/", (name, arity))
