"""The `push` primitive's motion: the closed gripper moves horizontally at a low height along a
line, the wrist force staying under PUSH_FORCE_MAX (a guarded move, like the insertion's)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from iras.cell import motion, sensors

PUSH_HEIGHT = 0.029        # m: the tool frame (pad centres) above the table: fingertips ~4 mm
ABOVE = 0.10               # m: the push starts from this far above its start point
PUSH_RATE = 0.04           # m/s of the fingers along the push
PUSH_FORCE_MAX = 25.0      # N: the wrist force during a push stays under this (else blocked)


@dataclass(frozen=True)
class PushMotion:
    """What a push did: ok, why not, how far the fingers went, the peak wrist force."""

    ok: bool
    reason: str
    kind: str = ""             # a Failure kind when not ok (collision, unreachable)
    travelled: float = 0.0
    peak_force: float = 0.0


def tool_pose(cell, xy, direction, height: float) -> np.ndarray:
    """The world_from_tool of the closed gripper pointing down at (x, y), height above the
    table, its x along the push (the palm's long side across it)."""
    d = np.array([float(direction[0]), float(direction[1]), 0.0])
    d /= np.linalg.norm(d)
    z = np.array([0.0, 0.0, -1.0])
    y = np.cross(z, d)
    T = np.eye(4)
    T[:3, 0], T[:3, 1], T[:3, 2] = d, y, z
    T[:3, 3] = [float(xy[0]), float(xy[1]), cell.kb.table.height + height]
    return T


def push_line(cell, start, direction, distance: float) -> PushMotion:
    """Close the gripper, go down at `start`, push `distance` along `direction`, lift."""
    d = np.array([float(direction[0]), float(direction[1]), 0.0])
    if not np.isfinite(d).all() or np.linalg.norm(d) < 1e-9 or not 0 < distance <= 0.3:
        return PushMotion(False, f"bad push: direction {direction}, distance {distance}",
                          "unreachable")
    d /= np.linalg.norm(d)
    motion.gripper(cell, cell.kb.gripper.min_opening)
    T0 = tool_pose(cell, start, d, PUSH_HEIGHT)
    above = np.array(T0)
    above[2, 3] += ABOVE
    for what, res in (("above the push", lambda: motion.move_to(cell, above)),
                      ("down to the push", lambda: motion.move_line(cell, T0))):
        r = res()
        if not r.ok:
            return PushMotion(False, f"{what}: {r.reason}",
                              r.kind if r.kind in ("collision", "unreachable") else "unreachable")
    motion.settle(cell, cell.arm_target)
    f0 = sensors.wrist_force_world(cell)
    q = motion.arm_q(cell)
    ds = PUSH_RATE * motion.TICK
    peak, s = 0.0, 0.0
    why, kind = "", ""
    for _tick in range(int(distance / ds) + 2):      # bounded by the distance
        s = min(distance, s + ds)
        f = float(np.linalg.norm((sensors.wrist_force_world(cell) - f0)[:2]))
        peak = max(peak, f)
        if f > PUSH_FORCE_MAX:
            why, kind = (f"wrist force {f:.1f} N after {1000 * s:.0f} mm of the push "
                         f"(bound {PUSH_FORCE_MAX:.0f} N)"), "collision"
            break
        T = np.array(T0)
        T[:3, 3] += s * d
        sols = cell.kin.ik(T)
        if not sols:
            why, kind = f"push pose out of reach after {1000 * s:.0f} mm", "unreachable"
            break
        q = min(sols, key=lambda c: float(np.abs(np.asarray(c) - q).max()))
        motion.command(cell, np.asarray(q))
        cell.step(motion.STEPS_PER_TICK)
        if s >= distance:
            break
    motion.settle(cell, motion.arm_q(cell), cap=60)
    up = cell.kin.fk(motion.arm_q(cell))
    up = np.array(up)
    up[2, 3] += ABOVE
    motion.move_line(cell, up, check=False)
    motion.gripper(cell, cell.kb.gripper.max_opening)
    return PushMotion(not why, why, kind, s, peak)
