"""Measured data that look like a units or convention mistake, and the likely cause.

Each check undoes one mistake a user can make writing a measurement file and asks whether
the declared model then matches the data much better (docs/fitting.md, "Input checks"):

- ``frequency_in_rad_per_s``: angular frequency under ``frequency_hz`` -- the declared
  model evaluated at ``f / 2 pi`` (its resonances and notch sit 2 pi off);
- ``linear_magnitude_in_db_column``: ``|H|`` under ``magnitude_db`` -- the data read as
  ``|H| = 20 log10 |H_read|``;
- ``phase_in_radians``: radians under ``phase_deg`` -- the phase times ``180 / pi``;
- ``opposite_time_convention``: e^{-i omega t} (a lag positive) -- the complex conjugate;
- ``wrong_dof``: a measurement of another DOF -- the declared model of each other DOF,
  when the data lie far from the stated DOF's declared model under every model form its
  data decide (:data:`WRONG_DOF_MISFIT`; a contested reading, the IP legs' spacing, makes
  yaw look like x).

The measure of match is robust, :func:`misfit`: the median over the points of
``|ln(H_data / H_model)|`` (log magnitude ratio and phase difference [rad] together), so
that a notch, a few bad points or a missing effect in a narrow band do not decide it. A
check fires when the data as given are far from the declared model
(:data:`MIN_MISFIT`) and the corrected ones :data:`MIN_IMPROVEMENT` times closer. The
checks never change the data: they say what is likely wrong. A mistake found beyond doubt
(:func:`decisive`) stops the fit before its effect search: no effect fitted to data read
wrongly could be trusted.

Pure: arrays in, small result objects out (:func:`likely_input_mistakes` evaluates the
declared model for them).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np

from hamsas_cli import dofs
from hamsas_cli.config.parameters import Parameters
from hamsas_cli.errors import ModelError
from hamsas_cli.fit.measurement import Measurement
from hamsas_cli.fit.sensor import measured_response

MistakeKind = Literal["frequency_in_rad_per_s", "linear_magnitude_in_db_column",
                      "phase_in_radians", "opposite_time_convention", "wrong_dof"]

MIN_MISFIT = 0.3
"""Median ``|ln(H_data / H_model)|`` above which data are far from the declared model
(0.3: 2.6 dB or 17 deg at half the points). Clean data of a model whose knobs sit 10 %
from the declared ones (``hamsas synth``'s default) stay near 0.1 (tests/test_fit_input.py)."""

MIN_IMPROVEMENT = 3.0
"""How many times smaller the corrected data's misfit must be for a check to fire."""

DOF_AMBIGUITY = 3.0
"""``wrong_dof`` names every DOF whose model's misfit is within this factor of the closest
(as :data:`MIN_IMPROVEMENT`: a DOF not that much farther is as likely). z data whose knobs
sit 10 % off can match the declared roll model better than the declared z one
(benchmarks/bench_input_checks.py)."""


WRONG_DOF_MISFIT = 0.5
"""Median ``|ln(H_data / H_model)|`` above which ``wrong_dof`` may name another DOF: z, rx
and ry share the GAS vertical springs and differ only by inertia over mass, so data 0.3-0.5
off their own declared model (knobs 30-50 % off) can sit closer to a sibling's; a
measurement of another DOF group is farther (z data read as y: 1.4-1.8)."""

DECISIVE_IMPROVEMENT = 10.0
"""How many times closer the corrected data must be for a mistake to be decisive
(:func:`decisive`): ten times the median deviation is a hundred times the chi^2 per point
(chi^2 goes as the square), which neither noise (it alone keeps the data within
:data:`MIN_MISFIT`: no check runs) nor knobs off by the plausibility factor 2 nor a missing
effect makes of a correct measurement. Each mistake made on ``hamsas synth`` data (knobs 10 %
off) is named 3.1x to 136x closer and decisive in 58-98 % of the data sets
(benchmarks/bench_input_checks.py, docs/fitting.md); the others are named and fitted in
full, as before the stop: a stop wrongly made would cost a missing effect found, one not
made only time."""


@dataclass(frozen=True)
class InputMistake:
    """A likely mistake in the measured file.

    Attributes
    ----------
    kind : str
        Which check fired (module docstring).
    misfit : float
        :func:`misfit` of the data as given to the declared model [1].
    corrected_misfit : float
        :func:`misfit` once the mistake is undone [1].
    cause : str
        The likely cause and the fix, one line.
    """

    kind: MistakeKind
    misfit: float
    corrected_misfit: float
    cause: str


def misfit(data: np.ndarray, model: np.ndarray) -> float:
    """Median over the points of ``|ln(data / model)|`` [1]: ``ln`` of the magnitude ratio
    and the phase difference [rad, wrapped to (-pi, pi]] as one complex number.
    Non-finite points (a model that fails) are left out; inf if none is left."""
    with np.errstate(all="ignore"):
        r = np.abs(np.log(np.asarray(data, dtype=complex) / np.asarray(model, dtype=complex)))
    r = r[np.isfinite(r)]
    return float(np.median(r)) if len(r) else math.inf


def decisive(mistakes: Sequence[InputMistake]) -> InputMistake | None:
    """The first of ``mistakes`` the data show beyond doubt, or None: undone, the data sit
    as close to the declared model as a correct measurement does (within
    :data:`MIN_MISFIT`) and at least :data:`DECISIVE_IMPROVEMENT` times closer than as
    given. A fit of such data stops before its effect search (docs/fitting.md, "Input
    checks")."""
    return next((m for m in mistakes if m.corrected_misfit <= MIN_MISFIT
                 and m.corrected_misfit * DECISIVE_IMPROVEMENT <= m.misfit), None)


def stop_reason(misread: Sequence[tuple[str, InputMistake]], searched: bool = False) -> str:
    """Why files were not fitted for effects, in words: each file read wrongly
    (``misread``: its name and its :func:`decisive` mistake); ``searched``: the other
    files of its set were (these were left out), else none was (the fit stopped before its
    effect search)."""
    files = ", ".join(f"{name}: {m.kind}" for name, m in misread)
    return (f"not fitted, likely input mistake ({files}): no fit of data read wrongly could "
            "be trusted; fix the file and fit again" if searched else
            f"likely input mistake ({files}): the effect search was not run (no effect "
            "fitted to data read wrongly could be trusted); fix the file and fit again")


def _mistake(kind: MistakeKind, given: float, corrected: float, cause: str
             ) -> InputMistake | None:
    if given > MIN_MISFIT and corrected * MIN_IMPROVEMENT < given:
        return InputMistake(kind, given, corrected, cause)
    return None


def _times(given: float, corrected: float) -> str:
    return f"{given / max(corrected, 1e-300):.3g}x"


def rad_per_s_mistake(data: np.ndarray, model: np.ndarray, model_at_f_over_2pi: np.ndarray
                      ) -> InputMistake | None:
    """Frequencies given in rad/s: ``model_at_f_over_2pi`` is the declared model at the
    given frequencies divided by 2 pi (each ``(n,)`` complex)."""
    given, corrected = misfit(data, model), misfit(data, model_at_f_over_2pi)
    return _mistake("frequency_in_rad_per_s", given, corrected,
                    f"the declared model matches the data {_times(given, corrected)} better "
                    "at frequency_hz / (2 pi): the frequency column looks like angular "
                    "frequency in rad/s; expected Hz (divide it by 2 pi)")


def linear_magnitude_mistake(data: np.ndarray, model: np.ndarray) -> InputMistake | None:
    """A linear magnitude ``|H|`` in a ``magnitude_db`` column: then every ``|H_read|``
    is ``10^(|H| / 20) >= 1``, and ``20 log10 |H_read|`` is the magnitude meant."""
    magnitude = np.abs(data)
    if not np.all(magnitude >= 1):
        return None
    corrected = 20 * np.log10(magnitude) * np.exp(1j * np.angle(data))
    given, fixed = misfit(data, model), misfit(corrected, model)
    return _mistake("linear_magnitude_in_db_column", given, fixed,
                    f"the magnitude looks linear (|H|), not in dB: read as |H| it matches "
                    f"the declared model {_times(given, fixed)} better; expected "
                    "magnitude_db = 20 log10 |H|")


def phase_in_radians_mistake(data: np.ndarray, model: np.ndarray) -> InputMistake | None:
    """A phase in radians in a ``phase_deg`` column: the phase meant is the one read
    times ``180 / pi``."""
    corrected = np.abs(data) * np.exp(1j * np.angle(data) * (180 / math.pi))
    given, fixed = misfit(data, model), misfit(corrected, model)
    return _mistake("phase_in_radians", given, fixed,
                    f"the phase looks like radians, not degrees: read as radians it matches "
                    f"the declared model {_times(given, fixed)} better; expected phase_deg "
                    "in degrees")


def time_convention_mistake(data: np.ndarray, model: np.ndarray) -> InputMistake | None:
    """The opposite time convention (e^{-i omega t}, a lag positive): the complex
    conjugate is the transmissibility meant."""
    given, fixed = misfit(data, model), misfit(np.conj(data), model)
    return _mistake("opposite_time_convention", given, fixed,
                    f"the phase has the opposite sign of the declared model's: its complex "
                    f"conjugate matches {_times(given, fixed)} better (an e^(-i omega t) "
                    "export, a lag positive); expected e^(+i omega t), a lag negative: negate "
                    "the phase")


def wrong_dof_mistake(data: np.ndarray, dof: str,
                      models: Mapping[str, Sequence[np.ndarray]]) -> InputMistake | None:
    """A measurement of another DOF: ``models`` maps each table DOF (``dof`` among them)
    to the declared model's diagonal transmissibility of it, ``(n,)`` complex, under
    each model form that DOF's data decide (the declared forms first; each DOF is
    compared by the closest of its own). Every DOF whose model is within
    :data:`DOF_AMBIGUITY` of the closest one is named (z and roll data can look alike
    when the knobs sit far from the declared ones)."""
    closest = {d: min(misfit(data, r) for r in rs) for d, rs in models.items()}
    given = closest.pop(dof)
    other = closest
    if not other or given <= WRONG_DOF_MISFIT:
        return None
    ranked = sorted(other, key=other.__getitem__)
    best = other[ranked[0]]
    near = [d for d in ranked if other[d] <= DOF_AMBIGUITY * best]
    named = near[0] + (f" (or {', '.join(near[1:])})" if len(near) > 1 else "")
    return _mistake("wrong_dof", given, best,
                    f"the data match the declared model of {named} {_times(given, best)} "
                    f"better than that of {dof}: measured in {near[0]}? expected the DOF "
                    f"measured (--dof {near[0]}, or the set entry's dof)")


def _response(params: Parameters, ip_frequency_hz: float, f: np.ndarray, dof: str,
              input: str | None = None) -> np.ndarray:
    """The measured response of ``dof`` driven in ``input`` (default: ``dof``), NaN where
    the model fails (as the fit's forward model: no check there)."""
    try:
        return measured_response(params, ip_frequency_hz, f, dof, input)
    except (ModelError, np.linalg.LinAlgError):
        return np.full(len(f), np.nan + 0j)


NEAREST_FORMED = 2
"""Other DOFs whose model forms are asked too (the nearest under their declared forms):
each form is a solve, and a DOF far under its declared forms is far under the others."""


def _dof_models(data: np.ndarray, dof: str, declared: np.ndarray, params: Parameters,
                response: Callable[[Parameters, str], np.ndarray],
                variants: Mapping[str, Sequence[Parameters]]) -> dict[str, list[np.ndarray]]:
    """What :func:`wrong_dof_mistake` compares: ``dof``'s model (``declared``, from
    ``params``) under each of its forms and, when the data lie far from all of them, every
    other DOF's declared model, the :data:`NEAREST_FORMED` nearest also under each of their
    forms; ``response(params, dof)`` a DOF's diagonal response."""
    out = {dof: [declared] + [response(q, dof) for q in variants.get(dof, ())]}
    if min(misfit(data, r) for r in out[dof]) <= WRONG_DOF_MISFIT:
        return out  # close to one of its own forms: no other DOF is asked
    others = {d: response(params, d) for d in dofs.TABLE_DOFS if d != dof}
    nearest = sorted(others, key=lambda d: misfit(data, others[d]))[:NEAREST_FORMED]
    return out | {d: [r] + ([response(q, d) for q in variants.get(d, ())] if d in nearest
                            else []) for d, r in others.items()}


def likely_input_mistakes(params: Parameters, ip_frequency_hz: float, m: Measurement,
                          input: str | None = None,
                          variants: Mapping[str, Sequence[Parameters]] | None = None
                          ) -> list[InputMistake]:
    """Every check of the module docstring on ``m``, against the declared model; ``input``
    the ground DOF driven (default: ``m.dof``; off the diagonal, ``wrong_dof`` is not
    asked: the other DOFs' diagonal responses are no alternative to one pair);
    ``variants``: per DOF, the declared model under the model forms that DOF's data decide
    (:func:`~hamsas_cli.fit.forms.form_variants`), which ``wrong_dof`` compares (default:
    the declared forms only)."""
    f, h = m.frequency_hz, m.values
    declared = _response(params, ip_frequency_hz, f, m.dof, input)
    checks: list[Callable[[], InputMistake | None]] = [
        lambda: rad_per_s_mistake(h, declared, _response(params, ip_frequency_hz,
                                                          f / (2 * math.pi), m.dof, input)),
        lambda: linear_magnitude_mistake(h, declared),
        lambda: phase_in_radians_mistake(h, declared),
        lambda: time_convention_mistake(h, declared),
    ]
    if input in (None, m.dof):
        checks.append(lambda: wrong_dof_mistake(h, m.dof, _dof_models(
            h, m.dof, declared, params, lambda q, d: _response(q, ip_frequency_hz, f, d),
            variants or {})))
    if misfit(h, declared) <= MIN_MISFIT:  # close to the model: no check can fire
        return []
    return [mistake for check in checks if (mistake := check()) is not None]
