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
        ("parts.toml", '["seat", "f6"]', '["sit", "f6"]', None, "unknown face 'sit' of fixture 'clamp'"),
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


def _kb_copy(tmp_path):
    dst = tmp_path / "kb"
    shutil.copytree(load_kb().root, dst)
    return dst


def _second_fixture(dst):
    cell = (dst / "cell.toml").read_text()
    start = cell.index("[fixtures.clamp]")
    end = cell.index("[cameras.overhead]")
    vice = cell[start:end].replace("[fixtures.clamp", "[fixtures.vice")
    (dst / "cell.toml").write_text(cell[:end] + vice + cell[end:])


def test_fixtures_are_read_by_name():
    kb = load_kb()
    assert set(kb.fixtures) == {"clamp"}
    clamp = kb.fixture("clamp")
    assert clamp.name == "clamp" and {"seat", "fixed_jaw"} <= set(clamp.faces)
    assert not hasattr(kb, "clamp")  # no fixture is reached by a name written in Python
    with pytest.raises(KbError, match=r"unknown fixture 'vise' \(known: clamp\)"):
        kb.fixture("vise")


def test_several_fixtures_load(tmp_path):
    dst = _kb_copy(tmp_path)
    _second_fixture(dst)
    kb = load_kb(dst)
    assert set(kb.fixtures) == {"clamp", "vice"}
    assert kb.fixture("vice").faces["seat"] == kb.fixture("clamp").faces["seat"]


@pytest.mark.parametrize(
    "old,new,expect_msg",
    [
        ('fixture = "clamp"', 'fixture = "vise"', "unknown fixture 'vise' (known: clamp, vice)"),
        ('["fixed_jaw", "f1"]', '["jaw", "f1"]', "unknown face 'jaw' of fixture 'clamp'"),
        ('["fixed_jaw", "f1"]', '["fixed_jaw", "f9"]', "unknown part face 'f9'"),
        ('fixture = "clamp"', "fixture = 3", "expected a string"),
    ],
)
def test_fixturing_is_checked_against_the_named_fixture(tmp_path, old, new, expect_msg):
    dst = _kb_copy(tmp_path)
    _second_fixture(dst)
    text = (dst / "parts.toml").read_text()
    assert old in text
    (dst / "parts.toml").write_text(text.replace(old, new, 1))
    with pytest.raises(KbError) as info:
        load_kb(dst)
    assert expect_msg in info.value.message
    assert info.value.path.endswith("parts.toml") and info.value.line is not None
