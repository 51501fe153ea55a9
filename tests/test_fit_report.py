"""What a fit tells the user (issue 17 items 3 and 4): the errors of the config as given,
refitted and final; knobs far from their declared values before any confident verdict; a
refusal that names the error it worsens; no band invented where a file has no coherence.

Rules first on hand-made values, then the command end to end on few points (slow: each
fit takes seconds).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, replace

import numpy as np
import pytest
from typer.testing import CliRunner

from hamsas_cli.cli.root import app
from hamsas_cli.config import load_config
from hamsas_cli.fit.knobs import Model
from hamsas_cli.fit.loop import fit_measurement
from hamsas_cli.fit.measurement import validate_measurement
from hamsas_cli.fit.modelfit import ModelFit
from hamsas_cli.fit.noise import floor_scatter, scaled_sigma
from hamsas_cli.fit.plausibility import (
    FAR_SIGMA,
    PLAUSIBLE_FACTOR,
    far_knobs,
    likely_cause,
    plausibility_warning,
)
from hamsas_cli.fit.synth import NoiseModel, perturbed, synthesize
from hamsas_cli.fit.verdict import verdict, worse_error

runner = CliRunner()
CONFIG = "configs/baseline.yaml"


@dataclass(frozen=True)
class _P:
    """A fitted parameter as far_knobs reads one."""

    name: str
    value: float
    uncertainty: float
    unit: str
    at_bound: bool = False


# --------------------------------------------------------------------------- the rule
def test_a_knob_beyond_its_kinds_factor_by_three_sigma_is_far():
    declared = {"little_pendulum.length_m": 0.03, "gas.vertical.frequency_hz": 0.1,
                "ip.damping.quality_factor": 3.0}
    # The wire: 4.4 mm against 30 mm, +-0.05 %: far.
    wire = _P("little_pendulum.length_m", 0.0044, 0.0044 * 5e-4, "m")
    (far,) = far_knobs([wire], declared)
    assert far.ratio == pytest.approx(0.0044 / 0.03) and "0.03 -> 0.0044 m" in far.text
    # Within the factor, or beyond it by less than 3 sigma (the data leave it free): not far.
    f = PLAUSIBLE_FACTOR["frequency"]
    assert not far_knobs([_P("gas.vertical.frequency_hz", 0.1 * f * 0.99, 1e-6, "Hz")],
                         declared)
    loose = 0.1 * f * 1.1
    sigma = loose * math.log(1.1) / FAR_SIGMA * 1.01  # 1.1x beyond, just under 3 sigma
    assert not far_knobs([_P("gas.vertical.frequency_hz", loose, sigma, "Hz")], declared)
    assert far_knobs([_P("gas.vertical.frequency_hz", loose, sigma / 2, "Hz")], declared)
    # An unconstrained one is not far; one at its bound beyond the factor is.
    assert not far_knobs([_P("gas.vertical.frequency_hz", 1.0, math.inf, "Hz")], declared)
    assert far_knobs([_P("gas.vertical.frequency_hz", 1.0, math.inf, "Hz", True)], declared)
    # A Q has a decade; an effect's own parameter is not judged.
    assert not far_knobs([_P("ip.damping.quality_factor", 20.0, 0.01, "1")], declared)
    assert far_knobs([_P("ip.damping.quality_factor", 40.0, 0.01, "1")], declared)
    assert not far_knobs([_P("sensor_calibration.frequency_hz", 5.0, 0.01, "Hz")], declared)


def test_frequencies_moved_by_two_pi_name_rad_per_s():
    declared = {"gas.vertical.frequency_hz": 0.1, "gas.vertical.notch_frequency_hz": 20.0}
    moved = far_knobs([_P("gas.vertical.frequency_hz", 0.58, 1e-4, "Hz"),
                       _P("gas.vertical.notch_frequency_hz", 130.0, 0.1, "Hz")], declared)
    assert "rad/s" in likely_cause(moved) and "rad/s" in plausibility_warning(moved)
    assert "0.1 -> 0.58 Hz" in plausibility_warning(moved)
    down = far_knobs([_P("gas.vertical.frequency_hz", 0.02, 1e-5, "Hz")], declared)
    assert likely_cause(down) == "" and plausibility_warning(()) == ""


def _fit(consistent: bool, error_db: float = 0.2, phase_deg: float = 1.0) -> ModelFit:
    return ModelFit("baseline", (), Model(load_config(), 0.03), (), np.zeros(3), np.zeros(3),
                    600.0, 7, 650.0, 614.0, error_db, phase_deg, 1.0, consistent, ())


def test_a_model_at_the_noise_only_with_a_far_knob_is_no_confident_verdict():
    far = far_knobs([_P("little_pendulum.length_m", 0.0044, 1e-6, "m")],
                    {"little_pendulum.length_m": 0.03})
    at_noise, off = _fit(True), _fit(False)
    assert verdict(at_noise, at_noise) == "no_missing_effect"
    assert verdict(at_noise, at_noise, far, far) == "unexplained_residual"
    assert verdict(off, at_noise) == "effect_found"
    assert verdict(off, at_noise, (), far) == "unexplained_residual"


def test_a_refusal_names_the_error_it_makes_worse():
    """The issue's "it makes the error worse (1.56 -> 0.873 dB ...)": the magnitude error
    fell; the phase error is what rose."""
    text = worse_error(_fit(False, 1.56, 2.0), _fit(False, 0.873, 3.5))
    assert text.startswith("it makes the phase error (2 -> 3.5 deg) worse")
    assert "magnitude 1.56 -> 0.873 dB" in text
    assert "magnitude error (0.5 -> 0.6 dB)" in worse_error(_fit(False, 0.5), _fit(False, 0.6))
    assert worse_error(_fit(False, 0.5), _fit(False, 0.4)) == ""


# --------------------------------------------------------------------------- noise
def test_floor_scatter_follows_a_sensor_floor_through_a_notch():
    """White noise of 0.02 in band plus a floor whose share grows as 1/|H| in a notch of Q
    10, 10x deep: the fitted noise follows the true one within 25 % (the estimate of two
    numbers from 400 points scatters by ~10 %, the running median of |H| rounds the notch's
    bottom), where a hundred-point window could not."""
    rng = np.random.default_rng(3)
    f = np.geomspace(1, 100, 400)
    h = np.abs(1 - (f / 30) ** 2 + 0.1j * f / 30)
    true = np.sqrt(0.02**2 + (6e-3 / h) ** 2)  # 0.063 at the notch
    r = true * (rng.normal(size=f.size) + 1j * rng.normal(size=f.size))
    est = floor_scatter(r, np.log(h))
    np.testing.assert_allclose(est, true, rtol=0.25)
    assert est[np.argmin(h)] > 2.5 * est[0]


def test_noise_scale_without_coherence_is_efficient():
    """Over 400 draws of white noise the scale measured without coherence scatters as
    little as the chi^2 it is compared with (<= 7 % on 600 points: theory 5.6 %), so a
    clean fit seldom reads as inconsistent."""
    rng = np.random.default_rng(4)
    ratios = []
    for _ in range(400):  # (draws, not frequencies)
        z = rng.normal(size=1200)
        sigma, phase, _ = scaled_sigma(z, np.ones(600), coherent=False)
        ratios.append(np.mean((z[:600] / sigma) ** 2))
    assert np.std(ratios) < 0.07 and abs(np.mean(ratios) - 1) < 0.02


# --------------------------------------------------------------------------- end to end
def _synth(dof: str, seed: int, points: int):
    params = load_config()
    rng = np.random.default_rng(seed)
    true, ip, _ = perturbed(params, 0.03, dof, rng, 0.1)
    m = synthesize(true, ip, np.geomspace(0.01, 100, points), dof, NoiseModel(), rng)
    return params, m


def test_no_coherence_invents_no_band_at_the_notch():
    """The same clean x data (their GAS notch near 48 Hz, the floor's coherence dip) with
    their coherence and without it (a DTT text export): the same verdict, and no band in
    the dip."""
    params, m = _synth("x", 2, 200)
    bare = validate_measurement(m.frequency_hz, m.values, None, "x", "dtt.txt")
    dip = m.frequency_hz[m.coherence < 0.95]
    results = [fit_measurement(Model(params, 0.03), d, max_effects=1) for d in (m, bare)]
    assert results[0].verdict == results[1].verdict == "no_missing_effect"
    for r in results:
        assert not any(b.stop_hz >= dip.min() and b.start_hz <= dip.max()
                       for b in (r.best or r.final).bands)


def test_rad_per_s_is_never_called_clean(tmp_path, no_figure_pixels):
    """hamsas synth's z data with the frequency column times 2 pi: the verdict line names
    the knobs moved (declared -> fitted) and rad/s; fit.json says so; the errors of the
    config as given, refitted and final are there, the first far above the others."""
    data = tmp_path / "z.csv"
    r = runner.invoke(app, ["synth", CONFIG, "--dof", "z", "--seed", "5", "--points", "150",
                            "-o", str(data)])
    assert r.exit_code == 0, r.output
    rows = [line.split(",") for line in data.read_text().splitlines()]
    rad = tmp_path / "z_rad.csv"
    rad.write_text("\n".join(",".join([repr(float(c[0]) * 2 * math.pi)] + c[1:])
                             if c[0][:1].isdigit() else ",".join(c) for c in rows) + "\n")
    out = tmp_path / "fit"
    r = runner.invoke(app, ["fit", CONFIG, str(rad), "--out", str(out), "--max-effects", "1"])
    assert r.exit_code == 0, r.output
    first = r.stdout.splitlines()[0]
    assert first.startswith("verdict: unexplained residual (likely input mistake: no effect "
                            "searched); implausible:"), first
    assert "gas.vertical.frequency_hz 0.03 -> " in first and "rad/s" in first
    report = json.loads((out / "fit.json").read_text())
    assert report["verdict"] != "no_missing_effect"
    assert "gas.vertical.frequency_hz" in {k["name"] for k in report["implausible_knobs"]}
    assert "rad/s" in report["plausibility_warning"]
    errors = report["errors"]
    assert errors["declared"]["error_db"] > 5 * errors["refitted"]["error_db"]
    assert errors["final"]["error_db"] <= errors["refitted"]["error_db"] * (1 + 1e-9)
    assert "declared (as given)" in r.stdout and "knob moved: gas.vertical.frequency_hz" in r.stdout


def test_a_form_whose_gain_rests_on_a_far_knob_is_not_decided():
    """The issue's x fit: the leg's centre of mass read from the bottom lowers the BIC by
    6.9 only with the little pendulum's wire at 4.4 mm against 30 mm."""
    from hamsas_cli.fit.forms import FormHypothesis
    from hamsas_cli.fit.report import FitResult, forms_summary

    wire = far_knobs([_P("little_pendulum.length_m", 0.0044, 2e-6, "m")],
                     {"little_pendulum.length_m": 0.03})
    dim = "ip.centre_of_mass_measured_from"
    forms = (FormHypothesis(dim, "top", 1000.0, 1.0, True, True),
             FormHypothesis(dim, "bottom", 993.1, 1.0, False, False, wire))
    fit = _fit(True)
    result = FitResult("x", np.ones(3), np.ones(3), np.ones(3), "", 1.0, 3, 3.0, 0, fit, fit,
                       (), "", forms=forms)
    ((_, chosen, how),) = forms_summary(result.forms)
    assert chosen == "top (declared)"
    assert "bottom lowers the BIC by 6.9 only with little_pendulum.length_m 0.03 -> 0.0044 m" in how
    assert how.endswith("not decided")


def test_a_declared_form_that_also_rests_on_a_far_knob_says_so_once():
    """Data of another DOF: the declared damping form keeps its place, but both it and the
    runner-up need a quality factor hundreds of times the declared one. The line says
    "not decided" once, and a dimensionless knob carries no unit."""
    from hamsas_cli.fit.forms import FormHypothesis
    from hamsas_cli.fit.report import forms_summary

    q = far_knobs([_P("ip.damping.quality_factor", 1000.0, 1.0, "1")],
                  {"ip.damping.quality_factor": 3.0})
    dim = "ip.damping.type"
    forms = (FormHypothesis(dim, "hysteretic", 1000.0, 1.0, True, True, q),
             FormHypothesis(dim, "viscous", 990.0, 1.0, False, False, q))
    ((_, chosen, how),) = forms_summary(forms)
    assert chosen == "hysteretic (declared)"
    assert not how.startswith("declared") and how.count("not decided") == 1
    assert "quality_factor 3 -> 1e+03 (3.3e+02x declared)" in how


def test_the_verdict_line_says_what_each_partial_effect_reached():
    from hamsas_cli.cli.fit import _verdict_line
    from hamsas_cli.fit.report import FitResult, Reach

    fit = _fit(False)
    result = FitResult("rx", np.ones(3), np.ones(3), np.ones(3), "", 1.0, 3, 3.0, 0, fit, fit,
                       (), "", "unexplained_residual", partial=("sensor_calibration(rx)",),
                       reached=(Reach("sensor_calibration(rx)", (1.21, 0.23), (3.0, 1.0)),))
    assert _verdict_line(result) == ("verdict: unexplained residual; partial: "
                                     "sensor_calibration(rx) 1.21 -> 0.23 dB")
    delay = replace(result, partial=("time_delay(z)",),
                    reached=(Reach("time_delay(z)", (5.86, 5.86), (41.0, 12.0)),))
    assert _verdict_line(delay).endswith("partial: time_delay(z) 5.86 -> 5.86 dB, 41 -> 12 deg")


def test_a_set_in_rad_per_s_is_no_clean_joint_model(tmp_path, no_figure_pixels):
    """Two files of one isolator with angular frequency under frequency_hz, fitted as a
    set: the joint knobs move ~2 pi, the set's verdict line names them and rad/s; each
    measurement's errors as given stand far above its refitted ones."""
    from hamsas_cli.fit.measurement import Measurement
    from hamsas_cli.io.measured import write_csv

    params = load_config()
    f = np.geomspace(0.01, 100, 60)
    for dof in ("z", "rx"):
        m = synthesize(params, 0.03, f, dof, NoiseModel(), np.random.default_rng(1))
        write_csv(tmp_path / f"{dof}.csv",
                  Measurement(2 * np.pi * f, m.values, m.coherence, dof, dof), [f"dof: {dof}"])
    (tmp_path / "set.yaml").write_text("measurements:\n  - file: z.csv\n  - file: rx.csv\n")
    r = runner.invoke(app, ["fit", CONFIG, str(tmp_path / "set.yaml"), "--out",
                            str(tmp_path / "j")])
    assert r.exit_code == 0, r.output
    first = r.stdout.splitlines()[0]
    assert first.startswith("verdict: unexplained residual (joint fit of 2 measurements; "
                            "likely input mistake: no effect searched); implausible: "
                            "gas.vertical.frequency_hz 0.03 -> "), first
    assert "rad/s" in first
    report = json.loads((tmp_path / "j" / "fit.json").read_text())
    assert "rad/s" in report["plausibility_warning"]
    for entry in report["measurements"]:
        errors = entry["errors"]
        assert errors["declared"]["error_db"] > 5 * errors["refitted"]["error_db"], errors


def test_a_band_within_chance_says_so_where_it_is_printed():
    """A band below the look-elsewhere threshold counts against no fit: its line says it is
    within what noise alone makes, a counted band's line is its description alone."""
    from hamsas_cli.cli.fit import _band_text
    from hamsas_cli.fit.residuals import ResidualBand

    band = ResidualBand(60.0, 64.0, 62.0, -0.13, 0.5, 4.76, "extra resonance near 62 Hz",
                        chance=True)
    assert _band_text(band) == ("extra resonance near 62 Hz (within chance: 4.8 sigma; "
                                "noise alone makes one somewhere)")
    assert _band_text(replace(band, chance=False)) == "extra resonance near 62 Hz"
