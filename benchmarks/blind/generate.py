"""Blind test cases for ``hamsas fit``: measured-like CSVs drawn by seed, and their truth.

Usage::

    python benchmarks/blind/generate.py --out out/blind --seed 2024 --n 48

Each case: ``<out>/<case>.csv`` (what the fitter reads) and ``<out>/<case>.truth.json``
(what it must never read), plus ``<out>/manifest.json``. The truth plant comes from the
matrices of ``hamsas transmissibility`` (with ``--ip-freq`` and ``--set``); the response,
the missing effects and the measurement chain are computed here (``blind_model.py``,
``blind_measure.py``), sharing no code with the fitter. See README.md.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from collections import Counter

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import blind_measure as bm  # noqa: E402
import blind_model as bp  # noqa: E402

DEFAULT_HAMSAS = os.path.join(os.path.dirname(__file__), "..", "..", ".venv", "bin", "hamsas")

# Declared (baseline) values of the knobs drifted in every case; configs/baseline.yaml.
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

CANDIDATES = ("hysteretic_damping", "sensor_calibration", "internal_resonance",
              "tilt_coupling", "little_pendulum_vertical", "cross_coupling")
OUTSIDE_REQUIRED = ("delay", "antialias", "highpass3", "mains", "mixed_damping", "outliers")
OUTSIDE = OUTSIDE_REQUIRED + ("calibration_gain", "low_coherence_band", "ip_viscous")
PAIRS = (("hysteretic_damping", "sensor_calibration"), ("tilt_coupling", "internal_resonance"),
         ("hysteretic_damping", "little_pendulum_vertical"),
         ("hysteretic_damping", "internal_resonance"), ("sensor_calibration", "tilt_coupling"),
         ("little_pendulum_vertical", "sensor_calibration"))
EFFECT_DOFS = {
    "tilt_coupling": ("x", "y"),
    "little_pendulum_vertical": VERTICAL,
    "ip_viscous": HORIZONTAL,
}
# What the fitter should answer for an outside effect ("correct") and what is at least not a
# false claim ("honest"); docs/fitting.md and the planned elements named in the brief.
OUTSIDE_ANSWERS = {
    "delay": (["effect_found:time_delay"], ["unexplained_residual"]),
    "antialias": (["effect_found:anti_alias"], ["unexplained_residual"]),
    "highpass3": (["effect_found:sensor_response"],
                  ["effect_found:sensor_calibration", "unexplained_residual"]),
    # A flat gain is the fitter's sensor_gain element (measured = g x true); the sensor
    # corners name the right kind of cause.
    "calibration_gain": (["effect_found:sensor_gain"],
                         ["effect_found:sensor_response", "effect_found:sensor_calibration",
                          "unexplained_residual"]),
    # A mains line is reported as a measurement line and not fitted: the verdict stays.
    "mains": (["no_missing_effect", "effect_found:measurement_line"],
              ["unexplained_residual"]),
    # Damping forms (viscous, hysteretic, mixed) are model-form hypotheses of the declared
    # model family since the fitter's rework (issue 10): no effect is missing.
    "mixed_damping": (["no_missing_effect"], ["unexplained_residual"]),
    "outliers": (["no_missing_effect"], ["unexplained_residual"]),
    "low_coherence_band": (["no_missing_effect"], ["unexplained_residual"]),
    "ip_viscous": (["no_missing_effect"], ["unexplained_residual"]),
}
MIN_EFFECT_CHI2 = 100.0      # an effect must move chi^2 by this much over the noise
MAX_EFFECT_DB = 30.0         # ... and not more than this anywhere the coherence is > 0.5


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


def case_classes(n, rng):
    """The class of every case: quotas first, the rest drawn, then shuffled.

    Parameters
    ----------
    n : int
        Number of cases.
    rng : numpy.random.Generator
        Master generator.

    Returns
    -------
    list of str
        Truth classes, e.g. ``"control"``, ``"candidate:tilt_coupling"``,
        ``"outside:delay"``, ``"two:a+b"``.
    """
    classes = ["control"] * 12
    classes += [f"candidate:{c}" for c in CANDIDATES for _ in range(2)]
    classes += [f"outside:{c}" for c in OUTSIDE_REQUIRED]
    classes += [f"outside:{c}" for c in rng.choice(OUTSIDE, size=2, replace=False)]
    pair_idx = rng.choice(len(PAIRS), size=4, replace=False)
    classes += ["two:" + "+".join(PAIRS[i]) for i in pair_idx]
    families = ("control", "candidate", "outside", "two")
    while len(classes) < n:
        fam = rng.choice(families, p=[0.2, 0.35, 0.3, 0.15])
        if fam == "control":
            classes.append("control")
        elif fam == "candidate":
            classes.append(f"candidate:{rng.choice(CANDIDATES)}")
        elif fam == "outside":
            classes.append(f"outside:{rng.choice(OUTSIDE)}")
        else:
            classes.append("two:" + "+".join(PAIRS[rng.integers(len(PAIRS))]))
    classes = [str(c) for c in classes]
    order = rng.permutation(len(classes))
    picked = [classes[i] for i in order]
    if n < len(picked):
        print(f"note: --n {n} is below the {len(picked)} cases the quotas need; "
              "taking the first n of the shuffled list", file=sys.stderr)
    return picked[:n]


def effect_names(truth_class):
    """Names of the effects in a truth class.

    Parameters
    ----------
    truth_class : str
        e.g. ``"two:tilt_coupling+internal_resonance"``.

    Returns
    -------
    list of str
        Effect names (empty for a control).
    """
    if truth_class == "control":
        return []
    return truth_class.split(":", 1)[1].split("+")


def draw_dof(rng, names):
    """Draw the measured DOF among those every effect of the case applies to.

    Parameters
    ----------
    rng : numpy.random.Generator
        Case generator.
    names : list of str
        Effect names.

    Returns
    -------
    str
        DOF.
    """
    allowed = set(bp.DOFS)
    for name in names:
        allowed &= set(EFFECT_DOFS.get(name, bp.DOFS))
    dofs = [d for d in bp.DOFS if d in allowed]
    w = np.array([DOF_WEIGHTS[d] for d in dofs])
    if w.sum() == 0:
        w = np.ones(len(dofs))
    return str(rng.choice(dofs, p=w / w.sum()))


def answers(truth_class):
    """Expected verdict and the answer keys counted as correct and as honest.

    Parameters
    ----------
    truth_class : str
        Truth class.

    Returns
    -------
    dict
        ``expected_verdict``, ``expected_effects``, ``correct``, ``honest`` (lists of
        answer keys: ``no_missing_effect``, ``unexplained_residual`` or
        ``effect_found:<names sorted, joined by +>``).
    """
    names = effect_names(truth_class)
    if truth_class == "control":
        correct = ["no_missing_effect"]
        return {"expected_verdict": "no_missing_effect", "expected_effects": [],
                "correct": correct, "honest": correct}
    # hysteretic_damping is a change of damping form: a model-form hypothesis, not an effect
    names = [n for n in names if n != "hysteretic_damping"]
    if truth_class.startswith(("candidate:", "two:")) and not names:
        correct = ["no_missing_effect"]
        return {"expected_verdict": "no_missing_effect", "expected_effects": [],
                "correct": correct, "honest": correct + ["unexplained_residual"]}
    if truth_class.startswith(("candidate:", "two:")):
        correct = ["effect_found:" + "+".join(sorted(names))]
        return {"expected_verdict": "effect_found", "expected_effects": sorted(names),
                "correct": correct, "honest": list(correct)}
    good, also = OUTSIDE_ANSWERS[names[0]]
    first = good[0]
    verdict = first.split(":")[0]
    effects = [first.split(":")[1]] if ":" in first else []
    return {"expected_verdict": verdict, "expected_effects": effects,
            "correct": list(good), "honest": list(good) + list(also)}


def draw_base(rng, dof):
    """Knobs, readings, damping forms, grid and noise of a case.

    Parameters
    ----------
    rng : numpy.random.Generator
        Case generator.
    dof : str
        Measured DOF.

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
    seen = ("ip", "gas.horizontal", "little_pendulum") if dof in HORIZONTAL \
        else ("gas.vertical",)
    forms = {}
    for group, declared in DECLARED_DAMPING.items():
        # A group the DOF sees keeps its declared form: flipping it is the
        # hysteretic_damping candidate (or outside:ip_viscous), not a control. The little
        # pendulum's Q is infinite, so its form is free too.
        free = group not in seen or group == "little_pendulum"
        forms[group] = str(rng.choice(["viscous", "hysteretic"])) if free else declared
    if rng.uniform() < 0.3:
        grid = {"fmin_hz": float(10 ** rng.uniform(np.log10(0.005), np.log10(0.02))),
                "fmax_hz": float(10 ** rng.uniform(np.log10(50.0), np.log10(200.0))),
                "points": 600}
    else:
        grid = {"fmin_hz": 0.01, "fmax_hz": 100.0, "points": 600}
    noise = {"band_coherence": float(rng.uniform(0.96, 0.99)),
             "floor_db": float(rng.uniform(-110.0, -90.0)), "averages": 10}
    return {"knobs": knobs, "readings": readings, "damping_forms": forms, "grid": grid,
            "noise": noise}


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


SETTINGS_EFFECTS = ("hysteretic_damping", "cross_coupling", "ip_viscous", "mixed_damping")
PLANT_EFFECTS = ("little_pendulum_vertical", "tilt_coupling")
ARTEFACTS = ("mains", "outliers", "low_coherence_band")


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
    if name == "calibration_gain":
        return np.full(f.shape, spec["gain"], dtype=complex)
    return np.ones(f.shape, dtype=complex)


def effect_size(with_effect, without, sigma, coherence):
    """How far an effect moves the measurement, in noise units and in dB.

    Parameters
    ----------
    with_effect, without : numpy.ndarray
        Noise-free measured responses.
    sigma : numpy.ndarray
        Per-point noise.
    coherence : numpy.ndarray
        Coherence (for the dB maximum, over points with gamma^2 > 0.5).

    Returns
    -------
    dict
        ``chi2`` (sum over magnitude and phase), ``max_abs_db``, ``max_abs_deg``.
    """
    r = np.log(with_effect / without)
    chi2 = float(np.sum((r.real ** 2 + r.imag ** 2) / sigma ** 2))
    good = coherence > 0.5
    if not good.any():
        good = np.ones_like(good)
    return {"chi2": chi2, "max_abs_db": float(np.max(np.abs(r.real[good])) * 20 / np.log(10)),
            "max_abs_deg": float(np.degrees(np.max(np.abs(r.imag[good]))))}


def build_case(index, case_seed, truth_class, hamsas, work):
    """Draw and compute one case.

    Parameters
    ----------
    index : int
        Position in the case list.
    case_seed : int
        Seed of ``numpy.random.default_rng`` for this case.
    truth_class : str
        Its class.
    hamsas : str
        hamsas executable.
    work : str
        Scratch folder for the hamsas runs.

    Returns
    -------
    truth : dict
        The truth record.
    frequency_hz, measured, coherence : numpy.ndarray
        The CSV columns.
    """
    rng = np.random.default_rng(case_seed)
    names = effect_names(truth_class)
    dof = draw_dof(rng, names)
    base = draw_base(rng, dof)
    settings, ip_hz = settings_of(base)
    specs = []
    for name in names:
        if name in SETTINGS_EFFECTS:
            specs.append(draw_settings_effect(name, rng, dof))
        else:
            specs.append(draw_plant_effect(name, rng, dof))
    g = base["grid"]
    checks = []

    def run(extra, tag):
        path = bp.run_hamsas(hamsas, os.path.join(work, f"{index}_{tag}"), ip_hz,
                             {**settings, **extra}, g["fmin_hz"], g["fmax_hz"], g["points"])
        plant, freq, ref = bp.read_plant(path)
        check = bp.solver_check(plant, freq, ref)
        if check["diagonal_max_rel"] > 1e-8:
            raise RuntimeError(f"own solver differs from hamsas by {check} ({path})")
        checks.append(check)
        return plant, freq

    declared, frequency_hz = run({}, "declared")
    truth_settings = {}
    for spec in specs:
        truth_settings.update(spec.get("settings", {}))
    mixed = [s for s in specs if s["name"] == "mixed_damping"]
    if mixed:
        group = mixed[0]["group"]
        viscous, _ = run({**truth_settings, f"{group}.damping.type": "viscous"}, "viscous")
        hyster, _ = run({**truth_settings, f"{group}.damping.type": "hysteretic"}, "hysteretic")
        plant = bp.mix_damping(viscous, hyster, mixed[0]["viscous_fraction"])
    elif truth_settings:
        plant, _ = run(truth_settings, "truth")
    else:
        plant = declared

    nz = base["noise"]

    def measure(p, spec_list):
        for s in spec_list:
            p = apply_plant_effect(p, s, base)
        resp = bp.inertial_readout(bp.solve(p, frequency_hz), frequency_hz, dof)
        for s in spec_list:
            resp = resp * response_factor(s, frequency_hz)
        return resp, p

    reference = bp.inertial_readout(bp.solve(declared, frequency_hz), frequency_hz, dof)
    coh_ref = bm.coherence_model(reference, nz["band_coherence"], nz["floor_db"])
    sig_ref = bm.sigma_from_coherence(coh_ref, nz["averages"])
    attempts = {}
    for k, spec in enumerate(specs):
        if spec["name"] in SETTINGS_EFFECTS or spec["name"] in ARTEFACTS:
            continue
        tries = 1
        while True:
            alone, _ = measure(declared, [spec])
            size = effect_size(alone, reference, sig_ref, coh_ref)
            ok = size["chi2"] >= MIN_EFFECT_CHI2 and size["max_abs_db"] <= MAX_EFFECT_DB
            if ok or tries >= 40:
                break
            spec = draw_plant_effect(spec["name"], rng, dof)
            tries += 1
        attempts[spec["name"]] = {"draws": tries, "accepted": bool(ok)}
        specs[k] = spec

    true_measured, final_plant = measure(plant, specs)
    sizes = {}
    for spec in specs:
        if spec["name"] in ARTEFACTS:
            continue
        others = [s for s in specs if s is not spec]
        if spec["name"] in SETTINGS_EFFECTS:
            without, _ = measure(declared, others)
        else:
            without, _ = measure(plant, others)
        sizes[spec["name"]] = effect_size(true_measured, without, sig_ref, coh_ref)

    coherence = bm.coherence_model(true_measured, nz["band_coherence"], nz["floor_db"])
    for spec in specs:
        if spec["name"] == "low_coherence_band":
            lo, hi = spec["band_hz"]
            band = (frequency_hz >= lo) & (frequency_hz <= hi)
            coherence[band] = np.clip(coherence[band] * spec["coherence_factor"], 0.05, 1.0)
    sigma = bm.sigma_from_coherence(coherence, nz["averages"])
    measured = bm.add_noise(true_measured, sigma, rng)
    artefacts_applied = False
    for spec in specs:
        if spec["name"] in ("mains", "outliers"):
            artefacts_applied = True
        if spec["name"] == "mains":
            measured, coherence, lines = bm.mains_lines(frequency_hz, measured, coherence, rng,
                                                        spec["line_hz"])
            spec["lines"] = lines
        if spec["name"] == "outliers":
            measured, idx = bm.outliers(measured, rng, spec["count"])
            spec["indices"] = idx
            spec["frequencies_hz"] = [float(frequency_hz[j]) for j in idx]

    # The true model scored on the data as written (artefacts included), with the weights of
    # the written coherence: the weighted RMS log-magnitude error [dB], chi^2 over log
    # magnitude and wrapped phase, and the Kish effective number of points.
    w = 1.0 / bm.sigma_from_coherence(coherence, nz["averages"]) ** 2
    r = np.log(measured / true_measured)
    true_error_db = float(np.sqrt(np.sum(w * r.real ** 2) / np.sum(w)) * 20 / np.log(10))
    chi2_true = float(np.sum((r.real ** 2 + np.angle(np.exp(1j * r.imag)) ** 2) * w))
    kish = float(w.sum() ** 2 / np.sum(w ** 2))
    truth = {
        "case": None, "index": index, "seed": case_seed, "dof": dof,
        "truth_class": truth_class, "family": truth_class.split(":")[0],
        **answers(truth_class),
        "effects": specs,
        "ip_frequency_hz": ip_hz, "knobs": base["knobs"], "readings": base["readings"],
        "damping_forms_declared_family": base["damping_forms"],
        "hamsas_settings": {**settings, **truth_settings},
        "grid": g, "noise": nz, "effect_size": sizes, "effect_draw_attempts": attempts,
        "true_model_error_db": true_error_db,
        "true_model_chi2": chi2_true, "true_model_chi2_includes_artefacts": artefacts_applied,
        "points_kish": kish,
        "true_model_reduced_chi2_all_points": chi2_true / (2 * len(frequency_hz)),
        "true_model_reduced_chi2_kish_points": chi2_true / (2 * kish),
        "solver_check": {"runs": len(checks),
                         "diagonal_max_rel": max(c["diagonal_max_rel"] for c in checks),
                         "matrix_max_rel": max(c["matrix_max_rel"] for c in checks)},
        "plant_notes": final_plant.notes,
    }
    return truth, frequency_hz, measured, coherence


def main(argv=None):
    """Command line: draw the case list from the master seed and write every case.

    Parameters
    ----------
    argv : list of str, optional
        Arguments (default: ``sys.argv``).

    Returns
    -------
    int
        Exit code.
    """
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", required=True, help="output folder (not inside the repository)")
    ap.add_argument("--seed", type=int, default=2024, help="master seed")
    ap.add_argument("--n", type=int, default=48, help="number of cases (quotas need >= 36)")
    ap.add_argument("--hamsas", default=os.path.normpath(DEFAULT_HAMSAS),
                    help="hamsas executable")
    ap.add_argument("--resume", action="store_true",
                    help="keep cases already written (each case depends on its seed only)")
    args = ap.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    master = np.random.default_rng(args.seed)
    classes = case_classes(args.n, master)
    case_seeds = [int(s) for s in master.integers(0, 2 ** 31 - 1, size=len(classes))]
    manifest = []
    worst_check = 0.0
    with tempfile.TemporaryDirectory(prefix="blind_hamsas_") as work:
        for i, (cls, seed) in enumerate(zip(classes, case_seeds, strict=True)):
            t0 = time.perf_counter()
            case = f"b{args.seed}_{i:03d}"
            truth_path = os.path.join(args.out, f"{case}.truth.json")
            if args.resume and os.path.exists(truth_path) \
                    and os.path.exists(os.path.join(args.out, f"{case}.csv")):
                with open(truth_path, encoding="utf-8") as f:
                    truth = json.load(f)
                manifest.append({"case": case, "dof": truth["dof"], "truth_class": cls})
                print(f"{case} kept (--resume)", flush=True)
                continue
            truth, freq, measured, coherence = build_case(i, seed, cls, args.hamsas, work)
            truth["case"] = case
            truth["master_seed"] = args.seed
            bm.write_csv(os.path.join(args.out, f"{case}.csv"), freq, measured, coherence,
                         [f"blind benchmark case {case} (benchmarks/blind/generate.py)",
                          "ground -> table diagonal transmissibility, e^{+i omega t}",
                          f"averages: {truth['noise']['averages']}"])
            with open(truth_path, "w", encoding="utf-8") as f:
                json.dump(truth, f, indent=1)
            sc = truth["solver_check"]
            worst_check = max(worst_check, sc["diagonal_max_rel"])
            manifest.append({"case": case, "dof": truth["dof"], "truth_class": cls})
            sizes = ", ".join(f"{k} chi2 {v['chi2']:.0f} / {v['max_abs_db']:.1f} dB"
                              for k, v in truth["effect_size"].items())
            print(f"{case} {truth['dof']:>2} {cls:<48} solver check {sc['diagonal_max_rel']:.1e}"
                  f" (T_dd), {sc['matrix_max_rel']:.1e} (T)  {sizes}  "
                  f"[{time.perf_counter() - t0:.1f} s]", flush=True)
    present = Counter()
    for entry in manifest:
        with open(os.path.join(args.out, f"{entry['case']}.truth.json"), encoding="utf-8") as f:
            t = json.load(f)
        present.update(f"{k}={v}" for k, v in t["readings"].items())
        present.update(f"{k}={v}" for k, v in t["hamsas_settings"].items()
                       if k.endswith("damping.type"))
    print("readings and damping forms among the cases: "
          + ", ".join(f"{k} x{v}" for k, v in sorted(present.items())))
    with open(os.path.join(args.out, "manifest.json"), "w", encoding="utf-8") as f:
        json.dump({"master_seed": args.seed, "cases": manifest}, f, indent=1)
    print(f"wrote {len(manifest)} cases to {args.out}; own solver vs hamsas's transmissibility: "
          f"max relative difference {worst_check:.2e} on the diagonal")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
