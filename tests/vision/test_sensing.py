"""Vision under sensor errors: calibration estimates the lens back (cv2.calibrateCamera), the
images' brightness is brought back, and the uncertainty each located part reports covers its
true error on a table of seeded throws (truth read here, by the test only)."""

from __future__ import annotations

import dataclasses
import json
import math

import numpy as np
import pytest

from iras.kb import sensing
from iras.uncertainty import propagate as P
from iras.vision import calibration
from iras.vision.calibrate import level_calibration
from iras.vision.located import Located


@pytest.fixture(scope="module")
def cache(tmp_path_factory):
    """A fresh calibration cache for this module (nothing from an earlier run)."""
    mp = pytest.MonkeyPatch()
    mp.setenv("IRAS_CACHE", str(tmp_path_factory.mktemp("iras-cache")))
    yield
    mp.undo()


def _level(name: str, **figures) -> sensing.SensingLevel:
    return dataclasses.replace(sensing.level("ideal"), name=name, **figures)


LENSES = [          # k1, k2, extra figures, tolerance on k1
    (-0.08, 0.02, {}, 0.01),
    (-0.20, 0.05, {}, 0.01),
    (0.10, 0.0, {}, 0.01),
    (-0.08, 0.02, {"pixel_sigma": 2.0, "blur_sigma": 0.6}, 0.015),
]


@pytest.mark.parametrize("k1, k2, extra, tol", LENSES)
def test_calibration_recovers_the_lens(kb, cache, k1, k2, extra, tol):
    lv = _level(f"lens{k1}{k2}{len(extra)}", k1=k1, k2=k2, **extra)
    cals = calibration.load(kb, level_calibration(kb, lv))
    for name, cal in cals.items():
        assert cal.lens is not None, name
        assert abs(cal.lens.dist[0] - k1) < tol, (name, cal.lens.dist)
        # through the lens found, the plane maps fit to a fraction of a pixel
        assert cal.rms < 0.0005, (name, cal.rms)


def test_no_lens_kept_for_an_ideal_lens(kb, cache):
    cals = calibration.load(kb, level_calibration(kb, _level("flat", pixel_sigma=1.0)))
    assert all(c.lens is None for c in cals.values())
    shipped = calibration.load(kb)                 # the committed (ideal) calibration
    assert all(c.lens is None and c.grey is None for c in shipped.values())


def test_lens_round_trips_and_a_bad_lens_entry_is_refused(kb, cache, tmp_path):
    path = level_calibration(kb, _level("rt", k1=-0.08, k2=0.02))
    cals = calibration.load(kb, path)
    again = calibration.load(kb, calibration.save(cals, tmp_path / "c.json"))
    for name in cals:
        assert np.array_equal(cals[name].lens.dist, again[name].lens.dist)
        uv = np.array([[10.0, 20.0], [600.0, 450.0]])
        assert np.allclose(cals[name].to_plane_z(uv, 0.5), again[name].to_plane_z(uv, 0.5))
    data = json.loads((tmp_path / "c.json").read_text())
    data["cameras"]["gripper"]["lens"]["dist"] = [0.1, 0.2]
    from iras.kb.files import content_digest
    data["content_digest"] = content_digest(data["cameras"])
    (tmp_path / "bad.json").write_text(json.dumps(data))
    with pytest.raises(calibration.CalibrationError, match=r"cameras\.gripper\.lens\.dist"):
        calibration.load(kb, tmp_path / "bad.json")


def test_brightness_brought_back(kb, cache):
    cal = calibration.load(kb, level_calibration(kb, _level("grey", light_gain=0.05)))["gripper"]
    assert cal.grey is not None
    img = np.full((48, 64, 3), 40, np.uint8)
    img[:10, :10] = 200                            # a part: brighter than the table
    dark = np.round(img * 0.7).astype(np.uint8)
    back = cal.normalised(dark)
    assert abs(calibration.background_grey(back) - cal.grey) < 1.0


# -- the reported uncertainty covers the truth --------------------------------------------------

COVER_SEEDS = [1, 2, 3, 4, 5, 6]


def _located_rows(kb, level_name: str, seeds: list[int]) -> list[tuple]:
    from iras.cell import Cell, noise
    from iras.cell.truth import true_pose
    from iras.geometry.transforms import rotation_error_deg
    from iras.vision.locator import VisionLocator
    from iras.vision.rig import CellEyes, serve

    lv = sensing.level(level_name)
    loc = VisionLocator(kb, level_calibration(kb, lv), sensors=lv)
    rows = []
    with Cell(kb) as cell:
        eyes = CellEyes(cell)
        for seed in seeds:
            noise.install(cell, lv, seed)
            cell.throw(seed)
            for part in sorted(cell.parts):
                eyes.go_home()
                T = true_pose(cell, part)
                f = serve(loc.start(part), eyes)
                d = f.world_from_object[:3, 3] - T[:3, 3]
                rot = rotation_error_deg(kb.part(part).symmetry, f.world_from_object, T)
                rows.append((seed, part, f, d, rot))
    return rows


@pytest.mark.parametrize("level", ["realistic", "moderate"])
def test_reported_uncertainty_covers_the_true_error(kb, cache, level):
    rows = _located_rows(kb, level, COVER_SEEDS)
    vouched = [r for r in rows if not r[2].touching and math.isfinite(r[2].position_bound)]
    assert len(vouched) >= len(rows) - 1
    for seed, part, f, d, rot in vouched:
        assert abs(d[0]) <= f.position_bound and abs(d[1]) <= f.position_bound, (seed, part, d)
        assert rot <= math.degrees(f.angle_bound), (seed, part, rot)
        assert f.position_sigma < f.position_bound
    # the bounds are about the errors' size, not arbitrarily wide: within 25 x the largest
    worst = max(float(np.abs(r[3][:2]).max()) for r in vouched)
    assert max(r[2].position_bound for r in vouched) < 25 * max(worst, 1e-4)


def test_located_defaults_and_the_sensing_set():
    loc = Located(np.eye(4), "c")
    assert math.isinf(loc.position_bound) and math.isinf(loc.angle_bound)
    default = P.Sensing(0.0002, math.radians(0.25))
    assert P.sensing_of(loc, default) == default
    assert P.sensing_of(object(), default) == default
    got = P.sensing_of(dataclasses.replace(loc, position_bound=0.0004, angle_bound=0.01), default)
    assert (got.position, got.angle) == (0.0004, 0.01)
    s = P.sensed(got)
    i = s.names.index("dx_o")
    assert (s.lo[i], s.hi[i]) == pytest.approx((-0.0004, 0.0004))
