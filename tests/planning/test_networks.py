"""The two constraint networks and the codesignation store, with undo on the trail."""

import random

from hypothesis import given, settings
from hypothesis import strategies as st

from iras.logic.terms import Struct, Var, deref, mklist
from iras.planning.codesig import Store, mgu_pairs
from iras.planning.network import Order, VarNetwork


def test_labels_intersect_on_codesignation_and_undo():
    s = Store()
    x, y = Var(), Var()
    assert s.restrict(x, ["g1", "g2", "g3"])
    assert s.restrict(y, ["g2", "g3", "g4"])
    m = s.mark()
    assert s.unify(x, y)
    assert set(s.label(x)) == {"g2", "g3"}
    assert not s.unify(x, "g1")          # outside the label set
    assert s.unify(x, "g3")
    s.undo(m)
    assert deref(x) is x and set(s.label(x)) == {"g1", "g2", "g3"}


def test_empty_intersection_fails():
    s = Store()
    x, y = Var(), Var()
    s.restrict(x, ["a"])
    s.restrict(y, ["b"])
    assert not s.unify(x, y)
    assert deref(x) is x and deref(y) is y


def test_noncodesignation_and_label_pruning():
    s = Store()
    x, y = Var(), Var()
    s.restrict(x, ["a", "b"])
    m = s.mark()
    assert s.separate(x, "a")
    assert list(s.label(x)) == ["b"]
    assert s.separate(x, y)
    assert not s.unify(x, y)
    assert not s.separate("a", "a")        # two equal constants always codesignate
    s.undo(m)
    assert set(s.label(x)) == {"a", "b"} and s.noncodes == ()


def test_mgu_pairs():
    x = Var()
    pairs = mgu_pairs(Struct("on", (x, "b")), Struct("on", ("a", "b")))
    assert [(v is x, val) for v, val in pairs] == [(True, "a")]
    assert mgu_pairs(Struct("on", ("c", "b")), Struct("on", ("a", "b"))) is None


def test_order_refuses_cycles_and_undoes():
    trail = []
    o = Order(trail)
    for _ in range(4):
        o.add_node()
    assert o.add(0, 1) and o.add(1, 2)
    assert o.precedes(0, 2)
    m = len(trail)
    assert not o.add(2, 0)
    assert o.add(2, 3) and o.precedes(0, 3)
    from iras.logic.unify import undo_to

    undo_to(trail, m)
    assert not o.precedes(0, 3) and o.precedes(0, 2)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.integers(0, 7), st.integers(0, 7)), max_size=25))
def test_order_closure_matches_reachability(edges):
    trail = []
    o = Order(trail)
    for _ in range(8):
        o.add_node()
    kept = []
    for a, b in edges:
        if o.add(a, b):
            kept.append((a, b))

    def reach(a, b):
        seen, stack = set(), [a]
        while stack:
            x = stack.pop()
            for p, q in kept:
                if p == x and q not in seen:
                    seen.add(q)
                    stack.append(q)
        return b in seen

    for a in range(8):
        assert not reach(a, a)                       # acyclic
        for b in range(8):
            assert o.precedes(a, b) == reach(a, b)


def test_member_and_same_pose_post_label_sets():
    s = Store()
    net = VarNetwork(s)
    g, p = Var(), Var()
    assert net.post(Struct("member", (g, mklist(["g1", "g2"]))), "a1")
    assert net.post(Struct("member", (g, mklist(["g2", "g3"]))), "a2")
    assert list(s.label(g)) == ["g2"]
    assert net.post(Struct("same_pose", (p, Struct("dbtm", ("tm_1",)))), "a1")
    assert len(s.label(p)) == 1
    assert not net.post(Struct("member", (g, mklist(["g9"]))), "a3")


def test_arc_consistency_prunes_with_a_checker():
    # compatible(X, Y) holds when X < Y; X, Y in 1..4 and Y in {1, 2}: X must be 1
    s = Store()
    net = VarNetwork(s, checker=lambda t: deref(t.args[0]) < deref(t.args[1]))
    x, y = Var(), Var()
    s.restrict(x, [1, 2, 3, 4])
    s.restrict(y, [1, 2])
    assert net.post(Struct("compatible", (x, y)), "a1")
    assert list(s.label(x)) == [1] and list(s.label(y)) == [2]


def test_kinematic_constraints_stay_pending():
    s = Store()
    net = VarNetwork(s, checker=lambda t: False)
    g = Var()
    net.post_kinematic(Struct("reachable", (g, "pos", "clamp")), "g1")
    assert len(net.pending) == 1 and s.label(g) is None


def test_random_undo_restores_everything():
    rnd = random.Random(7)
    s = Store()
    vs = [Var() for _ in range(6)]
    for v in vs:
        s.restrict(v, ["a", "b", "c", "d"])
    before = {id(v): dict(s.label(v)) for v in vs}
    m = s.mark()
    for _ in range(40):
        a, b = rnd.choice(vs), rnd.choice(vs + ["a", "b", "c"])
        rnd.choice([s.unify, s.separate])(a, b)
    s.undo(m)
    assert all(deref(v) is v for v in vs)
    assert {id(v): dict(s.label(v)) for v in vs} == before and s.noncodes == ()
