"""--kb DIR reaches every kb lookup of the process: the geometry predicates, the demo's checks."""

from __future__ import annotations

import shutil
import subprocess
import sys

import pytest

from iras.execution import demo
from iras.kb import default_root, package_root, use_root


@pytest.fixture()
def kb_copy(tmp_path):
    dst = tmp_path / "kb"
    shutil.copytree(package_root(), dst)
    parts = (dst / "parts.toml").read_text()
    one = "offsets = [-0.025, -0.010, 0.0, 0.010, 0.025]"
    assert one in parts
    (dst / "parts.toml").write_text(parts.replace(one, "offsets = [0.0]"))
    (dst / "cell.toml").write_text((dst / "cell.toml").read_text()
                                   + '\n[faults.shove]\nkind = "nudge"\npart = "peg"\n')
    yield dst
    use_root(None)


def _grasp_count(*opts: str) -> int:
    out = subprocess.run([sys.executable, "-m", "iras.cli", "query", *opts,
                          "grasps(block, G), length(G, N)"], check=False, capture_output=True,
                         text=True,
                         timeout=120)
    assert out.returncode == 0, out.stderr
    return int(out.stdout.strip().rsplit("N = ", 1)[1].rstrip("."))


def test_the_geometry_predicates_read_the_kb_given(kb_copy):
    # fewer pad offsets in the copy: fewer block grasps, computed by iras.geometry
    assert _grasp_count("--kb", str(kb_copy)) < _grasp_count()


def test_demo_checks_its_options_against_the_kb_given(kb_copy, monkeypatch, tmp_path):
    seen = {}

    def fake_run(seed, out, **kw):
        seen.update(kw, root=default_root())
        return {"success": True, "wall_seconds": 0.0, "planning_cpu_seconds": 0.0,
                "regrasps": {}, "replans": 0}

    monkeypatch.setattr(demo, "run_demo", fake_run)
    with pytest.raises(SystemExit) as exc:       # a fault only the copy names
        demo.main(["--fault", "shove", "--out", str(tmp_path / "a")])
    assert exc.value.code == 2 and not seen
    assert demo.main(["--kb", str(kb_copy), "--fault", "shove", "--out", str(tmp_path / "b")]) == 0
    assert seen["fault"] == "shove" and seen["kb"] == kb_copy.resolve()
    assert seen["root"] == kb_copy.resolve()


@pytest.mark.parametrize("make, message", [
    (lambda p: p, "no parts.toml"),
    (lambda p: p / "missing", "no such folder"),
])
def test_a_bad_kb_folder_is_refused_in_one_line(tmp_path, capsys, make, message):
    with pytest.raises(SystemExit) as exc:
        demo.main(["--kb", str(make(tmp_path)), "--out", str(tmp_path / "o")])
    assert exc.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "argument --kb" in err[0] and message in err[0]
