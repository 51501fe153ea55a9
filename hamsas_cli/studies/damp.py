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

and :func:`crossings` gives the stability margins of ``L`` from its samples.
With a stable open loop (a passive structure) the closed loop is stable iff the Nyquist
plot of ``L`` does not encircle -1: :func:`encirclements` counts it. (The constant loss
angle of the hysteretic model is not causal and formally has a right-half-plane pole; the
structure it stands for is passive and stable, and for w > 0 its response is what the
model gives, so the Nyquist plot drawn from w > 0 and its mirror is the structure's.)

:func:`damp_study` is ``hamsas damp``: the loop on every IP variant and the x numbers with
and without it (:class:`DampReport`).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hamsas_cli import dofs
from hamsas_cli.config.parameters import Parameters, SensorNoise
from hamsas_cli.model.assembly import Model, assemble, check_static_stability
from hamsas_cli.noise.budget import DofBudget, cumulative_rms, noise_budget
from hamsas_cli.solve.features import NOTE_BAND_HZ, band_mask
from hamsas_cli.solve.kernel import angular_frequency, dynamic_stiffness
from hamsas_cli.solve.transmissibility import DIRECT_WORKING_COPIES
from hamsas_cli.studies.inputs import config_noise_inputs
from hamsas_cli.units import amplitude_db

KEPT_BYTES_PER_POINT = 2600
"""What :func:`damp_study` keeps of a variant per frequency [bytes]: the 7 x 7 plant, the
closed loop, the noise path, the loop gain and the two x budgets (tracemalloc: 2544)."""


def damp_memory_bytes(n_points: int, n_variants: int,
                      n_coordinates: int = len(dofs.ALL_COORDINATES)) -> int:
    """Peak memory [bytes] of :func:`damp_study` on ``n_points`` frequencies.

    The variants done (:data:`KEPT_BYTES_PER_POINT` each) and the next one's plant: the
    complex ``(nfreq, n, n)`` dynamic stiffness over all ``n_coordinates``, built with
    :data:`~hamsas_cli.solve.transmissibility.DIRECT_WORKING_COPIES` copies (measured on
    the baseline, 2 variants: 13.7 kB per point; tests/test_memory.py).
    """
    n = int(n_points)
    working = DIRECT_WORKING_COPIES * n * int(n_coordinates) ** 2 * 16
    return int(max(int(n_variants) - 1, 0) * n * KEPT_BYTES_PER_POINT + working)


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
class Crossings:
    """Where a sampled loop gain crosses unit magnitude and -180 deg (:func:`crossings`).

    Attributes
    ----------
    gain_crossover_rad_s : (ngc,) float ndarray
        Every ``|L| = 1`` crossing [rad/s], increasing.
    phase_margin_deg : (ngc,) float ndarray
        ``arg L + 180 deg`` there [deg], with ``arg L`` taken in [0, 360) minus 360:
        positive when ``arg L`` lies in (-180, 0] (python-control's sign).
    phase_crossover_rad_s : (npc,) float ndarray
        Every ``arg L = -180 deg (mod 360)`` crossing [rad/s], increasing.
    gain_margin : (npc,) float ndarray
        ``1 / |L|`` there [1].
    """

    gain_crossover_rad_s: np.ndarray
    phase_margin_deg: np.ndarray
    phase_crossover_rad_s: np.ndarray
    gain_margin: np.ndarray


def crossings(loop_gain: np.ndarray, omega_rad_s: np.ndarray) -> Crossings:
    """Gain and phase crossovers of ``L`` sampled on an increasing grid ``omega_rad_s`` > 0.

    Between neighbouring samples ``ln |L|`` and the unwrapped phase are taken linear in
    ``ln w`` (exact for ``k s^n``; docs/remedies.md, Loop margins): a crossing lies in an
    interval whose end values straddle the level, at the linear root, and the other
    quantity is read there on the same line. The grid must resolve every turn (the
    phase moves < 180 deg per step).
    """
    w = np.asarray(omega_rad_s, dtype=float)
    x = np.log(w)
    with np.errstate(divide="ignore"):
        level = np.log(np.abs(loop_gain))
    turns = (np.unwrap(np.angle(loop_gain)) + np.pi) / (2 * np.pi)  # -180 deg: an integer

    def at(t, i, y):
        return y[i] + t * (y[i + 1] - y[i])

    i = np.flatnonzero((level[:-1] > 0) != (level[1:] > 0))
    t = level[i] / (level[i] - level[i + 1])
    pm = np.remainder(360 * at(t, i, turns) - 180.0, 360.0) - 180.0
    wc = np.exp(at(t, i, x))
    j = np.flatnonzero(np.floor(turns[:-1]) != np.floor(turns[1:]))
    m = np.maximum(np.floor(turns[j]), np.floor(turns[j + 1]))
    u = (m - turns[j]) / (turns[j + 1] - turns[j])
    with np.errstate(over="ignore"):
        gm = np.exp(-at(u, j, level))
    return Crossings(gain_crossover_rad_s=wc, phase_margin_deg=pm,
                     phase_crossover_rad_s=np.exp(at(u, j, x)), gain_margin=gm)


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
    crossings_hz : (ncross,) float ndarray
        Every unity-gain crossing [Hz], increasing (empty if |L| never crosses 1).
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
    crossings_hz: np.ndarray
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
    cross = crossings(loop, omega)
    # Over every crossing: the smallest factor > 1 by which the gain can grow before a
    # phase crossing reaches -1 (a crossing with |L| > 1 there is a conditionally stable
    # loop's, which `stable` judges), and the smallest phase distance to -180 deg.
    gms, pms, wgcs = cross.gain_margin, cross.phase_margin_deg, cross.gain_crossover_rad_s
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
        crossings_hz=np.asarray(wgcs, dtype=float) / (2 * np.pi),  # (increasing: crossings)
        stable=encirclements(loop) == 0,
    )


# --------------------------------------------------------------------------- the study
@dataclass(frozen=True)
class OpenClosed:
    """One number without and with the loop.

    Attributes
    ----------
    open, closed : float
        Open loop (the passive structure) and closed loop (sensor noise included).
    """

    open: float
    closed: float


@dataclass(frozen=True)
class DampVariant:
    """The loop on one IP variant and its effect on x.

    Attributes
    ----------
    variant : str
        The IP variant's name.
    ip_frequency_hz : float
        Its IP tuning [Hz].
    plant : (nfreq, 7, 7) complex ndarray
        [table x..rz, reading] per [ground x..rz, force] (:func:`plant_response`) [m/m,
        rad/m, m/N, rad/N].
    loop : LoopResult
        The closed loop: responses, loop gain, stability margins.
    budget_open_x, budget_closed_x : DofBudget
        The x noise budget without the loop, and with it (its seventh input, the
        ``contributions_psd`` column 6, is the sensor noise).
    sensor_noise_x_asd_m_per_rthz : (nfreq,) float ndarray
        Table x ASD the sensor noise alone makes with the loop closed [m/sqrt(Hz)].
    sensor_noise_rms_x_m : float
        Its RMS over the grid [m].
    peak_t_x_db_note_band : OpenClosed
        Largest ``20 log10 |T_xx|`` in the note's 0.8-1.5 Hz band [dB].
    min_margin_x_note_band : OpenClosed
        Smallest x requirement margin in that band [1].
    min_margin_x : OpenClosed
        Smallest x margin over the grid [1].
    rms_x_m : OpenClosed
        RMS table x motion over the grid [m].
    """

    variant: str
    ip_frequency_hz: float
    plant: np.ndarray
    loop: LoopResult
    budget_open_x: DofBudget
    budget_closed_x: DofBudget
    sensor_noise_x_asd_m_per_rthz: np.ndarray
    sensor_noise_rms_x_m: float
    peak_t_x_db_note_band: OpenClosed
    min_margin_x_note_band: OpenClosed
    min_margin_x: OpenClosed
    rms_x_m: OpenClosed


@dataclass(frozen=True)
class DampReport:
    """``hamsas damp``: velocity damping of the spring box on every IP variant.

    Attributes
    ----------
    sensor : str
        ``"relative"`` or ``"inertial"``.
    gain_n_s_m : float
        The velocity gain g [N s/m].
    highpass_hz, lowpass_hz : float
        The controller's corners [Hz].
    frequency_hz : (nfreq,) float ndarray
        The noise grid [Hz].
    lever_arm_m : float
        The requirement's lever arm for the angular DOFs [m].
    note_band_hz : (float, float)
        The band of the ``*_note_band`` numbers [Hz] (the note's 0.8-1.5 Hz).
    controller : (nfreq,) complex ndarray
        ``K(i w)`` [N/m] (:func:`controller_response`).
    sensor_response : (nfreq,) complex ndarray or None
        The corrected geophone's reading per absolute displacement (None: relative).
    sensor_noise_asd_m_per_rthz : (nfreq,) float ndarray
        The sensor's displacement-equivalent noise [m/sqrt(Hz)].
    variants : tuple of DampVariant
        One per IP variant of the config, in its order.
    """

    sensor: str
    gain_n_s_m: float
    highpass_hz: float
    lowpass_hz: float
    frequency_hz: np.ndarray
    lever_arm_m: float
    note_band_hz: tuple[float, float]
    controller: np.ndarray
    sensor_response: np.ndarray | None
    sensor_noise_asd_m_per_rthz: np.ndarray
    variants: tuple[DampVariant, ...]


def damp_study(params: Parameters, source: str | Path) -> DampReport:
    """Close the ``feedback:`` loop on ``spring_box.x`` of every IP variant.

    Parameters
    ----------
    params : Parameters
        The configuration (its ``feedback:`` section: sensor, gain, corners, noise).
    source : str or Path
        Its config file (the noise inputs' data files resolve against it).
    """
    fb = params.feedback
    inputs = config_noise_inputs(params, source)
    f = inputs.frequency_hz
    lever = params.noise.requirement.lever_arm_m
    if fb.sensor == "relative":
        reading, noise = None, fb.relative_noise
    else:
        reading = (geophone_response(f, fb.geophone.frequency_hz, fb.geophone.damping_ratio)
                   * geophone_correction(f, fb.geophone.frequency_hz,
                                         fb.geophone.damping_ratio, fb.highpass_hz))
        noise = fb.inertial_noise
    k = controller_response(f, fb.gain_n_s_m, fb.highpass_hz, fb.lowpass_hz)
    n_asd = sensor_noise_asd(noise, f)
    band = band_mask(f)  # the note's violated band

    def db(t: np.ndarray) -> float:
        return float(amplitude_db(np.abs(t).max()))

    variants = []
    for variant in params.ip_variants:
        model = assemble(params, variant.frequency_hz)
        plant = plant_response(model, f, "spring_box.x", reading)
        loop = close_loop(plant, k, f)
        before = noise_budget(f, loop.open_loop, inputs.ground_asd, inputs.requirement_asd,
                              lever)["x"]
        with_noise = np.concatenate([loop.closed_loop, loop.noise_to_table[:, :, None]], 2)
        after = noise_budget(f, with_noise, np.column_stack([inputs.ground_asd, n_asd]),
                             inputs.requirement_asd, lever)["x"]
        sensor_part = np.sqrt(after.contributions_psd[:, 6])
        variants.append(DampVariant(
            variant=variant.name, ip_frequency_hz=variant.frequency_hz, plant=plant,
            loop=loop, budget_open_x=before, budget_closed_x=after,
            sensor_noise_x_asd_m_per_rthz=sensor_part,
            sensor_noise_rms_x_m=float(cumulative_rms(f, sensor_part)[0]),
            peak_t_x_db_note_band=OpenClosed(db(loop.open_loop[band, 0, 0]),
                                             db(loop.closed_loop[band, 0, 0])),
            min_margin_x_note_band=OpenClosed(float(before.margin[band].min()),
                                              float(after.margin[band].min())),
            min_margin_x=OpenClosed(float(before.margin.min()), float(after.margin.min())),
            rms_x_m=OpenClosed(float(before.cumulative_rms[0]),
                               float(after.cumulative_rms[0]))))
    return DampReport(
        sensor=fb.sensor, gain_n_s_m=fb.gain_n_s_m, highpass_hz=fb.highpass_hz,
        lowpass_hz=fb.lowpass_hz, frequency_hz=f, lever_arm_m=lever,
        note_band_hz=NOTE_BAND_HZ, controller=k, sensor_response=reading,
        sensor_noise_asd_m_per_rthz=n_asd, variants=tuple(variants))
