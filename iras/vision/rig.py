"""The vision module's view of the cell: images, the gripper camera's pose from FK, camera moves.

`Eyes` is what the tools (the CLI, training, calibration, the benchmark) use to answer a locate
request's views (`serve`): an overhead image, a gripper image, the gripper camera's
world_from_camera from the joint encoders, a move that puts the gripper camera at the preset
height above a table point, and a move home. The execution monitor answers them itself. Nothing
here returns a part pose.
"""

from __future__ import annotations

from typing import Any, Protocol

import numpy as np

from iras.geometry.transforms import inv
from iras.vision.located import Located, Locating, LookOverhead


class Eyes(Protocol):
    def overhead_image(self) -> np.ndarray: ...
    def gripper_image(self) -> np.ndarray: ...
    def gripper_camera_pose(self) -> np.ndarray: ...
    def move_camera_above(self, x: float, y: float) -> Any: ...
    def go_home(self) -> Any: ...


def _moved(res: Any) -> bool:
    return bool(getattr(res, "ok", res))


def serve(locating: Locating, eyes: Eyes) -> Located:
    """Answer a locate request's views with `eyes` (the tools' way; the monitor has its own)."""
    while (req := locating.request()) is not None:
        if isinstance(req, LookOverhead):
            if req.clear:
                eyes.go_home()
            locating.give(eyes.overhead_image())
        elif _moved(eyes.move_camera_above(req.x, req.y)):
            locating.give(eyes.gripper_image(), eyes.gripper_camera_pose())
        else:
            locating.give(None)
    return locating.result()


def world_from_camera_above(kb: Any, x: float, y: float, height: float | None = None) -> np.ndarray:
    """Return the gripper camera pose straight above (x, y): image x along world x, z down."""
    vh = kb.cameras["gripper"].params["view_height"] if height is None else height
    T = np.eye(4)
    T[:3, :3] = np.diag([1.0, -1.0, -1.0])
    T[:3, 3] = (x, y, kb.table.height + vh)
    return T


class CellEyes:
    """Eyes on a simulated Cell; camera moves teleport the arm (nothing may be held)."""

    def __init__(self, cell: Any):
        self.cell = cell

    def overhead_image(self) -> np.ndarray:
        from iras.cell import sensors
        return sensors.overhead_image(self.cell)

    def gripper_image(self) -> np.ndarray:
        from iras.cell import sensors
        return sensors.gripper_image(self.cell)

    def gripper_camera_pose(self) -> np.ndarray:
        from iras.cell import sensors
        return sensors.camera_spec(self.cell, "gripper").world_from_camera

    def move_camera(self, world_from_camera: np.ndarray) -> bool:
        """Teleport the arm so that the gripper camera has this pose; False if out of reach."""
        from iras.cell import motion, sensors
        world_from_tool = world_from_camera @ inv(sensors.tool_from_camera(self.cell))
        sols = self.cell.kin.ik(world_from_tool)
        if not sols:
            return False
        q0 = motion.arm_q(self.cell)
        q = min(sols, key=lambda s: float(np.abs(np.asarray(s) - q0).sum()))
        motion.teleport(self.cell, np.asarray(q))
        return True

    def move_camera_above(self, x: float, y: float) -> bool:
        return self.move_camera(world_from_camera_above(self.cell.kb, x, y))

    def go_home(self) -> None:
        """Put the arm back at home (out of the overhead camera's way)."""
        from iras.cell import motion
        motion.teleport(self.cell, motion.home_q(self.cell))

    def camera_spec(self, name: str) -> Any:
        from iras.cell import sensors
        return sensors.camera_spec(self.cell, name)
