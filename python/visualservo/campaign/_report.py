"""The campaign's report: summary.csv, the figures and report.md, and what the command line's
``campaign`` command does."""

from __future__ import annotations

import time
from pathlib import Path

from ._figures import plot
from ._run import run_campaign
from ._spec import PERTURBATIONS, Campaign
from ._summary import summarize


def _chunk_note(campaign: Campaign) -> str:
    """The chunk size the runs used, saying when the spec's was capped: a chunk never spans
    two (scheme, task, perturbation, level) groups, so it holds at most `seeds` runs."""
    used = min(campaign.chunk_size, campaign.seeds)
    if used < campaign.chunk_size:
        return (
            f"Chunks of {used} runs: chunk_size = {campaign.chunk_size} is capped at the "
            f"{campaign.seeds} seeds of a group (a chunk never spans two groups)."
        )
    return f"Chunks of at most {used} runs (chunk_size)."


def write_report(campaign: Campaign, frame, out_dir, elapsed_s: float | None = None) -> list:
    """summary.csv, one figure per perturbation and report.md in `out_dir`; returns the names.

    Parameters
    ----------
    campaign : Campaign
        The campaign the runs belong to.
    frame : pandas.DataFrame
        Its runs table, one row per run (the input of `summarize`).
    out_dir : str or os.PathLike
        Existing directory the files are written to.
    elapsed_s : float, optional
        Wall-clock duration of the campaign, seconds, quoted in report.md when given.
    """
    out = Path(out_dir)
    summary = summarize(frame)
    summary.to_csv(out / "summary.csv", index=False)
    units = {q.name: PERTURBATIONS.get(q.kind, ("",))[0] for q in campaign.perturbations}
    figures = plot(summary, out, units=units)
    lines = [
        f"# Campaign '{campaign.name}'",
        "",
        f"{campaign.n_runs} runs: {len(campaign.schemes)} schemes x {len(campaign.tasks)} tasks x "
        f"{sum(len(p.levels) for p in campaign.perturbations)} perturbation levels x "
        f"{campaign.seeds} seeds (campaign seed {campaign.seed})"
        + (f", {elapsed_s:.1f} s." if elapsed_s is not None else "."),
        "Success rates with Wilson 95% intervals; medians of the time to converge (s) over the",
        "converged runs with bootstrap 95% intervals.",
        _chunk_note(campaign),
        "",
        "| scheme | task | perturbation | level | runs | success | 95% interval | "
        "median time (s) | 95% interval | statuses |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in summary.itertuples(index=False):
        med = r.time_to_converge_median
        lines.append(
            f"| {r.scheme} | {r.task} | {r.perturbation} | {r.level:g} | {r.runs} | "
            f"{r.rate:.2f} | [{r.rate_low:.2f}, {r.rate_high:.2f}] | "
            + (
                f"{med:.2f} | [{r.time_to_converge_low:.2f}, {r.time_to_converge_high:.2f}]"
                if r.time_to_converge_count
                else "- | -"
            )
            + f" | {r.statuses} |"
        )
    lines += [""] + [f"![{f}]({f})" for f in figures if f.endswith(".png")] + [""]
    (out / "report.md").write_text("\n".join(lines))
    return ["summary.csv", *figures, "report.md"]


def main_run(path, out, scheduler=None, workers=None, progress=True, chunk_size=None) -> dict:
    """What ``visualservo campaign`` does: run, then write summary.csv, figures, report.md."""
    campaign = Campaign.from_toml(path)
    start = time.perf_counter()
    frame = run_campaign(
        campaign,
        out,
        scheduler=scheduler,
        workers=workers,
        progress=progress,
        chunk_size=chunk_size,
    )
    elapsed = time.perf_counter() - start
    files = write_report(campaign, frame, out, elapsed)
    return {"campaign": campaign, "frame": frame, "files": files, "elapsed_s": elapsed}
