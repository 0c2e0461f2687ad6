"""The campaign rows of benchmarks/python/bench.py: the million-run plumbing on a small campaign."""

import _bench_campaign


def test_the_million_run_benchmark_streams_every_run_in_a_child_process():
    # The plumbing of `bench.py --million` on a small campaign (its figures are
    # printed by the benchmark, not asserted): every run is a row of the Parquet files.
    lines = []
    figures = _bench_campaign.million_figures(runs=300, print_fn=lines.append)
    assert figures["campaign/million/rows"] == 300
    assert figures["campaign/million/chunks"] == 1
    assert figures["campaign/million/peak_rss_mb"] >= figures["campaign/million/rss_before_mb"]
    assert any("300 4-point IBVS runs streamed to Parquet" in line for line in lines)
