"""The Sec. VIII scheduling rule over the prior_to network."""

import pytest

from iras.execution.scheduler import PriorToNetwork


def net(actions, edges):
    n = PriorToNetwork()
    for a in actions:
        n.add_action(a)
    for b, a in edges:
        n.add_edge(b, a)
    return n


def test_ready_action_preceding_most_is_chosen():
    # Fig. 14(a): locate both, pickup/fixture block, pickup peg, assemble
    n = net(["loc_peg", "loc_block", "pick_block", "fix", "pick_peg", "asm"],
            [("loc_block", "pick_block"), ("pick_block", "fix"), ("fix", "asm"),
             ("loc_peg", "pick_peg"), ("pick_peg", "asm"), ("fix", "pick_peg")])
    # loc_block precedes pick_block, fix, pick_peg, asm (4); loc_peg precedes pick_peg, asm (2)
    assert n.next_action() == "loc_block"
    order = []
    while (a := n.next_action()) is not None:
        order.append(a)
        n.remove(a)
    # after pick_block, fix and loc_peg both precede two actions: insertion order picks loc_peg
    assert order == ["loc_block", "pick_block", "loc_peg", "fix", "pick_peg", "asm"]


def test_remove_keeps_transitive_order():
    n = net(["a", "b", "c"], [("a", "b"), ("b", "c")])
    n.remove("b")
    assert n.precedes("a", "c")
    assert n.next_action() == "a"


def test_cycle_refused():
    n = net(["a", "b"], [("a", "b")])
    with pytest.raises(ValueError, match="cycle"):
        n.add_edge("b", "a")


def test_ties_broken_by_insertion_order():
    n = net(["x", "y"], [])
    assert n.next_action() == "x"


def test_eligible_narrows_the_ready_set_unless_it_empties_it():
    n = net(["x", "y", "z"], [("x", "z")])
    assert n.next_action() == "x"
    assert n.next_action(lambda a: a == "y") == "y"
    assert n.next_action(lambda a: a == "z") == "x"   # z is not ready: the rule applies to all
