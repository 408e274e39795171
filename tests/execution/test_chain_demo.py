"""Goal chain3 in the cell (slow): a seeded demo puts the peg into the fixtured block and the
lid onto the peg; both mates are scored in (the lid's against the peg's true pose)."""

from __future__ import annotations

import pytest

SEED = 1       # a seed that succeeds (iras demo --goal chain3 --seed 1)


@pytest.mark.slow
def test_a_seeded_chain3_demo_succeeds_with_both_mates_made(tmp_path):
    from iras.execution.demo import run_demo

    rep = run_demo(SEED, tmp_path, quiet=True, pictures=False, goal="chain3")
    assert rep["success"], rep["failure"]
    mates = {m["mate"]: m for m in rep["score"]["mates"]}
    assert set(mates) == {"peg_in_hole", "lid_on_peg"}
    assert all(m["in"] for m in mates.values())
    assert mates["lid_on_peg"]["holder"] == "peg"
    done = [a for a in rep["actions"] if a.startswith("assemble")]
    assert len(done) == 2 and done[-1].startswith("assemble_onto(lid")
