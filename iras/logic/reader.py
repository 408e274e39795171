"""The Prolog reader: tokens from reader_lex (prolog.lark) and an operator-precedence parser.

What the data is:
  ReadItem   one clause read from a text: the term, its variables and where it was
  varnames   dict[str, Var]     # named variables in order of first appearance ('_' excluded)
  singletons list[str]          # named variables that occur once (ISO: '_X' included;
                                # callers warning about singletons skip names starting '_')

The parser keeps its own stack of frames (expression, argument list, list, parenthesis, curly
braces) instead of recursing, so a 100,000-deep f(f(...)) or a 100,000-element list reads
under any Python recursion limit. The operator table is consulted for every token, so op/3
directives take effect for the clauses after them.

Errors raise PrologSyntaxError(message, path, line, column, source_line). To collect every
error of a file, pass a list: ``read_clauses(text, path, errors=errs)`` appends each error,
skips to the end of the bad clause (the next '.' followed by layout) and carries on.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

from iras.logic.errors import PrologSyntaxError
from iras.logic.ops import OpTable
from iras.logic.reader_lex import LineIndex, Tok, tokens
from iras.logic.terms import PString, Struct, Term, Var, mklist

_EXPR, _ARGS, _LIST, _PAREN, _CURLY = range(5)
_PRIMARY, _INFIX, _DELIVER = range(3)
_CLOSERS = {")": "')'", "]": "']'", "}": "'}'"}


@dataclass(frozen=True)
class ReadItem:
    """One clause (or term) read from text, with its variables and its span (1-based)."""

    term: Term
    varnames: dict
    singletons: list
    line: int
    column: int
    end_line: int
    end_column: int
    path: str | None = None


def _child(argmax: int, lenient: bool) -> list:
    """Return the expression frame of an operand with maximum priority `argmax`.

    Inside arguments and list elements (lenient frames, as in SWI-Prolog) ',' and '|' end the
    term at 999 while other operators up to 1200 are accepted: f(a :- b) reads as f((a:-b)).
    """
    if lenient and argmax > 999:
        return [_EXPR, 999, None, 0, None, None, 0, True]
    return [_EXPR, argmax, None, 0, None, None, 0, False]


class _ParseError(Exception):
    def __init__(self, message: str, offset: int):
        super().__init__(message)
        self.message, self.offset = message, offset


class _Source:
    """The token list of a text and the position of the next token to read."""

    __slots__ = ("pos", "toks")

    def __init__(self, it: Iterator[Tok]) -> None:
        self.toks: list[Tok] = list(it)
        self.pos = 0

    @property
    def last(self) -> Tok | None:
        """The token consumed last (None before the first)."""
        return self.toks[self.pos - 1] if self.pos else None

    def peek(self) -> Tok:
        toks = self.toks
        return toks[self.pos] if self.pos < len(toks) else toks[-1]  # past the end: eof

    def next(self) -> Tok:
        t = self.peek()
        self.pos += 1
        return t


def _describe(tok: Tok) -> str:
    kind, value = tok[0], tok[1]
    if kind == "eof":
        return "end of file"
    if kind == "end":
        return "end of clause"
    if kind == "punct":
        return f"'{value}'"
    if kind == "var":
        return f"variable {value}"
    if kind == "num":
        return f"number {value!r}"
    if kind in ("str", "bq"):
        return "string"
    return f"atom {value!r}" if kind in ("atom", "qatom") else str(value)


class Reader:
    """Read Prolog text with a given operator table and flags (double_quotes)."""

    def __init__(self, ops: OpTable | None = None, flags: dict | None = None) -> None:
        self.ops = ops if ops is not None else OpTable()
        self.flags = flags if flags is not None else {}
        self._vars: dict[str, Var] = {}
        self._counts: dict[str, int] = {}

    # -- public API -------------------------------------------------------------------------

    def read_clauses(self, text: str, path: str | None = None,
                     errors: list | None = None) -> Iterator[ReadItem]:
        """Yield one ReadItem per clause of `text`, lazily (op/3 between clauses applies).

        Without `errors` the first syntax error is raised; with a list, errors are appended
        and reading resumes after the end of the offending clause.
        """
        src = _Source(tokens(text))
        index = LineIndex(text)
        while True:
            first = src.peek()
            if first[0] == "eof":
                return
            try:
                term = self._read(src, end_optional=False)
            except _ParseError as e:
                error = self._error(e, index, path)
                if errors is None:
                    raise error from None
                errors.append(error)
                self._resync(src)
                continue
            line, col = index.line_col(first[2])
            end_line, end_col = index.line_col(max(src.last[3] - 1, first[2]))
            yield ReadItem(term, dict(self._vars), self._singletons(), line, col,
                           end_line, end_col, path)

    def read_term(self, text: str, path: str | None = None) -> tuple[Term, dict]:
        """Read exactly one term (the final '.' optional); 'end_of_file' for empty text."""
        item = self.read_item(text, path)
        return item.term, item.varnames

    def read_item(self, text: str, path: str | None = None) -> ReadItem:
        """Read exactly one term from `text` as a ReadItem."""
        src = _Source(tokens(text))
        index = LineIndex(text)
        first = src.peek()
        if first[0] == "eof":
            line, col = index.line_col(first[2])
            return ReadItem("end_of_file", {}, [], line, col, line, col, path)
        try:
            term = self._read(src, end_optional=True)
            extra = src.peek()
            if extra[0] != "eof":
                raise _ParseError(f"unexpected {_describe(extra)} after the term", extra[2])
        except _ParseError as e:
            raise self._error(e, index, path) from None
        line, col = index.line_col(first[2])
        end_line, end_col = index.line_col(max(src.last[3] - 1, first[2]))
        return ReadItem(term, dict(self._vars), self._singletons(), line, col, end_line,
                        end_col, path)

    def read_prefix(self, text: str) -> tuple[ReadItem, int] | None:
        """Read the first clause of `text` if it is complete: (item, offset after its '.').

        Return None when `text` holds no complete clause yet (read/1 on a stream feeds more
        lines). An empty or all-layout text at its end gives end_of_file.
        """
        src = _Source(tokens(text))
        if not any(tok[0] == "end" for tok in src.toks):
            return None
        index = LineIndex(text)
        first = src.peek()
        try:
            term = self._read(src, end_optional=False)
        except _ParseError as e:
            err = self._error(e, index, None)
            self._resync(src)
            err.consumed = src.last[3] if src.last is not None else len(text)
            raise err from None
        line, col = index.line_col(first[2])
        end_line, end_col = index.line_col(src.last[3] - 1)
        return (ReadItem(term, dict(self._vars), self._singletons(), line, col, end_line,
                         end_col), src.last[3])

    # -- errors -----------------------------------------------------------------------------

    def _error(self, e: _ParseError, index: LineIndex, path: str | None) -> PrologSyntaxError:
        line, col = index.line_col(e.offset)
        return PrologSyntaxError(e.message, path, line, col, index.source_line(line))

    @staticmethod
    def _resync(src: _Source) -> None:
        """Skip to just after the end of the clause in which an error happened."""
        if src.last is not None and src.last[0] == "end":
            return
        while True:
            tok = src.peek()
            if tok[0] == "eof":
                return
            src.next()
            if tok[0] == "end":
                return

    # -- the parser -------------------------------------------------------------------------

    def _singletons(self) -> list[str]:
        return [name for name, n in self._counts.items() if n == 1]

    def _var(self, name: str) -> Var:
        if name == "_":
            return Var()
        v = self._vars.get(name)
        if v is None:
            v = self._vars[name] = Var()
            self._counts[name] = 1
        else:
            self._counts[name] += 1
        return v

    def _text(self, s: str, kind: str) -> Term:
        if kind == "bq":
            return mklist(ord(c) for c in s)
        mode = self.flags.get("double_quotes", "codes")
        if mode == "codes":
            return mklist(ord(c) for c in s)
        if mode == "chars":
            return mklist(s)
        if mode == "atom":
            return s
        return PString(s)

    def _atom_follows(self, nxt: Tok, toks: list, i: int) -> bool:
        """Whether a prefix operator followed by `nxt` stands as an atom, not an operator."""
        kind = nxt[0]
        if kind == "end" or kind == "eof":
            return True
        if kind == "punct":
            return nxt[1] in ",|)]}"
        if kind == "atom":
            name = nxt[1]
            ops = self.ops
            if name in ops.prefix:
                return False
            if name in ops.infix or name in ops.postfix:
                after = toks[i + 1]
                if after[0] == "punct" and after[1] == "(" and not after[4]:
                    return False  # "- =(a, b)": the operand is a compound
                # "f(- =)": the operand is the atom; "- = x": '-' is the atom
                return not (after[0] in ("end", "eof")
                            or after[0] == "punct" and after[1] in ",|)]}")
            return False
        return False

    def _op_priority(self, name: str) -> int:
        """Return the highest priority `name` has as an operator (0: not an operator)."""
        ops = self.ops
        return max((d[0] for d in (ops.prefix.get(name), ops.infix.get(name),
                                   ops.postfix.get(name)) if d is not None), default=0)

    def _read(self, src: _Source, end_optional: bool) -> Term:
        """Parse one term and its end token with an explicit stack of frames."""
        self._vars = {}
        self._counts = {}
        prefix, infix, postfix = self.ops.prefix, self.ops.infix, self.ops.postfix
        stack: list[list] = [[_EXPR, 1200, None, 0, None, None, 0, False]]
        mode = _PRIMARY
        value: Term = None
        toks = src.toks
        i = src.pos
        try:
            while True:
                if mode == _PRIMARY:
                    fr = stack[-1]
                    tok = toks[i]
                    i += 1
                    kind = tok[0]
                    if kind == "num":
                        left = tok[1]
                    elif kind == "var":
                        left = self._var(tok[1])
                    elif kind == "atom" or kind == "qatom":
                        name = tok[1]
                        nxt = toks[i]
                        if nxt[0] == "punct" and nxt[1] == "(" and not nxt[4]:
                            i += 1
                            stack.append([_ARGS, name, []])
                            stack.append([_EXPR, 999, None, 0, None, None, 0, True])
                            continue
                        if kind == "atom" and name == "-" and nxt[0] == "num" and not nxt[4]:
                            i += 1
                            left = -nxt[1]
                        else:
                            pdef = prefix.get(name)
                            if kind == "qatom" and name in (",", "|"):
                                pdef = None
                            if pdef is not None and not self._atom_follows(nxt, toks, i):
                                p, t = pdef
                                argmax = p if t == "fy" else p - 1
                                if fr[7]:  # lenient in arguments: f(- :- a) is f(-(:-(a)))
                                    if p > 1200:
                                        p, argmax = 1200, min(argmax, 1200)
                                elif p > fr[1]:  # ISO: X = \+ a is a syntax error
                                    raise _ParseError("operator priority clash", tok[2])
                                fr[4], fr[5], fr[6] = "prefix", name, p
                                stack.append(_child(argmax, fr[7]))
                                continue
                            left = name
                            if self._op_priority(name) > 999 and not (
                                    kind == "qatom" and name in (",", "|")):
                                # ISO 6.3.1.3: an operator as an atom has priority 1201, so
                                # it cannot be an operator's operand: (:- = :-), (-;). Kept
                                # to operators above 999: - = x reads as SWI reads it.
                                if len(stack) > 1 and stack[-2][0] == _EXPR and stack[-2][4] \
                                        and name not in prefix and not stack[-2][7]:
                                    raise _ParseError("operator priority clash", tok[2])
                                fr[2] = left
                                fr[3] = 1201
                                mode = _INFIX
                                continue
                    elif kind == "punct":
                        c = tok[1]
                        if c == "(":
                            stack.append([_PAREN])
                            stack.append([_EXPR, 1200, None, 0, None, None, 0, False])
                            continue
                        if c == "[" or c == "{":
                            close = "]" if c == "[" else "}"
                            nxt = toks[i]
                            if nxt[0] == "punct" and nxt[1] == close:
                                i += 1
                                name = c + close
                                nxt = toks[i]
                                if nxt[0] == "punct" and nxt[1] == "(" and not nxt[4]:
                                    i += 1
                                    stack.append([_ARGS, name, []])
                                    stack.append([_EXPR, 999, None, 0, None, None, 0, True])
                                    continue
                                left = name
                            elif c == "[":
                                stack.append([_LIST, [], False])
                                stack.append([_EXPR, 999, None, 0, None, None, 0, True])
                                continue
                            else:
                                stack.append([_CURLY])
                                stack.append([_EXPR, 1200, None, 0, None, None, 0, False])
                                continue
                        elif c in _CLOSERS and not any(f[0] != _EXPR for f in stack):
                            raise _ParseError(f"unbalanced {_CLOSERS[c]}", tok[2])
                        else:
                            raise _ParseError(f"unexpected '{c}', expected a term", tok[2])
                    elif kind == "str" or kind == "bq":
                        left = self._text(tok[1], kind)
                    elif kind == "bad":
                        raise _ParseError(tok[1], tok[2])
                    elif kind == "end":
                        raise _ParseError("unexpected end of clause, expected a term", tok[2])
                    else:
                        raise _ParseError("unexpected end of file, expected a term", tok[2])
                    fr[2] = left
                    fr[3] = 0
                    mode = _INFIX

                elif mode == _INFIX:
                    fr = stack[-1]
                    tok = toks[i]
                    kind = tok[0]
                    name = None
                    if kind == "atom":
                        name = tok[1]
                    elif kind == "punct":
                        if tok[1] == "," or tok[1] == "|":
                            name = tok[1]
                    elif kind == "qatom":
                        if tok[1] != "," and tok[1] != "|":
                            name = tok[1]
                    elif kind == "bad":
                        raise _ParseError(tok[1], tok[2])
                    elif kind != "end" and kind != "eof":
                        raise _ParseError("operator expected", tok[2])
                    if name is not None:
                        limit, lp = fr[1], fr[3]
                        if fr[7] and kind != "punct":
                            limit = 1200
                        d = infix.get(name)
                        if d is not None:
                            p, t = d
                            if p <= limit:
                                if lp > (p if t == "yfx" else p - 1):
                                    raise _ParseError("operator priority clash", tok[2])
                                i += 1
                                fr[4], fr[5], fr[6] = "infix", name, p
                                stack.append(_child(p if t == "xfy" else p - 1, fr[7]))
                                mode = _PRIMARY
                                continue
                        else:
                            d = postfix.get(name)
                            if d is not None:
                                p, t = d
                                if p <= limit:
                                    if lp > (p if t == "yf" else p - 1):
                                        raise _ParseError("operator priority clash", tok[2])
                                    i += 1
                                    fr[2] = Struct(name, (fr[2],))
                                    fr[3] = p
                                    continue
                            elif kind != "punct":
                                raise _ParseError("operator expected", tok[2])
                    value = fr[2]
                    stack.pop()
                    mode = _DELIVER

                else:  # _DELIVER: `value` completes the frame on top of the stack
                    if not stack:
                        tok = toks[i]
                        if tok[0] == "end":
                            i += 1
                            return value
                        if tok[0] == "eof":
                            if end_optional:
                                return value
                            raise _ParseError("unexpected end of file, expected '.'", tok[2])
                        if tok[0] == "punct" and tok[1] in _CLOSERS:
                            raise _ParseError(f"unbalanced {_CLOSERS[tok[1]]}", tok[2])
                        raise _ParseError("operator expected", tok[2])
                    fr = stack[-1]
                    ft = fr[0]
                    if ft == _EXPR:
                        if fr[4] == "infix":
                            fr[2] = Struct(fr[5], (fr[2], value))
                        else:
                            fr[2] = Struct(fr[5], (value,))
                        fr[3] = fr[6]
                        fr[4] = None
                        mode = _INFIX
                        continue
                    tok = toks[i]
                    i += 1
                    c = tok[1] if tok[0] == "punct" else None
                    if ft == _ARGS:
                        fr[2].append(value)
                        if c == ",":
                            stack.append([_EXPR, 999, None, 0, None, None, 0, True])
                            mode = _PRIMARY
                            continue
                        if c != ")":
                            raise self._expected(tok, "',' or ')'")
                        value = Struct(fr[1], tuple(fr[2]))
                    elif ft == _LIST:
                        if fr[2]:
                            if c != "]":
                                raise self._expected(tok, "']'")
                            value = mklist(fr[1], value)
                        else:
                            fr[1].append(value)
                            if c == "," or c == "|":
                                fr[2] = c == "|"
                                stack.append([_EXPR, 999, None, 0, None, None, 0, True])
                                mode = _PRIMARY
                                continue
                            if c != "]":
                                raise self._expected(tok, "',', '|' or ']'")
                            value = mklist(fr[1])
                    elif ft == _PAREN:
                        if c != ")":
                            raise self._expected(tok, "')'")
                    else:  # _CURLY
                        if c != "}":
                            raise self._expected(tok, "'}'")
                        value = Struct("{}", (value,))
                    stack.pop()
                    fr = stack[-1]
                    fr[2] = value
                    fr[3] = 0
                    mode = _INFIX
        finally:
            src.pos = i

    @staticmethod
    def _expected(tok: Tok, what: str) -> _ParseError:
        if tok[0] == "bad":
            return _ParseError(tok[1], tok[2])
        return _ParseError(f"unexpected {_describe(tok)}, expected {what}", tok[2])


def read_term_from_text(text: str, ops: OpTable | None = None,
                        flags: dict | None = None) -> tuple[Term, dict]:
    """Read exactly one term from `text` (final '.' optional): (term, varnames)."""
    return Reader(ops=ops, flags=flags).read_term(text)
