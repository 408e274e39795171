"""Golden files: each tests/dsl/golden/NAME.rules beside NAME.expected, the checker's report.

Regenerate with IRAS_UPDATE_GOLDEN=1 (then read the diff before committing it).
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from iras.dsl.check import check_path

GOLDEN = Path(__file__).resolve().parent / "golden"
CASES = sorted(GOLDEN.glob("*.rules"))


def report(path: Path) -> str:
    problems, _ = check_path(path)
    return "".join(p.located().replace(str(path), path.name) + "\n" for p in problems)


@pytest.mark.parametrize("path", CASES, ids=[p.stem for p in CASES])
def test_golden(path: Path):
    expected = path.with_suffix(".expected")
    got = report(path)
    if os.environ.get("IRAS_UPDATE_GOLDEN"):
        expected.write_text(got, encoding="utf-8")
    assert expected.exists(), f"missing {expected.name} (run with IRAS_UPDATE_GOLDEN=1)"
    assert got == expected.read_text(encoding="utf-8")


def test_there_are_golden_cases():
    assert len(CASES) >= 6
