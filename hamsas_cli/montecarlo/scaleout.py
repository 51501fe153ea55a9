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

import contextlib
import ctypes
import multiprocessing
import multiprocessing.resource_tracker
import multiprocessing.util
import os
import signal
import socket
import struct
import sys
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from typing import Any

from hamsas_cli import interrupt
from hamsas_cli.errors import HamsasError
from hamsas_cli.montecarlo.study import MonteCarloPlan, Partial, merge, run_chunk
from hamsas_cli.solve.kernel import one_blas_thread

Progress = Callable[[int], None]
"""Called with the number of chunks just finished."""


PARENT_POLL_S = 0.5
"""How often a worker checks that the process that started the pool is alive [s]."""


PR_SET_PDEATHSIG = 1
"""Linux ``prctl`` option: the signal a process gets when its parent dies."""


def _die_with_parent() -> None:
    """On Linux, SIGKILL this worker when its parent (the forkserver, which ends when the
    hamsas process does) dies: ``prctl(PR_SET_PDEATHSIG)``, no polling delay."""
    if not sys.platform.startswith("linux"):
        return
    with contextlib.suppress(OSError, AttributeError):
        ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, int(signal.SIGKILL))


def _init_worker(parent_pid: int) -> None:
    """A worker keeps BLAS on one thread for its life (the limit is not undone), ignores
    Ctrl-C (the parent handles it and ends the pool), and ends when the parent is gone --
    even on SIGKILL, which the parent cannot handle: by the kernel on Linux
    (:func:`_die_with_parent`), and everywhere within :data:`PARENT_POLL_S` (a daemon thread
    polls the parent, and its own parent, which a dead parent's forkserver leaves: a
    killed parent that is not yet reaped still answers ``kill(pid, 0)``)."""
    forkserver = os.getppid()
    _die_with_parent()
    one_blas_thread()
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)

    def watch() -> None:
        while True:
            try:
                os.kill(parent_pid, 0)
            except ProcessLookupError:
                os._exit(1)
            if os.getppid() != forkserver:
                os._exit(1)
            time.sleep(PARENT_POLL_S)

    threading.Thread(target=watch, daemon=True).start()


def _terminate(pool: ProcessPoolExecutor) -> None:
    """Cancel what has not started and kill the workers (their chunks are lost anyway);
    then release the pool's named semaphores, which the interpreter's exit hooks (skipped
    by an interrupted run) would have released, else the resource tracker reports them as
    "leaked" after the run's last line.

    The semaphores are released here, in this thread, before the exit: their queues are
    held until then. ``shutdown(wait=False)`` drops the executor's references, which left
    the pool's manager thread the last holder: ending, it freed the queues, and a
    semaphore's finalizer ran in that thread, unlinking the name and then telling the
    tracker. An exit in between (under load) left the tracker with a name already
    unlinked: its "leaked semaphore" and "No such file" lines after the run's own."""
    processes = list(getattr(pool, "_processes", {}).values())  # the executor's own list
    queues = [getattr(pool, name, None) for name in ("_call_queue", "_result_queue")]
    pool.shutdown(wait=False, cancel_futures=True)
    for process in processes:
        process.kill()
    for process in processes:
        process.join(timeout=5)
    multiprocessing.util._run_finalizers(0)  # what multiprocessing's atexit hook runs first
    del queues  # (their finalizers have run: freed anywhere now, they release nothing)


@contextlib.contextmanager
def _signals_held() -> Iterator[None]:
    """SIGINT and SIGTERM held while the pool starts: the forkserver and its workers
    started meanwhile inherit the blocked mask, so a Ctrl-C (sent to the whole
    process group) cannot print a traceback of their start-up; one that came is delivered
    here at the end, to the parent, which ends the pool. The resource tracker starts
    first: starting it unblocks SIGINT and SIGTERM (``multiprocessing.resource_tracker``
    blocks them around its spawn, then unblocks them, whatever the mask was), so started
    inside, it let the forkserver start with them open (a traceback, issue 18)."""
    multiprocessing.resource_tracker.ensure_running()
    with interrupt.held():
        yield


def run_local(plan: MonteCarloPlan, ranges: Sequence[tuple[int, int]], workers: int = 1,
              progress: Progress | None = None) -> Partial:
    """Run the chunks here (``workers == 1``) or in a local process pool, merged here."""
    if workers < 1:
        raise HamsasError(f"--workers = {workers}: expected at least 1")
    result: Partial | None = None
    limits = (plan.max_window_bins, plan.memory_limit_bytes)  # of the merged window
    if workers == 1 or len(ranges) == 1:
        with one_blas_thread():
            for start, stop in ranges:
                part = run_chunk(plan, start, stop)
                result = part if result is None else merge(result, part, *limits)
                if progress is not None:
                    progress(1)
    else:
        context = multiprocessing.get_context("forkserver")
        pool: ProcessPoolExecutor | None = None
        try:
            with _signals_held():
                pool = ProcessPoolExecutor(min(workers, len(ranges)), mp_context=context,
                                           initializer=_init_worker, initargs=(os.getpid(),))
                pending = {pool.submit(run_chunk, plan, start, stop) for start, stop in ranges}
                interrupt.pause("pool")
            while pending:  # merge each partial as it arrives, then drop it (and its future)
                done, pending = wait(pending, return_when=FIRST_COMPLETED)
                for future in done:
                    part = future.result()
                    result = part if result is None else merge(result, part, *limits)
                    if progress is not None:
                        progress(1)
                del done, future, part
        except BaseException:  # Ctrl-C, SIGTERM, an error: end the workers now, not later
            if pool is not None:
                _terminate(pool)
            raise
        pool.shutdown()
    assert result is not None  # ranges is not empty (chunk_ranges guarantees it)
    return result


SCHEDULER_SCHEMES = ("tcp", "inproc")
"""Scheduler address schemes accepted: ``tcp://`` (what a cluster listens on by default,
probed before dask connects) and ``inproc://`` (a scheduler in this process: tests).
``tls://`` would need certificates hamsas cannot pass; ``ws://`` and ``ucx://`` are not
tested."""

MAX_HANDSHAKE_BYTES = 2**16
"""Largest first message accepted from a scheduler [bytes]: dask's handshake (its
versions and compression) takes a few hundred bytes. Random bytes read as a length made
dask allocate 1.47 EiB."""


def _expected_scheduler(address: str, what: str) -> HamsasError:
    return HamsasError(f"--scheduler {address}: {what}; expected the address of a running "
                       "dask scheduler, e.g. tcp://host:8786")


def scheduler_endpoint(address: str) -> tuple[str, str, int | None]:
    """(scheme, host, port) of a scheduler address (``host:port`` means ``tcp://``), or
    one line for a scheme not in :data:`SCHEDULER_SCHEMES` or a port that is no number."""
    scheme, sep, rest = address.partition("://")
    if not sep:
        scheme, rest = "tcp", address
    if scheme not in SCHEDULER_SCHEMES:
        raise _expected_scheduler(address, f"scheme {scheme!r} is not supported (only "
                                  f"{', '.join(s + '://' for s in SCHEDULER_SCHEMES)})")
    if scheme == "inproc":
        return scheme, rest, None
    host, _, port = rest.rpartition(":")
    if not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise _expected_scheduler(address, "no host:port")
    return scheme, host.strip("[]"), int(port)


def _read_exactly(sock: socket.socket, n: int, deadline: float) -> bytes:
    data = b""
    while len(data) < n:
        sock.settimeout(max(deadline - time.monotonic(), 1e-3))
        block = sock.recv(n - len(data))
        if not block:
            raise ConnectionError("the peer closed the connection")
        data += block
    return data


def probe_scheduler(address: str, timeout_s: float) -> None:
    """Check, within ``timeout_s`` seconds in all, that a ``tcp://`` address answers as a
    dask scheduler: it sends its handshake first, a length-prefixed message of at most
    :data:`MAX_HANDSHAKE_BYTES`. A silent peer, a refused connection or a peer sending
    anything else is one line (dask itself waits on a silent peer until it hangs up, and
    takes random bytes for a frame length to allocate)."""
    scheme, host, port = scheduler_endpoint(address)
    if scheme != "tcp":
        return
    deadline = time.monotonic() + timeout_s
    try:
        with socket.create_connection((host, port), timeout=timeout_s) as sock:
            (length,) = struct.unpack("<Q", _read_exactly(sock, 8, deadline))
            if not 8 <= length <= MAX_HANDSHAKE_BYTES:
                raise _expected_scheduler(address, f"the peer's first message claims "
                                          f"{length} bytes, not a dask handshake (at most "
                                          f"{MAX_HANDSHAKE_BYTES})")
            _read_exactly(sock, length, deadline)
    except TimeoutError:
        raise _expected_scheduler(address, f"no dask handshake within {timeout_s:g} s") from None
    except OSError as exc:
        raise _expected_scheduler(address, f"cannot connect ({exc.strerror or exc})") from None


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
    if owned:
        probe_scheduler(str(scheduler), connect_timeout_s)
    try:
        client = Client(scheduler, timeout=f"{connect_timeout_s}s") if owned else scheduler
    except Exception as exc:  # a foreign peer at the boundary: any failure is a bad address
        raise _expected_scheduler(scheduler, f"cannot connect ({type(exc).__name__}: "
                                  f"{' '.join(str(exc).split())[:200]})") from None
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
