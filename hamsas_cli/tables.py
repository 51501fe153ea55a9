"""Reading of small CSV tables (spectra, requirements, velocity tables) with one-line errors.

The format, shared by every data file hamsas ships in ``data/seismic/``: lines starting
with ``#`` are comments (the provenance lives there), the first other line is a header of
comma-separated column names, every further line a row of numbers. Any deviation is a
:class:`~hamsas_cli.errors.DataError` naming the file, the line and what was expected.
"""

from __future__ import annotations

import csv
import math
import os
import stat
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hamsas_cli.errors import DataError


@dataclass(frozen=True)
class Table:
    """A CSV table: ``column(name)`` gives a float array; ``comments`` the ``#`` lines.

    A column with a cell that is not a finite number (a text column, or a typo) is kept
    as the first bad cell, and reported only when that column is asked for as numbers.
    """

    path: Path
    names: tuple[str, ...]
    values: dict[str, np.ndarray]
    bad_cells: dict[str, tuple[int, str]]
    comments: tuple[str, ...]

    def __contains__(self, name: str) -> bool:
        return name in self.names

    def column(self, name: str) -> np.ndarray:
        """One numeric column [float]; a one-line DataError if it is absent or not numeric."""
        if name not in self.names:
            raise DataError(f"{self.path}: no column {excerpt(name)!r}: the columns are "
                            f"{shown_columns(self.names)}")
        if name in self.bad_cells:
            line, cell = self.bad_cells[name]
            raise DataError(f"{self.path}: line {line}: {excerpt(name)} = {excerpt(cell)!r}: "
                            "expected a finite number")
        return self.values[name]


def excerpt(text: str, limit: int = 40) -> str:
    """A name or cell read from a file, as an error line quotes it: control characters
    escaped, at most ``limit`` characters (a 3000-character header is not repeated)."""
    text = "".join(c if c.isprintable() else repr(c)[1:-1] for c in text[:limit + 1])
    return text if len(text) <= limit else text[:limit - 3] + "..."


def shown_columns(names: Sequence[str], most: int = 8) -> str:
    """Column names for an error line: each an :func:`excerpt`, at most ``most`` of them."""
    shown = ", ".join(excerpt(n) for n in names[:most])
    return shown + (f", ... ({len(names)} columns)" if len(names) > most else "")


MAX_TEXT_BYTES = 10_000_000
"""Largest text input file [bytes] by default (the largest hamsas ships is ~0.6 MB)."""

MAX_FILE_BYTES = 64 * 2**20
"""Largest measured file read at all [bytes]: 20000 points (``fit.measurement.MAX_POINTS``)
of any format take a few MB; a bigger file is refused before it is read into memory. Its
home is here, beside :data:`MAX_TEXT_BYTES`, so that the command line's size check
(``cli/app.py``) does not import the fit room through ``io/data_file.py``."""


def read_text(path: str | Path, what: str, error: type[Exception] = DataError,
              max_bytes: int = MAX_TEXT_BYTES) -> str:
    """A text file's contents (UTF-8), or a one-line error naming the file.

    The one "read the file or give one line" helper of hamsas. Only a regular file is
    read: it is opened without blocking and checked on the open descriptor, so a FIFO
    (which would wait for a writer forever), a device (``/dev/zero``, endless) or a
    directory is refused before a byte is read; so is a file above ``max_bytes``.

    Parameters
    ----------
    path : str or Path
        The file.
    what : str
        What the file should be, for the message (``"a CSV table"``).
    error : type of Exception
        The error raised (:class:`~hamsas_cli.errors.DataError`,
        :class:`~hamsas_cli.errors.ConfigError`).
    max_bytes : int
        Largest size accepted [bytes] (default :data:`MAX_TEXT_BYTES`, 10 MB).

    Raises
    ------
    error
        ``<path>: file not found (expected <what>)``; ``<path>: is a FIFO, not a regular
        file (expected <what>)``; ``<path>: 12345678 bytes: expected <what> of at most
        10000000 bytes``; or ``<path>: cannot read as a text file (<reason>)`` for a file
        without read permission or one that is not UTF-8.
    """
    data = read_bytes(path, what, error, max_bytes)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        raise error(f"{path}: cannot read as a text file (UnicodeDecodeError: expected "
                    "UTF-8)") from None


def read_bytes(path: str | Path, what: str, error: type[Exception] = DataError,
               max_bytes: int = MAX_TEXT_BYTES) -> bytes:
    """The bytes of a regular file of at most ``max_bytes``, or one line (``error``).

    Opened without blocking and checked on the open descriptor: a FIFO, a device or a
    directory is refused before a byte is read, and no more than the limit is ever read
    (:func:`read_text` decodes them; the measured-data readers use them as they are).
    """
    path = Path(path)
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    except FileNotFoundError:
        raise error(f"{path}: file not found (expected {what})") from None
    except OSError as exc:  # no permission, not a directory on the way, name too long
        reason = exc.strerror or type(exc).__name__
        raise error(f"{path}: cannot read ({reason})") from None
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode):
            raise error(f"{path}: is {_file_kind(info.st_mode)}, not a regular file "
                        f"(expected {what})")
        if info.st_size > max_bytes:
            raise error(f"{path}: {info.st_size} bytes: expected {what} of at most "
                        f"{max_bytes} bytes")
        chunks: list[bytes] = []
        size = 0
        while size <= max_bytes:
            try:
                chunk = os.read(fd, max_bytes + 1 - size)
            except OSError as exc:
                raise error(f"{path}: cannot read "
                            f"({exc.strerror or type(exc).__name__})") from None
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
    finally:
        os.close(fd)
    data = b"".join(chunks)
    if len(data) > max_bytes:  # grew while being read
        raise error(f"{path}: more than {max_bytes} bytes: expected {what} of at most "
                    f"{max_bytes} bytes")
    return data


def _file_kind(mode: int) -> str:
    """What a non-regular file is, for a message."""
    for test, name in ((stat.S_ISDIR, "a directory"), (stat.S_ISFIFO, "a FIFO (named pipe)"),
                       (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"),
                       (stat.S_ISSOCK, "a socket")):
        if test(mode):
            return name
    return "a special file"


def split_column(entry: str | Path) -> tuple[Path, str | None]:
    """``FILE:COLUMN`` -> (FILE, COLUMN); a plain ``FILE`` (or an existing file whose name
    holds a colon) -> (FILE, None). Where a command line names one column of a table."""
    text = str(entry)
    path, sep, column = text.rpartition(":")
    if sep and path and column and "/" not in column and not os.path.exists(text):
        return Path(path), column
    return Path(text), None


def read_table(path: str | Path, required: Sequence[str] = ()) -> Table:
    """Read a CSV table (format in the module docstring).

    Parameters
    ----------
    path : str or Path
        The file.
    required : sequence of str
        Columns that must be present (in any order).

    Raises
    ------
    DataError
        Missing file, missing header or columns, a short/long row, or no data rows.
        (A non-numeric cell is raised by :meth:`Table.column`.)
    """
    path = Path(path)
    text = read_text(path, "a CSV table")
    comments: list[str] = []
    header: list[str] | None = None
    rows: list[list[str]] = []
    lines: list[int] = []
    for number, cells in enumerate(csv.reader(text.splitlines()), start=1):
        if not cells or (len(cells) == 1 and not cells[0].strip()):
            continue
        if cells[0].lstrip().startswith("#"):
            comments.append(",".join(cells).lstrip()[1:].strip())
            continue
        cells = [c.strip() for c in cells]
        if header is None:
            header = cells
            if len(set(header)) != len(header) or not all(header):
                raise DataError(f"{path}: line {number}: header {shown_columns(header)}: "
                                "expected distinct, non-empty column names")
            missing = [name for name in required if name not in header]
            if missing:
                raise DataError(f"{path}: line {number}: columns {shown_columns(header)}: "
                                f"expected also {', '.join(missing)}")
            continue
        if len(cells) != len(header):
            raise DataError(f"{path}: line {number}: {len(cells)} values: expected "
                            f"{len(header)} ({shown_columns(header)})")
        rows.append(cells)
        lines.append(number)
    if header is None or not rows:
        raise DataError(f"{path}: no data rows (expected a header line and rows of numbers)")
    values: dict[str, np.ndarray] = {}
    bad: dict[str, tuple[int, str]] = {}
    for i, name in enumerate(header):
        column = np.full(len(rows), np.nan)
        for k, row in enumerate(rows):
            try:
                column[k] = float(row[i])
            except ValueError:
                pass
            if not math.isfinite(column[k]):
                bad[name] = (lines[k], row[i])
                break
        values[name] = column
    return Table(path, tuple(header), values, bad, tuple(comments))


def check_frequency_axis(table: Table, name: str = "frequency_hz") -> np.ndarray:
    """The frequency column [Hz], checked positive and strictly increasing."""
    f = table.column(name)
    bad = np.flatnonzero(f <= 0)
    if bad.size:
        raise DataError(f"{table.path}: {name} = {f[bad[0]]:g} (row {bad[0] + 1}): expected "
                        "frequencies > 0 Hz")
    step = np.flatnonzero(np.diff(f) <= 0)
    if step.size:
        k = step[0]
        raise DataError(f"{table.path}: {name} = {f[k + 1]:g} after {f[k]:g} (row {k + 2}): "
                        "expected strictly increasing frequencies")
    return f


def check_positive(table: Table, name: str, what: str = "an ASD") -> np.ndarray:
    """A column checked > 0 (an ASD, a velocity): it is interpolated in log-log."""
    values = table.column(name)
    bad = np.flatnonzero(values <= 0)
    if bad.size:
        raise DataError(f"{table.path}: {name} = {values[bad[0]]:g} (row {bad[0] + 1}): "
                        f"expected {what} > 0")
    return values
