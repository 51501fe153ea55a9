"""The root of the ``hamsas`` command: each command's module is imported when it is used.

``hamsas --help`` lists the commands from :data:`COMMANDS` (name, module, summary) and so
imports typer alone, not numpy, pydantic or the model (``benchmarks/bench_startup.py``).
Running a command, or asking its help, imports the module that registers it on :data:`app`
(a module of this room: the floors are kept, only the moment of the import moves).
``tests/test_startup.py`` checks each summary against its command's docstring.
"""

from __future__ import annotations

import difflib
import importlib
from typing import Annotated

import typer
import typer.main
from typer.core import TyperGroup

from hamsas_cli.version import __version__

_COMMANDS = "hamsas_cli.cli.commands"
_FIT = "hamsas_cli.cli.fit"
_STUDIES = "hamsas_cli.cli.studies"
COMMANDS: dict[str, tuple[str, str]] = {
    "transmissibility": (_COMMANDS,
        "Ground-to-table 6x6 transmissibility for every IP variant: HDF5 + PNG per variant."),
    "noise": (_COMMANDS,
        "Seismic noise budget per DOF and IP variant: ground through T, against the "
        "requirement."),
    "tune": (_STUDIES,
        "Tune the IP counterweight (mass or position, as ip.counterweight.free says)."),
    "damp": (_STUDIES,
        "Velocity damping of the 1.2 Hz mode: a loop on the spring box (the note's third "
        "remedy)."),
    "coupling": (_COMMANDS,
        "Cross-couplings of the 6x6 transmissibility in dB: max over the band of "
        "|T_ij|/|T_jj|."),
    "sweep": (_STUDIES,
        "Sweep parameters: mode, saturation, requirement margins, couplings per grid point."),
    "statespace": (_COMMANDS,
        "State-space model (A, B, C, D; named states, inputs, outputs) for time-domain work."),
    "modes": ("hamsas_cli.cli.modes",
        "Modal table for each IP variant: frequency, Q, dominant DOF and body."),
    "derived": (_COMMANDS,
        "Quantities the model derives from the table: wand arms, stiffnesses, saturations."),
    "seed-notes": (_COMMANDS,
        "Where the T060037 table and text disagree: what each reading implies."),
    "fit": (_FIT,
        "Fit the model to a measured transmissibility, find the missing effect, add it."),
    "synth": ("hamsas_cli.cli.synth",
        "Measured-like test data: the model plus an effect, perturbed knobs, realistic noise."),
    "montecarlo": ("hamsas_cli.cli.montecarlo",
        "Monte Carlo tolerance study: percentile bands of |T|, cross-couplings, margins."),
    "config": ("hamsas_cli.cli.config_command",
        "The resolved configuration: show one, compare two."),
}
"""Every command: the module that registers it, and the summary ``hamsas --help`` shows."""


class LazyGroup(TyperGroup):
    """The root command group: a command's module is imported on first use."""

    def list_commands(self, ctx: typer.Context) -> list[str]:
        return list(COMMANDS)

    def get_command(self, ctx: typer.Context, cmd_name: str):
        if cmd_name not in self.commands and cmd_name in COMMANDS:
            importlib.import_module(COMMANDS[cmd_name][0])
            self.commands[cmd_name] = _click_command(cmd_name)
        return super().get_command(ctx, cmd_name)

    def resolve_command(self, ctx: typer.Context, args: list[str]):
        try:
            return super().resolve_command(ctx, args)
        except typer.TyperException as exc:  # a usage error: suggest from every command
            message = getattr(exc, "message", "")
            close = difflib.get_close_matches(args[0], COMMANDS, n=1) if args else []
            if message.startswith("No such command") and close and "Did you mean" not in message:
                exc.message = f"{message.rstrip('.')}. Did you mean {close[0]!r}?"
            raise

    def format_commands(self, ctx: typer.Context, formatter) -> None:
        with formatter.section("Commands"):
            formatter.write_dl([(name, summary) for name, (_, summary) in COMMANDS.items()])


app = typer.Typer(
    cls=LazyGroup,
    add_completion=False,
    no_args_is_help=True,
    help="HAM-SAS lumped-element model (LIGO-T060037): transmissibility, modes, noise, "
         "design studies, fits of measured data.",
    pretty_exceptions_enable=False,
    rich_markup_mode=None,  # plain help: "[Hz]" and "[dB]" are units, not markup
)


def _click_command(name: str):
    """The click command of a registered typer command or group ``name``."""
    for info in app.registered_commands:
        if info.name == name:
            return typer.main.get_command_from_info(
                info, pretty_exceptions_short=app.pretty_exceptions_short,
                rich_markup_mode=app.rich_markup_mode)
    for group in app.registered_groups:
        if group.name == name:
            return typer.main.get_group_from_info(
                group, pretty_exceptions_short=app.pretty_exceptions_short,
                suggest_commands=app.suggest_commands, rich_markup_mode=app.rich_markup_mode)
    raise LookupError(f"{COMMANDS[name][0]} registers no command {name!r}")  # a bug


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
