"""No obstacle where there is none, under sensor errors: a lens brings the table's edge into
the overhead view, and the blurred floor beside it must not read as grey obstacles (realistic
seeds 9 and 17, moderate 3, 9, 12, 17 saw phantom boxes along the edge and failed their runs)."""

from __future__ import annotations

import pytest

from iras.cell import Cell, noise, sensors
from iras.kb import sensing
from iras.kb.loader import get_kb
from iras.vision import calibration
from iras.vision.calibrate import level_calibration
from iras.vision.obstacles import find_obstacles, table_roi


@pytest.fixture(scope="module")
def kb():
    return get_kb()


@pytest.mark.parametrize("level, seed", [("realistic", 9), ("realistic", 17), ("moderate", 3),
                                         ("moderate", 12), ("moderate", 17)])
def test_an_empty_table_has_no_obstacle(kb, level, seed):
    lv = sensing.level(level)
    over = calibration.load(kb, level_calibration(kb, lv))["overhead"]
    with Cell(kb) as cell:
        noise.install(cell, lv, seed)
        cell.throw(seed)
        image = sensors.overhead_image(cell)
    found = find_obstacles(image, over, kb, table_roi(over, kb))
    assert found == [], [(o.shape.centre if hasattr(o.shape, "centre") else o) for o in found]
