"""`iras plan` in the one session (issue 16.1, 16.2 gaps): goal names kept, a goal file's own
initial_state/2, and a rule set naming a pose class the kb lacks refused by check and plan."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from iras.dsl.check import main as check_main
from iras.plancli import _goal_arg
from iras.plancli import main as plan_main

ROOT = Path(__file__).resolve().parents[1]
BLOCKS = ROOT / "rules" / "examples" / "blocks"
FLAT = "[ontable(a), ontable(b), ontable(c), clear(a), clear(b), clear(c), handempty]"


def write(path: Path, text: str) -> Path:
    path.write_text(text, encoding="utf-8")
    return path


@pytest.mark.parametrize("text, title, steps", [
    ("goal(tower, (on(a, b), on(b, c))).\n", "Task plan for tower: 6 actions", 6),
    ("(on(a, b), on(b, c)).\n", "Task plan for g: 6 actions", 6),           # the file's name
    (f"goal(tower, (on(a, b), on(b, c))).\ninitial_state(tower, {FLAT}).\n",
     "Task plan for tower: 4 actions", 4),                                  # its own state
    (f"initial_state(other, {FLAT}).\ngoal(tower, (on(a, b), on(b, c))).\n",
     "Task plan for tower: 4 actions", 4),                                  # the only state
])
def test_goal_file_name_and_initial_state(tmp_path, capsys, text, title, steps):
    f = write(tmp_path / "g.pl", text)
    assert plan_main([str(f), "--rules", str(BLOCKS)]) == 0
    out = capsys.readouterr().out
    assert out.startswith(title), out
    assert "','(" not in out.splitlines()[0]


@pytest.mark.parametrize("text, why", [
    ("", "goal file holds no term"),
    ("goal(t, on(a, b)).\ninitial_state(t, notalist).\n", "the facts are not a list"),
])
def test_goal_file_errors(tmp_path, capsys, text, why):
    f = write(tmp_path / "g.pl", text)
    assert plan_main([str(f), "--rules", str(BLOCKS)]) == 2
    err = capsys.readouterr().err
    assert why in err and err.count("\n") == 1


def test_assembly_goal_file_initial_state(tmp_path):
    from iras.planning.api import assembly_problem, context

    f = write(tmp_path / "g.pl", "goal(just_hold, holding(peg, _G, _L)).\n"
              "initial_state(just_hold, [gripper(open), located(peg, p0)]).\n")
    goal, name, init = _goal_arg(str(f))
    from iras.logic.writer import term_to_text

    assert name == "just_hold"
    assert [term_to_text(x) for x in init] == ["gripper(open)", "located(peg,p0)"]
    problem = assembly_problem(goal, context().engine, name, init)
    assert problem.name == "just_hold" and len(problem.init) == 2
    kb_state = assembly_problem(goal, context().engine, name)       # no file state: the kb's
    assert len(kb_state.init) == 4


def bad_rules(tmp_path: Path, clause: str) -> Path:
    d = tmp_path / "r"
    shutil.copytree(ROOT / "rules", d, ignore=shutil.ignore_patterns("examples"))
    with open(d / "cell.rules", "a", encoding="utf-8") as fh:
        fh.write("\n" + clause + "\n")
    return d


USE = "upright_class(peg, {}).\nup(P, Pos) :- upright_class(P, C), in_pose_class(Pos, C)."
POSE_ROWS = [
    # (clause added to a copy of rules/, the located complaint; None: accepted)
    ("stable_pose(peg, peg_upright).", "unknown pose class peg_upright in stable_pose/2"),
    (USE.format("peg_upright"), "unknown pose class peg_upright in upright_class/2"),
    (USE.format("peg_up"), None),
]


@pytest.mark.parametrize("clause, bad", POSE_ROWS)
def test_check_refuses_an_unknown_pose_class(tmp_path, capsys, clause, bad):
    d = bad_rules(tmp_path, clause)
    rc = check_main([str(d)])
    err = capsys.readouterr().err
    if bad is None:
        assert rc == 0, err
    else:
        assert rc == 1 and bad in err
        assert err.startswith(f"{d / 'cell.rules'}:")


@pytest.mark.parametrize("clause, bad", POSE_ROWS[:2])
def test_plan_refuses_an_unknown_pose_class(tmp_path, capsys, clause, bad):
    d = bad_rules(tmp_path, clause)
    assert plan_main(["peg_in_hole", "--rules", str(d), "--no-cache"]) == 2
    err = capsys.readouterr().err
    first = err.splitlines()[0]
    assert first.startswith(f"iras plan: {d / 'cell.rules'}:") and bad in first
    assert "did you mean peg_up?" in first and "^" in err        # located, with the caret


def test_plan_refuses_unknown_atoms_in_an_example_rule_set(tmp_path, capsys):
    d = tmp_path / "b"
    shutil.copytree(BLOCKS, d)
    with open(d / "blocks.rules", "a", encoding="utf-8") as fh:
        fh.write("\nProlog:\nseat(P) :- stable_pose(P, peg_sideways).\n")
    assert plan_main(["sussman", "--rules", str(d)]) == 2
    assert "unknown pose class peg_sideways" in capsys.readouterr().err


def test_assembly_goal_file_plans_from_its_own_state(tmp_path, capsys):
    from iras.logic.terms import Struct, Var
    from iras.planning.api import context
    from iras.planning.solver import goal_text

    g = Var()      # kb/goals.pl's goal, built there from the kb's mate (mate_goal/3)
    sol = next(iter(context(None).engine.solve(Struct("goal", ("peg_in_hole", g)))))
    goal = f"goal(peg_found, {goal_text(sol.args[1])}).\n"
    f = write(tmp_path / "g.pl", goal +
              "initial_state(peg_found, [gripper(open), available(clamp, yes), "
              "located(peg, _P1), on_table(peg, _P1), on_table(block, _P2)]).\n")
    assert plan_main([str(f), "--no-cache"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("Task plan for peg_found: 5 actions")
    assert "locate(block" in out and "locate(peg" not in out      # the peg is located already
