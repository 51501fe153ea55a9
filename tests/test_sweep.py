"""hamsas sweep: grids, the batched solve, features against the single-model budget."""

from __future__ import annotations

import h5py
import numpy as np
import pytest
from typer.testing import CliRunner

from hamsas_cli.cli.app import app
from hamsas_cli.config.parameters import baseline_path
from hamsas_cli.errors import ConfigError
from hamsas_cli.model.assembly import assemble
from hamsas_cli.noise.budget import noise_budget
from hamsas_cli.noise.ground import load_noise_inputs
from hamsas_cli.solve.transmissibility import log_grid, transmissibility
from hamsas_cli.studies.sweep import (
    batch_transmissibility,
    configure,
    features,
    grid_points,
    parse_axis,
)


def test_axes_and_product_grid():
    np.testing.assert_allclose(parse_axis("ip.frequency_hz=0.01:0.05:5").values,
                               [0.01, 0.02, 0.03, 0.04, 0.05])
    np.testing.assert_allclose(parse_axis("a=log:1:100:3").values, [1, 10, 100])
    np.testing.assert_allclose(parse_axis("a=3,1,2").values, [3, 1, 2])
    grid = grid_points([parse_axis("a=1,2"), parse_axis("b=10,20,30")])
    assert grid.shape == (6, 2) and grid[0].tolist() == [1, 10] and grid[1].tolist() == [1, 20]
    for bad in ("a", "a=1:2", "a=log:0:1:3", "a=1:2:0", "a=x,y", "a=1:2:nan"):
        with pytest.raises(ConfigError):
            parse_axis(bad)


def test_batched_solve_equals_one_model_at_a_time(baseline):
    f = log_grid(0.01, 40, 300)
    axes = [parse_axis("ip_frequency_hz=0.02,0.03"),
            parse_axis("gas.horizontal.damping.quality_factor=5,30")]
    configured = [configure(baseline, axes, p, "test") for p in grid_points(axes)]
    models = [assemble(p, f_ip) for p, f_ip in configured]
    batch = batch_transmissibility(models, f)
    for model, t in zip(models, batch, strict=True):
        # Two solves of the same matrices: rounding only, measured per table DOF against
        # that row's largest |T| (the batched solver takes all coordinates as one group, so
        # the symmetric model's exact-zero couplings come out at ~1e-11 of the row).
        direct = transmissibility(model, f, solver="direct").values
        scale = np.abs(direct).max(axis=(0, 2))[None, :, None]
        assert np.max(np.abs(t - direct) / scale) < 1e-9
    assert configured[3][0].gas.horizontal.damping.quality_factor == 30
    assert configured[3][1] == 0.03


def test_features_match_the_noise_budget(baseline):
    g = baseline.noise.frequency_grid
    f = log_grid(g.fmin_hz, g.fmax_hz, 400)
    inputs = load_noise_inputs(baseline.noise, baseline_path(), f)
    t = transmissibility(assemble(baseline, 0.03), f).values
    feats = features(f, t[None], inputs.ground_asd, inputs.requirement_asd, 1.0)
    budget = noise_budget(f, t, inputs.ground_asd, inputs.requirement_asd, 1.0)
    for i, dof in enumerate(("x", "y", "z", "rx", "ry", "rz")):
        assert feats["min_margin"][0, i] == pytest.approx(budget[dof].margin.min(), rel=1e-12)
        assert feats["rms_m_or_rad"][0, i] == pytest.approx(budget[dof].cumulative_rms[0],
                                                            rel=1e-12)
    k = np.argmin(np.abs(np.log(f / 10)))
    assert feats["t_x_10hz_db"][0] == pytest.approx(20 * np.log10(abs(t[k, 0, 0])))
    assert feats["max_cross_coupling_db"][0] < -200  # symmetric: zero up to rounding


def test_sweep_command(tmp_path):
    runner = CliRunner()
    result = runner.invoke(app, ["sweep", "--set", "ip.frequency_hz=0.02:0.04:3",
                                 "--fix", "noise.frequency_grid.points=200",
                                 "--out", str(tmp_path)])
    assert result.exit_code == 0, result.output
    with h5py.File(tmp_path / "sweep.h5", "r") as h:
        assert h.attrs["schema"] == "hamsas.sweep"
        np.testing.assert_allclose(h["points"][:, 0], [0.02, 0.03, 0.04])
        assert h["features/min_margin"].shape == (3, 6)
        margin_x = h["features/min_margin_x_0.8_1.5hz"][()]
    assert margin_x[0] > margin_x[1] > margin_x[2]  # a softer IP isolates 1.2 Hz better
    assert (tmp_path / "sweep_margin.png").stat().st_size > 0
    bad = runner.invoke(app, ["sweep", "--set", "ip.frequency_hz=0.02:0.04",
                              "--out", str(tmp_path / "b")])
    assert bad.exit_code == 2 and "expected KEY=start:stop:n" in bad.output
    assert not (tmp_path / "b").exists()
