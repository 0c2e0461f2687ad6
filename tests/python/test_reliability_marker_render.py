"""Marker rendering: memory bounded by the image whatever the quiet zone, and a marker whose
quiet zone reaches behind the camera drawn, cut at the camera's plane."""

import importlib
import tracemalloc

import numpy as np
import pytest
import visualservo as vs
from visualservo import imaging as im

cv2 = pytest.importorskip(
    "cv2", reason="marker rendering needs opencv (pip install 'visualservo[imaging]')"
)

CAMERA = vs.Camera(600.0, 600.0, 320.0, 240.0, width=640, height=480)
LENS = vs.Camera(
    600.0, 605.0, 321.5, 238.5, width=640, height=480, distortion=[-0.2, 0.08, 1e-3, -1e-3, 0.0]
)


@pytest.mark.parametrize("camera", [CAMERA, LENS], ids=["pinhole", "distorted"])
def test_a_huge_quiet_zone_renders_in_bounded_memory(camera):
    cTo = vs.pose([0.01, -0.01, 0.4], [0.1, -0.2, 0.3])
    renderer = im.Renderer(camera)
    renderer.render(cTo, im.MarkerTarget("DICT_4X4_50", 7, 0.08))  # imports, caches
    tracemalloc.start()
    try:
        image = renderer.render(cTo, im.MarkerTarget("DICT_4X4_50", 7, 0.08, margin=200))
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    # The frame itself is 0.3 MB; a texture of the whole quiet zone would be gigabytes.
    assert peak < 64e6, f"{peak / 1e6:.0f} MB"
    # The quiet zone fills the frame (white), the marker is where it should be.
    assert image.min() < 60 and np.median(image) == 255
    found = im.MarkerDetector("DICT_4X4_50", 7, 0.08, camera).detect(image)
    assert found.valid
    model = im.MarkerTarget("DICT_4X4_50", 7, 0.08).model_points
    truth = camera.project(vs.transform_points(cTo, model))
    np.testing.assert_allclose(found.pixels, truth, atol=0.3)


def _visible_quiet_zone(cTo, half, near):
    """The quiet zone's square [-half, half]^2 (object plane z = 0) cut to the points at depth
    >= near, computed in the object frame: the depth is affine in (x, y), so the cut is a line
    across the square; its vertices, projected (pinhole)."""
    square = [(-half, -half), (half, -half), (half, half), (-half, half)]
    depth = lambda p: cTo[2, 0] * p[0] + cTo[2, 1] * p[1] + cTo[2, 3]  # noqa: E731
    kept = []
    for j in range(4):
        a, b = np.array(square[j]), np.array(square[(j + 1) % 4])
        da, db = depth(a) - near, depth(b) - near
        if da >= 0:
            kept.append(a)
        if (da >= 0) != (db >= 0):
            kept.append(a + da / (da - db) * (b - a))
    points = np.column_stack([np.array(kept), np.zeros(len(kept))])
    return CAMERA.project(vs.transform_points(cTo, points))


def test_a_quiet_zone_behind_the_camera_is_cut_at_its_plane():
    # Tilted 60 degrees about x: the quiet zone (0.88 m wide) reaches behind the camera.
    cTo = vs.pose([0.0, 0.0, 0.3], [np.deg2rad(60.0), 0.0, 0.0])
    target = im.MarkerTarget("DICT_4X4_50", 3, 0.08, margin=5.0)
    half = 0.5 * 0.08 * (1 + 2 * 5.0)
    corners = vs.transform_points(
        cTo, np.array([[-half, -half, 0], [half, -half, 0], [half, half, 0], [-half, half, 0]])
    )
    assert corners[:, 2].min() < 0 < corners[:, 2].max()
    image = im.Renderer(CAMERA).render(cTo, target, background=100.0)
    # The marker is drawn, at its projection.
    found = im.MarkerDetector("DICT_4X4_50", 3, 0.08, CAMERA).detect(image)
    assert found.valid
    truth = CAMERA.project(vs.transform_points(cTo, target.model_points))
    np.testing.assert_allclose(found.pixels, truth, atol=0.3)
    # The quiet zone (white) against an independent rasterisation of its visible part.
    polygon = _visible_quiet_zone(cTo, half, 1e-3)
    expected = np.zeros(image.shape, np.uint8)
    cv2.fillPoly(expected, [np.round(polygon * 16).astype(np.int32)], 1, cv2.LINE_8, shift=4)
    # Inside the quiet zone: white or the marker's bits; outside: the background.
    marker_box = np.zeros_like(expected)
    cv2.fillPoly(marker_box, [np.round(truth * 16).astype(np.int32)], 1, cv2.LINE_8, shift=4)
    marker_box = cv2.dilate(marker_box, np.ones((5, 5), np.uint8))
    rendered = (image > 180).astype(np.uint8) | marker_box
    edge = np.zeros_like(expected)
    cv2.polylines(edge, [np.round(polygon * 16).astype(np.int32)], True, 1, 3, cv2.LINE_8, shift=4)
    wrong = (rendered != expected) & (edge == 0)
    assert expected.sum() > 0.3 * expected.size  # the cut quiet zone covers much of the frame
    assert not wrong.any(), f"{wrong.sum()} pixels off the edges disagree"
    assert np.all(image[expected == 0] == 100)  # beyond it, the untouched background


def test_a_marker_wholly_behind_the_camera_draws_nothing():
    cTo = vs.pose([0.0, 0.0, -0.3], [0.0, 0.0, 0.0])
    image = im.Renderer(CAMERA).render(cTo, im.MarkerTarget("DICT_4X4_50", 3, 0.08, margin=2))
    assert np.all(image == 235)


def test_the_footprint_integral_of_the_bits_matches_sampling():
    module = importlib.import_module("visualservo.imaging.render")  # (render is a function too)
    rng = np.random.default_rng(7)
    deficit = np.where(rng.random((6, 6)) > 0.5, 255.0, 0.0)
    centres = rng.uniform(-1.0, 7.0, (60, 2))
    half = rng.uniform(0.02, 2.5, (60, 2))  # narrower and wider than a bit
    lo, hi = centres - half, centres + half
    got = module._dark(deficit, lo[:, 0], hi[:, 0], lo[:, 1], hi[:, 1])
    # Midpoint sampling of each box, 400 x 400 points.
    t = (np.arange(400) + 0.5) / 400
    for k in range(len(centres)):
        xs = lo[k, 0] + t * (hi[k, 0] - lo[k, 0])
        ys = lo[k, 1] + t * (hi[k, 1] - lo[k, 1])
        cx, cy = np.floor(xs).astype(int), np.floor(ys).astype(int)
        inside_x, inside_y = (cx >= 0) & (cx < 6), (cy >= 0) & (cy < 6)
        values = deficit[np.clip(cy, 0, 5)][:, np.clip(cx, 0, 5)]
        values = values * inside_y[:, None] * inside_x[None, :]
        expected = values.mean() * (hi[k, 0] - lo[k, 0]) * (hi[k, 1] - lo[k, 1])
        area = (hi[k, 0] - lo[k, 0]) * (hi[k, 1] - lo[k, 1])
        assert abs(got[k] - expected) <= 255.0 * area * 0.01, k
