"""The solid primitives a part of kb/parts.toml is made of, and their holes.

A part names one primitive in `shape`; each primitive belongs to a solid family ("box" or
"cylinder") that the geometry, the cell and vision branch on (Part.solid), never on the name.
What the data is:
  Hole = a round hole opening on the part's +z face at (x, y), axis along -z, `depth` deep
         (through: the whole height, opening on the -z face too)
  box_with_blind_hole = the shipped block's older spelling: one blind hole named "hole" at the
         centre of the +z face, from `hole_radius` and `hole_depth` (read as box_with_holes)

Adding a primitive: a reader here (returning Part keyword fields), its name in PRIMITIVES with
its family, and, for a new family, a branch in every module that asks Part.solid (docs/kb.md).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from iras.kb import schema as S

# a hole's rings of boxes in the cell (iras.cell.bodies) reach this far from its axis
HOLE_WALL = 0.004                # the square of boxes around a hole: radius + this


RING_PIECES = 16               # boxes in a hole's ring in the cell


def hole_keepout(radius: float, pieces: int = RING_PIECES) -> float:
    """Return the radius around a hole's axis that its cell boxes occupy: the reach of the
    widest (visual) ring of iras.cell.bodies, corner to corner."""
    corner = (radius + HOLE_WALL) * math.sqrt(2)
    return math.hypot(corner / math.cos(math.pi / pieces) + 0.0005,
                      corner * math.sin(math.pi / pieces) + 0.0005)


@dataclass(frozen=True)
class Hole:
    name: str
    face: str                    # the face it opens on (the +z face)
    x: float                     # the axis in the part frame
    y: float
    radius: float
    depth: float                 # through holes: the part's height
    through: bool = False


@dataclass(frozen=True)
class Primitive:
    solid: str                                  # the family: "box" | "cylinder"
    read: Callable[[Any, str, dict], dict]      # (file, "parts.NAME", faces) -> Part fields


HOLE = {"name": S.Field("str"), "at": S.Field("vec", 2), "radius": S.Field("pos"),
        "depth": S.Field("pos", required=False), "through": S.Field("bool", required=False),
        "face": S.Field("str", required=False)}


def _top_face(faces: dict) -> str | None:
    return next((n for n, fc in faces.items() if tuple(fc.normal) == (0.0, 0.0, 1.0)), None)


def _bottom_face(faces: dict) -> str | None:
    return next((n for n, fc in faces.items() if tuple(fc.normal) == (0.0, 0.0, -1.0)), None)


def _read_box(f, base: str, faces: dict) -> dict:
    return {"size": f.get(f"{base}.size", "vec", 3, item="pos"), "holes": ()}


def _read_blind_hole(f, base: str, faces: dict) -> dict:
    kw = _read_box(f, base, faces)
    r = f.get(f"{base}.hole_radius", "pos")
    depth = f.get(f"{base}.hole_depth", "pos")
    if depth >= kw["size"][2]:
        raise f.error(f"{base}.hole_depth", "a blind hole must be shallower than the part")
    if 2 * r >= min(kw["size"][:2]):
        raise f.error(f"{base}.hole_radius", "the hole must be narrower than the part")
    top = _top_face(faces)
    if top is None:
        raise f.error(f"{base}.faces", "a part with holes needs a face with normal [0, 0, 1]")
    kw["holes"] = (Hole("hole", top, 0.0, 0.0, r, depth, False),)
    return kw


def _read_holes(f, base: str, faces: dict) -> dict:
    kw = _read_box(f, base, faces)
    rows = S.check_rows(f, f"{base}.holes", f.node(f"{base}.holes", []), HOLE)
    if not rows:
        raise f.error(f"{base}.holes", "expected at least one [[...holes]] row (or shape 'box')")
    hx, hy, hz = (s / 2 for s in kw["size"])
    top = _top_face(faces)
    holes: list[Hole] = []
    for i, row in enumerate(rows):
        key = f"{base}.holes[{i}]"
        face = row.get("face", top)
        if face is None or face != top:
            raise f.error(f"{key}.face" if "face" in row else f"{base}.faces",
                          "holes open on the face with normal [0, 0, 1] only "
                          "(docs/kb.md: extending the primitives)")
        through = bool(row.get("through", False))
        if through and "depth" in row:
            raise f.error(f"{key}.depth", "a through hole has no depth (it is the part's height)")
        if not through and "depth" not in row:
            raise f.error(f"{key}.depth", "missing key (or through = true)")
        depth = 2 * hz if through else float(row["depth"])
        if not through and depth >= 2 * hz:
            raise f.error(f"{key}.depth", "a blind hole must be shallower than the part "
                                          "(or through = true)")
        name = row["name"]
        if name in faces or any(h.name == name for h in holes):
            raise f.error(f"{key}.name", f"'{name}' is already a face or hole of the part")
        (x, y), r = (float(v) for v in row["at"]), float(row["radius"])
        k = hole_keepout(r)
        if abs(x) + k >= hx or abs(y) + k >= hy:
            raise f.error(f"{key}.at", f"the hole (radius {r}, its walls to {k:.4f} m) must lie "
                                       f"inside the face ({2 * hx} x {2 * hy} m)")
        for h in holes:
            if math.hypot(x - h.x, y - h.y) < k + hole_keepout(h.radius) - 1e-12:
                raise f.error(f"{key}.at", f"too close to hole '{h.name}' (centres "
                                           f"{k + hole_keepout(h.radius):.4f} m apart at least)")
        holes.append(Hole(name, top, x, y, r, depth, through))
    if any(h.through for h in holes) and _bottom_face(faces) is None:
        raise f.error(f"{base}.faces", "a through hole needs a face with normal [0, 0, -1]")
    kw["holes"] = tuple(holes)
    return kw


def _read_cylinder(f, base: str, faces: dict) -> dict:
    return {"radius": f.get(f"{base}.radius", "pos"), "length": f.get(f"{base}.length", "pos")}


PRIMITIVES = {
    "box": Primitive("box", _read_box),
    "box_with_holes": Primitive("box", _read_holes),
    "box_with_blind_hole": Primitive("box", _read_blind_hole),
    "cylinder": Primitive("cylinder", _read_cylinder),
}


def _primitive(f, base: str, shape: str) -> Primitive:
    prim = PRIMITIVES.get(shape)
    if prim is None:
        raise f.error(f"{base}.shape", f"unknown shape '{shape}' (expected one of "
                                       f"{', '.join(sorted(PRIMITIVES))})")
    return prim


def read_solid(f, base: str, shape: str, faces: dict) -> dict:
    """Return the Part fields of primitive `shape` read from [parts.NAME] (or raise located)."""
    kw = _primitive(f, base, shape).read(f, base, faces)
    holes = kw.get("holes", ())
    if holes:     # the older single-hole fields: the first hole (scoring, uncertainty read them)
        kw["hole_radius"], kw["hole_depth"] = holes[0].radius, holes[0].depth
    return kw


def solid_of(shape: str) -> str:
    """Return the family of primitive `shape`."""
    return PRIMITIVES[shape].solid


def default_faces(f, base: str, shape: str) -> dict[str, tuple[tuple[float, float, float], float]]:
    """Return the faces of primitive `shape` when [parts.NAME.faces] is not written: a box's
    f1..f6 (+x, -x, +y, -y, +z, -z), a cylinder's top, bottom and curved side."""
    if _primitive(f, base, shape).solid == "cylinder":
        r, h = f.get(f"{base}.radius", "pos"), f.get(f"{base}.length", "pos") / 2
        return {"top": ((0.0, 0.0, 1.0), h), "bottom": ((0.0, 0.0, -1.0), h),
                "side": ((0.0, 0.0, 0.0), r)}
    sx, sy, sz = f.get(f"{base}.size", "vec", 3, item="pos")
    out = {}
    for k, (axis, half) in enumerate(((0, sx / 2), (1, sy / 2), (2, sz / 2))):
        for j, sign in enumerate((1.0, -1.0)):
            n = [0.0, 0.0, 0.0]
            n[axis] = sign
            out[f"f{2 * k + j + 1}"] = ((n[0], n[1], n[2]), half)
    return out


def default_grasping(shape: str, kw: dict, faces: dict) -> dict:
    """Return the grasping keys a part's [grasping] table may leave out: a box's opposite face
    pairs (those wider than the gripper are excluded later, with that reason), pad offsets on a
    1 cm grid (those off a face or over a hole are dropped), a 2 cm fingertip reach and four
    approaches; a cylinder's four closing axes, pad heights at the centre and 12 mm in from
    each end, every approach, the tips 3 mm short of the table when lying."""
    if solid_of(shape) == "cylinder":
        r, half = kw["radius"], kw["length"] / 2
        inner = max(half - 0.012, 0.0)
        return {"axis_angles_deg": [0.0, 45.0, 90.0, 135.0],
                "heights": sorted({-inner, 0.0, inner}),
                "approaches": ["side+", "side-", "end_top", "end_bottom"],
                "side_tip_depths": [round(min(0.015, 2 * r - 0.003), 6)],
                "end_tip_depths": [round(min(0.02, half), 6)]}
    pairs = []
    names = list(faces)
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            if any(faces[a].normal) and all(x == -y for x, y in zip(faces[a].normal,
                                                                     faces[b].normal)):
                pairs.append([a, b])
    return {"face_pairs": pairs, "offsets": [-0.02, -0.01, 0.0, 0.01, 0.02],
            "tip_depths": [0.02], "approach_angles_deg": [0.0, 90.0, 180.0, 270.0]}
