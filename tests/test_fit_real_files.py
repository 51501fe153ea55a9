"""Every real measurement in ``tests/data/`` through ``hamsas fit`` (issue 18 item 0).

None of them is a HAM-SAS transmissibility (tests/data/README.md): a transfer function
gets a verdict (exit 0; the model cannot explain it, so ``unexplained_residual``), a file
that cannot be one (ASDs only) gets one line and exit 2 -- never a traceback. The LHO DARM
swept sine (5.6-1100 Hz) crashed: its anti-alias candidate proposed a corner of 14 kHz, past
what ``AntiAlias`` accepts (10 kHz). So every candidate's bounds and starts are checked
against what its element accepts, by building the element there.

Kept fast: one effect at most where the candidates are the point (the DARM swept sine), none
for its text export and the long FFT file (1281 bins).
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from hamsas_cli.cli.root import app
from hamsas_cli.config import load_config
from hamsas_cli.dofs import TABLE_DOFS
from hamsas_cli.fit.candidates import candidates
from hamsas_cli.fit.residuals import ResidualBand

DATA = Path(__file__).parent / "data"
DARM = ["--input-channel", "H1:LSC-DARM1_IN2", "--output-channel", "H1:LSC-DARM1_IN1"]
KAGRA = ["--input-channel", "K1:VIS-BS_TM_LOCK_L_EXC",
         "--output-channel", "K1:VIS-BS_BF_DAMP_GAS_IN1"]
REAL = {  # file -> (options, exit code)
    "dtt_fixtures_dttxml/2020-01-03_H1_DARM_OLGTF_LF_SS_5to1100Hz_15min.xml":
        (DARM + ["--max-effects", "1"], 0),
    "dtt_fixtures_dttxml/2020-01-03_H1_DARM_OLGTF_LF_SS_A_DARMIN2_B_DARMIN1_tf.txt":
        (["--max-effects", "0"], 0),
    "dtt_fixtures_dttxml/test_DTT_20_f_pts.xml": ([], 2),
    "dtt_fixtures_dttxml/test_DTT_20_f_pts.txt": ([], 2),
    "dtt_fixtures_dttxml/test_DTT_21_f_pts.xml": ([], 2),
    "dtt_fixtures_dttxml/test_DTT_21_f_pts.txt": ([], 2),
    "kagra_typeb_bs_2020-07/BS_TML_exc_20200730a_subset.xml": (KAGRA + ["--max-effects", "0"], 0),
    "llo_ground_sts_2023-12-11/seismic_injection_data_20231211.xml": ([], 2),
}
"""The real files (tests/data/README.md); ``hostile*/`` hold made-up ones."""


def test_every_real_file_is_run():
    found = {p.relative_to(DATA).as_posix() for p in DATA.glob("*/*")
             if not p.parent.name.startswith("hostile") and not p.name.startswith("LICENSE")}
    assert found == set(REAL), found ^ set(REAL)


@pytest.mark.parametrize("name", sorted(REAL))
def test_a_real_file_gets_a_verdict_or_one_line(tmp_path, no_figure_pixels, name):
    options, code = REAL[name]
    out = tmp_path / "fit"
    r = CliRunner().invoke(app, ["fit", str(DATA / name), "--dof", "z", "--out", str(out),
                                 *options])
    assert r.exit_code == code and (r.exception is None or code == 2), r.output
    if code == 2:
        assert r.output.count("\n") == 1 and r.output.startswith("hamsas: error: "), r.output
        assert not out.exists()
        return
    report = json.loads((out / "fit.json").read_text())
    # The model of the isolator explains none of these (a DARM loop, a KAGRA GAS LVDT).
    assert report["verdict"] == "unexplained_residual", report["reason"]
    assert r.stdout.startswith("verdict: unexplained residual"), r.stdout


BANDS = (ResidualBand(0.01, 0.03, 0.02, 1.0, 0.0, 9.0, ""),
         ResidualBand(400.0, 9000.0, 5000.0, 1.0, 0.0, 9.0, ""))


@pytest.mark.parametrize("f_max_hz", [1.0, 100.0, 1100.0, 9000.0, 5e4])
@pytest.mark.parametrize("dof", ["x", "y", "z", "rx", "ry", "rz"])
def test_every_candidate_proposes_only_what_its_element_accepts(dof, f_max_hz):
    """Each candidate built at each of its starts and at every corner of its bounds
    (each own knob at its lower, then at its upper bound) is a valid configuration element:
    no ValidationError, whatever the band (up to 50 kHz: no anti-alias corner is left to try
    there) and the residual's peaks; the sensor couplings from every DOF, and each with
    the plant coupling that shows it."""
    params = load_config()
    pool = [c for moved, others in (((), ()), (TABLE_DOFS, ()), ((dof,), TABLE_DOFS))
            for c in candidates(params, dof, BANDS, f_max_hz, 0.01, moved=moved,
                                  others=others)]
    for c in pool:
        lowest = {k.name: k.lower for k in c.knobs}
        highest = {k.name: k.upper for k in c.knobs}
        assert all(k.lower < k.upper for k in c.knobs), c.label
        for values in (*c.starts, lowest, highest):
            assert all(k.lower <= values[k.name] <= k.upper for k in c.knobs), (c.label, values)
            c.build(params, values)  # raises if the element refuses a value
