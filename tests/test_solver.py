"""The modal solver against the direct solve, python-control and a 1-DOF formula (accuracy only).

Error measure: for each frequency and table DOF (row ``i``), ``max_j |T_ij - T'_ij|`` relative
to ``max_j |T'_ij|`` -- each output's error relative to its largest response. In the
symmetric baseline every row has one non-zero element, so this is the element-wise relative
error of the diagonal; in an asymmetric model it keeps cross-couplings 1e-10 below the
diagonal (whose direct solve itself has only a few correct digits) from deciding the test.

Targets (issue 5): <= 1e-9 off resonance, <= 1e-6 on peaks of Q up to 5e4. Measured here:
~1e-11 everywhere; the tests hold the issue's targets, not the measured values.
"""

from __future__ import annotations

from dataclasses import replace

import control
import numpy as np
import pytest
from conftest import variant

from hamsas_cli import dofs
from hamsas_cli.errors import ModelError
from hamsas_cli.model.assembly import assemble, freeze
from hamsas_cli.solve.kernel import MODAL_CONDITION_LIMIT, dynamic_stiffness_of
from hamsas_cli.solve.modes import modes
from hamsas_cli.solve.transmissibility import (
    direct_response,
    modal_form,
    modal_response,
    off_resonance,
    resonance_points,
    transmissibility,
)

OFF_PEAK = 1e-9  # issue 5's target away from resonances
ON_PEAK = 1e-6   # issue 5's target on the peaks (Q up to 5e4)

ASYMMETRIC = ("gas.stiffness_scale.vertical=[1.3, 1.0, 0.8, 1.0]",
              "gas.stiffness_scale.horizontal=[1.0, 1.2, 1.0, 1.0]")
HYSTERETIC_GAS = ("gas.vertical.damping.type=hysteretic",
                  "gas.horizontal.damping.type=hysteretic")
# A hysteretic IP with Q = 6 leaves the little-pendulum modes at Q = 3.7e4 and 5.0e4.
HIGH_Q = ("ip.damping.quality_factor=6",)


def row_error(got: np.ndarray, expected: np.ndarray) -> np.ndarray:
    """Per frequency: the worst row's max |error| over that row's largest |expected|."""
    scale = np.abs(expected).max(axis=2)
    return (np.abs(got - expected).max(axis=2) / scale).max(axis=1)


def wide_grid() -> np.ndarray:
    """0 Hz, then 1e-4 .. 1e4 Hz: far below, among and far above every mode."""
    return np.concatenate([[0.0], np.geomspace(1e-4, 1e4, 3001)])


@pytest.mark.parametrize("overrides", [(), HYSTERETIC_GAS, HIGH_Q, ASYMMETRIC,
                                       ("gas.stiffness_scale.vertical=[1.01, 1, 1, 1]",)],
                         ids=["baseline", "hysteretic-gas", "q5e4", "asymmetric",
                              "asymmetric-1%"])
def test_modal_matches_direct_off_and_on_peak(baseline, overrides):
    """The default (auto) solver is modal for these models and meets both targets."""
    model = assemble(variant(baseline, *overrides), 0.03)
    f = wide_grid()
    result = transmissibility(model, f)
    assert result.solver == "modal"
    error = row_error(result.values, direct_response(model, f))
    assert error[off_resonance(model, f)].max() <= OFF_PEAK
    assert error.max() <= ON_PEAK  # the grid's points near the modes
    peaks = resonance_points(model)
    on_peak = row_error(transmissibility(model, peaks).values, direct_response(model, peaks))
    assert on_peak.max() <= ON_PEAK


def test_high_q_peaks_really_are_high_q(baseline):
    """The Q = 5e4 case above is what it says: the little-pendulum modes reach Q = 5e4."""
    qs = [m.quality_factor for m in modes(assemble(variant(baseline, *HIGH_Q), 0.03))]
    assert max(qs) == pytest.approx(5e4, rel=0.02)


@pytest.mark.parametrize("overrides", [(), HYSTERETIC_GAS, ASYMMETRIC])
def test_dc_is_identity_and_continuous(baseline, overrides):
    """T(0) = I (a rigid ground displacement stretches no spring) from the modal sum
    T(0) = D - sum_j R_j / p_j, and T -> I continuously from above (1e-8 Hz)."""
    model = assemble(variant(baseline, *overrides), 0.03)
    t = transmissibility(model, np.array([0.0, 1e-8]), solver="modal").values
    # The static solve errs by ~cond(K_ff) eps (4e5 x 2e-16 here); x10 margin.
    k_ff = model.stiffness[model.free, model.free]
    atol = 10 * np.linalg.cond(k_ff) * np.finfo(float).eps
    np.testing.assert_allclose(t[0], np.eye(6), rtol=0, atol=atol)
    # At 1e-8 Hz T - I ~ (f/f_ip)^2 = 1e-13, below the same rounding.
    np.testing.assert_allclose(t[1], np.eye(6), rtol=0, atol=atol)


def test_far_above_the_modes_no_cancellation(baseline):
    """Above every pole the response falls as 1/f^2 onto the wands' plateau (|T_xx| ~ 4e-8
    at 1 kHz, 4e-16 at 10 MHz) while the terms R_j/(s - p_j) of a plain modal sum stay
    ~R/s: they cancel, and the plain sum loses digits in proportion to f (measured: 2e-12
    at 10 kHz, 2e-9 at 10 MHz). The asymptotic form D + m_0/s + m_1/s^2 + O(s^-3), with
    m_0, m_1 from the matrices, has no cancellation: measured <= 2e-15, a few ulps; 1e-13
    leaves a 50x margin and still fails a plain sum from 1 kHz up."""
    model = assemble(baseline, 0.03)
    f = np.geomspace(1e3, 1e7, 201)
    got = transmissibility(model, f, solver="modal").values
    expected = direct_response(model, f)
    j = dofs.TABLE_DOFS.index
    assert np.abs(expected[0, j("x"), j("x")]) < 1e-7  # the regime in question
    diagonal = np.diagonal(got, axis1=1, axis2=2)
    reference = np.diagonal(expected, axis1=1, axis2=2)
    np.testing.assert_allclose(diagonal, reference, rtol=1e-13, atol=0)


def test_hysteretic_single_dof_against_its_formula(baseline):
    """A 1-DOF model (the IP leg alone, hysteretic Q = 3) has T = O_f (-z_fg / z_ff) + O_g with
    scalar z = k + i k'' + i w c - w^2 m: no solve at all, so an independent reference. The
    modal form must reproduce it on and off the peak, which needs the complex-stiffness pole
    pair (one pole in the right half plane)."""
    model = freeze(assemble(baseline, 0.03), ["ip.x"])
    assert model.loss[0, 0] > 0
    form = modal_form(model)
    assert (form.poles.real > 0).sum() == 1  # the non-causal partner of the hysteretic mode
    f0 = modes(model)[0].frequency_hz
    f = np.concatenate([[0.0], np.geomspace(1e-4, 1e4, 801), f0 * np.array([1, 1 + 1 / 6])])
    w = 2 * np.pi * f[:, None]
    z = model.stiffness + 1j * model.loss + 1j * w[:, :, None] * model.damping \
        - w[:, :, None] ** 2 * model.mass
    i = dofs.TABLE_DOFS.index("x")
    expected = (model.output[i, 0] * -z[:, 0, 1:] / z[:, 0, 0][:, None]
                + model.output[i, 1:])
    got = transmissibility(model, f, solver="modal").values[:, i, :]
    np.testing.assert_allclose(got, expected, rtol=OFF_PEAK, atol=1e-15)


def test_python_control_agrees(baseline):
    """python-control's ``ss(A, B, C, D).frequency_response`` of an independent realisation:
    p = q + M^-1 M_g g removes the g'' input, v = p' + M^-1 (C_g - C P) g the g' input.
    The loss matrix must be zero (python-control takes a real A): the IP is made viscous.
    python-control evaluates C (sI - A)^-1 B on this unbalanced 24-state realisation with
    ~1e-6 relative error (measured, worst near 30 Hz), so this checks the formulation
    (signs, ground input, units), and the direct comparison checks the digits."""
    model = assemble(variant(baseline, "ip.damping.type=viscous"), 0.03)
    assert not model.loss.any()
    f, g = model.free, model.ground
    m, c, k = model.mass[f, f], model.damping[f, f], model.stiffness[f, f]
    m_g, c_g, k_g = model.mass[f, g], model.damping[f, g], model.stiffness[f, g]
    n = model.n_free
    m_inv = np.linalg.inv(m)
    p = m_inv @ m_g
    e = m_inv @ (c_g - c @ p)
    a = np.block([[np.zeros((n, n)), np.eye(n)], [-m_inv @ k, -m_inv @ c]])
    b = np.vstack([-e, m_inv @ (c @ e - k_g + k @ p)])
    out = np.hstack([model.output[:, f], np.zeros((6, n))])
    d = model.output[:, g] - model.output[:, f] @ p
    freq = np.geomspace(1e-4, 1e4, 801)
    response = control.ss(a, b, out, d).frequency_response(2 * np.pi * freq)
    expected = np.moveaxis(response.complex, -1, 0)
    got = transmissibility(model, freq).values
    assert row_error(got, expected).max() < 1e-5


def test_structural_zeros_stay_exactly_zero(baseline):
    """Groups are decomposed separately: x never responds to z, even in an asymmetric model."""
    model = assemble(variant(baseline, *ASYMMETRIC), 0.03)
    t = transmissibility(model, wide_grid(), solver="modal").values
    j = dofs.TABLE_DOFS.index
    for out in ("x", "y", "rz"):
        for inp in ("z", "rx", "ry"):
            assert np.abs(t[:, j(out), j(inp)]).max() == 0.0
            assert np.abs(t[:, j(inp), j(out)]).max() == 0.0


def test_chunking_and_order_do_not_change_the_result(baseline):
    """Chunks and the per-group choice of form are per point: a shuffled grid evaluated in
    chunks of 7 gives the same numbers as one sorted block, up to the order of summation:
    an ulp of the largest term of the sum, and near the 20 Hz notches the IP modes' terms
    are ~3500x the response (measured), hence 1e-16 x 1e4 x 10 (margin) = 1e-11. (The
    baseline's rounding-level cross terms, 1e-24, are sums that cancel completely and are
    not compared element-wise.)"""
    model = assemble(variant(baseline, *HYSTERETIC_GAS), 0.03)
    form = modal_form(model)
    f = wide_grid()
    order = np.random.default_rng(1).permutation(len(f))
    whole = modal_response(form, f, chunk=len(f))
    pieces = modal_response(form, f[order], chunk=7)
    assert row_error(pieces, whole[order]).max() < 1e-11


def test_ill_conditioned_basis_falls_back_to_direct(baseline):
    """Critical damping (Q = 0.5 of the single-DOF vertical GAS group) merges two poles: the
    eigenvector basis is defective, auto solves directly and says so."""
    model = assemble(variant(baseline, "gas.vertical.damping.quality_factor=0.5"), 0.03)
    assert modal_form(model).condition > MODAL_CONDITION_LIMIT
    f = wide_grid()
    result = transmissibility(model, f)
    assert result.solver == "direct"
    np.testing.assert_array_equal(result.values, direct_response(model, f))


@pytest.mark.parametrize("excess", [1e-4, 1e-6, 1e-8, 1e-10, 1e-11, 1e-12])
def test_near_critical_damping(baseline, excess):
    """Q = 0.5 + excess: two poles approach each other and cond(V) grows as 1/sqrt(excess)
    (3e2 .. 3e6). Wherever auto picks modal it meets the target, and just past the limit
    (1e-12: cond(V) ~ 3e6) the forced modal sum still does: the fallback does not hide a
    region where modal would fail silently. (This caught a refinement step jumping to
    the partner pole.)"""
    q = 0.5 + excess
    model = assemble(variant(baseline, f"gas.vertical.damping.quality_factor={q!r}"), 0.03)
    condition = modal_form(model).condition
    f = wide_grid()
    result = transmissibility(model, f)
    assert result.solver == ("modal" if condition <= MODAL_CONDITION_LIMIT else "direct")
    forced = transmissibility(model, f, solver="modal").values
    assert row_error(forced, direct_response(model, f)).max() <= OFF_PEAK
    if excess == 1e-12:
        assert MODAL_CONDITION_LIMIT < condition < 1e8


def test_forced_modal_on_a_singular_basis_is_a_clear_error(baseline):
    """A free body (no stiffness, no damping) has a double pole at 0 with one eigenvector."""
    model = freeze(assemble(baseline, 0.03), ["table.z"])
    free_body = replace(model, stiffness=np.zeros_like(model.stiffness),
                        loss=np.zeros_like(model.loss), damping=np.zeros_like(model.damping))
    with pytest.raises(ModelError, match="complete eigenvector basis"):
        transmissibility(free_body, np.array([1.0]), solver="modal")
    assert transmissibility(free_body, np.array([1.0])).solver == "direct"


def test_direct_is_selectable_and_unknown_solver_rejected(baseline):
    model = assemble(baseline, 0.03)
    assert transmissibility(model, np.array([1.0]), solver="direct").solver == "direct"
    with pytest.raises(ModelError, match="solver must be one of auto, modal, direct; got 'fast'"):
        transmissibility(model, np.array([1.0]), solver="fast")  # type: ignore[arg-type]


def test_the_half_power_band_is_where_an_oscillator_s_power_halves():
    """A viscous oscillator 1 / (1 - r^2 + i r/Q), Q = 100: at f0 (1 -+ 1/(2Q)) its power
    is half the peak's, to first order in 1/Q (the tolerance 2/Q is that order's size)."""
    from hamsas_cli.solve.features import half_power_band

    q = 100.0
    low, high = half_power_band(1.0, q)
    assert (low, high) == (0.995, 1.005)
    r = np.array([low, 1.0, high])
    power = np.abs(1 / (1 - r**2 + 1j * r / q)) ** 2
    assert np.allclose(power[[0, 2]] / power[1], 0.5, atol=2 / q)


def test_the_real_dynamic_stiffness_is_the_complex_formula_float_for_float():
    """``dynamic_stiffness_of`` builds real matrices' ``Z`` part by part (no complex
    temporaries): it must give exactly the floats of ``K + 1j K'' + 1j w C - w^2 M``,
    signed zeros included (a ``-0`` entry decides ``np.angle``: 0 or pi), w = 0 too, for
    the model's matrices: M, K of either sign, C and K'' >= 0."""
    rng = np.random.default_rng(3)
    shape = (5, 4, 4)
    # entries of both signs with exact zeros of both signs (x * 0 keeps x's sign)
    m, k, c, loss = (rng.normal(size=shape) * (rng.random(shape) < 0.5) for _ in range(4))
    w = np.array([0.0, 0.5, 1.0, 7.0, 300.0])[:, None, None]
    got = dynamic_stiffness_of(m, k, np.abs(c), np.abs(loss), w)
    expected = k + 1j * np.abs(loss) + 1j * w * np.abs(c) - w**2 * m
    for part in (np.real, np.imag):
        assert np.array_equal(part(got), part(expected))
        assert np.array_equal(np.signbit(part(got)), np.signbit(part(expected)))
