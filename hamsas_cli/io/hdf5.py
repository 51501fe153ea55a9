"""Files out: HDF5 results (versioned schemas), written through io.atomic.

Schema ``hamsas.transmissibility`` version 1 (docs/output.md): root attributes
``schema``, ``schema_version``, ``hamsas_version``, ``variant``, ``ip_frequency_hz``,
``time_convention``, ``solver``, ``config_yaml``, ``config_hash``, ``input_hash``,
``source``; datasets ``frequency_hz``, ``transmissibility``, ``output_dofs``,
``input_dofs``, ``dof_units``, group ``model`` (matrices and coordinates) and group
``modes``; group ``gwpy`` (the diagonal as gwpy FrequencySeries).

The attribute contract of every hamsas file written here (docs/output.md, "For other
tools"): every dataset outside ``gwpy/`` has ``units``, an astropy-parsable unit string
(or, where entries differ, an array of them broadcasting to the trailing axes), prose in
``description``; ``frequency_hz`` is an HDF5 dimension scale attached to axis 0 of every
dataset on the grid. The datasets under ``gwpy/`` carry exactly what
``gwpy.frequencyseries.FrequencySeries.read`` passes to the constructor (``unit``,
``xunit``, ``xindex``, ``x0``, ``name``) and nothing else: gwpy hands *every* attribute to
the constructor, so ``units``, ``description`` or a dimension scale would make it fail.
Strings are variable-length UTF-8.

No file holds a NaN or an infinity by accident (docs/output.md, "Non-finite values"): every
writer passes its numeric datasets to :func:`require_finite` before it opens the file,
and the few datasets where a non-finite value has a meaning (a lossless mode's Q = inf)
say so in a ``non_finite`` attribute.
"""

from __future__ import annotations

import hashlib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, fields
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from hamsas_cli import dofs
from hamsas_cli.errors import DataError, ModelError
from hamsas_cli.io.atomic import atomic_path
from hamsas_cli.io.h5file import atomic_h5, created_h5
from hamsas_cli.io.provenance import provenance, strings
from hamsas_cli.model.assembly import Model
from hamsas_cli.noise.budget import DofBudget
from hamsas_cli.noise.ground import NoiseInputs
from hamsas_cli.solve.modes import Mode
from hamsas_cli.solve.statespace import ERROR_COVERS, Approximation, StateSpace
from hamsas_cli.solve.transmissibility import Transmissibility
from hamsas_cli.units import key_unit

if TYPE_CHECKING:
    import h5py

SCHEMA = "hamsas.transmissibility"
SCHEMA_VERSION = 1
TIME_CONVENTION = "exp(+i omega t): a lag has negative phase (python-control, scipy, DTT)"


NonFinite = Mapping[str, tuple[tuple[str, ...], str]]
"""Dataset name -> (the non-finite values it may hold, of ``"nan"``, ``"+inf"``,
``"-inf"``; what they mean), as :func:`require_finite` takes it."""


def _kinds(values: np.ndarray) -> dict[str, np.ndarray]:
    """Masks of the non-finite ``values`` by kind (complex: NaN if either part is)."""
    parts = (values.real, values.imag) if np.iscomplexobj(values) else (values,)
    nan = np.logical_or.reduce([np.isnan(x) for x in parts])
    plus = ~nan & np.logical_or.reduce([x == np.inf for x in parts])
    return {"nan": nan, "+inf": plus, "-inf": ~nan & ~plus}


def require_finite(path: str | Path, datasets: Mapping[str, object],
                   allowed: NonFinite | None = None) -> None:
    """Refuse a file, before any of it is written, whose numbers are not all finite.

    Parameters
    ----------
    path : str or Path
        The file (named in the error).
    datasets : mapping of str to array_like
        Every numeric dataset (and numeric attribute) the file will hold, by name;
        strings and integers pass.
    allowed : mapping
        The datasets that may hold some non-finite values (:data:`NonFinite`).

    Raises
    ------
    ModelError
        One line: ``out/noise.h5: budget/x/total = nan at index (12,) (3 non-finite
        values): expected finite numbers; nothing was written``.
    """
    allowed = allowed or {}
    for name, data in datasets.items():
        a = np.asarray(data)
        if a.dtype.kind not in "fc":
            continue
        with np.errstate(all="ignore"):
            total = a.sum()  # finite: every entry is (no copy); else look closer
        if np.isfinite(total):
            continue
        flat = a.ravel()
        bad = np.flatnonzero(~np.isfinite(flat))
        kinds, meaning = allowed.get(name, ((), ""))
        ok = np.zeros(bad.size, bool)
        for kind, mask in _kinds(flat[bad]).items():  # three kinds
            ok |= mask & (kind in kinds)
        wrong = bad[~ok]
        if wrong.size:
            where = tuple(int(i) for i in np.unravel_index(wrong[0], a.shape))
            permitted = f" ({meaning})" if kinds else ""
            raise ModelError(
                f"{path}: {name} = {flat[wrong[0]].item()} at index {where} ({wrong.size} "
                f"non-finite value{'s' if wrong.size > 1 else ''}): expected finite numbers"
                f"{permitted}; nothing was written")


def mark_non_finite(f: h5py.File, allowed: NonFinite) -> None:
    """The ``non_finite`` attribute (what a NaN or inf means there) of each allowed dataset."""
    for name, (_, meaning) in allowed.items():
        if name in f:
            f[name].attrs["non_finite"] = meaning


def input_hash(config_hash: str, variant: str, frequency_hz: np.ndarray) -> str:
    """SHA-256 over everything a result depends on: config, variant, frequency grid."""
    h = hashlib.sha256()
    h.update(config_hash.encode())
    h.update(variant.encode())
    h.update(np.ascontiguousarray(frequency_hz, dtype=float).tobytes())
    return h.hexdigest()


GWPY_GROUP = "gwpy"
"""Group of the datasets that follow gwpy's FrequencySeries contract (and only it)."""

DENSE_ATTRIBUTES_ABOVE = 4000
"""Grids longer than this [points] are written in the HDF5 1.8 format (``libver='v108'``):
an ``xindex`` attribute above 64 KiB needs its dense attribute storage."""

#: Unit of an entry (row unit, column unit) of each model matrix: generalised force per
#: coordinate (stiffness), per velocity (damping), per acceleration (mass); rad kept.
_MATRIX_ENTRY_UNITS = {
    "mass": {("m", "m"): "kg", ("m", "rad"): "kg m/rad", ("rad", "m"): "kg m",
             ("rad", "rad"): "kg m^2/rad"},
    "stiffness": {("m", "m"): "N/m", ("m", "rad"): "N/rad", ("rad", "m"): "N",
                  ("rad", "rad"): "N m/rad"},
    "damping": {("m", "m"): "N s/m", ("m", "rad"): "N s/rad", ("rad", "m"): "N s",
                ("rad", "rad"): "N m s/rad"},
}

#: Unit of a config key from its name's suffix (the config puts the SI unit in each key
#: name; a key without one is dimensionless). Longest suffixes first.
def _units(obj: h5py.HLObject, units: str | Sequence[object], description: str = "") -> None:
    """``units`` (an astropy unit string, or an array of them) and ``description``."""
    obj.attrs["units"] = units if isinstance(units, str) else strings(units)
    if description:
        obj.attrs["description"] = description


def _libver(n_points: int) -> str | tuple[str, str]:
    """HDF5 format bounds for a file whose gwpy datasets carry an ``xindex`` of n points."""
    return ("v108", "latest") if n_points > DENSE_ATTRIBUTES_ABOVE else "earliest"


def _frequency_axis(f: h5py.Group, frequency_hz: np.ndarray) -> h5py.Dataset:
    """The ``frequency_hz`` dataset of ``f`` (a file's root or a group), made the dimension
    scale ``frequency``."""
    ds = f.create_dataset("frequency_hz", data=frequency_hz)
    _units(ds, "Hz")
    ds.make_scale("frequency")
    return ds


def _on_grid(ds: h5py.Dataset, scale: h5py.Dataset) -> h5py.Dataset:
    """Attach the frequency scale to axis 0 of ``ds``."""
    ds.dims[0].attach_scale(scale)
    ds.dims[0].label = "frequency"
    return ds


def _gwpy_series(group: h5py.Group, key: str, values: np.ndarray, unit: str,
                 frequency_hz: np.ndarray, name: str) -> None:
    """A dataset gwpy's ``FrequencySeries.read(path, path=...)`` reads: only its attributes.

    What gwpy 4.1 writes for a FrequencySeries on an irregular grid (``unit``, ``name``,
    ``x0``, ``xindex``), plus ``xunit``, which its reader accepts (it writes it on a
    regular grid). No ``units``, no dimension scale: gwpy passes every attribute to the
    constructor, which refuses unknown ones.
    """
    ds = group.create_dataset(key, data=values)
    ds.attrs["unit"] = unit
    ds.attrs["xunit"] = "Hz"
    ds.attrs["x0"] = float(frequency_hz[0])
    ds.attrs["xindex"] = np.asarray(frequency_hz, dtype=float)
    ds.attrs["name"] = name


TRANSMISSIBILITY_NON_FINITE: NonFinite = {
    "modes/quality_factor": (("+inf", "nan"), "inf: a lossless mode; NaN: undefined, a mode "
                             "without positive modal stiffness (hamsas warns, naming it)"),
}
"""The non-finite values ``transmissibility.h5`` may hold, and their meaning."""


REFINED_GROUP = "resonance_refined"
"""The group of ``transmissibility.h5`` holding the curve the figures draw."""


def _transmissibility_dataset(group: h5py.Group, result: Transmissibility, what: str
                              ) -> h5py.Dataset:
    """``transmissibility`` (units per entry) on its own ``frequency_hz`` scale in
    ``group``."""
    scale = _frequency_axis(group, result.frequency_hz)
    t = group.create_dataset("transmissibility", data=result.values, compression="gzip")
    _units(t, [[f"{dofs.unit(o)}/{dofs.unit(i)}" for i in result.inputs]
               for o in result.outputs],
           f"{what}; entry [k, i, j] in units[i, j]: m/m (translations), rad/rad "
           "(rotations), m/rad or rad/m (mixed pairs)")
    t.attrs["axes"] = "frequency, output (table DOF), input (ground DOF)"
    return _on_grid(t, scale)


def _write_model(g: h5py.Group, model: Model) -> None:
    """The model's coordinates, matrices (units per entry) and output map into ``g``."""
    coord_units = [dofs.unit(c) for c in model.coordinates]
    g.attrs["n_free"] = model.n_free
    _units(g.create_dataset("coordinates", data=strings(model.coordinates)), "")
    _units(g.create_dataset("coordinate_units", data=strings(coord_units)), "")
    for name, kind, matrix in (("mass_matrix", "mass", model.mass),
                               ("stiffness_matrix", "stiffness", model.stiffness),
                               ("damping_matrix", "damping", model.damping),
                               ("loss_stiffness_matrix", "stiffness", model.loss)):
        table = _MATRIX_ENTRY_UNITS[kind]
        _units(g.create_dataset(name, data=matrix),
               [[table[(r, c)] for c in coord_units] for r in coord_units],
               f"{kind} matrix over all coordinates: entry (i, j) in units[i, j], "
               "generalised force of coordinate i (N or N m) per coordinate j "
               + {"mass": "acceleration", "stiffness": "displacement",
                  "damping": "velocity"}[kind])
    _units(g.create_dataset("output_map", data=model.output),
           [[f"{dofs.unit(r)}/{c}" for c in coord_units] for r in dofs.TABLE_DOFS],
           "table motion (x y z rx ry rz) from the coordinates")


def _write_modes(m: h5py.Group, mode_list: list[Mode]) -> None:
    """Each mode's frequency, quality factor and dominant DOF into ``m``."""
    _units(m.create_dataset("frequency_hz", data=[x.frequency_hz for x in mode_list]),
           "Hz", "undamped natural frequency of each mode")
    _units(m.create_dataset("quality_factor", data=[x.quality_factor for x in mode_list]),
           "", "modal quality factor (inf: lossless)")
    _units(m.create_dataset("dominant_dof", data=strings([x.dominant_dof
                                                        for x in mode_list])), "")


def write_transmissibility(
    path: str | Path,
    result: Transmissibility,
    model: Model,
    mode_list: list[Mode],
    *,
    variant: str,
    ip_frequency_hz: float,
    config_yaml: str,
    config_hash: str,
    source: str,
    refined: Transmissibility | None = None,
) -> None:
    """Write one variant's transmissibility, model and modes to HDF5, atomically.

    Units per entry (``units`` arrays): ``transmissibility`` ``[i, j]`` in output unit per
    input unit (``m/m``, ``rad/rad``, mixed pairs ``m/rad``, ``rad/m``); the model
    matrices in generalised force (N, N m) per coordinate, velocity or acceleration.
    ``gwpy/<dof>``: the diagonal ``T[dof, dof]`` as a gwpy FrequencySeries (complex).
    ``refined``, if given, is the same transmissibility on the grid plus each mode's
    resonance and half-power points (what the figures draw, every peak at its height):
    the group ``resonance_refined/`` with its own ``frequency_hz`` scale.
    """
    refined_data = {} if refined is None else {
        f"{REFINED_GROUP}/frequency_hz": refined.frequency_hz,
        f"{REFINED_GROUP}/transmissibility": refined.values}
    require_finite(path, {
        **refined_data,
        "frequency_hz": result.frequency_hz, "transmissibility": result.values,
        "model/mass_matrix": model.mass, "model/stiffness_matrix": model.stiffness,
        "model/damping_matrix": model.damping, "model/loss_stiffness_matrix": model.loss,
        "model/output_map": model.output,
        "modes/frequency_hz": [x.frequency_hz for x in mode_list],
        "modes/quality_factor": [x.quality_factor for x in mode_list],
        "ip_frequency_hz (attribute)": ip_frequency_hz}, TRANSMISSIBILITY_NON_FINITE)
    with atomic_h5(path, libver=_libver(len(result.frequency_hz))) as f:
        f.attrs.update(provenance(
            SCHEMA, SCHEMA_VERSION, config_yaml=config_yaml, config_hash=config_hash,
            source=source, variant=variant, ip_frequency_hz=ip_frequency_hz,
            time_convention=TIME_CONVENTION, solver=result.solver,
            input_hash=input_hash(config_hash, variant, result.frequency_hz)))
        t = _transmissibility_dataset(f, result, "ground-to-table transmissibility")
        for axis, (name, values) in enumerate((("output_dofs", result.outputs),
                                               ("input_dofs", result.inputs)), start=1):
            names = f.create_dataset(name, data=strings(values))
            _units(names, "")
            names.make_scale(name.removesuffix("_dofs"))
            t.dims[axis].attach_scale(names)
            t.dims[axis].label = name.removesuffix("_dofs")
        if refined is not None:
            _transmissibility_dataset(
                f.create_group(REFINED_GROUP), refined, "the ground-to-table "
                "transmissibility on frequency_hz plus each mode's resonance and half-power "
                "points, every peak at its height (what the figures draw)")
        _units(f.create_dataset("dof_units", data=strings(
            [dofs.transmissibility_unit(d) for d in result.outputs])), "",
            "unit of the diagonal element of each output DOF")
        _write_model(f.create_group("model"), model)
        _write_modes(f.create_group("modes"), mode_list)
        mark_non_finite(f, TRANSMISSIBILITY_NON_FINITE)
        gw = f.create_group(GWPY_GROUP)
        for dof in result.outputs:
            if dof in result.inputs:
                _gwpy_series(gw, dof, result.element(dof, dof),
                             dofs.transmissibility_unit(dof), result.frequency_hz,
                             f"T {dof} from ground {dof} ({variant})")


@dataclass(frozen=True)
class StoredTransmissibility:
    """What :func:`read_transmissibility` returns."""

    result: Transmissibility
    attrs: dict[str, object]
    mass: np.ndarray
    stiffness: np.ndarray
    damping: np.ndarray
    loss: np.ndarray
    coordinates: tuple[str, ...]


def read_transmissibility(path: str | Path) -> StoredTransmissibility:
    """Read a ``transmissibility.h5`` written by hamsas (dispatching on the schema version)."""
    import h5py  # loads late (start-up: benchmarks/bench_startup.py)

    path = Path(path)
    try:
        f = h5py.File(path, "r")
    except (OSError, FileNotFoundError):
        raise DataError(f"{path}: cannot open as HDF5 (expected a hamsas result file)") from None
    with f:
        if f.attrs.get("schema") != SCHEMA:
            raise DataError(f"{path}: schema = {f.attrs.get('schema')!r}, expected {SCHEMA!r}")
        version = int(f.attrs["schema_version"])
        if version != 1:
            raise DataError(f"{path}: schema_version = {version}, this hamsas reads 1")

        def names(key: str) -> tuple[str, ...]:
            return tuple(f[key].asstr()[()])

        result = Transmissibility(
            f["frequency_hz"][()], f["transmissibility"][()], names("output_dofs"),
            names("input_dofs"), str(f.attrs["solver"]),
        )
        g = f["model"]
        return StoredTransmissibility(
            result, dict(f.attrs), g["mass_matrix"][()], g["stiffness_matrix"][()],
            g["damping_matrix"][()], g["loss_stiffness_matrix"][()], names("model/coordinates"),
        )


NOISE_SCHEMA = "hamsas.noise"
NOISE_SCHEMA_VERSION = 1

NOISE_NON_FINITE: NonFinite = {
    "ground/phase_velocity_m_s": (("nan",), "NaN: outside the phase-velocity table (no tilt "
                                  "or yaw is made there)"),
    **{f"budget/{dof}/margin": (("+inf",), "inf: the table does not move in this DOF at "
                                "that frequency (zero PSD), so any requirement is met")
       for dof in dofs.TABLE_DOFS},
}
"""The non-finite values ``noise.h5`` may hold, and their meaning."""


def write_noise(
    path: str | Path,
    budgets: dict[str, DofBudget],
    inputs: NoiseInputs,
    *,
    variant: str,
    ip_frequency_hz: float,
    settings_text: str,
    config_yaml: str,
    config_hash: str,
    source: str,
) -> None:
    """Write one variant's noise budget to HDF5 (schema ``hamsas.noise`` v1), atomically.

    Layout (docs/output.md): ``frequency_hz``; ``ground/<dof>`` ground PSD;
    ``budget/<dof>/{total, requirement, margin, cumulative_rms}`` and
    ``budget/<dof>/terms/<ground dof>`` (PSD from each ground DOF); violation bands as
    ``budget/<dof>/bands`` rows ``(start_hz, stop_hz, worst_factor, worst_frequency_hz)``.
    PSDs are in unit^2/Hz, the requirement as a PSD too, so every curve adds.
    ``gwpy/{asd, requirement_asd, ground_asd}/<dof>``: the table ASD, the requirement and
    the ground ASD of each DOF as gwpy FrequencySeries [unit/Hz^(1/2)].
    """
    f_hz = inputs.frequency_hz
    with np.errstate(over="ignore", divide="ignore"):  # an overflow is what is looked for
        numbers: dict[str, object] = {
            "frequency_hz": f_hz, "ground/<dof>": inputs.ground_asd**2,
            "ground/phase_velocity_m_s": inputs.phase_velocity_m_s,
            "ip_frequency_hz (attribute)": ip_frequency_hz}
        for dof, b in budgets.items():
            numbers.update({f"budget/{dof}/{name}": values for name, values in (
                ("total", b.filtered_asd**2), ("requirement", b.requirement_asd**2),
                ("margin", b.margin), ("cumulative_rms", b.cumulative_rms),
                ("terms", b.contributions_psd), ("rms (attribute)", b.cumulative_rms[0]),
                ("bands", [(x.start_hz, x.stop_hz, x.worst_factor, x.worst_frequency_hz)
                           for x in b.bands]))})
    require_finite(path, numbers, NOISE_NON_FINITE)
    with atomic_h5(path, libver=_libver(len(f_hz))) as f:
        f.attrs.update(provenance(
            NOISE_SCHEMA, NOISE_SCHEMA_VERSION, config_yaml=config_yaml,
            config_hash=config_hash, source=source, variant=variant,
            ip_frequency_hz=ip_frequency_hz, noise_settings=settings_text,
            input_hash=input_hash(config_hash, variant, f_hz),
            ground_inputs="incoherent: total PSD = sum over ground DOFs of |T_ij|^2 S_j",
            **{f"source_{k}": v for k, v in inputs.sources.items()}))
        scale = _frequency_axis(f, f_hz)
        g = f.create_group("ground")
        for j, dof in enumerate(dofs.TABLE_DOFS):
            _units(_on_grid(g.create_dataset(dof, data=inputs.ground_asd[:, j] ** 2), scale),
                   f"{dofs.unit(dof)}^2/Hz", f"ground PSD, {dof}")
        _units(_on_grid(g.create_dataset("phase_velocity_m_s",
                                         data=inputs.phase_velocity_m_s), scale),
               "m/s", "surface-wave phase velocity used for tilt and yaw (NaN outside its "
               "table)")
        b = f.create_group("budget")
        gw = f.create_group(GWPY_GROUP)
        for dof, budget in budgets.items():
            d = b.create_group(dof)
            psd_unit = f"{budget.unit}^2/Hz"
            d.attrs["met"] = budget.met
            d.attrs["rms"] = float(budget.cumulative_rms[0])
            d.attrs["rms_units"] = budget.unit
            for name, values, unit, text in (
                    ("total", budget.filtered_asd**2, psd_unit,
                     "table PSD: sum over ground DOFs j of |T_ij|^2 S_j"),
                    ("requirement", budget.requirement_asd**2, psd_unit,
                     "requirement as a PSD (angular DOFs: divided by the lever arm^2)"),
                    ("margin", budget.margin, "", "requirement ASD / filtered ASD (> 1: met)"),
                    ("cumulative_rms", budget.cumulative_rms, budget.unit,
                     "RMS of the table motion above each frequency")):
                _units(_on_grid(d.create_dataset(name, data=values), scale), unit, text)
            t = d.create_group("terms")
            for j, ground_dof in enumerate(dofs.TABLE_DOFS):
                _units(_on_grid(t.create_dataset(ground_dof, data=budget.contributions_psd[:, j]),
                                scale), psd_unit, f"table {dof} PSD from ground {ground_dof}")
            rows = np.array([(x.start_hz, x.stop_hz, x.worst_factor, x.worst_frequency_hz)
                             for x in budget.bands], dtype=float).reshape(-1, 4)
            bands = d.create_dataset("bands", data=rows)
            _units(bands, ["Hz", "Hz", "", "Hz"], "requirement violation bands, one a row")
            bands.attrs["columns"] = "start_hz, stop_hz, worst_factor, worst_frequency_hz"
            asd_unit = f"{budget.unit}/Hz^(1/2)"
            for group, values, what in (
                    ("asd", budget.filtered_asd, "table ASD"),
                    ("requirement_asd", budget.requirement_asd, "requirement ASD"),
                    ("ground_asd", budget.ground_asd, "ground ASD")):
                _gwpy_series(gw.require_group(group), dof, values, asd_unit, f_hz,
                             f"{what} {dof} ({variant})")
        mark_non_finite(f, NOISE_NON_FINITE)


STATESPACE_SCHEMA = "hamsas.statespace"
STATESPACE_SCHEMA_VERSION = 2  # 2: signal names without '.', approx_* attributes

STATESPACE_NON_FINITE: NonFinite = {
    f"approx_{name} (attribute)": (("nan",), "NaN: nothing was fitted (the realisation is "
                                   "exact: viscous damping only)")
    for name in ("predicted_ratio", "best_ratio")
}
"""The non-finite values a state-space file may hold (attributes), and their meaning."""


def _approximation_meta(ss: StateSpace) -> dict[str, object]:
    """``approx_<field>`` of the state space's :class:`Approximation` (tuples as arrays)."""
    if ss.approximation is None:
        return {}
    out: dict[str, object] = {"approx_covers": ERROR_COVERS}
    for item in fields(Approximation):
        value = getattr(ss.approximation, item.name)
        out[f"approx_{item.name}"] = (np.asarray(value, dtype=float)
                                      if isinstance(value, tuple) else value)
    return out


def _approximation(stored: dict[str, object]) -> Approximation | None:
    """The :class:`Approximation` back from ``approx_<field>`` values (None if absent)."""
    if stored.get("approx_method") is None:
        return None
    values: dict[str, object] = {}
    for item in fields(Approximation):
        raw = stored.get(f"approx_{item.name}")
        if raw is None:
            continue
        flat = np.ravel(np.asarray(raw))
        if str(item.type).startswith("tuple"):
            values[item.name] = tuple(float(v) for v in flat)
        elif item.type == "str":
            values[item.name] = str(flat[0]).strip() if flat.size else ""
        elif item.type == "int":
            values[item.name] = int(flat[0])
        else:
            values[item.name] = float(flat[0])
    return Approximation(**values)


def write_statespace(
    path: str | Path,
    ss: StateSpace,
    *,
    file_format: str,
    variant: str,
    ip_frequency_hz: float,
    config_yaml: str,
    config_hash: str,
    source: str,
) -> None:
    """Write A, B, C, D with state, input and output names (HDF5 or Matlab .mat), atomically.

    Both formats carry the same metadata: root attributes (HDF5) or variables (.mat)
    ``damping`` (one line: method and measured error) and ``approx_<field>`` for every
    field of :class:`~hamsas_cli.solve.statespace.Approximation` (method, band [Hz],
    branches, directions, the fitted ``h(s)``, the measured max error [dB, deg] and where),
    plus ``approx_covers`` (which entries the error covers). The MAT writer is here too.
    """
    meta = provenance(STATESPACE_SCHEMA, STATESPACE_SCHEMA_VERSION, config_yaml=config_yaml,
                      config_hash=config_hash, source=source, variant=variant,
                      ip_frequency_hz=ip_frequency_hz, damping=ss.damping_note,
                      time_convention=TIME_CONVENTION,
                units="inputs: ground m | rad, forces N | N m; outputs and states: m | rad",
                **_approximation_meta(ss))
    require_finite(path, {"A": ss.a, "B": ss.b, "C": ss.c, "D": ss.d,
                          **{f"{k} (attribute)": v for k, v in meta.items()
                             if isinstance(v, (float, np.ndarray))}}, STATESPACE_NON_FINITE)
    with atomic_path(path) as tmp:
        if file_format == "mat":
            from scipy.io import savemat

            savemat(tmp, {
                "A": ss.a, "B": ss.b, "C": ss.c, "D": ss.d,
                "state_names": np.array(ss.states, dtype=object),
                "input_names": np.array(ss.inputs, dtype=object),
                "output_names": np.array(ss.outputs, dtype=object),
                **meta,
            }, format="5", do_compression=True)
            return
        with created_h5(tmp, path) as f:
            f.attrs.update(meta)
            for name, matrix in (("A", ss.a), ("B", ss.b), ("C", ss.c), ("D", ss.d)):
                f.create_dataset(name, data=matrix).attrs["units"] = "SI (see root 'units')"
            for name, values in (("states", ss.states), ("inputs", ss.inputs),
                                 ("outputs", ss.outputs)):
                f.create_dataset(name, data=strings(values)).attrs["units"] = ""


def read_statespace(path: str | Path) -> StateSpace:
    """Read a state space written by :func:`write_statespace` (HDF5 or .mat).

    Version-1 files (before the fitted hysteresis) read with ``approximation=None``.
    """
    import h5py  # loads late (start-up: benchmarks/bench_startup.py)

    path = Path(path)
    if path.suffix == ".mat":
        from scipy.io import loadmat

        d = loadmat(path)

        def names(key: str) -> tuple[str, ...]:
            return tuple(str(np.ravel(x)[0]).strip() for x in np.ravel(d[key]))

        return StateSpace(d["A"], d["B"], d["C"], d["D"], names("state_names"),
                          names("input_names"), names("output_names"), str(d["damping"][0]),
                          _approximation(d))
    with h5py.File(path, "r") as f:
        if f.attrs.get("schema") != STATESPACE_SCHEMA:
            raise DataError(f"{path}: schema = {f.attrs.get('schema')!r}, expected "
                            f"{STATESPACE_SCHEMA!r}")

        def strs(key: str) -> tuple[str, ...]:
            return tuple(s.decode() if isinstance(s, bytes) else s for s in f[key][()])

        return StateSpace(f["A"][()], f["B"][()], f["C"][()], f["D"][()], strs("states"),
                          strs("inputs"), strs("outputs"), str(f.attrs["damping"]),
                          _approximation(dict(f.attrs)))


SWEEP_SCHEMA = "hamsas.sweep"
SWEEP_SCHEMA_VERSION = 1
FEATURE_UNITS = {
    "min_margin": "1 (requirement ASD / table ASD, minimum over the grid; per table DOF)",
    "rms_m_or_rad": "m (x, y, z) or rad (rx, ry, rz): table RMS over the grid, per DOF",
    "min_margin_x_0.8_1.5hz": "1 (x, minimum in 0.8-1.5 Hz)",
    "t_x_10hz_db": "dB (20 log10 |T_xx| at 10 Hz)",
    "t_z_10hz_db": "dB (20 log10 |T_zz| at 10 Hz)",
    "max_cross_coupling_db": "dB (max over pairs and frequency of |T_ij|/|T_jj|)",
    "coupled_mode_hz": "Hz (undamped, the mode dominated by spring_box.x)",
}
"""Each sweep feature's unit and meaning, in words (the ``description`` attribute)."""

FEATURE_UNIT: dict[str, str | tuple[str, ...]] = {
    "min_margin": "",
    "rms_m_or_rad": tuple(dofs.unit(d) for d in dofs.TABLE_DOFS),
    "min_margin_x_0.8_1.5hz": "",
    "t_x_10hz_db": "dB",
    "t_z_10hz_db": "dB",
    "max_cross_coupling_db": "dB",
    "coupled_mode_hz": "Hz",
}
"""Each sweep feature's astropy unit string (per table DOF where a tuple): ``units``."""

SWEEP_NON_FINITE: NonFinite = {
    "features/t_x_10hz_db": (("nan",), "NaN: the grid has no point within 5 % of 10 Hz"),
    "features/t_z_10hz_db": (("nan",), "NaN: the grid has no point within 5 % of 10 Hz"),
    "features/min_margin_x_0.8_1.5hz": (("nan", "+inf"), "NaN: the grid has no point in "
                                        "0.8-1.5 Hz; inf: zero table PSD there"),
    "features/min_margin": (("+inf",), "inf: the table does not move in this DOF (zero PSD)"),
    "features/coupled_mode_hz": (("nan",), "NaN: no mode is dominated by spring_box.x"),
}
"""The non-finite values ``sweep.h5`` may hold, and their meaning."""


def write_sweep(path: str | Path, keys: list[str], points: np.ndarray,
                features: dict[str, np.ndarray], *, config_yaml: str, config_hash: str,
                source: str) -> None:
    """Write a sweep: the grid (one column per swept key) and each feature, atomically.

    ``points`` has one unit per column (:func:`key_unit` of its key); ``keys`` is the
    dimension scale of its axis 1 and ``table_dofs`` that of axis 1 of per-DOF features.
    """
    require_finite(path, {"points": points, **{f"features/{name}": values
                                                for name, values in features.items()}},
                   SWEEP_NON_FINITE)
    with atomic_h5(path) as f:
        f.attrs.update(provenance(SWEEP_SCHEMA, SWEEP_SCHEMA_VERSION, config_yaml=config_yaml,
                                  config_hash=config_hash, source=source))
        key_scale = f.create_dataset("keys", data=strings(keys))
        _units(key_scale, "")
        key_scale.make_scale("key")
        grid = f.create_dataset("points", data=points)
        _units(grid, [key_unit(k) for k in keys],
               "grid points, one column per key, in the config's unit of each key (the unit "
               "its name ends in; none: dimensionless)")
        grid.dims[1].attach_scale(key_scale)
        grid.dims[0].label, grid.dims[1].label = "point", "key"
        dof_scale = f.create_dataset("table_dofs", data=strings(list(dofs.TABLE_DOFS)))
        _units(dof_scale, "")
        dof_scale.make_scale("table_dof")
        g = f.create_group("features")
        for name, values in features.items():
            ds = g.create_dataset(name, data=values)
            unit = FEATURE_UNIT.get(name, "")
            _units(ds, unit if isinstance(unit, str) else list(unit),
                   FEATURE_UNITS.get(name, ""))
            ds.dims[0].label = "point"
            if ds.ndim == 2 and ds.shape[1] == len(dofs.TABLE_DOFS):
                ds.dims[1].attach_scale(dof_scale)
                ds.dims[1].label = "table_dof"
        mark_non_finite(f, SWEEP_NON_FINITE)
