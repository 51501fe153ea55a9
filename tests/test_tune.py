"""The IP counterweight notch (hamsas tune) against its closed form."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from conftest import LOSSLESS, variant
from typer.testing import CliRunner

from hamsas_cli.cli.app import app
from hamsas_cli.config.parameters import baseline_path, load_config, with_ip_variants
from hamsas_cli.errors import ModelError
from hamsas_cli.model.assembly import assemble
from hamsas_cli.solve.transmissibility import transmissibility
from hamsas_cli.studies.tune import (
    TuneReport,
    counterweight_for_notch,
    ip_notch_hz,
    optimise_counterweight,
    tune_study,
    tune_to_mode,
)

runner = CliRunner()


def test_counterweight_mass_for_a_notch_by_hand(baseline):
    # omega_ip^2 (A0 + 4 m delta^2) + omega_n^2 (B0 + 4 m delta (1 - delta)) = 0 with the
    # baseline A0 = 1158.28 kg, B0 = 1.4445 kg (docs/model.md) and the counterweight at
    # d = -0.1 m on L = 0.685 m. 5 significant digits in A0, B0: rel 1e-4.
    f_ip, f_n = 0.03, 2.0
    delta = -0.1 / 0.685
    a0, b0 = 1158.28, 1.4445
    m = -((f_ip**2) * a0 + f_n**2 * b0) / (4 * (f_ip**2 * delta**2
                                                + f_n**2 * delta * (1 - delta)))
    tuned = counterweight_for_notch(baseline, f_ip, f_n)
    assert tuned.ip.counterweight.mass_kg == pytest.approx(m, rel=1e-4)
    assert ip_notch_hz(tuned, f_ip) == pytest.approx(f_n, rel=1e-10)
    assert ip_notch_hz(baseline, f_ip) is None  # B > 0 without a counterweight


def test_lossless_full_model_has_a_zero_at_the_notch(baseline):
    # The ground force on the leg tops vanishes at omega^2 = k/|B| whatever they carry, so
    # the full 12-DOF x transmissibility is zero there (up to rounding: 1e-10 of the
    # untuned value, with |T| ~ 1e-4 at 2 Hz). 2 Hz is away from every mode.
    lossless = variant(baseline, *LOSSLESS)
    tuned = counterweight_for_notch(lossless, 0.03, 2.0)
    f = np.array([2.0])
    before = abs(transmissibility(assemble(lossless, 0.03), f).element("x")[0])
    after = abs(transmissibility(assemble(tuned, 0.03), f).element("x")[0])
    assert after < 1e-10 * before
    # and the zero is a local minimum of |T| in frequency
    around = transmissibility(assemble(tuned, 0.03), np.array([1.98, 2.02])).element("x")
    assert np.all(np.abs(around) > 1e3 * after)


def test_position_free_tuning_and_bounds(baseline):
    by_position = variant(baseline, "ip.counterweight.free=position",
                          "ip.counterweight.mass_kg=4.0")
    tuned = counterweight_for_notch(by_position, 0.03, 1.5)
    assert -0.3 <= tuned.ip.counterweight.position_m < 0
    assert tuned.ip.counterweight.mass_kg == 4.0
    assert ip_notch_hz(tuned, 0.03) == pytest.approx(1.5, rel=1e-10)
    with pytest.raises(ModelError, match="massless"):
        counterweight_for_notch(variant(baseline, "ip.counterweight.free=position"), 0.03, 1.5)
    with pytest.raises(ModelError, match="max_mass_kg"):
        counterweight_for_notch(variant(baseline, "ip.counterweight.max_mass_kg=0.5"), 0.03,
                                1.2)


def test_tune_to_mode_converges_on_the_tuned_systems_mode(baseline):
    tuning = tune_to_mode(baseline, 0.03)
    from hamsas_cli.studies.tune import coupled_horizontal_mode_hz

    mode = coupled_horizontal_mode_hz(tuning.params, 0.03)
    assert ip_notch_hz(tuning.params, 0.03) == pytest.approx(mode, rel=1e-9)
    assert 1.1 < mode < 1.2  # the note's ~1.2 Hz mode, 0.54 Hz x sqrt(906/196) = 1.16 Hz
    # The remedy works: |T_x| at the coupled mode drops by more than 10 dB.
    f = np.array([mode])
    before = abs(transmissibility(assemble(baseline, 0.03), f).element("x")[0])
    after = abs(transmissibility(assemble(tuning.params, 0.03), f).element("x")[0])
    assert 20 * math.log10(before / after) > 10


def test_optimiser_finds_the_notch_when_the_objective_is_the_notch_depth(baseline):
    # Minimising |T_x(2 Hz)| of the lossless model must land on the closed-form mass.
    lossless = variant(baseline, *LOSSLESS)
    f = np.array([2.0])

    def depth(p):
        return abs(transmissibility(assemble(p, 0.03), f).element("x")[0])

    best, _ = optimise_counterweight(lossless, depth)
    expected = counterweight_for_notch(lossless, 0.03, 2.0).ip.counterweight.mass_kg
    assert best.ip.counterweight.mass_kg == pytest.approx(expected, rel=1e-4)


def test_tune_command_writes_a_loadable_tuned_config(tmp_path, no_figure_pixels):
    result = runner.invoke(app, ["tune", "--ip-freq", "0.03", "--notch-at", "1.3",
                                 "--out", str(tmp_path),
                                 "--set", "noise.frequency_grid.points=200"])
    assert result.exit_code == 0, result.output
    tuned = load_config(tmp_path / "ip30mhz" / "tuned.yaml")
    assert ip_notch_hz(tuned, 0.03) == pytest.approx(1.3, rel=1e-9)
    assert (tmp_path / "ip30mhz" / "tune.json").stat().st_size > 0
    assert "mass +1%" in result.output
    bad = runner.invoke(app, ["tune", "--notch-at", "soon", "--out", str(tmp_path / "b")])
    assert bad.exit_code == 2 and "expected 'gas-horizontal' or a frequency" in bad.output
    assert not (tmp_path / "b").exists()


def test_tune_optimise_improves_its_objective(tmp_path, no_figure_pixels):
    result = runner.invoke(app, ["tune", "--ip-freq", "0.03", "--optimise", "x",
                                 "--band", "0.5", "40", "--out", str(tmp_path),
                                 "--set", "noise.frequency_grid.points=300",
                                 "--set", "gas.horizontal.damping.quality_factor=100"])
    assert result.exit_code == 0, result.output
    import json

    report = json.loads((tmp_path / "ip30mhz" / "tune.json").read_text())
    # with Q_h = 100 the worst violation in 0.5-40 Hz is the 1.16 Hz peak (margin 0.34), so
    # minimising it must raise the 0.8-1.5 Hz margin (mass 0, the start, is in the range)
    assert report["after"]["min_margin_x_0.8_1.5hz"] > report["before"]["min_margin_x_0.8_1.5hz"]
    assert 0 <= report["value"] <= 10.0


def test_tune_study_report_is_frozen_and_matches_the_closed_form(baseline):
    # The notch at 2 Hz of the 30 mHz IP: the counterweight mass of
    # test_counterweight_mass_for_a_notch_by_hand (rel 1e-4), and |T_x| before at the
    # untuned mode as an independent solve gives it.
    params = with_ip_variants(variant(baseline, "noise.frequency_grid.points=200"), [0.03])
    report = tune_study(params, baseline_path(), notch_hz=2.0)
    assert isinstance(report, TuneReport) and len(report.variants) == 1
    v = report.variants[0]
    with pytest.raises(dataclasses.FrozenInstanceError):
        v.value = 0.0
    with pytest.raises(dataclasses.FrozenInstanceError):
        report.variants = ()
    delta = -0.1 / 0.685
    a0, b0 = 1158.28, 1.4445
    m = -((0.03**2) * a0 + 2.0**2 * b0) / (4 * (0.03**2 * delta**2
                                                + 2.0**2 * delta * (1 - delta)))
    assert v.method == "notch" and v.free == "mass" and v.unit == "kg"
    assert v.value == pytest.approx(m, rel=1e-4)
    assert v.notch_hz == pytest.approx(2.0, rel=1e-10)
    t_mode = transmissibility(assemble(baseline, 0.03), np.array([v.coupled_mode_hz_before]))
    assert v.before.t_x_at_mode_db == pytest.approx(
        20 * math.log10(abs(t_mode.element("x")[0])), rel=1e-9)
    assert [c.counterweight_value for c in v.mistuned] == pytest.approx(
        [0.99 * v.value, 1.01 * v.value], rel=1e-12)
