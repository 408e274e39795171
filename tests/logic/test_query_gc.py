"""A query runs with the collector's first threshold raised; the host's is back between solutions."""

import gc

import pytest

from iras.logic import Engine
from iras.logic.engine import QUERY_GC_GEN0


@pytest.fixture
def host_threshold():
    saved = gc.get_threshold()
    gc.set_threshold(700, 10, 10)
    yield (700, 10, 10)
    gc.set_threshold(*saved)


def test_threshold_raised_inside_and_restored_after(host_threshold):
    e = Engine()
    seen = []
    e.register("gc_now", 0, lambda: seen.append(gc.get_threshold()) or True)
    e.consult_text("p(1). p(2).")
    sols = []
    for sol in e.query("p(X), gc_now"):
        sols.append(sol["X"])
        assert gc.get_threshold() == host_threshold  # between solutions: the host's
    assert sols == [1, 2]
    assert seen == [(QUERY_GC_GEN0, 10, 10)] * 2
    assert gc.get_threshold() == host_threshold


@pytest.mark.parametrize("goal, error", [("throw(oops)", "oops"), ("X is foo + 1", "type_error")])
def test_threshold_restored_after_an_error(host_threshold, goal, error):
    e = Engine()
    with pytest.raises(Exception, match=error):
        e.once(goal)
    assert gc.get_threshold() == host_threshold


def test_a_higher_host_threshold_is_kept(host_threshold):
    gc.set_threshold(QUERY_GC_GEN0 * 2, 10, 10)
    e = Engine()
    seen = []
    e.register("gc_now", 0, lambda: seen.append(gc.get_threshold()[0]) or True)
    assert e.once("gc_now") is not None
    assert seen == [QUERY_GC_GEN0 * 2]
