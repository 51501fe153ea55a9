"""Run folders: named from the config, a manifest that tells what made them, never mixed.

Each command writes one run folder, published as a set (hamsas_cli/io/run.py). These
tests run real commands (small grids) and check the folder against the issue's promises:
two different runs land in two folders; a folder of another run is refused in one line
(or replaced with --force, as a whole); a folder hamsas did not write is never replaced;
the manifest's file list is exactly what is on disk, byte for byte; concurrent runs into
one folder leave one run's complete set; ``-o FILE`` writes exactly that file.
"""

from __future__ import annotations

import hashlib
import json
import os
import subprocess
import sys
from pathlib import Path

import h5py
import pytest
from conftest import hamsas_argv, one_line_error
from typer.testing import CliRunner

from hamsas_cli.cli.root import app

runner = CliRunner()
#: Figures built, saved empty (conftest.unsaved_figures): these tests are about what a run
#: writes beside them (folders, manifests; the subprocesses save theirs).
pytestmark = pytest.mark.usefixtures("no_figure_pixels")


def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def manifest(folder: Path) -> dict:
    return json.loads((folder / "manifest.json").read_text(encoding="utf-8"))


def assert_complete_set(folder: Path) -> dict:
    """The manifest lists exactly the files in ``folder`` (besides itself), with their bytes."""
    m = manifest(folder)
    on_disk = sorted(p.relative_to(folder).as_posix() for p in folder.rglob("*")
                     if p.is_file() and p.name != "manifest.json")
    assert [f["path"] for f in m["files"]] == on_disk
    for f in m["files"]:
        assert sha256(folder / f["path"]) == f["sha256"], f["path"]
        assert (folder / f["path"]).stat().st_size == f["bytes"]
    return m


def test_two_different_runs_land_in_two_folders_with_their_manifests(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    plain = runner.invoke(app, ["transmissibility", "--ip-freq", "0.03", "--points", "64"])
    assert plain.exit_code == 0, plain.output
    changed = runner.invoke(app, ["transmissibility", "--ip-freq", "0.03", "--points", "64",
                                  "--set", "gas.vertical.damping.type=hysteretic"])
    assert changed.exit_code == 0, changed.output
    folders = sorted(p for p in (tmp_path / "out" / "baseline").iterdir())
    assert len(folders) == 2, folders
    assert all(p.name.startswith("transmissibility-") for p in folders)  # options given
    hashes = set()
    for folder in folders:
        m = assert_complete_set(folder)
        assert m["schema"] == "hamsas.run" and m["command"] == "transmissibility"
        assert m["command_line"][:2] == ["hamsas", "transmissibility"]
        assert "--points" in m["command_line"]
        assert m["software"]["hamsas"] and m["software"]["numpy"]
        with h5py.File(folder / "ip30mhz" / "transmissibility.h5") as f:
            assert f.attrs["config_hash"] == m["config"]["hash"]
        hashes.add(m["config"]["hash"])
    assert len(hashes) == 2  # the two runs are two configs, each recorded


def test_a_run_of_the_config_as_it_stands_is_named_by_config_and_command(tmp_path,
                                                                          monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = runner.invoke(app, ["statespace"])
    assert result.exit_code == 0, result.output
    folder = tmp_path / "out" / "baseline" / "statespace"
    m = assert_complete_set(folder)
    assert m["options"] == {} and m["inputs"] == []
    assert {f["path"] for f in m["files"]} == {"ip30mhz/statespace.h5",
                                               "ip20mhz/statespace.h5"}


#: One IP variant on a coarse grid: which run owns a folder does not depend on how many
#: variants or points it computed (each variant costs its figures, ~1 s of CPU).
ONE_VARIANT = ["--ip-freq", "0.03", "--points", "64"]
SMALL_NOISE = ["noise", "--ip-freq", "0.03", "--set", "noise.frequency_grid.points=40"]


def test_a_folder_of_another_run_is_refused_and_kept_unless_force(tmp_path):
    out = tmp_path / "run"
    first = runner.invoke(app, ["transmissibility", *ONE_VARIANT, "--out", str(out)])
    assert first.exit_code == 0, first.output
    before = (out / "manifest.json").read_bytes()

    other = runner.invoke(app, [*SMALL_NOISE, "--out", str(out)])
    line = one_line_error(other)
    assert str(out) in line and "--force" in line and "transmissibility" in line
    assert (out / "manifest.json").read_bytes() == before  # nothing touched

    same = runner.invoke(app, ["transmissibility", *ONE_VARIANT, "--out", str(out)])
    assert same.exit_code == 0, same.output  # the same run again: replaced silently
    assert manifest(out)["identity"] == json.loads(before)["identity"]

    forced = runner.invoke(app, [*SMALL_NOISE, "--out", str(out), "--force"])
    assert forced.exit_code == 0, forced.output
    m = assert_complete_set(out)  # replaced as a whole: no transmissibility file left
    assert m["command"] == "noise"
    assert not list(out.rglob("transmissibility*"))


def test_a_folder_hamsas_did_not_write_is_never_replaced(tmp_path):
    out = tmp_path / "thesis"
    out.mkdir()
    (out / "chapter1.tex").write_text("irreplaceable")
    for extra in ([], ["--force"]):
        result = runner.invoke(app, ["transmissibility", "--points", "64", "--out", str(out),
                                     *extra])
        assert "not a hamsas run" in one_line_error(result)
    assert [p.name for p in out.iterdir()] == ["chapter1.tex"]
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # no staging left


def test_a_symlink_at_the_run_folder_is_refused_not_followed(tmp_path):
    """A link is not a folder hamsas wrote: refused (with --force too), link and target
    kept; the run never writes through it."""
    victim = tmp_path / "victim"
    victim.mkdir()
    out = tmp_path / "run"
    out.symlink_to(victim, target_is_directory=True)
    for extra in ([], ["--force"]):
        result = runner.invoke(app, ["transmissibility", "--points", "64", "--out", str(out),
                                     *extra])
        assert "is a symbolic link" in one_line_error(result)
    assert out.is_symlink() and list(victim.iterdir()) == []


def test_input_files_are_recorded_with_their_hashes(tmp_path):
    requirement = tmp_path / "requirement.csv"
    requirement.write_text("frequency_hz,requirement_m_per_rthz\n0.01,1e-6\n100,1e-9\n")
    out = tmp_path / "run"
    result = runner.invoke(app, [*SMALL_NOISE, "--requirement", str(requirement),
                                 "--out", str(out)])
    assert result.exit_code == 0, result.output
    m = assert_complete_set(out)
    assert m["inputs"] == [{"role": "requirement", "path": str(requirement),
                            "sha256": sha256(requirement)}]


def _hamsas(*args: str, cwd: Path, pixels: bool = True) -> subprocess.Popen:
    """``hamsas args`` in a fresh process; ``pixels=False``: its figures saved empty
    (conftest.hamsas_argv)."""
    env = dict(os.environ, MPLBACKEND="Agg")
    return subprocess.Popen([*hamsas_argv(pixels), *args], cwd=cwd, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


@pytest.mark.parametrize("second", [["--points", "64"], ["--points", "80", "--force"]])
def test_concurrent_runs_into_one_folder_leave_one_complete_set(tmp_path, second):
    """Two runs at once into one --out: whichever lands last, the folder is its whole set
    (the issue saw a set mixed from both runs in 2 of 4 tries). Figures saved empty
    (``pixels=False``): each still goes through the same staging and publication, and
    their pixels were ~3 of a run's 4 s of CPU; what they show is tested elsewhere
    (test_figures.py, test_figure_layout.py)."""
    out = tmp_path / "run"
    procs = [_hamsas("transmissibility", "--points", "64", "--out", str(out), cwd=tmp_path,
                     pixels=False),
             _hamsas("transmissibility", *second, "--out", str(out), cwd=tmp_path,
                     pixels=False)]
    for p in procs:
        _, err = p.communicate(timeout=120)
        assert p.returncode in (0, 2), err
    m = assert_complete_set(out)
    points = {len(h5py.File(out / v / "transmissibility.h5")["frequency_hz"])
              for v in ("ip30mhz", "ip20mhz")}
    assert len(points) == 1  # both variants from the same run
    assert points == {int(m["command_line"][m["command_line"].index("--points") + 1])}
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]


def test_dash_o_writes_exactly_that_file(tmp_path):
    target = tmp_path / "model.mat"
    result = runner.invoke(app, ["statespace", "--ip-freq", "0.03", "-o", str(target)])
    assert result.exit_code == 0, result.output
    assert [p.name for p in tmp_path.iterdir()] == ["model.mat"]
    assert target.read_bytes()[:10] == b"MATLAB 5.0"

    mismatch = runner.invoke(app, ["statespace", "--ip-freq", "0.03", "--format", "mat",
                                   "-o", str(tmp_path / "x.h5")])
    assert "the name says h5" in one_line_error(mismatch)
    several = runner.invoke(app, ["statespace", "-o", str(tmp_path / "ss.h5")])
    assert "2 IP variants" in one_line_error(several)
    assert [p.name for p in tmp_path.iterdir()] == ["model.mat"]


def test_a_killed_runs_staging_folder_is_removed_by_the_next_run(tmp_path):
    """SIGKILL runs no ``finally``: the next run into that folder removes what the dead
    process left (found by its pid, on this host only)."""
    out = tmp_path / "run"
    killed = _hamsas("transmissibility", "--points", "200000", "--out", str(out),
                     cwd=tmp_path)
    deadline = 60.0
    while deadline > 0 and not list(tmp_path.glob(".run.*.tmp")):
        subprocess.run(["sleep", "0.2"], check=True)
        deadline -= 0.2
    killed.kill()
    killed.communicate()
    left = list(tmp_path.glob(".run.*.tmp"))
    assert left, "the killed run had not started staging"
    result = runner.invoke(app, ["transmissibility", "--points", "64", "--out", str(out)])
    assert result.exit_code == 0, result.output
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]
    assert_complete_set(out)


SIGNALLED = [
    ("noise", [], 3.2), ("tune", [], 2.4), ("damp", [], 2.7),
    ("sweep", ["--set", "ip.frequency_hz=0.01:0.05:24"], 1.0),
    ("statespace", [], 0.85), ("synth", ["--points", "4000"], 0.35),
    ("fit", ["{data}", "--dof", "z"], 1.4),
]
"""(command, arguments, its run's CPU [s]): user + system of the whole run, start-up to its
last file, measured on the 2-core machine (``/usr/bin/time -f '%U %S' hamsas ...``). The
seeded moments fall at 35-80 % of it, from the imports (synth's, at 0.17 s of CPU) to
the figures (tune's, after its table), each answered 130 or 143 with nothing published; a
signal once the run is done is tested at that point (test_limits.py, the ``exit`` pause).
Re-measure when a command's CPU changes much."""


def _signal_at_cpu(proc: subprocess.Popen, signum: int, cpu_s: float,
                   wall_s: float = 30.0) -> None:
    """Send ``signum`` once ``proc`` has used ``cpu_s`` of CPU (user + system, Linux
    /proc/PID/stat, looked at every 20 ms), or ``wall_s`` have passed (a fit's forked
    workers run while its own CPU stands still), or at once if it has ended. A moment in
    the process's own CPU falls at the same point of its run whatever the machine's load:
    a delay of wall time fell in the imports under load and after the end when idle."""
    import contextlib
    import time

    tick = os.sysconf("SC_CLK_TCK")
    deadline = time.monotonic() + wall_s
    while proc.poll() is None and time.monotonic() < deadline:
        with contextlib.suppress(OSError, IndexError, ValueError):
            fields = Path(f"/proc/{proc.pid}/stat").read_text().rsplit(")", 1)[1].split()
            if (int(fields[11]) + int(fields[12])) / tick >= cpu_s:  # utime + stime
                break
        time.sleep(0.02)
    proc.send_signal(signum)


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs Linux /proc")
@pytest.mark.parametrize("k, command, args, run_cpu_s",
                         [(k, *case) for k, case in enumerate(SIGNALLED)],
                         ids=[c for c, _, _ in SIGNALLED])
def test_a_signal_at_a_random_moment_leaves_nothing_partial(tmp_path, k, command, args,
                                                            run_cpu_s):
    """Every writing command, SIGINT or SIGTERM at a random moment (seeded per case) of its
    run, from its start-up (the imports) to its last file (the figures, with their
    pixels): the documented exit code and one line, or exit 0 if it had finished; the run
    folder is absent or one complete set; no staging folder is left. The moment is a
    share of the run's CPU (:data:`SIGNALLED`), taken in the process's own CPU."""
    import random
    import signal

    rng = random.Random(1000 + k)
    signum = (signal.SIGINT, signal.SIGTERM)[k % 2]
    data = tmp_path / "data.csv"
    if "{data}" in args:
        made = runner.invoke(app, ["synth", "--dof", "z", "--seed", "1", "-o", str(data)])
        assert made.exit_code == 0, made.output
    out = tmp_path / "run"
    proc = _hamsas(command, *[str(data) if a == "{data}" else a for a in args],
                   "--out", str(out), cwd=tmp_path)
    _signal_at_cpu(proc, signum, rng.random() * run_cpu_s)
    _, err = proc.communicate(timeout=120)
    assert "Traceback" not in err
    if proc.returncode == -signum:
        # Killed by the default action: only possible once the interpreter, the run done,
        # has restored the default handlers on its way out; nothing is printed then.
        assert err == "" and out.exists()
    else:
        assert proc.returncode in (0, {signal.SIGINT: 130, signal.SIGTERM: 143}[signum]), err
    if proc.returncode > 0:
        assert len(err.strip().splitlines()) == 1, err
    if out.exists():
        assert_complete_set(out)
    else:
        assert proc.returncode != 0
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]


SIGNAL_AT_CALL = """
import os, signal, runpy, sys
import hamsas_cli.cli  # (imported before the hook: only the entry's own calls are watched)
target, sent = sys.argv[1], []

def hook(frame, event, arg):
    if (event == "call" and not sent and frame.f_code.co_name == target
            and frame.f_globals.get("__name__", "").startswith("hamsas_cli")):
        sent.append(target)
        os.kill(os.getpid(), signal.SIGINT)  # flagged now, taken at the function's start

sys.setprofile(hook)
sys.argv = ["hamsas", "--version"]
runpy.run_module("hamsas_cli", run_name="__main__", alter_sys=True)
"""


@pytest.mark.parametrize("function", ["install", "main", "remember_only", "_leave"])
def test_a_signal_at_the_first_instruction_of_the_entry_functions_is_one_line(function):
    """SIGINT sent as ``function`` is called (a profile hook: Python runs a pending signal's
    handler at a function's first instruction), in the stretches of the entry that no
    ``try`` covered: before ``main``'s (its own first instruction, install), and in its
    ``finally`` before ``_leave`` held the signals (the statespace run under load once
    printed the handler's traceback, interrupt.py ``_handler``). Each is one line, 130."""
    done = subprocess.run([sys.executable, "-c", SIGNAL_AT_CALL, function], text=True,
                          capture_output=True, timeout=120)
    assert (done.returncode, done.stderr) == (130, "hamsas: interrupted\n"), \
        done.stderr[-3000:]


SIGNAL_IN_THE_FIGURES_IMPORT = """
import os, signal, runpy, sys
import hamsas_cli.cli  # (imported before the hook: only what the run imports is watched)

def hook(frame, event, arg):
    if (event == "call" and frame.f_code.co_name == "<module>"
            and frame.f_globals.get("__name__") == "mpl_toolkits.mplot3d"):
        sys.setprofile(None)
        mask = signal.pthread_sigmask(signal.SIG_BLOCK, [])
        sys.stderr.write(f"held: {signal.SIGINT in mask and signal.SIGTERM in mask}\\n")
        os.kill(os.getpid(), signal.SIGINT)

sys.setprofile(hook)
sys.argv = ["hamsas", "transmissibility", "--points", "20", "--ip-freq", "0.03", "--out", "run"]
runpy.run_module("hamsas_cli", run_name="__main__", alter_sys=True)
"""


def test_a_signal_while_matplotlib_imports_is_answered_after_it(tmp_path):
    """SIGINT as matplotlib imports its 3-D axes, which the first figure's import does
    (``matplotlib.projections``, inside its own ``except Exception``: an Interrupted that a
    C module's initialisation turns into an ImportError became matplotlib's "Unable to
    import Axes3D" warning, a line before the signal's, seen at a random moment under
    load). The signals are held there; the signal is answered after the import: one line,
    130, no run folder."""
    done = subprocess.run([sys.executable, "-c", SIGNAL_IN_THE_FIGURES_IMPORT], text=True,
                          capture_output=True, timeout=120, cwd=tmp_path,
                          env=dict(os.environ, MPLBACKEND="Agg"))
    assert (done.returncode, done.stderr) == (130, "held: True\nhamsas: interrupted\n"), \
        done.stderr[-3000:]
    assert list(tmp_path.iterdir()) == []


SIGNAL_TURNED_INTO_AN_ERROR = """
import os, signal, sys
from hamsas_cli import cli
from hamsas_cli.__main__ import main

def run():
    try:
        os.kill(os.getpid(), signal.SIGINT)  # the handler raises Interrupted here
    except BaseException:
        raise ImportError("initialization failed")  # as a C module's init turns it

cli._run = run
main()
"""


def test_an_error_the_signal_caused_is_not_printed_as_a_bug():
    """SIGINT while a C extension module initialises (scipy.optimize's HiGHS, which
    statespace imports late): its init turns the Interrupted into "ImportError:
    initialization failed", which main() printed as a bug's traceback before the signal's
    line (found by SIGINT at random moments of statespace runs under load: 1 in 40).
    After a signal, the signal's line only, exit 130."""
    done = subprocess.run([sys.executable, "-c", SIGNAL_TURNED_INTO_AN_ERROR], text=True,
                          capture_output=True, timeout=120)
    assert (done.returncode, done.stderr) == (130, "hamsas: interrupted\n"), \
        done.stderr[-3000:]
