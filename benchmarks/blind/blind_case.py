"""One blind case, drawn and computed: its plan, the truth plant, each file's noisy reading.

A case is one or more measurements (``entries``) of one isolator: the knobs, readings and
plant effects are drawn once and shared; each file has its own grid, noise and sensor
channel, and a readout effect acts on its own channel only. The classic families keep
their draw order, so a seed gives the same case as before sets existed.
"""

from __future__ import annotations

import os

import blind_effects as be
import blind_measure as bm
import blind_model as bp
import blind_sets
import blind_shapes
import numpy as np
from blind_classes import answers, draw_dof, effect_names
from blind_hamsas import read_plant, run_hamsas
from blind_truth import draw_base, draw_sweep, settings_of

CLASSIC = ("control", "candidate", "outside", "two")
MAX_DRAWS = 40


def _classic_plan(rng, truth_class):
    """Plan of a classic case: one file, its DOF, effects drawn in the historical order."""
    names = effect_names(truth_class)
    dof = draw_dof(rng, names)
    base = draw_base(rng, dof)
    specs, redraws = [], []
    for name in names:
        if name in be.SETTINGS_EFFECTS:
            specs.append(be.draw_settings_effect(name, rng, dof))
        else:
            specs.append(be.draw_plant_effect(name, rng, dof))
        redraws.append(lambda r, n=name: be.draw_plant_effect(n, r, dof))
    entry = {"file": None, "dof": dof, "input": dof, "channel": dof, "label_dof": dof,
             "mistake": None, **{k: base[k] for k in ("grid", "noise")}}
    return base, [entry], specs, redraws, answers(truth_class), False


def _new_plan(rng, truth_class):
    """Plan of a shape, mistake or set case (``blind_sets.plan``)."""
    p = blind_sets.plan(truth_class, rng)
    dofs = sorted({e["dof"] for e in p["entries"]} | {e["input"] for e in p["entries"]})
    base = draw_base(rng, dofs)
    specs, redraws = [], []
    for kw in p["effects"]:
        args = {k: kw.get(k) for k in ("dof", "channel", "pair")}
        specs.append(blind_shapes.draw_new_effect(kw["name"], rng, **args))
        redraws.append(lambda r, n=kw["name"], a=args: blind_shapes.draw_new_effect(n, r, **a))
    entries = []
    for k, e in enumerate(p["entries"]):
        sweep = {key: base[key] for key in ("grid", "noise")} if k == 0 else draw_sweep(rng)
        entries.append({**e, **sweep})
    return base, entries, specs, redraws, answers(truth_class, p["where"]), p["is_set"]


def measure(plant, specs, entry, base):
    """The noise-free reading of one file: plant effects, solve, its sensor, its readout.

    Parameters
    ----------
    plant : blind_model.Plant
        Plant before the matrix effects.
    specs : list of dict
        Effects (plant ones change the matrices; readout ones act on their channel).
    entry : dict
        The file (``frequency_hz``, ``dof``, ``input``, ``channel``).
    base : dict
        The case's instrument truth.

    Returns
    -------
    reading : numpy.ndarray
        (nfreq,) complex, per unit ground motion of the file's input DOF.
    plant : blind_model.Plant
        The plant with the matrix effects.
    """
    plant = be.apply_plant_effects(plant, specs, base)
    f = entry["frequency_hz"]
    row = be.sensor_of(specs, f, entry["dof"], entry["channel"])
    reading = bm.sensor_reading(bp.solve(plant, f), row, entry["input"])
    for s in specs:
        if be.acts_on(s, entry["channel"]):
            reading = reading * be.response_factor(s, f)
    return reading, plant


class _Hamsas:
    """The case's ``hamsas transmissibility`` runs on the first file's grid, each checked
    against this folder's solver."""

    def __init__(self, hamsas, work, index, settings, ip_hz, grid):
        self.args = (hamsas, work, index, settings, ip_hz, grid)
        self.checks = []

    def __call__(self, extra, tag):
        hamsas, work, index, settings, ip_hz, g = self.args
        path = run_hamsas(hamsas, os.path.join(work, f"{index}_{tag}"), ip_hz,
                          {**settings, **extra}, g["fmin_hz"], g["fmax_hz"], g["points"])
        plant, freq, ref = read_plant(path)
        check = bp.solver_check(plant, freq, ref)
        if check["diagonal_max_rel"] > 1e-8:
            raise RuntimeError(f"own solver differs from hamsas by {check} ({path})")
        self.checks.append(check)
        return plant, freq

    def summary(self):
        """The worst solver check over the runs."""
        return {"runs": len(self.checks),
                "diagonal_max_rel": max(c["diagonal_max_rel"] for c in self.checks),
                "matrix_max_rel": max(c["matrix_max_rel"] for c in self.checks)}


def _truth_plant(run, specs):
    """The plant with the settings effects: a hamsas run, or two mixed (mixed damping)."""
    truth_settings = {}
    for spec in specs:
        truth_settings.update(spec.get("settings", {}))
    mixed = [s for s in specs if s["name"] == "mixed_damping"]
    if mixed:
        group = mixed[0]["group"]
        viscous, _ = run({**truth_settings, f"{group}.damping.type": "viscous"}, "viscous")
        hyster, _ = run({**truth_settings, f"{group}.damping.type": "hysteretic"}, "hysteretic")
        return bp.mix_damping(viscous, hyster, mixed[0]["viscous_fraction"]), truth_settings
    if truth_settings:
        return run(truth_settings, "truth")[0], truth_settings
    return None, truth_settings


def _redraw_until_visible(specs, redraws, entries, sized_on, base, rng, declared=None):
    """Redraw each matrix or readout effect (up to ``MAX_DRAWS``) until it moves chi^2 by
    ``MIN_EFFECT_CHI2`` over the case's files and no file by more than ``MAX_EFFECT_DB``.

    A file whose path the ``declared`` plant lacks (an off-diagonal pair only the case's
    settings effect opens, as x driven in rz with the centre of mass off) has no declared
    response to distort: the dB bound is not applied there.

    Returns
    -------
    dict
        effect name -> ``draws`` and ``accepted``; ``specs`` is updated in place.
    """
    for e in entries:
        e["reference"], _ = measure(sized_on, [], e, base)
        e["coh_ref"] = bm.coherence_model(e["reference"], e["noise"]["band_coherence"],
                                          e["noise"]["floor_db"])
        e["sig_ref"] = bm.sigma_from_coherence(e["coh_ref"], e["noise"]["averages"])
        e["declared_nil"] = declared is not None and bool(np.all(
            np.abs(measure(declared, [], e, base)[0]) < 1e-6 * np.abs(e["reference"])))
    attempts = {}
    for k, spec in enumerate(specs):
        if spec["name"] in be.SETTINGS_EFFECTS or spec["name"] in be.ARTEFACTS:
            continue
        tries = 1
        while True:
            sizes = [be.effect_size(measure(sized_on, [spec], e, base)[0], e["reference"],
                                    e["sig_ref"], e["coh_ref"], e["noise"]) for e in entries]
            dbs = [s["max_abs_db"] for s, e in zip(sizes, entries, strict=True)
                   if s["max_abs_db"] is not None and not e["declared_nil"]]
            ok = sum(s["chi2"] for s in sizes) >= be.MIN_EFFECT_CHI2 and (
                not dbs or max(dbs) <= be.MAX_EFFECT_DB)
            if ok or tries >= MAX_DRAWS:
                break
            spec = redraws[k](rng)
            tries += 1
        attempts[spec["name"]] = {"draws": tries, "accepted": bool(ok)}
        specs[k] = spec
    return attempts


def _effect_sizes(specs, entries, declared, plant, base):
    """Each effect's size in the data as drawn: the truth against the truth without it."""
    sizes = {}
    for spec in specs:
        if spec["name"] in be.ARTEFACTS:
            continue
        others = [s for s in specs if s is not spec]
        start = declared if spec["name"] in be.SETTINGS_EFFECTS else plant
        sizes[spec["name"]] = _combine({
            e["file"] or e["dof"]: be.effect_size(e["true"], measure(start, others, e, base)[0],
                                                 e["sig_ref"], e["coh_ref"], e["noise"])
            for e in entries})
    return sizes


def _true_model_summary(records):
    """The true model's numbers over a case's files (a single file's as they are)."""
    if len(records) == 1:
        return {k: v for k, v in records[0].items() if k not in ("file", "dof")}
    chi2 = float(sum(r["true_model_chi2"] for r in records))
    kish = float(sum(r["points_kish"] for r in records))
    w_sum = float(sum(r["weight_sum"] for r in records))
    return {"true_model_chi2": chi2, "points_kish": kish,
            "true_model_error_db": float(np.sqrt(sum(
                r["true_model_error_db"] ** 2 * r["weight_sum"] for r in records) / w_sum)),
            "true_model_reduced_chi2_all_points": chi2 / (2 * sum(r["points"] for r in records)),
            "true_model_reduced_chi2_kish_points": chi2 / (2 * kish),
            "true_model_chi2_includes_artefacts": any(
                r["true_model_chi2_includes_artefacts"] for r in records)}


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
        The truth record (``measurements``: one record per file).
    files : list of dict
        Per file: the entry (``file``, ``dof``, ``input``, ``channel``, ``label_dof``,
        ``mistake``, ``grid``, ``noise``) and ``frequency_hz``, ``measured``,
        ``coherence`` (the columns).
    """
    rng = np.random.default_rng(case_seed)
    classic = truth_class.split(":")[0] in CLASSIC
    base, entries, specs, redraws, answer, is_set = (
        _classic_plan if classic else _new_plan)(rng, truth_class)
    settings, ip_hz = settings_of(base)
    run = _Hamsas(hamsas, work, index, settings, ip_hz, entries[0]["grid"])
    declared, first_grid = run({}, "declared")
    for k, e in enumerate(entries):
        e["frequency_hz"] = first_grid if k == 0 else np.geomspace(
            e["grid"]["fmin_hz"], e["grid"]["fmax_hz"], e["grid"]["points"])
    plant, truth_settings = _truth_plant(run, specs)
    plant = declared if plant is None else plant
    # A classic effect is sized on the declared plant (as it always was); a new one on the
    # truth plant, whose settings (a centre-of-mass offset) it may need to show at all.
    attempts = _redraw_until_visible(specs, redraws, entries, declared if classic else plant,
                                     base, rng, None if classic else declared)
    final_plant = None
    for e in entries:
        e["true"], final_plant = measure(plant, specs, e, base)
    sizes = _effect_sizes(specs, entries, declared, plant, base)
    files, records = [], []
    for e in entries:
        measured, coherence, applied = _noisy(e, specs, rng)
        files.append({**{k: v for k, v in e.items() if k not in (
            "coh_ref", "sig_ref", "reference", "true", "declared_nil")}, "measured": measured,
            "coherence": coherence})
        records.append(_true_model_record(e, measured, coherence, applied))
    truth = {
        "case": None, "index": index, "seed": case_seed, "dof": entries[0]["label_dof"],
        "truth_class": truth_class, "family": truth_class.split(":")[0], "is_set": is_set,
        **answer, "effects": specs,
        "ip_frequency_hz": ip_hz, "knobs": base["knobs"], "readings": base["readings"],
        "damping_forms_declared_family": base["damping_forms"],
        "hamsas_settings": {**settings, **truth_settings},
        "grid": entries[0]["grid"], "noise": entries[0]["noise"], "effect_size": sizes,
        "effect_draw_attempts": attempts, "solver_check": run.summary(),
        "plant_notes": final_plant.notes, **_true_model_summary(records),
        "measurements": records,
    }
    return truth, files


def _combine(per_file):
    """One effect's size over a case's files: chi^2 summed, dB maxima over the files."""
    if len(per_file) == 1:
        return next(iter(per_file.values()))
    dbs = [s["max_abs_db"] for s in per_file.values() if s["max_abs_db"] is not None]
    degs = [s["max_abs_deg"] for s in per_file.values() if s["max_abs_deg"] is not None]
    return {"chi2": float(sum(s["chi2"] for s in per_file.values())),
            "max_abs_db": max(dbs) if dbs else None, "max_abs_deg": max(degs) if degs else None,
            "files": per_file}


def _noisy(e, specs, rng):
    """A file's coherence, noise and artefacts, drawn in the classic order.

    Returns
    -------
    measured, coherence : numpy.ndarray
        The columns.
    applied : bool
        Whether a mains line or outliers were put in (the true model's chi^2 then counts
        them).
    """
    f, nz = e["frequency_hz"], e["noise"]
    coherence = bm.coherence_model(e["true"], nz["band_coherence"], nz["floor_db"])
    for spec in specs:
        if spec["name"] == "low_coherence_band":
            lo, hi = spec["band_hz"]
            band = (f >= lo) & (f <= hi)
            coherence[band] = np.clip(coherence[band] * spec["coherence_factor"], 0.05, 1.0)
    sigma = bm.sigma_from_coherence(coherence, nz["averages"])
    measured = bm.add_noise(e["true"], sigma, rng)
    applied = False
    for spec in specs:
        if spec["name"] in ("mains", "outliers"):
            applied = True
        if spec["name"] == "mains":
            measured, coherence, lines = bm.mains_lines(f, measured, coherence, rng,
                                                        spec["line_hz"])
            spec["lines"] = lines
        if spec["name"] == "outliers":
            measured, idx = bm.outliers(measured, rng, spec["count"])
            spec["indices"] = idx
            spec["frequencies_hz"] = [float(f[j]) for j in idx]
    return measured, coherence, applied


def _true_model_record(e, measured, coherence, applied):
    """The true model scored on one file as written (artefacts included).

    The weights are those of the written coherence: the weighted RMS log-magnitude error
    [dB], chi^2 over log magnitude and wrapped phase, and Kish's effective number of
    points.
    """
    w = 1.0 / bm.sigma_from_coherence(coherence, e["noise"]["averages"]) ** 2
    r = np.log(measured / e["true"])
    chi2 = float(np.sum((r.real ** 2 + np.angle(np.exp(1j * r.imag)) ** 2) * w))
    kish = float(w.sum() ** 2 / np.sum(w ** 2))
    n = len(measured)
    return {"file": e["file"], "dof": e["dof"], "input": e["input"], "channel": e["channel"],
            "label_dof": e["label_dof"], "mistake": e["mistake"],
            "header_names_dof": e.get("header_names_dof"), "grid": e["grid"],
            "noise": e["noise"], "points": n, "weight_sum": float(w.sum()),
            "true_model_error_db": float(np.sqrt(np.sum(w * r.real ** 2) / np.sum(w))
                                         * 20 / np.log(10)),
            "true_model_chi2": chi2, "true_model_chi2_includes_artefacts": applied,
            "points_kish": kish,
            "true_model_reduced_chi2_all_points": chi2 / (2 * n),
            "true_model_reduced_chi2_kish_points": chi2 / (2 * kish)}
