"""The noise model of a measured transfer function: the standard error of each point.

The standard random error of a transfer-function estimate from ``n`` averages with
coherence ``gamma^2`` is, for ``ln|H|`` and for the phase [rad] alike (Bendat & Piersol,
*Random Data*, sec. 9.2.4)::

    sigma = sqrt((1 - gamma^2) / (2 n gamma^2)).

Without coherence the scatter is measured from the data: the robust spread of the second
differences of the log residual in a sliding window. In both cases a global scale ``s``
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


def second_difference_scatter(z: np.ndarray) -> float:
    """Robust standard deviation of white noise from its second differences
    (``var(z[i-1] - 2 z[i] + z[i+1]) = 6 var(z)``)."""
    if len(z) < 5:
        return float("nan")
    d = z[:-2] - 2 * z[1:-1] + z[2:]
    mad = np.median(np.abs(d - np.median(d)))
    return float(1.4826 * mad / math.sqrt(6))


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
    parts). The scale is measured from its second differences; never below 1 when the
    coherence gives ``sigma`` (it may only inflate it; one scale for magnitude and phase,
    which share ``sigma``); without coherence, measured for each part alone (the
    magnitude and the phase of a measurement scatter differently); never below the model's
    own precision (a noise-free input). Returns the magnitude's sigma, the phase's (None:
    the same) and the overall scale.
    """
    half = len(z) // 2
    parts = [second_difference_scatter(z[:half]), second_difference_scatter(z[half:])]
    parts = [s if math.isfinite(s) else 1.0 for s in parts]
    scale = math.sqrt(np.mean(np.square(parts)))
    if coherent:
        return np.maximum(sigma * max(scale, 1.0), SIGMA_FLOOR), None, scale
    return (np.maximum(sigma * parts[0], SIGMA_FLOOR),
            np.maximum(sigma * parts[1], SIGMA_FLOOR), scale)
