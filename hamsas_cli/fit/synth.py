"""Measured-like test data: the model plus an effect, perturbed parameters, realistic noise.

The noise model (docs/fitting.md, "Noise model") is that of a transfer-function estimate
from ``n`` averages of a coherent measurement, applied in log space so that the estimate
stays unbiased and non-zero::

    H = T exp(e_m + i e_p),  e_m ~ N(0, s_m),  e_p ~ N(0, s_p),
    s_m^2 = s_band,m^2 + s_floor^2,  s_p^2 = s_band,p^2 + s_floor^2,
    s_floor^2 = (N / |T|)^2 / (2 n)          (sensor noise floor N, e.g. -110 dB),
    coherence = 1 / (1 + 2 n s_m^2)          (the inverse of sigma(coherence) in fit/noise.py).

In band (``|T| >> N``) the errors are ``s_band`` (default 0.2 dB and 1 deg); where ``|T|``
falls towards the floor the coherence falls and the scatter grows, up to the most an
estimate can carry nothing beyond (:data:`MAGNITUDE_NOISE`, :data:`PHASE_NOISE`: 20 dB and
180 deg; an off-diagonal reading falls ten decades below the floor at 100 Hz, whose
uncapped scatter would overflow). Deterministic for a
given seed (``numpy.random.default_rng``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from hamsas_cli.config.edits import CROSS_COUPLINGS, cross_coupled, hysteretic, with_effects
from hamsas_cli.config.effects import (
    EFFECTS,
    AntiAlias,
    EffectDamping,
    InternalResonance,
    LittlePendulumVertical,
    SensorCalibration,
    SensorResponse,
    SensorShelf,
    SupportResonance,
    TiltCoupling,
    TimeDelay,
)
from hamsas_cli.config.parameters import Parameters
from hamsas_cli.config.types import Range
from hamsas_cli.dofs import dof_group
from hamsas_cli.errors import HamsasError
from hamsas_cli.fit.knobs import Model, active_knobs
from hamsas_cli.fit.measurement import Measurement, validate_measurement
from hamsas_cli.fit.sensor import measured_response
from hamsas_cli.units import DB_PER_NEPER

MAGNITUDE_NOISE = Range(1e-6, 20.0, "dB", "a standard error of 20 dB is a factor 10 in "
                        "magnitude, beyond which an estimate carries nothing")
"""In-band magnitude noise of ``hamsas synth --noise-db`` [dB]."""

PHASE_NOISE = Range(1e-6, 180.0, "deg", "beyond half a turn a phase carries nothing")
"""In-band phase noise of ``hamsas synth --noise-deg`` [deg]."""

NOISE_FLOOR = Range(-300.0, 60.0, "dB re ground", "from far below any sensor to a floor "
                    "1000 times the ground motion")
"""Sensor noise floor of ``hamsas synth --floor-db`` [dB re ground]."""

PERTURBATION = Range(0.0, 2.0, "", "a log-normal spread of exp(2) = 7.4 already moves a "
                     "knob over a decade, past most of its bounds")
"""Spread of the true knobs of ``hamsas synth --perturb`` (dimensionless)."""


@dataclass(frozen=True)
class NoiseModel:
    """Noise of the synthetic measurement (defaults: docs/fitting.md)."""

    magnitude_db: float = 0.2  # in-band standard error of 20 log10|H| [dB]
    phase_deg: float = 1.0  # in-band standard error of the phase [deg]
    floor_db: float = -110.0  # sensor noise floor relative to the ground motion [dB]
    averages: int = 10


def synthesize(params: Parameters, ip_frequency_hz: float, frequency_hz: np.ndarray, dof: str,
               noise: NoiseModel, rng: np.random.Generator, source: str = "synthetic",
               input: str | None = None) -> Measurement:
    """A noisy measurement of the model's transmissibility (see module docstring): the
    reading of ``dof`` with the ground driven in ``input`` (default: ``dof``; another DOF,
    off the diagonal: the measurement's ``input_dof``)."""
    f = np.asarray(frequency_hz, dtype=float)
    true = measured_response(params, ip_frequency_hz, f, dof, input)
    n = noise.averages
    floor = 10 ** (noise.floor_db / 20)
    s_floor2 = (floor / np.abs(true)) ** 2 / (2 * n)
    s_m = np.minimum(np.sqrt((noise.magnitude_db / DB_PER_NEPER) ** 2 + s_floor2),
                     MAGNITUDE_NOISE.high / DB_PER_NEPER)
    s_p = np.minimum(np.sqrt(math.radians(noise.phase_deg) ** 2 + s_floor2),
                     math.radians(PHASE_NOISE.high))
    e = rng.normal(size=len(f)) * s_m + 1j * rng.normal(size=len(f)) * s_p
    coherence = 1 / (1 + 2 * n * s_m**2)
    m = validate_measurement(f, true * np.exp(e), coherence, dof, source, averages=None)
    return m if input in (None, dof) else replace(m, input_dof=input)


def perturbed(params: Parameters, ip_frequency_hz: float, dof: str, rng: np.random.Generator,
              scale: float) -> tuple[Parameters, float, dict[str, float]]:
    """The DOF's fitted knobs each multiplied by ``exp(N(0, scale))`` (kept within bounds):
    a "real" attenuator that does not sit at the nominal values."""
    values = {}
    declared = Model(params, ip_frequency_hz)
    for k in active_knobs(params, dof):
        v = declared.knob(k.name) * math.exp(scale * rng.normal())
        values[k.name] = float(np.clip(v, k.lower * 1.01, k.upper / 1.01))
    true = declared.with_knobs(values)
    return true.params, true.ip_frequency_hz, values


def with_default_effect(params: Parameters, dof: str, effect: str) -> Parameters:
    """``params`` with a typical instance of ``effect`` for ``dof`` (``hamsas synth --effect``).

    Values (docs/fitting.md): hysteretic loss in the DOF's GAS filters; little-pendulum
    vertical at 15 Hz, Q 30; a table internal mode at 25 Hz, Q 30, 5 % modal mass; the
    table sensor's corner 15 % above its nominal 0.2 Hz (-1.2 dB below it); GAS horizontal
    springs 2 mm below the table's centre of mass; 25 % filter-stiffness asymmetry
    coupling the first partner DOF; a 3 ms readout delay; a 4-pole anti-alias low-pass at
    150 Hz; an uncompensated 3-pole sensor high-pass at 20 mHz; a support frame under the
    IP feet resonating at 20 Hz, Q 20, in the DOF driven; a 2-stage calibration shelf 30 %
    short (-3.1 dB) below 0.1 Hz.
    """
    group = dof_group(dof)
    if effect == "hysteretic_damping":
        return hysteretic(params, "gas.vertical" if group == "vertical" else "gas.horizontal")
    if effect == "little_pendulum_vertical":
        if group != "vertical":
            raise HamsasError(f"--effect little_pendulum_vertical: dof {dof}: expected z, rx "
                              "or ry (the wires' axial springs act vertically)")
        return with_effects(params, little_pendulum_vertical=LittlePendulumVertical(
            frequency_hz=15.0, damping=EffectDamping(quality_factor=30.0)))
    if effect == "internal_resonance":
        return with_effects(params, internal_resonance=[InternalResonance(
            body="table", dof=dof, frequency_hz=25.0, quality_factor=30.0,
            modal_mass_fraction=0.05)])
    if effect == "sensor_calibration":
        return with_effects(params, sensor_calibration=[SensorCalibration(
            dof=dof, frequency_hz=0.23, quality_factor=0.7071)])
    if effect == "tilt_coupling":
        if dof not in ("x", "y"):
            raise HamsasError(f"--effect tilt_coupling: dof {dof}: expected x or y (a "
                              "horizontal sensor senses tilt)")
        return with_effects(params, tilt_coupling=TiltCoupling(height_m=0.002))
    if effect == "cross_coupling":
        partner = CROSS_COUPLINGS[dof][0][0]
        return cross_coupled(params, dof, partner, 0.25)
    if effect == "time_delay":
        return with_effects(params, time_delay=[TimeDelay(dof=dof, delay_s=3e-3)])
    if effect == "anti_alias":
        return with_effects(params, anti_alias=[AntiAlias(dof=dof, order=4, corner_hz=150.0)])
    if effect == "sensor_response":
        return with_effects(params, sensor_response=[SensorResponse(dof=dof, order=3,
                                                                    corner_hz=0.02)])
    if effect == "support_resonance":
        return with_effects(params, support_resonance=[SupportResonance(
            dof=dof, frequency_hz=20.0, quality_factor=20.0)])
    if effect == "sensor_shelf":
        return with_effects(params, sensor_shelf=[SensorShelf(dof=dof, order=2, low_gain=0.7,
                                                              corner_hz=0.1)])
    raise HamsasError(f"--effect {effect!r}: expected one of {', '.join(EFFECTS)} or none")
