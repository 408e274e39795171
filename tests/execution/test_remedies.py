"""The remedies of a failed uncertainty check (issue 15 item 4; iras.execution.remedies).

Fast: which set dominates a bound, the closer look's set fusion (sound, smaller), the batch's
predicted-against-observed table, the option's refusal. Slow (a cell): the spiral search finds a
hole offset by more than the clearance where the straight insertion and its retries jam, and is
bounded; a seeded demo whose grasp check fails is passed after the closer look, and `off` runs
no remedy at all.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from iras.cli import main
from iras.execution import batch, remedies
from iras.execution.remedies import dominant, fused_object
from iras.uncertainty import propagate as P
from iras.uncertainty import variables as V
from iras.uncertainty.conditions import GraspInputs
from iras.uncertainty.sets import UncertainSet

GRASP = GraspInputs(np.eye(4), np.eye(4), np.zeros(3), 0.02, 0.01)


def _box(obj: float, grip: float) -> UncertainSet:
    s = {v: (-obj, obj) for v in V.OBJECT} | {v: (-grip, grip) for v in V.GRIPPER}
    s["dt_o"] = s["dt_g"] = (0.0, 0.0)
    return UncertainSet.box(s)


@pytest.mark.parametrize("obj, grip, want", [
    (0.006, 0.0001, "object"),
    (0.0001, 0.006, "gripper"),
    (0.0, 0.0, "none"),          # nothing to remove: no set dominates
])
def test_dominant_set(obj, grip, want):
    assert dominant("grasp", GRASP, _box(obj, grip)) == want


def test_dominant_refuses_an_unknown_condition():
    with pytest.raises(ValueError, match="unknown uncertainty condition"):
        dominant("wobble", GRASP, _box(0.001, 0.001))


def test_fused_set_is_smaller_and_keeps_every_truth_in_both():
    old = P.sensed(P.Sensing(0.006, math.radians(1.0)))
    look = P.sensed(P.Sensing(0.003, math.radians(0.5)))
    shift = np.array([0.002, -0.001, 0.0, math.radians(0.2)])
    fused = fused_object(old, shift, look)
    assert np.all(fused.hi - fused.lo <= look.hi - look.lo + 1e-12)
    assert np.all(fused.hi - fused.lo < old.hi - old.lo)
    rng = np.random.default_rng(3)
    X = rng.uniform(old.lo, old.hi, size=(20000, 4))      # offsets from the old estimate
    both = old.contains(X) & look.contains(X - shift)     # ... and within the look's box
    assert both.sum() > 100
    assert fused.contains(X[both] - shift).all()           # the truths, about the new estimate


def test_disjoint_look_replaces_the_belief():
    old = P.sensed(P.Sensing(0.001, 0.001))
    look = P.sensed(P.Sensing(0.001, 0.001))
    fused = fused_object(old, np.array([0.01, 0.0, 0.0, 0.0]), look)
    assert np.allclose(fused.lo, look.lo) and np.allclose(fused.hi, look.hi)


def _report(seed, verdicts, remedy=None, success=True):
    checks = [{"action": f"a{i}", "condition": c, "verdict": v} for i, (c, v) in
              enumerate(verdicts)]
    rems = [{"action": "a0", "condition": verdicts[0][0], "remedy": remedy[0],
             "verdict": remedy[1]}] if remedy else []
    return {"seed": seed, "success": success, "uncertainty": checks, "remedies": rems}


def test_batch_table_predicted_against_observed():
    reports = [
        _report(1, [("grasp", "pass"), ("mate", "pass")]),
        _report(2, [("mate", "fail")], success=False),
        _report(3, [("mate", "fail")], ("fine_motion", "pass")),
        _report(4, [("mate", "fail")], ("fine_motion", "fail"), success=False),
        _report(5, [("grasp", "pass")], success=False),
        {"seed": 6, "success": True},                   # an old report: no checks, not counted
    ]
    s = batch.uncertainty_summary(reports)
    assert s["predicted_vs_observed"] == {"fail_failed": 2, "fail_ok": 1, "pass_failed": 1,
                                          "pass_ok": 1}
    assert s["predicted_vs_observed_after_remedies"] == {"fail_failed": 2, "fail_ok": 0,
                                                         "pass_failed": 1, "pass_ok": 2}
    assert s["remedies"] == {"fine_motion:fail": 1, "fine_motion:pass": 1}
    assert [r["seed"] for r in s["uncertainty_runs"]] == [1, 2, 3, 4, 5]
    assert "after remedies: fail & run failed / fail & ok  2 / 0" in batch.format_summary(
        batch.summarise(reports))


@pytest.mark.parametrize("argv", [["demo", "--uncertainty", "maybe"],
                                  ["batch", "--uncertainty", "ON"]])
def test_bad_uncertainty_option_is_one_line(argv, capsys, monkeypatch):
    monkeypatch.setattr(batch, "run_batch", lambda *a, **k: pytest.fail("work started"))
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--uncertainty" in err[0] and "invalid choice" in err[0]


# the mate check's bound (lo, hi) against its tolerance -> does the search go straight first
ORDER = [
    ((0.0, 0.0011), True),           # realistic: the aim may be within the insertion's reach
    ((0.00065, 0.0013), True),       # the least error at the tolerance: still worth one try
    ((0.0026, 0.0043), False),       # noisy seed 12: certainly beyond it, the spiral first
]


@pytest.mark.parametrize("bound, straight", ORDER, ids=[str(r[0]) for r in ORDER])
def test_the_bound_orders_the_search(bound, straight):
    from iras.execution import steps as S
    from iras.execution.uncertain import UncertaintyRecord

    rec = UncertaintyRecord("assemble", "", "mate", bound[0], bound[1], (-0.00065, 0.00065),
                            "fail")
    step = S.Assemble("peg", "block", np.eye(4), np.array([0.0, 0.0, -1.0]))
    new, why = remedies.fine_motion(None, None, step, rec)
    assert why == "" and [c.name for c in new.execution][1] == "search_insert"
    assert new.slots()["straight_first"] is straight
    prims = S.Primitives("peg", {}, execution=S.calls("transfer insert release"))
    assert remedies.with_search(prims, straight).slots()["straight_first"] is straight


# -- with a cell --------------------------------------------------------------------------------
@pytest.fixture()
def fresh():
    from iras.cell import Cell

    c = Cell()
    yield c
    c.close()


def _assemble(cell, offset: float, direction, search: bool):
    from tests.monitor.conftest import held_peg_off_the_hole

    mon, step = held_peg_off_the_hole(cell, offset, direction, search)
    return mon.run(step)


@pytest.mark.slow
def test_spiral_finds_a_hole_the_straight_insertion_misses(fresh):
    """1.5 mm off along -x (6 x the clearance), where the guarded insertion and its retries jam
    (`python bench/insertion.py --errors 0.5,1.0,1.5,2.0`: 3/4, 2/4, 0/4, 0/4 directions) and
    the spiral, run first, finds the hole (`--search`: 4/4, 3/4, 4/4, 3/4, and 3/4 at 2.5 mm)."""
    direction = (-1.0, 0.0, 0.0)
    from iras.cell import Cell
    from iras.cell.scoring import inserted

    straight = _assemble(fresh, 0.0015, direction, search=False)
    assert not straight.ok and straight.failure.kind == "jam"
    other = Cell()
    try:
        out = _assemble(other, 0.0015, direction, search=True)
        assert out.ok, out.failure
        assert out.observations["search"] == "over the hole"
        assert out.observations["searches"] == 1 and out.observations["attempts"] == 1
        ok, _off, _depth, why = inserted(other)
        assert ok, why
    finally:
        other.close()


@pytest.mark.slow
def test_a_search_that_may_go_straight_goes_straight(fresh):
    """0.3 mm off (realistic's errors): with straight_first the search's straight insertion goes
    in and no spiral runs; without it the spiral runs first."""
    from tests.monitor.conftest import held_peg_off_the_hole

    mon, step = held_peg_off_the_hole(fresh, 0.0003, (1.0, 0.0, 0.0), straight_first=True)
    out = mon.run(step)
    assert out.ok, out.failure
    assert "searches" not in out.observations and out.observations["attempts"] == 1
    mon, step = held_peg_off_the_hole(fresh, 0.0003, (1.0, 0.0, 0.0), straight_first=False)
    out = mon.run(step)
    assert out.observations["searches"] >= 1


@pytest.mark.slow
def test_spiral_search_is_bounded(fresh, monkeypatch):
    from iras.execution import insertion

    monkeypatch.setattr(insertion, "SEARCH_MAX_RADIUS", 0.0004)
    out = _assemble(fresh, 0.0025, (0.0, 1.0, 0.0), search=True)
    assert not out.ok and out.failure.kind == "jam"
    # the spiral stops at its radius, or the searches at their count: a reason either way,
    # then the guarded insertion's retries had their try
    why = out.failure.reason
    assert "spiral radius limit" in why or f"limit {insertion.SEARCH_DROPS};" in why, why
    assert "then insertion of" in why and "attempt(s)" in why, why
    assert out.observations["search_radius_mm"] <= 0.4 + 1000 * insertion.SEARCH_PITCH


@pytest.mark.slow
def test_closer_look_passes_a_failing_grasp_check_and_off_acts_on_nothing(monkeypatch):
    """Seed 7 (ideal sensing) with the sensed sets widened to 4.5 mm and 0.25 deg: the
    block's first grasp check fails ([-6.1, 6.1] mm against 5 mm); on, the closer look shrinks it to pass; off,
    no remedy runs and the Template's straight insert is used."""
    from iras.execution import uncertain
    from iras.execution.demo import run_demo

    monkeypatch.setattr(uncertain, "SENSING", P.Sensing(0.0045, math.radians(0.25)))
    # vision reports no bounds here: the looks' sets are SENSING's (the closer look's scaled)
    monkeypatch.setattr(P, "sensing_of", lambda located, default: default)
    off = run_demo(7, quiet=True, pictures=False, sensing="ideal", uncertainty="off")
    assert off["remedies"] == []
    assert any(c["condition"] == "grasp" and c["verdict"] == "fail" for c in off["uncertainty"])
    assert not any(p.startswith("search_insert") for p in off["primitives"])
    on = run_demo(7, quiet=True, pictures=False, sensing="ideal", uncertainty="on")
    looks = [r for r in on["remedies"] if r["remedy"] == "look_closer"]
    assert looks and looks[0]["verdict"] == "pass", on["remedies"]
    before, after = looks[0]["before"], looks[0]["after"]
    assert after[1] - after[0] < before[1] - before[0]
    assert any(p.startswith("search_insert") for p in on["primitives"])
    assert on["success"], on["failure"]
    aim = [ln for ln in on["log"] if ln.startswith("[remedy]") and "looked at from" in ln]
    assert aim, "the closer look's new estimate is not logged"
    assert remedies.CLOSE_HEIGHT < 0.25       # closer than the preset look


def test_closer_look_aims_the_step_at_the_new_estimate():
    """look_closer with a stand-in planner: the gripper camera is lowered for the look only,
    the part's set shrinks, and the step and its pose variables aim at the new estimate."""
    from types import SimpleNamespace

    from iras.execution.steps import Locate, Outcome, Pickup, Value
    from iras.execution.uncertain import PartSet

    W = np.eye(4)
    W[:3, 3] = (0.5, 0.1, 0.8)
    Q = W.copy()
    Q[:3, 3] += (0.002, -0.001, 0.0)
    heights = []

    class Mon:
        camera_height = None

        def run(self, step):
            heights.append(self.camera_height)
            assert isinstance(step, Locate) and np.allclose(step.expected, W)
            found = SimpleNamespace(world_from_object=Q)
            return Outcome(True, step, None, {"located": found})

    located = []
    ep = SimpleNamespace(
        monitor=Mon(), values={"Pos": W}, log=lambda s: None, _arm_home=True,
        result=SimpleNamespace(sensing_requests=0),
        kb=SimpleNamespace(cameras={"gripper": SimpleNamespace(params={"view_height": 0.25})},
                           table=SimpleNamespace(height=0.75)),
        world=SimpleNamespace(belief=lambda p: SimpleNamespace(stable_class="c1"),
                              located=lambda *a, **kw: located.append(a)))
    old = P.sensed(P.Sensing(0.006, math.radians(0.5)))
    tracker = SimpleNamespace(ep=ep, parts={"p": PartSet("table", old, W)}, sensing={},
                              SENSING=P.Sensing(0.0002, math.radians(0.25)))
    step = Pickup("p", "g1", np.eye(4), W, bindings={"Pos": Value("pose", W),
                                                      "Grasp": Value("grasp", "g1")})
    new, why = remedies.look_closer(tracker, SimpleNamespace(pos="Pos"), step, None)
    assert why == "" and heights == [remedies.CLOSE_HEIGHT] and ep.monitor.camera_height is None
    assert np.allclose(new.world_from_object, Q) and np.allclose(new.bindings["Pos"].value, Q)
    assert new.bindings["Grasp"].value == "g1" and np.allclose(ep.values["Pos"], Q)
    s = tracker.parts["p"].set
    assert np.all(s.hi - s.lo < old.hi - old.lo) and located and located[0][1] is Q
