"""``hamsas montecarlo``: parse, call montecarlo/scaleout, write files (registered on the app
of :mod:`hamsas_cli.cli`). Nothing physical here."""

from __future__ import annotations

import math
import os
import sys
from pathlib import Path
from typing import Annotated

import numpy as np
import typer

from hamsas_cli import dofs, plots
from hamsas_cli.cli.app import SetOpt, _params, app, user_errors
from hamsas_cli.errors import HamsasError
from hamsas_cli.io.figures import save_figure
from hamsas_cli.io.montecarlo import write_montecarlo
from hamsas_cli.montecarlo.scaleout import run_dask, run_local
from hamsas_cli.montecarlo.study import (
    STATUS_NAMES,
    chunk_ranges,
    plan_montecarlo,
    summarize,
)
from hamsas_cli.montecarlo.tolerances import load_tolerances
from hamsas_cli.noise.ground import load_noise_inputs
from hamsas_cli.solve.transmissibility import log_grid
from hamsas_cli.units import amplitude_db

POOL_FROM_VARIANTS = 2000
"""From this many variants on, the default runs a local process pool (~1 ms per variant
of work against ~1 s of pool start-up)."""


def _percentiles(values: np.ndarray) -> str:
    finite = values[np.isfinite(values)]
    if not finite.size:
        return "      n/a"
    return " ".join(f"{v:>9.3g}" for v in np.percentile(finite, [5, 50, 95]))


@app.command("montecarlo")
@user_errors
def montecarlo_command(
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
    out: Annotated[Path, typer.Option(help="Output folder: montecarlo.h5 and 3 PNG files.")]
    = Path("out/montecarlo"),
    set_: SetOpt = None,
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
    if seed < 0:
        raise HamsasError(f"--seed {seed}: expected an integer >= 0")
    params, source = _params(config, None, set_)
    grid = params.noise.frequency_grid
    lo = grid.fmin_hz if fmin is None else fmin
    hi = grid.fmax_hz if fmax is None else fmax
    if not (0 < lo < hi and math.isfinite(hi)):
        raise HamsasError(f"--fmin {lo:g} --fmax {hi:g}: expected 0 < fmin < fmax")
    if not (0 <= band[0] < band[1]):
        raise HamsasError(f"--band {band[0]:g} {band[1]:g}: expected 0 <= low < high")
    f_ip = params.ip_variants[0].frequency_hz if ip_freq is None else ip_freq
    if not (math.isfinite(f_ip) and f_ip > 0):
        raise HamsasError(f"--ip-freq = {f_ip!r}: expected a frequency in Hz > 0")
    tol = load_tolerances(tolerances, params)
    f = log_grid(lo, hi, points)
    inputs = load_noise_inputs(params.noise, Path(source), f)
    plan = plan_montecarlo(params, tol, seed=seed, frequency_hz=f,
                           ground_asd=inputs.ground_asd,
                           requirement_asd=inputs.requirement_asd,
                           lever_arm_m=params.noise.requirement.lever_arm_m,
                           ip_frequency_hz=f_ip, band_hz=band)
    ranges = chunk_ranges(n, chunk)
    label = f"{n} variants, {len(ranges)} chunks" + (f" on {scheduler}" if scheduler else "")
    with typer.progressbar(length=len(ranges), label=label, file=sys.stderr) as bar:
        if scheduler:
            partial = run_dask(plan, ranges, scheduler, progress=bar.update)
        else:
            default = (os.cpu_count() or 1) if n >= POOL_FROM_VARIANTS else 1
            partial = run_local(plan, ranges, workers or default, progress=bar.update)
    result = summarize(plan, partial, n)

    write_montecarlo(out / "montecarlo.h5", result, tol, params, seed=seed,
                     ip_frequency_hz=f_ip, source=source)
    name = f"{params.name}, IP {f_ip:g} Hz, {n} variants (seed {seed})"
    save_figure(plots.plot_montecarlo_bands(result, f"|T_ii|: {name}"),
                      out / "montecarlo_bands.png")
    save_figure(plots.plot_cross_coupling_histogram(result, f"cross-coupling: {name}"),
                      out / "montecarlo_cross_coupling.png")
    save_figure(plots.plot_montecarlo_margins(result, f"margins: {name}"),
                      out / "montecarlo_margins.png")

    counts = np.bincount(result.status, minlength=len(STATUS_NAMES))
    typer.echo(f"# {name}: {len(tol.keys)} keys varied ({tol.source}); grid {points} points "
               f"{lo:g}-{hi:g} Hz")
    typer.echo("# solved: " + ", ".join(f"{c} {s}" for s, c in zip(STATUS_NAMES, counts,
                                                                       strict=True)))
    typer.echo(f"{'dof':<4} {'P(met)':>7} {f'P({band[0]:g}-{band[1]:g}Hz)':>12} "
               f"{'margin 5%':>9} {'50%':>9} {'95%':>9} {'nominal':>9}   "
               f"{'band 5%':>9} {'50%':>9} {'95%':>9} {'nominal':>9}")
    for i, dof in enumerate(dofs.TABLE_DOFS):
        typer.echo(f"{dof:<4} {result.probability_met[i]:>7.3f} "
                   f"{result.probability_met_band[i]:>12.3f} "
                   f"{_percentiles(result.min_margin[:, i])} "
                   f"{result.nominal_min_margin[i]:>9.3g}   "
                   f"{_percentiles(result.band_margin[:, i])} "
                   f"{result.nominal_band_margin[i]:>9.3g}")
    worst = result.worst_cross_coupling_db
    off = ~np.eye(6, dtype=bool)
    with np.errstate(divide="ignore"):
        nominal_worst = amplitude_db(result.nominal_cross_coupling[off].max())
    typer.echo(f"largest cross-coupling per variant [dB]: 5/50/95 % {_percentiles(worst)} "
               f"(nominal {nominal_worst:.1f}); P(<= -40 dB, the note's 1 %) = "
               f"{np.mean(worst <= -40):.3f}")
    median = np.nanmedian(result.cross_coupling_db, axis=0)
    median[~off] = -np.inf
    i, j = np.unravel_index(np.argmax(median), median.shape)
    typer.echo(f"largest median pair: {dofs.TABLE_DOFS[i]} <- ground {dofs.TABLE_DOFS[j]} "
               f"{median[i, j]:.1f} dB")
    typer.echo(f"wrote {out}/montecarlo.h5 and 3 PNG files")
