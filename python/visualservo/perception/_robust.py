"""M-estimator weights for the robust law v = -lambda (W L)^+ W e.

The residuals are standardized by a robust scale, the median absolute deviation (MAD) about
the median, sigma = 1.4826 median(|r - median(r)|) (1.4826 makes it the standard deviation of
Gaussian residuals), floored at ``min_scale`` so that converged, noiseless residuals do not turn
every small deviation into an outlier. With u = (r - median(r)) / sigma:

- Huber (k = 1.345): w = 1 for |u| <= k, k / |u| beyond;
- Tukey's biweight (c = 4.6851): w = (1 - (u / c)^2)^2 for |u| < c, 0 beyond.

Both constants give 95 % efficiency on Gaussian residuals. For image points each point's weight
is the smaller of its u and v weights, applied to both of its rows.
"""

from __future__ import annotations

import numpy as np

from .. import _checks

__all__ = ["ROBUST_METHODS", "huber_weights", "mad_scale", "point_weights", "tukey_weights"]

ROBUST_METHODS = ("huber", "tukey")
HUBER_K = 1.345
TUKEY_C = 4.6851
_MAD_TO_SIGMA = 1.482602218505602  # 1 / Phi^-1(3/4)


def mad_scale(residuals, min_scale=0.0) -> float:
    """Robust scale of `residuals` (n,): ``max(1.4826 median(|r - median(r)|), min_scale)``.

    Parameters
    ----------
    residuals : array_like, shape (n,)
        Residuals r, in their own unit (the scale is returned in the same unit).
    min_scale : float, default 0.0
        Floor of the returned scale, same unit as `residuals`; non-negative.

    Raises
    ------
    ValueError
        Empty, NaN or inf residuals, or a negative min_scale.
    """
    r = _checks.real_array(residuals, "residuals", (None,))
    if r.size == 0:
        raise ValueError("residuals: empty")
    min_scale = _checks.real_number(min_scale, "min_scale", minimum=0.0)
    return max(_MAD_TO_SIGMA * float(np.median(np.abs(r - np.median(r)))), min_scale)


def _standardized(residuals, scale, min_scale):
    r = _checks.real_array(residuals, "residuals", (None,))
    if r.size == 0:
        raise ValueError("residuals: empty")
    if scale is None:
        scale = mad_scale(r, min_scale)
    scale = _checks.real_number(scale, "scale", minimum=0.0)
    centred = r - np.median(r)
    if scale == 0.0:  # every residual equal to the median: all weights 1, others are outliers
        return np.where(centred == 0.0, 0.0, np.inf)
    return centred / scale


def huber_weights(residuals, scale=None, k=HUBER_K, min_scale=0.0) -> np.ndarray:
    """Huber weights (n,) in (0, 1] of `residuals` (n,) (scale: given, or the MAD's).

    Parameters
    ----------
    residuals : array_like, shape (n,)
        Residuals r, in their own unit; standardized as u = (r - median(r)) / scale.
    scale : float, optional
        Non-negative scale, same unit as `residuals`; None (default) uses
        ``mad_scale(residuals, min_scale)``.
    k : float, default 1.345
        Huber threshold on ``|u|``, positive: w = 1 for ``|u| <= k``, ``k / |u|`` beyond.
    min_scale : float, default 0.0
        Floor of the MAD scale when `scale` is None, same unit as `residuals`.
    """
    k = _checks.real_number(k, "k", minimum=0.0, strict=True)
    u = np.abs(_standardized(residuals, scale, min_scale))
    with np.errstate(divide="ignore"):
        return np.where(u <= k, 1.0, k / np.maximum(u, k))


def tukey_weights(residuals, scale=None, c=TUKEY_C, min_scale=0.0) -> np.ndarray:
    """Tukey biweight weights (n,) in [0, 1] of `residuals` (n,) (scale: given, or the MAD's).

    Parameters
    ----------
    residuals : array_like, shape (n,)
        Residuals r, in their own unit; standardized as u = (r - median(r)) / scale.
    scale : float, optional
        Non-negative scale, same unit as `residuals`; None (default) uses
        ``mad_scale(residuals, min_scale)``.
    c : float, default 4.6851
        Tukey cut-off on ``|u|``, positive: w = (1 - (u / c)^2)^2 for ``|u| < c``, 0 beyond.
    min_scale : float, default 0.0
        Floor of the MAD scale when `scale` is None, same unit as `residuals`.
    """
    c = _checks.real_number(c, "c", minimum=0.0, strict=True)
    u = np.abs(_standardized(residuals, scale, min_scale))
    return np.where(u < c, (1.0 - np.minimum(u / c, 1.0) ** 2) ** 2, 0.0)


def point_weights(errors, method="tukey", min_scale=1.0) -> np.ndarray:
    """Per-point weights (k,) of image-point errors (k, 2) (pixels).

    Each coordinate (u, then v) is weighted on its own MAD scale (floored at `min_scale`
    pixels); a point's weight is the smaller of its two.

    Parameters
    ----------
    errors : array_like, shape (k, 2)
        e_i = s_i - s*_i, pixels.
    method : {'huber', 'tukey'}
    min_scale : float, default 1.0
        Pixels: the smallest scale (the pixel noise the matches have anyway).
    """
    e = _checks.real_array(errors, "errors", (None, 2))
    if len(e) == 0:
        raise ValueError("errors: empty")
    if method == "huber":
        f = huber_weights
    elif method == "tukey":
        f = tukey_weights
    else:
        raise ValueError(f"method: unknown '{method}'; valid: " + ", ".join(ROBUST_METHODS))
    return np.minimum(f(e[:, 0], min_scale=min_scale), f(e[:, 1], min_scale=min_scale))
