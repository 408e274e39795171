"""The kb as Prolog facts in an Engine, so the REPL can ask `?- stable_pose(peg, P).`

What the data is (every fact static; vectors are lists of floats, key-value lists are K-V):
  part(Part)                        shape(Part, Shape)
  face(Part, Face, [Nx,Ny,Nz], Offset)        plane n . p = Offset in the part frame
  stable_pose(Part, Class)          stable_pose(Part, Class, Face)   (face on the table)
  stable_classes(Part, [Class, ...])
  fiducial(Part, Face, [V1,V2,V3])
  fixture(Fixture)                  fixture_face(Fixture, Face, Normal, Offset)
  approach_point(Thing, Point)      a fixture: [x,y,z] in its frame; a part or a mate:
                                    retreat(Distance) back along the approach direction
  contact_face_pairs(Part, Fixture, [FixtureFace-PartFace, ...])
  mate(Name, Holder, Inserted, Props)         mate_faces(Name, [InsertedFace-HolderFace, ...])
  mate_transform(Name, [X,Y,Z,Roll,Pitch,Yaw])  the inserted part in the holder (m, degrees)
  mate_vector(Name, [Vx,Vy,Vz])     the insertion direction in the holder frame
  fixturing(Name, Part, Fixture, [FixtureFace-PartFace, ...])
  robot_param(Key, Value)           gripper(Key, Value)
  table(Key, Value)                 table_region(Name, [X0,X1], [Y0,Y1])
  bin(Name, Props)                  tool(Name, Kind)          camera(Name, Props)
and kb/goals.pl: goal(Name, Goal), initial_state(Name, Facts), goal_variable/3. The grasp
facts, grasp(Part, GraspId, feature(Kind, Face1, Face2)), are the geometry's
(iras.geometry.grasps.grasp_facts): a session adds them.
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

from iras.logic.terms import Struct, Term, mklist

# how far back along its approach direction the gripper starts a pickup or putdown (metres);
# the geometry's `default` approach (iras.geometry.predicates reachable/3)
PICK_RETREAT = 0.08

GOALS_FILE = "goals.pl"


def to_term(x) -> Term:
    """Convert a Python value from the kb into a term (dicts become K-V lists)."""
    if isinstance(x, bool):
        return "true" if x else "false"
    if isinstance(x, (int, float, str, Struct)):
        return x
    if isinstance(x, (list, tuple)):
        return mklist([to_term(e) for e in x])
    if isinstance(x, dict):
        return mklist([Struct("-", (str(k), to_term(v))) for k, v in x.items()])
    return str(x)


def f(name: str, *args) -> Term:
    return Struct(name, tuple(to_term(a) for a in args)) if args else name


def kb_facts(kb=None) -> list[Term]:
    """Return the static knowledge of the cell as a list of fact terms."""
    if kb is None:
        from iras.kb import get_kb

        kb = get_kb()
    out: list[Term] = []
    for name, p in kb.parts.items():
        out.append(f("part", name))
        out.append(f("shape", name, p.shape))
        for face in p.faces.values():
            out.append(f("face", name, face.name, list(face.normal), face.offset))
        for cls, face in p.stable_poses.items():
            out.append(f("stable_pose", name, cls))
            out.append(f("stable_pose", name, cls, face))
        out.append(f("stable_classes", name, list(p.stable_poses)))
        for m in p.fiducials:
            out.append(f("fiducial", name, m.face, [list(v) for v in m.vertices]))
        out.append(f("approach_point", name, Struct("retreat", (PICK_RETREAT,))))
    for name, c in kb.fixtures.items():
        out.append(f("fixture", name))
        for face in c.faces.values():
            out.append(f("fixture_face", name, face.name, list(face.normal), face.offset))
        out.append(f("approach_point", name, list(c.approach)))
    for fx in kb.fixturing.values():
        pairs = [Struct("-", (cf, of)) for cf, of in fx.get("contact_face_pairs", [])]
        out.append(Struct("contact_face_pairs", (fx["part"], fx["fixture"], mklist(pairs))))
    for xname, fx in kb.fixturing.items():
        pairs = [Struct("-", (cf, of)) for cf, of in fx.get("contact_face_pairs", [])]
        out.append(Struct("fixturing", (xname, fx["part"], fx["fixture"], mklist(pairs))))
    for mname, m in kb.mates.items():
        props = {k: v for k, v in m.items() if k not in ("holder", "inserted", "mate_faces")}
        out.append(f("mate", mname, m["holder"], m["inserted"], props))
        pairs = [Struct("-", (a, b)) for a, b in m.get("mate_faces", [])]
        out.append(Struct("mate_faces", (mname, mklist(pairs))))
        tm = m.get(f"{m['holder']}_from_{m['inserted']}", m.get("holder_from_inserted"))
        if tm is not None:
            out.append(f("mate_transform", mname, [float(x) for x in tm]))
        if "mate_vector" in m:
            out.append(f("mate_vector", mname, [float(x) for x in m["mate_vector"]]))
        if "approach_distance" in m:
            out.append(f("approach_point", mname, Struct("retreat",
                                                         (float(m["approach_distance"]),))))
    r = kb.robot
    for key in ("base", "shoulder_height", "alpha_deg", "a", "d", "theta_offset_deg", "flange",
                "lower", "upper", "max_velocity"):
        out.append(f("robot_param", key, getattr(r, key)))
    g = kb.gripper
    for key in ("max_opening", "min_opening", "palm_size", "finger_size", "flange_to_tool",
                "grip_force", "finger_friction", "mass"):
        out.append(f("gripper", key, getattr(g, key)))
    t = kb.table
    for key in ("height", "x_range", "y_range", "thickness", "friction"):
        out.append(f("table", key, getattr(t, key)))
    regions = dict(t.regions)
    for key in sorted(regions):
        if key.endswith("_x") and key[:-2] + "_y" in regions:
            base = key[:-2]
            out.append(f("table_region", base, regions[key], regions[base + "_y"]))
    for key in sorted(regions):
        if not (key.endswith("_x") and key[:-2] + "_y" in regions) and \
                not (key.endswith("_y") and key[:-2] + "_x" in regions):
            out.append(f("table", key, regions[key]))
    for b in kb.bins:
        out.append(f("bin", b.get("name", "bin"), {k: v for k, v in b.items() if k != "name"}))
    for tool in kb.tools:
        out.append(f("tool", tool.get("name", "tool"), tool.get("kind", "tool")))
    for cam in kb.cameras.values():
        out.append(f("camera", cam.name, cam.params))
    return out


def goals_path(kb=None) -> Path:
    if kb is not None:
        return Path(kb.root) / GOALS_FILE
    from iras.kb.loader import default_root

    return default_root() / GOALS_FILE


@lru_cache(maxsize=4)
def _goals_cached(path: str, mtime: float) -> tuple:
    from iras.logic.reader import Reader

    text = Path(path).read_text(encoding="utf-8")
    return tuple(item.term for item in Reader().read_clauses(text, path))


def goals_terms(kb=None) -> tuple:
    """Return the clauses of kb/goals.pl as terms (empty if the file is missing)."""
    p = goals_path(kb)
    if not p.exists():
        return ()
    return _goals_cached(str(p), p.stat().st_mtime)


def load_kb_facts(engine, kb=None, goals: bool = True) -> int:
    """Add the kb facts (and kb/goals.pl) to `engine`; return how many facts were added."""
    facts = kb_facts(kb)
    for t in facts:
        engine.add_clause(t)
    if goals:
        p = goals_path(kb)
        if p.exists():
            engine.consult(str(p))
    return len(facts)
