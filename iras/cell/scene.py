"""The simulated work cell (Sec. II): one PyBullet client with table, fixtures, PUMA 762, parts.

Each Cell owns its own physics client (never the global default one), so several may live in one
process. A second, kinematic "ghost" client holds copies of the same bodies for collision checks
of planned motions, so checking never disturbs the simulated world.

What the data is:
  Pose = NDArray   # 4x4 homogeneous transform, a_from_b
  Q    = NDArray   # (6,) arm joint vector, radians
"""

from __future__ import annotations

import contextlib
import hashlib
import os
import tempfile
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Self

import numpy as np
import pybullet as pb

from iras.cell import bodies, obstacles
from iras.geometry import urdf as robot_urdf
from iras.geometry.kinematics import Puma762
from iras.kb import Kb, get_kb

DT = 1.0 / 240.0
GEAR_FORCE = 200.0   # N: the finger coupling (10 kN let it drive one pad 5 mm into a part)
Hook = Callable[["Cell", str, object], None]     # (cell, event name, step or None)


def cache_dir() -> Path:
    """Return the folder for generated files (URDFs): $IRAS_CACHE when it can be written, else
    the temp dir (an unwritable cache folder costs a rewrite, never the run)."""
    env = os.environ.get("IRAS_CACHE")
    fallback = Path(tempfile.gettempdir()) / "iras-cache"
    for p in ([Path(env)] if env else []) + [fallback]:
        try:
            p.mkdir(parents=True, exist_ok=True)
            with tempfile.TemporaryFile(dir=p):
                return p
        except OSError:
            continue
    return fallback


def robot_urdf_path(kb: Kb) -> Path:
    """Write (once) the geometry module's URDF for this kb and return its path."""
    text = robot_urdf.urdf_text(kb)
    path = cache_dir() / f"puma762-{hashlib.sha1(text.encode()).hexdigest()[:12]}.urdf"
    if not path.exists():
        tmp = path.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_text(text, encoding="utf-8")
        tmp.replace(path)
    return path


@dataclass
class RobotIds:
    """Body and joint/link indices of the loaded arm."""
    body: int
    arm: list[int]
    fingers: list[int]
    ft_joint: int
    links: dict[str, int]
    tool: int = -1


@dataclass
class World:
    """The bodies of one client (the real one or the ghost)."""
    cid: int
    floor: int = -1
    table: int = -1
    robot: RobotIds | None = None
    fixtures: dict[str, int] = field(default_factory=dict)
    parts: dict[str, int] = field(default_factory=dict)


def load_robot(kb: Kb, cid: int) -> RobotIds:
    """Load the PUMA 762 + gripper URDF, couple the fingers and enable the wrist F/T sensor."""
    pos, quat = robot_urdf.base_pose(kb)
    body = pb.loadURDF(str(robot_urdf_path(kb)), list(pos), list(quat), useFixedBase=True,
                       flags=pb.URDF_USE_INERTIA_FROM_FILE, physicsClientId=cid)
    joints: dict[str, int] = {}
    links: dict[str, int] = {}
    for j in range(pb.getNumJoints(body, physicsClientId=cid)):
        info = pb.getJointInfo(body, j, physicsClientId=cid)
        joints[info[1].decode()] = j
        links[info[12].decode()] = j
    arm = [joints[n] for n in robot_urdf.JOINT_NAMES]
    fingers = [joints[n] for n in robot_urdf.FINGER_JOINTS]
    ids = RobotIds(body, arm, fingers, joints[robot_urdf.FT_JOINT], links,
                   links[robot_urdf.TOOL_LINK])
    for f in fingers:
        pb.changeDynamics(body, f, lateralFriction=kb.gripper.finger_friction,
                          physicsClientId=cid)
    for link in range(-1, pb.getNumJoints(body, physicsClientId=cid)):
        bodies.settle_dynamics(body, cid, link=link)
    return ids


def couple_fingers(ids: RobotIds, cid: int) -> None:
    """Couple the two prismatic fingers (NOTES-sim: uncoupled fingers slide as a pair)."""
    c = pb.createConstraint(ids.body, ids.fingers[0], ids.body, ids.fingers[1], pb.JOINT_GEAR,
                            [0, 1, 0], [0, 0, 0], [0, 0, 0], physicsClientId=cid)
    pb.changeConstraint(c, gearRatio=-1, maxForce=GEAR_FORCE, erp=0.2, physicsClientId=cid)
    pb.enableJointForceTorqueSensor(ids.body, ids.ft_joint, True, physicsClientId=cid)


def scene_parts(kb: Kb, scene: str = "cell") -> list[str]:
    """Return the parts the scene description scenes/<scene>.toml names (default: all kb parts)."""
    import tomllib
    path = Path(__file__).resolve().parents[2] / "scenes" / f"{scene}.toml"
    if not path.exists():
        return sorted(kb.parts)
    names = tomllib.loads(path.read_text(encoding="utf-8")).get("scene", {}).get("parts")
    if names is None:
        return sorted(kb.parts)
    unknown = [n for n in names if n not in kb.parts]
    if unknown:
        raise ValueError(f"{path}: unknown part(s) {', '.join(unknown)} (kb has "
                         f"{', '.join(sorted(kb.parts))})")
    return sorted(names)


def build_world(kb: Kb, cid: int, robot: bool = True,
                parts: tuple[str, ...] | None = None) -> World:
    """Reset client `cid` and build every body of the cell in it (`parts`: these kb parts
    instead of the scene description's)."""
    pb.resetSimulation(physicsClientId=cid)
    pb.setGravity(0, 0, -9.81, physicsClientId=cid)
    pb.setTimeStep(DT, physicsClientId=cid)
    w = World(cid)
    w.floor = bodies.make_floor(cid)
    w.table = bodies.make_table(kb, cid)
    w.fixtures = {name: bodies.make_fixture(kb, name, cid) for name in sorted(kb.fixtures)}
    if robot:
        w.robot = load_robot(kb, cid)
    for i, name in enumerate(sorted(parts) if parts is not None else scene_parts(kb)):
        w.parts[name] = bodies.make_part(kb, name, cid, position=(-2.0 - i, 2.0, 0.1))
    return w


class Cell:
    """The simulated cell. Actuators in motion.py, sensors in sensors.py, throws in throw.py."""

    def __init__(self, kb: Kb | None = None, gui: bool = False, robot: bool = True,
                 parts: tuple[str, ...] | None = None):
        self.kb = kb or get_kb()
        self.part_names = tuple(parts) if parts is not None else None   # None: the scene's
        self.kin = Puma762(self.kb)
        self.gui = gui
        self.has_robot = robot
        self.cid = pb.connect(pb.GUI if gui else pb.DIRECT)
        self.ghost_cid = pb.connect(pb.DIRECT)
        self.hooks: list[Hook] = []
        self.extra_obstacles: tuple = ()      # seeded random obstacles (iras.cell.obstacles)
        self.ghost = build_world(self.kb, self.ghost_cid, robot, self.part_names)
        pb.setGravity(0, 0, 0, physicsClientId=self.ghost_cid)
        self.reset()

    # construction ------------------------------------------------------------------------------
    def reset(self) -> None:
        """Rebuild the whole scene (bit-for-bit reproducible) with the arm at home."""
        self.world = build_world(self.kb, self.cid, self.has_robot, self.part_names)
        self.world_obstacles = obstacles.build(self, self.extra_obstacles)
        self.obstacle_contacts: dict = {}     # (link or part, obstacle) -> obstacles.Contact
        self.t = 0.0
        self.steps = 0
        self.grip = None
        self.debris: list[int] = []
        if self.world.robot is not None:
            couple_fingers(self.world.robot, self.cid)
            from iras.cell import motion
            motion.teleport(self, motion.home_q(self), opening=self.kb.gripper.max_opening)
        self.place_default()

    def place_default(self) -> None:
        """Rest every part on the table in the throw region (flat, unrotated)."""
        rx, ry = self.kb.table.regions["throw_x"], self.kb.table.regions["throw_y"]
        names = sorted(self.world.parts)
        for i, name in enumerate(names):
            y = ry[0] + (i + 0.5) * (ry[1] - ry[0]) / len(names)
            T = np.eye(4)
            T[:3, 3] = [(rx[0] + rx[1]) / 2, y,
                        self.kb.table.height + self.kb.part(name).extents[2]]
            if self.kb.part(name).shape == "cylinder":   # lying on its side
                T[:3, :3] = [[1, 0, 0], [0, 0, -1], [0, 1, 0]]
                T[2, 3] = self.kb.table.height + self.kb.part(name).radius
            self.place(name, T)

    def place(self, part: str, world_from_object: np.ndarray) -> None:
        """Teleport a part to a pose with zero velocity (scene set-up and tests only)."""
        from iras.geometry.transforms import to_quat
        body = self.world.parts[part]
        pb.resetBasePositionAndOrientation(body, list(world_from_object[:3, 3]),
                                           list(to_quat(world_from_object)),
                                           physicsClientId=self.cid)
        pb.resetBaseVelocity(body, [0, 0, 0], [0, 0, 0], physicsClientId=self.cid)

    def close(self) -> None:
        """Disconnect both clients."""
        for c in (self.cid, self.ghost_cid):
            with contextlib.suppress(Exception):
                pb.disconnect(physicsClientId=c)

    def __enter__(self) -> Self:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # simulation --------------------------------------------------------------------------------
    def step(self, n: int = 1) -> None:
        """Advance the simulation n steps of DT."""
        for i in range(n):
            pb.stepSimulation(physicsClientId=self.cid)
            if self.world_obstacles:
                obstacles.log_contacts(self, self.t + (i + 1) * DT)
        self.steps += n
        self.t += n * DT

    def set_obstacles(self, extra: tuple) -> None:
        """Add seeded obstacles (iras.cell.obstacles.random_obstacles) and rebuild the scene."""
        self.extra_obstacles = tuple(extra)
        self.reset()

    def event(self, name: str, step: object = None) -> None:
        """Announce an execution event to the hooks (fault injection, pictures)."""
        for hook in list(self.hooks):
            hook(self, name, step)

    @property
    def parts(self) -> dict[str, int]:
        return self.world.parts

    @property
    def robot(self) -> RobotIds:
        if self.world.robot is None:
            raise RuntimeError("this Cell was built without the robot")
        return self.world.robot

    # high-level entry points -------------------------------------------------------------------
    def throw(self, seed: int, touching: bool = False):
        """Throw the parts (seeded) and let them settle; see iras.cell.throw."""
        from iras.cell import throw as throw_mod
        return throw_mod.throw(self, seed, touching=touching)
