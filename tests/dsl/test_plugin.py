"""The pytest plugin, run in a subprocess on a small project: items, failures, locations."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from dsl_cases import MINI

ROOT = Path(__file__).resolve().parents[2]

PL = """\
helper(X) :- X = 1.
test(passes) :- helper(1).
test(fails) :-
    helper(2).
test(throws) :- atom_length(_, _).
test(expected_failure, fail) :- helper(2).
test(expected_error, throws(_)) :- atom_length(_, _).
test(uses_the_shipped_rules) :- action(fixture, _), stable_pose(peg, peg_up).
"""


def run(tmp: Path, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider",
                           "-p", "no:xdist", "-p", "no:randomly", *args],
                          cwd=tmp, capture_output=True, text=True, timeout=300, check=False)


def make_project(tmp: Path) -> None:
    (tmp / "pytest.ini").write_text("[pytest]\n", encoding="utf-8")
    (tmp / "tests").mkdir()
    (tmp / "rules").mkdir()
    (tmp / "bench").mkdir()
    (tmp / "tests/cell.pl").write_text(PL, encoding="utf-8")
    for f in (ROOT / "rules").glob("*.rules"):
        (tmp / "rules" / f.name).write_text(f.read_text(encoding="utf-8"), encoding="utf-8")
    (tmp / "rules/release.rules").write_text(
        MINI + "Prolog:\ntest(release_opens) :- adds(release, gripper(open)).\n",
        encoding="utf-8")
    (tmp / "tests/broken.rules").write_text("Rule:\n  to satisfy the goal:\n    f(\n"
                                            "Prolog:\ntest(x) :- true.\n", encoding="utf-8")
    (tmp / "bench/prog.pl").write_text("test(not_collected) :- fail.\n", encoding="utf-8")
    (tmp / "tests/plain.pl").write_text("no_tests_here.\n", encoding="utf-8")


def test_plugin_collects_runs_and_locates(tmp_path):
    make_project(tmp_path)
    r = run(tmp_path, "tests", "rules", "bench")
    out = r.stdout
    assert r.returncode == 1, out + r.stderr
    assert "3 failed, 5 passed" in out, out
    # the failing subgoal's own line and column
    assert "tests/cell.pl:4:5: error: test fails: subgoal 1 failed: helper(2)" in out
    assert "tests/cell.pl:5:17: error: test throws: subgoal 1 (atom_length(_" in out
    assert "broken.rules:4:1: error:" in out
    assert "not_collected" not in out
    assert "Traceback" not in out


def test_plugin_collect_only_lists_items(tmp_path):
    make_project(tmp_path)
    r = run(tmp_path, "--collect-only", "tests", "rules")
    lines = [ln for ln in r.stdout.splitlines() if "::" in ln]
    assert "tests/cell.pl::passes" in lines
    assert "rules/release.rules::release_opens" in lines
    assert "tests/broken.rules::<load>" in lines
    assert not any("plain.pl" in ln for ln in lines)
