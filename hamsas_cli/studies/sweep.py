"""Parameter sweeps: a product grid of config values -> features of each model.

``KEY=start:stop:n`` (linear), ``KEY=log:start:stop:n`` (log-spaced) or ``KEY=v1,v2,...``
for any config key, and ``ip_frequency_hz`` (or ``ip.frequency_hz``) for the IP tuning.
Each grid point is a validated config; its model is assembled from the elements (cheap,
a few ms), and the models' transmissibilities are solved together, batched over variants
and frequencies (:func:`batch_transmissibility`), in blocks of models whose working
memory stays under :data:`BLOCK_BYTES` (:func:`sweep_features`); the features reduce
each model to a few numbers, so only the blocks' responses are ever held.
:func:`sweep_memory_bytes` estimates the whole (docs/reliability.md).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from hamsas_cli.config.dotted import apply_overrides
from hamsas_cli.config.parameters import Parameters, validate
from hamsas_cli.config.types import IP_FREQUENCY as IP_FREQUENCY_RANGE
from hamsas_cli.errors import ConfigError, ModelError
from hamsas_cli.model.assembly import Model, check_static_stability, statically_stable
from hamsas_cli.model.support import support_factors
from hamsas_cli.noise.budget import cumulative_rms, filtered_psd_terms, requirement_per_dof
from hamsas_cli.solve.batch import batch_modal_form, batch_modal_response
from hamsas_cli.solve.features import NOTE_BAND_HZ, cross_coupling
from hamsas_cli.solve.kernel import MODAL_CONDITION_LIMIT, batch_direct_response
from hamsas_cli.solve.transmissibility import singular_point_error, undamped_on_grid
from hamsas_cli.studies.tune import coupled_mode_of
from hamsas_cli.units import COUPLING_FLOOR_DB, amplitude_db

IP_FREQUENCY = ("ip_frequency_hz", "ip.frequency_hz")  # the IP tuning (not a config key)

POINT_BYTES = 90_000
"""Memory a sweep point keeps [bytes]: its validated Parameters and assembled Model
(tracemalloc on the baseline: 82 kB), plus its features."""

RESPONSE_COPIES = 3.5
"""Peak of the batched modal solve and the features, in complex ``(nfreq, 6, 6)``
responses per model: the result, the real and imaginary parts, the weights and the
element-major copy (tracemalloc on the baseline: 1980 B per model and frequency = 3.4 x
576 B; tests/test_memory.py). The rare ill-conditioned points (the stacked direct solve)
take ~3x more."""

BLOCK_BYTES = 256 * 10**6
"""Working memory of one block of sweep points [bytes] (:func:`sweep_features`)."""


@dataclass(frozen=True)
class Axis:
    """One swept parameter: its key and how its values are made, not the values.

    ``size`` is known from the spec's integers, so the grid's size (:func:`grid_size`) and
    memory are checked before any axis or product is built (``0.01:0.05:100000000000``
    would be 800 GB); :attr:`values` builds the array when asked.
    """

    key: str
    size: int
    first: float = math.nan
    last: float = math.nan
    log: bool = False
    listed: tuple[float, ...] | None = None

    @property
    def values(self) -> np.ndarray:
        """The axis's values, shape (size,)."""
        if self.listed is not None:
            return np.array(self.listed, dtype=float)
        return (np.geomspace if self.log else np.linspace)(self.first, self.last, self.size)


def parse_axis(spec: str) -> Axis:
    """``KEY=start:stop:n``, ``KEY=log:start:stop:n`` or ``KEY=v1,v2,...`` -> Axis.

    An IP-frequency axis (:data:`IP_FREQUENCY`) is held to the range of
    ``ip_variants.*.frequency_hz`` (:data:`hamsas_cli.config.types.IP_FREQUENCY`); other
    keys are validated with each point's config (:func:`configure`).
    """
    if "=" not in spec:
        raise ConfigError(f"--set {spec!r}: expected KEY=start:stop:n, KEY=log:start:stop:n "
                          "or KEY=v1,v2,...")
    key, _, text = spec.partition("=")
    key, text = key.strip(), text.strip()
    try:
        if ":" in text:
            parts = text.split(":")
            log = parts[0] == "log"
            if len(parts) != 3 + log:
                raise ValueError
            start, stop, n = (float(parts[-3]), float(parts[-2]), int(parts[-1]))
            if n < 1 or (log and (start <= 0 or stop <= 0)):
                raise ValueError
            axis = Axis(key, n, start, stop, log)
            ends: tuple[float, ...] = (start, stop)
        else:
            ends = tuple(float(v) for v in text.split(","))
            axis = Axis(key, len(ends), listed=ends)
    except ValueError:
        raise ConfigError(f"--set {spec!r}: expected KEY=start:stop:n (n >= 1), "
                          "KEY=log:start:stop:n (start, stop > 0) or KEY=v1,v2,...") from None
    if not all(math.isfinite(v) for v in ends):
        raise ConfigError(f"--set {spec!r}: expected finite values")
    if key in IP_FREQUENCY:  # the ends bound every value of a linear or log axis
        for v in ends:
            IP_FREQUENCY_RANGE.check(f"--set {key}", v)
    return axis


def parse_axes(specs: Sequence[str]) -> list[Axis]:
    """The axes of ``hamsas sweep --set ...`` (:func:`parse_axis`), each key once: a key
    swept twice is refused, as a YAML key given twice is (the last one would win silently
    and repeat every point)."""
    axes = [parse_axis(spec) for spec in specs]
    seen: dict[str, str] = {}
    for axis, spec in zip(axes, specs, strict=True):
        key = IP_FREQUENCY[0] if axis.key in IP_FREQUENCY else axis.key
        if key in seen:
            raise ConfigError(f"--set {spec!r}: {axis.key} is swept twice (also by --set "
                              f"{seen[key]!r}): expected each key once")
        seen[key] = spec
    return axes


def grid_size(axes: Sequence[Axis]) -> int:
    """Points of the product grid (an exact integer, whatever its size)."""
    return math.prod(a.size for a in axes)


def grid_points(axes: Sequence[Axis]) -> np.ndarray:
    """The product grid, shape (npoints, naxes), first axis slowest."""
    mesh = np.meshgrid(*(a.values for a in axes), indexing="ij")
    return np.stack([m.ravel() for m in mesh], axis=-1).astype(float)


def configure(base: Parameters, axes: Sequence[Axis], point: Sequence[float], source: str
              ) -> tuple[Parameters, float]:
    """The validated parameters and IP frequency of one grid point."""
    data = base.model_dump(mode="python")
    ip_frequency = base.ip_variants[0].frequency_hz
    overrides = []
    for axis, value in zip(axes, point, strict=True):
        if axis.key in IP_FREQUENCY:
            ip_frequency = IP_FREQUENCY_RANGE.check(f"--set {axis.key}", float(value))
        else:
            v = float(value)  # integral values as YAML ints, so integer keys validate
            overrides.append(f"{axis.key}={int(v) if v.is_integer() else v!r}")
    data = apply_overrides(data, overrides, source)
    where = ", ".join(f"{a.key}={float(v):g}" for a, v in zip(axes, point, strict=True))
    return validate(data, f"{source} (sweep point {where})"), ip_frequency


def batch_transmissibility(models: Sequence[Model], frequency_hz: np.ndarray,
                           first_point: int = 0) -> np.ndarray:
    """Ground-to-table T of many models on one grid: (nmodels, nfreq, 6, 6).

    The models' matrices are stacked and solved together by the Monte Carlo's batched
    pole-residue solver (:mod:`hamsas_cli.solve.batch`), with the stacked direct solve for
    the models whose modal basis is ill-conditioned (as ``solver="auto"`` does for one).
    A model with an undamped mode on a grid frequency is refused as
    :func:`hamsas_cli.solve.transmissibility.transmissibility` refuses it, naming the
    sweep point (``first_point``: the index of ``models[0]`` in the sweep).
    """
    first = models[0]
    if any(m.coordinates != first.coordinates or not np.array_equal(m.output, first.output)
           for m in models):
        raise ModelError("sweep points give models with different coordinates")
    matrices = {k: np.stack([getattr(m, k) for m in models])
                for k in ("mass", "stiffness", "damping", "loss")}
    k_ff = matrices["stiffness"][:, :first.n_free, :first.n_free]
    unstable = np.flatnonzero(~statically_stable(k_ff))
    if unstable.size:
        check_static_stability(models[int(unstable[0])])  # raises, naming the direction
    f = np.asarray(frequency_hz, dtype=float)
    form = batch_modal_form(matrices, first.output, first.n_free)
    on_mode = undamped_on_grid(form.poles, f)                                    # (b, p)
    hit = np.flatnonzero(np.isfinite(on_mode).any(axis=1))
    if hit.size:  # the per-model solver's check and words (transmissibility)
        k = int(hit[0])
        error = singular_point_error(models[k], float(np.nanmin(on_mode[k])))
        raise ModelError(f"sweep point {first_point + k + 1}: {error}")
    out = np.empty((len(models), len(f), *first.output[:, first.n_free:].shape), complex)
    modal = form.condition <= MODAL_CONDITION_LIMIT
    rows = np.flatnonzero(modal)
    if rows.size:
        out[rows] = batch_modal_response(form.take(rows), f)
    rows = np.flatnonzero(~modal)
    if rows.size:
        out[rows] = batch_direct_response({k: v[rows] for k, v in matrices.items()},
                                          first.output, first.n_free, f)
    if not np.all(np.isfinite(out)):
        raise ModelError("a sweep point's dynamic stiffness is singular on the grid (an "
                         "undamped mode on a grid point): give the elements finite Q")
    if any(m.support for m in models):  # a support frame's S_j on each ground column
        out *= np.stack([support_factors(m.support, f) for m in models])[:, :, None, :]
    return out


def _model_working_bytes(n_frequencies: int) -> float:
    """One sweep point's share of a block's working set [bytes]: :data:`RESPONSE_COPIES`
    complex ``(nfreq, 6, 6)`` responses."""
    return RESPONSE_COPIES * int(n_frequencies) * 36 * 16


def block_size(n_frequencies: int) -> int:
    """Sweep points per block: their working set (:func:`_model_working_bytes`) within
    :data:`BLOCK_BYTES`, at least one."""
    return max(1, int(BLOCK_BYTES // _model_working_bytes(n_frequencies)))


def sweep_memory_bytes(n_sweep_points: int, n_frequencies: int) -> int:
    """Peak memory [bytes] of a sweep: its points (:data:`POINT_BYTES` each, their
    configs and models), the noise inputs on the grid, and one block of responses
    (:func:`block_size` points x ``n_frequencies`` x :data:`RESPONSE_COPIES` x 36 x 16
    bytes, as :func:`sweep_features` solves them).

    Parameters
    ----------
    n_sweep_points : int
        Points of the product grid (:func:`grid_size`).
    n_frequencies : int
        Frequencies of the noise grid (``noise.frequency_grid.points``).
    """
    n, nf = int(n_sweep_points), int(n_frequencies)
    block = min(n, block_size(nf))
    return n * POINT_BYTES + int(nf * 10 * 8 + block * _model_working_bytes(nf))  # exact in n


def sweep_features(models: Sequence[Model], frequency_hz: np.ndarray, ground_asd: np.ndarray,
                   requirement_asd: np.ndarray, lever_arm_m: float) -> dict[str, np.ndarray]:
    """:func:`features` of every model, solved (:func:`batch_transmissibility`) in blocks
    of :func:`block_size` models: the same arrays as one batch, in bounded memory.

    Raises
    ------
    ModelError
        A point whose model is unstable, or has an undamped mode on a grid frequency.
    """
    f = np.asarray(frequency_hz, dtype=float)
    step = block_size(len(f))
    parts = [features(f, batch_transmissibility(models[start:start + step], f, start),
                      ground_asd, requirement_asd, lever_arm_m)
             for start in range(0, len(models), step)]  # blocks of models, not one by one
    return {name: np.concatenate([part[name] for part in parts]) for name in parts[0]}


def coupled_mode_hz(model: Model) -> float:
    """The ~1.2 Hz mode [Hz] (:func:`hamsas_cli.studies.tune.coupled_mode_of`), NaN if there is
    none."""

    mode = coupled_mode_of(model)
    return math.nan if mode is None else mode


def features(frequency_hz: np.ndarray, transmissibility: np.ndarray, ground_asd: np.ndarray,
             requirement_asd: np.ndarray, lever_arm_m: float) -> dict[str, np.ndarray]:
    """Features of many models' transmissibilities ``(nmodels, nfreq, 6, 6)``, vectorised.

    Returns arrays of shape (nmodels,) [or (nmodels, 6) per table DOF]:
    ``min_margin`` (requirement / filtered ASD, minimum over the grid), ``rms_m_or_rad``,
    ``min_margin_x_0.8_1.5hz`` (the note's band), ``t_x_10hz_db`` and ``t_z_10hz_db``
    (the saturation levels), ``max_cross_coupling_db``.
    """

    f = np.asarray(frequency_hz)
    filtered = np.sqrt(filtered_psd_terms(transmissibility, ground_asd).sum(-1))
    margin = requirement_per_dof(requirement_asd, lever_arm_m)[None] / filtered
    band = (f >= NOTE_BAND_HZ[0]) & (f <= NOTE_BAND_HZ[1])
    k10 = int(np.argmin(np.abs(np.log(f / 10.0))))
    at_10hz = abs(np.log(f[k10] / 10.0)) < 0.05  # a grid point within 5 % of 10 Hz
    coupling = cross_coupling(transmissibility, lever_arm_m)  # (nmodels, 6, 6)
    off = ~np.eye(6, dtype=bool)
    return {
        "min_margin": margin.min(axis=1),
        "rms_m_or_rad": cumulative_rms(f, np.moveaxis(filtered, 1, -1))[..., 0],
        "min_margin_x_0.8_1.5hz": (margin[:, band, 0].min(axis=1) if band.any()
                                   else np.full(len(margin), np.nan)),
        "t_x_10hz_db": (amplitude_db(transmissibility[:, k10, 0, 0]) if at_10hz
                        else np.full(len(margin), np.nan)),
        "t_z_10hz_db": (amplitude_db(transmissibility[:, k10, 2, 2]) if at_10hz
                        else np.full(len(margin), np.nan)),
        "max_cross_coupling_db": amplitude_db(coupling[:, off].max(axis=-1), COUPLING_FLOOR_DB),
    }
