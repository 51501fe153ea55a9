"""Files out of ``hamsas fit``: fit.json, fit.h5 (schema ``hamsas.fit`` v1), fitted.yaml.

All written atomically (:func:`hamsas_cli.io.atomic.atomic_path`). ``fit.json`` keys are listed in
docs/fitting.md; non-finite numbers where they have a meaning (an unconstrained
parameter's uncertainty, a model form without a criterion) are written as ``null``; any
other non-finite number, in the JSON or a dataset of ``fit.h5``, refuses all three files
in one line, before any is written (:func:`hamsas_cli.io.reports.strict_json`,
:func:`hamsas_cli.io.hdf5.require_finite`).
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import h5py
import numpy as np

from hamsas_cli import dofs
from hamsas_cli.config.parameters import Parameters, config_hash, to_yaml
from hamsas_cli.errors import DataError, HamsasError
from hamsas_cli.fit.effects import Effect
from hamsas_cli.fit.forms import FormHypothesis
from hamsas_cli.fit.modelfit import ModelFit
from hamsas_cli.fit.plausibility import FarKnob, HeldKnob, plausibility_warning
from hamsas_cli.fit.report import FitResult
from hamsas_cli.fit.residuals import MeasurementLine
from hamsas_cli.io.atomic import atomic_path
from hamsas_cli.io.h5file import atomic_h5
from hamsas_cli.io.hdf5 import require_finite
from hamsas_cli.io.provenance import provenance
from hamsas_cli.io.reports import strict_json
from hamsas_cli.version import __version__

SCHEMA = "hamsas.fit"
SCHEMA_VERSION = 1


def _number(x: float) -> float | None:
    return float(x) if math.isfinite(x) else None


def parameters_report(fit: ModelFit, declared: Mapping[str, float] | None = None
                      ) -> dict[str, Any]:
    declared = declared or {}
    return {p.name: {"value": _number(p.value), "uncertainty": _number(p.uncertainty),
                     "unit": p.unit, "start": _number(p.start), "lower": p.lower,
                     "upper": p.upper, "at_bound": p.at_bound,
                     "declared": declared.get(p.name),
                     "effect": None if p.effect is None else p.effect.label}
            for p in fit.parameters}


def errors_report(declared: ModelFit | None, refitted: ModelFit, final: ModelFit
                  ) -> dict[str, dict[str, float] | None]:
    """fit.json's ``errors``: the config as given, refitted, final (docs/fitting.md)."""
    return {name: None if fit is None else {"error_db": fit.error_db,
                                            "phase_error_deg": fit.phase_error_deg}
            for name, fit in (("declared", declared), ("refitted", refitted),
                              ("final", final))}


def lines_report(lines: Sequence[MeasurementLine]) -> list[dict[str, Any]]:
    """fit.json's ``measurement_lines`` of one measurement (its lines and isolated points,
    given no weight)."""
    return [{"frequency_hz": line.frequency_hz, "kind": line.kind, "label": line.label,
             "points": len(line.points), "deviation_db": line.deviation_db}
            for line in lines]


def implausible_report(knobs: Sequence[FarKnob]) -> dict[str, Any]:
    """fit.json's ``plausibility_warning`` and ``implausible_knobs`` (docs/fitting.md)."""
    return {"plausibility_warning": plausibility_warning(knobs) or None,
            "implausible_knobs": [{"name": k.name, "declared": k.declared, "fitted": k.fitted,
                                   "uncertainty": _number(k.uncertainty), "unit": k.unit,
                                   "ratio": k.ratio, "plausible_factor": k.factor}
                                  for k in knobs]}


def held_report(held: Sequence[HeldKnob]) -> dict[str, Any]:
    """fit.json's ``held_knobs``: the knobs the data do not carry beyond their factor, held
    at their declared values (docs/fitting.md, "Plausibility before confidence")."""
    return {"held_knobs": [{"name": h.name, "declared": h.declared, "fitted": h.fitted,
                            "unit": h.unit, "at_bound": h.at_bound, "chi2_cost": h.cost,
                            "chi2_price": h.price} for h in held]}


def _plausibility(result: FitResult) -> dict[str, Any]:
    """fit.json's errors of the three models, the knobs far from declared, each accepted
    effect's errors before and after (docs/fitting.md, "Outputs")."""
    return {
        "errors": errors_report(result.declared, result.baseline, result.final),
        **implausible_report(result.implausible),
        **held_report(result.held),
        "effect_steps": [{"label": r.label, "error_db": list(r.error_db),
                          "phase_error_deg": list(r.phase_error_deg)}
                         for r in result.reached],
        "declared": model_report(result.declared) if result.declared is not None else None,
    }


def model_report(fit: ModelFit) -> dict[str, Any]:
    return {
        "label": fit.label, "effects": list(fit.effect_labels), "error_db": fit.error_db,
        "phase_error_deg": fit.phase_error_deg, "chi2": fit.chi2, "bic": fit.bic,
        "aic": fit.aic, "n_parameters": fit.n_parameters, "reduced_chi2": fit.reduced_chi2,
        "consistent_with_noise": fit.consistent_with_noise,
        "ip_frequency_hz": fit.model.ip_frequency_hz,
        "bands": [{"start_hz": b.start_hz, "stop_hz": b.stop_hz, "peak_hz": b.peak_hz,
                   "magnitude_db": b.magnitude_db, "phase_deg": b.phase_deg,
                   "significance": b.significance, "chance": b.chance,
                   "description": b.description}
                  for b in fit.bands],
        "parameters": parameters_report(fit),
    }


def forms_report(forms: Sequence[FormHypothesis]) -> list[dict[str, Any]]:
    """fit.json's ``model_forms`` (one measurement's or a set's): every value of every
    choice, its best fit's BIC and ΔBIC to the choice's best, whether declared and
    chosen, the knobs its fit drove far."""
    return [{"dimension": h.dimension, "value": h.value, "bic": _number(h.bic),
             "delta_bic": _number(h.bic - min(g.bic for g in forms
                                              if g.dimension == h.dimension)),
             "reduced_chi2": _number(h.reduced_chi2), "declared": h.declared,
             "chosen": h.chosen, "implausible_knobs": [k.name for k in h.implausible]}
            for h in forms]


def fit_report(result: FitResult, source: str, fitted: Parameters | None,
               refused: str | None = None) -> dict[str, Any]:
    """The content of ``fit.json`` (``fitted`` None: no valid config, ``refused`` says why)."""
    effects = [e.kind for e in result.final.effects]
    return {
        "schema": SCHEMA, "schema_version": SCHEMA_VERSION, "hamsas_version": __version__,
        "source": source, "dof": result.dof,
        "verdict": result.verdict,
        "noise_free": result.noise_free,
        "points_total": result.points_total, "points_used": result.points_used,
        "points_down_weighted": result.points_down_weighted,
        "sigma_source": result.sigma_source, "noise_scale": result.noise_scale,
        "baseline_error_db": result.baseline.error_db,
        "final_error_db": result.final.error_db,
        "baseline_phase_error_deg": result.baseline.phase_error_deg,
        "final_phase_error_deg": result.final.phase_error_deg,
        "effect": effects[0] if effects else None,
        "effects": effects,
        "effect_labels": list(result.effects),
        "reason": result.reason,
        "partial_effects": list(result.partial),
        "ambiguous_effects": list(result.ambiguous),
        "model_forms": forms_report(result.forms),
        "measurement_lines": lines_report(result.lines),
        "consistent_with_noise": result.final.consistent_with_noise,
        "parameters": parameters_report(result.final, result.declared_values),
        "baseline": model_report(result.baseline),
        "final": model_report(result.final),
        "candidates": [{
            "round": c.round, "identifier": c.effect.kind, "label": c.label,
            "error_db": c.fit.error_db, "phase_error_deg": c.fit.phase_error_deg,
            "criterion": {"bic": c.fit.bic, "aic": c.fit.aic, "delta_bic": c.delta_bic},
            "refitted": c.refitted, "refused": c.refusal or None,
            "parameters": parameters_report(c.fit),
        } for c in result.candidates],
        "fitted_config_hash": config_hash(fitted) if fitted is not None else None,
        "fitted_config_refused": refused,
    } | _plausibility(result)


def effects_added(effects: Sequence[Effect]) -> str:
    """fitted.yaml's header words for the claimed ``effects``: those the file holds, and a
    flat ``sensor_gain`` apart, which no config element holds (its value is in fit.json):
    ``effects added: tilt_coupling; not in this file: sensor_gain(y) ...``."""
    held = [e.label for e in effects if e.kind != "sensor_gain"]
    gains = [e.label for e in effects if e.kind == "sensor_gain"]
    return (f"effects added: {', '.join(held) or 'none'}"
            + (f"; not in this file: {', '.join(gains)} (a flat gain of the readings has no "
               "config element; its value is in fit.json)" if gains else ""))


def fitted_or_refusal(result: FitResult) -> tuple[Parameters | None, str | None]:
    """The fitted model as a validated config, or None and why it is none."""
    try:
        return result.fitted_config(), None
    except HamsasError as error:
        return None, str(error)


def write_fit(folder: str | Path, result: FitResult, source: str, name: str | None = None,
              notes: Mapping[str, Any] | None = None) -> dict[str, Path]:
    """Write fit.json, fit.h5 and fitted.yaml into ``folder``; returns their paths.

    ``name`` is the fitted config's ``name`` (default: the declared config's); ``notes``
    are more top-level keys of fit.json (``likely_input_mistakes``).
    A fitted model that is no valid configuration (knobs each within their bounds that
    together make, say, a wand too long) writes no fitted.yaml: fit.json says why in
    ``fitted_config_refused``, and the fit's numbers are kept.
    """
    folder = Path(folder)
    fitted, refused = fitted_or_refusal(result)
    if fitted is not None and name is not None:
        fitted = fitted.model_copy(update={"name": name})
    report = fit_report(result, source, fitted, refused) | dict(notes or {})
    names = ("fit.json", "fit.h5") + (("fitted.yaml",) if fitted is not None else ())
    paths = {name: folder / name for name in names}
    text = strict_json(report, paths["fit.json"])
    unit = dofs.transmissibility_unit(result.dof)
    datasets: list[tuple[str, np.ndarray, str]] = [
        ("frequency_hz", result.frequency_hz, "Hz"),
        ("measured", result.data, unit),
        ("sigma", result.sigma, "1 (standard error of ln|H| and of the phase in rad)"),
        ("baseline_response", result.baseline.response, unit),
        ("final_response", result.final.response, unit),
        ("baseline_log_residual", result.baseline.log_ratio,
         "1 (ln(measured/model): real = ln of the magnitude ratio, imag = phase [rad])"),
        ("final_log_residual", result.final.log_ratio,
         "1 (ln(measured/model): real = ln of the magnitude ratio, imag = phase [rad])"),
    ]
    require_finite(paths["fit.h5"], {name: data for name, data, _ in datasets})
    with atomic_path(paths["fit.json"]) as tmp:
        tmp.write_text(text + "\n", encoding="utf-8")
    header = (f"# fitted by hamsas {__version__} to {source} (dof {result.dof}); "
              f"{effects_added(result.final.effects)}.\n# {result.reason}\n"
              + (f"# {result.warning}\n" if result.warning else ""))
    yaml_text = to_yaml(fitted) if fitted is not None else ""
    if fitted is not None:
        with atomic_path(paths["fitted.yaml"]) as tmp:
            tmp.write_text(header + yaml_text, encoding="utf-8")
    with atomic_h5(paths["fit.h5"]) as f:
        f.attrs.update(provenance(SCHEMA, SCHEMA_VERSION, config_yaml=yaml_text,
                                  config_hash=report["fitted_config_hash"] or "",
                                  source=source,
                                  dof=result.dof, fit_json=json.dumps(json.loads(text)),
                                  time_convention="exp(+i omega t): a lag has negative phase"))
        for name, data, units in datasets:
            f.create_dataset(name, data=data).attrs["units"] = units
    return paths


def read_fit_h5(path: str | Path) -> dict[str, Any]:
    """Datasets and attributes of a ``fit.h5`` (for tests and notebooks): a group (a joint
    fit's ``measurements/<k>``) as a dict of the same form."""
    def read(group) -> dict[str, Any]:
        return {k: read(v) if isinstance(v, h5py.Group) else v[()] for k, v in group.items()
                } | {"attrs": dict(group.attrs)}

    with h5py.File(path, "r") as f:
        if f.attrs.get("schema") != SCHEMA:
            raise DataError(f"{path}: schema = {f.attrs.get('schema')!r}, expected {SCHEMA!r}")
        return read(f)
