"""A part's placed (PTm) and fixtured (FTm) poses in its fixture, for scoring and scripts.

The poses come from the Sec. V solver (iras.geometry.fixture) for the kb's fixturing entry.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from iras.geometry.fixture import fixture_pose


@dataclass(frozen=True)
class FixturedPoses:
    part: str
    fixture: str
    world_from_fixture: np.ndarray
    world_from_object_placed: np.ndarray     # PTm
    world_from_object_fixtured: np.ndarray   # FTm
    jaw_opening: float                       # the part's extent between the jaws


def fixtured_poses(kb, part: str | None = None) -> FixturedPoses:
    """Return PTm, FTm and the expected jaw opening for fixturing `part` (default: the part
    the kb fixtures) in the fixture its kb fixturing entry names."""
    fp = fixture_pose(kb, part)
    return FixturedPoses(fp.part, fp.fixture, fp.world_from_fixture, fp.world_from_object_placed,
                         fp.world_from_object_fixtured, float(fp.jaw_opening))
