"""
Point models of targets, centred on their centroid.
"""

from __future__ import annotations

import typing

import numpy
import numpy.typing

__all__: list[str] = ["circle", "circle_pair", "cube", "square", "square_lines", "tetrahedron"]

def circle(
    radius: typing.SupportsFloat | typing.SupportsIndex,
) -> numpy.typing.NDArray[numpy.float64]:
    """
    A circle of radius `radius` centred at the origin of the object frame in the plane z = 0:
    one row (0, 0, 0, 0, 0, 1, radius).

    Parameters
    ----------
    radius : float
        Metres (> 0).
    """

def circle_pair(
    radius: typing.SupportsFloat | typing.SupportsIndex = 0.03,
    spacing: typing.SupportsFloat | typing.SupportsIndex = 0.12,
    tilt: typing.SupportsFloat | typing.SupportsIndex = 0.0,
) -> numpy.typing.NDArray[numpy.float64]:
    """
    Two circles (2, 7) in the object frame, centres `spacing` apart on the x axis: radius
    `radius` at (-spacing/2, 0, 0) with normal e_z, radius 0.8 `radius` at (spacing/2, 0, 0)
    with its normal turned by `tilt` (rad) about x. In general position (unequal radii) the pair
    controls all 6 DOF; one circle leaves the rotation about its normal free.

    Parameters
    ----------
    radius : float, default 0.03
        Radius of the first circle, metres (> 0).
    spacing : float, default 0.12
        Distance between the two centres, metres (> 0).
    tilt : float, default 0.0
        Rotation of the second circle's normal about x, rad.
    """

def cube(edge: typing.SupportsFloat | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.float64]:
    """
    The 8 corners of a cube of edge length `edge`, (+-edge/2, +-edge/2, +-edge/2).

    Parameters
    ----------
    edge : float
        Edge length, metres (> 0).
    """

def square(
    side: typing.SupportsFloat | typing.SupportsIndex, center: bool = False
) -> numpy.typing.NDArray[numpy.float64]:
    """
    The 4 corners of a square of side `side` in the plane z = 0, counter-clockwise from
    (-side/2, -side/2, 0); with `center`, a 5th point at the origin (the paper's stereo target).

    Parameters
    ----------
    side : float
        Side length, metres (> 0).
    center : bool, default False
        Add the origin as a 5th point.
    """

def square_lines(
    side: typing.SupportsFloat | typing.SupportsIndex,
) -> numpy.typing.NDArray[numpy.float64]:
    """
    The 4 edges of the square of side `side` in the plane z = 0 (the corners of square(side)),
    counter-clockwise: rows (corner i, corner i+1).

    Parameters
    ----------
    side : float
        Side length, metres (> 0).
    """

def tetrahedron(
    edge: typing.SupportsFloat | typing.SupportsIndex,
) -> numpy.typing.NDArray[numpy.float64]:
    """
    The 4 vertices of a regular tetrahedron with edge length `edge`: alternate corners of the
    cube [-a, a]^3, a = edge / (2 sqrt 2): (a, a, a), (a, -a, -a), (-a, a, -a), (-a, -a, a).

    Parameters
    ----------
    edge : float
        Edge length, metres (> 0).
    """
