"""``simulate``: the C++ closed loop on projected points, or a loop through rendered images."""

from __future__ import annotations

import inspect

from . import _core
from ._signatures import signature_from_doc
from .imaging.servo_loop import simulate_images

__all__ = ["simulate", "simulate_many"]


#: The keywords of the image and keypoint loops that the point loop has no use for, with the
#: defaults those loops use: sensing="image" takes _IMAGE_ONLY, "keypoints" _KEYPOINTS_ONLY.
_IMAGE_ONLY = {"image_target": None, "dot_radius": None, "render_options": None}
_KEYPOINTS_ONLY = {
    "detector": "orb",
    "features": 500,
    "depth": "homography",
    "redetect_below": 40,
    "tolerance_px": 0.5,
}


def _refuse_unused(sensing, given, unused):
    """ValueError naming the first keyword of `unused` given a value other than its default."""
    for name, default in unused.items():
        value = given[name]
        if value is not default and not (default is not None and value == default):
            raise ValueError(
                f"{name}: sensing='{sensing}' does not take it (a keyword of "
                f"sensing={'image' if name in _IMAGE_ONLY else 'keypoints'!r})"
            )


def simulate(
    scheme,
    target,
    cTo,
    cdTo,
    *,
    sensing: str = "points",
    image_target=None,
    dot_radius: float | None = None,
    render_options: dict | None = None,
    detector: str = "orb",
    features: int = 500,
    depth: str = "homography",
    redetect_below: int = 40,
    tolerance_px: float = 0.5,
    **kwargs,
):
    given = {
        "image_target": image_target,
        "dot_radius": dot_radius,
        "render_options": render_options,
        "detector": detector,
        "features": features,
        "depth": depth,
        "redetect_below": redetect_below,
        "tolerance_px": tolerance_px,
    }
    if sensing == "points":
        _refuse_unused(sensing, given, {**_IMAGE_ONLY, **_KEYPOINTS_ONLY})
        return _core.simulate(scheme, target, cTo, cdTo, **kwargs)
    if sensing == "image":
        _refuse_unused(sensing, given, _KEYPOINTS_ONLY)
        image = {name: given[name] for name in _IMAGE_ONLY}
        return simulate_images(scheme, target, cTo, cdTo, **image, **kwargs)
    if sensing == "keypoints":
        from .perception import simulate_keypoints

        _refuse_unused(sensing, given, _IMAGE_ONLY)
        if scheme != "ibvs":
            raise ValueError(f"scheme: sensing='keypoints' runs 'ibvs', got '{scheme}'")
        if target is not None and not isinstance(target, _core.TexturedPlane):
            raise TypeError(
                f"target: sensing='keypoints' takes a TexturedPlane, got {type(target).__name__}"
            )
        keypoints = {name: given[name] for name in _KEYPOINTS_ONLY}
        return simulate_keypoints(cTo, cdTo, plane=target, **keypoints, **kwargs)
    raise ValueError(f"sensing: unknown '{sensing}'; valid: 'points', 'image', 'keypoints'")


def simulate_many(scheme, target, cTo, cdTo, seeds=None, threads=0, overrides=None, **kwargs):
    return _core.simulate_many(scheme, target, cTo, cdTo, seeds, threads, overrides, **kwargs)


simulate_many.__doc__ = _core.simulate_many.__doc__.split("\n", 2)[-1].rstrip() + "\n"
simulate_many.__signature__ = signature_from_doc(_core.simulate_many.__doc__)

_points = signature_from_doc(_core.simulate.__doc__)
_own = list(inspect.signature(simulate).parameters.values())[4:-1]  # sensing ... tolerance_px
simulate.__signature__ = _points.replace(parameters=[*_points.parameters.values(), *_own])
_SENSING = """sensing : {'points', 'image', 'keypoints'}, default 'points'
    How the run senses (see Notes): projected points (the C++ loop), rendered images, or
    keypoints of a textured plane.
image_target : imaging.DotTarget or imaging.MarkerTarget, optional
    sensing='image': what the images show; default dots at the target points (a MarkerTarget
    needs ``target`` = its ``model_points``).
dot_radius : float, optional
    sensing='image': radius of the default dots, metres; default 6% of the target's extent.
render_options : dict, optional
    sensing='image': passed to ``imaging.Renderer.render`` (blur, noise, gradient, clutter;
    the seed advances per image from `seed`).
detector : {'orb', 'akaze', 'sift'}, default 'orb'
    sensing='keypoints': the keypoint detector.
features : int, default 500
    sensing='keypoints': keypoints detected per image.
depth : {'homography', 'desired'}, default 'homography'
    sensing='keypoints': the depths in L, from the homography's plane or the desired ones.
redetect_below : int, default 40
    sensing='keypoints': the tracker re-detects when fewer points survive KLT.
tolerance_px : float, default 0.5
    sensing='keypoints': convergence when the RMS inlier error is below it, pixels.

The keywords of one sensing given to another with a value other than their default raise
ValueError naming them.
"""
_points_doc = (_core.simulate.__doc__ or "").split("\n", 2)[-1].rstrip()
simulate.__doc__ = (
    _points_doc.replace("\nReturns\n-------", _SENSING + "\nReturns\n-------", 1)
    + """

Notes
-----
Image sensing, the keyword ``sensing`` ({'points', 'image', 'keypoints'}, default 'points'):
'points' runs the C++ loop above on projected points (noise, quantization, rates, delay).
'image': each sample renders the true scene (``imaging.Renderer``, the camera's
distortion included), detects and tracks the dots or the marker (``imaging.DotTracker``,
``imaging.MarkerDetector``) and feeds the detected pixels to the task (``Servo``); a
detection failure ends the run with the status 'tracking_lost'. It takes the arguments of
``imaging.simulate_images`` (image_target, dot_radius, render_options, seed, ...) and
returns an ``imaging.ImageSimulationResult`` (the detected pixels next to the true ones).
'keypoints' (scheme 'ibvs', target a ``TexturedPlane`` or None for
``perception.keypoint_plane()``): keypoints detected, matched to the desired image and tracked
(``perception.simulate_keypoints``, whose arguments it takes), IBVS on the matched points;
returns a ``perception.KeypointSimulationResult``.
"""
)
