"""The execution planner's description of the world (Sec. VIII, item 5).

It holds only what the system has sensed or done — located poses from vision, what the gripper
holds, what the clamp holds — never the simulator's true poses. It is updated after each action
and marked stale when a monitored failure says the world differs from it.

What the data is:
  Pose = NDArray  # 4x4 homogeneous, world_from_object
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

Pose = np.ndarray


@dataclass(frozen=True)
class PartBelief:
    """What the system believes about one part."""

    part: str
    state: str                       # "unknown" | "on_table" | "held" | "fixtured" | "assembled"
    pose: Pose | None = None         # world_from_object, when on the table or fixtured
    stable_class: str | None = None
    grasp: str | None = None         # the grasp name while held
    touching: bool = False
    source: str = ""                 # which action last set this belief
    bound: float = 0.0               # m: the half-width vision reported for the located position

    def summary(self) -> str:
        if self.pose is None:
            where = ""
        else:
            p = self.pose[:3, 3]
            where = f" at ({p[0]:.4f}, {p[1]:.4f}, {p[2]:.4f})"
        extra = f" class {self.stable_class}" if self.stable_class else ""
        held = f" with grasp {self.grasp}" if self.grasp else ""
        return f"{self.part}: {self.state}{where}{extra}{held}"


@dataclass
class World:
    """The belief state: parts, gripper and fixture."""

    parts: dict[str, PartBelief] = field(default_factory=dict)
    gripper: str = "open"            # "open" | "closed"
    holding: str | None = None
    fixture_holds: str | None = None
    history: list[str] = field(default_factory=list)

    @classmethod
    def initial(cls, part_names: list[str]) -> World:
        """The initial state: every part somewhere on the table, its pose not known."""
        return cls(parts={p: PartBelief(p, "unknown") for p in part_names})

    def belief(self, part: str) -> PartBelief:
        return self.parts[part]

    def located(self, part: str, pose: Pose, stable_class: str | None, touching: bool,
                bound: float = 0.0) -> None:
        self._set(part, state="on_table", pose=np.array(pose, dtype=float),
                  stable_class=stable_class, grasp=None, touching=touching, source="sensed",
                  bound=float(bound) if np.isfinite(bound) else 0.0)

    def picked(self, part: str, grasp: str) -> None:
        self._set(part, state="held", pose=None, grasp=grasp, source="grasped")
        self.gripper, self.holding = "closed", part

    def put_down(self, part: str, pose: Pose, stable_class: str | None) -> None:
        self._set(part, state="on_table", pose=np.array(pose, dtype=float),
                  stable_class=stable_class, grasp=None, source="placed", bound=0.0)
        self.gripper, self.holding = "open", None

    def fixtured(self, part: str, pose: Pose) -> None:
        self._set(part, state="fixtured", pose=np.array(pose, dtype=float), grasp=None,
                  source="fixtured")
        self.gripper, self.holding, self.fixture_holds = "open", None, part

    def unfixtured(self, part: str) -> None:
        self._set(part, state="on_table", source="freed from the fixture")
        self.fixture_holds = None

    def assembled(self, part: str, holder: str, pose: Pose) -> None:
        self._set(part, state="assembled", pose=np.array(pose, dtype=float), grasp=None,
                  source="mated")
        self.gripper, self.holding = "open", None

    def lost(self, part: str, why: str) -> None:
        """A monitored failure says the part is not where we believed: its pose is unknown."""
        self._set(part, state="unknown", pose=None, grasp=None, source=f"failure: {why}")
        if self.holding == part:
            self.gripper, self.holding = "open", None

    def _set(self, part: str, **changes: Any) -> None:
        self.parts[part] = replace(self.parts[part], **changes)
        self.history.append(self.parts[part].summary())
