"""Training session (Sec. IX): show the gripper camera many instances of every stable pose class.

Each instance puts one part at a known pose (TRAINING ONLY: iras/cell/patterns-style teleport)
at a random position of the table's workspace with a random yaw, moves the camera to the preset
height above it with a random offset (as the overhead camera's coarse location would), and
measures the features. A class's exemplar is the average of its instances' features; features
are normalised by their spread over the whole session. Same seed, same file.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from iras.kb.files import JsonFile, content_digest, write_atomic
from iras.vision import features as feat
from iras.vision.calibration import spec_digest
from iras.vision.models import class_models, world_from_object
from iras.vision.overhead import QUANTITIES
from iras.vision.recognize import Exemplars

AIM_SIGMA = 0.004          # m: camera aim error (the overhead camera's coarse location)
# a feature's scale: WITHIN_FACTOR x its pooled within-class spread, at least the floor
# (FEATURES order: area px, perimeter px, corners, holes, handedness, mark % of the top face)
WITHIN_FACTOR = 3.0
SCALE_FLOOR = np.array([150.0, 10.0, 0.3, 0.3, 0.3, 0.15])


def default_path(kb: Any = None) -> Path:
    """Return vision/exemplars.json of kb folder of `kb` when it has one (or kb is None: the
    project's kb/); a kb copy without one reads the project's, whose part digests say whether
    it is for these parts."""
    own = Path(kb.root) / "vision" / "exemplars.json" if kb is not None else None
    if own is not None and own.exists():
        return own
    return Path(__file__).resolve().parents[2] / "kb" / "vision" / "exemplars.json"


def part_digests(kb: Any) -> dict[str, str]:
    """Return the description digest of every part of the kb (what the exemplars are for)."""
    return {name: kb.part(name).digest for name in sorted(kb.parts)}


def _region(kb: Any) -> tuple[tuple[float, float], tuple[float, float]]:
    reg = kb.table.regions
    # the throw region, widened by 5 cm (parts roll), within the workspace
    x = (max(reg["throw_x"][0] - 0.05, reg["workspace_x"][0]),
         min(reg["throw_x"][1] + 0.05, reg["workspace_x"][1]))
    y = (max(reg["throw_y"][0] - 0.05, reg["workspace_y"][0]),
         min(reg["throw_y"][1] + 0.05, reg["workspace_y"][1]))
    return x, y


def park_others(cell: Any, keep: str) -> None:
    """Move every part but `keep` out of every camera's view."""
    for i, name in enumerate(sorted(cell.parts)):
        if name != keep:
            T = np.eye(4)
            T[:3, 3] = (-3.0 - i, 3.0, 0.1)
            cell.place(name, T)


def samples(cell: Any, cals: dict[str, Any], seed: int, per_class: int,
            classes: list[str] | None = None) -> tuple[dict[str, list[np.ndarray]], dict[str, list[float]], dict[str, list]]:
    """Render and measure per_class instances of every stable class.

    Return the feature vectors, the outline fit residuals (mm) of each class's own pose fit and
    the overhead footprints of the instances.
    """
    from iras.vision import overhead
    from iras.vision.recognize import POSE
    cal, ocal = cals["gripper"], cals["overhead"]
    roi = overhead.roi_mask(ocal, cell.kb)
    from iras.vision.rig import CellEyes
    eyes = CellEyes(cell)
    kb = cell.kb
    rng = np.random.default_rng(seed)
    (x0, x1), (y0, y1) = _region(kb)
    mask = cal.mask_image()
    out: dict[str, list[np.ndarray]] = {}
    fits: dict[str, list[float]] = {}
    feet: dict[str, list] = {}
    for cls, m in class_models(kb).items():
        if classes is not None and cls not in classes:
            continue
        park_others(cell, m.part)
        vecs, fit, foot = [], [], []
        for _ in range(per_class):
            x, y = rng.uniform(x0, x1), rng.uniform(y0, y1)
            yaw = rng.uniform(-math.pi, math.pi)
            cell.place(m.part, world_from_object(m, x, y, yaw, kb.table.height))
            eyes.go_home()
            blobs = [b for b in overhead.find_blobs(eyes.overhead_image(), ocal, kb, roi=roi)
                     if m.part in overhead.colour_group(kb, b.part)]   # one part in view
            if len(blobs) == 1:
                foot.append(blobs[0].footprint)
            ax, ay = rng.normal(0.0, AIM_SIGMA, size=2)
            if not eyes.move_camera_above(x + ax, y + ay):
                continue
            wfc = eyes.gripper_camera_pose()
            ob = feat.observe(eyes.gripper_image(), kb, cal, wfc, mask, part=m.part)
            if ob.ok:
                vecs.append(ob.vector())
                rec = POSE[m.shape](ob, m, cal, wfc, kb.table.height)
                if rec.ok:
                    fit.append(rec.fit_mm)
        out[cls] = vecs
        fits[cls] = fit
        feet[cls] = foot
    eyes.go_home()
    return out, fits, feet


def overhead_footprints(cell: Any, ocal: Any, seed: int, per_class: int) -> dict[str, list]:
    """Render per_class instances of every stable class to the overhead camera alone (each at a
    random place and yaw of the throw region, the others parked) and return their footprints,
    measured as the locator measures them (the image normalised by its light's gain)."""
    from iras.vision import overhead
    from iras.vision.rig import CellEyes
    kb = cell.kb
    eyes = CellEyes(cell)
    roi = overhead.roi_mask(ocal, kb)
    rng = np.random.default_rng(seed)
    (x0, x1), (y0, y1) = _region(kb)
    feet: dict[str, list] = {}
    for cls, m in class_models(kb).items():
        park_others(cell, m.part)
        foot = []
        for _ in range(per_class):
            x, y = rng.uniform(x0, x1), rng.uniform(y0, y1)
            cell.place(m.part, world_from_object(m, x, y, rng.uniform(-math.pi, math.pi),
                                                 kb.table.height))
            eyes.go_home()
            image = eyes.overhead_image()
            image = ocal.normalised(image, ocal.gain(image))
            blobs = [b for b in overhead.find_blobs(image, ocal, kb, roi=roi)
                     if m.part in overhead.colour_group(kb, b.part)]   # one part in view
            if len(blobs) == 1:
                foot.append((*blobs[0].footprint, *blobs[0].position))
        feet[cls] = foot
    eyes.go_home()
    return feet


def footprint_fits(feet: dict[str, list], least: int = 8) -> dict[str, dict]:
    """Return each class's overhead footprint as it varies over the table: per quantity the
    value at the samples' mean place and its residual std {quantity: [value, std]}, with
    "at" (that place), "span" (the samples' x and y ranges) and "slope" {quantity: [d/dx, d/dy]}
    (least squares; the oblique view and the lens's leftover distortion make the same outline
    1-2 mm wider on one side of the table than the other). `feet` rows: the footprint's four
    quantities, then x, y (m). A class with fewer than `least` samples gets no slope."""
    out = {}
    for c, rows in feet.items():
        if not rows:
            continue
        A = np.asarray(rows, dtype=float)
        P = A[:, 4:6]
        at = P.mean(axis=0)
        n = len(A)
        entry: dict[str, Any] = {}
        if n >= least:
            X = np.column_stack([np.ones(n), P - at])
            coef, *_ = np.linalg.lstsq(X, A[:, :4], rcond=None)
            resid = A[:, :4] - X @ coef
            std = np.sqrt((resid ** 2).sum(axis=0) / (n - 3))
            for i, k in enumerate(QUANTITIES):
                entry[k] = [float(coef[0, i]), float(std[i])]
            entry["slope"] = {k: [float(coef[1, i]), float(coef[2, i])]
                              for i, k in enumerate(QUANTITIES)}
        else:
            for i, k in enumerate(QUANTITIES):
                entry[k] = [float(A[:, i].mean()), float(A[:, i].std())]
        entry["at"] = [float(at[0]), float(at[1])]
        entry["span"] = [[float(P[:, 0].min()), float(P[:, 0].max())],
                         [float(P[:, 1].min()), float(P[:, 1].max())]]
        out[c] = entry
    return out


def footprint_stats(feet: dict[str, list]) -> dict[str, dict[str, list[float]]]:
    """Return each class's overhead footprint as {quantity: [mean, std]}."""
    out = {}
    for c, fs in feet.items():
        if fs:
            A = np.array(fs)
            out[c] = {k: [float(A[:, i].mean()), float(A[:, i].std())]
                      for i, k in enumerate(QUANTITIES)}
    return out


def build(vectors: dict[str, list[np.ndarray]], fits: dict[str, list[float]] | None = None
          ) -> Exemplars:
    """Average each class's vectors; scale features by their pooled within-class spread."""
    means = {c: np.mean(vs, axis=0) for c, vs in vectors.items() if vs}
    dev = np.array([v - means[c] for c, vs in vectors.items() for v in vs])
    within = np.sqrt(np.mean(dev ** 2, axis=0)) if len(dev) else np.zeros(len(SCALE_FLOOR))
    scales = np.maximum(WITHIN_FACTOR * within, SCALE_FLOOR)
    spread = {c: float(max(np.sum(((v - means[c]) / scales) ** 2) for v in vs))
              for c, vs in vectors.items() if vs}
    fit = {c: float(np.mean(f)) for c, f in (fits or {}).items() if f}
    return Exemplars(means, scales, spread, fit)


def train(cell: Any, cals: dict[str, Any], seed: int = 0, per_class: int = 12,
          classes: list[str] | None = None) -> tuple[Exemplars, dict]:
    """Run a training session; return the exemplars and a summary (instances per class)."""
    vecs, fits, feet = samples(cell, cals, seed, per_class, classes)
    ex = build(vecs, fits)
    ex = Exemplars(ex.means, ex.scales, ex.spread, ex.fit_mm, footprint_stats(feet))
    return ex, {c: len(v) for c, v in vecs.items()}


def save(ex: Exemplars, kb: Any, seed: int, per_class: int, counts: dict,
         path: Path | None = None) -> Path:
    """Write the exemplars as JSON (rounded so that the same session gives the same bytes)."""
    path = Path(path) if path is not None else Path(kb.root) / "vision" / "exemplars.json"
    data = {
        "features": list(feat.FEATURES), "seed": seed, "per_class": per_class,
        "gripper_spec": spec_digest(kb.cameras["gripper"].params), "parts": part_digests(kb),
        "scales": [round(float(x), 6) for x in ex.scales],
        "classes": {c: {"mean": [round(float(x), 6) for x in ex.means[c]],
                        "spread": round(ex.spread[c], 6), "n": counts.get(c, 0),
                        "fit_mm": round(ex.fit_mm.get(c, 0.0), 6),
                        "overhead": {k: [round(v, 4) for v in mv]
                                     for k, mv in ex.footprints.get(c, {}).items()}}
                    for c in sorted(ex.means)},
    }
    data = {"content_digest": content_digest(data), **data}
    write_atomic(path, json.dumps(data, indent=1) + "\n")
    return path


def stale_parts(kb: Any, stored: Any) -> list[str]:
    """Return the kb parts the stored part digests do not match (all, when there are none)."""
    stored = stored if isinstance(stored, dict) else {}
    return [n for n, d in part_digests(kb).items() if stored.get(n) != d]


def load(kb: Any, path: Path | None = None) -> Exemplars:
    """Read the exemplars (shape and digest checked); refuse them if the gripper camera's spec
    changed since training. A file that fails is refused whole: CalibrationError naming it."""
    from iras.vision.calibration import CalibrationError
    path = Path(path) if path is not None else default_path(kb)
    if not path.exists():
        raise CalibrationError(f"no exemplars at {path} (run 'iras kb build')")
    f = JsonFile(path, CalibrationError)
    data = f.table(f.read(), "", ("content_digest", "features", "gripper_spec", "scales",
                                  "classes"))
    if data["features"] != list(feat.FEATURES):
        f.fail("features", "other features than this vision module's (run 'iras vision train')")
    f.digest({k: v for k, v in data.items() if k != "content_digest"}, data["content_digest"])
    if data["gripper_spec"] != spec_digest(kb.cameras["gripper"].params):
        raise CalibrationError("exemplars are stale: the gripper camera's kb spec changed "
                               "(run 'iras vision train')", path=str(path))
    stale = stale_parts(kb, data.get("parts"))
    if stale:
        raise CalibrationError(f"exemplars are stale: part(s) {', '.join(stale)} described "
                               f"otherwise since training (run 'iras kb build')", path=str(path))
    n = len(feat.FEATURES)
    scales = f.numbers(data["scales"], "scales", n)
    if min(scales) <= 0:
        f.fail("scales", "expected positive scales")
    known = {c for p in kb.parts.values() for c in p.stable_poses}
    cl = f.table(data["classes"], "classes")
    for c, d in cl.items():
        key = f"classes.{c}"
        if c not in known:
            f.fail(key, "not a stable pose class of the kb (run 'iras vision train')")
        f.table(d, key, ("mean", "spread"))
        f.numbers(d["mean"], f"{key}.mean", n)
        f.number(d["spread"], f"{key}.spread")
        f.number(d.get("fit_mm", 0.0), f"{key}.fit_mm")
        for q, mv in f.table(d.get("overhead", {}), f"{key}.overhead").items():
            f.numbers(mv, f"{key}.overhead.{q}", 2)
    return Exemplars({c: np.array(d["mean"], float) for c, d in cl.items()},
                     np.array(scales, float), {c: float(d["spread"]) for c, d in cl.items()},
                     {c: float(d.get("fit_mm", 0.0)) for c, d in cl.items()},
                     {c: d["overhead"] for c, d in cl.items() if d.get("overhead")})
