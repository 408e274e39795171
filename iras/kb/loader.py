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
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from iras.errors import KbError

Vec3 = tuple[float, float, float]

KB_FILES = ("robot.toml", "cell.toml", "parts.toml", "fiducials.toml")


def default_root() -> Path:
    """Return the project's kb/ folder (next to the iras package)."""
    return Path(__file__).resolve().parents[2] / "kb"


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
    shape: str                      # "box_with_blind_hole" | "cylinder"
    mass: float
    friction: float
    color: tuple[float, ...]
    faces: dict[str, Face]
    stable_poses: dict[str, str]    # class name -> face in contact with the table
    grasping: dict[str, Any]
    symmetry: str
    size: Vec3 | None = None        # box: x, y, z
    hole_radius: float = 0.0
    hole_depth: float = 0.0
    radius: float = 0.0             # cylinder
    length: float = 0.0
    fiducials: tuple[Fiducial, ...] = ()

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
    clamp_force: float
    approach: Vec3
    color: tuple[float, ...]
    faces: dict[str, Face]
    name: str = ""


Clamp = Fixture  # the record's old name, kept for its importers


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

    @property
    def clamp(self) -> Fixture:
        """The cell's single fixture; a transition only, it goes once its users name fixtures."""
        if len(self.fixtures) != 1:
            known = ", ".join(sorted(self.fixtures)) or "none"
            raise KbError(f"kb.clamp needs exactly one fixture (the kb has: {known}); "
                          "use kb.fixture(name)")
        return next(iter(self.fixtures.values()))


class _File:
    """One TOML file's text and data, able to locate a dotted key for error messages."""

    def __init__(self, path: Path):
        self.path = path
        try:
            self.text = path.read_text(encoding="utf-8")
        except OSError as exc:
            raise KbError(f"cannot read kb file: {exc.strerror}", path=str(path)) from None
        try:
            self.data = tomllib.loads(self.text)
        except tomllib.TOMLDecodeError as exc:
            line, col = _toml_error_position(str(exc))
            raise KbError(f"TOML syntax: {_strip_position(str(exc))}", path=str(path),
                          line=line, column=col, source_line=self._line(line)) from None
        self.lines = self.text.splitlines()

    def _line(self, line: int | None) -> str | None:
        if line is None:
            return None
        lines = self.text.splitlines()
        return lines[line - 1] if 0 < line <= len(lines) else None

    def locate(self, dotted: str) -> tuple[int | None, int | None]:
        """Return (line, column) of the last component of a dotted key, best effort."""
        parts = dotted.split(".")
        leaf = parts[-1]
        table = ".".join(parts[:-1])
        start = 0
        if table:
            pat = re.compile(r"^\s*\[\[?\s*" + re.escape(table) + r"\s*\]\]?\s*$")
            for i, ln in enumerate(self.lines):
                if pat.match(ln):
                    start = i
                    break
        keypat = re.compile(r"^\s*" + re.escape(leaf) + r"\s*=")
        for i in range(start, len(self.lines)):
            if keypat.match(self.lines[i]):
                return i + 1, self.lines[i].index(leaf) + 1
        tpat = re.compile(r"^\s*\[\[?\s*" + re.escape(dotted) + r"\s*\]\]?")
        for i, ln in enumerate(self.lines):
            if tpat.match(ln):
                return i + 1, ln.index("[") + 1
        return (start + 1 if table else None), None

    def error(self, dotted: str, message: str) -> KbError:
        line, col = self.locate(dotted)
        return KbError(f"{dotted}: {message}", path=str(self.path), line=line, column=col,
                       source_line=self._line(line))

    # typed getters --------------------------------------------------------------------------
    def get(self, dotted: str, kind: str, n: int | None = None, default: Any = ...) -> Any:
        node: Any = self.data
        for p in dotted.split("."):
            if not isinstance(node, dict) or p not in node:
                if default is not ...:
                    return default
                raise self.error(dotted, "missing key")
            node = node[p]
        return self.check(dotted, node, kind, n)

    def check(self, dotted: str, value: Any, kind: str, n: int | None = None) -> Any:
        if kind == "num":
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise self.error(dotted, f"expected a number, got {value!r}")
            if not math.isfinite(value):
                raise self.error(dotted, "expected a finite number")
            return float(value)
        if kind == "pos":
            v = self.check(dotted, value, "num")
            if v <= 0:
                raise self.error(dotted, f"expected a positive number, got {value!r}")
            return v
        if kind == "str":
            if not isinstance(value, str):
                raise self.error(dotted, f"expected a string, got {value!r}")
            return value
        if kind == "vec":
            if not isinstance(value, list) or (n is not None and len(value) != n):
                raise self.error(dotted, f"expected a list of {n} numbers, got {value!r}")
            return tuple(self.check(dotted, x, "num") for x in value)
        if kind == "table":
            if not isinstance(value, dict):
                raise self.error(dotted, "expected a table")
            return value
        if kind == "range":
            v = self.check(dotted, value, "vec", 2)
            if v[0] >= v[1]:
                raise self.error(dotted, f"expected [low, high] with low < high, got {value!r}")
            return v
        raise ValueError(kind)


def _toml_error_position(msg: str) -> tuple[int | None, int | None]:
    m = re.search(r"line (\d+), column (\d+)", msg)
    return (int(m.group(1)), int(m.group(2))) if m else (None, None)


def _strip_position(msg: str) -> str:
    return re.sub(r"\s*\(at line \d+, column \d+\)", "", msg)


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


def _robot(f: _File) -> tuple[Robot, Gripper]:
    dh = "robot.dh"
    vec6 = {k: f.get(f"{dh}.{k}", "vec", 6) for k in ("alpha_deg", "a", "d", "theta_offset_deg")}
    lower = f.get("robot.limits.lower_deg", "vec", 6)
    upper = f.get("robot.limits.upper_deg", "vec", 6)
    for i, (lo, hi) in enumerate(zip(lower, upper)):
        if lo >= hi:
            raise f.error("robot.limits.upper_deg", f"joint {i + 1}: upper limit {hi} <= lower {lo}")
    robot = Robot(
        base=f.get("robot.base", "vec", 4),
        shoulder_height=f.get("robot.shoulder_height", "pos"),
        alpha_deg=vec6["alpha_deg"], a=vec6["a"], d=vec6["d"],
        theta_offset_deg=vec6["theta_offset_deg"],
        flange=f.get(f"{dh}.flange", "pos"),
        lower=tuple(math.radians(x) for x in lower),
        upper=tuple(math.radians(x) for x in upper),
        max_velocity=tuple(math.radians(x) for x in
                           f.get("robot.limits.max_velocity_deg_s", "vec", 6)),
        links=f.get("robot.links", "table"),
    )
    g = "gripper"
    gripper = Gripper(
        max_opening=f.get(f"{g}.max_opening", "pos"),
        min_opening=f.get(f"{g}.min_opening", "num"),
        palm_size=f.get(f"{g}.palm_size", "vec", 3),
        finger_size=f.get(f"{g}.finger_size", "vec", 3),
        flange_to_tool=f.get(f"{g}.flange_to_tool", "pos"),
        grip_force=f.get(f"{g}.grip_force", "pos"),
        finger_friction=f.get(f"{g}.finger_friction", "pos"),
        mass=f.get(f"{g}.mass", "pos"),
    )
    return robot, gripper


def _fixture(f: _File, name: str) -> Fixture:
    base = f"fixtures.{name}"
    pose = f.get(f"{base}.pose", "vec", 3)
    return Fixture(
        pose=(pose[0], pose[1], math.radians(pose[2])),
        base_size=f.get(f"{base}.base_size", "vec", 3),
        jaw_size=f.get(f"{base}.jaw_size", "vec", 3),
        fixed_jaw_x=f.get(f"{base}.fixed_jaw_x", "num"),
        max_opening=f.get(f"{base}.max_opening", "pos"),
        min_opening=f.get(f"{base}.min_opening", "num"),
        clamp_force=f.get(f"{base}.clamp_force", "pos"),
        approach=f.get(f"{base}.approach", "vec", 3), color=f.get(f"{base}.color", "vec", 4),
        faces={k: _face(f, f"{base}.faces.{k}", v)
               for k, v in f.get(f"{base}.faces", "table").items()},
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
        friction=f.get("table.friction", "pos"), color=f.get("table.color", "vec", 4),
        regions=regions,
    )
    fixtures = {name: _fixture(f, name) for name in f.get("fixtures", "table")}
    cams = {name: Camera(name, f.check(f"cameras.{name}", v, "table"))
            for name, v in f.get("cameras", "table").items()}
    for name in ("overhead", "gripper"):
        if name not in cams:
            raise f.error("cameras", f"missing camera '{name}'")
    light = f.get("light", "table", default={})
    bins = tuple(f.data.get("bins", []))
    tools = tuple(f.data.get("tools", []))
    return table, fixtures, cams, light, bins, tools


def _parts(f: _File, fid: _File) -> tuple[dict[str, Part], dict, dict]:
    marks: dict[str, list[Fiducial]] = {}
    for i, m in enumerate(fid.data.get("fiducial", [])):
        where = f"fiducial[{i}]"
        verts = m.get("vertices")
        if not isinstance(verts, list) or len(verts) != 3:
            raise fid.error("fiducial.vertices", f"{where}: expected three vertices")
        vs = tuple(fid.check("fiducial.vertices", v, "vec", 3) for v in verts)
        mk = Fiducial(fid.check("fiducial.part", m.get("part"), "str"),
                      fid.check("fiducial.face", m.get("face"), "str"), vs)  # type: ignore[arg-type]
        marks.setdefault(mk.part, []).append(mk)
    parts: dict[str, Part] = {}
    for name, p in f.get("parts", "table").items():
        base = f"parts.{name}"
        shape = f.get(f"{base}.shape", "str")
        faces = {k: _face(f, f"{base}.faces.{k}", v)
                 for k, v in f.get(f"{base}.faces", "table").items()}
        stable = {k: f.check(f"{base}.stable_poses.{k}", v, "str")
                  for k, v in f.get(f"{base}.stable_poses", "table").items()}
        for cls, face in stable.items():
            if face not in faces:
                raise f.error(f"{base}.stable_poses.{cls}", f"unknown face '{face}'")
        kw: dict[str, Any] = {}
        if shape == "box_with_blind_hole":
            kw["size"] = f.get(f"{base}.size", "vec", 3)
            kw["hole_radius"] = f.get(f"{base}.hole_radius", "pos")
            kw["hole_depth"] = f.get(f"{base}.hole_depth", "pos")
            if kw["hole_depth"] >= kw["size"][2]:
                raise f.error(f"{base}.hole_depth", "a blind hole must be shallower than the part")
        elif shape == "cylinder":
            kw["radius"] = f.get(f"{base}.radius", "pos")
            kw["length"] = f.get(f"{base}.length", "pos")
        else:
            raise f.error(f"{base}.shape",
                          f"unknown shape '{shape}' (expected box_with_blind_hole or cylinder)")
        for mk in marks.get(name, []):
            if mk.face not in faces:
                raise fid.error("fiducial.face", f"part {name}: unknown face '{mk.face}'")
        parts[name] = Part(
            name=name, shape=shape, mass=f.get(f"{base}.mass", "pos"),
            friction=f.get(f"{base}.friction", "pos"), color=f.get(f"{base}.color", "vec", 4),
            faces=faces, stable_poses=stable, grasping=f.get(f"{base}.grasping", "table"),
            symmetry=f.get(f"{base}.symmetry", "str"),
            fiducials=tuple(marks.get(name, [])), **kw)
    for mk_part in marks:
        if mk_part not in parts:
            raise fid.error("fiducial.part", f"unknown part '{mk_part}'")
    mates = f.data.get("mates", {})
    for mname, m in mates.items():
        for role in ("holder", "inserted"):
            if m.get(role) not in parts:
                raise f.error(f"mates.{mname}.{role}", f"unknown part {m.get(role)!r}")
        f.get(f"mates.{mname}.block_from_peg", "vec", 6)
        f.get(f"mates.{mname}.mate_vector", "vec", 3)
    fixturing = f.data.get("fixturing", {})
    for fname, fx in fixturing.items():
        if fx.get("part") not in parts:
            raise f.error(f"fixturing.{fname}.part", f"unknown part {fx.get('part')!r}")
    return parts, mates, fixturing


def _check_fixturing(f: _File, fixturing: dict, fixtures: dict[str, Fixture],
                     parts: dict[str, Part]) -> None:
    """Every fixturing entry names a known fixture, and its face pairs that fixture's faces."""
    for fname, fx in fixturing.items():
        key = f"fixturing.{fname}"
        fixture_name = f.check(f"{key}.fixture", fx.get("fixture"), "str")
        if fixture_name not in fixtures:
            known = ", ".join(sorted(fixtures)) or "none"
            raise f.error(f"{key}.fixture", f"unknown fixture '{fixture_name}' (known: {known})")
        fixture = fixtures[fixture_name]
        pairs = fx.get("contact_face_pairs", [])
        if not isinstance(pairs, list):
            raise f.error(f"{key}.contact_face_pairs", "expected a list of [fixture face, part face]")
        for i, pair in enumerate(pairs):
            if not (isinstance(pair, list) and len(pair) == 2
                    and all(isinstance(x, str) for x in pair)):
                raise f.error(f"{key}.contact_face_pairs",
                              f"pair {i + 1}: expected [fixture face, part face], got {pair!r}")
            cf, of = pair
            if cf not in fixture.faces:
                raise f.error(f"{key}.contact_face_pairs",
                              f"pair {i + 1}: unknown face '{cf}' of fixture '{fixture_name}'")
            if of not in parts[fx["part"]].faces:
                raise f.error(f"{key}.contact_face_pairs",
                              f"pair {i + 1}: unknown part face '{of}'")


def load_kb(root: str | Path | None = None) -> Kb:
    """Read and validate every kb file under `root` (default: the project's kb/)."""
    root = Path(root) if root is not None else default_root()
    files = {name: _File(root / name) for name in KB_FILES}
    robot, gripper = _robot(files["robot.toml"])
    table, fixtures, cams, light, bins, tools = _cell(files["cell.toml"])
    parts, mates, fixturing = _parts(files["parts.toml"], files["fiducials.toml"])
    _check_fixturing(files["parts.toml"], fixturing, fixtures, parts)
    return Kb(root=root, robot=robot, gripper=gripper, table=table, fixtures=fixtures, cameras=cams,
              parts=parts, mates=mates, fixturing=fixturing, light=light, bins=bins, tools=tools,
              digest=kb_digest(root))


def kb_digest(root: str | Path | None = None) -> str:
    """Return a hash of every file in kb/ (plan caches are keyed by it)."""
    root = Path(root) if root is not None else default_root()
    h = hashlib.sha256()
    for p in sorted(root.rglob("*")):
        # kb/regrasp/ (G*) and kb/vision/ (calibration, exemplars) are derived from the rest
        # and carry digests of their own sources
        if p.is_file() and p.suffix in (".toml", ".pl", ".json") and \
                p.relative_to(root).parts[0] not in ("regrasp", "vision"):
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
