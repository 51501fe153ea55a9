"""The validated number types and the strict base model of every hamsas input file.

One home for what "strict" means (unknown keys refused, no type coercion, frozen), for
the finite / positive / quality-factor checks, shared by the parameter file, its
``effects:`` section and the tolerance file, and for the physical ranges of the
parameter file's quantities (:class:`Range`, docs/reliability.md).

Why ranges: a positive, finite number is not yet a value the model can use.
``gas.vertical.frequency_hz: 5e-324`` passes ``> 0`` and then divides by zero in the wand
design; ``optical_table.mass_kg: 1e100`` makes the mass matrix numerically indefinite and
the eigen-solve fails. Each range below is wide enough for any suspension a lumped model
describes (six or more decades around HAM-SAS's values) and narrow enough that every
product and ratio the model forms stays a normal float.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Annotated, Literal, get_args, get_origin

import annotated_types
from pydantic import AfterValidator, BaseModel, ConfigDict, Field

from hamsas_cli.errors import ConfigError


def finite(v: float) -> float:
    """Validator: refuse inf and NaN."""
    if not math.isfinite(v):
        raise ValueError("expected a finite number")
    return v


def not_nan(v: float) -> float:
    """Validator: refuse NaN (inf allowed: a lossless ``quality_factor: .inf``)."""
    if math.isnan(v):
        raise ValueError("expected a number, not NaN")
    return v


@dataclass(frozen=True)
class Range:
    """A physical range ``[low, high]`` of a quantity, its unit and the reason for it.

    Used as a pydantic ``AfterValidator`` (it is callable); the error wording
    (:mod:`hamsas_cli.config.parameters`) finds it in a field's metadata to say what was
    expected, also when the input was not a number at all.
    """

    low: float
    high: float
    unit: str
    reason: str
    hint: Callable[[float], str] | None = None  # words a likely slip (appended)

    @property
    def expected(self) -> str:
        """``expected a number [Hz] from 0.0001 to 10000``."""
        unit = f" [{self.unit}]" if self.unit else ""
        return f"expected a number{unit} from {self.low:g} to {self.high:g}"

    def __call__(self, v: float) -> float:
        if math.isnan(v) or (math.isinf(v) and not math.isinf(self.high)):
            raise ValueError(f"{self.expected} (a finite number)")
        if not self.low <= v <= self.high:
            raise ValueError(f"{self.expected} ({self.reason}){self.hint(v) if self.hint else ''}")
        return v

    def check(self, where: str, v: float) -> float:
        """``v`` if it lies in the range, else a one-line ConfigError naming ``where``
        (a command-line option or a sweep axis), the value and the range with its reason:
        ``--ip-freq = 1e+300: expected a number [Hz] from 0.0001 to 10000 (...)``."""
        try:
            return self(float(v))
        except (ValueError, TypeError) as exc:
            raise ConfigError(f"{where} = {_shown(v)}: {exc}") from None


def _shown(v: object) -> str:
    """A value as an error line shows it: ``1e+10``, ``0.03``; ``repr`` where ``:g``
    would round it."""
    try:
        short = f"{float(v):g}"  # type: ignore[arg-type]
        return short if float(short) == float(v) else repr(v)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        return repr(v)


# The ranges. Reasons are the ones the error line gives.
FREQUENCY = Range(1e-4, 1e4, "Hz", "below 0.1 mHz a stage's stiffness (2 pi f)^2 m vanishes "
                  "and the wand and IP designs divide by it; above 10 kHz lies no resonance "
                  "of a suspension")
"""Resonances, notches, filter corners and frequency grids [Hz]."""


def _millihertz_slip(v: float) -> str:
    """``; did you mean 0.030 (30 mHz)?`` for an IP frequency that reads as mHz typed as Hz."""
    if not 5.0 <= v <= 1e3:  # 5-1000 mHz: what an IP frequency in mHz looks like
        return ""
    hz = v / 1e3
    shown = f"{hz:.3f}" if math.isclose(float(f"{hz:.3f}"), hz, rel_tol=1e-12) else f"{hz:g}"
    return f"; did you mean {shown} ({v:g} mHz)?"


IP_FREQUENCY = Range(1e-4, 1.0, "Hz", "an inverted pendulum is tuned by its load to tens "
                     "of mHz, 30 mHz in T060037; tuned above 1 Hz it would no longer isolate "
                     "the 0.1-0.3 Hz microseism", hint=_millihertz_slip)
"""The IP tuning [Hz]: ``ip_variants.*.frequency_hz``, ``--ip-freq``, ``ip.frequency_hz``."""

MASS = Range(1e-6, 1e6, "kg", "a milligram to a thousand tonnes: all masses share one mass "
             "matrix, and a wider spread makes it numerically singular")
"""Rigid-body and leg masses [kg] (counterweights: the same upper bound, 0 allowed)."""

LENGTH = Range(1e-6, 1e3, "m", "a micrometre to a kilometre: lengths are squared and "
               "divided by (tensions W/l, anti-springs W L/L^2, lever arms)")
"""Spacings, leg and pendulum lengths, lever arms [m]."""

OFFSET = Range(-1e3, 1e3, "m", "a displacement of an attachment point or centre of mass "
               "within the kilometre the lengths allow")
"""Position offsets and the counterweight position [m] (either sign)."""

INERTIA = Range(1e-12, 1e12, "kg m^2", "a body of 1e-6 to 1e6 kg and 1 mm to 1 km in size: "
                "the inertias sit in the mass matrix with the masses")
"""Principal moments of inertia [kg m^2]."""

GRAVITY = Range(1e-3, 1e3, "m/s^2", "the load W = m g sets the pendulum tensions and IP "
                "anti-springs; from a small asteroid to 100 g")
"""The gravitational acceleration [m/s^2]."""

SCALE = Range(1e-3, 1e3, "", "a multiplier of a designed stiffness (1 = nominal); beyond a "
              "factor 1000 the design it scales no longer describes the part")
"""Stiffness multipliers (dimensionless)."""

QUALITY = Range(1e-3, math.inf, "", "below 1e-3 the loss k/Q or the dashpot k/(Q omega) "
                "outgrows the stiffness it damps a thousandfold; .inf is lossless")
"""Quality factors (inf allowed)."""

DAMPING_RATIO = Range(1e-4, 1e4, "", "a sensor's damping ratio zeta from a ringing "
                      "1e-4 to an overdamped 1e4")
"""Damping ratios (dimensionless)."""

ASD = Range(1e-30, 1.0, "m/sqrt(Hz)", "a displacement noise from far below any sensor to "
            "1 m/sqrt(Hz); it is interpolated in log-log")
"""Sensor noise at 1 Hz [m/sqrt(Hz)]."""

SLOPE = Range(-10.0, 10.0, "", "a power law f^slope over the 1e-4 to 1e4 Hz band stays "
              "within the float range for |slope| <= 10")
"""Power-law slopes of sensor noises."""

GAIN = Range(1e-6, 1e9, "N s/m", "a velocity gain from a negligible dashpot to one that "
             "would hold a thousand tonnes at 1 mHz")
"""Feedback velocity gains [N s/m]."""

TILT_SCALE = Range(0.0, 1e6, "", "a multiplier of the Rayleigh-wave tilt model (1 = the model)")
"""Tilt scale (dimensionless, 0 allowed)."""


Positive = Annotated[float, Field(gt=0), AfterValidator(finite)]
NonNegative = Annotated[float, Field(ge=0), AfterValidator(finite)]
Finite = Annotated[float, AfterValidator(finite)]
QualityFactor = Annotated[float, AfterValidator(not_nan), Field(gt=0), AfterValidator(QUALITY)]
DampingType = Literal["viscous", "hysteretic", "mixed"]
Fraction = Annotated[float, Field(ge=0, le=1), AfterValidator(finite)]
Dof = Literal["x", "y", "z", "rx", "ry", "rz"]
SENSOR_NAME_PATTERN = r"^[A-Za-z0-9_.:-]+$"
"""A table sensor's name (a set entry's ``sensor:``, a readout effect's): letters, digits and
``_-:.``, as a DTT channel is spelt (``H1:ISI-HAM2_BLND_X_IN1``, ``x_s2``)."""
SensorName = Annotated[str, Field(pattern=SENSOR_NAME_PATTERN, max_length=128)]

# Ranged quantities of the parameter file. ``> 0`` (or ``>= 0``) is checked first, so a
# sign error keeps pydantic's plain "input should be greater than 0".
Frequency = Annotated[float, Field(gt=0), AfterValidator(FREQUENCY)]
IPFrequency = Annotated[float, Field(gt=0), AfterValidator(IP_FREQUENCY)]
Mass = Annotated[float, Field(gt=0), AfterValidator(MASS)]
CounterweightMass = Annotated[float, Field(ge=0), AfterValidator(
    Range(0.0, MASS.high, "kg", "0 (none) up to the masses' upper bound, 1e6 kg"))]
Length = Annotated[float, Field(gt=0), AfterValidator(LENGTH)]
Offset = Annotated[float, AfterValidator(OFFSET)]
MomentOfInertia = Annotated[float, Field(gt=0), AfterValidator(INERTIA)]
Gravity = Annotated[float, Field(gt=0), AfterValidator(GRAVITY)]
StiffnessScale = Annotated[float, Field(gt=0), AfterValidator(SCALE)]
DampingRatio = Annotated[float, Field(gt=0), AfterValidator(DAMPING_RATIO)]
NoiseASD = Annotated[float, Field(gt=0), AfterValidator(ASD)]
Slope = Annotated[float, AfterValidator(SLOPE)]
VelocityGain = Annotated[float, Field(gt=0), AfterValidator(GAIN)]
TiltScale = Annotated[float, Field(ge=0), AfterValidator(TILT_SCALE)]


class Strict(BaseModel):
    """Base of every input schema: unknown keys refused, no coercion, immutable."""

    model_config = ConfigDict(extra="forbid", strict=True, frozen=True)


def accepted_range(model: type[BaseModel], name: str) -> tuple[float, float]:
    """The range ``[low, high]`` the number field ``name`` of ``model`` accepts: its
    :class:`Range` and its bounds (``gt``, ``ge``, ``lt``, ``le``; an open bound is given as
    the limit itself), ``(-inf, inf)`` where it has none. The one home of a schema's limits
    for code that proposes values (the fit's candidates)."""
    field = model.model_fields[name]
    meta = list(field.metadata)
    for arg in (field.annotation, *get_args(field.annotation)):  # Annotated, or Optional of it
        if get_origin(arg) is Annotated:
            meta += get_args(arg)[1:]
    low, high = -math.inf, math.inf
    for item in meta:
        limit = getattr(item, "func", item)
        if isinstance(limit, Range):
            low, high = max(low, limit.low), min(high, limit.high)
        elif isinstance(limit, (annotated_types.Gt, annotated_types.Ge)):
            low = max(low, float(getattr(limit, "gt", getattr(limit, "ge", -math.inf))))
        elif isinstance(limit, (annotated_types.Lt, annotated_types.Le)):
            high = min(high, float(getattr(limit, "lt", getattr(limit, "le", math.inf))))
    return low, high
