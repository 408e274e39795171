"""Errors of the .rules language: located syntax errors and lists of semantic problems.

What the data is:
  Problem   one finding of the checker: severity ('error' | 'warning'), message, where
"""

from __future__ import annotations

from dataclasses import dataclass

from iras.errors import IrasError, format_located


@dataclass(frozen=True)
class Problem:
    """One problem found in a .rules file, located GNU-style."""

    severity: str            # "error" | "warning"
    message: str
    path: str
    line: int
    column: int
    source_line: str | None = None

    def located(self) -> str:
        return format_located(self.message, self.path, self.line, self.column,
                              self.source_line, self.severity)

    def __str__(self) -> str:
        return self.located()


class RuleSyntaxError(IrasError):
    """A .rules file does not follow the grammar (or a term in it does not read).

    `.problems` lists every syntax error found (terms are read one by one, so several can be
    reported); the error's own location is the first.
    """

    def __init__(self, message: str, path: str | None = None, line: int | None = None,
                 column: int | None = None, source_line: str | None = None,
                 problems: list[Problem] | None = None):
        super().__init__(message, path, line, column, source_line)
        if problems is None:
            problems = [Problem("error", message, path or "<input>", line or 1, column or 1,
                                source_line)]
        self.problems = problems

    def __str__(self) -> str:
        return "\n".join(p.located() for p in self.problems)


class RuleSemanticError(IrasError):
    """A .rules file reads but does not make sense; `.problems` holds every problem found."""

    def __init__(self, problems: list[Problem]):
        errors = [p for p in problems if p.severity == "error"] or problems
        first = errors[0]
        n = len(errors)
        more = f" (and {n - 1} more error{'s' if n > 2 else ''})" if n > 1 else ""
        super().__init__(first.message + more, first.path, first.line, first.column,
                         first.source_line)
        self.problems = list(problems)

    def __str__(self) -> str:
        return "\n".join(p.located() for p in self.problems)


def from_problems(problems: list[Problem]) -> RuleSyntaxError:
    """Return one RuleSyntaxError carrying every syntax problem."""
    first = problems[0]
    return RuleSyntaxError(first.message, first.path, first.line, first.column,
                           first.source_line, problems)
