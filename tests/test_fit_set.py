"""Measurement sets (hamsas_cli.io.measurement_set), the DOF a file states, and the
``hamsas fit`` command around them: one-line refusals, the manifest, the fitted config's name."""

from __future__ import annotations

import json
from pathlib import Path
from types import SimpleNamespace

import h5py
import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from hamsas_cli.cli.app import app, single_ip_frequency
from hamsas_cli.config.parameters import load_config, to_yaml, validate
from hamsas_cli.errors import DataError
from hamsas_cli.fit.candidates import candidates
from hamsas_cli.fit.effects import Effect
from hamsas_cli.fit.measurement import Measurement
from hamsas_cli.fit.problem import Part, Problem
from hamsas_cli.fit.sensor import measured_response, producible_pairs
from hamsas_cli.fit.set_verdict import entry_verdict
from hamsas_cli.io.dtt import parse_dtt_text
from hamsas_cli.io.fit import effects_added, read_fit_h5
from hamsas_cli.io.measured import parse_csv, read_measurement, write_csv
from hamsas_cli.io.measurement_set import is_set_file, read_measurement_set

runner = CliRunner()
CONFIG = "configs/baseline.yaml"
DATA = Path(__file__).parent / "data"
KAGRA = DATA / "kagra_typeb_bs_2020-07" / "BS_TML_exc_20200730a_subset.xml"
EXC = "K1:VIS-BS_TM_LOCK_L_EXC"
GAS = "K1:VIS-BS_BF_DAMP_GAS_IN1"
DARM_TXT = (DATA / "dtt_fixtures_dttxml"
            / "2020-01-03_H1_DARM_OLGTF_LF_SS_A_DARMIN2_B_DARMIN1_tf.txt")
CSV = "frequency_hz,real,imag\n" + "".join(f"{f},1,0\n" for f in range(1, 13))


def synth(tmp_path: Path, dof: str, name: str, points: int = 60) -> Path:
    path = tmp_path / name
    r = runner.invoke(app, ["synth", CONFIG, "--dof", dof, "--seed", "4", "--points",
                            str(points), "-o", str(path)])
    assert r.exit_code == 0, r.output
    return path


def write_set(tmp_path: Path, text: str, name: str = "set.yaml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


# ------------------------------------------------------------------ the DOF a file states
def test_a_file_states_its_dof_and_a_contradiction_is_refused():
    assert parse_csv("# dof: rx\n" + CSV, None).dof == "rx"
    assert parse_csv("# hamsas synth: y transmissibility, seed 0\n" + CSV, None).dof == "y"
    assert parse_csv("# dof: rx\n" + CSV, "rx").dof == "rx"
    assert parse_csv("# rz transmissibility, swept sine\n" + CSV, None).dof == "rz"
    with pytest.raises(DataError, match="no DOF"):  # a DOF name starts the phrase, or none
        parse_csv("# the measured transmissibility\n" + CSV, None, "m.csv")
    assert parse_dtt_text("# dof: ry\n1 1 0\n2 1 0\n", None).dof == "ry"
    with pytest.raises(DataError, match=r"m\.csv: line 1: the file says dof rx, dof z was "
                       r"given: expected the DOF the file measured") as info:
        parse_csv("# dof: rx\n" + CSV, "z", "m.csv")
    assert "\n" not in str(info.value)
    with pytest.raises(DataError, match=r"m\.csv: line 2: dof 'q' stated: expected one of"):
        parse_csv("# a comment\n# dof: q\n" + CSV, None, "m.csv")


def test_without_a_dof_from_the_file_or_given_one_is_required(tmp_path):
    with pytest.raises(DataError, match=r"m\.csv: no DOF: the file does not say which DOF"):
        parse_csv(CSV, None, "m.csv")
    with pytest.raises(DataError, match=r"no DOF"):  # HDF5 and DTT XML state none
        read_measurement(KAGRA, None, input_channel=EXC, output_channel=GAS)
    (tmp_path / "m.csv").write_text(CSV)
    r = runner.invoke(app, ["fit", CONFIG, str(tmp_path / "m.csv"), "--out",
                            str(tmp_path / "o")])
    assert r.exit_code == 2 and "expected --dof" in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and not (tmp_path / "o").exists()


def test_a_synth_file_fitted_with_the_other_dof_is_refused(tmp_path):
    data = synth(tmp_path, "x", "x.csv", points=20)
    r = runner.invoke(app, ["fit", CONFIG, str(data), "--dof", "z", "--out",
                            str(tmp_path / "o")])
    assert r.exit_code == 2, r.output
    assert "x.csv: line 1: the file says dof x, dof z was given" in r.stderr
    assert not (tmp_path / "o").exists()


# ------------------------------------------------------------------ the set file
def test_a_set_reads_every_reader_s_files_relative_to_itself(tmp_path, no_figure_pixels):
    sub = tmp_path / "data"
    sub.mkdir()
    (sub / "x.csv").write_text("# dof: x\n" + CSV)
    (sub / "ry.csv").write_text(CSV)
    r = runner.invoke(app, ["transmissibility", "--ip-freq", "0.03", "--out", str(sub / "t"),
                            "--points", "20"])
    assert r.exit_code == 0, r.output
    path = write_set(sub, f"""measurements:
  - file: x.csv
  - {{file: ry.csv, dof: ry, input: z, averages: 20}}
  - {{file: {KAGRA}, dof: z, input_channel: {EXC}, output_channel: {GAS}}}
  - {{file: {DARM_TXT}, dof: rx}}
  - {{file: t/ip30mhz/transmissibility.h5, dof: rz}}
""")
    assert is_set_file(path) and not is_set_file(Path(CONFIG))
    s = read_measurement_set(path)
    assert s.name == "set" and s.source == str(path) and len(s) == 5
    x, ry, xml, txt, h5 = s.entries
    assert (x.dof, x.input_dof, x.channel, x.averages) == ("x", "x", "table.x", None)
    assert x.path == str(sub / "x.csv") and x.measurement.dof == "x" and x.file == "x.csv"
    assert (ry.dof, ry.input_dof, ry.averages, ry.label) == ("ry", "z", 20, "ry<-z")
    assert (xml.dof, xml.channel, xml.measurement.averages) == ("z", GAS, 5)
    assert (txt.dof, txt.measurement.coherence) == ("rx", None)
    assert (h5.dof, len(h5.measurement), h5.file) == ("rz", 20, "t/ip30mhz/transmissibility.h5")
    assert s.points == 12 + 12 + len(xml.measurement) + len(txt.measurement) + 20


@pytest.mark.parametrize("body, message", [
    ("measurements: []\n", r"set\.yaml: measurements: an empty list: expected at least one"),
    ("measurements:\n" + "  - {file: a.csv, dof: z}\n" * 201,
     r"set\.yaml: measurements: 201 entries: expected at most 200"),
    ("measurements: {file: a.csv}\n", r"measurements: \{'file': 'a.csv'\}: expected a list"),
    ("measurement: []\n", r"set\.yaml: measurement: unknown key; did you mean 'measurements'"),
    ("measurements:\n  - {file: a.csv, dof: z}\n  - {file: nope.csv, dof: z}\n",
     r"measurements\[1\] \(nope\.csv\): file: .*nope\.csv: not found: expected the measured"),
    ("measurements:\n  - {file: a.csv, dof: z, output_chanel: B}\n",
     r"measurements\[0\] \(a\.csv\): output_chanel: unknown key; did you mean 'output_channel'\?"),
    ("measurements:\n  - {file: a.csv, dof: q}\n",
     r"measurements\[0\] \(a\.csv\): dof: 'q': expected one of x, y, z, rx, ry, rz"),
    ("measurements:\n  - {file: a.csv, dof: z, input: Z}\n",
     r"measurements\[0\] \(a\.csv\): input: 'Z': expected one of x, y"),
    ("measurements:\n  - {file: a.csv, dof: z, averages: ten}\n",
     r"measurements\[0\] \(a\.csv\): averages: 'ten': expected an integer >= 1"),
    ("measurements:\n  - {file: a.csv, dof: z, averages: true}\n",
     r"measurements\[0\] \(a\.csv\): averages: True: expected an integer >= 1"),
    ("measurements:\n  - {file: 3, dof: z}\n", r"measurements\[0\]: file: 3: expected a "
     "non-empty string"),
    ("measurements:\n  - {dof: z}\n", r"measurements\[0\]: file: missing"),
    ("measurements:\n  - a.csv\n", r"measurements\[0\]: 'a.csv': expected a mapping"),
    ("measurements:\n  - {file: a.csv}\n", r"measurements\[0\] \(a\.csv\): .*a\.csv: no DOF"),
    ("measurements:\n  - {file: bad.csv, dof: z}\n",
     r"measurements\[0\] \(bad\.csv\): .*bad\.csv: line 3: imag: 'oops': expected a number"),
    ("measurements:\n  - {file: a.csv, dof: z, output_channel: H1:ISI-TABLE_Z}\n",
     r"measurements\[0\] \(a\.csv\): .*a\.csv: output_channel given: channels choose a "
     r"transfer function inside a DTT XML file; a \.csv file holds one"),
    ("measurements:\n  - {file: a.csv, dof: z, sensor: z s2}\n",
     r"measurements\[0\] \(a\.csv\): sensor: 'z s2': expected the name of the table sensor that read it "
     r"\(letters, digits, _-:\., at most 128\)"),
    ("measurements:\n  - {file: a.csv, dof: z, sensor: 3}\n",
     r"measurements\[0\] \(a\.csv\): sensor: 3: expected the name of the table sensor"),
    ("measurements:\n  - {file: a.csv, dof: z, sensor: x}\n",
     r"measurements\[0\] \(a\.csv\): sensor: 'x': a DOF's name: expected the sensor's own"),
    ("measurements:\n  - {file: a.csv, dof: z, sensor: s1}\n"
     "  - {file: a.csv, dof: rx, sensor: s1}\n",
     r"measurements\[1\] \(a\.csv\): sensor: 's1': reads z in measurements\[0\] and rx "
     r"here: expected one DOF per sensor"),
    ("measurements:\n  - {file: a.csv, dof: z}\n  - {file: ./a.csv, dof: z}\n",
     r"measurements\[1\] \(\./a\.csv\): the same data, dof z and input z as "
     r"measurements\[0\]: expected each measurement once"),
])
def test_a_bad_set_is_one_line_naming_the_entry_and_the_key(tmp_path, body, message):
    (tmp_path / "a.csv").write_text(CSV)
    (tmp_path / "bad.csv").write_text("frequency_hz,real,imag\n1,1,0\n2,1,oops\n")
    path = write_set(tmp_path, body)
    with pytest.raises(DataError, match=message) as info:
        read_measurement_set(path)
    assert "\n" not in str(info.value)


def test_the_pairs_the_model_can_produce():
    params = load_config(CONFIG)
    pairs = producible_pairs(params, params.ip_variants[0].frequency_hz)
    assert {("x", "x"), ("rz", "rz")} <= pairs
    assert ("x", "ry") in pairs  # the x sensor reads the table's pitch (g / w^2)
    assert ("ry", "z") in pairs  # a filter-stiffness asymmetry pitches the table
    assert ("z", "x") in pairs  # a z sensor whose axis leans towards x reads x
    # No lever arm or turned axis makes a z sensor read yaw about its own axis, nor a yaw
    # sensor (a pair of horizontal ones) read z; and no plant coupling the fit adds does.
    assert ("z", "rz") not in pairs and ("rz", "z") not in pairs


def fit(tmp_path: Path, *args: str):
    return runner.invoke(app, ["fit", CONFIG, *args, "--max-effects", "0"])


def test_a_pair_the_model_cannot_produce_is_refused_in_one_line(tmp_path):
    (tmp_path / "a.csv").write_text(CSV)
    path = write_set(tmp_path, "measurements:\n  - {file: a.csv, dof: z, input: rz}\n")
    r = fit(tmp_path, str(path), "--out", str(tmp_path / "o"))
    assert r.exit_code == 2, r.output
    assert ("measurements[0] (a.csv): input: rz: the model gives no z reading of ground rz, "
            "nor does a coupling the fit can add; expected input one of x, y, z, rx, ry"
            ) in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and not (tmp_path / "o").exists()
    r = fit(tmp_path, str(path), "--dof", "z")
    assert r.exit_code == 2 and "--dof: a measurement set gives each entry's own" in r.stderr


def test_a_set_of_several_is_fitted_jointly_into_one_model(tmp_path, no_figure_pixels):
    for dof, seed in (("z", 1), ("rx", 2), ("x", 3)):  # one isolator: the declared knobs
        r = runner.invoke(app, ["synth", CONFIG, "--dof", dof, "--seed", str(seed),
                                "--perturb", "0", "--points", "60", "-o",
                                str(tmp_path / f"{dof}.csv")])
        assert r.exit_code == 0, r.output
    path = write_set(tmp_path, "measurements:\n  - file: z.csv\n  - file: rx.csv\n"
                     "  - file: x.csv\n", "lho.yaml")
    r = fit(tmp_path, str(path), "--out", str(tmp_path / "j"))
    assert r.exit_code == 0, r.output
    assert r.stdout.startswith("verdict: no missing effect (joint fit of 3 measurements)")
    assert "knob gas.vertical.frequency_hz: " in r.stdout
    report = json.loads((tmp_path / "j" / "fit.json").read_text())
    assert (report["kind"], report["verdict"]) == ("joint", "no_missing_effect")
    assert [(m["file"], m["dof"], m["input"], m["points"]) for m in report["measurements"]] \
        == [("z.csv", "z", "z", 60), ("rx.csv", "rx", "rx", 60), ("x.csv", "x", "x", 60)]
    assert all(m["consistent_with_noise"] for m in report["measurements"])
    assert "gas.vertical.frequency_hz" in report["parameters"]  # shared by z and rx: once
    assert report["disagreements"] == [] and "disagreement:" not in r.stdout
    manifest = json.loads((tmp_path / "j" / "manifest.json").read_text())
    assert sorted(i["role"] for i in manifest["inputs"]) == ["measured"] * 3 + ["set"]
    assert load_config(tmp_path / "j" / "fitted.yaml").name == "baseline-fit-lho"
    r = runner.invoke(app, ["modes", str(tmp_path / "j" / "fitted.yaml")])
    assert r.exit_code == 0, r.output


def test_two_files_of_different_truths_leave_the_joint_model_off_their_noise(
        tmp_path, no_figure_pixels):
    for dof, seed in (("z", 1), ("rx", 2)):  # knobs drawn 10 % off, apart for each file
        r = runner.invoke(app, ["synth", CONFIG, "--dof", dof, "--seed", str(seed),
                                "--points", "60", "-o", str(tmp_path / f"{dof}.csv")])
        assert r.exit_code == 0, r.output
    path = write_set(tmp_path, "measurements:\n  - file: z.csv\n  - file: rx.csv\n")
    # No effect allowed: the disagreement alone keeps the verdict off "no missing effect".
    r = fit(tmp_path, str(path), "--out", str(tmp_path / "j"))  # (fit(): --max-effects 0)
    assert r.exit_code == 0, r.output
    assert r.stdout.startswith("verdict: unexplained residual (joint fit of 2")
    # The GAS vertical frequency, drawn apart for z and rx, is put apart by their single fits.
    assert "disagreement: gas.vertical.frequency_hz: z.csv " in r.stdout
    assert "single fits of the files disagree on gas.vertical.frequency_hz" in r.stdout
    report = json.loads((tmp_path / "j" / "fit.json").read_text())
    apart = {d["knob"]: d for d in report["disagreements"]}
    assert [v["file"] for v in apart["gas.vertical.frequency_hz"]["values"]] == ["z.csv",
                                                                                 "rx.csv"]
    assert apart["gas.vertical.frequency_hz"]["separation_sigma"] > 3


def test_an_off_diagonal_measurement_is_fitted_as_its_pair(tmp_path, no_figure_pixels):
    params = load_config(CONFIG)
    f = np.geomspace(0.05, 20, 60)
    rng = np.random.default_rng(5)
    h = measured_response(params, params.ip_variants[0].frequency_hz, f, "x", "ry")
    h = h * np.exp(0.02 * (rng.normal(size=60) + 1j * rng.normal(size=60)))
    write_csv(tmp_path / "x_from_ry.csv", Measurement(f, h, np.full(60, 0.95), "x", "m"))
    path = write_set(tmp_path, "measurements:\n  - {file: x_from_ry.csv, dof: x, input: ry}\n")
    r = fit(tmp_path, str(path), "--out", str(tmp_path / "o"))
    assert r.exit_code == 0, r.output
    assert r.stdout.startswith("verdict: ") and "x_from_ry.csv (x<-ry): 60 points" in r.stdout
    report = json.loads((tmp_path / "o" / "fit.json").read_text())
    assert (report["kind"], report["measurements"][0]["input"]) == ("joint", "ry")
    # a set of one: its measurement's own verdict is the set's
    assert report["measurements"][0]["verdict"] == report["verdict"]


@pytest.mark.parametrize("refitted, final, implausible, verdict", [
    (True, True, False, "no_missing_effect"),     # at the noise before any effect
    (False, True, False, "effect_found"),         # the claimed effects bring it there
    (False, False, False, "unexplained_residual"),
    (True, True, True, "unexplained_residual"),   # at the noise only with knobs far off
])
def test_a_measurement_s_own_verdict_in_a_set(refitted, final, implausible, verdict):
    assert entry_verdict(SimpleNamespace(consistent_with_noise=refitted),
                         SimpleNamespace(consistent_with_noise=final), implausible) == verdict


def test_a_yaml_file_that_is_no_set_is_named_as_such(tmp_path):
    r = runner.invoke(app, ["fit", CONFIG, CONFIG])
    assert r.exit_code == 2 and len(r.stderr.strip().splitlines()) == 1
    assert "a YAML file without 'measurements:' (a config?)" in r.stderr


def test_a_set_of_one_is_fitted_as_its_file_and_names_the_fitted_config(
        tmp_path, monkeypatch, no_figure_pixels):
    data = synth(tmp_path, "z", "gas_z.csv")
    path = write_set(tmp_path, "measurements:\n  - file: gas_z.csv\n", "lho_z.yaml")
    alone, in_set = tmp_path / "alone", tmp_path / "in_set"
    r = fit(tmp_path, str(data), "--out", str(alone))  # the DOF from the synth header
    assert r.exit_code == 0, r.output
    r = fit(tmp_path, str(path), "--out", str(in_set))
    assert r.exit_code == 0, r.output
    a, b = (json.loads((d / "fit.json").read_text()) for d in (alone, in_set))
    assert (a["dof"], b["dof"]) == ("z", "z")
    for key in ("verdict", "parameters", "final_error_db", "model_forms"):
        assert a[key] == b[key], key
    assert a["likely_input_mistakes"] == b["likely_input_mistakes"] == []
    assert (a["measurement_set"], b["measurement_set"]) == (None, str(path))
    assert a["input"] == b["input"] == "z"
    manifest = json.loads((in_set / "manifest.json").read_text())
    roles = sorted((i["role"], Path(i["path"]).name) for i in manifest["inputs"])
    assert roles == [("measured", "gas_z.csv"), ("set", "lho_z.yaml")]
    for folder, stem in ((alone, "gas_z"), (in_set, "lho_z")):
        assert load_config(folder / "fitted.yaml").name == f"baseline-fit-{stem}"
    monkeypatch.chdir(tmp_path)  # a later run of the fitted config lands in its own folder
    r = runner.invoke(app, ["transmissibility", str(in_set / "fitted.yaml"), "--points", "20"])
    assert r.exit_code == 0, r.output
    assert (tmp_path / "out" / "baseline-fit-lho_z").is_dir()
    assert not (tmp_path / "out" / "baseline").exists()


def test_a_units_mistake_is_named_on_the_terminal_and_in_fit_json(tmp_path, no_figure_pixels):
    m = parse_csv((synth(tmp_path, "z", "z.csv")).read_text(), None)
    rad = tmp_path / "rad.csv"
    write_csv(rad, Measurement(2 * np.pi * m.frequency_hz, m.values, m.coherence, "z", "rad"),
              ["dof: z"])  # angular frequency under frequency_hz
    r = fit(tmp_path, str(rad), "--out", str(tmp_path / "o"))
    assert r.exit_code == 0, r.output
    lines = r.stdout.splitlines()  # not the stage lines of a slow fit (stderr)
    assert lines[0].startswith("verdict: ")
    assert lines[1].startswith("likely input mistake: rad.csv: the declared model matches "
                               "the data ") and "rad/s" in lines[1]
    report = json.loads((tmp_path / "o" / "fit.json").read_text())
    assert [x["kind"] for x in report["likely_input_mistakes"]] == ["frequency_in_rad_per_s"]
    assert report["likely_input_mistakes"][0]["corrected_misfit"] < report[
        "likely_input_mistakes"][0]["misfit"]


def test_a_set_run_writes_its_figure_and_a_fit_h5_that_reads_back(tmp_path):
    for dof, seed in (("z", 1), ("ry", 2)):
        r = runner.invoke(app, ["synth", CONFIG, "--dof", dof, "--seed", str(seed),
                                "--points", "40", "-o", str(tmp_path / f"{dof}.csv")])
        assert r.exit_code == 0, r.output
    path = write_set(tmp_path, "measurements:\n  - file: z.csv\n  - file: ry.csv\n")
    r = fit(tmp_path, str(path), "--out", str(tmp_path / "j"))
    assert r.exit_code == 0, r.output
    manifest = json.loads((tmp_path / "j" / "manifest.json").read_text())
    assert {"fit.png", "fit.h5", "fit.json", "fitted.yaml"} <= {f["path"]
                                                               for f in manifest["files"]}
    assert (tmp_path / "j" / "fit.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    h5 = read_fit_h5(tmp_path / "j" / "fit.h5")
    assert (h5["attrs"]["kind"], json.loads(h5["attrs"]["fit_json"])["kind"]) == ("joint",) * 2
    params = load_config(CONFIG)
    for k, dof in enumerate(("z", "ry")):
        group = h5["measurements"][str(k)]
        assert (group["attrs"]["dof"], group["attrs"]["input"]) == (dof, dof)
        data = read_measurement(tmp_path / f"{dof}.csv", dof)
        np.testing.assert_array_equal(group["frequency_hz"], data.frequency_hz)
        np.testing.assert_array_equal(group["measured"], data.values)
        # the declared model as given is the config's own response, not refitted
        # (rtol: the same forward model, so only round-off may differ)
        declared = measured_response(params, single_ip_frequency(params, None),
                                     data.frequency_hz, dof)
        np.testing.assert_allclose(group["declared_response"], declared, rtol=1e-12)
        for name in ("refitted_response", "final_response"):
            assert group[name].shape == data.values.shape and np.all(np.isfinite(group[name]))
        assert group["attrs"]["file"] == f"{dof}.csv"
    with h5py.File(tmp_path / "j" / "fit.h5") as f:
        units = {name: f[f"measurements/1/{name}"].attrs["units"]
                 for name in ("frequency_hz", "measured", "declared_response")}
    assert units == {"frequency_hz": "Hz", "measured": "rad/rad", "declared_response": "rad/rad"}


def test_a_channel_given_for_a_file_without_channels_is_refused(tmp_path):
    """Review of issue 17: --output-channel on a CSV was ignored, and fit.json then named
    it as the entry's channel although nothing had checked it."""
    (tmp_path / "a.csv").write_text(CSV)
    with pytest.raises(DataError, match=r"input_channel/output_channel given") as info:
        read_measurement(tmp_path / "a.csv", "z", input_channel="A", output_channel="B")
    assert "\n" not in str(info.value)


def test_an_effect_claimed_before_the_forms_are_chosen_again_keeps_its_size(
        tmp_path, no_figure_pixels):
    """z with the sensor's resonance moved and rx clean: after the effect the set's GAS
    loss form is chosen again (back to the declared viscous one here); the effect's own parameters, held
    in that refit, are still reported with their uncertainty (they vanished from the
    terminal and fit.json once, although fitted.yaml had them)."""
    for dof, effect, seed in (("z", "sensor_calibration", "2"), ("rx", "none", "3")):
        r = runner.invoke(app, ["synth", CONFIG, "--dof", dof, "--effect", effect, "--seed",
                                seed, "--perturb", "0", "--points", "150", "-o",
                                str(tmp_path / f"{dof}.csv")])
        assert r.exit_code == 0, r.output
    path = write_set(tmp_path, "measurements:\n  - {file: z.csv, dof: z}\n"
                     "  - {file: rx.csv, dof: rx}\n")
    r = runner.invoke(app, ["fit", CONFIG, str(path), "--out", str(tmp_path / "j")])
    assert r.exit_code == 0, r.output
    assert r.stdout.startswith("verdict: effect found (sensor_calibration(z))"), r.stdout
    report = json.loads((tmp_path / "j" / "fit.json").read_text())
    own = {name: p for name, p in report["parameters"].items()
           if name.startswith("sensor_calibration.")}
    assert set(own) == {"sensor_calibration.frequency_hz", "sensor_calibration.quality_factor"}
    assert all(p["uncertainty"] > 0 for p in own.values()), own
    assert "effect sensor_calibration.frequency_hz: " in r.stdout
    # Refitted in the final forms from where the claiming round held them (its "start"),
    # so the size +- sigma is the final model's, written as fitted.yaml's element, and
    # within 4 sigma of the truth (synth's: corner 0.23 Hz, Q 1/sqrt 2; a Gaussian
    # estimate misses by more 0.006 % of the time, seeded).
    for name, truth in (("frequency_hz", 0.23), ("quality_factor", 0.7071)):
        p = own[f"sensor_calibration.{name}"]
        assert p["value"] != p["start"] and abs(p["value"] - truth) < 4 * p["uncertainty"], p
    fitted = yaml.safe_load((tmp_path / "j" / "fitted.yaml").read_text())
    element = fitted["effects"]["sensor_calibration"][0]
    assert element["frequency_hz"] == own["sensor_calibration.frequency_hz"]["value"]
    # only the chosen form's knobs: a viscous loss has no viscous fraction
    chosen = next(h["value"] for h in report["model_forms"]
                  if h["dimension"] == "gas.vertical.damping.type" and h["chosen"])
    if chosen == "viscous":
        assert not any("viscous_fraction" in name for name in report["parameters"])


def test_three_x_sensors_one_reading_high_name_it_alone(tmp_path, no_figure_pixels):
    """Three x files of the declared isolator read by sensors x_s1, x_s2, x_s3, x_s2
    reading 5 % high: the one model claims sensor_gain(x_s2) (not the x DOF's: the three
    files name three sensors), its gain within its sigma of 1.05, and the other two
    files' readings untouched: on one frequency grid, one model's final response of x_s2
    is the gain times x_s1's, and x_s3's is x_s1's exactly. The terminal and fit.json name
    the claim, every file ends at its noise, and the set's fitted.yaml is named after the
    set and loads in another command. (A flat gain of one DOF's sensor in a set of x, y
    and z is named on that DOF alone in test_fit_joint.py, by the same joint fit.)"""
    for k in (1, 2, 3):
        path = tmp_path / f"x{k}.csv"
        r = runner.invoke(app, ["synth", CONFIG, "--dof", "x", "--seed", str(k),
                                "--perturb", "0", "--points", "100", "-o", str(path)])
        assert r.exit_code == 0, r.output
        if k == 2:  # the gain scales the reading, not its scatter
            m = read_measurement(path, "x")
            write_csv(path, Measurement(m.frequency_hz, 1.05 * m.values, m.coherence, "x",
                                        "x"), ["dof: x"])
    path = write_set(tmp_path, "measurements:\n" + "".join(
        f"  - {{file: x{k}.csv, sensor: x_s{k}}}\n" for k in (1, 2, 3)), "lho.yaml")
    assert [e.channel for e in read_measurement_set(path).entries] == ["x_s1", "x_s2", "x_s3"]
    r = runner.invoke(app, ["fit", CONFIG, str(path), "--out", str(tmp_path / "j")])
    assert r.exit_code == 0, r.output
    assert r.stdout.startswith("verdict: effect found (sensor_gain(x_s2)) (joint fit of 3"), \
        r.stdout
    assert "effect sensor_gain.gain: 1.0" in r.stdout
    report = json.loads((tmp_path / "j" / "fit.json").read_text())
    assert (report["verdict"], report["effect_labels"]) == ("effect_found",
                                                            ["sensor_gain(x_s2)"]), r.stdout
    assert all(m["consistent_with_noise"] for m in report["measurements"])
    assert load_config(tmp_path / "j" / "fitted.yaml").name == "baseline-fit-lho"
    assert runner.invoke(app, ["modes", str(tmp_path / "j" / "fitted.yaml")]).exit_code == 0
    # no config element holds a flat gain: the header does not say the file has it
    assert ("at once; effects added: none; not in this file: sensor_gain(x_s2) (a flat gain"
            in (tmp_path / "j" / "fitted.yaml").read_text().splitlines()[0])
    assert [m["channel"] for m in report["measurements"]] == ["x_s1", "x_s2", "x_s3"]
    gain = report["parameters"]["sensor_gain.gain"]
    assert abs(gain["value"] - 1.05) < gain["uncertainty"], gain
    with h5py.File(tmp_path / "j" / "fit.h5") as f:
        final = [f[f"measurements/{k}/final_response"][()] for k in range(3)]
    assert np.allclose(final[1], gain["value"] * final[0], rtol=1e-12, atol=0)
    assert np.array_equal(final[2], final[0])


def test_a_readout_effect_acts_on_its_sensor_or_on_every_sensor_of_its_dof(tmp_path):
    """An old config's readout effect (no ``sensor``) loads and acts on every sensor of its
    DOF; one naming x_s2 acts on x_s2's readings alone: a delay t multiplies them by
    exp(-i 2 pi f t) (docs/fitting.md), the other sensors' by 1."""
    text = Path(CONFIG).read_text()
    old = tmp_path / "old.yaml"
    old.write_text(text + "effects:\n  time_delay:\n    - {dof: x, delay_s: 0.002}\n")
    named = tmp_path / "named.yaml"
    named.write_text(text + "effects:\n  time_delay:\n"
                     "    - {dof: x, sensor: x_s2, delay_s: 0.002}\n")
    base, old_p, named_p = (load_config(p) for p in (CONFIG, old, named))
    assert old_p.effects.time_delay[0].sensor is None
    f, fi = np.geomspace(0.1, 50, 7), base.ip_variants[0].frequency_hz
    bare = measured_response(base, fi, f, "x")
    delay = np.exp(-2j * np.pi * f * 0.002)
    for sensor in (None, "x_s1", "x_s2"):  # every sensor of x, the default one too
        assert np.allclose(measured_response(old_p, fi, f, "x", sensor=sensor), bare * delay,
                           rtol=1e-12, atol=0)
    assert np.array_equal(measured_response(named_p, fi, f, "x", sensor="x_s1"), bare)
    assert np.array_equal(measured_response(named_p, fi, f, "x"), bare)
    assert np.allclose(measured_response(named_p, fi, f, "x", sensor="x_s2"), bare * delay,
                       rtol=1e-12, atol=0)
    bad = tmp_path / "bad.yaml"
    bad.write_text(text + "effects:\n  time_delay:\n    - {dof: x, sensor: x s2, "
                   "delay_s: 0.002}\n")
    r = runner.invoke(app, ["modes", str(bad)])
    assert r.exit_code == 2 and "sensor" in r.stderr, r.output
    assert len(r.stderr.strip().splitlines()) == 1, r.stderr


def test_a_bad_sensor_in_a_set_is_one_line_and_exit_2(tmp_path):
    (tmp_path / "a.csv").write_text(CSV)
    path = write_set(tmp_path, "measurements:\n  - {file: a.csv, dof: z, sensor: 'z/2'}\n")
    r = fit(tmp_path, str(path), "--out", str(tmp_path / "o"))
    assert r.exit_code == 2, r.output
    assert "measurements[0] (a.csv): sensor: 'z/2': expected the name of the table sensor" in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and not (tmp_path / "o").exists()


def test_a_sensor_s_readout_candidates_name_it_and_write_it_into_the_element():
    """With ``sensor`` given, a DOF's readout candidates act at that sensor (their label
    and the element they build name it, and it loads back from the written YAML); its plant
    candidates are the DOF's. A problem's flat gain at a sensor masks that sensor's points,
    at a DOF every sensor's of it."""
    params = load_config(CONFIG)
    own = {c.label: c for c in candidates(params, "x", sensor="x_s2")}
    labels = set(own)
    assert {"sensor_gain(x_s2)", "sensor_calibration(x_s2)", "time_delay(x_s2)",
            "anti_alias(x_s2, 2 poles)"} <= labels
    assert not {"sensor_gain(x)", "time_delay(x)", "sensor_calibration(x)"} & labels
    assert "internal_resonance(table.x)" in labels  # plant: the DOF's
    fitted = own["time_delay(x_s2)"].build(params, {"delay_s": 0.002})
    again = validate(yaml.safe_load(to_yaml(fitted)), "fitted")
    assert [(d.dof, d.sensor) for d in again.effects.time_delay] == [("x", "x_s2")]
    # ... and a second sensor's candidate is still offered, the first's no more
    labels = {c.label for c in candidates(fitted, "x", sensor="x_s1")}
    assert "time_delay(x_s1)" in labels
    assert "time_delay(x_s2)" not in {c.label for c in candidates(fitted, "x", sensor="x_s2")}
    parts = (Part("x", "x", "x_s1", "a", 0, 2, True), Part("x", "x", "x_s2", "b", 2, 4, True),
             Part("y", "y", "table.y", "c", 4, 6, True))
    problem = Problem(parts, np.ones(6), np.zeros(6, complex), np.ones(6))
    assert problem.read_by("x_s2").tolist() == [False, False, True, True, False, False]
    assert problem.read_by("x").tolist() == [True] * 4 + [False] * 2
    assert problem.read_by("y").tolist() == [False] * 4 + [True] * 2
    assert problem.sensors("x") == ("x_s1", "x_s2")


def test_an_hdf5_entry_with_an_input_reads_its_off_diagonal_element(tmp_path,
                                                                   no_figure_pixels):
    """A transmissibility.h5 holds the whole 6x6 matrix: an entry ``dof: rz, input: x`` is its
    rz <- x element (one leg 1 % stiffer couples ground x into yaw), never the diagonal rz <- rz
    in its place; an element the file's model leaves 0 everywhere is refused in one line."""
    out = tmp_path / "t"
    r = runner.invoke(app, ["transmissibility", "--ip-freq", "0.03", "--out", str(out),
                            "--points", "20", "--set", "ip.flexure_stiffness_scale=[1.01,1,1,1]"])
    assert r.exit_code == 0, r.output
    h5_path = out / "ip30mhz" / "transmissibility.h5"
    with h5py.File(h5_path) as f:
        matrix = f["transmissibility"][()]
    path = write_set(tmp_path, "measurements:\n"
                     "  - {file: t/ip30mhz/transmissibility.h5, dof: rz, input: x}\n"
                     "  - {file: t/ip30mhz/transmissibility.h5, dof: rz}\n")
    off, diagonal = read_measurement_set(path).entries
    assert (off.dof, off.input_dof) == ("rz", "x")
    np.testing.assert_array_equal(off.measurement.values, matrix[:, 5, 0])
    np.testing.assert_array_equal(diagonal.measurement.values, matrix[:, 5, 5])
    zero = write_set(tmp_path, "measurements:\n"
                     "  - {file: t/ip30mhz/transmissibility.h5, dof: z, input: x}\n", "z.yaml")
    with pytest.raises(DataError, match=r"^[^\n]*z\.yaml: measurements\[0\] \(t/ip30mhz/"
                       r"transmissibility\.h5\): [^\n]*: z <- ground x: 0 at every point"):
        read_measurement_set(zero)


def test_fitted_yaml_s_header_names_the_effects_it_holds_and_the_gain_it_cannot():
    tilt, gain = Effect("tilt_coupling"), Effect("sensor_gain", "y")
    assert effects_added(()) == "effects added: none"
    assert effects_added((tilt,)) == "effects added: tilt_coupling"
    assert effects_added((tilt, gain)) == (
        "effects added: tilt_coupling; not in this file: sensor_gain(y) (a flat gain of the "
        "readings has no config element; its value is in fit.json)")


# ------------------------------------------------------------------ hamsas synth --input


def test_synth_input_writes_an_off_diagonal_file_that_fit_reads_as_such(tmp_path,
                                                                       no_figure_pixels):
    path = tmp_path / "x_ry.csv"
    r = runner.invoke(app, ["synth", CONFIG, "--dof", "x", "--input", "ry", "--seed", "4",
                            "--points", "40", "--perturb", "0", "--noise-db", "1e-6",
                            "--noise-deg", "1e-6", "--floor-db", "-300", "-o", str(path)])
    assert r.exit_code == 0, r.output
    head = path.read_text().splitlines()[:3]
    assert head[0].startswith("# hamsas synth: x transmissibility of ground ry, seed 4")
    assert head[2] == "# input: ry"
    truth = json.loads((tmp_path / "x_ry.truth.json").read_text())
    assert (truth["dof"], truth["input"]) == ("x", "ry")
    m = parse_csv(path.read_text(), None)
    assert (m.dof, m.input_dof) == ("x", "ry")
    params = load_config(CONFIG)  # --perturb 0: the declared model's x reading of ground ry
    pair = measured_response(params, params.ip_variants[0].frequency_hz, m.frequency_hz,
                             "x", "ry")
    diagonal = measured_response(params, params.ip_variants[0].frequency_hz, m.frequency_hz,
                                 "x", "x")
    # noise 1e-6 dB and deg (1.2e-7 in ln|H|), the floor 1e-15 of ground, |pair| >= 1e-9
    assert np.allclose(m.values, pair, rtol=1e-5, atol=0)
    assert not np.allclose(m.values, diagonal, rtol=0.1)
    [entry] = read_measurement_set(write_set(tmp_path, "measurements:\n  - {file: x_ry.csv}\n"
                                             )).entries
    assert (entry.dof, entry.input_dof, entry.label) == ("x", "ry", "x<-ry")
    bad = write_set(tmp_path, "measurements:\n  - {file: x_ry.csv, input: x}\n", "bad.yaml")
    with pytest.raises(DataError, match=r"measurements\[0\] \(x_ry\.csv\): input: x: the "
                       r"file says input ry: expected the ground DOF the file measured"):
        read_measurement_set(bad)
    r = fit(tmp_path, str(path), "--out", str(tmp_path / "o"))
    assert r.exit_code == 0, r.output
    assert "x_ry.csv (x<-ry): 40 points" in r.stdout
    assert json.loads((tmp_path / "o" / "fit.json").read_text())["measurements"][0][
        "input"] == "ry"


def test_synth_refuses_a_pair_the_model_does_not_produce_in_one_line(tmp_path):
    r = runner.invoke(app, ["synth", CONFIG, "--dof", "z", "--input", "x", "-o",
                            str(tmp_path / "z_x.csv")])
    assert r.exit_code == 2, r.output
    assert ("--dof z --input x: the model (effect none) gives no z reading of ground x: "
            "expected --input one of z") in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and not list(tmp_path.iterdir())


def test_a_stated_input_that_is_no_dof_is_one_line():
    with pytest.raises(DataError, match=r"line 2: input 'q' stated: expected one of x, y"):
        parse_csv("# dof: x\n# input: q\n" + CSV, None)
