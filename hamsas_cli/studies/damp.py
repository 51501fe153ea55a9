"""Velocity damping of the spring box (T060037 sec. 6, third remedy).

One single-input loop per horizontal direction (x and y are symmetric and decoupled in the
baseline, so a loop on each is the same loop twice): a sensor reads the spring box's
displacement ``y``, the controller

    K(s) = g s * s/(s + w_h) * w_l^2/(s^2 + sqrt(2) w_l s + w_l^2)      [N per m read]

pushes the spring box with ``F = -K (y + n)`` (reacting on the ground), ``n`` the
sensor's displacement-equivalent noise. In its band ``K ~ g s``: a dashpot of ``g``
[N s/m]. Sensors:

- ``relative``: ``y = q_box - x_ground`` (a position sensor to the ground): a dashpot to
  the ground, which also carries ground motion in above the resonance;
- ``inertial``: ``y = G(s) q_box``, ``G = s^2 / (s^2 + 2 zeta w_g s + w_g^2)``, the proof
  mass of a geophone against its case, corrected to a flat response above the high-pass
  corner (:func:`geophone_correction`): a dashpot to the inertial frame.

The plant is the exact model (hysteretic damping included) solved in the frequency domain
with a force input on the box; with ``L = K P_yF`` the loop closes algebraically,

    T_cl = P_tg - P_tF K P_yg / (1 + L),     table per sensor noise = -P_tF K / (1 + L),

and python-control gives the stability margins of ``L`` (as frequency-response data).
With a stable open loop (a passive structure) the closed loop is stable iff the Nyquist
plot of ``L`` does not encircle -1: :func:`encirclements` counts it. (The constant loss
angle of the hysteretic model is not causal and formally has a right-half-plane pole; the
structure it stands for is passive and stable, and for w > 0 its response is what the
model gives, so the Nyquist plot drawn from w > 0 and its mirror is the structure's.)
"""

from __future__ import annotations

from dataclasses import dataclass

import control
import numpy as np

from hamsas_cli.config.parameters import SensorNoise
from hamsas_cli.model.assembly import Model, check_static_stability
from hamsas_cli.solve.kernel import angular_frequency, dynamic_stiffness


def controller_response(frequency_hz: np.ndarray, gain_n_s_m: float, highpass_hz: float,
                        lowpass_hz: float) -> np.ndarray:
    """``K(i w)`` of the module docstring [N/m], on a grid."""
    s = 1j * angular_frequency(frequency_hz)
    wh, wl = 2 * np.pi * highpass_hz, 2 * np.pi * lowpass_hz
    return gain_n_s_m * s * s / (s + wh) * wl**2 / (s**2 + np.sqrt(2) * wl * s + wl**2)


def geophone_response(frequency_hz: np.ndarray, frequency_g_hz: float, damping_ratio: float
                      ) -> np.ndarray:
    """Proof-mass reading per absolute displacement, ``s^2 / (s^2 + 2 zeta w s + w^2)``."""
    s = 1j * angular_frequency(frequency_hz)
    w = 2 * np.pi * frequency_g_hz
    return s**2 / (s**2 + 2 * damping_ratio * w * s + w**2)


def geophone_correction(frequency_hz: np.ndarray, frequency_g_hz: float,
                        damping_ratio: float, corner_hz: float) -> np.ndarray:
    """The usual inversion of the geophone's resonance, rolled off at ``corner_hz``:

    ``(s^2 + 2 zeta w_g s + w_g^2) / (s^2 + sqrt 2 w_c s + w_c^2)``, so that the corrected
    reading is flat above ``corner_hz`` (without it the geophone's +90 deg at its 1 Hz
    resonance turns velocity feedback at the 1.2 Hz mode into a negative stiffness).
    """
    s = 1j * angular_frequency(frequency_hz)
    wg, wc = 2 * np.pi * frequency_g_hz, 2 * np.pi * corner_hz
    return (s**2 + 2 * damping_ratio * wg * s + wg**2) / (s**2 + np.sqrt(2) * wc * s + wc**2)


def sensor_noise_asd(noise: SensorNoise, frequency_hz: np.ndarray) -> np.ndarray:
    """Displacement-equivalent sensor noise ASD [m/sqrt(Hz)], a power law."""
    return noise.asd_at_1hz_m_per_rthz * np.asarray(frequency_hz, dtype=float) ** noise.slope


def plant_response(model: Model, frequency_hz: np.ndarray, coordinate: str,
                   sensor_response: np.ndarray | None) -> np.ndarray:
    """Plant ``(nfreq, 7, 7)``: [table x..rz, reading] per [ground x..rz, force].

    Parameters
    ----------
    model : Model
        The structure (exact damping).
    coordinate : str
        The free coordinate sensed and pushed (``"spring_box.x"``): the force is a
        generalised force on it [N], the reading its displacement [m].
    sensor_response : (nfreq,) complex ndarray or None
        ``None``: relative sensor (reading = coordinate - ground along the same axis);
        else the inertial sensor's response per absolute displacement.
    """
    f = np.asarray(frequency_hz, dtype=float)
    check_static_stability(model)
    z = dynamic_stiffness(model, f)
    k = model.free_coordinates.index(coordinate)
    rhs = np.concatenate([-z[:, model.free, model.ground],
                          np.broadcast_to(np.eye(model.n_free)[:, k:k + 1],
                                          (len(f), model.n_free, 1))], axis=2)
    q = np.linalg.solve(z[:, model.free, model.free], rhs)  # (nfreq, n_free, 7)
    table = model.output[:, model.free] @ q
    table[:, :, :6] += model.output[:, model.ground]
    reading = q[:, k, :].copy()
    if sensor_response is None:
        axis = coordinate.rsplit(".", 1)[1]
        reading[:, model.coordinates[model.n_free:].index(f"ground.{axis}")] -= 1.0
    else:
        reading *= sensor_response[:, None]
    return np.concatenate([table, reading[:, None, :]], axis=1)


def encirclements(loop_gain: np.ndarray) -> int:
    """Net clockwise encirclements of -1 by the Nyquist plot of ``L(i w)``, ``w`` from 0+.

    The plot for negative ``w`` is the mirror image, so the total winding of ``1 + L``
    is twice its phase change over the positive axis (the grid must start where ``L ~ 0``
    and end where ``L ~ 0``, and resolve every turn).
    """
    phase = np.unwrap(np.angle(1 + loop_gain))
    return int(round(-2 * (phase[-1] - phase[0]) / (2 * np.pi)))


@dataclass(frozen=True)
class LoopResult:
    """The closed loop on one axis.

    Attributes
    ----------
    frequency_hz : (nfreq,) ndarray
    open_loop, closed_loop : (nfreq, 6, 6) complex ndarray
        Ground-to-table transmissibility without and with the loop.
    noise_to_table : (nfreq, 6) complex ndarray
        Table motion per unit sensor noise [m/m, rad/m].
    loop_gain : (nfreq,) complex ndarray
        ``L = K P_yF``.
    gain_margin : float
        Smallest factor > 1 by which the gain can grow before a phase crossing reaches -1
        (inf if none).
    gain_reduction_margin : float
        Largest factor < 1 at a phase crossing where |L| > 1 (NaN if none): the loop is at
        best conditionally stable, and unstable if the gain falls below this factor.
    phase_margin_deg : float
        Smallest distance of the phase of ``L`` from -180 deg at a unity-gain crossing
        (inf if |L| never crosses 1).
    crossover_hz : float
        That crossing's frequency (nan if none).
    stable : bool
        No encirclement of -1 (the open loop being stable).
    """

    frequency_hz: np.ndarray
    open_loop: np.ndarray
    closed_loop: np.ndarray
    noise_to_table: np.ndarray
    loop_gain: np.ndarray
    gain_margin: float
    gain_reduction_margin: float
    phase_margin_deg: float
    crossover_hz: float
    stable: bool


def close_loop(plant: np.ndarray, k: np.ndarray, frequency_hz: np.ndarray) -> LoopResult:
    """Close ``F = -K (y + n)`` on a plant from :func:`plant_response`."""
    p_tg, p_tf = plant[:, :6, :6], plant[:, :6, 6]
    p_yg, p_yf = plant[:, 6, :6], plant[:, 6, 6]
    loop = k * p_yf
    sensitivity = 1 / (1 + loop)
    closed = p_tg - (p_tf * (k * sensitivity)[:, None])[:, :, None] * p_yg[:, None, :]
    noise = -(p_tf * (k * sensitivity)[:, None])
    omega = angular_frequency(frequency_hz)
    gms, pms, _, _, wgcs, _ = control.stability_margins(control.frd(loop, omega),
                                                        returnall=True)
    # Over every crossing: the smallest factor > 1 by which the gain can grow before a
    # phase crossing reaches -1 (a crossing with |L| > 1 there is a conditionally stable
    # loop's, which `stable` judges), and the smallest phase distance to -180 deg
    # (python-control signs a crossing above -180 deg + 180 as negative).
    gms = np.asarray(gms, dtype=float)
    gm = float(np.min(gms[gms > 1])) if np.any(gms > 1) else np.inf
    reduction = float(np.max(gms[gms < 1])) if np.any(gms < 1) else np.nan
    k_pm = int(np.argmin(np.abs(pms))) if len(pms) else None
    pm = float(abs(pms[k_pm])) if k_pm is not None else np.inf
    wgc = float(wgcs[k_pm]) if k_pm is not None else np.nan
    return LoopResult(
        frequency_hz=np.asarray(frequency_hz), open_loop=p_tg, closed_loop=closed,
        noise_to_table=noise, loop_gain=loop, gain_margin=float(gm),
        gain_reduction_margin=reduction,
        phase_margin_deg=float(pm), crossover_hz=float(wgc / (2 * np.pi)),
        stable=encirclements(loop) == 0,
    )
