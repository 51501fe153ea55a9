"""A joint fit judged measurement by measurement, and its verdict for the set.

:func:`~hamsas_cli.fit.joint.fit_measurements` fits one set of knobs to every measurement
of a set at once. Here each measurement is scored alone against that one model
(:func:`~hamsas_cli.fit.modelfit.score` on its own points: its errors, its residual bands,
whether it is at its noise), counting as its parameters the knobs of its own DOF. Each
measurement is also fitted alone (:func:`single_fits`: the same knob-only refit on a set of
one), and where two of those single fits put a knob they share further apart than
:data:`DISAGREEMENT_SIGMA` combined standard uncertainties (:func:`disagreements`), that is
evidence of an effect missing from the model. The set's verdict (:func:`set_verdict`) is
``effect_found`` when the joint fit claimed effects and the model with them is at the noise
of every measurement, ``no_missing_effect`` when the declared model is and no single fits
disagree, else ``unexplained_residual`` (docs/fitting.md, "Measurement sets").

Pure: a joint fit in, scores out.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import partial

import numpy as np

from hamsas_cli.config.edits import updated
from hamsas_cli.fit.forms import problem_forms
from hamsas_cli.fit.joint import JointFit, fit_measurements, part_fits
from hamsas_cli.fit.knobs import Model, unit_suffix
from hamsas_cli.fit.measurement import MeasurementSet
from hamsas_cli.fit.modelfit import ModelFit
from hamsas_cli.fit.parallel import parallel
from hamsas_cli.fit.plausibility import FarKnob
from hamsas_cli.fit.report import reason_text

DISAGREEMENT_SIGMA = 3.0
"""Single fits disagree on a knob when ``|a - b| > 3 sqrt(s_a^2 + s_b^2)``: two Gaussian
estimates of one value lie that far apart 0.27 % of the time."""


@dataclass(frozen=True)
class Disagreement:
    """A knob that single fits of a set's measurements put apart beyond their uncertainties.

    Attributes
    ----------
    knob : str
        The knob (a dotted config key, or ``ip_frequency_hz``).
    unit : str
        Its unit.
    values : tuple of (str, float, float)
        Every single fit that has the knob: the file, the value and its standard uncertainty
        (in ``unit``), in set order.
    separation : float
        The largest ``|a - b| / sqrt(s_a^2 + s_b^2)`` over the pairs of ``values``.
    """

    knob: str
    unit: str
    values: tuple[tuple[str, float, float], ...]
    separation: float

    @property
    def description(self) -> str:
        """One line: the knob and each file's value ± σ."""
        unit = unit_suffix(self.unit)
        each = ", ".join(f"{file} {v:.6g} ± {s:.2g}{unit}" for file, v, s in self.values)
        return f"{self.knob}: {each} (single fits {self.separation:.3g} σ apart)"


def single_fits(model: Model, measurements: MeasurementSet, *, averages: int = 10
                ) -> tuple[JointFit, ...]:
    """Each entry fitted alone: the joint fit's knob-only refit on a set of one (``model``'s
    forms kept, no candidate), in set order; independent, so fitted two at a time
    (:func:`~hamsas_cli.fit.parallel.parallel`)."""
    return tuple(parallel([partial(fit_measurements, model,
                                   MeasurementSet((e,), e.file, e.file), averages=averages,
                                   forms=False) for e in measurements.entries]))


def formed_declared(joint: JointFit, declared: Model) -> Model:
    """The ``declared`` model in the forms the joint model ends in (decided again after its
    effects, so perhaps not its refitted baseline's), with neither effects nor moved knobs:
    where the single fits start, so that they disagree on knobs, not on forms (nor on a
    knob of a form the set did not choose, as a mixed damping's fraction)."""
    final = {d: v for d, v, _ in problem_forms(joint.fit.model.params, joint.problem)}
    edits: dict = {}
    for dimension, value, options in problem_forms(declared.params, joint.problem):
        if final.get(dimension, value) != value:
            edits.update(dict(options)[final[dimension]])
    return declared.with_params(updated(declared.params, edits))


def disagreements(measurements: MeasurementSet, singles: tuple[JointFit, ...]
                  ) -> tuple[Disagreement, ...]:
    """The knobs shared by two or more single fits on which some two of them disagree
    (:data:`DISAGREEMENT_SIGMA`), in the order of the first fit that has them. A fit whose
    knob has no finite uncertainty (unconstrained by its file) takes no part."""
    found: dict[str, list[tuple[str, float, float]]] = {}
    units: dict[str, str] = {}
    for e, single in zip(measurements.entries, singles, strict=True):
        for p in single.fit.parameters:
            if not (np.isfinite(p.value) and np.isfinite(p.uncertainty) and p.uncertainty > 0):
                continue
            found.setdefault(p.name, []).append((e.file, p.value, p.uncertainty))
            units[p.name] = p.unit
    out = []
    for knob, values in found.items():
        if len(values) < 2:
            continue
        v, s = np.array([x[1] for x in values]), np.array([x[2] for x in values])
        separation = float((np.abs(v[:, None] - v[None, :])
                            / np.hypot(s[:, None], s[None, :])).max())
        if separation > DISAGREEMENT_SIGMA:
            out.append(Disagreement(knob, units[knob], tuple(values), separation))
    return tuple(out)


def entry_fits(joint: JointFit, declared: Model | None = None) -> tuple[ModelFit, ...]:
    """The joint model (or the ``declared`` one as given: no refit, no parameter) scored
    on each measurement's points alone, in set order (:func:`~hamsas_cli.fit.joint.
    part_fits`)."""
    if declared is None:
        return part_fits(joint.problem, joint.fit.model, joint.fit)
    return part_fits(joint.problem, declared)


def entry_verdict(refitted: ModelFit, final: ModelFit, implausible: bool,
                  ambiguous: bool = False) -> str:
    """One measurement's own verdict in a set (fit.json's ``measurements[k].verdict``), in
    the set's words: ``unexplained_residual`` when the one model is not at this
    measurement's noise, or reaches it only with knobs far from their declared values
    (``implausible``); ``no_missing_effect`` when the declared model, refitted (forms
    chosen, no effect), already is; ``unexplained_residual`` when the set's claim has a
    rival that explains the set alike (``ambiguous``); else ``effect_found`` (the claimed
    effects bring it there)."""
    if implausible or not final.consistent_with_noise:
        return "unexplained_residual"
    if refitted.consistent_with_noise:
        return "no_missing_effect"
    return "unexplained_residual" if ambiguous else "effect_found"


def shown_ambiguous(joint: JointFit, far: tuple[FarKnob, ...]) -> tuple[str, ...]:
    """The set's ambiguous effects as :func:`set_verdict` reads them: none when a knob of
    the joint model is far from its declared value (that verdict comes first)."""
    return () if far else joint.ambiguous


def set_verdict(joint: JointFit, measurements: MeasurementSet, fits: tuple[ModelFit, ...],
                apart: tuple[Disagreement, ...] = (), far: tuple[FarKnob, ...] = ()
                ) -> tuple[str, str]:
    """The set's verdict and the reason in words.

    ``fits``: the joint model scored on each measurement (:func:`entry_fits`); ``apart``:
    the single fits' :func:`disagreements`; ``far``: the joint model's knobs far from their
    declared values (:func:`~hamsas_cli.fit.plausibility.far_knobs`), which make it
    ``unexplained_residual`` whatever else. ``effect_found`` when effects were claimed and
    the joint model with them is at the noise of every measurement (so it explains the
    disagreements too) and no element of another kind brings every measurement to its
    noise alike (``joint.ambiguous``: then the claim would be a guess, and the reason
    names them all); ``no_missing_effect`` when the declared model is, and no single
    fits disagree; else ``unexplained_residual``.
    """
    off = [e.file for e, fit in zip(measurements.entries, fits, strict=True)
           if not fit.consistent_with_noise]
    n, labels = len(measurements), ", ".join(joint.fit.effect_labels)
    knobs = ", ".join(f"{d.knob} ({d.separation:.3g} σ apart)" for d in apart)
    model = (f"the declared model with {labels}" if labels else "the declared model")
    at_noise = f"{model}, refitted to all {n} measurements at once"
    if far:
        return "unexplained_residual", "; ".join(([joint.reason] if joint.reason else []) + [
            f"{at_noise}, reaches " + ("the noise" if not off else "its fit") + " only with "
            f"knobs far from their declared values ({', '.join(k.text for k in far)}): a "
            "missing effect they mimic, a wrong declared value or a mistake in the input"])
    if not off and labels and joint.ambiguous:
        return "unexplained_residual", reason_text("unexplained_residual", joint.reason,
                                                   joint.fit, (), joint.ambiguous)
    if not off and (labels or not apart):
        return ("effect_found" if labels else "no_missing_effect"), "; ".join(
            ([joint.reason] if labels else [])
            + [f"{at_noise}, is consistent with the noise of each"
               + (f", which explains the single fits' disagreement on {knobs}" if apart
                  else "" if labels else ", and their single fits agree on every knob "
                  "they share")])
    why = ([joint.reason] if joint.reason else []) + (
        [f"{at_noise}, is not at the noise of {', '.join(off)}"] if off else [])
    if apart:
        why.append(f"single fits of the files disagree on {knobs}, evidence of an effect "
                   "the joint model leaves unexplained")
    return "unexplained_residual", "; ".join(why)
