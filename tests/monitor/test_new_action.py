"""A new action written only in .rules, from registered primitives, runs in the cell (issue 13)."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np

from iras.cell import scripted
from iras.cell.truth import true_pose
from iras.dsl.loader import load_rules
from iras.execution import scripted as script
from iras.execution.actions import calls_of
from iras.execution.monitor import Monitor
from iras.execution.steps import Primitives
from iras.planning.plan import execution_terms

from .conftest import place

ROOT = Path(__file__).resolve().parents[2]
PRESENT = ROOT / "tests/execution/present/present.rules"


def present_calls(tmp_path):
    rules = tmp_path / "rules"
    shutil.copytree(ROOT / "rules", rules, ignore=shutil.ignore_patterns("examples"))
    shutil.copy(PRESENT, rules)
    return calls_of(execution_terms(load_rules(rules).action("present")))


def test_present_runs_from_its_execution_section(cell, tmp_path):
    calls = present_calls(tmp_path)
    assert [c.name for c in calls][:4] == ["transfer", "lower", "release", "retreat"]
    cell.reset()
    start = place(cell, "block", "f6", 0.72, -0.22, 0.5)
    mon = Monitor(cell)
    pick = script.pickup(cell, "block", start)
    assert mon.run(pick).ok
    reg = cell.kb.table.regions
    view = scripted.flat_pose(cell, "block", "f6", np.mean(reg["putdown_x"]),
                              np.mean(reg["putdown_y"]), 0.0)
    above = np.array(view)
    above[2, 3] += 0.08
    slots = {"world_from_object": view, "approach_pose": above, "approach": 0.08,
             "may_touch": ("table",), "object_from_tool": pick.object_from_tool,
             "width": pick.width}
    before = len(mon.primitives)
    out = mon.run(Primitives("block", slots, execution=calls))
    assert out.ok, out.failure
    assert mon.primitives[before:] == [c.text for c in calls]
    assert mon.held is not None and mon.held.part == "block"       # grasped again
    assert abs(out.observations["width_lifted"] - pick.width) < 0.004
    # it was set down at the viewing pose and lifted from there
    assert np.linalg.norm(true_pose(cell, "block")[:2, 3] - view[:2, 3]) < 0.01


def test_an_unregistered_primitive_is_a_typed_failure(cell):
    from iras.execution.steps import Call

    out = Monitor(cell).run(Primitives("block", {}, execution=(Call("teleport", ("Pos",)),)))
    assert not out.ok and out.failure.kind == "unknown_primitive"
