"""DotTracker never reports a false target: frames of noise or specks are not the dots, and a
frame of tens of thousands of blobs is handled by vectorised code (no loop per blob)."""

import numpy as np
import pytest
import visualservo as vs
from visualservo import imaging as im

pytest.importorskip("cv2", reason="the trackers need opencv (pip install 'visualservo[imaging]')")

CAMERA = vs.Camera(600.0, 600.0, 320.0, 240.0, width=640, height=480)
MODEL = np.array([[-0.05, -0.04, 0.0], [0.06, -0.04, 0.0], [-0.03, 0.05, 0.0], [0.04, 0.04, 0.0]])
CTO = vs.pose([0.01, -0.01, 0.45], [0.1, -0.1, 0.2])


def truth(cTo=CTO):
    return CAMERA.project(vs.transform_points(cTo, MODEL))


def tracker():
    return im.DotTracker(CAMERA, MODEL, initial_pixels=truth())


def specks(spacing=4):
    """A frame of 2 x 2 dark specks on a grid (19,200 of them at spacing 4)."""
    image = np.full((480, 640), 230, np.uint8)
    for v in range(1, 478, spacing):
        for u in range(1, 638, spacing):
            image[v : v + 2, u : u + 2] = 20
    return image


def test_pure_noise_is_not_the_dots():
    rng = np.random.default_rng(5)
    for k in range(5):
        frame = rng.integers(0, 256, (480, 640)).astype(np.uint8)
        found = tracker().track(frame)
        assert not found.valid and found.pixels is None, k


def test_a_frame_of_specks_is_not_the_dots():
    found = tracker().track(specks())
    assert not found.valid and found.state == "not_found"


def test_specks_after_real_frames_lose_the_track():
    renderer = im.Renderer(CAMERA)
    t = tracker()
    assert t.track(renderer.render(CTO, im.DotTarget(MODEL, 0.006))).valid
    found = t.track(specks())
    assert not found.valid


def test_real_dots_among_specks_far_away_are_still_found():
    # The dots themselves, with specks elsewhere in the image (clutter away from the target).
    renderer = im.Renderer(CAMERA)
    image = renderer.render(CTO, im.DotTarget(MODEL, 0.006))
    clutter = specks(6)
    mask = np.zeros(image.shape, bool)
    mask[:, :120] = True  # the left strip only; the dots are near the centre
    image[mask] = clutter[mask]
    found = tracker().track(image)
    assert found.valid
    np.testing.assert_allclose(found.pixels, truth(), atol=0.3)


def test_vectorised_blobs_match_a_per_blob_computation():
    # Each blob's centroid against the moments of its own antialiased weights, computed blob by
    # blob here with scipy's labelling.
    from scipy import ndimage

    renderer = im.Renderer(CAMERA)
    image = renderer.render(CTO, im.DotTarget(MODEL, 0.006), noise=1.0, seed=2)
    centroids, areas = im.detect_blobs(image)
    assert len(centroids) == 4
    import cv2

    _, binary = cv2.threshold(image, 0, 1, cv2.THRESH_BINARY_INV | cv2.THRESH_OTSU)
    labels, count = ndimage.label(binary, structure=np.ones((3, 3)))
    assert count == 4
    for k in range(1, count + 1):
        blob = labels == k
        near = ndimage.binary_dilation(blob, np.ones((5, 5)))
        ring = ndimage.binary_dilation(blob, np.ones((9, 9))) & ~near & (labels == 0)
        background = image[ring].mean()
        contrast = background - image[blob].min()
        vv, uu = np.nonzero(near & ((labels == 0) | blob))
        w = np.clip((background - image[vv, uu].astype(float)) / contrast, 0.0, 1.0)
        expected = [(w * uu).sum() / w.sum(), (w * vv).sum() / w.sum()]
        j = np.argmin(np.linalg.norm(centroids - expected, axis=1))
        np.testing.assert_allclose(centroids[j], expected, atol=1e-9)
        assert areas[j] == blob.sum()


def test_thirty_thousand_specks_are_each_a_blob():
    image = np.full((480, 640), 230, np.uint8)
    image[1:478:3, 1:639:3] = 20  # 1 x 2 specks on a 3-pixel grid, none on the border
    image[2:478:3, 1:639:3] = 20
    centroids, areas = im.detect_blobs(image, min_area=2)
    assert len(centroids) == 159 * 213 > 30000
    np.testing.assert_array_equal(areas, 2.0)
    # Each a 1 x 2 speck: its centroid halfway between its two pixels.
    np.testing.assert_allclose(np.sort(centroids[:, 1])[:213], 1.5, atol=1e-9)
    np.testing.assert_allclose(np.sort(centroids[:, 0])[:159], 1.0, atol=1e-9)


@pytest.mark.parametrize("noise", [8, 60])
def test_image_loop_does_not_feed_wrong_detections_to_the_controller(noise):
    # Heavy sensor noise: the run may end tracking_lost (or, if even the desired image shows no
    # dots, be refused), but what it fed the controller is within a few pixels of the truth.
    square = vs.targets.square(0.1, center=True)
    try:
        r = vs.simulate(
            "ibvs",
            square,
            vs.pose([0.01, 0.0, 0.5], [0.0, 0.0, 0.1]),
            vs.pose([0.0, 0.0, 0.4], [0.0, 0.0, 0.0]),
            camera=CAMERA,
            sensing="image",
            render_options={"noise": noise},
            max_time=1.0,
        )
    except ValueError as error:
        assert noise == 60 and "cdTo: the target cannot be detected" in str(error)
        return
    fed = r.detected & r.in_front
    assert fed.sum() >= 2
    assert np.abs(r.pixels[fed] - r.true_pixels[fed]).max() < 3.0, r.status


def test_first_frame_of_eight_dots_without_a_guess():
    # 8 dots: the order found from 4-blob pose hypotheses (not 8! POSIT calls), checked against
    # the rendering's ground truth.
    model = np.array(
        [
            [-0.06, -0.05, 0.0],
            [0.06, -0.05, 0.0],
            [0.05, 0.06, 0.0],
            [-0.05, 0.05, 0.0],
            [0.0, -0.02, 0.03],
            [0.02, 0.02, 0.0],
            [-0.03, 0.0, 0.02],
            [0.03, -0.035, 0.01],
        ]
    )
    cTo = vs.pose([0.01, -0.02, 0.5], [0.3, -0.4, 0.2])
    image = im.Renderer(CAMERA).render(cTo, im.DotTarget(model, 0.005))
    found = im.DotTracker(CAMERA, model).track(image)
    assert found.valid
    truth = CAMERA.project(vs.transform_points(cTo, model))
    assert np.abs(found.pixels - truth).max() < 0.2


def test_windowed_and_vectorised_blob_measurements_agree(monkeypatch):
    from visualservo.imaging import dots

    image = im.Renderer(CAMERA).render(CTO, im.DotTarget(MODEL, 0.006), noise=2.0, seed=4)
    windowed = dots._blobs(image, "dark", None, 4, None)
    monkeypatch.setattr(dots, "_FEW_BLOBS", 0)
    vectorised = dots._blobs(image, "dark", None, 4, None)
    order = np.lexsort(windowed[0].T), np.lexsort(vectorised[0].T)
    for a, b in zip(windowed, vectorised):
        np.testing.assert_allclose(a[order[0]], b[order[1]], rtol=1e-12, atol=1e-9)
