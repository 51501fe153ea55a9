"""benchmarks/bench_fit.py's clock: the CPU time of a command counts its forked workers too
(the fit screens candidates in two forked processes), so the set case's CPU ratio compares
the whole work on a shared machine, where wall time moves with the load."""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))

import bench_fit  # noqa: E402

BUSY = 0.3
"""CPU seconds the worker spins: it reads its own process clock, so it uses at least this."""

WORKER = f"""
import multiprocessing, time
def spin():
    t = time.process_time()
    while time.process_time() - t < {BUSY}:
        pass
p = multiprocessing.get_context("fork").Process(target=spin)
p.start(); p.join()
"""


def test_a_command_s_cpu_time_includes_the_workers_it_forks():
    wall, cpu = bench_fit.timed([sys.executable, "-c", WORKER])
    assert cpu >= BUSY  # the worker's spin alone, with the interpreter's start on top
    # one process spins at a time, so CPU cannot exceed wall (0.05 s: clock granularity)
    assert wall >= cpu - 0.05
