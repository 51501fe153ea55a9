"""``montecarlo.h5``: schema ``hamsas.montecarlo`` version 1 (docs/output.md), and its reader.

Root attributes: ``schema``, ``schema_version``, ``hamsas_version``, ``config_yaml``,
``config_hash``, ``source``, ``tolerances_yaml`` (the tolerance file's text),
``tolerances_source``, ``seed``, ``sample_block``, ``n_variants``, ``ip_frequency_hz``,
``band_hz``, ``bin_width_db``, ``range_db``, ``modal_condition_limit``, ``status_names``.
Every dataset has a ``units`` attribute. Written atomically, after
:func:`hamsas_cli.io.hdf5.require_finite` has checked every number
(:data:`MONTECARLO_NON_FINITE`: where a NaN or inf has a meaning, in ``non_finite``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import h5py
import numpy as np

from hamsas_cli import dofs
from hamsas_cli.config.parameters import Parameters, config_hash, to_yaml
from hamsas_cli.errors import DataError
from hamsas_cli.io.h5file import atomic_h5
from hamsas_cli.io.hdf5 import NonFinite, mark_non_finite, require_finite
from hamsas_cli.io.provenance import provenance, strings
from hamsas_cli.montecarlo.study import (
    BIN_WIDTH_DB,
    N_BINS,
    RANGE_DB,
    STATUS_NAMES,
    MonteCarloResult,
)
from hamsas_cli.montecarlo.tolerances import SAMPLE_BLOCK, Tolerances
from hamsas_cli.solve.kernel import MODAL_CONDITION_LIMIT
from hamsas_cli.units import COUPLING_FLOOR_DB, amplitude_db

SCHEMA = "hamsas.montecarlo"
SCHEMA_VERSION = 1

_ZERO_PSD = "inf: the table does not move in this DOF (zero PSD), so any requirement is met"
MONTECARLO_NON_FINITE: NonFinite = {
    "bands/transmissibility_db": (("nan", "+inf", "-inf"), "+-inf: the percentile lies "
                                  "beyond +-range_db of nominal (the histogram's overflow or "
                                  "underflow bin); NaN: no variant was solved"),
    "variants/modal_condition": (("nan", "+inf"), "NaN: not computed (a variant not "
                                 "solved); inf: a singular modal basis"),
    "variants/cross_coupling_db": (("nan",), "NaN: a variant not solved"),
    "variants/min_margin": (("+inf",), _ZERO_PSD),
    "variants/band_margin": (("+inf",), _ZERO_PSD),
    "summary/nominal_min_margin": (("+inf",), _ZERO_PSD),
    "summary/nominal_band_margin": (("+inf",), _ZERO_PSD),
}
"""The non-finite values ``montecarlo.h5`` may hold, and their meaning."""


def write_montecarlo(path: str | Path, result: MonteCarloResult, tolerances: Tolerances,
                     params: Parameters, *, seed: int, ip_frequency_hz: float,
                     source: str) -> None:
    """Write a reduced Monte Carlo (bands, histogram, per-variant scalars), atomically.

    Raises
    ------
    ModelError
        A non-finite number where none has a meaning (:data:`MONTECARLO_NON_FINITE`),
        before the file is opened.
    """
    nominal_coupling_db = amplitude_db(result.nominal_cross_coupling, COUPLING_FLOOR_DB)
    require_finite(path, {
        "frequency_hz": result.frequency_hz,
        "tolerances/nominal": [x.nominal for x in tolerances.perturbations],
        "tolerances/width": tolerances.widths, "bands/transmissibility_db": result.band_db,
        "bands/nominal_db": result.nominal_db, "variants/deviations": result.deviations,
        "variants/modal_condition": result.condition, "variants/min_margin": result.min_margin,
        "variants/band_margin": result.band_margin,
        "variants/cross_coupling_db": result.cross_coupling_db,
        "summary/probability_met": result.probability_met,
        "summary/probability_met_band": result.probability_met_band,
        "summary/nominal_min_margin": result.nominal_min_margin,
        "summary/nominal_band_margin": result.nominal_band_margin,
        "summary/nominal_cross_coupling_db": nominal_coupling_db,
        "band_hz (attribute)": result.band_hz,
        "ip_frequency_hz (attribute)": ip_frequency_hz}, MONTECARLO_NON_FINITE)
    with atomic_h5(path) as f:
        f.attrs.update(provenance(
            SCHEMA, SCHEMA_VERSION, config_yaml=to_yaml(params),
            config_hash=config_hash(params), source=source,
            tolerances_yaml=tolerances.text, tolerances_source=tolerances.source, seed=seed,
            sample_block=SAMPLE_BLOCK, n_variants=result.n_variants,
            ip_frequency_hz=ip_frequency_hz, band_hz=list(result.band_hz),
            bin_width_db=BIN_WIDTH_DB, range_db=RANGE_DB,
            modal_condition_limit=MODAL_CONDITION_LIMIT, status_names=list(STATUS_NAMES)))

        def put(group: h5py.Group | h5py.File, name: str, data: Any, units: str,
                **attrs: Any) -> None:
            compression = "gzip" if np.ndim(data) >= 2 else None
            ds = group.create_dataset(name, data=data, compression=compression)
            ds.attrs["units"] = units
            ds.attrs.update(attrs)

        put(f, "frequency_hz", result.frequency_hz, "Hz")
        put(f, "table_dofs", strings(list(dofs.TABLE_DOFS)), "")
        k = f.create_group("tolerances")
        put(k, "keys", strings(list(result.keys)), "")
        put(k, "nominal", np.array([p.nominal for p in tolerances.perturbations]),
            "config units of each key (kg, kg m^2, m, 1)")
        put(k, "width", tolerances.widths, "config units of each key",
            meaning="standard deviation (normal) or half-width (uniform), absolute")
        put(k, "distribution", strings([p.distribution for p in tolerances.perturbations]),
            "")
        b = f.create_group("bands")
        put(b, "percentiles", np.array(result.percentiles), "%")
        put(b, "transmissibility_db", result.band_db, "dB (20 log10 |T_ii|)",
            axes="percentile, frequency, table DOF (diagonal element)")
        put(b, "nominal_db", result.nominal_db, "dB (20 log10 |T_ii|)",
            axes="frequency, table DOF")
        put(b, "histogram", result.histogram.counts, "counts (variants)",
            axes="table DOF, frequency, bin", offset=result.histogram.offset, bins=(
                "column c holds global bin k = offset + c; bin 0: deviation from nominal "
                "below -range_db; bin k (1..n_bins-2): [-range_db + (k-1) bin_width_db, "
                "-range_db + k bin_width_db) dB; bin n_bins-1: above +range_db; the "
                "bins outside the stored columns are empty"), n_bins=N_BINS)
        v = f.create_group("variants")
        put(v, "deviations", result.deviations, "config units of each key (see "
            "tolerances/keys)", axes="variant, key")
        put(v, "status", result.status, "", meaning="index into the root attribute "
            "status_names: modal, direct (ill-conditioned modal basis), unstable "
            "(stiffness not positive definite), singular (an undamped mode on the grid)")
        put(v, "modal_condition", result.condition, "1",
            meaning="Frobenius cond(V) of the modal basis (>= the 2-norm one)")
        put(v, "min_margin", result.min_margin, "1 (requirement / table ASD, minimum over "
            "the grid; 0: not solved)", axes="variant, table DOF")
        put(v, "band_margin", result.band_margin, "1 (the same, minimum in band_hz)",
            axes="variant, table DOF")
        put(v, "cross_coupling_db", result.cross_coupling_db, "dB (max over the grid of "
            "|T_ij| / |T_jj|, lever arm for mixed pairs; -300: zero; NaN: not solved)",
            axes="variant, table DOF i (output), ground DOF j (input)")
        s = f.create_group("summary")
        put(s, "probability_met", result.probability_met, "1 (fraction of all variants "
            "with margin >= 1 over the grid)")
        put(s, "probability_met_band", result.probability_met_band, "1 (the same in "
            "band_hz)")
        put(s, "nominal_min_margin", result.nominal_min_margin, "1")
        put(s, "nominal_band_margin", result.nominal_band_margin, "1")
        put(s, "nominal_cross_coupling_db", nominal_coupling_db, "dB (-300: zero)")
        mark_non_finite(f, MONTECARLO_NON_FINITE)


def read_montecarlo(path: str | Path) -> dict[str, Any]:
    """Read a ``montecarlo.h5`` back: attributes and every dataset by its path."""
    try:
        f = h5py.File(path, "r")
    except OSError as exc:
        raise DataError(f"{path}: cannot open as HDF5 ({exc})") from None
    with f:
        if f.attrs.get("schema") != SCHEMA:
            raise DataError(f"{path}: schema {f.attrs.get('schema')!r}, expected {SCHEMA!r}")
        version = int(f.attrs["schema_version"])
        if version != SCHEMA_VERSION:
            raise DataError(f"{path}: schema_version {version}: this hamsas reads version "
                            f"{SCHEMA_VERSION}")
        out: dict[str, Any] = {"attrs": dict(f.attrs)}

        def visit(name: str, obj: Any) -> None:
            if isinstance(obj, h5py.Dataset):
                data = obj[()]
                if obj.dtype.kind == "O":
                    data = np.array([x.decode() if isinstance(x, bytes) else x for x in data])
                out[name] = data

        f.visititems(visit)
    return out
