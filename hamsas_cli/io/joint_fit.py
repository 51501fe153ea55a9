"""Files out of ``hamsas fit SET.yaml`` for a set fitted jointly: fit.json and fitted.yaml.

``fit.json`` (schema ``hamsas.fit``, ``"kind": "joint"``; keys in docs/fitting.md,
"Measurement sets"): the set's ``verdict`` and ``reason``; ``measurements``, one entry each
(file, dof, input, channel, points, noise scale, its errors and residual bands against the
one model, its likely input mistakes); the one set of ``parameters``; the whole model's
scores; the ``disagreements`` of the files' single fits; the effects claimed and every
candidate tried. ``fitted.yaml``: the config with the jointly fitted knobs and effects,
named after the set.
Written atomically; a fitted model that is no valid config writes no fitted.yaml and says
why in ``fitted_config_refused``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from hamsas_cli.config.parameters import config_hash, to_yaml
from hamsas_cli.errors import HamsasError
from hamsas_cli.fit.joint import JointFit
from hamsas_cli.fit.measurement import MeasurementSet
from hamsas_cli.fit.modelfit import ModelFit
from hamsas_cli.fit.set_verdict import Disagreement
from hamsas_cli.io.atomic import atomic_path
from hamsas_cli.io.fit import SCHEMA, SCHEMA_VERSION, model_report, parameters_report
from hamsas_cli.io.reports import strict_json
from hamsas_cli.version import __version__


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
        "effects": [e.kind for e in joint.fit.effects],
        "effect_labels": list(joint.fit.effect_labels),
        "partial_effects": (list(joint.fit.effect_labels)
                            if verdict[0] == "unexplained_residual" else []),
        "model_forms": [],
        "measurements": [
            {"file": e.file, "path": e.path, "dof": e.dof, "input": e.input_dof,
             "channel": e.channel, "points": len(e.measurement), "noise_scale": scale,
             **{k: v for k, v in model_report(fit).items() if k != "parameters"}, **note}
            for e, fit, scale, note in zip(measurements.entries, fits, joint.noise_scales,
                                           notes, strict=True)],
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


def write_joint_fit(folder: str | Path, joint: JointFit, measurements: MeasurementSet,
                    fits: Sequence[ModelFit], verdict: tuple[str, str], name: str,
                    notes: Sequence[Mapping[str, Any]], apart: Sequence[Disagreement] = (),
                    extra: Mapping[str, Any] | None = None) -> dict[str, Path]:
    """Write fit.json and fitted.yaml (named ``name``) into ``folder``; their paths
    (``extra``: more top-level keys of fit.json, ``plausibility_warning`` ...)."""
    folder = Path(folder)
    report = joint_report(joint, measurements, fits, verdict, notes, apart) | dict(extra or {})
    try:
        fitted, refused = joint.fit.model.config().model_copy(update={"name": name}), None
    except HamsasError as error:
        fitted, refused = None, str(error)
    report["fitted_config_hash"] = config_hash(fitted) if fitted is not None else None
    report["fitted_config_refused"] = refused
    paths = {"fit.json": folder / "fit.json"}
    text = strict_json(report, paths["fit.json"])
    with atomic_path(paths["fit.json"]) as tmp:
        tmp.write_text(text + "\n", encoding="utf-8")
    if fitted is not None:
        paths["fitted.yaml"] = folder / "fitted.yaml"
        header = (f"# fitted by hamsas {__version__} to the {len(measurements)} measurements "
                  f"of {measurements.source} at once; effects added: "
                  f"{', '.join(joint.fit.effect_labels) or 'none'}.\n# {verdict[1]}\n")
        with atomic_path(paths["fitted.yaml"]) as tmp:
            tmp.write_text(header + to_yaml(fitted), encoding="utf-8")
    return paths
