"""What the image loop senses: the true projections, the rendered images, their detection and
the measurement handed to ``Servo`` (`simulate_images`'s sensing, one camera or a rig)."""

from __future__ import annotations

import numpy as np

from .. import _core as core
from .dots import DotTracker
from .markers import MarkerDetector
from .render import MarkerTarget, Renderer


class _ImageSensing:
    """The images of one run: rendered from the true camera (or rig) and detected.

    `views` are the poses of each view in the rig's frame (one identity for a camera);
    `three_d` says whether the 3D data next to the detected pixels is estimated by the task
    from them or taken from the truth.
    """

    def __init__(
        self,
        scheme,
        traits,
        stereo,
        points,
        true_camera,
        rig,
        image_target,
        render_options,
        three_d,
        seed,
    ):
        self.scheme = scheme
        self.traits = traits
        self.stereo = stereo
        self.points = points
        self.true_camera = true_camera
        self.image_target = image_target
        self.render_options = render_options
        self.three_d = three_d
        self.seed = seed
        self.renderer = Renderer(true_camera)
        self.views = [core.inverse(rig.cTl), core.inverse(rig.cTr)] if stereo else [np.eye(4)]

    def __repr__(self) -> str:
        return f"_ImageSensing(scheme='{self.scheme}', views={len(self.views)})"

    def project(self, T):
        """True pixels in each view (None if a point is behind a camera)."""
        out = []
        for V in self.views:
            p = core.transform_points(V @ T, self.points)
            if np.any(p[:, 2] <= 0):
                return None
            out.append(self.true_camera.project(p))
        return out

    def make_detectors(self, T):
        """One detector per view: marker detectors, or dot trackers started from the true
        projections at pose T (as a user would click the dots)."""
        if isinstance(self.image_target, MarkerTarget):
            return [
                MarkerDetector(
                    self.image_target.dictionary,
                    self.image_target.marker_id,
                    self.image_target.side,
                    self.true_camera,
                )
                for _ in self.views
            ]
        guess = self.project(T)
        if guess is None:
            raise ValueError("cTo: the target is not in front of the camera")
        return [DotTracker(self.true_camera, self.points, initial_pixels=g) for g in guess]

    def detect(self, detectors, T, k):
        """The detections of image `k` (seeded by it) at pose T, one per view."""
        found = []
        for V, d in zip(self.views, detectors):
            image = self.renderer.render(
                V @ T, self.image_target, seed=self.seed + 1 + k, **self.render_options
            )
            result = d.track(image) if isinstance(d, DotTracker) else d.detect(image)
            found.append(result)
        return found

    def measurement(self, found, T):
        """What ``Servo`` is given: the detected pixels, with the true 3D data when
        ``three_d='true'`` (a dict of keywords for a pose or a 3D-point measurement)."""
        stereo = self.stereo
        if self.three_d == "estimated":
            return (found[0].pixels, found[1].pixels) if stereo else found[0].pixels
        p = core.transform_points(T, self.points)
        if self.traits.pose:
            return {"cTo": T}
        if stereo and self.scheme == "points3d":
            return {"points": p}
        if stereo:
            return (found[0].pixels, found[1].pixels)
        return (found[0].pixels, p[:, 2])
