"""The Dask backend: connecting to a cluster and running the chunks there, each rebuilt from the
plain spec on its worker."""

from __future__ import annotations

from .._extras import require
from ._spec import Campaign


def run_chunk(spec: dict, group: int, start: int, stop: int, threads: int = 1) -> dict:
    """`Campaign.run_chunk` from a plain spec (what a Dask worker runs).

    Parameters
    ----------
    spec : dict
        The campaign's spec, as `load_spec` reads it from TOML.
    group : int
        Index in ``Campaign.groups`` of the (scheme, task, perturbation, level) group.
    start, stop : int
        First and one-past-last seed numbers of the chunk.
    threads : int, default 1
        Worker threads of `simulate_many` (0: one per core); results do not depend on it.
    """
    return Campaign(spec).run_chunk(group, start, stop, threads=threads)


def _connect(client, scheduler, workers, timeout):
    """(client, close_when_done) for the Dask backend."""
    try:
        from dask import distributed
    except ImportError as error:
        raise ImportError(
            "the Dask backend needs dask.distributed: pip install 'visualservo[cluster]' "
            "(or pip install 'dask[distributed]')"
        ) from error
    if client is not None:
        return client, False
    try:
        return distributed.Client(scheduler, timeout=f"{timeout}s"), True
    except (OSError, TimeoutError) as error:
        raise ConnectionError(
            f"scheduler: could not reach the Dask scheduler at '{scheduler}' within "
            f"{timeout:g} s ({type(error).__name__}: {error})"
        ) from None


def _run_on_dask(campaign, chunks: list, client, scheduler, workers, timeout, deliver) -> None:
    """Run `chunks` of `campaign` on a Dask cluster (`client`, or the one at `scheduler`),
    delivering each chunk in this thread as it completes."""
    if campaign.extra_tasks:
        raise ValueError(
            "spec: a campaign with extra_tasks runs on threads only (Dask workers "
            "rebuild it from the plain spec)"
        )
    dask_client, close = _connect(client, scheduler, workers, timeout)
    try:
        as_completed = require("dask.distributed").as_completed

        futures = {}
        for g, start, stop in chunks:
            f = dask_client.submit(
                run_chunk,
                campaign.spec,
                g,
                start,
                stop,
                workers or 1,
                pure=False,
                retries=2,
            )
            futures[f] = (g, start, stop)
        for f in as_completed(list(futures)):
            g, start, stop = futures[f]
            deliver(g, start, stop, f.result())
            f.release()
    finally:
        if close:
            dask_client.close()
