"""Shared fixtures: the baseline parameters and helpers to make variants of them."""

from __future__ import annotations

import contextlib
import os
import signal
from collections.abc import Iterator
from pathlib import Path
from typing import Any
from unittest import mock

import pytest

from hamsas_cli.cli.app import NO_PROGRESS_ENV
from hamsas_cli.config.dotted import apply_overrides
from hamsas_cli.config.parameters import Parameters, load_config, validate


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption("--cpu-report", action="store_true",
                     help="sum each test file's CPU, its own and its subprocesses' "
                          "(tests/cpu_report.py)")


def pytest_configure(config: pytest.Config) -> None:
    """Progress lines off (in subprocesses too): an output check must not depend on how
    fast the machine is; a test of the progress lines unsets it."""
    os.environ[NO_PROGRESS_ENV] = "1"
    # A shell starts a background job (`make test &`) with SIGINT ignored, and a child
    # inherits an ignored signal across exec: Python then installs no KeyboardInterrupt
    # handler, and the tests that send SIGINT to a hamsas child (test_runs, test_limits)
    # saw no interrupt. A terminal's user has SIGINT at its default: so do the tests.
    if signal.getsignal(signal.SIGINT) == signal.SIG_IGN:
        signal.signal(signal.SIGINT, signal.default_int_handler)
    if config.getoption("cpu_report"):
        import cpu_report

        config.pluginmanager.register(cpu_report, "cpu_report")
        if not hasattr(config, "workerinput"):  # the controller (or the only process)
            config.pluginmanager.register(cpu_report.Tally(), "cpu_report_tally")
    # Fits in this process (hamsas_cli.fit.parallel.PROCESSES = 1): pytest's own workers
    # (make test: -n 2) take the machine's two cores, and a forked worker starts without
    # the forward model's caches, which it measures again: the blind effect cases took
    # 64 s of CPU forked, 46 s in process (test_fit_blind, same window). The forked map is
    # checked in test_fit_parallel.py, a whole fit forked in test_fit_support.py, and
    # every fit run as a subprocess (test_memory) forks.
    from hamsas_cli.fit import parallel

    parallel.PROCESSES = 1


LONG_FIRST = (
    "test_fit_family.py", "test_fit_search.py", "test_figure_layout.py",
    "test_fit_coupling.py", "test_fit_joint.py", "test_fit_support.py", "test_fit_blind.py",
    "test_fit_set.py", "test_fit_set_alike.py", "test_fit_verdict.py", "test_fit_sensors.py",
    "test_fit_input_stop.py", "test_memory.py",
    "test_runs.py", "test_limits.py", "test_hostile_data.py", "test_hostile_inputs.py",
    "test_montecarlo.py", "test_writes.py", "test_fit_real_files.py",
)
"""The files that held the longest tests (a fit of 10-23 s, a 14 s module fixture) or the
most test-seconds in all, on the durations of ``make test`` at 1a27e52 (issue 19), roughly
longest single test first; the alike sets (two fits of 7-9 s of CPU) and the input stops
(15 s in 8 tests then, 7 s since their figures are saved empty) added on ``--cpu-report``
at 2846184. A fixed list: nothing here reads
a clock."""


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """:data:`LONG_FIRST`'s files first, in that order, then every other file as collected;
    each file's tests stay together and in their own order (a module-scoped fixture is made
    once per worker that runs its file). Why: ``make test`` runs ``-n 2 --dist worksteal``,
    which hands each worker a contiguous share of this order and lets an idle one steal
    from the end of the other's queue; a 20 s test that starts last is the run's tail
    however the rest is shared, one that starts first is not."""
    rank = {name: i for i, name in enumerate(LONG_FIRST)}
    items.sort(key=lambda item: rank.get(item.path.name, len(rank)))  # stable: file order


@pytest.fixture
def forked_fits(monkeypatch: pytest.MonkeyPatch) -> None:
    """The fit's parallel map forked, as the command runs it (``PROCESSES`` = 2)."""
    from hamsas_cli.fit import parallel

    monkeypatch.setattr(parallel, "PROCESSES", 2)


@pytest.fixture(scope="session")
def baseline() -> Parameters:
    return load_config()


def variant(params: Parameters, *overrides: str) -> Parameters:
    """The parameters with dotted ``key=value`` overrides applied (validated)."""
    data: dict[str, Any] = params.model_dump(mode="python")
    return validate(apply_overrides(data, overrides, "test"), "test")


LOSSLESS = (
    "gas.vertical.damping.quality_factor=.inf",
    "gas.horizontal.damping.quality_factor=.inf",
    "ip.damping.quality_factor=.inf",
    "little_pendulum.damping.quality_factor=.inf",
)


def _empty_figure_file(self: Any, fname: Any, **kwargs: Any) -> None:
    if not hasattr(fname, "write"):  # a path; an open file is left empty
        Path(fname).write_bytes(b"")


def unsaved_figures() -> contextlib.AbstractContextManager[Any]:
    """Within it, every figure is built but saved as an empty file (no layout, no pixels).

    For tests of what a run writes beside its figures (folders, manifests, HDF5, JSON):
    the run's set stays whole and goes through the same atomic writes, and ~1 s of CPU a
    figure is saved. What the figures show is tested where they are saved for real
    (test_figures.py, test_figure_layout.py: every command's figures).
    """
    return mock.patch("matplotlib.figure.Figure.savefig", _empty_figure_file)


@pytest.fixture
def no_figure_pixels() -> Iterator[None]:
    """:func:`unsaved_figures` for one test."""
    with unsaved_figures():
        yield


def run_entry_point(args: list[str], capsys: pytest.CaptureFixture[str],
                    monkeypatch: pytest.MonkeyPatch) -> tuple[int, str, str]:
    """``hamsas args`` through the script's own parsing and error handling, in this process:
    (exit code, stdout, stderr).

    ``hamsas_cli.cli._run`` is what ``main`` calls between installing the signal handlers and
    exiting: usage errors (a choice, a type) become their one line there, as in the script.
    For an error case it gives what a subprocess gives without a second start-up (~1 s of
    imports each); a test of the signals, the pipe or the exit itself still needs the process.
    """
    from hamsas_cli import cli

    monkeypatch.setattr("sys.argv", ["hamsas", *args])
    capsys.readouterr()
    code = cli._run()
    out, err = capsys.readouterr()
    return code, out, err


def one_line_error(result: Any) -> str:
    """The one ``hamsas: error:`` line of a CLI result that exited 2, without a traceback."""
    assert result.exit_code == 2, result.output
    lines = [line for line in result.output.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("hamsas: error:"), result.output
    assert "Traceback" not in result.output
    return lines[0]


UNSAVED_FIGURES_MAIN = """
import sys
from unittest import mock
from hamsas_cli.__main__ import main  # the script's signal handlers, before the heavy imports
from hamsas_cli.plots.style import figure_class  # matplotlib as the command imports it

def empty_figure_file(self, fname, **kwargs):
    if not hasattr(fname, "write"):  # a path; an open file (save_figure's) is left empty
        open(fname, "wb").close()

mock.patch.object(figure_class(), "savefig", empty_figure_file).start()
sys.argv[0] = "hamsas"
main()
"""
"""``python -c`` text of the ``hamsas`` script with :func:`unsaved_figures` in force."""


def hamsas_argv(pixels: bool = True) -> list[str]:
    """The start of a ``hamsas`` command line for a subprocess: ``python -m hamsas_cli``,
    or (``pixels=False``) the same entry point with every figure built and saved as an
    empty file, :func:`unsaved_figures` in the child. For a test of the process (its
    signals, exit code, pipe) at a moment the figures are done or not yet begun: their
    pixels are ~70 % of a small run's CPU (matplotlib's layout and PNG encoding) and say
    nothing about the process; what they show is tested where they are saved for real."""
    import sys

    return [sys.executable, "-m", "hamsas_cli"] if pixels else [
        sys.executable, "-c", UNSAVED_FIGURES_MAIN]


class Paused:
    """A ``hamsas`` run in a fresh process and session, stopped at a pause point
    (:func:`hamsas_cli.interrupt.pause`) until a signal comes: a test sends it exactly
    there, never after a guessed delay, so it can neither miss the point nor pass because
    the run ended first."""

    def __init__(self, args: list[str], point: str, cwd: Path, pixels: bool = True,
                 argv: list[str] | None = None) -> None:
        """``pixels=False``: figures saved empty (:func:`hamsas_argv`); ``argv``: another
        start of the command line (an entry point with something patched first)."""
        import subprocess

        from hamsas_cli.interrupt import PAUSE_ENV

        self.point = point
        self.process = subprocess.Popen(
            [*(argv or hamsas_argv(pixels)), *args], cwd=cwd, text=True,
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True,
            env={**os.environ, "MPLBACKEND": "Agg", PAUSE_ENV: point})
        self.marker = f"hamsas: test: paused at {point}\n"
        before = []
        for line in self.process.stderr:  # the run's own lines up to the pause
            if line == self.marker:
                break
            before.append(line)
        else:
            self.process.wait()
            raise AssertionError(f"the run never reached {point!r} (exit "
                                 f"{self.process.returncode}): {''.join(before)[-2000:]}")
        self.before = "".join(before)

    def signal(self, signum: int, group: bool = False) -> tuple[int, str, str]:
        """Send ``signum`` (to the whole session's group, as a terminal's Ctrl-C does, if
        ``group``); the exit code, stdout, and the stderr lines after the pause."""
        if group:
            os.killpg(self.process.pid, signum)
        else:
            self.process.send_signal(signum)
        out, err = self.process.communicate(timeout=120)
        return self.process.returncode, out, err
