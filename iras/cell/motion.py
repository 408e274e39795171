"""Actuator commands: arm motions under position control, the gripper and the fixtures.

Joint paths come from our closed-form IK (iras.geometry.kinematics), never from PyBullet's.
Every motion is checked on the ghost world before it runs; a colliding motion is refused with a
record naming the links that would collide. Teleporting is allowed only with nothing held.

What the data is:
  Q    = NDArray   # (6,) arm joint vector, radians
  Path = NDArray   # (k, 6) joint waypoints
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

import numpy as np
import pybullet as pb
from scipy.spatial.transform import Rotation, Slerp

from iras.cell import collide
from iras.cell.sensors import arm_q, arm_qd  # the joint encoders (the controller's exact reading)
from iras.motion.timing import parameterise

ARM_FORCE = 4000.0        # N m: strong motors so that the position servo barely lags
POSITION_GAIN = 0.5
SPEED_FACTOR = 1.0        # times the kb joint velocity limits (2x made friction grasps slip)
SETTLE_TOL = 2e-4         # rad
SETTLE_CAP = 240          # steps
LINE_STEP = 0.005         # m between Cartesian waypoints
LINE_ROT_STEP = 0.05      # rad
BRANCH_JUMP = 0.5
LIMIT_MARGIN = 0.2        # rad
STEPS_PER_TICK = 2
RELEASE_RELAX = 60                   # steps (0.25 s, the servo's settling time) holding the arm still first
RELEASE_SETTLE = 40                  # steps between dropping the friction grasp and opening
RELEASE_EASE = 0.004                 # m: the fingers first ease open this much ...
RELEASE_FORCE = 20.0                 # N: ... with this force
RELEASE_RAMP = 60                    # ... in this many 2-step ticks
TICK = STEPS_PER_TICK / 240.0         # rad: a larger joint jump between waypoints is a branch switch


@dataclass(frozen=True)
class MotionResult:
    """What a motion command did: ok, or refused/failed with a reason (and colliding links)."""
    ok: bool
    reason: str = ""
    collisions: tuple[collide.Contact, ...] = ()
    q: np.ndarray = field(default_factory=lambda: np.zeros(6))
    steps: int = 0
    kind: str = ""            # on failure: "collision" | "unreachable" | "blocked"


def home_q(cell) -> np.ndarray:
    """Return the home configuration: tool pointing down high above the table's near edge."""
    t = cell.kb.table
    target = np.eye(4)
    target[:3, :3] = [[1, 0, 0], [0, -1, 0], [0, 0, -1]]
    target[:3, 3] = [t.x_range[0] + 0.15, 0.0, t.height + 0.55]
    sols = cell.kin.ik(target)
    if not sols:
        raise RuntimeError("home pose out of reach")
    return min(sols, key=lambda q: float(np.abs(q).sum()))


def command(cell, q: np.ndarray, qd: np.ndarray | None = None) -> None:
    """Set the arm's position-control targets (and feed-forward velocities)."""
    r = cell.robot
    cell.arm_target = np.array(q, dtype=float)
    vmax = np.array(cell.kb.robot.max_velocity) * SPEED_FACTOR
    pb.setJointMotorControlArray(
        r.body, r.arm, pb.POSITION_CONTROL, targetPositions=list(q),
        targetVelocities=list(qd if qd is not None else np.zeros(6)),
        forces=[ARM_FORCE] * 6, positionGains=[POSITION_GAIN] * 6, velocityGains=[1.0] * 6,
        physicsClientId=cell.cid)
    for j, v in zip(r.arm, vmax):
        pb.changeDynamics(r.body, j, maxJointVelocity=float(v), physicsClientId=cell.cid)


def teleport(cell, q: np.ndarray, opening: float | None = None) -> None:
    """Set the arm (and the finger opening) exactly, without dynamics. Only with nothing held."""
    if held_part(cell) is not None:
        raise RuntimeError("refusing to teleport the arm while it holds a part")
    r = cell.robot
    for j, v in zip(r.arm, q):
        pb.resetJointState(r.body, j, float(v), 0.0, physicsClientId=cell.cid)
    if opening is not None:
        for f in r.fingers:
            pb.resetJointState(r.body, f, opening / 2, 0.0, physicsClientId=cell.cid)
        _command_fingers(cell, opening, cell.kb.gripper.grip_force)
    command(cell, np.asarray(q))


def held_part(cell) -> str | None:
    """Return the part in the grasp: the simulated world's truth (finger contacts), used by
    the cell itself (teleport refusal, the friction grasp), never by the motion check."""
    touching = _touching_part(cell)
    if cell.grip is not None and touching != cell.grip.part:
        cell.grip.release(cell)      # the part slipped out: nothing holds it any more
    return touching


def _touching_part(cell) -> str | None:
    """Return the part both fingers touch (the simulator's contacts: the world, not a belief)."""
    r = cell.robot
    for name, body in cell.parts.items():
        touching = [bool(pb.getContactPoints(r.body, body, f, -1, physicsClientId=cell.cid))
                    for f in r.fingers]
        if all(touching):
            return name
    return None


def densify(path: np.ndarray, max_step: float) -> np.ndarray:
    """Insert waypoints so that no joint moves more than max_step between two of them."""
    path = np.asarray(path, dtype=float)
    out = [path[0]]
    for a, b in itertools.pairwise(path):
        n = max(1, int(np.ceil(np.abs(b - a).max() / max_step)))
        out += [a + (b - a) * (i / n) for i in range(1, n + 1)]
    return np.array(out)


def move_path(cell, path: np.ndarray, check: bool = True, ignore: tuple[str, ...] = (),
              guard=None, speed: float = 1.0, held_may_touch: tuple[str, ...] = (),
              held: collide.Held | None = None, plan: bool = False) -> MotionResult:
    """Drive the arm along a joint path under position control, after a collision check.

    `plan`: a one-waypoint joint move goes through the cell's arm planner, when it has one
    (`cell.planner`, an iras.motion.arm.ArmPlanner): straight if that is clear of everything
    sensed, else around it (iras.motion).

    `held` is the part the monitor believes it holds, at its planned grasp: the check carries
    it with the tool (the simulator's finger contacts do not decide it).

    `guard(cell, i)` is called after each control tick; returning a string stops the motion
    with that reason (kind "blocked") -- used for guarded moves watched by the F/T sensor.
    """
    q0 = arm_q(cell)
    path = np.vstack([q0, np.asarray(path, dtype=float).reshape(-1, 6)])
    planner = getattr(cell, "planner", None)
    if plan and planner is not None and len(path) == 2:
        from iras.cell.sensors import gripper_width, jaw_opening
        mp = planner.route(q0, path[-1], gripper_width(cell),
                           {n: jaw_opening(cell, n) for n in cell.world.fixtures}, held)
        if not mp.ok:
            hits = tuple(collide.Contact(h.a, h.b, 0.0, 0) for h in mp.hits)
            return MotionResult(False, mp.reason, hits, q0, kind="collision")
        path = mp.path
    if check:
        hits = collide.check_path(cell, path, ignore=ignore, held_may_touch=held_may_touch,
                                  held=held)
        if hits:
            names = ", ".join(sorted({f"{h.a}/{h.b}" for h in hits}))
            return MotionResult(False, f"motion would collide: {names}", tuple(hits), q0,
                                kind="collision")
    vmax = np.array(cell.kb.robot.max_velocity) * SPEED_FACTOR * speed
    start = cell.steps
    # time-scale the whole path with a smooth (quintic) profile: peak speed within vmax
    dense = list(parameterise(path, vmax, TICK).q)
    prev = dense[0]
    for i, q in enumerate(dense[1:]):
        qd = (q - prev) / TICK
        command(cell, q, qd)
        cell.step(STEPS_PER_TICK)
        prev = q
        if guard is not None:
            why = guard(cell, i)
            if why:
                command(cell, arm_q(cell))
                return MotionResult(False, why, (), arm_q(cell), cell.steps - start, "blocked")
    settle(cell, dense[-1])
    return MotionResult(True, "", (), arm_q(cell), cell.steps - start)


def settle(cell, q: np.ndarray, tol: float = SETTLE_TOL, cap: int = SETTLE_CAP) -> bool:
    """Hold target q and step until the arm is there and at rest (or the cap is reached)."""
    command(cell, q)
    for _ in range(cap // 4):
        cell.step(4)
        if np.abs(arm_q(cell) - q).max() < tol and np.abs(arm_qd(cell)).max() < 1e-3:
            return True
    return False


def line_path(cell, world_from_tool_goal: np.ndarray, q_start: np.ndarray | None = None):
    """Return (path, reason): IK waypoints of a straight tool motion, one continuous branch."""
    q = arm_q(cell) if q_start is None else np.asarray(q_start)
    T0 = cell.kin.fk(q)
    T1 = np.asarray(world_from_tool_goal)
    dp = np.linalg.norm(T1[:3, 3] - T0[:3, 3])
    rots = Rotation.from_matrix(np.stack([T0[:3, :3], T1[:3, :3]]))
    ang = (rots[0].inv() * rots[1]).magnitude()
    n = max(1, int(np.ceil(max(dp / LINE_STEP, ang / LINE_ROT_STEP))))
    slerp = Slerp([0.0, 1.0], rots)
    s = np.linspace(0.0, 1.0, n + 1)[1:]
    poses = np.repeat(np.eye(4)[None], n, axis=0)
    poses[:, :3, :3] = slerp(s).as_matrix()
    poses[:, :3, 3] = T0[:3, 3] + s[:, None] * (T1[:3, 3] - T0[:3, 3])
    sols = cell.kin.ik_many(poses)
    path = []
    for k, cand in enumerate(sols):
        cand = np.asarray(cand).reshape(-1, 6)
        if len(cand) == 0:
            return None, f"waypoint {k + 1}/{n} of the straight move is out of reach"
        j = int(np.argmin(np.abs(cand - q).max(axis=1)))
        if np.abs(cand[j] - q).max() > BRANCH_JUMP:
            return None, f"no IK branch continuous with the current arm at waypoint {k + 1}/{n}"
        q = cand[j]
        path.append(q)
    return np.array(path), ""


def move_line(cell, world_from_tool_goal: np.ndarray, check: bool = True,
              ignore: tuple[str, ...] = (), guard=None, speed: float = 1.0,
              held_may_touch: tuple[str, ...] = (), held: collide.Held | None = None
              ) -> MotionResult:
    """Move the tool in a straight line (position and slerped orientation) to a goal pose."""
    path, why = line_path(cell, world_from_tool_goal)
    if path is None:
        return MotionResult(False, why, (), arm_q(cell), kind="unreachable")
    return move_path(cell, path, check=check, ignore=ignore, guard=guard, speed=speed,
                     held_may_touch=held_may_touch, held=held)


def _cost(cell, s: np.ndarray, q: np.ndarray) -> float:
    """Rank IK solutions: joint travel, plus a penalty within LIMIT_MARGIN of a joint limit
    (a wrist parked on its limit jerked a released block 5 mm)."""
    margin = np.minimum(s - cell.kin.lower, cell.kin.upper - s)
    return float(np.abs(s - q).sum() + 100.0 * np.clip(LIMIT_MARGIN - margin, 0, None).sum())


def move_to(cell, world_from_tool: np.ndarray, check: bool = True,
            ignore: tuple[str, ...] = (), held_may_touch: tuple[str, ...] = (),
            speed: float = 1.0, held: collide.Held | None = None) -> MotionResult:
    """Move in joint space to the IK solution nearest the current arm (checked for collisions)."""
    sols = cell.kin.ik(np.asarray(world_from_tool))
    q = arm_q(cell)
    if not sols:
        why = cell.kin.solve(np.asarray(world_from_tool)).reason or "out of reach"
        return MotionResult(False, f"unreachable: {why}", (), q, kind="unreachable")
    sols = sorted(sols, key=lambda s: _cost(cell, np.asarray(s), q))
    first = None
    for s in sols[:4]:
        res = move_path(cell, np.asarray(s)[None], check=check, ignore=ignore,
                        held_may_touch=held_may_touch, speed=speed, held=held, plan=True)
        if res.ok or res.kind != "collision":
            return res
        first = first or res
    return first  # type: ignore[return-value]


# gripper and fixtures --------------------------------------------------------------------------
def _command_fingers(cell, opening: float, force: float) -> None:
    r = cell.robot
    pb.setJointMotorControlArray(r.body, r.fingers, pb.POSITION_CONTROL,
                                 targetPositions=[opening / 2] * 2, forces=[force] * 2,
                                 positionGains=[0.3] * 2, physicsClientId=cell.cid)


def gripper(cell, opening: float, force: float | None = None, cap: int = 240) -> float:
    """Drive the fingers towards `opening` with a force; step until they stop; return width.

    Closing on a part that both fingers then touch adds the friction grasp (see `Grip`).
    """
    g = cell.kb.gripper
    opening = float(np.clip(opening, g.min_opening, g.max_opening))
    from iras.cell.sensors import gripper_width
    if cell.grip is not None and opening > gripper_width(cell) + 1e-4:
        # hold the arm where it is first: a part resting on the table or pushed into a hole
        # strains the position servo, and that strain kicked the part as the grasp let go
        # (an inserted peg tilted 1-1.5 mm off the hole axis, a block slid 4-8 mm along the
        # clamp's jaws; measured on demo seeds 8, 29, 33, 40)
        command(cell, arm_q(cell))
        cell.step(RELEASE_RELAX)
        cell.grip.release(cell)
        # let the part settle in the still-closed fingers before they open: removing the
        # constraint while the fingers drove apart kicked an inserted peg over by ~4 deg
        # (1-2 mm off the hole axis at the opening; measured, bench/insertion.py)
        # and ease the squeeze off slowly (a full-force opening flicked the part sideways)
        cell.step(RELEASE_SETTLE)
        w0 = gripper_width(cell)
        for k in range(1, RELEASE_RAMP + 1):
            _command_fingers(cell, w0 + RELEASE_EASE * k / RELEASE_RAMP, RELEASE_FORCE)
            cell.step(2)
    _command_fingers(cell, opening, g.grip_force if force is None else force)
    from iras.cell.sensors import gripper_width
    last = gripper_width(cell)
    still = 0
    for _ in range(cap // 4):
        cell.step(4)
        w = gripper_width(cell)
        still = still + 1 if abs(w - last) < 2e-5 else 0
        last = w
        if still >= 3:
            break
    if cell.grip is None and opening < last:
        part = _touching_part(cell)
        if part is not None:
            cell.grip = Grip.make(cell, part, g.grip_force if force is None else force)
    return last


@dataclass
class Grip:
    """A friction grasp: a fixed constraint tool -> part whose force is bounded by the friction
    capacity (2 fingers x mu x grip force), so the part sticks until overloaded, then slides.

    Bullet's point contacts between flat pads and a cylinder let a held peg creep ~0.5 mm and
    pivot a few degrees in a transfer (more than the 0.25 mm peg/hole clearance); this keeps
    Coulomb-like stick/slip with the grasp's real capacity. Finger contacts stay active.
    """
    part: str
    constraint: int
    force: float
    mu: float

    @staticmethod
    def make(cell, part: str, force: float) -> Grip:
        from iras.geometry.transforms import from_quat, inv
        r = cell.robot
        body = cell.parts[part]
        st = pb.getLinkState(r.body, r.tool, computeForwardKinematics=True,
                             physicsClientId=cell.cid)
        world_from_tool = from_quat(st[5], st[4])
        p, q = pb.getBasePositionAndOrientation(body, physicsClientId=cell.cid)
        tool_from_part = inv(world_from_tool) @ from_quat(q, p)
        from iras.geometry.transforms import to_quat
        # the constraint frames are given relative to the link's inertial frame (tool link: origin)
        c = pb.createConstraint(r.body, r.tool, body, -1, pb.JOINT_FIXED, [0, 0, 0],
                                list(tool_from_part[:3, 3]), [0, 0, 0],
                                list(to_quat(tool_from_part)), [0, 0, 0, 1],
                                physicsClientId=cell.cid)
        mu = cell.kb.gripper.finger_friction * cell.kb.part(part).friction
        grip = Grip(part, c, force, mu)
        grip.apply(cell)
        return grip

    def capacity(self) -> float:
        return 2.0 * self.mu * self.force

    def apply(self, cell) -> None:
        pb.changeConstraint(self.constraint, maxForce=max(self.capacity(), 0.0),
                            physicsClientId=cell.cid)

    def set_friction(self, cell, mu: float) -> None:
        """Change the pads' friction (fault injection: a slipping grasp); 0 lets go."""
        self.mu = mu
        if self.capacity() <= 1e-9:   # pybullet reads maxForce 0 as unbounded
            self.release(cell)
        else:
            self.apply(cell)

    def release(self, cell) -> None:
        pb.removeConstraint(self.constraint, physicsClientId=cell.cid)
        cell.grip = None


def fixture_jaws(cell, fixture: str, close: bool, cap: int = 480) -> float:
    """Close (with the fixture's kb force) or open a fixture's moving jaw; return the opening."""
    from iras.cell.bodies import jaw_travel
    from iras.cell.sensors import jaw_opening
    fx = cell.kb.fixture(fixture)
    target = jaw_travel(fx, fx.min_opening if close else fx.max_opening)
    pb.setJointMotorControl2(cell.world.fixtures[fixture], 0, pb.POSITION_CONTROL,
                             targetPosition=target, force=fx.force, maxVelocity=0.2,
                             physicsClientId=cell.cid)
    last = jaw_opening(cell, fixture)
    still = 0
    for _ in range(cap // 4):
        cell.step(4)
        w = jaw_opening(cell, fixture)
        still = still + 1 if abs(w - last) < 1e-5 else 0
        last = w
        if still >= 3:
            break
    return last
