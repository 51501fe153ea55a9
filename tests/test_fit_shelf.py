"""A calibration error of shelf form (issue 17 item 5): the readout factor's limits, its
element, its candidates, its fit and a fitted.yaml that carries it.

The factor (docs/fitting.md, "Shelf") is ``n`` stages ``(g^(1/n) + i x) / (1 + i x)``,
``x = f / f_c``; every expected value below is worked out by hand from that formula.
Truths are built here (perturbed knobs, the element added), the fitter gets the declared
baseline and the data; seeds were fixed before the first run.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from typer.testing import CliRunner

from hamsas_cli.cli.app import app
from hamsas_cli.config.edits import with_effects
from hamsas_cli.config.effects import SensorShelf
from hamsas_cli.config.parameters import load_config
from hamsas_cli.errors import ConfigError
from hamsas_cli.fit.candidate import within_schema
from hamsas_cli.fit.candidates import candidates
from hamsas_cli.fit.effects import Effect
from hamsas_cli.fit.knobs import Model
from hamsas_cli.fit.loop import fit_measurement
from hamsas_cli.fit.readout_candidates import SHELF_CORNER_HZ
from hamsas_cli.fit.sensor import measured_response, readout_chain, shelf
from hamsas_cli.fit.synth import NoiseModel, perturbed, synthesize

runner = CliRunner()


# --------------------------------------------------------------------------- the factor
@pytest.mark.parametrize("order", [1, 2])
@pytest.mark.parametrize("g", [0.3, 0.7, 2.5])
def test_the_shelf_is_its_low_gain_at_dc_and_one_far_above_the_corner(order, g):
    """f -> 0: each stage tends to g^(1/n), n of them to g; f >> f_c: each to 1. The next
    terms are ~ x (1 - g^(1/n)) / g^(1/n) at x = 1e-7 and ~ (g^(1/n) - 1) / x at x = 1e7:
    at most 1e-6 for these g, hence rel=1e-5."""
    h = shelf(np.array([2e-8, 2e6]), order, g, 0.2)
    assert h[0] == pytest.approx(g, rel=1e-5)
    assert h[1] == pytest.approx(1.0, rel=1e-5)


@pytest.mark.parametrize("g", [0.25, 0.6, 3.0])
def test_at_the_corner_one_stage_is_the_rms_of_its_levels_and_two_their_mean(g):
    """x = 1: one stage is |g + i| / |1 + i| = sqrt((g^2 + 1) / 2); two stages are
    (|sqrt(g) + i| / sqrt(2))^2 = (g + 1) / 2. Exact up to rounding."""
    assert abs(shelf(np.array([1.5]), 1, g, 1.5)[0]) == pytest.approx(
        math.sqrt((g**2 + 1) / 2), rel=1e-12)
    assert abs(shelf(np.array([1.5]), 2, g, 1.5)[0]) == pytest.approx((g + 1) / 2, rel=1e-12)


def test_a_deficit_leads_and_an_excess_lags():
    """One stage's phase is atan(x / g) - atan(x), largest at x = sqrt(g), where
    sin(phase) = (1 - g) / (1 + g) (a lead network): g = 1/3 leads by 30 deg at
    f_c / sqrt(3); g = 3 lags by 30 deg at sqrt(3) f_c (e^{+i omega t}: a lead is a
    positive phase). Two stages of g = 1/9 are two of g^(1/2) = 1/3: 60 deg."""
    fc = 0.1
    lead = shelf(np.array([fc / math.sqrt(3)]), 1, 1 / 3, fc)[0]
    lag = shelf(np.array([fc * math.sqrt(3)]), 1, 3.0, fc)[0]
    assert math.degrees(np.angle(lead)) == pytest.approx(30.0, rel=1e-12)
    assert math.degrees(np.angle(lag)) == pytest.approx(-30.0, rel=1e-12)
    two = shelf(np.array([fc / math.sqrt(3)]), 2, 1 / 9, fc)[0]
    assert math.degrees(np.angle(two)) == pytest.approx(60.0, rel=1e-12)
    # and it is the peak: the phase a little either side is smaller
    near = shelf(fc / math.sqrt(3) * np.array([0.9, 1.1]), 1, 1 / 3, fc)
    assert np.all(np.degrees(np.angle(near)) < 30.0)


def test_the_readout_chain_applies_it_to_its_dof_only(baseline):
    f = np.geomspace(0.01, 100, 50)
    element = SensorShelf(dof="x", order=2, low_gain=0.7, corner_hz=0.1)
    p = with_effects(baseline, sensor_shelf=[element])
    np.testing.assert_allclose(readout_chain(p, f, "x"), shelf(f, 2, 0.7, 0.1), rtol=1e-14)
    np.testing.assert_allclose(readout_chain(p, f, "y"), 1.0)
    # The plant is untouched: the measurement is the plain one times the factor (the
    # effects path sums the same terms in another order: rounding only).
    np.testing.assert_allclose(measured_response(p, 0.03, f, "x"),
                               measured_response(baseline, 0.03, f, "x") * shelf(f, 2, 0.7, 0.1),
                               rtol=1e-12)


# --------------------------------------------------------------------------- the element
@pytest.mark.parametrize("entry, expected", [
    ("{dof: x, order: 2, low_gain: 10.0, corner_hz: 0.1}", "low_gain = 10.0: expected a number "
     "from 0.2 to 5"),
    ("{dof: x, order: 3, low_gain: 0.7, corner_hz: 0.1}", "order"),
    ("{dof: x, order: 1, low_gain: 0.7, corner_hz: 1.0e+5}", "from 0.0001 to 10000"),
    ("{dof: x, order: 1, low_gain: -0.5, corner_hz: 0.1}", "greater than 0"),
])
def test_a_shelf_outside_its_range_is_one_line(tmp_path, entry, expected):
    path = tmp_path / "shelf.yaml"
    path.write_text(f"extends: baseline\nname: shelf\neffects:\n  sensor_shelf: [{entry}]\n")
    with pytest.raises(ConfigError) as info:
        load_config(path)
    message = str(info.value)
    assert "\n" not in message and "effects.sensor_shelf.0" in message, message
    assert expected in message, message


# --------------------------------------------------------------------------- candidates
def test_the_candidates_are_two_orders_once_per_dof_with_the_corner_in_the_band(baseline):
    found = [c for c in candidates(baseline, "z", (), 100.0, f_min_hz=0.01)
             if c.effect.kind == "sensor_shelf"]
    assert [c.effect for c in found] == [Effect("sensor_shelf", "z", 1),
                                         Effect("sensor_shelf", "z", 2)]
    assert [c.label for c in found] == ["sensor_shelf(z, 1 pole)", "sensor_shelf(z, 2 poles)"]
    for c in found:
        assert within_schema(c) is c  # its own ranges lie inside the element's
        corner = next(k for k in c.knobs if k.name == "corner_hz")
        # 10 Hz caps a band to 100 Hz; the band's 10 mHz bottom is above 1 mHz
        assert (corner.lower, corner.upper) == (0.01, SHELF_CORNER_HZ[1])
        for start in c.starts:
            assert corner.lower < start["corner_hz"] < corner.upper
    narrow = [c for c in candidates(baseline, "z", (), 2.0, f_min_hz=1e-4)
              if c.effect.kind == "sensor_shelf"]
    assert {(k.lower, k.upper) for c in narrow for k in c.knobs if k.name == "corner_hz"} == {
        (SHELF_CORNER_HZ[0], 2.0)}
    have = with_effects(baseline, sensor_shelf=[SensorShelf(dof="z", order=1, low_gain=0.8,
                                                            corner_hz=0.1)])
    assert not [c for c in candidates(have, "z") if c.effect.kind == "sensor_shelf"]
    assert [c for c in candidates(have, "x") if c.effect.kind == "sensor_shelf"]


# --------------------------------------------------------------------------- the fit
def _data(baseline, dof, seed, element=None):
    rng = np.random.default_rng(seed)
    true, f_ip, _ = perturbed(baseline, 0.03, dof, rng, 0.1)
    if element is not None:
        true = with_effects(true, sensor_shelf=[element])
    return synthesize(true, f_ip, np.geomspace(0.01, 100, 300), dof, NoiseModel(), rng)


def test_a_shelf_is_named_and_measured(baseline):
    """A two-stage shelf 60 % short below 0.5 Hz on z. Deep enough for the data to tell
    the order: the best one-stage shelf differs from it by up to 0.17 dB and 1.4 deg in
    the transition (docs/fitting.md, "Shelf"), against 0.2 dB and 1 deg of noise a point
    over ~100 points. Level and corner each within 4 of their standard uncertainties (a
    Gaussian estimate falls outside with a chance of 6e-5)."""
    truth = SensorShelf(dof="z", order=2, low_gain=0.4, corner_hz=0.5)
    result = fit_measurement(Model(baseline, 0.03), _data(baseline, "z", 7, truth))
    assert result.verdict == "effect_found", result.reason
    assert result.effects == ("sensor_shelf(z, 2 poles)",), result.reason
    fitted = {p.name: p for p in result.final.parameters}
    for name, value in (("low_gain", 0.4), ("corner_hz", 0.5)):
        p = fitted[f"sensor_shelf.{name}"]
        assert abs(p.value - value) < 4 * p.uncertainty, p


@pytest.mark.parametrize("dof, seed", [("z", 4), ("rx", 9)])
def test_a_clean_measurement_claims_no_shelf(baseline, dof, seed):
    result = fit_measurement(Model(baseline, 0.03), _data(baseline, dof, seed))
    assert result.verdict == "no_missing_effect", result.reason
    assert not any(e.startswith("sensor_shelf") for e in result.effects)


# --------------------------------------------------------------------------- fitted.yaml
def test_a_fitted_config_with_a_shelf_loads_in_every_command(tmp_path, no_figure_pixels):
    """``synth --effect sensor_shelf`` (two stages, 30 % short below 0.1 Hz), fitted; the
    fitted.yaml carries the element, and the solve commands, which leave the readout out,
    run on it."""
    data = tmp_path / "shelf.csv"
    r = runner.invoke(app, ["synth", "--dof", "z", "--effect", "sensor_shelf", "--seed", "2",
                            "--points", "200", "-o", str(data)])
    assert r.exit_code == 0, r.output
    out = tmp_path / "fit"
    r = runner.invoke(app, ["fit", str(data), "--dof", "z", "--out", str(out)])
    assert r.exit_code == 0, r.output
    fitted = load_config(out / "fitted.yaml")
    assert fitted.effects is not None and len(fitted.effects.sensor_shelf) == 1, r.output
    assert fitted.effects.sensor_shelf[0].dof == "z"
    for command in (["modes"], ["derived"],
                    ["transmissibility", "--points", "20", "--out", str(tmp_path / "t")],
                    ["noise", "--out", str(tmp_path / "n")],
                    ["statespace", "--output", str(tmp_path / "ss.h5")]):
        r = runner.invoke(app, [command[0], str(out / "fitted.yaml"), *command[1:]])
        assert r.exit_code == 0, (command, r.output)
