"""The study reports' files: ``tune.json`` with ``tuned.yaml``, and ``damp.json``.

``tune.json`` (one per IP variant): ``variant``, ``ip_frequency_hz``, ``how``, ``free``
(mass or position), ``unit`` (kg or m), ``value`` (the tuned counterweight), ``notch_hz``
(null: none), ``coupled_mode_hz_before``, ``coupled_mode_hz_after``, and the x numbers of
``before``, ``after`` and ``mistuned`` (``"-1%"``, ``"+1%"``): ``t_x_at_mode_db``,
``peak_t_x_db_0.8_1.5hz``, ``min_margin_x_0.8_1.5hz``, ``min_margin_x``, ``rms_x_m``.

``damp.json`` (one per IP variant): the loop's settings and margins, and ``open`` /
``closed`` pairs of the x numbers (docs/output.md). Written atomically.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

from hamsas_cli.config.parameters import to_yaml
from hamsas_cli.io.atomic import atomic_path
from hamsas_cli.studies.damp import DampReport, DampVariant, OpenClosed
from hamsas_cli.studies.tune import TuneCase, TuneVariant


def tune_case_dict(case: TuneCase) -> dict[str, float]:
    """The x numbers of one case, as ``tune.json`` holds them."""
    return {"t_x_at_mode_db": case.t_x_at_mode_db,
            "peak_t_x_db_0.8_1.5hz": case.peak_t_x_db_note_band,
            "min_margin_x_0.8_1.5hz": case.min_margin_x_note_band,
            "min_margin_x": case.min_margin_x,
            "rms_x_m": case.rms_x_m}


def tune_dict(v: TuneVariant) -> dict[str, Any]:
    """The content of one variant's ``tune.json``."""
    return {
        "variant": v.variant, "ip_frequency_hz": v.ip_frequency_hz, "how": v.how,
        "free": v.free, "unit": v.unit, "value": v.value,
        "notch_hz": v.notch_hz,
        "coupled_mode_hz_before": v.coupled_mode_hz_before,
        "coupled_mode_hz_after": v.coupled_mode_hz_after,
        "before": tune_case_dict(v.before), "after": tune_case_dict(v.after),
        "mistuned": {f"{s:+d}%": tune_case_dict(c)
                     for s, c in zip(v.mistuning_pct, v.mistuned, strict=True)},
    }


def write_tune(folder: str | Path, v: TuneVariant, source: str) -> None:
    """Write ``<folder>/tuned.yaml`` (the tuned config, loadable) and ``tune.json``."""
    folder = Path(folder)
    with atomic_path(folder / "tuned.yaml") as tmp:
        tmp.write_text(f"# hamsas tune: {v.how}; from {source}\n" + to_yaml(v.after.params))
    with atomic_path(folder / "tune.json") as tmp:
        tmp.write_text(json.dumps(tune_dict(v), indent=2))


def _pair(x: OpenClosed) -> dict[str, float]:
    return {"open": x.open, "closed": x.closed}


def damp_dict(report: DampReport, v: DampVariant) -> dict[str, Any]:
    """The content of one variant's ``damp.json``."""
    loop = v.loop
    return {
        "variant": v.variant, "sensor": report.sensor, "gain_n_s_m": report.gain_n_s_m,
        "highpass_hz": report.highpass_hz, "lowpass_hz": report.lowpass_hz,
        "stable": loop.stable, "gain_margin": loop.gain_margin,
        "gain_reduction_margin": (loop.gain_reduction_margin
                                  if math.isfinite(loop.gain_reduction_margin) else None),
        "phase_margin_deg": loop.phase_margin_deg, "crossover_hz": loop.crossover_hz,
        "peak_t_x_db_0.8_1.5hz": _pair(v.peak_t_x_db_note_band),
        "min_margin_x_0.8_1.5hz": _pair(v.min_margin_x_note_band),
        "min_margin_x": _pair(v.min_margin_x),
        "rms_x_m": _pair(v.rms_x_m),
        "sensor_noise_rms_x_m": v.sensor_noise_rms_x_m,
        "bands_closed": [vars(b) for b in v.budget_closed_x.bands],
    }


def write_damp(folder: str | Path, report: DampReport, v: DampVariant) -> None:
    """Write ``<folder>/damp.json``."""
    with atomic_path(Path(folder) / "damp.json") as tmp:
        tmp.write_text(json.dumps(damp_dict(report, v), indent=2, default=float))
