"""No part, fixture or mate name (nor, for issue 13, an action name) in the code of iras/.

The names come from the kb (parts, fixtures, mates, fixturing entries) and the shipped rules;
every iras/**/*.py outside iras/kb is tokenized, and a NAME or STRING token (docstrings and
comments left out) that is such a name, or holds it as a word (words split at `_`, at
non-letters and at camelCase humps), is a hit reported as file:line.
"""

from __future__ import annotations

import io
import re
import token
import tokenize
from pathlib import Path

import pytest

from iras.dsl.loader import load_rules
from iras.kb.loader import load_kb

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "iras"
# NAME and STRING tokens; from Python 3.12 an f-string's literal text is FSTRING_MIDDLE
_TEXT = {token.NAME, token.STRING} | ({token.FSTRING_MIDDLE} if hasattr(token, "FSTRING_MIDDLE")
                                      else set())
_HUMP = re.compile(r"[A-Z]+(?![a-z])|[A-Z]?[a-z]+|[0-9]+")


def words(text: str) -> tuple[str, ...]:
    """Return the lower-case words of an identifier or string: snake_case, camelCase, digits."""
    return tuple(w.lower() for w in _HUMP.findall(text))


def holds(haystack: tuple[str, ...], needle: tuple[str, ...]) -> bool:
    """Return True if `needle` occurs in `haystack` as a run of whole words."""
    n = len(needle)
    return n > 0 and any(haystack[i:i + n] == needle for i in range(len(haystack) - n + 1))


def kb_names() -> set[str]:
    """Return the part, fixture, mate and fixturing names of the shipped kb."""
    kb = load_kb()
    fixtures = getattr(kb, "fixtures", None)
    names = set(kb.parts) | set(kb.mates) | set(kb.fixturing)
    names |= set(fixtures) if fixtures is not None else {"clamp"}
    names |= {fx["fixture"] for fx in kb.fixturing.values() if "fixture" in fx}
    return names


def action_names() -> set[str]:
    """Return the names of the shipped rules' actions."""
    return {a.name for a in load_rules(check=False).actions}


def _docstring_lines(source: str) -> set[int]:
    """Return the first lines of the STRING tokens that are docstrings."""
    import ast
    out = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant) \
                    and isinstance(body[0].value.value, str):
                out.add(body[0].lineno)
    return out


# tokens that hold a kb name as a plain word of another trade, with the reason: the Prolog
# engine (iras/logic knows nothing of robots) has block comments and memory blocks
NOT_NAMES = {
    ("iras/logic/", "BLOCK_COMMENT"): "a Prolog /* block comment */",
    ("iras/logic/", "unterminated block comment"): "a Prolog /* block comment */",
    ("iras/logic/", "BLOCK_BYTES"): "the engine's memory accounting",
}


def _not_a_name(rel: str, text: str) -> bool:
    text = text.strip("'\"")
    return any(rel.startswith(prefix) and text == tok for prefix, tok in NOT_NAMES)


def code_files() -> list[Path]:
    """Return every iras/**/*.py outside iras/kb."""
    return sorted(p for p in PACKAGE.rglob("*.py") if (PACKAGE / "kb") not in p.parents)


def hits(names: set[str], files: list[Path] | None = None) -> list[str]:
    """Return 'path:line: token' for every code token that names one of `names`."""
    needles = {n: words(n) for n in names}
    out = []
    for path in code_files() if files is None else files:
        source = path.read_text(encoding="utf-8")
        docs = _docstring_lines(source)
        for tok in tokenize.generate_tokens(io.StringIO(source).readline):
            if tok.type == token.STRING and tok.start[0] in docs:
                continue
            if tok.type not in _TEXT:
                continue
            ws = words(tok.string)
            found = sorted(n for n, w in needles.items() if holds(ws, w))
            if found:
                rel = path.relative_to(ROOT).as_posix()
                if _not_a_name(rel, tok.string):
                    continue
                out.append(f"{rel}:{tok.start[0]}: {tok.string[:60]} ({', '.join(found)})")
    return out


# the matcher itself: (token text, name, hit?)
MATCHES = [
    ("block", "block", True),
    ("_clamp_from_offset", "clamp", True),
    ("blockFromPeg", "peg", True),
    ("'peg_in_hole'", "peg_in_hole", True),
    ("pegs_in_holes", "peg_in_hole", False),
    ("blocking", "block", False),
    ("unblock", "block", False),
    ("holder_from_inserted", "block", False),
    ("f'{part}_s1'", "peg", False),
]


@pytest.mark.parametrize("text, name, hit", MATCHES)
def test_matcher(text, name, hit):
    assert holds(words(text), words(name)) is hit


def test_matcher_skips_docstrings_and_comments(tmp_path):
    src = tmp_path / "m.py"
    src.write_text('"""A block."""\n# the peg\ndef f():\n    """Grip the peg."""\n'
                   '    return "clamp"\n', encoding="utf-8")
    assert [h.split(": ", 1)[1] for h in _hits_in(src, {"block", "peg", "clamp"})] == [
        '"clamp" (clamp)']


def _hits_in(path: Path, names: set[str]) -> list[str]:
    global ROOT
    old, ROOT = ROOT, path.parent
    try:
        return hits(names, [path])
    finally:
        ROOT = old


def test_kb_names_are_found():
    names = kb_names()
    assert names and all(words(n) for n in names)


def test_no_part_fixture_or_mate_names():
    found = hits(kb_names())
    assert not found, f"{len(found)} part/fixture/mate names in iras/:\n" + "\n".join(found)


# -- action names (issue 13) -----------------------------------------------------------------
# "fixture", "locate", "putdown" are ordinary words of geometry and vision code (a fixture, a
# locator, a putdown spot): an action name is one only where the code names an ACTION with it:
#   - a string literal that is the name (`kind == "pickup"`, `source="locate"`);
#   - a string holding an action term, `pickup(` (a log line that writes the action itself);
#   - an identifier or string `_do_<name>` (a handler named after its action).
# A string that is also a word of the rules' vocabulary with another meaning (a predicate of
# iras.dsl.vocabulary, e.g. the kb's fixture/1; a registered primitive, e.g. push) or of the
# kinds of iras.dsl.argkinds is that word, not the action; and these, for the reason given:
NOT_ACTIONS = {
    ("iras/vision/cli.py", "locate"): "the `iras vision locate` subcommand",
    ("iras/geometry/regrasp_graph.py", "putdown"): "a field of the kb/regrasp/*.json files (the "
                                                   "putdown spot of G*)",
}
_FIELD = re.compile(r"\{[^{}]*\}")
_QUOTES = re.compile(r"^[rbfuRBFU]*('\'\'|\"\"\"|'|\")|('\'\'|\"\"\"|'|\")$")


def other_words() -> set[str]:
    """The vocabulary's predicate names, the primitives' names and the argument kinds."""
    from iras.dsl import argkinds, vocabulary
    from iras.execution.primitives import PRIMITIVES

    tables = (vocabulary.FOREIGN, vocabulary.STATE, vocabulary.KB_FACTS, vocabulary.ACTION_FACTS,
              argkinds.KINDS)
    return {k[0] for t in tables for k in t} | set(PRIMITIVES) | {
        argkinds.PART, argkinds.GRASP, argkinds.POSE, argkinds.FIXTURE, argkinds.VECTOR,
        argkinds.TRANSFORM}


def names_an_action(kind: int, text: str, name: str, other: set[str]) -> bool:
    """Whether a NAME or STRING token's text names the action `name` (the rules above)."""
    if kind == token.NAME:
        return text == f"_do_{name}"
    body = _QUOTES.sub("", text)
    if text.lstrip("rbuRBU").startswith(("f", "F")):
        body = _FIELD.sub("", body)          # the literal text, not the replacement fields
    if body == f"_do_{name}":
        return True
    if name in other:
        return False
    return body == name or re.search(rf"(?<![A-Za-z0-9_]){re.escape(name)}\(", body) is not None


def action_hits(names: set[str], files: list[Path] | None = None) -> list[str]:
    """Return 'path:line: token' for every code token that names one of the actions."""
    other = other_words()
    out = []
    for path in code_files() if files is None else files:
        source = path.read_text(encoding="utf-8")
        docs = _docstring_lines(source)
        rel = path.relative_to(ROOT).as_posix()
        for tok in tokenize.generate_tokens(io.StringIO(source).readline):
            if tok.type not in (token.NAME, token.STRING) or (
                    tok.type == token.STRING and tok.start[0] in docs):
                continue
            found = sorted(n for n in names if names_an_action(tok.type, tok.string, n, other)
                           and (rel, n) not in NOT_ACTIONS)
            if found:
                out.append(f"{rel}:{tok.start[0]}: {tok.string[:60]} ({', '.join(found)})")
    return out


# (token text, action name, names it?)
ACTION_MATCHES = [
    ('"pickup"', "pickup", True),
    ("'putdown'", "putdown", True),
    ('f"[recover] locate({part}) again"', "locate", True),
    ('"_do_unfixture"', "unfixture", True),
    ("_do_assemble", "assemble", True),
    ('"fixture"', "fixture", False),                  # the kb's fixture/1, a kind
    ('"fixture(Name)"', "fixture", False),
    ('"push"', "push", False),                        # the primitive
    ("fixture_pose", "fixture", False),
    ("locate_part", "locate", False),
    ("putdown_spot", "putdown", False),
    ('"putdown_x"', "putdown", False),
    ('"the locate request asked for nothing"', "locate", False),
    ('f"{self.assemble(items)}"', "assemble", False),  # a method call in a replacement field
    ('"putdowns"', "putdown", False),
]


@pytest.mark.parametrize("text, name, hit", ACTION_MATCHES)
def test_action_matcher(text, name, hit):
    kind = token.STRING if text[0] in "'\"f" and not text.startswith("fix") else token.NAME
    assert names_an_action(kind, text, name, other_words()) is hit


def test_the_action_names_come_from_the_rules():
    names = action_names()
    assert {"pickup", "locate", "putdown"} <= names     # the shipped rules, read now


def test_no_action_names():
    found = action_hits(action_names())
    assert not found, f"{len(found)} action names in iras/:\n" + "\n".join(found)


def test_an_action_name_put_back_is_found(tmp_path):
    src = tmp_path / "m.py"
    src.write_text('def f(a):\n    """Run a pickup."""\n    return a.kind == "pickup"\n',
                   encoding="utf-8")
    global ROOT
    old, ROOT = ROOT, tmp_path
    try:
        assert [h.split(": ", 1)[1] for h in action_hits({"pickup"}, [src])] == [
            '"pickup" (pickup)']
    finally:
        ROOT = old
