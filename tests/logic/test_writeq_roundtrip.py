"""writeq output reads back to an equal term, over random terms and random operator tables
(issue 19 item 6), and the ISO reader cases of the WG17 table the engine got wrong."""

from __future__ import annotations

import contextlib
import io

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from iras.logic.builtins.order import compare_terms
from iras.logic.engine import Engine
from iras.logic.errors import PrologError, PrologSyntaxError
from iras.logic.ops import OpTable
from iras.logic.reader import Reader
from iras.logic.terms import Struct, mklist
from iras.logic.writer import term_to_text

OPS = ["p", "q", "r", "-", "\\+", "=", ":-", ";", "^", "dynamic", "xx", "**"]
NAMES = OPS + ["a", "[]", "{}", "'", "x y", "Ab", "->", "|", "é", "\\", ".", ","]
TYPES = ["xfx", "xfy", "yfx", "fy", "fx", "xf", "yf"]
PRIORITIES = [1, 9, 10, 200, 400, 500, 699, 700, 999, 1000, 1100, 1150, 1200]

op_defs = st.lists(st.tuples(st.one_of(st.sampled_from(PRIORITIES), st.integers(1, 1200)),
                             st.sampled_from(TYPES),
                             st.sampled_from(["p", "q", "r", "s", "p", "q", "r", "s"] + OPS)),
                   max_size=8)
atoms = st.sampled_from(NAMES)
leaves = st.one_of(atoms, st.integers(-5, 5), st.integers(-10**30, 10**30),
                   st.sampled_from([0.5, -1.5, 1e30]))


def _terms(ops, defs):
    """Terms whose functors are mostly the random operators (with their arities)."""
    functors = ([(n, 1) for n in ops.prefix] + [(n, 1) for n in ops.postfix]
                + [(n, 2) for n in ops.infix if n not in (",", "|")] + [("f", 1), ("g", 3)])
    functors = sorted(set(functors))
    mine = sorted({(n, 2 if t[0] == "x" and len(t) == 3 or t == "yfx" else 1)
                   for _, t, n in defs if ops.is_op(n)})
    if mine:
        functors = mine * 8 + functors
    leaf = st.one_of(leaves, st.sampled_from(sorted(ops.prefix) + sorted(ops.infix)))

    def compound(children):
        return st.one_of(
            st.builds(lambda f, a: Struct(f[0], tuple(a[:f[1]])), st.sampled_from(functors),
                      st.lists(children, min_size=3, max_size=3)),
            st.builds(lambda items: mklist(items), st.lists(children, max_size=3)),
            st.builds(lambda x: Struct("{}", (x,)), children))

    return st.recursive(leaf, compound, max_leaves=8) | st.builds(
        lambda f, g, x, y: Struct(f[0], ((Struct(g[0], (x, y)[:g[1]]),) + (y,))[:f[1]]),
        st.sampled_from(functors), st.sampled_from(functors), leaf, leaf) | st.builds(
        lambda f, g, x, y: Struct(f[0], ((x,) + (Struct(g[0], (x, y)[:g[1]]),))[-f[1]:]),
        st.sampled_from(functors), st.sampled_from(functors), leaf, leaf)


def _table(defs):
    ops = OpTable()
    for p, t, n in defs:
        with contextlib.suppress(PrologError):  # op/3 refuses it (infix and postfix together)
            ops.add(p, t, n)
    return ops


def _same(a, b) -> bool:
    return compare_terms(a, b) == 0


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(op_defs, st.data())
def test_writeq_reads_back(defs, data):
    ops = _table(defs)
    term = data.draw(_terms(ops, defs))
    text = term_to_text(term, quoted=True, ops=ops, numbervars=True)
    try:
        back, _ = Reader(ops, {"double_quotes": "codes"}).read_term(text + " .")
    except PrologSyntaxError as e:
        raise AssertionError(f"writeq gave {text!r}, which does not read: {e}") from None
    assert _same(back, term), f"writeq gave {text!r}, read back as {back!r}"


# the ISO syntax cases of the WG17 table (issue 19): each must be a syntax error
ISO_ERRORS = ["X = (:- = :-).", "X = {:- :- c}.", "X = (-;).", "X = (:-;-).", "X = \\+ a.",
              "X = (1 p p p 2).", "X = (a ; ;)."]
ISO_READS = [("X = (1 p 2 p 3).", "p(p(1,2),3)"), ("X = (p p 1).", "p(p(1))"),
             ("X = - .", "-"), ("X = f(- =).", "f(-(=))"), ("X = [:-, -].", "[:-,-]"),
             ("X = \\+ (a).", None), ("X = f(\\+ a).", "f(\\+(a))"), ("X = (- = x).", "=(-,x)"),
             ("X = (a :- b).", ":-(a,b)")]


def _engine():
    out = io.StringIO()
    e = Engine(output=out)
    e.once("op(9, fy, p), op(9, yfx, p)")
    return e, out


@pytest.mark.parametrize("text", ISO_ERRORS)
def test_iso_syntax_errors(text):
    e, _ = _engine()
    with pytest.raises(PrologSyntaxError):
        e.once(text[:-1])


@pytest.mark.parametrize(("text", "canonical"), ISO_READS)
def test_iso_reads(text, canonical):
    e, out = _engine()
    if canonical is None:  # ISO: \+ (a) is \+(a), priority 900 > 699 as well
        with pytest.raises(PrologSyntaxError):
            e.once(text[:-1])
        return
    e.once(text[:-1] + ", write_canonical(X)")
    got = out.getvalue()
    e2, out2 = _engine()
    e2.once(f"X = {canonical}, write_canonical(X)")
    assert got == out2.getvalue()


# writeq of '$VAR' as SWI-Prolog 9.0.4 prints it
VAR_ROWS = [("writeq('$VAR'(x))", "'$VAR'(x)"), ("print('$VAR'(x))", "'$VAR'(x)"),
            ("writeq('$VAR'('Foo'))", "Foo"), ("writeq('$VAR'(1))", "B"),
            ("write('$VAR'(x))", "$VAR(x)"), ("write('$VAR'('Foo'))", "Foo"),
            ("writeq('$VAR'('_'))", "_"), ("writeq('$VAR'('_G1'))", "_G1"),
            ("writeq('$VAR'('1a'))", "'$VAR'('1a')"), ("write_canonical('$VAR'(1))", "'$VAR'(1)"),
            ("writeq('$VAR'(f(x)))", "'$VAR'(f(x))")]


@pytest.mark.parametrize(("goal", "expected"), VAR_ROWS)
def test_var_terms_write_as_swi(goal, expected):
    e, out = _engine()
    e.once(goal)
    assert out.getvalue() == expected


def test_prefix_postfix_round_trip():
    e, out = _engine()
    e.once("op(9, fy, fy), op(9, yf, yf), T = yf(fy(1)), term_to_atom(T, A), "
           "term_to_atom(Y, A), Y == T, write(A)")
    assert out.getvalue() == "(fy 1)yf"
