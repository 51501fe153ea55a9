"""Decibels, written once: every dB in hamsas (tables, files, figures) comes from here."""

from __future__ import annotations

import math

import numpy as np

DB_PER_NEPER = 20 / math.log(10)
"""dB per neper: ``20 log10 |H| = DB_PER_NEPER * ln |H|`` (the fit works in ``ln |H|``)."""

COUPLING_FLOOR_DB = -300.0
"""Where an exactly zero cross-coupling is stored in files and sweeps [dB]."""

ROUND_OFF_COUPLING_DB = -180.0
"""Cross-couplings below this are round-off, and tables say so instead of a number [dB].

A relative asymmetry ``e`` of one IP flexure couples x into yaw at about
``20 log10 e - 8`` dB on the baseline (-68 dB for 1e-6, -88 dB for 1e-7: ``hamsas
coupling``), so -180 dB would need ``e`` ~ 1e-9.5 (no part is made that well), while the
symmetric model's solve leaves -197 to -236 dB from floating-point round-off alone."""


def amplitude_db(ratio: np.ndarray | complex | float, floor_db: float = -math.inf
                 ) -> np.ndarray:
    """``20 log10 |ratio|`` [dB] of an amplitude ratio (a transmissibility, an ASD ratio).

    Parameters
    ----------
    ratio : array_like, real or complex
        The ratio; its modulus is taken.
    floor_db : float
        Lowest value returned [dB]: an exact zero gives ``floor_db`` (``-inf`` by default;
        figures use a finite floor so that a zero stays on a log axis).
    """
    with np.errstate(divide="ignore"):
        return np.maximum(20 * np.log10(np.abs(ratio)), floor_db)


def power_db(ratio: np.ndarray | float) -> np.ndarray:
    """``10 log10 ratio`` [dB] of a power ratio (``|T|^2``, a PSD ratio); zero gives -inf."""
    with np.errstate(divide="ignore"):
        return 10 * np.log10(ratio)
