"""Decibels and config-key units, written once: every dB in hamsas (tables, files, figures)
and every unit read from a config key's name (HDF5 ``units``, axis labels) comes from here."""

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


KEY_SUFFIX_UNITS = (
    ("_m_per_rthz", "m/Hz^(1/2)"), ("_kg_m2", "kg m^2"), ("_m_s2", "m/s^2"),
    ("_n_s_m", "N s/m"), ("_m_s", "m/s"), ("_hz", "Hz"), ("_kg", "kg"), ("_m", "m"),
    ("_s", "s"), ("_rad", "rad"), ("_db", "dB"),
)
"""(suffix of a config key's name, astropy unit string), longest suffix first."""


def key_unit(key: str) -> str:
    """Astropy unit string of a config key, read from its name (``""``: dimensionless)."""
    name = key.split(".")[-1]
    return next((unit for suffix, unit in KEY_SUFFIX_UNITS if name.endswith(suffix)), "")
