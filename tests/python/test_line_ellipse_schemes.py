"""The 'lines' and 'ellipses' schemes of simulate and Servo."""

import numpy as np
import pytest
import visualservo as vs
from visualservo import paper

TETRA = vs.targets.tetrahedron(0.1)
CTO = vs.pose([0.02, -0.01, 0.55], [0.1, -0.15, 0.3])
CDTO = vs.pose([-0.03, 0.02, 0.45], [-0.05, 0.1, -0.1])


class SE3Like:
    def __init__(self, T):
        self.A = np.asarray(T)


@pytest.mark.parametrize("scheme", ["lines", "ellipses"])
def test_simulate_converges_and_servo_loop_is_bit_identical(scheme, servo_replays):
    camera = paper.monocular_camera()
    r = vs.simulate(scheme, TETRA, CTO, CDTO, camera=camera, max_time=30.0)
    assert r.status == "converged"
    assert r.velocity.shape[1] == 6 and np.all(np.isfinite(r.velocity))
    dim = 8 if scheme == "lines" else 10
    assert r.error.shape[1] == dim
    # The same run from a Python loop on Servo, bit for bit (first 40 steps).
    dt, steps = 0.04, 40
    r = vs.simulate(scheme, TETRA, CTO, CDTO, camera=camera, dt=dt, max_time=steps * dt)
    servo = vs.Servo(scheme, camera=camera, target=TETRA)
    servo.set_desired_pose(SE3Like(CDTO))

    def measure(cTo):
        points = vs.transform_points(cTo, TETRA)
        return camera.project(points), points[:, 2]

    servo_replays(servo, r, CTO, steps, dt, measure)


def test_lines_scheme_features_match_the_line_family():
    camera = paper.monocular_camera()
    servo = vs.Servo("lines", camera=camera, target=TETRA)
    servo.set_desired_pose(SE3Like(CDTO))
    points = vs.transform_points(CTO, TETRA)
    out = servo.update((camera.project(points), points[:, 2]))
    edges = np.hstack([points, np.roll(points, -1, axis=0)])
    f = vs.LineFeatures()
    pd = vs.transform_points(CDTO, TETRA)
    f.set_desired_from_lines(np.hstack([pd, np.roll(pd, -1, axis=0)]))
    f.update_from_lines(edges)
    np.testing.assert_allclose(out.error, f.error, atol=1e-12)
    np.testing.assert_allclose(out.interaction_matrix, f.interaction_matrix, atol=1e-9)


def test_degenerate_measurements_are_a_status_not_nan():
    camera = paper.monocular_camera()
    servo = vs.Servo("ellipses", camera=camera, target=TETRA)
    servo.set_desired_pose(SE3Like(CDTO))
    # Three consecutive points seen collinear: the circle through them does not exist.
    pix = np.array([[300.0, 200.0], [320.0, 220.0], [340.0, 240.0], [330.0, 200.0]])
    out = servo.update((pix, np.full(4, 0.5)))
    assert out.status == "singular"
    assert np.all(out.twist == 0) and np.all(np.isfinite(out.error))
    lines = vs.Servo("lines", camera=camera, target=TETRA)
    lines.set_desired_pose(SE3Like(CDTO))
    pix = np.array([[300.0, 200.0], [300.0, 200.0], [340.0, 240.0], [330.0, 200.0]])
    z = np.array([0.5, 0.6, 0.5, 0.5])  # points 0 and 1 on one ray: that edge's image is a point
    out = lines.update((pix, z))
    assert out.status == "singular" and np.all(np.isfinite(out.error))
    with pytest.raises(ValueError, match="depths"):
        lines.update((pix, -z))


def test_unknown_scheme_lists_the_new_ones():
    with pytest.raises(ValueError, match="'lines', 'ellipses'"):
        vs.simulate("nope", TETRA, CTO, CDTO, camera=paper.monocular_camera())
