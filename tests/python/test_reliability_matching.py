"""First-frame matching without a guess (all the 4-blob pose hypotheses at once) and the
tracker's search window: the true order and the true pixels, against rendered ground truth."""

import numpy as np
import pytest
import visualservo as vs
from visualservo import imaging as im
from visualservo.imaging import dots

pytest.importorskip(
    "cv2", reason="the dot tracker needs opencv (pip install 'visualservo[imaging]')"
)

CAMERA = vs.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)


def _model(rng, n, flat):
    while True:
        model = rng.uniform(-0.06, 0.06, (n, 3))
        if flat:
            model[:, 2] = 0.0
        d = np.linalg.norm(model[:, None] - model[None], axis=2)
        d[np.diag_indices(n)] = 1.0
        if d.min() > 0.03:
            return model


@pytest.mark.parametrize("flat", [True, False], ids=["flat", "relief"])
def test_predictions_from_four_points_reproject_the_model(flat):
    rng = np.random.default_rng(3 + flat)
    model = _model(rng, 7, flat)
    cTo = vs.pose([0.01, -0.02, 0.5], [0.3, -0.2, 0.25])
    truth = CAMERA.project(vs.transform_points(cTo, model))
    basis = dots._spread_basis(model)
    wrong = truth[[basis[1], basis[0], basis[2], basis[3]]]
    chosen = np.stack([truth[basis], wrong])
    predicted = dots._predict_from_four(model, basis, chosen, np.asarray(CAMERA.K))
    # The true choice: exact for a plane (a homography), POSIT's iterations within 0.05 px.
    np.testing.assert_allclose(predicted[0], truth, atol=1e-6 if flat else 0.05)
    assert np.nanmax(np.abs(predicted[1] - truth)) > 5.0  # a swapped choice does not fit


@pytest.mark.parametrize("seed", range(6))
def test_first_frame_matching_without_a_guess_finds_the_order(seed):
    rng = np.random.default_rng(seed)
    n, flat = 5 + seed % 4, seed % 2 == 0
    while True:  # dots at least 20 px apart in the image (else they merge)
        model = _model(rng, n, flat)
        cTo = vs.pose(
            [rng.uniform(-0.02, 0.02), rng.uniform(-0.02, 0.02), rng.uniform(0.45, 0.55)],
            rng.uniform(-0.3, 0.3, 3),
        )
        pixels = CAMERA.project(vs.transform_points(cTo, model))
        d = np.linalg.norm(pixels[:, None] - pixels[None], axis=2)
        if d[np.triu_indices(n, 1)].min() > 20.0:
            break
    image = im.Renderer(CAMERA).render(cTo, im.DotTarget(model, 0.005))
    found = im.DotTracker(CAMERA, model).track(image)
    assert found.valid, found.state
    np.testing.assert_allclose(
        found.pixels, im.dot_outline_centroids(CAMERA, cTo, im.DotTarget(model, 0.005)), atol=0.1
    )


def test_the_search_window_follows_the_dots_and_ignores_what_is_outside():
    model = _model(np.random.default_rng(9), 4, False)
    target = im.DotTarget(model, 0.005)
    renderer = im.Renderer(CAMERA)
    poses = [vs.pose([0.004 * k - 0.02, 0.0, 0.5], [0.1, -0.1, 0.0]) for k in range(8)]
    tracker = im.DotTracker(CAMERA, model, prior_cTo=poses[0])
    far = im.DotTarget(np.array([[0.3, 0.2, 0.0]]), 0.01)  # a dark dot far from the target
    for k, cTo in enumerate(poses):
        image = renderer.render(cTo, [target, far] if k % 2 else target)
        found = tracker.track(image)
        assert found.valid, (k, found.state)
        np.testing.assert_allclose(
            found.pixels, im.dot_outline_centroids(CAMERA, cTo, target), atol=0.1
        )
        if k:  # from the second frame, only a window around the predictions is searched
            u0, v0, u1, v1 = tracker._window(image.shape)
            assert (u1 - u0) * (v1 - v0) < 0.5 * image.size
            assert np.all((found.pixels > [u0, v0]) & (found.pixels < [u1, v1]))


@pytest.mark.parametrize(
    "model",
    [_model(np.random.default_rng(4), 4, True), vs.targets.square(0.1, center=True)],
    ids=["asymmetric", "square"],
)
def test_a_lost_track_is_found_again_elsewhere_in_the_same_order(model):
    # The dots leave the view and come back 80 px away, turned: they were searched for only
    # near where they were lost, so the track never came back.
    target = im.DotTarget(model, 0.005)
    renderer = im.Renderer(CAMERA)
    start = vs.pose([0.0, 0.0, 0.5], [0.05, -0.05, 0.2])
    tracker = im.DotTracker(CAMERA, model, prior_cTo=start)
    for _ in range(2):
        assert tracker.track(renderer.render(start, target)).valid
    blank = np.full((480, 640), 235, np.uint8)
    assert tracker.track(blank).state == "missing"
    assert tracker.track(blank).state == "not_found"
    moved = vs.compose(vs.pose([0.07, 0.03, 0.0], [0.0, 0.0, 0.15]), start)
    for _ in range(2):
        found = tracker.track(renderer.render(moved, target))
        assert found.valid, found.state
        np.testing.assert_allclose(
            found.pixels, im.dot_outline_centroids(CAMERA, moved, target), atol=0.1
        )
