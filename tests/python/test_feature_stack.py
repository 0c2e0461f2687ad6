"""Servo built from a stack of features: stacking, selections, DoF masks, a user's Python
feature, the options of a named scheme, and bad input naming the feature."""

import numpy as np
import pytest
import visualservo as vs

CAMERA = vs.Camera(800.0, 800.0, 320.0, 240.0, width=640, height=480)
TARGET = np.array([[-0.05, -0.05, 0.0], [0.05, -0.05, 0.0], [0.05, 0.05, 0.0], [-0.05, 0.05, 0.0]])
cTo0 = vs.pose([0.03, -0.02, 0.7], [0.1, -0.15, 0.3])
cdTo = vs.pose([0.0, 0.0, 0.5], [0.0, 0.0, 0.0])


def measure(cTo, target=TARGET):
    p = vs.transform_points(cTo, target)
    return CAMERA.project(p), p[:, 2].copy()


class PyCentroidDepth:
    """ln Z_g of the centroid of the back-projected points, written independently of the
    library: L = (0, 0, -1, -Y_g, X_g, 0) / Z_g."""

    name = "py_centroid_depth"

    def update(self, measurement):
        uv, Z = measurement["pixels"], measurement["depths"]
        x = (uv[:, 0] - CAMERA.cx) / CAMERA.fx
        y = (uv[:, 1] - CAMERA.cy) / CAMERA.fy
        X, Y = (x * Z).mean(), (y * Z).mean()
        Zg = Z.mean()
        return np.array([np.log(Zg)]), np.array([[0.0, 0.0, -1.0, -Y, X, 0.0]]) / Zg


def run(servo, cTo, steps=400, dt=0.04):
    wTc = vs.inverse(cTo)
    for _ in range(steps):
        out = servo.update(measure(vs.inverse(wTc)))
        assert out.status == "ok"
        wTc = vs.compose(wTc, vs.exp_twist(out.twist, dt))
    return vs.inverse(wTc)


def test_image_points_a_line_and_the_centroid_depth_converge():
    servo = vs.Servo(
        [
            vs.image_point_task_feature(),
            vs.target_line_task_feature(0, 1),
            vs.centroid_depth_task_feature(),
        ],
        camera=CAMERA,
        target=TARGET,
        gain=0.8,
    )
    servo.set_desired_pose(cdTo)
    assert servo.feature_dimension == 8 + 2 + 1
    assert servo.feature_names == ["image_points", "line(0, 1)", "centroid_depth"]
    first = servo.update(measure(cTo0)).error_norm
    cTo = run(servo, cTo0)
    assert np.linalg.norm(cTo[:3, 3] - cdTo[:3, 3]) < 1e-5
    assert np.linalg.norm(cTo[:3, :3] - cdTo[:3, :3]) < 1e-5
    # Near the goal e decays as exp(-lambda t): 16 s at 0.8 1/s is a factor of 2.8e-6.
    assert servo.output.error_norm < 1e-5 * first


def test_a_python_feature_equal_to_a_built_in_one_gives_the_same_twist():
    built_in = vs.Servo(
        [vs.image_point_task_feature(), vs.centroid_depth_task_feature()], camera=CAMERA
    )
    python = vs.Servo([vs.image_point_task_feature(), PyCentroidDepth()], camera=CAMERA)
    for s in (built_in, python):
        s.set_desired_measurement(measure(cdTo))
    assert python.feature_names == ["image_points", "py_centroid_depth"]
    for cTo in (cTo0, vs.pose([0.05, 0.0, 0.6], [0.2, 0.1, -0.3])):
        a, b = built_in.update(measure(cTo)), python.update(measure(cTo))
        np.testing.assert_allclose(b.twist, a.twist, rtol=0, atol=1e-12)
        np.testing.assert_allclose(b.interaction_matrix, a.interaction_matrix, atol=1e-12)


def test_a_stack_of_one_scheme_member_is_the_named_scheme():
    named = vs.Servo("ibvs", camera=CAMERA, target=TARGET, max_linear_speed=0.05)
    stack = vs.Servo(
        [vs.image_point_task_feature()], camera=CAMERA, target=TARGET, max_linear_speed=0.05
    )
    family = vs.Servo(
        [vs.ImagePointFeatures(CAMERA)], camera=CAMERA, target=TARGET, max_linear_speed=0.05
    )
    for s in (named, stack, family):
        s.set_desired_pose(cdTo)
    m = measure(cTo0)
    expected = named.update(m).twist
    assert np.array_equal(stack.update(m).twist, expected)
    assert np.array_equal(family.update(m).twist, expected)
    assert stack.scheme is None and named.scheme == "ibvs"
    assert "features='image_points'" in repr(stack)


def test_a_selection_keeps_its_rows_and_a_dof_mask_zeroes_the_other_dof():
    full = vs.Servo([vs.image_point_task_feature()], camera=CAMERA)
    part = vs.Servo([vs.centroid_depth_task_feature()], camera=CAMERA)
    part.add_feature(vs.image_point_task_feature(), select=[0, 1, 4, 5, 6, 7])
    for s in (full, part):
        s.set_desired_measurement(measure(cdTo))
    m = measure(cTo0)
    L_full = full.update(m).interaction_matrix
    out = part.update(m)
    np.testing.assert_array_equal(out.interaction_matrix[1:], L_full[[0, 1, 4, 5, 6, 7]])

    dof = (True, True, True, False, False, True)
    masked = vs.Servo([vs.image_point_task_feature()], camera=CAMERA, dof=dof, gain=0.5)
    masked.set_desired_measurement(measure(cdTo))
    out = masked.update(m)
    assert masked.controlled_dof == dof
    assert out.twist[3] == 0.0 and out.twist[4] == 0.0
    L, e = out.interaction_matrix, out.error
    cols = np.array(dof)
    expected = np.zeros(6)
    expected[cols] = -0.5 * np.linalg.pinv(L[:, cols]) @ e
    np.testing.assert_allclose(out.twist, expected, atol=1e-12)


def test_a_stack_runs_joint_space_estimation_and_the_statuses_of_a_named_scheme():
    stack = vs.Servo(
        [vs.image_point_task_feature(), vs.centroid_depth_task_feature()], camera=CAMERA
    )
    stack.set_desired_measurement(measure(cdTo))
    m = measure(cTo0)
    cartesian = stack.update(m).twist.copy()
    out = stack.update(m, eJe=np.eye(6))  # joint space with eJe = I: the same camera twist
    np.testing.assert_allclose(out.qdot, cartesian, atol=1e-12)
    np.testing.assert_allclose(out.twist, cartesian, atol=1e-12)

    estimated = vs.Servo(
        [vs.image_point_task_feature(), vs.centroid_depth_task_feature()],
        camera=CAMERA,
        target=TARGET,
        three_d="estimated",
        refine_pose=True,
    )
    estimated.set_desired_measurement(measure(cdTo)[0])
    out = estimated.update(m[0])
    assert out.status == "ok"
    np.testing.assert_allclose(out.twist, cartesian, atol=1e-6)

    depth_only = vs.Servo([vs.centroid_depth_task_feature()], camera=CAMERA)
    depth_only.set_desired_measurement(measure(cdTo))
    out = depth_only.update(m)
    assert out.status == "singular" and not out.twist.any()  # one row: rank 1 < 6


class BadShape(PyCentroidDepth):
    name = "bad_shape"

    def update(self, measurement):
        s, L = super().update(measurement)
        return s, L[:, :5]


class NaNValue(PyCentroidDepth):
    name = "nan_value"

    def update(self, measurement):
        s, L = super().update(measurement)
        return s * np.nan, L


@pytest.mark.parametrize(
    ("feature", "match"),
    [
        (BadShape(), r"feature 'bad_shape': L: must be 1 x 6, got 1 x 5"),
        (NaNValue(), r"feature 'nan_value'"),
    ],
)
def test_a_python_feature_with_a_wrong_l_or_nan_is_refused_naming_it(feature, match):
    servo = vs.Servo([vs.image_point_task_feature(), feature], camera=CAMERA)
    if isinstance(feature, NaNValue):
        with pytest.raises(ValueError, match=match):
            servo.set_desired_measurement(measure(cdTo))
        feature.desired = np.array([np.log(0.5)])
        servo = vs.Servo([vs.image_point_task_feature(), feature], camera=CAMERA)
    servo.set_desired_measurement(measure(cdTo))
    with pytest.raises(ValueError, match=match):
        servo.update(measure(cTo0))


def test_bad_stacks_are_refused_naming_the_feature_and_argument():
    with pytest.raises(ValueError, match="features: a task needs at least one feature"):
        vs.Servo([], camera=CAMERA)
    other = vs.Camera(600.0, 600.0, 320.0, 240.0, width=640, height=480)
    with pytest.raises(ValueError, match=r"features\[1\] \(image_points\): its camera differs"):
        vs.Servo([vs.centroid_depth_task_feature(), vs.ImagePointFeatures(other)], camera=CAMERA)
    servo = vs.Servo([vs.centroid_depth_task_feature()], camera=CAMERA)
    with pytest.raises(ValueError, match="select of 'image_points'.*leaves no component"):
        servo.add_feature(vs.image_point_task_feature(), select=[False] * 8)
    servo.add_feature(vs.image_point_task_feature(), desired=[0.1, 0.2])
    with pytest.raises(ValueError, match="desired: of feature 'image_points': must have 8"):
        servo.set_desired_measurement(measure(cdTo))
    servo = vs.Servo([vs.image_point_task_feature()], camera=CAMERA)
    servo.add_feature(vs.centroid_depth_task_feature(), select=[3])
    with pytest.raises(ValueError, match="select: of feature 'centroid_depth': component 3"):
        servo.set_desired_measurement(measure(cdTo))
    with pytest.raises(ValueError, match="dof: the task must control at least one camera DoF"):
        vs.Servo([vs.image_point_task_feature()], camera=CAMERA, dof=[False] * 6)
    with pytest.raises(TypeError, match=r"features\[0\]: must be a TaskFeature"):
        vs.Servo([object()], camera=CAMERA)
    with pytest.raises(ValueError, match="feature: this servo runs a named scheme"):
        vs.Servo("ibvs", camera=CAMERA).add_feature(vs.image_point_task_feature())
    with pytest.raises(ValueError, match="i, j: a line needs two different"):
        vs.target_line_task_feature(1, 1)
