"""Entry point of the ``hamsas`` script (and of ``python -m hamsas_cli``).

Ctrl-C and SIGTERM are handled (:mod:`hamsas_cli.interrupt`) before the command line's
heavy imports (numpy, scipy, pydantic, h5py: about a second), so that a signal at any
moment ends the run with its one line and exit code, never a traceback from inside an
import. From the end of the imports to :func:`~hamsas_cli.cli.main`'s ``try`` the signals
are blocked (a signal then waits, pending, and is answered there).
"""

import os
import signal
import sys

from hamsas_cli import interrupt

try:  # (install inside: its own first instruction, or the handler's first raise, may come)
    interrupt.install()
    from hamsas_cli.cli import main

    # Held (pending) until main() is inside its ``try``: a function's first instruction
    # runs a handler for a signal that came since the last one, and main()'s is outside
    # it (a traceback from the handler); so is what a caller does before calling main().
    signal.pthread_sigmask(signal.SIG_BLOCK, set(interrupt.EXIT_CODES))
except BaseException as exc:  # a signal during the imports (nothing began), or what it broke
    signum = (getattr(exc, "signum", None) or interrupt.received()  # (an ImportError of a C
              or (signal.SIGINT if isinstance(exc, KeyboardInterrupt) else None))  # module)
    if signum is None:
        raise
    print(f"hamsas: {'interrupted' if signum == signal.SIGINT else 'terminated'}",
          file=sys.stderr)
    os._exit(interrupt.EXIT_CODES[signum])

__all__ = ["main"]

if __name__ == "__main__":
    main()
