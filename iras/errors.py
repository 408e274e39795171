"""One hierarchy of errors for everything iras reports to a user."""

from __future__ import annotations


class IrasError(Exception):
    """Base of every error iras raises on purpose.

    Errors tied to a place in a file carry `path`, `line`, `column` (1-based) and the
    offending source line, and format themselves GNU-style:
    ``file:line:col: error: message``, the line, and a caret under the column.
    """

    def __init__(self, message: str, path: str | None = None, line: int | None = None,
                 column: int | None = None, source_line: str | None = None):
        super().__init__(message)
        self.message = message
        self.path = path
        self.line = line
        self.column = column
        self.source_line = source_line

    def located(self, kind: str = "error") -> str:
        """Return the GNU-style report: location, message, the line and a caret."""
        return format_located(self.message, self.path, self.line, self.column,
                              self.source_line, kind)

    def __str__(self) -> str:
        if self.line is None:
            return f"{self.path}: {self.message}" if self.path else self.message
        return self.located()


class KbError(IrasError):
    """A knowledge-base file is malformed or inconsistent."""


def format_located(message: str, path: str | None, line: int | None, column: int | None,
                   source_line: str | None, kind: str = "error") -> str:
    """Format `file:line:col: kind: message`, then the source line and a caret."""
    where = path or "<input>"
    if line is not None:
        where += f":{line}"
        if column is not None:
            where += f":{column}"
    out = f"{where}: {kind}: {message}"
    if source_line is not None:
        text = source_line.rstrip("\n")
        out += "\n  " + text
        if column is not None:
            pad = "".join("\t" if ch == "\t" else " " for ch in text[: max(column - 1, 0)])
            out += "\n  " + pad + "^"
    return out
