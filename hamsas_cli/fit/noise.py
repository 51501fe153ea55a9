"""The noise model of a measured transfer function: the standard error of each point.

The standard random error of a transfer-function estimate from ``n`` averages with
coherence ``gamma^2`` is, for ``ln|H|`` and for the phase [rad] alike (Bendat & Piersol,
*Random Data*, sec. 9.2.4)::

    sigma = sqrt((1 - gamma^2) / (2 n gamma^2)).

Without coherence the scatter is measured from the data: the robust spread of the second
differences of the log residual in a sliding window, and at least the scatter of a sensor
floor -- additive noise at the table sensor, whose share of ``ln H`` grows as ``1 / |H|``
where the response dips (a notch, the roll-off above the modes; coherence would have shown
it there, a sliding window of a hundred points averages it away)::

    sigma^2 = a + b / |H|^2,

``a`` and ``b`` fitted to the squared second differences (:func:`floor_scatter`). In both
cases a global scale ``s``
(the scatter of the second differences over the whole normalised residual, which a smooth
misfit hardly touches) inflates ``sigma`` when the data scatter more than the coherence
says (``s`` is never allowed to shrink it). docs/fitting.md, "Noise model".

Pure: arrays in, arrays out.
"""

from __future__ import annotations

import math

import numpy as np

SIGMA_FLOOR = 1e-7
"""Smallest standard error of ``ln|H|`` used [neper]: the model's own precision (the
solvers agree to ~1e-10 relative), so that a noise-free input is fitted, not divided by 0."""
NOISE_FREE_SIGMA = 1e-6
"""A median standard error below this [neper] (1e-5 dB) marks the input as noise-free."""
COHERENCE_CLIP = 1e-6
"""Coherence is clipped to [1e-6, 1 - 1e-9] for sigma (0: weight ~ 0; 1: finite)."""


def standard_error(coherence: np.ndarray, averages: int) -> np.ndarray:
    """Random error of ``ln|H|`` (and of the phase [rad]) of a transfer-function estimate,
    ``sqrt((1 - g) / (2 n g))`` for coherence ``g`` and ``n`` averages."""
    g = np.clip(np.asarray(coherence, dtype=float), COHERENCE_CLIP, 1 - 1e-9)
    return np.sqrt((1 - g) / (2 * averages * g))


def coherence_for(sigma: float, averages: int) -> float:
    """The coherence at which :func:`standard_error` is ``sigma`` [neper] for ``averages``:
    ``1 / (1 + 2 n sigma^2)`` (its formula solved for ``gamma^2``); a lower coherence
    gives a larger error."""
    return 1 / (1 + 2 * averages * sigma**2)


def second_difference_scatter(z: np.ndarray) -> float:
    """Robust standard deviation of white noise from its second differences
    (``var(z[i-1] - 2 z[i] + z[i+1]) = 6 var(z)``)."""
    if len(z) < 5:
        return float("nan")
    d = z[:-2] - 2 * z[1:-1] + z[2:]
    mad = np.median(np.abs(d - np.median(d)))
    return float(1.4826 * mad / math.sqrt(6))


SCATTER_CLIP = 5.0
"""Robust standard deviations at which :func:`efficient_scatter` clips a second difference
(a Gaussian one exceeds it with a chance 6e-7: the clip costs no efficiency)."""


def efficient_scatter(z: np.ndarray) -> float:
    """Standard deviation of white noise from its second differences, their root mean
    square clipped at :data:`SCATTER_CLIP` robust standard deviations
    (:func:`second_difference_scatter`). Where the noise scale is measured from the data
    alone (no coherence), the chi^2 test compares the residual with it: the median's
    scatter (its efficiency is 37 %: +-7 % on 600 points) would fail a clean fit one time
    in three, the root mean square's moves with the residual's own (their ratio scatters as
    a chi^2 of the points)."""
    s = second_difference_scatter(z)
    if not math.isfinite(s):
        return s
    d = z[:-2] - 2 * z[1:-1] + z[2:]
    return float(np.sqrt(np.mean(np.minimum(d**2, 6 * (SCATTER_CLIP * s) ** 2)) / 6))


def local_scatter(log_ratio: np.ndarray, window: int | None = None) -> np.ndarray:
    """Point-by-point noise of a log residual without coherence: the robust scatter of its
    second differences (real and imaginary parts pooled) in a sliding window.

    The window (default: a sixth of the points, at least 31) trades locality for the
    scatter of the estimate itself, ~ 1 / sqrt(window) (15 % at 31 points).
    """
    if window is None:
        window = max(31, len(log_ratio) // 6)
    window |= 1  # odd: centred on its point
    window = min(window, len(log_ratio) - 1 + len(log_ratio) % 2)  # odd, <= n
    d = np.zeros(len(log_ratio))
    d[1:-1] = np.abs(log_ratio[:-2] - 2 * log_ratio[1:-1] + log_ratio[2:])
    d[0], d[-1] = d[1], d[-2]
    half = window // 2
    padded = np.pad(d, half, mode="edge")
    windows = np.lib.stride_tricks.sliding_window_view(padded, window)
    # |complex second difference| of white noise of sigma per part: its median is
    # sqrt(6 ln 4) sigma = 2.884 sigma (Rayleigh distribution).
    return np.maximum(np.median(windows, axis=1) / (math.sqrt(6 * math.log(4))), 1e-6)


def scaled_sigma(z: np.ndarray, sigma: np.ndarray, coherent: bool
                 ) -> tuple[np.ndarray, np.ndarray | None, float]:
    """The standard errors scaled by the scatter the residual really has.

    ``z`` is the residual normalised by ``sigma`` (``(2n,)``: magnitude parts, then phase
    parts). The scale is measured from its second differences (without coherence by
    :func:`efficient_scatter`); never below 1 when the
    coherence gives ``sigma`` (it may only inflate it; one scale for magnitude and phase,
    which share ``sigma``); without coherence, measured for each part alone (the
    magnitude and the phase of a measurement scatter differently); never below the model's
    own precision (a noise-free input). Returns the magnitude's sigma, the phase's (None:
    the same) and the overall scale.
    """
    half = len(z) // 2
    estimate = second_difference_scatter if coherent else efficient_scatter
    parts = [estimate(z[:half]), estimate(z[half:])]
    parts = [s if math.isfinite(s) else 1.0 for s in parts]
    scale = math.sqrt(np.mean(np.square(parts)))
    if coherent:
        return np.maximum(sigma * max(scale, 1.0), SIGMA_FLOOR), None, scale
    return (np.maximum(sigma * parts[0], SIGMA_FLOOR),
            np.maximum(sigma * parts[1], SIGMA_FLOOR), scale)


FLOOR_ITERATIONS = 6
"""Reweighting passes of :func:`floor_scatter` (its two coefficients settle in 3-4)."""
FLOOR_CLIP = 20.0
"""A squared second difference counts at most this many times the model's mean (an
exponential variable exceeds it with a chance e^-20: only a sharp misfit does)."""


def floor_scatter(log_ratio: np.ndarray, log_magnitude: np.ndarray) -> np.ndarray:
    """Point-by-point noise of a log residual without coherence, as an in-band part and a
    sensor floor: ``sigma^2 = a + b / |H|^2`` [neper^2].

    ``log_magnitude`` is ``ln |H|`` of the data (its running median over 5 points is the
    ``|H|`` used: a wider one would fill a sharp notch). The squared complex second
    differences of the residual, over 12, have mean ``(s_(i-1)^2 + 4 s_i^2 + s_(i+1)^2) /
    6`` and an exponential distribution; ``a, b >= 0`` are their maximum-likelihood
    values, by reweighted least squares
    (:data:`FLOOR_ITERATIONS`; each square clipped at :data:`FLOOR_CLIP` times its mean).
    """
    n = len(log_ratio)
    if n < 5:
        return np.full(n, 1e-6)
    d = np.abs(log_ratio[:-2] - 2 * log_ratio[1:-1] + log_ratio[2:]) ** 2 / 12
    window = np.lib.stride_tricks.sliding_window_view(np.pad(log_magnitude, 2, mode="edge"), 5)
    u = np.exp(-2 * np.median(window, axis=1))
    u = u / np.median(u)  # (b's scale: the median point's floor share)
    v = (u[:-2] + 4 * u[1:-1] + u[2:]) / 6
    design = np.stack([np.ones(n - 2), v], axis=1)
    coef = np.array([np.median(d) / math.log(2), 0.0])  # (the median of an exponential)
    for _ in range(FLOOR_ITERATIONS):
        mean = np.maximum(design @ coef, 1e-30)
        y = np.minimum(d, FLOOR_CLIP * mean)
        w = 1 / mean**2
        coef = np.linalg.lstsq(design * np.sqrt(w)[:, None], y * np.sqrt(w), rcond=None)[0]
        if np.any(coef < 0):  # one of them at 0: the other alone
            alone = 1 if coef[0] < 0 else 0
            x = design[:, alone]
            coef = np.zeros(2)
            coef[alone] = max(float(np.sum(w * x * y) / np.sum(w * x * x)), 0.0)
    return np.maximum(np.sqrt(coef[0] + coef[1] * u), 1e-6)


LOCAL_EXCESS = 1.5
"""Factor by which the local scatter must exceed the in-band-and-floor model to replace it
at a point (its own scatter over a window of a hundred points is ~15 %: 1.5 is 3 of it)."""


def scatter_sigma(log_ratio: np.ndarray, log_magnitude: np.ndarray) -> np.ndarray:
    """The standard error of ``ln|H|`` without coherence: the in-band part with a sensor
    floor (:func:`floor_scatter`, smooth: two numbers fitted to every point), or the local
    scatter (:func:`local_scatter`) where it exceeds that by :data:`LOCAL_EXCESS` (noise
    the response's dips do not explain: a weak drive in part of the band)."""
    floor = floor_scatter(log_ratio, log_magnitude)
    local = local_scatter(log_ratio)
    return np.where(local > LOCAL_EXCESS * floor, local, floor)
