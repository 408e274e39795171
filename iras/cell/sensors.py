"""The sensors perception and monitoring may use: gripper width, wrist F/T, camera images.

Nothing here returns a part pose, depth or segmentation (those live in truth.py, for scoring).
Camera frames follow the OpenCV convention: x right, y down, z along the optical axis.
Pixel model: TinyRenderer samples pixel (col c, row r) at image point (c, r + 1) (NOTES-sim), so
`CameraSpec.K` maps a camera-frame point to (col, row) pixel INDICES with cx = W/2, cy = H/2 - 1.

What the data is:
  Image = NDArray   # (H, W, 3) uint8 RGB
  Pose  = NDArray   # 4x4 world_from_camera
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pybullet as pb

from iras.cell import noise
from iras.geometry.transforms import from_quat


@dataclass(frozen=True)
class CameraSpec:
    """A camera's model: resolution, vertical field of view, clipping, pose and intrinsics."""
    name: str
    width: int
    height: int
    fov_deg: float            # vertical field of view
    near: float
    far: float
    world_from_camera: np.ndarray
    K: np.ndarray             # 3x3: camera point -> pixel indices (see the module docstring)


def arm_q(cell) -> np.ndarray:
    """Return the arm's joint encoders (as the controller reads them: exact; the sensing
    levels add their error where a measurement is made, iras.cell.noise)."""
    r = cell.robot
    return np.array([s[0] for s in pb.getJointStates(r.body, r.arm, physicsClientId=cell.cid)])


def arm_qd(cell) -> np.ndarray:
    """Return the arm's joint speeds."""
    r = cell.robot
    return np.array([s[1] for s in pb.getJointStates(r.body, r.arm, physicsClientId=cell.cid)])


def gripper_width(cell) -> float:
    """Return the gripper opening from the finger joint encoders, metres."""
    r = cell.robot
    w = float(sum(pb.getJointState(r.body, f, physicsClientId=cell.cid)[0] for f in r.fingers))
    n = noise.of(cell)
    return w if n is None else n.width(w)


def jaw_opening(cell, fixture: str) -> float:
    """Return a fixture's opening (fixed to moving jaw) from the jaw's encoder, metres."""
    travel = pb.getJointState(cell.world.fixtures[fixture], 0, physicsClientId=cell.cid)[0]
    return float(cell.kb.fixture(fixture).max_opening - travel)


def wrist_wrench(cell) -> np.ndarray:
    """Return the wrist F/T reading (Fx, Fy, Fz, Mx, My, Mz) in the flange (sensor) frame."""
    r = cell.robot
    w = np.array(pb.getJointState(r.body, r.ft_joint, physicsClientId=cell.cid)[2], dtype=float)
    n = noise.of(cell)
    return w if n is None else n.wrench(w)


def wrist_force_world(cell) -> np.ndarray:
    """Return the force the gripper exerts on the flange, in world axes (rotated by our FK)."""
    R = cell.kin.fk_flange(arm_q(cell))[:3, :3]
    return R @ wrist_wrench(cell)[:3]


def _intrinsics(width: int, height: int, fov_deg: float) -> np.ndarray:
    f = (height / 2) / math.tan(math.radians(fov_deg) / 2)
    return np.array([[f, 0, width / 2], [0, f, height / 2 - 1], [0, 0, 1.0]])


def _look_at(eye, target, up) -> np.ndarray:
    """Return world_from_camera (OpenCV axes) for a camera at eye looking at target."""
    eye, target, up = (np.asarray(v, dtype=float) for v in (eye, target, up))
    z = target - eye
    z /= np.linalg.norm(z)
    x = np.cross(z, up)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    T = np.eye(4)
    T[:3, 0], T[:3, 1], T[:3, 2], T[:3, 3] = x, y, z, eye
    return T


def tool_from_camera(cell) -> np.ndarray:
    """Return the gripper camera's mount: the kb offset in the tool frame, axes = tool axes."""
    T = np.eye(4)
    T[:3, 3] = cell.kb.cameras["gripper"].params["offset"]
    return T


def camera_spec(cell, name: str) -> CameraSpec:
    """Return the model of camera `name`; the gripper camera's pose comes from the encoders."""
    cams = cell.kb.cameras
    if name not in cams:
        raise KeyError(f"unknown camera '{name}' (known: {', '.join(sorted(cams))})")
    p = cams[name].params
    w, h, fov = int(p["width"]), int(p["height"]), float(p["fov_deg"])
    if name == "gripper":
        n = noise.of(cell)
        q = arm_q(cell) if n is None else n.encoders(arm_q(cell))    # the encoders' reading
        T = cell.kin.fk(q) @ tool_from_camera(cell)
    else:
        T = _look_at(p["position"], p["target"], p["up"])
    return CameraSpec(name, w, h, fov, float(p["near"]), float(p["far"]), T,
                      _intrinsics(w, h, fov))


def _actual_gripper_camera(cell) -> np.ndarray:
    """Return world_from_camera where the tool link really is (for rendering only)."""
    r = cell.robot
    st = pb.getLinkState(r.body, r.tool, computeForwardKinematics=True, physicsClientId=cell.cid)
    return from_quat(st[5], st[4]) @ tool_from_camera(cell)


def render(cell, spec: CameraSpec, world_from_camera: np.ndarray, flags: int | None = None):
    """Render with TinyRenderer from a pose; return pybullet's (w, h, rgb, depth, seg)."""
    T = world_from_camera
    eye = T[:3, 3]
    view = pb.computeViewMatrix(list(eye), list(eye + T[:3, 2]), list(-T[:3, 1]),
                                physicsClientId=cell.cid)
    proj = pb.computeProjectionMatrixFOV(spec.fov_deg, spec.width / spec.height, spec.near,
                                         spec.far, physicsClientId=cell.cid)
    light = cell.kb.light.get("direction", [0.3, 0.2, 1.0])
    if noise.of(cell) is not None:
        light = noise.of(cell).light_direction(light)
    kw = {} if flags is None else {"flags": flags}
    return pb.getCameraImage(spec.width, spec.height, view, proj, lightDirection=list(light),
                             shadow=0, renderer=pb.ER_TINY_RENDERER, physicsClientId=cell.cid,
                             **kw)


def _rgb(out) -> np.ndarray:
    w, h, rgba = out[0], out[1], out[2]
    return np.asarray(rgba, dtype=np.uint8).reshape(h, w, 4)[:, :, :3].copy()


def _camera_image(cell, spec: CameraSpec, world_from_camera: np.ndarray) -> np.ndarray:
    """Render from a pose; with sensor errors, from where the camera really is, as it sees."""
    n = noise.of(cell)
    if n is None:
        return _rgb(render(cell, spec, world_from_camera, pb.ER_NO_SEGMENTATION_MASK))
    T = n.render_pose(spec.name, world_from_camera)
    return n.image(_rgb(render(cell, spec, T, pb.ER_NO_SEGMENTATION_MASK)), spec.K)


def overhead_image(cell) -> np.ndarray:
    """Return the overhead camera's RGB image (H, W, 3) uint8."""
    spec = camera_spec(cell, "overhead")
    return _camera_image(cell, spec, spec.world_from_camera)


def gripper_image(cell) -> np.ndarray:
    """Return the gripper camera's RGB image from where the arm actually is."""
    spec = camera_spec(cell, "gripper")
    return _camera_image(cell, spec, _actual_gripper_camera(cell))
