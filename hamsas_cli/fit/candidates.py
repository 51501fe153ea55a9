"""The candidate effects a residual may ask for, each with its own parameters and starts.

Each is an extension of the model (:mod:`hamsas_cli.config.effects`) or a flat sensor
gain (profiled out by the solver), named by a typed :class:`~hamsas_cli.fit.effects.Effect`
(docs/fitting.md, "Candidates"). Starting points come from the residual's bands (their
peak frequencies) and from a few physically typical values, so that a screening fit finds
the right basin.

Pure: parameters in, candidates out.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace

import numpy as np

from hamsas_cli.config.edits import (
    CROSS_COUPLINGS,
    MASS_COUPLINGS,
    cross_coupled,
    mass_offset,
    updated,
    with_effects,
)
from hamsas_cli.config.effects import (
    AntiAlias,
    EffectDamping,
    InternalResonance,
    LittlePendulumVertical,
    SensorCalibration,
    SensorCoupling,
    SensorResponse,
    SensorShelf,
    SupportResonance,
    TiltCoupling,
    TimeDelay,
    reads,
)
from hamsas_cli.config.parameters import Parameters
from hamsas_cli.config.types import accepted_range
from hamsas_cli.dofs import ANGULAR_DOFS, dof_group
from hamsas_cli.fit.effects import Effect
from hamsas_cli.fit.knobs import VERTICAL, Knob, Model
from hamsas_cli.fit.residuals import ResidualBand
from hamsas_cli.fit.sensor import can_read

Builder = Callable[[Parameters, dict[str, float]], Parameters]
"""Parameters and the candidate's own values -> the parameters with the effect in."""


@dataclass(frozen=True)
class Candidate:
    """One candidate model extension with its own parameters and starting points.

    ``effects`` is one effect, or two refitted together (:func:`joint_candidate`).
    """

    effects: tuple[Effect, ...]
    knobs: tuple[Knob, ...]
    build: Builder
    starts: tuple[dict[str, float], ...] = field(default=({},))
    related: tuple[str, ...] = ()  # knobs of the baseline freed in its screening fit
    held: tuple[str, ...] = ()  # own knobs held at their start in its screening fit

    @property
    def effect(self) -> Effect:
        """The effect (the first, for a joint candidate)."""
        return self.effects[0]

    @property
    def label(self) -> str:
        return " + ".join(e.label for e in self.effects)

    @property
    def prefix(self) -> str:
        """What the own parameters' names start with in the fit's report
        (``sensor_calibration.frequency_hz``); a joint candidate's knobs carry it already."""
        return f"{self.effect.kind}." if len(self.effects) == 1 else ""

    @property
    def flat_gain(self) -> bool:
        """Whether it is the flat gain alone (a parameter the solver profiles out)."""
        return self.effects == (self.effect,) and self.effect.kind == "sensor_gain"


ELEMENTS = {"little_pendulum_vertical": LittlePendulumVertical,
            "internal_resonance": InternalResonance, "sensor_calibration": SensorCalibration,
            "tilt_coupling": TiltCoupling, "time_delay": TimeDelay, "anti_alias": AntiAlias,
            "sensor_response": SensorResponse, "support_resonance": SupportResonance,
            "sensor_coupling": SensorCoupling, "sensor_shelf": SensorShelf}
"""The config element each effect kind becomes (the others, a flat gain and a stiffness
asymmetry, are no element of their own)."""
SCHEMA_MARGIN = 1e-6
"""Relative margin kept inside an element's accepted range when a candidate's bound is
moved to it (a log coordinate's round trip must not step over the limit)."""


def within_schema(candidate: Candidate) -> Candidate | None:
    """``candidate`` with its own knobs' bounds and starts inside what its element accepts
    (:func:`~hamsas_cli.config.types.accepted_range`): a bound beyond the element's range
    is moved just inside it, a start clipped to the bounds (issue 18 item 0: an anti-alias
    corner of 30 times a 1100 Hz band, 33 kHz, is no valid ``AntiAlias``). None when no
    value is left (an anti-alias corner of at least 0.3 times a band above 33 kHz)."""
    element = ELEMENTS.get(candidate.effect.kind) if len(candidate.effects) == 1 else None
    if element is None:
        return candidate
    knobs = []
    for k in candidate.knobs:
        low, high = (accepted_range(element, k.name) if k.name in element.model_fields
                     else (-math.inf, math.inf))
        lower = k.lower if k.lower >= low else low + SCHEMA_MARGIN * max(abs(low), 1e-300)
        upper = k.upper if k.upper <= high else high - SCHEMA_MARGIN * abs(high)
        knobs.append(replace(k, lower=lower, upper=upper))
    if all(a == b for a, b in zip(knobs, candidate.knobs, strict=True)):
        return candidate
    if any(k.lower >= k.upper for k in knobs):
        return None
    bounds = {k.name: (k.lower, k.upper) for k in knobs}
    starts = tuple({n: (min(max(v, bounds[n][0]), bounds[n][1]) if n in bounds else v)
                    for n, v in start.items()} for start in candidate.starts)
    return replace(candidate, knobs=tuple(knobs), starts=starts)


def joint_candidate(first: Candidate, second: Candidate) -> Candidate:
    """Two effects as one candidate, each one's own parameters named
    ``<effect>.<parameter>`` (as the fit reports them one at a time)."""
    def own(c: Candidate, v: dict[str, float]) -> dict[str, float]:
        return {k.name: v[f"{c.effect.kind}.{k.name}"] for k in c.knobs}

    def build(p: Parameters, v: dict[str, float]) -> Parameters:
        return second.build(first.build(p, own(first, v)), own(second, v))

    knobs = tuple(replace(k, name=f"{c.effect.kind}.{k.name}")
                  for c in (first, second) for k in c.knobs)
    return Candidate(first.effects + second.effects, knobs, build)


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


def _sensor(dof: str, sensor: str | None = None) -> Builder:
    def build(p: Parameters, v: dict[str, float]) -> Parameters:
        existing = list(p.effects.sensor_calibration) if p.effects else []
        return with_effects(p, sensor_calibration=existing + [SensorCalibration(
            dof=dof, sensor=sensor, frequency_hz=v["frequency_hz"],
            quality_factor=v["quality_factor"])])
    return build


def _acting(elements: Sequence, dof: str, sensor: str | None) -> bool:
    """Whether one of the readout ``elements`` acts on ``sensor`` of ``dof`` (None: on any
    sensor of ``dof``, a candidate for all of them)."""
    return any(e.dof == dof if sensor is None else reads(e, dof, sensor) for e in elements)


def _support(dof: str) -> Builder:
    def build(p: Parameters, v: dict[str, float]) -> Parameters:
        existing = list(p.effects.support_resonance) if p.effects else []
        return with_effects(p, support_resonance=existing + [SupportResonance(
            dof=dof, frequency_hz=v["frequency_hz"], quality_factor=v["quality_factor"])])
    return build


def _shelf(dof: str, order: int, sensor: str | None = None) -> Builder:
    def build(p: Parameters, v: dict[str, float]) -> Parameters:
        existing = list(p.effects.sensor_shelf) if p.effects else []
        return with_effects(p, sensor_shelf=existing + [SensorShelf(
            dof=dof, sensor=sensor, order=order, low_gain=v["low_gain"], corner_hz=v["corner_hz"])])
    return build


def _tilt(p: Parameters, v: dict[str, float]) -> Parameters:
    p = updated(p, {k.name: v[k.name] for k in PITCH})
    return with_effects(p, tilt_coupling=TiltCoupling(height_m=v["height_m"]))


def _tilt_with_loss(kind: str) -> Builder:
    def build(p: Parameters, v: dict[str, float]) -> Parameters:
        return _tilt(updated(p, {"gas.vertical.damping.type": kind}), v)
    return build


def _coupled(dof: str, partner: str) -> Builder:
    def build(p: Parameters, v: dict[str, float]) -> Parameters:
        return cross_coupled(p, dof, partner, v["asymmetry"])
    return build


def _unchanged(p: Parameters, v: dict[str, float]) -> Parameters:
    return p


PITCH = (VERTICAL[0], VERTICAL[2])
"""The GAS vertical frequency and Q, knobs of ``tilt_coupling``: the vertical springs make
the table's pitch and roll stiffness ``K``, which sets the tilt's size (below the tilt mode
the sensor reads ``1 - g h M / K`` times the translation, docs/fitting.md) and the tilt
mode itself; a horizontal measurement constrains them only through the tilt."""


def distinct(frequencies: Sequence[float], ratio: float = 1.3) -> list[float]:
    """Starting frequencies without near repeats: a later one within ``ratio`` of one kept
    (the residual's peaks come first, then the typical values) starts the same basin."""
    kept: list[float] = []
    for f in frequencies:
        if all(max(f, k) / min(f, k) >= ratio for k in kept):
            kept.append(f)
    return kept


def _readout(kind: str, dof: str, order: int | None = None, compensated: int = 0,
             sensor: str | None = None) -> Builder:
    def build(p: Parameters, v: dict[str, float]) -> Parameters:
        existing = list(getattr(p.effects, kind)) if p.effects else []
        element = (TimeDelay(dof=dof, sensor=sensor, delay_s=v["delay_s"])
                   if kind == "time_delay" else
                   AntiAlias(dof=dof, sensor=sensor, order=order, corner_hz=v["corner_hz"])
                   if kind == "anti_alias" else
                   SensorResponse(dof=dof, sensor=sensor, order=order, corner_hz=v["corner_hz"],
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
                       delay_s: float | None = None, sensor: str | None = None
                       ) -> list[Candidate]:
    """The readout chain's candidates (docs/fitting.md): a delay, an anti-alias low-pass of
    2 or 4 poles, an uncompensated sensor high-pass of 1 or 3 poles (2 is
    ``sensor_calibration``'s), a 3-pole sensor read as a 2-pole one. Each only once per
    DOF. ``delay_s``: the residual's own estimate (:func:`delay_estimate_s`), tried first.
    ``sensor``: the one sensor of ``dof`` they act on (None: all of them); it names where
    they act (``time_delay(x_s2)``) and goes into the element written."""
    effects = params.effects
    have = {kind for kind in ("time_delay", "anti_alias", "sensor_response")
            if effects and _acting(getattr(effects, kind), dof, sensor)}
    where = sensor or dof
    out: list[Candidate] = []
    if "time_delay" not in have:
        out.append(Candidate((Effect("time_delay", where),),
                             (Knob("delay_s", 1e-5, 0.05, "s"),),
                             _readout("time_delay", dof, sensor=sensor),
                             tuple({"delay_s": t} for t in distinct(
                                 ([delay_s] if delay_s and 2e-5 < delay_s < 0.04 else [])
                                 + [1e-3, 5e-3]))))
    if "anti_alias" not in have:
        for order in (2, 4):
            out.append(Candidate(
                (Effect("anti_alias", where, order),),
                (Knob("corner_hz", 0.3 * f_max_hz, 30 * f_max_hz, "Hz"),),
                _readout("anti_alias", dof, order, sensor=sensor),
                tuple({"corner_hz": r * f_max_hz} for r in (1.0, 3.0))))
    if "sensor_response" not in have:
        corner = Knob("corner_hz", 1e-4, 1.0, "Hz")
        for order, compensated in ((1, 0), (3, 0), (3, 2)):
            # a compensation has its own corner: the nominal one it was made for
            own = (corner, replace(corner, name="compensated_corner_hz"))[:1 + (compensated > 0)]
            out.append(Candidate(
                (Effect("sensor_response", where, order, compensated),),
                own, _readout("sensor_response", dof, order, compensated, sensor),
                tuple({k.name: c for k in own} for c in (3e-3, 3e-2))))
    return [c for c in map(within_schema, out) if c is not None]


def candidates(params: Parameters, dof: str, bands: Sequence[ResidualBand] = (),
               f_max_hz: float = 100.0, delay_s: float | None = None,
               input: str | None = None, moved: Sequence[str] = (),
               others: Sequence[str] = (), f_min_hz: float = 1e-3,
               sensor: str | None = None) -> list[Candidate]:
    """The candidate effects that apply to a measurement of ``dof`` driven in ground DOF
    ``input`` (default: ``dof``) given the current model (``f_min_hz``, ``f_max_hz``: the
    measured band's edges [Hz]).

    ``moved``: the table DOFs the current model moves under the drives of ``dof``'s
    measurements (:func:`~hamsas_cli.fit.sensor.moved_dofs`): a sensor coupling from one
    of them is a candidate, from any other it reads nothing. ``others``: the DOFs the
    set's other measurements read: a sensor coupling from one of them that only a plant
    coupling can make visible is tried with it (:func:`coupled_pair_candidates`).
    ``sensor``: the readout candidates are those of this one sensor of ``dof`` (None: of
    all its sensors at once, when the set reads ``dof`` with one).
    (A change of damping form is not a candidate: it is a model-form hypothesis of the
    baseline, :func:`hamsas_cli.fit.forms.model_forms`.)
    """
    peaks = sorted({round(b.peak_hz, 6) for b in bands})[:4]
    effects = params.effects
    out = (_resonance_candidates(params, dof, peaks)
           + _calibration_candidates(params, dof, sensor))
    out += support_candidates(params, input or dof, bands)
    out += shelf_candidates(params, dof, bands, f_min_hz, f_max_hz, sensor)
    if dof in ("x", "y") and (effects is None or effects.tilt_coupling is None):
        out += _tilt_candidates(params)
    out += ([_gain_candidate(dof, sensor)]
            + readout_candidates(params, dof, f_max_hz, delay_s, sensor)
            + _coupling_candidates(params, dof) + _mass_candidates(dof)
            + sensor_coupling_candidates(params, dof, moved, sensor)
            + coupled_pair_candidates(params, dof, moved, others, sensor))
    return [c for c in map(within_schema, out) if c is not None]


def _resonance_candidates(params: Parameters, dof: str, peaks: Sequence[float]
                          ) -> list[Candidate]:
    """The little pendulum's vertical mode and the internal resonances of the bodies."""
    group = dof_group(dof)
    out: list[Candidate] = []
    effects = params.effects
    if group == "vertical" and (effects is None or effects.little_pendulum_vertical is None):
        freqs = distinct([f for f in peaks if 1 <= f <= 300] + [8.0, 25.0, 70.0])
        out.append(Candidate(
            (Effect("little_pendulum_vertical"),),
            (Knob("frequency_hz", 1.0, 300.0, "Hz"), Knob("quality_factor", 1.0, 1e4, "1")),
            _lpv, tuple({"frequency_hz": f, "quality_factor": 30.0} for f in freqs)))
    bodies = ("table",) if group == "vertical" else ("table", "spring_box", "ip_leg")
    freqs = distinct([f for f in peaks if 0.05 <= f <= 500] + [3.0, 30.0])
    for body in bodies:
        out.append(Candidate(
            (Effect("internal_resonance", f"{body}.{dof}"),),
            (Knob("frequency_hz", 0.05, 500.0, "Hz"), Knob("quality_factor", 1.0, 1e4, "1"),
             Knob("modal_mass_fraction", 1e-4, 0.5, "1")),
            _internal(body, dof),
            tuple({"frequency_hz": f, "quality_factor": 30.0, "modal_mass_fraction": 0.05}
                  for f in freqs)))
    return out


SUPPORT_BAND_HZ = (3.0, 200.0)
"""Residual peaks [Hz] a support frame's resonance starts from: a frame (a pier, a
stand, a cross-beam under the feet) loaded by the isolator rings at tens of Hz; below
3 Hz the peaks are the isolator's own modes."""


def support_candidates(params: Parameters, input: str, bands: Sequence[ResidualBand] = ()
                       ) -> list[Candidate]:
    """A resonance of the support frame under the IP feet in ground DOF ``input``
    (docs/fitting.md, "Candidates"), once per ground DOF: a plant effect, acting on
    every measurement driven in ``input``. Starts: the residual's peaks in
    :data:`SUPPORT_BAND_HZ` and the typical 15 and 40 Hz, Q 20."""
    effects = params.effects
    if effects and any(e.dof == input for e in effects.support_resonance):
        return []
    low, high = SUPPORT_BAND_HZ
    peaks = sorted({round(b.peak_hz, 6) for b in bands if low <= b.peak_hz <= high})[:4]
    return [Candidate(
        (Effect("support_resonance", input),),
        (Knob("frequency_hz", 1.0, 300.0, "Hz"), Knob("quality_factor", 1.0, 1e3, "1")),
        _support(input),
        tuple({"frequency_hz": f, "quality_factor": 20.0}
              for f in distinct(peaks + [15.0, 40.0])))]


def _tilt_candidates(params: Parameters) -> list[Candidate]:
    """The tilt brings the GAS vertical springs into a horizontal measurement, and with
    them their loss form, which no horizontal form search has decided: the tilt is tried
    with the declared form and with each other pure one (blind case b2025_005: a
    hysteretic truth reaches the noise only as such, 0.334 dB against 0.486)."""
    vertical = params.gas.vertical.damping
    kinds = [vertical.type] + ([k for k in ("viscous", "hysteretic") if k != vertical.type]
                               if math.isfinite(vertical.quality_factor) else [])
    declared = Model(params, 1.0)
    starts = tuple({"height_m": h,
                    PITCH[0].name: r * declared.knob(PITCH[0].name),
                    PITCH[1].name: declared.knob(PITCH[1].name)}
                   for h in (-1e-3, 1e-3) for r in (1.0, math.exp(-0.5), math.exp(0.5)))
    return [Candidate(
        (Effect("tilt_coupling", loss=None if kind == vertical.type else kind),),
        (Knob("height_m", -0.2, 0.2, "m", log=False), *PITCH),
        _tilt if kind == vertical.type else _tilt_with_loss(kind),
        starts, held=tuple(k.name for k in PITCH)) for kind in kinds]


def _calibration_candidates(params: Parameters, dof: str, sensor: str | None = None
                            ) -> list[Candidate]:
    """A sensor calibration error (its resonance moved), once per DOF (or ``sensor``)."""
    effects = params.effects
    out: list[Candidate] = []
    if not (effects and _acting(effects.sensor_calibration, dof, sensor)):
        nominal = SensorCalibration.model_fields["nominal_frequency_hz"].default
        q0 = SensorCalibration.model_fields["nominal_quality_factor"].default
        out.append(Candidate(
            (Effect("sensor_calibration", sensor or dof),),
            (Knob("frequency_hz", nominal / 3, nominal * 3, "Hz"),
             Knob("quality_factor", 0.1, 10.0, "1")),
            _sensor(dof, sensor),
            tuple({"frequency_hz": nominal * r, "quality_factor": q0} for r in (0.85, 1.15))))
    return out


SHELF_GAIN = (0.3, 3.0)
"""Bounds of a fitted shelf's low-frequency level, measured/true (a compensation short or
over by up to a factor 3, 10 dB; the element accepts 0.2-5)."""
SHELF_CORNER_HZ = (1e-3, 10.0)
"""Bounds of a fitted shelf's corner [Hz], further kept inside the measured band: a corner
below it is a flat level of 1 there, one above it a flat gain (``sensor_gain``)."""


def shelf_start(bands: Sequence[ResidualBand], f_min_hz: float) -> dict[str, float] | None:
    """The shelf the residual suggests: a band from the bottom of the measured range (it
    starts within a factor 2 of ``f_min_hz``) ending at ``stop_hz`` with the level
    ``magnitude_db`` at its peak is a shelf of that level with its corner at the band's
    end. None without such a band."""
    low = [b for b in bands if b.start_hz <= 2 * f_min_hz and b.magnitude_db != 0]
    if not low:
        return None
    b = min(low, key=lambda b: b.start_hz)
    # (clipped to +-400 dB before the power: an entry the model reads nothing of has a band
    # of ~9000 dB, whose gain overflows; the start is clipped to the knob's bounds after)
    level_db = min(max(b.magnitude_db, -400.0), 400.0)
    return {"low_gain": 10 ** (level_db / 20), "corner_hz": b.stop_hz}


def shelf_candidates(params: Parameters, dof: str, bands: Sequence[ResidualBand],
                     f_min_hz: float, f_max_hz: float, sensor: str | None = None
                     ) -> list[Candidate]:
    """A calibration error of shelf form (docs/fitting.md, "Shelf") of 1 or 2 stages, once
    per DOF: its level from a deficit or an excess, its corner inside the measured band
    ``f_min_hz``-``f_max_hz`` [Hz]; starts from the residual's low band
    (:func:`shelf_start`), then from a deficit and an excess at two typical corners.
    ``sensor``: of that one sensor of ``dof`` (None: of all of them)."""
    effects = params.effects
    if effects and _acting(effects.sensor_shelf, dof, sensor):
        return []
    corner = Knob("corner_hz", max(SHELF_CORNER_HZ[0], f_min_hz),
                  min(SHELF_CORNER_HZ[1], f_max_hz), "Hz")
    if corner.lower >= corner.upper:
        return []
    knobs = (Knob("low_gain", *SHELF_GAIN, "1"), corner)
    typical = [{"low_gain": g, "corner_hz": c} for g, c in ((0.7, 0.05), (1.4, 0.5))]
    found = shelf_start(bands, f_min_hz)
    clip = {k.name: (k.lower * 1.01, k.upper / 1.01) for k in knobs}
    starts = tuple({n: float(np.clip(v, *clip[n])) for n, v in start.items()}
                   for start in ([found] if found else []) + typical)
    return [Candidate((Effect("sensor_shelf", sensor or dof, order),), knobs,
                      _shelf(dof, order, sensor), starts) for order in (1, 2)]


def _gain_candidate(dof: str, sensor: str | None = None) -> Candidate:
    """A flat gain error of the table sensor's calibration (of ``sensor``, None: of every
    sensor of ``dof``; :meth:`~hamsas_cli.fit.problem.Problem.read_by` of its ``where``)."""
    # A flat gain error of the table sensor's calibration (measured = g x true): ln g only
    # shifts ln|H|, profiled out in every fit that has it (lsq.solve). Above the lowest
    # mode |T| scales as its frequency squared, which the baseline has moved to absorb the
    # gain there: the screening frees it.
    return Candidate((Effect("sensor_gain", sensor or dof),), (), _unchanged,
                     related=("gas.vertical.frequency_hz" if dof_group(dof) == "vertical"
                              else "ip_frequency_hz",))


def _coupling_candidates(params: Parameters, dof: str) -> list[Candidate]:
    """A stiffness asymmetry of the GAS filters coupling a partner DOF into ``dof``."""
    out: list[Candidate] = []
    for partner, direction, _ in CROSS_COUPLINGS[dof]:
        scale = getattr(params.gas.stiffness_scale, direction)
        if all(s == scale[0] for s in scale):
            out.append(Candidate(
                (Effect("cross_coupling", f"{partner}->{dof}"),),
                (Knob("asymmetry", 1e-3, 0.6, "1"),),
                _coupled(dof, partner),
                tuple({"asymmetry": a} for a in (0.1, 0.3))))
    return out


MASS_OFFSET = Knob("offset_m", -0.2, 0.2, "m", log=False)
"""The table's centre of mass off an axis [m]: signed, within the table's 0.2 m of its
geometric centre either way (the payload's layout moves it by centimetres)."""


def _mass(axis: int) -> Builder:
    def build(p: Parameters, v: dict[str, float]) -> Parameters:
        return mass_offset(p, axis, v["offset_m"])
    return build


def _mass_candidate(axis: int) -> Candidate:
    pairs = MASS_COUPLINGS[axis]
    return Candidate(
        (Effect("cross_coupling", ", ".join(f"{a}<->{b}" for a, b in pairs),
                via="centre_of_mass"),),
        (MASS_OFFSET,), _mass(axis), tuple({"offset_m": e} for e in (-0.02, 0.02)))


def _mass_axes(dof: str) -> list[int]:
    """The axes along which the centre of mass couples ``dof`` to another DOF."""
    return [axis for axis, pairs in MASS_COUPLINGS.items() if any(dof in p for p in pairs)]


def _mass_candidates(dof: str) -> list[Candidate]:
    """The table's centre of mass off the yaw axis in the horizontal plane, coupling the
    DOFs of :data:`~hamsas_cli.config.edits.MASS_COUPLINGS` through the mass matrix (y:
    x with rz and z with rx), one candidate per axis that touches ``dof``; its knob is the
    offset (``optical_table.centre_of_mass_offset_m``), started 2 cm off either way."""
    return [_mass_candidate(axis) for axis in _mass_axes(dof)]


SENSOR_COUPLING_BOUNDS = {"same": 0.3, "lever": 2.0, "per_metre": 2.0}
"""Bounds (+-) of a sensor coupling's coefficient by kind: a same-kind coupling [1] of an
axis turned by under 0.3 rad; a translation sensor's lever arm [m] within 2 m of the axis
(the table is 2 m across); a rotation sensor reading translation [rad/m]: its translation
pair's mismatch over their base, under 2 rad/m."""

COUPLING_UNITS = {"same": "1", "lever": "m", "per_metre": "rad/m"}
"""The unit of a sensor coupling's coefficient by kind (the reading's per the other DOF's)."""


def _coupling_kind(dof: str, from_dof: str) -> str:
    rotation, from_rotation = dof in ANGULAR_DOFS, from_dof in ANGULAR_DOFS
    if rotation == from_rotation:
        return "same"
    return "per_metre" if rotation else "lever"


def _sensor_coupled(dof: str, from_dof: str, sensor: str | None = None) -> Builder:
    def build(p: Parameters, v: dict[str, float]) -> Parameters:
        existing = list(p.effects.sensor_coupling) if p.effects else []
        return with_effects(p, sensor_coupling=existing + [SensorCoupling(
            dof=dof, sensor=sensor, from_dof=from_dof, coefficient=v["coefficient"])])
    return build


def sensor_coupling_candidates(params: Parameters, dof: str, moved: Sequence[str],
                               sensor: str | None = None) -> list[Candidate]:
    """``sensor_coupling(q->dof)`` for each DOF ``q`` in ``moved`` the sensor can read
    (:func:`~hamsas_cli.fit.sensor.can_read`; ``moved``: the table DOFs the measurements'
    drives move, a coupling from another reads nothing), once per pair (and ``sensor``:
    ``q->sensor``, None: every sensor of ``dof``); its coefficient
    started at 5 % of its bound either way."""
    effects = params.effects
    have = ({c.from_dof for c in effects.sensor_coupling if _acting((c,), dof, sensor)}
            if effects else set())
    out = []
    for q in moved:
        if not can_read(dof, q) or q in have:
            continue
        kind = _coupling_kind(dof, q)
        bound, unit = SENSOR_COUPLING_BOUNDS[kind], COUPLING_UNITS[kind]
        out.append(Candidate(
            (Effect("sensor_coupling", f"{q}->{sensor or dof}"),),
            (Knob("coefficient", -bound, bound, unit, log=False),),
            _sensor_coupled(dof, q, sensor),
            tuple({"coefficient": s * 0.05 * bound} for s in (-1, 1))))
    return out


def coupled_pair_candidates(params: Parameters, dof: str, moved: Sequence[str],
                            others: Sequence[str], sensor: str | None = None
                            ) -> list[Candidate]:
    """A plant coupling and the sensor coupling it makes visible, as one candidate: the
    table's centre of mass off an axis moves ``q`` under ``dof``'s drive and ``dof``'s
    sensor reads ``q`` (an x sensor off the yaw axis on a table whose centre of mass is:
    neither alone changes the x reading, their product does). Only for ``q`` a DOF of the
    set's other measurements (``others``), whose data tell the plant's share (the yaw
    mode in rz) from the sensor's; its own parameters started at the sign combinations
    of each one's starts (``sensor``: as in :func:`sensor_coupling_candidates`)."""
    effects = params.effects
    if effects is not None and effects.sensor_coupling:
        return []
    out = []
    for axis in _mass_axes(dof):
        partner = next(a if b == dof else b for a, b in MASS_COUPLINGS[axis] if dof in (a, b))
        if partner in moved or partner not in others:
            continue
        mass = _mass_candidate(axis)
        reading = sensor_coupling_candidates(params, dof, (partner,), sensor)[0]
        joint = joint_candidate(mass, reading)
        starts = tuple({f"{mass.effect.kind}.{k}": a[k] for k in a}
                       | {f"{reading.effect.kind}.{k}": b[k] for k in b}
                       for a in mass.starts for b in reading.starts)
        out.append(replace(joint, starts=starts))
    return out
