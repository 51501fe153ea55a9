"""Asymmetries: zero cross-coupling when symmetric, first-order growth when not."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import variant
from typer.testing import CliRunner

from hamsas_cli.cli.app import app
from hamsas_cli.model.assembly import assemble
from hamsas_cli.solve.features import cross_coupling
from hamsas_cli.solve.transmissibility import log_grid, transmissibility

GRID = log_grid(0.01, 40, 400)
DOF = {d: i for i, d in enumerate(("x", "y", "z", "rx", "ry", "rz"))}


def coupling(params, pair):
    t = transmissibility(assemble(params, 0.03), GRID).values
    return cross_coupling(t)[DOF[pair[0]], DOF[pair[1]]]


def test_symmetric_baseline_has_zero_cross_coupling(baseline):
    # zero up to rounding (the modal solver's sums leave ~1e-17; asymmetries below give
    # ~1e-4 and up)
    c = cross_coupling(transmissibility(assemble(baseline, 0.03), GRID).values)
    assert np.all(c[~np.eye(6, dtype=bool)] < 1e-12) and np.all(np.diag(c) == 1)


@pytest.mark.parametrize(
    ("knob", "value", "pair"),
    [
        # COM above the GAS plane: horizontal motion of the springs' plane pitches the table
        ("optical_table.centre_of_mass_offset_m", "[0.0, 0.0, {e}]", ("ry", "x")),
        # one stiffer vertical GAS filter: vertical motion rolls and pitches the table
        ("gas.stiffness_scale.vertical", "[{s}, 1.0, 1.0, 1.0]", ("rx", "z")),
        # one IP leg with a stiffer flexure: x ground motion yaws the platform
        ("ip.flexure_stiffness_scale", "[{s}, 1.0, 1.0, 1.0]", ("rz", "x")),
        # one GAS filter moved along x: its horizontal spring torques the table in yaw
        ("gas.position_offset_m", "[[0.0, {e}, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], "
                                  "[0.0, 0.0, 0.0]]", ("rz", "x")),
    ],
)
def test_small_asymmetry_gives_first_order_coupling(baseline, knob, value, pair):
    # A perturbation of size e couples to first order: c(2e) / c(e) = 2 within O(e),
    # checked at e = 1e-4 (m, or relative for scales) where O(e) terms are < 1 %.
    def make(e):
        return variant(baseline, f"{knob}={value.format(e=e, s=1 + e)}")

    c1, c2 = coupling(make(1e-4), pair), coupling(make(2e-4), pair)
    assert c1 > 0
    assert c2 / c1 == pytest.approx(2.0, rel=0.01)


def test_coupling_command_prints_the_matrix():
    result = CliRunner().invoke(app, [
        "coupling", "--ip-freq", "0.03", "--points", "200",
        "--set", "optical_table.centre_of_mass_offset_m=[0.0, 0.0, 0.01]"])
    assert result.exit_code == 0, result.output
    assert "largest cross-coupling" in result.output
    bad = CliRunner().invoke(app, ["coupling", "--set",
                                   "gas.position_offset_m=[[0, 0, 0]]"])
    assert bad.exit_code == 2 and "gas.position_offset_m" in bad.output
