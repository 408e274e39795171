"""Throwing the parts onto the table (Sec. X: a human throws them in front of the robot).

Each attempt rebuilds the whole scene (resetSimulation), so the same seed gives the same scene
bit for bit in any Cell. Attempts whose parts leave the workspace, fall off the table or land
on the clamp are re-thrown with the same random generator (deterministic).

With `touching`, the parts are dropped from near one point (the second within a few
centimetres of the first, with seeded spreads, gentler velocities): a real fraction of these
throws come to rest touching or within a few millimetres of each other, the paper's failure
case. Nothing places them: they fall, bounce and settle. Stacked parts are re-thrown.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pybullet as pb

LIN_REST = 2e-3       # m/s
ANG_REST = 2e-2       # rad/s
REST_STEPS = 10       # consecutive steps below both thresholds
MAX_STEPS = 2400      # 10 s of simulated time
MAX_ATTEMPTS = 25
MIN_SEPARATION = 0.12  # m between the parts' release points
TOUCH_OFFSET = (0.040, 0.065)  # m: --touching, the second part's release point from the first's
TOUCH_HEIGHT = (0.02, 0.05)    # m above the table top (a low drop: less bouncing apart)
TOUCH_SPEED = 0.15             # m/s: the horizontal speed spread of a --touching release
TOUCH_SPIN = 3.0               # rad/s: its spin spread
TOUCH_TOWARDS = (0.0, 0.25)    # m/s: the second part is tossed towards the first this fast


class ThrowError(RuntimeError):
    """The parts could not be thrown into a settled, acceptable scene."""


@dataclass(frozen=True)
class ThrowResult:
    seed: int
    attempts: int
    steps: int                # simulation steps of the accepted attempt
    rejected: tuple[str, ...]  # reasons of the rejected attempts
    touching: bool = False     # thrown with --touching (dropped near one point)
    gap: float = float("nan")  # m: the simulator's closest distance between two parts
                               # (reported only: the planner never sees it)


def _release_point(reg, top: float, rng: np.random.Generator, placed: list[np.ndarray],
                   touching: bool) -> np.ndarray:
    """Return a release point: apart from the others, or (touching) near the first one."""
    if touching and placed:
        r, a = rng.uniform(*TOUCH_OFFSET), rng.uniform(0.0, 2 * np.pi)
        return np.array([placed[0][0] + r * np.cos(a), placed[0][1] + r * np.sin(a),
                         top + rng.uniform(*TOUCH_HEIGHT)])
    for _ in range(100):
        p = np.array([rng.uniform(*reg["throw_x"]), rng.uniform(*reg["throw_y"]),
                      top + rng.uniform(*(TOUCH_HEIGHT if touching else reg["throw_height"]))])
        if all(np.linalg.norm(p[:2] - o[:2]) >= MIN_SEPARATION for o in placed):
            break
    return p


def _release(cell, rng: np.random.Generator, touching: bool = False) -> None:
    """Put every part at a random pose above the throw region with random velocities
    (touching: near the first part's release point, gently)."""
    reg = cell.kb.table.regions
    top = cell.kb.table.height
    placed: list[np.ndarray] = []
    for name in sorted(cell.parts):
        p = _release_point(reg, top, rng, placed, touching)
        placed.append(p)
        q = rng.normal(size=4)
        q /= np.linalg.norm(q)
        if touching:
            v = rng.uniform(-TOUCH_SPEED, TOUCH_SPEED, size=3)
            v[2] = rng.uniform(-0.3, 0.0)
            if len(placed) > 1:          # tossed towards the first part
                d = placed[0][:2] - p[:2]
                v[:2] += rng.uniform(*TOUCH_TOWARDS) * d / np.linalg.norm(d)
            w = rng.uniform(-TOUCH_SPIN, TOUCH_SPIN, size=3)
        else:
            v = rng.uniform(-0.5, 0.5, size=3)
            v[2] = rng.uniform(-1.0, 0.0)
            w = rng.uniform(-6.0, 6.0, size=3)
        body = cell.parts[name]
        pb.resetBasePositionAndOrientation(body, list(p), list(q), physicsClientId=cell.cid)
        pb.resetBaseVelocity(body, list(v), list(w), physicsClientId=cell.cid)


def settle(cell, max_steps: int | None = None) -> int | None:
    """Step until every part is at rest for REST_STEPS steps; return the steps (None: cap)."""
    max_steps = MAX_STEPS if max_steps is None else max_steps
    calm = 0
    for n in range(1, max_steps + 1):
        cell.step()
        moving = False
        for body in cell.parts.values():
            v, w = pb.getBaseVelocity(body, physicsClientId=cell.cid)
            if np.linalg.norm(v) > LIN_REST or np.linalg.norm(w) > ANG_REST:
                moving = True
                break
        calm = 0 if moving else calm + 1
        if calm >= REST_STEPS:
            return n
    return None


def _reject_reason(cell, touching: bool = False) -> str:
    """Return why the settled scene is unacceptable ('' when acceptable)."""
    reg = cell.kb.table.regions
    for name, body in sorted(cell.parts.items()):
        p, _ = pb.getBasePositionAndOrientation(body, physicsClientId=cell.cid)
        if not (reg["workspace_x"][0] <= p[0] <= reg["workspace_x"][1]
                and reg["workspace_y"][0] <= p[1] <= reg["workspace_y"][1]):
            return f"{name} left the workspace at ({p[0]:.3f}, {p[1]:.3f})"
        if p[2] < cell.kb.table.height:
            return f"{name} fell off the table"
        for fixture, fbody in sorted(cell.world.fixtures.items()):
            if pb.getContactPoints(body, fbody, physicsClientId=cell.cid):
                return f"{name} landed on the {fixture}"
        if cell.world.robot is not None and pb.getContactPoints(body, cell.world.robot.body,
                                                                physicsClientId=cell.cid):
            return f"{name} landed on the robot"
        for other, obody in sorted(cell.parts.items()) if touching else ():
            if other != name and any(abs(c[7][2]) > 0.7 for c in pb.getContactPoints(
                    body, obody, physicsClientId=cell.cid)):
                return f"{name} rests on the {other}"     # stacked: no stable pose on the table
    return ""


def parts_gap(cell) -> float:
    """Return the smallest distance between two parts as thrown (the simulator's truth, for
    the report; nan with fewer than two parts)."""
    bodies = [b for _, b in sorted(cell.parts.items())]
    gaps = [c[8] for i, a in enumerate(bodies) for b in bodies[i + 1:]
            for c in pb.getClosestPoints(a, b, 1.0, physicsClientId=cell.cid)]
    return float(min(gaps)) if gaps else float("nan")


def throw(cell, seed: int, max_attempts: int = MAX_ATTEMPTS,
          touching: bool = False) -> ThrowResult:
    """Throw every part (seeded), let them settle, re-throw unacceptable scenes (touching:
    dropped from near one point, see the module's docstring)."""
    rng = np.random.default_rng(seed)
    rejected: list[str] = []
    for attempt in range(1, max_attempts + 1):
        cell.reset()
        _release(cell, rng, touching)
        steps = settle(cell)
        if steps is None:
            rejected.append(f"parts still moving after {MAX_STEPS} steps")
            continue
        why = _reject_reason(cell, touching)
        if not why:
            return ThrowResult(seed, attempt, steps, tuple(rejected), touching, parts_gap(cell))
        rejected.append(why)
    raise ThrowError(f"seed {seed}: no acceptable throw in {max_attempts} attempts "
                     f"(last: {rejected[-1]})")
