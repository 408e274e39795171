"""The execution monitor (Sec. IX): run each planned action on the cell and check it by sensing.

Each step is run as a sequence of motion primitives (iras.execution.primitives: the ones its
Template's `execution:` section names, or the step's default), each of which commands the cell
(iras.cell.motion) and checks its sensors. Success is checked as in the paper:
a pickup by the gripper opening (a miss or a drop reads ~0: checked after closing, after lifting
and after the transfer), an assembly by the wrist force/torque sensor (a jam: axial resistance
above a threshold before the insertion depth is reached, or a lateral force). The monitor uses
only the step's planned poses, the arm's encoders and the sensors -- never the true poses.
"""

from __future__ import annotations

import numpy as np

from iras.cell import motion, sensors
from iras.cell.collide import Held

# the thresholds and the insertion, re-exported from where they are used
from iras.execution.insertion import (  # noqa: F401
    AXIAL_SOFT,
    DEPTH_TOL,
    INSERT_SPEED,
    JAM_AXIAL,
    JAM_LATERAL,
    JAM_STALL,
    Insertion,
    insert,
)
from iras.execution.primitives import (  # noqa: F401
    HELD_SPEED,
    JAW_TOL,
    MISS_WIDTH,
    OPEN_MARGIN,
    RELEASE_CLEARANCE,
    WIDTH_TOL,
    run_sequence,
)
from iras.execution.steps import Outcome, Step
from iras.vision.located import Located, Locating, LookOverhead


class Monitor:
    """Run steps on a Cell. Locate steps go to the locator (`start(part)` and `measure(...)`
    return a vision Locating); the monitor captures the images it asks for."""

    def __init__(self, cell, locator=None):
        self.cell = cell
        self.locator = locator
        self.held: Held | None = None
        self.history: list[Outcome] = []
        self.primitives: list[str] = []      # every primitive run, in order (its call's text)

    # the cameras -------------------------------------------------------------------------------
    def move_camera_above(self, x: float, y: float, height: float | None = None):
        """Move the gripper camera to `height` above the table over (x, y), looking down."""
        cam = self.cell.kb.cameras["gripper"].params
        h = cam.get("view_height", 0.25) if height is None else height
        tool_from_cam = sensors.tool_from_camera(self.cell)
        res = None
        for yaw in (0.0, np.pi / 2, np.pi, -np.pi / 2):
            c, s = np.cos(yaw), np.sin(yaw)
            world_from_cam = np.eye(4)
            world_from_cam[:3, :3] = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]) @ np.diag(
                [1.0, -1.0, -1.0])
            world_from_cam[:3, 3] = [x, y, self.cell.kb.table.height + h]
            res = motion.move_to(self.cell, world_from_cam @ np.linalg.inv(tool_from_cam),
                                 held=self.held)
            if res.ok:
                return res
        return res

    def gripper_image(self) -> np.ndarray:
        return sensors.gripper_image(self.cell)

    def gripper_camera_pose(self) -> np.ndarray:
        """Return the gripper camera's world_from_camera from the joint encoders (our FK)."""
        return sensors.camera_spec(self.cell, "gripper").world_from_camera

    def go_home(self):
        """Move the arm home (out of the overhead camera's view) under position control."""
        return motion.move_path(self.cell, motion.home_q(self.cell)[None], held=self.held,
                                plan=True)

    def overhead_image(self) -> np.ndarray:
        return sensors.overhead_image(self.cell)

    def camera_spec(self, name: str):
        return sensors.camera_spec(self.cell, name)

    # running steps ------------------------------------------------------------------------------
    def run(self, step: Step) -> Outcome:
        """Run one step: the primitives its Template names (or the step's default sequence)
        over the step's slots; return its Outcome."""
        out = run_sequence(self, step, step.execution or step.DEFAULT, step.slots(),
                           getattr(step, "bindings", None), getattr(step, "own", dict)())
        self.history.append(out)
        self.cell.event("step_done", step)
        return out

    def run_all(self, steps) -> list[Outcome]:
        """Run steps in order, stopping at the first failure."""
        outs = []
        for st in steps:
            outs.append(self.run(st))
            if not outs[-1].ok:
                break
        return outs

    def serve(self, request: Locating) -> Located:
        """Capture every view the locate request asks for; return what it located."""
        while (req := request.request()) is not None:
            if isinstance(req, LookOverhead):
                if req.clear:
                    self.go_home()
                request.give(self.overhead_image(),
                             self.camera_spec("overhead").world_from_camera)
            elif self.move_camera_above(req.x, req.y,
                                        getattr(self, "camera_height", None)).ok:
                request.give(self.gripper_image(), self.gripper_camera_pose())
            else:
                request.give(None)
        return request.result()

