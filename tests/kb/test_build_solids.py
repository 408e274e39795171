"""The solid primitives: box, cylinder, box_with_holes (the shipped block is one instance)."""

from __future__ import annotations

import math
import shutil

import numpy as np
import pytest

from iras.errors import KbError
from iras.kb import load_kb

PLATE = """
[parts.plate]
shape = "box_with_holes"
size = [0.100, 0.060, 0.030]
mass = 0.30
friction = 1.0
color = [0.5, 0.6, 0.7, 1.0]
symmetry = "none"

[[parts.plate.holes]]
name = "wide"
at = [-0.022, 0.0]
radius = 0.008
depth = 0.020

[[parts.plate.holes]]
name = "narrow"
at = [0.026, 0.005]
radius = 0.005
through = true

[parts.plate.faces]
f1 = [1.0, 0.0, 0.0, 0.050]
f2 = [-1.0, 0.0, 0.0, 0.050]
f3 = [0.0, 1.0, 0.0, 0.030]
f4 = [0.0, -1.0, 0.0, 0.030]
f5 = [0.0, 0.0, 1.0, 0.015]
f6 = [0.0, 0.0, -1.0, 0.015]

[parts.plate.stable_poses]
plate_s5 = "f5"
plate_s6 = "f6"

[parts.plate.grasping]
face_pairs = [["f3", "f4"], ["f5", "f6"]]
offsets = [-0.040, -0.022, 0.0, 0.026, 0.040]
tip_depths = [0.020]
approach_angles_deg = [0.0, 90.0, 180.0, 270.0]
"""


def _kb_with(tmp_path, text: str, old: str | None = None, new: str | None = None):
    dst = tmp_path / "kb"
    shutil.copytree(load_kb().root, dst, ignore=shutil.ignore_patterns("regrasp", "vision"))
    p = dst / "parts.toml"
    body = p.read_text()
    cut = body.index("[mates.")
    part = text if old is None else text.replace(old, new, 1)
    assert old is None or old in text, old
    p.write_text(body[:cut] + part + "\n" + body[cut:])
    return dst


def test_the_shipped_block_is_a_box_with_one_blind_hole():
    b = load_kb().part("block")
    assert b.solid == "box" and b.shape == "box_with_blind_hole"
    (h,) = b.holes
    assert (h.name, h.face, h.x, h.y, h.radius, h.depth, h.through) == \
        ("hole", "f5", 0.0, 0.0, 0.010, 0.030, False)
    assert (b.hole_radius, b.hole_depth) == (0.010, 0.030)
    assert load_kb().part("peg").solid == "cylinder" and load_kb().part("peg").holes == ()


def test_a_plate_with_two_holes_loads(tmp_path):
    kb = load_kb(_kb_with(tmp_path, PLATE))
    p = kb.part("plate")
    assert [h.name for h in p.holes] == ["wide", "narrow"]
    assert p.hole("narrow").through and p.hole("narrow").depth == pytest.approx(0.030)
    assert p.hole("wide").depth == 0.020 and not p.hole("wide").through
    with pytest.raises(KbError, match="unknown hole 'x'"):
        p.hole("x")


@pytest.mark.parametrize("old,new,key,msg", [
    ('at = [-0.022, 0.0]', 'at = [-0.040, 0.0]', "parts.plate.holes[0].at", "inside the face"),
    ('at = [0.026, 0.005]', 'at = [-0.002, 0.0]', "parts.plate.holes[1].at", "too close to hole"),
    ("through = true", "through = true\ndepth = 0.01", "parts.plate.holes[1].depth",
     "through hole has no depth"),
    ("depth = 0.020", "depth = 0.030", "parts.plate.holes[0].depth", "shallower than the part"),
    ("depth = 0.020", "", "parts.plate.holes[0].depth", "missing key"),
    ('name = "wide"', 'name = "f1"', "parts.plate.holes[0].name", "already a face or hole"),
    ('name = "narrow"', 'name = "wide"', "parts.plate.holes[1].name", "already a face or hole"),
    ('name = "wide"', 'name = "wide"\nface = "f1"', "parts.plate.holes[0].face", "[0, 0, 1] only"),
    ("radius = 0.008", "radius = -0.008", "parts.plate.holes[0].radius", "positive"),
    ('shape = "box_with_holes"', 'shape = "sphere"', "parts.plate.shape",
     "unknown shape 'sphere' (expected one of box, box_with_blind_hole"),
])
def test_bad_holes_are_refused_with_their_key(tmp_path, old, new, key, msg):
    with pytest.raises(KbError) as exc:
        load_kb(_kb_with(tmp_path, PLATE, old, new))
    assert key in str(exc.value) and msg in str(exc.value), str(exc.value)


def test_a_plain_box_needs_no_holes(tmp_path):
    text = PLATE.replace('shape = "box_with_holes"', 'shape = "box"')
    cut = text.index("[[parts.plate.holes]]")
    text = text[:cut] + text[text.index("[parts.plate.faces]"):]
    p = load_kb(_kb_with(tmp_path, text)).part("plate")
    assert p.solid == "box" and p.holes == ()


def test_com_grasps_and_cell_boxes_see_every_hole(tmp_path):
    pytest.importorskip("pybullet")
    from iras.cell.bodies import holed_box_boxes
    from iras.geometry import grasps as G
    from iras.geometry.placements import holed_box_com
    from iras.geometry.transforms import from_quat

    kb = load_kb(_kb_with(tmp_path, PLATE))
    p = kb.part("plate")
    # the centre of mass moves away from the holes (volume-weighted), and down (blind hole)
    com = holed_box_com(p)
    v = [math.pi * h.radius ** 2 * h.depth for h in p.holes]
    total = 0.1 * 0.06 * 0.03
    assert com[0] == pytest.approx(-(v[0] * -0.022 + v[1] * 0.026) / (total - sum(v)))
    assert com[2] == pytest.approx(-(v[0] * 0.005 + v[1] * 0.0) / (total - sum(v)))
    # grasp pads on f5/f6 clear both holes; offsets that would cover a hole are dropped
    raw, _ = G._box_grasps(kb, p)
    gg = G.gripper_geometry(kb)
    zs = [g for g in raw if set(g["faces"]) == {"f5", "f6"}]
    assert zs and len(zs) < 4 * 5
    for g in zs:
        for h in p.holes:
            assert not G._pad_hits_hole(g["p"], g["R"], gg, h, 0.002)
    # the cell's boxes: each hole empty to its depth, the blind one closed below, solid elsewhere
    for covering in (False, True):
        boxes = holed_box_boxes(p, covering=covering)

        def inside(q, boxes=boxes):
            for b in boxes:
                R = from_quat(b.quat)[:3, :3]
                d = R.T @ (np.asarray(q) - b.centre)
                if np.all(np.abs(d) <= np.array(b.half) + 1e-12):
                    return True
            return False

        for h in p.holes:
            for z in np.linspace(0.015 - h.depth + 1e-4, 0.015 - 1e-4, 5):
                assert not inside([h.x + 0.7 * h.radius, h.y, z]), (h.name, z)
        assert inside([-0.022, 0.0, 0.015 - 0.020 - 1e-4])        # "wide" is blind
        assert not inside([0.026, 0.005, -0.015 + 1e-4])          # "narrow" goes through
        for q in ([0.045, 0.025, 0.0], [-0.045, -0.025, 0.01], [0.0, 0.025, 0.012],
                  [0.004, 0.0, 0.0]):
            assert inside(q), q


@pytest.mark.parametrize("old,new,msg", [
    ('symmetry = "none"', 'symmetry = "c2z"', "hole 'wide' at (-0.022, 0) has no twin"),
    ('symmetry = "none"', 'symmetry = "cylinder"', "'cylinder' is for cylinders"),
    ('symmetry = "none"', 'symmetry = "none"', ""),
])
def test_the_build_checks_the_declared_symmetry(tmp_path, old, new, msg):
    from iras.derive.build import check_symmetry
    p = load_kb(_kb_with(tmp_path, PLATE, old, new)).part("plate")
    assert (msg in check_symmetry(p)) if msg else check_symmetry(p) == ""


def test_a_c2z_box_needs_twin_holes(tmp_path):
    from iras.derive.build import check_symmetry
    text = PLATE.replace('symmetry = "none"', 'symmetry = "c2z"')
    text = text.replace('at = [0.026, 0.005]', 'at = [0.022, 0.0]').replace(
        'radius = 0.005\nthrough = true', 'radius = 0.008\ndepth = 0.020')
    assert check_symmetry(load_kb(_kb_with(tmp_path, text)).part("plate")) == ""
    assert check_symmetry(load_kb().part("block")) == ""


def _ray_top(cid, body, x, y):
    import pybullet as pb
    hit = pb.rayTest([x, y, 0.2], [x, y, -0.2], physicsClientId=cid)[0]
    return None if hit[0] != body else hit[3][2]


@pytest.mark.parametrize("which", ["block", "plate"])
def test_every_ring_box_is_in_the_cell_body(tmp_path, which):
    # pybullet keeps only 16 children of a shape array: the block's 21 boxes lost the ring's
    # -y quarter (a ray just outside the hole at 270 deg fell to the hole bottom); a part's
    # boxes now go 16 to a link
    pb = pytest.importorskip("pybullet")
    from iras.cell.bodies import make_part
    kb = load_kb() if which == "block" else load_kb(_kb_with(tmp_path, PLATE))
    p = kb.part(which)
    cid = pb.connect(pb.DIRECT)
    try:
        body = make_part(kb, which, cid, position=(0.0, 0.0, 0.0))
        hz = p.extents[2]
        for h in p.holes:
            for k in range(32):
                a = 2 * math.pi * (k + 0.5) / 32
                cx, cy = math.cos(a), math.sin(a)
                z = _ray_top(cid, body, h.x + (h.radius + 0.0015) * cx,
                             h.y + (h.radius + 0.0015) * cy)
                assert z == pytest.approx(hz, abs=1e-6), (h.name, k)       # the ring's top
                z = _ray_top(cid, body, h.x + 0.8 * h.radius * cx, h.y + 0.8 * h.radius * cy)
                if h.through:
                    assert z is None, (h.name, k)                           # open through
                else:
                    assert z == pytest.approx(hz - h.depth, abs=1e-6), (h.name, k)  # its bottom
        total = sum(pb.getDynamicsInfo(body, link, physicsClientId=cid)[0]
                    for link in range(-1, pb.getNumJoints(body, physicsClientId=cid)))
        assert total == pytest.approx(p.mass, abs=5e-4)
    finally:
        pb.disconnect(cid)
