"""``hamsas montecarlo`` as one call: plan, run the chunks, reduce, and the summary numbers.

:func:`montecarlo_study` loads the tolerance file and the noise inputs, plans the study
(:func:`hamsas_cli.montecarlo.study.plan_montecarlo`), runs the chunks where asked
(:mod:`hamsas_cli.montecarlo.scaleout`), reduces them
(:func:`hamsas_cli.montecarlo.study.summarize`) and adds what the command reports beyond
the reduced result: solver counts, percentiles of the margins and of each variant's
largest cross-coupling, and the largest median coupling pair.
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Callable
from contextlib import AbstractContextManager
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from hamsas_cli import dofs
from hamsas_cli.config.parameters import Parameters
from hamsas_cli.montecarlo.scaleout import Progress, run_dask, run_local
from hamsas_cli.montecarlo.study import (
    PERCENTILES,
    STATUS_NAMES,
    MonteCarloResult,
    chunk_ranges,
    histogram_window_limit,
    montecarlo_memory_bytes,
    plan_montecarlo,
    summarize,
)
from hamsas_cli.montecarlo.tolerances import Tolerances, load_tolerances
from hamsas_cli.noise.ground import load_noise_inputs
from hamsas_cli.resources import require_memory
from hamsas_cli.solve.transmissibility import log_grid
from hamsas_cli.units import COUPLING_FLOOR_DB, amplitude_db

POOL_FROM_VARIANTS = 2000
"""From this many variants on, the default runs a local process pool (~1 ms per variant
of work against ~1 s of pool start-up)."""

COUPLING_LIMIT_DB = -40.0
"""The note's cross-coupling limit, 1 % [dB]."""

ProgressBar = Callable[[int], AbstractContextManager[Progress | None]]
"""Given the number of chunks, a context open while they run, yielding the callback each
finished chunk calls with 1 (or None)."""


def _no_progress(n_chunks: int) -> AbstractContextManager[None]:
    return contextlib.nullcontext()


@dataclass(frozen=True)
class MonteCarloReport:
    """A Monte Carlo tolerance study and the numbers ``hamsas montecarlo`` reports.

    Attributes
    ----------
    result : MonteCarloResult
        The reduced study (bands, histogram, per-variant margins and couplings).
    tolerances : Tolerances
        The loaded tolerance file.
    seed : int
        Seed of the sampling.
    ip_frequency_hz : float
        IP tuning of the nominal design [Hz].
    n_chunks : int
        Units of work the variants were cut into.
    status_counts : (len(STATUS_NAMES),) int ndarray
        Variants solved per status (modal, direct, unstable, singular).
    percentiles : tuple of float
        The percentiles of the ``*_percentiles`` fields [%] (5, 50, 95).
    min_margin_percentiles, band_margin_percentiles : (6, 3) float ndarray
        Per table DOF, those percentiles over the variants with a finite margin of the
        smallest requirement margin over the grid and in ``result.band_hz`` [1]; a row of
        NaN where no variant has one.
    worst_cross_coupling_percentiles_db : (3,) float ndarray
        The same of each variant's largest off-diagonal cross-coupling [dB].
    nominal_worst_cross_coupling_db : float
        The nominal design's largest off-diagonal cross-coupling [dB]
        (:data:`~hamsas_cli.units.COUPLING_FLOOR_DB`: none).
    probability_coupling_within_limit : float
        Fraction of all variants whose largest cross-coupling is at most
        :data:`COUPLING_LIMIT_DB` [1].
    largest_median_pair : (str, str) or None
        (table DOF i, ground DOF j) of the largest off-diagonal median cross-coupling;
        None when no variant has one (every variant unstable).
    largest_median_pair_db : float
        That median [dB] (NaN with no pair).
    """

    result: MonteCarloResult
    tolerances: Tolerances
    seed: int
    ip_frequency_hz: float
    n_chunks: int
    status_counts: np.ndarray
    percentiles: tuple[float, ...]
    min_margin_percentiles: np.ndarray
    band_margin_percentiles: np.ndarray
    worst_cross_coupling_percentiles_db: np.ndarray
    nominal_worst_cross_coupling_db: float
    probability_coupling_within_limit: float
    largest_median_pair: tuple[str, str] | None
    largest_median_pair_db: float


def finite_percentiles(values: np.ndarray, percentiles: tuple[float, ...] = PERCENTILES
                       ) -> np.ndarray:
    """Percentiles of the finite ``values`` (NaN for each when there is none)."""
    finite = values[np.isfinite(values)]
    if not finite.size:
        return np.full(len(percentiles), np.nan)
    return np.percentile(finite, percentiles)


def montecarlo_study(params: Parameters, tolerances_file: Path | None, source: str | Path,
                     *, n_variants: int, seed: int, ip_frequency_hz: float,
                     fmin_hz: float, fmax_hz: float, points: int,
                     band_hz: tuple[float, float] = (0.8, 1.5), chunk: int = 250,
                     workers: int | None = None, scheduler: str | None = None,
                     progress: ProgressBar = _no_progress,
                     memory_limit_bytes: int | None = None) -> MonteCarloReport:
    """Run a Monte Carlo tolerance study of ``params`` and summarise it.

    Parameters
    ----------
    params : Parameters
        The nominal design.
    tolerances_file : Path or None
        Tolerance file (None: the shipped one).
    source : str or Path
        The config file (the noise inputs' data files resolve against it).
    n_variants, seed : int
        How many variants, and the seed of their sampling (>= 0).
    ip_frequency_hz : float
        IP tuning of the nominal design [Hz].
    fmin_hz, fmax_hz, points
        The log-spaced grid [Hz].
    band_hz : (float, float)
        Band of the second margin [Hz].
    chunk : int
        Variants per unit of work.
    workers : int or None
        Local processes; None (or 0): all cores from :data:`POOL_FROM_VARIANTS` variants
        on, else 1. Ignored with ``scheduler``.
    scheduler : str or None
        Address of a Dask scheduler to run the chunks on.
    progress : callable
        :data:`ProgressBar`: opened around the chunks with their number.
    memory_limit_bytes : int or None
        Refuse, before the grid is made, a study whose estimate
        (:func:`hamsas_cli.montecarlo.study.montecarlo_memory_bytes`) exceeds it (``--max-memory``;
        None: no limit).

    Raises
    ------
    HamsasError
        A bad tolerance file or noise input, a nominal model that cannot be solved, a
        band off the grid, a study above the memory limit, or a scheduler that cannot be
        reached.
    """
    tol = load_tolerances(tolerances_file, params)
    default = (os.cpu_count() or 1) if n_variants >= POOL_FROM_VARIANTS else 1
    local = 0 if scheduler else min(workers or default, max(-(-n_variants // max(chunk, 1)), 1))
    if memory_limit_bytes is not None:
        require_memory(f"montecarlo: {n_variants} variants x {points} points, chunks of "
                       f"{chunk} on {local or 'the cluster'} worker(s)",
                       montecarlo_memory_bytes(n_variants, points, len(tol.keys), chunk, local),
                       memory_limit_bytes, "fewer --points, a smaller --chunk or fewer -n")
    f = log_grid(fmin_hz, fmax_hz, points)
    inputs = load_noise_inputs(params.noise, Path(source), f)
    plan = plan_montecarlo(params, tol, seed=seed, frequency_hz=f,
                           ground_asd=inputs.ground_asd,
                           requirement_asd=inputs.requirement_asd,
                           lever_arm_m=params.noise.requirement.lever_arm_m,
                           ip_frequency_hz=ip_frequency_hz, band_hz=band_hz)
    window = histogram_window_limit(memory_limit_bytes, n_variants, points, len(tol.keys),
                                    chunk, local)
    plan = replace(plan, max_window_bins=window, memory_limit_bytes=memory_limit_bytes)
    ranges = chunk_ranges(n_variants, chunk)
    with progress(len(ranges)) as update:
        if scheduler:
            partial = run_dask(plan, ranges, scheduler, progress=update)
        else:
            partial = run_local(plan, ranges, workers or default, progress=update)
    result = summarize(plan, partial, n_variants)

    worst = result.worst_cross_coupling_db
    off = ~np.eye(6, dtype=bool)
    nominal_worst = amplitude_db(result.nominal_cross_coupling[off].max(), COUPLING_FLOOR_DB)
    # Medians over the variants that have a value (a stable one): a pair that none has
    # (every variant unstable) has no median, and no largest pair is named.
    coupling = result.cross_coupling_db
    known = np.isfinite(coupling).any(axis=0) & off
    median = np.full(coupling.shape[1:], -np.inf)
    median[known] = np.nanmedian(coupling[:, known], axis=0)
    i, j = np.unravel_index(np.argmax(median), median.shape)
    return MonteCarloReport(
        result=result, tolerances=tol, seed=seed, ip_frequency_hz=ip_frequency_hz,
        n_chunks=len(ranges),
        status_counts=np.bincount(result.status, minlength=len(STATUS_NAMES)),
        percentiles=PERCENTILES,
        min_margin_percentiles=np.array([finite_percentiles(result.min_margin[:, k])
                                         for k in range(6)]),
        band_margin_percentiles=np.array([finite_percentiles(result.band_margin[:, k])
                                          for k in range(6)]),
        worst_cross_coupling_percentiles_db=finite_percentiles(worst),
        nominal_worst_cross_coupling_db=float(nominal_worst),
        probability_coupling_within_limit=float(np.mean(worst <= COUPLING_LIMIT_DB)),
        largest_median_pair=(dofs.TABLE_DOFS[i], dofs.TABLE_DOFS[j]) if known.any() else None,
        largest_median_pair_db=float(median[i, j]) if known.any() else float("nan"))
