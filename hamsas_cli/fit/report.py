"""What a fit reports: the result of ``hamsas fit``, its reason in words, and how strongly
the data chose each model form (docs/fitting.md, "Output").

Pure: fitted models in, a result object and words out.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hamsas_cli.config.parameters import Parameters
from hamsas_cli.fit.forms import FormHypothesis
from hamsas_cli.fit.modelfit import CandidateScore, ModelFit
from hamsas_cli.fit.residuals import MeasurementLine
from hamsas_cli.fit.verdict import Verdict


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

    @property
    def effects(self) -> tuple[str, ...]:
        """The labels of the claimed effects (``sensor_calibration(rx)``)."""
        return self.final.effect_labels

    def fitted_config(self) -> Parameters:
        """The final model as a validated configuration (IP variant = the fitted one)."""
        return self.final.model.config()


def reason_text(verdict: Verdict, reason: str, current: ModelFit) -> str:
    """The reason for the verdict in words, from what the rounds said (``reason``) and the
    model they reached (``current``)."""
    if verdict == "no_missing_effect":
        return ("the declared model, refitted, is consistent with the noise"
                + (f" ({reason})" if reason else ""))
    if verdict == "effect_found":
        return reason + "; the residual is then consistent with noise"
    where = ", ".join(b.description for b in current.bands[:3]) or (
        f"reduced chi^2 {current.reduced_chi2:.3g} over the whole band")
    return (f"no candidate explains the residual ({where})"
            + (f"; partial: {reason}" if reason else ""))


def forms_summary(result: FitResult) -> list[tuple[str, str, str]]:
    """Per model-form choice: (dimension, chosen value, how strongly the data prefer it)."""
    out = []
    for dimension in dict.fromkeys(h.dimension for h in result.forms):
        rows = sorted((h for h in result.forms if h.dimension == dimension),
                      key=lambda h: h.bic)
        chosen = next(h for h in rows if h.chosen)
        others = [h for h in rows if h is not chosen]
        if not others:
            continue
        runner = others[0]
        gain = runner.bic - chosen.bic
        how = (f"BIC lower by {gain:.4g} than {runner.value}" if gain > 0 else
               f"declared; {runner.value} lowers the BIC by {-gain:.1f}, not significant")
        out.append((dimension, chosen.value + (" (declared)" if chosen.declared else ""), how))
    return out
