"""Ctrl-C and SIGTERM that cannot be lost.

Python runs a signal handler between bytecodes, sometimes inside a garbage-collection or
weakref callback, where an exception it raises is printed as "Exception ignored" and
dropped, and the run then goes on and exits 0 with every file written. So the handler
both raises and *remembers*: a raise swallowed that way is not printed
(``sys.unraisablehook``), and :func:`check` (called before every rename into place, and
by the CLI at exit) raises again if a signal came, whatever swallowed the first raise.
"""

from __future__ import annotations

import contextlib
import os
import signal
import sys
import time
from collections.abc import Iterator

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


_in_flight: list[bool] = [False]
"""Whether an :class:`Interrupted` is on its way up (raised, not swallowed)."""


def _handler(signum: int, frame: object) -> None:
    """Remember the signal; raise :class:`Interrupted` unless one already is on its way
    up: a second Ctrl-C raised inside the ``finally`` that the first one runs (removing the
    staging folder) would stop that cleanup halfway, or raise where nothing catches it (a
    traceback). A raise swallowed (:func:`_unraisable`) lets the next signal raise."""
    _received.append(signum)
    if not _in_flight[0]:
        _in_flight[0] = True
        raise Interrupted(signum)


def _remember(signum: int, frame: object) -> None:
    _received.append(signum)


def remember_only() -> None:
    """From now on SIGINT and SIGTERM are remembered, never raised (the exit: a signal
    handled by another thread, which the main thread's mask does not cover, used to raise
    inside it, a traceback and exit 1)."""
    for signum in EXIT_CODES:
        signal.signal(signum, _remember)


def _unraisable(info: sys.UnraisableHookArgs) -> None:
    """An Interrupted raised inside a callback that cannot raise (a weakref or GC callback):
    not printed (it is remembered; :func:`check` raises it at the next rename)."""
    if isinstance(info.exc_value, Interrupted):
        _in_flight[0] = False
        return
    _default_unraisable(info)


_default_unraisable = sys.unraisablehook


def install() -> None:
    """Handle SIGINT and SIGTERM as :class:`Interrupted` (the CLI's entry point calls it)."""
    _in_flight[0] = False
    for signum in EXIT_CODES:
        signal.signal(signum, _handler)
    sys.unraisablehook = _unraisable


@contextlib.contextmanager
def held() -> Iterator[None]:
    """SIGINT and SIGTERM held inside (blocked: one that comes waits, pending), answered as
    the block ends, by the handler's raise there; a process started inside inherits the
    mask (so the pool's start, :mod:`hamsas_cli.montecarlo.scaleout`, holds them). For a
    late import of a library whose own ``except Exception`` swallows what a signal broke
    inside it: matplotlib imports its 3-D axes so (``matplotlib.projections``), and an
    Interrupted raised in a C module's initialisation comes out as an ImportError; under
    load a Ctrl-C there printed matplotlib's "Unable to import Axes3D" warning, and the run
    went on to its "interrupted" line (two lines)."""
    before = signal.pthread_sigmask(signal.SIG_BLOCK, set(EXIT_CODES))
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, before)


def received() -> int | None:
    """The first signal received since :func:`install`, or None."""
    return _received[0] if _received else None


def check() -> None:
    """Raise :class:`Interrupted` if a signal came (even if its first raise was lost)."""
    if _received:
        raise Interrupted(_received[0])


PAUSE_ENV = "HAMSAS_TEST_PAUSE"
"""An environment variable for tests: the name of a :func:`pause` point, where the run
waits for a signal, so that a test sends it exactly there (never after a guessed delay)."""

PAUSE_LIMIT_S = 60.0
"""Longest wait at a pause point [s]: a test that sends no signal still ends."""


def pause(point: str) -> None:
    """At the named point, if :data:`PAUSE_ENV` names it, say so on stderr
    (``hamsas: test: paused at <point>``) and wait until SIGINT or SIGTERM comes: its
    handler raises here, or, where the signals are blocked, it stays pending and the
    run goes on. Otherwise nothing. The points: ``pool`` (the Monte Carlo pool started,
    signals held), ``staging`` (the run folder's staging made, nothing computed),
    ``staged`` (every file staged, no manifest), ``wrote`` (after the ``wrote`` line),
    ``exit`` (the exit, signals blocked)."""
    if os.environ.get(PAUSE_ENV) != point:
        return
    sys.stderr.write(f"hamsas: test: paused at {point}\n")  # for the test, not the user
    sys.stderr.flush()
    deadline = time.monotonic() + PAUSE_LIMIT_S
    while (time.monotonic() < deadline and not _received
           and not signal.sigpending() & set(EXIT_CODES)):
        time.sleep(0.01)  # an unblocked signal's handler raises Interrupted from here
