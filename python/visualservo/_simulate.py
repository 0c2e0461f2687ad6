"""``simulate``: the C++ closed loop on projected points, or a loop through rendered images."""

from __future__ import annotations

import inspect

from . import _core
from ._signatures import signature_from_doc
from .imaging.servo_loop import simulate_images

__all__ = ["simulate", "simulate_many"]


def simulate(scheme, target, cTo, cdTo, *, sensing: str = "points", **kwargs):
    if sensing == "points":
        return _core.simulate(scheme, target, cTo, cdTo, **kwargs)
    if sensing == "image":
        return simulate_images(scheme, target, cTo, cdTo, **kwargs)
    if sensing == "keypoints":
        from .perception import simulate_keypoints

        if scheme != "ibvs":
            raise ValueError(f"scheme: sensing='keypoints' runs 'ibvs', got '{scheme}'")
        if target is not None and not isinstance(target, _core.TexturedPlane):
            raise TypeError(
                f"target: sensing='keypoints' takes a TexturedPlane, got {type(target).__name__}"
            )
        return simulate_keypoints(cTo, cdTo, plane=target, **kwargs)
    raise ValueError(f"sensing: unknown '{sensing}'; valid: 'points', 'image', 'keypoints'")


def simulate_many(scheme, target, cTo, cdTo, seeds=None, threads=0, overrides=None, **kwargs):
    return _core.simulate_many(scheme, target, cTo, cdTo, seeds, threads, overrides, **kwargs)


simulate_many.__doc__ = _core.simulate_many.__doc__.split("\n", 2)[-1].rstrip() + "\n"
simulate_many.__signature__ = signature_from_doc(_core.simulate_many.__doc__)

_points = signature_from_doc(_core.simulate.__doc__)
simulate.__signature__ = _points.replace(
    parameters=[
        *_points.parameters.values(),
        inspect.Parameter(
            "sensing", inspect.Parameter.KEYWORD_ONLY, default="points", annotation="str"
        ),
    ]
)
_SENSING = """sensing : {'points', 'image', 'keypoints'}, default 'points'
    How the run senses (see Notes): projected points (the C++ loop), rendered images, or
    keypoints of a textured plane.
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
