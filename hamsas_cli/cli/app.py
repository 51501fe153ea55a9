"""The typer app, its common options and the one place a HamsasError becomes one line.
"""

from __future__ import annotations

import errno
import functools
from collections.abc import Callable
from pathlib import Path
from typing import Annotated, Any, TypeVar

import typer

from hamsas_cli.config.parameters import (
    Parameters,
    baseline_path,
    load_config,
    one_line,
    with_ip_variants,
)
from hamsas_cli.errors import HamsasError
from hamsas_cli.version import __version__

app = typer.Typer(
    add_completion=False,
    no_args_is_help=True,
    help="HAM-SAS lumped-element model (LIGO-T060037): transmissibility, modes, derived values.",
    pretty_exceptions_enable=False,
)


F = TypeVar("F", bound=Callable[..., Any])


ConfigArg = Annotated[
    Path | None,
    typer.Argument(help="YAML parameter file; default: the baseline shipped with hamsas "
                   "(same as configs/baseline.yaml)."),
]


IPFreqOpt = Annotated[
    list[float] | None,
    typer.Option("--ip-freq", help="IP frequency [Hz] of a variant to run instead of the "
                 "config's list; repeat for several."),
]


SetOpt = Annotated[
    list[str] | None,
    typer.Option("--set", help="Override a config value, KEY.PATH=VALUE "
                 "(e.g. gas.vertical.damping.quality_factor=10); repeatable."),
]


USER_ERRNOS = frozenset({errno.ENOSPC, errno.EDQUOT, errno.EACCES, errno.EPERM, errno.EROFS,
                         errno.ENOTDIR, errno.EISDIR, errno.ENAMETOOLONG})
"""OS errors the user's environment causes (a full disk, a read-only or wrong output path):
one line and exit code 2 like any input error; any other OSError is a bug and shows."""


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
            typer.echo(f"hamsas: error: {where}{exc.strerror}: expected a writable path "
                       "with space left", err=True)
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
    try:
        params = load_config(config, overrides or ())
        if ip_freq:
            params = with_ip_variants(params, ip_freq)
    except HamsasError as exc:  # a file name or key with a newline must not break the line
        exc.args = (one_line(str(exc)),)
        raise
    return params, source


def _version(value: bool) -> None:
    if value:
        typer.echo(f"hamsas {__version__}")
        raise typer.Exit()


@app.callback()
def _main(
    version: Annotated[bool, typer.Option("--version", callback=_version, is_eager=True,
                                          help="Print the version and exit.")] = False,
) -> None:
    """HAM-SAS lumped-element model (LIGO-T060037)."""
