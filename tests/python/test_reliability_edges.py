"""Edges of the image and camera models: clutter that is never a dot, bounds that are stated."""

from __future__ import annotations

import numpy as np
import pytest
import visualservo as vs

pytest.importorskip("cv2", reason="rendering needs opencv: pip install visualservo[opencv]")
from visualservo import imaging as im

CAMERA = vs.Camera(500.0, 500.0, 160.0, 120.0, width=320, height=240)
MODEL = np.array([[-0.04, -0.03, 0.0], [0.05, -0.03, 0.0], [-0.02, 0.04, 0.0], [0.03, 0.03, -0.03]])
cTo = vs.pose([0.01, -0.01, 0.5], [0.1, -0.1, 0.05])


@pytest.mark.parametrize("background", [235.0, 128.0, 30.0])
def test_clutter_is_never_darker_than_the_background(background):
    target = im.DotTarget(MODEL, 0.008)
    clean = im.render(CAMERA, cTo, target, background=background).astype(int)
    for seed in range(8):
        busy = im.render(CAMERA, cTo, target, background=background, clutter=5, seed=seed)
        changed = busy.astype(int) != clean
        assert changed.sum() > 100  # the clutter is drawn
        # Only ever lighter (by one grey level of rounding at the dots' blended rims).
        assert (busy.astype(int) >= clean - 1).all()


def test_dots_are_found_through_clutter_without_a_guess():
    target = im.DotTarget(MODEL, 0.008)
    truth = im.dot_outline_centroids(CAMERA, cTo, target)
    for seed in range(10):
        image = im.render(CAMERA, cTo, target, clutter=5, seed=seed)
        found = im.DotTracker(CAMERA, MODEL).track(image)
        assert found.valid and np.abs(found.pixels - truth).max() < 0.3
