"""The guarded, laterally compliant insertion (Sec. IX): the `insert` primitive's motion.

A jam is axial resistance above JAM_AXIAL before the insertion depth is reached, a lateral
force above JAM_LATERAL, or a stall; the wrist force/torque sensor and the arm's encoders are
all it reads.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from iras.cell import motion, sensors

JAM_AXIAL = 25.0          # N of resistance along the insertion before the depth is reached
JAM_LATERAL = 30.0        # N sideways during the insertion
JAM_STALL = 0.4           # s without progress (resistance above AXIAL_SOFT) is a jam
AXIAL_SOFT = 6.0          # N: above this the insertion pauses and complies sideways
COMPLIANCE = 0.0           # m/N a tick: lateral admittance (0: measured best; see docs/cell.md)
PAUSED_COMPLIANCE = 1e-6  # m/N a tick while the advance is paused by axial resistance
MAX_CORRECTION = 0.0015   # m: the largest lateral correction the insertion may make
INSERT_RATE = 0.05         # m/s along the mate vector
DEPTH_TOL = 0.002         # m: insertion depth reached (encoders) within this of the mate ...
SEAT_TOL = 0.0003         # m: ... and the advance goes on to within this of it and beyond,
SEAT_EXTRA = 0.003        # m: ... slowly, up to this far past the mate, until resistance
SEAT_FORCE = 2.0          # N: ... (this much more than the walls' drag: the hole's bottom),
SEAT_STALL = 0.1          # s: ... or until it stops this long
RETRIES = 4                # retries of a jammed insertion on each ring of RETRY_RADIUS
RETRY_RADIUS = 0.0002      # m (well under the 1.5 mm of a wrong hole position)
RETRY_RINGS = 2            # rings of retries at 1x, 2x RETRY_RADIUS: 0.3-0.4 mm errors
                           # jammed on the first ring alone
INSERT_SPEED = 0.06       # fraction of the joint velocity limits for backing out


@dataclass(frozen=True)
class Insertion:
    ok: bool
    reason: str
    depth: float
    peak_axial: float
    peak_lateral: float
    correction: float


def insert(cell, start: np.ndarray, m: np.ndarray, distance: float) -> Insertion:
    """Guarded, laterally compliant straight insertion from the tool pose `start` along m.

    Force feedback from the wrist sensor: sideways contact forces shift the commanded tool
    sideways (admittance, bounded); axial resistance above AXIAL_SOFT pauses the advance; a jam
    is axial resistance above JAM_AXIAL, lateral force above JAM_LATERAL, or a stall.
    """
    motion.settle(cell, cell.arm_target)
    f0 = sensors.wrist_force_world(cell)
    q = motion.arm_q(cell)
    s, corr = 0.0, np.zeros(3)
    seat_base: float | None = None
    peak_a = peak_l = 0.0
    stall = 0.0
    ds = INSERT_RATE * motion.TICK
    for _tick in range(int(3 * distance / ds) + 400):   # a hard cap: never loop forever
        contact = -(sensors.wrist_force_world(cell) - f0)     # the world's force on the tool
        axial = float(-contact @ m)
        lateral = contact - (contact @ m) * m
        lat = float(np.linalg.norm(lateral))
        peak_a, peak_l = max(peak_a, axial), max(peak_l, lat)
        depth = float((cell.kin.fk(motion.arm_q(cell))[:3, 3] - start[:3, 3]) @ m)
        why = ""
        if s >= distance and seat_base is None:
            seat_base = axial                 # the drag of the walls as the seat phase starts
        resting = seat_base is not None and axial > min(seat_base + SEAT_FORCE, AXIAL_SOFT)
        if distance - depth <= DEPTH_TOL and (
                stall > SEAT_STALL or (distance - depth <= SEAT_TOL
                                       and (resting or s >= distance + SEAT_EXTRA))):
            # in: past the mate until it rests on the bottom (or SEAT_EXTRA beyond), or as far
            # as it goes this close to the mate. A peg let go above the bottom falls the rest
            # through the easing pads and can tilt against the wall as it drops.
            return Insertion(True, "", depth, peak_a, peak_l, float(np.linalg.norm(corr)))
        if axial > JAM_AXIAL:
            why = f"axial force {axial:.1f} N at depth {depth * 1000:.1f} mm"
        elif lat > JAM_LATERAL:
            why = f"lateral force {lat:.1f} N at depth {depth * 1000:.1f} mm"
        elif stall > JAM_STALL:
            why = f"no progress for {stall:.2f} s at depth {depth * 1000:.1f} mm ({axial:.1f} N)"
        if why:
            motion.settle(cell, motion.arm_q(cell), cap=40)
            return Insertion(False, why, depth, peak_a, peak_l, float(np.linalg.norm(corr)))
        gain = COMPLIANCE + (PAUSED_COMPLIANCE if axial > AXIAL_SOFT else 0.0)
        corr += np.clip(gain * lateral, -5e-5, 5e-5)
        n = np.linalg.norm(corr)
        if n > MAX_CORRECTION:
            corr *= MAX_CORRECTION / n
        if axial > AXIAL_SOFT or s >= distance + SEAT_EXTRA:
            stall += motion.TICK
        else:
            stall = 0.0
            s = min(distance + SEAT_EXTRA, s + (ds if s < distance else ds / 4))
        T = np.array(start, dtype=float)
        T[:3, 3] += s * m + corr
        sols = cell.kin.ik(T)
        if not sols:
            return Insertion(False, f"insertion pose out of reach at {s * 1000:.1f} mm", depth,
                             peak_a, peak_l, float(np.linalg.norm(corr)))
        q = min(sols, key=lambda c: float(np.abs(np.asarray(c) - q).max()))
        motion.command(cell, np.asarray(q))
        cell.step(motion.STEPS_PER_TICK)
    return Insertion(False, f"insertion timed out at depth {depth * 1000:.1f} mm", depth,
                     peak_a, peak_l, float(np.linalg.norm(corr)))
