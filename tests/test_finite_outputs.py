"""No NaN or infinity is ever written by accident (issue 12, item 2).

Each case the issue found is refused in one line or written finite; every HDF5 and JSON
writer refuses a non-finite number, naming the dataset (or key) and the file, before the
file exists; the few datasets where a non-finite value has a meaning say so in a
``non_finite`` attribute. JSON is parsed with a strict parser (NaN and Infinity tokens
raise). CLI checks run the CLI in-process (typer's CliRunner: what is checked is the
command's exit code, its stderr and its files, not the process) into a tmp folder and
assert on file existence only (``**/`` globs).
"""

from __future__ import annotations

import dataclasses
import json
import math

import h5py
import numpy as np
import pytest
from conftest import LOSSLESS, variant
from typer.testing import CliRunner, Result

from hamsas_cli.cli.root import app
from hamsas_cli.config.parameters import baseline_path, config_hash, to_yaml
from hamsas_cli.errors import DataError, HamsasWarning, ModelError
from hamsas_cli.io.hdf5 import require_finite, write_noise, write_sweep, write_transmissibility
from hamsas_cli.io.montecarlo import write_montecarlo
from hamsas_cli.io.reports import strict_json
from hamsas_cli.model.assembly import assemble
from hamsas_cli.montecarlo.report import montecarlo_study
from hamsas_cli.noise.budget import noise_budget
from hamsas_cli.noise.ground import load_noise_inputs
from hamsas_cli.solve.modes import modes
from hamsas_cli.solve.transmissibility import Transmissibility, log_grid, transmissibility
from hamsas_cli.studies.sweep import batch_transmissibility, features, sweep_features

runner = CliRunner()


def strict_loads(text: str) -> object:
    """``json.loads`` that refuses the NaN, Infinity and -Infinity tokens."""

    def refuse(token: str) -> None:
        raise ValueError(f"non-standard JSON token {token}")

    return json.loads(text, parse_constant=refuse)


def run(*args: str) -> Result:
    """``hamsas ARGS`` in-process; a warning raises here (pytest's ``-W error``)."""
    return runner.invoke(app, list(args))


def refused_in_one_line(result: Result, *words: str) -> str:
    """Exit 2, exactly one line on stderr, ``hamsas: error:``, no traceback; the line."""
    lines = result.stderr.strip().splitlines()
    assert result.exit_code == 2, result.stderr + result.stdout
    assert len(lines) == 1 and lines[0].startswith("hamsas: error:"), result.stderr
    assert "Traceback" not in result.stderr + result.stdout
    for word in words:
        assert word in lines[0], lines[0]
    return lines[0]


def test_the_strict_parser_refuses_what_python_writes_by_default():
    """The check can fail: json.dumps writes NaN and Infinity unless told not to."""
    with pytest.raises(ValueError, match="NaN"):
        strict_loads(json.dumps({"crossover_hz": math.nan}))
    with pytest.raises(ValueError, match="Infinity"):
        strict_loads(json.dumps([math.inf]))
    assert strict_loads('{"a": null}') == {"a": None}


# --------------------------------------------------------------------------- ground 1e200
def test_a_ground_asd_of_1e200_is_refused_in_one_line(tmp_path):
    csv = tmp_path / "big.csv"
    csv.write_text("frequency_hz,x_m_per_rthz,y_m_per_rthz,z_m_per_rthz\n"
                   "0.01,1e200,1e200,1e200\n1000,1e200,1e200,1e200\n")
    result = run("noise", "--ip-freq", "0.03", "--ground", str(csv), "--out",
                 str(tmp_path / "out"))
    refused_in_one_line(result, "big.csv", "x_m_per_rthz = 1e+200", "1 m/sqrt(Hz)")
    assert not list(tmp_path.glob("out/**/noise.h5"))


def test_a_budget_that_overflows_names_the_dof_and_the_cause(baseline):
    """Past the file check (an ASD given as an array): the budget itself refuses."""
    f = log_grid(0.1, 10, 50)
    t = transmissibility(assemble(baseline, 0.03), f).values
    inputs = load_noise_inputs(baseline.noise, baseline_path(), f)
    ground = inputs.ground_asd.copy()
    ground[20:, 0] = 1e200                          # its square overflows
    with pytest.raises(DataError, match=r"^noise budget: the table x PSD at .* Hz is inf "
                       r"\(ground x: ASD 1e\+200 m/sqrt\(Hz\)"):
        noise_budget(f, t, ground, inputs.requirement_asd, 1.0)
    bad_t = t.copy()
    bad_t[7, 2, 2] = np.nan
    with pytest.raises(ModelError, match=r"table z PSD .* is nan .*expected a finite "
                       "transmissibility"):
        noise_budget(f, bad_t, inputs.ground_asd, inputs.requirement_asd, 1.0)


def test_a_dof_no_input_reaches_has_an_infinite_margin_marked_not_a_warning(tmp_path):
    """Found by the fuzz suite: with the tilt band starting at 0.1 Hz nothing moves the
    table's roll below it, its PSD is 0 and its margin +inf, which noise.h5 declares. The
    division used to warn (a traceback under -W error)."""
    result = run("noise", "--ip-freq", "0.03", "--set", "noise.tilt.band_hz.0=0.1",
                 "--set", "noise.frequency_grid.points=40", "--out", str(tmp_path / "out"))
    assert result.exit_code == 0 and "Warning" not in result.stderr, result.stderr
    (path,) = tmp_path.glob("out/**/noise.h5")
    with h5py.File(path) as f:
        margin = f["budget/rx/margin"]
        assert np.isposinf(margin[()]).any() and "inf" in margin.attrs["non_finite"]


# --------------------------------------------------------------------------- damp --gain 1
def test_damp_gain_1_writes_strict_json_with_documented_nulls(tmp_path):
    result = run("damp", "--ip-freq", "0.03", "--gain", "1", "--set",
                 "noise.frequency_grid.points=400", "--out", str(tmp_path / "out"))
    assert result.exit_code == 0, result.stderr
    (path,) = tmp_path.glob("out/**/damp.json")
    document = strict_loads(path.read_text())
    # |L| < 1 everywhere: no gain crossover, so no phase margin and no crossover frequency
    assert document["max_loop_gain"] < 1
    assert document["phase_margin_deg"] is None and document["crossover_hz"] is None
    assert "|L| < 1 everywhere" in document["notes"]["crossover_hz"]
    assert "null" in document["notes"]["phase_margin_deg"]
    assert math.isfinite(document["gain_margin"]) and document["gain_margin"] > 1


def test_strict_json_names_the_key_and_the_file():
    doc = {"before": {"rms_x_m": 1e-7}, "bands": [{"worst_factor": 2.0},
                                                  {"worst_factor": math.inf}]}
    with pytest.raises(ModelError, match=r"^out/tune\.json: bands\[1\]\.worst_factor = inf: "
                       "expected a finite number; nothing was written$"):
        strict_json(doc, "out/tune.json")
    text = strict_json({"crossover_hz": np.float64(math.nan), "n": np.int64(3)}, "d.json",
                       {"crossover_hz": "null: no crossover"})
    assert strict_loads(text) == {"crossover_hz": None, "n": 3}


# --------------------------------------------------------------------------- sweep, undamped
@pytest.fixture(scope="module")
def lossless(baseline):
    """A model with every element lossless, and its spring_box.x mode [Hz] (undamped)."""
    model = assemble(variant(baseline, *LOSSLESS), 0.03)
    mode = next(m for m in modes(model) if m.dominant_dof == "spring_box.x")
    assert math.isinf(mode.quality_factor)
    return model, mode.frequency_hz


@pytest.mark.parametrize("offset", [0.0, 1e-12])
def test_a_sweep_refuses_an_undamped_mode_on_the_grid_as_transmissibility_does(lossless,
                                                                               offset):
    """Exactly on the mode, or within rounding of it: the batched solve used to return
    finite garbage there (a z RMS of 5e16 m, +206 dB couplings) with exit code 0."""
    model, f_mode = lossless
    f = log_grid(0.01, f_mode * (1 + offset), 500)
    with pytest.raises(ModelError) as single:
        transmissibility(model, f)
    assert "undamped mode" in str(single.value) and "spring_box.x" in str(single.value)
    with pytest.raises(ModelError) as batch:
        batch_transmissibility([model, model], f)
    assert str(batch.value) == f"sweep point 1: {single.value}"  # one check, one wording
    with pytest.raises(ModelError, match="^sweep point 1: "):
        sweep_features([model], f, np.ones((len(f), 6)) * 1e-8, np.ones(len(f)), 1.0)


def test_a_grid_point_near_but_resolved_from_the_mode_is_solved_finite(lossless):
    model, f_mode = lossless
    f = log_grid(0.01, f_mode * (1 + 1e-6), 500)
    t = batch_transmissibility([model], f)
    assert np.isfinite(t).all()
    single = transmissibility(model, f).values  # |T_xx| ~ 1e6 there: resolved
    diagonal = np.arange(6)
    np.testing.assert_allclose(t[0][:, diagonal, diagonal], single[:, diagonal, diagonal],
                               rtol=1e-6)


def test_the_sweep_command_refuses_it_in_one_line(tmp_path, lossless):
    _, f_mode = lossless
    fixes = [x for item in LOSSLESS for x in ("--fix", item)]
    result = run("sweep", "--set", "gas.vertical.notch_frequency_hz=20,21", *fixes, "--fix",
                 f"noise.frequency_grid.fmax_hz={f_mode!r}", "--out", str(tmp_path / "out"))
    refused_in_one_line(result, "sweep point 1", "undamped mode", "spring_box.x")
    assert not list(tmp_path.glob("out/**/sweep.h5"))


def test_a_lossless_model_is_plotted_and_written(tmp_path, lossless):
    """Its undamped poles stay off the plotting grid (they used to be added to it, and the
    plot's solve then refused every lossless model); Q = inf is written and marked."""
    result = run("transmissibility", "--ip-freq", "0.03", "--points", "300",
                 *[x for item in LOSSLESS for x in ("--set", item)],
                 "--out", str(tmp_path / "out"))
    assert result.exit_code == 0, result.stderr
    (path,) = tmp_path.glob("out/**/transmissibility.h5")
    with h5py.File(path) as f:
        q = f["modes/quality_factor"]
        assert np.isinf(q[()]).all() and "lossless" in q.attrs["non_finite"]
        assert np.isfinite(f["transmissibility"][()]).all()


# --------------------------------------------------------------------------- montecarlo band
def test_montecarlo_refuses_a_band_off_the_grid(baseline, tmp_path):
    with pytest.raises(ModelError, match=r"^band_hz = 0\.8-1\.5 Hz \(--band\): no point of the "
                       r"grid 0\.01-0\.5 Hz"):
        montecarlo_study(baseline, None, baseline_path(), n_variants=4, seed=1,
                         ip_frequency_hz=0.03, fmin_hz=0.01, fmax_hz=0.5, points=50,
                         chunk=4, workers=1)
    result = run("montecarlo", "-n", "4", "--points", "50", "--fmax", "0.5", "--out",
                 str(tmp_path / "out"))
    refused_in_one_line(result, "--band", "0.8-1.5 Hz")
    assert not list(tmp_path.glob("out/**/montecarlo.h5"))


def test_montecarlo_counts_an_undamped_mode_on_the_grid_as_singular(baseline, lossless):
    """The same check as transmissibility's: the nominal is refused (the stacked solve
    used to call it "modal" and reduce its finite garbage)."""
    _, f_mode = lossless
    with pytest.raises(ModelError, match="^the nominal model is singular on this grid"):
        montecarlo_study(variant(baseline, *LOSSLESS), None, baseline_path(), n_variants=4,
                         seed=1, ip_frequency_hz=0.03, fmin_hz=0.5, fmax_hz=f_mode,
                         points=50, chunk=4, workers=1)


def test_montecarlo_files_hold_no_unexplained_non_finite(baseline, tmp_path):
    report = montecarlo_study(baseline, None, baseline_path(), n_variants=6, seed=2,
                              ip_frequency_hz=0.03, fmin_hz=0.01, fmax_hz=40, points=60,
                              chunk=3, workers=1)
    path = tmp_path / "mc.h5"
    write_montecarlo(path, report.result, report.tolerances, baseline, seed=2,
                     ip_frequency_hz=0.03, source="test")
    with h5py.File(path) as f:
        def check(name: str, obj: object) -> None:
            if isinstance(obj, h5py.Dataset) and obj.dtype.kind == "f":
                assert np.isfinite(obj[()]).all() or "non_finite" in obj.attrs, name
        f.visititems(check)
        assert np.isfinite(f["summary/nominal_cross_coupling_db"][()]).all()  # -300: zero
    bad = dataclasses.replace(report.result, min_margin=np.where(
        np.arange(report.result.min_margin.size).reshape(report.result.min_margin.shape) == 3,
        np.nan, report.result.min_margin))
    other = tmp_path / "bad.h5"
    with pytest.raises(ModelError, match=r"bad\.h5: variants/min_margin = nan at index "
                       r"\(0, 3\)"):
        write_montecarlo(other, bad, report.tolerances, baseline, seed=2,
                         ip_frequency_hz=0.03, source="test")
    assert not other.exists()


# --------------------------------------------------------------------------- modes
def test_modes_ip_freq_1e_minus_10_is_refused_by_validation():
    refused_in_one_line(run("modes", "--ip-freq", "1e-10"), "--ip-freq",
                        "0.0001 to 1 (")


def test_an_undefined_q_is_a_warning_naming_the_mode(baseline):
    """A free-stiffness-less direction passes the stability tolerance (a zero
    eigenvalue): its modes have no Q, said with a warning, not a silent NaN."""
    model = assemble(baseline, 0.03)
    k = model.stiffness.copy()
    z = [i for i, c in enumerate(model.coordinates) if c.endswith(".z")]
    k[z, :] = 0.0
    k[:, z] = 0.0
    with pytest.warns(HamsasWarning, match=r"mode at 0 Hz \(table\.z\) .*Q is undefined"):
        found = modes(dataclasses.replace(model, stiffness=k))
    undefined = [m for m in found if math.isnan(m.quality_factor)]
    assert [m.dominant_dof for m in undefined] == ["table.z"]


# --------------------------------------------------------------------------- the guards
def test_require_finite_allows_only_the_documented_kinds():
    allowed = {"q": (("+inf",), "inf: a lossless mode")}
    require_finite("a.h5", {"q": [1.0, math.inf], "names": np.array(["x"]),
                            "big": np.array([1e308, 1e308])}, allowed)  # sum overflows only
    with pytest.raises(ModelError, match=r"^a\.h5: q = -inf at index \(1,\) \(1 non-finite "
                       r"value\): expected finite numbers \(inf: a lossless mode\); nothing "
                       "was written$"):
        require_finite("a.h5", {"q": [1.0, -math.inf]}, allowed)
    with pytest.raises(ModelError, match=r"t = \(nan\+1j\) at index \(0, 1\) \(2 non-finite"):
        require_finite("a.h5", {"t": np.array([[1, complex(math.nan, 1)], [math.inf, 0]])})


def test_the_transmissibility_writer_refuses_before_the_file_exists(baseline, tmp_path):
    model = assemble(baseline, 0.03)
    f = log_grid(0.1, 10, 20)
    result = transmissibility(model, f)
    values = result.values.copy()
    values[4, 0, 0] = np.nan
    kwargs = dict(variant="v", ip_frequency_hz=0.03, config_yaml="", config_hash="h",
                  source="test")
    path = tmp_path / "t.h5"
    with pytest.raises(ModelError, match=r"t\.h5: transmissibility = \(nan\+.*at index "
                       r"\(4, 0, 0\)"):
        write_transmissibility(path, Transmissibility(f, values), model, modes(model),
                               **kwargs)
    assert not list(tmp_path.glob("**/*"))  # not even the temporary folder
    lossless = [dataclasses.replace(m, quality_factor=math.inf) for m in modes(model)]
    write_transmissibility(path, result, model, lossless, **kwargs)
    with h5py.File(path) as h:
        assert np.isinf(h["modes/quality_factor"][()]).all()


def test_the_noise_writer_names_the_dataset(baseline, tmp_path):
    f = log_grid(0.1, 10, 30)
    inputs = load_noise_inputs(baseline.noise, baseline_path(), f)
    t = transmissibility(assemble(baseline, 0.03), f).values
    budgets = noise_budget(f, t, inputs.ground_asd, inputs.requirement_asd, 1.0)
    rms = budgets["y"].cumulative_rms.copy()
    rms[2] = np.inf
    budgets["y"] = dataclasses.replace(budgets["y"], cumulative_rms=rms)
    path = tmp_path / "noise.h5"
    with pytest.raises(ModelError, match=r"noise\.h5: budget/y/cumulative_rms = inf at "
                       r"index \(2,\)"):
        write_noise(path, budgets, inputs, variant="v", ip_frequency_hz=0.03,
                    settings_text="", config_yaml=to_yaml(baseline),
                    config_hash=config_hash(baseline), source="test")
    assert not path.exists()


def test_the_sweep_writer_keeps_the_documented_nan_and_refuses_others(baseline, tmp_path):
    f = log_grid(0.01, 5.0, 100)   # no point near 10 Hz: t_x_10hz_db is NaN, documented
    inputs = load_noise_inputs(baseline.noise, baseline_path(), f)
    t = batch_transmissibility([assemble(baseline, 0.03)], f)
    result = features(f, t, inputs.ground_asd, inputs.requirement_asd, 1.0)
    assert np.isnan(result["t_x_10hz_db"]).all()
    kwargs = dict(config_yaml="", config_hash="h", source="test")
    write_sweep(tmp_path / "ok.h5", ["ip.frequency_hz"], np.array([[0.03]]), result, **kwargs)
    with h5py.File(tmp_path / "ok.h5") as h:
        assert "5 % of 10 Hz" in h["features/t_x_10hz_db"].attrs["non_finite"]
    result["max_cross_coupling_db"] = np.array([np.nan])
    with pytest.raises(ModelError, match=r"bad\.h5: features/max_cross_coupling_db = nan"):
        write_sweep(tmp_path / "bad.h5", ["ip.frequency_hz"], np.array([[0.03]]), result,
                    **kwargs)
    assert not (tmp_path / "bad.h5").exists()
