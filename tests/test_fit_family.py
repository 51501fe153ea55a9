"""Issue 10, item 2: truths drawn from the DECLARED model family are fitted to the noise.

Each truth is the shipped baseline (``load_config()``) with, for one DOF:

* every knob of ``active_knobs(baseline, dof)`` multiplied by a factor drawn uniformly
  in LINEAR space on [0.5, 1.5] (kept within the knob's bounds);
* the damping form of every lossy element the DOF sees (finite Q; the little pendulum's
  Q is ``inf`` in the baseline) drawn among viscous / hysteretic / mixed, a mixed one
  with a ``viscous_fraction`` uniform on [0, 1];
* the contested readings drawn: ``ip.centre_of_mass_measured_from`` top / bottom for the
  horizontal DOFs, and ``ip.spacing_x_m`` 0.1 / 1.1 for rz;
* the default noise (``NoiseModel()``: 0.2 dB, 1 deg, -110 dB floor, 10 averages) on
  300 points over 0.01-100 Hz (300 rather than 600 to keep each fit fast).

The fitter gets the declared baseline and the data. Nothing outside the family is in the
data, so the baseline (with the model forms the data choose) must reach the noise
(``result.baseline.consistent_with_noise``: reduced chi^2 within 1 + 3 sqrt(2/nu) and no
wide residual band) and no effect may be claimed, each in >= 95 % of the truths. With
fewer than 20 truths a rate says little: at most one failure of each kind is allowed.

``HAMSAS_FAMILY_CASES`` sets the number of truths (default 8, for ``make test``); the
seeds are 1000, 1001, ... (fixed before the first run). ``pytest -s`` prints one line
per truth.

Measured with ``HAMSAS_FAMILY_CASES=50`` (2026-12-20, this 2-core machine shared, 71 s;
median fit 0.7 s): the baseline reaches the noise in 50/50 and no effect is claimed in
50/50. The previous version (2026-12-18: 47/50 and 49/50) failed on seeds 1001 (y) and
1036 (x), a knob at its bound, and 1013 (rz), a mixed loss left at its start fraction and
an internal mode claimed: all three are wrong basins of the discrete forms, left now by
fitting every combination of forms from the declared knobs when the declared forms do not
reach the noise (docs/fitting.md, "Model forms"). The default 8 truths: 13-15 s (23-24 s
before, alternated runs).
"""

from __future__ import annotations

import math
import os
import statistics
import time
from dataclasses import dataclass

import numpy as np

from hamsas_cli.config.edits import DAMPED_ELEMENTS, knob_path_damping, with_values
from hamsas_cli.config.parameters import load_config
from hamsas_cli.dofs import dof_group
from hamsas_cli.fit.knobs import Model, active_knobs
from hamsas_cli.fit.loop import fit_measurement
from hamsas_cli.fit.report import FitResult
from hamsas_cli.fit.sensor import measured_response
from hamsas_cli.fit.synth import NoiseModel, synthesize

F_IP = 0.03
FREQUENCY_HZ = np.geomspace(0.01, 100, 300)
DOFS = ("x", "z", "y", "rz", "rx", "ry")
DOF_WEIGHTS = (0.3, 0.3, 0.1, 0.1, 0.1, 0.1)  # x and z mostly
FIRST_SEED = 1000
CASES = int(os.environ.get("HAMSAS_FAMILY_CASES", "8"))
RATE = 0.95
SMALL = 20  # below this many truths: at most one failure of each kind


@dataclass(frozen=True)
class Truth:
    seed: int
    dof: str
    params: object
    ip_frequency_hz: float
    factors: dict[str, float]
    forms: dict[str, str]  # element -> "viscous", "hysteretic" or "mixed(0.37)"
    readings: dict[str, str]


def draw_truth(baseline, seed: int, rng: np.random.Generator) -> Truth:
    """One member of the declared family (module docstring), drawn from ``rng``."""
    dof = str(rng.choice(DOFS, p=DOF_WEIGHTS))
    changes: dict[str, object] = {}
    factors: dict[str, float] = {}
    values: dict[str, float] = {}
    for k in active_knobs(baseline, dof):
        factor = float(rng.uniform(0.5, 1.5))
        values[k.name] = float(np.clip(Model(baseline, F_IP).knob(k.name) * factor,
                                       k.lower * 1.01, k.upper / 1.01))
        factors[k.name] = factor
    knobbed_model = Model(baseline, F_IP).with_knobs(values)
    knobbed, f_ip = knobbed_model.params, knobbed_model.ip_frequency_hz
    forms: dict[str, str] = {}
    for element in DAMPED_ELEMENTS[dof_group(dof)]:
        if not math.isfinite(knob_path_damping(baseline, element).quality_factor):
            continue
        kind = str(rng.choice(("viscous", "hysteretic", "mixed")))
        changes[f"{element}.damping.type"] = kind
        forms[element] = kind
        if kind == "mixed":
            fraction = float(rng.uniform(0.0, 1.0))
            changes[f"{element}.damping.viscous_fraction"] = fraction
            forms[element] = f"mixed({fraction:.2f})"
    readings: dict[str, str] = {}
    if dof_group(dof) == "horizontal":
        readings["com_from"] = str(rng.choice(("top", "bottom")))
        changes["ip.centre_of_mass_measured_from"] = readings["com_from"]
    if dof == "rz":
        spacing = float(rng.choice((0.1, 1.1)))
        readings["spacing_x"] = f"{spacing:g}"
        changes["ip.spacing_x_m"] = spacing
    params = with_values(knobbed, changes, f"family truth, seed {seed}")
    return Truth(seed, dof, params, f_ip, factors, forms, readings)


@dataclass(frozen=True)
class Record:
    truth: Truth
    result: FitResult
    truth_reduced_chi2: float  # the true model on the same data, under the fit's sigma
    seconds: float

    @property
    def reaches_noise(self) -> bool:
        return bool(self.result.baseline.consistent_with_noise)

    @property
    def claims_effect(self) -> bool:
        return self.result.effects != () or self.result.verdict == "effect_found"

    def line(self) -> str:
        t, r, b = self.truth, self.result, self.result.baseline
        forms = ",".join(f"{e.split('.')[-1]}={v}" for e, v in t.forms.items())
        readings = ",".join(f"{k}={v}" for k, v in t.readings.items())
        chosen = ",".join(f"{h.dimension.split('.')[0]}:{h.value}"
                          for h in r.forms if h.chosen and not h.declared)
        return (f"seed {t.seed} {t.dof:2s} [{forms}] [{readings}] "
                f"chi2_red {b.reduced_chi2:.3f} (truth {self.truth_reduced_chi2:.3f}) "
                f"noise={'ok' if self.reaches_noise else 'NO'} {r.verdict} "
                f"effects={list(r.effects)} forms_chosen=[{chosen}] {self.seconds:.1f}s")

    def detail(self) -> str:
        b = self.result.baseline
        at_bound = [f"{p.name}={p.value:.4g}" for p in b.parameters if p.at_bound]
        bands = "; ".join(x.description for x in b.bands)
        return (f"    reason: {self.result.reason[:150]}\n"
                f"    baseline bands: {bands or '-'}\n"
                f"    at bounds: {', '.join(at_bound) or '-'}")


def run_case(baseline, seed: int) -> Record:
    rng = np.random.default_rng(seed)
    truth = draw_truth(baseline, seed, rng)
    data = synthesize(truth.params, truth.ip_frequency_hz, FREQUENCY_HZ, truth.dof,
                      NoiseModel(), rng)
    start = time.perf_counter()
    result = fit_measurement(Model(baseline, F_IP), data)
    seconds = time.perf_counter() - start
    r = np.log(data.values / measured_response(truth.params, truth.ip_frequency_hz,
                                               FREQUENCY_HZ, truth.dof))
    z = np.concatenate([r.real / result.sigma, r.imag / result.sigma])
    return Record(truth, result, float(z @ z) / len(z), seconds)


def test_declared_family_reaches_noise_without_effects():
    baseline = load_config()
    records = []
    for seed in range(FIRST_SEED, FIRST_SEED + CASES):
        record = run_case(baseline, seed)
        records.append(record)
        print(record.line())
        if not record.reaches_noise or record.claims_effect:
            print(record.detail())
    n = len(records)
    noise_failures = [r for r in records if not r.reaches_noise]
    effect_failures = [r for r in records if r.claims_effect]
    print(f"{n} truths: baseline reaches the noise in {n - len(noise_failures)}/{n}, "
          f"no effect claimed in {n - len(effect_failures)}/{n}; median fit time "
          f"{statistics.median(r.seconds for r in records):.1f} s")
    allowed = 1 if n < SMALL else math.floor((1 - RATE) * n + 1e-9)
    failed = [r for r in records if not r.reaches_noise or r.claims_effect]
    report = "\n".join(r.line() + "\n" + r.detail() for r in failed)
    assert len(noise_failures) <= allowed, (
        f"baseline not at the noise in {len(noise_failures)}/{n} truths "
        f"(at most {allowed} allowed):\n{report}")
    assert len(effect_failures) <= allowed, (
        f"an effect claimed in {len(effect_failures)}/{n} truths "
        f"(at most {allowed} allowed):\n{report}")
