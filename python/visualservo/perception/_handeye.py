"""Hand-eye calibration: eye-in-hand (eTc) and eye-to-hand (bTc), with OpenCV's linear methods
and a nonlinear refinement of the reprojection error over every view.

Eye-in-hand: the camera rides on the end effector and the target is fixed in the base,
``bTe_i eTc cTo_i = bTo`` for every view i. Eye-to-hand: the camera is fixed in the base and the
target rides on the end effector, ``bTc cTo_i = bTe_i eTo``. The robot poses bTe_i come from the
forward kinematics, the target poses cTo_i from the images (``solvePnP``, ``calibrate_camera``).

The linear estimate is ``cv2.calibrateHandEye`` (methods 'tsai', 'park', 'horaud', 'andreff',
'daniilidis') or ``cv2.calibrateRobotWorldHandEye`` ('shah', 'li'), which also gives the second
unknown (bTo or eTo; otherwise it is the rotation-averaged mean over the views). Given the
target's model points and their pixels in every view, a Levenberg-Marquardt refinement then
minimizes the reprojection error of all views over both unknowns (12 parameters; SE(3)
increments on the right, forward-difference Jacobian).

Relative motions whose rotation axes are all parallel (or too small rotations) leave the
translation along that axis unobservable: a ``DegenerateMotionWarning`` says so.
"""

from __future__ import annotations

import math
import warnings

import numpy as np

from .. import _checks, _core

__all__ = [
    "DegenerateMotionWarning",
    "HAND_EYE_METHODS",
    "HandEyeCalibration",
    "calibrate_hand_eye",
]

_LINEAR = ("tsai", "park", "horaud", "andreff", "daniilidis")
_ROBOT_WORLD = ("shah", "li")
HAND_EYE_METHODS = _LINEAR + _ROBOT_WORLD
SETUPS = ("eye_in_hand", "eye_to_hand")
# A view whose predicted pose puts a point at or behind the camera has no reprojection: the
# library's finite stand-in (docs/conventions.md, "Errors and statuses").
_NO_REPROJECTION = 1e300


class DegenerateMotionWarning(RuntimeWarning):
    """The robot motions do not determine the hand-eye transform well (parallel rotation
    axes, or rotations too small)."""


class HandEyeCalibration:
    """The outcome of `calibrate_hand_eye`.

    Attributes
    ----------
    setup : {'eye_in_hand', 'eye_to_hand'}
    X : numpy.ndarray, shape (4, 4)
        eTc (eye-in-hand) or bTc (eye-to-hand), metres.
    Y : numpy.ndarray, shape (4, 4)
        The target: bTo (eye-in-hand) or eTo (eye-to-hand).
    X_linear, Y_linear : numpy.ndarray, shape (4, 4)
        The linear method's estimate, before the refinement.
    method : str
    refined : bool
        True when the reprojection error was minimized (pixels given).
    per_view_rms_px : numpy.ndarray, shape (n,) or None
        RMS reprojection error of each view with X and Y, pixels (None without pixels).
    per_view_translation_m, per_view_rotation_rad : numpy.ndarray, shape (n,)
        Distance between each measured cTo_i and the one X and Y predict (m, rad).
    degenerate : bool
        True when the motions were found degenerate (a warning was issued).
    X_covariance : numpy.ndarray, shape (6, 6), or None
        Refined: the covariance of X's error as a right increment ``X_true = X exp(delta)``,
        delta = (v, omega) in m and rad, from the reprojection residuals (s^2 (J^t J)^-1 over
        both unknowns, s^2 the residuals' variance per coordinate, the X block). None when not
        refined.
    X_std_translation_m, X_std_rotation_rad : float or None
        The RMS size of that error's translation ||v|| and rotation ||omega||, sqrt of the
        trace of each 3 x 3 block (None when not refined).
    """

    def __init__(self, **fields):
        self.__dict__.update(fields)

    @property
    def eTc(self) -> np.ndarray:
        """eTc of an eye-in-hand calibration."""
        if self.setup != "eye_in_hand":
            raise ValueError("setup: an eye-to-hand calibration has bTc, not eTc")
        return self.X

    @property
    def bTc(self) -> np.ndarray:
        """bTc of an eye-to-hand calibration."""
        if self.setup != "eye_to_hand":
            raise ValueError("setup: an eye-in-hand calibration has eTc, not bTc")
        return self.X

    def campaign_levels(self, k=3.0) -> dict:
        """Sizes of a campaign's hand-eye perturbations that this calibration's residual
        uncertainty covers: {'hand_eye_translation': m, 'hand_eye_rotation': deg}.

        `k` times the RMS error sizes (``X_std_translation_m``, ``X_std_rotation_rad``): the
        campaign moves the controller's eTc by ``eTc @ error`` with an error of exactly the
        level's size in a random direction, the parametrization of ``X_covariance``.

        Parameters
        ----------
        k : float, default 3.0
            Positive multiple of the RMS error sizes (3: a 3-sigma level).

        Raises
        ------
        ValueError
            Not refined (no pixels were given: named 'pixels'), or `k` not > 0.
        """
        if self.X_covariance is None:
            raise ValueError(
                "pixels: this calibration was not refined (give pixels, object_points and "
                "camera), so it has no uncertainty to size a perturbation with"
            )
        k = _checks.real_number(k, "k", minimum=0.0, strict=True)
        return {
            "hand_eye_translation": k * self.X_std_translation_m,
            "hand_eye_rotation": math.degrees(k * self.X_std_rotation_rad),
        }

    def __repr__(self) -> str:
        name = "eTc" if self.setup == "eye_in_hand" else "bTc"
        rms = (
            "None"
            if self.per_view_rms_px is None
            else f"{float(np.sqrt(np.mean(self.per_view_rms_px**2))):.3g} px"
        )
        return (
            f"HandEyeCalibration(setup='{self.setup}', method='{self.method}', "
            f"refined={self.refined}, {name} t={np.round(self.X[:3, 3], 4).tolist()} m, "
            f"rms={rms}, views={len(self.per_view_translation_m)})"
        )


def _poses(value, name):
    if isinstance(value, np.ndarray) and value.ndim == 3:
        items = list(value)
    else:
        try:
            items = list(value)
        except TypeError:
            raise TypeError(f"{name}: expected a sequence of (4, 4) poses") from None
    return [_checks.pose(T, f"{name}[{k}]") for k, T in enumerate(items)]


def _rotation_mean(rotations):
    U, _, Vt = np.linalg.svd(np.sum(rotations, axis=0))
    return U @ np.diag([1.0, 1.0, np.linalg.det(U @ Vt)]) @ Vt


def _mean_pose(poses):
    T = np.eye(4)
    T[:3, :3] = _rotation_mean([P[:3, :3] for P in poses])
    T[:3, 3] = np.mean([P[:3, 3] for P in poses], axis=0)
    return T


_MIN_ANGLE = math.radians(2.0)
_MIN_SPREAD = math.radians(5.0)


def motion_degeneracy(bTe, min_angle=_MIN_ANGLE, min_spread=_MIN_SPREAD):
    """Why the relative motions of `bTe` are degenerate, or None.

    Among the relative rotations eiRej of every pair of views, those above `min_angle` give
    rotation axes; with fewer than two, or with every axis within `min_spread` of one line
    (the second singular value of the stacked axes below sin(min_spread) times the first),
    the hand-eye problem is ill-posed.
    """
    axes = []
    for i in range(len(bTe)):
        for j in range(i + 1, len(bTe)):
            R = bTe[i][:3, :3].T @ bTe[j][:3, :3]
            w = np.asarray(_core.thetau(R))
            angle = float(np.linalg.norm(w))
            if angle > min_angle:
                axes.append(w / angle)
    if len(axes) < 2:
        return f"fewer than 2 relative rotations above {math.degrees(min_angle):.1f} deg"
    s = np.linalg.svd(np.array(axes), compute_uv=False)
    if s[1] < math.sin(min_spread) * s[0]:
        return (
            "every relative rotation is about nearly parallel axes (within "
            f"{math.degrees(min_spread):.0f} deg): the translation along them is unobservable"
        )
    return None


def _linear(setup, method, bTe, cTo):
    import cv2

    if method in _LINEAR:
        flag = getattr(cv2, f"CALIB_HAND_EYE_{method.upper()}")
        robot = bTe if setup == "eye_in_hand" else [_core.inverse(T) for T in bTe]
        R, t = cv2.calibrateHandEye(
            [T[:3, :3] for T in robot],
            [T[:3, 3].reshape(3, 1) for T in robot],
            [T[:3, :3] for T in cTo],
            [T[:3, 3].reshape(3, 1) for T in cTo],
            method=flag,
        )
        X = np.eye(4)
        X[:3, :3], X[:3, 3] = R, np.ravel(t)
        if setup == "eye_in_hand":
            Y = _mean_pose([B @ X @ C for B, C in zip(bTe, cTo)])  # bTo
        else:
            Y = _mean_pose([_core.inverse(B) @ X @ C for B, C in zip(bTe, cTo)])  # eTo
        return X, Y
    flag = getattr(cv2, f"CALIB_ROBOT_WORLD_HAND_EYE_{method.upper()}")
    if setup == "eye_in_hand":  # cTo_i oTb = cTe eTb_i
        A = cTo
        B = [_core.inverse(T) for T in bTe]
    else:  # oTc_i cTb = oTe eTb_i
        A = [_core.inverse(T) for T in cTo]
        B = [_core.inverse(T) for T in bTe]
    Rx, tx, Rz, tz = cv2.calibrateRobotWorldHandEye(
        [T[:3, :3] for T in A],
        [T[:3, 3].reshape(3, 1) for T in A],
        [T[:3, :3] for T in B],
        [T[:3, 3].reshape(3, 1) for T in B],
        method=flag,
    )
    W = np.eye(4)
    W[:3, :3], W[:3, 3] = Rx, np.ravel(tx)
    Z = np.eye(4)
    Z[:3, :3], Z[:3, 3] = Rz, np.ravel(tz)
    if setup == "eye_in_hand":  # W = oTb, Z = cTe
        return _core.inverse(Z), _core.inverse(W)
    return _core.inverse(W), _core.inverse(Z)  # W = cTb, Z = oTe


def _predicted(setup, X, Y, bTe_i):
    """cTo of view i from the unknowns."""
    if setup == "eye_in_hand":  # cTo = cTe eTb bTo
        return _core.inverse(X) @ _core.inverse(bTe_i) @ Y
    return _core.inverse(X) @ bTe_i @ Y  # cTo = cTb bTe eTo


def _reprojection(setup, X, Y, bTe, points, pixels, camera):
    out = []
    for B, P, p in zip(bTe, points, pixels):
        T = _predicted(setup, X, Y, B)
        pc = P @ T[:3, :3].T + T[:3, 3]
        if np.any(pc[:, 2] <= 0.0):
            return None
        out.append((np.asarray(camera.project(pc)) - p).ravel())
    return np.concatenate(out)


def _refine(setup, X, Y, bTe, points, pixels, camera, iterations=50):
    def update(X, Y, delta):
        return X @ _core.exp_twist(delta[:6], 1.0), Y @ _core.exp_twist(delta[6:], 1.0)

    r = _reprojection(setup, X, Y, bTe, points, pixels, camera)
    if r is None:
        return X, Y, False
    cost = float(r @ r)
    mu = 1e-3
    h = 1e-7
    for _ in range(iterations):
        J = np.empty((r.size, 12))
        for k in range(12):
            d = np.zeros(12)
            d[k] = h
            rk = _reprojection(setup, *update(X, Y, d), bTe, points, pixels, camera)
            if rk is None:
                return X, Y, True
            J[:, k] = (rk - r) / h
        A = J.T @ J
        g = J.T @ r
        improved = False
        for _ in range(10):
            delta = -np.linalg.solve(A + mu * np.diag(np.diag(A) + 1e-12), g)
            X2, Y2 = update(X, Y, delta)
            r2 = _reprojection(setup, X2, Y2, bTe, points, pixels, camera)
            if r2 is not None and float(r2 @ r2) < cost:
                X, Y, r, improved = X2, Y2, r2, True
                step_small = np.max(np.abs(delta)) < 1e-12
                new_cost = float(r2 @ r2)
                converged = cost - new_cost < 1e-12 * cost or step_small
                cost = new_cost
                mu = max(mu / 10.0, 1e-12)
                break
            mu *= 10.0
        if not improved or converged:
            break
    return X, Y, True


def _covariance(setup, X, Y, bTe, points, pixels, camera, h=1e-7):
    """s^2 (J^t J)^-1 (12, 12) at (X, Y) of the right increments of X and Y, or None."""
    r = _reprojection(setup, X, Y, bTe, points, pixels, camera)
    if r is None or r.size <= 12:
        return None
    J = np.empty((r.size, 12))
    for k in range(12):
        d = np.zeros(12)
        d[k] = h
        Xk, Yk = X @ _core.exp_twist(d[:6], 1.0), Y @ _core.exp_twist(d[6:], 1.0)
        rk = _reprojection(setup, Xk, Yk, bTe, points, pixels, camera)
        if rk is None:
            return None
        J[:, k] = (rk - r) / h
    s2 = float(r @ r) / (r.size - 12)
    try:
        return s2 * np.linalg.inv(J.T @ J)
    except np.linalg.LinAlgError:
        return None


def calibrate_hand_eye(
    bTe,
    cTo,
    *,
    setup="eye_in_hand",
    method="tsai",
    object_points=None,
    pixels=None,
    camera=None,
):
    """Hand-eye calibration from robot poses and target poses.

    Parameters
    ----------
    bTe : sequence of array_like, shape (n, 4, 4)
        End-effector poses in the base frame (forward kinematics), metres; n >= 3.
    cTo : sequence of array_like, shape (n, 4, 4)
        Target poses in the camera frame at the same instants.
    setup : {'eye_in_hand', 'eye_to_hand'}, default 'eye_in_hand'
    method : {'tsai', 'park', 'horaud', 'andreff', 'daniilidis', 'shah', 'li'}, default 'tsai'
        The linear method (``cv2.calibrateHandEye`` for the first five,
        ``cv2.calibrateRobotWorldHandEye`` for 'shah' and 'li').
    object_points : array_like, shape (m, 3), or a sequence of n such arrays, optional
        The target's points in its frame o, metres (one set for every view, or one per view).
    pixels : sequence of n array_like, shape (m_i, 2), optional
        Their measured pixels in each view (as the image shows them). With `object_points` and
        `camera`: the estimate is refined on the reprojection error of all views.
    camera : Camera, optional

    Returns
    -------
    HandEyeCalibration

    Raises
    ------
    ValueError
        Fewer than 3 views, bTe and cTo of different lengths, bad poses (named with their
        index), unknown setup or method, pixels without object points or camera, or mismatched
        point counts.

    Warns
    -----
    DegenerateMotionWarning
        Relative rotations about parallel axes (or too small).
    """
    if setup not in SETUPS:
        raise ValueError(f"setup: unknown '{setup}'; valid: " + ", ".join(SETUPS))
    if method not in HAND_EYE_METHODS:
        raise ValueError(f"method: unknown '{method}'; valid: " + ", ".join(HAND_EYE_METHODS))
    bTe = _poses(bTe, "bTe")
    cTo = _poses(cTo, "cTo")
    if len(bTe) < 3:
        raise ValueError(f"bTe: {len(bTe)} poses, at least 3 are needed")
    if len(cTo) != len(bTe):
        raise ValueError(f"cTo: {len(cTo)} poses for {len(bTe)} robot poses bTe")
    n = len(bTe)
    points = view_pixels = None
    if pixels is not None:
        if object_points is None or camera is None:
            raise ValueError("pixels: the refinement needs object_points and camera too")
        if not isinstance(camera, _core.Camera):
            raise TypeError(f"camera: expected a Camera, got {type(camera).__name__}")
        view_pixels = [
            _checks.real_array(p, f"pixels[{k}]", (None, 2)) for k, p in enumerate(pixels)
        ]
        if len(view_pixels) != n:
            raise ValueError(f"pixels: {len(view_pixels)} views for {n} poses")
        if isinstance(object_points, np.ndarray) or (
            len(object_points) and np.ndim(object_points[0]) == 1
        ):
            shared = _checks.real_array(object_points, "object_points", (None, 3))
            points = [shared] * n
        else:
            points = [
                _checks.real_array(P, f"object_points[{k}]", (None, 3))
                for k, P in enumerate(object_points)
            ]
        for k, (P, p) in enumerate(zip(points, view_pixels)):
            if len(P) != len(p) or len(P) < 3:
                raise ValueError(
                    f"pixels[{k}]: {len(p)} pixels for {len(P)} object points (>= 3 needed)"
                )
    reason = motion_degeneracy(bTe)
    if reason is not None:
        warnings.warn(
            f"bTe: degenerate robot motions, {reason}; add views rotating about other axes",
            DegenerateMotionWarning,
            stacklevel=2,
        )
    X0, Y0 = _linear(setup, method, bTe, cTo)
    if not (np.all(np.isfinite(X0)) and np.all(np.isfinite(Y0))):
        raise ValueError("bTe, cTo: the linear method gives no finite solution (degenerate data)")
    X, Y, refined = X0, Y0, False
    if points is not None:
        X, Y, refined = _refine(setup, X0, Y0, bTe, points, view_pixels, camera)
    rms = None
    if points is not None:
        rms = []
        for B, P, p in zip(bTe, points, view_pixels):
            T = _predicted(setup, X, Y, B)
            pc = P @ T[:3, :3].T + T[:3, 3]
            if np.any(pc[:, 2] <= 0):
                rms.append(_NO_REPROJECTION)
                continue
            d = np.asarray(camera.project(pc)) - p
            rms.append(float(np.sqrt(np.mean(np.sum(d**2, axis=1)))))
        rms = np.array(rms)
    covariance = None
    if refined:
        full = _covariance(setup, X, Y, bTe, points, view_pixels, camera)
        if full is not None and np.all(np.isfinite(full)):
            covariance = full[:6, :6]
    dt, dr = [], []
    for B, C in zip(bTe, cTo):
        D = C @ _core.inverse(_predicted(setup, X, Y, B))
        dt.append(float(np.linalg.norm(D[:3, 3])))
        dr.append(float(np.linalg.norm(_core.thetau(D[:3, :3]))))
    return HandEyeCalibration(
        setup=setup,
        method=method,
        X=X,
        Y=Y,
        X_linear=X0,
        Y_linear=Y0,
        refined=refined,
        per_view_rms_px=rms,
        per_view_translation_m=np.array(dt),
        per_view_rotation_rad=np.array(dr),
        degenerate=reason is not None,
        X_covariance=covariance,
        X_std_translation_m=None
        if covariance is None
        else float(np.sqrt(np.trace(covariance[:3, :3]))),
        X_std_rotation_rad=None
        if covariance is None
        else float(np.sqrt(np.trace(covariance[3:, 3:]))),
    )
