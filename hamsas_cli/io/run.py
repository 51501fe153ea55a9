"""Run folders: one command's whole output, published as a set, with its ``manifest.json``.

A run is written into a private staging folder (:func:`tempfile.mkdtemp` beside the
final one: exclusive, unpredictable name, mode 0700), and only when everything is written
is the staging folder renamed onto the run folder's name. A run folder is therefore
always one run's complete set of files: an interrupted run leaves nothing, and two
concurrent runs into one folder leave the set of one of them, never a mix.

The folder already there decides what may happen (:func:`check_target`):

- absent, or an empty folder: the run is published there;
- a hamsas run folder (``manifest.json`` of schema ``hamsas.run``) of the *same* run
  (same command, resolved configuration, input files and options: the same
  :attr:`RunIdentity.key`): replaced by the new set, silently;
- a run folder of a *different* run: refused with one line, unless ``force``;
- anything else (a file, a folder with other files in it): refused, even with ``force``;
  hamsas never deletes what it did not write.

``manifest.json`` holds the command line, the configuration's name, source and hash, the
input files with their SHA-256, the options that shaped the result, the software
versions, the start and end times (UTC) and every file written with its size and SHA-256
(docs/runs.md).
"""

from __future__ import annotations

import contextlib
import datetime
import errno
import hashlib
import json
import os
import platform
import re
import shutil
import socket
import stat
import tempfile
import time
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from importlib import metadata
from pathlib import Path
from typing import Any

from hamsas_cli import interrupt
from hamsas_cli.errors import DataError
from hamsas_cli.run_layout import MANIFEST
from hamsas_cli.version import __version__

RUN_SCHEMA = "hamsas.run"
RUN_SCHEMA_VERSION = 1

SOFTWARE = ("numpy", "scipy", "h5py", "matplotlib", "pydantic", "PyYAML", "typer",
            "control", "dask", "dttxml")
"""Packages whose versions the manifest records (those installed)."""

_PUBLISH_ATTEMPTS = 20
"""Renames tried when concurrent runs publish into one folder at the same moment."""


def file_sha256(path: str | Path) -> str | None:
    """SHA-256 of a regular file's bytes, or None if it is not one (the reader says why)."""
    try:
        if not stat.S_ISREG(os.stat(path).st_mode):
            return None
        digest = hashlib.sha256()
        with open(path, "rb") as f:
            for block in iter(lambda: f.read(1 << 20), b""):
                digest.update(block)
    except OSError:
        return None
    return digest.hexdigest()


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
        name = "".join(c if c.isalnum() or c in "._-" else "_" for c in self.config_name)
        name = name.strip(".") or "config"
        return Path(root) / name / (self.command if self.plain
                                    else f"{self.command}-{self.key[:8]}")


def read_manifest(folder: Path) -> dict[str, Any] | None:
    """The manifest of a hamsas run folder, or None if ``folder`` holds none (or a bad one)."""
    try:
        text = (folder / MANIFEST).read_text(encoding="utf-8")
        manifest = json.loads(text)
    except (OSError, ValueError):
        return None
    if not isinstance(manifest, dict) or manifest.get("schema") != RUN_SCHEMA:
        return None
    return manifest


def check_target(folder: Path, identity: RunIdentity, force: bool) -> None:
    """Refuse, with one line, to publish ``identity``'s run over ``folder`` (module doc)."""
    if folder.is_symlink() or not folder.exists():
        return
    if not folder.is_dir():
        raise DataError(f"{folder}: is a file; expected a run folder to write (a new or "
                        "empty folder, or an earlier hamsas run folder)")
    manifest = read_manifest(folder)
    if manifest is None:
        if any(folder.iterdir()):
            raise DataError(f"{folder}: holds files that are not a hamsas run (no "
                            f"{MANIFEST}); expected a new or empty folder, or a hamsas run "
                            "folder (hamsas never replaces what it did not write)")
        return
    if manifest.get("identity") == identity.key or force:
        return
    config = manifest.get("config") or {}
    raise DataError(
        f"{folder}: holds another run ({manifest.get('command')} of config "
        f"{config.get('name')!r} {str(config.get('hash', ''))[:8]}, "
        f"{manifest.get('finished_utc', '?')}); this is {identity.command} of "
        f"{identity.config_name!r} {identity.config_hash[:8]}: expected --force to replace "
        "it, or another --out")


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
    found = sorted(p for p in staging.rglob("*") if p.is_file() and not p.is_symlink())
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


def _publish(staging: Path, folder: Path, identity: RunIdentity, force: bool) -> None:
    """Rename ``staging`` onto ``folder``, moving an earlier run of it aside first."""
    for _ in range(_PUBLISH_ATTEMPTS):
        check_target(folder, identity, force)  # again: a concurrent run may have landed
        interrupt.check()
        holder = Path(tempfile.mkdtemp(prefix=_staging_prefix(folder, os.getpid()),
                                       suffix=".old", dir=folder.parent))
        try:
            with contextlib.suppress(FileNotFoundError):
                os.rename(folder, holder / "old")
            try:
                os.rename(staging, folder)
                return
            except OSError as exc:  # another run published in between: try again
                if exc.errno not in (errno.ENOTEMPTY, errno.EEXIST):
                    raise
        finally:
            shutil.rmtree(holder, ignore_errors=True)
    raise DataError(f"{folder}: other runs kept publishing into this folder; expected one "
                    "run at a time per --out")


def _staging_prefix(folder: Path, pid: int | str) -> str:
    """The start of a staging folder's name: the run folder's, this host's, a pid's."""
    host = re.sub(r"[^A-Za-z0-9-]", "_", socket.gethostname())
    return f".{folder.name}.{host}.{pid}."


def remove_stale_staging(folder: Path) -> None:
    """Remove the staging folders that runs on this host left when they were killed
    (SIGKILL, a power cut: no ``finally`` ran), found by their dead pid."""
    pattern = re.compile(re.escape(_staging_prefix(folder, "PID")).replace("PID", r"(\d+)")
                         + r"[^/]*\.(tmp|old)$")
    with contextlib.suppress(OSError):
        for entry in folder.parent.iterdir():
            match = pattern.match(entry.name)
            if match is None or not entry.is_dir() or entry.is_symlink():
                continue
            try:
                os.kill(int(match.group(1)), 0)
            except ProcessLookupError:
                shutil.rmtree(entry, ignore_errors=True)
            except (PermissionError, OverflowError):
                continue


@contextlib.contextmanager
def run_folder(folder: str | Path, identity: RunIdentity, command_line: Sequence[str],
               force: bool = False) -> Iterator[Path]:
    """Yield a staging folder; on success write its manifest and publish it as ``folder``.

    Raises
    ------
    DataError
        Before anything is computed or written, if ``folder`` may not take this run
        (:func:`check_target`), or cannot be created (one line naming it).
    """
    folder = Path(folder)
    started = time.time()
    check_target(folder, identity, force)
    try:
        folder.parent.mkdir(parents=True, exist_ok=True)
        remove_stale_staging(folder)
        staging = Path(tempfile.mkdtemp(prefix=_staging_prefix(folder, os.getpid()),
                                        suffix=".tmp", dir=folder.parent))
    except (FileExistsError, NotADirectoryError):
        raise DataError(f"{folder}: a file is in the way on this path; expected a folder "
                        "path") from None
    except PermissionError:
        raise DataError(f"{folder.parent}: not writable; expected a folder you can write "
                        "to") from None
    try:
        yield staging
        interrupt.check()
        document = manifest_document(identity, command_line, started, _files(staging))
        (staging / MANIFEST).write_text(json.dumps(document, indent=2, allow_nan=False)
                                        + "\n", encoding="utf-8")
        umask = os.umask(0)
        os.umask(umask)
        staging.chmod(0o777 & ~umask)  # mkdtemp's 0700 kept others out while staging
        _publish(staging, folder, identity, force)
    finally:
        shutil.rmtree(staging, ignore_errors=True)
