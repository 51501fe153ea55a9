"""Measured data in: every reader, every one-line error, round trips (hamsas_cli.io.measured)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from hamsas_cli.errors import DataError
from hamsas_cli.fit.measurement import Measurement
from hamsas_cli.io.measured import (
    format_csv,
    parse_csv,
    read_dtt_xml,
    read_measurement,
    write_csv,
)

DTT = Path(__file__).parent / "data" / "dtt_fixtures_dttxml"  # see tests/data/README.md

GOOD = """# a comment before the header
frequency_hz,real,imag,coherence
0.1,1.0,0.0,0.99
# a comment between rows

1.0,0.5,-0.5,0.5
10,0.01,0.001,0
"""


def test_csv_real_imag_with_comments_and_coherence():
    m = parse_csv(GOOD, "z", "m.csv")
    np.testing.assert_array_equal(m.frequency_hz, [0.1, 1.0, 10.0])
    np.testing.assert_array_equal(m.values, [1.0, 0.5 - 0.5j, 0.01 + 0.001j])
    np.testing.assert_array_equal(m.coherence, [0.99, 0.5, 0.0])
    assert m.dof == "z" and m.locations == ("line 3", "line 6", "line 7")


def test_csv_magnitude_phase_in_any_column_order():
    text = "phase_deg,frequency_hz,magnitude_db\n-90,1,-20\n180,2,0\n"
    m = parse_csv(text, "x")
    # -20 dB = 0.1; -90 deg = -i (a lag is a negative phase).
    np.testing.assert_allclose(m.values, [-0.1j, -1.0], atol=1e-15)
    assert m.coherence is None


@pytest.mark.parametrize("text, message", [
    ("frequency_hz,real\n1,2\n", r"m\.csv: line 1: header frequency_hz,real: expected columns real,imag or magnitude_db,phase_deg"),
    ("real,imag\n1,2\n", r"m\.csv: line 1: header real,imag: expected a 'frequency_hz' column"),
    ("frequency_hz,real,imag,coherance\n1,1,1,1\n", r"m\.csv: line 1: column 'coherance': unknown column; did you mean 'coherence'\?"),
    ("frequency_hz,real,imag,magnitude_db,phase_deg\n1,1,1,1,1\n", r"expected either real,imag or magnitude_db,phase_deg, not both"),
    ("frequency_hz,real,imag,real\n1,1,1,1\n", r"column 'real': repeated"),
    ("frequency_hz,real,imag\n1,1,abc\n", r"m\.csv: line 2: imag: 'abc': expected a number"),
    ("frequency_hz,real,imag\n1,1,nan\n", r"m\.csv: line 2: imag: 'nan': expected a finite number"),
    ("frequency_hz,real,imag\n1,inf,0\n", r"m\.csv: line 2: real: 'inf': expected a finite number"),
    ("frequency_hz,real,imag\n1,1\n", r"m\.csv: line 2: 2 cells: expected 3 \(frequency_hz,real,imag\)"),
    ("frequency_hz,real,imag\n0,1,0\n", r"m\.csv: line 2: frequency_hz: 0: expected > 0"),
    ("frequency_hz,real,imag\n-1,1,0\n", r"m\.csv: line 2: frequency_hz: -1: expected > 0"),
    ("frequency_hz,real,imag\n1,1,0\n# c\n1,1,0\n", r"m\.csv: line 4: frequency_hz: 1: duplicate frequency \(also at line 2\)"),
    ("frequency_hz,real,imag\n2,1,0\n1,1,0\n", r"m\.csv: line 3: frequency_hz: 1: expected frequencies increasing \(previous 2\)"),
    ("frequency_hz,real,imag\n1,0,0\n", r"m\.csv: line 2: transmissibility: 0: expected a non-zero value"),
    ("frequency_hz,real,imag,coherence\n1,1,0,1.5\n", r"m\.csv: line 2: coherence: 1\.5: expected a number in \[0, 1\]"),
    ("frequency_hz,real,imag,coherence\n1,1,0,-0.1\n", r"m\.csv: line 2: coherence: -0\.1: expected a number in \[0, 1\]"),
    ("# only comments\n", r"m\.csv: no header line"),
    ("frequency_hz,real,imag\n", r"m\.csv: no data rows after the header"),
])
def test_csv_errors_are_one_line(text, message):
    with pytest.raises(DataError, match=message) as info:
        parse_csv(text, "z", "m.csv")
    assert "\n" not in str(info.value)


def test_unknown_dof_and_file_type(tmp_path):
    with pytest.raises(DataError, match=r"m\.csv: dof: 'q': expected one of x, y, z, rx, ry, rz"):
        parse_csv(GOOD, "q", "m.csv")
    with pytest.raises(DataError, match=r"file type '\.dat': expected \.csv, \.h5"):
        read_measurement(tmp_path / "a.dat", "z")
    with pytest.raises(DataError, match=r"a\.csv: file not found"):
        read_measurement(tmp_path / "a.csv", "z")


def test_csv_round_trip_is_exact(tmp_path):
    rng = np.random.default_rng(0)
    f = np.geomspace(0.01, 100, 50)
    values = rng.normal(size=50) + 1j * rng.normal(size=50)
    m = Measurement(f, values, rng.uniform(size=50), "rx", "mem")
    path = tmp_path / "sub" / "m.csv"
    write_csv(path, m, ["made by a test"])
    back = read_measurement(path, "rx")
    np.testing.assert_array_equal(back.frequency_hz, f)
    np.testing.assert_array_equal(back.values, values)
    np.testing.assert_array_equal(back.coherence, m.coherence)
    assert format_csv(m).startswith("frequency_hz,real,imag,coherence\n")
    assert not list(tmp_path.rglob("*.tmp"))


def test_hamsas_h5_is_read_as_a_measurement(tmp_path):
    from typer.testing import CliRunner

    from hamsas_cli.cli.app import app
    from hamsas_cli.config.parameters import load_config
    from hamsas_cli.model.assembly import assemble
    from hamsas_cli.solve.transmissibility import log_grid, transmissibility

    result = CliRunner().invoke(app, ["transmissibility", "--ip-freq", "0.03", "--out",
                                      str(tmp_path), "--points", "40"])
    assert result.exit_code == 0, result.output
    m = read_measurement(tmp_path / "ip30mhz" / "transmissibility.h5", "x")
    f = log_grid(1e-3, 1e3, 40)
    expected = transmissibility(assemble(load_config(), 0.03), f).element("x")
    np.testing.assert_array_equal(m.values, expected)
    assert m.coherence is None
    with pytest.raises(DataError, match="cannot open as HDF5"):
        (tmp_path / "bad.h5").write_text("not hdf5")
        read_measurement(tmp_path / "bad.h5", "x")


def test_dtt_swept_sine_matches_dtt_text_export():
    xml = DTT / "2020-01-03_H1_DARM_OLGTF_LF_SS_5to1100Hz_15min.xml"
    m = read_dtt_xml(xml, "z", "H1:LSC-DARM1_IN2", "H1:LSC-DARM1_IN1")
    text = np.loadtxt(DTT / "2020-01-03_H1_DARM_OLGTF_LF_SS_A_DARMIN2_B_DARMIN1_tf.txt")
    # The text export lists 45 of the 46 points; compare on the common frequencies.
    # Both are DTT's float32 numbers printed to 8 digits: 1e-6 relative is their precision.
    common = np.isin(np.round(m.frequency_hz, 3), np.round(text[:, 0], 3))
    assert common.sum() == len(text)
    np.testing.assert_allclose(m.frequency_hz[common], text[:, 0], rtol=1e-6, atol=0)
    np.testing.assert_allclose(m.values[common], text[:, 1] + 1j * text[:, 2], rtol=1e-6, atol=0)
    assert m.coherence is not None and np.all((m.coherence >= 0) & (m.coherence <= 1))
    assert m.averages == 5


def test_dtt_errors():
    xml = DTT / "2020-01-03_H1_DARM_OLGTF_LF_SS_5to1100Hz_15min.xml"
    with pytest.raises(DataError, match=r"transfer functions: expected one; choose with --input-channel/--output-channel among .*H1:LSC-DARM1_IN1/H1:LSC-DARM1_IN2"):
        read_dtt_xml(xml, "z")
    with pytest.raises(DataError, match=r"channels NOPE/None: not in the file"):
        read_dtt_xml(xml, "z", output_channel="NOPE")
    with pytest.raises(DataError, match=r"no transfer-function result"):
        read_dtt_xml(DTT / "test_DTT_20_f_pts.xml", "z")


def test_dtt_garbage_is_a_data_error(tmp_path):
    bad = tmp_path / "bad.xml"
    bad.write_text("<not dtt>")
    with pytest.raises(DataError, match=r"bad\.xml: cannot parse as DTT \(diaggui\) XML"):
        read_measurement(bad, "z")
