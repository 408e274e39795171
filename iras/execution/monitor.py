"""The execution monitor (Sec. IX): run each planned action on the cell and check it by sensing.

Each step becomes actuator commands (iras.cell.motion). Success is checked as in the paper:
a pickup by the gripper opening (a miss or a drop reads ~0: checked after closing, after lifting
and after the transfer), an assembly by the wrist force/torque sensor (a jam: axial resistance
above a threshold before the insertion depth is reached, or a lateral force). The monitor uses
only the step's planned poses, the arm's encoders and the sensors -- never the true poses.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from iras.cell import collide, motion, sensors
from iras.cell.collide import Held
from iras.execution.steps import (
    Assemble,
    Failure,
    Fixture,
    Locate,
    MoveHome,
    Outcome,
    Pickup,
    Putdown,
    Step,
    Unfixture,
)
from iras.geometry.assembly import fixturing
from iras.vision.located import Located, Locating, LookOverhead

MISS_WIDTH = 0.002        # m: an opening below this after closing means nothing is held
WIDTH_TOL = 0.004         # m: held width against the expected part width
OPEN_MARGIN = 0.010       # m: the fingers open this much wider than the part
RELEASE_CLEARANCE = 0.0015  # m: put parts down this far above the target (see below)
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
JAW_TOL = 0.003           # m: a fixture's jaw opening against the expected part extent
HELD_SPEED = 0.5          # fraction of the joint velocity limits while holding a part (full
                          # speed let a friction grasp turn the block ~3 deg in a transfer)


def _offset(T: np.ndarray, v) -> np.ndarray:
    """Return T translated by the world vector v."""
    out = np.array(T, dtype=float)
    out[:3, 3] += np.asarray(v, dtype=float)
    return out


def _back(T: np.ndarray, d: float) -> np.ndarray:
    """Return T moved d back along its own z (the tool's approach direction)."""
    return _offset(T, -d * np.asarray(T)[:3, 2])


class Monitor:
    """Run steps on a Cell. Locate steps go to the locator (`start(part)` and `measure(...)`
    return a vision Locating); the monitor captures the images it asks for."""

    def __init__(self, cell, locator=None):
        self.cell = cell
        self.locator = locator
        self.held: Held | None = None
        self.history: list[Outcome] = []

    # the cameras -------------------------------------------------------------------------------
    def move_camera_above(self, x: float, y: float, height: float | None = None):
        """Move the gripper camera to `height` above the table over (x, y), looking down."""
        cam = self.cell.kb.cameras["gripper"].params
        h = cam.get("view_height", 0.25) if height is None else height
        tool_from_cam = sensors.tool_from_camera(self.cell)
        res = None
        for yaw in (0.0, np.pi / 2, np.pi, -np.pi / 2):
            c, s = np.cos(yaw), np.sin(yaw)
            world_from_cam = np.eye(4)
            world_from_cam[:3, :3] = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]) @ np.diag(
                [1.0, -1.0, -1.0])
            world_from_cam[:3, 3] = [x, y, self.cell.kb.table.height + h]
            res = motion.move_to(self.cell, world_from_cam @ np.linalg.inv(tool_from_cam),
                                 held=self.held)
            if res.ok:
                return res
        return res

    def gripper_image(self) -> np.ndarray:
        return sensors.gripper_image(self.cell)

    def gripper_camera_pose(self) -> np.ndarray:
        """Return the gripper camera's world_from_camera from the joint encoders (our FK)."""
        return sensors.camera_spec(self.cell, "gripper").world_from_camera

    def go_home(self):
        """Move the arm home (out of the overhead camera's view) under position control."""
        return motion.move_path(self.cell, motion.home_q(self.cell)[None], held=self.held)

    def overhead_image(self) -> np.ndarray:
        return sensors.overhead_image(self.cell)

    def camera_spec(self, name: str):
        return sensors.camera_spec(self.cell, name)

    # running steps ------------------------------------------------------------------------------
    def run(self, step: Step) -> Outcome:
        """Run one step and return its Outcome."""
        handler = {Locate: self._locate, Pickup: self._pickup, Putdown: self._putdown,
                   Fixture: self._fixture, Unfixture: self._unfixture, Assemble: self._assemble,
                   MoveHome: self._home}[type(step)]
        out = handler(step)
        self.history.append(out)
        self.cell.event("step_done", step)
        return out

    def run_all(self, steps) -> list[Outcome]:
        """Run steps in order, stopping at the first failure."""
        outs = []
        for st in steps:
            outs.append(self.run(st))
            if not outs[-1].ok:
                break
        return outs

    def _fail(self, step, kind: str, reason: str, **data: Any) -> Outcome:
        return Outcome(False, step, Failure(kind, reason, data), dict(data))

    def _motion_failure(self, step, res, what: str) -> Outcome:
        kind = res.kind if res.kind in ("collision", "unreachable") else "unreachable"
        return self._fail(step, kind, f"{what}: {res.reason}",
                          collisions=[(c.a, c.b, c.depth) for c in res.collisions])

    # handlers -------------------------------------------------------------------------------------
    def _locate(self, step: Locate) -> Outcome:
        if self.locator is None:
            return self._fail(step, "no_locator", "no locator was given to the monitor")
        try:
            if step.expected is not None:
                request = self.locator.measure(step.part, step.expected, step.support_z,
                                               step.stable_class)
            else:
                request = self.locator.start(step.part)
            found = self._serve(request)
        except Exception as exc:  # noqa: BLE001 -- a vision failure is a sensing outcome
            return self._fail(step, "not_found", f"locating {step.part}: {exc}")
        self.cell.event("located", step)
        return Outcome(True, step, None, {"located": found})

    def _serve(self, request: Locating) -> Located:
        """Capture every view the locate request asks for; return what it located."""
        while (req := request.request()) is not None:
            if isinstance(req, LookOverhead):
                if req.clear:
                    self.go_home()
                request.give(self.overhead_image(),
                             self.camera_spec("overhead").world_from_camera)
            elif self.move_camera_above(req.x, req.y).ok:
                request.give(self.gripper_image(), self.gripper_camera_pose())
            else:
                request.give(None)
        return request.result()

    def _fixture_name(self, step) -> str:
        """Return the fixture a Fixture/Unfixture step names, or the kb's for its part."""
        return step.fixture or fixturing(self.cell.kb, step.part).fixture

    def _pickup(self, step: Pickup) -> Outcome:
        cell = self.cell
        if self.held is not None:
            return self._fail(step, "holding", f"already holding {self.held.part}")
        grasp = np.asarray(step.world_from_object) @ np.asarray(step.object_from_tool)
        above = _back(grasp, step.approach)
        g = cell.kb.gripper
        opening = g.max_opening if step.width is None else min(g.max_opening,
                                                              step.width + 2 * OPEN_MARGIN)
        motion.gripper(cell, opening)
        res = motion.move_to(cell, above)
        if not res.ok:
            return self._motion_failure(step, res, "approach")
        res = motion.move_line(cell, grasp)
        if not res.ok:
            return self._motion_failure(step, res, "descent to the grasp")
        width = motion.gripper(cell, g.min_opening)
        cell.event("grasped", step)
        obs = {"width_closed": width}
        if width < MISS_WIDTH:
            motion.gripper(cell, opening)
            motion.move_line(cell, above)
            return self._fail(step, "missed_grasp",
                              f"gripper closed to {width * 1000:.1f} mm: nothing grasped", **obs)
        if step.width is not None and abs(width - step.width) > WIDTH_TOL:
            motion.gripper(cell, opening)
            motion.move_line(cell, above)
            return self._fail(step, "part_moved",
                              f"grasped width {width * 1000:.1f} mm, expected "
                              f"{step.width * 1000:.1f} mm: the part is not where it was sensed",
                              **obs)
        # the gripper width confirmed the planned grasp: from here on the motion checks carry
        # the part there (what the system believes it holds, not the fingers' contacts)
        self.held = Held(step.part, np.asarray(step.object_from_tool, dtype=float), width)
        res = motion.move_line(cell, above, speed=HELD_SPEED, held=self.held)
        cell.event("lifted", step)
        width2 = sensors.gripper_width(cell)
        obs["width_lifted"] = width2
        if width2 < MISS_WIDTH:
            self.held = None
            return self._fail(step, "dropped", f"{step.part} dropped while lifting", **obs)
        if not res.ok:
            return self._motion_failure(step, res, "lift")
        return Outcome(True, step, None, obs)

    def _check_held(self, step, where: str) -> Outcome | None:
        """Return a failure if the fingers say the part is gone ('dropped') or is no longer
        held as planned ('grasp_changed': the opening moved off the held width, so the part
        turned or slid between the pads and its pose in the hand is unknown; still held)."""
        w = sensors.gripper_width(self.cell)
        part = self.held.part if self.held else step.part
        if self.held is not None and abs(w - self.held.width) > WIDTH_TOL:
            # squeeze again and read the opening once the fingers stop: closing fingers pass
            # every width on their way to empty
            w = motion.gripper(self.cell, self.cell.kb.gripper.min_opening)
        if w < MISS_WIDTH:
            self.held = None
            return self._fail(step, "dropped", f"{part} dropped {where} (gripper opening "
                              f"{w * 1000:.1f} mm)", width=w)
        if self.held is not None and abs(w - self.held.width) > WIDTH_TOL:
            was = self.held.width
            # still held, at the width now measured (the planned grasp is all we know of it)
            self.held = Held(self.held.part, self.held.object_from_tool, w)
            return self._fail(step, "grasp_changed",
                              f"{part} turned or slid in the fingers {where} (gripper opening "
                              f"{w * 1000:.1f} mm, held at {was * 1000:.1f} mm)",
                              width=w, held_width=was)
        return None

    def _transfer_and_release(self, step, world_from_object: np.ndarray, above_pos,
                              approach: float, may_touch: tuple[str, ...]) -> Outcome | None:
        """Carry the held part above a target, lower it there and open the fingers."""
        cell = self.cell
        if self.held is None or self.held.part != step.part:
            return self._fail(step, "not_holding", f"not holding {step.part}")
        target = np.asarray(world_from_object) @ self.held.object_from_tool
        above = np.array(target)
        above[:3, 3] = above_pos
        res = motion.move_to(cell, above, speed=HELD_SPEED, held=self.held)
        cell.event("transferred", step)
        bad = self._check_held(step, "during the transfer")
        if bad:
            return bad
        if not res.ok:
            return self._motion_failure(step, res, "transfer")
        res = motion.move_line(cell, _offset(target, [0, 0, RELEASE_CLEARANCE]),
                               held_may_touch=may_touch, speed=HELD_SPEED, held=self.held)
        if not res.ok:
            return self._motion_failure(step, res, "lowering")
        bad = self._check_held(step, "while lowering")
        if bad:
            return bad
        motion.gripper(cell, min(cell.kb.gripper.max_opening, self.held.width + 2 * OPEN_MARGIN))
        self.held = None
        res = motion.move_line(cell, _back(target, approach))
        if not res.ok:
            return self._motion_failure(step, res, "retreat")
        return None

    def _putdown(self, step: Putdown) -> Outcome:
        W = np.asarray(step.world_from_object)
        above = W[:3, 3] + [0.0, 0.0, step.approach]
        if self.held is not None:
            above = (W @ self.held.object_from_tool)[:3, 3] + [0.0, 0.0, step.approach]
        bad = self._transfer_and_release(step, W, above, step.approach, ("table",))
        return bad or Outcome(True, step)

    def _fixture(self, step: Fixture) -> Outcome:
        P = np.asarray(step.world_from_object_placed)
        if self.held is None:
            return self._fail(step, "not_holding", f"not holding {step.part}")
        object_at_approach = np.array(P)
        object_at_approach[:3, 3] = step.approach_point
        above = (object_at_approach @ self.held.object_from_tool)[:3, 3]
        fixture = self._fixture_name(step)
        bad = self._transfer_and_release(step, P, above, 0.08, (fixture, "table"))
        if bad:
            return bad
        opening = motion.fixture_jaws(self.cell, fixture, close=True)
        obs = {"jaw_opening": opening}
        if opening < self.cell.kb.fixture(fixture).min_opening + MISS_WIDTH:
            return self._fail(step, "fixture_failed", f"the {fixture} closed on nothing", **obs)
        if step.jaw_opening is not None and abs(opening - step.jaw_opening) > JAW_TOL:
            return self._fail(step, "fixture_failed",
                              f"{fixture} opening {opening * 1000:.1f} mm, expected "
                              f"{step.jaw_opening * 1000:.1f} mm", **obs)
        return Outcome(True, step, None, obs)

    def _unfixture(self, step: Unfixture) -> Outcome:
        fixture = self._fixture_name(step)
        return Outcome(True, step, None,
                       {"jaw_opening": motion.fixture_jaws(self.cell, fixture, close=False)})

    def _home(self, step: MoveHome) -> Outcome:
        res = motion.move_path(self.cell, motion.home_q(self.cell)[None], held=self.held)
        if not res.ok:
            return self._motion_failure(step, res, "home")
        return Outcome(True, step)

    def _assemble(self, step: Assemble) -> Outcome:
        cell = self.cell
        if self.held is None or self.held.part != step.part:
            return self._fail(step, "not_holding", f"not holding {step.part}")
        m = np.asarray(step.mate_vector, dtype=float)
        m = m / np.linalg.norm(m)
        mated = np.asarray(step.world_from_object) @ self.held.object_from_tool
        start = _offset(mated, -step.approach_distance * m)
        res = motion.move_to(cell, start, speed=HELD_SPEED, held=self.held)
        cell.event("transferred", step)
        bad = self._check_held(step, "during the transfer")
        if bad:
            return bad
        if not res.ok:
            return self._motion_failure(step, res, "approach to the mate")
        motion.settle(cell, cell.arm_target)
        cell.event("before_insert", step)
        path, why = motion.line_path(cell, mated)
        if path is None:
            return self._fail(step, "unreachable", f"insertion line: {why}")
        hits = collide.check_path(cell, np.vstack([motion.arm_q(cell), path]),
                                  held_may_touch=(step.holder,), held=self.held)
        if hits:
            names = ", ".join(sorted({f"{h.a}/{h.b}" for h in hits}))
            return self._fail(step, "collision", f"insertion line would collide: {names}",
                              collisions=[(h.a, h.b, h.depth) for h in hits])
        # recovery from a mating error (Sec. IX, [15]): back out and retry from the approach
        # point shifted sideways by up to RETRY_RADIUS; an error beyond that stays a jam
        side = np.cross(m, [1.0, 0.0, 0.0] if abs(m[0]) < 0.9 else [0.0, 1.0, 0.0])
        side /= np.linalg.norm(side)
        other = np.cross(m, side)
        offsets = [np.zeros(3)] + [
            RETRY_RADIUS * ring * (np.cos(a) * side + np.sin(a) * other)
            for ring in range(1, RETRY_RINGS + 1)
            for a in np.arange(RETRIES) * (2 * np.pi / max(RETRIES, 1))]
        tries = []
        for k, off in enumerate(offsets):
            if k:
                back = motion.move_line(cell, _offset(start, off), check=False,
                                        speed=INSERT_SPEED)
                if not back.ok:
                    break
            ins = insert(cell, _offset(start, off), m, step.approach_distance)
            tries.append(ins)
            if ins.ok:
                break
        obs = {"peak_axial": max(t.peak_axial for t in tries),
               "peak_lateral": max(t.peak_lateral for t in tries),
               "depth_reached": max(t.depth for t in tries), "depth_goal": step.approach_distance,
               "attempts": len(tries), "correction": ins.correction}
        if not ins.ok:
            motion.move_line(cell, start, check=False, speed=INSERT_SPEED)
            return self._fail(step, "jam", f"insertion of {step.part}: {ins.reason} "
                              f"({len(tries)} attempt(s))", **obs)
        motion.gripper(cell, min(cell.kb.gripper.max_opening, self.held.width + 2 * OPEN_MARGIN))
        self.held = None
        motion.move_line(cell, _back(mated, step.approach_distance))
        return Outcome(True, step, None, obs)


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
