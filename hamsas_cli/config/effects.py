"""Schema of the optional ``effects:`` section of a parameter file (model extensions).

Each entry switches on one physical element the T060037 model leaves out
(docs/fitting.md, "Candidate effects"); ``hamsas fit`` writes them into ``fitted.yaml``.
Two candidates need no section because the model already has the knob:
``hysteretic_damping`` sets an element's ``damping.type`` and ``cross_coupling`` sets
``gas.stiffness_scale``. Absent (the default), the model is the 12-DOF one.

Kept apart from :mod:`hamsas_cli.config.parameters` (which imports it): it depends on
:mod:`hamsas_cli.config.types` only.
"""

from __future__ import annotations

from typing import Annotated, Literal, get_args

from pydantic import AfterValidator, Field, model_validator

from hamsas_cli.config.types import (
    DampingType,
    Dof,
    Frequency,
    MomentOfInertia,
    QualityFactor,
    Range,
    SensorName,
    Strict,
)

ANGULAR_STIFFNESS = Range(0.0, 1e9, "N m/rad", "0 (ideal hinges) up to a flexure a "
                          "thousand times stiffer than the IP legs' whole load could bend")
"""A flex joint's angular stiffness [N m/rad]."""

HEIGHT = Range(-1.0, 1.0, "m", "the GAS springs act within a metre of the table's centre "
               "of mass: the table is 0.2 m thick, the filters sit below it")
"""Height of the horizontal springs' line of action below the table's centre of mass [m]."""

COUPLING = Range(-10.0, 10.0, "m, rad/m or 1", "a sensor reading another DOF: a lever "
                 "arm within the table's few metres (m), a rotation sensor's pair of "
                 "translation sensors mismatched by under 10 % per metre of base (rad/m), "
                 "a misalignment under 10 rad (1, same kind)")
"""A sensor's coefficient of another DOF's motion [m/rad, rad/m or 1]."""

DELAY = Range(0.0, 1.0, "s", "a readout latency from none to a second: a digital chain "
              "sampling at 16 kHz or more adds microseconds to milliseconds")
"""Readout delay [s]."""

LOW_GAIN = Range(0.2, 5.0, "", "a calibration's low-frequency compensation short or over by "
                 "up to a factor 5, 14 dB; beyond it the channel, its unit or the sensor's "
                 "sensitivity is wrong, not the compensation")
"""Low-frequency level of a ``sensor_shelf``, measured/true as f -> 0 (dimensionless)."""


class EffectDamping(Strict):
    """Loss of an added element: the quality factor of its own resonance."""

    type: DampingType = "hysteretic"
    quality_factor: QualityFactor


class BoxInertia(Strict):
    """Spring-box roll and pitch inertia [kg m^2] (not in the note's table)."""

    xx: MomentOfInertia
    yy: MomentOfInertia


class LittlePendulumVertical(Strict):
    """Axial compliance of the little-pendulum wires (and legs) in series.

    Gives the spring box its own z, roll and pitch. ``frequency_hz`` is that of the
    spring box alone bouncing on the four axial springs with the table held,
    ``k = (2 pi f)^2 m_box / 4`` per wire; ``wire_bending_stiffness_n_m_rad`` adds each
    wire's angular stiffness to the box's roll and pitch. The box's roll/pitch inertia is not in the
    note; the default is a uniform 1.2 m x 1.0 m plate of 250 kg.
    """

    frequency_hz: Frequency
    damping: EffectDamping
    spring_box_inertia_kg_m2: BoxInertia = BoxInertia(xx=20.8, yy=30.0)
    # Angular stiffness of each pendulum's flex joints against the box tilting relative
    # to the leg top (whose roll/pitch is the ground's) [N m/rad]; 0: ideal hinges.
    wire_bending_stiffness_n_m_rad: Annotated[float, AfterValidator(ANGULAR_STIFFNESS)] = 0.0


class InternalResonance(Strict):
    """An internal mode of a body: a modal mass on a spring, moving along ``dof``.

    A fraction ``modal_mass_fraction`` of the body's mass (or inertia, for a
    rotation) is moved from the rigid body onto the mode (the leg tops' tiny
    effective mass cannot give it up, so for ``ip_leg`` it is added to the leg
    tops instead, as a fraction of the four legs' mass).
    """

    body: Literal["table", "spring_box", "ip_leg"]
    dof: Dof
    frequency_hz: Frequency
    quality_factor: QualityFactor
    modal_mass_fraction: Annotated[float, Field(gt=0, le=0.5)]


class SensorCalibration(Strict):
    """The table sensor's true response differs from the nominal one it was calibrated
    with: an inertial sensor of natural frequency ``frequency_hz`` and quality factor
    ``quality_factor`` read as one of ``nominal_*``. The measured transmissibility is
    multiplied by ``H_true / H_nominal``, which tends to ``(f_nominal / f_true)^2`` below the
    corner (a low-frequency gain error) and to 1 above it."""

    dof: Dof
    sensor: SensorName | None = None  # the one sensor of dof it acts on (None: all), reads()
    frequency_hz: Frequency
    quality_factor: QualityFactor
    nominal_frequency_hz: Frequency = 0.2
    nominal_quality_factor: QualityFactor = 0.7071


class TiltCoupling(Strict):
    """The GAS filters' horizontal springs (and wands) act ``height_m`` below the table's
    centre of mass instead of in its plane (docs/model.md sec. 6, approximation 3):
    horizontal ground motion then pitches/rolls the table, which the horizontal
    inertial sensor reads as ``g / omega^2`` times the tilt."""

    height_m: Annotated[float, AfterValidator(HEIGHT)]


class TimeDelay(Strict):
    """A pure delay in the readout chain of ``dof`` (ADC, digital filters, a sample of
    latency): the measurement is multiplied by ``exp(-i omega delay_s)``, a phase lag
    growing in proportion to frequency with no change of magnitude."""

    dof: Dof
    sensor: SensorName | None = None  # the one sensor of dof it acts on (None: all), reads()
    delay_s: Annotated[float, AfterValidator(DELAY)]


class AntiAlias(Strict):
    """An anti-alias low-pass on the table sensor's channel (not on the ground's): an
    analog Butterworth of ``order`` poles at ``corner_hz``, ``|H|^2 = 1 / (1 + (f/f_c)^2n)``,
    phase lag from the poles ``f_c exp(i pi (2k + n - 1) / 2n)``."""

    dof: Dof
    sensor: SensorName | None = None  # the one sensor of dof it acts on (None: all), reads()
    order: Annotated[int, Field(ge=1, le=8)]
    corner_hz: Frequency


class SensorResponse(Strict):
    """The table sensor's low-frequency response is not the flat one assumed: a
    Butterworth high-pass of ``order`` poles at ``corner_hz`` (a seismometer's or
    geophone's corner, an AC coupling), of which the calibration took out
    ``compensated_order`` poles at ``compensated_corner_hz`` (default: ``corner_hz``) (0:
    none; 2 with ``order`` 3: a 3-pole sensor read as a 2-pole one). The measurement is
    multiplied by ``HP_order(corner) / HP_compensated(compensated corner)``.
    Generalises :class:`SensorCalibration`, which is a second-order mis-calibration only."""

    dof: Dof
    sensor: SensorName | None = None  # the one sensor of dof it acts on (None: all), reads()
    order: Annotated[int, Field(ge=1, le=8)]
    corner_hz: Frequency
    compensated_order: Annotated[int, Field(ge=0, le=7)] = 0
    compensated_corner_hz: Frequency | None = None

    @model_validator(mode="after")
    def _fewer_compensated(self) -> SensorResponse:
        if self.compensated_order >= self.order:
            raise ValueError(f"compensated_order {self.compensated_order}: expected fewer "
                             f"than the order, {self.order}")
        return self


class SupportMode(Strict):
    """A support frame's second mode seen in its ground DOF (docs/model.md, "Support
    frame"): its frequency as loaded [Hz] and its ``share`` of the feet's motion, the
    modal participation ``w`` (0 < w < 1; the first mode has ``1 - w``)."""

    frequency_hz: Frequency
    share: Annotated[float, Field(gt=0, lt=1)]


class SupportResonance(Strict):
    """The IP feet stand on a support frame that is a mass on a spring to the floor in
    ground DOF ``dof``, where the ground sensor sits (docs/model.md, "Support frame"):
    the feet move ``S(f) = 1 + r^2 / (1 - r^2 + i d)`` times the floor, ``r = f / f0``,
    ``f0 = frequency_hz`` (the frame's resonance as loaded by the isolator), ``d = r / Q``
    for a dashpot (``loss: viscous``: ``S = (1 + i f/(f0 Q)) / (1 - (f/f0)^2 + i f/(f0 Q))``)
    or ``1 / Q`` for a structural loss (``loss: hysteretic``). With ``second_mode`` the
    frame has two modes in ``dof`` (a spring acting off the frame's centre mixes two of
    its DOFs): ``S = 1 + (1 - w) r1^2 / D1 + w r2^2 / D2``, one ``Q`` for both. Every
    response driven in ``dof`` is multiplied by ``S``; the frame is no coordinate of the
    model."""

    dof: Dof
    frequency_hz: Frequency
    quality_factor: QualityFactor
    loss: Literal["viscous", "hysteretic"] = "viscous"
    second_mode: SupportMode | None = None


class SensorCoupling(Strict):
    """The table sensor of ``dof`` also reads the table's motion in ``from_dof``: it reads
    ``q_dof + coefficient q_from_dof`` (docs/fitting.md, "Sensor coupling"). The unit of
    ``coefficient`` is the reading's per the other DOF's: a lever arm [m] for a translation
    sensor reading a rotation (an x sensor at ``y = l`` off the yaw axis reads
    ``x - l rz``: ``coefficient = -l``; a y sensor at ``x = l`` reads ``y + l rz``); [rad/m]
    for a rotation sensor reading a translation; [1] for the same kind (an x sensor whose
    axis is turned by a small angle ``a`` towards y reads ``x + a y``)."""

    dof: Dof
    sensor: SensorName | None = None  # the one sensor of dof it acts on (None: all), reads()
    from_dof: Dof
    coefficient: Annotated[float, AfterValidator(COUPLING)]

    @model_validator(mode="after")
    def _another_dof(self) -> SensorCoupling:
        if self.from_dof == self.dof:
            raise ValueError(f"from_dof {self.from_dof}: expected another DOF than dof (a "
                             "sensor reading its own DOF more or less is a gain: sensor_gain)")
        return self


class SensorShelf(Strict):
    """A calibration error of shelf form on the table sensor of ``dof``: the chain's
    low-frequency compensation is short (or over) by a constant factor below a corner, so
    the measurement, over the truth, tends to ``low_gain`` as f -> 0 and to 1 far above
    ``corner_hz``. ``order`` identical first-order shelves, each
    ``(g^(1/n) + i f/f_c) / (1 + i f/f_c)`` (e^{+i omega t}): a deficit (g < 1) leads in
    phase, an excess lags (docs/fitting.md, "Shelf")."""

    dof: Dof
    sensor: SensorName | None = None  # the one sensor of dof it acts on (None: all), reads()
    order: Annotated[int, Field(ge=1, le=2)]
    low_gain: Annotated[float, Field(gt=0), AfterValidator(LOW_GAIN)]
    corner_hz: Frequency


Readout = (SensorCalibration | TimeDelay | AntiAlias | SensorResponse | SensorCoupling
           | SensorShelf)
"""A readout element (:data:`READOUT`)."""

READOUT = ("sensor_calibration", "time_delay", "anti_alias", "sensor_response",
           "sensor_coupling", "sensor_shelf")
"""The ``effects:`` lists of readout elements: each acts on the readings of one DOF's
sensors, all of them or the one its ``sensor`` names (:func:`reads`)."""


def default_sensor(dof: str) -> str:
    """The name of the sensor that read a measurement of ``dof`` no entry names another
    for (``table.x``): every such measurement of a DOF is read by one sensor."""
    return f"table.{dof}"


def reads(element: Readout, dof: str, sensor: str | None = None) -> bool:
    """Whether readout ``element`` acts on a reading of ``dof`` by ``sensor`` (None: the
    DOF's :func:`default_sensor`): its DOF is ``dof`` and it names no sensor or this one."""
    return element.dof == dof and element.sensor in (None, sensor or default_sensor(dof))


class Effects(Strict):
    """Model extensions switched on in a configuration (all off by default)."""

    little_pendulum_vertical: LittlePendulumVertical | None = None
    internal_resonance: list[InternalResonance] = []
    sensor_calibration: list[SensorCalibration] = []
    tilt_coupling: TiltCoupling | None = None
    time_delay: list[TimeDelay] = []
    anti_alias: list[AntiAlias] = []
    sensor_response: list[SensorResponse] = []
    sensor_shelf: list[SensorShelf] = []
    support_resonance: list[SupportResonance] = []
    sensor_coupling: list[SensorCoupling] = []

    @model_validator(mode="after")
    def _one_support_per_dof(self) -> Effects:
        dofs = [s.dof for s in self.support_resonance]
        repeated = sorted({d for d in dofs if dofs.count(d) > 1})
        if repeated:
            raise ValueError(f"support_resonance: one per ground DOF; got {len(dofs)} "
                             f"entries with {', '.join(repeated)} repeated")
        return self


EffectName = Literal[
    "hysteretic_damping", "little_pendulum_vertical", "internal_resonance",
    "sensor_calibration", "tilt_coupling", "cross_coupling", "time_delay", "anti_alias",
    "sensor_response", "support_resonance", "sensor_shelf",
]


EFFECTS: tuple[str, ...] = get_args(EffectName)
"""Identifiers of the effects ``hamsas synth`` can add (``hysteretic_damping`` is a change
of the declared damping form, which ``hamsas fit`` treats as a model-form hypothesis)."""
