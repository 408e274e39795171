"""One kb TOML file: its text, its data, and the line of any dotted key, for located errors.

Every error is a KbError carrying the file's path and, where there is one, the line and column
(`file:line:col: error: key: message`): an unreadable or non-UTF-8 file, a TOML syntax error (at
the line where the broken statement is, not where the parser gave up), a bad value.
"""

from __future__ import annotations

import re
import tomllib
from pathlib import Path
from typing import Any

from iras.errors import KbError

_STATEMENT = re.compile(r"""^\s*(\[|[A-Za-z0-9_\-"'.]+\s*=)""")


class TomlFile:
    """One TOML file's text and data, able to locate a dotted key for error messages."""

    def __init__(self, path: Path):
        self.path = path
        try:
            raw = path.read_bytes()
        except OSError as exc:
            raise KbError(f"cannot read kb file: {exc.strerror or exc}", path=str(path)) from None
        try:
            self.text = raw.decode("utf-8")
        except UnicodeDecodeError as exc:
            line = raw[:exc.start].count(b"\n") + 1
            col = exc.start - (raw.rfind(b"\n", 0, exc.start) + 1) + 1
            raise KbError(f"not UTF-8 text (byte 0x{raw[exc.start]:02x})", path=str(path),
                          line=line, column=col) from None
        self.lines = self.text.splitlines()
        try:
            self.data = tomllib.loads(self.text)
        except tomllib.TOMLDecodeError as exc:
            line, col = _toml_error_position(str(exc))
            msg = _strip_position(str(exc))
            line, col, note = syntax_culprit(self.text, line, col)
            raise KbError(f"TOML syntax: {msg}{note}", path=str(path), line=line, column=col,
                          source_line=self.source_line(line)) from None

    def source_line(self, line: int | None) -> str | None:
        if line is None:
            return None
        return self.lines[line - 1] if 0 < line <= len(self.lines) else None

    def locate(self, dotted: str) -> tuple[int | None, int | None]:
        """Return (line, column) of the last component of a dotted key, best effort.

        `name[i].key` is a key of the i-th table of the array of tables [[name]]."""
        row = re.fullmatch(r"(.+)\[(\d+)\](?:\.(.+))?", dotted)
        if row is not None:
            return self._locate_row(row.group(1), int(row.group(2)), row.group(3))
        parts = dotted.split(".")
        leaf = parts[-1]
        table = ".".join(parts[:-1])
        start = 0
        if table:
            pat = re.compile(r"^\s*\[\[?\s*" + re.escape(table) + r"\s*\]\]?\s*(#.*)?$")
            for i, ln in enumerate(self.lines):
                if pat.match(ln):
                    start = i
                    break
        keypat = re.compile(r"^\s*" + re.escape(leaf) + r"\s*=")
        for i in range(start, len(self.lines)):
            if keypat.match(self.lines[i]):
                return i + 1, self.lines[i].index(leaf) + 1
            if i > start and self.lines[i].lstrip().startswith("["):
                break                                       # the next table: not in this one
        tpat = re.compile(r"^\s*\[\[?\s*" + re.escape(dotted) + r"\s*\]\]?")
        for i, ln in enumerate(self.lines):
            if tpat.match(ln):
                return i + 1, ln.index("[") + 1
        return (start + 1 if table else None), None

    def _locate_row(self, name: str, index: int, key: str | None) -> tuple[int | None, int | None]:
        pat = re.compile(r"^\s*\[\[\s*" + re.escape(name) + r"\s*\]\]")
        heads = [i for i, ln in enumerate(self.lines) if pat.match(ln)]
        if index >= len(heads):
            return self.locate(name) if heads else (None, None)
        start = heads[index]
        if key is not None:
            keypat = re.compile(r"^\s*" + re.escape(key.rsplit(".", 1)[-1]) + r"\s*=")
            for i in range(start + 1, len(self.lines)):
                if self.lines[i].lstrip().startswith("["):
                    break
                if keypat.match(self.lines[i]):
                    return i + 1, self.lines[i].index(key.rsplit(".", 1)[-1]) + 1
        return start + 1, self.lines[start].index("[") + 1

    def error(self, dotted: str, message: str) -> KbError:
        line, col = self.locate(dotted)
        return KbError(f"{dotted}: {message}", path=str(self.path), line=line, column=col,
                       source_line=self.source_line(line))

    def node(self, dotted: str, default: Any = ...) -> Any:
        """Return the raw value at a dotted key (missing: `default`, else a located error)."""
        node: Any = self.data
        for p in dotted.split("."):
            if not isinstance(node, dict) or p not in node:
                if default is not ...:
                    return default
                raise self.error(dotted, "missing key")
            node = node[p]
        return node


def _toml_error_position(msg: str) -> tuple[int | None, int | None]:
    m = re.search(r"line (\d+), column (\d+)", msg)
    return (int(m.group(1)), int(m.group(2))) if m else (None, None)


def _strip_position(msg: str) -> str:
    return re.sub(r"\s*\(at (line \d+, column \d+|end of document)\)", "", msg)


def syntax_culprit(text: str, line: int | None, col: int | None
                   ) -> tuple[int | None, int | None, str]:
    """Return where a TOML syntax error really is, and a note when that differs.

    tomllib reports where it gave up. A value left open (`height = [`) lets it read on into
    the next statement and fail there, one line late or more; then the culprit is the
    statement that opened the bracket, quote or value still open at that point."""
    lines = text.splitlines()
    if line is None or col is None:                      # at the end of the document
        opened, string = _scan(text, len(lines) + 1, 1)
        if string is not None:
            return string[0], string[1], f" ({string[2]} opened at line {string[0]} is not closed)"
        if opened:
            oline, ocol, ch = opened[0]
            return oline, ocol, f" ('{ch}' opened at line {oline} is not closed)"
        return len(lines) or None, None, ""
    here = lines[line - 1] if 0 < line <= len(lines) else ""
    opened, _ = _scan(text, line, col)
    if opened and opened[0][0] < line and _STATEMENT.match(here):
        oline, ocol, ch = opened[0]
        return oline, ocol, f" ('{ch}' opened at line {oline} is not closed)"
    if col == 1 and here.strip() == "" and line > 1:
        prev = line - 1
        while prev > 1 and not lines[prev - 1].strip():
            prev -= 1
        return prev, len(lines[prev - 1]) + 1, ""
    return line, col, ""


def _scan(text: str, line: int, col: int
          ) -> tuple[list[tuple[int, int, str]], tuple[int, int, str] | None]:
    """Return the brackets still open before (line, col) as (line, col, char), outermost
    first, and the string still open there (line, col, quotes) or None."""
    stack: list[tuple[int, int, str]] = []
    ln, c, i = 1, 1, 0
    in_str: str | None = None
    str_at = (0, 0)
    n = len(text)
    while i < n and (ln, c) < (line, col):
        ch = text[i]
        if in_str is not None:
            if text.startswith(in_str, i):
                i += len(in_str)
                c += len(in_str)
                in_str = None
                continue
            if ch == "\\" and in_str in ('"', '"""') and text[i + 1:i + 2] not in ("", "\n"):
                i += 1
                c += 1
            elif ch == "\n":
                if len(in_str) == 1:
                    in_str = None
                ln, c = ln + 1, 0
        elif ch == "#":
            while i < n and text[i] != "\n":
                i += 1
            continue
        elif ch in "\"'":
            in_str = ch * 3 if text.startswith(ch * 3, i) else ch
            str_at = (ln, c)
            i += len(in_str)
            c += len(in_str)
            continue
        elif ch in "[{":
            stack.append((ln, c, ch))
        elif ch in "]}" and stack:
            stack.pop()
        elif ch == "\n":
            ln, c = ln + 1, 0
            if len(stack) == 1 and stack[0][2] == "[" and _is_table_header(stack[0], text):
                stack.pop()
        i += 1
        c += 1
    return stack, (str_at[0], str_at[1], in_str) if in_str is not None else None


def _is_table_header(opened: tuple[int, int, str], text: str) -> bool:
    """A '[' outside any value, first on its line, opens a (broken) table header."""
    oline, ocol, _ = opened
    return text.splitlines()[oline - 1][:ocol - 1].strip() in ("", "[")
