"""Hostile measured data (issue 12): whatever file arrives, the reader returns a valid
Measurement or raises one DataError line, and ``hamsas fit`` exits 0, or 2 with one line on
stderr and nothing written. Never another exception, never a hang.

One hypothesis suite per input kind, each mutating a valid file: CSV text (a ``hamsas
synth`` CSV of 40 points), DTT XML (the fixtures of ``tests/data/dtt_fixtures_dttxml/``) and
HDF5 (a ``hamsas transmissibility`` file of 40 points, made once per session). The bulk goes
through :func:`read_measurement`; a few examples of each suite through the CLI (a fit takes
seconds). ``HAMSAS_FUZZ_EXAMPLES`` (default 30) sets the examples per suite; the CLI ones
stay at most 5.

Time limits: the CSV and DTT readers are Python, stopped by ``signal.alarm``; HDF5 is C
(an alarm cannot interrupt it), so the HDF5 suites read in a worker process that is killed
and reported when it does not answer in time. Hand-made attacks live in
``tests/data/hostile_data/`` (README there).
"""

from __future__ import annotations

import base64
import collections
import faulthandler
import json
import os
import re
import select
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager, nullcontext
from itertools import count
from pathlib import Path

import h5py
import numpy as np
import pytest
from conftest import unsaved_figures
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from hamsas_cli.cli.root import app
from hamsas_cli.errors import DataError
from hamsas_cli.fit.measurement import MAX_POINTS, MIN_USABLE_POINTS, Measurement
from hamsas_cli.io import measured_h5
from hamsas_cli.io.measured import read_measurement

DATA = Path(__file__).parent / "data"
HOSTILE = DATA / "hostile_data"
DTT = DATA / "dtt_fixtures_dttxml"
DARM = DTT / "2020-01-03_H1_DARM_OLGTF_LF_SS_5to1100Hz_15min.xml"
DARM_CHANNELS = {"input_channel": "H1:LSC-DARM1_IN2", "output_channel": "H1:LSC-DARM1_IN1"}
DTT_FILES = (DARM, DTT / "test_DTT_20_f_pts.xml", DTT / "test_DTT_21_f_pts.xml")

EXAMPLES = int(os.environ.get("HAMSAS_FUZZ_EXAMPLES", "30"))
CLI_EXAMPLES = min(5, EXAMPLES)
# Sized to what they prove (issue 19): the readers' examples are cheap (a parse of a
# 40-point file, ~0.03 s) and carry the claim (a Measurement or one DataError line); the CLI
# ones only add that ``hamsas fit`` turns the same answer into exit 0 or one line and
# nothing written, the same path for every damage, so a few (each a fit, ~1 s) suffice.
TIME_LIMIT_S = 30
"""Per read (and per CLI fit of 40 points): far above the worst seen (< 1 s per read)."""

FUZZ = settings(max_examples=EXAMPLES, deadline=None, database=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
CLI = settings(FUZZ, max_examples=CLI_EXAMPLES)

_serial = count()
TALLY: collections.Counter[tuple[str, str]] = collections.Counter()
"""(suite, outcome) -> examples, written to $HAMSAS_FUZZ_REPORT (JSON) at the end when set."""


@pytest.fixture(scope="session", autouse=True)
def _report_tally() -> Iterator[None]:
    yield
    if os.environ.get("HAMSAS_FUZZ_REPORT"):
        rows = [{"suite": k[0], "outcome": k[1], "examples": v} for k, v in sorted(TALLY.items())]
        Path(os.environ["HAMSAS_FUZZ_REPORT"]).write_text(json.dumps(rows, indent=1) + "\n")


def tally(suite: str, result: str) -> str:
    """Count one example's outcome: read, refused, exit 0, exit 2 (anything else failed)."""
    kind = ("refused" if result.startswith("refused") else "exit 2"
            if result.startswith("hamsas: error") else "exit 0" if result == "fitted" else result)
    TALLY[suite, kind] += 1
    return result


def _path(folder: Path, suffix: str) -> Path:
    return folder / f"case{next(_serial)}{suffix}"


@contextmanager
def time_limit(seconds: int = TIME_LIMIT_S) -> Iterator[None]:
    """Fail (not hang) when Python code inside runs longer than ``seconds``."""

    def expired(signum, frame):
        raise TimeoutError(f"no answer within {seconds} s: a hang")

    previous = signal.signal(signal.SIGALRM, expired)
    signal.alarm(seconds)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)


def check_measurement(m: Measurement, dof: str) -> None:
    """What a returned Measurement promises (the fit can take it as it is)."""
    assert isinstance(m, Measurement) and m.dof == dof
    f, h = m.frequency_hz, m.values
    assert f.dtype == float and h.dtype == complex and f.shape == h.shape == (len(m),)
    assert MIN_USABLE_POINTS <= len(m) <= MAX_POINTS
    assert np.all(np.isfinite(f)) and np.all(f > 0) and np.all(np.diff(f) > 0)
    assert np.all(np.isfinite(h)) and np.all(h != 0)
    if m.coherence is not None:
        c = m.coherence
        assert c.shape == f.shape and np.all((c >= 0) & (c <= 1))
        assert np.count_nonzero(c > 0) >= MIN_USABLE_POINTS


def check_refusal(exc: DataError, path: Path) -> str:
    """One line, naming the file."""
    message = str(exc)
    assert len(message.splitlines()) == 1 and message == message.strip(), repr(message)
    assert message.startswith(str(path)), message
    return message


def outcome(path: Path, dof: str = "z", **channels: str) -> str:
    """``"read"`` or ``"refused: <message>"``; any other exception fails the test."""
    with time_limit():
        try:
            m = read_measurement(path, dof, **channels)
        except DataError as exc:
            return "refused: " + check_refusal(exc, path)
    check_measurement(m, dof)
    return "read"


def run_fit(path: Path, out: Path, *extra: str, drawn: bool = False) -> str:
    """``hamsas fit FILE --dof z --max-effects 0``: exit 0 with the results written, or exit 2
    with one line on stderr and nothing written. Returns the stderr line or ``"fitted"``.

    Unless ``drawn``, fit.png is built and saved empty (:func:`conftest.unsaved_figures`):
    it is still written through the same atomic path into the run's set, and its pixels
    (about half of a 40-point fit's CPU) say nothing about a fixed input's one line. The
    mutated inputs (``*_through_the_cli``) are ``drawn``: a value the reader accepts
    (1e-320, 1e30, -0) must also pass the figure's limits, ticks and layout."""
    with time_limit(3 * TIME_LIMIT_S), (nullcontext() if drawn else unsaved_figures()):
        result = CliRunner().invoke(app, ["fit", str(path), "--dof", "z", "--max-effects", "0",
                                          "--out", str(out), *extra])
    assert result.exception is None or isinstance(result.exception, SystemExit), \
        repr(result.exception)
    assert result.exit_code in (0, 2), (result.exit_code, result.output)
    if result.exit_code == 0:
        assert (out / "fit.json").is_file() and not result.stderr
        return "fitted"
    lines = result.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"hamsas: error: {path}"), result.stderr
    assert not out.exists(), "a refused fit wrote into --out"
    return lines[0]


# --------------------------------------------------------------------------- CSV
@pytest.fixture(scope="session")
def synth_csv(tmp_path_factory) -> str:
    """A valid ``hamsas synth`` CSV of 40 points (with coherence), as text."""
    path = tmp_path_factory.mktemp("synth") / "s.csv"
    result = CliRunner().invoke(app, ["synth", "--dof", "z", "--points", "40", "-o", str(path)])
    assert result.exit_code == 0, result.output
    return path.read_text(encoding="utf-8")


CELLS = st.one_of(
    st.text(max_size=12),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(min_value=-10**30, max_value=10**30).map(str),
    st.sampled_from(["", " ", "nan", "NaN", "inf", "-inf", "1e309", "-0", "0", "1.5", "7",
                     "1_0", "0x10", "1,2", "\ufeff1", "１", "\x00", "'1'", "1e-320"]),
)


@st.composite
def mutated_csv(draw, text: str) -> str:
    """``text`` after 1 to 4 mutations: cells replaced, rows dropped, duplicated or swapped,
    the header mangled, a coherence set, junk lines, a BOM, CRLF, a cut."""
    lines = text.splitlines()
    first = next(i for i, line in enumerate(lines) if not line.startswith("#"))
    for _ in range(draw(st.integers(1, 4))):
        op = draw(st.sampled_from(["cell", "cell", "drop", "duplicate", "swap", "header",
                                   "coherence", "junk", "cut"]))
        rows = len(lines) - first - 1
        if op == "cell" and rows > 0:
            i = draw(st.integers(first + 1, len(lines) - 1))
            cells = lines[i].split(",")
            cells[draw(st.integers(0, len(cells) - 1))] = draw(CELLS)
            lines[i] = ",".join(cells)
        elif op == "drop" and rows > 0:
            for _ in range(draw(st.integers(1, rows))):
                if len(lines) > first + 1:
                    del lines[draw(st.integers(first + 1, len(lines) - 1))]
        elif op == "duplicate" and rows > 0:
            i = draw(st.integers(first + 1, len(lines) - 1))
            lines.insert(draw(st.integers(first + 1, len(lines))), lines[i])
        elif op == "swap" and rows > 1:
            i, j = (draw(st.integers(first + 1, len(lines) - 1)) for _ in range(2))
            lines[i], lines[j] = lines[j], lines[i]
        elif op == "header" and first < len(lines):
            names = lines[first].split(",")
            how = draw(st.sampled_from(["text", "drop", "upper", "space", "extra", "order"]))
            if how == "text":
                names[draw(st.integers(0, len(names) - 1))] = draw(st.text(max_size=15))
            elif how == "drop":
                del names[draw(st.integers(0, len(names) - 1))]
            elif how == "upper":
                names = [n.upper() for n in names]
            elif how == "space":
                names = [f" {n} " for n in names]
            elif how == "extra":
                names.append(draw(st.sampled_from(["coherence", "phase_deg", "magnitude_db",
                                                   "real", "extra"])))
            else:
                names = draw(st.permutations(names))
            lines[first] = ",".join(names)
        elif op == "coherence":
            value = draw(st.sampled_from(["0", "0.0", "1", "1.5", "-0.1", "1e-300", "7.0"]))
            share = draw(st.sampled_from([1.0, 0.9, 0.5]))
            for i in range(first + 1, len(lines)):
                if draw(st.floats(0, 1)) < share and lines[i].count(",") == 3:
                    lines[i] = lines[i].rsplit(",", 1)[0] + "," + value
        elif op == "junk":
            lines.insert(draw(st.integers(0, len(lines))), draw(st.text(max_size=40)))
        elif op == "cut":
            joined = "\n".join(lines)
            lines = joined[:draw(st.integers(0, len(joined)))].split("\n")
    newline = draw(st.sampled_from(["\n", "\r\n", "\r"]))
    bom = draw(st.sampled_from(["", "", "\ufeff"]))
    return bom + newline.join(lines) + draw(st.sampled_from([newline, ""]))


@FUZZ
@given(data=st.data())
def test_mutated_csv_is_read_or_refused_in_one_line(synth_csv, tmp_path_factory, data):
    text = data.draw(mutated_csv(synth_csv))
    path = _path(tmp_path_factory.getbasetemp(), ".csv")
    path.write_text(text, encoding="utf-8", newline="")
    tally("csv", outcome(path))
    txt = path.with_suffix(".txt")  # the same text, as the .txt reader meets it
    path.rename(txt)
    tally("csv as .txt", outcome(txt))


@CLI
@given(data=st.data())
def test_mutated_csv_through_the_cli(synth_csv, tmp_path_factory, data):
    text = data.draw(mutated_csv(synth_csv))
    path = _path(tmp_path_factory.getbasetemp(), ".csv")
    path.write_text(text, encoding="utf-8", newline="")
    tally("csv cli", run_fit(path, path.with_suffix(".out"), drawn=True))


def test_valid_csv_is_fitted_and_a_bom_is_stripped(synth_csv, tmp_path):
    for name, text in (("plain.csv", synth_csv), ("bom.csv", "\ufeff" + synth_csv),
                       ("crlf.csv", synth_csv.replace("\n", "\r\n"))):
        path = tmp_path / name
        path.write_text(text, encoding="utf-8", newline="")
        assert outcome(path) == "read"
    assert outcome(HOSTILE / "bom.csv") == "read"
    assert run_fit(tmp_path / "bom.csv", tmp_path / "fit") == "fitted"


def test_points_beyond_the_maximum_are_refused_before_parsing_them(tmp_path):
    n = 10**6
    f = np.geomspace(1e-3, 1e3, n)
    path = tmp_path / "big.csv"
    path.write_text("frequency_hz,real,imag\n"
                    + "\n".join(f"{x:.17g},1,0" for x in f) + "\n", encoding="utf-8")
    with time_limit(10):
        with pytest.raises(DataError, match=rf"big\.csv: line {MAX_POINTS + 2}: {n} data rows: "
                           rf"expected at most {MAX_POINTS} points \(the fit solves"):
            read_measurement(path, "z")
    line = run_fit(path, tmp_path / "out")
    assert f"{n} data rows: expected at most {MAX_POINTS} points" in line


def test_zero_coherence_is_refused_not_fitted(tmp_path):
    path = HOSTILE / "zero_coherence.csv"
    assert outcome(path) == ("refused: " + f"{path}: coherence > 0 at 0 of 40 points: expected "
                             f"at least {MIN_USABLE_POINTS} points with information to fit "
                             "(a coherence of 0 carries none)")
    assert "coherence > 0 at 0 of 40 points" in run_fit(path, tmp_path / "out")


def _with_coherence(text: str, value: str) -> str:
    """A synth CSV (columns frequency_hz, real, imag, coherence) with every coherence
    ``value``."""
    lines = text.splitlines()
    first = next(i for i, line in enumerate(lines) if line.startswith("frequency_hz"))
    return "\n".join(lines[:first + 1] + [line.rsplit(",", 1)[0] + "," + value
                                           for line in lines[first + 1:] if line]) + "\n"


def test_a_coherence_without_information_is_refused_not_fitted(synth_csv, tmp_path):
    """Coherence 1e-300 passes "> 0", but at 10 averages its standard error of ln|H|
    (sqrt((1 - g) / (2 n g)), 10^149 neper; the clipped one 224) is beyond the 100 neper
    at which a point is given no weight: none was left, and the BIC's ln(n) raised
    (a traceback). Refused in one line, nothing written; with a set, naming the entry."""
    path = tmp_path / "c.csv"
    path.write_text(_with_coherence(synth_csv, "1e-300"), encoding="utf-8")
    line = run_fit(path, tmp_path / "out")
    # 1 / (1 + 2 * 10 * 100^2) = 5.0e-6: the coherence whose error is 100 neper
    assert line == (f"hamsas: error: {path}: coherence 1e-300 at most, 10 averages: 0 of 40 "
                    "points carry information (a standard error of ln|H| below 100 neper): "
                    "expected at least 10 with a coherence above 5e-06")
    assert "1000 averages: 0 of 40" in run_fit(path, tmp_path / "out", "--averages", "1000")
    good = tmp_path / "s.csv"
    good.write_text(synth_csv, encoding="utf-8")
    entries = tmp_path / "set.yaml"
    entries.write_text("measurements:\n  - file: s.csv\n    dof: z\n"
                       "  - file: c.csv\n    dof: z\n", encoding="utf-8")
    result = CliRunner().invoke(app, ["fit", str(entries), "--max-effects", "0", "--out",
                                      str(tmp_path / "set_out")])
    assert result.exception is None or isinstance(result.exception, SystemExit), \
        repr(result.exception)
    assert result.exit_code == 2, result.output
    assert result.stderr.splitlines() == [
        f"hamsas: error: {entries}: measurements[1] (c.csv): coherence 1e-300 at most, 10 "
        "averages: 0 of 40 points carry information (a standard error of ln|H| below 100 "
        "neper): expected at least 10 with a coherence above 5e-06"]
    assert not (tmp_path / "set_out").exists()


def test_no_point_left_with_weight_is_one_line_not_a_math_error():
    """Every point without weight, for any reason (lines, glitches, a noise scale): one
    line naming the measurement (the set's entry), never ``math.log(0)``."""
    from hamsas_cli.fit.knobs import Model
    from hamsas_cli.fit.modelfit import require_weighted_points, score
    from hamsas_cli.fit.noise import coherence_for, standard_error
    from hamsas_cli.fit.problem import Part, Problem, stacked
    from hamsas_cli.fit.residuals import LINE_SIGMA, WEIGHTLESS_SIGMA

    # the coherence at a given error, solved by hand: n = 10, 100 neper -> 1 / 200001
    assert coherence_for(100.0, 10) == pytest.approx(1 / 200001, rel=1e-12)
    assert standard_error(np.array([coherence_for(1.0, 10)]), 10)[0] == pytest.approx(1.0)
    f = np.geomspace(0.1, 10, 20)

    def part_problem(source: str, sigma: float) -> Problem:
        return Problem((Part("z", "z", "table.z", source, 0, len(f), True),), f,
                       np.zeros(len(f), complex), np.full(len(f), sigma))

    lost = part_problem("lost.csv", LINE_SIGMA)
    with pytest.raises(DataError, match=r"^lost\.csv: none of its 20 points left with "
                       r"weight .* 100 neper or more\): expected points with information"):
        require_weighted_points(lost)
    both = stacked([part_problem("ok.csv", 0.01), part_problem("lost.csv", WEIGHTLESS_SIGMA)])
    with pytest.raises(DataError, match=r"^set\.yaml: measurements\[1\] \(lost\.csv\): "):
        require_weighted_points(both, ["set.yaml: measurements[0] (ok.csv)",
                                       "set.yaml: measurements[1] (lost.csv)"])
    require_weighted_points(part_problem("ok.csv", 0.01))  # weighted: no complaint
    from hamsas_cli.config.parameters import load_config
    with pytest.raises(DataError, match=r"^lost\.csv: none of its 20 points"):
        score(lost, "baseline", (), Model(load_config(), 0.03), (), 0, ((),))


def test_coherence_above_one_is_refused_by_csv_and_dtt_alike():
    # CSV: 1.5 (and 7.0) refused, not clipped; the DTT reader's 7.0 case is in test_fit_data.
    path = HOSTILE / "coherence_above_one.csv"
    assert outcome(path) == (f"refused: {path}: line 5: coherence: 1.5: expected a number "
                             "in [0, 1]")


# --------------------------------------------------------------------------- DTT XML
B64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/="


@st.composite
def mutated_xml(draw) -> tuple[Path, bytes]:
    """A DTT fixture after 1 to 3 mutations: truncated, bytes flipped, a base64 stream
    corrupted (characters replaced, cut, padded), a Param's value replaced."""
    source = draw(st.sampled_from(DTT_FILES))
    data = bytearray(source.read_bytes())
    for _ in range(draw(st.integers(1, 3))):
        op = draw(st.sampled_from(["cut", "flip", "base64", "base64", "param"]))
        streams = [m.span(1) for m in re.finditer(rb"<Stream[^>]*>([^<]*)</Stream>", data)]
        params = [m.span(1) for m in re.finditer(rb"<Param [^>]*>([^<]*)</Param>", data)]
        if op == "cut":
            data = data[:draw(st.integers(0, len(data)))]
        elif op == "flip" and data:
            for _ in range(draw(st.integers(1, 8))):
                data[draw(st.integers(0, len(data) - 1))] ^= draw(st.integers(1, 255))
        elif op == "base64" and streams:
            lo, hi = draw(st.sampled_from(streams))
            how = draw(st.sampled_from(["chars", "cut", "pad", "garbage"]))
            if how == "chars" and hi > lo:
                for _ in range(draw(st.integers(1, 20))):
                    data[draw(st.integers(lo, hi - 1))] = ord(draw(st.sampled_from(B64)))
            elif how == "cut":
                data[draw(st.integers(lo, hi)):hi] = b""
            elif how == "pad":
                data[hi:hi] = draw(st.sampled_from([b"=", b"==", b"A", b"AAAA", b"\n"]))
            else:
                data[lo:hi] = base64.b64encode(draw(st.binary(max_size=64)))
        elif op == "param" and params:
            lo, hi = draw(st.sampled_from(params))
            value = draw(st.one_of(CELLS, st.sampled_from(["-1", "0", "1e9", "99999999999"])))
            data[lo:hi] = value.replace("<", "").replace("&", "").encode("utf-8", "replace")
    return source, bytes(data)


@FUZZ
@given(case=mutated_xml())
def test_mutated_dtt_xml_is_read_or_refused_in_one_line(tmp_path_factory, case):
    source, data = case
    path = _path(tmp_path_factory.getbasetemp(), ".xml")
    path.write_bytes(data)
    tally("dtt xml", outcome(path, **(DARM_CHANNELS if source == DARM else {})))


@CLI
@given(case=mutated_xml())
def test_mutated_dtt_xml_through_the_cli(tmp_path_factory, case):
    source, data = case
    path = _path(tmp_path_factory.getbasetemp(), ".xml")
    path.write_bytes(data)
    extra = [f"--{k.replace('_', '-')}={v}" for k, v in DARM_CHANNELS.items()]
    tally("dtt xml cli", run_fit(path, path.with_suffix(".out"),
                                 *(extra if source == DARM else []), drawn=True))


def _passwd_lines() -> list[str]:
    try:
        text = Path("/etc/passwd").read_text(errors="replace")
    except OSError:
        return []
    return [line for line in text.splitlines() if len(line) > 8]


@pytest.mark.parametrize("name", ["xxe_passwd.xml", "billion_laughs.xml"])
def test_xml_entity_attacks_are_refused_without_expanding(name, tmp_path):
    path = HOSTILE / name
    result = outcome(path, **DARM_CHANNELS)
    assert result.startswith(f"refused: {path}: cannot parse as DTT (diaggui) XML")
    line = run_fit(path, tmp_path / "out", "--input-channel", DARM_CHANNELS["input_channel"])
    listing = CliRunner().invoke(app, ["fit", "--list-channels", str(path)])
    assert listing.exit_code == 2 and len(listing.stderr.splitlines()) == 1
    for text in (result, line, listing.output):
        assert not any(p in text for p in _passwd_lines()), "/etc/passwd leaked"
        assert len(text) < 400, "an entity was expanded into the message"


# --------------------------------------------------------------------------- HDF5
WORKER = r"""
import json, sys, traceback
import numpy as np
from hamsas_cli.errors import DataError
from hamsas_cli.fit.measurement import MAX_POINTS, MIN_USABLE_POINTS
from hamsas_cli.io.measured import read_measurement
print("ready", flush=True)
for line in sys.stdin:
    path = line.rstrip("\n")
    try:
        m = read_measurement(path, "z")
        f, h, c = m.frequency_hz, m.values, m.coherence
        ok = (MIN_USABLE_POINTS <= len(m) <= MAX_POINTS and f.shape == h.shape
              and np.all(np.isfinite(f)) and np.all(f > 0) and np.all(np.diff(f) > 0)
              and np.all(np.isfinite(h)) and np.all(h != 0) and c is None and m.dof == "z")
        answer = {"kind": "read" if ok else "invalid", "text": repr(m)[:300]}
    except DataError as exc:
        answer = {"kind": "refused", "text": str(exc)}
    except BaseException:
        answer = {"kind": "crash", "text": traceback.format_exc()}
    sys.stdout.write(json.dumps(answer) + "\n")
    sys.stdout.flush()
"""


class Reader:
    """``read_measurement(path, "z")`` in a worker process, killed after TIME_LIMIT_S (HDF5
    runs in C: a hang there cannot be interrupted in-process)."""

    def __init__(self) -> None:
        self.process: subprocess.Popen | None = None

    def _start(self) -> subprocess.Popen:
        """A worker, once its imports are done (they are not part of a read's time)."""
        process = subprocess.Popen([sys.executable, "-c", WORKER], stdin=subprocess.PIPE,
                                   stdout=subprocess.PIPE, text=True,
                                   cwd=Path(__file__).resolve().parents[1])
        assert process.stdout is not None
        ready, _, _ = select.select([process.stdout], [], [], 10 * TIME_LIMIT_S)
        assert ready and process.stdout.readline() == "ready\n", "the worker did not start"
        return process

    def __call__(self, path: Path) -> dict[str, str]:
        if self.process is None or self.process.poll() is not None:
            self.process = self._start()
        assert self.process.stdin is not None and self.process.stdout is not None
        self.process.stdin.write(f"{path}\n")
        self.process.stdin.flush()
        ready, _, _ = select.select([self.process.stdout], [], [], TIME_LIMIT_S)
        if not ready:
            self.close()
            return {"kind": "hang", "text": f"no answer within {TIME_LIMIT_S} s"}
        line = self.process.stdout.readline()
        if not line:
            code = self.process.wait()
            self.close()
            return {"kind": "crash", "text": f"worker died, exit code {code}"}
        return json.loads(line)

    def close(self) -> None:
        if self.process is not None:
            self.process.kill()
            self.process.wait()
            for stream in (self.process.stdin, self.process.stdout):
                if stream is not None:
                    stream.close()
            self.process = None


@pytest.fixture(scope="session")
def reader() -> Iterator[Reader]:
    worker = Reader()
    yield worker
    worker.close()


@pytest.fixture(scope="session")
def hamsas_h5(tmp_path_factory) -> bytes:
    """The bytes of a real ``transmissibility.h5`` of 40 points (the run's figures, not
    looked at, saved empty: :func:`conftest.unsaved_figures`)."""
    out = tmp_path_factory.mktemp("h5")
    with unsaved_figures():
        result = CliRunner().invoke(app, ["transmissibility", "--ip-freq", "0.03", "--points",
                                          "40", "--out", str(out)])
    assert result.exit_code == 0, result.output
    return (out / "ip30mhz" / "transmissibility.h5").read_bytes()


def check_worker(answer: dict[str, str], path: Path) -> str:
    assert answer["kind"] in ("read", "refused"), f"{answer['kind']}: {answer['text']}"
    if answer["kind"] == "refused":
        text = answer["text"]
        assert len(text.splitlines()) == 1 and text.startswith(str(path)), text
    return answer["kind"]


@st.composite
def damaged_h5(draw, data: bytes) -> bytes:
    """The file with 1 to 8 bytes changed at random offsets, or cut at a random length."""
    if draw(st.booleans()):
        return data[:draw(st.integers(0, len(data) - 1))]
    out = bytearray(data)
    for _ in range(draw(st.integers(1, 8))):
        out[draw(st.integers(0, len(out) - 1))] ^= draw(st.integers(1, 255))
    return bytes(out)


@FUZZ
@given(data=st.data())
def test_damaged_hdf5_is_read_or_refused_in_one_line(hamsas_h5, reader, tmp_path_factory,
                                                      data):
    path = _path(tmp_path_factory.getbasetemp(), ".h5")
    path.write_bytes(data.draw(damaged_h5(hamsas_h5)))
    tally("hdf5", check_worker(reader(path), path))


@CLI
@given(data=st.data())
def test_damaged_hdf5_through_the_cli(hamsas_h5, reader, tmp_path_factory, data):
    path = _path(tmp_path_factory.getbasetemp(), ".h5")
    path.write_bytes(data.draw(damaged_h5(hamsas_h5)))
    check_worker(reader(path), path)  # first in the worker: it does not hang
    tally("hdf5 cli", run_fit(path, path.with_suffix(".out"), drawn=True))


def test_the_global_heap_loop_is_refused_not_spun(reader, tmp_path):
    """The hang of issue 12: a string's size in a global heap collection damaged, which
    HDF5 2.0 walks for ever (tests/data/hostile_data/README.md)."""
    for name in ("global_heap_loop.h5", "global_heap_size.h5"):
        path = HOSTILE / name
        answer = reader(path)
        assert answer["kind"] == "refused", answer
        assert re.match(rf"{re.escape(str(path))}: global heap collection at byte \d+: ",
                        answer["text"]), answer["text"]
    assert "global heap collection" in run_fit(HOSTILE / "global_heap_loop.h5", tmp_path / "o")


def test_the_undamaged_inputs_are_fitted(hamsas_h5, tmp_path):
    h5 = tmp_path / "t.h5"
    h5.write_bytes(hamsas_h5)
    assert outcome(h5) == outcome(DARM, **DARM_CHANNELS) == "read"
    assert run_fit(h5, tmp_path / "fit_h5") == "fitted"
    assert run_fit(DARM, tmp_path / "fit_xml", "--input-channel", DARM_CHANNELS["input_channel"],
                   "--output-channel", DARM_CHANNELS["output_channel"]) == "fitted"


@pytest.mark.parametrize("suffix", [".h5", ".xml", ".csv", ".txt"])
def test_a_fifo_or_a_device_is_refused_without_waiting(suffix, tmp_path):
    fifo = tmp_path / f"fifo{suffix}"
    os.mkfifo(fifo)  # opened for reading, it would wait for a writer for ever
    zero = tmp_path / f"zero{suffix}"
    zero.symlink_to("/dev/zero")  # endless
    for path in (fifo, zero):
        result = outcome(path)
        assert re.match(rf"refused: {re.escape(str(path))}: (is a .*, )?not a regular file",
                        result), result


def _crash(data, path, dof, input_dof=None):
    faulthandler.disable()  # pytest's, inherited by the fork: no dump of the child's end
    os.kill(os.getpid(), signal.SIGSEGV)


def _spin(data, path, dof, input_dof=None):
    """A read that never ends and answers no signal (C code holding the GIL runs no Python
    handler): every catchable signal blocked, asleep. Not a busy loop: the parent's deadline
    is wall time and its end a SIGKILL, and a busy loop burnt 1 s of CPU per hang."""
    signal.pthread_sigmask(signal.SIG_BLOCK, signal.valid_signals())
    while True:
        time.sleep(1.0)


def test_what_hdf5_does_in_c_ends_in_one_line(monkeypatch, tmp_path):
    """The HDF5 read runs in a forked process: a crash or an endless loop there (both seen
    with HDF5 2.0 on damaged files) is one line, within the time limit."""
    path = HOSTILE / "global_heap_size.h5"
    monkeypatch.setattr(measured_h5, "_h5_read", _crash)
    with time_limit(), pytest.raises(DataError, match=rf"{re.escape(str(path))}: the HDF5 "
                                     r"library crashed reading it \(SIGSEGV\)"):
        read_measurement(path, "z")
    monkeypatch.setattr(measured_h5, "_h5_read", _spin)
    monkeypatch.setattr(measured_h5, "H5_READ_TIMEOUT_S", 1.0)
    with time_limit(), pytest.raises(DataError, match=r"HDF5 did not finish reading it in 1 s"):
        read_measurement(path, "z")
    assert "HDF5 did not finish reading it in 1 s" in run_fit(path, tmp_path / "out")


def _write_h5(path: Path, attrs: dict, datasets: dict) -> Path:
    with h5py.File(path, "w") as f:
        f.attrs.update(attrs)
        for name, value in datasets.items():
            if isinstance(value, str):  # "group"
                f.create_group(name)
            else:
                f.create_dataset(name, data=value)
    return path


N = 40
GOOD_ATTRS = {"schema": "hamsas.transmissibility", "schema_version": 1}
DOFS = np.array(["x", "y", "z", "rx", "ry", "rz"], dtype=h5py.string_dtype())
GOOD_SETS = {"frequency_hz": np.geomspace(0.01, 100, N),
             "transmissibility": np.ones((N, 6, 6), dtype=complex),
             "output_dofs": DOFS, "input_dofs": DOFS}


def _variant(attrs=None, drop=(), **datasets):
    a = dict(GOOD_ATTRS, **(attrs or {}))
    a = {k: v for k, v in a.items() if v is not None}
    d = {k: v for k, v in dict(GOOD_SETS, **datasets).items() if k not in drop}
    return a, d


OTHER_SCHEMAS = {
    "no attributes": ({}, {"data": np.arange(3.0)}),
    "hamsas.noise": _variant({"schema": "hamsas.noise"}),
    "schema_version 2": _variant({"schema_version": 2}),
    "schema_version '1'": _variant({"schema_version": "1"}),
    "schema_version missing": _variant({"schema_version": None}),
    "schema an array": _variant({"schema": np.array([b"hamsas.transmissibility"] * 2)}),
    "no transmissibility": _variant(drop=("transmissibility",)),
    "no output_dofs": _variant(drop=("output_dofs",)),
    "transmissibility a group": _variant(transmissibility="group"),
    "transmissibility (N, 6)": _variant(transmissibility=np.ones((N, 6), dtype=complex)),
    "transmissibility real": _variant(transmissibility=np.ones((N, 6, 6))),
    "transmissibility of N + 1": _variant(transmissibility=np.ones((N + 1, 6, 6), complex)),
    "frequency_hz 2-D": _variant(frequency_hz=np.ones((N, 2))),
    "frequency_hz integers": _variant(frequency_hz=np.arange(1, N + 1)),
    "output_dofs numbers": _variant(output_dofs=np.arange(6)),
    "output_dofs unknown": _variant(output_dofs=np.array(["a", "b", "c", "d", "e", "f"],
                                                         dtype=h5py.string_dtype())),
}


@pytest.mark.parametrize("name", sorted(OTHER_SCHEMAS))
def test_hdf5_of_another_schema_is_refused_in_one_line(name, tmp_path):
    attrs, datasets = OTHER_SCHEMAS[name]
    path = _write_h5(tmp_path / "other.h5", attrs, datasets)
    result = outcome(path)
    assert result.startswith(f"refused: {path}: "), result
    if name != "output_dofs unknown":
        assert "not a hamsas transmissibility file (schema 'hamsas.transmissibility' version 1"\
            in result, result


def test_hdf5_schema_fixture_and_limits(tmp_path):
    path = HOSTILE / "other_schema.h5"
    assert "not a hamsas transmissibility file" in outcome(path)
    assert "not a hamsas transmissibility file" in run_fit(path, tmp_path / "out")
    # the least file that is one: the four datasets and two attributes
    minimal = _write_h5(tmp_path / "minimal.h5", *_variant())
    assert outcome(minimal) == "read"
    n = MAX_POINTS + 1
    big = _write_h5(tmp_path / "big.h5", *_variant(
        frequency_hz=np.geomspace(1e-3, 1e3, n), transmissibility=np.ones((n, 1, 1), complex),
        output_dofs=np.array(["z"], dtype=h5py.string_dtype()),
        input_dofs=np.array(["z"], dtype=h5py.string_dtype())))
    assert outcome(big) == (f"refused: {big}: frequency_hz: {n} points: expected at most "
                            f"{MAX_POINTS} points (the fit solves the model at every point for "
                            "each of its hundreds of evaluations); decimate or cut the band")
