"""``hamsas montecarlo``: parse, call :func:`hamsas_cli.montecarlo.report.montecarlo_study`,
render, write files (registered on the app of :mod:`hamsas_cli.cli`). Nothing physical
here."""

from __future__ import annotations

import contextlib
from collections.abc import Iterator
from pathlib import Path
from typing import Annotated

import numpy as np
import typer

from hamsas_cli import dofs, plots
from hamsas_cli.cli.app import (
    FigureFormatOpt,
    ForceOpt,
    MaxMemoryOpt,
    OutOpt,
    SetOpt,
    _params,
    app,
    check_band,
    check_seed,
    coupling_text,
    echo_legend,
    memory_limit,
    progress_reporter,
    run_output,
    shown_source,
    single_ip_frequency,
    user_errors,
)
from hamsas_cli.errors import HamsasError
from hamsas_cli.io.figures import save_figure
from hamsas_cli.io.montecarlo import write_montecarlo
from hamsas_cli.montecarlo.report import (
    COUPLING_LIMIT_DB,
    POOL_FROM_VARIANTS,
    montecarlo_study,
)
from hamsas_cli.montecarlo.scaleout import Progress, scheduler_endpoint
from hamsas_cli.montecarlo.study import STATUS_NAMES


def _percentiles(values: np.ndarray) -> str:
    """The 5/50/95 % of a report, or n/a (NaN: no finite value)."""
    if np.isnan(values).all():
        return "      n/a"
    return " ".join(f"{v:>9.3g}" for v in values)


@app.command("montecarlo")
@user_errors
def montecarlo_command(
    ctx: typer.Context,
    config: Annotated[Path | None, typer.Argument(
        help="YAML parameter file (the nominal design); default: the shipped baseline.")]
    = None,
    tolerances: Annotated[Path | None, typer.Option(
        help="Tolerance file: per config key a distribution and a width; default: the one "
        "shipped with hamsas (same as configs/tolerances.yaml).")] = None,
    n: Annotated[int, typer.Option("-n", "--variants", help="Number of variants.")] = 1000,
    seed: Annotated[int, typer.Option(help="Seed of the sampling (>= 0): the same seed "
                                      "gives the same variants, whatever the chunks.")] = 0,
    ip_freq: Annotated[float | None, typer.Option(
        "--ip-freq", help="IP tuning of the nominal design [Hz] (default: the config's "
        "first variant).")] = None,
    points: Annotated[int, typer.Option(help="Log-spaced frequencies.")] = 1000,
    fmin: Annotated[float | None, typer.Option(
        help="Lowest frequency [Hz] (default: noise.frequency_grid).")] = None,
    fmax: Annotated[float | None, typer.Option(
        help="Highest frequency [Hz] (default: noise.frequency_grid).")] = None,
    band: Annotated[tuple[float, float], typer.Option(
        help="Band of the second margin [Hz] (default: the note's 0.8-1.5 Hz).")]
    = (0.8, 1.5),
    chunk: Annotated[int, typer.Option(help="Variants per unit of work.")] = 250,
    workers: Annotated[int | None, typer.Option(
        help="Local worker processes (1: in this process). Default: the number of cores "
        f"from {POOL_FROM_VARIANTS} variants on, else 1 (the pool's ~1 s start-up would "
        "cost more than it saves). Ignored with --scheduler.")] = None,
    scheduler: Annotated[str | None, typer.Option(
        help="Address of a running Dask scheduler (tcp://host:8786): the chunks run and "
        "are reduced there.")] = None,
    out: OutOpt = None,
    force: ForceOpt = False,
    set_: SetOpt = None,
    figure_format: FigureFormatOpt = "png",
    max_memory: MaxMemoryOpt = None,
) -> None:
    """Monte Carlo tolerance study: percentile bands of |T|, cross-couplings, margins.

    Variants perturb the nominal design by the tolerance file (the note's "tolerances on
    alignments and fabrication"); designed parts (GAS springs, IP flexures) stay as
    built for the nominal, so a mass error detunes them. Margins use the noise: section's
    ground and requirement, on this grid.
    """

    if n < 1 or chunk < 1 or points < 2:
        raise HamsasError(f"-n {n} --chunk {chunk} --points {points}: expected n >= 1, "
                          "chunk >= 1 and at least 2 points")
    check_seed(seed)
    params, source = _params(config, None, set_)
    grid = params.noise.frequency_grid
    lo = grid.fmin_hz if fmin is None else fmin
    hi = grid.fmax_hz if fmax is None else fmax
    check_band("--fmin --fmax", lo, hi)
    check_band("--band", *band, zero_low=True)
    f_ip = single_ip_frequency(params, ip_freq)
    if scheduler is not None:
        scheduler_endpoint(scheduler)  # its scheme and form, before a folder is made

    @contextlib.contextmanager
    def progress(n_chunks: int) -> Iterator[Progress]:
        label = (f"{n} variants, {n_chunks} chunks"
                 + (f" on {scheduler}" if scheduler else ""))
        with progress_reporter(f"hamsas montecarlo: {label}", n_chunks) as advance:
            yield advance

    with run_output(ctx, "montecarlo", params, config, out, force) as run:
        report = montecarlo_study(params, tolerances, source, n_variants=n, seed=seed,
                                  ip_frequency_hz=f_ip, fmin_hz=lo, fmax_hz=hi, points=points,
                                  band_hz=band, chunk=chunk, workers=workers,
                                  scheduler=scheduler, progress=progress,
                                  memory_limit_bytes=memory_limit(max_memory))
        result, tol = report.result, report.tolerances

        write_montecarlo(run.path("montecarlo.h5"), result, tol, params, seed=seed,
                         ip_frequency_hz=f_ip, source=source)
        name = f"{params.name}, IP {f_ip:g} Hz, {n} variants (seed {seed})"
        save_figure(plots.plot_montecarlo_bands(result, f"|T_ii|: {name}"),
                    run.path(f"montecarlo_bands.{figure_format}"))
        save_figure(plots.plot_cross_coupling_histogram(result, f"cross-coupling: {name}"),
                    run.path(f"montecarlo_cross_coupling.{figure_format}"))
        save_figure(plots.plot_montecarlo_margins(result, f"margins: {name}"),
                    run.path(f"montecarlo_margins.{figure_format}"))

        typer.echo(f"# {name}: {len(tol.keys)} keys varied ({shown_source(tol.source)}); "
                   f"grid {points} points {lo:g}-{hi:g} Hz")
        typer.echo("# solved: " + ", ".join(f"{c} {s}" for s, c in zip(
            STATUS_NAMES, report.status_counts, strict=True)))
        typer.echo(f"{'dof':<4} {'P(met)':>7} {f'P({band[0]:g}-{band[1]:g}Hz)':>12} "
                   f"{'margin 5%':>9} {'50%':>9} {'95%':>9} {'nominal':>9}   "
                   f"{'band 5%':>9} {'50%':>9} {'95%':>9} {'nominal':>9}")
        for i, dof in enumerate(dofs.TABLE_DOFS):
            typer.echo(f"{dof:<4} {result.probability_met[i]:>7.3f} "
                       f"{result.probability_met_band[i]:>12.3f} "
                       f"{_percentiles(report.min_margin_percentiles[i])} "
                       f"{result.nominal_min_margin[i]:>9.3g}   "
                       f"{_percentiles(report.band_margin_percentiles[i])} "
                       f"{result.nominal_band_margin[i]:>9.3g}")
        typer.echo(f"largest cross-coupling per variant [dB]: 5/50/95 % "
                   f"{_percentiles(report.worst_cross_coupling_percentiles_db)} "
                   f"(nominal {coupling_text(report.nominal_worst_cross_coupling_db)}); "
                   f"P(<= {COUPLING_LIMIT_DB:g} dB, the note's 1 %) = "
                   f"{report.probability_coupling_within_limit:.3f}")
        if report.largest_median_pair is None:
            typer.echo("largest median pair: n/a (no variant is stable)")
        else:
            table, ground = report.largest_median_pair
            typer.echo(f"largest median pair: {table} <- ground {ground} "
                       f"{report.largest_median_pair_db:.1f} dB")
        echo_legend(f"margin: a variant's smallest requirement margin (requirement ASD / table "
                    f"ASD, below 1 a violation) over the grid, {lo:g}-{hi:g} Hz; band: the same "
                    f"in --band {band[0]:g}-{band[1]:g} Hz; 5%, 50%, 95%: percentiles over the "
                    "variants, nominal: the design's own; P(met): the fraction of variants with "
                    f"margin >= 1 over the grid, P({band[0]:g}-{band[1]:g}Hz): in the band")
