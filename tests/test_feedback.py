"""Velocity feedback (hamsas damp) on cases with a closed form."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest
from conftest import LOSSLESS, variant
from typer.testing import CliRunner

from hamsas_cli.cli.app import app
from hamsas_cli.config.parameters import baseline_path, with_ip_variants
from hamsas_cli.model.assembly import assemble, freeze
from hamsas_cli.model.elements import ip_design
from hamsas_cli.solve.transmissibility import log_grid, transmissibility
from hamsas_cli.studies.damp import (
    DampReport,
    close_loop,
    controller_response,
    crossings,
    damp_study,
    encirclements,
    geophone_correction,
    geophone_response,
    plant_response,
)
from hamsas_cli.studies.inputs import config_noise_inputs

runner = CliRunner()


def test_velocity_feedback_on_the_ip_oscillator_is_a_dashpot(baseline):
    # Everything frozen but ip.x: the lossless IP carrying the payload rigidly, a 1-DOF
    # oscillator T = (k + w^2 B) / (k - w^2 A). Relative velocity feedback F = -g s (q - x0)
    # on it adds the dashpot g: T = (k + i w g + w^2 B) / (k - w^2 A + i w g), whose
    # resonance has Q = A w0 / g. The filters sit 4 decades away from the 1e-2..10 Hz
    # grid (high-pass 1e-6 Hz, low-pass 1e5 Hz): they change K by < 1e-4, hence 1e-3.
    lossless = variant(baseline, *LOSSLESS)
    model = freeze(assemble(lossless, 0.03), ["ip.x"])
    design = ip_design(lossless, 0.03)
    a, b = design.rigid_payload_mass_kg, design.percussion_mass_kg
    k = 4 * design.net_stiffness_n_m
    g = 50.0
    f = log_grid(1e-2, 10, 400)
    loop = close_loop(plant_response(model, f, "ip.x", None),
                      controller_response(f, g, 1e-6, 1e5), f)
    w = 2 * np.pi * f
    expected = (k + 1j * w * g + w**2 * b) / (k - w**2 * a + 1j * w * g)
    np.testing.assert_allclose(loop.closed_loop[:, 0, 0], expected, rtol=1e-3)
    np.testing.assert_allclose(loop.open_loop[:, 0, 0], (k + w**2 * b) / (k - w**2 * a),
                               rtol=1e-9)
    # the quality factor: A w0 / g = 1158.3 kg x 0.1885 rad/s / 50 N s/m = 4.37
    w0 = np.sqrt(k / a)
    assert a * w0 / g == pytest.approx(4.37, rel=1e-2)
    peak = np.abs(expected).max()
    assert np.abs(loop.closed_loop[:, 0, 0]).max() == pytest.approx(peak, rel=1e-3)
    assert loop.stable


def test_encirclements_and_margins_of_a_third_order_loop():
    # L = K / (s + 1)^3: phase -180 deg at w = sqrt 3, where |L| = K / 8. So K = 4 has gain
    # margin 2 and no encirclement; K = 12 encircles -1 twice (two unstable poles).
    f = log_grid(1e-4, 1e4, 20000)
    s = 2j * np.pi * f
    assert encirclements(4 / (s + 1) ** 3) == 0
    assert encirclements(12 / (s + 1) ** 3) == 2
    import control

    gm, *_ = control.stability_margins(control.frd(4 / (s + 1) ** 3, 2 * np.pi * f))
    assert gm == pytest.approx(2.0, rel=1e-3)
    # crossings: the same phase crossing at sqrt 3 rad/s, |L| = K/8 there
    for k, factor in ((4, 2.0), (12, 8 / 12)):
        cross = crossings(k / (s + 1) ** 3, 2 * np.pi * f)
        np.testing.assert_allclose(cross.phase_crossover_rad_s, [np.sqrt(3)], rtol=1e-6)
        np.testing.assert_allclose(cross.gain_margin, [factor], rtol=1e-6)


def test_crossings_of_an_integrator_with_a_delay():
    # L = (w_c / s) e^{-s tau}: |L| = w_c / w crosses 1 at w_c, exactly on the ln-ln line
    # the interpolation draws, with phase -90 deg - w_c tau; the phase -90 deg - w tau
    # reaches -180 - 360 m at w_m = (pi/2 + 2 pi m) / tau, where the gain margin is
    # w_m / w_c. The phase is not linear in ln w: its interpolation error, h^2/8 x w tau
    # (h = 5e-4 the ln w step), over its slope w tau moves a phase crossing by h^2/8 =
    # 3e-8 in ln w, far inside 1e-6.
    w_c, tau = 2.0, 0.1
    w = np.geomspace(0.01, 200.0, 20000)
    cross = crossings(w_c / (1j * w) * np.exp(-1j * w * tau), w)
    np.testing.assert_allclose(cross.gain_crossover_rad_s, [w_c], rtol=1e-12)
    np.testing.assert_allclose(cross.phase_margin_deg, [90 - np.degrees(w_c * tau)],
                               rtol=1e-6)
    w_m = (np.pi / 2 + 2 * np.pi * np.arange(4)) / tau  # 15.7, 78.5, 141, 204 > 200 rad/s
    np.testing.assert_allclose(cross.phase_crossover_rad_s, w_m[:3], rtol=1e-6)
    np.testing.assert_allclose(cross.gain_margin, w_m[:3] / w_c, rtol=1e-6)


def test_crossings_of_a_type_1_second_order_loop():
    # L = 1 / (s (s + 1)): |L| = 1 at w^4 + w^2 = 1, w^2 = (sqrt 5 - 1)/2 (w = 0.786 rad/s),
    # phase margin 90 deg - atan w = 51.8 deg; the phase -90 - atan w never reaches -180.
    # Linear interpolation in ln w on 2000 points over 8 decades (h = 9.2e-3): errors of
    # h^2/8 x the curvature of ln|L| or the phase in ln w (< 1): < 1.1e-5, hence 1e-4.
    w = np.geomspace(1e-4, 1e4, 2000)
    cross = crossings(1 / (1j * w * (1j * w + 1)), w)
    w_gc = np.sqrt((np.sqrt(5) - 1) / 2)
    np.testing.assert_allclose(cross.gain_crossover_rad_s, [w_gc], rtol=1e-4)
    np.testing.assert_allclose(cross.phase_margin_deg, [90 - np.degrees(np.arctan(w_gc))],
                               rtol=1e-4)
    assert cross.phase_crossover_rad_s.size == 0 and cross.gain_margin.size == 0


def test_crossings_agree_with_python_control_on_the_damp_loops(baseline):
    # python-control (test dependency only) interpolates the FRD with a cubic spline in w
    # and finds roots with brentq; crossings() draws lines in ln w. On the baseline noise
    # grid (2000 points, 0.01-40 Hz: h = 4.15e-3, h^2/8 = 2.2e-6) the line's error is
    # h^2/8 x the curvature in ln w: for ln|L| up to 90 (with a slope >= 8) at the
    # closely spaced crossings near 0.55 Hz of g = 30000, which moves a crossing by < 2e-5
    # in ln w (hence rel 5e-5 on frequencies, and on gain margins, read where the loop is
    # smooth), and for the phase up to 250 (slope 12): < 0.05 deg, hence 0.1 deg.
    import control

    fb = baseline.feedback
    f = config_noise_inputs(baseline, baseline_path()).frequency_hz
    w = 2 * np.pi * f
    reading = (geophone_response(f, fb.geophone.frequency_hz, fb.geophone.damping_ratio)
               * geophone_correction(f, fb.geophone.frequency_hz,
                                     fb.geophone.damping_ratio, fb.highpass_hz))
    p_yf = plant_response(assemble(baseline, 0.03), f, "spring_box.x", reading)[:, 6, 6]
    for gain in (1000.0, fb.gain_n_s_m, 10000.0, 30000.0):
        loop = controller_response(f, gain, fb.highpass_hz, fb.lowpass_hz) * p_yf
        gms, pms, _, w180, wc, _ = control.stability_margins(control.frd(loop, w),
                                                             returnall=True)
        cross = crossings(loop, w)
        np.testing.assert_allclose(cross.gain_crossover_rad_s, wc, rtol=5e-5)
        np.testing.assert_allclose(cross.phase_margin_deg, pms, atol=0.1)
        np.testing.assert_allclose(cross.phase_crossover_rad_s, w180, rtol=5e-5)
        np.testing.assert_allclose(cross.gain_margin, gms, rtol=5e-5)


def test_geophone_correction_flattens_the_reading_above_the_corner():
    f = np.array([0.3, 1.0, 3.0, 30.0])
    corrected = geophone_response(f, 1.0, 0.7) * geophone_correction(f, 1.0, 0.7, 0.03)
    # the 1 Hz resonance cancels: a Butterworth high-pass at the 0.03 Hz corner is left,
    # whose lead is sqrt(2) f_c / f rad (0.014 at 3 Hz) and magnitude 1 - O((f_c/f)^4).
    s, wc = 2j * np.pi * f, 2 * np.pi * 0.03
    np.testing.assert_allclose(corrected, s**2 / (s**2 + np.sqrt(2) * wc * s + wc**2),
                               rtol=1e-12)
    assert np.angle(corrected[2]) == pytest.approx(np.sqrt(2) * 0.03 / 3.0, rel=1e-3)


def test_zero_gain_is_the_open_loop(baseline):
    model = assemble(baseline, 0.03)
    f = log_grid(0.1, 10, 50)
    loop = close_loop(plant_response(model, f, "spring_box.x", None),
                      controller_response(f, 1e-12, 0.1, 10), f)
    np.testing.assert_allclose(loop.closed_loop, loop.open_loop, rtol=1e-9, atol=1e-18)


def test_damp_command(tmp_path):
    result = runner.invoke(app, ["damp", "--ip-freq", "0.03", "--gain", "1000",
                                 "--out", str(tmp_path),
                                 "--set", "noise.frequency_grid.points=300"])
    assert result.exit_code == 0, result.output
    report = json.loads((tmp_path / "ip30mhz" / "damp.json").read_text())
    assert report["gain_n_s_m"] == 1000 and report["sensor"] == "inertial"
    assert report["stable"] is True
    # inertial damping lowers the 1.2 Hz peak
    assert report["peak_t_x_db_0.8_1.5hz"]["closed"] < report["peak_t_x_db_0.8_1.5hz"]["open"]
    for name in ("damp_transmissibility_x.png", "damp_noise_x.png", "damp_loop_gain.png"):
        assert (tmp_path / "ip30mhz" / name).stat().st_size > 0
    bad = runner.invoke(app, ["damp", "--sensor", "laser", "--out", str(tmp_path / "b")])
    assert bad.exit_code == 2 and "'laser' is not one of 'relative', 'inertial'" in bad.output
    assert not (tmp_path / "b").exists()


def test_damp_study_report_is_frozen_and_its_open_loop_is_the_transmissibility(baseline):
    # The open-loop numbers are the structure's own: the plant's table block and the peak
    # |T_x| in 0.8-1.5 Hz equal an independent transmissibility solve of the same model.
    params = with_ip_variants(variant(baseline, "noise.frequency_grid.points=300",
                                      "feedback.gain_n_s_m=1000"), [0.03])
    report = damp_study(params, baseline_path())
    assert isinstance(report, DampReport) and len(report.variants) == 1
    v = report.variants[0]
    with pytest.raises(dataclasses.FrozenInstanceError):
        v.sensor_noise_rms_x_m = 0.0
    with pytest.raises(dataclasses.FrozenInstanceError):
        v.rms_x_m.open = 0.0
    f = report.frequency_hz
    t = transmissibility(assemble(baseline, 0.03), f).values
    np.testing.assert_allclose(v.plant[:, :6, :6], t, rtol=1e-8, atol=1e-15)
    band = (f >= 0.8) & (f <= 1.5)
    assert v.peak_t_x_db_note_band.open == pytest.approx(
        20 * np.log10(np.abs(t[band, 0, 0]).max()), rel=1e-9)
    assert report.gain_n_s_m == 1000 and v.loop.stable
    assert v.peak_t_x_db_note_band.closed < v.peak_t_x_db_note_band.open
