"""A resonance of the support frame under the IP feet (``support_resonance``): the factor
S(f) by hand, every command's response multiplied by it, and the fit naming it."""

from __future__ import annotations

import functools
import json
import math

import numpy as np
import pytest
from typer.testing import CliRunner

from hamsas_cli.cli.app import app
from hamsas_cli.config.edits import with_effects
from hamsas_cli.config.effects import Effects, SupportMode, SupportResonance
from hamsas_cli.config.parameters import load_config, to_yaml
from hamsas_cli.errors import ModelError
from hamsas_cli.fit import parallel
from hamsas_cli.fit.candidates import candidates
from hamsas_cli.fit.knobs import Model
from hamsas_cli.fit.loop import fit_measurement
from hamsas_cli.fit.synth import NoiseModel, synthesize, with_default_effect
from hamsas_cli.io.hdf5 import read_transmissibility
from hamsas_cli.model.assembly import assemble
from hamsas_cli.model.support import support_transmissibility
from hamsas_cli.solve.modes import modes
from hamsas_cli.solve.statespace import state_space
from hamsas_cli.solve.transmissibility import (
    ground_response,
    plotting_grid,
    transmissibility,
)

runner = CliRunner()


@pytest.mark.parametrize("q", [0.7, 5.0, 20.0, 300.0])
def test_support_factor_limits_by_hand(q):
    f0 = 20.0
    # Far below: the frame moves with the floor, S = 1 + O((f/f0)^2).
    np.testing.assert_allclose(support_transmissibility(np.array([1e-3]), f0, q), 1.0,
                               rtol=1e-8)
    # At f0: S = (1 + i/Q) / (i/Q) = 1 - iQ, so |S| = sqrt(1 + Q^2) exactly, phase -atan Q.
    s0 = support_transmissibility(np.array([f0]), f0, q)[0]
    assert abs(s0) == pytest.approx(math.sqrt(1 + q * q), rel=1e-12)
    assert s0 == pytest.approx(1 - 1j * q, rel=1e-12)
    # Far above: S -> (i r/Q) / (-r^2) = -i / (Q r), one decade down per decade (the
    # dashpot's force still reaches the frame), and -90 deg. The next term, -1/r^2, is
    # Q/r of it: 1e-3 at r = 1000 Q, 1e-4 at r = 1e4 Q.
    r = np.array([1e3 * q, 1e4 * q])
    s = support_transmissibility(r * f0, f0, q)
    assert np.log10(abs(s[1]) / abs(s[0])) == pytest.approx(-1.0, abs=1e-3)
    np.testing.assert_allclose(s, -1j / (q * r), rtol=1.1e-3)


def test_structural_loss_and_two_modes_by_hand():
    f0, q = 20.0, 50.0
    # A structural loss: S = (1 + i/Q) / (1 - r^2 + i/Q): 1 - iQ at f0 as the dashpot's,
    # and far above -(1 + i/Q) / r^2, two powers of f (the next term is 1/r^2 of it).
    s0 = support_transmissibility(np.array([f0]), f0, q, "hysteretic")[0]
    assert s0 == pytest.approx(1 - 1j * q, rel=1e-12)
    r = np.array([1e3, 1e4])
    s = support_transmissibility(r * f0, f0, q, "hysteretic")
    np.testing.assert_allclose(s, -(1 + 1j / q) / r**2, rtol=2e-6)
    # Two modes, S = 1 + (1 - w) r1^2 / D1 + w r2^2 / D2: a second mode at the first's
    # frequency is the first, whatever its share.
    f = np.geomspace(1.0, 300.0, 50)
    one = support_transmissibility(f, f0, q, "hysteretic")
    np.testing.assert_allclose(support_transmissibility(f, f0, q, "hysteretic", f0, 0.3),
                               one, rtol=1e-12)
    # A second mode a hundred times higher leaves the first its share: at f0,
    # S = 1 + (1 - w) / (i/Q) + w O(1e-4) = 1 - i (1 - w) Q.
    w = 0.3
    s1 = support_transmissibility(np.array([f0]), f0, q, "hysteretic", 100 * f0, w)[0]
    assert abs(s1 - (1 - 1j * (1 - w) * q)) < 1e-3
    # Far above both: r^2 / D -> -1 - (1 + i/Q) / r^2, so S -> -(1 + i/Q) ((1 - w) f1^2
    # + w f2^2) / f^2, one mode at the shares' mean square frequency.
    f2, big = 25.0, np.array([2e4, 2e5])
    s2 = support_transmissibility(big, f0, q, "hysteretic", f2, w)
    np.testing.assert_allclose(s2, -(1 + 1j / q) * ((1 - w) * f0**2 + w * f2**2) / big**2,
                               rtol=1e-5)
    with pytest.raises(ValueError, match="share"):
        SupportResonance(dof="x", frequency_hz=f0, quality_factor=q,
                         second_mode={"frequency_hz": f2, "share": 1.0})


def test_transmissibility_is_the_plain_one_times_s_by_hand(baseline):
    frame = SupportResonance(dof="x", frequency_hz=20.0, quality_factor=10.0)
    params = with_effects(baseline, support_resonance=[frame])
    f = np.array([0.05, 1.0, 20.0, 60.0])
    plain = transmissibility(assemble(baseline, 0.03), f).values
    framed = transmissibility(assemble(params, 0.03), f).values
    # S by hand at r = f/f0: r = 1 -> 1 - 10i; r = 3 -> (1 + 0.3i)/(-8 + 0.3i);
    # r = 0.05 -> (1 + 0.005i)/(0.9975 + 0.005i); r = 0.0025 -> ~1.
    s = np.array([(1 + 0.00025j) / (1 - 0.0025**2 + 0.00025j),
                  (1 + 0.005j) / (0.9975 + 0.005j), 1 - 10j, (1 + 0.3j) / (-8 + 0.3j)])
    np.testing.assert_allclose(framed[:, :, 0], plain[:, :, 0] * s[:, None], rtol=1e-9,
                               atol=1e-14)
    # The other ground columns are untouched (the frame moves in x only).
    # (The effects: path assembles in another order: couplings that are exactly 0 in the
    # plain model come out ~1e-15, assembly rounding.)
    np.testing.assert_allclose(framed[:, :, 1:], plain[:, :, 1:], rtol=1e-9, atol=1e-13)
    # The fit's column (one ground DOF) agrees.
    np.testing.assert_allclose(ground_response(assemble(params, 0.03), f, "x"),
                               framed[:, :, 0], rtol=1e-9, atol=1e-14)


def test_frame_is_no_coordinate_and_statespace_refuses_it(baseline):
    params = with_effects(baseline, support_resonance=[SupportResonance(
        dof="z", frequency_hz=20.0, quality_factor=20.0)])
    model = assemble(params, 0.03)
    plain = assemble(baseline, 0.03)
    assert model.coordinates == plain.coordinates
    np.testing.assert_allclose([m.frequency_hz for m in modes(model)],  # rounding only
                               [m.frequency_hz for m in modes(plain)], rtol=1e-12)
    with pytest.raises(ModelError, match="support_resonance"):
        state_space(model)
    # ...but a figure's grid holds its peak and half-power points (f0 (1 +- 1/2Q)).
    grid = plotting_grid(model, np.geomspace(1.0, 100.0, 5))
    assert {19.5, 20.0, 20.5} <= set(np.round(grid, 9))


def test_one_support_resonance_per_ground_dof():
    frame = SupportResonance(dof="x", frequency_hz=20.0, quality_factor=20.0)
    with pytest.raises(ValueError, match="one per ground DOF"):
        Effects(support_resonance=[frame, frame])


F = np.geomspace(0.01, 100, 200)
F_X = np.geomspace(0.01, 100, 150)  # x fits try more candidates: fewer points (both x
# frames: 37 a decade, 4 intervals between the two-mode frame's 18 and 23 Hz; 200 -> 150
# points took that fit from 11.4 to 8.9 s of CPU)


@functools.cache
def _framed_z():
    """z data of a 20 Hz, Q 20 support resonance (noise only: no perturbed knobs)."""
    true = with_default_effect(load_config(), "z", "support_resonance")  # 20 Hz, Q 20
    return synthesize(true, 0.03, F, "z", NoiseModel(), np.random.default_rng(7))


@functools.cache
def _framed_z_fit():
    """The fit of :func:`_framed_z` in this process (shared by the next two tests)."""
    return fit_measurement(Model(load_config(), 0.03), _framed_z())


def _own(fit):
    return {p.name.split(".", 1)[1]: p for p in fit.parameters
            if p.name.startswith("support_resonance.")}


def test_a_support_resonance_is_fitted_and_named(baseline):
    """A frame under the feet in x (20 Hz, Q 20, a dashpot) from an x file: no other
    element is a spring in series there, so the frame is named. Below ``r ~ Q`` a dashpot
    and a structural loss of the same Q differ by ``r/Q - 1/Q`` in the loss term only
    (< 0.3 dB here): either variant is the right claim."""
    true = with_default_effect(baseline, "x", "support_resonance")  # 20 Hz, Q 20
    data = synthesize(true, 0.03, F_X, "x", NoiseModel(), np.random.default_rng(7))
    result = fit_measurement(Model(baseline, 0.03), data)
    assert result.verdict == "effect_found", result.reason
    assert [e.split(",")[0].rstrip(")") for e in result.effects] == ["support_resonance(x"]
    # Within 4 standard uncertainties: the noise is the only error of these data (no
    # perturbed knobs), so the fitted values scatter about the truth by their uncertainty;
    # 4 sigma keeps a draw's chance of failing below 1e-4 per parameter.
    own = _own(result.final)
    for name, value in (("frequency_hz", 20.0), ("quality_factor", 20.0)):
        assert abs(own[name].value - value) <= 4 * own[name].uncertainty, (name, own[name])


def test_a_frame_with_two_close_modes_is_one_support_resonance(baseline):
    """A frame whose spring acts off its centre mixes two of its DOFs: two modes in x
    (18 and 23 Hz, a share of 0.35 in the second, one structural Q of 30). The fit names
    one frame of two modes, not a frame and a body's mode (issue 17's blind case), with
    every parameter within 4 standard uncertainties (as above)."""
    frame = SupportResonance(dof="x", frequency_hz=18.0, quality_factor=30.0,
                             loss="hysteretic", second_mode=SupportMode(frequency_hz=23.0,
                                                                        share=0.35))
    true = with_effects(baseline, support_resonance=[frame])
    data = synthesize(true, 0.03, F_X, "x", NoiseModel(), np.random.default_rng(9))
    result = fit_measurement(Model(baseline, 0.03), data)
    assert result.effects == ("support_resonance(x, hysteretic, 2 modes)",), result.reason
    assert result.verdict == "effect_found", result.reason
    own = _own(result.final)
    for name, value in (("frequency_hz", 18.0), ("quality_factor", 30.0),
                        ("second_frequency_hz", 23.0), ("second_share", 0.35)):
        assert abs(own[name].value - value) <= 4 * own[name].uncertainty, (name, own[name])


def test_a_frame_in_z_from_a_z_file_alone_is_ambiguous_with_the_little_pendulum():
    """In z the little pendulum's vertical mode is a spring in series under the GAS stage
    too (its response is a structural frame's factor to 0.06 dB, docs/fitting.md): from a
    z file alone the fit names both and claims neither; its best model is at the noise."""
    result = _framed_z_fit()
    assert result.verdict == "unexplained_residual", result.reason
    assert result.effects == (), result.reason
    assert {a.split("(")[0] for a in result.ambiguous} == {
        "support_resonance", "little_pendulum_vertical"}, result.reason
    assert result.best.consistent_with_noise, result.reason
    assert result.reason.startswith("ambiguous: "), result.reason


def test_a_structural_frame_in_rx_is_not_named_the_little_pendulum(baseline):
    """A frame in rx with a structural loss (14 Hz, Q 33) under GAS vertical springs off
    their declared values (notch 11.4 Hz for 20, 0.04 Hz for 0.03, Q 2.3 for 3), 400
    points: the refitted declared model first sends the notch to a bound, so the frame's
    structural variant, screened with the knobs held there, ranks under its dashpot. Only
    a full refit of each of the frame's variants (as of the claim's) compares it fairly
    with the little pendulum, a spring in series under the GAS stage too in rx: the
    structural frame, refitted, reaches the noise within the evidence a claim needs of
    it. Before, the frame's refitted variants (its two-mode one) left the pendulum 11 BIC
    ahead, beyond that evidence, and the fit named the pendulum (as blind case
    b20276775_009). Right: ambiguous, or the frame named."""
    plant = Model(baseline, 0.03).with_knobs({"gas.vertical.notch_frequency_hz": 11.4,
                                              "gas.vertical.frequency_hz": 0.04,
                                              "gas.vertical.damping.quality_factor": 2.3})
    frame = SupportResonance(dof="rx", frequency_hz=14.0, quality_factor=33.0,
                             loss="hysteretic")
    true = with_effects(plant.params, support_resonance=[frame])
    data = synthesize(true, 0.03, np.geomspace(0.01, 60, 400), "rx", NoiseModel(),
                      np.random.default_rng(4))
    result = fit_measurement(Model(baseline, 0.03), data)
    assert "little_pendulum_vertical" not in result.effects, result.reason
    assert result.effects or {a.split("(")[0] for a in result.ambiguous} == {
        "support_resonance", "little_pendulum_vertical"}, result.reason
    assert (result.best or result.final).consistent_with_noise, result.reason
    structural = [c for c in result.candidates if c.label == "support_resonance(rx, hysteretic)"]
    assert structural and structural[0].refitted, [c.label for c in result.candidates]


def test_a_fit_forked_is_the_fit_in_process(monkeypatch):
    """The same fit with the parallel map forked, as the command runs it (the suite fits
    in process, conftest.py): the workers start from the fork's caches and lose what they
    measure, which must change the time only: the same candidates, effect, parameters and
    chi^2, exactly (the same arithmetic)."""
    here = _framed_z_fit()  # in process (the suite's setting), before forking
    monkeypatch.setattr(parallel, "PROCESSES", 2)
    forked = fit_measurement(Model(load_config(), 0.03), _framed_z())
    assert forked.effects == here.effects, forked.reason
    assert forked.ambiguous == here.ambiguous != (), forked.reason
    assert [(p.name, p.value, p.uncertainty) for p in forked.final.parameters] == [
        (p.name, p.value, p.uncertainty) for p in here.final.parameters]
    assert (forked.final.chi2, forked.baseline.chi2) == (here.final.chi2, here.baseline.chi2)
    assert [(c.fit.label, c.delta_bic) for c in forked.candidates] == [
        (c.fit.label, c.delta_bic) for c in here.candidates]


def test_a_clean_measurement_claims_no_support_resonance(baseline):
    data = synthesize(baseline, 0.03, F, "z", NoiseModel(), np.random.default_rng(8))
    result = fit_measurement(Model(baseline, 0.03), data)
    assert result.effects == (), result.reason


def test_the_candidate_is_for_the_ground_dof_driven(baseline):
    effects = [c.effect for c in candidates(baseline, "x", input="rz")]
    # one frame, two variants without a residual peak: a dashpot, a structural loss (two
    # modes are tried from a peak of the residual in 3-200 Hz)
    assert [e.where for e in effects if e.kind == "support_resonance"] == ["rz"] * 2
    framed = with_effects(baseline, support_resonance=[SupportResonance(
        dof="x", frequency_hz=20.0, quality_factor=20.0)])
    assert not [c for c in candidates(framed, "x") if c.effect.kind == "support_resonance"]


def _framed_config(tmp_path, baseline):
    frame = SupportResonance(dof="y", frequency_hz=20.0, quality_factor=10.0)
    path = tmp_path / "framed.yaml"
    path.write_text(to_yaml(with_effects(baseline, support_resonance=[frame])))
    return path


def test_the_transmissibility_command_multiplies_the_driven_column_by_s(tmp_path, baseline,
                                                                       no_figure_pixels):
    config = _framed_config(tmp_path, baseline)
    args = ["transmissibility", "--points", "64", "--ip-freq", "0.03"]
    assert runner.invoke(app, [*args, str(config), "--out", str(tmp_path / "a")]).exit_code == 0
    assert runner.invoke(app, [*args, "--out", str(tmp_path / "b")]).exit_code == 0
    framed = read_transmissibility(next((tmp_path / "a").rglob("*.h5"))).result
    plain = read_transmissibility(next((tmp_path / "b").rglob("*.h5"))).result
    f = framed.frequency_hz
    r = f / 20.0
    s = (1 + 1j * r / 10) / (1 - r**2 + 1j * r / 10)  # the frame's S, written out here
    np.testing.assert_allclose(framed.element("y"), plain.element("y") * s, rtol=1e-9,
                               atol=1e-14)
    np.testing.assert_allclose(framed.element("x"), plain.element("x"), rtol=1e-9)


def test_statespace_refuses_a_support_frame_in_one_line(tmp_path, baseline):
    result = runner.invoke(app, ["statespace", str(_framed_config(tmp_path, baseline)),
                                 "--ip-freq", "0.03", "-o", str(tmp_path / "ss.h5")])
    assert result.exit_code == 2
    assert "support_resonance" in result.output and "Traceback" not in result.output
    assert not (tmp_path / "ss.h5").exists()


def test_synth_adds_a_support_resonance(tmp_path):
    out = tmp_path / "d.csv"
    result = runner.invoke(app, ["synth", "--dof", "x", "--effect", "support_resonance",
                                 "--points", "50", "-o", str(out)])
    assert result.exit_code == 0, result.output
    truth = json.loads((tmp_path / "d.truth.json").read_text())
    assert truth["effects"]["support_resonance"] == [
        {"dof": "x", "frequency_hz": 20.0, "quality_factor": 20.0, "loss": "viscous",
         "second_mode": None}]


def test_an_off_diagonal_entry_driven_in_the_frame_dof_carries_s(baseline):
    # A joint fit's entry "x read, rz driven" is a Forward with input rz (fit/lsq.py): the
    # frame under the feet in rz multiplies it, and leaves the x-driven entry alone.
    from hamsas_cli.config.edits import cross_coupled
    from hamsas_cli.fit.forward import Forward
    from hamsas_cli.fit.sensor import measured_response

    coupled = cross_coupled(baseline, "x", "rz", 0.2)
    framed = with_effects(coupled, support_resonance=[SupportResonance(
        dof="rz", frequency_hz=20.0, quality_factor=10.0)])
    r = F / 20.0
    s = (1 + 0.1j * r) / (1 - r**2 + 0.1j * r)
    for input, factor in (("rz", s), ("x", 1.0)):
        forward = Forward(F, "x", lambda x: Model(framed, 0.03), np.zeros(1), input=input)
        plain = measured_response(coupled, 0.03, F, "x", input)
        # The same linear systems by two assembly routes (effects: or not): rounding only,
        # but an asymmetry coupling near DC is a cancellation of O(1) terms (3e-5 of them at
        # 10 mHz), which lifts 1e-16 rounding to ~1e-8 of it.
        np.testing.assert_allclose(forward.response(np.zeros(1)), plain * factor,
                                   rtol=1e-7, atol=1e-14)
