"""PUMA 762 FK/IK: every IK solution's FK hits the target; the original q is among them; URDF FK
matches PyBullet."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from iras.geometry.kinematics import Puma762
from iras.geometry.transforms import rot, trans

ROBOT = Puma762()


def _q_strategy():
    return st.tuples(*[st.floats(float(lo), float(hi)) for lo, hi in zip(ROBOT.lower, ROBOT.upper)])


@settings(derandomize=True, max_examples=300, deadline=None)
@given(_q_strategy())
def test_ik_contains_original_and_fk_matches(q):
    q = np.array(q)
    T = ROBOT.fk(q)
    sols = ROBOT.ik(T)
    assert sols, "no IK solution for a pose produced by FK"
    for s in sols:
        Ts = ROBOT.fk(s)
        assert np.abs(Ts[:3, 3] - T[:3, 3]).max() < 1e-9
        assert np.abs(Ts[:3, :3] - T[:3, :3]).max() < 1e-9
        assert ROBOT.within_limits(s)
    if abs(math.sin(q[4])) > 1e-6:  # away from the wrist singularity the branch is isolated
        assert min(np.abs(s - q).max() for s in sols) < 1e-7


def test_ik_many_matches_scalar():
    rng = np.random.default_rng(3)
    Q = rng.uniform(ROBOT.lower, ROBOT.upper, (200, 6))
    T = ROBOT.fk(Q)
    many = ROBOT.ik_many(T)
    for i in range(0, 200, 17):
        one = np.array(ROBOT.ik(T[i]))
        assert np.allclose(one, many[i])


def test_ik_singular_wrist():
    q = np.array([0.3, -1.2, 1.0, 0.4, 0.0, -0.7])
    sols = ROBOT.ik(ROBOT.fk(q))
    assert sols
    for s in sols:
        assert np.abs(ROBOT.fk(s) - ROBOT.fk(q)).max() < 1e-9


@pytest.mark.parametrize("target,ok,reason", [
    (trans(0.8, 0.0, 0.55) @ rot("x", math.pi), True, ""),
    (trans(3.0, 0.0, 0.5), False, "out of reach: wrist centre"),
    (trans(0.0, 0.0, 1.12), False, "out of reach"),
    (trans(0.7, 0.0, 0.8) @ rot("y", -math.pi / 2), False, "beyond joint limits"),
])
def test_solve_reasons(target, ok, reason):
    res = ROBOT.solve(target)
    assert res.ok is ok
    assert reason in res.reason
    if ok:
        assert len(res.solutions) >= 1


def test_fk_flange_and_tool_differ_by_tool_offset():
    q = np.array([0.1, -0.5, 0.7, 0.2, 0.4, 0.3])
    d = np.linalg.inv(ROBOT.fk_flange(q)) @ ROBOT.fk(q)
    assert np.allclose(d, trans(0, 0, ROBOT.flange_to_tool))


def test_urdf_fk_matches_pybullet(tmp_path):
    p = pytest.importorskip("pybullet")
    from iras.geometry.urdf import JOINT_NAMES, base_pose, write_urdf
    path = write_urdf(tmp_path / "puma.urdf")
    c = p.connect(p.DIRECT)
    try:
        pos, quat = base_pose()
        body = p.loadURDF(str(path), pos.tolist(), quat.tolist(), useFixedBase=True,
                          physicsClientId=c)
        info = [p.getJointInfo(body, i, physicsClientId=c) for i in range(p.getNumJoints(body, physicsClientId=c))]
        joints = {j[1].decode(): j[0] for j in info}
        links = {j[12].decode(): j[0] for j in info}
        rng = np.random.default_rng(7)
        worst = 0.0
        for _ in range(60):
            q = rng.uniform(ROBOT.lower, ROBOT.upper)
            for k, name in enumerate(JOINT_NAMES):
                p.resetJointState(body, joints[name], q[k], physicsClientId=c)
            for link, T in (("tool", ROBOT.fk(q)), ("flange", ROBOT.fk_flange(q))):
                s = p.getLinkState(body, links[link], computeForwardKinematics=True,
                                   physicsClientId=c)
                R = np.array(p.getMatrixFromQuaternion(s[5])).reshape(3, 3)
                worst = max(worst, np.abs(np.array(s[4]) - T[:3, 3]).max())
                assert np.abs(R - T[:3, :3]).max() < 1e-5
        assert worst < 1e-6
        # finger joints open symmetrically along the tool y axis
        lo = p.getJointInfo(body, joints["finger_left_joint"], physicsClientId=c)
        assert lo[2] == p.JOINT_PRISMATIC
    finally:
        p.disconnect(c)
