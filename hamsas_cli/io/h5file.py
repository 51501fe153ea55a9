"""HDF5 files created so that a full disk or a file-size limit is an ordinary error.

When a write of the HDF5 library fails (ENOSPC on a full disk, EFBIG past ``ulimit -f``),
the library's state is left broken: closing the file fails again, every object freed
afterwards prints an "Exception ignored in ... __dealloc__" block (667 lines for
``noise``), and the interpreter dies of a segmentation fault at exit, when the library
tries once more to flush the file. So the library never sees a failed write here: it
writes through :class:`DiskSink`, a file object that keeps the first OS error and goes
on in memory, and the error is raised, as a plain :class:`OSError` naming the file,
once the library has closed the file cleanly. The CLI turns it into one line and exit
code 2 (``hamsas_cli.cli.app.USER_ERRNOS``); :func:`atomic_h5` leaves nothing behind.
"""

from __future__ import annotations

import contextlib
import io
import os
from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING, Any

from hamsas_cli.io.atomic import atomic_path

if TYPE_CHECKING:
    import h5py


class DiskSink(io.RawIOBase):
    """A binary file for h5py's ``fileobj`` driver that keeps the first OS error of a
    write or truncate (:attr:`error`) from the HDF5 library.

    From that error on, the file goes on in memory (what reached the disk is read back
    once), so that the library reads what it wrote and closes the file cleanly; the file
    is not published anyway. Until then every call goes straight to the disk.
    """

    def __init__(self, path: Path) -> None:
        super().__init__()
        self._io: Any = open(path, "w+b", buffering=0)  # noqa: SIM115 (closed by close())
        self._disk = self._io
        self.error: OSError | None = None

    def readable(self) -> bool:
        return True

    def writable(self) -> bool:
        return True

    def seekable(self) -> bool:
        return True

    def _to_memory(self, exc: OSError, position: int) -> None:
        """Keep ``exc``; continue in memory, at ``position``, from what the disk holds."""
        self.error = exc
        self._disk.seek(0)
        self._io = io.BytesIO(self._disk.read())
        self._io.seek(position)

    def readinto(self, buffer: Any) -> int:
        return self._io.readinto(buffer) or 0

    def write(self, data: Any) -> int:
        view = memoryview(data).cast("B")
        start = self._io.tell()
        try:
            done = 0
            while done < len(view):  # a raw write may write less than asked
                done += self._io.write(view[done:]) or 0
        except OSError as exc:
            self._to_memory(exc, start)
            self._io.write(view)
        return len(view)

    def seek(self, offset: int, whence: int = os.SEEK_SET) -> int:
        return self._io.seek(offset, whence)

    def tell(self) -> int:
        return self._io.tell()

    def truncate(self, size: int | None = None) -> int:
        try:
            return self._io.truncate(size)
        except OSError as exc:
            self._to_memory(exc, self._disk.tell())
            return self._io.truncate(size)

    def flush(self) -> None:
        pass

    def close(self) -> None:
        if not self.closed:
            self._disk.close()
            self._io = self._disk
        super().close()


@contextlib.contextmanager
def created_h5(tmp: Path, shown: str | Path, **kwargs: Any) -> Iterator[h5py.File]:
    """A new HDF5 file at ``tmp`` (h5py keywords: ``libver``); a disk error while it is
    written is raised after the file is closed, as ``OSError(errno, strerror, shown)``."""
    import h5py  # loads late (start-up: benchmarks/bench_startup.py)

    sink = DiskSink(Path(tmp))
    try:
        with h5py.File(sink, "w", **kwargs) as f:
            yield f
    except Exception:
        if sink.error is None:  # else a consequence of the dropped write: the disk error
            raise
    finally:
        sink.close()
    if sink.error is not None:
        raise OSError(sink.error.errno, sink.error.strerror, str(shown))


@contextlib.contextmanager
def atomic_h5(path: str | Path, **kwargs: Any) -> Iterator[h5py.File]:
    """:func:`created_h5` at a private path, renamed to ``path`` only when whole
    (:func:`hamsas_cli.io.atomic.atomic_path`)."""
    with atomic_path(path) as tmp, created_h5(tmp, path, **kwargs) as f:
        yield f
