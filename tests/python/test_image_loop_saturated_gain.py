"""An enormous gain (1e150 to 1e300): the image loop ends as the C++ loop on projected points.

On a robot the joint velocity limits saturate the motion, so the loop chatters about the goal
(each step reverses the last); without velocity limits the first step throws the camera away
(1e150) or overflows (1e300). The statuses are the C++ loop's, and so are the sample counts where
the run ends within a step or two.
"""

import numpy as np
import pytest
import visualservo as vs
from visualservo.imaging import DotTarget, DotTracker, Renderer

CAMERA = vs.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)
SQUARE = np.array([[-0.05, -0.05, 0.0], [0.05, -0.05, 0.0], [0.05, 0.05, 0.0], [-0.05, 0.05, 0.0]])
START = vs.pose([0.02, 0.01, 0.6], [0.0, 0.0, 0.0])
GOAL = vs.pose([0.0, 0.0, 0.5], [0.0, 0.0, 0.0])
ETC = vs.pose([0.0, 0.0, 0.05], [0.0, 0.0, 0.0])


def _both(gain, robot=None, max_time=60.0):
    kwargs = dict(camera=CAMERA, gain=gain, max_time=max_time)
    if robot is not None:
        kwargs.update(robot=robot(), eTc=ETC)
    points = vs.simulate("ibvs", SQUARE, START, GOAL, **kwargs)
    if robot is not None:
        kwargs["robot"] = robot()
    images = vs.simulate("ibvs", SQUARE, START, GOAL, sensing="image", **kwargs)
    return points, images


@pytest.mark.parametrize("gain", [1e150, 1e300])
@pytest.mark.parametrize("robot", [None, vs.FreeFlyingCamera])
def test_an_unlimited_camera_ends_as_the_cpp_loop(gain, robot):
    points, images = _both(gain, robot)
    # 1e150: the step moves the camera about 1e147 m, out of view; 1e300: the step overflows,
    # the last finite state is kept and the run ends diverged at the next sample.
    assert points.status == ("left_field_of_view" if gain == 1e150 else "diverged")
    assert images.status == points.status
    assert images.samples == points.samples == 2
    np.testing.assert_allclose(images.cTo[0], START, atol=1e-12)
    if gain == 1e300:
        np.testing.assert_allclose(images.cTo[-1], START, atol=1e-12)
        assert images.metrics["path_length"] == points.path_length == 0.0


@pytest.mark.parametrize("gain", [1e150, 1e300])
def test_a_saturated_arm_chatters_until_the_time_limit_in_both_loops(gain):
    # The PA-10's velocity limits bound the steps: the dots move back and forth about 20 px a
    # frame, which the tracker follows (before, its constant-velocity prediction, 40 px off,
    # lost them within 2 s: 'tracking_lost').
    points, images = _both(gain, vs.Pa10Arm, max_time=4.0)
    assert points.status == images.status == "max_time"
    assert images.samples == points.samples
    steps = np.linalg.norm(np.diff(images.true_pixels, axis=0), axis=2).max(axis=1)
    assert np.median(steps[10:]) > 10.0  # it does chatter, by steps of many pixels
    reversal = np.einsum(
        "ij,ij->i",
        np.diff(images.true_pixels, axis=0)[10:-1, 0],
        np.diff(images.true_pixels, axis=0)[11:, 0],
    )
    assert np.mean(reversal < 0.0) > 0.8  # each step mostly undoes the last


def test_the_tracker_follows_dots_that_reverse_each_frame():
    # Rendered frames of the square shifted by +d, 0, +d, 0, ...: the constant-velocity
    # prediction misses by 2 d, the last position by d; d is beyond the gate of 0.45 times the
    # dots' spacing only from the former.
    renderer = Renderer(CAMERA)
    target = DotTarget(SQUARE, 0.008)
    cTo = vs.pose([0.0, 0.0, 0.5], [0.0, 0.0, 0.0])
    shifted = vs.pose([0.03, 0.0, 0.5], [0.0, 0.0, 0.0])  # 30 px of a 100 px spacing
    first = CAMERA.project(vs.transform_points(cTo, SQUARE))
    tracker = DotTracker(CAMERA, SQUARE, initial_pixels=first)
    for k in range(8):
        pose = shifted if k % 2 else cTo
        found = tracker.track(renderer.render(pose, target))
        assert found.valid and found.state == "tracking", (k, found.state)
        truth = CAMERA.project(vs.transform_points(pose, SQUARE))
        assert np.abs(found.pixels - truth).max() < 0.5
