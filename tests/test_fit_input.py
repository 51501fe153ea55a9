"""Input that looks like a units or convention mistake gets its likely cause
(hamsas_cli.fit.input_checks): each mistake made on ``hamsas synth`` data is named, clean data
(with or without an effect the model lacks) name none."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from hamsas_cli import dofs
from hamsas_cli.config.edits import updated
from hamsas_cli.config.parameters import load_config
from hamsas_cli.fit.forms import form_variants
from hamsas_cli.fit.input_checks import (
    MIN_MISFIT,
    InputMistake,
    decisive,
    likely_input_mistakes,
    misfit,
    wrong_dof_mistake,
)
from hamsas_cli.fit.measurement import validate_measurement
from hamsas_cli.fit.sensor import measured_response
from hamsas_cli.fit.synth import NoiseModel, perturbed, synthesize, with_default_effect
from hamsas_cli.io.measured import read_measurement

PARAMS = load_config("configs/baseline.yaml")
F_IP = PARAMS.ip_variants[0].frequency_hz
F = np.geomspace(0.01, 100.0, 150)  # hamsas synth's default band, fewer points
DATA = Path(__file__).parent / "data"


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


VARIANTS = {d: form_variants(PARAMS, d) for d in dofs.TABLE_DOFS}  # as hamsas fit asks


@pytest.mark.parametrize("true_dof, given", [("x", "z"), ("rz", "z"), ("z", "x")])
def test_a_measurement_of_another_dof_is_named(true_dof, given):
    m = synthetic(true_dof, seed=1)
    found = likely_input_mistakes(PARAMS, F_IP, as_written(m.frequency_hz, m.values, given),
                                  None, VARIANTS)
    assert [x.kind for x in found] == ["wrong_dof"]
    assert f"the declared model of {true_dof} " in found[0].cause


@pytest.mark.parametrize("true_dof, given", [("rz", "x"), ("z", "rx")])
def test_a_sibling_s_data_close_to_the_stated_model_name_no_dof(true_dof, given):
    """rz data as x, z data as rx: within WRONG_DOF_MISFIT (0.5) of the stated DOF's
    model (0.46 and 0.34 here), which knobs 30-50 % off reach with the right DOF too; no
    DOF is named (docs/fitting.md, "Input checks")."""
    m = synthetic(true_dof, seed=1)
    written = as_written(m.frequency_hz, m.values, given)
    assert misfit(written.values, measured_response(PARAMS, F_IP, m.frequency_hz, given)) < 0.5
    assert likely_input_mistakes(PARAMS, F_IP, written, None, VARIANTS) == []


def test_yaw_read_with_the_other_leg_spacing_is_no_wrong_dof():
    """Yaw data of the legs' other spacing reading (0.1 m against the declared 1.1 m) lie
    far from the declared yaw model and nearer x's: under the stated DOF's own forms they
    are yaw, and no DOF is named."""
    other = updated(PARAMS, {"ip.spacing_x_m": 0.1 if PARAMS.ip.spacing_x_m != 0.1 else 1.1})
    f = np.geomspace(0.01, 100, 300)
    data = measured_response(other, F_IP, f, "rz")
    written = as_written(f, data, "rz")
    assert misfit(data, measured_response(PARAMS, F_IP, f, "rz")) > 0.5
    assert [x.kind for x in likely_input_mistakes(PARAMS, F_IP, written)] == ["wrong_dof"]
    assert likely_input_mistakes(PARAMS, F_IP, written, None, VARIANTS) == []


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
    models = {"z": [np.full(4, np.e + 0j)], "rx": [np.full(4, np.exp(0.1) + 0j)],
              "ry": [np.full(4, np.exp(0.15) + 0j)], "x": [np.full(4, np.exp(0.9) + 0j)]}
    found = wrong_dof_mistake(data, "z", models)  # misfits 1 (z), 0.1, 0.15, 0.9
    assert found is not None and found.kind == "wrong_dof"
    assert found.cause.startswith("the data match the declared model of rx (or ry) 10x "
                                  "better than that of z: measured in rx?")
    assert wrong_dof_mistake(data, "rx", models) is None  # 0.1: already close


def test_wrong_dof_compares_each_dof_under_its_own_model_forms():
    """z data 0.4 off the declared z model (under WRONG_DOF_MISFIT): no other DOF is
    named, however close; 1.0 off under the declared forms but 0.2 under another form
    (a contested reading): no other DOF either; a sibling close only under one of its
    forms is named by that form's misfit."""
    data = np.ones(4, dtype=complex)
    near = {"z": [np.full(4, np.exp(0.4) + 0j)], "rx": [np.full(4, np.exp(0.01) + 0j)]}
    assert wrong_dof_mistake(data, "z", near) is None
    formed = {"z": [np.full(4, np.e + 0j), np.full(4, np.exp(0.2) + 0j)],
              "rx": [np.full(4, np.exp(0.01) + 0j)]}
    assert wrong_dof_mistake(data, "z", formed) is None
    sibling = {"z": [np.full(4, np.e + 0j)],
               "y": [np.full(4, np.exp(0.9) + 0j), np.full(4, np.exp(0.1) + 0j)]}
    found = wrong_dof_mistake(data, "z", sibling)
    assert found is not None and found.cause.startswith(
        "the data match the declared model of y 10x better than that of z")


def _named(misfit_given: float, corrected: float) -> InputMistake:
    return InputMistake("phase_in_radians", misfit_given, corrected, "a cause")


def test_a_mistake_is_decisive_only_when_undone_it_looks_correct_and_ten_times_closer():
    # by hand: 1.0 -> 0.1 is 10x closer and within MIN_MISFIT (0.3); 1.0 -> 0.2 only 5x;
    # 4.0 -> 0.35 is 11x closer but still farther than a correct measurement sits
    assert decisive([_named(1.0, 0.1)]) == _named(1.0, 0.1)
    assert decisive([_named(1.0, 0.2)]) is None
    assert decisive([_named(4.0, 0.35)]) is None
    assert decisive([_named(1.0, 0.2), _named(2.0, 0.05)]) == _named(2.0, 0.05)
    assert decisive([]) is None


@pytest.mark.parametrize("dof", dofs.TABLE_DOFS)
def test_clean_data_never_stop_the_fit(dof):
    m = synthetic(dof, seed=7)
    assert decisive(likely_input_mistakes(PARAMS, F_IP, m, None, VARIANTS)) is None


@pytest.mark.parametrize("path, dof", [(DATA / "dtt_fixtures_dttxml" / (
    "2020-01-03_H1_DARM_OLGTF_LF_SS_A_DARMIN2_B_DARMIN1_tf.txt"), d) for d in ("x", "z")]
    + [(DATA / "kagra_typeb_bs_2020-07" / "BS_TML_exc_20200730a_subset.xml", d)
       for d in ("x", "z")])
def test_real_measurements_never_stop_the_fit(path, dof):
    # no HAM-SAS transmissibility (a DARM loop gain, a KAGRA suspension): far from the
    # model as read, and no mistake undone brings them within MIN_MISFIT of it
    kw = ({"input_channel": "K1:VIS-BS_TM_LOCK_L_EXC",
           "output_channel": "K1:VIS-BS_BF_DAMP_GAS_IN1"} if path.suffix == ".xml" else {})
    m = read_measurement(path, dof, **kw)
    assert decisive(likely_input_mistakes(PARAMS, F_IP, m, None, VARIANTS)) is None
