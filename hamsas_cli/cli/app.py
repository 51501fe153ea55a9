"""The typer app, its common options and the one place a HamsasError becomes one line.
"""

from __future__ import annotations

import contextlib
import errno
import functools
import math
import os
import stat
import sys
import textwrap
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, Literal, TypeVar

import typer

from hamsas_cli import dofs, interrupt
from hamsas_cli.cli.root import app  # noqa: F401  (re-exported: the commands register on it)
from hamsas_cli.config.parameters import (
    Parameters,
    baseline_path,
    config_hash,
    load_config,
    with_ip_variants,
)
from hamsas_cli.config.types import FREQUENCY, IP_FREQUENCY
from hamsas_cli.config.yaml_text import one_line
from hamsas_cli.errors import HamsasError
from hamsas_cli.io.publish import file_sha256, read_manifest
from hamsas_cli.io.run import RunIdentity, RunInput, run_folder
from hamsas_cli.resources import default_memory_limit_bytes, parse_memory, require_memory
from hamsas_cli.run_layout import FIGURE_FORMATS
from hamsas_cli.tables import MAX_FILE_BYTES, split_column
from hamsas_cli.units import ROUND_OFF_COUPLING_DB

F = TypeVar("F", bound=Callable[..., Any])


ConfigArg = Annotated[
    Path | None,
    typer.Argument(help="YAML parameter file; default: the baseline shipped with hamsas "
                   "(same as configs/baseline.yaml)."),
]


Dof = Literal[dofs.TABLE_DOFS]  # type: ignore[valid-type]
"""A table DOF as a typer choice (x, y, z, rx, ry, rz)."""


IPFreqOpt = Annotated[
    list[float] | None,
    typer.Option("--ip-freq", metavar="HZ", help="IP frequency [Hz] of a variant to run "
                 "instead of the config's list; repeat for several."),
]


SetOpt = Annotated[
    list[str] | None,
    typer.Option("--set", metavar="KEY.PATH=VALUE", help="Override a config value, KEY.PATH=VALUE "
                 "(e.g. gas.vertical.damping.quality_factor=10); repeatable."),
]


OutOpt = Annotated[
    Path | None,
    typer.Option("--out", help="Run folder to write (default: out/<config name>/<command>, "
                 "with -<hash> when options or --set change the run); its manifest.json "
                 "says what made it. A folder holding a different run is refused."),
]


FigureFormat = Literal[FIGURE_FORMATS]  # type: ignore[valid-type]

FigureFormatOpt = Annotated[
    FigureFormat,
    typer.Option("--format", help="Figure file format: png (slides), pdf or svg (papers)."),
]


def check_band(options: str, low_hz: float, high_hz: float, zero_low: bool = False
               ) -> tuple[float, float]:
    """A frequency band or grid given on the command line, within the frequencies the
    model is defined for (:data:`hamsas_cli.config.types.FREQUENCY`), or one line.

    ``zero_low`` allows a band (not a grid) to start at 0 Hz.
    """
    low_ok = (zero_low and low_hz == 0) or FREQUENCY.low <= low_hz
    if not (math.isfinite(low_hz) and math.isfinite(high_hz) and low_ok
            and low_hz < high_hz <= FREQUENCY.high):
        raise HamsasError(f"{options} {low_hz:g} {high_hz:g}: expected "
                          f"{'0 or ' if zero_low else ''}{FREQUENCY.low:g} <= low < high <= "
                          f"{FREQUENCY.high:g} Hz")
    return low_hz, high_hz


def single_ip_frequency(params: Parameters, ip_freq: float | None) -> float:
    """The one IP frequency [Hz] of a command that studies one (``fit``, ``synth``,
    ``montecarlo``): ``--ip-freq``, or the config's first variant; or one line."""
    if ip_freq is None:
        return params.ip_variants[0].frequency_hz
    return IP_FREQUENCY.check("--ip-freq", ip_freq)  # the range of ip_variants.*.frequency_hz


MAX_SEED = 2**63 - 1
"""Largest seed: it is stored in the HDF5 and JSON outputs as a 64-bit signed integer."""


def check_seed(seed: int) -> int:
    """``--seed`` as the outputs can store it, or one line."""
    if not 0 <= seed <= MAX_SEED:
        raise HamsasError(f"--seed {seed}: expected an integer from 0 to 2**63 - 1 (it is "
                          "stored in the output files as a 64-bit integer)")
    return seed


MaxMemoryOpt = Annotated[
    str | None,
    typer.Option("--max-memory", metavar="SIZE", help="Largest memory the run may take "
                 "(2GB, 500MiB, 1e9 bytes); it is estimated before anything is allocated. "
                 "Default: half the memory available."),
]


ForceOpt = Annotated[
    bool,
    typer.Option("--force", help="Replace a run folder that holds a different hamsas run, "
                 "or an -o file hamsas wrote (never what hamsas did not write)."),
]


USER_ERRNOS = frozenset({errno.ENOSPC, errno.EDQUOT, errno.EFBIG, errno.EACCES, errno.EPERM,
                         errno.EROFS, errno.ENOTDIR, errno.EISDIR, errno.ENAMETOOLONG,
                         errno.ENOENT})
"""OS errors the user's environment causes (a full disk, a file-size limit, a read-only,
wrong or vanished path): one line and exit code 2 like any input error; any other OSError
is a bug and shows."""

_EXPECTED = {errno.ENOSPC: "a disk with space left", errno.EDQUOT: "a disk quota with space left",
             errno.EFBIG: "a file size the limit allows (ulimit -f)",
             errno.ENOENT: "a folder that exists (the current one too)"}
"""What a :data:`USER_ERRNOS` error line says was expected; otherwise a writable path."""


def user_errors(fn: F) -> F:
    """Turn a HamsasError into one line on stderr and exit code 2 (no traceback)."""

    @functools.wraps(fn)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return fn(*args, **kwargs)
        except HamsasError as exc:
            typer.echo(f"hamsas: error: {exc}", err=True)
            raise typer.Exit(exc.exit_code) from None
        except OSError as exc:
            if exc.errno not in USER_ERRNOS:
                raise
            where = f"{exc.filename}: " if exc.filename else ""
            expected = _EXPECTED.get(exc.errno, "a writable path")
            typer.echo(f"hamsas: error: {where}{exc.strerror or exc}: expected {expected}",
                       err=True)
            raise typer.Exit(2) from None

    return wrapper  # type: ignore[return-value]


def _params(config: Path | None, ip_freq: list[float] | None, overrides: list[str] | None
            ) -> tuple[Parameters, str]:
    """The validated parameters of a command and their source (for the outputs).

    Every failure is a one-line HamsasError: the file (not found, not a regular file,
    too large, invalid YAML, beyond the loader's limits, a duplicate key, a value out of
    its physical range), a ``--set`` (blamed on the ``--set``) or an ``--ip-freq`` (out of
    the frequency range, with the reason).
    """
    source = str(config) if config is not None else str(baseline_path())
    check_key_value("--set", overrides, config)
    try:
        params = load_config(config, overrides or ())
        if ip_freq:
            params = with_ip_variants(params, ip_freq)
    except HamsasError as exc:  # a file name or key with a newline must not break the line
        exc.args = (one_line(str(exc)),)
        raise
    return params, source


def echo_legend(text: str) -> None:
    """The legend under a table: what its columns hold, with units, as ``# `` lines of at
    most 100 characters."""
    for line in textwrap.wrap(text, 98, break_on_hyphens=False):
        typer.echo(f"# {line}")


def check_key_value(option: str, items: Sequence[str] | None, config: Path | None) -> None:
    """Refuse ``--set KEY VALUE`` (a space: VALUE became the CONFIG argument) in one line,
    before the file named by the value is looked for."""
    for item in items or ():
        if "=" not in item:
            value = "VALUE" if config is None else one_line(str(config))
            raise HamsasError(f"{option} {one_line(item)}: expected KEY=VALUE; use "
                              f"{option} {one_line(item)}={value} (no space)")


NOT_IN_IDENTITY = frozenset({"config", "out", "force", "json_", "workers", "scheduler",
                             "chunk", "list_channels", "output", "max_memory"})
"""Options that do not change a run's result (where it goes, how it is printed or
spread over processes); every other option given makes the run a different one."""


def _given(ctx: typer.Context) -> Iterator[tuple[Any, Any]]:
    """The command's parameters given on the command line, in order, with their values."""
    for param in ctx.command.params:
        source = ctx.get_parameter_source(param.name) if param.name else None
        if source is not None and source.name == "COMMANDLINE":
            yield param, ctx.params[param.name]


def command_line(ctx: typer.Context) -> list[str]:
    """The command as given, rebuilt from what click parsed (``hamsas <command> ...``)."""
    words = ["hamsas", *ctx.command_path.split()[1:]]
    for param, value in _given(ctx):
        values = list(value) if isinstance(value, (list, tuple)) else [value]
        if param.param_type_name == "argument":
            words += [str(v) for v in values]
        elif getattr(param, "is_flag", False):
            words.append(param.opts[0] if value else (param.secondary_opts or ["?"])[0])
        elif getattr(param, "multiple", False):
            for v in values:
                words += [param.opts[0], *(map(str, v) if isinstance(v, tuple) else [str(v)])]
        else:
            words += [param.opts[0], *map(str, values)]
    return words


def _jsonable(value: Any) -> Any:
    if isinstance(value, (list, tuple)):
        return [_jsonable(v) for v in value]
    return value if isinstance(value, (bool, int, float, str, type(None))) else str(value)


def input_sha256(path: Path) -> str | None:
    """SHA-256 of an input file for the run's identity, after its size is checked: a file
    larger than any hamsas reader accepts (:data:`hamsas_cli.tables.MAX_FILE_BYTES`)
    is refused in one line before a byte of it is hashed (a 20 GB file took 20-40 s)."""
    with contextlib.suppress(OSError):  # not there, or not a file: the reader says so
        info = os.stat(path)
        if stat.S_ISREG(info.st_mode) and info.st_size > MAX_FILE_BYTES:
            raise HamsasError(f"{path}: {info.st_size} bytes: expected an input file of at most "
                              f"{MAX_FILE_BYTES} bytes (the largest any hamsas reader takes)")
    return file_sha256(path)


def run_identity(ctx: typer.Context, command: str, params: Parameters, config: Path | None,
                 inputs: Sequence[tuple[str, Path]] = (), exclude: Sequence[str] = ()
                 ) -> RunIdentity:
    """The identity of this command's run (:class:`hamsas_cli.io.run.RunIdentity`).

    The options given on the command line (except :data:`NOT_IN_IDENTITY` and
    ``exclude``) become its options, their file values its inputs (by SHA-256), plus
    ``inputs`` given explicitly as (role, path).
    """
    options: dict[str, Any] = {}
    files = [RunInput(role, str(path), input_sha256(path)) for role, path in inputs]
    for param, value in _given(ctx):
        if param.name in NOT_IN_IDENTITY or param.name in exclude:
            continue
        values = list(value) if isinstance(value, (list, tuple)) else [value]
        if values and all(isinstance(v, Path) for v in values):
            files += [RunInput(param.name, str(v), input_sha256(split_column(v)[0]))
                      for v in values]
        else:
            options[param.name.rstrip("_")] = _jsonable(value)
    source = "the baseline shipped with hamsas" if config is None else str(config)
    return RunIdentity(command=command, config_name=params.name,
                       config_hash=config_hash(params), config_source=source,
                       inputs=tuple(files), options=options, plain=not (options or files))


@dataclass(frozen=True)
class Run:
    """Where a command writes (``staging``, private until published) and where its files
    will be (``folder``): write to :meth:`path`, name in messages with :meth:`shown`."""

    staging: Path
    folder: Path

    def path(self, *parts: str) -> Path:
        """A file's path in the staging folder (its sub-folders created)."""
        path = self.staging.joinpath(*parts)
        path.parent.mkdir(parents=True, exist_ok=True)
        return path

    def shown(self, *parts: str) -> Path:
        """The path the file will have once the run is published."""
        return self.folder.joinpath(*parts)


def _published_path(filename: object, folder: Path) -> Path | None:
    """The path a file of the private staging folder beside ``folder`` (``.<name>.*``,
    :func:`hamsas_cli.io.run.run_folder`) will have once published, or None if
    ``filename`` is not in it."""
    if not isinstance(filename, str) or not Path(filename).is_relative_to(folder.parent):
        return None
    first, *rest = Path(filename).relative_to(folder.parent).parts or ("",)
    return folder.joinpath(*rest) if first.startswith(f".{folder.name}.") else None


@contextlib.contextmanager
def run_output(ctx: typer.Context, command: str, params: Parameters, config: Path | None,
               out: Path | None, force: bool, inputs: Sequence[tuple[str, Path]] = (),
               exclude: Sequence[str] = (), quiet: bool = False) -> Iterator[Run]:
    """The command's run folder (:func:`hamsas_cli.io.run.run_folder`), then one line
    saying what was written (unless ``quiet``: ``--json`` prints the paths itself)."""
    identity = run_identity(ctx, command, params, config, inputs, exclude)
    folder = out if out is not None else identity.default_folder()
    try:
        with run_folder(folder, identity, command_line(ctx), force) as staging:
            yield Run(staging, folder)
    except OSError as exc:  # a full disk, a vanished folder: named by the published path
        shown = _published_path(exc.filename, folder)
        if shown is None:
            raise
        raise OSError(exc.errno, exc.strerror, str(shown)) from None
    if not quiet:
        manifest = read_manifest(folder) or {}
        entries: dict[str, int] = {}
        for f in manifest.get("files", []):
            top = f["path"].split("/")[0] + ("/" if "/" in f["path"] else "")
            entries[top] = entries.get(top, 0) + 1
        shown = ", ".join(f"{name} ({n} file{'s' if n > 1 else ''})" if name.endswith("/")
                          else name
                          for name, n in entries.items())
        typer.echo(f"wrote {folder}/: {shown}, manifest.json")
        interrupt.pause("wrote")


PROGRESS_EVERY_S = 5.0
"""How often a run not on a terminal (a log, a batch job) prints a progress line [s]."""

NO_PROGRESS_ENV = "HAMSAS_NO_PROGRESS"
"""An environment variable: set and not empty, no progress bar or line is shown (a script
or a test that reads stderr, whatever the machine's speed; docs/reliability.md)."""


def _no_progress(n: object) -> None:
    """The progress reporter when progress is switched off (:data:`NO_PROGRESS_ENV`)."""


def progress_off() -> bool:
    """Whether progress is switched off (:data:`NO_PROGRESS_ENV`)."""
    return bool(os.environ.get(NO_PROGRESS_ENV))


@contextlib.contextmanager
def progress_reporter(label: str, total: int) -> Iterator[Callable[[int], None]]:
    """Yield ``advance(n)``: a progress bar on a terminal; elsewhere one line on stderr
    every :data:`PROGRESS_EVERY_S` seconds (done / total, elapsed, the time left); nothing
    with :data:`NO_PROGRESS_ENV` set."""
    if progress_off():
        yield _no_progress
        return
    if sys.stderr.isatty():
        with typer.progressbar(length=total, label=label, file=sys.stderr) as bar:
            yield bar.update
        return
    start = last = time.monotonic()
    done = 0

    def advance(n: int) -> None:
        nonlocal done, last
        done += n
        now = time.monotonic()
        if now - last >= PROGRESS_EVERY_S or (done >= total and now - start >= PROGRESS_EVERY_S):
            last = now
            left = (now - start) * (total - done) / done if done else float("nan")
            typer.echo(f"{label}: {done}/{total} ({100 * done / total:.0f} %), "
                       f"{now - start:.0f} s elapsed, ~{left:.0f} s left", err=True)

    yield advance


def stage_reporter(label: str) -> Callable[[str], None]:
    """``report(stage)`` for a command of uneven stages (``hamsas fit``): one line on stderr,
    ``label: stage, N s elapsed``, once :data:`PROGRESS_EVERY_S` seconds have passed since
    the start or the last line, so that a short run stays quiet and a long one shows in a
    log; nothing with :data:`NO_PROGRESS_ENV` set."""
    if progress_off():
        return _no_progress
    start = last = time.monotonic()

    def report(stage: str) -> None:
        nonlocal last
        now = time.monotonic()
        if now - last >= PROGRESS_EVERY_S:
            last = now
            typer.echo(f"{label}: {stage}, {now - start:.0f} s elapsed", err=True)

    return report


def coupling_text(db: float, width: int = 0) -> str:
    """A cross-coupling [dB] for a table: the number, or ``<-180`` where it is round-off
    (:data:`hamsas_cli.units.ROUND_OFF_COUPLING_DB`)."""
    text = f"{db:.1f}" if db >= ROUND_OFF_COUPLING_DB else f"<{ROUND_OFF_COUPLING_DB:.0f}"
    return text.rjust(width)


def shown_source(text: str) -> str:
    """Source file names for a console header or a figure title: a file shipped with
    hamsas by its name only, a user's file as given (``"; "``-separated lists kept)."""
    shipped = Path(baseline_path()).parent
    parts = []
    for part in text.split("; "):
        path, _, rest = part.partition(" [")
        inside = Path(path).is_absolute() and Path(path).is_relative_to(shipped)
        shown = f"{Path(path).name} (shipped)" if inside else path
        parts.append(shown + (f" [{rest}" if rest else ""))
    return "; ".join(parts)


def check_memory(max_memory: str | None, what: str, needed_bytes: int,
                 remedy: str = "a smaller problem") -> None:
    """Refuse in one line, before allocating, a run estimated above ``--max-memory``
    (:func:`hamsas_cli.resources.require_memory`; the default limit is half the memory
    available)."""
    require_memory(what, needed_bytes, memory_limit(max_memory), remedy)


def memory_limit(max_memory: str | None) -> int:
    """The limit [bytes]: ``--max-memory``, or half the memory available."""
    return parse_memory(max_memory) if max_memory is not None else default_memory_limit_bytes()
