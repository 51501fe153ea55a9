"""The seed readings (hamsas_cli.studies.readings) against independent expectations.

The expected numbers come from docs/physics.md (hand derivations from the
T060037 table) or from closed forms written out here, never from the code's own
output. Each tolerance says why it is what it is.
"""

from __future__ import annotations

import ast
import math
from pathlib import Path

import numpy as np
import pytest

from hamsas_cli import load_config
from hamsas_cli.errors import ConfigError
from hamsas_cli.studies.readings import (
    Reading,
    format_markdown,
    format_value,
    seed_readings,
    with_values,
)

REPO = Path(__file__).resolve().parents[1]
SEED_NOTES = REPO / "docs" / "seed-notes.md"
START, END = "<!-- readings:start -->", "<!-- readings:end -->"

# The note's table (sec. 2.3), written here again so the tests do not read the config.
F0_VERTICAL_HZ = 0.03
FN_VERTICAL_HZ = 20.0
Q_VERTICAL = 3.0  # text, sec. 3


@pytest.fixture(scope="module")
def readings() -> list[Reading]:
    return seed_readings(load_config())


def find(readings: list[Reading], topic: str, quantity: str, exact: bool = False) -> Reading:
    """The one reading of ``topic`` whose quantity starts with (or is) ``quantity``."""
    found = [r for r in readings if r.topic == topic
             and (r.quantity == quantity if exact else r.quantity.startswith(quantity))]
    assert len(found) == 1, (topic, quantity, [r.quantity for r in readings if r.topic == topic])
    return found[0]


def value(readings: list[Reading], topic: str, quantity: str, label: str) -> float:
    """The value under the reading whose label starts with ``label``."""
    r = find(readings, topic, quantity)
    keys = [k for k in r.values if k.startswith(label)]
    assert len(keys) == 1, (label, list(r.values))
    return r.values[keys[0]]


def single_stage_db(frequency_hz: float, kind: str, q: float = Q_VERTICAL) -> float:
    """docs/physics.md "GAS stage with a wand": T = (k - w^2 mu)/(k - w^2 M_eff), with
    mu/M_eff = (f0/fn)^2 and k -> k + i w c (viscous, c = k/(Q w0)) or k (1 + i/Q)."""
    x = frequency_hz / F0_VERTICAL_HZ
    rho = (F0_VERTICAL_HZ / FN_VERTICAL_HZ) ** 2
    loss = 1j * (x / q if kind == "viscous" else 1 / q)
    return 20 * math.log10(abs((1 + loss - x**2 * rho) / (1 + loss - x**2)))


# --------------------------------------------------------------------------- (a)
@pytest.mark.parametrize("label, f_ip", [("table", 0.05), ("text 0", 0.03), ("text var", 0.02)])
def test_ip_mode_keeps_its_tuning(readings, label, f_ip):
    # The IP is tuned with the payload rigid on the legs; the GAS and little-pendulum
    # compliances in series can only lower it, by (f_ip/1.16 Hz)^2-ish: < 0.5 %.
    got = value(readings, "IP frequency", "IP x mode", label)
    assert got <= f_ip
    assert got == pytest.approx(f_ip, rel=5e-3)


def test_coupled_horizontal_mode_is_the_notes_1p2_hz(readings):
    # docs/physics.md "What the table implies": 0.54 Hz * sqrt(906 / 196) = 1.16 Hz;
    # 2 % allows the IP and little pendula in series and the wand counterweights
    # docs/physics.md leaves out.
    expected = 0.54 * math.sqrt(906 / (906 * 250 / 1156))
    for f in find(readings, "IP frequency", "coupled horizontal").values.values():
        assert f == pytest.approx(expected, rel=0.02)


def test_softer_ip_lowers_the_1_hz_response(readings):
    # The note's remedy (sec. 6): 20 mHz lowers the 1.2 Hz region.
    t = find(readings, "IP frequency", "|T_x| at 1 Hz").values
    table, text, variant = t.values()
    assert table > text > variant


# --------------------------------------------------------------------------- (b), (f)
def test_lossless_vertical_plateau_is_f0_over_fn_squared(readings):
    # The plateau of one wand is exactly (f0/fn)^2; the reading evaluates the lossless
    # model at 1 MHz, 4e-10 away from it in ratio (3e-11 relative in dB).
    got = value(readings, "vertical saturation", "saturation level", "table")
    assert got == pytest.approx(20 * math.log10((F0_VERTICAL_HZ / FN_VERTICAL_HZ) ** 2),
                                rel=1e-9)
    assert value(readings, "vertical saturation", "saturation level", "text") == -60.0


@pytest.mark.parametrize("frequency_hz", [10.0, 20.0, 100.0])
@pytest.mark.parametrize("kind", ["viscous", "hysteretic"])
def test_vertical_transmissibility_matches_the_single_stage(readings, kind, frequency_hz):
    # z is one GAS stage (the box follows the ground vertically): the closed form holds
    # to rounding; 1e-6 dB is far above double precision and far below any physics.
    quantity = {10.0: "|T_z| at 10 Hz", 20.0: "|T_z| at 20 Hz", 100.0: "|T_z| at 100 Hz"}
    got = value(readings, "vertical saturation", quantity[frequency_hz], kind)
    assert got == pytest.approx(single_stage_db(frequency_hz, kind), abs=1e-6)


def test_viscous_q3_reaches_minus_60_db_near_10_hz(readings):
    # Above f0 Q, viscous |T| ~ f0 / (Q f): 1e-3 at f = 0.03 / (3e-3) = 10 Hz.
    # Hysteretic |T| ~ sqrt(1 + 1/Q^2) (f0/f)^2: 1e-3 at 0.03 sqrt(1000 sqrt(10/9)).
    # 1 %: the asymptotes' neglected terms are < 0.1 %, the grid step is 0.23 %.
    viscous = value(readings, "vertical saturation", "frequency where", "viscous")
    hysteretic = value(readings, "vertical saturation", "frequency where", "hysteretic")
    assert viscous == pytest.approx(F0_VERTICAL_HZ / (Q_VERTICAL * 1e-3), rel=0.01)
    expected = F0_VERTICAL_HZ * math.sqrt(1e3 * math.sqrt(1 + 1 / Q_VERTICAL**2))
    assert hysteretic == pytest.approx(expected, rel=0.01)


def test_only_hysteretic_damping_shows_the_notch(readings):
    # Hysteretic: |1 - x + i phi| / x (x = (f/fn)^2) is least at x = 1 + phi^2, where it
    # is phi / sqrt(1 + phi^2) of the plateau (-10 dB for Q = 3). Tolerances: the grid
    # (1e-3 decade, 0.23 % in f; the minimum is flat, so ~1e-3 dB in level).
    phi = 1 / Q_VERTICAL
    plateau_db = 20 * math.log10((F0_VERTICAL_HZ / FN_VERTICAL_HZ) ** 2)
    f_min = value(readings, "vertical saturation", "frequency of the deepest", "hysteretic")
    level = value(readings, "vertical saturation", "deepest", "hysteretic")
    assert f_min == pytest.approx(FN_VERTICAL_HZ * math.sqrt(1 + phi**2), rel=0.003)
    assert level == pytest.approx(plateau_db + 20 * math.log10(phi / math.sqrt(1 + phi**2)),
                                  abs=0.01)
    # Viscous: monotonic down to the band's top end (the notch is hidden until
    # fn^2/(f0 Q) = 4.4 kHz), and still above the plateau there.
    assert value(readings, "vertical saturation", "frequency of the deepest", "viscous") \
        == pytest.approx(1e4)
    assert value(readings, "vertical saturation", "deepest", "viscous") > plateau_db


def test_slopes_between_1_and_10_hz(readings):
    # Asymptotes -20 dB/decade (viscous) and -40 (hysteretic); 3 dB/decade because
    # they are reached only far above f0 Q (1 Hz is 11 f0 Q) and, for hysteretic, the
    # wand zero at 20 Hz already pulls 10 Hz down by 20 log10(0.82/1.05) = -2.2 dB.
    slope = find(readings, "vertical damping type", "slope").values
    assert slope["viscous Q = 3"] == pytest.approx(-20, abs=3)
    assert slope["hysteretic Q = 3"] == pytest.approx(-40, abs=3)


# --------------------------------------------------------------------------- (c)
def test_ip_yaw_modes(readings):
    # docs/physics.md "What the table implies": IP yaw mode 0.025 Hz (legs 0.1 m apart
    # in x) vs 0.035 Hz (1.1 m);
    # 5 % because the doc rounds to two digits.
    assert value(readings, "IP leg x-spacing", "IP yaw mode", "table") \
        == pytest.approx(0.025, rel=0.05)
    assert value(readings, "IP leg x-spacing", "IP yaw mode", "typo") \
        == pytest.approx(0.035, rel=0.05)
    trz = find(readings, "IP leg x-spacing", "|T_rz|").values
    assert trz["typo for 1.1 m"] > trz["table 0.1 m"]  # stiffer yaw transmits more at 1 Hz


# --------------------------------------------------------------------------- (d)
def test_little_pendulum_mode_depends_on_the_centre_of_mass_reference(readings):
    # docs/physics.md "What the table implies": ~36 Hz from the bottom, ~95 Hz (94.6)
    # from the top; 3 % because it
    # rounds and uses a 1156 kg load (the model adds the 1.2 kg of wand counterweights).
    assert value(readings, "IP leg centre of mass", "little-pendulum", "from bottom") \
        == pytest.approx(36, rel=0.03)
    assert value(readings, "IP leg centre of mass", "little-pendulum", "from top") \
        == pytest.approx(95, rel=0.03)
    assert value(readings, "IP leg centre of mass", "little-pendulum", "text") == 103.0


def test_ip_saturation_is_the_same_either_way(readings):
    # docs/physics.md "What the table implies": -58.1 dB (B/A = 1.24e-3) for d = 0.534 m
    # either way; 0.1 dB covers
    # the rounding and the 0.5 % in A between the readings (B is symmetric in d <-> L-d).
    saturation = find(readings, "IP leg centre of mass", "IP saturation").values
    for level in saturation.values():
        assert level == pytest.approx(-58.1, abs=0.1)


# --------------------------------------------------------------------------- (e)
def test_ip_alone_saturates_at_minus_58_db(readings):
    # docs/physics.md "What the table implies": the IP alone gives -58.1 dB; 0.3 dB
    # because at 10 Hz the numerator's
    # k_ip is still 0.7 % of w^2 B, and the doc rounds.
    got = value(readings, "horizontal saturation", "|T_x| at 10 Hz, IP alone", "IP alone")
    assert got == pytest.approx(-58.1, abs=0.3)


def test_percussion_mass_needed_for_minus_65_db(readings):
    # docs/physics.md "Inverted-pendulum leg": B = m delta (1 - delta) - I/L^2 = 0.36 kg
    # per leg from the table, and
    # -65 dB needs A 10^(-65/20) / 4 with A ~ 1156 kg + legs: 0.1625 kg. Tolerances:
    # 0.5 %, the model's A carries 1.2 kg of wand counterweights and the legs' 1.1 kg.
    delta = 0.151 / 0.685
    b_table = 2.858 * delta * (1 - delta) - 0.061 / 0.685**2
    got = find(readings, "horizontal saturation", "percussion mass").values
    assert got["table (m, d, I, L)"] == pytest.approx(b_table, rel=1e-9)  # same formula
    assert got["table (m, d, I, L)"] == pytest.approx(0.36, rel=0.01)  # docs/physics.md rounds
    assert got["needed for -65 dB IP saturation"] == pytest.approx(
        1156 * 10 ** (-65 / 20) / 4, rel=0.005)


def test_two_stage_chain_keeps_falling_undamped():
    # docs/physics.md "What the table implies": undamped, the chain gives ~ -63 dB at 2 Hz
    # and ~ -97 dB (-97.8) at 10 Hz;
    # 1 dB because the doc rounds and leaves the little pendula and counterweights out.
    lossless = load_config(overrides=["gas.horizontal.damping.quality_factor=.inf",
                                      "ip.damping.quality_factor=.inf"])
    rows = seed_readings(lossless)
    assert value(rows, "horizontal saturation", "|T_x| at 2 Hz", "two-stage") \
        == pytest.approx(-63, abs=1)
    ten = find(rows, "horizontal saturation", "|T_x| at 10 Hz", exact=True)
    assert ten.values["two-stage model (f_ip = 0.03 Hz)"] == pytest.approx(-97, abs=1)
    # A lossless little pendulum reads as an infinite Q, and the table prints it.
    lp_q = find(rows, "IP damping type", "little-pendulum mode Q").values
    assert math.isinf(lp_q["hysteretic lossless"])
    assert "hysteretic lossless: inf" in format_markdown(rows)


# --------------------------------------------------------------------------- (g)
def test_ip_damping_type(readings):
    # Viscous IP damping (dashpot c = k_ip / (Q w_ip) to the ground) damps the little
    # pendulum: 1/Q_LP = w_LP c / k_LP, i.e. Q_LP = 4 Q w_LP m_top / (w_ip A), with the
    # leg-top mass m_top = m delta^2 + I/L^2 (top reading), ~95 Hz
    # (docs/physics.md "What the table implies": 94.4-94.6 Hz), 1156 kg.
    # 5 %: the rounded 95 Hz and the spring box's motion, neglected here.
    delta = 0.151 / 0.685
    m_top = 2.858 * delta**2 + 0.061 / 0.685**2
    a = 1156 + 4 * m_top
    expected_q = 4 * 3.0 * 95 * m_top / (0.03 * a)
    q = find(readings, "IP damping type", "little-pendulum mode Q").values
    assert q["viscous Q = 3"] == pytest.approx(expected_q, rel=0.05)
    assert q["hysteretic Q = 3"] > 100 * expected_q  # the loss sits on the tiny k_ip
    t2 = find(readings, "IP damping type", "|T_x| at 2 Hz").values
    assert t2["viscous Q = 3"] > t2["hysteretic Q = 3"] + 5  # the 1/f leak through the IP


# --------------------------------------------------------------------------- (h)
def test_wand_geometry(readings):
    # docs/physics.md "What the table implies": r = 0.879, a = 0.275 m (horizontal);
    # r = 0.0051, a = 46.9 m
    # (vertical); 0.5 % for the doc's three-digit rounding.
    r = find(readings, "wand geometry", "arm ratio").values
    a = find(readings, "wand geometry", "payload arm").values
    assert r["horizontal"] == pytest.approx(0.879, rel=0.005)
    assert r["vertical"] == pytest.approx(0.0051, rel=0.01)  # two digits in docs/physics.md
    assert a["horizontal"] == pytest.approx(0.275, rel=0.005)
    assert a["vertical"] == pytest.approx(46.9, rel=0.005)
    assert "not physical" in find(readings, "wand geometry", "payload arm").note


# --------------------------------------------------------------------------- structure
def test_every_topic_is_there_and_chosen_names_a_reading(readings):
    topics = {r.topic for r in readings}
    assert topics == {
        "IP frequency", "vertical saturation", "IP leg x-spacing", "IP leg centre of mass",
        "horizontal saturation", "vertical damping type", "IP damping type", "wand geometry",
    }
    for r in readings:
        assert r.values and all(isinstance(v, float) for v in r.values.values()), r
        assert r.note, r
        if r.topic == "IP frequency":
            assert all(part in r.values for part in r.chosen.split(" and ")), r
        elif r.topic != "wand geometry":
            assert r.chosen in r.values, r


def test_chosen_follows_the_configuration():
    rows = seed_readings(load_config(overrides=["ip.spacing_x_m=1.1",
                                                "ip.centre_of_mass_measured_from=bottom"]))
    assert find(rows, "IP leg x-spacing", "IP yaw mode").chosen == "typo for 1.1 m"
    assert find(rows, "IP leg centre of mass", "little-pendulum").chosen.startswith(
        "from bottom")


def test_with_values_validates():
    with pytest.raises(ConfigError, match=r"ip\.spacing_x_m"):
        with_values(load_config(), {"ip.spacing_x_m": -1.0})


def test_reading_is_frozen(readings):
    with pytest.raises(AttributeError):
        readings[0].chosen = "something else"  # type: ignore[misc]


def test_markdown_table_shape(readings):
    lines = format_markdown(readings).splitlines()
    assert len(lines) == 2 + len(readings)
    for line in lines:
        # five cells once escaped pipes (|T_x|) are set aside
        assert line.replace("\\|", "").count("|") == 6, line
    assert format_value(-112.95634963777275) == "-113"
    assert format_value(math.inf) == "inf"


def test_readings_module_is_pure():
    source = (REPO / "hamsas_cli" / "studies" / "readings.py").read_text(encoding="utf-8")
    imported = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            imported |= {alias.name.split(".")[0] for alias in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            imported.add(node.module.split(".")[0])
    assert not imported & {"yaml", "h5py", "matplotlib", "typer"}


def test_seed_notes_table_is_current(readings):
    # docs/seed-notes.md embeds the table; regenerate it with `hamsas seed-notes --format md`.
    text = SEED_NOTES.read_text(encoding="utf-8")
    assert text.count(START) == 1 and text.count(END) == 1
    block = text.split(START, 1)[1].split(END, 1)[0].strip("\n")
    assert block == format_markdown(readings), (
        "docs/seed-notes.md is stale: paste the output of `hamsas seed-notes --format md` between "
        f"{START} and {END}"
    )


def test_values_are_finite_numbers(readings):
    for r in readings:
        for v in r.values.values():
            assert np.isfinite(v) or (r.unit == "1" and v == math.inf), r
