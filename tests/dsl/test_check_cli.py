"""`iras check`: GNU-style report, exit 0 clean (warnings allowed), 1 on errors."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from dsl_cases import MINI

from iras.dsl.check import main

ROOT = Path(__file__).resolve().parents[2]


def test_shipped_rules_are_clean(capsys):
    assert main([str(ROOT / "rules")]) == 0
    out, err = capsys.readouterr()
    assert "9 actions, 0 errors, 0 warnings" in out
    assert err == ""


def test_broken_file_reports_every_problem(capsys):
    path = ROOT / "tests/dsl/golden/semantic_many.rules"
    assert main(["-q", str(path)]) == 1
    out, err = capsys.readouterr()
    assert out == ""
    heads = [ln for ln in err.splitlines() if ln.startswith(str(path))]
    assert len(heads) >= 10
    assert heads[0].startswith(f"{path}:8:19: error: ")


def test_warnings_do_not_fail(tmp_path, capsys):
    f = tmp_path / "w.rules"
    f.write_text(MINI.replace("ActionId, G1\n", "ActionId, G1, Spare\n"), encoding="utf-8")
    assert main([str(f)]) == 0
    out, err = capsys.readouterr()
    assert "1 warning" in out and ": warning: singleton variable Spare" in err
    assert main(["--no-warnings", str(f)]) == 0
    assert "warning:" not in capsys.readouterr().err


def test_missing_path_is_an_error(tmp_path, capsys):
    assert main([str(tmp_path / "nope.rules")]) == 1
    assert "no such file" in capsys.readouterr().err


def test_folder_of_rules(tmp_path, capsys):
    (tmp_path / "a.rules").write_text(MINI, encoding="utf-8")
    (tmp_path / "b.rules").write_text(MINI.replace("release(Object)", "drop(Object)"),
                                      encoding="utf-8")
    assert main([str(tmp_path)]) == 0
    assert "2 actions, 0 errors" in capsys.readouterr().out
    (tmp_path / "c.rules").write_text(MINI, encoding="utf-8")
    assert main([str(tmp_path)]) == 1
    assert "duplicate action 'release'" in capsys.readouterr().err


def test_cli_subprocess_no_traceback(tmp_path):
    f = tmp_path / "bad.rules"
    f.write_text("Rule:\n    to satisfy the goal:\n        foo(X\n", encoding="utf-8")
    r = subprocess.run([sys.executable, "-m", "iras.cli", "check", str(f)],
                       capture_output=True, text=True, timeout=120, check=False)
    assert r.returncode == 1
    assert "Traceback" not in r.stderr
    assert r.stderr.startswith(f"{f}:4:1: error: unexpected end of file")
    assert f"{f}:3:12: error: '(' opened here is never closed" in r.stderr


# -- a file with the rest of its rule set; one domain per subfolder; kb atoms ----------------

def test_a_file_is_checked_with_its_rule_set(capsys):
    # pickup.rules calls approach/2, defined in rules/cell.rules beside it
    assert main([str(ROOT / "rules/pickup.rules")]) == 0
    out, err = capsys.readouterr()
    assert "1 action, 0 errors" in out and err == ""


def test_only_the_named_files_problems_are_printed(tmp_path, capsys):
    (tmp_path / "a.rules").write_text(MINI, encoding="utf-8")
    (tmp_path / "b.rules").write_text(MINI.replace("ActionId, G1\n", "ActionId, G1, Spare\n")
                                      .replace("release(Object)", "drop(Object)"),
                                      encoding="utf-8")
    assert main([str(tmp_path / "a.rules")]) == 0
    assert "Spare" not in capsys.readouterr().err
    assert main([str(tmp_path / "b.rules")]) == 0
    assert "singleton variable Spare" in capsys.readouterr().err


def test_examples_are_one_domain_per_subfolder(capsys):
    assert main([str(ROOT / "rules/examples")]) == 0
    out, err = capsys.readouterr()
    assert "duplicate action" not in err and "0 errors" in out


KB_ROWS = [
    # a clause added to a copy of rules/cell.rules, the bad atom (None: clean)
    ("upright_class(peg, peg_up).", None),
    ("upright_class(peg, peg_upright).", "unknown pose class peg_upright"),
    ("needs_clamp(F) :- available(F, yes).\nuse :- needs_clamp(vise).",
     "unknown fixture vise"),
    ("held(G) :- holding(peg, G, _).\nuse :- held(peg_g99).", "unknown grasp peg_g99"),
    ("spot(P) :- part(P).\nuse :- spot(pegg).", ("unknown part pegg in spot/1: not in the kb; "
     "did you mean peg?")),
]


def test_kb_atoms_are_checked(tmp_path, capsys):
    import shutil

    for i, (clause, bad) in enumerate(KB_ROWS):
        d = tmp_path / f"r{i}"
        shutil.copytree(ROOT / "rules", d, ignore=shutil.ignore_patterns("examples"))
        extra = ("upright(P, Pos) :- upright_class(P, C), in_pose_class(Pos, C).\n"
                 "use_upright :- upright(peg, _).\nupright_class(peg, peg_up).\n")
        with open(d / "cell.rules", "a", encoding="utf-8") as f:
            f.write("\n" + extra + clause + "\n")
        rc = main([str(d / "cell.rules")])
        err = capsys.readouterr().err
        if bad is None:
            assert rc == 0, err
        else:
            assert rc == 1 and bad in err, err
            line = err.splitlines()[0]
            assert line.startswith(f"{d / 'cell.rules'}:")      # file:line:col of the atom
