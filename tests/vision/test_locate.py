"""The locate sensory request end to end: thrown scenes, and parts placed touching."""

import numpy as np
import pytest

from iras.cell import scoring
from iras.cell.truth import true_pose
from iras.execution.monitor import Monitor
from iras.vision import overhead
from iras.vision.locator import Located, VisionError
from iras.vision.metrics import position_error_mm, rotation_error_deg
from iras.vision.models import class_models, world_from_object
from iras.vision.rig import CellEyes, serve


@pytest.mark.slow
@pytest.mark.parametrize("seed", [4, 11])
def test_thrown_parts_are_located(kb, cell, locator, seed):
    cell.throw(seed)
    mon = Monitor(cell, locator)
    for part in sorted(cell.parts):
        CellEyes(cell).go_home()
        T_true = true_pose(cell, part)
        found = mon.serve(locator.start(part))
        assert isinstance(found, Located) and found.part == part
        assert not found.touching, found.reason
        assert found.stable_class == scoring.stable_class(kb, part, T_true)
        assert position_error_mm(found.world_from_object, T_true) < 1.0
        assert rotation_error_deg(kb.part(part).symmetry, found.world_from_object[:3, :3],
                                  T_true[:3, :3]) < 1.0
        assert found.confidence > 0.5


def _place_touching(kb, cell):
    ms = class_models(kb)
    blk = world_from_object(ms["block_s5"], 0.75, -0.20, 0.0, kb.table.height)
    # the peg lying along the block's +x face, touching it
    peg = world_from_object(ms["peg_side"], 0.75 + 0.040 + kb.part("peg").radius, -0.20,
                            0.0, kb.table.height)
    cell.place("block", blk)
    cell.place("peg", peg)
    cell.step(5)


@pytest.mark.slow
def test_touching_parts_are_reported_touching(kb, cell, locator):
    cell.reset()
    _place_touching(kb, cell)
    eyes = CellEyes(cell)
    eyes.go_home()
    blobs = locator.blobs(eyes.overhead_image())
    assert any(b.touching and "colours of block and peg" in b.reason for b in blobs)
    for part in ("block", "peg"):
        eyes.go_home()
        found = serve(locator.start(part), eyes)
        assert found.touching and found.reason
        assert found.confidence <= 0.3


@pytest.mark.slow
def test_separate_parts_give_one_clean_blob_each(kb, cell, locator):
    cell.reset()
    ms = class_models(kb)
    truth = {"block": (0.68, -0.30), "peg": (0.86, -0.10)}
    cell.place("block", world_from_object(ms["block_s3"], *truth["block"], 0.4, kb.table.height))
    cell.place("peg", world_from_object(ms["peg_up"], *truth["peg"], 0.0, kb.table.height))
    eyes = CellEyes(cell)
    eyes.go_home()
    blobs = locator.blobs(eyes.overhead_image())
    assert sorted(b.part for b in blobs) == ["block", "peg"]
    for b in blobs:
        assert not b.touching, b.reason
        assert np.hypot(*(np.array(b.position) - truth[b.part])) < 0.02
        assert b.classes                      # fits some trained footprint of its part


def test_a_missing_part_is_an_error_with_a_reason(kb, locator):
    class Blind:
        def overhead_image(self):
            return np.full((480, 640, 3), 46, np.uint8)

        def go_home(self):
            pass
    with pytest.raises(VisionError, match="no peg-coloured region"):
        serve(locator.start("peg"), Blind())
    with pytest.raises(VisionError, match="unknown part"):
        serve(locator.start("gear"), Blind())
    assert overhead.locate_part([], "peg")[0] is None


@pytest.mark.slow
@pytest.mark.parametrize("along", [0.0, 0.006, -0.009])
def test_a_clamped_block_is_measured_along_the_jaws(kb, cell, locator, along):
    """In the clamp the overhead search leaves the block out; the gripper camera measures it
    at the seat's height, in the class the fixture put it in."""
    from iras.cell import motion
    from iras.geometry.fixture import fixture_pose, world_from_fixture
    from iras.geometry.placements import down_face

    cell.reset()
    FT = fixture_pose(kb, "block", "clamp").world_from_object_fixtured
    jaws = world_from_fixture(kb, "clamp")[:3, 1]
    placed = np.array(FT)
    placed[:3, 3] += along * jaws + [0.0, 0.0, 0.001]
    cell.place("block", placed)
    cell.step(30)
    motion.fixture_jaws(cell, "clamp", close=True)
    T_true = true_pose(cell, "block")
    eyes = CellEyes(cell)
    seat_z = kb.table.height + kb.fixture("clamp").faces["seat"].offset
    found = serve(locator.measure("block", FT, seat_z, down_face("block", FT)), eyes)
    assert found.stable_class == down_face("block", FT)
    err = found.world_from_object[:3, 3] - T_true[:3, 3]
    assert np.hypot(err[0], err[1]) < 0.5e-3, err
    assert abs(float((found.world_from_object[:3, 3] - FT[:3, 3]) @ jaws) - along) < 1.0e-3
    # error rows: a class whose top face is another shape does not fit (a part not resting
    # as planned, e.g. tilted in the jaws); a class of another part is refused
    other = "block_s3" if down_face("block", FT) != "block_s3" else "block_s1"
    with pytest.raises(VisionError, match="does not rest in"):
        serve(locator.measure("block", FT, seat_z, other), eyes)
    motion.fixture_jaws(cell, "clamp", close=False)
    with pytest.raises(VisionError, match="not a stable class"):
        serve(locator.measure("block", FT, seat_z, "peg_side"), eyes)
