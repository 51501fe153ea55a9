"""The verdict and its rules: when a BIC gain counts, why a candidate is refused, and what
the fit may honestly say (docs/fitting.md, "Verdict").

Pure: fitted models in, words out.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Literal

import numpy as np

from hamsas_cli.errors import HamsasError
from hamsas_cli.fit.effects import GAIN_RANGE, Effect
from hamsas_cli.fit.modelfit import CandidateScore, ModelFit
from hamsas_cli.fit.plausibility import FarKnob
from hamsas_cli.solve.features import half_power_band

Verdict = Literal["no_missing_effect", "effect_found", "unexplained_residual"]

BIC_THRESHOLD = 10.0
"""Smallest BIC decrease that adds an effect ("very strong" evidence, Kass & Raftery 1995)."""
MAX_MODAL_MASS_FRACTION = 0.3
"""Largest plausible modal mass of an internal resonance, as a fraction of its body's."""
MAX_ASYMMETRY = 0.4
"""Largest plausible filter-to-filter stiffness asymmetry: each GAS filter is tuned on its
own working point, and +-20 % in frequency (+-40 % in stiffness) is the range a tuning
leaves; beyond it the filters would not hold the same payload."""
MAX_TILT_HEIGHT_M = 0.1
"""Largest plausible offset of the GAS springs' plane from the table's centre of mass."""
MAX_MASS_OFFSET_M = 0.1
"""Largest plausible offset of the table's centre of mass from its axes in the horizontal
plane: a payload on a 2 m table moves it by centimetres; 10 cm would need a third of the
table's mass at its edge."""


def verdict(baseline: ModelFit, current: ModelFit, far_baseline: Sequence[FarKnob] = (),
            far_current: Sequence[FarKnob] = ()) -> Verdict:
    """The honest verdict: the declared model (refitted) at the noise, an effect that
    brings it there, or a residual nothing explains. A model at the noise only with knobs
    far from their declared values (``far_baseline``, ``far_current``:
    :func:`~hamsas_cli.fit.plausibility.far_knobs`) explains nothing plausibly: its
    residual counts as unexplained (docs/fitting.md, "Plausibility")."""
    if baseline.consistent_with_noise and not far_baseline:
        return "no_missing_effect"
    if current is not baseline and current.consistent_with_noise and not far_current:
        return "effect_found"
    return "unexplained_residual"


def alternatives(accepted: Sequence[CandidateScore], tried: Sequence[CandidateScore],
                 at_noise: Callable[[ModelFit], bool] | None = None
                 ) -> tuple[CandidateScore, ...]:
    """The candidates the data cannot tell from the last one claimed (``accepted[-1]``):
    of its round, admissible, at the noise as it is (``at_noise``; default: the model's
    own test over every point it is scored on; a set's: at the noise of each of its
    measurements), another effect (no variant of one claimed: their kinds or places
    differ) and within the evidence a claim needs (:func:`significant`: their BIC gains
    differ by no more than :data:`BIC_THRESHOLD` x max(1, chi^2_red) of the claimed
    model). Two elements that reach the noise alike explain the data alike: naming one
    would be a guess (docs/fitting.md, "Verdict")."""
    if not accepted:
        return ()
    last = accepted[-1]
    claimed = {(e.kind, e.where) for a in accepted for e in a.effects}
    alike = [c for c in tried
             if c.round == last.round and not c.refusal
             and not claimed & {(e.kind, e.where) for e in c.effects}
             and not significant(last.delta_bic - c.delta_bic, last.fit)]
    reaches = at_noise or (lambda fit: fit.consistent_with_noise)
    return tuple(c for c in alike if reaches(c.fit))


def significant(delta_bic: float, model: ModelFit) -> bool:
    """A BIC gain counts when it exceeds :data:`BIC_THRESHOLD` after dividing by the
    reduced chi^2 of the model it improves (a model far from the noise gains large BICs
    from any extra freedom: the gain is measured in units of its own misfit)."""
    return delta_bic / max(1.0, model.reduced_chi2) > BIC_THRESHOLD


def physical(fit: ModelFit) -> bool:
    """Whether a fitted model is a valid configuration: knobs each within their bounds can
    still make a wand a kilometre long (a notch the data leave at 500 Hz over a 20 mHz
    resonance, benchmarks/blind case b2024_037)."""
    try:
        fit.model.config()
    except HamsasError:
        return False
    return True


def signature_present(effect: Effect, model: ModelFit, frequency_hz: np.ndarray) -> bool:
    """Whether the residual has what the effect could explain (a cheap gate before its
    screening): a readout low-pass or delay acts at the top of the band (its top decade:
    the knobs that act there, a GAS notch, take part of its droop and phase and leave
    its residual below the top half; blind case b20276775_013, an anti-alias above a
    100 Hz band, the notch moved 21 -> 27 Hz and a band left at 34-42 Hz), a sensor's
    corner at the bottom; the others may act anywhere."""
    f = frequency_hz
    top = any(b.stop_hz >= f[-1] / 10 for b in model.bands)
    bottom = any(b.start_hz <= 2 * f[0] for b in model.bands)
    if effect.kind in ("time_delay", "anti_alias"):
        return top or not model.bands
    if effect.kind in ("sensor_response", "sensor_calibration", "sensor_gain", "sensor_shelf"):
        return bottom or not model.bands
    return True


def refusal(score: CandidateScore, model: ModelFit, frequency_hz: np.ndarray) -> str:
    """Why a candidate is not claimed, or "" (``frequency_hz``: the measured band)."""
    fit = score.fit
    for effect in score.effects:
        why = implausible(effect, fit, frequency_hz)
        if why:
            return why
    gone = vanished(score.effect, fit) if len(score.effects) == 1 else ""
    if gone:
        return gone
    worse = worse_error(model, fit)
    if worse:
        return worse
    if not significant(score.delta_bic, model):
        return (f"BIC gain {score.delta_bic:.1f} not significant at reduced chi^2 "
                f"{model.reduced_chi2:.3g} (needs > {BIC_THRESHOLD:g} x max(1, chi^2_red))")
    return ""


def worse_error(model: ModelFit, fit: ModelFit) -> str:
    """Which error ``fit`` makes worse than ``model`` (beyond 0.1 %), the other's change
    beside it, or "" when neither is: a candidate that lowers the magnitude error while it
    raises the phase error trades one misfit for another."""
    pairs = ((model.error_db, fit.error_db, "magnitude", "dB"),
             (model.phase_error_deg, fit.phase_error_deg, "phase", "deg"))
    worse = [p for p in pairs if p[1] > p[0] * (1 + 1e-3)]
    if not worse:
        return ""
    text = " and ".join(f"{what} error ({a:.3g} -> {b:.3g} {unit})"
                        for a, b, what, unit in worse)
    other = [f"{what} {a:.3g} -> {b:.3g} {unit}" for a, b, what, unit in pairs
             if not any(w[2] == what for w in worse)]
    return f"it makes the {text} worse" + (f" ({other[0]})" if other else "")


def implausible(effect: Effect, fit: ModelFit, frequency_hz: np.ndarray) -> str:
    """Why the fitted values of ``effect``'s own parameters are not physical, or ""."""
    f = frequency_hz
    own = [p for p in fit.parameters if p.effect == effect]
    values = {p.own: p.value for p in own}
    if "gain" in values and not GAIN_RANGE[0] < values["gain"] < GAIN_RANGE[1]:
        return (f"flat gain {values['gain']:.3g} outside {GAIN_RANGE[0]:g}-{GAIN_RANGE[1]:g} "
                "(a wrong channel or unit, not a calibration error)")
    at_bound = [p.own for p in own if p.at_bound]
    if at_bound:
        return f"{', '.join(at_bound)} at its bound"
    if "modal_mass_fraction" in values and values["modal_mass_fraction"] > MAX_MODAL_MASS_FRACTION:
        return (f"modal mass {values['modal_mass_fraction']:.0%} of the body "
                f"(> {MAX_MODAL_MASS_FRACTION:.0%})")
    if "asymmetry" in values and values["asymmetry"] > MAX_ASYMMETRY:
        return f"asymmetry {values['asymmetry']:.0%} (> {MAX_ASYMMETRY:.0%})"
    if "height_m" in values and abs(values["height_m"]) > MAX_TILT_HEIGHT_M:
        return f"spring plane {values['height_m']:+.3g} m off the table (> {MAX_TILT_HEIGHT_M} m)"
    if "offset_m" in values and abs(values["offset_m"]) > MAX_MASS_OFFSET_M:
        return (f"centre of mass {values['offset_m']:+.3g} m off the table's axis "
                f"(> {MAX_MASS_OFFSET_M} m)")
    if effect.kind in ("internal_resonance", "little_pendulum_vertical",
                       "support_resonance"):
        return unseen_mode(values, f)
    return ""


def unseen_mode(values: dict[str, float], frequency_hz: np.ndarray) -> str:
    """Why a fitted mode (own ``frequency_hz``, ``quality_factor``, and a frame's
    ``second_frequency_hz`` sharing that Q) is no resonance the data see, or "": it must
    lie inside the measured band's resolution (between its second and second-to-last
    points), and so must its half-power band ``f0 (1 +- 1/(2Q))``: of a mode whose peak
    reaches past an edge the data see a flank, which any roll-off makes (blind case
    b20276775_013: an anti-alias low-pass at 144 Hz above a 100 Hz band was read as a
    frame mode at 76 Hz of Q 1.07, its half-power band 40-112 Hz)."""
    f = frequency_hz
    q = values.get("quality_factor", math.inf)
    for name in ("frequency_hz", "second_frequency_hz"):
        f0 = values.get(name)
        if f0 is None:
            continue
        if not f[1] <= f0 <= f[-2]:
            return f"its mode at {f0:.3g} Hz is outside the measured band's resolution"
        low, high = half_power_band(f0, q)
        if not (f[0] <= low and high <= f[-1]):
            return (f"its mode at {f0:.3g} Hz, Q {q:.3g}, is no peak in the band: its "
                    f"half-power band {max(low, 0):.3g}-{high:.3g} Hz reaches past "
                    f"{f[0]:.3g}-{f[-1]:.3g} Hz")
    return ""


def vanished(effect: Effect, fit: ModelFit) -> str:
    """Why ``effect``'s fitted size is consistent with none, or "": a signed own parameter
    whose zero is no effect (a tilt's spring-plane height, a centre-of-mass offset, a
    sensor coupling's coefficient: bounds either side of zero) within
    ``sqrt(BIC_THRESHOLD)`` standard uncertainties of zero. Setting it to zero removes the
    effect and raises chi^2 by ``(value / sigma)^2`` to first order, so below ``sqrt(10)``
    the effect itself carries less evidence than a claim needs, whatever the knobs it
    freed gained (blind case b20276775_010: a tilt refitted together with a sensor
    calibration shrank from 0.65 mm to 3.2 +- 1.3 um, its GAS vertical Q 1.8 -> 40).
    Of one effect only: two tried as one candidate may be seen only as a product (a
    centre-of-mass offset and the sensor coupling that reads it: 0.015 +- 0.020 m and
    -0.52 +- 0.67, the product well measured)."""
    limit = math.sqrt(BIC_THRESHOLD)
    for p in fit.parameters:
        if p.effect == effect and p.lower < 0 < p.upper and not (
                abs(p.value) > limit * p.uncertainty):  # (an unconstrained size: NaN)
            return (f"{p.own} {p.value:.3g} +- {p.uncertainty:.2g} {p.unit} is within "
                    f"{limit:.2g} standard uncertainties of none")
    return ""
