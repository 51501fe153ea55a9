"""Candidate effects as model elements, the forward model, and the fit's noise model."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hamsas_cli import dofs
from hamsas_cli.config.edits import cross_coupled, hysteretic, with_effects
from hamsas_cli.config.effects import (
    EffectDamping,
    Effects,
    InternalResonance,
    LittlePendulumVertical,
    SensorCalibration,
    TiltCoupling,
)
from hamsas_cli.errors import DataError
from hamsas_cli.fit.knobs import Model
from hamsas_cli.fit.loop import fit_measurement
from hamsas_cli.fit.measurement import Measurement
from hamsas_cli.fit.noise import local_scatter, standard_error
from hamsas_cli.fit.sensor import measured_response, sensor_ratio
from hamsas_cli.model.assembly import assemble
from hamsas_cli.model.extensions import SPRING_BOX_VERTICAL
from hamsas_cli.solve.modes import modes
from hamsas_cli.solve.transmissibility import ground_response, transmissibility

F = np.geomspace(1e-3, 300, 400)
LPV = LittlePendulumVertical(frequency_hz=15.0, damping=EffectDamping(quality_factor=30.0))


def _variants(baseline):
    return {
        "lpv": with_effects(baseline, little_pendulum_vertical=LPV),
        "internal_table_z": with_effects(baseline, internal_resonance=[InternalResonance(
            body="table", dof="z", frequency_hz=25.0, quality_factor=30.0,
            modal_mass_fraction=0.05)]),
        "internal_box_x": with_effects(baseline, internal_resonance=[InternalResonance(
            body="spring_box", dof="x", frequency_hz=8.0, quality_factor=10.0,
            modal_mass_fraction=0.1)]),
        "internal_leg_rz": with_effects(baseline, internal_resonance=[InternalResonance(
            body="ip_leg", dof="rz", frequency_hz=40.0, quality_factor=10.0,
            modal_mass_fraction=0.1)]),
        "tilt": with_effects(baseline, tilt_coupling=TiltCoupling(height_m=0.01)),
        "cross": cross_coupled(baseline, "z", "rx", 0.2),
        "all": with_effects(baseline, little_pendulum_vertical=LPV,
                            tilt_coupling=TiltCoupling(height_m=-0.02),
                            internal_resonance=[InternalResonance(
                                body="spring_box", dof="ry", frequency_hz=30.0,
                                quality_factor=20.0, modal_mass_fraction=0.2)]),
    }


def test_default_model_is_unchanged_and_an_empty_section_changes_nothing(baseline):
    default = assemble(baseline, 0.03)
    assert default.coordinates == dofs.ALL_COORDINATES and default.n_free == 12
    empty = assemble(with_effects(baseline), 0.03)  # effects: {} goes the extended path
    assert empty.coordinates == default.coordinates
    for name in ("mass", "stiffness", "damping", "loss", "output"):
        # Same terms summed in another order (one product per matrix): rounding only.
        np.testing.assert_allclose(getattr(empty, name), getattr(default, name),
                                   rtol=0, atol=1e-9 * np.abs(getattr(default, name)).max())


def test_little_pendulum_vertical_adds_three_coordinates_only_when_on(baseline):
    model = assemble(with_effects(baseline, little_pendulum_vertical=LPV), 0.03)
    assert model.coordinates == (dofs.FREE_DOFS + SPRING_BOX_VERTICAL + dofs.GROUND_DOFS)
    # The spring box bounces on the axial springs at the frequency it was given: the
    # wand counterweights riding on it add ~0.4 kg to its 250 kg (0.1 %).
    box_z = [m for m in modes(model) if m.dominant_dof == "spring_box.z"]
    assert len(box_z) == 1
    assert box_z[0].frequency_hz == pytest.approx(15.0, rel=3e-3)


@pytest.mark.parametrize("name", ["lpv", "internal_table_z", "internal_box_x",
                                  "internal_leg_rz", "tilt", "cross", "all"])
def test_every_extended_model_is_symmetric_and_rigid_motions_cost_nothing(baseline, name):
    params = _variants(baseline)[name]
    model = assemble(params, 0.03)
    for a in (model.mass, model.stiffness, model.damping, model.loss):
        np.testing.assert_array_equal(a, a.T)
    # T(0) = I: every element (new ones included) is stretched by none of the six rigid
    # motions of the whole system; 1e-6 covers the ill-conditioning of the 1 mHz solve.
    t0 = transmissibility(model, np.array([1e-6])).values[0]
    np.testing.assert_allclose(t0, np.eye(6), atol=1e-6)


@pytest.mark.parametrize("name", ["lpv", "internal_box_x", "tilt", "cross", "all"])
@pytest.mark.parametrize("dof", ["x", "z", "ry", "rz"])
def test_ground_response_equals_the_full_transmissibility(baseline, name, dof):
    model = assemble(_variants(baseline)[name], 0.03)
    full = transmissibility(model, F).values[:, :, dofs.TABLE_DOFS.index(dof)]
    mine = ground_response(model, F, dof)
    # Same equations, smaller solve: agreement to rounding relative to the largest entry.
    np.testing.assert_allclose(mine, full, rtol=0, atol=1e-9 * np.abs(full).max())


def test_sensor_ratio_is_a_low_frequency_gain_error(baseline):
    cal = SensorCalibration(dof="z", frequency_hz=0.23, quality_factor=0.7071)
    ratio = sensor_ratio(np.array([1e-7, 1e4]), cal)
    # (f_nominal / f_true)^2 far below the corner, 1 far above; the next terms are
    # ~ f / (f_s Q) = 7e-7 and (f_s / f)^2 = 5e-10 there, hence rel=1e-5.
    assert ratio[0] == pytest.approx((0.2 / 0.23) ** 2, rel=1e-5)
    assert ratio[1] == pytest.approx(1.0, rel=1e-5)
    params = with_effects(baseline, sensor_calibration=[cal])
    plain = measured_response(baseline, 0.03, F, "z")
    np.testing.assert_allclose(measured_response(params, 0.03, F, "z"),
                               plain * sensor_ratio(F, cal), rtol=1e-12)
    # A calibration of another DOF leaves z alone.
    other = with_effects(baseline, sensor_calibration=[cal.model_copy(update={"dof": "x"})])
    # (the effects path sums the same terms in another order: rounding only)
    np.testing.assert_allclose(measured_response(other, 0.03, F, "z"), plain, rtol=1e-12)


def test_horizontal_sensor_reads_g_over_omega_squared_times_tilt(baseline):
    params = _variants(baseline)["tilt"]
    model = assemble(params, 0.03)
    column = transmissibility(model, F).values[:, :, 0]
    g_w2 = baseline.gravity_m_s2 / (2 * np.pi * F) ** 2
    expected = column[:, 0] + g_w2 * column[:, 4]
    # ground_response solves a smaller system than transmissibility: rounding only.
    np.testing.assert_allclose(measured_response(params, 0.03, F, "x"), expected,
                               rtol=0, atol=1e-9 * np.abs(expected).max())
    # The tilt is real: 1 cm of height couples ground x into table pitch.
    assert np.abs(column[:, 4]).max() > 1e-3
    # Without the effect the table does not tilt and the sensor reads x alone.
    np.testing.assert_array_equal(measured_response(baseline, 0.03, F, "x"),
                                  ground_response(assemble(baseline, 0.03), F, "x")[:, 0])


def test_cross_coupling_and_hysteretic_use_the_existing_knobs(baseline):
    p = cross_coupled(baseline, "x", "rz", 0.1)
    assert p.gas.stiffness_scale.horizontal == [1.1, 1.1, 0.9, 0.9]
    t = transmissibility(assemble(p, 0.03), F).values
    assert np.abs(t[:, 5, 0]).max() > 1e-3  # ground x now turns the table in yaw
    assert hysteretic(baseline, "gas.vertical").gas.vertical.damping.type == "hysteretic"
    assert baseline.gas.vertical.damping.type == "viscous"  # the input is not modified


def test_an_extended_model_exports_to_state_space(baseline):
    from hamsas_cli.solve.statespace import frequency_response, state_space, viscous_equivalent

    model = assemble(_variants(baseline)["all"], 0.03)
    # Hysteretic loss gets fitted Maxwell states (docs/model.md 8); the exact realisation
    # of the extended model is checked on its viscous equivalent, which needs none.
    equivalent, _ = viscous_equivalent(model)
    ss = state_space(equivalent)
    assert len(ss.states) == 2 * model.n_free  # the extra coordinates have their states
    h = frequency_response(ss, F)[:, :6, :6]
    direct = transmissibility(equivalent, F, solver="direct").values
    significant = np.abs(direct) > 1e-12 * np.abs(direct).max()
    # Two double-precision solves of the same matrices: tests/test_statespace.py allows 1e-8
    # for the 12-DOF model; the wires' axial springs (~100 times the GAS vertical ones) add
    # about a decade to the condition of both (measured 1.1e-8), hence 1e-7.
    assert np.max(np.abs(h - direct)[significant] / np.abs(direct)[significant]) < 1e-7
    # The internal mode's loss k''/Q = omega^2 m / Q becomes the dashpot omega m / Q at its
    # own frequency: 30 Hz, Q 20, m = 20 % of the spring box's pitch inertia (30.0 kg m^2,
    # the little-pendulum-vertical default).
    c = sum(t.coefficient for t in equivalent.terms
            if t.element.startswith("internal_resonance[0]") and t.matrix == "damping")
    assert c == pytest.approx(2 * np.pi * 30.0 * 0.2 * 30.0 / 20.0, rel=1e-12)


def test_freezing_an_extended_model_to_the_ip_gives_the_plain_ip_alone(baseline):
    from hamsas_cli.model.assembly import freeze

    params = with_effects(baseline, little_pendulum_vertical=LPV, internal_resonance=[
        InternalResonance(body="table", dof="x", frequency_hz=25.0, quality_factor=30.0,
                          modal_mass_fraction=0.05),
        InternalResonance(body="spring_box", dof="rx", frequency_hz=30.0, quality_factor=20.0,
                          modal_mass_fraction=0.2)])
    extended = assemble(params, 0.03)
    assert "internal[1]" in extended.free_coordinates
    # Frozen, the extra coordinates move with their joints: the axial and internal springs
    # are not stretched and each modal mass is back on its body, so the report's
    # "everything but the IP frozen" check is the plain model's (rounding only).
    mine = freeze(extended, ["ip.x"])
    plain = freeze(assemble(baseline, 0.03), ["ip.x"])
    assert mine.coordinates == plain.coordinates
    np.testing.assert_allclose(transmissibility(mine, F).element("x"),
                               transmissibility(plain, F).element("x"), rtol=1e-9)
    # Keeping the spring box's bounce: the table rides on it, the box on the axial springs.
    box = freeze(extended, ["spring_box.z"])
    assert box.coordinates[: box.n_free] == ("spring_box.z",)
    wands = 4 * (2 * baseline.gas.horizontal.counterweight_mass_kg
                 + baseline.gas.vertical.counterweight_mass_kg)  # 12 counterweights ride on it
    total = baseline.optical_table.mass_kg + baseline.spring_box.mass_kg + wands
    assert box.mass[0, 0] == pytest.approx(total, rel=1e-12)


def test_new_elements_stand_where_the_legs_stand(baseline):
    from conftest import variant

    # The legs moved off their nominal corners (ip.position_offset_m): the axial springs
    # hang at the leg tops, and a leg's internal yaw mode takes its mass where they stand.
    offsets = [[0.01, 0.03, 0.0], [0.0, -0.02, 0.0], [-0.01, 0.0, 0.0], [0.02, 0.01, 0.0]]
    moved = variant(baseline, f"ip.position_offset_m={offsets}")
    sx, sy = baseline.ip.spacing_x_m / 2, baseline.ip.spacing_y_m / 2
    legs = np.array([[sx, sy], [-sx, sy], [-sx, -sy], [sx, -sy]]) + np.array(offsets)[:, :2]
    params = with_effects(moved, little_pendulum_vertical=LPV, internal_resonance=[
        InternalResonance(body="ip_leg", dof="rz", frequency_hz=40.0, quality_factor=10.0,
                          modal_mass_fraction=0.1)])
    model = assemble(params, 0.03)
    rx = model.coordinates.index("spring_box.rx")
    springs = [t for t in model.terms
               if t.element.startswith("little_pendulum_vertical[") and t.matrix == "stiffness"]
    k = (2 * np.pi * 15.0) ** 2 * baseline.spring_box.mass_kg / 4  # per wire (effect_config)
    # Roll of the box on four axial springs at the legs' y: k sum y_i^2.
    assert sum(t.coefficient * t.row[rx] ** 2 for t in springs) == pytest.approx(
        k * np.sum(legs[:, 1] ** 2), rel=1e-12)
    modal = [t for t in model.terms if t.element.endswith(".modal_mass")]
    assert modal[0].coefficient == pytest.approx(
        0.1 * baseline.ip.mass_kg * np.sum(legs**2), rel=1e-12)


def test_effects_section_round_trips_through_the_config_loader(baseline, tmp_path):
    from hamsas_cli.config.parameters import load_config, to_yaml

    params = _variants(baseline)["all"]
    path = tmp_path / "e.yaml"
    path.write_text(to_yaml(params))
    assert load_config(path) == params
    assert isinstance(load_config(path).effects, Effects)


def test_effects_section_rejects_unknown_keys_and_bad_values(tmp_path):
    from hamsas_cli.config.parameters import baseline_path, load_config
    from hamsas_cli.errors import ConfigError

    with pytest.raises(ConfigError, match=r"effects\.tilt_coupling\.heigth_m: unknown key; did you mean 'height_m'"):
        load_config(baseline_path(), ["effects={tilt_coupling: {heigth_m: 0.01}}"])
    with pytest.raises(ConfigError, match=r"effects\.internal_resonance\.0\.modal_mass_fraction = 0\.9"):
        load_config(baseline_path(), ["effects={internal_resonance: [{body: table, dof: z, "
                                      "frequency_hz: 10.0, quality_factor: 10.0, "
                                      "modal_mass_fraction: 0.9}]}"])


def test_standard_error_of_a_transfer_function_estimate():
    # sigma = sqrt((1 - g) / (2 n g)): g = 0.5, n = 10 -> sqrt(0.05).
    assert standard_error(np.array([0.5]), 10)[0] == pytest.approx(math.sqrt(0.05), rel=1e-12)
    sigma = standard_error(np.array([0.0, 1.0]), 10)
    assert sigma[0] > 100 and 0 < sigma[1] < 1e-4  # zero coherence: ~no weight, not dropped


def test_local_scatter_recovers_white_noise():
    rng = np.random.default_rng(1)
    sigma = np.where(np.arange(2000) < 1000, 0.02, 0.2)
    r = rng.normal(size=2000) * sigma + 1j * rng.normal(size=2000) * sigma
    est = local_scatter(r)
    # 31-point windows: the median of 31 Rayleigh samples scatters by ~15 %; 25 % margin.
    assert np.median(est[:900]) == pytest.approx(0.02, rel=0.25)
    assert np.median(est[1100:]) == pytest.approx(0.2, rel=0.25)


def test_fewer_points_than_parameters_is_a_data_error(baseline):
    f = np.array([0.1, 1.0, 10.0])
    m = Measurement(f, np.ones(3, dtype=complex), None, "x", "few.csv")
    with pytest.raises(DataError, match=r"few\.csv: 3 points: expected more than the 7 parameters fitted for x"):
        fit_measurement(Model(baseline, 0.03), m)


def test_a_declared_model_that_already_has_effects_is_fitted(baseline):
    from hamsas_cli.fit.synth import NoiseModel, synthesize

    # A config from an earlier fit (fitted.yaml): its internal mode is part of the declared
    # model; data from that model need nothing more.
    params = with_effects(baseline, internal_resonance=[InternalResonance(
        body="table", dof="z", frequency_hz=25.0, quality_factor=30.0,
        modal_mass_fraction=0.05)])
    f = np.geomspace(0.01, 50, 150)
    data = synthesize(params, 0.03, f, "z", NoiseModel(), np.random.default_rng(5))
    result = fit_measurement(Model(params, 0.03), data)
    assert result.effects == (), result.reason
    assert result.final.consistent_with_noise


def test_wire_bending_stiffness_adds_to_the_box_tilt_by_hand(baseline):
    # Each of the four wires adds k_b to the box's roll and pitch stiffness:
    # K[box.rx, box.rx] grows by exactly 4 k_b, nothing else in the free block changes
    # (the axial springs' 4 k c_y^2 is there with or without it).
    from conftest import variant

    from hamsas_cli.model.assembly import assemble

    lpv = "effects={little_pendulum_vertical: {frequency_hz: 30.0, damping: " \
          "{type: hysteretic, quality_factor: 100}%s}}"
    hinge = assemble(variant(baseline, lpv % ""), 0.03)
    bent = assemble(variant(baseline, lpv % ", wire_bending_stiffness_n_m_rad: 50.0"), 0.03)
    delta = bent.stiffness - hinge.stiffness
    for name in ("spring_box.rx", "spring_box.ry"):
        i = hinge.coordinates.index(name)
        assert delta[i, i] == pytest.approx(4 * 50.0, rel=1e-12)
    n = hinge.n_free
    off = delta[:n, :n].copy()
    for name in ("spring_box.rx", "spring_box.ry"):
        i = hinge.coordinates.index(name)
        off[i, i] = 0
    assert np.all(off == 0)
