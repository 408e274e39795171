"""The checks through the engine (uncertainty_bound/4) and around the planner's steps
(iras.execution.uncertain): records with bound, tolerance and verdict; a failed check changes
the run only behind ACT_ON_FAILED_CHECK."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pytest

from iras.execution import steps as S
from iras.execution import uncertain as U
from iras.execution.result import ExecutionFailed
from iras.geometry.grasps import grasp
from iras.geometry.transforms import from_xyz_rpy_deg
from iras.logic.terms import Blob, Struct, Var, deref
from iras.uncertainty import conditions as C
from iras.uncertainty import variables as V
from iras.uncertainty.sets import UncertainSet
from tests.uncertainty.fakes import FakeAction, FakePlanner


@pytest.fixture(scope="module")
def engine():
    from iras.planning.api import context

    return context().engine


def _box(names, half_m, half_rad=0.0):
    return UncertainSet.box({v: ((-half_rad, half_rad) if v.startswith("dt") else (-half_m, half_m))
                             for v in names})


def _grasp_inputs():
    Wo = from_xyz_rpy_deg([0.6, 0.0, 0.02, 0, 0, 10])
    oft = from_xyz_rpy_deg([0.0, 0.0, 0.01, 180, 0, 0])
    return C.GraspInputs(Wo @ oft, Wo, oft[:3, 3], 0.07, 0.06)


def _call(engine, cond, inputs, s):
    out = Var()
    sols = list(engine.query_terms(Struct("uncertainty_bound", (cond, Blob(inputs), Blob(s), out)),
                                   {"C": out}))
    return [deref(x) for x in deref(sols[0]["C"]).args]


@pytest.mark.parametrize("half, verdict", [(0.001, "pass"), (0.003, "fail")])
def test_bound_through_the_engine(engine, half, verdict):
    x, s = _grasp_inputs(), _box(V.OBJECT + V.GRIPPER, half, math.radians(0.1))
    lo, hi, tlo, thi, v = _call(engine, "grasp", x, s)
    direct = C.grasp_check(s, x)
    assert (lo, hi) == (direct.bound.lo, direct.bound.hi)
    assert (tlo, thi) == pytest.approx((-0.005, 0.005))
    assert v == verdict == direct.verdict


# error rows: what the predicate says about bad calls
BAD = [
    ("nosuch", lambda: _grasp_inputs(), "unknown uncertainty condition .*nosuch.*known: grasp"),
    ("mate", lambda: _grasp_inputs(), "mate: expected MateInputs, got GraspInputs"),
    ("grasp", lambda: "not inputs", "grasp: expected GraspInputs, got str"),
]


@pytest.mark.parametrize("cond, make, message", BAD)
def test_bad_calls_are_errors(engine, cond, make, message):
    with pytest.raises(Exception, match=message):
        _call(engine, cond, make(), _box(V.OBJECT + V.GRIPPER, 0.001))


def test_conditions_enumerate(engine):
    x = Var()
    got = [deref(s["X"]) for s in engine.query_terms(Struct("uncertainty_condition", (x,)),
                                                      {"X": x})]
    assert got == ["grasp", "jaws", "mate"]


# -- around the steps ---------------------------------------------------------------------------
@dataclass
class _Located:
    world_from_object: np.ndarray


@dataclass
class FakeMonitor:
    ran: list = field(default_factory=list)

    def run(self, step):
        self.ran.append(step)
        obs = {"located": _Located(POSE)} if isinstance(step, S.Locate) else {}
        return S.Outcome(True, step, observations=obs)


POSE = from_xyz_rpy_deg([0.62, 0.05, 0.02, 0.0, 0.0, 25.0])
EFFECTS = {"find": ({"located"}, set()), "grab": ({"holding", "gripper"}, {"located"}),
           "grab_unchecked": ({"holding"}, set())}


def _pickup_step(name="block_g10"):
    g = grasp(name)
    return S.Pickup("block", name, g.object_from_tool, POSE, width=g.width)


@pytest.fixture
def ep(engine, monkeypatch):
    # the fake kinds' Templates: find has no uncertainty-check, grab has pickup's
    terms = {"grab": ["uncertainty-check(grab, [Object, Grasp, Pos])"], "find": [],
             "grab_unchecked": []}
    monkeypatch.setattr(U.Tracker, "templates", lambda self, kind: terms[kind])
    return FakePlanner(engine, FakeMonitor(), EFFECTS)


def test_sensing_then_grasp_check_passes(ep):
    U.run_checked(ep, FakeAction("find"), S.Locate("block"))
    out = U.run_checked(ep, FakeAction("grab"), _pickup_step())
    assert out.ok and len(ep.monitor.ran) == 2
    (r,) = ep.result.uncertainty
    assert (r.condition, r.verdict) == ("grasp", "pass")
    assert r.tolerance[1] == pytest.approx((min(0.07, grasp("block_g10").width + 0.02)
                                            - grasp("block_g10").width) / 2)
    assert 0 < r.hi < r.tolerance[1] and r.lo == pytest.approx(-r.hi)
    assert any(line.startswith("[uncertainty] grab(block)") for line in ep.lines)
    assert ep._uncertainty.parts["block"].where == "held"


def test_no_template_check_no_record(ep):
    U.run_checked(ep, FakeAction("find"), S.Locate("block"))
    U.run_checked(ep, FakeAction("grab_unchecked"), _pickup_step())
    assert ep.result.uncertainty == []


def test_unknown_part_is_not_evaluated(ep):
    U.run_checked(ep, FakeAction("grab"), _pickup_step())
    (r,) = ep.result.uncertainty
    assert r.verdict == "not evaluated" and "no table uncertainty known for block" in r.reason


def test_failed_check_is_reported_and_acted_on_only_behind_the_flag(ep, monkeypatch):
    monkeypatch.setattr(U, "SENSING", U.P.Sensing(0.004, math.radians(1.0)))
    U.run_checked(ep, FakeAction("find"), S.Locate("block"))
    out = U.run_checked(ep, FakeAction("grab"), _pickup_step())
    assert out.ok and ep.result.uncertainty[-1].verdict == "fail"
    assert len(ep.monitor.ran) == 2                       # the step ran all the same
    monkeypatch.setattr(U, "ACT_ON_FAILED_CHECK", True)
    U.run_checked(ep, FakeAction("find"), S.Locate("block"))
    with pytest.raises(ExecutionFailed, match="uncertainty check failed: grab"):
        U.run_checked(ep, FakeAction("grab"), _pickup_step())
    assert len(ep.monitor.ran) == 3                       # the failed step did not run


def test_record_json_and_text():
    r = U.UncertaintyRecord("a", "t", "mate", 0.0, 0.0008, (-0.00025, 0.00025), "fail")
    assert r.as_json()["verdict"] == "fail"
    assert r.text().endswith("bound [0.0000, 0.8000] mm, tolerance (-0.2500, 0.2500) mm: fail")


def test_an_error_inside_a_check_is_a_record_not_a_crash(ep, monkeypatch):
    def boom(self, a, step):
        raise KeyError("x")

    monkeypatch.setattr(U.Tracker, "before", boom)
    out = U.run_checked(ep, FakeAction("grab"), _pickup_step())
    assert out.ok and ep.result.uncertainty[0].reason == "KeyError: 'x'"


EFFECTS.update({"clamp_it": ({"fixtured"}, {"holding"}), "mate_it": ({"assembled"}, {"holding"}),
                "free_it": ({"holding"}, {"fixtured"})})


def _chain(ep):
    """Locate and pick the block, clamp it, locate and pick the peg, mate: the records."""
    from iras.geometry import constraints as cons
    from iras.geometry.fixture import fixture_pose
    from iras.geometry.reach import fixture_approach_point, mated_pose

    fp = fixture_pose(ep.kb, "block", "clamp")
    U.run_checked(ep, FakeAction("find"), S.Locate("block"))
    gb = grasp(min(cons.fixture_grasps("block", "clamp")))
    U.run_checked(ep, FakeAction("grab"), S.Pickup("block", gb.name, gb.object_from_tool, POSE,
                                                   width=gb.width))
    U.run_checked(ep, FakeAction("clamp_it"), S.Fixture(
        "block", fp.world_from_object_placed, fp.world_from_object_fixtured,
        fixture_approach_point(ep.kb, fp), jaw_opening=fp.jaw_opening, fixture="clamp"))
    ep.world.fixtured("block", fp.world_from_object_fixtured)
    U.run_checked(ep, FakeAction("find", "peg"), S.Locate("peg"))
    gp = grasp(min(cons.mate_grasps("peg", "peg_in_hole")))
    U.run_checked(ep, FakeAction("grab", "peg"), S.Pickup("peg", gp.name, gp.object_from_tool,
                                                          POSE, width=gp.width))
    FT = fp.world_from_object_fixtured
    v = FT[:3, :3] @ np.array([0.0, 0.0, -1.0])
    U.run_checked(ep, FakeAction("mate_it", "peg"), S.Assemble("peg", "block",
                                                               mated_pose(FT, "peg"), v, 0.05))
    return {r.condition: r for r in ep.result.uncertainty}


@pytest.fixture
def ep_all(engine, monkeypatch):
    terms = {k: [f"uncertainty-check({k}, [...])"] for k in EFFECTS}
    terms["find"] = []
    monkeypatch.setattr(U.Tracker, "templates", lambda self, kind: terms[kind])
    return FakePlanner(engine, FakeMonitor(), EFFECTS)


def test_the_three_conditions_along_a_run(ep_all):
    recs = _chain(ep_all)
    assert set(recs) == {"grasp", "jaws", "mate"}
    assert recs["jaws"].verdict == "pass"
    assert recs["jaws"].tolerance[1] == pytest.approx(0.02)        # (120 - 80 mm) / 2
    m = recs["mate"]
    # the clearance of the hole plus what the Template's insert covers (its retries' ring)
    from iras.execution import insertion
    assert m.tolerance[1] == pytest.approx(0.01 - 0.00975 + insertion.INSERT_CAPTURE)
    assert m.verdict == "fail" and m.hi > m.tolerance[1]    # today's sets: worst case > 0.65 mm
    assert ep_all._uncertainty.parts["peg"].where == "clamped"


def test_the_mate_passes_with_tight_enough_sets(ep_all, monkeypatch):
    tiny = 1e-6
    monkeypatch.setattr(U, "SENSING", U.P.Sensing(tiny, tiny))
    monkeypatch.setattr(U, "GRIPPER_HALF", (tiny,) * 4)
    monkeypatch.setattr(U, "FIXTURE_HALF", (tiny,) * 3)
    monkeypatch.setattr(U, "MECHANICS", U.P.Mechanics(tiny, tiny, tiny, tiny, tiny))
    recs = _chain(ep_all)
    assert recs["mate"].verdict == "pass" and recs["mate"].hi < 0.00002


def test_freed_from_the_jaws_the_part_is_on_the_table_again(ep_all):
    from iras.geometry import constraints as cons
    from iras.geometry.fixture import fixture_pose

    fp = fixture_pose(ep_all.kb, "block", "clamp")
    U.run_checked(ep_all, FakeAction("find"), S.Locate("block"))
    gb = grasp(min(cons.fixture_grasps("block", "clamp")))
    U.run_checked(ep_all, FakeAction("grab"), S.Pickup("block", gb.name, gb.object_from_tool,
                                                       POSE, width=gb.width))
    from iras.geometry.reach import fixture_approach_point

    U.run_checked(ep_all, FakeAction("clamp_it"), S.Fixture(
        "block", fp.world_from_object_placed, fp.world_from_object_fixtured,
        fixture_approach_point(ep_all.kb, fp), jaw_opening=fp.jaw_opening, fixture="clamp"))
    U.run_checked(ep_all, FakeAction("free_it"), S.Unfixture("block", fixture="clamp"))
    ps = ep_all._uncertainty.parts["block"]
    assert ps.where == "table" and np.allclose(ps.pose, fp.world_from_object_fixtured)
    assert ps.set.names == V.OBJECT and ps.set.hi[0] > 0
