"""Hand-scripted steps from given poses (e.g. the simulator's), for tests and benchmarks only.

They stand in for the execution planner so that the monitor can be exercised alone; the poses
come from the caller.

What the data is:
  Pose = NDArray   # 4x4 homogeneous transform
"""

from __future__ import annotations

import numpy as np

from iras.cell.scripted import top_grasp
from iras.execution.steps import Assemble, Fixture, MoveHome, Pickup, Putdown, Step


def pickup(cell, part: str, world_from_object: np.ndarray, height: float = 0.010) -> Pickup:
    """Return a Pickup of `part` at world_from_object with the scripted grasp from above."""
    name, object_from_tool, width = top_grasp(cell, part, world_from_object, height)
    return Pickup(part, name, object_from_tool, np.asarray(world_from_object), 0.08, width)


def assembly_steps(cell, holder_pose: np.ndarray, inserted_pose: np.ndarray) -> list[Step]:
    """Return the steps that fixture the kb mate's holder (resting flat) and insert its
    inserted part (standing upright)."""
    from iras.cell.fixturing import fixtured_poses
    from iras.geometry.assembly import mate
    kb = cell.kb
    m = mate(kb)
    fp = fixtured_poses(kb, m.holder)
    approach = fp.world_from_fixture @ np.array([*kb.fixture(fp.fixture).approach, 1.0])
    steps: list[Step] = [pickup(cell, m.holder, holder_pose),
                         Fixture(m.holder, fp.world_from_object_placed,
                                 fp.world_from_object_fixtured, approach[:3], fp.jaw_opening,
                                 fixture=fp.fixture)]
    mated = fp.world_from_object_fixtured @ m.holder_from_inserted
    mate_vec = fp.world_from_object_fixtured[:3, :3] @ m.mate_vector
    steps.append(pickup(cell, m.inserted, inserted_pose, height=0.018))
    steps.append(Assemble(m.inserted, m.holder, mated, mate_vec, m.approach_distance))
    steps.append(MoveHome())
    return steps


def pick_place_steps(cell, part: str, start: np.ndarray, goal: np.ndarray) -> list[Step]:
    """Return pickup + putdown steps for a part (same grasp, goal given as a pose)."""
    pk = pickup(cell, part, start)
    return [pk, Putdown(part, goal), MoveHome()]
