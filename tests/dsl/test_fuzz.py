"""Fuzz: mutations of the shipped rule files always give a located error, never a crash.

Mutations: delete a token of a term or header, unbalance a bracket, misspell a section header,
misspell a predicate where it is called or asked for, change a predicate's arity. Each is
chosen so that it really breaks the file (a deleted word of a compute step's free-text label,
or a renamed action, would be harmless and is not generated).
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from iras.dsl import RuleSemanticError, RuleSyntaxError, load_rules

ROOT = Path(__file__).resolve().parents[2]
HELPERS = ROOT / "rules/cell.rules"       # the helper clauses the actions call
FILES = sorted(f for f in (ROOT / "rules").glob("*.rules") if f != HELPERS)
TEXTS = {f.name: f.read_text(encoding="utf-8") for f in FILES}

HEADERS = ("Rule:", "Template:", "to satisfy the goal:", "generate unique identifiers for:",
           "add to the constraint network the geometric constraints:", "action id:",
           "action name:", "preconditions:", "add list:", "delete list:")
_TOKEN = re.compile(r"[A-Za-z_][A-Za-z0-9_]*|[^\sA-Za-z0-9_]")


def _sections(text: str):
    """Yield (line index, line, section) for each line, the section being its header."""
    section = None
    for i, ln in enumerate(text.splitlines()):
        s = ln.strip()
        if s.startswith("%") or not s:
            continue
        head = next((h for h in HEADERS if s.startswith(h)), None)
        if head is not None:
            section = head
            yield i, ln, "header"
        elif re.match(r"(compute|retrieve)\b", s):
            section = "compute"
            yield i, ln, "label"
        else:
            yield i, ln, section


def _overloaded() -> frozenset:
    from iras.dsl.semantics import known_predicates

    names: dict[str, int] = {}
    for n, _a in known_predicates(load_rules(ROOT / "rules")):
        names[n] = names.get(n, 0) + 1
    return frozenset(n for n, k in names.items() if k > 1)


OVERLOADED = _overloaded()


def _tokens(text: str):
    """Yield (line index, section, match, depth) for every token of the term lines, the depth
    being the brackets open before it, counted across the lines of its section."""
    depth, last = 0, None
    for i, ln, sec in _sections(text):
        if sec != last or sec == "header":
            depth, last = 0, sec                 # a new section: its terms start at depth 0
        if sec == "label":
            continue
        for m in _TOKEN.finditer(ln):
            tok = m.group()
            if tok == "%":
                break
            if tok in ")]}":
                depth = max(0, depth - 1)
            yield i, sec, m, depth
            if tok in "([{":
                depth += 1


def _asked(sec: str, depth: int) -> bool:
    """A functor at this depth is a call or a condition asked for (a precondition's inside
    goal(_, _, [ ... ])); deeper, it is data in another term's arguments."""
    return depth == 0 or (sec == "preconditions:" and depth == 2)


def token_sites(text: str) -> list[tuple[int, int, int]]:
    """(line, start, end) of every token of a term line or a section header (but not the
    functor of an add-list entry: `(open)` for `gripper(open)` adds a new fluent `open`; nor
    of a compound in another term's arguments: without it, `fixture(Fixture)` is the argument
    `(Fixture)`, as valid)."""
    out = []
    for i, sec, m, depth in _tokens(text):
        ln = text.splitlines()[i]
        if ln[m.end():m.end() + 1] == "(" and m.group()[0].isalpha() and (
                sec == "add list:" or not _asked(sec, depth)):
            continue
        out.append((i, m.start(), m.end()))
    return out


def call_sites(text: str) -> list[tuple[int, int, int]]:
    """(line, start, end) of functors that are called or asked for (not the action name or
    the add list, where a new name is legitimate, nor data in another term's arguments, such
    as gripper_held_object(Holder) in an assembled/8 condition)."""
    out = []
    for i, sec, m, depth in _tokens(text):
        if sec in ("header", "action name:", "add list:", "action id:"):
            continue
        ln = text.splitlines()[i]
        if re.fullmatch(r"[a-z][A-Za-z0-9_]*", m.group()) and ln[m.end():m.end() + 1] == "(" \
                and _asked(sec, depth):
            out.append((i, m.start(), m.end()))
    return out


def bracket_lines(text: str) -> list[int]:
    return [i for i, ln, sec in _sections(text) if sec not in ("header", "label")]


def header_sites(text: str) -> list[tuple[int, int, int]]:
    out = []
    for i, ln, sec in _sections(text):
        if sec == "header":
            s = ln.strip()
            start = ln.index(s)
            out.append((i, start, start + len(s) - 1))   # the words before the ':'
    return out


def replace(text: str, line: int, start: int, end: int, new: str) -> str:
    lines = text.splitlines(keepends=True)
    ln = lines[line]
    lines[line] = ln[:start] + new + ln[end:]
    return "".join(lines)


@st.composite
def misspell(draw, word: str) -> str:
    kind = draw(st.sampled_from(["drop", "swap", "insert", "replace"]))
    i = draw(st.integers(0, len(word) - 1))
    c = draw(st.sampled_from("abcdefghijklmnopqrstuvwxyz"))
    if kind == "drop" and len(word) > 1:
        out = word[:i] + word[i + 1:]
    elif kind == "swap" and i + 1 < len(word) and word[i] != word[i + 1]:
        out = word[:i] + word[i + 1] + word[i] + word[i + 2:]
    elif kind == "insert":
        out = word[:i] + c + word[i:]
    else:
        out = word[:i] + c + word[i + 1:]
    return out if out != word else word + c


@st.composite
def mutations(draw):
    name = draw(st.sampled_from(sorted(TEXTS)))
    text = TEXTS[name]
    kind = draw(st.sampled_from(["delete", "bracket", "header", "predicate", "arity"]))
    if kind == "delete":
        line, a, b = draw(st.sampled_from(token_sites(text)))
        return name, kind, replace(text, line, a, b, " ")
    if kind == "bracket":
        line = draw(st.sampled_from(bracket_lines(text)))
        ln = text.splitlines()[line]
        pos = draw(st.integers(len(ln) - len(ln.lstrip()), len(ln)))
        br = draw(st.sampled_from("()[]{}"))
        return name, kind, replace(text, line, pos, pos, br)
    if kind == "header":
        line, a, b = draw(st.sampled_from(header_sites(text)))
        word = text.splitlines()[line][a:b]
        return name, kind, replace(text, line, a, b, draw(misspell(word)))
    sites = call_sites(text)
    line, a, b = draw(st.sampled_from(sites))
    word = text.splitlines()[line][a:b]
    if kind == "predicate":
        return name, kind, replace(text, line, a, b, draw(misspell(word)))
    assume(word not in OVERLOADED)   # another arity of it exists: the result may be valid
    # arity: add an argument, or drop the first one
    ln = text.splitlines()[line]
    if draw(st.booleans()):
        return name, kind, replace(text, line, b + 1, b + 1, "extra_arg, ")
    depth, j = 0, b + 1
    while j < len(ln):
        ch = ln[j]
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            if depth == 0:
                break
            depth -= 1
        elif ch == "," and depth == 0:
            j += 1
            break
        j += 1
    return name, kind, replace(text, line, b + 1, j, "")


def test_mutation_sites_exist():
    for text in TEXTS.values():
        assert token_sites(text) and call_sites(text) and header_sites(text)


@settings(max_examples=300, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow])
@given(mutations())
def test_every_mutation_gives_a_located_error(m):
    name, kind, text = m
    n_lines = text.count("\n") + 1
    with pytest.raises((RuleSyntaxError, RuleSemanticError)) as ei:
        load_rules(text=text, name=name, also=[HELPERS])
    e = ei.value
    assert e.path == name
    assert isinstance(e.line, int) and 1 <= e.line <= n_lines + 1, (kind, str(e))
    assert isinstance(e.column, int) and e.column >= 1, (kind, str(e))
    assert e.problems and all(p.line >= 1 and p.column >= 1 for p in e.problems)
    assert e.located().startswith(f"{name}:{e.line}:{e.column}: error: ")
    report = str(e)
    assert f"{name}:{e.line}:{e.column}: error: " in report
    assert "Traceback" not in report


_ALPHABET = st.sampled_from(list("()[]{},.:'\"`%|-_ \n\tabcXYZ019") + list(HEADERS)
                            + ["Rule:\n", "Template:\n", "Prolog:\n", "by ", "compute x:\n",
                               "goal(", "uncertainty-check(", "test(", ":-", "/*", "*/"])


@settings(max_examples=300, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(_ALPHABET, max_size=60).map("".join))
def test_any_text_loads_or_gives_a_located_error(text):
    try:
        load_rules(text=text, name="any.rules")
    except (RuleSyntaxError, RuleSemanticError) as e:
        assert isinstance(e.line, int) and e.line >= 1
        assert isinstance(e.column, int) and e.column >= 1
        assert str(e).startswith("any.rules:")
