"""What a fit reports: the result of ``hamsas fit``, its reason in words, and how strongly
the data chose each model form (docs/fitting.md, "Output").

Pure: fitted models in, a result object and words out.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace

import numpy as np

from hamsas_cli.config.parameters import Parameters
from hamsas_cli.errors import DataError
from hamsas_cli.fit.forms import FormHypothesis
from hamsas_cli.fit.modelfit import CandidateScore, FittedParameter, ModelFit
from hamsas_cli.fit.plausibility import FarKnob, HeldKnob, plausibility_warning
from hamsas_cli.fit.residuals import MeasurementLine
from hamsas_cli.fit.verdict import BIC_THRESHOLD, Verdict

MOVED_SIGMA = 3.0
"""A knob *moved* (the terminal lists it) when its fitted value lies more than this many
standard uncertainties from its declared one."""


@dataclass(frozen=True)
class Reach:
    """What one accepted effect did to the errors: those of the model it was added to and
    of the model with it [dB, deg]."""

    label: str
    error_db: tuple[float, float]
    phase_error_deg: tuple[float, float]


@dataclass(frozen=True)
class FitResult:
    """Everything ``hamsas fit`` reports."""

    dof: str
    frequency_hz: np.ndarray
    data: np.ndarray
    sigma: np.ndarray  # (n,) standard error used for ln|H| and phase, after scaling
    sigma_source: str
    noise_scale: float
    points_total: int
    points_used: float  # effective number of points carrying weight (Kish)
    points_down_weighted: int
    baseline: ModelFit  # the declared model refitted, in the model forms the data chose
    final: ModelFit  # baseline plus the claimed effects (the baseline when none is claimed)
    candidates: tuple[CandidateScore, ...]
    reason: str
    verdict: Verdict = "no_missing_effect"  # see :func:`hamsas_cli.fit.verdict.verdict`
    noise_free: bool = False
    forms: tuple[FormHypothesis, ...] = ()
    lines: tuple[MeasurementLine, ...] = ()
    partial: tuple[str, ...] = ()  # labels of effects that helped but did not reach the noise
    best: ModelFit | None = None  # the best model tried (with partial effects)
    declared: ModelFit | None = None  # the config exactly as given: no refit, no form change
    declared_values: Mapping[str, float] = field(default_factory=dict)  # of each knob
    implausible: tuple[FarKnob, ...] = ()  # knobs of the final or best model far off
    reached: tuple[Reach, ...] = ()  # each accepted effect's errors, before and after
    ambiguous: tuple[str, ...] = ()  # effects that each reach the noise alike (verdict.py)
    held: tuple[HeldKnob, ...] = ()  # knobs the data do not carry: held at declared
    misread: str = ""  # why the data were read wrongly beyond doubt (:func:`misread`), or ""

    @property
    def effects(self) -> tuple[str, ...]:
        """The labels of the claimed effects (``sensor_calibration(rx)``)."""
        return self.final.effect_labels

    def fitted_config(self) -> Parameters:
        """The final model as a validated configuration (IP variant = the fitted one; a
        pure loss form's inert fraction the declared one).

        Raises
        ------
        DataError
            The data were read wrongly beyond doubt (:attr:`misread`): a model refitted to
            them (every frequency 2 pi off, say) is no config to load.
        """
        if self.misread:
            raise DataError(misread_refusal(self.misread))
        return self.final.model.config(None if self.declared is None
                                       else self.declared.model.params)


    @property
    def warning(self) -> str:
        """The plausibility warning of the verdict line, or "" (docs/fitting.md)."""
        return plausibility_warning(self.implausible)

    def moved_knobs(self) -> list[tuple[FittedParameter, float]]:
        """The final model's knobs that the data moved from their declared values (beyond
        :data:`MOVED_SIGMA`), each with its declared value."""
        out = []
        for p in self.final.parameters:
            d = self.declared_values.get(p.name)
            if d is not None and not abs(p.value - d) <= MOVED_SIGMA * p.uncertainty:
                out.append((p, d))
        return out

    def effect_parameters(self, fit: ModelFit | None = None
                          ) -> list[tuple[str, list[FittedParameter]]]:
        """Each effect of ``fit`` (default: the final model) with its own fitted
        parameters (``sensor_calibration.frequency_hz`` ...), in order."""
        fit = self.final if fit is None else fit
        return [(e.label, [p for p in fit.parameters if p.effect == e]) for e in fit.effects]


def misread(result: FitResult, reason: str) -> FitResult:
    """``result``, a fit run without its effect search on data a decisive input mistake
    made (:func:`~hamsas_cli.fit.input_checks.decisive`), as such: ``unexplained_residual``
    whatever the refitted model reached (a model at the noise of data read wrongly
    explains nothing), ``reason`` why (:func:`~hamsas_cli.fit.input_checks.stop_reason`);
    its model is no config (:meth:`FitResult.fitted_config` refuses: no fitted.yaml)."""
    return replace(result, verdict="unexplained_residual", reason=reason, misread=reason,
                   final=result.baseline, partial=(), reached=(), ambiguous=())


MISREAD_CONFIG = ("a model fitted to data read wrongly is no config to load (from a rad/s "
                  "column, every frequency 2 pi off)")
"""Why no fitted.yaml is written of a fit to data read wrongly beyond doubt."""


def misread_refusal(reason: str) -> str:
    """fit.json's ``fitted_config_refused`` of a fit to data read wrongly (``reason``: why
    they are, :func:`~hamsas_cli.fit.input_checks.stop_reason`). One home for a file and a
    set."""
    return f"{MISREAD_CONFIG}; {reason}"


def reason_text(verdict: Verdict, reason: str, current: ModelFit,
                implausible: tuple[FarKnob, ...] = (), ambiguous: Sequence[str] = ()) -> str:
    """The reason for the verdict in words, from what the rounds said (``reason``), the
    model they reached (``current``), the knobs it drove far (``implausible``) and the
    effects the data cannot tell apart (``ambiguous``: :func:`~hamsas_cli.fit.verdict.
    alternatives`)."""
    if ambiguous:
        return (f"ambiguous: {' or '.join(ambiguous)}: each brings the residual to the "
                "noise, and the data do not prefer one by the evidence a claim needs (BIC "
                f"gains within {BIC_THRESHOLD:g} x max(1, chi^2_red)); another measurement "
                "(another DOF, or the same one driven otherwise) would tell them apart"
                + (f"; partial: {reason}" if reason else ""))
    if implausible and current.consistent_with_noise:
        return ("the model reaches the noise only with knobs far from their declared values "
                f"({', '.join(k.text for k in implausible)}): a missing effect they mimic, a "
                "wrong declared value or a mistake in the input"
                + (f" ({reason})" if reason else ""))
    if verdict == "no_missing_effect":
        return ("the declared model, refitted, is consistent with the noise"
                + (f" ({reason})" if reason else ""))
    if verdict == "effect_found":
        return reason + "; the residual is then consistent with noise"
    where = ", ".join(b.description for b in current.bands[:3]) or (
        f"reduced chi^2 {current.reduced_chi2:.3g} over the whole band")
    return (f"no candidate explains the residual ({where})"
            + (f"; partial: {reason}" if reason else ""))


def forms_summary(forms: Sequence[FormHypothesis]) -> list[tuple[str, str, str]]:
    """Per model-form choice of a fit (one measurement's or a set's ``forms``): (dimension,
    chosen value, how strongly the data prefer it)."""
    out = []
    for dimension in dict.fromkeys(h.dimension for h in forms):
        rows = sorted((h for h in forms if h.dimension == dimension),
                      key=lambda h: h.bic)
        chosen = next(h for h in rows if h.chosen)
        others = [h for h in rows if h is not chosen]
        if not others:
            continue
        runner = others[0]
        gain = runner.bic - chosen.bic
        how = (f"BIC lower by {gain:.4g} than {runner.value}"
               + (f" (which needs {', '.join(k.text for k in runner.implausible)})"
                  if runner.implausible else "") if gain > 0 else
               f"{runner.value} lowers the BIC by {-gain:.1f}"
               + (f" only with {', '.join(k.text for k in runner.implausible)}"
                  if runner.implausible else ", not significant"))
        if chosen.implausible:
            how += (f"; it rests on {', '.join(k.text for k in chosen.implausible)}")
        if chosen.implausible or (gain <= 0 and runner.implausible):
            how += ": not decided"
        out.append((dimension, chosen.value + (" (declared)" if chosen.declared else ""), how))
    return out
