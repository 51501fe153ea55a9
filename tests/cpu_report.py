"""``pytest --cpu-report``: each test file's CPU time [s], its own and its subprocesses'.

On a shared machine ``--durations`` (wall time) counts what other jobs take; the CPU a
test spends is its own (issue 19: the suite's wall time on 2 cores is about its CPU over
2). Each phase of a test (setup, call, teardown) records the CPU of its process
(``RUSAGE_SELF``) and of the children it waited for (``RUSAGE_CHILDREN``: a ``hamsas``
subprocess, a forked fit's workers) as a user property of its report, so the numbers
reach the controller under ``-n 2`` too; the summary sums them by file, largest first::

    .venv/bin/python -m pytest -n 2 --dist worksteal --cpu-report

A module fixture's CPU lands on the test that first asks for it, in each worker that runs
its file. Not in the sum: each worker's start-up and collection (~3 s each).
"""

from __future__ import annotations

import collections
import resource
from collections.abc import Iterator

import pytest

PROPERTY = "cpu_s"
"""The user property of a report: (own CPU, children's CPU) of that phase [s]."""

TOP = 25
"""Files listed in the summary (the rest summed in one line)."""


def _cpu() -> tuple[float, float]:
    own = resource.getrusage(resource.RUSAGE_SELF)
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime, children.ru_utime + children.ru_stime


def _measured(item: pytest.Item) -> Iterator[None]:
    own, children = _cpu()
    yield
    own_after, children_after = _cpu()
    item.user_properties.append((PROPERTY, (own_after - own, children_after - children)))


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_setup(item: pytest.Item) -> Iterator[None]:
    yield from _measured(item)


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_call(item: pytest.Item) -> Iterator[None]:
    yield from _measured(item)


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_teardown(item: pytest.Item) -> Iterator[None]:
    yield from _measured(item)


class Tally:
    """The controller's sums by file: (own, children) CPU [s] and tests."""

    def __init__(self) -> None:
        self.cpu: dict[str, list[float]] = collections.defaultdict(lambda: [0.0, 0.0])
        self.tests: collections.Counter[str] = collections.Counter()
        self.seen: set[tuple[str, str]] = set()

    @pytest.hookimpl
    def pytest_runtest_logreport(self, report: pytest.TestReport) -> None:
        # A report carries every property the item had when it was made: the phase's own
        # is the last one recorded, counted once per (test, phase).
        values = [v for name, v in report.user_properties if name == PROPERTY]
        if not values or (report.nodeid, report.when) in self.seen:
            return
        self.seen.add((report.nodeid, report.when))
        own, children = values[-1]
        path = report.nodeid.split("::")[0]
        self.cpu[path][0] += own
        self.cpu[path][1] += children
        if report.when == "call":
            self.tests[path] += 1

    @pytest.hookimpl
    def pytest_terminal_summary(self, terminalreporter: pytest.TerminalReporter) -> None:
        rows = sorted(self.cpu.items(), key=lambda kv: -sum(kv[1]))
        write = terminalreporter.write_line
        terminalreporter.section("CPU by file (own + subprocesses) [s]")
        for path, (own, children) in rows[:TOP]:
            write(f"{own + children:8.1f} {children:8.1f}  {self.tests[path]:4d}  {path}")
        rest = rows[TOP:]
        if rest:
            write(f"{sum(sum(v) for _, v in rest):8.1f} {sum(v[1] for _, v in rest):8.1f}"
                  f"  {sum(self.tests[p] for p, _ in rest):4d}  {len(rest)} other files")
        total = sum(sum(v) for v in self.cpu.values())
        write(f"{total:8.1f} {sum(v[1] for v in self.cpu.values()):8.1f}  "
              f"{sum(self.tests.values()):4d}  in all (columns: CPU, of it subprocesses, tests)")
