"""One model from several measurements of one isolator: the joint fit (issue 17 item 2).

The measurements of a :class:`~hamsas_cli.fit.measurement.MeasurementSet` are stacked into
one :class:`~hamsas_cli.fit.problem.Problem`: their weighted residuals one after the other,
the knobs the union of their DOFs' (one value per knob, shared where the physics is the
same: the GAS vertical frequency in z, rx and ry, the IP frequency in x, y and rz), fitted by
the same least squares as one measurement (:func:`~hamsas_cli.fit.modelfit.fit_model`), so
the uncertainties come from the joint Jacobian. Each measurement keeps its own standard
errors and noise scale. The model forms are chosen once for the set, on the stacked
problem, as for one measurement (:func:`~hamsas_cli.fit.forms.choose_model_forms`: every
choice some measured DOF decides, by ΔBIC with the plausibility rule); a measurement
without coherence then has its scatter measured again about the model chosen. When that
model is not at the noise, the candidates of every DOF read are tried on the whole set, in
the rounds of a single fit (:func:`~hamsas_cli.fit.rounds.search`, the same ΔBIC and
plausibility rules): a plant effect acts on every measurement it touches, a readout effect
of a DOF's sensor on the measurements that sensor read only; with effects claimed the
forms are chosen again (:func:`~hamsas_cli.fit.loop.reformed`, the single fit's step).

Pure: arrays and parameters in, a result object out.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from functools import partial

import numpy as np

from hamsas_cli.errors import DataError
from hamsas_cli.fit.forms import FormHypothesis, choose_model_forms
from hamsas_cli.fit.knobs import Knob, Model, active_knobs
from hamsas_cli.fit.loop import (
    ambiguous,
    first_problem,
    held_baseline,
    reformed_both_ways,
    rescattered,
    without_glitches,
)
from hamsas_cli.fit.lsq import one_solver_thread
from hamsas_cli.fit.measurement import MeasurementSet, SetEntry
from hamsas_cli.fit.modelfit import (
    CandidateScore,
    FittedParameter,
    ModelFit,
    Modes,
    fit_model,
    other_modes,
    require_weighted_points,
    score,
)
from hamsas_cli.fit.noise import scaled_sigma
from hamsas_cli.fit.plausibility import HeldKnob
from hamsas_cli.fit.problem import Part, Problem, stacked
from hamsas_cli.fit.residuals import LINE_SIGMA, WEIGHTLESS_SIGMA, MeasurementLine
from hamsas_cli.fit.rounds import Found, Search, search

Lines = tuple[MeasurementLine, ...]
"""One entry's measurement lines and isolated points."""


@dataclass(frozen=True)
class JointFit:
    """The declared model refitted to every measurement of a set at once.

    Attributes
    ----------
    problem : Problem
        The measurements stacked, with the standard errors used (after their noise scales).
    fit : ModelFit
        The fitted model: one value and uncertainty per knob (and per parameter of each
        effect claimed), scored over every measurement.
    noise_scales : tuple of float
        Each measurement's noise scale (:func:`~hamsas_cli.fit.noise.scaled_sigma`).
    baseline : ModelFit
        The declared forms refitted, no effect (``fit`` when none is claimed).
    tried : tuple of CandidateScore
        Every candidate scored, in round order.
    claimed : tuple of CandidateScore
        The candidates claimed, in order (their effects are ``fit.effects``).
    reason : str
        What the rounds claimed or refused, in words ("" when none ran).
    forms : tuple of FormHypothesis
        Every value of every model-form choice the set decides, with its best fit's BIC
        (``chosen``: the one ``fit`` uses).
    ambiguous : tuple of str
        When ``fit`` is at the noise of every measurement: the last effect claimed and the
        elements of another kind that bring every measurement to its noise alike
        (:func:`~hamsas_cli.fit.loop.ambiguous`), else ().
    lines : tuple of tuple of MeasurementLine
        Each entry's measurement lines and isolated points (given no weight, not fitted),
        in set order, their points indices into the entry's own.
    held : tuple of HeldKnob
        The knobs the data do not carry beyond their factor, held at their declared values
        (:func:`~hamsas_cli.fit.plausibility.held_at_declared`).
    """

    problem: Problem
    fit: ModelFit
    noise_scales: tuple[float, ...]
    baseline: ModelFit
    tried: tuple[CandidateScore, ...] = ()
    claimed: tuple[CandidateScore, ...] = ()
    reason: str = ""
    forms: tuple[FormHypothesis, ...] = ()
    ambiguous: tuple[str, ...] = ()
    lines: tuple[Lines, ...] = ()
    held: tuple[HeldKnob, ...] = ()

    @property
    def knob_names(self) -> set[str]:
        """The knobs of the model: those its baseline fitted and those it held (a held knob
        is a parameter of ``fit`` again when the rounds freed it)."""
        return {p.name for p in self.baseline.parameters} | {h.name for h in self.held}

    def parameter(self, name: str) -> FittedParameter:
        """The fitted knob ``name`` (a dotted config key, or ``ip_frequency_hz``)."""
        return next(p for p in self.fit.parameters if p.name == name)


def part_fits(problem: Problem, model: Model, fit: ModelFit | None = None
              ) -> tuple[ModelFit, ...]:
    """``fit`` (its model, effects and parameters) scored on each measurement's points
    alone, counting as its parameters the knobs of that measurement's DOF; or, with no
    ``fit``, ``model`` as it is (no parameter). In set order."""
    out = []
    for part in problem.parts:
        points = part.points
        p = problem
        own = Problem((replace(part, start=0, stop=part.stop - part.start),),
                      p.frequency_hz[points], p.data_log[points], p.sigma[points],
                      None if p.sigma_phase is None else p.sigma_phase[points])
        m = model if fit is None else fit.model
        fitted, effects = ((), ()) if fit is None else (fit.parameters, fit.effects)
        n = 0 if fit is None else len(active_knobs(m.params, part.dof))
        out.append(score(own, part.source, effects, m, fitted, n, other_modes(m, own)))
    return tuple(out)


def at_every_noise(problem: Problem, fit: ModelFit) -> bool:
    """Whether ``fit`` is at the noise of each measurement of ``problem``
    (:func:`part_fits`): what a set's claim needs, and what a rival must reach to explain
    the set alike."""
    return all(f.consistent_with_noise for f in part_fits(problem, fit.model, fit))


def _entry_problem(model: Model, entry: SetEntry, averages: int, where: str
                   ) -> tuple[Problem, list[MeasurementLine]]:
    """One entry's data as a problem, as a file alone
    (:func:`~hamsas_cli.fit.loop.first_problem`: its first noise estimate, its measurement
    lines given no weight), and those lines; a refusal names the entry (``where``)."""
    m = entry.measurement
    part = Part(entry.dof, entry.input_dof, entry.channel, m.source, 0, len(m),
                m.coherence is not None)
    try:
        problem, lines, _ = first_problem(model, m, part, entry.averages or averages)
    except DataError as exc:  # named as the set names it
        raise DataError(f"{where}: {str(exc).removeprefix(m.source + ': ')}") from None
    return problem, lines


def _declared(problem: Problem, model: Model, knobs: tuple[Knob, ...], modes_of: Modes,
              lines: Sequence[list[MeasurementLine]]
              ) -> tuple[Problem, ModelFit, tuple[float, ...], tuple[Lines, ...]]:
    """The declared model fitted to the set, as a file alone's (:mod:`~hamsas_cli.fit.
    loop`): each entry's isolated points given no weight and the set fitted again
    (:func:`~hamsas_cli.fit.loop.without_glitches`), an entry without coherence given its
    scatter about that fit (:func:`~hamsas_cli.fit.loop.rescattered`); each entry's noise
    scale; the fit again with those weights (the uncertainties are theirs). With each
    entry's ``lines`` and isolated points, by frequency, in its own points' indices."""
    fit = fit_model(problem, model, knobs, None, (), 0, modes_of, scan="full")
    problem, glitches = without_glitches(problem, fit.log_ratio)
    if glitches:
        fit = fit_model(problem, fit.model, knobs, None, (), 0, modes_of)
    problem = problem.with_sigma(rescattered(problem, fit.response,
                                             problem.sigma >= LINE_SIGMA))
    problem, scales = _rescaled(problem, fit.log_ratio)
    fit = replace(fit_model(problem, fit.model, knobs, None, (), 0, modes_of, robust=False),
                  label="joint")
    own = [list(x) for x in lines]
    for g in glitches:
        k = next(k for k, part in enumerate(problem.parts)
                 if part.start <= g.points[0] < part.stop)
        own[k].append(replace(g, points=(g.points[0] - problem.parts[k].start,)))
    return problem, fit, scales, tuple(tuple(sorted(x, key=lambda line: line.frequency_hz))
                                       for x in own)


def _rescaled(problem: Problem, log_ratio: np.ndarray, scales: Sequence[float] | None = None
              ) -> tuple[Problem, tuple[float, ...]]:
    """Each measurement's standard errors scaled by the scatter its residual really has
    (:func:`~hamsas_cli.fit.noise.scaled_sigma`, the residual normalised by its own).
    ``scales``: the parts already scaled, their scale (the others' None): kept as they are."""
    sigma, phase = problem.sigma.copy(), problem.phase_sigma.copy()
    out, apart = [], problem.sigma_phase is not None
    for k, part in enumerate(problem.parts):
        if scales is not None and scales[k] is not None:
            out.append(scales[k])
            continue
        own, r = problem.sigma[part.points], log_ratio[part.points]
        s, s_phase, scale = scaled_sigma(np.concatenate([r.real / own, r.imag / own]), own,
                                         part.coherent)
        sigma[part.points] = s
        phase[part.points] = s if s_phase is None else s_phase
        out.append(scale)
        apart = apart or s_phase is not None
    return problem.with_sigma(sigma, phase if apart else None), tuple(out)


def _formed(problem: Problem, fit: ModelFit, modes_of: Modes, declared: Model,
            scales: tuple[float, ...]
            ) -> tuple[Problem, ModelFit, Modes, tuple[float, ...], list[FormHypothesis]]:
    """The model forms the set's data choose (one choice each, on the stacked problem);
    each measurement without coherence has its scatter measured again about the model
    chosen (about the declared forms, a misfit's sharp features had counted as noise),
    its lines kept without weight, and its noise scale measured again."""
    baseline, forms = choose_model_forms(problem, fit, modes_of, declared)
    if baseline is fit:
        return problem, fit, modes_of, scales, forms
    modes_of = other_modes(baseline.model, problem)
    loose = [k for k, part in enumerate(problem.parts) if not part.coherent]
    if loose:
        sigma = rescattered(problem, baseline.response, problem.sigma >= WEIGHTLESS_SIGMA)
        problem, scales = _rescaled(problem.with_sigma(sigma), baseline.log_ratio,
                                    [None if k in loose else s for k, s in enumerate(scales)])
        baseline = score(problem, baseline.label, baseline.effects, baseline.model,
                         baseline.parameters, baseline.n_parameters, modes_of)
    return problem, baseline, modes_of, scales, forms


def fit_measurements(model: Model, measurements: MeasurementSet, *, averages: int = 10,
                     max_effects: int = 0, progress: Callable[[str], None] | None = None,
                     forms: bool = True) -> JointFit:
    """Fit one set of knobs to every measurement of ``measurements`` at once.

    Parameters
    ----------
    model : Model
        The declared model (the starting point of the knobs and of the forms).
    measurements : MeasurementSet
        The measurements of one isolator (off-diagonal entries included: each is the
        reading of its DOF's sensor with the ground driven in its input DOF).
    averages : int
        Averages behind a coherence when neither the file nor the entry says.
    max_effects : int
        Effects claimed at most (0: the knobs and the forms only).
    progress : callable or None
        Called with a line after each stage (the declared model fitted, the forms
        decided, each round of candidates).
    forms : bool
        Whether the data choose the model forms (False: ``model``'s are kept).

    Raises
    ------
    DataError
        Fewer points in all than knobs fitted (plus one).
    """
    names = [f"{measurements.source}: measurements[{i}] ({e.file})"
             for i, e in enumerate(measurements.entries)]
    firsts = [_entry_problem(model, e, averages, where)
              for e, where in zip(measurements.entries, names, strict=True)]
    problem = stacked([p for p, _ in firsts])
    knobs = problem.knobs(model.params)
    if len(problem.frequency_hz) <= len(knobs):
        raise DataError(f"{measurements.source}: {len(problem.frequency_hz)} points: expected "
                        f"more than the {len(knobs)} parameters fitted")
    say = progress or (lambda _: None)
    with one_solver_thread():
        modes_of = other_modes(model, problem)
        problem, fit, scales, lines = _declared(problem, model, knobs, modes_of,
                                                [x for _, x in firsts])
        require_weighted_points(problem, names)  # (isolated points, noise scales too)
        say("declared model fitted")
        declared_fit, declared_modes = fit, modes_of
        chosen: list[FormHypothesis] = []
        if forms:
            problem, fit, modes_of, scales, chosen = _formed(problem, fit, modes_of, model,
                                                             scales)
            require_weighted_points(problem, names)
            say("model forms decided")
        knobs = problem.knobs(fit.model.params)  # (a mixed form has a knob more)
        s = Search(problem, knobs, modes_of, {k.name: model.knob(k.name) for k in knobs},
                   max_effects, say)
        if max_effects == 0 or fit.consistent_with_noise:
            found, chosen, held = held_baseline(s, Found(fit, fit), chosen)
            return JointFit(problem, found.baseline, scales, found.baseline,
                            forms=tuple(chosen), lines=lines, held=held)
        found, chosen = reformed_both_ways(s, search(s, fit), chosen, declared_fit,
                                           declared_modes, model)
        found, chosen, held = held_baseline(s, found, chosen)
        at_noise = partial(at_every_noise, problem)
        alike = ambiguous(found, at_noise) if found.accepted and at_noise(found.current) else ()
    baseline = replace(found.baseline, label="joint")
    return JointFit(problem, replace(found.current, label="joint"), scales, baseline,
                    tuple(found.tried), tuple(found.accepted), found.text, tuple(chosen),
                    alike, lines, held)
