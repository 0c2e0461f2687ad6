"""The photometric figure of the bench is timed from Python where the C++ benchmarks are not
built (an installed wheel has no visualservo._bench)."""

import _bench_features


def test_photometric_figures_without_the_cpp_benchmarks(monkeypatch):
    # An installed wheel has no visualservo._bench: the figure is timed from Python.
    monkeypatch.setattr(_bench_features, "_bench", None)
    rates = _bench_features.photometric_rates(repeats=1)
    assert list(rates) == ["simulate_photometric (Python call)"]
    (us,) = rates.values()
    assert 0.0 < us < 1e6
