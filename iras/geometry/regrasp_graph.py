"""The grasp-placement graph G* and regrasp planning (Sec. VIII; Tournassoud, Lozano-Perez and
Mazer).

What the data is:
  vertex  = a Placement name (stable class x yaw) at the fixed putdown spot: the centre of the
            kb's reserved putdown region
  usable  = dict vertex -> sorted grasp names usable there (fingers and palm clear the table,
            the arm reaches the grasp and its approach point in one configuration)
  arc     = (v1, v2, grasps usable at both): put down with one of them at v1, pick up at v2...

G* does not depend on the task, so it is stored in kb/regrasp/<part>.json with the digest of the
kb data it was computed from (geometry_digest); a stale or missing file is recomputed (and rewritten by
`build_graph(part, store=True)` or `python -m iras.geometry.regrasp_graph`). Per task,
`plan_regrasp` adds P0 (the sensed pose) and Pf (the grasps the next action needs) and runs a
breadth-first search: the fewest putdowns, ties broken by vertex and grasp order.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import logging
import sys
from collections import deque
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import NamedTuple

import numpy as np

from iras.errors import IrasError
from iras.geometry.grasps import Grasp, grasp, grasp_classes, grasps
from iras.geometry.kbcache import get_kb
from iras.geometry.placements import Placement, placement, placements
from iras.geometry.reach import reachable_many
from iras.kb.files import JsonFile, content_digest, write_atomic

GSTAR_VERSION = 1

log = logging.getLogger("iras.geometry.regrasp_graph")


def _order(part: str) -> dict[str, int]:
    return {g.name: i for i, g in enumerate(grasps(part))}


@dataclass(frozen=True)
class GraspPlacementGraph:
    """G* of one part. usable: vertex -> grasp names usable there; arcs are labelled with grasp
    CLASSES (iras.geometry.grasps.grasp_classes: one physical grasp of a symmetric part may carry
    several names, since its frame is defined only up to the symmetry)."""
    part: str
    digest: str
    putdown: tuple[float, float]
    usable: dict[str, tuple[str, ...]]
    arcs: tuple[tuple[str, str, tuple[str, ...]], ...]

    @property
    def vertices(self) -> tuple[str, ...]:
        return tuple(self.usable)

    def neighbours(self, v: str) -> list[tuple[str, tuple[str, ...]]]:
        """Return (vertex, shared grasps) for every arc at v, in vertex order."""
        out = []
        for a, b, gs in self.arcs:
            if a == v:
                out.append((b, gs))
            elif b == v:
                out.append((a, gs))
        return sorted(out)


class RegraspStep(NamedTuple):
    """Pick the part with `grasp` (named in the frame of the pose it is picked from) and put it
    down at placement vertex `placement` (the same physical grasp, named `put_grasp` in the
    placement's frame); the next step picks it there."""
    grasp: str
    placement: str
    put_grasp: str


@dataclass(frozen=True)
class RegraspPlan:
    """Pick with steps[i].grasp, put down at steps[i].placement, ...; then pick with
    final_grasp. ok=False carries the reason; n_regrasps = len(steps)."""
    ok: bool
    steps: tuple[RegraspStep, ...] = ()
    final_grasp: str | None = None      # named in the frame of the goal pose (e.g. PTm)
    reason: str = ""
    putdown: tuple[float, float] | None = None
    final_pick: str | None = None       # the same grasp named in the last pickup pose's frame

    @property
    def n_regrasps(self) -> int:
        return len(self.steps)


def geometry_digest(kb=None) -> str:
    """Return the hash of the kb data G* depends on: robot, gripper, table and regions, fixtures,
    parts, mates and fixturing (parsed values, so comments, cameras or lights do not count)."""
    kb = kb or get_kb()

    def plain(x):
        if dataclasses.is_dataclass(x):
            return {f.name: plain(getattr(x, f.name)) for f in dataclasses.fields(x)
                    if f.name not in ("fiducials", "digest")}
        if isinstance(x, dict):
            return {str(k): plain(v) for k, v in sorted(x.items())}
        if isinstance(x, (list, tuple)):
            return [plain(v) for v in x]
        if isinstance(x, float):
            return repr(x)
        return x

    data = {"version": GSTAR_VERSION, "robot": plain(kb.robot), "gripper": plain(kb.gripper),
            "table": plain(kb.table), "fixtures": plain(kb.fixtures), "parts": plain(kb.parts),
            "mates": plain(kb.mates), "fixturing": plain(kb.fixturing)}
    text = json.dumps(data, sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def putdown_spot(kb=None) -> tuple[float, float]:
    """Return the fixed putdown spot: the centre of the reserved putdown region."""
    r = (kb or get_kb()).table.regions
    return (sum(r["putdown_x"]) / 2, sum(r["putdown_y"]) / 2)


def usable_grasps(part: str, world_from_object: np.ndarray,
                  gs: Iterable[Grasp] | None = None) -> list[Grasp]:
    """Return the grasps usable (reachable, collision-free) for the part resting there."""
    gs = list(grasps(part) if gs is None else gs)
    return [g for g, r in zip(gs, reachable_many(gs, world_from_object, reasons=False)) if r.ok]


def compute_graph(part: str) -> GraspPlacementGraph:
    """Compute G* of `part` (every placement vertex x every grasp)."""
    x, y = putdown_spot()
    usable: dict[str, tuple[str, ...]] = {}
    for v in placements(part):
        usable[v.name] = tuple(g.name for g in usable_grasps(part, v.world_from_object(x, y)))
    names = list(usable)
    cls = grasp_classes(part)
    arcs = []
    for i, a in enumerate(names):
        sa = {cls[g] for g in usable[a]}
        for b in names[i + 1:]:
            shared = tuple(sorted({cls[g] for g in usable[b]} & sa, key=_order(part).get))
            if shared:
                arcs.append((a, b, shared))
    return GraspPlacementGraph(part, geometry_digest(), (x, y), usable, tuple(arcs))


def graph_path(part: str) -> Path:
    """Return kb/regrasp/<part>.json."""
    return Path(get_kb().root) / "regrasp" / f"{part}.json"


class RegraspFileError(IrasError):
    """A kb/regrasp/<part>.json file is damaged, of the wrong shape or edited."""


def _content(g: GraspPlacementGraph) -> dict:
    """Everything a stored G* says but its content digest."""
    return {"part": g.part, "digest": g.digest, "version": GSTAR_VERSION,
            "putdown": list(g.putdown),
            "usable": {k: list(v) for k, v in g.usable.items()},
            "arcs": [[a, b, list(s)] for a, b, s in g.arcs]}


def _to_json(g: GraspPlacementGraph) -> str:
    body = _content(g)
    return json.dumps({"content_digest": content_digest(body), **body}, indent=1) + "\n"


def read_graph(path: Path, part: str) -> GraspPlacementGraph:
    """Read and check a stored G* (shape, names, content digest); raise RegraspFileError."""
    f = JsonFile(path, RegraspFileError)
    d = f.table(f.read(), "", ("part", "digest", "version", "content_digest", "putdown",
                                "usable", "arcs"))
    if f.text(d["part"], "part") != part:
        f.fail("part", f"is {d['part']!r}, expected {part!r}")
    if f.integer(d["version"], "version") != GSTAR_VERSION:
        f.fail("version", f"is {d['version']}, expected {GSTAR_VERSION}")
    f.text(d["digest"], "digest")
    putdown = f.numbers(d["putdown"], "putdown", 2)
    usable = f.table(d["usable"], "usable")
    for v, gs in usable.items():
        for i, g in enumerate(f.seq(gs, f"usable.{v}")):
            f.text(g, f"usable.{v}[{i}]")
    arcs = f.seq(d["arcs"], "arcs")
    for i, arc in enumerate(arcs):
        a, b, shared = f.seq(arc, f"arcs[{i}]", 3)
        for end in (a, b):
            if not isinstance(end, str) or end not in usable:
                f.fail(f"arcs[{i}]", f"{end!r} is not a vertex of usable")
        for g in f.seq(shared, f"arcs[{i}][2]"):
            f.text(g, f"arcs[{i}][2]")
    body = {k: v for k, v in d.items() if k != "content_digest"}
    f.digest(body, d["content_digest"])
    return GraspPlacementGraph(part, d["digest"], (putdown[0], putdown[1]),
                               {k: tuple(v) for k, v in usable.items()},
                               tuple((a, b, tuple(s)) for a, b, s in arcs))


_LOADED: dict[tuple[str, str], GraspPlacementGraph] = {}


def build_graph(part: str, store: bool = True) -> GraspPlacementGraph:
    """Compute G* of `part` and (by default) store it in kb/regrasp/<part>.json (atomically)."""
    g = compute_graph(part)
    if store:
        write_atomic(graph_path(part), _to_json(g))
    _LOADED[(part, g.digest)] = g
    return g


def load_graph(part: str) -> GraspPlacementGraph:
    """Return G* of `part`: the stored file when it is whole and current, else recomputed.

    A stale file (computed from another kb) is never used: a warning says to run `iras kb
    build`, and G* is recomputed; a damaged, wrong-shape or edited one is never used either:
    a warning names it, and G* is recomputed (a builder exists and is cheap next to a run)."""
    dig = geometry_digest()
    if (part, dig) in _LOADED:
        return _LOADED[(part, dig)]
    p = graph_path(part)
    g = None
    if p.is_file():
        try:
            g = read_graph(p, part)
        except RegraspFileError as exc:
            log.warning("%s; recomputing G* of %s", exc, part)
    if g is not None and g.digest != dig:
        log.warning("%s: stale (computed from another kb; run 'iras kb build'); recomputing "
                    "G* of %s", p, part)
    if g is None or g.digest != dig:
        g = compute_graph(part)   # stale or missing: recompute (not written: kb/ may be read-only)
    _LOADED[(part, dig)] = g
    return g


def is_stale(part: str) -> bool:
    """Return True when kb/regrasp/<part>.json is missing, damaged or from another kb."""
    try:
        return read_graph(graph_path(part), part).digest != geometry_digest()
    except RegraspFileError:
        return True


def plan_regrasp(part: str, world_from_object_start: np.ndarray,
                 goal_grasps: Iterable[Grasp | str],
                 goal_check: Callable[[Grasp], bool] | None = None,
                 start_grasps: Iterable[Grasp] | None = None) -> RegraspPlan:
    """Return the shortest regrasp sequence from the sensed pose P0 to a goal grasp (Pf).

    P0's grasps are those usable at world_from_object_start (or `start_grasps` when the caller
    has them); Pf's are goal_grasps passing goal_check (e.g. fixture- or mate-reachable).
    """
    G = load_graph(part)
    goal = {(gg if isinstance(gg, str) else gg.name) for gg in goal_grasps}
    if goal_check is not None:
        goal = {n for n in goal if goal_check(grasp(n))}
    if not goal:
        return RegraspPlan(False, reason="no goal grasp satisfies the next action",
                           putdown=G.putdown)
    order = _order(part)
    cls = grasp_classes(part)
    if start_grasps is None:
        start = [g.name for g in usable_grasps(part, world_from_object_start)]
    else:
        start = [g.name for g in start_grasps]
    if not start:
        return RegraspPlan(False, reason="no grasp is usable at the sensed pose",
                           putdown=G.putdown)

    def first(names):
        return min(names, key=order.__getitem__)

    goal_cls = {cls[n] for n in goal}
    start_cls = {cls[n] for n in start}
    # the goal grasps are named in the frame of the goal pose; a symmetric part's grasp class
    # is what must match (the same physical grasp)
    direct = [n for n in goal if cls[n] in start_cls]
    if direct:
        fg = first(direct)
        return RegraspPlan(True, (), fg, putdown=G.putdown,
                           final_pick=first([n for n in start if cls[n] == cls[fg]]))
    # BFS over vertices; parent[v] = (previous vertex or None for P0, class carried there)
    parent: dict[str, tuple[str | None, str]] = {}
    queue: deque[str] = deque()
    for v in G.vertices:
        shared = {cls[n] for n in G.usable[v]} & start_cls
        if shared:
            parent[v] = (None, first(shared))
            queue.append(v)
    while queue:
        v = queue.popleft()
        if goal_cls & {cls[n] for n in G.usable[v]}:
            chain = []
            cur: str | None = v
            while cur is not None:
                prev, c = parent[cur]
                chain.append((prev, c, cur))
                cur = prev
            chain.reverse()
            steps = []
            for prev, c, cur in chain:
                here = start if prev is None else G.usable[prev]
                pick = first([n for n in here if cls[n] == c])
                put = first([n for n in G.usable[cur] if cls[n] == c])
                steps.append(RegraspStep(pick, cur, put))
            final = first([n for n in goal if cls[n] in {cls[u] for u in G.usable[v]}])
            pick = first([n for n in G.usable[v] if cls[n] == cls[final]])
            return RegraspPlan(True, tuple(steps), final, putdown=G.putdown, final_pick=pick)
        for w, shared in G.neighbours(v):
            if w not in parent:
                parent[w] = (v, shared[0])
                queue.append(w)
    return RegraspPlan(False, reason=f"no regrasp path: {len(parent)} of {len(G.vertices)} "
                                     f"placements reachable from the sensed pose, none with a "
                                     f"goal grasp", putdown=G.putdown)


def placement_pose(name: str, part: str) -> np.ndarray:
    """Return the world pose of placement vertex `name` at the putdown spot."""
    x, y = putdown_spot()
    v: Placement = placement(name, part)
    return v.world_from_object(x, y)


def main(argv: list[str] | None = None) -> int:
    """Recompute and store G* for the named parts (default: every part)."""
    args = list(sys.argv[1:] if argv is None else argv)
    parts = args or list(get_kb().parts)
    for p in parts:
        g = build_graph(p)
        n_use = sum(1 for v in g.usable.values() if v)
        print(f"{p}: {len(g.vertices)} vertices ({n_use} with usable grasps), {len(g.arcs)} arcs "
              f"-> {graph_path(p)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
