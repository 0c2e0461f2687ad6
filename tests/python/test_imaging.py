"""Rendering, dot tracking and marker detection against ground truth computed independently:
dot image centroids by quadrature over the disc through camera.project, marker corners by
camera.project of the model corners (visualservo.imaging)."""

import numpy as np
import pytest
import visualservo as vs
from visualservo import imaging as im

CAMERA = vs.Camera(500.0, 500.0, 160.0, 120.0, width=320, height=240)
LENS = vs.Camera(
    500.0, 505.0, 161.5, 118.5, width=320, height=240, distortion=[-0.3, 0.12, 1e-3, -1e-3, -0.02]
)
# An irregular, non-coplanar 4-dot model (no symmetry: POSIT matching is unambiguous).
MODEL = np.array([[-0.04, -0.03, 0.0], [0.05, -0.03, 0.0], [-0.02, 0.04, 0.0], [0.03, 0.03, -0.03]])
POSES = [
    vs.pose([0.0, 0.0, 0.5], [0.0, 0.0, 0.0]),
    vs.pose([0.01, -0.01, 0.45], [0.3, -0.4, 0.2]),
    vs.pose([-0.02, 0.01, 0.55], [-0.5, 0.2, 1.2]),
]


def disc_image_centroids(camera, cTo, target, n=160):
    """Area centroid of each dot's image by quadrature over the disc (polar midpoint rule):
    u(p) = camera.project(p), weighted by the area Jacobian |det du/d(plane)| (central
    differences of camera.project). Independent of the renderer's conic."""
    out = []
    R = cTo[:3, :3]
    for centre, normal in zip(target.points, target.normals):
        n_c = R @ normal
        a = np.cross(n_c, [1.0, 0.0, 0.0] if abs(n_c[0]) < 0.9 else [0.0, 1.0, 0.0])
        a /= np.linalg.norm(a)
        b = np.cross(n_c, a)
        c = vs.transform_points(cTo, centre[None])[0]
        r = (np.arange(n) + 0.5) / n * target.radius
        t = (np.arange(2 * n) + 0.5) / (2 * n) * 2 * np.pi
        rr, tt = np.meshgrid(r, t)
        p, q = (rr * np.cos(tt)).ravel(), (rr * np.sin(tt)).ravel()
        h = 1e-7

        def image(dp, dq, c=c, a=a, b=b, p=p, q=q):
            pts = c + np.outer(p + dp, a) + np.outer(q + dq, b)
            return camera.project(pts)

        u = image(0, 0)
        du_dp = (image(h, 0) - image(-h, 0)) / (2 * h)
        du_dq = (image(0, h) - image(0, -h)) / (2 * h)
        jac = np.abs(du_dp[:, 0] * du_dq[:, 1] - du_dp[:, 1] * du_dq[:, 0])
        w = jac * rr.ravel()  # polar area element r dr dtheta
        out.append((u * w[:, None]).sum(axis=0) / w.sum())
    return np.array(out)


@pytest.mark.parametrize("camera", [CAMERA, LENS], ids=["pinhole", "distorted"])
def test_dot_centroids_within_a_tenth_of_a_pixel_of_the_true_image_centroid(camera):
    target = im.DotTarget(MODEL, 0.008)
    renderer = im.Renderer(camera)
    worst = 0.0
    for cTo in POSES:
        truth = disc_image_centroids(camera, cTo, target)
        # The renderer's own ground truth agrees with the independent quadrature.
        assert np.abs(im.dot_outline_centroids(camera, cTo, target) - truth).max() < 1e-3
        tracker = im.DotTracker(camera, MODEL, prior_cTo=cTo)
        found = tracker.track(renderer.render(cTo, target))
        assert found.valid and found.state == "tracking"
        worst = max(worst, np.abs(found.pixels - truth).max())
    assert worst < 0.1


def test_outline_centroids_refuse_a_dot_not_entirely_in_front():
    # The image of a disc crossing the camera plane is not a closed outline: no centroid (and
    # no NaN row): a ValueError naming the pose and the dot.
    target = im.DotTarget(np.array([[0.0, 0.0, 0.5], [0.0, 0.0, -0.5]]), 0.01)
    with pytest.raises(ValueError, match=r"cTo: dot 1 is not entirely in front"):
        im.dot_outline_centroids(CAMERA, np.eye(4), target)
    # A disc seen edge-on whose centre is 5 mm in front of the camera: it reaches z = -5 mm.
    near = im.DotTarget(
        np.array([[0.0, 0.0, 0.5], [0.0, 0.0, 0.005]]), 0.01, normals=[[0, 0, -1], [1, 0, 0]]
    )
    with pytest.raises(ValueError, match=r"cTo: dot 1 "):
        im.dot_outline_centroids(CAMERA, np.eye(4), near)
    assert np.isfinite(
        im.dot_outline_centroids(CAMERA, np.eye(4), im.DotTarget(near.points[:1], 0.01))
    ).all()


def test_sphere_dots_are_centred_on_their_outline():
    # The image of a sphere is the ellipse of its tangent cone; its centroid is not the
    # projection of the centre either (off-axis spheres look stretched outwards).
    target = im.DotTarget(MODEL, 0.008, shape="sphere")
    for cTo in POSES:
        image = im.render(CAMERA, cTo, target)
        found = im.DotTracker(CAMERA, MODEL, prior_cTo=cTo).track(image)
        truth = im.dot_outline_centroids(CAMERA, cTo, target)
        assert found.valid
        assert np.abs(found.pixels - truth).max() < 0.1
        # Outline centroid by sampling the cone test m.c >= |m| sqrt(|c|^2 - R^2) on a fine grid.
        c = vs.transform_points(cTo, MODEL)
        for i in range(len(MODEL)):
            u0, v0 = np.round(truth[i]).astype(int)
            g = np.arange(-12, 12, 0.05)
            U, V = np.meshgrid(u0 + g, v0 + g)
            m = np.stack([(U - 160.0) / 500.0, (V - 120.0) / 500.0, np.ones_like(U)], axis=-1)
            inside = m @ c[i] >= np.linalg.norm(m, axis=-1) * np.sqrt(c[i] @ c[i] - 0.008**2)
            assert np.hypot(U[inside].mean() - truth[i, 0], V[inside].mean() - truth[i, 1]) < 0.02


def test_the_disc_centroid_bias_is_measured_against_camera_project():
    # A tilted disc: the nearer half looks larger, the centroid moves towards it.
    model = np.array(
        [[-0.05, -0.05, 0.0], [0.05, -0.05, 0.0], [0.05, 0.05, 0.0], [-0.05, 0.05, 0.0]]
    )
    target = im.DotTarget(model, 0.012)
    cTo = vs.pose([0.0, 0.0, 0.45], [0.0, np.radians(50.0), 0.0])
    truth = disc_image_centroids(CAMERA, cTo, target)
    projected = CAMERA.project(vs.transform_points(cTo, model))
    bias = np.linalg.norm(truth - projected, axis=1)
    assert bias.max() > 0.1  # larger than the tracker's accuracy: not a rounding effect
    found = im.DotTracker(CAMERA, model, initial_pixels=projected).track(
        im.render(CAMERA, cTo, target)
    )
    assert np.abs(found.pixels - truth).max() < 0.1  # the tracker measures the centroid
    assert np.abs(found.pixels - projected).max() > 0.1


def test_tracking_a_moving_target_and_the_loss_states():
    target = im.DotTarget(MODEL, 0.008)
    renderer = im.Renderer(CAMERA)
    start = POSES[1]
    # Unknown order at the first frame: POSIT over the 24 permutations finds it.
    tracker = im.DotTracker(CAMERA, MODEL)
    poses = [
        vs.compose(vs.exp_twist([0.03, 0.02, 0.02, 0.1, -0.1, 0.2], 0.04 * k), start)
        for k in range(12)
    ]
    for cTo in poses:
        found = tracker.track(renderer.render(cTo, target))
        assert found.state == "tracking"
        truth = im.dot_outline_centroids(CAMERA, cTo, target)
        assert np.abs(found.pixels - truth).max() < 0.1
    # A dot missing (drawn elsewhere than the model says: three dots only).
    three = im.DotTarget(MODEL[:3], 0.008)
    assert tracker.track(renderer.render(poses[-1], three)).state == "missing"
    lost = tracker.track(renderer.render(poses[-1], three))
    assert not lost.valid and lost.pixels is None and lost.areas is None  # absent, not NaN
    # Re-acquired near the last valid pixels.
    assert tracker.track(renderer.render(poses[-1], target)).state == "tracking"
    # Merged: two dots drawn on top of each other.
    merged = MODEL.copy()
    merged[1] = merged[0] + [0.008, 0.0, 0.0]  # overlapping by half
    assert tracker.track(renderer.render(poses[-1], im.DotTarget(merged, 0.008))).state == "merged"
    # Jumped: the whole target moved by 40 px between two frames.
    tracker.reset(initial_pixels=im.dot_outline_centroids(CAMERA, poses[-1], target))
    assert tracker.track(renderer.render(poses[-1], target)).valid
    far = vs.compose(vs.pose([0.04, 0.0, 0.0], [0, 0, 0]), poses[-1])
    assert tracker.track(renderer.render(far, target)).state == "jumped"
    # Nothing at all in the image.
    empty = np.full((240, 320), 235, np.uint8)
    tracker.reset()
    assert tracker.track(empty).state == "not_found"


@pytest.mark.parametrize(
    ("dictionary", "camera"),
    [("DICT_4X4_50", CAMERA), ("DICT_APRILTAG_36h11", CAMERA), ("DICT_5X5_100", LENS)],
)
def test_marker_corners_within_two_hundredths_of_a_pixel(dictionary, camera):
    marker = im.MarkerTarget(dictionary, 7, 0.08)
    detector = im.MarkerDetector(dictionary, 7, 0.08, camera)
    assert np.array_equal(detector.model_points, marker.model_points)
    renderer = im.Renderer(camera)
    worst = 0.0
    for cTo in POSES:
        found = detector.detect(renderer.render(cTo, marker))
        assert found.valid and found.state == "tracking"
        truth = camera.project(vs.transform_points(cTo, detector.model_points))
        worst = max(worst, np.abs(found.pixels - truth).max())
    assert worst < 0.02  # measured 0.010 (the 'edges' refinement; OpenCV's own: 0.26)
    # Another id of the same dictionary is not reported.
    other = im.MarkerDetector(dictionary, 8, 0.08, camera).detect(renderer.render(POSES[0], marker))
    assert other.state == "not_found" and not other.valid and other.pixels is None


@pytest.mark.parametrize("dictionary", ["DICT_4X4_50", "DICT_APRILTAG_36h11"])
def test_marker_corners_at_every_distance(dictionary):
    # The edge profile's half-width (0.45 of a bit, 1 to 4 px) varies with the marker's size in
    # the image; at every size the sides are located without bias (a sampling grid that
    # stopped short of the profile's end moved them outward by up to 0.25 px).
    marker = im.MarkerTarget(dictionary, 7, 0.08)
    detector = im.MarkerDetector(dictionary, 7, 0.08, CAMERA)
    renderer = im.Renderer(CAMERA)
    for z in (0.45, 0.55, 0.65, 0.8, 1.0):
        cTo = vs.pose([0.005, -0.003, z], [0.2, -0.1, 0.7])
        found = detector.detect(renderer.render(cTo, marker))
        truth = CAMERA.project(vs.transform_points(cTo, detector.model_points))
        assert found.valid and np.abs(found.pixels - truth).max() < 0.02, z  # measured 0.017


def test_markers_in_noisy_blurred_cluttered_bgr_frames():
    marker = im.MarkerTarget("DICT_4X4_50", 2, 0.08)
    detector = im.MarkerDetector("DICT_4X4_50", 2, 0.08, CAMERA)
    cTo = POSES[1]
    frame = im.render(
        CAMERA,
        cTo,
        marker,
        channels=3,
        blur=0.8,
        noise=3.0,
        gradient=(0.3, -0.2),
        clutter=8,
        seed=4,
    )
    assert frame.shape == (240, 320, 3) and frame.dtype == np.uint8
    found = detector.detect(frame)
    truth = CAMERA.project(vs.transform_points(cTo, detector.model_points))
    assert found.valid and np.abs(found.pixels - truth).max() < 0.3


def test_dots_in_noisy_blurred_cluttered_images():
    target = im.DotTarget(MODEL, 0.008)
    cTo = POSES[1]
    image = im.render(
        CAMERA, cTo, target, blur=0.7, noise=2.0, gradient=(0.2, 0.2), clutter=10, seed=1
    )
    found = im.DotTracker(CAMERA, MODEL, prior_cTo=cTo).track(image)
    truth = im.dot_outline_centroids(CAMERA, cTo, target)
    assert found.valid and np.abs(found.pixels - truth).max() < 0.3


def test_rendering_is_seeded_and_shaped():
    target = im.DotTarget(MODEL, 0.008)
    options = {"noise": 4.0, "clutter": 5, "blur": 0.5}
    a = im.render(CAMERA, POSES[1], target, seed=3, **options)
    b = im.render(CAMERA, POSES[1], target, seed=3, **options)
    c = im.render(CAMERA, POSES[1], target, seed=4, **options)
    assert np.array_equal(a, b) and not np.array_equal(a, c)
    assert a.shape == (240, 320) and a.dtype == np.uint8
    clean = im.render(CAMERA, POSES[1], target)
    assert clean.min() < 60 and clean.max() == 235  # dots drawn, background untouched
    # Several targets in one image: the dots and a marker.
    both = im.render(CAMERA, POSES[0], [target, im.MarkerTarget("DICT_4X4_50", 1, 0.02)])
    assert both.shape == (240, 320)


def test_stereo_images_match_the_rig():
    rig = vs.StereoRig(vs.Camera(300.0, 300.0, 100.0, 100.0, width=200, height=200), 0.118)
    target = im.DotTarget(MODEL, 0.008)
    cTo = vs.pose([0.0, 0.0, 0.6], [0.1, -0.2, 0.1])
    left, right = im.render_stereo(rig, cTo, target)
    lcam = vs.compose(vs.inverse(rig.cTl), cTo)
    rcam = vs.compose(vs.inverse(rig.cTr), cTo)
    pl, pr = rig.project(vs.transform_points(cTo, MODEL))
    found_l = im.DotTracker(rig.camera, MODEL, initial_pixels=pl).track(left)
    found_r = im.DotTracker(rig.camera, MODEL, initial_pixels=pr).track(right)
    assert np.abs(found_l.pixels - im.dot_outline_centroids(rig.camera, lcam, target)).max() < 0.1
    assert np.abs(found_r.pixels - im.dot_outline_centroids(rig.camera, rcam, target)).max() < 0.1


def test_bad_input():
    target = im.DotTarget(MODEL, 0.008)
    tracker = im.DotTracker(CAMERA, MODEL)
    detector = im.MarkerDetector("DICT_4X4_50", 0, 0.05, CAMERA)
    good = np.zeros((240, 320), np.uint8)
    for bad, match in [
        (good.astype(np.float64), "dtype"),
        (np.zeros((240, 320, 2), np.uint8), "shape"),
        (np.zeros((240,), np.uint8), "shape"),
        (np.zeros((0, 0), np.uint8), "empty"),
        (np.zeros((120, 160), np.uint8), "camera"),
    ]:
        with pytest.raises(ValueError, match="^image: .*" + match):
            tracker.track(bad)
        with pytest.raises(ValueError, match="^image: .*" + match):
            detector.detect(bad)
    with pytest.raises(TypeError, match="^image"):
        tracker.track([[0, 1]])
    with pytest.raises(ValueError, match="^dictionary: unknown 'DICT_9X9_1'"):
        im.MarkerDetector("DICT_9X9_1", 0, 0.05)
    with pytest.raises(ValueError, match="^dictionary"):
        im.MarkerTarget("nope", 0, 0.05)
    with pytest.raises(ValueError, match="^marker_id"):
        im.MarkerDetector("DICT_4X4_50", 50, 0.05)
    with pytest.raises(ValueError, match="^side"):
        im.MarkerTarget("DICT_4X4_50", 0, -1.0)
    with pytest.raises(ValueError, match="^radius"):
        im.DotTarget(MODEL, 0.0)
    with pytest.raises(ValueError, match="^shape"):
        im.DotTarget(MODEL, 0.01, shape="cube")
    with pytest.raises(ValueError, match="^points"):
        im.DotTarget(MODEL[:, :2], 0.01)
    with pytest.raises(ValueError, match="^cTo"):
        im.render(CAMERA, np.eye(3), target)
    with pytest.raises(ValueError, match="^channels"):
        im.render(CAMERA, POSES[0], target, channels=2)
    with pytest.raises(ValueError, match="^noise"):
        im.render(CAMERA, POSES[0], target, noise=-1.0)
    with pytest.raises(TypeError, match="^target"):
        im.render(CAMERA, POSES[0], "dots")
    with pytest.raises(TypeError, match="^camera"):
        im.Renderer("camera")
    with pytest.raises(ValueError, match="^initial_pixels"):
        im.DotTracker(CAMERA, MODEL, initial_pixels=np.zeros((3, 2)))
    with pytest.raises(ValueError, match="^polarity"):
        im.DotTracker(CAMERA, MODEL, polarity="grey")
    assert "DotTracker(points=4" in repr(tracker) and "MarkerDetector(" in repr(detector)
    assert "Renderer(" in repr(im.Renderer(CAMERA))
