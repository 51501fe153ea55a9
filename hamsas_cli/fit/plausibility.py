"""Plausibility before confidence: knobs the data drove far from their declared values.

A knob is *far* from its declared value when the data put it beyond a factor of it, per
kind of knob (:data:`PLAUSIBLE_FACTOR`), by more than :data:`FAR_SIGMA` standard
uncertainties (or at a bound beyond that factor). A fit that reaches the noise only so is
not a confident verdict, nor is a model form whose BIC gain rests on such a knob
(docs/fitting.md, "Plausibility"): the knob is then mimicking a missing effect, a wrong
config value or a mistake in the input (a frequency column in rad/s moves every fitted
frequency by 2 pi).

A knob is far only when the data carry it there: one the fit sent beyond its factor whose
move the data do not carry (held at its declared value, the other knobs refitted, the BIC
prefers the model without it), or one at a bound of a model not at the noise (a wall the
misfit pushed it against says nothing about the knob), is *held* at its declared value
(:func:`held_at_declared`) and not called far.

Pure: fitted parameters and models in, small result objects and refitted models out.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from hamsas_cli.errors import ModelError
from hamsas_cli.fit.knobs import Knob, unit_suffix
from hamsas_cli.fit.modelfit import ModelFit, Modes, counted_residuals, fit_model
from hamsas_cli.fit.problem import Problem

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
        unit = unit_suffix(self.unit)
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


@dataclass(frozen=True)
class HeldKnob:
    """A knob the data do not carry beyond its plausible factor: held at its declared value.

    Attributes
    ----------
    name, unit : str
        The knob and its unit.
    declared, fitted : float
        Its declared value (where it is held) and where the free fit had sent it [unit].
    at_bound : bool
        Whether the free fit had it at a bound.
    cost : float
        chi^2 of the fit with it held minus that of the free fit [1].
    price : float
        What one parameter must buy to be carried: ln N (the BIC's price of a parameter)
        times the free fit's reduced chi^2 when above 1 [1].
    """

    name: str
    declared: float
    fitted: float
    unit: str
    at_bound: bool
    cost: float
    price: float

    @property
    def text(self) -> str:
        """``gas.vertical.notch_frequency_hz held at 20 Hz (fitted 500 Hz, at its bound;
        held costs chi^2 0.31 < 7.1)``."""
        unit = unit_suffix(self.unit)
        why = ("at its bound, the model not at the noise" if self.cost > self.price else
               f"held costs chi^2 {self.cost:.2g} < {self.price:.2g}")
        where = ", at its bound" if self.at_bound and self.cost <= self.price else ""
        return (f"{self.name} held at {self.declared:.3g}{unit} (fitted "
                f"{self.fitted:.3g}{unit}{where}; {why})")


def held_at_declared(problem: Problem, fit: ModelFit, knobs: Sequence[Knob],
                     declared: Mapping[str, float], modes_of: Modes
                     ) -> tuple[ModelFit, tuple[Knob, ...], tuple[HeldKnob, ...]]:
    """``fit`` (a model without effects, its ``knobs`` free) with each knob it sent beyond
    its factor (a candidate of :func:`far_knobs`) that the data do not carry held at its
    ``declared`` value, the other knobs refitted from ``fit``'s values.

    A knob is carried when holding it costs more chi^2 than one parameter's BIC price,
    ln N (N the residuals counted), in units of the misfit (times the reduced chi^2 when
    above 1, as :func:`~hamsas_cli.fit.verdict.significant` counts a gain); at a bound of
    a model not at the noise it is held whatever the cost (the misfit pushed it to the
    wall: a missing effect's shadow, not a value). Knobs are tried one at a time, the
    farthest first, each against the fit the previous holds left; a knob whose refit
    fails (an invalid model, a non-finite chi^2) is not held, even at a wall.

    Returns
    -------
    fit : ModelFit
        The fit with the knobs held (``fit`` itself when none is), scored with every knob
        counted: the candidates of the rounds free a held knob again, so their BIC gains
        are counted as against a model with it free.
    knobs : tuple of Knob
        The knobs still free.
    held : tuple of HeldKnob
        The knobs held, in order.
    """
    knobs = tuple(knobs)
    n_knobs = len(knobs)  # a held knob still counts: the rounds free it again
    if fit.effects:
        return fit, knobs, ()
    n = counted_residuals(problem)
    held: list[HeldKnob] = []
    tried: set[str] = set()
    while True:
        by_name = {p.name: p for p in fit.parameters}
        far = [k for k in far_knobs(fit.parameters, declared) if k.name not in tried]
        if not far:
            return fit, knobs, tuple(held)
        k = max(far, key=lambda k: abs(math.log(k.ratio)))
        tried.add(k.name)
        free = tuple(j for j in knobs if j.name != k.name)
        # from the free fit's other values and from the declared point, the better kept:
        # a refit from the declared point never ends worse than it started
        starts = (fit.model.with_knobs({k.name: declared[k.name]}),
                  fit.model.with_knobs({j.name: declared[j.name] for j in knobs}))
        fits = []
        for start in starts:  # (two starts, not frequencies)
            try:
                fits.append(fit_model(problem, start, free, None, (), n_knobs - len(free),
                                      modes_of, robust=False))
            except (ModelError, ValueError, np.linalg.LinAlgError):
                pass
        fits = [m for m in fits if math.isfinite(m.chi2)]  # (a failed refit holds nothing)
        if not fits:
            continue
        fixed = min(fits, key=lambda m: m.chi2)
        price = math.log(max(n, 2.0)) * max(1.0, fit.reduced_chi2)
        cost = fixed.chi2 - fit.chi2
        wall = by_name[k.name].at_bound and not fit.consistent_with_noise
        if cost <= price or wall:
            held.append(HeldKnob(k.name, k.declared, k.fitted, k.unit,
                                 by_name[k.name].at_bound, cost, price))
            fit, knobs = fixed, free
