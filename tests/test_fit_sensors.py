"""Several readout effects of one kind in a set: each sensor its own (issue 17 item 2).

Three x measurements of the declared isolator read by sensors x_s1, x_s2, x_s3 and fitted
as one set; the truths are what the data were made with, not what the fit returns.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from hamsas_cli.config import load_config
from hamsas_cli.config.edits import with_effects
from hamsas_cli.config.effects import TimeDelay
from hamsas_cli.fit.effects import Effect
from hamsas_cli.fit.joint import JointFit, fit_measurements
from hamsas_cli.fit.knobs import Model
from hamsas_cli.fit.lsq import Objective
from hamsas_cli.fit.measurement import MeasurementSet, SetEntry
from hamsas_cli.fit.problem import Part, Problem
from hamsas_cli.fit.set_verdict import entry_fits
from hamsas_cli.fit.synth import NoiseModel, synthesize
from hamsas_cli.io.fit import parameters_report

F_IP = 0.03
SENSORS = ("x_s1", "x_s2", "x_s3")
F = np.geomspace(0.01, 100, 70)  # down to where the table follows the ground: a flat gain
# shows there as a flat offset of |H| = 1
WITHIN = 4.0
"""A size within this many of its standard uncertainties of the truth: a Gaussian estimate
misses by more 0.006 % of the time (seeded, so never here unless the fit or its sigma is
wrong)."""


def _fitted(params_of, gain_of, seed: int, sensors: tuple[str, ...] = SENSORS) -> JointFit:
    """The set of ``sensors`` (x_s1..3), each synthesized from ``params_of(sensor)`` and its reading
    scaled by ``gain_of(sensor)`` (a gain scales the reading, not its scatter), fitted."""
    params = load_config()
    rng = np.random.default_rng(seed)
    entries = []
    for s in sensors:
        m = synthesize(params_of(params, s), F_IP, F, "x", NoiseModel(), rng, f"{s}.csv")
        entries.append(SetEntry(replace(m, values=gain_of(s) * m.values), "x", "x", s,
                                f"{s}.csv"))
    return fit_measurements(Model(params, F_IP), MeasurementSet(tuple(entries), "set",
                                                                "set.yaml"), max_effects=2)


def _own(joint, effect: Effect) -> dict[str, object]:
    """The own fitted parameters of ``effect`` (by their effect, not their names)."""
    return {p.own: p for p in joint.fit.parameters if p.effect == effect}


def test_two_sensors_with_their_own_gain_are_both_named_and_sized():
    """x_s1 reads 4 % high and x_s3 6 % low: two flat gains, each on its own sensor, each
    within 4 sigma of its truth; x_s2's readings are untouched (one model, one grid: its
    final response is x_s1's divided by x_s1's gain, exactly)."""
    truth = {"x_s1": 1.04, "x_s2": 1.0, "x_s3": 0.94}
    joint = _fitted(lambda p, s: p, truth.get, seed=41)
    assert set(joint.fit.effects) == {Effect("sensor_gain", "x_s1"),
                                      Effect("sensor_gain", "x_s3")}, joint.reason
    for s in ("x_s1", "x_s3"):
        gain = _own(joint, Effect("sensor_gain", s))["gain"]
        assert abs(gain.value - truth[s]) < WITHIN * gain.uncertainty, (s, gain)
    names = [p.name for p in joint.fit.parameters]
    assert len(names) == len(set(names))  # one name per parameter (fit.json's keys)
    effects = [v["effect"] for v in parameters_report(joint.fit).values() if v["effect"]]
    assert sorted(effects) == ["sensor_gain(x_s1)", "sensor_gain(x_s3)"]  # each says its own
    # the BIC counts each gain once: the knobs, two gains and one per claim (the choice of
    # the candidate, rounds._scores)
    knobs = sum(p.effect is None for p in joint.fit.parameters)
    assert joint.fit.n_parameters == knobs + 2 + len(joint.claimed)
    gains = {p.effect.where: p.value for p in joint.fit.parameters if p.effect is not None}
    final = [fit.response for fit in entry_fits(joint)]
    assert np.allclose(final[0], gains["x_s1"] * final[1], rtol=1e-12, atol=0)
    assert np.allclose(final[2], gains["x_s3"] * final[1], rtol=1e-12, atol=0)
    assert all(fit.consistent_with_noise for fit in entry_fits(joint))


def test_clean_sensors_claim_nothing():
    joint = _fitted(lambda p, s: p, lambda s: 1.0, seed=42)
    assert joint.fit.effects == () and not joint.claimed, joint.reason


def test_two_sensors_with_effects_of_different_kinds():
    """x_s1 reads 5 % high, x_s3's readout is 3 ms late (a phase lag 2 pi f t: 108 deg at
    100 Hz). Each effect on its own sensor, each size within 4 sigma (the gain against the
    model's |H| = 1 where the table follows the ground: no clean sensor needed)."""
    def params_of(p, s):
        return with_effects(p, time_delay=[TimeDelay(dof="x", delay_s=3e-3)]) \
            if s == "x_s3" else p

    joint = _fitted(params_of, lambda s: 1.05 if s == "x_s1" else 1.0, seed=43,
                    sensors=("x_s1", "x_s3"))
    assert set(joint.fit.effects) == {Effect("sensor_gain", "x_s1"),
                                      Effect("time_delay", "x_s3")}, joint.reason
    gain = _own(joint, Effect("sensor_gain", "x_s1"))["gain"]
    delay = _own(joint, Effect("time_delay", "x_s3"))["delay_s"]
    assert abs(gain.value - 1.05) < WITHIN * gain.uncertainty, gain
    assert abs(delay.value - 3e-3) < WITHIN * delay.uncertainty, delay
    delays = joint.fit.model.params.effects.time_delay
    assert [(d.dof, d.sensor) for d in delays] == [("x", "x_s3")]


def test_two_gains_are_each_the_weighted_mean_of_their_block():
    """The profiled gains by hand: data = model x g_b on block b, so the residual's real
    part is ln g_b there and the profile removes it exactly; ln g_b is the weighted mean of
    Re r over block b (its own weights, not the other block's)."""
    f = np.geomspace(1, 10, 6)
    parts = tuple(Part("x", "x", s, s, 2 * k, 2 * k + 2, True)
                  for k, s in enumerate(SENSORS))
    params = load_config()
    model = Model(params, F_IP)
    problem = Problem(parts, f, np.zeros(6, dtype=complex), np.array([1, 2, 1, 1, 3, 1.0]))
    response = problem.response(model)
    g = {"x_s1": 1.04, "x_s3": 0.94}
    data = np.log(response) + np.r_[np.log(g["x_s1"]) + [0.01, -0.02], 0, 0,
                                    np.log(g["x_s3"]) + [0.03, 0.0]]
    problem = replace(problem, data_log=data)
    o = Objective(problem, (), (), lambda v: model, ("x_s1", "x_s3"))
    w = 1 / problem.sigma**2
    expected = [np.log(g["x_s1"]) + (0.01 * w[0] - 0.02 * w[1]) / (w[0] + w[1]),
                np.log(g["x_s3"]) + (0.03 * w[4]) / (w[4] + w[5])]
    gains, columns = o.gains_and_columns(np.zeros(0))
    assert np.log(gains) == pytest.approx(expected, abs=1e-12)
    # d z / d ln g_b: -1 / sigma on block b's magnitude rows, 0 elsewhere
    assert np.array_equal(columns[:6, 0], -np.r_[1 / problem.sigma[:2], np.zeros(4)])
    assert np.array_equal(columns[:6, 1], -np.r_[np.zeros(4), 1 / problem.sigma[4:]])
    assert not np.any(columns[6:])


def test_a_joint_candidate_starts_from_every_pair_of_its_two_candidates_starts():
    """Two effects refitted as one (claimed_candidate, the set's coupling pair) start where
    each alone would: every pair of the two candidates' starting points, under the names
    the joint's knobs carry. Its starts were one empty point, so a refit of two claimed
    elements in forms chosen again (loop._own_refitted) ended in a KeyError."""
    from hamsas_cli.fit.candidate import joint_candidate
    from hamsas_cli.fit.readout_candidates import (
        calibration_candidates,
        sensor_coupling_candidates,
    )

    params = load_config()
    first = calibration_candidates(params, "x")[0]
    second = sensor_coupling_candidates(params, "x", ("rz",))[0]
    joint = joint_candidate(first, second)
    assert len(joint.starts) == len(first.starts) * len(second.starts)
    names = {k.name for k in joint.knobs}
    expected = [{**{f"sensor_calibration.{k}": v for k, v in a.items()},
                 **{f"sensor_coupling.{k}": v for k, v in b.items()}}
                for a in first.starts for b in second.starts]
    assert list(joint.starts) == expected
    assert all(set(start) == names for start in joint.starts)
