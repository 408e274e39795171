"""The vision module's answer to a sensory request `locate(part)` (Sec. IX).

The overhead camera gives the coarse location of the part; the gripper camera, at the preset
height straight above it, gives the stable pose class and the pose. Nothing here reads the
simulator or moves the robot: the images it asks for (iras.vision.located), the gripper
camera's pose from the joint encoders, the calibration and the trained exemplars are all it
uses. Parts that touch or overlap are reported as such.
"""

from __future__ import annotations

import math
from collections.abc import Generator
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from iras.vision import calibration, features, overhead, train
from iras.vision.located import (
    Located,
    Locating,
    LookAbove,
    LookOverhead,
    Request,
    Steps,
    View,
    VisionError,
)
from iras.vision.models import class_models
from iras.vision.recognize import FIT_SLACK_MM, POSE, recognise

PURITY_TOUCH = 0.95     # below this fraction of the part's own colour the region holds another
CLEAN_PURITY = 0.995    # at or above it (and a good outline fit) the part stands alone
FAR_FACTOR = 10.0       # an exemplar distance beyond this x (spread + 1) is no trained view
BOUND_SIGMAS = 3.0      # the reported bound: this many standard deviations (per coordinate)
FIT_POINTS = 4.0        # the outline's residual counts as this many independent samples
ARM_LEVER = 1.8         # m: the encoders' errors move the gripper camera as on this lever
FLOOR_ANGLE = math.radians(0.1)   # the yaw bound is never below this (the outline's pixels)


SPREAD_FLOOR = 1.0       # scaled units: the least exemplar spread the confidence assumes


@dataclass
class Trace:
    """What the last locate looked at (for annotated pictures)."""
    overhead: np.ndarray | None = None
    blobs: list = field(default_factory=list)
    gripper: np.ndarray | None = None
    world_from_camera: np.ndarray | None = None
    observation: Any = None
    recognition: Any = None


class VisionLocator:
    """Serve `locate` requests from images: `VisionLocator(kb).start(part) -> Locating`.

    The locator asks for the views it needs (see iras.vision.located) and never moves the
    robot: the monitor, or rig.serve for the tools, captures them.
    """

    def __init__(self, kb: Any, calibration_path=None, exemplars_path=None, sensors=None,
                 footprints: dict[str, dict] | None = None):
        """`sensors`: the sensing level's stated figures (iras.kb.sensing; the data sheet of
        the installed cameras and encoders: what calibration residuals cannot show, the mount's
        drift since calibration and the encoders' error); None: exact, as calibrated.
        `footprints`: the stable classes' overhead footprints as these cameras see them
        (calibrate.level_footprints); None: the exemplars' (trained with ideal cameras)."""
        self.kb = kb
        self.sensors = sensors
        self.cals = calibration.load(kb, calibration_path)
        self.exemplars = train.load(kb, exemplars_path)
        self.footprints = self.exemplars.footprints if footprints is None else footprints
        self.models = class_models(kb)
        self.roi = overhead.roi_mask(self.cals["overhead"], kb)
        self.self_mask = self.cals["gripper"].mask_image()
        self.trace = Trace()
        self.light_gain: float | None = None   # the lighting's gain, from the last overhead view

    def blobs(self, image: np.ndarray) -> list[overhead.Blob]:
        """Return the overhead image's blobs."""
        return overhead.find_blobs(image, self.cals["overhead"], self.kb,
                                   self.footprints, self.roi)

    def _observe(self, x: float, y: float, part: str) -> Generator[Request, View, Any]:
        """Ask for the gripper camera above (x, y); return the observation of its image."""
        view = yield LookAbove(x, y)
        if view.image is None or view.world_from_camera is None:
            raise VisionError(f"cannot put the gripper camera above ({x:.3f}, {y:.3f})")
        wfc = np.asarray(view.world_from_camera, dtype=float)
        # the light's gain as the overhead view measured it: a gripper view may be filled by a
        # lighter surface (the marked putdown region), which its own background grey takes for
        # brighter light (at realistic the peg's top face then fell below its threshold there)
        image = self.cals["gripper"].normalised(view.image, self.light_gain)
        obs = features.observe(image, self.kb, self.cals["gripper"], wfc, self.self_mask,
                               part=part)
        self.trace.gripper, self.trace.world_from_camera = image, wfc
        self.trace.observation = obs
        return obs, wfc

    def _look(self, x: float, y: float, part: str) -> Generator[Request, View, Any]:
        """Ask for the gripper camera above (x, y) and recognise the part there."""
        obs, wfc = yield from self._observe(x, y, part)
        rec = recognise(obs, self.models, self.exemplars, self.cals["gripper"], wfc,
                        self.kb.table.height, part)
        self.trace.recognition = rec
        return obs, rec

    def _find(self, part: str, clear: bool) -> Generator[Request, View, Any]:
        """Ask for an overhead image; return (blob or None, note)."""
        view = yield LookOverhead(clear)
        if view.image is None:
            raise VisionError("no overhead image")
        self.light_gain = self.cals["overhead"].gain(view.image)
        image = self.cals["overhead"].normalised(view.image, self.light_gain)
        blobs = self.blobs(image)
        self.trace.overhead, self.trace.blobs = image, blobs
        return overhead.locate_part(blobs, part)

    def start(self, part: str) -> Locating:
        """Begin locating `part`: overhead coarse location, then the gripper camera above it."""
        if part not in self.kb.parts:
            raise VisionError(f"unknown part '{part}'")
        self.trace = Trace()
        return Locating(self._locate(part))

    def _locate(self, part: str) -> Steps:
        blob, note = yield from self._find(part, clear=False)
        if blob is None:
            # the arm may hide the part from the overhead camera: look again with it away
            blob, note = yield from self._find(part, clear=True)
        if blob is None:
            raise VisionError(note)
        x, y = blob.position
        obs, rec = yield from self._look(x, y, part)
        if not rec.ok and obs.silhouette is not None:
            # partly out of view or behind the gripper: aim at what was seen of the part
            cx, cy = self._seen_centre(obs, part)
            if math.hypot(cx - x, cy - y) > 0.005:
                obs2, rec2 = yield from self._look(cx, cy, part)
                if rec2.ok or obs2.ok:
                    obs, rec = obs2, rec2
        if rec.ok and rec.world_from_object is not None:
            # look again from straight above the estimate when the first aim was far off
            p = rec.world_from_object[:3, 3]
            if math.hypot(p[0] - x, p[1] - y) > 0.02:
                obs2, rec2 = yield from self._look(float(p[0]), float(p[1]), part)
                if rec2.ok:
                    obs, rec = obs2, rec2
        return self._conclude(part, blob, note, obs, rec, x, y)

    def _conclude(self, part: str, blob, note: str, obs, rec, x: float, y: float) -> Located:
        """Return the Located record of the chosen look."""
        reasons = [r for r in (blob.reason, note) if r]
        touching = blob.touching
        if obs.ok and obs.purity < PURITY_TOUCH:
            touching = True
            reasons.append(f"the gripper view of the {part} is {100 * (1 - obs.purity):.0f}% "
                           "another part's colour")
        elif touching and rec.ok and obs.purity >= CLEAN_PURITY:
            # the overhead blobs merged, but from close up the part stands alone and fits its
            # model: touching parts would join in this view too (their outlines meet)
            touching = False
            reasons = [(f"close to another part (one overhead blob: {blob.reason}); "
                       "separate in the gripper view")]
        if not rec.ok:
            touching = touching or bool(rec.extra.get("misfit"))
            reasons.append(rec.reason)
            T = rec.world_from_object
            if T is None:             # fall back on the coarse location, flat, unknown class
                T = np.eye(4)
                T[:3, 3] = (x, y, self.kb.table.height + overhead.mid_height(self.kb, part))
            return Located(T, rec.stable_class, touching, part, 0.0, "; ".join(reasons), (x, y))
        conf = self._confidence(rec)
        if touching:
            conf = min(conf, 0.3)
        elif rec.reason:
            reasons.append(rec.reason)
        spread = self.exemplars.spread.get(rec.stable_class, 1.0)
        if rec.distance > FAR_FACTOR * (spread + 1.0):
            reasons.append(f"features far from every exemplar (distance {rec.distance:.0f}, "
                           f"trained spread {spread:.1f}): not resting in a stable pose, "
                           "or partly hidden")
        return Located(rec.world_from_object, rec.stable_class, touching, part, conf,
                       "; ".join(reasons), (x, y),
                       *self._uncertainty(part, rec.stable_class, rec.fit_mm))

    def measure(self, part: str, expected: np.ndarray, support_z: float,
                stable_class: str) -> Locating:
        """Begin measuring a part that should rest near `expected` on a support at height
        `support_z` (a fixture's seat), resting on the face of `stable_class`.

        The overhead search leaves the fixtures out, and the class is known from the placement:
        the gripper camera looks straight down at the expected position and the class's pose
        fit runs at the support's height. The jaws are lower than the part's top face, so they
        hide none of it.
        """
        if part not in self.kb.parts:
            raise VisionError(f"unknown part '{part}'")
        if stable_class not in self.models or self.models[stable_class].part != part:
            raise VisionError(f"'{stable_class}' is not a stable class of {part}")
        self.trace = Trace()
        return Locating(self._measure(part, expected, support_z, stable_class))

    def _measure(self, part: str, expected: np.ndarray, support_z: float,
                 stable_class: str) -> Steps:
        x, y = float(expected[0, 3]), float(expected[1, 3])
        obs, wfc = yield from self._observe(x, y, part)
        if not obs.ok:
            raise VisionError(f"{part} not seen at ({x:.3f}, {y:.3f}): {obs.reason}")
        m = self.models[stable_class]
        rec = POSE[m.shape](obs, m, self.cals["gripper"], wfc, support_z)
        self.trace.recognition = rec
        if not rec.ok or rec.world_from_object is None:
            raise VisionError(f"{part} at ({x:.3f}, {y:.3f}): {rec.reason}")
        fit0 = self.exemplars.fit_mm.get(stable_class, 0.0)
        if rec.fit_mm > fit0 + FIT_SLACK_MM:
            raise VisionError(f"{part} does not rest in {stable_class} at ({x:.3f}, {y:.3f}): "
                              f"outline fit {rec.fit_mm:.1f} mm (trained {fit0:.1f} mm)")
        touching = obs.purity < PURITY_TOUCH
        conf = self._fit_confidence(stable_class, rec.fit_mm)
        return Located(rec.world_from_object, stable_class, touching, part, round(conf, 3),
                       f"outline fit {rec.fit_mm:.2f} mm", (x, y),
                       *self._uncertainty(part, stable_class, rec.fit_mm))

    def _uncertainty(self, part: str, stable_class: str, fit_mm: float
                     ) -> tuple[float, float, float]:
        """Return (position sigma m, position bound m, yaw bound rad) of a gripper-camera pose:
        the calibration's residual (metres on its planes, pixel noise and lens included), the
        outline fit's residual beyond the class's trained one (the model's own misfit of the
        rendered outline is there in training, where the poses are exact), and the stated
        drift of the camera mount and the encoders; the outline's pixels quantise it too."""
        cal = self.cals["gripper"]
        w, h = cal.size
        near, _ = cal.line_of_sight(np.array([[w / 2, h / 2], [w / 2 + 1, h / 2]]))
        s_px = float(np.linalg.norm(near[1] - near[0])) / math.sqrt(12.0 * FIT_POINTS)
        fit0 = self.exemplars.fit_mm.get(stable_class, 0.0)
        fit = max(0.0, fit_mm - fit0) / 1000.0 if math.isfinite(fit_mm) else 0.0
        s_fit = fit / math.sqrt(FIT_POINTS)
        s_drift, a_drift = 0.0, 0.0
        if self.sensors is not None:
            vh = float(self.kb.cameras["gripper"].params["view_height"])
            cam_rot = math.radians(self.sensors.camera_deg)
            enc = math.radians(self.sensors.encoder_deg)
            s_drift = math.hypot(self.sensors.camera_mm / 1000.0, vh * cam_rot, ARM_LEVER * enc)
            a_drift = math.hypot(cam_rot, math.sqrt(6.0) * enc)
        sigma = math.sqrt(cal.rms ** 2 + s_px ** 2 + s_fit ** 2 + s_drift ** 2)
        lever = float(min(e for e in self.kb.part(part).extents[:2] if e > 0))
        a_sigma = math.hypot(math.hypot(cal.rms, s_fit) / lever, a_drift)
        return sigma, BOUND_SIGMAS * sigma, max(BOUND_SIGMAS * a_sigma, FLOOR_ANGLE)

    def _seen_centre(self, obs, part: str) -> tuple[float, float]:
        """Return the world (x, y) of the centre of the part's region in the last gripper view."""
        rows, cols = np.nonzero(obs.silhouette)
        uv = np.array([[cols.mean(), rows.mean()]])
        z = self.kb.table.height + overhead.mid_height(self.kb, part)
        p = self.cals["gripper"].to_plane_z(uv, z, self.trace.world_from_camera)[0]
        return float(p[0]), float(p[1])

    def _confidence(self, rec) -> float:
        """Return a 0..1 confidence from the exemplar distance, margin and outline fit."""
        # at least one scaled unit: the scales are the pooled within-class deviation of every
        # class (iras.vision.train.build), so a class whose training views are alike has a
        # spread near 0 and every real view would look improbable (peg_side: 0.09 once the kb
        # held five parts, 5.04 with two)
        spread = max(self.exemplars.spread.get(rec.stable_class, 1.0), SPREAD_FLOOR)
        c_dist = 1.0 / (1.0 + max(0.0, rec.distance - spread) / (spread + 1.0))
        c_margin = 1.0 - math.exp(-max(rec.margin, 0.0) / 4.0)
        c_fit = self._fit_confidence(rec.stable_class, rec.fit_mm)
        return round(float(c_dist * c_margin * c_fit), 3)

    def _fit_confidence(self, stable_class: str, fit_mm: float) -> float:
        """Return 0..1 from the outline fit against the class's trained fit (1.5 mm worse: 0)."""
        fit0 = self.exemplars.fit_mm.get(stable_class, 0.0)
        return max(0.0, 1.0 - max(0.0, fit_mm - fit0) / 1.5)
