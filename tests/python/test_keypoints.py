"""Keypoints in the loop (visualservo.perception): detection and matching against the rendered
ground truth of the textured plane, KLT tracking, RANSAC, robust weights, the robust law with
gross outliers, and the closed loop on keypoints."""

import math

import numpy as np
import pytest
import visualservo as vs
from visualservo import perception as P
from visualservo.perception._keypoint_loop import reference_points_on_plane

CAMERA = P.keypoint_camera()
PLANE = P.keypoint_plane()
CDTO = P.keypoint_desired_pose()


def _view(translation, rotation):
    """cTo of a camera displaced from the desired one (in the desired camera frame)."""
    return vs.compose(vs.inverse(vs.pose(translation, rotation)), CDTO)


def _plane_homography(cTo):
    """Pixels of the plane z = 0 from its (x, y) coordinates: K [r1 r2 t]."""
    return np.asarray(CAMERA.K) @ cTo[:3, [0, 1, 3]]


def _true_homography(cTo, cdTo):
    """The true homography current pixels -> desired pixels of the plane."""
    H = _plane_homography(cdTo) @ np.linalg.inv(_plane_homography(cTo))
    return H / H[2, 2]


def _apply(H, pixels):
    q = np.column_stack([pixels, np.ones(len(pixels))]) @ H.T
    return q[:, :2] / q[:, 2:]


def _truth(matcher, cTo):
    """True pixels at cTo of the plane points the reference keypoints see."""
    points_o, _ = reference_points_on_plane(CAMERA, CDTO, matcher.reference_pixels)
    return np.asarray(vs.Camera.project(CAMERA, points_o @ cTo[:3, :3].T + cTo[:3, 3]))


def _overlap(cTo, cdTo):
    """Fraction of the desired image's pixels that the camera at cTo also sees (the plane's)."""
    u, v = np.meshgrid(np.arange(0, CAMERA.width, 4.0), np.arange(0, CAMERA.height, 4.0))
    pixels = np.column_stack([u.ravel(), v.ravel()])
    q = _apply(_true_homography(cdTo, cTo), pixels)
    return float(np.mean(np.asarray(CAMERA.in_view(q)).ravel()))


@pytest.fixture(scope="module")
def desired_image():
    return PLANE.render(CAMERA, CDTO)


@pytest.mark.parametrize("detector", ["orb", "sift"])
def test_matches_and_homography_against_the_rendered_truth(detector, desired_image):
    matcher = P.KeypointMatcher(detector)
    n = matcher.set_reference(desired_image)
    assert n >= 100
    cTo = _view([0.06, -0.03, 0.05], [0.05, -0.04, 0.15])
    match = matcher.match(PLANE.render(CAMERA, cTo))
    assert match.inlier_count >= 50
    truth = _truth(matcher, cTo)[match.ids]
    d = np.linalg.norm(match.pixels - truth, axis=1)
    inl = match.inliers
    # The inliers are the true matches: within a few pixels of the true projections.
    assert np.median(d[inl]) < 1.0
    assert np.max(d[inl]) < 4.0
    # The outliers RANSAC flags are mostly wrong matches.
    if (~inl).sum() >= 5:
        assert np.median(d[~inl]) > 4.0
    # The homography transfers the image like the true one: within a pixel in the median, 2 px
    # everywhere the matches span (keypoints are located to about a pixel; beyond their hull
    # the error grows as the extrapolation's).
    import cv2

    u, v = np.meshgrid(np.linspace(0, CAMERA.width, 17), np.linspace(0, CAMERA.height, 13))
    grid = np.column_stack([u.ravel(), v.ravel()])
    hull = cv2.convexHull(match.pixels[inl].astype(np.float32))
    inside = np.array(
        [cv2.pointPolygonTest(hull, (float(a), float(b)), False) >= 0 for a, b in grid]
    )
    assert inside.mean() > 0.25
    H_true = _true_homography(cTo, CDTO)
    transfer = np.linalg.norm(_apply(match.homography, grid) - _apply(H_true, grid), axis=1)
    assert np.median(transfer[inside]) < 1.0 and np.max(transfer[inside]) < 2.0


def test_akaze_is_there_or_names_the_package():
    import cv2

    if hasattr(cv2, "AKAZE_create"):
        assert P.KeypointMatcher("akaze").detector == "akaze"
    else:
        with pytest.raises(RuntimeError, match="opencv-contrib-python-headless"):
            P.KeypointMatcher("akaze")


def test_fundamental_ransac_rejects_mismatches_of_a_non_planar_scene():
    rng = np.random.default_rng(3)
    points = rng.uniform([-0.3, -0.2, 0.8], [0.3, 0.2, 1.6], size=(120, 3))  # not planar
    cam = vs.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)
    T = vs.pose([0.1, 0.02, 0.05], [0.02, -0.1, 0.03])  # second camera c2Tc1
    p1 = np.asarray(cam.project(points))
    p2 = np.asarray(cam.project(points @ T[:3, :3].T + T[:3, 3]))
    p1 = p1 + rng.normal(0.0, 0.3, p1.shape)
    bad = rng.choice(120, 24, replace=False)  # 20 % mismatches
    p2[bad] = rng.uniform([0, 0], [640, 480], size=(24, 2))
    inliers, H = P.fit_model(p1, p2, "fundamental", 1.5)
    assert H is None
    truth = np.ones(120, bool)
    truth[bad] = False
    assert np.sum(inliers & truth) >= 0.9 * truth.sum()
    assert np.sum(inliers & ~truth) <= 2


def test_klt_tracks_to_the_true_motion(desired_image):
    matcher = P.KeypointMatcher()
    matcher.set_reference(desired_image)
    cTo = _view([0.01, 0.005, -0.01], [0.0, 0.01, 0.02])
    image = PLANE.render(CAMERA, cTo)
    tracked, ok = P.KltTracker().track(desired_image, image, matcher.reference_pixels)
    assert ok.mean() > 0.9
    truth = _truth(matcher, cTo)
    d = np.linalg.norm(tracked[ok] - truth[ok], axis=1)
    assert np.median(d) < 0.2 and np.percentile(d, 95) < 0.5
    # Without the backward check: the same forward tracks, more points kept.
    fast, ok_fast = P.KltTracker(forward_backward=None).track(
        desired_image, image, matcher.reference_pixels
    )
    assert np.all(ok_fast[ok])
    np.testing.assert_allclose(fast[ok], tracked[ok], atol=1e-9)


def test_tracker_follows_and_redetects_when_too_few_survive(desired_image):
    matcher = P.KeypointMatcher()
    matcher.set_reference(desired_image)
    tracker = P.KeypointTracker(matcher, redetect_below=20)
    a = tracker.update(PLANE.render(CAMERA, _view([0.02, 0.0, 0.0], [0, 0, 0])))
    assert tracker.last_redetected and a.inlier_count >= 20
    b = tracker.update(PLANE.render(CAMERA, _view([0.025, 0.0, 0.0], [0, 0, 0])))
    assert not tracker.last_redetected  # a small motion: KLT keeps the points
    assert set(b.ids) <= set(a.ids[a.inliers])
    # A jump of half an image: KLT loses the points, the tracker detects and matches anew.
    c = tracker.update(PLANE.render(CAMERA, _view([0.2, 0.1, 0.0], [0, 0, 0.3])))
    assert tracker.last_redetected and tracker.redetections == 2
    truth = _truth(matcher, _view([0.2, 0.1, 0.0], [0, 0, 0.3]))[c.ids[c.inliers]]
    assert np.median(np.linalg.norm(c.pixels[c.inliers] - truth, axis=1)) < 1.0


def test_weights_match_their_closed_forms():
    r = np.array([0.0, 0.5, -1.0, 2.0, -3.0, 10.0, 0.2])
    med = np.median(r)
    s = 1.482602218505602 * np.median(np.abs(r - med))
    assert P.mad_scale(r) == pytest.approx(s, rel=1e-12)
    u = (r - med) / s
    huber = np.where(np.abs(u) <= 1.345, 1.0, 1.345 / np.maximum(np.abs(u), 1.345))
    tukey = np.where(np.abs(u) < 4.6851, (1 - (u / 4.6851) ** 2) ** 2, 0.0)
    np.testing.assert_allclose(P.huber_weights(r), huber, rtol=1e-12)
    np.testing.assert_allclose(P.tukey_weights(r), tukey, rtol=1e-12)
    # The MAD of Gaussian samples estimates their standard deviation.
    g = np.random.default_rng(0).normal(3.0, 2.0, 20000)
    assert P.mad_scale(g) == pytest.approx(2.0, rel=0.03)
    assert P.mad_scale([1.0, 1.0, 1.0], min_scale=0.5) == 0.5
    w = P.point_weights(np.array([[0.1, 0.0], [0.0, 0.2], [-0.1, 0.1], [0.0, 0.0], [40.0, 1.0]]))
    assert w[4] == 0.0 and np.all(w[:4] > 0.9)


@pytest.mark.parametrize("bad", [[], [np.nan, 1.0], "x"])
def test_weights_refuse_bad_residuals(bad):
    with pytest.raises((ValueError, TypeError), match="residuals"):
        P.huber_weights(bad)


def _outlier_loop(robust, steps=300):
    """IBVS on 50 matched plane points of which 10 (20 %) are gross outliers: each always
    reports the pixel of another point of the plane (a wrong correspondence)."""
    rng = np.random.default_rng(7)
    points_o = np.column_stack([rng.uniform(-0.2, 0.2, (50, 2)), np.zeros(50)])
    cdTo = vs.pose([0.0, 0.0, 0.6], [0.0, 0.0, 0.0])
    cTo = _view_from(cdTo, [0.04, -0.03, 0.05], [0.05, 0.08, 0.2])
    wrong = np.arange(50)
    outliers = rng.choice(50, 10, replace=False)
    wrong[outliers] = np.roll(outliers, 1)  # each outlier reports another outlier's point
    cam = vs.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)
    desired = np.asarray(cam.project(points_o @ cdTo[:3, :3].T + cdTo[:3, 3]))
    desired_depths = (points_o @ cdTo[:3, :3].T + cdTo[:3, 3])[:, 2]
    law = vs.ControlLaw(1.0)
    ids = np.arange(50)
    for _ in range(steps):
        current = np.asarray(cam.project(points_o @ cTo[:3, :3].T + cTo[:3, 3]))[wrong]
        match = P.KeypointMatch(ids, current, desired, np.ones(50, bool), None)
        step = P.matched_ibvs_step(match, cam, desired_depths, law, robust=robust)
        cTo = vs.compose(vs.inverse(vs.exp_twist(step.twist, 0.1)), cTo)
    dTc = cdTo @ vs.inverse(cTo)
    return np.linalg.norm(dTc[:3, 3]), np.linalg.norm(vs.thetau(dTc[:3, :3])), step, outliers


def _view_from(cdTo, translation, rotation):
    return vs.compose(vs.inverse(vs.pose(translation, rotation)), cdTo)


def test_robust_law_converges_with_20_percent_gross_outliers_where_the_plain_one_does_not():
    t_plain, r_plain, _, _ = _outlier_loop(None)
    assert t_plain > 0.01 or r_plain > math.radians(1.0)  # a wrong least-squares pose
    for method in ("tukey", "huber"):
        t, r, step, outliers = _outlier_loop(method)
        assert t < 1e-3 and r < math.radians(0.1), (method, t, r)
        if method == "tukey":
            assert np.all(step.weights[outliers] == 0.0)


def test_depths_from_the_homography_are_the_true_depths(desired_image):
    matcher = P.KeypointMatcher()
    matcher.set_reference(desired_image)
    cTo = _view([0.05, 0.02, -0.08], [0.03, 0.06, 0.1])
    points_o, zd = reference_points_on_plane(CAMERA, CDTO, matcher.reference_pixels)
    pixels = _truth(matcher, cTo)
    z = P.depths_from_homography(CAMERA, pixels, _true_homography(cTo, CDTO), zd)
    np.testing.assert_allclose(z, (points_o @ cTo[:3, :3].T + cTo[:3, 3])[:, 2], rtol=1e-9)


@pytest.mark.parametrize(
    "translation, rotation", [([0.32, 0.0, 0.0], [0.0, 0.0, 0.05]), ([0.2, 0.12, 0.0], [0, 0, 0.1])]
)
def test_closed_loop_converges_from_half_overlap(translation, rotation):
    cTo = _view(translation, rotation)
    assert 0.4 <= _overlap(cTo, CDTO) <= 0.6
    r = vs.simulate("ibvs", PLANE, cTo, CDTO, sensing="keypoints", camera=CAMERA)
    assert r.status == "converged", r
    assert r.final_translation_error < 5e-3 and r.final_rotation_error < math.radians(0.5)
    assert r.inliers[0] >= 8
    assert r.max_match_error_px < 4.0  # every inlier, over the run, near its true projection
    assert np.all(np.isfinite(r.velocity)) and np.all(np.isfinite(r.cTo))


def test_tracking_is_lost_without_overlap():
    gone = _view([0.9, 0.0, 0.0], [0.0, 0.0, 0.0])
    assert _overlap(gone, CDTO) == 0.0
    lost = P.simulate_keypoints(gone, CDTO, camera=CAMERA, plane=PLANE)
    assert lost.status == "tracking_lost" and lost.iterations == 0


def test_closed_loop_with_desired_depths_and_robust_weights():
    cTo = _view([0.1, -0.05, 0.05], [0.05, -0.05, 0.1])
    r = P.simulate_keypoints(cTo, CDTO, depth="desired", robust="huber", camera=CAMERA)
    assert r.status == "converged", r
    assert r.final_translation_error < 5e-3


def test_bad_inputs_are_refused_by_name(desired_image):
    with pytest.raises(ValueError, match="detector"):
        P.KeypointMatcher("surf")
    with pytest.raises(ValueError, match="model"):
        P.KeypointMatcher(model="affine")
    m = P.KeypointMatcher()
    with pytest.raises(ValueError, match="image"):
        m.match(desired_image)  # no reference yet
    with pytest.raises(ValueError, match="image"):
        m.set_reference(np.full((240, 320), np.nan))
    with pytest.raises(ValueError, match="image"):
        m.set_reference(np.zeros((240, 320)))  # no keypoints in a blank image
    m.set_reference(desired_image)
    with pytest.raises(ValueError, match="image"):
        m.match(np.zeros((100, 100), np.uint8))
    with pytest.raises(TypeError, match="image"):
        m.match([[0, 1]])
    with pytest.raises(ValueError, match="sensing"):
        vs.simulate("ibvs", PLANE, CDTO, CDTO, sensing="laser")
    with pytest.raises(ValueError, match="scheme"):
        vs.simulate("pbvs", PLANE, CDTO, CDTO, sensing="keypoints")
    with pytest.raises(TypeError, match="target"):
        vs.simulate("ibvs", vs.targets.square(0.1), CDTO, CDTO, sensing="keypoints")
    few = P.KeypointMatch([0, 1], [[1.0, 2.0], [3.0, 4.0]], [[1.0, 2.0], [3.0, 4.0]], [1, 1], None)
    with pytest.raises(ValueError, match="match"):
        P.matched_ibvs_step(few, CAMERA, [0.6, 0.6], vs.ControlLaw(0.5))
    with pytest.raises(ValueError, match="depth"):
        P.simulate_keypoints(CDTO, CDTO, depth="lidar")
    lens = vs.Camera(300.0, 300.0, 159.5, 119.5, width=320, height=240, distortion=[0.1, 0, 0, 0])
    with pytest.raises(ValueError, match="camera"):
        P.simulate_keypoints(CDTO, CDTO, camera=lens)
    with pytest.raises(TypeError, match="camera"):
        P.matched_ibvs_step(few, "camera", [0.6, 0.6], vs.ControlLaw(0.5))
    with pytest.raises(ValueError, match="current"):
        P.KltTracker().track(desired_image, desired_image[:100], [[10.0, 10.0]])
    assert "KeypointMatch(count=2" in repr(few)


def test_public_docstrings_render_and_classes_have_a_repr():
    docutils_core = pytest.importorskip("docutils.core")
    docscrape = pytest.importorskip("numpydoc.docscrape_sphinx")
    import inspect
    import io

    import docutils
    from docutils.parsers.rst import roles

    for role in ("obj", "class", "func", "meth", "attr", "ref", "math"):
        roles.register_generic_role(role, docutils.nodes.literal)
    docs = [("perception", P.__doc__)]
    for name in P.__all__:
        obj = getattr(P, name)
        if inspect.isclass(obj) or callable(obj):
            docs.append((name, obj.__doc__))
            if inspect.isclass(obj) and not issubclass(obj, Warning):
                assert "__repr__" in vars(obj), name
    failures = []
    for name, doc in docs:
        if not doc:
            failures.append(f"{name}: no docstring")
            continue
        rst = str(docscrape.SphinxDocString(inspect.cleandoc(doc)))
        warnings = io.StringIO()
        docutils_core.publish_doctree(
            rst,
            settings_overrides={"warning_stream": warnings, "report_level": 2, "halt_level": 5},
        )
        if warnings.getvalue():
            failures.append(f"{name}: {warnings.getvalue().strip()}")
    assert not failures, "\n".join(failures)


def test_the_defaults_work_on_the_photometric_plane_and_sift_on_the_photographs():
    from visualservo import photometric

    cam, plane, cdTo = photometric.camera(), photometric.plane(), photometric.desired_pose()
    cTo = photometric.displaced(cdTo, [0.03, 0.02, 0.0], [0.0, 0.0, 0.05])
    r = P.simulate_keypoints(cTo, cdTo, camera=cam, plane=plane)  # smooth noise texture
    assert r.status == "converged", r
    assert r.final_translation_error < 5e-3 and r.final_rotation_error < math.radians(0.5)
    s = P.simulate_keypoints(
        _view([0.2, 0.12, 0.0], [0, 0, 0.1]), CDTO, camera=CAMERA, detector="sift"
    )
    assert s.status == "converged", s
    assert s.final_translation_error < 5e-3


def test_a_step_of_the_loop_is_a_servo_update_on_the_same_matches():
    # The loop's first twist against a Servo built here on the same reference points and fed
    # the same frame's inliers (pixels, ids, depths from the homography of their pixels).
    import cv2

    cTo = _view([0.1, -0.05, 0.05], [0.05, -0.05, 0.1])
    r = P.simulate_keypoints(cTo, CDTO, camera=CAMERA, plane=PLANE, gain=0.7, robust="tukey")
    matcher = P.KeypointMatcher("orb", 500)
    desired = PLANE.render(CAMERA, CDTO)
    matcher.set_reference(desired)
    live = P.KeypointTracker(matcher, P.KltTracker(), 40, reference_image=desired)
    live = live.update(PLANE.render(CAMERA, cTo)).inlier_matches()
    assert live.count == r.inliers[0]
    points_o, depths_d = reference_points_on_plane(CAMERA, CDTO, matcher.reference_pixels)
    servo = vs.Servo("ibvs", camera=CAMERA, target=points_o, gain=0.7, robust="tukey")
    servo.set_desired_pose(CDTO)
    H, _ = cv2.findHomography(live.pixels, live.desired_pixels, 0)
    z = P.depths_from_homography(CAMERA, live.pixels, H, depths_d[live.ids])
    out = servo.update(pixels=live.pixels, depths=z, ids=live.ids)
    assert out.status == "ok" and out.matched_points == live.count
    np.testing.assert_allclose(r.velocity[0], out.twist, rtol=1e-12, atol=1e-15)
