"""``hamsas config show|diff``: the configuration a command runs, after ``extends:`` and ``--set``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from hamsas_cli.cli.app import ConfigArg, SetOpt, _params, app, user_errors
from hamsas_cli.config.parameters import differences, to_yaml

config_app = typer.Typer(no_args_is_help=True,
                         help="The resolved configuration: show one, compare two.")
app.add_typer(config_app, name="config")

FileArg = Annotated[Path, typer.Argument(help="YAML parameter file.")]


@config_app.command("show")
@user_errors
def show(config: ConfigArg = None, set_: SetOpt = None) -> None:
    """Print the resolved configuration as YAML (extends: merged, --set applied).

    The configuration every command would run, validated; saved, it loads again to the
    same config_hash.
    """
    params, _ = _params(config, None, set_)
    typer.echo(to_yaml(params), nl=False)


@config_app.command("diff")
@user_errors
def diff(a: FileArg, b: FileArg, set_: SetOpt = None) -> None:
    """Print the differences of two resolved configurations, one line per dotted key.

    Lines 'key: a -> b' (changed), '- key: a' (only in A), '+ key: b' (only in B); the
    --set applies to both. Exit code as diff's: 0 the same, 1 different, 2 an error.
    """
    lines = differences(_params(a, None, set_)[0], _params(b, None, set_)[0])
    for line in lines:
        typer.echo(line)
    if lines:
        raise typer.Exit(1)
