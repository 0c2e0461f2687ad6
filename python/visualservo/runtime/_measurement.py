"""Measurements between the sensor, the detector and the servo: detection, copies, feeding.

A measurement is what ``Servo.update`` takes: an array (pixels (n, 2), or a pose (4, 4)), a
tuple of arrays (pixels, depths) or a dict of arrays given as keywords (``pixels=``,
``depths=``, ``cTo=``, ...). The runtime copies it as float64 arrays, so that what it records
is exactly what the servo was fed.
"""

from __future__ import annotations

import numpy as np

__all__ = ["copy_measurement", "detect", "update_servo"]


class TrackingLost(Exception):
    """The detector found nothing in the frame (its result was None or not valid)."""


def detect(detector, frame):
    """The measurement in `frame`: the frame itself without a detector, else the detector's.

    The detector is a callable ``detector(frame)``, or an object with ``track(frame)`` (as
    ``imaging.DotTracker``) or ``detect(frame)`` (as ``imaging.MarkerDetector``). A result with
    a ``valid`` attribute (``DotDetection``, ``MarkerDetection``) gives its ``pixels``; a
    result None or not valid raises TrackingLost.
    """
    if detector is None:
        return frame
    if hasattr(detector, "track"):
        result = detector.track(frame)
    elif hasattr(detector, "detect"):
        result = detector.detect(frame)
    else:
        result = detector(frame)
    if result is None:
        raise TrackingLost("the detector returned None")
    if hasattr(result, "valid"):
        if not result.valid:
            raise TrackingLost(f"the detector lost the target ({getattr(result, 'state', '')})")
        return result.pixels
    return result


def _array(value, name: str) -> np.ndarray:
    a = np.asarray(value)
    if a.dtype.kind not in "fiub":
        raise ValueError(f"measurement: '{name}' is not an array of real numbers ({a.dtype})")
    return np.array(a, dtype=np.float64)


def copy_measurement(measurement):
    """A float64 copy of a measurement (array, tuple of arrays or dict of arrays)."""
    if isinstance(measurement, dict):
        return {str(k): _array(v, str(k)) for k, v in measurement.items()}
    if isinstance(measurement, tuple):
        return tuple(_array(v, str(i)) for i, v in enumerate(measurement))
    if hasattr(measurement, "A") and not isinstance(measurement, np.ndarray):
        measurement = measurement.A  # a pose object such as spatialmath's SE3
    return _array(measurement, "measurement")


def update_servo(servo, measurement, t: float, *, eJe=None, q=None, bTe=None):
    """``servo.update`` with the measurement and the robot state of one cycle."""
    extra = {}
    if eJe is not None:
        extra["eJe"] = eJe
        extra["q"] = q
    if bTe is not None:
        extra["bTe"] = bTe
    if isinstance(measurement, dict):
        return servo.update(t=t, **extra, **measurement)
    return servo.update(measurement, t=t, **extra)


def measured_pixels(measurement):
    """The (n, 2) pixels of a measurement, or None if it has none."""
    if isinstance(measurement, dict):
        measurement = measurement.get("pixels")
    elif isinstance(measurement, tuple):
        measurement = measurement[0] if measurement else None
    if isinstance(measurement, np.ndarray) and measurement.ndim == 2 and measurement.shape[1] == 2:
        return measurement
    return None
