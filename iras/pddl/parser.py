"""Read PDDL text with the Lark grammar pddl.lark into Domain and Problem records.

    domain = read_domain("blocks/domain.pddl")
    problem = read_problem("blocks/p04.pddl")

Errors are PddlError, located GNU-style (file:line:col, the line and a caret), saying what
was found and what was expected; a requirement outside the supported fragment (STRIPS,
:typing, :negative-preconditions, :equality) is refused by name. Lark's exceptions never
leave this module.
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

from iras.errors import IrasError
from iras.pddl.model import Action, Atom, Condition, Domain, Equality, Problem

GRAMMAR = Path(__file__).with_name("pddl.lark")
SUPPORTED = (":strips", ":typing", ":negative-preconditions", ":equality")


class PddlError(IrasError):
    """A PDDL file does not read, or uses what iras does not support."""


@lru_cache(maxsize=1)
def _lark():
    from lark import Lark

    return Lark(GRAMMAR.read_text(encoding="utf-8"), parser="lalr", propagate_positions=True,
                maybe_placeholders=False)


def _source_line(text: str, line: int) -> str:
    lines = text.splitlines()
    return lines[line - 1] if 0 < line <= len(lines) else ""


_NAMES = {"LPAR": "'('", "RPAR": "')'", "NAME": "a name", "VARIABLE": "a variable (?x)",
          "REQUIREMENT": "a requirement (:strips)", "MINUS": "'-'", "$END": "end of file"}


def _expected(exc) -> str:
    exp = sorted(getattr(exc, "expected", None) or getattr(exc, "allowed", None) or ())
    words = []
    for e in exp:
        w = _NAMES.get(e)
        if w is None:
            w = "'" + e.lower().replace("_", "-").lstrip("-") + "'" if not e.startswith(
                "__") else None
        if w and w not in words:
            words.append(w)
    return ", ".join(words[:8])


def _unclosed(text: str) -> tuple[int, int]:
    """The line and column of the innermost '(' never closed (comments skipped)."""
    stack: list[int] = []
    i = 0
    while i < len(text):
        c = text[i]
        if c == ";":
            j = text.find("\n", i)
            i = len(text) if j < 0 else j
            continue
        if c == "(":
            stack.append(i)
        elif c == ")" and stack:
            stack.pop()
        i += 1
    k = stack[-1] if stack else max(len(text) - 1, 0)
    return text.count("\n", 0, k) + 1, k - (text.rfind("\n", 0, k) + 1) + 1


def parse(text: str, path: str = "<pddl>"):
    """Return the Lark tree of a PDDL text; PddlError, located, when it does not read."""
    from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput

    try:
        return _lark().parse(text)
    except UnexpectedEOF:
        line, col = _unclosed(text)
        raise PddlError("unexpected end of file: this '(' is never closed", path, line, col,
                        _source_line(text, line)) from None
    except UnexpectedCharacters as exc:
        raise PddlError(f"unexpected character {text[exc.pos_in_stream]!r}", path, exc.line,
                        exc.column, _source_line(text, exc.line)) from None
    except UnexpectedInput as exc:
        tok = getattr(exc, "token", None)
        found = f"'{tok}'" if tok is not None and str(tok) else "end of file"
        line, col = getattr(exc, "line", 1), getattr(exc, "column", 1)
        if tok is not None and getattr(tok, "type", "") == "$END":
            line, col = _unclosed(text)
        raise PddlError(f"unexpected {found}; expected {_expected(exc)}", path, line, col,
                        _source_line(text, line)) from None


class _Reader:
    """Turn the tree into records (names lower-cased: PDDL is case-insensitive)."""

    def __init__(self, text: str, path: str) -> None:
        self.text, self.path = text, path

    def error(self, node, message: str) -> PddlError:
        line = getattr(getattr(node, "meta", None), "line", None) or getattr(node, "line", 1)
        col = getattr(getattr(node, "meta", None), "column", None) or getattr(node, "column", 1)
        return PddlError(message, self.path, line, col, _source_line(self.text, line))

    # -- pieces ------------------------------------------------------------------------------
    def typed(self, node) -> list[tuple[str, str]]:
        """NAME+ - type groups as (name, type) pairs; names without a type are objects."""
        out, pending = [], []
        for c in node.children:
            if hasattr(c, "data") and c.data == "either":
                t = "either:" + "|".join(str(x).lower() for x in c.children)
                out += [(n, t) for n in pending]
                pending = []
            elif not self.is_type(c):
                pending.append(str(c).lower())
            else:
                out += [(n, str(c).lower()) for n in pending]
                pending = []
        out += [(n, "object") for n in pending]
        return out

    def is_type(self, tok) -> bool:
        """A NAME right after a '-' in a typed list is a type (the grammar drops the '-')."""
        before = self.text[:tok.start_pos].rstrip()
        return tok.type == "NAME" and before.endswith("-") and (
            len(before) < 2 or before[-2].isspace() or before[-2] in "()")

    def condition(self, node) -> Condition:
        pos, neg, eqs = [], [], []
        stack = [(node, True)]
        while stack:
            n, sign = stack.pop()
            kind = n.data
            if kind == "and_gd":
                if not sign:
                    raise self.error(n, "a negated conjunction is outside the supported "
                                        "fragment (negate atoms or equalities only)")
                stack.extend((c, True) for c in reversed(n.children))
            elif kind == "not_gd":
                stack.append((n.children[0], not sign))
            elif kind == "equality":
                a, b = (self.term(c) for c in n.children)
                eqs.append(Equality(a, b, sign))
            elif kind == "atom":
                (pos if sign else neg).append(self.atom(n))
            elif kind == "empty":
                continue
            else:
                raise self.error(n, f"unsupported goal description {kind}")
        return Condition(tuple(pos), tuple(neg), tuple(eqs))

    @staticmethod
    def term(n) -> str:
        return str(n.children[0]).lower()

    def atom(self, n) -> Atom:
        name = str(n.children[0]).lower()
        return Atom(name, tuple(self.term(c) if hasattr(c, "data") else str(c).lower()
                                for c in n.children[1:]))

    def effect(self, node) -> tuple[list[Atom], list[Atom]]:
        add, delete = [], []
        stack = [node]
        while stack:
            n = stack.pop()
            if n.data == "and_eff":
                stack.extend(reversed(n.children))
            elif n.data == "not_eff":
                delete.append(self.atom(n.children[0]))
            elif n.data == "atom":
                add.append(self.atom(n))
            elif n.data != "empty":
                raise self.error(n, f"unsupported effect {n.data}")
        return add, delete

    def requirements(self, node) -> tuple[str, ...]:
        reqs = []
        for tok in node.children:
            r = str(tok).lower()
            if r not in SUPPORTED:
                raise PddlError(f"requirement {r} is not supported (iras reads "
                                f"{', '.join(SUPPORTED)})", self.path, tok.line, tok.column,
                                _source_line(self.text, tok.line))
            reqs.append(r)
        return tuple(reqs)

    # -- the two files -------------------------------------------------------------------------
    def domain(self, tree) -> Domain:
        name = str(tree.children[0]).lower()
        reqs: tuple[str, ...] = (":strips",)
        types: dict[str, str] = {}
        constants: list = []
        preds: dict = {}
        actions = []
        for item in tree.children[1:]:
            kind = item.data
            if kind == "requirements":
                reqs = self.requirements(item)
            elif kind == "types":
                for t, parent in self.typed(item.children[0]):
                    types[t] = parent
            elif kind == "constants":
                constants += self.typed(item.children[0])
            elif kind == "predicates":
                for sk in item.children:
                    preds[str(sk.children[0]).lower()] = tuple(self.typed(sk.children[1]))
            elif kind == "action":
                actions.append(self.action(item))
        return Domain(name, reqs, types, tuple(constants), preds, tuple(actions), self.path)

    def action(self, item) -> Action:
        name = str(item.children[0]).lower()
        params: list = []
        pre, add, delete = Condition(), [], []
        for part in item.children[1:]:
            if part.data == "parameters":
                params = self.typed(part.children[0])
            elif part.data == "precondition":
                pre = self.condition(part.children[0])
            elif part.data == "effect":
                add, delete = self.effect(part.children[0])
        return Action(name, tuple(params), pre, tuple(add), tuple(delete), item.meta.line)

    def problem(self, tree) -> Problem:
        name = str(tree.children[0]).lower()
        domain, objects, init, goal, reqs = "", [], [], Condition(), ()
        for item in tree.children[1:]:
            kind = item.data
            if kind == "problem_domain":
                domain = str(item.children[0]).lower()
            elif kind == "requirements":
                reqs = self.requirements(item)
            elif kind == "objects":
                objects += self.typed(item.children[0])
            elif kind == "init":
                init += [Atom(str(a.children[0]).lower(),
                              tuple(str(x).lower() for x in a.children[1:]))
                         for a in item.children]
            elif kind == "goal":
                goal = self.condition(item.children[0])
        return Problem(name, domain, tuple(objects), tuple(init), goal, self.path, reqs)


def read_text(text: str, path: str = "<pddl>") -> Domain | Problem:
    """Read a domain or a problem from text."""
    tree = parse(text, path)
    top = tree.children[0]
    r = _Reader(text, path)
    return r.domain(top) if top.data == "domain" else r.problem(top)


def _read(path: str | Path, want: type):
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        why = exc.strerror if isinstance(exc, OSError) else "not UTF-8 text"
        raise PddlError(f"cannot read: {why}", str(p)) from None
    got = read_text(text, str(p))
    if not isinstance(got, want):
        kind = "domain" if want is Domain else "problem"
        raise PddlError(f"not a PDDL {kind} file (it defines a "
                        f"{'problem' if kind == 'domain' else 'domain'})", str(p), 1, 1,
                        _source_line(text, 1))
    return got


def read_domain(path: str | Path) -> Domain:
    return _read(path, Domain)


def read_problem(path: str | Path) -> Problem:
    return _read(path, Problem)
