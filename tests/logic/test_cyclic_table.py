"""Every built-in of issue 19 item 3 ends on cyclic terms, as in SWI-Prolog 9.0.4 (each row's
text is what swipl prints for it, its `S_1` written `_S1` here).

The rows run in one child process; each row runs under the engine's own limits (a time limit
of 5 s and 10**6 inferences: a walk that never ends is stopped by them and the row fails with
resource_error), and the child's address space is bounded. The subprocess timeout is only a
safety net for a walk the limits do not reach.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from iras.logic import CyclicTermError, Engine, PrologError

REPO = Path(__file__).resolve().parents[2]

CHILD = r"""
import io, json, resource, sys
resource.setrlimit(resource.RLIMIT_AS, (3 << 30, 3 << 30))
from iras.logic import Engine, PrologError
from iras.logic.writer import term_to_text
sys.setrecursionlimit(300)
out = io.StringIO()
e = Engine(output=out)
e.consult_text("w :- write(ok).")
rows = []
for goal in json.loads(sys.stdin.read()):
    out.seek(0); out.truncate()
    try:
        ok = e.solve_once(e.parse_goal(goal)[0], timeout=5, max_inferences=10**6)
        rows.append(out.getvalue() if ok else "failed")
    except PrologError as ex:
        rows.append("ex(" + term_to_text(ex.term, quoted=True) + ")")
    e.once("set_prolog_flag(occurs_check, false)")
print(json.dumps(rows))
"""

# (goal, what it writes: the text SWI-Prolog 9.0.4 writes for it)
ROWS = [
    ('X = f(X), X == X, write(ok)', 'ok'),
    ('X = f(X, a), Y = f(Y, a), X == Y, write(ok)', 'ok'),
    ('X = f(X, a), Y = f(Y, b), compare(O, X, Y), write(O)', '<'),
    ('X = f(X), compare(O, X, f(f(X))), write(O)', '='),
    ('X = f(X), X @< g(a), write(ok)', 'ok'),
    ('X = f(X), copy_term(X, Y), Y = f(Z), Z == Y, write(ok)', 'ok'),
    ('X = f(X, V), copy_term(X, Y), Y = f(_, W), W \\== V, write(ok)', 'ok'),
    ('X = f(X, V, W), term_variables(X, L), length(L, N), write(N)', '2'),
    ('X = f(X, V), term_variables(X, L, T), T = [], length(L, N), write(N)', '1'),
    ('X = f(X), write(X)', '@(_S1,[_S1=f(_S1)])'),
    ('X = f(X), print(X)', '@(_S1,[_S1=f(_S1)])'),
    ('X = f(X), writeq(X)', '@(_S1,[_S1=f(_S1)])'),
    ('X = [a|X], write(X)', '@(_S1,[_S1=[a|_S1]])'),
    ('X = f(X), ground(X), write(ok)', 'ok'),
    ('X = f(X, _), \\+ ground(X), write(ok)', 'ok'),
    ('X = f(X), \\+ acyclic_term(X), write(ok)', 'ok'),
    ('X = f(X), cyclic_term(X), write(ok)', 'ok'),
    ('\\+ cyclic_term(f(a)), acyclic_term(f(_)), write(ok)', 'ok'),
    ('X = f(X), \\+ unify_with_occurs_check(Y, f(Y)), unify_with_occurs_check(X, f(X)), write(ok)', 'ok'),
    ('X = f(X), X =.. [F, A], F == f, A == X, write(ok)', 'ok'),
    ('X = f(X), functor(X, N, A), write(N/A)', 'f/1'),
    ('X = f(X, Y), numbervars(X, 0, E), write(E)', '1'),
    ('X = f(X), term_to_atom(X, A), atom_length(A, N), N > 0, write(ok)', 'ok'),
    ('X = f(X), catch(assertz(p(X)), error(E, _), true), write(E)', 'representation_error(cyclic_term)'),
    ('X = f(X), catch(asserta(p(X)), error(E, _), true), write(E)', 'representation_error(cyclic_term)'),
    ('X = f(X), catch(assertz((q :- X)), error(E, _), true), write(E)', 'representation_error(cyclic_term)'),
    ('X = f(X), findall(X, true, [Y]), Y = f(Z), Z == Y, write(ok)', 'ok'),
    ('X = f(X), bagof(Y, member(Y, [X]), [Z]), Z == X, write(ok)', 'ok'),
    ('X = f(X), Y = f(Y), setof(Z, member(Z, [X, Y]), L), length(L, N), write(N)', '1'),
    ('X = f(X), msort([X, a, X], L), length(L, N), write(N)', '3'),
    ('X = f(X), sort([X, X], L), length(L, N), write(N)', '1'),
    ('X = f(X), Y = f(f(Y)), X =@= Y, write(ok)', 'ok'),
    ('X = f(X), X = f(f(X)), write(ok)', 'ok'),
    ('X = f(X), Y = f(Y), X = Y, write(ok)', 'ok'),
    ('X = f(X), \\+ X \\= f(X), write(ok)', 'ok'),
    ('X = f(X), unifiable(X, f(Y), U), write(ok)', 'ok'),
    ('X = f(X), ?=(X, X), write(ok)', 'ok'),
    ('X = f(X), dif(X, f(a)), write(ok)', 'ok'),
    ('X = f(X), nb_setval(k, X), nb_getval(k, Y), Y = f(Z), Z == Y, write(ok)', 'ok'),
    ('X = [a|X], catch(length(X, _), error(E, _), true), E = type_error(_, _), write(ok)', 'ok'),
    ('X = [a|X], catch(memberchk(b, X), error(E, _), true), E = type_error(_, _), write(ok)', 'ok'),
    ('X = [a|X], catch(msort(X, _), error(E, _), true), E = type_error(_, _), write(ok)', 'ok'),
    ('X = [a|X], catch(sort(X, _), error(E, _), true), E = type_error(_, _), write(ok)', 'ok'),
    ('X = [a|X], catch(atom_codes(_, X), error(E, _), true), E = type_error(_, _), write(ok)', 'ok'),
    ("X = [0'a|X], catch(atom_codes(_, X), error(E, _), true), E = type_error(_, _), write(ok)", 'ok'),
    ('X = [a|X], catch(atom_chars(_, X), error(E, _), true), E = type_error(_, _), write(ok)', 'ok'),
    ('X = [a|X], catch(atomic_list_concat(X, _), error(E, _), true), E = type_error(_, _), write(ok)', 'ok'),
    ("X = [0'1|X], catch(number_codes(_, X), error(E, _), true), E = type_error(_, _), write(ok)", 'ok'),
    ('X = [a|X], catch(sum_list(X, _), error(E, _), true), E = type_error(_, _), write(ok)', 'ok'),
    ('X = [a|X], catch(keysort(X, _), error(E, _), true), E = type_error(_, _), write(ok)', 'ok'),
    ('X = [a|X], catch(list_to_set(X, _), error(E, _), true), E = type_error(_, _), write(ok)', 'ok'),
    ('X = [a|X], catch(string_codes(_, X), error(E, _), true), E = type_error(_, _), write(ok)', 'ok'),
    ('X = [a|X], nth0(5, X, E), write(E)', 'a'),
    ('X = [a|X], \\+ is_list(X), write(ok)', 'ok'),
    ('X = [a|X], format("~w", X)', '@(_S1,[_S1=[a|_S1]])'),
    ('X = f(X), format("~w ~q", [X, X])', '@(_S1,[_S1=f(_S1)]) @(_S1,[_S1=f(_S1)])'),
    ('X = f(X), copy_term_nat(X, Y), Y = f(Z), Z == Y, write(ok)', 'ok'),
    ('X = f(X), tab(1), write(ok)', ' ok'),
    ("X = f(X), Y = f(Y), set_prolog_flag(occurs_check, error), X = Y, X = f(X), write(ok)",
     "ok"),
    ("X = f(X), set_prolog_flag(occurs_check, true), unify_with_occurs_check(X, f(X)), w",
     "ok"),
]


@pytest.fixture(scope="module")
def results():
    goals = [r[0] for r in ROWS]
    proc = subprocess.run([sys.executable, "-c", CHILD], check=False, input=json.dumps(goals),
                          capture_output=True, text=True, timeout=120, cwd=REPO)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return dict(zip(goals, json.loads(proc.stdout)))


@pytest.mark.parametrize("goal,text", ROWS, ids=[r[0][:50] for r in ROWS])
def test_cyclic_table(results, goal, text):
    assert results[goal] == text


CONVERSIONS = ["X = f(X)", "X = [a|X]", "X = [X]", "X = [a, [b|Y]], Y = [X]",
               "X = g(1, [f(X)])", "numlist(1, 70000, L), X = [L|X]"]


@pytest.mark.parametrize("goal", CONVERSIONS)
def test_converting_a_cyclic_answer_to_python_raises(goal):
    e = Engine()
    with pytest.raises(CyclicTermError, match="cyclic term has no Python value") as info:
        e.once(goal, timeout=5)
    assert isinstance(info.value, PrologError)
    assert "representation_error" in repr(info.value.term)


def test_cyclic_answers_stay_terms_through_query_terms():
    e = Engine()
    (sol,) = list(e.query_terms("X = f(X)", timeout=5))
    x = sol["X"]
    assert x.name == "f" and x.args[0] is x
    assert e.once("X = [1, [2, 3]], Y = f(a)")["X"] == [1, [2, 3]]


def test_a_foreign_predicate_given_a_cyclic_term_raises_a_catchable_error():
    e = Engine()
    e.register("py_len", 2, lambda x, _n: len(str(x)))
    goal = ("X = f(X), catch(py_len(X, _), error(representation_error(cyclic_term), _), "
            "R = caught)")
    (sol,) = list(e.query_terms(goal, timeout=5))
    assert sol["R"] == "caught"
    assert e.once("py_len(f(a), N)") is not None
