"""Point models of targets in the object frame, each centred on its centroid.

Every function returns a float64 array of shape (n, 3) in metres. For all of them the matrix
M = sum [p_i]x^2 of eq. (19) is diagonal. The paper's exact screw, eq. (20), needs more: its
derivation (eqs. 51-53) uses sum p_i p_i^t = alpha I, which holds for the tetrahedron and the
cube but not for the square (sum p_i p_i^t = diag(c, c, 0)); for the square eq. (20) is exact
only for rotations about its normal or about an axis in its plane (see
``visualservo.is_isotropic_target``). Any user (n, 3) array of points is a target too.
"""

from . import _core

tetrahedron = _core.targets.tetrahedron
square = _core.targets.square
cube = _core.targets.cube

__all__ = ["cube", "square", "tetrahedron"]
