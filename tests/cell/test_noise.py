"""Sensor errors (iras.cell.noise, kb/sensing.toml): deterministic per seed, of the stated size,
absent at the ideal level; bad levels and bad files refused with one located line."""

from __future__ import annotations

import dataclasses
import math
import re

import numpy as np
import pybullet as pb
import pytest

from iras.cell import Cell, noise, sensors
from iras.errors import KbError
from iras.kb import sensing


@pytest.fixture(scope="module")
def cell():
    c = Cell()
    c.throw(3)
    yield c
    c.close()


def _raw_overhead(cell) -> np.ndarray:
    """The overhead image as the cell rendered it before sensor errors existed."""
    spec = sensors.camera_spec(cell, "overhead")
    return sensors._rgb(sensors.render(cell, spec, spec.world_from_camera,
                                       pb.ER_NO_SEGMENTATION_MASK))


def _readings(cell, level: str, seed: int) -> tuple:
    noise.install(cell, sensing.level(level), seed)
    try:
        return (sensors.overhead_image(cell), sensors.gripper_image(cell),
                sensors.camera_spec(cell, "gripper").world_from_camera,
                sensors.wrist_wrench(cell), sensors.gripper_width(cell))
    finally:
        noise.install(cell, sensing.level("ideal"), 0)


def _same(a: tuple, b: tuple) -> bool:
    return all(np.array_equal(np.asarray(x), np.asarray(y)) for x, y in zip(a, b))


def test_realistic_is_default_and_ideal_installs_nothing(cell):
    assert sensing.default_name() == "realistic"
    assert sensing.level().name == "realistic" and sensing.level("ideal").ideal
    assert not sensing.level("realistic").ideal and not sensing.level("moderate").ideal
    assert noise.install(cell, sensing.level("ideal"), 5) is None and noise.of(cell) is None


def test_ideal_readings_are_the_raw_ones(cell):
    ov, _, wfc, wrench, width = _readings(cell, "ideal", 11)
    assert np.array_equal(ov, _raw_overhead(cell))
    r = cell.robot
    assert np.array_equal(wrench, np.array(pb.getJointState(r.body, r.ft_joint,
                                                            physicsClientId=cell.cid)[2]))
    assert width == float(sum(pb.getJointState(r.body, f, physicsClientId=cell.cid)[0]
                              for f in r.fingers))
    from iras.cell.motion import arm_q
    assert np.array_equal(wfc, cell.kin.fk(arm_q(cell)) @ sensors.tool_from_camera(cell))


@pytest.mark.parametrize("level", ["realistic", "moderate"])
def test_same_seed_same_noise_other_seed_other(cell, level):
    a, b, c = _readings(cell, level, 4), _readings(cell, level, 4), _readings(cell, level, 5)
    assert _same(a, b)
    for x, y in zip(a[:4], c[:4]):
        assert not np.array_equal(np.asarray(x), np.asarray(y))
    assert not _same(a, _readings(cell, "ideal", 4))


def _only(**figures) -> sensing.SensingLevel:
    return dataclasses.replace(sensing.level("ideal"), name="test", **figures)


def test_pixel_noise_has_its_sigma():
    n = noise.SensorNoise(_only(pixel_sigma=5.0), 1)
    flat = np.full((200, 300, 3), 100, np.uint8)
    out = n.image(flat, np.eye(3)).astype(float)
    assert abs(out.std() - 5.0) < 0.2 and abs(out.mean() - 100.0) < 0.2


def test_lens_moves_a_point_as_the_radial_model_says():
    k1, k2 = -0.08, 0.02
    K = np.array([[500.0, 0, 320], [0, 500.0, 239], [0, 0, 1]])
    img = np.zeros((480, 640, 3), np.uint8)
    u, v = 560, 420                       # an ideal-lens image of a bright dot
    img[v - 3:v + 4, u - 3:u + 4] = 255
    out = noise.distort(img, K, k1, k2)[:, :, 0]
    rows, cols = np.nonzero(out > 127)
    x, y = (u - 320) / 500.0, (v - 239) / 500.0
    g = 1 + k1 * (x * x + y * y) + k2 * (x * x + y * y) ** 2
    assert abs(cols.mean() - (320 + 500 * x * g)) < 0.5
    assert abs(rows.mean() - (239 + 500 * y * g)) < 0.5
    assert abs(cols.mean() - u) > 5       # it did move (6.3 px here)


def test_width_is_quantised_and_encoders_and_wrench_have_their_sigma():
    n = noise.SensorNoise(_only(width_step_mm=0.5, encoder_deg=0.01, force_n=2.0,
                                torque_nm=0.1), 3)
    assert n.width(0.03126) == pytest.approx(0.0315) and n.width(0.0301) == pytest.approx(0.030)
    q = np.zeros(6)
    dq = np.array([n.encoders(q) for _ in range(2000)])
    assert abs(np.degrees(dq.std()) - 0.01) < 0.001
    w = np.array([n.wrench(np.zeros(6)) for _ in range(2000)])
    assert abs(w[:, :3].std() - 2.0) < 0.1 and abs(w[:, 3:].std() - 0.1) < 0.005


def test_camera_pose_error_per_run_and_none_while_calibrating():
    lv = sensing.level("moderate")
    a, b = noise.SensorNoise(lv, 2), noise.SensorNoise(lv, 2)
    assert np.array_equal(a.camera_from_actual["overhead"], b.camera_from_actual["overhead"])
    off = np.linalg.norm(a.camera_from_actual["gripper"][:3, 3]) * 1000
    assert 0 < off < 6 * lv.camera_mm
    cal = a.calibrating()
    assert all(np.array_equal(T, np.eye(4)) for T in cal.camera_from_actual.values())
    assert cal.light_gain == a.light_gain


def _file(default: str = "a", drop: str = "", **figures) -> str:
    vals = {f: "0.0" for f in sensing.FIGURES if f != drop}
    vals.update({k: str(v) for k, v in figures.items()})
    return f"default = '{default}'\n[levels.a]\n" + "".join(f"{k} = {v}\n" for k, v in vals.items())


BAD_FILES = [
    (_file(default="nope"), "default: is 'nope', not a level"),
    (_file(pixel_sigma=-1.0), "levels.a.pixel_sigma: expected >= 0"),
    (_file(pixel_sigma="'x'"), "levels.a.pixel_sigma: expected a finite number"),
    (_file(pixel_sigma="nan"), "levels.a.pixel_sigma: expected a finite number"),
    (_file(focus=1.0), "levels.a.focus: unknown figure"),
    (_file(drop="k2"), "levels.a.k2: missing key"),
    ("default = 'a'\nlevels = 3\n", "levels: expected tables"),
    ("default = 'a'\n[levels.a\n", "TOML syntax"),
]


@pytest.mark.parametrize("text, message", BAD_FILES)
def test_bad_sensing_file_is_one_located_error(tmp_path, text, message):
    (tmp_path / "sensing.toml").write_text(text)
    with pytest.raises(KbError) as exc:
        sensing.level(None, tmp_path)
    first = str(exc.value).splitlines()[0]      # then the source line and a caret
    assert message in first
    assert re.search(r"sensing\.toml:\d+:(\d+:)? error: ", first), first


def test_good_sensing_file(tmp_path):
    (tmp_path / "sensing.toml").write_text(_file(k1=-0.1))
    lv = sensing.level(None, tmp_path)
    assert lv.name == "a" and lv.k1 == -0.1 and not lv.ideal and lv.lens_distorted


def test_unknown_level_name():
    with pytest.raises(KbError, match="unknown sensing level 'bogus'"):
        sensing.level("bogus")


@pytest.mark.parametrize("prog", ["demo", "batch", "cell"])
def test_bad_level_on_the_cli_is_one_line_rc_2(prog, capsys):
    from iras.cell import cli as cell_cli
    from iras.execution import batch, demo
    main = {"demo": demo.main, "batch": batch.main, "cell": cell_cli.main}[prog]
    argv = (["throw", "--seed", "1"] if prog == "cell" else []) + ["--sensing", "bogus"]
    try:
        rc = main(argv)
    except SystemExit as exc:
        rc = exc.code
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2
    assert "unknown sensing level 'bogus' (known: ideal, realistic, moderate, noisy)" in err[-1]
    assert not any("Traceback" in line for line in err)


def test_light_turned_and_gain_drawn_once_a_run():
    lv = sensing.level("realistic")
    n = noise.SensorNoise(lv, 9)
    d = n.light_direction([0.3, 0.2, 1.0])
    turn = math.degrees(math.acos(np.dot(d, [0.3, 0.2, 1.0]) / (np.linalg.norm(d) ** 2)))
    assert 0 < turn < 6 * lv.light_deg * math.sqrt(3)
    assert n.light_gain == noise.SensorNoise(lv, 9).light_gain != 1.0
