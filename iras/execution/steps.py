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
    "Failure",
    "Fixture",
    "Locate",
    "Located",
    "MoveHome",
    "Outcome",
    "Pickup",
    "Putdown",
    "Step",
    "Unfixture",
]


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


@dataclass(frozen=True, eq=False)
class Pickup:
    """Grasp a part at its sensed pose with a named grasp; `approach` back along tool z."""
    part: str
    grasp_name: str
    object_from_tool: np.ndarray
    world_from_object: np.ndarray
    approach: float = 0.08
    width: float | None = None        # the part's width between the pads, if known


@dataclass(frozen=True, eq=False)
class Putdown:
    """Put the held part down at a planned pose (lowered from `approach` above it)."""
    part: str
    world_from_object: np.ndarray
    approach: float = 0.08


@dataclass(frozen=True, eq=False)
class Fixture:
    """Place the held part at PTm in a fixture, release it and close the jaws (to FTm)."""
    part: str
    world_from_object_placed: np.ndarray      # PTm
    world_from_object_fixtured: np.ndarray    # FTm
    approach_point: np.ndarray                # world position of the object origin above PTm
    jaw_opening: float | None = None          # expected jaw opening when closed on the part
    fixture: str | None = None                # None: the one the kb fixtures the part in


@dataclass(frozen=True, eq=False)
class Unfixture:
    """Open the fixture that holds the part."""
    part: str
    fixture: str | None = None                # None: the one the kb fixtures the part in


@dataclass(frozen=True, eq=False)
class Assemble:
    """Insert the held part into the holder: from `approach_distance` back along mate_vector."""
    part: str
    holder: str
    world_from_object: np.ndarray             # the mated pose of the held part
    mate_vector: np.ndarray                   # insertion direction, world, unit
    approach_distance: float = 0.05


@dataclass(frozen=True, eq=False)
class MoveHome:
    """Move the arm to its home configuration."""


Step = Locate | Pickup | Putdown | Fixture | Unfixture | Assemble | MoveHome

FAILURE_KINDS = ("missed_grasp", "dropped", "grasp_changed", "jam", "unreachable", "collision", "part_moved",
                 "not_holding", "holding", "fixture_failed", "not_found", "no_locator")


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


