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
    ``epsilon`` times another DOF (a sensor whose axis is not the DOF's).

    Parameters
    ----------
    frequency_hz : numpy.ndarray
        (nfreq,) grid [Hz], > 0.
    dof : str
        The DOF the sensor is meant to read.
    lever_arm_m : float, optional
        l [m] for an x or y sensor (0: on the yaw axis).
    coupling : dict, optional
        ``{other_dof: epsilon}`` [reading unit per unit of the other DOF].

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
    elif lever_arm_m:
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


def shelf(frequency_hz, low_gain, corner_hz, order):
    """A calibration shelf: ((g^(1/n) + i f/f_c) / (1 + i f/f_c))^n.

    Tends to 1 far above the corner and levels off at ``low_gain`` far below it (a
    deficit for g < 1), unlike a sensor corner put in the wrong place, whose ratio keeps
    growing as (f_nom / f)^2.

    Parameters
    ----------
    frequency_hz : numpy.ndarray
        Grid [Hz].
    low_gain : float
        g, the gain far below the corner.
    corner_hz : float
        f_c [Hz], the pole; the zero sits at g^(1/n) f_c.
    order : int
        n, 1 or 2.

    Returns
    -------
    numpy.ndarray
        Complex factor.
    """
    s = 1j * np.asarray(frequency_hz) / corner_hz
    return ((low_gain ** (1.0 / order) + s) / (1.0 + s)) ** order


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
