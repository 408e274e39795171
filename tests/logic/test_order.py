"""The standard order of terms: properties over random terms and the engine's comparison built-ins."""

from __future__ import annotations

from functools import cmp_to_key

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from iras.logic.builtins.order import compare_terms, variant
from iras.logic.terms import PString, Struct, Var

VARS = [Var() for _ in range(3)]

atomic = st.one_of(
    st.integers(-5, 5), st.floats(-5, 5, allow_nan=False), st.sampled_from(["a", "b", "[]", "zz"]),
    st.sampled_from([PString("s"), PString("t")]), st.sampled_from(VARS),
)
terms = st.recursive(
    atomic,
    lambda kids: st.builds(lambda n, a: Struct(n, tuple(a)), st.sampled_from(["f", "g", "."]),
                           st.lists(kids, min_size=1, max_size=3)),
    max_leaves=12,
)


@settings(max_examples=300, deadline=None)
@given(terms, terms)
def test_antisymmetric(a, b):
    assert compare_terms(a, b) == -compare_terms(b, a)
    assert compare_terms(a, a) == 0


@settings(max_examples=300, deadline=None)
@given(terms, terms, terms)
def test_transitive(a, b, c):
    ab, bc = compare_terms(a, b), compare_terms(b, c)
    if ab <= 0 and bc <= 0:
        assert compare_terms(a, c) <= 0


@settings(max_examples=100, deadline=None)
@given(st.lists(terms, max_size=8))
def test_sorting_is_consistent(xs):
    s = sorted(xs, key=cmp_to_key(compare_terms))
    for x, y in zip(s, s[1:]):
        assert compare_terms(x, y) <= 0


@settings(max_examples=200, deadline=None)
@given(terms)
def test_equal_means_variant(a):
    assert variant(a, a)


ORDER_CLASSES = [Var(), 1.0, 1, 2, "a", PString("a"), Struct("f", ("a",)),
                 Struct("a", ("a", "b")), Struct("f", ("a", "b"))]


def test_class_order():
    for i, x in enumerate(ORDER_CLASSES):
        for y in ORDER_CLASSES[i + 1:]:
            assert compare_terms(x, y) < 0, (x, y)


ENGINE_ROWS = [
    ("1.0 @< 1", True), ("1 @< 1.0", False), ("aardvark @< zebra", True), ("short @< short", False),
    ("foo(b) @< foo(a)", False), ("X @< X", False), ("foo(a,X) @< foo(b,Y)", True),
    ("f(a) @< g(a,b)", True), ("b(a) @< a(a,a)", True), ("X @< 1", True), ("1 @=< 1", True),
    ("a @>= a", True), ("f(X) == f(X)", True), ("f(X) == f(Y)", False), ("1 \\== 1.0", True),
    ("f(X,Y) =@= f(A,B)", True), ("f(X,X) =@= f(A,B)", False),
    ("compare(O, 1, 1.0), O == (>)", True), ("compare(O, a, f(a)), O == (<)", True),
]


@pytest.mark.parametrize("goal,expected", ENGINE_ROWS)
def test_engine_rows(goal, expected):
    pytest.importorskip("iras.logic.engine")
    from iras.logic import Engine

    e = _engine(Engine)
    assert (e.once(goal) is not None) is expected


_E = []


def _engine(cls):
    if not _E:
        _E.append(cls())
    return _E[0]


@settings(max_examples=200, deadline=None)
@given(st.one_of(st.lists(st.one_of(st.integers(-3, 3), st.floats(-3, 3, allow_nan=False))),
                 st.lists(st.sampled_from(["a", "b", "ab", "B", "[]"]))))
def test_fast_sort_paths_agree_with_standard_order(xs):
    from iras.logic.builtins.lists import sort_terms

    slow = sorted(xs, key=cmp_to_key(compare_terms))
    assert [(type(x), x) for x in sort_terms(xs, dedupe=False)] == [(type(x), x) for x in slow]
    fast_d = sort_terms(xs, dedupe=True)
    assert all(compare_terms(a, b) < 0 for a, b in zip(fast_d, fast_d[1:]))
