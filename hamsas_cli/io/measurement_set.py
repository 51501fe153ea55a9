"""A measurement set file in: the measurements of one isolator that one fit explains.

Layout (docs/fitting.md, "Measurement sets")::

    measurements:                 # paths relative to this file
      - file: x.csv
        dof: x                    # the table DOF read (optional if the file states it)
      - file: ry_from_z.csv
        dof: ry
        input: z                  # the ground DOF driven (default: the file's # input:
                                  # line, else dof)
      - file: lasti.xml
        dof: z
        input_channel: H1:ISI-GND_Z
        output_channel: H1:ISI-TABLE_Z
        averages: 20
      - file: x_second.csv
        dof: x
        sensor: x_s2              # the table sensor that read it (any file kind)

``sensor`` names the table sensor that read the entry (letters, digits, ``_-:.``); its
readout effects are those of that sensor. Default: a DTT entry's ``output_channel``, else
``table.<dof>`` (every entry of a DOF read by one sensor). One sensor reads one DOF, and
no sensor is named after a DOF.

Every reader of :func:`~hamsas_cli.io.measured.read_measurement` works in a set. A bad set
file is one line naming the entry (index and file) and the key::

    <set file>: measurements[<i>] (<file>): <key>: <what arrived>: expected <what>

A YAML file is a set when its top level has ``measurements`` (:func:`is_set_file`; a
configuration has no such key).
"""

from __future__ import annotations

import difflib
import re
from pathlib import Path
from typing import Any

from hamsas_cli import dofs
from hamsas_cli.config.effects import default_sensor
from hamsas_cli.config.types import SENSOR_NAME_PATTERN
from hamsas_cli.config.yaml_text import MAX_YAML_BYTES, format_value, load_yaml
from hamsas_cli.errors import DataError
from hamsas_cli.fit.measurement import Measurement, MeasurementSet, SetEntry, check_entries
from hamsas_cli.io.measured import read_measurement
from hamsas_cli.tables import read_text

SET_SUFFIXES = (".yaml", ".yml")
MAX_ENTRIES = 200
"""Most measurements a set may name: 36 ground-to-table pairs, each repeated or by more
than one sensor, fit well below; a file of thousands (each read up to 20000 points) is
refused before any is read."""
ENTRY_KEYS = ("file", "dof", "input", "input_channel", "output_channel", "averages",
              "sensor")
"""Every key a set entry may have."""


def _yaml(path: Path) -> Any:
    text = read_text(path, "a measurement set file (YAML)", DataError, max_bytes=MAX_YAML_BYTES)
    return load_yaml(text, str(path))


def is_set_file(path: Path) -> bool:
    """Whether ``path`` is a measurement set: a ``.yaml``/``.yml`` file whose top level is a
    mapping with ``measurements`` (an unreadable file is a one-line error)."""
    if path.suffix.lower() not in SET_SUFFIXES:
        return False
    data = _yaml(path)
    return isinstance(data, dict) and "measurements" in data


def _unknown(key: object, known: tuple[str, ...]) -> str:
    close = difflib.get_close_matches(str(key), known, n=1)
    return (f"did you mean '{close[0]}'?" if close
            else f"expected one of {', '.join(known)}")


def _named(raw: object, where: str) -> str:
    """``where`` (``<set>: measurements[<i>]``) with the entry's file, when it names one:
    every message of an entry names the file as well as the index."""
    file = raw.get("file") if isinstance(raw, dict) else None
    return f"{where} ({file})" if isinstance(file, str) and file else where


def _entry_options(raw: object, where: str) -> dict[str, Any]:
    """An entry's keys checked for names and types (values of ``dof``/``input`` too);
    ``where`` names the entry (:func:`_named`)."""
    if not isinstance(raw, dict):
        raise DataError(f"{where}: {format_value(raw)}: expected a mapping with file, dof")
    for key in raw:
        if key not in ENTRY_KEYS:
            raise DataError(f"{where}: {key!s}: unknown key; {_unknown(key, ENTRY_KEYS)}")
    if "file" not in raw:
        raise DataError(f"{where}: file: missing: expected the measured file's path")
    for key in ("file", "input_channel", "output_channel"):
        if key in raw and not (isinstance(raw[key], str) and raw[key]):
            raise DataError(f"{where}: {key}: {format_value(raw[key])}: expected a "
                            "non-empty string")
    sensor = raw.get("sensor")
    if "sensor" in raw and not (isinstance(sensor, str) and len(sensor) <= 128
                                and re.fullmatch(SENSOR_NAME_PATTERN, sensor)):
        raise DataError(f"{where}: sensor: {format_value(sensor)}: expected the name of the "
                        "table sensor that read it (letters, digits, _-:., at most 128)")
    for key in ("dof", "input"):
        if key in raw and raw[key] not in dofs.TABLE_DOFS:
            raise DataError(f"{where}: {key}: {format_value(raw[key])}: expected one of "
                            f"{', '.join(dofs.TABLE_DOFS)}")
    averages = raw.get("averages")
    if averages is not None and (isinstance(averages, bool) or not isinstance(averages, int)
                                 or averages < 1):
        raise DataError(f"{where}: averages: {format_value(averages)}: expected an integer "
                        ">= 1")
    return raw


def _entry(raw: object, i: int, source: Path) -> SetEntry:
    where = _named(raw, f"{source}: measurements[{i}]")
    options = _entry_options(raw, where)
    path = source.parent / options["file"]
    if not path.is_file():
        state = "not a regular file" if path.exists() else "not found"
        raise DataError(f"{where}: file: {path}: {state}: expected the measured file "
                        "(relative to the set file)")
    try:
        m = read_measurement(path, options.get("dof"),
                             input_channel=options.get("input_channel"),
                             output_channel=options.get("output_channel"),
                             input_dof=options.get("input"))
    except DataError as exc:
        raise DataError(f"{where}: {exc}") from None
    sensor = options.get("sensor") or options.get("output_channel") or default_sensor(m.dof)
    return SetEntry(m, m.dof, driven(options.get("input"), m, where), sensor, str(path),
                    options.get("averages"), options["file"])


def driven(given: str | None, m: Measurement, where: str) -> str:
    """The ground DOF driven: the one ``given`` (a set entry's ``input``) and the one the
    file states (``m.input_dof``, a ``# input:`` line) must agree; default ``m.dof``."""
    if given is not None and m.input_dof is not None and given != m.input_dof:
        raise DataError(f"{where}: input: {given}: the file says input {m.input_dof}: "
                        "expected the ground DOF the file measured")
    return given or m.input_dof or m.dof


def read_measurement_set(path: str | Path) -> MeasurementSet:
    """Read a set file and every measurement it names (layout in the module docstring).

    Raises
    ------
    DataError
        One line naming the entry and the key: an unknown key (the closest suggested), a
        value of the wrong type, a missing file, a file a reader refuses, an empty list or
        one longer than :data:`MAX_ENTRIES`, the same measurement twice, a sensor of two
        DOFs or named after a DOF.
    """
    path = Path(path)
    data = _yaml(path)
    if not isinstance(data, dict):
        raise DataError(f"{path}: top level is {type(data).__name__}: expected a mapping "
                        "with 'measurements'")
    for key in data:
        if key != "measurements":
            raise DataError(f"{path}: {key!s}: unknown key; {_unknown(key, ('measurements',))}")
    entries = data.get("measurements")
    if not isinstance(entries, list):
        raise DataError(f"{path}: measurements: {format_value(entries)}: expected a list of "
                        "entries (file, dof)")
    if len(entries) > MAX_ENTRIES:
        raise DataError(f"{path}: measurements: {len(entries)} entries: expected at most "
                        f"{MAX_ENTRIES}")
    out = tuple(_entry(raw, i, path) for i, raw in enumerate(entries))
    check_entries(out, str(path))
    return MeasurementSet(out, path.stem, str(path))


def single_measurement_set(path: str | Path, dof: str | None, *,
                           input_channel: str | None = None,
                           output_channel: str | None = None) -> MeasurementSet:
    """One measured file as a set of one (``hamsas fit FILE --dof D``): its DOF from
    ``dof`` or the file (:func:`~hamsas_cli.io.data_file.resolve_dof`), ground in that DOF
    or in the one the file states (``# input:``: off the diagonal)."""
    path = Path(path)
    m = read_measurement(path, dof, input_channel=input_channel, output_channel=output_channel)
    entry = SetEntry(m, m.dof, driven(None, m, str(path)),
                     output_channel or default_sensor(m.dof), str(path))
    return MeasurementSet((entry,), path.stem, str(path))
