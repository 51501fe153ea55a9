"""Publishing a run folder: what is already there must prove that it is hamsas's to replace.

A folder at the run folder's path is replaced only when its ``manifest.json`` verifies
(:func:`verified_manifest`): a regular file of schema ``hamsas.run`` with every key hamsas
writes, listing every file in the folder with its size and SHA-256, and nothing else in
the folder (the manifest itself aside). Anything it does not list (a user's notes, a
nested run, a symbolic link), or a listed file edited since, is refused in one line naming
it, ``--force`` or not. A verified run of another identity is refused unless ``--force``.
A run may not be published inside another run's folder either (:func:`refuse_inside_a_run`).

Publishing (:func:`publish`) moves the folder there aside into a private holder first,
verifies the moved copy (the check before it may be stale: a user or another run may have
written there since), and puts it back if it may not be replaced; only then is the staging
folder renamed onto the run folder's name.

A staging or holder folder holds a lock file (:data:`LOCK`) whose ``fcntl.flock`` its
live run holds. A later run removes such a folder only when it can take that lock: its
owner is dead (killed by SIGKILL, a power cut), wherever that owner ran. A folder without
the lock file is not hamsas's and is never removed; a holder whose moved folder does not
verify is put back, or left as it is.
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import hashlib
import json
import os
import re
import shutil
import socket
import stat
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from hamsas_cli import interrupt
from hamsas_cli.errors import DataError
from hamsas_cli.run_layout import MANIFEST
from hamsas_cli.tables import MAX_TEXT_BYTES, read_text

RUN_SCHEMA = "hamsas.run"

LOCK = ".hamsas-staging.lock"
"""The lock file of a staging or holder folder (never part of a published run)."""

MOVED = ".moved"
"""The name, inside a holder, of the folder moved aside (a variant may not start with '.')."""

_PUBLISH_ATTEMPTS = 20
"""Renames tried when concurrent runs publish into one folder at the same moment."""

_NEVER = "hamsas never replaces what it did not write"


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


def read_manifest(folder: Path) -> dict[str, Any] | None:
    """The manifest a folder claims (schema ``hamsas.run``), or None: a claim, not a proof."""
    try:  # a regular file of a bounded size only: a FIFO there must not block
        manifest = json.loads(read_text(folder / MANIFEST, "a run manifest"))
    except (DataError, ValueError):
        return None
    if not isinstance(manifest, dict) or manifest.get("schema") != RUN_SCHEMA:
        return None
    return manifest


def _listed_files(manifest: Any) -> dict[str, tuple[int, str]] | None:
    """``path -> (bytes, sha256)`` of a manifest with every key hamsas writes, else None."""
    if not (isinstance(manifest, dict) and manifest.get("schema") == RUN_SCHEMA
            and isinstance(manifest.get("config"), dict)
            and all(isinstance(manifest.get(k), str)
                    for k in ("identity", "command", "finished_utc"))
            and all(isinstance(manifest["config"].get(k), str) for k in ("name", "hash"))
            and isinstance(manifest.get("files"), list) and manifest["files"]):
        return None
    listed = {}
    for f in manifest["files"]:
        if not (isinstance(f, dict) and isinstance(f.get("path"), str)
                and type(f.get("bytes")) is int and isinstance(f.get("sha256"), str)):
            return None
        listed[f["path"]] = (f["bytes"], f["sha256"])
    return listed


def _entries(folder: Path, shown: Path) -> list[tuple[str, os.stat_result]]:
    """Every entry under ``folder`` (relative path, ``lstat``), sorted; links not followed."""
    def unreadable(exc: OSError) -> None:
        raise DataError(f"{shown}: cannot read {exc.filename} ({exc.strerror}); expected a "
                        f"folder hamsas can check before replacing it ({_NEVER})")

    found = []
    for root, dirs, files in os.walk(folder, onerror=unreadable):
        for name in dirs + files:
            path = Path(root) / name
            try:
                found.append((path.relative_to(folder).as_posix(), path.lstat()))
            except OSError as exc:
                unreadable(exc)
    return sorted(found)


def verified_manifest(folder: Path, shown: Path | None = None) -> dict[str, Any] | None:
    """The manifest of the hamsas run at ``folder``, proven (module doc), or None if
    ``folder`` is absent or an empty folder; else one line naming what is not hamsas's.

    ``shown`` is the path named in messages (the run folder, for a copy moved aside).
    """
    shown = shown or folder
    try:
        mode = folder.lstat().st_mode
    except FileNotFoundError:
        return None
    if stat.S_ISLNK(mode) or not stat.S_ISDIR(mode):
        kind = "a symbolic link" if stat.S_ISLNK(mode) else "a file"
        raise DataError(f"{shown}: is {kind}, not a run folder; expected a new or empty "
                        f"folder, or a hamsas run folder ({_NEVER})")
    entries = _entries(folder, shown)
    if not entries:
        return None
    info = dict(entries).get(MANIFEST)
    listed = manifest = None
    if info is not None and stat.S_ISREG(info.st_mode) and info.st_size <= MAX_TEXT_BYTES:
        with contextlib.suppress(DataError, ValueError):
            manifest = json.loads(read_text(folder / MANIFEST, "a run manifest"))
            listed = _listed_files(manifest)
    if listed is None:
        first = next((p for p, _ in entries if p != MANIFEST), None)
        holds = (f"holds {first} and no {MANIFEST} that hamsas wrote" if first else
                 f"holds only a {MANIFEST} that hamsas did not write")
        raise DataError(f"{shown}: {holds} (not a hamsas run); expected a new or empty "
                        f"folder, or a hamsas run folder ({_NEVER})")
    parents = {p.rsplit("/", k)[0] for p in listed for k in range(1, p.count("/") + 1)}
    for path, info in entries:
        if path == MANIFEST or (stat.S_ISDIR(info.st_mode) and path in parents):
            continue
        if path not in listed or not stat.S_ISREG(info.st_mode):
            raise DataError(f"{shown}: holds {path}, which its {MANIFEST} does not list; "
                            f"expected a folder of one hamsas run's files only ({_NEVER}: "
                            "move it out, or choose another --out)")
    for path, info in entries:
        if path in listed and (info.st_size, file_sha256(folder / path)) != listed[path]:
            raise DataError(f"{shown}: {path} has changed since hamsas wrote it (its size or "
                            f"SHA-256 is not the one {MANIFEST} lists); expected the run's "
                            f"files as written ({_NEVER}: move it out, or choose another "
                            "--out)")
    return manifest


def check_target(folder: Path, key: str, this: str, force: bool,
                 shown: Path | None = None) -> None:
    """Refuse, with one line, to publish the run of identity ``key`` (described as
    ``this``) over ``folder``: unless it is absent, empty, or a proven hamsas run of the
    same identity (or of any, with ``force``)."""
    manifest = verified_manifest(folder, shown)
    if manifest is None or manifest["identity"] == key or force:
        return
    config = manifest["config"]
    raise DataError(
        f"{shown or folder}: holds another run ({manifest['command']} of config "
        f"{config['name']!r} {config['hash'][:8]}, {manifest['finished_utc']}); this is "
        f"{this}: expected --force to replace it, or another --out")


def refuse_inside_a_run(folder: Path) -> None:
    """One line if ``folder`` lies inside another run's folder (one with a hamsas
    manifest, as written or as reached through links): replacing that run would delete it."""
    lexical = Path(os.path.abspath(folder))
    for parent in dict.fromkeys([*lexical.parents, *lexical.resolve().parents]):
        if read_manifest(parent) is not None:
            raise DataError(f"{folder}: is inside the run folder {parent}; expected an --out "
                            "outside any run folder (a run replaced as a whole would take "
                            "this one with it)")


def _prefix(folder: Path) -> str:
    """The start of a staging or holder folder's name: the run folder's, this host's, pid."""
    host = re.sub(r"[^A-Za-z0-9-]", "_", socket.gethostname())
    return f".{folder.name}.{host}.{os.getpid()}."


@contextlib.contextmanager
def locked_folder(folder: Path, suffix: str) -> Iterator[Path]:
    """A private folder beside ``folder`` (``mkdtemp``: exclusive, unpredictable, 0700)
    holding :data:`LOCK` with its lock held until the block ends; then removed, unless it
    still holds a moved-aside folder that is not proven hamsas's (:data:`MOVED`)."""
    private = Path(tempfile.mkdtemp(prefix=_prefix(folder), suffix=suffix, dir=folder.parent))
    try:
        fd = os.open(private / LOCK, os.O_CREAT | os.O_EXCL | os.O_RDWR, 0o600)
    except BaseException:
        shutil.rmtree(private, ignore_errors=True)
        raise
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        yield private
    finally:
        if not os.path.lexists(private / MOVED):
            shutil.rmtree(private, ignore_errors=True)
        os.close(fd)


def _put_back(old: Path, folder: Path) -> None:
    """Rename a folder moved aside back to its place; one line if its place is taken."""
    if not os.path.lexists(old):
        return
    try:
        os.rename(old, folder)
    except OSError:
        with contextlib.suppress(OSError):
            os.unlink(old.parent / LOCK)  # no lock file: never removed as stale
        raise DataError(f"{folder}: was moved aside to {old} to be replaced, and another "
                        f"folder took its place; expected one writer per folder: move {old} "
                        "back by hand") from None


def _discard(old: Path) -> None:
    """Mark a verified folder moved aside as garbage (one rename: the holder then goes)."""
    with contextlib.suppress(FileNotFoundError):
        os.rename(old, old.with_name(".replaced"))


def publish(staging: Path, folder: Path, key: str, this: str, force: bool) -> None:
    """Rename ``staging`` onto ``folder``: the folder there moved aside and verified first
    (module doc), and put back if it may not be replaced."""
    os.unlink(staging / LOCK)  # from here the staging folder is never taken for stale
    for _ in range(_PUBLISH_ATTEMPTS):
        check_target(folder, key, this, force)  # nothing moved for a plain refusal
        interrupt.check()
        with locked_folder(folder, ".old") as holder:
            old = holder / MOVED
            try:
                os.rename(folder, old)
            except FileNotFoundError:
                pass
            except OSError as exc:  # a mount point (EBUSY), another file system (EXDEV)
                raise DataError(f"{folder}: cannot be moved aside to be replaced "
                                f"({exc.strerror}); expected an --out that is not a mount "
                                "point (a folder inside it)") from None
            try:
                check_target(old, key, this, force, shown=folder)  # what was really there
                os.rename(staging, folder)
            except OSError as exc:
                if exc.errno not in (errno.ENOTEMPTY, errno.EEXIST):
                    _put_back(old, folder)
                    raise
                # another run published in between: the verified old one goes, try again
                _discard(old)
            except BaseException:
                _put_back(old, folder)
                raise
            else:
                _discard(old)
                return
    raise DataError(f"{folder}: other runs kept publishing into this folder; expected one "
                    "run at a time per --out")


def _remove_if_stale(entry: Path, folder: Path) -> None:
    """Remove a staging or holder folder whose run is dead (its lock is free)."""
    try:
        fd = os.open(entry / LOCK, os.O_RDWR | os.O_NOFOLLOW | os.O_NONBLOCK)
    except OSError:
        return  # no lock file (not hamsas's, or a run publishing): left alone
    try:
        if not stat.S_ISREG(os.fstat(fd).st_mode):
            return
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            return  # held: its run is alive
        old = entry / MOVED  # a folder moved aside: back to its place if that is free,
        with contextlib.suppress(OSError):  # else removed only if proven hamsas's
            os.rename(old, folder)
        if os.path.lexists(old):
            try:
                verified_manifest(old)
            except DataError:
                return
        shutil.rmtree(entry, ignore_errors=True)
    finally:
        os.close(fd)


def remove_stale(folder: Path) -> None:
    """Remove the staging and holder folders of ``folder`` that dead runs left (SIGKILL,
    a power cut: no ``finally`` ran), judged by their lock (module doc)."""
    pattern = re.compile(re.escape(f".{folder.name}.") + r".+\.(tmp|old)$")
    with contextlib.suppress(OSError):
        for entry in folder.parent.iterdir():
            if pattern.match(entry.name) and entry.is_dir() and not entry.is_symlink():
                _remove_if_stale(entry, folder)
