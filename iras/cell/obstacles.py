"""Obstacles on the table: the kb's fixed ones and seeded random ones, and the contact log.

`random_obstacles(kb, seed, n)` draws boxes and posts that leave the task feasible. The first is
a blocker: a post (or a tall box) standing in the arm's corridor between the throw region, the
putdown region and the clamp, tall enough that the straight joint motions between them sweep
the arm or the held part through it, so those motions must be planned around it. The spot was
found by sweeping posts over a grid against every straight motion of 8 seeded runs without
obstacles (seeds 1-6, 8, 9): a 0.15-0.2 m post at (0.775, 0.15) was in the way of one or more
motions of 6-7 of the 8 runs and within 30 mm of no motion's start or goal (taller, or nearer
the clamp, it stood where some run's arm must be at the end of a motion). The others stand clear of the throw region, the putdown region, every fixture, the
robot's base and every other obstacle, inside the workspace. The cell builds them as static bodies in a light grey (no part's
colour: vision tells them from parts). The contact log records every step at which the arm or the
part in the grasp touches an obstacle: the simulator's truth, read by scoring only.

What the data is:
  Obstacle = iras.kb.obstacles.Obstacle
  Contact  = record: the first time, the robot link or part, the obstacle, and how many steps
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pybullet as pb

from iras.cell import bodies
from iras.kb.obstacles import Obstacle

COLOR = (0.78, 0.78, 0.80, 1.0)
CLEAR = 0.07              # m: an obstacle's footprint keeps this clear of the throw region ...
CLEAR_WORK = 0.20         # ... and this clear of the putdown region and the fixtures
HEIGHTS = (0.06, 0.16)    # m (vision assumes an unknown thing is at most 0.2 m tall)
POST_RADII = (0.015, 0.03)
BOX_SIDES = (0.03, 0.07)
MAX_OBSTACLES = 8
TRIES = 2000
BLOCKER_X = (0.765, 0.80)      # m: where the blocker's centre is drawn (the corridor) ...
BLOCKER_Y = (0.12, 0.17)
BLOCKER_HEIGHTS = (0.17, 0.22)  # ... how tall it is ...
BLOCKER_RADII = (0.018, 0.024)
BLOCKER_GAP_THROW = 0.05       # ... and what its footprint keeps clear of the throw region,
BLOCKER_GAP_PUTDOWN = 0.003    # the putdown region (its spots move clear of what is sensed)
BLOCKER_GAP_FIXTURE = 0.03     # and each fixture's base plate


@dataclass
class Contact:
    """The arm (a link) or the held part touching an obstacle."""
    t: float
    body: str
    obstacle: str
    steps: int = 1


def _footprint_radius(ob: Obstacle) -> float:
    return ob.radius if ob.shape == "post" else float(np.hypot(*ob.size)) / 2


def _clear_of_rect(x, y, r, xr, yr, gap) -> bool:
    dx = max(xr[0] - x, 0.0, x - xr[1])
    dy = max(yr[0] - y, 0.0, y - yr[1])
    return float(np.hypot(dx, dy)) > r + gap


def random_obstacles(kb, seed: int, n: int) -> tuple[Obstacle, ...]:
    """Return n seeded obstacles on the table clear of the task's regions (or raise)."""
    if not 0 <= n <= MAX_OBSTACLES:
        raise ValueError(f"--obstacles takes 0..{MAX_OBSTACLES}, got {n}")
    rng = np.random.default_rng([int(seed), 18])
    reg = kb.table.regions
    # (x range, y range, gap): the arm works low over the putdown region and the fixtures,
    # with the forearm hanging up to its 0.19 m offset beside the wrist
    keep_out = [(reg["throw_x"], reg["throw_y"], CLEAR),
                (reg["putdown_x"], reg["putdown_y"], CLEAR_WORK)]
    for fx in kb.fixtures.values():
        cx, cy, _ = fx.pose
        h = float(np.hypot(*fx.base_size[:2])) / 2
        keep_out.append(((cx - h, cx + h), (cy - h, cy + h), CLEAR_WORK))
    out: list[Obstacle] = []
    if n:
        out.append(_blocker(kb, rng))
    for _ in range(TRIES):
        if len(out) == n:
            break
        post = bool(rng.random() < 0.5)
        x = float(rng.uniform(*reg["workspace_x"]))
        y = float(rng.uniform(*reg["workspace_y"]))
        height = float(rng.uniform(*HEIGHTS))
        if post:
            ob = Obstacle(f"obstacle_{len(out) + 1}", "post", x, y, height,
                          radius=float(rng.uniform(*POST_RADII)), color=COLOR)
        else:
            ob = Obstacle(f"obstacle_{len(out) + 1}", "box", x, y, height,
                          size=(float(rng.uniform(*BOX_SIDES)), float(rng.uniform(*BOX_SIDES))),
                          yaw_deg=float(rng.uniform(0, 180)), color=COLOR)
        r = _footprint_radius(ob)
        if not all(_clear_of_rect(x, y, r, xr, yr, gap) for xr, yr, gap in keep_out):
            continue
        if np.hypot(x, y) < 0.55:           # the robot's base and the arm folded near it
            continue
        if any(np.hypot(x - o.x, y - o.y) < r + _footprint_radius(o) + CLEAR for o in out):
            continue
        if any(np.hypot(x - o.x, y - o.y) < r + _footprint_radius(o) + CLEAR
               for o in kb.obstacles):
            continue
        out.append(ob)
    if len(out) < n:
        raise ValueError(f"could not place {n} obstacles clear of the task's regions")
    return tuple(out)


def _blocker(kb, rng) -> Obstacle:
    """Return the seeded blocker: a post (a box one time in four) in the arm's corridor."""
    reg = kb.table.regions
    keep_out = [(reg["throw_x"], reg["throw_y"], BLOCKER_GAP_THROW),
                (reg["putdown_x"], reg["putdown_y"], BLOCKER_GAP_PUTDOWN)]
    for fx in kb.fixtures.values():
        cx, cy, yaw = fx.pose
        ex = abs(np.cos(yaw)) * fx.base_size[0] / 2 + abs(np.sin(yaw)) * fx.base_size[1] / 2
        ey = abs(np.sin(yaw)) * fx.base_size[0] / 2 + abs(np.cos(yaw)) * fx.base_size[1] / 2
        keep_out.append(((cx - ex, cx + ex), (cy - ey, cy + ey), BLOCKER_GAP_FIXTURE))
    for _ in range(TRIES):
        x = float(rng.uniform(*BLOCKER_X))
        y = float(rng.uniform(*BLOCKER_Y))
        height = float(rng.uniform(*BLOCKER_HEIGHTS))
        if rng.random() < 0.25:
            side = float(rng.uniform(0.03, 0.04))
            ob = Obstacle("obstacle_1", "box", x, y, height, size=(side, side),
                          yaw_deg=float(rng.uniform(0, 90)), color=COLOR)
        else:
            ob = Obstacle("obstacle_1", "post", x, y, height,
                          radius=float(rng.uniform(*BLOCKER_RADII)), color=COLOR)
        r = _footprint_radius(ob)
        if all(_clear_of_rect(x, y, r, xr, yr, gap) for xr, yr, gap in keep_out) and \
                all(np.hypot(x - o.x, y - o.y) > r + _footprint_radius(o) + CLEAR
                    for o in kb.obstacles):
            return ob
    raise ValueError("could not place the blocker clear of the task's regions")


def make_obstacle(kb, ob: Obstacle, cid: int) -> int:
    """Create a static body for an obstacle standing on the table top."""
    z = kb.table.height + ob.height / 2
    if ob.shape == "post":
        col = pb.createCollisionShape(pb.GEOM_CYLINDER, radius=ob.radius, height=ob.height,
                                      physicsClientId=cid)
        vis = pb.createVisualShape(pb.GEOM_CYLINDER, radius=ob.radius, length=ob.height,
                                   rgbaColor=list(ob.color), physicsClientId=cid)
    else:
        half = [ob.size[0] / 2, ob.size[1] / 2, ob.height / 2]
        col = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=half, physicsClientId=cid)
        vis = pb.createVisualShape(pb.GEOM_BOX, halfExtents=half, rgbaColor=list(ob.color),
                                   physicsClientId=cid)
    q = pb.getQuaternionFromEuler([0, 0, np.radians(ob.yaw_deg)])
    body = pb.createMultiBody(0.0, col, vis, [ob.x, ob.y, z], q, physicsClientId=cid)
    bodies.settle_dynamics(body, cid)
    return body


def build(cell, extra: tuple[Obstacle, ...] = ()) -> dict[str, int]:
    """Build the kb's obstacles and `extra` in the cell's real world; return name -> body."""
    return {ob.name: make_obstacle(cell.kb, ob, cell.cid) for ob in (*cell.kb.obstacles, *extra)}


def log_contacts(cell, t: float) -> None:
    """Record the arm's and the held part's contacts with obstacles after a simulation step."""
    r = cell.world.robot
    if r is None:
        return
    names = {v: k for k, v in r.links.items()}
    held = cell.grip.part if cell.grip is not None else None
    for oname, ob in cell.world_obstacles.items():
        touching = [names.get(c[3], "base_link") for c in
                    pb.getContactPoints(r.body, ob, physicsClientId=cell.cid)]
        if held is not None and pb.getContactPoints(cell.parts[held], ob,
                                                    physicsClientId=cell.cid):
            touching.append(held)
        for who in sorted(set(touching)):
            key = (who, oname)
            c = cell.obstacle_contacts.get(key)
            if c is None:
                cell.obstacle_contacts[key] = Contact(t, who, oname)
            else:
                c.steps += 1
