"""Rendered gripper-camera views of every stable class: class, position and yaw against the truth.

The parts are placed at seeded random poses (allowed in tests); the truth is read back from the
simulator by the test (iras.cell.truth), never by the pipeline.
"""

import math

import numpy as np
import pytest

from iras.cell.truth import true_pose
from iras.vision import features
from iras.vision.metrics import position_error_mm, rotation_error_deg
from iras.vision.models import class_models, world_from_object
from iras.vision.recognize import recognise
from iras.vision.rig import CellEyes
from iras.vision.train import park_others

CLASSES = ["block_s1", "block_s2", "block_s3", "block_s4", "block_s5", "block_s6",
           "peg_side", "peg_up", "peg_down"]


@pytest.mark.slow
@pytest.mark.parametrize("cls", CLASSES)
def test_class_and_pose_from_one_view(kb, cell, locator, cls):
    m = class_models(kb)[cls]
    rng = np.random.default_rng(CLASSES.index(cls) + 17)
    x, y, yaw = rng.uniform(0.6, 0.9), rng.uniform(-0.4, -0.05), rng.uniform(-math.pi, math.pi)
    park_others(cell, m.part)
    cell.place(m.part, world_from_object(m, x, y, yaw, kb.table.height))
    eyes = CellEyes(cell)
    # aim as a coarse overhead location would: a few millimetres off
    assert eyes.move_camera_above(x + rng.normal(0, 0.005), y + rng.normal(0, 0.005))
    wfc = eyes.gripper_camera_pose()
    cal = locator.cals["gripper"]
    obs = features.observe(eyes.gripper_image(), kb, cal, wfc, cal.mask_image(), part=m.part)
    rec = recognise(obs, locator.models, locator.exemplars, cal, wfc, kb.table.height, m.part)
    T_true = true_pose(cell, m.part)
    assert rec.ok, rec.reason
    assert rec.stable_class == cls
    assert position_error_mm(rec.world_from_object, T_true) < 0.5
    sym = kb.part(m.part).symmetry
    assert rotation_error_deg(sym, rec.world_from_object[:3, :3], T_true[:3, :3]) < 0.5


def test_an_empty_view_is_a_failure_with_a_reason(kb, locator):
    img = np.full((480, 640, 3), 46, np.uint8)
    obs = features.observe(img, kb, locator.cals["gripper"], np.eye(4))
    assert not obs.ok and "no part-sized region" in obs.reason
    rec = recognise(obs, locator.models, locator.exemplars, locator.cals["gripper"], np.eye(4),
                    kb.table.height)
    assert not rec.ok and rec.reason == obs.reason


def test_exemplar_classifier_picks_the_nearest_class(locator):
    ex = locator.exemplars
    for cls, mean in ex.means.items():
        assert ex.classify(mean)[0][1] == cls
        # flipping the mark's handedness moves the block and peg classes to their twins
    twins = {"block_s1": "block_s2", "block_s3": "block_s4", "block_s5": "block_s6"}
    for a, b in twins.items():
        v = ex.means[a].copy()
        v[4] = -v[4]
        v[5] = ex.means[b][5]
        assert ex.classify(v, [a, b])[0][1] == b
