"""One model from several measurements of one isolator: the joint fit (issue 17 item 2).

The measurements of a :class:`~hamsas_cli.fit.measurement.MeasurementSet` are stacked into
one :class:`~hamsas_cli.fit.problem.Problem`: their weighted residuals one after the other,
the knobs the union of their DOFs' (one value per knob, shared where the physics is the
same: the GAS vertical frequency in z, rx and ry, the IP frequency in x, y and rz), fitted by
the same least squares as one measurement (:func:`~hamsas_cli.fit.modelfit.fit_model`), so
the uncertainties come from the joint Jacobian. Each measurement keeps its own standard
errors and noise scale. The declared model forms are kept. When that model is not at the
noise, the candidates of every DOF read are tried on the whole set, in the rounds of a
single fit (:func:`~hamsas_cli.fit.rounds.search`, the same ΔBIC and plausibility rules): a
plant effect acts on every measurement it touches, a readout effect of a DOF's sensor on
the measurements that sensor read only.

Pure: arrays and parameters in, a result object out.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np

from hamsas_cli.errors import DataError
from hamsas_cli.fit.knobs import Model
from hamsas_cli.fit.measurement import MeasurementSet, SetEntry
from hamsas_cli.fit.modelfit import (
    CandidateScore,
    FittedParameter,
    ModelFit,
    fit_model,
    other_modes,
)
from hamsas_cli.fit.noise import local_scatter, scaled_sigma, standard_error
from hamsas_cli.fit.problem import Part, Problem, stacked
from hamsas_cli.fit.residuals import LINE_SIGMA, measurement_lines
from hamsas_cli.fit.rounds import Search, search
from hamsas_cli.solve.kernel import one_blas_thread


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
    """

    problem: Problem
    fit: ModelFit
    noise_scales: tuple[float, ...]
    baseline: ModelFit
    tried: tuple[CandidateScore, ...] = ()
    claimed: tuple[CandidateScore, ...] = ()
    reason: str = ""

    def parameter(self, name: str) -> FittedParameter:
        """The fitted knob ``name`` (a dotted config key, or ``ip_frequency_hz``)."""
        return next(p for p in self.fit.parameters if p.name == name)


def _entry_problem(model: Model, entry: SetEntry, averages: int) -> Problem:
    """One entry's data as a problem: standard errors from its coherence (or its scatter
    about the declared model), its measurement lines given no weight."""
    m = entry.measurement
    data_log = np.log(m.values)
    part = Part(entry.dof, entry.input_dof, entry.channel, m.source, 0, len(m),
                m.coherence is not None)
    problem = Problem((part,), m.frequency_hz, data_log, np.ones(len(m)))
    if m.coherence is not None:
        sigma = standard_error(m.coherence, m.averages or entry.averages or averages)
    else:
        sigma = local_scatter(data_log - np.log(problem.response(model)))
    for line in measurement_lines(m.frequency_hz, data_log, sigma, m.coherence):
        sigma[list(line.points)] = LINE_SIGMA
    return problem.with_sigma(sigma)


def _rescaled(problem: Problem, log_ratio: np.ndarray) -> tuple[Problem, tuple[float, ...]]:
    """Each measurement's standard errors scaled by the scatter its residual really has
    (:func:`~hamsas_cli.fit.noise.scaled_sigma`, the residual normalised by its own)."""
    sigma, phase = problem.sigma.copy(), problem.phase_sigma.copy()
    scales, apart = [], False
    for part in problem.parts:
        own, r = problem.sigma[part.points], log_ratio[part.points]
        s, s_phase, scale = scaled_sigma(np.concatenate([r.real / own, r.imag / own]), own,
                                         part.coherent)
        sigma[part.points] = s
        phase[part.points] = s if s_phase is None else s_phase
        scales.append(scale)
        apart = apart or s_phase is not None
    return problem.with_sigma(sigma, phase if apart else None), tuple(scales)


def fit_measurements(model: Model, measurements: MeasurementSet, *, averages: int = 10,
                     max_effects: int = 0, progress: Callable[[str], None] | None = None
                     ) -> JointFit:
    """Fit one set of knobs to every measurement of ``measurements`` at once.

    Parameters
    ----------
    model : Model
        The declared model (the starting point of the knobs; its forms are kept).
    measurements : MeasurementSet
        The measurements of one isolator (off-diagonal entries included: each is the
        reading of its DOF's sensor with the ground driven in its input DOF).
    averages : int
        Averages behind a coherence when neither the file nor the entry says.
    max_effects : int
        Effects claimed at most (0: the knobs only).
    progress : callable or None
        Called with a line after each round of candidates.

    Raises
    ------
    DataError
        Fewer points in all than knobs fitted (plus one).
    """
    problem = stacked([_entry_problem(model, e, averages) for e in measurements.entries])
    knobs = problem.knobs(model.params)
    if len(problem.frequency_hz) <= len(knobs):
        raise DataError(f"{measurements.source}: {len(problem.frequency_hz)} points: expected "
                        f"more than the {len(knobs)} parameters fitted")
    with one_blas_thread():
        modes_of = other_modes(model, problem)
        fit = fit_model(problem, model, knobs, None, (), 0, modes_of, scan="full")
        problem, scales = _rescaled(problem, fit.log_ratio)
        # refitted from there with the final weights: the uncertainties are theirs
        fit = replace(fit_model(problem, fit.model, knobs, None, (), 0, modes_of,
                                robust=False), label="joint")
        if max_effects == 0 or fit.consistent_with_noise:
            return JointFit(problem, fit, scales, fit)
        declared = {k.name: model.knob(k.name) for k in knobs}
        found = search(Search(problem, knobs, modes_of, declared, max_effects,
                              progress or (lambda _: None)), fit)
    baseline = replace(found.baseline, label="joint")
    return JointFit(problem, replace(found.current, label="joint"), scales, baseline,
                    tuple(found.tried), tuple(found.accepted), found.reason)
