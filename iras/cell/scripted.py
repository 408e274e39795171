"""Hand-scripted grasps and resting poses, for tests and benchmarks only.

These stand in for the grasp planner so that the cell can be exercised alone (the step
builders on top of them are in iras.execution.scripted).

What the data is:
  Pose = NDArray   # 4x4 homogeneous transform
"""

from __future__ import annotations

import numpy as np

from iras.geometry.transforms import rot, trans


def top_grasp(cell, part: str, world_from_object: np.ndarray, height: float = 0.010):
    """Return (name, object_from_tool, width) of a grasp from above for a part resting flat.

    The closing axis is the part's horizontal axis with the smaller extent (block), or across
    the diameter (peg); the tool sits `height` above the part's centre.
    """
    p = cell.kb.part(part)
    R = np.asarray(world_from_object)[:3, :3]
    up_obj = R.T @ np.array([0.0, 0.0, 1.0])               # world up in the object frame
    if p.solid == "cylinder":
        axis_up = abs(up_obj[2]) > 0.7
        if axis_up:   # standing: close across the diameter, any horizontal axis
            y_obj = np.array([0.0, 1.0, 0.0])
            width = 2 * p.radius
        else:         # lying: close across the diameter, horizontal and perpendicular to z
            y_obj = np.cross(up_obj, [0.0, 0.0, 1.0])
            y_obj /= np.linalg.norm(y_obj)
            width = 2 * p.radius
    else:
        # close on the f3/f4 pair when it is horizontal; otherwise on f5/f6 with the pads
        # moved off the hole (they must not bridge it)
        ext = np.array(p.extents)
        horiz = [i for i in range(3) if abs(up_obj[i]) < 0.7]
        i = 1 if 1 in horiz else 2
        y_obj = np.zeros(3)
        y_obj[i] = 1.0
        width = 2 * ext[i]
    z_obj = -up_obj / np.linalg.norm(up_obj)
    y_obj = y_obj - (y_obj @ z_obj) * z_obj
    y_obj /= np.linalg.norm(y_obj)
    x_obj = np.cross(y_obj, z_obj)
    if p.solid != "cylinder" and i == 2:   # past every hole along the pad-width direction
        shift = max([float(np.array([h.x, h.y, 0.0]) @ x_obj) + h.radius for h in p.holes]
                    + [0.0]) + cell.kb.gripper.finger_size[0] / 2 + 0.005
    T = np.eye(4)
    T[:3, :3] = np.column_stack([x_obj, y_obj, z_obj])
    T[:3, 3] = -height * z_obj
    if p.solid != "cylinder" and i == 2:
        T[:3, 3] += shift * x_obj
    return f"{part}_top", T, width


def flat_pose(cell, part: str, face_down: str, x: float, y: float, yaw: float = 0.0):
    """Return world_from_object for a part resting on `face_down` at (x, y) with a yaw."""
    p = cell.kb.part(part)
    n = np.array(p.faces[face_down].normal)
    if not n.any():  # the peg's side: axis along world x
        R = rot("y", np.pi / 2)[:3, :3]
        h = p.radius
    else:
        target = np.array([0.0, 0.0, -1.0])
        v = np.cross(n, target)
        c = float(n @ target)
        if np.linalg.norm(v) < 1e-9:
            R = np.eye(3) if c > 0 else rot("x", np.pi)[:3, :3]
        else:
            k = v / np.linalg.norm(v)
            ang = np.arccos(np.clip(c, -1, 1))
            R = rot(k, ang)[:3, :3]
        h = p.faces[face_down].offset
    T = trans(x, y, cell.kb.table.height + h) @ rot("z", yaw)
    T[:3, :3] = T[:3, :3] @ R
    return T


__all__ = ["flat_pose", "top_grasp"]
