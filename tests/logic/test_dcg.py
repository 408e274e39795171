"""DCG translation, phrase/2,3 and expand_term/2 against SWI-Prolog 9.0.4 (issue 19 item 1).

The expected texts were produced once by swipl (dcg_translate_rule/2, then numbervars and
format ~q); swipl is not needed to run these tests.
"""

from __future__ import annotations

import io

import pytest

from iras.logic.engine import Engine
from iras.logic.errors import PrologError

# (rule, SWI-Prolog's translation printed with numbervars + ~q)
TRANSLATIONS = [
    ('(a --> b, c)',
     'a(A,B):-b(A,C),c(C,B)'),
    ('(a --> [x])',
     'a(A,B):-A=[x|B]'),
    ('(a --> [x], b)',
     'a(A,B):-A=[x|C],b(C,B)'),
    ('(a --> b, [x])',
     'a(A,B):-b(A,C),C=[x|B]'),
    ('(a --> [])',
     'a(A,B):-A=B'),
    ('(a --> "ab")',
     'a(A,B):-A=[97,98|B]'),
    ('(a(X) --> {X = 1}, !)',
     'a(A,B,C):-(A=1,D=B),!,C=D'),
    ('(a --> !, b)',
     'a(A,B):-(!,C=A),b(C,B)'),
    ('(a --> \\+ b, c)',
     'a(A,B):-(\\+b(A,C),D=A),c(D,B)'),
    ('(a --> (b ; c))',
     'a(A,B):-b(A,B);c(A,B)'),
    ('(a --> (b -> c ; d))',
     'a(A,B):-b(A,C)->c(C,B);d(A,B)'),
    ('(a --> (b | c))',
     'a(A,B):-b(A,B);c(A,B)'),
    ('(a --> call(f, x), call(g))',
     'a(A,B):-call(f,x,A,C),call(g,C,B)'),
    ('(a, [p] --> b)',
     'a(A,B):-b(A,C),B=[p|C]'),
    ('(a, "pq" --> b, [x])',
     'a(A,B):-(b(A,C),C=[x|D]),B=[112,113|D]'),
    ('(a --> X)',
     'a(A,B):-phrase(C,A,B)'),
    ('(a --> {})',
     'a(A,A):-true'),
    ('(a --> b, {c}, d)',
     'a(A,B):-b(A,C),(c,D=C),d(D,B)'),
    ('(a --> [x|Y], Y)',
     "a(A,B):-'$append'([x|C],D,A),phrase(C,D,B)"),
    ('(a --> m:b)',
     'a(A,B):-m:b(A,B)'),
    ('(a --> (b *-> c ; d))',
     'a(A,B):-b(A,C)*->c(C,B);d(A,B)'),
    ('(a --> [x], !, [y])',
     'a(A,B):-A=[x|C],(!,D=C),D=[y|B]'),
    ('(a --> {b}, [x])',
     'a(A,B):-(b,C=A),C=[x|B]'),
    ('(a --> \\+ [x])',
     'a(A,B):- \\+A=[x|C],B=A'),
    ('(a --> (b, c ; [])) ',
     'a(A,B):-b(A,C),c(C,B);A=B'),
    ('(x:a --> b)',
     'x:a(A,B):-b(A,B)'),
]

GRAMMAR = """greeting --> [hello], name.
name --> [world].
name --> [prolog].
ab --> [].
ab --> [a], ab, [b].
look, [X] --> [X].
anything([]) --> [].
anything([H|T]) --> [H], anything(T).
twice(G) --> call(G), call(G).
x --> "x".
"""

# (goal, SWI-Prolog's verdict: yes / no / the error's formal term)
PHRASES = [
    ('phrase(greeting, [hello, world])', 'yes'),
    ('phrase(greeting, [hello, X])', 'yes'),
    ('phrase(ab, [a,a,b,b])', 'yes'),
    ('phrase(ab, [a,b,b])', 'no'),
    ('phrase(look, [q], R)', 'yes'),
    ('(phrase(look, [q], R2), R2 == [q])', 'yes'),
    ('findall(A-B, phrase((anything(A), anything(B)), [1,2]), L)', 'yes'),
    ('(findall(A-B, phrase((anything(A), anything(B)), [1,2]), L2), length(L2, 3))', 'yes'),
    ('phrase(twice(x), "xx")', 'yes'),
    ('phrase(1, _)', 'type_error(callable,1)'),
    ('phrase(_, [])', 'instantiation_error'),
    ('phrase(greeting, foo)', 'type_error(list,foo)'),
    ('phrase(greeting, [hello|foo])', 'no'),
    ('phrase(greeting, [hello,world], bar)', 'type_error(list,bar)'),
    ('phrase(([a];[b]), [b])', 'yes'),
    ('phrase(\\+ [a], [b], R3)', 'yes'),
    ('dcg_translate_rule((_ --> a), _)', 'instantiation_error'),
    ('dcg_translate_rule((1 --> a), _)', 'type_error(callable,1)'),
    ('dcg_translate_rule((a --> 1), _)', 'type_error(callable,1)'),
    ('dcg_translate_rule((a, b --> c), _)', 'yes'),
    ('phrase([], [])', 'yes'),
    ('phrase({true}, [])', 'yes'),
    ('phrase(!, [])', 'yes'),
]

SHOW = "t(G) :- catch((G -> R = yes ; R = no), error(E, _), R = E), numbervars(R, 0, _), format(\"~q\", [R]).\n"


def _run(e, out, goal):
    out.seek(0)
    out.truncate()
    e.once(goal)
    return out.getvalue()


@pytest.fixture(scope="module")
def engine():
    out = io.StringIO()
    e = Engine(output=out)
    e.consult_text(GRAMMAR + SHOW)
    return e, out


@pytest.mark.parametrize(("rule", "expected"), TRANSLATIONS)
def test_translation_is_swi(engine, rule, expected):
    e, out = engine
    goal = f"R = ({rule}), dcg_translate_rule(R, C), numbervars(C, 0, _), format(\"~q\", [C])"
    assert _run(e, out, goal) == expected


@pytest.mark.parametrize(("goal", "expected"), PHRASES)
def test_phrase_is_swi(engine, goal, expected):
    e, out = engine
    assert _run(e, out, f"t(({goal}))") == expected


EXPANSION = """
term_expansion(double(X), [X, X]).
term_expansion(gen(N), Cs) :- findall(num(I), between(1, N, I), Cs).
goal_expansion(old(X), new(X)).
goal_expansion(old(A, B), new(A, B)).
double(fact(1)).
gen(3).
new(S0, S) :- S0 = [n|S].
new(_).
r --> old.
p(X) :- old(X).
"""

# (goal, SWI-Prolog's printed answer)
EXPANDED = [
    ("findall(X, fact(X), L), print(L)", "[1,1]"),
    ("findall(I, num(I), L), print(L)", "[1,2,3]"),
    ("phrase(r, [n]), print(yes)", "yes"),  # goal_expansion saw the translated body
    ("p(Y), print(Y)", "_"),
    ("expand_term(double(a), E), print(E)", "[a,a]"),
    ("expand_term((q --> old), E), numbervars(E, 0, _), print(E)", "q(A,B):-new(A,B)"),
    ("expand_term(plain, E), print(E)", "plain"),
    ("expand_goal((old(1), \\+ old(2)), E), print(E)", "new(1),\\+new(2)"),
]


@pytest.mark.parametrize(("goal", "expected"), EXPANDED)
def test_expansion_hooks(goal, expected):
    out = io.StringIO()
    e = Engine(output=out)
    e.consult_text(EXPANSION)
    got = _run(e, out, goal)
    assert got.startswith("_") if expected == "_" else got == expected


def test_consulted_grammar_runs(engine):
    e, _ = engine
    sols = list(e.query("phrase((anything(A), anything(B)), [1, 2])"))
    assert [(s["A"], s["B"]) for s in sols] == [([], [1, 2]), ([1], [2]), ([1, 2], [])]


def test_bad_rule_is_reported_and_the_rest_loads(capsys):
    e = Engine()
    e.consult_text("ok --> [a].\n1 --> [b].\nalso --> [c].\n")
    assert "type_error(callable,1)" in capsys.readouterr().err.replace(" ", "")
    assert e.once("phrase(ok, [a]), phrase(also, [c])") == {}


def test_translation_errors():
    e = Engine()
    for goal, formal in (("dcg_translate_rule((_ --> a), _)", "instantiation_error"),
                         ("dcg_translate_rule((a --> 7), _)", "type_error")):
        with pytest.raises(PrologError, match=formal):
            e.once(goal)
