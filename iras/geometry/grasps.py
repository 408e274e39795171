"""The quantised parallel-jaw grasp set of each part (Sec. VIII), from the kb [grasping] tables.

What the data is:
  Grasp.object_from_tool = NDArray  # 4x4: the tool frame in the part frame while grasping;
                                    # tool z = approach (into the part), tool y = closing axis
  Grasp.contact          = NDArray  # the grasp centre (tool origin) in the part frame

Gripper geometry (kb gripper): the palm is a box in front of the flange; the fingers stick out of
it by finger_size[2] along tool z; the tool frame sits flange_to_tool from the flange, so the
fingertips are `tip_ahead` in front of the tool origin and the palm face `palm_behind` behind it.
A grasp is named <part>_g<k>, numbered in generation order (deterministic).

Symmetric parts: the block's C2 about z maps the grasp set onto itself (the gripper is symmetric
under a half turn about its approach axis). A cylinder's roll about its axis cannot be sensed, so
`world_from_tool` first turns a peg pose about its own axis to the canonical roll (+x as close
to world up as possible), which makes side grasp "axis 90, side+" a top-down grasp.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from iras.errors import IrasError
from iras.geometry.kbcache import get_kb
from iras.geometry.transforms import pose, rot3


class GraspError(IrasError):
    """An unknown grasp or part."""


@dataclass(frozen=True)
class Grasp:
    """One quantised grasp of a part."""
    name: str
    part: str
    object_from_tool: np.ndarray
    width: float                    # the part's width between the contacts
    faces: tuple[str, str]          # the contact features (faces, or ('side', 'side'))
    contact: np.ndarray             # the tool origin in the part frame
    kind: str                       # "pair" (block faces) | "side" | "end_top" | "end_bottom"
    tip_depth: float

    @property
    def approach(self) -> np.ndarray:
        """Return the approach direction (tool z) in the part frame."""
        return self.object_from_tool[:3, 2]

    def __hash__(self) -> int:
        return hash(self.name)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Grasp) and other.name == self.name


@dataclass(frozen=True)
class GripperGeometry:
    """Derived gripper dimensions in the tool frame (metres)."""
    tip_ahead: float        # fingertips' tool z
    palm_behind: float      # palm front face's tool z is -palm_behind
    finger: tuple[float, float, float]
    palm: tuple[float, float, float]
    max_opening: float


def gripper_geometry(kb=None) -> GripperGeometry:
    """Return the gripper dimensions in the tool frame."""
    if kb is None:
        return _gripper_geometry_default()
    return _gripper_geometry(kb)


@lru_cache(maxsize=1)
def _gripper_geometry_default() -> GripperGeometry:
    return _gripper_geometry(get_kb())


def _gripper_geometry(kb) -> GripperGeometry:
    g = kb.gripper
    palm_z = g.palm_size[2]
    tip = palm_z + g.finger_size[2] - g.flange_to_tool
    return GripperGeometry(tip, g.flange_to_tool - palm_z, g.finger_size, g.palm_size,
                           g.max_opening)


def _frame(y: np.ndarray, z: np.ndarray) -> np.ndarray:
    x = np.cross(y, z)
    return np.column_stack([x, y, z])


def _box_grasps(kb, part) -> tuple[list[dict], list[tuple[tuple[str, str], str]]]:
    gg = gripper_geometry(kb)
    cfg = part.grasping
    ext = np.array(part.extents)
    out, excluded = [], []
    hole_m = float(cfg.get("hole_margin", 0.002))
    margin = float(cfg.get("face_margin", 0.002))
    # the faces holes open on (the +z face; the -z face too for a through hole)
    holed = {h.face for h in part.holes} | {f.name for f in part.faces.values()
                                            if f.normal == (0.0, 0.0, -1.0)
                                            and any(h.through for h in part.holes)}
    for fa, fb in cfg["face_pairs"]:
        A, B = part.faces[fa], part.faces[fb]
        n = np.array(A.normal)
        width = A.offset + B.offset
        if width > gg.max_opening - 1e-9:
            excluded.append(((fa, fb), (f"width {width * 1000:.0f} mm exceeds the gripper's "
                                       f"{gg.max_opening * 1000:.0f} mm opening")))
            continue
        ref = next(v for v in (np.array([0, 0, -1.0]), np.array([-1.0, 0, 0]))
                   if abs(v @ n) < 0.5)
        for ang in cfg["approach_angles_deg"]:
            d = rot3(n, math.radians(ang)) @ ref
            d = np.round(d, 12)
            R = _frame(n, d)
            entry = float(np.abs(d) @ ext)          # centre-to-entry-face distance along d
            for depth in cfg["tip_depths"]:
                along = depth - gg.tip_ahead - entry  # tool origin's coordinate along d
                for w in cfg["offsets"]:
                    p = along * d + w * R[:, 0]
                    # the pad centre (tool origin projected on the face) must lie on the face
                    lat = np.abs(p - (p @ n) * n)
                    span = ext - margin
                    if np.any(lat > span + 1e-12):
                        continue
                    # the pad footprint (x: +-finger_w/2; z: tip - finger_len .. tip) on a
                    # holed face must not bridge any hole
                    if holed & {fa, fb} and any(_pad_hits_hole(p, R, gg, h, hole_m)
                                                for h in part.holes):
                        continue
                    out.append({"R": R, "p": p, "width": width, "faces": (fa, fb), "kind": "pair",
                                    "tip_depth": depth})
    return out, excluded


def _pad_hits_hole(p: np.ndarray, R: np.ndarray, gg: GripperGeometry, hole, margin: float) -> bool:
    """Return True when the pad rectangle, projected on the z = const face, overlaps the hole's
    disc grown by `margin`."""
    # sample the pad rectangle densely in the tool x/z directions (exact enough at 0.5 mm)
    xs = np.linspace(-gg.finger[0] / 2, gg.finger[0] / 2, 21)
    zs = np.linspace(gg.tip_ahead - gg.finger[2], gg.tip_ahead, 101)
    X, Z = np.meshgrid(xs, zs)
    pts = p[None, :] + X.reshape(-1, 1) * R[:, 0] + Z.reshape(-1, 1) * R[:, 2]
    r = hole.radius + margin
    return bool(np.any(np.hypot(pts[:, 0] - hole.x, pts[:, 1] - hole.y) < r))


def _cylinder_grasps(kb, part) -> list[dict]:
    gg = gripper_geometry(kb)
    cfg = part.grasping
    r, half = part.radius, part.length / 2
    out = []
    for ap in cfg["approaches"]:
        for ang in cfg["axis_angles_deg"]:
            a = math.radians(ang)
            y = np.round(np.array([math.cos(a), math.sin(a), 0.0]), 12)
            if ap in ("side+", "side-"):
                d = np.cross([0, 0, 1.0], y) * (1 if ap == "side+" else -1)
                R = _frame(y, d)
                for depth in cfg["side_tip_depths"]:
                    along = depth - gg.tip_ahead - r
                    for h in cfg["heights"]:
                        # tool x = y x d is +-z: put the pad centre at height h
                        p = along * d + np.array([0, 0, h])
                        out.append({"R": R, "p": p, "width": 2 * r, "faces": ("side", "side"),
                                        "kind": "side", "tip_depth": depth})
            elif ap in ("end_top", "end_bottom"):
                d = np.array([0, 0, -1.0 if ap == "end_top" else 1.0])
                R = _frame(y, d)
                for depth in cfg["end_tip_depths"]:
                    p = (depth - gg.tip_ahead - half) * d
                    out.append({"R": R, "p": p, "width": 2 * r, "faces": ("side", "side"), "kind": ap,
                                    "tip_depth": depth})
            else:
                raise GraspError(f"{part.name}: unknown cylinder approach '{ap}'")
    return out


@lru_cache(maxsize=16)
def _grasps_cached(digest: str, part_name: str):
    kb = get_kb()
    part = kb.part(part_name)
    if part.solid == "box":
        raw, excluded = _box_grasps(kb, part)
    elif part.solid == "cylinder":
        raw, excluded = _cylinder_grasps(kb, part), []
    else:  # pragma: no cover - the loader rejects other shapes
        raise GraspError(f"no grasp generator for shape '{part.shape}'")
    out = []
    for k, g in enumerate(raw, 1):
        T = pose(g["R"], g["p"])
        T.flags.writeable = False
        c = g["p"].copy()
        c.flags.writeable = False
        out.append(Grasp(f"{part_name}_g{k}", part_name, T, g["width"], g["faces"], c,
                         g["kind"], g["tip_depth"]))
    return tuple(out), tuple(excluded)


def grasps(part: str) -> tuple[Grasp, ...]:
    """Return the quantised grasp set of `part`."""
    return _grasps_cached(get_kb().digest, part)[0]


def excluded_features(part: str) -> tuple[tuple[tuple[str, str], str], ...]:
    """Return the grasp features left out of the set, each with its reason."""
    return _grasps_cached(get_kb().digest, part)[1]


def grasp(name: str) -> Grasp:
    """Return the grasp called `name` (<part>_g<k>, e.g. the third grasp of a part)."""
    part = name.rsplit("_g", 1)[0]
    try:
        get_kb().part(part)
    except IrasError:
        raise GraspError(f"unknown grasp '{name}'") from None
    for g in grasps(part):
        if g.name == name:
            return g
    raise GraspError(f"unknown grasp '{name}' ({part} has {len(grasps(part))} grasps)")


def canonical_pose(part: str, world_from_object: np.ndarray) -> np.ndarray:
    """Return the pose of the same physical part with its symmetry resolved canonically.

    Cylinders: turned about their own axis so +x points as far up as possible (or, when the axis
    is vertical, along world +x). Other parts are returned unchanged.
    """
    P = np.asarray(world_from_object, dtype=float)
    if _symmetry(part) != "cylinder":
        return P
    z = P[:3, 2]
    up = np.array([0.0, 0, 1])
    target = up - (up @ z) * z
    if np.linalg.norm(target) < 1e-6:
        ex = np.array([1.0, 0, 0])
        target = ex - (ex @ z) * z
    target /= np.linalg.norm(target)
    x = P[:3, 0]
    gamma = math.atan2(np.cross(x, target) @ z, x @ target)
    out = P.copy()
    out[:3, :3] = P[:3, :3] @ rot3("z", gamma)
    return out


@lru_cache(maxsize=16)
def _symmetry(part: str) -> str:
    return get_kb().part(part).symmetry


def world_from_tool(g: Grasp, world_from_object: np.ndarray) -> np.ndarray:
    """Return the tool pose for grasp `g` of the part at world_from_object (symmetry resolved)."""
    return canonical_pose(g.part, world_from_object) @ g.object_from_tool


@lru_cache(maxsize=16)
def _classes_cached(digest: str, part: str) -> dict[str, str]:
    from iras.geometry.placements import symmetry_rotations
    gs = grasps(part)
    T = np.array([g.object_from_tool for g in gs])               # (n, 4, 4)
    flip = np.diag([-1.0, -1.0, 1.0, 1.0])                      # the gripper's half turn
    rep: dict[str, str] = {}
    for i, g in enumerate(gs):
        if g.name in rep:
            continue
        rep[g.name] = g.name
        for S in symmetry_rotations(part):
            S4 = np.eye(4)
            S4[:3, :3] = S
            for F in (np.eye(4), flip):
                M = S4 @ T[i] @ F
                close = np.abs(T - M).reshape(len(gs), -1).max(axis=1) < 1e-6
                for j in np.nonzero(close)[0]:
                    rep.setdefault(gs[j].name, g.name)
    return rep


def grasp_classes(part: str) -> dict[str, str]:
    """Return grasp name -> its class representative: grasps that are the same physical grasp
    under the part's symmetry (and the gripper's half turn about its approach axis)."""
    return _classes_cached(get_kb().digest, part)


def grasp_facts(kb) -> list:
    """grasp(Part, GraspId, feature(Kind, Face1, Face2)) for every part's grasp set (a part
    with none is left out: its reason is the grasp set's to report)."""
    from iras.logic.terms import Struct

    out = []
    for name in kb.parts:
        try:
            gs = grasps(name)
        except IrasError:
            continue
        for g in gs:
            a, b = tuple(g.faces)[:2]
            out.append(Struct("grasp", (name, str(g.name),
                                        Struct("feature", (str(g.kind), str(a), str(b))))))
    return out
