"""The toplevel reader finds a clause's end with one token scan per line (linear in the
input), with the tokenizer's own view of quotes, 0'c, comments and symbol-char runs."""

from __future__ import annotations

import io
import subprocess
import sys
from pathlib import Path

import pytest

from iras.logic import repl_reader
from iras.logic.repl_reader import LineSource, read_clause_text

REPO = Path(__file__).resolve().parents[2]


def clauses(text: str) -> list[str]:
    src = LineSource(io.StringIO(text), io.StringIO(), interactive=False)
    out = []
    while True:
        c = read_clause_text(src)
        if c is None:
            return out
        out.append(c)


# (piped text, the clause texts read from it)
ROWS = [
    ("X = 1.\n", ["X = 1."]),
    ("X = 1. Y = 2.\n", ["X = 1.", " Y = 2."]),
    ("atom_length(abc,\nN).\n", ["atom_length(abc,\nN)."]),
    ("\n\n  \nX = 1.\n", ["X = 1."]),
    ("X = 'a. b'.\n", ["X = 'a. b'."]),
    ("X = \"a. b\".\n", ["X = \"a. b\"."]),
    ("X = 0'. .\n", ["X = 0'. ."]),
    ("X = 0'a, Y = 1.5e3.\n", ["X = 0'a, Y = 1.5e3."]),
    ("X =.. [f, a].\n", ["X =.. [f, a]."]),
    ("X = a % not the end. here\n, Y = b.\n", ["X = a % not the end. here\n, Y = b."]),
    ("X = /* a. b\n c. */ 1.\n", ["X = /* a. b\n c. */ 1."]),
    ("X = 'a\\\nb. c'.\n", ["X = 'a\\\nb. c'."]),
    ("X = 1./* c */\n", ["X = 1."]),
    ("X = 1.% c\n", ["X = 1."]),
    ("X = 'oops. Y = 2.\n", ["X = 'oops.", " Y = 2."]),  # a bad quote does not swallow input
    ("X = f(\n", ["X = f("]),  # end of input: the parser reports what is missing
]


@pytest.mark.parametrize("text,expected", ROWS)
def test_clause_ends(text, expected):
    assert clauses(text) == expected


def test_each_line_is_scanned_once(monkeypatch):
    scanned = []
    real = repl_reader.tokens

    def counting(text):
        scanned.append(len(text))
        return real(text)

    monkeypatch.setattr(repl_reader, "tokens", counting)
    body = "".join(f"{i},\n" for i in range(5000))
    text = f"X = [\n{body}0].\n"
    assert clauses(text) == [text.rstrip("\n")]
    assert sum(scanned) <= len(text) + 10  # quadratic before: each line rescanned the clause


def test_open_block_comment_rescans_from_its_start_only(monkeypatch):
    scanned = []
    real = repl_reader.tokens
    monkeypatch.setattr(repl_reader, "tokens", lambda t: scanned.append(t) or real(t))
    assert clauses("X = [1,\n2] /* a\nb\n*/, Y = 3.\n") == ["X = [1,\n2] /* a\nb\n*/, Y = 3."]
    assert scanned[2].startswith("/* a") and scanned[3].startswith("/* a")


def test_8000_piped_lines_are_read_and_answered():
    body = "".join(f"{i},\n" for i in range(8000))
    proc = subprocess.run([sys.executable, "-m", "iras.cli", "repl", "--bare"],
                          input=f"X = [\n{body}0], length(X, N), X = [_|T], T = [Y|_].\n",
                          capture_output=True, text=True, timeout=60, cwd=REPO, check=False)
    assert proc.returncode == 0
    assert "N = 8001" in proc.stdout and "Y = 1" in proc.stdout
