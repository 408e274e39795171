"""What a sensory request `locate(part)` exchanges with whoever serves it (Sec. IX).

Vision never moves the robot or reads the cell. A locate request is a `Locating`: it asks for
views (`request()`: an overhead image, or the gripper camera above a table point), is given
each image with the camera pose it was taken from (`give()`), and ends with one `Located`
record (`result()`). The execution monitor, or `rig.serve` for the tools, captures the images.

What the data is:
  Pose = NDArray   # 4x4 homogeneous transform, a_from_b (world_from_object, world_from_camera)
"""

from __future__ import annotations

import math
from collections.abc import Generator
from dataclasses import dataclass

import numpy as np

from iras.errors import IrasError


class VisionError(IrasError):
    """The part could not be located at all."""


@dataclass(frozen=True, eq=False)
class Located:
    """The answer to a locate request: the sensed pose, its stable pose class, whether the part
    touches another one, and how sure vision is: a confidence, and the pose's uncertainty
    (position_sigma: one standard deviation of each horizontal coordinate; position_bound and
    angle_bound: the half-widths of the box the true x, y and the turn about the world Z lie in,
    from the calibration residuals and the part's own fit; inf when unknown)."""
    world_from_object: np.ndarray
    stable_class: str
    touching: bool = False
    part: str = ""
    confidence: float = 1.0
    reason: str = ""
    coarse_xy: tuple[float, float] = (math.nan, math.nan)
    position_sigma: float = math.inf      # m
    position_bound: float = math.inf      # m, half-width in world x and y (and z)
    angle_bound: float = math.inf         # rad, half-width of the turn about the world Z

    @property
    def pose(self) -> np.ndarray:
        """The sensed world_from_object (the name the execution planner reads)."""
        return self.world_from_object


@dataclass(frozen=True)
class LookOverhead:
    """Send the overhead camera's image; `clear`: with the arm moved out of its view first."""
    clear: bool = False


@dataclass(frozen=True)
class LookAbove:
    """Put the gripper camera at its preset height straight above (x, y) and send its image."""
    x: float
    y: float


Request = LookOverhead | LookAbove


@dataclass(frozen=True, eq=False)
class View:
    """One image and the pose of the camera that took it (from the joint encoders)."""
    image: np.ndarray | None
    world_from_camera: np.ndarray | None = None


Steps = Generator[Request, View, Located]


class Locating:
    """One locate request in progress: answer each `request()` with `give(image, pose)` until
    it is None, then read `result()`. VisionError may come from any call."""

    def __init__(self, steps: Steps):
        self._steps = steps
        self._result: Located | None = None
        self._next: Request | None = None
        self._advance(None)

    def _advance(self, view: View | None) -> None:
        try:
            self._next = next(self._steps) if view is None else self._steps.send(view)
        except StopIteration as stop:
            self._next, self._result = None, stop.value

    def request(self) -> Request | None:
        """Return the view the request needs next (None: done)."""
        return self._next

    def give(self, image: np.ndarray | None, world_from_camera: np.ndarray | None = None) -> None:
        """Answer the pending request; None as the image: the camera could not be put there."""
        if self._next is None:
            raise VisionError("the locate request asked for nothing more")
        self._advance(View(image, world_from_camera))

    def result(self) -> Located:
        """Return the Located record (once every request was answered)."""
        if self._result is None:
            raise VisionError(f"the locate request still waits for {self._next}")
        return self._result


def answered(located: Located) -> Locating:
    """Return a Locating that needs no view (a located record already known)."""
    def steps() -> Steps:
        return located
        yield  # pragma: no cover -- makes this a generator
    return Locating(steps())
