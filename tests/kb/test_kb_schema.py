"""kb values are checked for type and range; every refusal is `file:line: key: message`."""

import shutil

import pytest

from iras.errors import KbError
from iras.kb import load_kb


@pytest.fixture
def kb_copy(tmp_path):
    dst = tmp_path / "kb"
    shutil.copytree(load_kb().root, dst, ignore=shutil.ignore_patterns("regrasp", "vision"))
    return dst


def _edit(dst, file, old, new):
    text = (dst / file).read_text()
    assert old in text, old
    (dst / file).write_text(text.replace(old, new, 1))


@pytest.mark.parametrize(
    "file,old,new,key,line_text,msg",
    [
        ("parts.toml", "size = [0.080, 0.060, 0.040]", "size = [0.0, 0.060, 0.040]",
         "parts.block.size", "size =", "expected a positive number"),
        ("parts.toml", "size = [0.080, 0.060, 0.040]", "size = [0.080, -0.06, 0.040]",
         "parts.block.size", "size =", "expected a positive number"),
        ("parts.toml", "radius = 0.00975", "radius = 0", "parts.peg.radius", "radius =",
         "positive"),
        ("parts.toml", "length = 0.060 ", "length = -0.06 ", "parts.peg.length", "length =",
         "positive"),
        ("parts.toml", "mass = 0.040", "mass = 0.0", "parts.peg.mass", "mass =", "positive"),
        ("parts.toml", "placement_yaw_step_deg = 30.0", "placement_yaw_step_deg = 0",
         "parts.block.grasping.placement_yaw_step_deg", "placement_yaw_step_deg",
         "(0, 360] degrees"),
        ("parts.toml", "offsets = [-0.025, -0.010, 0.0, 0.010, 0.025]", 'offsets = "abc"',
         "parts.block.grasping.offsets", "offsets =", "expected a list of numbers"),
        ("parts.toml", "offsets = [-0.025, -0.010, 0.0, 0.010, 0.025]", 'offsets = [0.0, "x"]',
         "parts.block.grasping.offsets", "offsets =", "expected a number"),
        ("parts.toml", "tip_depths = [0.025, 0.035]", "tip_depths = []",
         "parts.block.grasping.tip_depths", "tip_depths", "expected a list"),
        ("parts.toml", 'face_pairs = [["f1", "f2"]', 'face_pairs = [["f1", "f7"]',
         "parts.block.grasping.face_pairs", "face_pairs", "unknown face 'f7'"),
        ("parts.toml", '"end_top", "end_bottom"]', '"end_top", "sideways"]',
         "parts.peg.grasping.approaches", "approaches", "expected one of side+"),
        ("parts.toml", "hole_radius = 0.0100", "hole_radius = 0.0400",
         "parts.block.hole_radius", "hole_radius", "narrower than the part"),
        ("parts.toml", "color = [0.90, 0.55, 0.20, 1.0]", "color = [0.90, 0.55, 2.0, 1.0]",
         "parts.block.color", "color =", "[0, 1]"),
        ("parts.toml", "mate_vector = [0.0, 0.0, -1.0]", "mate_vector = [0.0, 0.0, 0.0]",
         "mates.peg_in_hole.mate_vector", "mate_vector", "non-zero"),
        ("parts.toml", "contact_face_pairs = [[", "contact_face_pairs = [3, [",
         "fixturing.block_in_clamp.contact_face_pairs", "contact_face_pairs", "pairs"),
        ("parts.toml", '["fixed_jaw", "f1"]]', '["fixed_jaw", "f1"], ["seat", "f6"]]',
         "fixturing.block_in_clamp.contact_face_pairs", "contact_face_pairs", "list of 2 [name"),
        ("parts.toml", "approach_distance = 0.050", "approach_distance = -0.05",
         "mates.peg_in_hole.approach_distance", "approach_distance", "positive"),
        ("cell.toml", "base_size = [0.180, 0.120, 0.020]", "base_size = [0.180, 0.0, 0.020]",
         "fixtures.clamp.base_size", "base_size", "positive"),
        ("cell.toml", "min_opening = 0.0", "min_opening = 0.5", "fixtures.clamp.min_opening",
         "min_opening", "less than max_opening"),
        ("cell.toml", "fov_deg = 50.0", "fov_deg = 200.0", "cameras.overhead.fov_deg",
         "fov_deg", "below 180"),
        ("cell.toml", "width = 640", "width = 0", "cameras.overhead.width", "width",
         "positive integer"),
        ("cell.toml", "far = 3.0", "far = 0.05", "cameras.overhead.far", "far =", "far > near"),
        ("cell.toml", "view_height = 0.25", "view_height = 0", "cameras.gripper.view_height",
         "view_height", "positive"),
        ("cell.toml", "direction = [0.3, 0.2, 1.0]", "direction = [0, 0, 0]", "light.direction",
         "direction", "non-zero"),
        ("cell.toml", "size = [0.15, 0.15, 0.03]", "size = [0.15, -0.15, 0.03]",
         "bins[0].size", "size =", "positive"),
        ("robot.toml", "min_opening = 0.0", "min_opening = -0.01", "gripper.min_opening",
         "min_opening", ">= 0"),
        ("robot.toml", "link_mass = [30.0, 25.0, 15.0, 3.0, 2.0, 1.0]", "link_mass = [30.0]",
         "robot.links.link_mass", "link_mass", "list of 6"),
        ("robot.toml", "ft_sensor = true", 'ft_sensor = "yes"', "gripper.ft_sensor",
         "ft_sensor", "true or false"),
        ("fiducials.toml", "vertices = [[-0.0400, 0.0250, 0.0150]",
         'vertices = [["a", 0.0250, 0.0150]', "fiducial[1].vertices", "[[-0.0400", "number"),
    ],
)
def test_bad_values_are_refused_where_they_are(kb_copy, file, old, new, key, line_text, msg):
    _edit(kb_copy, file, old, new)
    with pytest.raises(KbError) as info:
        load_kb(kb_copy)
    err = info.value
    assert err.path == str(kb_copy / file)
    assert err.message.startswith(f"{key}: ") and msg in err.message
    assert err.line is not None and str(err).startswith(f"{kb_copy / file}:{err.line}:")
    if line_text is not None and not line_text.startswith("[["):
        assert line_text in err.source_line


def test_a_fiducial_row_error_points_at_that_row(kb_copy):
    _edit(kb_copy, "fiducials.toml", "vertices = [[-0.0400, 0.0250, 0.0150]",
          'vertices = [["a", 0.0250, 0.0150]')
    with pytest.raises(KbError) as info:
        load_kb(kb_copy)
    assert '"a"' in info.value.source_line        # the second [[fiducial]], not the first


def test_a_toml_syntax_error_names_the_broken_line(kb_copy):
    _edit(kb_copy, "cell.toml", "height = 0.45", "height = [")
    lines = (kb_copy / "cell.toml").read_text().splitlines()
    want = next(i for i, ln in enumerate(lines, 1) if ln.startswith("height = ["))
    with pytest.raises(KbError) as info:
        load_kb(kb_copy)
    assert info.value.line == want and "TOML syntax" in info.value.message
    assert info.value.source_line.startswith("height = [")


@pytest.mark.parametrize(
    "text,line,col",
    [
        ("a = 1\nb = \nc = 2\n", 2, 5),                 # where tomllib says is right
        ("a = 1\nb = [\nc = 2\n", 2, 5),                # an open array: its own line
        ("a = {x = 1,\nc = 2\n", 1, 12),                # an inline table cut by a newline
        ('a = """x\nb = 1\n', 1, 5),                    # an open string, at the end
        ("x = [\n 1,\n oops\n]\n", 3, 2),               # a bad item inside an open array
    ],
)
def test_toml_syntax_lines(tmp_path, text, line, col):
    from iras.kb.tomlfile import TomlFile

    (tmp_path / "t.toml").write_text(text)
    with pytest.raises(KbError) as info:
        TomlFile(tmp_path / "t.toml")
    assert (info.value.line, info.value.column) == (line, col)


def test_a_missing_kb_file_keeps_its_path(kb_copy):
    (kb_copy / "robot.toml").unlink()
    with pytest.raises(KbError) as info:
        load_kb(kb_copy)
    assert str(kb_copy / "robot.toml") in str(info.value)
    assert "cannot read kb file" in str(info.value)


def test_a_non_utf8_kb_file_is_a_located_kb_error(kb_copy):
    raw = (kb_copy / "parts.toml").read_bytes()
    at = raw.index(b"symmetry = ")
    (kb_copy / "parts.toml").write_bytes(raw[:at] + b"# caf\xe9\n" + raw[at:])
    with pytest.raises(KbError) as info:
        load_kb(kb_copy)
    err = info.value
    assert err.path == str(kb_copy / "parts.toml") and "not UTF-8" in err.message
    assert err.line == raw[:at].count(b"\n") + 1
    assert str(err).startswith(f"{kb_copy / 'parts.toml'}:{err.line}:")
