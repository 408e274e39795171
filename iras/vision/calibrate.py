"""Calibrate both cameras from rendered views of a dot pattern at two known planes (Sec. IX).

The pattern is a grid of bright discs (iras/cell/patterns.py adds them to the cell). The kb
camera spec gives only a nominal pinhole used to tell which detected dot is which grid point;
the mapping itself comes from the detected dot centres alone.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from iras.vision.calibration import (
    CalibrationError,
    Lens,
    TwoPlane,
    background_grey,
    detect_dots,
    estimate_lens,
    fit_plane_map,
    match_grid,
    spec_digest,
)

# frame_from_plane (4x4), grid points (N, 2) in plane coordinates, dot radius -> RGB image
RenderPlane = Callable[[np.ndarray, np.ndarray, float], np.ndarray]

# the two planes: overhead heights above the table top; gripper depths below the preset height
OVERHEAD_PLANES = (0.004, 0.104)
OVERHEAD_GRID = (0.040, 0.008)          # spacing, dot radius
GRIPPER_DEPTHS = (0.005, 0.085)         # the planes are this much above the table at view height
GRIPPER_GRID = (0.008, 0.0016)


def grid(half_x: float, half_y: float, step: float) -> np.ndarray:
    """Return the points of a square grid covering [-half_x, half_x] x [-half_y, half_y]."""
    nx, ny = int(half_x // step), int(half_y // step)
    xs, ys = np.meshgrid(np.arange(-nx, nx + 1) * step, np.arange(-ny, ny + 1) * step)
    return np.c_[xs.ravel(), ys.ravel()]


def nominal_camera_from_world(params: dict[str, Any]) -> np.ndarray:
    """Return the nominal camera_from_world (x right, y down, z forward) of a fixed camera."""
    p = np.asarray(params["position"], float)
    z = np.asarray(params["target"], float) - p
    z /= np.linalg.norm(z)
    y = -np.asarray(params["up"], float)
    y -= z * (y @ z)
    y /= np.linalg.norm(y)
    x = np.cross(y, z)
    T = np.eye(4)
    T[:3, :3] = np.stack([x, y, z])
    T[:3, 3] = -T[:3, :3] @ p
    return T


def nominal_project(params: dict[str, Any], camera_from_points: np.ndarray, pts: np.ndarray) -> np.ndarray:
    """Project 3-D points with the nominal pinhole of the spec (only to identify dots)."""
    w, h = params["width"], params["height"]
    f = (h / 2) / math.tan(math.radians(params["fov_deg"]) / 2)
    P = np.c_[pts, np.ones(len(pts))] @ camera_from_points.T
    return np.c_[w / 2 + f * P[:, 0] / P[:, 2], h / 2 + f * P[:, 1] / P[:, 2]]


def calibrate_planes(camera: str, frame: str, params: dict[str, Any], render: RenderPlane,
                     planes: list[np.ndarray], camera_from_frame: np.ndarray,
                     pts2: np.ndarray, radius: float, spacing: float) -> tuple[TwoPlane, dict]:
    """Render the pattern on each plane, detect and match its dots; estimate the lens
    distortion from them (OpenCV's calibrateCamera; matched again through the lens found),
    fit the two mappings on the undistorted dots."""
    size = (int(params["width"]), int(params["height"]))
    views = []
    for k, frame_from_plane in enumerate(planes):
        img = render(frame_from_plane, pts2, radius)
        found, areas = detect_dots(cv2.cvtColor(img, cv2.COLOR_RGB2GRAY))
        P3 = np.c_[pts2, np.zeros(len(pts2)), np.ones(len(pts2))] @ frame_from_plane.T
        pred = nominal_project(params, camera_from_frame, P3[:, :3])
        inside = ((pred[:, 0] > -20) & (pred[:, 0] < params["width"] + 20)
                  & (pred[:, 1] > -20) & (pred[:, 1] < params["height"] + 20))
        spacing_px = np.median(np.linalg.norm(np.diff(pred[inside][:2], axis=0), axis=1)) \
            if inside.sum() > 2 else 10.0
        views.append((found, areas, pred[inside], pts2[inside], 0.4 * max(spacing_px, 4.0)))
    lens: Lens | None = None
    # match the central dots (where a lens displaces least), estimate the lens; then match
    # every dot through it and estimate again, twice
    for reach in (CENTRAL, None, None):
        matched = [_match(camera, k, v, lens, size, reach) for k, v in enumerate(views)]
        lens = estimate_lens(nominal_K(params), size, [(xy, uv) for uv, xy in matched])
    matched = [_match(camera, k, v, lens, size) for k, v in enumerate(views)]
    if lens is not None and lens.rms_px > LENS_RMS_MAX_PX:
        raise CalibrationError(f"camera '{camera}': the lens model leaves {lens.rms_px:.2f} px "
                               f"of reprojection residual (more than {LENS_RMS_MAX_PX} px: "
                               "dots matched wrongly?)")
    maps, report = [], {}
    for k, (uv, xy) in enumerate(matched):
        m = fit_plane_map(uv if lens is None else lens.undistort(uv), xy)
        maps.append(m)
        report[f"plane{k + 1}"] = {"dots": len(uv), "rms_mm": round(m.rms * 1000, 4)}
    if lens is not None:
        report["lens"] = {"k1": round(float(lens.dist[0]), 5), "k2": round(float(lens.dist[1]), 5),
                          "rms_px": round(lens.rms_px, 4)}
    cal = TwoPlane(camera, frame, (planes[0], planes[1]), (maps[0], maps[1]), size,
                   spec_digest(params), lens=lens)
    return cal, report


def nominal_K(params: dict[str, Any]) -> np.ndarray:
    """Return the nominal pinhole of a kb camera spec (as nominal_project uses it)."""
    w, h = params["width"], params["height"]
    f = (h / 2) / math.tan(math.radians(params["fov_deg"]) / 2)
    return np.array([[f, 0.0, w / 2], [0.0, f, h / 2], [0.0, 0.0, 1.0]])


CENTRAL = 0.5               # the first match takes the dots within this of the half-diagonal
LENS_RMS_MAX_PX = 1.0       # a lens model leaving more reprojection residual is refused


def _match(camera: str, k: int, view, lens: Lens | None, size: tuple[int, int],
           reach: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Return (pixels as detected, plane points) of one plane's matched dots (`reach`: only
    the grid points predicted within that fraction of the half-diagonal from the centre)."""
    found, areas, pred, xy, tol = view
    if reach is not None:
        c = np.array(size, dtype=float) / 2
        near = np.linalg.norm(pred - c, axis=1) <= reach * np.linalg.norm(c)
        pred, xy = pred[near], xy[near]
    seen = found if lens is None or len(found) == 0 else lens.undistort(found)
    gi, fj = match_grid(seen, areas, pred, tol_px=tol)
    if len(gi) < 30:
        raise CalibrationError(f"camera '{camera}' plane {k + 1}: only {len(gi)} pattern dots "
                               f"matched ({len(found)} detected)")
    return found[fj], xy[gi]


def calibrate_overhead(kb: Any, render: RenderPlane) -> tuple[TwoPlane, dict]:
    """Calibrate the fixed overhead camera in the world frame at two heights above the table."""
    params = kb.cameras["overhead"].params
    zt = kb.table.height
    cx, cy = params["target"][0], params["target"][1]
    planes = []
    for dz in OVERHEAD_PLANES:
        T = np.eye(4)
        T[:3, 3] = (cx, cy, zt + dz)
        planes.append(T)
    step, r = OVERHEAD_GRID
    pts2 = grid(0.80, 0.80, step)
    return calibrate_planes("overhead", "world", params, render, planes,
                            nominal_camera_from_world(params), pts2, r, step)


def calibrate_gripper(kb: Any, render: RenderPlane) -> tuple[TwoPlane, dict]:
    """Calibrate the gripper camera in its own frame (x right, y down, z the optical axis)."""
    params = kb.cameras["gripper"].params
    vh = params["view_height"]
    planes = []
    for dz in GRIPPER_DEPTHS:
        T = np.eye(4)
        T[2, 3] = vh - dz
        planes.append(T)
    step, r = GRIPPER_GRID
    pts2 = grid(0.16, 0.12, step)
    return calibrate_planes("gripper", "camera", params, render, planes, np.eye(4), pts2, r, step)


def self_mask_polygons(image: np.ndarray, grow: int = 4) -> tuple[np.ndarray, ...]:
    """Return polygons around whatever is bright in a view of the empty table (the gripper)."""
    from iras.vision import segment as seg
    g = seg.gray(image)
    fg, _ = seg.foreground(g)
    m = cv2.dilate(fg.astype(np.uint8), np.ones((2 * grow + 1, 2 * grow + 1), np.uint8))
    cs, _ = cv2.findContours(m, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    return tuple(cv2.approxPolyDP(c, 1.0, True)[:, 0, :].astype(float) for c in cs
                 if cv2.contourArea(c) > 20)


def calibrate_cell(cell: Any, photometric: bool = False) -> tuple[dict[str, TwoPlane], dict]:
    """Calibrate both cameras of a simulated cell (parts moved away, arm over free table);
    `photometric`: also record each camera's median grey of the empty table, which the
    locator then scales every image back to (lighting that varies between throws)."""
    from dataclasses import replace

    from iras.cell import patterns
    from iras.vision.rig import CellEyes

    eyes = CellEyes(cell)
    cell.reset()
    for i, name in enumerate(sorted(cell.parts)):      # out of every camera's view
        T = np.eye(4)
        T[:3, 3] = (-3.0 - i, 3.0, 0.1)
        cell.place(name, T)
    eyes.go_home()
    grey_o = background_grey(eyes.overhead_image()) if photometric else None

    def render_overhead(world_from_plane: np.ndarray, pts: np.ndarray, r: float) -> np.ndarray:
        ids = patterns.add_dot_grid(cell.cid, world_from_plane, pts, r)
        try:
            return eyes.overhead_image()
        finally:
            patterns.remove_bodies(cell.cid, ids)

    ov, rep_o = calibrate_overhead(cell.kb, render_overhead)
    reg = cell.kb.table.regions
    x0 = 0.5 * (reg["putdown_x"][0] + reg["putdown_x"][1])
    y0 = 0.5 * (reg["throw_y"][0] + reg["throw_y"][1])
    if not eyes.move_camera_above(x0, y0):
        raise CalibrationError("cannot put the gripper camera above the table for calibration")
    wfc = eyes.gripper_camera_pose()

    def render_gripper(camera_from_plane: np.ndarray, pts: np.ndarray, r: float) -> np.ndarray:
        ids = patterns.add_dot_grid(cell.cid, wfc @ camera_from_plane, pts, r)
        try:
            return eyes.gripper_image()
        finally:
            patterns.remove_bodies(cell.cid, ids)

    gr, rep_g = calibrate_gripper(cell.kb, render_gripper)
    empty = eyes.gripper_image()
    gr = replace(gr, self_mask=self_mask_polygons(empty),
                 grey=background_grey(empty) if photometric else None)
    ov = replace(ov, grey=grey_o)
    eyes.go_home()
    return {"overhead": ov, "gripper": gr}, {"overhead": rep_o, "gripper": rep_g}


LEVEL_CALIBRATION = 4      # bump when what level_calibration computes changes (a new cache key)


def level_calibration(kb: Any, level: Any, seed: int = 0) -> Path:
    """Return the calibration file of the cameras as they are at a sensing level (not ideal):
    calibrated once from their own (noisy, distorted) views of the pattern, then kept in the
    cache folder, keyed by the level's figures and the camera specs. The cameras are where
    their spec says while calibrating (the pose error comes after: the mount moves)."""
    import json
    from dataclasses import asdict

    from iras.cell import Cell, noise
    from iras.cell.scene import cache_dir
    from iras.vision.calibration import save
    from iras.vision.calibration import spec_digest as digest

    key = digest({"level": asdict(level), "seed": seed, "made_by": LEVEL_CALIBRATION,
                  "cameras": {n: digest(c.params) for n, c in sorted(kb.cameras.items())}})
    path = Path(cache_dir()) / "calibration" / f"{level.name}-{key}.json"
    if path.is_file():
        try:
            json.loads(path.read_text(encoding="utf-8"))
            return path
        except (OSError, ValueError):
            pass
    with Cell(kb) as cell:
        n = noise.install(cell, level, seed)
        if n is not None:
            cell.noise = n.calibrating()
        cals, _ = calibrate_cell(cell, photometric=True)
    path.parent.mkdir(parents=True, exist_ok=True)
    return save(cals, path)


LEVEL_FOOTPRINTS = 2       # bump when what level_footprints computes changes (a new cache key)
FOOTPRINT_PER_CLASS = 3    # overhead views per stable class and noise draw in a level's training
FOOTPRINT_SEEDS = (0, 1, 2, 3)   # noise draws: the lighting and the mount's drift vary per run


def level_footprints(kb: Any, level: Any, calibration_path: Path) -> dict[str, dict]:
    """Return every stable class's overhead footprint as the cameras at a sensing level see
    it (train.footprint_fits: per quantity a value and spread, and its slope over the table):
    blur and lens widen an outline (the small peg's side view is 17.5 mm wide at ideal, 18.6 at
    realistic, 20.5 at moderate), so footprints trained at ideal
    name a blurred small peg the large one. A training session like kb build's (parts put at
    known poses in a cell of its own, never the run's), seen through the level's noise and its
    own calibration, kept in the cache folder keyed by the level's figures, the camera specs,
    the parts' descriptions and that calibration."""
    import json
    from dataclasses import asdict

    from iras.cell import Cell, noise
    from iras.cell.scene import cache_dir
    from iras.kb.files import write_atomic
    from iras.vision import calibration, train
    from iras.vision.calibration import spec_digest as digest

    calibration_path = Path(calibration_path)
    key = digest({"level": asdict(level), "seeds": FOOTPRINT_SEEDS, "made_by": LEVEL_FOOTPRINTS,
                  "per_class": FOOTPRINT_PER_CLASS, "parts": train.part_digests(kb),
                  "calibration": calibration_path.name,
                  "cameras": {n: digest(c.params) for n, c in sorted(kb.cameras.items())}})
    path = Path(cache_dir()) / "footprints" / f"{level.name}-{key}.json"
    if path.is_file():
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
            if data.get("key") == key and isinstance(data.get("footprints"), dict):
                return data["footprints"]
        except (OSError, ValueError):
            pass
    cals = calibration.load(kb, calibration_path)
    feet: dict[str, list] = {}
    with Cell(kb, parts=tuple(sorted(kb.parts))) as cell:   # every part, one at a time in view
        for seed in FOOTPRINT_SEEDS:
            noise.install(cell, level, seed)
            for c, fs in train.overhead_footprints(cell, cals["overhead"], seed,
                                                   FOOTPRINT_PER_CLASS).items():
                feet.setdefault(c, []).extend(fs)
    stats = train.footprint_fits(feet)
    path.parent.mkdir(parents=True, exist_ok=True)
    write_atomic(path, json.dumps({"level": level.name, "key": key, "footprints": stats},
                                  indent=1) + "\n")
    return stats
