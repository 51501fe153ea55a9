"""Closing the loop with measured data: fit, find the residual, name the missing effect.

The method (docs/fitting.md):

1. **Noise model.** The standard random error of a transfer-function estimate from
   ``n`` averages with coherence ``gamma^2`` is, for ``ln|H|`` and for the phase [rad]
   alike (Bendat & Piersol, *Random Data*, sec. 9.2.4)::

       sigma = sqrt((1 - gamma^2) / (2 n gamma^2)).

   Without coherence the scatter is measured from the data: the robust spread of the
   second differences of the log residual in a sliding window. In both cases a global
   scale ``s`` (the scatter of the second differences over the whole normalised residual,
   which a smooth misfit hardly touches) inflates ``sigma`` when the data scatter more than
   the coherence says (``s`` is never allowed to shrink it).
2. **Baseline fit.** The physical knobs of the DOF (:data:`KNOBS`), in log coordinates
   within physical bounds, by ``scipy.optimize.least_squares`` on the complex log residual
   ``r = ln(H_measured / H_model)`` weighted by ``1/sigma``: real part = log-magnitude
   error, imaginary part = phase error (no unwrapping needed).
   The discrete model forms (damping types, the note's contested readings) are decided
   by the data (:func:`choose_model_forms`): every combination of them from the declared
   knobs when the model is not at the noise, each fitted quickly on a coarse grid, the
   best refitted on the whole grid.
3. **Residual.** Bands where a running mean of ``r / sigma`` is significant (> 4 standard
   errors), described as a resonance, a low-frequency gain error, a slope change, a phase
   lag, or a peak at another DOF's mode.
4. **Candidates** (:mod:`hamsas_cli.model.extensions`, and a flat sensor gain profiled out
   here): each is added to the model, screened (its own parameters only, from several
   starts), the best screenings fitted quickly with all knobs and the best of those
   refitted on the whole grid; scored by ``BIC = chi^2 + k ln N`` (and AIC). The best is
   added when it lowers the BIC by more than :data:`BIC_THRESHOLD`; a second one may
   follow if the residual is still inconsistent with noise.

Pure: arrays and parameters in, result objects out (no files, no printing).
"""

from __future__ import annotations

import itertools
import math
import multiprocessing
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field, replace
from typing import Literal, TypeVar

import numpy as np
from scipy.optimize import least_squares

from hamsas_cli.config.edits import (
    CROSS_COUPLINGS,
    DAMPED_ELEMENTS,
    cross_coupled,
    knob_path_damping,
    updated,
    with_effects,
)
from hamsas_cli.config.effects import (
    AntiAlias,
    EffectDamping,
    InternalResonance,
    LittlePendulumVertical,
    SensorCalibration,
    SensorResponse,
    TiltCoupling,
    TimeDelay,
)
from hamsas_cli.config.parameters import Parameters, validate, with_ip_variants
from hamsas_cli.dofs import dof_group
from hamsas_cli.errors import DataError, HamsasError, ModelError
from hamsas_cli.fit.forward import Forward
from hamsas_cli.fit.measurement import Measurement
from hamsas_cli.fit.sensor import measured_response
from hamsas_cli.model.assembly import assemble
from hamsas_cli.solve.kernel import one_blas_thread
from hamsas_cli.solve.modes import modes
from hamsas_cli.units import DB_PER_NEPER

BIC_THRESHOLD = 10.0
"""Smallest BIC decrease that adds an effect ("very strong" evidence, Kass & Raftery 1995)."""
SIGMA_FLOOR = 1e-7
"""Smallest standard error of ``ln|H|`` used [neper]: the model's own precision (the
solvers agree to ~1e-10 relative), so that a noise-free input is fitted, not divided by 0."""
NOISE_FREE_SIGMA = 1e-6
"""A median standard error below this [neper] (1e-5 dB) marks the input as noise-free."""
SIGNIFICANCE = 4.0
"""A residual band is significant where its running mean exceeds this many standard errors."""
COHERENCE_CLIP = 1e-6
"""Coherence is clipped to [1e-6, 1 - 1e-9] for sigma (0: weight ~ 0; 1: finite)."""


# --------------------------------------------------------------------------- knobs
@dataclass(frozen=True)
class Knob:
    """A fitted parameter: a dotted config key (or ``ip_frequency_hz``), its bounds and unit.

    Positive knobs are fitted as their logarithm (``log=True``), signed ones (a height)
    as they are; the bounds are physical (a GAS filter between 5 mHz and 1 Hz, a Q
    between 0.3 and 1000, ...).
    """

    name: str
    lower: float
    upper: float
    unit: str
    log: bool = True

    def to_x(self, value: np.ndarray | float) -> np.ndarray:
        return np.log(value) if self.log else np.asarray(value, dtype=float)

    def from_x(self, x: np.ndarray | float) -> np.ndarray:
        return np.exp(x) if self.log else np.asarray(x, dtype=float)


LEG_TRANSVERSE_INERTIA = "ip.inertia_kg_m2.xx_yy"
"""Knob: the IP legs' pitch and roll inertia about their centre of mass (``xx``, ``yy``)
scaled together, their ratio kept; its value is their geometric mean [kg m^2] (an
axisymmetric leg has ``xx = yy``)."""
_VERTICAL = (
    Knob("gas.vertical.frequency_hz", 0.005, 1.0, "Hz"),
    Knob("gas.vertical.notch_frequency_hz", 2.0, 500.0, "Hz"),
    Knob("gas.vertical.damping.quality_factor", 0.3, 1000.0, "1"),
)
_HORIZONTAL = (
    Knob("ip_frequency_hz", 0.005, 0.3, "Hz"),
    Knob("ip.damping.quality_factor", 0.3, 1000.0, "1"),
    Knob("gas.horizontal.frequency_hz", 0.05, 1.5, "Hz"),
    Knob("gas.horizontal.notch_frequency_hz", 2.0, 500.0, "Hz"),
    Knob("gas.horizontal.damping.quality_factor", 0.3, 1000.0, "1"),
    Knob("little_pendulum.length_m", 0.003, 0.3, "m"),
    Knob("little_pendulum.damping.quality_factor", 1.0, 1e5, "1"),
)
KNOBS: dict[str, tuple[Knob, ...]] = {
    "z": _VERTICAL,
    "rx": _VERTICAL,
    "ry": _VERTICAL,
    # The IP leg's pitch (x) or roll (y) inertia sets its percussion mass B, i.e. the IP
    # plateau and notch; its counterweight moves the same B and is left out (degenerate).
    "x": _HORIZONTAL + (Knob("ip.inertia_kg_m2.yy", 1e-4, 1.0, "kg m^2"),),
    "y": _HORIZONTAL + (Knob("ip.inertia_kg_m2.xx", 1e-4, 1.0, "kg m^2"),),
    # Yaw of the table moves each leg's top along its own tangent: pitch and roll both.
    "rz": _HORIZONTAL + (Knob(LEG_TRANSVERSE_INERTIA, 1e-4, 1.0, "kg m^2"),),
}
"""The physical knobs fitted for each DOF (docs/fitting.md, "Baseline fit")."""


def knob_value(params: Parameters, ip_frequency_hz: float, name: str) -> float:
    """Current value of a knob."""
    if name == "ip_frequency_hz":
        return ip_frequency_hz
    if name == LEG_TRANSVERSE_INERTIA:
        inertia = params.ip.inertia_kg_m2
        return math.sqrt(inertia.xx * inertia.yy)
    node = params
    for part in name.split("."):
        node = getattr(node, part)
    return float(node)


def set_knobs(params: Parameters, ip_frequency_hz: float, values: dict[str, float]
              ) -> tuple[Parameters, float]:
    """``(params, ip_frequency_hz)`` with knob values set (no re-validation)."""
    values = dict(values)
    f_ip = values.pop("ip_frequency_hz", ip_frequency_hz)
    if LEG_TRANSVERSE_INERTIA in values:
        inertia = params.ip.inertia_kg_m2
        scale = values.pop(LEG_TRANSVERSE_INERTIA) / math.sqrt(inertia.xx * inertia.yy)
        values |= {"ip.inertia_kg_m2.xx": inertia.xx * scale,
                   "ip.inertia_kg_m2.yy": inertia.yy * scale}
    return updated(params, values), f_ip


def damped_elements(params: Parameters, dof: str) -> tuple[str, ...]:
    """The lossy elements a measurement of ``dof`` sees: its group's, and the GAS vertical
    springs in x or y once a ``tilt_coupling`` couples them in (they set the tilt mode)."""
    elements = DAMPED_ELEMENTS[dof_group(dof)]
    tilted = params.effects is not None and params.effects.tilt_coupling is not None
    if dof in ("x", "y") and tilted:
        elements += DAMPED_ELEMENTS["vertical"]
    return elements


def active_knobs(params: Parameters, dof: str) -> tuple[Knob, ...]:
    """The DOF's knobs that the configuration makes meaningful (a Q of ``inf`` stays), and
    the viscous fraction of every element whose loss is ``mixed``."""
    out = []
    for k in KNOBS[dof]:
        value = knob_value(params, 1.0, k.name) if k.name != "ip_frequency_hz" else 1.0
        if math.isfinite(value):
            out.append(k)
    for element in damped_elements(params, dof):
        damping = knob_path_damping(params, element)
        if damping.type == "mixed" and math.isfinite(damping.quality_factor):
            out.append(Knob(f"{element}.damping.viscous_fraction", 0.0, 1.0, "1", log=False))
    return tuple(out)


# --------------------------------------------------------------------------- noise model
def standard_error(coherence: np.ndarray, averages: int) -> np.ndarray:
    """Random error of ``ln|H|`` (and of the phase [rad]) of a transfer-function estimate,
    ``sqrt((1 - g) / (2 n g))`` for coherence ``g`` and ``n`` averages."""
    g = np.clip(np.asarray(coherence, dtype=float), COHERENCE_CLIP, 1 - 1e-9)
    return np.sqrt((1 - g) / (2 * averages * g))


def _second_difference_scatter(z: np.ndarray) -> float:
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


# --------------------------------------------------------------------------- results
@dataclass(frozen=True)
class FittedParameter:
    """A fitted value with its standard uncertainty (from the weighted Jacobian)."""

    name: str
    value: float
    uncertainty: float
    unit: str
    start: float
    lower: float
    upper: float

    @property
    def at_bound(self) -> bool:
        return bool(self.value <= self.lower * (1 + 1e-6) or self.value >= self.upper * (1 - 1e-6))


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


@dataclass(frozen=True)
class ModelFit:
    """One fitted model: baseline or baseline plus effects."""

    label: str
    effects: tuple[str, ...]
    params: Parameters
    ip_frequency_hz: float
    parameters: tuple[FittedParameter, ...]
    response: np.ndarray  # (n,) complex, the model's measured transmissibility
    log_ratio: np.ndarray  # (n,) complex, ln(data / model)
    chi2: float
    n_parameters: int
    bic: float
    aic: float
    error_db: float
    phase_error_deg: float
    reduced_chi2: float
    consistent_with_noise: bool
    bands: tuple[ResidualBand, ...]


@dataclass(frozen=True)
class CandidateScore:
    """A candidate tried in one round of the search."""

    round: int
    effect: str
    label: str
    fit: ModelFit
    delta_bic: float  # BIC of the model it was added to minus its own (> 0: better)
    refitted: bool  # all knobs refitted (else: screening fit of its own parameters only)
    refusal: str = ""  # why it is not claimed ("" = admissible)


@dataclass(frozen=True)
class FitResult:
    """Everything ``hamsas fit`` reports."""

    dof: str
    frequency_hz: np.ndarray
    data: np.ndarray
    sigma: np.ndarray  # (n,) standard error used for ln|H| and phase, after scaling
    sigma_source: str
    noise_scale: float
    points_total: int
    points_used: float  # effective number of points carrying weight (Kish)
    points_down_weighted: int
    baseline: ModelFit  # the declared model refitted, in the model forms the data chose
    final: ModelFit  # baseline plus the claimed effects (the baseline when none is claimed)
    candidates: tuple[CandidateScore, ...]
    reason: str
    verdict: str = "no_missing_effect"  # see :func:`_verdict`
    noise_free: bool = False
    forms: tuple[FormHypothesis, ...] = ()
    lines: tuple[MeasurementLine, ...] = ()
    partial: tuple[str, ...] = ()  # effects that helped but did not reach the noise
    best: ModelFit | None = None  # the best model tried (with partial effects)

    @property
    def effects(self) -> tuple[str, ...]:
        return self.final.effects

    def fitted_config(self) -> Parameters:
        """The final model as a validated configuration (IP variant = the fitted one)."""
        return _config(self.final)


def _config(fit: ModelFit) -> Parameters:
    """A fitted model as a validated configuration (IP variant = the fitted one)."""
    params = with_ip_variants(fit.params, [fit.ip_frequency_hz])
    return validate(params.model_dump(mode="python"), "fitted model")


def _physical(fit: ModelFit) -> bool:
    """Whether a fitted model is a valid configuration: knobs each within their bounds can
    still make a wand a kilometre long (a notch the data leave at 500 Hz over a 20 mHz
    resonance, benchmarks/blind case b2024_037)."""
    try:
        _config(fit)
    except HamsasError:
        return False
    return True


# --------------------------------------------------------------------------- candidates
Builder = Callable[[Parameters, dict[str, float]], Parameters]


@dataclass(frozen=True)
class Candidate:
    """One candidate model extension with its own parameters and starting points."""

    effect: str
    label: str
    knobs: tuple[Knob, ...]
    build: Builder
    starts: tuple[dict[str, float], ...] = field(default=({},))
    related: tuple[str, ...] = ()  # knobs of the baseline freed in its screening fit
    held: tuple[str, ...] = ()  # own knobs held at their start in its screening fit


def joint_candidate(first: Candidate, second: Candidate) -> Candidate:
    """Two effects as one candidate, each one's own parameters named
    ``<effect>.<parameter>`` (as the fit reports them one at a time); its ``effect`` is
    empty, so the fit adds no prefix of its own."""
    def own(c: Candidate, v: dict[str, float]) -> dict[str, float]:
        return {k.name: v[f"{c.effect}.{k.name}"] for k in c.knobs}

    def build(p: Parameters, v: dict[str, float]) -> Parameters:
        return second.build(first.build(p, own(first, v)), own(second, v))

    knobs = tuple(replace(k, name=f"{c.effect}.{k.name}")
                  for c in (first, second) for k in c.knobs)
    return Candidate("", f"{first.label} + {second.label}", knobs, build)


def _lpv(p: Parameters, v: dict[str, float]) -> Parameters:
    return with_effects(p, little_pendulum_vertical=LittlePendulumVertical(
        frequency_hz=v["frequency_hz"], damping=EffectDamping(quality_factor=v["quality_factor"])))


def _internal(body: str, dof: str) -> Builder:
    def build(p: Parameters, v: dict[str, float]) -> Parameters:
        existing = list(p.effects.internal_resonance) if p.effects else []
        return with_effects(p, internal_resonance=existing + [InternalResonance(
            body=body, dof=dof, frequency_hz=v["frequency_hz"],
            quality_factor=v["quality_factor"],
            modal_mass_fraction=v["modal_mass_fraction"])])
    return build


def _sensor(dof: str) -> Builder:
    def build(p: Parameters, v: dict[str, float]) -> Parameters:
        existing = list(p.effects.sensor_calibration) if p.effects else []
        return with_effects(p, sensor_calibration=existing + [SensorCalibration(
            dof=dof, frequency_hz=v["frequency_hz"], quality_factor=v["quality_factor"])])
    return build


def _tilt(p: Parameters, v: dict[str, float]) -> Parameters:
    p = updated(p, {k.name: v[k.name] for k in _PITCH})
    return with_effects(p, tilt_coupling=TiltCoupling(height_m=v["height_m"]))


_PITCH = (_VERTICAL[0], _VERTICAL[2])
"""The GAS vertical frequency and Q, knobs of ``tilt_coupling``: the vertical springs make
the table's pitch and roll stiffness ``K``, which sets the tilt's size (below the tilt mode
the sensor reads ``1 - g h M / K`` times the translation, docs/fitting.md) and the tilt
mode itself; a horizontal measurement constrains them only through the tilt."""


def _distinct(frequencies: Sequence[float], ratio: float = 1.3) -> list[float]:
    """Starting frequencies without near repeats: a later one within ``ratio`` of one kept
    (the residual's peaks come first, then the typical values) starts the same basin."""
    kept: list[float] = []
    for f in frequencies:
        if all(max(f, k) / min(f, k) >= ratio for k in kept):
            kept.append(f)
    return kept


def _readout(kind: str, dof: str, order: int | None = None, compensated: int = 0
             ) -> Builder:
    def build(p: Parameters, v: dict[str, float]) -> Parameters:
        existing = list(getattr(p.effects, kind)) if p.effects else []
        element = (TimeDelay(dof=dof, delay_s=v["delay_s"]) if kind == "time_delay" else
                   AntiAlias(dof=dof, order=order, corner_hz=v["corner_hz"])
                   if kind == "anti_alias" else
                   SensorResponse(dof=dof, order=order, corner_hz=v["corner_hz"],
                                  compensated_order=compensated,
                                  compensated_corner_hz=v.get("compensated_corner_hz")))
        return with_effects(p, **{kind: existing + [element]})
    return build


def delay_estimate_s(frequency_hz: np.ndarray, log_ratio: np.ndarray) -> float | None:
    """The delay the residual's phase suggests: minus the slope of its unwrapped phase
    against omega over the top decade of the band [s] (None if it leads or is flat)."""
    f = np.asarray(frequency_hz)
    top = f >= f[-1] / 10
    if np.count_nonzero(top) < 5:
        return None
    phase = np.unwrap(log_ratio.imag[top])
    slope = np.polyfit(2 * math.pi * f[top], phase, 1)[0]
    return float(-slope) if slope < 0 else None


def readout_candidates(params: Parameters, dof: str, f_max_hz: float,
                       delay_s: float | None = None) -> list[Candidate]:
    """The readout chain's candidates (docs/fitting.md): a delay, an anti-alias low-pass of
    2 or 4 poles, an uncompensated sensor high-pass of 1 or 3 poles (2 is
    ``sensor_calibration``'s), a 3-pole sensor read as a 2-pole one. Each only once per
    DOF. ``delay_s``: the residual's own
    estimate (:func:`delay_estimate_s`), tried first."""
    effects = params.effects
    have = {kind for kind in ("time_delay", "anti_alias", "sensor_response")
            if effects and any(e.dof == dof for e in getattr(effects, kind))}
    out: list[Candidate] = []
    if "time_delay" not in have:
        out.append(Candidate("time_delay", f"time_delay({dof})",
                             (Knob("delay_s", 1e-5, 0.05, "s"),), _readout("time_delay", dof),
                             tuple({"delay_s": t} for t in _distinct(
                                 ([delay_s] if delay_s and 2e-5 < delay_s < 0.04 else [])
                                 + [1e-3, 5e-3]))))
    if "anti_alias" not in have:
        for order in (2, 4):
            out.append(Candidate(
                "anti_alias", f"anti_alias({dof}, {order} poles)",
                (Knob("corner_hz", 0.3 * f_max_hz, 30 * f_max_hz, "Hz"),),
                _readout("anti_alias", dof, order),
                tuple({"corner_hz": r * f_max_hz} for r in (1.0, 3.0))))
    if "sensor_response" not in have:
        corner = Knob("corner_hz", 1e-4, 1.0, "Hz")
        for order, compensated in ((1, 0), (3, 0), (3, 2)):
            # a compensation has its own corner: the nominal one it was made for
            own = (corner, replace(corner, name="compensated_corner_hz"))[:1 + (compensated > 0)]
            out.append(Candidate(
                "sensor_response", f"sensor_response({dof}, {order} poles"
                + (f", {compensated} compensated)" if compensated else ")"),
                own, _readout("sensor_response", dof, order, compensated),
                tuple({k.name: c for k in own} for c in (3e-3, 3e-2))))
    return out


def candidates(params: Parameters, dof: str, bands: Sequence[ResidualBand] = (),
               f_max_hz: float = 100.0, delay_s: float | None = None) -> list[Candidate]:
    """The candidate effects that apply to ``dof`` given the current model.

    Starting points come from the residual's bands (their peak frequencies) and from
    a few physically typical values, so that a screening fit finds the right basin.
    (A change of damping form is not a candidate: it is a model-form hypothesis of the
    baseline, :func:`model_forms`.)
    """
    group = dof_group(dof)
    peaks = sorted({round(b.peak_hz, 6) for b in bands})[:4]
    out: list[Candidate] = []
    effects = params.effects
    if group == "vertical" and (effects is None or effects.little_pendulum_vertical is None):
        freqs = _distinct([f for f in peaks if 1 <= f <= 300] + [8.0, 25.0, 70.0])
        out.append(Candidate(
            "little_pendulum_vertical", "little_pendulum_vertical",
            (Knob("frequency_hz", 1.0, 300.0, "Hz"), Knob("quality_factor", 1.0, 1e4, "1")),
            _lpv, tuple({"frequency_hz": f, "quality_factor": 30.0} for f in freqs)))
    bodies = ("table",) if group == "vertical" else ("table", "spring_box", "ip_leg")
    freqs = _distinct([f for f in peaks if 0.05 <= f <= 500] + [3.0, 30.0])
    for body in bodies:
        out.append(Candidate(
            "internal_resonance", f"internal_resonance({body}.{dof})",
            (Knob("frequency_hz", 0.05, 500.0, "Hz"), Knob("quality_factor", 1.0, 1e4, "1"),
             Knob("modal_mass_fraction", 1e-4, 0.5, "1")),
            _internal(body, dof),
            tuple({"frequency_hz": f, "quality_factor": 30.0, "modal_mass_fraction": 0.05}
                  for f in freqs)))
    if not (effects and any(c.dof == dof for c in effects.sensor_calibration)):
        nominal = SensorCalibration.model_fields["nominal_frequency_hz"].default
        q0 = SensorCalibration.model_fields["nominal_quality_factor"].default
        out.append(Candidate(
            "sensor_calibration", f"sensor_calibration({dof})",
            (Knob("frequency_hz", nominal / 3, nominal * 3, "Hz"),
             Knob("quality_factor", 0.1, 10.0, "1")),
            _sensor(dof),
            tuple({"frequency_hz": nominal * r, "quality_factor": q0} for r in (0.85, 1.15))))
    if dof in ("x", "y") and (effects is None or effects.tilt_coupling is None):
        # The tilt brings the GAS vertical springs into a horizontal measurement, and with
        # them their loss form, which no horizontal form search has decided: the tilt is
        # tried with the declared form and with each other pure one (blind case b2025_005:
        # a hysteretic truth reaches the noise only as such, 0.334 dB against 0.486).
        vertical = params.gas.vertical.damping
        kinds = [vertical.type] + ([k for k in ("viscous", "hysteretic") if k != vertical.type]
                                   if math.isfinite(vertical.quality_factor) else [])
        for kind in kinds:
            out.append(Candidate(
                "tilt_coupling", "tilt_coupling" if kind == vertical.type
                else f"tilt_coupling(gas.vertical {kind})",
                (Knob("height_m", -0.2, 0.2, "m", log=False), *_PITCH),
                _tilt if kind == vertical.type else
                lambda p, v, kind=kind: _tilt(updated(p, {"gas.vertical.damping.type": kind}),
                                              v),
                tuple({"height_m": h,
                       _PITCH[0].name: r * knob_value(params, 1.0, _PITCH[0].name),
                       _PITCH[1].name: knob_value(params, 1.0, _PITCH[1].name)}
                      for h in (-1e-3, 1e-3) for r in (1.0, math.exp(-0.5), math.exp(0.5))),
                held=tuple(k.name for k in _PITCH)))
    # A flat gain error of the table sensor's calibration (measured = g x true): ln g only
    # shifts ln|H|, profiled out in every fit that has it (_solve). Above the lowest mode
    # |T| scales as its frequency squared, which the baseline has moved to absorb the gain
    # there: the screening frees it.
    out.append(Candidate("sensor_gain", f"sensor_gain({dof})", (), lambda p, v: p,
                         related=("gas.vertical.frequency_hz" if group == "vertical"
                                  else "ip_frequency_hz",)))
    out += readout_candidates(params, dof, f_max_hz, delay_s)
    for partner, direction, _ in CROSS_COUPLINGS[dof]:
        scale = getattr(params.gas.stiffness_scale, direction)
        if all(s == scale[0] for s in scale):
            out.append(Candidate(
                "cross_coupling", f"cross_coupling({partner}->{dof})",
                (Knob("asymmetry", 1e-3, 0.6, "1"),),
                lambda p, v, d=dof, q=partner: cross_coupled(p, d, q, v["asymmetry"]),
                tuple({"asymmetry": a} for a in (0.1, 0.3))))
    return out


# --------------------------------------------------------------------------- the fit
@dataclass(frozen=True)
class _Problem:
    f: np.ndarray
    data_log: np.ndarray
    sigma: np.ndarray  # standard error of ln|H|
    dof: str
    sigma_phase: np.ndarray | None = None  # of the phase [rad], when it differs (no coherence)

    @property
    def phase_sigma(self) -> np.ndarray:
        return self.sigma if self.sigma_phase is None else self.sigma_phase


def _log_ratio(problem: _Problem, response: np.ndarray) -> np.ndarray:
    with np.errstate(all="ignore"):
        r = problem.data_log - np.log(response)
    r = r.real + 1j * np.angle(np.exp(1j * r.imag))  # phase error wrapped to (-pi, pi]
    bad = ~np.isfinite(r)
    if np.any(bad):
        r = np.where(bad, 1e3 + 0j, r)
    return r


def _weighted(problem: _Problem, r: np.ndarray) -> np.ndarray:
    return np.concatenate([r.real / problem.sigma, r.imag / problem.phase_sigma])


def _response(params: Parameters, f_ip: float, problem: _Problem) -> np.ndarray:
    try:
        return measured_response(params, f_ip, problem.f, problem.dof)
    except (ModelError, np.linalg.LinAlgError):
        return np.full(len(problem.f), np.nan + 0j)


def _solve(problem: _Problem, knobs: Sequence[Knob], start: Sequence[float],
           model: Callable[[np.ndarray], tuple[Parameters, float]],
           max_nfev: int, robust: bool = False, scan: Literal["full", "coarse"] | None = None,
           gain: bool = False) -> tuple[np.ndarray, np.ndarray, float]:
    """Weighted least squares over ``knobs`` from ``start``. Returns (values, J, chi2).

    The solver works in coordinates relative to the start, ``x = ln(v / v0) / 0.3`` (a
    unit step is a 35 % change) or ``(v - v0) / (range / 20)`` for a signed knob, scaled
    by the Jacobian's column norms (``x_scale="jac"``: the well-determined knobs and the
    loose ones, a notch above the band, move in proportion; measured 15-30 % faster
    than unit scaling on the benchmark's x cases). The Jacobian is :class:`Forward`'s, by linearised
    solves. ``J`` is returned per unit of the knob's own log (or value). ``robust``
    first runs a Cauchy loss (residuals beyond a few sigma count less), which keeps a
    sharp feature that is still misplaced (a wand notch) from pushing the solver into a
    wrong basin; ``scan`` then looks for a better basin (:func:`_profile_scan`) and refits
    from it. ``gain``: the measurement has a flat gain ``g`` (``sensor_gain``); ``ln g`` only
    shifts ``Re r``, so it is profiled out at every evaluation (its optimum is the weighted
    mean of ``Re r``: variable projection, exact) and returned after the knobs' values,
    its column after theirs in ``J`` (the unprojected Jacobian, for the uncertainties).
    """
    start = np.asarray(start, dtype=float)
    n = len(problem.f)
    w_m = 1 / problem.sigma**2  # weights of Re r
    step = np.array([_LOG_STEP if k.log else (k.upper - k.lower) / 20 for k in knobs])
    origin = np.array([k.to_x(v) for k, v in zip(knobs, start, strict=True)])
    lower = (np.array([k.to_x(k.lower) for k in knobs]) - origin) / step
    upper = (np.array([k.to_x(k.upper) for k in knobs]) - origin) / step
    x0 = np.clip(np.zeros(len(knobs)), lower + 1e-9 * (upper - lower),
                 upper - 1e-9 * (upper - lower))

    def values(x: np.ndarray) -> np.ndarray:
        return np.array([k.from_x(v) for k, v in zip(knobs, origin + step * x, strict=True)])

    forward = Forward(problem.f, problem.dof, lambda x: model(values(x)), x0,
                      [k.name for k in knobs])

    def log_ratio(x: np.ndarray) -> np.ndarray:
        r = _log_ratio(problem, forward.response(x))
        return r - np.sum(w_m * r.real) / np.sum(w_m) if gain else r

    def residual(x: np.ndarray) -> np.ndarray:
        return _weighted(problem, log_ratio(x))

    def unprojected(x: np.ndarray) -> np.ndarray:
        d = -forward.log_jacobian(x, upper)  # d r / d x, r = ln(data / model)
        return (np.concatenate([d.real, d.imag])
                / np.concatenate([problem.sigma, problem.phase_sigma])[:, None])

    def jacobian(x: np.ndarray) -> np.ndarray:
        j = unprojected(x)
        if gain:  # minus d(ln g)/dx = the weighted mean of d Re r / dx, in each real row
            j[:n] -= np.outer(1 / problem.sigma, np.sum(j[:n] / problem.sigma[:, None], 0)
                              / np.sum(w_m))
        return j

    options = dict(bounds=(lower, upper), method="trf", x_scale="jac", jac=jacobian,
                   ftol=1e-6, xtol=1e-6, gtol=1e-8)
    x, jac = x0, np.zeros((2 * n, 0))
    if len(knobs):  # (a flat gain alone has nothing but itself to fit)
        if robust:
            x0 = least_squares(residual, x0, loss="cauchy", f_scale=3.0, max_nfev=max_nfev,
                               **options).x
        sol = least_squares(residual, x0, max_nfev=max_nfev, **options)
        for _ in range(SCAN_ROUNDS if scan else 0):
            x_scan, chi2_scan = _profile_scan(residual, sol.x, lower, upper,
                                              fine=scan == "full")
            if chi2_scan > 2 * sol.cost - 1.0:
                break
            sol = least_squares(residual, x_scan, max_nfev=max_nfev, **options)
        x, jac = sol.x, sol.jac
    z = residual(x)
    if not gain:
        return values(x), jac / step, float(z @ z)
    r = _log_ratio(problem, forward.response(x))
    g = math.exp(np.sum(w_m * r.real) / np.sum(w_m))
    column = np.concatenate([-1 / problem.sigma, np.zeros(n)])  # d r / d ln g
    jac = unprojected(x) / step if len(knobs) else jac
    return np.r_[values(x), g], np.column_stack([jac, column]), float(z @ z)


SCAN_ROUNDS = 2
"""Profile scans (each followed by a local fit from the best point found) per solve."""
_SCAN_LOCAL = np.arange(-8, 9) / 10
"""Offsets of the local profile grid, in solver units (0.3 in ln: +-27 % in 3 % steps)."""
_SCAN_GLOBAL = 16
"""Points of the coarse profile grid across each knob's whole bounds."""


def _profile_scan(residual: Callable[[np.ndarray], np.ndarray], x: np.ndarray,
                  lower: np.ndarray, upper: np.ndarray, fine: bool = True
                  ) -> tuple[np.ndarray, float]:
    """Each coordinate alone over a grid, the others held, greedily (docs/fitting.md).

    A local least-squares fit stops in the nearest basin, and the complex log residual
    has narrow ones: a resonance near the end of the band whose one outermost point
    flips by pi in phase, a sharp notch a few percent off. The grid -- fine near the
    current value (3 % steps over +-27 %), coarse across the bounds -- finds a better
    basin when one coordinate is in the wrong one; the caller refits from there.
    Returns the best point and its chi^2.
    """
    best_x = np.array(x, dtype=float)
    best = float(np.sum(residual(best_x) ** 2))
    for i in range(len(best_x)):
        grid = np.linspace(lower[i], upper[i], _SCAN_GLOBAL)
        if fine:
            grid = np.concatenate([best_x[i] + _SCAN_LOCAL, grid])
        span = upper[i] - lower[i]
        grid = np.clip(grid, lower[i] + 1e-9 * span, upper[i] - 1e-9 * span)
        centre = best_x[i]
        for g in grid:
            if g == centre:
                continue
            trial = best_x.copy()
            trial[i] = g
            chi2 = float(np.sum(residual(trial) ** 2))
            if chi2 < best:
                best, best_x = chi2, trial
    return best_x, best


_LOG_STEP = 0.3


def _uncertainties(knobs: Sequence[Knob], values: np.ndarray, jac: np.ndarray) -> np.ndarray:
    """Standard uncertainties from ``(J^T J)^-1`` in the fitted coordinates (``inf`` where
    the data do not constrain a knob); a log knob's is ``value * sigma(ln value)``."""
    if jac.size == 0:
        return np.zeros(0)
    _, s, vt = np.linalg.svd(jac, full_matrices=False)
    keep = s > 1e-8 * s[0] if s.size else s
    inv = np.where(keep, 1 / np.where(keep, s, 1) ** 2, np.inf)
    with np.errstate(invalid="ignore"):
        var = np.einsum("ij,j,ji->i", vt.T, inv, vt) if np.all(keep) else (
            np.array([np.inf if np.any(np.abs(vt[~keep, i]) > 1e-6) else
                      float(np.sum(vt[keep, i] ** 2 * inv[keep])) for i in range(len(values))]))
    scale = np.array([v if k.log else 1.0 for k, v in zip(knobs, values, strict=True)])
    return np.abs(scale) * np.sqrt(var)


def _score(problem: _Problem, label: str, effects: tuple[str, ...], params: Parameters,
           f_ip: float, fitted: tuple[FittedParameter, ...], n_parameters: int,
           other_modes: Sequence[tuple[float, str]]) -> ModelFit:
    response = _response(params, f_ip, problem)
    gain = [p.value for p in fitted if p.name == GAIN.name]
    if gain:  # a flat gain of the measurement (sensor_gain): not in params
        response = response * gain[0]
    r = _log_ratio(problem, response)
    z = _weighted(problem, r)
    chi2 = float(z @ z)
    # Every normalised residual has unit variance whatever its weight, so the chi^2 test
    # counts the residuals (two per point), not Kish's effective number (which measures
    # how unequal the weights are); a measurement line's points (sigma LINE_SIGMA) do not
    # count.
    n = 2 * float(np.count_nonzero(problem.sigma < LINE_SIGMA / 10))
    w, wp = 1 / problem.sigma**2, 1 / problem.phase_sigma**2
    error_db = float(np.sqrt(np.sum(w * (DB_PER_NEPER * r.real) ** 2) / np.sum(w)))
    phase_deg = float(np.sqrt(np.sum(wp * np.degrees(r.imag) ** 2) / np.sum(wp)))
    dof_free = max(n - n_parameters, 1.0)
    reduced = chi2 / dof_free
    bands = tuple(residual_bands(problem.f, r, problem.sigma, other_modes,
                                 problem.sigma_phase))
    # A band narrower than 3 grid points is a spike of the running mean, not a feature of
    # the response (a missing resonance or slope spans several): reported, not counted.
    wide = [b for b in bands if np.count_nonzero((problem.f >= b.start_hz)
                                                 & (problem.f <= b.stop_hz)) >= 3]
    consistent = reduced <= 1 + 3 * math.sqrt(2 / dof_free) and not wide
    return ModelFit(label, effects, params, f_ip, fitted, response, r, chi2, n_parameters,
                    chi2 + n_parameters * math.log(n), chi2 + 2 * n_parameters, error_db,
                    phase_deg, reduced, consistent, bands)


def _fit_model(problem: _Problem, base: Parameters, f_ip: float, knobs: Sequence[Knob],
               candidate: Candidate | None, effects: tuple[str, ...], n_extra: int,
               other_modes: Sequence[tuple[float, str]], *, screen_only: bool = False,
               scan: Literal["full", "coarse"] | None = None,
               screening: ModelFit | None = None, max_nfev: int = 40,
               quick: bool = False, robust: bool = True) -> ModelFit:
    """Fit one model structure: the knobs plus the candidate's own parameters.

    With a candidate, first a screening fit of its own parameters (and of the knobs it
    names as related, e.g. the Q of an element whose loss it changes), the other knobs held
    at their current values, from each of its starting points; then, unless
    ``screen_only``, all knobs together from the best screening result. ``scan`` adds
    profile scans after the local fit (:func:`_profile_scan`): ``"full"`` fine and
    coarse grids, ``"coarse"`` the coarse one only. ``screening``: the candidate's
    screening fit, already made (the refit starts from it). ``quick``: a first look
    (:data:`QUICK_NFEV` evaluations on the coarse grid of :func:`_coarse`, no robust
    pass, no scans), scored on the whole grid; its uncertainties are the coarse grid's.
    ``robust``: a model without a candidate is first fitted with a Cauchy loss (not needed
    from a quick fit, which has found the basin).
    """
    solving = _coarse(problem) if quick else problem
    if quick:
        max_nfev, scan = QUICK_NFEV, None
    own = candidate.knobs if candidate else ()
    gain = any(e.split("(")[0] == "sensor_gain" for e in effects)
    names = [k.name for k in knobs]
    current = {k.name: knob_value(base, f_ip, k.name) for k in knobs}

    def assemble_values(knob_values: dict[str, float], own_values: dict[str, float]
                        ) -> tuple[Parameters, float]:
        p, fi = set_knobs(base, f_ip, knob_values)
        if candidate is not None:
            p = candidate.build(p, own_values)
        return p, fi

    own_start: dict[str, float] = {}
    fitted_knobs = tuple(knobs)
    start_values = [current[n] for n in names]
    values, jac = np.array(start_values), np.zeros((0, len(knobs)))
    prefix = (candidate.effect + ".") if candidate and candidate.effect else ""
    if candidate is not None and screening is not None:
        # Refit from a screening fit already made (its related and own values).
        related = tuple(k for k in knobs if k.name in candidate.related)
        found = {p.name: p.value for p in screening.parameters}
        current.update({k.name: found[k.name] for k in related})
        own_start = {k.name: found.get(prefix + k.name, candidate.starts[0][k.name])
                     for k in own}
        start_values = [current[n] for n in names]
    elif candidate is not None:
        related = tuple(k for k in knobs if k.name in candidate.related)
        # Held knobs stay at their start until the best start is found, then are freed.
        free = tuple(k for k in own if k.name not in candidate.held)
        best = None
        for start in [*candidate.starts, None] if candidate.held else candidate.starts:
            if start is None:  # the held ones freed, from the best start
                free, start = tuple(own), best[3]
            screened = related + free
            x0 = [current[k.name] for k in related] + [start[k.name] for k in free]

            def model(v: np.ndarray, related=related, start=start, free=free
                      ) -> tuple[Parameters, float]:
                kv = {**current, **{k.name: float(x) for k, x in zip(related, v, strict=False)}}
                ov = {**start, **{k.name: float(x)
                                  for k, x in zip(free, v[len(related):], strict=True)}}
                return assemble_values(kv, ov)

            vals, jac_s, chi2 = _solve(solving, screened, x0, model, max_nfev=15, gain=gain)
            if best is None or chi2 < best[1]:
                best = (vals, chi2, jac_s, {**start, **{
                    k.name: float(x) for k, x in zip(free, vals[len(related):len(screened)],
                                                     strict=True)}}, screened)
        vals, own_start, screened = best[0], best[3], best[4]
        current.update({k.name: float(x) for k, x in zip(related, vals, strict=False)})
        start_values = [current[n] for n in names]
        if screen_only:
            fitted_knobs = screened
            values, jac = vals, best[2]
    solved = fitted_knobs + (() if screen_only else tuple(own))
    all_knobs = solved + ((GAIN,) if gain else ())
    if not screen_only:
        start = start_values + [own_start[k.name] for k in own]

        def model_all(v: np.ndarray) -> tuple[Parameters, float]:
            kv = dict(zip(names, (float(x) for x in v[: len(knobs)]), strict=True))
            ov = {k.name: float(x) for k, x in zip(own, v[len(knobs):], strict=True)}
            return assemble_values(kv, ov)

        # Without a candidate (the baseline) a robust pass first; with one, the start is
        # its screening fit. Then profile scans as asked (see _profile_scan).
        values, jac, chi2 = _solve(solving, solved, start, model_all, max_nfev=max_nfev,
                                   robust=robust and candidate is None and not quick, scan=scan,
                                   gain=gain)
        start_all = start
    else:
        start_all = [knob_value(base, f_ip, k.name) for k in related] + [
            candidate.starts[0][k.name] for k in screened[len(related):]]
    start_all = list(start_all) + ([1.0] if gain else [])
    sigma = _uncertainties(all_knobs, values, jac)
    final = dict(current)
    final_own = dict(own_start)
    for k, v in zip(solved, values, strict=False):  # (the gain, last, is no parameter)
        if k in own:
            final_own[k.name] = float(v)
        else:
            final[k.name] = float(v)
    params, fi = assemble_values(final, final_own)
    fitted = tuple(
        FittedParameter((prefix if k in own else "") + k.name, float(v), float(s), k.unit,
                        float(s0), k.lower, k.upper)
        for k, v, s, s0 in zip(all_knobs, values, sigma, start_all, strict=True))
    label = candidate.label if candidate else "baseline"
    n_par = len(knobs) + len(own) + n_extra + (candidate is not None
                                               and candidate.effect == "sensor_gain")
    return _score(problem, label, effects, params, fi, fitted, n_par, other_modes)


REFIT_TOP = 2
"""Candidates refitted with all knobs in each round (the best by their quick fit's BIC)."""
LOOK_TOP = 4
"""Candidates given a quick fit of all knobs in each round (the best by screening BIC)."""
QUICK_NFEV = 12
"""Function evaluations of a quick fit (docs/fitting.md, "Model forms"): measured on the
family test's failures, 12 on the coarse grid bring a right form from the declared
knobs to the noise's basin, where the whole-grid refit finishes."""
COARSE_POINTS = 100
"""About this many points of the measured grid (every k-th, and the last) make the coarse
grid of a quick fit: ~25 per decade over 0.01-100 Hz."""


def _coarse(problem: _Problem) -> _Problem:
    """``problem`` on every k-th frequency point (and the last), about
    :data:`COARSE_POINTS` of them (the whole grid when it has fewer than twice that)."""
    n = len(problem.f)
    step = n // COARSE_POINTS
    if step < 2:
        return problem
    keep = np.unique(np.r_[np.arange(0, n, step), n - 1])
    return _Problem(problem.f[keep], problem.data_log[keep], problem.sigma[keep],
                    problem.dof, None if problem.sigma_phase is None
                    else problem.sigma_phase[keep])


def fit_measurement(
    params: Parameters, ip_frequency_hz: float, measurement: Measurement, *,
    averages: int = 10, max_effects: int = 2,
    progress: Callable[[str], None] | None = None,
) -> FitResult:
    """Fit the baseline, analyse the residual, add up to ``max_effects`` effects.

    Parameters
    ----------
    params, ip_frequency_hz : the declared model (the starting point of the knobs).
    measurement : the measured transmissibility of one DOF.
    averages : number of averages behind the coherence (the file's own when it says).
    progress : called with the name of each stage as it ends (for a log line).

    Raises
    ------
    DataError
        Fewer points than the baseline has parameters (plus one).
    """
    with one_blas_thread():
        return _fit_measurement(params, ip_frequency_hz, measurement, averages, max_effects,
                                progress or (lambda stage: None))


def _fit_measurement(params: Parameters, ip_frequency_hz: float, measurement: Measurement,
                     averages: int, max_effects: int, progress: Callable[[str], None]
                     ) -> FitResult:

    dof = measurement.dof
    f = measurement.frequency_hz
    knobs = active_knobs(params, dof)
    if len(f) <= len(knobs):
        raise DataError(f"{measurement.source}: {len(f)} points: expected more than the "
                        f"{len(knobs)} parameters fitted for {dof}")
    data_log = np.log(measurement.values)
    n_avg = measurement.averages or averages
    if measurement.coherence is not None:
        sigma = standard_error(measurement.coherence, n_avg)
        sigma_source = f"coherence, {n_avg} averages"
    else:
        start = measured_response(params, ip_frequency_hz, f, dof)
        sigma = local_scatter(data_log - np.log(start))
        sigma_source = "scatter of the data (no coherence given)"
    lines = measurement_lines(f, data_log, sigma, measurement.coherence)
    if lines:  # reported, not fitted: their points carry (almost) no weight
        sigma = sigma.copy()
        for line in lines:
            sigma[list(line.points)] = LINE_SIGMA
    problem = _Problem(f, data_log, sigma, dof)

    def mode_list(p: Parameters, fi: float) -> list[tuple[float, str]]:
        return [(m.frequency_hz, m.dominant_dof) for m in modes(assemble(p, fi))
                if m.dominant_dof.split(".")[-1] != dof]  # "internal[0]" has no body

    other = mode_list(params, ip_frequency_hz)
    baseline = _fit_model(problem, params, ip_frequency_hz, knobs, None, (), 0, other,
                          scan="full")
    taken = {k for line in lines for k in line.points}
    glitches = [g for g in isolated_points(f, baseline.log_ratio, sigma)
                if g.points[0] not in taken]
    if glitches:  # reported with the lines, given no weight, and the baseline refitted
        lines = sorted(lines + glitches, key=lambda line: line.frequency_hz)
        sigma = sigma.copy()
        sigma[[g.points[0] for g in glitches]] = LINE_SIGMA
        problem = replace(problem, sigma=sigma)
        baseline = _fit_model(problem, baseline.params, baseline.ip_frequency_hz, knobs,
                              None, (), 0, other)
    w = 1 / sigma**2  # lines and glitches included
    n_eff = float(w.sum() ** 2 / np.sum(w**2))
    coherent = measurement.coherence is not None

    def noise(baseline: ModelFit, sigma: np.ndarray
              ) -> tuple[np.ndarray, np.ndarray | None, float]:
        # Noise scale from the baseline residual's second differences; never below 1 when
        # the coherence gives sigma (it may only inflate it; one scale for magnitude and
        # phase, which share sigma); without coherence, measured for each part alone (the
        # magnitude and the phase of a measurement scatter differently); never below the
        # model's own precision (a noise-free input).
        z = _weighted(replace(problem, sigma=sigma, sigma_phase=None), baseline.log_ratio)
        half = len(z) // 2
        parts = [_second_difference_scatter(z[:half]), _second_difference_scatter(z[half:])]
        parts = [s if math.isfinite(s) else 1.0 for s in parts]
        scale = math.sqrt(np.mean(np.square(parts)))
        if coherent:
            return np.maximum(sigma * max(scale, 1.0), SIGMA_FLOOR), None, scale
        return (np.maximum(sigma * parts[0], SIGMA_FLOOR),
                np.maximum(sigma * parts[1], SIGMA_FLOOR), scale)

    scaled, scaled_phase, scale = noise(baseline, sigma)
    problem = replace(problem, sigma=scaled, sigma_phase=scaled_phase)
    baseline = _score(problem, "baseline", (), baseline.params, baseline.ip_frequency_hz,
                      baseline.parameters, baseline.n_parameters, other)
    progress("declared model fitted")
    declared = baseline
    baseline, forms = choose_model_forms(problem, baseline, dof, other,
                                         (params, ip_frequency_hz))
    progress("model forms decided")
    if baseline is not declared:
        other = mode_list(baseline.params, baseline.ip_frequency_hz)
        knobs = active_knobs(baseline.params, dof)
        if not coherent:  # the scatter is measured again about the model the data chose
            sigma = local_scatter(data_log - np.log(baseline.response))
            for line in lines:
                sigma[list(line.points)] = LINE_SIGMA
            scaled, scaled_phase, scale = noise(baseline, sigma)
            problem = replace(problem, sigma=scaled, sigma_phase=scaled_phase)
            baseline = _score(problem, "baseline", (), baseline.params,
                              baseline.ip_frequency_hz, baseline.parameters,
                              baseline.n_parameters, other)
    noise_free = bool(np.median(problem.sigma) <= NOISE_FREE_SIGMA)
    if noise_free:
        sigma_source = (f"noise-free input (scatter {np.median(sigma * scale):.1g} of "
                        f"ln|H|): sigma floored at {SIGMA_FLOOR:g}, the model's precision")

    names = {k.name for k in knobs}
    declared_knobs = {name: knob_value(params, ip_frequency_hz, name) for name in names}
    far = {k.name for k in knobs if k.log and declared_knobs[k.name] > 0}
    start_baseline = baseline

    def search(baseline: ModelFit, first: str | None = None) -> tuple[
            ModelFit, ModelFit, list[CandidateScore], str, list[CandidateScore]]:
        """Rounds of candidates from ``baseline`` (``first``: the one round 1 must take).
        Returns the model reached, the baseline (a fair comparison may refit it), every
        score, the reason so far and the accepted scores."""
        current = baseline
        tried: list[CandidateScore] = []
        reason = ""
        accepted: list[CandidateScore] = []
        known: dict[str, Candidate] = {}
        for round_ in range(1, max_effects + 1):
            if current.consistent_with_noise:
                break
            done = {c.split("(")[0] for c in current.effects}
            extra = current.n_parameters - len(knobs) + 1  # earlier effects' + this choice
            pool = [c for c in candidates(current.params, dof, current.bands, float(f[-1]),
                                          delay_estimate_s(f, current.log_ratio))
                    if c.effect not in done and _signature_present(c.effect, current, f)]
            known.update({c.label: c for c in pool})

            # Knobs the current model pushed to a bound to mimic the missing effect (a wand
            # notch sent to 500 Hz to copy a delay's phase): the candidates are also screened
            # and refitted from their declared values, since the effect and the knob then have
            # to move together. Coarse scans find such a knob too (the extra attenuation of an
            # axial spring). So does a knob sent far from its declared value without reaching
            # a bound (a GAS notch from 14 to 136 Hz copying an anti-alias roll-off, blind
            # case b2024_022).
            stuck = {p.name: declared_knobs[p.name] for p in current.parameters
                     if p.name in declared_knobs and (p.at_bound or (p.name in far and abs(
                         math.log(p.value / declared_knobs[p.name]))
                         > math.log(FAR_FROM_DECLARED)))}
            reset, ri = set_knobs(current.params, current.ip_frequency_hz, stuck)
            starts = [(current.params, current.ip_frequency_hz)] + ([(reset, ri)] if stuck else [])

            def screen(cand: Candidate, start: tuple[Parameters, float],
                       current: ModelFit = current, extra: int = extra) -> Callable[[], ModelFit]:
                return lambda: _fit_model(problem, *start, knobs, cand,
                                          current.effects + (cand.label,), extra, other,
                                          screen_only=True)

            screenings = _parallel([screen(c, start) for start in starts for c in pool])
            start_of: dict[str, tuple[Parameters, float]] = {}
            screened = []
            for i, cand in enumerate(pool):
                fits = screenings[i::len(pool)]  # one per start
                j = min(range(len(fits)), key=lambda j: fits[j].bic)
                start_of[cand.label] = starts[j]
                screened.append((cand, fits[j]))

            def order(cf: tuple[Candidate, ModelFit]) -> tuple[bool, float]:
                # plausible own values first (a gain of 3 mimicking a misplaced mode must not
                # take the place of the right element), then by BIC
                return bool(_implausible(cf[0].effect, cf[1], f)), cf[1].bic

            screened.sort(key=order)
            # The best screenings get a quick fit of all knobs (coarse grid), which ranks them
            # better than the screening's held knobs did; the best of those are refitted.
            looks = sorted(zip([c for c, _ in screened[:LOOK_TOP]], _parallel([
                lambda c=cand, s=fit, cur=current, e=extra, p=start_of[cand.label]: _fit_model(
                    problem, *p, knobs, c, cur.effects + (c.label,),
                    e, other, screening=s, quick=True)
                for cand, fit in screened[:LOOK_TOP]], QUICK_BATCH), strict=True), key=order)
            refits: list[Callable[[], ModelFit]] = []
            for cand, look in looks[:REFIT_TOP]:
                labels = current.effects + (cand.label,)
                start, fi = set_knobs(current.params, current.ip_frequency_hz,
                                      {p.name: p.value for p in look.parameters if p.name in names})
                refits.append(lambda c=cand, s=look, labels=labels, p=start, fi=fi, e=extra:
                              _fit_model(problem, p, fi, knobs, c, labels, e, other,
                                         scan="coarse", screening=s))
                if stuck:
                    refits.append(lambda c=cand, labels=labels, p=reset, fi=ri, e=extra: _fit_model(
                        problem, p, fi, knobs, c, labels, e, other, scan="coarse"))
            done_refits = iter(_parallel(refits))
            refitted = {}
            for cand, _ in looks[:REFIT_TOP]:
                fit = next(done_refits)
                if stuck:  # the better of the two, a physical one first
                    fit = min((fit, next(done_refits)), key=lambda m: (not _physical(m), m.bic))
                refitted[cand.label] = fit
            scores = [CandidateScore(round_, cand.effect, cand.label, refitted.get(cand.label, fit),
                                     current.bic - refitted.get(cand.label, fit).bic,
                                     cand.label in refitted) for cand, fit in screened]
            if not scores:
                break
            best = max(scores, key=lambda s: s.delta_bic)
            if _significant(best.delta_bic, current):
                # Fair comparison: the model without the candidate, refitted from the knob
                # values the candidate's fit found. If that alone closes the gap, the gain came
                # from a better start, not from the effect.
                found = {p.name: p.value for p in best.fit.parameters if p.name in names}
                restart, ri = set_knobs(current.params, current.ip_frequency_hz, found)
                again = _fit_model(problem, restart, ri, knobs, None, current.effects,
                                   current.n_parameters - len(knobs), other)
                again = replace(again, label=current.label)
                if again.bic < current.bic:
                    if current is baseline:
                        baseline = again
                    current = again
                    scores = [replace(c, delta_bic=current.bic - c.fit.bic) for c in scores]
            scores = [replace(s, refusal=refusal(s, current, problem)) for s in scores]
            progress(f"round {round_}: {len(scores)} candidates scored"
                     + (" (the runner-up's way)" if first else ""))
            tried += scores
            admissible = sorted((s for s in scores if not s.refusal),
                                key=lambda s: -s.delta_bic)
            if first is not None and round_ == 1:
                admissible = [s for s in admissible if s.label == first]
            if not admissible:
                best = max(scores, key=lambda s: s.delta_bic)
                reason += (f"{'; ' if reason else ''}no {'further ' if round_ > 1 else ''}"
                           f"effect claimed: the best candidate, {best.label}, is refused "
                           f"({best.refusal})")
                break
            best = admissible[0]
            reason += (f"{'; then ' if round_ > 1 else ''}{best.label} lowers the BIC by "
                       f"{best.delta_bic:.1f} (error {current.error_db:.3g} -> "
                       f"{best.fit.error_db:.3g} dB)")
            accepted.append(best)
            current = best.fit
        if len(accepted) == 2:
            # Round 2 held the first effect's own parameters where round 1 left them (a
            # calibration corner that also took part of a tilt): both are refitted
            # together, with every knob, and reported together.
            first, second = (known[a.label] for a in accepted)
            joint = joint_candidate(first, second)
            plant, fi = set_knobs(baseline.params, current.ip_frequency_hz, {
                p.name: p.value for p in current.parameters if p.name in names})
            values = {p.name: p.value for a in accepted for p in a.fit.parameters}
            joint = replace(joint, starts=({k.name: values.get(k.name, k.lower)
                                            for k in joint.knobs},))
            n_extra = current.n_parameters - len(knobs) - len(joint.knobs)
            both = _fit_model(problem, plant, fi, knobs, joint, current.effects, n_extra,
                              other, scan="coarse")
            own = {k.name for k in joint.knobs}
            if (both.bic <= current.bic and _physical(both)
                    and not any(p.at_bound for p in both.parameters if p.name in own)):
                reason += (f"; both refitted together (error {both.error_db:.3g} dB, "
                           f"BIC lower by a further {current.bic - both.bic:.1f})")
                current = replace(both, label=current.label)
                accepted[-1] = replace(accepted[-1], fit=current)
        return current, baseline, tried, reason, accepted

    current, baseline, tried, reason, accepted = search(baseline)
    # Two effects that each explain part of a low-frequency residual (a sensor calibration
    # and a tilt, blind case b2024_042): the first round's winner may leave the second no
    # way to the noise, where the runner-up would. Tried once, when round 1's runner-up is
    # admissible and gained at least RUNNER_UP_SHARE of the winner's BIC.
    runner_up = sorted((s for s in tried if s.round == 1 and not s.refusal
                        and accepted and s.label != accepted[0].label
                        and s.delta_bic >= RUNNER_UP_SHARE * accepted[0].delta_bic),
                       key=lambda s: -s.delta_bic)
    if max_effects >= 2 and not current.consistent_with_noise and runner_up:
        other_way = search(start_baseline, first=runner_up[0].label)
        if (other_way[0].consistent_with_noise, -other_way[0].bic) > (
                current.consistent_with_noise, -current.bic):
            current, baseline, tried, reason, accepted = other_way
    changed = [h.dimension for h in forms if h.chosen and not h.declared]
    if accepted and (changed or not current.consistent_with_noise):
        # The forms were chosen without the effects; with them another form may fit (a
        # mixed loss that mimicked a sensor error before the sensor error was there).
        again, forms_again = choose_model_forms(
            problem, current, dof, other, (params, ip_frequency_hz),
            current.n_parameters - len(knobs),
            only=None if not current.consistent_with_noise else changed)
        if again is not current:
            kept = {h.dimension for h in forms_again}
            current = again
            forms = [h for h in forms if h.dimension not in kept] + forms_again
    verdict = _verdict(baseline, current)
    if verdict == "no_missing_effect":
        reason = ("the declared model, refitted, is consistent with the noise"
                  + (f" ({reason})" if reason else ""))
    elif verdict == "effect_found":
        reason += "; the residual is then consistent with noise"
    else:
        where = ", ".join(b.description for b in current.bands[:3]) or (
            f"reduced chi^2 {current.reduced_chi2:.3g} over the whole band")
        reason = (f"no candidate explains the residual ({where})"
                  + (f"; partial: {reason}" if reason else ""))
    final = current if verdict == "effect_found" else baseline
    partial = tuple(s.label for s in accepted) if verdict == "unexplained_residual" else ()
    return FitResult(dof, f, measurement.values, problem.sigma, sigma_source, scale, len(f),
                     n_eff, int(np.sum(w < 0.1 * np.median(w))), baseline, final,
                     tuple(tried), reason, verdict, noise_free, tuple(forms), tuple(lines),
                     partial, current)


Verdict = Literal["no_missing_effect", "effect_found", "unexplained_residual"]


def _signature_present(effect: str, model: ModelFit, f: np.ndarray) -> bool:
    """Whether the residual has what the effect could explain (a cheap gate before its
    screening): a readout low-pass or delay acts at the top of the band, a sensor's
    corner at the bottom; the others may act anywhere."""
    top = any(b.stop_hz >= f[-1] / 2 for b in model.bands)
    bottom = any(b.start_hz <= 2 * f[0] for b in model.bands)
    if effect in ("time_delay", "anti_alias"):
        return top or not model.bands
    if effect in ("sensor_response", "sensor_calibration", "sensor_gain"):
        return bottom or not model.bands
    return True


def _verdict(baseline: ModelFit, current: ModelFit) -> Verdict:
    """The honest verdict (docs/fitting.md, "Verdict")."""
    if baseline.consistent_with_noise:
        return "no_missing_effect"
    if current is not baseline and current.consistent_with_noise:
        return "effect_found"
    return "unexplained_residual"


def _significant(delta_bic: float, model: ModelFit) -> bool:
    """A BIC gain counts when it exceeds :data:`BIC_THRESHOLD` after dividing by the
    reduced chi^2 of the model it improves (a model far from the noise gains large BICs
    from any extra freedom: the gain is measured in units of its own misfit)."""
    return delta_bic / max(1.0, model.reduced_chi2) > BIC_THRESHOLD


MAX_MODAL_MASS_FRACTION = 0.3
"""Largest plausible modal mass of an internal resonance, as a fraction of its body's."""
MAX_ASYMMETRY = 0.4
"""Largest plausible filter-to-filter stiffness asymmetry: each GAS filter is tuned on its
own working point, and +-20 % in frequency (+-40 % in stiffness) is the range a tuning
leaves; beyond it the filters would not hold the same payload."""
MAX_TILT_HEIGHT_M = 0.1
"""Largest plausible offset of the GAS springs' plane from the table's centre of mass."""
GAIN_RANGE = (0.5, 2.0)
"""Plausible flat gain of the table sensor's calibration, measured/true: a chain off by more
than a factor 2 has a wrong channel, unit or sensitivity, not a calibration error."""
GAIN = Knob("sensor_gain.gain", *GAIN_RANGE, "1")
"""The flat gain of ``sensor_gain`` as a fitted parameter (profiled, never bounded by the
solver; its bounds here are the plausible range)."""


def refusal(score: CandidateScore, model: ModelFit, problem: _Problem) -> str:
    """Why a candidate is not claimed, or "" (docs/fitting.md, "Verdict")."""
    fit = score.fit
    why = _implausible(score.effect, fit, problem.f)
    if why:
        return why
    if fit.error_db > model.error_db * (1 + 1e-3) or (
            fit.phase_error_deg > model.phase_error_deg * (1 + 1e-3)):
        return (f"it makes the error worse ({model.error_db:.3g} -> {fit.error_db:.3g} dB, "
                f"{model.phase_error_deg:.3g} -> {fit.phase_error_deg:.3g} deg)")
    if not _significant(score.delta_bic, model):
        return (f"BIC gain {score.delta_bic:.1f} not significant at reduced chi^2 "
                f"{model.reduced_chi2:.3g} (needs > {BIC_THRESHOLD:g} x max(1, chi^2_red))")
    return ""


def _implausible(effect: str, fit: ModelFit, f: np.ndarray) -> str:
    """Why the fitted values of ``effect``'s own parameters are not physical, or ""."""
    own = [p for p in fit.parameters if p.name.startswith(effect + ".")]
    values = {p.name.split(".", 1)[1]: p.value for p in own}
    if "gain" in values and not GAIN_RANGE[0] < values["gain"] < GAIN_RANGE[1]:
        return (f"flat gain {values['gain']:.3g} outside {GAIN_RANGE[0]:g}-{GAIN_RANGE[1]:g} "
                "(a wrong channel or unit, not a calibration error)")
    at_bound = [p.name.split(".", 1)[1] for p in own if p.at_bound]
    if at_bound:
        return f"{', '.join(at_bound)} at its bound"
    if "modal_mass_fraction" in values and values["modal_mass_fraction"] > MAX_MODAL_MASS_FRACTION:
        return (f"modal mass {values['modal_mass_fraction']:.0%} of the body "
                f"(> {MAX_MODAL_MASS_FRACTION:.0%})")
    if "asymmetry" in values and values["asymmetry"] > MAX_ASYMMETRY:
        return f"asymmetry {values['asymmetry']:.0%} (> {MAX_ASYMMETRY:.0%})"
    if "height_m" in values and abs(values["height_m"]) > MAX_TILT_HEIGHT_M:
        return f"spring plane {values['height_m']:+.3g} m off the table (> {MAX_TILT_HEIGHT_M} m)"
    if effect in ("internal_resonance", "little_pendulum_vertical") and not (
            f[1] <= values.get("frequency_hz", f[1]) <= f[-2]):
        return (f"its mode at {values['frequency_hz']:.3g} Hz is outside the measured band's "
                "resolution")
    return ""


# --------------------------------------------------------------------------- model forms
@dataclass(frozen=True)
class FormHypothesis:
    """One value of one discrete model-form choice, fitted: how much the data like it."""

    dimension: str  # the config key decided ("ip.damping.type", ...)
    value: str
    bic: float
    reduced_chi2: float
    declared: bool  # the configuration's own value
    chosen: bool  # the value the final baseline uses


def model_forms(params: Parameters, dof: str) -> list[tuple[str, str, list[tuple[str, dict]]]]:
    """The discrete model-form choices the data of ``dof`` decide between.

    Each is ``(dimension, declared value, [(value, edits), ...])``: the damping form of every
    lossy element the DOF sees (viscous, hysteretic, mixed), and the note's contested
    readings that change this DOF's response (docs/seed-notes.md): where the IP leg's
    centre of mass is measured from (horizontal DOFs) and the IP legs' x spacing (yaw).
    """
    group = dof_group(dof)
    out: list[tuple[str, str, list[tuple[str, dict]]]] = []
    for element in damped_elements(params, dof):
        damping = knob_path_damping(params, element)
        if not math.isfinite(damping.quality_factor):
            continue
        key = f"{element}.damping"
        out.append((f"{key}.type", damping.type, [
            (kind, {f"{key}.type": kind, f"{key}.viscous_fraction": 0.5} if kind == "mixed"
             else {f"{key}.type": kind}) for kind in ("viscous", "hysteretic", "mixed")]))
    if group == "horizontal":
        out.append(("ip.centre_of_mass_measured_from", params.ip.centre_of_mass_measured_from,
                    [(v, {"ip.centre_of_mass_measured_from": v}) for v in ("top", "bottom")]))
    if dof == "rz":
        declared = f"{params.ip.spacing_x_m:g}"
        values = dict.fromkeys([declared, "0.1", "1.1"])
        out.append(("ip.spacing_x_m", declared,
                    [(v, {"ip.spacing_x_m": float(v)}) for v in values]))
    return out


def choose_model_forms(problem: _Problem, baseline: ModelFit, dof: str,
                       other: Sequence[tuple[float, str]], declared: tuple[Parameters, float],
                       n_extra: int = 0, only: Sequence[str] | None = None,
                       ) -> tuple[ModelFit, list[FormHypothesis]]:
    """Decide the discrete model-form choices by the data (docs/fitting.md, "Model forms").

    A hypothesis is one value of every choice. Tried are the *neighbours* of the current
    model (one choice changed to another pure value, from the current fit's knobs) and,
    when the current model is not at the noise, *every combination* of every value (mixed
    included) from the declared knob values, ``declared = (params, ip_frequency_hz)``: a
    model in a wrong form pushes its knobs to mimic the right one (a knob at its bound),
    and the right form is then found from where the configuration started, not from
    there. Each hypothesis is fitted quickly (:func:`_fit_model`, ``quick``), the best
    :data:`REFINE_TOP` by BIC are refitted on the whole grid, and the lowest BIC of those
    wins if its gain over the current model is significant (:func:`_significant`) or it is
    as good with fewer parameters (a mixed form whose fraction went to 0 or 1 gives way to
    the pure form). After a change the new model's neighbours are tried once more.
    Returns the chosen model and, for every value of every choice, its best fit's BIC.
    """
    forms = [form for form in model_forms(baseline.params, dof)
             if only is None or form[0] in only]
    dims = [d for d, _, _ in forms]
    if not dims:  # (a lossless model of a DOF without contested readings)
        return baseline, []
    options = {d: [v for v, _ in values] for d, _, values in forms}
    edits_of = {(d, v): e for d, _, values in forms for v, e in values}
    config_values = {d: v for d, v, _ in model_forms(declared[0], dof)}
    reset = {k.name: knob_value(*declared, k.name) for k in active_knobs(declared[0], dof)}

    def key(fit: ModelFit) -> tuple[str, ...]:
        now = {d: v for d, v, _ in model_forms(fit.params, dof)}
        return tuple(now[d] for d in dims)

    def job(p: Parameters, f_ip: float, quick: bool, robust: bool = False
            ) -> Callable[[], ModelFit | None]:
        """The fit of ``p``'s model, quick, on the whole grid from a quick one, or
        (``robust``) on the whole grid from afar (None if it cannot be made: an edit that
        breaks the model is a value the data cannot choose)."""
        def run() -> ModelFit | None:
            try:
                return _fit_model(problem, p, f_ip, active_knobs(p, dof), None,
                                  baseline.effects, n_extra, other, quick=quick,
                                  robust=robust)
            except (ModelError, ValueError, np.linalg.LinAlgError):
                return None
        return run

    def edited(p: Parameters, combo: Sequence[str]) -> Parameters:
        return updated(p, {k: v for d, c in zip(dims, combo, strict=True)
                           for k, v in edits_of[(d, c)].items()})

    current = baseline
    tried: dict[tuple[str, ...], ModelFit] = {key(baseline): baseline}  # best fit of each
    for sweep in range(2):  # a second look around the model a change chose
        now = key(current)
        neighbours = [now[:i] + (v,) + now[i + 1:] for i, d in enumerate(dims)
                      for v in options[d] if v not in (now[i], "mixed")]
        # A reading moves a mode far (the leg's centre of mass the leg tops' mode, 36 vs 95
        # Hz, which the pendulum length follows): from the current knobs a quick fit stays
        # in the old basin (rz example of docs/fitting.md: BIC +5e5 quick, +21 fitted), so a
        # changed reading is fitted on the whole grid at once, robustly.
        far = [c for c in neighbours if any(a != b and not d.endswith(".damping.type")
                                            for a, b, d in zip(c, now, dims, strict=True))]
        direct = [m for m in _parallel([job(edited(current.params, c), current.ip_frequency_hz,
                                            False, robust=True) for c in far]) if m is not None]
        starts = [(edited(current.params, c), current.ip_frequency_hz)
                  for c in neighbours if c not in far]
        if sweep == 0 and not current.consistent_with_noise:
            starts += [set_knobs(edited(current.params, c), current.ip_frequency_hz, reset)
                       for c in itertools.product(*(options[d] for d in dims))]
        quick = [m for m in _parallel([job(p, fi, True) for p, fi in starts], QUICK_BATCH)
                 if m is not None]
        quick.sort(key=lambda m: m.bic)
        # A quick fit with over twice the current chi^2 is not refitted: from the current
        # knobs a refit lowered a quick fit's chi^2 by ~1 % (family seed 1013), and from
        # the declared ones a right form's quick fit is already below the current model's
        # (seeds 1001, 1036).
        refined = direct + [m for m in _parallel([job(m.params, m.ip_frequency_hz, False)
                                                  for m in quick[:REFINE_TOP]
                                                  if m.chi2 < 2 * current.chi2])
                            if m is not None]
        for fit in quick + refined:
            if key(fit) not in tried or fit.bic < tried[key(fit)].bic:
                tried[key(fit)] = fit
        # Only whole-grid fits are chosen (a quick one only ranks its hypothesis).
        # A fit that is no valid config (a wand made too long) loses to any that is.
        same = min([current] + [m for m in refined if key(m) == now],
                   key=lambda m: (not _physical(m), m.bic))
        best = min([same] + refined, key=lambda m: (not _physical(m), m.bic))
        simpler = best.n_parameters < same.n_parameters
        changed = key(best) != now and (_significant(same.bic - best.bic, same)
                                        or (simpler and best.bic < same.bic)
                                        or (_physical(best) and not _physical(same)))
        current = best if changed else same
        if not changed:
            break
    chosen = key(current)
    table = []
    for i, d in enumerate(dims):
        for v in options[d]:
            fits = [m for c, m in tried.items() if c[i] == v]
            if fits:
                m = min(fits, key=lambda m: m.bic)
                table.append(FormHypothesis(d, v, m.bic, m.reduced_chi2,
                                            v == config_values.get(d), v == chosen[i]))
    return (baseline if current is baseline else replace(current, label=baseline.label)), table


RUNNER_UP_SHARE = 0.5
"""A first-round runner-up gaining at least this share of the winner's BIC gain is given
its own second round when the winner's does not reach the noise."""
FAR_FROM_DECLARED = 3.0
"""A knob fitted more than this factor from its declared value is treated as one at a
bound when candidates are refitted (they also start from the declared value). The
declared family is +-50 % (test_fit_family), so a factor 3 is outside it."""


REFINE_TOP = 3
"""Model-form hypotheses refitted on the whole grid after their quick fits (the best by
BIC)."""


T = TypeVar("T")
PROCESSES = 2
"""Processes across the model-form hypotheses (the machine's two cores; 1: in process)."""
QUICK_BATCH = 6
"""Fewest quick fits worth forking for (benchmarks/bench_fit.py's x control: its three
quick form fits take 0.87 s forked and 0.73 s in process, busy machine)."""


_CALLS: list[Callable[[], object]] = []


def _call(i: int) -> object:
    return _CALLS[i]()


def _parallel(calls: list[Callable[[], T]], least: int = 2) -> list[T]:
    """Each call's result, in :data:`PROCESSES` forked processes when there are ``least``
    or more calls (each a fit of ~0.1-1 s; a fork costs ~30 ms), else here, in order.
    Quick fits (~0.1 s) pass :data:`QUICK_BATCH`: a worker starts with the caches
    (:mod:`hamsas_cli.fit.forward`) of the fork and loses what it measures, which costs a
    few of them as much as it saves.

    The calls are closures (not picklable): the forked workers inherit them from
    ``_CALLS``; only their results travel back.
    """
    if len(calls) < max(2, least) or PROCESSES < 2:
        return [c() for c in calls]
    _CALLS[:] = calls
    try:
        context = multiprocessing.get_context("fork")
        with ProcessPoolExecutor(min(PROCESSES, len(calls)), mp_context=context) as pool:
            return list(pool.map(_call, range(len(calls))))
    finally:
        _CALLS.clear()


def forms_summary(result: FitResult) -> list[tuple[str, str, str]]:
    """Per model-form choice: (dimension, chosen value, how strongly the data prefer it)."""
    out = []
    for dimension in dict.fromkeys(h.dimension for h in result.forms):
        rows = sorted((h for h in result.forms if h.dimension == dimension),
                      key=lambda h: h.bic)
        chosen = next(h for h in rows if h.chosen)
        others = [h for h in rows if h is not chosen]
        if not others:
            continue
        runner = others[0]
        gain = runner.bic - chosen.bic
        how = (f"BIC lower by {gain:.4g} than {runner.value}" if gain > 0 else
               f"declared; {runner.value} lowers the BIC by {-gain:.1f}, not significant")
        out.append((dimension, chosen.value + (" (declared)" if chosen.declared else ""), how))
    return out


# --------------------------------------------------------------------------- lines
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


# --------------------------------------------------------------------------- residual
def residual_bands(frequency_hz: np.ndarray, log_ratio: np.ndarray, sigma: np.ndarray,
                   other_modes: Sequence[tuple[float, str]] = (),
                   sigma_phase: np.ndarray | None = None) -> list[ResidualBand]:
    """Bands where the residual is significant, each described in words.

    A running mean over ``w`` points (about a twentieth of a decade, at least 5) of the
    normalised residual, times ``sqrt(w)``, is its significance in standard errors; runs
    above :data:`SIGNIFICANCE` in magnitude or phase are bands.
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
    bands = []
    for i, j in zip(firsts.tolist(), lasts.tolist(), strict=True):  # a few bands, not points
        sl = slice(i, j + 1)
        weight = 1 / sigma[sl] ** 2
        smooth_db = smooth[sl]
        k = i + int(np.argmax(np.abs(zm[sl]) + np.abs(zp[sl])))
        peak_db = float(DB_PER_NEPER * np.sum(weight * log_ratio.real[sl]) / np.sum(weight))
        peak_deg = float(np.degrees(np.sum(weight * log_ratio.imag[sl]) / np.sum(weight)))
        desc = _describe(f, i, j, k, smooth_db, log_ratio, other_modes)
        bands.append(ResidualBand(float(f[i]), float(f[j]), float(f[k]), peak_db, peak_deg,
                                  float(sig[sl].max()), desc))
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
