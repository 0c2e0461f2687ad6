"""One colour per scheme, shared by every figure of the package (scoreboard, sweeps, campaigns).

The colours are fixed by name, so a scheme keeps its colour whichever subset a figure shows:
the families share a hue (image points in blues, 3D and pose schemes in greens and teals,
stereo in purples, the other image features in oranges, reds and browns). A name without an
entry (a scheme added later) gets a colour of matplotlib's "tab20" chosen from a hash of the
name, the same in every figure and every run.
"""

from __future__ import annotations

import zlib

__all__ = ["SCHEME_COLORS", "SCHEME_MARKERS", "scheme_color", "scheme_marker"]

#: {scheme: colour (hex)}; the ':desired' / ':mean' variants are lighter shades of their scheme.
SCHEME_COLORS = {
    "ibvs": "#1f77b4",
    "ibvs:current": "#1f77b4",
    "ibvs:desired": "#6baed6",
    "ibvs:mean": "#08306b",
    "ibvs_depth": "#17becf",
    "points3d": "#2ca02c",
    "pose_fp": "#d62728",
    "pbvs": "#ff7f0e",
    "pbvs_object": "#bcbd22",
    "2.5d": "#8c564b",
    "stereo_ibvs": "#9467bd",
    "stereo_ibvs:desired": "#c5b0d5",
    "stereo_ibvs:mean": "#54278f",
    "stereo_disparity": "#e377c2",
    "moments": "#7f7f7f",
    "polar": "#006d2c",
    "partitioned": "#a50f15",
    "lines": "#fdae6b",
    "ellipses": "#41ab5d",
    "photometric": "#000000",
}

#: {scheme: matplotlib marker}: a second cue beside the colour (greyscale prints, overlaps).
SCHEME_MARKERS = {
    "ibvs": "o",
    "ibvs:desired": "o",
    "ibvs:mean": "o",
    "ibvs_depth": "s",
    "points3d": "^",
    "pose_fp": "D",
    "pbvs": "v",
    "pbvs_object": "<",
    "2.5d": ">",
    "stereo_ibvs": "P",
    "stereo_disparity": "X",
    "moments": "*",
    "polar": "h",
    "partitioned": "p",
    "lines": "1",
    "ellipses": "2",
    "photometric": "d",
}

_TAB20 = (
    "#1f77b4 #aec7e8 #ff7f0e #ffbb78 #2ca02c #98df8a #d62728 #ff9896 #9467bd #c5b0d5 "
    "#8c564b #c49c94 #e377c2 #f7b6d2 #7f7f7f #c7c7c7 #bcbd22 #dbdb8d #17becf #9edae5"
).split()


def scheme_color(name: str) -> str:
    """The colour (hex string) of scheme `name`; for a scheme of a figure's label such as
    'pose_fp (converged)', the colour of its first word.

    Raises
    ------
    TypeError
        `name` not a str.
    """
    if not isinstance(name, str):
        raise TypeError(f"name: must be a str, not {type(name).__name__}")
    key = name.split(" ")[0]
    if key in SCHEME_COLORS:
        return SCHEME_COLORS[key]
    return _TAB20[zlib.crc32(key.encode()) % len(_TAB20)]


def scheme_marker(name: str) -> str:
    """The marker of scheme `name` ('o' for a scheme without an entry)."""
    if not isinstance(name, str):
        raise TypeError(f"name: must be a str, not {type(name).__name__}")
    return SCHEME_MARKERS.get(name.split(" ")[0], "o")
