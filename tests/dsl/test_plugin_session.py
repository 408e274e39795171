"""The pytest plugin's sessions find rules/ and kb/ as every command does (issue 16.1)."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

PL = """\
test(project_kb) :- stable_pose(peg, peg_downward).
test(package_kb_name_gone, fail) :- stable_pose(peg, peg_down).
test(project_rules) :- action(polish, _).
"""

POLISH = (ROOT / "tests" / "data" / "polish.rules").read_text(encoding="utf-8")


def test_plugin_uses_the_project_rules_and_kb(tmp_path):
    shutil.copytree(ROOT / "rules", tmp_path / "rules", ignore=shutil.ignore_patterns("examples"))
    shutil.copytree(ROOT / "kb", tmp_path / "kb")
    parts = tmp_path / "kb" / "parts.toml"
    parts.write_text(parts.read_text(encoding="utf-8").replace("peg_down", "peg_downward"),
                     encoding="utf-8")
    (tmp_path / "rules" / "polish.rules").write_text(POLISH, encoding="utf-8")
    (tmp_path / "pytest.ini").write_text("[pytest]\n", encoding="utf-8")
    (tmp_path / "tests").mkdir()
    (tmp_path / "tests" / "cell.pl").write_text(PL, encoding="utf-8")
    r = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider",
                        "-p", "no:randomly", "tests"], cwd=tmp_path, capture_output=True,
                       text=True, timeout=300, check=False)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "3 passed" in r.stdout
