"""Floor 6: the ``hamsas`` command line. Commands parse, call the library, render, write.

:mod:`.app` holds the typer app and the common options; each command module registers its
commands on it when imported here.
"""

import sys

from hamsas_cli.cli import commands, fit, montecarlo  # noqa: F401  (registers the commands)
from hamsas_cli.cli.app import app


def main() -> None:
    """Entry point of the ``hamsas`` script."""
    sys.exit(app())


__all__ = ["app", "main"]
