"""Fault injection for testing the execution monitor: the world misbehaving between steps.

Each fault fires once, at an execution event the monitor announces through `cell.event`:
  located        after a Locate step      (Nudge: the part is pushed after it was seen)
  lifted         after a pickup's lift    (Slip, Knock: the grasp fails in the transfer)
  before_insert  before an insertion      (HoleObstacle: debris in the hole)
A target offset (the hole 1.5 mm from where the planner thinks) is a step rewrite:
`offset_target(step, 0.0015)`.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

from iras.cell import disturb
from iras.execution.steps import Assemble


@dataclass(frozen=True)
class Nudge:
    """Push `part` by (dx, dy) m and turn it by dyaw_deg after it has been located."""
    part: str
    dx: float = 0.04
    dy: float = 0.0
    dyaw_deg: float = 25.0
    event: str = "located"

    def fire(self, cell, step) -> bool:
        if getattr(step, "part", None) != self.part:
            return False
        disturb.nudge_part(cell, self.part, self.dx, self.dy, math.radians(self.dyaw_deg))
        return True


@dataclass(frozen=True)
class Slip:
    """Make the grasp of `part` slip once it has been lifted: the pads' friction drops to mu
    and the squeeze to `force` newtons, and the part slides out under its weight. One slipping
    pickup, not a broken gripper: once the part is out (or after `max_steps`) the pads get their
    own friction and squeeze back (a lasting low friction would spoil every later grasp).
    It counts as fired only if the part did leave the fingers; otherwise it waits for the next
    lift of the part."""
    part: str
    mu: float = 0.1
    force: float | None = None          # N; default: the pads' friction holds 20 % of the weight
    event: str = "lifted"
    max_steps: int = 720                # 3 s of simulated time at most

    def fire(self, cell, step) -> bool:
        if getattr(step, "part", None) != self.part:
            return False
        force = self.force
        if force is None:
            weight = cell.kb.part(self.part).mass * 9.81
            force = 0.2 * weight / (2 * cell.kb.gripper.finger_friction
                                    * cell.kb.part(self.part).friction)
        return disturb.slip_out(cell, self.part, self.mu, force, self.max_steps)


@dataclass(frozen=True)
class Twist:
    """Turn `part` in the fingers by `angle_deg` about the approach axis once it has been
    lifted (a grasp that pivots under a knock): the fingers close again on the turned part,
    so it is still held, at another width and pose in the hand."""
    part: str
    angle_deg: float = 20.0
    event: str = "lifted"

    def fire(self, cell, step) -> bool:
        if getattr(step, "part", None) != self.part:
            return False
        disturb.twist_in_grasp(cell, self.part, math.radians(self.angle_deg))
        return True


@dataclass(frozen=True)
class Knock:
    """Knock `part` out of the grasp right after the lift: a blow that overpowers the squeeze
    for a moment (the pads' hold drops to `force` N for 20 ms) and sends the part flying."""
    part: str
    velocity: tuple[float, float, float] = (0.0, 1.5, -1.0)
    force: float = 2.0
    event: str = "lifted"

    def fire(self, cell, step) -> bool:
        if getattr(step, "part", None) != self.part:
            return False
        if cell.grip is not None:
            cell.grip.release(cell)
        disturb.weaken_grip(cell, self.force)
        disturb.knock_part(cell, self.part, self.velocity)
        cell.step(5)
        disturb.weaken_grip(cell, cell.kb.gripper.grip_force)
        return True


@dataclass(frozen=True)
class HoleObstacle:
    """Put debris `height` m tall at the bottom of the holder's hole before the insertion
    (the holder of the Assemble step, unless named)."""
    holder: str | None = None
    height: float = 0.02
    event: str = "before_insert"

    def fire(self, cell, step) -> bool:
        holder = self.holder or getattr(step, "holder", None)
        if holder is None:
            return False
        disturb.plug_hole(cell, holder, self.height)
        return True


def offset_target(step: Assemble, distance: float = 0.0015, direction=None) -> Assemble:
    """Return the step with its mated pose moved `distance` sideways (perpendicular to the mate).

    The planner's hole is then not where the real one is: the peg lands on the rim.
    """
    m = np.asarray(step.mate_vector, dtype=float)
    m = m / np.linalg.norm(m)
    d = np.array([1.0, 0.0, 0.0]) if direction is None else np.asarray(direction, dtype=float)
    d = d - (d @ m) * m
    if np.linalg.norm(d) < 1e-9:
        d = np.cross(m, [0.0, 1.0, 0.0])
    d /= np.linalg.norm(d)
    T = np.array(step.world_from_object, dtype=float)
    T[:3, 3] += distance * d
    return dataclasses.replace(step, world_from_object=T)


@dataclass
class FaultInjector:
    """Fire each fault once at its event; `install(cell)` hooks it into the cell."""
    faults: list = field(default_factory=list)
    fired: list = field(default_factory=list)

    def install(self, cell) -> FaultInjector:
        cell.hooks.append(self.hook)
        return self

    def hook(self, cell, event: str, step) -> None:
        for f in self.faults:
            if f in self.fired or f.event != event:
                continue
            if f.fire(cell, step):
                self.fired.append(f)
