"""Generate the URDF of the PUMA 762 and its parallel-jaw gripper from the kb parameters.

The same numbers drive iras.geometry.kinematics, so the two cannot disagree.

Links and joints (parent -> child):
  (root)                      base_link: the mounting plane; place the body at base_pose()
  shoulder_joint   fixed      base_link -> link0 (shoulder frame 0, shoulder_height above the base)
  joint1..joint6   revolute   link0 -> link1 -> ... -> link6 (modified DH; q = 0 as in kinematics)
  flange_joint     fixed      link6 -> flange (robot.dh.flange along z6)
  ft_sensor_joint  fixed      flange -> palm (enable the wrist force/torque sensor on this joint)
  finger_left_joint   prismatic  palm -> finger_left  along +y, position = half the opening
  finger_right_joint  prismatic  palm -> finger_right along -y, position = half the opening
  tool_joint       fixed      palm -> tool (gripper.flange_to_tool along z: the tool frame)

The cell couples the two finger joints with a JOINT_GEAR constraint (gearRatio -1). Link names:
base_link, link0..link6, flange, palm, finger_left, finger_right, tool.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from iras.geometry.kbcache import get_kb

JOINT_NAMES = tuple(f"joint{i}" for i in range(1, 7))
LINK_NAMES = ("base_link", "link0", "link1", "link2", "link3", "link4", "link5", "link6",
              "flange", "palm", "finger_left", "finger_right", "tool")
FINGER_JOINTS = ("finger_left_joint", "finger_right_joint")
FT_JOINT = "ft_sensor_joint"
TOOL_LINK = "tool"


def _f(x: float) -> str:
    return f"{x:.9g}"


def _v(v) -> str:
    return " ".join(_f(float(x)) for x in v)


def _inertial(mass: float, size) -> str:
    """Return a box inertia block (solid box of the given size)."""
    x, y, z = size
    ixx = mass * (y * y + z * z) / 12
    iyy = mass * (x * x + z * z) / 12
    izz = mass * (x * x + y * y) / 12
    return (f'<inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="{_f(mass)}"/>'
            f'<inertia ixx="{_f(ixx)}" ixy="0" ixz="0" iyy="{_f(iyy)}" iyz="0" izz="{_f(izz)}"/>'
            f'</inertial>')


def _shape(kind: str, xyz, rpy, dims, color) -> str:
    if kind == "cylinder":
        geom = f'<cylinder radius="{_f(dims[0])}" length="{_f(dims[1])}"/>'
    else:
        geom = f'<box size="{_v(dims)}"/>'
    org = f'<origin xyz="{_v(xyz)}" rpy="{_v(rpy)}"/>'
    return (f'<visual>{org}<geometry>{geom}</geometry><material name="m{color[0]}">'
            f'<color rgba="{_v(color)}"/></material></visual>'
            f'<collision>{org}<geometry>{geom}</geometry></collision>')


def _link(name: str, mass: float, shapes: list[str], inertia_size=(0.05, 0.05, 0.05)) -> str:
    return f'<link name="{name}">{_inertial(mass, inertia_size)}{"".join(shapes)}</link>'


def _joint(name: str, kind: str, parent: str, child: str, xyz, rpy, axis=None,
           limits=None) -> str:
    s = (f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
         f'<origin xyz="{_v(xyz)}" rpy="{_v(rpy)}"/>')
    if axis is not None:
        s += f'<axis xyz="{_v(axis)}"/>'
    if limits is not None:
        lo, hi, eff, vel = limits
        s += f'<limit lower="{_f(lo)}" upper="{_f(hi)}" effort="{_f(eff)}" velocity="{_f(vel)}"/>'
    return s + "</joint>"


def urdf_text(kb=None) -> str:
    """Return the URDF text of the arm and gripper."""
    kb = kb or get_kb()
    r, g = kb.robot, kb.gripper
    lk = r.links
    grey, dark, metal = (0.75, 0.75, 0.78, 1.0), (0.25, 0.25, 0.28, 1.0), (0.6, 0.6, 0.65, 1.0)
    masses = list(lk.get("link_mass", [30, 25, 15, 3, 2, 1]))
    out = ['<?xml version="1.0"?>', '<robot name="puma762">']
    h = r.shoulder_height
    pr = float(lk.get("pedestal_radius", 0.12))
    out.append(_link("base_link", 50.0, [_shape("cylinder", (0, 0, h / 2), (0, 0, 0),
                                                (pr, h - 0.1), dark)]))
    # the root link is base_link at the robot's base pose; the cell places the body there
    out.append(_link("link0", 0.01, []))
    out.append(_joint("shoulder_joint", "fixed", "base_link", "link0", (0, 0, h), (0, 0, 0)))
    a2, d3, d4 = r.a[2], r.d[2], r.d[3]
    ua, fa, wr = (float(lk.get(k, v)) for k, v in
                  (("upper_arm_radius", 0.07), ("forearm_radius", 0.055), ("wrist_radius", 0.045)))
    shapes = {
        1: [_shape("cylinder", (0, 0, -0.05), (0, 0, 0), (pr * 0.9, 0.1), grey)],
        2: [_shape("cylinder", (a2 / 2, 0, 0), (0, math.pi / 2, 0), (ua, a2), grey)],
        3: [_shape("cylinder", (0, d4 / 2, 0), (math.pi / 2, 0, 0), (fa, d4), grey),
            _shape("cylinder", (0, 0, -d3 / 2), (0, 0, 0), (fa, d3), grey)],
        4: [_shape("cylinder", (0, 0, -0.04), (0, 0, 0), (wr, 0.08), metal)],
        5: [_shape("cylinder", (0, 0, 0), (0, 0, 0), (wr, 0.06), metal)],
        6: [_shape("cylinder", (0, 0, r.flange / 2), (0, 0, 0), (wr * 0.8, r.flange), metal)],
    }
    parent = "link0"
    for i in range(6):
        alpha = math.radians(r.alpha_deg[i])
        off = math.radians(r.theta_offset_deg[i])
        a, d = r.a[i], r.d[i]
        # modified DH: rot_x(alpha) trans_x(a) rot_z(q + off) trans_z(d)
        #            = trans(rot_x(alpha) (a, 0, d)) (rot_x(alpha) rot_z(off)) rot_z(q)
        xyz = (a, -d * math.sin(alpha), d * math.cos(alpha))
        Rm = Rotation.from_euler("x", alpha).as_matrix() @ Rotation.from_euler("z", off).as_matrix()
        rpy = Rotation.from_matrix(Rm).as_euler("xyz")
        child = f"link{i + 1}"
        out.append(_link(child, masses[i], shapes[i + 1]))
        out.append(_joint(f"joint{i + 1}", "revolute", parent, child, xyz, rpy, (0, 0, 1),
                          (r.lower[i], r.upper[i], 500.0, r.max_velocity[i])))
        parent = child
    out.append(_link("flange", 0.05, []))
    out.append(_joint("flange_joint", "fixed", "link6", "flange", (0, 0, r.flange), (0, 0, 0)))
    px, py, pz = g.palm_size
    fx, fy, fz = g.finger_size
    finger_mass = 0.1 * g.mass
    out.append(_link("palm", g.mass - 2 * finger_mass,
                     [_shape("box", (0, 0, pz / 2), (0, 0, 0), (px, py, pz), dark)], (px, py, pz)))
    out.append(_joint(FT_JOINT, "fixed", "flange", "palm", (0, 0, 0), (0, 0, 0)))
    half = g.max_opening / 2
    for name, sign in (("finger_left", 1.0), ("finger_right", -1.0)):
        # the finger's inner face sits at y = sign * q (q = half the opening)
        box = _shape("box", (0, sign * fy / 2, pz + fz / 2), (0, 0, 0), (fx, fy, fz), metal)
        out.append(_link(name, finger_mass, [box], (fx, fy, fz)))
        out.append(_joint(f"{name}_joint", "prismatic", "palm", name, (0, 0, 0), (0, 0, 0),
                          (0, sign, 0), (g.min_opening / 2, half, 100.0, 0.2)))
    out.append(_link(TOOL_LINK, 0.001, []))
    out.append(_joint("tool_joint", "fixed", "palm", TOOL_LINK, (0, 0, g.flange_to_tool),
                      (0, 0, 0)))
    out.append("</robot>")
    return "\n".join(out) + "\n"


def write_urdf(path: str | Path, kb=None) -> Path:
    """Write the URDF to `path` and return the path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(urdf_text(kb), encoding="utf-8")
    return path


def base_pose(kb=None) -> tuple[np.ndarray, np.ndarray]:
    """Return (position, quaternion xyzw) at which to place the URDF's base_link in the world."""
    kb = kb or get_kb()
    bx, by, bz, yaw = kb.robot.base
    q = Rotation.from_euler("z", math.radians(yaw)).as_quat()
    return np.array([bx, by, bz]), q
