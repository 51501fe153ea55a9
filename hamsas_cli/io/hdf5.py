"""Files out: HDF5 results (versioned schemas), written through io.atomic.

Schema ``hamsas.transmissibility`` version 1 (docs/output.md): root attributes
``schema``, ``schema_version``, ``hamsas_version``, ``variant``, ``ip_frequency_hz``,
``time_convention``, ``solver``, ``config_yaml``, ``config_hash``, ``input_hash``,
``source``; datasets ``frequency_hz``, ``transmissibility``, ``output_dofs``,
``input_dofs``, ``dof_units``, group ``model`` (matrices and coordinates) and group
``modes``. Every dataset has a ``units`` attribute.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, fields
from pathlib import Path

import h5py
import numpy as np

from hamsas_cli import dofs
from hamsas_cli.errors import DataError
from hamsas_cli.io.atomic import atomic_path
from hamsas_cli.io.provenance import provenance, strings
from hamsas_cli.model.assembly import Model
from hamsas_cli.noise.budget import DofBudget
from hamsas_cli.noise.ground import NoiseInputs
from hamsas_cli.solve.modes import Mode
from hamsas_cli.solve.statespace import ERROR_COVERS, Approximation, StateSpace
from hamsas_cli.solve.transmissibility import Transmissibility

SCHEMA = "hamsas.transmissibility"
SCHEMA_VERSION = 1
TIME_CONVENTION = "exp(+i omega t): a lag has negative phase (python-control, scipy, DTT)"


def input_hash(config_hash: str, variant: str, frequency_hz: np.ndarray) -> str:
    """SHA-256 over everything a result depends on: config, variant, frequency grid."""
    h = hashlib.sha256()
    h.update(config_hash.encode())
    h.update(variant.encode())
    h.update(np.ascontiguousarray(frequency_hz, dtype=float).tobytes())
    return h.hexdigest()


def _matrix_units(model: Model) -> str:
    return (
        "entry (i, j) in SI per coordinate pair: mass [kg | kg m | kg m^2], stiffness "
        "[N/m | N/rad | N m/rad], damping [N s/m | N s/rad | N m s/rad]; coordinate units in "
        "'coordinate_units'"
    )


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
) -> None:
    """Write one variant's transmissibility, model and modes to HDF5, atomically."""
    with atomic_path(path) as tmp, h5py.File(tmp, "w") as f:
        f.attrs.update(provenance(
            SCHEMA, SCHEMA_VERSION, config_yaml=config_yaml, config_hash=config_hash,
            source=source, variant=variant, ip_frequency_hz=ip_frequency_hz,
            time_convention=TIME_CONVENTION, solver=result.solver,
            input_hash=input_hash(config_hash, variant, result.frequency_hz)))
        f.create_dataset("frequency_hz", data=result.frequency_hz).attrs["units"] = "Hz"
        t = f.create_dataset("transmissibility", data=result.values, compression="gzip")
        t.attrs["units"] = "m/m (translations), rad/rad (rotations): see dof_units"
        t.attrs["axes"] = "frequency, output (table DOF), input (ground DOF)"
        for name, values in (("output_dofs", result.outputs), ("input_dofs", result.inputs)):
            f.create_dataset(name, data=strings(values)).attrs["units"] = ""
        f.create_dataset("dof_units", data=strings(
            [dofs.transmissibility_unit(d) for d in result.outputs])).attrs["units"] = ""
        g = f.create_group("model")
        g.attrs["n_free"] = model.n_free
        g.create_dataset("coordinates", data=strings(model.coordinates)).attrs["units"] = ""
        g.create_dataset("coordinate_units", data=strings(
            [dofs.UNITS.get(c, "") for c in model.coordinates])).attrs["units"] = ""
        for name, matrix in (("mass_matrix", model.mass), ("stiffness_matrix", model.stiffness),
                             ("damping_matrix", model.damping),
                             ("loss_stiffness_matrix", model.loss),
                             ("output_map", model.output)):
            ds = g.create_dataset(name, data=matrix)
            ds.attrs["units"] = "1" if name == "output_map" else _matrix_units(model)
        m = f.create_group("modes")
        m.create_dataset("frequency_hz", data=[x.frequency_hz for x in mode_list]
                         ).attrs["units"] = "Hz"
        m.create_dataset("quality_factor", data=[x.quality_factor for x in mode_list]
                         ).attrs["units"] = "1"
        m.create_dataset("dominant_dof", data=strings([x.dominant_dof for x in mode_list])
                         ).attrs["units"] = ""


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
            return tuple(s.decode() if isinstance(s, bytes) else s for s in f[key][()])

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
    """
    f_hz = inputs.frequency_hz
    with atomic_path(path) as tmp, h5py.File(tmp, "w") as f:
        f.attrs.update(provenance(
            NOISE_SCHEMA, NOISE_SCHEMA_VERSION, config_yaml=config_yaml,
            config_hash=config_hash, source=source, variant=variant,
            ip_frequency_hz=ip_frequency_hz, noise_settings=settings_text,
            input_hash=input_hash(config_hash, variant, f_hz),
            ground_inputs="incoherent: total PSD = sum over ground DOFs of |T_ij|^2 S_j",
            **{f"source_{k}": v for k, v in inputs.sources.items()}))
        f.create_dataset("frequency_hz", data=f_hz).attrs["units"] = "Hz"
        g = f.create_group("ground")
        for j, dof in enumerate(dofs.TABLE_DOFS):
            unit = dofs.unit(dof)
            g.create_dataset(dof, data=inputs.ground_asd[:, j] ** 2).attrs["units"] = \
                f"{unit}^2/Hz"
        g.create_dataset("phase_velocity_m_s", data=inputs.phase_velocity_m_s
                         ).attrs["units"] = "m/s"
        b = f.create_group("budget")
        for dof, budget in budgets.items():
            d = b.create_group(dof)
            psd_unit = f"{budget.unit}^2/Hz"
            d.attrs["met"] = budget.met
            d.attrs["rms"] = float(budget.cumulative_rms[0])
            d.attrs["rms_units"] = budget.unit
            d.create_dataset("total", data=budget.filtered_asd**2).attrs["units"] = psd_unit
            d.create_dataset("requirement", data=budget.requirement_asd**2
                             ).attrs["units"] = psd_unit
            d.create_dataset("margin", data=budget.margin).attrs["units"] = \
                "1 (requirement ASD / filtered ASD)"
            d.create_dataset("cumulative_rms", data=budget.cumulative_rms
                             ).attrs["units"] = budget.unit
            t = d.create_group("terms")
            for j, ground_dof in enumerate(dofs.TABLE_DOFS):
                t.create_dataset(ground_dof, data=budget.contributions_psd[:, j]
                                 ).attrs["units"] = psd_unit
            rows = np.array([(x.start_hz, x.stop_hz, x.worst_factor, x.worst_frequency_hz)
                             for x in budget.bands], dtype=float).reshape(-1, 4)
            bands = d.create_dataset("bands", data=rows)
            bands.attrs["units"] = "Hz, Hz, 1, Hz"
            bands.attrs["columns"] = "start_hz, stop_hz, worst_factor, worst_frequency_hz"


STATESPACE_SCHEMA = "hamsas.statespace"
STATESPACE_SCHEMA_VERSION = 2  # 2: signal names without '.', approx_* attributes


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
        with h5py.File(tmp, "w") as f:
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


def write_sweep(path: str | Path, keys: list[str], points: np.ndarray,
                features: dict[str, np.ndarray], *, config_yaml: str, config_hash: str,
                source: str) -> None:
    """Write a sweep: the grid (one column per swept key) and each feature, atomically."""
    with atomic_path(path) as tmp, h5py.File(tmp, "w") as f:
        f.attrs.update(provenance(SWEEP_SCHEMA, SWEEP_SCHEMA_VERSION, config_yaml=config_yaml,
                                  config_hash=config_hash, source=source))
        f.create_dataset("keys", data=strings(keys)).attrs["units"] = ""
        f.create_dataset("points", data=points).attrs["units"] = \
            "config units of each key (Hz for ip_frequency_hz)"
        f.create_dataset("table_dofs", data=strings(list(dofs.TABLE_DOFS))).attrs["units"] = ""
        g = f.create_group("features")
        for name, values in features.items():
            g.create_dataset(name, data=values).attrs["units"] = FEATURE_UNITS.get(name, "")
