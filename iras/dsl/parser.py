"""Parse .rules text with the Lark grammar (rules.lark) into a syntax tree, with readable errors.

What the data is:
  tree      a lark.Tree whose `entry` and `clause` nodes carry positions (start_pos, end_pos)
  Problem   (iras.dsl.errors) a located syntax error: what was found and what was expected

The grammar treats each term as a balanced token sequence; iras.dsl.build reads the text of
each with the engine's reader. Lark's exceptions never leave this module.
"""

from __future__ import annotations

import re
from functools import lru_cache
from pathlib import Path

from iras.dsl.errors import Problem, RuleSyntaxError, from_problems

GRAMMAR_PATH = Path(__file__).with_name("rules.lark")

_OPEN = {"LPAR": "(", "LSQB": "[", "LBRACE": "{"}
_CLOSE = {"RPAR": "LPAR", "RSQB": "LSQB", "RBRACE": "LBRACE"}

# readable names for the grammar's terminals in "expected ..." messages
NAMES = {
    "RULE_H": "'Rule:'", "TEMPLATE_H": "'Template:'", "PROLOG_H": "'Prolog:'",
    "SATISFY_H": "'to satisfy the goal:'",
    "IDENT_H": "'generate unique identifiers for:'",
    "COMPUTE_H": "a 'compute ...:' or 'retrieve ...:' step",
    "CONSTRAINTS_H": "'add to the constraint network the geometric constraints:'",
    "ACTION_ID_H": "'action id:'", "ACTION_NAME_H": "'action name:'",
    "PRECOND_H": "'preconditions:'", "ADD_H": "'add list:'", "DELETE_H": "'delete list:'",
    "EXEC_H": "'execution:'",
    "BY": "'by' and the call that computes them",
    "LPAR": "'('", "RPAR": "')'", "LSQB": "'['", "RSQB": "']'", "LBRACE": "'{'",
    "RBRACE": "'}'", "COMMA": "','", "END": "'.' ending the clause",
    "TEXT": "a term", "QATOM": "a term", "DQSTR": "a term", "BQSTR": "a term",
    "_NL": "end of line", "$END": "end of file",
}
# the order in which expected things are listed (sections in file order, terms last)
_ORDER = ["RULE_H", "SATISFY_H", "IDENT_H", "COMPUTE_H", "CONSTRAINTS_H", "TEMPLATE_H",
          "ACTION_ID_H", "ACTION_NAME_H", "PRECOND_H", "ADD_H", "DELETE_H", "EXEC_H", "PROLOG_H", "BY",
          "RPAR", "RSQB", "RBRACE", "COMMA", "END", "TEXT", "LPAR", "LSQB", "LBRACE", "_NL",
          "$END"]


class LayoutPostLex:
    """Drop newlines that are layout: inside brackets, in Prolog sections, and repeats.

    Also remember the open brackets, so an error can point at the one never closed, and the
    start of the current clause, so a clause missing its '.' is reported where it starts.
    """

    always_accept = ("_NL",)

    def __init__(self) -> None:
        self.open: list = []
        self.clause_start = None

    def process(self, stream):
        self.open = []
        self.clause_start = None
        prolog = True          # a file starts with (optional) Prolog clauses
        last_nl = True         # no newline at the very start
        last = None
        for tok in stream:
            t = tok.type
            if t == "_NL":
                if self.open or prolog or last_nl:
                    continue
                last_nl = True
                yield tok
                continue
            if t in _OPEN:
                self.open.append(tok)
            elif t in _CLOSE:
                if self.open and self.open[-1].type == _CLOSE[t]:
                    self.open.pop()
            elif t == "PROLOG_H":
                prolog = True
            elif t == "RULE_H":
                prolog = False
            if prolog:
                if t == "END" or t == "PROLOG_H":
                    self.clause_start = None
                elif self.clause_start is None:
                    self.clause_start = tok
            last_nl = False
            last = tok
            yield tok
        if last is not None and not last_nl and not prolog and not self.open:
            from lark import Token

            yield Token.new_borrow_pos("_NL", "\n", last)


@lru_cache(maxsize=1)
def _parser():
    from lark import Lark

    return Lark(GRAMMAR_PATH.read_text(encoding="utf-8"), parser="lalr", lexer="contextual",
                postlex=LayoutPostLex(), propagate_positions=True, maybe_placeholders=False)


def parse_tree(text: str, path: str = "<text>"):
    """Return the Lark tree of `text`; raise RuleSyntaxError naming what was expected."""
    from lark.exceptions import UnexpectedInput

    parser = _parser()
    try:
        return parser.parse(text)
    except UnexpectedInput as exc:
        raise _syntax_error(exc, text, path, parser.parser.lexer_conf.postlex) from None
    except RuleSyntaxError:
        raise
    except Exception as exc:  # the grammar's own callbacks: still a located report
        raise RuleSyntaxError(f"cannot parse: {exc}", path, 1, 1, _line(text, 1)) from None


def _line(text: str, line: int) -> str | None:
    lines = text.splitlines()
    return lines[line - 1] if 0 < line <= len(lines) else None


def expected_names(expected) -> str:
    """Turn a set of terminal names into 'A, B or C' in file order, without repeats."""
    names: list[str] = []
    for t in sorted(expected, key=lambda n: (_ORDER.index(n) if n in _ORDER else 99, n)):
        n = NAMES.get(t, t.lower())
        if n not in names:
            names.append(n)
    if not names:
        return "nothing"
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " or " + names[-1]


def _found(tok, text: str) -> str:
    t = tok.type
    if t == "$END":
        return "end of file"
    if t == "_NL":
        return "end of line"
    v = str(tok).strip()
    pos = getattr(tok, "start_pos", None)
    if t == "TEXT" and pos is not None:  # a misspelt header: show the rest of the line
        v = text[pos:].split("\n", 1)[0].strip()
    if len(v) > 40:
        v = v[:37] + "..."
    return f"'{v}'"


def _syntax_error(exc, text: str, path: str, postlex: LayoutPostLex) -> RuleSyntaxError:
    from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedToken

    line, col = getattr(exc, "line", None), getattr(exc, "column", None)
    expected: set = set()
    found = "end of file"
    if isinstance(exc, UnexpectedToken):
        expected = set(getattr(exc, "accepts", None) or exc.expected or ())
        found = _found(exc.token, text)
        if exc.token.type == "$END":
            line, col = _eof_position(text)
    elif isinstance(exc, UnexpectedCharacters):
        expected = set(exc.allowed or ())
        ch = text[exc.pos_in_stream] if exc.pos_in_stream < len(text) else ""
        found = f"'{ch}'" if ch else "end of file"
    elif isinstance(exc, UnexpectedEOF):
        expected = set(exc.expected or ())
        line, col = _eof_position(text)
    if line is None or line < 1:
        line, col = _eof_position(text)
    expected.discard("WS")
    if len(expected) > 1:  # the postlexer accepts newlines everywhere: rarely the point
        expected.discard("_NL")
    problems = [Problem("error", f"unexpected {found}, expected {expected_names(expected)}",
                        path, line, col or 1, _line(text, line))]
    if postlex.open:
        b = postlex.open[-1]
        problems.append(Problem("error", f"'{b}' opened here is never closed", path, b.line,
                                b.column, _line(text, b.line)))
    elif "END" in expected and postlex.clause_start is not None:
        c = postlex.clause_start
        problems.append(Problem("error", "this clause does not end with '.'", path, c.line,
                                c.column, _line(text, c.line)))
    bad = _unknown_header(text, line, path)
    if bad is not None:
        if (bad.line, bad.column) == (problems[0].line, problems[0].column):
            problems[0] = bad
        else:
            problems.insert(0, bad)
    if {"RULE_H", "PROLOG_H"} <= expected and found not in ("end of file",) \
            and "TEXT" not in expected:
        problems[0] = Problem("error", problems[0].message + " (Prolog clauses between "
                              "actions go under a 'Prolog:' header)", path, line, col or 1,
                              _line(text, line))
    return from_problems(problems)


HEADERS = ["Rule:", "Template:", "Prolog:", "to satisfy the goal:",
           "generate unique identifiers for:", "compute ...:", "retrieve ...:",
           "add to the constraint network the geometric constraints:", "action id:",
           "action name:", "preconditions:", "add list:", "delete list:", "execution:"]
_HEADER_LIKE = re.compile(r"^([ \t]*)([A-Za-z][A-Za-z' \t]*:)[ \t]*(?:%.*)?$")


@lru_cache(maxsize=1)
def _header_regex() -> re.Pattern:
    pats = []
    for t in _parser().terminals:
        if t.name.endswith("_H"):
            pats.append(t.pattern.to_regexp())
    return re.compile("|".join(f"(?:{p})" for p in pats))


def _unknown_header(text: str, upto: int, path: str) -> Problem | None:
    """Return a problem for the first line before `upto` that looks like a misspelt header."""
    import difflib

    known = _header_regex()
    for i, ln in enumerate(text.splitlines()[:upto], start=1):
        m = _HEADER_LIKE.match(ln)
        if m is None or known.fullmatch(m.group(2).strip()):
            continue
        word = m.group(2).strip()
        close = difflib.get_close_matches(word, HEADERS, n=1, cutoff=0.6)
        hint = f"; did you mean '{close[0]}'?" if close else ""
        return Problem("error", f"'{word}' is not a section header{hint}", path, i,
                       len(m.group(1)) + 1, ln)
    return None


def _eof_position(text: str) -> tuple[int, int]:
    lines = text.split("\n")
    return len(lines), len(lines[-1]) + 1
