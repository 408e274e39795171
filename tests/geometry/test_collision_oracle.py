"""The gripper's collision boxes (collision.py) agree with the generated URDF in PyBullet: for
random tool poses near the table the two say the same about palm/finger contact with the table
(away from a +-2 mm band where either could be right)."""

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from iras.geometry import collision as col
from iras.geometry.reach import robot
from iras.kb import get_kb


def test_gripper_boxes_match_pybullet(tmp_path):
    p = pytest.importorskip("pybullet")
    from iras.geometry.urdf import FINGER_JOINTS, JOINT_NAMES, base_pose, write_urdf
    kb = get_kb()
    r = robot()
    c = p.connect(p.DIRECT)
    try:
        pos, quat = base_pose()
        body = p.loadURDF(str(write_urdf(tmp_path / "arm.urdf")), pos.tolist(), quat.tolist(),
                          useFixedBase=True, physicsClientId=c)
        info = [p.getJointInfo(body, i, physicsClientId=c)
                for i in range(p.getNumJoints(body, physicsClientId=c))]
        joints = {j[1].decode(): j[0] for j in info}
        links = {j[12].decode(): j[0] for j in info}
        t = kb.table
        half = [(t.x_range[1] - t.x_range[0]) / 2, (t.y_range[1] - t.y_range[0]) / 2,
                t.thickness / 2]
        shape = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=c)
        table = p.createMultiBody(0, shape, basePosition=[sum(t.x_range) / 2, sum(t.y_range) / 2,
                                                          t.height - t.thickness / 2],
                                  physicsClientId=c)
        scene = col.base_scene(with_fixtures=False)
        rng = np.random.default_rng(11)
        agree = checked = 0
        for _ in range(400):
            R = Rotation.from_euler("xyz", [math.pi + rng.uniform(-1.2, 1.2),
                                            rng.uniform(-1.2, 1.2), rng.uniform(-3, 3)])
            T = np.eye(4)
            T[:3, :3] = R.as_matrix()
            T[:3, 3] = [rng.uniform(0.6, 0.9), rng.uniform(-0.3, 0.3), rng.uniform(0.44, 0.56)]
            sols = r.ik(T)
            if not sols:
                continue
            opening = rng.uniform(0.01, 0.07)
            for k, name in enumerate(JOINT_NAMES):
                p.resetJointState(body, joints[name], sols[0][k], physicsClientId=c)
            for name in FINGER_JOINTS:
                p.resetJointState(body, joints[name], opening / 2, physicsClientId=c)
            d_pb = min((pt[8] for ln in ("palm", "finger_left", "finger_right")
                        for pt in p.getClosestPoints(body, table, 0.05, linkIndexA=links[ln],
                                                     physicsClientId=c)), default=1.0)
            if abs(d_pb) < 0.002:
                continue
            mine = scene.hit(col.gripper_shapes(r.fk(sols[0]), opening), tol=0.0) is not None
            checked += 1
            agree += mine == (d_pb < 0)
        assert checked > 100
        assert agree == checked
    finally:
        p.disconnect(c)
