"""The search of ``hamsas fit`` (issue 10, items 3-6): residual bands found on the whole
mask at once, a flat sensor gain as a measurement-chain element, tilt coupling with the
table's tilt stiffness free, and the forward model's dependency map reused.

Truths are built here (perturbed knobs, the element applied by hand), the fitter gets
the declared baseline and the data; seeds were fixed before the first run.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from hamsas_cli.config import load_config
from hamsas_cli.config.edits import updated, with_effects
from hamsas_cli.config.effects import SensorCalibration, TiltCoupling
from hamsas_cli.fit.effects import GAIN_RANGE, Effect
from hamsas_cli.fit.forward import Forward
from hamsas_cli.fit.knobs import Model, active_knobs
from hamsas_cli.fit.loop import fit_measurement
from hamsas_cli.fit.measurement import validate_measurement
from hamsas_cli.fit.modelfit import CandidateScore, FittedParameter, ModelFit
from hamsas_cli.fit.residuals import (
    FALSE_ALARM,
    SIGNIFICANCE,
    _describe,
    band_threshold,
    residual_bands,
)
from hamsas_cli.fit.sensor import measured_response
from hamsas_cli.fit.synth import NoiseModel, perturbed, synthesize
from hamsas_cli.fit.verdict import refusal
from hamsas_cli.units import DB_PER_NEPER


# --------------------------------------------------------------------------- residual bands
def test_bands_are_the_runs_of_significant_points_closer_than_the_running_mean():
    """400 points over 4 decades: the running mean spans w = 400 / 4 / 20 = 5 points.
    A step of 5 sigma over 20 points is ~11 standard errors (> 4.79, the threshold of 400
    points): one band over it. A step up then down: the running mean crosses zero at the
    turn, leaving 2 points below the threshold between significant ones (closer than w):
    still one band. 77 points on: another."""
    f = np.geomspace(0.01, 100, 400)
    sigma = np.full(len(f), 0.01)
    r = np.zeros(len(f), complex)
    r[100:120] = 0.05
    r[200:215] = 0.05
    r[215:223] = -0.05  # the mean over 212-216 and 213-217 is +-1 sigma: 2.2 < 4
    r[300:310] = -0.05j  # a phase step: its own band
    bands = residual_bands(f, r, sigma)
    assert len(bands) == 3, bands
    for band, (i, j) in zip(bands, [(100, 119), (200, 222), (300, 309)], strict=True):
        # the band covers the step, and the running mean (half-width 2) spreads it by at
        # most that much on each side
        assert f[i - 3] < band.start_hz <= f[i] and f[j] <= band.stop_hz < f[j + 3], band
    assert bands[0].magnitude_db > 0 and abs(bands[2].phase_deg) > 1
    assert residual_bands(f, np.zeros(len(f), complex), sigma) == []


def test_the_band_threshold_is_the_look_elsewhere_of_the_false_alarm_rate():
    """By hand: a running mean tried at each of n points, in magnitude and phase, either
    sign, is 4 n Gaussian tails; the threshold z solves 4 n Q(z) = FALSE_ALARM with
    Q(z) = erfc(z / sqrt 2) / 2. For 600 points, Q(z) = 0.00135 / 2400 = 5.6e-7: z = 4.87
    (tables of the normal tail). A handful of points keeps the floor of 4."""
    for n in (150, 600, 2000):
        z = band_threshold(n)
        chance = 4 * n * 0.5 * math.erfc(z / math.sqrt(2))
        assert chance == pytest.approx(FALSE_ALARM, rel=1e-6), (n, z)
    assert band_threshold(600) == pytest.approx(4.87, abs=0.01)
    assert band_threshold(8) == SIGNIFICANCE


def test_noise_alone_makes_a_band_no_more_often_than_the_false_alarm_rate():
    """Blind control b20276775_035 (x, 600 points, the fit at chi^2/nu 1.03) was called
    unexplained for a 4.8-sigma phase band at 62 Hz: under the fixed 4 sigma, noise alone
    makes a band in one measurement of 600 points in ~5 % of draws (the running mean is
    tried at every point). 3000 seeded noise-only residuals of 600 points, their standard
    errors those of a coherence falling from 0.99 to 0.9 across the band (as at the roll-off
    of a real measurement): the rate of a band that counts (not ``chance``) may not exceed
    FALSE_ALARM = 0.135 %, i.e. an expected at most 4.05; 12 or more would have a chance
    below 5e-4 (Poisson, mean 4.05), so the bound fails only if the threshold does. Bands
    above 4 sigma, still found (they tell the candidates where to look), are ~150 of the
    same draws."""
    rng = np.random.default_rng(20276775)
    f = np.geomspace(0.01, 100, 600)
    coherence = np.linspace(0.99, 0.9, len(f))
    sigma = np.sqrt((1 - coherence) / (2 * 10 * coherence))
    draws = 3000
    noise = sigma * (rng.standard_normal((draws, len(f)))
                     + 1j * rng.standard_normal((draws, len(f))))
    bands = [residual_bands(f, r, sigma) for r in noise]  # a few ms each
    assert sum(any(not b.chance for b in found) for found in bands) < 12
    assert sum(bool(found) for found in bands) > 60  # found, and marked


def test_a_band_of_one_point_is_not_given_a_q():
    """A band one point wide has no width to read a Q from (it printed Q ~ 1.2e+10, blind
    case b2024_028): it is a narrow feature at the frequency resolution."""
    f = np.geomspace(0.01, 100, 400)
    r = np.zeros(len(f), complex)
    one = _describe(f, 150, 150, 150, np.array([0.18]), r, [])
    assert one.startswith("narrow feature near") and "Q ~" not in one
    wide = _describe(f, 150, 160, 155, np.full(11, 0.18), r, [])
    q = f[155] / (f[160] - f[150])  # 0.75 for 10 steps of 2.3 %: a wide hump
    assert f"Q ~ {q:.2g}" in wide


# --------------------------------------------------------------------------- flat gain
def _gain_data(baseline, dof, gain, seed):
    """Data as a sensor with a flat calibration error reads them: g x (perturbed truth),
    the noise of the true response (the gain scales the reading, not its scatter)."""
    rng = np.random.default_rng(seed)
    true, f_ip, _ = perturbed(baseline, 0.03, dof, rng, 0.1)
    f = np.geomspace(0.01, 100, 400)
    m = synthesize(true, f_ip, f, dof, NoiseModel(), rng)
    data = validate_measurement(f, gain * m.values, m.coherence, dof, "gain", averages=None)
    return data, gain * measured_response(true, f_ip, f, dof)


@pytest.mark.parametrize(("dof", "gain", "seed"), [("x", 1.07, 6), ("z", 0.95, 7)])
def test_a_flat_sensor_gain_is_named_and_measured(baseline, dof, gain, seed):
    data, truth = _gain_data(baseline, dof, gain, seed)
    result = fit_measurement(Model(baseline, 0.03), data)
    assert result.verdict == "effect_found", result.reason
    assert result.effects == (f"sensor_gain({dof})",), result.reason
    fitted = next(p for p in result.final.parameters if p.name == "sensor_gain.gain")
    # Four of its standard uncertainties (from the whole fit's Jacobian, ~0.2 %): a
    # Gaussian estimate falls outside with a chance of 6e-5.
    assert abs(fitted.value - gain) < 4 * fitted.uncertainty, fitted
    # At the noise: within 10 % of the error the true reading scores on the same data.
    w = 1 / result.sigma**2
    true_db = math.sqrt(np.sum(w * (DB_PER_NEPER * np.log(np.abs(data.values / truth))) ** 2)
                        / np.sum(w))
    # Visible: the declared model, refitted, is not at the noise (above its first mode a
    # knob absorbs the gain, so the error alone may be only 1.4x the noise, as in z).
    assert not result.baseline.consistent_with_noise
    assert result.final.error_db < 1.10 * true_db, (result.final.error_db, true_db)


def test_an_implausible_gain_is_refused(baseline):
    """A factor 3 is a wrong channel or unit, not a calibration: refused by its value, even
    with a large BIC gain (the limits are GAIN_RANGE, 0.5-2)."""
    model = ModelFit("baseline", (), Model(baseline, 0.03), (), np.zeros(3), np.zeros(3), 600.0, 7,
                     650.0, 614.0, 0.5, 3.0, 2.0, False, ())

    def score(g):
        gain = Effect("sensor_gain", "x")
        p = FittedParameter("sensor_gain.gain", g, 0.001, "1", 1.0, *GAIN_RANGE, gain, "gain")
        fit = ModelFit("sensor_gain(x)", (gain,), Model(baseline, 0.03), (p,),
                       np.zeros(3), np.zeros(3), 100.0, 8, 110.0, 106.0, 0.2, 1.0, 1.0, True,
                       ())
        return CandidateScore(1, gain, fit, 500.0, True)

    f = np.geomspace(0.01, 100, 50)

    assert refusal(score(1.07), model, f) == ""
    assert "outside 0.5-2" in refusal(score(3.0), model, f)
    assert "outside 0.5-2" in refusal(score(0.4), model, f)


# --------------------------------------------------------------------------- tilt
def test_tilt_is_found_when_the_table_tilts_more_easily_than_declared(baseline):
    """The tilt's size is g h M / K below the tilt mode, K the table's pitch stiffness from
    the GAS vertical springs: a knob of no horizontal baseline. Truth: those springs 0.6x
    the declared frequency (K 0.36x) with Q 1.4x, h = -0.3 mm. The element frees them
    and must reach the noise; before, the fit named nothing (unexplained, 2.6 dB left)."""
    rng = np.random.default_rng(14)
    true, f_ip, _ = perturbed(baseline, 0.03, "x", rng, 0.1)
    v = baseline.gas.vertical
    true = updated(true, {"gas.vertical.frequency_hz": 0.6 * v.frequency_hz,
                          "gas.vertical.damping.quality_factor": 1.4 * v.damping.quality_factor})
    true = with_effects(true, tilt_coupling=TiltCoupling(height_m=-3e-4))
    f = np.geomspace(0.01, 100, 400)
    data = synthesize(true, f_ip, f, "x", NoiseModel(), rng)
    result = fit_measurement(Model(baseline, 0.03), data)
    assert result.effects == ("tilt_coupling",), result.reason
    r = np.log(data.values / measured_response(true, f_ip, f, "x"))
    w = 1 / result.sigma**2
    true_db = math.sqrt(np.sum(w * (DB_PER_NEPER * r.real) ** 2) / np.sum(w))
    assert result.final.error_db < 1.10 * true_db, (result.final.error_db, true_db)
    fitted = {p.name: p for p in result.final.parameters}
    h = fitted["tilt_coupling.height_m"]
    # h and K are found together (their ratio sets the low-frequency gain, the tilt mode
    # sets K): each within 5 of its standard uncertainties.
    assert abs(h.value + 3e-4) < 5 * h.uncertainty, h
    k = fitted["tilt_coupling.gas.vertical.frequency_hz"]
    assert abs(k.value - 0.6 * v.frequency_hz) < 5 * k.uncertainty, k


def test_a_calibration_and_a_tilt_are_found_together_and_both_reported(baseline):
    """Two effects on one low-frequency residual: a sensor corner of 0.147 Hz, Q 1.14 read
    as the nominal 0.2 Hz, 0.707, and a tilt of h = 0.47 mm (blind case b2024_042's
    values). Round 1 takes the calibration, which also absorbs part of the tilt; round 2
    held its corner there and ended unexplained at 1 dB. Now both are refitted together:
    the noise is reached and both effects' parameters are reported, each within 5 of its
    standard uncertainties of the truth."""
    rng = np.random.default_rng(42)
    true, f_ip, _ = perturbed(baseline, 0.03, "x", rng, 0.1)
    true = with_effects(true, tilt_coupling=TiltCoupling(height_m=4.7e-4),
                        sensor_calibration=[SensorCalibration(
                            dof="x", frequency_hz=0.147, quality_factor=1.14)])
    f = np.geomspace(0.01, 100, 400)
    data = synthesize(true, f_ip, f, "x", NoiseModel(), rng)
    result = fit_measurement(Model(baseline, 0.03), data)
    assert result.verdict == "effect_found", result.reason
    assert {e.split("(")[0] for e in result.effects} == {"sensor_calibration",
                                                          "tilt_coupling"}
    fitted = {p.name: p for p in result.final.parameters}
    for name, truth in (("sensor_calibration.frequency_hz", 0.147),
                        ("sensor_calibration.quality_factor", 1.14),
                        ("tilt_coupling.height_m", 4.7e-4)):
        assert abs(fitted[name].value - truth) < 5 * fitted[name].uncertainty, fitted[name]


def _tilted_x(height_m: float):
    """x data of an isolator off its declared values (seed 3, spread 0.1), springs
    ``height_m`` below the table's centre of mass, 150 points over 0.01-100 Hz."""
    params = load_config()
    rng = np.random.default_rng(3)
    true, f_ip, _ = perturbed(params, 0.03, "x", rng, 0.1)
    if height_m:
        true = with_effects(true, tilt_coupling=TiltCoupling(height_m=height_m))
    f = np.geomspace(0.01, 100, 150)
    return params, synthesize(true, f_ip, f, "x", NoiseModel(), rng, "x.csv")


def test_a_tilt_a_changed_form_took_part_of_is_found_from_the_declared_forms():
    """A 2 mm tilt: the forms chosen before any effect take a mixed IP loss, which absorbs
    part of it, and the rounds from there claim a shelf and end off the noise (1.6 dB,
    the forms-first way alone). The rounds from the declared forms
    (``loop.reformed_both_ways``) name the tilt and reach the noise (0.2 dB), its height
    within 5 of its standard uncertainties."""
    params, data = _tilted_x(2e-3)
    said: list[str] = []
    result = fit_measurement(Model(params, 0.03), data, max_effects=1, progress=said.append)
    assert "the rounds again from the declared forms" in said, said
    assert result.effects == ("tilt_coupling",), result.reason
    assert result.final.consistent_with_noise, result.reason
    h = next(p for p in result.final.parameters if p.name == "tilt_coupling.height_m")
    assert abs(h.value - 2e-3) < 5 * h.uncertainty, h


def test_clean_data_of_that_isolator_take_no_second_way_and_name_nothing():
    params, clean = _tilted_x(0.0)
    said: list[str] = []
    result = fit_measurement(Model(params, 0.03), clean, max_effects=1, progress=said.append)
    assert result.verdict == "no_missing_effect" and result.effects == (), result.reason
    assert "the rounds again from the declared forms" not in said, said


# --------------------------------------------------------------------------- forward model
def test_a_second_forward_of_the_same_structure_reuses_the_dependencies(baseline):
    """Named parameters: the second instance knows which parts each one changes without
    rebuilding every part, and its Jacobian is the same as a fresh measurement's."""
    dof = "x"
    knobs = [k.name for k in active_knobs(baseline, dof)]
    origin = np.log([Model(baseline, 0.03).knob(k) for k in knobs])

    def build(x):
        return Model(baseline, 0.03).with_knobs(dict(zip(knobs, np.exp(origin + 0.3 * x).tolist(),
                                                  strict=True)))

    f = np.geomspace(0.01, 100, 200)
    x = np.linspace(-0.2, 0.2, len(knobs))
    upper = np.full(len(knobs), 10.0)
    first = Forward(f, dof, build, np.zeros(len(knobs)), knobs)
    first.log_jacobian(np.zeros(len(knobs)), upper)
    second = Forward(f, dof, build, np.zeros(len(knobs)), knobs)
    assert second.matrices._measured and not all(d.all() for d in second.depends)
    fresh = Forward(f, dof, build, np.zeros(len(knobs)))  # no names: measured anew
    np.testing.assert_array_equal(second.log_jacobian(x, upper), fresh.log_jacobian(x, upper))
    assert [d.tolist() for d in second.depends] == [d.tolist() for d in fresh.depends]
