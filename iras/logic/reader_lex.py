"""The tokenizer of the Prolog reader: the terminals of prolog.lark, run as one regex.

What the data is:
  Tok = (kind, value, start, end, gap)
    kind  'atom' | 'qatom' | 'var' | 'num' | 'str' | 'bq' | 'punct' | 'end' | 'eof' | 'bad'
    value the atom or variable name, the number, the decoded text, the punctuation character,
          or for 'bad' the error message
    start, end  character offsets in the text
    gap   True when layout text (white space, a comment) precedes the token

The terminals and their priorities are those of the Lark grammar prolog.lark (Lark builds and
checks them); the scan itself is one alternation of those regexes in priority order, the order
Lark's own basic lexer tries them, which is several times faster than Lark's per-token loop.
"""

from __future__ import annotations

import bisect
import re
from collections.abc import Iterator
from functools import lru_cache
from pathlib import Path

from iras.logic.bigint import int_from_text

GRAMMAR_PATH = Path(__file__).with_name("prolog.lark")

Tok = tuple  # (kind, value, start, end, gap)

_SIMPLE_ESCAPES = {
    "n": "\n", "t": "\t", "r": "\r", "a": "\a", "b": "\b", "f": "\f", "v": "\v",
    "0": "\0", "\\": "\\", "'": "'", '"': '"', "`": "`", "e": "\x1b", "s": " ",
    "\n": "",
}
_ESCAPE = re.compile(r"\\(x[0-9a-fA-F]+\\?|[0-7]+\\?|u[0-9a-fA-F]{4}|U[0-9a-fA-F]{8}|[\s\S])")
_LAYOUT_AFTER_END = frozenset(" \t\r\n\f\v%")


@lru_cache(maxsize=1)
def token_regex() -> re.Pattern:
    """Return the compiled scanner built from the Lark grammar's terminals."""
    from lark import Lark

    lark = Lark(GRAMMAR_PATH.read_text(), parser="lalr", lexer="basic")
    terms = sorted(lark.terminals, key=lambda t: (-t.priority, -t.pattern.max_width,
                                                  -len(t.pattern.value), t.name))
    return re.compile("|".join(f"(?P<{t.name}>{t.pattern.to_regexp()})" for t in terms))


def unescape(body: str, quote: str) -> str:
    """Decode the inside of a quoted item: doubled quotes and backslash escapes.

    Raises ValueError with a message for an undefined escape sequence.
    """
    if "\\" not in body:
        return body.replace(quote + quote, quote)
    out: list[str] = []
    pos = 0
    while True:
        i = body.find("\\", pos)
        if i < 0:
            out.append(body[pos:].replace(quote + quote, quote))
            return "".join(out)
        out.append(body[pos:i].replace(quote + quote, quote))
        m = _ESCAPE.match(body, i)
        if m is None:
            raise ValueError("unterminated escape sequence")
        esc = m.group(1)
        c = esc[0]
        if c == "x" and len(esc) > 1:
            out.append(_code_char(int(esc[1:].rstrip("\\"), 16)))
        elif c in "01234567":
            out.append(_code_char(int(esc.rstrip("\\"), 8)))
        elif c in "uU" and len(esc) > 1:
            out.append(_code_char(int(esc[1:], 16)))
        elif c in _SIMPLE_ESCAPES:
            out.append(_SIMPLE_ESCAPES[c])
        else:
            raise ValueError(f"undefined escape sequence \\{c}")
        pos = m.end()


def _code_char(code: int) -> str:
    if code > 0x10FFFF:
        raise ValueError("character code out of range")
    return chr(code)


def _charcode(text: str) -> int:
    """Decode the part of a 0'c literal after 0'."""
    if text == "''":
        return 39
    if text.startswith("\\"):
        s = unescape(text, "'")
        if len(s) != 1:
            raise ValueError("bad character code literal")
        return ord(s)
    return ord(text)


def _float(text: str) -> float:
    if text.endswith("Inf"):
        return float("inf")
    if text.endswith("NaN"):
        return float("nan")
    return float(text)


def tokens(text: str) -> Iterator[Tok]:
    """Yield the tokens of `text`, ending with one ('eof', ...) token."""
    rx = token_regex()
    n = len(text)
    last_end = 0
    for m in rx.finditer(text):
        k = m.lastgroup
        if k == "WS" or k == "BLOCK_COMMENT" or k == "LINE_COMMENT":
            continue
        start, end = m.span()
        gap = start != last_end
        last_end = end
        v = m.group()
        if k == "WORD":
            c = v[0]
            if c == "_" or c.isupper():
                yield ("var", v, start, end, gap)
            else:
                yield ("atom", v, start, end, gap)
        elif k == "PUNCT":
            yield ("punct", v, start, end, gap)
        elif k == "SYMBOL":
            if v == "." and (end == n or text[end] in _LAYOUT_AFTER_END
                             or text.startswith("/*", end)):
                yield ("end", v, start, end, gap)
            else:
                yield ("atom", v, start, end, gap)
        elif k == "INT":
            yield ("num", int_from_text(v), start, end, gap)
        elif k == "QATOM" or k == "DQSTR" or k == "BQSTR":
            try:
                s = unescape(v[1:-1], v[0])
            except ValueError as e:
                yield ("bad", str(e), start, end, gap)
                continue
            yield ({"'": "qatom", '"': "str", "`": "bq"}[v[0]], s, start, end, gap)
        elif k == "SOLO":
            yield ("atom", v, start, end, gap)
        elif k == "FLOAT":
            yield ("num", _float(v), start, end, gap)
        elif k == "RADIX":
            yield ("num", int(v[2:], {"x": 16, "o": 8, "b": 2}[v[1]]), start, end, gap)
        elif k == "CHARCODE":
            try:
                yield ("num", _charcode(v[2:]), start, end, gap)
            except ValueError as e:
                yield ("bad", str(e), start, end, gap)
        elif k == "OPEN_COMMENT":
            yield ("bad", "unterminated block comment", start, end, gap)
        else:  # BAD
            if v in "'\"`":
                what = {"'": "quoted atom", '"': "string", "`": "back-quoted string"}[v]
                yield ("bad", f"unterminated {what}", start, end, gap)
            else:
                yield ("bad", f"illegal character {v!r}", start, end, gap)
    yield ("eof", None, last_end, n, n != last_end)  # errors at EOF point after the last token


class LineIndex:
    """Map character offsets to 1-based (line, column) and back to the source line."""

    def __init__(self, text: str) -> None:
        self.text = text
        self.starts = [0]
        i = text.find("\n")
        while i >= 0:
            self.starts.append(i + 1)
            i = text.find("\n", i + 1)

    def line_col(self, offset: int) -> tuple[int, int]:
        line = bisect.bisect_right(self.starts, offset) - 1
        return line + 1, offset - self.starts[line] + 1

    def source_line(self, line: int) -> str:
        start = self.starts[line - 1]
        end = self.text.find("\n", start)
        return self.text[start:] if end < 0 else self.text[start:end]
