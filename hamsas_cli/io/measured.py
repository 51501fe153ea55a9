"""Measured transmissibility in: CSV, hamsas's own HDF5, LIGO DTT (diaggui) XML and text.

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
optionally ``coherence`` (0..1), in any order. A comment line ``# dof: x`` (or the first
line ``hamsas synth`` writes, ``# hamsas synth: x transmissibility, ...``) says which DOF
the file measured (:func:`~hamsas_cli.io.data_file.stated_dof`): it is used when no DOF
is given, and a DOF given that contradicts it is refused. A comment line ``# input: ry``
says the ground DOF driven (off the diagonal: the x reading of ground ry;
:func:`~hamsas_cli.io.data_file.stated_input`), with the same rule.

DTT XML and DTT's text export are read in :mod:`hamsas_cli.io.dtt`, a hamsas HDF5 file in
:mod:`hamsas_cli.io.measured_h5`; the DOF a file states in :mod:`hamsas_cli.io.data_file`.

Hostile files (issue 12): only a regular file of at most
:data:`~hamsas_cli.io.data_file.MAX_FILE_BYTES` is read; a
UTF-8 byte-order mark is dropped; text parsing stops at the first row past
:data:`~hamsas_cli.fit.measurement.MAX_POINTS`; :func:`read_measurement` asks for
:data:`~hamsas_cli.fit.measurement.MIN_USABLE_POINTS` points with coherence > 0; a hamsas
HDF5 file is checked against its schema before use, and read in a process of its own
(:func:`~hamsas_cli.io.measured_h5.read_hamsas_h5`); DTT XML is parsed from the bytes
read, by expat, which fetches no external entity and caps entity expansion.
"""

from __future__ import annotations

import difflib
import json
import math
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path

import numpy as np

from hamsas_cli.errors import DataError
from hamsas_cli.fit.measurement import (
    MAX_POINTS,
    Measurement,
    require_usable_points,
    validate_measurement,
)
from hamsas_cli.io.atomic import atomic_path
from hamsas_cli.io.data_file import (
    measured_text,
    refuse_too_many,
    resolve_dof,
    stated_dof,
    stated_input,
)
from hamsas_cli.io.dtt import is_dtt_text, parse_dtt_text, read_dtt_xml
from hamsas_cli.io.measured_h5 import read_hamsas_h5

CSV_COLUMNS: tuple[str, ...] = (
    "frequency_hz", "real", "imag", "magnitude_db", "phase_deg", "coherence",
)
"""Every column name the CSV reader knows."""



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


def parse_csv(text: str, dof: str | None, source: str = "<csv>") -> Measurement:
    """Parse measured-transmissibility CSV text (layout in the module docstring); ``dof``
    None: the DOF the file states (:func:`~hamsas_cli.io.data_file.resolve_dof`)."""
    names: list[str] | None = None
    rows: list[list[float]] = []
    lines: list[str] = []
    text_lines = text.removeprefix("\ufeff").splitlines()  # a BOM is not part of a name
    for number, raw in enumerate(text_lines, start=1):
        stripped = raw.strip()
        if not stripped or stripped.startswith("#"):
            continue
        cells = [c.strip() for c in stripped.split(",")]
        if names is None:
            names = _parse_header(cells, source, number)
            continue
        if len(rows) == MAX_POINTS:
            refuse_too_many(source, number, text_lines, len(rows))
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
    dof = resolve_dof(dof, stated_dof(text_lines, source), source)
    m = validate_measurement(col["frequency_hz"], values, col.get("coherence"), dof, source,
                             locations=lines)
    return replace(m, input_dof=stated_input(text_lines, source))


def read_csv(path: str | Path, dof: str | None) -> Measurement:
    """Read a measured-transmissibility CSV file (see :func:`parse_csv`)."""
    path = Path(path)
    return parse_csv(measured_text(path, "a measured-transmissibility file"), dof, str(path))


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


def _strict(value: object) -> object:
    """``value`` with every non-finite float as None (strict JSON has no NaN or inf)."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: _strict(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_strict(v) for v in value]
    return value


def write_json(path: str | Path, content: object) -> None:
    """Write ``content`` as strict JSON (a non-finite number as null) to ``path``
    atomically (the ``.truth.json`` beside a ``hamsas synth`` CSV)."""
    with atomic_path(path) as tmp:
        tmp.write_text(json.dumps(_strict(content), indent=2, allow_nan=False) + "\n",
                       encoding="utf-8")


def read_measurement(
    path: str | Path, dof: str | None, *, input_channel: str | None = None,
    output_channel: str | None = None, input_dof: str | None = None,
) -> Measurement:
    """Read measured data by file type: ``.csv``, ``.txt`` (a DTT text export when it starts
    with numbers, else CSV), ``.h5``/``.hdf5``, ``.xml``.

    ``dof`` None: the DOF the file states (a text file's ``# dof:`` comment, a ``hamsas
    synth`` header); an HDF5 or DTT XML file states none, so ``dof`` is then needed.

    Whatever the type, the measurement must have at least
    :data:`~hamsas_cli.fit.measurement.MIN_USABLE_POINTS` points with information
    (:func:`~hamsas_cli.fit.measurement.require_usable_points`) and at most
    :data:`~hamsas_cli.fit.measurement.MAX_POINTS`.

    ``input_dof``: the ground DOF driven (a set entry's ``input:``). A hamsas HDF5 file holds
    the whole 6x6 matrix, so its element ``dof`` <- ``input_dof`` is read; every other file
    holds one transfer function, which is taken as that pair.
    """
    path = Path(path)
    suffix = path.suffix.lower()
    given = [n for n, v in (("input_channel", input_channel),
                            ("output_channel", output_channel)) if v is not None]
    if given and suffix != ".xml":
        raise DataError(f"{path}: {'/'.join(given)} given: channels choose a transfer "
                        f"function inside a DTT XML file; a {suffix or 'file'} file holds one "
                        "(nothing would check the channel): expected no channel")
    if suffix in (".h5", ".hdf5", ".xml"):  # no DOF stated: the file is checked first
        m = (read_hamsas_h5(path, dof or "z", input_dof) if suffix != ".xml"
             else read_dtt_xml(path, dof or "z", input_channel, output_channel))
        resolve_dof(dof, None, m.source)
        return require_usable_points(m)
    if suffix == ".txt":
        text = measured_text(path, "a measured transfer function (DTT text export or CSV)")
        if is_dtt_text(text):
            return require_usable_points(parse_dtt_text(text, dof, str(path)))
        return require_usable_points(parse_csv(text, dof, str(path)))
    if suffix == ".csv":
        return require_usable_points(read_csv(path, dof))
    raise DataError(f"{path}: file type {suffix or '(none)'!r}: expected .csv, .h5 (hamsas), "
                    ".xml (DTT) or .txt (CSV or DTT text export)")
