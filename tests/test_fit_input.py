"""Input that looks like a units or convention mistake gets its likely cause
(hamsas_cli.fit.input_checks): each mistake made on ``hamsas synth`` data is named, clean data
(with or without an effect the model lacks) name none."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hamsas_cli import dofs
from hamsas_cli.config.parameters import load_config
from hamsas_cli.fit.input_checks import (
    MIN_MISFIT,
    likely_input_mistakes,
    misfit,
    wrong_dof_mistake,
)
from hamsas_cli.fit.measurement import validate_measurement
from hamsas_cli.fit.synth import NoiseModel, perturbed, synthesize, with_default_effect

PARAMS = load_config("configs/baseline.yaml")
F_IP = PARAMS.ip_variants[0].frequency_hz
F = np.geomspace(0.01, 100.0, 150)  # hamsas synth's default band, fewer points


def synthetic(dof: str, seed: int, effect: str | None = None):
    """``hamsas synth`` data: knobs 10 % off the declared ones, default noise."""
    rng = np.random.default_rng(seed)
    true, true_ip, _ = perturbed(PARAMS, F_IP, dof, rng, 0.1)
    if effect is not None:
        true = with_default_effect(true, dof, effect)
    return synthesize(true, true_ip, F, dof, NoiseModel(), rng, "clean.csv")


def as_written(f, values, dof):
    return validate_measurement(f, values, None, dof, "mistake.csv")


MISTAKES = {
    # what a file with the mistake reads as (the readers' own formulas undone and redone)
    "frequency_in_rad_per_s": lambda f, h: (2 * math.pi * f, h),
    "linear_magnitude_in_db_column": lambda f, h: (f, 10 ** (np.abs(h) / 20)
                                                   * np.exp(1j * np.angle(h))),
    "phase_in_radians": lambda f, h: (f, np.abs(h) * np.exp(1j * np.radians(np.angle(h)))),
    "opposite_time_convention": lambda f, h: (f, np.conj(h)),
}


@pytest.mark.parametrize("kind", MISTAKES)
@pytest.mark.parametrize("dof", ["x", "z", "rz"])
def test_each_mistake_is_named_alone(kind, dof):
    m = synthetic(dof, seed=1)
    found = likely_input_mistakes(PARAMS, F_IP, as_written(*MISTAKES[kind](m.frequency_hz,
                                                                             m.values), dof))
    assert [x.kind for x in found] == [kind], [x.cause for x in found]
    # undone, the data sit as close to the declared model as the clean data do
    assert found[0].corrected_misfit < MIN_MISFIT < found[0].misfit


@pytest.mark.parametrize("true_dof, given", [("x", "z"), ("rz", "x"), ("z", "rx")])
def test_a_measurement_of_another_dof_is_named(true_dof, given):
    m = synthetic(true_dof, seed=1)
    found = likely_input_mistakes(PARAMS, F_IP, as_written(m.frequency_hz, m.values, given))
    assert [x.kind for x in found] == ["wrong_dof"]
    assert f"the declared model of {true_dof} " in found[0].cause


@pytest.mark.parametrize("dof", dofs.TABLE_DOFS)
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_clean_data_name_no_mistake(dof, seed):
    assert likely_input_mistakes(PARAMS, F_IP, synthetic(dof, seed)) == []


@pytest.mark.parametrize("effect", ["hysteretic_damping", "sensor_calibration", "time_delay",
                                    "anti_alias", "sensor_response", "internal_resonance",
                                    "cross_coupling", "little_pendulum_vertical", "sensor_shelf"])
def test_an_effect_the_model_lacks_is_no_input_mistake(effect):
    # hysteretic damping takes the z data far from the declared (viscous) model -- the
    # fit's business, not a units mistake
    assert likely_input_mistakes(PARAMS, F_IP, synthetic("z", 1, effect)) == []


def test_misfit_is_the_median_log_distance():
    model = np.ones(5, dtype=complex)
    data = np.array([1, 1, np.e, np.e, np.e**10]) * np.exp(1j * np.array([0, 0, 0, 0, 3]))
    assert misfit(data, model) == pytest.approx(1.0, rel=1e-12)  # rounding only
    assert misfit(np.exp(1j * np.full(3, math.pi / 2)), np.ones(3)) == pytest.approx(
        math.pi / 2, rel=1e-12)


def test_wrong_dof_names_every_dof_nearly_as_close():
    data = np.ones(4, dtype=complex)
    models = {"z": np.full(4, np.e + 0j), "rx": np.full(4, np.exp(0.1) + 0j),
              "ry": np.full(4, np.exp(0.15) + 0j), "x": np.full(4, np.exp(0.9) + 0j)}
    found = wrong_dof_mistake(data, "z", models)  # misfits 1 (z), 0.1, 0.15, 0.9
    assert found is not None and found.kind == "wrong_dof"
    assert found.cause.startswith("the data match the declared model of rx (or ry) 10x "
                                  "better than that of z: measured in rx?")
    assert wrong_dof_mistake(data, "rx", models) is None  # 0.1: already close
