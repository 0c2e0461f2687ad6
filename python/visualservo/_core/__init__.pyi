"""
visualservo C++ core (Eigen): geometry, cameras, stereo rigs, features, control, estimation, robots
"""

from __future__ import annotations

import inspect
import typing

import numpy
import numpy.typing

from . import targets

__all__: list[str] = [
    "AdaptiveGain",
    "Camera",
    "CartesianGantry",
    "CentroidDepthFeature",
    "ControlLaw",
    "ControlOutput",
    "DegenerateFeature",
    "EllipseFeatures",
    "EyeInHand",
    "FeatureBase",
    "FreeFlyingCamera",
    "ImagePointFeatures",
    "InverseKinematicsResult",
    "JointLimitAvoidance",
    "JointLimits",
    "JointVelocities",
    "LineFeatures",
    "LinearPointFeatures",
    "Pa10Arm",
    "PartitionedIbvsFeatures",
    "PbvsCameraPoseFeatures",
    "PbvsObjectPoseFeatures",
    "PhotometricFeatures",
    "PhotometricResult",
    "PixelNoise",
    "PointMomentFeatures",
    "Points3DFeatures",
    "PointsWithDepthFeatures",
    "PolarPointFeatures",
    "PoseCandidate",
    "PoseEstimate",
    "PoseFeatureBase",
    "PoseFpFeatures",
    "Posit",
    "Robot",
    "RobustWeights",
    "SchemeTraits",
    "Servo",
    "ServoOptions",
    "ServoOutput",
    "ServoSimulation",
    "SimulationOptions",
    "SimulationResult",
    "StepResult",
    "StereoDisparityFeatures",
    "StereoImagePointFeatures",
    "StereoPoseEstimate",
    "StereoRig",
    "TaskFeature",
    "TexturedPlane",
    "TwoAndHalfDFeatures",
    "camera_thetau_task_feature",
    "camera_translation_task_feature",
    "centroid_depth_task_feature",
    "centroid_velocity",
    "compose",
    "depth_moment_matrix",
    "exact_screw",
    "exp_twist",
    "fit_rigid_pose",
    "image_point_task_feature",
    "inverse",
    "is_isotropic_target",
    "is_rotation",
    "l_omega",
    "l_omega_inverse",
    "linear_point_interaction",
    "normalized_point_interaction",
    "object_thetau_task_feature",
    "object_translation_task_feature",
    "pixel_point_interaction",
    "plane_inverse_depth",
    "point_depth_task_feature",
    "point_depths",
    "points_3d_pseudo_inverse",
    "points_3d_task_feature",
    "points_with_depth_pseudo_inverse",
    "points_with_depth_task_feature",
    "polar_point_interaction",
    "pose",
    "pose_fp_screw",
    "pose_from_rvec_tvec",
    "pose_to_rvec_tvec",
    "pose_vector",
    "posit",
    "predict_camera_pose",
    "predict_image_points",
    "predict_object_orientation",
    "predict_object_points",
    "predict_object_position",
    "predicted_centroid_velocity",
    "project_circles",
    "project_lines",
    "pseudo_inverse",
    "quantize",
    "reference_log_depth_task_feature",
    "reference_point_task_feature",
    "refine_pose",
    "reprojection_rms",
    "rotation",
    "scaled_image_point_task_feature",
    "scheme",
    "schemes",
    "simulate",
    "simulate_many",
    "simulate_photometric",
    "simulation_statuses",
    "sinc",
    "skew",
    "small_rotation_screw",
    "stereo_pose",
    "target_line_task_feature",
    "target_moment_matrix",
    "targets",
    "thetau",
    "transform_circles",
    "transform_lines",
    "transform_points",
    "twist_transform",
    "vee",
]

class Camera:
    """
    Pinhole camera with OpenCV's lens distortion model.

    Pixels (u right, v down) from normalized coordinates x = X/Z, y = Y/Z (docs/conventions.md):
    with r^2 = x^2 + y^2 and OpenCV's model (cv::projectPoints), ::

        radial = (1 + k1 r^2 + k2 r^4 + k3 r^6) / (1 + k4 r^2 + k5 r^4 + k6 r^6),
        xd = x radial + 2 p1 x y + p2 (r^2 + 2 x^2) + s1 r^2 + s2 r^4,
        yd = y radial + p1 (r^2 + 2 y^2) + 2 p2 x y + s3 r^2 + s4 r^4,
        u = fx xd + skew yd + cx, v = fy yd + cy.

    Without distortion (all coefficients zero) xd = x, yd = y: the paper's pinhole, eq. (3).
    The image covers 0 <= u <= width, 0 <= v <= height.

    With model='fisheye' (OpenCV's cv::fisheye), for a point (X, Y, Z), Z > 0::

        r = sqrt(x^2 + y^2), theta = atan(r) (the angle off the optical axis, below 90 deg),
        theta_d = theta (1 + k1 theta^2 + k2 theta^4 + k3 theta^6 + k4 theta^8),
        xd = (theta_d / r) x, yd = (theta_d / r) y, and u, v as above (OpenCV's alpha = skew / fx).

    The model must grow with theta inside the image (the constructor refuses coefficients whose
    theta_d turns back before it reaches the image corners); a ray beyond the angle where it
    turns back (at most 90 deg) projects nowhere: try_project is false, project throws.

    The controllers work on undistorted coordinates: `normalize` and `undistort` invert the
    distortion (by Newton iteration from cv::undistortPoints' start), and the features and pose
    estimators use the camera's `pinhole()` part on undistorted pixels. With the right model the
    distortion then changes nothing; with a wrong one it acts as a calibration error.

    Parameters
    ----------
    fx, fy : float
        Focal lengths a_u, a_v in pixels (> 0).
    cx, cy : float
        Principal point u0, v0 in pixels.
    skew : float, default 0
        a_uv of the paper's A (eq. 3), pixels.
    width, height : int, keyword-only
        Image size in pixels.
    distortion : array_like, optional, keyword-only
        OpenCV's coefficients (k1, k2, p1, p2[, k3[, k4, k5, k6[, s1, s2, s3, s4[, tau_x, tau_y]]]])
        (4, 5, 8, 12 or 14; tau_x = tau_y = 0); default none. For ``model="fisheye"`` the 4
        coefficients (k1, k2, k3, k4) of ``cv2.fisheye`` (default zeros: the equidistant model).
        Each of magnitude at most 1e6 (ValueError naming the coefficient beyond).
    model : {'pinhole', 'fisheye'}, default 'pinhole', keyword-only
        The lens model: OpenCV's standard one, or its fisheye (Kannala-Brandt) model, whose
        ``cv2.fisheye`` alpha is skew / fx.
    """
    @staticmethod
    def from_matrix(
        K: numpy.typing.ArrayLike, width: typing.SupportsIndex, height: typing.SupportsIndex
    ) -> Camera:
        """
        From an OpenCV-style camera matrix [[fx, skew, cx], [0, fy, cy], [0, 0, 1]]; errors in K
        name "K".

        Parameters
        ----------
        K : array_like, shape (3, 3)
            Upper-triangular camera matrix, pixels, K[2, 2] = 1, focal lengths > 0.
        width, height : int
            Image size, pixels (> 0, at most 32768).
        """
    @staticmethod
    def from_opencv(
        K: numpy.typing.ArrayLike, dist: typing.Any, image_size: typing.Any, model: str = "pinhole"
    ) -> Camera:
        """
        From OpenCV's calibration: camera matrix K, distortion coefficients (as above) and size.

        Parameters
        ----------
        K : array_like, shape (3, 3)
            Camera matrix [[fx, skew, cx], [0, fy, cy], [0, 0, 1]], pixels.
        dist : array_like, shape (n,), (1, n) or (n, 1), or None
            Distortion coefficients in OpenCV's order, n = 4, 5, 8, 12 or 14 (tau_x, tau_y = 0); for
            ``model="fisheye"`` the 4 of ``cv2.fisheye`` (k1, k2, k3, k4).
        image_size : (int, int)
            (width, height) in pixels, OpenCV's order.
        model : {'pinhole', 'fisheye'}, default 'pinhole'
            The lens model (``cv2`` or ``cv2.fisheye``).

        Returns
        -------
        Camera
        """
    def __copy__(self) -> Camera: ...
    def __deepcopy__(self, memo: typing.Any) -> Camera: ...
    def __getstate__(self) -> tuple: ...
    def __init__(
        self,
        fx: typing.SupportsFloat | typing.SupportsIndex,
        fy: typing.SupportsFloat | typing.SupportsIndex,
        cx: typing.SupportsFloat | typing.SupportsIndex,
        cy: typing.SupportsFloat | typing.SupportsIndex,
        skew: typing.SupportsFloat | typing.SupportsIndex = 0.0,
        *,
        width: typing.SupportsIndex,
        height: typing.SupportsIndex,
        distortion: typing.Any = None,
        model: str = "pinhole",
    ) -> None:
        """
        fx = a_u, fy = a_v, skew = a_uv (pixels); cx = u0, cy = v0 (pixels); width, height (pixels).
        Throws ValueError for non-positive focal lengths, an image side outside
        [1, 32768], non-finite values, a principal point more than 10 image sizes outside the image
        (cx outside [-10 width, 11 width], cy likewise), or intrinsics whose K^-1 overflows.
        """
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: typing.Any) -> None: ...
    def all_in_view(
        self,
        pixels: numpy.typing.ArrayLike,
        margin: typing.SupportsFloat | typing.SupportsIndex = 0.0,
    ) -> bool:
        """
        True if every pixel is in view (with `margin`).

        Parameters
        ----------
        pixels : array_like, shape (n, 2)
            Pixels (u, v).
        margin : float, default 0.0
            Pixels every point must keep from the border (as `in_view`).
        """
    def border_distance(self, pixels: numpy.typing.ArrayLike) -> float:
        """
        Smallest signed distance (pixels) of any of the pixels to the image border: positive
        inside, negative outside. Throws ValueError naming "pixels" for no pixels (no
        distance: never +inf, docs/conventions.md) or a NaN or inf coordinate.

        Parameters
        ----------
        pixels : array_like, shape (n, 2)
            Pixels (u, v), at least one.
        """
    def denormalize(
        self, normalized: numpy.typing.ArrayLike
    ) -> numpy.typing.NDArray[numpy.float64]:
        """
        Pixels (n, 2) of undistorted normalized coordinates (n, 2): distortion, then K. The
        inverse of normalize.

        Parameters
        ----------
        normalized : array_like, shape (n, 2)
            Undistorted normalized coordinates (x, y) = (X / Z, Y / Z), camera frame.
        """
    def distort(self, undistorted: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Distorted pixels (n, 2) of undistorted pixels (n, 2): the inverse of undistort.

        Parameters
        ----------
        undistorted : array_like, shape (n, 2)
            Pixels of the distortion-free camera with the same K (what `undistort` returns).
        """
    def distortion_jacobian(self, normalized: numpy.typing.ArrayLike) -> typing.Any:
        """
        d(xd, yd)/d(x, y) per point (n, 4), rows (dxd/dx, dxd/dy, dyd/dx, dyd/dy), of undistorted
        normalized coordinates (n, 2): the Jacobian of the distortion. Throws ValueError
        naming "normalized" where the model is undefined.

        Parameters
        ----------
        normalized : array_like, shape (n, 2)
            Undistorted normalized coordinates (x, y).

        Returns
        -------
        numpy.ndarray, shape (n, 2, 2)
            d(xd, yd)/d(x, y) per point (the identity without distortion).
        """
    def in_view(
        self,
        pixels: numpy.typing.ArrayLike,
        margin: typing.SupportsFloat | typing.SupportsIndex = 0.0,
    ) -> typing.Annotated[numpy.typing.NDArray[numpy.bool], "[m, 1]"]:
        """
        Per point: margin <= u <= width - margin and margin <= v <= height - margin (false for a
        NaN or inf pixel). Throws ValueError for a non-finite margin.

        Parameters
        ----------
        pixels : array_like, shape (n, 2)
            Pixels (u, v).
        margin : float, default 0.0
            Pixels a point must keep from the border (negative: allowed outside).
        """
    def normalize(self, pixels: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Undistorted normalized coordinates (x, y) (n, 2) of pixels (n, 2): K^-1, then the inverse
        of the distortion (as cv::undistortPoints without R and P). Throws ValueError
        naming "pixels" if a pixel is not finite or lies where the distortion cannot be inverted.

        Parameters
        ----------
        pixels : array_like, shape (n, 2)
            Pixels (u, v) as the image shows them.
        """
    def normalize_jacobian(self, pixels: numpy.typing.ArrayLike) -> typing.Any:
        """
        d(x, y)/d(u, v) per pixel (n, 4), rows (dx/du, dx/dv, dy/du, dy/dv): the Jacobian of
        normalize. Throws ValueError naming "pixels" as normalize does.

        Parameters
        ----------
        pixels : array_like, shape (n, 2)
            Pixels as the image shows them.

        Returns
        -------
        numpy.ndarray, shape (n, 2, 2)
            d(x, y)/d(u, v) per pixel, 1/pixels.
        """
    def pinhole(self) -> Camera:
        """
        The same intrinsics and size without distortion: the model of undistorted pixels.
        """
    def project(self, points_c: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Pixels (n, 2) of points (n, 3) given in the camera frame (metres). Throws
        ValueError if a point is not finite or has Z <= 0 (at or behind the camera), or
        if its pixel overflows.

        Parameters
        ----------
        points_c : array_like, shape (n, 3)
            Metres, camera frame, Z > 0.

        Returns
        -------
        numpy.ndarray, shape (n, 2)
            (u, v) pixels.

        Raises
        ------
        ValueError
            Wrong shape, NaN/inf, or a point at or behind the camera (Z <= 0).
        """
    def project_jacobian(self, points_c: numpy.typing.ArrayLike) -> typing.Any:
        """
        d(u, v)/d(X, Y, Z) per point (n, 6), rows (du/dX, du/dY, du/dZ, dv/dX, dv/dY, dv/dZ): the
        Jacobian of project. Throws ValueError naming "points_c" as project does.

        Parameters
        ----------
        points_c : array_like, shape (n, 3)
            Metres, camera frame, Z > 0.

        Returns
        -------
        numpy.ndarray, shape (n, 2, 3)
            d(u, v)/d(X, Y, Z) per point, pixels per metre.
        """
    def sees(
        self,
        points_c: numpy.typing.ArrayLike,
        margin: typing.SupportsFloat | typing.SupportsIndex = 0.0,
    ) -> typing.Annotated[numpy.typing.NDArray[numpy.bool], "[m, 1]"]:
        """
        Per point in the camera frame: in front of the camera (Z > 0) and projecting into the image
        (false for a non-finite point). Throws ValueError for a non-finite margin.

        Parameters
        ----------
        points_c : array_like, shape (n, 3)
            Points in the camera frame, metres.
        margin : float, default 0.0
            Pixels the projection must keep from the border (as `in_view`).
        """
    def to_opencv(
        self,
    ) -> tuple[
        numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64], tuple[int, int]
    ]:
        """
        OpenCV's (K (3, 3), dist (5,), (8,) or (12,), (width, height)) of this camera.

        The inverse of from_opencv: cv2.projectPoints(points, rvec, tvec, K, dist) gives project's pixels.
        For a fisheye camera dist is (4,) and cv2.fisheye.projectPoints(points, rvec, tvec, K, dist,
        alpha=K[0, 1] / K[0, 0]) gives them (cv2.fisheye reads the skew from alpha, not from K).
        """
    def undistort(self, pixels: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Undistorted pixels (n, 2): K applied to normalize(pixels), the pixels a distortion-free
        camera with the same K would see (cv::undistortPoints with P = K). The identity without
        distortion.

        Parameters
        ----------
        pixels : array_like, shape (n, 2)
            Pixels as the image shows them.

        Returns
        -------
        numpy.ndarray, shape (n, 2)
            The pixels of a distortion-free camera with the same K: what the features take.

        Raises
        ------
        ValueError
            Wrong shape, NaN/inf, or a pixel where the model cannot be inverted.
        """
    @property
    def K(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The intrinsic matrix K = A of eq. (3).
        """
    @property
    def K_inverse(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        K^-1 in closed form.
        """
    @property
    def cx(self) -> float: ...
    @property
    def cy(self) -> float: ...
    @property
    def distortion(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Distortion coefficients in OpenCV's order, as many as the model uses: 5 (k1, k2, p1, p2, k3)
        unless k4-k6 are non-zero (8) or s1-s4 are (12). Zeros for a pinhole camera. For a fisheye
        camera its 4 coefficients k1..k4.
        """
    @property
    def fx(self) -> float: ...
    @property
    def fy(self) -> float: ...
    @property
    def has_distortion(self) -> bool:
        """
        True if any distortion coefficient is non-zero, and always for a fisheye camera (its image
        radius is theta_d, not tan theta, even with k = 0).
        """
    @property
    def height(self) -> int: ...
    @property
    def horizontal_fov(self) -> float:
        """
        Full horizontal and vertical fields of view (radians), for zero skew (a fisheye camera's
        through its model, each half at most max_angle()).
        """
    @property
    def max_angle(self) -> float:
        """
        The largest angle off the optical axis (radians, at most pi/2) up to which the fisheye
        model's theta_d grows: rays beyond it project nowhere. pi/2 for the pinhole model.
        """
    @property
    def model(self) -> str:
        """
        The lens model.
        """
    @property
    def skew(self) -> float: ...
    @property
    def vertical_fov(self) -> float:
        """
        Full vertical field of view, radians.
        """
    @property
    def width(self) -> int: ...

class PixelNoise:
    """
    Seeded noise on pixel coordinates.

    Adds independent noise to u and v of every pixel. The object owns its generator: the same
    seed and the same calls give the same noise, bit for bit.

    Parameters
    ----------
    kind : {'none', 'uniform', 'gaussian'}
    amplitude_u, amplitude_v : float
        Pixels (>= 0): half-width of the uniform noise, or standard deviation of the Gaussian.
    seed : int
        Seed of the object's own generator: the same seed gives the same noise, bit for bit.
    """
    @staticmethod
    def gaussian(
        sigma_u: typing.SupportsFloat | typing.SupportsIndex,
        sigma_v: typing.SupportsFloat | typing.SupportsIndex,
        seed: typing.SupportsIndex = 0,
    ) -> PixelNoise:
        """
        Gaussian noise with standard deviations (pixels, at most 1e6).

        Parameters
        ----------
        sigma_u, sigma_v : float
            Standard deviations of the noise on u and on v, pixels, in [0, 1e6].
        seed : int, default 0
            Seed of the object's own generator.
        """
    @staticmethod
    def none() -> PixelNoise:
        """
        No noise.
        """
    @staticmethod
    def uniform(
        half_width_u: typing.SupportsFloat | typing.SupportsIndex,
        half_width_v: typing.SupportsFloat | typing.SupportsIndex,
        seed: typing.SupportsIndex = 0,
    ) -> PixelNoise:
        """
        Uniform noise in [-half_width, half_width) on u and v (pixels, at most 1e6).

        Parameters
        ----------
        half_width_u, half_width_v : float
            Half-widths of the noise on u and on v, pixels, in [0, 1e6].
        seed : int, default 0
            Seed of the object's own generator.
        """
    def __copy__(self) -> PixelNoise: ...
    def __deepcopy__(self, memo: typing.Any) -> PixelNoise: ...
    def __getstate__(self) -> tuple: ...
    def __init__(
        self,
        kind: str,
        amplitude_u: typing.SupportsFloat | typing.SupportsIndex,
        amplitude_v: typing.SupportsFloat | typing.SupportsIndex,
        seed: typing.SupportsIndex = 0,
    ) -> None:
        """
        amplitude_u, amplitude_v in pixels (0 <= amplitude <= 1e6): half-width
        (uniform) or sigma (Gaussian). Throws ValueError naming the amplitude otherwise.
        """
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: typing.Any) -> None: ...
    def apply(self, pixels: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Noisy copy of `pixels` (n, 2).

        Parameters
        ----------
        pixels : array_like, shape (n, 2)
            Pixels (u, v); left unchanged (a copy is returned).
        """
    def reseed(self, seed: typing.SupportsIndex) -> None:
        """
        Restarts the generator from `seed`.

        Parameters
        ----------
        seed : int
            The generator's new seed (same seed, same noise from here on).
        """
    @property
    def amplitude_u(self) -> float: ...
    @property
    def amplitude_v(self) -> float: ...
    @property
    def kind(self) -> str: ...
    @property
    def seed(self) -> int: ...

class StereoRig:
    """
    Rectified parallel stereo rig with a cyclopean frame.

    The left camera is at x = -b/2 and the right one at x = +b/2 of the cyclopean frame (midpoint of
    the baseline, axes parallel to both cameras); both have the intrinsics of `camera`.

    Parameters
    ----------
    camera : Camera
        Intrinsics and image size shared by both cameras.
    baseline : float
        b, metres (> 0).
    """
    def __copy__(self) -> StereoRig: ...
    def __deepcopy__(self, memo: typing.Any) -> StereoRig: ...
    def __getstate__(self) -> tuple: ...
    def __init__(
        self, camera: Camera, baseline: typing.SupportsFloat | typing.SupportsIndex
    ) -> None:
        """
        `baseline` b in metres, > 0.
        """
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: typing.Any) -> None: ...
    def disparity_features(
        self, left: numpy.typing.ArrayLike, right: numpy.typing.ArrayLike
    ) -> numpy.typing.NDArray[numpy.float64]:
        """
        The disparity features of eq. (12), one row per point:
        ((u_l + u_r) / d, (v_l + v_r) / d, 1 / d) with d = u_l - u_r (pixels). Throws if d <= 0.

        Parameters
        ----------
        left, right : array_like, shape (n, 2)
            Pixels (u, v) of the same n points in the left and right images.
        """
    def project(
        self, points_c: numpy.typing.ArrayLike
    ) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        Left and right pixels (n, 2) of points (n, 3) in the cyclopean frame. Throws
        ValueError for non-finite points or points with Z <= 0.

        Parameters
        ----------
        points_c : array_like, shape (n, 3)

        Returns
        -------
        (left, right) : tuple of numpy.ndarray, each shape (n, 2)
        """
    def triangulate(
        self, left: numpy.typing.ArrayLike, right: numpy.typing.ArrayLike
    ) -> numpy.typing.NDArray[numpy.float64]:
        """
        Points (n, 3) in the cyclopean frame from left/right pixels: Z = a_u b / (u_l - u_r), with
        v taken as the mean of v_l and v_r. Throws ValueError if a disparity is <= 0.

        Parameters
        ----------
        left, right : array_like, shape (n, 2)
            Pixels (u, v) of the same n points in the left and right images.
        """
    @property
    def baseline(self) -> float: ...
    @property
    def cTl(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Pose of the left / right camera in the cyclopean frame: cTl, cTr (pure translations).
        """
    @property
    def cTr(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Pose (4, 4) of the right camera in the cyclopean frame.
        """
    @property
    def camera(self) -> Camera: ...
    @property
    def disparity_matrix(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The matrix A of eq. (14), so that the disparity features of eq. (12) are s_i = A p_i for
        points p_i in the cyclopean frame: A = diag(2, 2, 1) K / (b a_u).
        """

class FeatureBase:
    """
    Common state of every feature family.

    Base of the feature families: owns s, s*, e and L and their accessors. Not polymorphic:
    each family adds its own update(...) taking what its sensor measures.

    After update(...): value() s, desired() s*, error() e = s - s* (eq. 25), and the stacked
    interaction_matrix() L (dimension x 6) with s_dot = L v for the camera twist v = (v, omega) in
    the camera frame (m/s, rad/s).

    Notes
    -----
    The arrays (``value``, ``desired``, ``error``, ``interaction_matrix``) are copies.
    """
    def __repr__(self) -> str: ...
    @property
    def desired(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Desired feature vector s*.
        """
    @property
    def dimension(self) -> int:
        """
        Number of feature coordinates (rows of L); 0 until the desired value is set.
        """
    @property
    def error(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Error e = s - s*, eq. (25).
        """
    @property
    def has_desired(self) -> bool:
        """
        True once the desired value s* is set.
        """
    @property
    def has_value(self) -> bool:
        """
        True once update(...) has computed s, e and L.
        """
    @property
    def interaction_matrix(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Interaction matrix L (dimension() x 6) of the last update, camera-frame twist.
        """
    @property
    def value(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Current feature vector s (dimension()).
        """

class LinearPointFeatures(FeatureBase):
    """
    Point features s_i = A p_i, L_i = [-A, A [A^-1 s_i]x]: the base of PointsWithDepthFeatures (A =
    K), Points3DFeatures (A = I) and StereoDisparityFeatures (A of eq. 14).

    s = (A p_1, ..., A p_n), 3 coordinates per point, points p_i in the camera frame (metres).
    At least 3 points. No heap allocation per update once the number of points is set.
    """
    def __repr__(self) -> str: ...
    def set_desired_from_points(self, points_d: numpy.typing.ArrayLike) -> None:
        """
        Desired features of points (n, 3) in the desired camera frame (Z > 0).

        Parameters
        ----------
        points_d : array_like, shape (n, 3)
            Points in the desired camera frame, metres, Z > 0.

        Raises
        ------
        ValueError
            Wrong shape or number of points, NaN/inf, or a point at or behind the camera.
        """
    def update_from_points(self, points_c: numpy.typing.ArrayLike) -> None:
        """
        Ground truth: the features of points (n, 3) in the current camera frame (Z > 0).

        Parameters
        ----------
        points_c : array_like, shape (n, 3)
            Points in the current camera frame, metres, Z > 0.

        Raises
        ------
        ValueError
            Wrong shape or number of points, NaN/inf, or a point at or behind the camera.
        """
    @property
    def feature_matrix(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The matrix A with s_i = A p_i.
        """
    @property
    def point_count(self) -> int:
        """
        Number of points of the desired features.
        """
    @property
    def points(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The points p_i = A^-1 s_i (n, 3) of the current features (camera frame, metres); (0, 3)
        before the first update.
        """

class ImagePointFeatures(FeatureBase):
    """
    Image points in pixels, eq. (2): the classic IBVS feature.

    s = (u_1, v_1, ..., u_n, v_n) in pixels; L stacks the 2x6 blocks of eq. (2), evaluated at
    the current pixels and depth estimates, at the desired ones (L*, constant), or as the mean
    (L + L*) / 2, as chosen. At least 3 points.

    Per iteration: update(pixels, depths) then error() and interaction_matrix(); no heap
    allocation once the number of points is fixed by set_desired.
    Pixels here are undistorted pixels (Camera.undistort of what the image shows): the
    features keep only the camera's pinhole part (Camera.pinhole), docs/conventions.md.

    Parameters
    ----------
    camera : Camera
    interaction : {'current', 'desired', 'mean'}, default 'current'
        L at the current pixels and depths, at the desired ones (constant L*), or (L + L*) / 2.
    """
    def __copy__(self) -> typing.Any: ...
    def __deepcopy__(self, memo: typing.Any) -> typing.Any: ...
    def __init__(self, camera: Camera, interaction: str = "current") -> None: ...
    def __reduce__(self) -> tuple: ...
    def __repr__(self) -> str: ...
    def set_desired(self, pixels: numpy.typing.ArrayLike, depths: numpy.typing.ArrayLike) -> None:
        """
        Desired pixels (n, 2) and depths Z* (n,) (metres, > 0) of the points in the desired view.

        Parameters
        ----------
        pixels : array_like, shape (n, 2)
            (u, v) pixels of the n points.
        depths : array_like, shape (n,)
            Depth Z of each point in the camera frame, metres (> 0): an estimate in practice.

        Raises
        ------
        ValueError
            Wrong shapes, a number of points different from the desired features (or fewer than 3
            for set_desired), NaN/inf, or a depth <= 0.
        """
    def set_desired_from_points(self, points_d: numpy.typing.ArrayLike) -> None:
        """
        Desired features of points (n, 3) given in the desired camera frame.

        Parameters
        ----------
        points_d : array_like, shape (n, 3)
            Points in the desired camera frame, metres, Z > 0.

        Raises
        ------
        ValueError
            Wrong shape or number of points, NaN/inf, or a point at or behind the camera.
        """
    def update(self, pixels: numpy.typing.ArrayLike, depths: numpy.typing.ArrayLike) -> None:
        """
        Measured pixels (n, 2) and depth estimates Z (n,) (metres, > 0, used by L only).

        Parameters
        ----------
        pixels : array_like, shape (n, 2)
            (u, v) pixels of the n points.
        depths : array_like, shape (n,)
            Depth Z of each point in the camera frame, metres (> 0): an estimate in practice.

        Raises
        ------
        ValueError
            Wrong shapes, a number of points different from the desired features (or fewer than 3
            for set_desired), NaN/inf, or a depth <= 0.
        """
    def update_from_points(self, points_c: numpy.typing.ArrayLike) -> None:
        """
        Ground truth: the features of points (n, 3) in the current camera frame.

        Parameters
        ----------
        points_c : array_like, shape (n, 3)
            Points in the current camera frame, metres, Z > 0.

        Raises
        ------
        ValueError
            Wrong shape or number of points, NaN/inf, or a point at or behind the camera.
        """
    @property
    def camera(self) -> Camera:
        """
        The pinhole part of the camera the features were made with (Camera.pinhole): the
        features are of undistorted pixels, as a Servo measures them.
        """
    @property
    def interaction(self) -> str: ...
    @property
    def point_count(self) -> int:
        """
        Number of points of the desired features.
        """

class PointsWithDepthFeatures(LinearPointFeatures):
    """
    Pixels and depth, s_i = (u Z, v Z, Z) = K p_i, eq. (4); L of eqs. (5)/(6).

    s = (u_1 Z_1, v_1 Z_1, Z_1, ...) (pixel-metres and metres); L_i = [-K, K [K^-1 s_i]x],
    eq. (6). At least 3 points.
    Pixels here are undistorted pixels (Camera.undistort of what the image shows): the
    features keep only the camera's pinhole part (Camera.pinhole), docs/conventions.md.

    Parameters
    ----------
    camera : Camera
    """
    def __copy__(self) -> typing.Any: ...
    def __deepcopy__(self, memo: typing.Any) -> typing.Any: ...
    def __init__(self, camera: Camera) -> None: ...
    def __reduce__(self) -> tuple: ...
    def __repr__(self) -> str: ...
    def set_desired(self, pixels: numpy.typing.ArrayLike, depths: numpy.typing.ArrayLike) -> None:
        """
        Desired pixels (n, 2) and depths Z* (n,) (metres, > 0).

        Parameters
        ----------
        pixels : array_like, shape (n, 2)
            (u, v) pixels of the n points.
        depths : array_like, shape (n,)
            Depth Z of each point in the camera frame, metres (> 0): an estimate in practice.

        Raises
        ------
        ValueError
            Wrong shapes, a number of points different from the desired features (or fewer than 3
            for set_desired), NaN/inf, or a depth <= 0.
        """
    def update(self, pixels: numpy.typing.ArrayLike, depths: numpy.typing.ArrayLike) -> None:
        """
        Measured pixels (n, 2) and depth estimates Z (n,) (metres, > 0) of the points
        p_i = Z_i K^-1 (u_i, v_i, 1): s_i = A p_i (PointsWithDepthFeatures: (u_i Z_i, v_i Z_i, Z_i),
        eq. 4; Points3DFeatures: p_i, eq. 16).

        Parameters
        ----------
        pixels : array_like, shape (n, 2)
            (u, v) pixels of the n points.
        depths : array_like, shape (n,)
            Depth Z of each point in the camera frame, metres (> 0): an estimate in practice.

        Raises
        ------
        ValueError
            Wrong shapes, a number of points different from the desired features (or fewer than 3
            for set_desired), NaN/inf, or a depth <= 0.
        """
    @property
    def camera(self) -> Camera:
        """
        The pinhole part of the camera the features were made with (Camera.pinhole).
        """

class Points3DFeatures(LinearPointFeatures):
    """
    3D points in the camera frame, s_i = p_i; L_i = [-I, [p_i]x], eq. (16).

    s = (p_1, ..., p_n) in metres, camera frame; L_i = [-I, [p_i]x], eq. (16). At least 3
    points. The points come from a reconstruction (stereo triangulation, pose estimation:
    update_from_points) or from pixels and depth estimates (update).
    Pixels here are undistorted pixels (Camera.undistort of what the image shows): the
    features keep only the camera's pinhole part (Camera.pinhole), docs/conventions.md.

    Parameters
    ----------
    camera : Camera
      Used only to back-project pixels and depths (update / set_desired); update_from_points
      takes points from any reconstruction (triangulation, pose estimation).
    """
    def __copy__(self) -> typing.Any: ...
    def __deepcopy__(self, memo: typing.Any) -> typing.Any: ...
    def __init__(self, camera: Camera) -> None:
        """
        `camera` is used only to back-project pixels in update / set_desired.
        """
    def __reduce__(self) -> tuple: ...
    def __repr__(self) -> str: ...
    def set_desired(self, pixels: numpy.typing.ArrayLike, depths: numpy.typing.ArrayLike) -> None:
        """
        Desired pixels (n, 2) and depths Z* (n,) (metres, > 0).

        Parameters
        ----------
        pixels : array_like, shape (n, 2)
            (u, v) pixels of the n points.
        depths : array_like, shape (n,)
            Depth Z of each point in the camera frame, metres (> 0): an estimate in practice.

        Raises
        ------
        ValueError
            Wrong shapes, a number of points different from the desired features (or fewer than 3
            for set_desired), NaN/inf, or a depth <= 0.
        """
    def update(self, pixels: numpy.typing.ArrayLike, depths: numpy.typing.ArrayLike) -> None:
        """
        Measured pixels (n, 2) and depth estimates Z (n,) (metres, > 0) of the points
        p_i = Z_i K^-1 (u_i, v_i, 1): s_i = A p_i (PointsWithDepthFeatures: (u_i Z_i, v_i Z_i, Z_i),
        eq. 4; Points3DFeatures: p_i, eq. 16).

        Parameters
        ----------
        pixels : array_like, shape (n, 2)
            (u, v) pixels of the n points.
        depths : array_like, shape (n,)
            Depth Z of each point in the camera frame, metres (> 0): an estimate in practice.

        Raises
        ------
        ValueError
            Wrong shapes, a number of points different from the desired features (or fewer than 3
            for set_desired), NaN/inf, or a depth <= 0.
        """
    @property
    def camera(self) -> Camera:
        """
        The pinhole part of the camera the features were made with (Camera.pinhole).
        """

class StereoImagePointFeatures(FeatureBase):
    """
    Left and right pixels of every point, for the rig's cyclopean frame.

    s = (u_l1, v_l1, u_r1, v_r1, ..., u_ln, v_ln, u_rn, v_rn) in pixels. Each camera's 2x6
    block of eq. (2), evaluated with the depth Z = a_u b / (u_l - u_r) from the disparity, is
    moved to the cyclopean frame c: L_i = [L_l twist_transform(lTc); L_r twist_transform(rTc)],
    with lTc = cTl^-1, rTc = cTr^-1. L is for the cyclopean twist. At least 3 points. As for
    ImagePointFeatures, L can be the current one, the desired one or the mean.

    Parameters
    ----------
    rig : StereoRig
    interaction : {'current', 'desired', 'mean'}, default 'current'
    """
    def __copy__(self) -> typing.Any: ...
    def __deepcopy__(self, memo: typing.Any) -> typing.Any: ...
    def __init__(self, rig: StereoRig, interaction: str = "current") -> None: ...
    def __reduce__(self) -> tuple: ...
    def __repr__(self) -> str: ...
    def set_desired(self, left: numpy.typing.ArrayLike, right: numpy.typing.ArrayLike) -> None:
        """
        Desired left and right pixels (n, 2) each; the disparity u_l - u_r must be > 0.

        Parameters
        ----------
        left, right : array_like, shape (n, 2) each
            Left and right pixels of the n points, matched row by row; u_l - u_r > 0.

        Raises
        ------
        ValueError
            Wrong shapes or numbers of points, NaN/inf, or a disparity u_l - u_r <= 0.
        """
    def set_desired_from_points(self, points_d: numpy.typing.ArrayLike) -> None:
        """
        Desired features of points (n, 3) in the desired cyclopean frame.

        Parameters
        ----------
        points_d : array_like, shape (n, 3)
            Points in the desired camera frame, metres, Z > 0.

        Raises
        ------
        ValueError
            Wrong shape or number of points, NaN/inf, or a point at or behind the camera.
        """
    def update(self, left: numpy.typing.ArrayLike, right: numpy.typing.ArrayLike) -> None:
        """
        Measured left and right pixels (n, 2) each, matched row by row; u_l - u_r > 0.

        Parameters
        ----------
        left, right : array_like, shape (n, 2) each
            Left and right pixels of the n points, matched row by row; u_l - u_r > 0.

        Raises
        ------
        ValueError
            Wrong shapes or numbers of points, NaN/inf, or a disparity u_l - u_r <= 0.
        """
    def update_from_points(self, points_c: numpy.typing.ArrayLike) -> None:
        """
        Ground truth: the features of points (n, 3) in the current cyclopean frame.

        Parameters
        ----------
        points_c : array_like, shape (n, 3)
            Points in the current camera frame, metres, Z > 0.

        Raises
        ------
        ValueError
            Wrong shape or number of points, NaN/inf, or a point at or behind the camera.
        """
    @property
    def interaction(self) -> str: ...
    @property
    def point_count(self) -> int: ...
    @property
    def rig(self) -> StereoRig: ...

class StereoDisparityFeatures(LinearPointFeatures):
    """
    Stereo disparity features, eq. (12): s_i = A p_i (A of eq. 14), L of eq. (15).

    s_i = ((u_l + u_r) / d, (v_l + v_r) / d, 1 / d), d = u_l - u_r (pixels), eq. (12), which
    equals A p_i for the point p_i in the cyclopean frame, A = StereoRig.disparity_matrix(),
    eqs. (13)-(14); L_i = [-A, A [A^-1 s_i]x], eq. (15), for the cyclopean twist. No depth
    estimate is needed. At least 3 points.

    Parameters
    ----------
    rig : StereoRig
    """
    def __copy__(self) -> typing.Any: ...
    def __deepcopy__(self, memo: typing.Any) -> typing.Any: ...
    def __init__(self, rig: StereoRig) -> None: ...
    def __reduce__(self) -> tuple: ...
    def __repr__(self) -> str: ...
    def set_desired(self, left: numpy.typing.ArrayLike, right: numpy.typing.ArrayLike) -> None:
        """
        Desired left and right pixels (n, 2) each; u_l - u_r > 0.

        Parameters
        ----------
        left, right : array_like, shape (n, 2) each
            Left and right pixels of the n points, matched row by row; u_l - u_r > 0.

        Raises
        ------
        ValueError
            Wrong shapes or numbers of points, NaN/inf, or a disparity u_l - u_r <= 0.
        """
    def update(self, left: numpy.typing.ArrayLike, right: numpy.typing.ArrayLike) -> None:
        """
        Measured left and right pixels (n, 2) each, matched row by row; u_l - u_r > 0.

        Parameters
        ----------
        left, right : array_like, shape (n, 2) each
            Left and right pixels of the n points, matched row by row; u_l - u_r > 0.

        Raises
        ------
        ValueError
            Wrong shapes or numbers of points, NaN/inf, or a disparity u_l - u_r <= 0.
        """
    @property
    def rig(self) -> StereoRig: ...

class PoseFeatureBase(FeatureBase):
    """
    6-D pose features with a closed-form inverse of L.

    A 6-dimensional feature computed from an (estimated) pose cTo of the object in the current
    camera frame and the desired pose dTo. After update(cTo): value(), error(),
    interaction_matrix() (6x6, camera-frame twist) and interaction_matrix_inverse(), its exact
    inverse in closed form, for ControlLaw.compute_with_inverse. No heap allocation per update.
    """
    def __repr__(self) -> str: ...
    @property
    def dTo(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The desired pose dTo of the object in the desired camera frame.
        """
    @property
    def interaction_matrix_inverse(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The closed-form inverse of interaction_matrix() (6x6).
        """

class PoseFpFeatures(PoseFeatureBase):
    """
    The object pose in the paper's frame F_p, eqs. (21)-(24).

    F_p is rigidly attached to the camera with cTp = dTo (eq. 21). The feature is the object
    pose pTo = dTo^-1 cTo (eq. 22): s = (p_p_o, u theta) with u theta of pRo (eqs. 23-24), and
    s* = 0. With respect to the twist expressed in F_p, L_s is eq. (74):
    [[-I, [p_p_o]x], [0, -L_omega]] (L_omega eq. 76), with the exact inverse eq. (78).
    interaction_matrix() is for the camera twist: L = L_s twist_transform(pTc), pTc = dTo^-1,
    and interaction_matrix_inverse() = twist_transform(cTp) L_s^-1, so that
    -lambda L^-1 e is the camera-frame law of eqs. (31)-(32) (see pose_fp_screw).

    Parameters
    ----------
    dTo : array_like, shape (4, 4)
        The desired pose dTo of the object in the desired camera frame.
    """
    def __copy__(self) -> typing.Any: ...
    def __deepcopy__(self, memo: typing.Any) -> typing.Any: ...
    def __init__(self, dTo: numpy.typing.ArrayLike) -> None:
        """
        `dTo`: desired pose of the object in the desired camera frame.
        """
    def __reduce__(self) -> tuple: ...
    def __repr__(self) -> str: ...
    def update(self, cTo: numpy.typing.ArrayLike) -> None:
        """
        The (estimated) pose cTo of the object in the current camera frame.

        Parameters
        ----------
        cTo : array_like, shape (4, 4)
            The (estimated) pose cTo of the object in the current camera frame.

        Raises
        ------
        ValueError
            Wrong shape, NaN/inf, or a rotation block that is not a rotation.
        """
    @property
    def interaction_matrix_fp(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        L_s of eq. (74) (twist in F_p) of the last update.
        """
    @property
    def interaction_matrix_fp_inverse(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        L_s^-1 of eq. (78) (twist in F_p) of the last update.
        """
    @property
    def pTo(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        pTo = dTo^-1 cTo of the last update, eq. (22).
        """

class PbvsCameraPoseFeatures(PoseFeatureBase):
    """
    Classic PBVS on the camera pose: s = (d_t_c, u theta of dRc), s* = 0.

    With dTc = dTo cTo^-1 (pose of the current camera in the desired camera frame):
    s = (d_t_c, u theta of dRc), s* = 0. Since d(d_t_c)/dt = dRc v and
    d(u theta)/dt = L_omega(u theta)^t omega (dRc_dot = dRc [omega]x),
    L = [[dRc, 0], [0, L_omega^t]], L^-1 = [[dRc^t, 0], [0, L_omega^-t]]. Under
    v = -lambda L^-1 e the camera origin moves on the straight line to the desired one (in the
    desired frame, hence in the world).

    Parameters
    ----------
    dTo : array_like, shape (4, 4)
    """
    def __copy__(self) -> typing.Any: ...
    def __deepcopy__(self, memo: typing.Any) -> typing.Any: ...
    def __init__(self, dTo: numpy.typing.ArrayLike) -> None: ...
    def __reduce__(self) -> tuple: ...
    def __repr__(self) -> str: ...
    def update(self, cTo: numpy.typing.ArrayLike) -> None:
        """
        The (estimated) pose cTo of the object in the current camera frame.

        Parameters
        ----------
        cTo : array_like, shape (4, 4)
            The (estimated) pose cTo of the object in the current camera frame.

        Raises
        ------
        ValueError
            Wrong shape, NaN/inf, or a rotation block that is not a rotation.
        """
    @property
    def dTc(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        dTc = dTo cTo^-1 of the last update.
        """

class TwoAndHalfDFeatures(PoseFeatureBase):
    """
    2 1/2 D visual servoing (Malis, Chaumette and Boudet 1999).

    s = (x, y, log Z, u theta) with (x, y) = (X / Z, Y / Z) the normalized image coordinates and
    Z the depth of a reference point p (the target centroid by default) in the current camera
    frame, and u theta of the rotation c*Rc = dRo cRo^t of the current camera frame in the
    desired one; s* = (x*, y*, log Z*, 0), so e = (x - x*, y - y*, log(Z / Z*), u theta).
    For the camera twist (v, omega) the interaction matrix is block triangular, ::

        L = [[A / Z, B], [0, L_w]],  A = [[-1, 0, x], [0, -1, y], [0, 0, -1]],
        B = [[x y, -(1 + x^2), y], [1 + y^2, -x y, -x], [-y, x, 0]],  L_w = L_omega(u theta)^t,

    (L_omega of eq. 76: d(u theta)/dt = L_omega^t omega for c*Rc), with the closed-form inverse ::

        L^-1 = [[Z A^-1, -Z A^-1 B L_w^-1], [0, L_w^-1]],  A^-1 = [[-1, 0, -x], [0, -1, -y], [0, 0,
        -1]].

    Under v = -lambda L^-1 e every component of e decays as exp(-lambda t) (continuous time): the
    reference point moves on a straight line in the image and the rotation keeps a fixed axis.
    No heap allocation per update.

    Parameters
    ----------
    dTo : array_like, shape (4, 4)
        The desired pose dTo of the object in the desired camera frame.
    reference_o : array_like, shape (3,), default (0, 0, 0)
        The reference point in the object frame, metres (the centroid of a centred target).
    """
    def __copy__(self) -> typing.Any: ...
    def __deepcopy__(self, memo: typing.Any) -> typing.Any: ...
    def __init__(
        self, dTo: numpy.typing.ArrayLike, reference_o: numpy.typing.ArrayLike = ...
    ) -> None:
        """
        `dTo`: desired pose of the object in the desired camera frame; `reference_o`: the
        reference point in the object frame (metres), in front of the desired camera.
        """
    def __reduce__(self) -> tuple: ...
    def __repr__(self) -> str: ...
    def update(self, cTo: numpy.typing.ArrayLike) -> None:
        """
        From the (estimated) pose cTo of the object in the current camera frame.

        Parameters
        ----------
        cTo : array_like, shape (4, 4)
            The (estimated) pose cTo of the object in the current camera frame.

        Raises
        ------
        ValueError
            Wrong shape, NaN/inf, or a rotation block that is not a rotation.
        """
    def update_from_ratio(
        self,
        x: typing.SupportsFloat | typing.SupportsIndex,
        y: typing.SupportsFloat | typing.SupportsIndex,
        depth_ratio: typing.SupportsFloat | typing.SupportsIndex,
        dRc: numpy.typing.ArrayLike,
    ) -> None:
        """
        From what a homography between the current and desired images gives (no 3D model, Malis
        et al. 1999): the normalized coordinates (x, y) of the reference point, the depth ratio
        rho = Z / Z* (> 0) and the rotation dRc = c*Rc. The depth Z = rho Z* of L uses the
        desired depth Z* of the constructor.

        Parameters
        ----------
        x, y : float
            Normalized coordinates of the reference point in the current image.
        depth_ratio : float
            rho = Z / Z*, > 0.
        dRc : array_like, shape (3, 3)
            Rotation of the current camera frame in the desired camera frame.
        """
    @property
    def depth(self) -> float:
        """
        Depth Z of the reference point at the last update (metres).
        """
    @property
    def desired_depth(self) -> float:
        """
        Z* of the reference point, metres.
        """
    @property
    def reference_o(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The reference point in the object frame and its desired depth Z* (metres).
        """

class PbvsObjectPoseFeatures(PoseFeatureBase):
    """
    Object pose in the camera frame, eq. (29).

    s = (c_p_o, u_c theta_c) with u_c theta_c of cRo, s* = (d_p_o, u_d theta_d) of dRo, so
    e = (c_p_o - d_p_o, u_c theta_c - u_d theta_d), eq. (29). With cRo_dot = -[omega]x cRo,
    L = [[-I, [c_p_o]x], [0, -L_omega(u_c theta_c)]] and
    L^-1 = [[-I, -[c_p_o]x L_omega^-1], [0, -L_omega^-1]]. The rotation vector then follows
    eq. (30), whose axis generally changes (Section 3.4).

    Parameters
    ----------
    dTo : array_like, shape (4, 4)
    """
    def __copy__(self) -> typing.Any: ...
    def __deepcopy__(self, memo: typing.Any) -> typing.Any: ...
    def __init__(self, dTo: numpy.typing.ArrayLike) -> None: ...
    def __reduce__(self) -> tuple: ...
    def __repr__(self) -> str: ...
    def update(self, cTo: numpy.typing.ArrayLike) -> None:
        """
        The (estimated) pose cTo of the object in the current camera frame.

        Parameters
        ----------
        cTo : array_like, shape (4, 4)
            The (estimated) pose cTo of the object in the current camera frame.

        Raises
        ------
        ValueError
            Wrong shape, NaN/inf, or a rotation block that is not a rotation.
        """

class DegenerateFeature(ValueError):
    pass

class PolarPointFeatures(FeatureBase):
    """
    Image points in polar coordinates about the principal point.

    s = (rho_1, theta_1, ..., rho_n, theta_n), radii in normalized units, angles in radians in
    (-pi, pi]. The angular errors are differences of angles: each theta_i - theta_i* is taken on
    the branch within pi of the circular mean of all of them, so that a rotation of the whole
    image (also one of 180 degrees, where the nearest branch is ambiguous) gives one consistent
    error for every point. L stacks polar_point_interaction at the current points and depth
    estimates, at the desired ones (constant L*), or the mean (L + L*) / 2. At least 3 points.

    A point at the principal point (rho < minimum_radius(), normalized units) has no angle:
    set_desired and update then throw DegenerateFeature (a ValueError) naming the
    pixels; a Servo task reports it as the status "singular", never NaN. No heap allocation per
    update once the number of points is set by set_desired.

    Parameters
    ----------
    camera : Camera
    interaction : {'current', 'desired', 'mean'}, default 'current'
      L at the current features and depths, at the desired ones (constant L*), or (L + L*) / 2.

    Notes
    -----
    A point at the principal point (rho < minimum_radius, normalized units) has no angle:
    set_desired / update raise DegenerateFeature (a ValueError); in a Servo task or a simulate run
    it is the status 'singular'.
    """

    minimum_radius: typing.ClassVar[float] = 1e-09
    def __copy__(self) -> typing.Any: ...
    def __deepcopy__(self, memo: typing.Any) -> typing.Any: ...
    def __init__(self, camera: Camera, interaction: str = "current") -> None: ...
    def __reduce__(self) -> tuple: ...
    def __repr__(self) -> str: ...
    def set_desired(self, pixels: numpy.typing.ArrayLike, depths: numpy.typing.ArrayLike) -> None:
        """
        Desired pixels (n, 2) and depths Z* (n,) (metres, > 0) of the points in the desired view.

        Parameters
        ----------
        pixels : array_like, shape (n, 2)
            (u, v) pixels of the n points.
        depths : array_like, shape (n,)
            Depth Z of each point in the camera frame, metres (> 0): an estimate in practice.

        Raises
        ------
        DegenerateFeature
            (a ValueError) The feature is undefined at this configuration (see the class).
        ValueError
            Wrong shapes, a number of points different from the desired features (or fewer than 3
            for set_desired), NaN/inf, or a depth <= 0.
        """
    def set_desired_from_points(self, points_d: numpy.typing.ArrayLike) -> None:
        """
        Desired features of points (n, 3) given in the desired camera frame.

        Parameters
        ----------
        points_d : array_like, shape (n, 3)
            Points in the desired camera frame, metres, Z > 0.

        Raises
        ------
        DegenerateFeature
            (a ValueError) The feature is undefined at this configuration.
        ValueError
            Wrong shape or number of points, NaN/inf, or a point at or behind the camera.
        """
    def update(self, pixels: numpy.typing.ArrayLike, depths: numpy.typing.ArrayLike) -> None:
        """
        Measured pixels (n, 2) and depth estimates Z (n,) (metres, > 0, used by L only).

        Parameters
        ----------
        pixels : array_like, shape (n, 2)
            (u, v) pixels of the n points.
        depths : array_like, shape (n,)
            Depth Z of each point in the camera frame, metres (> 0): an estimate in practice.

        Raises
        ------
        DegenerateFeature
            (a ValueError) The feature is undefined at this configuration (see the class).
        ValueError
            Wrong shapes, a number of points different from the desired features (or fewer than 3
            for set_desired), NaN/inf, or a depth <= 0.
        """
    def update_from_points(self, points_c: numpy.typing.ArrayLike) -> None:
        """
        Ground truth: the features of points (n, 3) in the current camera frame.

        Parameters
        ----------
        points_c : array_like, shape (n, 3)
            Points in the current camera frame, metres, Z > 0.

        Raises
        ------
        DegenerateFeature
            (a ValueError) The feature is undefined at this configuration.
        ValueError
            Wrong shape or number of points, NaN/inf, or a point at or behind the camera.
        """
    @property
    def camera(self) -> Camera:
        """
        The pinhole part of the camera the features were made with (Camera.pinhole): the
        features are of undistorted pixels, as a Servo measures them.
        """
    @property
    def interaction(self) -> str: ...
    @property
    def point_count(self) -> int: ...

class PartitionedIbvsFeatures(FeatureBase):
    """
    Partitioned IBVS of Corke and Hutchinson 2001 (IEEE T-RA 17(4), Sec. III).

    s = (u_1, v_1, ..., u_n, v_n, theta_z, ln sigma): the pixels of the n points, then

    - theta_z = atan2(y_j - y_i, x_j - x_i), the angle of the directed segment from point i to
      point j in normalized coordinates, (i, j) the longest segment of the desired image (fixed
      at set_desired; Corke and Hutchinson choose the longest segment for conditioning); its
      error is taken in (-pi, pi];
    - ln sigma, sigma^2 the area of the convex hull of the normalized points (the feature
      polygon: order-free, also for non-coplanar targets).

    L ((2n + 2) x 6) is the true interaction matrix: eq. (2) for the pixels, and the rows of
    theta_z and ln sigma from those of the points (chain rule), checked by finite differences.

    The law: with the z motion prescribed as v_z = -lambda e_sigma / L*_sigma,vz and
    omega_z = -lambda e_theta / L*_theta,wz (L* at the desired pose: about 1 / Z* and -1, so that
    v_z = lambda Z* ln(sigma* / sigma) and omega_z = lambda (theta_z - theta_z*), the gamma's of
    Corke and Hutchinson chosen for a first-order decay at rate lambda), the other four
    components are r_xy = -lambda J_xy^+ (e_points - J_z r_z / (-lambda)). control_matrix() A and
    control_error() b are built so that the usual law v = -lambda A^+ b (ControlLaw.compute)
    gives exactly this twist: A = [[J_xy, 0], [0, c I_2]] and b = [e_points - J_z x_z; c x_z]
    (x_z the raw z components, c = ||J_xy||_F / 2 a scale that keeps A's conditioning that of
    J_xy). With an adaptive gain, lambda is evaluated at ||b||. ControlLaw.compute_partitioned
    (a Servo's path) gives the same twist faster, from the 4 columns of J_xy alone.

    Limit, measured (visualservo.perturbations.partitioned_lateral_offset): on a rotation about
    the optical axis the centred path is unstable sideways. A 0.2 m square 0.6 m ahead, lambda =
    0.5, dt = 0.04 s, its centre 1 mm off the rotation axis: the camera swings sideways 0.010,
    0.043, 0.135, 0.225, 0.388 and 0.460 m at 30, 40, 50, 60, 90 and 120 deg, and from 140 deg
    the run ends max_time (30 s); 0.1 mm off the axis, still 0.127 m at 60 deg and 0.359 m at 90;
    centred, round-off alone gives 0.19 m at 150 deg. Onset (a swing of 100 times a 1 mm offset):
    between 40 and 50 deg. The swing comes from the x-y part: J_xy^+ acts on the point errors
    left by the linearized z motion. Rotating the current points by -e_theta and scaling them by
    sigma* / sigma about the principal point before that part removes it (below 1e-4 m from 60 to
    180 deg in a numpy version of the law); the class does not do it.

    Degenerate configurations (collinear points: no polygon area; two points of the segment
    coincide) throw DegenerateFeature (a ValueError) naming the pixels; a Servo task
    reports it as the status "singular". No heap allocation per update
    once the number of points is set by set_desired.

    Parameters
    ----------
    camera : Camera

    Notes
    -----
    Collinear image points (no polygon area) raise DegenerateFeature (a ValueError); in a Servo
    task or a simulate run it is the status 'singular'. The camera does not retreat on the
    optical-axis rotation tasks (tests: at most 0.35 mm against 5 cm to unbounded for classic IBVS).
    """
    def __copy__(self) -> typing.Any: ...
    def __deepcopy__(self, memo: typing.Any) -> typing.Any: ...
    def __init__(self, camera: Camera) -> None: ...
    def __reduce__(self) -> tuple: ...
    def __repr__(self) -> str: ...
    def set_desired(self, pixels: numpy.typing.ArrayLike, depths: numpy.typing.ArrayLike) -> None:
        """
        Desired pixels (n, 2) and depths Z* (n,) (metres, > 0). At least 3 points.

        Parameters
        ----------
        pixels : array_like, shape (n, 2)
            (u, v) pixels of the n points.
        depths : array_like, shape (n,)
            Depth Z of each point in the camera frame, metres (> 0): an estimate in practice.

        Raises
        ------
        DegenerateFeature
            (a ValueError) The feature is undefined at this configuration (see the class).
        ValueError
            Wrong shapes, a number of points different from the desired features (or fewer than 3
            for set_desired), NaN/inf, or a depth <= 0.
        """
    def set_desired_from_points(self, points_d: numpy.typing.ArrayLike) -> None:
        """
        Desired features of points (n, 3) given in the desired camera frame.

        Parameters
        ----------
        points_d : array_like, shape (n, 3)
            Points in the desired camera frame, metres, Z > 0.

        Raises
        ------
        DegenerateFeature
            (a ValueError) The feature is undefined at this configuration.
        ValueError
            Wrong shape or number of points, NaN/inf, or a point at or behind the camera.
        """
    def update(self, pixels: numpy.typing.ArrayLike, depths: numpy.typing.ArrayLike) -> None:
        """
        Measured pixels (n, 2) and depth estimates Z (n,) (metres, > 0, used by L only).

        Parameters
        ----------
        pixels : array_like, shape (n, 2)
            (u, v) pixels of the n points.
        depths : array_like, shape (n,)
            Depth Z of each point in the camera frame, metres (> 0): an estimate in practice.

        Raises
        ------
        DegenerateFeature
            (a ValueError) The feature is undefined at this configuration (see the class).
        ValueError
            Wrong shapes, a number of points different from the desired features (or fewer than 3
            for set_desired), NaN/inf, or a depth <= 0.
        """
    def update_from_points(self, points_c: numpy.typing.ArrayLike) -> None:
        """
        Ground truth: the features of points (n, 3) in the current camera frame.

        Parameters
        ----------
        points_c : array_like, shape (n, 3)
            Points in the current camera frame, metres, Z > 0.

        Raises
        ------
        DegenerateFeature
            (a ValueError) The feature is undefined at this configuration.
        ValueError
            Wrong shape or number of points, NaN/inf, or a point at or behind the camera.
        """
    @property
    def area(self) -> float:
        """
        Current polygon area sigma^2 (normalized units) and its desired value.
        """
    @property
    def camera(self) -> Camera:
        """
        The pinhole part of the camera the features were made with (Camera.pinhole): the
        features are of undistorted pixels, as a Servo measures them.
        """
    @property
    def control_error(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        b, shape (2n + 2,).
        """
    @property
    def control_matrix(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        A ((2n + 2) x 6) and b (2n + 2) of the partitioned law, v = -lambda A^+ b.
        """
    @property
    def desired_area(self) -> float: ...
    @property
    def hull_size(self) -> int:
        """
        Number of vertices of the current convex hull.
        """
    @property
    def point_count(self) -> int: ...
    @property
    def segment(self) -> tuple[int, int]:
        """
        Indices (i, j) of the directed segment of theta_z.
        """

class PointMomentFeatures(FeatureBase):
    """
    Discrete image moments of a point set (Tahri and Chaumette 2005, IEEE T-RO 21(6)), with the
    invariants and orientations for symmetric objects.

    s = (x_n, y_n, a_n, s_4, s_5, alpha) from the centred moments mu_ij = sum_k X_k^i Y_k^j of
    the n normalized points (X_k = x_k - x_g, Y_k = y_k - y_g), or the complex moments
    c_pq = sum_k z_k^p conj(z_k)^q, z_k = X_k + i Y_k (Chaumette 2004, IEEE T-RO 20(4), and
    Tahri and Chaumette 2005 build their invariants from the same moments):

    - centroid x_g = m_10 / n, y_g = m_01 / n; a = mu_20 + mu_02 (m_00 = n is constant for
      points, so a replaces the area of the region case);
    - a_n = Z* sqrt(a* / a), x_n = a_n x_g, y_n = a_n y_g (Z* the mean desired depth, the depth
      of the desired plane when it is parallel to the image plane): then x_n, y_n, a_n move as
      -v_x, -v_y, -v_z for such a plane;
    - asymmetric invariants (Tahri and Chaumette's): s_4 = P_x = I_1 / I_3^2 and
      s_5 = P_y = I_2 / I_3^3, I_1 = (mu_20 - mu_02)^2 + 4 mu_11^2 = ``|c_20|^2``,
      I_2 = (mu_03 - 3 mu_21)^2 + (mu_30 - 3 mu_12)^2 = ``|c_30|^2``, I_3 = a: invariant to image
      translation, rotation and scale;
    - symmetric invariants: s_4 + i s_5 = S = w exp(-i k alpha) / a^(3/2), a third-order
      moment seen in the frame of the orientation: w = c_30 with k = 4 (alpha modulo pi or
      pi / 2) or k = 3 (full-turn alpha); with the orientation c_30 (3-fold symmetric sets,
      whose c_30 does not vanish and ``|c_30|`` / a^(3/2) is stationary) w = c_21, k = 0 (or 1 for
      a full-turn alpha). Invariant to translation and scale, and to rotation when k equals the
      harmonic of w (3 for c_30, 1 for c_21); otherwise S turns as exp(i (3 - k) angle) or
      exp(i (1 - k) angle). The idea is Tahri and Chaumette's S_x, S_y for symmetric objects
      (third-order moments combined with the second-order orientation, which vanish for a
      centrally symmetric set and move at first order with omega_x, omega_y, where P_x, P_y
      are stationary); this form (valid with any of the orientations) is ours, as only
      descriptions of their definition could be read;
    - alpha = arg(o) / h, o the orientation moment of MomentOrientation (c_20, h = 2: the
      alpha = atan2(2 mu_11, mu_20 - mu_02) / 2 of the paper; c_30, h = 3; c_40, h = 4), defined
      modulo 2 pi / h. When the desired set's c_21 = sum z ``|z|^2`` is not negligible
      (``|c_21|`` >= 0.05 sum ``|z|^3``, a set without central symmetry) alpha is made a full-turn
      angle: of its h branches alpha + 2 pi j / h, the one for which c_21 exp(-i alpha) is
      nearest the desired one in direction (ViSP's vpMomentAlpha resolves alpha from the
      third-order moments of a reference in the same spirit; this rule is ours). The error on
      alpha is taken modulo its period, in (-period / 2, period / 2].

    The choices are the data's unless set (constructor): with r_2 = ``|c_20|`` / a,
    r_3 = ``|c_30|`` / sum ``|z|^3`` and r_4 = ``|c_40|`` / sum ``|z|^4`` (each in [0, 1], 1 for points on a
    line or a regular 4-gon) of the desired points, the orientation is c_20 if r_2 >= 0.2, else
    c_40 if r_4 >= 0.2, else c_30 if r_3 >= 0.2, else the strongest of the three if it exceeds
    1e-6 (else DegenerateFeature: no orientation from moments up to order 4, e.g. a regular
    pentagon seen fronto-parallel); c_40 before c_30 because the tetrahedron's c_30 vanishes
    where it is seen along a 2-fold axis (the initial poses of Tables 1 and 2); the invariants are
    P_x, P_y if r_2 >= 0.2 and r_3 >= 0.2 (the gradients of P_x and P_y are proportional to c_20 and
    c_30), else S_x, S_y. So a square seen fronto-parallel (c_20 = c_30 = 0) gets alpha from c_40
    and S from c_30, the tetrahedron (nearly isotropic second-order moments, eq. 52 of the
    reproduced paper) alpha from c_40 and S; a set without symmetry keeps the paper's features. The
    point-set symmetry is a symmetry of every such feature: a square turned by 90 degrees about the
    optical axis, or the tetrahedron by 180, gives the same s.

    L (6 x 6) is exact for any point set: the chain rule from the point velocities of eq. (2),
    each point at its own depth (a non-coplanar target), or at the depth of a plane
    1/Z = A x + B y + C (the coplanar case of Tahri and Chaumette, update_with_plane). For a
    plane parallel to the image plane its first three columns are [-I_3; 0] and its last
    (y_n, -x_n, 0, 0, 0, -1) whenever s_4, s_5 are rotation invariant or vanish (the P
    invariants; S = 0 at a symmetric desired pose): L is block-triangular, [[-I, B], [0, C]].

    Limits: at least 3 points. Coincident points, or an orientation moment o that vanishes
    (``|o|^2`` <= 1e-12 a^h, e.g. c_20 of a square seen fronto-parallel when the orientation is set
    to "second"), throw DegenerateFeature (a ValueError; a Servo task reports the
    status "singular"). No heap allocation per update once the number of points is set.

    Parameters
    ----------
    camera : Camera
    orientation : {'auto', 'second', 'third', 'fourth'}, default 'auto'
      The complex moment c_20, c_30 or c_40 of alpha; 'auto': chosen from the desired points.
    invariants : {'auto', 'asymmetric', 'symmetric'}, default 'auto'
      (P_x, P_y) of Tahri and Chaumette or (S_x, S_y) from c_30; 'auto': chosen from the desired
      points.

    Notes
    -----
    Coincident points, or an orientation moment that vanishes (e.g. c_20 of a square seen
    fronto-parallel with orientation='second'; no moment up to order 4 with 'auto') raise
    DegenerateFeature (a ValueError; in a run the status 'singular'). Six features of 2n point
    coordinates do not determine the pose globally: from large tilts a servo can converge to another
    pose with the same moments (see the tests), and a symmetric target's symmetry is one of s.
    """
    def __copy__(self) -> typing.Any: ...
    def __deepcopy__(self, memo: typing.Any) -> typing.Any: ...
    def __init__(self, camera: Camera, orientation: str = "auto", invariants: str = "auto") -> None:
        """
        The orientation and the invariants: chosen from the desired points by set_desired (auto)
        or the given ones.
        """
    def __reduce__(self) -> tuple: ...
    def __repr__(self) -> str: ...
    def set_desired(self, pixels: numpy.typing.ArrayLike, depths: numpy.typing.ArrayLike) -> None:
        """
        Desired pixels (n, 2) and depths Z* (n,) (metres, > 0). At least 3 points.

        Parameters
        ----------
        pixels : array_like, shape (n, 2)
            (u, v) pixels of the n points.
        depths : array_like, shape (n,)
            Depth Z of each point in the camera frame, metres (> 0): an estimate in practice.

        Raises
        ------
        DegenerateFeature
            (a ValueError) The feature is undefined at this configuration (see the class).
        ValueError
            Wrong shapes, a number of points different from the desired features (or fewer than 3
            for set_desired), NaN/inf, or a depth <= 0.
        """
    def set_desired_from_points(self, points_d: numpy.typing.ArrayLike) -> None:
        """
        Desired features of points (n, 3) given in the desired camera frame.

        Parameters
        ----------
        points_d : array_like, shape (n, 3)
            Points in the desired camera frame, metres, Z > 0.

        Raises
        ------
        DegenerateFeature
            (a ValueError) The feature is undefined at this configuration.
        ValueError
            Wrong shape or number of points, NaN/inf, or a point at or behind the camera.
        """
    def update(self, pixels: numpy.typing.ArrayLike, depths: numpy.typing.ArrayLike) -> None:
        """
        Measured pixels (n, 2) and depth estimates Z (n,) of each point (non-coplanar form).

        Parameters
        ----------
        pixels : array_like, shape (n, 2)
            (u, v) pixels of the n points.
        depths : array_like, shape (n,)
            Depth Z of each point in the camera frame, metres (> 0): an estimate in practice.

        Raises
        ------
        DegenerateFeature
            (a ValueError) The feature is undefined at this configuration (see the class).
        ValueError
            Wrong shapes, a number of points different from the desired features (or fewer than 3
            for set_desired), NaN/inf, or a depth <= 0.
        """
    def update_from_points(self, points_c: numpy.typing.ArrayLike) -> None:
        """
        Ground truth: the features of points (n, 3) in the current camera frame.

        Parameters
        ----------
        points_c : array_like, shape (n, 3)
            Points in the current camera frame, metres, Z > 0.

        Raises
        ------
        DegenerateFeature
            (a ValueError) The feature is undefined at this configuration.
        ValueError
            Wrong shape or number of points, NaN/inf, or a point at or behind the camera.
        """
    def update_with_plane(
        self, pixels: numpy.typing.ArrayLike, plane: numpy.typing.ArrayLike
    ) -> None:
        """
        Coplanar form: the depths from the plane 1/Z = A x + B y + C of the target in the camera
        frame (x, y normalized; `plane` = (A, B, C), 1/m), which must put every point in front.

        Parameters
        ----------
        pixels : array_like, shape (n, 2)
        plane : array_like, shape (3,)
          (A, B, C) with 1/Z = A x + B y + C for normalized (x, y), 1/m (plane_inverse_depth).

        Raises
        ------
        ValueError
          Wrong shapes, NaN/inf, or a plane that puts a point at or behind the camera.
        """
    @property
    def alpha_period(self) -> float:
        """
        The period of alpha (2 pi / h, or 2 pi for a full-turn alpha; radians).
        """
    @property
    def camera(self) -> Camera:
        """
        The pinhole part of the camera the features were made with (Camera.pinhole): the
        features are of undistorted pixels, as a Servo measures them.
        """
    @property
    def centroid(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (x_g, y_g) of the last update (normalized).
        """
    @property
    def desired_depth(self) -> float:
        """
        Z* of a_n (mean desired depth, metres).
        """
    @property
    def full_turn(self) -> bool:
        """
        True if alpha is a full-turn angle (the desired set has no central symmetry).
        """
    @property
    def invariants(self) -> str:
        """
        The invariants in use (chosen at set_desired for 'auto'; 'auto' until then).
        """
    @property
    def orientation(self) -> str:
        """
        The orientation in use (chosen at set_desired for 'auto'; 'auto' until then).
        """
    @property
    def point_count(self) -> int: ...
    @property
    def second_order_moments(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Centred moments (mu_20, mu_11, mu_02) and centroid (x_g, y_g) of the last update.
        """

class LineFeatures(FeatureBase):
    """
    Image lines (rho, theta) of 3D lines (Espiau et al. 1992).

    s = (rho_1, theta_1, ..., rho_n, theta_n), one image line per 3D line, in normalized
    coordinates; L stacks line_interaction. At least 1 line (2 lines leave 2 DOF uncontrolled;
    3 lines in general position or more control all 6).

    The sign ambiguity of (rho, theta) ~ (-rho, theta + pi), where the canonical rho >= 0 jumps
    when a line crosses the principal point (rho = 0), is removed by taking, at every update,
    the representative with theta within pi/2 of theta*: rho is signed and continuous through
    the principal point, the error on theta is wrapped to [-pi/2, pi/2], and L follows (it is
    the same matrix for both representatives up to the sign of its rho row).

    Per iteration: update(rho_theta, planes) (or update_from_lines) then error() and
    interaction_matrix(); no heap allocation once the number of lines is fixed by set_desired.

    Parameters
    ----------
    interaction : {'current', 'desired', 'mean'}, default 'current'
    """
    def __copy__(self) -> typing.Any: ...
    def __deepcopy__(self, memo: typing.Any) -> typing.Any: ...
    def __init__(self, interaction: str = "current") -> None: ...
    def __reduce__(self) -> tuple: ...
    def __repr__(self) -> str: ...
    def set_desired(
        self, rho_theta: numpy.typing.ArrayLike, planes: numpy.typing.ArrayLike
    ) -> None:
        """
        Desired image lines (n, 2) as (rho, theta) and planes (n, 4) (A, B, C, D), D != 0, holding
        each line in the desired camera frame.

        Parameters
        ----------
        rho_theta : array_like, shape (n, 2)
            Image lines x cos(theta) + y sin(theta) = rho, normalized coordinates (rho unitless,
            theta in radians; either representative of (rho, theta) ~ (-rho, theta + pi)).
        planes : array_like, shape (n, 4)
            (A, B, C, D) of a plane A X + B Y + C Z + D = 0 holding each 3D line, camera frame, D != 0.

        Raises
        ------
        ValueError
            Wrong shapes or number of lines, NaN/inf, or a plane through the optical centre (D = 0).
        """
    def set_desired_from_lines(self, lines_d: numpy.typing.ArrayLike) -> None:
        """
        Desired features of 3D lines (n, 6) given in the desired camera frame.

        Parameters
        ----------
        lines_d : array_like, shape (n, 6)
            n 3D lines, one per row, each by two distinct points (X1, Y1, Z1, X2, Y2, Z2), metres, in
            the frame the name says.

        Raises
        ------
        ValueError
            Wrong shape or number of lines, NaN/inf, a point at or behind the camera, coincident points,
            or a line whose image is degenerate (through the optical centre: a point).
        """
    def update(self, rho_theta: numpy.typing.ArrayLike, planes: numpy.typing.ArrayLike) -> None:
        """
        Measured image lines (n, 2) (rho, theta; any representative) and plane estimates (n, 4).
        A plane through the optical centre (the line's image is a point) throws DegenerateFeature
        naming "planes".

        Parameters
        ----------
        rho_theta : array_like, shape (n, 2)
            Image lines x cos(theta) + y sin(theta) = rho, normalized coordinates (rho unitless,
            theta in radians; either representative of (rho, theta) ~ (-rho, theta + pi)).
        planes : array_like, shape (n, 4)
            (A, B, C, D) of a plane A X + B Y + C Z + D = 0 holding each 3D line, camera frame, D != 0.

        Raises
        ------
        ValueError
            Wrong shapes or number of lines, NaN/inf, or a plane through the optical centre (D = 0).
        """
    def update_from_lines(self, lines_c: numpy.typing.ArrayLike) -> None:
        """
        Ground truth: the features of 3D lines (n, 6) in the current camera frame.

        Parameters
        ----------
        lines_c : array_like, shape (n, 6)
            n 3D lines, one per row, each by two distinct points (X1, Y1, Z1, X2, Y2, Z2), metres, in
            the frame the name says.

        Raises
        ------
        ValueError
            Wrong shape or number of lines, NaN/inf, a point at or behind the camera, coincident points,
            or a line whose image is degenerate (through the optical centre: a point).
        """
    @property
    def interaction(self) -> str: ...
    @property
    def line_count(self) -> int: ...

class EllipseFeatures(FeatureBase):
    """
    Image ellipses of 3D circles: (x_g, y_g, n20, n11, n02) (Chaumette 2004).

    s = (x_g, y_g, n20, n11, n02) per ellipse, stacked; L stacks ellipse_interaction. One circle
    controls 5 DOF (the rotation about its normal is invisible); 2 or more in general position
    control all 6. The planes (A, B, C) are estimates (from the circle's known radius, say).

    An image ellipse must not be degenerate: a circle seen edge-on (its plane through the
    optical centre) images to a segment with n20 n02 - n11^2 = 0, rejected with
    ValueError (in a run: a status).

    Per iteration: update(ellipses, planes) (or update_from_circles) then error() and
    interaction_matrix(); no heap allocation once the number of ellipses is set.

    Parameters
    ----------
    interaction : {'current', 'desired', 'mean'}, default 'current'
    """
    def __copy__(self) -> typing.Any: ...
    def __deepcopy__(self, memo: typing.Any) -> typing.Any: ...
    def __init__(self, interaction: str = "current") -> None: ...
    def __reduce__(self) -> tuple: ...
    def __repr__(self) -> str: ...
    def set_desired(self, ellipses: numpy.typing.ArrayLike, planes: numpy.typing.ArrayLike) -> None:
        """
        Desired ellipses (n, 5) and their planes (n, 3) (A, B, C), 1/Z = A x + B y + C.

        Parameters
        ----------
        ellipses : array_like, shape (n, 5)
            (x_g, y_g, n20, n11, n02): centroid and normalised centred moments mu_ij / area, normalized
            coordinates.
        planes : array_like, shape (n, 3)
            (A, B, C) with 1/Z = A x + B y + C on each circle's plane (1/m).

        Raises
        ------
        ValueError
            Wrong shapes or number of ellipses, NaN/inf, or a degenerate ellipse (n20 n02 - n11^2 <= 0:
            a circle seen edge-on).
        """
    def set_desired_from_circles(self, circles_d: numpy.typing.ArrayLike) -> None:
        """
        Desired features of circles (n, 7) given in the desired camera frame.

        Parameters
        ----------
        circles_d : array_like, shape (n, 7)
            n 3D circles, one per row: centre (X, Y, Z), unit normal (nx, ny, nz), radius r (metres).

        Raises
        ------
        ValueError
            Wrong shape or number of circles, NaN/inf, a radius <= 0, a non-unit normal, a circle not
            wholly in front of the camera, or one seen edge-on (its image is a segment).
        """
    def update(self, ellipses: numpy.typing.ArrayLike, planes: numpy.typing.ArrayLike) -> None:
        """
        Measured ellipses (n, 5) and plane estimates (n, 3). A degenerate ellipse (a circle seen
        edge-on: a segment) throws DegenerateFeature naming "ellipses".

        Parameters
        ----------
        ellipses : array_like, shape (n, 5)
            (x_g, y_g, n20, n11, n02): centroid and normalised centred moments mu_ij / area, normalized
            coordinates.
        planes : array_like, shape (n, 3)
            (A, B, C) with 1/Z = A x + B y + C on each circle's plane (1/m).

        Raises
        ------
        ValueError
            Wrong shapes or number of ellipses, NaN/inf, or a degenerate ellipse (n20 n02 - n11^2 <= 0:
            a circle seen edge-on).
        """
    def update_from_circles(self, circles_c: numpy.typing.ArrayLike) -> None:
        """
        Ground truth: the features of circles (n, 7) in the current camera frame.

        Parameters
        ----------
        circles_c : array_like, shape (n, 7)
            n 3D circles, one per row: centre (X, Y, Z), unit normal (nx, ny, nz), radius r (metres).

        Raises
        ------
        ValueError
            Wrong shape or number of circles, NaN/inf, a radius <= 0, a non-unit normal, a circle not
            wholly in front of the camera, or one seen edge-on (its image is a segment).
        """
    @property
    def ellipse_count(self) -> int: ...
    @property
    def interaction(self) -> str: ...

class TexturedPlane:
    """
    A textured plane, rendered by a camera.

    The plane z = 0 of the object frame carrying `texture` (rows along y, columns along x)
    over [-width/2, width/2] x [-height/2, height/2] metres, texel (i, j) centred at
    x = (j + 0.5) width / cols - width/2, y = (i + 0.5) height / rows - height/2. Outside it
    (and where a ray meets the plane behind the camera) the scene has the value `background`.

    Rendering samples the texture bilinearly through the exact plane-to-image homography K [r1 r2
    t]; pixel (row r, column c) is the image point (u, v) = (c, r).

    Parameters
    ----------
    texture : array_like, shape (rows, cols)
        Grey levels (float64; any real dtype is converted).
    width, height : float
        Size of the textured area, metres (> 0).
    background : float, default 0
    """
    @staticmethod
    def inverse_depth_plane(cTo: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        (A, B, C) with 1/Z = A x + B y + C on the plane z = 0 of the object at cTo, in normalized
        coordinates of the camera: n / d with n = cRo e_z and d = n . c_t_o. Throws
        ValueError if the plane passes through the optical centre.

        Parameters
        ----------
        cTo : array_like, shape (4, 4)
            Pose of the plane's object frame o in the camera frame c (metres).

        Raises
        ------
        ValueError
            The plane passes through the optical centre.
        """
    def __copy__(self) -> TexturedPlane: ...
    def __deepcopy__(self, memo: typing.Any) -> TexturedPlane: ...
    def __getstate__(self) -> tuple: ...
    def __init__(
        self,
        texture: numpy.typing.ArrayLike,
        width: typing.SupportsFloat | typing.SupportsIndex,
        height: typing.SupportsFloat | typing.SupportsIndex,
        background: typing.SupportsFloat | typing.SupportsIndex = 0.0,
    ) -> None:
        """
        Throws ValueError for an empty or non-finite texture, non-positive or
        non-finite width/height, or a non-finite background.
        """
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: typing.Any) -> None: ...
    def coverage(self, camera: Camera, cTo: numpy.typing.ArrayLike) -> float:
        """
        Fraction of the camera's pixels that see the texture at cTo (4, 4).

        Parameters
        ----------
        camera : Camera
            The camera (its K and image size).
        cTo : array_like, shape (4, 4)
            Pose of the plane's object frame o in the camera frame c.
        """
    def render(
        self, camera: Camera, cTo: numpy.typing.ArrayLike
    ) -> numpy.typing.NDArray[numpy.float64]:
        """
        The same into a new image.

        Parameters
        ----------
        camera : Camera
            The camera (its K and image size; the image is camera.height x camera.width).
        cTo : array_like, shape (4, 4)
            Pose of the plane's object frame o in the camera frame c.
        """
    @property
    def background(self) -> float: ...
    @property
    def height(self) -> float: ...
    @property
    def texture(self) -> numpy.typing.NDArray[numpy.float64]: ...
    @property
    def width(self) -> float: ...

class PhotometricFeatures(FeatureBase):
    """
    Photometric features: the image intensities (Collewet and Marchand 2011).

    s = the intensities I(u, v) of the pixels at least `border` pixels from the image's edge,
    row by row (dimension (H - 2 border) (W - 2 border)). Under the temporal luminance
    constancy hypothesis (a Lambertian scene), eq. (11) of Collewet and Marchand 2011::

        L_I = -(dI/dx L_x + dI/dy L_y),

    with L_x, L_y the rows of the normalized point's interaction matrix (eq. 2's right factor)
    at the pixel's (x, y) and depth Z, 1/Z = A x + B y + C for a planar scene, and the image
    gradient in normalized coordinates from central differences in pixels
    (dI/dx = a_u dI/du, dI/dy = a_uv dI/du + a_v dI/dv).

    Besides s, e and L, every update accumulates the 6x6 normal matrix H = L^t L and the
    projected error g = L^t e, what a Gauss-Newton or Levenberg-Marquardt law
    v = -lambda (H + mu diag(H))^-1 g (Collewet and Marchand's eq. 18) needs; with the
    desired-image L (the default, L* constant) H is computed once.

    Bad input: an image of the wrong size or with NaN/inf, or a desired image without gradient
    (constant, or with an empty interior) throws ValueError. A constant current image
    (with the current or mean L) gives H = 0: the law's status is singular, never NaN.

    Per iteration: update(image, plane); no heap allocation once set_desired has sized it.

    Parameters
    ----------
    camera : Camera
    border : int, default 2
        Pixels left out on each side of the image (>= 1).
    interaction : {'desired', 'current', 'mean'}, default 'desired'
    """
    def __copy__(self) -> typing.Any: ...
    def __deepcopy__(self, memo: typing.Any) -> typing.Any: ...
    def __init__(
        self, camera: Camera, border: typing.SupportsIndex = 2, interaction: str = "desired"
    ) -> None:
        """
        `border` >= 1 pixels are left out on each side (the gradient needs a neighbour).
        """
    def __reduce__(self) -> tuple: ...
    def __repr__(self) -> str: ...
    def set_desired(self, image: numpy.typing.ArrayLike, plane: numpy.typing.ArrayLike) -> None:
        """
        Desired image (H, W) = (camera.height(), camera.width()) and the desired plane (A, B, C),
        1/Z = A x + B y + C.

        Parameters
        ----------
        image : array_like, shape (H, W)
            Grey levels (any numeric dtype, used as float64), H = camera.height, W = camera.width.
        plane : array_like, shape (3,)
            (A, B, C) with 1/Z = A x + B y + C for the scene plane in this view (1/m), e.g.
            ``TexturedPlane.inverse_depth_plane(cTo)``.

        Raises
        ------
        ValueError
            Wrong shapes, NaN/inf, or (set_desired) an image without gradient inside the border
            (constant, or empty).
        """
    def update(self, image: numpy.typing.ArrayLike, plane: numpy.typing.ArrayLike) -> None:
        """
        Current image (H, W) and plane estimate (A, B, C) (used by the current and mean L).

        Parameters
        ----------
        image : array_like, shape (H, W)
            Grey levels (any numeric dtype, used as float64), H = camera.height, W = camera.width.
        plane : array_like, shape (3,)
            (A, B, C) with 1/Z = A x + B y + C for the scene plane in this view (1/m), e.g.
            ``TexturedPlane.inverse_depth_plane(cTo)``.

        Raises
        ------
        ValueError
            Wrong shapes, NaN/inf, or (set_desired) an image without gradient inside the border
            (constant, or empty).
        """
    @property
    def border(self) -> int: ...
    @property
    def camera(self) -> Camera: ...
    @property
    def cost(self) -> float:
        """
        Mean squared intensity error e^t e / dimension() of the last update.
        """
    @property
    def interaction(self) -> str: ...
    @property
    def normal_matrix(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        H = L^t L (6, 6) of the last update (for the desired L: of L*).
        """
    @property
    def projected_error(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        g = L^t e (6,) of the last update.
        """

class AdaptiveGain:
    """
    Gain lambda of the task-function law (1/s), constant or adaptive in ||e||.

    lambda(x) = (l0 - l_inf) exp(-l0' x / (l0 - l_inf)) + l_inf of the error norm x = ||e||:
    lambda(0) = l0, lambda(inf) = l_inf, slope -l0' at 0 (the usual adaptive gain of ViSP-like
    servo loops: large near convergence, small for large errors). A constant gain has
    l0 = l_inf. Gains in 1/s.
    """
    @staticmethod
    def adaptive(
        gain_at_zero: typing.SupportsFloat | typing.SupportsIndex,
        gain_at_infinity: typing.SupportsFloat | typing.SupportsIndex,
        slope_at_zero: typing.SupportsFloat | typing.SupportsIndex,
    ) -> AdaptiveGain:
        """
        Adaptive: gain_at_zero >= gain_at_infinity > 0, slope_at_zero > 0 (ignored if the two
        gains are equal). Throws ValueError otherwise.

        Parameters
        ----------
        gain_at_zero : float
            l0 = lambda(0), 1/s.
        gain_at_infinity : float
            l_inf, the limit of lambda(x) for a large error norm x, 1/s.
        slope_at_zero : float
            l0', minus the slope of lambda at x = 0, 1/s per unit of ``||e||``.
        """
    def __call__(self, error_norm: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        lambda(error_norm), error_norm >= 0 (+inf gives gain_at_infinity). Throws
        ValueError naming "error_norm" for NaN or a negative value.
        """
    def __copy__(self) -> AdaptiveGain: ...
    def __deepcopy__(self, memo: typing.Any) -> AdaptiveGain: ...
    def __eq__(self, arg0: typing.Any) -> typing.Any: ...
    def __getstate__(self) -> tuple: ...
    def __hash__(self) -> int: ...
    def __init__(self, lambda_: typing.SupportsFloat | typing.SupportsIndex = 0.5) -> None:
        """
        A constant gain lambda > 0.

        Parameters
        ----------
        lambda_ : float, default 0.5
            The constant gain, 1/s (> 0); ``lambda`` is a Python keyword, hence the underscore.
        """
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: typing.Any) -> None: ...
    @property
    def gain_at_infinity(self) -> float: ...
    @property
    def gain_at_zero(self) -> float: ...
    @property
    def is_constant(self) -> bool: ...
    @property
    def slope_at_zero(self) -> float: ...

class ControlOutput:
    """
    The result of one control step.

    Attributes
    ----------
    twist : numpy.ndarray, shape (6,)
    twist_e : numpy.ndarray, shape (6,)
    status : {'ok', 'ill_conditioned', 'singular'}
    condition_number : float
        sigma_max / sigma_min of L (inf when singular).
    rank : int
    gain : float
    error_norm : float
    saturation_scale : float
    """
    def __copy__(self) -> ControlOutput: ...
    def __deepcopy__(self, memo: typing.Any) -> ControlOutput: ...
    def __getstate__(self) -> tuple: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: typing.Any) -> None: ...
    @property
    def condition_number(self) -> float:
        """
        Condition number of L: the exact sigma_max / sigma_min (+inf if singular) when the SVD
        ran, else the Frobenius-norm one ||L||_F ||L^+||_F, an upper bound at most 6 times the
        2-norm value, used only when below min(1e4, condition_limit) (see PseudoInverse).
        """
    @property
    def error_norm(self) -> float:
        """
        ||e|| (Euclidean norm of the error vector).
        """
    @property
    def gain(self) -> float:
        """
        The gain lambda used (1/s).
        """
    @property
    def rank(self) -> int:
        """
        Numerical rank of L (singular values above the threshold), at most 6.
        """
    @property
    def saturation_scale(self) -> float:
        """
        Factor in (0, 1] applied by the saturation (1: not saturated).
        """
    @property
    def status(self) -> str: ...
    @property
    def twist(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Camera twist (v, omega) in the camera frame (m/s, rad/s), after saturation.
        """
    @property
    def twist_e(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The same motion as the end-effector twist: twist_transform(eTc) * twist.
        """
    @property
    def used_svd(self) -> bool:
        """
        True if the exact SVD was used (ill-conditioned or rank-deficient L).
        """

class RobustWeights:
    """
    Iteratively reweighted least squares weights of one residual vector r (m,):

    ::

        med = median(r_i), MAD = median |r_i - med|, sigma = max(1.4826 MAD, min_scale),
        u_i = (r_i - med) / sigma, w_i = rho'(u_i) / u_i of the M-estimator (RobustKind),

    over the active rows only (a mask; the others get w = 0). 1.4826 MAD is the standard
    deviation of Gaussian residuals, estimated with a 50 % breakdown point; min_scale keeps the
    weights defined when the residuals vanish (at convergence), in the residuals' units. (This is
    the scheme of ViSP's vpRobust, written from its documentation.)

    No heap allocation once the workspaces have seen the number of rows.

    Parameters
    ----------
    kind : {'none', 'huber', 'tukey'}, default 'none'
    tuning : float, default 0
        c > 0 of the M-estimator (0: 1.345 for Huber, 4.6851 for Tukey), in units of the scale.
    min_scale : float, default 1e-6
        Floor of the scale sigma, in the residuals' units.
    """
    def __copy__(self) -> typing.Any: ...
    def __deepcopy__(self, memo: typing.Any) -> typing.Any: ...
    def __init__(
        self,
        kind: str = "none",
        tuning: typing.SupportsFloat | typing.SupportsIndex = 0.0,
        min_scale: typing.SupportsFloat | typing.SupportsIndex = 1e-06,
    ) -> None:
        """
        `tuning` c > 0 (0: the kind's default, 1.345 Huber, 4.6851 Tukey); `min_scale` >= 0.
        Throws ValueError naming the argument otherwise.
        """
    def __reduce__(self) -> tuple: ...
    def __repr__(self) -> str: ...
    def compute(
        self, residuals: numpy.typing.ArrayLike, active: typing.Any = None
    ) -> numpy.typing.NDArray[numpy.float64]:
        """
        Weights (m,) of the residuals r (m,), all rows active. Throws ValueError naming
        "residuals" for NaN or inf.

        Parameters
        ----------
        residuals : array_like, shape (m,)
        active : array_like, shape (m,), optional
            Rows taken into account (non-zero); the others weigh 0. Default all.

        Returns
        -------
        numpy.ndarray, shape (m,)
            The weights in [0, 1].
        """
    @property
    def kind(self) -> str: ...
    @property
    def median(self) -> float: ...
    @property
    def min_scale(self) -> float: ...
    @property
    def scale(self) -> float:
        """
        sigma and med of the last compute.
        """
    @property
    def tuning(self) -> float: ...

class ControlLaw:
    """
    Task-function law v = -lambda L^+ (s - s*), eqs. (36)/(44).

    v = -lambda(||e||) L^+ e, eq. (44), for any stacked L (m x 6) and e (m); or
    v = -lambda L^-1 e, eq. (72), with a closed-form inverse (pose features). The twist is then
    scaled as a whole, if needed, so that ||v|| <= max_linear_speed and ||omega|| <=
    max_angular_speed (direction kept), and moved to the end effector through eTc.

    Pseudo-inverse by QR + SVD with a relative singular-value threshold: singular directions are
    dropped and reported (status 'singular'), never inverted into huge or NaN velocities.

    Per iteration: law.compute(f.interaction_matrix(), f.error()),
    law.compute_with_inverse(f.interaction_matrix_inverse(), f.error()) or, for partitioned
    IBVS, law.compute_partitioned(f.control_matrix(), f.control_error()); no heap allocation
    once the law has seen the size of L. Throws ValueError for mismatched sizes,
    non-finite input or an error e whose norm overflows; never returns NaN or inf (status
    'overflow' instead, with a zero twist).

    Parameters
    ----------
    gain : AdaptiveGain or float, default 0.5
    singular_threshold : float, default 1e-6
        Singular values <= singular_threshold * sigma_max are treated as zero.
    condition_limit : float, default 1e4
        Condition number above which the status is 'ill_conditioned' (full rank, the twist
        computed, but large because L is nearly singular). The same defaults as Servo and
        simulate.
    """

    gain: AdaptiveGain
    def __copy__(self) -> typing.Any: ...
    def __deepcopy__(self, memo: typing.Any) -> typing.Any: ...
    @typing.overload
    def __init__(
        self,
        gain: AdaptiveGain = ...,
        singular_threshold: typing.SupportsFloat | typing.SupportsIndex = 1e-06,
        condition_limit: typing.SupportsFloat | typing.SupportsIndex = 10000.0,
    ) -> None:
        """
        `singular_threshold`: relative singular-value threshold of the pseudo-inverse, [0, 1).
        `condition_limit`: condition number above which the status is 'ill_conditioned' (> 1, +inf
        for none). Throws ValueError naming the argument otherwise. The defaults are
        those of Servo and simulate (control/conditioning.hpp).
        """
    @typing.overload
    def __init__(
        self,
        gain: typing.SupportsFloat | typing.SupportsIndex,
        singular_threshold: typing.SupportsFloat | typing.SupportsIndex = 1e-06,
        condition_limit: typing.SupportsFloat | typing.SupportsIndex = 10000.0,
    ) -> None:
        """
        `singular_threshold`: relative singular-value threshold of the pseudo-inverse, [0, 1).
        `condition_limit`: condition number above which the status is 'ill_conditioned' (> 1, +inf
        for none). Throws ValueError naming the argument otherwise. The defaults are
        those of Servo and simulate (control/conditioning.hpp).
        """
    def __reduce__(self) -> tuple: ...
    def __repr__(self) -> str: ...
    def compute(self, L: numpy.typing.ArrayLike, e: numpy.typing.ArrayLike) -> ControlOutput:
        """
        Twist from L (m x 6) and e (m,).

        Parameters
        ----------
        L : array_like, shape (m, 6)
        e : array_like, shape (m,)

        Returns
        -------
        ControlOutput

        Raises
        ------
        ValueError
            Mismatched sizes or NaN/inf.
        """
    def compute_partitioned(
        self, L: numpy.typing.ArrayLike, e: numpy.typing.ArrayLike
    ) -> ControlOutput:
        """
        compute(L, e) for the matrix and vector of the partitioned law, L = A and e = b
        (PartitionedIbvsFeatures.control_matrix and control_error, Corke and Hutchinson 2001),
        faster: the pseudo-inverse by PseudoInverse.compute_partitioned, whose fast path solves
        the least squares of the 4 columns of J_xy alone (4 x 4 normal equations instead of
        6 x 6). The same twist, status, rank and condition number as compute(L, e), to rounding,
        for any L and e (a matrix not of the partitioned form takes compute's path), and the same
        errors.

        Parameters
        ----------
        L : array_like, shape (m + 2, 6)
            The partitioned law's A, ``PartitionedIbvsFeatures.control_matrix`` (any matrix is
            accepted: one not of that form takes the path of ``compute``).
        e : array_like, shape (m + 2,)
            Its b, ``PartitionedIbvsFeatures.control_error``.

        Returns
        -------
        ControlOutput

        Raises
        ------
        ValueError
            Mismatched sizes or NaN/inf.
        """
    def compute_weighted(
        self, L: numpy.typing.ArrayLike, e: numpy.typing.ArrayLike, active: typing.Any = None
    ) -> ControlOutput:
        """
        The robust law v = -lambda (W L)^+ W e: W = diag(w) with w the M-estimator weights
        (set_robust) over the rows i with active(i) != 0; the other rows weigh 0 (so that the twist
        is that of the active rows of L and e alone). The weights are those of iteratively
        reweighted least squares on e ~ L x: from the plain fit of the active rows, 5 times
        x = (W L)^+ W e, r = e - L x, w = RobustWeights(r): a row that the camera motion explains
        keeps its weight however large its error, a row it cannot explain (a wrong match) loses it.
        error_norm is ||W e||, the norm the gain and a convergence test see. With robust='none',
        w is the active mask: the plain law on the active rows. Each fit (and the final law) solves
        the 6 x 6 normal equations of the active rows, (L^t W^2 L) x = L^t W^2 e, where their
        Cholesky factor U vouches for the solution as the pseudo-inverse's fast path does (kappa_F
        = ||U||_F ||U^-1||_F below its limit: rank 6, condition_number kappa_F), else takes the
        pseudo-inverse of W L (its SVD: the rank, the exact condition number, the truncated
        solution), so that the twist, status, rank and condition number are those of
        compute(W L, W e) to rounding. No heap allocation once sized.
        Throws ValueError as compute does, and naming "active" if its size is not that
        of e.

        Parameters
        ----------
        L : array_like, shape (m, 6)
        e : array_like, shape (m,)
        active : array_like, shape (m,), optional
            Rows that enter the law (non-zero); default all.

        Returns
        -------
        ControlOutput
        """
    def compute_with_inverse(
        self, L_inverse: numpy.typing.ArrayLike, e: numpy.typing.ArrayLike
    ) -> ControlOutput:
        """
        Twist from a closed-form L^-1 (6 x 6) and e (6,). The condition number is that of L^-1
        (equal to that of L): Frobenius-norm bound, or exact SVD above the fast limit.

        Parameters
        ----------
        L_inverse : array_like, shape (6, 6)
            The inverse of the interaction matrix, in closed form.
        e : array_like, shape (6,)
            The task error s - s*.
        """
    def set_saturation(
        self,
        max_linear_speed: typing.SupportsFloat | typing.SupportsIndex,
        max_angular_speed: typing.SupportsFloat | typing.SupportsIndex,
    ) -> None:
        """
        Saturation limits (m/s, rad/s; > 0, +inf = none).

        Parameters
        ----------
        max_linear_speed : float
            Largest norm of the translational velocity v, m/s (> 0, inf: no limit); beyond it the
            whole twist is scaled down, its direction kept.
        max_angular_speed : float
            Largest norm of the angular velocity omega, rad/s (> 0, inf: no limit).
        """
    @property
    def condition_limit(self) -> float: ...
    @property
    def eTc(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Pose (4, 4) of the camera in the end-effector frame (default identity).
        """
    @eTc.setter
    def eTc(self, eTc: numpy.typing.ArrayLike) -> None: ...
    @property
    def max_angular_speed(self) -> float: ...
    @property
    def max_linear_speed(self) -> float: ...
    @property
    def robust(self) -> RobustWeights:
        """
        The M-estimator (RobustWeights) of compute_weighted.
        """
    @robust.setter
    def robust(self, arg1: RobustWeights) -> None: ...
    @property
    def singular_threshold(self) -> float: ...
    @property
    def singular_values(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Singular values (6,) of L in the last compute().
        """
    @property
    def weights(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The row weights w (m,) of the last compute_weighted.
        """

class PoseCandidate:
    """
    One candidate pose with its reprojection error.
    """
    def __copy__(self) -> PoseCandidate: ...
    def __deepcopy__(self, memo: typing.Any) -> PoseCandidate: ...
    def __getstate__(self) -> tuple: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: typing.Any) -> None: ...
    @property
    def cTo(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Pose of the object in the camera frame (x_c = cRo x_o + c_t_o), metres.
        """
    @property
    def reprojection_rms(self) -> float:
        """
        sqrt(mean over points of ``|projected - measured|^2``), pixels; 1e300 if a point
        has Z <= 0.
        """

class PoseEstimate:
    """
    Result of POSIT, coplanar POSIT or a refinement.

    Attributes
    ----------
    cTo : numpy.ndarray, shape (4, 4)
    iterations : int
        POSIT iterations (refine_pose: Levenberg-Marquardt iterations).
    refinement_iterations : int
    reprojection_rms : float
        ``sqrt(mean_i |projected_i - measured_i|^2)``, pixels; always finite: 1e300 when cTo puts a
        point at or behind the camera (status 'behind_camera') or there is no pose ('degenerate').
    status : str
        'converged', 'max_iterations', 'behind_camera', 'degenerate', 'diverged' or
        'spurious_fixed_point' (see Posit).
    converged : bool
        status == 'converged'.
    coplanar : bool
        True if coplanar POSIT produced the pose.
    candidates : list of PoseCandidate
        Best first; coplanar POSIT gives up to two (both branches, in front of the camera).
    """
    def __copy__(self) -> PoseEstimate: ...
    def __deepcopy__(self, memo: typing.Any) -> PoseEstimate: ...
    def __getstate__(self) -> tuple: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: typing.Any) -> None: ...
    @property
    def cTo(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The best pose found, object frame to camera frame.
        """
    @property
    def candidates(self) -> list:
        """
        The candidate poses, best (smallest reprojection RMS) first; candidates[0] is cTo. Coplanar
        POSIT gives up to two (the two branches, after removing those with points behind the
        camera and duplicates); the other estimators give one.
        """
    @property
    def converged(self) -> bool: ...
    @property
    def coplanar(self) -> bool:
        """
        True if the coplanar variant (Oberkampf, DeMenthon and Davis 1996) produced the pose.
        """
    @property
    def iterations(self) -> int:
        """
        POSIT iterations (for coplanar POSIT, those of the branch that gave cTo); for refine_pose,
        the Levenberg-Marquardt iterations.
        """
    @property
    def refinement_iterations(self) -> int:
        """
        Levenberg-Marquardt iterations of the optional refinement (0 without refinement).
        """
    @property
    def reprojection_rms(self) -> float:
        """
        Reprojection RMS of cTo, pixels: sqrt(mean_i ``|pi(K, cTo P_i) - m_i|^2``); 1e300
        when cTo puts a point at or behind the camera (status behind_camera) or there is no pose
        (status degenerate, cTo the identity). Always finite.
        """
    @property
    def status(self) -> str: ...

class Posit:
    """
    POSIT solver for one fixed point model, built once and reused for every image.

    The model is centred on its centroid and expressed in its principal axes, so that the
    pseudo-inverse of the homogeneous object matrix [P_i - centroid, 1] is diagonal and computed
    once here. Each iteration solves, for the scaled rotation rows I = i / Tz, J = j / Tz, ::

        (P_i - centroid) . I + x_0 = x_i (1 + eps_i),  (P_i - centroid) . J + y_0 = y_i (1 + eps_i),

    with eps_i = k . (P_i - centroid) / Tz from the previous iteration (eps = 0 at the start:
    scaled orthographic projection), until the image correction stops changing. The sums over
    the points are linear in eps, so they are formed once per image: an iteration then costs a
    few 3 x 3 products, and a pass over the points only for its stopping test. The image is
    first seen through a virtual camera rotated to look at the mean image direction (an exact
    homography of the normalized coordinates), which centres the scaled orthographic start.

    Nearly coplanar models ('auto' only, see 0.2): POSIT on the model and
    coplanar POSIT on the model flattened onto its principal plane both run; their poses are
    scored by the reprojection error of the true model (after refinement when `refine`), best
    first in `candidates`.

    A coplanar fixed point is checked before it is reported as converged (without `refine`):
    each candidate is refined by up to 3 Levenberg-Marquardt steps of
    the reprojection error, and if one of them then reprojects with less than half the RMS of
    the reported pose and by more than 0.1, the iteration stopped at a
    pose that does not explain the image (a spurious fixed point near fronto-parallel views, where a
    branch can run far from the pose): the status is then 'spurious_fixed_point', the pose is
    still POSIT's, and `refine` returns the better one. A refinement that cannot reach that
    level (the test of refine_pose_against) stops early, on a pose that explains the image
    after one linearisation, and a pose whose RMS is at most 0.1 is
    not checked. Non-coplanar POSIT has one fixed point and is not checked.

    Coplanar models (Oberkampf, DeMenthon and Davis 1996): I and J are known up to multiples
    of the plane normal; ``|I|`` = ``|J|`` and I . J = 0 give two solutions, mirror images of each
    other. The first iteration opens two branches, each of which then follows its own family of
    solutions (the one whose normal continues the branch's). Both end poses are returned,
    those with points behind the camera removed, best reprojection error first. Near
    fronto-parallel views (plane tilted by less than about 15 degrees) a branch can stop at a
    spurious fixed point with a small residual; `refine` (applied to both candidates, the one
    that reprojects better first and the other against it: see refine_pose_against) then
    recovers the exact pose.

    estimate() does not allocate, is const and may be called from several threads at once.

    Parameters
    ----------
    object_points : array_like, shape (n, 3)
        Model points in the object frame, metres, n >= 4, not collinear.
    method : {'auto', 'non_coplanar', 'coplanar'}, default 'auto'
        'auto' picks coplanar POSIT when the thinnest principal extent of the model is at most
        planarity_tolerance times its largest.
    planarity_tolerance : float, default 1e-3

    Raises
    ------
    ValueError
        Fewer than 4 points, NaN/inf, collinear model, coplanar model with 'non_coplanar',
        non-coplanar model with 'coplanar'.
    """
    def __copy__(self) -> Posit: ...
    def __deepcopy__(self, memo: typing.Any) -> Posit: ...
    def __getstate__(self) -> tuple: ...
    def __init__(
        self,
        object_points: numpy.typing.ArrayLike,
        method: str = "auto",
        planarity_tolerance: typing.SupportsFloat | typing.SupportsIndex = 0.001,
    ) -> None:
        """
        `object_points` (n >= 4, object frame, metres). The model is coplanar if its smallest
        principal extent is below `planarity_tolerance` times its largest (sqrt of the scatter
        matrix eigenvalues); with 'auto', nearly coplanar if it is not coplanar and its smallest
        extent is below 0.2 times the middle one. Throws ValueError for
        fewer than 4 or non-finite points, a collinear or coincident model, a coplanar model with
        'non_coplanar', a non-coplanar one with 'coplanar', or a planarity_tolerance outside [0, 1).
        """
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: typing.Any) -> None: ...
    def estimate(
        self,
        image_points: numpy.typing.ArrayLike,
        camera: typing.Any,
        *,
        max_iterations: typing.SupportsIndex = 100,
        tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-06,
        refine: bool = False,
        refine_max_iterations: typing.SupportsIndex = 20,
        refine_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-08,
    ) -> PoseEstimate:
        """
        The pose cTo from the pixels (n, 2) of the model points, in order, seen by `camera`.
        Throws ValueError for a wrong number of image points, non-finite ones or bad
        options; every other failure is a status (see PoseStatus) with a finite pose.

        Parameters
        ----------
        image_points : array_like, shape (n, 2)
            Pixels (u, v) of the model points, in the model's order.
        camera : Camera
        max_iterations : int, default 100
            Cap on the POSIT iterations (>= 1).
        tolerance : float, default 1e-6
            Stop when no corrected image point x_i (1 + eps_i), y_i (1 + eps_i) moves by more than this
            between two iterations, in pixels (> 0). POSIT converges linearly to the exact perspective
            pose of noise-free data, so the pose error at the end is of the order of this tolerance.
            Noise-free data then give the exact perspective pose to about this accuracy.
        refine : bool, default False
            Refine the POSIT pose by Levenberg-Marquardt on the reprojection error (refine_pose). The
            POSIT iterations then stop at max(tolerance, 1e-2): refinement takes
            over from there.
        refine_max_iterations : int, default 20
        refine_tolerance : float, default 1e-8
            Step size ``|omega| + |v| / mean depth`` below which the refinement stops.

        Returns
        -------
        PoseEstimate

        Raises
        ------
        ValueError
            Wrong shape or count, NaN/inf, bad options. Other failures are a status.
        """
    @property
    def extents(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Principal extents of the centred model, largest first (metres, RMS over the points).
        """
    @property
    def kind(self) -> str:
        """
        'coplanar' or 'non_coplanar': the algorithm estimate() runs.
        """
    @property
    def object_points(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The model as given (n, 3), object frame.
        """
    @property
    def size(self) -> int:
        """
        Number of model points.
        """

class StereoPoseEstimate:
    """
    Result of stereo_pose.

    Attributes
    ----------
    cTo : numpy.ndarray, shape (4, 4)
    points_c : numpy.ndarray, shape (n, 3)
        Triangulated points, cyclopean frame, metres.
    residual_rms : float
    reprojection_rms : float
        RMS reprojection error over both images, pixels; 1e300 (status 'behind_camera') when cTo
        puts a point at or behind a camera.
    status : str
    refinement_iterations : int
    """
    def __copy__(self) -> StereoPoseEstimate: ...
    def __deepcopy__(self, memo: typing.Any) -> StereoPoseEstimate: ...
    def __getstate__(self) -> tuple: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: typing.Any) -> None: ...
    @property
    def cTo(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Pose of the object in the cyclopean frame c.
        """
    @property
    def points_c(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The triangulated points (n, 3), cyclopean frame, metres.
        """
    @property
    def refinement_iterations(self) -> int:
        """
        Levenberg-Marquardt iterations of the refinement (0 without).
        """
    @property
    def reprojection_rms(self) -> float:
        """
        RMS reprojection error of cTo over both images (2n points), pixels; 1e300
        (finite) when cTo puts a point at or behind a camera (status then behind_camera).
        """
    @property
    def residual_rms(self) -> float:
        """
        RMS distance between cTo P_i and the triangulated points, metres.
        """
    @property
    def status(self) -> str:
        """
        'converged' without refinement; the refinement's status with it; 'behind_camera' whenever cTo
        puts a point at or behind a camera.
        """

class JointLimits:
    """
    Joint position and velocity limits of a robot. A bound may be infinite (an unlimited joint)
    but never NaN.

    Parameters
    ----------
    lower, upper : array_like, shape (6,)
        Joint position limits (m or rad), lower < upper; may be infinite, never NaN.
    velocity : array_like, shape (6,)
        Joint speed limits (m/s or rad/s), > 0; may be inf.
    """
    @staticmethod
    def unlimited() -> JointLimits:
        """
        No joint limit and no velocity limit: every bound infinite.
        """
    def __copy__(self) -> JointLimits: ...
    def __deepcopy__(self, memo: typing.Any) -> JointLimits: ...
    def __getstate__(self) -> tuple: ...
    def __init__(
        self,
        lower: numpy.typing.ArrayLike,
        upper: numpy.typing.ArrayLike,
        velocity: numpy.typing.ArrayLike,
    ) -> None: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: typing.Any) -> None: ...
    @property
    def lower(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Lower joint positions (m or rad); lower < upper for every joint.
        """
    @property
    def upper(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Upper joint positions (m or rad).
        """
    @property
    def velocity(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Largest joint speeds ``|qdot_i|`` (m/s or rad/s), > 0 (may be +inf).
        """

class JointVelocities:
    """
    Joint velocities realising a twist.

    The joint velocities that realise a desired end-effector twist, with the diagnostics of the
    inversion. Fixed size: returned by value without heap allocation.

    Attributes
    ----------
    qdot : numpy.ndarray, shape (6,)
    achieved_twist : numpy.ndarray, shape (6,)
        J qdot, the end-effector twist actually produced (frame e, translation first).
    manipulability : float
    min_singular_value, condition_number : float
    damping : float
    singular : bool
        min_singular_value < singular_threshold.
    velocity_scale : float
        Uniform factor in (0, 1] applied to keep every joint under its speed limit.
    velocity_limited : bool
    """
    def __copy__(self) -> JointVelocities: ...
    def __deepcopy__(self, memo: typing.Any) -> JointVelocities: ...
    def __getstate__(self) -> tuple: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: typing.Any) -> None: ...
    @property
    def achieved_twist(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The twist J qdot actually produced (frame e, translation first, m/s and rad/s); equals the
        requested twist away from singularities when no velocity limit is active.
        """
    @property
    def condition_number(self) -> float:
        """
        Condition number s_max / s_min of J (+inf if s_min = 0).
        """
    @property
    def damping(self) -> float:
        """
        Damping factor lambda used (0 away from singularities).
        """
    @property
    def manipulability(self) -> float:
        """
        Manipulability ``|det J|`` = product of the singular values of J.
        """
    @property
    def min_singular_value(self) -> float:
        """
        Smallest singular value of J.
        """
    @property
    def qdot(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Joint velocities (m/s or rad/s) after damping and uniform velocity-limit scaling.
        """
    @property
    def singular(self) -> bool:
        """
        True if min_singular_value < DampingOptions.singular_threshold (damping active).
        """
    @property
    def velocity_limited(self) -> bool:
        """
        True if velocity_scale < 1.
        """
    @property
    def velocity_scale(self) -> float:
        """
        Uniform factor in (0, 1] applied to the whole joint velocity vector so that every
        ``|qdot_i|`` <= velocity limit i; the direction of qdot is kept.
        """

class StepResult:
    """
    The outcome of Robot.step.

    Attributes
    ----------
    limit_reached : bool
        A joint would have passed a position limit and was clamped to it.
    joint : int
    clamped : numpy.ndarray of bool, shape (6,)
    velocity_scale : float
    """
    def __copy__(self) -> StepResult: ...
    def __deepcopy__(self, memo: typing.Any) -> StepResult: ...
    def __getstate__(self) -> tuple: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: typing.Any) -> None: ...
    @property
    def clamped(self) -> numpy.typing.NDArray[numpy.bool]:
        """
        Per joint: clamped to a limit during this step.
        """
    @property
    def joint(self) -> int:
        """
        Index (0-based) of the first clamped joint, -1 if none.
        """
    @property
    def limit_reached(self) -> bool:
        """
        True if a joint would have passed one of its position limits and was clamped to it.
        """
    @property
    def velocity_scale(self) -> float:
        """
        Uniform velocity-limit scaling applied to qdot before integrating (see JointVelocities).
        """

class InverseKinematicsResult:
    """
    The outcome of Robot.solve_inverse_kinematics.

    Attributes
    ----------
    q : numpy.ndarray, shape (6,)
    converged : bool
    iterations : int
    position_error : float
        Remaining translation error, metres.
    rotation_error : float
        Remaining rotation error, radians.
    """
    def __copy__(self) -> InverseKinematicsResult: ...
    def __deepcopy__(self, memo: typing.Any) -> InverseKinematicsResult: ...
    def __getstate__(self) -> tuple: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: typing.Any) -> None: ...
    @property
    def converged(self) -> bool:
        """
        True if both errors fell below the tolerance.
        """
    @property
    def iterations(self) -> int:
        """
        Newton iterations used.
        """
    @property
    def position_error(self) -> float:
        """
        Remaining translation error ``|t|`` of bTe(q)^-1 bTe_target, metres.
        """
    @property
    def q(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The joint positions found (within the joint limits).
        """
    @property
    def rotation_error(self) -> float:
        """
        Remaining rotation error theta of bTe(q)^-1 bTe_target, radians.
        """

class Robot:
    """
    Abstract 6-DOF robot. Concrete models: FreeFlyingCamera, CartesianGantry, Pa10Arm.

    Frames b (base) and e (end-effector); joint values in m (prismatic) or rad (revolute). The
    Jacobian maps joint velocities to the twist (v, omega) of frame e expressed in e, translation
    first, so that bTe(q + qdot dt) ~= bTe(q) exp_twist(J qdot, dt).
    """
    def __copy__(self) -> Robot: ...
    def __deepcopy__(self, memo: typing.Any) -> Robot: ...
    def __repr__(self) -> str: ...
    def clone(self) -> Robot:
        """
        An independent copy of the robot (same model, limits and state), e.g. one per simulation
        run or thread.
        """
    def forward_kinematics(self, q: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Forward kinematics bTe(q): pose of the end-effector (flange) frame in the base frame.
        Throws ValueError if q is not finite.

        Parameters
        ----------
        q : array_like, shape (6,)

        Returns
        -------
        numpy.ndarray, shape (4, 4)
        """
    def jacobian(
        self, q: numpy.typing.ArrayLike | None = None
    ) -> numpy.typing.NDArray[numpy.float64]:
        """
        Geometric Jacobian eJ(q) (6 x 6): the twist of frame e expressed in frame e (translation
        first) produced by the joint velocities, e_v = J qdot. Throws ValueError if q is
        not finite.

        Parameters
        ----------
        q : array_like, shape (6,), optional
            Joint positions; the current ones if omitted.

        Returns
        -------
        numpy.ndarray, shape (6, 6)
            e_v = J @ qdot, the twist of e expressed in e, translation first.
        """
    def joint_limit_distance(self, q: numpy.typing.ArrayLike | None = None) -> float | None:
        """
        Distance of q to the nearest joint position limit, normalised by the joint's range:
        min_i min(q_i - lower_i, upper_i - q_i) / (upper_i - lower_i), in [0, 0.5] inside the
        limits (negative outside). Joints with an infinite range are ignored; empty (None in
        Python) if no joint has a finite range, e.g. FreeFlyingCamera (docs/conventions.md,
        "Missing measurements and metrics that do not apply").

        Parameters
        ----------
        q : array_like, shape (dof,), optional
            Joint positions, rad (revolute) or m (prismatic); None: the robot's current q.
        """
    def joint_velocities(
        self,
        e_twist: numpy.typing.ArrayLike,
        *,
        singular_threshold: typing.SupportsFloat | typing.SupportsIndex = 0.05,
        max_damping: typing.SupportsFloat | typing.SupportsIndex = 0.05,
    ) -> JointVelocities:
        """
        Joint velocities realising the end-effector twist `e_twist` (frame e, m/s and rad/s) at the
        current q: damped least-squares inverse of J (see DampingOptions), then uniform scaling to
        the velocity limits. Throws ValueError for a non-finite twist, bad options, or a
        twist so large (near 1e300) that the joint velocities overflow.

        Parameters
        ----------
        e_twist : array_like, shape (6,)
            (v, omega) of frame e in e, m/s and rad/s.
        singular_threshold : float, default 0.05
            Smallest singular value of J below which damping applies and the configuration is
            reported singular (>= 0; units of J, which mix m and rad).
        max_damping : float, default 0.05
            Damping lambda at a zero singular value (>= 0); lambda^2 = (1 - (s_min / threshold)^2)
            max_damping^2 below the threshold. With max_damping >= singular_threshold / sqrt(2) (as
            with the defaults) ``|qdot| <= |twist| / singular_threshold``.

        Returns
        -------
        JointVelocities
        """
    def set_joint_limits(
        self, lower_limits: numpy.typing.ArrayLike, upper_limits: numpy.typing.ArrayLike
    ) -> None:
        """
        Replaces the joint position limits. Throws ValueError if a lower limit is not
        below its upper limit, a bound is NaN, or the current q lies outside the new limits.

        Parameters
        ----------
        lower_limits, upper_limits : array_like, shape (dof,)
            Joint position limits, rad (revolute) or m (prismatic); -inf / +inf for none.
        """
    def set_velocity_limits(self, velocity_limits: numpy.typing.ArrayLike) -> None:
        """
        Replaces the joint velocity limits (each > 0, may be +inf).

        Parameters
        ----------
        velocity_limits : array_like, shape (dof,)
            Largest joint speeds, rad/s (revolute) or m/s (prismatic).
        """
    def solve_inverse_kinematics(
        self,
        bTe: numpy.typing.ArrayLike,
        q_start: numpy.typing.ArrayLike | None = None,
        *,
        tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-10,
        max_iterations: typing.SupportsIndex = 100,
    ) -> InverseKinematicsResult:
        """
        Numerical inverse kinematics: joint positions q with bTe(q) = `bTe_target`, by damped
        Newton iterations from `q_start` (each step q += J^+ log(bTe(q)^-1 bTe_target), at most
        0.5 (m or rad) per joint, clamped to the joint limits), until the translation and rotation
        errors are below `tolerance` (m, rad) or `max_iterations` is reached. Which of several
        solutions is found depends on q_start. Throws ValueError for a non-rigid target,
        a target farther than 1e6 m from the base (naming "bTe"), a non-finite
        q_start, tolerance <= 0 or max_iterations < 1.

        Parameters
        ----------
        bTe : array_like, shape (4, 4)
            Target end-effector pose in the base frame.
        q_start : array_like, shape (6,), optional
            Starting joint positions (the current q by default); selects the solution branch.
        tolerance : float, default 1e-10
            On the translation (m) and rotation (rad) errors, > 0.
        max_iterations : int, default 100

        Returns
        -------
        InverseKinematicsResult
            Does not change the robot's state: assign ``robot.q = result.q`` to move it.
        """
    def step(
        self, qdot: numpy.typing.ArrayLike, dt: typing.SupportsFloat | typing.SupportsIndex
    ) -> StepResult:
        """
        Holds `qdot` (m/s or rad/s) for `dt` seconds (> 0): qdot is first scaled uniformly to the
        velocity limits, then q <- q + qdot dt, each joint clamped to its position limits. Reports
        which joint reached a limit. Throws ValueError for non-finite qdot or dt <= 0.

        Parameters
        ----------
        qdot : array_like, shape (6,)
            Joint velocities, m/s or rad/s.
        dt : float
            Seconds, > 0.

        Returns
        -------
        StepResult
        """
    def velocity_scale(self, qdot: numpy.typing.ArrayLike) -> float:
        """
        The uniform factor s in (0, 1] such that s ``|qdot_i|`` <= velocity limit i for every joint
        (1 if qdot already respects the limits). Throws ValueError naming "qdot" for
        NaN or inf.

        Parameters
        ----------
        qdot : array_like, shape (dof,)
            Joint velocities, rad/s (revolute) or m/s (prismatic).
        """
    def within_limits(self, q: numpy.typing.ArrayLike) -> bool:
        """
        True if lower <= q <= upper for every joint. Throws ValueError naming "q" for
        NaN or inf.

        Parameters
        ----------
        q : array_like, shape (dof,)
            Joint positions, rad (revolute) or m (prismatic).
        """
    @property
    def bTe(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        bTe at the current joint positions.
        """
    @property
    def dof(self) -> int:
        """
        Number of joints, 6.
        """
    @property
    def limits(self) -> JointLimits:
        """
        Joint position and velocity limits.
        """
    @property
    def lower_limits(self) -> numpy.typing.NDArray[numpy.float64]: ...
    @property
    def name(self) -> str:
        """
        The model's name, e.g. "Pa10Arm".
        """
    @property
    def q(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Current joint positions (m or rad).
        """
    @q.setter
    def q(self, q: numpy.typing.ArrayLike) -> None: ...
    @property
    def upper_limits(self) -> numpy.typing.NDArray[numpy.float64]: ...
    @property
    def velocity_limits(self) -> numpy.typing.NDArray[numpy.float64]: ...

class FreeFlyingCamera(Robot):
    """
    A free-flying camera: the ideal 6-DOF robot.

    The ideal robot of the paper's simulations: the commanded twist is applied exactly,
    bTe <- bTe * exp_twist(qdot, dt) (docs/conventions.md), with no joint limits and no singularity.

    Generalised coordinates: q() reports the pose as (t, u theta) = pose_vector(bTe) (metres,
    radians) and set_q / forward_kinematics read a q the same way, but the generalised velocity
    qdot is the twist (v, omega) of frame e expressed in e, not dq/dt: jacobian() is the 6 x 6
    identity in the sense e_v = J qdot, and step applies qdot exactly through the SE(3)
    exponential. The state is the pose, so integration does not suffer from the u theta
    parametrisation (no wrap at theta = pi).

    Joint limits are infinite and cannot be set; velocity limits default to +inf and may be set
    (per twist component: m/s for v, rad/s for omega) to bound the camera's speed.

    Parameters
    ----------
    bTe : array_like, shape (4, 4), optional
        Initial pose (identity by default).
    velocity_limits : array_like, shape (6,), keyword-only, optional
        Per twist component (m/s, rad/s), > 0; unlimited by default.
    """
    def __getstate__(self) -> tuple: ...
    def __init__(
        self,
        bTe: numpy.typing.ArrayLike | None = None,
        *,
        velocity_limits: numpy.typing.ArrayLike | None = None,
    ) -> None:
        """
        A free-flying frame at pose `bTe` with per-component twist limits `velocity_limits`
        (> 0, may be +inf). Throws ValueError for a non-rigid bTe or bad limits.
        """
    def __setstate__(self, arg0: typing.Any) -> None: ...
    @property
    def bTe(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The current pose (exact: the integrated state, not rebuilt from q).
        """
    @bTe.setter
    def bTe(self, bTe: numpy.typing.ArrayLike) -> None: ...

class CartesianGantry(Robot):
    """
    6-DOF Cartesian manipulator: three prismatic joints and a Z-Y-X wrist.

    Joints, in order: q = (x, y, z, yaw, pitch, roll).

    - q0, q1, q2: prismatic travel along the x, y, z axes of the base frame b (metres);
    - q3: yaw about the base z axis, q4: pitch about the rotated y axis, q5: roll about the
      rotated x axis (radians; Z-Y-X Euler angles of the wrist).

    Forward kinematics bTe(q) = Trans(q0, q1, q2) * Rz(q3) * Ry(q4) * Rx(q5): at q = 0 the
    end-effector frame coincides with the base frame (choose the base so that its z axis points
    where the tool points at rest, e.g. down toward the workspace; mount the camera with eTc).
    The wrist is singular at pitch q4 = +-90 deg (yaw and roll axes aligned); the prismatic
    part is never singular.

    Default limits (chosen for the simulations; the paper does not give its gantry's ranges):

    - travel x, y, z: [-1, 1] m each (2 m strokes centred on the home position q = 0);
    - wrist yaw, pitch, roll: [-170, 170] deg each;
    - speeds: 0.5 m/s for the prismatic joints, 90 deg/s (pi/2 rad/s) for the wrist joints.

    Parameters
    ----------
    q : array_like, shape (6,), optional
        Initial joint positions (home = 0 by default), within the limits.
    lower_limits, upper_limits, velocity_limits : array_like, shape (6,), keyword-only, optional
        Replace the defaults (m, rad, m/s, rad/s).
    """
    @staticmethod
    def default_limits() -> JointLimits:
        """
        The documented default limits (see the class comment).
        """
    @staticmethod
    def home() -> numpy.typing.NDArray[numpy.float64]:
        """
        The home configuration q = 0 (centre of travel, wrist at zero).
        """
    def __getstate__(self) -> tuple: ...
    def __init__(
        self,
        q: numpy.typing.ArrayLike | None = None,
        *,
        lower_limits: numpy.typing.ArrayLike | None = None,
        upper_limits: numpy.typing.ArrayLike | None = None,
        velocity_limits: numpy.typing.ArrayLike | None = None,
    ) -> None:
        """
        A gantry with `limits` (validated) at joint positions `q` (within the limits).
        """
    def __setstate__(self, arg0: typing.Any) -> None: ...
    def inverse_kinematics(
        self, bTe: numpy.typing.ArrayLike
    ) -> numpy.typing.NDArray[numpy.float64]:
        """
        Closed-form inverse kinematics: the joint positions giving `bTe`, with pitch in
        [-90, 90] deg and yaw, roll in (-180, 180] deg (roll = 0 at the wrist singularity). Does
        not check the joint limits (set_q does). Throws ValueError for a non-rigid bTe.

        Parameters
        ----------
        bTe : array_like, shape (4, 4)
            Pose of the end effector in the base frame (metres).
        """

class Pa10Arm(Robot):
    """
    Mitsubishi PA-10 arm, 6-DOF version (PA-10-6C).

    Joints, in order (Mitsubishi names): S1 (shoulder yaw, about the vertical base axis),
    S2 (shoulder pitch), E1 (elbow pitch), E2 (forearm roll), W1 (wrist pitch), W2 (flange roll).
    All revolute, radians. q = 0 is the manufacturer's zero: the arm stretched straight up along
    the base z axis, flange frame parallel to the base frame at height d1 + a2 + d4 + d6 =
    1.317 m. Positive S2, E1, W1 tilt the arm towards the base +x axis (right-handed about the
    y axis of the links, seen at S1 = 0).

    Kinematics: standard DH (see DhParameters), frame 6 = the flange (end-effector) frame e::

        joint | d (m)  | a (m)  | alpha  | theta offset
        S1    | 0.317  | 0      | -pi/2  | 0
        S2    | 0      | 0.450  | 0      | -pi/2
        E1    | 0      | 0      | +pi/2  | +pi/2
        E2    | 0.480  | 0      | -pi/2  | 0
        W1    | 0      | 0      | +pi/2  | 0
        W2    | 0.070  | 0      | 0      | 0

    Equivalently bTe = Rz(S1) Tz(d1) Ry(S2) Tz(a2) Ry(E1) Rz(E2) Tz(d4) Ry(W1) Rz(W2) Tz(d6)
    (the tests check both forms agree). Lengths from the public PA-10 descriptions: shoulder
    height 317 mm, upper arm 450 mm, forearm (elbow to wrist centre) 480 mm, wrist centre to
    tool flange 70 mm; the wrist is spherical (E2, W1, W2 axes meet at the wrist centre).

    Default joint limits (from public PA-10 data sheets and papers; sources differ on E1 and W2,
    where the first value is used here, the alternative is given in parentheses)::

        S1 +-177 deg, S2 +-91 deg, E1 +-137 deg (+-143), E2 +-255 deg, W1 +-165 deg,
        W2 +-360 deg (+-270).

    Default joint speed limits: 57 deg/s (1 rad/s) for S1 and S2, 114 deg/s (2 rad/s) for E1,
    E2, W1 and W2 (the published figures are 57 and 114 deg/s, i.e. 1 and 2 rad/s to 0.5 %; some
    sources list higher wrist speeds, so these are conservative).
    These values could not be checked against the manufacturer's manual here: treat them as
    documented nominal values, and set your own with set_joint_limits / set_velocity_limits.

    Singularities: elbow straight (E1 = 0, the arm stretched: includes q = 0), wrist (W1 = 0,
    E2 and W2 aligned), shoulder (wrist centre on the S1 axis).
    Home configuration (away from all three): S1 = 0, S2 = 30 deg, E1 = 90 deg, E2 = 0,
    W1 = 60 deg, W2 = 0: the wrist centre at (0.450 sin 30 + 0.480 sin 120, 0,
    0.317 + 0.450 cos 30 + 0.480 cos 120) = (0.6407, 0, 0.4667) m and the flange pointing
    straight down (e z axis = -b z) at (0.6407, 0, 0.3967) m, bRe = Ry(180 deg).

    Parameters
    ----------
    q : array_like, shape (6,), optional
        Initial joint positions (home by default), within the limits.
    lower_limits, upper_limits, velocity_limits : array_like, shape (6,), keyword-only, optional
        Replace the defaults (rad, rad/s).
    """

    a2: typing.ClassVar[float] = 0.45
    d1: typing.ClassVar[float] = 0.317
    d4: typing.ClassVar[float] = 0.48
    d6: typing.ClassVar[float] = 0.07
    @staticmethod
    def default_limits() -> JointLimits:
        """
        The documented default joint and speed limits (radians, rad/s).
        """
    @staticmethod
    def dh_table() -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 4]"]:
        """
        The DH table above, one row per joint S1..W2.

        Returns
        -------
        numpy.ndarray, shape (6, 4)
            Standard DH parameters, columns d (m), a (m), alpha (rad), theta offset (rad).
        """
    @staticmethod
    def home() -> numpy.typing.NDArray[numpy.float64]:
        """
        The home configuration (0, 30, 90, 0, 60, 0) deg, in radians.
        """
    def __getstate__(self) -> tuple: ...
    def __init__(
        self,
        q: numpy.typing.ArrayLike | None = None,
        *,
        lower_limits: numpy.typing.ArrayLike | None = None,
        upper_limits: numpy.typing.ArrayLike | None = None,
        velocity_limits: numpy.typing.ArrayLike | None = None,
    ) -> None:
        """
        A PA-10 with `limits` (validated) at joint positions `q` (within the limits).
        """
    def __setstate__(self, arg0: typing.Any) -> None: ...

class EyeInHand:
    """
    A camera mounted on the end-effector at eTc (x_e = eRc x_c + e_t_c). The twist transform
    eVc = twist_transform(eTc) is computed once: for the same rigid motion, the end-effector
    twist is e_v = eVc c_v (both translation first, each expressed in its own frame).

    Parameters
    ----------
    eTc : array_like, shape (4, 4), optional
        Pose of the camera in the end-effector frame (default identity).
    """
    def __copy__(self) -> EyeInHand: ...
    def __deepcopy__(self, memo: typing.Any) -> EyeInHand: ...
    def __getstate__(self) -> tuple: ...
    def __init__(self, eTc: numpy.typing.ArrayLike | None = None) -> None:
        """
        Throws ValueError unless eTc is finite with a rotation block.
        """
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: typing.Any) -> None: ...
    def bTc(self, robot: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        bTc = bTe(q) * eTc: the camera pose in the robot base frame at the robot's current q.

        Parameters
        ----------
        robot : Robot or array_like, shape (4, 4)
            The robot (its current bTe(q) is used), or an end-effector pose bTe in the base frame.
        """
    def camera_jacobian(self, robot: Robot) -> numpy.typing.NDArray[numpy.float64]:
        """
        The camera Jacobian cJ(q) = cVe eJ(q): c_v = cJ qdot, at the robot's current q.

        Parameters
        ----------
        robot : Robot
            The robot carrying the camera, at its current q.
        """
    def camera_twist(self, e_twist: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        The camera twist c_v = cVe e_v of an end-effector twist.

        Parameters
        ----------
        e_twist : array_like, shape (6,)
            End-effector twist (v, omega) in the end-effector frame e, m/s and rad/s.
        """
    def end_effector_twist(
        self, c_twist: numpy.typing.ArrayLike
    ) -> numpy.typing.NDArray[numpy.float64]:
        """
        The end-effector twist e_v = eVc c_v producing the camera twist `c_twist` (camera frame,
        m/s and rad/s). Throws ValueError for a non-finite twist.

        Parameters
        ----------
        c_twist : array_like, shape (6,)
            Camera twist (v, omega) in the camera frame c, m/s and rad/s.
        """
    def joint_velocities(
        self,
        robot: Robot,
        c_twist: numpy.typing.ArrayLike,
        *,
        singular_threshold: typing.SupportsFloat | typing.SupportsIndex = 0.05,
        max_damping: typing.SupportsFloat | typing.SupportsIndex = 0.05,
    ) -> JointVelocities:
        """
        Joint velocities realising the camera twist `c_twist` on `robot` at its current q: the
        twist is moved to the end-effector (eVc) and inverted by Robot.joint_velocities (damped
        near singularities, scaled to the velocity limits). achieved_twist of the result is the
        end-effector twist; the camera twist actually produced is camera_twist(achieved_twist).

        Parameters
        ----------
        robot : Robot
        c_twist : array_like, shape (6,)
            (v, omega) of the camera in its own frame, m/s and rad/s.
        singular_threshold : float, default 0.05
            Smallest singular value of J below which damping applies and the configuration is
            reported singular (>= 0; units of J, which mix m and rad).
        max_damping : float, default 0.05
            Damping lambda at a zero singular value (>= 0); lambda^2 = (1 - (s_min / threshold)^2)
            max_damping^2 below the threshold. With max_damping >= singular_threshold / sqrt(2) (as
            with the defaults) ``|qdot| <= |twist| / singular_threshold``.

        Returns
        -------
        JointVelocities
            achieved_twist is the end-effector twist; camera_twist(achieved_twist) is the camera's.
        """
    @property
    def cVe(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        cVe = eVc^-1.
        """
    @property
    def eTc(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The mounting pose eTc.
        """
    @property
    def eVc(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        eVc = [[eRc, [e_t_c]x eRc], [0, eRc]] (6 x 6).
        """

class SchemeTraits:
    """
    One scheme's entry in the registry: its name and what it needs. `monocular`: runs with one
    camera; `stereo`: runs with a stereo rig (the controlled frame is then its cyclopean frame;
    a scheme that is stereo only needs the rig); `pose`: its feature is
    a pose (it needs a pose estimate, not only pixels); `interaction`: takes the choice of where
    interaction matrices are evaluated; `needs_model`: its features need the camera (or rig)
    model, not only the measurement; `simulated`: simulate() and ServoSimulation run it (the
    others only through Servo); `measurement`: how its measurement is given; `summary`: one
    line for docstrings and listings.

    Attributes
    ----------
    name : str
        The scheme's name, as `simulate` and `Servo` take it.
    monocular, stereo, pose, interaction, needs_model, simulated : bool
        See above.
    measurement : {'pixels_and_depths', 'stereo_pixels', 'pose', 'image_and_pose'}
    summary : str
    """
    def __copy__(self) -> SchemeTraits: ...
    def __deepcopy__(self, arg0: typing.Any) -> SchemeTraits: ...
    def __eq__(self, arg0: SchemeTraits) -> bool: ...
    def __getstate__(self) -> tuple: ...
    def __hash__(self) -> int: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: typing.Any) -> None: ...
    @property
    def interaction(self) -> bool: ...
    @property
    def measurement(self) -> str: ...
    @property
    def monocular(self) -> bool: ...
    @property
    def name(self) -> str: ...
    @property
    def needs_model(self) -> bool: ...
    @property
    def pose(self) -> bool: ...
    @property
    def simulated(self) -> bool: ...
    @property
    def stereo(self) -> bool: ...
    @property
    def summary(self) -> str: ...

class CentroidDepthFeature:
    """
    s = ln Z_g for the centroid P_g = (X_g, Y_g, Z_g) of points (n, 3) in the camera frame
    (metres). The centroid moves as a point of the object, P_g_dot = -v + [P_g]x omega, so

    ::

        L = (0, 0, -1, -Y_g, X_g, 0) / Z_g

    (the depth row of eq. 4 divided by Z_g). No heap allocation per update once sized.

    As a member of a `Servo` task (``Servo([..., CentroidDepthFeature()])``) it is measured from the
    pixels and depths of the servo's camera (or the rig's 3D points).
    """
    def __copy__(self) -> CentroidDepthFeature: ...
    def __deepcopy__(self, memo: typing.Any) -> CentroidDepthFeature: ...
    def __getstate__(self) -> tuple: ...
    def __init__(self) -> None: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: typing.Any) -> None: ...
    def set_desired_from_points(self, points_d: numpy.typing.ArrayLike) -> None:
        """
        s* from the points (n >= 1, finite, centroid Z_g > 0) in the desired camera frame.

        Parameters
        ----------
        points_d : array_like (n, 3)
            Points in the desired camera frame, metres.
        """
    def update_from_points(self, points_c: numpy.typing.ArrayLike) -> None:
        """
        s and L from the points (n, 3) in the current camera frame (finite, Z_g > 0).

        Parameters
        ----------
        points_c : array_like (n, 3)
            Points in the current camera frame, metres.
        """
    @property
    def desired(self) -> numpy.typing.NDArray[numpy.float64]: ...
    @property
    def error(self) -> numpy.typing.NDArray[numpy.float64]: ...
    @property
    def interaction_matrix(self) -> numpy.typing.NDArray[numpy.float64]: ...
    @property
    def value(self) -> numpy.typing.NDArray[numpy.float64]: ...

class TaskFeature:
    """
    A feature family fed from a Measurement. Built-in members keep their family's
    allocation-free update; a member may offer its law's own matrices (the closed-form inverse
    of the pose features, the partitioned law's A and b), which Servo uses when the member is
    the whole task.

    In Python, a built-in member is made by `image_point_task_feature`,
    `target_line_task_feature`, `centroid_depth_task_feature`, `points_with_depth_task_feature` or
    `points_3d_task_feature`; each `Servo` built from it gets its own member, made with the servo's
    camera.

    Attributes
    ----------
    name : str
        The member's name in error messages ("image_points", "centroid_depth", a user's class).
    """
    def __init__(self, name: typing.Any = None) -> None:
        """
        The base of a user's feature written in Python: subclass it and define
        ``update(measurement) -> (s, L)`` (measurement: a dict of the sample's fields 'pixels',
        'depths', 'right', 'points', 'cTo', 'image'; s (m,), L (m, 6) in the controlled frame) and
        optionally ``desired`` (an array (m,), or a method of the desired measurement). In a `Servo`
        stack it takes part as a built-in member does; its s and L are checked at every update (a wrong
        shape, NaN or inf: ValueError naming the feature).

        Parameters
        ----------
        name : str, optional
            The feature's name in error messages; default the subclass's name.
        """
    def __reduce__(self) -> tuple: ...
    def __repr__(self) -> str: ...
    @property
    def name(self) -> str:
        """
        The member's name in error messages ("image_points", "centroid_depth", a user's class).
        """

class JointLimitAvoidance:
    """
    Joint-limit avoidance as a secondary task (Chaumette and Marchand 2001, "A redundancy-based
    iterative approach for avoiding joint limits: application to visual servoing", the
    gradient-projection form): with the range dq_i = upper_i - lower_i and the activation
    thresholds l_i = lower_i + activation dq_i, u_i = upper_i - activation dq_i, the cost
    h(q) = 1/2 sum_i (q_i - u_i)^2 [q_i > u_i] + (q_i - l_i)^2 [q_i < l_i] is zero in the middle
    of the range and grows near the limits; the secondary joint velocity g = -gain grad h is
    projected in the null space of the main task (Projector) and added to it. With the classical
    projector it acts only where the task leaves free joints (never with 6 independent features
    on 6 joints); with projector='norm' (Marey and Chaumette 2010) it has n - 1 free directions.

    Parameters
    ----------
    activation : float, default 0.1
        Fraction rho of each joint's range, at each end, where the cost is active, (0, 0.5).
    gain : float, default 2.0
        kappa (1/s).
    """
    def __copy__(self) -> JointLimitAvoidance: ...
    def __deepcopy__(self, memo: typing.Any) -> JointLimitAvoidance: ...
    def __eq__(self, arg0: typing.Any) -> typing.Any: ...
    def __getstate__(self) -> tuple: ...
    def __hash__(self) -> int: ...
    def __init__(
        self,
        activation: typing.SupportsFloat | typing.SupportsIndex = 0.1,
        gain: typing.SupportsFloat | typing.SupportsIndex = 2.0,
    ) -> None: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: typing.Any) -> None: ...
    @property
    def activation(self) -> float:
        """
        Fraction rho of each joint's range, at each end, where the cost is active, (0, 0.5).
        """
    @property
    def enabled(self) -> bool: ...
    @property
    def gain(self) -> float:
        """
        kappa (1/s) of g = -kappa grad h, > 0.
        """

class ServoOutput:
    """
    What one Servo.update returns. Arrays are sized once the desired features are set; no
    heap allocation per update.

    Attributes
    ----------
    status : str
        'ok', 'singular', 'estimation_failed' or 'non_finite' (twist zero unless 'ok').
    twist : ndarray (6,)
        Twist (v, omega) of the controlled frame in that frame, m/s and rad/s.
    twist_e : ndarray (6,)
    error : ndarray (m,)
        e = s - s*.
    error_norm : float
        ||e||.
    interaction_matrix : ndarray (m, 6)
        L of the update (controlled-frame twist).
    condition_number : float
        Condition number of L (see ControlOutput).
    rank : int
        Numerical rank of L.
    gain : float
        lambda(||e||) used, 1/s.
    saturation_scale : float
    control_status : str
        'ok', 'ill_conditioned' or 'singular' (ControlLaw).
    time : float
        Time of the update, s (0 if none was given).
    has_time : bool
        Whether the update was given a time.
    weights : numpy.ndarray (m,) or None
        Row weights of the robust or matched-points law (0 on unmatched points' rows).
    matched_points : int
        Points that entered the law (all n without ``ids``).
    """
    def __copy__(self) -> ServoOutput: ...
    def __deepcopy__(self, memo: typing.Any) -> ServoOutput: ...
    def __getstate__(self) -> tuple: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: typing.Any) -> None: ...
    @property
    def condition_number(self) -> float: ...
    @property
    def control_status(self) -> str:
        """
        Numerical state of the inversion of L (ControlLaw; of J in joint space).
        """
    @property
    def error(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Error e = s - s* (m,) and interaction matrix L (m, 6) of the update.
        """
    @property
    def error_norm(self) -> float:
        """
        ||e|| (||b|| for the laws on A and b), the gain lambda(||e||) used (1/s), the condition
        number of L (see ControlOutput), its numerical rank and the saturation factor in (0, 1].
        """
    @property
    def gain(self) -> float: ...
    @property
    def has_time(self) -> bool: ...
    @property
    def interaction_matrix(self) -> numpy.typing.NDArray[numpy.float64]: ...
    @property
    def matched_points(self) -> int: ...
    @property
    def norm_weight(self) -> float:
        """
        Weight in [0, 1] of the norm law and projector (projector='norm'; 0 otherwise).
        """
    @property
    def qdot(self) -> typing.Any:
        """
        Joint velocities (n,) when a robot Jacobian was given (set_joint_state), else empty:
        qdot = -lambda (L cVe eJe)^+ e + P g (A and b of the partitioned and photometric laws in
        place of L and e), and the secondary part P g alone.
        """
    @property
    def qdot_secondary(self) -> typing.Any:
        """
        The projected secondary part P g of qdot (n,), else None.
        """
    @property
    def rank(self) -> int: ...
    @property
    def saturation_scale(self) -> float: ...
    @property
    def status(self) -> str: ...
    @property
    def time(self) -> float:
        """
        Time (s) of the update; 0 when none was given (has_time false): never NaN.
        """
    @property
    def twist(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Twist (v, omega) of the controlled frame in that frame (m/s, rad/s), after saturation;
        zero unless status is 'ok'.
        """
    @property
    def twist_e(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The same motion as the end-effector twist, twist_transform(eTc) * twist.
        """
    @property
    def weights(self) -> typing.Any:
        """
        Row weights w (m,) of the robust or matched-points law (ControlLaw.compute_weighted: 0
        for the rows of unmatched points), else empty; the number of matched points (n without
        Measurement.ids).
        """

class ServoOptions:
    """
    How the Servo controls. Every field has a documented default.

    The options `Servo` takes as keywords, as one value (``Servo(...).options``); its field list,
    ``ServoOptions.fields()``, gives every keyword's name, default and doc.

    Parameters
    ----------
    scheme : str, default 'ibvs'
        A scheme name (see `schemes`).
    gain : float, tuple or AdaptiveGain, default 0.5
        lambda (1/s), or (gain_at_zero, gain_at_infinity, slope_at_zero) for an adaptive gain in
        ||e||.
    interaction : {'current', 'desired', 'mean'}, default 'current'
        Where image-point interaction matrices are evaluated ('ibvs', 'stereo_ibvs').
    three_d : {'true', 'estimated'}, default 'true'
        Source of the 3D data (depths, 3D points, pose): given with each measurement, or estimated
        from the pixels (POSIT, or the rig's triangulation).
    refine_pose : bool, default False
        Refine POSIT poses by Levenberg-Marquardt (a coplanar target is always refined).
    singular_threshold : float, default 1e-06
        Relative singular-value threshold of the pseudo-inverse, in [0, 1): a singular value dropped
        below it makes the status 'singular'.
    condition_limit : float, default 10000.0
        Condition number of L above which an update is ill-conditioned (> 1): the twist is still
        commanded, the output's control_status is 'ill_conditioned' (the twist is large because L is
        nearly singular).
    max_linear_speed : float, default inf
        Twist saturation (m/s, > 0; inf: none), direction kept.
    max_angular_speed : float, default inf
        Twist saturation (rad/s, > 0; inf: none), direction kept.
    smooth_start : float, default 0.0
        mu (1/s, >= 0; 0: off) of the smooth start (continuous sequencing, Mansard and Chaumette
        2007): v(t) = -lambda L^+ e + exp(-mu (t - t0)) lambda L^+(t0) e(t0), t0 the first update;
        the first twist is zero and the velocity rises with the time constant 1/mu to the plain law.
        Needs the time of each update.
    projector : {'classical', 'norm'}, default 'classical'
        Projector of the secondary tasks in joint-space control (see JointLimitAvoidance).
    norm_switch : float, default 0.1
        Projector 'norm': fraction of the first ||e|| where the hand-over to the classical law
        starts (it ends at half of it), (0, 1].
    joint_limit_avoidance : bool or JointLimitAvoidance, default False
        Joint-limit avoidance as a secondary task (True, or a JointLimitAvoidance; joint-space
        control with joint limits).
    robust : {'none', 'huber', 'tukey'}, default 'none'
        M-estimator of the robust law v = -lambda (W L)^+ W e: 'none' (the plain law), 'huber' or
        'tukey', with weights (scale: the median absolute deviation) of the residuals of the fit e ~
        L x, iterated; for the laws on a stacked L and e (the point schemes), not the closed-form
        inverse of the pose schemes.
    robust_tuning : float, default 0.0
        Tuning constant of the M-estimator (>= 0; 0: its default, 1.345 Huber, 4.6851 Tukey).
    robust_min_scale : float, default 1e-06
        Floor of the robust scale, in the units of e (>= 0).
    min_points : int, default 0
        With matched points (ids): the fewest an update needs (0: the fewest that give a full-rank
        L).

    Raises
    ------
    ValueError
        An unknown keyword or scheme, a value out of its range (the message names the field).
    """

    __hash__: typing.ClassVar[None] = None
    __signature__: typing.ClassVar[inspect.Signature]
    @staticmethod
    def fields() -> list:
        """
        The field list: one entry per keyword.

        Returns
        -------
        list of tuple (str, object, str)
            (name, default, doc) of each keyword, in the order of the signatures.
        """
    def __copy__(self) -> ServoOptions: ...
    def __deepcopy__(self, memo: typing.Any) -> ServoOptions: ...
    def __eq__(self, arg0: typing.Any) -> typing.Any: ...
    def __getstate__(self) -> tuple: ...
    def __init__(
        self,
        scheme: str = "ibvs",
        *,
        gain: float | tuple[float, float, float] | AdaptiveGain = 0.5,
        interaction: str = "current",
        three_d: str = "true",
        refine_pose: bool = False,
        singular_threshold: float = 1e-06,
        condition_limit: float = 10000.0,
        max_linear_speed: float = ...,
        max_angular_speed: float = ...,
        smooth_start: float = 0.0,
        projector: str = "classical",
        norm_switch: float = 0.1,
        joint_limit_avoidance: bool | JointLimitAvoidance = False,
        robust: str = "none",
        robust_tuning: float = 0.0,
        robust_min_scale: float = 1e-06,
        min_points: int = 0,
    ) -> None:
        """
        Validates the options (ValueError naming the field).
        """
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: typing.Any) -> None: ...
    @property
    def condition_limit(self) -> typing.Any:
        """
        Condition number of L above which an update is ill-conditioned (> 1): the twist is still commanded, the output's control_status is 'ill_conditioned' (the twist is large because L is nearly singular).
        """
    @property
    def gain(self) -> typing.Any:
        """
        lambda (1/s), or (gain_at_zero, gain_at_infinity, slope_at_zero) for an adaptive gain in ||e||.
        """
    @property
    def interaction(self) -> typing.Any:
        """
        Where image-point interaction matrices are evaluated ('ibvs', 'stereo_ibvs').
        """
    @property
    def joint_limit_avoidance(self) -> typing.Any:
        """
        Joint-limit avoidance as a secondary task (True, or a JointLimitAvoidance; joint-space control with joint limits).
        """
    @property
    def max_angular_speed(self) -> typing.Any:
        """
        Twist saturation (rad/s, > 0; inf: none), direction kept.
        """
    @property
    def max_linear_speed(self) -> typing.Any:
        """
        Twist saturation (m/s, > 0; inf: none), direction kept.
        """
    @property
    def min_points(self) -> typing.Any:
        """
        With matched points (ids): the fewest an update needs (0: the fewest that give a full-rank L).
        """
    @property
    def norm_switch(self) -> typing.Any:
        """
        Projector 'norm': fraction of the first ||e|| where the hand-over to the classical law starts (it ends at half of it), (0, 1].
        """
    @property
    def projector(self) -> typing.Any:
        """
        Projector of the secondary tasks in joint-space control (see JointLimitAvoidance).
        """
    @property
    def refine_pose(self) -> typing.Any:
        """
        Refine POSIT poses by Levenberg-Marquardt (a coplanar target is always refined).
        """
    @property
    def robust(self) -> typing.Any:
        """
        M-estimator of the robust law v = -lambda (W L)^+ W e: 'none' (the plain law), 'huber' or 'tukey', with weights (scale: the median absolute deviation) of the residuals of the fit e ~ L x, iterated; for the laws on a stacked L and e (the point schemes), not the closed-form inverse of the pose schemes.
        """
    @property
    def robust_min_scale(self) -> typing.Any:
        """
        Floor of the robust scale, in the units of e (>= 0).
        """
    @property
    def robust_tuning(self) -> typing.Any:
        """
        Tuning constant of the M-estimator (>= 0; 0: its default, 1.345 Huber, 4.6851 Tukey).
        """
    @property
    def scheme(self) -> typing.Any:
        """
        The scheme (a name of the registry).
        """
    @property
    def singular_threshold(self) -> typing.Any:
        """
        Relative singular-value threshold of the pseudo-inverse, in [0, 1): a singular value dropped below it makes the status 'singular'.
        """
    @property
    def smooth_start(self) -> typing.Any:
        """
        mu (1/s, >= 0; 0: off) of the smooth start (continuous sequencing, Mansard and Chaumette 2007): v(t) = -lambda L^+ e + exp(-mu (t - t0)) lambda L^+(t0) e(t0), t0 the first update; the first twist is zero and the velocity rises with the time constant 1/mu to the plain law. Needs the time of each update.
        """
    @property
    def three_d(self) -> typing.Any:
        """
        Source of the 3D data (depths, 3D points, pose): given with each measurement, or estimated from the pixels (POSIT, or the rig's triangulation).
        """

class Servo:
    """
    One visual servo task (ViSP users: a vpServo). Built once from the scheme and the models
    the controller knows; the desired state is set from a desired pose (set_desired_pose) or
    taught by showing (set_desired_measurement); then per sample update(measurement, t).

    The control law is v = -lambda L^+ e, eq. (44) (v = -lambda L^-1 e with the closed-form
    inverse of the pose schemes, eq. 72; v = -lambda A^+ b with the law's own A and b for
    partitioned IBVS, ControlLaw.compute_partitioned, and for photometric servoing, its 6-row
    form of L^t L), saturated, and moved to the end effector through eTc (ControlLaw). Eye-to-hand
    (configuration='eye_to_hand', set_end_effector_pose every sample), s_dot = -L cVe v_e, so the
    end-effector twist is twist_e = -eVc v with v the law's twist (the camera's motion relative to
    the target). Joint space (set_joint_state every sample, ViSP's EYEINHAND_L_cVe_eJe): qdot =
    -lambda J^+ e with J = L cVe eJe (m x n, any number n of joints; -L cVe eJe eye-to-hand; A and b
    in place of L and e where the scheme's law has them, so that the camera twist of n >= 6
    independent joints is the Cartesian law's), plus the secondary tasks (set_secondary_task,
    joint-limit avoidance) projected by the Projector; twist and twist_e are then those the joint
    velocities produce. The twist saturation applies to the Cartesian law only. With
    three_d='estimated' the 3D part of each measurement (depths, 3D points, pose) is estimated
    from its pixels, by POSIT or by the rig, exactly as in simulate(). A numerical failure is a
    status of the output (never an exception, never NaN); bad input (wrong shapes or counts, NaN,
    non-positive depths, update before a desired state) throws ValueError naming the
    argument.

    Pixels are given as the image shows them: with a model camera that has lens distortion
    (Camera.has_distortion) Servo undistorts them (Camera.try_undistort) before POSIT and the
    features, which work on undistorted pixels; without distortion they are used as given.

    Per update there is no heap allocation once the first update has sized the workspaces
    (three_d='true' or POSIT; the stereo rigid fit allocates small temporaries).

    Parameters
    ----------
    scheme : str or list
        One of the names of the scheme registry (`schemes`):

        - 'ibvs': image points, eq. (2) (takes `interaction`).
        - 'ibvs_depth': image points with their depths, eq. (4).
        - 'points3d': 3D points, eq. (16) (triangulated by a rig, or back-projected pixels and
          depths).
        - 'stereo_ibvs': left and right image points (stereo rig) (takes `interaction`).
        - 'stereo_disparity': stereo points (u, v, disparity), eq. (12) (stereo rig).
        - 'pose_fp': object pose in the frame F_p, eqs. (21)-(32).
        - 'pbvs': classic camera-pose PBVS (straight camera path).
        - 'pbvs_object': object pose in the camera frame, eq. (29).
        - '2.5d': 2 1/2 D (Malis, Chaumette and Boudet 1999): image point and log-depth of the
          target centroid, u theta of c*Rc.
        - 'polar': polar image points (rho, theta) (takes `interaction`).
        - 'partitioned': partitioned IBVS (Corke and Hutchinson 2001), its partitioned law.
        - 'moments': discrete image moments of the points (Tahri and Chaumette 2005).
        - 'lines': image lines (rho, theta) of the target polygon's edges (takes `interaction`).
        - 'ellipses': image ellipses of the circles through consecutive point triples (takes
          `interaction`).
        - 'photometric': the image intensities (Collewet and Marchand 2011), Gauss-Newton law (takes
          `interaction`).

        Or a list of features, stacked into one task (e = (e_1, ...), L = (L_1; ...)): each a
        `TaskFeature` (`image_point_task_feature`, `target_line_task_feature`,
        `centroid_depth_task_feature`, ...), a feature family measured as pixels and depths
        (`ImagePointFeatures`, `PointsWithDepthFeatures`, `Points3DFeatures`, `PolarPointFeatures`,
        `PointMomentFeatures`: its camera must be `camera`), a `CentroidDepthFeature`, or a user's
        object with ``update(measurement) -> (s, L)`` (measurement: a dict of the sample's fields
        'pixels', 'depths', 'right', 'points', 'cTo', 'image'; s (m,), L (m, 6)) and optionally
        ``desired`` (m,) and ``name``. More with `add_feature`. A stack is measured as
        ``(pixels, depths)`` (or keywords) and runs every option below as a named scheme does.
    camera : Camera, optional
        The camera model (monocular schemes). With lens distortion, give the pixels as the image
        shows them: they are undistorted by this model before POSIT and the features.
    rig : StereoRig, optional
        The rig model (stereo schemes; points3d and the pose schemes use it when no camera is
        given: the controlled frame is then its cyclopean frame).
    target : array_like (n, 3), optional
        Target model in the object frame, metres: needed by `set_desired_pose` and by
        ``three_d='estimated'`` (n >= 4).
    eTc : array_like (4, 4), default identity
        Pose of the controlled frame in the end-effector frame (eye-in-hand).
    configuration : {'eye_in_hand', 'eye_to_hand'}, default 'eye_in_hand'
        Eye-in-hand: the camera rides on the end effector at `eTc`; eye-to-hand: the camera is
        fixed at `bTc` and observes a target carried by the end effector.
    bTc : array_like (4, 4), optional
        Pose of the fixed camera (controlled frame) in the robot base frame (eye-to-hand).
    joint_limits : tuple (lower, upper) of (n,) arrays, optional
        Joint limits for joint-limit avoidance (m or rad).
    plane : TexturedPlane, optional
        Scheme 'photometric': the textured plane (its frame is the object frame), from which
        `set_desired_pose` renders the desired image.
    dof : sequence of 6 bool, optional
        The camera DoF the task controls (vx, vy, vz, wx, wy, wz). Cartesian law: the others get a
        zero twist and the law is on L's controlled columns; joint space (``eJe`` given): the task
        Jacobian is L S S^t cVe eJe, the uncontrolled DoF's rows of cVe eJe zeroed. Default all six.
    gain : float, tuple or AdaptiveGain, default 0.5
        lambda (1/s), or (gain_at_zero, gain_at_infinity, slope_at_zero) for an adaptive gain in
        ||e||.
    interaction : {'current', 'desired', 'mean'}, default 'current'
        Where image-point interaction matrices are evaluated ('ibvs', 'stereo_ibvs').
    three_d : {'true', 'estimated'}, default 'true'
        Source of the 3D data (depths, 3D points, pose): given with each measurement, or estimated
        from the pixels (POSIT, or the rig's triangulation).
    refine_pose : bool, default False
        Refine POSIT poses by Levenberg-Marquardt (a coplanar target is always refined).
    singular_threshold : float, default 1e-06
        Relative singular-value threshold of the pseudo-inverse, in [0, 1): a singular value dropped
        below it makes the status 'singular'.
    condition_limit : float, default 10000.0
        Condition number of L above which an update is ill-conditioned (> 1): the twist is still
        commanded, the output's control_status is 'ill_conditioned' (the twist is large because L is
        nearly singular).
    max_linear_speed : float, default inf
        Twist saturation (m/s, > 0; inf: none), direction kept.
    max_angular_speed : float, default inf
        Twist saturation (rad/s, > 0; inf: none), direction kept.
    smooth_start : float, default 0.0
        mu (1/s, >= 0; 0: off) of the smooth start (continuous sequencing, Mansard and Chaumette
        2007): v(t) = -lambda L^+ e + exp(-mu (t - t0)) lambda L^+(t0) e(t0), t0 the first update;
        the first twist is zero and the velocity rises with the time constant 1/mu to the plain law.
        Needs the time of each update.
    projector : {'classical', 'norm'}, default 'classical'
        Projector of the secondary tasks in joint-space control (see JointLimitAvoidance).
    norm_switch : float, default 0.1
        Projector 'norm': fraction of the first ||e|| where the hand-over to the classical law
        starts (it ends at half of it), (0, 1].
    joint_limit_avoidance : bool or JointLimitAvoidance, default False
        Joint-limit avoidance as a secondary task (True, or a JointLimitAvoidance; joint-space
        control with joint limits).
    robust : {'none', 'huber', 'tukey'}, default 'none'
        M-estimator of the robust law v = -lambda (W L)^+ W e: 'none' (the plain law), 'huber' or
        'tukey', with weights (scale: the median absolute deviation) of the residuals of the fit e ~
        L x, iterated; for the laws on a stacked L and e (the point schemes), not the closed-form
        inverse of the pose schemes.
    robust_tuning : float, default 0.0
        Tuning constant of the M-estimator (>= 0; 0: its default, 1.345 Huber, 4.6851 Tukey).
    robust_min_scale : float, default 1e-06
        Floor of the robust scale, in the units of e (>= 0).
    min_points : int, default 0
        With matched points (ids): the fewest an update needs (0: the fewest that give a full-rank
        L).

    Notes
    -----
    A measurement is given positionally, read according to the scheme: ``(pixels, depths)``
    ((n, 2) pixels, (n,) metres) for 'ibvs', 'ibvs_depth', 'points3d'; ``(left, right)`` for the
    stereo schemes; the (n, 3) points for 'points3d' with a rig; the pose cTo ((4, 4), or an object
    with ``.A`` such as spatialmath's SE3) for the pose schemes; with ``three_d='estimated'`` the
    pixels alone (or ``(left, right)``); ``(image, cTo)`` for 'photometric' (the camera's
    (height, width) intensities and the plane's pose, whose depth enters L; Gauss-Newton law
    v = -lambda (L^t L)^-1 L^t e, Collewet and Marchand 2011). Or by keywords: ``pixels=``,
    ``depths=``, ``right=``, ``points=``, ``cTo=``, ``image=``.

    Matched points ('ibvs', 'ibvs_depth', 'polar', 'points3d', 'stereo_ibvs',
    'stereo_disparity'): ``update(pixels=..., ids=..., depths=...)`` with the (k, 2) pixels of the
    desired points ``ids`` (k,) (distinct indices into the desired points, any k) and their depths
    (k,), or no depths (the desired ones): only the matched rows of L and e enter the law. With a
    stereo rig, points matched in both images: ``update(pixels=left, right=right, ids=...)``
    ((k, 2) each), or ``update(points=..., ids=...)`` ((k, 3), 'points3d' with a rig).

    A numerical failure is the output's status ('singular', 'estimation_failed', 'non_finite',
    'too_few_points'),
    with a zero twist; the next good update recovers. Bad input raises ValueError naming the
    argument.
    """

    __signature__: typing.ClassVar[inspect.Signature]
    def __getstate__(self) -> tuple: ...
    def __init__(
        self,
        scheme: str | list,
        *,
        camera: Camera | None = None,
        rig: StereoRig | None = None,
        target: numpy.ndarray | None = None,
        eTc: numpy.ndarray | None = None,
        configuration: str = "eye_in_hand",
        bTc: numpy.ndarray | None = None,
        joint_limits: tuple | None = None,
        plane: TexturedPlane | None = None,
        dof: list[bool] | None = None,
        gain: float | tuple[float, float, float] | AdaptiveGain = 0.5,
        interaction: str = "current",
        three_d: str = "true",
        refine_pose: bool = False,
        singular_threshold: float = 1e-06,
        condition_limit: float = 10000.0,
        max_linear_speed: float = ...,
        max_angular_speed: float = ...,
        smooth_start: float = 0.0,
        projector: str = "classical",
        norm_switch: float = 0.1,
        joint_limit_avoidance: bool | JointLimitAvoidance = False,
        robust: str = "none",
        robust_tuning: float = 0.0,
        robust_min_scale: float = 1e-06,
        min_points: int = 0,
    ) -> None:
        """
        Validates the model and options (ValueError naming the field).
        """
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: typing.Any) -> None: ...
    def add_feature(
        self, feature: typing.Any, *, select: typing.Any = None, desired: typing.Any = None
    ) -> None:
        """
        Appends a member to the stack (stacked() only; FeatureStack.add): the desired state is
        cleared, set it again (set_desired_*).

        Parameters
        ----------
        feature : TaskFeature, feature family or object with ``update(measurement) -> (s, L)``
            As the items of the list `Servo` takes.
        select : sequence of int or of bool, optional
            The components of the feature that enter the task (indices, or a mask); default all.
        desired : array_like (m,), optional
            The feature's desired value (its whole dimension m); default measured at the goal.

        Raises
        ------
        ValueError
            A servo built from a scheme name, a selection that leaves no component, a desired value of
            the wrong size (at the next ``set_desired_*``), a feature of another camera.
        """
    def clear_joint_state(self) -> None:
        """
        Back to the Cartesian law (no joint velocities).
        """
    def projector(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        The projector P of the last joint-space update (n x n; allocates).
        """
    def restart(self) -> None:
        """
        Restart the smooth start at the next update (e.g. after a stop).
        """
    def set_desired_measurement(self, measurement: typing.Any = None, **kwargs) -> None:
        """
        s* taught by showing: the measurement at the goal (its 3D part estimated from the pixels
        with three_d='estimated'; ValueError naming "measurement" if that fails).

        Parameters
        ----------
        measurement : tuple, array_like or None
            The desired measurement, read as `update` reads one; None when it is given by keywords.
        **kwargs
            The measurement by keywords, as for `update`.
        """
    def set_desired_pose(self, cdTo: numpy.typing.ArrayLike) -> None:
        """
        s* from the desired pose cdTo of the object in the desired controlled frame, measured
        through the models (the target model is required; every point must be in front of the
        camera).

        Parameters
        ----------
        cdTo : array_like (4, 4)
            The desired pose of the object in the controlled frame (m).
        """
    def set_secondary_task(self, g: typing.Any) -> None:
        """
        A secondary joint velocity g (n,) projected in the null space of the task and added at
        every update (empty: none).

        Parameters
        ----------
        g : array_like (n,) or None
            The secondary joint velocity (rad/s or m/s per joint), projected in the null space of the
            main task; None clears it.
        """
    def update(
        self,
        measurement: typing.Any = None,
        t: typing.Any = None,
        eJe: typing.Any = None,
        q: typing.Any = None,
        bTe: typing.Any = None,
        **kwargs,
    ) -> ServoOutput:
        """
        One control sample at time t (s; NaN: none). With three_d='estimated' the 3D part of
        `m` is estimated from its pixels first (a failure is the status 'estimation_failed').

        Parameters
        ----------
        measurement : tuple, array_like or None
            The current measurement, read according to the scheme (see the class's Notes): e.g.
            ``(pixels, depths)``, ``(left, right)``, a pose cTo (4, 4), ``(image, cTo)``; None when it
            is given by keywords.
        t : float, optional
            Time of the measurement (s); needed by the smooth start.
        eJe : array_like (6, n), optional
            The robot Jacobian in the end-effector frame at this update: with it the output's ``qdot``
            is the joint-space law's (joint-space control).
        q : array_like (n,), optional
            Joint positions (joint-limit avoidance).
        bTe : array_like (4, 4), optional
            Pose of the end effector in the robot base (eye-to-hand: it gives cTe = bTc^-1 bTe).
        **kwargs
            The measurement by keywords: ``pixels=``, ``depths=``, ``right=``, ``points=``, ``cTo=``,
            ``image=``, ``ids=``.

        Returns
        -------
        ServoOutput
            A snapshot of the output (twist, error, L, condition number, status).
            Later updates never change an output the caller keeps; an output nothing
            refers to any more (no name, container or weak reference) is recycled.
        """
    @property
    def controlled_dof(self) -> tuple: ...
    @property
    def desired(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        s* (m,).
        """
    @property
    def error(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        e = s - s* of the last update (m,).
        """
    @property
    def feature_dimension(self) -> int:
        """
        Number of feature coordinates m (0 before a desired state).
        """
    @property
    def feature_names(self) -> list:
        """
        The names of the members of the task's stack, list of str: the given features, or those a named
        scheme is built from (``Servo('ibvs_depth', ...)``: ``['scaled_image_points',
        'point_depths']``; an atomic scheme such as 'ibvs' is one member of its own name).
        """
    @property
    def has_desired(self) -> bool: ...
    @property
    def interaction_matrix(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        L of the last update (m, 6).
        """
    @property
    def law(self) -> ControlLaw:
        """
        The control law (gain, saturation, eTc, the last raw output).
        """
    @property
    def options(self) -> ServoOptions:
        """
        The options the servo was built with.
        """
    @property
    def output(self) -> ServoOutput:
        """
        The output of the last update.
        """
    @property
    def scheme(self) -> typing.Any: ...
    @property
    def stacked(self) -> bool:
        """
        True for a task built from a stack of features (no scheme).
        """
    @property
    def status(self) -> str: ...
    @property
    def three_d(self) -> str: ...
    @property
    def value(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        s, s* and e of the last update (zero before), dimension m.
        """

class SimulationOptions:
    """
    Options of one run: the servo's options (they live once, in `servo`) beside the
    simulation's own. Every field has a documented default.

    The options `simulate` takes as keywords, as one value (``ServoSimulation(...).options``): the
    fields of `ServoOptions`, then the simulation's own; its field list,
    ``SimulationOptions.fields()``, gives every keyword's name, default and doc.

    Parameters
    ----------
    scheme : str, default 'ibvs'
        A scheme name (see `schemes`).
    gain : float, tuple or AdaptiveGain, default 0.5
        lambda (1/s), or (gain_at_zero, gain_at_infinity, slope_at_zero) for an adaptive gain in
        ||e||.
    interaction : {'current', 'desired', 'mean'}, default 'current'
        Where image-point interaction matrices are evaluated ('ibvs', 'stereo_ibvs').
    three_d : {'true', 'estimated'}, default 'true'
        Source of the 3D data (depths, 3D points, pose): given with each measurement, or estimated
        from the pixels (POSIT, or the rig's triangulation).
    refine_pose : bool, default False
        Refine POSIT poses by Levenberg-Marquardt (a coplanar target is always refined).
    singular_threshold : float, default 1e-06
        Relative singular-value threshold of the pseudo-inverse, in [0, 1): a singular value dropped
        below it makes the status 'singular'.
    condition_limit : float, default 10000.0
        Condition number of L above which an update is ill-conditioned (> 1): the twist is still
        commanded, the output's control_status is 'ill_conditioned' (the twist is large because L is
        nearly singular).
    max_linear_speed : float, default inf
        Twist saturation (m/s, > 0; inf: none), direction kept.
    max_angular_speed : float, default inf
        Twist saturation (rad/s, > 0; inf: none), direction kept.
    smooth_start : float, default 0.0
        mu (1/s, >= 0; 0: off) of the smooth start (continuous sequencing, Mansard and Chaumette
        2007): v(t) = -lambda L^+ e + exp(-mu (t - t0)) lambda L^+(t0) e(t0), t0 the first update;
        the first twist is zero and the velocity rises with the time constant 1/mu to the plain law.
        Needs the time of each update.
    projector : {'classical', 'norm'}, default 'classical'
        Projector of the secondary tasks in joint-space control (see JointLimitAvoidance).
    norm_switch : float, default 0.1
        Projector 'norm': fraction of the first ||e|| where the hand-over to the classical law
        starts (it ends at half of it), (0, 1].
    joint_limit_avoidance : bool or JointLimitAvoidance, default False
        Joint-limit avoidance as a secondary task (True, or a JointLimitAvoidance; joint-space
        control with joint limits).
    robust : {'none', 'huber', 'tukey'}, default 'none'
        M-estimator of the robust law v = -lambda (W L)^+ W e: 'none' (the plain law), 'huber' or
        'tukey', with weights (scale: the median absolute deviation) of the residuals of the fit e ~
        L x, iterated; for the laws on a stacked L and e (the point schemes), not the closed-form
        inverse of the pose schemes.
    robust_tuning : float, default 0.0
        Tuning constant of the M-estimator (>= 0; 0: its default, 1.345 Huber, 4.6851 Tukey).
    robust_min_scale : float, default 1e-06
        Floor of the robust scale, in the units of e (>= 0).
    min_points : int, default 0
        With matched points (ids): the fewest an update needs (0: the fewest that give a full-rank
        L).
    dt : float, default 0.04
        Control period (s, > 0): the twist is held over dt, the pose moved by the exact SE(3)
        exponential (docs/conventions.md).
    max_time : float, default 60.0
        Time limit (s, > 0).
    tolerance_translation : float, default 0.0001
        Convergence tolerance on the true translation error of cTo against cdTo (m, > 0).
    tolerance_rotation : float, default 0.00017453292519943296
        Convergence tolerance on the true rotation error of cTo against cdTo (rad, > 0).
    divergence_factor : float, default 10.0
        The run diverges when the target is farther than this (> 1) times the larger of its initial
        and desired distances.
    robot_singular_threshold : float, default 0.001
        Smallest robot-Jacobian singular value below which the run ends 'robot_singular' (>= 0); 0
        disables the check.
    quantization : float, default 0.0
        Pixel quantization step (pixels, >= 0); 0: none.
    rate_2d : float, default 0.0
        Rate of the image measurements (Hz, >= 0); 0: every control step.
    rate_3d : float, default 0.0
        Rate of the 3D data (Hz, >= 0; a divisor of the 2D rate); 0: the 2D rate.
    delay : bool, default False
        One sample of measurement delay.
    depth_scale : float, default 1.0
        Depth error: the 3D data given to the controller (true or estimated) is scaled by this
        factor (> 0), at the desired pose too; 1: none.
    joint_space : bool, default False
        Joint-space control qdot = -lambda (L cVe eJe)^+ e with the robot's Jacobian (of a
        free-flying camera: the camera twist itself); implied by joint_limit_avoidance.
    configuration : {'eye_in_hand', 'eye_to_hand'}, default 'eye_in_hand'
        'eye_in_hand' (the robot carries the camera) or 'eye_to_hand' (it carries the target at eTo,
        the camera is fixed).
    seed : int, default 0
        Seed of the pixel noise.
    record_history : bool, default True
        Keep the per-sample history (off for batch runs that need only the metrics).

    Raises
    ------
    ValueError
        An unknown keyword or scheme, a value out of its range (the message names the field).
    """

    __hash__: typing.ClassVar[None] = None
    __signature__: typing.ClassVar[inspect.Signature]
    @staticmethod
    def fields() -> list:
        """
        The field list: one entry per keyword.

        Returns
        -------
        list of tuple (str, object, str)
            (name, default, doc) of each keyword, in the order of the signatures.
        """
    def __copy__(self) -> SimulationOptions: ...
    def __deepcopy__(self, memo: typing.Any) -> SimulationOptions: ...
    def __eq__(self, arg0: typing.Any) -> typing.Any: ...
    def __getstate__(self) -> tuple: ...
    def __init__(
        self,
        scheme: str = "ibvs",
        *,
        gain: float | tuple[float, float, float] | AdaptiveGain = 0.5,
        interaction: str = "current",
        three_d: str = "true",
        refine_pose: bool = False,
        singular_threshold: float = 1e-06,
        condition_limit: float = 10000.0,
        max_linear_speed: float = ...,
        max_angular_speed: float = ...,
        smooth_start: float = 0.0,
        projector: str = "classical",
        norm_switch: float = 0.1,
        joint_limit_avoidance: bool | JointLimitAvoidance = False,
        robust: str = "none",
        robust_tuning: float = 0.0,
        robust_min_scale: float = 1e-06,
        min_points: int = 0,
        dt: float = 0.04,
        max_time: float = 60.0,
        tolerance_translation: float = 0.0001,
        tolerance_rotation: float = 0.00017453292519943296,
        divergence_factor: float = 10.0,
        robot_singular_threshold: float = 0.001,
        quantization: float = 0.0,
        rate_2d: float = 0.0,
        rate_3d: float = 0.0,
        delay: bool = False,
        depth_scale: float = 1.0,
        joint_space: bool = False,
        configuration: str = "eye_in_hand",
        seed: int = 0,
        record_history: bool = True,
    ) -> None:
        """
        Validates the options (ValueError naming the field).
        """
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: typing.Any) -> None: ...
    @property
    def condition_limit(self) -> typing.Any:
        """
        Condition number of L above which an update is ill-conditioned (> 1): the twist is still commanded, the output's control_status is 'ill_conditioned' (the twist is large because L is nearly singular).
        """
    @property
    def configuration(self) -> typing.Any:
        """
        'eye_in_hand' (the robot carries the camera) or 'eye_to_hand' (it carries the target at eTo, the camera is fixed).
        """
    @property
    def delay(self) -> typing.Any:
        """
        One sample of measurement delay.
        """
    @property
    def depth_scale(self) -> typing.Any:
        """
        Depth error: the 3D data given to the controller (true or estimated) is scaled by this factor (> 0), at the desired pose too; 1: none.
        """
    @property
    def divergence_factor(self) -> typing.Any:
        """
        The run diverges when the target is farther than this (> 1) times the larger of its initial and desired distances.
        """
    @property
    def dt(self) -> typing.Any:
        """
        Control period (s, > 0): the twist is held over dt, the pose moved by the exact SE(3) exponential (docs/conventions.md).
        """
    @property
    def gain(self) -> typing.Any:
        """
        lambda (1/s), or (gain_at_zero, gain_at_infinity, slope_at_zero) for an adaptive gain in ||e||.
        """
    @property
    def interaction(self) -> typing.Any:
        """
        Where image-point interaction matrices are evaluated ('ibvs', 'stereo_ibvs').
        """
    @property
    def joint_limit_avoidance(self) -> typing.Any:
        """
        Joint-limit avoidance as a secondary task (True, or a JointLimitAvoidance; joint-space control with joint limits).
        """
    @property
    def joint_space(self) -> typing.Any:
        """
        Joint-space control qdot = -lambda (L cVe eJe)^+ e with the robot's Jacobian (of a free-flying camera: the camera twist itself); implied by joint_limit_avoidance.
        """
    @property
    def max_angular_speed(self) -> typing.Any:
        """
        Twist saturation (rad/s, > 0; inf: none), direction kept.
        """
    @property
    def max_linear_speed(self) -> typing.Any:
        """
        Twist saturation (m/s, > 0; inf: none), direction kept.
        """
    @property
    def max_time(self) -> typing.Any:
        """
        Time limit (s, > 0).
        """
    @property
    def min_points(self) -> typing.Any:
        """
        With matched points (ids): the fewest an update needs (0: the fewest that give a full-rank L).
        """
    @property
    def norm_switch(self) -> typing.Any:
        """
        Projector 'norm': fraction of the first ||e|| where the hand-over to the classical law starts (it ends at half of it), (0, 1].
        """
    @property
    def projector(self) -> typing.Any:
        """
        Projector of the secondary tasks in joint-space control (see JointLimitAvoidance).
        """
    @property
    def quantization(self) -> typing.Any:
        """
        Pixel quantization step (pixels, >= 0); 0: none.
        """
    @property
    def rate_2d(self) -> typing.Any:
        """
        Rate of the image measurements (Hz, >= 0); 0: every control step.
        """
    @property
    def rate_3d(self) -> typing.Any:
        """
        Rate of the 3D data (Hz, >= 0; a divisor of the 2D rate); 0: the 2D rate.
        """
    @property
    def record_history(self) -> typing.Any:
        """
        Keep the per-sample history (off for batch runs that need only the metrics).
        """
    @property
    def refine_pose(self) -> typing.Any:
        """
        Refine POSIT poses by Levenberg-Marquardt (a coplanar target is always refined).
        """
    @property
    def robot_singular_threshold(self) -> typing.Any:
        """
        Smallest robot-Jacobian singular value below which the run ends 'robot_singular' (>= 0); 0 disables the check.
        """
    @property
    def robust(self) -> typing.Any:
        """
        M-estimator of the robust law v = -lambda (W L)^+ W e: 'none' (the plain law), 'huber' or 'tukey', with weights (scale: the median absolute deviation) of the residuals of the fit e ~ L x, iterated; for the laws on a stacked L and e (the point schemes), not the closed-form inverse of the pose schemes.
        """
    @property
    def robust_min_scale(self) -> typing.Any:
        """
        Floor of the robust scale, in the units of e (>= 0).
        """
    @property
    def robust_tuning(self) -> typing.Any:
        """
        Tuning constant of the M-estimator (>= 0; 0: its default, 1.345 Huber, 4.6851 Tukey).
        """
    @property
    def scheme(self) -> typing.Any:
        """
        The scheme (a name of the registry).
        """
    @property
    def seed(self) -> typing.Any:
        """
        Seed of the pixel noise.
        """
    @property
    def singular_threshold(self) -> typing.Any:
        """
        Relative singular-value threshold of the pseudo-inverse, in [0, 1): a singular value dropped below it makes the status 'singular'.
        """
    @property
    def smooth_start(self) -> typing.Any:
        """
        mu (1/s, >= 0; 0: off) of the smooth start (continuous sequencing, Mansard and Chaumette 2007): v(t) = -lambda L^+ e + exp(-mu (t - t0)) lambda L^+(t0) e(t0), t0 the first update; the first twist is zero and the velocity rises with the time constant 1/mu to the plain law. Needs the time of each update.
        """
    @property
    def three_d(self) -> typing.Any:
        """
        Source of the 3D data (depths, 3D points, pose): given with each measurement, or estimated from the pixels (POSIT, or the rig's triangulation).
        """
    @property
    def tolerance_rotation(self) -> typing.Any:
        """
        Convergence tolerance on the true rotation error of cTo against cdTo (rad, > 0).
        """
    @property
    def tolerance_translation(self) -> typing.Any:
        """
        Convergence tolerance on the true translation error of cTo against cdTo (m, > 0).
        """

class SimulationResult:
    """
    The outcome of a servo run.

    The history holds N samples k = 0..N-1 taken before the twist of step k is applied; arrays
    are flat, row-major, in the shapes given (n points, m feature coordinates).

    Notes
    -----
    History arrays are read-only numpy views (no copies) over the N samples, each taken before the
    twist of its step is applied: ``t`` (N,), ``cTo``/``wTc``/``wTe`` (N, 4, 4), ``pixels`` and
    ``pixels_right`` (N, n, 2), ``features``/``error`` (N, m), ``velocity`` (N, 6), ``q`` (N, 6),
    ``condition`` (N,). ``wTe`` and ``q`` are None without a robot, ``pixels_right`` without a rig.
    """
    def __getattr__(self, arg0: str) -> typing.Any: ...
    def __getstate__(self) -> tuple: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: typing.Any) -> None: ...
    @property
    def cTo(self) -> typing.Any: ...
    @property
    def condition(self) -> typing.Any: ...
    @property
    def converged(self) -> bool: ...
    @property
    def error(self) -> typing.Any: ...
    @property
    def features(self) -> typing.Any: ...
    @property
    def image_size(self) -> tuple[int, int]:
        """
        (width, height) of the true camera's images, pixels.
        """
    @property
    def iterations(self) -> int:
        """
        Control steps taken (twists applied).
        """
    @property
    def joint_limits(self) -> typing.Any:
        """
        (lower, upper) joint limits of the robot (6 each), or None.
        """
    @property
    def metrics(self) -> dict:
        """
        Summary metrics (dict, SI units; None where a metric does not apply).
        """
    @property
    def n_points(self) -> int: ...
    @property
    def pixels(self) -> typing.Any: ...
    @property
    def pixels_right(self) -> typing.Any: ...
    @property
    def q(self) -> typing.Any: ...
    @property
    def samples(self) -> int: ...
    @property
    def scheme(self) -> str: ...
    @property
    def status(self) -> str: ...
    @property
    def stereo(self) -> bool: ...
    @property
    def t(self) -> typing.Any: ...
    @property
    def velocity(self) -> typing.Any: ...
    @property
    def wTc(self) -> typing.Any: ...
    @property
    def wTe(self) -> typing.Any: ...

class ServoSimulation:
    """
    A servo run stepped from Python or C++.

    One servo run, stepped by step() or run to its end by run(). Each control step k:

    1. the true points are projected (a point behind the camera or outside the image ends the
       run with 'left_field_of_view'); at the 2D rate the pixels are measured (noise, then
       quantization), at the 3D rate the 3D data is refreshed (true, or estimated by POSIT /
       stereo from the noisy pixels); with delay the previous sample is used;
    2. the true pose error is checked against the tolerances ('converged');
    3. the Servo of the task (servo/servo.hpp: the same object a real loop uses, built from
       the controller's models) turns the measurement into the twist v = -lambda L^+ e (a
       singular L ends the run with 'singular');
    4. the sample is recorded, then the twist is held over dt: exactly for a free-flying
       camera (wTc <- wTc exp(dt v)); for a robot, v goes to the end effector through the
       controller's eTc, to joint velocities through the damped inverse Jacobian, and the
       joints are integrated (a limit ends the run with 'joint_limit');
    5. divergence (camera too far from the target) and the time limit end the run.

    Numerical trouble ends the run with 'diverged' and leaves no non-finite value in the result:
    a measurement that noise or quantization made non-finite (the true pixels are recorded),
    a non-finite L or twist (Servo status non_finite), a step whose pose overflows (the last
    finite state is kept).
    Per step there is no heap allocation once the first step has sized the workspaces (with
    three_d='true' or POSIT; the stereo rigid fit allocates small temporaries), except
    that the history, reserved for 4096 samples, grows (doubling) in longer runs.

    Threads: one simulation is stepped by one thread at a time. step() and run() take the
    object for their duration and raise an error (RuntimeError in Python) when another thread
    runs it, instead of two loops writing the same history; reading its results while another
    thread runs it raises the same error. Distinct simulations run in parallel freely.

    Parameters
    ----------
    scheme, target, cTo, cdTo
        The arguments of `simulate`; its keywords too (see ``__init__``).

    Notes
    -----
    ``step()`` runs one control step and returns the status ('running' while it goes on);
    ``run()`` runs to the end. ``result`` is the SimulationResult so far.
    """

    __signature__: typing.ClassVar[inspect.Signature]
    def __init__(
        self,
        scheme: str,
        target: numpy.ndarray,
        cTo: numpy.ndarray,
        cdTo: numpy.ndarray,
        *,
        camera: Camera | None = None,
        rig: StereoRig | None = None,
        robot: Robot | None = None,
        eTc: numpy.ndarray | None = None,
        eTo: numpy.ndarray | None = None,
        noise: PixelNoise | None = None,
        controller_camera: Camera | None = None,
        controller_rig: StereoRig | None = None,
        controller_eTc: numpy.ndarray | None = None,
        controller_target: numpy.ndarray | None = None,
        gain: float | tuple[float, float, float] | AdaptiveGain = 0.5,
        interaction: str = "current",
        three_d: str = "true",
        refine_pose: bool = False,
        singular_threshold: float = 1e-06,
        condition_limit: float = 10000.0,
        max_linear_speed: float = ...,
        max_angular_speed: float = ...,
        smooth_start: float = 0.0,
        projector: str = "classical",
        norm_switch: float = 0.1,
        joint_limit_avoidance: bool | JointLimitAvoidance = False,
        robust: str = "none",
        robust_tuning: float = 0.0,
        robust_min_scale: float = 1e-06,
        min_points: int = 0,
        dt: float = 0.04,
        max_time: float = 60.0,
        tolerance_translation: float = 0.0001,
        tolerance_rotation: float = 0.00017453292519943296,
        divergence_factor: float = 10.0,
        robot_singular_threshold: float = 0.001,
        quantization: float = 0.0,
        rate_2d: float = 0.0,
        rate_3d: float = 0.0,
        delay: bool = False,
        depth_scale: float = 1.0,
        joint_space: bool = False,
        configuration: str = "eye_in_hand",
        seed: int = 0,
        record_history: bool = True,
    ) -> None:
        """
        Validates the setup and options (ValueError naming the field) and prepares the
        desired features from the desired pose.

        Parameters
        ----------
        scheme : str
            A scheme of the registry (`schemes`) with ``simulated``:

            - 'ibvs': image points, eq. (2) (takes `interaction`).
            - 'ibvs_depth': image points with their depths, eq. (4).
            - 'points3d': 3D points, eq. (16) (triangulated by a rig, or back-projected pixels and
              depths).
            - 'stereo_ibvs': left and right image points (stereo rig) (takes `interaction`).
            - 'stereo_disparity': stereo points (u, v, disparity), eq. (12) (stereo rig).
            - 'pose_fp': object pose in the frame F_p, eqs. (21)-(32).
            - 'pbvs': classic camera-pose PBVS (straight camera path).
            - 'pbvs_object': object pose in the camera frame, eq. (29).
            - '2.5d': 2 1/2 D (Malis, Chaumette and Boudet 1999): image point and log-depth of the
              target centroid, u theta of c*Rc.
            - 'polar': polar image points (rho, theta) (takes `interaction`).
            - 'partitioned': partitioned IBVS (Corke and Hutchinson 2001), its partitioned law.
            - 'moments': discrete image moments of the points (Tahri and Chaumette 2005).
            - 'lines': image lines (rho, theta) of the target polygon's edges (takes `interaction`).
            - 'ellipses': image ellipses of the circles through consecutive point triples (takes
              `interaction`).
        target : array_like, shape (n, 3)
            Target points (n, 3) in the object frame o, metres.
        cTo, cdTo : array_like, shape (4, 4)
            Initial and desired poses of the object in the controlled frame (camera, or the rig's
            cyclopean frame for stereo).
        camera : Camera, optional
            The true monocular camera (required by the monocular image schemes).
        rig : StereoRig, optional
            The true stereo rig (required by the stereo schemes; 'points3d' and the pose schemes use it
            when no camera is given).
        robot : FreeFlyingCamera, CartesianGantry or Pa10Arm, optional
            Robot carrying the camera, in its initial configuration (copied). Default: a free-flying
            camera moved exactly by the twist, the world frame being the object frame.
        eTc : array_like (4, 4), optional
            Pose of the controlled frame in the end-effector frame (eye-in-hand).
            Default: identity.
        eTo : array_like (4, 4), optional
            Eye-to-hand: pose of the object in the end-effector frame.
            Default: identity.
        noise : PixelNoise, optional
            Pixel noise of the sensor (its kind, amplitudes and seed; `seed` overrides its seed).
        controller_camera : Camera, optional
            The camera model the controller uses (calibration error); default: the true one.
        controller_rig : StereoRig, optional
            The rig model the controller uses (calibration error); default: the true one.
        controller_eTc : array_like (4, 4), optional
            The hand-eye pose the controller uses (calibration error); default: the true one.
        controller_target : array_like (n, 3), optional
            The target model the controller uses (model error; same n as `target`), where a model is
            used: the 3D estimates of three_d='estimated' (POSIT, the rig's rigid fit).
        gain : float, tuple or AdaptiveGain, default 0.5
            lambda (1/s), or (gain_at_zero, gain_at_infinity, slope_at_zero) for an adaptive gain in
            ||e||.
        interaction : {'current', 'desired', 'mean'}, default 'current'
            Where image-point interaction matrices are evaluated ('ibvs', 'stereo_ibvs').
        three_d : {'true', 'estimated'}, default 'true'
            Source of the 3D data (depths, 3D points, pose): given with each measurement, or estimated
            from the pixels (POSIT, or the rig's triangulation).
        refine_pose : bool, default False
            Refine POSIT poses by Levenberg-Marquardt (a coplanar target is always refined).
        singular_threshold : float, default 1e-06
            Relative singular-value threshold of the pseudo-inverse, in [0, 1): a singular value dropped
            below it makes the status 'singular'.
        condition_limit : float, default 10000.0
            Condition number of L above which an update is ill-conditioned (> 1): the twist is still
            commanded, the output's control_status is 'ill_conditioned' (the twist is large because L is
            nearly singular).
        max_linear_speed : float, default inf
            Twist saturation (m/s, > 0; inf: none), direction kept.
        max_angular_speed : float, default inf
            Twist saturation (rad/s, > 0; inf: none), direction kept.
        smooth_start : float, default 0.0
            mu (1/s, >= 0; 0: off) of the smooth start (continuous sequencing, Mansard and Chaumette
            2007): v(t) = -lambda L^+ e + exp(-mu (t - t0)) lambda L^+(t0) e(t0), t0 the first update;
            the first twist is zero and the velocity rises with the time constant 1/mu to the plain law.
            Needs the time of each update.
        projector : {'classical', 'norm'}, default 'classical'
            Projector of the secondary tasks in joint-space control (see JointLimitAvoidance).
        norm_switch : float, default 0.1
            Projector 'norm': fraction of the first ||e|| where the hand-over to the classical law
            starts (it ends at half of it), (0, 1].
        joint_limit_avoidance : bool or JointLimitAvoidance, default False
            Joint-limit avoidance as a secondary task (True, or a JointLimitAvoidance; joint-space
            control with joint limits).
        robust : {'none', 'huber', 'tukey'}, default 'none'
            M-estimator of the robust law v = -lambda (W L)^+ W e: 'none' (the plain law), 'huber' or
            'tukey', with weights (scale: the median absolute deviation) of the residuals of the fit e ~
            L x, iterated; for the laws on a stacked L and e (the point schemes), not the closed-form
            inverse of the pose schemes.
        robust_tuning : float, default 0.0
            Tuning constant of the M-estimator (>= 0; 0: its default, 1.345 Huber, 4.6851 Tukey).
        robust_min_scale : float, default 1e-06
            Floor of the robust scale, in the units of e (>= 0).
        min_points : int, default 0
            With matched points (ids): the fewest an update needs (0: the fewest that give a full-rank
            L).
        dt : float, default 0.04
            Control period (s, > 0): the twist is held over dt, the pose moved by the exact SE(3)
            exponential (docs/conventions.md).
        max_time : float, default 60.0
            Time limit (s, > 0).
        tolerance_translation : float, default 0.0001
            Convergence tolerance on the true translation error of cTo against cdTo (m, > 0).
        tolerance_rotation : float, default 0.00017453292519943296
            Convergence tolerance on the true rotation error of cTo against cdTo (rad, > 0).
        divergence_factor : float, default 10.0
            The run diverges when the target is farther than this (> 1) times the larger of its initial
            and desired distances.
        robot_singular_threshold : float, default 0.001
            Smallest robot-Jacobian singular value below which the run ends 'robot_singular' (>= 0); 0
            disables the check.
        quantization : float, default 0.0
            Pixel quantization step (pixels, >= 0); 0: none.
        rate_2d : float, default 0.0
            Rate of the image measurements (Hz, >= 0); 0: every control step.
        rate_3d : float, default 0.0
            Rate of the 3D data (Hz, >= 0; a divisor of the 2D rate); 0: the 2D rate.
        delay : bool, default False
            One sample of measurement delay.
        depth_scale : float, default 1.0
            Depth error: the 3D data given to the controller (true or estimated) is scaled by this
            factor (> 0), at the desired pose too; 1: none.
        joint_space : bool, default False
            Joint-space control qdot = -lambda (L cVe eJe)^+ e with the robot's Jacobian (of a
            free-flying camera: the camera twist itself); implied by joint_limit_avoidance.
        configuration : {'eye_in_hand', 'eye_to_hand'}, default 'eye_in_hand'
            'eye_in_hand' (the robot carries the camera) or 'eye_to_hand' (it carries the target at eTo,
            the camera is fixed).
        seed : int, default 0
            Seed of the pixel noise.
        record_history : bool, default True
            Keep the per-sample history (off for batch runs that need only the metrics).

        Returns
        -------
        SimulationResult

        Raises
        ------
        ValueError
            Unknown scheme or keyword, a stereo scheme without a rig, wrong pose shapes, dt <= 0, a
            non-positive gain, a target not visible at the desired pose...
        """
    def __repr__(self) -> str: ...
    def run(self) -> SimulationResult:
        """
        Steps until the run ends; computes the metrics.
        """
    def step(self) -> str:
        """
        One control step; returns the status ('running' while the run goes on).
        """
    @property
    def cTo(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        True current poses.
        """
    @property
    def options(self) -> SimulationOptions:
        """
        The options of the run (the servo's among them).
        """
    @property
    def pixels(self) -> numpy.typing.NDArray[numpy.float64]: ...
    @property
    def result(self) -> SimulationResult:
        """
        The result so far (metrics are filled when the run ends).
        """
    @property
    def status(self) -> str: ...
    @property
    def time(self) -> float:
        """
        Simulated time (s) of the next sample.
        """
    @property
    def twist(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The last commanded twist of the controlled frame (zero before the first step).
        """
    @property
    def wTc(self) -> numpy.typing.NDArray[numpy.float64]: ...

class PhotometricResult:
    """
    Outcome of simulate_photometric.

    ``status``: 'converged', 'max_time' (iteration limit), 'left_field_of_view' (too few pixels see
    the plane), 'singular' (H of rank < 6) or 'diverged'. ``translation_error`` (m),
    ``rotation_error`` (rad): true final errors of the camera pose; ``corner_error_px``: largest
    image displacement of the texture's corners between the final and desired views; ``cost``: final
    mean squared intensity error; ``cTo`` (4, 4): final pose. If recorded, per iteration:
    ``cost_history`` (k,), ``twists`` (k, 6) camera twist (v, omega), ``positions`` (k, 3) camera
    position in the desired camera frame (m).
    """
    def __copy__(self) -> PhotometricResult: ...
    def __deepcopy__(self, memo: typing.Any) -> PhotometricResult: ...
    def __getstate__(self) -> tuple: ...
    def __repr__(self) -> str: ...
    def __setstate__(self, arg0: typing.Any) -> None: ...
    @property
    def cTo(self) -> numpy.typing.NDArray[numpy.float64]: ...
    @property
    def converged(self) -> bool: ...
    @property
    def corner_error_px(self) -> float: ...
    @property
    def cost(self) -> float:
        """
        Final mean squared intensity error.
        """
    @property
    def cost_history(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Per iteration (if recorded): mean squared intensity error, camera twist (v, omega) and the
        camera position in the desired camera frame.
        """
    @property
    def iterations(self) -> int: ...
    @property
    def positions(self) -> numpy.typing.NDArray[numpy.float64]: ...
    @property
    def rotation_error(self) -> float: ...
    @property
    def status(self) -> str:
        """
        'converged', 'max_time', 'left_field_of_view' (coverage below min_coverage), 'singular' (H of
        rank < 6: no gradient), 'diverged'.
        """
    @property
    def translation_error(self) -> float:
        """
        True errors at the end: translation (m), rotation (rad), and the largest image
        displacement (pixels) of the texture's four corners between the final and desired views
        (1e300, 1e300, when a corner is at or behind a camera: never inf).
        """
    @property
    def twists(self) -> numpy.typing.NDArray[numpy.float64]: ...

def _checked_pose(T: typing.Any, name: str) -> numpy.typing.NDArray[numpy.float64]:
    """
    T as a validated (4, 4) pose (the pose caster's check; errors name `name`).
    """

def _replay(name: str, state: typing.Any, cls: typing.Any = None) -> typing.Any:
    """
    Rebuilds a pickled value from its constructor's arguments and recorded calls.
    """

def _task_feature(arg0: typing.Any, arg1: typing.Any) -> typing.Any: ...
def camera_thetau_task_feature(two_and_half_d: bool = False) -> TaskFeature:
    """
    The rotation from the current to the desired camera as theta-u of dRc = dRo cRo^t (s* = 0),
    L = [0, L_omega^t]: the rotation rows of classic PBVS (`two_and_half_d` false) and of 2 1/2 D
    (true; the two families form dRc in different orders of operations).

    Parameters
    ----------
    two_and_half_d : bool, default False
        Form dRc as the 2 1/2 D family does (dRo cRo^t) rather than as classic PBVS (the rotation of
        dTo cTo^-1); the two differ in the last bit.

    Returns
    -------
    TaskFeature
    """

def camera_translation_task_feature() -> TaskFeature:
    """
    Classic PBVS, its translation: s = the translation of the current camera in the desired
    camera frame, d_t_c (s* = 0), L = [dRc, 0], from the measured cTo (dTo: the desired one).

    Returns
    -------
    TaskFeature
    """

def centroid_depth_task_feature() -> TaskFeature:
    """
    s = ln Z_g, the log-depth of the centroid P_g of the measured points (back-projected from
    pixels and depths, or the rig's points): L = (0, 0, -1, -Y_g, X_g, 0) / Z_g (P_g moves as a
    point of the object, p_dot = -v + [p]x omega).

    Returns
    -------
    TaskFeature
    """

def centroid_velocity(
    points_c: numpy.typing.ArrayLike, twist: numpy.typing.ArrayLike
) -> numpy.typing.NDArray[numpy.float64]:
    """
    The velocity (m/s, camera frame) of the centroid of points (n, 3) given in the camera
    frame, under the camera twist: the mean of p_i_dot = -v + [p_i]x omega.

    Parameters
    ----------
    points_c : array_like, shape (n, 3)
        Points in the camera frame, metres.
    twist : array_like, shape (6,)
        Camera twist (v, omega) in the camera frame, m/s and rad/s.
    """

def compose(
    aTb: numpy.typing.ArrayLike, bTc: numpy.typing.ArrayLike
) -> numpy.typing.NDArray[numpy.float64]:
    """
    aTc = aTb * bTc.

    Parameters
    ----------
    aTb : array_like, shape (4, 4)
        Pose of frame b in frame a (metres).
    bTc : array_like, shape (4, 4)
        Pose of frame c in frame b (metres).
    """

def depth_moment_matrix(
    points_o: numpy.typing.ArrayLike, cRo: numpy.typing.ArrayLike, K: numpy.typing.ArrayLike
) -> numpy.typing.NDArray[numpy.float64]:
    """
    M = sum_i [b_i]x R^t A^t A R [b_i]x, eq. (39), for R = cRo and the intrinsics A = K; equals
    target_moment_matrix up to the factor A^t A (eq. 19 is this with A = I). Throws
    ValueError unless cRo is a rotation and K an intrinsic matrix
    (require_camera_matrix), or if M overflows.

    Parameters
    ----------
    points_o : array_like, shape (n, 3)
        Model points in the object frame, metres, n >= 3.
    cRo : array_like, shape (3, 3)
        Rotation of the object frame o in the camera frame c.
    K : array_like, shape (3, 3)
        Intrinsic matrix A, pixels.
    """

def exact_screw(
    cTo: numpy.typing.ArrayLike,
    dTo: numpy.typing.ArrayLike,
    gain: typing.SupportsFloat | typing.SupportsIndex,
) -> numpy.typing.NDArray[numpy.float64]:
    """
    Eq. (20): v = -lambda ((p* - p) + [p]x R u sin(theta), R u sin(theta)): exact, for any
    rotation, for 3D-point features of a target with isotropic moments (is_isotropic_target:
    tetrahedron, cube).

    Parameters
    ----------
    cTo : array_like, shape (4, 4)
        Current pose of the object frame o in the camera frame c (metres).
    dTo : array_like, shape (4, 4)
        The desired pose dTo of the object in the desired camera frame.
    gain : float
        lambda, 1/s.
    """

def exp_twist(
    twist: numpy.typing.ArrayLike, dt: typing.SupportsFloat | typing.SupportsIndex
) -> numpy.typing.NDArray[numpy.float64]:
    """
    The displacement cTc' produced by the twist (v, omega), expressed in the moving frame and held
    constant for `dt` seconds: exp(dt [v, omega]^). A frame then updates as wTc <- wTc * result.
    v in m/s, omega in rad/s. Any finite angle dt ``|omega|`` (large ones as in rotation()). Throws
    ValueError for non-finite input or if dt * twist or the translation overflows.

    Parameters
    ----------
    twist : array_like, shape (6,)
        (v, omega): m/s then rad/s, in the moving frame.
    dt : float
        Seconds.

    Returns
    -------
    numpy.ndarray, shape (4, 4)
        The displacement cTc' over dt.
    """

def fit_rigid_pose(
    model_points_o: numpy.typing.ArrayLike, measured_points_c: numpy.typing.ArrayLike
) -> numpy.typing.NDArray[numpy.float64]:
    """
    The pose cTo minimising sum_i ``|cTo P_i - p_i|^2`` for model points P_i (n, 3) in the object
    frame and measured points p_i (n, 3) in the camera frame (metres): centroids, SVD of the
    cross-covariance, and the det correction that makes the result a rotation (never a
    reflection). Throws ValueError for fewer than 3 points, mismatched counts,
    non-finite values, or a collinear or coincident model.

    Parameters
    ----------
    model_points_o : array_like, shape (n, 3)
        Model in the object frame, metres, n >= 3, not collinear.
    measured_points_c : array_like, shape (n, 3)
        The same points measured in the camera frame.

    Returns
    -------
    numpy.ndarray, shape (4, 4)
        cTo, a proper rigid transform (never a reflection).
    """

def image_point_task_feature(interaction: str = "current") -> TaskFeature:
    """
    Image points (eq. 2) of one camera, from the measured pixels and depths.

    Parameters
    ----------
    interaction : {'current', 'desired', 'mean'}, default 'current'
        Where the interaction matrices are evaluated.

    Returns
    -------
    TaskFeature
    """

def inverse(T: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    """
    aTb^-1 = bTa.

    Parameters
    ----------
    T : array_like, shape (4, 4)

    Returns
    -------
    numpy.ndarray, shape (4, 4)
    """

def is_isotropic_target(
    points_o: numpy.typing.ArrayLike, tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-09
) -> bool:
    """
    True if sum_i b_i b_i^t = alpha I (centred model) within `tolerance` relative to alpha:
    the condition actually used by the exact screw of eq. (20) (eq. 52). True for the regular
    tetrahedron and the cube, false for the square (its M is diagonal but sum b b^t is not
    isotropic), for which eq. (20) holds only when u is normal to or in its plane.

    Parameters
    ----------
    points_o : array_like, shape (n, 3)
        Model points in the object frame, metres.
    tolerance : float, default 1e-9
        Relative tolerance on sum_i b_i b_i^t - alpha I, as a fraction of alpha.
    """

def is_rotation(
    R: numpy.typing.ArrayLike, tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-06
) -> bool:
    """
    True if R is finite, R^t R = I within `tolerance` (max-abs) and det R > 0. Throws
    ValueError naming "tolerance" unless it is finite and >= 0.

    Parameters
    ----------
    R : array_like, shape (3, 3)
        The matrix to test.
    tolerance : float, default 1e-6
        Largest entry of ``|R^t R - I|`` accepted (finite, >= 0).
    """

def l_omega(thetau: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    """
    L_omega = I - (theta/2) [u]x + (1 - sinc(theta) / sinc^2(theta/2)) [u]x^2, eq. (76), for the
    rotation vector `theta_u` (radians). Written with w = u theta so that it is smooth at 0.
    det L_omega = 1 / sinc^2(theta / 2). Throws ValueError naming "thetau" for NaN/inf,
    or if the result overflows (theta beyond 1e100 of rotation.hpp, near a multiple of 2 pi).

    Parameters
    ----------
    thetau : array_like, shape (3,)
        u * theta, radians.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
    """

def l_omega_inverse(thetau: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    """
    The closed-form inverse, eq. (79):
    L_omega^-1 = I + (theta/2) sinc^2(theta/2) [u]x + (1 - sinc(theta)) [u]x^2.
    It satisfies L_omega^-1 u theta = u theta, eq. (81). Any finite `theta_u` (large angles as in
    rotation()); throws ValueError naming "thetau" for NaN/inf.

    Parameters
    ----------
    thetau : array_like, shape (3,)

    Returns
    -------
    numpy.ndarray, shape (3, 3)
    """

def linear_point_interaction(
    A: numpy.typing.ArrayLike, p: numpy.typing.ArrayLike
) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 6]"]:
    """
    The 3x6 interaction matrix of the linear point feature s_i = A p_i (p_i in metres, camera
    frame): [-A, A [p_i]x], eq. (5) with A = K, eq. (15) with the stereo A of eq. (14), and
    eq. (16) with A = I.

    Parameters
    ----------
    A : array_like, shape (3, 3)
        The linear map of the feature (K, the stereo A or the identity).
    p : array_like, shape (3,)
        The point in the camera frame, metres.
    """

def normalized_point_interaction(
    x: typing.SupportsFloat | typing.SupportsIndex,
    y: typing.SupportsFloat | typing.SupportsIndex,
    Z: typing.SupportsFloat | typing.SupportsIndex,
) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 6]"]:
    """
    The 2x6 interaction matrix of the normalized image point (x, y) at depth Z (metres), the
    right factor of eq. (2):

    ::

        [[-1/Z, 0, x/Z, x y, -(1 + x^2), y],
         [0, -1/Z, y/Z, 1 + y^2, -x y, -x]]

    Parameters
    ----------
    x, y : float
        Normalized image coordinates (X / Z, Y / Z), finite.
    Z : float
        Depth of the point in the camera frame, metres (> 0).
    """

def object_thetau_task_feature() -> TaskFeature:
    """
    PBVS on the object pose, its rotation: s = theta-u of cRo (s* that of dRo), L = [0, -L_omega].

    Returns
    -------
    TaskFeature
    """

def object_translation_task_feature() -> TaskFeature:
    """
    PBVS on the object pose, its translation: s = c_t_o (s* = d_t_o), L = [-I, [c_t_o]x].

    Returns
    -------
    TaskFeature
    """

def pixel_point_interaction(
    camera: Camera,
    u: typing.SupportsFloat | typing.SupportsIndex,
    v: typing.SupportsFloat | typing.SupportsIndex,
    Z: typing.SupportsFloat | typing.SupportsIndex,
) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 6]"]:
    """
    The 2x6 interaction matrix of the pixel (u, v) at depth Z, eq. (2):
    [[a_u, a_uv], [0, a_v]] times normalized_point_interaction(x, y, Z).

    Parameters
    ----------
    camera : Camera
        Its K gives a_u, a_v, a_uv and the principal point.
    u, v : float
        The pixel, finite.
    Z : float
        Depth of the point in the camera frame, metres (> 0).
    """

def plane_inverse_depth(
    p_c: numpy.typing.ArrayLike, n_c: numpy.typing.ArrayLike
) -> numpy.typing.NDArray[numpy.float64]:
    """
    The plane (A, B, C) with 1/Z = A x + B y + C (x, y normalized) of the plane through the
    point p_c (camera frame, metres) with normal n_c (camera frame): from n . (X - p) = 0,
    (A, B, C) = n / (n . p). Throws ValueError if the plane passes through the
    camera centre (n . p = 0) or the normal is zero.

    Parameters
    ----------
    p_c, n_c : array_like, shape (3,)
        A point of the plane and its normal, camera frame (metres).

    Raises
    ------
    ValueError
        A zero normal or a plane through the camera centre.
    """

def point_depth_task_feature() -> TaskFeature:
    """
    The depths Z_i of the points (row 3 of each point of eq. 4: L_i = (0, 0, -1, -Y_i, X_i, 0)),
    from one camera's pixels and depths.

    Returns
    -------
    TaskFeature
    """

def point_depths(
    object_points: numpy.typing.ArrayLike, cTo: numpy.typing.ArrayLike
) -> numpy.typing.NDArray[numpy.float64]:
    """
    Z_i, the third coordinate of cTo P_i, for points P_i (n, 3) in the object frame (metres).
    Throws ValueError for non-finite points.

    Parameters
    ----------
    object_points : array_like, shape (n, 3)
        Object frame, metres.
    cTo : array_like, shape (4, 4)

    Returns
    -------
    numpy.ndarray, shape (n,)
    """

def points_3d_pseudo_inverse(
    cTo: numpy.typing.ArrayLike, points_o: numpy.typing.ArrayLike
) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, n]"]:
    """
    L^+ (6 x 3n) of the 3D-point interaction matrix (eq. 16), eqs. (17)-(19): the above with
    A = I, T_i = R M^-1 [b_i]x R^t.

    Parameters
    ----------
    cTo : array_like, shape (4, 4)
        Pose of the object frame o in the camera frame c (metres).
    points_o : array_like, shape (n, 3)
        Model points in the object frame, metres.
    """

def points_3d_task_feature() -> TaskFeature:
    """
    3D points (eq. 16) back-projected from one camera's pixels and depths.

    Returns
    -------
    TaskFeature
    """

def points_with_depth_pseudo_inverse(
    K: numpy.typing.ArrayLike, cTo: numpy.typing.ArrayLike, points_o: numpy.typing.ArrayLike
) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, n]"]:
    """
    L^+ (6 x 3n) of the points-with-depth interaction matrix, eqs. (8)-(9) / (41)-(42):
    block i = [-(1/n)(A^t A)^-1 A^t + [p]x T_i; T_i], T_i = R M^-1 [b_i]x R^t A^t, with
    p = cTo * centroid (camera frame), R = cRo, M of eq. (39), A = K. Throws
    ValueError for < 3 points, collinear points, non-finite input, a K that is not an
    intrinsic matrix (require_camera_matrix), a cTo whose rotation block is not a rotation, or a
    result that overflows.

    Parameters
    ----------
    K : array_like, shape (3, 3)
        Intrinsic matrix A, pixels.
    cTo : array_like, shape (4, 4)
        Pose of the object frame o in the camera frame c (metres).
    points_o : array_like, shape (n, 3)
        Model points in the object frame, metres.
    """

def points_with_depth_task_feature() -> TaskFeature:
    """
    Points with depth (eq. 4) of one camera, from the measured pixels and depths.

    Returns
    -------
    TaskFeature
    """

def polar_point_interaction(
    rho: typing.SupportsFloat | typing.SupportsIndex,
    theta: typing.SupportsFloat | typing.SupportsIndex,
    Z: typing.SupportsFloat | typing.SupportsIndex,
) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 6]"]:
    """
    The 2x6 interaction matrix of (rho, theta) for the normalized point at radius rho (> 0),
    angle theta and depth Z (metres), from x_dot and y_dot of eq. (2) with
    rho_dot = c x_dot + s y_dot and theta_dot = (c y_dot - s x_dot) / rho, c = cos theta,
    s = sin theta (Corke, Spindler and Chaumette 2009, eq. 6):

    ::

        [[-c/Z, -s/Z, rho/Z, (1 + rho^2) s, -(1 + rho^2) c, 0],
         [s/(rho Z), -c/(rho Z), 0, c/rho, s/rho, -1]].

    Parameters
    ----------
    rho : float
        Radius of the normalized point, > 0.
    theta : float
        Angle, rad.
    Z : float
        Depth, metres, > 0.
    """

def pose(
    translation: numpy.typing.ArrayLike, thetau: numpy.typing.ArrayLike
) -> numpy.typing.NDArray[numpy.float64]:
    """
    The pose with translation `translation` (metres) and rotation R(`theta_u`) (radians).

    Parameters
    ----------
    translation : array_like, shape (3,)
        a_t_b, metres.
    thetau : array_like, shape (3,)
        u * theta of aRb, radians.

    Returns
    -------
    numpy.ndarray, shape (4, 4)
        aTb, with x_a = aRb x_b + a_t_b.
    """

def pose_fp_screw(
    cTo: numpy.typing.ArrayLike,
    dTo: numpy.typing.ArrayLike,
    gain: typing.SupportsFloat | typing.SupportsIndex,
) -> numpy.typing.NDArray[numpy.float64]:
    """
    Eqs. (31)-(32): the camera twist of the pose-in-F_p law,
    v = -lambda (-c_p_o + d_p_o - [c_p_o]x dRo u theta, -dRo u theta), u theta of dRo^t cRo.
    Equals -lambda L^-1 e of PoseFpFeatures.

    Parameters
    ----------
    cTo : array_like, shape (4, 4)
        Current pose of the object frame o in the camera frame c (metres).
    dTo : array_like, shape (4, 4)
        The desired pose dTo of the object in the desired camera frame.
    gain : float
        lambda, 1/s.
    """

def pose_from_rvec_tvec(rvec: typing.Any, tvec: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
    """
    The pose cTo with rotation R(rvec) (eq. 68) and translation tvec. Throws
    ValueError for non-finite input.

    Parameters
    ----------
    rvec : array_like, shape (3,) or (3, 1)
        Rodrigues axis-angle u theta of cRo, rad (as cv2.solvePnP returns it).
    tvec : array_like, shape (3,) or (3, 1)
        c_t_o, metres.
    """

def pose_to_rvec_tvec(
    cTo: numpy.typing.ArrayLike,
) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
    """
    OpenCV's pose representation of cTo: rvec = u theta of cRo (Rodrigues axis-angle, radians,
    theta in [0, pi]) and tvec = c_t_o (metres), as cv2.solvePnP returns them.

    Parameters
    ----------
    cTo : array_like, shape (4, 4)
        Pose of the object frame o in the camera frame c (metres).

    Returns
    -------
    rvec : numpy.ndarray, shape (3,)
        Rodrigues axis-angle u * theta of cRo, radians, theta in [0, pi].
    tvec : numpy.ndarray, shape (3,)
        c_t_o, metres.
    """

def pose_vector(T: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    """
    The pose (t, u theta) as a 6-vector, translation first, for errors and reports.

    Parameters
    ----------
    T : array_like, shape (4, 4)
        A pose aTb (metres).
    """

def posit(
    object_points: numpy.typing.ArrayLike,
    image_points: numpy.typing.ArrayLike,
    camera: typing.Any,
    *,
    max_iterations: typing.SupportsIndex = 100,
    tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-06,
    refine: bool = False,
    method: str = "auto",
    refine_max_iterations: typing.SupportsIndex = 20,
    refine_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-08,
) -> PoseEstimate:
    """
    One-shot POSIT: builds a Posit for `object_points` (n >= 4, object frame) with `method` and
    estimates cTo from `image_points` (n, 2) pixels. Argument order of cv2.solvePnP. For
    repeated images of one model, build a Posit once instead.

    Parameters
    ----------
    object_points : array_like, shape (n, 3)
        Model points in the object frame, metres, n >= 4.
    image_points : array_like, shape (n, 2)
        Their pixels (u, v).
    camera : Camera
    max_iterations : int, default 100
        Cap on the POSIT iterations (>= 1).
    tolerance : float, default 1e-6
        Stop when no corrected image point x_i (1 + eps_i), y_i (1 + eps_i) moves by more than this
        between two iterations, in pixels (> 0). POSIT converges linearly to the exact perspective
        pose of noise-free data, so the pose error at the end is of the order of this tolerance.
        Noise-free data then give the exact perspective pose to about this accuracy.
    refine : bool, default False
        Refine the POSIT pose by Levenberg-Marquardt on the reprojection error (refine_pose). The
        POSIT iterations then stop at max(tolerance, 1e-2): refinement takes
        over from there.
    refine_max_iterations : int, default 20
    refine_tolerance : float, default 1e-8
        Step size ``|omega| + |v| / mean depth`` below which the refinement stops.
    method : {'auto', 'non_coplanar', 'coplanar'}, default 'auto'
        With 'auto', coplanar models (thinnest extent <= 1e-3 of the largest) go to coplanar POSIT.

    Returns
    -------
    PoseEstimate

    Raises
    ------
    ValueError
        Fewer than 4 points, mismatched counts, NaN/inf, collinear model, coplanar model with
        method='non_coplanar', bad options.
    """

def predict_camera_pose(
    wTo: numpy.typing.ArrayLike,
    cTo0: numpy.typing.ArrayLike,
    dTo: numpy.typing.ArrayLike,
    gain: typing.SupportsFloat | typing.SupportsIndex,
    times: numpy.typing.ArrayLike,
) -> numpy.typing.NDArray[numpy.float64]:
    """
    Eq. (35): the camera pose wTc(t) for the object at wTo: wRc(t) = wRo R(u theta e^-lambda t)
    dRo^t with u theta of cRo(0)^t dRo, and w_p_c(t) = -wRc(t) c_p_o(t) + w_p_o.

    Parameters
    ----------
    wTo : array_like, shape (4, 4)
        Pose of the object frame o in the world frame w (metres).
    cTo0 : array_like, shape (4, 4)
        Pose of the object frame o in the camera frame at t = 0 (metres).
    dTo : array_like, shape (4, 4)
        The desired pose dTo of the object in the desired camera frame.
    gain : float
        Constant lambda, 1/s (> 0).
    times : array_like, shape (N,)
        Times t, seconds (finite, >= 0).
    """

def predict_image_points(
    cTo0: numpy.typing.ArrayLike,
    dTo: numpy.typing.ArrayLike,
    points_o: numpy.typing.ArrayLike,
    gain: typing.SupportsFloat | typing.SupportsIndex,
    times: numpy.typing.ArrayLike,
) -> numpy.typing.NDArray[numpy.float64]:
    """
    Eq. (28), for small rotations: c_p_i(t) ~ d_p_i + (c_p_i(0) - d_p_i) exp(-lambda t), the
    straight 3D lines whose projections are straight image lines; one (n, 3) array per time
    (camera frame; project with Camera.project for pixels).

    Parameters
    ----------
    cTo0 : array_like, shape (4, 4)
        Pose of the object frame o in the camera frame at t = 0 (metres).
    dTo : array_like, shape (4, 4)
        The desired pose dTo of the object in the desired camera frame.
    points_o : array_like, shape (n, 3)
        Model points in the object frame, metres.
    gain : float
        Constant lambda, 1/s (> 0).
    times : array_like, shape (N,)
        Times t, seconds (finite, >= 0).
    """

def predict_object_orientation(
    cTo0: numpy.typing.ArrayLike,
    dTo: numpy.typing.ArrayLike,
    gain: typing.SupportsFloat | typing.SupportsIndex,
    times: numpy.typing.ArrayLike,
) -> numpy.typing.NDArray[numpy.float64]:
    """
    Eq. (27): cRo(t) = dRo R(u theta(0) exp(-lambda t)), u theta(0) of dRo^t cRo(0) (eq. 60).

    Parameters
    ----------
    cTo0 : array_like, shape (4, 4)
        Initial pose of the object in the camera frame.
    dTo : array_like, shape (4, 4)
        The desired pose dTo of the object in the desired camera frame.
    gain : float
        Constant lambda, 1/s (> 0).
    times : array_like, shape (N,)
        Seconds, >= 0.
    """

def predict_object_points(
    cTo0: numpy.typing.ArrayLike,
    dTo: numpy.typing.ArrayLike,
    points_o: numpy.typing.ArrayLike,
    gain: typing.SupportsFloat | typing.SupportsIndex,
    times: numpy.typing.ArrayLike,
) -> numpy.typing.NDArray[numpy.float64]:
    """
    Eq. (67), exact: c_p_i(t) = cRo(t) o_p_i + c_p_o(t) for the model points_o (n, 3); one
    (n, 3) array per time.

    Parameters
    ----------
    cTo0 : array_like, shape (4, 4)
        Pose of the object frame o in the camera frame at t = 0 (metres).
    dTo : array_like, shape (4, 4)
        The desired pose dTo of the object in the desired camera frame.
    points_o : array_like, shape (n, 3)
        Model points in the object frame, metres.
    gain : float
        Constant lambda, 1/s (> 0).
    times : array_like, shape (N,)
        Times t, seconds (finite, >= 0).
    """

def predict_object_position(
    cTo0: numpy.typing.ArrayLike,
    dTo: numpy.typing.ArrayLike,
    gain: typing.SupportsFloat | typing.SupportsIndex,
    times: numpy.typing.ArrayLike,
) -> numpy.typing.NDArray[numpy.float64]:
    """
    Eq. (26): c_p_o(t) = (c_p_o(0) - d_p_o) exp(-lambda t) + d_p_o, one row per time (N, 3).
    `cTo0` initial pose of the object in the camera, `dTo` desired, `gain` lambda (1/s, > 0),
    `times` (N,) seconds (finite, >= 0).

    Parameters
    ----------
    cTo0 : array_like, shape (4, 4)
        Initial pose of the object in the camera frame.
    dTo : array_like, shape (4, 4)
        The desired pose dTo of the object in the desired camera frame.
    gain : float
        Constant lambda, 1/s (> 0).
    times : array_like, shape (N,)
        Seconds, >= 0.
    """

def predicted_centroid_velocity(
    points_c: numpy.typing.ArrayLike,
    points_d: numpy.typing.ArrayLike,
    gain: typing.SupportsFloat | typing.SupportsIndex,
) -> numpy.typing.NDArray[numpy.float64]:
    """
    Eq. (11): lambda (p* - p) for the centroids p, p* of points_c and points_d (n, 3 each):
    equal to centroid_velocity under -lambda L^+ e for points with depth or 3D points.

    Parameters
    ----------
    points_c : array_like, shape (n, 3)
        Current points in the camera frame, metres.
    points_d : array_like, shape (n, 3)
        The same points at the desired pose, camera frame, metres.
    gain : float
        lambda, 1/s.
    """

def project_circles(circles_c: numpy.typing.ArrayLike) -> tuple[typing.Any, typing.Any]:
    """
    Image ellipses of 3D circles of the camera frame (exact conic section; a Python function over try_project_circles).

    Returns
    -------
    ellipses : numpy.ndarray, shape (n, 5)
        (x_g, y_g, n20, n11, n02) in normalized coordinates (n_ij = mu_ij / area; the centroid is
        not the projection of the circle's centre).
    planes : numpy.ndarray, shape (n, 3)
        (A, B, C) with 1/Z = A x + B y + C on each circle's plane.


    Parameters
    ----------
    circles_c : array_like, shape (n, 7)
        n 3D circles, one per row: centre (X, Y, Z), unit normal (nx, ny, nz), radius r (metres).

    Raises
    ------
    ValueError
        Wrong shape or number of circles, NaN/inf, a radius <= 0, a non-unit normal, a circle not
        wholly in front of the camera, or one seen edge-on (its image is a segment).
    """

def project_lines(lines_c: numpy.typing.ArrayLike) -> tuple[typing.Any, typing.Any]:
    """
    Image lines of 3D lines of the camera frame (a Python function over try_project_lines).

    Returns
    -------
    rho_theta : numpy.ndarray, shape (n, 2)
        Canonical (rho >= 0, theta in (-pi, pi]) lines x cos(theta) + y sin(theta) = rho in
        normalized coordinates.
    planes : numpy.ndarray, shape (n, 4)
        Planes (A, B, C, D) holding each line, perpendicular to its interpretation plane, with
        ``|(A, B, C)| = 1`` and D < 0.


    Parameters
    ----------
    lines_c : array_like, shape (n, 6)
        n 3D lines, one per row, each by two distinct points (X1, Y1, Z1, X2, Y2, Z2), metres, in
        the frame the name says.

    Raises
    ------
    ValueError
        Wrong shape or number of lines, NaN/inf, a point at or behind the camera, coincident points,
        or a line whose image is degenerate (through the optical centre: a point).
    """

def pseudo_inverse(
    L: numpy.typing.ArrayLike,
    relative_threshold: typing.SupportsFloat | typing.SupportsIndex = 1e-06,
) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, n]"]:
    """
    The pseudo-inverse (6 x m) of L (m x 6) with the relative singular-value threshold.

    Parameters
    ----------
    L : array_like, shape (m, 6)
        The matrix to invert (an interaction matrix, m <= 6).
    relative_threshold : float, default 1e-6
        Singular values at most this fraction of the largest count as zero; in [0, 1).
    """

def quantize(
    pixels: numpy.typing.ArrayLike, step: typing.SupportsFloat | typing.SupportsIndex = 1.0
) -> numpy.typing.NDArray[numpy.float64]:
    """
    Pixels rounded to the nearest multiple of `step` (pixels, > 0): the quantisation of a sensor
    that reports integer pixel coordinates when step = 1. A pixel with ``|p / step|`` >= 2^52 (a step
    so small that p is already a multiple of it to within rounding) is kept as it is. Throws
    ValueError naming "step" unless it is finite and > 0, "pixels" for NaN/inf.

    Parameters
    ----------
    pixels : array_like, shape (n, 2)
        Pixels (u, v), finite.
    step : float, default 1.0
        Quantisation step, pixels (finite, > 0).
    """

def reference_log_depth_task_feature(reference_o: numpy.typing.ArrayLike) -> TaskFeature:
    """
    2 1/2 D, the reference point's log-depth ln Z (L = (0, 0, -1, -y Z, x Z, 0) / Z).

    Parameters
    ----------
    reference_o : array_like (3,)
        The reference point in the object frame (metres; the named scheme takes the centroid of
        the target model).

    Returns
    -------
    TaskFeature
    """

def reference_point_task_feature(reference_o: numpy.typing.ArrayLike) -> TaskFeature:
    """
    2 1/2 D, the reference point's normalized image coordinates (x, y) (eq. 2 rows), the point
    `reference_o` of the object frame (metres) seen at the measured cTo.

    Parameters
    ----------
    reference_o : array_like (3,)
        The reference point in the object frame (metres; the named scheme takes the centroid of
        the target model).

    Returns
    -------
    TaskFeature
    """

def refine_pose(
    object_points: numpy.typing.ArrayLike,
    image_points: numpy.typing.ArrayLike,
    camera: typing.Any,
    cTo_initial: numpy.typing.ArrayLike,
    *,
    max_iterations: typing.SupportsIndex = 20,
    tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-08,
) -> PoseEstimate:
    """
    Minimises sum_i ``|pi(K, cTo P_i) - m_i|^2`` (pixels^2) over cTo, starting at `cTo_initial`.
    The pose is updated as cTo <- exp([delta]^) cTo, delta = (v, omega) a twist in the camera
    frame, with the damped Gauss-Newton step (H + mu diag H) delta = -g, H = J^t J and g = J^t r
    accumulated point by point (no n x 6 Jacobian); mu = 0 (Gauss-Newton) until a step fails,
    then 1e-4, times 10 per failure and a tenth per success. Object
    points (n >= 3, object frame, metres), image points (n, 2) pixels. Status 'converged' when a
    step falls below the tolerance or no step reduces the error any more, 'max_iterations' at the
    cap, 'behind_camera' (pose returned unchanged) if cTo_initial puts a point at Z <= 0. A trial
    step that would put a point behind the camera is rejected. Throws ValueError for
    bad input. Does not allocate.

    Parameters
    ----------
    object_points : array_like, shape (n, 3)
        Object frame, metres, n >= 3.
    image_points : array_like, shape (n, 2)
        Pixels.
    camera : Camera
    cTo_initial : array_like, shape (4, 4)
        Starting pose; all points must be in front of the camera.
    max_iterations : int, default 20
    tolerance : float, default 1e-8
        Stop when ``|omega| (rad) + |v| / mean depth`` of a step is below this.

    Returns
    -------
    PoseEstimate
        status 'converged', 'max_iterations' or 'behind_camera' (cTo_initial returned).
    """

def reprojection_rms(
    object_points: numpy.typing.ArrayLike,
    image_points: numpy.typing.ArrayLike,
    camera: typing.Any,
    cTo: numpy.typing.ArrayLike,
) -> float:
    """
    sqrt((1/n) sum_i ``|pi(K, cTo P_i) - m_i|^2``), pixels, for model points P_i (n, 3) in the
    object frame (metres) and measured pixels m_i (n, 2). 1e300 (1e300, finite) if a
    point has Z <= 0 in the camera. Throws ValueError for mismatched counts, no points or
    non-finite input. Does not allocate.

    Parameters
    ----------
    object_points : array_like, shape (n, 3)
        Model points P_i in the object frame, metres.
    image_points : array_like, shape (n, 2)
        Measured pixels m_i (u, v).
    camera : Camera
        The camera pi(K, .) projects with.
    cTo : array_like, shape (4, 4)
        Pose of the object frame o in the camera frame c (metres).
    """

def rotation(thetau: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    """
    R(u theta) = exp([u theta]x) by Rodrigues' formula, eq. (68). `theta_u` in radians (any
    norm up to the largest double: see 1e100); stable near theta = 0. Throws
    ValueError naming "thetau" for NaN/inf or a norm beyond the largest double.

    Parameters
    ----------
    thetau : array_like, shape (3,)
        Rotation vector u * theta, radians.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
    """

def scaled_image_point_task_feature() -> TaskFeature:
    """
    The depth-scaled image points (u_i Z_i, v_i Z_i) of points with depth (rows 1 and 2 of each
    point of eq. 4, L from eq. 5), from one camera's pixels and depths.

    Returns
    -------
    TaskFeature
    """

def scheme(scheme: str) -> SchemeTraits:
    """
    The registry entry of one scheme.

    Parameters
    ----------
    scheme : str
        A scheme name (see `schemes`).

    Returns
    -------
    SchemeTraits

    Raises
    ------
    ValueError
        For an unknown name (the message lists the valid ones).
    """

def schemes() -> list:
    """
    The scheme registry: every scheme's `SchemeTraits`, in a fixed order.

    Every list of schemes in the package (the docstrings of `simulate` and `Servo`, the benchmark
    suite, campaigns, the image loop) is read from it.

    Returns
    -------
    list of SchemeTraits
        One entry per scheme name that `Servo` takes; those with ``simulated`` run in `simulate`.

    Examples
    --------
    >>> import visualservo as vs
    >>> [s.name for s in vs.schemes() if s.stereo and not s.monocular]
    ['stereo_ibvs', 'stereo_disparity']
    """

def simulate(
    scheme: str,
    target: numpy.ndarray,
    cTo: numpy.ndarray,
    cdTo: numpy.ndarray,
    *,
    camera: Camera | None = None,
    rig: StereoRig | None = None,
    robot: Robot | None = None,
    eTc: numpy.ndarray | None = None,
    eTo: numpy.ndarray | None = None,
    noise: PixelNoise | None = None,
    controller_camera: Camera | None = None,
    controller_rig: StereoRig | None = None,
    controller_eTc: numpy.ndarray | None = None,
    controller_target: numpy.ndarray | None = None,
    gain: float | tuple[float, float, float] | AdaptiveGain = 0.5,
    interaction: str = "current",
    three_d: str = "true",
    refine_pose: bool = False,
    singular_threshold: float = 1e-06,
    condition_limit: float = 10000.0,
    max_linear_speed: float = ...,
    max_angular_speed: float = ...,
    smooth_start: float = 0.0,
    projector: str = "classical",
    norm_switch: float = 0.1,
    joint_limit_avoidance: bool | JointLimitAvoidance = False,
    robust: str = "none",
    robust_tuning: float = 0.0,
    robust_min_scale: float = 1e-06,
    min_points: int = 0,
    dt: float = 0.04,
    max_time: float = 60.0,
    tolerance_translation: float = 0.0001,
    tolerance_rotation: float = 0.00017453292519943296,
    divergence_factor: float = 10.0,
    robot_singular_threshold: float = 0.001,
    quantization: float = 0.0,
    rate_2d: float = 0.0,
    rate_3d: float = 0.0,
    delay: bool = False,
    depth_scale: float = 1.0,
    joint_space: bool = False,
    configuration: str = "eye_in_hand",
    seed: int = 0,
    record_history: bool = True,
) -> SimulationResult:
    """
    Runs one task to its end (ServoSimulation(setup, options).run()).

    Parameters
    ----------
    scheme : str
        A scheme of the registry (`schemes`) with ``simulated``:

        - 'ibvs': image points, eq. (2) (takes `interaction`).
        - 'ibvs_depth': image points with their depths, eq. (4).
        - 'points3d': 3D points, eq. (16) (triangulated by a rig, or back-projected pixels and
          depths).
        - 'stereo_ibvs': left and right image points (stereo rig) (takes `interaction`).
        - 'stereo_disparity': stereo points (u, v, disparity), eq. (12) (stereo rig).
        - 'pose_fp': object pose in the frame F_p, eqs. (21)-(32).
        - 'pbvs': classic camera-pose PBVS (straight camera path).
        - 'pbvs_object': object pose in the camera frame, eq. (29).
        - '2.5d': 2 1/2 D (Malis, Chaumette and Boudet 1999): image point and log-depth of the
          target centroid, u theta of c*Rc.
        - 'polar': polar image points (rho, theta) (takes `interaction`).
        - 'partitioned': partitioned IBVS (Corke and Hutchinson 2001), its partitioned law.
        - 'moments': discrete image moments of the points (Tahri and Chaumette 2005).
        - 'lines': image lines (rho, theta) of the target polygon's edges (takes `interaction`).
        - 'ellipses': image ellipses of the circles through consecutive point triples (takes
          `interaction`).
    target : array_like, shape (n, 3)
        Target points (n, 3) in the object frame o, metres.
    cTo, cdTo : array_like, shape (4, 4)
        Initial and desired poses of the object in the controlled frame (camera, or the rig's
        cyclopean frame for stereo).
    camera : Camera, optional
        The true monocular camera (required by the monocular image schemes).
    rig : StereoRig, optional
        The true stereo rig (required by the stereo schemes; 'points3d' and the pose schemes use it
        when no camera is given).
    robot : FreeFlyingCamera, CartesianGantry or Pa10Arm, optional
        Robot carrying the camera, in its initial configuration (copied). Default: a free-flying
        camera moved exactly by the twist, the world frame being the object frame.
    eTc : array_like (4, 4), optional
        Pose of the controlled frame in the end-effector frame (eye-in-hand).
        Default: identity.
    eTo : array_like (4, 4), optional
        Eye-to-hand: pose of the object in the end-effector frame.
        Default: identity.
    noise : PixelNoise, optional
        Pixel noise of the sensor (its kind, amplitudes and seed; `seed` overrides its seed).
    controller_camera : Camera, optional
        The camera model the controller uses (calibration error); default: the true one.
    controller_rig : StereoRig, optional
        The rig model the controller uses (calibration error); default: the true one.
    controller_eTc : array_like (4, 4), optional
        The hand-eye pose the controller uses (calibration error); default: the true one.
    controller_target : array_like (n, 3), optional
        The target model the controller uses (model error; same n as `target`), where a model is
        used: the 3D estimates of three_d='estimated' (POSIT, the rig's rigid fit).
    gain : float, tuple or AdaptiveGain, default 0.5
        lambda (1/s), or (gain_at_zero, gain_at_infinity, slope_at_zero) for an adaptive gain in
        ||e||.
    interaction : {'current', 'desired', 'mean'}, default 'current'
        Where image-point interaction matrices are evaluated ('ibvs', 'stereo_ibvs').
    three_d : {'true', 'estimated'}, default 'true'
        Source of the 3D data (depths, 3D points, pose): given with each measurement, or estimated
        from the pixels (POSIT, or the rig's triangulation).
    refine_pose : bool, default False
        Refine POSIT poses by Levenberg-Marquardt (a coplanar target is always refined).
    singular_threshold : float, default 1e-06
        Relative singular-value threshold of the pseudo-inverse, in [0, 1): a singular value dropped
        below it makes the status 'singular'.
    condition_limit : float, default 10000.0
        Condition number of L above which an update is ill-conditioned (> 1): the twist is still
        commanded, the output's control_status is 'ill_conditioned' (the twist is large because L is
        nearly singular).
    max_linear_speed : float, default inf
        Twist saturation (m/s, > 0; inf: none), direction kept.
    max_angular_speed : float, default inf
        Twist saturation (rad/s, > 0; inf: none), direction kept.
    smooth_start : float, default 0.0
        mu (1/s, >= 0; 0: off) of the smooth start (continuous sequencing, Mansard and Chaumette
        2007): v(t) = -lambda L^+ e + exp(-mu (t - t0)) lambda L^+(t0) e(t0), t0 the first update;
        the first twist is zero and the velocity rises with the time constant 1/mu to the plain law.
        Needs the time of each update.
    projector : {'classical', 'norm'}, default 'classical'
        Projector of the secondary tasks in joint-space control (see JointLimitAvoidance).
    norm_switch : float, default 0.1
        Projector 'norm': fraction of the first ||e|| where the hand-over to the classical law
        starts (it ends at half of it), (0, 1].
    joint_limit_avoidance : bool or JointLimitAvoidance, default False
        Joint-limit avoidance as a secondary task (True, or a JointLimitAvoidance; joint-space
        control with joint limits).
    robust : {'none', 'huber', 'tukey'}, default 'none'
        M-estimator of the robust law v = -lambda (W L)^+ W e: 'none' (the plain law), 'huber' or
        'tukey', with weights (scale: the median absolute deviation) of the residuals of the fit e ~
        L x, iterated; for the laws on a stacked L and e (the point schemes), not the closed-form
        inverse of the pose schemes.
    robust_tuning : float, default 0.0
        Tuning constant of the M-estimator (>= 0; 0: its default, 1.345 Huber, 4.6851 Tukey).
    robust_min_scale : float, default 1e-06
        Floor of the robust scale, in the units of e (>= 0).
    min_points : int, default 0
        With matched points (ids): the fewest an update needs (0: the fewest that give a full-rank
        L).
    dt : float, default 0.04
        Control period (s, > 0): the twist is held over dt, the pose moved by the exact SE(3)
        exponential (docs/conventions.md).
    max_time : float, default 60.0
        Time limit (s, > 0).
    tolerance_translation : float, default 0.0001
        Convergence tolerance on the true translation error of cTo against cdTo (m, > 0).
    tolerance_rotation : float, default 0.00017453292519943296
        Convergence tolerance on the true rotation error of cTo against cdTo (rad, > 0).
    divergence_factor : float, default 10.0
        The run diverges when the target is farther than this (> 1) times the larger of its initial
        and desired distances.
    robot_singular_threshold : float, default 0.001
        Smallest robot-Jacobian singular value below which the run ends 'robot_singular' (>= 0); 0
        disables the check.
    quantization : float, default 0.0
        Pixel quantization step (pixels, >= 0); 0: none.
    rate_2d : float, default 0.0
        Rate of the image measurements (Hz, >= 0); 0: every control step.
    rate_3d : float, default 0.0
        Rate of the 3D data (Hz, >= 0; a divisor of the 2D rate); 0: the 2D rate.
    delay : bool, default False
        One sample of measurement delay.
    depth_scale : float, default 1.0
        Depth error: the 3D data given to the controller (true or estimated) is scaled by this
        factor (> 0), at the desired pose too; 1: none.
    joint_space : bool, default False
        Joint-space control qdot = -lambda (L cVe eJe)^+ e with the robot's Jacobian (of a
        free-flying camera: the camera twist itself); implied by joint_limit_avoidance.
    configuration : {'eye_in_hand', 'eye_to_hand'}, default 'eye_in_hand'
        'eye_in_hand' (the robot carries the camera) or 'eye_to_hand' (it carries the target at eTo,
        the camera is fixed).
    seed : int, default 0
        Seed of the pixel noise.
    record_history : bool, default True
        Keep the per-sample history (off for batch runs that need only the metrics).

    Returns
    -------
    SimulationResult

    Raises
    ------
    ValueError
        Unknown scheme or keyword, a stereo scheme without a rig, wrong pose shapes, dt <= 0, a
        non-positive gain, a target not visible at the desired pose...
    """

def simulate_many(
    scheme: str,
    target: numpy.ndarray,
    cTo: numpy.ndarray,
    cdTo: numpy.ndarray,
    seeds: list[int] | None = None,
    threads: int = 0,
    overrides: list[dict] | None = None,
    *,
    camera: Camera | None = None,
    rig: StereoRig | None = None,
    robot: Robot | None = None,
    eTc: numpy.ndarray | None = None,
    eTo: numpy.ndarray | None = None,
    noise: PixelNoise | None = None,
    controller_camera: Camera | None = None,
    controller_rig: StereoRig | None = None,
    controller_eTc: numpy.ndarray | None = None,
    controller_target: numpy.ndarray | None = None,
    gain: float | tuple[float, float, float] | AdaptiveGain = 0.5,
    interaction: str = "current",
    three_d: str = "true",
    refine_pose: bool = False,
    singular_threshold: float = 1e-06,
    condition_limit: float = 10000.0,
    max_linear_speed: float = ...,
    max_angular_speed: float = ...,
    smooth_start: float = 0.0,
    projector: str = "classical",
    norm_switch: float = 0.1,
    joint_limit_avoidance: bool | JointLimitAvoidance = False,
    robust: str = "none",
    robust_tuning: float = 0.0,
    robust_min_scale: float = 1e-06,
    min_points: int = 0,
    dt: float = 0.04,
    max_time: float = 60.0,
    tolerance_translation: float = 0.0001,
    tolerance_rotation: float = 0.00017453292519943296,
    divergence_factor: float = 10.0,
    robot_singular_threshold: float = 0.001,
    quantization: float = 0.0,
    rate_2d: float = 0.0,
    rate_3d: float = 0.0,
    delay: bool = False,
    depth_scale: float = 1.0,
    joint_space: bool = False,
    configuration: str = "eye_in_hand",
    seed: int = 0,
    record_history: bool = False,
) -> dict:
    """
    Runs many tasks on `threads` threads (0: hardware concurrency, at most 4096, and never more
    than the tasks); result i belongs to task i
    whatever the number of threads. setups and options must have the same size, or options one
    element shared by all. Each task is validated by its run, on the worker threads; after a
    failure no later task starts, and the exception of the lowest failed task index is rethrown
    once all threads stop (bad input: the error a validation in task order gives).

    Parameters
    ----------
    scheme, target : as in `simulate`
    cTo : sequence of array_like (4, 4)
        Initial poses, one per task.
    cdTo : array_like (4, 4), or sequence of array_like (4, 4)
        Desired poses: one per task, or a single one for all (a (4, 4) pose, or a sequence of
        one).
    seeds : sequence of int, optional
        Noise seed per task (default: the `seed` keyword for all).
    threads : int, default 0
        Worker threads (0: one per core; at most 4096, and never more than the tasks). Results do
        not depend on it.
    overrides : sequence of dict, optional
        One dict per task of `simulate` keywords that replace the call's keywords (and `seeds`)
        for that task only, e.g. a controller_camera or controller_eTc per task.
    camera : Camera, optional
        The true monocular camera (required by the monocular image schemes).
    rig : StereoRig, optional
        The true stereo rig (required by the stereo schemes; 'points3d' and the pose schemes use it
        when no camera is given).
    robot : FreeFlyingCamera, CartesianGantry or Pa10Arm, optional
        Robot carrying the camera, in its initial configuration (copied). Default: a free-flying
        camera moved exactly by the twist, the world frame being the object frame.
    eTc : array_like (4, 4), optional
        Pose of the controlled frame in the end-effector frame (eye-in-hand).
        Default: identity.
    eTo : array_like (4, 4), optional
        Eye-to-hand: pose of the object in the end-effector frame.
        Default: identity.
    noise : PixelNoise, optional
        Pixel noise of the sensor (its kind, amplitudes and seed; `seed` overrides its seed).
    controller_camera : Camera, optional
        The camera model the controller uses (calibration error); default: the true one.
    controller_rig : StereoRig, optional
        The rig model the controller uses (calibration error); default: the true one.
    controller_eTc : array_like (4, 4), optional
        The hand-eye pose the controller uses (calibration error); default: the true one.
    controller_target : array_like (n, 3), optional
        The target model the controller uses (model error; same n as `target`), where a model is
        used: the 3D estimates of three_d='estimated' (POSIT, the rig's rigid fit).
    gain : float, tuple or AdaptiveGain, default 0.5
        lambda (1/s), or (gain_at_zero, gain_at_infinity, slope_at_zero) for an adaptive gain in
        ||e||.
    interaction : {'current', 'desired', 'mean'}, default 'current'
        Where image-point interaction matrices are evaluated ('ibvs', 'stereo_ibvs').
    three_d : {'true', 'estimated'}, default 'true'
        Source of the 3D data (depths, 3D points, pose): given with each measurement, or estimated
        from the pixels (POSIT, or the rig's triangulation).
    refine_pose : bool, default False
        Refine POSIT poses by Levenberg-Marquardt (a coplanar target is always refined).
    singular_threshold : float, default 1e-06
        Relative singular-value threshold of the pseudo-inverse, in [0, 1): a singular value dropped
        below it makes the status 'singular'.
    condition_limit : float, default 10000.0
        Condition number of L above which an update is ill-conditioned (> 1): the twist is still
        commanded, the output's control_status is 'ill_conditioned' (the twist is large because L is
        nearly singular).
    max_linear_speed : float, default inf
        Twist saturation (m/s, > 0; inf: none), direction kept.
    max_angular_speed : float, default inf
        Twist saturation (rad/s, > 0; inf: none), direction kept.
    smooth_start : float, default 0.0
        mu (1/s, >= 0; 0: off) of the smooth start (continuous sequencing, Mansard and Chaumette
        2007): v(t) = -lambda L^+ e + exp(-mu (t - t0)) lambda L^+(t0) e(t0), t0 the first update;
        the first twist is zero and the velocity rises with the time constant 1/mu to the plain law.
        Needs the time of each update.
    projector : {'classical', 'norm'}, default 'classical'
        Projector of the secondary tasks in joint-space control (see JointLimitAvoidance).
    norm_switch : float, default 0.1
        Projector 'norm': fraction of the first ||e|| where the hand-over to the classical law
        starts (it ends at half of it), (0, 1].
    joint_limit_avoidance : bool or JointLimitAvoidance, default False
        Joint-limit avoidance as a secondary task (True, or a JointLimitAvoidance; joint-space
        control with joint limits).
    robust : {'none', 'huber', 'tukey'}, default 'none'
        M-estimator of the robust law v = -lambda (W L)^+ W e: 'none' (the plain law), 'huber' or
        'tukey', with weights (scale: the median absolute deviation) of the residuals of the fit e ~
        L x, iterated; for the laws on a stacked L and e (the point schemes), not the closed-form
        inverse of the pose schemes.
    robust_tuning : float, default 0.0
        Tuning constant of the M-estimator (>= 0; 0: its default, 1.345 Huber, 4.6851 Tukey).
    robust_min_scale : float, default 1e-06
        Floor of the robust scale, in the units of e (>= 0).
    min_points : int, default 0
        With matched points (ids): the fewest an update needs (0: the fewest that give a full-rank
        L).
    dt : float, default 0.04
        Control period (s, > 0): the twist is held over dt, the pose moved by the exact SE(3)
        exponential (docs/conventions.md).
    max_time : float, default 60.0
        Time limit (s, > 0).
    tolerance_translation : float, default 0.0001
        Convergence tolerance on the true translation error of cTo against cdTo (m, > 0).
    tolerance_rotation : float, default 0.00017453292519943296
        Convergence tolerance on the true rotation error of cTo against cdTo (rad, > 0).
    divergence_factor : float, default 10.0
        The run diverges when the target is farther than this (> 1) times the larger of its initial
        and desired distances.
    robot_singular_threshold : float, default 0.001
        Smallest robot-Jacobian singular value below which the run ends 'robot_singular' (>= 0); 0
        disables the check.
    quantization : float, default 0.0
        Pixel quantization step (pixels, >= 0); 0: none.
    rate_2d : float, default 0.0
        Rate of the image measurements (Hz, >= 0); 0: every control step.
    rate_3d : float, default 0.0
        Rate of the 3D data (Hz, >= 0; a divisor of the 2D rate); 0: the 2D rate.
    delay : bool, default False
        One sample of measurement delay.
    depth_scale : float, default 1.0
        Depth error: the 3D data given to the controller (true or estimated) is scaled by this
        factor (> 0), at the desired pose too; 1: none.
    joint_space : bool, default False
        Joint-space control qdot = -lambda (L cVe eJe)^+ e with the robot's Jacobian (of a
        free-flying camera: the camera twist itself); implied by joint_limit_avoidance.
    configuration : {'eye_in_hand', 'eye_to_hand'}, default 'eye_in_hand'
        'eye_in_hand' (the robot carries the camera) or 'eye_to_hand' (it carries the target at eTo,
        the camera is fixed).
    seed : int, default 0
        Seed of the pixel noise.
    record_history : bool, default False
        Keep the per-sample history (off for batch runs that need only the metrics).

    The keywords are those of `simulate`, but record_history defaults to False here.

    Returns
    -------
    dict
        'status' (list of str), 'converged' (bool (N,)), 'iterations' (int (N,)) and every metric
        of SimulationResult.metrics as a float array (N,). A metric that may not apply
        (path_ratio, min_border_distance, min_joint_limit_distance, time_to_converge) is 0.0 where
        it does not apply and comes with ``has_<metric>`` (bool (N,)), True where it does: never
        NaN or inf (docs/conventions.md, "Missing measurements and metrics that do not apply").
    """

def simulate_photometric(
    camera: Camera,
    plane: TexturedPlane,
    cTo: numpy.typing.ArrayLike,
    cdTo: numpy.typing.ArrayLike,
    *,
    gain: typing.SupportsFloat | typing.SupportsIndex = 10.0,
    dt: typing.SupportsFloat | typing.SupportsIndex = 0.04,
    mu: typing.SupportsFloat | typing.SupportsIndex = 0.0,
    interaction: str = "desired",
    border: typing.SupportsIndex = 2,
    max_iterations: typing.SupportsIndex = 300,
    tolerance_translation: typing.SupportsFloat | typing.SupportsIndex = 0.0001,
    tolerance_rotation: typing.SupportsFloat | typing.SupportsIndex = 0.00017453292519943296,
    min_coverage: typing.SupportsFloat | typing.SupportsIndex = 0.5,
    divergence_factor: typing.SupportsFloat | typing.SupportsIndex = 10.0,
    record_history: bool = True,
) -> PhotometricResult:
    """
    Photometric visual servoing of a free-flying camera on a textured plane.

    Collewet and Marchand 2011: every iteration renders the plane at the current pose, computes
    the photometric features (s = the intensities, L from the image gradient and the plane's true
    depth) and moves the camera by exp(dt v), v = -gain (H + mu diag(H))^-1 L^t e (their eq. 18;
    mu = 0: Gauss-Newton). The point-target simulate measures points; this is the entry point of
    the photometric scheme.

    Runs photometric servoing from the object pose cTo to cdTo (both: the textured plane's frame
    in the camera frame). The plane's (A, B, C) come from the true pose. Throws
    ValueError for bad input (poses, options, a desired image without texture);
    failures during the run are statuses: a current view without gradient (a constant texture,
    DegenerateFeature) ends the run `singular`, features that overflow `diverged`.

    Parameters
    ----------
    camera : Camera
    plane : TexturedPlane
    cTo, cdTo : array_like, shape (4, 4)
        Initial and desired poses of the plane's frame in the camera frame.
    gain : float, default 10
        lambda (1/s).
    dt : float, default 0.04
        Control period (s).
    mu : float, default 0
        Levenberg-Marquardt damping (>= 0).
    interaction : {'desired', 'current', 'mean'}, default 'desired'
    border : int, default 2
    max_iterations : int, default 300
    tolerance_translation, tolerance_rotation : float
        Convergence on the true camera pose error (m, rad).
    min_coverage : float, default 0.5
        The run ends 'left_field_of_view' when fewer pixels see the plane.
    divergence_factor : float, default 10
    record_history : bool, default True

    Returns
    -------
    PhotometricResult

    Raises
    ------
    ValueError
        Bad poses or options, or a desired view without texture (constant image).
    """

def simulation_statuses() -> list:
    """
    The names of the statuses a run ends with ('converged', ..., 'tracking_lost').
    """

def sinc(theta: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    sinc(theta) = sin(theta) / theta, with sinc(0) = 1. Eq. (77).

    Parameters
    ----------
    theta : float
        Angle, rad.
    """

def skew(a: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    """
    [a]x of a 3-vector a (any unit): [[0, -a3, a2], [a3, 0, -a1], [-a2, a1, 0]]. Throws
    ValueError naming "a" for NaN or inf.

    Parameters
    ----------
    a : array_like, shape (3,)

    Returns
    -------
    numpy.ndarray, shape (3, 3)
    """

def small_rotation_screw(
    cTo: numpy.typing.ArrayLike,
    dTo: numpy.typing.ArrayLike,
    gain: typing.SupportsFloat | typing.SupportsIndex,
) -> numpy.typing.NDArray[numpy.float64]:
    """
    Eq. (10): v ~ -lambda ((p* - p) + [p]x R u theta, R u theta), u theta of R^t R*, with
    R = cRo, R* = dRo, p = c_t_o, p* = d_t_o: the screw of -lambda L^+ e for points with depth
    or 3D points when theta is small. Camera twist (m/s, rad/s), gain lambda in 1/s.

    Parameters
    ----------
    cTo : array_like, shape (4, 4)
        Current pose of the object frame o in the camera frame c (metres).
    dTo : array_like, shape (4, 4)
        The desired pose dTo of the object in the desired camera frame.
    gain : float
        lambda, 1/s.
    """

def stereo_pose(
    model_points_o: numpy.typing.ArrayLike,
    left: numpy.typing.ArrayLike,
    right: numpy.typing.ArrayLike,
    rig: StereoRig,
    *,
    refine: bool = False,
    max_iterations: typing.SupportsIndex = 20,
    tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-08,
) -> StereoPoseEstimate:
    """
    Triangulates the left/right pixels (n, 2 each, n >= 3) with StereoRig.triangulate and fits
    the model points (n, 3, object frame, metres) to them with fit_rigid_pose. With `refine`,
    the fit is then refined by refine_stereo_pose (reprojection error in both images), which
    weighs the poorly measured depth correctly. Throws ValueError for bad input
    (mismatched counts, non-finite values, disparity <= 0, collinear model).

    Parameters
    ----------
    model_points_o : array_like, shape (n, 3)
        Object frame, metres, n >= 3, not collinear.
    left, right : array_like, shape (n, 2)
        Pixels in the left and right images (disparity u_l - u_r > 0).
    rig : StereoRig
    refine : bool, default False
    max_iterations : int, default 20
    tolerance : float, default 1e-8
        Of the refinement.

    Returns
    -------
    StereoPoseEstimate
    """

def target_line_task_feature(
    i: typing.SupportsIndex, j: typing.SupportsIndex, interaction: str = "current"
) -> TaskFeature:
    """
    The image line (rho, theta) through target points i and j (LineFeatures), from the measured
    pixels and depths (the points with a rig).

    Parameters
    ----------
    i, j : int
        Indices of the two target points (rows of the measured pixels), different, >= 0.
    interaction : {'current', 'desired', 'mean'}, default 'current'

    Returns
    -------
    TaskFeature
    """

def target_moment_matrix(points_o: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    """
    M = sum_i [b_i]x^2, eq. (19), with b_i = points_o_i - centroid (the model relative to its
    centroid, object frame, metres). Needs >= 3 points; invertible unless they are collinear.

    Parameters
    ----------
    points_o : array_like, shape (n, 3)
        Model points in the object frame, metres, n >= 3.
    """

def thetau(R: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    """
    The rotation vector u theta of a rotation matrix, theta in [0, pi]. Accurate near theta = 0
    (series) and near theta = pi (axis from the symmetric part of R, sign from its
    antisymmetric part). At theta = pi exactly, u and -u describe the same rotation; one is
    returned. Throws ValueError if R is not a rotation (see require_rotation).

    Parameters
    ----------
    R : array_like, shape (3, 3)
        A rotation matrix (orthonormal, det = +1, within 1e-6).

    Returns
    -------
    numpy.ndarray, shape (3,)
        u * theta, radians.

    Raises
    ------
    ValueError
        If R is not a rotation matrix or contains NaN/inf.
    """

def transform_circles(
    aTo: numpy.typing.ArrayLike, circles_o: numpy.typing.ArrayLike
) -> numpy.typing.NDArray[numpy.float64]:
    """
    Circles (n, 7) moved to frame a (centre by aTo, normal by its rotation).

    Parameters
    ----------
    aTo : array_like, shape (4, 4)
        Pose of frame o in frame a (metres).
    circles_o : array_like, shape (n, 7)
        Circles in frame o: centre (X, Y, Z), unit normal (nx, ny, nz), radius r, metres.
    """

def transform_lines(
    aTo: numpy.typing.ArrayLike, lines_o: numpy.typing.ArrayLike
) -> numpy.typing.NDArray[numpy.float64]:
    """
    Lines `lines_o` (n, 6) moved to frame a: both points by aTo.

    Parameters
    ----------
    aTo : array_like, shape (4, 4)
        Pose of frame o in frame a (metres).
    lines_o : array_like, shape (n, 6)
        Lines in frame o, each by two points (X1, Y1, Z1, X2, Y2, Z2), metres.
    """

def transform_points(
    aTo: numpy.typing.ArrayLike, points_o: numpy.typing.ArrayLike
) -> numpy.typing.NDArray[numpy.float64]:
    """
    Points `points_o` (n, 3) in the object frame moved to frame a: p_a = aTo p_o.

    Parameters
    ----------
    aTo : array_like, shape (4, 4)
    points_o : array_like, shape (n, 3)
        Metres, in frame o.

    Returns
    -------
    numpy.ndarray, shape (n, 3)
    """

def twist_transform(aTb: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    """
    aVb = [[aRb, [a_t_b]x aRb], [0, aRb]]: maps the twist (v, omega) of a rigid body expressed in
    frame b to the same motion expressed in frame a, translation first. For an eye-in-hand camera,
    e_v = twist_transform(eTc) * c_v.

    Parameters
    ----------
    aTb : array_like, shape (4, 4)

    Returns
    -------
    numpy.ndarray, shape (6, 6)
    """

def vee(S: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    """
    The vector a of a skew-symmetric matrix [a]x, read from the antisymmetric part of `m`:
    vee(m) = (m32 - m23, m13 - m31, m21 - m12) / 2. Throws ValueError naming "S" if m
    has a NaN or inf anywhere (also on its diagonal, which the formula does not read).

    Parameters
    ----------
    S : array_like, shape (3, 3)

    Returns
    -------
    numpy.ndarray, shape (3,)
    """
