"""Tiers 2-3: structure of the assembled matrices and invariants of the solution."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from conftest import variant

from hamsas_cli import dofs
from hamsas_cli.config import load_config
from hamsas_cli.errors import ModelError
from hamsas_cli.model.assembly import (
    assemble,
    check_static_stability,
    component_labels,
    coupled_groups,
    freeze,
)
from hamsas_cli.solve.kernel import dynamic_stiffness
from hamsas_cli.solve.modes import generalized_eigh, modes
from hamsas_cli.solve.transmissibility import transmissibility

ASYMMETRIC = ("gas.stiffness_scale.vertical=[1.1, 1.0, 1.0, 1.0]",
              "gas.stiffness_scale.horizontal=[1.0, 1.0, 0.9, 1.0]")


def test_matrices_symmetric_and_mass_positive_definite(baseline):
    model = assemble(baseline, 0.03)
    for matrix in (model.mass, model.stiffness, model.damping, model.loss):
        np.testing.assert_array_equal(matrix, matrix.T)
    f = model.free
    assert np.linalg.eigvalsh(model.mass[f, f]).min() > 0
    # A tuned (stable) system: the net stiffness of the free block is positive definite too.
    assert np.linalg.eigvalsh(model.stiffness[f, f]).min() > 0


def test_mass_matrix_by_hand(baseline):
    """Hand-derived entries: table rows carry the table mass and inertias plus the wand
    counterweights (4 filters x 0.1 kg x r^2 per direction), nothing else."""
    model = assemble(baseline, 0.03)
    m = model.mass
    # r: docs/physics.md "What the table implies" (more digits from the quadratic)
    r_h, r_v = 0.87904, 0.0050705
    i = dofs.index
    assert m[i("table.x"), i("table.x")] == pytest.approx(906 + 4 * 0.1 * r_h**2, rel=1e-5)
    assert m[i("table.z"), i("table.z")] == pytest.approx(906 + 4 * 0.1 * r_v**2, rel=1e-5)
    assert m[i("table.rx"), i("table.rx")] == pytest.approx(254.3 + 4 * 0.1 * r_v**2 * 0.45**2,
                                                            rel=1e-6)
    # Wand coupling table.x <-> spring_box.x: -m_c r (1 + r) per filter.
    assert m[i("table.x"), i("spring_box.x")] == pytest.approx(-4 * 0.1 * r_h * (1 + r_h), rel=1e-5)
    # No mass coupling across the decoupled groups.
    assert m[i("table.x"), i("table.z")] == 0.0


def off_diagonal(t: np.ndarray) -> np.ndarray:
    return t * (1 - np.eye(6))


def test_symmetric_baseline_has_no_cross_coupling(baseline):
    """Every element is placed symmetrically, so the cross terms cancel term by term: they are
    zero up to rounding (|T_ii| ~ 1 at low frequency; 1e-14 is a few ulps)."""
    f = np.geomspace(1e-3, 1e3, 500)
    t = transmissibility(assemble(baseline, 0.03), f).values
    assert np.abs(off_diagonal(t)).max() < 1e-14


def test_asymmetric_config_couples(baseline):
    """A 10 % stiffer vertical spring in one filter couples z to roll and pitch; a softer
    horizontal one couples x, y and yaw; the decoupled groups (x vs z) stay apart."""
    t = transmissibility(assemble(variant(baseline, *ASYMMETRIC), 0.03),
                         np.array([0.02, 0.1, 1.0])).values
    j = dofs.TABLE_DOFS.index
    assert np.abs(t[:, j("rx"), j("z")]).max() > 1e-3  # rad per m
    assert np.abs(t[:, j("ry"), j("z")]).max() > 1e-3
    assert np.abs(t[:, j("rz"), j("x")]).max() > 1e-3
    assert np.abs(t[:, j("z"), j("x")]).max() == 0.0


def test_freeze_is_selecting_a_subset(baseline):
    model = assemble(baseline, 0.03)
    frozen = freeze(model, ["table.z", "ip.x"])
    assert frozen.free_coordinates == ("table.z", "ip.x")
    assert frozen.mass.shape == (8, 8)
    # Freezing nothing changes nothing.
    same = freeze(model, model.free_coordinates)
    np.testing.assert_array_equal(same.mass, model.mass)
    with pytest.raises(ModelError, match="cannot keep"):
        freeze(model, ["table.q"])


def test_force_ratio_method_gives_the_same_transmissibility(baseline):
    """The note's method (sec. 3): make the base a free body of any mass, push it with
    generalized forces, and divide the table response by the base response,
    T = H_table,F H_base,F^-1. It must equal the prescribed-motion solution."""
    model = assemble(variant(baseline, *ASYMMETRIC), 0.03)
    f = np.geomspace(1e-2, 1e2, 50)
    z = dynamic_stiffness(model, f)
    base_mass = np.diag([5e3, 5e3, 5e3, 2e3, 2e3, 2e3])  # any value: it cancels in the ratio
    w = 2 * np.pi * f
    z[:, model.ground, model.ground] -= w[:, None, None] ** 2 * base_mass
    forces = np.zeros((len(model.coordinates), 6))
    forces[model.n_free:, :] = np.eye(6)
    h = np.linalg.solve(z, np.broadcast_to(forces, (len(f), *forces.shape)))
    h_table = h[:, :6, :]
    h_base = h[:, model.n_free:, :]
    expected = h_table @ np.linalg.inv(h_base)
    got = transmissibility(model, f).values
    scale = np.abs(got).max(axis=(1, 2))
    error = np.abs(got - expected).max(axis=(1, 2))
    # Both are exact; the ratio of two solves loses ~cond(Z) * eps, far below 1e-8 of |T|.
    assert np.all(error < 1e-8 * scale)


@pytest.mark.parametrize("f_ip", [0.03, 0.02])
def test_eigenfrequencies_are_the_peaks(baseline, f_ip):
    """With light damping (Q = 1000 everywhere) |T| of each mode's table DOF peaks at the
    undamped eigenfrequency: the viscous peak shift ~1/(4 Q^2) = 2.5e-7 is far inside the
    1e-4 grid step used here."""
    light = variant(baseline, *(f"{key}.damping.quality_factor=1000" for key in
                                ("gas.vertical", "gas.horizontal", "ip", "little_pendulum")))
    model = assemble(light, f_ip)
    group_dof = {"x": "x", "y": "y", "z": "z", "rx": "rx", "ry": "ry", "rz": "rz"}
    for mode in modes(model):
        direction = mode.dominant_dof.split(".")[1]
        f = mode.frequency_hz * np.linspace(0.99, 1.01, 201)
        t = np.abs(transmissibility(model, f).element(group_dof[direction]))
        peak = f[np.argmax(t)]
        assert peak == pytest.approx(mode.frequency_hz, rel=1e-4), mode


def test_undamped_mode_on_grid_point_is_a_clear_error(baseline):
    """An exact hit on a lossless mode must not give inf/NaN silently."""
    lossless = variant(baseline, "gas.vertical.damping.quality_factor=.inf",
                       "gas.stiffness_scale.vertical=[1, 1, 1, 1]")
    model = freeze(assemble(lossless, 0.03), ["table.z"])
    f0 = next(m.frequency_hz for m in modes(model))
    # Scan tiny offsets: at least one of them makes Z exactly singular, or every
    # result is finite; either way no inf/NaN may come out.
    for f in f0 * (1 + np.arange(-50, 51) * np.finfo(float).eps):
        try:
            values = transmissibility(model, np.array([f])).values
        except ModelError as exc:
            assert "undamped mode" in str(exc)
        else:
            assert np.all(np.isfinite(values))


def test_modes_baseline_count_and_groups(baseline):
    found = modes(assemble(baseline, 0.03))
    assert len(found) == 12
    assert sorted(m.dominant_dof.split(".")[1] for m in found).count("x") == 3


def test_generalized_eigh_of_a_chain_and_of_a_coupled_mass():
    """Two equal masses m in a chain wall-k-m-k-m: w^2 = (k/m)(3 -+ sqrt 5)/2 (the
    textbook two-mass chain). With K = I and M = [[2, 1], [1, 2]] the eigenvalues are the
    reciprocals of M's, 1/3 and 1. The shapes are M-orthonormal in both."""
    k, m = 4.0, 2.0
    stiffness = np.array([[2 * k, -k], [-k, k]])
    mass = np.diag([m, m])
    values, shapes = generalized_eigh(stiffness, mass)
    # rtol: two eigenvalues of a 2x2 problem, a few round-offs each
    np.testing.assert_allclose(values, (k / m) * np.array([3 - 5**0.5, 3 + 5**0.5]) / 2,
                               rtol=1e-14)
    np.testing.assert_allclose(shapes.T @ mass @ shapes, np.eye(2), atol=1e-14)
    coupled = np.array([[2.0, 1.0], [1.0, 2.0]])
    values, shapes = generalized_eigh(np.eye(2), coupled)
    np.testing.assert_allclose(values, [1 / 3, 1.0], rtol=1e-14)
    np.testing.assert_allclose(shapes.T @ coupled @ shapes, np.eye(2), atol=1e-14)
    with pytest.raises(np.linalg.LinAlgError):  # M with a negative eigenvalue (-1)
        generalized_eigh(np.eye(2), np.array([[1.0, 2.0], [2.0, 1.0]]))


def test_exactly_singular_point_names_the_mode(baseline):
    """Deterministic version: a free body (no stiffness) at f = 0 is exactly singular."""
    from dataclasses import replace
    model = freeze(assemble(baseline, 0.03), ["table.z"])
    free_body = replace(model, stiffness=np.zeros_like(model.stiffness),
                        loss=np.zeros_like(model.loss), damping=np.zeros_like(model.damping))
    with pytest.raises(ModelError, match=r"singular at 0 Hz: .* undamped mode at 0 Hz \(table.z"):
        transmissibility(free_body, np.array([0.0, 1.0]))



def test_a_statically_unstable_model_is_refused(baseline):
    # Flexures 2 % weaker: the net IP stiffness is 1/400 of the flexure's, so it turns
    # negative (-7 x nominal) and the IP falls over; no frequency response means anything.
    from hamsas_cli.errors import ModelError
    from hamsas_cli.solve.modes import modes
    from hamsas_cli.solve.transmissibility import transmissibility
    from hamsas_cli.studies.sweep import batch_transmissibility

    weak = assemble(variant(baseline, "ip.flexure_stiffness_scale=[0.98, 0.98, 0.98, 0.98]"),
                    0.03)
    for call in (lambda: transmissibility(weak, np.array([1.0])),
                 lambda: transmissibility(weak, np.array([1.0]), solver="direct"),
                 lambda: modes(weak),
                 lambda: batch_transmissibility([assemble(baseline, 0.03), weak],
                                                np.array([1.0]))):
        with pytest.raises(ModelError, match="statically unstable.*ip"):
            call()


def test_one_static_stability_criterion_for_every_command():
    """Hand matrices around the tolerance (docs/model.md 4b): -1e-12 of the largest is
    round-off (neutral), -1e-6 is a real negative direction; a stack is judged per matrix,
    and check_static_stability (modes, transmissibility, sweep) says the same as the
    stacked test the Monte Carlo uses."""
    from hamsas_cli.model.assembly import STABILITY_TOLERANCE, statically_stable

    def k(lowest):
        return np.diag([1e6, 1.0, lowest * 1e6])

    stack = np.stack([k(1e-6), k(0.0), k(-1e-12), k(-1e-6), k(-STABILITY_TOLERANCE * 2)])
    assert statically_stable(stack).tolist() == [True, True, True, False, False]
    model = assemble(load_config(), 0.03)
    n = model.n_free
    for lowest, stable in ((-1e-12, True), (-1e-6, False)):
        stiffness = model.stiffness.copy()
        values, vectors = np.linalg.eigh(stiffness[:n, :n])
        values[0] = lowest * np.abs(values).max()
        stiffness[:n, :n] = (vectors * values) @ vectors.T
        bent = replace(model, stiffness=stiffness)
        assert statically_stable(bent.stiffness[:n, :n]) == stable
        if stable:
            check_static_stability(bent)
        else:
            with pytest.raises(ModelError, match="statically unstable"):
                check_static_stability(bent)


@pytest.mark.parametrize("alpha", [0.0, 0.3, 1.0])
def test_mixed_damping_splits_one_loss_angle_at_the_tuned_frequency(alpha):
    """k = 2 N/m, Q = 4, omega_ref = 3 rad/s: a dashpot alpha k/(Q omega_ref) and a loss
    stiffness (1 - alpha) k/Q (docs/model.md 2.6); at omega_ref their loss angle is 1/Q, at
    2 omega_ref it is (2 alpha + 1 - alpha)/Q, by hand."""
    from hamsas_cli.config.parameters import Damping
    from hamsas_cli.model.elements import _spring_terms

    row = np.array([1.0, -1.0])
    terms = _spring_terms("s", row, 2.0, Damping(type="mixed", quality_factor=4.0,
                                                 viscous_fraction=alpha), 3.0)
    c = sum(t.coefficient for t in terms if t.matrix == "damping")
    loss = sum(t.coefficient for t in terms if t.matrix == "loss")
    assert c == pytest.approx(alpha * 2.0 / (4.0 * 3.0), rel=1e-15, abs=0)
    assert loss == pytest.approx((1 - alpha) * 2.0 / 4.0, rel=1e-15, abs=0)
    for omega, angle in ((3.0, 1 / 4), (6.0, (2 * alpha + 1 - alpha) / 4)):
        assert (loss + omega * c) / 2.0 == pytest.approx(angle, rel=1e-14)


def test_component_labels_by_hand():
    """Edges 0-1, 1-2 (a chain: 0 and 2 linked through 1), 4-5; node 3 alone."""
    linked = np.zeros((6, 6), dtype=bool)
    for i, j in ((0, 1), (2, 1), (5, 4)):  # one direction each: the graph is undirected
        linked[i, j] = True
    assert component_labels(linked).tolist() == [0, 0, 0, 3, 4, 4]


def test_symmetric_baseline_groups_are_the_six_chains(baseline):
    """The symmetric model's coupled groups: x, y, z, roll, pitch, yaw chains, 12 DOF."""
    groups = coupled_groups(assemble(baseline, ip_frequency_hz=0.03))
    assert len(groups) == 6
    assert sorted(np.concatenate(groups).tolist()) == list(range(12))


def test_a_point_moves_with_its_body_by_hand_and_its_cached_rows_are_the_same():
    """A table point at r = (1, 2, 0) m, direction x: the row is 1 on table.x and the lever
    r x d = (0, 0, -2) on table.rz (a yaw theta moves the point by -2 theta along x). The
    rows the elements take from the cache (read-only) equal the uncached ones, bit for bit,
    for points whose coordinates are +0 or -0 alike."""
    from hamsas_cli.model.elements import AXES, axis_displacements, point_displacements

    row = point_displacements("table", np.array([1.0, 2.0, 0.0]), AXES[:1])[0]
    expected = np.zeros(len(dofs.ALL_COORDINATES))
    expected[dofs.index("table.x")], expected[dofs.index("table.rz")] = 1.0, -2.0
    np.testing.assert_array_equal(row, expected)
    for body in dofs.BODY_COORDINATES:
        for pos in ([0.3, -0.25, 0.0], [-0.0, 0.1, -0.0], [0.3, -0.25, 0.0]):  # (again: cached)
            cached = axis_displacements(body, np.array(pos))
            assert cached.tobytes() == point_displacements(body, np.array(pos)).tobytes()
            with pytest.raises(ValueError):
                cached[0, 0] = 1.0  # the cache cannot be changed by a caller


# Configurations that differ from the baseline in what each element's kept rows depend on
# (its geometry) or in which terms it makes (its layout), one at a time.
GEOMETRY_EDITS = (
    {"gas.position_offset_m": [[0.01, -0.02, 0.003], [0, 0, 0], [0, 0, 0], [0, 0, 0]]},
    {"gas.horizontal.frequency_hz": 0.09},  # the horizontal wands' arm ratio
    {"gas.vertical.notch_frequency_hz": 11.0},  # the vertical wands' arm ratio
    {"ip.position_offset_m": [[0, 0, 0], [0.0, 0.015, 0.0], [0, 0, 0], [0, 0, 0]]},
    {"ip.length_m": 0.5},
    {"ip.centre_of_mass_m": 0.2},  # a leg part's height
    {"ip.counterweight.mass_kg": 1.5},  # a second leg part, at its own height
    {"optical_table.centre_of_mass_offset_m": [0.002, -0.001, 0.03]},
    {"gas.vertical.counterweight_mass_kg": 0.0},  # no vertical wands: another layout
    {"ip.damping.type": "viscous"},  # a dashpot for the loss: another layout
)


def _cleared() -> None:
    """Every cache of :mod:`hamsas_cli.model.elements` emptied."""
    from hamsas_cli.model import elements

    for value in vars(elements).values():
        if hasattr(value, "cache_clear"):
            value.cache_clear()


@pytest.mark.parametrize("edit", GEOMETRY_EDITS, ids=lambda e: next(iter(e)))
def test_kept_rows_are_those_of_the_configuration_asked(baseline, edit):
    """The elements keep their rows per geometry and their structure per layout: asked for
    the baseline, then a configuration that differs in one such quantity, then the
    baseline again, each answer is the one made with every cache empty (a key that left
    out what the rows depend on would answer with the other configuration's rows)."""
    from hamsas_cli.config.edits import updated
    from hamsas_cli.model.elements import all_elements

    other = updated(baseline, edit)

    def made(params):
        return [(t.element, t.matrix, t.coefficient, t.row.tobytes(),
                 t.reference_angular_frequency) for t in all_elements(params, 0.03)]

    _cleared()
    fresh = {"baseline": made(baseline), "other": None}
    _cleared()
    fresh["other"] = made(other)
    assert fresh["other"] != fresh["baseline"]  # (the edit changes some term)
    _cleared()
    for name, params in (("baseline", baseline), ("other", other), ("baseline", baseline),
                         ("other", other)):
        assert made(params) == fresh[name], name
