"""Seismic noise budget (T060037 sec. 5): ground ASDs through the transmissibility.

Pure functions of arrays. The six ground inputs are taken incoherent, so the table's
PSD in DOF ``i`` is ``S_i = sum_j |T_ij|^2 S_j`` (a budget whose terms are the six
ground DOFs, in the spirit of pygwinc's noise budgets). Cumulative RMS is integrated
from the top of the grid down; the margin is requirement / filtered ASD.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hamsas_cli import dofs
from hamsas_cli.errors import DataError, ModelError

INPUT_BYTES_PER_POINT = 170
"""The noise inputs on the grid (ground ASDs, requirement, phase velocity) and their
making, per frequency [bytes] (tracemalloc: 166 at 1e5 points)."""

TERM_COPIES = 2.5
"""Peak of :func:`noise_budget`, in ``(nfreq, 6, 6)`` float arrays: ``|T|``, its square,
and the terms (tracemalloc: 734 B per point = 2.5 x 288 + the DOF curves)."""

KEPT_BYTES_PER_POINT = 6 * 6 * 8 + 4 * 6 * 8
"""What a variant's budgets keep per frequency [bytes]: the terms and four DOF curves
(filtered, requirement, ground, cumulative RMS; measured 432)."""


def requirement_per_dof(requirement_translation_asd: np.ndarray, lever_arm_m: float
                        ) -> np.ndarray:
    """The requirement of each table DOF, (nfreq, 6): the translation one [m/sqrt(Hz)] for
    x, y, z, and divided by the lever arm [rad/sqrt(Hz)] for rx, ry, rz (the note's ~1 m
    arm of the triple-pendulum frame)."""
    req = np.asarray(requirement_translation_asd, dtype=float)
    return np.stack([req / lever_arm_m if d in dofs.ANGULAR_DOFS else req for d in dofs.TABLE_DOFS],
                    axis=-1)


def filtered_psd_terms(transmissibility: np.ndarray, ground_asd: np.ndarray) -> np.ndarray:
    """Each ground DOF's contribution to each table DOF's PSD.

    Parameters
    ----------
    transmissibility : (..., nfreq, 6, 6) complex ndarray
        ``T[k, i, j]``, table DOF ``i`` per ground DOF ``j`` (leading axes: many models).
    ground_asd : (nfreq, 6) float ndarray
        Ground ASD of each ground DOF [m/sqrt(Hz) or rad/sqrt(Hz)].

    Returns
    -------
    (..., nfreq, 6, 6) float ndarray
        ``|T_ij|^2 S_j`` [m^2/Hz or rad^2/Hz]; sum over the last axis for the total.
    """
    return np.abs(transmissibility) ** 2 * (np.asarray(ground_asd) ** 2)[:, None, :]


def cumulative_rms(frequency_hz: np.ndarray, asd: np.ndarray) -> np.ndarray:
    """RMS accumulated from the top of the grid down: ``sqrt(int_f^fmax S df)``.

    Between grid points the PSD is taken as a power law (a straight line in log-log),
    which integrates exactly: ``int S df = S_k f_k [(f_{k+1}/f_k)^(a+1) - 1] / (a+1)``.
    Steep seismic spectra (f^-4 and worse) are then integrated without the bias a
    trapezoid on a log grid would give.

    Parameters
    ----------
    frequency_hz : (nfreq,) float ndarray
        Increasing frequencies [Hz] > 0.
    asd : (..., nfreq) float ndarray
        ASD > 0 on that grid (any leading axes).

    Returns
    -------
    (..., nfreq) float ndarray
        Cumulative RMS, same units as ``asd * sqrt(Hz)``; the last point is 0.
    """
    f = np.asarray(frequency_hz, dtype=float)
    psd = np.maximum(np.asarray(asd, dtype=float) ** 2, np.finfo(float).tiny)
    ratio = f[1:] / f[:-1]
    slope = np.diff(np.log(psd), axis=-1) / np.log(ratio)
    p = slope + 1
    near_minus_one = np.abs(p) < 1e-9
    safe_p = np.where(near_minus_one, 1.0, p)
    segment = psd[..., :-1] * f[:-1] * np.where(
        near_minus_one, np.log(ratio), np.expm1(safe_p * np.log(ratio)) / safe_p)
    tail = np.cumsum(segment[..., ::-1], axis=-1)[..., ::-1]
    zero = np.zeros(psd.shape[:-1] + (1,))
    return np.sqrt(np.concatenate([tail, zero], axis=-1))


@dataclass(frozen=True)
class ViolationBand:
    """A contiguous frequency band where the filtered ASD exceeds the requirement.

    Attributes
    ----------
    start_hz, stop_hz : float
        Band edges [Hz], the crossings interpolated in log-log between grid points
        (a band touching the grid's end stops there).
    worst_factor : float
        Largest filtered / requirement in the band (> 1).
    worst_frequency_hz : float
        Where it is.
    """

    start_hz: float
    stop_hz: float
    worst_factor: float
    worst_frequency_hz: float


def violation_bands(frequency_hz: np.ndarray, ratio: np.ndarray) -> list[ViolationBand]:
    """Bands where ``ratio = filtered / requirement > 1``, with their worst factor."""
    f = np.asarray(frequency_hz, dtype=float)
    over = ratio > 1
    if not np.any(over):
        return []
    edges = np.flatnonzero(np.diff(over.astype(int)))
    starts = ([0] if over[0] else []) + [e + 1 for e in edges if over[e + 1]]
    stops = [e for e in edges if over[e]] + ([len(f) - 1] if over[-1] else [])
    log_f = np.log(f)
    with np.errstate(divide="ignore"):
        log_r = np.log(ratio)  # -inf where the table does not move (zero PSD)

    def crossing(k: int) -> float:  # between grid points k and k + 1, where log ratio = 0
        if np.isneginf(log_r[k]):  # from zero: the power law reaches 1 at the next point
            return float(f[k + 1])
        t = -log_r[k] / (log_r[k + 1] - log_r[k])
        return float(np.exp(log_f[k] + t * (log_f[k + 1] - log_f[k])))

    bands = []
    for i0, i1 in zip(starts, stops, strict=True):
        worst = i0 + int(np.argmax(ratio[i0 : i1 + 1]))
        bands.append(ViolationBand(
            start_hz=crossing(i0 - 1) if i0 > 0 else float(f[0]),
            stop_hz=crossing(i1) if i1 < len(f) - 1 else float(f[-1]),
            worst_factor=float(ratio[worst]),
            worst_frequency_hz=float(f[worst]),
        ))
    return bands


@dataclass(frozen=True)
class DofBudget:
    """The noise budget of one table DOF for one IP variant.

    Attributes
    ----------
    dof : str
        Table DOF (``x y z rx ry rz``).
    frequency_hz : (nfreq,) float ndarray
        The grid [Hz].
    unit : str
        ``m`` or ``rad``: ASDs are in unit/sqrt(Hz), RMS in unit.
    ground_asd, filtered_asd, requirement_asd : (nfreq,) float ndarray
        The same DOF's ground ASD, the table's ASD, and the requirement (angular DOFs:
        translation requirement / lever arm).
    contributions_psd : (nfreq, 6) float ndarray
        Table PSD from each ground DOF (``|T_ij|^2 S_j``), summing to ``filtered_asd**2``.
    cumulative_rms : (nfreq,) float ndarray
        RMS of the table motion above each frequency.
    bands : list of ViolationBand
        Where the requirement is violated.
    """

    dof: str
    frequency_hz: np.ndarray
    unit: str
    ground_asd: np.ndarray
    filtered_asd: np.ndarray
    requirement_asd: np.ndarray
    contributions_psd: np.ndarray
    cumulative_rms: np.ndarray
    bands: list[ViolationBand]

    @property
    def margin(self) -> np.ndarray:
        """Requirement / filtered ASD (> 1: met); +inf where the table does not move in
        this DOF (a zero PSD: no input reaches it there), which meets any requirement."""
        with np.errstate(divide="ignore"):
            return self.requirement_asd / self.filtered_asd

    @property
    def met(self) -> bool:
        return not self.bands


def _require_finite(frequency_hz: np.ndarray, total: np.ndarray, terms: np.ndarray,
                    transmissibility: np.ndarray, ground_asd: np.ndarray) -> None:
    """One line naming the first table DOF and frequency whose PSD is not finite, and why:
    the ground ASD (its square overflows: a data error) or the transmissibility."""
    bad = np.argwhere(~np.isfinite(total))
    if not bad.size:
        return
    k, i = (int(v) for v in bad[0])
    j = int(np.argmax(np.where(np.isfinite(terms[k, i]), terms[k, i], np.inf)))
    dof, ground_dof = dofs.TABLE_DOFS[i], dofs.TABLE_DOFS[j]
    asd, t = float(np.asarray(ground_asd)[k, j]), complex(transmissibility[k, i, j])
    where = (f"noise budget: the table {dof} PSD at {float(frequency_hz[k]):.6g} Hz is "
             f"{float(total[k, i])} (ground {ground_dof}: ASD {asd:.3g} "
             f"{dofs.unit(ground_dof)}/sqrt(Hz), |T| = {abs(t):.3g})")
    with np.errstate(over="ignore"):
        overflows = not np.isfinite(np.square(asd))
    if overflows:
        raise DataError(f"{where}: expected a ground ASD whose square is a float (below "
                        "1e154)")
    raise ModelError(f"{where}: expected a finite transmissibility")


def noise_budget_memory_bytes(n_points: int, budgets: int = 1) -> int:
    """Peak memory [bytes] of the noise inputs and of ``budgets`` variants' budgets kept
    at once, on ``n_points`` frequencies (the transmissibilities not included:
    :func:`hamsas_cli.solve.transmissibility.transmissibility_memory_bytes`).

    The inputs (:data:`INPUT_BYTES_PER_POINT`), the budgets kept
    (:data:`KEPT_BYTES_PER_POINT` each) and one budget's working set
    (:data:`TERM_COPIES` float ``(nfreq, 6, 6)`` arrays).
    """
    n = int(n_points)
    working = TERM_COPIES * n * 36 * 8
    return int(n * INPUT_BYTES_PER_POINT + max(int(budgets) - 1, 0) * n * KEPT_BYTES_PER_POINT
               + working)


def noise_budget(
    frequency_hz: np.ndarray,
    transmissibility: np.ndarray,
    ground_asd: np.ndarray,
    requirement_translation_asd: np.ndarray,
    lever_arm_m: float,
) -> dict[str, DofBudget]:
    """The six DOF budgets of one variant.

    Parameters
    ----------
    frequency_hz : (nfreq,) float ndarray
        Grid [Hz].
    transmissibility : (nfreq, 6, 6) complex ndarray
        Ground-to-table transmissibility on that grid (DOF order ``x y z rx ry rz``).
    ground_asd : (nfreq, 6) float ndarray
        Ground ASD per ground DOF [m/sqrt(Hz), rad/sqrt(Hz)].
    requirement_translation_asd : (nfreq,) float ndarray
        Requirement on translation [m/sqrt(Hz)].
    lever_arm_m : float
        Converts it for the angular DOFs: requirement [rad/sqrt(Hz)] = above / lever arm.

    Raises
    ------
    DataError, ModelError
        If a table PSD is not finite (a ground ASD whose square overflows, or a
        non-finite transmissibility), naming the DOF and the frequency.
    """
    with np.errstate(over="ignore", invalid="ignore"):  # an overflow is refused just below
        terms = filtered_psd_terms(transmissibility, ground_asd)
        total = terms.sum(axis=-1)
    _require_finite(frequency_hz, total, terms, transmissibility, ground_asd)
    filtered = np.sqrt(total)
    rms = cumulative_rms(frequency_hz, filtered.T)
    requirement = requirement_per_dof(requirement_translation_asd, lever_arm_m)
    budgets = {}
    for i, dof in enumerate(dofs.TABLE_DOFS):
        req = requirement[:, i]
        budgets[dof] = DofBudget(
            dof=dof, frequency_hz=np.asarray(frequency_hz), unit=dofs.unit(dof),
            ground_asd=ground_asd[:, i],
            filtered_asd=filtered[:, i], requirement_asd=req,
            contributions_psd=terms[:, i, :], cumulative_rms=rms[i],
            bands=violation_bands(frequency_hz, filtered[:, i] / req),
        )
    return budgets
