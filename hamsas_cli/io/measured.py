"""Measured transmissibility in: CSV, hamsas's own HDF5, LIGO DTT (diaggui) XML.

Every reader returns a validated :class:`Measurement` (one DOF, ground -> table) or
raises :class:`~hamsas_cli.errors.DataError` with one line::

    <file>: <where>: <what arrived>: expected <what>

The checks themselves (:func:`validate_measurement`) are a pure function of arrays,
so that every source is held to the same rules: finite numbers, frequencies > 0 and
strictly increasing (no duplicates), a non-zero transmissibility (its logarithm is
fitted), coherence in [0, 1].

CSV layout (docs/fitting.md): ``#`` comment lines and blank lines anywhere, one header
line, then one row per frequency. Columns: ``frequency_hz`` and either ``real, imag``
or ``magnitude_db, phase_deg`` (phase in degrees, e^{+i omega t}: a lag is negative),
optionally ``coherence`` (0..1), in any order.
"""

from __future__ import annotations

import difflib
import math
import warnings
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from hamsas_cli.errors import DataError
from hamsas_cli.fit.measurement import Measurement, validate_measurement
from hamsas_cli.io.atomic import atomic_path
from hamsas_cli.io.hdf5 import read_transmissibility
from hamsas_cli.tables import read_text

CSV_COLUMNS: tuple[str, ...] = (
    "frequency_hz", "real", "imag", "magnitude_db", "phase_deg", "coherence",
)
"""Every column name the CSV reader knows."""


# --------------------------------------------------------------------------- validation


# --------------------------------------------------------------------------- CSV
def _parse_header(cells: list[str], source: str, line: int) -> list[str]:
    names = [c.strip().lower() for c in cells]
    for name in names:
        if name not in CSV_COLUMNS:
            close = difflib.get_close_matches(name, CSV_COLUMNS, n=1)
            hint = f"did you mean '{close[0]}'?" if close else f"expected one of {CSV_COLUMNS}"
            raise DataError(f"{source}: line {line}: column {name!r}: unknown column; {hint}")
    seen = set()
    for name in names:
        if name in seen:
            raise DataError(f"{source}: line {line}: column {name!r}: repeated; expected each "
                            "column once")
        seen.add(name)
    if "frequency_hz" not in seen:
        raise DataError(f"{source}: line {line}: header {','.join(names)}: expected a "
                        "'frequency_hz' column")
    cartesian = {"real", "imag"} & seen
    polar = {"magnitude_db", "phase_deg"} & seen
    if cartesian and polar:
        raise DataError(f"{source}: line {line}: header {','.join(names)}: expected either "
                        "real,imag or magnitude_db,phase_deg, not both")
    if cartesian != {"real", "imag"} and polar != {"magnitude_db", "phase_deg"}:
        raise DataError(f"{source}: line {line}: header {','.join(names)}: expected columns "
                        "real,imag or magnitude_db,phase_deg")
    return names


def parse_csv(text: str, dof: str, source: str = "<csv>") -> Measurement:
    """Parse measured-transmissibility CSV text (layout in the module docstring)."""
    names: list[str] | None = None
    rows: list[list[float]] = []
    lines: list[str] = []
    for number, raw in enumerate(text.splitlines(), start=1):
        stripped = raw.strip()
        if not stripped or stripped.startswith("#"):
            continue
        cells = [c.strip() for c in stripped.split(",")]
        if names is None:
            names = _parse_header(cells, source, number)
            continue
        if len(cells) != len(names):
            raise DataError(f"{source}: line {number}: {len(cells)} cells: expected "
                            f"{len(names)} ({','.join(names)})")
        row = []
        for name, cell in zip(names, cells, strict=True):
            try:
                value = float(cell)
            except ValueError:
                raise DataError(f"{source}: line {number}: {name}: {cell!r}: expected a "
                                "number") from None
            if not math.isfinite(value):
                raise DataError(f"{source}: line {number}: {name}: {cell!r}: expected a "
                                "finite number")
            row.append(value)
        rows.append(row)
        lines.append(f"line {number}")
    if names is None:
        raise DataError(f"{source}: no header line: expected e.g. 'frequency_hz,real,imag'")
    if not rows:
        raise DataError(f"{source}: no data rows after the header: expected at least one")
    table = np.array(rows)
    col = {name: table[:, i] for i, name in enumerate(names)}
    if "real" in col:
        values = col["real"] + 1j * col["imag"]
    else:
        values = 10 ** (col["magnitude_db"] / 20) * np.exp(1j * np.radians(col["phase_deg"]))
    return validate_measurement(col["frequency_hz"], values, col.get("coherence"), dof, source,
                                locations=lines)


def read_csv(path: str | Path, dof: str) -> Measurement:
    """Read a measured-transmissibility CSV file (see :func:`parse_csv`)."""
    path = Path(path)
    return parse_csv(read_text(path, "a measured-transmissibility file"), dof, str(path))


def format_csv(m: Measurement, comments: Sequence[str] = ()) -> str:
    """CSV text (``frequency_hz,real,imag[,coherence]``) that :func:`parse_csv` reads back
    exactly (17 significant digits)."""
    out = [f"# {c}" for c in comments]
    header = "frequency_hz,real,imag" + (",coherence" if m.coherence is not None else "")
    out.append(header)
    for i in range(len(m)):  # formatting text, not physics: one line per point
        cells = [m.frequency_hz[i], m.values[i].real, m.values[i].imag]
        if m.coherence is not None:
            cells.append(m.coherence[i])
        out.append(",".join(f"{c:.17g}" for c in cells))
    return "\n".join(out) + "\n"


def write_csv(path: str | Path, m: Measurement, comments: Sequence[str] = ()) -> None:
    """Write :func:`format_csv` to ``path`` atomically."""

    with atomic_path(path) as tmp:
        tmp.write_text(format_csv(m, comments), encoding="utf-8")


# --------------------------------------------------------------------------- HDF5
def read_hamsas_h5(path: str | Path, dof: str) -> Measurement:
    """The diagonal element ``dof`` of a ``transmissibility.h5`` written by hamsas."""

    stored = read_transmissibility(path)
    if dof not in stored.result.outputs:
        raise DataError(f"{path}: dof: {dof!r}: expected one of {stored.result.outputs}")
    return validate_measurement(stored.result.frequency_hz, stored.result.element(dof), None,
                                dof, str(path))


# --------------------------------------------------------------------------- DTT XML
def _dtt_access(path: Path):
    with warnings.catch_warnings():
        # declarative (a dttxml dependency) warns about dropped Python 2 support on import.
        warnings.simplefilter("ignore", DeprecationWarning)
        try:
            import dttxml
        except ImportError:  # pragma: no cover - dttxml is a dependency
            raise DataError(f"{path}: reading DTT XML needs the 'dttxml' package "
                            "(pip install dttxml)") from None
        if not path.exists():
            raise DataError(f"{path}: file not found (expected a DTT XML export)")
        try:
            return dttxml.DiagAccess(str(path))
        except Exception as exc:  # a foreign parser at the data boundary: any failure is bad data
            raise DataError(f"{path}: cannot parse as DTT (diaggui) XML "
                            f"({type(exc).__name__}); expected a diaggui .xml file") from None


def dtt_transfer_functions(access) -> list[tuple[str, str]]:
    """The (input A, output B) channel pairs of the measured transfer functions B/A
    in a DTT file (reference traces excluded)."""
    pairs = []
    for a, tf in access.results.get("TF", {}).items():
        if "(REF" in a:
            continue
        pairs += [(str(a), str(b)) for b in tf.channelB if str(b) != str(a)]
    return pairs


def read_dtt_xml(
    path: str | Path, dof: str, input_channel: str | None = None,
    output_channel: str | None = None,
) -> Measurement:
    """Transfer function ``output / input`` (DTT's B/A) and its coherence from a DTT XML file.

    ``input_channel`` is the ground sensor (DTT's channel A), ``output_channel`` the table
    sensor (B). When the file holds one pair only, both may be omitted.
    """
    path = Path(path)
    access = _dtt_access(path)
    pairs = dtt_transfer_functions(access)
    if not pairs:
        raise DataError(f"{path}: no transfer-function result: expected a DTT swept-sine or "
                        "FFT measurement with a transfer function")
    chosen = [(a, b) for a, b in pairs
              if (input_channel is None or a == input_channel)
              and (output_channel is None or b == output_channel)]
    listing = "; ".join(f"{b}/{a}" for a, b in pairs)
    if not chosen:
        raise DataError(f"{path}: channels {output_channel}/{input_channel}: not in the file; "
                        f"expected one of {listing} (--output-channel/--input-channel)")
    if len(chosen) > 1:
        raise DataError(f"{path}: {len(chosen)} transfer functions: expected one; choose with "
                        f"--input-channel/--output-channel among {listing}")
    a, b = chosen[0]
    tf = access.results["TF"][a]
    values = np.asarray(tf.xfer[tf.channelB_inv[b]], dtype=complex).reshape(-1)
    coherence = None
    coh = access.results.get("COH", {}).get(a)
    if coh is not None and b in coh.channelB_inv:
        coherence = np.clip(np.asarray(coh.coherence[coh.channelB_inv[b]], dtype=float), 0, 1)
    averages = int(tf.averages) if getattr(tf, "averages", None) else None
    return validate_measurement(np.asarray(tf.FHz, dtype=float), values, coherence, dof,
                                f"{path} [{b}/{a}]", averages=averages)


# --------------------------------------------------------------------------- dispatch
def read_measurement(
    path: str | Path, dof: str, *, input_channel: str | None = None,
    output_channel: str | None = None,
) -> Measurement:
    """Read measured data by file type: ``.csv``/``.txt``, ``.h5``/``.hdf5``, ``.xml``."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix in (".h5", ".hdf5"):
        return read_hamsas_h5(path, dof)
    if suffix == ".xml":
        return read_dtt_xml(path, dof, input_channel, output_channel)
    if suffix in (".csv", ".txt"):
        return read_csv(path, dof)
    raise DataError(f"{path}: file type {suffix or '(none)'!r}: expected .csv, .h5 (hamsas) "
                    "or .xml (DTT)")
