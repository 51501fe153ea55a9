"""The readout chain's candidates: what the table sensor's calibration and electronics may do
to a measurement (a moved sensor resonance, a shelf, a flat gain, a delay, a low-pass, an
uncompensated high-pass, a coupling from another DOF into the sensor), once per sensor
(docs/fitting.md, "Candidates").

Pure: parameters in, candidates out.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import replace
from itertools import combinations

import numpy as np

from hamsas_cli.config.edits import with_effects
from hamsas_cli.config.effects import (
    AntiAlias,
    SensorCalibration,
    SensorCoupling,
    SensorResponse,
    SensorShelf,
    TimeDelay,
    reads,
)
from hamsas_cli.config.parameters import Parameters
from hamsas_cli.dofs import ANGULAR_DOFS, dof_group
from hamsas_cli.fit.candidate import (
    Builder,
    Candidate,
    distinct,
    joint_candidate,
    within_schema,
)
from hamsas_cli.fit.effects import Effect
from hamsas_cli.fit.knobs import Knob
from hamsas_cli.fit.residuals import ResidualBand
from hamsas_cli.fit.sensor import can_read


def _sensor(dof: str, sensor: str | None = None) -> Builder:
    def build(p: Parameters, v: dict[str, float]) -> Parameters:
        existing = list(p.effects.sensor_calibration) if p.effects else []
        return with_effects(p, sensor_calibration=existing + [SensorCalibration(
            dof=dof, sensor=sensor, frequency_hz=v["frequency_hz"],
            quality_factor=v["quality_factor"])])
    return build


def acting(elements: Sequence, dof: str, sensor: str | None) -> bool:
    """Whether one of the readout ``elements`` acts on ``sensor`` of ``dof`` (None: on any
    sensor of ``dof``, a candidate for all of them)."""
    return any(e.dof == dof if sensor is None else reads(e, dof, sensor) for e in elements)


def _shelf(dof: str, order: int, sensor: str | None = None) -> Builder:
    def build(p: Parameters, v: dict[str, float]) -> Parameters:
        existing = list(p.effects.sensor_shelf) if p.effects else []
        return with_effects(p, sensor_shelf=existing + [SensorShelf(
            dof=dof, sensor=sensor, order=order, low_gain=v["low_gain"], corner_hz=v["corner_hz"])])
    return build


def unchanged(p: Parameters, v: dict[str, float]) -> Parameters:
    return p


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
            if effects and acting(getattr(effects, kind), dof, sensor)}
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


def calibration_candidates(params: Parameters, dof: str, sensor: str | None = None
                            ) -> list[Candidate]:
    """A sensor calibration error (its resonance moved), once per DOF (or ``sensor``)."""
    effects = params.effects
    out: list[Candidate] = []
    if not (effects and acting(effects.sensor_calibration, dof, sensor)):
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
    if effects and acting(effects.sensor_shelf, dof, sensor):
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


def gain_candidate(dof: str, sensor: str | None = None) -> Candidate:
    """A flat gain error of the table sensor's calibration (of ``sensor``, None: of every
    sensor of ``dof``; :meth:`~hamsas_cli.fit.problem.Problem.read_by` of its ``where``)."""
    # A flat gain error of the table sensor's calibration (measured = g x true): ln g only
    # shifts ln|H|, profiled out in every fit that has it (lsq.solve). Above the lowest
    # mode |T| scales as its frequency squared, which the baseline has moved to absorb the
    # gain there: the screening frees it.
    return Candidate((Effect("sensor_gain", sensor or dof),), (), unchanged,
                     related=("gas.vertical.frequency_hz" if dof_group(dof) == "vertical"
                              else "ip_frequency_hz",))


def gain_pair_candidates(dof: str, sensors: Sequence[str]) -> list[Candidate]:
    """The flat gains of two of ``dof``'s ``sensors`` as one candidate, for every pair:
    two sensors of a set off in gain (one 4 % high, another 6 % low) each leave the
    model with one gain alone fitted to a compromise of its knobs that misfits the phase
    too (a gain cannot change it); with both gains in one candidate the knobs stay the
    sensors' truth. Profiled like one gain, no own knob; a pair with one clean sensor
    loses to that sensor's gain alone by its extra parameter's BIC."""
    one = {s: gain_candidate(dof, s) for s in sensors}
    return [replace(joint_candidate(one[a], one[b]), related=one[a].related)
            for a, b in combinations(sensors, 2)]


SENSOR_COUPLING_BOUNDS = {"same": 0.3, "lever": 2.0, "per_metre": 2.0}
"""Bounds (+-) of a sensor coupling's coefficient by kind: a same-kind coupling [1] of an
axis turned by under 0.3 rad; a translation sensor's lever arm [m] within 2 m of the axis
(the table is 2 m across); a rotation sensor reading translation [rad/m]: its translation
pair's mismatch over their base, under 2 rad/m."""


COUPLING_UNITS = {"same": "1", "lever": "m", "per_metre": "rad/m"}
"""The unit of a sensor coupling's coefficient by kind (the reading's per the other DOF's)."""


def coupling_kind(dof: str, from_dof: str) -> str:
    rotation, from_rotation = dof in ANGULAR_DOFS, from_dof in ANGULAR_DOFS
    if rotation == from_rotation:
        return "same"
    return "per_metre" if rotation else "lever"


def sensor_coupled(dof: str, from_dof: str, sensor: str | None = None) -> Builder:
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
    have = ({c.from_dof for c in effects.sensor_coupling if acting((c,), dof, sensor)}
            if effects else set())
    out = []
    for q in moved:
        if not can_read(dof, q) or q in have:
            continue
        kind = coupling_kind(dof, q)
        bound, unit = SENSOR_COUPLING_BOUNDS[kind], COUPLING_UNITS[kind]
        out.append(Candidate(
            (Effect("sensor_coupling", f"{q}->{sensor or dof}"),),
            (Knob("coefficient", -bound, bound, unit, log=False),),
            sensor_coupled(dof, q, sensor),
            tuple({"coefficient": s * 0.05 * bound} for s in (-1, 1))))
    return out
