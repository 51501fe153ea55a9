"""The fit's parallel map: independent fits in forked processes (the machine's two cores)."""

from __future__ import annotations

import multiprocessing
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from typing import TypeVar

T = TypeVar("T")
PROCESSES = 2
"""Processes across the model-form hypotheses (the machine's two cores; 1: in process)."""
QUICK_BATCH = 6
"""Fewest quick fits worth forking for (benchmarks/bench_fit.py's x control: its three
quick form fits take 0.87 s forked and 0.73 s in process, busy machine)."""


_CALLS: list[Callable[[], object]] = []


def _call(i: int) -> object:
    return _CALLS[i]()


def parallel(calls: list[Callable[[], T]], least: int = 2) -> list[T]:
    """Each call's result, in :data:`PROCESSES` forked processes when there are ``least``
    or more calls (each a fit of ~0.1-1 s; a fork costs ~30 ms), else here, in order.
    Quick fits (~0.1 s) pass :data:`QUICK_BATCH`: a worker starts with the caches
    (:mod:`hamsas_cli.fit.forward`) of the fork and loses what it measures, which costs a
    few of them as much as it saves.

    The calls are closures (not picklable): the forked workers inherit them from
    ``_CALLS``; only their results travel back.
    """
    if len(calls) < max(2, least) or PROCESSES < 2:
        return [c() for c in calls]
    _CALLS[:] = calls
    try:
        context = multiprocessing.get_context("fork")
        with ProcessPoolExecutor(min(PROCESSES, len(calls)), mp_context=context) as pool:
            return list(pool.map(_call, range(len(calls))))
    finally:
        _CALLS.clear()
