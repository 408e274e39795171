"""kb/vision files (calibration, exemplars) are checked on load: shape, types and the content
digest they store; a file that fails is refused whole with one line naming it."""

import json
import random
import shutil

import numpy as np
import pytest

from iras.errors import IrasError
from iras.kb.files import content_digest
from iras.vision import calibration, train
from iras.vision.calibration import CalibrationError


@pytest.fixture
def files(tmp_path):
    for name in ("calibration.json", "exemplars.json"):
        shutil.copy(calibration.default_path().parent / name, tmp_path / name)
    return tmp_path


def _cal_with(text, edit):
    """Apply `edit` to the cameras of a calibration file, digest recomputed (a valid digest,
    so the shape check is what must refuse it)."""
    d = json.loads(text)
    edit(d["cameras"])
    d["content_digest"] = content_digest(d["cameras"])
    return json.dumps(d)


def _ex_with(text, edit):
    d = json.loads(text)
    edit(d)
    d.pop("content_digest")
    return json.dumps({"content_digest": content_digest(d), **d})


def _drop(d, key):
    del d[key]


CAL_ROWS = [
    (lambda t: t[: len(t) // 3], "not JSON"),
    (lambda t: "", "not JSON"),
    (lambda t: "\udcff", "not UTF-8"),
    (lambda t: "{" * 40000, "not JSON"),
    (lambda t: json.dumps(json.loads(t)["cameras"]), "format: missing key"),  # the old layout
    (lambda t: _cal_with(t, lambda c: _drop(c["overhead"], "frame")),
     "cameras.overhead.frame: missing key"),
    (lambda t: _cal_with(t, lambda c: c["overhead"].update(frame="table")),
     "cameras.overhead.frame: expected 'world' or 'camera'"),
    (lambda t: _cal_with(t, lambda c: c["overhead"]["planes"][0].pop()),
     "cameras.overhead.planes[0]: expected a list of 4"),
    (lambda t: _cal_with(t, lambda c: c["gripper"]["maps"][1]["coef"].pop()),
     "cameras.gripper.maps[1].coef: expected a list of 10"),
    (lambda t: _cal_with(t, lambda c: c["gripper"]["maps"][0].update(degree="3")),
     "cameras.gripper.maps[0].degree: expected an integer"),
    (lambda t: _cal_with(t, lambda c: c["gripper"].update(size=[640])),
     "cameras.gripper.size: expected a list of 2"),
    (lambda t: _cal_with(t, lambda c: c["gripper"].update(self_mask=[[[1, 2], [3, 4]]])),
     "self_mask[0]: expected a polygon"),
    (lambda t: _cal_with(t, lambda c: c["gripper"].update(camera="overhead")),
     "cameras.gripper.camera: is 'overhead'"),
    (lambda t: _cal_with(t, lambda c: c.update(gripper=[])), "cameras.gripper: expected an object"),
    (lambda t: t.replace('"world"', '"camera"', 1), "content_digest: does not match"),
]


@pytest.mark.parametrize("damage,reason", CAL_ROWS)
def test_a_damaged_calibration_is_refused_with_its_path(files, kb, damage, reason):
    path = files / "calibration.json"
    path.write_text(damage(path.read_text()), errors="surrogateescape")
    with pytest.raises(CalibrationError) as info:
        calibration.load(kb, path)
    msg = str(info.value)
    assert msg.startswith(f"{path}: ") and reason in msg and "\n" not in msg


EX_ROWS = [
    (lambda t: t[:100], "not JSON"),
    (lambda t: "null", "expected an object"),
    (lambda t: json.dumps({k: v for k, v in json.loads(t).items() if k != "content_digest"}),
     "content_digest: missing key"),
    (lambda t: t.replace('"spread": ', '"spread": 1', 1), "content_digest: does not match"),
    (lambda t: _ex_with(t, lambda d: d.update(scales=[1.0, 2.0])), "scales: expected a list of 6"),
    (lambda t: _ex_with(t, lambda d: d["scales"].__setitem__(0, 0.0)), "expected positive"),
    (lambda t: _ex_with(t, lambda d: d["classes"].update(block_s9=d["classes"]["block_s1"])),
     "classes.block_s9: not a stable pose class"),
    (lambda t: _ex_with(t, lambda d: d["classes"]["peg_up"].update(mean=["a"] * 6)),
     "classes.peg_up.mean[0]: expected a finite number"),
    (lambda t: _ex_with(t, lambda d: _drop(d["classes"]["peg_up"], "spread")),
     "classes.peg_up.spread: missing key"),
    (lambda t: _ex_with(t, lambda d: d["classes"]["peg_up"].update(overhead={"area": 1})),
     "classes.peg_up.overhead.area: expected a list of 2"),
]


@pytest.mark.parametrize("damage,reason", EX_ROWS)
def test_damaged_exemplars_are_refused_with_their_path(files, kb, damage, reason):
    path = files / "exemplars.json"
    path.write_text(damage(path.read_text()))
    with pytest.raises(CalibrationError) as info:
        train.load(kb, path)
    msg = str(info.value)
    assert msg.startswith(f"{path}: ") and reason in msg and "\n" not in msg


def test_the_committed_files_load_and_round_trip(files, kb, tmp_path):
    cals = calibration.load(kb, files / "calibration.json")
    again = calibration.load(kb, calibration.save(cals, tmp_path / "out" / "cal.json"))
    assert {n: c.to_json() for n, c in again.items()} == {n: c.to_json() for n, c in cals.items()}
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["cal.json"]   # no temp left
    ex = train.load(kb, files / "exemplars.json")
    assert set(ex.means) == {c for p in kb.parts.values() for c in p.stable_poses}


@pytest.mark.parametrize("name", ["calibration.json", "exemplars.json"])
def test_fuzzed_vision_files_are_either_whole_or_refused(files, kb, name):
    path = files / name
    loader = calibration.load if name == "calibration.json" else train.load

    def summary(x):
        if name == "calibration.json":
            return {n: c.to_json() for n, c in x.items()}
        return {c: m.tolist() for c, m in x.means.items()}, np.asarray(x.scales).tolist()

    good = summary(loader(kb, path))
    raw = path.read_bytes()
    rng = random.Random(5)
    refused = 0
    for _ in range(150):
        b = bytearray(raw)
        at = rng.randrange(len(b))
        op = rng.choice(["cut", "flip", "insert"])
        if op == "cut":
            b = b[:at]
        elif op == "flip":
            b[at] = rng.randrange(256)
        else:
            b[at:at] = rng.choice([b"1", b"]", b"{", b'"', b",", b"\xff", b"-"])
        path.write_bytes(bytes(b))
        try:
            assert summary(loader(kb, path)) == good
        except CalibrationError as exc:
            refused += 1
            assert str(exc).startswith(str(path)) and isinstance(exc, IrasError)
    assert refused > 100
