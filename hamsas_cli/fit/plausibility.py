"""Plausibility before confidence: knobs the data drove far from their declared values.

A knob is *far* from its declared value when the data put it beyond a factor of it, per
kind of knob (:data:`PLAUSIBLE_FACTOR`), by more than :data:`FAR_SIGMA` standard
uncertainties (or at a bound beyond that factor). A fit that reaches the noise only so is
not a confident verdict, nor is a model form whose BIC gain rests on such a knob
(docs/fitting.md, "Plausibility"): the knob is then mimicking a missing effect, a wrong
config value or a mistake in the input (a frequency column in rad/s moves every fitted
frequency by 2 pi).

Pure: fitted parameters in, small result objects out.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass

PLAUSIBLE_FACTOR: dict[str, float] = {
    "frequency": 2.0,
    "length": 2.0,
    "inertia": 4.0,
    "quality_factor": 10.0,
}
"""Largest plausible ratio of a fitted knob to its declared value, by kind. A frequency or
a length is known to better than a factor 2 from the design and the tuning (the declared
family of tests/test_fit_family.py and the blind generator drift them +-50 %); an inertia
sets a frequency as its inverse square root, so its factor is 2 squared; a quality factor
is the least known, a decade. A knob of another kind (a viscous fraction, bounded 0-1)
has no factor."""

FAR_SIGMA = 3.0
"""Standard uncertainties (of the knob's logarithm) by which a knob must lie beyond its
factor: a knob the data leave free (an unconstrained Q) is not called far."""

RAD_PER_S_BAND = 1.6
"""Every far frequency moved up by a geometric mean within this factor of 2 pi names a
frequency column in rad/s as the likely cause."""


def knob_kind(name: str, unit: str) -> str | None:
    """The kind of a knob (a key of :data:`PLAUSIBLE_FACTOR`) from its name and unit."""
    if name.endswith("quality_factor"):
        return "quality_factor"
    return {"Hz": "frequency", "m": "length", "kg m^2": "inertia"}.get(unit)


@dataclass(frozen=True)
class FarKnob:
    """A knob the data drove beyond its plausible factor of the declared value.

    Attributes
    ----------
    name : str
        The knob (a dotted config key, or ``ip_frequency_hz``).
    declared, fitted, uncertainty : float
        Its declared and fitted values and the fitted one's standard uncertainty [unit].
    unit : str
        Its unit.
    factor : float
        The plausible factor of its kind (:data:`PLAUSIBLE_FACTOR`).
    """

    name: str
    declared: float
    fitted: float
    uncertainty: float
    unit: str
    factor: float

    @property
    def ratio(self) -> float:
        """Fitted over declared [1]."""
        return self.fitted / self.declared

    @property
    def text(self) -> str:
        """``little_pendulum.length_m 0.03 -> 0.0044 m (0.15x declared)``."""
        unit = "" if self.unit in ("", "1") else f" {self.unit}"  # (a quality factor: none)
        return (f"{self.name} {self.declared:.3g} -> {self.fitted:.3g}{unit} "
                f"({self.ratio:.2g}x declared)")


def far_knobs(parameters: Iterable, declared: Mapping[str, float]) -> tuple[FarKnob, ...]:
    """The knobs among ``parameters`` (fitted parameters with ``name``, ``value``,
    ``uncertainty``, ``unit``, ``at_bound``) that lie far from their ``declared`` values.

    A parameter that is not a declared knob (an effect's own) is not judged."""
    out = []
    for p in parameters:
        kind = knob_kind(p.name, p.unit)
        d = declared.get(p.name)
        if kind is None or d is None or not (d > 0 and p.value > 0):
            continue
        factor = PLAUSIBLE_FACTOR[kind]
        beyond = abs(math.log(p.value / d)) - math.log(factor)
        sigma_log = p.uncertainty / p.value
        if beyond > 0 and (p.at_bound or (math.isfinite(sigma_log)
                                          and beyond > FAR_SIGMA * sigma_log)):
            out.append(FarKnob(p.name, d, p.value, p.uncertainty, p.unit, factor))
    return tuple(out)


def newly_far(fit_knobs: Iterable[FarKnob], reference: Iterable[FarKnob]) -> tuple[FarKnob, ...]:
    """The far knobs of a fit that are not far in the reference fit."""
    known = {k.name for k in reference}
    return tuple(k for k in fit_knobs if k.name not in known)


def likely_cause(knobs: Iterable[FarKnob]) -> str:
    """What the far knobs together suggest, or "": every far frequency moved up by about
    2 pi (a frequency column in rad/s, :data:`RAD_PER_S_BAND`)."""
    ratios = [k.ratio for k in knobs if knob_kind(k.name, k.unit) == "frequency"]
    if not ratios or min(ratios) < 1:
        return ""
    mean = math.exp(sum(map(math.log, ratios)) / len(ratios))
    if abs(math.log(mean / (2 * math.pi))) < math.log(RAD_PER_S_BAND):
        return (f"the far frequencies sit {mean:.2g}x declared (2 pi = 6.28): a frequency "
                "column in rad/s? expected Hz")
    return ""


def plausibility_warning(knobs: Iterable[FarKnob]) -> str:
    """One line naming the far knobs (declared -> fitted) and their likely cause, or ""."""
    knobs = tuple(knobs)
    if not knobs:
        return ""
    cause = likely_cause(knobs)
    return ("implausible: " + ", ".join(k.text for k in knobs)
            + (f"; {cause}" if cause else ""))
