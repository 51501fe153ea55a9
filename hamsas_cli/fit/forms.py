"""Model forms: the discrete choices of the model (damping forms, the note's contested
readings) that the data decide (docs/fitting.md, "Model forms").

Pure: fitted models in, fitted models out.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from functools import partial

import numpy as np

from hamsas_cli.config.edits import knob_path_damping, updated
from hamsas_cli.config.parameters import Parameters
from hamsas_cli.dofs import dof_group
from hamsas_cli.errors import ModelError
from hamsas_cli.fit.effects import Effect
from hamsas_cli.fit.knobs import Model, damped_elements
from hamsas_cli.fit.modelfit import FittedParameter, ModelFit, Modes, fit_model, score
from hamsas_cli.fit.parallel import QUICK_BATCH, parallel
from hamsas_cli.fit.plausibility import FarKnob, far_knobs, newly_far
from hamsas_cli.fit.problem import Problem
from hamsas_cli.fit.verdict import physical, significant

REFINE_TOP = 3
"""Model-form hypotheses refitted on the whole grid after their quick fits (the best by
BIC)."""

Form = tuple[str, str, list[tuple[str, dict]]]
"""``(dimension, declared value, [(value, config edits), ...])``."""


@dataclass(frozen=True)
class FormHypothesis:
    """One value of one discrete model-form choice, fitted: how much the data like it."""

    dimension: str  # the config key decided ("ip.damping.type", ...)
    value: str
    bic: float
    reduced_chi2: float
    declared: bool  # the configuration's own value
    chosen: bool  # the value the final baseline uses
    implausible: tuple[FarKnob, ...] = ()  # knobs its best fit drove far from declared


def model_forms(params: Parameters, dof: str) -> list[Form]:
    """The discrete model-form choices the data of ``dof`` decide between.

    Each is ``(dimension, declared value, [(value, edits), ...])``: the damping form of every
    lossy element the DOF sees (viscous, hysteretic, mixed), and the note's contested
    readings that change this DOF's response (docs/seed-notes.md): where the IP leg's
    centre of mass is measured from (horizontal DOFs) and the IP legs' x spacing (yaw).
    """
    group = dof_group(dof)
    out: list[Form] = []
    for element in damped_elements(params, dof):
        damping = knob_path_damping(params, element)
        if not math.isfinite(damping.quality_factor):
            continue
        key = f"{element}.damping"
        out.append((f"{key}.type", damping.type, [
            (kind, {f"{key}.type": kind, f"{key}.viscous_fraction": 0.5} if kind == "mixed"
             else {f"{key}.type": kind}) for kind in ("viscous", "hysteretic", "mixed")]))
    if group == "horizontal":
        out.append(("ip.centre_of_mass_measured_from", params.ip.centre_of_mass_measured_from,
                    [(v, {"ip.centre_of_mass_measured_from": v}) for v in ("top", "bottom")]))
    if dof == "rz":
        declared = f"{params.ip.spacing_x_m:g}"
        values = dict.fromkeys([declared, "0.1", "1.1"])
        out.append(("ip.spacing_x_m", declared,
                    [(v, {"ip.spacing_x_m": float(v)}) for v in values]))
    return out


def form_variants(params: Parameters, dof: str) -> list[Parameters]:
    """``params`` under every combination of the model-form choices ``dof``'s data decide
    (:func:`model_forms`), the declared one among them: the declared model as any of its
    readings and loss forms would make it, before any knob is fitted."""
    forms = model_forms(params, dof)
    out = []
    for combo in itertools.product(*(values for _, _, values in forms)):
        edits: dict = {}
        for _, e in combo:
            edits.update(e)
        out.append(updated(params, edits))
    return out


def problem_forms(params: Parameters, problem: Problem) -> list[Form]:
    """The model-form choices of every measurement of ``problem``, each once (the union of
    the choices each DOF's measurements decide)."""
    out: dict[str, Form] = {}
    for part in problem.parts:
        out.update({f[0]: f for f in model_forms(params, part.dof) if f[0] not in out})
    return list(out.values())


def _groups(params: Parameters, problem: Problem, dims: Sequence[str]
            ) -> tuple[tuple[int, ...], ...]:
    """For each DOF the problem measures, the indices in ``dims`` of the choices its data
    decide, each group once: the choices whose combinations are tried together."""
    out: dict[tuple[int, ...], None] = {}
    for dof in dict.fromkeys(part.dof for part in problem.parts):
        own = {f[0] for f in model_forms(params, dof)}
        out[tuple(i for i, d in enumerate(dims) if d in own)] = None
    return tuple(g for g in out if g)


def _key(params: Parameters, problem: Problem, dims: Sequence[str]) -> tuple[str, ...]:
    """The value of each choice ``dims`` in ``params``."""
    now = {d: v for d, v, _ in problem_forms(params, problem)}
    return tuple(now[d] for d in dims)


def _edited(params: Parameters, dims: Sequence[str], edits_of: dict, combo: Sequence[str]
            ) -> Parameters:
    """``params`` with each choice of ``dims`` set to its value in ``combo``."""
    return updated(params, {k: v for d, c in zip(dims, combo, strict=True)
                            for k, v in edits_of[(d, c)].items()})


def _form_fit(problem: Problem, effects: tuple[Effect, ...], n_extra: int, modes_of: Modes,
              model: Model, quick: bool, robust: bool = False,
              block: tuple[tuple[int, ...], tuple[FittedParameter, ...]] | None = None
              ) -> ModelFit | None:
    """The fit of ``model``'s form, quick, on the whole grid from a quick one, or
    (``robust``) on the whole grid from afar (None if it cannot be made: an edit that
    breaks the model is a value the data cannot choose). ``block``: the measurements the
    form can change, whose knobs no other measurement has (:func:`_block`), and the
    current fit's parameters: only those measurements' knobs are fitted, on them alone
    (the others' residuals do not move), the model scored on the whole problem."""
    try:
        if block is None:
            return fit_model(problem, model, problem.knobs(model.params), None, effects,
                             n_extra, modes_of, quick=quick, robust=robust)
        parts, held = block
        sub = problem.subset(parts)
        fit = fit_model(sub, model, sub.knobs(model.params), None, effects, n_extra,
                        tuple(modes_of[k] for k in parts), quick=quick, robust=robust)
        own = {p.name for p in fit.parameters}
        return score(problem, fit.label, effects, fit.model, fit.parameters + tuple(
            p for p in held if p.name not in own), len(problem.knobs(model.params)) + n_extra,
            modes_of)
    except (ModelError, ValueError, np.linalg.LinAlgError):
        return None


def _block(problem: Problem, params: Parameters, dims: Sequence[str], changed: set[str],
           current: ModelFit) -> tuple[tuple[int, ...], tuple[FittedParameter, ...]] | None:
    """The measurements whose DOF decides one of the ``changed`` choices, when none of
    their knobs is another measurement's (the z, rx, ry and the x, y, rz of a set share
    none): a hypothesis that changes only those is fitted on them alone (exact: the other
    measurements' residuals and knobs do not move). None: the whole problem (one DOF, a
    knob shared, an effect in the model: a flat gain is profiled over its sensor's
    points)."""
    if current.effects or len(problem.parts) < 2:
        return None
    parts = tuple(k for k, part in enumerate(problem.parts)
                  if changed & {f[0] for f in model_forms(params, part.dof)})
    rest = tuple(k for k in range(len(problem.parts)) if k not in parts)
    if not parts or not rest:
        return None
    inside = {k.name for k in problem.subset(parts).knobs(params)}
    outside = {k.name for k in problem.subset(rest).knobs(params)}
    return None if inside & outside else (parts, current.parameters)


@dataclass(frozen=True)
class _Space:
    """The choices decided, their values and edits, and the declared knob values."""

    dims: tuple[str, ...]
    options: dict[str, list[str]]
    edits_of: dict[tuple[str, str], dict]
    reset: dict[str, float]
    groups: tuple[tuple[int, ...], ...]  # the choices each DOF decides (see _groups)

    def edited(self, params: Parameters, combo: Sequence[str]) -> Parameters:
        return _edited(params, self.dims, self.edits_of, combo)

    def combinations(self, now: tuple[str, ...]) -> list[tuple[str, ...]]:
        """Every combination of the values of each DOF's choices, the others at ``now``
        (each once; for one DOF, every combination of every choice). Across DOFs whose
        choices differ the combinations are not multiplied: a form one DOF's data cannot
        see does not mimic another's (the six diagonals: 38 hypotheses, not 108)."""
        out: dict[tuple[str, ...], None] = {}
        for group in self.groups:
            for values in itertools.product(*(self.options[self.dims[i]] for i in group)):
                combo = list(now)
                for i, v in zip(group, values, strict=True):
                    combo[i] = v
                out[tuple(combo)] = None
        return list(out)


def choose_model_forms(problem: Problem, baseline: ModelFit, modes_of: Modes,
                       declared: Model, n_extra: int = 0, only: Sequence[str] | None = None,
                       ) -> tuple[ModelFit, list[FormHypothesis]]:
    """Decide the discrete model-form choices by the data (docs/fitting.md, "Model forms").

    A hypothesis is one value of every choice. Tried are the *neighbours* of the current
    model (one choice changed to another pure value, from the current fit's knobs) and,
    when the current model is not at the noise, *every combination* of every value (mixed
    included) from the ``declared`` knob values: a model in a wrong form pushes its knobs
    to mimic the right one (a knob at its bound), and the right form is then found from
    where the configuration started, not from there. Each hypothesis is fitted quickly
    (:func:`~hamsas_cli.fit.modelfit.fit_model`, ``quick``; on a set of measurements, the
    combinations of each DOF's own choices: :meth:`_Space.combinations`), the best
    :data:`REFINE_TOP` by BIC are refitted on the whole grid, and the lowest BIC of those wins
    if its gain over the current model is significant
    (:func:`~hamsas_cli.fit.verdict.significant`) or it is as good with fewer parameters (a
    mixed form whose fraction went to 0 or 1 gives way to the pure form), unless its fit drove a
    knob far from its declared value that the current one did not
    (:func:`~hamsas_cli.fit.plausibility.far_knobs`: the gain then rests on that knob). After a
    change the new model's neighbours are tried once more.
    Returns the chosen model and, for every value of every choice, its best fit's BIC.
    """
    forms = [form for form in problem_forms(baseline.model.params, problem)
             if only is None or form[0] in only]
    dims = tuple(d for d, _, _ in forms)
    if not dims:  # (a lossless model of a DOF without contested readings)
        return baseline, []
    space = _Space(dims, {d: [v for v, _ in values] for d, _, values in forms},
                   {(d, v): e for d, _, values in forms for v, e in values},
                   {k.name: declared.knob(k.name) for k in problem.knobs(declared.params)},
                   _groups(baseline.model.params, problem, dims))
    fit = partial(_form_fit, problem, baseline.effects, n_extra, modes_of)
    current = baseline
    tried: dict[tuple[str, ...], ModelFit] = {_key(baseline.model.params, problem, dims):
                                              baseline}  # best fit of each
    for sweep in range(2):  # a second look around the model a change chose
        current, changed = _sweep(problem, space, current, fit, tried, first=sweep == 0)
        if not changed:
            break
    table = _hypotheses(space, tried, _key(current.model.params, problem, dims),
                        {d: v for d, v, _ in problem_forms(declared.params, problem)})
    return (baseline if current is baseline else replace(current, label=baseline.label)), table


def _sweep(problem: Problem, space: _Space, current: ModelFit, fit: partial,
           tried: dict[tuple[str, ...], ModelFit], first: bool) -> tuple[ModelFit, bool]:
    """One look around ``current``: its neighbours (and, the first time and away from the
    noise, every combination from the declared knobs) fitted; ``tried`` updated with the
    best fit of each hypothesis. Returns the model chosen and whether it changed."""
    dims, options = space.dims, space.options
    now = _key(current.model.params, problem, dims)
    neighbours = [now[:i] + (v,) + now[i + 1:] for i, d in enumerate(dims)
                  for v in options[d] if v not in (now[i], "mixed")]
    # A reading moves a mode far (the leg's centre of mass the leg tops' mode, 36 vs 95
    # Hz, which the pendulum length follows): from the current knobs a quick fit stays
    # in the old basin (rz example of docs/fitting.md: BIC +5e5 quick, +21 fitted), so a
    # changed reading is fitted on the whole grid at once, robustly.
    far = [c for c in neighbours if any(a != b and not d.endswith(".damping.type")
                                        for a, b, d in zip(c, now, dims, strict=True))]
    at = current.model

    def block(c: tuple[str, ...]) -> tuple | None:
        return _block(problem, space.edited(at.params, c), dims,
                      {d for d, a, b in zip(dims, c, now, strict=True) if a != b}, current)

    direct = [m for m in parallel([partial(fit, at.with_params(space.edited(at.params, c)),
                                           False, robust=True, block=block(c)) for c in far])
              if m is not None]
    starts = [(at.with_params(space.edited(at.params, c)), block(c)) for c in neighbours
              if c not in far]
    if first and not current.consistent_with_noise:
        starts += [(at.with_params(space.edited(at.params, c)).with_knobs(space.reset), None)
                   for c in space.combinations(now)]
    quick = [m for m in parallel([partial(fit, m, True, block=b) for m, b in starts],
                                 QUICK_BATCH) if m is not None]
    quick.sort(key=lambda m: m.bic)
    # A quick fit with over twice the current chi^2 is not refitted: from the current
    # knobs a refit lowered a quick fit's chi^2 by ~1 % (family seed 1013), and from
    # the declared ones a right form's quick fit is already below the current model's
    # (seeds 1001, 1036).
    refined = direct + [m for m in parallel([
        partial(fit, m.model, False, block=block(_key(m.model.params, problem, dims)))
        for m in quick[:REFINE_TOP] if m.chi2 < 2 * current.chi2]) if m is not None]
    for m in quick + refined:
        k = _key(m.model.params, problem, dims)
        if k not in tried or m.bic < tried[k].bic:
            tried[k] = m
    # Only whole-grid fits are chosen (a quick one only ranks its hypothesis).
    # A fit that is no valid config (a wand made too long) loses to any that is.
    same = min([current] + [m for m in refined if _key(m.model.params, problem, dims) == now],
               key=lambda m: (not physical(m), m.bic))
    def far(m: ModelFit) -> tuple[FarKnob, ...]:
        return far_knobs(m.parameters, space.reset)

    best = min([same] + refined, key=lambda m: (not physical(m), bool(far(m)), m.bic))
    simpler = best.n_parameters < same.n_parameters
    # A gain that rests on a knob driven far from its declared value decides nothing; a
    # form whose knobs stay plausible wins over one that needs a far knob when the data do
    # not reject it (a leg's centre of mass read from the top that an x fit could match
    # only with a little-pendulum wire 6.6x its declared length).
    plausible = not newly_far(far(best), far(same))
    changed = _key(best.model.params, problem, dims) != now and plausible and (
        significant(same.bic - best.bic, same) or (simpler and best.bic < same.bic)
        or (physical(best) and not physical(same))
        or (bool(far(same)) and not significant(best.bic - same.bic, best)))
    return (best if changed else same), changed


def _hypotheses(space: _Space, tried: dict[tuple[str, ...], ModelFit],
                chosen: tuple[str, ...], config_values: dict[str, str]
                ) -> list[FormHypothesis]:
    """For every value of every choice, its best fit's BIC: the best of its fits whose
    knobs stay near their declared values, if any does."""
    far = {c: far_knobs(m.parameters, space.reset) for c, m in tried.items()}
    table = []
    for i, d in enumerate(space.dims):
        for v in space.options[d]:
            fits = [c for c in tried if c[i] == v]
            if fits:
                c = min(fits, key=lambda c: (bool(far[c]), tried[c].bic))
                table.append(FormHypothesis(d, v, tried[c].bic, tried[c].reduced_chi2,
                                            v == config_values.get(d), v == chosen[i],
                                            far[c]))
    return table

