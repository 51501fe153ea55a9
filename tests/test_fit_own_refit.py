"""Two claimed elements' own parameters refitted after the model forms are chosen again
(``fit/loop.py: _own_refitted``, docs/fitting.md, "Candidates"), end to end."""

from __future__ import annotations

import numpy as np

from hamsas_cli.config.edits import with_effects
from hamsas_cli.config.effects import InternalResonance, SensorCalibration
from hamsas_cli.fit import loop
from hamsas_cli.fit.knobs import Model
from hamsas_cli.fit.synth import NoiseModel, synthesize


def test_two_claimed_elements_are_refitted_in_the_forms_chosen_again(baseline, monkeypatch):
    """z of the declared isolator with a sensor corner 15 % high (0.23 Hz, Q 1/sqrt 2) and
    a table mode (25 Hz, Q 30, 5 % modal mass), 150 points. Before any effect the GAS loss
    form leaves viscous (a changed form takes part of the corner's low-frequency gain);
    with both elements claimed it is chosen again, back to the declared viscous, and the
    two elements' own parameters, held there, are refitted in that form together with
    every knob: one least squares of the joined candidate, whose values and standard
    uncertainties are then the final model's."""
    calls = []
    own_refitted = loop._own_refitted

    def spy(problem, held, claimed, modes_of, plain):
        out = own_refitted(problem, held, claimed, modes_of, plain)
        calls.append(([e.kind for e in claimed.effects], out is held))
        return out

    monkeypatch.setattr(loop, "_own_refitted", spy)
    true = with_effects(baseline, sensor_calibration=[SensorCalibration(
        dof="z", frequency_hz=0.23, quality_factor=0.7071)], internal_resonance=[
        InternalResonance(body="table", dof="z", frequency_hz=25.0, quality_factor=30.0,
                          modal_mass_fraction=0.05)])
    data = synthesize(true, 0.03, np.geomspace(0.01, 100, 150), "z", NoiseModel(),
                      np.random.default_rng(2))
    result = loop.fit_measurement(Model(baseline, 0.03), data)
    assert result.verdict == "effect_found", result.reason
    assert set(result.effects) == {"sensor_calibration(z)", "internal_resonance(table.z)"}
    # the refit ran on both elements at once and was kept (not the held values)
    assert calls == [(["sensor_calibration", "internal_resonance"], False)], calls
    chosen = {h.dimension: h.value for h in result.forms if h.chosen}
    assert chosen["gas.vertical.damping.type"] == "viscous", chosen
    # Within 4 standard uncertainties of the truth: no knob perturbed, so the noise is the
    # only error and a Gaussian estimate misses by more 0.006 % of the time (seeded; on
    # this draw each is within 1 sigma).
    own = {p.name: p for p in result.final.parameters if p.effect is not None}
    for name, truth in (("sensor_calibration.frequency_hz", 0.23),
                        ("sensor_calibration.quality_factor", 0.7071),
                        ("internal_resonance.frequency_hz", 25.0),
                        ("internal_resonance.quality_factor", 30.0),
                        ("internal_resonance.modal_mass_fraction", 0.05)):
        p = own[name]
        assert np.isfinite(p.uncertainty) and p.uncertainty > 0, p
        assert abs(p.value - truth) <= 4 * p.uncertainty, (name, p.value, p.uncertainty)
