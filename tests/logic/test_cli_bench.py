"""`python -m bench` / `iras bench`: the table, options, and the SWI comparison code path."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
if str(REPO) not in sys.path:  # bench/ is a top-level folder of the repo, not an installed package
    sys.path.insert(0, str(REPO))

from bench import runner


def test_every_program_declares_sizes():
    for name in runner.ORDER:
        full, quick = runner.bench_sizes(runner.program_path(name).read_text())
        assert full >= quick >= 1


def test_table_with_and_without_swi():
    r = runner.Result("nrev30", 10, 4960, 0.01)
    s = runner.Result("nrev30", 10, 4970, 0.001)
    plain = runner.format_table([(r, None)])
    assert "LIPS" in plain and "496,000" in plain and "SWI" not in plain
    both = runner.format_table([(r, s)], markdown=True)
    assert both.startswith("| program") and "10.0x" in both and "SWI LIPS" in both
    failed = runner.format_table([(runner.Result("tak", 1, None, None, "boom"), None)])
    assert "boom" in failed


def test_swi_skipped_cleanly_when_absent(monkeypatch):
    monkeypatch.setattr(runner, "swipl_path", lambda: None)
    assert runner.run_swi("nrev30", quick=True) is None


def test_unknown_program_is_an_error():
    from bench.__main__ import main

    assert main(["--only", "nosuch"]) == 2


@pytest.mark.slow
def test_bench_quick_nrev_subprocess():
    pytest.importorskip("iras.logic.engine")
    p = subprocess.run([sys.executable, "-m", "bench", "--quick", "--only", "nrev30", "--markdown",
                        "--no-swi"], capture_output=True, text=True, timeout=300, cwd=REPO,
                       check=False)
    assert p.returncode == 0, p.stderr
    row = [ln for ln in p.stdout.splitlines() if ln.startswith("| nrev30")]
    assert row, p.stdout
    cells = [c.strip() for c in row[0].strip("|").split("|")]
    inferences = int(cells[2].replace(",", ""))
    assert inferences >= 200 * 496  # 200 quick iterations of 496 inferences
