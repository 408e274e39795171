"""The arm's collision geometry, read from the generated URDF (iras.geometry.urdf).

The chain of joints is evaluated with its URDF origins (so it cannot disagree with the body the
cell loads); each link's collision elements become python-fcl shapes.

What the data is:
  Q     = NDArray   # (6,) arm joint vector, radians
  Frames = dict[str, NDArray]   # link name -> 4x4 world_from_link
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass

import fcl
import numpy as np
from scipy.spatial.transform import Rotation

from iras.geometry.urdf import FINGER_JOINTS, JOINT_NAMES, base_pose, urdf_text


@dataclass(frozen=True)
class Joint:
    """One URDF joint: parent -> child at `origin`, moving along/about `axis` (or fixed)."""
    name: str
    kind: str
    parent: str
    child: str
    origin: np.ndarray
    axis: np.ndarray


@dataclass(frozen=True)
class LinkShape:
    """A collision element of a link: an fcl geometry at link_from_shape."""
    link: str
    link_from_shape: np.ndarray
    geom: object
    kind: str                  # "box" | "cylinder"
    dims: tuple[float, ...]    # box size or (radius, length)


def _origin(el) -> np.ndarray:
    T = np.eye(4)
    if el is None:
        return T
    xyz = [float(v) for v in el.get("xyz", "0 0 0").split()]
    rpy = [float(v) for v in el.get("rpy", "0 0 0").split()]
    T[:3, :3] = Rotation.from_euler("xyz", rpy).as_matrix()
    T[:3, 3] = xyz
    return T


def _rot_z(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    T = np.eye(4)
    T[:2, :2] = [[c, -s], [s, c]]
    return T


class RobotModel:
    """The arm and gripper as a kinematic tree of collision shapes (from URDF text)."""

    def __init__(self, text: str | None = None, kb=None):
        root = ET.fromstring(text or urdf_text(kb))
        self.joints: list[Joint] = []
        for j in root.findall("joint"):
            ax = j.find("axis")
            axis = np.array([float(v) for v in ax.get("xyz").split()]) if ax is not None \
                else np.zeros(3)
            self.joints.append(Joint(j.get("name"), j.get("type"), j.find("parent").get("link"),
                                     j.find("child").get("link"), _origin(j.find("origin")),
                                     axis))
        self.shapes: list[LinkShape] = []
        for link in root.findall("link"):
            for c in link.findall("collision"):
                g = c.find("geometry")
                box, cyl = g.find("box"), g.find("cylinder")
                if box is not None:
                    size = tuple(float(v) for v in box.get("size").split())
                    geom, kind, dims = fcl.Box(*size), "box", size
                else:
                    r, length = float(cyl.get("radius")), float(cyl.get("length"))
                    geom, kind, dims = fcl.Cylinder(r, length), "cylinder", (r, length)
                self.shapes.append(LinkShape(link.get("name"), _origin(c.find("origin")),
                                             geom, kind, dims))
        children = {j.child for j in self.joints}
        self.root = next(j.parent for j in self.joints if j.parent not in children)
        p, q = base_pose(kb)
        self.world_from_root = np.eye(4)
        self.world_from_root[:3, :3] = Rotation.from_quat(q).as_matrix()
        self.world_from_root[:3, 3] = p
        self._order = self._topological()
        self.link_names = [self.root] + [j.child for j in self._order]
        index = {n: i for i, n in enumerate(self.link_names)}
        # (parent index, origin, kind, axis, the joint's slot in (q..., finger half-opening))
        slot = {n: i for i, n in enumerate(JOINT_NAMES)}
        slot.update({f: 6 for f in FINGER_JOINTS})
        self._chain = [(index[j.parent], j.origin, j.kind, j.axis, slot.get(j.name, -1))
                       for j in self._order]
        self.shape_link = np.array([index[s.link] for s in self.shapes])
        self.shape_local = np.array([s.link_from_shape for s in self.shapes])
        self.shape_radius = np.array([float(np.linalg.norm(s.dims)) / 2 if s.kind == "box"
                                      else float(np.hypot(s.dims[0], s.dims[1] / 2))
                                      for s in self.shapes])
        self.tool_index = index["tool"]

    def _topological(self) -> list[Joint]:
        out, known, todo = [], {self.root}, list(self.joints)
        while todo:
            ready = [j for j in todo if j.parent in known]
            if not ready:
                raise ValueError("URDF joints do not form a tree from the root link")
            for j in ready:
                out.append(j)
                known.add(j.child)
                todo.remove(j)
        return out

    def frame_array(self, q: np.ndarray, opening: float = 0.0) -> np.ndarray:
        """Return world_from_link of every link (in `link_names` order), (L, 4, 4)."""
        v = [float(x) for x in q] + [opening / 2]
        out = [self.world_from_root]
        for parent, origin, kind, axis, k in self._chain:
            T = out[parent].dot(origin)
            if kind == "revolute":
                a = v[k] if axis[2] >= 0 else -v[k]
                c, s = math.cos(a), math.sin(a)
                x, y = T[:3, 0].copy(), T[:3, 1].copy()
                T[:3, 0] = x * c + y * s
                T[:3, 1] = y * c - x * s
            elif kind == "prismatic":
                T[:3, 3] += T[:3, :3].dot(axis * v[k])
            out.append(T)
        return np.array(out)

    def frame_array_many(self, Q: np.ndarray, opening: float = 0.0) -> np.ndarray:
        """Return world_from_link of every link for N joint vectors, (N, L, 4, 4)."""
        Q = np.asarray(Q, dtype=float).reshape(-1, 6)
        n = len(Q)
        V = np.hstack([Q, np.full((n, 1), opening / 2)])
        out = [np.broadcast_to(self.world_from_root, (n, 4, 4))]
        for parent, origin, kind, axis, k in self._chain:
            T = out[parent] @ origin
            if kind == "revolute":
                a = V[:, k] if axis[2] >= 0 else -V[:, k]
                c, s = np.cos(a)[:, None], np.sin(a)[:, None]
                x, y = T[:, :3, 0].copy(), T[:, :3, 1].copy()
                T[:, :3, 0] = x * c + y * s
                T[:, :3, 1] = y * c - x * s
            elif kind == "prismatic":
                T[:, :3, 3] += np.einsum("nij,nj->ni", T[:, :3, :3], axis[None] * V[:, k:k + 1])
            out.append(T)
        return np.stack(out, axis=1)

    def shape_poses_many(self, Q: np.ndarray, opening: float = 0.0
                         ) -> tuple[np.ndarray, np.ndarray]:
        """Return (world_from_shape (N, S, 4, 4), world_from_tool (N, 4, 4)) for N vectors."""
        F = self.frame_array_many(Q, opening)
        return F[:, self.shape_link] @ self.shape_local[None], F[:, self.tool_index]

    def shape_poses(self, q: np.ndarray, opening: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
        """Return (world_from_shape of every collision shape (S, 4, 4), world_from_tool)."""
        F = self.frame_array(q, opening)
        return F[self.shape_link] @ self.shape_local, F[self.tool_index]

    def frames(self, q: np.ndarray, opening: float = 0.0) -> dict[str, np.ndarray]:
        """Return world_from_link of every link at arm joints q and finger `opening`."""
        values = dict(zip(JOINT_NAMES, np.asarray(q, dtype=float)))
        for f in FINGER_JOINTS:
            values[f] = opening / 2
        out = {self.root: self.world_from_root}
        for j in self._order:
            T = out[j.parent] @ j.origin
            if j.kind == "revolute":
                T = T @ _rot_z(values.get(j.name, 0.0) * float(np.sign(j.axis[2]) or 1.0))
            elif j.kind == "prismatic":
                T = T.copy()
                T[:3, 3] += T[:3, :3] @ (j.axis * values.get(j.name, 0.0))
            out[j.child] = T
        return out
