"""Tier 1: closed forms anyone can redo by hand (docs/physics.md), against the assembled model.

The expected values are computed here from the T060037 table numbers with the
formulas of docs/physics.md, independently of hamsas' own element code.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import LOSSLESS, variant

from hamsas_cli.model.assembly import assemble, freeze
from hamsas_cli.model.elements import wand_design
from hamsas_cli.solve.modes import modes
from hamsas_cli.solve.transmissibility import transmissibility

G = 9.81
M_TABLE, M_BOX = 906.0, 250.0
M_WANDS = 12 * 0.1  # 4 filters x 3 wands x 0.1 kg
M_SUPPORTED = M_TABLE + M_BOX + M_WANDS
L, M_LEG, I_LEG = 0.685, 2.858, 0.061

# Rounding: tests on exact algebra (same formula, different code path) use 1e-9
# relative: a 12x12 complex solve loses ~1e-13 at these condition numbers.
EXACT = 1e-9


def wand_ratio(f0: float, fn: float, payload: float, m_c: float) -> float:
    """r from docs/physics.md "GAS stage with a wand": (f0/fn)^2 = m_c r (1+r) / (M + m_c r^2),
    solved with numpy.roots."""
    rho = (f0 / fn) ** 2
    roots = np.roots([m_c * (1 - rho), m_c, -rho * payload])
    return float(roots[roots > 0][0].real)


def test_dc_transmissibility_is_identity(baseline):
    """T(0) = I: a rigid displacement of the ground stretches no spring."""
    for params in (baseline,
                   variant(baseline, "gas.vertical.damping.type=hysteretic"),
                   variant(baseline, "gas.stiffness_scale.vertical=[1.3, 1, 0.8, 1]",
                           "gas.stiffness_scale.horizontal=[1, 1.2, 1, 1]")):
        for f_ip in (0.03, 0.02):
            model = assemble(params, f_ip)
            t = transmissibility(model, np.array([0.0])).values[0]
            # A backward-stable solve errs by ~cond(K_ff) * eps (4e5 * 2e-16 here); x10 margin.
            k_ff = model.stiffness[model.free, model.free]
            atol = 10 * np.linalg.cond(k_ff) * np.finfo(float).eps
            np.testing.assert_allclose(t, np.eye(6), rtol=0, atol=atol)


def test_wand_geometry_matches_physics_primer(baseline):
    """docs/physics.md "What the table implies": horizontal r = 0.879, a = 0.275 m;
    vertical a = 46.9 m (3 digits given)."""
    h = wand_design(baseline.gas.horizontal, M_TABLE / 4)
    v = wand_design(baseline.gas.vertical, M_TABLE / 4)
    assert h.arm_ratio == pytest.approx(0.879, abs=5e-4)
    assert h.payload_arm_m == pytest.approx(0.275, abs=5e-4)
    assert v.payload_arm_m == pytest.approx(46.9, abs=0.05)
    assert 20 * math.log10(h.saturation) == pytest.approx(-62.7, abs=0.05)
    assert 20 * math.log10(v.saturation) == pytest.approx(-113, abs=0.5)


@pytest.mark.parametrize("damping", ["viscous", "hysteretic", "lossless"])
def test_single_gas_vertical_stage_with_wand(baseline, damping):
    """Table z on four GAS filters + wands (spring box tied to the ground) vs the closed form

    T = (k' - w^2 m_c r (1+r)) / (k' - w^2 (M + m_c r^2)) per filter, k' = k + i w c
    (viscous), k (1 + i/Q) (hysteretic) or k (lossless), docs/physics.md "GAS stage with a wand".
    """
    q = 3.0
    if damping == "lossless":
        params = variant(baseline, "gas.vertical.damping.quality_factor=.inf")
    else:
        params = variant(baseline, f"gas.vertical.damping.type={damping}",
                         f"gas.vertical.damping.quality_factor={q}")
    f = np.geomspace(1e-3, 1e4, 400)
    w = 2 * np.pi * f
    f0, fn, m_c, payload = 0.03, 20.0, 0.1, M_TABLE / 4
    r = wand_ratio(f0, fn, payload, m_c)
    w0 = 2 * np.pi * f0
    k = w0**2 * (payload + m_c * r**2)
    if damping == "viscous":
        k_complex = k + 1j * w * k / (q * w0)
    elif damping == "hysteretic":
        k_complex = k * (1 + 1j / q) * np.ones_like(w)
    else:
        k_complex = k * np.ones_like(w)
    expected = (k_complex - w**2 * m_c * r * (1 + r)) / (k_complex - w**2 * (payload + m_c * r**2))
    got = transmissibility(assemble(params, 0.03), f).element("z")
    np.testing.assert_allclose(got, expected, rtol=EXACT, atol=0)


def test_lossless_gas_notch_and_plateau(baseline):
    """Defining properties, without any formula: |T_z(20 Hz)| = 0, T_z(inf) = (f0/fn)^2."""
    model = assemble(variant(baseline, *LOSSLESS), 0.03)
    t = transmissibility(model, np.array([20.0, 1e7])).element("z")
    assert abs(t[0]) < 1e-12
    assert t[1].real == pytest.approx((0.03 / 20) ** 2, rel=1e-6)  # 1e7 Hz: (f0/f)^2 ~ 1e-17


def ip_constants(d_from_bottom: float, extra: tuple[float, float] | None = None):
    """A and B of docs/physics.md "Inverted-pendulum leg" for four legs (x direction: I_yy),
    optionally an extra point mass."""
    parts = [(M_LEG, d_from_bottom, I_LEG)]
    if extra is not None:
        parts.append((extra[0], extra[1], 0.0))
    a = M_SUPPORTED + 4 * sum(m * (d / L) ** 2 + i / L**2 for m, d, i in parts)
    b = 4 * sum(m * (d / L) * (1 - d / L) - i / L**2 for m, d, i in parts)
    return a, b


@pytest.mark.parametrize(
    ("overrides", "d_from_bottom", "extra"),
    [
        ((), 0.685 - 0.534, None),
        (("ip.centre_of_mass_measured_from=bottom",), 0.534, None),
        (("ip.counterweight.mass_kg=1.5", "ip.counterweight.position_m=-0.12"), 0.151, (1.5, -0.12)),
    ],
)
def test_ip_alone_is_the_compound_pendulum(baseline, overrides, d_from_bottom, extra):
    """Freeze all DOF but ip.x (payload rigid on the leg tops): T = (k + w^2 B)/(k - w^2 A),
    k = (2 pi f_ip)^2 A (1 + i/Q) with the baseline's hysteretic Q = 3
    (docs/physics.md, "Inverted-pendulum leg")."""
    params = variant(baseline, *overrides)
    a, b = ip_constants(d_from_bottom, extra)
    f_ip = 0.03
    k = (2 * np.pi * f_ip) ** 2 * a * (1 + 1j / 3.0)
    f = np.geomspace(1e-3, 1e3, 300)
    w = 2 * np.pi * f
    expected = (k + w**2 * b) / (k - w**2 * a)
    model = freeze(assemble(params, f_ip), ["ip.x"])
    assert model.n_free == 1
    got = transmissibility(model, f).element("x")
    np.testing.assert_allclose(got, expected, rtol=EXACT, atol=0)


def test_ip_saturation_value(baseline):
    """docs/physics.md "What the table implies": B = 0.36 kg per leg, saturation -58.1 dB with
    the full load (either COM reading)."""
    a, b = ip_constants(0.151)
    assert b / 4 == pytest.approx(0.361, abs=1e-3)
    assert 20 * math.log10(b / a) == pytest.approx(-58.1, abs=0.05)
    a2, b2 = ip_constants(0.534)
    assert b2 == pytest.approx(b, rel=1e-12)  # symmetric under d <-> L - d


def test_little_pendulum_mode(baseline):
    """Leg-top effective mass on W/l (docs/physics.md "Little pendula": 9.45e4 N/m per leg;
    95 Hz / 36 Hz)."""
    k_lp = M_SUPPORTED * G / 4 / 0.030
    for reading, d in (("top", 0.151), ("bottom", 0.534)):
        m_top = M_LEG * (d / L) ** 2 + I_LEG / L**2
        # Two-mass estimate: the four leg tops recoil against the 250 kg spring box.
        expected = math.sqrt(k_lp * (1 / m_top + 4 / M_BOX)) / (2 * math.pi)
        params = variant(baseline, f"ip.centre_of_mass_measured_from={reading}")
        top = max(m.frequency_hz for m in modes(assemble(params, 0.03)) if m.dominant_dof == "ip.x")
        # Left out of the estimate: the GAS springs to the (then inertial) table add
        # 4 x 2.6e3 N/m to the box side against the pendula's 4 x 9.5e4 N/m, and the leg
        # flexures' net 10 N/m: each moves the mode by far less than 0.1 %.
        assert top == pytest.approx(expected, rel=1e-3)
    # docs/physics.md "Little pendula", which uses 1156 kg:
    assert k_lp == pytest.approx(9.45e4, rel=2e-3)


def test_roll_pitch_single_stage(baseline):
    """Roll / pitch on the vertical springs at +-0.45 / +-0.55 m: docs/physics.md
    "What the table implies" 0.0255 / 0.0215 Hz."""
    found = {m.dominant_dof: m.frequency_hz for m in modes(assemble(baseline, 0.03))}
    assert found["table.rx"] == pytest.approx(0.0255, abs=5e-5)
    assert found["table.ry"] == pytest.approx(0.0215, abs=5e-5)


def test_coupled_horizontal_mode(baseline):
    """Table against box through the GAS: 0.54 sqrt(906/196) = 1.16 Hz
    (docs/physics.md "What the table implies"), i.e. the
    note's "1.2 Hz". The reduced mass 906*250/1156 = 196 kg ignores the IP and leg masses,
    which are ~1/400 of the stiffness there: 1 % tolerance."""
    found = [m.frequency_hz for m in modes(assemble(baseline, 0.03)) if m.dominant_dof == "spring_box.x"]
    assert found and found[0] == pytest.approx(0.54 * math.sqrt(906 / (906 * 250 / 1156)), rel=1e-2)
