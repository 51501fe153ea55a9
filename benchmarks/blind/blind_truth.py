"""The instrument truth of a blind case: knobs drifted from the declared ones, readings,
damping forms, grid and noise, drawn once per case (once per set: every file of a set
measures the same isolator).

Declared values from ``configs/baseline.yaml``; hamsas is given them as ``--set`` text.
"""

from __future__ import annotations

import numpy as np

KNOBS = {
    "ip.frequency_hz": 0.03,                       # passed as --ip-freq
    "ip.damping.quality_factor": 3.0,
    "ip.inertia_kg_m2": 0.061,                      # xx and yy, same factor
    "gas.horizontal.frequency_hz": 0.54,
    "gas.horizontal.notch_frequency_hz": 20.0,
    "gas.horizontal.damping.quality_factor": 10.0,
    "gas.vertical.frequency_hz": 0.03,
    "gas.vertical.notch_frequency_hz": 20.0,
    "gas.vertical.damping.quality_factor": 3.0,
    "little_pendulum.length_m": 0.030,
}
DECLARED_DAMPING = {"ip": "hysteretic", "gas.horizontal": "viscous", "gas.vertical": "viscous",
                    "little_pendulum": "viscous"}
TABLE_MASS_KG = 906.0
TABLE_INERTIA_KG_M2 = {"rx": 254.3, "ry": 531.6, "rz": 306.0}
BOX_MASS_KG = 250.0
BOX_INERTIA_ZZ_KG_M2 = 200.0
COUNTERWEIGHT_KG = 0.1
SENSOR_NOMINAL = (0.2, 0.707)        # docs/fitting.md: the nominal table-sensor response

HORIZONTAL = ("x", "y", "rz")
VERTICAL = ("z", "rx", "ry")
DOF_WEIGHTS = {"x": 0.36, "z": 0.36, "y": 0.10, "rx": 0.09, "rz": 0.09, "ry": 0.0}


def fmt(value):
    """Format a value for ``--set``.

    Parameters
    ----------
    value : object
        float, str or list of float.

    Returns
    -------
    str
        Text hamsas parses.
    """
    if isinstance(value, list | tuple):
        return "[" + ", ".join(repr(float(v)) for v in value) + "]"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def draw_base(rng, dof):
    """Knobs, readings, damping forms, grid and noise of a case.

    Parameters
    ----------
    rng : numpy.random.Generator
        Case generator.
    dof : str or tuple of str
        Measured DOF, or every DOF a set measures (and drives): the groups any of them
        sees keep their declared damping form.

    Returns
    -------
    dict
        The case's common truth.
    """
    knobs = {k: float(v * rng.uniform(0.5, 1.5)) for k, v in KNOBS.items()}
    readings = {
        "ip.centre_of_mass_measured_from": "bottom" if rng.uniform() < 0.3 else "top",
        "ip.spacing_x_m": 1.1 if rng.uniform() < 0.3 else 0.1,
    }
    dofs = (dof,) if isinstance(dof, str) else tuple(dof)
    seen = set()
    for d in dofs:
        seen |= {"ip", "gas.horizontal", "little_pendulum"} if d in HORIZONTAL \
            else {"gas.vertical"}
    forms = {}
    for group, declared in DECLARED_DAMPING.items():
        # A group the DOF sees keeps its declared form: flipping it is the
        # hysteretic_damping candidate (or outside:ip_viscous), not a control. The little
        # pendulum's Q is infinite, so its form is free too.
        free = group not in seen or group == "little_pendulum"
        forms[group] = str(rng.choice(["viscous", "hysteretic"])) if free else declared
    return {"knobs": knobs, "readings": readings, "damping_forms": forms, **draw_sweep(rng)}


def draw_sweep(rng):
    """Grid and noise of one swept measurement.

    Parameters
    ----------
    rng : numpy.random.Generator
        Case generator.

    Returns
    -------
    dict
        ``grid`` (``fmin_hz``, ``fmax_hz``, ``points``: 600 log-spaced, 0.01-100 Hz or
        30 % of the time 0.005-0.02 Hz up to 50-200 Hz) and ``noise``
        (``band_coherence`` 0.96-0.99, ``floor_db`` -110 to -90 dB re the ground,
        ``averages`` 10).
    """
    if rng.uniform() < 0.3:
        grid = {"fmin_hz": float(10 ** rng.uniform(np.log10(0.005), np.log10(0.02))),
                "fmax_hz": float(10 ** rng.uniform(np.log10(50.0), np.log10(200.0))),
                "points": 600}
    else:
        grid = {"fmin_hz": 0.01, "fmax_hz": 100.0, "points": 600}
    noise = {"band_coherence": float(rng.uniform(0.96, 0.99)),
             "floor_db": float(rng.uniform(-110.0, -90.0)), "averages": 10}
    return {"grid": grid, "noise": noise}


def settings_of(base):
    """``--set`` overrides and the IP frequency of a case's declared-family plant.

    Parameters
    ----------
    base : dict
        From :func:`draw_base`.

    Returns
    -------
    settings : dict
        KEY -> formatted value.
    ip_frequency_hz : float
        For ``--ip-freq``.
    """
    s = {}
    for key, value in base["knobs"].items():
        if key == "ip.frequency_hz":
            continue
        if key == "ip.inertia_kg_m2":
            s["ip.inertia_kg_m2.xx"] = fmt(value)
            s["ip.inertia_kg_m2.yy"] = fmt(value)
        else:
            s[key] = fmt(value)
    for key, value in base["readings"].items():
        s[key] = fmt(value)
    for group, form in base["damping_forms"].items():
        s[f"{group}.damping.type"] = form
    return s, base["knobs"]["ip.frequency_hz"]


def damping_group(dof, rng, allow_ip):
    """The element group whose loss a damping effect changes, for a DOF.

    Parameters
    ----------
    dof : str
        Measured DOF.
    rng : numpy.random.Generator
        Case generator.
    allow_ip : bool
        Whether the IP may be chosen (horizontal DOFs).

    Returns
    -------
    str
        ``gas.vertical``, ``gas.horizontal`` or ``ip``.
    """
    if dof in VERTICAL:
        return "gas.vertical"
    if allow_ip and rng.uniform() < 0.4:
        return "ip"
    return "gas.horizontal"
