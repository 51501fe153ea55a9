"""Measurement chain of the blind benchmark: what a table sensor reads, its response, noise.

Everything here acts on a complex response (nfreq,) and is written from the physics of
the instruments, independently of hamsas. Time convention e^{+i omega t} (a lag is a
negative phase), as in scipy.signal and DTT.
"""

from __future__ import annotations

import numpy as np
from blind_model import DOFS, GRAVITY_M_S2
from scipy import signal


def sensor_row(frequency_hz, dof, lever_arm_m=0.0, coupling=None):
    """Weights of the six table motions in what one table sensor reads.

    A horizontal inertial sensor tilted by r_y reads a_x - g r_y, i.e. a displacement
    x + g r_y / omega^2 (likewise y - g r_x / omega^2). An x sensor at y = l (off the yaw
    axis) reads x - l r_z, a y sensor at x = l reads y + l r_z. A coupling adds
    ``epsilon`` times another DOF (a sensor whose axis is not the DOF's); a lever arm or
    an epsilon may be an (nfreq,) array (an axis that rocks on its mount).

    Parameters
    ----------
    frequency_hz : numpy.ndarray
        (nfreq,) grid [Hz], > 0.
    dof : str
        The DOF the sensor is meant to read.
    lever_arm_m : float or numpy.ndarray, optional
        l [m] for an x or y sensor (0: on the yaw axis), or (nfreq,) complex l(f).
    coupling : dict, optional
        ``{other_dof: epsilon}`` [reading unit per unit of the other DOF], each a float
        or an (nfreq,) complex array.

    Returns
    -------
    numpy.ndarray
        (nfreq, 6) complex weights, in ``DOFS`` order.
    """
    f = np.asarray(frequency_hz, dtype=float)
    row = np.zeros((f.size, 6), dtype=complex)
    row[:, DOFS.index(dof)] = 1.0
    tilt = GRAVITY_M_S2 / (2 * np.pi * f) ** 2
    rx, ry, rz = DOFS.index("rx"), DOFS.index("ry"), DOFS.index("rz")
    if dof == "x":
        row[:, ry] += tilt
        row[:, rz] -= lever_arm_m
    elif dof == "y":
        row[:, rx] -= tilt
        row[:, rz] += lever_arm_m
    elif np.any(lever_arm_m):
        raise ValueError(f"a lever arm needs an x or y sensor, not {dof}")
    for other, epsilon in (coupling or {}).items():
        row[:, DOFS.index(other)] += epsilon
    return row


def sensor_reading(response, row, input_dof):
    """What the sensor reads per unit ground motion of ``input_dof``.

    Parameters
    ----------
    response : numpy.ndarray
        (nfreq, 6, 6) table motion per ground coordinate.
    row : numpy.ndarray
        (nfreq, 6) weights from :func:`sensor_row`.
    input_dof : str
        The ground DOF driven.

    Returns
    -------
    numpy.ndarray
        (nfreq,) complex reading.
    """
    return np.einsum("kj,kj->k", row, response[:, :, DOFS.index(input_dof)])


def ladder_shelf(frequency_hz, section_gains, corners_hz):
    """A distributed calibration shelf: first-order sections with spread corners,
    prod_k (g_k + i f/f_k) / (1 + i f/f_k).

    Each section is a lag-lead step of low-frequency gain g_k and pole f_k (zero at
    g_k f_k): the product tends to prod g_k far below the lowest corner and to 1 far
    above the highest. With the corners a factor 2-5 apart it is no n-pole shelf of one
    corner (that one puts every pole at f_c and every zero at g^(1/n) f_c).

    Parameters
    ----------
    frequency_hz : numpy.ndarray
        (nfreq,) grid [Hz].
    section_gains : sequence of float
        (m,) g_k, each section's gain far below its corner.
    corners_hz : sequence of float
        (m,) f_k [Hz], the sections' poles.

    Returns
    -------
    numpy.ndarray
        (nfreq,) complex factor.
    """
    s = 1j * np.asarray(frequency_hz, dtype=float)[:, None] / np.asarray(corners_hz)[None, :]
    return np.prod((np.asarray(section_gains)[None, :] + s) / (1.0 + s), axis=1)


def biquad_shelf(frequency_hz, low_gain, corner_hz, damping_ratio):
    """A calibration shelf with a complex pole pair:
    (g + 2 sqrt(g) s + s^2) / (1 + 2 zeta s + s^2), s = i f / f_c.

    The gain is g far below the corner and 1 far above it; the poles are a pair of
    damping ratio zeta at f_c, the zeros a real double zero at sqrt(g) f_c (zeta 1).
    A sensor's H_true/H_nominal has both pairs complex, its zeros at the nominal
    0.2 Hz with Q 0.707 (zeta 0.707); the draws keep sqrt(g) f_c away from 0.2 Hz.

    Parameters
    ----------
    frequency_hz : numpy.ndarray
        Grid [Hz].
    low_gain : float
        g, the gain far below the corner.
    corner_hz : float
        f_c [Hz], the poles' frequency.
    damping_ratio : float
        zeta of the poles (0.3-0.6: a shallow overshoot near the corner).

    Returns
    -------
    numpy.ndarray
        Complex factor.
    """
    s = 1j * np.asarray(frequency_hz, dtype=float) / corner_hz
    return (low_gain + 2.0 * np.sqrt(low_gain) * s + s ** 2) / (1.0 + 2.0 * damping_ratio * s
                                                               + s ** 2)


def rocking_coupling(frequency_hz, low_coefficient, mount_hz, quality_factor):
    """Coupling coefficient of a sensor whose axis rocks on its mount's resonance,
    c(f) = c0 / (1 - (f/f_m)^2 + i f / (f_m Q)).

    The mount's tilt follows the drive as a damped oscillator does: the static
    misalignment c0 below f_m, c0 Q at it, falling as c0 (f_m/f)^2 above.

    Parameters
    ----------
    frequency_hz : numpy.ndarray
        Grid [Hz].
    low_coefficient : float
        c0 [reading unit per unit of the other DOF], the coupling far below f_m.
    mount_hz : float
        f_m [Hz], the mount's rocking resonance.
    quality_factor : float
        Its Q.

    Returns
    -------
    numpy.ndarray
        Complex c(f).
    """
    r = np.asarray(frequency_hz, dtype=float) / mount_hz
    return low_coefficient / (1.0 - r ** 2 + 1j * r / quality_factor)


def delay(frequency_hz, delay_s):
    """Readout time delay exp(-i omega tau).

    Parameters
    ----------
    frequency_hz : numpy.ndarray
        Grid [Hz].
    delay_s : float
        Delay tau [s].

    Returns
    -------
    numpy.ndarray
        Complex factor.
    """
    return np.exp(-2j * np.pi * np.asarray(frequency_hz) * delay_s)


def butterworth(frequency_hz, order, corner_hz, kind):
    """Analog Butterworth filter response (scipy.signal.butter + freqs).

    Parameters
    ----------
    frequency_hz : numpy.ndarray
        Grid [Hz].
    order : int
        Filter order.
    corner_hz : float
        -3 dB frequency [Hz].
    kind : {"low", "high"}
        Low- or high-pass.

    Returns
    -------
    numpy.ndarray
        Complex response at the grid.
    """
    b, a = signal.butter(order, 2 * np.pi * corner_hz, btype=kind, analog=True)
    _, h = signal.freqs(b, a, worN=2 * np.pi * np.asarray(frequency_hz))
    return h


def second_order_sensor(frequency_hz, natural_hz, quality_factor):
    """Displacement response of a second-order inertial sensor, -w^2 / (w0^2 - w^2 + i w w0/Q).

    Parameters
    ----------
    frequency_hz : numpy.ndarray
        Grid [Hz].
    natural_hz : float
        Proof-mass resonance [Hz].
    quality_factor : float
        Its Q.

    Returns
    -------
    numpy.ndarray
        Complex response (tends to 1 far above the resonance).
    """
    w = 2 * np.pi * np.asarray(frequency_hz)
    w0 = 2 * np.pi * natural_hz
    return -(w ** 2) / (w0 ** 2 - w ** 2 + 1j * w * w0 / quality_factor)


def mount_resonance(frequency_hz, resonance_hz, quality_factor, amplitude):
    """Multiplicative resonant term 1 + a f^2 / (f_r^2 - f^2 + i f f_r / Q).

    Parameters
    ----------
    frequency_hz : numpy.ndarray
        Grid [Hz].
    resonance_hz : float
        f_r [Hz].
    quality_factor : float
        Q.
    amplitude : float
        a (about the modal-mass fraction).

    Returns
    -------
    numpy.ndarray
        Complex factor.
    """
    f = np.asarray(frequency_hz)
    return 1.0 + amplitude * f ** 2 / (resonance_hz ** 2 - f ** 2
                                       + 1j * f * resonance_hz / quality_factor)


def coherence_model(response, band_coherence, floor_db, minimum=0.05):
    """Coherence of a swept measurement against an output sensor noise floor.

    gamma^2 = gamma_band^2 / (1 + (N / |T|)^2), N the floor relative to the ground motion.

    Parameters
    ----------
    response : numpy.ndarray
        Complex true measured response.
    band_coherence : float
        gamma^2 where the signal is far above the floor.
    floor_db : float
        Sensor floor [dB re the ground motion].
    minimum : float, optional
        Lower clip (a real estimate is never exactly incoherent; it also bounds sigma).

    Returns
    -------
    numpy.ndarray
        gamma^2 per point.
    """
    floor = 10 ** (floor_db / 20)
    with np.errstate(divide="ignore"):   # a nil response (a path the model lacks): gamma^2 0
        gamma2 = band_coherence / (1.0 + (floor / np.abs(response)) ** 2)
    return np.clip(gamma2, minimum, 1.0)


def sigma_from_coherence(coherence, averages):
    """Random error of ln|H| and of the phase, sqrt((1 - g^2) / (2 n g^2)) (Bendat & Piersol).

    Parameters
    ----------
    coherence : numpy.ndarray
        gamma^2.
    averages : int
        Number of averages n.

    Returns
    -------
    numpy.ndarray
        sigma per point.
    """
    return np.sqrt((1.0 - coherence) / (2.0 * averages * coherence))


def add_noise(response, sigma, rng):
    """Multiplicative log-normal noise, H = T exp(e_m + i e_p), e ~ N(0, sigma).

    Parameters
    ----------
    response : numpy.ndarray
        Complex response.
    sigma : numpy.ndarray
        Per-point sigma.
    rng : numpy.random.Generator
        Source of the draws.

    Returns
    -------
    numpy.ndarray
        Noisy response.
    """
    e_m = rng.normal(0.0, 1.0, response.shape) * sigma
    e_p = rng.normal(0.0, 1.0, response.shape) * sigma
    return response * np.exp(e_m + 1j * e_p)


def mains_lines(frequency_hz, response, coherence, rng, line_hz=60.0):
    """Mains pick-up: narrow extra peaks at 60, 120, 180 Hz and a coherence dip there.

    The line is not coherent with the ground drive: the estimate at the nearest bin (and,
    10 dB weaker, its two neighbours) gets a spurious term of 6-20 dB above |T|, and the
    coherence there drops as an incoherent power ratio P = |spur / T|^2 makes it,
    gamma^2 / (1 + P), clipped at 0.02.

    Parameters
    ----------
    frequency_hz : numpy.ndarray
        Grid [Hz].
    response : numpy.ndarray
        Noisy measured response (modified copy returned).
    coherence : numpy.ndarray
        Coherence column (modified copy returned).
    rng : numpy.random.Generator
        Draws.
    line_hz : float, optional
        Mains frequency.

    Returns
    -------
    response, coherence : numpy.ndarray
        With the lines.
    lines : list of dict
        Bins touched and amplitudes.
    """
    response = response.copy()
    coherence = coherence.copy()
    lines = []
    for harmonic in (1, 2, 3):
        f_line = harmonic * line_hz
        if f_line > frequency_hz[-1] or f_line < frequency_hz[0]:
            continue
        k = int(np.argmin(np.abs(np.log(frequency_hz / f_line))))
        for offset, scale_db in ((0, 0.0), (-1, -10.0), (1, -10.0)):
            j = k + offset
            if not 0 <= j < len(frequency_hz):
                continue
            level_db = rng.uniform(6.0, 20.0) + scale_db - 4.0 * (harmonic - 1)
            ratio = 10 ** (level_db / 20)
            response[j] += np.abs(response[j]) * ratio * np.exp(2j * np.pi * rng.uniform())
            coherence[j] = max(coherence[j] / (1.0 + ratio ** 2), 0.02)
            lines.append({"frequency_hz": float(frequency_hz[j]), "level_db": float(level_db),
                          "coherence": float(coherence[j])})
    return response, coherence, lines


def outliers(response, rng, count):
    """A few glitched points: magnitude and phase kicked, coherence left as it was.

    Parameters
    ----------
    response : numpy.ndarray
        Noisy measured response (modified copy returned).
    rng : numpy.random.Generator
        Draws.
    count : int
        Number of points.

    Returns
    -------
    response : numpy.ndarray
        With the outliers.
    indices : list of int
        Where.
    """
    response = response.copy()
    idx = np.sort(rng.choice(np.arange(5, len(response) - 5), size=count, replace=False))
    for j in idx:
        kick = rng.choice([-1, 1]) * rng.uniform(0.5, 1.5) + 1j * rng.choice([-1, 1]) \
            * rng.uniform(0.5, 1.5)
        response[j] *= np.exp(kick)
    return response, [int(j) for j in idx]
