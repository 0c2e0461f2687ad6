"""Point models of targets in the object frame, each centred on its centroid.

Every function returns a float64 array of shape (n, 3) in metres. For all of them the matrix
M = sum [p_i]x^2 of eq. (19) is diagonal, the condition of the paper's exact screw, eq. (20).
Any user (n, 3) array of points is a target too.
"""

from . import _core

tetrahedron = _core.targets.tetrahedron
square = _core.targets.square
cube = _core.targets.cube

__all__ = ["cube", "square", "tetrahedron"]
