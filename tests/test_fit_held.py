"""A knob the data do not carry is held at its declared value, not called far (issue 17
item 4, docs/fitting.md "Plausibility before confidence").

The GAS vertical notch sits above the measured band: below 1 Hz its share of |T_zz| is
at most (f / f_n)^2 = (1 / 20)^2 = 0.25 % (0.02 dB), a tenth of the 0.2 dB noise of one
point, and wherever the fit puts it above ~10 Hz the residuals hardly move. A notch sent
to its 500 Hz bound there says nothing about the notch; a z file with a support-frame
resonance (which the declared model cannot make) pushes it to a bound as well. Both must
keep it declared, and the refit must not end worse than the config as given.
"""

from __future__ import annotations

import json
import math

import numpy as np
from typer.testing import CliRunner

from hamsas_cli.cli.root import app
from hamsas_cli.config import load_config
from hamsas_cli.config.edits import updated
from hamsas_cli.fit.knobs import Model
from hamsas_cli.fit.loop import first_problem, fit_measurement
from hamsas_cli.fit.modelfit import FittedParameter, fit_model, other_modes, score
from hamsas_cli.fit.plausibility import far_knobs, held_at_declared
from hamsas_cli.fit.problem import Part
from hamsas_cli.fit.synth import NoiseModel, synthesize

runner = CliRunner()
CONFIG = "configs/baseline.yaml"
NOTCH = "gas.vertical.notch_frequency_hz"


def _notch_above_the_band(seed: int = 1, points: int = 150):
    """z data of the declared isolator up to 1 Hz, its true notch at 80 Hz (4x declared)."""
    params = load_config()
    true = updated(params, {NOTCH: 80.0})
    m = synthesize(true, 0.03, np.geomspace(0.01, 1.0, points), "z", NoiseModel(),
                   np.random.default_rng(seed))
    return params, m


def test_a_knob_at_its_bound_the_data_do_not_carry_is_held_at_declared():
    """The declared model's fit with the notch put at its 500 Hz bound, the other knobs
    free: holding the notch at 20 Hz costs chi^2 ~ 0.1 (the sum over the points of
    ((f/20)^2 / sigma)^2, sigma = 0.2 dB = 0.023 neper: ~8 points-worth of f^4 near 1 Hz
    over 1.6e5, / 5.3e-4), far below one parameter's BIC price ln N = ln 300 = 5.7: it is
    held, the fit keeps one knob fewer, and nothing is far."""
    params, m = _notch_above_the_band()
    model = Model(params, 0.03)
    part = Part("z", "z", "z", "test", 0, len(m), True)
    problem, _, _ = first_problem(model, m, part, 10)
    knobs = problem.knobs(params)
    modes_of = other_modes(model, problem)
    free = tuple(k for k in knobs if k.name != NOTCH)
    fit = fit_model(problem, model.with_knobs({NOTCH: 500.0}), free, None, (), 0, modes_of)
    notch = next(k for k in knobs if k.name == NOTCH)
    at_bound = score(problem, "baseline", (), fit.model, fit.parameters + (
        FittedParameter(NOTCH, 500.0, math.inf, "Hz", 20.0, notch.lower, notch.upper),),
        len(knobs), modes_of)
    declared = {k.name: model.knob(k.name) for k in knobs}
    assert far_knobs(at_bound.parameters, declared)  # (the old rule: implausible)
    held_fit, still, (held,) = held_at_declared(problem, at_bound, knobs, declared, modes_of)
    assert held.name == NOTCH and held.at_bound and held.declared == 20.0
    assert held.price == math.log(2 * len(m))  # at the noise: ln N itself
    assert held.cost < 1.0  # ~0.1 by hand, a factor 10 for the noise draw
    assert held_fit.model.knob(NOTCH) == 20.0 and NOTCH not in {k.name for k in still}
    assert held_fit.n_parameters == len(knobs)  # (still counted: the rounds free it)
    assert not far_knobs(held_fit.parameters, declared)
    assert "held at 20 Hz (fitted 500 Hz, at its bound" in held.text


def test_a_notch_far_above_the_band_is_no_missing_effect():
    """The whole fit of those data: the declared model refitted is at the noise and no
    knob is called far (the notch, whatever the fit made of it, is either held at 20 Hz
    or within its factor), so the verdict is no missing effect."""
    params, m = _notch_above_the_band()
    result = fit_measurement(Model(params, 0.03), m, max_effects=1)
    assert result.verdict == "no_missing_effect", result.reason
    assert not result.implausible
    notch = result.final.model.knob(NOTCH)
    assert notch == 20.0 if NOTCH in {h.name for h in result.held} else 10.0 <= notch <= 40.0


def test_a_refit_never_ends_worse_than_the_config_as_given(tmp_path, no_figure_pixels):
    """hamsas synth's z data with a support-frame resonance (20 Hz, Q 20), which the
    declared model cannot make: the refit without an effect pushed the GAS notch to a
    bound (2 Hz) to mimic it and ended at a larger magnitude error than the config as
    given (4.88 -> 5.52 dB; its chi^2, magnitude and phase, had fallen). The notch is held
    at its declared 20 Hz, the refit's chi^2 and magnitude error are no worse than as
    given, and no knob is implausible."""
    data = tmp_path / "z.csv"
    r = runner.invoke(app, ["synth", CONFIG, "--dof", "z", "--effect", "support_resonance",
                            "--seed", "1", "--points", "150", "-o", str(data)])
    assert r.exit_code == 0, r.output
    out = tmp_path / "fit"
    r = runner.invoke(app, ["fit", CONFIG, str(data), "--out", str(out), "--max-effects", "1"])
    assert r.exit_code == 0, r.output
    report = json.loads((out / "fit.json").read_text())
    assert report["implausible_knobs"] == [] and "implausible" not in r.stdout
    assert NOTCH in {k["name"] for k in report["held_knobs"]}
    assert f"knob held: {NOTCH} held at 20 Hz" in r.stdout
    assert report["baseline"]["chi2"] <= report["declared"]["chi2"]
    errors = report["errors"]
    assert errors["refitted"]["error_db"] <= errors["declared"]["error_db"]
    # one account: the gain and errors the reason states, and every round-1 candidate's
    # delta_bic, are against the held baseline the table shows (its BIC minus theirs)
    base = report["baseline"]
    first = report["effect_steps"][0]["label"]
    claim = next(c for c in report["candidates"] if c["label"] == first)
    gain = base["bic"] - claim["criterion"]["bic"]
    assert (f"{claim['label']} lowers the BIC by {gain:.1f} (error {base['error_db']:.3g} "
            f"-> {claim['error_db']:.3g} dB; tested against") in report["reason"]
    for c in report["candidates"]:  # (to float rounding of numbers near 3e5)
        assert math.isclose(c["criterion"]["delta_bic"], base["bic"] - c["criterion"]["bic"],
                            rel_tol=0, abs_tol=1e-6 * base["bic"])


# --------------------------------------------------------------------------- a pair
def test_each_member_of_a_claimed_pair_must_earn_its_own_bic_gain():
    """Two effects claimed round after round, neither's size vanished: the second alone
    (refitted, every knob) is claimed when the pair lowers the BIC by less than the
    evidence a claim needs against it (10 x max(1, chi^2_red): 8 here, at the noise), and
    the pair is kept when it lowers it by 12. Hand-made fits: the rule, not a fit."""
    from dataclasses import dataclass as _dataclass
    from types import SimpleNamespace

    from hamsas_cli.fit.effects import Effect
    from hamsas_cli.fit.modelfit import CandidateScore
    from hamsas_cli.fit.rounds import Found, _one_left

    @_dataclass(frozen=True)
    class _Cand:  # what _one_left reads of a candidate
        effect: Effect
        starts: tuple
        label: str

        @property
        def effects(self):
            return (self.effect,)

    model = Model(load_config(), 0.03)
    tilt, cal = Effect("tilt_coupling", ""), Effect("sensor_calibration", "x")
    first, second = _Cand(tilt, ({},), "tilt_coupling"), _Cand(cal, ({},), "cal(x)")

    def fit(bic):
        return SimpleNamespace(bic=bic, reduced_chi2=1.0, parameters=(), model=model,
                               error_db=0.2, effects=(), n_parameters=7)

    for alone_bic, dropped in ((1008.0, True), (1012.0, False)):
        base, pair = fit(5000.0), fit(1000.0)
        found = Found(pair, base, accepted=[CandidateScore(1, tilt, pair, 3000.0, True),
                                            CandidateScore(2, cal, pair, 1000.0, True)])
        s = SimpleNamespace(names=set(), knobs=(), fit=lambda *a, b=alone_bic, **k: fit(b))
        assert _one_left(s, found, second, first, pair,
                         "does not earn its own BIC gain") is dropped
        if dropped:
            assert [a.effects for a in found.accepted] == [(cal,)]
            assert found.current.bic == alone_bic
            assert "tilt_coupling does not earn its own BIC gain: cal(x) alone" in found.reason
        else:
            assert len(found.accepted) == 2 and found.current is pair


def test_a_pair_tests_its_first_claimed_member_first(monkeypatch):
    """The pair's members tested in claim order: the first-claimed one dropped first (the
    second kept alone), then the second; one already tested for a vanished size is not
    tested again. Hand-made fits, _one_left replaced by a recorder that keeps both."""
    from dataclasses import dataclass as _dataclass
    from types import SimpleNamespace

    from hamsas_cli.fit import rounds
    from hamsas_cli.fit.effects import Effect
    from hamsas_cli.fit.modelfit import CandidateScore

    @_dataclass(frozen=True)
    class _Joint:  # what _refit_both reads of the joined candidate
        knobs: tuple = ()
        flat_gains: int = 0
        starts: tuple = ()

    model = Model(load_config(), 0.03)
    tilt, cal = Effect("tilt_coupling", ""), Effect("sensor_calibration", "x")
    first, second = (SimpleNamespace(effect=e, effects=(e,)) for e in (tilt, cal))

    def fit(bic):
        return SimpleNamespace(bic=bic, parameters=(), model=model, n_parameters=0, effects=())

    both = fit(2000.0)  # worse than the pair as claimed: kept as it was
    monkeypatch.setattr(rounds, "joint_candidate", lambda *a: _Joint())
    for vanished, order in (((), [(tilt, cal), (cal, tilt)]),
                            ((tilt,), [(tilt, cal, ""), (cal, tilt)])):
        calls = []

        def one_left(s, found, keep, gone, pair, why="", log=calls):
            log.append((gone.effect, keep.effect) + (() if why else ("",)))
            return False

        monkeypatch.setattr(rounds, "_one_left", one_left)
        monkeypatch.setattr(rounds, "vanished", lambda e, f, v=vanished: e in v and "gone")
        pair = fit(1000.0)
        found = rounds.Found(pair, fit(5000.0), accepted=[
            CandidateScore(1, tilt, pair, 3000.0, True), CandidateScore(2, cal, pair, 1000.0,
                                                                          True)])
        s = SimpleNamespace(names=set(), knobs=(), fit=lambda *a, **k: both)
        rounds._refit_both(s, found, {(tilt,): first, (cal,): second})
        assert calls == order


def test_a_knob_whose_held_refit_fails_is_not_held(monkeypatch):
    """A knob at a bound of a model off the noise is held whatever the cost, but only on a
    refit that worked: one whose chi^2 is NaN (a failed model) holds nothing, and the fit
    given is returned as it is (a NaN cost would also make fit.json refuse to be written)."""
    from types import SimpleNamespace

    from hamsas_cli.fit import plausibility

    notch = FittedParameter(NOTCH, 500.0, math.inf, "Hz", 20.0, 2.0, 500.0)
    assert notch.at_bound  # (at its upper bound: the wall rule would hold it)
    model = Model(load_config(), 0.03)
    fit = SimpleNamespace(effects=(), parameters=(notch,), model=model, chi2=1e4,
                          reduced_chi2=50.0, consistent_with_noise=False)
    failed = SimpleNamespace(chi2=math.nan)
    monkeypatch.setattr(plausibility, "fit_model", lambda *a, **k: failed)
    problem = SimpleNamespace(sigma=np.full(100, 0.02))
    knob = SimpleNamespace(name=NOTCH)
    out, still, held = held_at_declared(problem, fit, (knob,), {NOTCH: 20.0}, {})
    assert out is fit and still == (knob,) and held == ()


def test_a_refit_from_a_screening_already_made_is_the_one_that_screens_again():
    """The rounds refit a candidate from the stuck knobs' declared values starting from the
    screening they made there (``fit_model(screened=)``, from :func:`screen_fit`), instead
    of screening it again: both must be the same fits. The screening-only fit
    ``screen_fit`` gives is ``fit_model``'s, and the refit from its screening is the refit
    that screens again, every number (a candidate of z, from a notch moved off declared)."""
    from hamsas_cli.fit.candidates import candidates
    from hamsas_cli.fit.modelfit import screen_fit

    params, m = _notch_above_the_band(points=60)
    model = Model(params, 0.03)
    problem, _, _ = first_problem(model, m, Part("z", "z", "z", "test", 0, len(m), True), 10)
    knobs = problem.knobs(params)
    modes_of = other_modes(model, problem)
    base = model.with_knobs({NOTCH: 30.0})
    candidate = candidates(params, "z", f_min_hz=0.01, f_max_hz=1.0)[0]
    args = (problem, base, knobs, candidate, candidate.effects, 0, modes_of)

    def numbers(fit):
        return repr(fit.parameters), fit.chi2, fit.response.tobytes()

    screened, screening = screen_fit(*args)
    assert numbers(screened) == numbers(fit_model(*args, screen_only=True))
    assert numbers(fit_model(*args, max_nfev=6, screened=screening)) == numbers(
        fit_model(*args, max_nfev=6))
