"""The effects of the blind benchmark: what each classic one's parameters are drawn from, and
where every effect acts (the plant's matrices, a hamsas setting, or one sensor channel's reading;
issue 17's draws are in ``blind_shapes.py``).

Plant effects change the matrices (``blind_model.py``); sensor effects multiply one
channel's reading or change which table motions it reads (``blind_measure.py``). A spec
with a ``channel`` acts on that sensor only; without one, on every file of the case.
"""

from __future__ import annotations

import blind_measure as bm
import blind_model as bp
import numpy as np
from blind_truth import (
    BOX_INERTIA_ZZ_KG_M2,
    BOX_MASS_KG,
    COUNTERWEIGHT_KG,
    HORIZONTAL,
    SENSOR_NOMINAL,
    TABLE_INERTIA_KG_M2,
    TABLE_MASS_KG,
    VERTICAL,
    damping_group,
    fmt,
)


def draw_settings_effect(name, rng, dof):
    """Parameters of an effect that is a hamsas config change (or a mix of two runs).

    Parameters
    ----------
    name : str
        ``hysteretic_damping``, ``cross_coupling``, ``ip_viscous`` or ``mixed_damping``.
    rng : numpy.random.Generator
        Case generator.
    dof : str
        Measured DOF.

    Returns
    -------
    dict
        ``settings`` to add to the truth run, plus descriptive parameters; for
        ``mixed_damping`` the group and the viscous fraction.
    """
    if name == "hysteretic_damping":
        group = damping_group(dof, rng, allow_ip=False)
        return {"name": name, "group": group, "settings": {f"{group}.damping.type": "hysteretic"}}
    if name == "ip_viscous":
        return {"name": name, "group": "ip", "settings": {"ip.damping.type": "viscous"}}
    if name == "mixed_damping":
        group = damping_group(dof, rng, allow_ip=True)
        return {"name": name, "group": group, "viscous_fraction": float(rng.uniform(0.3, 0.7)),
                "settings": {}}
    # cross_coupling: an asymmetry of the filters' stiffness or of the table's centre of mass
    partner = {"z": ["rx", "ry"], "rx": ["z", "ry"], "ry": ["z", "rx"], "x": ["rz"],
               "y": ["rz"], "rz": ["x", "y"]}[dof]
    other = str(rng.choice(partner))
    pair = {dof, other}
    if rng.uniform() < 0.6:
        eps = float(rng.uniform(0.2, 0.35))
        if pair <= set(VERTICAL):
            patterns = {frozenset({"z", "rx"}): [1, 1, -1, -1],
                        frozenset({"z", "ry"}): [1, -1, -1, 1],
                        frozenset({"rx", "ry"}): [1, -1, 1, -1]}
            pattern = patterns[frozenset(pair)]
            key = "gas.stiffness_scale.vertical"
        else:
            pattern = [1, 1, -1, -1] if "x" in pair else [1, -1, -1, 1]
            key = "gas.stiffness_scale.horizontal"
        scale = [1.0 + eps * p for p in pattern]
        return {"name": name, "form": "stiffness_asymmetry", "coupled_dof": other,
                "epsilon": eps, "settings": {key: fmt(scale)}}
    offset = float(rng.choice([-1, 1]) * rng.uniform(0.05, 0.15))
    along_y = bool(pair & {"rx"}) or pair == {"x", "rz"}
    vec = [0.0, offset, 0.0] if along_y else [offset, 0.0, 0.0]
    return {"name": name, "form": "table_com_offset", "coupled_dof": other,
            "offset_m": vec, "settings": {"optical_table.centre_of_mass_offset_m": fmt(vec)}}


def draw_plant_effect(name, rng, dof):
    """Parameters of an effect built here on the matrices, or on the response.

    Parameters
    ----------
    name : str
        Effect name.
    rng : numpy.random.Generator
        Case generator.
    dof : str
        Measured DOF.

    Returns
    -------
    dict
        Parameters (applied by :func:`apply_plant_effect` / :func:`response_factor`).
    """
    if name == "internal_resonance":
        if rng.uniform() < 0.3:
            return {"name": name, "form": "mount_resonance",
                    "frequency_hz": float(10 ** rng.uniform(1.0, np.log10(60.0))),
                    "quality_factor": float(rng.uniform(10.0, 60.0)),
                    "amplitude": float(rng.uniform(0.02, 0.1))}
        body = "spring_box" if dof in HORIZONTAL and rng.uniform() < 0.3 else "table"
        return {"name": name, "form": "modal_mass", "coordinate": f"{body}.{dof}",
                "frequency_hz": float(10 ** rng.uniform(np.log10(8.0), np.log10(60.0))),
                "quality_factor": float(rng.uniform(10.0, 60.0)),
                "mass_fraction": float(rng.uniform(0.02, 0.1))}
    if name == "little_pendulum_vertical":
        return {"name": name, "frequency_hz": float(10 ** rng.uniform(1.0, np.log10(50.0))),
                "quality_factor": float(10 ** rng.uniform(np.log10(20.0), np.log10(200.0)))}
    if name == "tilt_coupling":
        height = 10 ** rng.uniform(np.log10(2e-4), np.log10(3e-3))
        return {"name": name, "height_m": float(rng.choice([-1, 1]) * height)}
    if name == "sensor_calibration":
        f0 = SENSOR_NOMINAL[0] * float(np.exp(rng.choice([-1, 1]) * rng.uniform(0.1, 0.4)))
        return {"name": name, "nominal_hz": SENSOR_NOMINAL[0],
                "nominal_quality_factor": SENSOR_NOMINAL[1], "true_hz": f0,
                "true_quality_factor": float(rng.uniform(0.5, 1.2))}
    if name == "delay":
        return {"name": name, "delay_s": float(rng.uniform(1e-3, 5e-3))}
    if name == "antialias":
        return {"name": name, "order": int(rng.choice([2, 4])),
                "corner_hz": float(10 ** rng.uniform(np.log10(30.0), np.log10(200.0)))}
    if name == "highpass3":
        corner = float(rng.uniform(0.01, 0.05))
        return {"name": name, "order": 3, "corner_hz": corner,
                "compensation_order": 2,
                "compensation_corner_hz": corner * float(rng.uniform(0.8, 1.2))}
    if name == "calibration_gain":
        return {"name": name, "gain": float(rng.choice([-1, 1]) * rng.uniform(0.03, 0.1) + 1.0)}
    if name == "mains":
        return {"name": name, "line_hz": 60.0}
    if name == "outliers":
        return {"name": name, "count": int(rng.integers(3, 9))}
    if name == "low_coherence_band":
        centre = float(10 ** rng.uniform(np.log10(0.05), 1.0))
        width = float(rng.uniform(1 / 3, 1 / 2))
        return {"name": name, "band_hz": [centre * 10 ** (-width / 2), centre * 10 ** (width / 2)],
                "coherence_factor": float(rng.uniform(0.3, 0.6))}
    raise ValueError(name)


MIN_EFFECT_CHI2 = 100.0      # an effect must move chi^2 by this much over the noise
MAX_EFFECT_DB = 30.0         # ... and not more than this anywhere the coherence is > 0.5
SETTINGS_EFFECTS = ("hysteretic_damping", "cross_coupling", "ip_viscous", "mixed_damping",
                    "com_offset")
ARTEFACTS = ("mains", "outliers", "low_coherence_band")
def coupling_of(spec, frequency_hz):
    """A coupling spec's coefficient over the grid: constant, or rocking on its mount.

    Parameters
    ----------
    spec : dict
        A ``yaw_lever_arm`` (``lever_arm_m``) or ``sensor_coupling`` (``epsilon``) spec.
    frequency_hz : numpy.ndarray
        Grid [Hz].

    Returns
    -------
    numpy.ndarray
        (nfreq,) complex coefficient (``blind_measure.rocking_coupling`` when rocking).
    """
    c0 = spec["lever_arm_m"] if spec["name"] == "yaw_lever_arm" else spec["epsilon"]
    if spec.get("form") == "rocking":
        return bm.rocking_coupling(frequency_hz, c0, spec["mount_hz"],
                                   spec["mount_quality_factor"])
    return np.full(np.shape(frequency_hz), c0, dtype=complex)


def acts_on(spec, channel):
    """Whether a spec changes what ``channel`` reads (readout effects only).

    Parameters
    ----------
    spec : dict
        Effect spec.
    channel : str
        Sensor channel of a file.

    Returns
    -------
    bool
        True for a readout effect of that channel, or of every channel (no ``channel``).
    """
    return spec.get("channel") in (None, channel)


def sensor_of(specs, frequency_hz, dof, channel):
    """What a channel reads per table motion, with the specs' lever arms and couplings.

    Parameters
    ----------
    specs : list of dict
        The case's effects.
    frequency_hz : numpy.ndarray
        Grid [Hz].
    dof : str
        The DOF the sensor is meant to read.
    channel : str
        Its channel.

    Returns
    -------
    numpy.ndarray
        (nfreq, 6) weights (``blind_measure.sensor_row``).
    """
    lever, coupling = 0.0, {}
    for s in specs:
        if s["name"] == "yaw_lever_arm" and acts_on(s, channel):
            lever = lever + coupling_of(s, frequency_hz)
        if s["name"] == "sensor_coupling" and acts_on(s, channel):
            coupling[s["from"]] = coupling.get(s["from"], 0.0) + coupling_of(s, frequency_hz)
    return bm.sensor_row(frequency_hz, dof, lever, coupling)


def apply_plant_effect(plant, spec, base):
    """Apply a matrix effect to a plant.

    Parameters
    ----------
    plant : blind_model.Plant
        Plant.
    spec : dict
        Effect parameters.
    base : dict
        The case (for the leg spacing reading).

    Returns
    -------
    blind_model.Plant
        New plant (unchanged for response-only effects).
    """
    name = spec["name"]
    if name == "internal_resonance" and spec["form"] == "modal_mass":
        body, axis = spec["coordinate"].split(".")
        if body == "table":
            mass = TABLE_MASS_KG if axis in ("x", "y", "z") else TABLE_INERTIA_KG_M2[axis]
        else:
            mass = BOX_MASS_KG if axis in ("x", "y") else BOX_INERTIA_ZZ_KG_M2
        return bp.add_internal_mode(plant, spec["coordinate"], spec["mass_fraction"],
                                    spec["frequency_hz"], spec["quality_factor"], mass)
    if name == "little_pendulum_vertical":
        spacing = (base["readings"]["ip.spacing_x_m"], 1.105)
        plate = (BOX_MASS_KG * 1.0 ** 2 / 12, BOX_MASS_KG * 1.2 ** 2 / 12)   # 1.2 x 1.0 m
        return bp.add_box_vertical(plant, spec["frequency_hz"], spec["quality_factor"],
                                   BOX_MASS_KG, plate, COUNTERWEIGHT_KG, spacing)
    if name == "tilt_coupling":
        return bp.lower_gas_horizontal(plant, spec["height_m"], TABLE_MASS_KG)
    if name == "gas_coupling":
        return bp.add_gas_coupling(plant, spec["from"], spec["to"], spec["fraction"])
    if name == "support_resonance":
        framed = bp.add_support_frame(plant, spec["mass_kg"], spec["inertia_kg_m2"],
                                      spec["frequency_hz"], spec["quality_factor"])
        if spec.get("form") == "two_modes":
            framed = bp.couple_frame(framed, spec["main_dof"], spec["partner_dof"],
                                     spec["coupling"])
        return framed
    return plant


def apply_plant_effects(plant, specs, base):
    """Apply every matrix effect, the support frame last (it moves the ground's terms).

    Parameters
    ----------
    plant : blind_model.Plant
        Plant.
    specs : list of dict
        Effects of the case.
    base : dict
        The case.

    Returns
    -------
    blind_model.Plant
        New plant.
    """
    for s in sorted(specs, key=lambda s: s["name"] == "support_resonance"):
        plant = apply_plant_effect(plant, s, base)
    return plant


def response_factor(spec, frequency_hz):
    """Multiplicative factor a sensor-side effect puts on the measured response.

    Parameters
    ----------
    spec : dict
        Effect parameters.
    frequency_hz : numpy.ndarray
        Grid.

    Returns
    -------
    numpy.ndarray
        Complex factor (ones for effects that are not multiplicative).
    """
    f = frequency_hz
    name = spec["name"]
    if name == "sensor_calibration":
        return bm.second_order_sensor(f, spec["true_hz"], spec["true_quality_factor"]) \
            / bm.second_order_sensor(f, spec["nominal_hz"], spec["nominal_quality_factor"])
    if name == "internal_resonance" and spec["form"] == "mount_resonance":
        return bm.mount_resonance(f, spec["frequency_hz"], spec["quality_factor"],
                                  spec["amplitude"])
    if name == "delay":
        return bm.delay(f, spec["delay_s"])
    if name == "antialias":
        return bm.butterworth(f, spec["order"], spec["corner_hz"], "low")
    if name == "highpass3":
        return bm.butterworth(f, 3, spec["corner_hz"], "high") \
            / bm.butterworth(f, 2, spec["compensation_corner_hz"], "high")
    if name == "calibration_gain" or (name == "odd_sensor" and spec["form"] == "gain"):
        return np.full(f.shape, spec["gain"], dtype=complex)
    if name == "shelf_calibration" or (name == "odd_sensor" and spec["form"] == "shelf"):
        if spec["shelf_form"] == "ladder":
            return bm.ladder_shelf(f, spec["section_gains"], spec["corners_hz"])
        return bm.biquad_shelf(f, spec["low_gain"], spec["corner_hz"], spec["damping_ratio"])
    if name == "odd_sensor" and spec["form"] == "corner":
        return bm.second_order_sensor(f, spec["true_hz"], spec["true_quality_factor"]) \
            / bm.second_order_sensor(f, spec["nominal_hz"], spec["nominal_quality_factor"])
    return np.ones(f.shape, dtype=complex)


def effect_size(with_effect, without, sigma, coherence, noise=None):
    """How far an effect moves the measurement, in noise units and in dB.

    Parameters
    ----------
    with_effect, without : numpy.ndarray
        Noise-free measured responses.
    sigma : numpy.ndarray
        Per-point noise.
    coherence : numpy.ndarray
        Coherence (for the dB maximum, over points with gamma^2 > 0.5).
    noise : dict, optional
        The file's noise (``band_coherence``, ``floor_db``, ``averages``): on a new path
        sigma is that of the response with the effect (``sigma`` is of a nil one).

    Returns
    -------
    dict
        ``chi2`` (sum over magnitude and phase), ``max_abs_db``, ``max_abs_deg``;
        ``new_path`` True when the response without the effect is nil (below 1e-6 of the
        one with it at every point: an off-diagonal pair only the effect produces), where
        chi^2 counts the whole signal, 1/sigma^2 per point in magnitude and in phase over
        the points of coherence above 0.5 (sigma and coherence of the response with the
        effect), and the dB maxima are None.
    """
    if np.all(np.abs(without) < 1e-6 * np.abs(with_effect)):
        if noise is not None:
            coherence = bm.coherence_model(with_effect, noise["band_coherence"],
                                           noise["floor_db"])
            sigma = bm.sigma_from_coherence(coherence, noise["averages"])
        seen = coherence > 0.5     # a point under the sensor floor shows nothing
        return {"chi2": float(np.sum(2.0 / sigma[seen] ** 2)), "max_abs_db": None,
                "max_abs_deg": None, "new_path": True}
    r = np.log(with_effect / without)
    chi2 = float(np.sum((r.real ** 2 + r.imag ** 2) / sigma ** 2))
    good = coherence > 0.5
    if not good.any():
        good = np.ones_like(good)
    return {"chi2": chi2, "max_abs_db": float(np.max(np.abs(r.real[good])) * 20 / np.log(10)),
            "max_abs_deg": float(np.degrees(np.max(np.abs(r.imag[good])))), "new_path": False}
