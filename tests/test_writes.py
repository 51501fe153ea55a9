"""Writes that cannot be redirected, and runs that stop cleanly (issue 12, items 0 and 4)."""

from __future__ import annotations

import contextlib
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from conftest import Paused, hamsas_argv
from typer.testing import CliRunner

from hamsas_cli.cli.root import app
from hamsas_cli.errors import DataError
from hamsas_cli.io.atomic import atomic_path

runner = CliRunner()
HAMSAS = [sys.executable, "-m", "hamsas_cli"]


def _leftovers(folder: Path) -> list[Path]:
    return [p for p in folder.rglob("*") if p.name.startswith(".") or p.suffix == ".tmp"]


def test_atomic_path_keeps_the_old_file_and_leaves_nothing_on_failure(tmp_path):
    target = tmp_path / "result.h5"
    target.write_text("old")
    with pytest.raises(RuntimeError), atomic_path(target) as tmp:
        tmp.write_text("half")
        raise RuntimeError("interrupted")
    assert target.read_text() == "old"
    assert _leftovers(tmp_path) == []


def test_a_planted_symlink_never_redirects_a_write(tmp_path, no_figure_pixels):
    """Symlinks planted in an earlier run folder, at a file's name and at the old
    predictable temporary names: the folder is no longer the run hamsas wrote, so it is
    refused (issue 18) and the links' target is untouched; and a write through
    :func:`atomic_path` replaces a link at its final name, never writing its target."""
    victim = tmp_path / "victim.txt"
    victim.write_text("precious")
    args = ["transmissibility", "--ip-freq", "0.03", "--points", "50",
            "--out", str(tmp_path / "out")]
    assert runner.invoke(app, args).exit_code == 0
    out = tmp_path / "out" / "ip30mhz"
    (out / "transmissibility.h5").unlink()
    (out / "transmissibility.h5").symlink_to(victim)
    for pid in range(os.getpid() - 5, os.getpid() + 5):  # the old `.<name>.<pid>.tmp`
        (out / f".transmissibility.h5.{pid}.tmp").symlink_to(victim)
    result = runner.invoke(app, args)
    assert result.exit_code == 2 and "does not list" in result.output, result.output
    assert victim.read_text() == "precious"
    assert (out / "transmissibility.h5").is_symlink()

    final = tmp_path / "file.h5"
    final.symlink_to(victim)
    with atomic_path(final) as tmp:
        tmp.write_text("new")
    assert victim.read_text() == "precious"
    assert final.is_file() and not final.is_symlink() and final.read_text() == "new"


def test_a_file_made_at_the_name_while_hamsas_writes_is_never_replaced(tmp_path):
    """Issue 18: the -o check runs before the computation; a file the user saves at that
    name in the meantime is kept, and the result is not written over it (one line)."""
    target = tmp_path / "ss.h5"
    with pytest.raises(DataError, match="appeared while hamsas was writing"), \
            atomic_path(target) as tmp:
        tmp.write_text("hamsas result")
        target.write_text("the user's file")
    assert target.read_text() == "the user's file"
    assert _leftovers(tmp_path) == []


def test_a_new_name_is_written_whole(tmp_path):
    target = tmp_path / "ss.h5"
    with atomic_path(target) as tmp:
        tmp.write_text("hamsas result")
    assert target.read_text() == "hamsas result" and target.stat().st_nlink == 1
    assert _leftovers(tmp_path) == []


def test_an_existing_file_as_output_folder_is_one_line(tmp_path):
    blocker = tmp_path / "out"
    blocker.write_text("not a folder")
    result = runner.invoke(app, ["transmissibility", "--points", "20", "--out", str(blocker)])
    assert result.exit_code == 2
    assert result.output.count("\n") == 1 and "hamsas: error:" in result.output
    assert blocker.read_text() == "not a folder"


def test_a_folder_given_as_a_file_is_refused(tmp_path):
    with pytest.raises(DataError, match="is a folder"), atomic_path(tmp_path):
        pass


SIGNALS = [(signal.SIGTERM, 143, "terminated"), (signal.SIGINT, 130, "interrupted")]


@pytest.mark.skipif(os.name != "posix", reason="POSIX signals")
@pytest.mark.parametrize("point", ["staging", "staged"])
@pytest.mark.parametrize(("signum", "code", "word"), SIGNALS)
def test_a_signal_mid_run_ends_it_with_its_code_and_no_temporary_file(tmp_path, point, signum,
                                                                      code, word):
    """A transmissibility run signalled exactly where it is computing (its staging folder
    made, nothing in it) and where it has staged every file but not its manifest: the
    documented exit code, one line on stderr, no traceback, nothing left (the run paused
    at that point until the signal came: it cannot end first and skip the check). At
    ``staged`` the figures are staged too, saved empty (``pixels=False``: what a signal
    does there does not depend on their pixels); at ``staging`` none is begun."""
    run = Paused(["transmissibility", "--points", "200", "--out", "out"], point, tmp_path,
                 pixels=point == "staging")
    returncode, out, err = run.signal(signum)
    assert (returncode, err) == (code, f"hamsas: {word}\n"), err[-2000:]
    assert run.before == "" and "wrote" not in out
    assert list(tmp_path.iterdir()) == []


def _session(sid: int) -> list[int]:
    """The live processes of session ``sid`` (Linux /proc)."""
    found = []
    for stat_file in Path("/proc").glob("[0-9]*/stat"):
        with contextlib.suppress(OSError, IndexError, ValueError):
            fields = stat_file.read_text().rsplit(")", 1)[1].split()
            if int(fields[3]) == sid and fields[0] not in "ZX":
                found.append(int(stat_file.parent.name))
    return found


def _deaf_to(pid: int, signums: set[int]) -> bool:
    """Whether process ``pid`` blocks or ignores every signal of ``signums`` (its
    /proc status masks): a signal sent to it now cannot interrupt what it is doing."""
    masks = {}
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        name, _, value = line.partition(":")
        if name in ("SigBlk", "SigIgn"):
            masks[name] = int(value, 16)
    return all((masks["SigBlk"] | masks["SigIgn"]) >> (s - 1) & 1 for s in signums)


LOADED_POOL_END_MAIN = """
import sys, threading, time
import multiprocessing.resource_tracker as resource_tracker
import multiprocessing.synchronize as synchronize
import multiprocessing.util as util
from hamsas_cli.__main__ import main

def release(name, _release=synchronize.SemLock._cleanup):
    if threading.current_thread() is not threading.main_thread():
        synchronize.sem_unlink(name)  # preempted between unlinking and telling the tracker
        time.sleep(0.3)
        resource_tracker.unregister(name, "semaphore")
    else:
        _release(name)

def run_finalizers(minpriority=None, _run=util._run_finalizers):
    if minpriority == 0:
        time.sleep(0.3)  # preempted before it releases the pool's semaphores
    _run(minpriority)

synchronize.SemLock._cleanup = staticmethod(release)
util._run_finalizers = run_finalizers
sys.argv[0] = "hamsas"
main()
"""
"""``python -c`` text of the ``hamsas`` entry with the pool's end slowed as a loaded
machine may: the main thread late to release the pool's named semaphores, and another
thread that releases one slow between its two steps. On a busy machine the run once
printed the resource tracker's "leaked semaphore" and "No such file" lines after its
own: the pool's manager thread, the semaphores' last holder once the pool was shut down,
released one as it ended, and the run exited in between (montecarlo/scaleout.py
``_terminate``). Only wall time is added (0.6 s), no CPU."""


@pytest.mark.skipif(not Path("/proc/self/status").exists(), reason="needs Linux /proc")
@pytest.mark.parametrize(("signum", "code", "word"), SIGNALS)
def test_a_signal_while_the_pool_starts_is_one_line(tmp_path, signum, code, word):
    """Issue 18: a Ctrl-C while the Monte Carlo pool started printed a forkserver
    traceback. The signals are held while it starts, but starting the resource tracker
    unblocked them, so the forkserver and its workers started open to them. Paused at the
    pool's start, every process of the run (the run, the resource tracker, the forkserver,
    the workers still importing) now blocks or ignores both; the signal to the whole
    group, as a terminal sends it, gives the code and one line, and leaves no process and
    no file. The pool's end runs as on a loaded machine (:data:`LOADED_POOL_END_MAIN`),
    where the tracker's lines used to follow the run's one."""
    args = ["montecarlo", "-n", "4", "--chunk", "2", "--workers", "2", "--points", "50",
            "--out", "mc"]
    run = Paused(args, "pool", tmp_path, argv=[sys.executable, "-c", LOADED_POOL_END_MAIN])
    processes = _session(run.process.pid)
    assert len(processes) >= 4, processes  # the run, tracker, forkserver, a worker at least
    deaf = {pid: _deaf_to(pid, {signal.SIGINT, signal.SIGTERM}) for pid in processes}
    returncode, _, err = run.signal(signum, group=True)
    assert all(deaf.values()), deaf
    assert (returncode, err) == (code, f"hamsas: {word}\n"), err[-3000:]
    for _ in range(100):  # the workers die with the run (SIGKILL from it, or PDEATHSIG)
        if not _session(run.process.pid):
            break
        time.sleep(0.05)
    assert _session(run.process.pid) == []
    assert list(tmp_path.iterdir()) == []


def _marked(marker: str) -> list[int]:
    """Processes whose environment carries ``marker`` (the run and everything it started)."""
    found = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            if marker.encode() in (entry / "environ").read_bytes():
                found.append(int(entry.name))
        except OSError:
            continue
    return found


@pytest.mark.skipif(not Path("/proc/self/environ").exists(), reason="needs /proc")
@pytest.mark.parametrize("signum", [signal.SIGKILL, signal.SIGTERM])
def test_montecarlo_workers_end_with_their_parent(tmp_path, signum):
    """Issue 12: SIGTERM or SIGKILL of `hamsas montecarlo` left the forkserver, the
    resource tracker and the workers running for minutes. Workers watch their parent
    (every 0.5 s) and the parent ends the pool on SIGTERM: within 5 s nothing is left."""
    marker = f"HAMSAS_TEST_RUN={os.getpid()}_{signum}"
    env = {**os.environ, "HAMSAS_TEST_RUN": marker.split("=", 1)[1], "MPLBACKEND": "Agg"}
    err_file = open(tmp_path / "stderr.txt", "w")  # noqa: SIM115 (children inherit it)
    proc = subprocess.Popen([*HAMSAS, "montecarlo", "-n", "6000", "--workers", "2",
                             "--seed", "1", "--out", str(tmp_path / "mc")],
                            stdout=subprocess.DEVNULL, stderr=err_file, env=env)
    deadline = time.monotonic() + 60
    # the run, the forkserver, the resource tracker and the two workers
    while len(_marked(marker)) < 5 and time.monotonic() < deadline:
        time.sleep(0.2)
    if proc.poll() is not None:
        err_file.close()
        pytest.skip("the run ended before its pool started")
    time.sleep(1.0)
    proc.send_signal(signum)
    proc.wait(timeout=30)
    err_file.close()
    err = (tmp_path / "stderr.txt").read_text()
    deadline = time.monotonic() + 5
    while _marked(marker) and time.monotonic() < deadline:
        time.sleep(0.2)
    assert _marked(marker) == [], "processes left behind"
    if signum == signal.SIGTERM:
        assert proc.returncode == 143 and "terminated" in err and "Traceback" not in err
        assert not (tmp_path / "mc").exists()


def test_a_reader_that_closes_the_pipe_loses_no_run(tmp_path):
    """Review (issue 18): `hamsas ... | head -1` raised EPIPE at the first line after the
    reader left, inside the command: the run was discarded and the exit code was 1 (a bug's)
    with no line. The run now finishes, publishes its folder and exits 0."""
    out = tmp_path / "run"  # figures saved empty: the pipe is what is tested
    proc = subprocess.Popen([*hamsas_argv(pixels=False), "transmissibility", "--points", "60",
                             "--ip-freq", "0.03", "--out", str(out)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, env={**os.environ, "MPLBACKEND": "Agg"})
    proc.stdout.close()  # the reader is gone before the first line
    err = proc.stderr.read().decode()
    proc.stderr.close()
    assert proc.wait(timeout=120) == 0, err
    assert "Traceback" not in err and err.strip() == "", err
    assert (out / "manifest.json").is_file() and (out / "ip30mhz" / "transmissibility.h5").is_file()
