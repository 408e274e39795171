"""Two-plane camera calibration (Martins, Birk and Kelley; the paper's reference [24]).

A pattern of dots is viewed at two known planes of a reference frame (the world for the fixed
overhead camera, the camera's own frame for the gripper camera). For each plane a mapping from
pixel to plane coordinates is fitted (a homography plus a cubic polynomial of its residuals, so
lens distortion would be absorbed); the line of sight of a pixel is the line through its two
plane points. No pinhole model and no simulator camera matrix is used.

What the data is:
  Pixel      = (col, row) floats in image index coordinates (pixel (c, r) is the sample at index c, r)
  PlaneMap   = pixel -> (X, Y) on one calibration plane, in that plane's 2-D coordinates
  Ray        = (origin, direction) 3-vectors in the calibration frame (world or camera)
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from iras.errors import IrasError
from iras.kb.files import JsonFile, content_digest, write_atomic

Pixels = np.ndarray   # (N, 2) float: col, row
Points2 = np.ndarray  # (N, 2) float: plane coordinates, metres


class CalibrationError(IrasError):
    """Calibration could not be computed, loaded, or is stale."""


def _poly_terms(uv: np.ndarray, scale: np.ndarray, degree: int) -> np.ndarray:
    """Return the monomials u^i v^j (i + j <= degree) of normalised pixels, one row a pixel."""
    s = (np.asarray(uv, dtype=float) - scale[:2]) / scale[2:]
    u, v = s[:, 0], s[:, 1]
    cols = [u ** i * v ** j for i in range(degree + 1) for j in range(degree + 1 - i)]
    return np.stack(cols, axis=1)


@dataclass(frozen=True)
class PlaneMap:
    """Pixel -> plane coordinates: homography H, then a polynomial correction of its residuals."""

    H: np.ndarray            # 3x3
    coef: np.ndarray         # (terms, 2)
    scale: np.ndarray        # (cu, cv, su, sv): pixel normalisation for the polynomial
    degree: int
    rms: float               # fit residual, metres

    def __call__(self, uv: Pixels) -> Points2:
        uv = np.atleast_2d(np.asarray(uv, dtype=float))
        hom = np.c_[uv, np.ones(len(uv))] @ self.H.T
        xy = hom[:, :2] / hom[:, 2:3]
        if self.degree >= 0 and self.coef.size:
            xy = xy + _poly_terms(uv, self.scale, self.degree) @ self.coef
        return xy

    def to_json(self) -> dict[str, Any]:
        return {"H": self.H.tolist(), "coef": self.coef.tolist(), "scale": self.scale.tolist(),
                "degree": self.degree, "rms": self.rms}

    @staticmethod
    def from_json(d: dict[str, Any]) -> PlaneMap:
        return PlaneMap(np.array(d["H"], dtype=float), np.array(d["coef"], dtype=float),
                        np.array(d["scale"], dtype=float), int(d["degree"]), float(d["rms"]))


def fit_plane_map(uv: Pixels, xy: Points2, degree: int = 3) -> PlaneMap:
    """Fit the pixel -> plane mapping from matched points (least squares)."""
    uv = np.asarray(uv, dtype=float)
    xy = np.asarray(xy, dtype=float)
    if len(uv) < 12:
        raise CalibrationError(f"too few calibration points ({len(uv)}, need 12)")
    H, _ = cv2.findHomography(uv, xy, 0)
    if H is None:
        raise CalibrationError("homography fit failed (degenerate points)")
    scale = np.r_[uv.mean(axis=0), np.maximum(uv.std(axis=0), 1.0)]
    base = PlaneMap(H, np.zeros((0, 2)), scale, -1, 0.0)
    res = xy - base(uv)
    A = _poly_terms(uv, scale, degree)
    coef, *_ = np.linalg.lstsq(A, res, rcond=None)
    pm = PlaneMap(H, coef, scale, degree, 0.0)
    rms = float(np.sqrt(np.mean(np.sum((pm(uv) - xy) ** 2, axis=1))))
    return PlaneMap(H, coef, scale, degree, rms)


LENS_GAIN_PX = 0.05    # a lens model that lowers the reprojection residual less is no lens (None)


@dataclass(frozen=True)
class Lens:
    """A camera's radial lens distortion as OpenCV's calibrateCamera estimated it."""

    K: np.ndarray            # 3x3 pinhole the distortion is about
    dist: np.ndarray         # (k1, k2, p1, p2, k3)
    rms_px: float            # calibrateCamera's reprojection residual, pixels

    def undistort(self, uv: Pixels) -> Pixels:
        """Return where the pixels would be through an ideal (undistorted) lens."""
        uv = np.asarray(uv, dtype=np.float64).reshape(-1, 1, 2)
        crit = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 40, 1e-10)
        out = cv2.undistortPoints(uv, self.K, self.dist, None, None, self.K, crit)
        return out.reshape(-1, 2)

    def to_json(self) -> dict[str, Any]:
        return {"K": self.K.tolist(), "dist": self.dist.tolist(), "rms_px": self.rms_px}

    @staticmethod
    def from_json(d: dict[str, Any]) -> Lens:
        return Lens(np.array(d["K"], dtype=float), np.array(d["dist"], dtype=float),
                    float(d["rms_px"]))


def border_pixels(size: tuple[int, int], n: int = 16) -> Pixels:
    """Return points along the image border (where the lens displaces most)."""
    w, h = size
    t = np.linspace(0.0, 1.0, n)
    return np.concatenate([np.c_[t * (w - 1), np.zeros(n)], np.c_[t * (w - 1), np.full(n, h - 1)],
                           np.c_[np.zeros(n), t * (h - 1)], np.c_[np.full(n, w - 1), t * (h - 1)]])


def estimate_lens(K0: np.ndarray, size: tuple[int, int], views: list[tuple[Points2, Pixels]]
                  ) -> Lens | None:
    """Estimate k1, k2 with OpenCV's calibrateCamera from planar pattern views (plane points,
    pixels), the pinhole K0 held (the planes are nearly fronto-parallel: the focal length is not
    separable from their distance); None when it lowers the residual by less than LENS_GAIN_PX
    against no distortion at all (the pixels are then taken as they are)."""
    obj = [np.c_[xy, np.zeros(len(xy))].astype(np.float32) for xy, _ in views]
    img = [np.asarray(uv, dtype=np.float32).reshape(-1, 1, 2) for _, uv in views]
    flags = (cv2.CALIB_USE_INTRINSIC_GUESS | cv2.CALIB_FIX_FOCAL_LENGTH | cv2.CALIB_FIX_ASPECT_RATIO
             | cv2.CALIB_ZERO_TANGENT_DIST | cv2.CALIB_FIX_K3 | cv2.CALIB_FIX_PRINCIPAL_POINT)
    try:
        rms0 = cv2.calibrateCamera(obj, img, size, K0.astype(np.float64).copy(), np.zeros(5),
                                   flags=flags | cv2.CALIB_FIX_K1 | cv2.CALIB_FIX_K2)[0]
        rms, K, dist, _, _ = cv2.calibrateCamera(obj, img, size, K0.astype(np.float64).copy(),
                                                 np.zeros(5), flags=flags)
    except cv2.error as exc:
        raise CalibrationError(f"calibrateCamera failed: {exc.err}") from None
    if rms0 - rms < LENS_GAIN_PX:
        return None
    return Lens(np.asarray(K, float), np.asarray(dist, float).ravel()[:5], float(rms))


def background_grey(image: np.ndarray) -> float:
    """Return the mean grey of the darker half of an image's pixels (the table, which fills
    most of every view: a statistic that moves with the brightness, not in integer steps)."""
    g = cv2.cvtColor(np.ascontiguousarray(image), cv2.COLOR_RGB2GRAY).astype(float)
    return float(g[g <= np.median(g)].mean())


@dataclass(frozen=True)
class TwoPlane:
    """A camera's two-plane calibration in its reference frame.

    Plane k is the set {frame_from_plane[k] @ (X, Y, 0, 1)}; for the overhead camera the frame is
    the world and the planes are horizontal at two heights; for the gripper camera the frame is
    the camera's own (from forward kinematics) and the planes are at two depths.
    """

    camera: str
    frame: str                           # "world" | "camera"
    planes: tuple[np.ndarray, np.ndarray]  # frame_from_plane, 4x4 each
    maps: tuple[PlaneMap, PlaneMap]
    size: tuple[int, int]                # width, height
    spec_digest: str
    self_mask: tuple[np.ndarray, ...] = ()  # polygons (pixels) of the robot's own parts in view
    lens: Lens | None = None             # the maps take undistorted pixels (None: no lens model)
    grey: float | None = None            # background grey of the empty view (None: not recorded)

    def gain(self, image: np.ndarray) -> float | None:
        """Return the lighting's gain since calibration as this view shows it (its background
        grey over `grey`); None when no grey was recorded or the view reads black."""
        if self.grey is None:
            return None
        g = background_grey(image)
        return g / self.grey if g > 0 else None

    def normalised(self, image: np.ndarray, gain: float | None = None) -> np.ndarray:
        """Return the image with its brightness brought back to the calibration's: divided by
        `gain` (the lighting's, measured in another view), else by the gain this view shows
        (its background grey scaled to `grey`); as given when no grey was recorded."""
        if self.grey is None:
            return image
        gain = self.gain(image) if gain is None else gain
        if gain is None or gain <= 0:
            return image
        return np.clip(np.round(image.astype(float) / gain), 0, 255).astype(np.uint8)

    @property
    def rms(self) -> float:
        """The larger of the two plane maps' fit residuals, metres on the plane."""
        return max(m.rms for m in self.maps)

    def mask_image(self) -> np.ndarray | None:
        """Return the bool image of the pixels the robot itself hides (None when nothing)."""
        if not self.self_mask:
            return None
        m = np.zeros((self.size[1], self.size[0]), np.uint8)
        cv2.fillPoly(m, [np.round(p).astype(np.int32).reshape(-1, 1, 2) for p in self.self_mask], 1)
        return m.astype(bool)

    def line_of_sight(self, uv: Pixels) -> tuple[np.ndarray, np.ndarray]:
        """Return (P1, P2): each pixel's two plane points in the reference frame, (N, 3) each."""
        out = []
        if self.lens is not None:
            uv = self.lens.undistort(uv)
        for T, m in zip(self.planes, self.maps):
            xy = m(uv)
            P = np.c_[xy, np.zeros(len(xy)), np.ones(len(xy))] @ T.T
            out.append(P[:, :3])
        return out[0], out[1]

    def to_plane_z(self, uv: Pixels, z: float, world_from_frame: np.ndarray | None = None) -> np.ndarray:
        """Return the world points (N, 3) where the pixels' lines of sight meet the plane Z = z."""
        P1, P2 = self.line_of_sight(uv)
        if world_from_frame is not None:
            R, t = world_from_frame[:3, :3], world_from_frame[:3, 3]
            P1, P2 = P1 @ R.T + t, P2 @ R.T + t
        d = P2 - P1
        dz = np.where(np.abs(d[:, 2]) < 1e-12, 1e-12, d[:, 2])
        s = (z - P1[:, 2]) / dz
        return P1 + s[:, None] * d

    def to_json(self) -> dict[str, Any]:
        d = {"camera": self.camera, "frame": self.frame,
             "planes": [T.tolist() for T in self.planes],
             "maps": [m.to_json() for m in self.maps], "size": list(self.size),
             "spec_digest": self.spec_digest,
             "self_mask": [np.asarray(p).tolist() for p in self.self_mask]}
        if self.lens is not None:
            d["lens"] = self.lens.to_json()
        if self.grey is not None:
            d["grey"] = self.grey
        return d

    @staticmethod
    def from_json(d: dict[str, Any]) -> TwoPlane:
        return TwoPlane(d["camera"], d["frame"],
                        tuple(np.array(T, dtype=float) for T in d["planes"]),  # type: ignore[arg-type]
                        tuple(PlaneMap.from_json(m) for m in d["maps"]),  # type: ignore[arg-type]
                        (int(d["size"][0]), int(d["size"][1])), d["spec_digest"],
                        tuple(np.array(p, dtype=float) for p in d.get("self_mask", [])),
                        Lens.from_json(d["lens"]) if d.get("lens") is not None else None,
                        float(d["grey"]) if d.get("grey") is not None else None)


def spec_digest(params: dict[str, Any]) -> str:
    """Return a short hash of a camera's kb spec (stale calibrations are detected by it)."""
    text = json.dumps(params, sort_keys=True, default=float)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def default_path() -> Path:
    """Return kb/vision/calibration.json of the project."""
    return Path(__file__).resolve().parents[2] / "kb" / "vision" / "calibration.json"


CALIBRATION_FORMAT = "iras-calibration/1"


def save(cals: dict[str, TwoPlane], path: Path | None = None) -> Path:
    """Write the calibrations of every camera to one JSON file (atomically, with a digest)."""
    path = Path(path) if path is not None else default_path()
    cameras = {name: c.to_json() for name, c in sorted(cals.items())}
    data = {"format": CALIBRATION_FORMAT, "content_digest": content_digest(cameras),
            "cameras": cameras}
    write_atomic(path, json.dumps(data, indent=1) + "\n")
    return path


def load(kb: Any, path: Path | None = None, check: bool = True) -> dict[str, TwoPlane]:
    """Read the calibrations (shape and digest checked); with check, refuse any whose camera
    spec changed since. A file that fails is refused whole: CalibrationError naming it."""
    path = Path(path) if path is not None else default_path()
    if not path.exists():
        raise CalibrationError(f"no calibration at {path} (run 'iras vision calibrate')")
    f = JsonFile(path, CalibrationError)
    data = f.table(f.read(), "", ("format", "content_digest", "cameras"))
    if data["format"] != CALIBRATION_FORMAT:
        f.fail("format", f"is {data['format']!r}, expected {CALIBRATION_FORMAT!r} "
                         "(run 'iras vision calibrate')")
    cameras = f.table(data["cameras"], "cameras")
    f.digest(cameras, data["content_digest"])
    cals = {name: _two_plane(f, name, d) for name, d in cameras.items()}
    if check:
        for name, c in cals.items():
            cam = kb.cameras.get(name)
            if cam is None or spec_digest(cam.params) != c.spec_digest:
                raise CalibrationError(f"calibration of camera '{name}' is stale: its kb spec "
                                       "changed (run 'iras vision calibrate')", path=str(path))
    return cals


def _two_plane(f: JsonFile, name: str, d: Any) -> TwoPlane:
    """Check one camera's entry key by key, then build it."""
    key = f"cameras.{name}"
    f.table(d, key, ("camera", "frame", "planes", "maps", "size", "spec_digest"))
    if f.text(d["camera"], f"{key}.camera") != name:
        f.fail(f"{key}.camera", f"is {d['camera']!r}, expected {name!r}")
    if d["frame"] not in ("world", "camera"):
        f.fail(f"{key}.frame", f"expected 'world' or 'camera', got {d['frame']!r}")
    for i, T in enumerate(f.seq(d["planes"], f"{key}.planes", 2)):
        f.matrix(T, f"{key}.planes[{i}]", 4, 4)
    for i, m in enumerate(f.seq(d["maps"], f"{key}.maps", 2)):
        mk = f"{key}.maps[{i}]"
        f.table(m, mk, ("H", "coef", "scale", "degree", "rms"))
        f.matrix(m["H"], f"{mk}.H", 3, 3)
        degree = f.integer(m["degree"], f"{mk}.degree")
        if not -1 <= degree <= 6:
            f.fail(f"{mk}.degree", f"expected -1..6, got {degree}")
        terms = (degree + 1) * (degree + 2) // 2 if degree >= 0 else None
        f.matrix(m["coef"], f"{mk}.coef", terms, 2)
        f.numbers(m["scale"], f"{mk}.scale", 4)
        f.number(m["rms"], f"{mk}.rms")
    w, h = (f.integer(x, f"{key}.size[{i}]") for i, x in enumerate(f.seq(d["size"], f"{key}.size", 2)))
    if w <= 0 or h <= 0:
        f.fail(f"{key}.size", f"expected a positive width and height, got {d['size']}")
    f.text(d["spec_digest"], f"{key}.spec_digest")
    if d.get("lens") is not None:
        f.table(d["lens"], f"{key}.lens", ("K", "dist", "rms_px"))
        f.matrix(d["lens"]["K"], f"{key}.lens.K", 3, 3)
        f.numbers(d["lens"]["dist"], f"{key}.lens.dist", 5)
        f.number(d["lens"]["rms_px"], f"{key}.lens.rms_px")
    if d.get("grey") is not None and not 0 < f.number(d["grey"], f"{key}.grey") <= 255:
        f.fail(f"{key}.grey", f"expected a grey level in (0, 255], got {d['grey']}")
    for i, poly in enumerate(f.seq(d.get("self_mask", []), f"{key}.self_mask")):
        if len(f.matrix(poly, f"{key}.self_mask[{i}]", None, 2)) < 3:
            f.fail(f"{key}.self_mask[{i}]", "expected a polygon of at least 3 points")
    return TwoPlane.from_json(d)


# ---- pattern detection -------------------------------------------------------------------


def detect_dots(gray: np.ndarray, min_area: int = 6, max_area: int = 5000) -> tuple[Pixels, np.ndarray]:
    """Return the sub-pixel centroids (grey-weighted) and pixel areas of bright dots."""
    t, mask = cv2.threshold(gray, 0, 255, cv2.THRESH_BINARY + cv2.THRESH_OTSU)
    n, lab, stats, _ = cv2.connectedComponentsWithStats(mask, connectivity=8)
    h, w = gray.shape
    pts, areas = [], []
    g = gray.astype(float)
    for i in range(1, n):
        x, y, bw, bh, a = stats[i]
        if not (min_area <= a <= max_area) or x == 0 or y == 0 or x + bw >= w or y + bh >= h:
            continue
        x0, y0, x1, y1 = x - 1, y - 1, x + bw + 1, y + bh + 1
        sub = g[y0:y1, x0:x1]
        m = lab[y0:y1, x0:x1] == i
        # weight by grey level above the background, over the dot and its one-pixel rim
        rim = cv2.dilate(m.astype(np.uint8), np.ones((3, 3), np.uint8)).astype(bool)
        bg = np.median(sub[~rim]) if np.any(~rim) else float(t) / 2
        wgt = np.clip(sub - bg, 0, None) * rim
        if wgt.sum() <= 0:
            continue
        ys, xs = np.mgrid[y0:y1, x0:x1]
        pts.append(((xs * wgt).sum() / wgt.sum(), (ys * wgt).sum() / wgt.sum()))
        areas.append(a)
    return np.array(pts, dtype=float).reshape(-1, 2), np.array(areas, dtype=float)


def match_grid(found: Pixels, areas: np.ndarray, predicted: Pixels, tol_px: float) -> tuple[np.ndarray, np.ndarray]:
    """Pair predicted grid points with detected dots; return (grid indices, found indices).

    The prediction only identifies which dot is which; after a first match a homography from
    the matched grid refines the prediction so that a rough guess suffices.
    """
    if len(found) == 0:
        return np.zeros(0, int), np.zeros(0, int)
    med = np.median(areas)
    ok = np.abs(areas - med) < 0.25 * med     # partly hidden dots have biased centroids
    pred = np.asarray(predicted, dtype=float)
    for _ in range(3):
        d = np.linalg.norm(pred[:, None, :] - found[None, :, :], axis=2)
        d[:, ~ok] = np.inf
        j = np.argmin(d, axis=1)
        gi = np.nonzero(d[np.arange(len(pred)), j] < tol_px)[0]
        fj = j[gi]
        # one dot, one grid point
        keep = np.unique(fj, return_index=True)[1]
        gi, fj = gi[keep], fj[keep]
        if len(gi) < 12:
            break
        H, _ = cv2.findHomography(np.asarray(predicted, float)[gi], found[fj], 0)
        if H is None:
            break
        hom = np.c_[predicted, np.ones(len(predicted))] @ H.T
        pred = hom[:, :2] / hom[:, 2:3]
    return gi, fj
