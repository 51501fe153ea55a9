"""Atomic writes: a file appears whole under its final name, or not at all.

The file is written inside a private folder that :func:`tempfile.mkdtemp` creates
beside the target: exclusively, with an unpredictable name and mode 0700. Nobody else
can then plant a link or a file at the temporary path, even in a shared output
folder. On success the file is put in place under the final name:

- when nothing was at the final name as the write began, by a hard link, which fails if
  anything appeared there meanwhile (a file a user made while hamsas computed is never
  replaced: one line, the temporary file removed);
- when a file was there (one the caller has checked may be replaced: a ``-o`` file
  hamsas wrote, with ``--force``), by ``os.replace``, which swaps the directory entry
  itself, so a symlink planted at the final name is replaced and its target never
  written.
 On any failure, an exception, Ctrl-C, or SIGTERM (which the CLI
turns into an exception), the private folder is removed and the final name is left as
it was.
"""

from __future__ import annotations

import contextlib
import errno
import os
import shutil
import tempfile
from collections.abc import Iterator
from pathlib import Path

from hamsas_cli import interrupt
from hamsas_cli.errors import DataError


@contextlib.contextmanager
def atomic_path(path: str | Path) -> Iterator[Path]:
    """Yield a private temporary path for ``path``; rename it into place only on success.

    Raises
    ------
    DataError
        If the folder cannot be created or written (one line naming it), or if ``path``
        is an existing folder.
    """
    path = Path(path)
    was_there = os.path.lexists(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        if path.is_dir() and not path.is_symlink():
            raise DataError(f"{path}: is a folder; expected a file name to write")
        private = Path(tempfile.mkdtemp(prefix=f".{path.name}.", suffix=".tmp",
                                        dir=path.parent))
    except (FileExistsError, NotADirectoryError) as exc:
        raise DataError(f"{path}: cannot write there ({exc.strerror}): expected a folder "
                        "path, not an existing file") from None
    except PermissionError:
        raise DataError(f"{path.parent}: not writable: expected a folder you can write "
                        "to") from None
    tmp = private / path.name
    try:
        yield tmp
        interrupt.check()  # a signal whose exception was swallowed: do not publish
        if tmp.is_symlink() or not tmp.is_file():
            raise DataError(f"{tmp}: the temporary file is not a regular file; not renamed")
        _put_in_place(tmp, path, was_there)
    except OSError as exc:
        if exc.filename is not None or exc.errno is None:
            raise
        raise OSError(exc.errno, exc.strerror, str(path)) from None  # a write: name the file
    finally:
        shutil.rmtree(private, ignore_errors=True)


_NO_HARD_LINKS = (errno.EPERM, errno.EOPNOTSUPP, errno.EXDEV, errno.EMLINK)
"""Errors of ``link(2)`` on a file system without hard links (FAT, some FUSE mounts):
there the file is renamed into place, as before (the check at the start still holds)."""


def _put_in_place(tmp: Path, path: Path, was_there: bool) -> None:
    """Publish ``tmp`` as ``path``: a new name only if it is still free (module doc)."""
    if was_there:
        os.replace(tmp, path)
        return
    try:
        os.link(tmp, path)
    except FileExistsError:
        raise DataError(f"{path}: appeared while hamsas was writing it (not there when the "
                        "run began); expected nothing else to write that name: it was left "
                        "as it is and this result not written") from None
    except OSError as exc:
        if exc.errno not in _NO_HARD_LINKS:
            raise
        os.replace(tmp, path)
