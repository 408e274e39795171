"""kb/regrasp/<part>.json is checked on load (shape, names, content digest): a file that fails
is never used half-read; G* is recomputed with a warning naming the file."""

import json
import logging
import random

import pytest

from iras.errors import IrasError
from iras.geometry import regrasp_graph as rg

PART = "peg"


@pytest.fixture
def stored(tmp_path, monkeypatch):
    """A copy of the stored G* in a tmp folder, with graph_path pointing at it."""
    path = tmp_path / f"{PART}.json"
    path.write_text(rg._to_json(rg.load_graph(PART)))
    monkeypatch.setattr(rg, "graph_path", lambda part: tmp_path / f"{part}.json")
    monkeypatch.setattr(rg, "_LOADED", {})
    return path




@pytest.mark.parametrize(
    "damage,reason",
    [
        (lambda t: t[: len(t) // 2], "not JSON"),
        (lambda t: "", "not JSON"),
        (lambda t: "garbage", "not JSON"),
        (lambda t: "[" * 50000, "not JSON"),
        (lambda t: "[1, 2]", "expected an object"),
        (lambda t: _j(t, usable=[]), "usable: expected an object"),
        (lambda t: _j(t, usable={"v": "peg_g1"}), "usable.v: expected a list"),
        (lambda t: _j(t, arcs=[["a"]]), "arcs[0]: expected a list of 3"),
        (lambda t: _j(t, arcs=[["nowhere", "nowhere", []]]), "is not a vertex of usable"),
        (lambda t: _j(t, putdown=[0.6]), "putdown: expected a list of 2"),
        (lambda t: _j(t, putdown=[0.6, "x"]), "putdown[1]: expected a finite number"),
        (lambda t: _j(t, part="block"), "part: is 'block'"),
        (lambda t: _j(t, version=99), "version: is 99"),
        (lambda t: _j(t, usable={}, arcs=[]), "content_digest: does not match"),  # emptied
        (lambda t: _j(t, arcs=json.loads(t)["arcs"][1:]), "content_digest: does not match"),
        (lambda t: _j(t, content_digest=None), "content_digest: does not match"),
        (lambda t: json.dumps({k: v for k, v in json.loads(t).items() if k != "arcs"}),
         "arcs: missing key"),
    ],
)
def test_a_damaged_graph_file_is_refused_and_recomputed(stored, caplog, damage, reason):
    good = rg.load_graph(PART)
    rg._LOADED.clear()
    stored.write_text(damage(stored.read_text()))
    with pytest.raises(rg.RegraspFileError) as info:
        rg.read_graph(stored, PART)
    msg = str(info.value)
    assert msg.startswith(f"{stored}: ") and reason in msg and "\n" not in msg
    assert rg.is_stale(PART)
    with caplog.at_level(logging.WARNING, logger="iras.geometry.regrasp_graph"):
        again = rg.load_graph(PART)
    assert again == good and len(again.arcs) > 0          # recomputed, never half-read
    assert str(stored) in caplog.text and "recomputing" in caplog.text


def _j(text, **changes):
    d = json.loads(text)
    d.update(changes)
    return json.dumps(d)


def test_a_whole_current_file_is_used_as_stored(stored, monkeypatch):
    good = rg.read_graph(stored, PART)
    monkeypatch.setattr(rg, "compute_graph", lambda part: pytest.fail("recomputed"))
    assert rg.load_graph(PART) == good and not rg.is_stale(PART)


def test_build_graph_writes_atomically(stored):
    stored.unlink()
    g = rg.build_graph(PART)
    assert rg.read_graph(stored, PART) == g
    assert sorted(p.name for p in stored.parent.iterdir()) == [stored.name]


def test_fuzzed_graph_files_are_either_the_stored_graph_or_refused(stored):
    """Truncations, byte flips and insertions: whatever loads is exactly the stored graph."""
    good = rg.read_graph(stored, PART)
    raw = stored.read_bytes()
    rng = random.Random(3)
    refused = 0
    for _ in range(300):
        b = bytearray(raw)
        op = rng.choice(["cut", "flip", "insert"])
        at = rng.randrange(len(b))
        if op == "cut":
            b = b[:at]
        elif op == "flip":
            b[at] = rng.randrange(256)
        else:
            b[at:at] = rng.choice([b"0", b"]", b"{", b'"', b",", b"\xff", b" "])
        stored.write_bytes(bytes(b))
        try:
            assert rg.read_graph(stored, PART) == good
        except rg.RegraspFileError as exc:
            refused += 1
            assert str(exc).startswith(str(stored)) and isinstance(exc, IrasError)
    assert refused > 200
