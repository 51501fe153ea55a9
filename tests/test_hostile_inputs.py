"""Hostile inputs: whatever a config file, a ``--set`` or a tolerance file holds, hamsas
answers exit 0, or exit 2 with one line ``hamsas: error: ...`` and nothing written; never
a traceback, never a hang (docs/reliability.md).

The suites draw random attacks per input kind and drive the CLI through typer's
CliRunner. They are bounded for the everyday run (``HAMSAS_FUZZ_EXAMPLES``, default 30
each); the long campaign raises it::

    HAMSAS_FUZZ_EXAMPLES=2000 .venv/bin/python -m pytest tests/test_hostile_inputs.py

With ``HAMSAS_FUZZ_STATS=<file.json>`` each suite adds its counts (attacks, exit 0,
exit 2, by first words of the error) to that file.
"""

from __future__ import annotations

import collections
import contextlib
import hashlib
import json
import os
import re
import signal
import tempfile
import threading
from collections.abc import Iterator
from pathlib import Path
from typing import Any
from unittest import mock

import h5py
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner, Result

from hamsas_cli.cli import montecarlo as montecarlo_cli
from hamsas_cli.cli.root import app
from hamsas_cli.config.parameters import baseline_path, load_config, read_yaml
from hamsas_cli.config.yaml_text import MAX_DEPTH, MAX_NODES, MAX_YAML_BYTES
from hamsas_cli.montecarlo.tolerances import load_tolerances, shipped_tolerances_path

HOSTILE = Path(__file__).resolve().parent / "data" / "hostile"
REPO = Path(__file__).resolve().parents[1]
EXAMPLES = int(os.environ.get("HAMSAS_FUZZ_EXAMPLES", 30))
# Sized to what they prove (issue 19): each example is the smallest run of its command that
# still reads and checks the whole input (40 points, a Monte Carlo of 2 variants on 8
# points), since the claim (a result or one line, nothing partial, no hang) is about the
# input's path through the readers and checks, not about the size of the work; 30 a suite
# keeps the everyday run at ~2-5 s of CPU per suite, and the long campaign raises it.
FUZZ = settings(max_examples=EXAMPLES, deadline=None, database=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                       HealthCheck.filter_too_much])
HANG_SECONDS = 60.0
"""An invocation running longer than this is a hang (a valid Monte Carlo run takes ~2 s)."""

runner = CliRunner()
BASELINE_TEXT = baseline_path().read_text()
TOLERANCE_TEXT = shipped_tolerances_path().read_text()
STATS: dict[str, collections.Counter[str]] = collections.defaultdict(collections.Counter)


class Hang(Exception):
    """An invocation outlived :data:`HANG_SECONDS`."""


@contextlib.contextmanager
def _deadline(seconds: float) -> Iterator[None]:
    """Raise :class:`Hang` in the main thread after ``seconds`` (SIGALRM)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def alarm(signum: int, frame: Any) -> None:
        raise Hang(f"still running after {seconds:g} s")

    previous = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def invoke(args: list[str], kind: str, out: Path | None = None) -> Result:
    """Run ``hamsas <args>`` and check the promise; count the outcome under ``kind``."""
    with _deadline(HANG_SECONDS):
        result = runner.invoke(app, args)
    check(result, args, out)
    stats = STATS[kind]
    stats["attacks"] += 1
    if result.exit_code == 0:
        stats["exit 0"] += 1
    else:
        stats["exit 2"] += 1
        stats["error: " + _gist(result.stderr)] += 1
    return result


def check(result: Result, args: list[str], out: Path | None = None) -> None:
    """Exit 0; or exit 2, one line ``hamsas: error: ...``, no traceback, nothing written."""
    shown = f"hamsas {' '.join(a[:200] for a in args)[:2000]}"
    if result.exception is not None and not isinstance(result.exception, SystemExit):
        raise AssertionError(f"{shown}: raised {type(result.exception).__name__}: "
                             f"{str(result.exception)[:500]}") from result.exception
    assert "Traceback" not in result.output, f"{shown}: {result.output[-2000:]}"
    if result.exit_code == 0:
        return
    assert result.exit_code == 2, f"{shown}: exit {result.exit_code}: {result.output[-500:]}"
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert len(lines) == 1, f"{shown}: {len(lines)} lines on stderr: {result.stderr[-1000:]}"
    assert lines[0].startswith("hamsas: error: "), f"{shown}: {lines[0][:300]}"
    assert len([line for line in result.output.splitlines() if line.strip()]) == 1, shown
    if out is not None:
        assert not out.exists(), f"{shown}: wrote {out} although it failed"


def _gist(stderr: str) -> str:
    """A failure's kind for the counts: the error line without file names and values."""
    line = stderr.strip().removeprefix("hamsas: error: ")
    for pattern, name in ((r"given twice", "duplicate key"),
                          (r"nesting deeper", "nesting limit"),
                          (r"expands to more than|alias uses|recursive structure", "alias limit"),
                          (r"unknown key", "unknown key"),
                          (r"missing key", "missing key"),
                          (r"expected a number \[|from [-\d.e+]+ to", "out of range"),
                          (r"no key|expected an index|cannot follow", "no such key path"),
                          (r"expected valid YAML|expected a YAML value", "invalid YAML"),
                          (r"input should be|expected", "invalid value")):
        if re.search(pattern, line):
            return name
    return "other"


@pytest.fixture(scope="module", autouse=True)
def _write_stats() -> Iterator[None]:
    yield
    path = os.environ.get("HAMSAS_FUZZ_STATS")
    if not path:
        return
    old = json.loads(Path(path).read_text()) if Path(path).exists() else {}
    for kind, counts in STATS.items():
        merged = collections.Counter(old.get(kind, {}))
        merged.update(counts)
        old[kind] = dict(sorted(merged.items()))
    Path(path).write_text(json.dumps(old, indent=2) + "\n")


# --------------------------------------------------------------------------- strategies
TEXT = st.text(st.characters(blacklist_categories=("Cs",)), max_size=12)
NASTY_SCALARS = [
    "", "~", "null", "true", "no", "on", ".inf", "-.inf", ".nan", "0", "-0", "0.0", "-1",
    "5e-324", "1e-300", "1e-12", "1e-7", "1e300", "1e309", "-1e300", "1e10", "0x1F", "0o17",
    "1_000", "1:30", "2001-12-14", "abc", "'quoted'", '"dq\\x00"', "[]", "{}", "[1, 2, 3, 4]",
    "[1, [2, [3]]]", "{a: 1}", "*undefined", "&anchor 1", "!!python/object:os.system",
    "!!python/tuple [1]", "!!float abc", "!!int x", "!!int 0x", "!!binary ===",
    "!!timestamp 2020-13-45", "!!str", "!!map", "!!seq", "? complex", "|", ">", "%TAG",
    "---", "...", "- item", "@", "`", "\t", "[", "{", "]", "}", "'", '"', "a: b: c",
    "{a: 1, a: 2}", "&a [*a]", "<<: 1", "!<tag:x> 1", "\x1f", "\ufeff1", "é",
]
NUMBERS = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(-330, 330).map(lambda e: f"1e{e}"),
    st.integers(-10**20, 10**20).map(str),
    st.floats(1e-8, 1e8).map(lambda v: f"{v:.3g}"),
)
SCALARS = st.one_of(st.sampled_from(NASTY_SCALARS), NUMBERS, TEXT)


def _flow(value: Any) -> str:
    """A nested Python value as YAML flow text (scalars already YAML text)."""
    if isinstance(value, list):
        return "[" + ", ".join(_flow(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: {_flow(v)}" for k, v in value.items()) + "}"
    return value


NESTED = st.recursive(
    st.one_of(st.sampled_from(["1", "0.5", "abc", "-1", ".inf", "~", "*a"]), NUMBERS),
    lambda inner: st.one_of(st.lists(inner, max_size=5),
                            st.dictionaries(st.sampled_from(["a", "b", "mass_kg", "x"]),
                                            inner, max_size=4)),
    max_leaves=20,
).map(_flow)
PLAUSIBLE = st.one_of(  # numbers a model might take: the crashes hide among valid configs
    st.tuples(st.floats(1.0, 10.0), st.integers(-14, 14)).map(lambda t: f"{t[0]:.3g}e{t[1]}"),
    st.floats(-2.0, 2.0).map(lambda v: f"{v:.4g}"),
    st.lists(st.floats(0.5, 2.0).map(lambda v: f"{v:.3g}"), min_size=3, max_size=4)
    .map(lambda v: "[" + ", ".join(v) + "]"),
)
VALUES = st.one_of(SCALARS, NESTED, PLAUSIBLE, PLAUSIBLE, PLAUSIBLE,
                   st.integers(1, 80).map(lambda n: "[" * n + "]" * n),
                   st.integers(1, 80).map(lambda n: "[" * n))


def _key_paths(node: Any, prefix: tuple[str, ...] = ()) -> Iterator[str]:
    if isinstance(node, dict):
        items: Any = node.items()
    elif isinstance(node, list):
        items = ((str(i), v) for i, v in enumerate(node))
    else:
        return
    for key, value in items:
        path = (*prefix, str(key))
        yield ".".join(path)
        yield from _key_paths(value, path)


BASELINE = read_yaml(baseline_path())
KEY_PATHS = sorted(set(_key_paths(BASELINE)))


def _leaf(key: str) -> Any:
    node: Any = BASELINE
    for part in key.split("."):
        node = node[int(part)] if isinstance(node, list) else node[part]
    return node


LEAF_PATHS = [k for k in KEY_PATHS if not isinstance(_leaf(k), (dict, list))]
KEYS = st.one_of(
    st.sampled_from(KEY_PATHS), st.sampled_from(LEAF_PATHS), st.sampled_from(LEAF_PATHS),
    st.sampled_from(LEAF_PATHS), st.sampled_from(LEAF_PATHS),
    st.tuples(st.sampled_from(KEY_PATHS), st.sampled_from([".x", ".0", ".9", "..", ".*", ""]))
    .map("".join),
    st.tuples(st.sampled_from(KEY_PATHS), TEXT).map(lambda t: f"{t[0]}.{t[1]}"),
    TEXT,
)


@st.composite
def mutated_text(draw: st.DrawFn, text: str) -> str:
    """``text`` with 1-4 random line edits: delete, duplicate, replace a value, nest, insert."""
    lines = text.splitlines()
    for _ in range(draw(st.integers(1, 4))):
        if not lines:
            lines = [""]
        i = draw(st.integers(0, len(lines) - 1))
        action = draw(st.sampled_from(["delete", "duplicate", "value", "value", "value",
                                       "nest", "insert", "indent", "scale", "scale",
                                       "scale", "scale"]))
        if action == "delete":
            del lines[i]
        elif action == "duplicate":
            lines.insert(draw(st.integers(0, len(lines))), lines[i])
        elif action == "value":
            head, colon, _ = lines[i].partition(":")
            value = draw(VALUES)
            lines[i] = f"{head}: {value}" if colon else f"{lines[i]} {value}"
        elif action == "nest":
            n = draw(st.integers(1, 3 * MAX_DEPTH))
            head, colon, _ = lines[i].partition(":")
            lines[i] = f"{head}: {'[' * n}1{']' * n}" if colon else "[" * n + "]" * n
        elif action == "insert":
            lines.insert(i, draw(st.one_of(SCALARS, TEXT, st.builds(
                lambda k, v: f"{k}: {v}", st.sampled_from(KEY_PATHS), VALUES))))
        elif action == "indent":
            lines[i] = " " * draw(st.integers(0, 6)) + lines[i].lstrip()
        else:  # scale: a number of the file by 10^k, the file otherwise intact
            numbers = [j for j, line in enumerate(lines) if NUMBER.search(line)]
            if numbers:
                j = draw(st.sampled_from(numbers))
                factor = 10.0 ** draw(st.integers(-14, 14)) * draw(st.sampled_from([1, -1, 3]))
                lines[j] = NUMBER.sub(lambda m, f=factor: repr(float(m.group(1)) * f),
                                      lines[j], count=1)
    return "\n".join(lines) + "\n"


NUMBER = re.compile(r"(?<=[:\[,] )([-+]?\d+\.\d*(?:[eE][-+]?\d+)?)")


# --------------------------------------------------------------------------- the suites
@FUZZ
@given(text=mutated_text(BASELINE_TEXT), command=st.sampled_from(["modes", "derived"]))
def test_any_config_text_is_a_result_or_one_line(text, command):
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "cfg.yaml"
        path.write_text(text, encoding="utf-8")
        invoke([command, str(path)], "config text")


NUMERIC_LEAVES = [k for k in LEAF_PATHS
                  if isinstance(_leaf(k), (int, float)) and not isinstance(_leaf(k), bool)]
SCALED = st.tuples(st.sampled_from(NUMERIC_LEAVES), st.integers(-14, 14),
                   st.sampled_from([1.0, -1.0, 3.0, 0.5])).map(
    lambda t: (t[0], repr(float(_leaf(t[0]) or 1.0) * t[2] * 10.0 ** t[1])))
"""A number of the baseline scaled by 10^k: the --set values that reach the model."""
ITEMS = st.one_of(st.tuples(KEYS, VALUES), SCALED, SCALED)


def check_written(out: Path, kind: str) -> None:
    """A run that exited 0: its folder is one complete set (the manifest lists exactly the
    files there, byte for byte), and every number in its HDF5 files is finite except in
    the datasets that say what a NaN or inf means there (a ``non_finite`` attribute)."""
    manifest = json.loads((out / "manifest.json").read_text())
    listed = sorted(f["path"] for f in manifest["files"])
    on_disk = sorted(p.relative_to(out).as_posix() for p in out.rglob("*")
                     if p.is_file() and p.name != "manifest.json")
    if listed != on_disk or any(
            hashlib.sha256((out / f["path"]).read_bytes()).hexdigest() != f["sha256"]
            for f in manifest["files"]):
        STATS[kind]["partial sets"] += 1
        raise AssertionError(f"{out}: the files are not the manifest's set")
    for path in out.rglob("*.h5"):
        with h5py.File(path) as f:
            bad = _non_finite_datasets(f)
        if bad:
            STATS[kind]["non-finite outputs"] += 1
            raise AssertionError(f"{path}: non-finite values in {bad}")


def _non_finite_datasets(f: h5py.File) -> list[str]:
    """Numeric datasets of ``f`` holding a NaN or inf without a ``non_finite`` attribute."""
    found: list[str] = []

    def visit(name: str, node: Any) -> None:
        if (isinstance(node, h5py.Dataset) and node.dtype.kind in "fc"
                and "non_finite" not in node.attrs and not np.all(np.isfinite(node[()]))):
            found.append(name)

    f.visititems(visit)
    return found


@FUZZ
@given(items=st.lists(SCALED, min_size=1, max_size=3),
       command=st.sampled_from(["transmissibility", "noise"]))
def test_any_set_on_a_writing_command_writes_a_finite_set_or_nothing(items, command):
    """Numbers of the baseline scaled by 10^-14 .. 10^14 into commands that write files:
    exit 2 with one line and no run folder, or a complete, finite set."""
    kind = f"--set, {command} (files)"
    with tempfile.TemporaryDirectory() as folder:
        out = Path(folder) / "run"
        args = [command, "--ip-freq", "0.03", "--out", str(out)]
        for key, value in items:
            args += ["--set", f"{key}={value}"]
        args += (["--points", "40"] if command == "transmissibility"  # last: it wins
                 else ["--set", "noise.frequency_grid.points=40"])
        with mock.patch("matplotlib.figure.Figure.savefig", _stub_savefig):
            result = invoke(args, kind, out)
        if result.exit_code == 0:
            check_written(out, kind)


def _stub_savefig(self: Any, fname: Any, **kwargs: Any) -> None:
    """Figures say nothing about the input; an empty file keeps the run's set whole
    (``fname`` is the file hamsas opened, or a path)."""
    if not hasattr(fname, "write"):
        Path(fname).write_bytes(b"")


@FUZZ
@given(items=st.lists(ITEMS, min_size=1, max_size=3),
       command=st.sampled_from(["modes", "derived"]))
def test_any_set_is_a_result_or_one_line(items, command):
    args = [command]
    for key, value in items:
        args += ["--set", f"{key}={value}"]
    result = invoke(args, "--set KEY=VALUE")
    if result.exit_code == 2 and "--set" not in result.stderr:
        # a --set makes the file fail elsewhere: the line names the file *with* the --set
        assert " with --set " in result.stderr, result.stderr


def _tolerance_entry_key() -> st.SearchStrategy[str]:
    return st.one_of(st.sampled_from(KEY_PATHS),
                     st.sampled_from(KEY_PATHS).map(lambda k: re.sub(r"\.\d+(\.|$)", r".*\1", k)))


@st.composite
def tolerance_texts(draw: st.DrawFn) -> str:
    if draw(st.booleans()):
        return draw(mutated_text(TOLERANCE_TEXT))
    entries = []
    for _ in range(draw(st.integers(1, 3))):
        key = draw(_tolerance_entry_key())
        distribution = draw(st.sampled_from(["normal", "uniform", "gauss", "~"]))
        width = draw(st.sampled_from(["absolute", "relative", "both", "none"]))
        value = draw(st.one_of(NUMBERS, st.sampled_from(["0", "-1", "1e-3", "0.01", "abc"])))
        lines = [f"  {key}:", f"    distribution: {distribution}"]
        if width in ("absolute", "both"):
            lines.append(f"    absolute: {value}")
        if width in ("relative", "both"):
            lines.append(f"    relative: {value}")
        entries += lines
    return "schema_version: 1\nparameters:\n" + "\n".join(entries) + "\n"


def _no_figure(fig: Any, path: Any) -> None:
    """Stand-in for the PNG writer in the tolerance suite: the figures of a valid run cost
    half its time and say nothing about the input (built, not saved; pyplot never held
    them, so there is nothing to close)."""


@FUZZ
@given(text=tolerance_texts())
def test_any_tolerance_file_is_a_result_or_one_line(text):
    with tempfile.TemporaryDirectory() as folder, \
            mock.patch.object(montecarlo_cli, "save_figure", _no_figure):
        path, out = Path(folder) / "tol.yaml", Path(folder) / "out"
        path.write_text(text, encoding="utf-8")
        invoke(["montecarlo", "--tolerances", str(path), "-n", "2", "--points", "8",
                "--workers", "1", "--out", str(out)], "tolerance file", out)


# --------------------------------------------------------------------------- fixtures
def _one_line(args: list[str], out: Path | None = None) -> str:
    with _deadline(HANG_SECONDS):
        result = runner.invoke(app, args)
    check(result, args, out)
    assert result.exit_code == 2, result.output
    return result.stderr.strip()


def test_alias_bomb_is_refused_while_read():
    # a hang is caught by _one_line's deadline; that the read never builds the expansion
    # is proved by its allocations (tests/test_config.py), not by a wall-clock bound
    line = _one_line(["modes", str(HOSTILE / "alias_bomb.yaml")])
    assert f"expands to more than {MAX_NODES} values" in line, line
    assert len(line) < 300


def test_deep_nesting_is_refused_in_one_line():
    line = _one_line(["modes", str(HOSTILE / "deep_nesting.yaml")])
    assert f"nesting deeper than {MAX_DEPTH} levels" in line and "line 3" in line, line


def test_duplicate_key_names_both_lines():
    line = _one_line(["modes", str(HOSTILE / "duplicate_key.yaml")])
    assert line.endswith("duplicate_key.yaml: gravity_m_s2 given twice (lines 10 and 140): "
                         "expected each key once"), line


def test_duplicate_key_in_a_tolerance_file(tmp_path):
    out = tmp_path / "out"
    line = _one_line(["montecarlo", "--tolerances", str(HOSTILE / "duplicate_key_tolerances.yaml"),
                      "-n", "2", "--points", "8", "--workers", "1", "--out", str(out)], out)
    assert "parameters.gas.stiffness_scale.vertical.* given twice (lines 50 and 88)" in line


@pytest.mark.parametrize("command", ["modes", "montecarlo"])
def test_fifo_is_refused_without_waiting(tmp_path, command):
    fifo = tmp_path / "input.yaml"
    os.mkfifo(fifo)
    args = (["modes", str(fifo)] if command == "modes" else
            ["montecarlo", "--tolerances", str(fifo), "-n", "2", "--out", str(tmp_path / "o")])
    results: list[Result] = []
    worker = threading.Thread(target=lambda: results.append(runner.invoke(app, args)),
                              daemon=True)
    worker.start()
    worker.join(timeout=20)
    if worker.is_alive():  # unblock the reader before failing
        with open(fifo, "w"):
            pass
        worker.join(timeout=5)
        pytest.fail(f"hamsas {command} waited on a FIFO")
    check(results[0], args)
    assert results[0].exit_code == 2
    assert "is a FIFO (named pipe), not a regular file" in results[0].stderr


def test_a_large_file_is_refused_with_its_size(tmp_path):
    big = tmp_path / "big.yaml"
    big.write_text(BASELINE_TEXT + "#" * MAX_YAML_BYTES + "\n")
    line = _one_line(["modes", str(big)])
    assert f"bytes: expected a YAML parameter file of at most {MAX_YAML_BYTES} bytes" in line


@pytest.mark.parametrize(("item", "expected"), [
    ("gas.vertical.frequency_hz=abc", "--set gas.vertical.frequency_hz = 'abc': input should "
     "be a valid number; expected a number [Hz] from 0.0001 to 10000"),
    ("gas.vertical.frequency_hz=[1", "--set gas.vertical.frequency_hz=[1: column 3: "),
    ("gas.vertical.frequency_hz=*a", "found undefined alias 'a'"),
    ("gas.vertical.frequency_hz='", "--set gas.vertical.frequency_hz=': column 2: "),
    ("gas.vertical.frequency_hz=!!python/tuple [1]", "could not determine a constructor"),
    ("gas.vertical.frequency_hz=!!float abc", "could not convert string to float: 'abc'"),
    ("gas.vertical.frequency_hz={a: 1, a: 2}", "a given twice on line 1"),
    ("gas.vertical.frequency_hz=0", "--set gas.vertical.frequency_hz = 0: input should be "
     "greater than 0"),
    ("gas.vertical.frequency_hz=5e-324", "--set gas.vertical.frequency_hz = 5e-324: expected "
     "a number [Hz] from 0.0001 to 10000 (below 0.1 mHz"),
    ("gas.horizontal.frequency_hz=1e-12", "from 0.0001 to 10000"),
    ("optical_table.mass_kg=1e-300", "--set optical_table.mass_kg = 1e-300: expected a number "
     "[kg] from 1e-06 to 1e+06"),
    ("optical_table.mass_kg=1e100", "from 1e-06 to 1e+06"),
    ("gas.spacing_x_m=1e300", "--set gas.spacing_x_m = 1e+300: expected a number [m] from "
     "1e-06 to 1000"),
    ("gas.vertical.damping.quality_factor=5e-324", "expected a number from 0.001 to inf"),
    ("gas.vertical.notch_frequency_hz=1e4", "with --set gas.vertical.notch_frequency_hz=1e4: "
     "gas.vertical: a notch at 10000 Hz over the 0.03 Hz resonance"),
    ("gas.horizontal.counterweight_mass_kg=5e-324", "needs a wand payload arm"),
    ("little_pendulum.length_m=5e-324", "from 1e-06 to 1000"),
    ("ip.length_m=1e300", "from 1e-06 to 1000"),
    ("ip_variants.0.frequency_hz=1e300", "from 0.0001 to 1 (an inverted pendulum"),
    ("ip_variants.9=1", "--set ip_variants.9: '9': expected an index 0-1"),
    ("gravity_m_s2.x=1", "--set gravity_m_s2.x: 'x' cannot follow a value"),
])
def test_each_set_failure_of_issue_12_blames_the_set(item, expected):
    line = _one_line(["modes", "--set", item])
    assert expected in line, line
    assert "baseline.yaml:" not in line  # the file is not to blame


@pytest.mark.parametrize(("key", "value", "expected"), [
    ("    frequency_hz: 0.03        # table", "    frequency_hz: 5e-324", "gas.vertical."
     "frequency_hz = 5e-324: expected a number [Hz] from 0.0001 to 10000"),
    ("    frequency_hz: 0.54 ", "    frequency_hz: 1e-12", "gas.horizontal.frequency_hz = "
     "1e-12: expected a number [Hz]"),
    ("  mass_kg: 906.0", "  mass_kg: 1e-300", "optical_table.mass_kg = 1e-300"),
    ("  spacing_x_m: 1.1 ", "  spacing_x_m: 1e300", "gas.spacing_x_m = 1e+300"),
])
def test_values_that_break_a_division_are_refused_in_the_file(tmp_path, key, value, expected):
    lines = BASELINE_TEXT.splitlines()
    index = next(i for i, line in enumerate(lines) if line.startswith(key))
    lines[index] = value
    cfg = tmp_path / "cfg.yaml"
    cfg.write_text("\n".join(lines) + "\n")
    line = _one_line(["modes", str(cfg)])
    assert f"{cfg}: {expected}" in line, line


def test_ip_freq_out_of_range_gives_the_physical_reason():
    line = _one_line(["modes", "--ip-freq", "1e10"])
    assert line.startswith("hamsas: error: --ip-freq = 1e+10: expected a number [Hz] "
                           "from 0.0001 to 1 (an inverted pendulum is tuned"), line
    assert "pattern" not in line


def test_shipped_inputs_are_within_the_ranges():
    params = load_config(baseline_path())
    assert load_config(REPO / "configs" / "baseline.yaml") == params
    assert load_tolerances(REPO / "configs" / "tolerances.yaml", params).keys
    assert load_tolerances(None, params).keys


def test_the_checker_sees_a_traceback():
    """The promise can fail: a result carrying an exception is caught by :func:`check`."""
    bad = runner.invoke(app, ["modes"], catch_exceptions=True)
    bad.exception = ZeroDivisionError("float division by zero")  # as issue 12 found
    with pytest.raises(AssertionError, match="raised ZeroDivisionError"):
        check(bad, ["modes"])
