"""Snapshots show the tool's path of each planned motion (iras.cell.pictures)."""

from types import SimpleNamespace

import numpy as np

from iras.cell.pictures import PATH_COLOUR, Recorder, draw_polyline, pixels_from_world
from iras.cell.sensors import camera_spec
from iras.kb import load_kb
from iras.motion.arm import MotionRecord


def _cell(records):
    return SimpleNamespace(kb=load_kb(), planner=SimpleNamespace(records=records), hooks=[])


def _magenta(img):
    return int(np.all(img == PATH_COLOUR, axis=2).sum())


def test_the_overhead_target_projects_to_the_image_centre():
    spec = camera_spec(_cell([]), "overhead")
    p = load_kb().cameras["overhead"].params["target"]
    uv = pixels_from_world(spec.K, spec.world_from_camera, np.array([p]))[0]
    assert np.allclose(uv, (spec.width / 2, spec.height / 2 - 1), atol=1.0)
    # a point behind the camera has no pixel
    behind = spec.world_from_camera[:3, 3] - spec.world_from_camera[:3, 2]
    assert np.all(np.isnan(pixels_from_world(spec.K, spec.world_from_camera, behind[None])))


def test_draw_polyline_sets_the_pixels_along_it_only():
    img = np.zeros((50, 60, 3), dtype=np.uint8)
    n = draw_polyline(img, np.array([[5.0, 5.0], [45.0, 5.0], [45.0, 40.0]]), width=1)
    assert n == _magenta(img) == 41 + 35
    assert _magenta(img[6:, :44]) == 0
    assert draw_polyline(img, np.array([[-100.0, -100.0], [-50.0, -50.0]])) == 0   # off-image


ROWS = [  # (record kinds, paths expected drawn)
    (("straight",), 0),
    (("planned",), 1),
    (("straight", "planned", "refused", "planned"), 2),
]


def test_only_planned_motions_are_drawn_once():
    line = np.array([[0.6, -0.2, 0.6], [0.75, 0.0, 0.6], [0.9, 0.2, 0.6]])
    for kinds, want in ROWS:
        recs = [MotionRecord(k, 0.0, 0.0, 2, tool_path=None if k == "refused" else line)
                for k in kinds]
        cell = _cell(recs)
        rec = Recorder(cell, every_action=False)
        img = np.zeros((480, 640, 3), dtype=np.uint8)
        rec._draw_planned(img)
        assert rec.paths_drawn == want, kinds
        assert (_magenta(img) > 100) == bool(want), kinds
        again = np.zeros_like(img)
        rec._draw_planned(again)
        assert _magenta(again) == 0 and rec.paths_drawn == want
