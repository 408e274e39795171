"""The sensors' errors (issue 15): noise added where the cell produces a measurement.

A level of kb/sensing.toml (iras.kb.sensing) says how large each error is; `install(cell, level,
seed)` gives the cell a SensorNoise drawn from the run's seed (same seed, same noise), which
iras.cell.sensors applies to every reading it returns: camera images (lighting gain, radial lens
distortion, blur, pixel noise), the arm's joint encoders (hence the gripper camera's pose from
forward kinematics), the wrist F/T, the gripper width (quantised). The cameras' poses carry an
error drawn once a run (the mount moved since calibration): the images are rendered from there,
while the cell reports the nominal pose. The ideal level installs nothing: the readings are
exactly today's. Vision only ever sees the noisy data; it never reads these figures.

What the data is:
  Image = NDArray   # (H, W, 3) uint8 RGB
  Pose  = NDArray   # 4x4; camera_from_actual: where the camera really is, in its nominal frame
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy import ndimage

from iras.kb.sensing import SensingLevel

# independent streams of the run's generator, so that one sensor's readings do not shift another's
STREAMS = {"pose": 1, "light": 2, "image": 3, "encoder": 4, "wrench": 5}
CAMERAS = ("overhead", "gripper")
UNDISTORT_ITERATIONS = 8      # fixed-point steps inverting the radial model (converged to 1e-9)


def _rot(axis_angle: np.ndarray) -> np.ndarray:
    """Return the rotation matrix of a rotation vector (Rodrigues)."""
    a = np.asarray(axis_angle, dtype=float)
    t = float(np.linalg.norm(a))
    if t < 1e-15:
        return np.eye(3)
    k = a / t
    Kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(t) * Kx + (1 - math.cos(t)) * Kx @ Kx


def pose_error(rng: np.random.Generator, mm: float, deg: float) -> np.ndarray:
    """Return a 4x4 rigid error: translation ~ N(0, mm) per axis, rotation ~ N(0, deg) per axis."""
    T = np.eye(4)
    T[:3, :3] = _rot(rng.normal(0.0, math.radians(deg), 3))
    T[:3, 3] = rng.normal(0.0, mm / 1000.0, 3)
    return T


def distortion_source(width: int, height: int, K: np.ndarray, k1: float, k2: float
                      ) -> tuple[np.ndarray, np.ndarray]:
    """Return (rows, cols) of the undistorted image each distorted pixel samples (OpenCV's
    radial model x_d = x (1 + k1 r^2 + k2 r^4) about K's principal point, inverted)."""
    f, cx, cy = float(K[0, 0]), float(K[0, 2]), float(K[1, 2])
    cols, rows = np.meshgrid(np.arange(width, dtype=float), np.arange(height, dtype=float))
    xd, yd = (cols - cx) / f, (rows - cy) / f
    x, y = xd.copy(), yd.copy()
    for _ in range(UNDISTORT_ITERATIONS):
        r2 = x * x + y * y
        g = 1.0 + k1 * r2 + k2 * r2 * r2
        x, y = xd / g, yd / g
    return cy + f * y, cx + f * x


def distort(image: np.ndarray, K: np.ndarray, k1: float, k2: float) -> np.ndarray:
    """Return the image as a lens with radial distortion (k1, k2) would form it (float)."""
    h, w = image.shape[:2]
    rows, cols = distortion_source(w, h, K, k1, k2)
    img = np.asarray(image, dtype=float)
    return np.stack([ndimage.map_coordinates(img[:, :, c], [rows, cols], order=1, mode="nearest")
                     for c in range(img.shape[2])], axis=2)


@dataclass
class SensorNoise:
    """One run's sensor errors at a level, drawn from the run's seed."""
    level: SensingLevel
    seed: int
    camera_from_actual: dict[str, np.ndarray] = field(default_factory=dict)
    light_gain: float = 1.0
    light_turn: np.ndarray = field(default_factory=lambda: np.eye(3))

    def __post_init__(self) -> None:
        self._rng = {k: np.random.default_rng([self.seed, s]) for k, s in STREAMS.items()}
        lv = self.level
        for cam in CAMERAS:
            self.camera_from_actual[cam] = pose_error(self._rng["pose"], lv.camera_mm,
                                                      lv.camera_deg)
        light = self._rng["light"]
        self.light_gain = float(1.0 + light.normal(0.0, lv.light_gain))
        self.light_turn = _rot(light.normal(0.0, math.radians(lv.light_deg), 3))

    def calibrating(self) -> SensorNoise:
        """Return this noise as at calibration time: the cameras where they are said to be."""
        n = SensorNoise(self.level, self.seed)
        n.camera_from_actual = {cam: np.eye(4) for cam in CAMERAS}
        return n

    # cameras ------------------------------------------------------------------------------------
    def render_pose(self, camera: str, world_from_camera: np.ndarray) -> np.ndarray:
        """Return where the camera really is, given where the cell says it is."""
        return np.asarray(world_from_camera, dtype=float) @ self.camera_from_actual[camera]

    def light_direction(self, direction) -> list[float]:
        """Return the light's direction this run (turned from the kb's)."""
        return list(self.light_turn @ np.asarray(direction, dtype=float))

    def image(self, rgb: np.ndarray, K: np.ndarray) -> np.ndarray:
        """Return a rendered image as the camera delivers it: gain, lens, blur, pixel noise."""
        lv = self.level
        img = np.asarray(rgb, dtype=float) * self.light_gain
        if lv.lens_distorted:
            img = distort(img, K, lv.k1, lv.k2)
        if lv.blur_sigma > 0:
            img = ndimage.gaussian_filter(img, sigma=(lv.blur_sigma, lv.blur_sigma, 0))
        if lv.pixel_sigma > 0:
            img = img + self._rng["image"].normal(0.0, lv.pixel_sigma, img.shape)
        return np.clip(np.round(img), 0, 255).astype(np.uint8)

    # the arm, the wrist and the gripper --------------------------------------------------------
    def encoders(self, q: np.ndarray) -> np.ndarray:
        """Return joint encoder readings of the true angles q (radians)."""
        q = np.asarray(q, dtype=float)
        return q + self._rng["encoder"].normal(0.0, math.radians(self.level.encoder_deg), q.shape)

    def wrench(self, w: np.ndarray) -> np.ndarray:
        """Return a wrist F/T reading (Fx, Fy, Fz, Mx, My, Mz) of the true wrench."""
        sd = np.r_[np.full(3, self.level.force_n), np.full(3, self.level.torque_nm)]
        return np.asarray(w, dtype=float) + self._rng["wrench"].normal(0.0, 1.0, 6) * sd

    def width(self, w: float) -> float:
        """Return the gripper width encoder's reading of the true opening (m): quantised."""
        step = self.level.width_step_mm / 1000.0
        return float(w) if step <= 0 else float(np.round(w / step) * step)


def install(cell, level: SensingLevel, seed: int) -> SensorNoise | None:
    """Give the cell this run's sensor errors (None at the ideal level: exact readings)."""
    cell.noise = None if level.ideal else SensorNoise(level, int(seed))
    return cell.noise


def of(cell) -> SensorNoise | None:
    """Return the cell's sensor errors (None: exact readings)."""
    return getattr(cell, "noise", None)
