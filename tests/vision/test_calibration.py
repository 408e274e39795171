"""Two-plane calibration: fitted mappings, lines of sight, staleness, and the rendered result."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from iras.vision import calibrate
from iras.vision.calibration import (
    CalibrationError,
    TwoPlane,
    fit_plane_map,
    load,
    save,
    spec_digest,
)


def _pinhole(f=600.0, cx=320.0, cy=240.0, k1=0.0):
    """A synthetic camera at the origin looking along +z (with optional radial distortion)."""
    def project(P):
        x, y = P[:, 0] / P[:, 2], P[:, 1] / P[:, 2]
        r2 = x * x + y * y
        d = 1 + k1 * r2
        return np.c_[cx + f * x * d, cy + f * y * d]
    return project


def _synthetic(k1=0.0, depths=(0.25, 0.15)):
    project = _pinhole(k1=k1)
    planes, maps = [], []
    g = calibrate.grid(0.1, 0.08, 0.01)
    for z in depths:
        T = np.eye(4)
        T[2, 3] = z
        P = np.c_[g, np.full(len(g), z)]
        maps.append(fit_plane_map(project(P), g))
        planes.append(T)
    return TwoPlane("test", "camera", tuple(planes), tuple(maps), (640, 480), "x"), project


@pytest.mark.parametrize("k1", [0.0, 0.05])
def test_lines_of_sight_recover_points_at_any_depth(k1):
    cal, project = _synthetic(k1)
    rng = np.random.default_rng(0)
    P = np.c_[rng.uniform(-0.05, 0.05, (50, 2)), rng.uniform(0.16, 0.24, 50)]
    uv = project(P)
    # in the camera frame the depth is z: put the camera frame into a world looking down
    got = np.array([cal.to_plane_z(uv[i:i + 1], P[i, 2])[0] for i in range(len(P))])
    assert np.abs(got - P).max() < (2e-6 if k1 == 0 else 5e-5)   # distortion: a cubic residual fit


def test_world_from_frame_moves_the_rays():
    cal, project = _synthetic()
    W = np.eye(4)
    W[:3, :3] = np.diag([1.0, -1.0, -1.0])      # looking down from 0.70
    W[:3, 3] = (0.8, -0.2, 0.70)
    P_cam = np.array([[0.01, 0.02, 0.2]])
    P_world = (W @ np.r_[P_cam[0], 1.0])[:3]
    got = cal.to_plane_z(project(P_cam), P_world[2], W)[0]
    assert np.allclose(got, P_world, atol=1e-6)


@given(st.floats(-0.05, 0.05), st.floats(-0.05, 0.05), st.floats(0.1, 0.3))
@settings(max_examples=40, deadline=None)
def test_the_intersection_lies_on_the_requested_plane(x, y, z):
    cal, project = _synthetic()
    uv = project(np.array([[x, y, 0.2]]))
    assert math.isclose(cal.to_plane_z(uv, z)[0, 2], z, abs_tol=1e-12)


def test_too_few_points_is_an_error():
    with pytest.raises(CalibrationError, match="too few"):
        fit_plane_map(np.zeros((5, 2)), np.zeros((5, 2)))


def test_json_round_trip_and_stale_spec(tmp_path, kb):
    cal, _ = _synthetic()
    cal = TwoPlane("gripper", "camera", cal.planes, cal.maps, cal.size,
                   spec_digest(kb.cameras["gripper"].params))
    path = save({"gripper": cal}, tmp_path / "cal.json")
    back = load(kb, path)["gripper"]
    uv = np.array([[100.0, 200.0], [400.0, 50.0]])
    assert np.allclose(back.to_plane_z(uv, 0.2), cal.to_plane_z(uv, 0.2))
    save({"gripper": TwoPlane("gripper", "camera", cal.planes, cal.maps, cal.size, "0" * 16)},
         path)                            # (a hand edit of the file fails its content digest)
    with pytest.raises(CalibrationError, match="stale"):
        load(kb, path)
    with pytest.raises(CalibrationError, match="no calibration"):
        load(kb, tmp_path / "missing.json")


def test_committed_calibration_matches_the_kb(kb):
    cals = load(kb)                     # raises when a camera spec changed since calibration
    assert set(cals) == {"overhead", "gripper"}
    for c in cals.values():
        assert all(m.rms < 0.0005 for m in c.maps)


@pytest.mark.slow
def test_rendered_calibration_locates_a_known_dot(kb, cell):
    """Calibrate from rendered patterns, then map a dot at a known place back to the world."""
    from iras.cell import patterns
    from iras.vision.calibration import detect_dots
    from iras.vision.rig import CellEyes
    from iras.vision.segment import gray
    cals, rep = calibrate.calibrate_cell(cell)
    assert all(p["rms_mm"] < 0.3 and p["dots"] > 200 for r in rep.values() for p in r.values())
    eyes = CellEyes(cell)
    assert eyes.move_camera_above(0.74, -0.21)
    wfc = eyes.gripper_camera_pose()
    target = np.array([0.7537, -0.1862, kb.table.height + 0.0313])
    T = np.eye(4)
    T[:3, 3] = target
    ids = patterns.add_dot_grid(cell.cid, T, np.zeros((1, 2)), 0.002)
    try:
        pts, _ = detect_dots(gray(eyes.gripper_image()))
        eyes.go_home()
        opts, _ = detect_dots(gray(eyes.overhead_image()), min_area=1)
    finally:
        patterns.remove_bodies(cell.cid, ids)
    got = cals["gripper"].to_plane_z(pts, target[2], wfc)
    assert len(got) == 1 and np.linalg.norm(got[0] - target) < 1e-4      # 0.1 mm
    near = cals["overhead"].to_plane_z(opts, target[2])
    assert np.min(np.linalg.norm(near - target, axis=1)) < 2e-3           # coarse camera: 2 mm
