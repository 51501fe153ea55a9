"""Start-up: the command line imports a heavy package only where a command uses it.

Behaviour, not timing (``benchmarks/bench_startup.py`` measures the times): in a fresh
interpreter, ``hamsas --help`` and ``hamsas modes`` leave the packages below unimported.
"""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

#: Imported by the commands that draw, fit, write HDF5, scale out or export state space.
HEAVY = ("matplotlib", "scipy.optimize", "scipy.sparse", "h5py", "dask", "distributed",
         "control", "dttxml")

RUN = """
import json, sys
sys.argv = ["hamsas", *{argv!r}]
from hamsas_cli.cli import main
try:
    main()
except SystemExit:
    pass
print(json.dumps(sorted(m for m in {heavy!r} if m in sys.modules)))
"""


@pytest.mark.parametrize("argv", [["--help"], ["modes"]], ids=" ".join)
def test_a_quick_command_imports_no_heavy_package(argv):
    done = subprocess.run([sys.executable, "-c", RUN.format(argv=argv, heavy=HEAVY)],
                          capture_output=True, text=True, check=True)
    assert json.loads(done.stdout.splitlines()[-1]) == []


def test_the_check_sees_a_heavy_import():
    """The test can fail: a command that writes HDF5 does import h5py."""
    code = RUN.format(argv=["statespace", "--help"], heavy=HEAVY).replace(
        "from hamsas_cli.cli import main", "import h5py\nfrom hamsas_cli.cli import main")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=True)
    assert json.loads(done.stdout.splitlines()[-1]) == ["h5py"]
