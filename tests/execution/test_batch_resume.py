"""`iras batch --out DIR` resumes (issue 17 item 5): complete reports of the same code, rules,
kb and settings are kept, summary.json is rewritten atomically after every seed, an
interrupted batch leaves a consistent summary, and a folder of other settings is refused.

No simulation: run_demo is replaced by a stand-in that writes a report as the real one does
(provenance from iras.execution.resume, written atomically), and counts its calls.
"""

from __future__ import annotations

import json
import os

import pytest

from iras.cli import main
from iras.execution import batch, demo, resume


class FakeDemo:
    """run_demo's stand-in: records the seeds it ran; `stop_at` raises KeyboardInterrupt."""

    def __init__(self, out, stop_at=None):
        self.out = out
        self.ran: list[int] = []
        self.stop_at = stop_at
        self.summaries_seen: list[list[int]] = []
        self.rules_seen: list = []

    def __call__(self, seed, out_dir=None, quiet=False, fault=None, pictures=True, rules=None,
                 goal=None, **kw):
        summary = resume.read_json(self.out / "summary.json")
        self.summaries_seen.append([r["seed"] for r in summary["runs"]] if summary else [])
        if seed == self.stop_at:
            raise KeyboardInterrupt
        self.ran.append(seed)
        self.rules_seen.append(rules)
        from iras.kb.faults import demo_goal

        settings = resume.settings(goal or demo_goal(), rules, fault,
                                   pictures and out_dir is not None,
                                   uncertainty=kw.get("uncertainty", "on"),
                                   sensing=kw.get("sensing"))   # as run_demo records them
        rep = {"seed": seed, "success": seed % 3 != 0, "actions": [f"step{seed}"],
               "failure": None if seed % 3 else "scored: not inserted", "regrasps": {},
               "replans": 0, "planning_seconds": 0.01, "planning_cpu_seconds": 0.01,
               "execution_seconds": 1.0, "wall_seconds": 1.0,
               "provenance": resume.provenance(settings)}
        resume.write_json_atomic(out_dir / "report.json", rep)
        return rep


@pytest.fixture
def fake(tmp_path, monkeypatch):
    out = tmp_path / "batch"
    f = FakeDemo(out)
    monkeypatch.setattr(demo, "run_demo", f)
    return f


def batch_cli(out, *extra):
    return main(["batch", "--seeds", "1-4", "--workers", "1", "--no-pictures",
                 "--out", str(out), *extra])


def summary_of(out):
    return json.loads((out / "summary.json").read_text())


def test_a_second_batch_skips_the_complete_reports_and_force_reruns_them(fake, capsys):
    out = fake.out
    assert batch_cli(out) == 1                       # seed 3 "fails"
    assert fake.ran == [1, 2, 3, 4]
    first = summary_of(out)
    assert first["batch"]["complete"] and first["batch"]["pending"] == []
    assert [r["seed"] for r in first["runs"]] == [1, 2, 3, 4]
    assert first["summary"]["successes"] == 3
    fake.ran.clear()
    assert batch_cli(out) == 1
    assert fake.ran == []                            # nothing rerun
    again = summary_of(out)
    assert again["runs"] == first["runs"] and again["batch"]["reused"] == [1, 2, 3, 4]
    assert "4 reused from --out" in capsys.readouterr().out
    assert batch_cli(out, "--force") == 1
    assert fake.ran == [1, 2, 3, 4]


def test_only_incomplete_or_stale_reports_are_rerun(fake):
    out = fake.out
    batch_cli(out)
    fake.ran.clear()
    (out / "seed_0001" / "report.json").write_text('{"seed": 1, "success": tr')   # half a file
    rep2 = json.loads((out / "seed_0002" / "report.json").read_text())
    del rep2["actions"]                                                       # a field missing
    (out / "seed_0002" / "report.json").write_text(json.dumps(rep2))
    rep4 = json.loads((out / "seed_0004" / "report.json").read_text())
    rep4["provenance"]["kb"] = "0000000000000000"                          # another kb
    (out / "seed_0004" / "report.json").write_text(json.dumps(rep4))
    batch_cli(out)
    assert fake.ran == [1, 2, 4]
    assert summary_of(out)["batch"]["reused"] == [3]


def test_reports_of_other_code_are_rerun_not_kept(fake, monkeypatch):
    out = fake.out
    batch_cli(out)
    fake.ran.clear()
    monkeypatch.setattr(resume, "_CODE", ["another-version"])
    batch_cli(out)
    assert fake.ran == [1, 2, 3, 4]
    assert all(r["provenance"]["code"] == "another-version" for r in summary_of(out)["runs"])


def test_a_folder_of_other_settings_is_refused_in_one_line(fake, capsys):
    out = fake.out
    batch_cli(out)
    before = (out / "summary.json").read_bytes()
    fake.ran.clear()
    capsys.readouterr()
    assert batch_cli(out, "--fault", "nudge") == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "argument --out:" in err[0] and "other settings" in err[0]
    assert "fault: None there, 'nudge' now" in err[0] and "--force" in err[0]
    assert fake.ran == [] and (out / "summary.json").read_bytes() == before
    assert batch_cli(out, "--fault", "nudge", "--force") == 1
    assert fake.ran == [1, 2, 3, 4]
    assert summary_of(out)["batch"]["provenance"]["settings"]["fault"] == "nudge"


def test_reports_of_other_settings_without_a_summary_are_refused(fake, capsys):
    out = fake.out
    batch_cli(out)
    (out / "summary.json").unlink()
    capsys.readouterr()
    assert main(["batch", "--seeds", "1-4", "--workers", "1", "--out", str(out)]) == 2  # pictures
    assert "seed_0001/report.json was made with other settings" in capsys.readouterr().err


def test_the_summary_is_written_after_every_seed_and_an_interrupt_leaves_it_consistent(
        tmp_path, monkeypatch):
    out = tmp_path / "batch"
    f = FakeDemo(out, stop_at=3)
    monkeypatch.setattr(demo, "run_demo", f)
    assert main(["batch", "--seeds", "1-4", "--workers", "1", "--no-pictures",
                 "--out", str(out)]) == 130
    assert f.summaries_seen == [[], [1], [1, 2]]        # rewritten after each seed
    s = summary_of(out)
    assert [r["seed"] for r in s["runs"]] == [1, 2] and s["summary"]["runs"] == 2
    assert s["batch"]["complete"] is False and s["batch"]["pending"] == [3, 4]
    assert sorted(p.name for p in out.iterdir()) == ["seed_0001", "seed_0002", "summary.json"]
    f2 = FakeDemo(out)                                   # resumed: only the rest runs
    monkeypatch.setattr(demo, "run_demo", f2)
    assert main(["batch", "--seeds", "1-4", "--workers", "1", "--no-pictures",
                 "--out", str(out)]) == 1
    assert f2.ran == [3, 4]
    s = summary_of(out)
    assert s["batch"]["complete"] and [r["seed"] for r in s["runs"]] == [1, 2, 3, 4]


def test_an_atomic_write_that_fails_leaves_the_old_file_and_no_temporary(tmp_path, monkeypatch):
    path = tmp_path / "summary.json"
    resume.write_json_atomic(path, {"runs": [1]})

    def disk_full(fd):
        raise OSError(28, "No space left on device")
    monkeypatch.setattr(os, "fsync", disk_full)
    with pytest.raises(OSError):
        resume.write_json_atomic(path, {"runs": [1, 2]})
    assert json.loads(path.read_text()) == {"runs": [1]}
    assert [p.name for p in tmp_path.iterdir()] == ["summary.json"]


def test_a_crashed_seed_is_not_kept_and_runs_again(tmp_path, monkeypatch):
    out = tmp_path / "batch"
    calls = []

    def crash(seed, out_dir=None, **kw):
        calls.append(seed)
        raise RuntimeError("pybullet went away")
    monkeypatch.setattr(demo, "run_demo", crash)
    reports, summary = batch.run_batch([5], workers=1, out=out, options={"pictures": False},
                                       progress=False)
    assert reports[0]["failure"].startswith("crash: RuntimeError") and summary["runs"] == 1
    batch.run_batch([5], workers=1, out=out, options={"pictures": False}, progress=False)
    assert calls == [5, 5]


def test_run_batch_itself_refuses_a_folder_of_other_settings(fake):
    from iras.errors import IrasError

    batch.run_batch([1], workers=1, out=fake.out, options={"pictures": False}, progress=False)
    with pytest.raises(IrasError, match="other settings.*--force"):
        batch.run_batch([1], workers=1, out=fake.out, options={"pictures": False,
                                                               "fault": "slip"}, progress=False)
    assert fake.ran == [1]


def test_batch_rules_reach_every_run_and_a_rule_edit_reruns(fake, tmp_path, capsys):
    """--rules DIR (issue 12 item 4) in a batch: each run gets DIR; editing a rule file makes
    the reports stale (rerun); the shipped rules into the same folder are other settings."""
    import shutil

    from iras.dsl.loader import default_rules_dir

    rules = tmp_path / "my_rules"
    shutil.copytree(default_rules_dir(), rules)
    assert batch_cli(fake.out, "--rules", str(rules)) == 1
    assert fake.rules_seen == [rules.resolve()] * 4
    s = summary_of(fake.out)["batch"]["provenance"]
    assert s["settings"]["rules"] == str(rules.resolve()) and s["rules"] == resume.rules_digest(rules)
    fake.ran.clear()
    (rules / "putdown.rules").write_text((rules / "putdown.rules").read_text() + "\n% edited\n")
    assert batch_cli(fake.out, "--rules", str(rules)) == 1
    assert fake.ran == [1, 2, 3, 4]
    fake.ran.clear()
    capsys.readouterr()
    assert batch_cli(fake.out) == 2
    assert "rules:" in capsys.readouterr().err and fake.ran == []
