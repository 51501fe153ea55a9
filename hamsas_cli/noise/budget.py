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
    log_f, log_r = np.log(f), np.log(ratio)

    def crossing(k: int) -> float:  # between grid points k and k + 1, where log ratio = 0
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
        """Requirement / filtered ASD (> 1: met)."""
        return self.requirement_asd / self.filtered_asd

    @property
    def met(self) -> bool:
        return not self.bands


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
    """
    terms = filtered_psd_terms(transmissibility, ground_asd)
    filtered = np.sqrt(terms.sum(axis=-1))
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
