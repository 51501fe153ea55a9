"""``hamsas synth`` and ``hamsas fit`` through typer's CliRunner: files, round trips, errors."""

from __future__ import annotations

import json
import re
import subprocess
import sys

import numpy as np
import pytest
from conftest import run_entry_point
from typer.testing import CliRunner

from hamsas_cli.cli.app import app
from hamsas_cli.config.parameters import load_config
from hamsas_cli.io.fit import read_fit_h5

runner = CliRunner()
CONFIG = "configs/baseline.yaml"


def test_synth_is_deterministic_and_writes_its_truth_beside_the_data(tmp_path):
    args = ["synth", CONFIG, "--dof", "x", "--effect", "tilt_coupling", "--seed", "3",
            "--points", "50"]
    a, b = tmp_path / "a.csv", tmp_path / "b.csv"
    assert runner.invoke(app, args + ["-o", str(a)]).exit_code == 0
    assert runner.invoke(app, args + ["-o", str(b)]).exit_code == 0
    assert a.read_text().replace("a.csv", "") == b.read_text().replace("b.csv", "")
    truth = json.loads((tmp_path / "a.truth.json").read_text())
    assert truth["effect"] == "tilt_coupling" and truth["effects"]["tilt_coupling"]
    other = runner.invoke(app, args[:-4] + ["--seed", "4", "--points", "50", "-o",
                                            str(tmp_path / "c.csv")])
    assert other.exit_code == 0
    assert (tmp_path / "c.csv").read_text() != a.read_text()


def test_fit_writes_every_output_and_the_fitted_config_loads_everywhere(tmp_path):
    data = tmp_path / "fake.csv"
    r = runner.invoke(app, ["synth", CONFIG, "--dof", "z", "--effect", "hysteretic_damping",
                            "--seed", "5", "--points", "200", "-o", str(data)])
    assert r.exit_code == 0, r.output
    out = tmp_path / "fit-z"
    r = runner.invoke(app, ["fit", CONFIG, str(data), "--dof", "z", "--out", str(out)])
    assert r.exit_code == 0, r.output
    # The damping form is a model-form hypothesis (issue 10): the data choose hysteretic.
    assert r.stdout.startswith("verdict: no missing effect"), r.output  # stdout: no stage line
    assert "gas.vertical.damping.type = hysteretic" in r.output and "->" in r.output
    report = json.loads((out / "fit.json").read_text())
    for key in ("dof", "points_used", "baseline_error_db", "final_error_db",
                "baseline_phase_error_deg", "final_phase_error_deg", "effect", "effects",
                "candidates", "parameters"):
        assert key in report
    assert report["verdict"] == "no_missing_effect" and report["effect"] is None
    chosen = [h for h in report["model_forms"] if h["chosen"]
              and h["dimension"] == "gas.vertical.damping.type"]
    assert chosen[0]["value"] == "hysteretic" and not chosen[0]["declared"]
    assert report["final_error_db"] == report["baseline_error_db"]
    q = report["parameters"]["gas.vertical.damping.quality_factor"]
    assert q["value"] > 0 and q["uncertainty"] > 0
    h5 = read_fit_h5(out / "fit.h5")
    np.testing.assert_array_equal(h5["frequency_hz"], np.geomspace(0.01, 100, 200))
    assert h5["final_response"].shape == (200,)
    assert (out / "fit.png").stat().st_size > 10_000
    fitted = load_config(out / "fitted.yaml")
    assert fitted.gas.vertical.damping.type == "hysteretic"
    for command in (["modes"], ["derived"],
                    ["transmissibility", "--points", "20", "--out", str(tmp_path / "t")]):
        r = runner.invoke(app, [command[0], str(out / "fitted.yaml"), *command[1:]])
        assert r.exit_code == 0, r.output
    assert not list(tmp_path.rglob("*.tmp"))


def test_a_fitted_config_with_extra_coordinates_exports_to_state_space(tmp_path,
                                                                       no_figure_pixels):
    """An effect the fit claims and writes that adds a coordinate (a table mode in z: a
    modal mass on its own spring) reaches the state-space export. (The little pendulum's
    vertical mode, three coordinates, is no longer claimed from a z file alone: a frame
    under the legs reads alike there, docs/fitting.md.)"""
    data = tmp_path / "internal.csv"
    r = runner.invoke(app, ["synth", CONFIG, "--dof", "z", "--effect",
                            "internal_resonance", "--seed", "6", "--points", "200",
                            "-o", str(data)])
    assert r.exit_code == 0, r.output
    out = tmp_path / "fit-internal"
    r = runner.invoke(app, ["fit", CONFIG, str(data), "--dof", "z", "--out", str(out)])
    assert r.exit_code == 0, r.output
    fitted = load_config(out / "fitted.yaml")
    assert fitted.effects is not None and len(fitted.effects.internal_resonance) == 1
    r = runner.invoke(app, ["statespace", str(out / "fitted.yaml"), "--output",
                            str(tmp_path / "ss.h5")])
    assert r.exit_code == 0, r.output
    # 12 + 1 free coordinates (the table mode's modal mass), two states each, plus the
    # Maxwell states of the hysteretic losses (docs/model.md 8), which the line counts.
    total, maxwell = map(int, re.search(r"(\d+) states, .*?\((\d+) states\)",
                                        r.output).groups())
    assert total - maxwell == 26, r.output


@pytest.mark.parametrize("args, message", [
    (["fit", CONFIG, "missing.csv", "--dof", "z"], "missing.csv: file not found"),
    (["fit", CONFIG, "{bad}", "--dof", "q"],
     "'--dof': Value error, 'q' is not one of 'x', 'y', 'z', 'rx', 'ry', 'rz'"),
    (["fit", CONFIG, "{bad}", "--dof", "z"], "line 3: imag: 'oops': expected a number"),
    (["fit", CONFIG, "{bad}", "--max-effects", "5"], "--max-effects = 5: expected 0, 1 or 2"),
    (["synth", CONFIG, "--effect", "magic"], "'magic' is not one of 'none', 'hysteretic_damping'"),
    (["synth", CONFIG, "--dof", "z", "--effect", "tilt_coupling"], "expected x or y"),
    (["synth", CONFIG, "--fmin", "-1"], "--fmin --fmax -1 100: expected 0.0001 <= low < high"),
    (["synth", CONFIG, "--seed", "-1"], "--seed -1: expected an integer from 0 to 2**63 - 1"),
    (["montecarlo", "-n", "2", "--seed", str(2**64)], f"--seed {2**64}: expected an integer"),
])
def test_user_errors_are_one_line_and_exit_2(tmp_path, capsys, monkeypatch, args, message):
    bad = tmp_path / "bad.csv"
    bad.write_text("frequency_hz,real,imag\n1,1,0\n2,1,oops\n")
    args = [str(bad) if a == "{bad}" else a for a in args]
    if args[0] == "synth":
        args += ["-o", str(tmp_path / "s.csv")]
    # The script's own parsing: usage errors (a choice, a type) become one line there. In
    # this process (conftest.run_entry_point); the next test runs one case as the script.
    code, out, err = run_entry_point(args, capsys, monkeypatch)
    assert code == 2, err
    assert message in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1 and not out
    assert not (tmp_path / "s.csv").exists()


def test_a_usage_error_is_one_line_from_the_script_too():
    """The same line from ``python -m hamsas_cli`` (signal handlers, the exit): the in-process
    cases above call what the script calls."""
    r = subprocess.run([sys.executable, "-m", "hamsas_cli", "fit", CONFIG, "x.csv", "--dof",
                        "q"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2, r.stderr
    assert "'--dof': Value error, 'q' is not one of" in r.stderr and not r.stdout
    assert len(r.stderr.strip().splitlines()) == 1 and "Traceback" not in r.stderr


def test_config_is_optional_for_synth_and_fit(tmp_path, no_figure_pixels):
    # as on every other command: without a config the shipped baseline is the model
    data = tmp_path / "d.csv"
    r = runner.invoke(app, ["synth", "--dof", "z", "--seed", "2", "--points", "120",
                            "-o", str(data)])
    assert r.exit_code == 0, r.output
    r = runner.invoke(app, ["fit", str(data), "--dof", "z", "--max-effects", "0",
                            "--out", str(tmp_path / "o")])
    assert r.exit_code == 0, r.output
    assert json.loads((tmp_path / "o" / "fit.json").read_text())["dof"] == "z"
