"""The joint fit (issue 17 item 2): one set of knobs fitted to several measurements at once.

Truths are built here (the declared model with its knobs perturbed, ``synth``'s noise); the
fit gets the declared model and the measurements.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from hamsas_cli.config import load_config
from hamsas_cli.fit.joint import fit_measurements
from hamsas_cli.fit.knobs import Model, active_knobs
from hamsas_cli.fit.measurement import MeasurementSet, SetEntry
from hamsas_cli.fit.problem import Part, Problem
from hamsas_cli.fit.residuals import LINE_SIGMA
from hamsas_cli.fit.set_verdict import disagreements, entry_fits, set_verdict, single_fits
from hamsas_cli.fit.synth import NoiseModel, perturbed, synthesize, with_default_effect

F_IP = 0.03
SHARED = "gas.vertical.frequency_hz"


@pytest.fixture(scope="module")
def case():
    """z and rx of one isolator (both set by the GAS vertical springs), 200 points each."""
    params = load_config()
    rng = np.random.default_rng(21)
    true, f_ip, values = perturbed(params, F_IP, "z", rng, 0.1)
    f = np.geomspace(0.05, 50, 200)
    entries = tuple(SetEntry(synthesize(true, f_ip, f, d, NoiseModel(), rng, f"{d}.csv"), d, d,
                             f"table.{d}", f"{d}.csv") for d in ("z", "rx"))
    return params, values, entries


@pytest.fixture(scope="module")
def case_joint(case):
    """The joint fit of ``case`` (z and rx together), shared by the next two tests."""
    params, _, entries = case
    return fit_measurements(Model(params, F_IP), MeasurementSet(entries, "set", "set.yaml"))


def test_a_knob_shared_by_two_measurements_is_fitted_once_and_recovered(case, case_joint):
    params, truth, entries = case
    joint = case_joint
    # One value per knob: z's and rx's knobs are the same three, each fitted once.
    assert [p.name for p in joint.fit.parameters] == [k.name for k in active_knobs(params, "z")]
    assert [(p.dof, p.start, p.stop) for p in joint.problem.parts] == [("z", 0, 200),
                                                                     ("rx", 200, 400)]
    p = joint.parameter(SHARED)
    # Within 3 sigma of the truth: a Gaussian estimate misses it by more 0.3 % of the time
    # (seeded, so never here unless the fit or its uncertainty is wrong).
    assert abs(p.value - truth[SHARED]) < 3 * p.uncertainty, (p, truth[SHARED])
    assert joint.fit.consistent_with_noise, joint.fit.reduced_chi2
    # Both measurements constrain it: tighter than either alone (uncertainties from the
    # joint Jacobian, not the first measurement's).
    for entry in entries:
        alone = fit_measurements(Model(params, F_IP), MeasurementSet((entry,), entry.dof,
                                                                     entry.file))
        assert p.uncertainty < alone.parameter(SHARED).uncertainty, entry.dof


def test_single_fits_of_one_truth_agree_and_of_two_truths_disagree(case, case_joint):
    params, truth, entries = case
    declared = Model(params, F_IP)
    agreeing = MeasurementSet(entries, "set", "set.yaml")
    assert disagreements(agreeing, single_fits(declared, agreeing)) == ()
    joint = case_joint
    fits = entry_fits(joint)
    assert set_verdict(joint, agreeing, fits)[0] == "no_missing_effect"
    # rx measured on a GAS spring 2 % stiffer in frequency than z's: something the model
    # lacks (the knob's relative σ alone is ~1e-4, so 2 % is far beyond 3 combined σ).
    f = entries[1].measurement.frequency_hz
    rx_truth = Model(params, F_IP).with_knobs({**truth, SHARED: truth[SHARED] * 1.02})
    rx = synthesize(rx_truth.params, rx_truth.ip_frequency_hz, f, "rx", NoiseModel(),
                    np.random.default_rng(22), "rx.csv")
    apart_set = MeasurementSet((entries[0], SetEntry(rx, "rx", "rx", "table.rx", "rx.csv")),
                               "set", "set.yaml")
    found = disagreements(apart_set, single_fits(declared, apart_set))
    assert SHARED in [d.knob for d in found], found
    d = next(d for d in found if d.knob == SHARED)
    assert [v[0] for v in d.values] == ["z.csv", "rx.csv"] and d.separation > 3
    (_, z_value, _), (_, rx_value, _) = d.values
    assert rx_value / z_value == pytest.approx(1.02, abs=0.005)  # each file its own truth
    # The verdict cannot be "no missing effect" while a disagreement stands unexplained,
    # even with every measurement at its noise.
    verdict, reason = set_verdict(joint, agreeing, fits, found)
    assert verdict == "unexplained_residual" and f"disagree on {SHARED}" in reason


def test_a_gain_error_of_one_sensor_is_named_on_that_sensor_only():
    """x, y and z of one perturbed truth, the y sensor reading 5 % high: the candidates of
    every DOF are tried on the whole set, and the flat gain is claimed on y alone."""
    params = load_config()
    rng = np.random.default_rng(31)
    true, f_ip, _ = perturbed(params, F_IP, "x", rng, 0.1)
    true, f_ip, _ = perturbed(true, f_ip, "z", rng, 0.1)
    f = np.geomspace(0.01, 100, 120)  # down to where the table follows the ground
    entries = []
    for d in ("x", "y", "z"):
        m = synthesize(true, f_ip, f, d, NoiseModel(), rng, f"{d}.csv")
        if d == "y":  # the gain scales the reading, not its scatter
            m = replace(m, values=1.05 * m.values)
        entries.append(SetEntry(m, d, d, f"table.{d}", f"{d}.csv"))
    measurements = MeasurementSet(tuple(entries), "set", "set.yaml")
    joint = fit_measurements(Model(params, F_IP), measurements, max_effects=2)
    assert joint.fit.effect_labels == ("sensor_gain(y)",), joint.reason
    gain = joint.parameter("sensor_gain.gain")
    # Within 3 sigma (0.27 % for a Gaussian estimate; seeded).
    assert abs(gain.value - 1.05) < 3 * gain.uncertainty, gain
    fits = entry_fits(joint)
    assert all(fit.consistent_with_noise for fit in fits), [f.reduced_chi2 for f in fits]
    # The gain acts on y's points only: without it, the same knobs score x and z alike
    # (to rounding) and y 5 % off (0.42 dB).
    knobs = tuple(p for p in joint.fit.parameters if p.name != "sensor_gain.gain")
    plain = entry_fits(replace(joint, fit=replace(joint.fit, effects=(), parameters=knobs)))
    assert [f.error_db for f in plain[::2]] == pytest.approx([f.error_db for f in fits[::2]],
                                                              rel=1e-12)
    # 0.3 dB: between the gain's own size, 20 log10(1.05) = 0.42 dB, and the synthesized
    # noise the fit is left with (0.2 dB in band, NoiseModel.magnitude_db).
    assert plain[1].error_db > 0.3 > fits[1].error_db, (plain[1].error_db, fits[1].error_db)
    assert set_verdict(joint, measurements, fits)[0] == "effect_found"


def _parts_problem(dofs: tuple[str, ...]) -> Problem:
    parts = tuple(Part(d, d, d, f"{d}.csv", 10 * i, 10 * (i + 1), True)
                  for i, d in enumerate(dofs))
    n = 10 * len(dofs)
    return Problem(parts, np.tile(np.geomspace(0.1, 10, 10), len(dofs)), np.zeros(n, complex),
                   np.ones(n))


def test_the_legs_inertia_is_fitted_once_per_quantity_in_a_set(baseline):
    """x fits the legs' pitch inertia (yy), y their roll inertia (xx), rz the two scaled
    together: with x, y and rz in one set, the third is no quantity of its own (it made
    the joint Jacobian singular: '± inf' on a six-DOF set)."""
    names = {k.name for k in _parts_problem(("x", "y", "rz")).knobs(baseline)}
    assert {"ip.inertia_kg_m2.xx", "ip.inertia_kg_m2.yy"} <= names
    assert "ip.inertia_kg_m2.xx_yy" not in names
    # with only one of x, y, the rz knob still carries the other inertia
    assert "ip.inertia_kg_m2.xx_yy" in {k.name for k in _parts_problem(("x", "rz")).knobs(
        baseline)}


def test_a_set_whose_truth_has_another_damping_form_chooses_it_once(case):
    """z and rx of an isolator whose GAS vertical springs lose energy hysteretically, the
    config declaring them viscous: the set chooses the form once (one row per value of the
    choice, both measurements deciding it together), fits with it and writes it into the
    model. A viscous spring's loss grows as f against a hysteretic one's flat loss, so
    near the GAS resonance and above it the two differ by far more than 0.2 dB of noise."""
    params, _, _ = case
    rng = np.random.default_rng(23)
    true, f_ip, _ = perturbed(params, F_IP, "z", rng, 0.05)
    true = with_default_effect(true, "z", "hysteretic_damping")
    f = np.geomspace(0.05, 50, 150)
    entries = tuple(SetEntry(synthesize(true, f_ip, f, d, NoiseModel(), rng, f"{d}.csv"), d, d,
                             f"table.{d}", f"{d}.csv") for d in ("z", "rx"))
    joint = fit_measurements(Model(params, F_IP), MeasurementSet(entries, "set", "set.yaml"))
    dim = "gas.vertical.damping.type"
    rows = [h for h in joint.forms if h.dimension == dim]
    assert sorted(h.value for h in rows) == ["hysteretic", "mixed", "viscous"], joint.forms
    (chosen,) = [h for h in rows if h.chosen]
    assert (chosen.value, chosen.declared) == ("hysteretic", False), rows
    assert joint.fit.model.params.gas.vertical.damping.type == "hysteretic"
    assert joint.fit.consistent_with_noise, joint.fit.reduced_chi2
    assert all(fit.consistent_with_noise for fit in entry_fits(joint))


def test_an_entry_without_coherence_has_a_file_alones_first_noise():
    """Clean x data (their GAS notch near 48 Hz, the floor's coherence dip) as a set of one,
    with their coherence and without it (a DTT text export): both at the noise, no band in
    the dip, as for the file alone (tests/test_fit_report.py). The entry's first standard
    errors are the file alone's (``loop.first_problem``: an in-band part and a sensor
    floor); from a sliding window alone, the set without coherence ended off the noise."""
    params = load_config()
    rng = np.random.default_rng(2)
    true, ip, _ = perturbed(params, F_IP, "x", rng, 0.1)
    m = synthesize(true, ip, np.geomspace(0.01, 100, 200), "x", NoiseModel(), rng, "x.csv")
    bare = replace(m, coherence=None, source="dtt.txt")
    dip = m.frequency_hz[m.coherence < 0.95]
    for data in (m, bare):
        entry = SetEntry(data, "x", "x", "table.x", data.source)
        joint = fit_measurements(Model(params, F_IP), MeasurementSet((entry,), "s", "s.yaml"))
        assert joint.fit.consistent_with_noise, data.source
        assert not any(b.stop_hz >= dip.min() and b.start_hz <= dip.max()
                       for b in joint.fit.bands), (data.source, joint.fit.bands)


def test_a_glitch_in_one_entry_is_given_no_weight_as_for_a_file_alone():
    """z and rx of the declared isolator (150 points each), one z point at 1.28 Hz 1.5x off
    (ln 1.5 = 0.41, 18 of its standard errors of 0.023 in ln|H|, over the 6 an isolated
    point needs; its neighbours at the noise): a
    file alone gives such an isolated point no weight (``loop.without_glitches``), and so
    does the set now, one home for both. The one model is then at the noise of the set
    with no effect claimed; with the point weighted it was not (reduced chi^2 1.25, every
    candidate tried and refused)."""
    params = load_config()
    rng = np.random.default_rng(5)
    f = np.geomspace(0.05, 50, 150)
    data = {d: synthesize(params, F_IP, f, d, NoiseModel(), rng, f"{d}.csv") for d in ("z", "rx")}
    values = data["z"].values.copy()
    values[70] *= 1.5
    data["z"] = replace(data["z"], values=values)
    entries = tuple(SetEntry(m, d, d, f"table.{d}", m.source) for d, m in data.items())
    joint = fit_measurements(Model(params, F_IP), MeasurementSet(entries, "s", "s.yaml"),
                             max_effects=2)
    assert joint.problem.sigma[70] >= LINE_SIGMA / 10  # no weight (after its noise scale)
    others = np.delete(joint.problem.sigma, 70)
    assert np.all(others < LINE_SIGMA / 10)  # only that point
    assert joint.fit.consistent_with_noise, joint.fit.reduced_chi2
    assert joint.claimed == (), joint.reason
