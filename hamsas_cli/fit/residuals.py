"""What the residual ``ln(measured / model)`` shows: significant bands, described in words,
and the points no model should be fitted to -- measurement lines and isolated points.

A band is where a running mean of ``r / sigma`` is significant (> :data:`SIGNIFICANCE`
standard errors), described as a resonance, a low-frequency gain error, a slope change, a
phase lag, or a peak at another DOF's mode (docs/fitting.md, "Residual"); it counts
against a fit at the noise only beyond :func:`band_threshold` standard errors, what noise
alone exceeds anywhere in the measurement with a chance :data:`FALSE_ALARM`.

Pure: arrays in, small result objects out.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np

from hamsas_cli.fit.noise import SIGMA_FLOOR
from hamsas_cli.units import DB_PER_NEPER

SIGNIFICANCE = 4.0
"""Fewest standard errors of the running mean that make a band, however few the points."""

FALSE_ALARM = 0.00135
"""Chance that noise alone makes a band anywhere in one measurement: that of the chi^2
test's 3 sigma (its one-sided Gaussian tail), so that a fit at the noise is called so by
both tests alike."""


def band_threshold(points: int) -> float:
    """Standard errors the running mean must exceed for a band in a measurement of
    ``points`` points: the look-elsewhere of :data:`FALSE_ALARM` over every place a band
    could be. The running mean is tried at each point, in magnitude and phase, either sign:
    ``4 points`` Gaussian tails, so by the union bound a threshold ``z`` with
    ``4 points Q(z) = FALSE_ALARM`` (``Q`` the upper tail of the unit normal) keeps the
    chance of a band in noise below :data:`FALSE_ALARM` (the bound is close: neighbouring
    means share all but one point, yet their excursions beyond ~4.5 standard errors are
    rare enough to count nearly alone; 600 points: 4.87, against 4.81 found for a chance of
    0.1 % in 20000 simulated noise-only measurements). At least :data:`SIGNIFICANCE`."""
    from scipy.special import ndtri

    return max(SIGNIFICANCE, float(-ndtri(FALSE_ALARM / (4 * max(points, 1)))))


@dataclass(frozen=True)
class ResidualBand:
    """A frequency band where the residual is significant."""

    start_hz: float
    stop_hz: float
    peak_hz: float
    magnitude_db: float  # residual (data / model) at the peak [dB]
    phase_deg: float  # residual phase at the peak [deg]
    significance: float  # peak |running mean| in standard errors
    description: str
    chance: bool = False  # within what noise alone makes somewhere (below band_threshold)


@dataclass(frozen=True)
class MeasurementLine:
    """A narrow line in the measurement (mains and its harmonics, an injected line): a few
    points far off their neighbours, reported and given no weight -- not a resonance."""

    frequency_hz: float
    points: tuple[int, ...]
    deviation_db: float  # data minus the running median of its neighbours, at the line
    label: str  # "60 Hz mains (harmonic 1)", "coherence dip", ...
    kind: Literal["measurement line", "isolated point"] = "measurement line"


LINE_SIGMA = 1e3
"""Standard error given to a measurement line's points (weight ~ 0, no NaN in the sums)."""
WEIGHTLESS_SIGMA = LINE_SIGMA / 10
"""A standard error of ``ln|H|`` at or above this [neper] (870 dB) carries no information:
the point is not counted among the residuals (chi^2 test, BIC). A line's point (at
:data:`LINE_SIGMA`) is one; so is one whose coherence is so low, for its averages, that
the estimate says nothing (coherence < 5e-6 at 10 averages)."""
_MAINS_HZ = (50.0, 60.0)
LINE_SIGNIFICANCE = 6.0
"""Standard errors off the neighbours' median that make a point part of a line."""


def measurement_lines(frequency_hz: np.ndarray, data_log: np.ndarray, sigma: np.ndarray,
                      coherence: np.ndarray | None) -> list[MeasurementLine]:
    """Narrow lines: runs of at most 3 points whose log response departs from the running
    median of its 9 neighbours by > :data:`LINE_SIGNIFICANCE` standard errors (``sigma``,
    per point: 6 has a chance ~1e-8 per point for noise) or sit on a local coherence dip
    (below the neighbours' median by 0.2), and that are within 1 % of a mains harmonic (50
    or 60 Hz times 1..10); off a harmonic, a run must be both. A line so incoherent that
    its standard error hides it (coherence 0.02 at 59.9 Hz, blind case b2024_005) is found
    by its dip. A mechanical resonance has neither a dip nor a width of 3 points, and
    stays fitted."""
    n = len(frequency_hz)
    if n < 15:
        return []
    half = 4
    median = _running_median(data_log, half)
    dev = np.abs(data_log - median)
    hot = dev > LINE_SIGNIFICANCE * np.maximum(sigma, SIGMA_FLOOR)
    if coherence is not None:
        cpad = np.pad(coherence, half, mode="edge")
        cmed = np.median(np.lib.stride_tricks.sliding_window_view(cpad, 2 * half + 1), axis=1)
        dip = coherence < cmed - 0.2
    else:
        dip = np.zeros(n, bool)
    lines: list[MeasurementLine] = []
    # runs of flagged points, found on the whole mask at once: (start, stop inclusive)
    flagged = np.concatenate([[False], hot | dip, [False]]).astype(np.int8)
    edges = np.flatnonzero(np.diff(flagged))
    for i, j in zip(edges[::2], edges[1::2] - 1, strict=True):  # a few runs, not points
        if not (j - i < 3 and i > 0 and j < n - 1):
            continue
        k = i + int(np.argmax(dev[i:j + 1]))
        fk = float(frequency_hz[k])
        mains = [(base, h) for base in _MAINS_HZ for h in range(1, 11)
                 if abs(fk / (base * h) - 1) < 0.01]
        if mains:  # off the neighbours, or incoherent with the drive, at a mains harmonic
            base, h = mains[0]
            label = f"{base:g} Hz mains" + (f" (harmonic {h})" if h > 1 else "")
        elif dip[i:j + 1].any() and hot[i:j + 1].any():
            label = "line with a coherence dip"
        else:
            continue
        lines.append(MeasurementLine(fk, tuple(range(int(i), int(j) + 1)),
                                     float(DB_PER_NEPER * (data_log[k] - median[k]).real),
                                     label))
    return lines


def _running_median(values: np.ndarray, half: int) -> np.ndarray:
    """Median of each point's ``2 half + 1`` neighbours (itself included), real and
    imaginary parts apart; the ends repeat the end values."""
    window = np.lib.stride_tricks.sliding_window_view(np.pad(values, half, mode="edge"),
                                                      2 * half + 1)
    return np.median(window.real, axis=1) + 1j * np.median(window.imag, axis=1)


def isolated_points(frequency_hz: np.ndarray, log_ratio: np.ndarray, sigma: np.ndarray
                    ) -> list[MeasurementLine]:
    """Single points of the residual ``ln(measured / model)`` more than
    :data:`LINE_SIGNIFICANCE` standard errors off the running median of their 9
    neighbours while both adjacent points are within :data:`QUIET_SIGMA`: a glitch, or a
    feature narrower than the frequency resolution -- either way one point says nothing a
    model could be fitted to. Reported and given no weight, as measurement lines are. For
    noise alone a point is off by 6 sigma with a chance ~2e-9."""
    n = len(frequency_hz)
    if n < 15:
        return []
    median = _running_median(log_ratio, 4)
    z = np.abs(log_ratio - median) / np.maximum(sigma, SIGMA_FLOOR)
    padded = np.pad(z, 1, mode="edge")  # (the ends: their median is their own value)
    quiet = (padded[:-2] < QUIET_SIGMA) & (padded[2:] < QUIET_SIGMA)
    return [MeasurementLine(float(frequency_hz[k]), (int(k),),
                            float(DB_PER_NEPER * (log_ratio[k] - median[k]).real),
                            "a glitch, or narrower than the resolution", "isolated point")
            for k in np.flatnonzero((z > LINE_SIGNIFICANCE) & quiet)]


QUIET_SIGMA = 3.0
"""Standard errors within which an isolated point's neighbours must lie."""


def residual_bands(frequency_hz: np.ndarray, log_ratio: np.ndarray, sigma: np.ndarray,
                   other_modes: Sequence[tuple[float, str]] = (),
                   sigma_phase: np.ndarray | None = None) -> list[ResidualBand]:
    """Bands where the residual is significant, each described in words.

    A running mean over ``w`` points (about a twentieth of a decade, at least 5) of the
    normalised residual, times ``sqrt(w)``, is its significance in standard errors; runs
    above :data:`SIGNIFICANCE` in magnitude or phase are bands, their starts and
    descriptions. A band whose significance does not pass :func:`band_threshold` of the
    measurement's points is marked ``chance``: noise alone makes one so strong somewhere
    in the measurement more often than :data:`FALSE_ALARM`, so it says nothing against a
    fit at the noise (:func:`~hamsas_cli.fit.modelfit.score` does not count it); it still
    tells the candidates where to look.
    """
    f = np.asarray(frequency_hz)
    n = len(f)
    if n < 8:
        return []
    decades = math.log10(f[-1] / f[0]) or 1.0
    w = int(max(5, min(n // 4, round(n / decades / 20))))
    kernel = np.ones(w) / w
    zm = np.convolve(log_ratio.real / sigma, kernel, mode="same") * math.sqrt(w)
    sp = sigma if sigma_phase is None else sigma_phase
    zp = np.convolve(log_ratio.imag / sp, kernel, mode="same") * math.sqrt(w)
    # Edges: the "same" convolution pads with zeros; rescale to the points really averaged.
    counts = np.convolve(np.ones(n), np.ones(w), mode="same")
    zm *= np.sqrt(w / counts)
    zp *= np.sqrt(w / counts)
    smooth = DB_PER_NEPER * np.convolve(log_ratio.real, np.ones(w), mode="same") / counts
    sig = np.maximum(np.abs(zm), np.abs(zp))
    # Runs of significant points, found on the whole mask at once: points at most ``w``
    # apart (the running mean's width) belong to one band; (first, last) index of each.
    idx = np.flatnonzero(sig > SIGNIFICANCE)
    if idx.size == 0:
        return []
    cut = np.flatnonzero(np.diff(idx) > w)
    firsts, lasts = idx[np.r_[0, cut + 1]], idx[np.r_[cut, idx.size - 1]]
    bands, threshold = [], band_threshold(n)
    for i, j in zip(firsts.tolist(), lasts.tolist(), strict=True):  # a few bands, not points
        sl = slice(i, j + 1)
        weight = 1 / sigma[sl] ** 2
        smooth_db = smooth[sl]
        k = i + int(np.argmax(np.abs(zm[sl]) + np.abs(zp[sl])))
        peak_db = float(DB_PER_NEPER * np.sum(weight * log_ratio.real[sl]) / np.sum(weight))
        peak_deg = float(np.degrees(np.sum(weight * log_ratio.imag[sl]) / np.sum(weight)))
        desc = _describe(f, i, j, k, smooth_db, log_ratio, other_modes)
        top = float(sig[sl].max())
        bands.append(ResidualBand(float(f[i]), float(f[j]), float(f[k]), peak_db, peak_deg,
                                  top, desc, top <= threshold))
    return bands


def _describe(f: np.ndarray, i: int, j: int, k: int, smooth_db: np.ndarray,
              log_ratio: np.ndarray, other_modes: Sequence[tuple[float, str]]) -> str:
    n = len(f)
    lo, hi, fk = f[i], f[j], f[k]
    mean_db = float(np.mean(smooth_db))
    phase = np.degrees(log_ratio.imag[i : j + 1])
    near = [(fm, d) for fm, d in other_modes if lo <= fm <= hi or abs(math.log(fm / fk)) < 0.05]
    if i == 0 and j < n - 1:
        return f"low-frequency gain error of {mean_db:+.2g} dB below {hi:.3g} Hz"
    if j == n - 1 and i > 0:
        trend = smooth_db[-1] - smooth_db[0]
        lag = float(np.mean(phase[-max(1, len(phase) // 4):]))
        extra = f", phase {lag:+.0f} deg" if abs(lag) > 3 else ""
        return f"slope change above {lo:.3g} Hz ({trend:+.2g} dB by {hi:.3g} Hz{extra})"
    if near:
        fm, d = near[0]
        return f"peak at another DOF's mode: {d} at {fm:.3g} Hz (band {lo:.3g}-{hi:.3g} Hz)"
    if np.all(phase < 0) and len(phase) > 3 and phase[-1] < phase[0]:
        return f"phase lag growing with frequency over {lo:.3g}-{hi:.3g} Hz"
    if j - i < 2:  # one or two points: no width to read a Q from
        return (f"narrow feature near {fk:.3g} Hz (at the frequency resolution; "
                f"{float(smooth_db[k - i]):+.2g} dB)")
    return (f"extra resonance near {fk:.3g} Hz (Q ~ {fk / (hi - lo):.2g}; "
            f"{float(smooth_db[k - i]):+.2g} dB)")
