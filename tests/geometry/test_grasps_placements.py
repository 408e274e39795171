"""Grasp sets, transforms, stable placements and the Fig. 6 geometric constraints."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from iras.geometry import transforms as tf
from iras.geometry.constraints import fixture_grasps, mate_grasps, member, same_pose
from iras.geometry.grasps import (
    GraspError,
    canonical_pose,
    excluded_features,
    grasp,
    grasp_classes,
    grasps,
    gripper_geometry,
    world_from_tool,
)
from iras.geometry.placements import (
    holed_box_com,
    in_pose_class,
    placements,
    pose_class,
    stable_classes,
)
from iras.kb import get_kb

# ---- transforms -----------------------------------------------------------------------------
angles = st.floats(-math.pi, math.pi)
coords = st.floats(-2, 2)


@settings(derandomize=True, max_examples=200, deadline=None)
@given(angles, angles, angles, coords, coords, coords)
def test_transform_inverse_and_quaternion_round_trip(r, p, y, x1, x2, x3):
    T = tf.from_rpy(r, p, y, (x1, x2, x3))
    assert tf.is_rigid(T)
    assert np.allclose(tf.inv(T) @ T, np.eye(4), atol=1e-12)
    assert np.allclose(tf.from_quat(tf.to_quat(T), T[:3, 3]), T, atol=1e-12)
    assert np.allclose(tf.from_rpy(*tf.to_rpy(T), p=T[:3, 3]), T, atol=1e-9)
    assert tf.rotation_angle(T, T) < 1e-6


def test_rot_axes_and_vector_agree():
    for ax, v in (("x", [1, 0, 0]), ("y", [0, 1, 0]), ("z", [0, 0, 1])):
        assert np.allclose(tf.rot(ax, 0.7), tf.rot(v, 0.7))
    assert abs(tf.rotation_angle(np.eye(3), tf.rot3("z", 0.3)) - 0.3) < 1e-12
    with pytest.raises(ValueError):
        tf.rot("w", 1.0)


# ---- grasps ---------------------------------------------------------------------------------
def test_block_grasps_exclude_the_wide_pair_with_reason():
    gs = grasps("block")
    assert gs and all(g.faces != ("f1", "f2") for g in gs)
    (pair, reason), = excluded_features("block")
    assert pair == ("f1", "f2") and "80 mm" in reason and "70 mm" in reason
    assert {g.faces for g in gs} == {("f3", "f4"), ("f5", "f6")}
    assert [g.name for g in gs] == [f"block_g{i}" for i in range(1, len(gs) + 1)]


@pytest.mark.parametrize("part", ["block", "peg"])
def test_grasp_frames(part):
    gg = gripper_geometry()
    for g in grasps(part):
        T = g.object_from_tool
        assert tf.is_rigid(T)
        assert g.width <= gg.max_opening
        if part == "block":
            # tool y is the closing axis: along the face pair's normal
            n = np.array(get_kb().part("block").faces[g.faces[0]].normal)
            assert abs(abs(T[:3, 1] @ n) - 1) < 1e-12
            assert abs(T[:3, 2] @ n) < 1e-12
        else:
            assert abs(T[2, 1]) < 1e-12       # the closing axis is across the diameter


def test_pads_do_not_bridge_the_hole():
    block = get_kb().part("block")
    gg = gripper_geometry()
    for g in grasps("block"):
        if "f5" not in g.faces:
            continue
        T = g.object_from_tool
        for x in np.linspace(-gg.finger[0] / 2, gg.finger[0] / 2, 5):
            for z in np.linspace(gg.tip_ahead - gg.finger[2], gg.tip_ahead, 11):
                p = T[:3, 3] + x * T[:3, 0] + z * T[:3, 2]
                assert math.hypot(p[0], p[1]) >= block.hole_radius


def test_grasp_lookup_and_errors():
    assert grasp("peg_g1").part == "peg"
    with pytest.raises(GraspError):
        grasp("peg_g999")
    with pytest.raises(GraspError):
        grasp("anvil_g1")


def test_grasp_classes_respect_symmetry():
    cls = grasp_classes("peg")
    # all side grasps at the same |height| are one physical grasp of a cylinder
    side = [g for g in grasps("peg") if g.kind == "side" and abs(g.contact[2]) > 0.01]
    assert len({cls[g.name] for g in side}) == 1
    # end_top and end_bottom at the same depth are alike (the half turn about x)
    ends = {(g.kind, g.tip_depth): cls[g.name] for g in grasps("peg") if g.kind.startswith("end")}
    assert ends[("end_top", 0.02)] == ends[("end_bottom", 0.02)]
    bcls = grasp_classes("block")
    assert len(set(bcls.values())) < len(grasps("block"))


def test_canonical_pose_of_a_lying_peg_points_x_up():
    P = tf.trans(0.7, 0.1, 0.46) @ tf.rot("y", math.pi / 2) @ tf.rot("z", 1.234)
    C = canonical_pose("peg", P)
    assert np.allclose(C[:3, 2], P[:3, 2]) and np.allclose(C[:3, 3], P[:3, 3])
    assert C[2, 0] > 0.999
    g = grasp("peg_g8")   # axis 90 deg, side+: approach -x
    assert world_from_tool(g, P)[2, 2] < -0.999   # straight down


# ---- placements -----------------------------------------------------------------------------
def test_stable_classes_merged_and_com_inside_support():
    names = {c.name for c in stable_classes("block")}
    assert names == {"block_s1", "block_s3", "block_s5", "block_s6"}
    block = get_kb().part("block")
    com = holed_box_com(block)
    assert com[2] < 0 and abs(com[0]) < 1e-12       # the hole lightens the top
    for c in stable_classes("block"):
        # the face is down and the COM projects inside it with the stated margin
        n = np.array(block.faces[c.face].normal)
        assert np.allclose(c.table_from_object @ n, [0, 0, -1])
        assert c.margin >= 0.005
    peg = {c.name: c for c in stable_classes("peg")}
    assert set(peg) == {"peg_side", "peg_up"} and peg["peg_up"].merged == ("peg_up", "peg_down")


def test_placement_vertices_and_yaw_quantisation():
    vs = placements("block")
    # f5/f6 have a half-turn symmetry about the vertical: 6 yaws; f1 and f3 classes: 12 yaws
    assert len(vs) == 6 + 6 + 12 + 12
    assert len({v.name for v in vs}) == len(vs)
    P = vs[0].world_from_object(0.65, 0.15)
    assert tf.is_rigid(P)
    assert len(placements("peg")) == 6 + 1


@pytest.mark.parametrize("rot,cls,ok", [
    (np.eye(4), "block_s6", True),
    (tf.rot("x", math.pi), "block_s5", True),
    (tf.rot("y", math.pi / 2), "block_s1", True),
    (tf.rot("y", math.pi / 2), "block_s2", True),                 # merged with s1 by C2
    (tf.rot("y", -math.pi / 2) @ tf.rot("x", math.radians(8)), "block_s2", True),
    (tf.rot("x", math.radians(20)), "block_s6", False),           # tilted beyond 10 deg
    (tf.rot("x", -math.pi / 2), "block_s3", True),
    (np.eye(4), "block_s5", False),
])
def test_in_pose_class(rot, cls, ok):
    assert in_pose_class("block", tf.trans(0.7, 0, 0.47) @ rot, cls) is ok


def test_pose_class_of_a_tilted_pose_raises():
    from iras.geometry.placements import PlacementError
    with pytest.raises(PlacementError):
        pose_class("block", tf.rot("x", math.radians(45)))


# ---- constraints ----------------------------------------------------------------------------
def test_same_pose_tolerances():
    P = tf.trans(0.7, 0.1, 0.5)
    assert same_pose(P, P @ tf.trans(0.0004, 0, 0))
    assert not same_pose(P, P @ tf.trans(0.0006, 0, 0))
    assert same_pose(P, P @ tf.rot("z", math.radians(0.4)))
    assert not same_pose(P, P @ tf.rot("z", math.radians(0.6)))
    assert member("block_g1", ["block_g2", "block_g1"]) and not member("block_g3", [])


def test_fixture_and_mate_grasps():
    fg = fixture_grasps("block")
    assert fg
    for n in fg:   # approached from above, fingers on the 60 mm pair (f3/f4)
        g = grasp(n)
        assert g.faces == ("f3", "f4") and g.approach[2] < -0.99
    mg = mate_grasps("peg")
    assert mg
    assert any(grasp(n).kind == "end_top" for n in mg)
    assert not any(grasp(n).kind == "end_bottom" for n in mg)   # would push into the block
