"""The guarded, laterally compliant insertion (Sec. IX): the `insert` primitive's motion.

A jam is axial resistance above JAM_AXIAL before the insertion depth is reached, a lateral
force above JAM_LATERAL, or a stall; the wrist force/torque sensor and the arm's encoders are
all it reads.
"""

from __future__ import annotations

from collections import deque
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
# what the insertion absorbs beyond the clearance, for the mate check (14)/(15): the retries'
# outer ring (bench/insertion.py, docs/cell.md: 0.3-0.5 mm offsets go in, 1.5 mm jams)
INSERT_CAPTURE = RETRY_RADIUS * RETRY_RINGS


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
    f0, _sigma = _tare(cell, m)    # one reading's noise biased every force the insertion read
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


# -- the fine-motion search (Sec. VIII step 5, [15]): a spiral on the hole's rim ---------------
SEARCH_PRESS = 1.5         # N: the peg is held against the rim with this axial force
SEARCH_CONTACT = 1.0       # N: axial force that says the peg is on the rim
SEARCH_PITCH = 0.0003      # m between the spiral's turns (under 2 x the 0.25 mm clearance)
SEARCH_SPEED = 0.0015      # m/s along the spiral (at 3 mm/s the peg ran past the hole more often)
SEARCH_MAX_RADIUS = 0.003  # m: the search gives up beyond this radius ...
SEARCH_MAX_TICKS = 9000    # ... or after this many control ticks (75 s: the 3 mm spiral is 63 s)
SEARCH_DROP = 0.0008       # m: the peg went this far past the rim contact: it is over the hole
SEARCH_GAIN = 5e-6         # m/N a tick: the axial admittance that holds SEARCH_PRESS
SEARCH_DIP = 0.0001        # m past the rim with the force gone: the spiral waits there
SEARCH_PRESS_DEPTH = 0.0003  # m: pressing never commands the peg further past the rim contact
GRASP_SLIP = 0.001         # m: the rim met this much off the first search's contact: the part
                           # moved in the grasp (the descent's contact resolution is 0.4 mm)
TARE_TICKS = 24            # readings at rest that tare the wrist sensor and measure its noise
FILTER_TICKS = 6           # the search reads the mean of the last readings (force and depth)
CONTACT_SIGMAS = 4.0       # the contact threshold, in the filtered reading's noise
SEARCH_DESCENT = 1 / 3     # of INSERT_RATE: the descent to the rim (the filter lags 3 ticks)
SEARCH_DROPS = 4           # spiral searches (each resumed past the last drop) per insertion
# what the search absorbs beyond the clearance, for the mate check: `python bench/insertion.py
# --search --errors 0,0.5,1.0,1.5,2.0,2.5` went in for 4/4, 4/4, 3/4, 4/4, 3/4, 3/4 directions
# (the guarded insertion and its retries alone: 1/1, 3/4, 2/4, 0/4, 0/4 up to 2.0 mm)
SEARCH_CAPTURE = 0.0015


@dataclass(frozen=True)
class Search:
    """What the spiral search found: the lateral offset of the hole from the start, or why not."""

    ok: bool
    reason: str
    offset: np.ndarray        # (3,) world: where the peg dropped, relative to the start
    radius: float             # m: the spiral's radius when it stopped
    ticks: int
    peak_axial: float
    peak_lateral: float
    contact_depth: float      # m along m where the peg met the rim (nan: never met it)
    arc: float = 0.0          # m of spiral followed (a search resumed goes on from here)


def _spiral(s_len: float) -> tuple[float, float]:
    """The Archimedean spiral r = b theta (b = pitch / 2 pi) at arc length s_len: (r, theta)."""
    b = SEARCH_PITCH / (2 * np.pi)
    theta = float(np.sqrt(2 * s_len / b)) if s_len > 0 else 0.0   # s ~ b theta^2 / 2
    return b * theta, theta


def _tare(cell, m: np.ndarray) -> tuple[np.ndarray, float]:
    """Return the wrist force at rest (the mean of TARE_TICKS readings, the arm held) and the
    spread of its axial reading (the sensor's noise, estimated: no level is read here)."""
    readings = []
    for _ in range(TARE_TICKS):
        cell.step(motion.STEPS_PER_TICK)
        readings.append(sensors.wrist_force_world(cell))
    r = np.asarray(readings)
    return r.mean(axis=0), float(np.std(r @ m))


def spiral_search(cell, start: np.ndarray, m: np.ndarray, distance: float,
                  max_radius: float = SEARCH_MAX_RADIUS,
                  max_ticks: int = SEARCH_MAX_TICKS, arc0: float = 0.0) -> Search:
    """Find the hole under force control: descend along m from `start` until the wrist sensor
    feels the rim, then hold SEARCH_PRESS against it (axial admittance) while the tool follows
    an Archimedean spiral across m; the hole is found when the peg moves SEARCH_DROP past the
    rim contact. Bounded by max_radius and max_ticks (the reason says which was hit). `arc0`:
    the spiral's length already searched (a resumed search starts there)."""
    motion.settle(cell, cell.arm_target)
    f0, sigma = _tare(cell, m)
    # the thresholds stand above the filtered reading's noise; the press above the contact's
    contact_n = max(SEARCH_CONTACT, CONTACT_SIGMAS * sigma / np.sqrt(FILTER_TICKS))
    press_n = max(SEARCH_PRESS, 1.5 * contact_n)
    forces, depths = deque(maxlen=FILTER_TICKS), deque(maxlen=FILTER_TICKS)
    q = motion.arm_q(cell)
    side = np.cross(m, [1.0, 0.0, 0.0] if abs(m[0]) < 0.9 else [0.0, 1.0, 0.0])
    side /= np.linalg.norm(side)
    other = np.cross(m, side)
    s, arc, contact = 0.0, arc0, float("nan")
    peak_a = peak_l = 0.0
    ds = INSERT_RATE * motion.TICK
    r0, th0 = _spiral(arc)
    s_rim = 0.0
    lat = r0 * (np.cos(th0) * side + np.sin(th0) * other)
    for tick in range(max_ticks):
        forces.append(-(sensors.wrist_force_world(cell) - f0))
        depths.append(float((cell.kin.fk(motion.arm_q(cell))[:3, 3] - start[:3, 3]) @ m))
        force = np.mean(forces, axis=0)               # the sensors' readings, filtered
        depth = float(np.mean(depths))
        axial = float(-force @ m)
        peak_a = max(peak_a, axial)
        peak_l = max(peak_l, float(np.linalg.norm(force - (force @ m) * m)))
        if len(forces) < FILTER_TICKS:               # the filter fills, the arm held
            pass
        elif np.isnan(contact):                       # descending: not on the rim yet
            if axial > contact_n:
                contact, s_rim = depth, s
            elif s >= distance:
                return Search(True, "no rim met: straight in", lat, 0.0, tick, peak_a, peak_l,
                              contact)
            else:
                s = min(distance, s + ds * SEARCH_DESCENT)
        else:
            lateral = force - (force @ m) * m
            lat_f = float(np.linalg.norm(lateral))
            free = axial < contact_n / 2
            if free and depth > contact + SEARCH_DROP:
                # over the hole: a place to insert. (Taking a peg edge caught on the hole's
                # wall, lateral force above 8 N, for one too jammed at 1.5 mm off in all four
                # directions: bench/insertion.py --search)
                motion.settle(cell, motion.arm_q(cell), cap=40)
                r = float(np.linalg.norm(lat))
                return Search(True, "over the hole", lat, r, tick, peak_a, peak_l, contact, arc)
            if axial > JAM_AXIAL or lat_f > JAM_LATERAL:
                break
            if free and depth > contact + SEARCH_DIP:
                s += ds / 4                  # off the rim, the peg dips: stop and follow it
            else:
                s = min(s + float(np.clip(SEARCH_GAIN * (press_n - axial), -ds / 4, ds / 4)),
                        s_rim + SEARCH_PRESS_DEPTH)
                arc += SEARCH_SPEED * motion.TICK
            r, th = _spiral(arc)
            if r > max_radius:
                motion.move_line(cell, start, check=False, speed=INSERT_SPEED)
                return Search(False, f"no hole within {1000 * max_radius:.1f} mm of the aim "
                              f"(spiral radius limit, {tick} ticks)", lat, r, tick, peak_a,
                              peak_l, contact, arc)
            lat = r * (np.cos(th) * side + np.sin(th) * other)
        T = np.array(start, dtype=float)
        T[:3, 3] += s * m + lat
        sols = cell.kin.ik(T)
        if not sols:
            return Search(False, f"search pose out of reach at radius {1000 * np.linalg.norm(lat):.2f}"
                          " mm", lat, float(np.linalg.norm(lat)), tick, peak_a, peak_l, contact)
        q = min(sols, key=lambda c: float(np.abs(np.asarray(c) - q).max()))
        motion.command(cell, np.asarray(q))
        cell.step(motion.STEPS_PER_TICK)
    motion.move_line(cell, start, check=False, speed=INSERT_SPEED)
    r = float(np.linalg.norm(lat))
    why = (f"force limit on the rim ({peak_a:.1f} N axial, {peak_l:.1f} N lateral)"
           if tick < max_ticks - 1 else f"step limit ({max_ticks} ticks) at radius "
           f"{1000 * r:.2f} mm")
    return Search(False, why, lat, r, tick, peak_a, peak_l, contact)
