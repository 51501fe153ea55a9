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
line ``hamsas synth`` writes, ``# hamsas synth: x transmissibility, ...``) says which DOF the
file measured (:func:`stated_dof`): it is used when no DOF is given, and a DOF given that
contradicts it is refused.

DTT XML is read through dttxml's ``DiagAccess.xfer(B, A)``: a swept-sine transfer function
as stored, or an FFT one from the CSD and the ASD of A (:func:`read_dtt_xml`); DTT's text
export of a transfer function is ``f Re Im`` rows (:func:`parse_dtt_text`).

Hostile files (issue 12): only a regular file of at most :data:`MAX_FILE_BYTES` is read; a
UTF-8 byte-order mark is dropped; text parsing stops at the first row past
:data:`~hamsas_cli.fit.measurement.MAX_POINTS`; :func:`read_measurement` asks for
:data:`~hamsas_cli.fit.measurement.MIN_USABLE_POINTS` points with coherence > 0; a hamsas
HDF5 file is checked against its schema before use, and read in a process of its own
(:func:`read_hamsas_h5`); DTT XML is parsed from the bytes read, by expat, which fetches no
external entity and caps entity expansion.
"""

from __future__ import annotations

import difflib
import io
import json
import math
import multiprocessing
import os
import re
import signal
import sys
import traceback
import warnings
from collections.abc import Sequence
from dataclasses import dataclass
from multiprocessing.connection import Connection
from pathlib import Path

import h5py
import numpy as np

from hamsas_cli import dofs
from hamsas_cli.errors import DataError
from hamsas_cli.fit.measurement import (
    MAX_POINTS,
    Measurement,
    require_usable_points,
    too_many_points,
    validate_measurement,
)
from hamsas_cli.io.atomic import atomic_path
from hamsas_cli.io.hdf5 import SCHEMA, SCHEMA_VERSION
from hamsas_cli.tables import read_bytes, read_text

try:
    import resource  # Unix: the memory cap of the HDF5 reader process
except ImportError:  # pragma: no cover - Windows
    resource = None

CSV_COLUMNS: tuple[str, ...] = (
    "frequency_hz", "real", "imag", "magnitude_db", "phase_deg", "coherence",
)
"""Every column name the CSV reader knows."""


MAX_FILE_BYTES = 64 * 2**20
"""Largest measured file read at all [bytes]: 20000 points (:data:`MAX_POINTS`) of any
format take a few MB; a bigger file is refused before it is read into memory."""


def _one_line(text: object) -> str:
    """A foreign message (a parser's exception) on one line, at most 200 characters."""
    flat = " ".join(str(text).split())
    return flat if len(flat) <= 200 else flat[:197] + "..."


def _printable(message: str) -> str:
    """``message`` with every line break or control character escaped (a channel name
    read from a file may hold one): a DataError stays one line whatever the file says."""
    if message.isprintable():
        return message
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in message)


def _read_bytes(path: Path, what: str) -> bytes:
    """The bytes of a regular file of at most :data:`MAX_FILE_BYTES`, or one line
    (:func:`hamsas_cli.tables.read_bytes`: a FIFO, a device or a directory is refused
    before a byte is read, and no more than the limit is ever read)."""
    return read_bytes(path, what, DataError, MAX_FILE_BYTES)


def _measured_text(path: Path, what: str) -> str:
    """A measured text file's contents (regular, UTF-8, at most :data:`MAX_FILE_BYTES`)."""
    return read_text(path, what, max_bytes=MAX_FILE_BYTES)


def _data_lines(lines: Sequence[str]) -> int:
    """How many lines are neither blank nor ``#`` comments."""
    return sum(1 for raw in lines if (line := raw.strip()) and not line.startswith("#"))


def _refuse_too_many(source: str, number: int, lines: Sequence[str], before: int) -> None:
    """Stop parsing at line ``number``, the first row past :data:`MAX_POINTS`: count the
    remaining rows (no parsing) for the message."""
    total = before + _data_lines(lines[number - 1:])
    raise DataError(f"{source}: line {number}: {total} data rows: {too_many_points()}")


# --------------------------------------------------------------------------- CSV
_STATED_DOF = re.compile(r"#\s*(?:dof:\s*(\S+)|hamsas synth:\s*(\S+) transmissibility\b.*)")
"""A comment stating the file's DOF: ``# dof: x`` or ``hamsas synth``'s first line."""


def stated_dof(lines: Sequence[str], source: str) -> tuple[str, int] | None:
    """The DOF a text file's comments state, and its line number (1-based), or None.

    ``# dof: <d>`` or ``# hamsas synth: <d> transmissibility, ...``, the first one found;
    a stated DOF that is none of :data:`~hamsas_cli.dofs.TABLE_DOFS` is one line.
    """
    for number, raw in enumerate(lines, start=1):
        match = _STATED_DOF.fullmatch(raw.strip())
        if match is None:
            continue
        dof = match.group(1) or match.group(2)
        if dof not in dofs.TABLE_DOFS:
            raise DataError(f"{source}: line {number}: dof {dof!r} stated: expected one of "
                            f"{', '.join(dofs.TABLE_DOFS)}")
        return dof, number
    return None


def resolve_dof(given: str | None, stated: tuple[str, int] | None, source: str) -> str:
    """The DOF of a measurement: the one ``given`` (``--dof``, a set entry's ``dof``) and
    the one the file ``stated`` (:func:`stated_dof`) must agree; one of them is needed.

    Raises
    ------
    DataError
        ``given`` contradicts the file, or neither says a DOF.
    """
    if stated is None and given is None:
        raise DataError(f"{source}: no DOF: the file does not say which DOF it measured; "
                        f"expected --dof (one of {', '.join(dofs.TABLE_DOFS)}), or a "
                        "'# dof: <d>' comment line in the file")
    if stated is None:
        return given
    if given is not None and given != stated[0]:
        raise DataError(f"{source}: line {stated[1]}: the file says dof {stated[0]}, dof "
                        f"{given} was given: expected the DOF the file measured (drop "
                        "--dof, or correct it)")
    return stated[0]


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
    None: the DOF the file states (:func:`resolve_dof`)."""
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
            _refuse_too_many(source, number, text_lines, len(rows))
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
    return validate_measurement(col["frequency_hz"], values, col.get("coherence"), dof, source,
                                locations=lines)


def read_csv(path: str | Path, dof: str | None) -> Measurement:
    """Read a measured-transmissibility CSV file (see :func:`parse_csv`)."""
    path = Path(path)
    return parse_csv(_measured_text(path, "a measured-transmissibility file"), dof, str(path))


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


# --------------------------------------------------------------------------- HDF5
_H5_ERRORS = (OSError, KeyError, ValueError, TypeError, RuntimeError, IndexError,
              OverflowError, MemoryError)
"""What h5py raises on a damaged file (HDF5's error stack as OSError, KeyError, ...)."""

H5_READ_TIMEOUT_S = 30.0
"""Longest an HDF5 read may take [s]: a 20000-point file reads in well under a second."""

H5_READ_MEMORY_BYTES = 2**30
"""Memory the HDF5 read may take beyond what the process holds [bytes]: a damaged string
length makes HDF5 allocate and clear 4 GB before it notices the mismatch."""

_GCOL = b"GCOL\x01\x00\x00\x00"
"""Signature and version 1 of an HDF5 global heap collection (variable-length strings)."""

_HEAP_ID = 16
"""Bytes of a variable-length string as stored: length (4), collection address (8), index
(4), for h5py's 8-byte file addresses."""

_MAX_NAME = 64
"""Longest DOF name accepted in ``output_dofs``/``input_dofs`` [bytes] (they have 1 or 2)."""


def _global_heap_fault(data: bytes) -> str | None:
    """Where a global heap collection of ``data`` is damaged so that HDF5 would loop, or None.

    HDF5 walks the objects of a collection (16-byte header: index, references, reserved,
    size; the data padded to 8 bytes) by their sizes; the free-space object (index 0) counts
    its own header. A damaged size can stop the walk in place, and HDF5 2.0 then spins for
    ever: the hang of issue 12, a byte flipped in a string's size or in the collection's
    own. This walk is the same, bounded, and asks each collection to end exactly where its
    header says. It assumes 8-byte lengths (h5py's default: every file hamsas writes).
    """
    start = data.find(_GCOL)
    while start >= 0:
        size = int.from_bytes(data[start + 8:start + 16], "little")
        end = start + size
        where = f"global heap collection at byte {start}"
        if size < 4096 or end > len(data):
            return (f"{where}: size {size}: expected at least 4096 bytes ending inside the "
                    f"file ({len(data)} bytes; truncated?)")
        p = start + 16
        while end - p >= 16:
            index = int.from_bytes(data[p:p + 2], "little")
            length = int.from_bytes(data[p + 8:p + 16], "little")
            need = 16 + -(-length // 8) * 8 if index else length
            if need == 0 or p + need > end:
                return (f"{where}: object at byte {p}: size {length}: expected one ending "
                        f"inside the collection (byte {end})")
            p += need
        start = data.find(_GCOL, end)
    return None


def _h5_not_ours(path: Path, what: str) -> DataError:
    return DataError(f"{path}: {what}: not a hamsas transmissibility file (schema "
                     f"{SCHEMA!r} version {SCHEMA_VERSION}: expected datasets frequency_hz (N,), "
                     "transmissibility (N, outputs, inputs) complex, output_dofs, input_dofs)")


def _h5_dataset(f: h5py.File, path: Path, name: str, size: int) -> h5py.Dataset:
    """Dataset ``name`` of ``f``, its declared storage checked against the file's ``size``
    (every byte it says it has inside the file; no more chunks than its shape needs)."""
    if name not in f:
        raise _h5_not_ours(path, f"no dataset {name!r}")
    ds = f.get(name, getclass=False)
    if ds is None:
        raise DataError(f"{path}: dataset {name!r}: its link is there, the object cannot be "
                        "opened: damaged HDF5 file")
    if not isinstance(ds, h5py.Dataset):
        raise _h5_not_ours(path, f"{name!r} is a {type(ds).__name__}")
    if ds.chunks is None:
        offset = ds.id.get_offset()
        stored = ds.id.get_storage_size()
        if offset is None or offset + stored > size:
            raise DataError(f"{path}: dataset {name!r}: stored at byte {offset} ({stored} "
                            f"bytes): expected inside the file ({size} bytes; truncated?)")
        return ds
    needed = math.prod(-(-n // c) for n, c in zip(ds.shape, ds.chunks, strict=True))
    chunks = ds.id.get_num_chunks()
    if chunks > needed:
        raise DataError(f"{path}: dataset {name!r}: {chunks} chunks: expected at most {needed} "
                        f"for shape {ds.shape}")
    for k in range(chunks):
        chunk = ds.id.get_chunk_info(k)
        if chunk.byte_offset is None or chunk.byte_offset + chunk.size > size:
            raise DataError(f"{path}: dataset {name!r}: chunk {k} at byte {chunk.byte_offset} "
                            f"({chunk.size} bytes): expected inside the file ({size} bytes; "
                            "truncated?)")
    return ds


def _h5_names(f: h5py.File, path: Path, name: str, data: bytes) -> tuple[str, ...]:
    """The DOF names of ``output_dofs``/``input_dofs``: a 1-D dataset of strings, each
    variable-length one's stored length checked in the raw bytes before HDF5 reads it."""
    ds = _h5_dataset(f, path, name, len(data))
    string = h5py.check_string_dtype(ds.dtype)
    if ds.ndim != 1 or not 1 <= ds.shape[0] <= len(dofs.TABLE_DOFS) or string is None:
        raise _h5_not_ours(path, f"{name!r} of shape {ds.shape} and type {ds.dtype}")
    if string.length is None:  # variable length: contiguous heap IDs (h5py writes no other)
        offset = ds.id.get_offset()
        if ds.chunks is not None or offset is None or \
                ds.id.get_storage_size() != _HEAP_ID * ds.shape[0]:
            raise _h5_not_ours(path, f"{name!r} stored as {ds.chunks or 'contiguous'} "
                               f"({ds.id.get_storage_size()} bytes)")
        for k in range(ds.shape[0]):
            at = offset + _HEAP_ID * k
            length = int.from_bytes(data[at:at + 4], "little")
            if length > _MAX_NAME:
                raise DataError(f"{path}: {name}[{k}]: stored length {length}: expected a DOF "
                                f"name of at most {_MAX_NAME} bytes (damaged file?)")
    out = []
    for raw in ds[()]:
        value = raw.decode("utf-8") if isinstance(raw, bytes) else str(raw)
        if value not in dofs.TABLE_DOFS or value in out:
            raise DataError(f"{path}: {name}: {value[:20]!r}: expected each of "
                            f"{', '.join(dofs.TABLE_DOFS)} at most once")
        out.append(value)
    return tuple(out)


def _h5_attribute(f: h5py.File, name: str) -> object:
    """Root attribute ``name`` if it is a scalar string or integer (None otherwise), its
    declared shape and type checked before it is read."""
    if name not in f.attrs:
        return None
    aid = f.attrs.get_id(name)
    dtype = aid.dtype
    if aid.shape != () or not (h5py.check_string_dtype(dtype) or dtype.kind in "iu"):
        return None
    value = f.attrs[name]
    return value.decode("utf-8") if isinstance(value, bytes) else value


def _h5_element(f: h5py.File, path: Path, dof: str, data: bytes
                ) -> tuple[np.ndarray, np.ndarray]:
    """Frequencies and the diagonal element ``dof`` of a checked hamsas file."""
    schema = _h5_attribute(f, "schema")
    version = _h5_attribute(f, "schema_version")
    if schema != SCHEMA:
        raise _h5_not_ours(path, f"schema = {_one_line(schema)[:60]!r}")
    if not isinstance(version, (int, np.integer)) or int(version) != SCHEMA_VERSION:
        raise _h5_not_ours(path, f"schema_version = {_one_line(version)[:20]}: this hamsas "
                           f"reads {SCHEMA_VERSION}")
    outputs = _h5_names(f, path, "output_dofs", data)
    inputs = _h5_names(f, path, "input_dofs", data)
    freq = _h5_dataset(f, path, "frequency_hz", len(data))
    values = _h5_dataset(f, path, "transmissibility", len(data))
    if freq.ndim != 1 or freq.dtype.kind != "f" or not 1 <= freq.shape[0] <= MAX_POINTS:
        if freq.ndim == 1 and freq.shape[0] > MAX_POINTS:
            raise DataError(f"{path}: frequency_hz: {freq.shape[0]} points: "
                            f"{too_many_points()}")
        raise _h5_not_ours(path, f"frequency_hz of shape {freq.shape} and type {freq.dtype}")
    expected = (freq.shape[0], len(outputs), len(inputs))
    if values.shape != expected or values.dtype.kind != "c":
        raise _h5_not_ours(path, f"transmissibility of shape {values.shape} and type "
                           f"{values.dtype} (expected {expected} complex)")
    if dof not in outputs or dof not in inputs:
        raise DataError(f"{path}: dof: {dof!r}: expected one of {outputs}")
    return freq[()], values[:, outputs.index(dof), inputs.index(dof)]


def _h5_read(data: bytes, path: Path, dof: str) -> tuple[np.ndarray, np.ndarray]:
    """Check and read the bytes of a hamsas file (in the reader process): frequencies and
    the element ``dof``, or a one-line DataError."""
    if not data.startswith(b"\x89HDF\r\n\x1a\n"):
        raise DataError(f"{path}: cannot open as HDF5 (no HDF5 signature at byte 0; expected a "
                        "hamsas result file)")
    try:  # the superblock and the root group: a truncated file is found here
        f = h5py.File(io.BytesIO(data), "r")
    except _H5_ERRORS as exc:
        raise DataError(f"{path}: cannot open as HDF5 ({_one_line(exc)}; expected a hamsas "
                        "result file)") from None
    try:
        with f:
            fault = _global_heap_fault(data)  # before any string is read
            if fault is not None:
                raise DataError(f"{path}: {fault} (a damaged HDF5 file)")
            return _h5_element(f, path, dof, data)
    except DataError:
        raise
    except _H5_ERRORS as exc:
        raise DataError(f"{path}: damaged HDF5 file ({type(exc).__name__}: {_one_line(exc)}); "
                        "expected a hamsas transmissibility file") from None


def _limit_memory(extra: int) -> None:
    """Cap this process's address space at its present size plus ``extra`` bytes (Linux;
    elsewhere nothing is capped)."""
    if resource is None:
        return
    try:
        with open("/proc/self/statm", encoding="ascii") as statm:
            now = int(statm.read().split()[0]) * os.sysconf("SC_PAGE_SIZE")
        _, hard = resource.getrlimit(resource.RLIMIT_AS)
        cap = now + extra if hard == resource.RLIM_INFINITY else min(now + extra, hard)
        resource.setrlimit(resource.RLIMIT_AS, (cap, hard))
    except (OSError, ValueError, IndexError):
        pass


def _h5_child(send: Connection, data: bytes, path: Path, dof: str) -> None:
    """The reader process: ``("ok", arrays)``, ``("error", message)`` or ``("bug",
    traceback)`` through ``send``; an interrupt ends it without a word."""
    try:
        _limit_memory(H5_READ_MEMORY_BYTES)
        send.send(("ok", _h5_read(data, path, dof)))
    except DataError as exc:
        send.send(("error", str(exc)))
    except Exception:  # a bug of this reader: shown, not turned into a data error
        send.send(("bug", traceback.format_exc()))
    except BaseException:  # interrupted (SIGINT, SIGTERM): the parent reports it
        pass
    finally:
        send.close()


def _ending(code: int | None) -> str:
    """How a process ended, for a message: ``SIGSEGV`` or ``exit code 1``."""
    if code is not None and code < 0:
        try:
            return signal.Signals(-code).name
        except ValueError:
            pass
    return f"exit code {code}"


def _h5_isolated(data: bytes, path: Path, dof: str) -> tuple[np.ndarray, np.ndarray]:
    """:func:`_h5_read` in a forked process, so that what HDF5's C code does on a damaged
    file (loop for ever, allocate gigabytes, crash: all seen with HDF5 2.0) ends in one line
    after at most :data:`H5_READ_TIMEOUT_S`. Without fork (Windows), or inside a daemonic
    process (which may have no children), in this process."""
    if ("fork" not in multiprocessing.get_all_start_methods()
            or multiprocessing.current_process().daemon):
        return _h5_read(data, path, dof)
    context = multiprocessing.get_context("fork")
    receive, send = context.Pipe(duplex=False)
    for stream in (sys.stdout, sys.stderr):  # else the child flushes their copy too
        if stream is not None:
            stream.flush()
    with warnings.catch_warnings():  # Python >= 3.12 warns of fork with threads (BLAS's)
        warnings.simplefilter("ignore", DeprecationWarning)
        process = context.Process(target=_h5_child, args=(send, data, path, dof), daemon=True)
        process.start()
    send.close()
    try:
        if not receive.poll(H5_READ_TIMEOUT_S):
            raise DataError(f"{path}: HDF5 did not finish reading it in {H5_READ_TIMEOUT_S:g} "
                            "s (a damaged file can make it loop): expected a hamsas "
                            "transmissibility file")
        try:
            kind, payload = receive.recv()
        except EOFError:
            process.join(H5_READ_TIMEOUT_S)
            how = _ending(process.exitcode)
            raise DataError(f"{path}: the HDF5 library crashed reading it ({how}): a damaged "
                            "file; expected a hamsas transmissibility file") from None
    finally:
        if process.is_alive():
            process.kill()
        process.join()
        receive.close()
    if kind == "error":
        raise DataError(payload)
    if kind == "bug":
        raise RuntimeError(f"the HDF5 reader process failed on {path}:\n{payload}")
    return payload


def read_hamsas_h5(path: str | Path, dof: str) -> Measurement:
    """The diagonal element ``dof`` of a ``transmissibility.h5`` written by hamsas.

    The file is read into memory once (a regular file of at most :data:`MAX_FILE_BYTES`)
    and checked before HDF5 decodes what the fit needs: the global heap (the strings) is
    walked first (:func:`_global_heap_fault`); the root attributes ``schema`` and
    ``schema_version``; the datasets ``output_dofs``, ``input_dofs`` (known DOFs, their
    stored lengths bounded), ``frequency_hz`` (N,) float and ``transmissibility`` (N,
    outputs, inputs) complex, each stored inside the file, N at most
    :data:`~hamsas_cli.fit.measurement.MAX_POINTS`. The model and mode groups are not read.
    HDF5 itself runs in a separate process with a time and memory limit
    (:func:`_h5_isolated`). Any failure on the way is one line.
    """
    path = Path(path)
    data = _read_bytes(path, "a hamsas transmissibility.h5")
    frequency, values = _h5_isolated(data, path, dof)
    return validate_measurement(frequency, values, None, dof, str(path))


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
        data = _read_bytes(path, "a DTT XML export")
        try:  # from the bytes read: no second open, no entity or DTD fetched (ElementTree)
            return dttxml.DiagAccess(io.BytesIO(data))
        except Exception as exc:  # a foreign parser at the data boundary: any failure is bad data
            raise DataError(f"{path}: cannot parse as DTT (diaggui) XML "
                            f"({type(exc).__name__}: {_one_line(exc)}); expected a diaggui "
                            ".xml file") from None


@dataclass(frozen=True)
class DttEntry:
    """One measured result of a DTT file (reference traces are not listed).

    ``kind`` is ``"TF"`` (a stored transfer function B/A, swept sine), ``"CSD"`` (a
    cross-spectrum between A and B, FFT) or ``"ASD"`` (channel A alone, ``b`` is None).
    """

    kind: str
    a: str
    b: str | None
    averages: int | None
    coherence: bool


def _measured_results(access, kind: str) -> dict:
    """The results of one kind keyed by channel A, without DTT's reference traces."""
    return {str(a): r for a, r in access.results.get(kind, {}).items() if "(REF" not in str(a)}


def _averages(result) -> int | None:
    n = getattr(result, "averages", None)
    return int(n) if n else None


def dtt_contents(access) -> list[DttEntry]:
    """Every transfer function, cross-spectrum pair (each pair once) and ASD of a DTT file,
    in file order."""
    coh = _measured_results(access, "COH")

    def has_coherence(a: str, b: str) -> bool:
        return ((a in coh and b in coh[a].channelB_inv)
                or (b in coh and a in coh[b].channelB_inv))

    out = []
    for a, tf in _measured_results(access, "TF").items():
        out += [DttEntry("TF", a, str(b), _averages(tf), has_coherence(a, str(b)))
                for b in tf.channelB if str(b) != a]
    seen: set[frozenset[str]] = set()
    for a, csd in _measured_results(access, "CSD").items():
        for b in map(str, csd.channelB):
            if b != a and frozenset((a, b)) not in seen:
                seen.add(frozenset((a, b)))
                out.append(DttEntry("CSD", a, b, _averages(csd), has_coherence(a, b)))
    out += [DttEntry("ASD", a, None, _averages(psd), False)
            for a, psd in _measured_results(access, "PSD").items()]
    return out


_SHOWN = 8
"""Transfer functions named at most in a message (``--list-channels`` lists them all)."""


def dtt_transfer_functions(access) -> list[tuple[str, str, str]]:
    """The (input A, output B, kind) of every transfer function B/A a DTT file gives.

    ``kind`` ``"TF"``: a stored swept-sine result, as stored. ``"CSD"``: an FFT
    cross-spectrum, which gives B/A when the file holds the ASD of A (and A/B when it holds
    the ASD of B); dttxml forms B/A = CSD / ASD_A² (see :func:`read_dtt_xml`).
    """
    asd = set(_measured_results(access, "PSD"))
    pairs: list[tuple[str, str, str]] = []
    for e in dtt_contents(access):
        if e.kind == "TF":
            pairs.append((e.a, str(e.b), "TF"))
        elif e.kind == "CSD":
            pairs += [(a, b, "CSD") for a, b in ((e.a, str(e.b)), (str(e.b), e.a)) if a in asd]
    stored = {(a, b) for a, b, kind in pairs if kind == "TF"}  # dttxml prefers a stored TF
    return [p for p in pairs if p[2] == "TF" or (p[0], p[1]) not in stored]


def dtt_channel_listing(path: str | Path) -> str:
    """What a DTT XML file holds, one line per result (``hamsas fit --list-channels``).

    ``TF  B/A``: a stored transfer function; ``CSD  B/A, A/B``: a cross-spectrum, giving
    each ratio whose denominator has an ASD in the file; ``ASD  A``: a spectrum alone (not
    a transfer function). Each line ends with the coherence (there or not) and the averages.
    """
    path = Path(path)
    if path.suffix.lower() != ".xml":
        raise DataError(f"{path}: --list-channels: file type {path.suffix or '(none)'!r}: "
                        "expected a DTT .xml file")
    access = _dtt_access(path)
    asd = set(_measured_results(access, "PSD"))
    lines = []
    for e in dtt_contents(access):
        avg = f"{e.averages} averages" if e.averages else "averages not stated"
        coh = "coherence" if e.coherence else "no coherence"
        if e.kind == "TF":
            lines.append(f"TF   {e.b}/{e.a}  {coh}, {avg}")
        elif e.kind == "CSD":
            ratios = [f"{b}/{a}" for a, b in ((e.a, e.b), (e.b, e.a)) if a in asd]
            gives = ", ".join(ratios) if ratios else f"{e.b}/{e.a} (no ASD to divide by)"
            lines.append(f"CSD  {gives}  {coh}, {avg}")
        else:
            lines.append(f"ASD  {e.a}  {avg}")
    return "\n".join(lines) if lines else f"{path}: no transfer function, CSD or ASD result"


def read_dtt_xml(
    path: str | Path, dof: str, input_channel: str | None = None,
    output_channel: str | None = None,
) -> Measurement:
    """Transfer function ``output / input`` (DTT's B/A), its coherence and averages from a
    DTT XML file, through dttxml's own ``DiagAccess.xfer(B, A)``.

    ``input_channel`` is the ground sensor (DTT's channel A), ``output_channel`` the table
    sensor (B). When the file gives one transfer function only, both may be omitted.

    A swept-sine file stores B/A. An FFT file stores CSDs and ASDs; dttxml forms
    B/A = S_BA / ASD_A², where DTT's CSD row B of the result with channel A is
    S_AB = <A conj(B)> and S_BA = conj(S_AB) (dttxml ``csd(chn1, chn2)``: chn2 conjugated).
    The 0 Hz (DC) bin of an FFT measurement is dropped. A coherence outside [0, 1] is an
    error naming the pair, the frequency and the value (as for CSV).
    """
    try:
        return _read_dtt_xml(Path(path), dof, input_channel, output_channel)
    except DataError as exc:
        message = _printable(str(exc))  # channel names come from the file
        if message == str(exc):
            raise
        raise DataError(message) from None


def _read_dtt_xml(path: Path, dof: str, input_channel: str | None,
                  output_channel: str | None) -> Measurement:
    access = _dtt_access(path)
    pairs = dtt_transfer_functions(access)
    contents = dtt_contents(access)
    asds = [e.a for e in contents if e.kind == "ASD"]
    if not pairs:
        if asds and not any(e.kind in ("TF", "CSD") for e in contents):
            raise DataError(f"{path}: ASDs only ({', '.join(asds)}): an ASD is not a "
                            "transfer function; expected a DTT swept-sine transfer function "
                            "or an FFT measurement with CSDs (B/A = CSD/ASD_A^2)")
        raise DataError(f"{path}: no transfer-function result: expected a DTT swept-sine or "
                        "FFT measurement with a transfer function or CSDs and ASDs")
    chosen = [(a, b, kind) for a, b, kind in pairs
              if (input_channel is None or a == input_channel)
              and (output_channel is None or b == output_channel)]
    listing = "; ".join(f"{b}/{a}" for a, b, _ in pairs[:_SHOWN])
    if len(pairs) > _SHOWN:
        listing += f"; ... ({len(pairs)} in all: hamsas fit --list-channels {path})"
    if not chosen:
        if input_channel in asds and output_channel in asds:
            raise DataError(f"{path}: channels {output_channel}/{input_channel}: only their "
                            "ASDs are in the file (no CSD or transfer function between them); "
                            f"expected one of {listing} (--output-channel/--input-channel)")
        raise DataError(f"{path}: channels {output_channel}/{input_channel}: not in the file; "
                        f"expected one of {listing} (--output-channel/--input-channel)")
    if len(chosen) > 1:
        raise DataError(f"{path}: {len(chosen)} transfer functions: expected one; choose with "
                        f"--input-channel/--output-channel among {listing}")
    a, b, kind = chosen[0]
    source = f"{path} [{b}/{a}]"
    try:
        xfer = access.xfer(b, a)
        values = np.asarray(xfer.xfer, dtype=complex).reshape(-1)
        f = np.asarray(xfer.FHz, dtype=float).reshape(-1)
        averages = _averages(xfer)
        try:
            coherence = np.asarray(xfer.coh, dtype=float).reshape(-1)
        except KeyError:  # no coherence result for this pair
            coherence = None
    except (KeyError, IndexError, RuntimeError, ValueError) as exc:  # dttxml at the boundary
        raise DataError(f"{source}: dttxml cannot form the transfer function "
                        f"({type(exc).__name__}: {exc}); expected matching CSD/ASD or TF "
                        "results") from None
    if kind == "CSD" and len(f) and f[0] == 0:  # the DC bin of an FFT measurement
        f, values = f[1:], values[1:]
        coherence = coherence[1:] if coherence is not None else None
    return validate_measurement(f, values, coherence, dof, source, averages=averages,
                                locations=[f"{v:.6g} Hz" for v in f])


# --------------------------------------------------------------------------- DTT text
def _numbers(line: str) -> list[float] | None:
    try:
        return [float(cell) for cell in line.split()]
    except ValueError:
        return None


def is_dtt_text(text: str) -> bool:
    """Whether text is a DTT text export: its first line that is not blank nor a ``#``
    comment is numbers separated by blanks (a hamsas CSV starts with a header instead)."""
    for raw in text.removeprefix("\ufeff").splitlines():
        line = raw.strip()
        if line and not line.startswith("#"):
            return _numbers(line) is not None
    return False


def parse_dtt_text(text: str, dof: str | None, source: str = "<txt>") -> Measurement:
    """DTT's text export of one transfer function: rows ``f [Hz]  Re  Im`` separated by
    blanks, no header (``#`` lines and blank lines are skipped). A leading 0 Hz row (the DC
    bin of an FFT export) is dropped. DTT's export of a spectrum (``f  ASD``) is refused.
    ``dof`` None: the DOF a ``# dof: <d>`` comment states (:func:`resolve_dof`)."""
    rows: list[list[float]] = []
    lines: list[str] = []
    text_lines = text.removeprefix("\ufeff").splitlines()
    for number, raw in enumerate(text_lines, start=1):
        line = raw.strip()
        if not line or line.startswith("#"):
            continue
        if len(rows) == MAX_POINTS:
            _refuse_too_many(source, number, text_lines, len(rows))
        row = _numbers(line)
        if row is None:
            raise DataError(f"{source}: line {number}: {line[:40]!r}: expected numbers "
                            "f [Hz], Re, Im separated by blanks (DTT text export)")
        if len(row) == 2 and not rows:
            raise DataError(f"{source}: line {number}: 2 columns: a DTT spectrum (f, ASD) "
                            "export is not a transfer function; expected 3 columns f [Hz], "
                            "Re, Im (DTT's transfer-function text export)")
        if len(row) != 3:
            raise DataError(f"{source}: line {number}: {len(row)} columns: expected 3, "
                            "f [Hz], Re, Im (DTT's text export of one transfer function)")
        for name, value in zip(("f", "Re", "Im"), row, strict=True):
            if not math.isfinite(value):
                raise DataError(f"{source}: line {number}: {name}: {value}: expected a "
                                "finite number")
        rows.append(row)
        lines.append(f"line {number}")
    if not rows:
        raise DataError(f"{source}: no data rows: expected lines f [Hz], Re, Im")
    if rows[0][0] == 0:  # the DC bin of an FFT export
        rows, lines = rows[1:], lines[1:]
    table = np.array(rows).reshape(-1, 3)
    dof = resolve_dof(dof, stated_dof(text_lines, source), source)
    return validate_measurement(table[:, 0], table[:, 1] + 1j * table[:, 2], None, dof,
                                source, locations=lines)


# --------------------------------------------------------------------------- dispatch
def read_measurement(
    path: str | Path, dof: str | None, *, input_channel: str | None = None,
    output_channel: str | None = None,
) -> Measurement:
    """Read measured data by file type: ``.csv``, ``.txt`` (a DTT text export when it starts
    with numbers, else CSV), ``.h5``/``.hdf5``, ``.xml``.

    ``dof`` None: the DOF the file states (a text file's ``# dof:`` comment, a ``hamsas
    synth`` header); an HDF5 or DTT XML file states none, so ``dof`` is then needed.

    Whatever the type, the measurement must have at least
    :data:`~hamsas_cli.fit.measurement.MIN_USABLE_POINTS` points with information
    (:func:`~hamsas_cli.fit.measurement.require_usable_points`) and at most
    :data:`~hamsas_cli.fit.measurement.MAX_POINTS`.
    """
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix in (".h5", ".hdf5", ".xml"):  # no DOF stated: the file is checked first
        m = (read_hamsas_h5(path, dof or "z") if suffix != ".xml"
             else read_dtt_xml(path, dof or "z", input_channel, output_channel))
        resolve_dof(dof, None, m.source)
        return require_usable_points(m)
    if suffix == ".txt":
        text = _measured_text(path, "a measured transfer function (DTT text export or CSV)")
        if is_dtt_text(text):
            return require_usable_points(parse_dtt_text(text, dof, str(path)))
        return require_usable_points(parse_csv(text, dof, str(path)))
    if suffix == ".csv":
        return require_usable_points(read_csv(path, dof))
    raise DataError(f"{path}: file type {suffix or '(none)'!r}: expected .csv, .h5 (hamsas), "
                    ".xml (DTT) or .txt (CSV or DTT text export)")
