"""The runtime's benchmark rows print and return their figures."""

import _bench_runtime


def test_the_benchmark_prints_the_cost_of_a_cycle():
    lines = []
    figures = _bench_runtime.run(print_fn=lines.append, repeats=1, max_time=0.4)
    assert set(figures) == {
        "runtime_cycle_us",
        "runtime_cycle_recorded_us",
        "runtime_simulate_sample_us",
    }
    assert all(value > 0 for value in figures.values())
    assert "us per cycle" in lines[0]
