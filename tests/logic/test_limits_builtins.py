"""The limits reach inside long built-ins (issue 19.5): the timeout fires within 10 % + 0.1 s of
its value, the inference limit stops a long list build, a runaway recursion under catch/3 ends
with a catchable resource_error(memory).

How long a goal runs past its deadline is a correctness property of the limit, so this file
measures it. The engine checks the limit against the wall clock; on a machine shared with other
jobs the process gets only part of a core, and the time past the deadline grows with it. The
bound is therefore taken on the CPU share the goal had: overshoot x (cpu / wall) must be within
10 % + 0.1 s of the limit (on an idle machine the share is 1 and this is the issue's bound).
"""

from __future__ import annotations

import time

import pytest

from iras.logic import Engine, LimitExceeded, PrologError
from iras.logic.terms import Struct

PROGRAM = """
deep(N) :- N1 is N + 1, deep(N1), x(N1).
x(_).
count(N) :- N1 is N + 1, count(N1).
"""

HUGE = "X is (1 << 60000000) // 3, Y is (1 << 30000000) // 7"  # dense, made in linear time

GOALS = [
    "findall(X, between(1, inf, X), _)",
    "length(_, N), N < 0",
    "deep(0)",
    "catch(deep(0), _, true)",
    "X is 7**(10**7)",
    "X is 3^(2*10**7)",
    # lists of three million made again and again (one takes about 1.3 s compiled): the limit
    # fires inside numlist/3 (a single numlist(1, 5000000, _) ends before 2 s compiled)
    "between(1, inf, _), numlist(1, 3000000, _), fail",
    # lists of a million fresh variables made again and again: the limit fires inside length/2
    # (a single list of 5,000,000 is refused by the stack_limit before the time is up)
    "between(1, inf, _), length(_, 1000000), fail",
    "between(1, inf, X), atom_length(abc, _), fail",
    "repeat, fail",
    "count(0)",
    # huge operands made at once by shifts; CPython divides and writes them in quadratic time
    # in one C call (minutes), the engine in pieces with the limits checked between them
    f"{HUGE}, Z is X // Y",
    f"{HUGE}, Z is X mod Y",
    f"{HUGE}, Z is X * Y",
    f"{HUGE}, format(atom(_), '~w', [X])",
    # gcd of two 2-million-bit integers (math.gcd: ~10 s in one C call) and reading a
    # 5-million-digit integer (Decimal -> int: quadratic, minutes in one C call)
    "X is 7**700000, Y is 3**1200000, Z is gcd(X, Y)",
    "nb_getval(digits, A), atom_number(A, _)",
    "nb_getval(digits, A), term_to_atom(_, A)",
]


@pytest.fixture(scope="module")
def engine():
    e = Engine()
    e.consult_text(PROGRAM)
    e.once("length(L, 300000), maplist(=(0'a), L), nb_setval(big, L)")
    e.solve_once(Struct("nb_setval", ("digits", "7" * 5_000_000)))
    return e


ATTEMPTS = 3   # a run late only because another job took the core (swapping, a parallel
               # test worker) is measured again; a limit that is late every time fails


def _overshoot(engine, goal: str, seconds: float) -> tuple[float, str]:
    """Run goal under the timeout; return (overshoot scaled by the CPU share, a description)."""
    engine.once("true")  # frees what the previous row left (registry.drop_later), off the clock
    wall0, cpu0 = time.monotonic(), time.process_time()
    with pytest.raises(LimitExceeded, match="time_limit"):
        engine.once(goal, timeout=seconds)
    wall = time.monotonic() - wall0
    cpu = time.process_time() - cpu0
    share = min(1.0, cpu / wall)
    assert wall >= seconds - 0.01, f"fired early: {wall:.3f} s"
    return (wall - seconds) * share, f"{wall:.3f} s wall, {cpu:.3f} s cpu for {seconds} s"


@pytest.mark.parametrize("seconds", [1.0, 2.0])
@pytest.mark.parametrize("goal", GOALS)
def test_timeout_fires_on_time(engine, goal, seconds):
    runs = []
    for _ in range(ATTEMPTS):
        late, text = _overshoot(engine, goal, seconds)
        runs.append(text)
        if late <= 0.1 * seconds + 0.1:
            return
    pytest.fail(f"late in all {ATTEMPTS} runs: " + "; ".join(runs))


INFERENCE_ROWS = [
    "length(L, 3000000)",
    "numlist(1, 3000000, L)",
    "length(L, N), N > 100000",
    "nb_getval(big, L), atom_codes(A, L)",
    "nb_getval(big, L), atom_codes(A, L), atom_codes(A, M)",
    "nb_getval(big, L), number_codes(_, L)",
    "nb_getval(big, L), string_codes(S, L), string_chars(S, M)",
    "X is 7**(10**7)",
]


@pytest.mark.parametrize("goal", INFERENCE_ROWS)
def test_inference_limit_reaches_inside_built_ins(engine, goal):
    with pytest.raises(LimitExceeded, match="inferences"):
        engine.once(f"atom_length(abc, 3), ({goal}), fail", max_inferences=50_000)


def test_big_atom_conversion_is_charged_as_work(engine):
    n0 = engine.m.inference_count()
    engine.once("length(L, 100000), maplist(=(0'a), L), atom_codes(A, L), atom_codes(A, M)")
    assert engine.m.inference_count() - n0 > 300_000  # maplist 100,000 + two conversions


def test_runaway_recursion_under_catch_is_a_catchable_memory_error():
    e = Engine()
    e.consult_text(PROGRAM)
    e.once("set_prolog_flag(stack_limit, 100000000)")
    assert e.once("catch(deep(0), error(E, _), true), E == resource_error(memory)",
                  timeout=120) is not None
    assert e.once("X is 1 + 1") == {"X": 2}  # the engine goes on


def test_huge_power_refused_and_small_ones_exact(engine):
    with pytest.raises(PrologError, match="resource_error.memory"):
        engine.once("X is 2**(2**40)")  # no timeout: refused before it is computed
    sol = engine.once("X is 7**(10**5), Y is X mod 1000003")
    assert sol["Y"] == pow(7, 10**5, 1000003)
