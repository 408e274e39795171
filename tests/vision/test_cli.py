"""`iras vision` from the command line: JSON report, error rows, and training determinism."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _run(*args):
    return subprocess.run([sys.executable, "-m", "iras.cli", "vision", *args], check=False, cwd=ROOT,
                          capture_output=True, text=True, timeout=600)


@pytest.mark.slow
def test_locate_json_reports_every_part(tmp_path):
    p = _run("locate", "--seed", "7", "--json", "--out", str(tmp_path))
    assert p.returncode == 0, p.stderr
    rows = [json.loads(line) for line in p.stdout.splitlines()]
    assert sorted(r["part"] for r in rows) == ["block", "peg"]
    for r in rows:
        assert set(r) == {"part", "estimated_class", "estimated_position", "estimated_quaternion",
                          "true_class", "position_error_mm", "rotation_error_deg", "touching"}
        assert r["estimated_class"] == r["true_class"]
        assert r["position_error_mm"] < 1.0 and r["rotation_error_deg"] < 1.0
        assert len(r["estimated_quaternion"]) == 4
    assert {f.name for f in tmp_path.iterdir()} >= {"block-overhead.png", "block-gripper.png"}


@pytest.mark.parametrize("args,code,msg", [
    (("locate",), 2, "--seed"),
    (("dance",), 2, "invalid choice"),
])
def test_usage_errors_are_one_line(args, code, msg):
    p = _run(*args)
    assert p.returncode == code
    assert msg in p.stderr and "Traceback" not in p.stderr


@pytest.mark.slow
def test_training_is_repeatable(kb, cell, tmp_path):
    from iras.vision import calibration, train
    cals = calibration.load(kb)
    paths = []
    for k in range(2):
        ex, counts = train.train(cell, cals, seed=5, per_class=1, classes=["block_s6", "peg_up"])
        paths.append(train.save(ex, kb, 5, 1, counts, tmp_path / f"ex{k}.json"))
    assert paths[0].read_bytes() == paths[1].read_bytes()
    data = json.loads(paths[0].read_text())
    assert set(data["classes"]) == {"block_s6", "peg_up"}
