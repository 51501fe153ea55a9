"""The validated number types and the strict base model of every hamsas input file.

One home for what "strict" means (unknown keys refused, no type coercion, frozen) and for
the finite / positive / quality-factor checks, shared by the parameter file, its
``effects:`` section and the tolerance file.
"""

from __future__ import annotations

import math
from typing import Annotated, Literal

from pydantic import AfterValidator, BaseModel, ConfigDict, Field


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


Positive = Annotated[float, Field(gt=0), AfterValidator(finite)]
NonNegative = Annotated[float, Field(ge=0), AfterValidator(finite)]
Finite = Annotated[float, AfterValidator(finite)]
QualityFactor = Annotated[float, AfterValidator(not_nan), Field(gt=0)]
DampingType = Literal["viscous", "hysteretic", "mixed"]
Fraction = Annotated[float, Field(ge=0, le=1), AfterValidator(finite)]
Dof = Literal["x", "y", "z", "rx", "ry", "rz"]


class Strict(BaseModel):
    """Base of every input schema: unknown keys refused, no coercion, immutable."""

    model_config = ConfigDict(extra="forbid", strict=True, frozen=True)
