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


@pytest.mark.xfail(strict=False, reason="issue 13")
def test_no_action_names():
    found = hits(action_names())
    assert not found, f"{len(found)} action names in iras/:\n" + "\n".join(found)
