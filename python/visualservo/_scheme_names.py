"""The classic suite's scheme names and default options, below ``visualservo.tasks`` and its
platforms (``visualservo.sim._suite_platform``), so that neither imports the other."""

from __future__ import annotations

from . import _core as core

#: Defaults of every benchmark run (ours): gain 0.5 1/s, 25 Hz control, 30 s, no noise, the
#: default tolerances of `simulate` (0.1 mm, 0.01 deg), true 3D data.
DEFAULT_OPTIONS = {"gain": 0.5, "dt": 0.04, "max_time": 30.0}


def parse_scheme(name: str) -> tuple:
    """('ibvs', {'interaction': 'desired'}) from 'ibvs:desired'; (name, {}) otherwise.

    Raises
    ------
    ValueError
        For an unknown scheme or interaction choice (naming ``scheme``).
    """
    if not isinstance(name, str):
        raise TypeError(f"scheme: must be a str, not {type(name).__name__}")
    base, _, choice = name.partition(":")
    valid = core_scheme_names()
    if base not in valid:
        raise ValueError(f"scheme: unknown scheme '{name}'; valid: {', '.join(valid)}")
    if not choice:
        return base, {}
    takes = [t.name for t in core.schemes() if t.simulated and t.interaction]
    if base not in takes or choice not in ("current", "desired", "mean"):
        raise ValueError(
            f"scheme: '{name}': only {', '.join(takes)} take ':current', ':desired' or ':mean'"
        )
    return base, {"interaction": choice}


def core_scheme_names() -> tuple:
    """The scheme names of `visualservo.simulate`: the registry's (`visualservo.schemes`)
    schemes with ``simulated``, in its order."""
    return tuple(t.name for t in core.schemes() if t.simulated)
