"""Issue 17's effects (shapes no candidate has, and the effects of a set): what each one's
parameters are drawn from, its kind and where it acts.

The draws keep off the candidates added for issue 17 (``sensor_shelf``: one corner of n
poles; ``support_resonance``: one factor per ground DOF; ``sensor_coupling``: a constant
coefficient): ladder and biquad shelves, a 6-DOF frame with structural loss (half of them
with two close modes), couplings that rock on a mount resonance. How each acts is in
``blind_effects.py`` (``apply_plant_effect``, ``sensor_of``, ``response_factor``).
"""

from __future__ import annotations

import blind_model as bp
import numpy as np
from blind_truth import SENSOR_NOMINAL, fmt

LIKE_UNIT_PAIRS = (("x", "y"), ("x", "z"), ("y", "z"), ("rx", "ry"), ("rx", "rz"), ("ry", "rz"))
YAW_PAIRS = (("rz", "x"), ("rz", "y"))    # unlike units: epsilon in m/rad (or rad/m)
PLANT_PAIRS = (("z", "x"), ("x", "z"), ("z", "rx"), ("x", "ry"), ("y", "rx"), ("rz", "x"),
               ("ry", "rz"), ("y", "z"))


# The frame DOF a spring off the frame's centre couples to each seen DOF (translation to
# the rotation about the horizontal axis across it; z to roll; a rotation back).
FRAME_PARTNER = {"x": "ry", "y": "rx", "z": "rx", "rx": "y", "ry": "x", "rz": "x"}


def draw_shelf(rng):
    """A calibration shelf that is no n-pole shelf of one corner: a ladder of 2-4
    first-order sections with spread corners, or a biquad with a complex pole pair.

    Parameters
    ----------
    rng : numpy.random.Generator
        Case generator.

    Returns
    -------
    dict
        ``shelf_form`` (``ladder`` or ``biquad``), ``low_gain`` g (a deficit of 5-30 %), and
        ``section_gains`` + ``corners_hz`` (ladder: the deficit split at random over the
        sections in log, the corners from 0.03-0.3 Hz up by a factor 2-5 each), or
        ``corner_hz`` + ``damping_ratio`` (biquad: 0.3-0.6; the zeros at sqrt(g) f_c,
        kept a factor 1.6 or more from the nominal sensor's 0.2 Hz).
    """
    g = float(1.0 - rng.uniform(0.05, 0.3))
    if rng.uniform() < 0.5:
        m = int(rng.integers(2, 5))
        steps = rng.uniform(np.log10(2.0), np.log10(5.0), size=m - 1)
        corners = 10 ** (rng.uniform(np.log10(0.03), np.log10(0.3))
                         + np.concatenate([[0.0], np.cumsum(steps)]))
        weights = rng.dirichlet(np.full(m, 4.0))   # no section holds nearly all of it
        return {"shelf_form": "ladder", "low_gain": g,
                "section_gains": [float(g ** w) for w in weights],
                "corners_hz": [float(c) for c in corners]}
    low = rng.uniform() < 0.5   # the zeros below 0.125 Hz or above 0.32 Hz
    zero_hz = 10 ** (rng.uniform(np.log10(0.03), np.log10(0.2 / 1.6)) if low
                     else rng.uniform(np.log10(0.2 * 1.6), np.log10(2.0)))
    return {"shelf_form": "biquad", "low_gain": g, "corner_hz": float(zero_hz / np.sqrt(g)),
            "damping_ratio": float(rng.uniform(0.3, 0.6))}


def _draw_rocking(rng, p_rocking):
    """A coupling's form: constant, or rocking on a mount resonance (3-30 Hz, Q 2-10)."""
    if rng.uniform() >= p_rocking:
        return {"form": "constant"}
    return {"form": "rocking", "mount_hz": float(10 ** rng.uniform(np.log10(3.0), np.log10(30.0))),
            "mount_quality_factor": float(rng.uniform(2.0, 10.0))}


def draw_new_effect(name, rng, dof=None, channel=None, pair=None):
    """Parameters of an issue-17 effect, with its ``kind`` and ``where`` it acts.

    Parameters and returns as :func:`_draw_new_effect`, plus ``kind`` (the physics a
    correct answer names: ``sensor_calibration``, ``support_resonance``,
    ``cross_coupling``) and ``where`` (a sentence: which sensor, which DOFs, which body).
    """
    spec = _draw_new_effect(name, rng, dof, channel, pair)
    kind, where = {
        "shelf_calibration": ("sensor_calibration", f"sensor {channel}: a shelf"),
        "odd_sensor": ("sensor_calibration", f"sensor {channel}, one of three"),
        "support_resonance": ("support_resonance", "plant: a frame between the ground sensor "
                              f"and the IP feet, seen in {dof} and every DOF measured"),
        "com_offset": ("cross_coupling", "plant: the table's centre of mass off the yaw axis "
                       "(x <-> rz)"),
        "yaw_lever_arm": ("cross_coupling", f"sensor {channel}: rz -> x (off the yaw axis)"),
        "sensor_coupling": ("cross_coupling",
                            f"sensor {channel}: {pair[0] if pair else ''} -> "
                            f"{pair[1] if pair else ''}"),
        "gas_coupling": ("cross_coupling", f"plant: the {pair[0] if pair else ''} and "
                         f"{pair[1] if pair else ''} filters (both ways)"),
    }[name]
    return {**spec, "kind": kind, "where": where}


def _draw_new_effect(name, rng, dof=None, channel=None, pair=None):
    """Parameters of an issue-17 effect (a shape no candidate has, or one acting in a set).

    Parameters
    ----------
    name : str
        ``shelf_calibration``, ``support_resonance``, ``com_offset``, ``yaw_lever_arm``,
        ``odd_sensor``, ``sensor_coupling`` or ``gas_coupling``.
    rng : numpy.random.Generator
        Case generator.
    dof : str, optional
        The DOF the effect is seen in (support resonance: its frame DOF's frequency is the
        one drawn in 10-40 Hz).
    channel : str, optional
        The sensor channel a readout effect acts on.
    pair : tuple of str, optional
        (from, to) of a coupling.

    Returns
    -------
    dict
        The spec: ``name``, ``acts_on`` (``plant``, ``setting`` or ``sensor``), its
        parameters and, for a sensor, ``channel``.
    """
    if name == "shelf_calibration":
        return {"name": name, "acts_on": "sensor", "channel": channel, **draw_shelf(rng)}
    if name == "odd_sensor":   # one sensor of three: a gain, a shelf or a moved corner
        form = str(rng.choice(["gain", "shelf", "corner"]))
        spec = {"name": name, "acts_on": "sensor", "channel": channel, "form": form}
        if form == "gain":
            spec["gain"] = float(1.0 + rng.choice([-1, 1]) * rng.uniform(0.03, 0.1))
        elif form == "shelf":
            spec.update(draw_shelf(rng))
        else:
            spec.update(nominal_hz=SENSOR_NOMINAL[0], nominal_quality_factor=SENSOR_NOMINAL[1],
                        true_hz=SENSOR_NOMINAL[0] * float(np.exp(rng.choice([-1, 1])
                                                                 * rng.uniform(0.1, 0.4))),
                        true_quality_factor=SENSOR_NOMINAL[1])
        return spec
    if name == "support_resonance":
        main = float(10 ** rng.uniform(1.0, np.log10(40.0)))
        freqs = main * rng.uniform(0.7, 1.5, size=6)
        freqs[bp.DOFS.index(dof)] = main
        mass = float(rng.uniform(300.0, 1500.0))
        spec = {"name": name, "acts_on": "plant", "main_dof": dof, "mass_kg": mass,
                "inertia_kg_m2": float(mass * rng.uniform(0.3, 0.6) ** 2),
                "quality_factor": float(10 ** rng.uniform(np.log10(5.0), np.log10(50.0))),
                "form": "single", "partner_dof": None, "coupling": 0.0}
        if rng.uniform() < 0.5:   # two close modes: a spring acting off the frame's centre
            partner = FRAME_PARTNER[dof]
            freqs[bp.DOFS.index(partner)] = main * rng.uniform(1.03, 1.15)
            spec.update(form="two_modes", partner_dof=partner,
                        coupling=float(rng.choice([-1, 1]) * rng.uniform(0.1, 0.3)))
        return {**spec, "frequency_hz": [float(v) for v in freqs]}
    if name == "com_offset":   # the table's centre of mass off the yaw axis: x couples to rz
        offset = float(rng.choice([-1, 1]) * rng.uniform(0.02, 0.05))
        vec = [0.0, offset, 0.0]
        return {"name": name, "acts_on": "setting", "offset_m": vec,
                "settings": {"optical_table.centre_of_mass_offset_m": fmt(vec)}}
    if name == "yaw_lever_arm":   # half of them on a bracket that rocks in yaw
        return {"name": name, "acts_on": "sensor", "channel": channel, "dof": "x",
                "lever_arm_m": float(rng.choice([-1, 1]) * rng.uniform(0.2, 1.0)),
                **_draw_rocking(rng, 0.5)}
    if name == "sensor_coupling":   # 75 %: an axis that rocks on its mount
        return {"name": name, "acts_on": "sensor", "channel": channel, "from": pair[0],
                "to": pair[1], "epsilon": float(rng.choice([-1, 1]) * rng.uniform(0.005, 0.02)),
                **_draw_rocking(rng, 0.75)}
    if name == "gas_coupling":
        return {"name": name, "acts_on": "plant", "from": pair[0], "to": pair[1],
                "fraction": float(rng.choice([-1, 1]) * rng.uniform(0.005, 0.02))}
    raise ValueError(name)
