"""A ``transmissibility.h5`` written by hamsas, read as a measurement (one diagonal element).

Hostile files (issue 12): the file is read into memory once and checked against its schema
before HDF5 decodes it, and HDF5 itself runs in a process of its own with a time and memory
limit (:func:`read_hamsas_h5`).
"""

from __future__ import annotations

import io
import math
import multiprocessing
import os
import signal
import sys
import traceback
import warnings
from multiprocessing.connection import Connection
from pathlib import Path

import h5py
import numpy as np

from hamsas_cli import dofs
from hamsas_cli.errors import DataError
from hamsas_cli.fit.measurement import (
    MAX_POINTS,
    Measurement,
    too_many_points,
    validate_measurement,
)
from hamsas_cli.io.data_file import one_line, read_file_bytes
from hamsas_cli.io.hdf5 import SCHEMA, SCHEMA_VERSION

try:
    import resource  # Unix: the memory cap of the HDF5 reader process
except ImportError:  # pragma: no cover - Windows
    resource = None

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


def _h5_element(f: h5py.File, path: Path, dof: str, data: bytes, input_dof: str | None = None
                ) -> tuple[np.ndarray, np.ndarray]:
    """Frequencies and the element table ``dof`` <- ground ``input_dof`` (default: ``dof``,
    the diagonal) of a checked hamsas file."""
    schema = _h5_attribute(f, "schema")
    version = _h5_attribute(f, "schema_version")
    if schema != SCHEMA:
        raise _h5_not_ours(path, f"schema = {one_line(schema)[:60]!r}")
    if not isinstance(version, (int, np.integer)) or int(version) != SCHEMA_VERSION:
        raise _h5_not_ours(path, f"schema_version = {one_line(version)[:20]}: this hamsas "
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
    if dof not in outputs:
        raise DataError(f"{path}: dof: {dof!r}: expected one of {outputs}")
    ground = dof if input_dof is None else input_dof
    if ground not in inputs:
        raise DataError(f"{path}: input: {ground!r}: expected one of {inputs}")
    element = values[:, outputs.index(dof), inputs.index(ground)]
    if ground != dof and not np.any(element):
        raise DataError(f"{path}: {dof} <- ground {ground}: 0 at every point (the model that "
                        "wrote it has no such coupling): expected a transfer function to fit")
    return freq[()], element


def _h5_read(data: bytes, path: Path, dof: str, input_dof: str | None = None
             ) -> tuple[np.ndarray, np.ndarray]:
    """Check and read the bytes of a hamsas file (in the reader process): frequencies and
    the element ``dof`` <- ``input_dof``, or a one-line DataError."""
    if not data.startswith(b"\x89HDF\r\n\x1a\n"):
        raise DataError(f"{path}: cannot open as HDF5 (no HDF5 signature at byte 0; expected a "
                        "hamsas result file)")
    try:  # the superblock and the root group: a truncated file is found here
        f = h5py.File(io.BytesIO(data), "r")
    except _H5_ERRORS as exc:
        raise DataError(f"{path}: cannot open as HDF5 ({one_line(exc)}; expected a hamsas "
                        "result file)") from None
    try:
        with f:
            fault = _global_heap_fault(data)  # before any string is read
            if fault is not None:
                raise DataError(f"{path}: {fault} (a damaged HDF5 file)")
            return _h5_element(f, path, dof, data, input_dof)
    except DataError:
        raise
    except _H5_ERRORS as exc:
        raise DataError(f"{path}: damaged HDF5 file ({type(exc).__name__}: {one_line(exc)}); "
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


def _h5_child(send: Connection, data: bytes, path: Path, dof: str,
              input_dof: str | None) -> None:
    """The reader process: ``("ok", arrays)``, ``("error", message)`` or ``("bug",
    traceback)`` through ``send``; an interrupt ends it without a word."""
    try:
        _limit_memory(H5_READ_MEMORY_BYTES)
        send.send(("ok", _h5_read(data, path, dof, input_dof)))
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


def _h5_isolated(data: bytes, path: Path, dof: str, input_dof: str | None = None
                 ) -> tuple[np.ndarray, np.ndarray]:
    """:func:`_h5_read` in a forked process, so that what HDF5's C code does on a damaged
    file (loop for ever, allocate gigabytes, crash: all seen with HDF5 2.0) ends in one line
    after at most :data:`H5_READ_TIMEOUT_S`. Without fork (Windows), or inside a daemonic
    process (which may have no children), in this process."""
    if ("fork" not in multiprocessing.get_all_start_methods()
            or multiprocessing.current_process().daemon):
        return _h5_read(data, path, dof, input_dof)
    context = multiprocessing.get_context("fork")
    receive, send = context.Pipe(duplex=False)
    for stream in (sys.stdout, sys.stderr):  # else the child flushes their copy too
        if stream is not None:
            stream.flush()
    with warnings.catch_warnings():  # Python >= 3.12 warns of fork with threads (BLAS's)
        warnings.simplefilter("ignore", DeprecationWarning)
        process = context.Process(target=_h5_child, args=(send, data, path, dof, input_dof),
                                  daemon=True)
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


def read_hamsas_h5(path: str | Path, dof: str, input_dof: str | None = None) -> Measurement:
    """The element table ``dof`` <- ground ``input_dof`` of a ``transmissibility.h5`` written
    by hamsas (``input_dof`` None: the diagonal element ``dof``; a set entry's ``input:``
    reads its off-diagonal element, never the diagonal in its place).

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
    data = read_file_bytes(path, "a hamsas transmissibility.h5")
    frequency, values = _h5_isolated(data, path, dof, input_dof)
    return validate_measurement(frequency, values, None, dof, str(path))

