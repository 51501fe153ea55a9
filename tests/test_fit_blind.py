"""Blind tests of ``hamsas fit``: data with an effect the fitter is not told about.

The truth (perturbed knobs, the effect and its values) lives only in these tests. The
fitter gets the declared baseline model and the CSV text of the synthetic measurement,
nothing else: it must name the effect and bring the error to the noise level, i.e. to
what the true model itself scores on the same noisy data. Control cases (no effect) must
add nothing. Grids, bands and noise levels differ from the defaults (600 points,
0.01-100 Hz, 0.2 dB / 1 deg) case by case. Seeds were fixed before the first run.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pytest

from hamsas_cli.config.edits import cross_coupled, hysteretic, with_effects
from hamsas_cli.config.effects import (
    EffectDamping,
    InternalResonance,
    LittlePendulumVertical,
    SensorCalibration,
    TiltCoupling,
)
from hamsas_cli.fit.knobs import Model
from hamsas_cli.fit.loop import fit_measurement
from hamsas_cli.fit.measurement import Measurement
from hamsas_cli.fit.residuals import residual_bands
from hamsas_cli.fit.sensor import measured_response
from hamsas_cli.fit.synth import NoiseModel, perturbed, synthesize, with_default_effect
from hamsas_cli.io.measured import format_csv, parse_csv
from hamsas_cli.units import DB_PER_NEPER


@dataclass(frozen=True)
class Case:
    dof: str
    effects: tuple[str, ...]  # the undeclared effects in the data, () for a control
    seed: int
    band_hz: tuple[float, float]
    points: int
    noise: NoiseModel
    coherence: bool = True
    visible: float = 1.5  # the declared model's error must exceed this times the noise


def _with_effect(true, dof, effect):
    """The attenuator with one undeclared effect (test-only values)."""
    if effect == "hysteretic_damping":
        return hysteretic(true, "gas.vertical" if dof in ("z", "rx", "ry") else "gas.horizontal")
    if effect == "little_pendulum_vertical":
        return with_effects(true, little_pendulum_vertical=LittlePendulumVertical(
            frequency_hz=22.0, damping=EffectDamping(quality_factor=50.0)))
    if effect == "internal_resonance":
        return with_effects(true, internal_resonance=[InternalResonance(
            body="table", dof=dof, frequency_hz=18.0, quality_factor=25.0,
            modal_mass_fraction=0.04)])
    if effect == "sensor_calibration":
        return with_effects(true, sensor_calibration=[SensorCalibration(
            dof=dof, frequency_hz=0.17, quality_factor=0.9)])
    if effect == "tilt_coupling":
        return with_effects(true, tilt_coupling=TiltCoupling(height_m=-0.003))
    if effect == "cross_coupling":
        return cross_coupled(true, dof, {"z": "rx", "x": "rz", "ry": "z"}[dof], 0.3)
    raise ValueError(effect)


def _truth(params, dof, effects, rng):
    """The attenuator as it "really" is: perturbed knobs plus the effects (test-only)."""
    true, f_ip, _ = perturbed(params, 0.03, dof, rng, 0.1)
    for effect in effects:
        true = _with_effect(true, dof, effect)
    return true, f_ip


def _weighted_rms_db(log_ratio, sigma):
    w = 1 / sigma**2
    return float(np.sqrt(np.sum(w * (DB_PER_NEPER * log_ratio.real) ** 2) / np.sum(w)))


def run(case: Case, baseline):
    rng = np.random.default_rng(case.seed)
    true, f_ip = _truth(baseline, case.dof, case.effects, rng)
    f = np.geomspace(*case.band_hz, case.points)
    data = synthesize(true, f_ip, f, case.dof, case.noise, rng)
    if not case.coherence:
        data = Measurement(data.frequency_hz, data.values, None, data.dof, data.source)
    # What the fitter sees: the text of a CSV file, and the declared model.
    measured = parse_csv(format_csv(data), case.dof, "blind.csv")
    result = fit_measurement(Model(baseline, 0.03), measured)
    # The noise level: the error of the true model on the same data, same weights.
    truth_log_ratio = np.log(measured.values / measured_response(true, f_ip, f, case.dof))
    truth_error = _weighted_rms_db(truth_log_ratio, result.sigma)
    # Bands the true model itself shows under the fitter's sigma (an estimated sigma, as
    # without coherence, is itself uncertain by ~10 %): the fit cannot do better than that.
    truth_bands = residual_bands(f, truth_log_ratio, result.sigma)
    return result, truth_error, truth_bands


DEFAULT = NoiseModel()
EFFECT_CASES = {
    "hysteretic_z": Case("z", ("hysteretic_damping",), 11, (0.01, 100), 300, DEFAULT),
    "hysteretic_z_no_coherence": Case("z", ("hysteretic_damping",), 12, (0.01, 100), 300,
                                      NoiseModel(0.3, 1.5), coherence=False),
    "lpv_z": Case("z", ("little_pendulum_vertical",), 13, (0.02, 200), 250,
                  NoiseModel(0.3, 1.5, -105, 20)),
    "internal_x": Case("x", ("internal_resonance",), 14, (0.005, 60), 300,
                       NoiseModel(0.15, 0.8)),
    "sensor_z": Case("z", ("sensor_calibration",), 15, (0.01, 50), 200, DEFAULT),
    "tilt_x": Case("x", ("tilt_coupling",), 16, (0.01, 30), 250, NoiseModel(0.25, 1.2)),
    "cross_z": Case("z", ("cross_coupling",), 17, (0.005, 20), 300, DEFAULT),
    # The other DOFs (seeds fixed before the first run).
    "tilt_y": Case("y", ("tilt_coupling",), 31, (0.01, 40), 260, NoiseModel(0.2, 1.0)),
    "lpv_rx": Case("rx", ("little_pendulum_vertical",), 32, (0.01, 100), 280,
                   NoiseModel(0.25, 1.2, -115, 15)),
    # A 4 % yaw mode of the table is a weak signature in T_rz: 0.31 dB of error against
    # 0.22 dB of noise (measured), below the 1.5x of the other cases, yet the baseline's
    # chi^2 is 17 standard errors above the true model's (859 vs 366, N = 412): 1.3x here.
    "internal_rz": Case("rz", ("internal_resonance",), 33, (0.005, 50), 240,
                        NoiseModel(0.2, 1.0), visible=1.3),
}
TWO_EFFECT_CASES = {
    # Two undeclared effects: the first added leaves a significant residual, the second
    # must follow (seeds fixed before the first run).
    "hysteretic_and_sensor_z": Case("z", ("hysteretic_damping", "sensor_calibration"), 41,
                                    (0.01, 80), 320, DEFAULT),
    "tilt_and_internal_x": Case("x", ("tilt_coupling", "internal_resonance"), 42,
                                (0.01, 50), 300, NoiseModel(0.2, 1.0)),
}
CONTROL_CASES = {
    "control_z": Case("z", (), 21, (0.01, 100), 300, DEFAULT),
    "control_x_coarse_noisy": Case("x", (), 22, (0.02, 50), 150, NoiseModel(0.5, 2.5)),
    "control_ry": Case("ry", (), 23, (0.005, 30), 250, NoiseModel(0.1, 0.5, -120, 5)),
    "control_x_no_coherence": Case("x", (), 24, (0.01, 100), 300, DEFAULT, coherence=False),
    "control_y": Case("y", (), 25, (0.01, 60), 200, NoiseModel(0.3, 1.5)),
    "control_rz": Case("rz", (), 26, (0.01, 40), 220, DEFAULT),
}


@pytest.mark.parametrize("name", list(EFFECT_CASES))
def test_blind_fit_names_the_undeclared_effect(baseline, name):
    case = EFFECT_CASES[name]
    result, truth_error, truth_bands = run(case, baseline)
    if case.effects[0] == "hysteretic_damping":
        # A damping form is a model-form hypothesis of the baseline (issue 10): the data
        # choose it, and nothing is then missing.
        assert _chosen(result, "gas.vertical.damping.type") == "hysteretic", result.forms
        assert result.effects == (), result.reason
        assert result.final.error_db < 1.10 * truth_error
        # Without coherence too: the scatter's sensor-floor part follows the notch (23
        # Hz), where windows of 50 points had underestimated it and left a band.
        assert result.verdict == "no_missing_effect", result.reason
        return
    # Before: the declared model misses the effect by well more than the noise.
    assert result.baseline.error_db > case.visible * truth_error
    if case.effects[0] in TWINS:
        # One file cannot tell the element from its twin: the verdict names both and
        # claims neither, and the best model tried is at the noise.
        assert result.verdict == "unexplained_residual", result.reason
        assert {a.split("(")[0] for a in result.ambiguous} == {
            case.effects[0], TWINS[case.effects[0]]}, result.reason
        assert result.best.error_db < 1.10 * truth_error, (result.best.error_db, truth_error)
        return
    assert result.verdict == "effect_found", result.reason
    assert result.effects, result.reason
    assert result.effects[0].split("(")[0] == case.effects[0], result.reason
    # After: at the noise level, i.e. within 10 % of what the true model scores on the
    # same data (the fit has as many knobs as the truth, so it may even score lower).
    assert result.final.error_db < 1.10 * truth_error, (result.final.error_db, truth_error)
    assert result.final.consistent_with_noise or truth_bands or len(result.effects) == 2


TWINS = {"little_pendulum_vertical": "support_resonance"}
"""Effects one file of their DOF cannot tell from another element: the little pendulum's
vertical mode (z, rx) is, in one vertical measurement, a spring in series under the GAS
stage, as a support frame's is (docs/fitting.md, "Verdict": the two responses differ by
0.06 dB and 0.3 deg at most, box modes 8-70 Hz); only its z, roll and pitch modes
together, in a set, tell it apart."""


@pytest.mark.parametrize("name", list(TWO_EFFECT_CASES))
def test_blind_fit_adds_two_effects_in_sequence(baseline, name):
    case = TWO_EFFECT_CASES[name]
    result, truth_error, _ = run(case, baseline)
    if "hysteretic_damping" in case.effects:  # a model form plus one effect (issue 10)
        assert _chosen(result, "gas.vertical.damping.type") == "hysteretic", result.forms
        assert result.verdict == "effect_found", result.reason
        assert [e.split("(")[0] for e in result.effects] == [
            e for e in case.effects if e != "hysteretic_damping"], result.reason
        assert result.final.error_db < 1.10 * truth_error
        return
    assert len(result.effects) == 2, result.reason
    assert {e.split("(")[0] for e in result.effects} == set(case.effects), result.reason
    # One effect alone does not reach the noise: the first round's best leaves more.
    first = max((c for c in result.candidates if c.round == 1), key=lambda c: c.delta_bic)
    assert first.fit.error_db > 1.2 * truth_error, (first.fit.error_db, truth_error)
    assert result.final.error_db < 1.10 * truth_error, (result.final.error_db, truth_error)


@pytest.mark.parametrize("name", list(CONTROL_CASES))
def test_blind_fit_adds_nothing_when_nothing_is_missing(baseline, name):
    result, truth_error, _ = run(CONTROL_CASES[name], baseline)
    assert result.effects == (), result.reason
    assert result.verdict == "no_missing_effect", result.reason
    assert result.final.error_db < 1.10 * truth_error
    assert math.isfinite(result.baseline.bic)


def _chosen(result, dimension):
    """The value of a model-form choice the fit settled on."""
    return next(h.value for h in result.forms if h.dimension == dimension and h.chosen)


def _synth_default(baseline, dof, effect, seed):
    """Data as ``hamsas synth`` makes them by default (600 points, 0.01-100 Hz, 0.2 dB /
    1 deg, floor -110 dB) and as benchmarks/bench_fit.py does, with the truth."""
    rng = np.random.default_rng(seed)
    true, f_ip, _ = perturbed(baseline, 0.03, dof, rng, 0.1)
    if effect is not None:
        true = with_default_effect(true, dof, effect)
    f = np.geomspace(0.01, 100, 600)
    data = parse_csv(format_csv(synthesize(true, f_ip, f, dof, NoiseModel(), rng)), dof,
                     "blind.csv")
    truth_log_ratio = np.log(data.values / measured_response(true, f_ip, f, dof))
    return data, truth_log_ratio


def test_baseline_fit_alone_reaches_the_noise_on_600_points(baseline):
    # The benchmark's x control (seed 3): a local fit from the declared values used to stop
    # with the leg tops' mode (ip.x, 100.2 Hz in the truth) on the wrong side of the last
    # point, 100 Hz (175 deg off, chi^2 19053 instead of 964); the profile scans find the
    # right basin.
    data, truth_log_ratio = _synth_default(baseline, "x", None, 3)
    result = fit_measurement(Model(baseline, 0.03), data, max_effects=0)
    sigma = result.sigma
    truth_chi2 = float(np.sum((truth_log_ratio.real / sigma) ** 2
                              + (truth_log_ratio.imag / sigma) ** 2))
    # Seven fitted knobs may lower chi^2 below the truth's by ~7; 2 % of N above it is
    # far below the stuck fit's 20x.
    assert result.baseline.chi2 < truth_chi2 + 0.02 * 2 * result.points_used


def test_blind_fit_finds_a_25_hz_table_mode_on_600_points(baseline):
    # The benchmark case once missed ("no missing effect found", 0.48 dB left): a stuck
    # baseline as above (chi^2 19800 at 90-100 Hz) made the candidates chase that misfit
    # instead of the 25 Hz mode (chi^2 4100 at 20-30 Hz); docs/fitting.md.
    data, truth_log_ratio = _synth_default(baseline, "x", "internal_resonance", 4)
    result = fit_measurement(Model(baseline, 0.03), data)
    assert result.effects and result.effects[0].startswith("internal_resonance"), result.reason
    truth_error = _weighted_rms_db(truth_log_ratio, result.sigma)
    assert result.baseline.error_db > 1.5 * truth_error
    assert result.final.error_db < 1.10 * truth_error, (result.final.error_db, truth_error)
