"""Stable class models: the rest rotation puts the contact face down and scoring agrees."""

import math

import numpy as np

from iras.cell.scoring import stable_class
from iras.vision.models import class_models, world_from_object


def test_models_cover_every_stable_class(kb):
    ms = class_models(kb)
    assert set(ms) == {c for p in kb.parts.values() for c in p.stable_poses}


def test_rest_rotation_matches_the_scoring_module(kb):
    for name, m in class_models(kb).items():
        for yaw in (0.0, 1.0, -2.5):
            T = world_from_object(m, 0.7, -0.2, yaw, kb.table.height)
            assert stable_class(kb, m.part, T) == name


def test_heights(kb):
    ms = class_models(kb)
    assert math.isclose(ms["block_s5"].top_z, 0.040) and math.isclose(ms["block_s1"].top_z, 0.080)
    assert math.isclose(ms["peg_side"].rest_z, kb.part("peg").radius)
    assert math.isclose(ms["peg_up"].top_z, kb.part("peg").length)
    assert ms["block_s6"].hole and not ms["block_s5"].hole
    for m in ms.values():
        if m.outline.size:
            assert np.allclose(m.outline.mean(axis=0), 0.0)
