"""Per-query limits (max_inferences, timeout) and KeyboardInterrupt handling."""

from __future__ import annotations

import time

import pytest

from iras.logic import LimitExceeded, PrologError

LOOP = "loop :- loop.\ncount(N) :- N1 is N+1, count(N1).\nfinite(0) :- !.\nfinite(N) :- N1 is N-1, finite(N1)."


def _formal(exc: PrologError) -> str:
    t = exc.term
    return f"{t.args[0].name}({t.args[0].args[0]})"


@pytest.mark.parametrize("goal,kw,formal", [
    ("loop", {"max_inferences": 10_000}, "resource_error(inferences)"),
    ("count(0)", {"max_inferences": 5_000}, "resource_error(inferences)"),
    ("loop", {"timeout": 0.3}, "resource_error(time_limit)"),
    ("catch(loop, _, true)", {"max_inferences": 10_000}, "resource_error(inferences)"),
    ("catch(count(0), _, true)", {"timeout": 0.3}, "resource_error(time_limit)"),
])
def test_limits_raise(engine, goal, kw, formal):
    engine.consult_text(LOOP)
    t0 = time.monotonic()
    with pytest.raises(LimitExceeded) as info:
        engine.once(goal, **kw)
    assert isinstance(info.value, PrologError)
    assert _formal(info.value) == formal
    assert time.monotonic() - t0 < 10
    assert engine.once("X = 1") == {"X": 1}  # the engine stays usable


def test_inference_limit_is_exact_enough(engine):
    engine.consult_text(LOOP)
    assert engine.once("finite(1000)", max_inferences=3000) == {}
    with pytest.raises(LimitExceeded):
        engine.once("finite(1000)", max_inferences=1000)


def test_statistics_inferences_counts(engine):
    engine.consult_text(LOOP)
    sol = engine.once("statistics(inferences, A), finite(100), statistics(inferences, B)")
    # 101 calls of finite/1; arithmetic inlined into a clause is not counted separately
    assert 100 <= sol["B"] - sol["A"] <= 210


def test_keyboard_interrupt_stops_cleanly(engine):
    engine.consult_text(LOOP + "\np(1). p(2).")
    calls = {"n": 0}

    def tick(_x):
        calls["n"] += 1
        if calls["n"] == 500:
            raise KeyboardInterrupt
        return True

    engine.register("tick", 1, tick)
    engine.consult_text("spin(N) :- tick(N), N1 is N+1, spin(N1).")
    with pytest.raises(KeyboardInterrupt):
        engine.once("member(X, [a,b]), spin(0)")
    m = engine.m
    assert len(m.cps) == 1 and m.trail == []  # the machine state is reset
    assert [s["X"] for s in engine.query("p(X)")] == [1, 2]


def test_keyboard_interrupt_inside_lazy_query(engine):
    engine.consult_text("p(1). p(2). p(3).")
    state = {"armed": False}

    def maybe(_x):
        if state["armed"]:
            raise KeyboardInterrupt
        return True

    engine.register("maybe", 1, maybe)
    gen = engine.query("p(X), maybe(X)")
    assert next(gen) == {"X": 1}
    state["armed"] = True
    with pytest.raises(KeyboardInterrupt):
        next(gen)
    state["armed"] = False
    assert [s["X"] for s in engine.query("p(X), maybe(X)")] == [1, 2, 3]
