"""Ctrl-C and SIGTERM that cannot be lost.

Python runs a signal handler between bytecodes, sometimes inside a garbage-collection or
weakref callback, where an exception it raises is printed as "Exception ignored" and
dropped, and the run then goes on and exits 0 with every file written. So the handler
both raises and *remembers*: a raise swallowed that way is not printed
(``sys.unraisablehook``), and :func:`check` (called before every rename into place, and
by the CLI at exit) raises again if a signal came, whatever swallowed the first raise.
"""

from __future__ import annotations

import signal
import sys

EXIT_CODES = {signal.SIGINT: 130, signal.SIGTERM: 143}
"""Exit code per signal (128 + the signal number, the shell's convention)."""

_received: list[int] = []


class Interrupted(BaseException):  # noqa: N818  (a BaseException like KeyboardInterrupt)
    """The run was interrupted by a signal; ``signum`` says which."""

    def __init__(self, signum: int) -> None:
        super().__init__(signal.Signals(signum).name)
        self.signum = signum

    @property
    def exit_code(self) -> int:
        return EXIT_CODES.get(self.signum, 128 + self.signum)


def _handler(signum: int, frame: object) -> None:
    _received.append(signum)
    raise Interrupted(signum)


def _unraisable(info: sys.UnraisableHookArgs) -> None:
    """An Interrupted raised inside a callback that cannot raise (a weakref or GC callback):
    not printed (it is remembered; :func:`check` raises it at the next rename)."""
    if isinstance(info.exc_value, Interrupted):
        return
    _default_unraisable(info)


_default_unraisable = sys.unraisablehook


def install() -> None:
    """Handle SIGINT and SIGTERM as :class:`Interrupted` (the CLI's entry point calls it)."""
    for signum in EXIT_CODES:
        signal.signal(signum, _handler)
    sys.unraisablehook = _unraisable


def received() -> int | None:
    """The first signal received since :func:`install`, or None."""
    return _received[0] if _received else None


def check() -> None:
    """Raise :class:`Interrupted` if a signal came (even if its first raise was lost)."""
    if _received:
        raise Interrupted(_received[0])
