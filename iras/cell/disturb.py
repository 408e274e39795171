"""Disturbances the cell can apply to its world between or during steps (fault injection).

These act on the true state of the simulation (they are the world misbehaving), so they live in
the cell; iras.execution.faults decides when to call them. They may read the simulator's finger
contacts (which part really sits between the pads): that is the simulated world, not the
robot's belief, which the monitor keeps and hands to the motion check.
"""

from __future__ import annotations

import numpy as np
import pybullet as pb

from iras.cell.truth import true_pose
from iras.geometry.transforms import rot, to_quat


def nudge_part(cell, part: str, dx: float, dy: float, dyaw: float, settle_steps: int = 60) -> None:
    """Push a resting part by (dx, dy) on the table and turn it by dyaw (radians)."""
    T = true_pose(cell, part)
    R = rot("z", dyaw)[:3, :3] @ T[:3, :3]
    p = T[:3, 3] + [dx, dy, 0.002]
    pb.resetBasePositionAndOrientation(cell.parts[part], list(p), list(to_quat(np.vstack(
        [np.hstack([R, p[:, None]]), [0, 0, 0, 1]]))), physicsClientId=cell.cid)
    pb.resetBaseVelocity(cell.parts[part], [0, 0, 0], [0, 0, 0], physicsClientId=cell.cid)
    cell.step(settle_steps)


def knock_part(cell, part: str, velocity) -> None:
    """Knock a part (e.g. out of the grasp): give it a sudden velocity."""
    pb.resetBaseVelocity(cell.parts[part], list(velocity), [0, 0, 0], physicsClientId=cell.cid)


def set_grip_friction(cell, mu: float) -> None:
    """Change the friction of the current grasp and the finger pads (a slipping grasp)."""
    r = cell.robot
    for f in r.fingers:
        pb.changeDynamics(r.body, f, lateralFriction=mu, physicsClientId=cell.cid)
    if cell.grip is not None:
        cell.grip.set_friction(cell, mu * cell.kb.part(cell.grip.part).friction)


def plug_hole(cell, holder: str, height: float = 0.02) -> int:
    """Put debris at the bottom of the holder's hole (fixed to it); return its body id."""
    p = cell.kb.part(holder)
    if not p.hole_radius:
        raise ValueError(f"{holder} has no hole")
    T = true_pose(cell, holder)
    bottom = p.extents[2] - p.hole_depth
    centre = T @ np.array([0.0, 0.0, bottom + height / 2, 1.0])
    col = pb.createCollisionShape(pb.GEOM_CYLINDER, radius=p.hole_radius - 0.001, height=height,
                                  physicsClientId=cell.cid)
    vis = pb.createVisualShape(pb.GEOM_CYLINDER, radius=p.hole_radius - 0.001, length=height,
                               rgbaColor=[0.2, 0.6, 0.2, 1], physicsClientId=cell.cid)
    body = pb.createMultiBody(0.01, col, vis, list(centre[:3]), list(to_quat(T)),
                              physicsClientId=cell.cid)
    pb.createConstraint(cell.parts[holder], -1, body, -1, pb.JOINT_FIXED, [0, 0, 0],
                        [0, 0, bottom + height / 2], [0, 0, 0], physicsClientId=cell.cid)
    cell.debris.append(body)
    return body


def weaken_grip(cell, force: float) -> None:
    """Drop the fingers' squeezing force (a pneumatic gripper losing pressure).

    Bullet keeps a contact's friction coefficient from when the contact began, so lowering the
    pads' friction alone does not loosen a grasp that is already closed; a weaker squeeze does.
    """
    from iras.cell.sensors import gripper_width
    r = cell.robot
    w = gripper_width(cell)
    pb.setJointMotorControlArray(r.body, r.fingers, pb.POSITION_CONTROL,
                                 targetPositions=[0.0, 0.0], forces=[force] * 2,
                                 positionGains=[0.3] * 2, physicsClientId=cell.cid)
    if cell.grip is not None:
        cell.grip.force = force
        cell.grip.set_friction(cell, cell.grip.mu)
    del w


def twist_in_grasp(cell, part: str, angle: float) -> None:
    """Turn a held part by `angle` about the tool's approach axis (z) and close the fingers on
    it again: it stays held, at another width and another pose in the hand."""
    from iras.cell import motion
    from iras.cell.collide import _tool_pose
    from iras.geometry.transforms import inv

    if cell.grip is not None:
        cell.grip.release(cell)
    body = cell.parts[part]
    mass = pb.getDynamicsInfo(body, -1, physicsClientId=cell.cid)[0]
    pb.changeDynamics(body, -1, mass=0.0, physicsClientId=cell.cid)   # hold it still meanwhile
    W_t = _tool_pose(cell, cell.world, cell.cid)
    T = true_pose(cell, part)
    turned = W_t @ rot("z", angle) @ inv(W_t) @ T
    motion._command_fingers(cell, cell.kb.gripper.max_opening, cell.kb.gripper.grip_force)
    cell.step(60)
    pb.resetBasePositionAndOrientation(body, list(turned[:3, 3]), list(to_quat(turned)),
                                       physicsClientId=cell.cid)
    motion.gripper(cell, cell.kb.gripper.min_opening)
    pb.changeDynamics(body, -1, mass=mass, physicsClientId=cell.cid)
    pb.resetBaseVelocity(body, [0, 0, 0], [0, 0, 0], physicsClientId=cell.cid)


def slip_out(cell, part: str, mu: float, force: float, max_steps: int) -> bool:
    """Let the held part slip: pads' friction mu, squeeze `force` N, until the part has left
    the pads (or max_steps); then the pads recover. Return True if it slid out."""
    from iras.cell import motion

    set_grip_friction(cell, mu)
    weaken_grip(cell, force)
    out = False
    for _ in range(max_steps // 8):
        cell.step(8)
        if motion._touching_part(cell) != part:
            out = True
            break
    if out:
        cell.step(24)                # the part falls clear of the pads before they close
    restore_grip(cell)
    return out


def restore_grip(cell) -> None:
    """Give the pads back their kb friction and squeeze (after a slip). A friction grasp of a
    part that no longer sits between both pads is dropped first, so that it cannot pull the
    part back into the fingers."""
    from iras.cell import motion

    if cell.grip is not None and motion._touching_part(cell) != cell.grip.part:
        cell.grip.release(cell)
    r = cell.robot
    mu = cell.kb.gripper.finger_friction
    for f in r.fingers:
        pb.changeDynamics(r.body, f, lateralFriction=mu, physicsClientId=cell.cid)
    if cell.grip is not None:
        cell.grip.set_friction(cell, mu * cell.kb.part(cell.grip.part).friction)
    weaken_grip(cell, cell.kb.gripper.grip_force)
