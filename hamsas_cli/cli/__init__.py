"""Floor 7: the ``hamsas`` command line. Commands parse, call the library, render, write.

:mod:`.app` holds the typer app and the common options; each command module registers its
commands on it when imported here.
"""

import os
import signal
import sys
import warnings

import typer

from hamsas_cli import interrupt
from hamsas_cli.cli import commands, config_command, fit, montecarlo  # noqa: F401  (registers the commands)
from hamsas_cli.cli.app import app
from hamsas_cli.errors import HamsasWarning


def _one_line_warning(message, category, filename, lineno, file=None, line=None) -> None:
    """A warning as the user reads it: ``hamsas: warning: ...`` on one line of stderr (a
    HamsasWarning names what it is about; others keep their category)."""
    kind = "" if issubclass(category, HamsasWarning) else f"{category.__name__}: "
    print(f"hamsas: warning: {kind}{' '.join(str(message).split())}", file=sys.stderr)


def main() -> None:
    """Entry point of the ``hamsas`` script.

    Exit codes: 0 done, 2 a user error (one line), 130 interrupted (Ctrl-C), 143
    terminated (SIGTERM). An interrupted run ends with one line, no traceback and no
    temporary or partial file (:mod:`hamsas_cli.interrupt`); it never exits 0.
    """
    interrupt.install()
    warnings.showwarning = _one_line_warning
    code: object = 0
    try:
        code = app(standalone_mode=False)
    except interrupt.Interrupted:
        pass
    except typer.TyperException as exc:  # a usage error (option type, unknown option): 1 line
        if type(exc).__name__ == "NoArgsIsHelpError":  # plain `hamsas`: the help
            exc.show()
            sys.exit(0)
        message = " ".join(exc.format_message().split())
        where = f"{exc.ctx.command_path}: " if getattr(exc, "ctx", None) else ""
        print(f"hamsas: error: {where}{message}", file=sys.stderr)
        sys.exit(2)
    except typer.Abort:
        print("hamsas: interrupted", file=sys.stderr)
        sys.exit(130)
    except SystemExit:
        if interrupt.received() is None:
            raise
    signum = interrupt.received()
    if signum is not None:
        print(f"hamsas: {'interrupted' if signum == signal.SIGINT else 'terminated'}",
              file=sys.stderr)
        # Every `finally` has run (temporary files removed, worker pools killed); exit now,
        # without the interpreter's exit hooks, which would join a killed pool's threads.
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(interrupt.EXIT_CODES[signum])
    sys.exit(code if isinstance(code, int) else 0)


__all__ = ["app", "main"]
