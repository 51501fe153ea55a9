"""Monte Carlo tolerance study: sampled variants -> reduced statistics, chunk by chunk.

The note's next step (T060037 sec. 7): "introduce some asymmetries to study tolerances on
alignments and on the fabrication of specific parts". Variants are drawn from a tolerance
file (:mod:`hamsas_cli.montecarlo.tolerances`), their matrices built in stacks
(:mod:`hamsas_cli.model.perturbed`), solved in stacks (:mod:`hamsas_cli.solve.batch`), and
reduced at once, without keeping any variant's response:

- per table DOF and frequency, a histogram of ``20 log10(|T_ii| / |T_ii,nominal|)`` in
  bins of :data:`BIN_WIDTH_DB` over +-:data:`RANGE_DB` (plus an underflow and an overflow
  bin), from which the 5/50/95 % bands of ``|T_ii|`` are read (:func:`percentile_db`);
- per variant (a few numbers each, gathered): the smallest requirement margin of each DOF
  over the grid and in a band, the 6x6 worst cross-coupling ``max_f |T_ij|/|T_jj|``, and
  how the variant was solved.

A chunk of variants is the unit of work (:func:`run_chunk` -> :class:`Partial`); partials
merge by adding histograms and concatenating the per-variant rows (:func:`merge`,
associative and commutative), so the result does not depend on how the variants are cut
into chunks or where the chunks run (:mod:`hamsas_cli.montecarlo.scaleout`).

Variants whose stiffness matrix is not positive definite (a mass error that leaves an IP
leg with negative net stiffness: statically unstable) have no steady-state response: they
are counted, fail the requirement, and are left out of the bands and couplings.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from hamsas_cli.config.parameters import Parameters
from hamsas_cli.errors import ConfigError, ModelError
from hamsas_cli.model.assembly import statically_stable
from hamsas_cli.model.perturbed import PerturbedModel, perturbed_model
from hamsas_cli.montecarlo.tolerances import Tolerances, sample_deviations
from hamsas_cli.noise.budget import requirement_per_dof
from hamsas_cli.resources import RUN_BYTES, format_bytes
from hamsas_cli.solve.batch import ResponseEvaluator, batch_modal_form
from hamsas_cli.solve.features import lever_arm_units
from hamsas_cli.solve.kernel import MODAL_CONDITION_LIMIT, batch_direct_response
from hamsas_cli.solve.transmissibility import undamped_on_grid
from hamsas_cli.units import COUPLING_FLOOR_DB, amplitude_db, power_db

PERCENTILES = (5.0, 50.0, 95.0)
BIN_WIDTH_DB = 0.05
"""Histogram bin of the |T_ii| deviation from nominal [dB]: a percentile read from it
lies within one bin of the sample percentile (tests/test_montecarlo.py)."""
RANGE_DB = 60.0
"""Deviations beyond +-60 dB from nominal fall in an underflow or overflow bin; a
percentile that lands there is reported as -inf or +inf."""
N_BINS = int(round(2 * RANGE_DB / BIN_WIDTH_DB)) + 2

MODAL, DIRECT, UNSTABLE, SINGULAR = 0, 1, 2, 3
STATUS_NAMES = ("modal", "direct", "unstable", "singular")
"""How a variant was solved: pole-residue sum; direct solve (ill-conditioned modal basis);
not solved, statically unstable (stiffness not positive definite); not solved, an
undamped mode on a grid point."""

BLOCK_POINTS = 4000
"""Variants x frequencies evaluated per block: keeps the temporaries (~3 MB) in cache."""

CHUNK_VARIANT_BYTES = 110_000
"""Working memory of one variant of a chunk, whatever the grid [bytes]: its stacked
matrices and their term rows, its modal form (tracemalloc on the baseline: 100-107 kB;
the same 18 coordinates in every hamsas model, and independent of the tolerance keys)."""

CHUNK_POINT_BYTES = 6 * (8 + 4)
"""... plus per variant and frequency: ``|T_ii|^2`` (float) and its bin (int32) [bytes]."""

VARIANT_ROW_BYTES = 1 + 8 + 2 * 6 * 8 + 36 * 8
"""What the study keeps of each variant [bytes]: status, condition, the two margins, the
cross-couplings (plus 8 bytes per tolerance key: its deviations)."""

HISTOGRAM_COPIES = 3
"""Histograms held at once in the process that merges: the merged one, a chunk's, and
their merge (a wide-tolerance run, 1542 bins, measured 2.7 copies)."""

HISTOGRAM_WINDOW_BINS = 400
"""Bins a histogram's window spans [count]: 317-381 of the :data:`N_BINS` on the shipped
tolerances (200 to 2000 variants, 1000 to 100000 points); wider tolerances widen it. The
estimate used to take all 2402 bins, 6x over (``montecarlo --points 100000`` refused on a
machine that runs it). Re-measure: ``python benchmarks/bench_memory.py --only montecarlo``.
A window wider than the limit allows (:func:`histogram_window_limit`, in the plan) is
refused before it is allocated (:func:`check_window`).
"""

PLAN_POINT_BYTES = 600
"""The plan's arrays per frequency [bytes]: the grid, the ground and requirement PSDs, the
nominal |T_ii|^2 and its evaluation, and the noise inputs they come from."""

WORKER_PROCESS_BYTES = 200 * 10**6
"""A local worker process before any chunk: the interpreter, numpy, scipy and hamsas (a
``hamsas modes`` run peaks at 181 MB resident)."""


@dataclass(frozen=True)
class MonteCarloPlan:
    """Everything a chunk needs: picklable, shipped once to each worker.

    Attributes
    ----------
    model : PerturbedModel
    tolerances : Tolerances
    seed : int
    ip_frequency_hz : float
        The IP tuning of the nominal design [Hz].
    frequency_hz : (nfreq,) float ndarray
        The grid [Hz].
    ground_psd : (6, nfreq) float ndarray
        Ground PSD per ground DOF [m^2/Hz, rad^2/Hz] (the noise: section's inputs).
    requirement_psd : (6, nfreq) float ndarray
        Requirement squared per table DOF (angular ones through the lever arm).
    band_hz : (float, float)
        The band of the second margin [Hz].
    lever_arm_m : float
        Makes the mixed cross-couplings dimensionless
        (:func:`hamsas_cli.solve.features.cross_coupling`).
    nominal_abs2 : (6, nfreq) float ndarray
        ``|T_ii|^2`` of the nominal model, the histograms' reference.
    nominal : Evaluation or None
        The nominal model's evaluation (its margins and cross-couplings; set by
        :func:`plan_montecarlo`).
    max_window_bins : int
        Widest histogram window the memory limit allows (:func:`histogram_window_limit`).
    memory_limit_bytes : int or None
        That limit (``--max-memory``) [bytes], named when a window is refused.
    """

    model: PerturbedModel
    tolerances: Tolerances
    seed: int
    ip_frequency_hz: float
    frequency_hz: np.ndarray
    ground_psd: np.ndarray
    requirement_psd: np.ndarray
    band_hz: tuple[float, float]
    lever_arm_m: float
    nominal_abs2: np.ndarray
    nominal: Evaluation | None = None
    max_window_bins: int = N_BINS
    memory_limit_bytes: int | None = None

    @property
    def band(self) -> np.ndarray:
        f = self.frequency_hz
        return (f >= self.band_hz[0]) & (f <= self.band_hz[1])


@dataclass(frozen=True)
class Segment:
    """Per-variant results of variants ``start .. start + len - 1``.

    Attributes
    ----------
    start : int
    status : (n,) int8 ndarray
        :data:`MODAL`, :data:`DIRECT`, :data:`UNSTABLE` or :data:`SINGULAR`.
    condition : (n,) float ndarray
        Frobenius cond(V) of the modal basis (NaN if not computed).
    min_margin, band_margin : (n, 6) float ndarray
        Smallest requirement / table ASD over the grid, and in ``band_hz`` [1]; 0 for a
        variant not solved (it fails).
    cross_coupling : (n, 6, 6) float ndarray
        ``max_f |T_ij| / |T_jj|`` [1]; NaN for a variant not solved.
    """

    start: int
    status: np.ndarray
    condition: np.ndarray
    min_margin: np.ndarray
    band_margin: np.ndarray
    cross_coupling: np.ndarray


@dataclass(frozen=True)
class Histogram:
    """Counts of the deviation bins, stored for the bins ``offset .. offset + width - 1``.

    ``counts`` has shape (6, nfreq, width); global bin 0 is the underflow, ``N_BINS - 1``
    the overflow, bin ``k`` in between covers ``[-RANGE_DB + (k - 1) w, -RANGE_DB + k w)``.
    """

    offset: int
    counts: np.ndarray

    def full(self) -> np.ndarray:
        out = np.zeros((*self.counts.shape[:2], N_BINS), np.int64)
        out[..., self.offset:self.offset + self.counts.shape[2]] = self.counts
        return out


@dataclass(frozen=True)
class Partial:
    """The reduction of some chunks: a histogram and per-variant segments."""

    histogram: Histogram | None
    segments: tuple[Segment, ...]


def merge(a: Partial, b: Partial, max_window_bins: int | None = None,
          memory_limit_bytes: int | None = None) -> Partial:
    """Combine two partials (associative, commutative: integer counts, disjoint rows);
    a merged window wider than ``max_window_bins`` is refused first (:func:`check_window`)."""
    if a.histogram is None or b.histogram is None:
        histogram = a.histogram or b.histogram
    else:
        lo = min(a.histogram.offset, b.histogram.offset)
        hi = max(a.histogram.offset + a.histogram.counts.shape[2],
                 b.histogram.offset + b.histogram.counts.shape[2])
        if max_window_bins is not None:
            check_window(hi - lo, max_window_bins, memory_limit_bytes)
        counts = np.zeros((*a.histogram.counts.shape[:2], hi - lo), np.int64)
        for h in (a.histogram, b.histogram):
            counts[..., h.offset - lo:h.offset - lo + h.counts.shape[2]] += h.counts
        histogram = Histogram(lo, counts)
    return Partial(histogram, a.segments + b.segments)


# --------------------------------------------------------------------------- plan
def plan_montecarlo(params: Parameters, tolerances: Tolerances, *, seed: int,
                    frequency_hz: np.ndarray, ground_asd: np.ndarray,
                    requirement_asd: np.ndarray, lever_arm_m: float,
                    ip_frequency_hz: float, band_hz: tuple[float, float] = (0.8, 1.5)
                    ) -> MonteCarloPlan:
    """Build the linear variant model and the reference (nominal) response.

    Parameters
    ----------
    params : Parameters
        The nominal configuration.
    tolerances : Tolerances
        From :func:`hamsas_cli.montecarlo.tolerances.load_tolerances` for these parameters.
    seed : int
        Seed of the sampling (>= 0).
    frequency_hz : (nfreq,) float ndarray
        The grid [Hz], increasing, > 0.
    ground_asd : (nfreq, 6) float ndarray
        Ground ASD per ground DOF on that grid [m/sqrt(Hz), rad/sqrt(Hz)].
    requirement_asd : (nfreq,) float ndarray
        Translation requirement [m/sqrt(Hz)]; angular DOFs take it / ``lever_arm_m``.
    lever_arm_m : float
    ip_frequency_hz : float
        IP tuning of the nominal design [Hz].
    band_hz : (float, float)
        Band of the second margin (default: the note's 0.8-1.5 Hz, the coupled mode).

    Raises
    ------
    ModelError
        If the nominal model is unstable or singular on the grid, or the tolerance keys do
        not enter linearly (:func:`hamsas_cli.model.perturbed.perturbed_model`).
    """
    if not (isinstance(seed, int) and seed >= 0):
        raise ModelError(f"seed = {seed!r}: expected an integer >= 0")
    f = np.asarray(frequency_hz, dtype=float)
    if not ((f >= band_hz[0]) & (f <= band_hz[1])).any():  # else its margins would be NaN
        raise ModelError(f"band_hz = {band_hz[0]:g}-{band_hz[1]:g} Hz (--band): no point of the "
                         f"grid {f.min():g}-{f.max():g} Hz (--fmin, --fmax) lies in it: "
                         "expected a band the grid reaches")
    model = perturbed_model(params, tolerances.keys, tolerances.widths, ip_frequency_hz)
    req = requirement_per_dof(requirement_asd, lever_arm_m).T  # (6, nfreq)
    plan = MonteCarloPlan(model, tolerances, seed, ip_frequency_hz, f,
                          (np.asarray(ground_asd, dtype=float) ** 2).T, req**2,
                          (float(band_hz[0]), float(band_hz[1])), lever_arm_m,
                          np.ones((6, len(f))))
    nominal = evaluate(plan, np.zeros((1, len(tolerances.keys))))
    if nominal.status[0] >= UNSTABLE:
        raise ModelError(f"the nominal model is {STATUS_NAMES[nominal.status[0]]} on this "
                         "grid; expected a stable model whose grid misses its undamped modes")
    return replace(plan, nominal_abs2=nominal.diagonal_abs2[0], nominal=nominal)


# --------------------------------------------------------------------------- chunks
@dataclass(frozen=True)
class Evaluation:
    """Per-variant results of a stack, with the bins of each |T_ii| deviation."""

    status: np.ndarray
    condition: np.ndarray
    min_margin: np.ndarray
    band_margin: np.ndarray
    cross_coupling: np.ndarray
    diagonal_abs2: np.ndarray        # (b, 6, nfreq), 0 where not solved
    bins: np.ndarray                 # (b, 6, nfreq) int, -1 where not solved


def _units_squared(lever_arm_m: float) -> np.ndarray:
    """Squared lever-arm factors of the cross-coupling (features.cross_coupling)."""
    return lever_arm_units(lever_arm_m) ** 2


def _reduce(plan: MonteCarloPlan, abs2: np.ndarray, out: dict[str, np.ndarray],
            index: np.ndarray) -> None:
    """Reductions of a block's ``|T|^2`` (b, 6, 6, nfreq) into ``out`` rows ``index``
    (``abs2`` is overwritten)."""
    psd = np.einsum("bijk,jk->bik", abs2, plan.ground_psd)                      # (b, 6, f)
    with np.errstate(divide="ignore", invalid="ignore"):
        margin2 = plan.requirement_psd[None] / psd
    out["min_margin"][index] = np.sqrt(margin2.min(axis=2))
    out["band_margin"][index] = np.sqrt(margin2[..., plan.band].min(axis=2))  # on the grid
    diagonal = np.diagonal(abs2, axis1=1, axis2=2).swapaxes(1, 2).copy()       # (b, 6, f)
    out["diagonal_abs2"][index] = diagonal
    with np.errstate(divide="ignore", invalid="ignore"):
        inverse = np.where(diagonal > 0, 1.0 / diagonal, 0.0)
    np.multiply(abs2, inverse[:, None, :, :], out=abs2)  # |T_ij|^2 / |T_jj|^2, in place
    ratio2 = abs2.max(axis=3)                                                  # (b, 6, 6)
    out["cross_coupling"][index] = np.sqrt(ratio2 * _units_squared(plan.lever_arm_m))
    with np.errstate(divide="ignore", invalid="ignore"):
        deviation_db = power_db(diagonal / plan.nominal_abs2[None])
    position = np.floor((deviation_db + RANGE_DB) / BIN_WIDTH_DB) + 1
    position = np.where(np.isnan(position), N_BINS - 1, position)
    out["bins"][index] = np.clip(position, 0, N_BINS - 1).astype(np.int32)


def evaluate(plan: MonteCarloPlan, deviations: np.ndarray) -> Evaluation:
    """Solve and reduce a stack of variants given by their deviations (b, P)."""
    model, f = plan.model, plan.frequency_hz
    b, nf, nfree = len(deviations), len(f), model.n_free
    matrices = model.matrices(deviations)
    out = {"status": np.full(b, UNSTABLE, np.int8), "condition": np.full(b, np.nan),
           "min_margin": np.zeros((b, 6)), "band_margin": np.zeros((b, 6)),
           "cross_coupling": np.full((b, 6, 6), np.nan),
           "diagonal_abs2": np.zeros((b, 6, nf)),
           "bins": np.full((b, 6, nf), -1, np.int32)}
    stable = statically_stable(matrices["stiffness"][:, :nfree, :nfree])
    index = np.flatnonzero(stable)
    if index.size:
        chosen = {k: v[index] for k, v in matrices.items()}
        form = batch_modal_form(chosen, model.output, nfree)
        # An undamped mode on a grid point (transmissibility's check): not solved.
        on_mode = np.isfinite(undamped_on_grid(form.poles, f)).any(axis=1)
        if on_mode.any():
            out["status"][index[on_mode]] = SINGULAR
            index = index[~on_mode]
            chosen = {k: v[~on_mode] for k, v in chosen.items()}
            form = form.take(np.flatnonzero(~on_mode))
        out["condition"][index] = form.condition
        modal = form.condition <= MODAL_CONDITION_LIMIT
        per_block = max(1, BLOCK_POINTS // nf)
        evaluator = ResponseEvaluator(f, per_block)
        rows = np.flatnonzero(modal)
        for start in range(0, len(rows), per_block):  # cache-sized blocks of variants
            sub = rows[start:start + per_block]
            abs2 = evaluator.abs2(form.take(sub))
            out["status"][index[sub]] = MODAL
            _reduce(plan, abs2, out, index[sub])
        rows = np.flatnonzero(~modal)
        for start in range(0, len(rows), per_block):  # the rare ill-conditioned variants
            sub = rows[start:start + per_block]
            values = batch_direct_response({k: v[sub] for k, v in chosen.items()},
                                           model.output, nfree, f)
            finite = np.isfinite(values).all(axis=(1, 2, 3))
            out["status"][index[sub]] = np.where(finite, DIRECT, SINGULAR)
            good = sub[finite]
            if good.size:
                abs2 = np.moveaxis(np.abs(values[finite]) ** 2, 1, 3)
                _reduce(plan, abs2, out, index[good])
    return Evaluation(**out)


def run_chunk(plan: MonteCarloPlan, start: int, stop: int) -> Partial:
    """Sample, solve and reduce variants ``start .. stop - 1``: one unit of work."""
    deviations = sample_deviations(plan.tolerances, plan.seed, start, stop)
    result = evaluate(plan, deviations)
    bins = result.bins
    solved = bins >= 0
    histogram = None
    if solved.any():
        nf = len(plan.frequency_hz)
        lo, hi = int(bins[solved].min()), int(bins[solved].max())
        width = hi - lo + 1
        check_window(width, plan.max_window_bins, plan.memory_limit_bytes)
        cell = np.arange(6 * nf).reshape(6, nf)[None]
        flat = (cell * width + (bins - lo))[solved]
        counts = np.bincount(flat, minlength=6 * nf * width).reshape(6, nf, width)
        histogram = Histogram(lo, counts.astype(np.int64, copy=False))
    segment = Segment(start, result.status, result.condition, result.min_margin,
                      result.band_margin, result.cross_coupling)
    return Partial(histogram, (segment,))


def check_window(width: int, max_window_bins: int, limit_bytes: int | None) -> None:
    """Refuse, in one line and before it is allocated, a histogram window of ``width``
    bins wider than the memory limit allows (tolerances wider than the estimate took)."""
    if width > max_window_bins:
        raise ConfigError(
            f"montecarlo: the |T_ii| deviations span {width} histogram bins of "
            f"{BIN_WIDTH_DB:g} dB (wide tolerances), more than the {max_window_bins} the "
            f"limit {format_bytes(limit_bytes or 0)} (--max-memory) allows: fewer --points, "
            "narrower tolerances, or raise --max-memory")


def histogram_window_limit(limit_bytes: int | None, n_variants: int, n_frequencies: int,
                           n_keys: int, chunk: int, workers: int = 1) -> int:
    """The widest histogram window [bins] whose :func:`montecarlo_memory_bytes` (plus
    :data:`hamsas_cli.resources.RUN_BYTES`) stays within ``limit_bytes`` (None: all
    :data:`N_BINS`); the estimate is affine in the window."""
    if limit_bytes is None:
        return N_BINS
    args = (n_variants, n_frequencies, n_keys, chunk, workers)
    base = montecarlo_memory_bytes(*args, window_bins=0)
    per_bin = montecarlo_memory_bytes(*args, window_bins=1) - base
    return int(min(max((limit_bytes - RUN_BYTES - base) // per_bin, 0), N_BINS))


def montecarlo_memory_bytes(n_variants: int, n_frequencies: int, n_keys: int, chunk: int,
                            workers: int = 1,
                            window_bins: int = HISTOGRAM_WINDOW_BINS) -> int:
    """Peak memory [bytes] of a Monte Carlo study, the larger of its two phases.

    While the chunks run: each running chunk (:data:`CHUNK_VARIANT_BYTES` per variant,
    :data:`CHUNK_POINT_BYTES` per variant and frequency), the rows of the variants done
    (:data:`VARIANT_ROW_BYTES` and their deviations) and :data:`HISTOGRAM_COPIES` merged
    histograms. When they are gathered: the rows twice (the segments and their
    concatenation), their 6 x 6 cross-couplings in dB, and the histograms. The histogram
    is taken over :data:`HISTOGRAM_WINDOW_BINS` bins, the window its counts occupy on the
    shipped tolerances (measured; wider tolerances widen it). Plus the plan's
    inputs on the grid (:data:`PLAN_POINT_BYTES` per frequency) and
    :data:`WORKER_PROCESS_BYTES` per local worker process beyond this one. The chunks
    bound the working set, so more variants cost time and only their rows' memory.

    Parameters
    ----------
    n_variants, n_frequencies, n_keys : int
        Variants, grid points and varied tolerance keys.
    chunk : int
        Variants per chunk.
    workers : int
        Chunks running at once in local processes (1: in this process; 0: on a Dask
        cluster, which holds them elsewhere); each local worker beyond the first holds one
        histogram more (its chunk's).
    window_bins : int
        The histogram's window [bins] (default :data:`HISTOGRAM_WINDOW_BINS`).
    """
    n, nf = int(n_variants), int(n_frequencies)
    running = max(int(workers), 1) * min(int(chunk), n)
    row = VARIANT_ROW_BYTES + 8 * int(n_keys)
    histogram = 6 * nf * min(int(window_bins), N_BINS) * 8 * (
        HISTOGRAM_COPIES + max(int(workers) - 1, 0))
    chunks = 0 if workers == 0 else running * (CHUNK_VARIANT_BYTES + CHUNK_POINT_BYTES * nf)
    while_running = chunks + n * row + histogram
    gathering = n * (2 * row + 36 * 8) + histogram
    return int(max(while_running, gathering) + PLAN_POINT_BYTES * nf
               + max(int(workers) - 1, 0) * WORKER_PROCESS_BYTES)


def chunk_ranges(n_variants: int, chunk: int) -> list[tuple[int, int]]:
    """``[(start, stop), ...]`` cutting ``n_variants`` into chunks of ``chunk``."""
    if n_variants < 1 or chunk < 1:
        raise ModelError(f"expected at least one variant and chunk >= 1, got "
                         f"{n_variants} variants, chunk {chunk}")
    return [(s, min(s + chunk, n_variants)) for s in range(0, n_variants, chunk)]


# --------------------------------------------------------------------------- results
@dataclass(frozen=True)
class MonteCarloResult:
    """The reduced Monte Carlo.

    Attributes
    ----------
    n_variants : int
    keys : tuple of str
        The varying config keys.
    deviations : (n, P) float ndarray
        Each variant's deviation from nominal [the keys' units] (re-drawn from the seed).
    status, condition, min_margin, band_margin, cross_coupling
        Per variant, as in :class:`Segment`.
    frequency_hz : (nfreq,) float ndarray
    percentiles : tuple of float
        (5, 50, 95) [%].
    band_db : (3, nfreq, 6) float ndarray
        Those percentiles of ``20 log10 |T_ii|`` over the solved variants [dB].
    nominal_db : (nfreq, 6) float ndarray
        ``20 log10 |T_ii|`` of the nominal model [dB].
    histogram : Histogram
        The merged histogram (its occupied bins).
    nominal_min_margin, nominal_band_margin : (6,) float ndarray
    nominal_cross_coupling : (6, 6) float ndarray
    """

    n_variants: int
    keys: tuple[str, ...]
    deviations: np.ndarray
    status: np.ndarray
    condition: np.ndarray
    min_margin: np.ndarray
    band_margin: np.ndarray
    cross_coupling: np.ndarray
    frequency_hz: np.ndarray
    percentiles: tuple[float, ...]
    band_db: np.ndarray
    nominal_db: np.ndarray
    histogram: Histogram
    nominal_min_margin: np.ndarray
    nominal_band_margin: np.ndarray
    nominal_cross_coupling: np.ndarray
    band_hz: tuple[float, float]

    @property
    def solved(self) -> np.ndarray:
        return self.status <= DIRECT

    @property
    def probability_met(self) -> np.ndarray:
        """Per DOF: fraction of all variants with margin >= 1 over the whole grid."""
        return (self.min_margin >= 1).mean(axis=0)

    @property
    def probability_met_band(self) -> np.ndarray:
        """Per DOF: fraction of all variants with margin >= 1 in ``band_hz``."""
        return (self.band_margin >= 1).mean(axis=0)

    @property
    def cross_coupling_db(self) -> np.ndarray:
        """(n, 6, 6) [dB]; NaN for a variant not solved, the diagonal 0 dB, a zero
        coupling :data:`~hamsas_cli.units.COUPLING_FLOOR_DB`."""
        with np.errstate(divide="ignore", invalid="ignore"):
            return amplitude_db(self.cross_coupling, COUPLING_FLOOR_DB)

    @property
    def worst_cross_coupling_db(self) -> np.ndarray:
        """(n,) the largest off-diagonal cross-coupling of each variant [dB]."""
        off = ~np.eye(6, dtype=bool)
        return self.cross_coupling_db[:, off].max(axis=1)


def percentile_db(counts: np.ndarray, percentiles: Sequence[float] = PERCENTILES,
                  offset: int = 0) -> np.ndarray:
    """Percentiles of the binned deviations [dB]: (len(percentiles), ...) of counts' lead.

    ``counts[..., k]`` holds global bin ``offset + k`` (:class:`Histogram`). The rank
    ``q n / 100`` is located in the cumulative counts and interpolated linearly inside its
    bin (so within one :data:`BIN_WIDTH_DB` of the sample percentile); in the underflow or
    overflow bin it is -inf or +inf; NaN where there are no counts.
    """
    counts = np.asarray(counts)
    width = counts.shape[-1]
    total = counts.sum(axis=-1)
    cumulative = np.cumsum(counts, axis=-1)
    out = []
    for q in percentiles:
        rank = q / 100 * total
        k = np.minimum((cumulative < rank[..., None]).sum(axis=-1), width - 1)
        below = np.take_along_axis(cumulative, k[..., None], -1)[..., 0] - np.take_along_axis(
            counts, k[..., None], -1)[..., 0]
        inside = np.take_along_axis(counts, k[..., None], -1)[..., 0]
        with np.errstate(divide="ignore", invalid="ignore"):
            fraction = np.clip(np.where(inside > 0, (rank - below) / inside, 0.5), 0, 1)
        k = k + offset  # the global bin
        value = -RANGE_DB + (k - 1 + fraction) * BIN_WIDTH_DB
        value = np.where(k == 0, -np.inf, np.where(k == N_BINS - 1, np.inf, value))
        out.append(np.where(total > 0, value, np.nan))
    return np.array(out)


def summarize(plan: MonteCarloPlan, partial: Partial, n_variants: int) -> MonteCarloResult:
    """The result of the merged partial of variants ``0 .. n_variants - 1``."""
    segments = sorted(partial.segments, key=lambda s: s.start)
    starts = [s.start for s in segments]
    lengths = [len(s.status) for s in segments]
    if starts != list(np.cumsum([0, *lengths[:-1]])) or sum(lengths) != n_variants:
        raise ModelError(f"the chunks cover {sum(lengths)} variants from {starts[:3]}...: "
                         f"expected 0 .. {n_variants - 1} once each")

    def cat(name: str) -> np.ndarray:
        return np.concatenate([getattr(s, name) for s in segments])

    nf = len(plan.frequency_hz)
    histogram = partial.histogram or Histogram(N_BINS // 2, np.zeros((6, nf, 1), np.int64))
    nominal_db = power_db(plan.nominal_abs2).T                              # (f, 6)
    band = np.moveaxis(percentile_db(histogram.counts, offset=histogram.offset), 1, 2)
    band = band + nominal_db[None]                                               # (3, f, 6)
    nominal = plan.nominal
    if nominal is None:  # a plan not made by plan_montecarlo
        nominal = evaluate(plan, np.zeros((1, len(plan.model.keys))))
    return MonteCarloResult(
        n_variants, plan.model.keys,
        sample_deviations(plan.tolerances, plan.seed, 0, n_variants),
        cat("status"), cat("condition"), cat("min_margin"), cat("band_margin"),
        cat("cross_coupling"), plan.frequency_hz, PERCENTILES, band, nominal_db, histogram,
        nominal.min_margin[0], nominal.band_margin[0], nominal.cross_coupling[0],
        plan.band_hz)
