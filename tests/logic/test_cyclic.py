"""Cyclic terms (`X = f(X)`) end: write/print/writeq, copy_term, length, ==/compare,
term_variables, ground, the toplevel's answer. Each row runs in a child process with a time
and memory bound, because the bug these rows guard against is a walk that never ends while
memory grows; the child lowers the recursion limit to 200 (every walk is iterative)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]

CHILD = r"""
import io, json, resource, sys
resource.setrlimit(resource.RLIMIT_AS, (3 << 30, 3 << 30))
from iras.logic import Engine, PrologError
from iras.logic.writer import term_to_text
sys.setrecursionlimit(200)
out = io.StringIO()
e = Engine(output=out)
rows = []
for goal in json.loads(sys.stdin.read()):
    out.seek(0); out.truncate()
    try:
        ok = e.solve_once(e.parse_goal(goal)[0], timeout=20)  # answers stay terms
        rows.append([ok, out.getvalue()])
    except PrologError as ex:
        rows.append(["error", term_to_text(ex.term, quoted=True)])
print(json.dumps(rows))
"""

# (goal, succeeds (or "error"), text written / error text; None: not checked)
ROWS = [
    ("X = f(X), write(X)", True, "@(_S1,[_S1=f(_S1)])"),
    ("X = f(X), print(X)", True, "@(_S1,[_S1=f(_S1)])"),
    ("X = f(X, 'A'), writeq(X)", True, "@(_S1,[_S1=f(_S1,'A')])"),
    ("X = [a|X], write(X)", True, "@(_S1,[_S1=[a|_S1]])"),
    ("X = f(Y), Y = g(Y), write(X)", True, "@(f(_S1),[_S1=g(_S1)])"),
    ("X = f(X), format('~w', [X])", True, "@(_S1,[_S1=f(_S1)])"),
    ("X = f(X), write_canonical(X)", True, "@(_S1,[=(_S1,f(_S1))])"),
    ("X = f(X), copy_term(X, Y), Y = f(Z), Z == Y, write(ok)", True, "ok"),
    ("X = f(X, V), copy_term(X, Y), Y = f(_, W), W \\== V, var(W), write(ok)", True, "ok"),
    ("X = [a|X], copy_term(X, Y), Y = [a, a|T], T == Y, write(ok)", True, "ok"),
    ("X = [a|X], length(X, N)", "error", "type_error(list,_S1)"),
    ("X = [a, b|X], catch(length(X, _), error(type_error(list, _), _), write(caught))",
     True, "caught"),
    ("X = f(X), X == X, write(ok)", True, "ok"),
    ("X = f(X), Y = f(Y), X == Y, write(ok)", True, "ok"),
    ("X = f(X), Y = f(f(Y)), X == Y, write(ok)", True, "ok"),
    ("X = f(X, a), Y = f(Y, b), X == Y", False, ""),
    ("X = f(X, a), Y = f(Y, b), compare(O, X, Y), write(O)", True, "<"),
    ("X = f(X), Y = f(Y), X = Y, write(ok)", True, "ok"),
    ("X = [a|X], Y = [a, a|Y], X = Y, write(ok)", True, "ok"),
    ("X = f(X, a), Y = f(Y, b), X = Y", False, ""),
    ("X = f(X, A), Y = f(Y, 1), X = Y, write(A)", True, "1"),
    ("X = f(X, V), term_variables(X, L), L = [W], W == V, write(ok)", True, "ok"),
    ("X = f(X), Y = f(f(Y)), X =@= Y, write(ok)", True, "ok"),
    ("X = f(X, A), Y = f(Y, B), X =@= Y, X \\== Y, write(ok)", True, "ok"),
    ("X = f(X), portray_clause(X)", True, "@(_S1, [_S1=f(_S1)]).\n"),
    ("X = f(X), cyclic_term(X), \\+ acyclic_term(X), write(ok)", True, "ok"),
    ("acyclic_term(f(_, [1, 2])), \\+ cyclic_term(a), write(ok)", True, "ok"),
    ("X = f(X), catch(assertz(p(X)), error(E, _), true), write(E)", True,
     "representation_error(cyclic_term)"),
    ("X = f(X), ground(X), write(ground)", True, "ground"),
    ("X = f(X, _), ground(X)", False, ""),
    ("X = [1, 2|X], msort(X, _)", "error", "type_error(list,_S1)"),
    ("X = f(X), findall(X, true, [Y]), Y = f(Z), Z == Y, write(ok)", True, "ok"),
    ("X = f(X), atom_to_term('g(A)', T, _), T = g(X), write(T)", True,
     "@(g(_S1),[_S1=f(_S1)])"),
    # the plain fast paths are unchanged for a big finite term
    ("numlist(1, 200000, L), copy_term(L, C), length(C, N), write(N)", True, "200000"),
    ("numlist(1, 200000, L), msort(L, S), S == L, write(ok)", True, "ok"),
]


def _run(goals: list[str]) -> list:
    proc = subprocess.run([sys.executable, "-c", CHILD], check=False, input=json.dumps(goals),
                          capture_output=True, text=True, timeout=120, cwd=REPO)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return json.loads(proc.stdout)


@pytest.fixture(scope="module")
def results():
    return dict(zip((r[0] for r in ROWS), _run([r[0] for r in ROWS])))


@pytest.mark.parametrize("goal,ok,text", ROWS, ids=[r[0][:40] for r in ROWS])
def test_cyclic_rows(results, goal, ok, text):
    got_ok, got_text = results[goal]
    assert got_ok == ok, (goal, got_ok, got_text)
    if ok == "error":
        assert text in got_text, got_text
    else:
        assert got_text == text


def test_toplevel_prints_cyclic_answers_finitely():
    """The REPL's answers, as SWI-Prolog prints them."""
    text = ("X = f(X).\nX = [a|X].\nX = f(Y), Y = g(Y).\nX = f(X), Y = X.\n"
            "X = f(X, Y), Y = g(X).\n")
    proc = subprocess.run([sys.executable, "-m", "iras.cli", "repl", "--bare"], check=False,
                          input=text,
                          capture_output=True, text=True, timeout=60, cwd=REPO)
    out = proc.stdout
    for piece in ["X = f(X).", "X = [a|X].", "X = f(Y),\nY = g(Y).", "X = f(X),\nY = X.",
                  "X = f(X,g(X)),\nY = g(X)."]:
        assert piece in out, out


def test_unit_walks_under_low_recursion_limit():
    from iras.logic.cyclic import at_form, copy_cyclic, factorize, is_acyclic
    from iras.logic.terms import Struct, Var, deref, mklist
    from iras.logic.writer import term_to_text

    old = sys.getrecursionlimit()
    sys.setrecursionlimit(200)
    try:
        x = Var()
        t = Struct("f", (x, mklist(range(100000))))
        x.ref = t
        assert not is_acyclic(t) and is_acyclic(mklist(range(100000)))
        c = copy_cyclic(t, lambda v: v)
        assert c is not t and deref(c.args[0]) is c
        template, subs = factorize(t)
        assert len(subs) == 1 and is_acyclic(template) and is_acyclic(subs[0][1])
        term, names = at_form(t)
        assert term_to_text(term, var_names=names).startswith("@(_S1,[_S1=f(_S1,[0,1,2")
    finally:
        sys.setrecursionlimit(old)
