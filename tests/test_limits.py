"""Sizes and ranges checked before anything is allocated (issue 18, items 4 and 8).

Every count is judged from its integers and every float input against a physical range
before an array exists: one line, exit 2, nothing written. A refusal that had built the
grid first would show in the allocation peak, so the peak (tracemalloc) is held to what
the interpreter's imports already cost, never to a duration.
"""

from __future__ import annotations

import contextlib
import gc
import importlib
import os
import re
import resource
import signal
import socket
import subprocess
import sys
import threading
import time
import tracemalloc
import warnings
from collections.abc import Iterator
from pathlib import Path

import pytest
from conftest import Paused
from typer.testing import CliRunner, Result

from hamsas_cli import interrupt
from hamsas_cli.cli.root import app
from hamsas_cli.errors import ConfigError, DataError, HamsasError
from hamsas_cli.io.figures import save_figure
from hamsas_cli.io.measured import read_measurement
from hamsas_cli.montecarlo.scaleout import probe_scheduler
from hamsas_cli.resources import format_bytes, format_count
from hamsas_cli.studies.sweep import grid_size, parse_axes, parse_axis
from hamsas_cli.tables import read_table

runner = CliRunner()
app_module = importlib.import_module("hamsas_cli.cli.app")  # (.app is also the app)

REFUSAL_PEAK_BYTES = 50 * 10**6
"""Allocations a refused command may make [bytes]: loading and validating the config
(a few MB); the smallest refused sweep here would need ~9 TB (10^8 points)."""


def refused(args: list[str], tmp_path: Path, match: str) -> Result:
    """``hamsas <args>`` in ``tmp_path``: exit 2, one line naming ``match``, nothing written,
    and no large allocation on the way."""
    with pytest.MonkeyPatch.context() as mp:
        mp.chdir(tmp_path)
        tracemalloc.start()
        try:
            result = runner.invoke(app, args)
            peak = tracemalloc.get_traced_memory()[1]
        finally:
            tracemalloc.stop()
    assert result.exit_code == 2, result.output
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("hamsas: error: "), result.stderr
    assert match in lines[0], lines[0]
    assert "Traceback" not in result.output
    assert list(tmp_path.iterdir()) == [], "a refused command wrote something"
    assert peak < REFUSAL_PEAK_BYTES, f"{peak / 1e6:.0f} MB allocated before the refusal"
    return result


@pytest.mark.parametrize("axes", [
    ["ip.frequency_hz=0.01:0.05:100000000000"],
    [f"ip.frequency_hz=0.01:0.05:{2**63}"],
    ["ip.frequency_hz=0.01:0.05:10000", "gas.vertical.frequency_hz=0.2:0.3:10000"],
    ["ip.frequency_hz=0.01:0.05:1000", "gas.vertical.frequency_hz=0.2:0.3:1000",
     "ip.mass_kg=100:200:1000"],
])
def test_a_sweep_too_large_is_refused_by_the_memory_check_before_its_grid(tmp_path, axes):
    args = ["sweep", *[w for a in axes for w in ("--set", a)]]
    refused(args, tmp_path, "grid points")
    # a limit given is the limit used, however large
    refused([*args, "--max-memory", "1TB"], tmp_path, "the limit is 1 TB")


def test_a_grid_past_the_float_range_is_counted_exactly():
    axes = [parse_axis(f"k{i}=1:2:10000000") for i in range(60)]
    assert grid_size(axes) == 10**420
    assert format_count(grid_size(axes)) == "1e+420"
    assert format_bytes(9 * 10**424) == "9e+424 B"
    assert format_count(2**63) == "9.22e+18"


@pytest.mark.parametrize(("args", "match"), [
    (["sweep", "--set", "ip.frequency_hz=1e300,1e301"], "--set ip.frequency_hz = 1e+300"),
    (["sweep", "--set", "ip_frequency_hz=log:1e-9:0.1:3"], "--set ip_frequency_hz = 1e-09"),
    (["synth", "--points", "100000000000"], "--points 100000000000: expected 2 to 20000"),
    (["synth", "--points", str(2**63)], "expected 2 to 20000"),
    (["synth", "--noise-db", "1e300"], "--noise-db = 1e+300: expected a number [dB]"),
    (["synth", "--floor-db", "1e300"], "--floor-db = 1e+300: expected a number [dB re ground]"),
    (["synth", "--noise-deg", "nan"], "--noise-deg = nan"),
    (["synth", "--perturb", "1e300"], "--perturb = 1e+300"),
    (["synth", "--ip-freq", "1e300"], "--ip-freq = 1e+300: expected a number [Hz]"),
    (["fit", "--ip-freq", "1e300", "measured.csv"], "--ip-freq = 1e+300: expected a number"),
])
def test_a_float_out_of_its_physical_range_is_one_line(tmp_path, args, match):
    refused(args, tmp_path, match)


def test_every_ip_frequency_input_has_the_range_of_ip_variants(tmp_path):
    """``--ip-freq`` of fit and a sweep point say what ``ip_variants`` say, range and reason."""
    reason = "an inverted pendulum is tuned by its load to tens of mHz"
    for args in (["transmissibility", "--ip-freq", "1e5"], ["fit", "--ip-freq", "1e5", "m.csv"],
                 ["sweep", "--set", "ip.frequency_hz=0.03,1e5"]):
        refused(args, tmp_path, reason)


def test_a_key_swept_twice_is_refused():
    with pytest.raises(ConfigError, match=r"ip.frequency_hz is swept twice .*expected each "
                       "key once"):
        parse_axes(["ip.frequency_hz=0.01:0.05:3", "ip.frequency_hz=0.02:0.04:2"])
    with pytest.raises(ConfigError, match="swept twice"):  # the two names of the IP tuning
        parse_axes(["ip_frequency_hz=0.01,0.02", "ip.frequency_hz=0.03"])
    assert [a.size for a in parse_axes(["ip.frequency_hz=0.01:0.05:3", "ip.mass_kg=1,2"])] \
        == [3, 2]


def test_a_repeated_sweep_axis_is_refused_by_the_cli(tmp_path):
    refused(["sweep", "--set", "ip.frequency_hz=0.01:0.05:3", "--set",
             "ip.frequency_hz=0.02:0.04:2"], tmp_path, "swept twice")


DTT = Path(__file__).resolve().parent / "data" / "dtt_fixtures_dttxml" / "test_DTT_20_f_pts.xml"


def test_an_empty_dtt_stream_is_named_not_a_python_type_error(tmp_path):
    empty = re.sub(rb"(<Stream[^>]*>)[^<]*(</Stream>)", rb"\1\2", DTT.read_bytes(), count=1)
    path = tmp_path / "empty_stream.xml"
    path.write_bytes(empty)
    with pytest.raises(DataError, match=r"line \d+: an empty <Stream> element: expected "
                       "base64") as caught:
        read_measurement(path, "z")
    assert "bytes-like" not in str(caught.value)


def test_a_table_named_by_a_config_is_quoted_in_excerpts_only(tmp_path):
    """A 3000-character header is not repeated whole into the error line."""
    table = tmp_path / "requirement.csv"
    table.write_text(f"frequency_hz,{'y' * 3000}\n1,2\n")
    result = runner.invoke(app, ["noise", "--set", f"noise.requirement.file={table}",
                                 "--out", str(tmp_path / "run")])
    assert result.exit_code == 2 and "yyyyyyyy..." in result.stderr
    assert len(result.stderr) < len(str(table)) + 300, result.stderr  # the words, 2 excerpts
    with pytest.raises(DataError) as caught:
        read_table(table).column("x" * 500)
    assert len(str(caught.value)) < len(str(table)) + 150


# --------------------------------------------------------------------------- the machine
def hamsas(args: list[str], cwd: Path, file_limit_bytes: int | None = None
           ) -> subprocess.CompletedProcess[str]:
    """``hamsas <args>`` in a subprocess (a file-size limit or a crash must not touch the
    test process), with at most ``file_limit_bytes`` per file (``ulimit -f``)."""
    def limit() -> None:
        if file_limit_bytes is not None:
            resource.setrlimit(resource.RLIMIT_FSIZE, (file_limit_bytes, file_limit_bytes))

    return subprocess.run([sys.executable, "-m", "hamsas_cli", *args], cwd=cwd, text=True,
                          capture_output=True, preexec_fn=limit, timeout=300,
                          env={**os.environ, "MPLBACKEND": "Agg"})


def one_line(result: subprocess.CompletedProcess[str], match: str) -> None:
    assert result.returncode == 2, (result.returncode, result.stderr[-2000:])
    assert result.stderr.count("\n") == 1 and result.stderr.startswith("hamsas: error: "), \
        result.stderr[-2000:]
    assert match in result.stderr, result.stderr


@pytest.mark.parametrize(("args", "file"), [
    (["synth", "--points", "2000", "--out", "run"], "run/measured.csv"),
    (["synth", "--points", "2000", "-o", "mine.csv"], "mine.csv"),
    (["transmissibility", "--points", "2000", "--out", "run"], "run/ip30mhz/transmissibility.h5"),
])
def test_a_file_size_limit_is_one_line_and_leaves_nothing(tmp_path, args, file):
    """``ulimit -f 64`` (EFBIG): it was a 44-line traceback (synth) and a segfault (an HDF5
    file): the HDF5 library must never see the failed write."""
    result = hamsas(args, tmp_path, file_limit_bytes=64 * 1024)
    one_line(result, f"{file}: File too large: expected a file size the limit allows")
    assert list(tmp_path.iterdir()) == []


@pytest.fixture
def small_disk(tmp_path):
    """A 512 KB tmpfs (root only; skipped elsewhere)."""
    disk = tmp_path / "disk"
    disk.mkdir()
    if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=512k", "tmpfs", str(disk)],
                      capture_output=True).returncode != 0:
        pytest.skip("cannot mount a tmpfs here (not root)")
    yield disk
    subprocess.run(["umount", str(disk)], check=True)


@pytest.mark.parametrize("command", [["transmissibility", "--points", "20000"], ["noise"]])
def test_a_full_disk_is_one_line_and_leaves_nothing(small_disk, command):
    """ENOSPC while an HDF5 file is written: it was a segfault (exit 139), after 667 lines of
    "Exception ignored in ... __dealloc__" for noise."""
    result = hamsas([*command, "--out", "run"], small_disk)
    one_line(result, ".h5: No space left on device: expected a disk with space left")
    assert list(small_disk.iterdir()) == []


def test_a_deleted_current_folder_is_one_line(tmp_path):
    gone = tmp_path / "gone"
    gone.mkdir()
    process = subprocess.Popen(
        [sys.executable, "-c", "import os, sys; os.rmdir(os.getcwd()); "
         "sys.argv = ['hamsas', 'transmissibility', '--points', '50']; "
         "from hamsas_cli.__main__ import main; main()"],
        cwd=gone, text=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    out, err = process.communicate(timeout=300)
    one_line(subprocess.CompletedProcess([], process.returncode, out, err),
             "No such file or directory: expected a folder that exists")


def test_an_out_folder_that_cannot_exist_is_one_line(tmp_path):
    result = runner.invoke(app, ["transmissibility", "--points", "50", "--out", "/proc/self/x"])
    assert result.exit_code == 2 and result.stderr.count("\n") == 1, result.output
    assert result.stderr.startswith("hamsas: error: /proc/self/x: ")  # not the staging name
    assert "expected a folder that exists" in result.stderr


def test_an_input_is_size_checked_before_it_is_hashed(tmp_path, monkeypatch):
    """A 20 GB (sparse) tolerance file was hashed whole for the manifest (~2 min here)
    before its reader refused it."""
    big = tmp_path / "big.yaml"
    with open(big, "wb") as f:
        f.truncate(20 * 10**9)

    def no_hash(path):
        raise AssertionError(f"{path} hashed")

    monkeypatch.setattr(app_module, "file_sha256", no_hash)
    result = runner.invoke(app, ["montecarlo", "--tolerances", str(big), "-n", "2",
                                 "--out", str(tmp_path / "run")])
    assert result.exit_code == 2, result.output
    assert result.stderr.count("\n") == 1
    assert f"{big}: 20000000000 bytes: expected an input file of at most" in result.stderr
    assert not (tmp_path / "run").exists()


# --------------------------------------------------------------------------- --scheduler
@contextlib.contextmanager
def peer(first_bytes: bytes) -> Iterator[str]:
    """A TCP server on localhost that sends ``first_bytes`` to whoever connects, then
    stays silent: its ``tcp://`` address."""
    server = socket.create_server(("127.0.0.1", 0))
    stop = threading.Event()

    def serve() -> None:
        server.settimeout(0.1)
        connections = []
        while not stop.is_set():
            try:
                connection, _ = server.accept()
            except TimeoutError:
                continue
            connection.sendall(first_bytes)
            connections.append(connection)
        for connection in connections:
            connection.close()

    thread = threading.Thread(target=serve, daemon=True)
    thread.start()
    try:
        yield f"tcp://127.0.0.1:{server.getsockname()[1]}"
    finally:
        stop.set()
        thread.join()
        server.close()


@pytest.mark.parametrize(("first_bytes", "match"), [
    (bytes(range(256)) * 16, "claims 506097522914230528 bytes, not a dask handshake"),
    ((10**9).to_bytes(8, "little"), "claims 1000000000 bytes"),  # would be allocated
    (b"", r"no dask handshake within 0\.5 s"),  # a silent peer
])
def test_a_peer_that_is_no_dask_scheduler_is_one_line_in_bounded_time(first_bytes, match):
    with peer(first_bytes) as address, pytest.raises(HamsasError, match=match):
        probe_scheduler(address, timeout_s=0.5)


def test_a_real_dask_scheduler_passes_the_probe():
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=0, processes=False, protocol="tcp://",
                                  dashboard_address=None) as cluster:
        probe_scheduler(cluster.scheduler_address, timeout_s=5.0)


@pytest.mark.parametrize("address", ["ws://host:8786", "tls://host:8786", "ucx://host:1",
                                     "tcp://host", "tcp://host:0"])
def test_a_scheduler_address_of_another_scheme_or_form_is_one_line(tmp_path, address):
    refused(["montecarlo", "-n", "2", "--scheduler", address], tmp_path, f"--scheduler {address}")


# --------------------------------------------------------------------------- signals
TRANSMISSIBILITY_50 = ["transmissibility", "--points", "50", "--ip-freq", "0.03"]


@pytest.mark.parametrize(("command", "point", "signum"), [
    (["noise", "--ip-freq", "0.03"], "wrote", signal.SIGINT),
    (["tune", "--ip-freq", "0.03"], "wrote", signal.SIGTERM),
    (TRANSMISSIBILITY_50, "wrote", signal.SIGINT),
    (TRANSMISSIBILITY_50, "exit", signal.SIGINT), (TRANSMISSIBILITY_50, "exit", signal.SIGTERM)],
    ids=["noise-wrote-INT", "tune-wrote-TERM", "transmissibility-wrote-INT",
         "transmissibility-exit-INT", "transmissibility-exit-TERM"])
def test_a_signal_at_the_wrote_line_is_answered_by_its_code_and_line(tmp_path, command, point,
                                                                     signum):
    """From just after the ``wrote`` line the default action used to kill the process
    (status -2 / -15, no line), or ``tune`` exited 0. The run pauses right after that
    line, or in its exit with the signals blocked, until the signal comes: the answer is
    the signal's code and its one line, the run folder already published whole. The
    figures are saved empty (``pixels=False``): they are done before either point.

    Each command at its point once, each signal at each point (5 runs, not every command
    with both signals: 8): SIGINT and SIGTERM take one handler
    (``hamsas_cli.interrupt._handler``) and differ only in their code and word
    (``EXIT_CODES``), which both checked points see; what a command does after its
    ``wrote`` line (tune's exit 0) does not depend on which signal came."""
    run = Paused([*command, "--out", "run"], point, tmp_path, pixels=False)
    returncode, out, err = run.signal(signum)
    code, word = {signal.SIGINT: (130, "interrupted"), signal.SIGTERM: (143, "terminated")}[signum]
    assert (returncode, err) == (code, f"hamsas: {word}\n"), (returncode, err[-2000:])
    assert run.before == "" and out.splitlines()[-1].startswith("wrote run/"), out[-2000:]
    assert (tmp_path / "run" / "manifest.json").is_file()


def test_a_signal_while_a_figure_is_written_leaves_no_file_open(tmp_path, monkeypatch):
    """A signal while PIL writes the PNG: PIL closes a file it opened itself only on an
    ``Exception``, so an interruption left it open (an "unclosed file" ResourceWarning
    line). The file is now opened, and closed, by hamsas."""
    import matplotlib.figure
    from PIL import Image

    def interrupted_write(image, fp, filename):
        fp.write(b"\x89PNG")
        raise interrupt.Interrupted(signal.SIGINT)

    monkeypatch.setitem(Image.SAVE, "PNG", interrupted_write)
    fig = matplotlib.figure.Figure()
    fig.add_subplot().plot([1, 2], [3, 4])
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        with pytest.raises(interrupt.Interrupted):
            save_figure(fig, tmp_path / "figure.png")
        gc.collect()
    assert [str(w.message) for w in caught if w.category is ResourceWarning] == []
    assert list(tmp_path.iterdir()) == []


def _children(pid: int) -> set[int]:
    """The live processes whose parent is ``pid`` (Linux /proc)."""
    found = set()
    for stat_file in Path("/proc").glob("[0-9]*/stat"):
        with contextlib.suppress(OSError, IndexError, ValueError):
            fields = stat_file.read_text().rsplit(")", 1)[1].split()
            if int(fields[1]) == pid and fields[0] != "Z":
                found.add(int(stat_file.parent.name))
    return found


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs Linux /proc")
def test_pool_workers_die_with_their_parent_on_sigkill(tmp_path):
    """SIGKILL of ``montecarlo`` left pool workers running (2 of 36 runs)."""
    process = subprocess.Popen(
        [sys.executable, "-m", "hamsas_cli", "montecarlo", "-n", "100000", "--points", "100",
         "--workers", "2", "--chunk", "50", "--out", "run"], cwd=tmp_path,
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env={**os.environ,
                                                                   "MPLBACKEND": "Agg"})
    workers: set[int] = set()
    for _ in range(1200):  # the pool starts within a few seconds; at most 120 s
        workers = {w for c in _children(process.pid) for w in _children(c)}
        if len(workers) >= 2 or process.poll() is not None:
            break
        time.sleep(0.1)
    process.kill()
    process.wait()
    assert len(workers) >= 2, "the pool never started"
    for _ in range(100):  # the kernel kills them at once (PR_SET_PDEATHSIG); at most 10 s
        if not any(_alive(w) for w in workers):
            break
        time.sleep(0.1)
    alive = [w for w in workers if _alive(w)]
    assert alive == [], f"workers {alive} outlived their parent"


def _alive(pid: int) -> bool:
    with contextlib.suppress(OSError, IndexError):
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    return False


def test_a_run_refused_inside_its_command_leaves_no_empty_folders(tmp_path, monkeypatch):
    """Issue 18 (limits' note): montecarlo's memory check runs inside its run folder, whose
    parents (out/baseline/) were created first and left behind, empty. They go with the
    refusal; a parent that held anything before stays."""
    monkeypatch.chdir(tmp_path)
    args = ["montecarlo", "--max-memory", "1", "-n", "100", "--seed", "1"]
    result = runner.invoke(app, args)
    assert result.exit_code == 2 and "--max-memory" in result.output, result.output
    assert list(tmp_path.iterdir()) == []
    (tmp_path / "out").mkdir()
    (tmp_path / "out" / "notes.txt").write_text("mine")
    assert runner.invoke(app, args).exit_code == 2
    assert sorted(p.name for p in tmp_path.rglob("*")) == ["notes.txt", "out"]
