"""Layouts of issue 17's cases: which files a case writes (DOF, ground DOF driven, sensor
channel), which effects it carries and where they act.

A set is several measurements of one isolator: one instrument truth (knobs drawn once),
each file with its own sweep and noise. A file's sensor channel is its table sensor: the
off-diagonal file ``b_from_a.csv`` is read by the same sensor as ``b.csv``; the three
files of ``sensor_among_three`` by three sensors of one DOF.
"""

from __future__ import annotations

import re

import numpy as np
from blind_classes import SHAPES
from blind_model import DOFS
from blind_shapes import LIKE_UNIT_PAIRS, PLANT_PAIRS, YAW_PAIRS
from blind_truth import DOF_WEIGHTS


def _dof(rng, choices=DOFS):
    """A DOF among ``choices``, weighted as the classic cases are (ry as rx)."""
    w = np.array([DOF_WEIGHTS[d] or DOF_WEIGHTS["rx"] for d in choices])
    return str(rng.choice(choices, p=w / w.sum()))


def _entry(dof, input_dof=None, channel=None, file=None):
    """One measurement of a layout."""
    input_dof = input_dof or dof
    name = file or (f"{dof}.csv" if input_dof == dof else f"{dof}_from_{input_dof}.csv")
    return {"file": name, "dof": dof, "input": input_dof, "channel": channel or dof,
            "label_dof": dof, "mistake": None}


def pair_re(a, b, either=False):
    """Regex of a label's place ``a -> b`` (from a into b), e.g. ``cross_coupling(rz->x)``.

    Parameters
    ----------
    a, b : str
        DOFs.
    either : bool, optional
        Also ``b -> a`` and the symmetric ``a <-> b``, ``a-b``, ``a,b`` (a coupling that
        acts both ways, as a stiffness does).

    Returns
    -------
    str
        Regular expression (searched, case-insensitive).
    """
    one = rf"(^|[^a-z]){a}\s*(->|→|=>|_to_|\bto\b|\binto\b)\s*{b}([^a-z]|$)"
    if not either:
        return one
    sym = r"(<->|<=>|↔|-|,|/|\band\b)"
    return "|".join([one, pair_re(b, a),
                     rf"(^|[^a-z]){a}\s*{sym}\s*{b}([^a-z]|$)",
                     rf"(^|[^a-z]){b}\s*{sym}\s*{a}([^a-z]|$)"])


def dof_re(d):
    """Regex of a label's place naming DOF ``d`` alone (``x`` but not ``rx``)."""
    return rf"(^|[^a-z]){d}([^a-z]|$)"


def _diagonals(rng, must, k):
    """``k`` diagonal DOFs including ``must`` (in DOFS order)."""
    rest = [d for d in DOFS if d not in must]
    extra = list(rng.choice(rest, size=max(0, k - len(must)), replace=False))
    return [d for d in DOFS if d in set(must) | set(extra)]


def plan(truth_class, rng):
    """The files, effects and places of a ``shape``, ``mistake`` or ``set`` case.

    Parameters
    ----------
    truth_class : str
        e.g. ``"set:yaw_in_x"``.
    rng : numpy.random.Generator
        Case generator.

    Returns
    -------
    dict
        ``is_set``; ``entries`` (``file``, ``dof``, ``input``, ``channel``,
        ``label_dof`` the DOF the file is labelled with, ``mistake``); ``effects`` (keyword
        arguments of ``blind_shapes.draw_new_effect``); ``where`` (kind -> regexes of
        the place a correct label names).
    """
    family, name = truth_class.split(":", 1)
    if family == "mistake":
        entry = _entry(_dof(rng))
        entry["mistake"] = name
        if name == "wrong_dof":   # never x for y: a symmetric table makes them one response
            twins = {"x": "y", "y": "x"}
            entry["label_dof"] = str(rng.choice([d for d in DOFS if d != entry["dof"]
                                                 and d != twins.get(entry["dof"])]))
            entry["header_names_dof"] = bool(rng.uniform() < 0.5)
        return {"is_set": False, "entries": [entry], "effects": [], "where": {}}
    if family == "shape":
        if name not in SHAPES:
            raise ValueError(truth_class)
        dof = "x" if name == "yaw_in_x" else _dof(rng)
        entry = _entry(dof)
        return {"is_set": False, "entries": [entry], "where": _where(name, [entry], dof),
                "effects": _effects(name, dof, entry)}
    return _set_plan(name, rng)


def _set_plan(name, rng):
    """Layout of a ``set:`` case (see :func:`plan`)."""
    if name == "control":
        dofs = list(DOFS) if rng.uniform() < 0.5 else _diagonals(rng, ["x", "z"],
                                                                 int(rng.integers(3, 6)))
        entries = [_entry(d) for d in dofs]
        again = str(rng.choice(dofs))
        entries.append(_entry(again, file=f"{again}_sweep2.csv"))   # a repeated sweep
        return {"is_set": True, "entries": entries, "effects": [], "where": {}}
    if name == "sensor_among_three":
        dof = _dof(rng)
        odd = int(rng.integers(1, 4))
        entries = [_entry(dof, channel=f"{dof}_s{k}", file=f"{dof}_s{k}.csv") for k in (1, 2, 3)]
        other = str(rng.choice([d for d in DOFS if d != dof]))
        entries.append(_entry(other))
        return {"is_set": True, "entries": entries,
                "effects": [{"name": "odd_sensor", "channel": f"{dof}_s{odd}"}],
                "where": {"sensor_calibration": [re.escape(f"{dof}_s{odd}")]}}
    if name in ("cross_coupling_sensor", "cross_coupling_plant"):
        pairs = LIKE_UNIT_PAIRS if name.endswith("sensor") else PLANT_PAIRS
        if name.endswith("sensor") and rng.uniform() < 1 / 3:
            pairs = YAW_PAIRS   # x (or y) and rz: seen only in the file driven in the other
        a, b = pairs[int(rng.integers(len(pairs)))]
        if name.endswith("sensor") and rng.uniform() < 0.5:
            a, b = b, a
        entries = [_entry(a), _entry(b), _entry(b, a)]
        if name.endswith("sensor"):
            effects = [{"name": "sensor_coupling", "channel": b, "pair": (a, b)}]
            where = [pair_re(a, b)]
        else:
            effects = [{"name": "gas_coupling", "pair": (a, b)}]
            where = [pair_re(a, b, either=True)]   # a stiffness couples both ways
        return {"is_set": True, "entries": entries, "effects": effects,
                "where": {"cross_coupling": where}}
    if name == "yaw_in_x":
        entries = [_entry("x"), _entry("rz"), _entry("x", "rz")]
        return {"is_set": True, "entries": entries, "where": _where(name, entries, "x"),
                "effects": _effects(name, "x", entries[0])}
    if name in ("support_resonance", "shelf_calibration"):
        dof = _dof(rng)
        dofs = _diagonals(rng, [dof], int(rng.integers(2, 4)))
        entries = [_entry(d) for d in dofs]
        mine = entries[dofs.index(dof)]
        return {"is_set": True, "entries": entries, "where": _where(name, entries, dof),
                "effects": _effects(name, dof, mine)}
    raise ValueError(f"set:{name}")


def _effects(name, dof, entry):
    """Effect keyword arguments of a shape (alone, or in a set's file ``entry``)."""
    if name == "shelf_calibration":
        return [{"name": "shelf_calibration", "channel": entry["channel"]}]
    if name == "support_resonance":
        return [{"name": "support_resonance", "dof": dof}]
    return [{"name": "com_offset"}, {"name": "yaw_lever_arm", "channel": entry["channel"]}]


def _where(name, entries, dof):
    """Where a shape's correct label acts (the support frame: any ground DOF driven)."""
    if name == "shelf_calibration":
        mine = [e for e in entries if e["dof"] == dof][0]
        return {"sensor_calibration": [dof_re(dof), re.escape(mine["file"].removesuffix(".csv"))]}
    if name == "yaw_in_x":   # the sensor's lever arm (rz into x), or the plant's x-rz offset
        return {"cross_coupling": [pair_re("rz", "x", either=True)]}
    # the frame is seen in every ground DOF a file drives: a label naming one of them
    # (docs/fitting.md: ``support_resonance(j)``, j the ground DOF driven)
    return {"support_resonance": [dof_re(d) for d in sorted({e["input"] for e in entries})]}
