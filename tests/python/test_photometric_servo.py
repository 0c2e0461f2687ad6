"""Photometric servoing as a Servo scheme: the measurement is the camera image (and
the textured plane's pose, whose depth enters L); the loop driven through ``vs.Servo`` is
``simulate_photometric``'s (Collewet and Marchand 2011, eq. 18 with mu = 0)."""

import numpy as np
import pytest
import visualservo as vs
from visualservo import photometric


def test_a_servo_driven_photometric_run_matches_simulate_photometric():
    camera, plane, cdTo = photometric.camera(), photometric.plane(), photometric.desired_pose()
    cTo = photometric.displaced(cdTo, [0.01, -0.01, 0.02], [0.0, 0.0, 0.03])
    r = vs.simulate_photometric(camera, plane, cTo, cdTo, record_history=False)
    assert r.status == "converged" and r.corner_error_px < 0.1
    servo = vs.Servo("photometric", camera=camera, plane=plane, gain=10.0, interaction="desired")
    servo.set_desired_pose(cdTo)
    for _ in range(r.iterations):
        out = servo.update((plane.render(camera, cTo), cTo))
        assert out.status == "ok"
        cTo = vs.inverse(vs.exp_twist(out.twist, 0.04)) @ cTo
    np.testing.assert_allclose(cTo, r.cTo, atol=1e-9)
    # By keywords too, and the pieces the scheme needs are named.
    out = servo.update(image=plane.render(camera, cTo), cTo=cTo)
    assert out.status == "ok" and np.linalg.norm(out.twist) < 1e-2  # gain 10 x a 1e-4 residual
    with pytest.raises(ValueError, match="^image"):
        servo.update(cTo=cTo)
    with pytest.raises(ValueError, match="^measurement"):
        servo.update(plane.render(camera, cTo))
    with pytest.raises(ValueError, match="^scheme: 'photometric'"):
        vs.simulate("photometric", vs.targets.square(0.1), cTo, cdTo, camera=camera)


def test_a_constant_view_is_a_singular_status_during_a_servo_run():
    camera, plane, cdTo = photometric.camera(), photometric.plane(), photometric.desired_pose()
    servo = vs.Servo("photometric", camera=camera, plane=plane)
    servo.set_desired_pose(cdTo)
    out = servo.update((np.full((120, 160), 0.5), cdTo))  # empty: all background
    assert out.status == "singular"
    assert np.all(out.twist == 0) and np.all(np.isfinite(out.error))
