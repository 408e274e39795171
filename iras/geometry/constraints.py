"""Geometric constraints of the rules (Sec. IV, Fig. 6): member, in_pose_class, same_pose,
fixture_grasps and mate_grasps.

What the data is:
  Pose  = NDArray  # 4x4 world_from_object
  grasp names are atoms such as <part>_g3 (iras.geometry.grasps)
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from functools import lru_cache

import numpy as np

from iras.geometry import collision as col
from iras.geometry.assembly import chain_foot, companions, fixturing, mate, mate_of
from iras.geometry.fixture import fixture_pose
from iras.geometry.grasps import Grasp, grasps, world_from_tool
from iras.geometry.kbcache import get_kb
from iras.geometry.placements import in_pose_class as _in_pose_class
from iras.geometry.reach import fixture_reachable, mate_reachable
from iras.geometry.transforms import distance

SAME_POSE_POS = 0.0005          # metres
SAME_POSE_ROT = math.radians(0.5)


def member(g: Grasp | str, ok: Iterable[Grasp | str]) -> bool:
    """Return True when grasp g is in the set `ok` (by name)."""
    name = g if isinstance(g, str) else g.name
    return any(name == (o if isinstance(o, str) else o.name) for o in ok)


def same_pose(P1: np.ndarray, P2: np.ndarray) -> bool:
    """Return True when two poses agree within 0.5 mm in position and 0.5 deg in rotation."""
    dp, da = distance(P1, P2)
    return dp <= SAME_POSE_POS and da <= SAME_POSE_ROT


def in_pose_class(part: str, P: np.ndarray, cls: str) -> bool:
    """Return True when pose P of `part` is in stable class `cls`: the class's face (or one
    merged with it by symmetry) points down within 10 deg."""
    return _in_pose_class(part, P, cls)


@lru_cache(maxsize=8)
def _fixture_grasps(digest: str, part: str, fixture: str) -> tuple[str, ...]:
    fp = fixture_pose(part=part, fixture=fixture)
    open_scene = col.base_scene()
    closed_scene = col.base_scene(jaw_openings={fixture: fp.jaw_opening})
    out = []
    for g in grasps(part):
        Tp = world_from_tool(g, fp.world_from_object_placed)
        Tf = world_from_tool(g, fp.world_from_object_fixtured)
        released = col.approach_opening(g.width)
        if open_scene.hit(col.gripper_shapes(Tp, g.width)):
            continue
        if closed_scene.hit(col.gripper_shapes(Tp, released)):
            continue
        if closed_scene.hit(col.gripper_shapes(Tf, released)):
            continue
        out.append(g.name)
    return tuple(out)


def fixture_grasps(part: str, fixture: str | None = None) -> tuple[str, ...]:
    """Return the grasps whose fingers and palm clear the seat and the jaws at the placed pose
    (holding, jaws open; released, jaws closed) and at the fixtured pose (released); with no
    fixture, the one the kb fixtures `part` in."""
    kb = get_kb()
    return _fixture_grasps(kb.digest, part, fixture or fixturing(kb, part).fixture)


@lru_cache(maxsize=8)
def _mate_grasps(digest: str, part: str, mate_name: str) -> tuple[str, ...]:
    kb = get_kb()
    m = mate(kb, mate_name)
    chain = chain_foot(kb, m.holder)        # the holder may itself be mated (a chain)
    fp = fixture_pose(part=chain.foot)
    Wf = fp.world_from_object_fixtured
    Wh = Wf @ chain.foot_from_part
    Pp = Wh @ m.holder_from_inserted
    scene = col.base_scene(jaw_openings={fp.fixture: fp.jaw_opening})
    scene.add(col.part_shape(m.holder, Wh))
    for under in chain.below:                # the parts the holder stands on
        scene.add(col.part_shape(under, Wf @ chain_foot(kb, under).foot_from_part))
    for other, h_from_o in companions(kb, m):     # parts mated into the holder before it
        scene.add(col.part_shape(other, Wh @ h_from_o))
    return tuple(g.name for g in grasps(part)
                 if not scene.hit(col.gripper_shapes(world_from_tool(g, Pp), g.width)))


def mate_grasps(part: str, mate_name: str | None = None) -> tuple[str, ...]:
    """Return the grasps of the inserted part whose gripper clears the holder (fixtured), the
    fixtures and the table at the mated pose; with no mate, the one that inserts `part`."""
    kb = get_kb()
    return _mate_grasps(kb.digest, part, mate_name or mate_of(kb, part).name)


@lru_cache(maxsize=8)
def _fixture_goal(digest: str, part: str) -> tuple[str, ...]:
    fp = fixture_pose(part=part)
    by_name = {g.name: g for g in grasps(part)}
    return tuple(n for n in fixture_grasps(part) if fixture_reachable(by_name[n], fp).ok)


def fixture_goal_grasps(part: str | None = None) -> tuple[str, ...]:
    """Return the fixture grasps that are also fixture-reachable (Pf for the fixture action);
    with no part, the one the kb fixtures."""
    kb = get_kb()
    return _fixture_goal(kb.digest, part or fixturing(kb).part)


@lru_cache(maxsize=8)
def _mate_goal(digest: str, part: str, mate_name: str) -> tuple[str, ...]:
    kb = get_kb()
    fp = fixture_pose(part=mate(kb, mate_name).holder)
    by_name = {g.name: g for g in grasps(part)}
    return tuple(n for n in mate_grasps(part, mate_name)
                 if mate_reachable(by_name[n], fp.world_from_object_fixtured).ok)


def mate_goal_grasps(part: str | None = None, mate_name: str | None = None) -> tuple[str, ...]:
    """Return the mate grasps that are also mate-reachable into the fixtured holder (Pf); with
    no part, the one the kb's mate inserts."""
    kb = get_kb()
    m = mate(kb, mate_name) if mate_name or part is None else mate_of(kb, part)
    return _mate_goal(kb.digest, part or m.inserted, m.name)
