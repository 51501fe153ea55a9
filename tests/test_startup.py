"""Start-up: the command line imports a heavy package only where a command uses it.

Behaviour, not timing (``benchmarks/bench_startup.py`` measures the times): in a fresh
interpreter, ``hamsas --help`` and ``hamsas modes`` leave the packages below unimported, and
``hamsas modes`` scipy and the modules of hamsas it does not use.
"""

from __future__ import annotations

import importlib
import json
import subprocess
import sys

import pytest
import typer
import typer.main

from hamsas_cli.cli.root import COMMANDS, app

#: Imported by the commands that draw, fit, write HDF5, scale out or export state space.
HEAVY = ("matplotlib", "scipy.optimize", "scipy.sparse", "h5py", "dask", "distributed",
         "control", "dttxml")

RUN = """
import contextlib, io, json, sys
from hamsas_cli.cli import root
with contextlib.redirect_stdout(io.StringIO()), contextlib.suppress(SystemExit):
    root.app(args={argv!r}, prog_name="hamsas", standalone_mode=False)
print(json.dumps(sorted(m for m in {heavy!r} if m in sys.modules)))
"""


#: ``hamsas --help`` lists the commands without importing them (cli/root.py): not even the
#: model's own imports.
MODEL = ("numpy", "pydantic", "yaml", "scipy", "hamsas_cli.config")


#: ``hamsas modes`` prints a table: the model and the modal solver, none of the room's modules
#: that draw, write files, budget noise, export state space or fit (cli/modes.py), and not
#: scipy: the modal solver's eigenproblem is numpy's (solve/modes.py: generalized_eigh); nor
#: numpy.ma, which ``np.unique`` imports (numpy 2.4; model/assembly.py: coupled_groups).
NOT_FOR_MODES = ("hamsas_cli.plots", "hamsas_cli.io.hdf5", "hamsas_cli.io.figures",
                 "hamsas_cli.noise", "hamsas_cli.solve.statespace", "hamsas_cli.fit",
                 "hamsas_cli.studies", "hamsas_cli.cli.commands", "scipy", "numpy.ma")


@pytest.mark.parametrize(("argv", "unused"), [(["--help"], HEAVY + MODEL),
                                              (["modes"], HEAVY + NOT_FOR_MODES)],
                         ids=["--help", "modes"])
def test_a_quick_command_imports_no_heavy_package(argv, unused):
    done = subprocess.run([sys.executable, "-c", RUN.format(argv=argv, heavy=unused)],
                          capture_output=True, text=True, check=True)
    assert json.loads(done.stdout.splitlines()[-1]) == []


def test_the_listed_summaries_are_the_commands_own():
    """``hamsas --help`` shows :data:`COMMANDS`' summaries: each begins its command's help,
    and every registered command is listed (importing the modules registers them all)."""
    for module in {m for m, _ in COMMANDS.values()}:
        importlib.import_module(module)
    group = typer.main.get_command(app)
    ctx = typer.Context(group)
    for name, (_, summary) in COMMANDS.items():
        command = group.get_command(ctx, name)
        assert " ".join((command.help or "").split()).startswith(summary), name
    registered = {c.name for c in app.registered_commands} | {g.name for g in app.registered_groups}
    assert registered == set(COMMANDS)


def test_the_check_sees_a_heavy_import():
    """The test can fail: a command that writes HDF5 does import h5py."""
    code = RUN.format(argv=["statespace", "--help"], heavy=HEAVY).replace(
        "from hamsas_cli.cli import root", "import h5py\nfrom hamsas_cli.cli import root")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=True)
    assert json.loads(done.stdout.splitlines()[-1]) == ["h5py"]
