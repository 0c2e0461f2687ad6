"""OpenCV's fisheye (equidistant, Kannala-Brandt) model in Camera against cv2.fisheye, its
Jacobians against finite differences, its calibration files (OpenCV YAML and ROS camera_info
``equidistant``) and a servo run through it."""

import numpy as np
import pytest
import visualservo as vs

cv2 = pytest.importorskip(
    "cv2", reason="the fisheye reference is cv2.fisheye (pip install .[vision])"
)

# Held out: cameras drawn with a seed not used while writing the model.
HELD_OUT_SEED = 20261222


def held_out_fisheyes(count=12, skew=True):
    rng = np.random.default_rng(HELD_OUT_SEED)
    for _ in range(count):
        f = rng.uniform(180, 320)
        K = np.array(
            [
                [f * rng.uniform(0.98, 1.02), 0.0, rng.uniform(300, 340)],
                [0.0, f, rng.uniform(220, 260)],
                [0.0, 0.0, 1.0],
            ]
        )
        if skew:
            K[0, 1] = rng.uniform(-1.0, 1.0)
        k = np.array(
            [
                rng.uniform(-0.05, 0.05),
                rng.uniform(-0.01, 0.01),
                rng.uniform(-5e-3, 5e-3),
                rng.uniform(-1e-3, 1e-3),
            ]
        )
        yield K, k, rng


def wide_points(rng, n=60, max_angle_deg=80.0):
    """Points up to max_angle_deg off the optical axis, 0.5 to 3 m away."""
    angle = np.radians(rng.uniform(0.0, max_angle_deg, n))
    azimuth = rng.uniform(-np.pi, np.pi, n)
    distance = rng.uniform(0.5, 3.0, n)
    return np.column_stack(
        [
            distance * np.sin(angle) * np.cos(azimuth),
            distance * np.sin(angle) * np.sin(azimuth),
            distance * np.cos(angle),
        ]
    )


def test_project_agrees_with_cv2_fisheye_project_points():
    worst = 0.0
    for K, k, rng in held_out_fisheyes():
        camera = vs.Camera.from_opencv(K, k, (640, 480), model="fisheye")
        points = wide_points(rng)
        alpha = K[0, 1] / K[0, 0]
        reference = cv2.fisheye.projectPoints(
            points.reshape(-1, 1, 3), np.zeros(3), np.zeros(3), K, k, alpha=alpha
        )[0].reshape(-1, 2)
        worst = max(worst, np.abs(camera.project(points) - reference).max())
    assert worst < 1e-9


def test_project_jacobian_agrees_with_cv2_fisheye_and_finite_differences():
    # With rvec = 0 and the point at the origin of the object frame shifted by tvec, OpenCV's
    # Jacobian with respect to tvec (its columns 11:14, after f, c, k and rvec) is
    # d(u, v)/d(X, Y, Z) of the point.
    for K, k, rng in held_out_fisheyes(count=4):
        camera = vs.Camera.from_opencv(K, k, (640, 480), model="fisheye")
        for point in wide_points(rng, n=5):
            _, jacobian = cv2.fisheye.projectPoints(
                np.zeros((1, 1, 3)), np.zeros(3), point, K, k, alpha=K[0, 1] / K[0, 0]
            )
            ours = camera.project_jacobian(point[None])[0]
            np.testing.assert_allclose(ours, jacobian[:, 11:14], rtol=1e-9, atol=1e-9)
            h = 1e-6
            numeric = np.column_stack(
                [
                    (camera.project((point + h * e)[None]) - camera.project((point - h * e)[None]))[
                        0
                    ]
                    / (2 * h)
                    for e in np.eye(3)
                ]
            )
            np.testing.assert_allclose(ours, numeric, rtol=1e-6, atol=1e-5)


def test_normalize_agrees_with_cv2_fisheye_undistort_points():
    # cv2.fisheye.undistortPoints ignores the skew: cameras without it.
    criteria = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 100, 1e-15)
    worst = 0.0
    for K, k, rng in held_out_fisheyes(skew=False):
        camera = vs.Camera.from_opencv(K, k, (640, 480), model="fisheye")
        pixels = camera.project(wide_points(rng))
        reference = cv2.fisheye.undistortPoints(
            pixels.reshape(-1, 1, 2), K, k, criteria=criteria
        ).reshape(-1, 2)
        worst = max(worst, (np.abs(camera.normalize(pixels) - reference) * K[0, 0]).max())
        # undistort: the pinhole pixels K (x, y, 1) of the same rays.
        undistorted = cv2.fisheye.undistortPoints(
            pixels.reshape(-1, 1, 2), K, k, P=K, criteria=criteria
        ).reshape(-1, 2)
        np.testing.assert_allclose(camera.undistort(pixels), undistorted, rtol=1e-12, atol=1e-8)
    assert worst < 1e-9


def test_normalize_and_distortion_jacobians_match_finite_differences():
    for K, k, rng in held_out_fisheyes(count=3):
        camera = vs.Camera.from_opencv(K, k, (640, 480), model="fisheye")
        pixels = camera.project(wide_points(rng, n=6, max_angle_deg=75.0))
        N = camera.normalize_jacobian(pixels)
        xy = camera.normalize(pixels)
        D = camera.distortion_jacobian(xy)
        h = 1e-4
        for i in range(len(pixels)):
            numeric = np.column_stack(
                [
                    (
                        camera.normalize((pixels[i] + h * e)[None])
                        - camera.normalize((pixels[i] - h * e)[None])
                    )[0]
                    / (2 * h)
                    for e in np.eye(2)
                ]
            )
            np.testing.assert_allclose(N[i], numeric, rtol=1e-6, atol=1e-10)
            # The two Jacobians are inverse to each other up to K's upper 2 x 2.
            K2_inv = np.linalg.inv(K[:2, :2])
            np.testing.assert_allclose(N[i], np.linalg.solve(D[i], K2_inv), rtol=1e-9, atol=1e-14)


def test_points_at_or_beyond_ninety_degrees_are_refused_never_nan():
    camera = vs.Camera(250.0, 250.0, 320.0, 240.0, width=640, height=480, model="fisheye")
    for point in ([1.0, 0.0, 0.0], [0.3, 0.2, -1.0]):
        with pytest.raises(ValueError, match="points_c"):
            camera.project(np.array([point]))
        assert not camera.sees(np.array([point]))[0]
    # Just in front of Z = 0 the equidistant image radius is f * pi / 2, finite.
    uv = camera.project(np.array([[1.0, 0.0, 1e-310]]))
    np.testing.assert_allclose(uv, [[320.0 + 250.0 * np.pi / 2, 240.0]], rtol=1e-12)
    # A pixel whose ray would be beyond 90 deg: a clear error naming the argument.
    with pytest.raises(ValueError, match="pixels"):
        camera.normalize(np.array([[320.0 + 250.0 * 1.6, 240.0]]))
    assert camera.max_angle == pytest.approx(np.pi / 2)


def test_model_folding_inside_the_image_and_bad_coefficients_are_refused():
    with pytest.raises(ValueError, match="distortion.*monotonic"):
        vs.Camera(
            200.0,
            200.0,
            320.0,
            240.0,
            width=640,
            height=480,
            distortion=[-0.25, 0, 0, 0],
            model="fisheye",
        )
    with pytest.raises(ValueError, match="distortion"):
        vs.Camera(
            200.0, 200.0, 320.0, 240.0, width=640, height=480, distortion=[0.0] * 5, model="fisheye"
        )
    with pytest.raises(ValueError, match="distortion"):
        vs.Camera(
            200.0,
            200.0,
            320.0,
            240.0,
            width=640,
            height=480,
            distortion=[np.nan, 0, 0, 0],
            model="fisheye",
        )
    with pytest.raises(ValueError, match="model"):
        vs.Camera(200.0, 200.0, 320.0, 240.0, width=640, height=480, model="spherical")


def test_fisheye_camera_round_trips_through_opencv_and_ros_files(tmp_path):
    from visualservo.calibration import read_camera, write_camera

    K = np.array([[285.25, 0.0, 321.5], [0.0, 286.75, 238.25], [0.0, 0.0, 1.0]])
    camera = vs.Camera.from_opencv(
        K, [-0.013, 0.0021, -0.0034, 0.0007], (640, 480), model="fisheye"
    )
    for name, fmt in (("c.yaml", "opencv"), ("c.xml", "opencv"), ("ros.yaml", "ros")):
        back = read_camera(write_camera(camera, tmp_path / name, format=fmt))
        assert back.model == "fisheye"
        np.testing.assert_array_equal(back.K, camera.K)
        np.testing.assert_array_equal(back.distortion, camera.distortion)
    assert "distortion_model: equidistant" in (tmp_path / "ros.yaml").read_text()
    # A pinhole camera stays one (no distortion_model key is needed in OpenCV's files).
    pinhole = vs.Camera.from_opencv(K, [-0.2, 0.05, 0, 0, 0], (640, 480))
    assert read_camera(write_camera(pinhole, tmp_path / "p.yaml")).model == "pinhole"
    # A ROS equidistant file with 5 coefficients is refused, naming the path.
    text = (
        (tmp_path / "ros.yaml")
        .read_text()
        .replace(
            "data: [-0.013, 0.0021, -0.0034, 0.0007]",
            "data: [-0.013, 0.0021, -0.0034, 0.0007, 0.0]",
        )
        .replace("  cols: 4\n  data: [-0.013", "  cols: 5\n  data: [-0.013")
    )
    (tmp_path / "bad.yaml").write_text(text)
    with pytest.raises(ValueError, match="path.*equidistant"):
        read_camera(tmp_path / "bad.yaml")


def test_servo_through_a_fisheye_camera_runs_as_through_the_pinhole():
    # The controller undistorts with its model: the run is the pinhole camera's run, to rounding,
    # although the image shows the fisheye's pixels.
    target = vs.targets.tetrahedron(0.4)  # its points up to about 30 deg off axis
    fisheye = vs.Camera(
        285.0,
        286.5,
        321.0,
        238.5,
        width=640,
        height=480,
        distortion=[-0.013, 0.0021, -0.0034, 0.0007],
        model="fisheye",
    )
    cTo = vs.pose([0.02, -0.01, 0.55], [0.1, -0.15, 0.3])
    cdTo = vs.pose([-0.03, 0.02, 0.45], [-0.05, 0.1, -0.1])
    runs = {}
    for name, camera in (("fisheye", fisheye), ("pinhole", fisheye.pinhole())):
        runs[name] = vs.simulate("ibvs", target, cTo, cdTo, camera=camera)
    assert runs["fisheye"].status == "converged"
    assert runs["pinhole"].status == "converged"
    np.testing.assert_allclose(runs["fisheye"].velocity, runs["pinhole"].velocity, atol=1e-9)
    shift = np.abs(np.asarray(runs["fisheye"].pixels)[0] - np.asarray(runs["pinhole"].pixels)[0])
    assert shift.max() > 3.0  # the lens moves the points by pixels
