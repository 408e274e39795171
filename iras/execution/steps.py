"""Fully instantiated actions the execution monitor runs, and the records it returns (Sec. IX).

The assembly execution planner builds the steps; poses are the planned/sensed ones (never the
simulator's truth). A Locate step's observation is vision's `Located` record (re-exported here).

What the data is:
  Pose = NDArray   # 4x4 homogeneous transform, a_from_b (world_from_object, object_from_tool)
  Vec3 = NDArray   # (3,) world vector
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from iras.vision.located import Located

__all__ = [
    "FAILURE_KINDS",
    "Assemble",
    "Call",
    "Failure",
    "Fixture",
    "Locate",
    "Located",
    "MoveHome",
    "Outcome",
    "Pickup",
    "Primitives",
    "Putdown",
    "Step",
    "Unfixture",
    "Value",
]


@dataclass(frozen=True)
class Call:
    """One primitive of an execution section: its name and the action variables it names."""

    name: str
    args: tuple[str, ...] = ()

    @property
    def text(self) -> str:
        return f"{self.name}({', '.join(self.args)})" if self.args else self.name


def calls(names: str) -> tuple[Call, ...]:
    """Return the Calls of a space-separated list of primitive names (no arguments: each
    primitive then takes the step's own value of each kind it needs)."""
    return tuple(Call(n) for n in names.split())


@dataclass(frozen=True)
class Value:
    """The value an action variable is bound to for a step, with its kind
    (iras.dsl.argkinds: part, grasp, pose, fixture, vector, transform, point, distance)."""

    kind: str
    value: Any


@dataclass(frozen=True)
class GraspValue:
    """A grasp as a primitive takes it: the part, its name, the tool frame, the pad width."""

    part: str
    name: str
    object_from_tool: np.ndarray
    width: float | None = None


def _own(**kinds_values) -> dict[str, Value]:
    """A step's own values by kind (what a primitive called without arguments takes)."""
    return {k: Value(k, v) for k, v in kinds_values.items() if v is not None}


@dataclass(frozen=True, eq=False)
class Locate:
    """Find a part's pose with the cameras (served by the injected locator).

    With `expected` (and the support's height and the part's stable class) the part is measured
    where it should be, e.g. in its fixture after fixturing (the overhead search leaves the
    fixtures out).
    """
    part: str
    expected: np.ndarray | None = None
    support_z: float | None = None
    stable_class: str | None = None
    execution: tuple[Call, ...] = ()          # the Template's primitives (): DEFAULT
    bindings: dict = field(default_factory=dict)   # Template variable -> Value (planner)
    DEFAULT = calls("look")

    def slots(self) -> dict:
        return {"part": self.part, "expected": self.expected, "support_z": self.support_z,
                "stable_class": self.stable_class}

    def own(self) -> dict[str, Value]:
        return _own(part=self.part)


@dataclass(frozen=True, eq=False)
class Pickup:
    """Grasp a part at its sensed pose with a named grasp; `approach` back along tool z."""
    part: str
    grasp_name: str
    object_from_tool: np.ndarray
    world_from_object: np.ndarray
    approach: float = 0.08
    width: float | None = None        # the part's width between the pads, if known
    execution: tuple[Call, ...] = ()
    bindings: dict = field(default_factory=dict)   # Template variable -> Value (planner)
    DEFAULT = calls("open_gripper move_above descend close_gripper lift")

    def slots(self) -> dict:
        return {"part": self.part, "grasp": self.grasp_name, "world_from_object":
                self.world_from_object, "object_from_tool": self.object_from_tool,
                "approach": self.approach, "width": self.width}

    def own(self) -> dict[str, Value]:
        return _own(part=self.part, grasp=GraspValue(self.part, self.grasp_name,
                                                     self.object_from_tool, self.width),
                    pose=self.world_from_object)


@dataclass(frozen=True, eq=False)
class Putdown:
    """Put the held part down at a planned pose (lowered from `approach` above it)."""
    part: str
    world_from_object: np.ndarray
    approach: float = 0.08
    execution: tuple[Call, ...] = ()
    bindings: dict = field(default_factory=dict)   # Template variable -> Value (planner)
    DEFAULT = calls("transfer lower release retreat")

    def slots(self) -> dict:
        W = np.asarray(self.world_from_object, dtype=float)
        above = np.array(W)
        above[2, 3] += self.approach
        return {"part": self.part, "world_from_object": W, "approach_pose": above,
                "approach": self.approach, "may_touch": ("table",)}

    def own(self) -> dict[str, Value]:
        return _own(part=self.part, pose=np.asarray(self.world_from_object, dtype=float))


@dataclass(frozen=True, eq=False)
class Fixture:
    """Place the held part at PTm in a fixture, release it and close the jaws (to FTm)."""
    part: str
    world_from_object_placed: np.ndarray      # PTm
    world_from_object_fixtured: np.ndarray    # FTm
    approach_point: np.ndarray                # world position of the object origin above PTm
    jaw_opening: float | None = None          # expected jaw opening when closed on the part
    fixture: str | None = None                # None: the one the kb fixtures the part in
    execution: tuple[Call, ...] = ()
    bindings: dict = field(default_factory=dict)   # Template variable -> Value (planner)
    DEFAULT = calls("transfer lower release retreat close_jaws")
    RETREAT = 0.08                            # m back along the tool's z after the release

    def slots(self) -> dict:
        P = np.asarray(self.world_from_object_placed, dtype=float)
        above = np.array(P)
        above[:3, 3] = self.approach_point
        return {"part": self.part, "world_from_object": P, "approach_pose": above,
                "approach": self.RETREAT, "fixture": self.fixture,
                "jaw_opening": self.jaw_opening, "may_touch": ("$fixture", "table")}

    def own(self) -> dict[str, Value]:
        return _own(part=self.part, pose=np.asarray(self.world_from_object_placed, dtype=float),
                    fixture=self.fixture)


@dataclass(frozen=True, eq=False)
class Unfixture:
    """Open the fixture that holds the part."""
    part: str
    fixture: str | None = None                # None: the one the kb fixtures the part in
    execution: tuple[Call, ...] = ()
    bindings: dict = field(default_factory=dict)   # Template variable -> Value (planner)
    DEFAULT = calls("open_jaws")

    def slots(self) -> dict:
        return {"part": self.part, "fixture": self.fixture}

    def own(self) -> dict[str, Value]:
        return _own(part=self.part, fixture=self.fixture)


@dataclass(frozen=True, eq=False)
class Assemble:
    """Insert the held part into the holder: from `approach_distance` back along mate_vector."""
    part: str
    holder: str
    world_from_object: np.ndarray             # the mated pose of the held part
    mate_vector: np.ndarray                   # insertion direction, world, unit
    approach_distance: float = 0.05
    execution: tuple[Call, ...] = ()
    bindings: dict = field(default_factory=dict)   # Template variable -> Value (planner)
    # the fine-motion search tries one straight insertion before its spiral (the mate check's
    # bound let the aim lie within the insertion's reach: iras.execution.remedies.fine_motion)
    straight_first: bool = False
    DEFAULT = calls("transfer insert release retreat")

    def slots(self) -> dict:
        W = np.asarray(self.world_from_object, dtype=float)
        m = np.asarray(self.mate_vector, dtype=float)
        m = m / np.linalg.norm(m)
        start = np.array(W)
        start[:3, 3] -= self.approach_distance * m
        return {"part": self.part, "holder": self.holder, "world_from_object": W,
                "approach_pose": start, "mate_vector": m, "approach": self.approach_distance,
                "retreat_checked": False, "straight_first": self.straight_first}

    def own(self) -> dict[str, Value]:
        return _own(part=self.part, pose=np.asarray(self.world_from_object, dtype=float),
                    vector=np.asarray(self.mate_vector, dtype=float))


@dataclass(frozen=True, eq=False)
class MoveHome:
    """Move the arm to its home configuration."""
    execution: tuple[Call, ...] = ()
    bindings: dict = field(default_factory=dict)   # Template variable -> Value (planner)
    DEFAULT = calls("home")

    def slots(self) -> dict:
        return {}

    def own(self) -> dict[str, Value]:
        return {}


@dataclass(frozen=True, eq=False)
class Primitives:
    """Run an execution section over slots given outright (an action no handler expands)."""
    part: str
    values: dict
    execution: tuple[Call, ...] = ()
    bindings: dict = field(default_factory=dict)   # Template variable -> Value (planner)
    DEFAULT = ()

    def slots(self) -> dict:
        return {"part": self.part, **self.values}

    def own(self) -> dict[str, Value]:
        v = self.values
        grasp = None
        if v.get("object_from_tool") is not None:
            grasp = GraspValue(self.part, str(v.get("grasp", "")), v["object_from_tool"],
                               v.get("width"))
        return _own(part=self.part, grasp=grasp, pose=v.get("world_from_object"),
                    fixture=v.get("fixture"), vector=v.get("mate_vector"))


Step = Locate | Pickup | Putdown | Fixture | Unfixture | Assemble | MoveHome | Primitives

FAILURE_KINDS = ("missed_grasp", "dropped", "grasp_changed", "jam", "unreachable", "collision", "part_moved",
                 "not_holding", "holding", "fixture_failed", "not_found", "no_locator",
                 "unknown_primitive", "bad_argument")


@dataclass(frozen=True)
class Failure:
    """Why a step failed: a kind from FAILURE_KINDS, a one-line reason and sensor data."""
    kind: str
    reason: str
    data: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True, eq=False)
class Outcome:
    """The result of running one step: ok, the step, the failure (if any), observations."""
    ok: bool
    step: Step
    failure: Failure | None = None
    observations: dict[str, Any] = field(default_factory=dict)


