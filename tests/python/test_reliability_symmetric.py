"""Symmetric dot models: an association that several orders fit equally is refused, never
turned into a motion command toward an arbitrary goal."""

import numpy as np
import pytest
import visualservo as vs
from visualservo import imaging as im

cv2 = pytest.importorskip(
    "cv2", reason="the trackers need opencv (pip install 'visualservo[imaging]')"
)

CAMERA = vs.Camera(600.0, 600.0, 320.0, 240.0, width=640, height=480)
SQUARE = vs.targets.square(0.1, center=True)
CTO = vs.pose([0.01, -0.01, 0.45], [0.05, -0.04, 0.3])


@pytest.mark.parametrize(
    "model", [SQUARE, vs.targets.tetrahedron(0.1)], ids=["square", "tetrahedron"]
)
def test_a_symmetric_model_without_a_guess_is_ambiguous(model):
    image = im.Renderer(CAMERA).render(CTO, im.DotTarget(model, 0.006))
    found = im.DotTracker(CAMERA, model).track(image)
    assert not found.valid and found.state == "ambiguous" and found.pixels is None
    # With a prior pose (or initial pixels) the order is known: the true one.
    truth = CAMERA.project(vs.transform_points(CTO, model))
    prior = im.DotTracker(CAMERA, model, prior_cTo=CTO).track(image)
    assert prior.valid
    np.testing.assert_allclose(prior.pixels, truth, atol=0.3)


def test_an_asymmetric_model_is_matched_without_a_guess():
    model = np.array(
        [[-0.04, -0.03, 0.0], [0.05, -0.03, 0.0], [-0.02, 0.04, 0.0], [0.03, 0.03, 0.0]]
    )
    image = im.Renderer(CAMERA).render(CTO, im.DotTarget(model, 0.006))
    found = im.DotTracker(CAMERA, model).track(image)
    assert found.valid
    np.testing.assert_allclose(
        found.pixels, CAMERA.project(vs.transform_points(CTO, model)), atol=0.3
    )


def test_track_refuses_a_symmetric_model_instead_of_commanding(tmp_path):
    calibration = vs.write_camera(CAMERA, tmp_path / "calib.yaml")
    renderer = im.Renderer(CAMERA)
    target = im.DotTarget(SQUARE, 0.006)
    writer = cv2.VideoWriter(
        str(tmp_path / "clip.avi"), cv2.VideoWriter_fourcc(*"MJPG"), 25.0, (640, 480)
    )
    for k in range(3):
        image = renderer.render(vs.compose(vs.pose([0.002 * k, 0, 0], [0, 0, 0]), CTO), target)
        writer.write(cv2.cvtColor(image, cv2.COLOR_GRAY2BGR))
    writer.release()
    cv2.imwrite(
        str(tmp_path / "desired.png"), renderer.render(vs.pose([0, 0, 0.35], [0, 0, 0]), target)
    )
    np.savetxt(tmp_path / "square.txt", SQUARE)
    spec = f"dots:{tmp_path / 'square.txt'}"
    for desired in (tmp_path / "desired.png", None):
        rows = im.track_video(tmp_path / "clip.avi", calibration, spec, "pbvs", desired=desired)
        # No frame commands a motion: each says why.
        assert len(rows) == 3 and all(not r["valid"] and r["state"] == "ambiguous" for r in rows)
        assert all(r["vz"] == "" for r in rows)


def test_a_symmetric_desired_image_is_refused_with_a_reason(tmp_path):
    from visualservo.imaging import track

    renderer = im.Renderer(CAMERA)
    cv2.imwrite(str(tmp_path / "desired.png"), renderer.render(CTO, im.DotTarget(SQUARE, 0.006)))
    tracker = im.DotTracker(CAMERA, SQUARE)
    with pytest.raises(ValueError, match="symmetric"):
        track._desired_pose(tmp_path / "desired.png", CAMERA, tracker, SQUARE, CTO)
