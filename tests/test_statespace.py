"""The state-space export: exact for viscous damping, a measured and reported fit for
hysteretic loss; python-control names; files round-trip."""

from __future__ import annotations

import math

import control
import numpy as np
import pytest
from conftest import variant
from typer.testing import CliRunner

from hamsas_cli.cli.app import app
from hamsas_cli.io.hdf5 import read_statespace
from hamsas_cli.model.assembly import assemble
from hamsas_cli.solve.modes import modes
from hamsas_cli.solve.statespace import (
    STATIC_STIFFNESS_FLOOR,
    TARGET_DB,
    TARGET_DEG,
    _loss_response,
    error_grid,
    frequency_response,
    maxwell_stiffness,
    state_space,
    to_control,
)
from hamsas_cli.solve.transmissibility import log_grid, transmissibility

runner = CliRunner()
GRID = log_grid(1e-3, 1e3, 800)
BAND = (0.01, 100.0)
# Agreement between two double-precision solves of the same matrices: the IP's net
# stiffness is 1/400 of its flexure's and the little pendula are ~1e5 times stiffer than
# the IP, so each solve carries ~1e-16 x 1e5..1e6 relative error near the IP modes.
# 1e-8 bounds that with room; far below any physical effect.
RTOL = 1e-8
# What the fit reaches on the baseline (measured 1.54 dB at 0.031 Hz in x, 9.97 deg at
# 0.026 Hz in rz, 3 branches): a regression bound, with ~5 % room. The target
# (TARGET_DB, TARGET_DEG) is ~3x smaller and out of reach of any passive causal fit
# (test_the_target_is_out_of_reach_of_a_passive_fit; docs/model.md, "State space").
BASELINE_DB, BASELINE_DEG = 1.6, 10.5


@pytest.fixture(scope="module")
def hysteretic(baseline):
    model = assemble(baseline, 0.03)
    return model, state_space(model)


def _compare(result: np.ndarray, direct: np.ndarray) -> float:
    significant = np.abs(direct) > 1e-12 * np.abs(direct).max()
    return float(np.max(np.abs(result - direct)[significant] / np.abs(direct)[significant]))


def _errors(model, ss, grid):
    """Independent measurement: max |dB| and |deg| of T_ss / T_direct over entries > -200 dB."""
    direct = transmissibility(model, grid, solver="direct").values
    fitted = frequency_response(ss, grid)[:, :6, :6]
    keep = np.abs(direct) > 1e-10
    ratio = fitted[keep] / direct[keep]
    return (float(np.max(np.abs(20 * np.log10(np.abs(ratio))))),
            float(np.max(np.abs(np.angle(ratio, deg=True)))))


def test_viscous_model_state_space_equals_direct_transmissibility(baseline):
    model = assemble(variant(baseline, "ip.damping.type=viscous"), 0.03)
    ss = state_space(model)
    assert ss.damping_note.startswith("exact")
    assert ss.approximation.method == "exact" and ss.approximation.extra_states == 0
    assert len(ss.states) == 2 * model.n_free  # no extra states
    h = frequency_response(ss, GRID)[:, :6, :6]
    assert _compare(h, transmissibility(model, GRID).values) < RTOL
    # its reported error is the rounding of the two solves
    assert ss.approximation.max_error_db < 1e-8 and ss.approximation.max_error_deg < 1e-7


def test_maxwell_branch_in_closed_form():
    # spring k in series with dashpot k tau: k i w tau / (1 + i w tau)
    tau = np.array([0.5, 2.0])
    w = np.array([1 / 0.5, 1 / 2.0, 1e-4, 1e4])
    h = maxwell_stiffness(w, tau)
    # at w tau = 1: storage 1/2, loss 1/2 (loss tangent 1, the branch's largest)
    assert h[0, 0] == pytest.approx(0.5 + 0.5j, abs=1e-15)
    assert h[1, 1] == pytest.approx(0.5 + 0.5j, abs=1e-15)
    # far below: a dashpot k tau (i w tau); far above: a spring k, loss 1/(w tau)
    assert h[2, 1] == pytest.approx(1j * 2e-4 + (2e-4) ** 2, rel=1e-7)  # + storage (w tau)^2
    assert h[3, 0].real == pytest.approx(1.0, rel=1e-7)
    assert h[3, 0].imag == pytest.approx(1 / (1e4 * 0.5), rel=1e-7)
    # the loss tangent imag/real = 1/(w tau), storage+loss from the internal coordinate:
    # k tau v' = k (u - v) -> v = u / (1 + i w tau), force k (u - v)
    x = 1j * 3.0 * 0.5
    assert maxwell_stiffness(np.array([3.0]), np.array([0.5]))[0, 0] == pytest.approx(
        1 - 1 / (1 + x), rel=1e-15)


def test_realisation_is_exact_for_its_fitted_loss(hysteretic):
    """A, B, C, D realise Z = K + h(s) K'' + i w C - w^2 M exactly (h the fitted series)."""
    model, ss = hysteretic
    fit = ss.approximation
    f = log_grid(1e-3, 1e3, 400)
    expected, _ = _loss_response(model, 2 * np.pi * f, fit.loss_factor(f))
    assert _compare(frequency_response(ss, f)[:, :6, :6], expected) < RTOL
    assert len(ss.states) == 2 * model.n_free + fit.extra_states
    assert fit.extra_states == fit.branches * fit.directions == 3 * 3  # rank K'' = 3 (x y rz)


def test_fit_meets_its_bound_on_the_baseline(hysteretic):
    model, ss = hysteretic
    fit = ss.approximation
    assert fit.method == "maxwell" and fit.band_hz == BAND and fit.branches == 3
    db, deg = _errors(model, ss, error_grid(model, BAND))
    assert db <= BASELINE_DB and deg <= BASELINE_DEG
    # 13 dB at 1 Hz before (the dashpot at each element's tuned frequency); now 1.2 dB
    one = np.array([1.0])
    t_ss = frequency_response(ss, one)[0, 0, 0]
    t_direct = transmissibility(model, one, solver="direct").values[0, 0, 0]
    assert abs(20 * np.log10(abs(t_ss / t_direct))) < 1.3
    # the 94.6 Hz little-pendulum peak (Q ~ 2e4 from the IP loss alone; -99 % before)
    lp = [m for m in modes(model) if m.dominant_dof == "ip.x"][0]
    peak = np.array([lp.frequency_hz])
    ratio = (frequency_response(ss, peak)[0, 0, 0]
             / transmissibility(model, peak, solver="direct").values[0, 0, 0])
    assert abs(20 * np.log10(abs(ratio))) < BASELINE_DB


def test_the_target_is_out_of_reach_of_a_passive_fit(hysteretic):
    """First order, every candidate branch allowed: ~3x the issue's target (docs/model.md).

    Kramers-Kronig: a causal loss nearly constant over the IP's 0.02-1 Hz must have a
    storage stiffness rising by (2/pi) phi k per neper; the direct solve has none.
    """
    _, ss = hysteretic
    assert 2.5 < ss.approximation.best_ratio < ss.approximation.predicted_ratio * 1.0001
    assert ss.approximation.predicted_ratio <= 1.02 * ss.approximation.best_ratio
    assert ss.approximation.max_error_db > TARGET_DB  # the line printed states it as a bound
    assert "the export's bound" in ss.damping_note and "not met" not in ss.damping_note


def test_reported_error_equals_the_error_measured_here(hysteretic):
    model, ss = hysteretic
    fit = ss.approximation
    db, deg = _errors(model, ss, error_grid(model, BAND))
    assert fit.max_error_db == pytest.approx(db, rel=1e-9)
    assert fit.max_error_deg == pytest.approx(deg, rel=1e-9)
    # x and y are symmetric: their errors tie, and round-off picks which one is reported.
    assert fit.worst_db_entry in ("x/x", "y/y") and 0.02 < fit.worst_db_hz < 0.05
    # A grid the export did not use (4x denser, wider windows at the modes) finds nothing
    # the reported numbers miss.
    extra = [m.frequency_hz * (1 + np.linspace(-10, 10, 401) / (2 * m.quality_factor))
             for m in modes(model) if math.isfinite(m.quality_factor)]
    other = np.unique(np.concatenate([log_grid(*BAND, 3201)] + extra))
    other = other[(other >= BAND[0]) & (other <= BAND[1])]
    db2, deg2 = _errors(model, ss, other)
    assert db2 <= db + 0.01 and deg2 <= deg + 0.05


def test_fit_is_passive_and_stable(hysteretic):
    model, ss = hysteretic
    fit = ss.approximation
    assert min(fit.branch_weight) > 0 and fit.inertance_s2 >= 0
    assert fit.static_offset >= -STATIC_STIFFNESS_FLOOR * 3.0 - 1e-9  # IP Q = 3: >= -1.5
    assert np.linalg.eigvals(ss.a).real.max() < 0
    n = model.n_free
    static = model.stiffness[:n, :n] + fit.static_offset * model.loss[:n, :n]
    assert np.linalg.eigvalsh(static).min() > 0


def test_fewer_branches_cost_accuracy(baseline):
    model = assemble(baseline, 0.03)
    two = state_space(model, BAND, branches=2).approximation
    assert two.branches == 2 and two.extra_states == 6
    assert two.max_error_db > BASELINE_DB  # 2.6 dB: why the default is 3
    narrow = state_space(model, (1.0, 100.0)).approximation  # above the IP: target met
    assert narrow.max_error_db <= TARGET_DB and narrow.max_error_deg <= TARGET_DEG
    assert "within 0.5 dB/3 deg" in state_space(model, (1.0, 100.0)).damping_note


def test_dc_gain_is_identity_and_python_control_agrees(hysteretic):
    _, ss = hysteretic
    np.testing.assert_allclose(frequency_response(ss, np.array([0.0]))[0, :6, :6], np.eye(6),
                               atol=1e-9)
    sys = control.ss(ss.a, ss.b, ss.c, ss.d)
    f = log_grid(0.01, 100, 60)
    resp = np.moveaxis(np.asarray(sys.frequency_response(2 * np.pi * f).frdata), -1, 0)
    assert _compare(resp, frequency_response(ss, f)) < 1e-6  # control's own evaluation


def test_to_control_keeps_names_and_response(hysteretic):
    _, ss = hysteretic
    sys = to_control(ss)
    assert tuple(sys.input_labels) == ss.inputs
    assert tuple(sys.output_labels) == ss.outputs
    assert tuple(sys.state_labels) == ss.states
    assert all(c.isalnum() or c == "_" for name in ss.states + ss.inputs + ss.outputs
               for c in name)
    f = log_grid(0.01, 100, 60)
    resp = np.moveaxis(np.asarray(sys.frequency_response(2 * np.pi * f).frdata), -1, 0)
    assert _compare(resp, frequency_response(ss, f)) < 1e-6
    # named signals work in python-control: ground x to table x
    sub = sys[ss.index("output", "table_x"), ss.index("input", "ground_x")]
    assert abs(sub(2j * np.pi * 1.0)) == pytest.approx(
        abs(frequency_response(ss, np.array([1.0]))[0, 0, 0]), rel=1e-6)


def test_forces_and_coordinate_outputs_are_named(baseline, hysteretic):
    _, ss = hysteretic
    assert ss.inputs[:6] == tuple(f"ground_{d}" for d in ("x", "y", "z", "rx", "ry", "rz"))
    assert ss.outputs[:6] == tuple(f"table_{d}" for d in ("x", "y", "z", "rx", "ry", "rz"))
    assert ss.states[-1] == "maxwell_3_3"
    # A static force F on the spring box moves it by F / K_eff: the static compliance
    # of the free system, (K_ff^-1)[box, box] -- exact with viscous damping ...
    viscous = assemble(variant(baseline, "ip.damping.type=viscous"), 0.03)
    for model, s, offset in ((viscous, state_space(viscous), 0.0),
                             (assemble(baseline, 0.03), ss, ss.approximation.static_offset)):
        n = model.n_free
        # ... and, with the fit, that of its static stiffness K + g0 K'' (g0 = -1.5: the IP
        # at half its stiffness at DC, a consequence of a causal constant-loss fit)
        compliance = np.linalg.inv(model.stiffness[:n, :n] + offset * model.loss[:n, :n])
        k = model.free_coordinates.index("spring_box.x")
        i = s.index("input", "force_spring_box_x")
        o = s.index("output", "q_spring_box_x")
        static = frequency_response(s, np.array([0.0]))[0, o, i].real
        assert static == pytest.approx(compliance[k, k], rel=1e-9)


@pytest.mark.parametrize("fmt", ["h5", "mat"])
def test_statespace_command_round_trips(tmp_path, fmt, baseline):
    out = tmp_path / f"ss.{fmt}"
    result = runner.invoke(app, ["statespace", "--ip-freq", "0.02", "-o", str(out),
                                 "--format", fmt, "--fmin", "0.02", "--branches", "2"])
    assert result.exit_code == 0, result.output
    stored = read_statespace(out)
    direct = state_space(assemble(baseline, 0.02), (0.02, 100.0), branches=2)
    np.testing.assert_array_equal(stored.a, direct.a)
    assert stored.states == direct.states and stored.outputs == direct.outputs
    assert stored.inputs == direct.inputs
    assert stored.approximation == direct.approximation  # method, band, branches, error
    assert stored.approximation.band_hz == (0.02, 100.0) and stored.approximation.branches == 2
    assert stored.damping_note == direct.damping_note and stored.damping_note.startswith("fitted")
    fit = direct.approximation
    assert f"max {fit.max_error_db:.3g} dB" in result.output
    assert f"{fit.max_error_deg:.3g} deg" in result.output and "2 branches" in result.output
    bad = runner.invoke(app, ["statespace", "--format", "txt", "--ip-freq", "0.02", "-o",
                              str(tmp_path / "x")])
    assert bad.exit_code == 2 and "'txt' is not one of 'h5', 'mat'" in bad.output
    bad = runner.invoke(app, ["statespace", "--fmin", "10", "--fmax", "1", "--ip-freq",
                              "0.02", "-o", str(tmp_path / "x.h5")])
    assert bad.exit_code == 2 and "--fmin --fmax 10 1: expected 0.0001 <= low < high" in bad.output
