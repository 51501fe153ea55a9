"""Entry point of the ``hamsas`` script (and of ``python -m hamsas_cli``).

Ctrl-C and SIGTERM are handled (:mod:`hamsas_cli.interrupt`) before the command line's
heavy imports (numpy, scipy, pydantic, h5py: about a second), so that a signal at any
moment ends the run with its one line and exit code, never a traceback from inside an
import.
"""

import os
import signal
import sys

from hamsas_cli import interrupt

interrupt.install()
try:
    from hamsas_cli.cli import main
except interrupt.Interrupted as exc:  # a signal during the imports: nothing was started
    print(f"hamsas: {'interrupted' if exc.signum == signal.SIGINT else 'terminated'}",
          file=sys.stderr)
    os._exit(exc.exit_code)

__all__ = ["main"]

if __name__ == "__main__":
    main()
