"""Kinematic collision checks of planned arm motions on the cell's ghost world.

The ghost client holds copies of the cell's bodies with gravity off. Before a motion runs, the
ghost is synchronised with the real world (part poses, clamp jaw, finger opening), the held part
(if any) is carried rigidly with the tool, and sampled configurations are tested with
getClosestPoints against the table, the clamp, the floor and the other parts.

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
class Contact:
    a: str          # robot link or held part
    b: str          # obstacle
    depth: float    # penetration, m (positive)
    q_index: int


def _link_names(cell) -> dict[int, str]:
    names = {v: k for k, v in cell.robot.links.items()}
    names[-1] = "base_link"
    return names


def _sync(cell) -> None:
    """Copy the clamp jaw and the fingers into the ghost world; park the loose parts.

    The check sees what the system knows without perception: the table, the clamp and the
    robot (from kb and the encoders). Loose parts are NOT copied from the simulator (that would
    hand the monitor their true poses); they are parked far away, and a motion that runs into
    one is found the way the paper finds it, by the gripper-width and force/torque checks.
    """
    from iras.cell.motion import held_part

    g, w = cell.ghost, cell.world
    held = held_part(cell)
    for k, name in enumerate(w.parts):
        if name != held:
            pb.resetBasePositionAndOrientation(g.parts[name], [50.0 + 5 * k, 50.0, -50.0],
                                               [0, 0, 0, 1], physicsClientId=cell.ghost_cid)
    jaw = pb.getJointState(w.clamp, 0, physicsClientId=cell.cid)[0]
    pb.resetJointState(g.clamp, 0, jaw, physicsClientId=cell.ghost_cid)
    for f_real, f_ghost in zip(w.robot.fingers, g.robot.fingers):
        v = pb.getJointState(w.robot.body, f_real, physicsClientId=cell.cid)[0]
        pb.resetJointState(g.robot.body, f_ghost, v, physicsClientId=cell.ghost_cid)


def _set_q(cell, q) -> None:
    g = cell.ghost.robot
    for j, v in zip(g.arm, q):
        pb.resetJointState(g.body, j, float(v), physicsClientId=cell.ghost_cid)


def check_path(cell, path: np.ndarray, ignore: tuple[str, ...] = (),
               held_may_touch: tuple[str, ...] = ()) -> list[Contact]:
    """Return the contacts deeper than the tolerance along a joint path (empty: free).

    `ignore` names parts (or "table", "clamp") the motion may touch, e.g. the holder during an
    insertion. The held part moves with the tool; the fingers may touch it; it may also touch
    the obstacles named in `held_may_touch` (the table when putting down, the holder when
    inserting).
    """
    from iras.cell.motion import held_part
    from iras.geometry.transforms import from_quat, inv, to_quat
    _sync(cell)
    g = cell.ghost
    held = held_part(cell)
    tool_from_held = None
    if held is not None:
        plan = getattr(cell, "held_plan", None)
        if plan is not None and plan[0] == held:
            # the monitor's planned grasp: object_from_tool, as the system believes it
            tool_from_held = inv(plan[1])
        else:  # a scripted test moved a part without the monitor: use the simulator
            p, q = pb.getBasePositionAndOrientation(cell.parts[held], physicsClientId=cell.cid)
            world_from_tool = _tool_pose(cell, cell.world, cell.cid)
            tool_from_held = inv(world_from_tool) @ from_quat(q, p)
    obstacles = {"table": g.table, "clamp": g.clamp, "floor": g.floor}
    obstacles.update({n: b for n, b in g.parts.items() if n != held})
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
        if held is not None:
            T = _tool_pose(cell, g, cell.ghost_cid) @ tool_from_held
            pb.resetBasePositionAndOrientation(g.parts[held], list(T[:3, 3]), list(to_quat(T)),
                                               physicsClientId=cell.ghost_cid)
            movers.append((held, g.parts[held]))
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
