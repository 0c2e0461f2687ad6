"""The binding layer itself (bindings/casters.hpp): conversions of the domain types, objects with
a `.A` array, refusal of complex data, argument names in errors, keyword errors of simulate.

What the C++ functions compute is tested elsewhere; here every bound function is called through
its Python signature with bad input for one argument at a time, and the error must be a
TypeError or ValueError whose message starts with the name the caller wrote.
"""

import numpy as np
import pytest
import visualservo as vs
from visualservo import paper

CAM = vs.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)
LENS = vs.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480, distortion=[-0.2, 0.05, 0, 0])
RIG = vs.StereoRig(CAM, 0.1)
TETRA = vs.targets.tetrahedron(0.1)
T = vs.pose([0.02, -0.01, 0.5], [0.1, 0.2, 0.3])
TD = vs.pose([0.0, 0.0, 0.45], [0.0, 0.1, 0.0])
PC = vs.transform_points(T, TETRA)
PD = vs.transform_points(TD, TETRA)
PX = CAM.project(PC)
PXD = CAM.project(PD)
LEFT, RIGHT = RIG.project(PC)
LEFTD, RIGHTD = RIG.project(PD)
R = vs.rotation([0.1, -0.2, 0.3])
V3 = np.array([0.1, -0.2, 0.3])
V6 = np.array([0.01, 0.02, -0.01, 0.05, -0.02, 0.03])
Q = vs.Pa10Arm.home()


class SE3Like:
    """An object exposing its matrix as `.A`, as spatialmath's SE3 and SO3 do."""

    def __init__(self, A):
        self._A = np.array(A)

    @property
    def A(self):
        return self._A


def image_features():
    f = vs.ImagePointFeatures(CAM)
    f.set_desired(PXD, PD[:, 2])
    return f


def depth_features(cls):
    f = cls(CAM)
    f.set_desired(PXD, PD[:, 2])
    return f


def stereo_features(cls):
    f = cls(RIG)
    f.set_desired(LEFTD, RIGHTD)
    return f


def posit_solver():
    return vs.Posit(TETRA)


# Lines, ellipses, photometric.
LINES_O = vs.targets.square_lines(0.2)
LINES_C, LINES_D = vs.transform_lines(T, LINES_O), vs.transform_lines(TD, LINES_O)
RT_C, PLANES_C = vs.project_lines(LINES_C)
CIRCLES_O = vs.targets.circle_pair(0.03, 0.12, 0.3)
CIRCLES_C, CIRCLES_D = vs.transform_circles(T, CIRCLES_O), vs.transform_circles(TD, CIRCLES_O)
ELL_C, EPL_C = vs.project_circles(CIRCLES_C)
PCAM = vs.Camera(200.0, 200.0, 39.5, 29.5, width=80, height=60)
TEXTURE = np.add.outer(np.sin(np.arange(40.0) / 3), np.cos(np.arange(50.0) / 4))
PLANE = vs.TexturedPlane(TEXTURE, 0.8, 0.6)
IMAGE = PLANE.render(PCAM, T)
ABC = vs.TexturedPlane.inverse_depth_plane(T)


def line_features():
    f = vs.LineFeatures()
    f.set_desired_from_lines(LINES_D)
    return f


def ellipse_features():
    f = vs.EllipseFeatures()
    f.set_desired_from_circles(CIRCLES_D)
    return f


def photometric_features():
    f = vs.PhotometricFeatures(PCAM)
    f.set_desired(PLANE.render(PCAM, TD), vs.TexturedPlane.inverse_depth_plane(TD))
    return f


# (label, callable, valid keyword arguments, the array arguments among them)
CALLS = [
    ("skew", vs.skew, dict(a=V3)),
    ("vee", vs.vee, dict(S=vs.skew(V3))),
    ("rotation", vs.rotation, dict(thetau=V3)),
    ("thetau", vs.thetau, dict(R=R)),
    ("is_rotation", vs.is_rotation, dict(R=R)),
    ("pose", vs.pose, dict(translation=V3, thetau=V3)),
    ("inverse", vs.inverse, dict(T=T)),
    ("compose", vs.compose, dict(aTb=T, bTc=TD)),
    ("pose_vector", vs.pose_vector, dict(T=T)),
    ("exp_twist", vs.exp_twist, dict(twist=V6, dt=0.1)),
    ("twist_transform", vs.twist_transform, dict(aTb=T)),
    ("l_omega", vs.l_omega, dict(thetau=V3)),
    ("l_omega_inverse", vs.l_omega_inverse, dict(thetau=V3)),
    ("transform_points", vs.transform_points, dict(aTo=T, points_o=TETRA)),
    ("Camera.from_matrix", vs.Camera.from_matrix, dict(K=CAM.K, width=640, height=480)),
    ("Camera.project", CAM.project, dict(points_c=PC)),
    ("Camera.normalize", CAM.normalize, dict(pixels=PX)),
    ("Camera.denormalize", CAM.denormalize, dict(normalized=CAM.normalize(PX))),
    ("Camera.undistort", LENS.undistort, dict(pixels=PX)),
    ("Camera.distort", LENS.distort, dict(undistorted=PX)),
    (
        "Camera.from_opencv",
        vs.Camera.from_opencv,
        dict(K=CAM.K, dist=np.array([-0.2, 0.05, 0.0, 0.0, 0.0]), image_size=(640, 480)),
    ),
    ("Camera.in_view", CAM.in_view, dict(pixels=PX)),
    ("Camera.all_in_view", CAM.all_in_view, dict(pixels=PX)),
    ("Camera.border_distance", CAM.border_distance, dict(pixels=PX)),
    ("Camera.sees", CAM.sees, dict(points_c=PC)),
    ("PixelNoise.apply", vs.PixelNoise.uniform(1.0, 1.0).apply, dict(pixels=PX)),
    ("quantize", vs.quantize, dict(pixels=PX)),
    ("StereoRig.project", RIG.project, dict(points_c=PC)),
    ("StereoRig.triangulate", RIG.triangulate, dict(left=LEFT, right=RIGHT)),
    ("StereoRig.disparity_features", RIG.disparity_features, dict(left=LEFT, right=RIGHT)),
    ("ControlLaw.compute", vs.ControlLaw(0.5).compute, dict(L=np.eye(8, 6), e=np.ones(8))),
    (
        "ControlLaw.compute_partitioned",
        vs.ControlLaw(0.5).compute_partitioned,
        dict(L=np.eye(10, 6), e=np.ones(10)),
    ),
    (
        "ControlLaw.compute_with_inverse",
        vs.ControlLaw(0.5).compute_with_inverse,
        dict(L_inverse=np.eye(6), e=V6),
    ),
    ("pseudo_inverse", vs.pseudo_inverse, dict(L=np.eye(8, 6))),
    ("target_moment_matrix", vs.target_moment_matrix, dict(points_o=TETRA)),
    ("depth_moment_matrix", vs.depth_moment_matrix, dict(points_o=TETRA, cRo=R, K=CAM.K)),
    ("is_isotropic_target", vs.is_isotropic_target, dict(points_o=TETRA)),
    (
        "points_with_depth_pseudo_inverse",
        vs.points_with_depth_pseudo_inverse,
        dict(K=CAM.K, cTo=T, points_o=TETRA),
    ),
    ("points_3d_pseudo_inverse", vs.points_3d_pseudo_inverse, dict(cTo=T, points_o=TETRA)),
    ("small_rotation_screw", vs.small_rotation_screw, dict(cTo=T, dTo=TD, gain=0.5)),
    ("exact_screw", vs.exact_screw, dict(cTo=T, dTo=TD, gain=0.5)),
    ("pose_fp_screw", vs.pose_fp_screw, dict(cTo=T, dTo=TD, gain=0.5)),
    ("centroid_velocity", vs.centroid_velocity, dict(points_c=PC, twist=V6)),
    (
        "predicted_centroid_velocity",
        vs.predicted_centroid_velocity,
        dict(points_c=PC, points_d=PD, gain=0.5),
    ),
    (
        "predict_object_position",
        vs.predict_object_position,
        dict(cTo0=T, dTo=TD, gain=0.5, times=np.linspace(0, 1, 3)),
    ),
    (
        "predict_object_orientation",
        vs.predict_object_orientation,
        dict(cTo0=T, dTo=TD, gain=0.5, times=np.linspace(0, 1, 3)),
    ),
    (
        "predict_object_points",
        vs.predict_object_points,
        dict(cTo0=T, dTo=TD, points_o=TETRA, gain=0.5, times=np.linspace(0, 1, 3)),
    ),
    (
        "predict_image_points",
        vs.predict_image_points,
        dict(cTo0=T, dTo=TD, points_o=TETRA, gain=0.5, times=np.linspace(0, 1, 3)),
    ),
    (
        "predict_camera_pose",
        vs.predict_camera_pose,
        dict(wTo=np.eye(4), cTo0=T, dTo=TD, gain=0.5, times=np.linspace(0, 1, 3)),
    ),
    (
        "ImagePointFeatures.set_desired",
        vs.ImagePointFeatures(CAM).set_desired,
        dict(pixels=PX, depths=PC[:, 2]),
    ),
    ("ImagePointFeatures.update", image_features().update, dict(pixels=PX, depths=PC[:, 2])),
    (
        "ImagePointFeatures.set_desired_from_points",
        vs.ImagePointFeatures(CAM).set_desired_from_points,
        dict(points_d=PD),
    ),
    (
        "ImagePointFeatures.update_from_points",
        image_features().update_from_points,
        dict(points_c=PC),
    ),
    (
        "PointsWithDepthFeatures.set_desired",
        vs.PointsWithDepthFeatures(CAM).set_desired,
        dict(pixels=PX, depths=PC[:, 2]),
    ),
    (
        "PointsWithDepthFeatures.update",
        depth_features(vs.PointsWithDepthFeatures).update,
        dict(pixels=PX, depths=PC[:, 2]),
    ),
    (
        "Points3DFeatures.update",
        depth_features(vs.Points3DFeatures).update,
        dict(pixels=PX, depths=PC[:, 2]),
    ),
    (
        "Points3DFeatures.set_desired_from_points",
        vs.Points3DFeatures(CAM).set_desired_from_points,
        dict(points_d=PD),
    ),
    (
        "Points3DFeatures.update_from_points",
        depth_features(vs.Points3DFeatures).update_from_points,
        dict(points_c=PC),
    ),
    (
        "StereoImagePointFeatures.set_desired",
        vs.StereoImagePointFeatures(RIG).set_desired,
        dict(left=LEFT, right=RIGHT),
    ),
    (
        "StereoImagePointFeatures.update",
        stereo_features(vs.StereoImagePointFeatures).update,
        dict(left=LEFT, right=RIGHT),
    ),
    (
        "StereoImagePointFeatures.update_from_points",
        stereo_features(vs.StereoImagePointFeatures).update_from_points,
        dict(points_c=PC),
    ),
    (
        "StereoDisparityFeatures.set_desired",
        vs.StereoDisparityFeatures(RIG).set_desired,
        dict(left=LEFT, right=RIGHT),
    ),
    (
        "StereoDisparityFeatures.update",
        stereo_features(vs.StereoDisparityFeatures).update,
        dict(left=LEFT, right=RIGHT),
    ),
    ("PoseFpFeatures", vs.PoseFpFeatures, dict(dTo=TD)),
    ("PoseFpFeatures.update", vs.PoseFpFeatures(TD).update, dict(cTo=T)),
    ("PbvsCameraPoseFeatures", vs.PbvsCameraPoseFeatures, dict(dTo=TD)),
    ("PbvsCameraPoseFeatures.update", vs.PbvsCameraPoseFeatures(TD).update, dict(cTo=T)),
    ("PbvsObjectPoseFeatures", vs.PbvsObjectPoseFeatures, dict(dTo=TD)),
    ("PbvsObjectPoseFeatures.update", vs.PbvsObjectPoseFeatures(TD).update, dict(cTo=T)),
    ("linear_point_interaction", vs.linear_point_interaction, dict(A=CAM.K, p=PC[0])),
    ("Posit", vs.Posit, dict(object_points=TETRA)),
    ("Posit.estimate", posit_solver().estimate, dict(image_points=PX, camera=CAM)),
    ("posit", vs.posit, dict(object_points=TETRA, image_points=PX, camera=CAM)),
    (
        "refine_pose",
        vs.refine_pose,
        dict(object_points=TETRA, image_points=PX, camera=CAM, cTo_initial=T),
    ),
    (
        "reprojection_rms",
        vs.reprojection_rms,
        dict(object_points=TETRA, image_points=PX, camera=CAM, cTo=T),
    ),
    ("pose_to_rvec_tvec", vs.pose_to_rvec_tvec, dict(cTo=T)),
    ("pose_from_rvec_tvec", vs.pose_from_rvec_tvec, dict(rvec=V3, tvec=V3)),
    ("fit_rigid_pose", vs.fit_rigid_pose, dict(model_points_o=TETRA, measured_points_c=PC)),
    ("stereo_pose", vs.stereo_pose, dict(model_points_o=TETRA, left=LEFT, right=RIGHT, rig=RIG)),
    ("point_depths", vs.point_depths, dict(object_points=TETRA, cTo=T)),
    (
        "JointLimits",
        vs.JointLimits,
        dict(lower=-np.ones(6), upper=np.ones(6), velocity=np.ones(6)),
    ),
    (
        "Robot.set_joint_limits",
        vs.Pa10Arm().set_joint_limits,
        dict(lower_limits=-7 * np.ones(6), upper_limits=7 * np.ones(6)),
    ),
    (
        "Robot.set_velocity_limits",
        vs.Pa10Arm().set_velocity_limits,
        dict(velocity_limits=np.ones(6)),
    ),
    ("Robot.within_limits", vs.Pa10Arm().within_limits, dict(q=Q)),
    ("Robot.forward_kinematics", vs.Pa10Arm().forward_kinematics, dict(q=Q)),
    ("Robot.jacobian", vs.Pa10Arm().jacobian, dict(q=Q)),
    ("Robot.joint_velocities", vs.Pa10Arm().joint_velocities, dict(e_twist=V6)),
    ("Robot.velocity_scale", vs.Pa10Arm().velocity_scale, dict(qdot=V6)),
    ("Robot.step", vs.Pa10Arm().step, dict(qdot=V6, dt=0.01)),
    ("Robot.joint_limit_distance", vs.Pa10Arm().joint_limit_distance, dict(q=Q)),
    (
        "Robot.solve_inverse_kinematics",
        vs.Pa10Arm().solve_inverse_kinematics,
        dict(bTe=vs.Pa10Arm().bTe, q_start=Q),
    ),
    ("FreeFlyingCamera", vs.FreeFlyingCamera, dict(bTe=T, velocity_limits=np.ones(6))),
    (
        "CartesianGantry",
        vs.CartesianGantry,
        dict(
            q=np.zeros(6),
            lower_limits=-np.ones(6),
            upper_limits=np.ones(6),
            velocity_limits=np.ones(6),
        ),
    ),
    ("Pa10Arm", vs.Pa10Arm, dict(q=Q)),
    ("CartesianGantry.inverse_kinematics", vs.CartesianGantry().inverse_kinematics, dict(bTe=T)),
    ("EyeInHand", vs.EyeInHand, dict(eTc=T)),
    ("EyeInHand.bTc", vs.EyeInHand().bTc, dict(robot=T)),
    ("EyeInHand.end_effector_twist", vs.EyeInHand(T).end_effector_twist, dict(c_twist=V6)),
    ("EyeInHand.camera_twist", vs.EyeInHand(T).camera_twist, dict(e_twist=V6)),
    (
        "EyeInHand.joint_velocities",
        vs.EyeInHand(T).joint_velocities,
        dict(robot=vs.Pa10Arm(), c_twist=V6),
    ),
    *[
        (f"{cls.__name__}.{method}", getattr(make(cls), method), kwargs)
        for cls in (vs.PolarPointFeatures, vs.PartitionedIbvsFeatures, vs.PointMomentFeatures)
        for make, method, kwargs in (
            (lambda c: c(CAM), "set_desired", dict(pixels=PXD, depths=PD[:, 2])),
            (lambda c: c(CAM), "set_desired_from_points", dict(points_d=PD)),
            (depth_features, "update", dict(pixels=PX, depths=PC[:, 2])),
            (depth_features, "update_from_points", dict(points_c=PC)),
        )
    ],
    (
        "PointMomentFeatures.update_with_plane",
        depth_features(vs.PointMomentFeatures).update_with_plane,
        dict(pixels=PX, plane=np.array([0.0, 0.0, 2.0])),
    ),
    ("plane_inverse_depth", vs.plane_inverse_depth, dict(p_c=V3 + [0, 0, 1], n_c=V3)),
]

ARRAY_ARGUMENTS = [
    (label, function, kwargs, name)
    for label, function, kwargs in CALLS
    for name, value in kwargs.items()
    if isinstance(value, np.ndarray)
]
IDS = [f"{label}-{name}" for label, _, _, name in ARRAY_ARGUMENTS]


def message_of(function, kwargs):
    with pytest.raises((TypeError, ValueError)) as info:
        function(**kwargs)
    return str(info.value)


def test_every_call_of_the_table_accepts_its_valid_arguments():
    for _label, function, kwargs in CALLS:
        function(**kwargs)  # raises (and fails the test) if the baseline is wrong
    assert len(ARRAY_ARGUMENTS) > 100


@pytest.mark.parametrize(("label", "function", "kwargs", "name"), ARRAY_ARGUMENTS, ids=IDS)
def test_a_wrong_shape_is_a_value_error_naming_the_argument(label, function, kwargs, name):
    bad = dict(kwargs, **{name: kwargs[name][np.newaxis, np.newaxis]})
    with pytest.raises(ValueError, match=f"^{name}: expected (shape|3 elements)"):
        function(**bad)


@pytest.mark.parametrize(("label", "function", "kwargs", "name"), ARRAY_ARGUMENTS, ids=IDS)
def test_complex_arrays_are_refused_naming_the_argument(label, function, kwargs, name):
    # Even with a zero imaginary part: complex data is never silently truncated.
    for bad in (kwargs[name].astype(complex), kwargs[name] + 1e-3j, kwargs[name].tolist()):
        if isinstance(bad, list):
            bad = (
                [np.asarray(row) + 0j for row in bad]
                if np.ndim(kwargs[name]) > 1
                else [complex(x) for x in bad]
            )
        with pytest.raises(TypeError, match=f"^{name}: complex values are not accepted"):
            function(**dict(kwargs, **{name: bad}))


@pytest.mark.parametrize(("label", "function", "kwargs", "name"), ARRAY_ARGUMENTS, ids=IDS)
def test_non_numeric_input_is_a_type_error_naming_the_argument(label, function, kwargs, name):
    for bad in ("abc", object(), [["a", "b"]]):
        with pytest.raises(TypeError, match=f"^{name}: must be an array of real numbers"):
            function(**dict(kwargs, **{name: bad}))
    with pytest.raises(ValueError, match=f"^{name}: not a rectangular array"):
        function(**dict(kwargs, **{name: [[1.0, 2.0], [3.0]]}))


@pytest.mark.parametrize(("label", "function", "kwargs", "name"), ARRAY_ARGUMENTS, ids=IDS)
def test_errors_about_values_name_the_argument(label, function, kwargs, name):
    """NaN, empty arrays: where refused, the message names the argument the caller wrote."""
    value = kwargs[name]
    nan = value.copy()
    nan.flat[0] = np.nan
    candidates = [nan]
    if value.ndim == 2 and value.shape[1] in (2, 3) and value.shape[0] > 1:
        candidates.append(value[:0])  # no points
        candidates.append(value[:1])  # one point
    for bad in candidates:
        try:
            function(**dict(kwargs, **{name: bad}))
        except (TypeError, ValueError) as error:
            # The argument at fault, or the other one of a mismatched pair, naming both.
            message = str(error)
            first = message.split(":")[0]
            assert first == name or (first in kwargs and name in message), (label, name, message)


def test_positional_arguments_are_named_by_their_parameter():
    with pytest.raises(ValueError, match="^bTc: expected shape \\(4, 4\\)"):
        vs.compose(T, np.eye(3))
    with pytest.raises(ValueError, match="^aTb: expected shape \\(4, 4\\)"):
        vs.compose(np.eye(3), np.eye(3))
    # One object for two arguments: the one that refuses it is named.
    same = np.eye(4)
    with pytest.raises(ValueError, match="^points_o: expected shape \\(n, 3\\)"):
        vs.transform_points(same, same)
    with pytest.raises(ValueError, match="^right: expected shape"):
        RIG.triangulate(LEFT, np.zeros(3))


def test_the_loop_functions_take_their_arguments_like_any_binding():
    """inverse, compose, exp_twist, transform_points and Camera.project bypass pybind11's
    dispatcher (bindings/fast_function.hpp): positional or keyword arguments, any
    byte order, and the call errors of a Python function, naming the argument."""
    np.testing.assert_array_equal(vs.compose(bTc=TD, aTb=T), vs.compose(T, TD))
    np.testing.assert_array_equal(vs.exp_twist(V6, dt=0.5), vs.exp_twist(twist=V6, dt=0.5))
    np.testing.assert_array_equal(vs.exp_twist(V6, 1), vs.exp_twist(V6, 1.0))
    np.testing.assert_array_equal(CAM.project(points_c=PC), CAM.project(PC))
    np.testing.assert_array_equal(vs.Camera.project(CAM, PC), CAM.project(PC))
    np.testing.assert_array_equal(vs.inverse(T.astype(">f8")), vs.inverse(T))
    np.testing.assert_array_equal(vs.transform_points(aTo=T, points_o=TETRA), PC)
    with pytest.raises(TypeError, match="missing required argument 'bTc'"):
        vs.compose(T)
    with pytest.raises(TypeError, match="takes 2 arguments"):
        vs.compose(T, T, T)
    with pytest.raises(TypeError, match="multiple values for argument 'aTb'"):
        vs.compose(T, aTb=T)
    with pytest.raises(TypeError, match="unexpected keyword argument 'cTo'"):
        vs.inverse(cTo=T)
    with pytest.raises(TypeError, match="dt cannot be a str"):
        vs.exp_twist(V6, "0.1")
    with pytest.raises(TypeError, match="self cannot be a StereoRig"):
        vs.Camera.project(RIG, PC)


def test_the_fast_point_functions_write_the_cpp_arithmetic_into_a_new_array():
    """transform_points and Camera.project write their result straight into the numpy array
    they return (bindings/fast_function.hpp): the bits of the C++ arithmetic (p_a = R p_o + t
    summed as transform_points_into documents; u = fx x + skew y + cx, v = fy y + cy with
    x = X / Z, y = Y / Z), computed here by numpy in the same order, a new array per call, for
    any number of points (0 too) and any input layout."""
    rng = np.random.default_rng(14)
    aTo = vs.pose(rng.uniform(-1, 1, 3), rng.uniform(-2, 2, 3))
    camera = vs.Camera(812.5, 797.25, 331.0, 245.5, 1.75, width=640, height=480)
    R, t = aTo[:3, :3], aTo[:3, 3]
    for n in (0, 1, 4, 1000):
        points = rng.uniform(-0.3, 0.3, (n, 3)) + [0.0, 0.0, 1.0]
        x, y, z = points.T
        expected = np.stack(
            [
                ((R[0, 0] * x + R[0, 1] * y) + R[0, 2] * z) + t[0],
                ((R[1, 0] * x + R[1, 1] * y) + R[1, 2] * z) + t[1],
                (R[2, 0] * x + (R[2, 1] * y + R[2, 2] * z)) + t[2],
            ],
            axis=1,
        ).reshape(n, 3)
        for layout in (points, np.asfortranarray(points), np.repeat(points, 2, axis=0)[::2]):
            np.testing.assert_array_equal(vs.transform_points(aTo, layout), expected)
        pc = expected
        xn, yn = pc[:, 0] / pc[:, 2], pc[:, 1] / pc[:, 2]
        pixels = np.stack([812.5 * xn + 1.75 * yn + 331.0, 797.25 * yn + 245.5], axis=1)
        np.testing.assert_array_equal(camera.project(pc), pixels.reshape(n, 2))
    first, second = vs.transform_points(aTo, TETRA), vs.transform_points(aTo, TETRA)
    first[:] = 0.0
    assert not np.shares_memory(first, second) and np.all(second != 0.0)
    first, second = camera.project(PC), camera.project(PC)
    first[:] = 0.0
    assert not np.shares_memory(first, second) and np.all(second != 0.0)


def test_property_setters_name_the_property():
    robot = vs.Pa10Arm()
    with pytest.raises(ValueError, match="^q: expected shape \\(6,\\)"):
        robot.q = np.zeros(5)
    with pytest.raises(TypeError, match="^q: complex"):
        robot.q = np.zeros(6, complex)
    law = vs.ControlLaw(0.5)
    with pytest.raises(ValueError, match="^eTc: expected shape \\(4, 4\\)"):
        law.eTc = np.eye(3)
    camera = vs.FreeFlyingCamera()
    with pytest.raises(ValueError, match="^bTe"):
        camera.bTe = np.ones((4, 4))
    camera.bTe = SE3Like(T)
    np.testing.assert_array_equal(camera.bTe, T)


def test_gain_errors_name_the_argument_of_the_caller():
    with pytest.raises(ValueError, match="^gain: must be > 0"):
        vs.ControlLaw(0.0)
    with pytest.raises(ValueError, match="^gain: must be > 0"):
        vs.ControlLaw(gain=-1.0)
    with pytest.raises(ValueError, match="^lambda_: must be > 0"):
        vs.AdaptiveGain(-1.0)


def test_real_inputs_of_any_numeric_type_and_layout_convert_to_float64():
    expected = vs.transform_points(T, TETRA)
    for points in (
        TETRA.tolist(),
        tuple(map(tuple, TETRA)),
        np.asfortranarray(TETRA),
        np.repeat(TETRA, 2, axis=0)[::2],  # strided view
    ):
        np.testing.assert_array_equal(vs.transform_points(T, points), expected)
    np.testing.assert_array_equal(vs.skew([1, 2, 3]), vs.skew(np.array([1.0, 2.0, 3.0])))
    single = TETRA.astype(np.float32)
    np.testing.assert_array_equal(
        vs.transform_points(T, single), vs.transform_points(T, single.astype(np.float64))
    )
    np.testing.assert_array_equal(vs.skew(np.array([True, False, True])), vs.skew([1.0, 0.0, 1.0]))
    np.testing.assert_array_equal(
        vs.inverse(T.astype(np.float32)), vs.inverse(T.astype(np.float32).astype(float))
    )
    for out in (
        vs.skew(V3),
        vs.pose(V3, V3),
        vs.transform_points(T, TETRA),
        CAM.project(PC),
        vs.pose_vector(T),
    ):
        assert out.dtype == np.float64 and out.flags.c_contiguous and out.flags.writeable
    assert vs.pose_vector(T).shape == (6,) and vs.thetau(R).shape == (3,)
    assert vs.pose(V3, V3).shape == (4, 4)


def test_outputs_are_copies_not_views_of_the_inputs():
    points = PC.copy()
    f = vs.Points3DFeatures(CAM)
    f.set_desired_from_points(PD)
    f.update_from_points(points)
    points[:] = 0.0
    np.testing.assert_allclose(f.points, PC, atol=1e-12)
    value = f.value
    value[:] = 0.0
    assert np.any(f.value != 0.0)


def test_objects_with_an_A_matrix_are_poses_and_rotations():
    np.testing.assert_array_equal(vs.inverse(SE3Like(T)), vs.inverse(T))
    np.testing.assert_array_equal(vs.compose(SE3Like(T), TD), vs.compose(T, TD))
    np.testing.assert_array_equal(vs.thetau(SE3Like(R)), vs.thetau(R))
    np.testing.assert_array_equal(vs.transform_points(SE3Like(T), TETRA), PC)
    np.testing.assert_array_equal(vs.EyeInHand(SE3Like(T)).eTc, T)
    r = vs.simulate("pbvs", TETRA, SE3Like(T), SE3Like(TD), camera=CAM, eTc=SE3Like(np.eye(4)))
    assert r.converged
    with pytest.raises(ValueError, match="^bTc: expected shape \\(4, 4\\), got \\(3, 3\\)"):
        vs.compose(T, SE3Like(R))
    with pytest.raises(TypeError, match="^T: complex"):
        vs.inverse(SE3Like(T.astype(complex)))
    with pytest.raises(ValueError, match="^T: "):
        vs.inverse(SE3Like(np.ones((4, 4))))  # not a rotation


def test_an_A_property_that_calls_the_library_keeps_the_names_of_the_outer_call():
    class Reentrant:
        @property
        def A(self):
            vs.compose(T, T)  # records its own arguments while the outer call converts
            return np.eye(3)

    with pytest.raises(ValueError, match="^bTc: expected shape \\(4, 4\\)"):
        vs.compose(T, Reentrant())


# --- simulate / simulate_many keywords --------------------------------------------------------

# Every keyword of simulate: (valid value, a value of the wrong type, a bad value or None).
KEYWORDS = {
    "camera": (CAM, RIG, None),
    "rig": (RIG, CAM, None),
    "gain": (0.5, "fast", -1.0),
    "dt": (0.04, "abc", -0.04),
    "max_time": (1.0, "abc", 0.0),
    "interaction": ("current", 5, "middle"),
    "robot": (vs.FreeFlyingCamera(), CAM, None),
    "eTc": (np.eye(4), "abc", np.ones((4, 4))),
    "noise": (vs.PixelNoise.uniform(0.5, 0.5, 1), 0.5, None),
    "quantization": (0.5, "abc", -1.0),
    "rate_2d": (25.0, "abc", -1.0),
    "rate_3d": (25.0, "abc", -1.0),
    "delay": (True, "yes", None),
    "three_d": ("true", 1, "guessed"),
    "refine_pose": (False, "no", None),
    "controller_camera": (CAM, RIG, None),
    "controller_rig": (RIG, CAM, None),
    "controller_eTc": (np.eye(4), "abc", np.ones((4, 4))),
    "controller_target": (1.1 * TETRA, "abc", TETRA[:3]),
    "depth_scale": (1.2, "abc", 0.0),
    "tolerance_translation": (1e-4, "abc", 0.0),
    "tolerance_rotation": (1e-4, "abc", -1.0),
    "max_linear_speed": (1.0, "abc", 0.0),
    "max_angular_speed": (1.0, "abc", -1.0),
    "divergence_factor": (10.0, "abc", 0.5),
    "singular_threshold": (1e-6, "abc", -1.0),
    "condition_limit": (1e8, "abc", 0.0),
    "robot_singular_threshold": (1e-3, "abc", -1.0),
    "seed": (3, "abc", -1),
    "record_history": (True, 1.5, None),
    "joint_space": (True, "yes", None),
    "projector": ("norm", 5, "oblique"),
    "norm_switch": (0.1, "abc", 2.0),
    "joint_limit_avoidance": (False, "yes", None),
    "smooth_start": (1.0, "abc", -1.0),
    "configuration": ("eye_to_hand", 5, "eye_on_hand"),
    "eTo": (np.eye(4), "abc", np.ones((4, 4))),
    "robust": ("huber", 5, "cauchy"),
    "robust_tuning": (1.0, "abc", -1.0),
    "robust_min_scale": (1e-6, "abc", -1.0),
    "min_points": (4, 2.5, -1),
}


def test_the_keyword_table_covers_every_keyword_of_simulate():
    with pytest.raises(ValueError) as info:
        vs.simulate("ibvs", TETRA, T, TD, camera=CAM, not_a_keyword=1)
    listed = str(info.value).split("valid: ")[1].split(", ")
    assert sorted(listed) == sorted(KEYWORDS)


def run_simulate(**kwargs):
    base = dict(camera=CAM, max_time=0.08)
    if "rig" in kwargs or "controller_rig" in kwargs:
        base = dict(rig=RIG, max_time=0.08)
    base.update(kwargs)
    return vs.simulate("points3d", TETRA, T, TD, **base)


def run_simulate_many(**kwargs):
    base = dict(camera=CAM, max_time=0.08)
    if "rig" in kwargs or "controller_rig" in kwargs:
        base = dict(rig=RIG, max_time=0.08)
    base.update(kwargs)
    return vs.simulate_many("points3d", TETRA, [T, T], [TD], threads=1, **base)


@pytest.mark.parametrize("run", [run_simulate, run_simulate_many])
@pytest.mark.parametrize("keyword", sorted(KEYWORDS))
def test_every_keyword_of_the_wrong_type_is_a_type_error_naming_it(run, keyword):
    valid, wrong, _ = KEYWORDS[keyword]
    run(**{keyword: valid})
    with pytest.raises(TypeError, match=f"^{keyword}: "):
        run(**{keyword: wrong})


@pytest.mark.parametrize("run", [run_simulate, run_simulate_many])
@pytest.mark.parametrize("keyword", sorted(k for k, v in KEYWORDS.items() if v[2] is not None))
def test_every_keyword_with_a_bad_value_is_a_value_error_naming_it(run, keyword):
    with pytest.raises(ValueError, match=f"^{keyword}: "):
        run(**{keyword: KEYWORDS[keyword][2]})


def test_simulate_positional_arguments_of_the_wrong_type_or_value():
    with pytest.raises(TypeError, match="^scheme: must be a str"):
        vs.simulate(5, TETRA, T, TD, camera=CAM)
    with pytest.raises(ValueError, match="^scheme: unknown scheme"):
        vs.simulate("nope", TETRA, T, TD, camera=CAM)
    with pytest.raises(TypeError, match="^target: complex"):
        vs.simulate("ibvs", TETRA + 0j, T, TD, camera=CAM)
    with pytest.raises(ValueError, match="^cdTo: expected shape \\(4, 4\\)"):
        vs.simulate("ibvs", TETRA, T, np.eye(3), camera=CAM)
    with pytest.raises(TypeError, match="^cTo: must be an array of real numbers"):
        vs.ServoSimulation("ibvs", TETRA, "pose", TD, camera=CAM)


def test_simulate_many_own_keywords():
    with pytest.raises(TypeError, match="^threads: must be an integer >= 0, got str"):
        vs.simulate_many("ibvs", TETRA, [T], [TD], camera=CAM, threads="two")
    with pytest.raises(ValueError, match="^threads: must be an integer >= 0"):
        vs.simulate_many("ibvs", TETRA, [T], [TD], camera=CAM, threads=-1)
    with pytest.raises(TypeError, match="^seeds: must be a sequence of integers"):
        vs.simulate_many("ibvs", TETRA, [T], [TD], camera=CAM, seeds=3)
    with pytest.raises(TypeError, match="^seeds\\[1\\]: must be an integer >= 0, got float"):
        vs.simulate_many("ibvs", TETRA, [T, T], [TD], camera=CAM, seeds=[1, 2.5])
    with pytest.raises(ValueError, match="^seeds\\[0\\]: must be an integer >= 0"):
        vs.simulate_many("ibvs", TETRA, [T], [TD], camera=CAM, seeds=[-1])
    with pytest.raises(ValueError, match="^seeds: must hold as many seeds as cTo"):
        vs.simulate_many("ibvs", TETRA, [T, T], [TD], camera=CAM, seeds=[1])
    with pytest.raises(TypeError, match="^cTo: must be a sequence of poses"):
        vs.simulate_many("ibvs", TETRA, T.tobytes(), [TD], camera=CAM)
    with pytest.raises(ValueError, match="^cTo\\[1\\]: expected shape \\(4, 4\\)"):
        vs.simulate_many("ibvs", TETRA, [T, np.eye(3)], [TD], camera=CAM)
    with pytest.raises(ValueError, match="^cdTo\\[1\\]: "):
        vs.simulate_many("ibvs", TETRA, [T, T], [TD, np.ones((4, 4))], camera=CAM)
    with pytest.raises(ValueError, match="^cdTo: must hold one pose or as many as cTo"):
        vs.simulate_many("ibvs", TETRA, [T, T, T], [TD, TD], camera=CAM)
    with pytest.raises(TypeError, match="^overrides: must be a sequence of dict"):
        vs.simulate_many("ibvs", TETRA, [T], [TD], camera=CAM, overrides={"gain": 1.0})
    with pytest.raises(ValueError, match="^overrides: must hold as many dicts as cTo"):
        vs.simulate_many("ibvs", TETRA, [T, T], [TD], camera=CAM, overrides=[{}])
    with pytest.raises(ValueError, match="^gain: "):
        vs.simulate_many("ibvs", TETRA, [T], [TD], camera=CAM, overrides=[{"gain": -1.0}])


def test_numpy_scalars_are_accepted_as_keywords():
    kwargs = dict(camera=CAM, max_time=0.4)
    a = vs.simulate(
        "pbvs",
        TETRA,
        T,
        TD,
        dt=np.float64(0.04),
        seed=np.int64(2),
        delay=np.bool_(False),
        gain=np.float32(0.5),
        **kwargs,
    )
    b = vs.simulate("pbvs", TETRA, T, TD, dt=0.04, seed=2, delay=False, gain=0.5, **kwargs)
    np.testing.assert_array_equal(a.cTo, b.cTo)


def test_paper_setups_still_run_through_the_new_conversions():
    r = vs.simulate(
        "ibvs",
        TETRA,
        vs.inverse(paper.TABLE1_INITIAL_oTc),
        vs.inverse(paper.TABLE1_DESIRED_oTc),
        camera=paper.monocular_camera(),
        max_time=0.4,
    )
    assert r.samples == 11


def test_the_shipped_stubs_declare_every_public_name_of_the_module():
    import ast
    from pathlib import Path

    stubs = Path(__file__).resolve().parents[2] / "python" / "visualservo" / "_core"
    assert (stubs.parent / "py.typed").is_file()
    tree = ast.parse((stubs / "__init__.pyi").read_text())
    declared = {
        node.name
        for node in tree.body
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)) and not node.name.startswith("_")
    }
    public = {name for name in dir(vs._core) if not name.startswith("_")} - {"targets"}
    assert public == declared  # scripts/stubs.sh --check compares them in full


def test_enumerations_cross_as_their_names():
    with pytest.raises(TypeError, match="^kind: must be a str, got int"):
        vs.PixelNoise(5, 1.0, 1.0)
    with pytest.raises(
        ValueError, match="^kind: unknown noise kind 'pink'; valid: 'none', 'uniform', 'gaussian'"
    ):
        vs.PixelNoise("pink", 1.0, 1.0)
    assert vs.PixelNoise("gaussian", 1.0, 1.0).kind == "gaussian"
    with pytest.raises(TypeError, match="^interaction: must be a str"):
        vs.ImagePointFeatures(CAM, interaction=3)
    with pytest.raises(ValueError, match="^interaction: unknown choice 'middle'"):
        vs.StereoImagePointFeatures(RIG, "middle")
    assert vs.ImagePointFeatures(CAM).interaction == "current"
    with pytest.raises(ValueError, match="^method: unknown method 'magic'"):
        vs.posit(TETRA, PX, CAM, method="magic")
    assert vs.Posit(vs.targets.square(0.1)).kind == "coplanar"
    out = vs.ControlLaw(0.5).compute(np.eye(6), V6)
    assert out.status == "ok" and isinstance(out.status, str)
    r = vs.simulate("pbvs", TETRA, T, TD, camera=CAM, max_time=0.08)
    assert (r.scheme, r.status) == ("pbvs", "max_time")
