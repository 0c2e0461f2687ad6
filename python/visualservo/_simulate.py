"""``simulate``: the C++ closed loop on projected points, or a loop through rendered images."""

from __future__ import annotations

from . import _core
from .imaging.servo_loop import simulate_images

__all__ = ["simulate"]


def simulate(scheme, target, cTo, cdTo, *, sensing: str = "points", **kwargs):
    if sensing == "points":
        return _core.simulate(scheme, target, cTo, cdTo, **kwargs)
    if sensing == "image":
        return simulate_images(scheme, target, cTo, cdTo, **kwargs)
    raise ValueError(f"sensing: unknown '{sensing}'; valid: 'points', 'image'")


simulate.__doc__ = (
    (_core.simulate.__doc__ or "").split("\n", 2)[-1].rstrip()
    + """

Notes
-----
Image sensing, the keyword ``sensing`` ({'points', 'image'}, default 'points'):
'points' runs the C++ loop above on projected points (noise, quantization, rates, delay).
'image': each sample renders the true scene (``imaging.Renderer``, the camera's
distortion included), detects and tracks the dots or the marker (``imaging.DotTracker``,
``imaging.MarkerDetector``) and feeds the detected pixels to the task (``Servo``); a
detection failure ends the run with the status 'tracking_lost'. It takes the arguments of
``imaging.simulate_images`` (image_target, dot_radius, render_options, seed, ...) and
returns an ``imaging.ImageSimulationResult`` (the detected pixels next to the true ones).
"""
)
