"""The DoF mask (ViSP's setCameraDoF) in joint space: qdot = -lambda (L S S^t cVe eJe)^+ e,
checked against a numpy computation written from the formulas (L of eq. 2 in pixels, cVe
from eTc), for a 6-joint arm and a redundant 7-joint one."""

import numpy as np
import pytest
import visualservo as vs

CAMERA = vs.Camera(800.0, 780.0, 320.0, 240.0, width=640, height=480)
TARGET = np.array([[-0.05, -0.05, 0.0], [0.05, -0.05, 0.0], [0.05, 0.05, 0.0], [-0.05, 0.05, 0.0]])
cTo = vs.pose([0.03, -0.02, 0.7], [0.1, -0.15, 0.3])
cdTo = vs.pose([0.0, 0.0, 0.5], [0.0, 0.0, 0.0])
eTc = vs.pose([0.02, -0.01, 0.1], [0.0, 0.3, 1.2])


def _skew(t):
    return np.array([[0.0, -t[2], t[1]], [t[2], 0.0, -t[0]], [-t[1], t[0], 0.0]])


def _expected(mask, eJe, gain):
    """qdot, e and L from the formulas, independently of the library."""
    p, pd = vs.transform_points(cTo, TARGET), vs.transform_points(cdTo, TARGET)
    x, y, Z = p[:, 0] / p[:, 2], p[:, 1] / p[:, 2], p[:, 2]
    fx, fy = CAMERA.fx, CAMERA.fy
    s = np.c_[fx * x + CAMERA.cx, fy * y + CAMERA.cy].ravel()
    sd = np.c_[fx * pd[:, 0] / pd[:, 2] + CAMERA.cx, fy * pd[:, 1] / pd[:, 2] + CAMERA.cy].ravel()
    L = np.zeros((8, 6))
    L[0::2] = fx * np.c_[-1 / Z, 0 * Z, x / Z, x * y, -(1 + x * x), y]
    L[1::2] = fy * np.c_[0 * Z, -1 / Z, y / Z, 1 + y * y, -x * y, -x]
    cTe = np.linalg.inv(eTc)
    R, t = cTe[:3, :3], cTe[:3, 3]
    cVe = np.block([[R, _skew(t) @ R], [np.zeros((3, 3)), R]])
    S = np.diag(np.asarray(mask, float))
    J = L @ S @ cVe @ eJe
    e = s - sd
    qdot = -gain * np.linalg.pinv(J) @ e
    return qdot, cVe @ eJe @ qdot, e


@pytest.mark.parametrize("joints", [6, 7])
@pytest.mark.parametrize("mask", [[1, 1, 0, 1, 1, 1], [1, 1, 1, 0, 0, 1], [1, 1, 1, 1, 1, 1]])
def test_the_masked_joint_law_is_the_numpy_one(mask, joints):
    rng = np.random.default_rng(joints)
    eJe = vs.Pa10Arm([0.1, -0.3, 1.4, 0.2, 0.6, -0.2]).jacobian()
    if joints == 7:
        eJe = np.c_[eJe, rng.normal(size=6)]
    servo = vs.Servo("ibvs", camera=CAMERA, target=TARGET, eTc=eTc, gain=0.7, dof=mask)
    servo.set_desired_pose(cdTo)
    p = vs.transform_points(cTo, TARGET)
    out = servo.update((CAMERA.project(p), p[:, 2]), eJe=eJe)
    qdot, twist, e = _expected(mask, eJe, 0.7)
    assert out.status == "ok" and out.rank == min(sum(mask), joints)
    np.testing.assert_allclose(out.error, e, rtol=0, atol=1e-9)
    np.testing.assert_allclose(out.qdot, qdot, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(out.twist, twist, rtol=1e-9, atol=1e-12)


def test_the_uncontrolled_dof_leave_the_task_and_the_cartesian_law_is_unchanged():
    mask = [1, 1, 0, 1, 1, 1]
    servo = vs.Servo("ibvs", camera=CAMERA, target=TARGET, dof=mask)
    servo.set_desired_pose(cdTo)
    p = vs.transform_points(cTo, TARGET)
    measurement = (CAMERA.project(p), p[:, 2])
    cartesian = servo.update(measurement).twist.copy()
    assert cartesian[2] == 0.0
    # Joint space with eJe = identity and eTc = identity: cVe eJe = I, so J = L S and the
    # least-norm qdot = -lambda (L S)^+ e has no component on the masked DoF: the Cartesian twist.
    joint = servo.update(measurement, eJe=np.eye(6))
    np.testing.assert_allclose(joint.qdot, cartesian, rtol=1e-9, atol=1e-12)
    servo.clear_joint_state()
    np.testing.assert_array_equal(servo.update(measurement).twist, cartesian)
