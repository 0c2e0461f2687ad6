"""Speed and scale figures of the campaign layer, printed by bench.py.

Each figure is printed with its goal: the campaign layer adds at most 10% to the raw
`simulate_many` time of the same runs; 2 threads at least 1.8 times faster than one; a 2-worker
Dask LocalCluster at most 1.3 times the time of local threads; 1,000,000 4-point IBVS runs
(about 365 iterations each, no history) streamed to Parquet in at most 5 minutes on 2 cores
with flat memory (``--million``: measured once, in a child process, with its peak resident
memory and the resident memory sampled over the run). Times are the best of interleaved
repetitions (a shared machine's load moves single timings by tens of percent); each section
prints the machine's load average next to its figures.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from _timing import best_of as _best
from visualservo import _core as core

#: The campaign layer's speed and scale goals.
OVERHEAD_GOAL = 0.10
SCALING_GOAL = 1.8
CLUSTER_GOAL = 1.3
MILLION_GOAL_S = 300.0


def _load() -> str:
    try:
        one, five, _ = os.getloadavg()
    except OSError:  # pragma: no cover - not on every platform
        return "load average unknown"
    return f"load average {one:.1f} (1 min), {five:.1f} (5 min) on {os.cpu_count()} cores"


def _verdict(ok: bool) -> str:
    return "met" if ok else "NOT met"


def _campaign_spec(runs: int, chunk_size: int = 2500) -> dict:
    """A campaign of `runs` 4-point IBVS runs from random starts around the Table 1 goal
    (5-30 deg, 2-15 cm; about 365 iterations each with the default tolerances)."""
    return {
        "campaign": {
            "name": "bench",
            "seed": 1,
            "seeds": int(runs),
            "chunk_size": int(chunk_size),
            "schemes": ["ibvs"],
        },
        "tasks": {
            "near_table1": {
                "kind": "random",
                "around": "table1",
                "angle_deg": [5.0, 30.0],
                "distance_m": [0.02, 0.15],
            }
        },
    }


def _raw_inputs(campaign, runs: int):
    from visualservo import campaign as campaign_module

    task = campaign.tasks[0]
    indices = np.arange(runs)
    starts = campaign.initial_poses(0, indices)
    kwargs, _ = campaign._perturbed("ibvs", task, campaign.perturbations[0], 0.0, indices)
    seeds = (campaign_module._keys(campaign.seed, "noise", indices) >> np.uint64(1)).tolist()
    return task.base.target, starts, task.base.cdTo, seeds, kwargs


def campaign_figures(runs: int = 10000, repeats: int = 3, million: bool = False, print_fn=print):
    """Campaign layer against raw simulate_many on the same runs, thread scaling, Parquet
    streaming, a 2-worker LocalCluster against local threads (best of `repeats`) and, with
    `million`, the measured 1,000,000-run campaign. Returns {name: figure}."""
    from visualservo import campaign as campaign_module

    campaign = campaign_module.Campaign(_campaign_spec(runs))
    target, starts, cdTo, seeds, kwargs = _raw_inputs(campaign, runs)

    def raw(threads):
        return core.simulate_many(
            "ibvs", target, starts, [cdTo], seeds=seeds, threads=threads, **kwargs
        )

    iterations = float(np.mean(raw(2)["iterations"]))
    campaign_module.run_campaign(campaign, progress=False, workers=2)  # imports, warm caches
    best: dict = {}
    for _ in range(repeats):  # interleaved, so that a load change hits every variant alike
        for name, fn in (
            ("raw_1", lambda: raw(1)),
            ("raw_2", lambda: raw(2)),
            (
                "campaign_1",
                lambda: campaign_module.run_campaign(campaign, progress=False, workers=1),
            ),
            (
                "campaign_2",
                lambda: campaign_module.run_campaign(campaign, progress=False, workers=2),
            ),
        ):
            best[name] = min(best.get(name, float("inf")), _best(fn, 1))
    figures = {f"campaign/{k}_s": v for k, v in best.items()}
    print_fn(
        f"\nCampaigns ({runs} 4-point IBVS runs, {iterations:.0f} iterations on average; {_load()})"
    )
    print_fn(
        f"  raw simulate_many: {best['raw_1']:.2f} s on 1 thread, {best['raw_2']:.2f} s on 2 "
        f"({best['raw_1'] / best['raw_2']:.2f}x)"
    )
    overhead = best["campaign_1"] / best["raw_1"] - 1.0
    overhead_2 = best["campaign_2"] / best["raw_2"] - 1.0
    scaling = best["campaign_1"] / best["campaign_2"]
    print_fn(
        f"  campaign (in memory): {best['campaign_1']:.2f} s on 1 thread, "
        f"{best['campaign_2']:.2f} s on 2"
    )
    print_fn(
        f"  campaign layer over raw simulate_many: {100 * overhead:+.1f}% on 1 thread, "
        f"{100 * overhead_2:+.1f}% on 2 (goal <= {100 * OVERHEAD_GOAL:.0f}%: "
        f"{_verdict(max(overhead, overhead_2) <= OVERHEAD_GOAL)})"
    )
    print_fn(
        f"  campaign on 2 threads: {scaling:.2f}x one thread (goal >= {SCALING_GOAL}x: "
        f"{_verdict(scaling >= SCALING_GOAL)}); raw simulate_many "
        f"{best['raw_1'] / best['raw_2']:.2f}x"
    )
    figures["campaign/overhead"] = overhead
    figures["campaign/overhead_2_threads"] = overhead_2
    figures["campaign/scaling_2_threads"] = scaling
    figures["campaign/layer_share"] = _layer_share(campaign, campaign_module, print_fn)
    with tempfile.TemporaryDirectory() as folder:

        def streamed(k):
            return lambda: campaign_module.run_campaign(
                campaign, Path(folder) / f"c{k}", progress=False, workers=2, return_frame=False
            )

        seconds = min(_best(streamed(k), 1) for k in range(repeats))
    figures["campaign/parquet_s"] = seconds
    print_fn(
        f"  streamed to Parquet, 2 threads: {seconds:.2f} s ({runs / seconds:.0f} runs/s: "
        f"1,000,000 runs in about {seconds * 1e6 / runs / 60:.1f} min, extrapolated; goal <= "
        f"{MILLION_GOAL_S / 60:.0f} min)"
    )
    figures.update(
        _cluster_figures(campaign, campaign_module, best["campaign_2"], repeats, print_fn)
    )
    if million:
        figures.update(million_figures(print_fn=print_fn))
    return figures


def _layer_share(campaign, campaign_module, print_fn) -> float:
    """The layer's own cost: wall time of run_campaign (1 thread) outside its simulate_many
    calls, over the time inside them (robust to the load, which moves the C++ time itself)."""
    from unittest import mock

    inside = [0.0]
    original = core.simulate_many

    def timed(*args, **kw):
        start = time.perf_counter()
        try:
            return original(*args, **kw)
        finally:
            inside[0] += time.perf_counter() - start

    with mock.patch.object(campaign_module.core, "simulate_many", timed):
        start = time.perf_counter()
        campaign_module.run_campaign(campaign, progress=False, workers=1)
        total = time.perf_counter() - start
    layer = (total - inside[0]) / inside[0]
    print_fn(
        f"  the layer's own time (1 thread, run_campaign outside simulate_many): "
        f"{total - inside[0]:.3f} s, {100 * layer:.1f}% of its simulate_many time "
        f"(goal <= {100 * OVERHEAD_GOAL:.0f}%: {_verdict(layer <= OVERHEAD_GOAL)})"
    )
    return layer


def _cluster_figures(campaign, campaign_module, threads_s, repeats, print_fn) -> dict:
    try:
        from dask.distributed import Client, LocalCluster
    except ImportError:
        print_fn(
            "  LocalCluster: dask.distributed not installed (pip install 'visualservo[cluster]')"
        )
        return {}
    with (
        LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0"
        ) as cluster,
        Client(cluster) as client,
    ):
        campaign_module.run_campaign(campaign, client=client, progress=False)  # warm
        seconds = min(
            _best(lambda: campaign_module.run_campaign(campaign, client=client, progress=False), 1)
            for _ in range(repeats)
        )
    ratio = seconds / threads_s
    print_fn(
        f"  2-worker LocalCluster (processes, started beforehand): {seconds:.2f} s, "
        f"{ratio:.2f}x local threads (goal <= {CLUSTER_GOAL}x: {_verdict(ratio <= CLUSTER_GOAL)})"
    )
    return {"campaign/local_cluster_s": seconds, "campaign/local_cluster_ratio": ratio}


def _rss_mb() -> float:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


def million_child(folder: str, runs: int = 1_000_000, chunk_size: int = 10000) -> dict:
    """What the child process of `million_figures` runs: the campaign streamed to Parquet in
    `folder`, with the resident memory sampled every 0.5 s; returns the figures."""
    import resource
    import threading

    from visualservo import campaign as campaign_module

    big = campaign_module.Campaign(_campaign_spec(runs, chunk_size=chunk_size))
    samples = []
    stop = threading.Event()

    def sample():
        start = time.perf_counter()
        while not stop.wait(0.5):
            samples.append((time.perf_counter() - start, _rss_mb()))

    rss_before = _rss_mb()
    sampler = threading.Thread(target=sample, daemon=True)
    cpu = time.process_time()
    start = time.perf_counter()
    sampler.start()
    campaign_module.run_campaign(big, folder, progress=False, workers=2, return_frame=False)
    seconds = time.perf_counter() - start
    stop.set()
    sampler.join()
    cpu = time.process_time() - cpu
    rss = [r for _, r in samples] or [_rss_mb()]
    tenth = max(1, len(rss) // 10)
    files = list(Path(folder, "chunks").glob("runs-*.parquet"))
    rows = 0
    if files:
        import pyarrow.parquet as pq

        rows = sum(pq.ParquetFile(f).metadata.num_rows for f in files)
    return {
        "seconds": seconds,
        "cpu_s": cpu,
        "rows": rows,
        "chunks": len(files),
        "rss_before_mb": rss_before,
        "rss_first_tenth_max_mb": max(rss[:tenth]),
        "rss_last_tenth_max_mb": max(rss[-tenth:]),
        "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
    }


def million_figures(runs: int = 1_000_000, print_fn=print) -> dict:
    """Measure `runs` (1,000,000) runs streamed to Parquet on 2 threads, once, in a child
    process (so that its peak resident memory is the campaign's), and print the figures."""
    load_before = _load()
    with tempfile.TemporaryDirectory() as folder:
        code = (
            "import json, sys; from _bench_campaign import million_child; "
            f"print(json.dumps(million_child(sys.argv[1], {int(runs)})))"
        )
        env = dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in sys.path if p))
        out = subprocess.run(
            [sys.executable, "-c", code, str(Path(folder) / "c")],
            capture_output=True,
            text=True,
            env=env,
            check=True,
        )
    r = json.loads(out.stdout.strip().splitlines()[-1])
    print_fn(
        f"\n{runs:,} 4-point IBVS runs streamed to Parquet, 2 threads, measured once "
        f"(load before: {load_before}; after: {_load()})"
    )
    print_fn(
        f"  {r['seconds']:.0f} s wall = {r['seconds'] / 60:.1f} min (goal <= "
        f"{MILLION_GOAL_S / 60:.0f} min: {_verdict(r['seconds'] <= MILLION_GOAL_S)}), "
        f"{r['cpu_s']:.0f} s CPU, {r['rows']:,} rows in {r['chunks']} Parquet files"
    )
    print_fn(
        f"  resident memory: {r['rss_before_mb']:.0f} MB before, at most "
        f"{r['rss_first_tenth_max_mb']:.0f} MB in the first tenth of the run and "
        f"{r['rss_last_tenth_max_mb']:.0f} MB in the last (flat), peak {r['peak_rss_mb']:.0f} MB"
    )
    return {f"campaign/million/{k}": v for k, v in r.items()}
