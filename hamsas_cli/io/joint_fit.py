"""Files out of ``hamsas fit SET.yaml`` for a set fitted jointly: fit.json, fit.h5, fitted.yaml.

``fit.json`` (schema ``hamsas.fit``, ``"kind": "joint"``; keys in docs/fitting.md,
"Measurement sets"): the set's ``verdict`` and ``reason``; ``measurements``, one entry each
(file, dof, input, channel, points, noise scale, its measurement lines and isolated points,
its errors and residual bands against the one model, its likely input mistakes); the one
set of ``parameters``; the ``model_forms`` chosen once for the set (as one
measurement's); the whole model's scores; the ``disagreements`` of the files' single fits;
the effects claimed and every candidate tried.
``fitted.yaml``: the config with the jointly fitted knobs and the effects claimed, named
after the set (as for a file alone, the refitted declared model when the verdict claims none).
``fit.h5`` (schema ``hamsas.fit``, ``kind = "joint"``): the fit.json text as an attribute,
and a group ``measurements/<k>`` per entry in set order (attributes file, dof, input,
channel) holding its ``frequency_hz``, ``measured``, ``sigma`` and the ``declared_response``
(as given, no refit), ``refitted_response`` (forms chosen, no effect) and ``final_response``
of the one model on its points, each with ``units``.
Written atomically (every number checked finite before any file is written); a fitted
model that is no valid config writes no fitted.yaml and says why in
``fitted_config_refused``.
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from hamsas_cli import dofs
from hamsas_cli.config.parameters import config_hash, to_yaml
from hamsas_cli.errors import HamsasError
from hamsas_cli.fit.joint import JointFit
from hamsas_cli.fit.measurement import MeasurementSet
from hamsas_cli.fit.modelfit import ModelFit
from hamsas_cli.fit.report import misread_refusal
from hamsas_cli.fit.set_verdict import Disagreement
from hamsas_cli.io.atomic import atomic_path
from hamsas_cli.io.fit import (
    SCHEMA,
    SCHEMA_VERSION,
    effects_added,
    forms_report,
    lines_report,
    model_report,
    parameters_report,
)
from hamsas_cli.io.h5file import atomic_h5
from hamsas_cli.io.hdf5 import require_finite
from hamsas_cli.io.provenance import provenance
from hamsas_cli.io.reports import strict_json
from hamsas_cli.version import __version__


def claimed(joint: JointFit, verdict: tuple[str, str]) -> ModelFit:
    """The model a set's verdict stands for, as a file alone's: the final one when an
    effect is found, else the refitted declared one (the effects that helped are partial,
    fit.json's ``partial_effects``; an ambiguous claim is one of them)."""
    return joint.fit if verdict[0] == "effect_found" else joint.baseline


def joint_report(joint: JointFit, measurements: MeasurementSet, fits: Sequence[ModelFit],
                 verdict: tuple[str, str], notes: Sequence[Mapping[str, Any]],
                 apart: Sequence[Disagreement] = ()) -> dict[str, Any]:
    """The content of fit.json for a joint fit (``notes``: each entry's extra keys;
    ``apart``: the single fits' disagreements)."""
    whole = model_report(joint.fit)
    return {
        "schema": SCHEMA, "schema_version": SCHEMA_VERSION, "hamsas_version": __version__,
        "kind": "joint", "source": measurements.source,
        "measurement_set": measurements.source, "verdict": verdict[0], "reason": verdict[1],
        "effects": [e.kind for e in claimed(joint, verdict).effects],
        "effect_labels": list(claimed(joint, verdict).effect_labels),
        "partial_effects": (list(joint.fit.effect_labels)
                            if verdict[0] == "unexplained_residual" else []),
        "model_forms": forms_report(joint.forms),
        "measurements": [
            {"file": e.file, "path": e.path, "dof": e.dof, "input": e.input_dof,
             "channel": e.channel, "points": len(e.measurement), "noise_scale": scale,
             "measurement_lines": lines_report(lines),
             **{k: v for k, v in model_report(fit).items() if k != "parameters"}, **note}
            for e, fit, scale, note, lines in zip(
                measurements.entries, fits, joint.noise_scales, notes,
                joint.lines or [()] * len(fits), strict=True)],
        "parameters": parameters_report(joint.fit),
        "disagreements": [
            {"knob": d.knob, "unit": d.unit, "separation_sigma": d.separation,
             "values": [{"file": f, "value": v, "uncertainty": s} for f, v, s in d.values]}
            for d in apart],
        "joint": {k: v for k, v in whole.items() if k not in ("parameters", "bands")},
        "baseline": {k: v for k, v in model_report(joint.baseline).items()
                     if k not in ("parameters", "bands")},
        "candidates": [{"round": c.round, "identifier": c.effect.kind, "label": c.label,
                        "delta_bic": c.delta_bic, "error_db": c.fit.error_db,
                        "refitted": c.refitted, "refused": c.refusal or None}
                       for c in joint.tried],
    }


def _datasets(joint: JointFit, measurements: MeasurementSet,
              models: Sequence[Sequence[ModelFit]]) -> dict[str, tuple[Any, str]]:
    """fit.h5's datasets by path: each entry's data and the three models' responses."""
    p, out = joint.problem, {}
    for k, (e, part) in enumerate(zip(measurements.entries, p.parts, strict=True)):
        unit, at = dofs.transmissibility_unit(e.dof, e.input_dof), f"measurements/{k}/"
        out |= {at + "frequency_hz": (e.measurement.frequency_hz, "Hz"),
                at + "measured": (e.measurement.values, unit),
                at + "sigma": (p.sigma[part.points], "1 (standard error of ln|H| and of "
                               "the phase in rad)")}
        out |= {at + f"{name}_response": (fits[k].response, unit)
                for name, fits in zip(("declared", "refitted", "final"), models, strict=True)}
    return out


def write_joint_fit(folder: str | Path, joint: JointFit, measurements: MeasurementSet,
                    models: Sequence[Sequence[ModelFit]], verdict: tuple[str, str], name: str,
                    notes: Sequence[Mapping[str, Any]], apart: Sequence[Disagreement] = (),
                    extra: Mapping[str, Any] | None = None, misread: str = ""
                    ) -> dict[str, Path]:
    """Write fit.json, fit.h5 and fitted.yaml (named ``name``) into ``folder``; their paths.

    ``models``: the declared model as given, the refitted and the final one, each scored
    on every entry (:func:`~hamsas_cli.fit.set_verdict.entry_fits`); ``extra``: more
    top-level keys of fit.json (``plausibility_warning`` ...); ``misread``: why every
    entry was read wrongly beyond doubt, or "" (then no fitted.yaml:
    :func:`~hamsas_cli.fit.report.misread_refusal`).
    """
    folder = Path(folder)
    fits = models[2]
    report = joint_report(joint, measurements, fits, verdict, notes, apart) | dict(extra or {})
    fitted, refused = None, misread_refusal(misread) if misread else None
    try:
        if not misread:
            declared = models[0][0].model.params  # (every entry's: the config as given)
            fitted = claimed(joint, verdict).model.config(declared).model_copy(
                update={"name": name})
    except HamsasError as error:
        refused = str(error)
    report["fitted_config_hash"] = config_hash(fitted) if fitted is not None else None
    report["fitted_config_refused"] = refused
    paths = {"fit.json": folder / "fit.json", "fit.h5": folder / "fit.h5"}
    text = strict_json(report, paths["fit.json"])
    datasets = _datasets(joint, measurements, models)
    require_finite(paths["fit.h5"], {k: v for k, (v, _) in datasets.items()})
    with atomic_path(paths["fit.json"]) as tmp:
        tmp.write_text(text + "\n", encoding="utf-8")
    yaml_text = to_yaml(fitted) if fitted is not None else ""
    if fitted is not None:
        paths["fitted.yaml"] = folder / "fitted.yaml"
        added = effects_added(claimed(joint, verdict).effects)
        header = (f"# fitted by hamsas {__version__} to the {len(measurements)} measurements "
                  f"of {measurements.source} at once; {added}."
                  f"\n# {verdict[1]}\n")
        with atomic_path(paths["fitted.yaml"]) as tmp:
            tmp.write_text(header + yaml_text, encoding="utf-8")
    with atomic_h5(paths["fit.h5"]) as f:
        f.attrs.update(provenance(SCHEMA, SCHEMA_VERSION, config_yaml=yaml_text,
                                  config_hash=report["fitted_config_hash"] or "",
                                  source=measurements.source, kind="joint",
                                  fit_json=json.dumps(json.loads(text)),
                                  time_convention="exp(+i omega t): a lag has negative phase"))
        for k, e in enumerate(measurements.entries):
            f.create_group(f"measurements/{k}").attrs.update(
                file=e.file, dof=e.dof, input=e.input_dof, channel=e.channel)
        for path, (data, units) in datasets.items():
            f.create_dataset(path, data=data).attrs["units"] = units
    return paths
