"""The Sec. VII plan of Fig. 14, checked against values computed here from kb/ geometry."""

import numpy as np
import pytest

from iras.planning.errors import PlanningError
from iras.planning.plan import TaskPlan
from iras.planning.pterm import PStruct, text
from iras.planning.sensing import unsensed_parts
from iras.planning.validate import validate


def _one(plan, name, part):
    (a,) = [a for a in plan.actions if a.name == name and text(a.term.args[0]) == part]
    return a


def test_actions_of_fig14(peg_plan):
    assert sorted(peg_plan.names()) == sorted(
        ["locate", "locate", "pickup", "pickup", "fixture", "assemble"])
    assert unsensed_parts(peg_plan) == []
    assert [a.sensing for a in peg_plan.actions if a.name == "locate"] == [True, True]


def test_prior_to_of_fig14(peg_plan):
    p = peg_plan
    loc_b, pick_b = _one(p, "locate", "block"), _one(p, "pickup", "block")
    loc_p, pick_p = _one(p, "locate", "peg"), _one(p, "pickup", "peg")
    fix, asm = _one(p, "fixture", "block"), _one(p, "assemble", "peg")
    for a, b in [(loc_b, pick_b), (pick_b, fix), (fix, asm), (loc_p, pick_p), (pick_p, asm),
                 (fix, pick_p)]:                       # one gripper: the block goes in first
        assert p.precedes(a.id, b.id), (a.text, b.text)
    # the two sensory requests are not ordered with respect to each other: a plan family
    assert not p.precedes(loc_b.id, loc_p.id) and not p.precedes(loc_p.id, loc_b.id)
    assert validate(p).ok


def test_label_sets_from_kb_geometry(peg_plan):
    from iras.geometry import constraints as cons
    from iras.geometry.grasps import grasps

    p = peg_plan
    pick_p, pick_b = _one(p, "pickup", "peg"), _one(p, "pickup", "block")
    g1, g2 = text(pick_p.term.args[1]), text(pick_b.term.args[1])
    assert (g1, g2) == ("grasp_1", "grasp_2")                      # Fig. 14's names
    want1 = set(cons.mate_grasps("peg", "peg_in_hole")) & {g.name for g in grasps("peg")}
    want2 = set(cons.fixture_grasps("block", "clamp")) & {g.name for g in grasps("block")}
    got1 = {text(x) for x in p.variable("grasp_1").values}
    got2 = {text(x) for x in p.variable("grasp_2").values}
    assert want1 and want2
    assert got1 == want1 and got2 == want2
    assert len(want2) < len(grasps("block"))        # the fixture really prunes the grasps


def test_fixture_poses_from_the_fixture_solver(peg_plan):
    from iras.geometry.fixture import fixture_pose

    p = peg_plan
    fix = _one(p, "fixture", "block")
    assert [text(x) for x in fix.term.args[3:]] == ["fpos_0", "fpos_1"]
    fp = fixture_pose(None, "block", "clamp", [["seat", "f6"], ["fixed_jaw", "f1"]])
    for name, want in [("fpos_0", fp.world_from_object_placed),
                       ("fpos_1", fp.world_from_object_fixtured)]:
        (val,) = p.variable(name).values
        assert isinstance(val, PStruct) and val.name == "dbtm"
        assert np.allclose(p.transform(val.args[0]), want, atol=1e-9)


def test_sensed_poses_unknown_and_kinematics_pending(peg_plan):
    p = peg_plan
    assert p.variable("pos_1").values is None and p.variable("pos_2").values is None
    kin = {c.term.name for c in p.arcs if c.kind == "kinematic"}
    assert {"reachable", "mate_reachable"} <= kin
    assert all(c.status == "pending" for c in p.arcs)
    assert {u.status for u in p.uncertainty} == {"not evaluated"}
    assert len(p.uncertainty) == len(p.actions)


def test_prints_like_fig14_and_round_trips(peg_plan):
    s = peg_plan.format()
    assert "(a) planned actions and prior_to constraints" in s
    assert "grasp_1" in s and "{peg_g" in s and "dbtm(tm_" in s
    back = TaskPlan.from_json(peg_plan.to_json())
    assert back == peg_plan
    assert back.transforms == peg_plan.transforms


def test_planning_time_is_small(ctx, peg_plan):
    from iras.planning.api import plan_assembly

    plan = plan_assembly("peg_in_hole", cache=False)
    assert plan.planning_seconds < 1.0            # 50 ms target measured by bench/planning.py


GOAL = ("goal(x, assembled(a, gripper_held_object({peg}), fixtured_object(block), "
        "mate_faces([]), mate_transform([0.0, 0.0, 0.022, 0.0, 0.0, 0.0]), "
        "mate_vector([0.0, 0.0, -1.0]), fixture({fx}), contact_face_pairs({pairs}))).")
BAD = [
    ("unknown part", {"peg": "pegx", "fx": "clamp", "pairs": "[seat-f6, fixed_jaw-f1]"},
     "unknown part 'pegx'"),
    ("unknown fixture", {"peg": "peg", "fx": "vise", "pairs": "[seat-f6, fixed_jaw-f1]"},
     "unknown fixture 'vise'"),
    ("parallel contact faces", {"peg": "peg", "fx": "clamp", "pairs": "[seat-f6, fixed_jaw-f5]"},
     "cannot compute the placement"),
    ("unknown face", {"peg": "peg", "fx": "clamp", "pairs": "[seat-f9, fixed_jaw-f1]"},
     "'f9' is not a planar face"),
]


@pytest.mark.parametrize("what,fill,message", BAD, ids=[b[0] for b in BAD])
def test_bad_goals_say_why(ctx, what, fill, message):
    from iras.logic.reader import Reader
    from iras.planning.api import plan_assembly

    term = Reader().read_term(GOAL.format(**fill))[0].args[1]
    with pytest.raises(PlanningError) as e:
        plan_assembly(term, cache=False)
    assert message in str(e.value) and "cannot achieve" in str(e.value)


def test_unknown_goal_name(ctx):
    from iras.planning.api import plan_assembly

    with pytest.raises(PlanningError, match="unknown goal 'nosuch'"):
        plan_assembly("nosuch", cache=False)


def test_goal_no_action_achieves(ctx):
    from iras.logic.terms import Struct
    from iras.planning.api import plan_assembly

    with pytest.raises(PlanningError, match="no action achieves welded/2"):
        plan_assembly(Struct("welded", ("peg", "block")), cache=False)
