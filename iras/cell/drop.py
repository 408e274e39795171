"""Drop a part in the simulated cell and see which face it comes to rest on (`iras kb build`).

Two checks of a derived stable class, on the part alone on the table (no arm, no other part):
  tilted release = the part put on the class's face, tipped by `tilt_deg` about each of four
                   horizontal axes, released at rest: a stable class comes back to its face
  random drops   = released from a seeded random orientation a few centimetres up: every face
                   it ends on should be a predicted class
This is the build's check of its own derivation (it reads the simulator's true poses: never
on the perception or planning path).
"""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass, field

import numpy as np
import pybullet as pb

from iras.cell.throw import settle
from iras.cell.truth import true_pose
from iras.geometry.transforms import rot3

FACE_TOL_DEG = 10.0         # a face is down when its normal is within this of -z
SETTLE_CAP = 1200           # steps (5 s)


@dataclass(frozen=True)
class DropReport:
    part: str
    tilt_deg: float
    tilted: dict[str, tuple[str, ...]]          # face -> the face each tilted release ended on
    random: dict[str, int] = field(default_factory=dict)   # face ended on -> count

    def returns(self, face: str) -> bool:
        """Return True when every tilted release from `face` came back to it."""
        return all(f == face for f in self.tilted.get(face, ("",)))


def face_down(part, world_from_object: np.ndarray) -> str:
    """Return the kb face pointing down (within FACE_TOL_DEG; a cylinder's curved side when
    its axis is level), or "" when none is."""
    R = np.asarray(world_from_object)[:3, :3]
    best, best_ang = "", FACE_TOL_DEG
    for name, f in part.faces.items():
        n = np.array(f.normal)
        if not n.any():
            ang = abs(math.degrees(math.asin(max(-1.0, min(1.0, (R @ [0, 0, 1.0])[2])))))
        else:
            ang = math.degrees(math.acos(max(-1.0, min(1.0, -(R @ n)[2]))))
        if ang <= best_ang:
            best, best_ang = name, ang
    return best


def resting_rotation(part, face: str) -> np.ndarray:
    """Return a rotation putting `face` on the table (a curved side: the axis along world x)."""
    n = np.array(part.faces[face].normal)
    if not n.any():
        return rot3("y", math.pi / 2)
    axis = np.cross(n, [0, 0, -1.0])
    s, c = float(np.linalg.norm(axis)), float(-n[2])
    if s < 1e-12:
        return np.eye(3) if c > 0 else rot3("x", math.pi)
    return rot3(axis / s, math.atan2(s, c))


def _release(cell, name: str, R: np.ndarray, x: float, y: float, lift: float) -> str:
    """Put the part at rotation R with its lowest point `lift` above the table; let it settle."""
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = (x, y, cell.kb.table.height + 0.3)
    cell.place(name, T)
    lo, _ = pb.getAABB(cell.parts[name], physicsClientId=cell.cid)
    T[2, 3] -= lo[2] - (cell.kb.table.height + lift)
    cell.place(name, T)
    if settle(cell, SETTLE_CAP) is None:
        return "still moving"           # a cylinder rolling away after SETTLE_CAP steps
    P = true_pose(cell, name)
    if P[2, 3] < cell.kb.table.height:
        return "off the table"
    return face_down(cell.kb.part(name), P) or "no face down"


def drop_check(kb, name: str, faces: list[str], tilt_deg: float = 8.0, random_drops: int = 0,
               seed: int = 0) -> DropReport:
    """Release part `name` from each face tilted by tilt_deg four ways, and `random_drops`
    times from random orientations; return where it came to rest (a face, or "still moving",
    "off the table", "no face down")."""
    from iras.cell.scene import Cell
    part = kb.part(name)
    rx, ry = kb.table.regions["throw_x"], kb.table.regions["throw_y"]
    x, y = sum(rx) / 2, sum(ry) / 2
    tilted: dict[str, tuple[str, ...]] = {}
    rng = np.random.default_rng(seed)
    with Cell(kb, robot=False, parts=(name,)) as cell:
        for face in faces:
            R0 = resting_rotation(part, face)
            ends = []
            for axis in ("x", "y"):
                for sign in (1, -1):
                    R = rot3(axis, sign * math.radians(tilt_deg)) @ R0
                    ends.append(_release(cell, name, R, x, y, 0.0005))
            tilted[face] = tuple(ends)
        counts: Counter = Counter()
        for _ in range(random_drops):
            q = rng.normal(size=4)
            q /= np.linalg.norm(q)
            R = np.array(pb.getMatrixFromQuaternion(list(q))).reshape(3, 3)
            counts[_release(cell, name, R, x, y, 0.03)] += 1
    return DropReport(name, tilt_deg, tilted, dict(sorted(counts.items())))


@dataclass(frozen=True)
class GraspClose:
    grasp: str
    placement: str
    expected: float             # the grasp's width (m)
    measured: float | None      # the fingers' opening once closed on the part (None: no IK)
    reason: str = ""


def grasp_close_check(kb, name: str, trials: list[tuple[str, np.ndarray, object]]
                      ) -> list[GraspClose]:
    """Close the gripper on part `name` for each (placement, world_from_object, grasp): the
    part is put at the pose, the open hand teleported to the grasp, the fingers closed."""
    from iras.cell import motion
    from iras.cell.scene import Cell
    from iras.geometry.grasps import world_from_tool
    out = []
    with Cell(kb, robot=True, parts=(name,)) as cell:
        home = motion.home_q(cell)
        for k, (vname, T, g) in enumerate(trials):
            if k:
                cell.reset()    # each trial from the same start (no grip, fingers, contacts left)
            sols = cell.kin.ik(world_from_tool(g, T))
            if not sols:
                out.append(GraspClose(g.name, vname, g.width, None, "no IK solution"))
                continue
            q = min(sols, key=lambda s: float(np.abs(np.asarray(s) - home).sum()))
            motion.teleport(cell, np.asarray(q), opening=kb.gripper.max_opening)
            cell.place(name, T)
            width = motion.gripper(cell, kb.gripper.min_opening)
            out.append(GraspClose(g.name, vname, g.width, float(width)))
    return out
