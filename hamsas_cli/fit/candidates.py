"""The candidate effects a residual may ask for, each with its own parameters and starts.

Each is an extension of the model (:mod:`hamsas_cli.config.effects`) or a flat sensor
gain (profiled out by the solver), named by a typed :class:`~hamsas_cli.fit.effects.Effect`
(docs/fitting.md, "Candidates"). Here the plant's (a body's resonance, the little
pendulum's vertical mode, a support frame, a tilt, a stiffness asymmetry, the table's
centre of mass off its axes) and :func:`candidates`, every one a DOF's residual may ask
for; the readout chain's are in :mod:`~hamsas_cli.fit.readout_candidates`. Starting points
come from the residual's bands (their peak frequencies) and from a few physically typical
values, so that a screening fit finds the right basin.

Pure: parameters in, candidates out.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from hamsas_cli.config.edits import (
    CROSS_COUPLINGS,
    MASS_COUPLINGS,
    cross_coupled,
    mass_offset,
    updated,
    with_effects,
)
from hamsas_cli.config.effects import (
    EffectDamping,
    InternalResonance,
    LittlePendulumVertical,
    SupportMode,
    SupportResonance,
    TiltCoupling,
)
from hamsas_cli.config.parameters import Parameters
from hamsas_cli.dofs import dof_group
from hamsas_cli.fit.candidate import Builder, Candidate, distinct, joint_candidate, within_schema
from hamsas_cli.fit.effects import Effect
from hamsas_cli.fit.knobs import VERTICAL, Knob, Model
from hamsas_cli.fit.readout_candidates import (
    calibration_candidates,
    gain_candidate,
    readout_candidates,
    sensor_coupling_candidates,
    shelf_candidates,
)
from hamsas_cli.fit.residuals import ResidualBand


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


def _support(dof: str, loss: str = "viscous", modes: int = 1) -> Builder:
    def build(p: Parameters, v: dict[str, float]) -> Parameters:
        existing = list(p.effects.support_resonance) if p.effects else []
        second = (SupportMode(frequency_hz=v["second_frequency_hz"], share=v["second_share"])
                  if modes == 2 else None)
        return with_effects(p, support_resonance=existing + [SupportResonance(
            dof=dof, frequency_hz=v["frequency_hz"], quality_factor=v["quality_factor"],
            loss=loss, second_mode=second)])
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


PITCH = (VERTICAL[0], VERTICAL[2])
"""The GAS vertical frequency and Q, knobs of ``tilt_coupling``: the vertical springs make
the table's pitch and roll stiffness ``K``, which sets the tilt's size (below the tilt mode
the sensor reads ``1 - g h M / K`` times the translation, docs/fitting.md) and the tilt
mode itself; a horizontal measurement constrains them only through the tilt."""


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
           + calibration_candidates(params, dof, sensor))
    out += support_candidates(params, input or dof, bands)
    out += shelf_candidates(params, dof, bands, f_min_hz, f_max_hz, sensor)
    if dof in ("x", "y") and (effects is None or effects.tilt_coupling is None):
        out += _tilt_candidates(params)
    out += ([gain_candidate(dof, sensor)]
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


PAIR_STARTS = ((1.12, 1.12, 0.4), (1.0, 1.25, 0.3))
"""Where a frame's two modes start from a residual peak ``p`` (the first mode at ``p``
divided by the first number, the second at ``p`` times the second, its share the third):
two close modes either side of a peak their sum makes, or the peak the first one's and
the second mode above it."""


def support_candidates(params: Parameters, input: str, bands: Sequence[ResidualBand] = ()
                       ) -> list[Candidate]:
    """A resonance of the support frame under the IP feet in ground DOF ``input``
    (docs/fitting.md, "Candidates"), once per ground DOF: a plant effect, acting on
    every measurement driven in ``input``. Three variants of one effect: a frame on a
    dashpot (one power of f more roll-off above ``f0``), one with a structural loss (two
    powers: a pier's or a stand's steel and concrete), and one with a structural loss and
    two modes in ``input`` (a spring off the frame's centre mixes two of its DOFs), their
    one ``Q`` the loss factor both share. Starts: the residual's peaks in
    :data:`SUPPORT_BAND_HZ` and the typical 15 and 40 Hz, Q 20; two modes from each of
    those peaks as :data:`PAIR_STARTS` says (and only where there is one)."""
    effects = params.effects
    if effects and any(e.dof == input for e in effects.support_resonance):
        return []
    low, high = SUPPORT_BAND_HZ
    peaks = sorted({round(b.peak_hz, 6) for b in bands if low <= b.peak_hz <= high})[:4]
    freqs = distinct(peaks + [15.0, 40.0])
    one = (Knob("frequency_hz", 1.0, 300.0, "Hz"), Knob("quality_factor", 1.0, 1e3, "1"))
    two = one + (Knob("second_frequency_hz", 1.0, 300.0, "Hz"),
                 Knob("second_share", 0.01, 0.99, "1"))
    starts = tuple({"frequency_hz": f, "quality_factor": 20.0} for f in freqs)
    out = [Candidate((Effect("support_resonance", input),), one, _support(input), starts),
           Candidate((Effect("support_resonance", input, loss="hysteretic"),), one,
                     _support(input, "hysteretic"), starts)]
    if peaks:  # two modes only where the residual has a peak they may make
        out.append(Candidate(
            (Effect("support_resonance", input, order=2, loss="hysteretic"),), two,
            _support(input, "hysteretic", 2),
            tuple({"frequency_hz": p / low_by, "quality_factor": 20.0,
                   "second_frequency_hz": p * high_by, "second_share": share}
                  for p in distinct(peaks) for low_by, high_by, share in PAIR_STARTS)))
    return out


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
        out.append(joint_candidate(mass, reading))
    return out
