"""`iras check` finds its rules and kb as every command does (issue 16.1): ./rules with ./kb,
else the package's; --kb names another kb to check the rule set's kb atoms against."""

from __future__ import annotations

import shutil
from pathlib import Path

from iras.dsl.check import main

ROOT = Path(__file__).resolve().parents[2]
CLAUSE = "\nProlog:\nseat(P) :- stable_pose(P, peg_downward).\n"


def project(tmp_path: Path) -> Path:
    """A project folder whose kb renames the pose class peg_down to peg_downward and whose
    rules use the new name."""
    d = tmp_path / "proj"
    shutil.copytree(ROOT / "rules", d / "rules", ignore=shutil.ignore_patterns("examples"))
    shutil.copytree(ROOT / "kb", d / "kb")
    parts = d / "kb" / "parts.toml"
    parts.write_text(parts.read_text(encoding="utf-8").replace("peg_down", "peg_downward"),
                     encoding="utf-8")
    with open(d / "rules" / "cell.rules", "a", encoding="utf-8") as fh:
        fh.write(CLAUSE)
    return d


def test_check_uses_the_project_folder(tmp_path, monkeypatch, capsys):
    d = project(tmp_path)
    monkeypatch.chdir(d)
    assert main([]) == 0                                   # ./rules against ./kb
    assert f"{(d / 'rules').resolve()}: 9 actions, 0 errors" in capsys.readouterr().out
    monkeypatch.chdir(tmp_path)                            # not a project: the package's kb
    assert main([str(d / "rules")]) == 1
    assert "unknown pose class peg_downward" in capsys.readouterr().err
    assert main([str(d / "rules"), "--kb", str(d / "kb")]) == 0


def test_check_refuses_a_kb_that_is_not_one(tmp_path, capsys):
    assert main(["--kb", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "not a kb folder" in err
