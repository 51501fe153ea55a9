"""The fit's parallel map (hamsas_cli.fit.parallel) forked for real.

The suite fits in process (conftest.py: pytest's workers take the two cores); here the
map forks as the command runs it: each call's result comes back in order, computed in
another process. A whole fit forked is compared with the same fit in process in
test_fit_support.py (``test_a_fit_forked_is_the_fit_in_process``).
"""

from __future__ import annotations

import os
from functools import partial

from hamsas_cli.fit import parallel


def _call(k: int) -> tuple[int, int]:
    return k, os.getpid()


def test_the_forked_map_returns_each_result_in_order_from_other_processes(forked_fits):
    calls = [partial(_call, k) for k in range(5)]
    results = parallel.parallel(calls)
    assert [k for k, _ in results] == list(range(5))
    assert os.getpid() not in {pid for _, pid in results}
    # fewer calls than `least`: here, in order
    assert parallel.parallel(calls[:3], least=4) == [(k, os.getpid()) for k in range(3)]
    assert parallel.parallel([]) == []


def test_the_suite_fits_in_process():
    """conftest.py's setting, which the other fit tests' CPU times rely on."""
    assert parallel.PROCESSES == 1
    assert parallel.parallel([partial(_call, k) for k in range(3)]) == [
        (k, os.getpid()) for k in range(3)]
