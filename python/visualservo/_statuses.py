"""Counting run statuses and their success rates: the one helper of the reproduction tables and
the campaign summaries."""

from __future__ import annotations

import math

from . import _checks

_Z95 = 1.959963984540054  # the 97.5th percentile of the standard normal distribution


def status_counts(statuses) -> dict:
    """{status: count} in order of first appearance."""
    statuses = list(statuses)
    return {s: statuses.count(s) for s in dict.fromkeys(statuses)}


def status_text(counts: dict, separator: str = "|") -> str:
    """'status:count' joined by `separator` (the ``statuses`` column of the sweep tables; the
    campaign summaries use ', ', which a markdown table cell can hold)."""
    return separator.join(f"{s}:{n}" for s, n in counts.items())


def wilson_interval(successes: int, n: int, z: float = _Z95) -> tuple:
    """Wilson score interval (low, high) of a success rate (95% for the default z).

    ``(p + z^2/2n -+ z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n)`` with p = successes / n
    (Wilson 1927): unlike the normal approximation it stays inside [0, 1] and is informative at
    0 and n successes. (0, 1), the uninformative interval, for n = 0 (never NaN).

    Parameters
    ----------
    successes : int
        Number of successes, 0 <= successes <= n.
    n : int
        Number of trials, non-negative.
    z : float, default 1.959964
        Positive standard-normal quantile of the two-sided level (1.96 for 95 %).
    """
    successes = _checks.integer(successes, "successes")
    n = _checks.integer(n, "n")
    z = _checks.real_number(z, "z", minimum=0.0, strict=True)
    if n < 0 or successes < 0 or successes > n:
        raise ValueError(f"successes, n: need 0 <= successes <= n, got {successes}, {n}")
    if n == 0:
        return (0.0, 1.0)
    p = successes / n
    z2 = z * z
    centre = p + z2 / (2 * n)
    half = z * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n))
    scale = 1 + z2 / n
    return (max(0.0, (centre - half) / scale), min(1.0, (centre + half) / scale))
