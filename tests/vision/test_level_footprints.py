"""Overhead footprints trained at the sensing level in use: blur and the lens widen every outline
(at realistic the small peg's side view measured 20.0 mm / 1,088 mm2 against 17.5 mm / 942 mm2
trained with ideal cameras, nearer the large peg's 20.9 mm / 1,164 mm2), so two_pegs runs named
the small peg large_peg and found no small peg (seeds 14, 25, 26, 31, 44, 45 on a425ae3). The
widening also varies over the table (the oblique view, the lens's leftover distortion), so the
training fits each quantity's slope in x and y."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from iras.cell import Cell, noise
from iras.kb import sensing
from iras.kb.loader import get_kb
from iras.vision import calibration, overhead
from iras.vision.calibrate import level_calibration, level_footprints
from iras.vision.models import class_models, world_from_object
from iras.vision.rig import CellEyes
from iras.vision.train import _region, park_others

pytestmark = pytest.mark.slow

CLASSES = {"small_peg": ("small_peg_side", "small_peg_up", "small_peg_down"),
           "large_peg": ("large_peg_side", "large_peg_up", "large_peg_down")}


@pytest.fixture(scope="module")
def kb():
    return get_kb()


@pytest.fixture(scope="module")
def level(kb):
    lv = sensing.level("realistic")
    path = level_calibration(kb, lv)
    return lv, calibration.load(kb, path)["overhead"], level_footprints(kb, lv, path)


def _views(kb, level, parts: tuple[str, ...], n: int, seed: int, classes=None):
    """Return n overhead images (normalised as the locator does), each of the given parts in
    random stable classes at random places of the throw region at least 10 cm apart, each view
    under another run's noise; with the classes and places put."""
    lv, ocal, _ = level
    models = class_models(kb)
    rng = np.random.default_rng(seed)
    (x0, x1), (y0, y1) = _region(kb)
    out = []
    with Cell(kb, parts=tuple(sorted(kb.parts))) as cell:
        eyes = CellEyes(cell)
        for t in range(n):
            noise.install(cell, lv, 100 + t)
            park_others(cell, parts[0])
            cls = [(classes or CLASSES[p])[int(rng.integers(len(classes or CLASSES[p])))]
                   for p in parts]
            while True:
                at = [(rng.uniform(x0, x1), rng.uniform(y0, y1)) for _ in parts]
                if len(at) < 2 or math.dist(*at) > 0.1:
                    break
            for c, (x, y) in zip(cls, at):
                m = models[c]
                cell.place(m.part, world_from_object(m, x, y, rng.uniform(-math.pi, math.pi),
                                                     kb.table.height))
            eyes.go_home()
            image = eyes.overhead_image()
            out.append((ocal.normalised(image, ocal.gain(image)), cls, at))
    return out


def _right(image, cls, at, ocal, kb, footprints, models) -> bool:
    """True when each part put is found, named right, within 2 cm of where it was put."""
    blobs = overhead.find_blobs(image, ocal, kb, footprints)
    return all(any(b.part == models[c].part and math.dist(b.position, p) < 0.02 for b in blobs)
               for c, p in zip(cls, at))


def test_two_pegs_in_one_view_are_told_apart(kb, level):
    """Both pegs in view, in any stable classes, each under another run's noise: named right
    with the level's footprints; with those trained at ideal 24 of 40 such views were."""
    from iras.vision import train
    _, ocal, feet = level
    models = class_models(kb)
    views = _views(kb, level, ("small_peg", "large_peg"), 20, 7)
    right = sum(_right(im, cls, at, ocal, kb, feet, models) for im, cls, at in views)
    ideal = train.load(kb).footprints
    right_ideal = sum(_right(im, cls, at, ocal, kb, ideal, models) for im, cls, at in views)
    assert right >= 19 and right_ideal < right - 3, (right, right_ideal)


@pytest.mark.parametrize("part, cls", [("small_peg", "small_peg_side"),
                                        ("large_peg", "large_peg_side")])
def test_a_lone_peg_is_named_by_the_level_footprints(kb, level, part, cls):
    """One peg in view (the other already inserted, say): only its own outline against the
    trained sizes can name it, and with sizes trained at ideal a blurred small peg fits the
    large peg better."""
    from iras.vision import train
    _, ocal, feet = level
    models = class_models(kb)
    views = _views(kb, level, (part,), 6, 11, classes=(cls,))
    assert all(_right(im, c, at, ocal, kb, feet, models) for im, c, at in views)
    if part == "small_peg":
        ideal = train.load(kb).footprints
        assert not all(_right(im, c, at, ocal, kb, ideal, models) for im, c, at in views)


def test_level_footprints_are_wider_than_ideal_and_kept(kb, level, monkeypatch):
    from iras.vision import train
    lv, _, feet = level
    ideal = train.load(kb).footprints
    for c in ("small_peg_side", "large_peg_side", "peg_side"):
        assert feet[c]["width"][0] > ideal[c]["width"][0] + 0.5, c
    # kept: a second call trains nothing
    monkeypatch.setattr(train, "overhead_footprints",
                        lambda *a, **k: pytest.fail("retrained a kept level"))
    assert level_footprints(kb, lv, level_calibration(kb, lv)) == feet


def test_the_demo_locator_uses_the_level_footprints(kb, level):
    from iras.execution.demo import _locator
    lv, _, feet = level
    assert _locator(kb, lv, lambda s: None).footprints == feet
    assert _locator(kb, sensing.level("ideal"), lambda s: None).footprints != feet


def test_another_level_is_another_training(kb, level, monkeypatch, tmp_path):
    from iras.vision import train
    lv, _, _ = level
    called = []
    monkeypatch.setattr(train, "overhead_footprints",
                        lambda cell, ocal, seed, n: called.append(seed) or {})
    path = level_calibration(kb, lv)
    monkeypatch.setenv("IRAS_CACHE", str(tmp_path))     # the stand-in training is not kept
    level_footprints(kb, replace(lv, blur_sigma=lv.blur_sigma + 0.013), path)
    assert called
