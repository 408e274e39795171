"""Pose errors modulo the part's symmetry."""

import math

import numpy as np
import pytest

from iras.geometry.transforms import rot3
from iras.vision.metrics import rotation_error_deg

R0 = rot3("x", 0.3) @ rot3("z", 1.1)

ROWS = [
    ("c2z", R0, 0.0),
    ("c2z", R0 @ rot3("z", math.pi), 0.0),              # the block's half turn is a symmetry
    ("c2z", R0 @ rot3("z", math.radians(2.0)), 2.0),
    ("c2z", R0 @ rot3("x", math.pi), 180.0),            # upside down is not
    ("cylinder", R0 @ rot3("z", 1.3), 0.0),             # any turn about the axis
    ("cylinder", R0 @ rot3("x", math.pi), 0.0),         # end over end
    ("cylinder", R0 @ rot3("y", math.radians(3.0)), 3.0),
    ("none", R0 @ rot3("z", math.pi), 180.0),
]


@pytest.mark.parametrize("sym,R,want", ROWS)
def test_rotation_error_table(sym, R, want):
    assert rotation_error_deg(sym, R, R0) == pytest.approx(want, abs=1e-4)


def test_unknown_symmetry_is_an_error():
    with pytest.raises(ValueError, match="no finite rotation list"):
        rotation_error_deg("d4h", np.eye(3), np.eye(3))
