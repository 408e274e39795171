"""An action with effects no handler of the execution planner knows runs from a task plan
(issue 13): its variables are bound by what they are (a part, the grasp held, the pose the
part was taken from), and its primitives run with those values."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SHOW = ROOT / "tests/execution/show/show.rules"
HELD = "goal(G2, ActionId, [ holding(Inserted, Grasp, Location) ],"


def with_show(dst: Path, execution: str | None = None) -> Path:
    """rules/ plus show.rules, the assembly asking for shown(Inserted) before the mating."""
    shutil.copytree(ROOT / "rules", dst, ignore=shutil.ignore_patterns("examples"))
    text = SHOW.read_text(encoding="utf-8")
    if execution is not None:
        text = text.replace("transfer(Grasp, Location), home", execution)
    (dst / "show.rules").write_text(text, encoding="utf-8")
    asm = dst / "assemble.rules"
    src = asm.read_text(encoding="utf-8")
    assert HELD in src
    asm.write_text(src.replace(HELD, HELD.replace("Location) ]", "Location), shown(Inserted) ]")),
                   encoding="utf-8")
    return dst


def test_the_action_matches_no_handler(tmp_path):
    from iras.execution.planner import HANDLERS
    from iras.planning.api import context

    eng = context(with_show(tmp_path / "r")).engine
    adds = {str(t.name) for t in eng.ruleset.action("show").add_list}
    assert adds == {"shown"}
    assert not any(set(add) <= adds for add, _dels, _m in HANDLERS)


@pytest.mark.slow
def test_a_new_action_runs_from_the_task_plan(tmp_path):
    from iras.execution.demo import run_demo

    out = run_demo(7, pictures=False, quiet=True, rules=with_show(tmp_path / "r"))
    assert out["success"], out["failure"]
    shows = [a for a in out["actions"] if a.startswith("show(peg")]
    assert len(shows) == 1
    prims = out["primitives"]
    i = prims.index("transfer(Grasp, Location)")
    assert prims[i + 1] == "home" and "transfer_mated(Grasp, FPos, MateTm)" in prims[i:]


@pytest.mark.slow
def test_a_new_action_that_changes_what_is_held_stops_the_run(tmp_path):
    from iras.execution.demo import run_demo

    out = run_demo(7, pictures=False, quiet=True,
                   rules=with_show(tmp_path / "r", "transfer(Grasp, Location), release"))
    assert not out["success"]
    assert "left the gripper holding nothing (it held peg)" in out["failure"]
