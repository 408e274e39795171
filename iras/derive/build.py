"""`iras kb build`: derive everything a part needs from its description in kb/parts.toml.

For each part: the stable pose classes (convex hull and centre of mass, iras.geometry.stable;
each checked by releasing the part tilted off its face in the cell, iras.cell.drop), the grasp
set (checked collision-free against the part with fcl), the placement classes, G* (stored in
kb/regrasp/<part>.json), the cell's collision bodies (kb/derived/<part>.urdf), the vision class
models and silhouettes; then the vision exemplars of every class (kb/vision/exemplars.json,
retrained only when a part's description changed). Each derived file carries the digest of
what it was derived from; `--check` reports what is stale and writes nothing.

What the data is:
  BuildReport.stale = list of "path: why" lines (check) ; .built = {part: derived record}
"""

from __future__ import annotations

import argparse
import sys
import time
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from iras.errors import IrasError
from iras.kb import derived as D
from iras.kb import loader

TRAIN_SEED = 0              # the shipped exemplars' session
TRAIN_PER_CLASS = 6
DROP_TILT_DEG = 8.0         # below iras.geometry.stable.TIP_MIN_DEG: a class survives it
RANDOM_DROPS = 12


class BuildError(IrasError):
    """A derivation failed its own check (a class the part does not rest in, a grasp that
    collides with the part)."""


@dataclass
class BuildReport:
    root: Path
    built: dict[str, dict] = field(default_factory=dict)
    stale: list[str] = field(default_factory=list)
    trained: bool = False
    seconds: float = 0.0


def _class_name(part: str, face: str) -> str:
    return f"{part}_{face}"


def check_symmetry(part) -> str:
    """Return why the declared symmetry does not map the part onto itself ("" when it does):
    c2z needs every hole matched by one at (-x, -y); cylinder only fits a cylinder."""
    if part.symmetry == "cylinder" and part.solid != "cylinder":
        return "symmetry 'cylinder' is for cylinders"
    if part.symmetry == "c2z":
        if part.solid != "box":
            return "symmetry 'c2z' is for boxes (a cylinder's is 'cylinder')"
        for h in part.holes:
            if not any(abs(o.x + h.x) < 1e-9 and abs(o.y + h.y) < 1e-9 and o.radius == h.radius
                       and o.depth == h.depth and o.through == h.through for o in part.holes):
                return (f"symmetry 'c2z', but hole '{h.name}' at ({h.x:g}, {h.y:g}) has no twin "
                        f"at ({-h.x:g}, {-h.y:g}) (say symmetry = \"none\")")
    return ""


def derive_stable(kb, name: str, drops: int = RANDOM_DROPS) -> dict[str, Any]:
    """Return the stable classes of part `name` (declared ones checked), with the hull
    candidates and the drop checks; raise BuildError when the cell disagrees."""
    from iras.cell.drop import drop_check
    from iras.geometry.stable import candidates
    part = kb.part(name)
    why = check_symmetry(part)
    if why:
        raise BuildError(f"parts.{name}.symmetry: {why}")
    cands = candidates(part)
    by_face = {c.face: c for c in cands if c.face}
    if part.stable_poses:             # declared in parts.toml: each must be a derived class
        poses = dict(part.stable_poses)
        for cls, face in poses.items():
            c = by_face.get(face)
            if c is None or not c.stable:
                why = c.reason if c is not None else "not a face of the convex hull"
                raise BuildError(f"parts.{name}.stable_poses.{cls}: face {face} is not a stable "
                                 f"class: {why}")
    else:
        poses = {_class_name(name, c.face): c.face for c in cands if c.stable}
        if not poses:
            raise BuildError(f"parts.{name}: no stable resting face ("
                             + "; ".join(f"{c.face}: {c.reason}" for c in cands) + ")")
    rep = drop_check(kb, name, sorted(set(poses.values())), DROP_TILT_DEG, drops)
    for cls, face in poses.items():
        if not rep.returns(face):
            raise BuildError(f"parts.{name}: class {cls} (face {face}) is predicted stable, but "
                             f"released {DROP_TILT_DEG:g} deg off it in the cell the part "
                             f"came to rest on {', '.join(f or 'no face' for f in rep.tilted[face])}")
    unpredicted = sorted(f for f in rep.random if f in part.faces and f not in poses.values())
    return {
        "stable_poses": poses,
        "candidates": [{"face": c.face, "normal": list(c.normal), "margin": round(c.margin, 6),
                        "com_height": round(c.com_height, 6), "tip_deg": round(c.tip_deg, 3),
                        "stable": c.stable, "reason": c.reason} for c in cands],
        "drops": {"tilt_deg": DROP_TILT_DEG, "tilted": {f: list(v) for f, v in rep.tilted.items()},
                  "random": rep.random, "unpredicted": unpredicted},
    }


def derive_grasps(name: str) -> dict[str, Any]:
    """Return the grasp set's record; raise BuildError if a grasp collides with the part."""
    import numpy as np

    from iras.geometry.collision import gripper_shapes, part_shape, shapes_collide
    from iras.geometry.grasps import excluded_features, grasp_classes, grasps
    gs = grasps(name)
    me = part_shape(name, np.eye(4))
    for g in gs:
        for s in gripper_shapes(g.object_from_tool, g.width + 0.001):
            if shapes_collide(s, me):
                raise BuildError(f"{name}: grasp {g.name} ({'/'.join(g.faces)}): the "
                                 f"{s.name} collides with the part")
    per_pair = Counter("/".join(g.faces) for g in gs)
    return {"n": len(gs), "classes": len(set(grasp_classes(name).values())),
            "by_faces": dict(sorted(per_pair.items())),
            "widths": sorted({round(g.width, 6) for g in gs}),
            "excluded": [[f"{a}/{b}", why] for (a, b), why in excluded_features(name)]}


def derive_graph(name: str, store: bool) -> dict[str, Any]:
    """Build G* of the part (stored in kb/regrasp/) and return its connectivity."""
    from iras.geometry.regrasp_graph import build_graph
    g = build_graph(name, store=store)
    comps = components(list(g.usable), [(a, b) for a, b, _ in g.arcs])
    return {"vertices": len(g.usable), "with_grasps": sum(1 for v in g.usable.values() if v),
            "arcs": len(g.arcs), "components": len(comps),
            "largest": max((len(c) for c in comps), default=0), "digest": g.digest}


def components(vertices: list[str], edges: list[tuple[str, str]]) -> list[list[str]]:
    """Return the connected components of an undirected graph (each sorted)."""
    parent = {v: v for v in vertices}

    def find(v: str) -> str:
        while parent[v] != v:
            parent[v] = parent[parent[v]]
            v = parent[v]
        return v

    for a, b in edges:
        parent[find(a)] = find(b)
    out: dict[str, list[str]] = {}
    for v in vertices:
        out.setdefault(find(v), []).append(v)
    return sorted((sorted(c) for c in out.values()), key=lambda c: (-len(c), c))


def derive_vision(kb, name: str) -> dict[str, Any]:
    """Return each class's silhouette from above (top outline, holes, mark) at yaw 0."""
    from iras.vision.models import class_models
    out = {}
    for cls, m in class_models(kb).items():
        if m.part == name:
            out[cls] = {"shape": m.shape, "top": m.top, "top_z": round(m.top_z, 6),
                        "outline": [[round(float(x), 6) for x in p] for p in m.outline],
                        "radius": m.radius, "length": m.length,
                        "holes": [[round(float(x), 6) for x in h] for h in m.hole_discs],
                        "mark": None if m.mark is None else
                        [[round(float(x), 6) for x in p] for p in m.mark],
                        "handed": m.handed}
    return out


def _fresh(root: Path):
    """Forget every cached kb of `root` and return it loaded again."""
    from iras.geometry import kbcache
    loader._CACHE.pop(root, None)
    kbcache.reset()
    return loader.get_kb(root)


def check(root: Path) -> list[str]:
    """Return a line per stale or missing derived file (nothing written)."""
    from iras.geometry.regrasp_graph import graph_path, is_stale
    from iras.vision import train
    kb0 = loader.load_kb(root, derived=False)
    out = []
    for name, p in sorted(kb0.parts.items()):
        if not D.is_current(root, name, p.digest):
            out.append(f"{D.path_of(root, name)}: missing or stale")
    if any(not p.stable_poses for p in kb0.parts.values()) and out:
        return out      # the kb itself cannot be loaded until they are built
    prev = list(loader._ROOT)
    loader.use_root(root)
    try:
        kb = _fresh(root)
        for name in sorted(kb.parts):
            if is_stale(name):
                out.append(f"{graph_path(name)}: missing or stale")
        ex = root / "vision" / "exemplars.json"
        if not ex.exists():
            out.append(f"{ex}: missing")
        else:
            import json
            stale = train.stale_parts(kb, json.loads(ex.read_text(encoding="utf-8")).get("parts"))
            if stale:
                out.append(f"{ex}: stale for {', '.join(stale)}")
    finally:
        loader._ROOT[:] = prev
    return out


def build(root: str | Path | None = None, drops: int = RANDOM_DROPS,
          train_vision: bool = True, log=print, retrain: bool = False) -> BuildReport:
    """Derive and store everything of every part of the kb folder `root`."""
    t0 = time.perf_counter()
    root = Path(root).resolve() if root is not None else loader.default_root()
    rep = BuildReport(root)
    kb0 = loader.load_kb(root, derived=False)
    stable = {}
    for name in sorted(kb0.parts):
        stable[name] = derive_stable(kb0, name, drops)
        D.write(root, name, kb0.part(name).digest, stable[name])   # the loader needs them next
    prev = list(loader._ROOT)
    loader.use_root(root)
    try:
        kb = _fresh(root)
        from iras.cell.bodies import holed_box_boxes, part_urdf
        from iras.geometry.placements import placements, stable_classes
        for name in sorted(kb.parts):
            part = kb.part(name)
            urdf = root / D.FOLDER / f"{name}.urdf"
            urdf.write_text(part_urdf(part), encoding="utf-8")
            body = {
                **stable[name],
                "classes": [{"name": c.name, "face": c.face, "merged": list(c.merged),
                             "margin": round(c.margin, 6), "yaw_period_deg": c.yaw_period_deg}
                            for c in stable_classes(name)],
                "placements": [v.name for v in placements(name)],
                "grasps": derive_grasps(name),
                "graph": derive_graph(name, store=True),
                "bodies": {"urdf": urdf.name, "collision_boxes":
                           len(holed_box_boxes(part, covering=False)) if part.solid == "box"
                           else 0, "holes": [h.name for h in part.holes]},
                "silhouettes": derive_vision(kb, name),
            }
            D.write(root, name, part.digest, body)
            rep.built[name] = body
            g = body["graph"]
            log(f"{name}: {len(body['stable_poses'])} stable classes, "
                f"{len(body['placements'])} placements, {body['grasps']['n']} grasps, "
                f"G* {g['vertices']} vertices / {g['arcs']} arcs / {g['components']} component(s)")
        if train_vision:
            rep.trained = _train_if_stale(kb, root, log, retrain)
    finally:
        loader._ROOT[:] = prev
        from iras.geometry import kbcache
        kbcache.reset()
    rep.seconds = time.perf_counter() - t0
    return rep


def _train_if_stale(kb, root: Path, log, force: bool = False) -> bool:
    """Retrain the exemplars of every class when a part changed since they were trained (or
    `force`: the cell's rendering of the parts changed)."""
    import json

    from iras.cell import Cell
    from iras.vision import calibration, train
    path = root / "vision" / "exemplars.json"
    if not force and path.exists() and not train.stale_parts(
            kb, json.loads(path.read_text(encoding="utf-8")).get("parts")):
        return False
    t0 = time.perf_counter()
    with Cell(kb, parts=tuple(sorted(kb.parts))) as cell:   # every part (the scene names two)
        cals = calibration.load(kb)
        ex, counts = train.train(cell, cals, TRAIN_SEED, TRAIN_PER_CLASS)
        train.save(ex, kb, TRAIN_SEED, TRAIN_PER_CLASS, counts, path)
    log(f"vision: exemplars of {len(counts)} classes -> {path} "
        f"({time.perf_counter() - t0:.0f} s)")
    return True


def main(argv: list[str] | None = None) -> int:
    """Run `iras kb build` / `iras kb show PART`; return the exit status."""
    ap = argparse.ArgumentParser(prog="iras kb", description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    b = sub.add_parser("build", help="derive and store every part's classes, grasps, G*, "
                                     "bodies and vision models")
    b.add_argument("--kb", help="the kb folder (default: the project's kb/)")
    b.add_argument("--check", action="store_true", help="exit 1 if anything is stale; write nothing")
    b.add_argument("--drops", type=int, default=RANDOM_DROPS,
                   help=f"random drops per part in the cell (default {RANDOM_DROPS})")
    b.add_argument("--no-vision", action="store_true", help="do not retrain the exemplars")
    b.add_argument("--retrain", action="store_true",
                   help="retrain the exemplars even if no part changed (the cell's models did)")
    s = sub.add_parser("show", help="print a part's derived data and render a PNG sheet")
    s.add_argument("part")
    s.add_argument("--kb", help="the kb folder (default: the project's kb/)")
    s.add_argument("--png", help="the sheet's path (default: /tmp/iras-kb-PART.png)")
    args = ap.parse_args(argv)
    root = Path(args.kb).resolve() if args.kb else loader.default_root()
    if not (root / "parts.toml").is_file():
        print(f"iras kb: {root}: not a kb folder (no parts.toml)", file=sys.stderr)
        return 2
    try:
        if args.cmd == "show":
            from iras.derive.show import show
            return show(root, args.part, Path(args.png) if args.png else None)
        if args.check:
            stale = check(root)
            for line in stale:
                print(line)
            print("stale: run 'iras kb build'" if stale else f"{root}: every derived file is current")
            return 1 if stale else 0
        rep = build(root, args.drops, not args.no_vision, retrain=args.retrain)
        print(f"built {len(rep.built)} part(s) in {root} ({rep.seconds:.1f} s)")
        return 0
    except IrasError as exc:
        print(f"iras kb: {exc}", file=sys.stderr)
        return 2
