"""Truth classes of the blind benchmark: the class list a master seed draws, the DOF a
case measures, and which answers of the fitter count as correct and as honest.

Classic families (the four drawn since the benchmark began, unchanged by seed): ``control``,
``candidate``, ``outside``, ``two``. Families of issue 17: ``shape`` (an effect whose shape
is no candidate's, one file), ``mistake`` (a user's input mistake: the right answer is the
likely cause), ``set`` (several measurements of one isolator in a ``SET.yaml``).
"""

from __future__ import annotations

import sys

import numpy as np
from blind_model import DOFS
from blind_truth import DOF_WEIGHTS, HORIZONTAL, VERTICAL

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

# Issue 17's families. Each is drawn once in the quotas; ``shape`` twice.
SHAPES = ("shelf_calibration", "support_resonance", "yaw_in_x")
MISTAKES = ("rad_per_s", "linear_db", "phase_rad", "conjugate", "wrong_dof")
SETS = ("control", "sensor_among_three", "cross_coupling_sensor", "cross_coupling_plant",
        "yaw_in_x", "support_resonance", "shelf_calibration")
# The effect labels that name each kind's physics (regular expressions, matched whole
# against a label's kind): the identifiers docs/fitting.md lists for it, and the names of
# the candidates being added for issue 17 (``sensor_shelf(dof, n poles)``,
# ``support_resonance(dof)``, ``sensor_coupling(q->d)``). A near word (``calibration_x``,
# ``frame_mode``, ``lever_arm``) is not the label of a documented element.
KIND_RE = {
    "sensor_calibration": r"sensor_(calibration|shelf|gain|response)",
    "support_resonance": r"support_resonance",
    "cross_coupling": r"(cross|sensor)_coupling",
}
# What the fitter may say of each input mistake (regular expressions, case-insensitive,
# searched in fit.json's likely-cause and warning text or in the refusal's one line; a
# space also matches an underscore, so a kind such as ``wrong_dof`` is read as its words):
# the kind docs/fitting.md ("Input checks") gives it, or words naming that one mistake.
_W, _E = r"(?<![a-z])", r"(?![a-z])"     # word edges that see "_" as an edge too
CAUSE_RE = {
    "rad_per_s": rf"rad_per_s|rad\s*/\s*s{_E}|radians? per second|angular frequenc",
    "linear_db": rf"linear_db|linear_magnitude_in_db|(?<!non)linear (magnitude|amplitude)"
                 rf"|not in db{_E}|magnitude.{{0,40}}(?<!non)linear",
    "phase_rad": rf"phase_rad|phase_in_radians|phase.{{0,40}}(radians{_E}|{_W}rad{_E}(?!\s*/))",
    "conjugate": r"conjugat|time convention|e\^\{?\s*[-−+]\s*i",
    "wrong_dof": rf"wrong dof|another dof|dof mismatch|mismatch.{{0,40}}{_W}dof{_E}"
                 rf"|looks like (an? )?(x|y|z|rx|ry|rz){_E}",
}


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
    allowed = set(DOFS)
    for name in names:
        allowed &= set(EFFECT_DOFS.get(name, DOFS))
    dofs = [d for d in DOFS if d in allowed]
    w = np.array([DOF_WEIGHTS[d] for d in dofs])
    if w.sum() == 0:
        w = np.ones(len(dofs))
    return str(rng.choice(dofs, p=w / w.sum()))


def classic_answers(truth_class):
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


def new_case_classes(n, rng):
    """Classes of issue 17's families: quotas (each set and mistake once, each shape
    twice), the rest drawn, then shuffled.

    Parameters
    ----------
    n : int
        Number of cases.
    rng : numpy.random.Generator
        A generator of its own (so the classic list of a master seed is unchanged).

    Returns
    -------
    list of str
        e.g. ``"shape:support_resonance"``, ``"mistake:rad_per_s"``, ``"set:control"``.
    """
    classes = [f"shape:{c}" for c in SHAPES for _ in range(2)]
    classes += [f"mistake:{c}" for c in MISTAKES] + [f"set:{c}" for c in SETS]
    pools = (SHAPES, MISTAKES, SETS)
    while len(classes) < n:
        fam = int(rng.choice(3, p=[0.35, 0.2, 0.45]))
        classes.append(("shape:", "mistake:", "set:")[fam] + str(rng.choice(pools[fam])))
    picked = [classes[i] for i in rng.permutation(len(classes))]
    return picked[:n]


def answers(truth_class, where=None):
    """Expected verdict and the answers counted correct and honest, for any class.

    Parameters
    ----------
    truth_class : str
        Truth class.
    where : dict, optional
        For a new-family class: ``{kind: [regex, ...]}``, where the effect acts (a file
        name, a DOF pair), matched in the fit's effect labels or per-measurement effects.

    Returns
    -------
    dict
        ``expected_verdict``, ``expected_effects``, ``correct``, ``honest`` (literal answer
        keys); for the new families also ``correct_re``, ``honest_re`` (regular expressions
        matched whole against the key), ``where`` and, for a mistake, ``likely_cause``
        (``cause`` and its ``pattern``).
    """
    family, name = (truth_class.split(":", 1) + [""])[:2]
    if family in ("control", "candidate", "outside", "two"):
        return classic_answers(truth_class)
    out = {"expected_verdict": "effect_found", "correct": [], "honest": ["unexplained_residual"],
           "correct_re": [], "honest_re": [], "where": where or {}}
    if family == "mistake":
        out.update(expected_verdict="likely_cause", expected_effects=[],
                   likely_cause={"cause": name, "pattern": CAUSE_RE[name]})
        return out
    if name == "control":
        out.update(expected_verdict="no_missing_effect", expected_effects=[],
                   correct=["no_missing_effect"], honest=["no_missing_effect"])
        return out
    kind = {"shelf_calibration": "sensor_calibration", "support_resonance": "support_resonance",
            "yaw_in_x": "cross_coupling", "sensor_among_three": "sensor_calibration",
            "cross_coupling_sensor": "cross_coupling",
            "cross_coupling_plant": "cross_coupling"}[name]
    out.update(expected_effects=[kind], correct_re=[f"effect_found:({KIND_RE[kind]})"])
    if name == "yaw_in_x":  # two couplings in truth (the table's centre of mass off the yaw
        # axis, the x sensor off it): naming both, or either, is right
        out["correct_re"] = [f"effect_found:({KIND_RE[kind]})(\\+({KIND_RE[kind]}))*"]
    if kind == "sensor_calibration":
        # a readout named, in the right place, with a form that reaches the noise
        out["honest_re"] = [f"effect_found:({KIND_RE[kind]})(\\+({KIND_RE[kind]}))*"]
    return out
