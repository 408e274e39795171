"""`iras demo` and `iras batch` end to end in the simulated cell (issue 8's deliverables 2, 3).

Real runs: the throw, vision, planning, execution and scoring (seeds 3 and 6 need no regrasp:
the quickest runs).
"""

from __future__ import annotations

import json
import re
import shutil

import pytest

from iras.cli import main
from iras.dsl.loader import default_rules_dir, load_rules
from iras.execution import batch, demo, resume

pytestmark = pytest.mark.slow

REPORT_KEYS = {"seed", "success", "actions", "sensing_requests", "regrasps", "replans",
               "planning_seconds", "planning_cpu_seconds", "execution_seconds", "wall_seconds",
               "failure", "task_plan", "score", "log", "goal", "rules", "rules_digest",
               "provenance"}


def test_demo_writes_the_report_and_pictures_and_exits_0_on_success(tmp_path, capsys):
    rc = demo.main(["--seed", "3", "--out", str(tmp_path)])
    assert rc == 0
    rep = json.loads((tmp_path / "report.json").read_text())
    assert REPORT_KEYS <= set(rep)
    assert rep["seed"] == 3 and rep["success"] is True and rep["failure"] is None
    assert rep["actions"][0] == "locate(block)" and any(a.startswith("assemble(peg")
                                                        for a in rep["actions"])
    assert rep["sensing_requests"] >= 3 and isinstance(rep["regrasps"], dict)
    assert 0 < rep["planning_cpu_seconds"] < rep["wall_seconds"]
    assert rep["task_plan"] in ("cache", "planned")
    assert rep["rules"] == str(default_rules_dir().resolve())
    # what the report was made with, as `iras batch` compares it when it resumes
    assert rep["provenance"] == resume.provenance(batch.run_settings(tmp_path, {}))
    # the narrated log (Appendix): sensing, planning, execution, the score
    out = capsys.readouterr().out
    for tag in ("[sense]", "[plan]", "[exec]", "[score] SUCCESS"):
        assert tag in out
    assert "block in clamp" in out            # the fixtured block is measured before mating
    assert (tmp_path / "run.gif").stat().st_size > 0
    assert len(list((tmp_path / "snapshots").glob("*.png"))) >= len(rep["actions"])


def test_demo_exit_code_follows_the_score(tmp_path, monkeypatch):
    def scored_failure(seed, out, **kw):
        return {"success": False, "wall_seconds": 1.0, "planning_cpu_seconds": 0.1,
                "regrasps": {}, "replans": 0}
    monkeypatch.setattr(demo, "run_demo", scored_failure)
    assert demo.main(["--seed", "3", "--out", str(tmp_path)]) == 1


def test_a_nudged_block_is_re_sensed_and_the_run_succeeds(tmp_path):
    rep = demo.run_demo(3, tmp_path, quiet=True, fault="nudge", pictures=False)
    assert rep["fault_fired"] == ["Nudge"]
    assert rep["success"], rep["failure"]
    assert rep["replans"] >= 1
    assert sum(a == "locate(block)" for a in rep["actions"]) >= 2


def test_batch_summarises_runs_and_matches_single_runs(tmp_path):
    reports, summary = batch.run_batch([3, 6], workers=2, out=tmp_path,
                                       options={"pictures": False}, progress=False)
    assert [r["seed"] for r in reports] == [3, 6]
    assert summary["runs"] == 2 and summary["successes"] == sum(r["success"] for r in reports)
    assert 0.0 <= summary["regrasp_rate"] <= 1.0
    assert summary["wall_seconds"]["max"] >= summary["wall_seconds"]["mean"] > 0
    assert (tmp_path / "seed_0003" / "report.json").exists()
    # deterministic: the same seed gives the same run in a worker process as here
    single = demo.run_demo(6, None, quiet=True, pictures=False)
    assert single["actions"] == reports[1]["actions"]
    assert single["score"] == reports[1]["score"]
    text = batch.format_summary(summary)
    assert re.search(rf"^success rate +{summary['successes']}/2 ", text, re.MULTILINE), text


def test_demo_with_another_rule_set_plans_from_it_and_says_so(tmp_path, monkeypatch, capsys):
    """--rules DIR (issue 12 item 4): a copy of rules/ with the putdown action renamed (the
    peg-in-hole plan does not use it, so it still plans) gives another rule-set digest, and the
    report names the folder."""
    monkeypatch.setenv("IRAS_CACHE", str(tmp_path / "cache"))
    rules = tmp_path / "my_rules"
    shutil.copytree(default_rules_dir(), rules)
    f = rules / "putdown.rules"
    text = f.read_text()
    renamed = text.replace("putdown(Object, Grasp, Pos)", "set_down(Object, Grasp, Pos)") \
        .replace("uncertainty-check(putdown,", "uncertainty-check(set_down,")
    assert renamed != text
    f.write_text(renamed)
    mine = load_rules(str(rules), check=False)
    assert "set_down" in {a.name for a in mine.actions}
    out = tmp_path / "demo"
    rc = main(["demo", "--seed", "3", "--no-pictures", "--rules", str(rules), "--out", str(out)])
    rep = json.loads((out / "report.json").read_text())
    assert rc == 0 and rep["success"], rep["failure"]
    assert rep["rules"] == str(rules.resolve())
    assert rep["rules_digest"] == mine.digest != load_rules(default_rules_dir(), check=False).digest
    assert rep["provenance"]["settings"]["rules"] == str(rules.resolve())
    assert rep["provenance"]["rules"] == resume.rules_digest(rules) != resume.rules_digest(None)
    assert f"(rules: {rules.resolve()})" in capsys.readouterr().out


def test_only_the_run_that_planned_the_task_says_so(monkeypatch):
    """A second demo in the same process (a batch worker) finds the plan in the memo: its log
    and report say 'cache', not 'planned' (the flag is per run, not per process)."""
    import iras.cell
    from iras.planning import reuse

    class Stop(Exception):
        pass

    def no_cell(*_a, **_k):
        raise Stop

    plan = reuse.task_plan()
    monkeypatch.setattr(reuse, "_PLANNED", set())

    def planning_lookup(goal, rules=None):
        reuse._PLANNED.add(goal)     # what task_plan records when it had to plan
        return plan

    monkeypatch.setattr(demo, "task_plan", planning_lookup)
    monkeypatch.setattr(iras.cell, "Cell", no_cell)
    lines: list[str] = []
    for _ in range(2):
        with pytest.raises(Stop):
            demo.run_demo(1, None, log=lines.append, pictures=False)
    first, second = [ln for ln in lines if ln.startswith("[plan] task plan")]
    assert "planned (not in the plan cache yet" in first
    assert "from the plan cache" in second
