"""Feature families: every interaction matrix against central finite differences of the
feature along random camera twists, values from measurements, and bad input."""

import numpy as np
import pytest
import visualservo as vs

CAMERA = vs.Camera(800.0, 780.0, 320.0, 240.0, 2.0, width=640, height=480)
NEAR = {"xy": 0.08, "z": (0.5, 0.9)}  # random_pose: 0.5-0.9 m ahead, 8 cm off axis
RIG = vs.StereoRig(vs.Camera(300.0, 450.0, 100.0, 100.0, width=200, height=200), 0.118)
H = 1e-5


def moved(cTo, xi, h):
    """The camera moved by exp(h xi): cTo' = exp_twist(xi, h)^-1 cTo."""
    return np.linalg.inv(vs.exp_twist(xi, h)) @ cTo


def assert_matches_fd(s_of, L, cTo, rng, trials=3):
    for _ in range(trials):
        xi = rng.uniform(-1, 1, size=6)
        fd = (s_of(moved(cTo, xi, H)) - s_of(moved(cTo, xi, -H))) / (2 * H)
        Lxi = L @ xi
        assert np.max(np.abs(fd - Lxi)) <= 1e-6 * (1 + np.max(np.abs(Lxi)))


def point_family(name):
    """(factory, update-from-cTo) for the point families, updates from real measurements."""
    model = vs.targets.square(0.11, center=True) if "stereo" in name else vs.targets.cube(0.1)

    def make():
        return {
            "image": lambda: vs.ImagePointFeatures(CAMERA),
            "depth": lambda: vs.PointsWithDepthFeatures(CAMERA),
            "3d": lambda: vs.Points3DFeatures(CAMERA),
            "stereo_points": lambda: vs.StereoImagePointFeatures(RIG),
            "stereo_disparity": lambda: vs.StereoDisparityFeatures(RIG),
        }[name]()

    def measure(f, cTo):
        p = vs.transform_points(cTo, model)
        if name.startswith("stereo"):
            left, right = RIG.project(p)
            f.update(left, right)
        else:
            f.update(CAMERA.project(p), p[:, 2])

    return model, make, measure


@pytest.mark.parametrize("name", ["image", "depth", "3d", "stereo_points", "stereo_disparity"])
def test_point_interaction_matrices_match_finite_differences(random_pose, name):
    rng = np.random.default_rng(1)
    model, make, measure = point_family(name)
    for _ in range(10):
        cTo = random_pose(rng, 1.2, **NEAR)
        f = make()
        f.set_desired_from_points(vs.transform_points(random_pose(rng, 1.2, **NEAR), model))
        measure(f, cTo)
        assert f.interaction_matrix.shape == (f.dimension, 6)

        def s_of(T, cTo=cTo):
            g = make()
            g.set_desired_from_points(vs.transform_points(cTo, model))
            measure(g, T)
            return g.value

        assert_matches_fd(s_of, f.interaction_matrix, cTo, rng)


@pytest.mark.parametrize(
    "cls", [vs.PoseFpFeatures, vs.PbvsCameraPoseFeatures, vs.PbvsObjectPoseFeatures]
)
def test_pose_interaction_matrices_match_finite_differences_and_inverses(random_pose, cls):
    rng = np.random.default_rng(2)
    for _ in range(10):
        cTo, dTo = random_pose(rng, 1.2, **NEAR), random_pose(rng, 1.2, **NEAR)
        f = cls(dTo)
        f.update(cTo)
        L = f.interaction_matrix
        np.testing.assert_allclose(L @ f.interaction_matrix_inverse, np.eye(6), atol=1e-12)

        def s_of(T, dTo=dTo):
            g = cls(dTo)
            g.update(T)
            return g.value

        assert_matches_fd(s_of, L, cTo, rng)


def test_pose_fp_feature_is_pose_of_object_in_fp(random_pose):
    rng = np.random.default_rng(3)
    cTo, dTo = random_pose(rng, 3.0, **NEAR), random_pose(rng, 3.0, **NEAR)
    f = vs.PoseFpFeatures(dTo)
    f.update(cTo)
    pTo = np.linalg.inv(dTo) @ cTo
    np.testing.assert_allclose(f.pTo, pTo, atol=1e-12)
    np.testing.assert_allclose(f.value[:3], pTo[:3, 3], atol=1e-12)
    np.testing.assert_allclose(vs.rotation(f.value[3:]), pTo[:3, :3], atol=1e-9)
    np.testing.assert_array_equal(f.desired, np.zeros(6))
    # Eq. (74) and its exact inverse, eq. (78); camera-frame L = L_s twist_transform(pTc).
    Ls, Lsi = f.interaction_matrix_fp, f.interaction_matrix_fp_inverse
    np.testing.assert_allclose(Ls @ Lsi, np.eye(6), atol=1e-12)
    np.testing.assert_allclose(Ls[:3, :3], -np.eye(3))
    np.testing.assert_allclose(Ls[3:, 3:], -vs.l_omega(f.value[3:]), atol=1e-14)
    np.testing.assert_allclose(
        f.interaction_matrix, Ls @ vs.twist_transform(np.linalg.inv(dTo)), atol=1e-12
    )


def test_image_points_value_and_interaction_choices():
    model = vs.targets.square(0.1)
    dTo = vs.pose([0, 0, 0.5], [0.1, 0, 0])
    cTo = vs.pose([0.05, 0, 0.7], [0, 0.3, 0.2])
    pd, pc = vs.transform_points(dTo, model), vs.transform_points(cTo, model)
    feats = {
        c: vs.ImagePointFeatures(CAMERA, interaction=c) for c in ("current", "desired", "mean")
    }
    for f in feats.values():
        f.set_desired_from_points(pd)
        f.update(CAMERA.project(pc), pc[:, 2])
    np.testing.assert_allclose(feats["current"].value, CAMERA.project(pc).ravel())
    np.testing.assert_allclose(
        feats["current"].error, (CAMERA.project(pc) - CAMERA.project(pd)).ravel(), atol=1e-9
    )
    pix_d = CAMERA.project(pd)
    Ld = np.vstack(
        [vs.pixel_point_interaction(CAMERA, u, v, z) for (u, v), z in zip(pix_d, pd[:, 2])]
    )
    np.testing.assert_allclose(feats["desired"].interaction_matrix, Ld, atol=1e-12)
    np.testing.assert_allclose(
        feats["mean"].interaction_matrix,
        0.5 * (feats["current"].interaction_matrix + Ld),
        atol=1e-12,
    )
    assert "interaction='mean'" in repr(feats["mean"])


def test_linear_features_values():
    pc = vs.transform_points(vs.pose([0.03, -0.02, 0.7], [0.1, 0.2, 0.3]), vs.targets.cube(0.1))
    f = vs.PointsWithDepthFeatures(CAMERA)
    f.set_desired_from_points(pc)
    f.update(CAMERA.project(pc), pc[:, 2])
    np.testing.assert_allclose(f.value.reshape(-1, 3), pc @ CAMERA.K.T, rtol=1e-12)
    np.testing.assert_allclose(f.points, pc, atol=1e-12)
    d = vs.StereoDisparityFeatures(RIG)
    left, right = RIG.project(pc)
    d.set_desired(left, right)
    d.update(left, right)
    np.testing.assert_allclose(d.value.reshape(-1, 3), pc @ RIG.disparity_matrix.T, atol=1e-12)
    np.testing.assert_allclose(
        d.value.reshape(-1, 3), RIG.disparity_features(left, right), atol=1e-12
    )
    s = vs.StereoImagePointFeatures(RIG)
    s.set_desired(left, right)
    s.update(left, right)
    np.testing.assert_allclose(s.value.reshape(-1, 4), np.hstack([left, right]))


def test_bad_input_raises_value_error():
    pd = vs.transform_points(vs.pose([0, 0, 0.5], [0, 0, 0]), vs.targets.square(0.1))
    pix = CAMERA.project(pd)
    f = vs.ImagePointFeatures(CAMERA)
    with pytest.raises(ValueError, match="set_desired"):
        f.update(pix, pd[:, 2])
    with pytest.raises(ValueError, match="at least 3"):
        f.set_desired(pix[:2], pd[:2, 2])
    f.set_desired(pix, pd[:, 2])
    with pytest.raises(ValueError, match="depths"):
        f.update(pix, pd[:3, 2])
    with pytest.raises(ValueError, match="pixels"):
        f.update(pix[:3], pd[:3, 2])
    with pytest.raises(ValueError, match="depth"):
        f.update(pix, np.array([0.5, -0.5, 0.5, 0.5]))
    with pytest.raises(ValueError, match="NaN"):
        f.update(np.where(np.arange(8).reshape(4, 2) == 3, np.nan, pix), pd[:, 2])
    with pytest.raises(ValueError, match="shape"):
        f.update(pix.ravel(), pd[:, 2])
    with pytest.raises(ValueError, match="behind"):
        f.update_from_points(pd * np.array([1, 1, -1]))
    with pytest.raises(ValueError, match="interaction"):
        vs.ImagePointFeatures(CAMERA, interaction="median")
    st = vs.StereoDisparityFeatures(RIG)
    left, right = RIG.project(pd)
    st.set_desired(left, right)
    with pytest.raises(ValueError, match="disparity"):
        st.update(right, left)
    with pytest.raises(ValueError, match="right"):
        st.update(left, right[:3])
    p = vs.PoseFpFeatures(np.eye(4))
    with pytest.raises(ValueError, match="cTo"):
        p.update(np.full((4, 4), np.nan))
    with pytest.raises(ValueError, match="cTo"):
        p.update(np.eye(3))


# The families measured from pixels and depths, with ground-truth forms from 3D points.
PIXEL_DEPTH_FAMILIES = [
    vs.ImagePointFeatures,
    vs.PolarPointFeatures,
    vs.PartitionedIbvsFeatures,
    vs.PointMomentFeatures,
]


@pytest.mark.parametrize("family", PIXEL_DEPTH_FAMILIES)
def test_ground_truth_forms_are_of_undistorted_pixels(family):
    # The features are of undistorted pixels (what a Servo passes them): with a distorted
    # camera, set_desired_from_points / update_from_points give the features of the same camera
    # without distortion, and camera is its pinhole part.
    distortion = np.zeros(5)
    distortion[0] = -0.3
    distorted = vs.Camera(800.0, 780.0, 320.0, 240.0, width=640, height=480, distortion=distortion)
    pinhole = vs.Camera(800.0, 780.0, 320.0, 240.0, width=640, height=480)
    pd = vs.transform_points(vs.pose([0.05, 0.02, 0.6], [0.1, -0.2, 0.3]), vs.targets.cube(0.1))
    pc = vs.transform_points(vs.pose([0.06, 0.0, 0.7], [0.0, 0.2, 0.5]), vs.targets.cube(0.1))
    a, b = family(distorted), family(pinhole)
    for f in (a, b):
        f.set_desired_from_points(pd)
        f.update_from_points(pc)
    assert np.array_equal(a.desired, b.desired) and np.array_equal(a.value, b.value)
    assert np.array_equal(a.interaction_matrix, b.interaction_matrix)
    assert not np.any(a.camera.distortion)


@pytest.mark.parametrize("family", PIXEL_DEPTH_FAMILIES)
def test_ground_truth_forms_name_their_argument(family):
    # set_desired_from_points / update_from_points of the pixel-and-depth families (one shared
    # helper, feature_base.hpp): a point so close to Z = 0 that its pixel overflows is named
    # points_d, not the projection's points_c; finite pixels whose features overflow or
    # degenerate keep update's error type (DegenerateFeature: in a Servo run a status) under the
    # name points_c.
    pd = vs.transform_points(vs.pose([0.01, 0.02, 0.6], [0.1, -0.2, 0.3]), vs.targets.cube(0.1))
    near_plane = pd.copy()
    near_plane[0] = [1.0, 1.0, 1e-310]
    with pytest.raises(ValueError, match=r"^points_d: a pixel overflows"):
        family(CAMERA).set_desired_from_points(near_plane)
    f = family(CAMERA)
    f.set_desired_from_points(pd)
    with pytest.raises(vs.DegenerateFeature, match=r"^points_c: pixels"):
        f.update_from_points(pd * np.array([1e200, 1e200, 1.0]))
