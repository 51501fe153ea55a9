"""Cross couplings from any DOF (issue 17 item 5): a sensor reading another DOF
(``sensor_coupling``), the table's centre of mass off the yaw axis (a plant coupling), and
a set deciding between them and a tilt from the other DOF's data.

Truths are built here (the declared model, its knobs perturbed, the coupling applied by
hand); the fitter gets the declared model and the data; seeds were fixed before the first
run.
"""

from __future__ import annotations

import numpy as np
import pytest
from pydantic import ValidationError

from hamsas_cli.config import load_config
from hamsas_cli.config.edits import mass_offset, with_effects
from hamsas_cli.config.effects import SensorCoupling, TiltCoupling
from hamsas_cli.fit.candidates import candidates
from hamsas_cli.fit.joint import fit_measurements
from hamsas_cli.fit.knobs import Model
from hamsas_cli.fit.measurement import Measurement, MeasurementSet, SetEntry
from hamsas_cli.fit.sensor import (
    can_read,
    measured_response,
    moved_dofs,
    producible_pairs,
    sensor_signal,
)
from hamsas_cli.fit.synth import NoiseModel, perturbed, synthesize

F_IP = 0.03


# --------------------------------------------------------------------------- the readout
def test_a_sensor_coupling_reads_its_dof_plus_c_times_the_other(baseline):
    """reading = column[d] + c column[q], exactly, on any column: z (no tilt term) reading
    rx with c = 0.4 m; x reading rz with c = -0.5 m adds to x's own tilt term g ry / w^2;
    another sensor's coupling leaves this one alone."""
    f = np.array([0.1, 1.0, 10.0])
    rng = np.random.default_rng(0)
    column = rng.normal(size=(3, 6)) + 1j * rng.normal(size=(3, 6))  # x y z rx ry rz
    params = with_effects(baseline, sensor_coupling=[
        SensorCoupling(dof="z", from_dof="rx", coefficient=0.4),
        SensorCoupling(dof="x", from_dof="rz", coefficient=-0.5)])
    np.testing.assert_allclose(sensor_signal(params, f, column, "z"),
                               column[:, 2] + 0.4 * column[:, 3], rtol=1e-15)
    g_w2 = baseline.gravity_m_s2 / (2 * np.pi * f) ** 2
    np.testing.assert_allclose(sensor_signal(params, f, column, "x"),
                               column[:, 0] + g_w2 * column[:, 4] - 0.5 * column[:, 5],
                               rtol=1e-15)
    np.testing.assert_array_equal(sensor_signal(params, f, column, "y"),
                                  sensor_signal(baseline, f, column, "y"))


def test_a_sensor_coupling_of_its_own_dof_is_refused():
    with pytest.raises(ValidationError, match="expected another DOF than dof"):
        SensorCoupling(dof="x", from_dof="x", coefficient=0.1)
    with pytest.raises(ValidationError, match=r"from -10 to 10"):
        SensorCoupling(dof="x", from_dof="rz", coefficient=30.0)


# --------------------------------------------------------------------------- candidates
def _labels(cands):
    return {c.label for c in cands}


def test_a_sensor_coupling_is_a_candidate_only_from_a_dof_the_drive_moves(baseline):
    """The declared model's ground x moves the table in x alone: no sensor coupling into x
    can be seen; with the centre of mass 2 cm off the yaw axis it also yaws, and a
    coupling rz -> x is a candidate."""
    assert moved_dofs(baseline, F_IP, "x") == ("x",)
    alone = candidates(baseline, "x", moved=moved_dofs(baseline, F_IP, "x"))
    assert not any(c.effect.kind == "sensor_coupling" for c in alone)
    assert "cross_coupling(rz<->x, rx<->z, centre of mass)" in _labels(alone)
    off = mass_offset(baseline, 1, 0.02)
    assert moved_dofs(off, F_IP, "x") == ("x", "rz")
    assert "sensor_coupling(rz->x)" in _labels(candidates(off, "x", moved=("x", "rz")))


def test_a_set_with_the_other_dof_tries_the_plant_and_sensor_coupling_together(baseline):
    """Neither the centre of mass off the yaw axis nor the x sensor off it alone changes
    much of the x reading, their product does: with rz in the set the two are one
    candidate; an x file alone does not get it (its data cannot tell them apart)."""
    joint = "cross_coupling(rz<->x, rx<->z, centre of mass) + sensor_coupling(rz->x)"
    assert joint in _labels(candidates(baseline, "x", moved=("x",), others=("rz",)))
    assert joint not in _labels(candidates(baseline, "x", moved=("x",)))


def test_the_centre_of_mass_off_the_yaw_axis_makes_the_x_yaw_pairs(baseline):
    pairs = producible_pairs(baseline, F_IP)
    assert {("x", "rz"), ("rz", "x"), ("y", "rz"), ("rz", "y")} <= pairs


def test_what_a_sensor_can_read_by_a_coupling():
    """A point moves by u + theta x r: an x sensor off an axis reads pitch (at a height)
    or yaw (off in y), never roll about its own axis; a yaw sensor (a pair of horizontal
    sensors) reads x or y by their gains' mismatch, never z; any DOF of its own kind by a
    turned axis; never itself (that is its gain)."""
    assert can_read("x", "ry") and can_read("x", "rz") and not can_read("x", "rx")
    assert can_read("rz", "x") and can_read("rz", "y") and not can_read("rz", "z")
    assert can_read("z", "x") and can_read("rx", "rz") and not can_read("y", "y")


# --------------------------------------------------------------------------- a set
def _set(params, true, f_ip, dofs, seed, points=150):
    rng = np.random.default_rng(seed)
    f = np.geomspace(0.01, 100, points)
    entries = tuple(SetEntry(synthesize(true, f_ip, f, d, NoiseModel(), rng, f"{d}.csv"), d, d,
                             f"table.{d}", f"{d}.csv") for d in dofs)
    return MeasurementSet(entries, "set", "set.yaml")


def test_yaw_read_by_an_x_sensor_off_the_axis_is_a_coupling_not_a_tilt(baseline):
    """x and rz of a table whose centre of mass is 3 cm off the yaw axis (in y), read by an
    x sensor 0.5 m off it (x - 0.5 rz): the x reading carries yaw (0.3-0.7 dB from 30 mHz
    up). The set names the coupling (plant and sensor), not a tilt, and reaches its
    noise."""
    rng = np.random.default_rng(3)
    true, f_ip, _ = perturbed(baseline, F_IP, "x", rng, 0.05)
    true = with_effects(mass_offset(true, 1, 0.03), sensor_coupling=[
        SensorCoupling(dof="x", from_dof="rz", coefficient=-0.5)])
    joint = fit_measurements(Model(baseline, F_IP), _set(baseline, true, f_ip, ("x", "rz"), 4),
                             max_effects=1)
    labels = joint.fit.effect_labels
    assert labels == ("cross_coupling(rz<->x, rx<->z, centre of mass)",
                      "sensor_coupling(rz->x)"), joint.reason
    assert joint.fit.consistent_with_noise, joint.reason
    # The x data see the product of the offset and the lever arm (each alone moves the
    # x reading by < 0.1 dB); it is pinned to the truth's -0.015 m^2 within 20 % (its
    # signal is 0.3-0.7 dB over four decades, the noise 0.2 dB a point).
    e = joint.parameter("cross_coupling.offset_m").value
    c = joint.parameter("sensor_coupling.coefficient").value
    assert e * c == pytest.approx(0.03 * -0.5, rel=0.2), (e, c)


def test_an_entry_only_a_sensor_coupling_reads_is_fitted_by_it(baseline):
    """x, y and y read under ground x (y<-x), the y sensor reading y + 0.01 x: the declared
    table does not move in y under ground x, so that entry is read through the coupling
    alone; the set names it and measures it."""
    rng = np.random.default_rng(8)
    true, f_ip, _ = perturbed(baseline, F_IP, "x", rng, 0.05)
    true = with_effects(true, sensor_coupling=[
        SensorCoupling(dof="y", from_dof="x", coefficient=0.01)])
    f = np.geomspace(0.01, 100, 120)
    entries = [SetEntry(synthesize(true, f_ip, f, d, NoiseModel(), rng, f"{d}.csv"), d, d,
                        f"table.{d}", f"{d}.csv") for d in ("x", "y")]
    noise = 0.02 * (rng.normal(size=len(f)) + 1j * rng.normal(size=len(f)))
    h = measured_response(true, f_ip, f, "y", "x") * np.exp(noise)
    entries.append(SetEntry(Measurement(f, h, np.full(len(f), 0.99), "y", "m"), "y", "x",
                            "table.y", "y_from_x.csv"))
    joint = fit_measurements(Model(baseline, F_IP),
                             MeasurementSet(tuple(entries), "set", "set.yaml"), max_effects=1)
    assert joint.fit.effect_labels == ("sensor_coupling(x->y)",), joint.reason
    c = joint.parameter("sensor_coupling.coefficient")
    # Within 4 of its standard uncertainties (a Gaussian estimate misses by more 6e-5 of
    # the time; seeded).
    assert abs(c.value - 0.01) < 4 * c.uncertainty, c


def test_a_clean_set_claims_no_coupling(baseline):
    rng = np.random.default_rng(5)
    true, f_ip, _ = perturbed(baseline, F_IP, "x", rng, 0.05)
    joint = fit_measurements(Model(baseline, F_IP), _set(baseline, true, f_ip, ("x", "rz"), 6),
                             max_effects=1)
    assert joint.fit.effect_labels == () and joint.fit.consistent_with_noise, joint.reason


def test_an_x_file_alone_with_a_tilt_is_still_a_tilt():
    """A single x file of springs 2 mm below the table's centre of mass: no coupling from
    another DOF is claimed (blind case family "tilt_coupling", the declared values)."""
    params = load_config()
    true = with_effects(params, tilt_coupling=TiltCoupling(height_m=0.002))
    # 150 points as the sets above (200 took 16.0 s of CPU, 150 12.5 s: an x fit tries a
    # frame's modes too); the tilt's 2 mm is still named
    joint = fit_measurements(Model(params, F_IP), _set(params, true, F_IP, ("x",), 7),
                             max_effects=1)
    assert joint.fit.effect_labels == ("tilt_coupling",), joint.reason
    # the declared model moves the table in x alone under ground x: no sensor coupling
    # into x can read anything, none is tried
    assert not any(c.effect.kind == "sensor_coupling" for c in joint.tried)
