"""The held-part remedy of Sec. VIII step 5 (iras.execution.remedies.two_grasps): an insertion
check dominated by the held part's set is answered by setting the part down and taking it with
two distinct grasps, whose pads centre it along both axes; the check then passes.

A scripted run with a stand-in monitor (every step succeeds) and the real engine, sets and
propagations: the block clamped with a tight set, the peg located upside down with a 1.5 mm
bound (the moderate level's) and taken by an end grasp, whose flat pads leave its position along
them unknown to that bound.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pytest

from iras.execution import remedies
from iras.execution import steps as S
from iras.execution import uncertain as U
from iras.geometry.grasps import grasp
from iras.geometry.transforms import from_xyz_rpy_deg
from iras.uncertainty import propagate as P
from iras.uncertainty.sets import UncertainSet
from iras.vision.located import Located
from tests.uncertainty.fakes import FakeAction, FakePlanner

PEG = from_xyz_rpy_deg([0.70, -0.10, 0.80, 180.0, 0.0, 30.0])    # resting on its top: peg_down
BOUND = 0.0015
EFFECTS = {"find": ({"located"}, set()), "grab": ({"holding"}, set()),
           "mate_it": ({"assembled"}, {"holding"})}


@dataclass
class Monitor:
    ran: list = field(default_factory=list)

    def run(self, step):
        self.ran.append(step)
        obs = ({"located": Located(PEG, "peg_down", part="peg", position_bound=self.bound,
                                   angle_bound=math.radians(1.0))}
               if isinstance(step, S.Locate) else {})
        return S.Outcome(True, step, observations=obs)

    bound: float = BOUND


@pytest.fixture(scope="module")
def engine():
    from iras.planning.api import context

    return context().engine


def _run(engine, monkeypatch, act: bool, block=None, bound=BOUND):
    """Clamp the block (a tight set), locate and take the peg, then mate: the planner."""
    from iras.geometry.fixture import fixture_pose
    from iras.geometry.reach import mated_pose

    monkeypatch.setattr(U.Tracker, "templates",
                        lambda self, kind: [] if kind == "find" else [f"uncertainty-check({kind})"])
    ep = FakePlanner(engine, Monitor(), EFFECTS)
    ep.monitor.bound = bound
    t = U.tracker_of(ep)
    t.act = act
    FT = fixture_pose(ep.kb, "block", "clamp").world_from_object_fixtured
    ep.world.fixtured("block", FT)
    tight = UncertainSet.box({v: (-1e-4, 1e-4) for v in ("dx_c", "dy_c", "dz_c")}
                             | {"dt_c": (-1e-3, 1e-3)})
    t.parts["block"] = U.PartSet("clamped", tight if block is None else block, FT)
    ep.values["FPos"] = FT
    U.run_checked(ep, FakeAction("find", "peg"), S.Locate("peg"))
    g = grasp("peg_g38")
    U.run_checked(ep, FakeAction("grab", "peg"), S.Pickup("peg", g.name, g.object_from_tool, PEG,
                                               width=g.width))
    v = FT[:3, :3] @ np.array([0.0, 0.0, -1.0])
    binds = {"FPos": S.Value("pose", FT), "Grasp": S.Value("grasp", g.name)}
    U.run_checked(ep, FakeAction("mate_it", "peg"), S.Assemble("peg", "block", mated_pose(FT, "peg"), v,
                                                    bindings=binds))
    return ep


def test_the_held_peg_is_localised_by_two_grasps_and_the_check_passes(engine, monkeypatch):
    ep = _run(engine, monkeypatch, act=True)
    mate = next(r for r in ep.result.uncertainty if r.condition == "mate")
    assert mate.verdict == "fail" and mate.hi > 0.001          # the pads' free axis: ~1.5 mm
    rem = ep.result.remedies[0]
    assert (rem.dominant, rem.remedy, rem.verdict) == ("held", "two_grasps", "pass")
    assert rem.after[1] < rem.after_tolerance[1] < mate.hi
    kinds = [type(s).__name__ for s in ep.monitor.ran]
    assert kinds == ["Locate", "Pickup", "Putdown", "Pickup", "Putdown", "Pickup", "Assemble"]
    g2 = ep.monitor.ran[3]
    assert g2.grasp_name == remedies.second_grasp(grasp("peg_g38")).name
    turn = abs(float(grasp(g2.grasp_name).object_from_tool[:3, 1]
                     @ grasp("peg_g38").object_from_tool[:3, 1]))
    assert turn < math.cos(remedies.TURNED)
    assert ep.monitor.ran[5].grasp_name == "peg_g38"         # taken again as the mate needs
    # the Template's insert stays: the check passed before the search was needed
    assert ep.monitor.ran[-1].execution == ()


def test_off_runs_no_remedy_and_the_check_stays_failed(engine, monkeypatch):
    ep = _run(engine, monkeypatch, act=False)
    assert [r.verdict for r in ep.result.uncertainty if r.condition == "mate"] == ["fail"]
    assert ep.result.remedies == [] and len(ep.monitor.ran) == 3


def test_without_a_turned_grasp_the_remedy_says_why(engine, monkeypatch):
    monkeypatch.setattr(remedies, "second_grasp", lambda g: None)
    ep = _run(engine, monkeypatch, act=True)
    first = ep.result.remedies[0]
    assert first.remedy == "two_grasps" and first.verdict == "not applied"
    assert "no grasp turned" in first.reason
    # the search still runs, and the check is not passed by it alone at this bound
    assert ep.result.remedies[1].remedy == "fine_motion"


@pytest.mark.parametrize("name, found", [("peg_g38", True), ("block_g10", False)])
def test_second_grasp(name, found):
    g = remedies.second_grasp(grasp(name))
    assert (g is not None) == found
    if g is not None:
        assert np.allclose(g.contact, grasp(name).contact) and g.name != name


def failing(when, failure: S.Failure):
    """A Monitor.run that fails the steps `when(monitor, step)` picks, else runs as Monitor's."""
    plain = Monitor.run

    def run(self, step):
        if when(self, step):
            self.ran.append(step)
            return S.Outcome(False, step, failure)
        return plain(self, step)

    return run


def test_a_step_of_the_remedy_failing_is_a_record(engine, monkeypatch):
    monkeypatch.setattr(Monitor, "run", failing(lambda m, st: isinstance(st, S.Putdown),
                                                S.Failure("collision", "lower: would collide")))
    ep = _run(engine, monkeypatch, act=True)
    (rem,) = ep.result.remedies
    assert rem.verdict == "not applied" and "putdown 1 of 4 failed (collision" in rem.reason


def test_a_look_without_a_bound_is_coarse_not_ideal():
    """A located record vision gives no bound (no pose fit) leaves a coarse set, never the ideal
    cameras' default: a grasp on it cannot be checked as assured."""
    blob = Located(PEG, "", part="peg")
    assert U.look_sensing(blob) == U.COARSE
    fitted = Located(PEG, "peg_down", part="peg", position_bound=BOUND, angle_bound=0.01)
    s = U.look_sensing(fitted)
    assert (s.position, s.height) == (BOUND, U.MECHANICS.settling)
    assert U.look_sensing(object()) == P.sensing_of(object(), U.SENSING)


def test_an_off_centre_holder_set_is_aimed_at_its_centre(engine, monkeypatch):
    """The holder's set lies 0.5-0.9 mm off the aim across the jaws (the fixed jaw knows where
    the camera erred): the check fails, aim_at_centre moves the aim by the set's midpoint and
    the check passes; the mating aims at the moved pose (step, bindings, planner values)."""
    from iras.geometry.fixture import fixture_pose

    off = UncertainSet.box({"dx_c": (0.0005, 0.0009), "dy_c": (-1e-4, 1e-4),
                            "dz_c": (-1e-4, 1e-4), "dt_c": (-1e-3, 1e-3)})
    ep = _run(engine, monkeypatch, act=True, block=off, bound=1e-4)
    mate = next(r for r in ep.result.uncertainty if r.condition == "mate")
    assert mate.verdict == "fail" and mate.lo > 0.0001      # the whole set is off the aim
    rem = ep.result.remedies[0]
    assert (rem.dominant, rem.remedy, rem.verdict) == ("clamped", "aim_at_centre", "pass")
    FT = fixture_pose(ep.kb, "block", "clamp").world_from_object_fixtured
    moved = (V_inv(FT) @ ep.values["FPos"])[:3, 3]
    assert moved == pytest.approx([0.0007, 0.0, 0.0], abs=1e-9)
    step = ep.monitor.ran[-1]
    assert np.allclose(step.bindings["FPos"].value, ep.values["FPos"])
    from iras.geometry.reach import mated_pose
    assert np.allclose(step.world_from_object[:3, 3] - mated_pose(FT, "peg")[:3, 3],
                       ep.values["FPos"][:3, 3] - FT[:3, 3])
    assert np.allclose(ep.world.belief("block").pose, ep.values["FPos"])
    s = ep._uncertainty.parts["block"].set
    assert s.lo[0] == pytest.approx(-0.0002) and s.hi[0] == pytest.approx(0.0002)


def V_inv(T):
    from iras.uncertainty import variables as V

    return V.inv(T)


def test_a_remedy_whose_steps_failed_is_not_tried_again_on_that_part(engine, monkeypatch):
    """Realistic seed 29: the second grasp of an upright peg closed on the wrong width; the
    recovery picked the peg up again, the check failed again, the same remedy failed the same
    way, six times. Once its steps have failed for a part, the next check of that part goes on
    to the remedies left (the search here)."""
    from iras.execution import uncertain as U

    plain = Monitor.run
    second = failing(lambda m, st: isinstance(st, S.Pickup) and len(m.ran) >= 2,  # remedy's
                     S.Failure("part_moved", "grasped width 28.1 mm"))           # 2nd grasp
    monkeypatch.setattr(Monitor, "run", second)
    ep = _run(engine, monkeypatch, act=True)
    (rem,) = ep.result.remedies
    assert rem.remedy == "two_grasps" and "pickup 2 of 4 failed" in rem.reason
    t = U.tracker_of(ep)
    assert ("two_grasps", "peg") in t.failed_remedies
    # the recovery's look and pickup, the same check again: two_grasps is not tried, the
    # search is
    g = grasp("peg_g38")
    monkeypatch.setattr(Monitor, "run", plain)
    U.run_checked(ep, FakeAction("find", "peg"), S.Locate("peg"))
    U.run_checked(ep, FakeAction("grab", "peg"), S.Pickup("peg", g.name, g.object_from_tool, PEG,
                                                          width=g.width))
    before = len(ep.result.remedies)
    from iras.geometry.fixture import fixture_pose
    from iras.geometry.reach import mated_pose

    FT = fixture_pose(ep.kb, "block", "clamp").world_from_object_fixtured
    v = FT[:3, :3] @ np.array([0.0, 0.0, -1.0])
    binds = {"FPos": S.Value("pose", FT), "Grasp": S.Value("grasp", g.name)}
    U.run_checked(ep, FakeAction("mate_it", "peg"), S.Assemble("peg", "block",
                                                              mated_pose(FT, "peg"), v,
                                                              bindings=binds))
    again = [r.remedy for r in ep.result.remedies[before:]]
    assert "two_grasps" not in again and again[-1] == "fine_motion"
