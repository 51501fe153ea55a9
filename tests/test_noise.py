"""The noise budget: propagation, cumulative RMS, violation bands, and `hamsas noise`."""

from __future__ import annotations

import h5py
import numpy as np
import pytest
from typer.testing import CliRunner

from hamsas_cli.cli.app import app
from hamsas_cli.model.assembly import assemble
from hamsas_cli.noise.budget import (
    cumulative_rms,
    filtered_psd_terms,
    noise_budget,
    violation_bands,
)
from hamsas_cli.solve.transmissibility import log_grid, transmissibility

runner = CliRunner()


def test_unit_ground_through_a_known_transmissibility_gives_its_magnitude():
    f = log_grid(0.1, 10, 50)
    t = np.zeros((50, 6, 6), complex)
    t[:, 0, 0] = 1 / (1 - (f / 1.0) ** 2 + 0.1j * f)  # a damped oscillator, x0 -> x
    t[:, 0, 4] = 0.3j  # and a pitch-to-x coupling: adds in power (incoherent inputs)
    ground = np.zeros((50, 6))
    ground[:, 0] = 1.0
    total = np.sqrt(filtered_psd_terms(t, ground).sum(-1))
    np.testing.assert_allclose(total[:, 0], np.abs(t[:, 0, 0]), rtol=1e-15)
    ground[:, 4] = 1.0
    total = np.sqrt(filtered_psd_terms(t, ground).sum(-1))
    np.testing.assert_allclose(total[:, 0], np.sqrt(np.abs(t[:, 0, 0]) ** 2 + 0.09))


def test_baseline_with_unit_ground_gives_the_diagonal(baseline):
    # Symmetric baseline: no cross-coupling, so a unit ground in every DOF gives |T_ii|.
    f = log_grid(0.01, 40, 200)
    t = transmissibility(assemble(baseline, 0.03), f).values
    b = noise_budget(f, t, np.ones((200, 6)), np.ones(200), 1.0)
    for i, dof in enumerate(("x", "y", "z", "rx", "ry", "rz")):
        np.testing.assert_allclose(b[dof].filtered_asd, np.abs(t[:, i, i]), rtol=1e-12)


def test_cumulative_rms_of_a_power_law_is_exact():
    # S = A f^-4: int_f^fmax S df = A (f^-3 - fmax^-3) / 3; a power law is integrated
    # exactly piecewise, so only rounding is left (1e-12).
    f = log_grid(0.1, 100, 300)
    a = 1e-14
    rms = cumulative_rms(f, np.sqrt(a * f**-4.0))
    np.testing.assert_allclose(rms[:-1], np.sqrt(a * (f[:-1] ** -3 - f[-1] ** -3) / 3),
                               rtol=1e-12)
    assert rms[-1] == 0
    # S = 1/f (the log case): int = ln(fmax/f)
    np.testing.assert_allclose(cumulative_rms(f, f**-0.5)[:-1], np.sqrt(np.log(f[-1] / f[:-1])),
                               rtol=1e-12)


def test_cumulative_rms_of_a_lorentzian_against_its_integral():
    # S = 1/(1 + (f/f0)^2): int_f^fmax S df = f0 (atan(fmax/f0) - atan(f/f0)). Not a power
    # law: the piecewise power law errs by ~ (d ln f)^2 / 12 ~ 1e-6 with 2000 points over
    # 4 decades; 1e-5 leaves room for that and no more.
    f0 = 1.3
    f = log_grid(0.01, 100, 2000)
    rms = cumulative_rms(f, 1 / np.sqrt(1 + (f / f0) ** 2))
    exact = np.sqrt(f0 * (np.arctan(f[-1] / f0) - np.arctan(f[:-20] / f0)))
    np.testing.assert_allclose(rms[:-20], exact, rtol=1e-5)


def test_violation_bands_edges_and_worst_factor():
    f = log_grid(0.1, 10, 41)
    # ratio = f on [0.1, 10]: violated above 1 Hz (a power law, so the log-log crossing
    # interpolation is exact), worst x10 at 10 Hz, the band reaching the grid's end.
    (band,) = violation_bands(f, f)
    assert band.start_hz == pytest.approx(1.0, rel=1e-12)
    assert band.stop_hz == 10 and band.worst_factor == pytest.approx(10)
    # two bands: ratio = 2 f^2 / (1 + f^4) ... above 1 only near f = 1; and a rising edge
    ratio = np.where(f < 3, 4 * f**2 / (1 + f**4), f / 3)
    bands = violation_bands(f, ratio)
    assert len(bands) == 2
    lo, hi = bands[0].start_hz, bands[0].stop_hz
    # 4 f^2 = 1 + f^4 -> f^2 = 2 -/+ sqrt 3: f = 0.5176, 1.9319 (to the grid's log-linear
    # interpolation between points 0.05 decades apart: 2 %)
    assert lo == pytest.approx(0.5176, rel=0.02) and hi == pytest.approx(1.9319, rel=0.02)
    assert bands[0].worst_factor == pytest.approx(2.0, rel=1e-3)
    assert bands[1].start_hz == pytest.approx(3.0, rel=0.06)
    assert violation_bands(f, np.full(41, 0.5)) == []


def test_noise_command_writes_budgets_and_summary(tmp_path):
    result = runner.invoke(app, ["noise", "--out", str(tmp_path),
                                 "--set", "noise.frequency_grid.points=300"])
    assert result.exit_code == 0, result.output
    for dof in ("x", "y", "z", "rx", "ry", "rz"):
        assert (tmp_path / f"noise_{dof}.png").stat().st_size > 0
    assert "tilt: Rayleigh waves" in result.output and "yaw: Love waves" in result.output
    for variant in ("ip30mhz", "ip20mhz"):
        with h5py.File(tmp_path / variant / "noise.h5", "r") as f:
            assert f.attrs["schema"] == "hamsas.noise" and f.attrs["schema_version"] == 1
            assert len(f["frequency_hz"]) == 300
            for dof in ("x", "rz"):
                d = f["budget"][dof]
                terms = sum(d["terms"][g][()] for g in d["terms"])
                np.testing.assert_allclose(terms, d["total"][()], rtol=1e-12)
                assert "units" in d["total"].attrs and "units" in d["cumulative_rms"].attrs
                assert d.attrs["rms"] == pytest.approx(d["cumulative_rms"][0])
            assert f["ground"]["x"].attrs["units"] == "m^2/Hz"
            assert f["ground"]["rx"].attrs["units"] == "rad^2/Hz"
        assert f"x    {variant}" in result.output


def test_noise_ip_freq_and_user_files(tmp_path, no_figure_pixels):
    site = tmp_path / "my_site.csv"
    site.write_text("# a flat site, 1e-8 m/rtHz\nfrequency_hz,flat_m_per_rthz\n"
                    "0.05,1e-8\n100,1e-8\n")
    req = tmp_path / "req.csv"
    req.write_text("frequency_hz,spec_m\n0.001,1e-3\n1000,1e-3\n")
    result = runner.invoke(app, ["noise", "--ip-freq", "0.02", "--ground", str(site),
                                 "--requirement", str(req), "--out", str(tmp_path / "o"),
                                 "--set", "noise.frequency_grid.points=200"])
    assert result.exit_code == 0, result.output
    assert (tmp_path / "o" / "ip20mhz" / "noise.h5").exists()
    assert not (tmp_path / "o" / "ip30mhz").exists()
    # a 1e-3 m/rtHz requirement is met everywhere
    # (the table's legend line names "VIOLATED in:"; the six DOF rows are what is judged)
    rows = [line for line in result.output.splitlines()
            if "met (" in line or "VIOLATED in " in line]
    assert len(rows) == 6 and all("met (" in row for row in rows), result.output
    with h5py.File(tmp_path / "o" / "ip20mhz" / "noise.h5", "r") as f:
        ground = f["ground"]["z"][()]
        grid = f["frequency_hz"][()]
    np.testing.assert_allclose(np.sqrt(ground[grid >= 0.1]), 1e-8, rtol=1e-12)


@pytest.mark.parametrize(
    ("content", "message"),
    [
        ("frequency_hz,x_m_per_rthz\n0.05,1e-9\n0.04,2e-9\n", "strictly increasing"),
        ("frequency_hz,x_m_per_rthz\n0.05,-1e-9\n100,2e-9\n", "an ASD > 0"),
        ("freq,x_m_per_rthz\n0.05,1e-9\n100,2e-9\n", "no column 'frequency_hz'"),
        ("frequency_hz,x_m_per_rthz\n0.5,1e-9\n100,2e-9\n", "expected them to cover"),
    ],
)
def test_noise_bad_ground_file_exit_2_one_line_nothing_written(tmp_path, content, message):
    site = tmp_path / "bad.csv"
    site.write_text(content)
    out = tmp_path / "o"
    result = runner.invoke(app, ["noise", "--ground", str(site), "--out", str(out)])
    assert result.exit_code == 2
    lines = result.output.strip().splitlines()
    assert len(lines) == 1 and message.replace("\\", "") in lines[0], result.output
    assert "Traceback" not in result.output
    assert not out.exists()


def test_config_data_files_resolve_beside_the_config_then_shipped(tmp_path, no_figure_pixels):
    # A user's config in another folder: its own site file found beside it, the rest
    # (NLNM, phase velocity, requirement) from the data shipped with hamsas.
    from hamsas_cli.config.parameters import baseline_path

    text = baseline_path().read_text().replace(
        "      - seismic/llo_ground_y_percentiles_2025-02.csv\n"
        "      - seismic/llo_ground_xyz_2023-12-11.csv\n",
        "      - here.csv\n")
    assert "here.csv" in text
    config = tmp_path / "mine.yaml"
    config.write_text(text)
    (tmp_path / "here.csv").write_text("frequency_hz,z_m_per_rthz\n0.05,2e-9\n100,2e-9\n")
    result = runner.invoke(app, [  # one variant: where a file is found is not per variant
        "noise", str(config), "--ip-freq", "0.03", "--out", str(tmp_path / "o"),
        "--set", "noise.frequency_grid.points=100"])
    assert result.exit_code == 0, result.output
    assert str(tmp_path / "here.csv") in result.output
    missing = runner.invoke(app, ["noise", str(config), "--out", str(tmp_path / "p"),
                                  "--set", "noise.requirement.file=absent.csv"])
    assert missing.exit_code == 2
    assert "noise.requirement.file = 'absent.csv': file not found" in missing.output
    assert not (tmp_path / "p").exists()
