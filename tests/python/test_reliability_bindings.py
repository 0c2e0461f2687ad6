"""Bound arguments at their limits: integers too large for their C++ type, distortion
coefficients that overflow the model, a single goal pose for simulate_many, and a gain that
overflows the image loop. Each is refused naming the argument and its bound, or ends the run
with its status."""

import warnings

import numpy as np
import pytest
import visualservo as vs

CAMERA = vs.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)
SQUARE = np.array([[-0.05, -0.05, 0.0], [0.05, -0.05, 0.0], [0.05, 0.05, 0.0], [-0.05, 0.05, 0.0]])


def _pose(x, y, z):
    T = np.eye(4)
    T[:3, 3] = (x, y, z)
    return T


def _camera(**kwargs):
    values = dict(width=640, height=480)
    values.update(kwargs)
    return vs.Camera(500.0, 500.0, 320.0, 240.0, **values)


# Integers beyond the C++ type: a ValueError naming the argument and its bound, not pybind11's
# "incompatible function arguments".


@pytest.mark.parametrize("side", ["width", "height"])
@pytest.mark.parametrize("value", [2**31, 2**63, 2**70])
def test_image_side_too_large_names_its_bound(side, value):
    with pytest.raises(ValueError, match=rf"^{side}: must be <= 32768, got {value}$"):
        _camera(**{side: value})
    other = "height" if side == "width" else "width"
    sides = {side: value, other: 480}
    with pytest.raises(ValueError, match=rf"^{side}: must be <= 32768"):
        vs.Camera.from_matrix(CAMERA.K, sides["width"], sides["height"])


@pytest.mark.parametrize("value", [0, -(2**31) - 1, -(2**70)])
def test_image_side_too_small_names_its_bound(value):
    with pytest.raises(ValueError, match=rf"^width: must be >= 1, got {value}$"):
        _camera(width=value)


@pytest.mark.parametrize("value", [640.0, "640", True, None, np.float64(640.0)])
def test_image_side_not_an_integer_is_a_type_error(value):
    with pytest.raises(TypeError, match=r"^width: must be an integer, got "):
        _camera(width=value)


def test_image_side_takes_any_python_integer():
    for width in (np.int64(640), np.uint16(640), 640):
        camera = _camera(width=width)
        assert (camera.width, camera.height) == (640, 480)


@pytest.mark.parametrize(
    ("size", "error", "message"),
    [
        ((2**31, 480), ValueError, r"^image_size: width must be in \[1, 32768\], got 2147483648$"),
        ((640, 2**64), ValueError, r"^image_size: height must be in \[1, 32768\], got "),
        ((640.0, 480), TypeError, r"^image_size: width must be an integer, got float$"),
    ],
)
def test_from_opencv_image_size_out_of_range(size, error, message):
    with pytest.raises(error, match=message):
        vs.Camera.from_opencv(CAMERA.K, None, size)


SEEDED = [
    ("PixelNoise", lambda seed: vs.PixelNoise("gaussian", 1.0, 1.0, seed=seed)),
    ("uniform", lambda seed: vs.PixelNoise.uniform(1.0, 1.0, seed=seed)),
    ("gaussian", lambda seed: vs.PixelNoise.gaussian(1.0, 1.0, seed=seed)),
    ("reseed", lambda seed: vs.PixelNoise.gaussian(1.0, 1.0).reseed(seed)),
]


@pytest.mark.parametrize("make", [m for _, m in SEEDED], ids=[n for n, _ in SEEDED])
def test_noise_seed_bounds(make):
    with pytest.raises(ValueError, match=rf"^seed: must be <= {2**64 - 1}, got {2**64}$"):
        make(2**64)
    with pytest.raises(ValueError, match=r"^seed: must be >= 0, got -1$"):
        make(-1)
    with pytest.raises(TypeError, match=r"^seed: must be an integer, got float$"):
        make(1.5)


def test_noise_seed_full_range_is_kept():
    for seed in (0, 2**63, 2**64 - 1, np.uint64(2**64 - 1)):
        assert vs.PixelNoise.gaussian(1.0, 1.0, seed=seed).seed == int(seed)
    noise = vs.PixelNoise.uniform(1.0, 1.0)
    noise.reseed(2**64 - 1)
    assert noise.seed == 2**64 - 1
    # The same seed, given as a Python or a numpy integer, gives the same noise.
    pixels = np.zeros((5, 2))
    a = vs.PixelNoise.gaussian(1.0, 1.0, seed=2**64 - 1).apply(pixels)
    b = vs.PixelNoise.gaussian(1.0, 1.0, seed=np.uint64(2**64 - 1)).apply(pixels)
    np.testing.assert_array_equal(a, b)


def test_simulate_many_integer_bounds():
    poses = [_pose(0.02, 0.0, 0.6)]
    goal = _pose(0.0, 0.0, 0.5)
    with pytest.raises(ValueError, match=r"^threads: must be <= 4096"):
        vs.simulate_many("ibvs", SQUARE, poses, [goal], threads=2**40, camera=CAMERA)
    with pytest.raises(ValueError, match=r"^seeds\[0\]: must be < 2\*\*64"):
        vs.simulate_many("ibvs", SQUARE, poses, [goal], seeds=[2**64], camera=CAMERA)


PLANE = vs.TexturedPlane(np.full((8, 8), 0.5), 0.8, 0.6, background=0.5)


def _pixels():
    return CAMERA.project(SQUARE + np.array([0.0, 0.0, 0.5]))


BOUNDED_INTS = [
    ("max_iterations", lambda n: vs.posit(SQUARE, _pixels(), CAMERA, max_iterations=n)),
    (
        "refine_max_iterations",
        lambda n: vs.posit(SQUARE, _pixels(), CAMERA, refine=True, refine_max_iterations=n),
    ),
    (
        "max_iterations",
        lambda n: vs.refine_pose(SQUARE, _pixels(), CAMERA, _pose(0, 0, 0.5), max_iterations=n),
    ),
    ("max_iterations", lambda n: vs.Posit(SQUARE).estimate(_pixels(), CAMERA, max_iterations=n)),
    (
        "max_iterations",
        lambda n: vs.FreeFlyingCamera().solve_inverse_kinematics(np.eye(4), max_iterations=n),
    ),
    ("border", lambda n: vs.PhotometricFeatures(CAMERA, border=n)),
    (
        "max_iterations",
        lambda n: vs.stereo_pose(
            SQUARE, _pixels(), _pixels(), vs.StereoRig(CAMERA, 0.12), max_iterations=n
        ),
    ),
    ("border", lambda n: vs.simulate_photometric(CAMERA, PLANE, np.eye(4), np.eye(4), border=n)),
    (
        "max_iterations",
        lambda n: vs.simulate_photometric(CAMERA, PLANE, np.eye(4), np.eye(4), max_iterations=n),
    ),
    ("i", lambda n: vs.target_line_task_feature(n, 1)),
    ("j", lambda n: vs.target_line_task_feature(0, n)),
    ("min_points", lambda n: vs.Servo("ibvs", camera=CAMERA, target=SQUARE, min_points=n)),
]


@pytest.mark.parametrize(
    ("name", "call"), BOUNDED_INTS, ids=[f"{n}-{i}" for i, (n, _) in enumerate(BOUNDED_INTS)]
)
def test_bound_integer_arguments_name_their_bound(name, call):
    with pytest.raises(ValueError, match=rf"^{name}: must be <= \d+, got {2**63}$"):
        call(2**63)
    # A count (min_points) is bounded below by 0, the others by their C++ type.
    lower = rf"(>= -\d+|an integer >= 0), got {-(2**63) - 1}$"
    with pytest.raises(ValueError, match=rf"^{name}: must be {lower}"):
        call(-(2**63) - 1)
    with pytest.raises(TypeError, match=rf"^{name}: must be an integer( >= 0)?, got float$"):
        call(2.0)


# Distortion coefficients: bounded, refused naming the coefficient.

PINHOLE_NAMES = ["k1", "k2", "p1", "p2", "k3", "k4", "k5", "k6", "s1", "s2", "s3", "s4"]


@pytest.mark.parametrize("index", range(12), ids=PINHOLE_NAMES)
@pytest.mark.parametrize("value", [1e300, -1e300, 1.5e6])
def test_pinhole_coefficient_beyond_bound_is_refused(index, value):
    d = np.zeros(12)
    d[index] = value
    name = PINHOLE_NAMES[index]
    with pytest.raises(
        ValueError, match=rf"^distortion: {name} \(coefficient {index}\) must be in"
    ):
        _camera(distortion=d)
    with pytest.raises(ValueError, match=rf"^dist: {name} \(coefficient {index}\)"):
        vs.Camera.from_opencv(CAMERA.K, d, (640, 480))


@pytest.mark.parametrize("index", range(4))
def test_fisheye_coefficient_beyond_bound_is_refused(index):
    d = np.zeros(4)
    d[index] = 1e300
    with pytest.raises(ValueError, match=rf"^distortion: k{index + 1} \(coefficient {index}\)"):
        _camera(distortion=d, model="fisheye")


def test_coefficient_at_bound_projects_finite_pixels():
    # k1 = 1e6 (the bound): the image corner's ray lands where OpenCV's formula puts it.
    camera = _camera(distortion=[1e6, 0.0, 0.0, 0.0])
    x, y = (0.0 - 320.0) / 500.0, (0.0 - 240.0) / 500.0
    r2 = x * x + y * y
    expected = np.array([[500.0 * x * (1 + 1e6 * r2) + 320.0, 500.0 * y * (1 + 1e6 * r2) + 240.0]])
    uv = camera.project(np.array([[x, y, 1.0]]))
    np.testing.assert_allclose(uv, expected, rtol=1e-12)


def test_fisheye_within_bound_still_checked_for_monotonicity():
    # k1 = -1e6 is within the bound, but theta_d turns back at once: refused as folding.
    with pytest.raises(ValueError, match=r"^distortion: the fisheye model is not monotonic"):
        _camera(distortion=[-1e6, 0.0, 0.0, 0.0], model="fisheye")
    # A real lens's coefficients are kept.
    k = [-0.01, 0.002, -0.0005, 0.0001]
    np.testing.assert_array_equal(_camera(distortion=k, model="fisheye").distortion, k)


# simulate_many with one goal pose.


@pytest.mark.parametrize(
    "as_goal",
    [lambda T: T, lambda T: T.tolist(), lambda T: [T]],
    ids=["array", "nested_list", "list_of_one"],
)
def test_simulate_many_single_goal_pose(as_goal):
    starts = [_pose(0.02, 0.0, 0.6), _pose(-0.01, 0.02, 0.55), _pose(0.0, -0.02, 0.65)]
    goal = _pose(0.0, 0.0, 0.5)
    out = vs.simulate_many("ibvs", SQUARE, starts, as_goal(goal), camera=CAMERA)
    expected = [vs.simulate("ibvs", SQUARE, T, goal, camera=CAMERA) for T in starts]
    assert out["status"] == [r.status for r in expected]
    np.testing.assert_array_equal(out["iterations"], [r.iterations for r in expected])
    np.testing.assert_allclose(
        out["final_translation_error"], [r.final_translation_error for r in expected], rtol=1e-12
    )


def test_simulate_many_goal_count_message():
    starts = [_pose(0.02, 0.0, 0.6)] * 3
    goal = _pose(0.0, 0.0, 0.5)
    message = r"^cdTo: must hold one pose or as many as cTo \(3\): a \(4, 4\) pose or a sequence"
    with pytest.raises(ValueError, match=message + r" of 1 or 3 poses, got 2 poses$"):
        vs.simulate_many("ibvs", SQUARE, starts, [goal, goal], camera=CAMERA)
    with pytest.raises(ValueError, match=r"^cdTo: "):
        vs.simulate_many("ibvs", SQUARE, starts, np.eye(3), camera=CAMERA)


# The image loop with an overflowing gain.


def test_image_loop_enormous_gain_ends_diverged_without_warning():
    start, goal = _pose(0.02, 0.01, 0.6), _pose(0.0, 0.0, 0.5)
    reference = vs.simulate("ibvs", SQUARE, start, goal, camera=CAMERA, gain=1e300)
    assert reference.status == "diverged"
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        result = vs.simulate(
            "ibvs", SQUARE, start, goal, camera=CAMERA, gain=1e300, sensing="image"
        )
    assert result.status == "diverged"
    # The last finite state is kept: the camera never moved, and every recorded pose is finite.
    assert np.all(np.isfinite(result.cTo)) and np.all(np.isfinite(result.velocity[:-1]))
    np.testing.assert_allclose(result.cTo[-1], start, atol=1e-12)
    assert result.metrics["path_length"] == 0.0
