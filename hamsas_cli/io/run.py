"""Run folders: one command's whole output, published as a set, with its ``manifest.json``.

A run is written into a private staging folder (:func:`tempfile.mkdtemp` beside the
final one: exclusive, unpredictable name, mode 0700), and only when everything is written
is the staging folder renamed onto the run folder's name. A run folder is therefore
always one run's complete set of files: an interrupted run leaves nothing, and two
concurrent runs into one folder leave the set of one of them, never a mix.

The folder already there decides what may happen (:mod:`hamsas_cli.io.publish`):

- absent, or an empty folder: the run is published there;
- a hamsas run folder whose ``manifest.json`` verifies (every file in the folder listed,
  with its size and SHA-256, and nothing else) of the *same* run (same command, resolved
  configuration, input files and options: the same :attr:`RunIdentity.key`): replaced by
  the new set, silently;
- such a run folder of a *different* run: refused with one line, unless ``force``;
- anything else (a file, a link, a folder holding anything its manifest does not list,
  or a listed file since edited): refused, even with ``force``, naming it; hamsas never
  deletes what it did not write. So is an ``--out`` inside another run's folder.

``manifest.json`` holds the command line, the configuration's name, source and hash, the
input files with their SHA-256, the options that shaped the result, the software
versions, the start and end times (UTC) and every file written with its size and SHA-256
(docs/runs.md).
"""

from __future__ import annotations

import contextlib
import datetime
import hashlib
import json
import os
import platform
import time
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from importlib import metadata
from pathlib import Path
from typing import Any

from hamsas_cli import interrupt
from hamsas_cli.errors import DataError
from hamsas_cli.io.publish import (
    LOCK,
    RUN_SCHEMA,
    check_target,
    file_sha256,
    locked_folder,
    publish,
    refuse_inside_a_run,
    remove_stale,
)
from hamsas_cli.run_layout import MANIFEST
from hamsas_cli.version import __version__

RUN_SCHEMA_VERSION = 1

SOFTWARE = ("numpy", "scipy", "h5py", "matplotlib", "pydantic", "PyYAML", "typer",
            "control", "dask", "dttxml")
"""Packages whose versions the manifest records (those installed)."""

@dataclass(frozen=True)
class RunInput:
    """An input file of a run: its role (the option it came from), path and SHA-256."""

    role: str
    path: str
    sha256: str | None


@dataclass(frozen=True)
class RunIdentity:
    """What makes two runs the same run: command, resolved configuration, inputs, options.

    ``options`` are the result-shaping options as given (JSON types); ``plain`` says the
    run is the configuration as it stands (nothing given beyond the config file), so its
    default folder needs no hash in its name.
    """

    command: str
    config_name: str
    config_hash: str
    config_source: str
    inputs: tuple[RunInput, ...] = ()
    options: Mapping[str, Any] = field(default_factory=dict)
    plain: bool = True

    @property
    def key(self) -> str:
        """SHA-256 of the identity (the inputs by content, not by path)."""
        text = json.dumps({"command": self.command, "config_hash": self.config_hash,
                           "inputs": [[i.role, i.sha256] for i in self.inputs],
                           "options": self.options}, sort_keys=True, default=str)
        return hashlib.sha256(text.encode()).hexdigest()

    def default_folder(self, root: str | Path = "out") -> Path:
        """``<root>/<config name>/<command>``, with ``-<8 hex of the key>`` unless plain."""
        return Path(root) / folder_name(self.config_name) / (self.command if self.plain
                                    else f"{self.command}-{self.key[:8]}")


def folder_name(name: str) -> str:
    """``name`` in the characters a run folder's name keeps (letters, digits, ``._-``; any
    other one becomes ``_``), without leading or trailing dots; ``config`` if nothing is
    left."""
    return "".join(c if c.isalnum() or c in "._-" else "_" for c in name).strip(".") or "config"


def _software() -> dict[str, str]:
    versions = {"hamsas": __version__, "python": platform.python_version()}
    for package in SOFTWARE:
        with contextlib.suppress(metadata.PackageNotFoundError):
            versions[package] = metadata.version(package)
    versions["platform"] = platform.platform()
    return versions


def _utc(t: float) -> str:
    return datetime.datetime.fromtimestamp(t, datetime.timezone.utc).isoformat(timespec="seconds")


def _files(staging: Path) -> list[dict[str, Any]]:
    """Every file under ``staging`` (relative path, size, SHA-256), sorted by path."""
    found = sorted(p for p in staging.rglob("*") if p.is_file() and not p.is_symlink()
                   and p != staging / LOCK)
    return [{"path": p.relative_to(staging).as_posix(), "bytes": p.stat().st_size,
             "sha256": file_sha256(p)} for p in found]


def manifest_document(identity: RunIdentity, command_line: Sequence[str], started: float,
                      files: list[dict[str, Any]]) -> dict[str, Any]:
    """The content of ``manifest.json`` (module doc)."""
    finished = time.time()
    return {
        "schema": RUN_SCHEMA, "schema_version": RUN_SCHEMA_VERSION,
        "command": identity.command,
        "command_line": list(command_line),
        "config": {"name": identity.config_name, "source": identity.config_source,
                   "hash": identity.config_hash},
        "identity": identity.key,
        "options": dict(identity.options),
        "inputs": [vars(i) for i in identity.inputs],
        "software": _software(),
        "started_utc": _utc(started), "finished_utc": _utc(finished),
        "seconds": round(finished - started, 3),
        "files": files,
    }


def _missing_parents(folder: Path) -> list[Path]:
    """The folders above ``folder`` that do not exist yet, deepest first."""
    missing = []
    for parent in folder.absolute().parents:
        if os.path.lexists(parent):
            break
        missing.append(parent)
    return missing


def _remove_if_empty(created: Sequence[Path]) -> None:
    """Remove the folders a run created above its folder, deepest first, while they are
    empty: a run refused or interrupted leaves no empty ``out/<name>/`` behind, and a
    folder that holds anything (a published run, someone else's file) stays."""
    for parent in created:
        try:
            parent.rmdir()
        except OSError:
            return


@contextlib.contextmanager
def run_folder(folder: str | Path, identity: RunIdentity, command_line: Sequence[str],
               force: bool = False) -> Iterator[Path]:
    """Yield a staging folder; on success write its manifest and publish it as ``folder``.

    Raises
    ------
    DataError
        Before anything is computed or written, if ``folder`` may not take this run (it
        is not proven hamsas's, holds another run without ``force``, or lies inside a run:
        :mod:`hamsas_cli.io.publish`), or cannot be created (one line naming it); at
        publication, if what is there by then may not be replaced.
    """
    folder = Path(folder)
    started = time.time()
    this = f"{identity.command} of {identity.config_name!r} {identity.config_hash[:8]}"
    if folder.name in ("", "..") or folder.is_mount():  # Path(".").name is ""
        raise DataError(f"{folder}: expected the name of a folder to write, not '.', '..' or "
                        "a mount point (a run folder is replaced as a whole)")
    refuse_inside_a_run(folder)
    remove_stale(folder)  # first: a dead run's holder may give back what it moved aside
    check_target(folder, identity.key, this, force)
    with contextlib.ExitStack() as stack:
        try:
            stack.callback(_remove_if_empty, _missing_parents(folder))
            folder.parent.mkdir(parents=True, exist_ok=True)
            staging = stack.enter_context(locked_folder(folder, ".tmp"))
        except (FileExistsError, NotADirectoryError):
            raise DataError(f"{folder}: a file is in the way on this path; expected a folder "
                            "path") from None
        except PermissionError:
            raise DataError(f"{folder.parent}: not writable; expected a folder you can write "
                            "to") from None
        interrupt.pause("staging")
        yield staging
        interrupt.pause("staged")
        interrupt.check()
        document = manifest_document(identity, command_line, started, _files(staging))
        (staging / MANIFEST).write_text(json.dumps(document, indent=2, allow_nan=False)
                                        + "\n", encoding="utf-8")
        umask = os.umask(0)
        os.umask(umask)
        staging.chmod(0o777 & ~umask)  # mkdtemp's 0700 kept others out while staging
        publish(staging, folder, identity.key, this, force)
