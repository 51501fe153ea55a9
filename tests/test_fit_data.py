"""Measured data in: every reader, every one-line error, round trips (hamsas_cli.io.measured, io.dtt,
io.measured_h5)."""

from __future__ import annotations

import base64
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from hamsas_cli.cli.root import app
from hamsas_cli.errors import DataError
from hamsas_cli.fit.measurement import Measurement
from hamsas_cli.io.dtt import dtt_channel_listing, parse_dtt_text, read_dtt_xml
from hamsas_cli.io.measured import format_csv, parse_csv, read_measurement, write_csv

DATA = Path(__file__).parent / "data"  # see tests/data/README.md
DTT = DATA / "dtt_fixtures_dttxml"
DARM_XML = DTT / "2020-01-03_H1_DARM_OLGTF_LF_SS_5to1100Hz_15min.xml"
DARM_TXT = DTT / "2020-01-03_H1_DARM_OLGTF_LF_SS_A_DARMIN2_B_DARMIN1_tf.txt"
# KAGRA Type-B BS FFT measurement with an excitation (a subset of the file's results).
KAGRA = DATA / "kagra_typeb_bs_2020-07" / "BS_TML_exc_20200730a_subset.xml"
LLO = DATA / "llo_ground_sts_2023-12-11" / "seismic_injection_data_20231211.xml"  # ASDs only
EXC = "K1:VIS-BS_TM_LOCK_L_EXC"  # the excitation: channel A, the input
GAS = "K1:VIS-BS_BF_DAMP_GAS_IN1"  # a GAS-filter LVDT: channel B, the output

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
    with pytest.raises(DataError, match=r"test_DTT_20_f_pts\.xml: ASDs only "
                       r"\(H1:PEM-EX_SEIS_VEA_FLOOR_Z_DQ\): an ASD is not a transfer function"):
        read_dtt_xml(DTT / "test_DTT_20_f_pts.xml", "z")


def test_dtt_garbage_is_a_data_error(tmp_path):
    bad = tmp_path / "bad.xml"
    bad.write_text("<not dtt>")
    with pytest.raises(DataError, match=r"bad\.xml: cannot parse as DTT \(diaggui\) XML"):
        read_measurement(bad, "z")


# --------------------------------------------------------------------------- real DTT files
def _channels_b(params: dict[str, str]) -> list[str]:
    """The B channels of a result, row by row: ``ChannelB[k]`` sorted by k (DTT numbers them
    by the channel's place in the measurement, skipping A's own)."""
    keys = [k for k in params if k.startswith("ChannelB[")]
    return [params[k] for k in sorted(keys, key=lambda k: int(k[9:-1]))]


def _raw_spectra(path: Path) -> dict[tuple[int, str], tuple[list[str], np.ndarray]]:
    """(Subtype, ChannelA) -> (ChannelB list, M x N array) of every Spectrum result, decoded
    here from the XML without dttxml. Subtype 1 ASD (float32), 2 CSD (complex64), 3 coherence
    (float32)."""
    out = {}
    for node in ET.parse(path).getroot():
        if not node.get("Name", "").startswith("Result[") or node.get("Type") != "Spectrum":
            continue
        params = {p.get("Name"): p.text for p in node.findall("Param")}
        subtype, n = int(params["Subtype"]), int(params["N"])
        b = _channels_b(params)
        stream = base64.b64decode(node.find("Array/Stream").text)
        data = np.frombuffer(stream, dtype="<c8" if subtype == 2 else "<f4").reshape(-1, n)
        out[subtype, params["ChannelA"]] = (b, data)
    return out


def test_channel_listing_of_the_real_files():
    kagra = dtt_channel_listing(KAGRA).splitlines()
    # 12 CSD pairs with the excitation (coherence kept), 11 more of the LVDT row, 13 ASDs.
    assert len(kagra) == 12 + 11 + 13
    assert (f"CSD  {GAS}/{EXC}, {EXC}/{GAS}  coherence, 5 averages") in kagra
    assert f"ASD  {EXC}  5 averages" in kagra
    assert sum(line.startswith("ASD  ") for line in kagra) == 13
    assert dtt_channel_listing(LLO).splitlines() == [
        f"ASD  L1:ISI-GND_STS_{ch}_DQ  5 averages" for ch in ("ITMY_X", "ITMY_Y", "ITMX_Z")]
    darm = dtt_channel_listing(DARM_XML).splitlines()
    assert "TF   H1:LSC-DARM1_IN1/H1:LSC-DARM1_IN2  coherence, 5 averages" in darm
    assert len(darm) == 6  # 3 A channels x 2 other B channels; no reference trace
    result = CliRunner().invoke(app, ["fit", "--list-channels", str(LLO)])
    assert result.exit_code == 0 and result.output.splitlines()[0].startswith("ASD  L1:")


def test_kagra_fft_transfer_function_is_csd_over_asd_squared():
    """DTT's CSD row B of the result with channel A is S_AB = <A conj(B)> (dttxml:
    ``csd(chn1, chn2)``, chn2 conjugated), so B/A = conj(S_AB) / ASD_A^2 = S_BA / ASD_A^2."""
    raw = _raw_spectra(KAGRA)
    b_of_exc, csd_exc = raw[2, EXC]
    b_of_gas, csd_gas = raw[2, GAS]
    s_ab = csd_exc[b_of_exc.index(GAS)].astype(complex)
    np.testing.assert_array_equal(csd_gas[b_of_gas.index(EXC)], np.conj(s_ab))  # Hermitian
    asd_a, asd_b = raw[1, EXC][1][0].astype(float), raw[1, GAS][1][0].astype(float)
    b_of_coh, coh = raw[3, EXC]
    stored_coh = coh[b_of_coh.index(GAS)].astype(float)

    m = read_dtt_xml(KAGRA, "z", input_channel=EXC, output_channel=GAS)
    # 1281 bins of 0.0078125 Hz from 0 Hz; the DC bin is dropped.
    np.testing.assert_array_equal(m.frequency_hz, 0.0078125 * np.arange(1, 1281))
    np.testing.assert_allclose(m.values, (np.conj(s_ab) / asd_a**2)[1:], rtol=1e-6, atol=0)
    np.testing.assert_array_equal(m.coherence, stored_coh[1:])
    # DTT's coherence is |S_AB|^2 / (PSD_A PSD_B), to float32 precision.
    np.testing.assert_allclose(m.coherence, (abs(s_ab) ** 2 / (asd_a**2 * asd_b**2))[1:],
                               rtol=1e-4, atol=1e-6)
    assert m.averages == 5  # <Param Name="Averages">5</Param>
    assert m.source.endswith(f"[{GAS}/{EXC}]")
    back = read_dtt_xml(KAGRA, "z", input_channel=GAS, output_channel=EXC)  # the inverse A/B
    np.testing.assert_allclose(back.values, (s_ab / asd_b**2)[1:], rtol=1e-6, atol=0)


def test_dtt_text_export_equals_the_xml_transfer_function():
    text = read_measurement(DARM_TXT, "z")
    assert text.frequency_hz[0] == 5.619 and text.values[0] == -65.262222 + 81.648521j
    assert text.coherence is None and len(text) == 45
    xml = read_dtt_xml(DARM_XML, "z", "H1:LSC-DARM1_IN2", "H1:LSC-DARM1_IN1")
    common = np.isin(np.round(xml.frequency_hz, 3), np.round(text.frequency_hz, 3))
    np.testing.assert_allclose(text.frequency_hz, xml.frequency_hz[common], rtol=1e-6, atol=0)
    np.testing.assert_allclose(text.values, xml.values[common], rtol=1e-6, atol=0)
    # A .txt that starts with a header is still hamsas CSV.
    assert parse_csv("frequency_hz,real,imag\n1,1,0\n", "z").values[0] == 1
    # A leading 0 Hz row (an FFT export's DC bin) is dropped.
    assert len(parse_dtt_text("0 1 0\n1 2 0\n", "z")) == 1


@pytest.mark.parametrize("text, message", [
    ("1 2\n2 3\n", r"t\.txt: line 1: 2 columns: a DTT spectrum \(f, ASD\) export is not a "
                   r"transfer function; expected 3 columns f \[Hz\], Re, Im"),
    ("1 2 3 4 5\n", r"t\.txt: line 1: 5 columns: expected 3, f \[Hz\], Re, Im"),
    ("1 2 3\n2 3\n", r"t\.txt: line 2: 2 columns: expected 3"),
    ("1 2 3\n2 x 3\n", r"t\.txt: line 2: '2 x 3': expected numbers f \[Hz\], Re, Im"),
    ("1 2 3\n2 nan 3\n", r"t\.txt: line 2: Re: nan: expected a finite number"),
    ("2 1 0\n1 1 0\n", r"t\.txt: line 2: frequency_hz: 1: expected frequencies increasing"),
])
def test_dtt_text_errors_are_one_line(text, message):
    with pytest.raises(DataError, match=message) as info:
        parse_dtt_text(text, "z", "t.txt")
    assert "\n" not in str(info.value)


def test_asd_only_files_and_pairs_are_refused_in_one_line():
    with pytest.raises(DataError, match=r"seismic_injection_data_20231211\.xml: ASDs only "
                       r"\(L1:ISI-GND_STS_ITMY_X_DQ, .*\): an ASD is not a transfer function"):
        read_measurement(LLO, "z")
    with pytest.raises(DataError, match=r"test_DTT_20_f_pts\.txt: line 1: 2 columns: a DTT "
                       r"spectrum \(f, ASD\) export is not a transfer function"):
        read_measurement(DTT / "test_DTT_20_f_pts.txt", "z")
    f0, f1 = "K1:VIS-BS_F0_DAMP_GAS_IN1", "K1:VIS-BS_F1_DAMP_GAS_IN1"
    with pytest.raises(DataError, match=rf"channels {f1}/{f0}: only their ASDs are in the "
                       r"file \(no CSD or transfer function between them\)") as info:
        read_dtt_xml(KAGRA, "z", input_channel=f0, output_channel=f1)
    assert "\n" not in str(info.value) and "--list-channels" in str(info.value)
    for path in (LLO, DTT / "test_DTT_20_f_pts.txt"):
        result = CliRunner().invoke(app, ["fit", str(path)])
        assert result.exit_code == 2, result.output
        assert len(result.stderr.strip().splitlines()) == 1
        assert "not a transfer function" in result.stderr


def test_dtt_coherence_outside_0_1_is_refused_with_the_channel_and_value(tmp_path):
    tree = ET.parse(KAGRA)
    for node in tree.getroot():
        params = {p.get("Name"): p.text for p in node.findall("Param")}
        if params.get("Subtype") == "3" and params.get("ChannelA") == EXC:
            stream = node.find("Array/Stream")
            coh = np.frombuffer(base64.b64decode(stream.text), dtype="<f4").copy()
            row = _channels_b(params).index(GAS)
            coh[row * int(params["N"]) + 1] = 7.0  # the 0.0078125 Hz bin of GAS/EXC
            stream.text = base64.b64encode(coh.tobytes()).decode()
    bad = tmp_path / "bad_coherence.xml"
    tree.write(bad)
    with pytest.raises(DataError, match=rf"bad_coherence\.xml \[{GAS}/{EXC}\]: 0\.0078125 Hz: "
                       r"coherence: 7: expected a number in \[0, 1\]"):
        read_dtt_xml(bad, "z", input_channel=EXC, output_channel=GAS)
    assert len(read_dtt_xml(KAGRA, "z", input_channel=EXC, output_channel=GAS)) == 1280
