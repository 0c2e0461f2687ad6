"""Bad-input matrix over the whole public API of visualservo.

One table, ``ENTRIES``, lists every public function and class method with a valid value for
each of its arguments. From each valid value the generators below derive bad and edge-case
values (NaN, inf, complex, values near overflow 1e300 and the smallest denormal 5e-324, empty and
wrongly shaped arrays, wrong Python types). Every derived case calls the entry with one argument
replaced and asserts the library's promise (docs/conventions.md, "Bad input"):

- it raises ValueError or TypeError, and a ValueError names the argument as the caller wrote
  it; or
- it returns, and every number it returns (recursively through tuples, lists, dicts, numpy arrays
  and the public attributes of result objects, and the state of the object whose method was
  called) is finite: never NaN, never inf, never a crash and never another exception type.

To cover new API, add one ``Entry`` to the table (the test ``test_every_public_name_is_covered``
fails until a new public name is listed).
"""

from __future__ import annotations

import math
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

import numpy as np
import pytest
import visualservo as vs

# ---------------------------------------------------------------------------------------------
# Valid values shared by the entries.
# ---------------------------------------------------------------------------------------------
CAM = vs.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)
RIG = vs.StereoRig(CAM, 0.12)
TET = vs.targets.tetrahedron(0.1)
CTO = vs.pose([0.02, -0.01, 0.6], [0.1, -0.2, 0.15])
CDTO = vs.pose([0.0, 0.0, 0.5], [0.0, 0.0, 0.0])
PC = vs.transform_points(CTO, TET)
PD = vs.transform_points(CDTO, TET)
PIX = CAM.project(PC)
PIXD = CAM.project(PD)
Z = PC[:, 2].copy()
ZD = PD[:, 2].copy()
LEFT, RIGHT = RIG.project(PC)
LEFTD, RIGHTD = RIG.project(PD)
V6 = np.array([0.01, -0.02, 0.03, 0.04, -0.05, 0.06])
V3 = np.array([0.1, -0.2, 0.3])
L8 = np.vstack([vs.pixel_point_interaction(CAM, u, v, z) for (u, v), z in zip(PIX, Z)])
E8 = (PIX - PIXD).reshape(-1)
A10 = np.zeros((10, 6))  # the partitioned law's form: J_xy, then one entry in each last row
A10[:8, [0, 1, 3, 4]] = L8[:, [0, 1, 3, 4]]
A10[8, 5] = A10[9, 2] = 400.0
Q6 = np.zeros(6)
TIMES = np.array([0.0, 0.5, 1.0])
LIMITS = vs.JointLimits(-np.ones(6), np.ones(6), np.ones(6))


# ---------------------------------------------------------------------------------------------
# The table.
# ---------------------------------------------------------------------------------------------
@dataclass
class Entry:
    """One entry point: ``call(obj, **args)`` where obj = make() (None for functions)."""

    name: str
    call: Callable[..., Any]
    args: dict[str, Any]
    make: Callable[[], Any] | None = None
    #: Arguments not varied (e.g. an enum-like string whose bad values are tested elsewhere).
    fixed: tuple[str, ...] = ()
    #: Arguments whose wrong-type and bad numeric values must raise (not just any finite result).
    #: Arguments where NaN is a meaningful input (e.g. is_rotation of a NaN matrix is False);
    #: everywhere else a NaN must be refused, not silently computed with.
    nan_ok: tuple[str, ...] = ()
    #: Arguments where +-inf is meaningful (an unlimited bound); elsewhere it must be refused.
    inf_ok: tuple[str, ...] = ()


def fn(name, f, nan_ok=(), inf_ok=(), **args):
    return Entry(name, lambda _obj, **kw: f(**kw), args, nan_ok=nan_ok, inf_ok=inf_ok)


def method(name, make, meth, nan_ok=(), inf_ok=(), **args):
    return Entry(
        name,
        lambda obj, **kw: getattr(obj, meth)(**kw),
        args,
        make=make,
        nan_ok=nan_ok,
        inf_ok=inf_ok,
    )


def robots():
    return [vs.CartesianGantry(), vs.Pa10Arm(), vs.FreeFlyingCamera()]


def _with_desired(make, setter, *args):
    """A factory of features made by make() with setter(*args) called."""

    def build():
        f = make()
        getattr(f, setter)(*args)
        return f

    return build


def _family(cls, name, ctor, desired, current, source=("points", None, None)):
    """The entries of a feature family: constructor, set_desired, update and the ground-truth
    forms set_desired_from_<kind>(<kind>_d), update_from_<kind>(<kind>_c) of source = (kind,
    desired 3D value, current 3D value) (points: PD, PC; None: no such forms). ctor, desired
    and current are the keyword arguments of the constructor, set_desired and update."""
    make = lambda: cls(**ctor)  # noqa: E731
    ready = _with_desired(make, "set_desired", *desired.values())
    entries = [
        fn(name, cls, **ctor),
        method(f"{name}.set_desired", make, "set_desired", **desired),
        method(f"{name}.update", ready, "update", **current),
    ]
    if source is not None:
        kind, d, c = source
        d, c = (PD, PC) if kind == "points" else (d, c)
        entries += [
            method(
                f"{name}.set_desired_from_{kind}",
                make,
                f"set_desired_from_{kind}",
                **{f"{kind}_d": d},
            ),
            method(f"{name}.update_from_{kind}", ready, f"update_from_{kind}", **{f"{kind}_c": c}),
        ]
    return entries


_MONO = ({"pixels": PIXD, "depths": ZD}, {"pixels": PIX, "depths": Z})
_STEREO = ({"left": LEFTD, "right": RIGHTD}, {"left": LEFT, "right": RIGHT})


ENTRIES: list[Entry] = [
    # geometry
    fn("skew", vs.skew, a=V3),
    fn("vee", vs.vee, S=vs.skew(V3)),
    fn("rotation", vs.rotation, thetau=V3),
    fn("thetau", vs.thetau, R=vs.rotation(V3)),
    fn(
        "is_rotation",
        vs.is_rotation,
        R=vs.rotation(V3),
        tolerance=1e-6,
        nan_ok=("R",),
        inf_ok=("R",),
    ),
    fn("pose", vs.pose, translation=V3, thetau=V3),
    fn("inverse", vs.inverse, T=CTO),
    fn("compose", vs.compose, aTb=CTO, bTc=CDTO),
    fn("pose_vector", vs.pose_vector, T=CTO),
    fn("exp_twist", vs.exp_twist, twist=V6, dt=0.1),
    fn("twist_transform", vs.twist_transform, aTb=CTO),
    fn("l_omega", vs.l_omega, thetau=V3),
    fn("l_omega_inverse", vs.l_omega_inverse, thetau=V3),
    fn("sinc", vs.sinc, theta=0.3),
    fn("transform_points", vs.transform_points, aTo=CTO, points_o=TET),
    fn("targets.tetrahedron", vs.targets.tetrahedron, edge=0.1),
    fn("targets.square", vs.targets.square, side=0.1, center=True),
    fn("targets.cube", vs.targets.cube, edge=0.1),
    # camera
    fn(
        "Camera",
        vs.Camera,
        fx=500.0,
        fy=500.0,
        cx=320.0,
        cy=240.0,
        skew=0.0,
        width=640,
        height=480,
    ),
    fn("Camera.from_matrix", vs.Camera.from_matrix, K=CAM.K, width=640, height=480),
    method("Camera.project", lambda: CAM, "project", points_c=PC),
    method("Camera.normalize", lambda: CAM, "normalize", pixels=PIX),
    method("Camera.denormalize", lambda: CAM, "denormalize", normalized=CAM.normalize(PIX)),
    method(
        "Camera.in_view",
        lambda: CAM,
        "in_view",
        pixels=PIX,
        margin=2.0,
        nan_ok=("pixels",),
        inf_ok=("pixels",),
    ),
    method(
        "Camera.all_in_view",
        lambda: CAM,
        "all_in_view",
        pixels=PIX,
        margin=2.0,
        nan_ok=("pixels",),
        inf_ok=("pixels",),
    ),
    method("Camera.border_distance", lambda: CAM, "border_distance", pixels=PIX),
    method(
        "Camera.sees",
        lambda: CAM,
        "sees",
        points_c=PC,
        margin=2.0,
        nan_ok=("points_c",),
        inf_ok=("points_c",),
    ),
    fn("StereoRig", vs.StereoRig, camera=CAM, baseline=0.12),
    method("StereoRig.project", lambda: RIG, "project", points_c=PC),
    method("StereoRig.triangulate", lambda: RIG, "triangulate", left=LEFT, right=RIGHT),
    method(
        "StereoRig.disparity_features", lambda: RIG, "disparity_features", left=LEFT, right=RIGHT
    ),
    fn("PixelNoise", vs.PixelNoise, kind="gaussian", amplitude_u=0.5, amplitude_v=0.5, seed=3),
    fn("PixelNoise.uniform", vs.PixelNoise.uniform, half_width_u=0.5, half_width_v=0.5, seed=3),
    fn("PixelNoise.gaussian", vs.PixelNoise.gaussian, sigma_u=0.5, sigma_v=0.5, seed=3),
    method("PixelNoise.apply", lambda: vs.PixelNoise.gaussian(0.5, 0.5, 1), "apply", pixels=PIX),
    method("PixelNoise.reseed", lambda: vs.PixelNoise.gaussian(0.5, 0.5, 1), "reseed", seed=4),
    fn("quantize", vs.quantize, pixels=PIX, step=0.5),
    # interaction matrices
    fn("normalized_point_interaction", vs.normalized_point_interaction, x=0.1, y=-0.2, Z=0.6),
    fn("pixel_point_interaction", vs.pixel_point_interaction, camera=CAM, u=300.0, v=200.0, Z=0.6),
    fn("linear_point_interaction", vs.linear_point_interaction, A=CAM.K, p=PC[0]),
    # features: the point families (image points, with depth, 3D, stereo) by _family below
    fn("PoseFpFeatures", vs.PoseFpFeatures, dTo=CDTO),
    method("PoseFpFeatures.update", lambda: vs.PoseFpFeatures(CDTO), "update", cTo=CTO),
    fn("PbvsCameraPoseFeatures", vs.PbvsCameraPoseFeatures, dTo=CDTO),
    method(
        "PbvsCameraPoseFeatures.update", lambda: vs.PbvsCameraPoseFeatures(CDTO), "update", cTo=CTO
    ),
    fn("PbvsObjectPoseFeatures", vs.PbvsObjectPoseFeatures, dTo=CDTO),
    method(
        "PbvsObjectPoseFeatures.update", lambda: vs.PbvsObjectPoseFeatures(CDTO), "update", cTo=CTO
    ),
    # control
    fn("AdaptiveGain", vs.AdaptiveGain, lambda_=0.5),
    fn("RobustWeights", vs.RobustWeights, kind="tukey", tuning=4.0, min_scale=1e-6),
    method(
        "RobustWeights.compute",
        lambda: vs.RobustWeights("huber"),
        "compute",
        residuals=np.array([0.1, -0.2, 0.05, 3.0, -0.1]),
    ),
    fn(
        "AdaptiveGain.adaptive",
        vs.AdaptiveGain.adaptive,
        gain_at_zero=2.0,
        gain_at_infinity=0.5,
        slope_at_zero=3.0,
    ),
    method(
        "AdaptiveGain.__call__",
        lambda: vs.AdaptiveGain.adaptive(2.0, 0.5, 3.0),
        "__call__",
        error_norm=0.3,
        inf_ok=("error_norm",),
    ),
    fn(
        "ControlLaw",
        vs.ControlLaw,
        gain=0.5,
        singular_threshold=1e-6,
        condition_limit=1e6,
        inf_ok=("condition_limit",),
    ),
    method("ControlLaw.compute", lambda: vs.ControlLaw(0.5), "compute", L=L8, e=E8),
    method(
        "ControlLaw.compute_partitioned",
        lambda: vs.ControlLaw(0.5),
        "compute_partitioned",
        L=A10,
        e=np.ones(10),
    ),
    method(
        "ControlLaw.compute_with_inverse",
        lambda: vs.ControlLaw(0.5),
        "compute_with_inverse",
        L_inverse=np.linalg.inv(vs.twist_transform(CTO)),
        e=V6,
    ),
    method(
        "ControlLaw.set_saturation",
        lambda: vs.ControlLaw(0.5),
        "set_saturation",
        max_linear_speed=0.1,
        max_angular_speed=0.2,
        inf_ok=("max_linear_speed", "max_angular_speed"),
    ),
    fn("pseudo_inverse", vs.pseudo_inverse, L=L8, relative_threshold=1e-6),
    fn("target_moment_matrix", vs.target_moment_matrix, points_o=TET),
    fn(
        "depth_moment_matrix",
        vs.depth_moment_matrix,
        points_o=TET,
        cRo=vs.rotation(V3),
        K=CAM.K,
    ),
    fn("is_isotropic_target", vs.is_isotropic_target, points_o=TET, tolerance=1e-9),
    fn(
        "points_with_depth_pseudo_inverse",
        vs.points_with_depth_pseudo_inverse,
        K=CAM.K,
        cTo=CTO,
        points_o=TET,
    ),
    fn("points_3d_pseudo_inverse", vs.points_3d_pseudo_inverse, cTo=CTO, points_o=TET),
    fn("small_rotation_screw", vs.small_rotation_screw, cTo=CTO, dTo=CDTO, gain=0.5),
    fn("exact_screw", vs.exact_screw, cTo=CTO, dTo=CDTO, gain=0.5),
    fn("pose_fp_screw", vs.pose_fp_screw, cTo=CTO, dTo=CDTO, gain=0.5),
    fn("centroid_velocity", vs.centroid_velocity, points_c=PC, twist=V6),
    fn(
        "predicted_centroid_velocity",
        vs.predicted_centroid_velocity,
        points_c=PC,
        points_d=PD,
        gain=0.5,
    ),
    fn(
        "predict_object_position",
        vs.predict_object_position,
        cTo0=CTO,
        dTo=CDTO,
        gain=0.5,
        times=TIMES,
    ),
    fn(
        "predict_object_orientation",
        vs.predict_object_orientation,
        cTo0=CTO,
        dTo=CDTO,
        gain=0.5,
        times=TIMES,
    ),
    fn(
        "predict_object_points",
        vs.predict_object_points,
        cTo0=CTO,
        dTo=CDTO,
        points_o=TET,
        gain=0.5,
        times=TIMES,
    ),
    fn(
        "predict_image_points",
        vs.predict_image_points,
        cTo0=CTO,
        dTo=CDTO,
        points_o=TET,
        gain=0.5,
        times=TIMES,
    ),
    fn(
        "predict_camera_pose",
        vs.predict_camera_pose,
        wTo=CDTO,
        cTo0=CTO,
        dTo=CDTO,
        gain=0.5,
        times=TIMES,
    ),
    # estimation
    fn("posit", vs.posit, object_points=TET, image_points=PIX, camera=CAM, max_iterations=50),
    fn("Posit", vs.Posit, object_points=TET, method="auto", planarity_tolerance=1e-3),
    method(
        "Posit.estimate",
        lambda: vs.Posit(TET),
        "estimate",
        image_points=PIX,
        camera=CAM,
        tolerance=1e-6,
    ),
    fn(
        "refine_pose",
        vs.refine_pose,
        object_points=TET,
        image_points=PIX,
        camera=CAM,
        cTo_initial=CDTO,
    ),
    fn(
        "reprojection_rms",
        vs.reprojection_rms,
        object_points=TET,
        image_points=PIX,
        camera=CAM,
        cTo=CTO,
    ),
    fn("point_depths", vs.point_depths, object_points=TET, cTo=CTO),
    fn("fit_rigid_pose", vs.fit_rigid_pose, model_points_o=TET, measured_points_c=PC),
    fn("stereo_pose", vs.stereo_pose, model_points_o=TET, left=LEFT, right=RIGHT, rig=RIG),
    fn("pose_to_rvec_tvec", vs.pose_to_rvec_tvec, cTo=CTO),
    fn("pose_from_rvec_tvec", vs.pose_from_rvec_tvec, rvec=V3, tvec=V3),
    # robots
    fn(
        "JointLimits",
        vs.JointLimits,
        lower=-np.ones(6),
        upper=np.ones(6),
        velocity=np.ones(6),
        inf_ok=("lower", "upper", "velocity"),
    ),
    fn("CartesianGantry", vs.CartesianGantry, q=Q6),
    fn("Pa10Arm", vs.Pa10Arm, q=vs.Pa10Arm.home()),
    fn(
        "FreeFlyingCamera",
        vs.FreeFlyingCamera,
        bTe=CTO,
        velocity_limits=np.ones(6),
        inf_ok=("velocity_limits",),
    ),
    method("CartesianGantry.inverse_kinematics", vs.CartesianGantry, "inverse_kinematics", bTe=CTO),
    fn("EyeInHand", vs.EyeInHand, eTc=CTO),
    method(
        "EyeInHand.end_effector_twist", lambda: vs.EyeInHand(CTO), "end_effector_twist", c_twist=V6
    ),
    method("EyeInHand.camera_twist", lambda: vs.EyeInHand(CTO), "camera_twist", e_twist=V6),
]


def _servo():
    servo = vs.Servo("ibvs_depth", camera=CAM, target=TET, gain=0.4)
    servo.set_desired_pose(CDTO)
    return servo


ENTRIES += [
    fn(
        "ServoOptions",
        vs.ServoOptions,
        inf_ok=("max_linear_speed", "condition_limit"),
        scheme="ibvs",
        gain=0.4,
        condition_limit=1e5,
        max_linear_speed=0.2,
        norm_switch=0.5,
        min_points=4,
    ),
    fn(
        "SimulationOptions",
        vs.SimulationOptions,
        inf_ok=("max_angular_speed",),
        scheme="pbvs",
        dt=0.02,
        max_angular_speed=1.0,
        depth_scale=1.1,
        seed=3,
        three_d="estimated",
    ),
    fn("Servo", vs.Servo, scheme="ibvs_depth", camera=CAM, target=TET, gain=0.4),
    method(
        "Servo.set_desired_pose",
        lambda: vs.Servo("ibvs_depth", camera=CAM, target=TET),
        "set_desired_pose",
        cdTo=CDTO,
    ),
    method(
        "Servo.set_desired_measurement",
        lambda: vs.Servo("ibvs_depth", camera=CAM),
        "set_desired_measurement",
        pixels=PIXD,
        depths=ZD,
    ),
    method("Servo.update", _servo, "update", pixels=PIX, depths=Z, t=0.0),
    fn("JointLimitAvoidance", vs.JointLimitAvoidance, activation=0.1, gain=2.0),
]


# ---------------------------------------------------------------------------------------------
# Lines, ellipses, polar points, partitioned IBVS, point moments, 2 1/2 D,
# photometric features, calibration files.
# ---------------------------------------------------------------------------------------------
LINES_O = np.vstack([vs.targets.square_lines(0.2), [[-0.1, -0.1, 0.05, 0.1, 0.1, -0.05]]])
LINES_C = vs.transform_lines(CTO, LINES_O)
LINES_D = vs.transform_lines(CDTO, LINES_O)
RT, LPLANES = vs.project_lines(LINES_C)
RTD, LPLANESD = vs.project_lines(LINES_D)
CIRCLES_O = vs.targets.circle_pair(tilt=0.4)
CIRCLES_C = vs.transform_circles(CTO, CIRCLES_O)
CIRCLES_D = vs.transform_circles(CDTO, CIRCLES_O)
ELL, EPLANES = vs.project_circles(CIRCLES_C)
ELLD, EPLANESD = vs.project_circles(CIRCLES_D)
PLANE_PIX = CAM.project(vs.transform_points(CTO, vs.targets.square(0.1)))
PLANE_ABC = vs.TexturedPlane.inverse_depth_plane(CTO)
# A small camera and texture keep the photometric cases fast.
PCAM = vs.Camera(60.0, 60.0, 19.5, 14.5, width=40, height=30)
_ty, _tx = np.mgrid[0:60, 0:80] / 80.0
TEXTURE = 0.5 + 0.2 * np.sin(9.0 * _tx + 0.3) * np.cos(7.0 * _ty) + 0.1 * np.sin(23.0 * _tx * _ty)
TPLANE = vs.TexturedPlane(TEXTURE, 0.8, 0.6, background=0.5)
PDES = vs.pose([0.0, 0.0, 0.5], [0.05, -0.04, 0.1])
PCUR = vs.compose(
    vs.pose([0.0, 0.0, 0.5], [0.0, 0.0, 0.0]), vs.pose([0.01, -0.01, 0.02], [0.02, -0.01, 0.03])
)
PIMG_D = TPLANE.render(PCAM, PDES)
PIMG = TPLANE.render(PCAM, PCUR)
PABC_D = vs.TexturedPlane.inverse_depth_plane(PDES)
PABC = vs.TexturedPlane.inverse_depth_plane(PCUR)
_TMP = tempfile.TemporaryDirectory(prefix="vs_bad_inputs_")
CAMERA_FILE = vs.write_camera(CAM, Path(_TMP.name) / "camera.yaml")


ENTRIES += [
    *_family(
        vs.ImagePointFeatures, "ImagePointFeatures", {"camera": CAM, "interaction": "mean"}, *_MONO
    ),
    *_family(vs.PointsWithDepthFeatures, "PointsWithDepthFeatures", {"camera": CAM}, *_MONO),
    *_family(vs.Points3DFeatures, "Points3DFeatures", {"camera": CAM}, *_MONO),
    *_family(
        vs.StereoImagePointFeatures,
        "StereoImagePointFeatures",
        {"rig": RIG, "interaction": "desired"},
        *_STEREO,
    ),
    *_family(vs.StereoDisparityFeatures, "StereoDisparityFeatures", {"rig": RIG}, *_STEREO),
    *_family(
        vs.PolarPointFeatures, "PolarPointFeatures", {"camera": CAM, "interaction": "mean"}, *_MONO
    ),
    *_family(vs.PartitionedIbvsFeatures, "PartitionedIbvsFeatures", {"camera": CAM}, *_MONO),
    *_family(vs.PointMomentFeatures, "PointMomentFeatures", {"camera": CAM}, *_MONO),
    method(
        "PointMomentFeatures.update_with_plane",
        _with_desired(lambda: vs.PointMomentFeatures(CAM), "set_desired", PIXD, ZD),
        "update_with_plane",
        pixels=PLANE_PIX,
        plane=PLANE_ABC,
    ),
    fn("polar_point_interaction", vs.polar_point_interaction, rho=0.2, theta=0.7, Z=0.6),
    fn("plane_inverse_depth", vs.plane_inverse_depth, p_c=CTO[:3, 3], n_c=CTO[:3, 2]),
    fn("transform_lines", vs.transform_lines, aTo=CTO, lines_o=LINES_O),
    fn("transform_circles", vs.transform_circles, aTo=CTO, circles_o=CIRCLES_O),
    fn("project_lines", vs.project_lines, lines_c=LINES_C),
    fn("project_circles", vs.project_circles, circles_c=CIRCLES_C),
    fn("targets.square_lines", vs.targets.square_lines, side=0.2),
    fn("targets.circle", vs.targets.circle, radius=0.05),
    fn("targets.circle_pair", vs.targets.circle_pair, radius=0.03, spacing=0.12, tilt=0.4),
    *_family(
        vs.LineFeatures,
        "LineFeatures",
        {"interaction": "desired"},
        {"rho_theta": RTD, "planes": LPLANESD},
        {"rho_theta": RT, "planes": LPLANES},
        ("lines", LINES_D, LINES_C),
    ),
    *_family(
        vs.EllipseFeatures,
        "EllipseFeatures",
        {"interaction": "mean"},
        {"ellipses": ELLD, "planes": EPLANESD},
        {"ellipses": ELL, "planes": EPLANES},
        ("circles", CIRCLES_D, CIRCLES_C),
    ),
    fn("TwoAndHalfDFeatures", vs.TwoAndHalfDFeatures, dTo=CDTO, reference_o=TET[0]),
    method(
        "TwoAndHalfDFeatures.update",
        lambda: vs.TwoAndHalfDFeatures(CDTO),
        "update",
        cTo=CTO,
    ),
    method(
        "TwoAndHalfDFeatures.update_from_ratio",
        lambda: vs.TwoAndHalfDFeatures(CDTO),
        "update_from_ratio",
        x=0.05,
        y=-0.03,
        depth_ratio=1.2,
        dRc=vs.rotation(V3),
    ),
    fn("TexturedPlane", vs.TexturedPlane, texture=TEXTURE, width=0.8, height=0.6, background=0.5),
    fn("TexturedPlane.inverse_depth_plane", vs.TexturedPlane.inverse_depth_plane, cTo=PCUR),
    method("TexturedPlane.render", lambda: TPLANE, "render", camera=PCAM, cTo=PCUR),
    method("TexturedPlane.coverage", lambda: TPLANE, "coverage", camera=PCAM, cTo=PCUR),
    *_family(
        vs.PhotometricFeatures,
        "PhotometricFeatures",
        {"camera": PCAM, "border": 2, "interaction": "mean"},
        {"image": PIMG_D, "plane": PABC_D},
        {"image": PIMG, "plane": PABC},
        None,
    ),
    fn(
        "simulate_photometric",
        vs.simulate_photometric,
        camera=PCAM,
        plane=TPLANE,
        cTo=PCUR,
        cdTo=PDES,
        gain=10.0,
        dt=0.04,
        mu=0.01,
        interaction="desired",
        border=2,
        max_iterations=3,
        tolerance_translation=1e-4,
        tolerance_rotation=1e-4,
        min_coverage=0.5,
        divergence_factor=10.0,
        record_history=True,
    ),
    fn("simulation_statuses", vs.simulation_statuses),
    fn("read_camera", vs.read_camera, path=str(CAMERA_FILE)),
    fn(
        "write_camera",
        vs.write_camera,
        camera=CAM,
        path=str(Path(_TMP.name) / "written.yaml"),
        format="ros",
    ),
]

# Methods of every robot model.
for _i, _name in enumerate(["CartesianGantry", "Pa10Arm", "FreeFlyingCamera"]):
    _make = (lambda i: lambda: robots()[i])(_i)
    _q = vs.Pa10Arm.home() if _name == "Pa10Arm" else Q6
    ENTRIES += [
        method(f"{_name}.forward_kinematics", _make, "forward_kinematics", q=_q),
        method(f"{_name}.jacobian", _make, "jacobian", q=_q),
        method(f"{_name}.joint_velocities", _make, "joint_velocities", e_twist=V6),
        method(f"{_name}.velocity_scale", _make, "velocity_scale", qdot=V6),
        method(f"{_name}.step", _make, "step", qdot=V6, dt=0.01),
        method(f"{_name}.within_limits", _make, "within_limits", q=_q),
        Entry(
            f"{_name}.joint_limit_distance",
            lambda obj, q: obj.joint_limit_distance(q=q),
            {"q": _q},
            make=_make,
        ),
        method(
            f"{_name}.solve_inverse_kinematics",
            _make,
            "solve_inverse_kinematics",
            bTe=robots()[_i].bTe,
            q_start=_q,
            tolerance=1e-8,
            max_iterations=5,
        ),
        method(
            f"{_name}.set_velocity_limits",
            _make,
            "set_velocity_limits",
            velocity_limits=np.ones(6),
            inf_ok=("velocity_limits",),
        ),
        Entry(
            f"EyeInHand.joint_velocities[{_name}]",
            lambda obj, **kw: vs.EyeInHand(CTO).joint_velocities(obj, **kw),
            {"c_twist": V6, "singular_threshold": 0.05, "max_damping": 0.05},
            make=_make,
        ),
    ]
    if _name != "FreeFlyingCamera":
        ENTRIES.append(
            method(
                f"{_name}.set_joint_limits",
                _make,
                "set_joint_limits",
                lower_limits=-3 * np.ones(6),
                upper_limits=3 * np.ones(6),
                inf_ok=("lower_limits", "upper_limits"),
            )
        )
    else:
        ENTRIES.append(
            Entry("FreeFlyingCamera.q", lambda obj, q: setattr(obj, "q", q), {"q": V6}, make=_make)
        )

# The scheme registry and the members of a task stack.
ENTRIES += [
    fn("scheme", vs.scheme, scheme="ibvs"),
    fn("image_point_task_feature", vs.image_point_task_feature, interaction="mean"),
    fn("target_line_task_feature", vs.target_line_task_feature, i=0, j=1),
    fn("camera_thetau_task_feature", vs.camera_thetau_task_feature, two_and_half_d=True),
    fn("reference_point_task_feature", vs.reference_point_task_feature, reference_o=V3),
    fn("reference_log_depth_task_feature", vs.reference_log_depth_task_feature, reference_o=V3),
    method(
        "CentroidDepthFeature.set_desired_from_points",
        vs.CentroidDepthFeature,
        "set_desired_from_points",
        points_d=PD,
    ),
    method(
        "CentroidDepthFeature.update_from_points",
        _with_desired(vs.CentroidDepthFeature, "set_desired_from_points", PD),
        "update_from_points",
        points_c=PC,
    ),
]

# Names whose bad inputs are covered elsewhere (tests/python/test_simulation.py covers the
# keywords of simulate and ServoSimulation; the benchmarks only time valid calls).
COVERED_ELSEWHERE = {
    # No arguments: a registry listing and recipes of task-stack members (their bad stacks:
    # test_feature_stack.py).
    "schemes",
    "centroid_depth_task_feature",
    "points_3d_task_feature",
    "points_with_depth_task_feature",
    "scaled_image_point_task_feature",
    "point_depth_task_feature",
    "camera_translation_task_feature",
    "object_translation_task_feature",
    "object_thetau_task_feature",
    "simulate",
    "simulate_many",
    "ServoSimulation",
    "benchmark_control_iteration",
    "benchmark_schemes",
    "estimation_benchmark",
}
# Result and base types: no constructor of their own, checked through the outputs above.
RESULT_TYPES = {
    "SchemeTraits",
    "TaskFeature",
    "DegenerateFeature",
    "PhotometricResult",
    "ControlOutput",
    "ServoOutput",
    "FeatureBase",
    "InverseKinematicsResult",
    "JointVelocities",
    "LinearPointFeatures",
    "PoseCandidate",
    "PoseEstimate",
    "PoseFeatureBase",
    "Robot",
    "SimulationResult",
    "StepResult",
    "StereoPoseEstimate",
    "targets",
}


# ---------------------------------------------------------------------------------------------
# Bad values derived from a valid one.
# ---------------------------------------------------------------------------------------------
def _array_variants(a: np.ndarray):
    a = np.asarray(a, dtype=float)
    first = (0,) * a.ndim
    for label, value in [("nan", np.nan), ("inf", np.inf), ("-inf", -np.inf)]:
        b = a.copy()
        b[first] = value
        yield label, b
    for label, scale in [("x1e300", 1e300), ("x-1e300", -1e300), ("x5e-324", 5e-324)]:
        with np.errstate(all="ignore"):
            yield label, a * scale
    b = a.copy()
    b[first] = 1e300
    yield "one_1e300", b
    b = a.copy()
    b[first] = 5e-324
    yield "one_5e-324", b
    yield "zeros", np.zeros_like(a)
    yield "complex", a + 1j
    yield "empty", np.zeros((0,) + a.shape[1:])
    yield "extra_dim", a[None]
    yield "transposed", a.T.copy() if a.ndim == 2 else a[:-1]
    yield "strings", np.full(a.shape, "x")
    yield "str", "abc"
    yield "none", None


def _float_variants(x: float):
    yield from [
        ("nan", math.nan),
        ("inf", math.inf),
        ("-inf", -math.inf),
        ("1e300", 1e300),
        ("-1e300", -1e300),
        ("5e-324", 5e-324),
        ("-5e-324", -5e-324),
        ("zero", 0.0),
        ("minus_one", -1.0),
        ("complex", 1 + 2j),
        ("str", "abc"),
        ("none", None),
        ("array", np.array([x, x])),
    ]


def _int_variants(_x: int):
    yield from [
        ("minus_one", -1),
        ("zero", 0),
        ("huge", 2**70),
        ("float", 1.5),
        ("nan", math.nan),
        ("str", "abc"),
        ("none", None),
    ]


def _str_variants(_x: str):
    yield from [("unknown", "bogus"), ("empty", ""), ("int", 5), ("none", None)]


def _object_variants(_x):
    yield from [("int", 5), ("str", "abc"), ("none", None), ("array", np.eye(3))]


def variants(value):
    if isinstance(value, bool):
        return iter([("int", 5), ("str", "abc")])
    if isinstance(value, np.ndarray):
        return _array_variants(value)
    if isinstance(value, float):
        return _float_variants(value)
    if isinstance(value, int):
        return _int_variants(value)
    if isinstance(value, str):
        return _str_variants(value)
    return _object_variants(value)


def cases(entries):
    """pytest parameters: each entry's valid call, then one per bad value of each argument."""
    for entry in entries:
        yield pytest.param(entry, None, None, id=f"{entry.name}-valid")
        for arg, value in entry.args.items():
            if arg in entry.fixed:
                continue
            for label, bad in variants(value):
                yield pytest.param(entry, arg, bad, id=f"{entry.name}-{arg}-{label}")


# ---------------------------------------------------------------------------------------------
# The promise.
# ---------------------------------------------------------------------------------------------
_SKIP_ATTRIBUTES = {"camera", "rig", "robot", "limits"}
# Documented infinities (docs/conventions.md, "Errors and statuses"), all of them bounds the
# caller gave (+-inf: unlimited) or condition numbers of a singular matrix. A value that does
# not apply is None, never inf; NaN is never allowed.
_INF_ALLOWED = {
    "lower",
    "upper",
    "velocity",
    "lower_limits",
    "upper_limits",
    "velocity_limits",
    "max_linear_speed",
    "max_angular_speed",
    "condition_number",
    "condition",
    "condition_limit",
}


def non_finite_parts(x, path="result", depth=0, seen=None, inf_ok=False):
    """Paths of every non-finite number in x (recursively)."""
    seen = set() if seen is None else seen
    if depth > 4 or id(x) in seen:
        return []
    if isinstance(x, (bool, np.bool_, str, type(None))):
        return []
    if isinstance(x, (int, np.integer)):
        return []
    inf_ok = inf_ok or path.rsplit(".", 1)[-1] in _INF_ALLOWED
    if isinstance(x, (float, np.floating)):
        return [] if math.isfinite(x) or (inf_ok and not math.isnan(x)) else [f"{path} = {x}"]
    if isinstance(x, complex):
        return [f"{path} is complex"]
    if isinstance(x, np.ndarray):
        if x.dtype.kind in "biuSU":
            return []
        if x.dtype.kind == "c":
            return [f"{path} is complex"]
        if x.dtype.kind == "O":
            return [
                p
                for i, v in enumerate(x.flat)
                for p in non_finite_parts(v, f"{path}[{i}]", depth + 1, seen, inf_ok)
            ]
        ok = np.isfinite(x).all() or (inf_ok and not np.isnan(x).any())
        return [] if ok else [f"{path} has non-finite entries"]
    seen.add(id(x))
    if isinstance(x, dict):
        return [
            p
            for k, v in x.items()
            for p in non_finite_parts(v, f"{path}[{k!r}]", depth + 1, seen, inf_ok)
        ]
    if isinstance(x, (list, tuple)):
        return [
            p
            for i, v in enumerate(x)
            for p in non_finite_parts(v, f"{path}[{i}]", depth + 1, seen, inf_ok)
        ]
    if type(x).__module__.startswith("visualservo"):
        out = []
        for name in dir(type(x)):
            if name.startswith("_") or name in _SKIP_ATTRIBUTES:
                continue
            if not isinstance(getattr(type(x), name, None), property):
                continue
            try:
                value = getattr(x, name)
            except (ValueError, TypeError):
                continue  # an accessor that refuses (e.g. before the first update) is fine
            out += non_finite_parts(value, f"{path}.{name}", depth + 1, seen, inf_ok)
        return out
    return []


def _label_of(value):
    """'complex', 'nan', 'inf' (either sign) or '' for a bad value."""
    try:
        a = np.asarray(value)
    except Exception:
        return ""
    if a.dtype.kind == "c":
        return "complex"
    if a.dtype.kind == "f" and a.size:
        if np.isnan(a).any():
            return "nan"
        if np.isinf(a).any():
            return "inf"
    return ""


@pytest.mark.parametrize(("entry", "arg", "bad"), list(cases(ENTRIES)))
def test_bad_input(entry: Entry, arg, bad):
    obj = entry.make() if entry.make else None
    kwargs = dict(entry.args)
    if arg is not None:
        kwargs[arg] = bad
    # What must be refused whatever the function: complex numbers (their imaginary part would be
    # dropped), NaN and inf where they mean nothing.
    label = _label_of(bad)
    must_refuse = arg is not None and (
        label == "complex"
        or (label == "nan" and arg not in entry.nan_ok)
        or (label == "inf" and arg not in entry.inf_ok)
    )
    try:
        with np.errstate(all="ignore"):
            result = entry.call(obj, **kwargs)
    except (ValueError, TypeError) as error:
        if arg is None:
            raise AssertionError(f"{entry.name} refused its valid arguments: {error}") from error
        if isinstance(error, ValueError) and not isinstance(error, TypeError):
            assert arg in str(error) or arg.rstrip("_") in str(error), (
                f"{entry.name}: the ValueError for a bad {arg!r} does not name it: {error}"
            )
        return
    assert not must_refuse, f"{entry.name} accepted {arg}={bad!r} ({label}) silently"
    bad_parts = non_finite_parts(result) + (
        non_finite_parts(obj, "object") if obj is not None else []
    )
    assert not bad_parts, f"{entry.name}({arg}={bad!r}) returned non-finite values: {bad_parts}"


def test_every_public_name_is_covered():
    listed = {e.name.split(".")[0].split("[")[0] for e in ENTRIES}
    public = set(vs.__all__)
    missing = public - listed - COVERED_ELSEWHERE - RESULT_TYPES
    assert not missing, f"add an Entry for: {sorted(missing)}"
