"""`iras batch --touching`: the option, its settings, and the summary's touching figures."""

from __future__ import annotations

import pytest

from iras.cli import main
from iras.execution import batch, demo


def rep(seed, ok=True, touching=(), seps=(), gap=None, failure=None):
    return {"seed": seed, "success": ok, "failure": failure, "touching": list(touching),
            "separations": list(seps), "throw": {"gap_mm": gap}, "regrasps": {}}


def sep(gap_mm, apart=True):
    return {"part": "block", "other": "peg", "gap_mm": gap_mm, "apart": apart}


@pytest.mark.parametrize("reports,want", [
    ([], {"near_throws": 0, "touching_runs": 0, "separation_runs": 0, "separations": 0,
          "separations_apart": 0}),
    ([rep(1, gap=0.0, touching=["block"], seps=[sep(0.0, False), sep(40.0)]),
      rep(2, gap=12.0), rep(3, gap=4.9, touching=["block"], seps=[sep(20.0)]),
      rep(4, ok=False, gap=0.0, touching=["peg"], failure="dropped: peg slipped")],
     {"near_throws": 3, "touching_runs": 3, "separation_runs": 2, "separations": 3,
      "separations_apart": 2}),
    # error rows: reports of an older batch (no separations, no throw record) count nothing
    ([{"seed": 5, "success": True}, {"seed": 6, "success": False, "failure": "crash: X"}],
     {"near_throws": 0, "touching_runs": 0, "separation_runs": 0, "separations": 0,
      "separations_apart": 0}),
    ([rep(7, seps=[{"part": "block", "gap_mm": None, "apart": False}])],
     {"separations": 1, "separations_apart": 0}),
])
def test_touching_summary(reports, want):
    s = batch.summarise(reports)
    assert {k: s[k] for k in want} == want


def test_summary_gaps_and_rows():
    s = batch.summarise([rep(1, gap=0.0, touching=["block"], seps=[sep(10.0), sep(30.0)])])
    assert s["separation_gap_mm"] == {"min": 10.0, "mean": 20.0}
    text = batch.format_summary({**s, "reused": 0})
    rows = {line[:32].strip(): line[32:].strip() for line in text.splitlines()}
    assert rows["throws within 5 mm (truth)"] == "1"
    assert rows["runs with touching parts"] == "1"
    assert rows["separations (apart after)"] == "2 (2)"
    assert rows["gap after a push mm (min/mean)"] == "10.0 / 20.0"


def test_touching_is_a_setting_of_the_experiment(tmp_path):
    assert batch.run_settings(None, {"touching": True})["touching"] is True
    assert "touching" not in batch.run_settings(None, {})


@pytest.fixture
def captured(monkeypatch):
    got = {}

    def fake_batch(seeds, workers, out, ray, options, force=False):
        got.update(options)
        return [], {**batch.summarise([]), "reused": 0}

    monkeypatch.setattr(batch, "run_batch", fake_batch)
    return got


def test_batch_passes_touching(captured, capsys):
    main(["batch", "--touching", "--seeds", "1-2", "--workers", "1"])
    assert captured.get("touching") is True
    captured.clear()
    main(["batch", "--seeds", "1-2", "--workers", "1"])
    assert "touching" not in captured and captured.get("rules", "") is None


@pytest.mark.parametrize("argv", [["batch", "--touching=1"], ["demo", "--touching=yes"]])
def test_touching_takes_no_value(argv, capsys, monkeypatch):
    monkeypatch.setattr(batch, "run_batch", lambda *a, **k: pytest.fail("work started"))
    monkeypatch.setattr(demo, "run_demo", lambda *a, **k: pytest.fail("work started"))
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--touching" in err[0] and "Traceback" not in err[0]
