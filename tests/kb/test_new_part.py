"""Issue 14 acceptance: parts not in the shipped kb (a thin rod and a slab with one off-centre
hole, written here with neither faces nor stable poses), built by `iras kb build`; the derived
stable classes are the ones the part comes to rest on in the cell, each sampled grasp closes at
its width in the cell, and G* is connected."""

from __future__ import annotations

import shutil

import numpy as np
import pytest

from iras.kb import load_kb

NEW_PARTS = """
[parts.rod]
shape = "cylinder"
radius = 0.0055
length = 0.100
mass = 0.02
friction = 1.0
color = [0.30, 0.70, 0.35, 1.0]
symmetry = "cylinder"

[parts.rod.grasping]
axis_angles_deg = [0.0, 90.0]
heights = [-0.03, 0.0, 0.03]
approaches = ["side+", "side-", "end_top", "end_bottom"]
side_tip_depths = [0.008]
end_tip_depths = [0.02]

[parts.slab]
shape = "box_with_holes"
size = [0.070, 0.050, 0.030]
mass = 0.15
friction = 1.0
color = [0.35, 0.45, 0.85, 1.0]
symmetry = "none"

[[parts.slab.holes]]
name = "bore"
at = [0.014, 0.0]
radius = 0.006
depth = 0.020

[parts.tab]
# all it takes: the primitive, its size, mass, friction, colour and symmetry
shape = "box"
size = [0.050, 0.040, 0.025]
mass = 0.05
friction = 1.0
color = [0.85, 0.30, 0.30, 1.0]
symmetry = "none"

[parts.slab.grasping]
face_pairs = [["f1", "f2"], ["f3", "f4"], ["f5", "f6"]]
offsets = [-0.02, 0.0, 0.02]
tip_depths = [0.02]
approach_angles_deg = [0.0, 90.0, 180.0, 270.0]
"""


def write_kb(tmp_path, extra: str = NEW_PARTS):
    dst = tmp_path / "kb"
    shutil.copytree(load_kb().root, dst, ignore=shutil.ignore_patterns("derived", "regrasp"))
    p = dst / "parts.toml"
    body = p.read_text()
    cut = body.index("[mates.")
    p.write_text(body[:cut] + extra + "\n" + body[cut:])
    return dst


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    from iras.derive.build import build
    root = write_kb(tmp_path_factory.mktemp("newpart"))
    rep = build(root, drops=8, train_vision=False, log=lambda *_: None)
    return root, rep


def test_a_part_without_derived_data_is_refused_until_built(tmp_path):
    from iras.errors import KbError
    root = write_kb(tmp_path)
    with pytest.raises(KbError) as exc:
        load_kb(root)
    msg = str(exc.value)
    assert "parts.toml" in msg and "run 'iras kb build'" in msg and "rod" in msg


def test_derived_classes_come_from_the_hull_and_com(built):
    root, rep = built
    kb = load_kb(root)
    assert kb.part("slab").stable_poses == {f"slab_f{k}": f"f{k}" for k in range(1, 7)}
    # the rod stands on an end only 6.3 deg from toppling: not a class; lying it is
    assert kb.part("rod").stable_poses == {"rod_side": "side"}
    ends = {c["face"]: c for c in rep.built["rod"]["candidates"]}
    assert not ends["top"]["stable"] and "tips over" in ends["top"]["reason"]
    assert ends["top"]["tip_deg"] == pytest.approx(6.3, abs=0.1)


def test_each_predicted_class_is_where_the_part_rests_in_the_cell(built):
    from iras.cell.drop import drop_check
    root, _ = built
    kb = load_kb(root)
    for name in ("slab", "rod"):
        faces = sorted(set(kb.part(name).stable_poses.values()))
        rep = drop_check(kb, name, faces, tilt_deg=8.0, random_drops=10, seed=3)
        for face in faces:
            assert rep.returns(face), (name, face, rep.tilted[face])
        # thrown from anywhere, it ends on a predicted class
        assert set(rep.random) <= set(faces), (name, rep.random)
    # and the ends the derivation refused: released 8 deg off, the rod falls over
    rep = drop_check(kb, "rod", ["top", "bottom"], tilt_deg=8.0)
    assert not rep.returns("top") and not rep.returns("bottom"), rep.tilted


def test_sampled_grasps_close_at_their_width_in_the_cell(built):
    from iras.cell.drop import grasp_close_check
    from iras.geometry.grasps import grasp
    from iras.geometry.regrasp_graph import load_graph, placement_pose
    from iras.kb import use_root
    root, _ = built
    use_root(root)
    try:
        kb = load_kb(root)
        for name in ("slab", "rod"):
            G = load_graph(name)
            trials = []
            for v, names in G.usable.items():          # one grasp per placement vertex
                if names and v.endswith("_r000"):
                    trials += [(v, placement_pose(v, name), grasp(names[0])),
                               (v, placement_pose(v, name), grasp(names[-1]))]
            assert trials
            res = grasp_close_check(kb, name, trials)
            for r in res:
                assert r.measured is not None, r
                assert abs(r.measured - r.expected) < 0.0015, r
    finally:
        use_root(None)


def test_a_part_described_by_size_alone_gets_everything(built):
    root, rep = built
    kb = load_kb(root)
    tab = kb.part("tab")
    assert sorted(tab.faces) == [f"f{k}" for k in range(1, 7)] and tab.faces["f3"].offset == 0.02
    assert sorted(tab.stable_poses.values()) == sorted(tab.faces)
    g = rep.built["tab"]["grasps"]
    assert set(g["by_faces"]) == {"f1/f2", "f3/f4", "f5/f6"} and g["widths"] == [0.025, 0.04, 0.05]
    # 25 mm low, it can be taken from above only: every side approach puts the palm or the
    # forearm into the table, so no grasp is usable in two classes and G* is one component per
    # class (its yaws), as the geometry allows
    from iras.geometry.grasps import grasps
    from iras.geometry.reach import reachable_many
    from iras.geometry.regrasp_graph import load_graph, placement_pose
    from iras.kb import use_root
    use_root(root)
    try:
        T = placement_pose("tab_f3_r000", "tab")
        side = [x for x in grasps("tab") if abs((T[:3, :3] @ x.approach)[2]) < 0.5]
        reasons = [r.reason for r in reachable_many(side, T, reasons=True)]
        assert side and all("table" in r or "grasp pose" in r for r in reasons), reasons
        G = load_graph("tab")
    finally:
        use_root(None)
    from iras.derive.build import components
    comps = components(list(G.usable), [(a, b) for a, b, _ in G.arcs])
    assert sorted({v.rsplit("_r", 1)[0] for v in c} == {c[0].rsplit("_r", 1)[0]}
                  for c in comps) == [True] * 6


def test_the_regrasp_graph_is_connected(built):
    _, rep = built
    for name in ("slab", "rod"):
        g = rep.built[name]["graph"]
        assert g["vertices"] > 1 and g["with_grasps"] == g["vertices"], (name, g)
        assert g["components"] == 1, (name, g)
    gr = rep.built["slab"]["grasps"]
    assert ["f1/f2", "width 70 mm exceeds the gripper's 70 mm opening"] in gr["excluded"]
    assert gr["widths"] == [0.03, 0.05]


def test_check_sees_what_is_stale_and_a_changed_part_is_refused(built, tmp_path):
    from iras.errors import KbError
    from iras.derive.build import check
    root, _ = built
    stale = check(root)
    # built without training: only the exemplars are stale (they know no rod or slab)
    assert len(stale) == 1 and "exemplars.json: stale for rod, slab" in stale[0], stale
    copy = tmp_path / "kb"
    shutil.copytree(root, copy)
    p = copy / "parts.toml"
    p.write_text(p.read_text().replace("size = [0.070, 0.050, 0.030]",
                                       "size = [0.072, 0.050, 0.030]"))
    assert any("derived/slab.json: missing or stale" in s for s in check(copy))
    with pytest.raises(KbError, match="stale: parts.slab changed"):
        load_kb(copy)


def test_silhouettes_and_bodies_see_the_hole(built):
    root, rep = built
    sil = rep.built["slab"]["silhouettes"]
    assert sil["slab_f6"]["holes"] and not sil["slab_f5"]["holes"]   # f5 up on slab_f6
    x, y, r = sil["slab_f6"]["holes"][0]
    assert r == 0.006 and abs(abs(x) - 0.014) < 1e-9 and abs(y) < 1e-9
    urdf = (root / "derived" / "slab.urdf").read_text()
    assert urdf.count("<collision>") == rep.built["slab"]["bodies"]["collision_boxes"] > 6


def test_the_off_centre_hole_moves_the_com_the_margins_see(built):
    _, rep = built
    v_hole = np.pi * 0.006 ** 2 * 0.020
    v = 0.070 * 0.050 * 0.030 - v_hole
    com_x, com_z = -v_hole * 0.014 / v, -v_hole * (0.015 - 0.010) / v
    cand = {c["face"]: c for c in rep.built["slab"]["candidates"]}
    assert cand["f1"]["margin"] == pytest.approx(0.015 - abs(com_z), abs=2e-6)    # z is shorter
    assert cand["f5"]["margin"] == pytest.approx(0.025, abs=2e-6)
    assert cand["f3"]["com_height"] == pytest.approx(0.025, abs=2e-6)
    assert cand["f1"]["com_height"] == pytest.approx(0.035 - com_x, abs=2e-6)    # +x face down
    assert cand["f2"]["com_height"] == pytest.approx(0.035 + com_x, abs=2e-6)


def test_a_declared_class_the_hull_refuses_stops_the_build(tmp_path):
    from iras.derive.build import BuildError, derive_stable
    text = NEW_PARTS.replace('symmetry = "cylinder"\n',
                             'symmetry = "cylinder"\n\n[parts.rod.stable_poses]\n'
                             'rod_lying = "side"\nrod_up = "bottom"\n', 1)
    root = write_kb(tmp_path, text)
    kb0 = load_kb(root, derived=False)
    with pytest.raises(BuildError, match=r"parts.rod.stable_poses.rod_up: face bottom is not "
                                         r"a stable class: tips over at 6.3 deg"):
        derive_stable(kb0, "rod", drops=0)
