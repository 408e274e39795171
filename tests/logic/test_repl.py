"""The toplevel driven through piped stdin (`iras repl`), in process and as a subprocess."""

from __future__ import annotations

import io
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

pytest.importorskip("iras.logic.engine")

from iras.logic import repl

REPO = Path(__file__).resolve().parents[2]


def engine_or_skip():
    try:
        return repl.new_engine()
    except ImportError as e:  # the engine is still landing
        pytest.skip(f"engine not importable: {e}")


def session(text: str, files=()) -> str:
    e = engine_or_skip()
    for f in files:
        e.consult(str(f))
    out = io.StringIO()
    rc = repl.run_toplevel(e, stdin=io.StringIO(text), stdout=out, interactive=False)
    return out.getvalue(), rc


ROWS = [
    ("X = f(Y).\n", ["X = f(Y)."]),
    ("member(X, [a,b]).\n;\n;\n", ["X = a ;", "X = b ;", "false."]),
    ("member(X, [a,b]).\n;\n", ["X = a ;", "X = b."]),
    ("member(X, [a,b]).\n\n", ["X = a."]),
    ("true.\n", ["true."]),
    ("fail.\n", ["false."]),
    ("X = Y.\n", ["X = Y."]),
    ("atom_length(abc,\nN).\n", ["|    ", "N = 3."]),
    ("X is foo + 1.\n", ["Warning:", "goal raised exception:", "type_error(evaluable,foo/0)"]),
    ("X = \"ab\".\n", ["X = [97,98]."]),
    ("X = 1. Y = 2.\n", ["X = 1.", "Y = 2."]),
    ("X = (a :- b, c), Y = 1 + 2.\n", ["X = (a:-b,c),", "Y = 1+2."]),
    ("op(700, xfx, ===>). X = (a ===> b).\n", ["true.", "X = (a===>b)."]),
]


@pytest.mark.parametrize("text,expected", ROWS)
def test_toplevel_rows(text, expected):
    out, rc = session(text)
    assert rc == 0
    pos = 0
    for piece in expected:
        i = out.find(piece, pos)
        assert i >= 0, (piece, out)
        pos = i + len(piece)


def test_error_is_one_line_and_session_continues():
    out, _ = session("X is 1/0.\nY = 2.\n")
    warn = [ln for ln in out.splitlines() if "Warning:" in ln]
    assert len(warn) == 1 and "zero_divisor" in warn[0]
    assert "Y = 2." in out


def test_non_reply_line_is_the_next_query():
    out, _ = session("member(X, [a,b]).\nY = 1.\n")
    assert "X = a." in out and "Y = 1." in out


def test_consult_and_halt(tmp_path):
    f = tmp_path / "fam.pl"
    f.write_text("parent(tom, bob).\nparent(bob, ann).\n"
                 "grand(X, Z) :- parent(X, Y), parent(Y, Z).\n")
    out, rc = session(f"['{f}'].\ngrand(tom, W).\nhalt.\nX = never.\n")
    assert "W = ann." in out and "never" not in out and rc == 0
    out, rc = session("consult('/nonexistent/x.pl').\n")
    assert "false." in out


def test_syntax_error_reported():
    out, _ = session("foo(.\nX = 1.\n")
    assert "syntax error" in out and "X = 1." in out


def _iras_cmd():
    return [sys.executable, "-m", "iras.cli"]


def test_repl_subprocess_piped():
    p = subprocess.run([*_iras_cmd(), "repl"], input="X is 6*7.\nhalt.\n", capture_output=True,
                       text=True, timeout=60, check=False)
    assert p.returncode == 0, p.stderr
    assert "X = 42." in p.stdout


def test_repl_subprocess_eof_exits():
    p = subprocess.run([*_iras_cmd(), "repl"], input="Y = 1.\n", capture_output=True, text=True,
                       timeout=60, check=False)
    assert p.returncode == 0 and "Y = 1." in p.stdout


@pytest.mark.skipif(shutil.which("tmux") is None, reason="tmux not installed")
def test_repl_in_tmux(tmp_path):
    name = f"iras-test-{os.getpid()}"
    cmd = f"env HOME={tmp_path} " + " ".join(_iras_cmd()) + " repl"
    subprocess.run(["tmux", "new-session", "-d", "-s", name, "-x", "120", "-y", "40", cmd],
                   check=True)
    try:
        def send(keys):
            subprocess.run(["tmux", "send-keys", "-t", name, *keys], check=True)

        time.sleep(3)
        send(["member(X, [a,b]).", "Enter"])
        time.sleep(1.5)
        send(["\\;"])  # a bare ';' would be tmux's command separator
        time.sleep(1.5)
        send(["Enter"])  # stop after X = b
        time.sleep(0.5)
        send(["repeat, fail.", "Enter"])
        time.sleep(1.5)
        send(["C-c"])
        time.sleep(1.5)
        send(["Y = 7.", "Enter"])
        time.sleep(1.5)
        send(["Enter"])
        time.sleep(0.5)
        screen = subprocess.run(["tmux", "capture-pane", "-p", "-t", name], capture_output=True,
                                text=True, check=False).stdout
        assert "Execution Aborted" in screen and "Y = 7" in screen, screen
        send(["halt.", "Enter"])
        time.sleep(1.5)
        assert "X = a ;" in screen and "X = b" in screen, screen
        assert "member(X, [a,b])." in (tmp_path / ".iras_history").read_text()
    finally:
        subprocess.run(["tmux", "kill-session", "-t", name], check=False)


def test_repl_file_with_syntax_error_loads_the_rest(tmp_path):
    f = tmp_path / "bad.pl"
    f.write_text("good(1).\nbad( :- .\ngood(2).\n")
    p = subprocess.run([*_iras_cmd(), "repl", str(f)], input="good(X).\n;\n;\n",
                       capture_output=True, text=True, timeout=60, check=False)
    assert p.returncode == 0
    assert "bad.pl:2:" in p.stderr and len(p.stderr.strip().splitlines()) == 1, p.stderr
    assert "X = 1 ;" in p.stdout and "X = 2 ;" in p.stdout and "false." in p.stdout
