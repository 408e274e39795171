"""Sensors: the camera model matches the rendered images; width and F/T read what they should."""

from __future__ import annotations

import numpy as np
import pytest

from iras.cell import Cell, motion, scripted, sensors
from iras.cell.truth import depth_and_segmentation, true_pose


@pytest.fixture(scope="module")
def cell():
    c = Cell()
    c.place("block", scripted.flat_pose(c, "block", "f6", 0.80, -0.20, 0.3))
    c.place("peg", scripted.flat_pose(c, "peg", "bottom", 0.70, 0.10))
    c.step(30)
    yield c
    c.close()


def _project(spec, p_world):
    p = np.linalg.inv(spec.world_from_camera) @ np.array([*p_world, 1.0])
    uvw = spec.K @ p[:3]
    return uvw[:2] / uvw[2]


def test_overhead_image_shape_and_camera_model(cell):
    spec = sensors.camera_spec(cell, "overhead")
    img = sensors.overhead_image(cell)
    assert img.shape == (spec.height, spec.width, 3) and img.dtype == np.uint8
    # the block's top-face centre is the hole: project a point on the top face beside it
    B = true_pose(cell, "block")
    top = B @ np.array([0.03, 0.0, 0.02, 1.0])
    c, r = np.round(_project(spec, top[:3])).astype(int)
    colour = np.array(cell.kb.part("block").color[:3]) * 255
    assert np.abs(img[r, c].astype(float) - colour).max() < 90
    # segmentation (truth API) agrees at that pixel
    _, seg, names = depth_and_segmentation(cell, "overhead")
    assert names.get(int(seg[r, c])) == "block"


def test_projection_matches_the_renderer_to_a_pixel(cell):
    spec = sensors.camera_spec(cell, "overhead")
    depth, seg, _names = depth_and_segmentation(cell, "overhead")
    peg_id = cell.parts["peg"]
    P = true_pose(cell, "peg")
    top_centre = (P @ np.array([0, 0, cell.kb.part("peg").length / 2, 1.0]))[:3]
    top_depth = spec.world_from_camera[2, 3] - top_centre[2]
    # the top face only (the side is seen off-axis and would bias the centroid)
    rows, cols = np.nonzero((seg == peg_id) & (np.abs(depth - top_depth) < 0.0015))
    assert len(rows) > 20
    c, r = _project(spec, top_centre)
    assert abs(cols.mean() - c) < 0.35 and abs(rows.mean() - r) < 0.35, (cols.mean() - c,
                                                                   rows.mean() - r)
    # metric depth at the peg's top centre
    assert abs(depth[round(r), round(c)] - (spec.world_from_camera[2, 3]
                                                      - top_centre[2])) < 0.003


def test_gripper_camera_pose_from_encoders_matches_where_it_is(cell):
    from iras.execution.monitor import Monitor
    mon = Monitor(cell)
    res = mon.move_camera_above(0.80, -0.20)
    assert res.ok, res.reason
    spec = sensors.camera_spec(cell, "gripper")
    actual = sensors._actual_gripper_camera(cell)
    assert np.abs(spec.world_from_camera - actual).max() < 1e-4
    assert spec.world_from_camera[2, 2] < -0.999           # looking straight down
    h = cell.kb.cameras["gripper"].params["view_height"]
    assert abs(spec.world_from_camera[2, 3] - cell.kb.table.height - h) < 1e-3
    img = mon.gripper_image()
    assert img.shape == (spec.height, spec.width, 3)
    B = true_pose(cell, "block")
    c, r = np.round(_project(spec, (B @ np.array([0.03, 0.0, 0.02, 1.0]))[:3])).astype(int)
    assert 0 <= r < spec.height and 0 <= c < spec.width
    assert img[r, c, 0] > img[r, c, 2] + 60                 # orange block under the camera


def test_width_and_wrist_force(cell):
    motion.teleport(cell, motion.home_q(cell), opening=0.05)
    assert abs(sensors.gripper_width(cell) - 0.05) < 1e-6
    cell.step(120)
    f = sensors.wrist_force_world(cell)
    weight = cell.kb.gripper.mass * 9.81
    assert abs(f[2] - weight) < 0.05 * weight                # the flange carries the gripper
    assert np.linalg.norm(f[:2]) < 0.5


def test_no_ground_truth_in_the_sensor_api():
    import inspect

    from iras.cell import sensors as s
    from iras.execution import monitor
    for mod in (s, monitor):
        src = inspect.getsource(mod)
        assert "getBasePositionAndOrientation" not in src
        assert "import truth" not in src and "cell.truth" not in src
