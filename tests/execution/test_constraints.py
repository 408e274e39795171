"""The rules' constraints are what the execution planner obeys (issue 12, Sec. VIII item 2).

The execution planner runs against the scripted monitor of test_planner (the test is the
world); the constraints come from a rule set: the shipped rules/, a copy with the kinematic
constraints deleted, a copy with a stricter constraint written in Prolog. Expected label sets
are computed here with iras.geometry directly, not through the engine.
"""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import numpy as np
import pytest

from iras.execution import steps as S
from iras.execution.planner import ExecutionPlanner
from iras.planning.api import plan_assembly
from tests.execution.test_planner import ScriptedMonitor, resting

RULES = Path(__file__).resolve().parents[2] / "rules"
PEG = ("peg", "peg_side_r000", 0.70, -0.30, 10)


def _copy_rules(tmp: Path) -> Path:
    dst = tmp / "rules"
    shutil.copytree(RULES, dst)
    return dst


@pytest.fixture(scope="module")
def stripped(tmp_path_factory) -> Path:
    """rules/ with every kinematic constraint list emptied (reachable, mate_reachable)."""
    dst = _copy_rules(tmp_path_factory.mktemp("stripped"))
    for f in dst.glob("*.rules"):
        text = f.read_text()
        new = re.sub(r"\[\s*(mate_)?reachable\([^\]]*\)\s*\]", "[]", text)
        f.write_text(new)
    return dst


HIGH_Z = 0.475     # m: the tool frame's height the stricter pickup constraint asks for (the hole-up
                   # block's reachable grasps hold it at 0.47 or 0.48 m)


@pytest.fixture(scope="module")
def strict(tmp_path_factory) -> Path:
    """rules/ whose pickup asks reachable_high/3, a constraint defined in Prolog."""
    dst = _copy_rules(tmp_path_factory.mktemp("strict"))
    pick = dst / "pickup.rules"
    text = pick.read_text()
    assert "[ reachable(Grasp, Pos, ApproachPt) ]" in text
    pick.write_text(text.replace("[ reachable(Grasp, Pos, ApproachPt) ]",
                                 "[ reachable_high(Grasp, Pos, ApproachPt) ]"))
    (dst / "high.rules").write_text(
        "% a stricter pickup: reachable, and the tool frame above HIGH_Z\n"
        "Prolog:\n"
        "reachable_high(G, P, A) :- reachable(G, P, A), grasp_tool_pose(G, P, T),\n"
        f"    pose_position(T, [_, _, Z]), Z > {HIGH_Z}.\n")
    return dst


def run(rules, block: tuple, cache: bool = False):
    plan = plan_assembly("peg_in_hole", rules_dir=rules, cache=rules is None or cache)
    m = ScriptedMonitor({"block": [resting(*block)], "peg": [resting(*PEG)]})
    ep = ExecutionPlanner(plan, m, rules=rules)
    return ep, ep.run(), m


def unreachable_pickups(m) -> list[str]:
    """The pickups the arm cannot make (the geometry's own check, not the engine's)."""
    from iras.geometry.grasps import grasp
    from iras.geometry.reach import reachable

    return [s.grasp_name for s in m.steps if isinstance(s, S.Pickup)
            and not reachable(grasp(s.grasp_name), s.world_from_object).ok]


@pytest.mark.parametrize("block", [
    ("block", "block_s5_r000", 0.75, -0.20, 40),    # hole down: regrasped with the rules
    ("block", "block_s6_r000", 0.75, -0.20, 20),    # hole up
    ("block", "block_s3_r000", 0.75, -0.20, 0),     # on its side
])
def test_without_the_kinematic_constraints_the_grasps_differ_and_cannot_be_reached(
        stripped, block):
    _, shipped, m1 = run(None, block)
    assert shipped.ok, shipped.failure
    assert unreachable_pickups(m1) == []
    _, bare, m2 = run(stripped, block)
    picks1 = [s.grasp_name for s in m1.steps if isinstance(s, S.Pickup)]
    picks2 = [s.grasp_name for s in m2.steps if isinstance(s, S.Pickup)]
    assert picks1 != picks2
    # without the constraints a grasp the arm cannot reach where the part lies is chosen
    assert unreachable_pickups(m2)
    # and no arc of a kinematic constraint was evaluated
    assert not [a for a in bare.arcs if "reachable" in a.constraint]


def test_a_stricter_prolog_constraint_shrinks_the_label_set_by_exactly_its_failures(strict):
    from iras.geometry.grasps import grasp, world_from_tool
    from iras.geometry.reach import reachable_many

    block = ("block", "block_s6_r000", 0.75, -0.20, 20)
    _, shipped, _ = run(None, block)
    _, high, m2 = run(strict, block)
    a1 = next(a for a in shipped.arcs if a.constraint == "reachable(grasp_2, pos_2, 0.08)")
    a2 = next(a for a in high.arcs if a.constraint == "reachable_high(grasp_2, pos_2, 0.08)")
    P = resting(*block)
    # the expected sets, from the geometry directly
    names = list(a1.allowed)
    assert len(names) >= 2
    rs = reachable_many([grasp(n) for n in a1.allowed], P, 0.08)
    assert all(r.ok for r in rs)
    low = {n for n in names if world_from_tool(grasp(n), P)[2, 3] <= HIGH_Z}
    assert low and low != set(names), "the threshold must split the reachable grasps"
    assert set(a2.allowed) == set(names) - low
    assert a2.tried == a1.tried
    # the chosen block grasp obeys the stricter constraint
    pick = next(s for s in m2.steps if isinstance(s, S.Pickup) and s.part == "block")
    assert pick.grasp_name in a2.allowed


def test_a_stricter_putdown_constrains_the_regrasp_putdowns(tmp_path):
    """The regrasp putdowns the execution planner adds take the putdown rule's constraint."""
    dst = _copy_rules(tmp_path)
    put = dst / "putdown.rules"
    text = put.read_text()
    assert "[ reachable(Grasp, Pos, ApproachPt) ]" in text
    put.write_text(text.replace("[ reachable(Grasp, Pos, ApproachPt) ]",
                                "[ reachable(Grasp, Pos, ApproachPt), refused(Grasp, Pos) ]"))
    (dst / "never.rules").write_text("Prolog:\nrefused(_, _) :- fail.\n")
    block = ("block", "block_s5_r000", 0.75, -0.20, 40)
    _, r, _ = run(dst, block)
    assert not r.ok
    assert "planned grasp" in r.failure and "no longer feasible" in r.failure
    arcs = [a for a in r.arcs if a.constraint.startswith("refused(")]
    assert arcs and all(a.allowed == () for a in arcs)


# -- the engine's batch form -----------------------------------------------------------------
def test_filter_labels_uses_the_batch_form_and_otherwise_calls_per_label():
    from iras.logic import Engine
    from iras.logic.terms import Struct, Var

    e = Engine()
    calls: list = []
    e.register("big", 2, lambda x, t: x > t,
               batch=lambda xs, t: calls.append(list(xs)) or [x > t for x in xs], batch_arg=0)
    v = Var()
    assert e.filter_labels(Struct("big", (v, 2)), v, [1, 2, 3, 4]) == [3, 4]
    assert calls == [[1, 2, 3, 4]]
    e.consult_text("bigger(X) :- big(X, 2), X > 3.")
    v = Var()
    assert e.filter_labels(Struct("bigger", (v,)), v, [5, 1, 4]) == [5, 4]
    assert calls == [[1, 2, 3, 4]]            # per label: the scalar form
    v = Var()                                  # the label not in the batch argument
    assert e.filter_labels(Struct("big", (9, v)), v, [1, 10]) == [1]
    assert len(calls) == 1
    e.register("big", 2, lambda x, t: x > t + 100)   # registered again, no batch form
    v = Var()
    assert e.filter_labels(Struct("big", (v, 0)), v, [50, 200]) == [200]
    assert len(calls) == 1


@pytest.mark.parametrize("kw, error", [
    ({"batch": lambda xs: xs, "batch_arg": None}, "batch_arg"),
    ({"batch": lambda xs: xs, "batch_arg": 3}, "batch_arg"),
    ({"batch": lambda xs: xs, "batch_arg": 0, "nondet": True}, "deterministic"),
])
def test_a_bad_batch_registration_is_refused(kw, error):
    from iras.logic import Engine

    with pytest.raises(ValueError, match=error):
        Engine().register("p", 2, lambda a, b: True, **kw)


def test_a_batch_form_answering_the_wrong_number_of_labels_is_an_error():
    from iras.logic import Engine
    from iras.logic.terms import Struct, Var

    e = Engine()
    e.register("p", 1, lambda a: True, batch=lambda xs: [True], batch_arg=0)
    v = Var()
    with pytest.raises(ValueError, match="1 answers for 2 labels"):
        e.filter_labels(Struct("p", (v,)), v, ["a", "b"])


@pytest.fixture(scope="module")
def engine():
    from iras.planning.api import context

    return context().engine


def _goal(engine, text: str, P: np.ndarray):
    """The goal of `text` with P a pose blob and G a fresh variable (returned)."""
    from iras.logic.terms import Blob, Var

    term, names = engine.parse_goal(text)
    g = Var()
    return _subst(_subst(term, names["P"], Blob(np.asarray(P, dtype=float))), names["G"], g), g


def _subst(t, var, value):
    from iras.logic.terms import Struct, deref

    t = deref(t)
    if t is var:
        return value
    if isinstance(t, Struct):
        return Struct(t.name, tuple(_subst(a, var, value) for a in t.args))
    return t


@pytest.mark.parametrize("goal, pose", [
    ("reachable(G, P, 0.08)", "resting"),
    ("reachable(G, P, default)", "resting"),
    ("reachable(G, P, clamp)", "placed"),
    ("reachable(G, P, clamp)", "resting"),        # not the fixture's PTm: per grasp
    ("mate_reachable(G, P, [0.0, 0.0, 0.022, 0.0, 0.0, 0.0], 0.05)", "fixtured"),
    ("mate_reachable(G, P, [0.0, 0.0, 0.020, 0.0, 0.0, 0.0], 0.04)", "fixtured"),  # per grasp
])
def test_the_batch_forms_equal_the_scalar_predicates(engine, goal, pose):
    """filter_labels (the batch form, memoised) admits exactly the grasps that the scalar
    predicate, called once per grasp, admits."""
    from iras.geometry.fixture import fixture_pose
    from iras.logic.terms import Struct

    fp = fixture_pose(None, "block", "clamp")
    part = "peg" if goal.startswith("mate") else "block"
    P = {"resting": resting("block", "block_s6_r000", 0.75, -0.20, 20),
         "placed": fp.world_from_object_placed,
         "fixtured": fp.world_from_object_fixtured}[pose]
    labels = list(engine.once(f"grasps({part}, L)")["L"])
    g, v = _goal(engine, goal, P)
    batch = engine.filter_labels(g, v, labels)
    one = [n for n in labels if engine.solve_once(Struct(",", (Struct("=", (v, n)), g)))]
    assert batch == one
    assert batch and len(batch) < len(labels)


# -- every constraint is evaluated, and admits what the geometry admits ------------------------
def _geometry_admits(arc, values: dict, fixed) -> list[str]:
    """The labels of an evaluated reachable/mate_reachable arc, from iras.geometry directly."""
    from iras.geometry.fixture import fixture_pose
    from iras.geometry.grasps import grasp
    from iras.geometry.reach import fixture_reachable, mate_reachable, reachable

    name, rest = arc.constraint.split("(", 1)
    pose_var = next(v for v in arc.variables if v != arc.var)
    P = np.asarray(values[pose_var] if pose_var in values else fixed(pose_var), dtype=float)
    approach = rest.rstrip(")").split(", ")[-1]
    out = []
    for n in arc.labels:
        g = grasp(n)
        if name == "mate_reachable":
            ok = mate_reachable(g, P).ok
        elif approach == "clamp":
            fp = fixture_pose(None, g.part, "clamp")
            assert np.allclose(P, fp.world_from_object_placed)
            ok = fixture_reachable(g, fp).ok
        else:
            ok = reachable(g, P, float(approach)).ok
        if ok:
            out.append(n)
    return out


@pytest.mark.parametrize("block, expect", [
    # hole up: the plan's four kinematic constraints
    (("block", "block_s6_r000", 0.75, -0.20, 20),
     {"reachable(grasp_2, pos_2, 0.08)", "reachable(grasp_2, fpos_0, clamp)",
      "reachable(grasp_1, pos_1, 0.08)",
      "mate_reachable(grasp_1, fpos_1, [0.0, 0.0, 0.022, 0.0, 0.0, 0.0], 0.05)"}),
    # hole down: and the regrasp's pickup and putdown (the rules' templates)
    (("block", "block_s5_r000", 0.75, -0.20, 40),
     {"reachable(grasp_2, pos_2, 0.08)", "reachable(grasp_2, fpos_0, clamp)",
      "reachable(grasp_3, pos_2, 0.08)", "reachable(grasp_3, pos_4, 0.08)",
      "reachable(grasp_2, pos_4, 0.08)", "reachable(grasp_1, pos_1, 0.08)",
      "mate_reachable(grasp_1, fpos_1, [0.0, 0.0, 0.022, 0.0, 0.0, 0.0], 0.05)"}),
])
def test_every_constraint_is_evaluated_and_admits_what_the_geometry_admits(block, expect):
    """Each check (pickup reach, fixture, putdown, mate) is an arc evaluated through the engine;
    its admitted labels are the geometry's own verdicts."""
    ep, r, _ = run(None, block)
    assert r.ok, r.failure
    seen = [a.constraint for a in r.arcs]
    assert expect <= set(seen)
    # the constraints of the actions that move a held part are evaluated again when they run,
    # for the grasp held (the names it has at their target)
    again = [c for c in expect if not c.startswith("reachable(grasp_2, pos_")
             and "pos_1" not in c and "grasp_3, pos_2" not in c]
    assert again and all(seen.count(c) >= 2 for c in again), again
    fixed = lambda v: ep.task_plan.transform(ep.evaluator.fixed[v].args[0])
    for arc in r.arcs:
        if "reachable" in arc.constraint:
            assert list(arc.allowed) == _geometry_admits(arc, ep.values, fixed), arc.constraint


@pytest.mark.parametrize("block", [("block", "block_s6_r000", 0.75, -0.20, 20),
                                   ("block", "block_s3_r000", 0.70, -0.15, 70)])
def test_a_geometric_constraint_is_evaluated_once_its_pose_is_sensed(block):
    """in_pose_class(pos_2, class_1) of the locate rule: after sensing, the stable classes it
    admits are the geometry's (symmetry-aware) and a single one binds class_1."""
    from iras.geometry.constraints import in_pose_class

    ep, r, _ = run(None, block)
    assert r.ok, r.failure
    arc = next(a for a in r.arcs if a.constraint == "in_pose_class(pos_2, class_1)")
    P = resting(*block)
    assert list(arc.allowed) == [c for c in arc.labels if in_pose_class("block", P, c)]
    assert block[1].split("_r")[0] in arc.allowed
    assert len(arc.labels) == 6
    if len(arc.allowed) == 1:
        assert ep.values["class_1"] == arc.allowed[0]


def test_actions_renamed_in_the_rules_still_run_and_are_regrasped_with(tmp_path):
    """The execution planner knows actions by what their Templates add and delete: with the
    sensing, pickup and putdown actions renamed in a copy of rules/, the hole-down block is
    still regrasped (with the renamed actions) and the run succeeds."""
    dst = _copy_rules(tmp_path)
    for file, old, new in [("pickup.rules", "pickup", "take"), ("putdown.rules", "putdown",
                                                                 "set_down"),
                           ("locate.rules", "locate", "look_for")]:
        f = dst / file
        text = f.read_text()
        renamed = text.replace(f"{old}(Object", f"{new}(Object").replace(
            f"uncertainty-check({old},", f"uncertainty-check({new},")
        assert renamed != text
        f.write_text(renamed)
    block = ("block", "block_s5_r000", 0.75, -0.20, 40)
    ep, r, m = run(dst, block)
    assert r.ok, r.failure
    kinds = [x.kind for x in ep.plan.actions.values()]
    assert {"take", "set_down", "look_for"} <= set(kinds)
    assert not {"pickup", "putdown", "locate"} & set(kinds)
    assert r.regrasps["block"] >= 1
    assert any(x.kind == "set_down" and x.origin == "regrasp" for x in ep.plan.actions.values())
    assert sum(isinstance(s, S.Putdown) for s in m.steps) >= 1


def test_a_constraint_that_raises_ends_the_run_with_a_reason_naming_it(tmp_path):
    dst = _copy_rules(tmp_path)
    pick = dst / "pickup.rules"
    pick.write_text(pick.read_text().replace("[ reachable(Grasp, Pos, ApproachPt) ]",
                                             "[ broken(Grasp, Pos) ]"))
    (dst / "broken.rules").write_text("Prolog:\nbroken(_, _) :- X is foo + 1, X > 0.\n")
    _, r, _ = run(dst, ("block", "block_s6_r000", 0.75, -0.20, 20))
    assert not r.ok
    assert r.failure.startswith("constraint broken(grasp_2, pos_2)")
    assert "type_error" in r.failure and "\n" not in r.failure


def test_a_constraint_on_known_poses_only_is_checked_before_its_action_runs(tmp_path):
    """A putdown rule's constraint on the pose alone (no grasp) holds or the run ends before
    the putdown, naming it; the shipped rules' regrasp putdowns pass."""
    dst = _copy_rules(tmp_path)
    put = dst / "putdown.rules"
    put.write_text(put.read_text().replace(
        "[ reachable(Grasp, Pos, ApproachPt) ]",
        "[ reachable(Grasp, Pos, ApproachPt), far_from_origin(Pos) ]"))
    (dst / "far.rules").write_text(
        "Prolog:\nfar_from_origin(P) :- pose_position(P, [X, _, _]), X > 5.0.\n")
    block = ("block", "block_s5_r000", 0.75, -0.20, 40)
    _, r, m = run(dst, block)
    assert not r.ok
    assert "its constraint far_from_origin(pos_4)" in r.failure and "does not hold" in r.failure
    assert not any(isinstance(s, S.Putdown) for s in m.steps)
    _, ok, _ = run(None, block)
    assert ok.ok, ok.failure
