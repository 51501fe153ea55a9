"""Where the Monte Carlo chunks run: in this process, in local worker processes, or on a
Dask cluster (``--scheduler tcp://host:8786``).

Every path runs the same :func:`hamsas_cli.montecarlo.study.run_chunk` on the same chunks and
merges with the same :func:`hamsas_cli.montecarlo.study.merge` (integer counts, disjoint
per-variant rows), so the result does not depend on where the chunks ran or in which
order they finished.

- ``workers=1`` (or a single chunk): in this process, one chunk after the other.
- ``workers>1``: a local pool of processes (``forkserver``), merged here as chunks finish.
  Processes, not threads: ``numpy.linalg.eig``, the largest single cost, holds the GIL
  (measured: two threads take twice as long as one). The pool starts in ~1 s; from a
  script, call it under ``if __name__ == "__main__":`` (the workers import the main
  module, as every ``multiprocessing`` start method but fork does).
- ``scheduler="tcp://..."``: an existing ``dask.distributed`` scheduler. The plan is
  scattered once to every worker, the chunks run as tasks, and they are merged there,
  pairwise as they finish (a reduction tree on the cluster); only the merged histogram
  and the per-variant rows come back. The workers need hamsas installed.

BLAS runs on one thread per chunk (threadpoolctl): the products are small, and the chunks
are the parallelism. Dask's worker processes are started with one BLAS thread already.
"""

from __future__ import annotations

import multiprocessing
import os
import signal
import threading
import time
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from typing import Any

from hamsas_cli.errors import HamsasError
from hamsas_cli.montecarlo.study import MonteCarloPlan, Partial, merge, run_chunk
from hamsas_cli.solve.kernel import one_blas_thread

Progress = Callable[[int], None]
"""Called with the number of chunks just finished."""


PARENT_POLL_S = 0.5
"""How often a worker checks that the process that started the pool is alive [s]."""


def _init_worker(parent_pid: int) -> None:
    """A worker keeps BLAS on one thread for its life (the limit is not undone), ignores
    Ctrl-C (the parent handles it and ends the pool), and ends itself within
    :data:`PARENT_POLL_S` when the parent is gone -- even on SIGKILL, which the parent
    cannot handle (a daemon thread polls it)."""
    one_blas_thread()
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)

    def watch() -> None:
        while True:
            time.sleep(PARENT_POLL_S)
            try:
                os.kill(parent_pid, 0)
            except ProcessLookupError:
                os._exit(1)

    threading.Thread(target=watch, daemon=True).start()


def _terminate(pool: ProcessPoolExecutor) -> None:
    """Cancel what has not started and kill the workers (their chunks are lost anyway)."""
    processes = list(getattr(pool, "_processes", {}).values())  # the executor's own list
    pool.shutdown(wait=False, cancel_futures=True)
    for process in processes:
        process.kill()
    for process in processes:
        process.join(timeout=5)


def run_local(plan: MonteCarloPlan, ranges: Sequence[tuple[int, int]], workers: int = 1,
              progress: Progress | None = None) -> Partial:
    """Run the chunks here (``workers == 1``) or in a local process pool, merged here."""
    if workers < 1:
        raise HamsasError(f"--workers = {workers}: expected at least 1")
    result: Partial | None = None
    if workers == 1 or len(ranges) == 1:
        with one_blas_thread():
            for start, stop in ranges:
                part = run_chunk(plan, start, stop)
                result = part if result is None else merge(result, part)
                if progress is not None:
                    progress(1)
    else:
        context = multiprocessing.get_context("forkserver")
        pool = ProcessPoolExecutor(min(workers, len(ranges)), mp_context=context,
                                   initializer=_init_worker, initargs=(os.getpid(),))
        try:
            pending = {pool.submit(run_chunk, plan, start, stop) for start, stop in ranges}
            while pending:  # merge each partial as it arrives, then drop it (and its future)
                done, pending = wait(pending, return_when=FIRST_COMPLETED)
                for future in done:
                    part = future.result()
                    result = part if result is None else merge(result, part)
                    if progress is not None:
                        progress(1)
                del done, future, part
        except BaseException:  # Ctrl-C, SIGTERM, an error: end the workers now, not later
            _terminate(pool)
            raise
        pool.shutdown()
    assert result is not None  # ranges is not empty (chunk_ranges guarantees it)
    return result


def run_dask(plan: MonteCarloPlan, ranges: Sequence[tuple[int, int]], scheduler: Any,
             progress: Progress | None = None, connect_timeout_s: float = 10.0) -> Partial:
    """Run the chunks on a Dask cluster and merge them there.

    Parameters
    ----------
    scheduler : str or distributed.Client
        The scheduler's address (``tcp://host:8786``) or a connected client.
    connect_timeout_s : float
        How long to try to reach the scheduler [s].
    """
    try:
        from distributed import Client
        from distributed import as_completed as dask_completed
    except ImportError:
        raise HamsasError("--scheduler needs dask.distributed: pip install "
                          "'dask[distributed]'") from None
    owned = not isinstance(scheduler, Client)
    try:
        client = Client(scheduler, timeout=f"{connect_timeout_s}s") if owned else scheduler
    except (OSError, TimeoutError, ValueError) as exc:
        raise HamsasError(f"--scheduler {scheduler}: cannot connect ({exc}); expected the "
                          "address of a running dask scheduler, e.g. tcp://host:8786") from None
    try:
        shared = client.scatter(plan, broadcast=True)
        chunks = [client.submit(run_chunk, shared, start, stop, pure=False)
                  for start, stop in ranges]
        chunk_keys = {c.key for c in chunks}
        pending = dask_completed(chunks)
        del chunks  # as_completed holds them until they finish; then only `ready` does
        ready: list[Any] = []
        for future in pending:  # merge any two finished results: a tree on the cluster
            if progress is not None and future.key in chunk_keys:
                progress(1)
            ready.append(future)
            if len(ready) == 2:
                pending.add(client.submit(merge, *ready, pure=False))
                ready = []
        (final,) = ready
        return final.result()
    finally:
        if owned:
            client.close()
