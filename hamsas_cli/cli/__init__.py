"""Floor 7: the ``hamsas`` command line. Commands parse, call the library, render, write.

:mod:`.root` holds the typer app, whose commands' modules are imported when a command is
used (:data:`.root.COMMANDS`); :mod:`.app` the common options; each command module
registers its commands on the app when imported.
"""

import contextlib
import os
import signal
import sys
import warnings

import typer

from hamsas_cli import interrupt
from hamsas_cli.cli import root
from hamsas_cli.errors import HamsasWarning


def _one_line_warning(message, category, filename, lineno, file=None, line=None) -> None:
    """A warning as the user reads it: ``hamsas: warning: ...`` on one line of stderr (a
    HamsasWarning names what it is about; others keep their category)."""
    kind = "" if issubclass(category, HamsasWarning) else f"{category.__name__}: "
    print(f"hamsas: warning: {kind}{' '.join(str(message).split())}", file=sys.stderr)


class _ReaderGone:
    """A text stream that stops writing, silently, once its reader has closed the pipe
    (``hamsas fit ... | head -1``): the run goes on and publishes its folder, and the
    exit code is the run's. Without it the first line after the pipe closed raised
    EPIPE inside the command, its run was discarded and click exited 1, the code of a
    bug, with no line."""

    def __init__(self, stream) -> None:
        self._stream, self._gone = stream, False

    def write(self, text: str) -> int:
        if not self._gone:
            try:
                return self._stream.write(text)
            except BrokenPipeError:
                self._gone = True
        return len(text)

    def flush(self) -> None:
        if not self._gone:
            try:
                self._stream.flush()
            except BrokenPipeError:
                self._gone = True

    def __getattr__(self, name: str):
        return getattr(self._stream, name)


def main() -> None:
    """Entry point of the ``hamsas`` script.

    Exit codes: 0 done, 1 a bug (its traceback), 2 a user error (one line), 130
    interrupted (Ctrl-C), 143 terminated (SIGTERM). An interrupted run ends with one line,
    no traceback and no temporary or partial file (:mod:`hamsas_cli.interrupt`); it never
    exits 0, wherever the signal lands: also after the ``wrote`` line (:func:`_leave`).
    An exception after a signal is what the signal broke, no bug: the Interrupted raised
    inside a C extension's module initialisation (scipy.optimize's HiGHS, imported late)
    comes out as "ImportError: initialization failed"; the signal's line only.
    """
    code = 1
    try:  # (everything inside: a signal may come at any instruction)
        interrupt.install()
        # blocked by hamsas_cli.__main__ until here; a signal held is answered now
        signal.pthread_sigmask(signal.SIG_UNBLOCK, set(interrupt.EXIT_CODES))
        warnings.showwarning = _one_line_warning
        sys.stdout = _ReaderGone(sys.stdout)
        code = _run()
    except interrupt.Interrupted:
        pass
    except BaseException:  # a bug: its traceback, exit code 1
        if interrupt.received() is None:  # (else what the signal broke: its line only)
            with contextlib.suppress(BaseException):
                sys.excepthook(*sys.exc_info())
    finally:
        try:  # from here a signal is only remembered (_leave's first instruction would raise)
            interrupt.remember_only()
        except interrupt.Interrupted:
            pass  # (the one raise: every later signal is remembered)
        _leave(code)


def _run() -> int:
    """The command line's exit code; a usage error as one line."""
    try:
        # "hamsas" however it was started: click names ``python -m hamsas_cli`` so, and the
        # line's "modes: " below is the command path after the program's name
        code = root.app(prog_name="hamsas", standalone_mode=False)
    except typer.TyperException as exc:  # a usage error (option type, unknown option): 1 line
        if type(exc).__name__ == "NoArgsIsHelpError":  # plain `hamsas`: the help
            exc.show()
            return 0
        message = _key_value_hint(sys.argv[1:]) or " ".join(exc.format_message().split())
        # the subcommand it is about ("modes: "), never "hamsas: " twice
        command = exc.ctx.command_path.partition(" ")[2] if getattr(exc, "ctx", None) else ""
        where = f"{command}: " if command else ""
        print(f"hamsas: error: {where}{message}", file=sys.stderr)
        return 2
    except typer.Abort:
        print("hamsas: interrupted", file=sys.stderr)
        return 130
    except SystemExit as exc:
        return exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
    return code if isinstance(code, int) else 0


def _key_value_hint(words: list[str]) -> str | None:
    """``--set KEY VALUE`` (a space) read as described, when it is what made click's usage
    error: VALUE took the CONFIG argument's place, and the config file became an "extra
    argument". The line says to join them; None when no ``--set`` item lacks its ``=``."""
    for option, item, value in zip(words, words[1:], [*words[2:], ""], strict=False):
        if option == "--set" and "=" not in item and not item.startswith("-"):
            return (f"--set {item}: expected KEY=VALUE; use --set {item}="
                    f"{value if value and not value.startswith('-') else 'VALUE'} (no space)")
    return None


def _leave(code: int) -> None:
    """Exit with ``code``, or with the signal's code and its line if one came.

    SIGINT and SIGTERM are only remembered from here on, and blocked: one that lands from
    then on (after the ``wrote`` line, during the exit) is answered here, never by the
    default action that killed the process without a line, nor inside the interpreter's
    shutdown, where it once aborted it, nor raised here (another thread, which the block
    does not cover, may take it: a traceback, exit 1). The exit skips the interpreter's
    exit hooks, which would join a killed pool's threads; every ``finally`` has run
    (temporary files removed, worker pools ended).
    """
    while True:  # the handler may still raise once, just before the block takes hold
        try:
            interrupt.remember_only()
            signal.pthread_sigmask(signal.SIG_BLOCK, set(interrupt.EXIT_CODES))
            break
        except interrupt.Interrupted:
            continue
    interrupt.pause("exit")
    pending = signal.sigpending() & set(interrupt.EXIT_CODES)
    signum = interrupt.received() or (min(pending) if pending else None)
    with contextlib.suppress(BaseException):  # a closed stdout must not change the code
        if signum is not None:
            print(f"hamsas: {'interrupted' if signum == signal.SIGINT else 'terminated'}",
                  file=sys.stderr)
        sys.stdout.flush()
        sys.stderr.flush()
    os._exit(interrupt.EXIT_CODES[signum] if signum is not None else code)


__all__ = ["main"]
# The typer app is hamsas_cli.cli.root.app (hamsas_cli.cli.app is the module of the common
# options: importing it makes that name the module).
