"""The `push` primitive's sensor check: the wrist force stays under its bound, else a typed
failure (a push into the clamp's base plate is blocked); a free push travels its distance."""

from __future__ import annotations

import pytest

from iras.execution import pushing
from iras.execution import steps as S
from iras.execution.steps import Call

PUSH = (Call("push", ("Start", "Dir", "Dist")),)


@pytest.fixture()
def monitor():
    from iras.cell import Cell
    from iras.execution.monitor import Monitor

    with Cell() as cell:
        cell.throw(1)
        yield Monitor(cell)


def push(monitor, start, direction, distance):
    values = {"Start": S.Value("point", start), "Dir": S.Value("vector", direction),
              "Dist": S.Value("distance", distance)}
    return monitor.run(S.Primitives("block", {}, execution=PUSH, bindings=values))


def test_push_takes_its_arguments_by_kind(monitor):
    """The push takes the values of the variables its call names, of the kinds PARAMS says:
    a direction where the start point belongs is refused before anything moves."""
    values = {"Start": S.Value("vector", (0.95, 0.0)), "Dir": S.Value("vector", (0.0, 1.0)),
              "Dist": S.Value("distance", 0.05)}
    out = monitor.run(S.Primitives("block", {}, execution=PUSH, bindings=values))
    assert not out.ok and out.failure.kind == "bad_argument", out.failure
    assert "argument 1 of push is a point" in out.failure.reason


@pytest.mark.parametrize("start,direction,distance,kind", [
    ((0.95, 0.00), (0.0, 1.0), 0.05, None),          # free table: the whole distance
    ((0.90, 0.08), (0.0, 1.0), 0.12, "collision"),   # into the clamp's base plate (y 0.16)
    ((0.95, 0.00), (0.0, 0.0), 0.05, "unreachable"),  # error rows: no direction
    ((0.95, 0.00), (0.0, 1.0), -0.01, "unreachable"),  # ... a negative distance
])
def test_push_check(monitor, start, direction, distance, kind):
    out = push(monitor, start, direction, distance)
    if kind is None:
        assert out.ok, out.failure
        assert out.observations["push_travelled"] == pytest.approx(distance)
        assert out.observations["push_peak_force"] < pushing.PUSH_FORCE_MAX
    else:
        assert not out.ok and out.failure.kind == kind, out.failure
        assert out.failure.reason.startswith("push: ")
    assert monitor.primitives[-1] == "push(Start, Dir, Dist)"


def test_blocked_push_reads_the_wrist_force(monitor):
    out = push(monitor, (0.90, 0.08), (0.0, 1.0), 0.12)
    assert "wrist force" in out.failure.reason
    assert out.observations["push_peak_force"] > pushing.PUSH_FORCE_MAX
    assert out.observations["push_travelled"] < 0.12


def test_push_refused_while_holding(monitor):
    import numpy as np

    from iras.cell.collide import Held

    monitor.held = Held("block", np.eye(4), 0.06)
    out = push(monitor, (0.95, 0.0), (0.0, 1.0), 0.05)
    assert not out.ok and out.failure.kind == "holding"
