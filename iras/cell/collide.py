"""Kinematic collision checks of planned arm motions on the cell's ghost world.

The ghost client holds copies of the cell's bodies with gravity off. Before a motion runs, the
ghost is synchronised with the real world (fixture jaws, finger opening), the part the monitor
believes held (if any) is carried rigidly with the tool at its planned grasp, and sampled
configurations are tested with getClosestPoints against the table, the fixtures, the floor and the other parts.

What the data is:
  Contact = record naming the two links and the penetration depth
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
import pybullet as pb

SAMPLE_STEP = 0.03       # rad between checked configurations
PENETRATION_TOL = 1e-3   # m: touching or penetrating less than this is allowed (contacts)


@dataclass(frozen=True)
class Held:
    """What the robot believes it holds: a part at a planned grasp, at a measured width."""
    part: str
    object_from_tool: np.ndarray
    width: float = 0.0


@dataclass(frozen=True)
class Contact:
    a: str          # robot link or held part
    b: str          # obstacle
    depth: float    # penetration, m (positive)
    q_index: int


def _link_names(cell) -> dict[int, str]:
    names = {v: k for k, v in cell.robot.links.items()}
    names[-1] = "base_link"
    return names


def _sync(cell, held: str | None) -> None:
    """Copy the fixture jaws and the fingers into the ghost world; park the loose parts.

    The check sees what the system knows without perception: the table, the fixtures and the
    robot (from kb and the encoders). Loose parts are NOT copied from the simulator (that would
    hand the monitor their true poses); they are parked far away, and a motion that runs into
    one is found the way the paper finds it, by the gripper-width and force/torque checks. The
    part believed held is not parked: it rides on the tool.
    """
    g, w = cell.ghost, cell.world
    for k, name in enumerate(w.parts):
        if name != held:
            pb.resetBasePositionAndOrientation(g.parts[name], [50.0 + 5 * k, 50.0, -50.0],
                                               [0, 0, 0, 1], physicsClientId=cell.ghost_cid)
    for name, body in w.fixtures.items():
        jaw = pb.getJointState(body, 0, physicsClientId=cell.cid)[0]
        pb.resetJointState(g.fixtures[name], 0, jaw, physicsClientId=cell.ghost_cid)
    for f_real, f_ghost in zip(w.robot.fingers, g.robot.fingers):
        v = pb.getJointState(w.robot.body, f_real, physicsClientId=cell.cid)[0]
        pb.resetJointState(g.robot.body, f_ghost, v, physicsClientId=cell.ghost_cid)


def _set_q(cell, q) -> None:
    g = cell.ghost.robot
    for j, v in zip(g.arm, q):
        pb.resetJointState(g.body, j, float(v), physicsClientId=cell.ghost_cid)


def check_path(cell, path: np.ndarray, ignore: tuple[str, ...] = (),
               held_may_touch: tuple[str, ...] = (), held: Held | None = None) -> list[Contact]:
    """Return the contacts deeper than the tolerance along a joint path (empty: free).

    `held` is what the monitor believes the gripper holds (the planned grasp, confirmed by the
    gripper width); the simulator's finger contacts are not consulted. The held part moves with
    the tool; the fingers may touch it; it may also touch the obstacles named in
    `held_may_touch` (the table when putting down, the holder when inserting). `ignore` names
    parts, fixtures or "table" the whole motion may touch.
    """
    from iras.geometry.transforms import inv, to_quat
    part = held.part if held is not None else None
    _sync(cell, part)
    g = cell.ghost
    tool_from_held = inv(np.asarray(held.object_from_tool, dtype=float)) if held else None
    obstacles = {"table": g.table, "floor": g.floor, **g.fixtures}
    obstacles.update({n: b for n, b in g.parts.items() if n != part})
    obstacles = {k: v for k, v in obstacles.items() if k not in ignore}
    names = _link_names(cell)
    path = np.asarray(path, dtype=float)
    samples = [path[0]]
    for a, b in itertools.pairwise(path):
        n = max(1, int(np.ceil(np.abs(b - a).max() / SAMPLE_STEP)))
        samples += [a + (b - a) * (i / n) for i in range(1, n + 1)]
    hits: list[Contact] = []
    for k, q in enumerate(samples[1:], start=1):
        _set_q(cell, q)
        movers = [("robot", g.robot.body)]
        if part is not None:
            T = _tool_pose(cell, g, cell.ghost_cid) @ tool_from_held
            pb.resetBasePositionAndOrientation(g.parts[part], list(T[:3, 3]), list(to_quat(T)),
                                               physicsClientId=cell.ghost_cid)
            movers.append((part, g.parts[part]))
        for mname, mbody in movers:
            for oname, obody in obstacles.items():
                if mname == "robot" and oname == "floor":
                    continue
                if mname != "robot" and oname in held_may_touch:
                    continue
                for cp in pb.getClosestPoints(mbody, obody, 0.0, physicsClientId=cell.ghost_cid):
                    if cp[8] < -PENETRATION_TOL:
                        link = names.get(cp[3], str(cp[3])) if mname == "robot" else mname
                        if mname == "robot" and link == "base_link" and oname == "table":
                            continue
                        hits.append(Contact(link, oname, -cp[8], k))
        if hits:
            break
    return hits


def _tool_pose(cell, world, cid) -> np.ndarray:
    from iras.geometry.transforms import from_quat
    st = pb.getLinkState(world.robot.body, world.robot.tool, computeForwardKinematics=True,
                         physicsClientId=cid)
    return from_quat(st[5], st[4])
