"""The study reports' files: ``tune.json`` with ``tuned.yaml``, and ``damp.json``.

``tune.json`` (one per IP variant): ``variant``, ``ip_frequency_hz``, ``how``, ``free``
(mass or position), ``unit`` (kg or m), ``value`` (the tuned counterweight), ``notch_hz``
(null: none), ``coupled_mode_hz_before``, ``coupled_mode_hz_after``, and the x numbers of
``before``, ``after`` and ``mistuned`` (``"-1%"``, ``"+1%"``): ``t_x_at_mode_db``,
``peak_t_x_db_0.8_1.5hz``, ``min_margin_x_0.8_1.5hz``, ``min_margin_x``, ``rms_x_m``.

``damp.json`` (one per IP variant): the loop's settings and margins, and ``open`` /
``closed`` pairs of the x numbers (docs/output.md). Written atomically.

Strict JSON (:func:`strict_json`): no ``NaN`` or ``Infinity`` token is ever written. A
non-finite number is ``null`` only where its meaning is documented (``damp.json``'s
``notes``: no crossover); anywhere else the file is refused in one line naming the key.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from hamsas_cli.config.parameters import to_yaml
from hamsas_cli.errors import ModelError
from hamsas_cli.io.atomic import atomic_path
from hamsas_cli.studies.damp import DampReport, DampVariant, OpenClosed
from hamsas_cli.studies.tune import TuneCase, TuneVariant


def _plain(value: Any, where: str, nulls: Mapping[str, str], path: str | Path) -> Any:
    """``value`` in JSON types; a non-finite number null at a key of ``nulls``, else an
    error."""
    if isinstance(value, Mapping):
        return {str(k): _plain(v, f"{where}.{k}" if where else str(k), nulls, path)
                for k, v in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [_plain(v, f"{where}[{i}]", nulls, path) for i, v in enumerate(value)]
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        if math.isfinite(value):
            return float(value)
        if where in nulls:
            return None
        raise ModelError(f"{path}: {where} = {float(value)}: expected a finite number; "
                         "nothing was written")
    return value


def strict_json(document: Mapping[str, Any], path: str | Path,
                nulls: Mapping[str, str] | None = None) -> str:
    """``document`` as strict JSON text (``allow_nan=False``: parsers that follow RFC 8259
    read it).

    Parameters
    ----------
    document : mapping
        The content (numpy scalars and arrays are unpacked).
    path : str or Path
        The file it is for (named in the error).
    nulls : mapping of str to str
        Key paths (``"a.b"``, ``"a[0]"``) where a NaN or infinity is written as ``null``,
        with what that means (documented in the file's schema).

    Raises
    ------
    ModelError
        One line naming the key of any other non-finite number, before anything is
        written.
    """
    clean = _plain(document, "", nulls or {}, path)
    return json.dumps(clean, indent=2, allow_nan=False)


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
    text = strict_json(tune_dict(v), folder / "tune.json")  # refused before either is written
    with atomic_path(folder / "tuned.yaml") as tmp:
        tmp.write_text(f"# hamsas tune: {v.how}; from {source}\n" + to_yaml(v.after.params))
    with atomic_path(folder / "tune.json") as tmp:
        tmp.write_text(text)


def _pair(x: OpenClosed) -> dict[str, float]:
    return {"open": x.open, "closed": x.closed}


DAMP_NULLS = {
    "gain_margin": "null: no phase crossing (-180 deg) on the grid with |L| < 1, so no "
                   "gain increase reaches -1",
    "gain_reduction_margin": "null: no phase crossing with |L| > 1 (the loop is not "
                             "conditionally stable)",
    "phase_margin_deg": "null: no crossover, |L| never crosses 1 on the grid (|L| < 1 "
                        "everywhere when max_loop_gain < 1)",
    "crossover_hz": "null: no crossover, |L| never crosses 1 on the grid (|L| < 1 "
                    "everywhere when max_loop_gain < 1)",
}
"""The keys of ``damp.json`` that may be null, and what null means there."""


def damp_dict(report: DampReport, v: DampVariant) -> dict[str, Any]:
    """The content of one variant's ``damp.json`` (non-finite values still in it)."""
    loop = v.loop
    return {
        "variant": v.variant, "sensor": report.sensor, "gain_n_s_m": report.gain_n_s_m,
        "highpass_hz": report.highpass_hz, "lowpass_hz": report.lowpass_hz,
        "stable": loop.stable, "gain_margin": loop.gain_margin,
        "gain_reduction_margin": loop.gain_reduction_margin,
        "phase_margin_deg": loop.phase_margin_deg, "crossover_hz": loop.crossover_hz,
        "max_loop_gain": float(np.abs(loop.loop_gain).max()),
        "notes": DAMP_NULLS,
        "peak_t_x_db_0.8_1.5hz": _pair(v.peak_t_x_db_note_band),
        "min_margin_x_0.8_1.5hz": _pair(v.min_margin_x_note_band),
        "min_margin_x": _pair(v.min_margin_x),
        "rms_x_m": _pair(v.rms_x_m),
        "sensor_noise_rms_x_m": v.sensor_noise_rms_x_m,
        "bands_closed": [vars(b) for b in v.budget_closed_x.bands],
    }


def write_damp(folder: str | Path, report: DampReport, v: DampVariant) -> None:
    """Write ``<folder>/damp.json`` (strict JSON; :data:`DAMP_NULLS` may be null)."""
    path = Path(folder) / "damp.json"
    text = strict_json(damp_dict(report, v), path, DAMP_NULLS)
    with atomic_path(path) as tmp:
        tmp.write_text(text)
