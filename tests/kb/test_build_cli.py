"""`iras kb build --check` and `iras kb show PART` from the command line."""

from __future__ import annotations

import shutil

from iras.cli import main
from iras.kb import load_kb


def test_the_shipped_kb_is_built(capsys):
    # every derived file of the committed kb is current (fails after editing kb/parts.toml
    # without running `iras kb build`)
    assert main(["kb", "build", "--check"]) == 0, capsys.readouterr().out
    assert "every derived file is current" in capsys.readouterr().out


def test_check_exits_1_on_a_changed_part(tmp_path, capsys):
    dst = tmp_path / "kb"
    shutil.copytree(load_kb().root, dst)
    p = dst / "parts.toml"
    p.write_text(p.read_text().replace("mass = 0.040", "mass = 0.045", 1))
    assert main(["kb", "build", "--check", "--kb", str(dst)]) == 1
    out = capsys.readouterr().out
    assert "derived/peg.json: missing or stale" in out and "run 'iras kb build'" in out
    assert "derived/block.json" not in out


def test_bad_folders_and_parts_are_one_line_rc_2(tmp_path, capsys):
    assert main(["kb", "build", "--kb", str(tmp_path)]) == 2
    assert "not a kb folder" in capsys.readouterr().err
    assert main(["kb", "show", "nosuchpart"]) == 2
    err = capsys.readouterr().err
    assert "unknown part 'nosuchpart'" in err and len(err.strip().splitlines()) == 1


def test_show_prints_and_renders_a_sheet(tmp_path, capsys):
    png = tmp_path / "block.png"
    assert main(["kb", "show", "block", "--png", str(png)]) == 0
    out = capsys.readouterr().out
    for text in ("block_s5", "came back 4/4", "excluded f1/f2: width 80 mm", "G*: 36 vertices",
                 "21 collision boxes", f"sheet: {png}"):
        assert text in out, text
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 5000
