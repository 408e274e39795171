"""The block's boxes are the block with its blind hole; the cell is built from the kb."""

from __future__ import annotations

import math

import numpy as np
import pybullet as pb
from hypothesis import given, settings
from hypothesis import strategies as st

from iras.cell import Cell
from iras.cell.bodies import Box, holed_box_boxes
from iras.geometry.transforms import from_quat
from iras.kb import get_kb

KB = get_kb()
BLOCK = KB.part("block")


def _inside(p, boxes: list[Box]) -> bool:
    for b in boxes:
        R = from_quat(b.quat)[:3, :3]
        q = R.T @ (np.asarray(p) - b.centre)
        if np.all(np.abs(q) <= np.array(b.half) + 1e-12):
            return True
    return False


coord = st.floats(-1.0, 1.0, allow_nan=False)


@settings(max_examples=300, deadline=None)
@given(coord, coord, coord, st.booleans())
def test_block_boxes_are_the_holed_block(u, v, w, covering):
    boxes = holed_box_boxes(BLOCK, covering=covering)
    hx, hy, hz = BLOCK.extents
    p = np.array([u * hx, v * hy, w * hz])
    r = math.hypot(p[0], p[1])
    hole_bottom = hz - BLOCK.hole_depth
    if r < BLOCK.hole_radius - 1e-9 and p[2] > hole_bottom + 1e-9:
        assert not _inside(p, boxes)          # the hole is empty
    elif r > BLOCK.hole_radius * 1.1 and (covering or max(abs(p[0]), abs(p[1])) > 0.0141):
        assert _inside(p, boxes)              # the solid is solid (collision: near the faces)
    assert _inside([0, 0, hole_bottom - 1e-4], boxes)   # the hole is blind


def test_cell_geometry_comes_from_the_kb():
    with Cell(robot=False) as c:
        lo, hi = pb.getAABB(c.world.table, physicsClientId=c.cid)
        assert abs(hi[2] - KB.table.height) < 1e-6
        assert abs(lo[0] - KB.table.x_range[0]) < 1e-3 and abs(hi[1] - KB.table.y_range[1]) < 1e-3
        for name, body in c.parts.items():
            pb.resetBasePositionAndOrientation(body, [0, 0, 2], [0, 0, 0, 1],
                                               physicsClientId=c.cid)
            lo, hi = pb.getAABB(body, physicsClientId=c.cid)
            ext = np.array(KB.part(name).extents)
            assert np.allclose((np.array(hi) - lo) / 2, ext, atol=2e-3), name
            assert abs(pb.getDynamicsInfo(body, -1, physicsClientId=c.cid)[0]
                       - KB.part(name).mass) < 1e-9
