"""The kb loads, and malformed kb files give located errors naming file, line and key."""

import shutil

import pytest

from iras.errors import KbError
from iras.kb import load_kb


def test_kb_loads():
    kb = load_kb()
    assert set(kb.parts) >= {"block", "peg"}
    block = kb.part("block")
    assert block.size == (0.080, 0.060, 0.040)
    peg = kb.part("peg")
    clearance = 2 * (block.hole_radius - peg.radius)
    assert 0 < clearance <= 0.0005 + 1e-12
    assert len(kb.robot.lower) == 6 and all(lo < hi for lo, hi in zip(kb.robot.lower, kb.robot.upper))
    assert kb.gripper.max_opening < block.size[0]  # the long pair cannot be grasped
    assert len(block.fiducials) == 6
    assert kb.digest


@pytest.mark.parametrize(
    "file,old,new,expect_line_text,expect_msg",
    [
        ("parts.toml", "mass = 0.25", 'mass = "heavy"', 'mass = "heavy"', "expected a number"),
        ("parts.toml", "f5 = [0.0, 0.0, 1.0, 0.020]", "f5 = [0.0, 0.0, 2.0, 0.020]", "f5 =", "unit vector"),
        ("cell.toml", "height = 0.45", "height = [", None, "TOML syntax"),
        ("robot.toml", "flange = 0.125", "flange = -1.0", "flange =", "positive"),
        ("parts.toml", 'block_s1 = "f1"', 'block_s1 = "f9"', "block_s1", "unknown face"),
        ("parts.toml", '["seat", "f6"]', '["sit", "f6"]', None, "unknown clamp face"),
    ],
)
def test_kb_errors_are_located(tmp_path, file, old, new, expect_line_text, expect_msg):
    src = load_kb().root
    dst = tmp_path / "kb"
    shutil.copytree(src, dst)
    text = (dst / file).read_text()
    assert old in text
    (dst / file).write_text(text.replace(old, new, 1))
    with pytest.raises(KbError) as info:
        load_kb(dst)
    err = info.value
    assert err.path.endswith(file)
    assert err.line is not None
    assert expect_msg in err.message
    report = err.located()
    assert f"{file}:{err.line}" in report
    if expect_line_text:
        assert expect_line_text in err.source_line
