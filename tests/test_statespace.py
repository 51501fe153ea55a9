"""The state-space export reproduces the direct transmissibility; files round-trip."""

from __future__ import annotations

import control
import numpy as np
import pytest
from conftest import variant
from typer.testing import CliRunner

from hamsas_cli.cli.app import app
from hamsas_cli.io.hdf5 import read_statespace
from hamsas_cli.model.assembly import assemble
from hamsas_cli.solve.statespace import frequency_response, state_space, viscous_equivalent
from hamsas_cli.solve.transmissibility import log_grid, transmissibility

runner = CliRunner()
GRID = log_grid(1e-3, 1e3, 800)
# Agreement between two double-precision solves of the same matrices: the IP's net
# stiffness is 1/400 of its flexure's and the little pendula are ~1e5 times stiffer than
# the IP, so each solve carries ~1e-16 x 1e5..1e6 relative error near the IP modes.
# 1e-8 bounds that with room; far below any physical effect.
RTOL = 1e-8


def _compare(result: np.ndarray, direct: np.ndarray) -> float:
    significant = np.abs(direct) > 1e-12 * np.abs(direct).max()
    return float(np.max(np.abs(result - direct)[significant] / np.abs(direct)[significant]))


def test_viscous_model_state_space_equals_direct_transmissibility(baseline):
    model = assemble(variant(baseline, "ip.damping.type=viscous"), 0.03)
    ss = state_space(model)
    assert ss.damping_note.startswith("exact")
    h = frequency_response(ss, GRID)[:, :6, :6]
    assert _compare(h, transmissibility(model, GRID).values) < RTOL


def test_hysteretic_becomes_the_equivalent_dashpot(baseline):
    model = assemble(baseline, 0.03)
    ss = state_space(model)
    assert ss.damping_note.startswith("approximate")
    equivalent, _ = viscous_equivalent(model)
    assert not np.any(equivalent.loss)
    h = frequency_response(ss, GRID)[:, :6, :6]
    assert _compare(h, transmissibility(equivalent, GRID).values) < RTOL
    # The IP's loss k_ip/Q at 30 mHz becomes c = k_ip / (Q omega_ip): with the net leg
    # stiffness k_ip = 10.289 N/m of docs/model.md, c = 18.19 N s/m per leg and direction.
    c = sum(t.coefficient for t in equivalent.terms
            if t.element == "ip_leg[0].x.loss(viscous equivalent)")
    assert c == pytest.approx(10.289 / (3.0 * 2 * np.pi * 0.03), rel=1e-4)
    # Same Q at the IP resonance: |T_x| at the IP mode within 1 % of the hysteretic one.
    f_ip = np.array([0.0300])
    hyst = abs(transmissibility(model, f_ip).element("x")[0])
    assert abs(frequency_response(ss, f_ip)[0, 0, 0]) == pytest.approx(hyst, rel=0.01)


def test_dc_gain_is_identity_and_python_control_agrees(baseline):
    ss = state_space(assemble(baseline, 0.03))
    np.testing.assert_allclose(frequency_response(ss, np.array([0.0]))[0, :6, :6], np.eye(6),
                               atol=1e-9)
    sys = control.ss(ss.a, ss.b, ss.c, ss.d)
    f = log_grid(0.01, 100, 60)
    resp = np.moveaxis(np.asarray(sys.frequency_response(2 * np.pi * f).frdata), -1, 0)
    assert _compare(resp, frequency_response(ss, f)) < 1e-6  # control's own evaluation


def test_forces_and_coordinate_outputs_are_named(baseline):
    ss = state_space(assemble(baseline, 0.03))
    assert ss.inputs[:6] == tuple(f"ground.{d}" for d in ("x", "y", "z", "rx", "ry", "rz"))
    i = ss.index("input", "force:spring_box.x")
    o = ss.index("output", "q:spring_box.x")
    # A static force F on the spring box moves it by F / K_eff: the static compliance
    # of the free system, (K_ff^-1)[box, box].
    model = assemble(baseline, 0.03)
    compliance = np.linalg.inv(model.stiffness[: model.n_free, : model.n_free])
    k = model.free_coordinates.index("spring_box.x")
    static = frequency_response(ss, np.array([0.0]))[0, o, i].real
    assert static == pytest.approx(compliance[k, k], rel=1e-9)


@pytest.mark.parametrize("fmt", ["h5", "mat"])
def test_statespace_command_round_trips(tmp_path, fmt, baseline):
    out = tmp_path / f"ss.{fmt}"
    result = runner.invoke(app, ["statespace", "--ip-freq", "0.02", "-o", str(out),
                                 "--format", fmt])
    assert result.exit_code == 0, result.output
    stored = read_statespace(out)
    direct = state_space(assemble(baseline, 0.02))
    np.testing.assert_array_equal(stored.a, direct.a)
    assert stored.states == direct.states and stored.outputs == direct.outputs
    assert stored.damping_note.startswith("approximate")
    bad = runner.invoke(app, ["statespace", "--format", "txt", "-o", str(tmp_path / "x")])
    assert bad.exit_code == 2 and "expected h5 or mat" in bad.output

