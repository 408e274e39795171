"""`iras cell throw --touching`: parts dropped from near one point often rest touching.

Ground truth (the simulator's closest points) is allowed here: this tests the throw itself.
"""

import json

import numpy as np
import pybullet as pb
import pytest

from iras.cell import Cell
from iras.cell import cli as cell_cli

SEEDS = range(1, 17)
NEAR = 0.005          # m: "touching or within a few millimetres"


def true_gap(cell) -> float:
    b, p = cell.parts["block"], cell.parts["peg"]
    return min(c[8] for c in pb.getClosestPoints(b, p, 1.0, physicsClientId=cell.cid))


@pytest.fixture(scope="module")
def gaps():
    out = {}
    with Cell() as cell:
        for touching in (False, True):
            for s in SEEDS:
                cell.throw(s, touching=touching)
                out[touching, s] = true_gap(cell)
    return out


def test_touching_throws_give_near_parts_for_a_real_fraction_of_seeds(gaps):
    table = [(s, round(1000 * gaps[False, s], 1), round(1000 * gaps[True, s], 1)) for s in SEEDS]
    near = [s for s, _, g in table if g <= 1000 * NEAR]
    near_plain = [s for s, g, _ in table if g <= 1000 * NEAR]
    assert len(near) >= 3, table              # measured: 7 of 16 seeds within 5 mm
    assert len(near) < len(SEEDS), table      # a fraction: the throw decides, not a placement
    assert len(near_plain) <= 1, table        # the ordinary throw keeps them apart
    assert np.median([g for *_, g in table]) < np.median([g for _, g, _ in table])


def test_same_seed_same_touching_throw():
    poses = []
    for _ in range(2):
        with Cell() as cell:
            cell.throw(7, touching=True)
            poses.append([pb.getBasePositionAndOrientation(b, physicsClientId=cell.cid)
                          for _, b in sorted(cell.parts.items())])
    assert poses[0] == poses[1]


def test_touching_throws_are_not_stacked():
    with Cell() as cell:
        for s in SEEDS:
            res = cell.throw(s, touching=True)
            assert res.touching
            b, p = cell.parts["block"], cell.parts["peg"]
            assert all(abs(c[7][2]) <= 0.7 for c in pb.getContactPoints(
                b, p, physicsClientId=cell.cid)), (s, res.rejected)


def test_cli_throw_touching(capsys):
    assert cell_cli.main(["throw", "--seed", "2", "--touching", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert sorted(r["part"] for r in rows) == ["block", "peg"]
    assert cell_cli.main(["throw", "--seed", "2", "--touching"]) == 0
    assert "dropped near one point" in capsys.readouterr().out


@pytest.mark.parametrize("argv", [
    ["throw", "--seed", "-1", "--touching"],
    ["throw", "--seed", "x", "--touching"],
    ["throw", "--touching=yes", "--seed", "2"],
])
def test_cli_throw_touching_bad_input(argv, capsys):
    assert cell_cli.main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err and err[-1].startswith("iras cell throw: error:"), err
    assert "Traceback" not in "\n".join(err)
