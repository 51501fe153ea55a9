"""One model structure fitted and scored: the declared model, or it with candidate effects.

:func:`fit_model` fits the knobs (and a candidate's own parameters) by
:func:`hamsas_cli.fit.lsq.solve`; :func:`score` measures the fit against the noise: the
chi^2, BIC and AIC, the weighted errors in dB and degrees, the residual's bands, and
whether it is consistent with noise (docs/fitting.md, "Baseline fit", "Candidates").

Pure: arrays and parameters in, result objects out.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from functools import partial
from typing import Literal

import numpy as np

from hamsas_cli.errors import DataError
from hamsas_cli.fit.candidate import Candidate
from hamsas_cli.fit.effects import Effect, gain_knobs
from hamsas_cli.fit.knobs import Knob, Model
from hamsas_cli.fit.lsq import solve, uncertainties
from hamsas_cli.fit.problem import Problem
from hamsas_cli.fit.residuals import WEIGHTLESS_SIGMA, ResidualBand, residual_bands
from hamsas_cli.model.assembly import assemble
from hamsas_cli.solve.modes import modes
from hamsas_cli.units import DB_PER_NEPER

QUICK_NFEV = 12
"""Function evaluations of a quick fit (docs/fitting.md, "Model forms"): measured on the
family test's failures, 12 on the coarse grid bring a right form from the declared
knobs to the noise's basin, where the whole-grid refit finishes."""

Modes = tuple[tuple[tuple[float, str], ...], ...]
"""Per measurement of a problem: (frequency [Hz], dominant DOF) of the model's modes that
are not of the measured DOF (a residual band there is a peak at another DOF's mode)."""


@dataclass(frozen=True)
class FittedParameter:
    """A fitted value with its standard uncertainty (from the weighted Jacobian)."""

    name: str
    value: float
    uncertainty: float
    unit: str
    start: float
    lower: float
    upper: float
    effect: Effect | None = None  # the effect whose own parameter it is (None: a knob)
    own: str = ""  # its name among the effect's own (``frequency_hz``, ``gain``)

    @property
    def at_bound(self) -> bool:
        return bool(self.value <= self.lower * (1 + 1e-6) or self.value >= self.upper * (1 - 1e-6))


@dataclass(frozen=True)
class ModelFit:
    """One fitted model: baseline or baseline plus effects."""

    label: str
    effects: tuple[Effect, ...]
    model: Model
    parameters: tuple[FittedParameter, ...]
    response: np.ndarray  # (N,) complex, the model's measured transmissibility
    log_ratio: np.ndarray  # (N,) complex, ln(data / model)
    chi2: float
    n_parameters: int
    bic: float
    aic: float
    error_db: float
    phase_error_deg: float
    reduced_chi2: float
    consistent_with_noise: bool
    bands: tuple[ResidualBand, ...]

    @property
    def effect_labels(self) -> tuple[str, ...]:
        return tuple(e.label for e in self.effects)


@dataclass(frozen=True)
class CandidateScore:
    """A candidate tried in one round of the search."""

    round: int
    effect: Effect
    fit: ModelFit
    delta_bic: float  # BIC of the model it was added to minus its own (> 0: better)
    refitted: bool  # all knobs refitted (else: screening fit of its own parameters only)
    refusal: str = ""  # why it is not claimed ("" = admissible)
    also: tuple[Effect, ...] = ()  # the effects tried with it, as one candidate

    @property
    def effects(self) -> tuple[Effect, ...]:
        """The effects of the candidate: ``effect``, then those tried with it."""
        return (self.effect, *self.also)

    @property
    def label(self) -> str:
        return " + ".join(e.label for e in self.effects)


def other_modes(model: Model, problem: Problem) -> Modes:
    """The model's modes not of each measurement's DOF (see :data:`Modes`)."""
    found = [(m.frequency_hz, m.dominant_dof)
             for m in modes(assemble(model.params, model.ip_frequency_hz))]
    # ("internal[0]" has no body)
    return tuple(tuple((f, d) for f, d in found if d.split(".")[-1] != part.dof)
                 for part in problem.parts)


def _bands(problem: Problem, r: np.ndarray, modes_of: Modes
           ) -> tuple[tuple[ResidualBand, ...], bool]:
    """Each measurement's residual bands, and whether one of them is wide: a band narrower
    than 3 grid points is a spike of the running mean, not a feature of the response (a
    missing resonance or slope spans several), and one within what noise alone makes
    somewhere in the measurement (``chance``): reported, not counted."""
    bands: list[ResidualBand] = []
    wide = False
    for part, other in zip(problem.parts, modes_of, strict=True):
        f = problem.frequency_hz[part.points]
        own = residual_bands(f, r[part.points], problem.sigma[part.points], other,
                             None if problem.sigma_phase is None
                             else problem.sigma_phase[part.points])
        wide = wide or any(not b.chance and np.count_nonzero(
            (f >= b.start_hz) & (f <= b.stop_hz)) >= 3 for b in own)
        bands += own
    return tuple(bands), wide


def counted_residuals(problem: Problem) -> float:
    """How many residuals the chi^2 test and the BIC count: two (magnitude, phase) per
    point with a standard error below :data:`~hamsas_cli.fit.residuals.WEIGHTLESS_SIGMA`
    (a measurement line's, an isolated point's or a weightless coherence's do not count).
    Every normalised residual has unit variance whatever its weight, so it is this count,
    not Kish's effective number (which measures how unequal the weights are)."""
    return 2 * float(np.count_nonzero(problem.sigma < WEIGHTLESS_SIGMA))


def no_weighted_points(source: str, points: int) -> str:
    """The line refusing a measurement none of whose ``points`` has weight left."""
    return (f"{source}: none of its {points} points left with weight (each a measurement "
            f"line, an isolated point or with a standard error of ln|H| of "
            f"{WEIGHTLESS_SIGMA:g} neper or more): expected points with information to fit")


def require_weighted_points(problem: Problem, where: Sequence[str] | None = None) -> None:
    """One line (:func:`no_weighted_points`, naming ``where[k]``, else the part's source)
    for the first measurement of ``problem`` none of whose points has a standard error
    below :data:`~hamsas_cli.fit.residuals.WEIGHTLESS_SIGMA`: it has no residual to count
    (``n = 0``: the chi^2 test and the BIC's ``ln n`` have no meaning)."""
    for k, part in enumerate(problem.parts):
        if not np.any(problem.sigma[part.points] < WEIGHTLESS_SIGMA):
            raise DataError(no_weighted_points(part.source if where is None else where[k],
                                               part.stop - part.start))


def score(problem: Problem, label: str, effects: tuple[Effect, ...], model: Model,
          fitted: tuple[FittedParameter, ...], n_parameters: int, modes_of: Modes
          ) -> ModelFit:
    """A fitted model measured against the data and their noise."""
    response = problem.response(model)
    for effect, knob in gain_knobs(effects):  # a flat gain of one sensor's readings
        value = next((p.value for p in fitted if p.name == knob.name), None)  # (no param)
        if value is not None:
            response = np.where(problem.read_by(effect.where), response * value, response)
    r = problem.log_ratio(response)
    z = problem.weighted(r)
    chi2 = float(z @ z)
    n = counted_residuals(problem)
    if n == 0:  # (a measurement is refused before: require_weighted_points)
        raise DataError(no_weighted_points(problem.parts[0].source, len(problem.sigma)))
    w, wp = 1 / problem.sigma**2, 1 / problem.phase_sigma**2
    error_db = float(np.sqrt(np.sum(w * (DB_PER_NEPER * r.real) ** 2) / np.sum(w)))
    phase_deg = float(np.sqrt(np.sum(wp * np.degrees(r.imag) ** 2) / np.sum(wp)))
    dof_free = max(n - n_parameters, 1.0)
    reduced = chi2 / dof_free
    bands, wide = _bands(problem, r, modes_of)
    consistent = reduced <= 1 + 3 * math.sqrt(2 / dof_free) and not wide
    return ModelFit(label, effects, model, fitted, response, r, chi2, n_parameters,
                    chi2 + n_parameters * math.log(n), chi2 + 2 * n_parameters, error_db,
                    phase_deg, reduced, consistent, bands)


def _assembled(base: Model, candidate: Candidate | None, knob_values: dict[str, float],
               own_values: dict[str, float]) -> Model:
    """``base`` with knob values set and the candidate's effect (own values) added."""
    model = base.with_knobs(knob_values)
    if candidate is not None:
        model = model.with_params(candidate.build(model.params, own_values))
    return model


def _screening_model(base: Model, candidate: Candidate, current: dict[str, float],
                     related: tuple[Knob, ...], start: dict[str, float],
                     free: tuple[Knob, ...], v: np.ndarray) -> Model:
    kv = {**current, **{k.name: float(x) for k, x in zip(related, v, strict=False)}}
    ov = {**start, **{k.name: float(x) for k, x in zip(free, v[len(related):], strict=True)}}
    return _assembled(base, candidate, kv, ov)


def _whole_model(base: Model, candidate: Candidate | None, names: Sequence[str],
                 own: tuple[Knob, ...], v: np.ndarray) -> Model:
    kv = dict(zip(names, (float(x) for x in v[: len(names)]), strict=True))
    ov = {k.name: float(x) for k, x in zip(own, v[len(names):], strict=True)}
    return _assembled(base, candidate, kv, ov)


@dataclass
class Screening:
    """The best screening fit of a candidate: its values, Jacobian, own values, knobs."""

    values: np.ndarray
    chi2: float
    jac: np.ndarray
    own: dict[str, float]
    knobs: tuple[Knob, ...]


def _screen(problem: Problem, base: Model, knobs: Sequence[Knob], candidate: Candidate,
            current: dict[str, float], gains: tuple[str, ...]) -> Screening:
    """The candidate's own parameters (and the knobs it names as related) fitted from each
    of its starts, the other knobs held at ``current``; held own knobs are freed after,
    from the best start."""
    related = tuple(k for k in knobs if k.name in candidate.related)
    own = candidate.knobs
    free = tuple(k for k in own if k.name not in candidate.held)
    best: Screening | None = None
    for start in [*candidate.starts, None] if candidate.held else candidate.starts:
        if start is None:  # the held ones freed, from the best start
            free, start = tuple(own), best.own
        screened = related + free
        x0 = [current[k.name] for k in related] + [start[k.name] for k in free]
        model = partial(_screening_model, base, candidate, current, related, start, free)
        vals, jac_s, chi2 = solve(problem, screened, x0, model, max_nfev=15, gains=gains)
        if best is None or chi2 < best.chi2:
            best = Screening(vals, chi2, jac_s, {**start, **{
                k.name: float(x) for k, x in zip(free, vals[len(related):len(screened)],
                                                 strict=True)}}, screened)
    return best


def _held(base: Model, knobs: Sequence[Knob], effects: tuple[Effect, ...]
          ) -> tuple[dict[str, float], tuple[str, ...]]:
    """What a screening holds and profiles out: the knobs' values on ``base`` and where
    the flat gains of ``effects`` act. One home for :func:`fit_model` and
    :func:`screen_fit`, whose screenings must be the same fits (``fit_model(screened=)``)."""
    return ({k.name: base.knob(k.name) for k in knobs},
            tuple(e.where for e, _ in gain_knobs(effects)))


def fit_model(problem: Problem, base: Model, knobs: Sequence[Knob],
              candidate: Candidate | None, effects: tuple[Effect, ...], n_extra: int,
              modes_of: Modes, *, screen_only: bool = False,
              scan: Literal["full", "coarse"] | None = None,
              screening: ModelFit | None = None, max_nfev: int = 40,
              quick: bool = False, robust: bool = True,
              screened: Screening | None = None) -> ModelFit:
    """Fit one model structure: the knobs plus the candidate's own parameters.

    With a candidate, first a screening fit of its own parameters (and of the knobs it
    names as related, e.g. the Q of an element whose loss it changes), the other knobs held
    at their current values, from each of its starting points; then, unless
    ``screen_only``, all knobs together from the best screening result. ``scan`` adds
    profile scans after the local fit (:func:`~hamsas_cli.fit.lsq.profile_scan`):
    ``"full"`` fine and coarse grids, ``"coarse"`` the coarse one only. ``screening``: the
    candidate's screening fit, already made (the refit starts from it). ``quick``: a first
    look (:data:`QUICK_NFEV` evaluations on the problem's coarse grid, no robust pass, no
    scans), scored on the whole grid; its uncertainties are the coarse grid's. ``robust``:
    a model without a candidate is first fitted with a Cauchy loss (not needed from a quick
    fit, which has found the basin). ``n_extra``: parameters of the effects already in.
    ``screened``: the candidate's screening from ``base`` (:func:`screen_fit`), already
    made: the same fits, not made again.
    """
    solving = problem.coarse() if quick else problem
    if quick:
        max_nfev, scan = QUICK_NFEV, None
    own = candidate.knobs if candidate else ()
    profiled = gain_knobs(effects)
    names = [k.name for k in knobs]
    current, gains = _held(base, knobs, effects)
    own_start: dict[str, float] = {}
    solved = tuple(knobs) + (() if screen_only else tuple(own))
    prefix = candidate.prefix(effects) if candidate else ""
    related = tuple(k for k in knobs if candidate and k.name in candidate.related)
    if candidate is not None and screening is not None:
        # Refit from a screening fit already made (its related and own values).
        found = {p.name: p.value for p in screening.parameters}
        current.update({k.name: found[k.name] for k in related})
        own_start = {k.name: found[prefix + k.name] if prefix + k.name in found
                     else candidate.starts[0][k.name] for k in own}
    values, jac = np.array([current[n] for n in names]), np.zeros((0, len(knobs)))
    if candidate is not None and screening is None:
        best = screened or _screen(solving, base, knobs, candidate, current, gains)
        own_start = best.own
        current.update({k.name: float(x) for k, x in zip(related, best.values, strict=False)})
        if screen_only:
            solved, values, jac = best.knobs, best.values, best.jac
    if not screen_only:
        start = [current[n] for n in names] + [own_start[k.name] for k in own]
        model = partial(_whole_model, base, candidate, names, own)
        # Without a candidate (the baseline) a robust pass first; with one, the start is
        # its screening fit. Then profile scans as asked (see lsq.profile_scan).
        values, jac, _ = solve(solving, solved, start, model, max_nfev=max_nfev,
                               robust=robust and candidate is None and not quick, scan=scan,
                               gains=gains)
    else:
        start = [base.knob(k.name) for k in related] + [
            candidate.starts[0][k.name] for k in solved[len(related):]]
    all_knobs = solved + tuple(k for _, k in profiled)
    start = list(start) + [1.0] * len(profiled)
    sigma = uncertainties(all_knobs, values, jac)
    final, final_own = dict(current), dict(own_start)
    for k, v in zip(solved, values, strict=False):  # (the gains, last, are no parameter)
        if k in own:
            final_own[k.name] = float(v)
        else:
            final[k.name] = float(v)
    owners = [candidate.owner(own.index(k)) if k in own else (None, "") for k in solved]
    owners += [(e, "gain") for e, _ in profiled]
    fitted = tuple(
        FittedParameter((prefix if k in own else "") + k.name, float(v), float(s), k.unit,
                        float(s0), k.lower, k.upper, *owner)
        for k, v, s, s0, owner in zip(all_knobs, values, sigma, start, owners, strict=True))
    label = candidate.label if candidate else "baseline"
    n_par = len(knobs) + len(own) + n_extra + (candidate.flat_gains if candidate else 0)
    return score(problem, label, effects, _assembled(base, candidate, final, final_own),
                 fitted, n_par, modes_of)


def screen_fit(problem: Problem, base: Model, knobs: Sequence[Knob], candidate: Candidate,
               effects: tuple[Effect, ...], n_extra: int, modes_of: Modes
               ) -> tuple[ModelFit, Screening]:
    """:func:`fit_model` of ``candidate``'s screening only (``screen_only``), and that
    screening, from which a refit of the candidate from ``base`` starts
    (:func:`fit_model`'s ``screened``)."""
    best = _screen(problem, base, knobs, candidate, *_held(base, knobs, effects))
    return fit_model(problem, base, knobs, candidate, effects, n_extra, modes_of,
                     screen_only=True, screened=best), best
