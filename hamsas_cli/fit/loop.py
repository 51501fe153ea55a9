"""Closing the loop with measured data: fit, find the residual, name the missing effect.

The loop's steps (docs/fitting.md), each in its own module:

1. **The problem** (:mod:`~hamsas_cli.fit.problem`): the measurement's log, its standard
   errors (:mod:`~hamsas_cli.fit.noise`: from the coherence, or the data's own scatter),
   measurement lines and isolated points given no weight
   (:mod:`~hamsas_cli.fit.residuals`), the knobs (:mod:`~hamsas_cli.fit.knobs`).
2. **Baseline fit** (:mod:`~hamsas_cli.fit.modelfit`, :mod:`~hamsas_cli.fit.lsq`): the
   knobs by weighted least squares on the complex log residual; the discrete **model
   forms** decided by the data (:mod:`~hamsas_cli.fit.forms`).
3. **Residual** bands, described (:mod:`~hamsas_cli.fit.residuals`).
4. **Candidates and rounds** (:mod:`~hamsas_cli.fit.candidates`, with those of the
   readout chain in :mod:`~hamsas_cli.fit.readout_candidates`,
   :mod:`~hamsas_cli.fit.rounds`): each candidate screened, the best fitted with all
   knobs, scored by BIC; the best admissible one claimed, a second if the residual is
   still inconsistent with noise.
5. **Verdict** (:mod:`~hamsas_cli.fit.verdict`) and **report**
   (:mod:`~hamsas_cli.fit.report`).

Pure: arrays and parameters in, result objects out (no files, no printing).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

import numpy as np

from hamsas_cli.config.effects import Effects
from hamsas_cli.errors import DataError
from hamsas_cli.fit.candidate import Candidate
from hamsas_cli.fit.forms import FormHypothesis, choose_model_forms
from hamsas_cli.fit.knobs import Model, active_knobs
from hamsas_cli.fit.lsq import one_solver_thread
from hamsas_cli.fit.measurement import MIN_USABLE_POINTS, Measurement
from hamsas_cli.fit.modelfit import (
    ModelFit,
    Modes,
    fit_model,
    other_modes,
    require_weighted_points,
    score,
)
from hamsas_cli.fit.noise import (
    NOISE_FREE_SIGMA,
    SIGMA_FLOOR,
    coherence_for,
    scaled_sigma,
    scatter_sigma,
    standard_error,
)
from hamsas_cli.fit.plausibility import HeldKnob, far_knobs, held_at_declared, newly_far
from hamsas_cli.fit.problem import Part, Problem
from hamsas_cli.fit.report import FitResult, Reach, reason_text
from hamsas_cli.fit.residuals import (
    LINE_SIGMA,
    WEIGHTLESS_SIGMA,
    MeasurementLine,
    isolated_points,
    measurement_lines,
)
from hamsas_cli.fit.rounds import Found, Search, claimed_candidate, runner_up, search
from hamsas_cli.fit.verdict import alternatives
from hamsas_cli.fit.verdict import verdict as judged


def fit_measurement(
    model: Model, measurement: Measurement, *,
    averages: int = 10, max_effects: int = 2,
    progress: Callable[[str], None] | None = None,
) -> FitResult:
    """Fit the baseline, analyse the residual, add up to ``max_effects`` effects.

    Parameters
    ----------
    model : the declared model (the starting point of the knobs).
    measurement : the measured transmissibility of one DOF.
    averages : number of averages behind the coherence (the file's own when it says).
    progress : called with the name of each stage as it ends (for a log line).

    Raises
    ------
    DataError
        Fewer points than the baseline has parameters (plus one).
    """
    with one_solver_thread():
        return _fit_measurement(model, measurement, averages, max_effects,
                                progress or (lambda stage: None))


def _with_lines(sigma: np.ndarray, lines: list[MeasurementLine]) -> np.ndarray:
    """``sigma`` with the lines' points given :data:`LINE_SIGMA` (weight ~ 0)."""
    sigma = sigma.copy()
    for line in lines:
        sigma[list(line.points)] = LINE_SIGMA
    return sigma


def _require_information(m: Measurement, averages: int) -> None:
    """One line unless :data:`~hamsas_cli.fit.measurement.MIN_USABLE_POINTS` points of
    ``m`` have a coherence whose standard error, for ``averages``, is below
    :data:`~hamsas_cli.fit.residuals.WEIGHTLESS_SIGMA` (a lower one says nothing: every
    point would be given no weight, and none would be left to fit)."""
    lowest = coherence_for(WEIGHTLESS_SIGMA, averages)
    usable = int(np.count_nonzero(m.coherence > lowest))
    if usable < MIN_USABLE_POINTS:
        raise DataError(f"{m.source}: coherence {np.max(m.coherence):.3g} at most, "
                        f"{averages} averages: {usable} of {len(m)} points carry information "
                        f"(a standard error of ln|H| below {WEIGHTLESS_SIGMA:g} neper): "
                        f"expected at least {MIN_USABLE_POINTS} with a coherence above "
                        f"{lowest:.2g}")


def first_problem(model: Model, m: Measurement, part: Part, averages: int
                  ) -> tuple[Problem, list[MeasurementLine], str]:
    """A measurement as a problem, its first noise estimate: standard errors from its
    coherence (``m.averages``, else ``averages``), or without one its scatter about the
    declared model (:func:`~hamsas_cli.fit.noise.scatter_sigma`: an in-band part and a
    sensor floor, the local scatter where that is larger); its measurement lines found and
    given no weight. One home for a single fit and every entry of a set.

    Returns
    -------
    problem : Problem
        ``part`` (its points ``[0, len(m))``) with those standard errors.
    lines : list of MeasurementLine
        The measurement lines (reported, not fitted).
    source : str
        Where the standard errors came from, in words.
    """
    data_log = np.log(m.values)
    problem = Problem((part,), m.frequency_hz, data_log, np.ones(len(m)))
    n_avg = m.averages or averages
    if m.coherence is not None:
        _require_information(m, n_avg)
        sigma = standard_error(m.coherence, n_avg)
        source = f"coherence, {n_avg} averages"
    else:
        sigma = scatter_sigma(data_log - np.log(problem.response(model)), data_log.real)
        source = "scatter of the data (no coherence given)"
    lines = measurement_lines(m.frequency_hz, data_log, sigma, m.coherence)
    if lines:  # reported, not fitted: their points carry (almost) no weight
        sigma = _with_lines(sigma, lines)
    problem = problem.with_sigma(sigma)
    require_weighted_points(problem)
    return problem, lines, source


@dataclass
class _Weighted:
    """The problem with its final weights, the baseline fitted on it, and what the noise
    model found on the way."""

    problem: Problem
    baseline: ModelFit
    lines: list[MeasurementLine]
    sigma: np.ndarray  # before the noise scale
    scale: float
    modes_of: Modes


def _rescaled(w: _Weighted, sigma: np.ndarray) -> _Weighted:
    """The noise scale measured on the baseline's residual normalised by ``sigma``, the
    problem's standard errors scaled by it, and the baseline scored again."""
    p = w.problem
    coherent = p.parts[0].coherent
    z = p.with_sigma(sigma).weighted(w.baseline.log_ratio)
    scaled, scaled_phase, scale = scaled_sigma(z, sigma, coherent)
    problem = p.with_sigma(scaled, scaled_phase)
    b = w.baseline
    baseline = score(problem, "baseline", (), b.model, b.parameters, b.n_parameters,
                     w.modes_of)
    return _Weighted(problem, baseline, w.lines, sigma, scale, w.modes_of)


def without_glitches(problem: Problem, log_ratio: np.ndarray
                     ) -> tuple[Problem, list[MeasurementLine]]:
    """The isolated points of each measurement's residual ``log_ratio``
    (:func:`~hamsas_cli.fit.residuals.isolated_points` on its own points; a line's points,
    already without weight, are no glitch) given :data:`LINE_SIGMA` (weight ~ 0), and
    those points (problem indices). ``problem`` itself when there are none. One home for a
    single fit and every entry of a set."""
    sigma, found = problem.sigma, []
    for part in problem.parts:
        at = part.points
        found += [replace(g, points=(g.points[0] + part.start,))
                  for g in isolated_points(problem.frequency_hz[at], log_ratio[at], sigma[at])
                  if sigma[g.points[0] + part.start] < LINE_SIGMA]
    if not found:
        return problem, []
    sigma = sigma.copy()
    sigma[[g.points[0] for g in found]] = LINE_SIGMA
    return problem.with_sigma(sigma), found


def rescattered(problem: Problem, response: np.ndarray, unweighted: np.ndarray
                ) -> np.ndarray:
    """The standard errors of ``problem`` with each measurement without coherence given
    the scatter of its data about ``response`` (:func:`~hamsas_cli.fit.noise.
    scatter_sigma`: about the declared model, a misfit's sharp features had counted as
    noise), the ``unweighted`` points (lines, glitches) kept at :data:`LINE_SIGMA`; a
    measurement with coherence keeps its own. One home for a single fit and a set."""
    sigma = problem.sigma.copy()
    for part in problem.parts:
        if part.coherent:
            continue
        at = part.points
        own = scatter_sigma(problem.data_log[at] - np.log(response[at]),
                            problem.data_log[at].real)
        sigma[at] = np.where(unweighted[at], LINE_SIGMA, own)
    return sigma


def _declared_fit(model: Model, problem: Problem, lines: list[MeasurementLine]
                  ) -> _Weighted:
    """The declared model fitted; isolated points of its residual reported with the lines,
    given no weight, and the baseline refitted; without coherence the scatter measured
    again about it (about the declared model, a misfit's sharp features had counted as
    noise); then the noise scale."""
    knobs = problem.knobs(model.params)
    modes_of = other_modes(model, problem)
    baseline = fit_model(problem, model, knobs, None, (), 0, modes_of, scan="full")
    problem, glitches = without_glitches(problem, baseline.log_ratio)
    if glitches:
        lines = sorted(lines + glitches, key=lambda line: line.frequency_hz)
        baseline = fit_model(problem, baseline.model, knobs, None, (), 0, modes_of)
    sigma = rescattered(problem, baseline.response, problem.sigma >= LINE_SIGMA)
    return _rescaled(_Weighted(problem, baseline, lines, sigma, 1.0, modes_of), sigma)


def _formed(w: _Weighted, declared: Model, progress: Callable[[str], None]
            ) -> tuple[_Weighted, list[FormHypothesis]]:
    """The model forms the data choose; without coherence the scatter is measured again
    about the model they chose."""
    progress("declared model fitted")
    before = w.baseline
    baseline, forms = choose_model_forms(w.problem, before, w.modes_of, declared)
    progress("model forms decided")
    if baseline is before:
        return w, forms
    w = _Weighted(w.problem, baseline, w.lines, w.sigma, w.scale,
                  other_modes(baseline.model, w.problem))
    if not w.problem.parts[0].coherent:
        sigma = scatter_sigma(w.problem.data_log - np.log(baseline.response),
                              w.problem.data_log.real)
        w = _rescaled(w, _with_lines(sigma, w.lines))
    return w, forms


def _searched(s: Search, baseline: ModelFit) -> Found:
    """The rounds, and once round 1's runner-up's own way when the winner's does not reach
    the noise: two effects that each explain part of a low-frequency residual (a sensor
    calibration and a tilt, blind case b2024_042) -- the first round's winner may leave the
    second no way to the noise, where the runner-up would. That way's round 1 is the
    first's (the same fits from the same baseline): scored once, claimed apart."""
    found = search(s, baseline)
    others = runner_up(found)
    if s.max_effects >= 2 and not found.current.consistent_with_noise and others:
        other_way = search(s, baseline, first=others[0].effects, opening=found.opening)
        if _better(other_way, found):
            return other_way
    return found


def _better(one: Found, other: Found) -> bool:
    """Whether ``one`` ends better than ``other``: at the noise first, then by BIC."""
    return ((one.current.consistent_with_noise, -one.current.bic)
            > (other.current.consistent_with_noise, -other.current.bic))


def reformed(s: Search, found: Found, forms: list[FormHypothesis], declared: Model
             ) -> list[FormHypothesis]:
    """The forms chosen again after the rounds of candidates (``found.current`` replaced
    when they change): they were chosen without the effects, and with them another form
    may fit (a mixed loss that mimicked a sensor error before the sensor error was
    there). Tried when effects were claimed and a form had changed or the model is not at
    the noise. Returns the hypotheses, those of the choices decided again replaced."""
    current = found.current
    changed = [h.dimension for h in forms if h.chosen and not h.declared]
    if not (found.accepted and (changed or not current.consistent_with_noise)):
        return forms
    again, forms_again = forms_with_effects(
        s.problem, current, s.modes_of, declared, s.names,
        None if not current.consistent_with_noise else changed, found)
    if again is current:
        return forms
    kept = {h.dimension for h in forms_again}
    found.current = again
    return [h for h in forms if h.dimension not in kept] + forms_again


def forms_with_effects(problem: Problem, current: ModelFit, modes_of: Modes, declared: Model,
                       knob_names: set[str], only: Sequence[str] | None,
                       found: Found | None = None) -> tuple[ModelFit, list[FormHypothesis]]:
    """The model forms chosen again with ``current``'s effects in (``only`` these choices;
    None: all), and their hypotheses: ``current`` itself when no choice changes, else the
    refit. The effects' own parameters are held where the rounds fitted them while the
    forms are chosen (the knobs, ``knob_names``, are the new forms' own: one of a form
    left behind is not carried); then, with ``found`` (the rounds that claimed them), they
    are refitted in the new forms with every knob (:func:`_own_refitted`), so the value and
    standard uncertainty reported are the final model's; held (as the rounds fitted them)
    when that refit is not possible or no better."""
    again, table = choose_model_forms(problem, current, modes_of, declared,
                                      current.n_parameters - len(knob_names), only=only)
    if again is current:
        return current, table
    held = replace(again, parameters=again.parameters + tuple(
        p for p in current.parameters if p.name not in knob_names))
    claimed = claimed_candidate(found) if found is not None else None
    if claimed is None:
        return held, table
    plain = found.baseline.model.params.effects
    return _own_refitted(problem, held, claimed, modes_of, plain), table


def _own_refitted(problem: Problem, held: ModelFit, claimed: Candidate, modes_of: Modes,
                  plain: Effects | None) -> ModelFit:
    """``held`` (new forms, the effects' own parameters held) refitted with the claimed
    effects' own parameters free too, from the held values: one least squares of every
    knob of the new forms and every own parameter, on the model without the effects
    (``plain``: the ``effects:`` before any was claimed) with ``claimed`` rebuilt on it.
    ``held`` when an own parameter has no held value, or the refit is no better."""
    values = {p.name: p.value for p in held.parameters}
    pre = claimed.prefix(held.effects)
    if any(pre + k.name not in values for k in claimed.knobs):
        return held
    base = held.model.with_params(held.model.params.model_copy(update={"effects": plain}))
    knobs = problem.knobs(held.model.params)
    gains = claimed.flat_gains
    n_extra = held.n_parameters - len(knobs) - len(claimed.knobs) - gains
    refit = fit_model(problem, base, knobs, replace(claimed, related=()), held.effects,
                      n_extra, modes_of, screening=held)
    return replace(refit, label=held.label) if refit.bic <= held.bic else held


def reformed_both_ways(s: Search, found: Found, forms: list[FormHypothesis], start: ModelFit,
                       start_modes: Modes, declared: Model,
                       searched: Callable[[Search, ModelFit], Found] = search,
                       ) -> tuple[Found, list[FormHypothesis]]:
    """After the rounds (``found``, from the forms chosen before any effect: ``forms``):
    the forms chosen again with the effects in (:func:`reformed`), and, when a form had
    changed and the noise is not reached, the rounds again from the declared forms, the
    better end kept (at the noise first, then BIC), with its hypotheses.

    A form changed before any effect may mimic part of a missing one: a mixed IP loss takes
    part of an x tilt, and a shelf then takes the rest (unexplained). So the rounds run
    from ``start`` too (the declared forms refitted, no effect; ``start_modes`` its other
    modes) on the weights of ``s.problem``, the choices decided again with the effects in
    (the changed ones by :func:`forms_with_effects`). That second search runs only in that
    case (a form changed, the noise not reached): a fit whose forms stay declared, or whose
    rounds reach the noise, never pays for it. One home for a single fit and a set
    (``searched``: a single fit's rounds with their runner-up's way, a set's plain
    :func:`~hamsas_cli.fit.rounds.search`).
    """
    dims = [h.dimension for h in forms if h.chosen and not h.declared]
    after = reformed(s, found, forms, declared)
    if not dims or not s.max_effects or found.current.consistent_with_noise:
        return found, after
    s.progress("the rounds again from the declared forms")
    start = score(s.problem, found.baseline.label, (), start.model, start.parameters,
                  start.n_parameters, start_modes)
    knobs = s.problem.knobs(start.model.params)  # (a mixed form has a knob more)
    s = replace(s, knobs=knobs, modes_of=start_modes,
                declared={k.name: declared.knob(k.name) for k in knobs})
    other = searched(s, start)
    other_forms = reformed(s, other, [replace(h, chosen=h.declared) for h in forms], declared)
    other.current, table = forms_with_effects(s.problem, other.current, start_modes, declared,
                                              s.names, dims, other)
    other_forms = [h for h in other_forms if h.dimension not in dims] + table
    return (other, other_forms) if _better(other, found) else (found, after)


def ambiguous(found: Found, at_noise: Callable[[ModelFit], bool] | None = None
              ) -> tuple[str, ...]:
    """The claimed effect and the other elements that explain the data alike
    (:func:`~hamsas_cli.fit.verdict.alternatives`, ``at_noise`` its test of a rival), or
    () when none does: then the claim is a guess (a support frame's resonance in z or rx
    and the little pendulum's vertical mode are both a spring in series under the GAS
    stage). A rival of the claimed kind elsewhere (a mode of the table or of the spring
    box) leaves the element decided, not where it sits: the reason says so and the claim
    stands. One home for a single fit and a set (whose rival must reach the noise of each
    of its measurements)."""
    rivals = alternatives(found.accepted, found.tried, at_noise)
    last = found.accepted[-1] if rivals else None
    kinds = {e.kind for e in last.effects} if last else set()
    other = [c for c in rivals if not kinds & {e.kind for e in c.effects}]
    if rivals and not other:
        found.reason += (f" (where undecided: {last.label} or "
                         f"{' or '.join(dict.fromkeys(c.label for c in rivals))} alike)")
    return (last.label, *dict.fromkeys(c.label for c in other)) if other else ()


def held_baseline(s: Search, found: Found, forms: list[FormHypothesis]
                  ) -> tuple[Found, list[FormHypothesis], tuple[HeldKnob, ...]]:
    """After the rounds (which ran from the baseline as fitted, every knob free: what they
    claim is unchanged), the baseline with the knobs the data do not carry held at their
    declared values (:func:`~hamsas_cli.fit.plausibility.held_at_declared`; ``current``
    and the model the first effect was added to too, when they are it); the knobs held;
    the chosen forms' hypotheses no longer rest on them. One home for a single fit and a
    set."""
    old = found.baseline
    baseline, _, held = held_at_declared(s.problem, old, s.knobs, s.declared, s.modes_of)
    if baseline is old:
        return found, forms, ()
    found.current = baseline if found.current is old else found.current
    found.before = [baseline if b is old else b for b in found.before]
    found.baseline = baseline
    # round 1 scored every candidate against the baseline, so its gains are restated
    # against the held one; its tests (refusals, significance) stay as they were
    shift = baseline.bic - old.bic
    found.tried = [replace(c, delta_bic=c.delta_bic + shift) if c.round == 1 else c
                   for c in found.tried]
    found.accepted = [replace(c, delta_bic=c.delta_bic + shift) if c.round == 1 else c
                      for c in found.accepted]
    if found.first is not None and found.first.before is old:
        found.first = replace(found.first, before=baseline, tested=old)
    names = {h.name for h in held}
    forms = [replace(h, implausible=tuple(k for k in h.implausible if k.name not in names))
             if h.chosen else h for h in forms]
    return found, forms, held


def _fit_measurement(model: Model, measurement: Measurement, averages: int,
                     max_effects: int, progress: Callable[[str], None]) -> FitResult:
    f = measurement.frequency_hz
    knobs = active_knobs(model.params, measurement.dof)
    if len(f) <= len(knobs):
        raise DataError(f"{measurement.source}: {len(f)} points: expected more than the "
                        f"{len(knobs)} parameters fitted for {measurement.dof}")
    part = Part(measurement.dof, measurement.dof, measurement.dof, measurement.source, 0,
                len(f), measurement.coherence is not None)
    problem, lines, sigma_source = first_problem(model, measurement, part, averages)
    w = declared = _declared_fit(model, problem, lines)
    weights = 1 / w.sigma**2  # lines and glitches included
    n_eff = float(weights.sum() ** 2 / np.sum(weights**2))
    w, forms = _formed(w, model, progress)
    noise_free = bool(np.median(w.problem.sigma) <= NOISE_FREE_SIGMA)
    if noise_free:
        sigma_source = (f"noise-free input (scatter {np.median(w.sigma * w.scale):.1g} of "
                        f"ln|H|): sigma floored at {SIGMA_FLOOR:g}, the model's precision")
    knobs = w.problem.knobs(w.baseline.model.params)
    s = Search(w.problem, knobs, w.modes_of, {k.name: model.knob(k.name) for k in knobs},
               max_effects, progress)
    found, forms = reformed_both_ways(s, _searched(s, w.baseline), forms, declared.baseline,
                                      declared.modes_of, model, _searched)
    found, forms, held = held_baseline(s, found, forms)
    current, baseline = found.current, found.baseline
    far_baseline = far_knobs(baseline.parameters, s.declared)
    far_current = far_knobs(current.parameters, s.declared)
    verdict = judged(baseline, current, far_baseline, far_current)
    alike = ambiguous(found) if verdict == "effect_found" else ()
    if alike:
        verdict = "unexplained_residual"
    reason = reason_text(verdict, found.text, current, far_current, alike)
    final = current if verdict == "effect_found" else baseline
    partial = tuple(c.label for c in found.accepted) if verdict == "unexplained_residual" else ()
    reached = tuple(Reach(c.label, (b.error_db, c.fit.error_db),
                          (b.phase_error_deg, c.fit.phase_error_deg))
                    for b, c in zip(found.before, found.accepted, strict=True))
    far_final = far_current if final is current else far_baseline
    implausible = far_final + newly_far(far_current, far_final)
    as_given = score(w.problem, "declared", (), model, (), 0, declared.modes_of)  # (model's)
    return FitResult(measurement.dof, f, measurement.values, w.problem.sigma, sigma_source,
                     w.scale, len(f), n_eff, int(np.sum(weights < 0.1 * np.median(weights))),
                     baseline, final, tuple(found.tried), reason, verdict, noise_free,
                     tuple(forms), tuple(w.lines), partial, current, as_given, s.declared,
                     implausible, reached, alike, held)
