"""Quantities the model derives from the parameter table (printed by ``hamsas derived``).

The note gives the GAS wands as (counterweight mass, pivot-to-counterweight distance,
notch frequency); together with the resonance these fix the other wand arm, which is
derived here (docs/physics.md, "GAS stage with a wand").
"""

from __future__ import annotations

from hamsas_cli.config.parameters import Parameters
from hamsas_cli.model.elements import (
    N_FILTERS,
    ip_design,
    little_pendulum_frequency_hz,
    little_pendulum_stiffness_n_m,
    supported_mass_kg,
    wand_design,
)
from hamsas_cli.units import amplitude_db

Row = tuple[str, float, str, str]


def derived_quantities(p: Parameters, ip_frequency_hz: float) -> list[Row]:
    """(name, value, unit, note) rows of derived quantities for one IP tuning."""
    rows: list[Row] = []
    payload = p.optical_table.mass_kg / N_FILTERS
    for label, direction in (("vertical", p.gas.vertical), ("horizontal", p.gas.horizontal)):
        w = wand_design(direction, payload)
        rows += [
            (f"gas.{label}.wand_arm_ratio", w.arm_ratio, "1", "r = b/a"),
            (f"gas.{label}.wand_counterweight_arm_m", w.counterweight_arm_m, "m", "b (table)"),
            (f"gas.{label}.wand_payload_arm_m", w.payload_arm_m, "m",
             "a = b/r, derived from m_c, b, f0, fn"),
            (f"gas.{label}.stiffness_per_filter", w.stiffness_n_m, "N/m",
             "k = (2 pi f0)^2 (M/4 + m_c r^2)"),
            (f"gas.{label}.saturation_db", float(amplitude_db(w.saturation)), "dB",
             "one stage, lossless: (f0/fn)^2"),
        ]
    ip = ip_design(p, ip_frequency_hz)
    rows += [
        ("ip.net_stiffness_per_leg", ip.net_stiffness_n_m, "N/m",
         "k_ip = (2 pi f_ip)^2 A / 4 at the leg top"),
        ("ip.gravity_antispring_per_leg", ip.gravity_antispring_n_m, "N/m",
         "(W L + m g d) / L^2"),
        ("ip.flexure_angular_stiffness", ip.flexure_angular_stiffness_n_m_rad, "N m/rad",
         "k_theta = L^2 (k_ip + gravity)"),
        ("ip.load_per_leg", ip.load_per_leg_n, "N", "W"),
        ("ip.rigid_payload_mass_A", ip.rigid_payload_mass_kg, "kg", "docs/physics.md A"),
        ("ip.percussion_mass_B", ip.percussion_mass_kg, "kg", "docs/physics.md B (4 legs)"),
        ("ip.saturation_db",
         float(amplitude_db(ip.percussion_mass_kg / ip.rigid_payload_mass_kg)), "dB",
         "-B/A, whole payload rigid on the legs"),
        ("ip.saturation_spring_box_only_db",
         float(amplitude_db(ip.percussion_mass_kg
                            / (ip.rigid_payload_mass_kg - p.optical_table.mass_kg))),
         "dB", "-B/A with the table decoupled (above the 1.2 Hz mode)"),
        ("ip.flexure_loss_angle_for_Q", ip.net_stiffness_n_m
         / (p.ip.damping.quality_factor * ip.flexure_stiffness_n_m), "rad",
         "phi_flex giving the IP mode Q (hysteretic reading)"),
        ("little_pendulum.stiffness_each", little_pendulum_stiffness_n_m(p), "N/m", "W / l"),
        ("little_pendulum.frequency_hz", little_pendulum_frequency_hz(p), "Hz",
         "leg-top effective mass on W/l, box held"),
        ("supported_mass", supported_mass_kg(p), "kg", "table + box + wand counterweights"),
    ]
    return rows
