"""The CLI through typer's CliRunner: exit codes, one-line errors, files written, round trips."""

from __future__ import annotations

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from hamsas_cli import dofs
from hamsas_cli.cli import _one_line_warning
from hamsas_cli.cli.app import app
from hamsas_cli.config.parameters import load_config, validate
from hamsas_cli.errors import HamsasWarning
from hamsas_cli.io.hdf5 import read_transmissibility
from hamsas_cli.model.assembly import assemble
from hamsas_cli.solve.transmissibility import log_grid, transmissibility

runner = CliRunner()


def test_help_documents_every_command():
    result = runner.invoke(app, ["--help"])
    assert result.exit_code == 0
    for command in ("transmissibility", "modes", "derived"):
        assert command in result.output
    sub = runner.invoke(app, ["transmissibility", "--help"])
    assert sub.exit_code == 0
    for option in ("--ip-freq", "--out", "--fmin", "--fmax", "--points", "--set"):
        assert option in sub.output


def test_transmissibility_writes_every_variant_and_round_trips(tmp_path):
    result = runner.invoke(app, ["transmissibility", "--out", str(tmp_path), "--points", "64"])
    assert result.exit_code == 0, result.output
    params = load_config(None, ["frequency_grid.points=64"])
    for variant in params.ip_variants:
        folder = tmp_path / variant.name
        for name in ("transmissibility.h5", "transmissibility_x_yaw.png",
                     "transmissibility_z_roll_pitch.png"):
            assert (folder / name).stat().st_size > 0
        stored = read_transmissibility(folder / "transmissibility.h5")
        f = log_grid(1e-3, 1e3, 64)
        expected = transmissibility(assemble(params, variant.frequency_hz), f)
        np.testing.assert_array_equal(stored.result.frequency_hz, f)
        np.testing.assert_array_equal(stored.result.values, expected.values)
        assert stored.attrs["variant"] == variant.name
        assert stored.attrs["ip_frequency_hz"] == variant.frequency_hz
        assert "e^{+i" in stored.attrs["time_convention"] or "exp(+i" in stored.attrs["time_convention"]
        assert stored.coordinates == dofs.ALL_COORDINATES
        # The stored resolved config reproduces the parameters it was computed with.
        assert validate(yaml.safe_load(stored.attrs["config_yaml"]), "h5") == params
    assert not list(tmp_path.rglob("*.tmp")), "temporary files left behind"


def test_ip_freq_option_runs_one_variant(tmp_path):
    result = runner.invoke(app, ["transmissibility", "--ip-freq", "0.02", "--out", str(tmp_path),
                                 "--fmin", "0.01", "--fmax", "10", "--points", "16"])
    assert result.exit_code == 0, result.output
    assert [p.name for p in tmp_path.iterdir() if p.is_dir()] == ["ip20mhz"]


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["modes", "missing.yaml"], "missing.yaml: file not found"),
        (["transmissibility", "--set", "optical_table.mass_kg=-1"],
         "optical_table.mass_kg = -1: input should be greater than 0"),
        (["transmissibility", "--ip-freq", "-0.03"], "--ip-freq = -0.03"),
        (["transmissibility", "--fmin", "10", "--fmax", "1"], "frequency_grid.fmax_hz = 1.0"),
    ],
)
def test_bad_input_is_one_line_exit_2_and_writes_nothing(tmp_path, args, message):
    out = tmp_path / "out"
    result = runner.invoke(app, [*args, "--out", str(out)] if args[0] == "transmissibility"
                           else args)
    assert result.exit_code == 2
    lines = [line for line in result.output.splitlines() if line.strip()]
    assert len(lines) == 1 and message in lines[0], result.output
    assert "Traceback" not in result.output
    assert not out.exists()


def test_bad_config_file_in_place(tmp_path):
    cfg = tmp_path / "cfg.yaml"
    cfg.write_text(load_config().model_dump_json().replace('"mass_kg":906.0', '"mass_kgs":906.0'))
    result = runner.invoke(app, ["modes", str(cfg)])
    assert result.exit_code == 2
    assert f"{cfg}: optical_table.mass_kgs: unknown key; did you mean 'mass_kg'?" in result.output


def test_modes_table():
    result = runner.invoke(app, ["modes"])
    assert result.exit_code == 0, result.output
    rows = [line for line in result.output.splitlines() if line[:4].strip().isdigit()]
    assert len(rows) == 24  # 12 modes x 2 variants


def test_derived_prints_wand_arm():
    result = runner.invoke(app, ["derived", "--ip-freq", "0.03"])
    assert result.exit_code == 0
    assert "gas.horizontal.wand_payload_arm_m" in result.output


def test_solver_option_is_recorded_and_checked(tmp_path, no_figure_pixels):
    for solver in ("direct", "modal"):
        result = runner.invoke(app, ["transmissibility", "--ip-freq", "0.03", "--points", "50",
                                     "--solver", solver, "--out", str(tmp_path / solver)])
        assert result.exit_code == 0, result.output
        stored = read_transmissibility(tmp_path / solver / "ip30mhz" / "transmissibility.h5")
        assert stored.attrs["solver"] == solver
    a = read_transmissibility(tmp_path / "direct" / "ip30mhz" / "transmissibility.h5")
    b = read_transmissibility(tmp_path / "modal" / "ip30mhz" / "transmissibility.h5")
    np.testing.assert_allclose(a.result.values, b.result.values, rtol=1e-9, atol=1e-15)
    bad = runner.invoke(app, ["transmissibility", "--solver", "fast", "--out",
                              str(tmp_path / "bad")])
    assert bad.exit_code == 2 and "'fast' is not one of 'auto', 'modal', 'direct'" in bad.output
    assert not (tmp_path / "bad").exists()


@pytest.mark.parametrize(
    ("command", "options"),
    [
        ("noise", ("--ip-freq", "--ground", "--requirement", "--out", "--set")),
        ("tune", ("--notch-at", "--optimise", "--band", "--out")),
        ("damp", ("--sensor", "--gain", "--out")),
        ("sweep", ("--set", "--fix", "--out")),
        ("coupling", ("--fmin", "--fmax", "--points", "--set")),
        ("statespace", ("--output", "--format")),
        ("modes", ("--ip-freq", "--set")),
    ],
)
def test_every_command_documents_its_options(command, options):
    top = runner.invoke(app, ["--help"])
    assert command in top.output
    sub = runner.invoke(app, [command, "--help"])
    assert sub.exit_code == 0
    for option in options:
        assert option in sub.output


def test_a_warning_is_one_line_on_stderr(capsys):
    """The CLI shows a HamsasWarning as ``hamsas: warning: ...``, one line, no source line."""
    _one_line_warning(HamsasWarning("mode 3: Q undefined\n(zero stiffness)"), HamsasWarning,
                      "x.py", 1)
    _one_line_warning(RuntimeWarning("overflow"), RuntimeWarning, "x.py", 1)
    err = capsys.readouterr().err.splitlines()
    assert err == ["hamsas: warning: mode 3: Q undefined (zero stiffness)",
                   "hamsas: warning: RuntimeWarning: overflow"]
