"""A joint fit judged measurement by measurement, and its verdict for the set.

:func:`~hamsas_cli.fit.joint.fit_measurements` fits one set of knobs to every measurement
of a set at once. Here each measurement is scored alone against that one model
(:func:`~hamsas_cli.fit.modelfit.score` on its own points: its errors, its residual bands,
whether it is at its noise), counting as its parameters the knobs of its own DOF. The set's
verdict is ``no_missing_effect`` when every measurement is at its noise, else
``unexplained_residual``: the joint fit tries no candidate effect and no other model form
yet (docs/fitting.md, "Measurement sets"), so it names no effect.

Pure: a joint fit in, scores out.
"""

from __future__ import annotations

from dataclasses import replace

from hamsas_cli.fit.joint import JointFit
from hamsas_cli.fit.knobs import active_knobs
from hamsas_cli.fit.measurement import MeasurementSet
from hamsas_cli.fit.modelfit import ModelFit, other_modes, score
from hamsas_cli.fit.problem import Problem


def entry_fits(joint: JointFit) -> tuple[ModelFit, ...]:
    """The joint model scored on each measurement's points alone, in set order."""
    model, p = joint.fit.model, joint.problem
    out = []
    for part in p.parts:
        points = part.points
        own = Problem((replace(part, start=0, stop=part.stop - part.start),),
                      p.frequency_hz[points], p.data_log[points], p.sigma[points],
                      None if p.sigma_phase is None else p.sigma_phase[points])
        out.append(score(own, part.source, (), model, joint.fit.parameters,
                         len(active_knobs(model.params, part.dof)), other_modes(model, own)))
    return tuple(out)


def set_verdict(measurements: MeasurementSet, fits: tuple[ModelFit, ...]
                ) -> tuple[str, str]:
    """The set's verdict and the reason in words."""
    off = [e.file for e, fit in zip(measurements.entries, fits, strict=True)
           if not fit.consistent_with_noise]
    n = len(measurements)
    if not off:
        return "no_missing_effect", (f"the declared model, refitted to all {n} measurements "
                                     "at once, is consistent with the noise of each")
    return "unexplained_residual", (
        f"the declared model, refitted to all {n} measurements at once, is not at the noise "
        f"of {', '.join(off)}; the joint fit tries no candidate effect or model form yet "
        "(fit a file alone for those)")
