"""Atomic writes: a file appears whole under its final name, or not at all.

The file is written inside a private folder that :func:`tempfile.mkdtemp` creates
beside the target: exclusively, with an unpredictable name and mode 0700. Nobody else
can then plant a link or a file at the temporary path, even in a shared output
folder. On success the file is renamed over the final name. ``os.replace`` swaps the
directory entry itself, so a symlink planted at the final name is replaced, and its
target is never written. On any failure, an exception, Ctrl-C, or SIGTERM (which the CLI
turns into an exception), the private folder is removed and the final name is left as
it was.
"""

from __future__ import annotations

import contextlib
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
        os.replace(tmp, path)
    finally:
        shutil.rmtree(private, ignore_errors=True)
