"""``visualservo calibrate``: intrinsics from board images, written for ``read_camera``."""

from __future__ import annotations

import json
import sys
from pathlib import Path

from ..calibration import write_camera
from ._intrinsics import calibrate_camera, plot_coverage


def run_calibrate(images, board, model, out) -> int:
    """Calibrate, write OUT/camera.yaml, OUT/calibration.json and OUT/coverage.{png,svg};
    print one line per image. Returns the exit code (2 when the calibration is refused)."""
    try:
        result = calibrate_camera(images, board, model=model)
    except ValueError as error:
        print(f"visualservo calibrate: error: {error}", file=sys.stderr)
        return 2
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    yaml = write_camera(result.camera, out / "camera.yaml")
    _, figures = plot_coverage(result, out / "coverage")
    K, dist, size = result.camera.to_opencv()
    summary = {
        "rms_px": result.rms_px,
        "image_size": list(size),
        "camera_matrix": K.tolist(),
        "distortion_coefficients": dist.tolist(),
        "per_image_rms_px": result.per_image_rms_px,
        "not_found": result.not_found,
    }
    (out / "calibration.json").write_text(json.dumps(summary, indent=2) + "\n")
    for name in result.names:
        if name in result.per_image_rms_px:
            print(f"{name}: {result.per_image_rms_px[name]:.3f} px")
        else:
            print(f"{name}: board not found (not used)")
    print(
        f"{result.camera!r}, RMS {result.rms_px:.3f} px over {len(result.per_image_rms_px)} "
        f"images; wrote {yaml}, {out / 'calibration.json'}, " + ", ".join(map(str, figures))
    )
    return 0
