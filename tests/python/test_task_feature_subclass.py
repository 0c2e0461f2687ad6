"""A user's feature that subclasses the library's base class vs.TaskFeature takes part in a
Servo task as a built-in member does: the same twist, the same refusals, the same options."""

import numpy as np
import pytest
import visualservo as vs

CAMERA = vs.Camera(800.0, 800.0, 320.0, 240.0, width=640, height=480)
TARGET = np.array([[-0.05, -0.05, 0.0], [0.05, -0.05, 0.0], [0.05, 0.05, 0.0], [-0.05, 0.05, 0.0]])
cTo0 = vs.pose([0.03, -0.02, 0.7], [0.1, -0.15, 0.3])
cdTo = vs.pose([0.0, 0.0, 0.5], [0.0, 0.0, 0.0])


def measure(cTo):
    p = vs.transform_points(cTo, TARGET)
    return CAMERA.project(p), p[:, 2].copy()


class ImagePoints(vs.TaskFeature):
    """Image points in pixels s = (u_1, v_1, ...) and their interaction matrix (eq. 2), the
    textbook form on x = (u - cx) / fx, y = (v - cy) / fy scaled by fx and fy, written
    independently of the library."""

    def update(self, measurement):
        uv, Z = measurement["pixels"], measurement["depths"]
        x = (uv[:, 0] - CAMERA.cx) / CAMERA.fx
        y = (uv[:, 1] - CAMERA.cy) / CAMERA.fy
        L = np.zeros((2 * len(Z), 6))
        L[0::2] = CAMERA.fx * np.c_[-1 / Z, 0 * Z, x / Z, x * y, -(1 + x * x), y]
        L[1::2] = CAMERA.fy * np.c_[0 * Z, -1 / Z, y / Z, 1 + y * y, -x * y, -x]
        return uv.ravel(), L


class CentroidDepth(vs.TaskFeature):
    """ln Z_g of the centroid of the back-projected points: L = (0, 0, -1, -Y_g, X_g, 0) / Z_g."""

    def __init__(self, name=None, corrupt=None):
        super().__init__(name)
        self.corrupt = corrupt

    def update(self, measurement):
        uv, Z = measurement["pixels"], measurement["depths"]
        X = ((uv[:, 0] - CAMERA.cx) / CAMERA.fx * Z).mean()
        Y = ((uv[:, 1] - CAMERA.cy) / CAMERA.fy * Z).mean()
        s = np.array([np.log(Z.mean())])
        L = np.array([[0.0, 0.0, -1.0, -Y, X, 0.0]]) / Z.mean()
        if self.corrupt == "shape":
            L = L[:, :5]
        elif self.corrupt == "nan" and Z.mean() > 0.55:  # fine at the goal, NaN on the way
            L = L * np.nan
        return s, L


def _pair(python, built_in, **options):
    servos = [vs.Servo(f, camera=CAMERA, target=TARGET, **options) for f in (built_in, python)]
    for s in servos:
        s.set_desired_measurement(measure(cdTo))
    return servos


@pytest.mark.parametrize(
    "options", [{}, {"max_linear_speed": 0.02}, {"smooth_start": 2.0}, {"dof": [1, 1, 1, 1, 1, 0]}]
)
def test_a_subclass_gives_the_built_in_twist(options):
    built_in, python = _pair(
        [ImagePoints(), CentroidDepth()],
        [vs.image_point_task_feature(), vs.centroid_depth_task_feature()],
        **options,
    )
    assert python.feature_names == ["ImagePoints", "CentroidDepth"]
    for k, cTo in enumerate((cTo0, vs.pose([0.05, 0.0, 0.6], [0.2, 0.1, -0.3]))):
        a, b = built_in.update(measure(cTo), 0.1 * k), python.update(measure(cTo), 0.1 * k)
        assert a.status == b.status == "ok"
        np.testing.assert_allclose(b.twist, a.twist, rtol=0, atol=1e-12)
        np.testing.assert_allclose(b.error, a.error, rtol=0, atol=1e-12)
        np.testing.assert_allclose(b.interaction_matrix, a.interaction_matrix, rtol=0, atol=1e-12)


def test_a_subclass_gives_the_built_in_joint_velocities():
    built_in, python = _pair([ImagePoints()], [vs.image_point_task_feature()])
    eJe = vs.Pa10Arm().jacobian()
    a, b = built_in.update(measure(cTo0), eJe=eJe), python.update(measure(cTo0), eJe=eJe)
    np.testing.assert_allclose(b.qdot, a.qdot, rtol=0, atol=1e-12)


def test_a_subclass_with_a_wrong_l_or_nan_is_refused_naming_it():
    servo = vs.Servo([ImagePoints(), CentroidDepth("depth", corrupt="shape")], camera=CAMERA)
    servo.set_desired_measurement(measure(cdTo))
    with pytest.raises(ValueError, match=r"feature 'depth': L: must be 1 x 6, got 1 x 5"):
        servo.update(measure(cTo0))
    servo = vs.Servo([ImagePoints(), CentroidDepth("depth", corrupt="nan")], camera=CAMERA)
    servo.set_desired_measurement(measure(cdTo))
    with pytest.raises(ValueError, match=r"feature 'depth'"):
        servo.update(measure(cTo0))


def test_the_base_class_alone_is_refused_and_its_name_defaults_to_the_class():
    with pytest.raises(
        TypeError, match=r"features\[0\]: a TaskFeature made directly has no update"
    ):
        vs.Servo([vs.TaskFeature("nothing")], camera=CAMERA)
    with pytest.raises(TypeError, match="name: must be a str"):
        vs.TaskFeature(3)
    assert CentroidDepth().name == "CentroidDepth" and CentroidDepth("z").name == "z"
    assert repr(CentroidDepth("z")) == "TaskFeature(name='z')"
    assert vs.image_point_task_feature().name == "image_points"
