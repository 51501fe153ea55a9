"""The honest verdict, the readout chain and measurement lines (issue 10).

Closed forms first (Butterworth, a delay), then the fitter's rules on hand-made inputs,
then the command end to end on the inputs that used to break it.
"""

from __future__ import annotations

import json
import math
import os
import tempfile
from pathlib import Path

import numpy as np
import pytest
from conftest import variant
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from hamsas_cli.cli.root import app
from hamsas_cli.config import load_config
from hamsas_cli.config.edits import with_effects
from hamsas_cli.config.effects import AntiAlias, Effects, SensorResponse, TimeDelay
from hamsas_cli.fit.effects import Effect
from hamsas_cli.fit.knobs import Model
from hamsas_cli.fit.loop import fit_measurement
from hamsas_cli.fit.modelfit import CandidateScore, FittedParameter, ModelFit
from hamsas_cli.fit.noise import standard_error
from hamsas_cli.fit.report import FitResult
from hamsas_cli.fit.residuals import (
    LINE_SIGMA,
    LINE_SIGNIFICANCE,
    isolated_points,
    measurement_lines,
)
from hamsas_cli.fit.sensor import butterworth, readout_chain
from hamsas_cli.fit.synth import NoiseModel, synthesize
from hamsas_cli.fit.verdict import MAX_MODAL_MASS_FRACTION, implausible, refusal, vanished

runner = CliRunner()
EXAMPLES = int(os.environ.get("HAMSAS_FUZZ_EXAMPLES", 6))
"""Draws of the damping fuzz per run (a DOF and four elements' forms: 6 x 12^4 cases, so no
run is exhaustive; each run draws anew, and HAMSAS_FUZZ_EXAMPLES runs more). 6: a given
element gets an infinite Q in a run with probability 1 - (3/4)^6 = 82 % (4 draws: 68 %),
for 5.7 s of CPU idle (0.3-1.3 s a draw, the x and y fits the longest)."""


# --------------------------------------------------------------------------- closed forms
@pytest.mark.parametrize("order", [1, 2, 3, 4])
def test_butterworth_magnitude_is_the_textbook_one(order):
    """|H|^2 = 1 / (1 + (f/f_c)^(+-2n)) for the low- and high-pass, -3 dB at the corner."""
    f = np.array([0.1, 1.0, 3.0, 10.0, 100.0])
    low = butterworth(f, order, 3.0, "low")
    high = butterworth(f, order, 3.0, "high")
    np.testing.assert_allclose(np.abs(low) ** 2, 1 / (1 + (f / 3.0) ** (2 * order)),
                               rtol=1e-12)
    np.testing.assert_allclose(np.abs(high) ** 2, 1 / (1 + (3.0 / f) ** (2 * order)),
                               rtol=1e-12)
    # Phase at the corner: -n 45 deg for the low-pass (each pole pair adds 90 deg).
    assert low[2] / abs(low[2]) == pytest.approx(np.exp(-1j * math.radians(45.0 * order)),
                                                 abs=1e-12)


def test_readout_chain_multiplies_a_delay_a_low_pass_and_a_high_pass():
    """A 2 ms delay is a phase of -omega tau at unit magnitude; the chain is the product."""
    params = load_config()
    f = np.array([1.0, 10.0, 50.0])
    p = params.model_copy(update={"effects": Effects(
        time_delay=[TimeDelay(dof="x", delay_s=2e-3)],
        anti_alias=[AntiAlias(dof="x", order=2, corner_hz=80.0)],
        sensor_response=[SensorResponse(dof="z", order=3, corner_hz=0.02)])})
    chain = readout_chain(p, f, "x")
    expected = np.exp(-2j * np.pi * f * 2e-3) * butterworth(f, 2, 80.0)
    np.testing.assert_allclose(chain, expected, rtol=1e-14)
    np.testing.assert_allclose(readout_chain(p, f, "y"), 1.0)  # other DOFs untouched


def test_a_three_pole_sensor_read_as_two_pole_is_one_pole_at_low_frequency():
    """HP3 / HP2 at the same corner: far below it |H3 / H2| = (f/f_c)^3 / (f/f_c)^2 = f/f_c
    (one pole left), far above both are 1; the compensation may have its own corner; a
    compensated order not below the order is refused."""
    params = load_config()
    f = np.array([1e-4, 1e-3, 100.0])
    p = params.model_copy(update={"effects": Effects(sensor_response=[SensorResponse(
        dof="x", order=3, corner_hz=0.04, compensated_order=2)])})
    chain = readout_chain(p, f, "x")
    np.testing.assert_allclose(np.abs(chain[:2]), f[:2] / 0.04, rtol=1e-3)
    assert abs(chain[2] - 1) < 1e-3  # the leftover pole: a phase of ~f_c / f = 4e-4 rad
    # compensated for a 2-pole sensor of another corner, 0.02 Hz: far below both,
    # (f/0.04)^3 / (f/0.02)^2 = f 0.02^2 / 0.04^3
    p = params.model_copy(update={"effects": Effects(sensor_response=[SensorResponse(
        dof="x", order=3, corner_hz=0.04, compensated_order=2, compensated_corner_hz=0.02)])})
    np.testing.assert_allclose(np.abs(readout_chain(p, f, "x")[:2]),
                               f[:2] * 0.02**2 / 0.04**3, rtol=1e-3)
    with pytest.raises(ValueError, match="expected fewer than the order, 3"):
        SensorResponse(dof="x", order=3, corner_hz=0.04, compensated_order=3)


# --------------------------------------------------------------------------- lines
def _smooth_log(f):
    return np.log(1 / (1 + (f / 2.0) ** 2)) + 0j


def test_a_mains_line_is_reported_and_a_lone_spike_elsewhere_is_not():
    f = np.geomspace(1, 200, 400)
    data = _smooth_log(f)
    sigma = np.full(len(f), 0.01)
    k60 = int(np.argmin(np.abs(f - 60)))
    k37 = int(np.argmin(np.abs(f - 37)))
    data[k60] += 0.5  # +4.3 dB on one bin, 50 sigma
    data[k37] += 0.5
    lines = measurement_lines(f, data, sigma, None)
    assert [line.label for line in lines] == ["60 Hz mains"]
    # +4.34 dB on the bin, less the slope of the neighbours' median (-0.2 dB here)
    assert lines[0].points == (k60,) and lines[0].deviation_db == pytest.approx(4.34, abs=0.3)
    # The spike at 37 Hz comes with a coherence dip: then it is a line too.
    coherence = np.full(len(f), 0.95)
    coherence[k37] = 0.3
    labels = {line.label for line in measurement_lines(f, data, sigma, coherence)}
    assert labels == {"60 Hz mains", "line with a coherence dip"}
    assert LINE_SIGMA > 100 * sigma.max()


def test_noise_alone_makes_no_line():
    rng = np.random.default_rng(7)
    f = np.geomspace(0.01, 100, 600)
    sigma = np.full(len(f), 0.02)
    data = _smooth_log(f) + sigma * (rng.normal(size=len(f)) + 1j * rng.normal(size=len(f)))
    assert measurement_lines(f, data, sigma, None) == []


def test_a_mains_line_hidden_by_its_own_coherence_dip_is_still_a_line():
    """Coherence 0.02 at 60 Hz over 10 averages gives a standard error of ~1.6 in ln|H|:
    +2 in ln|H| is then no 6-sigma departure, but the dip at a mains harmonic is the
    line's signature (blind case b2024_005). A dip off the harmonics without a departure
    stays unreported."""
    f = np.geomspace(1, 200, 400)
    data = _smooth_log(f)
    coherence = np.full(len(f), 0.98)
    k60, k37 = (int(np.argmin(np.abs(f - x))) for x in (60, 37))
    coherence[[k60, k37]] = 0.02
    data[k60] += 2.0
    sigma = standard_error(coherence, 10)
    assert 2.0 < LINE_SIGNIFICANCE * sigma[k60]  # hidden by its own standard error
    lines = measurement_lines(f, data, sigma, coherence)
    assert [(line.label, line.points) for line in lines] == [("60 Hz mains", (k60,))]


def test_isolated_points_are_glitches_and_noise_makes_none():
    """Three single-point glitches of 8-20 sigma on a noisy residual are found, each
    alone; a two-point run (a resolved feature) and pure noise give none."""
    rng = np.random.default_rng(11)
    f = np.geomspace(0.01, 100, 600)
    sigma = np.full(len(f), 0.02)
    noise = sigma * (rng.normal(size=len(f)) + 1j * rng.normal(size=len(f)))
    assert isolated_points(f, noise, sigma) == []
    r = noise.copy()
    r[[40, 300, 598]] += np.array([0.16, -0.4, 0.3j])
    r[[450, 451]] += 0.3
    found = isolated_points(f, r, sigma)
    assert [g.points for g in found] == [(40,), (300,), (598,)]
    assert all(g.kind == "isolated point" for g in found)
    assert found[0].deviation_db == pytest.approx(8.686 * 0.16, abs=0.3)


# --------------------------------------------------------------------------- refusals
def _score(kind, values, error_db=0.2, phase_deg=1.0, delta_bic=500.0, at_bound=False):
    effect = Effect(kind, "z")
    params = tuple(FittedParameter(f"{kind}.{k}", v, 0.0, "1", v,
                                   v if at_bound else v / 10, v * 10, effect, k)
                   for k, v in values.items())
    fit = ModelFit(effect.label, (effect,), Model(load_config(), 0.03), params, np.zeros(3),
                   np.zeros(3),
                   100.0, 3, 110.0, 106.0, error_db, phase_deg, 1.0, True, ())
    return CandidateScore(1, effect, fit, delta_bic, True)


def _model(error_db=0.5, phase_deg=3.0, reduced=2.0):
    return ModelFit("baseline", (), Model(load_config(), 0.03), (), np.zeros(3), np.zeros(3), 600.0,
                    7, 650.0, 614.0, error_db, phase_deg, reduced, False, ())


_P = np.geomspace(0.01, 100, 50)


def test_refusal_rules():
    model = _model()
    ok = _score("internal_resonance", {"frequency_hz": 25.0, "quality_factor": 30.0,
                                       "modal_mass_fraction": 0.05})
    assert refusal(ok, model, _P) == ""
    heavy = _score("internal_resonance", {"frequency_hz": 25.0, "quality_factor": 30.0,
                                          "modal_mass_fraction": 0.39})
    assert f"> {MAX_MODAL_MASS_FRACTION:.0%}" in refusal(heavy, model, _P)
    assert "at its bound" in refusal(_score("time_delay", {"delay_s": 1e-5}, at_bound=True),
                                     model, _P)
    worse = _score("time_delay", {"delay_s": 1e-3}, error_db=0.6)
    assert "worse" in refusal(worse, model, _P)
    # A BIC gain of 500 on a model at reduced chi^2 80 is 6 in units of its misfit: refused.
    assert "not significant" in refusal(ok, _model(reduced=80.0), _P)
    below = _score("internal_resonance", {"frequency_hz": 0.005, "quality_factor": 30.0,
                                          "modal_mass_fraction": 0.05})
    assert "outside the measured band" in refusal(below, model, _P)


def _own(kind, values, sigma=None, signed=()):
    """A fitted model of one effect ``kind`` with own ``values`` (uncertainty ``sigma`` of
    each, bounds either side of zero for the names in ``signed``)."""
    effect = Effect(kind, "x")
    params = tuple(FittedParameter(f"{kind}.{k}", v, (sigma or {}).get(k, 0.0), "1", v,
                                   -1.0 if k in signed else v / 10,
                                   1.0 if k in signed else v * 10, effect, k)
                   for k, v in values.items())
    fit = ModelFit(effect.label, (effect,), Model(load_config(), 0.03), params, np.zeros(3),
                   np.zeros(3), 100.0, 3, 110.0, 106.0, 0.2, 1.0, 1.0, True, ())
    return effect, fit


def test_a_mode_is_claimed_only_as_a_peak_in_the_band():
    """Blind case b20276775_013: an anti-alias low-pass above a 100 Hz band was claimed as
    a frame mode at 75.7 Hz of Q 1.01 (the single frame: 76.5 Hz, Q 1.07). Its half-power
    band f0 (1 +- 1/(2Q)) is 40.8-112 Hz, past the band's 100 Hz: the data see a flank.
    A frame at 40 Hz, Q 7.5, spans 37.3-42.7 Hz, inside: a peak the data see. A second
    mode at 98 Hz of a shared Q 5 spans 88.2-107.8 Hz: refused with its first at 20 Hz."""
    f = _P  # 0.01-100 Hz
    effect, wide = _own("support_resonance", {"frequency_hz": 76.5, "quality_factor": 1.07})
    assert "no peak in the band" in implausible(effect, wide, f)
    effect, peak = _own("support_resonance", {"frequency_hz": 40.0, "quality_factor": 7.5})
    assert implausible(effect, peak, f) == ""
    effect, two = _own("support_resonance", {"frequency_hz": 20.0, "quality_factor": 5.0,
                                             "second_frequency_hz": 98.0,
                                             "second_share": 0.5})
    assert "98 Hz" in implausible(effect, two, f)
    effect, low = _own("internal_resonance", {"frequency_hz": 0.015, "quality_factor": 1.2,
                                              "modal_mass_fraction": 0.05})
    assert "no peak in the band" in implausible(effect, low, f)  # 0.0088-0.021 Hz


def test_an_effect_whose_size_is_none_is_refused():
    """Blind case b20276775_010: a tilt refitted with a sensor calibration shrank to
    3.16 +- 1.33 um of spring-plane height, 2.4 standard uncertainties from none; setting
    it to zero raises chi^2 by ~2.4^2 = 5.6, less than the 10 a claim needs: the tilt is
    no effect. Round 1's 0.65 mm +- 7.8 um (83 sigma) is one; an unconstrained size (NaN)
    is none. (Two effects tried as one are not judged so: they may be seen as a product.)"""
    f, model = _P, _model()
    sizes = {"height_m": 3.16e-6}
    effect, small = _own("tilt_coupling", sizes, {"height_m": 1.33e-6}, ("height_m",))
    score = CandidateScore(1, effect, small, 500.0, True)
    assert "within 3.2 standard uncertainties of none" in refusal(score, model, f)
    effect, tilt = _own("tilt_coupling", {"height_m": -6.5e-4}, {"height_m": 7.8e-6},
                        ("height_m",))
    assert refusal(CandidateScore(1, effect, tilt, 500.0, True), model, f) == ""
    assert vanished(effect, tilt) == ""
    effect, free = _own("tilt_coupling", {"height_m": 1e-3}, {"height_m": math.nan},
                        ("height_m",))
    assert vanished(effect, free)


BLIND_013 = (  # the isolator of blind case b20276775_013, its generator's inputs rounded
    "ip.damping.quality_factor=2.61", "ip.inertia_kg_m2.xx=0.0856",
    "ip.inertia_kg_m2.yy=0.0856", "gas.horizontal.frequency_hz=0.674",
    "gas.horizontal.notch_frequency_hz=21.4", "gas.horizontal.damping.quality_factor=13.3",
    "gas.vertical.frequency_hz=0.0439", "gas.vertical.notch_frequency_hz=17.1",
    "gas.vertical.damping.quality_factor=3.35", "little_pendulum.length_m=0.0278",
    "ip.centre_of_mass_measured_from=bottom", "ip.spacing_x_m=1.1",
    "gas.vertical.damping.type=viscous", "little_pendulum.damping.type=hysteretic")


def test_a_low_pass_above_the_band_is_not_claimed_as_a_frame(baseline):
    """x data of blind case b20276775_013's isolator read through a 2-pole anti-alias
    low-pass at 144 Hz, over 0.01-100 Hz (600 points, in-band noise 0.24 dB and 1.6 deg,
    10 averages, as the blind data): the refitted GAS notch takes part of the low-pass's
    droop (21 -> 27 Hz) and leaves a band at 34-42 Hz, which kept the readout low-pass
    from being tried (its gate asked for a band in the top half), and a frame with a mode
    near 75 Hz of Q ~1 reached the noise: claimed (``support_resonance(x, hysteretic, 2
    modes)``, BIC lower by 89, before this rule). A mode whose half-power band reaches past
    100 Hz is no peak the data see, and the low-pass is tried: a claim, if any, is a
    readout effect, never a frame (the anti-alias and a delay are alike here: a phase lag
    growing as f, ambiguous)."""
    true = with_effects(variant(baseline, *BLIND_013),
                        anti_alias=[AntiAlias(dof="x", order=2, corner_hz=144.0)])
    f = np.geomspace(0.01, 100, 600)
    data = synthesize(true, 0.0214, f, "x", NoiseModel(0.24, 1.58, -99.0, 10),
                      np.random.default_rng(1))
    result = fit_measurement(Model(baseline, 0.03), data)
    named = result.effects + result.partial + result.ambiguous
    assert not any(e.startswith("support_resonance") for e in named), result.reason
    assert any(e.startswith(("anti_alias", "time_delay")) for e in named), result.reason


# --------------------------------------------------------------------------- end to end
def _synth(tmp_path, *args):
    data = tmp_path / "data.csv"
    r = runner.invoke(app, ["synth", *args, "-o", str(data)])
    assert r.exit_code == 0, r.output
    return data


def test_the_little_pendulum_q_is_a_knob_and_the_fit_runs_in_the_notes_reading(
        tmp_path, no_figure_pixels):
    """Issue 10: `fit --dof x --set little_pendulum.damping.quality_factor=100` ended in a
    traceback (a candidate with no knob to screen)."""
    data = _synth(tmp_path, "--dof", "x", "--seed", "1", "--points", "150")
    out = tmp_path / "fit"
    r = runner.invoke(app, ["fit", str(data), "--dof", "x", "--out", str(out), "--set",
                            "little_pendulum.damping.quality_factor=100"])
    assert r.exit_code == 0, r.output
    report = json.loads((out / "fit.json").read_text())
    assert "little_pendulum.damping.quality_factor" in report["baseline"]["parameters"]


def test_a_noise_free_hamsas_file_is_fitted_without_nonsense(tmp_path, no_figure_pixels):
    """Issue 10: a noise-free transmissibility.h5 printed a noise scale 0.00, a BIC gain of
    -1.27e20 and an extra resonance of +1.9e-14 dB. Now: recognised, nothing claimed."""
    r = runner.invoke(app, ["transmissibility", "--ip-freq", "0.03", "--points", "200",
                            "--out", str(tmp_path / "t")])
    assert r.exit_code == 0, r.output
    out = tmp_path / "fit"
    r = runner.invoke(app, ["fit", str(tmp_path / "t" / "ip30mhz" / "transmissibility.h5"),
                            "--dof", "z", "--out", str(out)])
    assert r.exit_code == 0, r.output
    report = json.loads((out / "fit.json").read_text())  # strict JSON: no NaN or inf
    assert report["noise_free"] and report["verdict"] == "no_missing_effect"
    assert report["effects"] == [] and report["baseline"]["bands"] == []
    assert report["final_error_db"] < 1e-6
    assert "noise-free" in r.output


def test_a_fitted_model_that_is_no_valid_config_keeps_the_fit_and_says_why(
        tmp_path, monkeypatch, no_figure_pixels):
    """No crash, ever: should a fit end where the knobs together make no valid config,
    fit.json and fit.h5 are written with the reason, fitted.yaml is not, exit 0."""
    from hamsas_cli.errors import HamsasError

    def refuse(self):
        raise HamsasError("fitted model: gas.vertical.wand_length_m = 3.2: expected < 1")

    monkeypatch.setattr(FitResult, "fitted_config", refuse)
    data = _synth(tmp_path, "--dof", "z", "--seed", "4", "--points", "120")
    out = tmp_path / "fit"
    r = runner.invoke(app, ["fit", str(data), "--dof", "z", "--out", str(out)])
    assert r.exit_code == 0, r.output
    report = json.loads((out / "fit.json").read_text())
    assert report["fitted_config_refused"].endswith("expected < 1")
    assert report["fitted_config_hash"] is None
    assert (out / "fit.h5").is_file() and not (out / "fitted.yaml").exists()
    assert "fitted.yaml not written" in r.output


def test_a_readout_delay_is_named_as_one(tmp_path, no_figure_pixels):
    """A 3 ms delay on z data: the time_delay element, within 10 % of the truth."""
    data = _synth(tmp_path, "--dof", "z", "--effect", "time_delay", "--seed", "2",
                  "--points", "300")
    out = tmp_path / "fit"
    r = runner.invoke(app, ["fit", str(data), "--dof", "z", "--out", str(out)])
    assert r.exit_code == 0, r.output
    report = json.loads((out / "fit.json").read_text())
    assert report["verdict"] == "effect_found" and report["effects"] == ["time_delay"]
    assert report["parameters"]["time_delay.delay_s"]["value"] == pytest.approx(3e-3, rel=0.1)
    assert r.stdout.startswith("verdict: effect found")  # stdout: no progress line


DAMPING = st.sampled_from(["viscous", "hysteretic", "mixed"])
QUALITY = st.sampled_from([2.0, 10.0, 300.0, ".inf"])


@settings(max_examples=EXAMPLES, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(dof=st.sampled_from(["x", "y", "z", "rx", "ry", "rz"]),
       forms=st.lists(st.tuples(DAMPING, QUALITY), min_size=4, max_size=4))
def test_the_fit_never_crashes_whatever_the_damping(tmp_path, no_figure_pixels, dof, forms):
    """Issue 10 item 6: every combination of damping types and Q (finite or infinite) on
    every DOF runs: a config refused gives exit 2 with one line; an accepted one is
    fitted (exit 0, fit.json, a fitted.yaml that loads)."""
    elements = ("ip", "gas.horizontal", "gas.vertical", "little_pendulum")
    sets = []
    for element, (kind, q) in zip(elements, forms, strict=True):
        sets += ["--set", f"{element}.damping.type={kind}",
                 "--set", f"{element}.damping.quality_factor={q}"]
    # tmp_path is shared by hypothesis' examples: each gets a folder of its own.
    work = Path(tempfile.mkdtemp(dir=tmp_path))
    data = work / f"d_{dof}.csv"
    r = runner.invoke(app, ["synth", "--dof", dof, "--seed", "3", "--points", "80",
                            "-o", str(data), *sets])
    if r.exit_code == 2:
        assert r.output.count("\n") == 1 and r.output.startswith("hamsas: error:")
        return
    assert r.exit_code == 0, r.output
    out = work / f"fit_{dof}"
    r = runner.invoke(app, ["fit", str(data), "--dof", dof, "--max-effects", "1",
                            "--out", str(out), *sets])
    # The config was accepted by synth and the data are valid: the fit has no user error
    # to report, so it ends in exit 0 with every file, and its fitted config loads.
    assert r.exit_code == 0 and r.exception is None, r.output
    report = json.loads((out / "fit.json").read_text())
    assert report["verdict"] in ("no_missing_effect", "effect_found",
                                 "unexplained_residual")
    load_config(out / "fitted.yaml")


def test_a_long_fit_says_in_a_log_which_stage_it_is_at(tmp_path, monkeypatch, no_figure_pixels):
    """Off a terminal a fit of 13 s was silent: each stage ending after PROGRESS_EVERY_S
    seconds (0 here, so every one) is one line on stderr; a short fit stays quiet."""
    import importlib

    app_module = importlib.import_module("hamsas_cli.cli.app")  # (.app is also the app)
    monkeypatch.delenv(app_module.NO_PROGRESS_ENV, raising=False)  # conftest sets it
    monkeypatch.setattr(app_module, "PROGRESS_EVERY_S", 0.0)
    # Any fit with rounds prints these stages; a sensor corner's (2.3 s of CPU) rather than
    # the little pendulum's (3.7 s: ambiguous with a frame, every candidate scored).
    data = _synth(tmp_path, "--dof", "z", "--effect", "sensor_calibration", "--seed", "5",
                  "--points", "150")
    r = runner.invoke(app, ["fit", str(data), "--dof", "z", "--out", str(tmp_path / "f")])
    assert r.exit_code == 0, r.output
    lines = [line for line in r.stderr.splitlines() if line.startswith("hamsas fit data.csv:")]
    stages = [line.split(": ", 1)[1].rsplit(",", 1)[0] for line in lines]
    assert stages[:2] == ["declared model fitted", "model forms decided"], lines
    assert stages[2].startswith("round 1: ") and lines[0].endswith(" s elapsed")
    # The quiet cases need a stage, not the rounds: --max-effects 0 still ends "declared
    # model fitted", which the first run printed; on clean data of the same z (the
    # declared forms at the noise: no sweep of the other forms), a fraction of that run.
    clean = tmp_path / "clean"
    clean.mkdir()
    clean_data = _synth(clean, "--dof", "z", "--seed", "5", "--points", "150")
    monkeypatch.setattr(app_module, "PROGRESS_EVERY_S", 1e9)
    quiet = runner.invoke(app, ["fit", str(clean_data), "--dof", "z", "--max-effects", "0",
                                "--out", str(tmp_path / "q")])
    assert quiet.exit_code == 0 and "hamsas fit data.csv:" not in quiet.stderr
    monkeypatch.setattr(app_module, "PROGRESS_EVERY_S", 0.0)
    monkeypatch.setenv(app_module.NO_PROGRESS_ENV, "1")  # switched off: quiet however slow
    off = runner.invoke(app, ["fit", str(clean_data), "--dof", "z", "--max-effects", "0",
                              "--out", str(tmp_path / "o")])
    assert off.exit_code == 0 and "hamsas fit data.csv:" not in off.stderr
