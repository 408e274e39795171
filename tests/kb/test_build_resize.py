"""Issue 14 acceptance: changing a part's size in kb/parts.toml and running `iras kb build` is all
it takes. A kb copy gets a thicker peg and a wider hole (the same 0.5 mm diametral clearance);
before the build the demo refuses the stale derived data, after it seed 7 assembles."""

from __future__ import annotations

import shutil

import pytest

from iras.kb import load_kb

PEG_R, HOLE_R = 0.0115, 0.01175      # from 9.75 mm and 10.0 mm


def _resized(tmp_path):
    dst = tmp_path / "kb"
    shutil.copytree(load_kb().root, dst)
    p = dst / "parts.toml"
    text = p.read_text()
    for old, new in (("radius = 0.00975", f"radius = {PEG_R}"),
                     ("hole_radius = 0.0100", f"hole_radius = {HOLE_R}")):
        assert text.count(old) == 1, old
        text = text.replace(old, new)
    p.write_text(text)
    return dst


@pytest.mark.slow
def test_a_thicker_peg_in_a_wider_hole_is_built_and_assembled(tmp_path):
    from iras.execution.demo import run_demo
    from iras.derive.build import build, check
    from iras.vision import train
    root = _resized(tmp_path)
    kb = load_kb(root)
    assert kb.part("peg").radius == PEG_R and kb.part("block").hole("hole").radius == HOLE_R
    assert kb.part("peg").faces["side"].offset == PEG_R          # the cylinder's own faces
    # stale: the copied exemplars and G* are of the old sizes (never used silently)
    stale = check(root)
    assert any("exemplars.json: stale for block, peg" in s for s in stale), stale
    assert any("regrasp/peg.json: missing or stale" in s for s in stale), stale
    assert train.stale_parts(kb, {**train.part_digests(kb), "block": "x", "peg": "y"}) == ["block", "peg"]
    rep = build(root, drops=4, log=lambda *_: None)
    assert rep.trained and check(root) == []
    assert rep.built["peg"]["grasps"]["widths"] == [2 * PEG_R]
    report = run_demo(7, tmp_path / "run", quiet=True, pictures=False, kb=root)
    assert report["success"], report["failure"]
