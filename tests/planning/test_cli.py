"""`iras plan` and the plan/2 predicate."""

import json
from pathlib import Path

import pytest

from iras.plancli import main

BLOCKS = str(Path(__file__).resolve().parents[2] / "rules" / "examples" / "blocks" / "blocks.rules")


def test_json_output(ctx, capsys):
    assert main(["peg_in_hole", "--json", "--no-cache"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert {"actions", "prior_to", "variables", "planning_seconds"} <= set(d)
    ids = {a["id"] for a in d["actions"]}
    assert all({"id", "name", "text"} <= set(a) for a in d["actions"])
    assert all(len(p) == 2 and set(p) <= ids for p in d["prior_to"])
    assert d["variables"]["grasp_1"] and all(isinstance(x, str) for x in d["variables"]["grasp_1"])
    assert d["variables"]["pos_1"] is None


def test_text_why_and_dot(ctx, capsys, tmp_path):
    dot = tmp_path / "plan.dot"
    assert main(["peg_in_hole", "--why", "--dot", str(dot), "--validate"]) == 0
    out = capsys.readouterr().out
    assert "(b) constraint network" in out and "Why this plan" in out
    assert "causal link" in out and "valid: all" in out
    text = dot.read_text()
    assert text.startswith("digraph") and "cluster_actions" in text and "grasp_1" in text


def test_png_without_graphviz_is_one_line(ctx, capsys, tmp_path, monkeypatch):
    import shutil

    monkeypatch.setattr(shutil, "which", lambda name: None)
    rc = main(["peg_in_hole", "--png", str(tmp_path / "p.png")])
    err = capsys.readouterr().err
    assert rc == 2 and "Graphviz 'dot' is not on PATH" in err and len(err.splitlines()) == 1


def test_example_rules_and_goal_file(capsys, tmp_path):
    assert main(["sussman", "--rules", BLOCKS, "--validate"]) == 0
    assert "stack(a, b)" in capsys.readouterr().out
    f = tmp_path / "g.pl"
    f.write_text("goal(t, (on(b, a))).\n")
    assert main([str(f), "--rules", BLOCKS]) == 0
    assert "stack(b, a)" in capsys.readouterr().out


@pytest.mark.parametrize("argv,message", [
    (["nosuch"], "unknown goal 'nosuch'"),
    (["flying", "--rules", BLOCKS], "unknown goal 'flying'"),
])
def test_errors_are_one_line(ctx, capsys, argv, message):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert message in err and len(err.strip().splitlines()) == 1


def test_plan_predicate(ctx):
    from iras.logic import Engine
    from iras.planning.prolog import register_planning

    e = Engine()
    register_planning(e)
    sol = e.once("plan(peg_in_hole, plan(A, P, V)), length(A, N), "
                 "member(action(I, fixture(block, clamp, _, F0, F1)), A), "
                 "member(grasp_2-Gs, V), length(Gs, NG), member(prior_to(I, J), P)")
    assert sol["N"] == 6 and sol["F0"] == "fpos_0" and sol["NG"] > 0
    sol = e.once(f"plan(sussman, [rules('{BLOCKS}')], plan(A, _, _)), last(A, action(_, S))")
    assert sol["S"] is not None
