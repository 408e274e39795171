"""Ground-truth scoring of a run: is the peg in the hole, is the block clamped (Sec. X).

Reads true poses from the simulator (iras.cell.truth); used by tests, benchmarks and the
`iras cell` tool, never by perception, planning or the monitor.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pybullet as pb

from iras.cell.truth import true_pose, true_poses
from iras.geometry.transforms import from_xyz_rpy_deg, inv, rotation_error_deg
from iras.kb import Kb


# m: peg axis to hole axis at the opening. The simulated hole is a ring of HOLE_PIECES boxes
# whose inner faces are tangent to the round hole, so towards a polygon corner a peg that is
# inside the hole can sit up to r_hole / cos(pi / pieces) - r_peg off the axis (0.45 mm for the
# kb parts), and Bullet's soft contacts let a peg pressed against the wall sink in by up to
# ~0.3 mm (measured: pegs 26 mm deep in the hole at 0.57-0.69 mm). With DEPTH_TOL a peg that
# is not in the hole cannot pass: beside the hole it rests 28 mm above its mated depth.
def _axis_tol() -> float:
    import math

    from iras.cell.bodies import HOLE_PIECES
    from iras.kb import get_kb

    kb = get_kb()
    r_hole, r_peg = kb.part("block").hole_radius, kb.part("peg").radius
    return r_hole / math.cos(math.pi / HOLE_PIECES) - r_peg + 0.0003


AXIS_TOL = _axis_tol()
DEPTH_TOL = 0.003       # m: insertion depth against the mate
FIXTURE_POS_TOL = 0.003  # m
FIXTURE_ANG_TOL = 3.0   # degrees
FLAT_TOL_DEG = 5.0
TILT_TOL = 5.0          # degrees: the inserted peg's axis against the hole's      # a stable pose: the contact face normal within this of straight down


@dataclass(frozen=True)
class Score:
    success: bool
    reasons: tuple[str, ...]          # why not (empty on success), or notes
    inserted: bool
    clamped: bool
    axis_offset: float = float("nan")
    depth_error: float = float("nan")


def stable_class(kb: Kb, part: str, world_from_object: np.ndarray) -> str:
    """Return the stable pose class whose contact face's normal points most nearly down."""
    return stable_class_detail(kb, part, world_from_object)[0]


def stable_class_detail(kb: Kb, part: str, world_from_object: np.ndarray) -> tuple[str, float]:
    """Return (class, degrees between the class's contact normal and straight down)."""
    p = kb.part(part)
    R = np.asarray(world_from_object)[:3, :3]
    down = np.array([0.0, 0.0, -1.0])
    best, best_ang = "", 180.0
    for cls, face in sorted(p.stable_poses.items()):
        n = np.array(p.faces[face].normal)
        if not n.any():  # a curved side: the down direction must be perpendicular to the axis
            axis = R[:, 2]
            ang = abs(90.0 - np.degrees(np.arccos(np.clip(axis @ down, -1, 1))))
        else:
            ang = float(np.degrees(np.arccos(np.clip((R @ n) @ down, -1, 1))))
        if ang < best_ang:
            best, best_ang = cls, ang
    return best, best_ang


def _mate(kb: Kb) -> dict:
    for m in kb.mates.values():
        return m
    raise ValueError("the kb names no mate")


def inserted(cell) -> tuple[bool, float, float, str]:
    """Return (ok, axis offset, depth error, reason) of the peg against the mated pose."""
    m = _mate(cell.kb)
    holder, ins = m["holder"], m["inserted"]
    world_from_holder = true_pose(cell, holder)
    world_from_ins = true_pose(cell, ins)
    goal = world_from_holder @ from_xyz_rpy_deg(m["block_from_peg"])
    d = inv(goal) @ world_from_ins        # the peg in the mated peg frame
    axis_mate = np.array(m["mate_vector"], dtype=float)
    a_world = world_from_holder[:3, :3] @ axis_mate
    # the axis offset is measured where the peg's axis crosses the plane of the hole's opening
    # (the holder's face the mate vector enters), the depth error at the peg's origin
    hp = cell.kb.part(holder)
    opening_local = -axis_mate * float(np.abs(axis_mate) @ np.array(hp.extents))
    opening = (world_from_holder @ np.array([*opening_local, 1.0]))[:3]
    rel = world_from_ins[:3, 3] - goal[:3, 3]
    depth_err = float(rel @ a_world)
    peg_axis = world_from_ins[:3, 2]
    t = float((opening - world_from_ins[:3, 3]) @ a_world) / float(peg_axis @ a_world or 1e-12)
    crossing = world_from_ins[:3, 3] + t * peg_axis
    d_open = crossing - opening
    axis_off = float(np.linalg.norm(d_open - (d_open @ a_world) * a_world))
    tilt = float(np.degrees(np.arccos(np.clip(abs(d[2, 2]), -1, 1))))
    why = []
    if axis_off >= AXIS_TOL:
        why.append(f"peg axis {axis_off * 1000:.2f} mm off the hole axis")
    if abs(depth_err) > DEPTH_TOL:
        why.append(f"peg depth {depth_err * 1000:+.1f} mm from the mate")
    if tilt > TILT_TOL:
        why.append(f"peg tilted {tilt:.1f} deg")
    return not why, axis_off, depth_err, "; ".join(why)


def clamped(cell, part: str = "block") -> tuple[bool, str]:
    """Return (ok, reason): the part touches the seat and both jaws, at FTm within tolerance."""
    from iras.cell.fixturing import clamp_poses
    fp = clamp_poses(cell.kb, part)
    body, clamp = cell.parts[part], cell.world.clamp
    cps = pb.getContactPoints(body, clamp, physicsClientId=cell.cid)
    links = {cp[4] for cp in cps}
    why = []
    if -1 not in links:
        why.append("not touching the seat or fixed jaw")
    if 0 not in links:
        why.append("not touching the moving jaw")
    T = true_pose(cell, part)
    F, C = fp.world_from_object_fixtured, fp.world_from_clamp
    # the seat and the fixed jaw fix FTm in x and z of the clamp frame; along the jaws (y) the
    # clamp holds the part anywhere its clamped faces stay between the jaws' faces
    d = _clamp_from_offset(fp, T)
    along = abs(float(d[1]))
    dp = float(np.hypot(d[0], d[2]))
    ang = rotation_error_deg(cell.kb.part(part).symmetry, T, F)
    if dp > FIXTURE_POS_TOL:
        why.append(f"{dp * 1000:.1f} mm from the fixtured pose across the jaws or the seat")
    free = along_jaw_tolerance(cell.kb, part, F, C)
    if along > free:
        why.append(f"{along * 1000:.1f} mm from the fixtured pose along the jaws (its clamped "
                   f"faces leave the jaws beyond {free * 1000:.1f} mm)")
    if ang > FIXTURE_ANG_TOL:
        why.append(f"{ang:.1f} deg from the fixtured pose")
    return not why, "; ".join(why)


def along_jaw_tolerance(kb: Kb, part: str, world_from_fixtured: np.ndarray,
                        world_from_clamp: np.ndarray) -> float:
    """Return how far along the jaws (clamp y) the part may lie from FTm with its clamped
    faces still wholly between the jaws' faces: (jaw length - part extent along y) / 2."""
    R = world_from_clamp[:3, :3].T @ world_from_fixtured[:3, :3]    # clamp_from_object
    half = np.abs(R) @ np.asarray(kb.part(part).extents, dtype=float)
    return max(0.0, kb.clamp.jaw_size[1] / 2 - float(half[1]))


def _clamp_from_offset(fp, world_from_object: np.ndarray) -> np.ndarray:
    """Return the part's offset from FTm in the clamp frame (x across the jaws, y along
    them, z up from the seat), metres."""
    C = fp.world_from_clamp
    return C[:3, :3].T @ (world_from_object[:3, 3] - fp.world_from_object_fixtured[:3, 3])


def fixture_offset_along_jaws(cell, part: str = "block") -> float:
    """Return the part's signed offset from FTm along the clamp's jaws, m (for reports)."""
    from iras.cell.fixturing import clamp_poses
    return float(_clamp_from_offset(clamp_poses(cell.kb, part), true_pose(cell, part))[1])


def score(cell) -> Score:
    """Score the cell's current state as a finished assembly."""
    ok_in, off, derr, why_in = inserted(cell)
    ok_cl, why_cl = clamped(cell)
    reasons = tuple(r for r in (why_in, why_cl) if r)
    return Score(ok_in and ok_cl, reasons, ok_in, ok_cl, off, derr)


def scene_report(cell) -> list[dict]:
    """Return each part's true pose and stable class (the `iras cell throw` listing)."""
    from iras.geometry.transforms import to_quat
    out = []
    for name, T in true_poses(cell).items():
        cls, ang = stable_class_detail(cell.kb, name, T)
        out.append({"part": name, "position": [float(x) for x in T[:3, 3]],
                    "quaternion": [float(x) for x in to_quat(T)], "stable_class": cls,
                    "tilt_deg": round(float(ang), 3)})
    return out
