"""Load the cell's static knowledge (Sec. II) from the TOML files in kb/.

Geometry lives in one place: the PyBullet models, the planners and vision all derive from the
records this module returns. Validation errors name the file, line and key.

What the data is:
  Vec3   = tuple[float, float, float]
  Plane  = (normal: Vec3, offset: float)   # the plane n . p = offset, n outward, in a part frame
"""

from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from iras.errors import KbError
from iras.kb import schema as S
from iras.kb.derived import description_digest
from iras.kb.derived import path_of as derived_path
from iras.kb.derived import read as read_derived
from iras.kb.obstacles import read_obstacles
from iras.kb.solids import Hole, default_faces, default_grasping, read_solid, solid_of
from iras.kb.tomlfile import TomlFile

Vec3 = tuple[float, float, float]

KB_FILES = ("robot.toml", "cell.toml", "parts.toml", "fiducials.toml")


_PACKAGE_KB = Path(__file__).resolve().parents[2] / "kb"
_ROOT: list[Path] = []          # the kb folder this process runs with, when not the package's


def package_root() -> Path:
    """Return the package's own kb/ folder (next to the iras package)."""
    return _PACKAGE_KB


def default_root() -> Path:
    """Return the kb folder of this process: the one `use_root` chose, else the package's."""
    return _ROOT[0] if _ROOT else package_root()


def use_root(root: str | Path | None) -> None:
    """Make `root` the kb every default lookup of this process reads (the CLI's --kb, or a
    project folder's kb/, chosen once at the top); None: the package's kb again."""
    _ROOT.clear()
    if root is not None:
        path = Path(root).resolve()
        if not (path / "parts.toml").is_file():
            raise KbError(f"{path}: not a kb folder (no parts.toml)")
        if path != package_root():
            _ROOT.append(path)


@dataclass(frozen=True)
class Face:
    name: str
    normal: Vec3
    offset: float


@dataclass(frozen=True)
class Fiducial:
    part: str
    face: str
    vertices: tuple[Vec3, Vec3, Vec3]


@dataclass(frozen=True)
class Part:
    name: str
    shape: str                      # a primitive of iras.kb.solids.PRIMITIVES
    mass: float
    friction: float
    color: tuple[float, ...]
    faces: dict[str, Face]
    stable_poses: dict[str, str]    # class name -> face in contact with the table
    grasping: dict[str, Any]
    symmetry: str
    size: Vec3 | None = None        # box: x, y, z
    holes: tuple[Hole, ...] = ()    # box_with_holes (and its box_with_blind_hole spelling)
    hole_radius: float = 0.0        # the first hole's (kept for single-hole readers)
    hole_depth: float = 0.0
    radius: float = 0.0             # cylinder
    length: float = 0.0
    fiducials: tuple[Fiducial, ...] = ()
    digest: str = ""                # of its description (iras.kb.derived.description_digest)

    @property
    def solid(self) -> str:
        """Return the solid family ("box" | "cylinder") every shape branch asks."""
        return solid_of(self.shape)

    def hole(self, name: str) -> Hole:
        """Return the hole called `name`."""
        for h in self.holes:
            if h.name == name:
                return h
        raise KbError(f"part {self.name}: unknown hole '{name}' "
                      f"(known: {', '.join(h.name for h in self.holes) or 'none'})")

    @property
    def extents(self) -> Vec3:
        """Half extents of the bounding box in the part frame."""
        if self.size is not None:
            return (self.size[0] / 2, self.size[1] / 2, self.size[2] / 2)
        return (self.radius, self.radius, self.length / 2)


@dataclass(frozen=True)
class Robot:
    base: tuple[float, float, float, float]
    shoulder_height: float
    alpha_deg: tuple[float, ...]
    a: tuple[float, ...]
    d: tuple[float, ...]
    theta_offset_deg: tuple[float, ...]
    flange: float
    lower: tuple[float, ...]        # radians
    upper: tuple[float, ...]
    max_velocity: tuple[float, ...]
    links: dict[str, Any]


@dataclass(frozen=True)
class Gripper:
    max_opening: float
    min_opening: float
    palm_size: Vec3
    finger_size: Vec3
    flange_to_tool: float
    grip_force: float
    finger_friction: float
    mass: float


@dataclass(frozen=True)
class Table:
    height: float
    x_range: tuple[float, float]
    y_range: tuple[float, float]
    thickness: float
    friction: float
    color: tuple[float, ...]
    regions: dict[str, tuple[float, float]]


@dataclass(frozen=True)
class Fixture:
    """One fixture of the cell, from a [fixtures.NAME] table of cell.toml."""
    pose: tuple[float, float, float]        # x, y, yaw (radians) on the table
    base_size: Vec3
    jaw_size: Vec3
    fixed_jaw_x: float
    max_opening: float
    min_opening: float
    force: float                    # the closing force, N
    approach: Vec3
    color: tuple[float, ...]
    faces: dict[str, Face]
    name: str = ""




@dataclass(frozen=True)
class Camera:
    name: str
    params: dict[str, Any]


@dataclass(frozen=True)
class Kb:
    root: Path
    robot: Robot
    gripper: Gripper
    table: Table
    fixtures: dict[str, Fixture]
    cameras: dict[str, Camera]
    parts: dict[str, Part]
    mates: dict[str, dict[str, Any]]
    fixturing: dict[str, dict[str, Any]]
    light: dict[str, Any] = field(default_factory=dict)
    bins: tuple[dict[str, Any], ...] = ()
    tools: tuple[dict[str, Any], ...] = ()
    digest: str = ""
    obstacles: tuple = ()          # iras.kb.obstacles.Obstacle rows of cell.toml

    def part(self, name: str) -> Part:
        try:
            return self.parts[name]
        except KeyError:
            known = ", ".join(sorted(self.parts))
            raise KbError(f"unknown part '{name}' (known: {known})") from None

    def fixture(self, name: str) -> Fixture:
        """Return the fixture called `name`, or raise a KbError naming the known ones."""
        try:
            return self.fixtures[name]
        except KeyError:
            known = ", ".join(sorted(self.fixtures)) or "none"
            raise KbError(f"unknown fixture '{name}' (known: {known})") from None


class _File(TomlFile):
    """A kb TOML file with typed getters (kinds: iras.kb.schema.KINDS)."""

    def get(self, dotted: str, kind: str, n: int | None = None, default: Any = ...,
            item: str = "num") -> Any:
        node = self.node(dotted, _MISSING if default is not ... else ...)
        if node is _MISSING:
            return default
        return self.check(dotted, node, kind, n, item)

    def check(self, dotted: str, value: Any, kind: str, n: int | None = None,
              item: str = "num") -> Any:
        return S.check(self, dotted, value, kind, n, item)


_MISSING = object()


def _face(f: _File, dotted: str, value: Any) -> Face:
    v = f.check(dotted, value, "vec", 4)
    n = v[:3]
    norm = math.sqrt(sum(x * x for x in n))
    name = dotted.rsplit(".", 1)[-1]
    if norm == 0.0:  # a non-planar (curved) feature: normal left as zero
        return Face(name, (0.0, 0.0, 0.0), v[3])
    if abs(norm - 1.0) > 1e-9:
        raise f.error(dotted, f"face normal must be a unit vector (length {norm:.6g})")
    return Face(name, (n[0], n[1], n[2]), v[3])


def _faces(f: _File, dotted: str) -> dict[str, Face]:
    table = f.get(dotted, "table")
    if not table:
        raise f.error(dotted, "expected at least one face")
    return {k: _face(f, f"{dotted}.{k}", v) for k, v in table.items()}


def _opening(f: _File, base: str) -> tuple[float, float]:
    """Return (max_opening, min_opening), checked 0 <= min < max."""
    hi = f.get(f"{base}.max_opening", "pos")
    lo = f.get(f"{base}.min_opening", "nonneg")
    if lo >= hi:
        raise f.error(f"{base}.min_opening", f"expected less than max_opening ({hi}), got {lo}")
    return hi, lo


def _robot(f: _File) -> tuple[Robot, Gripper]:
    dh = "robot.dh"
    vec6 = {k: f.get(f"{dh}.{k}", "vec", 6) for k in ("alpha_deg", "a", "d", "theta_offset_deg")}
    lower = f.get("robot.limits.lower_deg", "vec", 6)
    upper = f.get("robot.limits.upper_deg", "vec", 6)
    for i, (lo, hi) in enumerate(zip(lower, upper)):
        if lo >= hi:
            raise f.error("robot.limits.upper_deg", f"joint {i + 1}: upper limit {hi} <= lower {lo}")
    f.get("robot.name", "str", default="")
    robot = Robot(
        base=f.get("robot.base", "vec", 4),
        shoulder_height=f.get("robot.shoulder_height", "pos"),
        alpha_deg=vec6["alpha_deg"], a=vec6["a"], d=vec6["d"],
        theta_offset_deg=vec6["theta_offset_deg"],
        flange=f.get(f"{dh}.flange", "pos"),
        lower=tuple(math.radians(x) for x in lower),
        upper=tuple(math.radians(x) for x in upper),
        max_velocity=tuple(math.radians(x) for x in
                           f.get("robot.limits.max_velocity_deg_s", "vec", 6, item="pos")),
        links=S.check_table(f, "robot.links", f.node("robot.links"), S.LINKS),
    )
    g = "gripper"
    max_opening, min_opening = _opening(f, g)
    f.get(f"{g}.ft_sensor", "bool", default=False)
    gripper = Gripper(
        max_opening=max_opening, min_opening=min_opening,
        palm_size=f.get(f"{g}.palm_size", "vec", 3, item="pos"),
        finger_size=f.get(f"{g}.finger_size", "vec", 3, item="pos"),
        flange_to_tool=f.get(f"{g}.flange_to_tool", "pos"),
        grip_force=f.get(f"{g}.grip_force", "pos"),
        finger_friction=f.get(f"{g}.finger_friction", "pos"),
        mass=f.get(f"{g}.mass", "pos"),
    )
    return robot, gripper


def _fixture(f: _File, name: str) -> Fixture:
    base = f"fixtures.{name}"
    f.get(base, "table")
    pose = f.get(f"{base}.pose", "vec", 3)
    max_opening, min_opening = _opening(f, base)
    return Fixture(
        pose=(pose[0], pose[1], math.radians(pose[2])),
        base_size=f.get(f"{base}.base_size", "vec", 3, item="pos"),
        jaw_size=f.get(f"{base}.jaw_size", "vec", 3, item="pos"),
        fixed_jaw_x=f.get(f"{base}.fixed_jaw_x", "num"),
        max_opening=max_opening, min_opening=min_opening,
        force=f.get(f"{base}.force", "pos"),
        approach=f.get(f"{base}.approach", "vec", 3),
        color=f.get(f"{base}.color", "vec", 4, item="unit"),
        faces=_faces(f, f"{base}.faces"),
        name=name,
    )


def _cell(f: _File) -> tuple[Table, dict[str, Fixture], dict[str, Camera], dict, tuple, tuple]:
    regions = {k: f.check(f"table.regions.{k}", v, "range")
               for k, v in f.get("table.regions", "table").items()}
    for need in ("throw_x", "throw_y", "throw_height", "putdown_x", "putdown_y",
                 "workspace_x", "workspace_y"):
        if need not in regions:
            raise f.error("table.regions", f"missing region '{need}'")
    table = Table(
        height=f.get("table.height", "pos"), x_range=f.get("table.x_range", "range"),
        y_range=f.get("table.y_range", "range"), thickness=f.get("table.thickness", "pos"),
        friction=f.get("table.friction", "pos"), color=f.get("table.color", "vec", 4, item="unit"),
        regions=regions,
    )
    fixtures = {name: _fixture(f, name) for name in f.get("fixtures", "table")}
    cams = {name: Camera(name, S.check_camera(f, name, v))
            for name, v in f.get("cameras", "table").items()}
    for name in ("overhead", "gripper"):
        if name not in cams:
            raise f.error("cameras", f"missing camera '{name}'")
    light = S.check_table(f, "light", f.node("light", {}), S.LIGHT)
    bins = S.check_rows(f, "bins", f.node("bins", []), S.BIN)
    tools = S.check_rows(f, "tools", f.node("tools", []), S.TOOL)
    return table, fixtures, cams, light, bins, tools


def _fiducials(fid: _File) -> dict[str, list[tuple[int, Fiducial]]]:
    """Return each part's marks with their row numbers in fiducials.toml."""
    marks: dict[str, list[tuple[int, Fiducial]]] = {}
    rows = S.check_rows(fid, "fiducial", fid.node("fiducial", []), {
        "part": S.Field("str"), "face": S.Field("str"), "vertices": S.Field("vec", 3, "point")})
    for i, m in enumerate(rows):
        vs = fid.check(f"fiducial[{i}].vertices", m["vertices"], "vec", 3, "point")
        mk = Fiducial(m["part"], m["face"], vs)
        marks.setdefault(mk.part, []).append((i, mk))
    return marks


def _part(f: _File, name: str, marks: list[tuple[int, Fiducial]], fid: _File,
          derived: bool = True) -> Part:
    base = f"parts.{name}"
    raw = f.get(base, "table")
    shape = f.get(f"{base}.shape", "str")
    if f.node(f"{base}.faces", None) is None:       # the primitive's own faces
        faces = {n: Face(n, nv, off) for n, (nv, off) in default_faces(f, base, shape).items()}
    else:
        faces = _faces(f, f"{base}.faces")
    digest = description_digest(raw, [[mk.face, [list(v) for v in mk.vertices]]
                                      for _, mk in marks])
    if f.node(f"{base}.stable_poses", None) is not None:
        stable = {k: f.check(f"{base}.stable_poses.{k}", v, "str")
                  for k, v in f.get(f"{base}.stable_poses", "table").items()}
        if not stable:
            raise f.error(f"{base}.stable_poses", "expected at least one stable pose class")
        for cls, face in stable.items():
            if face not in faces:
                raise f.error(f"{base}.stable_poses.{cls}", f"unknown face '{face}'")
    elif derived:           # derived by `iras kb build`, refused when stale
        try:
            stable = dict(read_derived(f.path.parent, name, digest)["stable_poses"])
        except KbError as exc:
            where = f"{exc.path}: " if exc.path else ""
            raise f.error(base, f"no stable_poses, and the derived ones are not usable: "
                                f"{where}{exc.message}") from None
        for cls, face in stable.items():
            if face not in faces:
                raise f.error(base, f"{derived_path(f.path.parent, name)}: stable_poses.{cls}: "
                                    f"unknown face '{face}' (run 'iras kb build')")
    else:
        stable = {}
    kw = read_solid(f, base, shape, faces)
    if f.node(f"{base}.faces", None) is not None:
        for n, off in default_faces(f, base, shape).values():
            for face in faces.values():
                if face.normal == n and abs(face.offset - off) > 1e-9:
                    raise f.error(f"{base}.faces.{face.name}",
                                  f"offset {face.offset:g} does not match the {shape}'s size "
                                  f"({off:g}; or leave [{base}.faces] out: its own faces)")
    grasping = dict(S.check(f, f"{base}.grasping", f.node(f"{base}.grasping", {}), "table"))
    for key, value in default_grasping(shape, kw, faces).items():   # what it leaves out
        grasping.setdefault(key, value)
    S.check_table(f, f"{base}.grasping", grasping, S.GRASPING[solid_of(shape)])
    for fa, fb in grasping.get("face_pairs", []):
        for face in (fa, fb):
            if face not in faces:
                raise f.error(f"{base}.grasping.face_pairs", f"unknown face '{face}'")
    for i, mk in marks:
        if mk.face not in faces:
            raise fid.error(f"fiducial[{i}].face", f"part {name}: unknown face '{mk.face}'")
    return Part(
        name=name, shape=shape, mass=f.get(f"{base}.mass", "pos"),
        friction=f.get(f"{base}.friction", "pos"),
        color=f.get(f"{base}.color", "vec", 4, item="unit"),
        faces=faces, stable_poses=stable, grasping=grasping,
        symmetry=f.get(f"{base}.symmetry", "str"), fiducials=tuple(mk for _, mk in marks),
        digest=digest, **kw)


def _parts(f: _File, fid: _File, derived: bool = True) -> tuple[dict[str, Part], dict, dict]:
    marks = _fiducials(fid)
    table = f.get("parts", "table")
    if not table:
        raise f.error("parts", "expected at least one [parts.NAME] table")
    parts = {name: _part(f, name, marks.get(name, []), fid, derived) for name in table}
    for mk_part, rows in marks.items():
        if mk_part not in parts:
            raise fid.error(f"fiducial[{rows[0][0]}].part", f"unknown part '{mk_part}'")
    mates = f.get("mates", "table", default={})
    for mname, m in mates.items():
        S.check_table(f, f"mates.{mname}", m, S.MATE)
        for role in ("holder", "inserted"):
            if m[role] not in parts:
                raise f.error(f"mates.{mname}.{role}", f"unknown part {m[role]!r}")
    fixturing = f.get("fixturing", "table", default={})
    for fname, fx in fixturing.items():
        S.check_table(f, f"fixturing.{fname}", fx, S.FIXTURING)
        if fx["part"] not in parts:
            raise f.error(f"fixturing.{fname}.part", f"unknown part {fx['part']!r}")
    return parts, mates, fixturing


def _check_fixturing(f: _File, fixturing: dict, fixtures: dict[str, Fixture],
                     parts: dict[str, Part]) -> None:
    """Every fixturing entry names a known fixture, and its face pairs that fixture's faces."""
    for fname, fx in fixturing.items():
        key = f"fixturing.{fname}"
        fixture_name = fx["fixture"]
        if fixture_name not in fixtures:
            known = ", ".join(sorted(fixtures)) or "none"
            raise f.error(f"{key}.fixture", f"unknown fixture '{fixture_name}' (known: {known})")
        fixture = fixtures[fixture_name]
        for i, (cf, of) in enumerate(fx["contact_face_pairs"]):
            if cf not in fixture.faces:
                raise f.error(f"{key}.contact_face_pairs",
                              f"pair {i + 1}: unknown face '{cf}' of fixture '{fixture_name}'")
            if of not in parts[fx["part"]].faces:
                raise f.error(f"{key}.contact_face_pairs",
                              f"pair {i + 1}: unknown part face '{of}'")


def load_kb(root: str | Path | None = None, derived: bool = True) -> Kb:
    """Read and validate every kb file under `root` (default: the project's kb/); derived=False
    (`iras kb build` only): a part whose stable poses are derived gets none yet."""
    root = Path(root) if root is not None else default_root()
    files = {name: _File(root / name) for name in KB_FILES}
    robot, gripper = _robot(files["robot.toml"])
    table, fixtures, cams, light, bins, tools = _cell(files["cell.toml"])
    parts, mates, fixturing = _parts(files["parts.toml"], files["fiducials.toml"], derived)
    _check_fixturing(files["parts.toml"], fixturing, fixtures, parts)
    return Kb(root=root, robot=robot, gripper=gripper, table=table, fixtures=fixtures, cameras=cams,
              parts=parts, mates=mates, fixturing=fixturing, light=light, bins=bins, tools=tools,
              obstacles=read_obstacles(files["cell.toml"], table),
              digest=kb_digest(root))


def kb_digest(root: str | Path | None = None) -> str:
    """Return a hash of every file in kb/ (plan caches are keyed by it)."""
    root = Path(root) if root is not None else default_root()
    h = hashlib.sha256()
    for p in sorted(root.rglob("*")):
        # kb/regrasp/ (G*) and kb/vision/ (calibration, exemplars) are derived from the rest
        # and carry digests of their own sources
        if p.is_file() and p.suffix in (".toml", ".pl", ".json") and \
                p.relative_to(root).parts[0] not in ("regrasp", "vision", "derived"):
            h.update(p.relative_to(root).as_posix().encode())
            h.update(p.read_bytes())
    return h.hexdigest()[:16]


_CACHE: dict[Path, Kb] = {}


def get_kb(root: str | Path | None = None) -> Kb:
    """Return the kb for `root`, loaded once per process."""
    key = Path(root).resolve() if root is not None else default_root()
    if key not in _CACHE:
        _CACHE[key] = load_kb(key)
    return _CACHE[key]
