"""bench/: the van Roy programs' harness, the answer digests and the summary line."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
if str(REPO) not in sys.path:  # bench/ is a top-level folder of the repo, not an installed package
    sys.path.insert(0, str(REPO))

from bench import runner


def test_every_van_roy_program_has_a_digest():
    for name in runner.VANROY:
        assert runner.bench_digest(runner.program_path(name).read_text()), name


def test_answer_check_rows(tmp_path):
    path = tmp_path / "p.pl"
    path.write_text(f"bench_digest('{runner.digest_of('[1,2]')}').\n")
    assert runner.answer_error(path, "[1,2]") is None
    assert "wrong answer" in runner.answer_error(path, "[2,1]")
    assert runner.answer_error(path, None) == "no answer"
    path.write_text("% no digest\n")
    assert runner.answer_error(path, "anything") is None


def test_summary_geometric_mean_and_worst():
    R = runner.Result
    results = [(R("boyer", 1, 100, 8.0), R("boyer", 1, 100, 1.0)),
               (R("tak", 1, 100, 2.0), R("tak", 1, 100, 1.0)),
               (R("nrev30", 10, 4960, 0.01), R("nrev30", 10, 4960, 0.001))]
    sm = runner.summary_of(results)
    assert sm.programs == 2 and sm.geo_mean == pytest.approx(4.0)
    assert sm.worst == ("boyer", 8.0) and sm.nrev30_lips == pytest.approx(496000)
    assert "4.0x" in runner.format_summary(sm) and "496,000 LIPS" in runner.format_summary(sm)


@pytest.mark.slow
def test_a_wrong_answer_is_reported(tmp_path, monkeypatch):
    src = runner.program_path("qsort").read_text().replace("bench_digest('", "bench_digest('0")
    (tmp_path / "qsort.pl").write_text(src)
    monkeypatch.setattr(runner, "PROGRAMS_DIR", tmp_path)
    r = runner.run_iras("qsort", quick=True)
    assert r.error and "wrong answer" in r.error
