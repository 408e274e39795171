"""Ground-truth scoring of a run: is every mate made, is every holder fixtured (Sec. X).

Reads true poses from the simulator (iras.cell.truth); used by tests, benchmarks and the
`iras cell` tool, never by perception, planning or the monitor.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pybullet as pb

from iras.cell.truth import true_pose, true_poses
from iras.geometry.assembly import Mate, fixturings, mates
from iras.geometry.transforms import inv, rotation_error_deg
from iras.kb import Kb


# m: peg axis to hole axis at the opening. The simulated hole is a ring of HOLE_PIECES boxes
# whose inner faces are tangent to the round hole, so towards a polygon corner a peg that is
# inside the hole can sit up to r_hole / cos(pi / pieces) - r_peg off the axis (0.45 mm for the
# kb parts), and Bullet's soft contacts let a peg pressed against the wall sink in by up to
# ~0.3 mm (measured: pegs 26 mm deep in the hole at 0.57-0.69 mm). With DEPTH_TOL a peg that
# is not in the hole cannot pass: beside the hole it rests 28 mm above its mated depth.
def axis_tol(kb: Kb, m: Mate) -> float:
    """Return the largest axis offset of a made mate: the polygonal hole's slack plus 0.3 mm."""
    import math

    from iras.cell.bodies import HOLE_PIECES

    r_hole, r_in = hole_radius(kb, m), pin_radius(kb, m)
    return r_hole / math.cos(math.pi / HOLE_PIECES) - r_in + 0.0003


def pin_radius(kb: Kb, m: Mate) -> float:
    """Return the radius of the mate's pin: the inserted part's, or the holder's when the
    inserted part carries the hole (a cap put onto a peg)."""
    if _bore_in_inserted(kb, m):
        return float(kb.part(m.holder).radius)
    return float(kb.part(m.inserted).radius)


def _bore_in_inserted(kb: Kb, m: Mate) -> bool:
    """True when the hole of the mate is the inserted part's (its holder has none)."""
    hp, ip = kb.part(m.holder), kb.part(m.inserted)
    return not (getattr(hp, "holes", ()) or hp.hole_radius) and bool(getattr(ip, "holes", ()))


def hole_radius(kb: Kb, m: Mate) -> float:
    """Return the radius of the hole the mate joins: the holder's hole its kb entry names
    (`hole`), else the hole whose axis the mated origin lies nearest (a holder with several
    holes), else the holder's hole_radius; the inserted part's first hole when the holder has
    none (a cap onto a peg)."""
    if _bore_in_inserted(kb, m):
        return float(kb.part(m.inserted).holes[0].radius)
    holes = getattr(kb.part(m.holder), "holes", ()) or ()
    named = kb.mates.get(m.name, {}).get("hole")
    if named is not None:
        return float(kb.part(m.holder).hole(named).radius)
    p = np.asarray(m.holder_from_inserted)[:3, 3]
    best = min(holes, key=lambda h: float(np.hypot(p[0] - h.x, p[1] - h.y)), default=None)
    return float(best.radius) if best is not None else float(kb.part(m.holder).hole_radius)


DEPTH_TOL = 0.003       # m: insertion depth against the mate
FIXTURE_POS_TOL = 0.003  # m
FIXTURE_ANG_TOL = 3.0   # degrees
FLAT_TOL_DEG = 5.0
TILT_TOL = 5.0          # degrees: the inserted peg's axis against the hole's      # a stable pose: the contact face normal within this of straight down


@dataclass(frozen=True)
class MateScore:
    """One mate of the assembly: is its inserted part in its hole (the truth)."""
    mate: str
    inserted: str
    holder: str
    ok: bool
    axis_offset: float
    depth_error: float
    reason: str = ""                  # why not ('' when in)

    def as_json(self) -> dict:
        mm = (lambda x: None if np.isnan(x) else round(1000 * x, 3))
        return {"mate": self.mate, "inserted": self.inserted, "holder": self.holder,
                "in": self.ok, "axis_offset_mm": mm(self.axis_offset),
                "depth_error_mm": mm(self.depth_error), "reason": self.reason}


@dataclass(frozen=True)
class Score:
    success: bool
    reasons: tuple[str, ...]          # why not (empty on success), or notes
    inserted: bool
    clamped: bool
    axis_offset: float = float("nan")
    depth_error: float = float("nan")
    mates: tuple[MateScore, ...] = ()  # per mate, in the kb's name order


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


ACROSS_COS = 0.5   # an inserted part's axis this far from the hole's (over 60 deg): not in it


def inserted(cell, m: Mate | None = None) -> tuple[bool, float, float, str]:
    """Return (ok, axis offset, depth error, reason) of a mate's inserted part against the
    mated pose in its holder (default: the first mate of the cell's parts)."""
    m = m or (cell_mates(cell) or mates(cell.kb))[0]
    holder, ins = m.holder, m.inserted
    world_from_ins = true_pose(cell, ins)
    world_from_holder = _holder_frame(cell.kb, holder, true_pose(cell, holder), m,
                                      world_from_ins)
    goal = world_from_holder @ m.holder_from_inserted
    d = inv(goal) @ world_from_ins        # the inserted part in its mated frame
    axis_mate = m.mate_vector
    a_world = world_from_holder[:3, :3] @ axis_mate
    # the axis offset is measured where the part's axis crosses the plane of the hole's opening
    # (the holder's face the mate vector enters), the depth error at the part's origin
    # (on the line of the mated origin along the mate vector: the hole's own axis)
    hp = cell.kb.part(holder)
    p_mate = m.holder_from_inserted[:3, 3]
    reach = float(np.abs(axis_mate) @ np.array(hp.extents))
    opening_local = p_mate - (reach + float(p_mate @ axis_mate)) * axis_mate
    opening = (world_from_holder @ np.array([*opening_local, 1.0]))[:3]
    rel = world_from_ins[:3, 3] - goal[:3, 3]
    depth_err = float(rel @ a_world)
    ins_axis = world_from_ins[:3, 2]
    across = abs(float(ins_axis @ a_world)) < ACROSS_COS
    if across:     # its axis crosses the opening's plane far away or never: where its origin is
        d_open = rel
    else:
        t = float((opening - world_from_ins[:3, 3]) @ a_world) / float(ins_axis @ a_world)
        d_open = world_from_ins[:3, 3] + t * ins_axis - opening
    axis_off = float(np.linalg.norm(d_open - (d_open @ a_world) * a_world))
    tilt = float(np.degrees(np.arccos(np.clip(abs(d[2, 2]), -1, 1))))
    why = []
    if axis_off >= axis_tol(cell.kb, m):
        why.append(f"{ins} {axis_off * 1000:.2f} mm off the hole axis"
                   + (" (its origin: it lies across the axis)" if across else ""))
    if abs(depth_err) > DEPTH_TOL:
        why.append(f"{ins} depth {depth_err * 1000:+.1f} mm from the mate")
    if tilt > TILT_TOL:
        why.append(f"{ins} tilted {tilt:.1f} deg")
    return not why, axis_off, depth_err, "; ".join(why)


def _holder_frame(kb: Kb, holder: str, world_from_holder: np.ndarray, m: Mate,
                  world_from_ins: np.ndarray) -> np.ndarray:
    """The holder's frame the mate is measured in: a cylinder is the same part turned end
    over end (a peg standing in its hole either way up), so of its two frames the one whose
    mated pose lies nearer the inserted part."""
    if kb.part(holder).symmetry != "cylinder":
        return world_from_holder
    flip = np.diag([1.0, -1.0, -1.0, 1.0])             # a half turn about x
    frames = (world_from_holder, world_from_holder @ flip)
    return min(frames, key=lambda T: float(np.linalg.norm(
        (T @ m.holder_from_inserted)[:3, 3] - world_from_ins[:3, 3])))


def fixtured(cell, part: str | None = None) -> tuple[bool, str]:
    """Return (ok, reason): the part (default: the one the kb fixtures) touches the seat and
    both jaws of its fixture, at FTm within tolerance."""
    from iras.cell.fixturing import fixtured_poses
    fp = fixtured_poses(cell.kb, part or _cell_holder(cell))
    part = fp.part
    body, fbody = cell.parts[part], cell.world.fixtures[fp.fixture]
    cps = pb.getContactPoints(body, fbody, physicsClientId=cell.cid)
    links = {cp[4] for cp in cps}
    why = []
    if -1 not in links:
        why.append("not touching the seat or fixed jaw")
    if 0 not in links:
        why.append("not touching the moving jaw")
    T = true_pose(cell, part)
    F, C = fp.world_from_object_fixtured, fp.world_from_fixture
    # the seat and the fixed jaw fix FTm in x and z of the fixture frame; along the jaws (y) the
    # fixture holds the part anywhere its gripped faces stay between the jaws' faces
    d = _fixture_from_offset(fp, T)
    along = abs(float(d[1]))
    dp = float(np.hypot(d[0], d[2]))
    ang = rotation_error_deg(cell.kb.part(part).symmetry, T, F)
    if dp > FIXTURE_POS_TOL:
        why.append(f"{dp * 1000:.1f} mm from the fixtured pose across the jaws or the seat")
    free = along_jaw_tolerance(cell.kb, part, F, C, fp.fixture)
    if along > free:
        why.append(f"{along * 1000:.1f} mm from the fixtured pose along the jaws (its gripped "
                   f"faces leave the jaws beyond {free * 1000:.1f} mm)")
    if ang > FIXTURE_ANG_TOL:
        why.append(f"{ang:.1f} deg from the fixtured pose")
    return not why, "; ".join(why)


def along_jaw_tolerance(kb: Kb, part: str, world_from_fixtured: np.ndarray,
                        world_from_fixture: np.ndarray, fixture: str | None = None) -> float:
    """Return how far along the jaws (fixture y) the part may lie from FTm with its gripped
    faces still wholly between the jaws' faces: (jaw length - part extent along y) / 2."""
    from iras.geometry.assembly import fixturing
    name = fixture or fixturing(kb, part).fixture
    R = world_from_fixture[:3, :3].T @ world_from_fixtured[:3, :3]    # fixture_from_object
    half = np.abs(R) @ np.asarray(kb.part(part).extents, dtype=float)
    return max(0.0, kb.fixture(name).jaw_size[1] / 2 - float(half[1]))


def _fixture_from_offset(fp, world_from_object: np.ndarray) -> np.ndarray:
    """Return the part's offset from FTm in the fixture frame (x across the jaws, y along
    them, z up from the seat), metres."""
    C = fp.world_from_fixture
    return C[:3, :3].T @ (world_from_object[:3, 3] - fp.world_from_object_fixtured[:3, 3])


def fixture_offset_along_jaws(cell, part: str | None = None) -> float:
    """Return the part's signed offset from FTm along its fixture's jaws, m (for reports)."""
    from iras.cell.fixturing import fixtured_poses
    fp = fixtured_poses(cell.kb, part or _cell_holder(cell))
    return float(_fixture_from_offset(fp, true_pose(cell, fp.part))[1])


def _cell_holder(cell) -> str | None:
    """The holder of the cell's first mate the kb fixtures (a chain's foot: the cap's peg is
    not fixtured), else of its first mate (None: no mate joins two of its parts)."""
    ms = cell_mates(cell)
    fixed = {f.part for f in fixturings(cell.kb)}
    held = [m.holder for m in ms if m.holder in fixed]
    return held[0] if held else (ms[0].holder if ms else None)


def cell_mates(cell) -> list[Mate]:
    """Return the kb mates whose two parts are both in the cell (the assembly it was built for)."""
    return [m for m in mates(cell.kb) if m.holder in cell.parts and m.inserted in cell.parts]


def score(cell) -> Score:
    """Score the cell's current state as a finished assembly: every mate of the cell's parts
    made (each scored on its own), and every holder of one fixtured where the kb fixtures it."""
    kb = cell.kb
    ms = cell_mates(cell)
    made = [inserted(cell, m) for m in ms]
    per = tuple(MateScore(m.name, m.inserted, m.holder, r[0], r[1], r[2], r[3])
                for m, r in zip(ms, made))
    holders = {m.holder for m in ms}
    held = [fixtured(cell, f.part) for f in fixturings(kb) if f.part in holders]
    ok_in = bool(made) and all(r[0] for r in made)
    ok_fx = all(r[0] for r in held)
    reasons = tuple(r[3] for r in made if r[3]) + tuple(r[1] for r in held if r[1])
    if not made:
        reasons += ("no mate of the kb joins two parts of the cell",)
    off = made[0][1] if made else float("nan")
    derr = made[0][2] if made else float("nan")
    return Score(ok_in and ok_fx, reasons, ok_in, ok_fx, off, derr, per)


def obstacle_contacts(cell) -> list[dict]:
    """Return every contact of the arm or the held part with an obstacle (the cell's log)."""
    return [{"body": c.body, "obstacle": c.obstacle, "t": round(c.t, 3), "steps": c.steps}
            for c in sorted(getattr(cell, "obstacle_contacts", {}).values(),
                            key=lambda c: (c.t, c.body, c.obstacle))]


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
