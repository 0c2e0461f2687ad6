"""Matched points (ids) beyond the Cartesian law with true 3D data: the joint-space law,
q_dot = -lambda (L cVe eJe)^+ e on the matched rows, and three_d='estimated' (the pose by POSIT
from the matched points alone) equal the servo built on those points alone; too few points is a
status."""

import numpy as np
import pytest
import visualservo as vs

CAMERA = vs.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)
CTO = vs.pose([0.02, -0.01, 0.55], [0.1, -0.15, 0.3])
CDTO = vs.pose([-0.03, 0.02, 0.45], [-0.05, 0.1, -0.1])
ETC = vs.pose([0.0, 0.05, 0.1], [0.0, 0.0, 0.3])


def target(n=12, seed=3):
    rng = np.random.default_rng(seed)
    return np.column_stack(
        [rng.uniform(-0.1, 0.1, n), rng.uniform(-0.08, 0.08, n), rng.uniform(-0.02, 0.02, n)]
    )


@pytest.mark.parametrize("scheme", ["ibvs", "ibvs_depth", "polar"])
@pytest.mark.parametrize("joints", [6, 7])
def test_joint_space_law_of_matched_points_is_that_of_those_points(scheme, joints):
    points_o = target()
    ids = np.array([9, 0, 4, 7, 2, 11])
    eJe = np.random.default_rng(joints).uniform(-1, 1, (6, joints))
    q = np.zeros(joints)
    reference = vs.Servo(scheme, camera=CAMERA, target=points_o[ids], eTc=ETC)
    servo = vs.Servo(scheme, camera=CAMERA, target=points_o, eTc=ETC)
    for s in (reference, servo):
        s.set_desired_pose(CDTO)
    points = vs.transform_points(CTO, points_o[ids])
    pixels, depths = CAMERA.project(points), points[:, 2]
    expected = reference.update((pixels, depths), eJe=eJe, q=q)
    out = servo.update(pixels=pixels, depths=depths, ids=ids, eJe=eJe, q=q)
    assert expected.status == out.status == "ok"
    scale = np.abs(expected.qdot).max()
    np.testing.assert_allclose(out.qdot, expected.qdot, rtol=0, atol=1e-10 * scale)
    np.testing.assert_allclose(out.twist, expected.twist, rtol=0, atol=1e-10 * scale)
    np.testing.assert_allclose(out.twist_e, eJe @ out.qdot, atol=1e-12 * scale)
    assert out.matched_points == 6 and out.rank == expected.rank
    rows = out.weights.reshape(len(points_o), -1)
    assert np.all(rows[ids] == 1.0) and np.all(np.delete(rows, ids, axis=0) == 0.0)
    # The same servo given every point afterwards: the full law again.
    all_points = vs.transform_points(CTO, points_o)
    full = vs.Servo(scheme, camera=CAMERA, target=points_o, eTc=ETC)
    full.set_desired_pose(CDTO)
    measurement = (CAMERA.project(all_points), all_points[:, 2])
    np.testing.assert_allclose(
        servo.update(measurement, eJe=eJe, q=q).qdot,
        full.update(measurement, eJe=eJe, q=q).qdot,
        rtol=0,
        atol=1e-12 * scale,
    )


def test_too_few_matched_points_in_joint_space_is_a_status():
    points_o = target()
    servo = vs.Servo("ibvs", camera=CAMERA, target=points_o)
    servo.set_desired_pose(CDTO)
    points = vs.transform_points(CTO, points_o[[3, 5]])
    eJe = np.eye(6)
    out = servo.update(pixels=CAMERA.project(points), ids=np.array([3, 5]), eJe=eJe)
    assert out.status == "too_few_points" and not out.qdot.any() and not out.twist.any()
    with pytest.raises(ValueError, match="ids"):
        servo.update(pixels=CAMERA.project(points), ids=np.array([3, 3]), eJe=eJe)


@pytest.mark.parametrize("scheme", ["ibvs", "ibvs_depth", "points3d"])
def test_estimated_3d_of_matched_points_is_that_of_those_points(scheme):
    points_o = target(14, seed=8)
    ids = np.array([12, 1, 5, 8, 3, 10, 6])
    reference = vs.Servo(scheme, camera=CAMERA, target=points_o[ids], three_d="estimated")
    servo = vs.Servo(scheme, camera=CAMERA, target=points_o, three_d="estimated")
    for s in (reference, servo):
        s.set_desired_pose(CDTO)
    pixels = CAMERA.project(vs.transform_points(CTO, points_o[ids]))
    expected = reference.update(pixels)
    out = servo.update(pixels=pixels, ids=ids)
    assert expected.status == out.status == "ok" and out.matched_points == 7
    scale = np.abs(expected.twist).max()
    np.testing.assert_allclose(out.twist, expected.twist, rtol=0, atol=1e-10 * scale)
    # A full measurement afterwards is the full estimated servo again.
    full = vs.Servo(scheme, camera=CAMERA, target=points_o, three_d="estimated")
    full.set_desired_pose(CDTO)
    all_pixels = CAMERA.project(vs.transform_points(CTO, points_o))
    np.testing.assert_allclose(
        servo.update(all_pixels).twist, full.update(all_pixels).twist, rtol=0, atol=1e-12
    )


def test_estimated_3d_needs_four_matched_points_and_a_point_scheme():
    points_o = target()
    servo = vs.Servo("ibvs", camera=CAMERA, target=points_o, three_d="estimated")
    servo.set_desired_pose(CDTO)
    ids = np.array([2, 7, 9])
    pixels = CAMERA.project(vs.transform_points(CTO, points_o[ids]))
    out = servo.update(pixels=pixels, ids=ids)
    assert out.status == "too_few_points" and not out.twist.any() and out.matched_points == 3
    with pytest.raises(ValueError, match="ids"):
        servo.update(pixels=pixels, ids=np.array([2, 2, 9]))
    pbvs = vs.Servo("pbvs", camera=CAMERA, target=points_o, three_d="estimated")
    pbvs.set_desired_pose(CDTO)
    with pytest.raises(ValueError, match="ids"):
        pbvs.update(pixels=pixels, ids=ids)
