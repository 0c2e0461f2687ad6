"""Bounds that are stated and enforced: image size, principal point, noise, threads, IK targets."""

from __future__ import annotations

import numpy as np
import pytest
import visualservo as vs
from visualservo import paper

TETRA = vs.targets.tetrahedron(0.1)
CTO = vs.pose([0.02, -0.01, 0.55], [0.1, -0.15, 0.3])
CDTO = vs.pose([-0.03, 0.02, 0.45], [-0.05, 0.1, -0.1])
CAM = paper.monocular_camera()


def camera(**changes):
    values = dict(fx=500.0, fy=500.0, cx=320.0, cy=240.0, width=640, height=480)
    values.update(changes)
    width, height = values.pop("width"), values.pop("height")
    return vs.Camera(*values.values(), width=width, height=height)


@pytest.mark.parametrize("side", ["width", "height"])
def test_an_image_side_that_cannot_be_indexed_is_refused(side):
    for value in (32769, 2**31 - 1):
        with pytest.raises(ValueError, match=rf"^{side}: must be <= 32768"):
            camera(**{side: value})
    largest = camera(width=32768, height=32768, cx=16384.0, cy=16384.0)
    assert (largest.width, largest.height) == (32768, 32768)
    assert largest.width * largest.height <= 2**30  # indexable with an int


@pytest.mark.parametrize(
    "name,size,inside,outside",
    [
        ("cx", 640, [-6400.0, 0.0, 7040.0], [-6400.1, 7040.1, 1e300, -1e300]),
        ("cy", 480, [-4800.0, 480.0, 5280.0], [-4800.1, 5280.1, 1e300]),
    ],
)
def test_the_principal_point_lies_within_ten_image_sizes(name, size, inside, outside):
    for value in inside:
        c = camera(**{name: value})
        assert getattr(c, name) == value
    for value in outside:
        with pytest.raises(ValueError, match=rf"^{name}: must lie within 10 image"):
            camera(**{name: value})


def test_a_principal_point_off_the_image_still_projects_right():
    # A crop of a larger image: the principal point outside the image is legitimate.
    c = camera(cx=-500.0)
    point = np.array([[0.05, -0.02, 0.5]])
    np.testing.assert_allclose(c.project(point), [[500.0 * 0.1 - 500.0, 500.0 * -0.04 + 240.0]])


@pytest.mark.parametrize("make", [vs.PixelNoise.gaussian, vs.PixelNoise.uniform])
def test_noise_that_makes_pixels_infinite_is_refused(make):
    for value in (1e308, 1e7, np.inf):
        with pytest.raises(ValueError, match="_u: must be <= 1e\\+06|_u: .*inf"):
            make(value, 1.0, 0)
        with pytest.raises(ValueError, match="_v: "):
            make(1.0, value, 0)
    noise = make(1e6, 1e6, 3)
    noisy = noise.apply(np.zeros((2000, 2)))
    assert np.all(np.isfinite(noisy)) and np.abs(noisy).max() > 1e5


def test_simulate_many_refuses_threads_above_the_stated_bound():
    starts = [CTO, vs.pose([0.0, 0.01, 0.6], [0.05, 0.0, 0.1])]
    for threads in (4097, 2**40):
        with pytest.raises(ValueError, match=r"^threads: must be <= 4096"):
            vs.simulate_many("ibvs", TETRA, starts, [CDTO], camera=CAM, threads=threads)
    many = vs.simulate_many("ibvs", TETRA, starts, [CDTO], camera=CAM, threads=4096)
    one = vs.simulate_many("ibvs", TETRA, starts, [CDTO], camera=CAM, threads=1)
    assert list(many["status"]) == list(one["status"]) == ["converged", "converged"]
    np.testing.assert_array_equal(many["final_translation_error"], one["final_translation_error"])


@pytest.mark.parametrize("robot", [vs.CartesianGantry, vs.Pa10Arm])
def test_inverse_kinematics_refuses_a_target_beyond_any_reach(robot):
    arm = robot()
    goal = arm.forward_kinematics(arm.q)
    for distance in (1e300, 1.1e6):
        far = goal.copy()
        far[:3, 3] = distance / np.sqrt(3.0)
        with pytest.raises(ValueError, match=r"^bTe: the target lies .* at most 1e\+06 m"):
            arm.solve_inverse_kinematics(far)
    # A reachable target is still solved, against forward kinematics.
    q_target = arm.q + 0.05
    target = arm.forward_kinematics(q_target)
    result = arm.solve_inverse_kinematics(target)
    assert result.converged
    np.testing.assert_allclose(arm.forward_kinematics(result.q), target, atol=1e-9)
