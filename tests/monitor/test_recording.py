"""A run's pictures: a PNG snapshot per executed action and an animated GIF."""

from __future__ import annotations

from iras.cell import scripted
from iras.cell.pictures import PNG_SIGNATURE, Recorder
from iras.cell.truth import true_pose
from iras.execution import scripted as script
from iras.execution.monitor import Monitor
from iras.execution.steps import MoveHome, Putdown

from .conftest import place


def test_snapshot_per_action_and_gif(cell, tmp_path):
    cell.reset()
    cell.hooks.clear()
    start = place(cell, "block", "f6", 0.72, -0.25, 0.2)
    rec = Recorder(cell, tmp_path / "frames")
    try:
        mon = Monitor(cell)
        goal = scripted.flat_pose(cell, "block", "f6", 0.65, 0.15)
        outs = mon.run_all([script.pickup(cell, "block", start), Putdown("block", goal),
                            MoveHome()])
    finally:
        cell.hooks.clear()
    assert all(o.ok for o in outs)
    pngs = sorted((tmp_path / "frames").glob("*.png"))
    assert [p.name for p in pngs] == ["001-pickup.png", "002-putdown.png", "003-movehome.png"]
    assert all(p.read_bytes()[:8] == PNG_SIGNATURE for p in pngs)
    gif = rec.write_gif(tmp_path / "run.gif")
    assert gif.read_bytes()[:6] == b"GIF89a"
    assert abs(true_pose(cell, "block")[0, 3] - 0.65) < 0.003
