"""The stand-alone unifier used by planners: table tests, trail undo, deep terms."""

import sys

import pytest
from hypothesis import given, settings, strategies as st

from iras.logic.terms import Struct, Var, deref, mklist
from iras.logic.unify import can_unify, rename, undo_to, unify, variant, push_undo


def f(*args):
    return Struct("f", tuple(args))


@pytest.mark.parametrize(
    "a,b,ok",
    [
        ("a", "a", True),
        ("a", "b", False),
        (1, 1, True),
        (1, 1.0, False),
        (f("a", 1), f("a", 1), True),
        (f("a"), Struct("g", ("a",)), False),
        (f("a"), f("a", "b"), False),
        (mklist([1, 2]), mklist([1, 2]), True),
        (mklist([1, 2]), mklist([1]), False),
    ],
)
def test_ground_table(a, b, ok):
    assert can_unify(a, b) is ok


def test_bindings_and_undo():
    x, y = Var(), Var()
    trail = []
    assert unify(f(x, "b"), f("a", y), trail)
    assert deref(x) == "a" and deref(y) == "b"
    undo_to(trail, 0)
    assert deref(x) is x and deref(y) is y


def test_failed_unify_leaves_undoable_state():
    x = Var()
    trail = []
    assert not unify(f(x, "b"), f("a", "c"), trail)
    undo_to(trail, 0)
    assert deref(x) is x


def test_undo_actions_run_in_reverse():
    log = []
    trail = []
    push_undo(trail, lambda: log.append(1))
    push_undo(trail, lambda: log.append(2))
    undo_to(trail, 0)
    assert log == [2, 1]


def test_deep_terms_no_recursion():
    old = sys.getrecursionlimit()
    sys.setrecursionlimit(200)
    try:
        a, b = "z", "z"
        x = Var()
        for _ in range(100_000):
            a = f(a)
            b = f(b)
        b2 = f(b)
        trail = []
        assert unify(a, b, trail)
        assert variant(rename(a), a)
        assert not can_unify(a, b2)
        assert unify(f(a), f(x), trail) and deref(x) is a
    finally:
        sys.setrecursionlimit(old)


terms = st.recursive(
    st.one_of(st.sampled_from(["a", "b"]), st.integers(-2, 2), st.just(None)),
    lambda children: st.tuples(st.sampled_from(["f", "g"]), st.lists(children, min_size=1, max_size=3)),
    max_leaves=8,
)


def build(spec, pool):
    if spec is None:
        return pool[len(pool) % 3]
    if isinstance(spec, tuple):
        return Struct(spec[0], tuple(build(s, pool) for s in spec[1]))
    return spec


@settings(max_examples=200, derandomize=True)
@given(terms, terms)
def test_unify_symmetric_and_idempotent(sa, sb):
    pool = [Var(), Var(), Var()]
    a, b = build(sa, pool), build(sb, pool)
    trail = []
    ok1 = unify(a, b, trail)
    if ok1:
        # idempotent: unifying again binds nothing new
        mark = len(trail)
        assert unify(a, b, trail) and len(trail) == mark
    undo_to(trail, 0)
    assert unify(b, a, trail) == ok1
    undo_to(trail, 0)
