"""Scalar features of a transmissibility that studies compare: cross-couplings, margins.

Pure functions of arrays; the sweeps, Monte Carlo and ``hamsas coupling`` reduce each
model to these.
"""

from __future__ import annotations

import numpy as np

from hamsas_cli import dofs
from hamsas_cli.errors import ModelError

#: The band where T060037 finds the horizontal requirement violated (sec. 5) [Hz].
NOTE_BAND_HZ = (0.8, 1.5)


def band_mask(frequency_hz: np.ndarray, band_hz: tuple[float, float] = NOTE_BAND_HZ
              ) -> np.ndarray:
    """Grid points inside a band; a one-line error if there are none (a grid too short)."""

    f = np.asarray(frequency_hz)
    mask = (f >= band_hz[0]) & (f <= band_hz[1])
    if not mask.any():
        raise ModelError(f"the frequency grid {f.min():g}-{f.max():g} Hz has no point in the "
                         f"{band_hz[0]:g}-{band_hz[1]:g} Hz band this study reports on: "
                         "expected a grid that covers it (noise.frequency_grid)")
    return mask


def half_power_band(resonance_hz, quality_factor):
    """The half-power points ``f0 (1 -+ 1/(2Q))`` [Hz] of a resonance at ``f0`` [Hz] of
    quality factor ``Q`` (scalars or arrays): where a lightly damped peak's power falls to
    half, ``|f - f0| = f0 / (2 Q)`` to first order in ``1/Q``. Returns ``(low, high)``."""
    half_width = 1 / (2 * quality_factor)
    return resonance_hz * (1 - half_width), resonance_hz * (1 + half_width)


def lever_arm_units(lever_arm_m: float) -> np.ndarray:
    """(6, 6) factors that make ``T_ij / T_jj`` dimensionless: a rotation per translation
    [rad/m] times the lever arm, a translation per rotation [m/rad] divided by it."""
    out_angular, in_angular = dofs.IS_ANGULAR[:, None], dofs.IS_ANGULAR[None, :]
    return np.where(out_angular & ~in_angular, lever_arm_m,
                    np.where(~out_angular & in_angular, 1 / lever_arm_m, 1.0))


def cross_coupling(transmissibility: np.ndarray, lever_arm_m: float = 1.0) -> np.ndarray:
    """Worst relative cross-coupling ``max_f |T_ij| / |T_jj|`` [1], shape (6, 6).

    ``T_ij`` (table DOF ``i`` per ground DOF ``j``) is compared with the direct path of
    the same input, ``T_jj``, at each frequency; mixed translation/rotation pairs are made
    dimensionless with the lever arm (m/rad divided by it, rad/m multiplied), as the note
    turns angles into displacements with its ~1 m arm. The diagonal is 1.
    """
    t = np.abs(np.asarray(transmissibility))
    direct = np.diagonal(t, axis1=-2, axis2=-1)[..., None, :]
    units = lever_arm_units(lever_arm_m)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(direct > 0, t / direct, 0.0) * units
    return ratio.max(axis=-3)

