"""What every hamsas file says about where it came from (one writer for all schemas).

Root attributes of every HDF5 file (and variables of the MAT export): ``schema``,
``schema_version``, ``hamsas_version``, ``config_yaml`` (the resolved configuration),
``config_hash`` (its SHA-256), ``source`` (the config file or command line it came from),
plus what the schema adds (docs/output.md). The files ``-o FILE`` writes without a run
folder carry it too, and :func:`check_replaceable` reads it back before such a file is
replaced: the state space's HDF5 attribute or MAT variable ``schema``, the synth CSV's
first line, the ``schema`` key of its ``.truth.json``.
"""

from __future__ import annotations

import json
import os
import stat
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from hamsas_cli.errors import DataError
from hamsas_cli.tables import read_text
from hamsas_cli.version import __version__

if TYPE_CHECKING:
    pass


def provenance(schema: str, schema_version: int, *, config_yaml: str, config_hash: str,
               source: str, **extra: Any) -> dict[str, Any]:
    """The root attributes of a file of ``schema`` (the schema's own ones in ``extra``)."""
    return dict(schema=schema, schema_version=schema_version, hamsas_version=__version__,
                config_yaml=config_yaml, config_hash=config_hash, source=source, **extra)


def strings(values: Sequence[str]) -> np.ndarray:
    """A string dataset's values (variable-length UTF-8)."""
    import h5py  # loads late (start-up: benchmarks/bench_startup.py)

    return np.array(values, dtype=h5py.string_dtype())


SYNTH_CSV_STAMP = "# hamsas synth:"
"""The first line of every CSV ``hamsas synth`` writes starts so (its header comment)."""

SYNTH_TRUTH_SCHEMA = "hamsas.synth_truth"
"""The ``schema`` key of the ``.truth.json`` beside a ``hamsas synth`` CSV."""

_HDF5_SIGNATURE = b"\x89HDF\r\n\x1a\n"
_MAT_SIGNATURE = b"MATLAB 5.0 MAT-file"
_PROVENANCE_WHERE = {".h5": "a root attribute schema = hamsas.*",
                     ".hdf5": "a root attribute schema = hamsas.*",
                     ".mat": "a variable schema = hamsas.*",
                     ".csv": f"a first line '{SYNTH_CSV_STAMP} ...'",
                     ".json": f"a key schema = {SYNTH_TRUTH_SCHEMA}"}
"""Where each kind of hamsas file carries its provenance (what :func:`hamsas_schema` reads)."""


def _head(path: Path, n: int) -> bytes:
    """The first ``n`` bytes of a regular file (never a link, FIFO or device)."""
    fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | os.O_NOFOLLOW)
    try:
        if not stat.S_ISREG(os.fstat(fd).st_mode):
            return b""
        return os.read(fd, n)
    finally:
        os.close(fd)


def hamsas_schema(path: Path) -> str | None:
    """The schema that a file hamsas wrote declares (``hamsas.statespace``,
    ``hamsas.synth_csv``, ...), or None for any other file: its provenance is read where
    the writers put it (:data:`_PROVENANCE_WHERE`), never guessed from its name."""
    import h5py  # loads late (start-up: benchmarks/bench_startup.py)

    suffix = path.suffix.lower()
    try:
        head = _head(path, 4096)
        if suffix == ".csv":
            return "hamsas.synth_csv" if head.startswith(SYNTH_CSV_STAMP.encode()) else None
        if suffix in (".h5", ".hdf5") and head.startswith(_HDF5_SIGNATURE):
            with h5py.File(path, "r") as f:
                schema = f.attrs.get("schema")
                schema = schema.decode() if isinstance(schema, bytes) else schema
        elif suffix == ".mat" and head.startswith(_MAT_SIGNATURE):
            from scipy.io import loadmat  # as the MAT writer: only when a .mat is at hand

            schema = loadmat(path, variable_names=["schema"]).get("schema")
            schema = str(schema[0]) if isinstance(schema, np.ndarray) and schema.size else None
        elif suffix == ".json":
            doc = json.loads(read_text(path, "a .truth.json", max_bytes=1 << 20))
            schema = doc.get("schema") if isinstance(doc, dict) else None
        else:
            return None
    except Exception:  # noqa: BLE001  (unreadable, damaged, not its format: not hamsas's)
        return None
    return schema if isinstance(schema, str) and schema.startswith("hamsas.") else None


def check_replaceable(paths: Sequence[Path], force: bool) -> None:
    """Refuse in one line, before anything is written, to write ``-o`` files over what is
    there: a file hamsas did not write (or a link, a folder), even with ``force``; a
    file hamsas wrote, unless ``force``."""
    for path in paths:
        try:
            mode = path.lstat().st_mode
        except FileNotFoundError:
            continue
        except OSError as exc:
            raise DataError(f"{path}: cannot check what is there ({exc.strerror}); expected "
                            "a file name you can write") from None
        schema = hamsas_schema(path) if stat.S_ISREG(mode) else None
        if schema is None:
            kind = ("a symbolic link" if stat.S_ISLNK(mode) else "a folder"
                    if stat.S_ISDIR(mode) else "a file hamsas did not write" if
                    stat.S_ISREG(mode) else "not a regular file")
            where = _PROVENANCE_WHERE.get(path.suffix.lower())
            why = (f"hamsas marks its own by {where}: none there" if where and
                   stat.S_ISREG(mode) else "hamsas writes no such file")
            raise DataError(f"{path}: exists and is {kind} ({why}); "
                            "expected a new file name (hamsas never replaces what it did not "
                            "write, --force or not)")
        if not force:
            raise DataError(f"{path}: exists (a {schema} file hamsas wrote); expected --force "
                            "to replace it, or another -o")
