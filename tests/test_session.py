"""One session everywhere (issue 16.1) and the REPL's listing/help/poses/string paths (16.6)."""

from __future__ import annotations

import io
import shutil
from pathlib import Path

import pytest

from iras import cli
from iras.dsl.session import find_project, package_folders
from iras.session import build, help_texts, pose_text

ROOT = Path(__file__).resolve().parents[1]

NEW_ACTION = (ROOT / "tests" / "data" / "polish.rules").read_text(encoding="utf-8")


def run(argv, capsys):
    rc = cli.main(argv)
    out, err = capsys.readouterr()
    return rc, out, err


@pytest.fixture(scope="module")
def engine():
    return build()


# ---- where the folders come from ------------------------------------------------------------

@pytest.mark.parametrize("dirs, rules, kb, want", [
    (("rules", "kb"), None, None, ("project folder", "project folder")),
    (("rules",), None, None, ("package", "package")),          # rules/ without kb/: not a project
    ((), None, None, ("package", "package")),
    (("rules", "kb"), "other", None, ("--rules", "project folder")),
    ((), None, "k2", ("package", "--kb")),
])
def test_find_project(tmp_path, dirs, rules, kb, want):
    for d in (*dirs, "other", "k2"):
        (tmp_path / d).mkdir()
    p = find_project(tmp_path / rules if rules else None, tmp_path / kb if kb else None,
                     cwd=tmp_path)
    assert (p.rules_from, p.kb_from) == want
    pkg_rules, pkg_kb = package_folders()
    assert p.rules == ((tmp_path / rules).resolve() if rules else
                       (tmp_path / "rules").resolve() if want[0] == "project folder"
                       else pkg_rules)
    assert p.kb == ((tmp_path / kb).resolve() if kb else
                    (tmp_path / "kb").resolve() if want[1] == "project folder" else pkg_kb)


def test_info_names_the_folders(tmp_path, monkeypatch, capsys):
    (tmp_path / "rules").mkdir()
    (tmp_path / "kb").mkdir()
    monkeypatch.chdir(tmp_path)
    rc, out, _ = run(["info"], capsys)
    assert rc == 0
    assert f"rules: {(tmp_path / 'rules').resolve()} (project folder)" in out
    assert f"kb: {(tmp_path / 'kb').resolve()} (project folder)" in out
    assert "plan cache: " in out and out.startswith("iras ")
    monkeypatch.chdir(ROOT / "docs")
    rc, out, _ = run(["info"], capsys)
    assert f"rules: {package_folders()[0]} (package)" in out


# ---- iras query has the session ------------------------------------------------------------------

def test_query_has_rules_kb_and_planner(capsys):
    rc, out, err = run(["query", "--limit", "1", "adds(pickup, X)"], capsys)
    assert (rc, err) == (0, "")
    assert out.startswith("X = holding(")
    rc, out, _ = run(["query", "stable_pose(peg, C)", "--limit", "1"], capsys)
    assert rc == 0 and out.strip() == "C = peg_side"


def test_query_bare_is_a_plain_engine(capsys):
    rc, _out, err = run(["query", "--bare", "adds(pickup, X)"], capsys)
    assert rc == 2 and "existence_error(procedure,adds/2)" in err


def test_query_rules_and_timeout(tmp_path, capsys):
    rules = tmp_path / "r"
    shutil.copytree(ROOT / "rules", rules, ignore=shutil.ignore_patterns("examples"))
    (rules / "polish.rules").write_text(NEW_ACTION, encoding="utf-8")
    rc, out, err = run(["query", "--rules", str(rules), "--timeout", "5",
                        "action(polish, A)"], capsys)
    assert (rc, err) == (0, "")
    assert out.startswith("A = polish(")
    rc, out, _ = run(["query", "action(polish, A)"], capsys)     # the shipped rules lack it
    assert rc == 1


def test_query_missing_rules_folder_is_one_line(tmp_path, capsys):
    rc, _out, err = run(["query", "--rules", str(tmp_path / "nope"), "true"], capsys)
    assert rc == 2 and err.count("\n") == 1 and "no such file or folder" in err


def test_demo_gets_the_project_rules(tmp_path, monkeypatch):
    from iras.execution import demo

    seen = []
    monkeypatch.setattr(demo, "main", lambda argv: seen.append(argv) or 0)
    (tmp_path / "rules").mkdir()
    (tmp_path / "kb").mkdir()
    monkeypatch.chdir(tmp_path)
    assert cli.main(["demo", "--seed", "3"]) == 0
    assert seen[-1] == ["--seed", "3", "--rules", str((tmp_path / "rules").resolve())]
    assert cli.main(["demo", "--rules", "x"]) == 0
    assert seen[-1] == ["--rules", "x"]
    monkeypatch.chdir(ROOT / "docs")              # no project folder: the package's (no option)
    assert cli.main(["demo"]) == 0
    assert seen[-1] == []


def test_logic_imports_neither_dsl_nor_planning():
    from tests.test_layers import offenders

    assert offenders("iras/logic", "iras.dsl") == []
    assert offenders("iras/logic", "iras.planning") == []


# ---- the REPL: listing/1, help/1, poses, string paths ------------------------------------------

def toplevel(engine, text: str) -> str:
    from iras.logic import repl

    repl.install_toplevel(engine)
    out = io.StringIO()
    engine.output = out
    repl.run_toplevel(engine, stdin=io.StringIO(text), stdout=out, interactive=False)
    return out.getvalue()


def test_listing(engine):
    out = toplevel(engine, "listing(pair_lists).\nlisting(approach/2).\nlisting(nope_x).\n")
    assert "pair_lists([], []).\npair_lists([A-B|C], [[A, B]|D]) :-\n    pair_lists(C, D)." \
        in out
    assert "approach(A, A) :-\n    fixture(A),\n    !." in out
    assert "% no predicate nope_x" in out
    out = toplevel(engine, "listing(adds/2).\n")
    assert ":- dynamic adds/2." in out and "adds(pickup, gripper(closed))." in out


@pytest.mark.parametrize("spec, want", [
    ("reachable/3", "reachable/3: reachable(+Grasp, +Pos, +Approach): Approach: a distance"),
    ("holding", "holding/3: holding(Object, Grasp, Location)"),
    ("stable_pose/2", "stable_pose/2: stable_pose(Part, Class) (kb fact)"),
    ("fixture_pose", "fixture_pose/5: fixture_pose(+Part, +Fixture, ?Pairs, -PTm, -FTm): Sec. V"),
    ("plan/3", "Path an atom or a string"),
    ("atom_length", "atom_length/2: atom_length(+Atom, -Length): the number of characters"),
    ("findall/4", "findall(+Template, :Goal, -Bag, ?Tail)"),
    ("no_such_thing", "no help for no_such_thing"),                  # error row
])
def test_help(engine, spec, want):
    assert want in toplevel(engine, f"help({spec}).\n")


def test_help_covers_vocabulary_and_geometry_table():
    from iras.dsl import vocabulary as v
    from iras.session import geometry_help

    texts = help_texts()
    for table in (v.FOREIGN, v.STATE, v.KB_FACTS, v.ACTION_FACTS):
        assert set(table) <= set(texts)
    g = geometry_help()
    assert len(g) >= 20 and ("regrasp_plan", 4) in g and ("pose_position", 2) in g
    assert all("(" in t and ")" in t for t in g.values())


def test_pose_prints_as_a_list_with_units(engine):
    out = toplevel(engine, "pose_from_list([0.4, -0.1, 0.02, 0, 0, 90], P).\n"
                           "pose_from_list([0.4, -0.1, 0.02, 0, 0, 90], P), print(P), nl.\n")
    assert "P = pose([0.4, -0.1, 0.02] m, [0.0, 0.0, 90.0] deg)." in out
    assert "<blob" not in out


@pytest.mark.parametrize("obj, want", [
    ("eye", "pose([0.0, 0.0, 0.0] m, [0.0, 0.0, 0.0] deg)"),
    ("vec", "[1.5, 2.0]"),
    ("mat", "array([[1.0, 2.0], [3.0, 4.0]], shape [2, 2])"),
    ("str", None),                                   # not numpy: the writer keeps <blob ...>
    ("obj_array", None),
])
def test_pose_text(obj, want):
    import numpy as np

    values = {"eye": np.eye(4), "vec": np.array([1.5, 2.0]),
              "mat": np.array([[1.0, 2.0], [3.0, 4.0]]), "str": "x",
              "obj_array": np.array([object()])}
    assert pose_text(values[obj]) == want


def test_plan_rules_accepts_a_string(engine):
    blocks = ROOT / "rules" / "examples" / "blocks"
    out = toplevel(engine, f'plan(sussman, [rules("{blocks}")], plan(A, _, _)), length(A, N).\n'
                           f"plan(sussman, [rules('{blocks}')], plan(B, _, _)), length(B, M).\n"
                           "plan(sussman, [rules(f(x))], P).\n")
    assert "N = 6" in out and "M = 6" in out
    assert "OSError" not in out and "type_error(text,f(x))" in out


def test_repl_has_the_session(monkeypatch, capsys):
    monkeypatch.setattr("sys.stdin", io.StringIO("adds(fixture, available(F, no)), F = clamp.\n"
                                                 "help(grasps/2).\n"))
    assert cli.main(["repl"]) == 0
    out = capsys.readouterr().out
    assert "F = clamp" in out and "grasps/2: grasps(+Part, -Grasps)" in out
    monkeypatch.setattr("sys.stdin", io.StringIO("adds(fixture, X).\n"))
    assert cli.main(["repl", "--bare"]) == 0
    assert "existence_error(procedure,adds/2)" in capsys.readouterr().out


def test_plan_uses_the_project_folder(tmp_path, monkeypatch, capsys):
    shutil.copytree(ROOT / "rules", tmp_path / "rules", ignore=shutil.ignore_patterns("examples"))
    shutil.copytree(ROOT / "kb", tmp_path / "kb")
    with open(tmp_path / "rules" / "cell.rules", "a", encoding="utf-8") as fh:
        fh.write("\nProlog:\nseat(P) :- stable_pose(P, peg_sideways).\n")
    monkeypatch.chdir(tmp_path)
    assert cli.main(["plan", "peg_in_hole", "--no-cache"]) == 2      # ./rules, not the package's
    assert "unknown pose class peg_sideways" in capsys.readouterr().err


def test_every_mode_row_names_a_predicate_the_engine_has():
    from iras.logic import repl
    from iras.logic.builtins.registry import is_builtin
    from iras.logic.repl_help import modes

    e = repl.new_engine()
    repl.install_toplevel(e)
    rows = modes()
    assert len(rows) >= 90
    missing = [f"{n}/{a}" for n, a in rows if not is_builtin(n, a) and e.once(
        f"current_predicate({writeq(n)}/{a}) ; predicate_property({head(n, a)}, _)") is None]
    assert missing == []


def writeq(name: str) -> str:
    from iras.logic.writer import writeq_text

    return writeq_text(name)


def head(name: str, arity: int) -> str:
    return writeq(name) + (f"({', '.join('_' for _ in range(arity))})" if arity else "")
