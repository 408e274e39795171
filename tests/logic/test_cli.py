"""`iras query` exit codes and output (subprocess, as a user runs it)."""

from __future__ import annotations

import subprocess
import sys

import pytest

pytest.importorskip("iras.logic.engine")

from iras.logic import repl


def run(*args, timeout=60):
    p = subprocess.run([sys.executable, "-m", "iras.cli", "query", *args], capture_output=True,
                       text=True, timeout=timeout, check=False)
    return p.returncode, p.stdout, p.stderr


def test_query_in_process(capsys):
    try:
        rc = repl.query_main(["member(X, [a,b,c])", "--limit", "2"])
    except ImportError as e:
        pytest.skip(f"engine not importable: {e}")
    out = capsys.readouterr().out.splitlines()
    assert rc == 0 and out == ["X = a", "X = b"]


ROWS = [
    (["member(X, [a,b])"], 0, ["X = a", "X = b"]),
    (["true"], 0, ["true"]),
    (["fail"], 1, []),
    (["X = f(Y, Y), Y = 1"], 0, ["X = f(1,1), Y = 1"]),
    (["between(1, inf, X)", "--limit", "3"], 0, ["X = 1", "X = 2", "X = 3"]),
]


@pytest.mark.parametrize("args,code,lines", ROWS)
def test_query_rows(args, code, lines):
    rc, out, err = run(*args)
    assert rc == code, err
    assert out.splitlines() == lines


@pytest.mark.parametrize("args,needle", [
    (["X is foo + 1"], "type_error"),
    (["foo("], "iras query:"),
    (["-f", "/nonexistent/file.pl", "true"], "iras query:"),
    (["repeat, fail", "--timeout", "0.5"], "iras query:"),
])
def test_query_errors_exit_2_one_line(args, needle):
    rc, out, err = run(*args)
    assert rc == 2
    assert needle in err and len(err.strip().splitlines()) == 1, err


def test_query_with_file(tmp_path):
    f = tmp_path / "p.pl"
    f.write_text("p(1). p(2). p(3).\n")
    rc, out, _ = run("-f", str(f), "p(X), X > 1")
    assert rc == 0 and out.splitlines() == ["X = 2", "X = 3"]
